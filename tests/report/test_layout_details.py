"""Issue 25.3's layout details, without TeX: printing order, plain parentheses, differences, tags, blocks.

Tier 1: LaTeX strings as the lecture writes them (eq. 18's plain
``(\\dot{\\theta}_{1} + \\dot{\\theta}_{2})``, a positive term first,
``c_{3-5}``) and the expression unchanged by the printing order (parsed
back from the printed terms); the layout leaves room for an equation's tag
on its first row, splits a wide matrix into even blocks and keeps a matrix
that fits with closer columns on one line. The pages themselves are read
back in test_document_fit.py.
"""

import pytest
import sympy as sp

import symkin
from symkin import Derivation, robots
from symkin.core.latex import LectureLatexPrinter, compact_index
from symkin.report.layout import Layout

pytestmark = pytest.mark.symbolic

t1, t2, t3, t4, t5 = symkin.coordinates("theta_1:6")
l1, l2, a2, d3 = sp.symbols("l_1 l_2 a_2 d_3")


# -- a positive term first ------------------------------------------------------
def test_a_positive_term_is_printed_first():
    assert symkin.latex(-sp.sin(t1) * l1 + sp.cos(t2) * l2) == r"l_{2} c_{2} - l_{1} s_{1}"
    assert symkin.latex(-l1 - l2) == r"- l_{1} - l_{2}"  # no positive term: as before
    # inside a product too (SymPy's arguments order there)
    assert symkin.latex(sp.cos(t3) * (-l1 + a2 * sp.sin(t2))) == r"c_{3} (a_{2} s_{2} - l_{1})"


def test_the_rate_order_of_the_slides_wins_over_the_sign():
    """``-d_3 c_23 θ̇1 + a_2 s_3 θ̇2`` keeps θ̇1 first: only terms of the first rate are reordered."""
    e = -d3 * sp.cos(t2 + t3) * symkin.dot(t1) + a2 * sp.sin(t3) * symkin.dot(t2)
    assert symkin.latex(e) == r"- d_{3} c_{23} \dot{\theta}_{1} + a_{2} s_{3} \dot{\theta}_{2}"
    e = -d3 * symkin.dot(t1) + a2 * symkin.dot(t1) * sp.sin(t3)
    assert symkin.latex(e).startswith(r"a_{2} s_{3} \dot{\theta}_{1} - d_{3} \dot{\theta}_{1}")


@pytest.mark.parametrize("name", ["puma560", "ur5", "stanford"])
def test_printing_order_does_not_change_the_jacobian(name):
    """Every printed entry's terms, summed, are the entry; no entry of these Jacobians starts with a minus
    where it has a positive term of the same leading rate."""
    J = robots.get(name).jacobian().matrix
    p = LectureLatexPrinter()
    for e in J:
        if not isinstance(e, sp.Add):
            continue
        terms = p._as_ordered_terms(e)
        assert sp.Add(*terms) == e and sorted(map(sp.srepr, terms)) == sorted(map(sp.srepr, e.args))
        if terms[0].could_extract_minus_sign():
            assert all(t.could_extract_minus_sign() for t in terms), (name, e)
        assert not p.doprint(e).startswith("- ") or all(t.could_extract_minus_sign() for t in terms)


# -- parentheses -----------------------------------------------------------------
def test_a_sum_of_rates_has_plain_parentheses_as_in_eq_18():
    tex = symkin.latex(-l2 * sp.sin(t1 + t2) * (symkin.dot(t1) + symkin.dot(t2)))
    assert tex == r"- l_{2} s_{12} (\dot{\theta}_{1} + \dot{\theta}_{2})"
    tex = symkin.latex(robots.puma560().link_velocities().base()[6].omega)
    assert r"\left" not in tex and r"(\dot{\theta}_{2} + \dot{\theta}_{3})" in tex


def test_tall_content_keeps_growing_parentheses():
    x, y, z = sp.symbols("x y z")
    assert symkin.latex(z * (x / 2 + y) ** 3) == r"z \left(y + \frac{x}{2}\right)^{3}"
    assert symkin.latex(z * (sp.sqrt(x) + y)) == r"z \left(y + \sqrt{x}\right)"
    # the outer pair of a nest holding a tall one grows, the plain inner ones do not
    tex = symkin.latex(z * (x * (y + z) + sp.sqrt(x)))
    assert tex == r"z \left(\sqrt{x} + x (y + z)\right)"


def test_unbalanced_trusted_names_are_left_alone():
    x = sp.Symbol("x")
    p = LectureLatexPrinter(symbol_names={x: r"\left(x"})
    assert p.doprint(x + 1) == r"\left(x + 1"
    assert LectureLatexPrinter(symbol_names={x: r"\left(x\right]"}).doprint(2 * x) == r"2 \left(x\right]"
    # brackets are SymPy's (a list), and compact=False is SymPy's form throughout
    assert symkin.latex([x]) == r"\begin{pmatrix}x\end{pmatrix}"
    assert LectureLatexPrinter(compact=False).doprint(x * (x + 1)) == r"x \left(1 + x\right)"


# -- differences -------------------------------------------------------------------
def test_a_difference_of_angles_is_abbreviated_like_a_sum():
    assert symkin.latex(sp.cos(-t5 + t3)) == "c_{3-5}"
    assert symkin.latex(sp.sin(t2 + t5 - t3)) == "s_{25-3}"
    assert compact_index(t1 - t2 - t3) == "1-2-3"
    q = symkin.coordinates("q_1 q_10")
    assert compact_index(q[1] - q[0]) == "10-1" and compact_index(q[0] + q[1] - t3) == "1,10-3"
    assert compact_index(-t1 - t2) is None and compact_index(t1 - 2 * t2) is None
    # SymPy's form otherwise, with its arguments in the order the lecture writes them
    assert LectureLatexPrinter(compact=False).doprint(sp.cos(t3 - t5)) == r"\cos{\left(\theta_{3} - \theta_{5} \right)}"
    assert symkin.latex(sp.cos(2 * t3 - t5)) == r"\cos{(2 \theta_{3} - \theta_{5})}"


def test_the_notation_block_defines_a_difference():
    d = Derivation("Differences")
    d.equation("x", sp.cos(t3 - t5) * l1)
    tex = d.to_latex()
    assert r"$c_{3-5} = \cos(\theta_{3} - \theta_{5})$" in tex and r"\cos{" not in tex.split("Notation")[1]


# -- the tag's room -------------------------------------------------------------------
def _omega6x():
    return robots.puma560().link_velocities()[6].omega[0]


def test_the_first_row_leaves_room_for_its_tag():
    """PUMA --steps eq. 23 (⁶ω_{6,x}): amsmath moved the tag below a first row that filled the line."""
    lay = Layout(483.7, 11)
    tag = lay.tag_width(23, "13")
    assert 60 < tag < 90
    _, untagged = lay.fit(r"{}^{6}\omega_{6,x}", _omega6x())
    assert lay.row_width(untagged[0]) > lay.width - lay.tag_reserve(tag)  # the page's old first row
    lay = Layout(483.7, 11)
    _, rows = lay.fit(r"{}^{6}\omega_{6,x}", _omega6x(), tag_width=tag)
    assert lay.row_width(rows[0]) <= lay.width - lay.tag_reserve(tag)
    assert all(lay.row_width(r) <= lay.width for r in rows)
    total = sum((-e if s == "-" else e) for r in rows for s, e in r.parts)
    assert sp.expand(total - _omega6x()) == 0


def test_a_condition_leaves_room_for_its_tag():
    e = sp.expand(_omega6x() * symkin.dot(t1))
    lay = Layout(483.7, 11)
    _, rows = lay.fit_zero(e, tag_width=lay.tag_width(7))
    assert lay.row_width(rows[0]) <= lay.width - lay.tag_reserve(lay.tag_width(7))
    assert rows[-1].tail == " = 0"


def test_tag_width_grows_with_its_number_and_reference():
    lay = Layout(483.7, 11)
    assert lay.tag_width(1) < lay.tag_width(23) < lay.tag_width(None) < lay.tag_width(23, "13-16")
    assert lay.tag_reserve(0.0) == 0.0 and lay.tag_reserve(10.0) == pytest.approx(10.0 + 11.0)


# -- matrices: even blocks, and closer columns rather than blocks ----------------------
def _blocks(rows):
    return [r.index[2] - r.index[1] for r in rows if r.index and r.index[0] == "cols"]


def test_puma_jacobian_in_even_blocks():
    """⁰J of the PUMA: was 2 + 3 + 1 columns, now three blocks of two."""
    J = robots.puma560().jacobian().matrix
    lay = Layout(483.7, 11, min_colsep=3.0)
    _, rows = lay.fit(r"{}^{0}[J]", J, tag_width=lay.tag_width(1))
    assert _blocks(rows) == [2, 2, 2]
    assert sp.Matrix.hstack(*[sp.Matrix(r.parts[0][1]) for r in rows]) == J
    assert all(lay.row_width(r) <= lay.width for r in rows)


def test_even_blocks_of_a_synthetic_matrix():
    """Columns of widths 4, 4, 1, 1, 4, 4 (a sum of that many terms): the greedy split was 2 + 3 + 1."""
    x = sp.symbols("x0:40")
    k = iter(x)
    cols = [sum(next(k) for _ in range(n)) for n in (6, 6, 1, 1, 6, 6)]
    M = sp.Matrix([cols])
    lay = Layout(300, 10)
    widths = lay._column_widths(sp.ImmutableMatrix(M))
    assert widths(0, 6) > lay._avail(["M"])
    _, rows = lay.fit("M", M)
    sizes = _blocks(rows)
    assert sum(sizes) == 6 and max(sizes) - min(sizes) <= 1, sizes


def test_ur5_frame_4_jacobian_on_one_line_with_closer_columns():
    """⁴J of the UR5 fits the portrait line (tag included) with its columns 3 pt apart; was split 3 + 3."""
    J = robots.ur5().jacobian(frame=4).matrix
    lay = Layout(483.7, 11, min_colsep=3.0)
    _, rows = lay.fit(r"{}^{4}[J]", J, tag_width=lay.tag_width(1))
    assert len(rows) == 1 and rows[0].colsep is not None and 3.0 <= rows[0].colsep < 5.0
    assert lay.row_width(rows[0]) <= lay.width - lay.tag_reserve(lay.tag_width(1))
    tex = lay.row_tex(rows[0])
    assert tex.startswith(r"{}^{4}[J] &= {\setlength{\arraycolsep}{") and tex.endswith(r"\end{pmatrix}}")
    # without closer columns (MathJax: no \setlength) it is split evenly
    lay = Layout(483.7, 11)
    _, rows = lay.fit(r"{}^{4}[J]", J, tag_width=lay.tag_width(1))
    assert _blocks(rows) == [3, 3]


def test_a_matrix_that_fits_is_never_tightened_or_split():
    R = robots.puma560().transform(3)
    lay = Layout(483.7, 11, min_colsep=3.0)
    _, rows = lay.fit(r"{}^{0}_{3}[T]", R, tag_width=lay.tag_width(4))
    assert len(rows) == 1 and rows[0].colsep is None


def test_bad_min_colsep():
    with pytest.raises(symkin.errors.InputError, match="min_colsep"):
        Layout(483.7, 11, min_colsep=7)
