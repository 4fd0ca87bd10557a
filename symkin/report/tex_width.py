r"""How wide a piece of display math will be, estimated without running TeX.

The document layout (:mod:`symkin.report.layout`) needs to know whether ``lhs =
rhs`` fits the text width before it chooses between one line, one matrix
column or entry per line, and line breaks at ``+`` and ``-``. It cannot run
``pdflatex`` (the user may not have it), so :func:`tex_width` walks the
LaTeX that :class:`symkin.LectureLatexPrinter` writes and adds up the
widths of Computer Modern's glyphs (cmmi10/cmr10 at 10 pt), the math
spacing around binary operators and relations, script sizes (70 % and
50 %), fractions, ``\left``/``\right`` delimiters and matrices
(``\arraycolsep`` = 5 pt). Unknown control words count as a wide glyph, so
the estimate errs on the wide side; ``tests/test_layout.py`` compares it
with widths that pdflatex measures.

Examples
--------
>>> from symkin.report.tex_width import tex_width
>>> round(tex_width("x"), 1), round(tex_width("x + y"), 1)
(5.8, 23.1)
>>> tex_width(r"c_{1}") < tex_width(r"\cos\theta_{1}")
True
>>> round(tex_width("x", size=11) / tex_width("x"), 2)
1.1

References
----------
Knuth, *The TeXbook*, ch. 18 (math spacing); Ghosal, lecture 19 notation.
"""

from __future__ import annotations

import re
from ..errors import InputTypeError

__all__ = ["tex_width", "text_width"]

# cmmi10 widths in pt at 10 pt (italic letters), rounded up
_ITALIC = dict(zip("abcdefghijklmnopqrstuvwxyz",
                   [5.3, 4.3, 4.4, 5.3, 4.7, 4.9, 4.8, 5.8, 3.5, 4.2, 5.3, 3.0, 8.8, 6.0, 4.9, 5.1, 4.5, 4.6,
                    4.7, 3.7, 5.8, 4.9, 7.2, 5.8, 5.0, 4.7]))
_ITALIC.update(dict(zip("ABCDEFGHIJKLMNOPQRSTUVWXYZ",  # J with its italic correction ([J] is everywhere)
                        [7.5, 7.6, 7.2, 8.3, 7.4, 6.5, 7.9, 8.3, 4.4, 6.5, 8.5, 6.9, 9.8, 8.1, 7.7, 6.5, 7.9,
                         7.6, 6.2, 5.9, 6.9, 5.9, 9.5, 8.3, 5.9, 6.9])))
_UPRIGHT_LOWER = 5.1   # cmr10 average lowercase
_UPRIGHT_UPPER = 7.4
_DIGIT = 5.0
_BIN = 7.8 + 2 * 2.23    # + - \times with medium spaces
_REL = 7.8 + 2 * 2.78    # = < > with thick spaces
_GREEK = {
    "alpha": 6.4, "beta": 5.7, "gamma": 5.2, "delta": 4.5, "epsilon": 4.1, "varepsilon": 4.7, "zeta": 4.4,
    "eta": 5.0, "theta": 4.7, "vartheta": 5.9, "iota": 3.5, "kappa": 5.8, "lambda": 5.9, "mu": 6.1,
    "nu": 5.2, "xi": 4.6, "pi": 5.8, "varpi": 8.3, "rho": 5.2, "varrho": 5.2, "sigma": 5.8,
    "varsigma": 4.4, "tau": 4.4, "upsilon": 5.7, "phi": 6.0, "varphi": 6.6, "chi": 6.3, "psi": 6.9,
    "omega": 6.3, "Gamma": 6.3, "Delta": 8.4, "Theta": 7.8, "Lambda": 7.0, "Xi": 6.7, "Pi": 7.6,
    "Sigma": 7.3, "Upsilon": 7.8, "Phi": 7.3, "Psi": 7.8, "Omega": 7.3, "ell": 4.2, "imath": 3.5,
}
_GREEK = {k: v * 1.05 for k, v in _GREEK.items()}  # pdflatex measures them a little wider (tests)
_FIXED = {  # control words with a fixed width at 10 pt (spacing included)
    "quad": 10.0, "qquad": 20.0, ",": 1.7, ":": 2.3, ";": 2.8, "!": -1.7, " ": 3.4, "enspace": 5.0,
    "cdot": 2.8 + 2 * 2.23, "times": _BIN, "pm": _BIN, "mp": _BIN, "circ": 5.0 + 2 * 2.23,
    "in": 6.7 + 2 * 2.78, "leq": _REL, "geq": _REL, "neq": _REL, "equiv": _REL, "approx": _REL,
    "Leftrightarrow": 10.0 + 2 * 2.78, "Rightarrow": 10.0 + 2 * 2.78, "to": 10.0 + 2 * 2.78,
    "triangleq": _REL, "ldots": 13.4, "cdots": 13.4, "dots": 13.4, "infty": 10.0, "partial": 5.7,
    "langle": 3.9, "rangle": 3.9, "{": 5.0, "}": 5.0, "|": 5.0, "backslash": 5.0, "&": 7.8,
    "%": 8.4, "$": 5.0, "#": 8.4, "_": 5.0, "sim": _REL, "ast": 5.0 + 2 * 2.23, "bullet": 5.0 + 2 * 2.23,
    "wedge": _BIN, "vee": _BIN, "sum": 14.5, "prod": 12.8, "hat": 5.0, "lbrace": 5.0, "rbrace": 5.0,
    "lvert": 2.8, "rvert": 2.8, "lVert": 5.0, "rVert": 5.0, "sqcup": _BIN, "mid": _REL,
}
#: The same in a sub- or superscript, where TeX adds no space around binary operators, relations and
#: punctuation (The TeXbook, ch. 18): the glyph alone.
_SCRIPT_FIXED = dict(_FIXED, cdot=2.8, times=7.8, pm=7.8, mp=7.8, circ=5.0, ast=5.0, bullet=5.0, wedge=7.8,
                     vee=7.8, sqcup=7.8, ldots=8.4, cdots=8.4, dots=8.4, **{"in": 6.7},
                     **dict.fromkeys(("leq", "geq", "neq", "equiv", "approx", "triangleq", "sim", "mid"), 7.8),
                     **dict.fromkeys(("Leftrightarrow", "Rightarrow", "to"), 10.0))
_SCRIPT_CHAR = {"+": 7.8, "-": 7.8, "=": 7.8, "<": 7.8, ">": 7.8, ",": 2.8, ";": 2.8}
_SCRIPT = 0.9  # a scale below this is a sub- or superscript
_OPERATORS = {"sin", "cos", "tan", "cot", "sec", "csc", "arcsin", "arccos", "arctan", "sinh", "cosh",
              "tanh", "det", "log", "ln", "exp", "max", "min", "operatorname", "atan", "atan2", "sign"}
_ONE_ARG_SAME = {"dot", "ddot", "dddot", "ddddot", "hat", "bar", "tilde", "vec", "check", "breve",
                 "acute", "grave", "mathring", "overline", "underline", "boldsymbol", "mathit",
                 "mathnormal", "ensuremath", "displaystyle", "mathcal", "mathscr", "widehat", "widetilde",
                 "left", "right"}
_MATRICES = {"matrix", "pmatrix", "bmatrix", "Bmatrix", "vmatrix", "Vmatrix", "smallmatrix", "array",
             "aligned", "gathered", "split", "cases"}
_OPENERS = {"(", "[", "{", "=", ",", "&", "\\left", "\\quad", "\\qquad", "^", "_", "\\\\"}
_TOKEN = re.compile(r"\\[A-Za-z]+\*?|\\.|\s+|.", re.S)
_DELIM = {"(": 3.9, ")": 3.9, "[": 2.8, "]": 2.8, "\\{": 5.0, "\\}": 5.0, "|": 2.8, "\\|": 5.0, ".": 1.2,
          "\\langle": 3.9, "\\rangle": 3.9, "\\lvert": 2.8, "\\rvert": 2.8, "/": 5.0}


def tex_width(tex: str, size: float = 10.0) -> float:
    r"""The estimated natural width, in pt, of ``tex`` set as display math.

    Parameters
    ----------
    tex : str
        Math-mode LaTeX, e.g. ``r"l_{1} c_{1} + l_{2} c_{12}"``.
    size : float
        The document's font size in pt (``10``, ``11`` or ``12``).

    Returns
    -------
    float
        Points (1/72.27 in); generous rather than tight.

    Examples
    --------
    >>> from symkin.report.tex_width import tex_width
    >>> w1 = tex_width(r"\begin{pmatrix}a & b\end{pmatrix}")
    >>> w2 = tex_width(r"\begin{pmatrix}a\\b\end{pmatrix}")
    >>> w1 > w2
    True
    """
    if not isinstance(tex, str):
        raise InputTypeError(f"expected LaTeX as a string, not {type(tex).__name__}")
    toks = [t for t in _TOKEN.findall(tex) if not t.isspace()]
    w, _, _ = _Seq(toks, size).run(0, 1.0, stop=())
    return max(w, 0.0) * size / 10.0


#: Script and scriptscript glyphs relative to the text's, by document size: cmr7/cmr5 at 10 pt, cmr8/cmr6 at
#: 11 and 12 pt (the article class), each relatively wider than its nominal 70 % / 50 %.
_SCRIPT_SCALE = {10: (0.8, 0.65), 11: (0.775, 0.62), 12: (0.74, 0.58)}


class _Seq:
    def __init__(self, toks, size=10.0):
        self.t = toks
        self.fixed = 10.0 / size  # a length that does not grow with the font (\arraycolsep, \scriptspace)
        self.small = _SCRIPT_SCALE.get(int(size), _SCRIPT_SCALE[10] if size < 10.5 else _SCRIPT_SCALE[12])

    def run(self, i, scale, stop):
        """Width of tokens from ``i`` up to a stop token at this level: ``(width, i, stopper)``."""
        total = 0.0
        t = self.t
        start = i
        while i < len(t):
            tok = t[i]
            if tok in stop:
                return total, i, tok
            if tok == "}":
                return total, i, "}"
            if tok in ("^", "_"):
                i, sw = self._scripts(i, scale)
                total += sw
                continue
            if tok in ("+", "-") and (i == start or t[i - 1] in _OPENERS):
                i, w = i + 1, 7.8 * scale  # unary: no binary spacing
            else:
                i, w = self._atom(i, scale, stop)
            total += w
        return total, i, None

    def _scripts(self, i, scale):
        """One or two scripts after an atom: the wider one counts (they stack)."""
        widths = []
        t = self.t
        small = self.small[0] if scale > 0.9 else self.small[1]
        while i < len(t) and t[i] in ("^", "_") and len(widths) < 2:
            i, w = self._atom(i + 1, small, ())
            widths.append(w)
        return i, (max(widths) if widths else 0.0) + 0.5 * self.fixed  # \scriptspace

    def _group(self, i, scale):
        """A braced group (or a single token) starting at ``i``: ``(i_after, width)``."""
        t = self.t
        if i < len(t) and t[i] == "{":
            w, j, _ = self.run(i + 1, scale, ())
            return j + 1, w
        return self._atom(i, scale, ())

    def _raw_group(self, i):
        """The text of a braced argument (for \\text, \\mathrm, environment names)."""
        t = self.t
        if i >= len(t) or t[i] != "{":
            return i + 1 if i < len(t) else i, t[i] if i < len(t) else ""
        depth, j, out = 1, i + 1, []
        while j < len(t) and depth:
            depth += t[j] == "{"
            depth -= t[j] == "}"
            if depth:
                out.append(t[j])
            j += 1
        return j, "".join(out)

    def _atom(self, i, scale, stop):
        t = self.t
        if i >= len(t):
            return i, 0.0
        tok = t[i]
        if tok == "{":
            return self._group(i, scale)
        script = scale < _SCRIPT
        if not tok.startswith("\\") or len(tok) == 2 and not tok[1].isalpha():
            if tok.startswith("\\"):
                return i + 1, (_SCRIPT_FIXED if script else _FIXED).get(tok[1:], 5.0) * scale
            return i + 1, (_SCRIPT_CHAR.get(tok) if script and tok in _SCRIPT_CHAR else _char(tok)) * scale
        name = tok[1:].rstrip("*")
        if name in ("left", "right", "bigl", "bigr", "Bigl", "Bigr", "big", "Big", "biggl", "biggr"):
            d = t[i + 1] if i + 1 < len(t) else "."
            return i + 2, (_DELIM.get(d, 5.0) + (1.5 if name != "left" and name != "right" else 1.0)) * scale
        if name == "frac" or name == "dfrac" or name == "tfrac":
            j, a = self._group(i + 1, scale)
            j, b = self._group(j, scale)
            return j, max(a, b) + 2.4 * scale
        if name == "sqrt":
            j, a = self._group(i + 1, scale)
            return j, a + 10.4 * scale  # the radical sign, as pdflatex sets it over a sum of squares
        if name in ("text", "textrm", "textit", "mathrm", "mathsf", "mathtt", "textnormal", "mbox"):
            j, raw = self._raw_group(i + 1)
            return j, _upright(raw) * scale
        if name in ("mathbf", "textbf", "bm"):
            j, a = self._group(i + 1, scale)
            return j, a * 1.2
        if name in _ONE_ARG_SAME:
            if name in ("displaystyle",):
                return i + 1, 0.0
            return self._group(i + 1, scale)
        if name in _OPERATORS:
            if name == "operatorname":
                j, raw = self._raw_group(i + 1)
                return j, (_upright(raw) + 1.7) * scale
            return i + 1, (len(name) * _UPRIGHT_LOWER + 1.7) * scale
        if name == "begin":
            return self._environment(i, scale)
        if name in ("notag", "nonumber", "limits", "nolimits", "relax"):
            return i + 1, 0.0
        if name in ("hspace", "kern", "hskip"):
            j, raw = self._raw_group(i + 1)
            m = re.match(r"\s*(-?[\d.]+)\s*(pt|em)", raw)
            return j, (float(m.group(1)) * (10.0 if m.group(2) == "em" else 1.0) if m else 10.0) * scale
        if name in _GREEK:
            return i + 1, _GREEK[name] * scale
        return i + 1, (_SCRIPT_FIXED if script else _FIXED).get(name, 8.0) * scale

    def _environment(self, i, scale):
        t = self.t
        j, env = self._raw_group(i + 1)
        env = env.rstrip("*")
        if env == "array":  # skip the column specification
            j, _ = self._raw_group(j)
        cols, cell_w = [], []
        nrows = 1
        while j < len(t):
            w, j, stopper = self.run(j, scale, stop=("&", "\\\\", "\\end"))
            cell_w.append(w)
            if stopper == "&":
                j += 1
                continue
            # end of a row
            for k, cw in enumerate(cell_w):
                if k >= len(cols):
                    cols.append(0.0)
                cols[k] = max(cols[k], cw)
            cell_w = []
            if stopper == "\\\\":
                nrows += 1
                j += 1
                continue
            j, _ = self._raw_group(j + 1)  # \end{env}
            break
        sep = 10.0 * self.fixed if env not in ("aligned", "split", "gathered") else 0.0
        width = sum(cols) + sep * max(len(cols) - 1, 0)
        if env in ("pmatrix", "bmatrix", "Bmatrix", "vmatrix", "Vmatrix"):
            width += 2 * min(4.0 + 1.5 * nrows, 9.0) * scale
        if env == "cases":
            width += 10.0 * scale
        return j, width


def _char(ch: str) -> float:
    if ch in _ITALIC:
        return _ITALIC[ch]
    if ch.isdigit():
        return _DIGIT
    if ch in "+-":
        return _BIN
    if ch in "=<>":
        return _REL
    if ch in "()":
        return 3.9
    if ch in "[]":
        return 2.8
    if ch in ",;":
        return 2.8 + 1.7
    if ch in ".":
        return 2.8
    if ch == "'":
        return 2.8
    if ch == "|":
        return 2.8
    if ch == "/":
        return 5.0
    if ch == "~":
        return 3.4
    if ch == "!":
        return 2.8
    if ch == "&":
        return 0.0
    return 8.0


def text_width(text: str, size: float = 10.0) -> float:
    r"""The estimated width, in pt, of plain text set upright (cmr) at ``size``, e.g. an equation's tag.

    Examples
    --------
    >>> from symkin.report.tex_width import text_width
    >>> round(text_width("(12)"), 1), text_width("lecture eq. 14", 9) < text_width("lecture eq. 14", 11)
    (17.8, True)
    """
    if not isinstance(text, str):
        raise InputTypeError(f"expected text as a string, not {type(text).__name__}")
    return _upright(text) * size / 10.0


def _upright(text: str) -> float:
    w = 0.0
    for ch in re.sub(r"\\[A-Za-z]+\s*|[{}]", "M", text):
        if ch.islower() or ch in ".,;:'":
            w += _UPRIGHT_LOWER if ch.islower() else 2.8
        elif ch.isdigit():
            w += _DIGIT
        elif ch in "()[]":
            w += 3.9 if ch in "()" else 2.8
        elif ch in " ~":
            w += 3.4
        else:
            w += _UPRIGHT_UPPER
    return w
