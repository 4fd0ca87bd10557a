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

__all__ = ["write_text", "printable"]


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
