r"""One derivative up from the Jacobian: the kinematic Hessian ``∂J/∂q``, ``J̇`` and ``J̇ q̇``.

The geometric Jacobian's columns are ``J_i = [z_i × (p - o_i); z_i]`` for a
rotary joint and ``[z_i; 0]`` for a prismatic one (eqs. 13–18 summed up).
Turning joint ``j`` rotates everything after it about ``z_j``, and moving
any joint moves the point ``p``, so the derivatives are cross products of
columns -- no entry of ``J`` is ever differentiated:

* ``∂J_i/∂q_j = [z_j × J_{v,i}; z_j × z_i]`` for a rotary ``j ≤ i``;
* ``∂J_i/∂q_j = [z_i × J_{v,j}; 0]`` for ``j > i`` (rotary ``i``: only ``p`` moves);
* for a prismatic ``i``: ``[z_j × z_i; 0]`` for a rotary ``j < i``;
* zero otherwise.

``J̇ = Σ_j (∂J/∂q_j) q̇_j``, which sums up to ``J̇_i = [W_i × J_{v,i} +
z_i × S_i; W_i × z_i]`` (rotary ``i``) with ``W_i = Σ_{j ≤ i} z_j q̇_j`` the
angular velocity of the link after joint ``i`` and ``S_i = Σ_{j > i}
J_{v,j} q̇_j`` the velocity that the later joints give the point:
``O(n)`` cross products. ``J̇ q̇`` is the acceleration of the point with
``q̈ = 0`` (the velocity-product term), taken from the outward
acceleration propagation (:mod:`symkin.acceleration`), so
``V̇ = J q̈ + J̇ q̇``.

In another frame {k} the Jacobian is ``{}^{k}J = \mathrm{diag}(R^T, R^T)
{}^{0}J`` with ``R = {}^{0}_{k}R(q)``, and ``J̇`` here is the time
derivative of that matrix: ``{}^{k}J̇ = \mathrm{diag}(R^T, R^T)({}^{0}J̇ -
\mathrm{diag}([ω_k], [ω_k]) {}^{0}J)``, ``ω_k`` the angular velocity of frame
{k} in {0}; likewise for the Hessian.

References
----------
Ghosal, lecture 19, eqs. 13–18 (the columns); J. Haviland and P. Corke,
"Manipulator Differential Kinematics", IEEE RAM 2023 (the Hessian's
structure).

Examples
--------
>>> from symkin import robots
>>> arm = robots.planar_2r()
>>> Jd = arm.jacobian_dot()
>>> Jd[:2, :]
Matrix([
[-l_1*cos(theta_1)*theta_1_dot - l_2*(theta_1_dot + theta_2_dot)*cos(theta_1 + theta_2), -l_2*(theta_1_dot + theta_2_dot)*cos(theta_1 + theta_2)],
[-l_1*sin(theta_1)*theta_1_dot - l_2*(theta_1_dot + theta_2_dot)*sin(theta_1 + theta_2), -l_2*(theta_1_dot + theta_2_dot)*sin(theta_1 + theta_2)]])
>>> arm.hessian().shape                   # (n, 6, n): H[j] = dJ/dq_j
(2, 6, 2)
"""

from __future__ import annotations

import sympy as sp

from .jacobians import ROW_NAMES, task_rows
from .result import ArrayResult, MatrixResult
from .rotation import as_vector3
from .simplification import matmul
from .simplification import simplify as _simplify

__all__ = ["JacobianDot", "JacobianDotRates", "Hessian", "hessian", "jacobian_dot", "jacobian_dot_rates"]


def _label(kind, chain, frame):
    from .printing import quantity

    return quantity(kind, ref=chain.frame_label(frame) if chain is not None and frame else frame)


class JacobianDot(MatrixResult):
    r"""``J̇``, the time derivative of a geometric Jacobian: a SymPy matrix with what it refers to.

    Same rows, columns, frame, point and link as the :class:`symkin.Jacobian`
    it is the derivative of; the entries are in the joint coordinates and
    rates, so ``lambdify()`` takes ``(q, q_dot)``.

    Examples
    --------
    >>> from symkin import robots
    >>> Jd = robots.planar_3r().jacobian_dot(task="planar")
    >>> Jd.shape, Jd.row_names, Jd.frame
    ((3, 3), ('v_x', 'v_y', 'omega_z'), 0)
    >>> f = Jd.lambdify()
    >>> (f([0.0, 0.0, 0.0], [1.0, 0.0, 0.0])[:, 0] + 0.0).round(12).tolist()  # -(l_1 + l_2 + l_3) θ̇_1
    [-2.1, 0.0, 0.0]
    """

    _meta = ("coordinates", "frame", "link", "point", "chain", "row_names")

    def _lambdify_args(self):
        return (self.coordinates, tuple(q.rate for q in self.coordinates))

    def _default_params(self):
        return None if self.chain is None else self.chain.parameters

    def _latex_label(self) -> str:
        return _label("J_dot", self.chain, self.frame)

    def describe(self) -> str:
        return f"JacobianDot {self.rows}x{self.cols} of frame {self.link}, described in frame {self.frame}"


class JacobianDotRates(MatrixResult):
    r"""``J̇ q̇``: the acceleration terms that are products of rates (``V̇ = J q̈ + J̇ q̇``).

    ``lambdify()`` takes ``(q, q_dot)``.

    Examples
    --------
    >>> from symkin import robots
    >>> robots.planar_2r().jacobian_dot_rates(task="position").T
    Matrix([[-l_1*cos(theta_1)*theta_1_dot**2 - l_2*(theta_1_dot**2 + 2*theta_1_dot*theta_2_dot + theta_2_dot**2)*cos(theta_1 + theta_2), -l_1*sin(theta_1)*theta_1_dot**2 - l_2*(theta_1_dot**2 + 2*theta_1_dot*theta_2_dot + theta_2_dot**2)*sin(theta_1 + theta_2), 0]])
    """

    _meta = ("coordinates", "frame", "link", "point", "chain", "row_names")

    def _lambdify_args(self):
        return (self.coordinates, tuple(q.rate for q in self.coordinates))

    def _default_params(self):
        return None if self.chain is None else self.chain.parameters

    def _latex_label(self) -> str:
        return _label("J_dot", self.chain, self.frame) + r"\,\dot{q}"


class Hessian(ArrayResult):
    r"""The kinematic Hessian: ``H[j, r, i] = ∂J_{r i}/∂q_j``, shape ``(n, rows, n)`` (a SymPy array).

    ``H[j]`` is the 6 × n matrix ``∂J/∂q_j`` (the layout of the Robotics
    Toolbox's ``hessian0``). ``lambdify()`` takes ``q`` and gives
    ``(..., n, rows, n)``.

    Examples
    --------
    >>> from symkin import robots
    >>> H = robots.planar_2r().hessian(task="position")
    >>> H.shape, H.row_names
    ((2, 3, 2), ('v_x', 'v_y', 'v_z'))
    >>> H[1, 0, 0]                       # d(J_11)/d(theta_2)
    -l_2*cos(theta_1 + theta_2)
    """

    _meta = ("coordinates", "frame", "link", "point", "chain", "row_names")

    def _lambdify_args(self):
        return (self.coordinates,)

    def _default_params(self):
        return None if self.chain is None else self.chain.parameters

    def _latex_label(self) -> str:
        return _label("H", self.chain, self.frame)

    def _repr_latex_(self) -> str:
        from .printing import latex

        blocks = [r"\frac{\partial}{\partial %s} %s &= %s" % (latex(q), _label("J", self.chain, self.frame),
                                                              latex(self.array[j].tomatrix()))
                  for j, q in enumerate(self.coordinates)]
        return "$$\\begin{aligned}" + " \\\\ ".join(blocks) + "\\end{aligned}$$"


# ---------------------------------------------------------------------------
# The columns, their derivatives, another frame
# ---------------------------------------------------------------------------

def _kinds(chain):
    """R or P per column, or None when a mimic joint couples two joints to one coordinate."""
    if any(l.kind == "mimic" for l in chain.links):
        return None
    return [chain.links[chain.joint_frame(q) - 1].kind for q in chain.coordinates]


def _zero():
    return sp.zeros(3, 1)


def _base(chain, point, link):
    """``(J_0, Jv columns, axes)`` of the point's Jacobian in {0} (closed form)."""
    J0 = chain.jacobian(frame=0, point=point, link=link, form="closed")
    kinds = _kinds(chain)
    n = J0.cols
    Jv = [sp.Matrix(J0[:3, i]) for i in range(n)]
    z = None if kinds is None else [sp.Matrix(J0[3:, i]) if kinds[i] == "R" else Jv[i] for i in range(n)]
    return J0, kinds, Jv, z


def _hessian0(chain, J0, kinds, Jv, z):
    """``[∂J_0/∂q_j for j]`` (6 × n each), from cross products of the columns."""
    n = J0.cols
    if kinds is None:  # mimic joints: one coordinate turns two axes, differentiate the closed form
        return [J0.matrix.diff(q) for q in chain.coordinates]
    H = []
    for j in range(n):
        cols = []
        for i in range(n):
            dv = dw = _zero()
            if kinds[i] == "R":
                if j <= i and kinds[j] == "R":
                    dv, dw = z[j].cross(Jv[i]), z[j].cross(z[i])
                elif j > i:
                    dv = z[i].cross(Jv[j])
            elif j < i and kinds[j] == "R":
                dv = z[j].cross(z[i])
            cols.append(sp.Matrix.vstack(dv, dw))
        H.append(sp.Matrix.hstack(*cols))
    return H


def _jdot0(chain, J0, kinds, Jv, z):
    """``J̇`` in {0}: ``J̇_i = [W_i × J_{v,i} + z_i × S_i; W_i × z_i]`` (rotary), ``[W_i × z_i; 0]`` (prismatic)."""
    n = J0.cols
    qd = [q.rate for q in chain.coordinates]
    if kinds is None:
        return sp.Matrix(J0.matrix.applyfunc(lambda e: sum(e.diff(q) * r for q, r in zip(chain.coordinates, qd))))
    W, Ws = _zero(), []
    for i in range(n):
        if kinds[i] == "R":
            W = W + z[i] * qd[i]
        Ws.append(W)
    S, Ss = _zero(), [None] * n
    for i in range(n - 1, -1, -1):
        Ss[i] = S
        S = S + Jv[i] * qd[i]
    cols = []
    for i in range(n):
        if kinds[i] == "R":
            cols.append(sp.Matrix.vstack(Ws[i].cross(Jv[i]) + z[i].cross(Ss[i]), Ws[i].cross(z[i])))
        else:
            cols.append(sp.Matrix.vstack(Ws[i].cross(z[i]), _zero()))
    return sp.Matrix.hstack(*cols)


def _skew(w):
    return sp.Matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def _frame_omega(chain, k):
    """``ω_k``: the angular velocity of frame {k} relative to {0}, in {0}'s axes."""
    vel = chain.link_velocities(form="closed")[k]
    return sp.Matrix(matmul(chain.rotation(k), vel.omega.matrix))


def _to_frame(chain, k, M0, J0=None, omega=None):
    """``diag(Rᵀ, Rᵀ) (M0 - diag([ω], [ω]) J0)``: a derivative of ``{}^{k}J`` from the {0} quantities."""
    if not k:
        return M0
    Rt = sp.Matrix(chain.rotation(k)).T
    if J0 is not None:
        Om = _skew(omega)
        M0 = sp.Matrix.vstack(M0[:3, :] - Om * J0[:3, :], M0[3:, :] - Om * J0[3:, :])
    return sp.Matrix.vstack(matmul(Rt, M0[:3, :]), matmul(Rt, M0[3:, :]))


def _rows(names, M):
    return M.extract([ROW_NAMES.index(r) for r in names], list(range(M.cols)))


def _prepare(chain, frame, point, link, task):
    k = chain._check_index(frame)
    N = chain.n_frames if link is None else chain._check_index(link, "link")
    names = ROW_NAMES if task is None else task_rows(task)
    return k, N, names


def hessian(chain, frame: int = 0, point=None, link: int | None = None, task=None) -> Hessian:
    r"""The kinematic Hessian ``∂J/∂q`` of :func:`symkin.jacobians.jacobian` (same arguments).

    Returns
    -------
    Hessian
        Shape ``(n, rows, n)``; ``H[j]`` is ``∂J/∂q_j``.

    References
    ----------
    Ghosal, lecture 19, eqs. 13–18; Haviland and Corke (2023), the Hessian's structure.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import robots
    >>> from symkin.hessian import hessian
    >>> arm = robots.puma560()
    >>> H = hessian(arm)
    >>> q = arm.coordinates
    >>> J = arm.jacobian()
    >>> sp.simplify(H[1, 0, 2] - J[0, 2].diff(q[1]))   # one entry against brute force
    0
    """
    k, N, names = _prepare(chain, frame, point, link, task)
    J0, kinds, Jv, z = _base(chain, point, link)
    H0 = _hessian0(chain, J0, kinds, Jv, z)
    out = []
    for j, q in enumerate(chain.coordinates):
        if k:
            Rt = sp.Matrix(chain.rotation(k)).T
            Hj = H0[j]
            moves = kinds is not None and kinds[j] == "R" and chain.joint_frame(q) <= k
            if kinds is None:  # d(R^T J0)/dq_j by the product rule, R^T differentiated as it is
                dRt = sp.Matrix(chain.rotation(k)).T.diff(q)
                Hj = sp.Matrix.vstack(matmul(Rt, Hj[:3, :]) + dRt * J0[:3, :], matmul(Rt, Hj[3:, :]) + dRt * J0[3:, :])
            else:
                Hj = _to_frame(chain, k, Hj, J0.matrix if moves else None, z[j] if moves else None)
        else:
            Hj = H0[j]
        out.append(_simplify(sp.ImmutableMatrix(_rows(names, sp.Matrix(Hj))), group=None))
    arr = sp.ImmutableDenseNDimArray([M.tolist() for M in out], (len(out), len(names), J0.cols)) if out \
        else sp.ImmutableDenseNDimArray([], (0, len(names), 0))
    return Hessian._result(arr, coordinates=chain.coordinates, frame=k, link=N, point=J0.point, chain=chain,
                           row_names=names)


def jacobian_dot(chain, frame: int = 0, point=None, link: int | None = None, task=None) -> JacobianDot:
    r"""``J̇``: the time derivative of :func:`symkin.jacobians.jacobian` (same arguments and rows).

    Built from the Jacobian's columns (``O(n)`` cross products, see the
    module docstring); in frame {k} it is the derivative of the matrix
    ``{}^{k}J`` itself, ``diag(Rᵀ, Rᵀ)({}^{0}J̇ - diag([ω_k], [ω_k]) {}^{0}J)``.

    Raises
    ------
    FrameIndexError, ShapeError, ValueError
        As :func:`symkin.jacobians.jacobian`.

    References
    ----------
    Ghosal, lecture 19, eqs. 13–18 differentiated.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.hessian import jacobian_dot
    >>> jacobian_dot(robots.planar_2r(), task="planar")[2, :]    # ω_z = θ̇_1 + θ̇_2 has constant coefficients
    Matrix([[0, 0]])
    """
    k, N, names = _prepare(chain, frame, point, link, task)
    J0, kinds, Jv, z = _base(chain, point, link)
    Jd0 = _jdot0(chain, J0, kinds, Jv, z)
    M = _to_frame(chain, k, Jd0, J0.matrix, _frame_omega(chain, k) if k else None)
    M = _simplify(sp.ImmutableMatrix(_rows(names, sp.Matrix(M))), group="terms")
    return JacobianDot._result(M, coordinates=chain.coordinates, frame=k, link=N, point=J0.point, chain=chain,
                               row_names=names)


def jacobian_dot_rates(chain, frame: int = 0, point=None, link: int | None = None, task=None) -> JacobianDotRates:
    r"""``J̇ q̇``: the acceleration of the point with ``q̈ = 0``, from the outward acceleration propagation.

    ``[V̇; ω̇] = J q̈ + J̇ q̇`` in {0}. In frame {k} this is ``{}^{k}J̇ q̇`` of
    :func:`jacobian_dot` (the derivative of the matrix ``{}^{k}J``).

    References
    ----------
    Ghosal, lecture 19, eqs. 13–16 differentiated; Craig, eqs. 6.32–6.35.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.hessian import jacobian_dot_rates
    >>> jacobian_dot_rates(robots.planar_2r(), task="planar")[2]
    0
    """
    k, N, names = _prepare(chain, frame, point, link, task)
    acc = chain.link_accelerations()[N]
    zero_acc = {q.rate.rate: 0 for q in chain.coordinates}
    RN = sp.Matrix(chain.rotation(N))
    a = matmul(RN, acc.v_dot.matrix.xreplace(zero_acc))
    wd = matmul(RN, acc.omega_dot.matrix.xreplace(zero_acc))
    p = sp.zeros(3, 1) if point is None else sp.Matrix(as_vector3(point, "point"))
    if point is not None:
        w = _frame_omega(chain, N)
        r = matmul(RN, p)
        a = sp.Matrix(a) + sp.Matrix(wd).cross(r) + w.cross(w.cross(r))
    M0 = sp.Matrix.vstack(sp.Matrix(a), sp.Matrix(wd))
    if k:
        J0 = chain.jacobian(frame=0, point=point, link=link, form="closed")
        twist = J0.matrix * sp.Matrix([q.rate for q in chain.coordinates])
        M0 = _to_frame(chain, k, M0, twist, _frame_omega(chain, k))
    M = _simplify(sp.ImmutableMatrix(_rows(names, sp.Matrix(M0))), group="terms")
    return JacobianDotRates._result(M, coordinates=chain.coordinates, frame=k, link=N, point=sp.ImmutableMatrix(p),
                                    chain=chain, row_names=names)
