"""Tier 1: the lecture's planar 3R propagation (eqs. 13–18), structural equality."""

import pytest
import sympy as sp
from sympy import cos, sin

from symkin import SerialChain, coordinates, dot, robots, time_derivative, omega_space
from symkin.core.simplification import trig_equal, trig_reduce_matrix

pytestmark = pytest.mark.symbolic

t1, t2, t3 = coordinates("theta_1:4")
td1, td2, td3 = dot((t1, t2, t3))
l1, l2, l3 = sp.symbols("l_1:4", positive=True)
s2, c2, s3, c3 = sin(t2), cos(t2), sin(t3), cos(t3)
s23, c23 = sin(t2 + t3), cos(t2 + t3)


@pytest.fixture(scope="module")
def vel():
    return robots.planar_3r().link_velocities()


def test_frame_1(vel):
    """Lecture, planar 3R, i = 1: ¹ω₁ = (0, 0, θ̇₁)ᵀ and ¹V₁ = 0."""
    assert vel[1].omega == sp.Matrix([0, 0, td1])
    assert vel[1].v == sp.zeros(3, 1)


def test_frame_2(vel):
    """i = 2: ²ω₂ = (0, 0, θ̇₁+θ̇₂)ᵀ, ²V₂ = (l₁s₂θ̇₁, l₁c₂θ̇₁, 0)ᵀ."""
    assert vel[2].omega == sp.Matrix([0, 0, td1 + td2])
    assert vel[2].v == sp.Matrix([l1 * s2 * td1, l1 * c2 * td1, 0])


def test_frame_3(vel):
    """i = 3: ³V₃ = ((l₁s₂₃ + l₂s₃)θ̇₁ + l₂s₃θ̇₂, (l₁c₂₃ + l₂c₃)θ̇₁ + l₂c₃θ̇₂, 0)ᵀ, as printed."""
    assert vel[3].omega == sp.Matrix([0, 0, td1 + td2 + td3])
    printed = sp.Matrix([(l1 * s23 + l2 * s3) * td1 + l2 * s3 * td2,
                         (l1 * c23 + l2 * c3) * td1 + l2 * c3 * td2, 0])
    assert vel[3].v == printed


def test_tool_frame(vel):
    """i = Tool: the printed ᵀᵒᵒˡV_Tool, angle sums kept (not expanded)."""
    printed = sp.Matrix([(l1 * s23 + l2 * s3) * td1 + l2 * s3 * td2,
                         (l1 * c23 + l2 * c3 + l3) * td1 + (l2 * c3 + l3) * td2 + l3 * td3, 0])
    assert vel[4].omega == sp.Matrix([0, 0, td1 + td2 + td3])
    assert vel[4].v == printed


def test_eq17_eq18_base_frame(vel):
    """Eqs. 17 and 18: ⁰ω_Tool and ⁰V_Tool in the printed form."""
    base = vel.base()
    assert base[4].omega == sp.Matrix([0, 0, td1 + td2 + td3])  # eq. 17
    s1, c1, s12, c12 = sin(t1), cos(t1), sin(t1 + t2), cos(t1 + t2)
    s123, c123 = sin(t1 + t2 + t3), cos(t1 + t2 + t3)
    eq18 = sp.Matrix([
        -l1 * s1 * td1 - l2 * s12 * (td1 + td2) - l3 * s123 * (td1 + td2 + td3),
        l1 * c1 * td1 + l2 * c12 * (td1 + td2) + l3 * c123 * (td1 + td2 + td3),
        0,
    ])
    assert base[4].v == eq18


def test_eq13_eq14_single_R_step():
    """Eqs. 13–14 for one R step with a twist α and offset a: symbolic ω and V of a 2-link arm."""
    q1, q2 = coordinates("q_1 q_2")
    a, al = sp.symbols("a alpha", real=True)
    ch = SerialChain.from_dh([{"theta": q1}, {"alpha": al, "a": a, "theta": q2}])
    v = ch.link_velocities()
    R21 = (sp.Matrix(ch.rotation(2, 1))).T
    w1 = sp.Matrix([0, 0, dot(q1)])
    O2 = sp.Matrix([a, 0, 0])
    expect_w = R21 * w1 + sp.Matrix([0, 0, dot(q2)])
    expect_v = R21 * (sp.zeros(3, 1) + w1.cross(O2))
    assert trig_equal(v[2].omega, expect_w)
    assert trig_equal(v[2].v, expect_v)


def test_eq15_eq16_prismatic_step():
    """Eqs. 15–16: a P joint adds ḋ ẑ to V and nothing to ω."""
    q1, d2 = coordinates("theta_1 d_2")
    ch = SerialChain.from_dh([{"theta": q1}, {"alpha": -sp.pi / 2, "d": d2}])
    v = ch.link_velocities()
    R21 = sp.Matrix(ch.rotation(2, 1)).T
    w1 = sp.Matrix([0, 0, dot(q1)])
    O2 = sp.Matrix(ch.origin(2, 1))
    assert v[2].omega == R21 * w1
    expect = R21 * w1.cross(O2) + sp.Matrix([0, 0, dot(d2)])
    assert trig_equal(v[2].v, expect)


@pytest.mark.parametrize("name", ["planar-2r", "planar-3r", "scara", "cylindrical", "spherical-wrist", "stanford", "puma560"])
def test_base_velocity_is_time_derivative_of_fk(name):
    """⁰V_i = d/dt ⁰O_i and ⁰ω_i = vee(Ṙ Rᵀ) of the FK rotation, symbolically, every frame."""
    ch = robots.get(name)
    base = ch.link_velocities().base()
    for i in range(ch.n_frames + 1):
        assert trig_equal(base[i].v, time_derivative(ch.origin(i))), i
        assert trig_equal(base[i].omega, omega_space(ch.rotation(i), check=False)), i


def test_standard_and_modified_dh_agree_for_the_same_arm():
    """The planar 3R written in standard DH gives the same tip FK and velocity."""
    std = SerialChain.from_dh([{"theta": t1, "a": l1}, {"theta": t2, "a": l2}, {"theta": t3, "a": l3}], "standard")
    mod = robots.planar_3r()
    assert trig_equal(std.origin(3), mod.origin(4))
    vs, vm = std.link_velocities().base()[3], mod.link_velocities().base()[4]
    assert trig_equal(vs.v, vm.v)


def test_joint_offset():
    """θ = q + π/2 works: the offset rotates the frame, the rate is still q̇."""
    q, = coordinates("q")
    ch = SerialChain.from_dh([{"theta": q + sp.pi / 2}, {"a": 1}])
    assert ch.coordinates == (q,)
    assert ch.origin(2) == sp.Matrix([-sin(q), cos(q), 0])
    assert ch.link_velocities()[1].omega == sp.Matrix([0, 0, dot(q)])


def test_transform_between_any_frames_composes():
    ch = robots.puma560()
    T = sp.Matrix(ch.transform(2)) * sp.Matrix(ch.transform(5, 2))
    assert trig_equal(T, ch.transform(5))
    Tinv = sp.Matrix(ch.transform(1, 4))
    assert trig_equal(Tinv * ch.transform(4, 1), sp.eye(4))


def test_chain_is_immutable_and_cached():
    ch = robots.planar_3r()
    with pytest.raises(AttributeError):
        ch.name = "x"
    assert ch.link_velocities() is ch.link_velocities()
    assert ch.subs().parameters == {}
    assert ch.subs().origin(4)[0] == cos(t1) + sp.Rational(4, 5) * cos(t1 + t2) + sp.Rational(3, 10) * cos(t1 + t2 + t3)


def test_simplify_hook_none_keeps_raw_products_but_same_value():
    ch = robots.planar_3r()
    raw = ch.link_velocities(simplify=None)
    assert raw[3].v != ch.link_velocities()[3].v
    assert trig_equal(raw[3].v, ch.link_velocities()[3].v)
