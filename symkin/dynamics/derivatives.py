r"""Derivatives of the dynamics: ``∂τ/∂q``, ``∂τ/∂q̇`` and, of the forward dynamics, ``∂q̈/∂q``, ``∂q̈/∂q̇``, ``M⁻¹``.

For linearisation (``δq̈ = A_q δq + A_q̇ δq̇ + M⁻¹ δτ``), trajectory
optimisation and the Jacobian of an identification:

* :func:`inverse_dynamics_derivatives` -- ``[∂τ/∂q | ∂τ/∂q̇]`` (``n × 2n``)
  of ``τ(q, q̇, q̈)``: for small arms the closed form (the Jacobians of the
  closed ``τ`` of :func:`symkin.dynamics.equations.inverse_dynamics`,
  simplified), for long chains a program: forward-mode differentiation of
  the customised Newton–Euler program
  (:func:`symkin.dynamics.programs.inverse_dynamics_program`), as
  :mod:`symkin.dynamics.coriolis_program` differentiates ``M``'s: every
  intermediate ``u = f(…)`` gets ``du = Σ ∂f/∂x dx`` as a named statement
  (zeros folded), once per coordinate and once per rate. The third
  partial, ``∂τ/∂q̈``, is ``M(q)`` (rotor inertia included):
  :func:`symkin.dynamics.equations.mass_matrix`.
* :func:`forward_dynamics_derivatives` -- a numeric function
  ``(q, q̇, τ) ↦ (∂q̈/∂q, ∂q̈/∂q̇, M⁻¹)`` by the identity Pinocchio's
  ``computeABADerivatives`` rests on: differentiating
  ``τ = ID(q, q̇, q̈(q, q̇, τ))`` gives
  ``∂q̈/∂x = −M⁻¹ ∂τ/∂x |_{q̈ = q̈(q, q̇, τ)}`` (``x = q, q̇``) and
  ``∂q̈/∂τ = M⁻¹``; ``M`` is factorised once (Cholesky) for ``q̈`` and ``M⁻¹``.

Coulomb friction ``F_c sign(q̇)`` is constant almost everywhere: its
derivative is taken as 0 (the Dirac delta at ``q̇ = 0`` is dropped), so the
friction's share of ``∂τ/∂q̇`` is ``diag(F_v)``.

References
----------
J. Carpentier and N. Mansard, "Analytical derivatives of rigid body
dynamics algorithms", Robotics: Science and Systems (2018) (the identity
for ``∂q̈``); A. Griewank and A. Walther, *Evaluating Derivatives*, §3.1
(forward mode); Khalil and Dombre, §9.5 (the customised Newton–Euler
model); Ghosal, lecture 19, eqs. 13–16.

Examples
--------
>>> from symkin import robots
>>> from symkin.dynamics.derivatives import inverse_dynamics_derivatives
>>> arm = robots.planar_2r().with_inertia("symbolic", gravity=(0, 0, 0))
>>> D = inverse_dynamics_derivatives(arm)
>>> D.shape, D.quantity, D[1, 0]              # ∂τ₂/∂θ₁: nothing depends on θ₁
((2, 4), 'dtau', 0)
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import sympy as sp

from ..core.program import Program
from ..errors import ShapeError
from ..kinematics.program_propagation import Builder
from ..model.store import store_of
from . import equations
from .coriolis_program import directional_derivative
from .forward import not_positive_error
from .recursion import require_inertia
from .results import DynamicsMatrix

__all__ = ["inverse_dynamics_derivatives", "inverse_dynamics_derivatives_program", "forward_dynamics_derivatives",
           "DynamicsDerivatives", "ForwardDynamicsDerivatives"]


class DynamicsDerivatives(DynamicsMatrix):
    r"""``[∂τ/∂q | ∂τ/∂q̇]`` (``n × 2n``) in closed form: a :class:`~symkin.dynamics.results.DynamicsMatrix`.

    A SymPy matrix to SymPy and numpy; ``lambdify()`` takes ``(q, q̇, q̈)``
    and gives ``(..., n, 2n)``. Columns ``:n`` are ``∂τ/∂q``, ``n:`` are
    ``∂τ/∂q̇``.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.derivatives import inverse_dynamics_derivatives
    >>> D = inverse_dynamics_derivatives(robots.planar_2r().with_inertia("symbolic"))
    >>> [len(g) for g in D.lambdify_args()], D.describe()
    ([2, 2, 2], 'dtau of planar-2r (2x4, newton-euler)')
    """

    def lambdify_args(self):
        coords = tuple(self.chain.coordinates)
        return coords, tuple(q.rate for q in coords), tuple(q.rate.rate for q in coords)

    def latex_label(self):
        return (r"\left[\frac{\partial\boldsymbol{\tau}}{\partial\mathbf{q}}\;"
                r"\frac{\partial\boldsymbol{\tau}}{\partial\dot{\mathbf{q}}}\right]")


def _no_delta(e):
    """``e`` with ``DiracDelta`` terms (the derivative of ``sign``) dropped: 0 almost everywhere."""
    return e.replace(lambda x: isinstance(x, sp.DiracDelta), lambda x: sp.S.Zero) if e.has(sp.DiracDelta) else e


def inverse_dynamics_derivatives(chain, form: str = "auto", friction: bool = True, progress: Callable | None = None):
    r"""``[∂τ/∂q | ∂τ/∂q̇]`` (``n × 2n``) of the inverse dynamics ``τ(q, q̇, q̈)``, closed or as a program.

    Parameters
    ----------
    chain : ChainModel
        With inertial parameters (:meth:`~symkin.model.chain_model.ChainModel.with_inertia`).
    form : {"auto", "closed", "program"}
        ``"closed"``: ``τ.jacobian(q)`` and ``τ.jacobian(q̇)`` of the closed
        ``τ``, simplified; ``"program"``:
        :func:`inverse_dynamics_derivatives_program` (forward mode through
        the customised Newton–Euler program); ``"auto"``:
        :func:`symkin.dynamics.equations.dynamics_form` (closed up to three
        joints).
    friction : bool
        Include the drives' friction: viscous ``F_v`` on the diagonal of
        ``∂τ/∂q̇``; Coulomb ``F_c sign(q̇)`` contributes 0 (its derivative
        is zero almost everywhere; the delta at ``q̇ = 0`` is dropped).
    progress : callable, optional
        ``progress(i, n)`` while a program is built.

    Returns
    -------
    DynamicsDerivatives or Program
        ``n × 2n``, kind/quantity ``"dtau"``: columns ``:n`` are ``∂τ/∂q``,
        ``n:`` are ``∂τ/∂q̇``; ``lambdify()`` takes ``(q, q̇, q̈)``. The third
        partial ``∂τ/∂q̈`` is ``M(q)`` (:func:`~symkin.dynamics.equations.mass_matrix`).

    Raises
    ------
    InertiaError
        For a chain without inertial parameters.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import robots
    >>> from symkin.dynamics.derivatives import inverse_dynamics_derivatives
    >>> arm = robots.planar_2r().with_inertia("symbolic", gravity=(0, 0, 0))
    >>> D = inverse_dynamics_derivatives(arm)
    >>> tau = arm.inverse_dynamics().matrix
    >>> (D.matrix[:, :2] - tau.jacobian(arm.coordinates)).applyfunc(sp.simplify) == sp.zeros(2, 2)
    True

    References
    ----------
    Carpentier and Mansard (2018); Griewank and Walther, §3.1; Khalil and Dombre, §9.5.
    """
    require_inertia(chain, "the derivatives of the inverse dynamics")
    form = equations.dynamics_form(chain, form)
    if form == "program":
        return store_of(chain).get(("dynamics", "dtau", "program", friction),
                                   lambda: inverse_dynamics_derivatives_program(chain, friction, progress))

    def make():
        tau = equations.inverse_dynamics(chain, form="closed", friction=friction).matrix
        coords = list(chain.coordinates)
        D = tau.jacobian(coords).row_join(tau.jacobian([q.rate for q in coords])).applyfunc(_no_delta)
        D = chain.simplified(D)
        return DynamicsDerivatives.make(D, quantity="dtau", chain=chain, method="newton-euler")

    return store_of(chain).get(("dynamics", "dtau", "closed", friction), make)


def inverse_dynamics_derivatives_program(chain, friction: bool = True, progress: Callable | None = None) -> Program:
    r"""``[∂τ/∂q | ∂τ/∂q̇]`` as a :class:`symkin.Program`: forward mode through ``τ``'s program.

    The program of ``τ`` (:func:`symkin.dynamics.programs.inverse_dynamics_program`)
    is differentiated along each coordinate ``q_j`` and each rate ``q̇_j``
    (:func:`symkin.dynamics.coriolis_program.directional_derivative`):
    every intermediate ``u = f(…)`` that depends on it gets
    ``du = Σ ∂f/∂x dx`` as a named statement (``dq2_w_3_x``, ``dqd2_w_3_x``),
    zeros folded, so a coordinate only touches the links outboard of its
    joint and the inward pass. The size is ``O(n)`` times ``τ``'s.
    Coulomb friction's ``sign(q̇)`` is differentiated as 0.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.derivatives import inverse_dynamics_derivatives, inverse_dynamics_derivatives_program
    >>> from symkin.core.simplification import trig_equal
    >>> arm = robots.planar_2r().with_inertia("symbolic")
    >>> p = inverse_dynamics_derivatives_program(arm)
    >>> p.shape, p.kind, [len(g) for g in p.lambdify_args()]
    ((2, 4), 'dtau', [2, 2, 2])
    >>> trig_equal(p.expand(), inverse_dynamics_derivatives(arm, form="closed").matrix)
    True

    References
    ----------
    Griewank and Walther, *Evaluating Derivatives*, §3.1; Khalil and Dombre, §9.5.
    """
    from .programs import inverse_dynamics_program

    require_inertia(chain, "the derivatives of the inverse dynamics")
    tp = inverse_dynamics_program(chain, friction)
    coords = tuple(chain.coordinates)
    rates = tuple(chain.rates)
    accs = tuple(q.rate.rate for q in coords)
    n = len(coords)
    b = Builder({s for s, _ in tp.assignments} | tp.free_symbols | set(rates) | set(accs))
    b.assignments = list(tp.assignments)
    b.known = {e: s for s, e in tp.assignments}
    # sign(q̇) (Coulomb friction) is constant almost everywhere: held as a constant while differentiating
    signs = {f: sp.Dummy(f"sign_{k}") for k, f in enumerate(sorted(tp.outputs.atoms(sp.sign), key=sp.default_sort_key))}
    tau = tp.outputs.xreplace(signs)
    base = list(tp.assignments)
    D = sp.zeros(n, 2 * n)
    for j, x in enumerate(coords + rates):
        if progress is not None:
            progress(j, 2 * n)
        tag = f"q{j + 1}" if j < n else f"qd{j - n + 1}"
        D[:, j] = directional_derivative(b, base, tau, {x: sp.S.One}, tag)
    if progress is not None:
        progress(2 * n, 2 * n)
    back = {v: k for k, v in signs.items()}
    D = D.xreplace(back)
    groups = (coords, rates, accs)
    return Program(b.assignments, D, sum(groups, ()), "dtau", None, chain.name, parameters=chain.parameters,
                   arg_groups=groups)


def forward_dynamics_derivatives(chain, backend: str = "numpy", params=None, friction: bool = True,
                                 form: str = "auto") -> "ForwardDynamicsDerivatives":
    r"""``(q, q̇, τ) ↦ (∂q̈/∂q, ∂q̈/∂q̇, M⁻¹)`` of the forward dynamics, numerically.

    ``q̈(q, q̇, τ)`` solves ``τ = ID(q, q̇, q̈)``; differentiating that
    identity, ``∂q̈/∂x = −M⁻¹ ∂τ/∂x`` at ``q̈ = q̈(q, q̇, τ)`` (``x = q, q̇``)
    and ``∂q̈/∂τ = M⁻¹`` (Pinocchio's ``computeABADerivatives``). ``M`` is
    factorised by Cholesky once per state, for ``q̈`` and for ``M⁻¹``.

    Parameters
    ----------
    chain : ChainModel
        With inertial parameters.
    backend : str
        Of :func:`symkin.lambdify` (``"numpy"``, ``"c"``, ``"c-or-numpy"``).
    params : mapping, optional
        Values of the chain's parameters; default its published ones.
    friction : bool
        Include the drives' friction (as :func:`symkin.dynamics.forward.forward_dynamics`):
        ``q̈`` with ``τ_f`` subtracted, and ``F_v`` in ``∂τ/∂q̇`` (Coulomb's
        derivative is 0 almost everywhere).
    form : {"auto", "closed", "program"}
        Of ``M``, ``h`` and ``[∂τ/∂q | ∂τ/∂q̇]`` (:func:`inverse_dynamics_derivatives`).

    Returns
    -------
    ForwardDynamicsDerivatives

    Examples
    --------
    >>> import numpy as np
    >>> from symkin import Body, robots
    >>> from symkin.dynamics.derivatives import forward_dynamics_derivatives
    >>> arm = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2,
    ...                                      gravity=(0, -9.81, 0))
    >>> fdd = forward_dynamics_derivatives(arm)
    >>> dq, dqd, Minv = fdd([0.3, -0.2], [0.5, 1.0], [1.0, 0.0])
    >>> dq.shape, bool(np.allclose(Minv @ fdd.mass_matrix([0.3, -0.2]), np.eye(2)))
    ((2, 2), True)
    >>> [a.shape for a in fdd(np.zeros((5, 2)), np.zeros(2), np.ones((3, 1, 2)))]   # batched
    [(3, 5, 2, 2), (3, 5, 2, 2), (3, 5, 2, 2)]

    References
    ----------
    Carpentier and Mansard (2018), §IV; Featherstone, *Rigid Body Dynamics Algorithms*, §6.1.
    """
    from .forward import forward_dynamics

    require_inertia(chain, "the derivatives of the forward dynamics")
    fd = forward_dynamics(chain, backend=backend, form=form, params=params, friction=friction)
    D = inverse_dynamics_derivatives(chain, form=fd.form, friction=friction)
    raw = (equations.mass_matrix(chain, form=fd.form).lambdify(backend, params),
           equations.nonlinear_effects(chain, form=fd.form).lambdify(backend, params))
    return ForwardDynamicsDerivatives(fd, D.lambdify(backend, params), raw)


class ForwardDynamicsDerivatives:
    r"""``(q, q̇, τ) ↦ (∂q̈/∂q, ∂q̈/∂q̇, M⁻¹)``: what :func:`forward_dynamics_derivatives` returns.

    Called with arrays of shape ``(..., n)`` whose leading axes broadcast,
    it returns three arrays of shape ``(..., n, n)``.

    Attributes
    ----------
    forward : ForwardDynamics
        The ``q̈`` it differentiates (``fdd.forward(q, q̇, τ)``).
    coordinates : tuple of Coordinate

    Examples
    --------
    >>> import numpy as np
    >>> from symkin import Body, robots
    >>> from symkin.dynamics.derivatives import forward_dynamics_derivatives
    >>> arm = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2)
    >>> fdd = forward_dynamics_derivatives(arm)
    >>> fdd.dof, fdd.form
    (2, 'closed')
    """

    def __init__(self, forward, dtau: Callable, raw: tuple):
        self._raw = raw   # M(q) and h(q, q̇) as lambdified, for the one-state path
        self.forward = forward
        self.chain = forward.chain
        self.coordinates = forward.coordinates
        self.form = forward.form
        self.backend = forward.backend
        self._dtau = dtau
        self._lapack = _lapack()
        n = len(self.coordinates)
        upper = np.triu_indices(n, 1)
        self._upper = np.ravel_multi_index(upper, (n, n))          # flat indices of the strict upper triangle
        self._lower = np.ravel_multi_index(upper[::-1], (n, n))    # and of their mirrors

    @property
    def dof(self) -> int:
        """The number of joint coordinates ``n``.

        Examples
        --------
        >>> from symkin import robots
        >>> from symkin.dynamics.derivatives import forward_dynamics_derivatives
        >>> forward_dynamics_derivatives(robots.with_published_inertia(robots.planar_3r())).dof
        3
        """
        return len(self.coordinates)

    def __repr__(self) -> str:
        return (f"ForwardDynamicsDerivatives({self.chain.name}, n={self.dof}, form={self.form!r}, "
                f"backend={self.backend!r})")

    def mass_matrix(self, q) -> np.ndarray:
        """``M(q)``, shape ``(..., n, n)`` (:meth:`ForwardDynamics.mass_matrix`).

        Examples
        --------
        >>> import numpy as np
        >>> from symkin import robots
        >>> from symkin.dynamics.derivatives import forward_dynamics_derivatives
        >>> fdd = forward_dynamics_derivatives(robots.with_published_inertia(robots.planar_2r()))
        >>> fdd.mass_matrix(np.zeros((4, 2))).shape
        (4, 2, 2)
        """
        return self.forward.mass_matrix(q)

    def inverse_dynamics_derivatives(self, q, qd, qdd) -> tuple:
        """``(∂τ/∂q, ∂τ/∂q̇)`` at ``(q, q̇, q̈)``, each ``(..., n, n)`` (friction as the object was built).

        Examples
        --------
        >>> import numpy as np
        >>> from symkin import robots
        >>> from symkin.dynamics.derivatives import forward_dynamics_derivatives
        >>> fdd = forward_dynamics_derivatives(robots.with_published_inertia(robots.planar_2r()))
        >>> dq, dqd = fdd.inverse_dynamics_derivatives([0.1, 0.2], [0.0, 0.0], [0.0, 0.0])
        >>> dq.shape, bool(np.all(dqd == 0))    # τ is quadratic in q̇ (no friction here): ∂τ/∂q̇ = 0 at q̇ = 0
        ((2, 2), True)
        """
        from .forward import state_array as _array

        n = self.dof
        q, qd, qdd = _array(q, "q", n), _array(qd, "qd", n), _array(qdd, "qdd", n)
        shape = _broadcast(q, qd, qdd)
        D = np.asarray(self._dtau(q, qd, qdd), dtype=float).reshape(shape[:-1] + (n, 2 * n))
        return D[..., :n], D[..., n:]

    def __call__(self, q, qd, tau) -> tuple:
        """``(∂q̈/∂q, ∂q̈/∂q̇, M⁻¹)`` at ``(q, q̇, τ)``; see the class."""
        one = self._one_state(q, qd, tau)
        if one is not None:
            return one
        from .forward import state_array as _array

        fd, n = self.forward, self.dof
        q, qd, tau = _array(q, "q", n), _array(qd, "qd", n), _array(tau, "tau", n)
        shape = _broadcast(q, qd, tau)
        q, qd, tau = (np.broadcast_to(a, shape) for a in (q, qd, tau))
        M = fd.mass_matrix(q).reshape(shape[:-1] + (n, n))
        rhs = tau - np.asarray(fd._h(q, qd), dtype=float).reshape(shape)
        if fd._f is not None:
            rhs = rhs - np.asarray(fd._f(q, qd), dtype=float).reshape(shape)
        try:
            L = np.linalg.cholesky(M)
        except np.linalg.LinAlgError:
            raise not_positive_error(fd, q, M) from None
        Linv = np.linalg.solve(L, np.broadcast_to(np.eye(n), M.shape))      # L⁻¹; M⁻¹ = L⁻ᵀ L⁻¹
        Minv = np.swapaxes(Linv, -1, -2) @ Linv
        qdd = (Minv @ rhs[..., None])[..., 0]
        D = np.asarray(self._dtau(q, qd, qdd), dtype=float).reshape(shape[:-1] + (n, 2 * n))
        dqdd = -(Minv @ D)
        return dqdd[..., :n], dqdd[..., n:], Minv

    def _one_state(self, q, qd, tau):
        """One state of plain finite vectors (a simulation or optimisation step), with LAPACK's Cholesky
        inverse where SciPy is there; ``None`` for anything else (batches, bad input: the general path)."""
        n = self.dof
        try:
            q, qd, tau = (np.asarray(x, dtype=float) for x in (q, qd, tau))
        except (TypeError, ValueError):
            return None
        if self._lapack is None or not (q.shape == qd.shape == tau.shape == (n,)) \
                or not math.isfinite(np.dot(q, q) + np.dot(qd, qd) + np.dot(tau, tau)):
            return None
        fd = self.forward
        M_raw, h_raw = self._raw
        M = np.asarray(M_raw(q), dtype=float).reshape(n, n)
        rhs = tau - np.asarray(h_raw(q, qd), dtype=float).reshape(n)
        if fd._f is not None:
            rhs = rhs - np.asarray(fd._f(q, qd), dtype=float).reshape(n)
        potrf, potri = self._lapack
        c, info = potrf(M, lower=1)
        if info != 0:
            raise not_positive_error(fd, q, M)
        Minv, info = potri(c, lower=1)
        Minv = np.ascontiguousarray(Minv)                  # LAPACK's is Fortran-ordered: reshape would copy
        flat = Minv.reshape(-1)
        flat[self._upper] = flat[self._lower]              # potri fills the lower triangle
        D = np.asarray(self._dtau(q, qd, np.dot(Minv, rhs)), dtype=float).reshape(n, 2 * n)
        dqdd = np.dot(Minv, D)
        np.negative(dqdd, out=dqdd)
        return dqdd[:, :n], dqdd[:, n:], Minv


def _lapack():
    """SciPy's ``dpotrf``/``dpotri`` (a Cholesky factor and the inverse from it), or ``None`` without SciPy."""
    try:
        from scipy.linalg import lapack
    except ImportError:   # pragma: no cover - SciPy is in the test environment
        return None
    return lapack.dpotrf, lapack.dpotri


def _broadcast(*arrays):
    try:
        return np.broadcast_shapes(*(a.shape for a in arrays))
    except ValueError:
        raise ShapeError("the arguments' shapes " + ", ".join(str(a.shape) for a in arrays)
                         + " do not broadcast") from None

