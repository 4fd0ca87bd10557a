r"""Statics: joint torques for a tip wrench, force-domain singularities, ellipsoids.

For a wrench ``F = [f; n]`` (force and moment) applied at the origin of the
last frame, the joint torques and forces in equilibrium are

* ``τ = Jᵀ F`` (virtual work, with ``J`` and ``F`` described in the same
  frame), or
* Craig's inward propagation, link by link from the tip:
  ``{}^if_i = {}^i_{i+1}R {}^{i+1}f_{i+1}``,
  ``{}^in_i = {}^i_{i+1}R {}^{i+1}n_{i+1} + {}^iP_{i+1} × {}^if_i``,
  ``τ_i = {}^in_i · ẑ_i`` (R joint) or ``{}^if_i · ẑ_i`` (P joint).

Both are available and agree (the tests show it). Numeric helpers give the
manipulability ``√det(J Jᵀ)``, the condition number, the velocity and force
ellipsoids, and the wrench that produces no joint torque at a singular
configuration (the force-domain singularity).

References
----------
Ghosal, lecture 19, outline: static equilibrium, relation between external
forces and moments and joint torques, singularities in the force domain.

Examples
--------
>>> import sympy as sp
>>> from symkin import robots
>>> fx, fy = sp.symbols("f_x f_y", real=True)
>>> tau = robots.planar_2r().joint_forces((fx, fy, 0), (0, 0, 0), frame=0)
>>> tau[1]
l_2*(-f_x*sin(theta_1 + theta_2) + f_y*cos(theta_1 + theta_2))
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from .errors import ShapeError
from .result import MatrixResult
from .rotation import as_vector3
from .simplification import simplify as _simplify

__all__ = [
    "JointForces",
    "joint_forces",
    "manipulability",
    "condition_number",
    "velocity_ellipsoid",
    "force_ellipsoid",
    "null_wrench",
]


class JointForces(MatrixResult):
    r"""``τ`` (n × 1) balancing a tip wrench: a SymPy matrix with what it refers to.

    Attributes
    ----------
    chain : SerialChain
    force, moment : ImmutableMatrix
        The wrench ``[f; n]`` at the origin of the last frame.
    frame : int
        The frame the wrench is described in.
    method : str
        ``"jacobian"`` or ``"propagation"``.
    wrench_symbols : tuple of Symbol
        The symbols of the wrench (the second argument group of :meth:`lambdify`).

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import robots
    >>> f = sp.symbols("f_x f_y", real=True)
    >>> tau = robots.planar_2r().joint_forces((*f, 0), (0, 0, 0), frame=0)
    >>> tau.wrench_symbols, tau.lambdify()([0, 0], [0, 1]).ravel().tolist()
    ((f_x, f_y), [2.0, 1.0])
    """

    _meta = ("chain", "force", "moment", "frame", "method", "wrench_symbols")

    def _lambdify_args(self):
        return (self.chain.coordinates, self.wrench_symbols)

    def _default_params(self):
        return self.chain.parameters

    def _latex_label(self):
        return r"\boldsymbol{\tau}"


def joint_forces(chain, force, moment, frame: int | None = None, method: str = "jacobian") -> JointForces:
    """Joint torques (R) and forces (P) that balance a wrench at the tip.

    Parameters
    ----------
    chain : SerialChain
    force, moment : 3-vectors
        ``f`` and ``n`` applied at the origin of the last frame {N}.
    frame : int, optional
        The frame whose axes ``force`` and ``moment`` are described in
        (default: {N} itself).
    method : {"jacobian", "propagation"}
        ``τ = Jᵀ F`` or the inward link-by-link recursion.

    Returns
    -------
    JointForces (n × 1)

    Raises
    ------
    ShapeError, FrameIndexError, ValueError

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import robots
    >>> f = sp.symbols("f_1:4", real=True)
    >>> ch = robots.planar_3r()
    >>> tj = ch.joint_forces(f, (0, 0, 0), method="jacobian")
    >>> tp = ch.joint_forces(f, (0, 0, 0), method="propagation")
    >>> (tj - tp).applyfunc(sp.simplify) == sp.zeros(3, 1)
    True
    """
    f = as_vector3(force, "force")
    n = as_vector3(moment, "moment")
    N = chain.n_frames
    j = N if frame is None else chain._check_index(frame)
    if method == "jacobian":
        J = chain.jacobian(frame=j).matrix
        tau = J.T * sp.Matrix.vstack(f, n)
    elif method == "propagation":
        tau = _inward(chain, f, n, j)
    else:
        raise ValueError(f"method must be 'jacobian' or 'propagation', not {method!r}")
    F = sp.Matrix.vstack(f, n)
    pnames = {str(k) for k in chain.parameters}
    wrench = []  # the wrench's own symbols, in order of appearance in [f; n]
    for e in F:
        for x in sorted(e.free_symbols, key=sp.default_sort_key):
            if x not in wrench and x not in chain.coordinates and str(x) not in pnames:
                wrench.append(x)
    return JointForces._result(_simplify(sp.ImmutableMatrix(tau)), chain=chain, force=f, moment=n, frame=j,
                               method=method, wrench_symbols=tuple(wrench))


def _inward(chain, f, n, j):
    """Craig's inward recursion over the A · M · B steps of the chain."""
    N = chain.n_frames
    if j != N:
        R = sp.Matrix(chain.rotation(N, j)).T  # {}^N_jR
        f, n = R * f, R * n
    taus = {q: sp.S.Zero for q in chain.coordinates}
    for link in reversed(chain.links):
        RB, pB = link.post[:3, :3], link.post[:3, 3]
        # wrench at the moving joint frame (before the constant B)
        f1 = RB * f
        n1 = RB * n + pB.cross(f1)
        kind = link.kind
        if kind == "R":
            taus[link.joint.variable] += (link.joint.axis.T * n1)[0]
        elif kind == "P":
            taus[link.joint.variable] += (link.joint.axis.T * f1)[0]
        elif kind == "mimic":  # q_m = k q + c: its effort counts k times on q (virtual work)
            m = link.joint
            motion = m.driven.angle if m.moves == "R" else m.driven.displacement
            k = sp.diff(motion, m.source)
            taus[m.source] += k * (m.axis.T * (n1 if m.moves == "R" else f1))[0]
        RA, pA = link.pre[:3, :3], link.pre[:3, 3]
        M = link.joint.motion()
        R = RA * M[:3, :3]
        O = pA + RA * M[:3, 3]
        f = R * f1
        n = R * n1 + O.cross(f)
        f, n = _simplify(sp.ImmutableMatrix(f), group=None), _simplify(sp.ImmutableMatrix(n), group=None)
    return sp.Matrix([taus[q] for q in chain.coordinates])


# ---------------------------------------------------------------------------
# Numeric measures (numpy; broadcast over leading axes)
# ---------------------------------------------------------------------------

def _as_jacobian_array(J) -> np.ndarray:
    A = np.asarray(J, dtype=float)
    if A.ndim < 2:
        raise ShapeError(f"a Jacobian array must be (..., m, n), got shape {A.shape}")
    return A


def manipulability(J) -> np.ndarray:
    """Yoshikawa's manipulability ``√det(J Jᵀ)`` (batch over leading axes).

    Examples
    --------
    >>> import numpy as np
    >>> from symkin.statics import manipulability
    >>> float(manipulability(np.diag([2.0, 3.0])))
    6.0
    """
    A = _as_jacobian_array(J)
    s = np.linalg.svd(A, compute_uv=False)
    return np.prod(s, axis=-1)


def condition_number(J) -> np.ndarray:
    """Ratio of the largest to the smallest singular value (inf at a singularity).

    Examples
    --------
    >>> import numpy as np
    >>> from symkin.statics import condition_number
    >>> float(condition_number(np.diag([2.0, 0.5])))
    4.0
    """
    A = _as_jacobian_array(J)
    s = np.linalg.svd(A, compute_uv=False)
    with np.errstate(divide="ignore"):
        return s[..., 0] / s[..., -1]


def velocity_ellipsoid(J):
    """Axes of the velocity ellipsoid ``{J q̇ : |q̇| ≤ 1}``.

    Returns
    -------
    lengths : ndarray (..., m)
        Semi-axis lengths (the singular values σ_i).
    directions : ndarray (..., m, m)
        Unit axis directions as columns (left singular vectors).

    Examples
    --------
    >>> import numpy as np
    >>> from symkin.statics import velocity_ellipsoid
    >>> lengths, dirs = velocity_ellipsoid(np.diag([2.0, 1.0]))
    >>> lengths.tolist()
    [2.0, 1.0]
    """
    A = _as_jacobian_array(J)
    U, s, _ = np.linalg.svd(A)
    m = A.shape[-2]
    full = np.zeros(A.shape[:-2] + (m,))
    full[..., : s.shape[-1]] = s
    return full, U


def force_ellipsoid(J):
    """Axes of the force ellipsoid ``{F : |Jᵀ F| ≤ 1}``: lengths 1/σ_i, same directions.

    A zero singular value gives an infinite axis: a wrench the structure
    bears with no joint torque (the force-domain singularity).

    Examples
    --------
    >>> import numpy as np
    >>> from symkin.statics import force_ellipsoid
    >>> force_ellipsoid(np.diag([2.0, 1.0]))[0].tolist()
    [0.5, 1.0]
    """
    lengths, U = velocity_ellipsoid(J)
    with np.errstate(divide="ignore"):
        return 1.0 / lengths, U


def null_wrench(J, tol: float = 1e-9):
    """Wrenches that produce no joint torque (``Jᵀ F = 0``) at a configuration.

    Parameters
    ----------
    J : (m, n) array
        A numeric Jacobian.
    tol : float
        Singular values below ``tol · σ_max`` count as zero.

    Returns
    -------
    ndarray (m, k)
        An orthonormal basis of the left null space (k = 0 away from a
        singularity).

    Examples
    --------
    >>> import numpy as np
    >>> from symkin.statics import null_wrench
    >>> null_wrench(np.array([[1.0, 0.0], [0.0, 0.0]])).ravel().tolist()
    [0.0, 1.0]
    """
    A = _as_jacobian_array(J)
    if A.ndim != 2:
        raise ShapeError("null_wrench takes one Jacobian (m, n), not a batch")
    U, s, _ = np.linalg.svd(A)
    full = np.zeros(A.shape[0])
    full[: s.size] = s
    smax = s.max() if s.size else 0.0
    return U[:, full <= tol * max(smax, 1.0)]
