r"""LaTeX in the lecture's notation.

:class:`LectureLatexPrinter` is a ``sympy.printing.latex.LatexPrinter``
subclass (no global switches, no monkeypatching) that prints

* ``cos θ_1`` as ``c_{1}``, ``sin(θ_2+θ_3)`` as ``s_{23}``, ``cos(θ_1+θ_2+θ_3)``
  as ``c_{123}``, ``cos α`` as ``c_{\alpha}`` (eq. 5's style);
* rates as ``\dot{\theta}_{1}`` (through :class:`symkin.Coordinate`'s hook);
* matrices with parentheses, as on the slides.

Frame-annotated names (``{}^{0}_{i}[R]``, ``{}^{i}\omega_{i}``,
``{}^{i}\mathbf{V}_{i}``, ``{}^{0}_{i}[\Omega]_R``, ``\omega^{s}``) come from
:func:`quantity`. User symbol names that would break LaTeX (braces,
backslashes, ``$ % # & ~``) are escaped.

References
----------
Ghosal, lecture 19: notation of eqs. 2, 3, 5, 13–18.

Examples
--------
>>> import symkin
>>> from sympy import sin, cos
>>> t1, t2, t3 = symkin.coordinates("theta_1:4")
>>> symkin.latex(cos(t1) + sin(t2 + t3))
's_{23} + c_{1}'
>>> symkin.latex(cos(t1), compact=False)
'\\cos{\\left(\\theta_{1} \\right)}'
"""

from __future__ import annotations

import re

import sympy as sp
from sympy.printing.conventions import split_super_sub
from sympy.printing.latex import LatexPrinter, translate

from .coords import Coordinate

__all__ = ["LectureLatexPrinter", "latex", "quantity", "escape_text", "compact_index", "as_printable"]

_BAD_CHARS = {"{": r"\{", "}": r"\}", "\\": r"\backslash{}", "$": r"\$", "%": r"\%",
              "#": r"\#", "&": r"\&", "~": r"\sim{}"}


def escape_text(s: str) -> str:
    r"""Escape a plain string for LaTeX text mode.

    Examples
    --------
    >>> from symkin.printing import escape_text
    >>> escape_text("a_b & {c}")
    'a\\_b \\& \\{c\\}'
    """
    if not isinstance(s, str):
        raise TypeError(f"expected a string, got {type(s).__name__}")
    out = []
    for ch in s:
        if ch == "\\":
            out.append(r"\textbackslash{}")
        elif ch in "{}$%#&_":
            out.append("\\" + ch)
        elif ch == "~":
            out.append(r"\textasciitilde{}")
        elif ch == "^":
            out.append(r"\textasciicircum{}")
        else:
            out.append(ch)
    return "".join(out)


def _coordinate_index(c) -> str | None:
    """``theta_1`` → ``1``; ``alpha`` → ``\\alpha``; rates and superscripts → None."""
    if not isinstance(c, sp.Symbol) or (isinstance(c, Coordinate) and c.order):
        return None
    name = c.base_name if isinstance(c, Coordinate) else c.name
    if any(ch in name for ch in _BAD_CHARS):
        return None
    base, supers, subs = split_super_sub(name)
    if supers:
        return None
    if subs:
        return ",".join(translate(s) for s in subs) if len(subs) > 1 else translate(subs[0])
    return translate(base)


def compact_index(arg) -> str | None:
    r"""The compact subscript of a trig argument, or ``None`` if it has none.

    A coordinate with a subscript gives the subscript (``theta_2`` → ``2``);
    a sum of such coordinates the joined subscripts (``23``, or ``1,10`` when
    one is longer than a character); a coordinate without a subscript its
    name (``\alpha``). Anything else (differences, multiples) has none.

    Examples
    --------
    >>> import symkin
    >>> from symkin.printing import compact_index
    >>> t = symkin.coordinates("theta_1:4")
    >>> compact_index(t[0] + t[1] + t[2]), compact_index(t[0] - t[1])
    ('123', None)
    """
    terms = arg.args if isinstance(arg, sp.Add) else (arg,)
    if isinstance(arg, sp.Add):
        terms = sorted(terms, key=sp.default_sort_key)
    idx = []
    for t in terms:
        k = _coordinate_index(t)
        if k is None:
            return None
        idx.append(k)
    if len(idx) == 1:
        return idx[0]
    if any(len(k) != 1 or not k.isalnum() for k in idx):
        return None if any(k.startswith("\\") for k in idx) else ",".join(idx)
    return "".join(idx)


class LectureLatexPrinter(LatexPrinter):
    r"""LaTeX printer with the lecture's compact notation.

    Parameters
    ----------
    compact : bool
        Print ``c_{1}``, ``s_{23}`` for sines and cosines of coordinates.
    **settings
        Any ``sympy.latex`` setting.

    Attributes
    ----------
    used : set of (str, str, Expr)
        The compact symbols printed so far, as ``(letter, index, argument)``,
        for a definitions block.

    Examples
    --------
    >>> import symkin
    >>> from sympy import cos, Matrix
    >>> t1, = symkin.coordinates("theta_1")
    >>> p = symkin.LectureLatexPrinter()
    >>> p.doprint(Matrix([cos(t1)**2]))
    '\\begin{pmatrix}c_{1}^{2}\\end{pmatrix}'
    >>> sorted(u[:2] for u in p.used)
    [('c', '1')]
    """

    printmethod = "_latex"
    _default_settings = dict(LatexPrinter._default_settings, compact=True)

    def __init__(self, settings=None, **kwargs):
        settings = dict(settings or {}, **kwargs)
        settings.setdefault("mat_str", "pmatrix")
        settings.setdefault("mat_delim", "")
        super().__init__(settings)
        self.used: set = set()

    def _trig(self, expr, letter, exp):
        if self._settings.get("compact", True):
            idx = compact_index(expr.args[0])
            if idx is not None:
                self.used.add((letter, idx, expr.args[0]))
                tex = "%s_{%s}" % (letter, idx)
                return tex if exp is None else "%s^{%s}" % (tex, exp)
        return None

    def _print_cos(self, expr, exp=None):
        return self._trig(expr, "c", exp) or self._plain_trig(expr, exp)

    def _print_sin(self, expr, exp=None):
        return self._trig(expr, "s", exp) or self._plain_trig(expr, exp)

    def _plain_trig(self, expr, exp):
        """SymPy's own form, ``\\sin^{2}{\\left(x \\right)}``."""
        name = "\\" + expr.func.__name__
        inner = self._print(expr.args[0])
        if exp is not None:
            return r"%s^{%s}{\left(%s \right)}" % (name, exp, inner)
        return r"%s{\left(%s \right)}" % (name, inner)

    def _as_ordered_terms(self, expr, order=None):
        """Terms in SymPy's order, then stably by the first joint rate they hold.

        ``(l_1 s_{23} + l_2 s_3) \\dot{\\theta}_1 + l_2 s_3 \\dot{\\theta}_2``, as on the slides.
        """
        terms = super()._as_ordered_terms(expr, order=order)

        def key(t):
            rates = sorted((r.base_name, r.order) for r in t.atoms(Coordinate) if r.order)
            return (0, rates[0]) if rates else (1, ("", 0))

        return sorted(terms, key=key)

    def _print_Mul(self, expr):
        """Factors in the slides' order: lengths, sines/cosines by angle, sums, rates."""
        coeff, factors = expr.as_coeff_mul()
        if len(factors) < 2:
            return super()._print_Mul(expr)

        def key(f):
            b = f.base if f.is_Pow and f.exp.is_Integer and f.exp > 0 else f
            if isinstance(b, Coordinate):
                return (1, sp.default_sort_key(b)) if b.order == 0 else (5, sp.default_sort_key(b))
            if b.is_Symbol:
                return (0, sp.default_sort_key(b))
            if isinstance(b, (sp.sin, sp.cos)):
                return (2, sp.default_sort_key(b.args[0]), isinstance(b, sp.sin))
            if b.is_Add:
                return (4, sp.default_sort_key(b))
            return (3, sp.default_sort_key(b))

        ordered = sorted(factors, key=key)
        saved = self._settings["order"]
        self._settings["order"] = "none"
        try:
            return super()._print_Mul(sp.Mul(coeff, *ordered, evaluate=False) if coeff != 1
                                      else sp.Mul(*ordered, evaluate=False))
        finally:
            self._settings["order"] = saved

    def _print_Symbol(self, expr, style="plain"):
        name = expr.name
        if any(ch in name for ch in _BAD_CHARS):
            return "".join(_BAD_CHARS.get(ch, ch) for ch in name)
        return super()._print_Symbol(expr, style)


def latex(expr, compact: bool = True, **settings) -> str:
    r"""LaTeX of an expression or matrix in the lecture's notation.

    Parameters
    ----------
    expr : sympy expression, Matrix, or an object with ``_latex``
    compact : bool
        ``True``: ``c_{1}``, ``s_{23}``, ``\dot{\theta}_{1}``, pmatrix.
        ``False``: plain ``sympy.latex`` output.
    **settings
        Passed to the printer (e.g. ``mat_delim="["``).

    Raises
    ------
    TypeError
        For objects SymPy cannot print (the message names the type).

    Examples
    --------
    >>> import symkin
    >>> from sympy import sin
    >>> t2, t3 = symkin.coordinates("theta_2 theta_3")
    >>> symkin.latex(symkin.dot(t2) * sin(t2 + t3))
    's_{23} \\dot{\\theta}_{2}'
    """
    if compact:
        printer_expr = as_printable(expr)
        return LectureLatexPrinter(settings).doprint(printer_expr)
    return sp.latex(as_printable(expr), **settings)


def as_printable(expr):
    """``expr`` as something SymPy's printers take (numbers and lists become SymPy objects).

    Raises
    ------
    TypeError
        Naming the type, for anything else.

    Examples
    --------
    >>> from symkin.printing import as_printable
    >>> as_printable([[1, 2]])
    Matrix([[1, 2]])
    """
    if hasattr(expr, "_latex") or isinstance(expr, (sp.Basic, sp.MatrixBase)):
        return expr
    if isinstance(expr, (int, float, complex, list, tuple)):
        try:
            return sp.sympify(expr, strict=True) if not isinstance(expr, (list, tuple)) else sp.Matrix(expr)
        except (sp.SympifyError, ValueError, TypeError):
            pass
    raise TypeError(f"cannot print an object of type {type(expr).__name__} as LaTeX")


_KINDS = {
    "R": "{}^{%(ref)s}_{%(i)s}[R]",
    "T": "{}^{%(ref)s}_{%(i)s}[T]",
    "Omega_R": "{}^{%(ref)s}_{%(i)s}[\\Omega]_R",
    "Omega_L": "{}^{%(ref)s}_{%(i)s}[\\Omega]_L",
    "omega": "{}^{%(ref)s}\\omega_{%(i)s}",
    "V": "{}^{%(ref)s}\\mathbf{V}_{%(i)s}",
    "O": "{}^{%(ref)s}\\mathbf{O}_{%(i)s}",
    "J": "{}^{%(ref)s}[J]",
    "omega_s": "\\omega^{s}",
    "omega_b": "\\omega^{b}",
}

_FRAME_RE = re.compile(r"^[A-Za-z0-9]+$")


def _frame(x) -> str:
    s = str(x)
    if not _FRAME_RE.match(s):
        raise ValueError(f"frame label {x!r} must be letters and digits (e.g. 3 or Tool)")
    return s


def quantity(kind: str, i=None, ref=None) -> str:
    r"""The lecture's LaTeX name of a frame quantity.

    Parameters
    ----------
    kind : {"R", "T", "Omega_R", "Omega_L", "omega", "V", "O", "J", "omega_s", "omega_b"}
    i : int or str
        The moving frame (``3``, ``"Tool"``).
    ref : int or str, optional
        The frame of reference or description; defaults to ``0`` for
        rotations and transforms and to ``i`` for ``omega``/``V``.

    Examples
    --------
    >>> from symkin.printing import quantity
    >>> quantity("R", 3), quantity("omega", 2), quantity("V", "Tool", 0)
    ('{}^{0}_{3}[R]', '{}^{2}\\omega_{2}', '{}^{0}\\mathbf{V}_{Tool}')
    """
    if kind not in _KINDS:
        raise ValueError(f"unknown quantity {kind!r}; expected one of {', '.join(_KINDS)}")
    if kind in ("omega_s", "omega_b"):
        return _KINDS[kind]
    if ref is None:
        ref = i if kind in ("omega", "V") else 0
    return _KINDS[kind] % {"ref": _frame(ref), "i": _frame(i) if i is not None else ""}
