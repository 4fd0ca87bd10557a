r"""LaTeX in the lecture's notation.

:class:`LectureLatexPrinter` is a ``sympy.printing.latex.LatexPrinter``
subclass (no global switches, no monkeypatching) that prints

* ``cos θ_1`` as ``c_{1}``, ``sin(θ_2+θ_3)`` as ``s_{23}``, ``cos(θ_1+θ_2+θ_3)``
  as ``c_{123}``, ``cos α`` as ``c_{\alpha}`` (eq. 5's style);
* rates as ``\dot{\theta}_{1}`` (through :class:`symkin.Coordinate`'s hook);
* matrices with parentheses, as on the slides.

Frame-annotated names (``{}^{0}_{i}[R]``, ``{}^{i}\omega_{i}``,
``{}^{i}\mathbf{V}_{i}``, ``{}^{0}_{i}[\Omega]_R``, ``\omega^{s}``) come from
:func:`quantity`. Symbol names are printed by :func:`name_latex`: any part of a name that is
not letters and digits (braces, backslashes, ``$ % # & ~``, unicode) is
typeset literally, never run as LaTeX; :func:`escape_text` does the same
for plain text. Those names live in :mod:`symkin.core.latex_names` and are
importable from here too; this module holds the printers.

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
from sympy.printing.latex import LatexPrinter, accepted_latex_functions

from .coordinates import Coordinate
from .latex_layout import plain_parentheses, positive_first
from .latex_names import coordinate_latex, compact_index, escape_math, escape_text, name_latex, quantity
from ..errors import InputTypeError
from ..lazy import public

__all__ = ["LectureLatexPrinter", "SafeLatexPrinter", "latex", "quantity", "escape_text", "escape_math",
           "name_latex", "compact_index", "as_printable"]


#: Function names SymPy's printer writes as a command of its own (``\cos``, ``\sinh``).
_SYMPY_FUNCTION_WORDS = frozenset(accepted_latex_functions)
#: A function name of letters, digits and underscores: SymPy prints it safely (\operatorname{atan}_{2}).
_PLAIN_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*")


class SafeLatexPrinter(LatexPrinter):
    r"""``sympy``'s LaTeX printer, except that symbol names are printed safely.

    Every :class:`~sympy.Symbol` and :class:`symkin.Coordinate` name goes
    through :func:`name_latex`: names of letters, digits, ``_`` and ``^``
    print as in ``sympy.latex``; anything else in a name is typeset
    literally and can never run as a LaTeX command.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.latex import SafeLatexPrinter
    >>> print(SafeLatexPrinter().doprint(sp.Symbol(r"\input{x}") + sp.Symbol("theta_1")))
    \mathrm{\backslash{}input\{x\}} + \theta_{1}
    """

    def _print(self, expr, **kwargs):
        # a Coordinate prints itself through ``_latex`` with SymPy's unescaped translate
        if isinstance(expr, Coordinate):
            self._print_level += 1
            try:
                return self._print_Coordinate(expr)
            finally:
                self._print_level -= 1
        return super()._print(expr, **kwargs)

    def _print_Symbol(self, expr, style="plain"):
        given = self._settings["symbol_names"].get(expr)
        return given if given is not None else name_latex(expr.name, style)

    def _hprint_Function(self, func: str) -> str:
        # an undefined function's name (sympy.Function("f_1")) is a name like a symbol's: made safe the same
        # way; SymPy's own functions (cos, sinh, ...) keep their commands
        if func in _SYMPY_FUNCTION_WORDS or _PLAIN_NAME.fullmatch(func):  # SymPy's form is safe for these
            return super()._hprint_Function(func)
        return name_latex(func)

    def _print_Coordinate(self, expr):
        """As ``Coordinate._latex`` (``\\dot{\\theta}_{1}``), with every part of the name escaped."""
        given = self._settings["symbol_names"].get(expr)
        return given if given is not None else coordinate_latex(expr.base_name, expr.order)


class LectureLatexPrinter(SafeLatexPrinter):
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

        A subtracted term is not printed first where an added one of the same
        first rate exists: ``c_{2} l_{2} - s_{1} l_{1}``, not ``- s_{1} l_{1} + c_{2} l_{2}``
        (the expression is unchanged; only its printing order).

        ``(l_1 s_{23} + l_2 s_3) \\dot{\\theta}_1 + l_2 s_3 \\dot{\\theta}_2``, as on the slides.
        """
        terms = super()._as_ordered_terms(expr, order=order)

        def key(t):
            rates = sorted((r.base_name, r.order) for r in t.atoms(Coordinate) if r.order)
            return (0, rates[0]) if rates else (1, ("", 0))

        return positive_first(sorted(terms, key=key), key)

    def doprint(self, expr):
        r"""LaTeX of ``expr``; ``\left( … \right)`` only around tall content (fractions, roots, matrices).

        With ``compact=False`` SymPy's own ``\left( … \right)`` everywhere.

        Around letters, indices and dotted rates TeX's ``\left(`` grows past
        the text's parentheses (a ``\dot`` is enough): the slides' plain
        ``(\dot{\theta}_{2} + \dot{\theta}_{3})`` is printed instead.

        Examples
        --------
        >>> import symkin
        >>> t2, t3 = symkin.coordinates("theta_2 theta_3")
        >>> print(symkin.LectureLatexPrinter().doprint(t2 * (symkin.dot(t2) + symkin.dot(t3))))
        \theta_{2} (\dot{\theta}_{2} + \dot{\theta}_{3})
        """
        tex = super().doprint(expr)
        return plain_parentheses(tex) if self._settings.get("compact", True) else tex

    def _print_Mul(self, expr):
        """Factors in the slides' order: lengths, sines/cosines by angle, sums, rates."""
        coeff, factors = expr.as_coeff_mul(rational=False)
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
    return SafeLatexPrinter(settings).doprint(as_printable(expr))


def as_printable(expr):
    """``expr`` as something SymPy's printers take (numbers and lists become SymPy objects).

    Raises
    ------
    TypeError
        Naming the type, for anything else.

    Examples
    --------
    >>> from symkin.core.latex import as_printable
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
    raise InputTypeError(f"cannot print an object of type {type(expr).__name__} as LaTeX")

public(LectureLatexPrinter, latex)  # symkin.LectureLatexPrinter …: reprs and pickles name no internal module
