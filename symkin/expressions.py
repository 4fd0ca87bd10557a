r"""The safe expression grammar of robot and mechanism files, and their TOML helpers.

Robot files (:mod:`symkin.robotfile`) and mechanism files
(:mod:`symkin.mechanismfile`) are data, never code. Their numbers and
expressions are read by :func:`parse_expr`, a small recursive-descent parser
that builds SymPy objects directly: no ``eval``, ``exec`` or ``sympify`` ever
sees a file's text. Names must be declared, calls are allowed only for the
functions passed in (:data:`FUNCTIONS` for mechanism equations, none for DH
rows), and the size of what is read is bounded by :data:`MAX_FILE_BYTES`,
:data:`MAX_EXPR_CHARS`, :data:`MAX_DEPTH` and :data:`MAX_POWER`. Every refusal
is a :class:`RobotFileError` that names the problem.

:func:`expr_text` and :func:`expr_text_any` go the other way: they print an
expression as text that :func:`parse_expr` reads back to the same expression,
and refuse one that the grammar cannot express. :func:`read_text`,
:func:`load_toml` and :func:`name_list` are the file-level steps both file
formats share.

Examples
--------
>>> import sympy as sp
>>> from symkin.expressions import expr_text, parse_expr
>>> l = sp.Symbol("l", positive=True)
>>> e = parse_expr("l/2 + pi", {"l": l})
>>> e
l/2 + pi
>>> parse_expr(expr_text(e), {"l": l}) == e
True
"""

from __future__ import annotations

import os
import re
import tomllib
from collections.abc import Mapping

import sympy as sp

from .errors import SymkinError

__all__ = ["RobotFileError", "parse_expr", "tokenize", "expr_text", "expr_text_any",
           "read_text", "load_toml", "name_list", "FUNCTIONS", "NAME_PATTERN",
           "MAX_FILE_BYTES", "MAX_EXPR_CHARS", "MAX_DEPTH", "MAX_POWER"]

#: Largest robot file read (bytes).
MAX_FILE_BYTES = 1_000_000
#: Longest expression in a file (characters).
MAX_EXPR_CHARS = 500
#: Deepest parenthesis nesting in an expression.
MAX_DEPTH = 32
#: Largest integer power in an equation.
MAX_POWER = 8

#: Functions a mechanism file's equations may call (robot files call none).
FUNCTIONS = {"sin": sp.sin, "cos": sp.cos, "sqrt": sp.sqrt}

#: A name a file may declare: a letter, then letters, digits or underscores.
NAME_PATTERN = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")

_TOKEN = re.compile(r"\s*(?:(\d+\.\d*|\.\d+|\d+)([eE][+-]?\d+)?|([A-Za-z_][A-Za-z0-9_]*)|(\*\*|.))")


class RobotFileError(SymkinError, ValueError):
    """A robot file is malformed, hostile, or describes no serial chain."""


# ---------------------------------------------------------------------------
# The expression grammar
# ---------------------------------------------------------------------------

def tokenize(text: str) -> list[tuple[str, str]]:
    """Split expression text into the tokens of the grammar.

    Parameters
    ----------
    text : str
        The expression, as written in the file.

    Returns
    -------
    list of (str, str)
        ``(kind, text)`` pairs in order, ``kind`` being ``"num"`` (a decimal
        number, with its exponent), ``"name"`` or ``"op"`` (one of
        ``+ - * / ( ) **``). White space is dropped.

    Raises
    ------
    RobotFileError
        For a character that is in no token (a quote, a dot after a name...).

    Examples
    --------
    >>> from symkin.expressions import tokenize
    >>> tokenize("2*l_1 - pi")
    [('num', '2'), ('op', '*'), ('name', 'l_1'), ('op', '-'), ('name', 'pi')]
    >>> tokenize("os.system")
    Traceback (most recent call last):
    ...
    symkin.expressions.RobotFileError: unexpected character '.' in expression 'os.system'
    """
    pos = 0
    out = []
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None or m.end() == pos:
            break
        num, exp, name, other = m.groups()
        if num is not None:
            out.append(("num", num + (exp or "")))
        elif name is not None:
            out.append(("name", name))
        elif other is not None:
            if other.isspace():
                pass
            elif other in ("+", "-", "*", "/", "(", ")", "**"):
                out.append(("op", other))
            else:
                raise RobotFileError(f"unexpected character {other!r} in expression {text!r}")
        pos = m.end()
    return out


def parse_expr(text, symbols: Mapping | None = None, where: str = "expression",
               functions: Mapping | None = None) -> sp.Expr:
    """Parse a number or expression of a robot file into SymPy, safely.

    Grammar: ``expr := term (('+'|'-') term)*``, ``term := factor (('*'|'/')
    factor)*``, ``factor := ('+'|'-') factor | number | 'pi' | name |
    '(' expr ')'``. Decimal numbers become exact rationals. A name is looked
    up in ``symbols``; unknown names are an error (so a file cannot conjure
    a function such as ``__import__``). With ``functions`` (for the
    equations of mechanism files: :data:`FUNCTIONS`), those calls and
    integer powers ``x**n`` (n ≤ :data:`MAX_POWER`) are allowed too.

    Parameters
    ----------
    text : str, int or float
        The expression text, or a TOML number (a float becomes the exact
        rational of its shortest decimal form).
    symbols : mapping of str to sympy.Symbol, optional
        The names the expression may use (``pi`` is always known).
    where : str, optional
        Prefix of every error message: which file, row and key is read.
    functions : mapping of str to callable, optional
        The functions the expression may call; also allows powers.

    Returns
    -------
    sympy.Expr
        The expression, built directly from the tokens.

    Raises
    ------
    RobotFileError
        For an unknown name, a call or power not allowed, bad syntax,
        division by zero, or text beyond the size limits.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.expressions import FUNCTIONS, parse_expr
    >>> q = sp.Symbol("q")
    >>> parse_expr("-pi/2 + 0.5*q", {"q": q})
    q/2 - pi/2
    >>> parse_expr("cos(q)**2", {"q": q}, functions=FUNCTIONS)
    cos(q)**2
    >>> parse_expr("__import__('os')")
    Traceback (most recent call last):
    ...
    symkin.expressions.RobotFileError: expression: unexpected character "'" in expression "__import__('os')"
    """
    symbols = dict(symbols or {})
    if isinstance(text, bool):
        raise RobotFileError(f"{where}: {text!r} is not a number or expression")
    if isinstance(text, int):
        return sp.Integer(text)
    if isinstance(text, float):
        if text != text or text in (float("inf"), float("-inf")):
            raise RobotFileError(f"{where}: {text!r} is not a finite number")
        return sp.Rational(repr(text))
    if not isinstance(text, str):
        raise RobotFileError(f"{where}: expected a number or a string expression, got {type(text).__name__}")
    if len(text) > MAX_EXPR_CHARS:
        raise RobotFileError(f"{where}: expression longer than {MAX_EXPR_CHARS} characters")
    try:
        toks = tokenize(text)
    except RobotFileError as exc:
        raise RobotFileError(f"{where}: {exc}") from None
    if not toks:
        raise RobotFileError(f"{where}: empty expression")
    pos = 0

    def peek():
        return toks[pos] if pos < len(toks) else (None, None)

    def take():
        nonlocal pos
        t = peek()
        pos += 1
        return t

    def expr(depth):
        if depth > MAX_DEPTH:
            raise RobotFileError(f"{where}: expression nested deeper than {MAX_DEPTH}")
        value = term(depth)
        while peek() in (("op", "+"), ("op", "-")):
            op = take()[1]
            rhs = term(depth)
            value = value + rhs if op == "+" else value - rhs
        return value

    def term(depth):
        value = factor(depth)
        while peek() in (("op", "*"), ("op", "/")):
            op = take()[1]
            rhs = factor(depth)
            if op == "/" and rhs == 0:
                raise RobotFileError(f"{where}: division by zero in {text!r}")
            value = value * rhs if op == "*" else value / rhs
        return value

    def factor(depth):
        if peek() in (("op", "+"), ("op", "-")):
            val = take()[1]
            f = factor(depth + 1)
            return f if val == "+" else -f
        base = atom(depth)
        if peek() == ("op", "**"):
            if not functions:
                raise RobotFileError(f"{where}: powers are not allowed here ({text!r})")
            take()
            kind, val = take()
            if kind != "num" or not val.isdigit() or int(val) > MAX_POWER:
                raise RobotFileError(f"{where}: a power must be a whole number up to {MAX_POWER}, in {text!r}")
            return base ** int(val)
        return base

    def atom(depth):
        kind, val = take()
        if kind == "num":
            return sp.Rational(val)
        if kind == "name":
            if peek() == ("op", "("):
                if not functions or val not in functions:
                    raise RobotFileError(f"{where}: function calls are not allowed ({val}(...))")
                take()
                inner = expr(depth + 1)
                if take() != ("op", ")"):
                    raise RobotFileError(f"{where}: missing ')' in {text!r}")
                return functions[val](inner)
            if val == "pi":
                return sp.pi
            if val not in symbols:
                raise RobotFileError(f"{where}: unknown name {val!r} (declare joint variables under 'variables')")
            return symbols[val]
        if kind == "op" and val == "(":
            inner = expr(depth + 1)
            if take() != ("op", ")"):
                raise RobotFileError(f"{where}: missing ')' in {text!r}")
            return inner
        raise RobotFileError(f"{where}: unexpected {val!r} in {text!r}" if val else f"{where}: incomplete {text!r}")

    result = expr(0)
    if pos != len(toks):
        raise RobotFileError(f"{where}: unexpected {toks[pos][1]!r} in {text!r}")
    return result


# ---------------------------------------------------------------------------
# Expressions back to text
# ---------------------------------------------------------------------------

def expr_text(e) -> str:
    """Text of a robot-file expression (``+ - * /`` and ``pi``) that parses back to ``e``.

    A rational with a finite decimal expansion is written as that decimal
    (``0.4318``, not ``2159/5000``); anything else as SymPy prints it, after
    checking that :func:`parse_expr` reads it back to ``e``.

    Parameters
    ----------
    e : sympy.Expr
        The expression to write.

    Returns
    -------
    str
        Text for a robot file.

    Raises
    ------
    RobotFileError
        If ``e`` needs more than the robot-file grammar (a function, a power).

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.expressions import expr_text
    >>> expr_text(sp.Rational(2159, 5000))
    '0.4318'
    >>> expr_text(sp.Symbol("l_1") - sp.pi/2)
    'l_1 - pi/2'
    >>> expr_text(sp.cos(sp.Symbol("q")))
    Traceback (most recent call last):
    ...
    symkin.expressions.RobotFileError: cannot write cos(q) in the robot-file grammar (only + - * / and pi)
    """
    if isinstance(e, sp.Rational) and not isinstance(e, sp.Integer):
        q = e.q
        while q % 2 == 0:
            q //= 2
        while q % 5 == 0:
            q //= 5
        if q == 1:  # a finite decimal: write it as one (0.4318, not 2159/5000)
            from decimal import Decimal, getcontext
            getcontext().prec = 60
            return format(Decimal(e.p) / Decimal(e.q), "f")
    text = sp.sstr(e)
    # check that what we write is what we read
    syms = {s.name: s for s in e.free_symbols}
    try:
        if parse_expr(text, syms) != e:
            raise RobotFileError(f"cannot write {e} in the robot-file grammar")
    except RobotFileError:
        raise RobotFileError(f"cannot write {e} in the robot-file grammar (only + - * / and pi)") from None
    return text


def expr_text_any(e) -> str:
    """Text of an equation (:data:`FUNCTIONS` and powers allowed) that parses back to ``e``.

    Parameters
    ----------
    e : sympy.Expr
        The equation (or twist-map entry) to write.

    Returns
    -------
    str
        Text for a mechanism file.

    Raises
    ------
    RobotFileError
        If ``e`` needs more than the mechanism-file grammar.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.expressions import expr_text_any
    >>> a, q = sp.symbols("a q", real=True)
    >>> expr_text_any(a*sp.cos(q)**2 - 1)
    'a*cos(q)**2 - 1'
    >>> expr_text_any(sp.exp(q))
    Traceback (most recent call last):
    ...
    symkin.expressions.RobotFileError: cannot write exp(q) in the mechanism-file grammar
    """
    text = sp.sstr(e)
    syms = {s.name: s for s in e.free_symbols}
    try:
        ok = parse_expr(text, syms, functions=FUNCTIONS) == e
    except RobotFileError:
        ok = False
    if not ok:
        raise RobotFileError(f"cannot write {e} in the mechanism-file grammar")
    return text


# ---------------------------------------------------------------------------
# TOML
# ---------------------------------------------------------------------------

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
        The text.

    Raises
    ------
    RobotFileError
        For more than :data:`MAX_FILE_BYTES` bytes, a file that is not UTF-8,
        or a source of another type.

    Examples
    --------
    >>> from symkin.expressions import MAX_FILE_BYTES, read_text
    >>> read_text(b'name = "arm"')
    'name = "arm"'
    >>> read_text("#" * (MAX_FILE_BYTES + 1))
    Traceback (most recent call last):
    ...
    symkin.expressions.RobotFileError: robot file larger than 1000000 bytes
    """
    if isinstance(source, (bytes, bytearray)):
        if len(source) > MAX_FILE_BYTES:
            raise RobotFileError(f"robot file larger than {MAX_FILE_BYTES} bytes")
        return bytes(source).decode("utf-8", errors="strict")
    if isinstance(source, os.PathLike) or (isinstance(source, str) and "\n" not in source and os.path.exists(source)):
        path = os.fspath(source)
        size = os.path.getsize(path)
        if size > MAX_FILE_BYTES:
            raise RobotFileError(f"{path}: {size} bytes, larger than the {MAX_FILE_BYTES}-byte limit")
        try:
            with open(path, "rb") as fh:
                return fh.read(MAX_FILE_BYTES + 1).decode("utf-8")
        except UnicodeDecodeError:
            raise RobotFileError(f"{path}: not UTF-8 text") from None
    if isinstance(source, str):
        if len(source.encode()) > MAX_FILE_BYTES:
            raise RobotFileError(f"robot file larger than {MAX_FILE_BYTES} bytes")
        return source
    raise RobotFileError(f"cannot read a robot file from a {type(source).__name__}")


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
        The parsed TOML document.

    Raises
    ------
    RobotFileError
        For text that is not TOML, an unknown top-level key, or anything
        :func:`read_text` refuses.

    Examples
    --------
    >>> from symkin.expressions import load_toml
    >>> load_toml(b'name = "arm"', "arm.toml", {"name", "rows"})
    {'name': 'arm'}
    >>> load_toml(b'exec = "rm"', "arm.toml", {"name", "rows"})
    Traceback (most recent call last):
    ...
    symkin.expressions.RobotFileError: arm.toml: unknown key 'exec'; allowed keys are name, rows
    """
    try:
        data = tomllib.loads(read_text(source))
    except tomllib.TOMLDecodeError as exc:
        raise RobotFileError(f"{where}: not valid TOML: {exc}") from None
    unknown = sorted(set(data) - set(allowed))
    if unknown:
        raise RobotFileError(f"{where}: unknown key {unknown[0]!r}; allowed keys are {', '.join(sorted(allowed))}")
    return data


def name_list(data, key, where) -> list[str]:
    """The list of names under ``key`` of a file's table (``[]`` if absent), checked.

    Every entry must match :data:`NAME_PATTERN` and must not be ``pi``.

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
        The names, in file order.

    Raises
    ------
    RobotFileError
        If the value is not a list of strings, or one is not a valid name.

    Examples
    --------
    >>> from symkin.expressions import name_list
    >>> name_list({"variables": ["theta_1", "d_2"]}, "variables", "arm.toml")
    ['theta_1', 'd_2']
    >>> name_list({}, "positive", "arm.toml")
    []
    >>> name_list({"variables": ["pi"]}, "variables", "arm.toml")
    Traceback (most recent call last):
    ...
    symkin.expressions.RobotFileError: arm.toml: 'pi' is not a valid name
    """
    v = data.get(key, [])
    if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
        raise RobotFileError(f"{where}: '{key}' must be a list of names")
    for x in v:
        if not NAME_PATTERN.match(x) or x == "pi":
            raise RobotFileError(f"{where}: {x!r} is not a valid name")
    return v
