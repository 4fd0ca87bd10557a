r"""Markdown for Jupyter that no name can turn into HTML, a link, emphasis or math.

A trusted Jupyter output renders the Markdown a result returns
(``_repr_markdown_``) as HTML, raw HTML included, and typesets ``$…$``
with MathJax. Robot, frame and row names come from files, so they must
reach that Markdown as inert text:

* :func:`escape_markdown` -- plain text: control and bidi characters shown
  as their escapes (:func:`symkin.output.printable`), the HTML
  metacharacters ``& < > " '`` as entities (:func:`html.escape`), every
  other ASCII punctuation mark but the colon backslash-escaped (CommonMark
  §2.4: any ASCII punctuation may be), so a name opens no tag, link,
  autolink, image, emphasis, code span or table cell. Jupyter then runs
  MathJax over the rendered page (``processEscapes``: ``\$`` is a dollar
  and ``\\`` a backslash), so the text is escaped for that pass too: a
  ``$`` renders as ``\$`` and a backslash as ``\\`` -- written as entities,
  ``&#92;``, which Jupyter's own search for math in the Markdown does not
  see -- and no name starts math (``$``, ``\(``, ``\[``, ``\begin``)
  there either (outside Jupyter those two show with their backslash). An
  ``@`` is ``&#64;``, which JupyterLab's Markdown renderer (marked) keeps as
  written, so no name reads as the ``@@0@@`` that marks where it puts math back.
* :func:`markdown_math` -- math-mode LaTeX from symkin's safe printer
  (:class:`symkin.core.latex.LectureLatexPrinter`, which never lets a name
  become a control sequence) made safe inside ``$…$`` as well: ``< > [ ] *
  ` |`` as the commands that typeset the same glyphs (so a Markdown
  renderer that does not know math finds no tag, link or emphasis in it
  either), a bare ``$`` escaped, braces balanced, control characters as
  code points, and the MathJax/KaTeX commands that emit HTML, URLs, CSS or
  new macros (``\href``, ``\url``, ``\html…``, ``\class``, ``\cssId``,
  ``\style``, ``\data…``, ``\unicode``, ``\require``, ``\def`` …) shown as
  text instead of run.

No maintained library escapes Markdown (markdown-it-py renders it; the
escape is the one CommonMark defines), so the Markdown half is this table;
the HTML half is the standard library's :func:`html.escape`.

Examples
--------
>>> from symkin.report.markdown import escape_markdown, markdown_math
>>> escape_markdown("<b>*x*</b>")
'&lt;b&gt;\\*x\\*&lt;\\/b&gt;'
>>> markdown_math(r"{}^{0}[J] < \href{javascript:x}{y}")
'{}^{0}\\lbrack J\\rbrack  \\lt  \\backslash\\mathrm{href}{javascript:x}{y}'
"""

from __future__ import annotations

import html
import re
import string
import unicodedata

from ..errors import InputTypeError
from ..output import printable

__all__ = ["escape_markdown", "markdown_math", "inline_math"]

#: Plain text → Markdown: HTML metacharacters by :func:`html.escape` (entities are
#: not Markdown syntax); for MathJax's pass over the page, a backslash as ``\\`` and a
#: dollar as ``\$``, the backslashes as numeric entities (no raw backslash, so escaped
#: text never escapes what follows it, e.g. a math ``$``); every other ASCII
#: punctuation character backslash-escaped -- but the colon of ``robot: topic``,
#: which with ``/``, ``.`` and ``<`` escaped starts no URL.
_TEXT = {ord(ch): html.escape(ch, quote=True) for ch in "&<>\"'"}
_TEXT[ord("\\")] = "&#92;&#92;"
_TEXT[ord("$")] = "&#92;\\$"
_TEXT[ord("@")] = "&#64;"   # Jupyter puts its math back at every "@@0@@" of the rendered HTML
_TEXT.update({ord(ch): "\\" + ch for ch in string.punctuation if ord(ch) not in _TEXT and ch != ":"})

#: Characters of math that Markdown, HTML or Jupyter (``@@0@@``) would read, as TeX of the same glyph.
_MATH = {"<": r"\lt ", ">": r"\gt ", "[": r"\lbrack ", "]": r"\rbrack ", "*": r"\ast ", "`": r"\backprime ",
         "|": r"\vert ", "$": r"\$", "%": r"\%", "#": r"\#", "@": "{@}", "\n": " ", "\r": " ", "\t": " "}

#: MathJax / KaTeX commands that make links, HTML attributes or ids, CSS, load code or options,
#: or define macros (JupyterLab loads every MathJax package: html, bbox, enclose, action,
#: unicode, require, setoptions, newcommand, textmacros …). Names never produce a command.
_FORBIDDEN = re.compile(
    r"(?:href|url|html[A-Za-z]*|class|cssId|style|data[A-Za-z]*|unicode|require|mmlToken|bbox|enclose|"
    r"includegraphics|mathtip|texttip|toggle|actiontype|setOptions|label|ref|eqref|def|gdef|edef|xdef|"
    r"let|futurelet|newcommand|renewcommand|providecommand|newenvironment|renewenvironment|"
    r"DeclareMathOperator|Newextarrow|csname|expandafter)\Z")

_TOKEN = re.compile(r"\\(?:[A-Za-z]+|.)?|.", re.S)

#: What :func:`symkin.output.printable` escapes (and the math here writes as a code point).
_UNPRINTABLE = ("Cc", "Cf", "Zl", "Zp", "Co", "Cs", "Cn")


def escape_markdown(text: str) -> str:
    r"""Plain text as Markdown that renders as exactly that text, and nothing else.

    Parameters
    ----------
    text : str
        A name or sentence; line breaks and tabs are shown as ``\n`` and
        ``\t``, other control and format characters as their escapes.

    Returns
    -------
    str
        For CommonMark and GFM (a table cell's ``|`` included) and for
        MathJax over the rendered page: no ``<``, ``@``, bare ``$`` or
        unescaped punctuation, no raw backslash but those that escape the
        next character, so it never ends in one.

    Raises
    ------
    TypeError
        For anything but a string.

    Examples
    --------
    >>> from symkin.report.markdown import escape_markdown
    >>> print(escape_markdown("[x](javascript:alert(1)) $a$ | b"))
    \[x\]\(javascript:alert\(1\)\) &#92;\$a&#92;\$ \| b
    >>> print(escape_markdown('<img src="x">\u202e'))
    &lt;img src\=&quot;x&quot;&gt;&#92;&#92;u202e
    """
    if not isinstance(text, str):
        raise InputTypeError(f"expected a string, got {type(text).__name__}")
    shown = printable(text).replace("\n", "\\n").replace("\t", "\\t")
    return shown.translate(_TEXT)


def markdown_math(tex: str) -> str:
    r"""Math-mode LaTeX (from symkin's safe printer) made safe to put between ``$`` in Markdown.

    What MathJax shows is unchanged for symkin's own LaTeX (``\lt`` is
    ``<``, ``\lbrack`` is ``[``); what changes is that neither a Markdown
    renderer nor MathJax can find HTML, a link or a URL in it.

    Parameters
    ----------
    tex : str

    Returns
    -------
    str
        With no ``<``, ``>``, ``[``, ``]``, ``*``, backquote, ``|`` or bare
        ``$``, balanced braces, no control or format character, no command
        that emits HTML, a URL or CSS, loads code or defines a macro (each
        is shown as text, ``\backslash\mathrm{href}``) and no trailing backslash.

    Raises
    ------
    TypeError
        For anything but a string.

    Examples
    --------
    >>> from symkin.report.markdown import markdown_math
    >>> print(markdown_math(r"\mathrm{<script>}"))
    \mathrm{\lt script\gt }
    >>> print(markdown_math(r"\left|x\right| \\ \style{color:red}{y}}"))
    \left\vert x\right\vert  \\ \backslash\mathrm{style}{color:red}{y}\}
    """
    if not isinstance(tex, str):
        raise InputTypeError(f"expected a string, got {type(tex).__name__}")
    out, depth = [], 0
    for m in _TOKEN.finditer(tex):
        t = m.group(0)
        if t == "\\":                                     # a backslash at the very end
            out.append(r"\backslash ")
        elif t[0] == "\\" and len(t) > 1:
            word = t[1:]
            if _FORBIDDEN.match(word):
                out.append(r"\backslash\mathrm{%s}" % word)
            elif len(word) == 1 and (word in "<>`\n\r\t" or unicodedata.category(word) in _UNPRINTABLE):
                out.append(r"\backslash " + _math_char(word))   # not a TeX control symbol
            else:
                out.append(t)
        elif t == "{":
            depth += 1
            out.append(t)
        elif t == "}":
            out.append(t if depth else r"\}")
            depth = max(depth - 1, 0)
        else:
            out.append(_math_char(t))
    s = "".join(out) + "}" * depth
    return s + " " if s.endswith("\\") else s


def _math_char(ch: str) -> str:
    if ch in _MATH:
        return _MATH[ch]
    if unicodedata.category(ch) in _UNPRINTABLE:
        return r"\langle\mathrm{U{+}%04X}\rangle " % ord(ch)
    return ch


def inline_math(tex: str) -> str:
    r"""``$…$`` around :func:`markdown_math` of ``tex``; ``""`` for empty math (``$$`` would open a display).

    Examples
    --------
    >>> from symkin.report.markdown import inline_math
    >>> inline_math(r"\theta_{1} < \pi"), inline_math("")
    ('$\\theta_{1} \\lt  \\pi$', '')
    """
    body = markdown_math(tex)
    return f"${body}$" if body.strip() else ""
