"""A fixed tail of tool frames costs the closed forms nothing (issue 25.2), in three tiers.

* symbolic: on small arms with tilted, offset tails, every ``frame`` /
  ``point`` / ``link`` / ``task`` combination equals the full propagation
  through the tail (the path taken before the tail was reduced), entry by
  entry; the determinant of all six rows is the wrist's;
* numeric (seeded): the Panda's ``panda_hand`` / ``panda_hand_tcp`` and the
  UR5's ``tool0`` against the FD twist of the tip's forward kinematics;
* peer: the same tips against Pinocchio's frame Jacobians
  (``LOCAL_WORLD_ALIGNED`` for ⁰J, ``LOCAL`` for the tip's own frame; both
  ``[v; ω]`` as symkin's rows).
"""

import importlib.metadata
import xml.etree.ElementTree as ET
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from symkin import SerialChain, coordinates, robots
from symkin.core.coordinates import rate_coefficients
from symkin.core.simplification import is_trig_zero, matmul
from symkin.kinematics.tool_tail import moving_end, moving_part, reduced, tail_transform
from symkin.kinematics.velocities import link_velocities
from symkin.spatial.rotations import rot_x, rot_z
from support import chain_path

pytestmark = pytest.mark.symbolic

#: Jacobian entries of a snapped URDF against Pinocchio on the file as written (its pi/2 are 11-16 digits).
PEER_TOL = 1e-7
N_SAMPLES = 5


def _old(chain, j, N, p, names=None):
    """The Jacobian through the whole chain, tail included (no reduction): the rate coefficients in {j}."""
    vel = link_velocities(chain)[N]
    v = vel.v if p is None else vel.v + vel.omega.cross(sp.Matrix(p))
    Jv, Jw = rate_coefficients(v, chain.rates), rate_coefficients(vel.omega, chain.rates)
    if j != N:
        R = chain.rotation(N, j)
        Jv, Jw = matmul(R, Jv), matmul(R, Jw)
    M = sp.Matrix.vstack(Jv, Jw)
    return M if names is None else M.extract(names, list(range(M.cols)))


def _spatial_3r():
    t = coordinates("theta_1:4")
    a2, a3, d = sp.symbols("a_2 a_3 d_3", positive=True)
    arm = SerialChain.from_dh([{"theta": t[0]}, {"alpha": sp.pi / 2, "theta": t[1]},
                               {"a": a2, "d": d, "theta": t[2]}, {"a": a3}], name="rrr")
    R = matmul(rot_z(-sp.pi / 4), rot_x(sp.pi / 6))
    return arm.with_tool(R, (sp.Rational(1, 10), 0, sp.Rational(3, 20))).with_tool(rot_z(sp.pi / 3), (0, 0, 1), "TCP")


def _same(A, B):
    """Entry by entry, exactly (trigonometric polynomials modulo sin² + cos² = 1)."""
    A, B = sp.Matrix(A), sp.Matrix(B)
    return A.shape == B.shape and all(is_trig_zero(a - b) for a, b in zip(A, B))


@pytest.mark.parametrize("frame", [0, 2, 3, 5, 6])
@pytest.mark.parametrize("link", [3, 4, 6])
@pytest.mark.parametrize("point", [None, pytest.param((1, -2, sp.Rational(1, 2)), marks=pytest.mark.slow)])
def test_tail_equals_full_propagation(frame, link, point):
    arm = _spatial_3r()
    assert moving_end(arm) == 3 and arm.n_frames == 6
    J = arm.jacobian(frame=frame, point=point, link=link, form="closed")
    assert J.frame == frame and J.link == link and J.shape == (6, 3)
    assert _same(J.matrix, _old(arm, frame, link, point))


@pytest.mark.slow
@pytest.mark.parametrize("frame", [0, 6])
def test_tail_task_rows_and_planar(frame):
    arm = _spatial_3r()
    J = arm.jacobian(frame=frame, task="position", form="closed")
    assert J.row_names == ("v_x", "v_y", "v_z")
    assert _same(J.matrix, _old(arm, frame, 6, None, [0, 1, 2]))
    p3 = robots.planar_3r().with_tool(rot_z(sp.pi / 5), (1, 1, 0))
    assert _same(p3.jacobian(frame=frame if frame == 0 else p3.n_frames).matrix,
                 _old(p3, 0 if frame == 0 else p3.n_frames, p3.n_frames, None))


def test_reduction_uses_the_moving_part_only():
    arm = _spatial_3r()
    base, j, N, p, R = reduced(arm, 6, 6, None)
    assert base is moving_part(arm) and base.n_frames == 3 and (j, N) == (3, 3)
    T = tail_transform(arm, 6)
    assert p == T[:3, 3] and R == T[:3, :3].T
    assert reduced(arm, 2, 3, None)[0] is arm          # nothing in the tail: the chain itself
    puma = robots.puma560()
    assert moving_end(puma) == 6 and moving_part(puma).n_frames == 6 and moving_part(puma) is moving_part(puma)
    assert moving_part(puma).coordinates == puma.coordinates


@pytest.mark.slow
def test_singular_set_of_the_tail_is_the_wrists():
    puma = robots.puma560()
    tooled = puma.with_tool(rot_z(-sp.pi / 4), (0, sp.Rational(1, 10), sp.Rational(1, 5)))
    a, b = puma.singularities(), tooled.singularities()
    assert [str(c) for c in a] == [str(c) for c in b]
    assert sp.expand(a.determinant - b.determinant) == 0
    # the full six rows of the tool point: the same determinant, a twist transformation of determinant one
    J = tooled.jacobian(form="closed")
    assert sp.expand(J.det() - puma.jacobian(form="closed").det()) == 0


def test_fewer_rows_keep_the_tool_point():
    """A 3-joint position task depends on the point: the tail's singular set is the tool point's."""
    arm = _spatial_3r()
    s = arm.singularities(task="position")
    d = sp.Matrix(_old(arm, 0, 6, None, [0, 1, 2])).det()
    q = {c: v for c, v in zip(arm.coordinates, (0.3, 0.7, -1.1))}
    par = {s_: 1.3 for s_ in d.free_symbols if s_ not in arm.coordinates}
    assert abs(float(sp.sympify(s.determinant).subs({**q, **par})) - float(d.subs({**q, **par}))) < 1e-9


@pytest.mark.slow   # redundant position rows of a 6-joint arm: their minors and families, ~1.5 min each
@pytest.mark.parametrize("task", ["position", [0, 1, 2]])
def test_a_six_joint_tail_keeps_the_tool_point_for_fewer_rows(task):
    """Review finding: the wrist shortcut is for all six rows only; the position rows are the tool point's."""
    arm = robots.stanford().with_tool(offset=(0, 0, 1))
    rows = task if isinstance(task, list) else None
    task = None if rows is not None else task
    s = arm.singularities(task=task, rows=rows, gram=True)
    J = arm.jacobian(form="closed")                       # at the tool point, in {0}
    d = J.matrix[:3, :] * J.matrix[:3, :].T               # Gram determinant of the position rows (Cauchy-Binet)
    q = dict(zip(arm.coordinates, (0.3, 0.7, 0.45, -1.1, 0.9, 0.2)))
    par = {p: 0.8 for p in sp.Matrix(d).free_symbols | sp.sympify(s.determinant).free_symbols
           if p not in arm.coordinates}
    wrist = robots.stanford().singularities(task=task, rows=rows, gram=True)
    ours = float(sp.sympify(s.determinant).subs({**q, **par}))
    assert abs(ours - float(d.det().subs({**q, **par}))) < 1e-9 * max(1.0, abs(ours))
    assert abs(ours - float(sp.sympify(wrist.determinant).subs({**q, **par}))) > 1e-3   # the wrist's differ


# -- published tips --------------------------------------------------------------------------------

def _published(rel):
    dist = importlib.metadata.distribution("example-robot-data")
    hits = [f for f in dist.files or () if str(f).replace("\\", "/").endswith("robots/" + rel)]
    assert len(hits) == 1, rel
    return Path(dist.locate_file(hits[0]))


TIPS = [("panda_description/urdf/panda.urdf", "panda_hand"),
        ("panda_description/urdf/panda.urdf", "panda_hand_tcp"),
        ("ur_description/urdf/ur5_robot.urdf", "tool0")]


@lru_cache(maxsize=None)
def _tip(rel, tip):
    from symkin.io.urdf import from_urdf

    chain = from_urdf(_published(rel), tip=tip)
    J0, JN = chain.jacobian(form="closed"), chain.jacobian(frame=chain.n_frames, form="closed")
    return chain, J0.lambdify(), JN.lambdify()


def _joints(path):
    root = ET.parse(path).getroot()
    return {j.get("name"): {"type": j.get("type"), "parent": j.find("parent").get("link"),
                            "child": j.find("child").get("link")} for j in root.findall("joint")}


@pytest.mark.numeric
@pytest.mark.slow
@pytest.mark.parametrize("rel,tip", TIPS, ids=[t for _, t in TIPS])
def test_published_tip_against_fd(rel, tip, rng):
    chain, J0, _ = _tip(rel, tip)
    fk = sp.lambdify([chain.coordinates], chain.transform(chain.n_frames))
    h = 1e-6
    for q in rng.uniform(-np.pi, np.pi, (N_SAMPLES, chain.dof)):
        qd = rng.normal(size=chain.dof)
        Tp, Tm = np.array(fk(q + h * qd), float), np.array(fk(q - h * qd), float)
        v = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
        W = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ np.array(fk(q), float)[:3, :3].T
        w = np.array([W[2, 1], W[0, 2], W[1, 0]])
        assert np.allclose(np.asarray(J0(q), float) @ qd, np.r_[v, w], atol=1e-6)


@pytest.mark.peer
@pytest.mark.slow
@pytest.mark.parametrize("rel,tip", TIPS, ids=[t for _, t in TIPS])
def test_published_tip_against_pinocchio(rel, tip, rng):
    import pinocchio as pin   # test extra: a hard requirement, never skipped
    path = _published(rel)
    chain, J0, JN = _tip(rel, tip)
    model = pin.buildModelFromUrdf(str(path))
    data = model.createData()
    names = [jn for jn in chain_path(_joints(path), tip) if _joints(path)[jn]["type"] != "fixed"]
    assert len(names) == chain.dof
    fid = model.getFrameId(tip)
    for q in rng.uniform(-np.pi, np.pi, (N_SAMPLES, chain.dof)):
        qp = pin.neutral(model)
        for name, qi in zip(names, q):
            jm = model.joints[model.getJointId(name)]
            if jm.nq == 2:   # continuous joints: (cos, sin)
                qp[jm.idx_q:jm.idx_q + 2] = np.cos(qi), np.sin(qi)
            else:
                qp[jm.idx_q] = qi
        cols = [model.joints[model.getJointId(n)].idx_v for n in names]
        pin.computeJointJacobians(model, data, qp)
        pin.updateFramePlacements(model, data)
        world = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)[:, cols]
        local = pin.getFrameJacobian(model, data, fid, pin.LOCAL)[:, cols]
        assert np.allclose(np.asarray(J0(q), float), world, atol=PEER_TOL)
        assert np.allclose(np.asarray(JN(q), float), local, atol=PEER_TOL)


@pytest.mark.parametrize("frame", [0, -1])
def test_hessian_and_jdot_of_a_tail(frame):
    """J̇ and ∂J/∂q go through the reduced Jacobian: they are its derivatives, in a tail frame too."""
    arm = robots.planar_3r().with_tool(rot_x(sp.pi / 3), (sp.Rational(1, 2), 1, 0))
    k = arm.check_index(frame)
    J = arm.jacobian(frame=k, form="closed")
    H = arm.hessian(frame=k, form="closed")
    assert H.shape == (J.cols, 6, J.cols)
    for j, q in enumerate(arm.coordinates):
        assert _same(sp.Matrix(6, J.cols, lambda r, c: H[j, r, c]), J.matrix.diff(q))
    Jd = arm.jacobian_dot(frame=k, form="closed")
    expected = sum((J.matrix.diff(q) * q.rate for q in arm.coordinates), sp.zeros(*J.shape))
    assert _same(Jd.matrix, expected)
