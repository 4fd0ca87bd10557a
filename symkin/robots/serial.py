"""A catalogue of classic manipulators, shared by tests, notebooks and the CLI.

Every robot is a function ``name(numeric=False)`` returning a
:class:`~symkin.chain.SerialChain`: with symbolic parameters (link lengths as
positive symbols, published values in ``chain.parameters``) or, with
``numeric=True``, with those values substituted. Joint variables are
:class:`~symkin.core.coordinates.Coordinate` s named ``theta_i`` (R) and ``d_i`` (P).

Examples
--------
>>> from symkin import robots
>>> sorted(robots.CATALOGUE)[:3]
['cylindrical', 'gen3', 'iiwa14']
>>> robots.puma560().kinds
('R', 'R', 'R', 'R', 'R', 'R')
"""

from __future__ import annotations

import sympy as sp
from sympy import pi

from ..chain import SerialChain
from ..core.coordinates import coordinates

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
    "iiwa14",
    "gen3",
    "mobile_iiwa",
    "snake20",
    "CATALOGUE",
    "LONG_CHAINS",
    "CLOSED_FORM",
    "ALIASES",
    "DISPLAY_NAMES",
    "display_name",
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


#: KUKA LBR iiwa 14 R820, modified DH (α_{i-1}, d_i) of joints 1 … 7 (a = 0, no θ offsets).
_IIWA_ALPHAS = (0, -pi / 2, pi / 2, pi / 2, -pi / 2, -pi / 2, pi / 2)
_IIWA_VALUES = (sp.Rational("0.360"), sp.Rational("0.420"), sp.Rational("0.400"), sp.Rational("0.126"))


def _iiwa_rows(thetas, d1, d3, d5, d7):
    """The seven iiwa 14 rows (modified DH); the last frame, ``Flange``, is at the flange."""
    ds = (d1, 0, d3, 0, d5, 0, d7)
    rows = [{"alpha": al, "d": d, "theta": t} for al, d, t in zip(_IIWA_ALPHAS, ds, thetas)]
    rows[-1]["name"] = "Flange"
    return rows


def iiwa14(numeric: bool = False) -> SerialChain:
    """KUKA LBR iiwa 14 R820 (7 R joints) in Craig's modified DH, frame 7 at the flange.

    Rows (α_{i-1}, a_{i-1}, d_i, θ_i), all a = 0 and no θ offsets:
    ``(0, 0, d1, θ1)``, ``(-π/2, 0, 0, θ2)``, ``(π/2, 0, d3, θ3)``,
    ``(π/2, 0, 0, θ4)``, ``(-π/2, 0, d5, θ5)``, ``(-π/2, 0, 0, θ6)``,
    ``(π/2, 0, d7, θ7)``. Values (m): d1 = 0.360 (base to shoulder),
    d3 = 0.420 (shoulder to elbow), d5 = 0.400 (elbow to wrist),
    d7 = 0.126 (wrist to the flange), so the flange is at height
    1.306 with the arm stretched out (q = 0). The last frame, named
    ``Flange``, is fixed to link 7 at the flange, with ẑ along joint 7.
    At q = 0 the joint axes are ẑ, ŷ, ẑ, -ŷ, ẑ, ŷ, ẑ of the base, the
    positive directions of KUKA's robot descriptions.

    References
    ----------
    KUKA, *LBR iiwa 7 R800, LBR iiwa 14 R820 specification* (dimensions of
    the 14 R820: 360, 420, 400, 126 mm). The DH table is the one widely used
    with it, e.g. Safeea & Neto, "KUKA Sunrise Toolbox", IEEE Robotics &
    Automation Magazine 26(1), 2019 (modified DH, these α and d), and, in
    standard DH with the same geometry (d_bs, d_se, d_ew, d_wf), Faria et
    al., *Mechanism and Machine Theory* 121, 2018.

    Examples
    --------
    >>> from symkin.robots import iiwa14
    >>> iiwa14().dof, iiwa14().frame_label(7)
    (7, 'Flange')
    >>> iiwa14(numeric=True).origin(7).subs({q: 0 for q in iiwa14().coordinates}).T
    Matrix([[0, 0, 653/500]])
    """
    t = coordinates("theta_1:8")
    d1, d3, d5, d7 = _lengths("d_1 d_3 d_5 d_7")
    vals = dict(zip((d1, d3, d5, d7), _IIWA_VALUES))
    return _finish(SerialChain.from_dh(_iiwa_rows(t, d1, d3, d5, d7), name="iiwa14", parameters=vals), numeric)


def gen3(numeric: bool = False) -> SerialChain:
    """Kinova Gen3 7-DoF (spherical wrist) in standard DH, Kinova's classic table, to the interface flange.

    The user guide's table "Classic DH parameters, 7 DoF spherical wrist"
    (θ_i, d_i, a_i, α_i), all a = 0: a fixed base row ``(0, 0, 0, π)``, then
    ``(θ1, d1, 0, π/2)``, ``(θ2 + π, d2, 0, π/2)``, ``(θ3 + π, d3, 0, π/2)``,
    ``(θ4 + π, d4, 0, π/2)``, ``(θ5 + π, d5, 0, π/2)``, ``(θ6 + π, 0, 0, π/2)``,
    ``(θ7 + π, d7, 0, π)``. Values (m), as the guide writes them:
    d1 = -(0.1564 + 0.1284), d2 = -(0.0054 + 0.0064), d3 = -(0.2104 + 0.2104),
    d4 = -(0.0064 + 0.0064), d5 = -(0.2084 + 0.1059), d7 = -(0.1059 + 0.0615).
    The d_i are real symbols (their values are negative), as the UR5's a2, a3.

    Frames: symkin's frame 1 is the guide's frame 0 (the base turned by π
    about x̂), frame k + 1 the guide's frame k, so joint k turns about ẑ of
    frame k (standard DH); the last frame, named ``Flange``, is the guide's
    frame 7, the interface module (tool flange). At q = 0 the arm stands
    straight up, the joint axes are -ẑ, ŷ, -ẑ, ŷ, -ẑ, ŷ, -ẑ of the base and
    the flange frame is parallel to it.

    References
    ----------
    Kinova, *KINOVA Gen3 Ultra lightweight robot, User Guide*, table of the
    classic DH parameters of the 7 DoF spherical-wrist robot.

    Examples
    --------
    >>> from symkin.robots import gen3
    >>> arm = gen3(numeric=True)
    >>> arm.dof, arm.n_frames, arm.frame_label(8)
    (7, 8, 'Flange')
    >>> arm.origin(8).subs({q: 0 for q in arm.coordinates}).T   # stretched out, two small side offsets
    Matrix([[0, -123/5000, 11873/10000]])
    """
    q = coordinates("theta_1:8")
    d = sp.symbols("d_1:6 d_7", real=True)
    d1, d2, d3, d4, d5, d7 = d
    rows = [{"alpha": pi, "joint": "fixed"},
            {"theta": q[0], "d": d1, "alpha": pi / 2},
            {"theta": q[1] + pi, "d": d2, "alpha": pi / 2},
            {"theta": q[2] + pi, "d": d3, "alpha": pi / 2},
            {"theta": q[3] + pi, "d": d4, "alpha": pi / 2},
            {"theta": q[4] + pi, "d": d5, "alpha": pi / 2},
            {"theta": q[5] + pi, "alpha": pi / 2},
            {"theta": q[6] + pi, "d": d7, "alpha": pi, "name": "Flange"}]
    R = sp.Rational
    vals = {d1: -(R("0.1564") + R("0.1284")), d2: -(R("0.0054") + R("0.0064")), d3: -(R("0.2104") + R("0.2104")),
            d4: -(R("0.0064") + R("0.0064")), d5: -(R("0.2084") + R("0.1059")), d7: -(R("0.1059") + R("0.0615"))}
    return _finish(SerialChain.from_dh(rows, "standard", name="gen3", parameters=vals), numeric)


def mobile_iiwa(numeric: bool = False) -> SerialChain:
    """A 12-axis mobile manipulator (PPRPR base and torso + iiwa 14), modified DH, to the flange.

    Joints: d1 moves the base along x̂_0, d2 along ŷ_0, θ3 turns it about the
    vertical ẑ_0 (the floor frame {0} has ẑ up), d4 lifts the torso, θ5
    pitches it about the base's lateral axis (ŷ of the base at θ5 = 0), and
    θ6 … θ12 are the KUKA LBR iiwa 14 R820 on top of the torso (rows of
    :func:`iiwa14`, lengths d_bs, d_se, d_ew, d_wf). Rows (α_{i-1}, a_{i-1},
    d_i, θ_i): a fixed ``(0, 0, 0, π/2)``, then ``(π/2, 0, d1, π/2)``,
    ``(π/2, 0, d2, π/2)``, ``(π/2, 0, h_B, θ3)``, ``(0, a_B, d4, 0)``,
    ``(-π/2, 0, 0, θ5)``, the fixed torso top ``(π/2, 0, l_T, 0)``, and the
    iiwa rows ``(0, 0, d_bs, θ6)`` … ``(π/2, 0, d_wf, θ12)``; the last frame
    is named ``Flange``. With every joint at 0 the torso stands upright, the
    arm is stretched out above it and the flange frame is parallel to {0},
    at (a_B, 0, h_B + l_T + 1.306).

    Values (m): the iiwa 14's published d_bs = 0.360, d_se = 0.420,
    d_ew = 0.400, d_wf = 0.126; the base and torso are illustrative (no one
    product): h_B = 0.4 (yaw frame height), a_B = 0.2 (torso column ahead of
    the yaw axis), l_T = 0.3 (pitch axis to the arm's base).

    References
    ----------
    As :func:`iiwa14` for the arm (Faria et al. 2018 name its lengths d_bs,
    d_se, d_ew, d_wf); the base follows the usual PPR model of a holonomic
    mobile base.

    Examples
    --------
    >>> from symkin.robots import mobile_iiwa
    >>> arm = mobile_iiwa()
    >>> arm.dof, "".join(k for k in arm.kinds if k != "fixed")
    (12, 'PPRPRRRRRRRR')
    >>> mobile_iiwa(numeric=True).origin(14).subs({q: 0 for q in arm.coordinates}).T
    Matrix([[1/5, 0, 1003/500]])
    """
    d1, d2, t3, d4, t5 = coordinates("d_1 d_2 theta_3 d_4 theta_5")
    t = coordinates("theta_6:13")
    hB, aB, lT, dbs, dse, dew, dwf = _lengths("h_B a_B l_T d_bs d_se d_ew d_wf")
    rows = [{"theta": pi / 2, "joint": "fixed"},
            {"alpha": pi / 2, "d": d1, "theta": pi / 2},
            {"alpha": pi / 2, "d": d2, "theta": pi / 2},
            {"alpha": pi / 2, "d": hB, "theta": t3},
            {"a": aB, "d": d4},
            {"alpha": -pi / 2, "theta": t5},
            {"alpha": pi / 2, "d": lT, "joint": "fixed"},
            *_iiwa_rows(t, dbs, dse, dew, dwf)]
    R = sp.Rational
    vals = {hB: R("0.4"), aB: R("0.2"), lT: R("0.3"), **dict(zip((dbs, dse, dew, dwf), _IIWA_VALUES))}
    return _finish(SerialChain.from_dh(rows, name="mobile-iiwa", parameters=vals), numeric)


def snake20(numeric: bool = False) -> SerialChain:
    """A 20-axis planar snake (20 R joints about parallel ẑ axes), modified DH, tool at the tip.

    Rows ``(0, 0, 0, θ1)``, ``(0, l_1, 0, θ2)``, …, ``(0, l_19, 0, θ20)``
    and the fixed tool frame ``(0, l_20, 0, 0)`` at the tip of link 20, as
    :func:`planar_3r` with 20 links. Values: l_i = 0.1 m (a 2 m snake).

    Examples
    --------
    >>> from symkin.robots import snake20
    >>> arm = snake20()
    >>> arm.dof, arm.n_frames, arm.frame_label(21)
    (20, 21, 'Tool')
    >>> snake20(numeric=True).origin(21).subs({q: 0 for q in arm.coordinates}).T
    Matrix([[2, 0, 0]])
    """
    t = coordinates("theta_1:21")
    ls = _lengths("l_1:21")
    rows = [{"theta": t[0]}]
    rows += [{"a": ls[i - 1], "theta": t[i]} for i in range(1, 20)]
    rows.append({"a": ls[19], "name": "Tool"})
    vals = {li: sp.Rational(1, 10) for li in ls}
    return _finish(SerialChain.from_dh(rows, name="snake20", parameters=vals), numeric)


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
    "iiwa14": iiwa14,
    "gen3": gen3,
    "mobile-iiwa": mobile_iiwa,
    "snake20": snake20,
}


#: The robots' own names, for titles (the catalogue's names are slugs for the command line).
DISPLAY_NAMES = {
    "planar-2r": "Planar 2R arm", "planar-3r": "Planar 3R manipulator", "scara": "SCARA", "stanford": "Stanford arm",
    "puma560": "PUMA 560", "ur5": "UR5", "spherical-wrist": "Spherical wrist", "cylindrical": "Cylindrical arm",
    "panda": "Franka Emika Panda", "iiwa14": "KUKA LBR iiwa 14", "gen3": "Kinova Gen3",
    "mobile-iiwa": "Mobile KUKA LBR iiwa", "snake20": "Planar 20-link snake",
}


def display_name(name: str) -> str:
    """A robot's name for a title: the catalogue's display name of a catalogue slug, else ``name`` itself.

    Examples
    --------
    >>> from symkin.robots.serial import display_name
    >>> display_name("puma560"), display_name("ur5"), display_name("my_arm")
    ('PUMA 560', 'UR5', 'my_arm')
    """
    return DISPLAY_NAMES.get(name, name)


#: Catalogue arms with :data:`symkin.model.form.PROGRAM_DOF` joints or more: ``chain.jacobian()``
#: gives them in program form, and their closed forms take seconds (tests of closed-form
#: properties leave them out; ``tests/test_catalogue_scale.py`` and ``tests/test_program.py`` take them).
LONG_CHAINS = ("mobile-iiwa", "snake20")

#: The rest: closed forms in well under a second to a few seconds.
CLOSED_FORM = tuple(n for n in CATALOGUE if n not in LONG_CHAINS)


#: Other spellings :func:`get` accepts (after lower-casing, ``_`` and spaces → ``-``);
#: names also match with their hyphens left out (``planar2r``, ``puma-560``).
ALIASES = {"franka": "panda", "franka-panda": "panda", "2r": "planar-2r",
           "3r": "planar-3r", "wrist": "spherical-wrist", "stanford-arm": "stanford",
           "iiwa": "iiwa14", "kuka-iiwa": "iiwa14", "lbr-iiwa": "iiwa14", "kinova-gen3": "gen3",
           "mobile-manipulator": "mobile-iiwa", "snake": "snake20"}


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
