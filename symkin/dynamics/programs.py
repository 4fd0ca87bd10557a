r"""The program form of the dynamics: a customised Newton–Euler model of named intermediates.

What SYMORO writes for a robot's inverse dynamics (Khalil and Kleinfinger):
the recursive Newton–Euler algorithm run once, symbolically, with every
non-trivial component it makes named, the sine and cosine of each joint
named ``c_i``, ``s_i`` and every product with 0 or ±1 folded away, so that
the number of operations grows linearly with the number of axes. Per joint
frame ``j`` (``{}^{j-1}T_j = (R, P)``, ``ẑ`` the joint axis in {j}):

    ω_j = Rᵀω_{j-1} + θ̇ ẑ,       ω̇_j = Rᵀω̇_{j-1} + θ̈ ẑ + θ̇ (Rᵀω_{j-1}) × ẑ,
    U_j = [ω̇_j]× + [ω_j]×[ω_j]×,  a_j = Rᵀ(a_{j-1} + U_{j-1} P) (+ θ̈ ẑ + 2θ̇ ω_j × ẑ if it slides),
    F_j = m a_j + U_j h,         N_j = J ω̇_j + ω_j × (J ω_j) + h × a_j,

then inwards ``f_j = F_j + R f_{j+1}``, ``n_j = N_j + R n_{j+1} + P × R f_{j+1}``
and ``τ_j = ẑᵀ n_j`` (or ``ẑᵀ f_j``), gravity entering as ``a_0 = −g``.
Only the entries of ``U`` that are used are named (the program keeps only
what its outputs need). ``J ω̇ + ω × (J ω)`` is written with ``U``'s
entries (``XX ω̇_x − XY U_31 + XZ U_21 + YZ (U_22 − U_33) + (ZZ − YY) ω_y ω_z``
and cyclically): 33 operations for a general body where ``J ω`` first
takes 42. Fixed frames are lumped into the moving frame they ride on
(:meth:`symkin.model.inertia.Body.moved` and ``+``), so they cost nothing;
a joint ``θ = c q + o`` (mimic, DH ``θ = −q``) adds ``c`` times its effort
to its coordinate (``θ̇ = c q̇``).

The same recursion at ``q̈ = 0`` gives ``h(q, q̇) = C q̇ + g``. ``M(q)`` is
built by composite bodies instead (Walker and Orin's method 3, the
composite-rigid-body algorithm), which is cheaper than running the
recursion with ``q̈ = e_k`` per column: the composite ``C_j`` of links
``j … N`` about ``O_j`` (``C_j = B_j + C_{j+1}`` moved into {j}, named
entries), then per column the wrench ``C_j`` needs for ``θ̈_j = 1``
carried inwards (rows ``≤ j`` of column ``j``; the rest by symmetry).
``g(q)`` likewise carries only the composite mass and first moment
inwards (at rest every link's inertial force is its mass times the base's
upward acceleration ``−g``).

The closed forms of :mod:`symkin.dynamics.equations` come from the lead
recursion :func:`symkin.dynamics.recursion.newton_euler`; this module's
own pass is the same algorithm arranged for few operations, and the tests
check one against the other.

References
----------
W. Khalil and J.-F. Kleinfinger, "Minimum operations and minimum parameters
of the dynamic models of tree structure robots", IEEE J. Robotics and
Automation 3(6), 1987; W. Khalil and E. Dombre, *Modeling, Identification
and Control of Robots*, §9.5 (the customised Newton–Euler model);
M. W. Walker and D. E. Orin, "Efficient dynamic computer simulation of
robotic mechanisms" (1982); Ghosal, lecture 19, eqs. 13–16.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import sympy as sp

from ..core.program import Program
from ..errors import InputError
from ..kinematics.program_propagation import Builder, fold, trig_names
from .recursion import joint_rates, require_inertia

__all__ = ["inverse_dynamics_program", "mass_matrix_program", "gravity_program", "nonlinear_effects_program"]

_Z3 = (sp.S.Zero,) * 3


class _Frame(NamedTuple):
    """A joint frame: its transform from the previous one, its joint and the bodies lumped on it."""

    R: sp.Matrix      # {}^{j-1}_{j}R, c_j and s_j named
    P: tuple          # {}^{j-1}O_j (the joint's displacement in it if it slides)
    joint: object
    u: tuple          # the joint axis in {j}
    body: object      # a Body (about {j}'s origin) or None


def _frames(chain, b, trig, bodies):
    """The chain as joint frames, fixed frames lumped into the moving frame before them."""
    frames = []
    K = sp.eye(4)       # from the last joint frame to the current frame
    for i, step in enumerate(chain.steps):
        K = K * step.pre
        j = step.joint
        if j.moves is not None:
            T = (K * j.motion()).applyfunc(lambda e: sp.expand(trig_names(b, fold(e), trig)))
            frames.append(_Frame(T[:3, :3], tuple(T[:3, 3]), j, tuple(sp.sympify(x) for x in j.axis), None))
            K = sp.eye(4)
        K = (K * step.post).applyfunc(lambda e: sp.expand(fold(e)))
        body = bodies[i]
        if frames and body is not None and not body.is_massless:
            body = body.moved(K[:3, :3], K[:3, 3]) if K != sp.eye(4) else body
            f = frames[-1]
            frames[-1] = f._replace(body=body if f.body is None else f.body + body)
    return frames


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _rt(R, v):
    """``Rᵀ v`` with zero products skipped."""
    return tuple(sum((R[k, r] * v[k] for k in range(3) if R[k, r] != 0 and v[k] != 0), sp.S.Zero) for r in range(3))


def _r(R, v):
    return tuple(sum((R[r, k] * v[k] for k in range(3) if R[r, k] != 0 and v[k] != 0), sp.S.Zero) for r in range(3))


def _add(*vs):
    return tuple(sum((v[k] for v in vs), sp.S.Zero) for k in range(3))


def _scale(c, v):
    return tuple(c * e for e in v)


class _Namer:
    """Names vectors' components (``w_3_x``) through one :class:`Builder`."""

    def __init__(self, chain):
        # every symbol the program reads (the bodies', drives' and gravity's too, and the published parameters'
        # names): an intermediate named like one of them would be that symbol
        taken = set().union(*[s.transform().free_symbols for s in chain.steps], chain.rates,
                            [q.rate.rate for q in chain.coordinates], chain.inertia_symbols(),
                            {sp.Symbol(str(k)) for k in chain.parameters})
        self.b = Builder(taken)
        self.trig = {}

    def vec(self, v, hint):
        return tuple(self.one(e, f"{hint}_{'xyz'[k]}") for k, e in enumerate(v))

    def one(self, e, hint):
        """``e`` named, or ``-e`` if that is cheaper (``-u`` then costs nothing inside the sums it enters)."""
        e = sp.expand(e)
        if _cheaper_negated(e):
            return -self.b.name(-e, hint)
        return self.b.name(e, hint)


def _cheaper_negated(e) -> bool:
    """Whether ``-e`` is written with fewer operations than ``e`` (as ``sympy.count_ops`` counts them): a
    negative product, or a sum of negative terms only (``-x - y`` costs a minus more than ``x + y``; any other
    sum costs the same either way). Structural: counting both would take a third of the derivation's time."""
    if e.is_Mul:
        return _negative(e)
    if e.is_Add:
        return all(_negative(t) for t in e.args)
    return False


def _negative(t) -> bool:
    """A negative number, or a product with a negative numeric coefficient."""
    c = t.args[0] if t.is_Mul else t
    return bool(c.is_Number and c.is_extended_negative)


def _U(nm, w, wd, j):
    """``[ω̇]× + [ω]×[ω]×`` (3 × 3), each entry named when it is not trivial, and the products ``ω_a ω_b``.

    Returns ``(U, products)``, ``products[a, b]`` (``a < b``) the named ``ω_a ω_b``.
    """
    wx, wy, wz = w
    dx, dy, dz = wd
    sq = [nm.one(e * e, f"w{j}{'xyz'[k]}2") if e != 0 else 0 for k, e in enumerate(w)]
    pr = {(0, 1): wx * wy, (0, 2): wx * wz, (1, 2): wy * wz}
    pr = {k: nm.one(e, f"w{j}{'xyz'[k[0]]}{'xyz'[k[1]]}") for k, e in pr.items()}
    rows = [[-(sq[1] + sq[2]), pr[0, 1] - dz, pr[0, 2] + dy],
            [pr[0, 1] + dz, -(sq[0] + sq[2]), pr[1, 2] - dx],
            [pr[0, 2] - dy, pr[1, 2] + dx, -(sq[0] + sq[1])]]
    return [[nm.one(rows[r][c], f"U{j}_{r + 1}{c + 1}") for c in range(3)] for r in range(3)], pr


def _moment(nm, J, w, wd, U, pr, j):
    r"""``J ω̇ + ω × (J ω)`` written with ``U``'s entries (fewer operations than ``J ω`` first).

    With ``J = [[XX, XY, XZ], [XY, YY, YZ], [XZ, YZ, ZZ]]``, for instance

    .. math:: (J ω̇ + ω × J ω)_x = XX\,ω̇_x − XY\,U_{31} + XZ\,U_{21} + YZ\,(U_{22} − U_{33}) + (ZZ − YY)\,ω_y ω_z,

    and cyclically (``U_22 − U_33 = ω_y² − ω_z²``): five products a component
    where ``J ω`` and the cross product take eight; a zero entry of ``J`` (a principal or numeric body)
    drops its term, and ``ZZ − YY`` of numbers is one number.
    """
    if U is None:
        return _Z3
    out = []
    # (a, b, c) cyclic: component a, as the x row above with x, y, z -> a, b, c
    for a, b, c in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        lo, hi = min(b, c), max(b, c)
        diff = J[c][c] - J[b][b]
        d = sp.expand(diff)
        if d != 0 and not d.is_number and not d.is_Atom:
            d = nm.one(d, f"J{j}_{'xyz'[c]}{'xyz'[b]}")
        usq = U[b][b] - U[c][c]   # ω_b² − ω_c²
        e = (J[a][a] * wd[a] - J[a][b] * U[c][a] + J[a][c] * U[b][a]
             + (J[b][c] * nm.one(usq, f"W{j}_{'xyz'[b]}{'xyz'[c]}") if J[b][c] != 0 else 0)
             + (d * pr[lo, hi] if d != 0 else 0))
        out.append(e)
    return tuple(out)


def _U_mul(U, v):
    return tuple(sum((U[r][c] * v[c] for c in range(3) if v[c] != 0), sp.S.Zero) for r in range(3))


def outward_pass(nm, frames, qd, qdd, gravity):
    """The outward pass, frame by frame: ``(j, frame, ω, ω̇, a, U, products)``, each quantity named as it is made.

    A generator, so that a caller naming more per frame (the regressor's
    Jacobian columns) keeps the statements in the order of the frames.
    """
    w = wd = _Z3
    a = _Z3 if gravity is None else tuple(-sp.sympify(fold(e)) for e in gravity)
    U = None
    for j, fr in enumerate(frames, start=1):
        R, P, joint, u = fr.R, fr.P, fr.joint, fr.u
        th_d, th_dd = (sp.expand(x) for x in joint_rates(joint, qd, qdd))
        if U is not None and any(e != 0 for e in P):
            a = nm.vec(_add(a, _U_mul(U, P)), f"ap_{j}")
        wi = nm.vec(_rt(R, w), f"wi_{j}")
        wdi = _rt(R, wd)
        a = _rt(R, a)
        if joint.rotates:
            w = nm.vec(_add(wi, _scale(th_d, u)), f"w_{j}")
            wd = nm.vec(_add(wdi, _scale(th_dd, u), _scale(th_d, _cross(wi, u))), f"wd_{j}")
            a = nm.vec(a, f"a_{j}")
        else:
            w, wd = wi, nm.vec(wdi, f"wd_{j}")
            a = nm.vec(_add(a, _scale(th_dd, u), _scale(2 * th_d, _cross(w, u))), f"a_{j}")
        U, pr = _U(nm, w, wd, j) if any(e != 0 for e in w + wd) else (None, None)
        yield j, fr, w, wd, a, U, pr


def _recursion(chain, nm, frames, qd, qdd, gravity):
    """The customised Newton–Euler pass: one effort per coordinate (expressions of named intermediates)."""
    out = [(w, wd, a, U, pr) for _, _, w, wd, a, U, pr in outward_pass(nm, frames, qd, qdd, gravity)]
    coords = list(chain.coordinates)
    tau = [sp.S.Zero] * len(coords)
    f = n = _Z3
    for j in range(len(frames), 0, -1):
        fr = frames[j - 1]
        w, wd, a, U, pr = out[j - 1]
        F = N = _Z3
        body = fr.body
        if body is not None:
            m = fold(body.mass)
            h = tuple(fold(e) for e in body.first_moment)
            J = body.origin_inertia.applyfunc(fold)
            F = _scale(m, a)
            if U is not None:
                F = _add(F, _U_mul(U, h))
            J = tuple(tuple(J[r, c] for c in range(3)) for r in range(3))
            N = _add(_moment(nm, J, w, wd, U, pr, j), _cross(h, a))
        if j < len(frames):
            nxt = frames[j]
            fR = nm.vec(_r(nxt.R, f), f"fr_{j + 1}")
            f = nm.vec(_add(F, fR), f"f_{j}")
            n = nm.vec(_add(N, _r(nxt.R, n), _cross(nxt.P, fR)), f"n_{j}")
        else:
            f, n = nm.vec(F, f"f_{j}"), nm.vec(N, f"n_{j}")
        joint, u = fr.joint, fr.u
        effort = sum((u[k] * (n if joint.rotates else f)[k] for k in range(3)), sp.S.Zero)
        k = coords.index(joint.driver)
        tau[k] += joint.coefficient * effort
    return [sp.expand(e) for e in tau]


def _body(body):
    """``(m, h, J)`` of a body (zeros for none), constants folded; ``J`` as nested tuples."""
    if body is None:
        return sp.S.Zero, _Z3, (_Z3,) * 3
    J = body.origin_inertia.applyfunc(fold)
    return fold(body.mass), tuple(fold(e) for e in body.first_moment), tuple(tuple(J[r, c] for c in range(3))
                                                                           for r in range(3))


def _gravity(chain, nm, frames, gravity):
    """``g(q)``: at rest every link's force is its mass times the base's upward acceleration, so only
    the composite mass and first moment of links ``j … N`` about ``O_j`` are carried inwards:
    ``τ_j = ẑᵀ (c_j × a_j)`` (``ẑᵀ m_j a_j`` if it slides), ``c_j = h_j + R c_{j+1} + m_{j+1} P``."""
    coords = list(chain.coordinates)
    tau = [sp.S.Zero] * len(coords)
    if gravity is None:
        return tau
    a = tuple(-sp.sympify(fold(e)) for e in gravity)
    acc = []
    for j, fr in enumerate(frames, start=1):
        a = nm.vec(_rt(fr.R, a), f"a_{j}")
        acc.append(a)
    mc, c = sp.S.Zero, _Z3
    for j in range(len(frames), 0, -1):
        fr = frames[j - 1]
        m, h, _ = _body(fr.body)
        if j < len(frames):
            nxt = frames[j]
            c = _add(h, _r(nxt.R, c), _scale(mc, nxt.P))
        else:
            c = h
        mc = nm.one(m + mc, f"mc_{j}")
        c = nm.vec(c, f"mc_{j}")
        joint, u, a = fr.joint, fr.u, acc[j - 1]
        v = _cross(c, a) if joint.rotates else _scale(mc, a)
        tau[coords.index(joint.driver)] += joint.coefficient * sum((u[k] * v[k] for k in range(3)), sp.S.Zero)
    return [sp.expand(e) for e in tau]


def _composites(nm, frames):
    """The composite bodies ``C_j`` (links ``j … N`` as one, about ``O_j`` in {j}): ``(m, h, J)``, named."""
    out = [None] * len(frames)
    C = None
    for j in range(len(frames), 0, -1):
        m, h, J = _body(frames[j - 1].body)
        if C is not None:
            nxt = frames[j]
            R, p = nxt.R, nxt.P
            mC, hC, JC = C
            hR = nm.vec(_r(R, hC), f"hr_{j + 1}")
            # R J R^T: K = J R^T, then R K (the upper triangle)
            K = [[nm.one(sum((JC[r][k] * R[c, k] for k in range(3) if R[c, k] != 0), sp.S.Zero),
                         f"K_{j + 1}_{r + 1}{c + 1}") for c in range(3)] for r in range(3)]
            pp = sum((e * e for e in p), sp.S.Zero)
            ph = sum((p[k] * hR[k] for k in range(3)), sp.S.Zero)
            JA = [[sum((R[r, k] * K[k][c] for k in range(3) if R[r, k] != 0), sp.S.Zero)
                   + mC * ((pp if r == c else 0) - p[r] * p[c]) - (hR[r] * p[c] + p[r] * hR[c])
                   + (2 * ph if r == c else 0) for c in range(3)] for r in range(3)]
            m = m + mC
            h = _add(h, hR, _scale(mC, p))
            J = tuple(tuple(J[r][c] + JA[min(r, c)][max(r, c)] for c in range(3)) for r in range(3))
        m = nm.one(m, f"mc_{j}")
        h = nm.vec(h, f"hc_{j}")
        named = {}
        for r in range(3):
            for c in range(r, 3):
                named[r, c] = nm.one(J[r][c], f"Jc_{j}_{'xyz'[r]}{'xyz'[c]}")
        J = tuple(tuple(named[min(r, c), max(r, c)] for c in range(3)) for r in range(3))
        C = out[j - 1] = (m, h, J)
    return out


def _crba(chain, nm, frames, progress=None):
    """``M(q)`` by composite bodies: column ``j`` is the wrench ``C_j`` needs for ``θ̈_j = 1`` carried inwards."""
    comp = _composites(nm, frames)
    nf = len(frames)
    Mt = {}
    for j in range(nf, 0, -1):
        _progress(progress, nf - j, nf)
        fr = frames[j - 1]
        m, h, J = comp[j - 1]
        u = fr.u
        if fr.joint.rotates:
            f, n = _cross(u, h), tuple(sum((J[r][k] * u[k] for k in range(3)), sp.S.Zero) for r in range(3))
        else:
            f, n = _scale(m, u), _cross(h, u)
        f, n = nm.vec(f, f"fm{j}_{j}"), nm.vec(n, f"nm{j}_{j}")
        for i in range(j, 0, -1):
            if i < j:
                nxt = frames[i]
                fR = nm.vec(_r(nxt.R, f), f"fm{j}_{i}")
                n = nm.vec(_add(_r(nxt.R, n), _cross(nxt.P, fR)), f"nm{j}_{i}")
                f = fR
            fi = frames[i - 1]
            Mt[i, j] = sum((fi.u[k] * (n if fi.joint.rotates else f)[k] for k in range(3)), sp.S.Zero)
    coords = list(chain.coordinates)
    M = sp.zeros(len(coords), len(coords))
    for (i, j), e in Mt.items():
        a, b = frames[i - 1].joint, frames[j - 1].joint
        ka, kb = coords.index(a.driver), coords.index(b.driver)
        term = a.coefficient * b.coefficient * e
        M[ka, kb] += term
        if i != j:
            M[kb, ka] += term
    return M.applyfunc(sp.expand)


class _Standard(NamedTuple):
    """A joint frame's standard parameters as the recursion reads a body: ``M``, ``(MX, MY, MZ)``, ``J``."""

    mass: sp.Expr
    first_moment: tuple
    origin_inertia: sp.Matrix


def _as_standard(p) -> _Standard:
    g = {k: sp.sympify(p.get(k, 0)) for k in ("XX", "XY", "XZ", "YY", "YZ", "ZZ", "MX", "MY", "MZ", "M")}
    J = sp.Matrix([[g["XX"], g["XY"], g["XZ"]], [g["XY"], g["YY"], g["YZ"]], [g["XZ"], g["YZ"], g["ZZ"]]])
    return _Standard(g["M"], (g["MX"], g["MY"], g["MZ"]), J)


def _setup(chain, what, standard=None):
    if standard is None:
        bodies = require_inertia(chain, what)
    else:
        bodies = (None,) * chain.n_frames
    nm = _Namer(chain)
    frames = _frames(chain, nm.b, nm.trig, bodies)
    if standard is not None:
        if len(standard) != len(frames):
            raise InputError(f"standard gives {len(standard)} joint frames' parameters; {chain.name} has "
                             f"{len(frames)} joint frames")
        frames = [fr._replace(body=_as_standard(p)) for fr, p in zip(frames, standard)]
        nm.b.taken |= {str(s) for p in standard for v in p.values() for s in sp.sympify(v).free_symbols}
    return nm, frames


def _drives(chain):
    return getattr(chain, "drives", None) or (None,) * chain.dof


def _accelerations(chain):
    return tuple(q.rate.rate for q in chain.coordinates)


def _progress(progress, i, n):
    if progress is not None:
        progress(i, n)


def inverse_dynamics_program(chain, friction: bool = True, progress: Callable | None = None, standard=None,
                             drives=None) -> Program:
    r"""``τ(q, q̇, q̈)`` as a program: the customised Newton–Euler model (module docstring).

    Parameters
    ----------
    chain : ChainModel
        With inertial parameters (:meth:`~symkin.model.chain_model.ChainModel.with_inertia`).
    friction : bool
        Add the drives' friction ``F_v q̇ + F_c sign(q̇) + offset``; rotor
        inertia ``N² I_a q̈`` is always added.
    progress : callable, optional
        ``progress(i, n)``.
    standard : sequence of dict, optional
        Per joint frame, Khalil's standard parameters (``{"XX": …, "M": …}``,
        missing ones 0) used instead of the chain's bodies: ``τ`` in the
        base parameters, each in its leading column
        (:meth:`symkin.dynamics.base_parameters.BaseParameters.inverse_dynamics_program`).
    drives : sequence of Drive or None, optional
        Per coordinate, instead of the chain's drives (with ``standard``).

    Returns
    -------
    Program
        ``n × 1``, kind ``"tau"``; ``lambdify()`` takes ``(q, q̇, q̈)``.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.programs import inverse_dynamics_program
    >>> from symkin.core.simplification import trig_equal
    >>> arm = robots.planar_2r().with_inertia("symbolic")
    >>> p = inverse_dynamics_program(arm)
    >>> p.shape, [len(g) for g in p.lambdify_args()]
    ((2, 1), [2, 2, 2])
    >>> trig_equal(p.expand(), arm.inverse_dynamics(form="closed").matrix)
    True

    References
    ----------
    Khalil and Kleinfinger (1987); Khalil and Dombre, §9.5; Ghosal, lecture 19, eqs. 13–16.
    """
    nm, frames = _setup(chain, "the inverse dynamics", standard)
    _progress(progress, 0, 1)
    coords = tuple(chain.coordinates)
    qd = {q: q.rate for q in coords}
    qdd = {q: q.rate.rate for q in coords}
    tau = _recursion(chain, nm, frames, qd, qdd, chain.gravity_vector())
    if drives is None:
        drives = _drives(chain) if standard is None else (None,) * chain.dof
    for k, (q, d) in enumerate(zip(coords, drives)):
        if d is None:
            continue
        tau[k] += fold(d.armature) * q.rate.rate
        if friction:
            tau[k] += fold(d.viscous) * q.rate + fold(d.offset) \
                + (fold(d.coulomb) * sp.sign(q.rate) if d.coulomb != 0 else 0)
    _progress(progress, 1, 1)
    groups = (coords, tuple(chain.rates), _accelerations(chain))
    return Program(nm.b.assignments, sp.Matrix(tau), sum(groups, ()), "tau", None, chain.name,
                   parameters=chain.parameters, arg_groups=groups, share=False)


def mass_matrix_program(chain, progress: Callable | None = None) -> Program:
    r"""``M(q)`` as a program, by composite bodies (the composite-rigid-body algorithm, customised).

    From the tip, the composite body ``C_j`` of links ``j … N`` about
    ``O_j`` in {j}: ``C_{j+1}`` moved into {j} (``R J Rᵀ`` as ``R (J Rᵀ)``,
    the parallel-axis terms of the offset ``P``) plus body ``j``, every
    entry named. Column ``j``: the wrench ``C_j`` needs for ``θ̈_j = 1`` at
    rest (``ẑ × h`` and ``J ẑ`` for a joint that turns, ``m ẑ`` and
    ``h × ẑ`` for one that slides) carried inwards like a tip wrench, its
    joint components the rows ``i ≤ j``; ``M`` is symmetric. This is
    cheaper than the recursion with ``q̈ = e_k`` per column (Walker and
    Orin's method 1: 702 against 367 operations for the PUMA 560). Joints
    ``θ = c q + o`` enter as ``Eᵀ M_θ E``; rotor inertia (``N² I_a``) is
    added to the diagonal.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.programs import mass_matrix_program
    >>> from symkin.core.simplification import trig_equal
    >>> arm = robots.planar_3r().with_inertia("symbolic")
    >>> p = mass_matrix_program(arm)
    >>> p.shape, trig_equal(p.expand(), arm.mass_matrix().matrix)
    ((3, 3), True)

    References
    ----------
    Walker and Orin (1982), method 3; Featherstone, *Rigid Body Dynamics Algorithms*, §6.2;
    Khalil and Dombre, §9.7.
    """
    nm, frames = _setup(chain, "the mass matrix")
    coords = tuple(chain.coordinates)
    n = len(coords)
    M = _crba(chain, nm, frames, progress)
    _progress(progress, n, n)
    for k, d in enumerate(_drives(chain)):
        if d is not None:
            M[k, k] += fold(d.armature)
    return Program(nm.b.assignments, M, coords, "M", None, chain.name, parameters=chain.parameters,
                   arg_groups=(coords,))


def gravity_program(chain, progress: Callable | None = None) -> Program:
    r"""``g(q)`` as a program: at rest, the composite mass and first moment of links ``j … N`` carried inwards.

    ``τ_j = ẑᵀ (c_j × a_j)`` (``ẑᵀ m_j a_j`` for a joint that slides), with
    ``a_j = Rᵀ a_{j-1}`` the base's upward acceleration ``−g`` in {j} and
    ``c_j = h_j + R c_{j+1} + m_{j+1} P`` the composite first moment.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.programs import gravity_program
    >>> from symkin.core.simplification import trig_equal
    >>> arm = robots.planar_2r().with_inertia("symbolic", gravity=(0, -9.81, 0))
    >>> trig_equal(gravity_program(arm).expand(), arm.gravity_torques().matrix)
    True

    References
    ----------
    Khalil and Dombre, §9.5; Ghosal, lecture 19, eq. 20 (gravity as a wrench on each link).
    """
    nm, frames = _setup(chain, "the gravity torques")
    _progress(progress, 0, 1)
    g = _gravity(chain, nm, frames, chain.gravity_vector())
    _progress(progress, 1, 1)
    coords = tuple(chain.coordinates)
    return Program(nm.b.assignments, sp.Matrix(g), coords, "g", None, chain.name, parameters=chain.parameters,
                   arg_groups=(coords,), share=False)


def nonlinear_effects_program(chain, progress: Callable | None = None) -> Program:
    r"""``h(q, q̇) = C(q, q̇) q̇ + g(q)`` as a program: the recursion at ``q̈ = 0`` (Pinocchio's ``nonLinearEffects``).

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.programs import nonlinear_effects_program
    >>> from symkin.core.simplification import trig_equal
    >>> from symkin.dynamics.equations import nonlinear_effects
    >>> arm = robots.planar_2r().with_inertia("symbolic")
    >>> trig_equal(nonlinear_effects_program(arm).expand(), nonlinear_effects(arm).matrix)
    True

    References
    ----------
    Khalil and Dombre, §9.5; Featherstone, *Rigid Body Dynamics Algorithms*, §5.3.
    """
    nm, frames = _setup(chain, "the nonlinear effects")
    _progress(progress, 0, 1)
    coords = tuple(chain.coordinates)
    h = _recursion(chain, nm, frames, {q: q.rate for q in coords}, {}, chain.gravity_vector())
    _progress(progress, 1, 1)
    groups = (coords, tuple(chain.rates))
    return Program(nm.b.assignments, sp.Matrix(h), sum(groups, ()), "h", None, chain.name,
                   parameters=chain.parameters, arg_groups=groups, share=False)


# The blocks symkin.dynamics.regressor builds on, under public names (a private name does not cross a module).
ZERO3 = _Z3
Namer = _Namer
add, cross, rotate_back, report_progress = _add, _cross, _rt, _progress
joint_frames = _frames

