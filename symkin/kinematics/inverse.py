r"""Inverse velocity kinematics: the joint rates that give a desired twist.

Two routes, as a hand derivation or a controller would take them:

* **Closed form** (:func:`inverse_jacobian`, :func:`joint_rates`) for a
  square Jacobian: ``J^{-1} = adj(J) / det(J)``, formed in the frame where
  ``J`` is most compact (the PUMA 560's frame 3, where the wrist-centre
  Jacobian is block-triangular; the UR5's frame 4; the planar arms' base)
  and simplified entry by entry. The result carries the singular set under
  which it fails, and evaluating it at a configuration where a singular
  condition holds raises :class:`SingularConfigurationError` naming it.
* **Numbers** (:class:`InverseVelocity`) for any arm, redundant ones
  included (the Panda, the iiwa): the pseudo-inverse ``J^+``, damped least
  squares ``q̇ = J^T (J J^T + λ^2 I)^{-1} V``, the null-space projector
  ``I - J^+ J`` and the manipulability of the task rows
  ``\sqrt{\det(J_t J_t^T)}`` (:func:`symkin.kinematics.statics.manipulability`: the
  same number) with its gradient from the kinematic Hessian. Batch-first
  like every symkin function: ``q`` of shape ``(..., n)`` gives
  ``(..., n, m)``. The Jacobian
  (and Hessian) are compiled functions (numpy or C backend); the small
  linear algebra per configuration is numpy's batched LAPACK.

References
----------
Ghosal, lecture 19 (the Jacobian maps joint rates to the twist, eq. 18; it
is singular where ``det J = 0``); Y. Nakamura, *Advanced Robotics:
Redundancy and Optimization* (damped least squares, null-space motion);
T. Yoshikawa, "Manipulability of robotic mechanisms", IJRR 1985.

Examples
--------
>>> import sympy as sp
>>> from symkin import robots
>>> arm = robots.planar_2r()
>>> Jinv = arm.inverse_jacobian()
>>> Jinv.shape, Jinv.row_names
((2, 2), ('v_x', 'v_y'))
>>> Jinv[0, 0]
cos(theta_1 + theta_2)/(l_1*sin(theta_2))
>>> print(Jinv.singular)
det J of the rows v_x, v_y
  sin(theta_2) = 0  (theta_2 = 0, pi)
  dropped (never zero): l_1, l_2
"""

from __future__ import annotations

import numbers
from collections.abc import Mapping

import numpy as np
import sympy as sp

from ..errors import DependentRowsError, InputError, InputTypeError, ShapeError, SingularConfigurationError, SymkinError
from .jacobian import jacobian
from .tasks import ROW_NAMES, default_task
from .jacobian_derivatives import hessian
from ..model.store import store_of
from ..core.results import MatrixResult
from ..core.angles import angle_value, check_unit
from ..core.simplification import count_ops_cse, simplify_with
from .statics import manipulability as _manipulability
from .statics import manipulability_gradient as _manipulability_gradient
from ..numeric.c_linalg import damped_least_squares as _damped_least_squares, prepare_dls as _prepare_dls
from ..lazy import public

__all__ = ["SingularConfigurationError", "InverseJacobian", "JointRates", "InverseVelocity", "inverse_jacobian",
           "joint_rates", "MAX_INVERSE_OPS", "DAMPING"]

#: The closed-form inverse is refused past this many operations (after CSE) of its adjugate: use numbers.
MAX_INVERSE_OPS = 5_000
#: Default damping λ of :meth:`InverseVelocity.dls` (in the twist's units: m/s and rad/s mixed, so
#: metres for an arm of about a metre). It bounds ``|q̇| ≤ |V| / (2λ)`` at a singularity and changes the
#: solution by a relative ``(λ/σ)²`` where the smallest singular value ``σ`` of J is well above λ.
DAMPING = 0.01


class InverseJacobian(MatrixResult):
    r"""``J^{-1}`` in closed form: a SymPy matrix (n × m), with the singular set under which it fails.

    Attributes
    ----------
    coordinates : tuple
        The joint variables (one per row).
    frame : int
        The frame the twist is described in (the columns' frame).
    row_names : tuple of str
        The twist rows the columns multiply (``v_x`` … ``omega_z``).
    singular : SingularSet
        Where ``det J = 0``: there the inverse does not exist.
    chain : SerialChain
    """

    _meta = ("coordinates", "frame", "row_names", "singular", "chain")

    def lambdify_args(self):
        return (self.coordinates,)

    def default_params(self):
        return None if self.chain is None else self.chain.parameters

    def latex_label(self) -> str:
        from ..core.latex import quantity

        return quantity("J", ref=self.chain.frame_tex_label(self.frame) if self.frame else 0) + "^{-1}"

    def at(self, values: Mapping, angles: str = "radians") -> sp.ImmutableMatrix:
        """The inverse at a configuration (parameters default to the chain's values).

        ``angles`` is the unit of the revolute coordinates' values, as in
        :func:`joint_rates` (a value past 2π in radians is refused as degrees).

        Raises
        ------
        SingularConfigurationError
            If a singular condition holds there, naming it.
        InputError
            For a revolute coordinate's value that looks like degrees.
        """
        vals = _values(self.chain, values, angles, "InverseJacobian.at: values")
        _check_regular(self.singular, vals)
        return self.matrix.xreplace({k: sp.sympify(v) for k, v in vals.items()})


class JointRates(MatrixResult):
    r"""``q̇ = J^{-1} V`` in closed form (n × 1), with the singular set under which it fails."""

    _meta = ("coordinates", "frame", "singular", "chain", "twist")

    def lambdify_args(self):
        syms = sorted(sp.ImmutableMatrix(self.twist).free_symbols, key=sp.default_sort_key)
        return (self.coordinates,) + ((tuple(syms),) if syms else ())

    def default_params(self):
        return None if self.chain is None else self.chain.parameters

    def latex_label(self) -> str:
        return r"\dot{q}"


def _values(chain, values, angles="radians", where="joint_rates: at"):
    """``{symbol: value}`` of a configuration: names resolved, revolute values checked or converted from degrees."""
    if not isinstance(values, Mapping):
        raise InputTypeError("values must be a mapping {coordinate or name: number}")
    by_name = {str(s): s for s in tuple(chain.coordinates) + tuple(chain.parameters)}
    out = {s: v for s, v in chain.parameters.items()}
    for k, v in values.items():
        key = by_name.get(k) if isinstance(k, str) else k
        if key is None:
            raise InputError(f"{k!r} is not a joint variable or parameter of {chain.name}")
        out[key] = v
    missing = [q for q in chain.coordinates if q not in out]
    if missing:
        raise InputError(f"no value for {', '.join(map(str, missing))}")
    check_unit(angles)
    turning = {s.joint.variable for s in chain.steps if getattr(s.joint, "rotates", False)} - {None}
    for q in chain.coordinates:  # a joint angle past 2*pi is refused as degrees, even for a continuous joint
        if q in turning:
            out[q] = angle_value(out[q], f"{where}[{str(q)!r}]", angles)
    return out


def _check_regular(singular, vals):
    for cond in singular.conditions:
        if cond.holds(vals):
            raise SingularConfigurationError(f"the configuration is singular: {cond} holds there, so J has no "
                                             "inverse; use InverseVelocity.dls (damped least squares) near it")
    for fam in singular.families:
        if fam.holds(vals):
            raise SingularConfigurationError(f"the configuration is singular: {fam} holds there")


def _compact_frame(chain, task):
    from .jacobian import compact_jacobian

    if task is None and chain.dof == 6:
        return compact_jacobian(chain).frame
    return 0


def inverse_jacobian(chain, frame: int | None = None, task=None) -> InverseJacobian:
    r"""The closed-form inverse of a square Jacobian, ``adj(J) / det(J)``, with its singular set.

    Derived once per chain, ``frame`` and ``task`` (the chain's store keeps
    it), and so is the ``ValueError`` where there is none (not square, not
    compact), raised again at once on the next call.

    Parameters
    ----------
    chain : SerialChain
    frame : int, optional
        The frame the twist is described in. Default: the frame where ``J``
        (and so its inverse) is most compact (:func:`symkin.kinematics.jacobian.compact_jacobian`
        for six rows; the base otherwise). For six rows another frame ``k``
        is that inverse times ``diag({}^{c}_{k}R, {}^{c}_{k}R)``: the
        adjugate (a polynomial in sines and cosines) is multiplied and
        simplified, then divided by ``det J`` once, so the simplifier never
        works on quotients (the PUMA 560's ``{}^0J^{-1}``: ≈1 s after its
        ``{}^3J^{-1}``, where simplifying the quotients took 14 s). Fewer
        rows are formed directly in frame ``k``.
    task : str or sequence of str, optional
        The twist rows (as :meth:`SerialChain.jacobian`); default the
        Jacobian's task rows (``v_x, v_y, ω_z`` for a planar 3R).

    Raises
    ------
    ValueError
        If the task rows are not square (a redundant arm: use
        :class:`InverseVelocity`), or the inverse is not compact (past
        :data:`MAX_INVERSE_OPS`).

    References
    ----------
    Ghosal, lecture 19, eq. 18 (J maps rates to velocities) and its singular set.

    Examples
    --------
    >>> from symkin import robots
    >>> Jinv = robots.puma560().inverse_jacobian()
    >>> Jinv.frame, Jinv.shape
    (3, (6, 6))
    >>> print(Jinv.singular.conditions[-1])
    sin(theta_5) = 0  (theta_5 = 0, pi)
    """
    frame = frame if frame is None else chain.check_index(frame)   # an index or a link name: one store key
    key = ("inverse", frame, task if task is None or isinstance(task, str) else tuple(task))
    return store_of(chain).get(key, lambda: _inverse(chain, frame, task), keep_errors=(ValueError,))


def _inverse(chain, frame, task) -> InverseJacobian:
    """``adj(J) / det(J)`` in the compact frame, turned into ``frame`` (uncached)."""
    if chain.dof > len(ROW_NAMES):   # known before deriving anything: at most six rows
        raise InputError(f"{chain.name}: {chain.dof} joints and at most {len(ROW_NAMES)} twist rows give a Jacobian "
                         "that is not square; for a redundant or deficient arm use chain.inverse_velocity() "
                         "(pseudo-inverse, damped least squares, null space)")
    six = task is None and chain.dof == 6
    if frame is None or six:
        c = _compact_frame(chain, task)   # formed where compact, then turned into the asked frame
    else:
        c = chain.check_index(frame)     # formed directly in the asked frame
    Jc = jacobian(chain, frame=c, task=task)
    names = Jc.task if task is None else Jc.row_names
    A = Jc.rows_of(names)
    if A.rows != A.cols:
        raise InputError(f"{chain.name}: the task rows ({', '.join(names)}) give a {A.rows} x {A.cols} Jacobian, "
                         "not square; for a redundant or deficient arm use chain.inverse_velocity() "
                         "(pseudo-inverse, damped least squares, null space)")
    det = Jc.det(task=names)
    adj = A.adjugate(method="berkowitz")
    adj = simplify_with(chain.simplifier, adj, None)
    ops = count_ops_cse(adj)
    if ops > MAX_INVERSE_OPS:
        raise InputError(f"{chain.name}: the closed-form inverse is not compact ({ops} operations after CSE, "
                         f"past MAX_INVERSE_OPS={MAX_INVERSE_OPS}); use chain.inverse_velocity() for numbers")
    k = c if frame is None else chain.check_index(frame)
    if k != c:  # six rows: ^cV = diag(^c_kR, ^c_kR) ^kV, so adj(^kJ) = adj(^cJ) diag(^c_kR, ^c_kR): still a polynomial
        R = sp.Matrix(chain.rotation(k, c))
        adj = simplify_with(chain.simplifier, sp.ImmutableMatrix(adj * sp.diag(R, R)), None)
    inv = sp.ImmutableMatrix(adj.rows, adj.cols, [sp.factor_terms(e / det) if e != 0 else 0 for e in adj])
    return InverseJacobian.make(inv, coordinates=chain.coordinates, frame=k, row_names=names,
                                   singular=Jc.singularities(task=names), chain=chain)


def joint_rates(chain, twist, frame: int | None = None, task=None, at: Mapping | None = None, inverse=None,
                angles: str = "radians"):
    r"""``q̇ = J^{-1} V`` for a desired twist ``V`` (symbols or numbers).

    Parameters
    ----------
    twist : sequence or Matrix
        The task rows' values (``[V; ω]`` for six rows), described in
        ``frame`` (see :func:`inverse_jacobian`).
    at : mapping, optional
        A configuration (coordinates, optionally parameters): the rates
        there, as a float array. A closed-form inverse refuses a singular
        configuration; without one (not square, not compact) the rates come
        from a numeric solve. Each call substitutes the configuration (tens
        of milliseconds); for many configurations lambdify once:
        ``chain.inverse_jacobian().lambdify()``, :meth:`SerialChain.inverse_velocity`.
        The inverse is :func:`inverse_jacobian`'s, derived on the first
        call and kept in the chain's store (so is the fact that there is
        none): repeated calls at configurations only evaluate it.
    inverse : callable, optional
        ``inverse(chain, frame, task)`` instead of :func:`inverse_jacobian`
        (the closed-form inverse, or a ``ValueError`` where there is none).
    angles : {"radians", "degrees"}
        The unit of the revolute coordinates' values in ``at`` (prismatic
        ones and parameters are lengths, never scaled). In radians a value
        past 2π in magnitude is refused as degrees (6.2832, a rounded 2π,
        is radians; the rule of :mod:`symkin.core.angles`) -- a continuous
        joint turned further is given reduced by whole turns, which leaves
        every rate unchanged. In degrees each value is converted exactly
        (``30`` to ``pi/6``).

    Returns
    -------
    JointRates or numpy.ndarray

    Raises
    ------
    ShapeError
        If ``twist`` does not have one value per task row.
    SingularConfigurationError
        At a configuration where a singular condition holds (named).
    InputError
        For a revolute coordinate's value that looks like degrees (past 2π).

    Examples
    --------
    >>> from symkin import robots
    >>> arm = robots.planar_2r()
    >>> arm.joint_rates([0, 1], at={"theta_1": 0, "theta_2": 1.2}).round(6).tolist()
    [1.0, -1.0]
    >>> arm.joint_rates([0, 1], at={"theta_1": 0, "theta_2": 0})
    Traceback (most recent call last):
    ...
    symkin.SingularConfigurationError: the configuration is singular: sin(theta_2) = 0  (theta_2 = 0, pi) holds there, so J has no inverse; use InverseVelocity.dls (damped least squares) near it
    >>> arm.joint_rates([0, 1], at={"theta_1": 30, "theta_2": 60})
    Traceback (most recent call last):
    ...
    symkin.InputError: joint_rates: at['theta_1'] = 30 looks like degrees (larger than 2*pi in magnitude); write pi/6 or pass angles="degrees"
    >>> arm.joint_rates([0, 1], at={"theta_1": 30, "theta_2": 60}, angles="degrees").round(6).tolist()
    [1.154701, -1.732051]
    """
    try:
        inv = (inverse_jacobian if inverse is None else inverse)(chain, frame, task)
    except DependentRowsError:  # the task's rows are dependent everywhere: no solve of them means anything
        raise
    except ValueError:
        if at is None:
            raise
        inv = None
    if inv is not None:
        V = _twist(twist, len(inv.row_names))
        if at is None:
            q = simplify_with(chain.simplifier, inv.matrix * V, None)
            return JointRates.make(q, coordinates=chain.coordinates, frame=inv.frame, singular=inv.singular,
                                      chain=chain, twist=sp.ImmutableMatrix(V))
        return np.array(inv.at(_values(chain, at, angles)) * V, dtype=float).reshape(-1)
    # no closed form (not square, or not compact): a least-squares solve at the configuration, with the
    # Jacobian (its program form for a long chain) evaluated there by substitution: for one configuration
    # 10-40 times faster than compiling it (Panda 12 ms against 240 ms, a 9-axis program 2 ms against 90 ms)
    J = jacobian(chain, frame=0 if frame is None else frame, task=task, form="auto")
    vals = {k: sp.sympify(v) for k, v in _values(chain, at, angles).items()}
    M = sp.ImmutableMatrix(J.subs(vals) if J.form == "program" else J.matrix.xreplace(vals))
    if M.free_symbols:
        raise InputError(f"no value for {', '.join(sorted(map(str, M.free_symbols)))} (give it in at=)")
    A = np.array(M.tolist(), dtype=float)
    if J.form == "closed" and task is None:   # the default task rows, as inverse_jacobian takes them
        A = A[[J.row_names.index(r) for r in J.task]]
    V = np.asarray(_twist(twist, A.shape[0]), dtype=float).reshape(-1)
    return np.linalg.lstsq(A, V, rcond=None)[0]


def _twist(twist, m):
    try:
        V = sp.Matrix(twist)
    except (TypeError, ValueError, sp.SympifyError):
        raise ShapeError(f"twist must be a vector of {m} values, got {twist!r}") from None
    if V.shape not in ((m, 1), (1, m)):
        raise ShapeError(f"twist must have {m} values (one per task row), got shape {V.shape}")
    return V.reshape(m, 1)


# ---------------------------------------------------------------------------
# Numbers: pseudo-inverse, damped least squares, null space, manipulability
# ---------------------------------------------------------------------------

class InverseVelocity:
    r"""Numeric inverse velocity kinematics of a chain: batch-first functions of ``q``.

    Parameters
    ----------
    chain : SerialChain
    frame, point, task
        The Jacobian, as :meth:`SerialChain.jacobian` (its program form for
        long chains).
    backend : str
        For the Jacobian and Hessian functions (``"numpy"``, ``"c"``,
        ``"c-or-numpy"``).
    params : mapping, optional
        Parameter values (default the chain's).

    Notes
    -----
    Compiling. With the C backend, making the object compiles its
    Jacobian the first time on a machine: about a second for a planar arm,
    seconds for a six-axis closed form (≈ 28 s was measured cold on a
    loaded machine); afterwards it loads from the verified on-disk cache
    in milliseconds (:mod:`symkin.numeric.c_build`, which logs
    ``compiling …`` and the time taken on the ``symkin.numeric.c_build``
    logger at INFO level: ``logging.basicConfig(level=logging.INFO)``
    shows them).
    :meth:`prepare` compiles the rest ahead (the :meth:`dls` solver and,
    if asked, the Hessian), so that a control loop's first call is as
    fast as its others.

    Attributes
    ----------
    rows, dof : int
        The shape of :meth:`jacobian` (every row of the Jacobian asked for).
    task : tuple of str
        The Jacobian's default task rows (:attr:`symkin.Jacobian.task`; for
        a program, the same rule on its structurally non-zero rows): the
        rows :meth:`manipulability` and its gradient are of. The planar 2R's
        is ``("v_x", "v_y")``, a Panda's all six.
    task_rows : tuple of int
        Their indices among the rows of :meth:`jacobian`.

    Examples
    --------
    >>> import numpy as np
    >>> from symkin import robots
    >>> iv = robots.panda(numeric=True).inverse_velocity(backend="numpy")
    >>> q = np.array([0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8])
    >>> J = iv.jacobian(q)
    >>> bool(np.allclose(J @ iv.pinv(q) @ J, J))              # J J⁺ J = J
    True
    >>> bool(np.allclose(J @ iv.null_projector(q), 0))        # self-motion leaves the tip still
    True
    """

    def __init__(self, chain, frame: int = 0, point=None, task=None, backend: str = "c-or-numpy", params=None):
        self.chain = chain
        plain = point is None and task is None
        form = "auto" if plain else "closed"
        self._args = dict(frame=frame, point=point, task=task, form=form)
        J = jacobian(chain, **self._args)
        self._params = chain.parameters if params is None else params
        self.backend = backend
        self._J = J.lambdify(backend=backend, params=self._params)
        self.rows, self.dof = J.shape
        names = J.row_names if J.form == "closed" else ROW_NAMES   # a program has all six rows
        task = getattr(J, "task", None)                            # a program: the rule on its outputs
        self.task = tuple(task) if task is not None else default_task(J.outputs, names)[0]
        self.task_rows = tuple(names.index(r) for r in self.task)
        self._H = None

    def _q(self, q):
        q = np.asarray(q, dtype=float)
        if q.shape[-1:] != (self.dof,):
            raise ShapeError(f"q must end in {self.dof} joint values, got shape {q.shape}")
        return q

    def _v(self, twist, q):
        V = np.asarray(twist, dtype=float)
        if V.shape[-1:] != (self.rows,):
            raise ShapeError(f"twist must end in {self.rows} values (one per row of J), got shape {V.shape}")
        return V

    def jacobian(self, q):
        """``J(q)``, shape ``(..., m, n)``."""
        return self._J(self._q(q))

    def pinv(self, q, rcond: float = 1e-12):
        """The Moore–Penrose pseudo-inverse ``J^+`` (SVD), shape ``(..., n, m)``."""
        return np.linalg.pinv(self.jacobian(q), rcond=rcond)

    def joint_rates(self, q, twist):
        """``q̇ = J^+ V``: the least-norm rates for the twist (least squares where it cannot be met)."""
        q = self._q(q)
        V = self._v(twist, q)
        return np.einsum("...ij,...j->...i", self.pinv(q), V)

    def dls(self, q, twist, damping: float = DAMPING):
        r"""Damped least squares ``q̇ = J^T (J J^T + λ^2 I)^{-1} V`` (:data:`DAMPING` by default).

        With the C backend the whole solve runs compiled
        (:func:`symkin.numeric.c_linalg.damped_least_squares`: the Jacobian, then
        ``J J^T + λ^2 I``, its Cholesky factors and ``J^T y`` in one loop),
        a few microseconds a configuration, less than the same formula
        written by hand with numpy; the solver is compiled on the first
        call (about a second, once per machine) unless :meth:`prepare` ran.

        Raises
        ------
        ValueError
            For ``damping ≤ 0`` (0 is :meth:`joint_rates`).

        Examples
        --------
        >>> import numpy as np
        >>> from symkin import robots
        >>> iv = robots.planar_2r(numeric=True).inverse_velocity(task=["v_x", "v_y"], backend="numpy")
        >>> q = np.array([0.3, 1.1])
        >>> J = iv.jacobian(q)
        >>> bool(np.allclose(iv.dls(q, [0.1, 0.2], damping=1e-6), np.linalg.solve(J, [0.1, 0.2])))
        True
        """
        if not (damping.__class__ is float and 0.0 < damping < np.inf) and not (
                isinstance(damping, numbers.Real) and not isinstance(damping, bool) and np.isfinite(damping)
                and damping > 0):
            raise InputError(f"damping must be a number > 0, got {damping!r} (0 is joint_rates, the pseudo-inverse)")
        q = self._q(q)
        V = self._v(twist, q)
        return _damped_least_squares(self._J(q), V, damping, "c-or-numpy" if self._J.backend == "c" else "numpy")

    def prepare(self, hessian: bool = False) -> "InverseVelocity":
        """Compile ahead what the first calls would otherwise compile; returns ``self``.

        The Jacobian is compiled when the object is made; this builds the
        damped-least-squares solver of :meth:`dls` (C backend) and, with
        ``hessian=True``, the Hessian of :meth:`manipulability_gradient`, so
        that no later call pays a compile (a warm-up for a control loop).
        Each is compiled once per machine and loaded from the verified
        on-disk cache afterwards (milliseconds).

        Examples
        --------
        >>> from symkin import robots
        >>> iv = robots.planar_2r(numeric=True).inverse_velocity(backend="numpy").prepare(hessian=True)
        >>> iv.manipulability_gradient([0.3, 1.1]).shape
        (2,)
        """
        if self._J.backend == "c":
            _prepare_dls()
        if hessian and self._H is None:
            from .jacobian_derivatives import hessian as kinematic_hessian  # the argument shadows the function

            self._H = kinematic_hessian(self.chain, **self._args).lambdify(backend=self.backend, params=self._params)
        return self

    def null_projector(self, q):
        """``I - J^+ J`` (``(..., n, n)``): rates it maps leave the twist zero (self-motion)."""
        q = self._q(q)
        J = self.jacobian(q)
        return np.eye(self.dof) - np.linalg.pinv(J, rcond=1e-12) @ J

    def manipulability(self, q):
        r"""Yoshikawa's manipulability of the task rows, ``\sqrt{\det(J_t J_t^T)}``, shape ``(...)``.

        :func:`symkin.kinematics.statics.manipulability` of :attr:`task_rows`: the
        product of their singular values, so ``\sqrt{\det(J_t^T J_t)}`` for
        a task of more rows than joints. For the planar 2R it is
        ``l_1 l_2 |s_2|``, not ``\sqrt{\det(J J^T)} = 0`` of the six-row twist.

        Examples
        --------
        >>> import numpy as np
        >>> from symkin import robots
        >>> from symkin.kinematics.statics import manipulability
        >>> iv = robots.planar_2r(numeric=True).inverse_velocity(backend="numpy")
        >>> q = np.array([0.3, 1.1])
        >>> iv.task, round(float(iv.manipulability(q)), 6), round(float(np.sin(1.1)), 6)
        (('v_x', 'v_y'), 0.891207, 0.891207)
        >>> bool(np.isclose(manipulability(iv.jacobian(q), rows=iv.task_rows), iv.manipulability(q)))
        True
        """
        return _manipulability(self.jacobian(q), rows=self.task_rows)

    def manipulability_gradient(self, q):
        r"""``∂w/∂q_j = w · tr(J_t^+ H_{t,j})`` from the kinematic Hessian, shape ``(..., n)``.

        :func:`symkin.kinematics.statics.manipulability_gradient` of the task rows:
        finite at every configuration (no inverse is formed), the one-sided
        gradient at a singular one.
        """
        q = self._q(q)
        if self._H is None:
            self._H = hessian(self.chain, **self._args).lambdify(backend=self.backend, params=self._params)
        J, H = self.jacobian(q), self._H(q)
        if H.shape[-2:] != (self.rows, self.dof):       # a program Hessian has all six rows
            H = H.reshape(H.shape[:-3] + (self.dof, self.rows, self.dof))
        return _manipulability_gradient(J, H, rows=self.task_rows)

    def __repr__(self):
        return f"<InverseVelocity of {self.chain.name}: J {self.rows}x{self.dof}, backend={self.backend}>"

public(InverseJacobian, InverseVelocity, JointRates, inverse_jacobian, joint_rates)  # symkin.InverseJacobian …: reprs and pickles name no internal module
