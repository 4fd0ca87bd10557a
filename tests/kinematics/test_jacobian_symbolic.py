"""Tier 1: Jacobians, singular sets and statics in closed form."""

import pytest
import sympy as sp
from sympy import cos, sin

from symkin import FrameIndexError, ShapeError, UnknownSequenceError, coordinates, dot, robots, time_derivative
from symkin.kinematics.jacobian import compact_jacobian
from symkin.kinematics.singular_chain import determinant
from symkin.core.simplification import trig_equal

pytestmark = pytest.mark.symbolic

t1, t2, t3 = coordinates("theta_1:4")
l1, l2, l3 = sp.symbols("l_1:4", positive=True)


def test_planar_3r_jacobian_closed_form():
    """Columns of ⁰J are the rate coefficients of eq. 18 and eq. 17."""
    J = robots.planar_3r().jacobian().matrix
    s1, s12, s123 = sin(t1), sin(t1 + t2), sin(t1 + t2 + t3)
    c1, c12, c123 = cos(t1), cos(t1 + t2), cos(t1 + t2 + t3)
    expected = sp.Matrix([
        [-l1 * s1 - l2 * s12 - l3 * s123, -l2 * s12 - l3 * s123, -l3 * s123],
        [l1 * c1 + l2 * c12 + l3 * c123, l2 * c12 + l3 * c123, l3 * c123],
        [0, 0, 0], [0, 0, 0], [0, 0, 0], [1, 1, 1],
    ])
    assert J == expected


def test_planar_3r_det_position_part():
    """det of the (v_x, v_y, ω_z) rows = l₁ l₂ s₂, in any frame."""
    ch = robots.planar_3r()
    for frame in (0, 2, 4):
        assert ch.jacobian(frame=frame).det() == l1 * l2 * sin(t2)
    assert [str(s) for s in ch.singularities()] == ["sin(theta_2) = 0  (theta_2 = 0, pi)"]


def test_jacobian_times_rates_is_propagated_velocity():
    """By construction V_N = J q̇; also equal to d/dt of the FK position."""
    for name in ("planar-3r", "scara", "stanford", "puma560"):
        ch = robots.get(name)
        N = ch.n_frames
        J = ch.jacobian(frame=N).matrix
        vel = ch.link_velocities()[N]
        tw = J * sp.Matrix(ch.rates)
        assert trig_equal(tw[:3, 0], vel.v) and trig_equal(tw[3:, 0], vel.omega)
        J0 = ch.jacobian(frame=0).matrix
        assert trig_equal(J0[:3, :] * sp.Matrix(ch.rates), time_derivative(ch.origin(N)))


def test_puma560_singular_factors():
    """PUMA 560: wrist s₅ = 0, elbow a₃s₃ + d₄c₃ = 0, shoulder a₂c₂ + a₃c₂₃ − d₄s₂₃ = 0."""
    a2, a3, d3, d4 = sp.symbols("a_2 a_3 d_3 d_4", positive=True)
    t = coordinates("theta_1:7")
    factors = {s.factor for s in robots.puma560().singularities()}
    assert factors == {
        sin(t[4]),
        a3 * sin(t[2]) + d4 * cos(t[2]),
        a2 * cos(t[1]) + a3 * cos(t[1] + t[2]) - d4 * sin(t[1] + t[2]),
    }


def test_puma560_wrist_frame_jacobian_is_block_triangular_and_cheap():
    ch = robots.puma560()
    J3 = compact_jacobian(ch)
    assert J3.frame == 3
    assert J3.matrix[:3, 3:].is_zero_matrix
    assert sp.count_ops(J3.matrix) < sp.count_ops(ch.jacobian(frame=0).matrix) / 3
    d, how = determinant(J3)
    assert how == "det J of the full rows (v_x, v_y, v_z, omega_x, omega_y, omega_z)"
    assert trig_equal(d, determinant(ch.jacobian(frame=0))[0])  # frame-invariant


def test_stanford_and_scara_singular_sets():
    d3, = coordinates("d_3")
    t = coordinates("theta_1:7")
    st = {s.factor for s in robots.stanford().singularities()}
    assert st == {d3, sin(t[1]), sin(t[4])}
    assert {s.factor for s in robots.scara().singularities()} == {sin(t[1])}


def test_deficient_task_uses_gram_determinant():
    """A 3-joint positioning arm asked about the full twist: Gram det(JᵀJ) of its non-zero rows."""
    J = robots.cylindrical().jacobian()
    d, how = determinant(J, task="full")
    assert "Gram det(JᵀJ)" in how and "fewer joints than rows" in how
    assert d.free_symbols  # a real condition, not a constant
    d3, how3 = determinant(J)  # the default task: its position rows, square
    assert how3 == "det J of the position rows (v_x, v_y, v_z)" and d3.free_symbols


def test_redundant_chain_uses_maximal_minors():
    q = coordinates("q_1:5")
    from symkin import SerialChain
    ch = SerialChain.from_dh([{"theta": q[0]}, {"a": 1, "theta": q[1]}, {"a": 1, "theta": q[2]},
                              {"a": 1, "theta": q[3]}, {"a": 1}])  # planar 4R: redundant in (x, y, φ)
    d, how = determinant(ch.jacobian())
    assert "maximal 3x3 minors" in how and len(d) == 4
    assert all(trig_equal(m, sp.Matrix(ch.jacobian().matrix).extract([0, 1, 5], list(c)).det())
               for m, c in zip(d, [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)]))


def test_point_jacobian():
    """A point p fixed in the last frame: V_p = V_N + ω × p."""
    ch = robots.planar_2r()
    p = (sp.Rational(1, 2), 0, 0)
    J = ch.jacobian(frame=0, point=p).matrix
    tip = ch.transform(3) * sp.Matrix([*p, 1])
    assert trig_equal(J[:3, :] * sp.Matrix(ch.rates), time_derivative(tip[:3, 0]))


def test_intermediate_link_jacobian_has_zero_columns_beyond_it():
    J = robots.puma560().jacobian(link=3, frame=0).matrix
    assert J[:, 3:].is_zero_matrix and not J[:, :3].is_zero_matrix


def test_analytical_jacobian_zyx_planar():
    Ja = robots.planar_3r().analytical_jacobian("ZYX")
    assert Ja.matrix[:3, :] == robots.planar_3r().jacobian().matrix[:3, :]
    assert [str(s) for s in Ja.extra_singularities] == ["cos(phi_2) = 0  (phi_2 = -pi/2, pi/2)"]
    # Z-Y-X rates of a planar rotation about z: only phi_1 moves
    assert Ja.matrix[3, :] == sp.Matrix([[1, 1, 1]])


def test_analytical_jacobian_relation_to_geometric():
    """E · (Euler-angle rows of J_a) equals the angular rows of J."""
    from symkin import euler_rate_matrix
    ch = robots.stanford()
    Ja = ch.analytical_jacobian("ZYZ")
    E = sp.Matrix(euler_rate_matrix("ZYZ", Ja.angles, "space"))
    from symkin.core.simplification import is_trig_zero
    diff = E * Ja.matrix[3:, :] - Ja.geometric.matrix[3:, :]
    assert all(is_trig_zero(sp.fraction(sp.together(e))[0]) for e in diff)
    # and the Euler rows are not just copies of the angular rows
    assert Ja.matrix[3:, :] != Ja.geometric.matrix[3:, :]


def test_statics_two_methods_agree_symbolically_planar_3r():
    f = sp.symbols("f_x f_y f_z", real=True)
    n = sp.symbols("n_x n_y n_z", real=True)
    ch = robots.planar_3r()
    for frame in (None, 0, 2):
        tj = ch.joint_forces(f, n, frame=frame, method="jacobian")
        tp = ch.joint_forces(f, n, frame=frame, method="propagation")
        assert trig_equal(tj, tp)
    # in {0}: τ₃ = l₃(-f_x s₁₂₃ + f_y c₁₂₃) + n_z
    t0 = ch.joint_forces(f, n, frame=0)
    assert trig_equal(t0[2], l3 * (-f[0] * sin(t1 + t2 + t3) + f[1] * cos(t1 + t2 + t3)) + n[2])


def test_statics_prismatic_joint_force():
    d3, = coordinates("d_3")
    ch = robots.cylindrical()
    tau = ch.joint_forces((0, 0, 1), (0, 0, 0))  # push along the last z axis
    assert tau[2] == 1


@pytest.mark.parametrize("bad", [dict(frame=9), dict(frame=-8), dict(link=7)])
def test_jacobian_frame_out_of_range(bad):
    with pytest.raises(FrameIndexError, match="out of range"):
        robots.puma560().jacobian(**bad)


def test_bad_point_and_wrench_shapes():
    ch = robots.planar_3r()
    with pytest.raises(ShapeError, match="point must have 3 components"):
        ch.jacobian(point=(1, 2))
    with pytest.raises(ShapeError, match="force must have 3 components"):
        ch.joint_forces((1, 2, 3, 4), (0, 0, 0))
    with pytest.raises(ShapeError, match="moment must have 3 components"):
        ch.joint_forces((1, 2, 3), (0, 0))
    with pytest.raises(ValueError, match="method"):
        ch.joint_forces((1, 2, 3), (0, 0, 0), method="magic")


def test_analytical_jacobian_unknown_sequence():
    with pytest.raises(UnknownSequenceError):
        robots.planar_3r().analytical_jacobian("ZZX")
