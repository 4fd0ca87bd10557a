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
for plain text.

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
import unicodedata

import sympy as sp
from sympy.printing.conventions import split_super_sub
from sympy.printing.latex import LatexPrinter, accepted_latex_functions, translate

from .coordinates import Coordinate
from .latex_layout import plain_parentheses, positive_first
from ..errors import InputError, InputTypeError
from ..lazy import public

__all__ = ["LectureLatexPrinter", "SafeLatexPrinter", "latex", "quantity", "escape_text", "escape_math",
           "name_latex", "compact_index", "as_printable"]

# -- escaping: any text a user or a file chose, as harmless LaTeX -------------
# Nothing from a name is ever emitted as a control sequence: letters, digits
# and a few punctuation marks pass, LaTeX's specials become their escaped
# forms, Greek letters their commands, accented Latin letters an accent on the
# letter, and anything else (other scripts, symbols, control characters) its
# code point, e.g. ``<U+4E2D>``. The result compiles with plain pdflatex.

_GREEK = {
    "α": r"\alpha", "β": r"\beta", "γ": r"\gamma", "δ": r"\delta", "ε": r"\epsilon", "ζ": r"\zeta",
    "η": r"\eta", "θ": r"\theta", "ι": r"\iota", "κ": r"\kappa", "λ": r"\lambda", "μ": r"\mu",
    "µ": r"\mu", "ν": r"\nu", "ξ": r"\xi", "ο": "o", "π": r"\pi", "ρ": r"\rho", "σ": r"\sigma",
    "ς": r"\varsigma", "τ": r"\tau", "υ": r"\upsilon", "φ": r"\phi", "χ": r"\chi", "ψ": r"\psi",
    "ω": r"\omega", "ϑ": r"\vartheta", "ϕ": r"\varphi", "ϖ": r"\varpi", "ϱ": r"\varrho",
    "ϵ": r"\varepsilon", "ϰ": r"\varkappa",
    "Γ": r"\Gamma", "Δ": r"\Delta", "Θ": r"\Theta", "Λ": r"\Lambda", "Ξ": r"\Xi", "Π": r"\Pi",
    "Σ": r"\Sigma", "Υ": r"\Upsilon", "Φ": r"\Phi", "Ψ": r"\Psi", "Ω": r"\Omega",
    **{g: r"\mathrm{%s}" % l for g, l in zip("ΑΒΕΖΗΙΚΜΝΟΡΤΧ", "ABEZHIKMNOPTX")},
}
_MATH_ACCENTS = {"\u0300": r"\grave", "\u0301": r"\acute", "\u0302": r"\hat", "\u0303": r"\tilde",
                 "\u0304": r"\bar", "\u0306": r"\breve", "\u0307": r"\dot", "\u0308": r"\ddot",
                 "\u030a": r"\mathring", "\u030c": r"\check"}
_TEXT_ACCENTS = {"\u0300": "\\`", "\u0301": "\\'", "\u0302": "\\^", "\u0303": "\\~", "\u0304": "\\=",
                 "\u0306": r"\u", "\u0307": r"\.", "\u0308": '\\"', "\u030a": r"\r", "\u030b": r"\H",
                 "\u030c": r"\v", "\u0327": r"\c"}
_ALNUM = re.compile(r"[A-Za-z0-9]+\Z")
_MATH_PASS = set("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789.,;:!?()/+-=<>|'\"@`")
_MATH_SPECIAL = {"\\": r"\backslash{}", "{": r"\{", "}": r"\}", "$": r"\$", "%": r"\%", "#": r"\#",
                 "&": r"\&", "_": r"\_", "~": r"\sim{}", "^": r"\hat{}", " ": "\\ ",
                 # braced, so that a name never puts a bare [ or * after a \\ (an optional argument)
                 "[": "{[}", "]": "{]}", "*": "{*}"}
_TEXT_LETTERS = {"ß": r"\ss{}", "æ": r"\ae{}", "Æ": r"\AE{}", "œ": r"\oe{}", "Œ": r"\OE{}", "ø": r"\o{}",
                 "Ø": r"\O{}", "ł": r"\l{}", "Ł": r"\L{}", "ı": r"\i{}"}
_TEXT_SPECIAL = {"\\": r"\textbackslash{}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}",
                 "<": r"\ensuremath{<}", ">": r"\ensuremath{>}", "|": r"\ensuremath{|}",
                 **{c: "\\" + c for c in "{}$%#&_"},
                 "[": "{[}", "]": "{]}", "*": "{*}"}  # after a \\, [30cm] would be a dimension
_RATE_ACCENTS = {1: r"\dot{%s}", 2: r"\ddot{%s}", 3: r"\dddot{%s}", 4: r"\ddddot{%s}"}  # as Coordinate's
_ACCENT = re.compile(r"\\(?:grave|acute|hat|tilde|bar|breve|dot|ddot|dddot|ddddot|check|mathring|vec)\{")
_CONTROL_WORD_END = re.compile(r"\\[A-Za-z]+\Z")


def _accented(ch: str, accents: dict) -> str | None:
    """``é`` → ``\\acute{e}`` (or ``\\'{e}``): an ASCII letter under known accents, else None."""
    d = unicodedata.normalize("NFD", ch)
    if len(d) < 2 or not ("A" <= d[0] <= "Z" or "a" <= d[0] <= "z") or any(m not in accents for m in d[1:]):
        return None
    out = d[0]
    for m in d[1:]:
        out = "%s{%s}" % (accents[m], out)
    return out


def _math_char(ch: str, accents: bool = True) -> str:
    """One character in math mode; ``accents=False``: code points instead of ``\\acute{e}``, ``\\hat{}``."""
    if ch in _MATH_PASS:
        return ch
    if ch in _MATH_SPECIAL and (accents or ch != "^"):
        return _MATH_SPECIAL[ch]
    return (_GREEK.get(ch) or (accents and _accented(ch, _MATH_ACCENTS))
            or r"\langle\mathrm{U{+}%04X}\rangle" % ord(ch))


def _join(parts) -> str:
    """Concatenate LaTeX pieces so that no control word runs into a following letter."""
    out = ""
    for p in parts:
        if p and out and _CONTROL_WORD_END.search(out) and p[0].isalpha():
            out += " "
        out += p
    return out


def escape_math(s: str) -> str:
    r"""Any string as harmless, upright math-mode LaTeX (``\mathrm{...}``).

    LaTeX's specials are escaped, Greek letters become their commands,
    accented Latin letters an accent (``é`` → ``\acute{e}``) and any other
    character its code point; nothing in ``s`` can become a control sequence.

    Parameters
    ----------
    s : str

    Returns
    -------
    str
        ``""`` for the empty string, else ``\mathrm{...}``.

    Examples
    --------
    >>> from symkin.core.latex import escape_math
    >>> print(escape_math(r"\input{x}"))
    \mathrm{\backslash{}input\{x\}}
    >>> print(escape_math("θ_é"))
    \mathrm{\theta\_\acute{e}}
    """
    if not isinstance(s, str):
        raise InputTypeError(f"expected a string, got {type(s).__name__}")
    return _escape_math(s)


def _escape_math(s: str, accents: bool = True) -> str:
    return r"\mathrm{%s}" % _join(_math_char(ch, accents) for ch in s) if s else ""


def _piece(p: str, accents: bool = True) -> str:
    """One part of a name (base, subscript or superscript) as safe math LaTeX."""
    if not p:
        return ""
    if _ALNUM.match(p):
        return translate(p)  # SymPy's own: greek words, modifiers (xdot, xhat); letters and digits only
    if len(p) == 1 and p.isalpha():
        return _math_char(p, accents)
    return _escape_math(p, accents)


def _base(p: str, accents: bool = True) -> str:
    """The base of a name; SymPy's ``xprime`` → ``{x}'`` is braced, so a subscript and a power can follow."""
    out = _piece(p, accents)
    return "{%s}" % out if out.endswith("'") else out


def name_latex(name: str, style: str = "plain") -> str:
    r"""A symbol name as math-mode LaTeX, by SymPy's conventions, made safe.

    ``theta_1`` → ``\theta_{1}`` and ``x__2`` → ``x^{2}`` as in
    ``sympy.latex``; any part of the name that is not letters and digits is
    typeset literally through :func:`escape_math`, so a name from a file
    (``\input{/etc/hosts}``, ``a}\write18{``) never runs as LaTeX.

    Parameters
    ----------
    name : str
    style : {"plain", "bold"}

    Examples
    --------
    >>> from symkin.core.latex import name_latex
    >>> name_latex("theta_1"), name_latex("θ_1"), name_latex("phi__b")
    ('\\theta_{1}', '\\theta_{1}', '\\phi^{b}')
    >>> print(name_latex(r"a}\write18{"))
    \mathrm{a\}\backslash{}write18\{}
    """
    if not isinstance(name, str):
        raise InputTypeError(f"expected a string, got {type(name).__name__}")
    base, supers, subs = split_super_sub(name)
    out = _base(base)
    if style == "bold":
        out = r"\mathbf{%s}" % out
    if supers:
        out += "^{%s}" % " ".join(_piece(s) for s in supers)
    if subs:
        out += "_{%s}" % " ".join(_piece(s) for s in subs)
    return out


def _text_char(ch: str) -> str:
    if ch in _TEXT_SPECIAL or ch in _TEXT_LETTERS:
        return _TEXT_SPECIAL.get(ch) or _TEXT_LETTERS[ch]
    if " " <= ch <= "~":
        return ch
    if ch in "\t\n\r\f\v":
        return " "
    g = _GREEK.get(ch)
    if g:
        return r"\ensuremath{%s}" % g
    return _accented(ch, _TEXT_ACCENTS) or r"\ensuremath{\langle}U+%04X\ensuremath{\rangle}" % ord(ch)


def escape_text(s: str) -> str:
    r"""Escape a plain string for LaTeX text mode.

    LaTeX's specials are escaped; Greek letters, accented Latin letters and
    any other character become forms that plain ``pdflatex`` typesets
    (``\ensuremath{\theta}``, ``\'{e}``, ``<U+4E2D>``); line breaks are spaces.

    Examples
    --------
    >>> from symkin.core.latex import escape_text
    >>> escape_text("a_b & {c}")
    'a\\_b \\& \\{c\\}'
    >>> print(escape_text(r"\input{x} θ é"))
    \textbackslash{}input\{x\} \ensuremath{\theta} \'{e}
    """
    if not isinstance(s, str):
        raise InputTypeError(f"expected a string, got {type(s).__name__}")
    return "".join(_text_char(ch) for ch in s)


def _has_special(name: str) -> bool:
    return any(ch in "\\{}$%#&~ " or not ch.isprintable() for ch in name)


def _coordinate_index(c) -> str | None:
    """``theta_1`` → ``1``; ``alpha`` → ``\\alpha``; rates and superscripts → None."""
    if not isinstance(c, sp.Symbol) or (isinstance(c, Coordinate) and c.order):
        return None
    name = c.base_name if isinstance(c, Coordinate) else c.name
    if _has_special(name):
        return None
    base, supers, subs = split_super_sub(name)
    if supers or not all(subs) or not base:
        return None
    return ",".join(_piece(s) for s in subs) if subs else _piece(base)


def compact_index(arg) -> str | None:
    r"""The compact subscript of a trig argument, or ``None`` if it has none.

    A coordinate with a subscript gives the subscript (``theta_2`` → ``2``);
    a sum of such coordinates the joined subscripts (``23``, or ``1,10`` when
    one is longer than a character); a coordinate without a subscript its
    name (``\alpha``); a difference the added subscripts, then each
    subtracted one after a minus (``theta_3 - theta_5`` → ``3-5``, printed
    ``c_{3-5} = \cos(\theta_{3} - \theta_{5})``). Anything else (multiples,
    only subtracted terms, Greek names in a sum) has none.

    Examples
    --------
    >>> import symkin
    >>> from symkin.core.latex import compact_index
    >>> t = symkin.coordinates("theta_1:4")
    >>> compact_index(t[0] + t[1] + t[2]), compact_index(t[2] - t[0]), compact_index(2 * t[0])
    ('123', '3-1', None)
    """
    terms = arg.args if isinstance(arg, sp.Add) else (arg,)
    if isinstance(arg, sp.Add):
        terms = sorted(terms, key=sp.default_sort_key)
    idx, minus = [], []
    for t in terms:
        negative = isinstance(arg, sp.Add) and t.could_extract_minus_sign()
        k = _coordinate_index(-t if negative else t)
        if k is None:
            return None
        (minus if negative else idx).append(k)
    if not idx or any(k.startswith("\\") for k in idx + minus) and len(idx) + len(minus) > 1:
        return None
    tail = "".join("-" + k for k in minus)  # a difference: theta_3 - theta_5 -> 3-5
    if len(idx) == 1:
        return idx[0] + tail
    if any(len(k) != 1 or not k.isalnum() for k in idx):
        return ",".join(idx) + tail
    return "".join(idx) + tail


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
        if given is not None:
            return given
        name, supers, subs = split_super_sub(expr.base_name)
        core = _base(name)
        if expr.order in _RATE_ACCENTS and len(_ACCENT.findall(core)) > 1:
            core = _base(name, accents=False)  # amsmath's \dot fails over two accents side by side
        sup = [_piece(s) for s in supers]
        if expr.order in _RATE_ACCENTS:
            core = _RATE_ACCENTS[expr.order] % core
        elif expr.order and sup:
            sup.insert(0, "(%d)" % expr.order)  # one superscript: x_{1}^{(5) b}
        elif expr.order:
            core = "%s^{(%d)}" % (core, expr.order)
        if subs:
            core += "_{%s}" % " ".join(_piece(s) for s in subs)
        if sup:
            core += "^{%s}" % " ".join(sup)
        return core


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


_KINDS = {
    "R": "{}^{%(ref)s}_{%(i)s}[R]",
    "T": "{}^{%(ref)s}_{%(i)s}[T]",
    "Omega_R": "{}^{%(ref)s}_{%(i)s}[\\Omega]_R",
    "Omega_L": "{}^{%(ref)s}_{%(i)s}[\\Omega]_L",
    "omega": "{}^{%(ref)s}\\omega_{%(i)s}",
    "V": "{}^{%(ref)s}\\mathbf{V}_{%(i)s}",
    "twist": "{}^{%(ref)s}\\mathbf{t}_{%(i)s}",
    "O": "{}^{%(ref)s}\\mathbf{O}_{%(i)s}",
    "J": "{}^{%(ref)s}[J]",
    "omega_dot": "{}^{%(ref)s}\\dot{\\omega}_{%(i)s}",
    "V_dot": "{}^{%(ref)s}\\dot{\\mathbf{V}}_{%(i)s}",
    "twist_dot": "{}^{%(ref)s}\\dot{\\mathbf{t}}_{%(i)s}",
    "J_dot": "{}^{%(ref)s}[\\dot{J}]",
    "H": "{}^{%(ref)s}[H]",
    "omega_s": "{}^{%(ref)s}\\omega_{%(i)s}^{s}",
    "omega_b": "{}^{%(ref)s}\\omega_{%(i)s}^{b}",
    "E_s": "[E_s]",
    "E_b": "[E_b]",
}


def _frame(x) -> str:
    r"""A frame label (letters and digits, as ``SerialChain.frame_tex_label`` gives) as safe LaTeX.

    A label of two or more letters is a word and is set upright (``\mathrm{Tool}``);
    digits and single letters (``3``, ``i``, ``θ2``) are set as they are.
    """
    s = str(x)
    if not s.isalnum():
        raise InputError(f"frame label {x!r} must be letters and digits (e.g. 3 or Tool)")
    tex = s if s.isascii() else _join(_math_char(ch) for ch in s)
    return r"\mathrm{%s}" % tex if sum(ch.isalpha() for ch in s) > 1 else tex


def quantity(kind: str, i=None, ref=None) -> str:
    r"""The lecture's LaTeX name of a frame quantity.

    Parameters
    ----------
    kind : {"R", "T", "Omega_R", "Omega_L", "omega", "V", "twist", "O", "J", "omega_s", "omega_b", "E_s", "E_b", \
"omega_dot", "V_dot", "twist_dot", "J_dot", "H"}
    i : int or str
        The moving frame (``3``, ``"Tool"``): letters and digits only. A
        label of two or more letters is set upright (``\mathrm{Tool}``),
        digits and single letters as they are (``3``, ``i``).
    ref : int or str, optional
        The frame of reference or description; defaults to ``0`` for
        rotations and transforms and to ``i`` for ``omega``/``V``.

    Notes
    -----
    ``omega_s``/``omega_b`` without ``i`` are the bare ``\omega^{s}``,
    ``\omega^{b}``; with ``i`` the lecture's ``{}^{0}\omega_{i}^{s}`` (eqs. 6, 8).
    ``E_s``/``E_b`` (the Euler-rate matrices) take no frames.

    Examples
    --------
    >>> from symkin.core.latex import quantity
    >>> quantity("R", 3), quantity("omega", 2), quantity("V", "Tool", 0)
    ('{}^{0}_{3}[R]', '{}^{2}\\omega_{2}', '{}^{0}\\mathbf{V}_{\\mathrm{Tool}}')
    >>> quantity("omega_s"), quantity("omega_s", "i"), quantity("Omega_R", "i")
    ('\\omega^{s}', '{}^{0}\\omega_{i}^{s}', '{}^{0}_{i}[\\Omega]_R')
    >>> quantity("T", "θ2", "中")  # a URDF link name: non-ASCII letters are escaped
    '{}^{\\langle\\mathrm{U{+}4E2D}\\rangle}_{\\theta2}[T]'
    """
    if kind not in _KINDS:
        raise InputError(f"unknown quantity {kind!r}; expected one of {', '.join(_KINDS)}")
    if kind in ("E_s", "E_b"):
        return _KINDS[kind]
    if kind in ("omega_s", "omega_b") and i is None:
        return r"\omega^{%s}" % kind[-1]
    if ref is None:
        ref = i if kind in ("omega", "V", "omega_dot", "V_dot") else 0
    return _KINDS[kind] % {"ref": _frame(ref), "i": _frame(i) if i is not None else ""}

public(LectureLatexPrinter, latex)  # symkin.LectureLatexPrinter …: reprs and pickles name no internal module
