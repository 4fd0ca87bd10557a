"""Fitting equations to the page (symkin.report.layout, symkin.report.tex_width) and the document options.

Tier 1/2 without TeX: every laid-out equation, read back row by row with its
named intermediates substituted, is the expression it came from; every row's
estimated width is within the text width; intermediates are defined before
they are used. The pdflatex round trip is in test_document_fit.py.
"""

import re

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import Derivation, robots
from symkin.report.lecture_documents import euler_derivation, robot_derivation
from symkin.report.document import Tex
from symkin.report.layout import Layout, entry_label
from symkin.report.tex_width import tex_width

from support import LONG_ARMS, slow_when

pytestmark = pytest.mark.symbolic


def _value(rows, defs_expr):
    """The expression rows stand for, intermediates substituted back (innermost last)."""
    total = sp.S.Zero
    for r in rows:
        for sign, e in r.parts:
            total += -e if sign == "-" else e
    for _ in range(60):
        new = total.xreplace(defs_expr)
        if new == total:
            break
        total = new
    return total


def _read_back(lay, shape, rows):
    """Rebuild a matrix (or scalar) from its rows."""
    defs = {d: e for d, (e, _) in lay._defs.items()}
    if shape is None:
        return _value(rows, defs)
    M = sp.zeros(*shape)
    if len(rows) == 1 and rows[0].index is None:
        return sp.Matrix(rows[0].parts[0][1]).xreplace(defs)
    items, cur = [], None
    for r in rows:
        if r.text is not None:
            continue
        if r.label is not None:
            cur = [r.index, []]
            items.append(cur)
        cur[1].append(r)
    for index, rs in items:
        if index[0] == "cols":
            M[:, index[1]:index[2]] = sp.Matrix(rs[0].parts[0][1]).xreplace(defs)
        else:
            M[index] = _value(rs, defs)
    return M


EXPRESSIONS = {
    "puma V6": lambda: robots.puma560().link_velocities()[6].v,
    "ur5 J": lambda: robots.ur5().jacobian().matrix,
    "panda J": lambda: robots.panda().jacobian().matrix,
    "panda T": lambda: robots.panda().transform(8),
    "stanford J[0,1]": lambda: robots.stanford().jacobian().matrix[0, 1],
    "planar 3r V": lambda: robots.planar_3r().link_velocities().base()[4].v,
}


@pytest.mark.parametrize("width", [250.0, 483.7, 731.3])
@pytest.mark.parametrize("name", slow_when(sorted(EXPRESSIONS), LONG_ARMS, key=lambda name: name.split()[0]))
def test_rows_read_back_to_the_expression_and_fit(name, width):
    rhs = EXPRESSIONS[name]()
    lay = Layout(width)
    lhs = r"{}^{0}[J]"
    defs, rows = lay.fit(lhs, rhs)
    shape = rhs.shape if isinstance(rhs, sp.MatrixBase) else None
    back = _read_back(lay, shape, rows)
    diff = sp.expand(sp.Matrix(back) - sp.Matrix(rhs)) if shape else sp.expand(back - rhs)
    assert diff == (sp.zeros(*shape) if shape else 0)
    for r in rows + [r for _, drows in defs for r in drows]:
        assert lay.row_width(r) <= lay.width + 1e-9, (name, width, lay._row_tex(r, lay._measure)[:200])


@pytest.mark.slow  # the Panda's Jacobian laid out at 300 pt
def test_intermediates_are_defined_before_use_and_numbered_in_reading_order():
    lay = Layout(300)
    defs, rows = lay.fit(r"{}^{0}[J]", robots.panda().jacobian().matrix)
    assert defs, "the Panda's Jacobian at 300 pt needs named intermediates"
    names = [n for n, _ in defs]
    assert names == [f"u_{{{k}}}" for k in range(1, len(names) + 1)]
    printed = []
    for name, drows in defs:
        tex = " ".join(lay.rows_tex(drows, label=name))
        used = set(re.findall(r"u_\{(\d+)\}", tex.split("&=", 1)[1]))
        assert all(f"u_{{{k}}}" in printed for k in used), (name, used, printed)  # inner ones come first
        printed.append(name)


def test_a_sum_keeps_its_name_and_its_negative_reuses_it():
    t1, t2, t3 = symkin.coordinates("theta_1:4")
    a = sp.symbols("a_1:9")
    long = sum(a[k] * sp.cos(t1 + k * t2) for k in range(8))
    lay = Layout(160)
    defs1, _ = lay.fit("x", long * t3 + sp.sin(t1))
    defs2, rows2 = lay.fit("y", -long * t2 + sp.cos(t3))
    assert defs1 and not defs2
    assert "u_{1}" in " ".join(lay.rows_tex(rows2))


def test_entry_labels_and_too_narrow_widths():
    assert entry_label(r"{}^{0}_{3}[T]", "14") == r"{}^{0}_{3}[T]_{14}"
    assert entry_label(r"\omega^{s}", "x") == r"\omega^{s}_{x}"
    assert entry_label(r"{}^{0}\mathbf{V}_{\mathrm{Tool}}", "y") == r"{}^{0}\mathbf{V}_{\mathrm{Tool},y}"
    with pytest.raises(ValueError, match="too narrow"):
        Layout(50)
    with pytest.raises(TypeError, match="LaTeX as a string"):
        tex_width(sp.Symbol("x"))


def test_widths_grow_with_content_and_font_size():
    rng = np.random.default_rng(12)
    letters = "abcdefghxyz"
    for _ in range(50):
        n = int(rng.integers(1, 8))
        terms = [f"{letters[int(rng.integers(len(letters)))]}_{{{int(rng.integers(1, 9))}}}" for _ in range(n)]
        tex = " + ".join(terms)
        longer = tex + r" - \alpha c_{123}"
        assert tex_width(longer) > tex_width(tex) > 0
        # scripts are relatively narrower at 12 pt (cmr8, not 8.4 pt) and \scriptspace does not grow (issue 25.3)
        assert 1.1 * tex_width(tex, 10) < tex_width(tex, 12) <= 1.2 * tex_width(tex, 10)


def test_document_options_and_their_errors():
    doc = robot_derivation(robots.planar_3r())
    portrait, landscape = doc.to_latex(), doc.to_latex(orientation="landscape")
    assert r"\usepackage[a4paper,margin=2cm]{geometry}" in portrait
    assert r"\usepackage[a4paper,margin=2cm,landscape]{geometry}" in landscape
    frag = doc.to_latex(fragment=True)
    for preamble in (r"\documentclass", r"\begin{document}", r"\end{document}", r"\maketitle", r"\title"):
        assert preamble not in frag
    assert frag.count(r"\begingroup") == frag.count(r"\endgroup") == 1 and r"\subsection*{" in frag
    assert r"\author{}" in portrait  # no author unless one is given
    assert r"\author{A. Lecturer}" in Derivation("T", author="A. Lecturer").to_latex()
    with pytest.raises(ValueError, match="orientation"):
        doc.to_latex(orientation="sideways")
    with pytest.raises(ValueError, match="fontsize"):
        doc.to_latex(fontsize=9)
    with pytest.raises(ValueError, match="lecture equation number"):
        doc.equation("x", 1, ref="eq. 13")
    with pytest.raises(TypeError, match="strings, Tex and SymPy"):
        doc.paragraph(["ok", 3.5])


def test_headings_notes_and_conditions_are_math_in_the_notation():
    jac = robot_derivation(robots.planar_3r(), "jacobian").to_latex()
    assert r"Geometric Jacobian $[\mathbf{V};\ \omega]$ of frame $\{\mathrm{Tool}\}$" in jac
    assert "omega]" not in jac.replace(r"\omega]", "")
    statics = robot_derivation(robots.planar_3r(), "statics").to_latex()
    assert r"$\tau = [J]^{T}\,\mathcal{F}$" in statics and "J^T" not in statics
    eu = euler_derivation("ZYZ").to_latex()
    assert r"& s_{\beta} = 0" in eu and r"\sin(\beta) = 0" not in eu.split(r"\paragraph")[-1].split("\n", 1)[1]
    assert r"\beta \in \{0, \pi\}" in eu
    assert r"$s_{\beta} = \sin\beta$" in eu  # the notation defines what the condition uses


def test_notation_lists_only_the_abbreviations_printed():
    t1, t2 = symkin.coordinates("theta_1 theta_2")
    doc = Derivation("N")
    doc.equation("x", sp.cos(t1) * t2)
    tex = doc.to_latex()
    assert r"$c_{1} = \cos\theta_{1}$" in tex
    assert "s_{1}" not in tex and "c_{2}" not in tex
    doc.paragraph(["where ", sp.sin(t1 + t2), " is not used above"])
    assert r"$s_{12} = \sin(\theta_{1} + \theta_{2})$" in doc.to_latex()  # a paragraph's math counts too
    assert "Notation" not in Derivation("empty").to_latex()


def test_one_number_per_equation_with_the_lecture_reference_in_its_tag():
    doc = robot_derivation(robots.puma560(), "velocities")
    tex = doc.to_latex()
    assert tex.count(r"\refstepcounter{equation}") == len(doc.equations)
    for block in re.findall(r"\\begin\{align\}(.*?)\\end\{align\}", tex, re.S):
        tags = re.findall(r"\\tag\*?\{", block)
        assert len(tags) == 1, block[:300]
        assert block.count(r"\notag") == block.count("\\\\\\relax\n")
    assert "lecture eq.~13" in tex and "lecture eq.~14" in tex
    assert "(eq. 13)" in doc.to_text()


def test_steps_euler_zyz_lecture_equations_3_to_8():
    """eqs. 3, 5-8: R, R_dot, Omega_R, omega^s (eq. 6), Omega_L, omega^b (eq. 8) in one document."""
    a, b, g = symkin.coordinates("alpha beta gamma")
    ad, bd, gd = (symkin.dot(x) for x in (a, b, g))
    doc = euler_derivation("ZYZ", "both", steps=True)
    eqs = dict(doc.equations)
    R = eqs["{}^{A}_{B}[R]"]
    assert sp.simplify(eqs[r"{}^{A}_{B}[\dot{R}]"] - symkin.time_derivative(R)) == sp.zeros(3, 3)
    ws = sp.Matrix([gd * sp.cos(a) * sp.sin(b) - bd * sp.sin(a), gd * sp.sin(a) * sp.sin(b) + bd * sp.cos(a),
                    gd * sp.cos(b) + ad])                                       # eq. 6 as printed
    wb = sp.Matrix([-ad * sp.cos(g) * sp.sin(b) + bd * sp.sin(g), ad * sp.sin(b) * sp.sin(g) + bd * sp.cos(g),
                    ad * sp.cos(b) + gd])                                       # eq. 8 as printed
    assert sp.expand(eqs[r"\omega^{s}"] - ws) == sp.zeros(3, 1)
    assert sp.expand(eqs[r"\omega^{b}"] - wb) == sp.zeros(3, 1)
    OR, OL = eqs[r"{}^{A}_{B}[\Omega]_R"], eqs[r"{}^{A}_{B}[\Omega]_L"]
    for Om, w in ((OR, ws), (OL, wb)):                                          # eqs. 3 and 7: the skew form
        assert sp.expand(Om - sp.Matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])) == sp.zeros(3, 3)
    tex = doc.to_latex()
    assert "lecture eq.~6" in tex and "lecture eq.~8" in tex and "lecture eq.~3" in tex and "lecture eq.~7" in tex


def test_steps_chain_each_step_applies_eq_13_and_14():
    """The rotations and origins the steps show, put into eqs. 13-14, give the link velocities shown."""
    arm = robots.puma560()
    doc = robot_derivation(arm, "velocities", steps=True)
    eqs = doc.equations
    rng = np.random.default_rng(5)
    syms = sorted(set().union(*[sp.Matrix(r).free_symbols for _, r in eqs]), key=str)
    vals = {s: float(rng.uniform(-1.5, 1.5)) for s in syms}
    w_prev, v_prev = np.zeros(3), np.zeros(3)
    seen = 0
    for k, (lhs, rhs) in enumerate(eqs):
        m = re.fullmatch(r"\{\}\^\{(\d+)\}_\{(\d+)\}\[R\]", lhs)
        if not m:
            continue
        i = int(m.group(1))
        R = np.array(sp.Matrix(rhs).subs(vals), dtype=float)
        O = np.array(sp.Matrix(eqs[k + 1][1]).subs(vals), dtype=float).ravel()
        w = np.array(sp.Matrix(eqs[k + 2][1]).subs(vals), dtype=float).ravel()
        v = np.array(sp.Matrix(eqs[k + 3][1]).subs(vals), dtype=float).ravel()
        qd = vals[symkin.dot(arm.coordinates[i - 1])]
        np.testing.assert_allclose(w, R @ w_prev + qd * np.array([0, 0, 1]), atol=1e-12)        # eq. 13
        np.testing.assert_allclose(v, R @ (v_prev + np.cross(w_prev, O)), atol=1e-12)          # eq. 14
        w_prev, v_prev = w, v
        seen += 1
    assert seen == 6


def test_jupyter_markdown_of_a_document_is_lecture_notation():
    md = robot_derivation(robots.puma560(), "jacobian")._repr_markdown_()
    assert md.startswith("## PUMA 560: Jacobian") and "| $i$ |" in md
    assert r"c_{1}" in md and r"\sin{\left(" not in md and r"\begin{tabular}" not in md
    assert Tex(r"\alpha").latex == r"\alpha"
    with pytest.raises(ValueError, match="unbalanced"):
        Tex("{")
