r"""Jupyter display in the lecture's notation (issue 12, "Jupyter").

Every symkin result shows itself through ``_repr_latex_`` in the lecture's
notation under its name; plain SymPy expressions stay plain and show in it
after ``symkin.init_printing()``.
"""

from __future__ import annotations

import contextlib
import re

import pytest
import sympy as sp
from sympy import cos, sin

import symkin
from symkin import robots
from symkin.report.jupyter import init_printing, lecture_latex, lecture_printer
from symkin.parallel import four_bar
from symkin.core.latex import quantity
from symkin.core.results import MatrixResult
from symkin.core.singular_sets import SingularFamily, Singularity

pytestmark = pytest.mark.symbolic

ZYZ = "alpha beta gamma"


def _R(seq="ZYZ"):
    return symkin.euler(seq, symkin.coordinates(ZYZ))


def _fx():
    return sp.symbols("f_x f_y", real=True)


def _family():
    t2, t4 = symkin.coordinates("theta_2 theta_4")
    return SingularFamily((Singularity(sp.sin(t2), 1, (t2,)), Singularity(t4, 1, (t4,))), "wrist")


# name -> (factory, pieces that must appear in _repr_latex_); every case must print compactly
CASES = {
    "jacobian": (lambda: robots.planar_3r().jacobian(), [r"{}^{0}[J] = ", "s_{123}", "c_{12}"]),
    "jacobian-frame": (lambda: robots.planar_3r().jacobian(frame=3), [r"{}^{3}[J] = ", "s_{23}"]),
    "analytical": (lambda: robots.planar_2r().analytical_jacobian("ZYX"), [r"{}^{0}[J]_{a} = ", "s_{12}"]),
    "link-omega": (lambda: robots.planar_3r().link_velocities()[3].omega,
                   [r"{}^{3}\omega_{3} = ", r"\dot{\theta}_{3}"]),
    "link-V": (lambda: robots.planar_3r().link_velocities()[3].v, [r"{}^{3}\mathbf{V}_{3} = ", "s_{23}"]),
    "link-V-base": (lambda: robots.planar_3r().link_velocities().base()[3].v,
                    [r"{}^{0}\mathbf{V}_{3} = ", "s_{12}"]),
    "link-twist": (lambda: robots.planar_2r().link_velocities().base()[2].twist,
                   [r"{}^{0}\mathbf{t}_{2} = ", "l_{1} c_{1}"]),
    "frame-velocity": (lambda: robots.planar_3r().link_velocities()[3],
                       [r"\begin{aligned}", r"{}^{3}\omega_{3} &= ", r"{}^{3}\mathbf{V}_{3} &= ", "s_{23}"]),
    "frame-velocity-base": (lambda: robots.planar_3r().link_velocities().base()[4],
                            [r"{}^{0}\omega_{\mathrm{Tool}} &= ", r"{}^{0}\mathbf{V}_{\mathrm{Tool}} &= ",
                             "s_{123}"]),
    "link-velocities": (lambda: robots.planar_3r().link_velocities(),
                        [r"{}^{1}\omega_{1} &= ", r"{}^{2}\mathbf{V}_{2} &= ", r"{}^{3}\mathbf{V}_{3} &= ",
                         r"{}^{\mathrm{Tool}}\mathbf{V}_{\mathrm{Tool}} &= ", "s_{23}"]),
    "omega-space": (lambda: symkin.omega_space(_R()), [r"{}^{0}\omega_{i}^{s} = ", r"c_{\alpha} s_{\beta}"]),
    "omega-body": (lambda: symkin.omega_body(_R()), [r"{}^{0}\omega_{i}^{b} = ", r"s_{\beta} s_{\gamma}"]),
    "Omega_R": (lambda: symkin.Omega_R(_R()), [r"{}^{0}_{i}[\Omega]_R = ", r"c_{\beta} \dot{\gamma}"]),
    "Omega_L": (lambda: symkin.Omega_L(_R()), [r"{}^{0}_{i}[\Omega]_L = ", r"c_{\beta} \dot{\alpha}"]),
    "Omega_R-raw": (lambda: symkin.Omega_R(_R(), simplify=None), [r"{}^{0}_{i}[\Omega]_R = ", r"s_{\alpha}"]),
    "euler-rate-space": (lambda: symkin.euler_rate_matrix("ZYZ", symkin.coordinates(ZYZ)),
                         [r"[E_s] = ", r"c_{\alpha} s_{\beta}"]),
    "euler-rate-body": (lambda: symkin.euler_rate_matrix("ZYX", symkin.coordinates(ZYZ), "body"),
                        [r"[E_b] = ", r"c_{\beta}"]),
    "point-velocity-space": (lambda: symkin.point_velocity(_R(), (1, 0, 0)), [r"{}^{0}\mathbf{V}_{p} = ", "c_{"]),
    "point-velocity-body": (lambda: symkin.point_velocity(_R(), (1, 0, 0), "body"),
                            [r"{}^{i}\mathbf{V}_{p} = ", r"c_{\beta} \dot{\alpha}"]),
    "joint-forces": (lambda: robots.planar_2r().joint_forces((*_fx(), 0), (0, 0, 0), frame=0),
                     [r"\boldsymbol{\tau} = ", "s_{12}"]),
    "singular-set": (lambda: robots.planar_3r().singularities(), [r"\begin{gathered}", "s_{2} = 0"]),
    "singularity": (lambda: robots.planar_3r().singularities()[0], [r"s_{2} = 0 \quad (\theta_{2} = 0, \pi)"]),
    "singular-family": (_family, [r"s_{2} = 0", r"\;\wedge\; \theta_{4} = 0"]),
}


def _balanced(tex: str) -> bool:
    """Braces, ``\\left``/``\\right`` and ``\\begin``/``\\end`` all close, in order."""
    plain = tex.replace(r"\{", "").replace(r"\}", "")
    depth = 0
    for ch in plain:
        depth += (ch == "{") - (ch == "}")
        if depth < 0:
            return False
    if depth:
        return False
    if len(re.findall(r"\\left\b", tex)) != len(re.findall(r"\\right\b", tex)):
        return False
    stack = []
    for kind, env in re.findall(r"\\(begin|end)\{(\w+\*?)\}", tex):
        if kind == "begin":
            stack.append(env)
        elif not stack or stack.pop() != env:
            return False
    return not stack


def test_balance_checker_can_fail():
    assert _balanced(r"\begin{pmatrix}a_{1}\end{pmatrix} \left( x \right)")
    for bad in (r"a_{1", r"a}_{1}{", r"\left( x", r"\begin{aligned}x\end{pmatrix}", r"\begin{aligned}x"):
        assert not _balanced(bad), bad


@pytest.mark.parametrize("name", sorted(CASES))
def test_repr_latex_is_lecture_notation(name):
    factory, pieces = CASES[name]
    tex = factory()._repr_latex_()
    assert tex.startswith("$$") and tex.endswith("$$") and len(tex) > 4
    for piece in pieces:
        assert piece in tex, (piece, tex)
    assert r"\sin{\left(" not in tex and r"\cos{\left(" not in tex, tex
    assert "_dot" not in tex and not re.search(r"(?<!\\)theta_", tex), tex  # no str() leaking into LaTeX
    assert _balanced(tex), tex


@pytest.mark.parametrize("name", sorted(CASES))
def test_lecture_latex_of_results_is_the_display(name):
    r = CASES[name][0]()
    tex = lecture_latex(r)
    assert tex.startswith("$\\displaystyle ") and tex.endswith("$")
    assert tex[len("$\\displaystyle "):-1] == r._repr_latex_()[2:-2]


def test_closed_loop_matrices_carry_their_names():
    v = four_bar().velocity()
    assert v.J_x._repr_latex_().startswith("$$J_{x} = ")
    assert v.J_theta._repr_latex_().startswith(r"$$J_{\theta} = ")


def test_link_velocities_show_every_link_once():
    vel = robots.planar_3r().link_velocities()
    tex = vel._repr_latex_()
    assert tex.count("&=") == 2 * (len(vel) - 1)  # frames 1 … N, ω and V each; frame 0 is at rest
    for e in list(vel)[1:]:
        assert e._lecture_latex() in tex or all(row in tex for row in e._lecture_rows())
    assert r"{}^{0}\omega_{0}" not in tex


def test_frame_velocity_block_is_its_two_vectors():
    e = robots.planar_3r().link_velocities()[3]
    tex = e._repr_latex_()
    assert symkin.latex(e.omega.matrix) in tex and symkin.latex(e.v.matrix) in tex
    assert tex.index(r"\omega_{3}") < tex.index(r"\mathbf{V}_{3}")


# --- angular results are matrices to everyone else ---------------------------------

ANGULAR = {
    "omega_space": lambda: symkin.omega_space(_R()),
    "omega_body": lambda: symkin.omega_body(_R()),
    "Omega_R": lambda: symkin.Omega_R(_R()),
    "Omega_L": lambda: symkin.Omega_L(_R()),
    "Omega_R-raw": lambda: symkin.Omega_R(_R(), simplify=None),
    "Omega_L-raw": lambda: symkin.Omega_L(_R(), simplify=None),
    "euler_rate_matrix": lambda: symkin.euler_rate_matrix("ZYZ", symkin.coordinates(ZYZ)),
    "point_velocity": lambda: symkin.point_velocity(_R(), (1, 0, 0)),
}


@pytest.mark.parametrize("name", sorted(ANGULAR))
def test_angular_results_are_plain_matrices_to_sympy(name):
    r = ANGULAR[name]()
    M = r.matrix
    assert isinstance(r, symkin.AngularQuantity) and isinstance(r, MatrixResult)
    assert type(M) is sp.ImmutableDenseMatrix
    assert r == M and hash(r) == hash(M)
    assert str(r) == str(M) and sp.latex(r) == sp.latex(M) and sp.srepr(r) == sp.srepr(M)
    for got in (2 * r, r.T, r + r, r.applyfunc(sp.expand), r.subs({}), -r):
        assert type(got) is sp.ImmutableDenseMatrix, type(got)
    assert r.coordinates == symkin.coordinates(ZYZ)


def test_angular_results_keep_their_values():
    a, b, g = symkin.coordinates(ZYZ)
    w = symkin.omega_space(_R())
    assert w.quantity == "omega_s" and w[2] == symkin.dot(a) + cos(b) * symkin.dot(g)
    assert symkin.Omega_R(_R()) == symkin.skew(w.matrix)
    wb = symkin.omega_body(_R())
    assert symkin.Omega_L(_R()) == symkin.skew(wb.matrix)
    E = symkin.euler_rate_matrix("ZYZ", (a, b, g))
    assert E.quantity == "E_s" and E.sequence == "ZYZ" and E[2, 0] == 1 and E[0, 1] == -sin(a)
    f = E.lambdify()
    assert abs(float(f([0.0, 0.5, 0.0])[0, 2]) - float(sp.sin(0.5))) < 1e-12
    fw = w.lambdify()
    assert abs(float(fw([0.0, 0.0, 0.0], [1.0, 2.0, 3.0])[2]) - 4.0) < 1e-12


# --- labels: multi-letter frame names are upright ---------------------------------

def test_multi_letter_frame_labels_are_upright():
    assert quantity("V", "Tool", 0) == r"{}^{0}\mathbf{V}_{\mathrm{Tool}}"
    assert quantity("omega", "ee") == r"{}^{\mathrm{ee}}\omega_{\mathrm{ee}}"
    assert quantity("R", "Tool", "Base") == r"{}^{\mathrm{Base}}_{\mathrm{Tool}}[R]"
    assert quantity("V", 3) == r"{}^{3}\mathbf{V}_{3}" and quantity("V", 12, 0) == r"{}^{0}\mathbf{V}_{12}"
    assert quantity("V", "p", "i") == r"{}^{i}\mathbf{V}_{p}"
    assert quantity("omega", "θ2") == r"{}^{\theta2}\omega_{\theta2}"  # one letter and a digit
    with pytest.raises(ValueError, match="letters and digits"):
        quantity("V", "Tool}")


def test_chain_tool_frame_prints_upright():
    tex = robots.planar_3r().link_velocities().base()._repr_latex_()
    assert r"{}^{0}\mathbf{V}_{\mathrm{Tool}}" in tex and r"_{Tool}" not in tex


# --- plain SymPy expressions stay plain ------------------------------------------

def test_det_is_a_plain_sympy_expression():
    J = robots.planar_2r().jacobian()
    d = J.det()
    assert type(d) is sp.Mul and not isinstance(d, MatrixResult)
    assert d == J.singularities().determinant and hash(d) == hash(sp.Mul(*d.args))
    assert lecture_latex(d) == r"$\displaystyle l_{1} l_{2} s_{2}$"


def test_lecture_printer_is_symkin_latex_and_prints_containers_as_sympy():
    t1, t2, t3 = symkin.coordinates("theta_1:4")
    e = cos(t1) + sin(t2 + t3)
    assert lecture_printer(e) == symkin.latex(e) == "s_{23} + c_{1}"
    assert lecture_printer(e, mode="inline") == "$s_{23} + c_{1}$"
    assert lecture_printer(e, compact=False) == sp.latex(e)
    assert lecture_printer([cos(t1), symkin.dot(t1)]) == r"\left[ c_{1}, \  \dot{\theta}_{1}\right]"
    assert lecture_printer(sp.Matrix([cos(t1)])) == r"\begin{pmatrix}c_{1}\end{pmatrix}"
    assert lecture_printer(3) == "3"
    with pytest.raises(TypeError, match="object"):
        lecture_printer(object())
    with pytest.raises(TypeError, match="object"):
        lecture_latex(object())


# --- init_printing: the one switch -----------------------------------------------

@pytest.fixture
def shell(tmp_path, monkeypatch):
    """An IPython shell (no history file, no profile in $HOME); IPython's and SymPy's state restored after."""
    interactiveshell = pytest.importorskip("IPython.core.interactiveshell")
    from traitlets.config import Config

    monkeypatch.setenv("IPYTHONDIR", str(tmp_path / "ipython"))
    cls = interactiveshell.InteractiveShell
    existed = cls.initialized()
    c = Config()
    c.HistoryManager.hist_file = ":memory:"
    sh = cls.instance(config=c) if not existed else cls.instance()
    with _restored_printing(sh):
        yield sh
    if not existed:
        cls.clear_instance()


@contextlib.contextmanager
def _restored_printing(sh):
    from sympy.core._print_helpers import Printable
    from sympy.printing.printer import Printer

    formatters = sh.display_formatter.formatters
    saved_types = {k: dict(f.type_printers) for k, f in formatters.items()}
    saved_deferred = {k: dict(f.deferred_printers) for k, f in formatters.items()}
    saved_repr = {k: Printable.__dict__[k] for k in ("_repr_latex_", "_repr_png_", "_repr_svg_")}
    saved_global = dict(Printer._global_settings)
    try:
        yield
    finally:
        for k, f in formatters.items():
            f.type_printers.clear()
            f.type_printers.update(saved_types[k])
            f.deferred_printers.clear()
            f.deferred_printers.update(saved_deferred[k])
        for k, v in saved_repr.items():
            setattr(Printable, k, v)
        Printer._global_settings.clear()
        Printer._global_settings.update(saved_global)


def _latex_of(sh, obj):
    data, _ = sh.display_formatter.format(obj)
    return data.get("text/latex")


def test_init_printing_switches_plain_expressions_to_lecture_notation(shell):
    J = robots.planar_2r().jacobian()
    d = J.det()
    t1, = symkin.coordinates("theta_1")
    before = _latex_of(shell, d)
    assert before == r"$\displaystyle l_{1} l_{2} \sin{\left(\theta_{2} \right)}$"  # SymPy's own, until the switch

    assert symkin.init_printing(ip=shell) is lecture_printer

    assert _latex_of(shell, d) == r"$\displaystyle l_{1} l_{2} s_{2}$" == lecture_latex(d)
    M = sp.Matrix([[cos(t1), symkin.dot(t1)]])
    assert _latex_of(shell, M) == r"$\displaystyle \begin{pmatrix}c_{1} & \dot{\theta}_{1}\end{pmatrix}$"
    assert _latex_of(shell, [d, cos(t1)]) == r"$\displaystyle \left[ l_{1} l_{2} s_{2}, \  c_{1}\right]$"
    # symkin's results keep their names
    assert _latex_of(shell, J) == J._repr_latex_() and _latex_of(shell, J).startswith(r"$${}^{0}[J] = ")
    vel = robots.planar_3r().link_velocities()
    assert _latex_of(shell, vel[3]) == vel[3]._repr_latex_()
    assert r"{}^{3}\omega_{3} &= " in _latex_of(shell, vel[3])
    assert _latex_of(shell, J.singularities()) == J.singularities()._repr_latex_()


def test_init_printing_state_is_restored(shell):
    t1, = symkin.coordinates("theta_1")
    with _restored_printing(shell):
        symkin.init_printing(ip=shell)
        assert _latex_of(shell, cos(t1)) == r"$\displaystyle c_{1}$"
    assert _latex_of(shell, cos(t1)) == r"$\displaystyle \cos{\left(\theta_{1} \right)}$"
    assert cos(t1)._repr_latex_() == r"$\displaystyle \cos{\left(\theta_{1} \right)}$"


def test_init_printing_passes_sympy_options(shell):
    t1, = symkin.coordinates("theta_1")
    init_printing(ip=shell, use_latex=False)
    assert _latex_of(shell, cos(t1)) is None  # SymPy's own switch: no LaTeX at all
    init_printing(ip=shell, latex_mode="inline")
    assert _latex_of(shell, cos(t1)) == "$c_{1}$"


def test_init_printing_refuses_another_printer():
    with pytest.raises(TypeError, match="latex_printer"):
        init_printing(latex_printer=sp.latex)


def test_init_printing_is_exported():
    assert symkin.init_printing is init_printing and "init_printing" in symkin.__all__
    assert "Parameters" in init_printing.__doc__ and "Examples" in init_printing.__doc__
    assert "lecture 19" in init_printing.__doc__
