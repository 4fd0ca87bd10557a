"""Inverse velocity kinematics (symkin.kinematics.inverse).

Tier 1: the planar 2R's inverse written out by hand; ``J^{-1} J = I``
symbolically for the planar 3R. Tier 2: the closed-form joint rates
reproduce the twist off the singular set (PUMA 560, UR5, Stanford, SCARA,
planar 3R), a singular configuration is refused naming its condition; for
redundant arms (Panda, iiwa 14) ``J J⁺ J = J``, the null-space projector
is a projector that leaves the twist zero, damped least squares tends to
the pseudo-inverse as λ → 0 and stays bounded at a singularity, and the
manipulability gradient equals central differences of the manipulability.
Seeded random configurations.
"""

import numpy as np
import pytest
import sympy as sp
from sympy import cos, sin

from symkin import robots
from symkin.errors import ShapeError
from symkin.kinematics.inverse import DAMPING, InverseJacobian, JointRates, SingularConfigurationError
from symkin.core.simplification import trig_equal

from support import NUMERIC_SLOW_ARMS, slow_when

pytestmark = pytest.mark.numeric

SQUARE = ["puma560", "ur5", "stanford", "scara", "planar_3r"]
REDUNDANT = ["panda", "iiwa14"]


def test_planar_2r_inverse_by_hand():
    arm = robots.planar_2r()
    t1, t2 = arm.coordinates
    l1, l2 = sorted(arm.parameters, key=str)
    hand = sp.Matrix([[l2 * cos(t1 + t2), l2 * sin(t1 + t2)],
                      [-l1 * cos(t1) - l2 * cos(t1 + t2), -l1 * sin(t1) - l2 * sin(t1 + t2)]]) / (l1 * l2 * sin(t2))
    Jinv = arm.inverse_jacobian()
    assert isinstance(Jinv, InverseJacobian) and Jinv.frame == 0
    assert all(sp.simplify(x) == 0 for x in (Jinv.matrix - hand))
    assert [str(c.factor) for c in Jinv.singular.conditions] == ["sin(theta_2)"]


def test_inverse_times_jacobian_is_the_identity_symbolically():
    arm = robots.planar_3r()
    Jinv = arm.inverse_jacobian()
    A = arm.jacobian().rows_of(Jinv.row_names)
    prod = (Jinv.matrix * A).applyfunc(lambda e: sp.cancel(sp.expand_trig(e)))
    assert trig_equal(prod, sp.eye(3))


def _q(arm, rng):
    half = np.array([np.pi if k == "R" else 0.5 for k in arm.kinds if k in ("R", "P")])
    return rng.uniform(-1, 1, len(half)) * half


@pytest.mark.slow  # closed-form inverses of 6-axis arms in two frames (seconds each)
@pytest.mark.parametrize("name", SQUARE)
def test_closed_form_rates_reproduce_the_twist(name, rng):
    arm = robots.get(name)
    Jinv = arm.inverse_jacobian()
    J = arm.jacobian(frame=Jinv.frame, form="closed")
    f_inv, f_J = Jinv.lambdify(), J.lambdify()
    rows = [J.row_names.index(r) for r in Jinv.row_names]
    checked = 0
    for _ in range(30):
        q = _q(arm, rng)
        Jq = f_J(q)[rows]
        if abs(np.linalg.det(Jq)) < 1e-3:
            continue
        V = rng.normal(size=len(rows))
        np.testing.assert_allclose(Jq @ (f_inv(q) @ V), V, atol=1e-9)
        checked += 1
    assert checked >= 20
    # and one through joint_rates(at=), the twist described in frame 0 (another frame than the compact one)
    q = _q(arm, rng)
    V = rng.normal(size=len(rows))
    qd = arm.joint_rates(V, frame=0 if len(rows) == 6 else None, at=dict(zip(arm.coordinates, q)))
    J0 = arm.jacobian(frame=0, form="closed").lambdify()(q)[rows]
    np.testing.assert_allclose(J0 @ qd, V, atol=1e-9)


@pytest.mark.slow  # the PUMA's closed-form inverse
def test_symbolic_joint_rates_and_the_singular_error():
    arm = robots.puma560()
    V = sp.Matrix(sp.symbols("v_x v_y v_z w_x w_y w_z"))
    qd = arm.joint_rates(V)
    assert isinstance(qd, JointRates) and qd.shape == (6, 1) and qd.frame == 3
    q = {"theta_1": 0.1, "theta_2": -0.4, "theta_3": 0.3, "theta_4": 0.2, "theta_5": 0.0, "theta_6": 0.5}
    with pytest.raises(SingularConfigurationError, match=r"sin\(theta_5\) = 0 .* holds there"):
        arm.joint_rates([0, 0, 0.1, 0, 0, 0], at=q)
    with pytest.raises(SingularConfigurationError, match="theta_5"):
        arm.inverse_jacobian().at(q)
    q["theta_5"] = 0.3
    assert arm.inverse_jacobian().at(q).shape == (6, 6)


@pytest.mark.parametrize("name", slow_when(REDUNDANT, NUMERIC_SLOW_ARMS))
def test_redundant_pseudo_inverse_null_space_and_damping(name, rng):
    arm = robots.get(name, numeric=True)
    iv = arm.inverse_velocity(backend="c-or-numpy")
    Q = np.array([_q(arm, rng) for _ in range(50)])
    J, P, N = iv.jacobian(Q), iv.pinv(Q), iv.null_projector(Q)
    assert J.shape == (50, 6, 7) and P.shape == (50, 7, 6) and N.shape == (50, 7, 7)
    np.testing.assert_allclose(J @ P @ J, J, atol=1e-10)
    np.testing.assert_allclose(J @ N, 0, atol=1e-10)
    np.testing.assert_allclose(N @ N, N, atol=1e-10)
    V = rng.normal(size=(50, 6))
    qd = iv.joint_rates(Q, V)
    np.testing.assert_allclose(np.einsum("bij,bj->bi", J, qd), V, atol=1e-9)
    # damped least squares: the pseudo-inverse as λ → 0, off the singular set
    np.testing.assert_allclose(iv.dls(Q, V, damping=1e-7), qd, atol=1e-6)
    assert np.abs(iv.dls(Q, V) - qd).max() > 1e-9    # the default damping does something


@pytest.mark.slow  # the Panda's Jacobian
def test_damped_least_squares_is_bounded_at_a_singularity():
    arm = robots.panda(numeric=True)
    iv = arm.inverse_velocity(backend="numpy")
    q = np.zeros(7)                      # stretched straight up: singular
    V = np.array([0.0, 0.0, 0.1, 0.0, 0.0, 0.0])   # along the arm: unreachable
    assert np.linalg.matrix_rank(iv.jacobian(q), tol=1e-9) < 6
    qd = iv.dls(q, V)
    assert np.linalg.norm(qd) <= np.linalg.norm(V) / (2 * DAMPING) + 1e-9


@pytest.mark.parametrize("name", slow_when(REDUNDANT, NUMERIC_SLOW_ARMS))
def test_manipulability_gradient_is_the_derivative(name, rng):
    arm = robots.get(name, numeric=True)
    iv = arm.inverse_velocity(backend="numpy")
    h = 1e-6
    for _ in range(5):
        q = _q(arm, rng)
        g = iv.manipulability_gradient(q)
        fd = np.array([(iv.manipulability(q + h * e) - iv.manipulability(q - h * e)) / (2 * h) for e in np.eye(7)])
        np.testing.assert_allclose(g, fd, atol=1e-7)
    Q = np.array([_q(arm, rng) for _ in range(4)])
    assert iv.manipulability_gradient(Q).shape == (4, 7) and iv.manipulability(Q).shape == (4,)


@pytest.mark.slow  # the Hessian program of a 12-axis chain
def test_long_chain_gradient_uses_the_program_hessian(rng):
    from symkin.robots.random_chains import random_dh_chain

    ch = random_dh_chain(12, seed=2, numeric=True)
    iv = ch.inverse_velocity(backend="numpy")
    q = rng.uniform(-np.pi, np.pi, 12)
    h = 1e-6
    fd = np.array([(iv.manipulability(q + h * e) - iv.manipulability(q - h * e)) / (2 * h) for e in np.eye(12)])
    np.testing.assert_allclose(iv.manipulability_gradient(q), fd, atol=1e-6)


@pytest.mark.slow  # the PUMA's closed-form inverse, the Panda's Jacobian
def test_bad_input_gets_clear_errors():
    arm = robots.puma560()
    with pytest.raises(ShapeError, match="twist must have 6 values"):
        arm.joint_rates([1, 2, 3])
    with pytest.raises(ValueError, match="not square; for a redundant"):
        robots.panda().inverse_jacobian()
    iv = robots.panda(numeric=True).inverse_velocity(backend="numpy")
    for bad in (0, -0.1, float("nan"), "0.1"):
        with pytest.raises(ValueError, match="damping must be a number > 0"):
            iv.dls(np.zeros(7), np.zeros(6), damping=bad)
    with pytest.raises(ShapeError, match="twist must end in 6 values"):
        iv.joint_rates(np.zeros(7), np.zeros(5))
    with pytest.raises(ShapeError, match="q must end in 7 joint values"):
        iv.pinv(np.zeros(6))
    with pytest.raises(ValueError, match="no value for theta_6"):
        arm.joint_rates([0] * 6, at={"theta_1": 0, "theta_2": 0, "theta_3": 0, "theta_4": 0, "theta_5": 1})


@pytest.mark.slow  # a 9-axis program, the Panda's Jacobian
def test_numeric_fallback_frames_and_damping_types(rng):
    """A 9-axis chain (no closed form: the program's J at the configuration), an inverse formed in another
    frame of a planar arm, and numpy scalars as the damping."""
    from symkin.robots.random_chains import random_dh_chain

    ch = random_dh_chain(9, seed=2, numeric=True)
    q = rng.uniform(-3, 3, 9)
    V = rng.normal(size=6)
    qd = ch.joint_rates(V, at=dict(zip(ch.coordinates, q)))
    np.testing.assert_allclose(ch.jacobian().lambdify()(q) @ qd, V, atol=1e-9)
    arm = robots.planar_3r()
    J1 = arm.inverse_jacobian(frame=1)
    assert J1.frame == 1
    f_inv, f_J = J1.lambdify(), arm.jacobian(frame=1, task=J1.row_names).lambdify()
    q3 = np.array([0.3, 0.9, -0.4])
    np.testing.assert_allclose(f_inv(q3) @ f_J(q3), np.eye(3), atol=1e-12)
    iv = robots.panda(numeric=True).inverse_velocity(backend="numpy")
    assert iv.dls(np.full(7, 0.3), np.ones(6), damping=np.float32(0.05)).shape == (7,)
