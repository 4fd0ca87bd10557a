r"""Program forms one derivative up: ``J̇``, ``J̇ q̇`` and the Hessian of long chains.

The same structure as the closed forms of :mod:`symkin.kinematics.jacobian_derivatives`, on the
named columns of the Jacobian's program (:func:`symkin.kinematics.program_builders.jacobian_program`):
with ``W_i = Σ_{j ≤ i} z_j q̇_j`` (named ``omega_i``, the angular velocity
of the link after joint ``i``) and ``S_i = Σ_{j > i} J_{v,j} q̇_j`` (named
``nu_i``, the velocity the later joints give the tip), both summed as
running sums,

* ``J̇_i = [W_i × J_{v,i} + z_i × S_i; W_i × z_i]`` for a rotary joint,
* ``J̇_i = [W_i × z_i; 0]`` for a prismatic one,

about 50 operations a column, so ``J̇`` stays linear in the number of axes.
The Hessian ``∂J_i/∂q_j`` is one cross product of named columns per entry
pair (``n²``, as it has ``n²`` blocks).

References
----------
Ghosal, lecture 19, eqs. 13-18 differentiated; Haviland and Corke (2023).

Examples
--------
>>> from symkin import robots
>>> from symkin.kinematics.derivative_programs import jacobian_dot_program
>>> from symkin.core.simplification import trig_equal
>>> arm = robots.puma560()
>>> trig_equal(jacobian_dot_program(arm).expand(), arm.jacobian_dot(form="closed"))
True
"""

from __future__ import annotations

from collections.abc import Callable

import sympy as sp

from ..core.program import Program
from ..core.coordinates import time_derivative
from .program_propagation import columns, axis_map, combine

__all__ = ["jacobian_dot_program", "jacobian_dot_rates_program", "hessian_program"]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _named_columns(chain, progress, max_ops):
    """The walk and each moving joint's unit-rate ``J_v`` and angular part ``w`` as named 3-vectors.

    ``w`` is the axis for a joint that turns and zero for one that slides
    (the angular part of the joint's unit twist), so the formulas below
    need no branch on the joint's type.

    One entry per moving joint (an axis of the walk, mimic joints
    included), not per coordinate: the derivatives are formed in the
    joints' own values ``θ`` and mapped to the coordinates with ``E``
    (:func:`symkin.kinematics.program_propagation.axis_map`) at the end.
    """
    w, cols = columns(chain, progress, max_ops)
    b = w.b
    Jv, z = [], []
    for i, col in enumerate(cols):
        v = [b.name(sp.expand(col[k]), f"jv_{i + 1}_{'xyz'[k]}") for k in range(3)]
        Jv.append(v)
        z.append(list(col[3:]))
    return w, Jv, z


def _turns(z) -> bool:
    return any(e != 0 for e in z)


def _jacobian(Jv, z):
    """The 6 × n Jacobian in {0} from the named columns ``[J_v; w]``."""
    n = len(Jv)
    if not n:
        return sp.zeros(6, 0)
    return sp.Matrix(6, n, lambda r, c: (Jv[c] + z[c])[r])


def _matrix(cols, rows=6):
    return sp.Matrix(rows, len(cols), lambda r, c: cols[c][r]) if cols else sp.zeros(rows, 0)


def _in_coordinates(E, M):
    """``M E`` for a matrix with one column per axis (sparse in ``E``)."""
    return _matrix(combine(E, [list(M[:, a]) for a in range(M.cols)]), M.rows)


def _in_frame(w, chain, frame, M, J, omega):
    """``diag(Rᵀ, Rᵀ)(M - diag([ω], [ω]) J)``: the derivative of ``{}^{k}J`` from the {0} quantities."""
    if not frame:
        return M
    k = chain.check_index(frame)
    Rt = w.rotation(k).T
    if J is not None:
        Om = sp.Matrix([[0, -omega[2], omega[1]], [omega[2], 0, -omega[0]], [-omega[1], omega[0], 0]])
        M = sp.Matrix.vstack(M[:3, :] - Om * J[:3, :], M[3:, :] - Om * J[3:, :])
    return sp.Matrix.vstack((Rt * M[:3, :]).applyfunc(sp.expand), (Rt * M[3:, :]).applyfunc(sp.expand))


def _jdot(chain, progress, max_ops):
    """``(walk, J̇, J, W)`` in {0} per coordinate; ``W[a]`` the angular velocity after axis ``a``."""
    w, Jv, z = _named_columns(chain, progress, max_ops)
    b, n = w.b, len(Jv)
    qd = [ax.coefficient * ax.driver.rate for ax in w.axes]  # θ̇_a = (∂θ_a/∂q) q̇
    W, Ws = [0, 0, 0], []
    for i in range(n):
        if _turns(z[i]):
            W = [b.name(sp.expand(W[k] + z[i][k] * qd[i]), f"omega_{i + 1}_{'xyz'[k]}") for k in range(3)]
        Ws.append(W)
    S, Ss = [0, 0, 0], [None] * n
    for i in range(n - 1, -1, -1):
        Ss[i] = S
        S = [b.name(sp.expand(S[k] + Jv[i][k] * qd[i]), f"nu_{i + 1}_{'xyz'[k]}") for k in range(3)]
    cols = []
    for i in range(n):
        if _turns(z[i]):
            top = [x + y for x, y in zip(_cross(Ws[i], Jv[i]), _cross(z[i], Ss[i]))]
            cols.append(top + _cross(Ws[i], z[i]))
        else:
            cols.append(_cross(Ws[i], Jv[i]) + [0, 0, 0])
    E = axis_map(chain, w.axes)
    Jt = _jacobian(Jv, z)
    Jd = _in_coordinates(E, _matrix(cols))
    Ed = E.applyfunc(time_derivative)  # zero for joints θ = c q + o
    if any(e != 0 for e in Ed):
        Jd = (Jd + Jt * Ed).applyfunc(sp.expand)
    return w, Jd, _in_coordinates(E, Jt), Ws


def _frame_omega(w, Ws, frame):
    """``ω_k`` in {0}: the running sum ``W`` at the last moving joint before frame {k}."""
    last = [a for a, ax in enumerate(w.axes) if ax.frame <= frame]
    return Ws[last[-1]] if last else [0, 0, 0]


def jacobian_dot_program(chain, frame: int = 0, progress: Callable | None = None,
                         max_ops: int | None = None) -> Program:
    r"""``J̇`` of frame {N}'s origin, described in ``frame``, as a program (inputs ``q`` and ``q̇``).

    Examples
    --------
    >>> from symkin.robots.random_chains import random_dh_chain
    >>> from symkin.kinematics.derivative_programs import jacobian_dot_program
    >>> p = jacobian_dot_program(random_dh_chain(20, seed=1))
    >>> p.shape, p.count_ops() < 60 * 20
    ((6, 20), True)
    """
    k = chain.check_index(frame)
    w, Jd, J, Ws = _jdot(chain, progress, max_ops)
    Jd = _in_frame(w, chain, k, Jd, J, _frame_omega(w, Ws, k))
    return Program(w.b.assignments, Jd, tuple(chain.coordinates) + tuple(chain.rates), "jacobian_dot", k,
                   chain.name,
                   parameters=chain.parameters)


def jacobian_dot_rates_program(chain, frame: int = 0, progress: Callable | None = None,
                               max_ops: int | None = None) -> Program:
    r"""``J̇ q̇`` of frame {N}'s origin, described in ``frame``, as a program.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.kinematics.derivative_programs import jacobian_dot_rates_program
    >>> from symkin.core.simplification import trig_equal
    >>> arm = robots.ur5()
    >>> trig_equal(jacobian_dot_rates_program(arm).expand(), arm.jacobian_dot_rates(form="closed"))
    True
    """
    k = chain.check_index(frame)
    w, Jd, J, Ws = _jdot(chain, progress, max_ops)
    qd = sp.Matrix(chain.rates)
    out = _in_frame(w, chain, k, Jd * qd, J * qd, _frame_omega(w, Ws, k))
    return Program(w.b.assignments, out, tuple(chain.coordinates) + tuple(chain.rates), "jacobian_dot_rates", k,
                   chain.name,
                   parameters=chain.parameters)


def hessian_program(chain, frame: int = 0, progress: Callable | None = None,
                    max_ops: int | None = None) -> Program:
    r"""The kinematic Hessian ``∂J/∂q`` (frame {N}'s origin) as a program: ``lambdify`` gives ``(..., n, 6, n)``.

    The outputs hold ``∂J/∂q_1``, …, ``∂J/∂q_n`` stacked (``6n × n``);
    :attr:`Program.array_shape` is ``(n, 6, n)``.

    Examples
    --------
    >>> import numpy as np
    >>> from symkin import robots
    >>> from symkin.kinematics.derivative_programs import hessian_program
    >>> arm = robots.puma560(numeric=True)
    >>> H = hessian_program(arm).lambdify()
    >>> closed = arm.hessian(form="closed").lambdify()
    >>> q = np.linspace(0.1, 0.6, 6)
    >>> H(q).shape, bool(np.allclose(H(q), closed(q)))
    ((6, 6, 6), True)
    """
    k = chain.check_index(frame)
    w, Jv, z = _named_columns(chain, progress, max_ops)
    n = len(Jv)
    E = axis_map(chain, w.axes)
    Jt = _jacobian(Jv, z)
    J = _in_coordinates(E, Jt)
    Ht = []  # ∂J_θ/∂θ_j, one 6 × n block per moving joint
    for j in range(n):
        cols = []
        for i in range(n):
            dv = dw = [0, 0, 0]
            if j <= i:        # joint j turns axis i and the lever: [w_j × J_v,i; w_j × w_i]
                if _turns(z[j]):
                    dv, dw = _cross(z[j], Jv[i]), _cross(z[j], z[i])
            elif _turns(z[i]):  # joint j moves the point only: [w_i × J_v,j; 0]
                dv = _cross(z[i], Jv[j])
            cols.append(dv + dw)
        Ht.append(_matrix(cols))
    blocks = []
    for c, q in enumerate(chain.coordinates):  # ∂J_q/∂q_c = Σ_j E[j, c] (∂J_θ/∂θ_j) E + J_θ ∂E/∂q_c
        Hc = sp.Matrix(6, n, combine(E[:, c], [list(M) for M in Ht])[0])  # the same sparse sum as J_θ E
        Hc = _in_coordinates(E, Hc)
        dE = E.diff(q)
        if any(e != 0 for e in dE):
            Hc = (Hc + Jt * dE).applyfunc(sp.expand)
        # frame {k} turns with the rotary joints at or before it that q_c drives
        turn = [E[j, c] * sp.Matrix(z[j]) for j in range(n) if _turns(z[j]) and w.axes[j].frame <= k
                and E[j, c] != 0]
        omega = list(sum(turn[1:], turn[0]).applyfunc(sp.expand)) if turn else None
        blocks.append(_in_frame(w, chain, k, Hc, J if turn else None, omega))
    m = len(chain.coordinates)
    H = sp.Matrix.vstack(*blocks) if blocks else sp.zeros(0, 0)
    return Program(w.b.assignments, H, chain.coordinates, "hessian", k, chain.name, array_shape=(m, 6, m),
                   parameters=chain.parameters)
