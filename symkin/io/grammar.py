r"""The safe expression grammar of robot and mechanism files.

Robot files (:mod:`symkin.io.robot_file`) and mechanism files
(:mod:`symkin.io.mechanism_file`) are data, never code: :func:`parse_expr`, a
recursive-descent parser, builds SymPy objects directly from their text (no
``eval``, ``exec`` or ``sympify``). Names must be declared and valid
(:func:`check_name`); calls are allowed only for the functions passed in.
Every refusal is a :class:`RobotFileError` naming the file, row and problem.

Limits, checked before any symbolic work: :data:`MAX_FILE_BYTES`,
:data:`MAX_ROWS`, and per expression :data:`MAX_EXPR_CHARS`,
:data:`MAX_DEPTH`, :data:`MAX_POWER` per exponent and -- since
``((x**8)**8)**8`` nests -- :data:`MAX_DEGREE` (degrees add in products,
multiply in powers) and :data:`MAX_TERMS` (the expanded size: terms add in
sums, multiply in products, ``s**n`` counts ``terms(s)**n``). Numbers are 0
or between ``1e-30`` and ``1e31`` in magnitude (:data:`MAX_NUMBER_EXPONENT`,
:data:`MAX_NUMBER_DIGITS`), never NaN or inf; no computed constant exceeds
:data:`MAX_CONSTANT_DIGITS` digits.

:func:`expr_text` and :func:`expr_text_any` print an expression as text that
:func:`parse_expr` reads back to it, or refuse. The file-level steps both
formats share (reading, TOML, name lists) are in :mod:`symkin.io.safe_text`.

Examples
--------
>>> import sympy as sp
>>> from symkin.io.grammar import expr_text, parse_expr
>>> l = sp.Symbol("l", positive=True)
>>> e = parse_expr("l/2 + pi", {"l": l})
>>> e
l/2 + pi
>>> parse_expr(expr_text(e), {"l": l}) == e
True
"""

from __future__ import annotations

import math
import random
import re
from collections.abc import Mapping

import sympy as sp

from ..errors import RobotFileError, SymkinError

__all__ = ["RobotFileError", "parse_expr", "parse_number", "tokenize", "expr_text", "expr_text_any",
           "check_name", "show_text",
           "FUNCTIONS", "NAME_PATTERN", "RESERVED_NAMES", "MAX_NAME_CHARS", "MAX_FILE_BYTES",
           "MAX_EXPR_CHARS", "MAX_DEPTH", "MAX_POWER", "MAX_DEGREE", "MAX_TERMS", "MAX_ROWS",
           "MAX_NUMBER_EXPONENT", "MAX_NUMBER_DIGITS", "MAX_CONSTANT_DIGITS"]

#: Largest robot file read (bytes).
MAX_FILE_BYTES = 1_000_000
#: Most DH rows of a robot file, or equations of a mechanism file (symbolic
#: work grows steeply with the chain: 20 spatial joints already take minutes).
MAX_ROWS = 200
#: Longest expression in a file (characters).
MAX_EXPR_CHARS = 500
#: Deepest nesting of parentheses, signs and calls in an expression.
MAX_DEPTH = 32
#: Largest integer power in an equation.
MAX_POWER = 8
#: Largest degree of an expression (names and calls count 1; nested powers multiply).
MAX_DEGREE = 16
#: Largest expanded size of an expression (terms add in sums, multiply in
#: products, ``s**n`` counts ``terms(s)**n``): ``(3-term sum)**8`` is refused.
MAX_TERMS = 256
#: A nonzero number's leading digit is at decimal place -30 ... 30.
MAX_NUMBER_EXPONENT = 30
#: Most significant digits of a number.
MAX_NUMBER_DIGITS = 30
#: Most digits of a constant an expression computes (``((9**8)**8)**8`` is refused).
MAX_CONSTANT_DIGITS = 100
#: Longest name.
MAX_NAME_CHARS = 64

#: Longest label: a robot's, a frame's, a link's or a joint's name as
#: text (not a symbol). Documents and terminals show it whole; a label of
#: 200,000 characters would pass the file-size limit and break pdflatex.
MAX_LABEL_CHARS = 200

#: Functions a mechanism file's equations may call (robot files call none).
FUNCTIONS = {"sin": sp.sin, "cos": sp.cos, "sqrt": sp.sqrt}

#: A name a file may declare: a letter, then letters, digits or underscores.
NAME_PATTERN = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")

#: Names a file may not use: SymPy's constants and singletons (a reader, or
#: ``sympify``, would take them for the constant) and function names.
RESERVED_NAMES = frozenset({
    "pi", "E", "I", "S", "N", "O", "Q", "oo", "zoo", "nan", "inf", "infinity", "EulerGamma", "Catalan",
    "GoldenRatio", "TribonacciConstant", "true", "false", "True", "False", "None",
    "sin", "cos", "tan", "cot", "sec", "csc", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh",
    "sqrt", "exp", "log", "ln", "Abs"})

_RATE_SUFFIX = re.compile(r"_(?:dot|ddot|d\d+)\Z")
_TOKEN = re.compile(r"\s*(?:(\d+\.\d*|\.\d+|\d+)([eE][+-]?\d+)?|([A-Za-z_][A-Za-z0-9_]*)|(\*\*|.))")
_NUMBER = re.compile(r"(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?\Z")


def show_text(text, limit: int = 60) -> str:
    """``repr`` of text from a file, cut to ``limit`` characters (messages stay one line).

    Examples
    --------
    >>> from symkin.io.grammar import show_text
    >>> show_text("q_1")
    "'q_1'"
    >>> show_text("x" * 100, 10)
    "'xxxxx...'"
    """
    r = repr(text)
    return r if len(r) <= limit else r[:limit - 4] + "...'"


def check_label(text, where: str = "name") -> str:
    """``text``, a label from a file (a robot's, frame's, link's or joint's name), checked for length.

    Parameters
    ----------
    text : str
    where : str, optional
        Prefix of the error message (which file and key).

    Returns
    -------
    str

    Raises
    ------
    RobotFileError
        For a label longer than :data:`MAX_LABEL_CHARS` characters.

    Examples
    --------
    >>> from symkin.io.grammar import check_label
    >>> check_label("shoulder_pan_joint")
    'shoulder_pan_joint'
    >>> check_label("x" * 201, "robot.toml: name")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: robot.toml: name is 201 characters long ('xxxxx...'); labels may have at most 200
    """
    if len(text) > MAX_LABEL_CHARS:
        raise RobotFileError(f"{where} is {len(text)} characters long ({show_text(text, 10)}); "
                             f"labels may have at most {MAX_LABEL_CHARS}")
    return text


def check_name(name, where: str = "name") -> str:
    """``name``, checked: it matches :data:`NAME_PATTERN`, has at most
    :data:`MAX_NAME_CHARS` characters, is not in :data:`RESERVED_NAMES` and
    does not end like a rate (``_dot``, ``_ddot``, ``_d3``).

    Parameters
    ----------
    name : str
    where : str, optional
        Prefix of the error message (which file and key).

    Returns
    -------
    str

    Raises
    ------
    RobotFileError
        For an invalid name, saying why.

    Examples
    --------
    >>> from symkin.io.grammar import check_name
    >>> check_name("theta_1")
    'theta_1'
    >>> check_name("E", "arm.toml")
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: arm.toml: 'E' is not a valid name (reserved: it is a SymPy constant or function)
    """
    if not isinstance(name, str) or not NAME_PATTERN.match(name):
        why = "a name is a letter, then letters, digits or underscores"
    elif len(name) > MAX_NAME_CHARS:
        why = f"longer than {MAX_NAME_CHARS} characters"
    elif name in RESERVED_NAMES:
        why = "reserved: it is a SymPy constant or function"
    elif _RATE_SUFFIX.search(name):
        why = "reserved: names ending in _dot, _ddot or _d<n> are joint rates"
    else:
        return name
    raise RobotFileError(f"{where}: {show_text(name)} is not a valid name ({why})")


def parse_number(value, where: str = "number") -> sp.Rational:
    """The exact rational of a file's number, refused at once if out of range.

    Parameters
    ----------
    value : str, int or float
        Decimal text (``"0.4318"``, ``"1e-3"``) or a TOML number (a float
        becomes the rational of its shortest decimal form).
    where : str, optional
        Prefix of the error message (which file, row and key).

    Returns
    -------
    sympy.Rational

    Raises
    ------
    RobotFileError
        For NaN, inf, a nonzero magnitude outside ``1e-30 ... 1e31``
        (``1e99999999`` is refused without being computed), more than
        :data:`MAX_NUMBER_DIGITS` significant digits, or not a number.

    Examples
    --------
    >>> from symkin.io.grammar import parse_number
    >>> parse_number("0.4318"), parse_number(0.5), parse_number(-3)
    (2159/5000, 1/2, -3)
    >>> parse_number("1e99999999", "arm.toml: row 2: a")
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: arm.toml: row 2: a: the number '1e99999999' is out of range (nonzero magnitudes from 1e-30 to below 1e31)
    """
    out_of_range = (f"{where}: the number {show_text(value)} is out of range "
                    f"(nonzero magnitudes from 1e-{MAX_NUMBER_EXPONENT} to below 1e{MAX_NUMBER_EXPONENT + 1})")
    if isinstance(value, bool):
        raise RobotFileError(f"{where}: {value!r} is not a number or expression")
    if isinstance(value, int):
        if abs(value) >= 10 ** (MAX_NUMBER_EXPONENT + 1):
            raise RobotFileError(out_of_range)
        return sp.Integer(value)
    if isinstance(value, float) and not math.isfinite(value):
        raise RobotFileError(f"{where}: {value!r} is not a finite number")
    if not isinstance(value, (str, float)):
        raise RobotFileError(f"{where}: expected a number, got {type(value).__name__}")
    text = repr(value) if isinstance(value, float) else value
    neg = text.startswith("-")
    m = _NUMBER.match(text[1:] if neg else text)
    if m is None or not (m.group(1) or m.group(2)):
        raise RobotFileError(f"{where}: {show_text(value)} is not a number")
    ip, fp, ex = m.group(1), m.group(2) or "", m.group(3) or "0"
    digits = (ip + fp).strip("0")
    if not digits:
        return sp.Integer(0)
    if len(ex.lstrip("+-").lstrip("0")) > 6:  # never compute 10**99999999
        raise RobotFileError(out_of_range)
    e, ip0 = int(ex), ip.lstrip("0")
    lead = len(ip0) - 1 if ip0 else -(len(fp) - len(fp.lstrip("0")) + 1)
    if abs(lead + e) > MAX_NUMBER_EXPONENT:
        raise RobotFileError(out_of_range)
    if len(digits) > MAX_NUMBER_DIGITS:
        raise RobotFileError(f"{where}: the number {show_text(value)} has more than "
                             f"{MAX_NUMBER_DIGITS} significant digits")
    x = sp.Integer(int(ip + fp)) * sp.Rational(10) ** (e - len(fp))
    return -x if neg else x


# ---------------------------------------------------------------------------
# The expression grammar
# ---------------------------------------------------------------------------

def tokenize(text: str) -> list[tuple[str, str]]:
    """Split expression text into ``(kind, text)`` tokens of the grammar.

    Parameters
    ----------
    text : str

    Returns
    -------
    list of (str, str)
        ``kind`` is ``"num"``, ``"name"`` or ``"op"`` (``+ - * / ( ) **``).

    Raises
    ------
    RobotFileError
        For a character in no token (a quote, a dot after a name...).

    Examples
    --------
    >>> from symkin.io.grammar import tokenize
    >>> tokenize("2*l_1 - pi")
    [('num', '2'), ('op', '*'), ('name', 'l_1'), ('op', '-'), ('name', 'pi')]
    >>> tokenize("os.system")
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: unexpected character '.' in expression 'os.system'
    """
    pos, out = 0, []
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None or m.end() == pos:
            break
        num, exp, name, other = m.groups()
        if num is not None:
            out.append(("num", num + (exp or "")))
        elif name is not None:
            out.append(("name", name))
        elif other in ("+", "-", "*", "/", "(", ")", "**"):
            out.append(("op", other))
        elif other is not None and not other.isspace():
            raise RobotFileError(f"unexpected character {other!r} in expression {show_text(text)}")
        pos = m.end()
    return out


def _identically_zero(e) -> bool:
    """Whether ``e`` (a divisor, at most :data:`MAX_EXPR_CHARS` of text) is zero whatever its symbols are.

    Three seeded random points decide (a nonzero expression of these
    functions vanishes at all three with probability zero); a zero there is
    confirmed symbolically, so the answer is exact either way.
    """
    if not e.free_symbols:
        return bool(e.equals(0))
    rng = random.Random(1729)
    syms = sorted(e.free_symbols, key=str)
    for _ in range(3):
        point = {s: sp.Float(rng.uniform(0.3, 2.7) * (1 if s.is_positive or rng.random() < 0.5 else -1))
                 for s in syms}
        try:
            v = complex(e.evalf(30, subs=point))
        except (TypeError, ValueError):  # not a number there (zoo): not zero everywhere
            return False
        if abs(v) > 1e-20:
            return False
    return sp.simplify(e) == 0


def parse_expr(text, symbols: Mapping | None = None, where: str = "expression",
               functions: Mapping | None = None) -> sp.Expr:
    """Parse a number or expression of a robot file into SymPy, safely.

    Grammar: ``expr := term (('+'|'-') term)*``, ``term := factor (('*'|'/')
    factor)*``, ``factor := ('+'|'-') factor | atom ['**' digits]``, ``atom
    := number | 'pi' | name | name '(' expr ')' | '(' expr ')'``. Numbers are
    exact (:func:`parse_number`); names are looked up in ``symbols`` (an
    unknown one is an error, so no ``__import__``). With ``functions``
    (mechanism equations: :data:`FUNCTIONS`) those calls and powers up to
    :data:`MAX_POWER` are allowed. Degree, expanded size and constants are
    bounded as the expression is read (see the module docstring).

    Parameters
    ----------
    text : str, int or float
        The expression text, or a TOML number.
    symbols : mapping of str to sympy.Symbol, optional
        The names the expression may use (``pi`` is always known).
    where : str, optional
        Prefix of every error message: which file, row and key is read.
    functions : mapping of str to callable, optional
        The functions the expression may call; also allows powers.

    Returns
    -------
    sympy.Expr

    Raises
    ------
    RobotFileError
        For an unknown name, a call or power not allowed, bad syntax,
        division by zero, a number out of range, or text beyond the limits.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.io.grammar import FUNCTIONS, parse_expr
    >>> q = sp.Symbol("q")
    >>> parse_expr("-pi/2 + 0.5*q", {"q": q})
    q/2 - pi/2
    >>> parse_expr("cos(q)**2", {"q": q}, functions=FUNCTIONS)
    cos(q)**2
    >>> parse_expr("((q + 1)**8)**8", {"q": q}, "m.toml: equation 1", FUNCTIONS)
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: m.toml: equation 1: degree 64 is more than MAX_DEGREE = 16 (degrees add in products, multiply in nested powers) in '((q + 1)**8)**8'
    >>> parse_expr("__import__('os')")
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: expression: unexpected character "'" in expression "__import__('os')"
    """
    symbols = dict(symbols or {})
    if isinstance(text, (bool, int, float)):
        return parse_number(text, where)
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
    shown = show_text(text)
    pos = 0

    def peek():
        return toks[pos] if pos < len(toks) else (None, None)

    def take():
        nonlocal pos
        pos += 1
        return toks[pos - 1] if pos <= len(toks) else (None, None)

    def deep(depth):
        if depth > MAX_DEPTH:
            raise RobotFileError(f"{where}: expression nested deeper than {MAX_DEPTH}")

    def size(value, deg, terms):
        # each result is (expression, degree, expanded-term estimate); both checked as they grow
        if deg > MAX_DEGREE:
            raise RobotFileError(f"{where}: degree {deg} is more than MAX_DEGREE = {MAX_DEGREE} "
                                 f"(degrees add in products, multiply in nested powers) in {shown}")
        if deg and terms > MAX_TERMS:
            raise RobotFileError(f"{where}: expands to about {terms} terms, more than MAX_TERMS = {MAX_TERMS}, "
                                 f"in {shown}")
        if any(len(str(abs(r.p))) > MAX_CONSTANT_DIGITS or len(str(r.q)) > MAX_CONSTANT_DIGITS
               for r in value.atoms(sp.Rational)):
            raise RobotFileError(f"{where}: computes a constant of more than MAX_CONSTANT_DIGITS = "
                                 f"{MAX_CONSTANT_DIGITS} digits in {shown}")
        return value, deg, terms if deg else 1

    def expr(depth):
        deep(depth)
        value, deg, n = term(depth)
        while peek() in (("op", "+"), ("op", "-")):
            op = take()[1]
            rhs, d2, n2 = term(depth)
            value, deg, n = size(value + rhs if op == "+" else value - rhs, max(deg, d2), n + n2)
        return value, deg, n

    def term(depth):
        value, deg, n = factor(depth)
        while peek() in (("op", "*"), ("op", "/")):
            op = take()[1]
            rhs, d2, n2 = factor(depth)
            if op == "/" and (rhs == 0 or _identically_zero(rhs)):
                raise RobotFileError(f"{where}: division by zero in {shown}"
                                     + ("" if rhs == 0 else f" (the divisor {rhs} is zero for every value)"))
            value, deg, n = size(value * rhs if op == "*" else value / rhs, deg + d2, n * n2)
        return value, deg, n

    def factor(depth):
        deep(depth)
        if peek() in (("op", "+"), ("op", "-")):
            sign = take()[1]
            f, deg, n = factor(depth + 1)
            return (f if sign == "+" else -f), deg, n
        base, deg, n = atom(depth)
        if peek() == ("op", "**"):
            if not functions:
                raise RobotFileError(f"{where}: powers are not allowed here ({shown})")
            take()
            kind, val = take()
            if kind != "num" or not val.isdigit() or len(val) > 2 or int(val) > MAX_POWER:
                raise RobotFileError(f"{where}: a power must be a whole number up to {MAX_POWER}, in {shown}")
            p = int(val)
            return size(base ** p, deg * p, n ** p)
        return base, deg, n

    def atom(depth):
        kind, val = take()
        if kind == "num":
            return parse_number(val, where), 0, 1
        if kind == "name":
            if peek() == ("op", "("):
                if not functions or val not in functions:
                    raise RobotFileError(f"{where}: function calls are not allowed ({val}(...))")
                take()
                inner, deg, _ = expr(depth + 1)
                if take() != ("op", ")"):
                    raise RobotFileError(f"{where}: missing ')' in {shown}")
                value = functions[val](inner)
                if value.has(sp.I) or (val == "sqrt" and inner.is_extended_negative is True):
                    why = f"it is {value}" if value.has(sp.I) else f"{inner} is negative"
                    raise RobotFileError(f"{where}: {val}({inner}) is not real ({why}) in {shown}")
                return value, min(deg, 1), 1
            if val == "pi":
                return sp.pi, 1, 1
            if val not in symbols:
                raise RobotFileError(f"{where}: unknown name {show_text(val)} (declare joint variables under 'variables')")
            return symbols[val], 1, 1
        if (kind, val) == ("op", "("):
            inner = expr(depth + 1)
            if take() != ("op", ")"):
                raise RobotFileError(f"{where}: missing ')' in {shown}")
            return inner
        raise RobotFileError(f"{where}: unexpected {val!r} in {shown}" if val else f"{where}: incomplete {shown}")

    result = expr(0)[0]
    if pos != len(toks):
        raise RobotFileError(f"{where}: unexpected {toks[pos][1]!r} in {shown}")
    return result


# ---------------------------------------------------------------------------
# Expressions back to text
# ---------------------------------------------------------------------------

def expr_text(e) -> str:
    """Text of a robot-file expression (``+ - * /`` and ``pi``) that parses back to ``e``.

    A finite decimal is written as one (``0.4318``, not ``2159/5000``);
    anything else as SymPy prints it, once :func:`parse_expr` reads it back.

    Parameters
    ----------
    e : sympy.Expr

    Returns
    -------
    str

    Raises
    ------
    RobotFileError
        If ``e`` needs more than the robot-file grammar (a function, a power).

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.io.grammar import expr_text
    >>> expr_text(sp.Rational(2159, 5000))
    '0.4318'
    >>> expr_text(sp.Symbol("l_1") - sp.pi/2)
    'l_1 - pi/2'
    >>> expr_text(sp.cos(sp.Symbol("q")))
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: cannot write cos(q) in the robot-file grammar (only + - * / and pi)
    """
    if isinstance(e, sp.Rational) and not isinstance(e, sp.Integer):
        k = next((k for k in range(1, 2 * MAX_NUMBER_EXPONENT) if (10 ** k) % e.q == 0), None)
        if k is not None:  # a finite decimal: write it exactly as one (0.4318, not 2159/5000)
            s = str(abs(e.p) * 10 ** k // e.q).rjust(k + 1, "0")
            text = ("-" if e.p < 0 else "") + s[:-k] + "." + s[-k:]
            try:  # 1e-31 has a finite decimal that parse_number refuses (out of range)
                if len(s.strip("0")) <= MAX_NUMBER_DIGITS and parse_number(text) == e:
                    return text
            except RobotFileError:
                pass
    text = sp.sstr(e)
    try:  # what we write is what we read
        ok = parse_expr(text, {s.name: s for s in e.free_symbols}) == e
    except RobotFileError:
        ok = False
    if not ok:
        raise RobotFileError(f"cannot write {e} in the robot-file grammar (only + - * / and pi)")
    return text


def expr_text_any(e) -> str:
    """Text of an equation (:data:`FUNCTIONS` and powers allowed) that parses back to ``e``.

    Parameters
    ----------
    e : sympy.Expr
        An equation or twist-map entry.

    Returns
    -------
    str

    Raises
    ------
    RobotFileError
        If ``e`` needs more than the mechanism-file grammar.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.io.grammar import expr_text_any
    >>> a, q = sp.symbols("a q", real=True)
    >>> expr_text_any(a*sp.cos(q)**2 - 1)
    'a*cos(q)**2 - 1'
    >>> expr_text_any(sp.exp(q))
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: cannot write exp(q) in the mechanism-file grammar
    """
    text = sp.sstr(e)
    try:
        ok = parse_expr(text, {s.name: s for s in e.free_symbols}, functions=FUNCTIONS) == e
    except RobotFileError:
        ok = False
    if not ok:
        raise RobotFileError(f"cannot write {e} in the mechanism-file grammar")
    return text
