r"""The dynamic regressor ``Y(q, q̇, q̈)``: the efforts are linear in the inertial parameters, ``τ = Y π``.

Khalil's standard parameters of the body on joint frame ``j`` (about its
origin ``O_j``, components in {j}: ``XX … ZZ``, ``MX, MY, MZ``, ``M``)
enter the Newton–Euler wrench ``F_j = M a_j + U_j h``,
``N_j = J ω̇_j + ω_j × (J ω_j) + h × a_j`` linearly, so the wrench per unit
parameter ``Φ_j`` (6 × 10) depends on the motion only. By virtual work the
efforts of link ``j`` are ``J_jᵀ [N_j; F_j]``, ``J_j`` the Jacobian of
frame ``j`` at ``O_j`` in {j}: column ``i ≤ j`` is ``(ẑ_i; 0)`` (turns) or
``(0; ẑ_i)`` (slides) at ``i``, carried outwards
``ω' = Rᵀ ω``, ``v' = Rᵀ (v + ω × P)``. So ``Y``'s block of link ``j`` is
``J_jᵀ Φ_j``, rows ``i ≤ j`` (zero below). ``Φ_j``'s columns, from the
outward quantities ``ω, ω̇, a`` (gravity as ``a_0 = −g``) and
``U = [ω̇]× + [ω]×²``: ``XX … ZZ`` the moment coefficients of
:func:`symkin.dynamics.programs._moment` (Khalil's K matrix, ``F = 0``),
``MX_k``: ``F = U e_k``, ``N = e_k × a``; ``M``: ``F = a``, ``N = 0``.
A joint ``θ = c q + o`` adds ``c`` times its row to its coordinate's row.

Bodies on fixed frames are lumped into the moving frame they ride on (as
the inverse dynamics do), so ``π_j`` is the lumped body's parameters: for
``with_inertia("symbolic")`` on a chain whose joint frames are its frames
(DH rows) just ``XX_j … M_j``, else combinations of them. The drive
columns follow the links', in :func:`symkin.dynamics.base_parameters.base_parameters`'
order: the rotor inertias ``Ia_1 … Ia_n`` (``N² I_a`` as one parameter,
column ``q̈_k``), then per coordinate ``k`` viscous ``F_v`` (``q̇_k``),
Coulomb ``F_c`` (``sign q̇_k``) and, when named, a constant offset (``1``).

References
----------
W. Khalil and E. Dombre, *Modeling, Identification and Control of Robots*,
§9.3 (standard parameters), §12.3 (the identification model ``τ = Y π``)
and §9.5 (the customised Newton–Euler model); C. G. Atkeson, C. H. An and
J. M. Hollerbach, "Estimation of inertial parameters of manipulator loads
and links" (1986); Pinocchio's ``computeJointTorqueRegressor``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import sympy as sp

from ..core.program import Program
from ..errors import InertiaError, InputError
from ..model.inertia import STANDARD_NAMES
from .equations import dynamics_form
from .programs import ZERO3, Namer, add, cross, fold, joint_frames, outward_pass, report_progress, rotate_back
from .results import DynamicsMatrix

__all__ = ["regressor", "standard_parameters", "StandardParameters", "RegressorMatrix", "ORDERS",
           "FRICTION_MODELS"]

#: The parameter orders of one link: Khalil's, and Pinocchio's ``Inertia.toDynamicParameters``
#: (``m, m c, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz``, the tensor about the frame's origin).
ORDERS = {"khalil": STANDARD_NAMES,
          "pinocchio": ("M", "MX", "MY", "MZ", "XX", "XY", "YY", "XZ", "YZ", "ZZ")}

#: The friction terms of a drive, each one column per coordinate: its name, its symbol's prefix.
FRICTION_MODELS = {"viscous": "Fv", "coulomb": "Fc", "offset": "Fo"}

_KHALIL = {n: k for k, n in enumerate(STANDARD_NAMES)}
_TENSOR = {(0, 0): 0, (0, 1): 1, (0, 2): 2, (1, 1): 3, (1, 2): 4, (2, 2): 5}


class StandardParameters(NamedTuple):
    """The parameter vector ``π`` (``n_p × 1``) of a regressor and its entries' names (``"XX_1"``, ``"Fv_2"``)."""

    vector: sp.ImmutableMatrix
    names: tuple


class RegressorMatrix(DynamicsMatrix):
    r"""A closed-form regressor ``Y(q, q̇, q̈)``: a :class:`~symkin.dynamics.results.DynamicsMatrix`
    whose ``lambdify()`` takes ``(q, q̇, q̈)``.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.regressor import regressor
    >>> Y = regressor(robots.planar_2r().with_inertia("symbolic"))
    >>> Y.shape, Y.quantity, [len(g) for g in Y.lambdify_args()]
    ((2, 20), 'Y', [2, 2, 2])
    """

    def lambdify_args(self):
        coords = tuple(self.chain.coordinates)
        return coords, tuple(q.rate for q in coords), tuple(q.rate.rate for q in coords)

    def latex_label(self):
        return r"\mathbf{Y}(\mathbf{q}, \dot{\mathbf{q}}, \ddot{\mathbf{q}})"


def _order(order):
    if order not in ORDERS:
        raise InputError(f"order must be one of {', '.join(map(repr, ORDERS))}, not {order!r}")
    return ORDERS[order]


def _friction(friction) -> tuple:
    """The friction terms asked for, in :data:`FRICTION_MODELS` order."""
    if friction is True:   # the friction model F_v q̇ + F_c sign q̇; a constant offset only when named
        return ("viscous", "coulomb")
    if friction is False or friction is None:
        return ()
    names = (friction,) if isinstance(friction, str) else tuple(friction)
    bad = [n for n in names if n not in FRICTION_MODELS]
    if bad:
        raise InputError(f"unknown friction model {bad[0]!r}: friction must be True, False or some of "
                         f"{', '.join(map(repr, FRICTION_MODELS))}")
    return tuple(n for n in FRICTION_MODELS if n in names)


def _model(chain, symbolic_inertia: bool, numeric_ok: bool):
    """The chain whose bodies give ``π``: its own (checked symbolic unless ``numeric_ok``), or, with
    ``symbolic_inertia``, ``with_inertia("symbolic")`` bodies and no drives (their parameters then symbols)."""
    if symbolic_inertia:
        return chain.with_inertia("symbolic", drives=())
    bodies = getattr(chain, "bodies", None)
    if bodies is None:
        raise InertiaError(f"{chain.name} has no inertial parameters, so the regressor has no parameter vector: "
                           "pass symbolic_inertia=True (Khalil's standard parameters XX_j … M_j per joint frame), "
                           "or give symbolic bodies with chain.with_inertia('symbolic')")
    if numeric_ok:
        return chain
    own = chain.inertia_symbols() - chain.gravity_vector().free_symbols
    zero = {s: 0 for s in own}
    for i, b in enumerate(bodies, start=1):
        if b is None:
            continue
        for n, v in b.standard().items():
            if sp.expand(sp.sympify(v).xreplace(zero)) != 0:
                raise InertiaError(f"{chain.name}: the regressor multiplies the inertial parameters, which must be "
                                   f"symbolic: body {i}'s {n} is {v}; pass symbolic_inertia=True to use Khalil's "
                                   "standard parameters instead (standard_parameters(chain) gives these numbers "
                                   "in the same order)")
    return chain


def _drive_parameters(chain, terms, armature):
    """``(values, names, kinds)`` of the drive columns: ``Ia_1 … Ia_n``, then ``Fv_k, Fc_k, Fo_k`` per coordinate
    (those asked for); the chain's drive's values, or fresh symbols for a coordinate without a drive."""
    drives = getattr(chain, "drives", None) or (None,) * chain.dof
    fields = {"armature": ("armature", "Ia"), "viscous": ("viscous", "Fv"), "coulomb": ("coulomb", "Fc"),
              "offset": ("offset", "Fo")}
    vals, names, out_kinds = [], [], []
    # the rotor inertias of all joints first, then each joint's friction terms (base_parameters' order)
    blocks = ([[("armature",)] * len(drives)] if armature else []) + [[terms] * len(drives)]
    for block in blocks:
        for k, (d, kinds) in enumerate(zip(drives, block), start=1):
            for kind in kinds:
                attr, prefix = fields[kind]
                v = None if d is None else sp.sympify(getattr(d, attr))
                vals.append(v if v is not None else sp.Symbol(f"{prefix}_{k}", real=True))
                names.append(f"{prefix}_{k}")
                out_kinds.append((k - 1, kind))
    return vals, names, out_kinds


def _link_parameters(model, order):
    """Each joint frame's lumped body's parameters in ``order`` (zeros for a frame with none)."""
    nm = Namer(model)
    frames = joint_frames(model, nm.b, nm.trig, model.bodies)
    vals, names = [], []
    for j, fr in enumerate(frames, start=1):
        std = fr.body.standard() if fr.body is not None else {}
        for n in order:
            vals.append(sp.expand(std.get(n, 0)))
            names.append(f"{n}_{j}")
    return vals, names


def standard_parameters(chain, order: str = "khalil", friction=False, armature: bool = False,
                        symbolic_inertia: bool = False) -> StandardParameters:
    r"""The parameter vector ``π`` of :func:`regressor` (``τ = Y π``) and its names.

    Parameters
    ----------
    chain : ChainModel
        With bodies: symbolic ones give the symbols :func:`regressor`
        multiplies, numeric ones their values (``Y π`` is then the chain's
        ``τ``, with ``Y`` from ``regressor(chain, symbolic_inertia=True)``).
        Drive parameters are the chain's drives' values, or symbols
        ``Ia_k``, ``Fv_k``, ``Fc_k``, ``Fo_k`` for a coordinate without one.
    order : {"khalil", "pinocchio"}
        Per joint frame ``j``: ``XX, XY, XZ, YY, YZ, ZZ, MX, MY, MZ, M``
        (Khalil), or ``M, MX, MY, MZ, XX, XY, YY, XZ, YZ, ZZ`` (Pinocchio's
        ``toDynamicParameters``); both about ``O_j`` in {j}.
    friction : bool, str or sequence of str
        Friction columns per coordinate after the links' (and the rotor
        inertias'): ``True`` for ``"viscous"`` and ``"coulomb"``
        (``F_v q̇ + F_c sign q̇``), or some of ``"viscous"``, ``"coulomb"``,
        ``"offset"``.
    armature : bool
        A rotor-inertia column per coordinate (``N² I_a`` as one parameter),
        all of them before the friction columns.
    symbolic_inertia : bool
        Use ``with_inertia("symbolic")`` bodies and symbolic drive
        parameters, whatever the chain's.

    Returns
    -------
    StandardParameters
        ``(vector, names)``.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.regressor import standard_parameters
    >>> pi, names = standard_parameters(robots.planar_2r(), symbolic_inertia=True, friction=("viscous",))
    >>> pi.shape, names[:3], names[-2:], pi[-1]
    ((22, 1), ('XX_1', 'XY_1', 'XZ_1'), ('Fv_1', 'Fv_2'), Fv_2)

    References
    ----------
    Khalil and Dombre, §9.3 and §12.3.
    """
    names = _order(order)
    terms = _friction(friction)
    model = _model(chain, symbolic_inertia, numeric_ok=True)
    vals, labels = _link_parameters(model, names)
    dv, dn, _ = _drive_parameters(model, terms, armature)
    return StandardParameters(sp.ImmutableMatrix(vals + dv), tuple(labels + dn))


# -- the program: J_jᵀ Φ_j ------------------------------------------------------

def _phi(nm, w, wd, a, U, pr, j):
    """``Φ_j`` in Khalil's order: ten ``(N, F)`` pairs of 3-tuples (the moment first, as ``J``'s ``(ω; v)``)."""
    cols = [[list(ZERO3), list(ZERO3)] for _ in range(10)]
    if U is not None:
        for a_, b, c in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
            lo, hi = min(b, c), max(b, c)
            key = lambda r, s: _TENSOR[min(r, s), max(r, s)]  # noqa: E731
            cols[key(a_, a_)][0][a_] += wd[a_]
            cols[key(a_, b)][0][a_] += -U[c][a_]
            cols[key(a_, c)][0][a_] += U[b][a_]
            cols[key(b, c)][0][a_] += nm.one(U[b][b] - U[c][c], f"W{j}_{'xyz'[b]}{'xyz'[c]}")
            cols[key(c, c)][0][a_] += pr[lo, hi]
            cols[key(b, b)][0][a_] += -pr[lo, hi]
        for k in range(3):
            cols[6 + k][1] = [U[r][k] for r in range(3)]
    for k in range(3):
        e = [0, 0, 0]
        e[k] = 1
        cols[6 + k][0] = list(cross(e, a))
    cols[9][1] = list(a)
    return [(tuple(n), tuple(f)) for n, f in cols]


def _regressor_rows(chain, nm, frames, qd, qdd, gravity, progress=None):
    """The link columns of ``Y`` (Khalil's order per frame), as expressions of named intermediates."""
    coords = list(chain.coordinates)
    nf = len(frames)
    Y = [[sp.S.Zero] * (10 * nf) for _ in coords]
    jac = []          # the columns i < j of frame j's Jacobian, (ω, v) in {j}
    for j, fr, w, wd, a, U, pr in outward_pass(nm, frames, qd, qdd, gravity):
        report_progress(progress, j - 1, nf)
        R, P, joint, u = fr.R, fr.P, fr.joint, fr.u
        moved = any(e != 0 for e in P)
        # frame j's Jacobian: the earlier columns carried over P and turned into {j}, then its own
        new = []
        for i, (om, v) in enumerate(jac, start=1):
            v = add(v, cross(om, P)) if moved else v
            new.append((nm.vec(rotate_back(R, om), f"Jw{i}_{j}"), nm.vec(rotate_back(R, v), f"Jv{i}_{j}")))
        own = (u, ZERO3) if joint.rotates else (ZERO3, u)
        jac = new + [tuple(tuple(sp.sympify(x) for x in e) for e in own)]
        phi = _phi(nm, w, wd, a, U, pr, j)
        for i, (om, v) in enumerate(jac):
            ji = frames[i].joint
            row = coords.index(ji.driver)
            for p, (N, F) in enumerate(phi):
                e = sum((om[k] * N[k] for k in range(3) if om[k] != 0 and N[k] != 0), sp.S.Zero) \
                    + sum((v[k] * F[k] for k in range(3) if v[k] != 0 and F[k] != 0), sp.S.Zero)
                if e != 0:
                    Y[row][10 * (j - 1) + p] += ji.coefficient * e
    return [[sp.expand(e) for e in r] for r in Y]


def _permute(Y, nf, order):
    perm = [_KHALIL[n] for n in order]
    return [[r[10 * j + k] for j in range(nf) for k in perm] for r in Y]


def _drive_columns(chain, kinds):
    coords = list(chain.coordinates)
    cols = []
    for k, kind in kinds:
        q = coords[k]
        e = {"armature": q.rate.rate, "viscous": q.rate, "coulomb": sp.sign(q.rate), "offset": sp.S.One}[kind]
        cols.append([e if r == k else sp.S.Zero for r in range(len(coords))])
    return [[c[r] for c in cols] for r in range(len(coords))]


def _closed(chain, model, names, kinds):
    """``∂τ/∂π`` of the closed ``τ`` of ``chain`` with fresh symbols on its joint frames, simplified."""
    from .equations import inverse_dynamics
    from ..model.inertia import Body

    nf = sum(s.joint.moves is not None for s in model.steps)
    syms = [[sp.Symbol(f"{n}_{j}", real=True) for n in STANDARD_NAMES] for j in range(1, nf + 1)]
    bodies, j = [], 0
    for step in model.steps:
        if step.joint.moves is None:
            bodies.append(None)
            continue
        b = Body.from_standard(**dict(zip(STANDARD_NAMES, syms[j])))
        post = sp.Matrix(step.post).applyfunc(fold)
        if post != sp.eye(4):      # the body the frame after `post` carries so that, lumped, it is the symbols
            Rt = post[:3, :3].T
            b = b.moved(Rt, -Rt * post[:3, 3])
        bodies.append(b)
        j += 1
    own = model.with_inertia(bodies, gravity=model.gravity_vector(), drives=())
    tau = inverse_dynamics(own, form="closed", friction=False).matrix
    flat = [s for row in syms for s in row]
    Y = sp.Matrix(tau).jacobian(flat).applyfunc(sp.expand)
    Y = sp.Matrix(_permute(Y.tolist(), len(syms), names))
    Y = chain.simplified(Y)
    D = _drive_columns(chain, kinds)
    return sp.ImmutableMatrix(sp.Matrix(Y).row_join(sp.Matrix(D)) if kinds else Y)


def regressor(chain, form: str = "auto", order: str = "khalil", friction=False, armature: bool = False,
              symbolic_inertia: bool = False, progress: Callable | None = None):
    r"""The regressor ``Y(q, q̇, q̈)`` (``n × n_p``) with ``Y π = τ``, ``π`` from :func:`standard_parameters`.

    ``τ`` is the chain's inverse dynamics with gravity, plus the drive
    terms whose columns are asked for (``armature``, ``friction``); drive
    terms not asked for are not in ``Y π``. ``Y`` depends on the kinematics
    and gravity only.

    Parameters
    ----------
    chain : ChainModel
        With symbolic bodies, or ``symbolic_inertia=True``.
    form : {"auto", "closed", "program"}
        ``"closed"``: ``∂τ/∂π`` of the closed ``τ``, each entry simplified;
        ``"program"``: ``J_jᵀ Φ_j`` per link as a :class:`symkin.Program`
        (module docstring), ``lambdify()`` taking ``(q, q̇, q̈)``; ``"auto"``:
        :func:`symkin.dynamics.equations.dynamics_form`.
    order : {"khalil", "pinocchio"}
        The parameters' order per link (:func:`standard_parameters`).
    friction : bool, str or sequence of str
        Columns ``q̇_k`` (``"viscous"``), ``sign q̇_k`` (``"coulomb"``), ``1``
        (``"offset"``) per coordinate; ``True`` for viscous and Coulomb (so
        ``Y π`` is ``inverse_dynamics(friction=True)`` of drives without an
        offset; name ``"offset"`` too for those with one).
    armature : bool
        A column ``q̈_k`` per coordinate (rotor inertia ``N² I_a``).
    symbolic_inertia : bool
        Replace the chain's bodies by ``with_inertia("symbolic")`` ones
        (needed for numeric bodies or none).
    progress : callable, optional
        ``progress(i, n)`` while the program is built.

    Returns
    -------
    RegressorMatrix or Program
        ``n × n_p``, quantity ``"Y"``.

    Raises
    ------
    InertiaError
        Numeric inertial parameters or none, without ``symbolic_inertia=True``.
    InputError
        An unknown ``order``, ``form`` or friction model.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import robots
    >>> from symkin.dynamics.regressor import regressor, standard_parameters
    >>> arm = robots.planar_2r().with_inertia("symbolic")
    >>> Y, (pi, names) = regressor(arm), standard_parameters(arm)
    >>> sp.expand(Y * pi - arm.inverse_dynamics(form="closed", friction=False).matrix) == sp.zeros(2, 1)
    True
    >>> p = regressor(robots.puma560(), form="program", symbolic_inertia=True)
    >>> p.shape, p.kind
    ((6, 60), 'Y')

    References
    ----------
    Khalil and Dombre, §12.3 and §9.5; Atkeson, An and Hollerbach (1986).
    """
    names = _order(order)
    terms = _friction(friction)
    if form not in ("auto", "closed", "program"):
        raise InputError(f"form must be 'auto', 'closed' or 'program', not {form!r}")
    model = _model(chain, symbolic_inertia, numeric_ok=False)
    _, _, kinds = _drive_parameters(model, terms, armature)
    form = dynamics_form(model, form)
    if form == "closed":
        Y = _closed(chain, model, names, kinds)
        return RegressorMatrix.make(Y, quantity="Y", chain=model, method="newton-euler")
    nm = Namer(model)
    frames = joint_frames(model, nm.b, nm.trig, (None,) * len(model.steps))
    coords = tuple(model.coordinates)
    qd = {q: q.rate for q in coords}
    qdd = {q: q.rate.rate for q in coords}
    Y = _regressor_rows(model, nm, frames, qd, qdd, model.gravity_vector(), progress)
    Y = _permute(Y, len(frames), names)
    if kinds:
        Y = [r + d for r, d in zip(Y, _drive_columns(model, kinds))]
    report_progress(progress, len(frames), len(frames))
    groups = (coords, tuple(model.rates), tuple(q.rate.rate for q in coords))
    return Program(nm.b.assignments, sp.Matrix(Y), sum(groups, ()), "Y", None, model.name,
                   parameters=model.parameters, arg_groups=groups, share=False)
