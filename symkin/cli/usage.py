"""What every part of the ``symkin`` command shares: the usage error (exit code 2), the argument parser
whose errors are that usage error, and an exception's message as the one line the command prints.

Examples
--------
>>> from symkin.cli.usage import Parser, Usage
>>> try:
...     Parser(prog="symkin").parse_args(["--nothing"])
... except Usage as exc:
...     print(exc)
unrecognized arguments: --nothing (see symkin --help)
"""

from __future__ import annotations

import argparse

from ..output import printable

__all__ = ["Usage", "Parser", "one_line"]


class Usage(Exception):
    """A usage error: the command was misused; ``main`` prints it on one line and exits with code 2.

    Examples
    --------
    >>> from symkin.cli.usage import Usage
    >>> str(Usage("--digits 0: significant digits between 1 and 15"))
    '--digits 0: significant digits between 1 and 15'
    """


class Parser(argparse.ArgumentParser):
    """argparse whose errors are one line (``symkin: usage error: ...``), not usage plus message.

    Examples
    --------
    >>> from symkin.cli.usage import Parser, Usage
    >>> p = Parser(prog="symkin")
    >>> _ = p.add_argument("--digits", type=int)
    >>> try:
    ...     p.parse_args(["--digits", "six"])
    ... except Usage as exc:
    ...     print(exc)
    argument --digits: invalid int value: 'six' (see symkin --help)
    """

    def error(self, message):
        """argparse's error hook: raise :class:`Usage` with ``message`` and where help is, never exit.

        Examples
        --------
        >>> from symkin.cli.usage import Parser
        >>> Parser(prog="symkin").error("no such thing")
        Traceback (most recent call last):
        ...
        symkin.cli.usage.Usage: no such thing (see symkin --help)
        """
        raise Usage(f"{message} (see {self.prog} --help)")


def one_line(exc: BaseException) -> str:
    """An exception's message on one line (a KeyError's without its quotes), safe to print to a terminal.

    Parameters
    ----------
    exc : BaseException

    Returns
    -------
    str
        The message with runs of white space made one space; the exception's type name if it has none.

    Examples
    --------
    >>> from symkin.cli.usage import one_line
    >>> one_line(KeyError("unknown robot 'pum'")), one_line(ValueError("two\\n  lines")), one_line(OSError())
    ("unknown robot 'pum'", 'two lines', 'OSError')
    """
    msg = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
    return printable(" ".join(str(msg).split()) or type(exc).__name__)
