r"""Derivation documents: named results collected into a standalone ``.tex``.

A :class:`Derivation` is an ordered list of blocks -- headings, paragraphs,
numbered equations ``lhs = rhs`` -- written as a complete LaTeX document
(``article`` + ``amsmath``) with each group of equations in an ``align``
environment and a definitions block for the compact notation actually used
(``c_{1} = \cos\theta_{1}``, ``s_{23} = \sin(\theta_{2}+\theta_{3})``).
It shows itself in Jupyter through ``_repr_latex_``.

Examples
--------
>>> import symkin
>>> from sympy import cos
>>> t1, = symkin.coordinates("theta_1")
>>> d = symkin.Derivation("Demo")
>>> d.equation(symkin.latex_quantity("O", 1, 0) + "_x", cos(t1))
>>> "\\begin{align}" in d.to_latex() and r"$c_{1} = \cos\theta_{1}$" in d.to_latex()
True
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import sympy as sp

from .files import write_text
from .printing import LectureLatexPrinter, as_printable, escape_text

__all__ = ["Derivation"]


@dataclass
class _Equation:
    lhs: str
    rhs: object
    note: str | None = None
    plain: str | None = None


@dataclass
class _Text:
    text: str
    heading: bool = False
    plain: str | None = None


@dataclass
class _Group:
    equations: list = field(default_factory=list)


class Derivation:
    r"""A document of named results, in lecture notation.

    Parameters
    ----------
    title : str
        Plain text (escaped for LaTeX).
    author : str, optional

    Examples
    --------
    >>> import symkin
    >>> vel = symkin.robots.planar_3r().link_velocities()
    >>> doc = symkin.Derivation("Planar 3R")
    >>> doc.heading("Link velocities")
    >>> doc.equation(symkin.latex_quantity("V", 2), vel[2].v, note="eq. 14")
    >>> print(doc.to_text())  # doctest: +NORMALIZE_WHITESPACE
    Planar 3R
    =========
    <BLANKLINE>
    Link velocities
    ---------------
    ^2 V_2 = [l_1*sin(theta_2)*theta_1_dot, l_1*cos(theta_2)*theta_1_dot, 0]   (eq. 14)
    """

    def __init__(self, title: str, author: str | None = None):
        if not isinstance(title, str):
            raise TypeError("a derivation's title must be a string")
        self.title = title
        self.author = author
        self._blocks: list = []

    # -- building ---------------------------------------------------------
    def heading(self, text: str) -> None:
        """Start a section (plain text)."""
        self._blocks.append(_Text(escape_text(text) if isinstance(text, str) else _bad(text), True, text))

    def paragraph(self, text: str, latex: bool = False, plain: str | None = None) -> None:
        """A paragraph of plain text (escaped) or, with ``latex=True``, of trusted LaTeX.

        ``plain`` is what :meth:`to_text` shows instead (default: the text).
        """
        if not isinstance(text, str):
            raise TypeError(f"a paragraph must be a string, not {type(text).__name__}")
        self._blocks.append(_Text(text if latex else escape_text(text), False,
                                  plain if plain is not None else (None if latex else text)))

    def equation(self, lhs: str, rhs, note: str | None = None, plain: str | None = None) -> None:
        r"""Add the numbered equation ``lhs = rhs``.

        Parameters
        ----------
        lhs : str
            Trusted LaTeX for the left side, e.g. from
            :func:`symkin.printing.quantity` (``{}^{3}\mathbf{V}_{3}``).
        rhs : sympy expression or Matrix
        note : str, optional
            A plain-text remark printed beside the equation (``eq. 14``).
        plain : str, optional
            The left side for :meth:`to_text` (default: derived from ``lhs``).

        Raises
        ------
        TypeError
            If ``rhs`` cannot be printed or ``lhs`` is not a string.
        """
        if not isinstance(lhs, str):
            raise TypeError(f"the left-hand side must be a LaTeX string, not {type(lhs).__name__}")
        _check_braces(lhs)
        rhs = as_printable(rhs)
        if not self._blocks or not isinstance(self._blocks[-1], _Group):
            self._blocks.append(_Group())
        self._blocks[-1].equations.append(_Equation(lhs, rhs, note, plain))

    @property
    def equations(self) -> list:
        """All ``(lhs, rhs)`` pairs, in order."""
        return [(e.lhs, e.rhs) for b in self._blocks if isinstance(b, _Group) for e in b.equations]

    # -- output -----------------------------------------------------------
    def _body(self, printer: LectureLatexPrinter, numbered: bool = True) -> list[str]:
        env = "align" if numbered else "align*"
        lines = []
        for b in self._blocks:
            if isinstance(b, _Text):
                lines.append(f"\\section*{{{b.text}}}" if b.heading else b.text + "\n")
                continue
            lines.append(f"\\begin{{{env}}}")
            rows = []
            for e in b.equations:
                row = f"  {e.lhs} &= {printer.doprint(e.rhs)}"
                if e.note:
                    row += f" && \\text{{{escape_text(e.note)}}}"
                rows.append(row)
            lines.append(" \\\\\n".join(rows))
            lines.append(f"\\end{{{env}}}")
        return lines

    def _definitions(self, printer) -> list[str]:
        if not printer.used:
            return []
        plain = LectureLatexPrinter(compact=False)
        rows = []
        for letter, idx, arg in sorted(printer.used, key=lambda u: (len(u[1]), u[1], u[0])):
            rows.append(f"${letter}_{{{idx}}} = {_function_of(letter, plain.doprint(arg), isinstance(arg, sp.Add))}$")
        return ["\\paragraph{Notation.} Sines and cosines of joint angles and their sums are abbreviated: "
                + ", ".join(rows) + ".", ""]

    def to_latex(self) -> str:
        """A complete, standalone LaTeX document (compiles with ``pdflatex``)."""
        printer = LectureLatexPrinter()
        body = self._body(printer)
        head = [
            r"\documentclass[11pt]{article}",
            r"\usepackage[a4paper,margin=2cm,landscape]{geometry}",
            r"\usepackage{amsmath,amssymb}",
            r"\allowdisplaybreaks",
            r"\setcounter{MaxMatrixCols}{20}",
            # SymPy prints a name ending in "scr" with \mathscr (mathrsfs, whose fonts are often missing)
            r"\providecommand{\mathscr}[1]{\mathcal{#1}}",
            f"\\title{{{escape_text(self.title)}}}",
            f"\\author{{{escape_text(self.author or 'symkin')}}}",
            r"\date{}",
            r"\begin{document}",
            r"\maketitle",
        ]
        return "\n".join(head + self._definitions(printer) + body + [r"\end{document}", ""])

    def write(self, path) -> str:
        """Write :meth:`to_latex` to ``path``; returns the path.

        Raises
        ------
        OSError
            With a message naming the path when it cannot be written.
        """
        return write_text(path, self.to_latex())

    def to_text(self) -> str:
        """Plain-text rendering for a terminal."""
        out = [self.title, "=" * len(self.title)]
        for b in self._blocks:
            if isinstance(b, _Text):
                if b.heading:
                    out += ["", b.plain, "-" * len(b.plain)]
                else:
                    out.append(b.plain if b.plain is not None else b.text)
                continue
            for e in b.equations:
                rhs = sp.sstr(list(e.rhs) if isinstance(e.rhs, sp.MatrixBase) and 1 in e.rhs.shape else
                              (e.rhs.tolist() if isinstance(e.rhs, sp.MatrixBase) else e.rhs))
                line = f"{e.plain if e.plain is not None else plain_name(e.lhs)} = {rhs}"
                if e.note:
                    line += f"   ({e.note})"
                out.append(line)
        return "\n".join(out)

    def _repr_latex_(self) -> str:
        printer = LectureLatexPrinter()
        rows = [f"{e.lhs} &= {printer.doprint(e.rhs)}" for b in self._blocks if isinstance(b, _Group)
                for e in b.equations]
        return "$$\\begin{aligned}" + " \\\\ ".join(rows) + "\\end{aligned}$$"


_PLAIN_RULES = [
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
    >>> from symkin.document import plain_name
    >>> plain_name(r"{}^{3}\mathbf{V}_{3}"), plain_name(r"{}^{0}_{2}[\Omega]_R")
    ('^3 V_3', '^0_2 [Omega]_R')
    """
    s = lhs
    for pat, rep in _PLAIN_RULES:
        s = pat.sub(rep, s)
    return s


def _bad(x):
    raise TypeError(f"a heading must be a string, not {type(x).__name__}")


def _function_of(letter: str, arg: str, is_sum: bool) -> str:
    r"""``\cos`` or ``\sin`` of a printed argument: ``\cos\theta_{1}``, ``\cos q_{1}``, ``\sin(q_{1} + q_{2})``."""
    fn = r"\cos" if letter == "c" else r"\sin"
    if is_sum:
        return f"{fn}({arg})"
    # a letter right after \cos would make one control word (\cosq): separate them
    return f"{fn}{arg}" if arg[:1] in ("\\", "{", "(") else f"{fn} {arg}"


def _check_braces(s: str) -> None:
    depth = 0
    for ch in s.replace(r"\{", "").replace(r"\}", ""):
        depth += ch == "{"
        depth -= ch == "}"
        if depth < 0:
            break
    if depth != 0:
        raise ValueError(f"unbalanced braces in LaTeX {s!r}")
