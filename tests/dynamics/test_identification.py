"""Tier 2: the numeric steps of identification -- excitation, least squares, weighting, physical consistency.

* :class:`FourierTrajectory`: ``q̇`` and ``q̈`` are the central differences
  of ``q`` and ``q̇``; the series is periodic;
* :func:`excitation` finds the rank and the parameters a rank-deficient
  observation matrix leaves unidentified, and :func:`least_squares`
  refuses such a matrix naming them;
* noise-free data give the parameters back to rounding; under white noise
  the spread of the estimates over seeded repetitions is the covariance
  ``σ² (WᵀW)⁻¹`` the estimate reports (the Cramér–Rao bound);
* Gautier's weighting finds each joint's noise level;
* the pseudo-inertia is positive definite exactly for bodies that exist,
  the log-Cholesky map is onto them, and :func:`physically_consistent`
  returns such bodies that fit the torques.

The identification of a robot's base parameters end to end is in
``test_identification_round.py`` and notebook 09.
"""

import numpy as np
import pytest

from symkin import Body
from symkin.dynamics.identification import (ExcitationError, FourierTrajectory, excitation, least_squares,
                                            physically_consistent, pseudo_inertia, stack, standard_from_cholesky,
                                            weighted_least_squares)
from symkin.dynamics.identification import _cholesky_from_standard
from symkin.errors import InputError, ShapeError

pytestmark = [pytest.mark.numeric]


def _random_standard(rng):
    """Khalil's standard parameters of a random body that exists (mass, centre of mass, a PD tensor)."""
    m = float(rng.uniform(0.5, 3))
    x, y, z = rng.uniform(0.05, 0.6, 3) ** 2             # a box of random sides, turned at random
    Q, R = np.linalg.qr(rng.normal(size=(3, 3)))
    Q = Q * np.sign(np.diag(R))
    I_c = Q @ np.diag([m * (y + z), m * (x + z), m * (x + y)]) @ Q.T / 12
    b = Body(m, tuple(rng.normal(size=3) * 0.2), I_c)
    return np.array([float(v) for v in b.standard().values()])


def test_fourier_rates_are_the_derivatives_and_the_series_is_periodic():
    tr = FourierTrajectory.random(3, harmonics=4, period=5.0, amplitude=1.0, seed=7, q0=[0.1, -0.2, 0.3])
    t = np.linspace(0.0, 5.0, 41)
    h = 1e-5
    q, qd, qdd = tr.sample(t)
    qp, qdp, _ = tr.sample(t + h)
    qm, qdm, _ = tr.sample(t - h)
    np.testing.assert_allclose(qd, (qp - qm) / (2 * h), atol=1e-8)
    np.testing.assert_allclose(qdd, (qdp - qdm) / (2 * h), atol=1e-7)
    np.testing.assert_allclose(q[0], q[-1], atol=1e-12)   # t = 0 and t = T
    np.testing.assert_allclose(qd[0], qd[-1], atol=1e-12)
    assert q.shape == qd.shape == qdd.shape == (41, 3)


@pytest.mark.parametrize("bad, message", [
    (dict(a=[[1.0]], b=[[1.0, 2.0]], period=1.0), "one shape"),
    (dict(a=[[1.0]], b=[[np.nan]], period=1.0), "finite"),
    (dict(a=[[1.0]], b=[[1.0]], period=0.0), "positive"),
    (dict(a=[[1.0]], b=[[1.0]], period=1.0, q0=[0.0, 1.0]), "one offset per joint"),
])
def test_fourier_bad_input(bad, message):
    with pytest.raises((InputError, ShapeError), match=message):
        FourierTrajectory(**bad)


def test_stack_shapes_and_weights():
    rng = np.random.default_rng(1)
    Y, tau = rng.normal(size=(5, 2, 3)), rng.normal(size=(5, 2))
    W, y = stack(Y, tau, weights=[1.0, 10.0])
    assert W.shape == (10, 3) and y.shape == (10,)
    np.testing.assert_array_equal(W[1], 10 * Y[0, 1])
    np.testing.assert_array_equal(y[2], tau[1, 0])
    with pytest.raises(ShapeError, match="samples, joints"):
        stack(Y, tau[:, :1])
    with pytest.raises(ShapeError, match="one entry per joint"):
        stack(Y, tau, weights=[1.0])


def test_excitation_names_what_a_rank_deficient_matrix_leaves_unidentified():
    rng = np.random.default_rng(2)
    W = rng.normal(size=(50, 4))
    W[:, 3] = W[:, 0] - 2 * W[:, 1]          # π_4 only in combination with π_1 and π_2
    e = excitation(W, ["a", "b", "c", "d"])
    assert (e.rank, e.identifiable) == (3, False)
    assert e.unidentified == ("a", "b", "d")
    assert e.condition == float("inf") or e.condition > 1e12
    with pytest.raises(ExcitationError, match=r"identifies 3 of 4 parameters.*a, b, d"):
        least_squares(W, W @ np.ones(4), ["a", "b", "c", "d"])
    full = excitation(rng.normal(size=(50, 4)))
    assert full.identifiable and full.unidentified == ()


def test_excitation_condition_number_is_numpys():
    W = np.random.default_rng(3).normal(size=(30, 5))
    assert excitation(W).condition == pytest.approx(np.linalg.cond(W), rel=1e-10)


def test_noise_free_least_squares_returns_the_parameters():
    rng = np.random.default_rng(4)
    W, x = rng.normal(size=(200, 12)), rng.normal(size=12)
    est = least_squares(W, W @ x)
    np.testing.assert_allclose(est.values, x, rtol=1e-10, atol=1e-12)
    assert est.sigma < 1e-12


def test_the_reported_covariance_is_the_spread_of_the_estimates_under_white_noise():
    rng = np.random.default_rng(5)
    W, x, s = rng.normal(size=(120, 4)), np.array([1.0, -2.0, 0.5, 3.0]), 0.1
    runs = np.array([least_squares(W, W @ x + rng.normal(scale=s, size=120)).values for _ in range(400)])
    predicted = s ** 2 * np.linalg.inv(W.T @ W)
    ratio = runs.var(axis=0) / np.diag(predicted)
    assert np.all((0.75 < ratio) & (ratio < 1.3)), ratio      # 400 draws: a chi-square's ±15 % (3σ)
    est = least_squares(W, W @ x + rng.normal(scale=s, size=120))
    assert est.sigma == pytest.approx(s, rel=0.2)
    np.testing.assert_allclose(np.diag(est.covariance) / np.diag(predicted), (est.sigma / s) ** 2, rtol=1e-9)


def test_least_squares_needs_more_equations_than_parameters():
    with pytest.raises(ShapeError, match="take more samples"):
        least_squares(np.eye(3), np.ones(3))


def test_weighting_finds_each_joints_noise():
    rng = np.random.default_rng(6)
    N, n, p = 400, 2, 5
    Y, x = rng.normal(size=(N, n, p)), rng.normal(size=p)
    sig_true = np.array([0.01, 0.5])
    tau = Y @ x + rng.normal(size=(N, n)) * sig_true
    est, sig = weighted_least_squares(Y, tau)
    np.testing.assert_allclose(sig, sig_true, rtol=0.15)
    ols = least_squares(*stack(Y, tau))
    assert np.linalg.norm(est.values - x) < np.linalg.norm(ols.values - x)


def test_pseudo_inertia_is_positive_definite_exactly_for_bodies_that_exist():
    rng = np.random.default_rng(7)
    for _ in range(20):
        assert np.linalg.eigvalsh(pseudo_inertia(_random_standard(rng))).min() > 0
    # principal moments 1, 1, 3 about the centre break the triangle inequality (3 > 1 + 1): no body has them
    assert np.linalg.eigvalsh(pseudo_inertia([1, 0, 0, 1, 0, 3, 0, 0, 0, 1.0])).min() < 0
    assert np.linalg.eigvalsh(pseudo_inertia([1, 0, 0, 1, 0, 1, 0, 0, 0, -1.0])).min() < 0   # negative mass


def test_log_cholesky_reaches_every_body_and_only_bodies():
    rng = np.random.default_rng(8)
    for _ in range(20):
        pi = _random_standard(rng)
        np.testing.assert_allclose(standard_from_cholesky(_cholesky_from_standard(pi)), pi, rtol=1e-9, atol=1e-12)
        theta = rng.normal(size=10)
        assert np.linalg.eigvalsh(pseudo_inertia(standard_from_cholesky(theta))).min() > 0


def test_physically_consistent_fits_the_torques_with_bodies_that_exist():
    rng = np.random.default_rng(9)
    links = 2
    truth = np.concatenate([_random_standard(rng) for _ in range(links)] + [[0.3]])
    W = rng.normal(size=(300, 10 * links + 1))
    W[:, 0] = W[:, 3]                       # XX_1 and YY_1 only as their sum: a direction the data cannot see
    y = W @ truth
    ols = np.linalg.lstsq(W, y, rcond=None)[0]
    pi = physically_consistent(W, y, prior=ols, links=links, extra=1)
    for k in range(links):
        assert np.linalg.eigvalsh(pseudo_inertia(pi[10 * k:10 * k + 10])).min() > 0
    assert np.linalg.norm(W @ pi - y) < 1e-6 * np.linalg.norm(y)
    # the prior's pull (weight 1e-6) biases the fit by about that much
    np.testing.assert_allclose(np.delete(pi, [0, 3]), np.delete(truth, [0, 3]), rtol=1e-4, atol=1e-5)
    assert pi[0] + pi[3] == pytest.approx(truth[0] + truth[3], rel=1e-4)


def test_physically_consistent_refuses_mismatched_shapes():
    with pytest.raises(ShapeError, match=r"W must be \(rows, 10\)"):
        physically_consistent(np.ones((5, 9)), np.ones(5), np.ones(9), links=1)


def test_the_covariance_of_a_badly_conditioned_excitation_is_still_right():
    """cond(W) = 1e9 passes the rank check; its covariance must not lose the digits ``WᵀW`` squares away."""
    rng = np.random.default_rng(10)
    U, _ = np.linalg.qr(rng.normal(size=(200, 4)))
    V, _ = np.linalg.qr(rng.normal(size=(4, 4)))
    W = U @ np.diag([1.0, 1e-3, 1e-6, 1e-9]) @ V.T
    est = least_squares(W, W @ np.ones(4) + rng.normal(scale=1e-3, size=200))
    exact = est.sigma ** 2 * V @ np.diag([1.0, 1e6, 1e12, 1e18]) @ V.T
    np.testing.assert_allclose(est.covariance, exact, rtol=1e-6)


def test_the_log_cholesky_jacobian_is_the_derivative():
    from symkin.dynamics.identification import _d_standard

    rng = np.random.default_rng(11)
    theta, h = rng.normal(size=10), 1e-6
    fd = np.column_stack([(standard_from_cholesky(theta + h * e) - standard_from_cholesky(theta - h * e)) / (2 * h)
                          for e in np.eye(10)])
    np.testing.assert_allclose(_d_standard(theta), fd, rtol=1e-6, atol=1e-8)
