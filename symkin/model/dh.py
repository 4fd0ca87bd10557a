"""Denavit–Hartenberg rows: each row, checked, as a chain :class:`~symkin.model.joints.Link`.

Modified DH (Craig; the lecture's own) row i holds ``(α_{i-1}, a_{i-1}, d_i,
θ_i)``: ``A = RotX(α_{i-1}) TransX(a_{i-1})``, ``M = RotZ(θ_i) TransZ(d_i)``,
``B = I``. Standard DH row i holds ``(θ_i, d_i, a_i, α_i)``: ``A = I``,
``M = RotZ(θ_i) TransZ(d_i)``, ``B = TransX(a_i) RotX(α_i)``. The joint
variable is the one coordinate in θ (R) or d (P); a row with none is fixed.
:meth:`symkin.chain.SerialChain.from_dh` builds chains from them.
"""

from __future__ import annotations

from collections.abc import Mapping

import sympy as sp

from ..core.angles import angle_value, check_unit
from ..core.coordinates import Coordinate
from ..errors import DHError
from .joints import Fixed, Prismatic, Revolute, Step, transform
from ..spatial.rotations import rot_x, rot_z

__all__ = ["DH_KEYS", "dh_link", "dh_parameters"]

#: Keys a DH row may have (missing keys are 0).
DH_KEYS = ("alpha", "a", "d", "theta")
_ROW_EXTRA_KEYS = ("name", "joint")
_KEY_HINTS = {
    "r": "'r' is another name for the link length; use 'a'",
    "alpha_prev": "write the modified-DH α_{i-1} under 'alpha'",
    "a_prev": "write the modified-DH a_{i-1} under 'a'",
    "q": "put the joint variable inside 'theta' (R joint) or 'd' (P joint)",
    "offset": "write a joint offset inside theta, e.g. theta = q + pi/2",
    "type": "the joint kind key is 'joint' ('R', 'P' or 'fixed')",
}

# ---------------------------------------------------------------------------
# DH rows
# ---------------------------------------------------------------------------

def _row_value(row, key, i):
    v = row.get(key, 0)
    if isinstance(v, str):
        raise DHError(
            f"row {i}: {key} = {v!r} is a string; give a SymPy expression or number "
            "(robot files are read with symkin.io.robot_file, which parses strings safely)"
        )
    try:
        v = sp.sympify(v, strict=True)
    except (sp.SympifyError, TypeError) as exc:
        raise DHError(f"row {i}: {key} = {v!r} is not a number or expression ({exc})") from None
    if isinstance(v, sp.MatrixBase) or not isinstance(v, sp.Expr):
        raise DHError(f"row {i}: {key} must be a scalar expression, got {type(v).__name__}")
    if v.has(sp.I) or (v.is_number and v.is_real is False):
        raise DHError(f"row {i}: {key} = {v} is not real")
    return v


def _dh_angle(v, key, i, angles):
    """Row ``i``'s ``key`` (an angle) checked in radians or converted from degrees, as a :class:`DHError`."""
    return angle_value(v, f"row {i}: {key}", angles, fix='pass angles="degrees" to from_dh',
                       declared='angles="degrees" was given', error=DHError)


def dh_link(row, i: int, convention: str, angles: str = "radians") -> Step:
    """The :class:`~symkin.model.joints.Step` of DH row ``i`` (a mapping of :data:`DH_KEYS`, ``name``, ``joint``).

    Parameters
    ----------
    row : Mapping
        ``alpha``, ``a``, ``d``, ``theta`` (missing ones are 0; SymPy
        expressions or numbers, never strings), optionally ``name`` and
        ``joint`` (``'R'``, ``'P'`` or ``'fixed'``, checked against where
        the coordinate is).
    i : int
        The row's number, for messages.
    convention : {"modified", "standard"}
    angles : {"radians", "degrees"}
        The unit of the angle constants (``alpha``, the constant term of
        ``theta``): in radians one past 2π in magnitude is refused as
        degrees (:mod:`symkin.core.angles`); in degrees each is converted
        exactly (``90`` to ``pi/2``). Symbols are never scaled.

    Returns
    -------
    Link

    Raises
    ------
    DHError
        Naming the row and the problem: an unknown key (with a hint), a
        string, a non-real value, a coordinate in α or a, in both θ and d,
        or two in one row, a declared joint kind that disagrees; an angle
        constant past 2π in radians (it looks like degrees), ``pi`` or a
        constant past 360 in degrees.

    Examples
    --------
    >>> from symkin import coordinates
    >>> from symkin.model.dh import dh_link
    >>> (t1,) = coordinates("theta_1")
    >>> dh_link({"a": 1, "theta": t1}, 1, "modified").joint
    Revolute(angle=theta_1, axis=Matrix([
    [0],
    [0],
    [1]]))
    >>> dh_link({"r": 1}, 2, "modified")
    Traceback (most recent call last):
    ...
    symkin.DHError: row 2: unknown key 'r' ('r' is another name for the link length; use 'a')
    >>> dh_link({"alpha": 90, "theta": t1}, 1, "modified")
    Traceback (most recent call last):
    ...
    symkin.DHError: row 1: alpha = 90 looks like degrees (larger than 2*pi in magnitude); write pi/2 or pass angles="degrees" to from_dh
    >>> dh_link({"alpha": 90, "theta": t1}, 1, "modified", angles="degrees").pre[1, 2]
    -1

    References
    ----------
    Ghosal, lecture 19, eqs. 13–16 (the joint axis along ``ẑ_i``).
    """
    check_unit(angles, "angles", DHError)
    if not isinstance(row, Mapping):
        raise DHError(f"row {i} must be a mapping with keys {', '.join(DH_KEYS)}, got {type(row).__name__}: {row!r}")
    unknown = [k for k in row if k not in DH_KEYS + _ROW_EXTRA_KEYS]
    if unknown:
        k = unknown[0]
        hint = _KEY_HINTS.get(str(k).lower(), f"allowed keys are {', '.join(DH_KEYS + _ROW_EXTRA_KEYS)}")
        raise DHError(f"row {i}: unknown key {k!r} ({hint})")
    alpha, a, d, theta = (_row_value(row, k, i) for k in DH_KEYS)
    alpha, theta = (_dh_angle(v, key, i, angles) for key, v in (("alpha", alpha), ("theta", theta)))
    for key, v in (("alpha", alpha), ("a", a)):
        if v.atoms(Coordinate):
            raise DHError(f"row {i}: {key} = {v} contains a joint coordinate; only theta (R) or d (P) may")
    in_theta = [c for c in theta.atoms(Coordinate)]
    in_d = [c for c in d.atoms(Coordinate)]
    both = set(in_theta) & set(in_d)
    if both:
        raise DHError(f"row {i}: coordinate {sorted(both, key=str)[0]} appears in both theta and d")
    if in_theta and in_d:
        raise DHError(f"row {i}: both theta ({theta}) and d ({d}) contain coordinates; a joint has one variable")
    if len(in_theta) > 1 or len(in_d) > 1:
        raise DHError(f"row {i}: more than one joint coordinate in one row: {in_theta or in_d}")
    declared = row.get("joint")
    kind = "R" if in_theta else "P" if in_d else "fixed"
    if kind == "fixed" and declared is None:
        plain = sorted((x for x in theta.free_symbols if not isinstance(x, Coordinate)), key=str)
        if plain:
            raise DHError(
                f"row {i}: theta = {theta} holds the plain SymPy symbol {plain[0]}, not a joint coordinate, so this "
                f"row would be a fixed frame; make the joint variable with symkin.coordinates({str(plain[0])!r}), "
                "or add joint='fixed' if theta is a constant parameter")
    if declared is not None:
        norm = {"r": "R", "revolute": "R", "p": "P", "prismatic": "P", "fixed": "fixed"}.get(str(declared).lower())
        if norm is None:
            raise DHError(f"row {i}: joint = {declared!r}; expected 'R', 'P' or 'fixed'")
        if norm != kind:
            where = {"R": "theta", "P": "d", "fixed": "neither theta nor d"}[kind]
            raise DHError(f"row {i}: declared a {norm} joint but the coordinate is in {where}")
    if convention == "modified":
        A_rot = transform(rot_x(alpha), (a, 0, 0))
        post = sp.ImmutableMatrix.eye(4)
    else:
        A_rot = sp.ImmutableMatrix.eye(4)
        post = transform(rot_x(alpha), (a, 0, 0))
    if kind == "R":
        pre = sp.ImmutableMatrix(A_rot * transform(p=(0, 0, d)))
        joint = Revolute(theta)
    elif kind == "P":
        pre = sp.ImmutableMatrix(A_rot * transform(rot_z(theta)))
        joint = Prismatic(d)
    else:
        pre = sp.ImmutableMatrix(A_rot * transform(rot_z(theta), (0, 0, d)))
        joint = Fixed()
    name = row.get("name")
    if name is not None and not isinstance(name, str):
        raise DHError(f"row {i}: name must be a string, got {name!r}")
    return Step(joint, pre, post, name, (convention, alpha, a, d, theta))


def dh_parameters(steps, parameters, angles: str = "radians") -> dict:
    """The values of DH parameters, those used only in angles checked (radians) or converted (degrees).

    A parameter that appears in ``alpha`` or ``theta`` of a row but in no
    ``a`` or ``d`` is an angle: its value follows the rule of
    :func:`dh_link` (:mod:`symkin.core.angles`). One used both in an angle
    and a length is checked as an angle in radians and refused in degrees
    (its value has no one unit). Other values are kept as they are.

    Parameters
    ----------
    steps : sequence of Step
        Steps built by :func:`dh_link` (their ``dh`` tuples are read).
    parameters : mapping or None
        ``{symbol or name: value}``.
    angles : {"radians", "degrees"}

    Returns
    -------
    dict
        The same keys, angle values converted to radians in degrees.

    Raises
    ------
    DHError
        Naming the parameter, its value and the fix.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import coordinates
    >>> from symkin.model.dh import dh_link, dh_parameters
    >>> (q,), beta = coordinates("q"), sp.Symbol("beta", real=True)
    >>> steps = [dh_link({"alpha": beta, "theta": q}, 1, "modified")]
    >>> dh_parameters(steps, {beta: 90}, "degrees")
    {beta: pi/2}
    """
    check_unit(angles, "angles", DHError)
    if not parameters:
        return {} if parameters is None else parameters
    in_angles, in_lengths = set(), set()
    for step in steps:
        if step.dh is None:
            continue
        _, alpha, a, d, theta = step.dh
        in_angles |= {str(x) for x in alpha.free_symbols | theta.free_symbols}
        in_lengths |= {str(x) for x in a.free_symbols | d.free_symbols}
    out = {}
    for k, v in parameters.items():
        name = str(k)
        where = f"parameters[{name!r}]"
        if name in in_angles and name in in_lengths and angles == "degrees":
            raise DHError(f"{where} = {v}: {name!r} is used both in an angle and in a length, so its value has no "
                          'one unit; with angles="degrees" give them separate parameters')
        if name in in_angles:
            try:
                v = angle_value(v, where, angles, fix='pass angles="degrees" to from_dh',
                                declared='angles="degrees" was given', error=DHError)
            except DHError as exc:
                if name not in in_lengths:
                    raise
                raise DHError(f"{exc} ({name!r} is used both in an angle and in a length: "
                              "give them separate parameters if the length is meant)") from None
        out[k] = v
    return out
