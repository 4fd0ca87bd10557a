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

Equations use the grammar of :func:`symkin.expressions.parse_expr` plus
``sin``, ``cos``, ``sqrt`` and whole-number powers; nothing is evaluated.

Examples
--------
>>> from symkin.parallel import four_bar
>>> from symkin.mechanismfile import from_toml, to_toml
>>> m = four_bar()
>>> back = from_toml(to_toml(m))
>>> back.equations == m.equations and back.parameters == m.parameters
True
"""

from __future__ import annotations

import re

import sympy as sp

from .coords import Coordinate
from .expressions import (
    FUNCTIONS,
    NAME_PATTERN,
    RobotFileError,
    expr_text,
    expr_text_any,
    load_toml,
    name_list,
    parse_expr,
)

__all__ = ["from_toml", "to_toml"]

_KEYS = {"kind", "name", "actuated", "passive", "output", "positive", "equations", "values", "readings", "twist"}


def from_toml(source, name: str | None = None):
    """Read a :class:`symkin.parallel.ClosedLoop` from TOML text or a path.

    Raises
    ------
    RobotFileError
        For unknown keys, undeclared names, bad expressions; errors of the
        mechanism itself (wrong number of equations, a variable in two
        roles) come as :class:`symkin.parallel.MechanismError`.
    """
    from .parallel import ClosedLoop

    where = name or "mechanism file"
    data = load_toml(source, where, _KEYS)
    if data.get("kind") != "closed-loop":
        raise RobotFileError(f"{where}: kind must be \"closed-loop\"")
    roles = {r: name_list(data, r, where) for r in ("actuated", "passive", "output")}
    positive = set(name_list(data, "positive", where))
    coords = {}
    for r, names in roles.items():
        for n in names:
            coords[n] = Coordinate(n)
    symbols = dict(coords)
    eqs = data.get("equations")
    if not isinstance(eqs, list) or not eqs or not all(isinstance(e, str) for e in eqs):
        raise RobotFileError(f"{where}: 'equations' must be a non-empty list of strings")
    values = data.get("values", {})
    if not isinstance(values, dict):
        raise RobotFileError(f"{where}: 'values' must be a table")
    names_used = set(positive) | set(values)
    for e in eqs:
        names_used |= set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", e))
    for n in names_used - set(coords) - set(FUNCTIONS) - {"pi"}:
        if NAME_PATTERN.match(n):
            symbols[n] = sp.Symbol(n, positive=True) if n in positive else sp.Symbol(n, real=True)
    equations = [parse_expr(e, symbols, f"{where}: equation {i}", functions=FUNCTIONS)
                 for i, e in enumerate(eqs, start=1)]
    params = {}
    for k, v in values.items():
        if k not in symbols or k in coords:
            raise RobotFileError(f"{where}: value given for {k!r}, which is not a parameter")
        params[symbols[k]] = parse_expr(v, {}, f"{where}: values.{k}")
    readings = data.get("readings", {})
    if not isinstance(readings, dict) or not all(isinstance(v, str) for v in readings.values()):
        raise RobotFileError(f"{where}: 'readings' must be a table of strings")
    twist = data.get("twist")
    if twist is not None:
        if (not isinstance(twist, list) or not twist or not all(isinstance(r, list) for r in twist)
                or len({len(r) for r in twist}) != 1):
            raise RobotFileError(f"{where}: 'twist' must be a list of equal-length rows of expressions")
        twist = sp.ImmutableMatrix([[parse_expr(e, symbols, f"{where}: twist[{i}][{j}]", functions=FUNCTIONS)
                                     for j, e in enumerate(r)] for i, r in enumerate(twist)])
    return ClosedLoop(sp.ImmutableMatrix(equations), tuple(coords[n] for n in roles["actuated"]),
                      tuple(coords[n] for n in roles["passive"]), tuple(coords[n] for n in roles["output"]),
                      str(data.get("name", name or "mechanism")), params, dict(readings), twist)


def to_toml(mech) -> str:
    """Write a closed-loop mechanism as TOML that :func:`from_toml` reads back.

    A spatial platform's twist Jacobian (``∂F/∂t`` with ``t = [v; ω]``) is
    written as the ``twist`` rows.

    Raises
    ------
    RobotFileError
        For an expression outside the grammar.
    """
    def names(vs):
        return "[" + ", ".join(f'"{v}"' for v in vs) + "]"

    params = sorted({s for s in mech.equations.free_symbols if not isinstance(s, Coordinate)}, key=lambda s: s.name)
    lines = ['kind = "closed-loop"', f'name = "{mech.name}"', f"actuated = {names(mech.actuated)}",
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
            lines.append(f'{k} = "{v.replace(chr(34), chr(39))}"')
    return "\n".join(lines) + "\n"
