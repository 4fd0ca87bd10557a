"""Tier 2: link velocities of every catalogue robot against finite differences.

For each robot in :data:`symkin.robots.CATALOGUE`, with the published
parameter values substituted (``chain.subs()``), at ``N_SAMPLES`` seeded random
configurations ``q`` and rates ``q̇``:

* the base-frame velocities ``{}^0V_i`` and ``{}^0ω_i`` of EVERY frame
  0 … N (``vel.base()``) agree with central finite differences of the
  numeric forward kinematics along ``q(t) = q + t q̇``: ``V`` from the origin
  ``{}^0O_i(q(t))``, ``ω = vee(Ṙ Rᵀ)`` from the rotation ``{}^0_iR(q(t))``;
* the own-frame description (what the propagation builds) equals
  ``{}^0_iRᵀ`` times the base-frame one;
* a sanity check: the comparison above does reject a wrong rate vector.

Everything symbolic is lambdified once per robot (cached), then evaluated
in a loop over samples.
"""

from functools import lru_cache

import numpy as np
import pytest
import sympy as sp

from symkin import robots
from support import EXACT_TOL, FD_STEP, FD_TOL
from support import NUMERIC_SLOW_ARMS, slow_when

pytestmark = pytest.mark.numeric

ROBOTS = sorted(robots.CATALOGUE)
N_SAMPLES = 200


class _Numeric:
    """Lambdified FK and velocities of one robot (published parameters)."""

    def __init__(self, name):
        chain = robots.get(name).subs()
        self.chain = chain
        self.n = chain.n_frames
        self.kinds = [k for k in chain.kinds if k != "fixed"]
        q, qd = list(chain.coordinates), list(chain.rates)
        frames = range(self.n + 1)
        T = sp.Matrix.vstack(*[chain.transform(i) for i in frames])
        vel = chain.link_velocities()
        base = vel.base()
        V_base = sp.Matrix([[*base[i].v, *base[i].omega] for i in frames])
        V_own = sp.Matrix([[*vel[i].v, *vel[i].omega] for i in frames])
        # chain.subs() must leave nothing but joint variables and rates
        allowed = set(q) | set(qd)
        for M in (T, V_base, V_own):
            assert M.free_symbols <= allowed, M.free_symbols - allowed
        self._T = sp.lambdify(q, T, "numpy", cse=True)
        self._Vb = sp.lambdify(q + qd, V_base, "numpy", cse=True)
        self._Vo = sp.lambdify(q + qd, V_own, "numpy", cse=True)

    def fk(self, q):
        """All frames' ``{}^0_iT``, shape (N+1, 4, 4)."""
        return np.asarray(self._T(*q), dtype=float).reshape(self.n + 1, 4, 4)

    def vel_base(self, q, qd):
        """Rows ``[{}^0V_i, {}^0ω_i]``, shape (N+1, 6)."""
        return np.asarray(self._Vb(*q, *qd), dtype=float)

    def vel_own(self, q, qd):
        """Rows ``[{}^iV_i, {}^iω_i]``, shape (N+1, 6)."""
        return np.asarray(self._Vo(*q, *qd), dtype=float)

    def samples(self, rng, n=N_SAMPLES):
        """Random ``(q, q̇)`` pairs: angles in (-π, π), displacements in (-1, 1) m."""
        half = np.array([np.pi if k == "R" else 1.0 for k in self.kinds])
        q = rng.uniform(-1, 1, size=(n, len(self.kinds))) * half
        qd = rng.normal(size=(n, len(self.kinds)))
        return q, qd


@lru_cache(maxsize=None)
def _numeric(name):
    return _Numeric(name)


def _fd_velocities(num, q, qd):
    """Central differences of the FK along q + t q̇: rows ``[V, ω]``, shape (N+1, 6).

    Also returns the skew-symmetry residual of ``Ṙ Rᵀ`` (zero for a true
    rotation path), so a non-orthogonal FK would not slip through ``vee``.
    """
    Tp, Tm, T = num.fk(q + FD_STEP * qd), num.fk(q - FD_STEP * qd), num.fk(q)
    Td = (Tp - Tm) / (2 * FD_STEP)
    V = Td[:, :3, 3]
    W = Td[:, :3, :3] @ np.swapaxes(T[:, :3, :3], 1, 2)   # Ṙ Rᵀ, frame by frame
    omega = np.stack([W[:, 2, 1], W[:, 0, 2], W[:, 1, 0]], axis=1)
    skew_residual = np.abs(W + np.swapaxes(W, 1, 2)).max()
    return np.hstack([V, omega]), skew_residual


@pytest.mark.parametrize("name", slow_when(ROBOTS, NUMERIC_SLOW_ARMS))
def test_base_velocities_match_finite_differences(name, rng):
    """``vel.base()[i]`` equals the time derivative of the FK of frame i, all i.

    Can fail: a wrong axis, sign, cross-product order or missing ``B`` step
    in the propagation changes ``{}^0V_i`` or ``{}^0ω_i`` by O(1) at generic
    configurations (see ``test_wrong_rates_are_rejected``), far above FD_TOL.
    The skew check fails if the FK rotation is not orthogonal along the path.
    """
    num = _numeric(name)
    for q, qd in zip(*num.samples(rng)):
        fd, skew = _fd_velocities(num, q, qd)
        assert skew < FD_TOL, f"{name}: Ṙ Rᵀ not skew (residual {skew:.2e}) at q={q}"
        sym = num.vel_base(q, qd)
        err = np.abs(sym - fd)
        frame, comp = np.unravel_index(err.argmax(), err.shape)
        assert err.max() < FD_TOL, (
            f"{name}: frame {frame} {'V' if comp < 3 else 'ω'}[{comp % 3}] symbolic {sym[frame, comp]!r} "
            f"vs finite difference {fd[frame, comp]!r} at q={q!r}, q̇={qd!r}"
        )


@pytest.mark.parametrize("name", slow_when(ROBOTS, NUMERIC_SLOW_ARMS))
def test_own_frame_is_base_rotated_back(name, rng):
    """``{}^iω_i = {}^0_iRᵀ {}^0ω_i`` and ``{}^iV_i = {}^0_iRᵀ {}^0V_i`` for every frame.

    Can fail: ``base()`` re-describes and re-simplifies each vector; a
    transposed rotation, a wrong frame index or a lossy simplification would
    show as an O(1) difference at generic configurations (the FK rotations
    are not symmetric there).
    """
    num = _numeric(name)
    for q, qd in zip(*num.samples(rng)):
        R = num.fk(q)[:, :3, :3]
        base = num.vel_base(q, qd)
        own = num.vel_own(q, qd)
        Rt = np.swapaxes(R, 1, 2)
        expect_v = np.einsum("fij,fj->fi", Rt, base[:, :3])
        expect_w = np.einsum("fij,fj->fi", Rt, base[:, 3:])
        assert np.allclose(own[:, :3], expect_v, atol=EXACT_TOL, rtol=0), name
        assert np.allclose(own[:, 3:], expect_w, atol=EXACT_TOL, rtol=0), name
        assert np.allclose(own[0], 0, atol=EXACT_TOL, rtol=0), "the base frame does not move"


@pytest.mark.parametrize("name", slow_when(ROBOTS, NUMERIC_SLOW_ARMS))
def test_wrong_rates_are_rejected(name, rng):
    """Sanity check of the finite-difference comparison: it can fail.

    Evaluating symkin's velocities with one joint rate off by 1 (the FK path
    still uses the true ``q̇``) must miss the finite difference by more than
    FD_TOL -- the threshold of the test above -- for every joint in turn.
    (The miss is O(1): the joint moves its own frame at unit rate, ω along a
    unit axis for R, V along a unit axis for P.)
    """
    num = _numeric(name)
    qs, qds = num.samples(rng, n=5)
    for q, qd in zip(qs, qds):
        fd, _ = _fd_velocities(num, q, qd)
        for k in range(len(qd)):
            wrong = qd.copy()
            wrong[k] += 1.0
            miss = np.abs(num.vel_base(q, wrong) - fd).max()
            assert miss > FD_TOL, f"{name}: rate {k} error undetected (miss {miss:.2e})"
