"""Parallel manipulators: loop-closure Jacobians, singularity types, statics.

Three tiers, as elsewhere: symbolic closed forms against derivations done by
hand here (sources cited at each test), numeric checks along trajectories
that satisfy the loop closure (solved numerically, rates by central finite
differences), and singular configurations built geometrically.

Sources: C. Gosselin & J. Angeles, "Singularity analysis of closed-loop
kinematic chains", IEEE Trans. Robot. Autom. 6(3), 1990 (types I–III, the
four-bar and planar examples); R. L. Norton, *Design of Machinery*, §6.7
(four-bar angular velocity ratio); A. Ghosal, *Robotics: Fundamental Concepts
and Analysis*, OUP 2006, §4.4 (Stewart platform J⁻¹ rows [s_iᵀ, (R b_i × s_i)ᵀ]);
E. F. Fichter, "A Stewart platform-based manipulator", IJRR 5(2), 1986
(the platform turned ±90° about the vertical is singular); J.-P. Merlet,
"Singular configurations of parallel manipulators and Grassmann geometry",
IJRR 8(5), 1989 (leg lines meeting one line).
"""

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import fsolve

import symkin
from support import EXACT_TOL, FD_STEP, FD_TOL
from symkin import SerialChain, coordinates
from symkin.chain import Link, Prismatic, Revolute
from symkin.parallel import (
    ClosedLoop,
    MechanismError,
    five_bar,
    five_bar_ik,
    four_bar,
    get,
    stewart_gough,
    three_rpr,
)
from symkin.core.simplification import is_trig_zero, trig_equal
from symkin.report.loop_documents import derivation

pytestmark = pytest.mark.symbolic

th, ph, ps = coordinates("theta phi psi")
a, b, c, d = sp.symbols("a b c d", positive=True)


def _num(mech):
    """Parameter values by name."""
    return {str(k): float(v) for k, v in mech.parameters.items()}


def _central(f, t, h=FD_STEP):
    return (f(t + h) - f(t - h)) / (2 * h)


# ---------------------------------------------------------------------------
# Four-bar: symbolic
# ---------------------------------------------------------------------------

def test_four_bar_jacobians_match_hand_derivation():
    # Hand: F = [a cθ + b cφ - d - c cψ, a sθ + b sφ - c sψ]; N = (cφ, sφ) annihilates
    # ∂F/∂φ = b(-sφ, cφ); N ∂F/∂ψ = c sin(φ - ψ)·(-1)·(-1), N ∂F/∂θ = a sin(φ - θ)·(-1).
    v = four_bar().velocity()
    assert trig_equal(v.J_x, sp.Matrix([[c * sp.sin(ph - ps)]]))
    assert trig_equal(v.J_theta, sp.Matrix([[a * sp.sin(th - ph)]]))
    # the elimination row annihilates the passive column
    _, _, Jp = four_bar().constraint_jacobians()
    assert (v.elimination * Jp).applyfunc(sp.simplify) == sp.zeros(1, 1)


def test_four_bar_velocity_ratio_norton():
    # Norton, Design of Machinery, eq. 6.18b: ω4 = (a ω2 / c) sin(θ2 - θ3) / sin(θ4 - θ3)
    ratio = four_bar().velocity().forward()[0]
    assert is_trig_zero(sp.expand_trig(sp.together(ratio - a * sp.sin(th - ph) / (c * sp.sin(ps - ph)))).as_numer_denom()[0])


def test_four_bar_agrees_with_freudenstein_form():
    # Eliminating φ: G(θ, ψ) = (c cψ + d - a cθ)² + (c sψ - a sθ)² - b² = 0 (Freudenstein), so
    # ψ̇/θ̇ = -G_θ / G_ψ. On the loop closure b cφ = d + c cψ - a cθ, b sφ = c sψ - a sθ.
    G = (c * sp.cos(ps) + d - a * sp.cos(th)) ** 2 + (c * sp.sin(ps) - a * sp.sin(th)) ** 2 - b**2
    ratio = four_bar().velocity().forward()[0]
    num, den = sp.fraction(sp.together(sp.expand_trig(ratio)))
    expr = num * G.diff(ps) + den * G.diff(th)  # = 0 iff ratio = -G_θ/G_ψ
    expr = sp.expand(expr * b**2).subs({sp.cos(ph): (d + c * sp.cos(ps) - a * sp.cos(th)) / b,
                                        sp.sin(ph): (c * sp.sin(ps) - a * sp.sin(th)) / b})
    assert is_trig_zero(sp.expand(expr))


def test_four_bar_singularity_types():
    s = four_bar().singularities()
    assert [str(t) for t in s.I] == ["I: sin(phi - theta) = 0"]
    assert [str(t) for t in s.II] == ["II: sin(phi - psi) = 0"]
    assert len(s.III) == 1 and len(s.III[0].conditions) == 2
    assert "limit" in s.I[0].reading and "collinear" in s.II[0].reading
    assert s["II"] == s.II
    with pytest.raises(KeyError):
        s["IV"]


# ---------------------------------------------------------------------------
# 3-RPR: symbolic
# ---------------------------------------------------------------------------

def test_three_rpr_jacobians_match_hand_derivation():
    # Hand (Gosselin & Angeles 1990, §IV, planar 3-dof): F_i = ρ_i² - L_iᵀ L_i, L_i = p + R b_i - a_i,
    # dF_i = 2ρ_i dρ_i - 2 L_iᵀ (dp + dφ k × R b_i), so J_θ = diag(2ρ_i), J_x row i = -2[L_iᵀ, (R b_i × L_i)_z].
    m = three_rpr()
    rho, (x, y, phi) = m.actuated, m.output
    a2x, a3x, a3y, b2x, b3x, b3y = sp.symbols("a_2x a_3x a_3y b_2x b_3x b_3y", real=True)
    A = [(0, 0), (a2x, 0), (a3x, a3y)]
    B = [(0, 0), (b2x, 0), (b3x, b3y)]
    R = sp.Matrix([[sp.cos(phi), -sp.sin(phi)], [sp.sin(phi), sp.cos(phi)]])
    rows = []
    for (ax, ay), bb in zip(A, B):
        r = R * sp.Matrix(bb)
        L = sp.Matrix([x, y]) + r - sp.Matrix([ax, ay])
        rows.append([-2 * L[0], -2 * L[1], -2 * (r[0] * L[1] - r[1] * L[0])])
    v = m.velocity()
    assert trig_equal(v.J_x, sp.Matrix(rows))
    assert v.J_theta == sp.diag(*[2 * r for r in rho])
    # the inverse map has rows [s_iᵀ, (R b_i × s_i)_z] with s_i = L_i / ρ_i
    inv = v.inverse()
    assert trig_equal(sp.diag(*rho) * inv, -sp.Matrix(rows) / 2)


def test_three_rpr_singularity_types():
    s = three_rpr().singularities()
    assert sorted(str(t) for t in s.I) == ["I: rho_1 = 0", "I: rho_2 = 0", "I: rho_3 = 0"]
    assert len(s.II) == 1 and "concurrent" in s.II[0].reading
    assert len(s.III) == 3
    # the factored det J_x equals the determinant of the hand Jacobian
    assert is_trig_zero(s.det_II - three_rpr().velocity().J_x.det())


@pytest.mark.slow  # long derivation: 3-RPR from legs, its force singularities
def test_three_rpr_type_ii_when_legs_concurrent_or_parallel(rng):
    m = three_rpr()
    for _ in range(5):
        # choose the pose and the concurrency point Q, then place the base points on the lines B_i Q
        x, y, phi = rng.uniform(-0.5, 0.5), rng.uniform(0.2, 0.8), rng.uniform(-1, 1)
        R = np.array([[np.cos(phi), -np.sin(phi)], [np.sin(phi), np.cos(phi)]])
        bpts = rng.uniform(-1, 1, (3, 2))
        Bw = np.array([x, y]) + bpts @ R.T
        Q = rng.uniform(-1, 1, 2)
        concurrent = [Bw[i] + rng.uniform(1.5, 3) * (Q - Bw[i]) for i in range(3)]
        u = rng.normal(size=2)
        parallel = [Bw[i] + rng.uniform(0.5, 2) * u for i in range(3)]
        generic = [Bw[i] + rng.uniform(0.5, 2) * rng.normal(size=2) for i in range(3)]
        dets = []
        for base in (concurrent, parallel, generic):
            mm = three_rpr(base=[tuple(p) for p in base], platform=[tuple(p) for p in bpts])
            f = mm.det_function("II")
            rho = [np.linalg.norm(base[i] - Bw[i]) for i in range(3)]
            dets.append(f(np.array(rho + [x, y, phi])))
        assert abs(dets[0]) < 1e-12 and abs(dets[1]) < 1e-12
        assert abs(dets[2]) > 1e-6


def test_three_rpr_default_geometry_singular_pose_exact():
    # In the default geometry a_1 = b_1 = 0 and a_2, b_2 on the x axes. Pose: φ = 0, platform at (x, y);
    # leg 1 lies on the line through 0 and (x, y); put Q = 2 (x, y) and a_2, a_3 on the lines B_i Q.
    m = three_rpr()
    x0, y0 = sp.Rational(1, 3), sp.Rational(1, 2)
    b2x, b3x, b3y = sp.Rational(2, 5), sp.Rational(1, 10), sp.Rational(3, 10)
    Q = sp.Matrix([2 * x0, 2 * y0])
    B2, B3 = sp.Matrix([x0 + b2x, y0]), sp.Matrix([x0 + b3x, y0 + b3y])
    t2 = -B2[1] / (Q - B2)[1]  # where the line B2 Q meets the x axis
    A2 = B2 + t2 * (Q - B2)
    A3 = B3 + 3 * (Q - B3)
    names = dict(zip(sp.symbols("a_2x a_3x a_3y b_2x b_3x b_3y", real=True), (A2[0], A3[0], A3[1], b2x, b3x, b3y)))
    x, y, phi = m.output
    det = m.singularities().det_II.xreplace(names).xreplace({x: x0, y: y0, phi: 0})
    assert sp.simplify(det) == 0


# ---------------------------------------------------------------------------
# 5-bar and legs
# ---------------------------------------------------------------------------

def test_five_bar_from_legs_jacobians():
    # Leg i: tip = A_i + l1 u(θ_i) + l2 u(θ_i + φ_i); N = u(θ_i + φ_i)ᵀ annihilates l2 u⊥(θ_i + φ_i):
    # J_x row i = u(θ_i + φ_i)ᵀ (sign after the common factor l_2 is removed), J_θ = -l1 sin φ_i.
    m = five_bar()
    t1, t2 = m.actuated
    p1, p2 = m.passive
    l1 = sp.Symbol("l_1", positive=True)
    v = m.velocity()
    assert trig_equal(v.J_x, sp.Matrix([[sp.cos(t1 + p1), sp.sin(t1 + p1)], [sp.cos(t2 + p2), sp.sin(t2 + p2)]]))
    assert trig_equal(v.J_theta, sp.diag(-l1 * sp.sin(p1), -l1 * sp.sin(p2)))
    s = m.singularities()
    assert [str(t) for t in s.II] == ["II: sin(phi_1 - phi_2 + theta_1 - theta_2) = 0"]
    assert len(s.I) == 2 and len(s.III) == 2


@pytest.mark.slow  # long derivation: 3-RPR from legs, its force singularities
def test_three_rpr_from_legs_matches_ik_form(rng):
    ref = three_rpr(numeric=True)
    al = coordinates("alpha_1:4")
    rho = ref.actuated
    x, y, phi = ref.output
    vals = _num(three_rpr())
    base = [(0, 0, 0), (vals["a_2x"], 0, 0), (vals["a_3x"], vals["a_3y"], 0)]
    plat = [(0, 0), (vals["b_2x"], 0), (vals["b_3x"], vals["b_3y"])]
    legs = [SerialChain((Link(Revolute(al[i])), Link(Prismatic(rho[i], (1, 0, 0))))) for i in range(3)]
    m = ClosedLoop.from_legs(legs, plat, (x, y), rho, orientation=(phi,), bases=base, name="3-RPR legs")
    assert m.passive == al and len(m.velocity().removed) == 3  # ρ_i: where a leg's angle is undefined
    fl = m.lambdify(m.velocity().forward())
    fr = ref.lambdify(ref.velocity().forward())
    for _ in range(5):
        pose = np.array([rng.uniform(-0.2, 0.6), rng.uniform(0.3, 0.9), rng.uniform(-0.5, 0.5)])
        Rm = np.array([[np.cos(pose[2]), -np.sin(pose[2])], [np.sin(pose[2]), np.cos(pose[2])]])
        L = [pose[:2] + Rm @ np.array(plat[i]) - np.array(base[i][:2]) for i in range(3)]
        r = [np.linalg.norm(Li) for Li in L]
        angles = [np.arctan2(Li[1], Li[0]) for Li in L]
        np.testing.assert_allclose(fl(np.array(r + angles + list(pose))), fr(np.array(r + list(pose))),
                                   rtol=1e-9, atol=1e-12)


@pytest.mark.slow  # long derivation: the Stewart-Gough platform (6x6)
def test_stewart_from_ups_legs_matches_ik_form(rng):
    ref = stewart_gough()
    vals = _num(ref)
    A = [(vals[f"a_{i}x"], vals[f"a_{i}y"], 0.0) for i in range(1, 7)]
    B = [(vals[f"b_{i}x"], vals[f"b_{i}y"], 0.0) for i in range(1, 7)]
    u, w, rho = coordinates("u_1:7"), coordinates("w_1:7"), ref.actuated
    legs = [SerialChain((Link(Revolute(u[i], (0, 0, 1))), Link(Revolute(w[i], (0, 1, 0))),
                         Link(Prismatic(rho[i], (0, 0, 1))))) for i in range(6)]
    m = ClosedLoop.from_legs(legs, B, ref.output[:3], rho, orientation=ref.output[3:], bases=A)
    assert m.twist is not None and m.velocity().J_x.shape == (6, 6)
    fi = m.lambdify(m.velocity().inverse())
    fr = ref.lambdify(ref.velocity().inverse())
    for _ in range(3):
        pose = np.concatenate([rng.uniform(-0.1, 0.1, 2), [rng.uniform(0.8, 1.2)], rng.uniform(-0.3, 0.3, 3)])
        R = np.array(symkin.euler("ZYX", sp.symbols("p q r")).subs(dict(zip(sp.symbols("p q r"), pose[3:]))),
                     dtype=float)
        L = [pose[:3] + R @ np.array(B[i]) - np.array(A[i]) for i in range(6)]
        r = [np.linalg.norm(Li) for Li in L]
        uu = [np.arctan2(Li[1], Li[0]) for Li in L]
        ww = [np.arctan2(np.hypot(Li[0], Li[1]), Li[2]) for Li in L]
        q = np.array(r + [v for pair in zip(uu, ww) for v in pair] + list(pose))  # passive: u_1, w_1, u_2, ...
        q_ref = np.array(r + list(pose))
        np.testing.assert_allclose(m.lambdify("F")(q), 0, atol=1e-12)
        np.testing.assert_allclose(fi(q), fr(q_ref), rtol=1e-9, atol=1e-12)


# ---------------------------------------------------------------------------
# Numeric: J_x ẋ + J_θ θ̇ = 0 along feasible trajectories
# ---------------------------------------------------------------------------

def test_four_bar_relation_along_trajectory(rng):
    m = four_bar()
    F = m.lambdify("F")
    Jx, Jt = m.lambdify("J_x"), m.lambdify("J_theta")
    state = {"phi": 0.9, "psi": 1.6}
    dF = m.lambdify(m.equations.jacobian(m.variables))

    def config(t):  # θ(t) driven; φ, ψ from the loop closure (scipy fsolve, continued along t)
        theta = 0.4 + 0.7 * t + 0.2 * np.sin(3 * t)
        sol = fsolve(lambda z: F(np.array([theta, z[0], z[1]])), [state["phi"], state["psi"]],
                     fprime=lambda z: dF(np.array([theta, z[0], z[1]]))[:, 1:], xtol=1e-13)
        return np.array([theta, *sol])

    for t in np.linspace(0, 2, 6):
        q = config(t)
        state.update(phi=q[1], psi=q[2])
        assert np.max(np.abs(F(q))) < 1e-12
        qd = _central(config, t)
        res = Jx(q) @ qd[2:] + Jt(q) @ qd[:1]
        assert np.max(np.abs(res)) < FD_TOL
        # and the symkin Newton solver finds the same configuration
        sol = m.solve({"theta": q[0]}, {"phi": q[1] + 0.01, "psi": q[2] - 0.01})
        assert abs(sol["psi"] - q[2]) < 1e-10


def test_five_bar_relation_along_trajectory(rng):
    m = five_bar()
    F = m.lambdify("F")
    Jx, Jt = m.lambdify("J_x"), m.lambdify("J_theta")
    x0, y0 = 0.5, 1.3
    t1, t2, p1, p2 = five_bar_ik(x0, y0)
    guess = [float(p1), float(p2), x0, y0]
    dF = m.lambdify(m.equations.jacobian(m.variables))

    def config(t):  # actuators driven, passive angles and output point from the loop closure
        th = np.array([float(t1) + 0.3 * np.sin(t), float(t2) - 0.2 * t])
        sol = fsolve(lambda z: F(np.concatenate([th, z])), guess,
                     fprime=lambda z: dF(np.concatenate([th, z]))[:, 2:], xtol=1e-13)
        return np.concatenate([th, sol])

    for t in np.linspace(0, 1, 5):
        q = config(t)
        guess[:] = q[2:]
        qd = _central(config, t)
        res = Jx(q) @ qd[4:] + Jt(q) @ qd[:2]
        assert np.max(np.abs(res)) < FD_TOL
        # the full (unreduced) relation holds as well
        Jx0, Jt0, Jp0 = (m.lambdify(M) for M in m.constraint_jacobians())
        full = Jx0(q) @ qd[4:] + Jt0(q) @ qd[:2] + Jp0(q) @ qd[2:4]
        assert np.max(np.abs(full)) < FD_TOL


def test_three_rpr_relation_and_forward_kinematics(rng):
    m = three_rpr()
    vals = _num(m)
    A = np.array([[0, 0], [vals["a_2x"], 0], [vals["a_3x"], vals["a_3y"]]])
    B = np.array([[0, 0], [vals["b_2x"], 0], [vals["b_3x"], vals["b_3y"]]])
    Jx, Jt, F = m.lambdify("J_x"), m.lambdify("J_theta"), m.lambdify("F")
    c0, c1 = rng.uniform(-0.3, 0.3, 3) + [0.3, 0.5, 0], rng.uniform(-0.2, 0.2, 3)

    def pose(t):
        return c0 + c1 * np.sin(t) + 0.1 * c1[::-1] * t**2

    def config(t):  # inverse kinematics in closed form: ρ_i = |p + R b_i - a_i|
        x, y, phi = pose(t)
        R = np.array([[np.cos(phi), -np.sin(phi)], [np.sin(phi), np.cos(phi)]])
        rho = np.linalg.norm(np.array([x, y]) + B @ R.T - A, axis=1)
        return np.concatenate([rho, [x, y, phi]])

    for t in np.linspace(-1, 1, 7):
        q = config(t)
        qd = _central(config, t)
        assert np.max(np.abs(Jx(q) @ qd[3:] + Jt(q) @ qd[:3])) < FD_TOL
        # forward kinematics by Newton from a perturbed guess recovers the pose
        sol = m.solve(dict(zip(("rho_1", "rho_2", "rho_3"), q[:3])),
                      dict(zip(("x", "y", "phi"), q[3:] + 0.02)))
        np.testing.assert_allclose([sol["x"], sol["y"], sol["phi"]], q[3:], atol=1e-9)


def _rotation_zyx(al, be, ga):
    cz, sz, cy, sy, cx, sx = np.cos(al), np.sin(al), np.cos(be), np.sin(be), np.cos(ga), np.sin(ga)
    Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    return Rz @ Ry @ Rx


def _stewart_points(m):
    v = _num(m)
    A = np.array([[v[f"a_{i}x"], v[f"a_{i}y"], 0.0] for i in range(1, 7)])
    B = np.array([[v[f"b_{i}x"], v[f"b_{i}y"], 0.0] for i in range(1, 7)])
    return A, B


@pytest.mark.slow  # long derivation: the Stewart-Gough platform (6x6)
def test_stewart_relation_along_trajectory_and_plucker_rows(rng):
    m = stewart_gough()
    A, B = _stewart_points(m)
    Jx, Jt, Jinv = m.lambdify("J_x"), m.lambdify("J_theta"), m.lambdify(m.velocity().inverse())
    c0 = np.array([0.05, -0.02, 1.0, 0.1, -0.05, 0.08])
    c1 = rng.uniform(-0.1, 0.1, 6)

    def pose(t):
        return c0 + c1 * np.sin(2 * t)

    def rho(t):
        p = pose(t)
        return np.linalg.norm(p[:3] + B @ _rotation_zyx(*p[3:]).T - A, axis=1)

    for t in np.linspace(0, 1.5, 4):
        p = pose(t)
        q = np.concatenate([rho(t), p])
        R = _rotation_zyx(*p[3:])
        Rd = _central(lambda s: _rotation_zyx(*pose(s)[3:]), t)
        W = Rd @ R.T
        twist = np.concatenate([_central(lambda s: pose(s)[:3], t), [W[2, 1], W[0, 2], W[1, 0]]])
        rhod = _central(rho, t)
        assert np.max(np.abs(Jx(q) @ twist + Jt(q) @ rhod)) < FD_TOL
        # Ghosal §4.4: rows of J⁻¹ are [s_iᵀ, (R b_i × s_i)ᵀ]
        L = p[:3] + B @ R.T - A
        s = L / np.linalg.norm(L, axis=1)[:, None]
        rows = np.hstack([s, np.cross(B @ R.T, s)])
        np.testing.assert_allclose(Jinv(q), rows, atol=EXACT_TOL)


# ---------------------------------------------------------------------------
# Stewart type II: constructed geometrically
# ---------------------------------------------------------------------------

@pytest.mark.slow  # long derivation: the Stewart-Gough platform (6x6)
def test_stewart_fichter_rotation_singular():
    f = stewart_gough().det_function("II")
    for z in (0.8, 1.0, 1.5):
        for al in (np.pi / 2, -np.pi / 2):
            assert abs(f(np.r_[np.ones(6), 0, 0, z, al, 0, 0])) < 1e-10
        assert abs(f(np.r_[np.ones(6), 0, 0, z, 0.3, 0, 0])) > 1.0
    s = stewart_gough().singularities()
    assert s.det_II is None and s.II == () and len(s.I) == 6  # det J_x left to numerics


@pytest.mark.slow  # long derivation: the Stewart-Gough platform (6x6)
def test_stewart_legs_meeting_a_common_line_singular(rng):
    # Merlet (1989): six lines that all meet one line have rank ≤ 5.
    pose = np.array([0.05, 0.02, 1.0, 0.2, 0.1, -0.1])
    R = _rotation_zyx(*pose[3:])
    B = np.c_[rng.uniform(-0.5, 0.5, (6, 2)), np.zeros(6)]
    Bw = pose[:3] + B @ R.T
    q0, u = rng.normal(size=3), rng.normal(size=3)
    for common in (True, False):
        Q = q0 + rng.uniform(-1, 1, (6, 1)) * u if common else Bw + rng.normal(size=(6, 3))
        A = Bw + rng.uniform(1.2, 2.0, (6, 1)) * (Q - Bw)
        m = stewart_gough(base_points=[tuple(p) for p in A], platform_points=[tuple(p) for p in B])
        rho = np.linalg.norm(Bw - A, axis=1)
        det = m.det_function("II")(np.r_[rho, pose])
        assert (abs(det) < 1e-9) == common


# ---------------------------------------------------------------------------
# Statics
# ---------------------------------------------------------------------------

def test_four_bar_statics_by_virtual_work():
    m = four_bar()
    T = sp.Symbol("T", real=True)  # torque the rocker exerts on its load
    tau = m.actuator_forces([T])[0]
    # τ θ̇ = T ψ̇ for every motion: τ = T · (ψ̇/θ̇)
    assert is_trig_zero(sp.together(tau - T * m.velocity().forward()[0]).as_numer_denom()[0])


@pytest.mark.slow  # long derivation: 3-RPR from legs, its force singularities
def test_three_rpr_force_singularities_are_type_ii(rng):
    m = three_rpr()
    w = sp.symbols("f_x f_y n_z", real=True)
    tau = m.actuator_forces(w)
    den = sp.fraction(sp.together(tau[0]))[1]
    # the only denominator factors that can vanish are those of det J_x (type II)
    typeII = {s.conditions[0].factor for s in m.singularities().II}
    facs = {f for f, _ in sp.factor_list(den)[1] if f.free_symbols}
    assert facs == typeII
    # numerically: virtual work τᵀ ρ̇ = wᵀ ẋ, and at a concurrent-leg pose a moment about the
    # concurrency point cannot be supported while a force through it can
    x, y, phi = 0.3, 0.6, 0.2
    Rm = np.array([[np.cos(phi), -np.sin(phi)], [np.sin(phi), np.cos(phi)]])
    bpts = np.array([[0.0, 0.0], [0.4, 0.0], [0.1, 0.3]])
    Bw = np.array([x, y]) + bpts @ Rm.T
    Q = np.array([0.5, -0.4])
    base = [Bw[i] + t * (Q - Bw[i]) for i, t in enumerate((1.5, 2.0, 2.6))]  # not a similar triangle
    mm = three_rpr(base=[tuple(p) for p in base], platform=[tuple(p) for p in bpts])
    at = dict(zip(("rho_1", "rho_2", "rho_3"), [np.linalg.norm(base[i] - Bw[i]) for i in range(3)]))
    at.update(x=x, y=y, phi=phi)
    moment_about_Q = np.array([0.0, 0.0, 1.0])
    _, residual = mm.actuator_forces(moment_about_Q, at=at)
    assert residual > 1e-3
    f = np.array([1.0, 2.0])
    force_through_Q = np.array([f[0], f[1], Q[0] * f[1] - Q[1] * f[0]])  # moment about O of f applied at Q
    _, residual = mm.actuator_forces(force_through_Q, at=at)
    assert residual < 1e-9
    # away from it, any wrench is supported, by τᵀ ρ̇ = wᵀ ẋ
    at2 = dict(at, x=0.1, y=0.8)
    at2.update(zip(("rho_1", "rho_2", "rho_3"),
                   np.linalg.norm(np.array([0.1, 0.8]) + bpts @ Rm.T - np.array(base), axis=1)))
    assert abs(mm.det_function("II")(mm._vector(at2))) > 1e-3
    tau_n, residual = mm.actuator_forces(moment_about_Q, at=at2)
    assert residual < 1e-9
    fx = mm.lambdify(mm.velocity().forward())(mm._vector(at2))
    rhod = np.array([0.3, -0.2, 0.5])
    np.testing.assert_allclose(tau_n @ rhod, moment_about_Q @ (fx @ rhod), atol=1e-12)


@pytest.mark.slow  # long derivation: the Stewart-Gough platform (6x6)
def test_stewart_statics_leg_forces(rng):
    m = stewart_gough()
    A, B = _stewart_points(m)
    pose = np.array([0.02, 0.03, 1.1, 0.1, 0.05, -0.1])
    R = _rotation_zyx(*pose[3:])
    L = pose[:3] + B @ R.T - A
    rho = np.linalg.norm(L, axis=1)
    at = dict(zip([str(c) for c in m.variables], np.r_[rho, pose]))
    w = rng.normal(size=6)
    tau, residual = m.actuator_forces(w, at=at)
    s = L / rho[:, None]
    # Σ τ_i [s_i; R b_i × s_i] = w: leg forces along the legs balance the wrench
    np.testing.assert_allclose(np.hstack([s, np.cross(B @ R.T, s)]).T @ tau, w, atol=1e-10)
    assert residual < 1e-10
    with pytest.raises(MechanismError, match="at="):
        m.actuator_forces(sp.symbols("w_1:7"))


# ---------------------------------------------------------------------------
# Batches, LaTeX, documents
# ---------------------------------------------------------------------------

def test_det_over_a_grid_of_poses():
    m = three_rpr()
    f = m.lambdify(m.singularities().det_II, args=[m.output])
    X, Y = np.meshgrid(np.linspace(-1, 1, 21), np.linspace(-1, 1, 11))
    grid = np.stack([X, Y, np.full_like(X, 0.3)], axis=-1)
    D = f(grid)
    assert D.shape == (11, 21)
    g = m.det_function("II")
    q = np.concatenate([np.ones(X.shape + (3,)), grid], axis=-1)
    np.testing.assert_allclose(g(q), D, rtol=1e-9, atol=1e-12)
    # 5-bar: det J_x over an (x, y) grid through the closed-form inverse kinematics
    fb = five_bar()
    t1, t2, p1, p2 = five_bar_ik(X + 0.5, Y + 1.0)
    qq = np.stack([t1, t2, p1, p2, X + 0.5, Y + 1.0], axis=-1)
    ok = ~np.isnan(qq).any(axis=-1)
    assert np.max(np.abs(fb.lambdify("F")(qq[ok]))) < 1e-12
    assert fb.det_function("II")(qq[ok]).shape == (ok.sum(),)


@pytest.mark.slow  # derives the Stewart-Gough document
def test_latex_and_derivation():
    fb = four_bar()
    tex = fb._repr_latex_()
    assert tex.startswith("$$") and "[J_{x}]" in tex and r"\dot{\psi}" in tex and r"- b c_{\phi}" in tex
    assert "J_{x}" in fb.velocity()._repr_latex_()
    doc = derivation(stewart_gough(), "jacobian")
    assert "J_theta" in doc.to_text() and r"\begin{document}" in doc.to_latex()
    assert "With respect to the platform twist [v; omega]:" in doc.to_text()
    assert r"\mathbf{t} = [\mathbf{v};\ \omega]" in doc.to_latex()
    assert "F(theta, phi, x) = " in four_bar().to_derivation("constraints").to_text()
    full = fb.to_derivation("all")
    text = full.to_text()
    assert "II: sin(phi - psi) = 0" in text and "det" in text
    assert "det J_x is not expanded" in derivation(stewart_gough(), "singularities").to_text()
    with pytest.raises(ValueError, match="what must be"):
        derivation(fb, "nonsense")
    with pytest.raises(TypeError):
        derivation(symkin.robots.planar_2r())
    assert get("Stewart-Gough") is stewart_gough and get("5-bar") is five_bar
    with pytest.raises(KeyError, match="catalogue"):
        get("delta")


def test_numeric_catalogue_and_repr():
    m = four_bar(numeric=True)
    assert not m.equations.free_symbols - set(m.variables)
    assert "1 actuated, 1 passive, 1 output" in repr(m)
    assert five_bar(numeric=True).velocity().J_x.shape == (2, 2)


# ---------------------------------------------------------------------------
# Bad input
# ---------------------------------------------------------------------------

def test_bad_mechanisms_raise_mechanism_error():
    F = [a * sp.cos(th) + b * sp.cos(ph) - d - c * sp.cos(ps), a * sp.sin(th) + b * sp.sin(ph) - c * sp.sin(ps)]
    assert issubclass(MechanismError, symkin.SymkinError) and issubclass(MechanismError, ValueError)
    with pytest.raises(MechanismError, match="need exactly 2"):
        ClosedLoop(F[:1], (th,), (ph,), (ps,))
    with pytest.raises(MechanismError, match="both actuated and output"):
        ClosedLoop(F, (th,), (ph,), (th,))
    with pytest.raises(MechanismError, match="listed twice"):
        ClosedLoop(F, (th, th), (ph,), (ps,))
    with pytest.raises(MechanismError, match="not declared"):
        ClosedLoop(F[1:], (th,), (), (ps,))
    with pytest.raises(MechanismError, match="appears in no equation"):
        q, = coordinates("q")
        ClosedLoop([ps - th, ph - th], (th, q), (ph,), (ps,))
    with pytest.raises(MechanismError, match="Coordinate"):
        ClosedLoop(F, (sp.Symbol("theta"),), (ph,), (ps,))
    with pytest.raises(MechanismError, match="at least one actuated"):
        ClosedLoop([ps - ph, ph], (), (ph,), (ps,))
    with pytest.raises(MechanismError, match="wrench must have 1"):
        four_bar().actuator_forces([1, 2])
    with pytest.raises(MechanismError, match="did not converge"):
        four_bar().solve({"theta": 0.0}, {"phi": 0.0, "psi": 0.0}, maxiter=0)
    with pytest.raises(MechanismError, match="give 1 known"):
        four_bar().solve({}, {"theta": 0, "phi": 0, "psi": 0})


def test_bad_legs_raise_mechanism_error():
    t1, t2, p1, p2, x, y, z = coordinates("theta_1 theta_2 phi_1 phi_2 x y z")
    l1, l2 = sp.symbols("l_1 l_2", positive=True)

    def leg(t, p):
        return SerialChain.from_dh([{"theta": t}, {"a": l1, "theta": p}, {"a": l2}])

    legs = [leg(t1, p1), leg(t2, p2)]
    with pytest.raises(MechanismError, match="2 legs but 1 platform points"):
        ClosedLoop.from_legs(legs, [(0, 0)], (x, y), (t1, t2))
    with pytest.raises(MechanismError, match="1 bases for 2 legs"):
        ClosedLoop.from_legs(legs, [(0, 0), (0, 0)], (x, y), (t1, t2), bases=[(0, 0)])
    with pytest.raises(MechanismError, match="not a SerialChain"):
        ClosedLoop.from_legs([legs[0], "leg"], [(0, 0), (0, 0)], (x, y), (t1, t2))
    with pytest.raises(MechanismError, match="in legs 1 and 2"):
        ClosedLoop.from_legs([legs[0], leg(t2, p1)], [(0, 0), (0, 0)], (x, y), (t1, t2))
    with pytest.raises(MechanismError, match="not a joint of any leg"):
        ClosedLoop.from_legs(legs, [(0, 0), (0, 0)], (x, y), (t1, z))
    with pytest.raises(MechanismError, match="both a leg joint and a platform"):
        ClosedLoop.from_legs(legs, [(0, 0), (0, 0)], (x, p2), (t1, t2))
    with pytest.raises(MechanismError, match="2-vectors"):
        ClosedLoop.from_legs(legs, [(0, 0), (0, 0, 0)], (x, y), (t1, t2))
    with pytest.raises(MechanismError, match="2 position coordinates"):
        ClosedLoop.from_legs(legs, [(0, 0), (0, 0)], (x, y, z), (t1, t2))
    tilted = SerialChain.from_dh([{"theta": t1}, {"alpha": sp.pi / 2, "a": l1, "theta": p1}, {"a": l2}])
    with pytest.raises(MechanismError, match="leaves the plane"):
        ClosedLoop.from_legs([tilted, legs[1]], [(0, 0), (0, 0)], (x, y), (t1, t2))
    rigid = SerialChain.from_dh([{"a": l1}])
    with pytest.raises(MechanismError, match="does not reach the platform"):
        ClosedLoop.from_legs([rigid, legs[1]], [(0, 0), (0, 0)], (x, y), (t2,))
    # three actuators on a 2-dof 5-bar: the equation count no longer matches
    with pytest.raises(MechanismError, match="need exactly"):
        ClosedLoop.from_legs(legs, [(0, 0), (0, 0)], (x, y), (t1, t2, p1))
