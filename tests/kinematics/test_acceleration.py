"""Accelerations, J̇, J̇ q̇ and the Hessian (symkin.kinematics.accelerations, symkin.kinematics.jacobian_derivatives, symkin.kinematics.derivative_programs).

Tier 1: the planar 3R worked by hand -- its link accelerations, J̇, J̇ q̇
and one Hessian block written out here -- and ``V̇ = J q̈ + J̇ q̇``
symbolically. Tier 2: for the catalogue, J̇ against central differences of
J along a trajectory, the Hessian against differences of J, ``V̇ = J q̈ +
J̇ q̇`` numerically, J̇ in another frame against differences of that
frame's J, and the program forms against the closed forms (a 20-axis chain
against differences of its own program J). Seeded random states.
"""

import numpy as np
import pytest
import sympy as sp
from sympy import cos, sin

from symkin import robots
from symkin.core.program import Program
from symkin.robots.random_chains import random_dh_chain
from symkin.core.results import ArrayResult
from symkin.core.simplification import trig_equal

from support import NUMERIC_SLOW_ARMS, slow_when

pytestmark = pytest.mark.numeric

ARMS = ["planar_3r", "puma560", "ur5", "stanford", "scara", "panda"]


def _planar3r():
    arm = robots.planar_3r()
    t1, t2, t3 = arm.coordinates
    d1, d2, d3 = (q.rate for q in arm.coordinates)
    a1, a2, a3 = (q.rate.rate for q in arm.coordinates)
    l1, l2, l3 = sorted(arm.parameters, key=str)
    return arm, (t1, t2, t3), (d1, d2, d3), (a1, a2, a3), (l1, l2, l3)


# ---------------------------------------------------------------------------
# Tier 1: by hand
# ---------------------------------------------------------------------------

def test_planar_3r_link_accelerations_by_hand():
    """ω̇_3 = θ̈_1 + θ̈_2 + θ̈_3; the origin of {3} (the end of l_2) differentiated twice, by hand, in {0}."""
    arm, (t1, t2, t3), (d1, d2, d3), (a1, a2, a3), (l1, l2, l3) = _planar3r()
    acc = arm.link_accelerations()
    assert list(acc[3].omega_dot) == [0, 0, a1 + a2 + a3]
    ax = -l1 * (sin(t1) * a1 + cos(t1) * d1**2) - l2 * (sin(t1 + t2) * (a1 + a2) + cos(t1 + t2) * (d1 + d2)**2)
    ay = l1 * (cos(t1) * a1 - sin(t1) * d1**2) + l2 * (cos(t1 + t2) * (a1 + a2) - sin(t1 + t2) * (d1 + d2)**2)
    base = acc.base()[3].v_dot
    assert trig_equal(base, sp.Matrix([ax, ay, 0]))
    # in its own frame {3}: rotated by -(θ_1 + θ_2 + θ_3)
    R = sp.Matrix([[cos(t1 + t2 + t3), -sin(t1 + t2 + t3), 0], [sin(t1 + t2 + t3), cos(t1 + t2 + t3), 0], [0, 0, 1]])
    assert trig_equal(acc[3].v_dot, R.T * sp.Matrix([ax, ay, 0]))
    assert acc[0].v_dot.is_zero_matrix and "LinkAccelerations" in repr(acc)


def test_planar_3r_jacobian_dot_and_rates_by_hand():
    arm, (t1, t2, t3), (d1, d2, d3), _, (l1, l2, l3) = _planar3r()
    s = [sin(t1), sin(t1 + t2), sin(t1 + t2 + t3)]
    c = [cos(t1), cos(t1 + t2), cos(t1 + t2 + t3)]
    w = [d1, d1 + d2, d1 + d2 + d3]
    L = [l1, l2, l3]
    # J's first rows: -Σ_{k≥i} l_k s_k and Σ_{k≥i} l_k c_k; each term's angle turns at w_k
    Jd_hand = sp.Matrix(2, 3, lambda r, i: sum((-L[k] * c[k] if r == 0 else -L[k] * s[k]) * w[k] for k in range(i, 3)))
    Jd = arm.jacobian_dot(task="planar")
    assert Jd.row_names == ("v_x", "v_y", "omega_z")
    assert trig_equal(Jd[:2, :], Jd_hand) and Jd[2, :].is_zero_matrix
    rates = arm.jacobian_dot_rates(task="planar")
    assert trig_equal(rates[:2, :], Jd_hand * sp.Matrix([d1, d2, d3])) and rates[2] == 0
    assert rates.shape == (3, 1) and Jd.form == "closed"


def test_planar_3r_hessian_block_by_hand():
    """∂J/∂θ_2: every column's terms from l_2 on turn, the first column's l_1 term does not."""
    arm, (t1, t2, t3), _, _, (l1, l2, l3) = _planar3r()
    H = arm.hessian(task="planar")
    assert isinstance(H, ArrayResult) and H.shape == (3, 3, 3)
    s12, c12 = sin(t1 + t2), cos(t1 + t2)
    s123, c123 = sin(t1 + t2 + t3), cos(t1 + t2 + t3)
    col = sp.Matrix([-l2 * c12 - l3 * c123, -l2 * s12 - l3 * s123, 0])
    col3 = sp.Matrix([-l3 * c123, -l3 * s123, 0])
    assert trig_equal(H[1].tomatrix(), sp.Matrix.hstack(col, col, col3))
    assert H == H.array and hash(H) == hash(H.array) and type(H + H).__name__ == "ImmutableDenseNDimArray"


def test_acceleration_is_j_qddot_plus_jdot_qdot_symbolically():
    """V̇ = J q̈ + J̇ q̇ for the tool frame of the planar 3R and of the PUMA 560, in {0}."""
    for name in ("planar_3r", "puma560"):
        arm = robots.get(name)
        N = arm.n_frames
        qdd = sp.Matrix([q.rate.rate for q in arm.coordinates])
        lhs = arm.link_accelerations().base()[N].twist_dot
        rhs = arm.jacobian().matrix * qdd + arm.jacobian_dot_rates().matrix
        assert trig_equal(lhs, rhs), name
        assert trig_equal(arm.jacobian_dot().matrix * sp.Matrix(arm.rates), arm.jacobian_dot_rates())


# ---------------------------------------------------------------------------
# Tier 2: numbers
# ---------------------------------------------------------------------------

def _states(arm, rng, n):
    half = np.array([np.pi if k == "R" else 0.5 for k in arm.kinds if k in ("R", "P")])
    return [(rng.uniform(-1, 1, len(half)) * half, rng.normal(size=len(half)), rng.normal(size=len(half)))
            for _ in range(n)]


@pytest.mark.parametrize("name", slow_when(ARMS, NUMERIC_SLOW_ARMS))
def test_jacobian_dot_is_the_derivative_along_a_trajectory(name, rng):
    arm = robots.get(name, numeric=True)
    J = arm.jacobian().lambdify()
    Jd = arm.jacobian_dot().lambdify()
    J3, Jd3 = arm.jacobian(frame=3).lambdify(), arm.jacobian_dot(frame=3).lambdify()
    h = 1e-6
    for q, qd, qdd in _states(arm, rng, 10):
        # q(t) = q + qd t + qdd t²/2: dJ/dt at t = 0 needs only qd
        fd = (J(q + h * qd + h * h / 2 * qdd) - J(q - h * qd + h * h / 2 * qdd)) / (2 * h)
        np.testing.assert_allclose(Jd(q, qd), fd, atol=1e-7)
        fd3 = (J3(q + h * qd) - J3(q - h * qd)) / (2 * h)
        np.testing.assert_allclose(Jd3(q, qd), fd3, atol=1e-7)


@pytest.mark.parametrize("name", slow_when(ARMS, NUMERIC_SLOW_ARMS))
def test_hessian_is_the_derivative_of_j(name, rng):
    arm = robots.get(name, numeric=True)
    J, H = arm.jacobian().lambdify(), arm.hessian().lambdify()
    J2, H2 = arm.jacobian(frame=2).lambdify(), arm.hessian(frame=2).lambdify()
    h = 1e-6
    for q, qd, _ in _states(arm, rng, 5):
        Hq, H2q = H(q), H2(q)
        assert Hq.shape == (arm.dof, 6, arm.dof)
        for j in range(arm.dof):
            e = np.zeros(arm.dof)
            e[j] = h
            np.testing.assert_allclose(Hq[j], (J(q + e) - J(q - e)) / (2 * h), atol=1e-7)
            np.testing.assert_allclose(H2q[j], (J2(q + e) - J2(q - e)) / (2 * h), atol=1e-7)
        # J̇ = Σ_j H_j q̇_j
        np.testing.assert_allclose(np.einsum("jri,j->ri", Hq, qd), arm.jacobian_dot().lambdify()(q, qd), atol=1e-12)


@pytest.mark.parametrize("name", slow_when(ARMS, NUMERIC_SLOW_ARMS))
def test_accelerations_are_j_qddot_plus_jdot_qdot_numerically(name, rng):
    """The outward acceleration propagation (own frame {N}, rotated into {0} numerically) against J q̈ + J̇ q̇."""
    import symkin

    arm = robots.get(name, numeric=True)
    N = arm.n_frames
    acc = arm.link_accelerations()[N].twist_dot
    args = (arm.coordinates, arm.rates, tuple(q.rate.rate for q in arm.coordinates))
    f = symkin.lambdify(list(args), acc.matrix, params=arm.parameters)
    R = symkin.lambdify([arm.coordinates], arm.rotation(N), params=arm.parameters)
    J, Jdq = arm.jacobian().lambdify(), arm.jacobian_dot_rates().lambdify()
    for q, qd, qdd in _states(arm, rng, 20):
        own = f(q, qd, qdd)
        base = np.concatenate([R(q) @ own[:3], R(q) @ own[3:]])
        np.testing.assert_allclose(base, J(q) @ qdd + Jdq(q, qd), atol=1e-11)


@pytest.mark.slow  # J-dot and Hessian programs of 6-axis arms against their closed forms (seconds each)
@pytest.mark.parametrize("name", ["puma560", "ur5", "stanford"])
def test_programs_equal_the_closed_forms(name, rng):
    arm = robots.get(name, numeric=True)
    for what, args in (("jacobian_dot", 2), ("jacobian_dot_rates", 2), ("hessian", 1)):
        for frame in (0, 3):
            P = getattr(arm, what)(frame=frame, form="program")
            C = getattr(arm, what)(frame=frame, form="closed")
            assert isinstance(P, Program) and P.form == "program" and C.form == "closed"
            fp, fc = P.lambdify(), C.lambdify()
            for q, qd, _ in _states(arm, rng, 5):
                x = (q, qd)[:args]
                np.testing.assert_allclose(fp(*x).reshape(fc(*x).shape), fc(*x), atol=1e-12)


@pytest.mark.slow  # J-dot of a 20-axis program against differences
def test_twenty_axis_jacobian_dot_program_is_the_derivative_of_its_jacobian(rng):
    ch = random_dh_chain(20, seed=6, numeric=True)
    assert ch.jacobian_dot().form == "program"   # auto: a long chain
    J, Jd, H = ch.jacobian().lambdify(), ch.jacobian_dot().lambdify(), ch.hessian().lambdify()
    Jdq = ch.jacobian_dot_rates().lambdify()
    h = 1e-6
    for _ in range(3):
        q, qd = rng.uniform(-np.pi, np.pi, 20), rng.normal(size=20)
        np.testing.assert_allclose(Jd(q, qd), (J(q + h * qd) - J(q - h * qd)) / (2 * h), atol=1e-6)
        np.testing.assert_allclose(Jdq(q, qd), Jd(q, qd) @ qd, atol=1e-10)
        np.testing.assert_allclose(np.einsum("jri,j->ri", H(q), qd), Jd(q, qd), atol=1e-10)


# ---------------------------------------------------------------------------
# Bad input
# ---------------------------------------------------------------------------

def test_bad_input_gets_clear_errors():
    from symkin import SerialChain

    still = SerialChain.from_dh([dict(alpha=0, a=1, d=0, theta=0, joint="fixed")], name="bracket")
    with pytest.raises(ValueError, match="bracket has no moving joint"):
        still.link_accelerations()
    arm = robots.puma560()
    with pytest.raises(ValueError, match="form must be"):
        arm.jacobian_dot(form="fast")
    with pytest.raises(ValueError, match="point, link and task need form='closed'"):
        arm.hessian(form="program", task="position")
    # a fixed-only tail (tool frames) is fine: the tool frame's J̇ is that of its point
    tool = robots.planar_3r()
    assert tool.links[-1].kind == "fixed" and tool.jacobian_dot().shape == (6, 3)


@pytest.mark.slow  # compiles and exports J-dot and Hessian programs
def test_compiled_and_exported_like_every_result(rng):
    """J̇ q̇ and the Hessian through the C backend equal the numpy backend; both export as C and Python."""
    from symkin.core.code_export import c_code, python_code

    arm = robots.puma560(numeric=True)
    Jdq, H = arm.jacobian_dot_rates(), arm.hessian()
    Q, V = rng.uniform(-3, 3, (40, 6)), rng.normal(size=(40, 6))
    np.testing.assert_allclose(Jdq.lambdify(backend="c")(Q, V), Jdq.lambdify()(Q, V), atol=1e-12)
    np.testing.assert_allclose(Jdq.lambdify(backend="c")(Q[0], V[0]), Jdq.lambdify()(Q[0], V[0]), atol=1e-12)
    hc, hn = H.lambdify(backend="c"), H.lambdify()
    assert hc(Q).shape == (40, 6, 6, 6)
    np.testing.assert_allclose(hc(Q), hn(Q), atol=1e-12)
    src, header = c_code("puma_jdq", [arm.coordinates, arm.rates], Jdq, arm.parameters)
    assert "puma_jdq_batch" in header and "sin(" in src
    namespace = {}
    exec(python_code("puma_jdq", [arm.coordinates, arm.rates], Jdq, arm.parameters), namespace)
    np.testing.assert_allclose(np.array(namespace["puma_jdq"](list(Q[1]), list(V[1]))).ravel(),
                               Jdq.lambdify()(Q[1], V[1]).ravel(), atol=1e-12)
    # and a program: the 20-axis J̇ q̇ in C
    ch = random_dh_chain(20, seed=2, numeric=True)
    P = ch.jacobian_dot_rates()
    q, qd = rng.uniform(-3, 3, 20), rng.normal(size=20)
    np.testing.assert_allclose(P.lambdify(backend="c")(q, qd), P.lambdify()(q, qd), atol=1e-11)


@pytest.mark.parametrize("name, kwargs", [("scara", dict(link=2, frame=4)),
                                          pytest.param("stanford", dict(frame=5, link=3, point=(0.1, -0.2, 0.3)),
                                                       marks=pytest.mark.slow),
                                          ("planar_3r", dict(point=(0.1, 0.2, 0.3), frame=1))])
def test_a_point_on_an_earlier_link_described_in_a_later_frame(name, kwargs, rng):
    """Joints beyond the point's link still turn the frame of description: J̇ and H against differences."""
    arm = robots.get(name, numeric=True)
    J = arm.jacobian(form="closed", **kwargs).lambdify()
    Jd, H = arm.jacobian_dot(form="closed", **kwargs).lambdify(), arm.hessian(form="closed", **kwargs).lambdify()
    h = 1e-6
    for q, qd, _ in _states(arm, rng, 4):
        np.testing.assert_allclose(Jd(q, qd), (J(q + h * qd) - J(q - h * qd)) / (2 * h), atol=1e-7)
        for j, e in enumerate(np.eye(arm.dof) * h):
            np.testing.assert_allclose(H(q)[j], (J(q + e) - J(q - e)) / (2 * h), atol=1e-7)


def test_in_frame_of_an_in_frame_is_the_direct_one():
    arm = robots.scara()
    acc = arm.link_accelerations()
    N = arm.n_frames
    assert trig_equal(acc.base().in_frame(2)[N].twist_dot, acc.in_frame(2)[N].twist_dot)
    vel = arm.link_velocities()
    assert trig_equal(vel.base().in_frame(2)[N].twist, vel.in_frame(2)[N].twist)
