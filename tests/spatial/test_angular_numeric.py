"""Tier 2: numeric checks against finite differences and identities (seeded RNG)."""

import numpy as np
import pytest
import sympy as sp

from symkin import EULER_SEQUENCES, coordinates, dot, euler, euler_rate_matrix, rot
from support import EXACT_TOL, FD_STEP, FD_TOL

pytestmark = pytest.mark.numeric

angles = coordinates("phi_1:4")
rates = dot(angles)
N_SAMPLES = 40


def _np_elementary(axis, t):
    """Independent numpy elementary rotations (right-handed)."""
    c, s = np.cos(t), np.sin(t)
    if axis == "X":
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "Y":
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _np_euler(seq, q, intrinsic):
    mats = [_np_elementary(ax, t) for ax, t in zip(seq, q)]
    if not intrinsic:
        mats = mats[::-1]
    return mats[0] @ mats[1] @ mats[2]


def _vee(S):
    return np.array([S[2, 1], S[0, 2], S[1, 0]])


@pytest.mark.parametrize("intrinsic", [True, False])
@pytest.mark.parametrize("seq", EULER_SEQUENCES)
def test_E_matches_finite_differences(seq, intrinsic, rng):
    Es = sp.lambdify(angles, euler_rate_matrix(seq, angles, "space", intrinsic), "numpy")
    Eb = sp.lambdify(angles, euler_rate_matrix(seq, angles, "body", intrinsic), "numpy")
    Rf = sp.lambdify(angles, euler(seq, angles, intrinsic), "numpy")
    for _ in range(N_SAMPLES):
        q = rng.uniform(-np.pi, np.pi, 3)
        qd = rng.normal(size=3)
        R = _np_euler(seq, q, intrinsic)
        assert np.allclose(np.array(Rf(*q), dtype=float), R, atol=EXACT_TOL, rtol=0)
        # trajectory q(t) = q + t qd; central difference of R at t = 0
        Rd = (_np_euler(seq, q + FD_STEP * qd, intrinsic) - _np_euler(seq, q - FD_STEP * qd, intrinsic)) / (2 * FD_STEP)
        ws_fd, wb_fd = _vee(Rd @ R.T), _vee(R.T @ Rd)
        assert np.allclose(np.array(Es(*q), dtype=float) @ qd, ws_fd, atol=FD_TOL, rtol=0)
        assert np.allclose(np.array(Eb(*q), dtype=float) @ qd, wb_fd, atol=FD_TOL, rtol=0)
        # identities: R Rᵀ = I, det R = 1, ω^s = R ω^b (eq. 10)
        assert np.allclose(R @ R.T, np.eye(3), atol=EXACT_TOL, rtol=0)
        assert abs(np.linalg.det(R) - 1) < EXACT_TOL
        assert np.allclose(R @ wb_fd, ws_fd, atol=FD_TOL, rtol=0)


def test_rodrigues_numeric_axis_is_orthonormal_and_fixes_axis(rng):
    t, = coordinates("t")
    for _ in range(20):
        k = rng.normal(size=3)
        angle = rng.uniform(-np.pi, np.pi)
        R = np.array(rot(tuple(float(x) for x in k), t).subs(t, angle).evalf(), dtype=float)
        assert np.allclose(R @ R.T, np.eye(3), atol=EXACT_TOL)
        assert abs(np.linalg.det(R) - 1) < EXACT_TOL
        assert np.allclose(R @ k, k, atol=EXACT_TOL * 10)
        # matrix exponential of the skew matrix (series, independent of Rodrigues)
        kh = k / np.linalg.norm(k)
        K = np.array([[0, -kh[2], kh[1]], [kh[2], 0, -kh[0]], [-kh[1], kh[0], 0]]) * angle
        E, term = np.eye(3), np.eye(3)
        for n in range(1, 40):
            term = term @ K / n
            E = E + term
        assert np.allclose(R, E, atol=1e-12)
