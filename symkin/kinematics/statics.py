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
manipulability of the task rows (``√det(J_t J_tᵀ)``, the product of their
singular values) and its gradient, the condition number, the velocity and force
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

from ..errors import InputError, ShapeError
from ..core.results import MatrixResult
from ..spatial.rotations import as_vector3
from ..core.simplification import simplify_with
from ..lazy import public

__all__ = [
    "JointForces",
    "joint_forces",
    "tip_wrench",
    "manipulability",
    "manipulability_gradient",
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

    def lambdify_args(self):
        return (self.chain.coordinates, self.wrench_symbols)

    def default_params(self):
        return self.chain.parameters

    def latex_label(self):
        return r"\boldsymbol{\tau}"


def joint_forces(chain, force, moment, frame: int | None = None, method: str = "jacobian",
                 form: str = "auto") -> JointForces:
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
    form : {"auto", "closed", "program"}
        For ``method="jacobian"``: closed forms, or ``τ = Jᵀ F`` on the
        Jacobian's program (:func:`symkin.kinematics.program_builders.statics_program`); ``"auto"``
        takes the program where :func:`symkin.model.form.prefers_program` does
        (long chains, decimal angles).

    Returns
    -------
    JointForces (n × 1), or a Program of ``τ`` whose ``lambdify()`` takes ``(q, wrench)`` like it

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
    from .jacobian import jacobian
    from .program_builders import statics_program, wrench_symbols
    from ..model.form import resolve_form

    program = resolve_form(chain, form, program_allowed=method == "jacobian") == "program"
    if program and method != "jacobian":
        raise InputError("the program form is tau = J^T F (method='jacobian'); method='propagation' is closed")
    f = as_vector3(force, "force")
    n = as_vector3(moment, "moment")
    _check_wrench_names(chain, f, n)
    N = chain.n_frames
    j = N if frame is None else chain.check_index(frame)
    if program:
        return statics_program(chain, f, n, j)
    if method == "jacobian":
        J = jacobian(chain, frame=j).matrix
        tau = J.T * sp.Matrix.vstack(f, n)
    elif method == "propagation":
        tau = _inward(chain, f, n, j)
    else:
        raise InputError(f"method must be 'jacobian' or 'propagation', not {method!r}")
    return JointForces.make(simplify_with(chain.simplifier, sp.ImmutableMatrix(tau)), chain=chain, force=f,
                               moment=n, frame=j,
                               method=method, wrench_symbols=wrench_symbols(chain, sp.Matrix.vstack(f, n)))


def _chain_symbol_names(chain) -> set:
    """Names of every symbol the chain uses: its coordinates, its parameters, its steps' constants."""
    names = {str(q) for q in chain.coordinates} | {str(k) for k in chain.parameters}
    for s in chain.steps:
        names |= {str(x) for x in s.transform().free_symbols}
    return names


def tip_wrench(chain) -> tuple[sp.Matrix, sp.Matrix]:
    r"""Symbols for a tip wrench ``f = (f_x, f_y, f_z)``, ``n = (n_x, n_y, n_z)``, apart from the chain's own.

    Where a robot already has a parameter of one of those names (a length
    ``f_x``), the next free pair of letters is taken (``F``/``N``, then
    ``f_w``/``n_w``, …), so that a torque never mixes the two.

    Parameters
    ----------
    chain : SerialChain

    Returns
    -------
    (f, n) : pair of 3 × 1 sympy.Matrix of real symbols

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import SerialChain
    >>> from symkin.kinematics.statics import tip_wrench
    >>> from symkin import coordinates
    >>> fx, (q,) = sp.Symbol("f_x", positive=True), coordinates("q_1")
    >>> tip_wrench(SerialChain.from_dh([dict(alpha=0, a=0, d=0, theta=q)]))[0].T
    Matrix([[f_x, f_y, f_z]])
    >>> tip_wrench(SerialChain.from_dh([dict(alpha=0, a=fx, d=0, theta=q)]))[0].T
    Matrix([[F_x, F_y, F_z]])

    References
    ----------
    Lecture: statics, τ = [J]^T F (section on statics).
    """
    taken = _chain_symbol_names(chain)
    for k in range(100):
        fb, nb = [("f", "n"), ("F", "N")][k] if k < 2 else (f"f_w{k - 1}", f"n_w{k - 1}")
        names = [f"{b}_{a}" for b in (fb, nb) for a in "xyz"]
        if not taken & set(names):
            syms = sp.symbols(" ".join(names), real=True)
            return sp.Matrix(syms[:3]), sp.Matrix(syms[3:])
    raise InputError("no free names for the tip wrench's symbols")  # 100 taken pairs: not a robot


def _check_wrench_names(chain, f, n):
    """A wrench symbol that prints like one of the chain's symbols but is another would read as it."""
    own = {}
    for q in chain.coordinates:
        own[str(q)] = q
    for s in chain.steps:
        for x in s.transform().free_symbols:
            own.setdefault(str(x), x)
    for e in (*f, *n):
        for x in sp.sympify(e).free_symbols:
            if str(x) in own and own[str(x)] != x:
                raise InputError(f"the wrench's symbol {x} has the name of another symbol of the robot "
                                 f"(with other assumptions), so tau would print them alike; name "
                                 f"the wrench's symbols apart (symkin.kinematics.statics.tip_wrench(chain) "
                                 f"gives free names)")


def _inward(chain, f, n, j):
    """Craig's inward recursion over the A · M · B steps of the chain."""
    N = chain.n_frames
    if j != N:
        R = sp.Matrix(chain.rotation(N, j)).T  # {}^N_jR
        f, n = R * f, R * n
    taus = {q: sp.S.Zero for q in chain.coordinates}
    for link in reversed(chain.steps):
        RB, pB = link.post[:3, :3], link.post[:3, 3]
        # wrench at the moving joint frame (before the constant B)
        f1 = RB * f
        n1 = RB * n + pB.cross(f1)
        joint = link.joint
        if joint.moves is not None:  # θ = c q + o (mimic joints too): its effort counts c times on q (virtual work)
            taus[joint.driver] += joint.coefficient * joint.effort(f1, n1)   # Sᵀ [f; n]
        RA, pA = link.pre[:3, :3], link.pre[:3, 3]
        M = link.joint.motion()
        R = RA * M[:3, :3]
        O = pA + RA * M[:3, 3]
        f = R * f1
        n = R * n1 + O.cross(f)
        f = simplify_with(chain.simplifier, sp.ImmutableMatrix(f), None)
        n = simplify_with(chain.simplifier, sp.ImmutableMatrix(n), None)
    return sp.Matrix([taus[q] for q in chain.coordinates])


# ---------------------------------------------------------------------------
# Numeric measures (numpy; broadcast over leading axes)
# ---------------------------------------------------------------------------

def _as_jacobian_array(J) -> np.ndarray:
    A = np.asarray(J, dtype=float)
    if A.ndim < 2:
        raise ShapeError(f"a Jacobian array must be (..., m, n), got shape {A.shape}")
    return A


def _task_matrix(A, task, rows):
    """The rows of ``A`` a task keeps: ``task`` names (a six-row twist) or ``rows`` indices; all by default."""
    if task is not None and rows is not None:
        raise InputError("give task= or rows=, not both")
    if task is not None:
        from .tasks import ROW_NAMES, task_rows

        if A.shape[-2] != len(ROW_NAMES):
            raise ShapeError(f"task= names rows of a six-row twist [V; ω], but J has {A.shape[-2]} rows; "
                             "give rows= (indices) instead")
        rows = [ROW_NAMES.index(r) for r in task_rows(task)]
    if rows is None:
        return A, slice(None)
    idx = np.asarray(rows)
    if idx.ndim != 1 or idx.size == 0 or not np.issubdtype(idx.dtype, np.integer):
        raise InputError(f"rows= takes a non-empty sequence of row indices, not {rows!r}; use task= for row names")
    if len(set(idx.tolist())) != idx.size or idx.min() < -A.shape[-2] or idx.max() >= A.shape[-2]:
        raise InputError(f"rows={rows!r}: each index once, within the {A.shape[-2]} rows of J")
    return A[..., idx, :], idx


def manipulability(J, task=None, rows=None) -> np.ndarray:
    r"""Yoshikawa's manipulability of the task rows ``J_t``: the product of their singular values.

    One definition for every arm: ``w = σ_1 σ_2 ⋯ σ_r`` of ``J_t``
    (``r = min(rows, joints)``), which is

    * ``√det(J_t J_tᵀ)`` when the task has at most as many rows as the arm
      has joints -- Yoshikawa's measure; ``|det J_t|`` for a square task,
      e.g. ``l_1 l_2 |s_2|`` for the planar 2R's ``(v_x, v_y)``;
    * ``√det(J_tᵀ J_t)`` when it has more rows than joints (there
      ``det(J_t J_tᵀ) = 0`` at every configuration), the Gram determinant
      that :meth:`symkin.Jacobian.det` takes for such a task.

    It is 0 exactly where the task rows lose rank (the singular set). The
    rows are the task's: a whole six-row twist of an arm with fewer joints
    also counts the rows its task leaves out, so pass ``task=`` (row names)
    or ``rows=`` (indices), or use :meth:`symkin.kinematics.inverse.InverseVelocity.manipulability`,
    which takes the Jacobian's default task rows (``iv.task``) and gives the
    same number.

    Parameters
    ----------
    J : array_like, shape (..., m, n)
        Numeric Jacobians; leading axes are a batch.
    task : str or sequence of str, optional
        Row names (``("v_x", "v_y")``) or a preset (``"position"``) of a
        six-row twist ``[V; ω]``.
    rows : sequence of int, optional
        Row indices instead of ``task``. Default: every row of ``J``.

    Returns
    -------
    ndarray, shape (...)

    Raises
    ------
    ShapeError
        If ``J`` is not ``(..., m, n)``, or ``task`` is given for a ``J``
        that is not six rows.
    ValueError
        For both ``task`` and ``rows``, or an unknown row.

    See Also
    --------
    manipulability_gradient : ``∂w/∂q`` from the kinematic Hessian.

    References
    ----------
    T. Yoshikawa, "Manipulability of robotic mechanisms", *Int. J. Robotics
    Research* 4(2), 1985 (``w = √det(J Jᵀ)``; ``|det J|`` for a square
    ``J``); Ghosal, lecture 19, eq. 18 (the planar 3R's ``J`` maps the joint
    rates to the tool's velocity) and its singularities in the velocity
    domain, where ``w = 0``.

    Examples
    --------
    >>> import numpy as np
    >>> from symkin.kinematics.statics import manipulability
    >>> float(manipulability(np.diag([2.0, 3.0])))
    6.0

    A planar 2R (``l_1 = l_2 = 1``) in the six-row twist: its task rows are
    ``v_x, v_y``, and ``w = l_1 l_2 |s_2|``:

    >>> from symkin import robots
    >>> J = robots.planar_2r(numeric=True).jacobian().lambdify()([0.3, 1.1])
    >>> J.shape, round(float(manipulability(J, task=("v_x", "v_y"))), 6), round(float(np.sin(1.1)), 6)
    ((6, 2), 0.891207, 0.891207)
    >>> round(float(manipulability(J)), 6)       # all six rows: √det(JᵀJ), ω_z counted too
    1.339496
    """
    A, _ = _task_matrix(_as_jacobian_array(J), task, rows)
    return np.prod(np.linalg.svd(A, compute_uv=False), axis=-1)


def _others(s):
    """``∏_{k≠i} σ_k`` for each i, without dividing (prefix times suffix products): finite when a σ is 0."""
    one = np.ones(s.shape[:-1] + (1,))
    before = np.concatenate([one, np.cumprod(s[..., :-1], axis=-1)], axis=-1)
    after = np.concatenate([np.cumprod(s[..., :0:-1], axis=-1)[..., ::-1], one], axis=-1)
    return before * after


def manipulability_gradient(J, H, task=None, rows=None) -> np.ndarray:
    r"""``∂w/∂q_j`` of :func:`manipulability` from the kinematic Hessian ``H_j = ∂J/∂q_j``.

    ``∂w/∂q_j = tr(G H_{t,j})`` with ``G = V diag(∏_{k≠i} σ_k) Uᵀ`` from
    the SVD ``J_t = U Σ Vᵀ`` of the task rows. Where ``J_t`` has full rank,
    ``G = w J_t^+`` and this is ``w tr(J_t^+ H_{t,j})``:
    ``w tr((J_t J_tᵀ)^{-1} J_t H_{t,j}ᵀ)`` for a task of at most as many
    rows as joints, ``w tr((J_tᵀ J_t)^{-1} J_tᵀ H_{t,j})`` for more. ``G``
    needs no inverse, so the gradient is finite wherever ``w`` is defined:
    at a singular configuration (``w = 0``, a kink like that of ``|s_2|``)
    it is the gradient on one side of the singular set, which points away
    from it as a gradient ascent should; where the rank drops by two or
    more it is 0.

    Parameters
    ----------
    J : array_like, shape (..., m, n)
    H : array_like, shape (..., n, m, n)
        ``H[..., j, :, :] = ∂J/∂q_j``, as :meth:`SerialChain.hessian`
        lambdifies (same rows as ``J``).
    task, rows
        The task rows, as :func:`manipulability`.

    Returns
    -------
    ndarray, shape (..., n)

    Raises
    ------
    ShapeError
        If ``H`` does not match ``J``.

    References
    ----------
    T. Yoshikawa, "Manipulability of robotic mechanisms", *Int. J. Robotics
    Research* 4(2), 1985 (the gradient of ``w`` drives the null-space
    motion of a redundant arm away from singularities).

    Examples
    --------
    The planar 2R's ``w = l_1 l_2 |s_2|`` has the gradient ``(0, l_1 l_2 c_2)`` (``s_2 > 0``):

    >>> import numpy as np
    >>> from symkin import robots
    >>> from symkin.kinematics.statics import manipulability_gradient
    >>> arm = robots.planar_2r(numeric=True)
    >>> q = np.array([0.3, 1.1])
    >>> J, H = arm.jacobian().lambdify()(q), arm.hessian().lambdify()(q)
    >>> g = manipulability_gradient(J, H, task=("v_x", "v_y"))
    >>> bool(np.allclose(g, [0.0, np.cos(1.1)]))
    True
    """
    A = _as_jacobian_array(J)
    B = np.asarray(H, dtype=float)
    m, n = A.shape[-2:]
    if B.shape[-3:] != (n, m, n):
        raise ShapeError(f"H must be (..., {n}, {m}, {n}) (∂J/∂q_j for each of the {n} joints) for J of shape "
                         f"{A.shape}, got {B.shape}")
    A, idx = _task_matrix(A, task, rows)
    B = B[..., idx, :]
    U, s, Vh = np.linalg.svd(A, full_matrices=False)
    G = np.einsum("...ki,...k,...rk->...ir", Vh, _others(s), U)   # V diag(∏_{k≠i}σ_k) Uᵀ, (..., n, m_t)
    return np.einsum("...ir,...jri->...j", G, B)


def condition_number(J) -> np.ndarray:
    """Ratio of the largest to the smallest singular value (inf at a singularity).

    Examples
    --------
    >>> import numpy as np
    >>> from symkin.kinematics.statics import condition_number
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
    >>> from symkin.kinematics.statics import velocity_ellipsoid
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
    >>> from symkin.kinematics.statics import force_ellipsoid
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
    >>> from symkin.kinematics.statics import null_wrench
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

public(JointForces, condition_number, force_ellipsoid, joint_forces, manipulability, null_wrench, tip_wrench,
       velocity_ellipsoid)  # symkin.JointForces …: reprs and pickles name no internal module
