r"""Displayed equations that fit the page, the way hand-written lecture notes do it.

:func:`fit` turns ``lhs = rhs`` into rows of an amsmath ``align``
environment no wider than a given text width:

1. the whole equation on one line, if it fits;
2. else, for a matrix, as many consecutive columns per line as fit
   (``{}^{0}[J]_{\ast 1\ldots 3} = (\dots)``), at least one;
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

from dataclasses import dataclass, field

import sympy as sp

from ..core.latex import LectureLatexPrinter
from .tex_width import tex_width
from ..errors import InputError

__all__ = ["Layout", "Row", "entry_label"]

_REL = r" &= "
_CONT = r"&\quad {} "
_REL_W = tex_width("=")
_CONT_W = tex_width(r"\quad {}")
_SAFETY = 0.95          # tex_width is within about 5 % of pdflatex (tests/test_layout.py)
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

    Attributes
    ----------
    names : dict
        ``{placeholder: final LaTeX name}`` of the intermediates named so far.
    """

    def __init__(self, width: float, size: float = 11.0, printer: LectureLatexPrinter | None = None,
                 letter: str = "u"):
        if not width > 100:
            raise InputError(f"a text width of {width} pt is too narrow to lay out equations (need > 100 pt)")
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
        tex = self._row_tex(row, self._measure)
        return self._w(tex.replace("&", ""))

    # -- the algorithm -----------------------------------------------------
    def fit(self, lhs: str, rhs, entries: str | None = None):
        r"""Lay out ``lhs = rhs``.

        Parameters
        ----------
        lhs : str
            Trusted LaTeX.
        rhs : Expr or Matrix
        entries : str, optional
            Names of a vector's entries (``"xyz"``); default their numbers.

        Returns
        -------
        (list of (str, list of Row), list of Row)
            The new intermediate definitions (placeholder name, rows), in
            reading order, and the equation's rows.
        """
        if isinstance(rhs, sp.MatrixBase):
            rows = self._matrix(lhs, sp.ImmutableMatrix(rhs), entries)
        else:
            rows = self._scalar(lhs, sp.sympify(rhs))
        return self._name(rows), rows

    def fit_zero(self, expr):
        r"""Lay out the condition ``expr = 0``: the expression broken at ``+``/``-``, ``= 0`` at its end.

        Returns what :meth:`fit` returns.
        """
        expr = sp.sympify(expr)
        tail = r" = 0"
        whole = self._wx(expr) + self._w("= 0")
        if whole <= self.width:
            rows = [Row("", [("", expr)], tail=tail)]
        else:
            rows = self._scalar("", expr, label_w=self._w("= 0") - _REL_W)
            rows[0] = Row("", rows[0].parts)
            rows[-1] = Row(rows[-1].label, rows[-1].parts, tail=tail)
        return self._name(rows), rows

    def _avail(self, labels) -> float:
        return self.width - max(self._w(l) for l in labels) - _REL_W

    def _matrix(self, lhs, M, entries):
        m, n = M.shape
        if M.is_zero_matrix or (n <= 10 and self._wx(M) <= self._avail([lhs])):
            return [Row(lhs, [("", M)])]
        if n > 1:  # consecutive columns side by side, as many as fit on a line, else one per line
            blocks, j = [], 0
            while j < n:
                k = j + 1
                while k < n and k - j < 10 and self._wx(M[:, j:k + 1]) <= self._avail([self._cols_label(lhs, j, k + 1)]):
                    k += 1
                blocks.append((self._cols_label(lhs, j, k), M[:, j:k]))
                j = k
            if all(self._wx(c) <= self._avail([l]) for l, c in blocks):
                starts = [0]
                for _, c in blocks:
                    starts.append(starts[-1] + c.cols)
                return [Row(l, [("", c)], index=("cols", a, b)) for (l, c), a, b in zip(blocks, starts, starts[1:])]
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
        for l, e, ij in items:
            entry = self._scalar(l, e, lw)
            entry[0].index = ij
            rows += entry
        if zeros:
            rows.append(Row(None, text=r"&\quad \text{(the other %s %s 0)}"
                            % ("entry" if zeros == 1 else f"{zeros} entries", "is" if zeros == 1 else "are")))
        return rows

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

    def _scalar(self, label, expr, label_w=None):
        lw = self._w(label) if label_w is None else label_w
        cap = self.width - lw - _REL_W
        if self._wx(expr) <= cap:
            return [Row(label, [("", expr)])]
        cont = cap - _CONT_W
        parts = [self._signed(t, k == 0) for k, t in enumerate(self._terms(expr))]
        # a term wider than a continuation line has its widest sums named first
        parts = [(sg, e if self._sign_w(sg, k == 0) + self._wx(e) <= cont
                  else self._shrink(e, cont - self._sign_w(sg, k == 0))) for k, (sg, e) in enumerate(parts)]
        if sum(self._sign_w(sg, k == 0) + self._wx(e) for k, (sg, e) in enumerate(parts)) <= cap:
            return [Row(label, parts)]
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
