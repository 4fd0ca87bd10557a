"""Rotation matrices: elementary, axis–angle, the twelve Euler sequences.

Conventions
-----------
* ``{}^A_B[R]`` maps components in {B} to components in {A}:
  ``{}^A p = {}^A_B[R] {}^B p``. Its columns are the axes of {B} described
  in {A}. (SymPy's ``ReferenceFrame.dcm`` is the transpose of this.)
* Elementary rotations are right-handed: a positive angle turns
  counter-clockwise when seen from the tip of the axis.
* Euler angles ``(a1, a2, a3)`` for the sequence ``"ZYZ"`` are, *intrinsic*
  (moving axes, the default): ``R = Rz(a1) Ry(a2) Rz(a3)`` -- the lecture's
  Z-Y-Z of eq. 5; *extrinsic* (fixed axes): ``R = Rz(a3) Ry(a2) Rz(a1)``,
  the first rotation about the fixed Z axis applied first.

All results are ``sympy.ImmutableMatrix``.

Angles are radians; every function here takes ``unit="degrees"`` to convert
numbers exactly (``90`` to ``pi/2``), and in radians a numeric angle past
2π in magnitude is refused as degrees -- ``euler("ZYZ", (90, 0, 0))`` would
otherwise build ``cos(90)`` (the rule of :mod:`symkin.core.angles`; 6.2832,
a rounded 2π, is radians; symbols are never touched). The keyword is
``unit``, not ``angles`` as in :meth:`~symkin.model.chain_model.ChainModel.from_dh`,
because ``angles`` already names :func:`euler`'s three values.

References
----------
Ghosal, *Velocity and Static Analysis of Manipulators*, eq. 5 (Z-Y-Z Euler
angles) and the R-joint slide (``R(k, θ) = exp([k] θ)``).

Examples
--------
>>> from symkin import rot_z, euler, coordinates
>>> a, b, g = coordinates("alpha beta gamma")
>>> euler("ZYZ", (a, b, g))[2, 2]
cos(beta)
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import sympy as sp

from ..core.angles import angle_value, check_unit
from ..errors import AxisError, NotARotationError, NotSkewSymmetricError, ShapeError, UnknownSequenceError
from ..lazy import public

__all__ = [
    "as_vector3",
    "ELEMENTARY",
    "rot_x",
    "rot_y",
    "rot_z",
    "rot_axis",
    "rot",
    "skew",
    "vee",
    "euler",
    "EULER_SEQUENCES",
    "PROPER_EULER",
    "TAIT_BRYAN",
    "euler_factors",
    "parse_sequence",
    "is_rotation",
    "check_rotation",
    "is_skew_symmetric",
    "as_matrix",
]

#: The six proper Euler sequences (first and last axis equal).
PROPER_EULER = ("ZYZ", "ZXZ", "YXY", "YZY", "XYX", "XZX")
#: The six Tait–Bryan sequences (three different axes).
TAIT_BRYAN = ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX")
#: All twelve valid Euler sequences.
EULER_SEQUENCES = PROPER_EULER + TAIT_BRYAN

#: Tolerance for numeric orthonormality checks (||R Rᵀ - I||_max and |det R - 1|).
ROTATION_TOL = 1e-9

_AXES = {"X": 0, "Y": 1, "Z": 2}


def as_matrix(M, shape: tuple[int, int] | None = None, what: str = "matrix") -> sp.ImmutableMatrix:
    """Convert to an ``ImmutableMatrix``, checking the shape.

    Raises
    ------
    ShapeError
        If ``M`` is not two-dimensional or does not have ``shape``.

    Examples
    --------
    >>> from symkin.spatial.rotations import as_matrix
    >>> as_matrix([[1, 0], [0, 1]], (2, 2)).shape
    (2, 2)
    """
    try:
        if isinstance(M, np.ndarray):
            M = M.tolist()
        out = sp.ImmutableMatrix(M)
    except (TypeError, ValueError, sp.SympifyError) as exc:
        raise ShapeError(f"{what} could not be read as a matrix: {exc}") from None
    if shape is not None and out.shape != shape:
        raise ShapeError(f"{what} must be {shape[0]}×{shape[1]}, got shape {out.shape[0]}×{out.shape[1]}")
    return out


def as_vector3(v, what: str = "vector") -> sp.ImmutableMatrix:
    """A 3-vector (list, tuple, row or column Matrix, numpy array) as a 3 × 1 ImmutableMatrix.

    Raises
    ------
    ShapeError
        Naming ``what``, when ``v`` is not three components.

    Examples
    --------
    >>> from symkin.spatial.rotations import as_vector3
    >>> as_vector3((1, 2, 3)).shape
    (3, 1)
    """
    if isinstance(v, str) or (isinstance(v, (list, tuple)) and any(isinstance(x, str) for x in v)):
        raise ShapeError(f"{what} contains a string; give numbers or SymPy expressions (strings are never evaluated)")
    try:
        if isinstance(v, np.ndarray):
            v = v.tolist()
        m = sp.ImmutableMatrix(v)
    except (TypeError, ValueError, sp.SympifyError) as exc:
        raise ShapeError(f"{what} could not be read as a 3-vector: {exc}") from None
    if m.shape == (1, 3):
        m = m.T
    if m.shape != (3, 1):
        raise ShapeError(f"{what} must have 3 components, got shape {m.shape}")
    return m


def _angle(angle, where: str, unit: str):
    """``angle`` checked (radians) or converted exactly (degrees) by the rule of :mod:`symkin.core.angles`."""
    return angle_value(angle, where, check_unit(unit, "unit"), fix='pass unit="degrees"',
                       declared='unit="degrees" was given')


def rot_x(angle, unit: str = "radians") -> sp.ImmutableMatrix:
    """Right-handed rotation about the X axis.

    Parameters
    ----------
    angle : number or expression
    unit : {"radians", "degrees"}
        In radians a numeric angle (or the constant term of an expression)
        past 2π in magnitude is refused as degrees; in degrees it is
        converted exactly (``90`` to ``pi/2``). See :mod:`symkin.core.angles`.

    Raises
    ------
    InputError
        For a number past 2π in radians (it looks like degrees).

    Examples
    --------
    >>> from sympy import Symbol
    >>> from symkin import rot_x
    >>> rot_x(Symbol("t"))
    Matrix([
    [1,      0,       0],
    [0, cos(t), -sin(t)],
    [0, sin(t),  cos(t)]])
    """
    angle = _angle(angle, "rot_x: angle", unit)
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.ImmutableMatrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(angle, unit: str = "radians") -> sp.ImmutableMatrix:
    """Right-handed rotation about the Y axis.

    Parameters
    ----------
    angle : number or expression
    unit : {"radians", "degrees"}
        In radians a numeric angle (or the constant term of an expression)
        past 2π in magnitude is refused as degrees; in degrees it is
        converted exactly (``90`` to ``pi/2``). See :mod:`symkin.core.angles`.

    Raises
    ------
    InputError
        For a number past 2π in radians (it looks like degrees).

    Examples
    --------
    >>> from sympy import Symbol
    >>> from symkin import rot_y
    >>> rot_y(Symbol("t"))
    Matrix([
    [ cos(t), 0, sin(t)],
    [      0, 1,      0],
    [-sin(t), 0, cos(t)]])
    """
    angle = _angle(angle, "rot_y: angle", unit)
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.ImmutableMatrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(angle, unit: str = "radians") -> sp.ImmutableMatrix:
    """Right-handed rotation about the Z axis.

    Parameters
    ----------
    angle : number or expression
    unit : {"radians", "degrees"}
        In radians a numeric angle (or the constant term of an expression)
        past 2π in magnitude is refused as degrees; in degrees it is
        converted exactly (``90`` to ``pi/2``). See :mod:`symkin.core.angles`.

    Raises
    ------
    InputError
        For a number past 2π in radians (it looks like degrees).

    Examples
    --------
    >>> from sympy import pi
    >>> from symkin import rot_z
    >>> rot_z(pi / 2)
    Matrix([
    [0, -1, 0],
    [1,  0, 0],
    [0,  0, 1]])
    """
    angle = _angle(angle, "rot_z: angle", unit)
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.ImmutableMatrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


ELEMENTARY = {"X": rot_x, "Y": rot_y, "Z": rot_z}


def rot_axis(name: str, angle, unit: str = "radians") -> sp.ImmutableMatrix:
    """Elementary rotation about a named axis ``"X"``, ``"Y"`` or ``"Z"``.

    ``unit`` is as in :func:`rot_x`.

    Examples
    --------
    >>> from symkin.spatial.rotations import rot_axis, rot_y
    >>> rot_axis("y", 1) == rot_y(1)
    True
    """
    try:
        rotate = ELEMENTARY[name.upper()]
    except (KeyError, AttributeError):
        raise AxisError(f"unknown axis {name!r}: expected 'X', 'Y' or 'Z'") from None
    return rotate(angle, unit)


def skew(v) -> sp.ImmutableMatrix:
    """The skew-symmetric matrix ``[v]`` with ``[v] p = v × p`` (lecture eq. 3).

    Examples
    --------
    >>> from symkin import skew
    >>> skew([1, 2, 3])
    Matrix([
    [ 0, -3,  2],
    [ 3,  0, -1],
    [-2,  1,  0]])
    """
    x, y, z = as_vector3(v, "skew() argument")
    return sp.ImmutableMatrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])


def is_skew_symmetric(S) -> bool:
    """Whether ``S + Sᵀ`` is zero (exactly, or within tolerance if numeric).

    Examples
    --------
    >>> from symkin.spatial.rotations import is_skew_symmetric
    >>> is_skew_symmetric([[0, -1, 0], [1, 0, 0], [0, 0, 0]])
    True
    """
    S = as_matrix(S)
    if S.rows != S.cols:
        return False
    for i in range(S.rows):
        for j in range(i, S.cols):
            d = sp.expand(S[i, j] + S[j, i])
            if d.is_number:
                if abs(complex(d)) > ROTATION_TOL:
                    return False
            elif d.is_zero is False:
                return False
            elif d != 0 and not d.equals(0):
                return False
    return True


def vee(S, check: bool = True) -> sp.ImmutableMatrix:
    """The 3-vector of a skew-symmetric matrix, the inverse of :func:`skew`.

    Reads ``(S[2,1], S[0,2], S[1,0])`` as in the lecture's eq. 3.

    Parameters
    ----------
    S : 3×3 matrix
    check : bool
        Verify skew-symmetry first (numeric entries within tolerance,
        symbolic ones when SymPy can decide).

    Raises
    ------
    ShapeError, NotSkewSymmetricError

    Examples
    --------
    >>> from symkin import vee, skew
    >>> vee(skew([1, 2, 3])).T
    Matrix([[1, 2, 3]])
    """
    S = as_matrix(S, (3, 3), "vee() argument")
    if check:
        for (i, j) in ((0, 1), (0, 2), (1, 2)):
            d = sp.expand(S[i, j] + S[j, i])
            bad = (d.is_number and abs(complex(d)) > ROTATION_TOL) or (not d.is_number and d.is_zero is False)
            if bad:
                raise NotSkewSymmetricError(
                    f"matrix is not skew-symmetric: S[{i},{j}] + S[{j},{i}] = {d} ≠ 0"
                )
        for i in range(3):
            d = S[i, i]
            if (d.is_number and abs(complex(d)) > ROTATION_TOL) or (not d.is_number and d.is_zero is False):
                raise NotSkewSymmetricError(f"matrix is not skew-symmetric: diagonal S[{i},{i}] = {d} ≠ 0")
    return sp.ImmutableMatrix([S[2, 1], S[0, 2], S[1, 0]])


def rot(axis, angle, unit: str = "radians") -> sp.ImmutableMatrix:
    """Rotation by ``angle`` about a unit ``axis`` (Rodrigues' formula).

    ``R(k, θ) = exp([k] θ) = I + sin θ [k] + (1 - cos θ) [k]²``.

    Parameters
    ----------
    axis : 3-vector or ``"X"``/``"Y"``/``"Z"``
        A numeric axis is normalised exactly (``(1, 1, 0)`` becomes
        ``(1/√2, 1/√2, 0)``); a symbolic axis is taken to be of unit length
        already -- that is the caller's promise, it cannot be checked.
    angle : expression
    unit : {"radians", "degrees"}
        As in :func:`rot_x`: a number past 2π in radians is refused as
        degrees; ``"degrees"`` converts exactly.

    Raises
    ------
    AxisError
        For a zero-length numeric axis or an unknown axis name.
    InputError
        For an angle that looks like degrees in radians.

    References
    ----------
    Ghosal, lecture 19, R-joint slide: ``{}^{i-1}_i[R(k, θ_i)] = e^{[k] θ_i}``.

    Examples
    --------
    >>> from sympy import Symbol
    >>> from symkin import rot, rot_z
    >>> t = Symbol("t")
    >>> rot((0, 0, 2), t) == rot_z(t)
    True
    """
    if isinstance(axis, str):
        return rot_axis(axis, angle, unit)
    angle = _angle(angle, "rot: angle", unit)
    k = as_vector3(axis, "rotation axis")
    if all(e.is_number for e in k):
        n2 = sum((e**2 for e in k), sp.S.Zero)
        if abs(complex(n2)) < ROTATION_TOL**2:
            raise AxisError(f"rotation axis has zero length: {tuple(k)}")
        if n2 != 1:
            k = k / sp.sqrt(n2)
    # Exact shortcuts keep elementary rotations in their familiar form.
    for name, unit in (("X", (1, 0, 0)), ("Y", (0, 1, 0)), ("Z", (0, 0, 1))):
        if tuple(k) == unit:
            return ELEMENTARY[name](angle)
    K = skew(k)
    R = sp.eye(3) + sp.sin(angle) * K + (1 - sp.cos(angle)) * (K * K)
    return sp.ImmutableMatrix(R.applyfunc(sp.expand))


def parse_sequence(seq: str) -> tuple[str, str, str]:
    """Validate an Euler sequence and return its three axis letters.

    Raises
    ------
    UnknownSequenceError
        Unless ``seq`` is one of the twelve sequences (case-insensitive,
        dashes allowed: ``"z-y-z"``).

    Examples
    --------
    >>> from symkin.spatial.rotations import parse_sequence
    >>> parse_sequence("z-y-x")
    ('Z', 'Y', 'X')
    """
    if not isinstance(seq, str):
        raise UnknownSequenceError(f"an Euler sequence is a string such as 'ZYZ', not {type(seq).__name__}")
    s = seq.replace("-", "").replace(" ", "").upper()
    if s not in EULER_SEQUENCES:
        why = ""
        if len(s) == 3 and set(s) <= set("XYZ") and (s[0] == s[1] or s[1] == s[2]):
            why = " (two consecutive rotations about the same axis are one rotation)"
        raise UnknownSequenceError(
            f"unknown Euler sequence {seq!r}{why}; valid sequences are {', '.join(EULER_SEQUENCES)}"
        )
    return (s[0], s[1], s[2])


def euler_factors(seq: str, angles: Sequence, intrinsic: bool = True,
                  unit: str = "radians") -> list[tuple[str, object]]:
    """The elementary factors of an Euler rotation, left to right.

    Returns ``[(axis, angle), ...]`` with ``R = Π rot_axis(axis, angle)`` in
    that order: the sequence itself when intrinsic, reversed when extrinsic.
    The angles are checked or converted as ``unit`` says (see :func:`euler`):
    every Euler-angle function (:func:`symkin.euler_rate_matrix`, the
    analytical Jacobian) refuses a number past 2π through it.

    Raises
    ------
    UnknownSequenceError, ShapeError
    InputError
        For an angle that looks like degrees in radians.

    Examples
    --------
    >>> from symkin.spatial.rotations import euler_factors
    >>> euler_factors("XYZ", (1, 2, 3), intrinsic=False)
    [('Z', 3), ('Y', 2), ('X', 1)]
    """
    axes = parse_sequence(seq)
    try:
        angles = tuple(angles)
    except TypeError:
        raise ShapeError(f"Euler angles must be a sequence of 3 angles, got {angles!r}") from None
    if len(angles) != 3:
        raise ShapeError(f"Euler sequence {''.join(axes)} needs exactly 3 angles, got {len(angles)}")
    name = "".join(axes)
    angles = tuple(_angle(a, f"Euler {name}: angle {k}", unit) for k, a in enumerate(angles, start=1))
    pairs = list(zip(axes, angles))
    return pairs if intrinsic else pairs[::-1]


def euler(seq: str, angles: Sequence, intrinsic: bool = True, unit: str = "radians") -> sp.ImmutableMatrix:
    """Rotation matrix of Euler angles for any of the twelve sequences.

    Parameters
    ----------
    seq : str
        ``"ZYZ"``, ``"ZXZ"``, ``"YXY"``, ``"YZY"``, ``"XYX"``, ``"XZX"``,
        ``"XYZ"``, ``"XZY"``, ``"YXZ"``, ``"YZX"``, ``"ZXY"`` or ``"ZYX"``.
    angles : sequence of 3 expressions
        ``(a1, a2, a3)``: a1 is the rotation about the first axis of ``seq``.
    intrinsic : bool
        ``True`` (moving axes): ``R = R_1(a1) R_2(a2) R_3(a3)``, post-multiplied.
        ``False`` (fixed axes): ``R = R_3(a3) R_2(a2) R_1(a1)``, pre-multiplied.
    unit : {"radians", "degrees"}
        In radians (the default) a numeric angle past 2π in magnitude is
        refused as degrees (6.2832, a rounded 2π, is radians); in degrees
        every number is converted exactly, ``90`` to ``pi/2``. Symbols are
        never scaled.

    Returns
    -------
    ImmutableMatrix
        ``{}^A_B[R]`` of the rotated frame {B} in the reference frame {A}.

    References
    ----------
    Ghosal, lecture 19, eq. 5 (Z-Y-Z).

    Examples
    --------
    >>> from symkin import euler, coordinates
    >>> a, b, g = coordinates("alpha beta gamma")
    >>> euler("ZYZ", (a, b, g))[:, 2].T
    Matrix([[sin(beta)*cos(alpha), sin(alpha)*sin(beta), cos(beta)]])
    >>> import sympy as sp
    >>> euler("ZYZ", (90, 0, 0), unit="degrees") == euler("ZYZ", (sp.pi / 2, 0, 0))
    True
    >>> euler("ZYZ", (90, 0, 0))
    Traceback (most recent call last):
    ...
    symkin.InputError: Euler ZYZ: angle 1 = 90 looks like degrees (larger than 2*pi in magnitude); write pi/2 or pass unit="degrees"
    """
    factors = euler_factors(seq, angles, intrinsic, unit)
    R = sp.eye(3)
    for axis, angle in factors:
        R = R * ELEMENTARY[axis](angle)
    return sp.ImmutableMatrix(R)


def _numeric_array(R) -> np.ndarray | None:
    try:
        return np.array(R.evalf(), dtype=float)
    except (TypeError, ValueError):
        return None


def check_rotation(R, what: str = "matrix") -> sp.ImmutableMatrix:
    """Return ``R`` as an ``ImmutableMatrix`` if it is a rotation, else raise.

    A numeric matrix must satisfy ``R Rᵀ = I`` and ``det R = +1`` within
    :data:`ROTATION_TOL`. A symbolic matrix must be 3×3 and is checked
    exactly where that is cheap: ``R Rᵀ - I`` reduced modulo
    ``sin² + cos² = 1`` must vanish.

    Raises
    ------
    ShapeError
        If ``R`` is not 3×3.
    NotARotationError
        If ``R`` is not orthonormal or has ``det R = -1``.

    Examples
    --------
    >>> from symkin.spatial.rotations import check_rotation
    >>> check_rotation([[1, 0, 0], [0, 1, 0], [0, 0, 2]])
    Traceback (most recent call last):
    ...
    symkin.NotARotationError: matrix is not a rotation: R Rᵀ differs from the identity by 3 (entry [2, 2])
    """
    from ..core.simplification import is_trig_zero

    R = as_matrix(R, (3, 3), what)
    A = _numeric_array(R) if not R.free_symbols else None
    if A is not None:
        err = A @ A.T - np.eye(3)
        idx = np.unravel_index(np.argmax(np.abs(err)), err.shape)
        if abs(err[idx]) > ROTATION_TOL:
            raise NotARotationError(
                f"{what} is not a rotation: R Rᵀ differs from the identity by {err[idx]:.3g} "
                f"(entry [{idx[0]}, {idx[1]}])"
            )
        det = float(np.linalg.det(A))
        if abs(det - 1) > ROTATION_TOL:
            raise NotARotationError(f"{what} is not a rotation: det R = {det:.6g}, not +1 (a reflection)")
        return R
    G = R * R.T
    for i in range(3):
        for j in range(i, 3):
            d = G[i, j] - (1 if i == j else 0)
            if not is_trig_zero(d):
                raise NotARotationError(
                    f"{what} is not a rotation: (R Rᵀ)[{i},{j}] - δ does not reduce to 0 "
                    "(pass check=False if it is a rotation SymPy cannot recognise)"
                )
    return R


def is_rotation(R) -> bool:
    """Whether ``R`` is a proper rotation matrix (see :func:`check_rotation`).

    Examples
    --------
    >>> from symkin import is_rotation, rot_z
    >>> is_rotation(rot_z(0.3)), is_rotation([[1, 0, 0], [0, 1, 0], [0, 0, -1]])
    (True, False)
    """
    try:
        check_rotation(R)
    except (NotARotationError, ShapeError):
        return False
    return True

public(check_rotation, euler, is_rotation, rot, rot_x, rot_y, rot_z, skew, vee)  # symkin.check_rotation …: reprs and pickles name no internal module
