"""Writing output files with an error that names the path.

Examples
--------
>>> import os, tempfile
>>> from symkin.output import write_text
>>> d = tempfile.mkdtemp()
>>> os.path.basename(write_text(os.path.join(d, "x.txt"), "hi"))
'x.txt'
>>> write_text(os.path.join(d, "no", "x.txt"), "hi")  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
OSError: cannot write '...x.txt': No such file or directory
"""

from __future__ import annotations

import os
import re

from symkin.errors import InputError

__all__ = ["write_text", "printable", "rst_to_text", "table_text", "text_columns", "wrap_text"]


def write_text(path, text: str) -> str:
    """Write ``text`` (UTF-8) to ``path``; returns the path as a string.

    Raises
    ------
    OSError
        One line naming the path and the reason, not a traceback's worth.
    """
    try:
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(text)
    except OSError as exc:
        raise OSError(f"cannot write {os.fspath(path)!r}: {exc.strerror or exc}") from None
    return os.fspath(path)


#: What :func:`printable` keeps as it is: the line breaks and tabs of the text itself.
_KEEP = frozenset("\n\t")


def printable(text: str) -> str:
    r"""``text`` with every character a terminal would act on shown as its escape, as ``repr`` shows it.

    Control characters (C0 and C1: ``ESC``, ``BEL``, ``CSI`` …), format
    characters (bidi overrides) and line or paragraph separators in a name
    from a robot file would otherwise set the window title, clear the
    screen or reorder what is shown; newlines and tabs stay.

    Examples
    --------
    >>> printable("robot \x1b]0;owned\x07\x1b[2J\u202e!\nnext")
    'robot \\x1b]0;owned\\x07\\x1b[2J\\u202e!\nnext'
    """
    import unicodedata

    out = []
    for ch in text:
        if ch in _KEEP or unicodedata.category(ch) not in ("Cc", "Cf", "Zl", "Zp", "Co", "Cs", "Cn"):
            out.append(ch)
        else:
            out.append(repr(ch)[1:-1])   # repr escapes exactly these (none of them is printable)
    return "".join(out)


# ---------------------------------------------------------------------------
# Plain text for a terminal: reStructuredText markup removed, long lines wrapped
# ---------------------------------------------------------------------------

#: ``:func:`x```, ``:py:meth:`x```: a role and its body.
_ROLE = re.compile(r":(?:[A-Za-z][\w+-]*:)+`([^`]+)`")
#: ```title <target>`_``: a hyperlink reference.
_LINK = re.compile(r"`([^`<>]+?)\s*(?:<[^`<>]*>)?`__?")


def _role_text(match) -> str:
    body = match.group(1)
    titled = re.fullmatch(r"(.*?\S)\s*<[^<>]+>", body)      # :ref:`the title <target>`
    if titled:
        return titled.group(1)
    if body.startswith("~"):                                # :func:`~a.b.f` shows f
        return body[1:].rsplit(".", 1)[-1]
    return body.lstrip("!")                                 # :func:`!f`: not a link, shown as f


def rst_to_text(text: str) -> str:
    """``text`` with reStructuredText's inline markup removed, as a terminal shows it.

    Roles (``:func:`symkin.load```, ``:class:`~symkin.SerialChain```: the
    name as Sphinx shows it, the last component after ``~``; a titled
    role its title), inline literals (````ClosedLoop.from_legs````),
    interpreted text (```x```) and hyperlink references
    (```title <url>`_``) become their text; everything else stays.

    Examples
    --------
    >>> rst_to_text("from two RR legs (``ClosedLoop.from_legs``), see :func:`~symkin.parallel.five_bar`")
    'from two RR legs (ClosedLoop.from_legs), see five_bar'
    >>> rst_to_text(":class:`the chain <symkin.SerialChain>` and `q`, *emphasis* kept")
    'the chain and q, *emphasis* kept'
    """
    text = _ROLE.sub(_role_text, text)
    text = re.sub(r"``(.+?)``", r"\1", text)
    text = _LINK.sub(r"\1", text)
    return re.sub(r"(?<![\w`])`([^`\n]+)`(?![\w`])", r"\1", text)


def table_text(rows, width: int | None = None) -> str:
    """Rows of strings as columns, each as wide as its longest entry; the last wrapped to ``width`` under itself.

    Examples
    --------
    >>> print(table_text([("ur5", "RRRRRR", "Universal Robots UR5 in standard DH."), ("2r", "RR", "Planar.")], 40))
    ur5 RRRRRR Universal Robots UR5 in
               standard DH.
    2r  RR     Planar.
    """
    import textwrap

    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]) - 1)] if rows else []
    indent = sum(widths) + len(widths)
    room = max((width or 0) - indent, 30) if width else None
    out = []
    for row in rows:
        last = textwrap.wrap(row[-1], room, break_on_hyphens=False) if room and row[-1] else [row[-1]]
        out.append(" ".join(f"{c:{w}s}" for c, w in zip(row, widths)) + " " + ("\n" + " " * indent).join(last))
    return "\n".join(out)


#: The narrowest width :func:`wrap_text` wraps to.
MIN_COLUMNS = 40


def text_columns(columns: int | None = None, terminal: bool = True) -> int:
    """The width to wrap text to: ``columns`` if given, else ``$COLUMNS``, else the terminal's, else 80.

    ``terminal=False`` (text written to a file) skips asking the terminal.
    A width of 0 means no wrapping.

    Examples
    --------
    >>> text_columns(100), text_columns(0)
    (100, 0)
    """
    if columns is not None:
        if columns < 0:
            raise InputError(f"a width in columns is 0 (no wrapping) or a positive number, not {columns}")
        return columns
    env = os.environ.get("COLUMNS", "").strip()
    if env.isdigit() and int(env) > 0:
        return int(env)
    if terminal:
        import shutil

        return shutil.get_terminal_size((80, 24)).columns or 80
    return 80


def wrap_text(text: str, width: int | None) -> str:
    """``text`` with every line longer than ``width`` broken into lines of at most ``width`` characters.

    A line is broken only where it has a space, at its outermost level
    first: a list's ``, `` before the ``+``/``-`` of a sum, outside
    brackets before inside, and the continuation lines start just inside
    the bracket the break is in (a top-level sum after ``lhs = `` under its
    first term). A term with no space longer than a line is broken after a
    ``*``, and only as a last resort anywhere. Nothing but whitespace is
    added or removed: ``"".join(wrapped.split()) == "".join(text.split())``
    (an underline of ``-`` or ``=`` is cut to the width). Lines of at
    most ``width`` characters are kept as they are; ``width`` 0 or
    ``None`` keeps everything.

    Examples
    --------
    >>> line = "^0 V_3 = [-l_1*sin(theta_1)*theta_1_dot - l_2*(theta_1_dot + theta_2_dot)*sin(theta_1 + theta_2), 0]"
    >>> print(wrap_text(line, 50))
    ^0 V_3 = [-l_1*sin(theta_1)*theta_1_dot
              - l_2*(theta_1_dot
                     + theta_2_dot)*sin(theta_1 + theta_2),
              0]
    >>> "".join(wrap_text(line, 50).split()) == "".join(line.split())
    True
    """
    if not width:
        return text
    if width < MIN_COLUMNS:
        raise InputError(f"cannot wrap text to {width} columns: at least {MIN_COLUMNS}")
    return "\n".join(piece for line in text.split("\n") for piece in _Wrap(line, width).lines())


class _Wrap:
    """One line's layout: words between break points, placed group by group (see :func:`wrap_text`)."""

    def __init__(self, line: str, width: int):
        self.line, self.width = line, width
        self.lead = len(line) - len(line.lstrip(" "))
        eq = line.find(" = ", self.lead)
        on_eq = 0 <= eq and eq + 3 <= width * 2 // 5      # a short left-hand side: continue under the rhs
        self.prose = eq < 0 and not any(c in line for c in "([{")
        self.hang = eq + 3 if on_eq else self.lead + 4
        self.starts, self.ends, self.levels, self.encl = [self.lead], [], [], []
        stack, i, n = [], self.lead, len(line.rstrip(" "))
        while i < n:
            ch = line[i]
            if ch in "([{":
                stack.append(i)
            elif ch in ")]}":
                if stack:
                    stack.pop()
            elif ch == " ":
                j = i
                while line[j] == " ":
                    j += 1
                after_operator = line[i - 1] in "+-=" and (i - 2 < self.lead or line[i - 2] == " ")
                if not after_operator and not (on_eq and i <= eq):     # never inside ``lhs =``
                    self.ends.append(i)
                    self.starts.append(j)
                    comma = line[i - 1] == ","
                    self.levels.append(0 if self.prose else 2 * len(stack) + (0 if comma else 1))
                    self.encl.append(stack[-1] if stack else None)
                i = j
                continue
            i += 1
        self.ends.append(n)
        self.out = [line[:self.lead]]
        self.column = {}                                    # an open bracket's offset -> its column

    def lines(self) -> list[str]:
        if len(self.line) <= self.width:
            return [self.line]
        body = self.line.strip()
        if body and set(body) <= set("-="):                  # a heading's underline
            return [self.line[:self.width].rstrip()]
        self._place(0, len(self.starts), self.hang)
        return [l.rstrip() for l in self.out]

    def _emit(self, a: int, b: int) -> None:
        """Append ``line[a:b]`` to the current line, noting where its open brackets land."""
        c = len(self.out[-1]) - a
        for o in range(a, b):
            if self.line[o] in "([{":
                self.column[o] = c + o
        self.out[-1] += self.line[a:b]

    def _newline(self, indent: int) -> None:
        if self.out[-1].strip():
            self.out.append(" " * indent)
        else:
            self.out[-1] = " " * indent

    def _indent(self, k: int, indent: int) -> int:
        """Where a line broken at separator ``k`` continues: just inside its bracket, or under the rhs.

        A bracket past the middle of the line: 4 more than ``indent`` (the enclosing group's).
        """
        e = self.encl[k]
        at = self.hang if e is None else self.column.get(e, self.hang - 1) + 1
        return at if at <= self.width // 2 else min(indent + 4, self.width // 2)

    def _fits(self, a: int, b: int) -> bool:
        return len(self.out[-1]) + b - a <= self.width

    def _place(self, lo: int, hi: int, indent: int) -> None:
        """Words ``lo .. hi-1``, from the current position; continuation lines at ``indent`` or deeper."""
        a, b = self.starts[lo], self.ends[hi - 1]
        if self._fits(a, b):
            self._emit(a, b)
            return
        if hi - lo == 1:
            self._long(a, b, indent)
            return
        level = min(self.levels[lo:hi - 1])
        bounds = [lo] + [k + 1 for k in range(lo, hi - 1) if self.levels[k] == level] + [hi]
        rows = level % 2 == 0 and all(self.line[self.starts[p]] == "[" for p in bounds[:-1])  # a matrix
        for p, q in zip(bounds, bounds[1:]):
            inner = indent
            if p > lo:
                if not rows and self._fits(self.ends[p - 1], self.ends[q - 1]):   # the separator and the piece
                    self._emit(self.ends[p - 1], self.ends[q - 1])
                    continue
                inner = self._indent(p - 1, indent)
                self._newline(inner)
            self._place(p, q, inner)

    def _long(self, a: int, b: int, indent: int) -> None:
        """A word longer than the room left: broken after a ``*`` (not of ``**``), else anywhere.

        Its continuation lines start 2 right of where it starts (at most at the middle of the line).
        """
        line = self.line
        indent = min(max(indent, len(self.out[-1])) + 2, self.width // 2)
        while not self._fits(a, b):
            room = self.width - len(self.out[-1])
            cuts = [c for c in range(a + 2, min(b, a + room) + 1)
                    if line[c - 1] == "*" and line[c - 2] != "*" and line[c:c + 1] != "*"]
            if cuts:
                cut = cuts[-1]
            elif len(self.out[-1]) > indent:
                self._newline(indent)
                continue
            else:
                cut = a + max(room, 1)
            self._emit(a, cut)
            a = cut
            self._newline(indent)
        self._emit(a, b)
