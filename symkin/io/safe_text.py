r"""Reading robot and mechanism files: size-limited text, TOML with checked keys, name lists, TOML strings.

The file-level steps :mod:`symkin.io.robot_file`, :mod:`symkin.io.mechanism_file`
and :mod:`symkin.io.urdf` share, around the expression grammar of
:mod:`symkin.io.grammar`: :func:`read_text` (at most
:data:`~symkin.io.grammar.MAX_FILE_BYTES`, UTF-8; :func:`read_source` the
same bytes undecoded), :func:`load_toml` (the
top-level keys checked), :func:`name_list` (declared names, each checked by
:func:`~symkin.io.grammar.check_name`) and :func:`toml_string` (a string
that cannot add keys to the file it is written into). Every refusal is a
:class:`~symkin.io.grammar.RobotFileError`.

Examples
--------
>>> from symkin.io.safe_text import load_toml, name_list
>>> name_list(load_toml(b'variables = ["q_1"]', "arm.toml", {"variables"}), "variables", "arm.toml")
['q_1']
"""

from __future__ import annotations

import os
import stat
import tomllib

from .grammar import MAX_FILE_BYTES, RobotFileError, check_name, show_text
from ..errors import InputTypeError

__all__ = ["read_source", "read_text", "load_toml", "name_list", "toml_string"]


# ---------------------------------------------------------------------------
# TOML and reading files
# ---------------------------------------------------------------------------

def toml_string(s: str) -> str:
    r"""A TOML basic string (with its quotes) that reads back as ``s``.

    Quotes, backslashes and control characters are escaped, so text from a
    chain (its name, a link's name) cannot add keys to the file written.

    Examples
    --------
    >>> from symkin.io.safe_text import toml_string
    >>> print(toml_string('arm "x"\nshell = 1'))
    "arm \"x\"\nshell = 1"
    """
    if not isinstance(s, str):
        raise InputTypeError(f"expected a string, got {type(s).__name__}")
    esc = {'"': '\\"', "\\": "\\\\", "\n": "\\n"}
    return '"' + "".join(esc.get(c) or (f"\\u{ord(c):04X}" if ord(c) < 0x20 or ord(c) == 0x7F else c)
                         for c in s) + '"'


def read_source(source) -> tuple[bytes | str, str | None]:
    """The raw content of a path, bytes or a string, refusing anything too large.

    What :func:`read_text` reads before it decodes: a format whose encoding
    is not always UTF-8 (XML, :mod:`symkin.io.xml_text`) decodes the bytes
    itself.

    Parameters
    ----------
    source : str, os.PathLike, bytes or bytearray
        A path (a ``PathLike``, or a one-line string naming a file that
        exists), the file's bytes, or the text itself.

    Returns
    -------
    data : bytes or str
        The file's bytes (a path, bytes), or the text itself (a string).
    path : str or None
        The path read, or None.

    Raises
    ------
    RobotFileError
        For more than :data:`MAX_FILE_BYTES` bytes, a path that is not a
        regular file, or a source of another type.

    Examples
    --------
    >>> from symkin.io.safe_text import read_source
    >>> read_source(b'name = "arm"')
    (b'name = "arm"', None)
    """
    if isinstance(source, (bytes, bytearray)):
        if len(source) > MAX_FILE_BYTES:
            raise RobotFileError(f"robot file larger than {MAX_FILE_BYTES} bytes")
        return bytes(source), None
    if isinstance(source, os.PathLike) or (isinstance(source, str) and "\n" not in source and os.path.exists(source)):
        path = os.fspath(source)
        # opened without blocking (a FIFO or a device would wait forever for a writer) and checked on the
        # descriptor itself: only a regular file is read
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        try:
            st = os.fstat(fd)
        except OSError:
            os.close(fd)
            raise
        if not stat.S_ISREG(st.st_mode):
            os.close(fd)
            raise RobotFileError(f"{path}: not a regular file (a directory, FIFO or device), so not a robot file")
        with os.fdopen(fd, "rb") as fh:
            if st.st_size > MAX_FILE_BYTES:
                raise RobotFileError(f"{path}: {st.st_size} bytes, larger than the {MAX_FILE_BYTES}-byte limit")
            data = fh.read(MAX_FILE_BYTES + 1)
        if len(data) > MAX_FILE_BYTES:
            raise RobotFileError(f"{path}: larger than the {MAX_FILE_BYTES}-byte limit")
        return data, path
    if isinstance(source, str):
        if len(source.encode()) > MAX_FILE_BYTES:
            raise RobotFileError(f"robot file larger than {MAX_FILE_BYTES} bytes")
        return source, None
    raise RobotFileError(f"cannot read a robot file from a {type(source).__name__}")


def read_text(source) -> str:
    """Text of a path, bytes or a string, refusing anything too large.

    Parameters
    ----------
    source : str, os.PathLike, bytes or bytearray
        A path (a ``PathLike``, or a one-line string naming a file that
        exists), UTF-8 bytes, or the text itself.

    Returns
    -------
    str

    Raises
    ------
    RobotFileError
        For more than :data:`MAX_FILE_BYTES` bytes, text that is not UTF-8,
        or a source of another type.

    Examples
    --------
    >>> from symkin.io.grammar import MAX_FILE_BYTES
    >>> from symkin.io.safe_text import read_text
    >>> read_text(b'name = "arm"')
    'name = "arm"'
    >>> read_text("#" * (MAX_FILE_BYTES + 1))
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: robot file larger than 1000000 bytes
    """
    data, path = read_source(source)
    if isinstance(data, str):
        return data
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise RobotFileError(f"{path}: not UTF-8 text" if path else "robot file is not UTF-8 text") from None


def load_toml(source, where: str, allowed) -> dict:
    """The TOML table of a file or text, with its top-level keys checked.

    Parameters
    ----------
    source : str, os.PathLike, bytes or bytearray
        Anything :func:`read_text` reads.
    where : str
        Prefix of every error message (the file's name).
    allowed : collection of str
        The top-level keys the file may have.

    Returns
    -------
    dict

    Raises
    ------
    RobotFileError
        For text that is not TOML (or nested too deeply), an unknown
        top-level key, or anything :func:`read_text` refuses.

    Examples
    --------
    >>> from symkin.io.safe_text import load_toml
    >>> load_toml(b'name = "arm"', "arm.toml", {"name", "rows"})
    {'name': 'arm'}
    >>> load_toml(b'exec = "rm"', "arm.toml", {"name", "rows"})
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: arm.toml: unknown key 'exec'; allowed keys are name, rows
    """
    text = read_text(source)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise RobotFileError(f"{where}: not valid TOML: {exc}") from None
    except RecursionError:
        raise RobotFileError(f"{where}: not valid TOML: arrays or tables nested too deeply") from None
    except ValueError as exc:  # an integer of more than 4300 digits
        raise RobotFileError(f"{where}: not valid TOML: {str(exc).split(';')[0]}") from None
    unknown = sorted(set(data) - set(allowed))
    if unknown:
        raise RobotFileError(f"{where}: unknown key {unknown[0]!r}; allowed keys are {', '.join(sorted(allowed))}")
    return data


def name_list(data, key, where) -> list[str]:
    """The names under ``key`` of a file's table (``[]`` if absent), in order, checked.

    Parameters
    ----------
    data : dict
        The file's TOML table.
    key : str
        The key holding the names (``"variables"``, ``"positive"``...).
    where : str
        Prefix of every error message (the file's name).

    Returns
    -------
    list of str

    Raises
    ------
    RobotFileError
        If the value is not a list of strings, a name fails
        :func:`check_name`, or a name is repeated.

    Examples
    --------
    >>> from symkin.io.safe_text import name_list
    >>> name_list({"variables": ["theta_1", "d_2"]}, "variables", "arm.toml")
    ['theta_1', 'd_2']
    >>> name_list({"variables": ["pi"]}, "variables", "arm.toml")
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: arm.toml: variables: 'pi' is not a valid name (reserved: it is a SymPy constant or function)
    >>> name_list({"variables": ["q", "q"]}, "variables", "arm.toml")
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: arm.toml: variables: 'q' is declared twice
    """
    v = data.get(key, [])
    if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
        raise RobotFileError(f"{where}: '{key}' must be a list of names")
    seen = set()
    for x in v:
        check_name(x, f"{where}: {key}")
        if x in seen:
            raise RobotFileError(f"{where}: {key}: {show_text(x)} is declared twice")
        seen.add(x)
    return v
