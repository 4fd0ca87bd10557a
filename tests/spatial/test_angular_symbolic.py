"""Tier 1: symbolic equality with the lecture's printed results (eqs. 3–12)."""

import pytest
import sympy as sp
from sympy import cos, sin

import symkin
from symkin import (
    EULER_SEQUENCES,
    Omega_L,
    Omega_R,
    coordinates,
    dot,
    euler,
    euler_rate_matrix,
    omega_body,
    omega_space,
    point_velocity,
    time_derivative,
)
from symkin.core.simplification import trig_reduce, trig_reduce_matrix

pytestmark = pytest.mark.symbolic

a, b, g = coordinates("alpha beta gamma")
ad, bd, gd = dot((a, b, g))


def test_eq5_zyz_matrix():
    """Eq. 5: the Z-Y-Z rotation matrix, entry by entry as printed."""
    ca, sa, cb, sb, cg, sg = cos(a), sin(a), cos(b), sin(b), cos(g), sin(g)
    printed = sp.Matrix([
        [ca * cb * cg - sa * sg, -ca * cb * sg - sa * cg, ca * sb],
        [sa * cb * cg + ca * sg, -sa * cb * sg + ca * cg, sa * sb],
        [-sb * cg, sb * sg, cb],
    ])
    assert euler("ZYZ", (a, b, g)) == printed


# Eq. 6, as printed: ω^s_x = γ̇ cos α sin β − β̇ sin α, ...
EQ6 = (gd * cos(a) * sin(b) - bd * sin(a),
       gd * sin(a) * sin(b) + bd * cos(a),
       gd * cos(b) + ad)
# Eq. 8, as printed: ω^b_x = −α̇ cos γ sin β + β̇ sin γ, ...
EQ8 = (-ad * cos(g) * sin(b) + bd * sin(g),
       ad * sin(b) * sin(g) + bd * cos(g),
       ad * cos(b) + gd)


@pytest.mark.parametrize("k", range(3))
def test_eq6_space_fixed_zyz_structural(k):
    """Eq. 6: the same terms as printed (structural equality, not a zero difference)."""
    w = omega_space(euler("ZYZ", (a, b, g)))
    assert w[k] == EQ6[k]
    assert sp.count_ops(w[k]) <= sp.count_ops(EQ6[k])


@pytest.mark.parametrize("k", range(3))
def test_eq8_body_fixed_zyz_structural(k):
    """Eq. 8: the same terms as printed."""
    w = omega_body(euler("ZYZ", (a, b, g)))
    assert w[k] == EQ8[k]
    assert sp.count_ops(w[k]) <= sp.count_ops(EQ8[k])


def test_eq3_eq7_matrices_are_exactly_skew_and_match_products():
    """Eqs. 3 and 7: Ω_R = Ṙ Rᵀ and Ω_L = Rᵀ Ṙ, exactly skew-symmetric."""
    R = euler("ZYZ", (a, b, g))
    Rd = time_derivative(R)
    OR, OL = Omega_R(R), Omega_L(R)
    assert OR == -OR.T and OL == -OL.T
    assert trig_reduce_matrix(Rd * R.T - OR) == sp.zeros(3, 3)
    assert trig_reduce_matrix(R.T * Rd - OL) == sp.zeros(3, 3)
    # eq. 3 layout: (1,2) entry is -ω_z^s, (1,3) is ω_y^s, (2,3) is -ω_x^s
    assert OR[0, 1] == -EQ6[2] and OR[0, 2] == EQ6[1] and OR[1, 2] == -EQ6[0]


@pytest.mark.parametrize("intrinsic", [True, False])
@pytest.mark.parametrize("seq", EULER_SEQUENCES)
def test_eq9_eq10_all_sequences(seq, intrinsic):
    """Eq. 9 (Ω_R = R Ω_L Rᵀ) and eq. 10 (ω^s = R ω^b), symbolically, all 24 cases."""
    R = euler(seq, (a, b, g), intrinsic)
    ws, wb = omega_space(R), omega_body(R)
    assert trig_reduce_matrix(R * wb - ws) == sp.zeros(3, 1)
    assert trig_reduce_matrix(R * Omega_L(R) * R.T - Omega_R(R)) == sp.zeros(3, 3)


@pytest.mark.parametrize("intrinsic", [True, False])
@pytest.mark.parametrize("frame", ["space", "body"])
@pytest.mark.parametrize("seq", EULER_SEQUENCES)
def test_euler_rate_matrix_equals_derivative_route(seq, frame, intrinsic):
    """E (built from the factors) times the rates equals vee(ṘRᵀ) / vee(RᵀṘ): two independent routes."""
    R = euler(seq, (a, b, g), intrinsic)
    E = euler_rate_matrix(seq, (a, b, g), frame, intrinsic)
    w = omega_space(R) if frame == "space" else omega_body(R)
    assert (E * sp.Matrix([ad, bd, gd])).applyfunc(sp.expand) == w.applyfunc(sp.expand)


def test_euler_rate_matrix_zyz_space_is_eq6():
    E = euler_rate_matrix("ZYZ", (a, b, g), "space")
    assert E == sp.Matrix([[0, -sin(a), cos(a) * sin(b)], [0, cos(a), sin(a) * sin(b)], [1, 0, cos(b)]])


@pytest.mark.parametrize("seq", EULER_SEQUENCES)
@pytest.mark.parametrize("intrinsic", [True, False])
def test_euler_singularities(seq, intrinsic):
    """det E = ±sin(middle) for proper Euler sequences, ±cos(middle) for Tait–Bryan."""
    (s,) = symkin.euler_singularities(seq, (a, b, g), intrinsic)
    if seq[0] == seq[2]:
        assert s.factor == sin(b) and s.values == sp.FiniteSet(0, sp.pi)
    else:
        assert s.factor == cos(b) and s.values == sp.FiniteSet(-sp.pi / 2, sp.pi / 2)
    E = euler_rate_matrix(seq, (a, b, g), "body", intrinsic)
    for v in s.values:
        assert sp.simplify(E.subs(b, v).det()) == 0


def test_eq11_eq12_point_velocity():
    """Eqs. 11–12: velocity of a point fixed in the body, space and body descriptions."""
    R = euler("ZYZ", (a, b, g))
    px, py, pz = sp.symbols("p_x p_y p_z", real=True)
    p = sp.Matrix([px, py, pz])
    v0 = point_velocity(R, p, "space")
    vi = point_velocity(R, p, "body")
    # d/dt (R ^i p) with ^i p constant
    assert trig_reduce_matrix(v0 - time_derivative(R * p)) == sp.zeros(3, 1)
    # ^i V_p = R^T ^0 V_p
    assert trig_reduce_matrix(R.T * v0 - vi) == sp.zeros(3, 1)


def test_rodrigues_matches_elementary_and_symbolic_axis():
    """rot(axis, θ) = exp([k]θ): a symbolic unit axis gives the textbook matrix."""
    t, = coordinates("theta")
    kx, ky, kz = sp.symbols("k_x k_y k_z", real=True)
    R = symkin.rot((kx, ky, kz), t)
    K = symkin.skew((kx, ky, kz))
    assert (R - (sp.eye(3) + sin(t) * K + (1 - cos(t)) * K * K)).applyfunc(sp.expand) == sp.zeros(3, 3)
    # exp of the skew matrix for a numeric axis, against SymPy's matrix exponential
    Rn = symkin.rot((0, 0, 1), t)
    assert Rn == symkin.rot_z(t)
    # ω of a fixed-axis rotation is the axis times the rate
    axis = sp.Matrix([1, 2, 2]) / 3
    w = omega_space(symkin.rot((1, 2, 2), t))
    assert (w - axis * dot(t)).applyfunc(sp.simplify) == sp.zeros(3, 1)


def test_time_derivative_treats_plain_symbols_as_constants():
    q, = coordinates("q")
    l = sp.Symbol("l", positive=True)
    assert time_derivative(l * cos(q)) == -l * sin(q) * dot(q)
    assert time_derivative(l) == 0
    assert time_derivative(dot(q) * q) == dot(dot(q)) * q + dot(q) ** 2


def test_rate_symbols_print_in_lecture_notation():
    t1, = coordinates("theta_1")
    d3, = coordinates("d_3")
    assert sp.latex(dot(t1)) == r"\dot{\theta}_{1}"
    assert sp.latex(dot(d3)) == r"\dot{d}_{3}"
    assert sp.latex(dot(dot(a))) == r"\ddot{\alpha}"
    assert sp.pretty(dot(t1)) == "θ̇₁"
    # rates are plain symbols: lambdify takes them as arguments
    f = sp.lambdify([t1, dot(t1)], dot(t1) * cos(t1))
    assert f(0.0, 2.0) == 2.0


def test_coordinates_are_independent_values_not_a_registry():
    """Two notebooks creating the same name get the same symbol, and nothing global changes."""
    (q1,) = coordinates("q")
    (q2,) = coordinates("q")
    assert q1 == q2 and dot(q1) == dot(q2)
    assert q1 != sp.Symbol("q", real=True)  # a plain symbol is a constant, not a coordinate
    assert time_derivative(sp.Symbol("q", real=True)) == 0
