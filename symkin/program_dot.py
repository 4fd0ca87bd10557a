r"""Program forms one derivative up: ``J̇``, ``J̇ q̇`` and the Hessian of long chains.

The same structure as the closed forms of :mod:`symkin.hessian`, on the
named columns of the Jacobian's program (:func:`symkin.program.jacobian_program`):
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
>>> from symkin.program_dot import jacobian_dot_program
>>> from symkin.simplification import trig_equal
>>> arm = robots.puma560()
>>> trig_equal(jacobian_dot_program(arm).expand(), arm.jacobian_dot(form="closed"))
True
"""

from __future__ import annotations

from collections.abc import Callable

import sympy as sp

from .program import Program
from .walk import _columns

__all__ = ["jacobian_dot_program", "jacobian_dot_rates_program", "hessian_program"]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _named_columns(chain, progress, max_ops):
    """The walk, the kinds, and each column's ``J_v`` and axis ``z`` as named 3-vectors."""
    w, cols = _columns(chain, progress, max_ops)
    b = w.b
    kinds = [a[0] for a in w.axes]
    Jv, z = [], []
    for i, col in enumerate(cols):
        v = [b.name(sp.expand(col[k]), f"jv_{i + 1}_{'xyz'[k]}") for k in range(3)]
        Jv.append(v)
        z.append(list(col[3:]) if kinds[i] == "R" else v)
    return w, kinds, Jv, z


def _jacobian(kinds, Jv, z):
    """The 6 × n Jacobian in {0} from the named columns: ``[J_v; z]`` (rotary), ``[z; 0]`` (prismatic)."""
    n = len(kinds)
    if not n:
        return sp.zeros(6, 0)
    return sp.Matrix(6, n, lambda r, c: (Jv[c] + (z[c] if kinds[c] == "R" else [0, 0, 0]))[r])


def _in_frame(w, chain, frame, M, J, omega):
    """``diag(Rᵀ, Rᵀ)(M - diag([ω], [ω]) J)``: the derivative of ``{}^{k}J`` from the {0} quantities."""
    if not frame:
        return M
    k = chain._check_index(frame)
    Rt = w.rotation(k).T
    if J is not None:
        Om = sp.Matrix([[0, -omega[2], omega[1]], [omega[2], 0, -omega[0]], [-omega[1], omega[0], 0]])
        M = sp.Matrix.vstack(M[:3, :] - Om * J[:3, :], M[3:, :] - Om * J[3:, :])
    return sp.Matrix.vstack((Rt * M[:3, :]).applyfunc(sp.expand), (Rt * M[3:, :]).applyfunc(sp.expand))


def _jdot(chain, progress, max_ops):
    w, kinds, Jv, z = _named_columns(chain, progress, max_ops)
    b, n = w.b, len(kinds)
    qd = [q.rate for q in chain.coordinates]
    W, Ws = [0, 0, 0], []
    for i in range(n):
        if kinds[i] == "R":
            W = [b.name(sp.expand(W[k] + z[i][k] * qd[i]), f"omega_{i + 1}_{'xyz'[k]}") for k in range(3)]
        Ws.append(W)
    S, Ss = [0, 0, 0], [None] * n
    for i in range(n - 1, -1, -1):
        Ss[i] = S
        S = [b.name(sp.expand(S[k] + Jv[i][k] * qd[i]), f"nu_{i + 1}_{'xyz'[k]}") for k in range(3)]
    cols = []
    for i in range(n):
        if kinds[i] == "R":
            top = [x + y for x, y in zip(_cross(Ws[i], Jv[i]), _cross(z[i], Ss[i]))]
            cols.append(top + _cross(Ws[i], z[i]))
        else:
            cols.append(_cross(Ws[i], z[i]) + [0, 0, 0])
    Jd = sp.Matrix(6, n, lambda r, c: cols[c][r]) if n else sp.zeros(6, 0)
    J = _jacobian(kinds, Jv, z)
    return w, Jd, J, Ws, kinds


def _frame_omega(chain, Ws, kinds, frame):
    """``ω_k`` in {0}: the running sum ``W`` at the last rotary joint before frame {k}."""
    last = [i for i, q in enumerate(chain.coordinates) if chain.joint_frame(q) <= frame]
    return Ws[last[-1]] if last else [0, 0, 0]


def jacobian_dot_program(chain, frame: int = 0, progress: Callable | None = None,
                         max_ops: int | None = None) -> Program:
    r"""``J̇`` of frame {N}'s origin, described in ``frame``, as a program (inputs ``q`` and ``q̇``).

    Examples
    --------
    >>> from symkin.random_chains import random_dh_chain
    >>> from symkin.program_dot import jacobian_dot_program
    >>> p = jacobian_dot_program(random_dh_chain(20, seed=1))
    >>> p.shape, p.count_ops() < 60 * 20
    ((6, 20), True)
    """
    w, Jd, J, Ws, kinds = _jdot(chain, progress, max_ops)
    k = chain._check_index(frame)
    Jd = _in_frame(w, chain, k, Jd, J, _frame_omega(chain, Ws, kinds, k))
    return Program(w.b.assignments, Jd, tuple(chain.coordinates) + tuple(chain.rates), "jacobian_dot", k,
                   chain.name)


def jacobian_dot_rates_program(chain, frame: int = 0, progress: Callable | None = None,
                               max_ops: int | None = None) -> Program:
    r"""``J̇ q̇`` of frame {N}'s origin, described in ``frame``, as a program.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.program_dot import jacobian_dot_rates_program
    >>> from symkin.simplification import trig_equal
    >>> arm = robots.ur5()
    >>> trig_equal(jacobian_dot_rates_program(arm).expand(), arm.jacobian_dot_rates(form="closed"))
    True
    """
    w, Jd, J, Ws, kinds = _jdot(chain, progress, max_ops)
    k = chain._check_index(frame)
    qd = sp.Matrix(chain.rates)
    out = _in_frame(w, chain, k, Jd * qd, J * qd, _frame_omega(chain, Ws, kinds, k))
    return Program(w.b.assignments, out, tuple(chain.coordinates) + tuple(chain.rates), "jacobian_dot_rates", k,
                   chain.name)


def hessian_program(chain, frame: int = 0, progress: Callable | None = None,
                    max_ops: int | None = None) -> Program:
    r"""The kinematic Hessian ``∂J/∂q`` (frame {N}'s origin) as a program: ``lambdify`` gives ``(..., n, 6, n)``.

    The outputs hold ``∂J/∂q_1``, …, ``∂J/∂q_n`` stacked (``6n × n``);
    :attr:`Program.array_shape` is ``(n, 6, n)``.

    Examples
    --------
    >>> import numpy as np
    >>> from symkin import robots
    >>> from symkin.program_dot import hessian_program
    >>> arm = robots.puma560(numeric=True)
    >>> H = hessian_program(arm).lambdify()
    >>> closed = arm.hessian(form="closed").lambdify()
    >>> q = np.linspace(0.1, 0.6, 6)
    >>> H(q).shape, bool(np.allclose(H(q), closed(q)))
    ((6, 6, 6), True)
    """
    w, kinds, Jv, z = _named_columns(chain, progress, max_ops)
    n = len(kinds)
    k = chain._check_index(frame)
    J = _jacobian(kinds, Jv, z)
    blocks = []
    for j in range(n):
        cols = []
        for i in range(n):
            dv = dw = [0, 0, 0]
            if kinds[i] == "R":
                if j <= i and kinds[j] == "R":
                    dv, dw = _cross(z[j], Jv[i]), _cross(z[j], z[i])
                elif j > i:
                    dv = _cross(z[i], Jv[j])
            elif j < i and kinds[j] == "R":
                dv = _cross(z[j], z[i])
            cols.append(dv + dw)
        Hj = sp.Matrix(6, n, lambda r, c: cols[c][r])
        moves = kinds[j] == "R" and chain.joint_frame(chain.coordinates[j]) <= k
        blocks.append(_in_frame(w, chain, k, Hj, J if moves else None, z[j] if moves else None))
    H = sp.Matrix.vstack(*blocks) if blocks else sp.zeros(0, 0)
    return Program(w.b.assignments, H, chain.coordinates, "hessian", k, chain.name, array_shape=(n, 6, n))
