"""Tier 3: peer -- the regressor against Pinocchio's ``computeJointTorqueRegressor``, column by column.

``order="pinocchio"`` is ``Inertia.toDynamicParameters`` per joint frame
(``m, m c, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz`` about the frame's origin).
The columns match only where the two models' joint frames are the same:
``support.pinocchio_dynamics.build_dynamics_model`` puts a DH row's
``TransZ(d)`` after the joint (symkin before it: they commute for a
revolute joint but move the frame's origin along its axis), so here the
Pinocchio model is built from symkin's own split ``pre · motion · post``
(``JointModelRevoluteUnaligned``/``PrismaticUnaligned``, Pinocchio's
coordinate the joint value ``θ = c q + o``, so ``Y_q = c Y_θ`` row-wise);
against ``build_dynamics_model`` the products ``Y π`` (each side its own
``π``) are compared instead. The published URDFs (the arms
``test_urdf_inertials_pinocchio`` reads, its file lookup reused) load in
Pinocchio with their own joint frames, a URDF joint's frame being its child
link's, which is symkin's moving frame: there the columns are compared
directly, on Pinocchio's model reduced to symkin's branch (off-branch joints,
the fingers, locked at 0 and their bodies lumped, as ``from_urdf`` does), and
``Y π`` (symkin's ``π`` of the file's inertials) against ``pin.rnea``.
"""

import numpy as np
import pytest

import pinocchio as pin  # test extra: a hard requirement, never skipped
from symkin import robots
from symkin.dynamics.regressor import regressor, standard_parameters
from symkin.robots.inertials import with_published_inertia
from symkin.io.urdf import from_urdf
from support.pinocchio_dynamics import build_dynamics_model, frames_model, random_affine_chain, random_inertia
from test_urdf_inertials_pinocchio import ARMS as URDF_ARMS, IDS as URDF_IDS, _exact_text, _published

pytestmark = [pytest.mark.peer, pytest.mark.slow]

N_STATES = 200
TOL = 1e-10


def own_frames_model(chain):
    """Pinocchio's model with symkin's joint frames, and each joint's ``(coordinate index, c, o)``."""
    return frames_model(chain, bodies=False)


def _arms():
    out = [with_published_inertia(getattr(robots, n)(numeric=True))
           for n in ("planar_2r", "planar_3r", "puma560", "ur5", "panda")]
    rng = np.random.default_rng(27)
    out += [random_inertia(random_affine_chain(n, seed, conv), rng, gravity=tuple(rng.normal(size=3) * 5))
            for n, seed, conv in ((5, 11, "modified"), (7, 12, "standard"), (8, 13, "modified"))]
    return out


ARMS = _arms()


@pytest.mark.parametrize("arm", ARMS, ids=[a.name for a in ARMS])
def test_columns_match_pinocchio(arm, rng):
    model, rows = own_frames_model(arm)
    data = model.createData()
    Y = regressor(arm, form="program", order="pinocchio", symbolic_inertia=True).lambdify()
    n = arm.dof
    for q, qd, qdd in zip(*(rng.uniform(-np.pi, np.pi, (N_STATES, n)) for _ in range(3))):
        th = np.array([c * q[k] + o for k, c, o in rows])
        thd = np.array([c * qd[k] for k, c, _ in rows])
        thdd = np.array([c * qdd[k] for k, c, _ in rows])
        theirs = pin.computeJointTorqueRegressor(model, data, th, thd, thdd)
        G = np.zeros((len(rows), n))
        for r, (k, c, _) in enumerate(rows):
            G[r, k] = c
        theirs = G.T @ theirs
        ours = np.asarray(Y(q, qd, qdd))
        assert ours.shape == theirs.shape
        assert np.allclose(ours, theirs, rtol=0, atol=TOL * max(1.0, np.abs(theirs).max()))


@pytest.mark.parametrize("arm", ARMS, ids=[a.name for a in ARMS])
def test_products_match_pinocchio_dh_model(arm, rng):
    """Against ``build_dynamics_model`` (its own frames): ``Y π`` of each side with its own ``π``, and rnea."""
    model, G = build_dynamics_model(arm)
    data = model.createData()
    pip = np.concatenate([model.inertias[j].toDynamicParameters() for j in range(1, model.njoints)])
    pi = np.array(standard_parameters(arm, order="pinocchio").vector, float).ravel()
    Y = regressor(arm, form="program", order="pinocchio", symbolic_inertia=True).lambdify()
    for q, qd, qdd in zip(*(rng.uniform(-np.pi, np.pi, (N_STATES, arm.dof)) for _ in range(3))):
        theirs = G.T @ (pin.computeJointTorqueRegressor(model, data, G @ q, G @ qd, G @ qdd) @ pip)
        ours = np.asarray(Y(q, qd, qdd)) @ pi
        assert np.allclose(ours, theirs, rtol=0, atol=TOL * max(1.0, np.abs(theirs).max()))


def _urdf_pair(rel, tip):
    """symkin's chain of the published URDF and Pinocchio's model of the same file reduced to its branch."""
    path = _published(rel)
    chain = from_urdf(path, tip=tip)
    full = pin.buildModelFromXML(_exact_text(path, chain.snapped))
    names = [s.joint_name for s in chain.steps if s.joint.variable is not None]
    drop = [full.getJointId(n) for n in full.names[1:] if n not in names]
    model = pin.buildReducedModel(full, drop, pin.neutral(full)) if drop else full
    assert list(model.names[1:]) == names and model.nv == chain.dof
    for step in chain.steps:      # θ = q on each joint: Pinocchio's coordinates are symkin's
        j = step.joint
        if j.moves is not None:
            assert j.coefficient == 1 and j.value.subs(j.driver, 0) == 0
    return chain, model, names


def _pin_q(model, names, q):
    out = pin.neutral(model)
    for name, x in zip(names, q):
        j = model.joints[model.getJointId(name)]
        if j.nq == 2:   # continuous: (cos, sin)
            out[j.idx_q:j.idx_q + 2] = np.cos(x), np.sin(x)
        else:
            out[j.idx_q] = x
    return out


@pytest.mark.parametrize("rel,tip", URDF_ARMS, ids=URDF_IDS)
def test_published_urdf_columns_and_products_match_pinocchio(rel, tip, rng):
    chain, model, names = _urdf_pair(rel, tip)
    data = model.createData()
    Y = regressor(chain, form="program", order="pinocchio", symbolic_inertia=True).lambdify()
    pi = np.array(standard_parameters(chain, order="pinocchio").vector, float).ravel()
    assert pi.shape == (10 * chain.dof,) and np.abs(pi).max() > 0
    for q, qd, qdd in zip(*(rng.uniform(-np.pi, np.pi, (N_STATES, chain.dof)) for _ in range(3))):
        pq = _pin_q(model, names, q)
        theirs = pin.computeJointTorqueRegressor(model, data, pq, qd, qdd)
        ours = np.asarray(Y(q, qd, qdd))
        assert ours.shape == theirs.shape
        assert np.allclose(ours, theirs, rtol=0, atol=TOL * max(1.0, np.abs(theirs).max()))
        tau = pin.rnea(model, data, pq, qd, qdd)
        assert np.allclose(ours @ pi, tau, rtol=0, atol=TOL * max(1.0, np.abs(tau).max()))
