"""The derivatives of the dynamics: ``[∂τ/∂q | ∂τ/∂q̇]`` and ``(∂q̈/∂q, ∂q̈/∂q̇, M⁻¹)``.

Tier 1: symbolic -- on the planar 2R with Khalil's standard parameters as
symbols (and symbolic viscous and Coulomb friction), the closed form is
``τ.jacobian(q)``, ``τ.jacobian(q̇)`` of the closed ``τ`` with the Coulomb
delta dropped; the program form (forward mode through ``τ``'s program)
expands to the closed form (:func:`symkin.trig_equal`), also on the 3R.

Tier 2: numeric -- central finite differences of the ``τ`` program (C
backend) at 60 seeded random states for the PUMA 560 and the UR5 with their
published inertials and for random affine DH chains (any α, affine joints,
fixed and prismatic rows, random bodies and drives with friction and rotor
inertia); central differences of the forward dynamics for ``∂q̈/∂q``,
``∂q̈/∂q̇`` and ``∂q̈/∂τ``; ``M⁻¹ M = I``; batches keep their shapes; the
C and numpy backends agree; bad input gives clear errors.
"""

import numpy as np
import pytest
import sympy as sp

from symkin import Body, Drive, InertiaError, InputError, ShapeError, robots
from symkin.core.program import Program
from symkin.core.simplification import trig_equal
from symkin.dynamics.derivatives import (DynamicsDerivatives, forward_dynamics_derivatives,
                                         inverse_dynamics_derivatives, inverse_dynamics_derivatives_program)
from symkin.dynamics.equations import inverse_dynamics
from symkin.dynamics.programs import inverse_dynamics_program
from support.pinocchio_dynamics import random_affine_chain, random_drives, random_inertia

N_STATES = 60
H = 1e-6          # central differences: error ~ H² f''' + eps / H
FD_TOL = 2e-6     # relative to the size of the derivative (absolute below 1)

Fv, Fc = sp.symbols("F_v F_c", positive=True)


def _planar_2r(friction=True):
    drives = Drive(viscous=Fv, coulomb=Fc) if friction else None
    return robots.planar_2r().with_inertia("symbolic", drives=drives)


# -- Tier 1: symbolic ------------------------------------------------------------------------------------------

@pytest.mark.symbolic
def test_closed_form_is_the_jacobian_of_the_closed_tau():
    arm = _planar_2r()
    D = inverse_dynamics_derivatives(arm, form="closed")
    assert isinstance(D, DynamicsDerivatives) and D.quantity == "dtau" and D.shape == (2, 4)
    tau = inverse_dynamics(arm, form="closed").matrix
    q = list(arm.coordinates)
    want = tau.jacobian(q).row_join(tau.jacobian([x.rate for x in q]))
    want = want.replace(lambda e: isinstance(e, sp.DiracDelta), lambda e: sp.S.Zero)  # d sign / dx = 0 a.e.
    assert trig_equal(D.matrix, want)
    assert not D.matrix.has(sp.DiracDelta) and not D.matrix.has(sp.sign)
    # friction's share of ∂τ/∂q̇ is diag(F_v): the Coulomb term contributes nothing
    bare = inverse_dynamics_derivatives(_planar_2r(False), form="closed").matrix
    assert trig_equal(D.matrix - bare, sp.zeros(2, 2).row_join(sp.diag(Fv, Fv)))


@pytest.mark.symbolic
def test_closed_form_lambdify_takes_q_qd_qdd():
    rod = Body(1.0, com=(0.5, 0, 0), inertia=(0, 0, 0, 0.1, 0, 0.1))
    arm = robots.planar_2r().with_inertia([rod, rod], drives=Drive(viscous=0.3, coulomb=0.7))
    D = inverse_dynamics_derivatives(arm, form="closed")
    assert [len(g) for g in D.lambdify_args()] == [2, 2, 2]
    q, qd, qdd = [0.3, -0.4], [1.0, -2.0], [0.5, 0.25]
    out = D.lambdify()(np.array([q] * 5), np.array([qd] * 5), np.array([qdd] * 5))
    assert out.shape == (5, 2, 4)
    syms = dict(zip(sum(D.lambdify_args(), ()), q + qd + qdd))
    want = np.array(D.matrix.subs(arm.parameters).subs(syms), dtype=float)
    np.testing.assert_allclose(out[3], want, rtol=1e-12)


@pytest.mark.symbolic
@pytest.mark.parametrize("name, friction", [("planar-2r", True), ("planar-2r", False), ("planar-3r", True)])
def test_program_expands_to_the_closed_form(name, friction):
    drives = Drive(viscous=Fv, coulomb=Fc) if friction else None
    arm = robots.get(name).with_inertia("symbolic", drives=drives)
    p = inverse_dynamics_derivatives(arm, form="program", friction=friction)
    assert isinstance(p, Program) and p.kind == "dtau" and p.shape == (arm.dof, 2 * arm.dof)
    closed = inverse_dynamics_derivatives(arm, form="closed", friction=friction).matrix
    assert trig_equal(p.expand(), closed)


@pytest.mark.symbolic
def test_program_of_a_6_axis_arm_is_linear_in_named_statements():
    """Auto is the program above three joints; its statements are derivatives of τ's (named d<tag>_<name>)."""
    arm = robots.puma560().with_inertia("symbolic")
    p = inverse_dynamics_derivatives(arm)
    assert isinstance(p, Program) and p.shape == (6, 12)
    names = [str(s) for s, _ in p.assignments]
    assert any(s.startswith("dq2_") for s in names) and any(s.startswith("dqd3_") for s in names)
    # a coordinate touches only the outboard links and the inward pass: fewer statements for q_6 than q_2; τ does
    # not depend on q_1 (a vertical first axis, gravity along it), so ∂τ/∂q_1 is zero and costs nothing
    count = {j: sum(s.startswith(f"dq{j}_") for s in names) for j in range(1, 7)}
    assert count[1] == 0 and p.outputs[:, 0] == sp.zeros(6, 1)
    assert 0 < count[6] < count[2]
    assert p.count_ops() < 12 * inverse_dynamics_program(arm).count_ops()


# -- Tier 2: numeric -------------------------------------------------------------------------------------------

def _random_chain(n, seed, convention):
    rng = np.random.default_rng(seed)
    base = random_affine_chain(n, seed, convention)
    arm = random_inertia(base, rng, gravity=tuple(rng.normal(size=3) * 5))
    return arm.with_inertia(arm.bodies, gravity=arm.gravity, drives=random_drives(base, rng))


CHAINS = {
    "puma560": lambda: robots.with_published_inertia(robots.puma560()),
    "ur5": lambda: robots.with_published_inertia(robots.ur5(numeric=True)),
    "affine-5-modified": lambda: _random_chain(5, 2, "modified"),
    "affine-7-standard": lambda: _random_chain(7, 5, "standard"),
}


def _states(n, seed, count=N_STATES):
    rng = np.random.default_rng(seed)
    qd = rng.normal(size=(count, n))
    qd = np.where(np.abs(qd) < 1e-2, 0.5, qd)        # away from sign(q̇)'s jump
    return rng.uniform(-np.pi, np.pi, (count, n)), qd, rng.normal(size=(count, n)), rng.normal(size=(count, n)) * 5


def _close(got, want, tol, what):
    scale = max(1.0, float(np.abs(want).max()))
    err = float(np.abs(got - want).max()) / scale
    assert err <= tol, f"{what}: relative error {err:.2e}"


@pytest.mark.numeric
@pytest.mark.slow
@pytest.mark.parametrize("name", CHAINS)
def test_tau_derivatives_match_central_differences(name):
    arm = CHAINS[name]()
    n = arm.dof
    tau = inverse_dynamics_program(arm).lambdify("c")
    D = inverse_dynamics_derivatives(arm, form="program").lambdify("c")
    Q, V, A, _ = _states(n, 7)
    for q, v, a in zip(Q, V, A):
        got = np.asarray(D(q, v, a)).reshape(n, 2 * n)
        t = lambda q_, v_: np.asarray(tau(q_, v_, a), dtype=float).ravel()  # noqa: E731
        E = np.eye(n) * H
        num = np.column_stack([(t(q + e, v) - t(q - e, v)) / (2 * H) for e in E]
                              + [(t(q, v + e) - t(q, v - e)) / (2 * H) for e in E])
        _close(got, num, FD_TOL, f"{name} at q={q}")
    assert np.abs(got[:, :n]).max() > 1e-3 and np.abs(got[:, n:]).max() > 1e-3   # not vacuous


@pytest.mark.numeric
@pytest.mark.slow
@pytest.mark.parametrize("name", CHAINS)
def test_forward_dynamics_derivatives_match_central_differences(name):
    arm = CHAINS[name]()
    n = arm.dof
    fdd = forward_dynamics_derivatives(arm, backend="c")
    fd = fdd.forward
    Q, V, _, T = _states(n, 8)
    for q, v, tau in zip(Q, V, T):
        dq, dv, Minv = fdd(q, v, tau)
        E = np.eye(n) * H
        num_q = np.column_stack([(fd(q + e, v, tau) - fd(q - e, v, tau)) / (2 * H) for e in E])
        num_v = np.column_stack([(fd(q, v + e, tau) - fd(q, v - e, tau)) / (2 * H) for e in E])
        num_t = np.column_stack([(fd(q, v, tau + e) - fd(q, v, tau - e)) / (2 * H) for e in E])
        _close(dq, num_q, FD_TOL, f"{name} dq̈/dq")
        _close(dv, num_v, FD_TOL, f"{name} dq̈/dq̇")
        _close(Minv, num_t, FD_TOL, f"{name} dq̈/dτ")
        np.testing.assert_allclose(Minv @ fdd.mass_matrix(q), np.eye(n), atol=1e-9)


@pytest.mark.numeric
def test_forward_derivatives_batch_and_agree_with_one_state():
    arm = _random_chain(4, 3, "modified")
    n = arm.dof
    fdd = forward_dynamics_derivatives(arm)
    Q, V, _, T = _states(n, 9, count=6)
    out = fdd(Q.reshape(2, 3, n), V.reshape(2, 3, n), T.reshape(2, 3, n))
    assert [o.shape for o in out] == [(2, 3, n, n)] * 3
    for k in range(6):
        one = fdd(Q[k], V[k], T[k])
        for a, b in zip(out, one):
            np.testing.assert_allclose(a.reshape(6, n, n)[k], b, rtol=1e-12, atol=1e-12)
    assert [o.shape for o in fdd(Q[:3], V[0], T[0])] == [(3, n, n)] * 3   # broadcast
    dq, dv = fdd.inverse_dynamics_derivatives(Q, V, T)
    assert dq.shape == dv.shape == (6, n, n)


@pytest.mark.numeric
def test_friction_enters_as_viscous_only():
    """With friction, ∂τ/∂q̇ gains diag(F_v) and ∂τ/∂q nothing; the Coulomb jump is not differentiated."""
    arm = _random_chain(4, 3, "modified")
    n = arm.dof
    with_f = inverse_dynamics_derivatives(arm, form="program").lambdify()
    without = inverse_dynamics_derivatives(arm, form="program", friction=False).lambdify()
    Q, V, A, _ = _states(n, 10, count=5)
    diff = np.asarray(with_f(Q, V, A)) - np.asarray(without(Q, V, A))
    diff = diff.reshape(5, n, 2 * n)
    Fv_ = np.diag([float(d.viscous) for d in arm.drives])
    np.testing.assert_allclose(diff[:, :, :n], 0, atol=1e-12)
    np.testing.assert_allclose(diff[:, :, n:], np.broadcast_to(Fv_, (5, n, n)), atol=1e-12)


@pytest.mark.numeric
@pytest.mark.slow
def test_c_backend_gives_the_numpy_backend_numbers():
    arm = CHAINS["ur5"]()
    p = inverse_dynamics_derivatives(arm)
    Q, V, A, _ = _states(arm.dof, 11, count=20)
    np.testing.assert_allclose(np.asarray(p.lambdify("c")(Q, V, A)), np.asarray(p.lambdify("numpy")(Q, V, A)),
                               rtol=1e-10, atol=1e-10)


@pytest.mark.numeric
def test_bad_input_is_refused_clearly():
    with pytest.raises(InertiaError, match="inertia"):
        inverse_dynamics_derivatives(robots.planar_2r())
    with pytest.raises(InertiaError, match="inertia"):
        forward_dynamics_derivatives(robots.planar_2r())
    arm = robots.planar_2r().with_inertia("symbolic")
    with pytest.raises(ShapeError, match=r"q must have shape \(\.\.\., 2\).*not \(3,\)"):
        fdd = forward_dynamics_derivatives(robots.with_published_inertia(robots.planar_2r()))
        fdd(np.zeros(3), np.zeros(2), np.zeros(2))
    with pytest.raises(InputError, match="form must be 'auto', 'closed' or 'program', not 'nonsense'"):
        inverse_dynamics_derivatives(arm, form="nonsense")
    assert inverse_dynamics_derivatives_program(arm).shape == (2, 4)
    # a joint that moves no mass: M is singular, in the one-state path and in a batch
    rod = Body(1.0, com=(0.5, 0, 0), inertia=(0, 0, 0, 0.1, 0, 0.1))
    fdd = forward_dynamics_derivatives(robots.planar_2r().with_inertia([rod, Body(0, (0, 0, 0), (0,) * 6)]))
    for shape in ((2,), (3, 2)):
        with pytest.raises(InertiaError, match="not positive definite"):
            fdd(np.zeros(shape), np.zeros(shape), np.zeros(shape))
