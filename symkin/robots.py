"""A catalogue of classic manipulators, shared by tests, notebooks and the CLI.

Every robot is a function ``name(numeric=False)`` returning a
:class:`~symkin.chain.SerialChain`: with symbolic parameters (link lengths as
positive symbols, published values in ``chain.parameters``) or, with
``numeric=True``, with those values substituted. Joint variables are
:class:`~symkin.coords.Coordinate` s named ``theta_i`` (R) and ``d_i`` (P).

Examples
--------
>>> from symkin import robots
>>> sorted(robots.CATALOGUE)[:3]
['cylindrical', 'panda', 'planar-2r']
>>> robots.puma560().kinds
('R', 'R', 'R', 'R', 'R', 'R')
"""

from __future__ import annotations

import sympy as sp
from sympy import pi

from .chain import SerialChain
from .coords import coordinates

__all__ = [
    "planar_2r",
    "planar_3r",
    "scara",
    "stanford",
    "puma560",
    "ur5",
    "spherical_wrist",
    "cylindrical",
    "panda",
    "CATALOGUE",
    "get",
]


def _lengths(names: str):
    return sp.symbols(names, positive=True, seq=True)


def _finish(chain: SerialChain, numeric: bool) -> SerialChain:
    return chain.subs() if numeric else chain


def planar_2r(numeric: bool = False) -> SerialChain:
    """Planar 2R arm (modified DH) with its tip as a fixed frame.

    Rows: ``(0, 0, 0, θ1)``, ``(0, l1, 0, θ2)``, tool ``(0, l2, 0, 0)``.
    Values: l1 = l2 = 1.

    Examples
    --------
    >>> from symkin.robots import planar_2r
    >>> planar_2r().n_frames
    3
    """
    t1, t2 = coordinates("theta_1 theta_2")
    l1, l2 = _lengths("l_1 l_2")
    rows = [{"theta": t1}, {"a": l1, "theta": t2}, {"a": l2, "name": "Tool"}]
    return _finish(SerialChain.from_dh(rows, name="planar-2r", parameters={l1: 1, l2: 1}), numeric)


def planar_3r(numeric: bool = False) -> SerialChain:
    """The lecture's planar 3R manipulator (modified DH), tool at distance l3.

    Rows: ``(0, 0, 0, θ1)``, ``(0, l1, 0, θ2)``, ``(0, l2, 0, θ3)`` and the
    fixed tool frame ``(0, l3, 0, 0)``. Values: l1 = 1, l2 = 0.8, l3 = 0.3.

    References
    ----------
    Ghosal, lecture 19, planar 3R example (eqs. 17–18).

    Examples
    --------
    >>> from symkin.robots import planar_3r
    >>> planar_3r().origin(4)[1]
    l_1*sin(theta_1) + l_2*sin(theta_1 + theta_2) + l_3*sin(theta_1 + theta_2 + theta_3)
    """
    t1, t2, t3 = coordinates("theta_1:4")
    l1, l2, l3 = _lengths("l_1:4")
    rows = [{"theta": t1}, {"a": l1, "theta": t2}, {"a": l2, "theta": t3}, {"a": l3, "name": "Tool"}]
    vals = {l1: 1, l2: sp.Rational(4, 5), l3: sp.Rational(3, 10)}
    return _finish(SerialChain.from_dh(rows, name="planar-3r", parameters=vals), numeric)


def scara(numeric: bool = False) -> SerialChain:
    """SCARA (RRPR), standard DH.

    Spong, Hutchinson & Vidyasagar, *Robot Modeling and Control*, Table 3.3:
    ``(θ1, 0, a1, 0)``, ``(θ2, 0, a2, π)``, ``(0, d3, 0, 0)``, ``(θ4, d4, 0, 0)``.
    Values (illustrative, a 0.6 m class arm): a1 = 0.325, a2 = 0.275, d4 = 0.1.

    Examples
    --------
    >>> from symkin.robots import scara
    >>> scara().kinds
    ('R', 'R', 'P', 'R')
    """
    t1, t2, d3, t4 = coordinates("theta_1 theta_2 d_3 theta_4")
    a1, a2, d4 = _lengths("a_1 a_2 d_4")
    rows = [
        {"theta": t1, "a": a1},
        {"theta": t2, "a": a2, "alpha": pi},
        {"d": d3},
        {"theta": t4, "d": d4},
    ]
    vals = {a1: sp.Rational(13, 40), a2: sp.Rational(11, 40), d4: sp.Rational(1, 10)}
    return _finish(SerialChain.from_dh(rows, "standard", name="scara", parameters=vals), numeric)


def stanford(numeric: bool = False) -> SerialChain:
    """Stanford arm (RRPRRR), standard DH.

    Spong, Hutchinson & Vidyasagar, Table 3.4:
    ``(θ1, 0, 0, -π/2)``, ``(θ2, d2, 0, π/2)``, ``(0, d3, 0, 0)``,
    ``(θ4, 0, 0, -π/2)``, ``(θ5, 0, 0, π/2)``, ``(θ6, d6, 0, 0)``.
    Values from the Robotics Toolbox ``mdl_stanford``: d2 = 0.154, d6 = 0.263.

    Examples
    --------
    >>> from symkin.robots import stanford
    >>> stanford().kinds
    ('R', 'R', 'P', 'R', 'R', 'R')
    """
    t1, t2, d3, t4, t5, t6 = coordinates("theta_1 theta_2 d_3 theta_4 theta_5 theta_6")
    d2, d6 = _lengths("d_2 d_6")
    rows = [
        {"theta": t1, "alpha": -pi / 2},
        {"theta": t2, "d": d2, "alpha": pi / 2},
        {"d": d3},
        {"theta": t4, "alpha": -pi / 2},
        {"theta": t5, "alpha": pi / 2},
        {"theta": t6, "d": d6},
    ]
    vals = {d2: sp.Rational(154, 1000), d6: sp.Rational(263, 1000)}
    return _finish(SerialChain.from_dh(rows, "standard", name="stanford", parameters=vals), numeric)


def puma560(numeric: bool = False) -> SerialChain:
    """PUMA 560 in Craig's modified DH.

    Craig, *Introduction to Robotics*, 3rd ed., Fig. 3.21 (α_{i-1}, a_{i-1},
    d_i, θ_i): ``(0, 0, 0, θ1)``, ``(-π/2, 0, 0, θ2)``, ``(0, a2, d3, θ3)``,
    ``(-π/2, a3, d4, θ4)``, ``(π/2, 0, 0, θ5)``, ``(-π/2, 0, 0, θ6)``.
    Values (m), as in Armstrong, Khatib & Burdick (1986) and the Robotics
    Toolbox ``puma560``: a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318.

    Examples
    --------
    >>> from symkin.robots import puma560
    >>> sorted(str(s) for s in puma560().parameters)
    ['a_2', 'a_3', 'd_3', 'd_4']
    """
    t = coordinates("theta_1:7")
    a2, a3, d3, d4 = _lengths("a_2 a_3 d_3 d_4")
    rows = [
        {"theta": t[0]},
        {"alpha": -pi / 2, "theta": t[1]},
        {"a": a2, "d": d3, "theta": t[2]},
        {"alpha": -pi / 2, "a": a3, "d": d4, "theta": t[3]},
        {"alpha": pi / 2, "theta": t[4]},
        {"alpha": -pi / 2, "theta": t[5]},
    ]
    vals = {a2: sp.Rational("0.4318"), a3: sp.Rational("0.0203"), d3: sp.Rational("0.15005"), d4: sp.Rational("0.4318")}
    return _finish(SerialChain.from_dh(rows, name="puma560", parameters=vals), numeric)


def ur5(numeric: bool = False) -> SerialChain:
    """Universal Robots UR5 in standard DH.

    Universal Robots, "DH parameters for calculations of kinematics and
    dynamics": ``(θ1, d1, 0, π/2)``, ``(θ2, 0, a2, 0)``, ``(θ3, 0, a3, 0)``,
    ``(θ4, d4, 0, π/2)``, ``(θ5, d5, 0, -π/2)``, ``(θ6, d6, 0, 0)`` with
    d1 = 0.089159, a2 = -0.425, a3 = -0.39225, d4 = 0.10915, d5 = 0.09465,
    d6 = 0.0823 (m). a2 and a3 are symbols whose published values are
    negative, so they are real, not positive.

    Examples
    --------
    >>> from symkin.robots import ur5
    >>> ur5().dof
    6
    """
    t = coordinates("theta_1:7")
    d1, d4, d5, d6 = _lengths("d_1 d_4 d_5 d_6")
    a2, a3 = sp.symbols("a_2 a_3", real=True)
    rows = [
        {"theta": t[0], "d": d1, "alpha": pi / 2},
        {"theta": t[1], "a": a2},
        {"theta": t[2], "a": a3},
        {"theta": t[3], "d": d4, "alpha": pi / 2},
        {"theta": t[4], "d": d5, "alpha": -pi / 2},
        {"theta": t[5], "d": d6},
    ]
    R = sp.Rational
    vals = {d1: R("0.089159"), a2: R("-0.425"), a3: R("-0.39225"), d4: R("0.10915"), d5: R("0.09465"), d6: R("0.0823")}
    return _finish(SerialChain.from_dh(rows, "standard", name="ur5", parameters=vals), numeric)


def spherical_wrist(numeric: bool = False) -> SerialChain:
    """Spherical wrist (RRR, axes meeting at a point), standard DH.

    Spong, Hutchinson & Vidyasagar, Table 3.2 (frames 3–6):
    ``(θ4, 0, 0, -π/2)``, ``(θ5, 0, 0, π/2)``, ``(θ6, d6, 0, 0)``. Value d6 = 0.1.

    Examples
    --------
    >>> from symkin.robots import spherical_wrist
    >>> spherical_wrist().coordinates
    (theta_4, theta_5, theta_6)
    """
    t4, t5, t6 = coordinates("theta_4:7")
    (d6,) = _lengths("d_6")
    rows = [{"theta": t4, "alpha": -pi / 2}, {"theta": t5, "alpha": pi / 2}, {"theta": t6, "d": d6}]
    return _finish(SerialChain.from_dh(rows, "standard", name="spherical-wrist", parameters={d6: sp.Rational(1, 10)}), numeric)


def cylindrical(numeric: bool = False) -> SerialChain:
    """Cylindrical arm (RPP), standard DH.

    Spong, Hutchinson & Vidyasagar, Table 3.1: ``(θ1, d1, 0, 0)``,
    ``(0, d2, 0, -π/2)``, ``(0, d3, 0, 0)`` with d2, d3 the prismatic
    variables. Value d1 = 0.5.

    Examples
    --------
    >>> from symkin.robots import cylindrical
    >>> cylindrical().kinds
    ('R', 'P', 'P')
    """
    t1, d2, d3 = coordinates("theta_1 d_2 d_3")
    (d1,) = _lengths("d_1")
    rows = [{"theta": t1, "d": d1}, {"d": d2, "alpha": -pi / 2}, {"d": d3}]
    return _finish(SerialChain.from_dh(rows, "standard", name="cylindrical", parameters={d1: sp.Rational(1, 2)}), numeric)


def panda(numeric: bool = False) -> SerialChain:
    """Franka Emika Panda (7 R joints) in Craig's modified DH, with its flange.

    Franka Control Interface documentation, "Robot and interface
    specifications" (a_{i-1}, d_i, α_{i-1}): ``(0, d1, 0)``, ``(0, 0, -π/2)``,
    ``(0, d3, π/2)``, ``(a3, 0, π/2)``, ``(-a3, d5, -π/2)``, ``(0, 0, π/2)``,
    ``(a6, 0, π/2)``, flange ``(0, dF, 0)`` fixed. Values: d1 = 0.333,
    d3 = 0.316, d5 = 0.384, a3 = 0.0825, a6 = 0.088, dF = 0.107 (m).

    Examples
    --------
    >>> from symkin.robots import panda
    >>> panda().dof, panda().n_frames
    (7, 8)
    """
    t = coordinates("theta_1:8")
    d1, d3, d5, a3, a6, dF = _lengths("d_1 d_3 d_5 a_3 a_6 d_F")
    rows = [
        {"theta": t[0], "d": d1},
        {"theta": t[1], "alpha": -pi / 2},
        {"theta": t[2], "d": d3, "alpha": pi / 2},
        {"theta": t[3], "a": a3, "alpha": pi / 2},
        {"theta": t[4], "a": -a3, "d": d5, "alpha": -pi / 2},
        {"theta": t[5], "alpha": pi / 2},
        {"theta": t[6], "a": a6, "alpha": pi / 2},
        {"d": dF, "name": "Flange"},
    ]
    R = sp.Rational
    vals = {d1: R("0.333"), d3: R("0.316"), d5: R("0.384"), a3: R("0.0825"), a6: R("0.088"), dF: R("0.107")}
    return _finish(SerialChain.from_dh(rows, name="panda", parameters=vals), numeric)


#: Catalogue names (as used by the CLI) and their constructors.
CATALOGUE = {
    "planar-2r": planar_2r,
    "planar-3r": planar_3r,
    "scara": scara,
    "stanford": stanford,
    "puma560": puma560,
    "ur5": ur5,
    "spherical-wrist": spherical_wrist,
    "cylindrical": cylindrical,
    "panda": panda,
}


#: Other spellings :func:`get` accepts (after lower-casing, ``_`` and spaces → ``-``);
#: names also match with their hyphens left out (``planar2r``, ``puma-560``).
ALIASES = {"franka": "panda", "franka-panda": "panda", "2r": "planar-2r",
           "3r": "planar-3r", "wrist": "spherical-wrist", "stanford-arm": "stanford"}


def get(name: str, numeric: bool = False) -> SerialChain:
    """A catalogue robot by name (``"puma560"``, ``"planar-3r"``, ...).

    Raises
    ------
    KeyError
        For an unknown name: the message suggests the closest names of
        this catalogue and points to :func:`symkin.parallel.get` for closed
        mechanisms (the command line searches both).

    Examples
    --------
    >>> from symkin import robots
    >>> robots.get("planar_3r").name
    'planar-3r'
    >>> robots.get("Puma-560").name
    'puma560'
    >>> robots.get("puma")
    Traceback (most recent call last):
    ...
    KeyError: "unknown robot 'puma'; did you mean puma560? the catalogue has ...; closed-loop mechanisms are in symkin.parallel.get"
    """
    import difflib

    key = "-".join(str(name).lower().replace("_", " ").replace("-", " ").split())
    flat = {k.replace("-", ""): k for k in [*CATALOGUE, *ALIASES]}
    key = flat.get(key.replace("-", ""), key)
    key = ALIASES.get(key, key)
    if key in CATALOGUE:
        return CATALOGUE[key](numeric)
    # The closed-loop catalogue builds on this one, so it is named, not imported (no import circle).
    names = {**{k: k for k in CATALOGUE}, **ALIASES}
    near = dict.fromkeys(names[k] for k in difflib.get_close_matches(key, list(names), n=3, cutoff=0.5))
    hint = f"did you mean {' or '.join(near)}? " if near else ""
    raise KeyError(f"unknown robot {name!r}; {hint}the catalogue has {', '.join(sorted(CATALOGUE))}; "
                   "closed-loop mechanisms are in symkin.parallel.get")
