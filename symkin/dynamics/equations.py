r"""The equations of motion ``τ = M(q) q̈ + C(q, q̇) q̇ + g(q) + τ_f`` of a chain with inertial parameters.

Every quantity is a free function of the chain model (the façade
:class:`symkin.SerialChain` calls them as methods), derived once and kept
in the chain's store:

* :func:`inverse_dynamics` -- ``τ(q, q̇, q̈)`` by the recursive
  Newton–Euler algorithm (:mod:`symkin.dynamics.recursion`), closed or as a
  program of named intermediates (a customised Newton–Euler model);
* :func:`mass_matrix` -- ``M(q)``: ``method="newton-euler"`` takes column
  k as the efforts of a unit acceleration of joint k at rest without
  gravity (Walker and Orin's first method); ``method="lagrange"`` sums
  ``m_i J_{v,i}ᵀ J_{v,i} + J_{ω,i}ᵀ I_i J_{ω,i}`` over the bodies'
  centres of mass (:mod:`symkin.dynamics.lagrange`). Both give the same
  matrix (tested);
* :func:`coriolis_matrix` -- ``C(q, q̇)`` from the Christoffel symbols of
  ``M``, ``C_{kj} = Σ_i ½ (∂M_{kj}/∂q_i + ∂M_{ki}/∂q_j − ∂M_{ij}/∂q_k) q̇_i``,
  the one choice among the matrices with ``C q̇`` equal for which
  ``Ṁ − 2C`` is skew-symmetric;
* :func:`gravity_torques` -- ``g(q)``: the Newton–Euler recursion at rest
  with gravity, or ``∂U/∂q``;
* :func:`kinetic_energy`, :func:`potential_energy`, :func:`friction_torques`,
  :func:`equations_of_motion` (all of it, and the rotor terms).

Rotor inertia adds ``N² I_a`` to the diagonal of ``M`` (Pinocchio's
``armature``); friction ``τ_f = F_v q̇ + F_c sign(q̇) + offset`` is kept
apart in :func:`friction_torques` and added by :func:`inverse_dynamics`.

References
----------
Ghosal, lecture 19, eqs. 13–16 (the propagation) and eq. 20 (statics);
M. W. Walker and D. E. Orin, "Efficient dynamic computer simulation of
robotic mechanisms" (1982); M. W. Spong, S. Hutchinson and M. Vidyasagar,
*Robot Modeling and Control*, §7.3–7.4 (Christoffel symbols, skew
symmetry of ``Ṁ − 2C``).

Examples
--------
>>> import sympy as sp
>>> from symkin import Body, robots
>>> from symkin.dynamics.equations import mass_matrix
>>> m1, m2, lc1, lc2, I1, I2 = sp.symbols("m_1 m_2 l_c1 l_c2 I_1 I_2", positive=True)
>>> arm = robots.planar_2r().with_inertia([Body(m1, (lc1, 0, 0), sp.diag(0, 0, I1)),
...                                      Body(m2, (lc2, 0, 0), sp.diag(0, 0, I2))])
>>> sp.expand(mass_matrix(arm)[0, 0])
I_1 + I_2 + l_1**2*m_2 + 2*l_1*l_c2*m_2*cos(theta_2) + l_c1**2*m_1 + l_c2**2*m_2
"""

from __future__ import annotations

from functools import partial

import sympy as sp

from ..core.simplification import check_size, simplify_with
from ..errors import InputError
from ..model.form import resolve_form
from ..model.store import store_of
from .recursion import newton_euler, require_inertia
from .results import DynamicsMatrix

__all__ = ["inverse_dynamics", "mass_matrix", "coriolis_matrix", "gravity_torques", "nonlinear_effects",
           "friction_torques", "kinetic_energy", "potential_energy", "christoffel_symbols", "METHODS",
           "dynamics_form", "CLOSED_DOF", "MAX_CLOSED_OPS", "equations_of_motion", "EquationsOfMotion"]

#: How ``M``, ``g`` and ``τ`` can be derived.
METHODS = ("newton-euler", "lagrange")

#: ``form="auto"`` of the dynamics gives closed forms up to this many joints (and no tilted axis), programs above.
CLOSED_DOF = 3

#: A closed form stops (``SizeLimitError``) when one vector of the recursion passes this many operations
#: (summed over its three entries) before it is simplified: past it the closed form of a 6-axis arm's
#: ``τ`` (tens of thousands of operations) would take minutes; the program form does not grow so.
MAX_CLOSED_OPS = 6_000


def _form(chain, form, method):
    """The form for ``method``: ``"auto"`` is closed for the Lagrangian route (it has no program)."""
    if method == "lagrange":
        if form == "program":
            raise InputError("the program forms are the Newton–Euler recursion: method='lagrange' gives closed "
                             "forms only")
        return resolve_form(chain, "closed" if form == "auto" else form)
    return dynamics_form(chain, form)


def _method(method):
    if method not in METHODS:
        raise InputError(f"method must be one of {', '.join(repr(m) for m in METHODS)}, not {method!r}")
    return method


def dynamics_form(chain, form: str = "auto") -> str:
    """``"closed"`` or ``"program"`` for ``form``: ``"auto"`` is closed up to :data:`CLOSED_DOF` joints.

    The closed form of ``τ`` grows with the joints' couplings much faster
    than a Jacobian's (a 6-axis ``τ`` has thousands of terms); above
    :data:`CLOSED_DOF` joints, or where a Jacobian would take the program
    (:func:`symkin.model.form.prefers_program`: decimals, tilted axes), the
    program of named intermediates is what a user wants.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.equations import dynamics_form
    >>> dynamics_form(robots.planar_3r()), dynamics_form(robots.puma560())
    ('closed', 'program')
    """
    if form != "auto":
        return resolve_form(chain, form)
    return "program" if chain.dof > CLOSED_DOF or resolve_form(chain, "auto") == "program" else "closed"


def _simplifier(chain):
    simp = partial(simplify_with, chain.simplifier)

    def name(v, hint):
        v = sp.ImmutableMatrix(v)
        check_size(v, f"{chain.name}: the closed-form dynamics ({hint})", None, advice=_ADVICE, total=MAX_CLOSED_OPS)
        return sp.ImmutableMatrix(simp(v))

    return name


_ADVICE = "derive the program form instead (form='program'), a customised Newton–Euler model linear in the axes"


def _rates(chain):
    qd = {q: q.rate for q in chain.coordinates}
    qdd = {q: q.rate.rate for q in chain.coordinates}
    return qd, qdd


def _result(chain, M, quantity, method):
    return DynamicsMatrix.make(M, quantity=quantity, chain=chain, method=method)


def _stored(chain, key, make):
    return store_of(chain).get(("dynamics",) + key, make)


def inverse_dynamics(chain, form: str = "auto", method: str = "newton-euler", friction: bool = True,
                     progress=None):
    r"""The joint efforts ``τ(q, q̇, q̈) = M q̈ + C q̇ + g + τ_f`` of a chain with inertial parameters.

    Parameters
    ----------
    chain : ChainModel
        With bodies (:meth:`~symkin.model.chain_model.ChainModel.with_inertia`,
        a URDF's ``<inertial>``).
    form : {"auto", "closed", "program"}
        ``"closed"``: each entry simplified (c₁, s₂₃); ``"program"``: a
        :class:`symkin.Program` of named intermediates, the customised
        Newton–Euler model (:func:`symkin.dynamics.programs.inverse_dynamics_program`);
        ``"auto"``: :func:`dynamics_form`.
    method : {"newton-euler", "lagrange"}
        The recursion, or ``M q̈ + C q̇ + g`` from the Lagrangian (closed
        form only). They agree.
    friction : bool
        Add the drives' rotor inertia and friction (:func:`friction_torques`).
    progress : callable, optional
        ``progress(i, n)`` while a program is built.

    Returns
    -------
    DynamicsMatrix or Program
        ``n × 1`` (quantity ``"tau"``): ``lambdify()`` takes ``(q, q̇, q̈)``.

    Raises
    ------
    InertiaError
        For a chain without inertial parameters (the message says how to add them).

    References
    ----------
    Ghosal, lecture 19, eqs. 13–16 and 20; Luh, Walker and Paul (1980); Khalil and Dombre, §9.5.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.equations import inverse_dynamics
    >>> arm = robots.planar_2r().with_inertia("symbolic", gravity=(0, 0, 0))
    >>> inverse_dynamics(arm)[1]
    ZZ_2*theta_2_ddot + l_1*(MX_2*sin(theta_2) + MY_2*cos(theta_2))*theta_1_dot**2 + (ZZ_2 + l_1*(MX_2*cos(theta_2) - MY_2*sin(theta_2)))*theta_1_ddot
    """
    require_inertia(chain, "the inverse dynamics")
    _method(method)
    form = _form(chain, form, method)
    if form == "program":
        from .programs import inverse_dynamics_program

        return _stored(chain, ("tau", "program", friction), lambda: inverse_dynamics_program(chain, friction, progress))

    def make():
        if method == "lagrange":
            coords = chain.coordinates
            qd = sp.Matrix([q.rate for q in coords])
            qdd = sp.Matrix([q.rate.rate for q in coords])
            M = mass_matrix(chain, method="lagrange")
            tau = M.matrix * qdd + coriolis_matrix(chain, method="lagrange").matrix * qd \
                + gravity_torques(chain, method="lagrange").matrix
            tau = sp.ImmutableMatrix(chain.simplified(tau))
        else:
            qd, qdd = _rates(chain)
            tau = sp.ImmutableMatrix(newton_euler(chain, qd, qdd, chain.gravity_vector(), _simplifier(chain)))
            tau = chain.simplified(tau + _armature(chain, qdd))
        if friction:
            tau = tau + friction_torques(chain).matrix
        return _result(chain, tau, "tau", method)

    return _stored(chain, ("tau", "closed", method, friction), make)


def _armature(chain, qdd) -> sp.ImmutableMatrix:
    drives = getattr(chain, "drives", None) or (None,) * chain.dof
    return sp.ImmutableMatrix([d.armature * qdd[q] if d is not None else 0 for q, d in zip(chain.coordinates, drives)])


def friction_torques(chain):
    r"""``τ_f = F_v q̇ + F_c sign(q̇) + offset`` per joint, from the chain's drives (zero without them).

    Examples
    --------
    >>> from symkin import Drive, robots
    >>> from symkin.dynamics.equations import friction_torques
    >>> arm = robots.planar_2r().with_inertia("symbolic", drives=Drive(viscous=0.5))
    >>> friction_torques(arm).T
    Matrix([[0.5*theta_1_dot, 0.5*theta_2_dot]])
    """
    drives = getattr(chain, "drives", None) or (None,) * chain.dof
    out = []
    for q, d in zip(chain.coordinates, drives):
        out.append(0 if d is None else d.viscous * q.rate + d.offset
                   + (d.coulomb * sp.sign(q.rate) if d.coulomb != 0 else 0))
    return _result(chain, sp.ImmutableMatrix(out), "tau_f", "newton-euler")


def mass_matrix(chain, method: str = "newton-euler", form: str = "auto", progress=None):
    r"""The joint-space inertia matrix ``M(q)`` (symmetric, positive definite), rotor inertia included.

    Parameters
    ----------
    method : {"newton-euler", "lagrange"}
        Column k from the recursion with ``q̈ = e_k``, at rest and
        without gravity (Walker–Orin), or ``Σ m J_vᵀ J_v + J_ωᵀ I J_ω``
        over the centres of mass. They agree.
    form : {"auto", "closed", "program"}
        The program (:func:`symkin.dynamics.programs.mass_matrix_program`,
        composite bodies) for long chains; ``"auto"``: :func:`dynamics_form`
        (closed for ``method="lagrange"``, which has no program).

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.equations import mass_matrix
    >>> M = mass_matrix(robots.planar_2r().with_inertia("symbolic"))
    >>> M[1, 1], M.is_symmetric()
    (ZZ_2, True)

    References
    ----------
    Walker and Orin (1982), method 1; Spong, Hutchinson and Vidyasagar, eq. 7.48.
    """
    require_inertia(chain, "the mass matrix")
    _method(method)
    form = _form(chain, form, method)
    if form == "program":
        from .programs import mass_matrix_program

        return _stored(chain, ("M", "program"), lambda: mass_matrix_program(chain, progress))

    def make():
        if method == "lagrange":
            from .lagrange import com_mass_matrix

            M = com_mass_matrix(chain)
        else:
            coords = chain.coordinates
            name = _simplifier(chain)
            cols = []
            for q in coords:
                cols.append(newton_euler(chain, {}, {q: sp.S.One}, None, name))
            n = len(coords)
            M = sp.Matrix(n, n, lambda i, j: cols[max(i, j)][min(i, j)])  # symmetric: the lower triangle
            M = chain.simplified(M)
        M = sp.ImmutableMatrix(M) + sp.diag(*[e for e in _armature(chain, {q: 1 for q in chain.coordinates})])
        return _result(chain, M, "M", method)

    return _stored(chain, ("M", "closed", method), make)


def christoffel_symbols(chain, method: str = "newton-euler"):
    r"""``c_{ijk} = ½ (∂M_{kj}/∂q_i + ∂M_{ki}/∂q_j − ∂M_{ij}/∂q_k)`` as an ``n × n × n`` array ``[k][i][j]``.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.equations import christoffel_symbols
    >>> c = christoffel_symbols(robots.planar_2r().with_inertia("symbolic"))
    >>> c[0][1][1]
    l_1*(-MX_2*sin(theta_2) - MY_2*cos(theta_2))
    """
    M = mass_matrix(chain, method=method, form="closed").matrix
    q = chain.coordinates
    n = len(q)
    dM = [M.diff(x) for x in q]
    simp = chain.simplifier or (lambda e: e)
    out = [[[sp.S.Zero] * n for _ in range(n)] for _ in range(n)]
    for k in range(n):
        for i in range(n):
            for j in range(i, n):
                e = (dM[i][k, j] + dM[j][k, i] - dM[k][i, j]) / 2
                e = simplify_with(simp, sp.expand(e)) if e != 0 else e
                out[k][i][j] = out[k][j][i] = e
    return sp.ImmutableDenseNDimArray(out)


def coriolis_matrix(chain, method: str = "newton-euler", form: str = "auto", progress=None):
    r"""``C(q, q̇)`` from the Christoffel symbols of ``M``: ``C_{kj} = Σ_i c_{ijk} q̇_i``, so ``Ṁ − 2C`` is skew.

    Of the many matrices with the same ``C(q, q̇) q̇`` (the Coriolis and
    centrifugal efforts), this is the one for which ``Ṁ − 2C`` is
    skew-symmetric (the passivity property controllers use). The program
    form (:func:`symkin.dynamics.coriolis_program.coriolis_program`) is the
    same matrix, ``½ Ṁ + ½ (∂p/∂q − ∂p/∂qᵀ)`` with ``p = M q̇``, from the
    program of ``M``.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.equations import coriolis_matrix
    >>> C = coriolis_matrix(robots.planar_2r().with_inertia("symbolic"))
    >>> C[1, 1], C.quantity
    (0, 'C')

    References
    ----------
    Spong, Hutchinson and Vidyasagar, eqs. 7.55–7.58 and Property 7.2 (skew symmetry).
    """
    require_inertia(chain, "the Coriolis matrix")
    _method(method)
    if _form(chain, form, method) == "program":
        from .coriolis_program import coriolis_program

        return _stored(chain, ("C", "program"), lambda: coriolis_program(chain, progress))

    def make():
        c = christoffel_symbols(chain, method)
        q = chain.coordinates
        n = len(q)
        C = sp.Matrix(n, n, lambda k, j: sum((c[k, i, j] * q[i].rate for i in range(n)), sp.S.Zero))
        return _result(chain, chain.simplified(C), "C", method)

    return _stored(chain, ("C", "closed", method), make)


def gravity_torques(chain, method: str = "newton-euler", form: str = "auto", progress=None):
    r"""``g(q)``: the efforts that hold the chain still against gravity (``∂U/∂q``).

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.equations import gravity_torques
    >>> gravity_torques(robots.planar_2r().with_inertia("symbolic", gravity=(0, -9.81, 0)))[1]
    9.81*MX_2*cos(theta_1 + theta_2) - 9.81*MY_2*sin(theta_1 + theta_2)
    """
    require_inertia(chain, "the gravity torques")
    _method(method)
    form = _form(chain, form, method)
    if form == "program":
        from .programs import gravity_program

        return _stored(chain, ("g", "program"), lambda: gravity_program(chain, progress))

    def make():
        if method == "lagrange":
            U = potential_energy(chain).matrix[0]
            g = sp.Matrix([sp.diff(U, q) for q in chain.coordinates])
        else:
            g = newton_euler(chain, {}, {}, chain.gravity_vector(), _simplifier(chain))
        return _result(chain, chain.simplified(sp.Matrix(g)), "g", method)

    return _stored(chain, ("g", "closed", method), make)


def nonlinear_effects(chain, form: str = "auto", progress=None):
    r"""``h(q, q̇) = C(q, q̇) q̇ + g(q)``: the efforts at ``q̈ = 0`` (Pinocchio's ``nonLinearEffects``), by the recursion.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.equations import nonlinear_effects
    >>> nonlinear_effects(robots.planar_2r().with_inertia("symbolic", gravity=(0, 0, 0)))[1]
    l_1*(MX_2*sin(theta_2) + MY_2*cos(theta_2))*theta_1_dot**2
    """
    require_inertia(chain, "the nonlinear effects")
    if dynamics_form(chain, form) == "program":
        from .programs import nonlinear_effects_program

        return _stored(chain, ("h", "program"), lambda: nonlinear_effects_program(chain, progress))

    def make():
        qd, _ = _rates(chain)
        h = newton_euler(chain, qd, {}, chain.gravity_vector(), _simplifier(chain))
        return _result(chain, chain.simplified(sp.Matrix(h)), "h", "newton-euler")

    return _stored(chain, ("h", "closed"), make)


def kinetic_energy(chain):
    r"""``T = ½ q̇ᵀ M(q) q̇`` (rotor inertia included), a 1 × 1 result.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.equations import kinetic_energy
    >>> kinetic_energy(robots.planar_2r().with_inertia("symbolic"))[0].coeff(robots.planar_2r().rates[1] ** 2)
    ZZ_2/2
    """
    def make():
        qd = sp.Matrix(chain.rates)
        M = mass_matrix(chain, form="closed").matrix
        T = sp.expand((qd.T * M * qd)[0] / 2)
        return _result(chain, sp.ImmutableMatrix([simplify_with(chain.simplifier, T)]), "T", "newton-euler")

    require_inertia(chain, "the kinetic energy")
    return _stored(chain, ("T",), make)


def potential_energy(chain):
    r"""``U(q) = −gᵀ Σ_i (m_i {}^0O_i + {}^0_iR\, h_i)``: the bodies' weight times the height of their centres.

    Zero at the configuration where every centre of mass is at the base
    origin's level (the reference does not change ``g(q) = ∂U/∂q``).

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.equations import potential_energy
    >>> potential_energy(robots.planar_2r().with_inertia("symbolic", gravity=(0, -9.81, 0)))[0]
    9.81*MX_2*sin(theta_1 + theta_2) + 9.81*MY_1*cos(theta_1) + 9.81*MY_2*cos(theta_1 + theta_2) + (9.81*MX_1 + 9.81*M_2*l_1)*sin(theta_1)
    """
    bodies = require_inertia(chain, "the potential energy")

    def make():
        g = chain.gravity_vector()
        U = sp.S.Zero
        for i, b in enumerate(bodies, start=1):
            if b is None or b.mass == 0:
                continue
            p = chain.origin(i) * b.mass + chain.rotation(i) * b.first_moment
            U -= (g.T * p)[0]
        U = simplify_with(chain.simplifier, sp.expand(U))
        return _result(chain, sp.ImmutableMatrix([U]), "U", "lagrange")

    return _stored(chain, ("U",), make)


class EquationsOfMotion:
    r"""``τ = M(q) q̈ + C(q, q̇) q̇ + g(q) + τ_f(q̇)``: the pieces of a chain's equations of motion, together.

    Attributes
    ----------
    M, C, g, friction : DynamicsMatrix
        :func:`mass_matrix` (rotor inertia included), :func:`coriolis_matrix`,
        :func:`gravity_torques`, :func:`friction_torques`.
    chain : SerialChain
    method : str

    Examples
    --------
    >>> from symkin import robots
    >>> eom = robots.planar_2r().with_inertia("symbolic").equations_of_motion()
    >>> eom.M.shape, eom.C.shape, eom.g.shape, eom.tau().shape
    ((2, 2), (2, 2), (2, 1), (2, 1))
    """

    def __init__(self, chain, method: str = "newton-euler"):
        self.chain, self.method = chain, _method(method)   # the pieces are derived on first use, then kept

    @property
    def M(self):
        """:func:`mass_matrix` (closed form)."""
        return mass_matrix(self.chain, self.method, form="closed")

    @property
    def C(self):
        """:func:`coriolis_matrix` (closed form, Christoffel)."""
        return coriolis_matrix(self.chain, self.method, form="closed")

    @property
    def g(self):
        """:func:`gravity_torques` (closed form)."""
        return gravity_torques(self.chain, self.method, form="closed")

    @property
    def friction(self):
        """:func:`friction_torques`."""
        return friction_torques(self.chain)

    def tau(self):
        """``M q̈ + C q̇ + g + τ_f`` as one ``n × 1`` result (quantity ``"tau"``)."""
        q = self.chain.coordinates
        qd, qdd = sp.Matrix([x.rate for x in q]), sp.Matrix([x.rate.rate for x in q])
        tau = self.M.matrix * qdd + self.C.matrix * qd + self.g.matrix + self.friction.matrix
        return _result(self.chain, tau, "tau", self.method)

    def __iter__(self):
        """``M, C, g, τ_f``, so that ``M, C, g, tau_f = chain.equations_of_motion()`` works."""
        return iter((self.M, self.C, self.g, self.friction))

    def _repr_latex_(self) -> str:
        from ..core.latex import latex

        rows = [r"\boldsymbol{\tau} &= \mathbf{M}(\mathbf{q})\,\ddot{\mathbf{q}} + \mathbf{C}(\mathbf{q}, "
                r"\dot{\mathbf{q}})\,\dot{\mathbf{q}} + \mathbf{g}(\mathbf{q}) + \boldsymbol{\tau}_{f}"]
        for r in (self.M, self.C, self.g, self.friction):
            rows.append(r"%s &= %s" % (r.latex_label(), latex(r.matrix)))
        return "$$\\begin{aligned}" + " \\\\ ".join(rows) + "\\end{aligned}$$"

    def __repr__(self) -> str:
        return f"<EquationsOfMotion of {self.chain.name}: {self.chain.dof} joints, {self.method}>"


def equations_of_motion(chain, method: str = "newton-euler") -> EquationsOfMotion:
    r"""``M``, ``C``, ``g`` and ``τ_f`` of a chain, as an :class:`EquationsOfMotion` (closed forms).

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.equations import equations_of_motion
    >>> M, C, g, tau_f = equations_of_motion(robots.planar_2r().with_inertia("symbolic"))
    >>> M.quantity, C.quantity, g.quantity, tau_f.quantity
    ('M', 'C', 'g', 'tau_f')

    References
    ----------
    Craig, eq. 6.59 (the state-space equation); Spong, Hutchinson and Vidyasagar, eq. 7.61.
    """
    require_inertia(chain, "the equations of motion")
    return store_of(chain).get(("dynamics", "eom", method), lambda: EquationsOfMotion(chain, method))
