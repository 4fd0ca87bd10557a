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

__all__ = ["write_text"]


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
