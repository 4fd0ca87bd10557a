"""Tier 3: peer -- the derivatives of the dynamics against Pinocchio's ``computeRNEADerivatives`` and ``computeABADerivatives``.

Every catalogue arm with published inertials (:data:`symkin.robots.inertials.PUBLISHED`,
numeric geometry) and random affine DH chains (any α, affine joints
``c q + o``, fixed and prismatic rows, a random body on every frame, random
rotor inertia, random gravity), built in Pinocchio independently
(``support.pinocchio_dynamics.build_dynamics_model``: bodies, gravity and
rotor inertia as ``model.armature``). Pinocchio models no friction, so the
comparison is with ``friction=False`` (rotor inertia included on both
sides). A joint value ``c q + o`` is Pinocchio's ``q_pin = G q``, so
``∂τ/∂q = Gᵀ ∂τ_pin/∂q_pin G`` (and the same for ``q̇``), ``q̈ = G⁻¹ q̈_pin``
at ``τ_pin = G⁻ᵀ τ``: ``∂q̈/∂q = G⁻¹ ∂q̈_pin/∂q_pin G``,
``M⁻¹ = G⁻¹ M_pin⁻¹ G⁻ᵀ``. At 200 seeded random states, to 1e-9 relative to
the size of Pinocchio's value (absolute below 1): ``[∂τ/∂q | ∂τ/∂q̇]``
(program form; closed form too for the planar arms) against ``dtau_dq``,
``dtau_dv`` (and ``dtau_da`` against ``M``), and ``(∂q̈/∂q, ∂q̈/∂q̇, M⁻¹)``
against ``ddq_dq``, ``ddq_dv``, ``Minv``.
"""

import zlib
from functools import lru_cache

import numpy as np
import pytest

import pinocchio as pin  # test extra: a hard requirement, never skipped
from symkin import robots
from symkin.dynamics.derivatives import forward_dynamics_derivatives, inverse_dynamics_derivatives
from symkin.robots.inertials import PUBLISHED
from support.pinocchio_dynamics import build_dynamics_model, random_affine_chain, random_inertia

pytestmark = [pytest.mark.peer, pytest.mark.slow]

N_STATES = 200
TOL = 1e-9

RANDOM = {
    "affine-4-modified": lambda: random_affine_chain(4, 0, "modified"),
    "affine-5-standard": lambda: random_affine_chain(5, 1, "standard"),
    "affine-9-modified": lambda: random_affine_chain(9, 6, "modified"),
}
CHAINS = tuple(sorted(PUBLISHED)) + tuple(RANDOM)
CLOSED = ("planar-2r", "planar-3r")


def _chain(name):
    rng = np.random.default_rng(zlib.crc32(name.encode()))
    if name in RANDOM:
        return random_inertia(RANDOM[name](), rng, gravity=tuple(rng.normal(size=3) * 5)), rng
    return robots.with_published_inertia(robots.get(name, numeric=True)), rng


@lru_cache(maxsize=None)
def _case(name):
    """Pinocchio's derivatives and symkin's (per form) at the same states."""
    chain, rng = _chain(name)
    model, G = build_dynamics_model(chain)
    data = model.createData()
    assert G.shape[0] == G.shape[1], "every coordinate drives one joint here"
    Gi = np.linalg.inv(G)
    n = chain.dof
    Q, V, A = rng.uniform(-np.pi, np.pi, (N_STATES, n)), rng.normal(size=(N_STATES, n)), rng.normal(size=(N_STATES, n))
    T = rng.normal(size=(N_STATES, n)) * 10
    theirs = {k: [] for k in ("dtau", "M", "ddq_dq", "ddq_dv", "Minv")}
    for q, v, a, tau in zip(Q, V, A, T):
        qp, vp = G @ q, G @ v
        dq, dv, da = pin.computeRNEADerivatives(model, data, qp, vp, G @ a)
        theirs["dtau"].append(np.hstack([G.T @ dq @ G, G.T @ dv @ G]))
        da = np.triu(da) + np.triu(da, 1).T
        theirs["M"].append(G.T @ da @ G)
        ddq, ddv, Minv = pin.computeABADerivatives(model, data, qp, vp, Gi.T @ tau)
        Minv = np.triu(Minv) + np.triu(Minv, 1).T
        theirs["ddq_dq"].append(Gi @ ddq @ G)
        theirs["ddq_dv"].append(Gi @ ddv @ G)
        theirs["Minv"].append(Gi @ Minv @ Gi.T)
    theirs = {k: np.array(v) for k, v in theirs.items()}
    mine = {}
    for form in (("closed", "program") if name in CLOSED else ("program",)):
        D = inverse_dynamics_derivatives(chain, form=form, friction=False).lambdify()
        mine["dtau", form] = np.asarray(D(Q, V, A)).reshape(N_STATES, n, 2 * n)
        fdd = forward_dynamics_derivatives(chain, friction=False, form=form)
        mine["ddq_dq", form], mine["ddq_dv", form], mine["Minv", form] = fdd(Q, V, T)
        mine["M", form] = fdd.mass_matrix(Q)
    return chain, theirs, mine


def _relative(mine, theirs):
    return float(np.abs(mine - theirs).max()) / max(1.0, float(np.abs(theirs).max()))


@pytest.mark.parametrize("quantity", ("dtau", "M", "ddq_dq", "ddq_dv", "Minv"))
@pytest.mark.parametrize("name", CHAINS)
def test_derivatives_match_pinocchio(name, quantity):
    _, theirs, mine = _case(name)
    got = {form: _relative(v, theirs[quantity]) for (k, form), v in mine.items() if k == quantity}
    assert got and max(got.values()) <= TOL, got


def test_the_cases_are_not_trivial():
    """Affine joints, fixed and prismatic rows, rotor inertia, and derivatives far from zero take part."""
    chain, theirs, _ = _case("affine-5-standard")
    model, G = build_dynamics_model(chain)
    assert sorted(set(np.abs(np.diag(G)).round(6))) != [1.0]
    assert "P" in chain.kinds and "fixed" in chain.kinds
    assert np.abs(model.armature).min() > 0
    n = chain.dof
    assert np.abs(theirs["dtau"][:, :, :n]).max() > 1.0 and np.abs(theirs["dtau"][:, :, n:]).max() > 0.1
    assert np.abs(theirs["ddq_dq"]).max() > 1.0


def test_the_comparison_can_fail():
    """Dropping the affine map G, or the rotor inertia, is caught: the tolerance is not vacuous."""
    chain, theirs, mine = _case("affine-5-standard")
    assert _relative(mine["dtau", "program"], theirs["dtau"]) <= TOL
    chain2, rng = _chain("affine-5-standard")
    model, G = build_dynamics_model(chain2)
    data = model.createData()
    n = chain.dof
    q, v, a = rng.uniform(-3, 3, (3, n))
    mine_one = np.asarray(inverse_dynamics_derivatives(chain, form="program", friction=False).lambdify()(q, v, a))
    dq, dv, _ = pin.computeRNEADerivatives(model, data, q, v, a)   # q_pin = q instead of G q
    assert np.abs(mine_one.reshape(n, 2 * n) - np.hstack([dq, dv])).max() > 1e-3
    model.armature = np.zeros(model.nv)
    fdd = forward_dynamics_derivatives(chain, friction=False)
    _, _, Minv = pin.computeABADerivatives(model, data, G @ q, G @ v, a)
    Gi = np.linalg.inv(G)
    Minv = np.triu(Minv) + np.triu(Minv, 1).T
    assert np.abs(fdd(q, v, G.T @ a)[2] - Gi @ Minv @ Gi.T).max() > 1e-9
