r"""Robot files: DH tables in TOML, serial chains from URDF. Data, never code.

A robot file is parsed by a small grammar (:mod:`symkin.expressions`) --
numbers, ``pi``, names, ``+ - * /`` and parentheses -- into SymPy objects
built directly; no ``eval``, ``exec`` or ``sympify`` ever sees the file's
text. Files larger than :data:`MAX_FILE_BYTES`, expressions longer than
:data:`MAX_EXPR_CHARS` or nested deeper than :data:`MAX_DEPTH`, XML with a
DTD or entities, unknown keys, and chains that are not serial are refused
with a :class:`RobotFileError` that names the problem.

TOML layout::

    name = "planar-2r"
    convention = "modified"            # or "standard"
    variables = ["theta_1", "theta_2"] # joint coordinates (others are parameters)
    positive = ["l_1", "l_2"]          # parameters known to be > 0 (others real)

    [values]                           # published parameter values (optional)
    l_1 = 1
    l_2 = "1/2"

    [[rows]]                           # one per frame; keys alpha, a, d, theta, joint, name
    theta = "theta_1"
    [[rows]]
    a = "l_1"
    theta = "theta_2"
    [[rows]]
    a = "l_2"
    name = "Tool"

Examples
--------
>>> from symkin import robots
>>> from symkin.robotfile import to_toml, from_toml
>>> arm = robots.planar_3r()
>>> back = from_toml(to_toml(arm))
>>> back.links == arm.links and back.parameters == arm.parameters
True
"""

from __future__ import annotations

import os
import re
import xml.etree.ElementTree as ET

import sympy as sp

from .chain import Fixed, Link, Prismatic, Revolute, SerialChain, transform
from .coords import Coordinate
from .errors import DHError
from .expressions import (
    FUNCTIONS,  # noqa: F401  (re-exported)
    MAX_DEPTH,
    MAX_EXPR_CHARS,
    MAX_FILE_BYTES,
    MAX_POWER,  # noqa: F401  (re-exported)
    NAME_PATTERN,
    RobotFileError,
    expr_text,
    load_toml,
    name_list,
    parse_expr,
    read_text,
    tokenize,
)
from .rotation import rot_x, rot_y, rot_z

__all__ = ["RobotFileError", "parse_expr", "from_toml", "to_toml", "load", "from_urdf",
           "MAX_FILE_BYTES", "MAX_EXPR_CHARS", "MAX_DEPTH"]

# The grammar, its limits and RobotFileError live in symkin.expressions (shared with
# symkin.mechanismfile); they are imported here so ``symkin.robotfile.parse_expr``,
# ``RobotFileError``, ``FUNCTIONS``, ``MAX_POWER`` and the MAX_* limits keep working.

_TOP_KEYS = {"name", "convention", "variables", "positive", "values", "rows"}
_ROW_KEYS = {"alpha", "a", "d", "theta", "joint", "name"}


# ---------------------------------------------------------------------------
# TOML
# ---------------------------------------------------------------------------

def from_toml(source, name: str | None = None) -> SerialChain:
    """Read a chain from TOML text or a ``.toml`` path (see module docstring).

    Raises
    ------
    RobotFileError
        For unknown keys, bad expressions, undeclared names, size limits.
    """
    where = name or "robot file"
    data = load_toml(source, where, _TOP_KEYS)
    variables = name_list(data, "variables", where)
    positive = set(name_list(data, "positive", where))
    rows = data.get("rows")
    if not isinstance(rows, list) or not rows or not all(isinstance(r, dict) for r in rows):
        raise RobotFileError(f"{where}: needs a non-empty array of tables [[rows]]")
    symbols = {v: Coordinate(v) for v in variables}
    clash = positive & set(variables)
    if clash:
        raise RobotFileError(f"{where}: {sorted(clash)[0]!r} is declared both a variable and a parameter")
    values = data.get("values", {})
    if not isinstance(values, dict):
        raise RobotFileError(f"{where}: 'values' must be a table")
    # every other name used in rows or values is a real (or positive) parameter
    for r in rows:
        for k, v in r.items():
            if isinstance(v, str) and k in ("alpha", "a", "d", "theta"):
                try:
                    toks = tokenize(v) if len(v) <= MAX_EXPR_CHARS else []
                except RobotFileError:
                    toks = []  # parse_expr reports it below, with the row
                for kind, tok in toks:
                    if kind == "name" and tok != "pi" and tok not in symbols:
                        if not NAME_PATTERN.match(tok):
                            raise RobotFileError(f"{where}: {tok!r} is not a valid name")
                        symbols[tok] = sp.Symbol(tok, positive=True) if tok in positive else sp.Symbol(tok, real=True)
    for p in positive:
        symbols.setdefault(p, sp.Symbol(p, positive=True))
    out_rows = []
    for i, r in enumerate(rows, start=1):
        bad = sorted(set(r) - _ROW_KEYS)
        if bad:
            raise RobotFileError(f"{where}: row {i}: unknown key {bad[0]!r}; allowed keys are {', '.join(sorted(_ROW_KEYS))}")
        row = {}
        for k, v in r.items():
            if k in ("joint", "name"):
                if not isinstance(v, str):
                    raise RobotFileError(f"{where}: row {i}: {k} must be a string")
                row[k] = v
            else:
                row[k] = parse_expr(v, symbols, f"{where}: row {i}: {k}")
        out_rows.append(row)
    params = {}
    for k, v in values.items():
        if k not in symbols or isinstance(symbols[k], Coordinate):
            raise RobotFileError(f"{where}: value given for {k!r}, which is not a parameter of the rows")
        params[symbols[k]] = parse_expr(v, {}, f"{where}: values.{k}")
    convention = data.get("convention", "modified")
    try:
        return SerialChain.from_dh(out_rows, convention, name=str(data.get("name", name or "robot")), parameters=params)
    except DHError as exc:
        raise RobotFileError(f"{where}: {exc}") from None


def to_toml(chain: SerialChain) -> str:
    """Write a DH chain as TOML that :func:`from_toml` reads back identically.

    Raises
    ------
    RobotFileError
        For chains not built from DH rows (e.g. from URDF).
    """
    if any(link.dh is None for link in chain.links):
        raise RobotFileError("only chains built from DH rows can be written as TOML")
    conv = chain.links[0].dh[0]
    variables = [str(q) for q in chain.coordinates]
    params = set()
    for link in chain.links:
        for e in link.dh[1:]:
            params |= {s for s in sp.sympify(e).free_symbols if not isinstance(s, Coordinate)}
    positive = sorted(s.name for s in params if s.is_positive)
    lines = [f'name = "{chain.name}"', f'convention = "{conv}"',
             "variables = [" + ", ".join(f'"{v}"' for v in variables) + "]",
             "positive = [" + ", ".join(f'"{p}"' for p in positive) + "]", ""]
    if chain.parameters:
        lines.append("[values]")
        for k in sorted(chain.parameters, key=lambda s: s.name):
            lines.append(f'{k.name} = "{expr_text(sp.sympify(chain.parameters[k]))}"')
        lines.append("")
    for link in chain.links:
        _, alpha, a, d, theta = link.dh
        lines.append("[[rows]]")
        for key, val in (("alpha", alpha), ("a", a), ("d", d), ("theta", theta)):
            if val != 0:
                lines.append(f'{key} = "{expr_text(val)}"')
        lines.append(f'joint = "{link.kind}"')
        if link.name:
            lines.append(f'name = "{link.name}"')
        lines.append("")
    return "\n".join(lines)


# ---------------------------------------------------------------------------
# URDF
# ---------------------------------------------------------------------------

def _floats(text, n, where):
    parts = (text or "").split()
    if len(parts) != n:
        raise RobotFileError(f"{where}: expected {n} numbers, got {text!r}")
    out = []
    for p in parts:
        try:
            float(p)
        except ValueError:
            raise RobotFileError(f"{where}: {p!r} is not a number") from None
        out.append(sp.Rational(p))
    return out


def _snap(x, snap_pi: bool, tol: float):
    if not snap_pi:
        return x
    k = sp.Rational(round(float(x) / float(sp.pi) * 12), 12)
    if abs(float(x) - float(k * sp.pi)) < tol:
        return k * sp.pi
    return x


def from_urdf(source, snap_pi: bool = False, tol: float = 1e-6, tip: str | None = None) -> SerialChain:
    """Read a serial chain from URDF (text or a path).

    Revolute, continuous and prismatic joints become :class:`~symkin.chain.Revolute`
    / :class:`~symkin.chain.Prismatic` steps about their ``axis``, placed by
    ``origin xyz/rpy`` (``R = Rz(yaw) Ry(pitch) Rx(roll)``); fixed joints
    become fixed frames. Numbers are exact rationals of their decimal text;
    with ``snap_pi`` an angle within ``tol`` of a multiple of π/12 becomes
    that exact multiple (``1.5707963`` → ``π/2``). Joint variables are
    ``theta_i`` (R) and ``d_i`` (P), numbered along the chain.

    Raises
    ------
    RobotFileError
        For a DTD or entity declaration, malformed XML, a joint whose link
        is missing, a link with two parents (a loop) or two children (a
        tree: pass ``tip``), an unknown joint type.
    """
    text = read_text(source)
    if re.search(r"<!\s*(DOCTYPE|ENTITY)", text, re.IGNORECASE):
        raise RobotFileError("URDF with a DTD or entity declarations is refused (entity expansion)")
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise RobotFileError(f"URDF is not well-formed XML: {exc}") from None
    if root.tag != "robot":
        raise RobotFileError(f"URDF root element must be <robot>, not <{root.tag}>")
    links = {l.get("name") for l in root.findall("link")}
    joints = root.findall("joint")
    child_of, children = {}, {}
    for j in joints:
        jn = j.get("name", "?")
        p, c = j.find("parent"), j.find("child")
        if p is None or c is None:
            raise RobotFileError(f"joint {jn!r} needs <parent link=...> and <child link=...>")
        pl, cl = p.get("link"), c.get("link")
        for l in (pl, cl):
            if l not in links:
                raise RobotFileError(f"joint {jn!r} refers to link {l!r}, which is not defined")
        if cl in child_of:
            raise RobotFileError(f"link {cl!r} is the child of two joints ({child_of[cl].get('name')!r}, {jn!r}): "
                                 "a closed loop is not a serial chain")
        child_of[cl] = j
        children.setdefault(pl, []).append(j)
    roots = [l for l in links if l not in child_of]
    if len(roots) != 1:
        raise RobotFileError(f"URDF must have exactly one root link, found {len(roots)}"
                             + (" (the joints form a loop)" if not roots else ""))
    order, link, seen = [], roots[0], {roots[0]}
    while children.get(link):
        kids = children[link]
        if len(kids) > 1:
            if tip is None:
                raise RobotFileError(f"link {link!r} has {len(kids)} child joints; pass tip= to choose a branch")
            kids = [k for k in kids if _leads_to(k, tip, children)]
            if len(kids) != 1:
                raise RobotFileError(f"tip {tip!r} is not below link {link!r}")
        j = kids[0]
        order.append(j)
        link = j.find("child").get("link")
        if link in seen:
            raise RobotFileError("the joints form a loop")
        seen.add(link)
        if tip is not None and link == tip:
            break
    steps, n_r, n_p = [], 0, 0
    for idx, j in enumerate(order, start=1):
        jn = j.get("name", f"joint {idx}")
        kind = j.get("type")
        o = j.find("origin")
        xyz = _floats(o.get("xyz", "0 0 0") if o is not None else "0 0 0", 3, f"joint {jn!r} origin xyz")
        rpy = _floats(o.get("rpy", "0 0 0") if o is not None else "0 0 0", 3, f"joint {jn!r} origin rpy")
        rpy = [_snap(x, snap_pi, tol) for x in rpy]
        R = rot_z(rpy[2]) * rot_y(rpy[1]) * rot_x(rpy[0])
        # cos/sin of an angle that is not a known multiple of pi is a float:
        # cos(15707963/10000000) kept symbolic would swamp every expression
        R = R.applyfunc(_trig_constant)
        pre = transform(R, xyz)
        a = j.find("axis")
        axis = _floats(a.get("xyz") if a is not None else "1 0 0", 3, f"joint {jn!r} axis")
        if kind in ("revolute", "continuous"):
            n_r += 1
            joint = Revolute(Coordinate(f"theta_{idx}"), axis)
        elif kind == "prismatic":
            n_p += 1
            joint = Prismatic(Coordinate(f"d_{idx}"), axis)
        elif kind == "fixed":
            joint = Fixed()
        else:
            raise RobotFileError(f"joint {jn!r} has type {kind!r}; supported: revolute, continuous, prismatic, fixed")
        name = j.find("child").get("link")
        steps.append(Link(joint, pre, sp.ImmutableMatrix.eye(4), name if name and name.isalnum() else None))
    if not steps:
        raise RobotFileError("URDF has no joints")
    return SerialChain(tuple(steps), root.get("name", "urdf-robot"))


#: Below this, a sine or cosine of a file's angle is taken as exactly 0 or ±1
#: (1.5707963267948966 has cos = 6e-17: rounding, not geometry).
ROUND_TO_EXACT = 1e-15


def _trig_constant(e):
    if not (e.is_number and e.has(sp.sin, sp.cos)):
        return e
    v = float(e)
    for exact in (0, 1, -1):
        if abs(v - exact) < ROUND_TO_EXACT:
            return sp.Integer(exact)
    return sp.Float(v, 17)


def _leads_to(joint, tip, children):
    stack = [joint.find("child").get("link")]
    while stack:
        l = stack.pop()
        if l == tip:
            return True
        stack.extend(k.find("child").get("link") for k in children.get(l, []))
    return False


def load(path) -> SerialChain:
    """Load a robot file by extension: ``.toml`` (a serial DH chain, or a
    closed-loop mechanism when it says ``kind = "closed-loop"``) or ``.urdf``.

    Raises
    ------
    RobotFileError
        For another extension or a bad file; ``OSError`` if it cannot be read.
    """
    p = os.fspath(path)
    if not os.path.exists(p):
        raise OSError(f"no such robot file: {p!r}")
    ext = os.path.splitext(p)[1].lower()
    if ext == ".toml":
        text = read_text(p)
        if re.search(r'^\s*kind\s*=\s*"closed-loop"', text, re.MULTILINE):
            from .mechanismfile import from_toml as mechanism_from_toml
            return mechanism_from_toml(text, name=os.path.basename(p))
        return from_toml(text, name=os.path.basename(p))
    if ext in (".urdf", ".xml"):
        return from_urdf(os.fspath(p))
    raise RobotFileError(f"{p}: unknown robot file type {ext!r}; expected .toml or .urdf")
