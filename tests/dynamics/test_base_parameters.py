"""Base inertial parameters: the Khalil–Bennis rules against the books, SYMORO's RX-90 output and the numeric rank.

Tier 1: symbolic — the regrouped expressions of the planar 2R (Khalil and Dombre's example, Spong's θ₁…θ₅),
the PUMA 560 count (36 inertial, 48 with Fv, Fc: SymPyBotics and Gautier's count) and the Stäubli RX-90
(every expression equal to SYMORO's ``Robots/RX90/RX90_regp.txt``, from its ``RX90.par``).
Tier 2: numeric — symbolic count = QR rank for random chains of 3–12 axes (prismatic joints first too, gravity
in several directions, with rotor and friction columns), and the identities ``Y B K = Y``,
``Y π = Y_b π_b``, ``K π`` = the expressions, with a regressor built from the inverse dynamics program.
Tier 3: peer — the NumPy-only pivoted QR against SciPy's (one test, marked peer and slow).
"""

import numpy as np
import pytest
import sympy as sp

from symkin import robots
from symkin.chain import SerialChain
from symkin.core.coordinates import coordinates
from symkin.dynamics.base_parameters import (BaseParameters, _householder_qrp, _numeric_regressor, base_parameters,
                                             random_states)
from symkin.errors import InputError, ShapeError
from symkin.model.inertia import STANDARD_NAMES, Body, Drive, symbolic_body
from symkin.robots.random_chains import random_dh_chain

pytestmark = pytest.mark.numeric

S = sp.Symbol


def _r(name):
    return S(name, real=True)


def _sym(name):
    """``XX_3`` as symbolic_body makes it (its mass carries other assumptions than the rest), ``Ia_3`` real."""
    head, _, j = name.rpartition("_")
    return symbolic_body(int(j)).standard()[head] if head in STANDARD_NAMES else _r(name)


def _std(*names):
    return [_sym(n) for n in names]


def _length(bp, name):
    """The chain's own length symbol ``name`` (with whatever assumptions the catalogue gave it)."""
    return next(s for s in bp.K.free_symbols if str(s) == name)


def _values(bp, chain):
    pv = {str(k): v for k, v in chain.parameters.items()}
    return {s: pv[str(s)] for s in bp.K.free_symbols}


# --------------------------------------------------------------------------- tier 1: the planar 2R
@pytest.mark.symbolic
def test_planar_2r_gravity_across_the_plane():
    # Khalil and Dombre, §12.5 example (planar 2R, gravity along z₀): ZZ1R = ZZ1 + L2² M2, ZZ2, MX2, MY2
    bp = base_parameters(robots.planar_2r())
    ZZ1, ZZ2, MX2, MY2, M2 = _std("ZZ_1", "ZZ_2", "MX_2", "MY_2", "M_2")
    l1 = _length(bp, "l_1")
    assert bp.method == "rules" and bp.rank == 4 and len(bp.standard) == 20
    assert [str(s) for s in bp.names] == ["ZZR_1", "ZZ_2", "MX_2", "MY_2"]
    assert sp.expand(bp.base[0] - (ZZ1 + l1 ** 2 * M2)) == 0
    assert list(bp.base[1:]) == [ZZ2, MX2, MY2]


@pytest.mark.symbolic
def test_planar_2r_gravity_in_the_plane():
    arm = robots.planar_2r().with_inertia("symbolic", gravity=(0, -S("g", positive=True), 0))
    bp = base_parameters(arm)
    MX1, MY1, M2 = _std("MX_1", "MY_1", "M_2")
    l1 = _length(bp, "l_1")
    assert [str(s) for s in bp.names] == ["ZZR_1", "MXR_1", "MY_1", "ZZ_2", "MX_2", "MY_2"]
    assert sp.expand(bp.base[1] - (MX1 + l1 * M2)) == 0 and bp.base[2] == MY1


@pytest.mark.symbolic
def test_spong_theta_are_combinations_of_the_base_parameters():
    # Spong, Hutchinson, Vidyasagar, Robot Modeling and Control, §9.3 / §7 (1st ed.): COMs on the links at lc_i,
    # θ1 = m1 lc1² + m2 (l1² + lc2²) + I1 + I2, θ2 = m2 l1 lc2, θ3 = m2 lc2² + I2, θ4 = m1 lc1 + m2 l1, θ5 = m2 lc2.
    # Their five are not independent once l1 is known (θ2 = l1 θ5): the minimal set has four nonzero members.
    m1, m2, lc1, lc2, I1, I2, g = sp.symbols("m1 m2 lc1 lc2 I1 I2 g", positive=True)
    arm = robots.planar_2r().with_inertia("symbolic", gravity=(0, -g, 0))
    bp = base_parameters(arm)
    l1 = _length(bp, "l_1")
    bodies = [Body(m1, com=(lc1, 0, 0), inertia=sp.diag(0, 0, I1)), Body(m2, com=(lc2, 0, 0), inertia=sp.diag(0, 0, I2))]
    vals = {}
    for j, b in enumerate(bodies, start=1):
        vals.update({_sym(f"{k}_{j}"): v for k, v in b.standard().items()})
    pb = {str(n): sp.expand(e.xreplace(vals)) for n, e in zip(bp.names, bp.base)}
    theta = [m1 * lc1 ** 2 + m2 * (l1 ** 2 + lc2 ** 2) + I1 + I2, m2 * l1 * lc2, m2 * lc2 ** 2 + I2,
             m1 * lc1 + m2 * l1, m2 * lc2]
    ours = [pb["ZZR_1"] + pb["ZZ_2"], l1 * pb["MX_2"], pb["ZZ_2"], pb["MXR_1"], pb["MX_2"]]
    assert all(sp.expand(a - b) == 0 for a, b in zip(theta, ours))
    assert pb["MY_1"] == 0 and pb["MY_2"] == 0


# --------------------------------------------------------------------------- tier 1: PUMA 560 and RX-90
@pytest.mark.symbolic
def test_puma560_counts():
    puma = robots.puma560()
    bp = base_parameters(puma)
    assert bp.method == "rules" and bp.rank == 36 and len(bp.standard) == 60
    per_link = [sum(1 for n in bp.names if str(n).endswith(f"_{j}")) for j in range(1, 7)]
    assert per_link == [1, 7, 7, 7, 7, 7]
    assert base_parameters(puma, friction=True).rank == 48
    assert base_parameters(puma, method="numeric", friction=True).rank == 48
    # Ia_1, Ia_2 group into ZZR_1, ZZR_2 (z2 ⊥ z1), Ia_3 … Ia_6 stay (SYMORO's RX-90 table)
    assert base_parameters(puma, armature=True).rank == 40


def _rx90():
    # SYMORO, Robots/RX90/RX90.par: modified DH (Khalil's d = a_{j-1}, r = d_j), all revolute, G = (0, 0, G3)
    q = coordinates("q_1:7")
    D3, RL4 = sp.symbols("D3 RL4", positive=True)
    al = [0, sp.pi / 2, 0, -sp.pi / 2, sp.pi / 2, -sp.pi / 2]
    a = [0, 0, D3, 0, 0, 0]
    d = [0, 0, 0, RL4, 0, 0]
    rows = [dict(alpha=al[i], a=a[i], d=d[i], theta=q[i]) for i in range(6)]
    return SerialChain.from_dh(rows, name="rx90", parameters={"D3": 0.45, "RL4": 0.45}), D3, RL4


@pytest.mark.symbolic
def test_rx90_matches_symoro():
    rx, D3, RL4 = _rx90()
    bp = base_parameters(rx, armature=True)
    assert bp.rank == 40 == base_parameters(rx, method="numeric", armature=True).rank
    P = {str(n): e for n, e in zip(bp.names, bp.base)}
    v = {f"{k}{j}": _sym(f"{k}_{j}") for k in ("XX", "XY", "XZ", "YY", "YZ", "ZZ", "MX", "MY", "MZ", "M", "Ia")
         for j in range(1, 7)}
    MR4 = v["M4"] + v["M5"] + v["M6"]
    MR3 = v["M3"] + MR4
    YYR2 = MR3 * D3 ** 2 + v["YY2"] + v["YY3"]
    symoro = {   # RX90_regp.txt, the intermediate LamM14 = RL4², LamMS134 = 2 RL4, LamM43 = D3² written out
        "XXR_6": v["XX6"] - v["YY6"], "XXR_5": v["XX5"] - v["YY5"] + v["YY6"], "ZZR_5": v["YY6"] + v["ZZ5"],
        "MYR_5": v["MY5"] + v["MZ6"], "XXR_4": v["XX4"] - v["YY4"] + v["YY5"], "ZZR_4": v["YY5"] + v["ZZ4"],
        "MYR_4": v["MY4"] - v["MZ5"],
        "XXR_3": RL4 ** 2 * MR4 + 2 * RL4 * v["MZ4"] + v["XX3"] - v["YY3"] + v["YY4"],
        "ZZR_3": RL4 ** 2 * MR4 + 2 * RL4 * v["MZ4"] + v["YY4"] + v["ZZ3"],
        "MYR_3": MR4 * RL4 + v["MY3"] + v["MZ4"],
        "XXR_2": v["XX2"] + v["YY3"] - YYR2, "XZR_2": -D3 * v["MZ3"] + v["XZ2"],
        "ZZR_2": v["Ia2"] + D3 ** 2 * MR3 + v["ZZ2"], "MXR_2": D3 * MR3 + v["MX2"],
        "ZZR_1": v["Ia1"] + YYR2 + v["ZZ1"],
    }
    regrouped = {k for k, e in P.items() if e != _sym(k) and e != _r(k)}
    assert regrouped == set(symoro)
    for k, e in symoro.items():
        assert sp.expand(P[k] - e) == 0, k
    kept = {k for k in P if k not in symoro}
    assert kept == {"XY_2", "YZ_2", "MY_2", "Ia_3", "Ia_4", "Ia_5", "Ia_6"} | {
        f"{k}_{j}" for j in range(3, 7) for k in ("XY", "XZ", "YZ", "MX")} | {"ZZ_6", "MY_6"}


@pytest.mark.symbolic
def test_result_printing():
    bp = base_parameters(robots.planar_2r())
    assert repr(bp) == "<BaseParameters of planar-2r: 4 of 20 (1 regrouped), method='rules'>"
    tex = bp._repr_latex_()
    assert r"ZZ_{1R} &=" in tex and "MX_{2}" in tex
    assert bp.as_dict()[_r("ZZR_1")] == bp.base[0]


# --------------------------------------------------------------------------- tier 2: count = rank, identities
def _identities(chain, bp, seed=3):
    Y = _numeric_regressor(chain, random_states(chain, 25, seed), any(str(s).startswith("Fv") for s in bp.standard),
                           any(str(s).startswith("Ia") for s in bp.standard)).reshape(-1, len(bp.standard))
    K = np.array(bp.K.xreplace(_values(bp, chain)), dtype=float)
    B = np.array(bp.B, dtype=float)
    scale = np.abs(Y).max()
    assert np.abs(K @ B - np.eye(bp.rank)).max() < 1e-12
    assert np.abs(Y @ B @ K - Y).max() < 1e-10 * scale
    rng = np.random.default_rng(seed)
    pi = rng.standard_normal(len(bp.standard))
    assert np.abs(Y @ pi - bp.base_regressor(Y) @ (K @ pi)).max() < 1e-10 * scale * np.abs(pi).max()
    sub = dict(zip(bp.standard, pi)) | _values(bp, chain)
    ev = np.array([float(e.xreplace(sub)) if e != 0 else 0.0 for e in bp.base])
    assert np.allclose(ev, K @ pi, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("n", [3, 4, 6, 8, 12])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_rules_count_equals_numeric_rank(n, seed):
    ch = random_dh_chain(n, seed)
    a = base_parameters(ch, method="rules")
    b = base_parameters(ch, method="numeric")
    assert a.rank == b.rank
    _identities(ch, a)


@pytest.mark.parametrize("n,seed", [(2, 2), (3, 0), (3, 12), (3, 20), (4, 5), (5, 3), (6, 7)])
@pytest.mark.parametrize("gravity", [None, (0, 9.81, 0), (1.0, 2.0, 3.0)])
def test_prismatic_heavy_chains_with_rotors_and_friction(n, seed, gravity):
    ch = random_dh_chain(n, seed, prismatic=0.5)
    if gravity is not None:
        ch = ch.with_inertia("symbolic", gravity=gravity)
    a = base_parameters(ch, method="rules", armature=True, friction=True)
    b = base_parameters(ch, method="numeric", armature=True, friction=True)
    assert a.rank == b.rank
    _identities(ch, a)
    _identities(ch, b)


def test_numeric_identities_and_exact_coefficients():
    puma = robots.puma560()
    bp = base_parameters(puma, method="numeric", seed=4)
    assert bp.method == "numeric" and bp.rank == 36
    assert bp.info["rows"] >= 2 * len(bp.standard)
    _identities(puma, bp)
    # the rank gap is wide: the last kept |R_ii| and the first dropped one are orders of magnitude apart
    d = bp.info["diag_R"]
    assert d[bp.rank - 1] > 1e6 * bp.info["tol"] > 1e6 * d[bp.rank]
    # planar 2R, l = 1: ZZR_1 = ZZ_1 + M_2 exactly
    p2 = base_parameters(robots.planar_2r(), method="numeric")
    ZZ1, M2 = _std("ZZ_1", "M_2")
    assert ZZ1 + M2 in p2.base


@pytest.mark.peer
@pytest.mark.slow
def test_numpy_qr_agrees_with_scipy():
    from scipy.linalg import qr

    ch = random_dh_chain(5, 1)
    Y = _numeric_regressor(ch, random_states(ch, 20, 0)).reshape(-1, 50)
    R, piv = _householder_qrp(Y)
    _, R2, piv2 = qr(Y, mode="economic", pivoting=True)
    tol = 1e3 * max(Y.shape) * np.finfo(float).eps * abs(R2[0, 0])
    assert (np.abs(np.diag(R)) > tol).sum() == (np.abs(np.diag(R2)) > tol).sum() == base_parameters(ch).rank
    assert np.allclose(np.abs(np.diag(R)), np.abs(np.diag(R2)), rtol=1e-8, atol=tol)


def test_auto_and_numeric_for_an_irregular_chain():
    q = coordinates("q_1:4")
    rows = [dict(theta=q[0]), dict(alpha=0.3, a=0.2, theta=q[1]), dict(alpha=sp.pi / 2, a=0.1, theta=q[2])]
    ch = SerialChain.from_dh(rows, name="skew")
    with pytest.raises(InputError, match='method="numeric"'):
        base_parameters(ch, method="rules")
    bp = base_parameters(ch)
    assert bp.method == "numeric" and bp.rank == base_parameters(ch, method="numeric").rank
    _identities(ch, bp)


def test_numeric_bodies_are_replaced():
    arm = robots.planar_2r().with_inertia([Body(1, com=(0.5, 0, 0), inertia=sp.diag(0, 0.1, 0.1)),
                                          Body(2, com=(0.5, 0, 0), inertia=sp.diag(0, 0.2, 0.2))])
    assert base_parameters(arm).base == base_parameters(robots.planar_2r()).base


def test_bad_input():
    ch = robots.planar_2r()
    with pytest.raises(InputError, match="method must be one of"):
        base_parameters(ch, method="qr")
    with pytest.raises(InputError, match="samples"):
        base_parameters(ch, method="numeric", samples=0)
    with pytest.raises(InputError, match="tol must be positive"):
        base_parameters(ch, method="numeric", tol=0)
    with pytest.raises(InputError, match="tol must be positive"):
        base_parameters(ch, method="numeric", tol=-1e-9)
    assert isinstance(base_parameters(ch, method="numeric", samples=3), BaseParameters)


def test_the_regressors_columns_are_the_base_parameters_standard_order():
    """``regressor`` and ``base_parameters`` agree on the columns: ``Y_b π_b = Y π`` with the regressor module's Y."""
    from symkin.dynamics.regressor import regressor, standard_parameters

    rng = np.random.default_rng(2712)
    arm = robots.puma560(numeric=True).with_inertia("symbolic")
    bp = base_parameters(arm, friction=True, armature=True)
    names = standard_parameters(arm, friction=True, armature=True).names
    assert tuple(map(str, bp.standard)) == names
    Y = regressor(arm, form="program", friction=True, armature=True).lambdify()
    q, qd, qdd = (rng.uniform(-np.pi, np.pi, (20, 6)) for _ in range(3))
    Ys = np.asarray(Y(q, qd, qdd))
    pi = rng.normal(size=len(names))
    K = np.array(bp.K, dtype=float)
    np.testing.assert_allclose(bp.base_regressor(Ys) @ (K @ pi), Ys @ pi, rtol=1e-10, atol=1e-10)


@pytest.mark.parametrize("make", [lambda: robots.puma560(), lambda: random_dh_chain(7, seed=3),
                                  lambda: random_dh_chain(9, seed=5, prismatic=0.4)],
                         ids=["puma560", "random-7", "random-9-prismatic"])
@pytest.mark.parametrize("extra", [False, True], ids=["inertial", "with-drives"])
def test_tau_in_the_base_parameters_is_tau(make, extra):
    """The Newton–Euler program run on ``π' = B π_b`` gives the chain's τ at ``π_b = K π``, π random."""
    from symkin.dynamics.programs import inverse_dynamics_program

    rng = np.random.default_rng(27)
    arm = make()
    bp = base_parameters(arm, friction=extra, armature=extra)
    sym = arm.with_inertia("symbolic")
    if extra:
        sym = sym.with_inertia(sym.bodies, drives=[Drive(sp.Symbol(f"Ia_{j}", real=True), 1,
                                                         sp.Symbol(f"Fv_{j}", real=True),
                                                         sp.Symbol(f"Fc_{j}", real=True)) for j in range(1, 1 + arm.dof)])
    params = {**{str(k): v for k, v in arm.parameters.items()}, "g": 9.81}
    full = inverse_dynamics_program(sym, friction=extra)
    base = bp.inverse_dynamics_program(arm, friction=extra)
    groups = list(full.lambdify_args())
    f_full = full.lambdify(args=groups + [list(bp.standard)], params=params)
    f_base = base.lambdify(args=groups + [list(bp.names)], params=params)
    pi = rng.uniform(0.1, 1.0, len(bp.standard))
    lengths = {s: params[s.name] for s in bp.K.free_symbols}     # K holds the lengths
    pib = np.array(bp.K.xreplace(lengths), dtype=float) @ pi
    n = arm.dof
    for _ in range(10):
        q, qd, qdd = (rng.uniform(-np.pi, np.pi, n) for _ in range(3))
        want = np.asarray(f_full(q, qd, qdd, pi), float).ravel()
        np.testing.assert_allclose(np.asarray(f_base(q, qd, qdd, pib), float).ravel(), want, rtol=1e-10,
                                   atol=1e-10 * max(1.0, np.abs(want).max()))
    assert base.count_ops() < full.count_ops()


def test_the_base_regressor_program_is_the_regressors_base_columns():
    from symkin.dynamics.regressor import regressor

    rng = np.random.default_rng(31)
    arm = robots.puma560(numeric=True).with_inertia("symbolic")
    bp = base_parameters(arm)
    Y = regressor(arm, form="program")
    Yb = bp.base_regressor_program(Y)
    assert Yb.shape == (6, bp.rank) and Yb.count_ops() < Y.count_ops()
    q, qd, qdd = (rng.uniform(-np.pi, np.pi, (15, 6)) for _ in range(3))
    np.testing.assert_allclose(np.asarray(Yb.lambdify()(q, qd, qdd)), bp.base_regressor(Y.lambdify()(q, qd, qdd)),
                               rtol=1e-12, atol=1e-12)


POST_CHAINS = {"ur5": lambda: robots.ur5(), "stanford": lambda: robots.stanford(), "scara": lambda: robots.scara(),
               "random-standard-6": lambda: SerialChain.from_dh(
                   [{"alpha": a, "a": l, "d": d, "theta": q} for a, l, d, q in zip(
                       (sp.pi / 2, 0, 0, sp.pi / 2, -sp.pi / 2, 0), (0, 0.4, 0.35, 0, 0, 0),
                       (0.3, 0, 0, 0.1, 0.1, 0.08), coordinates("q_1:7"))], convention="standard",
                   name="random-standard-6")}


@pytest.mark.parametrize("name", POST_CHAINS)
@pytest.mark.parametrize("method", ["rules", "numeric"])
def test_both_methods_combine_the_joint_frames_parameters(name, method):
    """Chains whose bodies sit after each row's ``post`` (standard DH): ``K`` combines the parameters of the
    joint frames, those of the regressor: ``Y B K = Y`` and ``τ_b(K π) = Y π`` with the regressor's ``Y``."""
    from symkin.dynamics.regressor import regressor

    rng = np.random.default_rng(5)
    arm = POST_CHAINS[name]()
    assert any(s.post != sp.eye(4) for s in arm.steps)        # the case the joint frames matter for
    try:
        bp = base_parameters(arm, method=method, friction=True, armature=True)
    except InputError:
        assert method == "rules"
        pytest.skip(f"{name} is not regular for the rules")
    Yp = regressor(arm, form="program", friction=True, armature=True, symbolic_inertia=True)
    params = {**{str(k): v for k, v in (Yp.parameters or {}).items()}, "g": 9.81}
    n = arm.dof
    q, qd, qdd = (rng.uniform(-np.pi, np.pi, (12, n)) for _ in range(3))
    Y = np.asarray(Yp.lambdify(params=params)(q, qd, qdd))
    lengths = {s: params[s.name] for s in bp.K.free_symbols}
    K = np.array(bp.K.xreplace(lengths), dtype=float)
    np.testing.assert_allclose(bp.base_regressor(Y) @ K, Y, rtol=1e-9, atol=1e-9 * np.abs(Y).max())
    pi = rng.uniform(0.1, 1.0, len(bp.standard))
    tau_b = bp.inverse_dynamics_program(arm).lambdify(args=list(Yp.lambdify_args()) + [list(bp.names)],
                                                     params=params)
    for k in range(3):
        np.testing.assert_allclose(np.asarray(tau_b(q[k], qd[k], qdd[k], K @ pi), float).ravel(), Y[k] @ pi,
                                   rtol=1e-9, atol=1e-9 * max(1.0, np.abs(Y[k] @ pi).max()))


def test_base_parameters_refuse_friction_models_they_do_not_derive_and_foreign_regressors():
    arm = robots.planar_2r()
    for bad in ("stiction", ("viscous",), ("viscous", "coulomb", "offset")):
        with pytest.raises(InputError, match="friction must be True"):
            base_parameters(arm, friction=bad)
    bp = base_parameters(arm)
    with pytest.raises(ShapeError, match="Y has 24 columns"):
        bp.base_regressor(np.zeros((2, 24)))
    with pytest.raises(InputError, match="not planar-3r's"):
        bp.inverse_dynamics_program(robots.planar_3r())
