"""Manipulability on the task rows, the inverse reused, the base-frame inverse, the form for a tilted arm.

Tier 2 (numbers, seeded RNG):

* ``InverseVelocity.manipulability`` and ``symkin.manipulability`` are one
  measure, Yoshikawa's ``√det(J_t J_tᵀ)`` of the task rows, computed here by
  hand in numpy from rows named in the test: deficient arms in the six-row
  twist (the planar 2R, whose ``√det(J Jᵀ)`` of all six rows is 0 at every
  configuration, and the planar 3R), arms redundant in their task (a planar
  4R, the 20-axis snake's program) or in the full twist (the Panda, a random
  7-axis chain), and a two-axis shoulder whose task has more rows than
  joints (there the measure is ``√det(J_tᵀ J_t)``).
* Its gradient equals central differences of the measure on the same arms,
  and, for the numpy function alone, for a matrix function with a known
  derivative, wide and tall; at a singular configuration it is finite.
* ``joint_rates(at=)`` after ``inverse_jacobian()`` reuses the chain's
  inverse (the derivation is counted through monkeypatch, never timed), and
  remembers where there is none.
* ``inverse_jacobian(frame=0)`` equals the compact frame's inverse times
  ``diag({}^c_0R, {}^c_0R)`` at random configurations, and its simplifier
  only ever sees polynomials (the adjugate), never quotients by ``det J``.
* ``form="auto"`` takes the program form for Baxter's left arm (7 axes, a
  π/4 shoulder mount) and keeps the closed form for the catalogue arms.
"""

import importlib.metadata
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import symkin
import symkin.kinematics.inverse
from symkin import SerialChain, coordinates, robots
from symkin.model.form import prefers_program
from symkin.robots.random_chains import random_dh_chain
from symkin.kinematics.statics import manipulability, manipulability_gradient

from support import EXACT_TOL
from support import NUMERIC_SLOW_ARMS

pytestmark = pytest.mark.numeric

ROWS = ("v_x", "v_y", "v_z", "omega_x", "omega_y", "omega_z")
#: Central differences of the measure: step and agreement (O(h²) ≈ 1e-12 relative, plus rounding / h).
FD_H = 1e-6
FD_AGREE = 1e-7


def _planar(n):
    """An n-axis planar arm, all axes along ẑ (unit links), tool at the tip: redundant in (v_x, v_y, ω_z) for n > 3."""
    q = coordinates(f"theta_1:{n + 1}")
    rows = [{"theta": q[0]}] + [{"a": 1, "theta": qi} for qi in q[1:]] + [{"a": 1, "name": "Tool"}]
    return SerialChain.from_dh(rows, name=f"planar-{n}r")


def _shoulder():
    """Two perpendicular axes (α₁ = π/2, a₁ = 1) and a unit tool: every twist row non-zero, more rows than joints."""
    q1, q2 = coordinates("theta_1 theta_2")
    rows = [{"theta": q1}, {"alpha": sp.pi / 2, "a": 1, "theta": q2}, {"a": 1, "name": "Tool"}]
    return SerialChain.from_dh(rows, name="shoulder-2r")


#: (id, chain maker, the task rows by hand)
ARMS = [
    ("planar_2r", lambda: robots.planar_2r(numeric=True), ("v_x", "v_y")),
    ("planar_3r", lambda: robots.planar_3r(numeric=True), ("v_x", "v_y", "omega_z")),
    ("planar_4r", lambda: _planar(4), ("v_x", "v_y", "omega_z")),
    ("shoulder2r", lambda: _shoulder(), ROWS),     # 2 joints, 6 non-zero rows: √det(J_tᵀ J_t)
    ("random7", lambda: random_dh_chain(7, seed=4, numeric=True), ROWS),
    ("panda", lambda: robots.panda(numeric=True), ROWS),
    ("snake20", lambda: robots.snake20(numeric=True), ("v_x", "v_y", "omega_z")),
]
IDS = [a[0] for a in ARMS]
#: ARMS for parametrize, the long arms slow.
ARM_CASES = [pytest.param(*a[1:], marks=pytest.mark.slow) if a[0] in NUMERIC_SLOW_ARMS else a[1:] for a in ARMS]


def _by_hand(J, names):
    """√det(J_t J_tᵀ) of the named rows (√det(J_tᵀ J_t) when they outnumber the joints), with numpy's det."""
    Jt = J[..., [ROWS.index(r) for r in names], :]
    if Jt.shape[-2] <= Jt.shape[-1]:
        return np.sqrt(np.linalg.det(Jt @ np.swapaxes(Jt, -1, -2)))
    return np.sqrt(np.linalg.det(np.swapaxes(Jt, -1, -2) @ Jt))


def _configurations(dof, rng, k):
    return rng.uniform(-np.pi, np.pi, (k, dof))


@pytest.mark.parametrize("make, names", ARM_CASES, ids=IDS)
def test_manipulability_is_the_task_rows_measure(make, names, rng):
    arm = make()
    iv = arm.inverse_velocity(backend="numpy")
    assert iv.task == names and [ROWS[i] for i in iv.task_rows] == list(names)
    Q = _configurations(arm.dof, rng, 20)
    J = iv.jacobian(Q)
    hand = _by_hand(J, names)
    assert hand.min() > 1e-3            # regular configurations: a measure that is 0 everywhere fails here
    w = iv.manipulability(Q)
    assert w.shape == (20,)
    np.testing.assert_allclose(w, hand, rtol=1e-10, atol=EXACT_TOL)
    # the numpy function, on the same rows three ways: by name, by index, the rows alone
    np.testing.assert_allclose(manipulability(J, task=names), hand, rtol=1e-10, atol=EXACT_TOL)
    np.testing.assert_allclose(symkin.manipulability(J, rows=iv.task_rows), w, rtol=0, atol=EXACT_TOL)
    np.testing.assert_allclose(manipulability(J[:, list(iv.task_rows)]), w, rtol=0, atol=EXACT_TOL)


def test_planar_2r_manipulability_is_l1_l2_abs_sin_theta2(rng):
    """Yoshikawa's closed form for the 2R: w = l_1 l_2 |s_2| (l_1 = l_2 = 1 here), 0 on θ_2 = 0, π only."""
    iv = robots.planar_2r(numeric=True).inverse_velocity(backend="numpy")
    Q = _configurations(2, rng, 50)
    np.testing.assert_allclose(iv.manipulability(Q), np.abs(np.sin(Q[:, 1])), rtol=0, atol=EXACT_TOL)
    J = iv.jacobian(Q)
    assert np.abs(np.linalg.det(J @ np.swapaxes(J, -1, -2))).max() < 1e-20   # why the six-row twist is wrong


def _central_differences(f, q):
    return np.array([(f(q + FD_H * e) - f(q - FD_H * e)) / (2 * FD_H) for e in np.eye(len(q))])


@pytest.mark.parametrize("make, names", ARM_CASES, ids=IDS)
def test_manipulability_gradient_is_the_central_difference(make, names, rng):
    arm = make()
    iv = arm.inverse_velocity(backend="numpy")
    Q = _configurations(arm.dof, rng, 4)
    G = iv.manipulability_gradient(Q)
    assert G.shape == (4, arm.dof)
    for q, g in zip(Q, G):
        fd = _central_differences(lambda x: _by_hand(iv.jacobian(x), names), q)
        assert np.abs(fd).max() > 1e-3          # the measure does change: a zero gradient fails
        np.testing.assert_allclose(g, fd, rtol=0, atol=FD_AGREE)


@pytest.mark.parametrize("m, n", [(3, 5), (4, 4), (5, 2)], ids=["wide", "square", "tall"])
def test_numpy_gradient_of_a_known_matrix_function(m, n, rng):
    """J(q) = A + Σ_j sin(q_j) B_j, so H_j = cos(q_j) B_j: the numpy functions alone, every shape."""
    A, B = rng.normal(size=(m, n)), rng.normal(size=(n, m, n))

    def J(q):
        return A + np.einsum("...j,jrc->...rc", np.sin(q), B)

    def H(q):
        return np.cos(q)[..., :, None, None] * B

    Q = rng.uniform(-1, 1, (3, n))
    w = manipulability(J(Q))
    k = min(m, n)
    Jq = J(Q)
    gram = Jq @ np.swapaxes(Jq, -1, -2) if m <= n else np.swapaxes(Jq, -1, -2) @ Jq
    np.testing.assert_allclose(w, np.sqrt(np.linalg.det(gram)), rtol=1e-10)
    assert w.shape == (3,) and gram.shape[-1] == k
    G = manipulability_gradient(J(Q), H(Q))
    for q, g in zip(Q, G):
        np.testing.assert_allclose(g, _central_differences(lambda x: manipulability(J(x)), q), rtol=0,
                                   atol=FD_AGREE * max(1.0, float(manipulability(J(q)))))


def test_gradient_is_finite_at_a_singular_configuration():
    """θ_2 = 0: w = |s_2| has a kink; the gradient is that of one side, ±(0, l_1 l_2 c_2) = ±(0, 1), never an error."""
    iv = robots.planar_2r(numeric=True).inverse_velocity(backend="numpy")
    q = np.array([0.4, 0.0])
    assert iv.manipulability(q) < 1e-12
    g = iv.manipulability_gradient(q)
    np.testing.assert_allclose(np.abs(g), [0.0, 1.0], rtol=0, atol=1e-9)
    # rank two short: every product of the other singular values has a zero in it, so the gradient is 0
    H = np.random.default_rng(1).normal(size=(3, 2, 3))
    np.testing.assert_array_equal(manipulability_gradient(np.zeros((2, 3)), H), 0.0)


def test_task_and_rows_are_checked():
    J = np.zeros((3, 2))
    with pytest.raises(symkin.errors.ShapeError, match="six-row twist"):
        manipulability(J, task=("v_x",))
    with pytest.raises(ValueError, match="not both"):
        manipulability(np.zeros((6, 2)), task=("v_x",), rows=[0])
    with pytest.raises(ValueError, match="each index once"):
        manipulability(J, rows=[0, 0])
    with pytest.raises(ValueError, match="row indices"):
        manipulability(J, rows=["v_x"])
    with pytest.raises(symkin.errors.ShapeError, match=r"H must be \(\.\.\., 2, 3, 2\)"):
        manipulability_gradient(J, np.zeros((2, 6, 2)))


# ---------------------------------------------------------------------------
# joint_rates reuses the chain's inverse
# ---------------------------------------------------------------------------

@pytest.fixture
def derivations(monkeypatch):
    """Every derivation of a closed-form inverse (symkin.kinematics.inverse._inverse, behind the store), as (frame, task)."""
    calls = []
    original = symkin.kinematics.inverse._inverse

    def counting(chain, frame=None, task=None):
        calls.append((frame, task))
        return original(chain, frame, task)

    monkeypatch.setattr(symkin.kinematics.inverse, "_inverse", counting)
    return calls


def test_joint_rates_after_inverse_jacobian_does_not_rederive(derivations, rng):
    arm = robots.planar_3r()
    arm.inverse_jacobian()
    assert derivations == [(None, None)]
    f_J = arm.jacobian().lambdify()
    rows = [ROWS.index(r) for r in ("v_x", "v_y", "omega_z")]
    for _ in range(4):
        q = rng.uniform(-np.pi, np.pi, 3)
        q[1] = rng.uniform(0.3, 2.8)                      # off s_2 = 0
        V = rng.normal(size=3)
        qd = arm.joint_rates(V, at=dict(zip(arm.coordinates, q)))
        np.testing.assert_allclose(f_J(q)[rows] @ qd, V, atol=1e-10)
    assert derivations == [(None, None)]
    arm.joint_rates(V, frame=1, at=dict(zip(arm.coordinates, q)))   # another frame: derived once, then reused
    arm.joint_rates(V, frame=1, at=dict(zip(arm.coordinates, q)))
    assert derivations == [(None, None), (1, None)]


@pytest.mark.slow  # a redundant arm's closed form is refused only after it is derived (2 s)
def test_joint_rates_remember_that_there_is_no_closed_form(derivations, rng):
    """The Panda (7 axes): no square inverse; the least-squares rates, and the refusal is not derived again."""
    arm = robots.panda(numeric=True)
    f_J = arm.jacobian().lambdify()
    for _ in range(3):
        q, V = rng.uniform(-2, 2, 7), rng.normal(size=6)
        qd = arm.joint_rates(V, at=dict(zip(arm.coordinates, q)))
        np.testing.assert_allclose(f_J(q) @ qd, V, atol=1e-9)
    assert derivations == [(None, None)]
    with pytest.raises(ValueError, match="not square"):
        arm.inverse_jacobian()
    with pytest.raises(ValueError, match="not square"):
        arm.joint_rates(V)                                # symbolic rates: there is no closed form to give
    assert derivations == [(None, None)]


# ---------------------------------------------------------------------------
# The base-frame inverse, from the compact frame's
# ---------------------------------------------------------------------------

@pytest.mark.slow  # closed-form inverses of 6-axis arms in two frames
@pytest.mark.parametrize("name", ["puma560", "stanford"])
def test_base_frame_inverse_is_the_rotated_compact_inverse(name, monkeypatch, rng):
    arm = robots.get(name)
    Jc = arm.inverse_jacobian()
    assert Jc.frame != 0
    seen = []
    original = symkin.kinematics.inverse.simplify_with  # every simplification inverse.py asks for goes through it

    def watching(simplifier, M, *args, **kw):
        seen.extend(sp.ImmutableMatrix(M))
        return original(simplifier, M, *args, **kw)

    monkeypatch.setattr(symkin.kinematics.inverse, "simplify_with", watching)
    J0 = arm.inverse_jacobian(frame=0)
    coords = set(arm.coordinates)
    assert seen and not [e for e in seen if sp.denom(sp.together(e)).free_symbols & coords], \
        "the simplifier was handed a quotient by det J"
    assert J0.frame == 0 and J0.row_names == Jc.row_names and J0.singular == Jc.singular
    f0, fc = J0.lambdify(), Jc.lambdify()
    params = list(arm.parameters)
    f_R = sp.lambdify([arm.coordinates, params], arm.rotation(0, Jc.frame), "numpy")
    f_J = arm.jacobian(frame=0, form="closed").lambdify()
    for _ in range(5):
        q = rng.uniform(-np.pi, np.pi, 6)
        R = np.asarray(f_R(q, [float(arm.parameters[p]) for p in params]), dtype=float)   # ^c_0R
        np.testing.assert_allclose(f0(q), fc(q) @ np.kron(np.eye(2), R), rtol=1e-10, atol=1e-10)
        np.testing.assert_allclose(f0(q) @ f_J(q), np.eye(6), atol=1e-8)


# ---------------------------------------------------------------------------
# The form auto picks
# ---------------------------------------------------------------------------

def _baxter_left_arm():
    from symkin.io.robot_file import from_urdf

    dist = importlib.metadata.distribution("example-robot-data")   # test-only dependency
    hits = [f for f in dist.files or () if str(f).replace("\\", "/").endswith("robots/baxter_description/urdf/baxter.urdf")]
    assert len(hits) == 1, hits
    return from_urdf(Path(dist.locate_file(hits[0])), tip="left_gripper")


@pytest.mark.slow  # Baxter's URDF: its 7-axis program, J-dot and Hessian against differences of its FK
def test_auto_takes_the_program_for_baxter_and_the_closed_form_for_the_catalogue(rng):
    arm = _baxter_left_arm()
    assert arm.dof == 7 and prefers_program(arm)
    J = arm.jacobian()
    assert J.form == "program" and arm.jacobian_dot().form == "program" and arm.hessian().form == "program"
    # the program is the derivative of the pose (central differences of the FK)
    fk = sp.lambdify([arm.coordinates], arm.transform(arm.n_frames), "numpy")
    f_J = J.lambdify()
    for q in rng.uniform(-np.pi, np.pi, (3, 7)):
        R = np.asarray(fk(q), float)[:3, :3]
        cols = []
        for e in np.eye(7):
            dT = (np.asarray(fk(q + 1e-6 * e), float) - np.asarray(fk(q - 1e-6 * e), float)) / 2e-6
            W = dT[:3, :3] @ R.T
            cols.append(np.r_[dT[:3, 3], W[2, 1], W[0, 2], W[1, 0]])
        np.testing.assert_allclose(f_J(q), np.array(cols).T, atol=1e-8)
    for name in robots.CLOSED_FORM:
        for numeric in (False, True):
            assert not prefers_program(robots.get(name, numeric=numeric)), name


def test_a_tilt_counts_as_two_joints():
    q = coordinates("q_1:8")

    def chain(n, tilted):
        rows = [{"theta": q[0]}] + [{"alpha": sp.pi / 2, "a": 1, "theta": qi} for qi in q[1:n]]
        for i in tilted:
            rows[i]["alpha"] = sp.pi / 4
        return SerialChain.from_dh(rows + [{"a": 1, "alpha": sp.pi / 3, "name": "Tool"}])  # a tool's tilt: harmless

    assert not prefers_program(chain(7, []))
    assert prefers_program(chain(7, [3]))          # 7 + 2 = PROGRAM_DOF
    assert not prefers_program(chain(6, [3]))      # 6 + 2: a few seconds closed
    assert prefers_program(chain(6, [2, 4]))       # 6 + 4
    assert not prefers_program(chain(3, [1, 2]))
