"""Closed-loop mechanisms in TOML: loop-closure equations as data.

Layout::

    kind = "closed-loop"
    name = "four-bar"
    actuated = ["theta"]
    passive = ["phi"]
    output = ["psi"]
    positive = ["a", "b", "c", "d"]      # parameters known to be > 0 (others real)
    equations = ["a*cos(theta) + b*cos(phi) - c*cos(psi) - d",
                 "a*sin(theta) + b*sin(phi) - c*sin(psi)"]

    [values]                             # parameter values (optional)
    a = 1

    [readings]                           # geometric reading of singularity types (optional)
    II = "coupler and rocker collinear"

A spatial platform adds ``twist = [[...], ...]``: the rows of ``∂F/∂t``
with respect to its twist ``t = [v; ω]``.

Equations use the grammar of :func:`symkin.io.grammar.parse_expr` plus
``sin``, ``cos``, ``sqrt`` and whole-number powers; nothing is evaluated.

Examples
--------
>>> from symkin.parallel import four_bar
>>> from symkin.io.mechanism_file import from_toml, to_toml
>>> m = four_bar()
>>> back = from_toml(to_toml(m))
>>> back.equations == m.equations and back.parameters == m.parameters
True
"""

from __future__ import annotations

import difflib
import re

import sympy as sp

from ..core.coordinates import Coordinate
from ..errors import MechanismError
from .grammar import (FUNCTIONS, MAX_ROWS, RobotFileError, check_label, check_name, expr_text, expr_text_any, parse_expr, show_text, tokenize)
from .safe_text import load_toml, name_list, toml_string

__all__ = ["from_toml", "to_toml"]

_KEYS = {"kind", "name", "actuated", "passive", "output", "positive", "equations", "values", "readings", "twist"}


def _names_in(text) -> list[str]:
    """The names an equation uses, other than calls and ``pi`` (``[]`` for text the parser refuses)."""
    try:
        toks = tokenize(text) if isinstance(text, str) else []
    except RobotFileError:
        return []
    return [t for i, (k, t) in enumerate(toks) if k == "name" and t != "pi" and toks[i + 1:i + 2] != [("op", "(")]]


def from_toml(source, name: str | None = None):
    """Read a :class:`symkin.parallel.ClosedLoop` from TOML text or a path.

    Names in the equations that are not declared variables are real
    parameters (positive if listed under ``positive``); every name must pass
    :func:`symkin.io.grammar.check_name`. A variable that appears in no
    equation while an undeclared name resembles it is reported as a typo.

    Parameters
    ----------
    source : str, os.PathLike or bytes
        TOML text or a path (see the module docstring for the layout).
    name : str, optional
        The file's name, used in error messages.

    Returns
    -------
    symkin.parallel.ClosedLoop
        The mechanism.

    Raises
    ------
    RobotFileError
        For unknown keys, invalid, reserved or duplicate names, bad or too
        large expressions, out-of-range numbers, more than
        :data:`~symkin.io.grammar.MAX_ROWS` equations; errors of the
        mechanism itself (wrong number of equations, a variable in two
        roles) come as :class:`symkin.parallel.MechanismError`.

    Examples
    --------
    >>> from symkin.io.mechanism_file import from_toml
    >>> m = from_toml('''kind = "closed-loop"
    ... actuated = ["theta"]
    ... output = ["x"]
    ... positive = ["l"]
    ... equations = ["x - l*cos(theta)"]''')
    >>> m.equations[0], m.dof
    (x - l*cos(theta), 1)
    >>> from_toml('''kind = "closed-loop"
    ... actuated = ["theta"]
    ... output = ["x"]
    ... equations = ["x - cos(thetta)"]''', "slider.toml")
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: slider.toml: equation 1: 'thetta' is not a variable; did you mean 'theta'? (actuated variable 'theta' appears in no equation)
    """
    from ..parallel import ClosedLoop

    where = name or "mechanism file"
    data = load_toml(source, where, _KEYS)
    if data.get("kind") != "closed-loop":
        raise RobotFileError(f"{where}: kind must be \"closed-loop\"")
    title = data.get("name", name or "mechanism")
    if not isinstance(title, str):
        raise RobotFileError(f"{where}: 'name' must be a string")
    check_label(title, f"{where}: name")
    roles = {r: name_list(data, r, where) for r in ("actuated", "passive", "output")}
    positive = set(name_list(data, "positive", where))
    coords = {n: Coordinate(n) for names in roles.values() for n in names}
    both = sorted(positive & set(coords))
    if both:
        raise RobotFileError(f"{where}: {both[0]!r} is declared both a variable and a parameter")
    eqs = data.get("equations")
    if not isinstance(eqs, list) or not eqs or not all(isinstance(e, str) for e in eqs):
        raise RobotFileError(f"{where}: 'equations' must be a non-empty list of strings")
    if len(eqs) > MAX_ROWS:
        raise RobotFileError(f"{where}: {len(eqs)} equations, more than MAX_ROWS = {MAX_ROWS}")
    values = data.get("values", {})
    if not isinstance(values, dict):
        raise RobotFileError(f"{where}: 'values' must be a table")
    for k in values:
        check_name(k, f"{where}: values")
    symbols = dict(coords)
    used = {}
    for i, e in enumerate(eqs, start=1):
        for n in _names_in(e):
            used.setdefault(n, i)
            if n not in coords:
                check_name(n, f"{where}: equation {i}")
                symbols.setdefault(n, sp.Symbol(n, positive=True) if n in positive else sp.Symbol(n, real=True))
    for p in positive | set(values):
        symbols.setdefault(p, sp.Symbol(p, positive=True) if p in positive else sp.Symbol(p, real=True))
    for role, names in roles.items():
        for c in (n for n in names if n not in used):
            near = difflib.get_close_matches(c, [n for n in used if n not in coords], n=1)
            if near:
                raise RobotFileError(f"{where}: equation {used[near[0]]}: {show_text(near[0])} is not a variable; "
                                     f"did you mean {c!r}? ({role} variable {c!r} appears in no equation)")
    equations = [parse_expr(e, symbols, f"{where}: equation {i}", functions=FUNCTIONS)
                 for i, e in enumerate(eqs, start=1)]
    params = {}
    for k, v in values.items():
        if k in coords:
            raise RobotFileError(f"{where}: value given for {k!r}, which is not a parameter")
        params[symbols[k]] = parse_expr(v, {}, f"{where}: values.{k}")
    readings = data.get("readings", {})
    if not isinstance(readings, dict) or not all(isinstance(v, str) for v in readings.values()):
        raise RobotFileError(f"{where}: 'readings' must be a table of strings")
    twist = data.get("twist")
    if twist is not None:
        if (not isinstance(twist, list) or not twist or not all(isinstance(r, list) for r in twist)
                or len({len(r) for r in twist}) != 1 or len(twist) > MAX_ROWS or len(twist[0]) > 6):
            raise RobotFileError(f"{where}: 'twist' must be a list of equal-length rows of at most 6 expressions")
        twist = sp.ImmutableMatrix([[parse_expr(e, symbols, f"{where}: twist[{i}][{j}]", functions=FUNCTIONS)
                                     for j, e in enumerate(r)] for i, r in enumerate(twist)])
    try:
        return ClosedLoop(sp.ImmutableMatrix(equations), tuple(coords[n] for n in roles["actuated"]),
                          tuple(coords[n] for n in roles["passive"]), tuple(coords[n] for n in roles["output"]),
                          title, params, dict(readings), twist)
    except MechanismError as exc:
        raise MechanismError(f"{where}: {exc}") from None


def to_toml(mech) -> str:
    """Write a closed-loop mechanism as TOML that :func:`from_toml` reads back.

    A spatial platform's twist Jacobian (``∂F/∂t`` with ``t = [v; ω]``) is
    written as the ``twist`` rows; the name and readings are escaped TOML
    strings.

    Parameters
    ----------
    mech : symkin.parallel.ClosedLoop

    Returns
    -------
    str
        The TOML text.

    Raises
    ------
    RobotFileError
        For an expression outside the grammar.

    Examples
    --------
    >>> from symkin.parallel import four_bar
    >>> from symkin.io.mechanism_file import to_toml
    >>> print(to_toml(four_bar()).splitlines()[6])
    equations = [
    """
    def names(vs):
        return "[" + ", ".join(f'"{v}"' for v in vs) + "]"

    params = sorted({s for s in mech.equations.free_symbols if not isinstance(s, Coordinate)}, key=lambda s: s.name)
    lines = ['kind = "closed-loop"', f"name = {toml_string(mech.name)}", f"actuated = {names(mech.actuated)}",
             f"passive = {names(mech.passive)}", f"output = {names(mech.output)}",
             f"positive = {names(s.name for s in params if s.is_positive)}", "equations = ["]
    for e in mech.equations:
        lines.append(f'    "{expr_text_any(e)}",')
    lines.append("]")
    if getattr(mech, "twist", None) is not None:
        lines.append("twist = [")
        for i in range(mech.twist.rows):
            lines.append("    [" + ", ".join(f'"{expr_text_any(e)}"' for e in mech.twist.row(i)) + "],")
        lines.append("]")
    if mech.parameters:
        lines += ["", "[values]"]
        for k in sorted(mech.parameters, key=lambda s: s.name):
            v = sp.sympify(mech.parameters[k])
            # a float is written as its shortest repr and read back as that exact decimal
            lines.append(f'{k.name} = "{repr(float(v)) if v.is_Float else expr_text(v)}"')
    if getattr(mech, "readings", None):
        lines += ["", "[readings]"]
        for k, v in mech.readings.items():
            lines.append(f"{k if re.fullmatch(r'[A-Za-z0-9_-]+', k) else toml_string(k)} = {toml_string(v)}")
    return "\n".join(lines) + "\n"
