r"""Program builders: forward kinematics, Jacobian, twist, statics and link velocities as :class:`symkin.Program` values.

Each walks the chain once (:mod:`symkin.kinematics.program_propagation`)
and names what it computes, link by link; the form itself, with a worked
planar-2R example, is described in :mod:`symkin.core.program`.

References
----------
Ghosal, lecture 19, eqs. 13-16 (the propagation); Khalil and Kleinfinger,
"Minimum operations and minimum parameters of the dynamic models of tree
structure robots" (customised symbolic models).
"""

from __future__ import annotations

from collections.abc import Callable

import sympy as sp

from ..core.program import Program
from ..errors import InputError
from .program_propagation import Builder, Walk, columns, coordinate_columns, fold, trig_names

__all__ = ["fk_program", "jacobian_program", "twist_program", "statics_program", "velocities_program",
           "wrench_symbols"]


def fk_program(chain, frame: int = 0, progress: Callable | None = None) -> Program:
    r"""``{}^{0}_{N}T`` (or described in ``frame``) as a program.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.kinematics.program_builders import fk_program
    >>> from symkin.core.simplification import trig_equal
    >>> arm = robots.puma560()
    >>> trig_equal(fk_program(arm).expand(), arm.transform(arm.n_frames))
    True
    """
    frame = chain.check_index(frame)   # an index or a link name
    w = Walk(chain, progress)
    N = len(chain.steps)
    R, p = w.rotation(N), w.point(N)
    if frame:
        j = chain.check_index(frame)
        Rj, pj = w.rotation(j), w.point(j)
        R, p = Rj.T * R, Rj.T * (p - pj)
        R = R.applyfunc(sp.expand)
        p = p.applyfunc(sp.expand)
    T = sp.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return Program(w.b.assignments, T, chain.coordinates, "fk", frame, chain.name,
                   parameters=chain.parameters)


def jacobian_program(chain, frame: int = 0, progress: Callable | None = None,
                     max_ops: int | None = None) -> Program:
    r"""The geometric Jacobian ``[V; ω]`` of frame {N}'s origin, described in ``frame``, as a program.

    Column ``i``: ``z_i × ({}^{0}\mathbf{O}_N - o_i)`` over ``z_i`` for a
    rotary joint, ``z_i`` over 0 for a prismatic one (``z_i`` the joint axis
    in {0}, ``o_i`` a point on it). The vector ``ρ_i`` from the axis to the
    tip is built from the tip backwards in the axes of the named rotation
    ``B`` of the joint's group of parallel axes (see :class:`symkin.kinematics.program_propagation.Walk`), where
    the offsets are plain sums of lengths: ``ρ_i = (u_j - u_i) + ρ_j`` from
    the next axis ``j`` in the group, one sparse rotation step between
    groups; the column is ``B (ẑ_B × ρ_i)`` and no offset is rotated into
    {0} -- the customised symbolic model's way (Khalil and Kleinfinger).

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.kinematics.program_builders import jacobian_program
    >>> p = jacobian_program(robots.planar_3r())
    >>> p.assignments[-2:]              # ρ_1 in the base axes, from ρ_2
    ((rho_1_x, c_1*l_1 + rho_2_x), (rho_1_y, l_1*s_1 + rho_2_y))

    Parameters
    ----------
    chain : SerialChain
    frame : int
        The frame of description (0: the base).
    progress : callable, optional
        ``progress(i, n)`` as the links are passed.
    max_ops : int, optional
        Stop with a ``ValueError`` past this many operations.

    References
    ----------
    Ghosal, lecture 19, eqs. 13-18 (the columns are the rates' contributions).
    """
    frame = chain.check_index(frame)   # an index or a link name
    w, cols = columns(chain, progress, max_ops)
    cols = coordinate_columns(chain, w, cols)
    J = sp.Matrix(6, len(cols), lambda r, c: cols[c][r]) if cols else sp.zeros(6, 0)
    if frame:
        Rj = w.rotation(chain.check_index(frame)).T
        J = sp.Matrix.vstack((Rj * J[:3, :]).applyfunc(sp.expand), (Rj * J[3:, :]).applyfunc(sp.expand))
    return Program(w.b.assignments, J, chain.coordinates, "jacobian", frame, chain.name,
                   parameters=chain.parameters)


def twist_program(chain, frame: int = 0, progress: Callable | None = None) -> Program:
    r"""The last frame's twist ``[V; ω] = J q̇`` (eqs. 13-18 summed up), described in ``frame``, as a program.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.kinematics.program_builders import twist_program
    >>> from symkin.core.simplification import trig_equal
    >>> arm = robots.planar_3r()
    >>> trig_equal(twist_program(arm).expand(), arm.link_velocities().base()[4].twist)
    True
    """
    frame = chain.check_index(frame)   # an index or a link name
    J = jacobian_program(chain, frame, progress)
    rates = sp.Matrix([q.rate for q in chain.coordinates])
    return Program(J.assignments, J.outputs * rates, tuple(chain.coordinates) + tuple(rates), "twist", frame,
                   chain.name,
                   parameters=chain.parameters)


def wrench_symbols(chain, F) -> tuple:
    """The wrench's own symbols in ``[f; n]``, in order of appearance: neither coordinates nor chain parameters.

    They are the second argument group of a statics result's ``lambdify``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import robots
    >>> from symkin.kinematics.program_builders import wrench_symbols
    >>> f_y, f_x, n_z = sp.symbols("f_y f_x n_z")
    >>> wrench_symbols(robots.planar_2r(), sp.Matrix([f_y, f_x, sp.Symbol("l_1"), 0, 0, n_z]))
    (f_y, f_x, n_z)
    """
    pnames = {str(k) for k in chain.parameters}
    wrench = []
    for e in F:
        for x in sorted(sp.sympify(e).free_symbols, key=sp.default_sort_key):
            if x not in wrench and x not in chain.coordinates and str(x) not in pnames:
                wrench.append(x)
    return tuple(wrench)


def statics_program(chain, force, moment, frame: int = 0, progress: Callable | None = None) -> Program:
    r"""Joint torques and forces ``τ = [J]^T [f; n]`` for a wrench at the last frame's origin, as a program.

    ``force`` and ``moment`` are 3-vectors described in ``frame``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import robots
    >>> from symkin.kinematics.program_builders import statics_program
    >>> from symkin.core.simplification import trig_equal
    >>> f, n = sp.Matrix(sp.symbols("f_x f_y f_z")), sp.Matrix(sp.symbols("n_x n_y n_z"))
    >>> arm = robots.scara()
    >>> trig_equal(statics_program(arm, f, n).expand(), arm.joint_forces(f, n, frame=0))
    True
    """
    J = jacobian_program(chain, frame, progress)
    F = sp.Matrix.vstack(sp.Matrix(force), sp.Matrix(moment))
    if F.shape != (6, 1):
        raise InputError(f"force and moment must be 3-vectors, got shapes {sp.Matrix(force).shape} and "
                         f"{sp.Matrix(moment).shape}")
    wrench = wrench_symbols(chain, F)
    return Program(J.assignments, J.outputs.T * F, tuple(chain.coordinates) + wrench, "statics", frame,
                   chain.name, parameters=chain.parameters, arg_groups=(chain.coordinates, wrench))


def velocities_program(chain, progress: Callable | None = None, max_ops: int | None = None) -> Program:
    r"""Every link's velocities in its own frame (eqs. 13-16) as a program: column i is ``[{}^{i}V_i; {}^{i}ω_i]``.

    The lecture's outward propagation, one link at a time, with each
    link's ``ω`` and ``V`` components named (``w_3_x``, ``v_3_x``) and the
    next link's written in terms of them -- the same recursion as
    :meth:`SerialChain.link_velocities`, without expanding or simplifying,
    so it stays linear in the number of axes.

    Parameters
    ----------
    chain : SerialChain
        R, P and fixed joints.
    progress : callable, optional
        ``progress(i, n)`` as the links are passed.
    max_ops : int, optional
        Stop with a ``ValueError`` past this many operations.

    Returns
    -------
    Program
        ``6 × N`` outputs (frames 1 … N), inputs the coordinates and rates.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.kinematics.program_builders import velocities_program
    >>> arm = robots.planar_3r()
    >>> p = velocities_program(arm)
    >>> p.shape, p.kind                  # frames 1-3 and the tool frame {4}
    ((6, 4), 'velocities')
    >>> from symkin.core.simplification import trig_equal
    >>> vel = arm.link_velocities()
    >>> all(trig_equal(p.expand()[:, i - 1], vel[i].twist) for i in range(1, 5))
    True

    References
    ----------
    Ghosal, lecture 19, eqs. 13-16.
    """
    b = Builder(set().union(*[l.transform().free_symbols for l in chain.steps], chain.rates)
                 if chain.steps else set())
    trig = {}
    w, v = sp.zeros(3, 1), sp.zeros(3, 1)
    cols = []
    n = len(chain.steps)

    def step(R, t, w, v):  # a rigid step: V' = R^T (V + ω × t), ω' = R^T ω
        R, t = R.applyfunc(lambda e: trig_names(b, fold(e), trig)), t.applyfunc(fold)
        if any(e != 0 for e in t):
            v = v + w.cross(t)
        return (R.T * w).applyfunc(sp.expand), (R.T * v).applyfunc(sp.expand)

    for i, link in enumerate(chain.steps, start=1):
        if progress is not None:
            progress(i - 1, n)
        w, v = step(link.pre[:3, :3], link.pre[:3, 3], w, v)
        M = link.joint.motion()
        w, v = step(M[:3, :3], M[:3, 3], w, v)
        dw, dv = link.joint.rates()
        w, v = w + dw, v + dv
        w, v = step(link.post[:3, :3], link.post[:3, 3], w, v)
        w = sp.Matrix([b.name(w[k], f"w_{i}_{'xyz'[k]}") for k in range(3)])
        v = sp.Matrix([b.name(v[k], f"v_{i}_{'xyz'[k]}") for k in range(3)])
        cols.append(list(v) + list(w))
        if max_ops is not None and sum(sp.count_ops(e) for _, e in b.assignments) > max_ops:
            raise InputError(f"{chain.name}: the program passes max_ops={max_ops} operations at link {i}")
    if progress is not None:
        progress(n, n)
    V = sp.Matrix(6, n, lambda r, c: cols[c][r]) if cols else sp.zeros(6, 0)
    return Program(b.assignments, V, tuple(chain.coordinates) + tuple(chain.rates), "velocities", None, chain.name,
                   parameters=chain.parameters)
