r"""Displayed equations that fit the page, the way hand-written lecture notes do it.

:func:`fit` turns ``lhs = rhs`` into rows of an amsmath ``align``
environment no wider than a given text width:

1. the whole equation on one line, if it fits -- with its equation tag, which
   amsmath would otherwise set on a line of its own -- a matrix also with its
   columns set closer (``\arraycolsep`` down to ``min_colsep``) when that is
   all it takes;
2. else, for a matrix, its columns in the fewest blocks of consecutive
   columns that fit, as even as they can be (``{}^{0}[J]_{\ast 1\ldots 2}``,
   ``_{\ast 3\ldots 4}``, ``_{\ast 5\ldots 6}``, not 2 + 3 + 1);
3. else one entry per line (``{}^{0}[J]_{11} = \dots``, zero entries
   collected in one remark);
4. a scalar (or an entry) that is still too wide is broken at ``+`` and
   ``-`` into continuation lines;
5. a single term that is wider than a line has its widest sum (a factor in
   parentheses, a base, an argument) replaced by a named intermediate
   quantity ``u_{k}``, defined just before the equation that first needs it,
   the innermost first, each definition laid out by the same rules. The same
   sum (or its negative) keeps its name for the whole document.

Widths come from :func:`symkin.report.tex_width.tex_width`, which errs on the wide
side; ``tests/test_document_fit.py`` compiles every catalogue document in
portrait and landscape and fails on any ``Overfull \hbox`` in the log.
amsmath's ``align`` was chosen over breqn: its output is predictable, it
breaks across pages with ``\allowdisplaybreaks``, and breqn's automatic
breaking cannot name intermediates or choose entry-per-line for matrices.

Examples
--------
>>> import symkin
>>> from symkin.report.layout import Layout
>>> arm = symkin.robots.puma560()
>>> v = arm.link_velocities()[6].v
>>> lay = Layout(width=300)
>>> defs, rows = lay.fit(symkin.latex_quantity("V", 6), v, entries="xyz")
>>> all(lay.row_width(r) <= 300 for r in rows)
True
>>> rows[0].label
'{}^{6}\\mathbf{V}_{6,x}'

References
----------
Ghosal, lecture 19 (the notation of eqs. 13-18).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import lru_cache
from itertools import combinations
from math import comb, floor

import sympy as sp

from ..core.latex import LectureLatexPrinter
from .tex_width import tex_width, text_width
from ..errors import InputError

__all__ = ["Layout", "Row", "entry_label"]

_REL = r" &= "
_CONT = r"&\quad {} "
_REL_W = tex_width("=")
_CONT_W = tex_width(r"\quad {}")
_SAFETY = 0.98          # tex_width is never below 98 % of pdflatex's width (tests/report/test_document_fit.py)
_TAG_SEP = 1.0          # em: amsmath keeps 2 \mintagsep (0.5 em each) between a row and its tag
_COLSEP = 5.0           # pt: LaTeX's \arraycolsep
_FOOTNOTE = {10: 8.0, 11: 9.0, 12: 10.0}  # pt: the article class's \footnotesize, for a tag
_MAX_PARTITIONS = 20_000  # column partitions tried for even blocks; past it, as many per block as fit
_NAME_W = r"u_{00}"     # the width a named intermediate is measured with


@dataclass
class Row:
    """One line of an ``align``: ``label &= parts`` (``label`` None: a continuation).

    ``parts`` is a list of ``(sign, expr)`` for a scalar line (``sign`` is
    ``""``, ``"+"`` or ``"-"``), or ``[("", Matrix)]`` for a matrix line, or
    ``text`` (trusted LaTeX) for a remark.
    """

    label: str | None
    parts: list = field(default_factory=list)
    text: str | None = None
    tail: str = ""          # after the parts: " = 0" on the last row of a condition
    index: tuple | None = None  # what of a matrix the row starts: (i, j) an entry, ("cols", j, k) columns
    colsep: float | None = None  # a matrix row set with \arraycolsep of this many pt (None: LaTeX's 5 pt)


def entry_label(lhs: str, index: str) -> str:
    r"""The name of an entry or column of ``lhs``: a subscript added to its last one.

    Examples
    --------
    >>> from symkin.report.layout import entry_label
    >>> entry_label(r"{}^{6}\mathbf{V}_{6}", "x"), entry_label(r"{}^{0}[J]", "12")
    ('{}^{6}\\mathbf{V}_{6,x}', '{}^{0}[J]_{12}')
    >>> entry_label(r"\tau", "3")
    '\\tau_{3}'
    """
    if lhs.endswith("}"):
        depth, k = 0, len(lhs) - 1
        while k >= 0:
            depth += lhs[k] == "}"
            depth -= lhs[k] == "{"
            if depth == 0:
                break
            k -= 1
        if k >= 1 and lhs[k - 1] == "_" and not lhs[:k - 1].endswith("{}"):
            return f"{lhs[:-1]},{index}}}"
    return f"{lhs}_{{{index}}}"


class Layout:
    r"""Fitting equations to a text width; shared by all equations of one document.

    Parameters
    ----------
    width : float
        The text width in pt (A4 portrait with 2 cm margins: 483.7).
    size : float
        The font size in pt.
    printer : LectureLatexPrinter, optional
        The printer of the document (its ``used`` set collects the
        abbreviations that are printed).
    letter : str
        The name of the intermediate quantities (``u`` gives ``u_{1}``, ...).
    min_colsep : float, optional
        The closest (pt) a one-line matrix's columns may be set
        (``\arraycolsep``, LaTeX's is 5 pt) to keep it on one line; ``None``
        never changes it (MathJax knows no ``\setlength``).

    Attributes
    ----------
    names : dict
        ``{placeholder: final LaTeX name}`` of the intermediates named so far.
    """

    def __init__(self, width: float, size: float = 11.0, printer: LectureLatexPrinter | None = None,
                 letter: str = "u", min_colsep: float | None = None):
        if not width > 100:
            raise InputError(f"a text width of {width} pt is too narrow to lay out equations (need > 100 pt)")
        if min_colsep is not None and not 0 <= min_colsep <= _COLSEP:
            raise InputError(f"min_colsep must be between 0 and {_COLSEP} pt, not {min_colsep!r}")
        self.min_colsep = min_colsep
        self.width = float(width) * _SAFETY
        self.size = float(size)
        self.printer = printer if printer is not None else LectureLatexPrinter()
        self.letter = letter
        self._measure = LectureLatexPrinter()
        for p in (self.printer, self._measure):  # SymPy's default symbol_names dict is shared: copy it
            p._settings["symbol_names"] = dict(p._settings.get("symbol_names") or {})
        self._by_expr: dict = {}     # sum -> placeholder
        self._defs: dict = {}        # placeholder -> (expr, rows)
        self.names: dict = {}        # placeholder -> final name, in order of emission

    # -- widths ----------------------------------------------------------
    def _w(self, tex: str) -> float:
        return tex_width(tex, self.size)

    def _wx(self, expr) -> float:
        return self._w(self._measure.doprint(expr))

    def row_width(self, row: Row) -> float:
        """The estimated width of a row as printed, in pt (label and ``=`` included)."""
        tex = self._row_tex(replace(row, colsep=None), self._measure)
        w = self._w(tex.replace("&", ""))
        if row.colsep is not None and row.parts:
            w -= self._colsep_saving(row.parts[0][1].cols, row.colsep)
        return w

    def _colsep_saving(self, ncols, colsep) -> float:
        """How much narrower ``ncols`` columns are with ``\arraycolsep`` = ``colsep`` pt (a gap is two)."""
        return max(ncols - 1, 0) * 2 * (_COLSEP - colsep)  # \arraycolsep does not grow with the font

    def tag_width(self, number: int | None, ref: str | None = None) -> float:
        r"""The estimated width (pt) of a document's tag: ``(23)``, or ``lecture eq. 14 (23)`` for ``ref="14"``.

        The tag is ``\tag{\theequation}`` or ``\tag*{\footnotesize lecture eq.~14\quad\normalsize(\theequation)}``;
        ``number`` None (a fragment's, unknown) counts three digits.

        Examples
        --------
        >>> from symkin.report.layout import Layout
        >>> lay = Layout(483.7, 11)
        >>> 15 < lay.tag_width(23) < lay.tag_width(23, "14") < 90
        True
        """
        w = text_width("(%s)" % ("000" if number is None else number), self.size)
        if ref:
            small = _FOOTNOTE.get(int(self.size), 0.8 * self.size)
            w += text_width("lecture eq. " + ref, small) + small  # and a \quad at \footnotesize
        return w

    def tag_reserve(self, tag_width: float) -> float:
        """The room a row leaves for a tag ``tag_width`` pt wide (amsmath's separation included).

        amsmath sets a tag on its row only if two ``\\mintagsep`` (0.5 em
        each) separate it from the equation, else it drops the tag onto a
        line of its own; the first row of :meth:`fit` is made this much
        narrower.

        Parameters
        ----------
        tag_width : float
            The tag's width in pt (:meth:`tag_width`); 0 for no tag.

        Returns
        -------
        float
            ``tag_width`` plus one em at the layout's font size, or 0.0 for
            no tag.

        Examples
        --------
        >>> from symkin.report.layout import Layout
        >>> lay = Layout(483.7, 11)
        >>> lay.tag_reserve(20.0), lay.tag_reserve(0.0)
        (31.0, 0.0)
        """
        return tag_width + _TAG_SEP * self.size if tag_width > 0 else 0.0

    # -- the algorithm -----------------------------------------------------
    def fit(self, lhs: str, rhs, entries: str | None = None, tag_width: float = 0.0):
        r"""Lay out ``lhs = rhs``.

        Parameters
        ----------
        lhs : str
            Trusted LaTeX.
        rhs : Expr or Matrix
        entries : str, optional
            Names of a vector's entries (``"xyz"``); default their numbers.
        tag_width : float
            The width (pt) of the tag set on the first row (``(23)``,
            ``lecture eq. 13 (23)``): the first row leaves room for it, so
            that amsmath keeps it on that row.

        Returns
        -------
        (list of (str, list of Row), list of Row)
            The new intermediate definitions (placeholder name, rows), in
            reading order, and the equation's rows.
        """
        reserve = self.tag_reserve(tag_width)
        if isinstance(rhs, sp.MatrixBase):
            rows = self._matrix(lhs, sp.ImmutableMatrix(rhs), entries, reserve)
        else:
            rows = self._scalar(lhs, sp.sympify(rhs), reserve=reserve)
        return self._name(rows), rows

    def fit_zero(self, expr, tag_width: float = 0.0):
        r"""Lay out the condition ``expr = 0``: the expression broken at ``+``/``-``, ``= 0`` at its end.

        ``tag_width`` as for :meth:`fit`. Returns what :meth:`fit` returns.
        """
        expr = sp.sympify(expr)
        tail = r" = 0"
        reserve = self.tag_reserve(tag_width)
        whole = self._wx(expr) + self._w("= 0")
        if whole <= self.width - reserve:
            rows = [Row("", [("", expr)], tail=tail)]
        else:
            rows = self._scalar("", expr, label_w=self._w("= 0") - _REL_W, reserve=reserve)
            rows[0] = Row("", rows[0].parts)
            rows[-1] = Row(rows[-1].label, rows[-1].parts, tail=tail)
        return self._name(rows), rows

    def _avail(self, labels) -> float:
        return self.width - max(self._w(l) for l in labels) - _REL_W

    def _matrix(self, lhs, M, entries, reserve=0.0):
        m, n = M.shape
        if M.is_zero_matrix:
            return [Row(lhs, [("", M)])]
        widths = self._column_widths(M)
        whole = widths(0, n)
        room = self._avail([lhs]) - reserve
        if n <= 10 and whole <= room:
            return [Row(lhs, [("", M)])]
        if n <= 10 and self.min_colsep is not None and n > 1:  # the columns a little closer
            colsep = floor(2 * (_COLSEP - (whole - room) / ((n - 1) * 2))) / 2
            if colsep >= self.min_colsep:
                return [Row(lhs, [("", M)], colsep=colsep)]
        blocks = self._column_blocks(lhs, n, widths, reserve) if n > 1 else None
        if blocks:
            return [Row(self._cols_label(lhs, a, b), [("", M[:, a:b])], index=("cols", a, b)) for a, b in blocks]
        rows, zeros, items = [], 0, []
        names = list(entries) if entries and n == 1 and len(entries) == m else None
        for i in range(m):
            for j in range(n):
                e = M[i, j]
                if e == 0:
                    zeros += 1
                    continue
                if names:
                    idx = names[i]
                elif n == 1 or m == 1:
                    idx = str(i + 1 if n == 1 else j + 1)
                else:
                    idx = f"{i + 1}{j + 1}" if m < 10 and n < 10 else f"{i + 1},{j + 1}"
                items.append((entry_label(lhs, idx), e, (i, j)))
        lw = max((self._w(l) for l, _, _ in items), default=0.0)
        for k, (l, e, ij) in enumerate(items):
            entry = self._scalar(l, e, lw, reserve=reserve if k == 0 else 0.0)
            entry[0].index = ij
            rows += entry
        if zeros:
            rows.append(Row(None, text=r"&\quad \text{(the other %s %s 0)}"
                            % ("entry" if zeros == 1 else f"{zeros} entries", "is" if zeros == 1 else "are")))
        return rows

    def _column_widths(self, M):
        """``widths(j, k)``: the estimated width of the columns ``j .. k-1`` of ``M`` as one matrix.

        Each column is printed and measured once; a block's width is the sum
        of its columns' plus the gaps between them, as :func:`tex_width` counts a matrix.
        """
        m, n = M.shape
        frame = self._w(r"\begin{pmatrix}" + r"\\" * (m - 1) + r"\end{pmatrix}")
        gap = self._w(r"\begin{pmatrix}" + r"&\\" * (m - 1) + r"&\end{pmatrix}") - frame
        cols = [self._wx(M[:, j]) - frame for j in range(n)]
        return lambda j, k: sum(cols[j:k]) + gap * (k - j - 1) + frame

    def _column_blocks(self, lhs, n, widths, reserve):
        """Blocks of consecutive columns that fit (the first leaves ``reserve``), as even as can be.

        The fewest blocks, or one more if that makes them even (2 + 2 + 2
        rather than 2 + 4); among those, the least spread in columns, then
        the narrowest widest block. Returns ``[(j, k), ...]``, or None if a
        column alone does not fit.
        """
        @lru_cache(maxsize=None)
        def fits(j, k):
            room = self._avail([self._cols_label(lhs, j, k)]) - (reserve if j == 0 else 0.0)
            return k - j <= 10 and widths(j, k) <= room

        greedy, j = [], 0  # as many as fit in each block: the fewest blocks
        while j < n:
            k = j + 1
            if not fits(j, k):
                return None
            while k < n and fits(j, k + 1):
                k += 1
            greedy.append((j, k))
            j = k
        best, best_key = greedy, None
        for b in range(len(greedy), min(len(greedy) + 1, n) + 1):
            if b == 1 or comb(n - 1, b - 1) > _MAX_PARTITIONS:
                continue
            for cuts in combinations(range(1, n), b - 1):
                edges = (0, *cuts, n)
                blocks = list(zip(edges, edges[1:]))
                sizes = [c - a for a, c in blocks]
                key = (max(sizes) - min(sizes), b, max(widths(a, c) for a, c in blocks))
                if (best_key is None or key < best_key) and all(fits(a, c) for a, c in blocks):
                    best, best_key = blocks, key
        return best

    @staticmethod
    def _cols_label(lhs, j, k):
        """Columns ``j+1 .. k`` of ``lhs``: ``[J]_{\\ast 1}``, ``[J]_{\\ast 1\\ldots 3}``."""
        return entry_label(lhs, r"\ast %d" % (j + 1) if k == j + 1 else r"\ast %d\ldots %d" % (j + 1, k))

    def _terms(self, expr):
        if not isinstance(expr, sp.Add):
            return [expr]
        return list(self.printer._as_ordered_terms(expr, order=None))

    def _signed(self, term, first):
        if term.could_extract_minus_sign():
            return ("-", -term)
        return ("" if first else "+", term)

    def _sign_w(self, sign, lead):
        if not sign:
            return 0.0
        return (7.8 if lead else 12.3) * self.size / 10.0  # unary minus, or a binary sign with its spaces

    def _scalar(self, label, expr, label_w=None, reserve=0.0):
        lw = self._w(label) if label_w is None else label_w
        cap = self.width - lw - _REL_W
        cont = cap - _CONT_W
        if reserve > cont / 2:  # no room for the tag on a line this narrow: amsmath sets it below
            reserve = 0.0
        if self._wx(expr) <= cap - reserve:
            return [Row(label, [("", expr)])]
        parts = [self._signed(t, k == 0) for k, t in enumerate(self._terms(expr))]
        # a term wider than a line has its widest sums named first (the first: beside the tag)
        room = [min(cont, cap - reserve) if k == 0 else cont for k in range(len(parts))]
        parts = [(sg, e if self._sign_w(sg, k == 0) + self._wx(e) <= room[k]
                  else self._shrink(e, room[k] - self._sign_w(sg, k == 0))) for k, (sg, e) in enumerate(parts)]
        if sum(self._sign_w(sg, k == 0) + self._wx(e) for k, (sg, e) in enumerate(parts)) <= cap - reserve:
            return [Row(label, parts)]
        cap -= reserve
        lines, cur, cur_w = [], [], 0.0
        for k, (sign, e) in enumerate(parts):
            w = self._sign_w(sign, k == 0) + self._wx(e)
            if cur and cur_w + w > cap:
                lines.append(cur)
                cur, cur_w, cap = [], 0.0, cont
            cur.append((sign, e))
            cur_w += w
        lines.append(cur)
        return [Row(label, lines[0])] + [Row(None, line) for line in lines[1:]]

    def _shrink(self, term, cap):
        """``term`` with its widest sums named until it is no wider than ``cap``."""
        for _ in range(50):
            if self._wx(term) <= cap:
                return term
            sums = _maximal_sums(term)
            if not sums:
                return term
            s = max(sums, key=self._wx)
            term = term.xreplace({s: self._placeholder(s)})
        return term

    def _placeholder(self, s):
        key = s
        if key in self._by_expr:
            return self._by_expr[key]
        if -s in self._by_expr:
            return -self._by_expr[-s]
        d = sp.Dummy("u")
        self._measure._settings["symbol_names"][d] = _NAME_W
        self._by_expr[key] = d
        self._defs[d] = (s, None)
        self._defs[d] = (s, self._scalar(_NAME_W, s, self._w(r"u_{00}") + 2.0))  # laid out now: may name more (inner) sums
        return d

    def _name(self, rows):
        """Name the placeholders used by ``rows`` (inner first, in reading order); their definitions."""
        out = []

        def visit(d):
            if d in self.names or d not in self._defs:
                return
            self.names[d] = None  # being visited
            for dep in _placeholders(self._defs[d][1], self._defs):
                visit(dep)
            self.names[d] = f"{self.letter}_{{{sum(1 for v in self.names.values() if v) + 1}}}"
            self.printer._settings["symbol_names"][d] = self.names[d]
            self._measure._settings["symbol_names"][d] = self.names[d]
            out.append((self.names[d], self._defs[d][1]))

        for d in _placeholders(rows, self._defs):
            visit(d)
        return out

    # -- printing ----------------------------------------------------------
    def rows_tex(self, rows, label: str | None = None, tag: str | None = None) -> list[str]:
        r"""The ``align`` rows of a fitted equation (``label`` replaces a definition's placeholder name).

        ``tag`` goes on the first row (``\tag{...}``); every other row gets ``\notag``.
        """
        out = []
        for k, r in enumerate(rows):
            tex = self._row_tex(r, self.printer, label)
            if tag is not None:
                tex += f" {tag}" if k == 0 else r" \notag"
            out.append(tex)
        return out

    def row_tex(self, r: Row) -> str:
        """One row as LaTeX, printed by the document's printer."""
        return self._row_tex(r, self.printer)

    def _row_tex(self, r: Row, printer, label=None) -> str:
        if r.text is not None:
            return r.text
        if r.colsep is not None:  # the matrix in a group of its own, with its columns closer
            (sign, M), = r.parts
            tex = r"{\setlength{\arraycolsep}{%gpt}%s}" % (r.colsep, printer.doprint(M))
            return (r.label + _REL if r.label is not None else _CONT) + tex + r.tail
        lab = r.label if r.label != _NAME_W or label is None else label
        body = []
        for k, (sign, e) in enumerate(r.parts):
            tex = printer.doprint(e)
            if sign == "-":
                body.append(("- " if k == 0 else "- ") + tex)
            elif sign == "+":
                body.append("+ " + tex)
            else:
                body.append(tex)
        rhs = " ".join(body) + r.tail
        if r.label == "":  # the first row of a condition: no left side, no relation
            return "& " + rhs
        return (lab + _REL if r.label is not None else _CONT) + rhs


def _maximal_sums(expr):
    """The sums inside ``expr`` that are not inside another sum of it (``expr`` itself excluded)."""
    out = []

    def walk(e):
        for a in e.args:
            if isinstance(a, sp.Add):
                out.append(a)
            elif isinstance(a, sp.Basic) and a.args:
                walk(a)

    if isinstance(expr, sp.Basic):
        walk(expr)
    return list(dict.fromkeys(out))


def _placeholders(rows, defs):
    """Placeholders used by rows, in order of appearance."""
    seen = []
    for r in rows or ():
        for _, e in r.parts:
            for a in sp.preorder_traversal(e):
                if isinstance(a, sp.Dummy) and a in defs and a not in seen:
                    seen.append(a)
    return seen
