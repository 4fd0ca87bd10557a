"""Angular velocity from the time derivative of a rotation matrix.

For a rotation ``R = {}^0_i[R]`` whose entries depend on coordinates
(:class:`symkin.Coordinate`):

* ``Ω_R = Ṙ Rᵀ`` (eq. 3) is skew-symmetric; its vector is the *space-fixed*
  angular velocity ``ω^s`` of {i} relative to {0}, described in {0};
* ``Ω_L = Rᵀ Ṙ`` (eq. 7) is skew-symmetric; its vector is the *body-fixed*
  angular velocity ``ω^b``, described in {i};
* ``Ω_R = R Ω_L Rᵀ`` (eq. 9) and ``ω^s = R ω^b`` (eq. 10).

Results are simplified as they are built: each entry is reduced to its
normal form modulo ``sin² + cos² = 1`` (:func:`symkin.core.simplification.trig_reduce`),
which for Euler angles is exactly the product form the lecture prints.

For Euler angles, :func:`euler_rate_matrix` gives ``E`` with ``ω = E q̇``
directly from the factors of ``R`` (``ω^s = Σ_k F_1⋯F_{k-1} a_k φ̇_k``), with no
simplification needed at all.

References
----------
Ghosal, *Velocity and Static Analysis of Manipulators*, eqs. 3–12.

Examples
--------
>>> from symkin import coordinates, euler, omega_space
>>> a, b, g = coordinates("alpha beta gamma")
>>> omega_space(euler("ZYZ", (a, b, g))).T
Matrix([[-sin(alpha)*beta_dot + sin(beta)*cos(alpha)*gamma_dot, sin(alpha)*sin(beta)*gamma_dot + cos(alpha)*beta_dot, cos(beta)*gamma_dot + alpha_dot]])
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import sympy as sp

from ..core.coordinates import Coordinate, coordinates, time_derivative
from ..errors import CoordinateError, InputError
from ..core.results import AngularQuantity
from .rotations import ELEMENTARY, as_matrix, as_vector3, check_rotation, euler_factors, skew
from ..core.simplification import trig_reduce
from ..core.singular_sets import Singularity, singular_conditions
from ..lazy import public

__all__ = [
    "Omega_R",
    "Omega_L",
    "omega_space",
    "omega_body",
    "euler_rate_matrix",
    "euler_singularities",
    "point_velocity",
]

_UNIT = {"X": sp.ImmutableMatrix([1, 0, 0]), "Y": sp.ImmutableMatrix([0, 1, 0]), "Z": sp.ImmutableMatrix([0, 0, 1])}

#: Entries of a skew matrix that hold (ω_x, ω_y, ω_z), eq. 3.
_VEE_ENTRIES = ((2, 1), (0, 2), (1, 0))


def _finish(expr, simplify: Callable | None):
    """Simplify one entry and group it by rates."""
    if simplify is None:
        return expr
    out = simplify(expr)
    rates = sorted((c for c in out.atoms(Coordinate) if c.order >= 1), key=sp.default_sort_key)
    if rates and isinstance(out, sp.Add):
        out = sp.collect(out, rates)
    return out


def _angles(M) -> tuple:
    """The coordinates (order 0) that ``M`` depends on, as the first argument group of ``lambdify``."""
    found = {c if not c.order else Coordinate(c.base_name, 0, **c._assumptions_orig) for c in M.atoms(Coordinate)}
    return tuple(sorted(found, key=lambda c: c.base_name))


def _result(M, quantity, coords, sequence=None) -> AngularQuantity:
    return AngularQuantity.make(M, quantity=quantity, coordinates=tuple(coords), sequence=sequence)


def _prepare(R, check=True):
    R = check_rotation(R, "rotation matrix") if check else as_matrix(R, (3, 3), "rotation matrix")
    plain = sorted((s for s in R.free_symbols if not isinstance(s, Coordinate)), key=str)
    if plain and not R.atoms(Coordinate):
        names = ", ".join(str(s) for s in plain)
        raise CoordinateError(
            f"the rotation depends on {names} but on no coordinate, so its angular velocity would be 0: "
            f"make the angles with symkin.coordinates({' '.join(str(s) for s in plain)!r}) "
            "(plain SymPy symbols are constants)")
    Rd = time_derivative(R)
    return R, Rd


def omega_space(R, simplify: Callable | None = trig_reduce, check: bool = True) -> AngularQuantity:
    """Space-fixed angular velocity ``ω^s = vee(Ṙ Rᵀ)``, described in {0}.

    Parameters
    ----------
    R : 3×3 matrix
        ``{}^0_i[R]``, a rotation whose entries depend on coordinates.
    simplify : callable or None
        Applied to each component (default: normal form modulo
        ``sin² + cos² = 1``); ``None`` returns the raw products.
    check : bool
        Verify that ``R`` is a rotation first (numerically if it is numeric,
        ``R Rᵀ = I`` by exact reduction if it is symbolic).

    Returns
    -------
    AngularQuantity (3×1)
        A SymPy matrix (equal to the plain one, operations give plain
        matrices) that Jupyter shows as ``{}^{0}\\omega_{i}^{s} = (…)``.

    Raises
    ------
    ShapeError, NotARotationError

    References
    ----------
    Ghosal, lecture 19, eqs. 3–4 and, for Z-Y-Z Euler angles, eq. 6.

    Examples
    --------
    >>> from symkin import coordinates, rot_z, omega_space
    >>> q, = coordinates("q")
    >>> omega_space(rot_z(q)).T
    Matrix([[0, 0, q_dot]])
    """
    R, Rd = _prepare(R, check)
    comps = [sum((Rd[i, k] * R[j, k] for k in range(3)), sp.S.Zero) for (i, j) in _VEE_ENTRIES]
    return _result([_finish(c, simplify) for c in comps], "omega_s", _angles(R))


def omega_body(R, simplify: Callable | None = trig_reduce, check: bool = True) -> AngularQuantity:
    """Body-fixed angular velocity ``ω^b = vee(Rᵀ Ṙ)``, described in {i}.

    Parameters
    ----------
    R : 3×3 matrix
        ``{}^0_i[R]``.
    simplify, check
        As in :func:`omega_space`.

    Returns
    -------
    AngularQuantity (3×1)
        Shown in Jupyter as ``{}^{0}\\omega_{i}^{b} = (…)``.

    References
    ----------
    Ghosal, lecture 19, eq. 7 and, for Z-Y-Z Euler angles, eq. 8.

    Examples
    --------
    >>> from symkin import coordinates, rot_x, omega_body
    >>> q, = coordinates("q")
    >>> omega_body(rot_x(q)).T
    Matrix([[q_dot, 0, 0]])
    """
    R, Rd = _prepare(R, check)
    comps = [sum((R[k, i] * Rd[k, j] for k in range(3)), sp.S.Zero) for (i, j) in _VEE_ENTRIES]
    return _result([_finish(c, simplify) for c in comps], "omega_b", _angles(R))


def Omega_R(R, simplify: Callable | None = trig_reduce, check: bool = True) -> AngularQuantity:
    """The angular velocity matrix ``{}^0_i[Ω]_R = Ṙ Rᵀ`` (eq. 3).

    Exactly skew-symmetric: it is ``skew(omega_space(R))``, and every entry of
    ``Ṙ Rᵀ`` has a unique normal form, so the diagonal and the mirrored
    entries agree term by term. Returns an :class:`~symkin.core.results.AngularQuantity`
    (3×3), shown in Jupyter as ``{}^{0}_{i}[\\Omega]_R = (…)``.

    Examples
    --------
    >>> from symkin import coordinates, rot_z, Omega_R
    >>> q, = coordinates("q")
    >>> Omega_R(rot_z(q))
    Matrix([
    [    0, -q_dot, 0],
    [q_dot,      0, 0],
    [    0,      0, 0]])
    """
    if simplify is None:
        R, Rd = _prepare(R, check)
        return _result(Rd * R.T, "Omega_R", _angles(R))
    w = omega_space(R, simplify, check)
    return _result(skew(w.matrix), "Omega_R", w.coordinates)


def Omega_L(R, simplify: Callable | None = trig_reduce, check: bool = True) -> AngularQuantity:
    """The angular velocity matrix ``{}^0_i[Ω]_L = Rᵀ Ṙ`` (eq. 7).

    An :class:`~symkin.core.results.AngularQuantity` (3×3), shown in Jupyter as
    ``{}^{0}_{i}[\\Omega]_L = (…)``.

    Examples
    --------
    >>> from symkin import coordinates, rot_y, Omega_L
    >>> q, = coordinates("q")
    >>> Omega_L(rot_y(q))
    Matrix([
    [     0, 0, q_dot],
    [     0, 0,     0],
    [-q_dot, 0,     0]])
    """
    if simplify is None:
        R, Rd = _prepare(R, check)
        return _result(R.T * Rd, "Omega_L", _angles(R))
    w = omega_body(R, simplify, check)
    return _result(skew(w.matrix), "Omega_L", w.coordinates)


def euler_rate_matrix(seq: str, angles: Sequence | None = None, frame: str = "space",
                      intrinsic: bool = True, unit: str = "radians") -> AngularQuantity:
    """The Euler-rate matrix ``E`` with ``ω = E (ȧ1, ȧ2, ȧ3)ᵀ``.

    Built from the factors ``R = F_1 F_2 F_3`` of :func:`symkin.euler`:
    ``ω^s = Σ_k F_1⋯F_{k-1} a_k φ̇_k`` and ``ω^b = Σ_k (F_{k+1}⋯F_3)ᵀ a_k φ̇_k``,
    where ``a_k`` is the unit axis of factor k. Columns follow the order of
    ``angles`` (not of the factors), for intrinsic and extrinsic alike.

    Parameters
    ----------
    seq : str
        One of the twelve sequences (see :func:`symkin.euler`).
    angles : sequence of 3 symbols, optional
        Defaults to coordinates ``phi_1, phi_2, phi_3``.
    frame : {"space", "body"}
        ``"space"`` gives ``ω^s`` (in the reference frame), ``"body"`` ``ω^b``.
    intrinsic : bool
        As in :func:`symkin.euler`.
    unit : {"radians", "degrees"}
        As in :func:`symkin.euler`: a constant angle larger than 2π in
        magnitude is refused in radians; degrees are converted exactly.

    Returns
    -------
    AngularQuantity (3×3)
        Shown in Jupyter as ``[E_s] = (…)`` or ``[E_b] = (…)``; its
        ``coordinates`` are ``angles`` and ``sequence`` is ``seq``.

    References
    ----------
    Ghosal, lecture 19, eqs. 6 and 8 (Z-Y-Z); eq. 10 relates the two frames.

    Examples
    --------
    >>> from symkin import coordinates, euler_rate_matrix
    >>> a, b, g = coordinates("alpha beta gamma")
    >>> euler_rate_matrix("ZYZ", (a, b, g))
    Matrix([
    [0, -sin(alpha), sin(beta)*cos(alpha)],
    [0,  cos(alpha), sin(alpha)*sin(beta)],
    [1,           0,            cos(beta)]])
    """
    if angles is None:
        angles = coordinates("phi_1:4")
    factors = euler_factors(seq, angles, intrinsic, unit=unit)
    if frame not in ("space", "body"):
        raise InputError(f"frame must be 'space' or 'body', not {frame!r}")
    angles = tuple(angles)
    mats = [ELEMENTARY[ax](ang) for ax, ang in factors]
    cols = {}
    n = len(factors)
    for k, (ax, ang) in enumerate(factors):
        if frame == "space":
            M = sp.eye(3)
            for F in mats[:k]:
                M = M * F
            col = M * _UNIT[ax]
        else:
            M = sp.eye(3)
            for F in mats[k + 1:n]:
                M = M * F
            col = M.T * _UNIT[ax]
        cols[k if intrinsic else n - 1 - k] = col.applyfunc(sp.expand)
    E = sp.ImmutableMatrix.hstack(*[cols[j] for j in range(3)])
    return _result(E, "E_s" if frame == "space" else "E_b", angles, seq)


def euler_singularities(seq: str, angles: Sequence | None = None,
                        intrinsic: bool = True) -> tuple[Singularity, ...]:
    """Where the Euler-rate matrix is singular (``det E = 0``).

    ``det E`` is the same for the space and body forms (``E_b = Rᵀ E_s``). For
    a proper Euler sequence it is ``±sin`` of the middle angle (singular at
    0 and π); for a Tait–Bryan sequence ``±cos`` of it (singular at ±π/2).

    Returns
    -------
    tuple of Singularity
        Each with ``factor``, ``condition`` and ``values`` in ``(-π, π]``.

    Examples
    --------
    >>> from symkin import coordinates, euler_singularities
    >>> a, b, g = coordinates("alpha beta gamma")
    >>> [str(s) for s in euler_singularities("ZYZ", (a, b, g))]
    ['sin(beta) = 0  (beta = 0, pi)']
    >>> [str(s) for s in euler_singularities("ZYX", (a, b, g))]
    ['cos(beta) = 0  (beta = -pi/2, pi/2)']
    """
    if angles is None:
        angles = coordinates("phi_1:4")
    E = euler_rate_matrix(seq, angles, "space", intrinsic)
    det = trig_reduce(E.det(method="berkowitz"))
    return singular_conditions(det, angles)


def point_velocity(R, p, frame: str = "space", simplify: Callable | None = trig_reduce) -> AngularQuantity:
    """Velocity of a point fixed in a rotating body (pure rotation about O).

    Parameters
    ----------
    R : 3×3 matrix
        ``{}^0_i[R]`` of the body {i}.
    p : 3-vector
        ``{}^i p``, the point in body coordinates (constant).
    frame : {"space", "body"}
        ``"space"``: ``{}^0V_p = ω^s × {}^0p`` with ``{}^0p = R {}^ip`` (eq. 11);
        ``"body"``: ``{}^iV_p = ω^b × {}^ip`` (eq. 12).

    Returns
    -------
    AngularQuantity (3×1)
        Shown in Jupyter as ``{}^{0}\\mathbf{V}_{p}`` (space) or
        ``{}^{i}\\mathbf{V}_{p}`` (body).

    References
    ----------
    Ghosal, lecture 19, eqs. 11–12.

    Examples
    --------
    >>> from symkin import coordinates, rot_z, point_velocity
    >>> q, = coordinates("q")
    >>> point_velocity(rot_z(q), (1, 0, 0), frame="body").T
    Matrix([[0, q_dot, 0]])
    """
    p = as_vector3(p, "point")
    if frame == "space":
        R = check_rotation(R, "rotation matrix")
        w = omega_space(R, simplify)
        v = w.cross(R * p)
    elif frame == "body":
        w = omega_body(R, simplify)
        v = w.cross(p)
    else:
        raise InputError(f"frame must be 'space' or 'body', not {frame!r}")
    if simplify is not None:
        v = v.applyfunc(lambda e: _finish(e, simplify))
    return _result(v, "V_s" if frame == "space" else "V_b", w.coordinates)

public(Omega_L, Omega_R, euler_rate_matrix, euler_singularities, omega_body, omega_space, point_velocity)  # symkin.Omega_L …: reprs and pickles name no internal module
