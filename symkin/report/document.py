r"""Derivation documents: named results, laid out to fit the page, as LaTeX.

A :class:`Derivation` is an ordered list of blocks -- headings, paragraphs,
numbered equations ``lhs = rhs`` -- written as a standalone LaTeX document
(A4 portrait or landscape) or as a fragment to ``\input`` into one's own
notes. Every equation is fitted to the text width by :mod:`symkin.report.layout`
(one line; one matrix column or entry per line; breaks at ``+`` and ``-``;
named intermediates ``u_{k}``), gets one equation number, and shows the
lecture's equation it comes from as part of its tag. Headings, paragraphs
and notes may mix plain text (escaped), SymPy expressions (printed in the
lecture's notation) and trusted math (:class:`Tex`); a notation block
defines exactly the abbreviations (``c_{1} = \cos\theta_{1}``,
``s_{23} = \sin(\theta_{2}+\theta_{3})``) that were printed.

Examples
--------
>>> import symkin
>>> from sympy import cos
>>> t1, = symkin.coordinates("theta_1")
>>> d = symkin.Derivation("Demo")
>>> d.equation(symkin.latex_quantity("O", 1, 0) + "_x", cos(t1), ref="2")
>>> tex = d.to_latex()
>>> "\\begin{align}" in tex and r"$c_{1} = \cos\theta_{1}$" in tex and "lecture eq.~2" in tex
True
>>> print(d.to_latex(fragment=True).splitlines()[0])
% symkin fragment: \input it after \usepackage{amsmath}
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace

import sympy as sp

from ..output import printable, write_text
from .condition_notes import notation_order, roots_note
from .layout import Layout, Row
from .markdown import escape_markdown, inline_math, markdown_math
from ..core.latex import LectureLatexPrinter, as_printable, escape_text
from ..core.simplification import check_size
from .tex_width import tex_width
from ..errors import InputError, InputTypeError
from ..lazy import public

#: Largest right-hand side, in operations (summed over a matrix), that a document typesets: the
#: catalogue's largest (the 12-axis mobile arm's Jacobian in {0}) has about 44,000, the bounded stages
#: before a document (:data:`symkin.core.simplification.MAX_SIMPLIFY_TOTAL`) give at most 60,000.
MAX_DOCUMENT_OPS = 120_000

#: Between two rows of an ``align``: ``\relax`` ends the look-ahead of ``\\``
#: for ``*`` or ``[<dimension>]``, so a row can begin with anything.
_ROW_BREAK = " \\\\" + r"\relax" + "\n"

__all__ = ["Derivation", "Tex", "PAGE_WIDTHS", "comma_parts"]

#: Text widths in pt of the standalone documents (A4, 2 cm margins) and of a fragment
#: (the ``article`` class's default text width at 10 pt, the narrowest common one).
PAGE_WIDTHS = {"portrait": 483.7, "landscape": 731.3, "fragment": 345.0}


def comma_parts(items) -> list:
    """``items`` as the parts of a :meth:`Derivation.paragraph`, separated by ``", "`` (math stays math).

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.report.document import comma_parts
    >>> comma_parts(sp.symbols("a b c"))
    [a, ', ', b, ', ', c]
    """
    out = []
    for k, e in enumerate(items):
        out += ([", "] if k else []) + [e]
    return out


class Tex:
    r"""Trusted math-mode LaTeX for a heading, paragraph or note, with its plain-text form.

    Parameters
    ----------
    latex : str
        Math-mode LaTeX, e.g. ``r"\tau = [J]^{T} \mathbf{F}"``.
    plain : str, optional
        What :meth:`Derivation.to_text` shows (default: ``latex``).

    Examples
    --------
    >>> from symkin.report.document import Tex
    >>> Tex(r"\beta \in \{0, \pi\}", "beta in {0, pi}").plain
    'beta in {0, pi}'
    """

    def __init__(self, latex: str, plain: str | None = None):
        if not isinstance(latex, str):
            raise InputTypeError(f"Tex takes a LaTeX string, not {type(latex).__name__}")
        _check_braces(latex)
        self.latex = latex
        self.plain = plain if plain is not None else latex

    def __repr__(self):
        return f"Tex({self.latex!r})"


@dataclass
class _Equation:
    lhs: str
    rhs: object
    note: list | None = None
    plain: str | None = None
    ref: str | None = None
    entries: str | None = None
    numbered: bool = True
    text: bool = True
    zero: bool = False     # the condition ``rhs = 0`` (lhs is unused in LaTeX)


@dataclass
class _Text:
    parts: list
    heading: bool = False
    plain: str | None = None
    raw: str | None = None        # trusted text-mode LaTeX (a table)
    markdown: str | None = None


@dataclass
class _Display:
    tex: "Tex"
    ref: str | None = None


@dataclass
class _Group:
    equations: list = field(default_factory=list)


def _parts(text, what):
    """A heading's, paragraph's or note's parts: str, :class:`Tex` or SymPy objects."""
    parts = list(text) if isinstance(text, (list, tuple)) else [text]
    for p in parts:
        if not isinstance(p, (str, Tex, sp.Basic)):
            raise InputTypeError(f"a {what} is made of strings, Tex and SymPy expressions, not {type(p).__name__}")
    return parts


class Derivation:
    r"""A document of named results, in lecture notation.

    Parameters
    ----------
    title : str
        Plain text (escaped for LaTeX).
    author : str, optional
        Plain text; ``None`` or ``""`` prints no author.

    Examples
    --------
    >>> import symkin
    >>> vel = symkin.robots.planar_3r().link_velocities()
    >>> doc = symkin.Derivation("Planar 3R")
    >>> doc.heading("Link velocities")
    >>> doc.equation(symkin.latex_quantity("V", 2), vel[2].v, ref="14")
    >>> print(doc.to_text())  # doctest: +NORMALIZE_WHITESPACE
    Planar 3R
    =========
    <BLANKLINE>
    Link velocities
    ---------------
    ^2 V_2 = [l_1*sin(theta_2)*theta_1_dot, l_1*cos(theta_2)*theta_1_dot, 0]   (eq. 14)

    References
    ----------
    Ghosal, lecture 19 (notation of eqs. 1-18).
    """

    def __init__(self, title: str, author: str | None = None):
        if not isinstance(title, str):
            raise InputTypeError("a derivation's title must be a string")
        if author is not None and not isinstance(author, str):
            raise InputTypeError("a derivation's author must be a string (or None for none)")
        self.title = title
        self.author = author
        self._blocks: list = []

    # -- building ---------------------------------------------------------
    def heading(self, text, plain: str | None = None) -> None:
        """Start a section: plain text, or a list of text, :class:`Tex` and SymPy parts."""
        if not isinstance(text, (str, list, tuple)):
            raise InputTypeError(f"a heading must be a string or a list of parts, not {type(text).__name__}")
        self._blocks.append(_Text(_parts(text, "heading"), True, plain))

    def paragraph(self, text, latex: bool = False, plain: str | None = None,
                  markdown: str | None = None) -> None:
        """A paragraph: plain text, a list of parts, or (``latex=True``) trusted text-mode LaTeX.

        ``plain`` is what :meth:`to_text` shows and ``markdown`` what Jupyter
        shows instead (default: from the parts).
        """
        if latex:
            if not isinstance(text, str):
                raise InputTypeError(f"a LaTeX paragraph must be a string, not {type(text).__name__}")
            self._blocks.append(_Text([], False, plain, raw=text, markdown=markdown))
            return
        if not isinstance(text, (str, list, tuple)):
            raise InputTypeError(f"a paragraph must be a string or a list of parts, not {type(text).__name__}")
        self._blocks.append(_Text(_parts(text, "paragraph"), False, plain, markdown=markdown))

    def equation(self, lhs: str, rhs, note=None, plain: str | None = None, ref: str | None = None,
                 entries: str | None = None, numbered: bool = True, text: bool = True) -> None:
        r"""Add the equation ``lhs = rhs``, numbered.

        Parameters
        ----------
        lhs : str
            Trusted LaTeX for the left side, e.g. from
            :func:`symkin.core.latex.quantity` (``{}^{3}\mathbf{V}_{3}``).
        rhs : sympy expression or Matrix
        note : str, Tex, Expr or list of them, optional
            A remark typeset beside the equation, in math (``(\beta \in \{0, \pi\})``).
        plain : str, optional
            The left side for :meth:`to_text` (default: derived from ``lhs``).
        ref : str, optional
            The lecture's equation this one applies (``"14"``): shown in the tag.
        entries : str, optional
            Names of a vector's entries when it is shown entry by entry (``"xyz"``).
        numbered : bool
            ``False`` for an unnumbered display.
        text : bool
            ``False`` leaves it out of :meth:`to_text` (where a paragraph's
            plain form says it already).

        Raises
        ------
        TypeError
            If ``rhs`` cannot be printed or ``lhs`` is not a string.
        SizeLimitError
            If ``rhs`` is past :data:`MAX_DOCUMENT_OPS` operations: pages of
            one expression that nobody reads, and minutes to lay out.
        """
        if not isinstance(lhs, str):
            raise InputTypeError(f"the left-hand side must be a LaTeX string, not {type(lhs).__name__}")
        _check_braces(lhs)
        _check_ref(ref)
        rhs = as_printable(rhs)
        if isinstance(rhs, sp.MatrixBase):
            rhs = getattr(rhs, "matrix", rhs)
        if isinstance(rhs, (sp.Basic, sp.MatrixBase)):
            check_size(rhs, "document", None, "show the program form instead (form='program'), whose document "
                       "lists its named steps", total=MAX_DOCUMENT_OPS)
        notes = None if note is None else _parts(note, "note")
        if not self._blocks or not isinstance(self._blocks[-1], _Group):
            self._blocks.append(_Group())
        self._blocks[-1].equations.append(_Equation(lhs, rhs, notes, plain, ref, entries, numbered, text))

    def condition(self, singularity, numbered: bool = True, text: bool = True) -> None:
        r"""The equation ``factor = 0`` of a :class:`symkin.Singularity`, with the roots it gives.

        ``s_{2} = 0 \quad (\theta_{2} \in \{0, \pi\})``: the factor in the
        lecture's notation (so the notation block defines ``s_{2}``), the
        roots as a note when the factor has one variable, or one joint variable
        and constant parameters (``\theta_{3} \in \{\operatorname{atan2}(-d_{4}, a_{3}), \dots + \pi\}``,
        :attr:`symkin.Singularity.solution`).
        """
        f = singularity.factor
        roots = roots_note(singularity)
        note = None if roots is None else Tex(*roots)
        self.equation(LectureLatexPrinter().doprint(f), sp.S.Zero, plain=sp.sstr(f), note=note,
                      numbered=numbered, text=text)
        self._blocks[-1].equations[-1].rhs = f
        self._blocks[-1].equations[-1].zero = True

    def display(self, tex: Tex, ref: str | None = None) -> None:
        r"""A displayed formula without a number of its own, e.g. the lecture's eq. 13 in general form.

        Parameters
        ----------
        tex : Tex
            Trusted math (keep it shorter than a line).
        ref : str, optional
            The lecture's equation number, shown as the tag.
        """
        if not isinstance(tex, Tex):
            raise InputTypeError(f"display() takes a Tex, not {type(tex).__name__}")
        _check_ref(ref)
        self._blocks.append(_Display(tex, ref))

    @property
    def equations(self) -> list:
        """All ``(lhs, rhs)`` pairs, in order."""
        return [(e.lhs, sp.S.Zero if e.zero else e.rhs) for b in self._blocks if isinstance(b, _Group)
                for e in b.equations]

    # -- LaTeX --------------------------------------------------------------
    def to_latex(self, orientation: str = "portrait", fragment: bool = False, width: float | None = None,
                 fontsize: int = 11) -> str:
        r"""The document as LaTeX.

        Parameters
        ----------
        orientation : {"portrait", "landscape"}
            A4 with 2 cm margins (ignored for a fragment).
        fragment : bool
            Only the body -- notation, sections and equations -- for
            ``\input`` into a document that loads ``amsmath``; headings are
            ``\subsection*``. No preamble, title or ``\end{document}``.
        width : float, optional
            The text width in pt to fit equations to (default
            :data:`PAGE_WIDTHS`; a fragment assumes 345 pt, ``article``'s
            default, unless told).
        fontsize : {10, 11, 12}

        Returns
        -------
        str

        Raises
        ------
        ValueError
            For an unknown orientation or font size.
        """
        if orientation not in ("portrait", "landscape"):
            raise InputError(f"orientation must be 'portrait' or 'landscape', not {orientation!r}")
        if fontsize not in (10, 11, 12):
            raise InputError(f"fontsize must be 10, 11 or 12 (pt), not {fontsize!r}")
        if width is None:
            width = PAGE_WIDTHS["fragment" if fragment else orientation]
        printer = LectureLatexPrinter()
        body = self._body(printer, Layout(width, fontsize, printer, min_colsep=3.0), fragment)  # columns 3-5 pt apart
        notation = self._definitions(printer)
        if fragment:
            return "\n".join([r"% symkin fragment: \input it after \usepackage{amsmath}",
                              r"\begingroup\allowdisplaybreaks",
                              r"\providecommand{\mathscr}[1]{\mathcal{#1}}"]
                             + notation + body + [r"\endgroup", ""])
        geometry = "a4paper,margin=2cm" + (",landscape" if orientation == "landscape" else "")
        head = [
            rf"\documentclass[{fontsize}pt]{{article}}",
            rf"\usepackage[{geometry}]{{geometry}}",
            r"\usepackage{amsmath,amssymb}",
            r"\allowdisplaybreaks",
            r"\setcounter{MaxMatrixCols}{20}",
            # SymPy prints a name ending in "scr" with \mathscr (mathrsfs, whose fonts are often missing)
            r"\providecommand{\mathscr}[1]{\mathcal{#1}}",
            f"\\title{{{escape_text(self.title)}}}",
            f"\\author{{{escape_text(self.author) if self.author else ''}}}",
            r"\date{}",
            r"\begin{document}",
            r"\maketitle" if self.title or self.author else "",
        ]
        return "\n".join(head + notation + body + [r"\end{document}", ""])

    def _text(self, parts, printer) -> str:
        out = []
        for p in parts:
            if isinstance(p, Tex):
                out.append(f"${p.latex}$")
            elif isinstance(p, sp.Basic):
                out.append(f"${printer.doprint(p)}$")
            else:
                out.append(escape_text(p))
        return "".join(out)

    @staticmethod
    def _math(parts, printer) -> str:
        out = []
        for p in parts:
            if isinstance(p, Tex):
                out.append(p.latex)
            elif isinstance(p, sp.Basic):
                out.append(printer.doprint(p))
            else:
                out.append(r"\text{%s}" % escape_text(p))
        return "".join(out)

    def _body(self, printer, layout, fragment=False) -> list[str]:
        lines, number = [], 0
        section = r"\subsection*" if fragment else r"\section*"
        for b in self._blocks:
            if isinstance(b, _Display):
                tag = r"\tag*{\footnotesize lecture eq.~%s}" % b.ref if b.ref else ""
                lines += [r"\begin{equation*}", f"  {b.tex.latex} {tag}".rstrip(), r"\end{equation*}"]
                continue
            if isinstance(b, _Text):
                if b.raw is not None:
                    lines.append(b.raw + "\n")
                elif b.heading:
                    lines.append(f"{section}{{{self._text(b.parts, printer)}}}")
                else:
                    lines.append(self._text(b.parts, printer) + "\n")
                continue
            for e in b.equations:
                number += e.numbered
                lines += self._display(e, printer, layout, None if fragment else number)
        return lines

    def _display(self, e, printer, layout, number=None) -> list[str]:
        """An equation's ``align``; ``number`` (None: unknown, a fragment's) sizes the tag it leaves room for."""
        if not e.numbered:
            tag = r"\notag"
        elif e.ref:
            tag = r"\tag*{\footnotesize lecture eq.~%s\quad\normalsize(\theequation)}" % e.ref
        else:
            tag = r"\tag{\theequation}"
        tag_w = layout.tag_width(number, e.ref) if e.numbered else 0.0
        defs, rows = (layout.fit_zero(e.rhs, tag_w) if e.zero
                      else layout.fit(e.lhs, e.rhs, e.entries, tag_width=tag_w))
        out = []
        if defs:
            out.append(r"\begin{align*}")
            out.append(_ROW_BREAK.join(r for name, drows in defs for r in layout.rows_tex(drows, label=name)))
            out.append(r"\end{align*}")
        if e.note:  # beside the last line if it fits there, else on a line of its own
            note = r"\qquad \left(%s\right)" % self._math(e.note, printer)
            last = rows[-1]
            room = layout.width - (layout.tag_reserve(tag_w) if len(rows) == 1 else 0.0)
            if last.text is None and layout.row_width(last) + tex_width(note, layout.size) <= room:
                rows = rows[:-1] + [replace(last, tail=f"{last.tail} {note}")]
            else:
                rows = rows + [Row(None, text="&" + note)]
        body = []
        for k, r in enumerate(rows):
            t = layout.row_tex(r)
            body.append(t + ((" " + tag) if k == 0 else r" \notag"))
        if e.numbered:
            out.append(r"\refstepcounter{equation}")
        out += [r"\begin{align}", _ROW_BREAK.join(body), r"\end{align}"]
        return out

    def _definitions(self, printer) -> list[str]:
        if not printer.used:
            return []
        plain = LectureLatexPrinter(compact=False)
        rows = []
        for letter, idx, arg in sorted(printer.used, key=notation_order):
            rows.append(f"${letter}_{{{idx}}} = {_function_of(letter, plain.doprint(arg), isinstance(arg, sp.Add))}$")
        return ["\\paragraph{Notation.} Sines and cosines of the angles and their sums are abbreviated: "
                + ", ".join(rows) + ".", ""]

    def write(self, path, **options) -> str:
        """Write :meth:`to_latex` (with ``options``) to ``path``; returns the path.

        Raises
        ------
        OSError
            With a message naming the path when it cannot be written.
        """
        return write_text(path, self.to_latex(**options))

    # -- plain text and Jupyter -------------------------------------------
    @staticmethod
    def _plain(parts) -> str:
        return "".join(p.plain if isinstance(p, Tex) else sp.sstr(p) if isinstance(p, sp.Basic) else p
                       for p in parts)

    def to_text(self) -> str:
        """Plain-text rendering for a terminal (control characters from names shown escaped)."""
        out = [self.title, "=" * len(self.title)]
        for b in self._blocks:
            if isinstance(b, _Display):
                out.append("    " + b.tex.plain + (f"   (eq. {b.ref})" if b.ref else ""))
                continue
            if isinstance(b, _Text):
                text = b.plain if b.plain is not None else (self._plain(b.parts) if b.raw is None else b.raw)
                out += ["", text, "-" * len(text)] if b.heading else [text]
                continue
            for e in b.equations:
                if not e.text:
                    continue
                rhs = "0" if e.zero else sp.sstr(list(e.rhs) if isinstance(e.rhs, sp.MatrixBase) and 1 in e.rhs.shape else
                              (e.rhs.tolist() if isinstance(e.rhs, sp.MatrixBase) else e.rhs))
                line = f"{e.plain if e.plain is not None else plain_name(e.lhs)} = {rhs}"
                if e.note:
                    line += f"   ({self._plain(e.note)})"
                if e.ref:
                    line += f"   (eq. {e.ref})"
                out.append(line)
        return printable("\n".join(out))

    def _repr_markdown_(self) -> str:
        """Jupyter: headings, text and equations in the lecture notation (MathJax).

        Text is escaped (:func:`symkin.report.markdown.escape_markdown`) and
        math made safe (:func:`symkin.report.markdown.markdown_math`): no
        name becomes HTML, a link, emphasis or math. A paragraph's
        ``markdown`` is trusted as given (as ``latex=True`` text is).
        """
        printer = LectureLatexPrinter()
        layout = Layout(900.0, 11, printer)
        out = [f"## {escape_markdown(self.title)}"] if self.title else []
        for b in self._blocks:
            if isinstance(b, _Display):
                tag = f"\\quad\\text{{(eq. {b.ref})}}" if b.ref else ""
                out.append("$$%s$$" % markdown_math(b.tex.latex + tag))
                continue
            if isinstance(b, _Text):
                if b.markdown is not None:
                    out.append(b.markdown)
                elif b.raw is None:
                    out.append(("### " if b.heading else "") + self._markdown(b.parts, printer))
                continue
            for e in b.equations:
                defs, rows = layout.fit_zero(e.rhs) if e.zero else layout.fit(e.lhs, e.rhs, e.entries)
                tex = [r for name, drows in defs for r in layout.rows_tex(drows, label=name)]
                tex += [layout.row_tex(r) for r in rows]
                tag = f"\\quad\\text{{(eq. {e.ref})}}" if e.ref else ""
                note = r"\quad\left(%s\right)" % self._math(e.note, printer) if e.note else ""
                out.append("$$%s$$" % markdown_math("\\begin{aligned}" + " \\\\ ".join(tex) + note + tag
                                                    + "\\end{aligned}"))
        return "\n\n".join(out)

    @staticmethod
    def _markdown(parts, printer) -> str:
        """A heading's or paragraph's parts as Markdown: text escaped, math as safe ``$…$``."""
        out, after_math = [], False
        for p in parts:
            if isinstance(p, (Tex, sp.Basic)):
                m = inline_math(p.latex if isinstance(p, Tex) else printer.doprint(p))
                out.append(" " + m if after_math and m else m)   # $a$$b$ would open a display
                after_math = after_math or bool(m)
            elif p:
                out.append(escape_markdown(p))
                after_math = False
        return "".join(out)

    def _repr_latex_(self) -> str:
        printer = LectureLatexPrinter()
        rows = [f"{printer.doprint(e.rhs)} &= 0" if e.zero else f"{e.lhs} &= {printer.doprint(e.rhs)}"
                for b in self._blocks if isinstance(b, _Group) for e in b.equations]
        return "$$\\begin{aligned}" + " \\\\ ".join(rows) + "\\end{aligned}$$"


_PLAIN_RULES = [
    (re.compile(r"\\mathrm\{(\w+)\}"), r"\1"),
    (re.compile(r"\{\}\^\{([^{}]*)\}_\{([^{}]*)\}\[(\\?\w+)\](_\w)?"), r"^\1_\2 [\3]\4"),
    (re.compile(r"\{\}\^\{([^{}]*)\}"), r"^\1 "),
    (re.compile(r"\\mathbf\{(\w+)\}"), r"\1"),
    (re.compile(r"\s*\\right"), ""),
    (re.compile(r"\\left"), ""),
    (re.compile(r"\\Leftrightarrow"), "<=>"),
    (re.compile(r"\\([A-Za-z]+)"), r"\1"),
    (re.compile(r"[{}]"), ""),
]


def plain_name(lhs: str) -> str:
    r"""A plain-text rendering of a LaTeX name for the terminal.

    Examples
    --------
    >>> from symkin.report.document import plain_name
    >>> plain_name(r"{}^{3}\mathbf{V}_{3}"), plain_name(r"{}^{0}_{2}[\Omega]_R")
    ('^3 V_3', '^0_2 [Omega]_R')
    """
    s = lhs
    for pat, rep in _PLAIN_RULES:
        s = pat.sub(rep, s)
    return s


def _function_of(letter: str, arg: str, is_sum: bool) -> str:
    r"""``\cos`` or ``\sin`` of a printed argument: ``\cos\theta_{1}``, ``\cos q_{1}``, ``\sin(q_{1} + q_{2})``."""
    fn = r"\cos" if letter == "c" else r"\sin"
    if is_sum:
        return f"{fn}({arg})"
    # a letter right after \cos would make one control word (\cosq): separate them
    return f"{fn}{arg}" if arg[:1] in ("\\", "{", "(") else f"{fn} {arg}"


def _check_ref(ref) -> None:
    if ref is not None and not (isinstance(ref, str) and re.fullmatch(r"[0-9]+(-[0-9]+)?[a-z]?", ref)):
        raise InputError(f"ref must be a lecture equation number such as '14' or '13-16', not {ref!r}")


def _check_braces(s: str) -> None:
    depth = 0
    for ch in s.replace(r"\{", "").replace(r"\}", ""):
        depth += ch == "{"
        depth -= ch == "}"
        if depth < 0:
            break
    if depth != 0:
        raise InputError(f"unbalanced braces in LaTeX {s!r}")

public(Derivation)  # symkin.Derivation: reprs and pickles name no internal module
