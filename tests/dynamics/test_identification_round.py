"""A full identification round on the PUMA 560: excitation, simulated torques, least squares, validation.

Tier 2: numeric. The truth is the PUMA 560 with Armstrong, Khatib and Burdick's bodies and drives plus viscous
and Coulomb friction; the "measured" torques come from its inverse dynamics program (an independent model,
not ``Y π``), the estimates from the base regressor ``Y_b = Y B`` and are compared with ``π_b = K π_true``.
"""

import numpy as np
import pytest

import symkin
from symkin import robots
from symkin.dynamics.base_parameters import base_parameters
from symkin.dynamics.identification import (ExcitationError, FourierTrajectory, least_squares, stack,
                                            weighted_least_squares)

pytestmark = pytest.mark.numeric

#: Joint-side friction of the size of the Robotics Toolbox's PUMA (motor-side values times the gear ratio).
FV = (5.8, 9.5, 4.0, 0.41, 0.43, 0.22)
FC = (24.7, 13.6, 7.1, 0.85, 0.67, 0.30)
#: The torque noise per joint (N m): about 1 % of each joint's peak torque on the excitation.
SIGMA = np.array([0.3, 0.6, 0.1, 0.01, 0.01, 0.005])
SAMPLES = 250
PERIOD = 10.0


def _truth(friction=True):
    pub = robots.with_published_inertia(robots.puma560(numeric=True))
    drives = [symkin.Drive(d.rotor_inertia, d.gear_ratio, v if friction else 0, c if friction else 0)
              for d, v, c in zip(pub.drives, FV, FC)]
    return pub.with_inertia(pub.bodies, drives=drives)


@pytest.fixture(scope="module")
def rig():
    truth = _truth()
    bp = base_parameters(truth, friction=True, armature=True)
    Yf = truth.regressor(form="program", armature=True, friction=True, symbolic_inertia=True).lambdify()
    pi = np.array(truth.standard_parameters(armature=True, friction=True).vector, dtype=float).ravel()
    K, B = np.array(bp.K, dtype=float), np.array(bp.B, dtype=float)
    t = np.linspace(0, PERIOD, SAMPLES, endpoint=False)

    def run(seed, model=truth):
        q, qd, qdd = FourierTrajectory.random(6, 5, PERIOD, amplitude=1.0, seed=seed).sample(t)
        tau = np.asarray(model.inverse_dynamics(form="program").lambdify()(q, qd, qdd), dtype=float)
        return np.asarray(Yf(q, qd, qdd), dtype=float) @ B, tau

    Yb, tau = run(0)
    return dict(truth=truth, bp=bp, K=K, B=B, pib=K @ pi, run=run, Yb=Yb, tau=tau,
                names=[str(n) for n in bp.names])


def test_the_base_parameters_of_the_puma_with_drives():
    bp = base_parameters(_truth(), friction=True, armature=True)
    # 36 inertial (Khalil and Dombre's PUMA count), Ia_3 … Ia_6 (Ia_1, Ia_2 join ZZR_1, ZZR_2), 12 friction
    assert bp.rank == 52 and len(bp.standard) == 78
    names = [str(n) for n in bp.names]
    assert "Ia_1" not in names and "Ia_2" not in names and "Ia_3" in names and names[-1] == "Fc_6"


def test_noise_free_identification_recovers_the_base_parameters(rig):
    est = least_squares(*stack(rig["Yb"], rig["tau"]), rig["names"])
    rel = np.linalg.norm(est.values - rig["pib"]) / np.linalg.norm(rig["pib"])
    assert rel <= 1e-8, rel


def test_a_truth_without_friction_is_not_recovered(rig):
    """The comparison has power: torques of the arm without friction give friction estimates far from the truth."""
    Yb, tau = rig["run"](0, model=_truth(friction=False))
    est = least_squares(*stack(Yb, tau), rig["names"])
    assert np.linalg.norm(est.values - rig["pib"]) / np.linalg.norm(rig["pib"]) > 0.1


@pytest.mark.slow
def test_the_errors_under_white_noise_are_those_the_covariance_reports(rig):
    """30 noisy repetitions on one trajectory: errors against the reported covariance.

    Known weights ``1/σ_j`` make the noise white of unit variance, so
    ``(π̂ − π)ᵀ cov⁻¹ (π̂ − π)`` is ``n_b F(n_b, N n − n_b)`` ≈ ``χ²(n_b)``
    (``N n − n_b`` = 1448 degrees of freedom). The mean of R = 30 independent
    ones has mean ``n_b`` = 52 and standard deviation ``sqrt(2 n_b / R)`` ≈ 1.86;
    the band ``n_b ± 5 sqrt(2 n_b / R)`` (± 9.3) is missed by chance with
    probability < 1e-6, while a bias of one σ per parameter would add ≈ 52.
    Gautier's weighted least squares (σ_j estimated from residuals) must keep
    each parameter's error within 4 reported σ in ≥ 95 % of the repetitions
    (at most one miss in 30; a Gaussian exceeds 4 σ with probability 6e-5).
    """
    rng = np.random.default_rng(27)
    Yb, tau, pib, nb = rig["Yb"], rig["tau"], rig["pib"], len(rig["pib"])
    R = 30
    stats, within = [], []
    for _ in range(R):
        noisy = tau + rng.standard_normal(tau.shape) * SIGMA
        est = least_squares(*stack(Yb, noisy, weights=1 / SIGMA), rig["names"], check=False)
        d = est.values - pib
        stats.append(d @ np.linalg.solve(est.covariance, d))
        g, _ = weighted_least_squares(Yb, noisy, rig["names"], iterations=2)
        within.append(np.abs(g.values - pib) <= 4 * g.std)
    band = 5 * np.sqrt(2 * nb / R)
    assert abs(np.mean(stats) - nb) <= band, (np.mean(stats), nb, band)
    frac = np.mean(within, axis=0)
    bad = [(n, f) for n, f in zip(rig["names"], frac) if f < 0.95]
    assert not bad, bad


def test_the_validation_torques_are_predicted_to_the_noise(rig):
    """Estimate on trajectory 0, predict trajectory 1: the RMS of predicted − measured is σ_j within 20 %."""
    rng = np.random.default_rng(5)
    est, _ = weighted_least_squares(rig["Yb"], rig["tau"] + rng.standard_normal(rig["tau"].shape) * SIGMA,
                                    rig["names"])
    Yv, tv = rig["run"](1)
    measured = tv + rng.standard_normal(tv.shape) * SIGMA
    rms = np.sqrt(np.mean((Yv @ est.values - measured) ** 2, axis=0))
    assert np.all(np.abs(rms / SIGMA - 1) <= 0.2), rms / SIGMA


def test_a_trajectory_moving_joint_1_only_raises_naming_the_parameters(rig):
    t = np.linspace(0, PERIOD, SAMPLES, endpoint=False)
    one = FourierTrajectory.random(6, 5, PERIOD, amplitude=1.0, seed=3)
    one.a[1:], one.b[1:] = 0.0, 0.0
    q, qd, qdd = one.sample(t)
    Y = rig["truth"].regressor(form="program", armature=True, friction=True, symbolic_inertia=True
                               ).lambdify()(q, qd, qdd)
    Yb = np.asarray(Y, dtype=float) @ rig["B"]
    tau = np.asarray(rig["truth"].inverse_dynamics(form="program").lambdify()(q, qd, qdd), dtype=float)
    with pytest.raises(ExcitationError, match="not excited") as err:
        least_squares(*stack(Yb, tau), rig["names"])
    listed = str(err.value).split("combination:")[1].split(". Use")[0].replace(",", " ").split()
    # joint 6 never moves: its drive's columns vanish; joint 1's friction is excited and stands alone
    assert {"Ia_6", "Fv_6", "Fc_6", "Fv_2"} <= set(listed) and not {"Fv_1", "Fc_1"} & set(listed), listed
