"""Lecture-notation LaTeX: planar 3R and Z-Y-Z results against expected strings."""

import pytest
import sympy as sp
from sympy import cos, sin

import symkin
from symkin import coordinates, dot, euler, latex, omega_body, omega_space, robots
from symkin.core.latex import LectureLatexPrinter, compact_index, quantity

pytestmark = pytest.mark.symbolic

t1, t2, t3 = coordinates("theta_1:4")
a, b, g = coordinates("alpha beta gamma")


def test_planar_3r_frame_3_velocity():
    """³V₃ prints as on the slide: (l₁s₂₃ + l₂s₃)θ̇₁ + l₂s₃θ̇₂."""
    v = robots.planar_3r().link_velocities()[3].v
    assert latex(v) == (
        r"\begin{pmatrix}(l_{1} s_{23} + l_{2} s_{3}) \dot{\theta}_{1} + l_{2} s_{3} \dot{\theta}_{2}"
        r"\\(l_{1} c_{23} + l_{2} c_{3}) \dot{\theta}_{1} + l_{2} c_{3} \dot{\theta}_{2}\\0\end{pmatrix}"
    )


def test_eq18_latex():
    """Eq. 18: -l₁s₁θ̇₁ - l₂s₁₂(θ̇₁+θ̇₂) - l₃s₁₂₃(θ̇₁+θ̇₂+θ̇₃)."""
    v = robots.planar_3r().link_velocities().base()[4].v
    assert latex(v[0]) == (
        r"- l_{1} s_{1} \dot{\theta}_{1} - l_{2} s_{12} (\dot{\theta}_{1} + \dot{\theta}_{2})"
        r" - l_{3} s_{123} (\dot{\theta}_{1} + \dot{\theta}_{2} + \dot{\theta}_{3})"
    )


def test_zyz_eq5_eq6_eq8_latex():
    R = euler("ZYZ", (a, b, g))
    assert latex(R[0, 2]) == r"c_{\alpha} s_{\beta}"
    assert latex(R[2, 2]) == r"c_{\beta}"
    ws, wb = omega_space(R), omega_body(R)
    assert latex(ws[0]) == r"- s_{\alpha} \dot{\beta} + c_{\alpha} s_{\beta} \dot{\gamma}"
    assert latex(ws[2]) == r"\dot{\alpha} + c_{\beta} \dot{\gamma}"
    assert latex(wb[2]) == r"c_{\beta} \dot{\alpha} + \dot{\gamma}"


def test_compact_false_is_plain_sympy():
    e = cos(t1) * dot(t1)
    assert latex(e, compact=False) == sp.latex(e)


def test_powers_and_fallbacks():
    assert latex(cos(t1) ** 2) == "c_{1}^{2}"
    # a difference is abbreviated like a sum (issue 25.3); a multiple has no compact name: SymPy's form
    assert latex(sin(t1 - t2)) == r"s_{1-2}"
    assert latex(sin(2 * t1)) == r"\sin{(2 \theta_{1})}"
    # a plain Symbol without subscript: c_{x}
    x = sp.Symbol("x", real=True)
    assert latex(cos(x)) == "c_{x}"


def test_compact_index():
    q = coordinates("q_1 q_10")
    assert compact_index(q[0] + q[1]) == "1,10"
    assert compact_index(t1 + t2 + t3) == "123"
    assert compact_index(dot(t1)) is None


def test_quantities():
    assert quantity("R", "i") == "{}^{0}_{i}[R]"
    assert quantity("omega", "i") == r"{}^{i}\omega_{i}"
    assert quantity("V", "i") == r"{}^{i}\mathbf{V}_{i}"
    assert quantity("Omega_R", "i") == r"{}^{0}_{i}[\Omega]_R"
    assert quantity("omega_s") == r"\omega^{s}" and quantity("omega_b") == r"\omega^{b}"
    with pytest.raises(ValueError, match="unknown quantity"):
        quantity("X", 1)
    with pytest.raises(ValueError, match="letters and digits"):
        quantity("V", "a}b")


@pytest.mark.parametrize("name,expected", [
    ("a{b", r"\mathrm{a\{b}"),
    ("x\\y", r"\mathrm{x\backslash{}y}"),
    ("p$q", r"\mathrm{p\$q}"),
    ("m%n", r"\mathrm{m\%n}"),
    ("\\input{x}", r"\mathrm{\backslash{}input\{x\}}"),
    ("a}\\write18{", r"\mathrm{a\}\backslash{}write18\{}"),
    ("q_1%", r"q_{\mathrm{1\%}}"),
])
def test_hostile_symbol_names_are_escaped(name, expected):
    assert latex(sp.Symbol(name)) == expected


def test_unprintable_objects():
    with pytest.raises(TypeError, match="cannot print an object of type dict"):
        latex({"a": 1})
    with pytest.raises(TypeError):
        symkin.Derivation("t").equation("x", object())


def test_printer_has_no_global_state():
    p1, p2 = LectureLatexPrinter(), LectureLatexPrinter()
    p1.doprint(cos(t1))
    assert p1.used and not p2.used
    assert sp.latex(cos(t1)) == r"\cos{\left(\theta_{1} \right)}"  # SymPy itself untouched


def test_repr_latex_of_results():
    vel = robots.planar_3r().link_velocities()
    tex = vel._repr_latex_()
    assert tex.startswith("$$") and tex.endswith("$$")
    assert r"{}^{\mathrm{Tool}}\mathbf{V}_{\mathrm{Tool}}" in tex and r"{}^{3}\omega_{3}" in tex


def test_a_decimal_coefficient_comes_first_as_a_rational_one_does():
    # decimal documents of URDF robots (issue 25.3): "0.0823 c_5", not "c_5 · 0.0823"
    t5, = symkin.coordinates("theta_5")
    assert symkin.latex(sp.Float(0.0823) * sp.cos(t5)) == "0.0823 c_{5}"
    assert symkin.latex(-sp.Float(0.0823) * sp.cos(t5) * sp.sin(t5)) == "- 0.0823 c_{5} s_{5}"
