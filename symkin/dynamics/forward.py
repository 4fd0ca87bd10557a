r"""Forward dynamics ``q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q) − τ_f)`` as a numeric function; simulation.

:func:`forward_dynamics` lambdifies, once, the chain's mass matrix
``M(q)`` (rotor inertia included), its nonlinear effects ``h(q, q̇) =
C q̇ + g`` (the Newton–Euler recursion at ``q̈ = 0``) and its friction
``τ_f`` (the drives' ``F_v q̇ + F_c sign q̇ + offset``), closed or as
programs of named intermediates (``form``, as for
:func:`symkin.dynamics.equations.inverse_dynamics`). The
:class:`ForwardDynamics` it returns solves ``M q̈ = τ − h − τ_f`` by a
Cholesky factorisation ``M = L Lᵀ`` (``numpy.linalg.cholesky`` and two
triangular solves), batched over any leading axes: ``q`` of shape
``(..., n)`` gives ``q̈`` of shape ``(..., n)``.

:meth:`ForwardDynamics.integrate` (and :func:`simulate`) integrates the
state ``(q, q̇)`` with SciPy's ``solve_ivp`` (the ``simulate`` extra:
``pip install symkin[simulate]``) and records along the trajectory the
kinetic energy ``T = ½ q̇ᵀ M q̇``, the potential energy ``U(q)``, the work
``∫ q̇ᵀ τ dt`` of the applied efforts and the energy ``∫ q̇ᵀ τ_f dt`` the
friction took: passivity, ``d/dt (T + U) = q̇ᵀ (τ − τ_f)``, says
``T + U − (T + U)(0) = work − friction_loss`` along any trajectory.

References
----------
Ghosal, lecture 19, eq. 20 (τ = Jᵀ F, the statics these equations
generalise); J. J. Craig, *Introduction to Robotics*, §6.8 (the
state-space equation) and §6.12 (simulation); M. W. Walker and D. E. Orin,
"Efficient dynamic computer simulation of robotic mechanisms" (1982);
M. W. Spong, S. Hutchinson and M. Vidyasagar, *Robot Modeling and
Control*, §7.5 (passivity).

Examples
--------
>>> import numpy as np
>>> from symkin import Body, robots
>>> arm = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1])),
...                                      Body(0.5, (0.5, 0, 0), np.diag([.03, .03, .05]))], gravity=(0, -9.81, 0))
>>> fd = arm.forward_dynamics()
>>> qdd = fd([0.3, -0.2], [0.0, 0.0], fd.gravity_torques([0.3, -0.2]))   # held against gravity
>>> np.allclose(qdd, 0)
True
>>> fd(np.zeros((4, 3, 2)), np.zeros((4, 3, 2))).shape                  # batched
(4, 3, 2)
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import InertiaError, InputError, ShapeError
from ..lazy import public
from . import equations
from .recursion import require_inertia

__all__ = ["ForwardDynamics", "Trajectory", "forward_dynamics", "simulate", "METHODS"]

#: The integrators of :meth:`ForwardDynamics.integrate` (``scipy.integrate.solve_ivp``'s, explicit and implicit).
METHODS = ("RK45", "DOP853", "RK23", "Radau", "BDF", "LSODA")


def _has_friction(chain) -> bool:
    return any(d is not None and (d.viscous != 0 or d.coulomb != 0 or d.offset != 0)
               for d in (getattr(chain, "drives", None) or ()))


def forward_dynamics(chain, backend: str = "numpy", form: str = "auto", params=None, friction: bool = True,
                     method: str = "cholesky") -> "ForwardDynamics":
    r"""The forward dynamics ``q̈ = M⁻¹ (τ − C q̇ − g − τ_f)`` of a chain with inertial parameters, numerically.

    Parameters
    ----------
    chain : ChainModel
        With bodies (:meth:`~symkin.model.chain_model.ChainModel.with_inertia`,
        a URDF's ``<inertial>``).
    backend : str
        Of :func:`symkin.lambdify` (``"numpy"``, ``"c"``, ``"c-or-numpy"``).
    form : {"auto", "closed", "program"}
        How ``M`` and ``h`` are derived
        (:func:`symkin.dynamics.equations.dynamics_form`: closed up to three
        joints, programs above).
    params : mapping, optional
        Values of the chain's parameters (lengths, inertial parameters,
        ``g``); default the chain's published :attr:`parameters`.
    friction : bool
        Subtract the drives' friction ``τ_f`` (their rotor inertia is in
        ``M`` either way).
    method : {"cholesky", "articulated"}
        ``"cholesky"``: ``M q̈ = τ − h − τ_f`` solved by a Cholesky
        factorisation of ``M`` at each state (O(n³), the default);
        ``"articulated"``: ``q̈`` straight from Featherstone's
        articulated-body algorithm as a program
        (:func:`symkin.dynamics.articulated.forward_dynamics_program`,
        O(n), for long chains; R, P and fixed joints only).

    Returns
    -------
    ForwardDynamics
        ``fd(q, q̇, τ=None)`` gives ``q̈`` (``τ = 0`` when omitted).

    Raises
    ------
    InertiaError
        For a chain without inertial parameters (the message says how to add them).

    References
    ----------
    Craig, *Introduction to Robotics*, §6.8; Walker and Orin (1982).

    Examples
    --------
    >>> import numpy as np
    >>> from symkin import Body, robots
    >>> from symkin.dynamics.forward import forward_dynamics
    >>> arm = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2, gravity=(0, 0, 0))
    >>> fd = forward_dynamics(arm)
    >>> M = fd.mass_matrix([0.0, 0.5])
    >>> np.allclose(M @ fd([0.0, 0.5], [0.0, 0.0], [1.0, 2.0]), [1.0, 2.0])
    True
    """
    require_inertia(chain, "the forward dynamics")
    if method not in ("cholesky", "articulated"):
        raise InputError(f"method must be 'cholesky' or 'articulated', not {method!r}")
    form = equations.dynamics_form(chain, form)
    M = equations.mass_matrix(chain, form=form)
    h = equations.nonlinear_effects(chain, form=form)
    f = equations.friction_torques(chain).lambdify(backend, params) if friction and _has_friction(chain) else None
    aba = None
    if method == "articulated":
        from .articulated import forward_dynamics_program

        aba = forward_dynamics_program(chain, friction).lambdify(backend, params)
    return ForwardDynamics(chain, M.lambdify(backend, params), h.lambdify(backend, params), f, form, backend, params,
                           articulated=aba)


def _array(x, name: str, n: int) -> np.ndarray:
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError) as e:
        raise InputError(f"{name} must be an array of numbers, not {type(x).__name__}: {e}") from None
    if a.ndim == 0 or a.shape[-1] != n:
        raise ShapeError(f"{name} must have shape (..., {n}) (one entry per joint coordinate), not {a.shape}")
    if not np.all(np.isfinite(a)):
        bad = np.argwhere(~np.isfinite(a))[0]
        raise InputError(f"{name} has a non-finite entry {a[tuple(bad)]} at index {tuple(int(i) for i in bad)}")
    return a


def not_positive_error(fd, q, M) -> InertiaError:
    """The :class:`InertiaError` of a mass matrix ``M`` (``(..., n, n)``) of ``fd``'s chain that is not positive
    definite: the state of its smallest eigenvalue, and what makes it so."""
    flat = M.reshape((-1,) + M.shape[-2:])
    with np.errstate(invalid="ignore"):
        low = np.array([np.linalg.eigvalsh(m)[0] if np.all(np.isfinite(m)) else -np.inf for m in flat])
    k = int(np.argmin(low))
    qs = np.broadcast_to(q, M.shape[:-1]).reshape(-1, fd.dof)[k]
    state = ", ".join(f"{c} = {v:.6g}" for c, v in zip(fd.coordinates, qs))
    return InertiaError(f"{fd.chain.name}: the mass matrix is not positive definite at q = ({state}) "
                        f"(smallest eigenvalue {low[k]:.3g}): a joint that moves no mass, or inertial "
                        "parameters no rigid body has")


class ForwardDynamics:
    r"""``q̈ = M(q)⁻¹ (τ − h(q, q̇) − τ_f(q̇))``: what :func:`forward_dynamics` returns.

    Call it as ``fd(q, q̇, τ=None)``: arrays of shape ``(..., n)`` whose
    leading axes broadcast; ``M`` is factorised by Cholesky at each state.

    Attributes
    ----------
    chain : ChainModel
    form : str
        ``"closed"`` or ``"program"``: the form ``M`` and ``h`` were derived in.
    backend : str
    coordinates : tuple of Coordinate
        The order of the last axis of ``q``, ``q̇``, ``τ`` and ``q̈``.

    Raises
    ------
    ShapeError
        When called with an array whose last axis is not ``n`` or whose
        leading axes do not broadcast (naming the argument).
    InputError
        For a non-finite entry (naming the argument and the index).
    InertiaError
        Where ``M(q)`` is not positive definite (a joint that moves no mass),
        naming the state.

    Examples
    --------
    >>> import numpy as np
    >>> from symkin import Body, Drive, robots
    >>> arm = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2,
    ...                                      drives=Drive(viscous=0.2))
    >>> fd = arm.forward_dynamics()
    >>> fd.dof, fd.form, [str(q) for q in fd.coordinates]
    (2, 'closed', ['theta_1', 'theta_2'])
    """

    def __init__(self, chain, mass_matrix: Callable, nonlinear_effects: Callable, friction: Callable | None,
                 form: str, backend: str, params=None, articulated: Callable | None = None):
        self.chain = chain
        self._aba = articulated   # q̈(q, q̇, τ) by the articulated-body algorithm, or None (Cholesky)
        self.method = "cholesky" if articulated is None else "articulated"
        self.form = form
        self.backend = backend
        self.coordinates = tuple(chain.coordinates)
        n = len(chain.coordinates)
        # a lambdified n x 1 result is (..., n) for n > 1 but (..., 1, 1) for one coordinate (as every 1 x 1
        # result): the pieces are reshaped here so that one joint batches like many
        self._M = lambda q: np.asarray(mass_matrix(q), dtype=float).reshape(q.shape[:-1] + (n, n))
        self._h = lambda q, qd: np.asarray(nonlinear_effects(q, qd), dtype=float).reshape(
            np.broadcast_shapes(q.shape, qd.shape))
        self._f = None if friction is None else (lambda q, qd: np.asarray(friction(q, qd), dtype=float).reshape(
            np.broadcast_shapes(q.shape, qd.shape)))
        self._params = params
        self._U = None  # lambdified on first use (the energies of integrate)

    @property
    def dof(self) -> int:
        """The number of joint coordinates ``n``.

        Examples
        --------
        >>> import numpy as np
        >>> from symkin import Body, robots
        >>> arm = robots.planar_3r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 3)
        >>> arm.forward_dynamics().dof
        3
        """
        return len(self.coordinates)

    def __repr__(self) -> str:
        return f"ForwardDynamics({self.chain.name}, n={self.dof}, form={self.form!r}, backend={self.backend!r})"

    # -- the numeric pieces -------------------------------------------------------------------------
    def mass_matrix(self, q) -> np.ndarray:
        """``M(q)``, shape ``(..., n, n)`` (rotor inertia included).

        Examples
        --------
        >>> import numpy as np
        >>> from symkin import Body, robots
        >>> arm = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2)
        >>> fd = arm.forward_dynamics()
        >>> fd.mass_matrix(np.zeros((5, 2))).shape
        (5, 2, 2)
        """
        return np.asarray(self._M(_array(q, "q", self.dof)), dtype=float)

    def nonlinear_effects(self, q, qd) -> np.ndarray:
        """``h(q, q̇) = C(q, q̇) q̇ + g(q)``, shape ``(..., n)``.

        Examples
        --------
        >>> import numpy as np
        >>> from symkin import Body, robots
        >>> fd = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2,
        ...                                     gravity=(0, 0, 0)).forward_dynamics()
        >>> (fd.nonlinear_effects([0.0, 0.5], [1.0, 0.0]).round(6) + 0).tolist()   # 0, m₂ l₁ c_x s₂ θ̇₁²
        [0.0, 0.239713]
        """
        q, qd = _array(q, "q", self.dof), _array(qd, "qd", self.dof)
        return np.asarray(self._h(q, qd), dtype=float)

    def gravity_torques(self, q) -> np.ndarray:
        """``g(q) = h(q, 0)``: the efforts that hold the chain still, shape ``(..., n)``.

        Examples
        --------
        >>> import numpy as np
        >>> from symkin import Body, robots
        >>> fd = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2,
        ...                                     gravity=(0, -10, 0)).forward_dynamics()
        >>> fd.gravity_torques([0.0, 0.0]).round(9).tolist()     # (m₁ 0.5 + m₂ 1.5) 10, m₂ 0.5 · 10
        [20.0, 5.0]
        """
        q = _array(q, "q", self.dof)
        return np.asarray(self._h(q, np.zeros_like(q)), dtype=float)

    def friction_torques(self, q, qd) -> np.ndarray:
        """``τ_f(q̇)`` of the drives (zero without friction), shape ``(..., n)``.

        Examples
        --------
        >>> import numpy as np
        >>> from symkin import Body, Drive, robots
        >>> fd = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2,
        ...                                     drives=Drive(viscous=0.5)).forward_dynamics()
        >>> fd.friction_torques([0.0, 0.0], [1.0, -2.0]).tolist()
        [0.5, -1.0]
        """
        q, qd = _array(q, "q", self.dof), _array(qd, "qd", self.dof)
        if self._f is None:
            return np.zeros(np.broadcast_shapes(q.shape, qd.shape))
        return np.broadcast_to(np.asarray(self._f(q, qd), dtype=float), np.broadcast_shapes(q.shape, qd.shape)).copy()

    def kinetic_energy(self, q, qd) -> np.ndarray:
        """``T = ½ q̇ᵀ M(q) q̇``, shape ``(...)``.

        Examples
        --------
        >>> import numpy as np
        >>> from symkin import Body, robots
        >>> arm = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2)
        >>> fd = arm.forward_dynamics()
        >>> bool(fd.kinetic_energy([0.0, 0.0], [1.0, 0.0]) == 0.5 * fd.mass_matrix([0.0, 0.0])[0, 0])
        True
        """
        qd = _array(qd, "qd", self.dof)
        return 0.5 * np.einsum("...i,...ij,...j->...", qd, self.mass_matrix(q), qd)

    def potential_energy(self, q) -> np.ndarray:
        """``U(q)`` (:func:`symkin.dynamics.equations.potential_energy`), shape ``(...)``.

        Examples
        --------
        >>> import numpy as np
        >>> from symkin import Body, robots
        >>> fd = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2,
        ...                                     gravity=(0, -10, 0)).forward_dynamics()
        >>> float(fd.potential_energy([np.pi / 2, 0.0]).round(9))   # m g (0.5 + 1.5)
        20.0
        """
        q = _array(q, "q", self.dof)
        if self._U is None:
            self._U = equations.potential_energy(self.chain).lambdify(self.backend, self._params)
        return np.broadcast_to(np.asarray(self._U(q), dtype=float).reshape(q.shape[:-1] + (-1,))[..., 0],
                               q.shape[:-1]).copy()

    # -- q̈ ------------------------------------------------------------------------------------------
    def __call__(self, q, qd, tau=None) -> np.ndarray:
        """``q̈`` at ``(q, q̇)`` under the efforts ``τ`` (zero if omitted); see the class."""
        n = self.dof
        q, qd = _array(q, "q", n), _array(qd, "qd", n)
        tau = np.zeros(n) if tau is None else _array(tau, "tau", n)
        try:
            np.broadcast_shapes(q.shape, qd.shape, tau.shape)
        except ValueError:
            raise ShapeError(f"q {q.shape}, qd {qd.shape} and tau {tau.shape} do not broadcast") from None
        return self._solve(q, qd, tau)

    def _solve(self, q, qd, tau):
        if self._aba is not None:
            shape = np.broadcast_shapes(q.shape, qd.shape, tau.shape)
            return np.asarray(self._aba(q, qd, tau), dtype=float).reshape(shape)
        rhs = tau - np.asarray(self._h(q, qd), dtype=float)
        if self._f is not None:
            rhs = rhs - np.asarray(self._f(q, qd), dtype=float)
        M = np.asarray(self._M(q), dtype=float)
        if M.shape[:-2] != rhs.shape[:-1]:
            batch = np.broadcast_shapes(M.shape[:-2], rhs.shape[:-1])
            M, rhs = np.broadcast_to(M, batch + M.shape[-2:]), np.broadcast_to(rhs, batch + rhs.shape[-1:])
        try:
            L = np.linalg.cholesky(M)
        except np.linalg.LinAlgError:
            raise self._not_positive(q, M) from None
        if rhs.ndim == 1:  # one state (a simulation step): the plain solves
            return np.linalg.solve(L.T, np.linalg.solve(L, rhs))
        y = np.linalg.solve(L, rhs[..., None])
        return np.linalg.solve(np.swapaxes(L, -1, -2), y)[..., 0]

    def _not_positive(self, q, M) -> InertiaError:
        return not_positive_error(self, q, M)

    # -- simulation -----------------------------------------------------------------------------------
    def integrate(self, q0, qd0, t_span, torque=None, t_eval=None, method: str = "RK45", rtol: float = 1e-9,
                  atol: float = 1e-9, max_step: float = np.inf) -> "Trajectory":
        r"""Integrate ``(q, q̇)`` from ``(q0, qd0)`` over ``t_span`` with ``scipy.integrate.solve_ivp``.

        Parameters
        ----------
        q0, qd0 : array_like, shape (n,)
        t_span : (float, float)
        torque : None, array_like (n,) or callable
            The applied efforts: zero, constant, or a controller
            ``torque(t, q, q̇) -> τ`` (arrays of shape ``(n,)``).
        t_eval : array_like, optional
            Times at which to record the state (default the integrator's steps).
        method : str
            One of :data:`METHODS` (``"DOP853"`` for tight tolerances).
        rtol, atol, max_step : float
            Of ``solve_ivp``.

        Returns
        -------
        Trajectory

        Raises
        ------
        ImportError
            Without SciPy (``pip install symkin[simulate]``).
        InputError, ShapeError
            For a method not in :data:`METHODS`, initial states of the wrong
            shape, a torque of the wrong shape or non-finite.

        References
        ----------
        Craig, *Introduction to Robotics*, §6.12; Spong, Hutchinson and Vidyasagar, §7.5 and §8.3
        (PD control with gravity compensation).

        Examples
        --------
        A gravity-compensating PD controller ``τ = g(q) − K_d q̇`` brings the arm to rest:

        >>> import numpy as np
        >>> from symkin import Body, robots
        >>> arm = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2,
        ...                                      gravity=(0, -9.81, 0))
        >>> fd = arm.forward_dynamics()
        >>> controller = lambda t, q, qd: fd.gravity_torques(q) - 5.0 * qd
        >>> run = fd.integrate([0.5, -0.3], [1.0, 0.0], (0.0, 10.0), torque=controller, t_eval=np.linspace(0, 10, 101))
        >>> run.q.shape, bool(np.abs(run.qd[-1]).max() < 1e-3), bool(np.all(np.diff(run.kinetic) < 1e-9))
        ((101, 2), True, True)
        """
        if method not in METHODS:
            raise InputError(f"method must be one of {', '.join(METHODS)}, not {method!r}")
        try:
            from scipy.integrate import solve_ivp
        except ImportError as e:  # pragma: no cover - scipy is in the test environment
            raise ImportError("simulation needs SciPy: pip install symkin[simulate]") from e
        n = self.dof
        q0 = _array(q0, "q0", n).reshape(-1)
        qd0 = _array(qd0, "qd0", n).reshape(-1)
        if q0.shape != (n,) or qd0.shape != (n,):
            raise ShapeError(f"q0 and qd0 must have shape ({n},), not {q0.shape} and {qd0.shape}")
        applied = self._torque(torque)

        def rhs(t, y):
            q, qd = y[:n], y[n:2 * n]
            tau = applied(t, q, qd)
            try:
                qdd = self._solve(q, qd, tau)
            except InertiaError as e:
                raise InertiaError(f"at t = {t:.6g}: {e}") from None
            loss = float(qd @ self._f(q, qd)) if self._f is not None else 0.0
            return np.concatenate([qd, qdd, [qd @ tau, loss]])

        sol = solve_ivp(rhs, t_span, np.concatenate([q0, qd0, [0.0, 0.0]]), method=method, t_eval=t_eval,
                        rtol=rtol, atol=atol, max_step=max_step)
        q, qd = sol.y[:n].T, sol.y[n:2 * n].T
        tau = np.array([applied(t, a, b) for t, a, b in zip(sol.t, q, qd)]).reshape(len(sol.t), n)
        return Trajectory(t=sol.t, q=q, qd=qd, tau=tau, kinetic=self.kinetic_energy(q, qd),
                          potential=self.potential_energy(q), work=sol.y[2 * n], friction_loss=sol.y[2 * n + 1],
                          success=bool(sol.success), message=str(sol.message), nfev=int(sol.nfev))

    def _torque(self, torque) -> Callable:
        n = self.dof
        if torque is None:
            zero = np.zeros(n)
            return lambda t, q, qd: zero
        if not callable(torque):
            const = _array(torque, "torque", n)
            if const.shape != (n,):
                raise ShapeError(f"a constant torque must have shape ({n},), not {const.shape}")
            return lambda t, q, qd: const

        def call(t, q, qd):
            tau = np.asarray(torque(t, q.copy(), qd.copy()), dtype=float)
            if tau.shape != (n,):
                raise ShapeError(f"torque(t, q, qd) must return shape ({n},), not {tau.shape} (at t = {t:.6g})")
            if not np.all(np.isfinite(tau)):
                raise InputError(f"torque(t, q, qd) returned a non-finite value at t = {t:.6g}: {tau}")
            return tau

        return call


@dataclass(frozen=True)
class Trajectory:
    r"""A simulated trajectory: what :meth:`ForwardDynamics.integrate` and :func:`simulate` return.

    Attributes
    ----------
    t : ndarray, shape (k,)
    q, qd, tau : ndarray, shape (k, n)
        The state and the applied efforts at each time.
    kinetic, potential : ndarray, shape (k,)
        ``T = ½ q̇ᵀ M q̇`` and ``U(q)``.
    work, friction_loss : ndarray, shape (k,)
        ``∫₀ᵗ q̇ᵀ τ dt`` and ``∫₀ᵗ q̇ᵀ τ_f dt``, integrated with the state.
    success, message, nfev
        ``solve_ivp``'s report.

    Examples
    --------
    >>> import numpy as np
    >>> from symkin import Body, robots
    >>> arm = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2)
    >>> run = arm.forward_dynamics().integrate([0.1, 0.2], [0.0, 0.0], (0.0, 1.0))
    >>> bool(abs(run.energy_error).max() < 1e-6)       # no torque, no friction: T + U is conserved
    True
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    tau: np.ndarray
    kinetic: np.ndarray
    potential: np.ndarray
    work: np.ndarray
    friction_loss: np.ndarray
    success: bool
    message: str
    nfev: int

    @property
    def energy(self) -> np.ndarray:
        """``T + U`` along the trajectory.

        Examples
        --------
        >>> import numpy as np
        >>> from symkin import Body, robots
        >>> run = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2
        ...                                     ).forward_dynamics().integrate([0, 0], [0, 0], (0, 0.1))
        >>> run.energy.shape == run.t.shape
        True
        """
        return self.kinetic + self.potential

    @property
    def energy_error(self) -> np.ndarray:
        """``(T + U)(t) − (T + U)(0) − work + friction_loss``: zero along an exact solution (passivity).

        Examples
        --------
        >>> import numpy as np
        >>> from symkin import Body, robots
        >>> run = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2
        ...                                     ).forward_dynamics().integrate([0, 0], [0, 0], (0, 0.1))
        >>> float(run.energy_error[0])
        0.0
        """
        return self.energy - self.energy[0] - self.work + self.friction_loss


def simulate(chain, q0, qd0, t_span, torque=None, t_eval=None, method: str = "RK45", rtol: float = 1e-9,
             atol: float = 1e-9, backend: str = "numpy", form: str = "auto", params=None, friction: bool = True
             ) -> Trajectory:
    r"""Simulate a chain with inertial parameters: ``forward_dynamics(chain, …).integrate(q0, qd0, t_span, …)``.

    See :func:`forward_dynamics` for ``backend``, ``form``, ``params`` and
    ``friction`` and :meth:`ForwardDynamics.integrate` for the rest.

    References
    ----------
    Craig, *Introduction to Robotics*, §6.12.

    Examples
    --------
    >>> import numpy as np
    >>> import symkin
    >>> from symkin import Body, Drive, robots
    >>> arm = robots.planar_2r().with_inertia([Body(1.0, (0.5, 0, 0), np.diag([.05, .05, .1]))] * 2,
    ...                                      gravity=(0, -9.81, 0), drives=Drive(viscous=0.5))
    >>> run = symkin.simulate(arm, [0.0, 0.0], [0.0, 0.0], (0.0, 2.0))       # falls, friction dissipates
    >>> bool(run.energy[-1] < run.energy[0]), bool(abs(run.energy_error).max() < 1e-6)
    (True, True)
    """
    fd = forward_dynamics(chain, backend=backend, form=form, params=params, friction=friction)
    return fd.integrate(q0, qd0, t_span, torque=torque, t_eval=t_eval, method=method, rtol=rtol, atol=atol)


public(ForwardDynamics, Trajectory)  # symkin.ForwardDynamics: reprs and pickles name no internal module


#: ``state_array(x, name, n)``: a state argument as a float array with a last axis of ``n`` (named in errors);
#: public for :mod:`symkin.dynamics.derivatives` (a private name does not cross a module).
state_array = _array

