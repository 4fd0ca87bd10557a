"""The program form (symkin.core.program): same values as the closed forms, linear size, numbers at 30 axes.

Tier 1/2: for every catalogue arm, the program's Jacobian and FK equal the
closed forms at exact random rational configurations; the Jacobian columns
are the finite differences of the program's own FK; its operation count
grows linearly (a deterministic count, not a time). Tier 3: a 30-axis random
chain's program Jacobian, compiled, against Pinocchio's computeFrameJacobian.
"""

import numpy as np
import pytest
import sympy as sp

from symkin import robots
from symkin.core.program import Program
from symkin.kinematics.program_builders import fk_program, jacobian_program
from symkin.model.form import PROGRAM_DOF
from symkin.robots.random_chains import random_dh_chain

from support import NUMERIC_SLOW_ARMS, slow_when

pytestmark = pytest.mark.numeric


def _rational_point(symbols, seed):
    rng = np.random.default_rng(seed)
    return {s: sp.Float(sp.Rational(int(rng.integers(-300, 300)), 97), 40) for s in symbols}  # 40 digits


@pytest.mark.parametrize("name", slow_when(sorted(robots.CLOSED_FORM), NUMERIC_SLOW_ARMS))
def test_program_equals_the_closed_forms(name):
    arm = robots.get(name)
    P, J = arm.jacobian(form="program"), arm.jacobian(form="closed")
    F = fk_program(arm)
    T = arm.transform(arm.n_frames)
    for seed in range(3):
        vals = _rational_point(sorted(J.free_symbols | P.free_symbols | T.free_symbols, key=str), seed)
        dj = (P.subs(vals) - J.xreplace(vals)).evalf(40)
        dt = (F.subs(vals) - T.xreplace(vals)).evalf(40)
        assert max(abs(x) for x in dj) < 1e-25 and max(abs(x) for x in dt) < 1e-25


@pytest.mark.parametrize("frame", [2, 6])
def test_program_in_another_frame_is_the_rotated_base_one(frame):
    arm = robots.puma560()
    P, J = arm.jacobian(frame=frame, form="program"), arm.jacobian(frame=frame, form="closed")
    vals = _rational_point(sorted(J.free_symbols | P.free_symbols, key=str), 7)
    assert max(abs(x) for x in (P.subs(vals) - J.xreplace(vals)).evalf(40)) < 1e-25
    assert P.frame == frame


@pytest.mark.parametrize("name", slow_when(["puma560", "stanford", "scara", "planar_3r", "ur5"], NUMERIC_SLOW_ARMS))
def test_link_velocities_program_equals_the_closed_forms(name):
    """Eqs. 13-16: every link's [V; ω] in its own frame, program against the simplified closed forms."""
    arm = robots.get(name)
    P, vel = arm.link_velocities(form="program"), arm.link_velocities()
    assert P.shape == (6, arm.n_frames) and P.kind == "velocities"
    closed = sp.Matrix.hstack(*[vel[i].twist for i in range(1, arm.n_frames + 1)])
    vals = _rational_point(sorted(P.free_symbols | closed.free_symbols, key=str), 5)
    assert max(abs(x) for x in (P.subs(vals) - closed.xreplace(vals)).evalf(40)) < 1e-25


@pytest.mark.slow  # a 20-axis program against differences
def test_last_link_velocity_is_the_jacobian_times_the_rates_at_20_axes():
    """V_N = J q̇ (eq. 18's general form), both as programs, in frame {N}: 20 axes, numbers."""
    ch = random_dh_chain(20, seed=4, numeric=True)
    N = ch.n_frames
    vel = ch.link_velocities(form="auto")
    assert isinstance(vel, Program) and vel.shape == (6, N)
    f, jac = vel.lambdify(), ch.jacobian(frame=N, form="program").lambdify()
    rng = np.random.default_rng(8)
    for _ in range(5):
        q, qd = rng.uniform(-np.pi, np.pi, ch.dof), rng.normal(size=ch.dof)
        np.testing.assert_allclose(f(q, qd)[:, -1], jac(q) @ qd, atol=1e-11)
    with pytest.raises(ValueError, match="form must be"):
        ch.link_velocities(form="fast")


def test_jacobian_columns_are_finite_differences_of_the_programs_fk():
    ch = random_dh_chain(14, seed=3, numeric=True)
    fk = fk_program(ch).lambdify()
    jac = ch.jacobian(form="program").lambdify()
    rng = np.random.default_rng(11)
    h = 1e-6
    for _ in range(5):
        q = rng.uniform(-np.pi, np.pi, ch.dof)
        J = jac(q)
        for k in range(ch.dof):
            dq = np.zeros(ch.dof)
            dq[k] = h
            Tp, Tm = fk(q + dq), fk(q - dq)
            dp = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
            dR = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h)
            W = dR @ fk(q)[:3, :3].T                  # eq. 3: skew(omega) = R_dot R^T
            w = np.array([W[2, 1], W[0, 2], W[1, 0]])
            np.testing.assert_allclose(J[:3, k], dp, atol=1e-7)
            np.testing.assert_allclose(J[3:, k], w, atol=1e-7)


@pytest.mark.slow  # Jacobian programs of 6- to 30-axis chains
def test_operation_count_grows_linearly():
    per_axis = {}
    for n in (6, 12, 18, 24, 30):
        per_axis[n] = jacobian_program(random_dh_chain(n, seed=0)).count_ops() / n
    assert max(per_axis.values()) <= 40, per_axis
    assert per_axis[30] <= 1.5 * per_axis[12], per_axis  # linear: the per-axis cost does not grow


@pytest.mark.slow  # closed forms of 9- and 10-axis chains (seconds each), for their operation counts
@pytest.mark.parametrize("n", [PROGRAM_DOF, PROGRAM_DOF + 1])
def test_program_is_never_larger_than_the_closed_form_from_nine_axes(n):
    """Where form='auto' picks the program it is no bigger than the closed form after CSE (counts, not times)."""
    from symkin import count_ops_cse

    for seed in range(4):
        ch = random_dh_chain(n, seed)
        assert ch.jacobian().form == "program"
        program, closed = ch.jacobian().count_ops(), count_ops_cse(ch.jacobian(form="closed").matrix)
        assert program <= closed, (n, seed, program, closed)


def test_auto_form_and_its_errors():
    assert robots.panda().jacobian().form == "closed"
    big = random_dh_chain(PROGRAM_DOF, seed=1)
    assert isinstance(big.jacobian(), Program) and big.jacobian().form == "program"
    assert random_dh_chain(PROGRAM_DOF - 1, seed=1).jacobian().form == "closed"
    # a decimal twist angle (not a multiple of pi/2 written exactly): the program at any length, with
    # cos(0.3) folded to a number; the closed form agrees
    from symkin import SerialChain, coordinates
    from symkin.model.form import prefers_program
    q = coordinates("q_1:4")
    dec = SerialChain.from_dh([dict(alpha=0, a=0, d=0, theta=q[0]), dict(alpha=sp.Rational(3, 10), a=1, d=0,
                                                                           theta=q[1]),
                               dict(alpha=0.5, a=2, d=sp.Rational(1, 2), theta=q[2])])
    assert prefers_program(dec) and dec.jacobian().form == "program"
    assert not any(f.args[0].is_number for f in dec.jacobian().expand().atoms(sp.cos, sp.sin))
    vals = {c: sp.Rational(k + 1, 7) for k, c in enumerate(q)}
    diff = (dec.jacobian().subs(vals) - dec.jacobian(form="closed").xreplace(vals)).evalf(30)
    assert max(abs(x) for x in diff) < 1e-15  # alpha = 0.5 is a double: 16 digits
    with pytest.raises(ValueError, match="form must be"):
        robots.puma560().jacobian(form="fast")
    with pytest.raises(ValueError, match="point, link and task need form='closed'"):
        robots.puma560().jacobian(form="program", point=(0, 0, 1))


def test_a_program_is_not_a_matrix_and_says_what_to_do():
    P = robots.puma560().jacobian(form="program")
    for make in (sp.Matrix, sp.sympify, np.array, list, lambda p: p[0, 0], lambda p: p.matrix):
        with pytest.raises(TypeError, match=r"p.expand\(\) for the closed form"):
            make(P)
    assert P.shape == (6, 6) and "intermediates" in repr(P)
    with pytest.raises(ValueError, match="max_ops"):
        jacobian_program(random_dh_chain(30, seed=0)).expand(max_ops=500)


@pytest.mark.slow  # a C compile of a 20-axis program
def test_numpy_and_c_give_the_same_numbers_for_a_program():
    ch = random_dh_chain(20, seed=5)
    P = ch.jacobian(form="program")
    q = np.random.default_rng(2).uniform(-3, 3, (50, 20))
    f = P.lambdify(params=ch.parameters)
    g = P.lambdify(backend="c-or-numpy", params=ch.parameters)
    np.testing.assert_allclose(f(q), g(q), atol=1e-13)
    # the statements are compiled as they are (no CSE over an expanded form); numbers put in for
    # the parameters can only fold some (a_6 + a_8 becomes one constant)
    assert f(q).shape == (50, 6, 20) and P.count_ops() - 10 <= f.ops <= P.count_ops()
    np.testing.assert_allclose(P.lambdify()(q), f(q), atol=1e-13)  # the chain's published parameters by default
    with pytest.raises(ValueError, match="free symbols left after params"):
        P.lambdify(params={})


@pytest.mark.peer
@pytest.mark.slow
def test_thirty_axis_jacobian_matches_pinocchio():
    import pinocchio as pin
    from support.pinocchio_models import build_model

    ch = random_dh_chain(30, seed=0, numeric=True)
    N = ch.n_frames
    model, fids = build_model(ch)
    data = model.createData()
    f = ch.jacobian(form="program").lambdify(backend="c-or-numpy")
    fk = fk_program(ch).lambdify(backend="c-or-numpy")
    rng = np.random.default_rng(30)
    worst_j = worst_t = 0.0
    for _ in range(200):
        q = rng.uniform(-np.pi, np.pi, ch.dof)
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        Jp = pin.computeFrameJacobian(model, data, q, fids[N - 1], pin.LOCAL_WORLD_ALIGNED)
        M = data.oMf[fids[N - 1]]
        T = fk(q)
        worst_j = max(worst_j, np.abs(f(q) - Jp).max())
        worst_t = max(worst_t, np.abs(T[:3, :3] - M.rotation).max(), np.abs(T[:3, 3] - M.translation).max())
    assert worst_j < 1e-12 and worst_t < 1e-12, (worst_j, worst_t)
