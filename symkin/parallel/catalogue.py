r"""The parallel-mechanism catalogue: four-bar, 5-bar RRRRR, 3-RPR, 6-6 Stewart–Gough.

Each constructor returns a :class:`symkin.parallel.mechanism.ClosedLoop` with symbolic
dimensions (positive symbols) and illustrative numeric values in
``parameters`` (``numeric=True`` substitutes them).

References
----------
Gosselin & Angeles (1990), "Singularity analysis of closed-loop kinematic
chains" (four-bar, 5-bar and planar 3-DOF examples); Ghosal, *Robotics:
Fundamental Concepts and Analysis* (OUP 2006), §4.3–4.4 (loop-closure
equations, parallel Jacobians, the Stewart platform); Merlet, *Parallel
Robots* (2006), ch. 6 (leg-line geometry of type II singularities).

Examples
--------
>>> from symkin.parallel import get
>>> sorted(get(n)().name for n in ("four-bar", "3-rpr"))
['3-RPR', 'four-bar']
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from .mechanism import ClosedLoop
from ..core.coordinates import coordinates
from ..errors import MechanismError
from .names import DISPLAY_NAMES, MECHANISM_SLUGS, display_name  # the catalogue's display names (re-exported)
from .serial_legs import platform_twist_jacobian

__all__ = ["four_bar", "five_bar", "three_rpr", "stewart_gough", "five_bar_ik", "CATALOGUE", "get",
           "DISPLAY_NAMES", "MECHANISM_SLUGS", "display_name"]


def _finish(mech: ClosedLoop, numeric: bool) -> ClosedLoop:
    return mech.subs() if numeric else mech


def four_bar(numeric: bool = False) -> ClosedLoop:
    r"""Planar four-bar: input crank θ (length a), coupler φ (b), output rocker ψ (c), ground d.

    Crank pivot at the origin, rocker pivot at ``(d, 0)``; all angles absolute
    from the ground line. Loop closure ``a e^{iθ} + b e^{iφ} = d + c e^{iψ}``.
    Values (a Grashof crank-rocker): a = 1, b = 3, c = 2.5, d = 3.

    Examples
    --------
    >>> four_bar().velocity().forward()
    Matrix([[a*sin(phi - theta)/(c*sin(phi - psi))]])
    """
    th, ph, ps = coordinates("theta phi psi")
    a, b, c, d = sp.symbols("a b c d", positive=True)
    F = [a * sp.cos(th) + b * sp.cos(ph) - d - c * sp.cos(ps),
         a * sp.sin(th) + b * sp.sin(ph) - c * sp.sin(ps)]
    readings = {
        "I": "crank and coupler collinear (extended or folded): the rocker is at a limit of its swing, "
             "the boundary of its workspace",
        "II": "coupler and rocker collinear (toggle, dead centre): with the crank locked the rocker can still "
              "move infinitesimally; the crank cannot drive it",
        "III": "crank, coupler and rocker all collinear: only for lengths with a + b = c + d or similar "
               "Grashof equalities (a change-point linkage)",
    }
    m = ClosedLoop(F, (th,), (ph,), (ps,), "four-bar", {a: 1, b: 3, c: sp.Rational(5, 2), d: 3}, readings)
    return _finish(m, numeric)


def five_bar(numeric: bool = False) -> ClosedLoop:
    r"""Planar 5-bar RRRRR from two RR legs (``ClosedLoop.from_legs``), actuated at the base.

    Leg i: base pivot ``A_1 = (0, 0)``, ``A_2 = (d, 0)``, actuated angle θ_i,
    proximal link l_1, passive relative elbow angle φ_i, distal link l_2;
    both tips meet the output point ``(x, y)``. Values: l_1 = 1, l_2 = 1.4, d = 1.

    Examples
    --------
    >>> v = five_bar().velocity()
    >>> v.J_theta
    Matrix([
    [-l_1*sin(phi_1),               0],
    [              0, -l_1*sin(phi_2)]])
    """
    from ..chain import SerialChain

    t1, t2, p1, p2, x, y = coordinates("theta_1 theta_2 phi_1 phi_2 x y")
    l1, l2, d = sp.symbols("l_1 l_2 d", positive=True)
    legs = [SerialChain.from_dh([{"theta": t}, {"a": l1, "theta": p}, {"a": l2}], name=f"leg {i}")
            for i, (t, p) in enumerate(((t1, p1), (t2, p2)), start=1)]
    readings = {
        "I": "a leg is fully extended or folded (proximal and distal links collinear): the output point is on "
             "the workspace boundary",
        "II": "the two distal links are collinear: with the actuators locked the output point can move "
              "perpendicular to them",
        "III": "both: a leg is folded or extended while the distal links are collinear",
    }
    m = ClosedLoop.from_legs(legs, [(0, 0), (0, 0)], (x, y), (t1, t2), bases=[(0, 0), (d, 0)], name="5-bar RRRRR",
                             parameters={l1: 1, l2: sp.Rational(7, 5), d: 1}, readings=readings)
    return _finish(m, numeric)


def five_bar_ik(x, y, params=None, modes=(1, -1)):
    """Numeric inverse kinematics of :func:`five_bar`: ``(theta_1, theta_2, phi_1, phi_2)`` arrays.

    ``modes[i] = ±1`` picks the elbow of leg i (the sign of ``sin φ_i``);
    points out of reach give NaN.
    """
    p = {"l_1": 1.0, "l_2": 1.4, "d": 1.0, **{str(k): float(v) for k, v in (params or {}).items()}}
    x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
    out = []
    for ax, mode in zip((0.0, p["d"]), modes):
        dx, dy = x - ax, y
        r2 = dx**2 + dy**2
        cphi = (r2 - p["l_1"] ** 2 - p["l_2"] ** 2) / (2 * p["l_1"] * p["l_2"])
        with np.errstate(invalid="ignore"):
            phi = mode * np.arccos(np.where(np.abs(cphi) <= 1, cphi, np.nan))
        th = np.arctan2(dy, dx) - np.arctan2(p["l_2"] * np.sin(phi), p["l_1"] + p["l_2"] * np.cos(phi))
        out.append((th, phi))
    return out[0][0], out[1][0], out[0][1], out[1][1]


def _points2(points, default):
    if points is None:
        return default
    return [tuple(sp.sympify(c) for c in pt) for pt in points]


def three_rpr(numeric: bool = False, base=None, platform=None) -> ClosedLoop:
    r"""Planar 3-RPR with actuated prismatic legs, in inverse-kinematics form.

    ``F_i = ρ_i² - |p + R(φ) b_i - a_i|² = 0`` with platform pose
    ``x = (x, y, φ)``. Default geometry: base ``a_1 = 0``, ``a_2 = (a_{2x}, 0)``,
    ``a_3 = (a_{3x}, a_{3y})``; platform ``b_1 = 0``, ``b_2 = (b_{2x}, 0)``,
    ``b_3 = (b_{3x}, b_{3y})`` (any triangles, up to the choice of frames).
    ``base``/``platform`` give other points. Values: base (0,0), (1,0),
    (0.5, 0.85); platform (0,0), (0.4,0), (0.1,0.3).

    Then ``J_θ = diag(2ρ_i)`` and row i of ``J_x`` is ``-2 [L_iᵀ, (R b_i × L_i)_z]``,
    ``L_i = p + R b_i - a_i``: ``det J_x = 0`` when the three leg lines are
    concurrent or parallel.

    Examples
    --------
    >>> three_rpr().velocity().J_theta
    Matrix([
    [2*rho_1,       0,       0],
    [      0, 2*rho_2,       0],
    [      0,       0, 2*rho_3]])
    """
    r1, r2, r3, x, y, ph = coordinates("rho_1 rho_2 rho_3 x y phi")
    a2x, a3x, a3y, b2x, b3x, b3y = sp.symbols("a_2x a_3x a_3y b_2x b_3x b_3y", real=True)
    A = _points2(base, [(0, 0), (a2x, 0), (a3x, a3y)])
    B = _points2(platform, [(0, 0), (b2x, 0), (b3x, b3y)])
    c, s = sp.cos(ph), sp.sin(ph)
    F = []
    for rho, (ax, ay), (bx, by) in zip((r1, r2, r3), A, B):
        Lx = x + c * bx - s * by - ax
        Ly = y + s * bx + c * by - ay
        F.append(rho**2 - Lx**2 - Ly**2)
    readings = {
        "I": "a leg has zero length (rho_i = 0): the actuator cannot move the platform along that leg",
        "II": "the three leg lines are concurrent (meet in one point) or all parallel: with the legs locked the "
              "platform can rotate about that point (or translate perpendicular to the legs)",
        "III": "a zero-length leg while the leg lines are concurrent or parallel",
    }
    values = {a2x: 1, a3x: sp.Rational(1, 2), a3y: sp.Rational(17, 20), b2x: sp.Rational(2, 5),
              b3x: sp.Rational(1, 10), b3y: sp.Rational(3, 10)}
    m = ClosedLoop(F, (r1, r2, r3), (), (x, y, ph), "3-RPR", values, readings)
    return _finish(m, numeric)


def _hexagon_values(points, r, half, offset, shift):
    """Values for symbolic points: a semi-regular hexagon (pairs at 120° k + offset ± half) of radius r."""
    angles = [2 * np.pi / 3 * k + offset + sgn * half for k in range(3) for sgn in (-1, 1)]
    out = {}
    for i, pt in enumerate(points):
        ang = angles[(i + shift) % 6]
        out[pt[0]], out[pt[1]] = float(r * np.cos(ang)), float(r * np.sin(ang))
    return out


def stewart_gough(numeric: bool = False, base_points=None, platform_points=None) -> ClosedLoop:
    r"""6-6 Stewart–Gough platform in inverse-kinematics form, leg lengths ρ_i actuated.

    ``F_i = ρ_i² - |p + R b_i - a_i|² = 0``, platform pose
    ``x = (x, y, z, α, β, γ)`` with ``R = Rz(α) Ry(β) Rx(γ)`` (Z-Y-X), and
    ``J_x`` with respect to the twist ``t = [v; ω]``. Default geometry: a
    general 6-6 platform with planar base points ``a_i = (a_{ix}, a_{iy}, 0)``
    and platform points ``b_i = (b_{ix}, b_{iy}, 0)`` (``base_points`` /
    ``platform_points`` give others). Values: a semi-regular hexagon, base
    radius 1 in pairs at ``120° k ± 15°``, platform radius 1/2 in pairs at
    ``60° + 120° k ± 15°``; the legs from base pair k reach platform pairs
    k - 1 and k (the usual zig-zag).

    The inverse Jacobian ``-J_θ⁻¹ J_x`` has rows ``[s_iᵀ, (R b_i × s_i)ᵀ]``
    with the unit leg vectors ``s_i = L_i / ρ_i`` (Ghosal §4.4). ``det J_x``
    is left to numerics (:meth:`ClosedLoop.det_function`).

    Examples
    --------
    >>> sg = stewart_gough()
    >>> sg.velocity().J_x.shape, sg.velocity().J_theta.is_diagonal()
    ((6, 6), True)
    """
    from ..spatial.rotations import euler

    rho = coordinates("rho_1:7")
    x, y, z, al, be, ga = coordinates("x y z alpha beta gamma")
    values = {}
    if base_points is None:
        base_points = [sp.symbols(f"a_{i}x a_{i}y", real=True) + (0,) for i in range(1, 7)]
        values.update(_hexagon_values(base_points, 1.0, np.pi / 12, 0.0, 0))
    if platform_points is None:
        platform_points = [sp.symbols(f"b_{i}x b_{i}y", real=True) + (0,) for i in range(1, 7)]
        values.update(_hexagon_values(platform_points, 0.5, np.pi / 12, np.pi / 3, -1))
    A = [sp.Matrix(a) for a in base_points]
    B = [sp.Matrix(b) for b in platform_points]
    if len(A) != 6 or len(B) != 6 or any(v.shape != (3, 1) for v in A + B):
        raise MechanismError("a 6-6 Stewart-Gough platform needs six 3-vectors for the base and six for the platform")
    R = sp.Matrix(euler("ZYX", (al, be, ga)))
    p = sp.Matrix([x, y, z])
    P = [sp.Matrix(sp.symbols(f"_P{i}x _P{i}y _P{i}z", real=True)) for i in range(1, 7)]
    Fp = sp.Matrix([rho[i] ** 2 - sum(((P[i] - A[i])[k]) ** 2 for k in range(3)) for i in range(6)])
    tw = platform_twist_jacobian(Fp, P, p, R, B)
    rep = {}
    for Pi, b in zip(P, B):
        r = R * b
        rep.update({Pi[k]: p[k] + r[k] for k in range(3)})
    readings = {
        "I": "a leg has zero length (rho_i = 0)",
        "II": "the six leg lines (Pluecker vectors [s_i; R b_i x s_i]) are linearly dependent, e.g. all meet one "
              "common line: the platform gains a twist with the legs locked",
        "III": "a zero-length leg at a type II pose",
    }
    m = ClosedLoop(Fp.xreplace(rep), rho, (), (x, y, z, al, be, ga), "6-6 Stewart-Gough",
                   values, readings, tw)
    return _finish(m, numeric)


#: name -> constructor(numeric=False)
CATALOGUE = {"four-bar": four_bar, "five-bar": five_bar, "3-rpr": three_rpr, "stewart": stewart_gough}


#: Other spellings :func:`get` accepts (after lower-casing, ``_`` and spaces → ``-``);
#: names also match with their hyphens left out (``fourbar``, ``3rpr``).
ALIASES = {"4-bar": "four-bar", "5-bar": "five-bar", "stewart-gough": "stewart", "gough-stewart": "stewart",
           "gough": "stewart", "hexapod": "stewart", "stewart-platform": "stewart", "rpr": "3-rpr"}


def get(name: str):
    """A catalogue constructor by name (``"four-bar"``, ``"five-bar"``, ``"3-rpr"``, ``"stewart"``).

    Raises
    ------
    KeyError
        For an unknown name: the message suggests the closest names of
        this catalogue and of the serial robots (:mod:`symkin.robots`).

    Examples
    --------
    >>> get("5-bar").__name__
    'five_bar'
    """
    import difflib

    key = "-".join(str(name).lower().replace("_", " ").replace("-", " ").split())
    flat = {k.replace("-", ""): k for k in [*CATALOGUE, *ALIASES]}
    key = flat.get(key.replace("-", ""), key)
    key = ALIASES.get(key, key)
    if key in CATALOGUE:
        return CATALOGUE[key]
    from ..robots.serial import CATALOGUE as SERIAL

    if key in SERIAL:
        raise KeyError(f"{name!r} is a serial robot, not a closed-loop mechanism: use symkin.robots.get({key!r})")
    names = {**{k: k for k in [*CATALOGUE, *SERIAL]}, **ALIASES}
    near = dict.fromkeys(names[k] for k in difflib.get_close_matches(key, list(names), n=3, cutoff=0.5))
    hint = f"did you mean {' or '.join(near)}? " if near else ""
    raise KeyError(f"unknown mechanism {name!r}; {hint}the catalogue has {', '.join(sorted(CATALOGUE))}; "
                   f"serial robots: {', '.join(sorted(SERIAL))}")
