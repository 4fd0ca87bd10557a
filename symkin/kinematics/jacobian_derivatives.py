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
``O(n)`` cross products. In {0}, ``J̇ q̇`` is the acceleration of the point
with ``q̈ = 0`` (the velocity-product term), so ``V̇ = J q̈ + J̇ q̇`` -- the
identity the outward acceleration propagation (:mod:`symkin.kinematics.accelerations`)
checks. (In another frame it is the derivative of the components: it
differs from the acceleration described there by ``ω_k × {}^{k}V``.)

In another frame {k} the Jacobian is ``{}^{k}J = \mathrm{diag}(R^T, R^T)
{}^{0}J`` with ``R = {}^{0}_{k}R(q)``, and ``J̇`` here is the time
derivative of that matrix: ``{}^{k}J̇ = \mathrm{diag}(R^T, R^T){}^{0}J̇ -
\mathrm{diag}([ω_k], [ω_k]) {}^{k}J``, ``ω_k`` the angular velocity of frame
{k} in its own axes. Cross products turn with the axes, so both terms are
formed from the columns of the compact ``{}^{k}J`` itself (never by rotating
a base-frame ``J̇``); likewise for the Hessian.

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

from . import derivative_programs
from ..errors import InputError
from ..model.form import resolve_form
from ..model.store import result_key, store_of
from ..spatial.rotations import as_vector3
from .jacobian import jacobian
from .tasks import ROW_NAMES, task_rows
from ..core.results import ArrayResult, MatrixResult
from ..core.simplification import simplify_with
from ..lazy import public

__all__ = ["JacobianDot", "JacobianDotRates", "Hessian", "hessian", "jacobian_dot", "jacobian_dot_rates"]


def _label(kind, chain, frame):
    from ..core.latex import quantity

    return quantity(kind, ref=chain.frame_tex_label(frame) if chain is not None and frame else frame)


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

    def lambdify_args(self):
        return (self.coordinates, tuple(q.rate for q in self.coordinates))

    def default_params(self):
        return None if self.chain is None else self.chain.parameters

    def latex_label(self) -> str:
        return _label("J_dot", self.chain, self.frame)

    def describe(self) -> str:
        return f"JacobianDot {self.rows}x{self.cols} of frame {self.link}, described in frame {self.frame}"


class JacobianDotRates(JacobianDot):
    r"""``J̇ q̇``: the terms of ``d/dt(J q̇)`` that are products of rates (in {0}: ``V̇ = J q̈ + J̇ q̇``).

    Same metadata and arguments as :class:`JacobianDot`; ``lambdify()`` takes ``(q, q_dot)``.

    Examples
    --------
    >>> from symkin import robots
    >>> robots.planar_2r().jacobian_dot_rates(task="position").T
    Matrix([[-l_1*cos(theta_1)*theta_1_dot**2 - l_2*(theta_1_dot**2 + 2*theta_1_dot*theta_2_dot + theta_2_dot**2)*cos(theta_1 + theta_2), -l_1*sin(theta_1)*theta_1_dot**2 - l_2*(theta_1_dot**2 + 2*theta_1_dot*theta_2_dot + theta_2_dot**2)*sin(theta_1 + theta_2), 0]])
    """

    def describe(self) -> str:
        return f"JacobianDotRates {self.rows}x1 of frame {self.link}, described in frame {self.frame}"

    def latex_label(self) -> str:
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

    def lambdify_args(self):
        return (self.coordinates,)

    def default_params(self):
        return None if self.chain is None else self.chain.parameters

    def latex_label(self) -> str:
        return _label("H", self.chain, self.frame)

    def _repr_latex_(self) -> str:
        from ..core.latex import latex

        blocks = [r"\frac{\partial}{\partial %s} %s &= %s" % (latex(q), _label("J", self.chain, self.frame),
                                                              latex(self.array[j].tomatrix()))
                  for j, q in enumerate(self.coordinates)]
        return "$$\\begin{aligned}" + " \\\\ ".join(blocks) + "\\end{aligned}$$"


# ---------------------------------------------------------------------------
# The columns, their derivatives, another frame
# ---------------------------------------------------------------------------

def _cross_products_hold(chain) -> bool:
    """Whether the cross-product structure holds: each coordinate drives one joint, ``θ = c q + o``.

    Not when a mimic joint couples two joints to one coordinate (its
    :attr:`~symkin.model.joints.Joint.driver` is another joint's variable),
    or a joint's value is not affine in its coordinate (its column's factor
    ``∂θ/∂q`` then depends on ``q`` too): those are differentiated instead.
    For ``θ = c q + o`` the column is ``c`` times the unit one and the
    cross products hold as they are.
    """
    return all(s.joint.driver == s.joint.variable and s.joint.affine for s in chain.steps)


def _zero():
    return sp.zeros(3, 1)


def _base(chain, k, point, link):
    """``(J_k, Jv columns, w columns)`` of the point's Jacobian described in {k} (closed form).

    ``w[i]`` is column i's angular part, the axis a rotary joint turns about
    times its rate coefficient and zero for a prismatic one: the joint's own
    ``S`` (motion subspace) seen in {k}, so no branch on the joint's type is
    needed below. The axes are those of every joint (from the last frame's
    Jacobian when the point's link ends earlier: a joint beyond it still
    turns {k}). ``w`` is ``None`` where the cross products do not hold.
    """
    Jk = jacobian(chain, frame=k, point=point, link=link)
    n = Jk.cols
    Jv = [sp.Matrix(Jk[:3, i]) for i in range(n)]
    if not _cross_products_hold(chain):
        return Jk, Jv, None
    full = Jk if Jk.link == chain.n_frames else jacobian(chain, frame=k)
    return Jk, Jv, [sp.Matrix(full[3:, i]) for i in range(n)]


def _turns(chain, k, w):
    """Per column: does the joint turn frame {k} (a joint with an angular part, at or before it)?"""
    return [not w[j].is_zero_matrix and 0 < chain.joint_frame(q) <= k for j, q in enumerate(chain.coordinates)]


def _active(chain, Jk):
    """Per column: is the joint at or before the point's link (else its column is zero)?"""
    return [chain.joint_frame(q) <= Jk.link for q in chain.coordinates]


def _correct(M, Jk, w):
    """``M - diag([w], [w]) J_k``: the turning of frame {k}'s own axes."""
    Om = _skew(w)
    return sp.Matrix.vstack(M[:3, :] - Om * Jk[:3, :], M[3:, :] - Om * Jk[3:, :])


def _hessian_k(chain, k, Jk, Jv, w):
    """``[∂({}^{k}J)/∂q_j for j]`` (6 × n each), from cross products of the columns of ``{}^{k}J``.

    With ``J_i = [J_{v,i}; w_i]`` (``w_i = 0`` for a prismatic joint):
    ``∂J_i/∂q_j = [w_j × J_{v,i}; w_j × w_i]`` for ``j ≤ i`` and
    ``[w_i × J_{v,j}; 0]`` for ``j > i``. Cross products turn with the
    axes, so this holds in any frame's components; a joint that turns {k}
    itself adds ``-diag([w_j], [w_j]) {}^{k}J``.
    """
    n = Jk.cols
    if w is None:  # mimic joints: one coordinate turns two axes, differentiate the closed form
        return [Jk.matrix.diff(q) for q in chain.coordinates]
    turns = _turns(chain, k, w)
    active = _active(chain, Jk)
    H = []
    for j in range(n):
        cols = []
        for i in range(n):
            dv = dw = _zero()
            if not active[i]:  # a joint beyond the point's link: its column is zero, and so its derivatives
                pass
            elif j <= i:
                if not w[j].is_zero_matrix:
                    dv, dw = w[j].cross(Jv[i]), w[j].cross(w[i])
            elif not w[i].is_zero_matrix:
                dv = w[i].cross(Jv[j])
            cols.append(sp.Matrix.vstack(dv, dw))
        Hj = sp.Matrix.hstack(*cols)
        H.append(_correct(Hj, Jk.matrix, w[j]) if turns[j] else Hj)
    return H


def _jdot_k(chain, k, Jk, Jv, w):
    """``{}^{k}J̇``: ``J̇_i = [W_i × J_{v,i} + w_i × S_i; W_i × w_i]`` in {k}'s components (``W_i``: the
    angular velocity up to joint i, ``S_i`` the velocity the joints after it give the point), less
    ``diag([ω_k], [ω_k]) {}^{k}J`` for the turning of {k} itself."""
    n = Jk.cols
    qd = [q.rate for q in chain.coordinates]
    if w is None:
        return sp.Matrix(Jk.matrix.applyfunc(lambda e: sum(e.diff(q) * r for q, r in zip(chain.coordinates, qd))))
    W, Ws = _zero(), []
    for i in range(n):
        if not w[i].is_zero_matrix:
            W = W + w[i] * qd[i]
        Ws.append(W)
    S, Ss = _zero(), [None] * n  # (W sums the axes of every joint before i: all at or before the point's link)
    for i in range(n - 1, -1, -1):
        Ss[i] = S
        S = S + Jv[i] * qd[i]
    cols = []
    active = _active(chain, Jk)
    for i in range(n):
        if not active[i]:
            cols.append(sp.zeros(6, 1))
        elif not w[i].is_zero_matrix:
            cols.append(sp.Matrix.vstack(Ws[i].cross(Jv[i]) + w[i].cross(Ss[i]), Ws[i].cross(w[i])))
        else:
            cols.append(sp.Matrix.vstack(Ws[i].cross(Jv[i]), _zero()))
    M = sp.Matrix.hstack(*cols) if cols else sp.zeros(6, 0)
    turns = _turns(chain, k, w)
    if any(turns):
        omega = sum((w[j] * qd[j] for j in range(n) if turns[j]), _zero())
        M = _correct(M, Jk.matrix, omega)
    return M


def _skew(w):
    return sp.Matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def _rows(names, M):
    return M.extract([ROW_NAMES.index(r) for r in names], list(range(M.cols)))


def _derived(what, closed, chain, frame, point, link, task, form, progress):
    """One derivative of the Jacobian in the form asked, from the chain's store (made once).

    ``form`` as for :func:`symkin.kinematics.jacobian.jacobian`: the program
    form is the last frame's origin, all six rows
    (:mod:`symkin.kinematics.derivative_programs`).
    """
    plain = point is None and link is None and task is None
    if resolve_form(chain, form, program_allowed=plain) == "program":
        if not plain:
            raise InputError("the program form is for the last frame's origin, all six rows: "
                             "point, link and task need form='closed'")
        make = getattr(derivative_programs, f"{what}_program")
        k = chain.check_index(frame)
        return store_of(chain).get((what, "program", k), lambda: make(chain, k, progress))
    key = result_key(what, chain.check_index(frame), None if point is None else as_vector3(point, "point"),
                     None if link is None else chain.check_index(link, "link"),
                     task if task is None or isinstance(task, str) else tuple(task))
    return store_of(chain).get(key, lambda: closed(chain, frame, point, link, task))


def _prepare(chain, frame, point, link, task):
    k = chain.check_index(frame)
    N = chain.n_frames if link is None else chain.check_index(link, "link")
    names = ROW_NAMES if task is None else task_rows(task)
    return k, N, names


def hessian(chain, frame: int = 0, point=None, link: int | None = None, task=None, form: str = "closed",
            progress=None) -> Hessian:
    r"""The kinematic Hessian ``∂J/∂q`` of :func:`symkin.kinematics.jacobian.jacobian` (same arguments).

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
    >>> from symkin.kinematics.jacobian_derivatives import hessian
    >>> arm = robots.puma560()
    >>> H = hessian(arm)
    >>> q = arm.coordinates
    >>> J = arm.jacobian()
    >>> sp.simplify(H[1, 0, 2] - J[0, 2].diff(q[1]))   # one entry against brute force
    0
    """
    return _derived("hessian", _hessian_closed, chain, frame, point, link, task, form, progress)


def _hessian_closed(chain, frame, point, link, task) -> Hessian:
    k, N, names = _prepare(chain, frame, point, link, task)
    J0, Jv, w = _base(chain, k, point, link)
    out = [simplify_with(chain.simplifier, sp.ImmutableMatrix(_rows(names, Hj)), None)
           for Hj in _hessian_k(chain, k, J0, Jv, w)]
    arr = sp.ImmutableDenseNDimArray([M.tolist() for M in out], (len(out), len(names), J0.cols)) if out \
        else sp.ImmutableDenseNDimArray([], (0, len(names), 0))
    return Hessian.make(arr, coordinates=chain.coordinates, frame=k, link=N, point=J0.point, chain=chain,
                           row_names=names)


def jacobian_dot(chain, frame: int = 0, point=None, link: int | None = None, task=None, form: str = "closed",
                 progress=None) -> JacobianDot:
    r"""``J̇``: the time derivative of :func:`symkin.kinematics.jacobian.jacobian` (same arguments and rows).

    Built from the Jacobian's columns (``O(n)`` cross products, see the
    module docstring); in frame {k} it is the derivative of the matrix
    ``{}^{k}J`` itself, ``diag(Rᵀ, Rᵀ)({}^{0}J̇ - diag([ω_k], [ω_k]) {}^{0}J)``.

    Raises
    ------
    FrameIndexError, ShapeError, ValueError
        As :func:`symkin.kinematics.jacobian.jacobian`.

    References
    ----------
    Ghosal, lecture 19, eqs. 13–18 differentiated.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.kinematics.jacobian_derivatives import jacobian_dot
    >>> jacobian_dot(robots.planar_2r(), task="planar")[2, :]    # ω_z = θ̇_1 + θ̇_2 has constant coefficients
    Matrix([[0, 0]])
    """
    return _derived("jacobian_dot", _jdot_closed, chain, frame, point, link, task, form, progress)


def _jdot_closed(chain, frame, point, link, task) -> JacobianDot:
    k, N, names = _prepare(chain, frame, point, link, task)
    J0, Jv, w = _base(chain, k, point, link)
    M = _jdot_k(chain, k, J0, Jv, w)
    M = simplify_with(chain.simplifier, sp.ImmutableMatrix(_rows(names, sp.Matrix(M))), "terms")
    return JacobianDot.make(M, coordinates=chain.coordinates, frame=k, link=N, point=J0.point, chain=chain,
                               row_names=names)


def jacobian_dot_rates(chain, frame: int = 0, point=None, link: int | None = None, task=None, form: str = "closed",
                       progress=None) -> JacobianDotRates:
    r"""``J̇ q̇``: the acceleration of the point with ``q̈ = 0`` (the velocity-product term).

    ``[V̇; ω̇] = J q̈ + J̇ q̇`` in {0} (tested against the outward acceleration
    propagation, :mod:`symkin.kinematics.accelerations`, and against Pinocchio). The
    product is formed from :func:`jacobian_dot`'s columns, which is faster
    than rotating the propagated accelerations of a 7-axis arm into {0}
    (0.6 s against 23 s for the Panda). In frame {k} this is ``{}^{k}J̇ q̇``
    (the derivative of the matrix ``{}^{k}J``).

    References
    ----------
    Ghosal, lecture 19, eqs. 13–16 differentiated; Craig, eqs. 6.32–6.35.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.kinematics.jacobian_derivatives import jacobian_dot_rates
    >>> jacobian_dot_rates(robots.planar_2r(), task="planar")[2]
    0
    """
    return _derived("jacobian_dot_rates", _jdot_rates_closed, chain, frame, point, link, task, form, progress)


def _jdot_rates_closed(chain, frame, point, link, task) -> JacobianDotRates:
    k, N, names = _prepare(chain, frame, point, link, task)
    Jd = jacobian_dot(chain, frame, point, link)
    M0 = Jd.matrix * sp.Matrix([q.rate for q in chain.coordinates])
    p = Jd.point
    M = simplify_with(chain.simplifier, sp.ImmutableMatrix(_rows(names, sp.Matrix(M0))), "terms")
    return JacobianDotRates.make(M, coordinates=chain.coordinates, frame=k, link=N, point=sp.ImmutableMatrix(p),
                                    chain=chain, row_names=names)

public(JacobianDot, JacobianDotRates, Hessian, jacobian_dot, jacobian_dot_rates, hessian)  # symkin.JacobianDot …: reprs and pickles name no internal module
