r"""Identification of the inertial parameters from joint torques: excitation, least squares, physical consistency.

τ is linear in the inertial parameters, ``τ = Y(q, q̇, q̈) π`` (and in the
base parameters, ``τ = Y_b π_b``). Stacking ``Y`` at the ``N`` samples of a
trajectory gives the observation matrix ``W`` (``N n × p``) and the
torques ``y``; the estimate is the least-squares solution of ``W π = y``.
This module holds the numeric steps, whatever built ``W``:

* :class:`FourierTrajectory` -- the excitation of Swevers et al.: a finite
  Fourier series per joint, periodic, with ``q``, ``q̇``, ``q̈`` exact;
* :func:`stack` -- ``W`` and ``y`` from per-sample regressors and torques
  (``(N, n, p)``, ``(N, n)``), with the rows of a joint weighted;
* :func:`excitation` -- the rank, condition number and the parameters an
  excitation leaves unidentified (:class:`ExcitationError` when ``WᵀW`` is
  singular, naming them);
* :func:`least_squares` -- ordinary or weighted least squares
  (:class:`Estimate`: values, covariance ``σ² (WᵀW)⁻¹``, relative standard
  deviations -- the Cramér–Rao-sized error of unbiased estimates under white
  noise); :func:`weighted_least_squares` weights each joint's rows by the
  inverse of its residual's standard deviation (Gautier's method);
* :func:`physically_consistent` -- standard parameters whose bodies exist
  (pseudo-inertia matrix positive definite: mass > 0, inertia about the
  centre of mass positive definite and its principal moments satisfying
  the triangle inequality), by the log-Cholesky parametrisation and SciPy's
  nonlinear least squares.

Examples
--------
A 1-DOF pendulum, ``τ = J q̈ + m l g sin q`` (parameters ``J`` and
``mlg``), identified from noise-free samples of a Fourier excitation:

>>> import numpy as np
>>> from symkin.dynamics.identification import FourierTrajectory, stack, least_squares
>>> traj = FourierTrajectory(a=[[0.8, 0.3]], b=[[0.2, -0.4]], period=4.0)
>>> q, qd, qdd = traj.sample(np.linspace(0, 4.0, 200, endpoint=False))
>>> Y = np.stack([qdd, np.sin(q)], axis=-1)             # (200, 1, 2)
>>> tau = Y @ np.array([0.25, 3.0])
>>> W, y = stack(Y, tau)
>>> est = least_squares(W, y, names=["J", "mlg"])
>>> np.round(est.values, 12).tolist()
[0.25, 3.0]

References
----------
J. Swevers, C. Ganseman, D. B. Tükel, J. De Schutter, H. Van Brussel,
"Optimal robot excitation and identification", IEEE T-RA 13(5), 1997;
M. Gautier, "Dynamic identification of robots with power model", ICRA 1997;
P. M. Wensing, S. Kim, J.-J. E. Slotine, "Linear matrix inequalities for
physically consistent inertial parameter identification", IEEE RA-L 2(1),
2017; C. Rucker, P. M. Wensing, "Smooth parameterization of rigid-body
inertia", IEEE RA-L 7(2), 2022; Khalil and Dombre, *Modeling,
Identification and Control of Robots*, ch. 12; Ghosal, lecture 19 (τ from
the link wrenches, eqs. 13–16 and the statics).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError, ShapeError

__all__ = ["FourierTrajectory", "ExcitationError", "Excitation", "Estimate", "stack", "excitation",
           "least_squares", "weighted_least_squares", "physically_consistent", "pseudo_inertia",
           "standard_from_cholesky"]


class ExcitationError(InputError):
    """An excitation that leaves parameters unidentified: ``WᵀW`` is singular (its rank, and which parameters)."""


# ---------------------------------------------------------------------------
# Excitation trajectories
# ---------------------------------------------------------------------------

class FourierTrajectory:
    r"""A finite Fourier series per joint (Swevers et al.): periodic, smooth, with exact rates.

    .. math::

        q_i(t) = q_{i,0} + \sum_{l=1}^{L} \frac{a_{il}}{ω_f l} \sin(ω_f l t)
                 − \frac{b_{il}}{ω_f l} \cos(ω_f l t), \qquad ω_f = 2π / T,

    so ``q̇_i = Σ a_il cos(ω_f l t) + b_il sin(ω_f l t)`` and ``q̈`` follows.

    Parameters
    ----------
    a, b : array_like, shape (n, L)
        The coefficients of joint ``i``'s ``l``-th harmonic (rad/s).
    period : float
        ``T`` in seconds.
    q0 : array_like, shape (n,), optional
        The offsets (default 0).

    Examples
    --------
    >>> import numpy as np
    >>> from symkin.dynamics.identification import FourierTrajectory
    >>> tr = FourierTrajectory(a=[[1.0]], b=[[0.0]], period=2 * np.pi)
    >>> q, qd, qdd = tr.sample([0.0, np.pi / 2])
    >>> np.round(q[:, 0], 12).tolist(), np.round(qd[:, 0], 12).tolist()
    ([0.0, 1.0], [1.0, 0.0])

    References
    ----------
    Swevers et al. (1997), eq. 9.
    """

    def __init__(self, a, b, period: float, q0=None):
        a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
        if a.ndim != 2 or a.shape != b.shape:
            raise ShapeError(f"a and b must be (joints, harmonics) arrays of one shape, got {a.shape} and {b.shape}")
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
            raise InputError("the Fourier coefficients must be finite")
        period = float(period)
        if not (np.isfinite(period) and period > 0):
            raise InputError(f"the period must be a positive number of seconds, got {period}")
        q0 = np.zeros(a.shape[0]) if q0 is None else np.asarray(q0, dtype=float)
        if q0.shape != (a.shape[0],):
            raise ShapeError(f"q0 must have one offset per joint ({a.shape[0]}), got shape {q0.shape}")
        self.a, self.b, self.period, self.q0 = a, b, period, q0

    @classmethod
    def random(cls, n: int, harmonics: int = 5, period: float = 10.0, amplitude: float = 0.5, seed=0, q0=None):
        """Random coefficients (seeded), each harmonic's share of the rate ``amplitude / harmonics`` at most."""
        rng = np.random.default_rng(seed)
        s = amplitude / harmonics
        return cls(rng.uniform(-s, s, (n, harmonics)), rng.uniform(-s, s, (n, harmonics)), period, q0)

    @property
    def dof(self) -> int:
        return self.a.shape[0]

    def sample(self, t):
        """``(q, q̇, q̈)`` at the times ``t``, each ``(len(t), n)``."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        if t.ndim != 1:
            raise ShapeError(f"t must be a 1-D array of times, got shape {t.shape}")
        wf = 2 * np.pi / self.period
        lw = wf * np.arange(1, self.a.shape[1] + 1)                # (L,)
        s, c = np.sin(t[:, None] * lw), np.cos(t[:, None] * lw)    # (N, L)
        q = self.q0 + s @ (self.a / lw).T - c @ (self.b / lw).T
        qd = c @ self.a.T + s @ self.b.T
        qdd = -s @ (self.a * lw).T + c @ (self.b * lw).T
        return q, qd, qdd

    def __repr__(self):
        return f"FourierTrajectory({self.dof} joints, {self.a.shape[1]} harmonics, period {self.period:g} s)"


# ---------------------------------------------------------------------------
# Observation matrix, excitation
# ---------------------------------------------------------------------------

def stack(Y, tau, weights=None):
    """The observation matrix ``W`` (``N n × p``) and torques ``y`` (``N n``) from per-sample ``Y`` and ``τ``.

    Parameters
    ----------
    Y : array_like, shape (N, n, p)
        The regressor at each sample.
    tau : array_like, shape (N, n)
        The measured torques.
    weights : array_like, shape (n,), optional
        A weight per joint (its rows multiplied by it, e.g. ``1/σ_j``).

    Returns
    -------
    (W, y) : ndarray
    """
    Y, tau = np.asarray(Y, dtype=float), np.asarray(tau, dtype=float)
    if Y.ndim != 3 or tau.shape != Y.shape[:2]:
        raise ShapeError(f"Y must be (samples, joints, parameters) and tau (samples, joints); got {Y.shape} "
                         f"and {tau.shape}")
    if weights is not None:
        w = np.asarray(weights, dtype=float)
        if w.shape != (Y.shape[1],):
            raise ShapeError(f"weights must have one entry per joint ({Y.shape[1]}), got shape {w.shape}")
        Y, tau = Y * w[None, :, None], tau * w
    return Y.reshape(-1, Y.shape[2]), tau.reshape(-1)


@dataclass
class Excitation:
    """What an observation matrix identifies: its rank, condition number and unidentified parameters."""

    rank: int
    parameters: int
    condition: float
    singular_values: np.ndarray = field(repr=False)
    unidentified: tuple = ()

    @property
    def identifiable(self) -> bool:
        return self.rank == self.parameters


def excitation(W, names: Sequence[str] | None = None, tol: float | None = None, raise_=False) -> Excitation:
    """The rank and condition number of ``W`` and the parameters it leaves unidentified.

    Parameters
    ----------
    W : array_like, shape (rows, p)
    names : sequence of str, optional
        The parameters' names (for the report and the error).
    tol : float, optional
        Singular values below ``tol`` count as zero (default
        ``max(W.shape) · eps · σ_max · 100``).
    raise_ : bool
        Raise :class:`ExcitationError` instead of returning a rank-deficient result.

    Returns
    -------
    Excitation
        ``unidentified`` names the parameters that take part in the null
        space of ``W`` (their column is, within ``tol``, a combination of
        the others or zero): estimates of those are arbitrary.

    Examples
    --------
    >>> import numpy as np
    >>> from symkin.dynamics.identification import excitation
    >>> W = np.array([[1.0, 0.0, 2.0], [0.0, 1.0, 0.0], [2.0, 0.0, 4.0]])
    >>> e = excitation(W, ["a", "b", "c"])
    >>> e.rank, e.unidentified
    (2, ('a', 'c'))
    """
    W = np.asarray(W, dtype=float)
    if W.ndim != 2:
        raise ShapeError(f"W must be a 2-D observation matrix, got shape {W.shape}")
    p = W.shape[1]
    names = [f"π_{k + 1}" for k in range(p)] if names is None else [str(n) for n in names]
    if len(names) != p:
        raise ShapeError(f"{len(names)} names for {p} parameters")
    if not np.all(np.isfinite(W)):
        raise InputError("the observation matrix has non-finite entries")
    _, s, Vt = np.linalg.svd(W, full_matrices=W.shape[0] < p)    # Vt: p × p either way
    s_full = np.zeros(p)
    s_full[:len(s)] = s
    smax = s.max() if s.size else 0.0
    tol = max(W.shape) * np.finfo(float).eps * smax * 100 if tol is None else float(tol)
    rank = int((s_full > tol).sum())
    null = Vt[rank:] if rank < p else np.zeros((0, p))
    involved = np.abs(null).max(axis=0) > 1e-8 if null.size else np.zeros(p, bool)
    e = Excitation(rank, p, float(smax / s_full.min()) if s_full.min() > 0 else float("inf"), s_full,
                   tuple(n for n, hit in zip(names, involved) if hit))
    if raise_ and not e.identifiable:
        raise ExcitationError(f"the excitation identifies {rank} of {p} parameters (WᵀW is singular, "
                              f"condition number {e.condition:.3g}); not excited, or only in combination: "
                              f"{', '.join(e.unidentified)}. Use the base parameters, or a richer trajectory")
    return e


# ---------------------------------------------------------------------------
# Least squares
# ---------------------------------------------------------------------------

@dataclass
class Estimate:
    """A least-squares estimate: values, covariance and the relative standard deviation of each parameter."""

    values: np.ndarray
    covariance: np.ndarray = field(repr=False)
    sigma: float
    names: tuple
    residual: np.ndarray = field(repr=False)

    @property
    def std(self) -> np.ndarray:
        """Standard deviations ``sqrt(diag(cov))``."""
        return np.sqrt(np.diag(self.covariance))

    @property
    def relative_std(self) -> np.ndarray:
        """``100 σ_k / |π_k|`` in percent (Khalil and Dombre's criterion; inf where an estimate is 0)."""
        with np.errstate(divide="ignore"):
            return 100 * self.std / np.abs(self.values)

    def table(self) -> str:
        """The estimates, their standard deviations and relative standard deviations, one line each."""
        w = max(len(n) for n in self.names) if self.names else 1
        rows = [f"{'parameter':{w}s}  {'estimate':>13s}  {'σ':>10s}  {'σ %':>8s}"]
        for n, v, s, r in zip(self.names, self.values, self.std, self.relative_std):
            rows.append(f"{n:{w}s}  {v:13.6g}  {s:10.3g}  {r:8.3g}")
        return "\n".join(rows)


def least_squares(W, y, names: Sequence[str] | None = None, check: bool = True) -> Estimate:
    """The least-squares estimate of ``W π = y``, with its covariance under white noise of one variance.

    ``σ² = |y − W π̂|² / (r − p)`` and ``cov = σ² (WᵀW)⁻¹``: for unbiased
    white noise the smallest covariance an unbiased estimate can have (the
    Cramér–Rao bound of the linear Gaussian model).

    Raises
    ------
    ExcitationError
        ``W`` does not have full column rank (with ``check``), naming the
        parameters it leaves unidentified.
    """
    W, y = np.asarray(W, dtype=float), np.asarray(y, dtype=float)
    if W.ndim != 2 or y.shape != (W.shape[0],):
        raise ShapeError(f"W must be (rows, parameters) and y (rows,); got {W.shape} and {y.shape}")
    if W.shape[0] <= W.shape[1]:
        raise ShapeError(f"{W.shape[0]} equations for {W.shape[1]} parameters: take more samples")
    names = tuple(f"π_{k + 1}" for k in range(W.shape[1])) if names is None else tuple(map(str, names))
    if check:
        excitation(W, names, raise_=True)
    # from the SVD of W itself: (WᵀW)⁻¹ = V diag(1/s²) Vᵀ without squaring W's condition number
    U, sv, Vt = np.linalg.svd(W, full_matrices=False)
    x = Vt.T @ ((U.T @ y) / sv)
    r = y - W @ x
    dof = W.shape[0] - W.shape[1]
    sigma2 = float(r @ r) / dof
    cov = sigma2 * (Vt.T / sv ** 2) @ Vt
    return Estimate(x, cov, float(np.sqrt(sigma2)), names, r)


def weighted_least_squares(Y, tau, names: Sequence[str] | None = None, iterations: int = 3
                           ) -> tuple[Estimate, np.ndarray]:
    """Least squares with each joint's rows weighted by ``1/σ_j``, ``σ_j`` the deviation of its residual.

    The first ``σ_j`` come from the ordinary estimate's residuals, whose
    error leaks the noisiest joint's noise into the others'; each further
    iteration re-estimates them from the weighted estimate's residuals.

    Parameters
    ----------
    Y : array_like, shape (N, n, p)
    tau : array_like, shape (N, n)
    names : sequence of str, optional
    iterations : int
        Weighted passes after the ordinary one (at least 1).

    Returns
    -------
    (Estimate, sigmas)
        The weighted estimate (its covariance that of the weighted
        problem) and the joints' ``σ_j``.

    References
    ----------
    Gautier (1997); Khalil and Dombre, §12.4.
    """
    if iterations < 1:
        raise InputError(f"iterations must be at least 1, got {iterations}")
    Y, tau = np.asarray(Y, dtype=float), np.asarray(tau, dtype=float)
    W, y = stack(Y, tau)
    est = least_squares(W, y, names)
    n_samples, n = tau.shape
    p = W.shape[1]
    for _ in range(iterations):
        r = tau - Y @ est.values
        sig = np.sqrt((r ** 2).sum(axis=0) / max(n_samples - p / n, 1.0))
        sig = np.where(sig > 0, sig, sig[sig > 0].min() if np.any(sig > 0) else 1.0)
        est = least_squares(*stack(Y, tau, weights=1 / sig), est.names)
    return est, sig


# ---------------------------------------------------------------------------
# Physically consistent parameters
# ---------------------------------------------------------------------------

def pseudo_inertia(standard) -> np.ndarray:
    """The 4 × 4 pseudo-inertia ``[[Σ, h], [hᵀ, m]]`` of standard parameters ``(XX, XY, XZ, YY, YZ, ZZ, MX, MY, MZ, M)``.

    ``Σ = ½ tr(J) 𝟙 − J`` with ``J`` the inertia about the frame's origin;
    a body exists (positive mass, centre-of-mass inertia positive definite
    with the triangle inequality) exactly when it is positive definite
    (Wensing et al. 2017).

    Examples
    --------
    >>> import numpy as np
    >>> from symkin.dynamics.identification import pseudo_inertia
    >>> P = pseudo_inertia([1, 0, 0, 1, 0, 1, 0, 0, 0, 6.0])   # a ball's J about its centre
    >>> bool(np.all(np.linalg.eigvalsh(P) > 0))
    True
    """
    XX, XY, XZ, YY, YZ, ZZ, MX, MY, MZ, M = np.asarray(standard, dtype=float)
    J = np.array([[XX, XY, XZ], [XY, YY, YZ], [XZ, YZ, ZZ]])
    S = 0.5 * np.trace(J) * np.eye(3) - J
    h = np.array([MX, MY, MZ])
    return np.block([[S, h[:, None]], [h[None, :], np.array([[M]])]])


def standard_from_cholesky(theta) -> np.ndarray:
    """Standard parameters from 10 log-Cholesky numbers: ``P = L Lᵀ``, ``L`` lower triangular, diagonal ``exp``.

    Every ``theta`` gives a physically consistent body and every such body
    has a ``theta`` (Rucker and Wensing 2022, in its lower-triangular form).
    """
    L = _cholesky_factor(theta)
    return _standard_from_pseudo(L @ L.T)


def _cholesky_factor(theta):
    t = np.asarray(theta, dtype=float)
    L = np.zeros((4, 4))
    L[np.diag_indices(4)] = np.exp(np.clip(t[:4], -40.0, 40.0))   # a trial step of the solver must not overflow
    L[np.tril_indices(4, -1)] = t[4:10]
    return L


def _standard_from_pseudo(P):
    """The standard parameters of a pseudo-inertia (linear in ``P``)."""
    S, h, m = P[:3, :3], P[:3, 3], P[3, 3]
    J = np.trace(S) * np.eye(3) - S
    return np.array([J[0, 0], J[0, 1], J[0, 2], J[1, 1], J[1, 2], J[2, 2], h[0], h[1], h[2], m])


_TRIL = tuple(zip(*np.tril_indices(4, -1)))


def _d_standard(theta):
    """``∂π/∂θ`` (10 × 10) of :func:`standard_from_cholesky`: ``dP = dL Lᵀ + L dLᵀ``, ``π`` linear in ``P``."""
    L = _cholesky_factor(theta)
    out = np.empty((10, 10))
    for i in range(10):
        dL = np.zeros((4, 4))
        if i < 4:
            dL[i, i] = L[i, i]                 # d exp(t)/dt
        else:
            dL[_TRIL[i - 4]] = 1.0
        out[:, i] = _standard_from_pseudo(dL @ L.T + L @ dL.T)
    return out


def _cholesky_from_standard(standard, floor=1e-9):
    P = pseudo_inertia(standard)
    w, V = np.linalg.eigh(P)
    P = (V * np.maximum(w, floor * max(1.0, w.max()))) @ V.T       # the nearest positive definite start
    L = np.linalg.cholesky(P)
    return np.concatenate([np.log(np.diag(L)), L[np.tril_indices(4, -1)]])


def physically_consistent(W, y, prior, links: int, extra: int = 0, prior_weight: float = 1e-6,
                          max_nfev: int = 500):
    """Standard parameters of bodies that exist, closest to the torques: ``min |W π(θ) − y|² + λ |π − π_prior|²``.

    Parameters
    ----------
    W : array_like, shape (rows, 10·links + extra)
        The observation matrix over the *standard* parameters, Khalil's order
        per link (``XX … M``), then ``extra`` columns (friction, rotor
        inertia) left unconstrained.
    y : array_like, shape (rows,)
    prior : array_like, shape (10·links + extra,)
        A starting point (e.g. CAD values, or the ordinary least squares'
        estimate mapped back); also what the unidentifiable directions are
        drawn to, with weight ``prior_weight`` relative to ``|W|²``.
    links : int
    extra : int
    max_nfev : int
        The solver's limit of residual evaluations (SciPy's ``least_squares``,
        trust-region reflective, with the exact Jacobian).

    Returns
    -------
    ndarray
        The standard parameters; each link's pseudo-inertia is positive
        definite by construction.

    Raises
    ------
    ImportError
        Without SciPy (the ``simulate`` extra).
    """
    from scipy.optimize import least_squares as nlsq

    W, y, prior = np.asarray(W, dtype=float), np.asarray(y, dtype=float), np.asarray(prior, dtype=float)
    p = 10 * links + extra
    if W.ndim != 2 or W.shape[1] != p or y.shape != (W.shape[0],) or prior.shape != (p,):
        raise ShapeError(f"W must be (rows, {p}), y (rows,) and prior ({p},); got {W.shape}, {y.shape}, "
                         f"{prior.shape}")
    if W.shape[0] > p:       # the same problem in p rows: |W π − y|² = |R π − Qᵀ y|² + a constant
        Q, W = np.linalg.qr(W)
        y = Q.T @ y
    scale = np.linalg.norm(W, 2)
    lam = np.sqrt(prior_weight) * scale

    def params(x):
        pis = [standard_from_cholesky(x[10 * k:10 * k + 10]) for k in range(links)]
        return np.concatenate(pis + [x[10 * links:]])

    def residual(x):
        pi = params(x)
        return np.concatenate([W @ pi - y, lam * (pi - prior)])

    def jacobian(x):          # exact: block diagonal ∂π/∂θ, the identity for the extra columns
        D = np.eye(p)
        for k in range(links):
            D[10 * k:10 * k + 10, 10 * k:10 * k + 10] = _d_standard(x[10 * k:10 * k + 10])
        return np.vstack([W @ D, lam * D])

    x0 = np.concatenate([_cholesky_from_standard(prior[10 * k:10 * k + 10]) for k in range(links)]
                        + [prior[10 * links:]])
    sol = nlsq(residual, x0, jac=jacobian, method="trf", x_scale="jac", xtol=1e-14, ftol=1e-14, gtol=1e-14,
               max_nfev=max_nfev)
    return params(sol.x)
