r"""The lecture's names in LaTeX, made safe: symbol and coordinate names, the compact
subscripts of ``c_{23}``, frame quantities, and any text a user or a file chose.

:func:`name_latex` prints a symbol name by SymPy's conventions (``theta_1`` →
``\theta_{1}``) and :func:`coordinate_latex` a coordinate with its rate's dots;
any part of a name that is not letters and digits (braces, backslashes,
``$ % # & ~``, unicode) is typeset literally, never run as LaTeX;
:func:`escape_math` and :func:`escape_text` do the same for any string in math
and text mode. :func:`compact_index` gives the subscript of the lecture's
``c_{1}``, ``s_{23}``; :func:`quantity` the frame-annotated names
(``{}^{0}_{i}[R]``, ``{}^{i}\omega_{i}``, ``{}^{i}\mathbf{V}_{i}``). The
printers that use them are in :mod:`symkin.core.latex`, which re-exports them.

References
----------
Ghosal, lecture 19: notation of eqs. 2, 3, 5, 13–18.

Examples
--------
>>> from symkin.core.latex_names import name_latex, quantity
>>> name_latex("theta_1"), quantity("R", 3)
('\\theta_{1}', '{}^{0}_{3}[R]')
"""

from __future__ import annotations

import re
import unicodedata

import sympy as sp
from sympy.printing.conventions import split_super_sub
from sympy.printing.latex import translate

from .coordinates import Coordinate
from ..errors import InputError, InputTypeError

__all__ = ["escape_math", "escape_text", "name_latex", "coordinate_latex", "compact_index", "quantity"]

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


def coordinate_latex(base_name: str, order: int = 0) -> str:
    r"""A coordinate's LaTeX (``\dot{\theta}_{1}``): its name made safe as by :func:`name_latex`, under its dots.

    Parameters
    ----------
    base_name : str
        The coordinate's name (``theta_1``, ``x__b``).
    order : int
        How often it is differentiated: 1 to 4 are dots over the base
        (``\dot``, ``\ddot``, ``\dddot``, ``\ddddot``), a higher order a
        parenthesised superscript (``x^{(5)}``).

    Examples
    --------
    >>> from symkin.core.latex_names import coordinate_latex
    >>> coordinate_latex("theta_1"), coordinate_latex("theta_1", 2), coordinate_latex("x__b", 5)
    ('\\theta_{1}', '\\ddot{\\theta}_{1}', 'x^{(5) b}')
    """
    name, supers, subs = split_super_sub(base_name)
    core = _base(name)
    if order in _RATE_ACCENTS and len(_ACCENT.findall(core)) > 1:
        core = _base(name, accents=False)  # amsmath's \dot fails over two accents side by side
    sup = [_piece(s) for s in supers]
    if order in _RATE_ACCENTS:
        core = _RATE_ACCENTS[order] % core
    elif order and sup:
        sup.insert(0, "(%d)" % order)  # one superscript: x_{1}^{(5) b}
    elif order:
        core = "%s^{(%d)}" % (core, order)
    if subs:
        core += "_{%s}" % " ".join(_piece(s) for s in subs)
    if sup:
        core += "^{%s}" % " ".join(sup)
    return core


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
