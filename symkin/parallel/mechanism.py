r"""The core of closed-loop mechanisms: :class:`ClosedLoop` and its velocity and singularity results.

:class:`ClosedLoop` holds the loop-closure equations ``F(θ, φ, x) = 0`` with
the roles of their variables, eliminates the passive rates into
``J_x ẋ + J_θ θ̇ = 0`` (:class:`LoopVelocity`), classifies singularities
into the Gosselin–Angeles types I–III (:class:`SingularityAnalysis` of
:class:`TypedSingularity`), solves the statics and the loop closure
numerically. The theory and references are in :mod:`symkin.parallel`, the
public facade that also gathers the catalogue of mechanisms; this module
depends on neither (legs come from :mod:`symkin.parallel.serial_legs`, documents from
:mod:`symkin.report.loop_documents`, imported when needed).

Examples
--------
>>> import sympy as sp
>>> from symkin import coordinates
>>> th, x = coordinates("theta x")
>>> slider = ClosedLoop([x - sp.cos(th)], (th,), (), (x,), "slider")
>>> slider.jacobians()
(Matrix([[1]]), Matrix([[sin(theta)]]))
>>> [str(s) for s in slider.singularities().I]
['I: sin(theta) = 0  (theta = 0, pi)']
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import sympy as sp

from ..core.coordinates import Coordinate
from ..errors import InputError, MechanismError
from .serial_legs import as_coordinates, legs_loop, simplify_entry
from ..core.simplification import is_trig_zero
from ..core.results import MatrixResult
from ..core.determinants import block_det, factor_pieces
from ..core.singular_sets import Conjunction, SingularSet, split_factors
from ..lazy import public

__all__ = ["ClosedLoop", "LoopVelocity", "LoopMatrix", "TypedSingularity", "SingularityAnalysis", "KINDS"]

#: The Gosselin–Angeles singularity types.
KINDS = ("I", "II", "III")


# ---------------------------------------------------------------------------
# Results
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class TypedSingularity(Conjunction):
    """A singular condition of one Gosselin–Angeles type.

    ``conditions`` is a conjunction: one :class:`~symkin.Singularity` for types
    I and II, two (one of each) for type III unless a factor is common to both
    determinants. ``reading`` is its geometric meaning, where one is known.
    Same interface as :class:`~symkin.SingularFamily` (``condition``,
    ``holds``, ``latex``).
    """

    kind: str
    conditions: tuple
    reading: str | None = None

    def latex(self) -> str:
        return r"\text{%s: } " % self.kind + super().latex()

    def __str__(self):
        return f"{self.kind}: " + " and ".join(str(c) for c in self.conditions)


class SingularityAnalysis(SingularSet):
    """Types I, II and III with the factored determinants they come from.

    A :class:`~symkin.SingularSet` (the same interface as a serial chain's
    singular set) whose items are the :class:`TypedSingularity` of types
    I, II, III in that order; ``analysis["II"]`` (or ``.II``) selects one
    type. ``det_II`` is ``None`` when ``J_x`` is too large to expand
    symbolically (Stewart–Gough): use :meth:`ClosedLoop.det_function`
    ``("II")`` then, and ``exact`` is ``False``.
    """

    def __init__(self, I, II, III, det_I, det_II, dropped=()):
        self.I, self.II, self.III = tuple(I), tuple(II), tuple(III)
        self.det_I, self.det_II = det_I, det_II
        how = "Gosselin–Angeles types: I where det J_θ = 0, II where det J_x = 0, III both"
        if det_II is None:
            how += " (det J_x not expanded: type II by det_function)"
        super().__init__(self.I + self.II + self.III, task=("J_theta", "J_x"), method="types",
                         determinant=(det_I, det_II), dropped=dropped, exact=det_II is not None,
                         description=how)

    def __getitem__(self, kind):
        if isinstance(kind, str):
            if kind not in KINDS:
                raise KeyError(f"singularity type must be one of {KINDS}, not {kind!r}")
            return getattr(self, kind)
        return super().__getitem__(kind)


class LoopMatrix(MatrixResult):
    """A closed-loop matrix (``J_x``, ``J_θ``, their products): a SymPy matrix with its mechanism.

    Attributes
    ----------
    mechanism : ClosedLoop
    name : str
        ``"J_x"``, ``"J_theta"``, ``"forward"`` (``-J_x⁻¹ J_θ``),
        ``"inverse"`` (``-J_θ⁻¹ J_x``) or ``"relation"``.
    rates : tuple
        Extra argument groups of :meth:`lambdify` after the variables (the
        rates, for ``"relation"``).

    Examples
    --------
    >>> from symkin.parallel import four_bar
    >>> Jx = four_bar().velocity().J_x
    >>> Jx.name, Jx.shape
    ('J_x', (1, 1))
    """

    _meta = ("mechanism", "name", "rates")

    def lambdify_args(self):
        return (self.mechanism.variables,) + tuple(self.rates or ())

    def default_params(self):
        return self.mechanism.parameters

    def latex_label(self):
        return {"J_x": "J_{x}", "J_theta": r"J_{\theta}", "forward": r"-J_{x}^{-1} J_{\theta}",
                "inverse": r"-J_{\theta}^{-1} J_{x}"}.get(self.name)


def _loop(M, mech, name, rates=()):
    return LoopMatrix.make(M, mechanism=mech, name=name, rates=tuple(rates))


@dataclass(frozen=True, eq=False)
class LoopVelocity:
    """``J_x ẋ + J_θ θ̇ = 0`` with passive rates eliminated.

    Attributes
    ----------
    J_x, J_theta : ImmutableMatrix
        Square (k × k and k × n) for a properly actuated mechanism. ``J_x``
        is with respect to ``output_rates`` (the platform twist for a spatial
        platform, else the rates of the output variables).
    elimination : ImmutableMatrix
        ``N`` (k × m) with ``N J_φ = 0``; the identity when there are no passive joints.
    removed : tuple
        Common row factors divided out after the elimination (where the
        elimination itself degenerates, e.g. a zero-length leg).
    """

    mechanism: "ClosedLoop"
    J_x: sp.ImmutableMatrix
    J_theta: sp.ImmutableMatrix
    elimination: sp.ImmutableMatrix
    output_rates: tuple
    removed: tuple = ()

    @property
    def actuated_rates(self):
        return tuple(q.rate for q in self.mechanism.actuated)

    def relation(self) -> LoopMatrix:
        """The vector ``J_x ẋ + J_θ θ̇`` (zero along every motion); ``lambdify`` takes (variables, ẋ, θ̇)."""
        M = self.J_x * sp.Matrix(self.output_rates) + self.J_theta * sp.Matrix(self.actuated_rates)
        return _loop(M, self.mechanism, "relation", (self.output_rates, self.actuated_rates))

    def _inverse(self, M, what):
        if M.rows != M.cols:
            raise MechanismError(f"{what} is {M.rows}x{M.cols}, not square: the mechanism is not properly actuated")
        if M.is_diagonal():
            return sp.ImmutableMatrix(sp.diag(*[1 / M[i, i] for i in range(M.rows)]))
        if M.rows > 3:
            raise MechanismError(f"{what} is {M.rows}x{M.rows}: invert it numerically (ClosedLoop.lambdify)")
        d = factor_pieces(block_det(sp.Matrix(M)))
        if d == 0:
            raise MechanismError(f"{what} is singular everywhere")
        return sp.ImmutableMatrix(sp.Matrix(M).adjugate().applyfunc(simplify_entry) / d)

    def forward(self) -> LoopMatrix:
        """``-J_x⁻¹ J_θ``: output rates from actuator rates (the input–output map)."""
        M = (-self._inverse(self.J_x, "J_x") * self.J_theta).applyfunc(sp.factor_terms)
        return _loop(M, self.mechanism, "forward")

    def inverse(self) -> LoopMatrix:
        """``-J_θ⁻¹ J_x``: actuator rates from output rates (rows ``[s_iᵀ, (R b_i × s_i)ᵀ]`` for Stewart)."""
        M = (-self._inverse(self.J_theta, "J_theta") * self.J_x).applyfunc(sp.factor_terms)
        return _loop(M, self.mechanism, "inverse")

    def _repr_latex_(self):
        return self.mechanism.to_derivation("jacobian")._repr_latex_()


# ---------------------------------------------------------------------------
# The mechanism
# ---------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class ClosedLoop:
    """A closed-loop mechanism ``F(θ, φ, x) = 0``.

    Parameters
    ----------
    equations : sequence of expressions (or Matrix); each ``= 0``
    actuated, passive, output : sequences of Coordinate
        θ, φ and x. There must be ``len(passive) + len(output)`` equations:
        with the actuators locked, the loop closure fixes φ and x.
    name : str
    parameters : mapping
        Published or illustrative numeric values of the symbolic parameters.
    readings : mapping
        Geometric reading of each singularity type (``{"II": "legs concurrent"}``).
    twist : Matrix, optional
        ``∂F/∂[v; ω]`` (m × 6) for a spatial platform; then ``J_x`` is with
        respect to the twist (see :func:`platform_twist_jacobian`).

    Raises
    ------
    MechanismError
        Wrong number of equations, a variable in two roles or twice, a
        coordinate in the equations that has no role, a declared variable
        that no equation contains.
    """

    equations: sp.ImmutableMatrix
    actuated: tuple
    passive: tuple = ()
    output: tuple = ()
    name: str = "mechanism"
    parameters: Mapping = field(default_factory=dict)
    readings: Mapping = field(default_factory=dict)
    twist: sp.ImmutableMatrix | None = None

    def __post_init__(self):
        try:
            F = sp.ImmutableMatrix(self.equations)
        except (TypeError, ValueError, sp.SympifyError) as exc:
            raise MechanismError(f"equations could not be read as a column of expressions: {exc}") from None
        if F.cols != 1:
            F = sp.ImmutableMatrix(list(F))
        object.__setattr__(self, "equations", F)
        roles = {}
        for role in ("actuated", "passive", "output"):
            seq = as_coordinates(getattr(self, role), role)
            object.__setattr__(self, role, seq)
            for c in seq:
                if c in roles:
                    raise MechanismError(f"variable {c} is declared both {roles[c]} and {role}; a variable has one role")
                roles[c] = role
        if not self.actuated:
            raise MechanismError("a mechanism needs at least one actuated variable")
        want = len(self.passive) + len(self.output)
        if F.rows != want:
            raise MechanismError(
                f"{self.name}: {F.rows} loop-closure equation(s) for {len(self.passive)} passive and "
                f"{len(self.output)} output variable(s); need exactly {want} so that locking the "
                f"{len(self.actuated)} actuator(s) fixes the mechanism")
        present = F.atoms(Coordinate)
        stray = sorted((c for c in present if c not in roles), key=str)
        if stray:
            raise MechanismError(f"coordinate {stray[0]} appears in the equations but is not declared "
                                 "actuated, passive or output")
        unused = [c for c in roles if c not in present]
        if unused:
            raise MechanismError(f"{roles[unused[0]]} variable {unused[0]} appears in no equation")
        if self.twist is not None:
            T = sp.ImmutableMatrix(self.twist)
            if T.rows != F.rows:
                raise MechanismError(f"twist Jacobian has {T.rows} rows for {F.rows} equations")
            object.__setattr__(self, "twist", T)
        object.__setattr__(self, "parameters", dict(self.parameters))
        object.__setattr__(self, "readings", dict(self.readings))

    @property
    def variables(self) -> tuple:
        """θ, then φ, then x."""
        return self.actuated + self.passive + self.output

    @property
    def dof(self) -> int:
        return len(self.actuated)

    @property
    def output_rates(self) -> tuple:
        if self.twist is not None:
            return sp.symbols("v_x v_y v_z omega_x omega_y omega_z", real=True)[: self.twist.cols]
        return tuple(c.rate for c in self.output)

    def subs(self, values: Mapping | None = None) -> "ClosedLoop":
        """The same mechanism with parameter values substituted (default: ``parameters``)."""
        values = dict(self.parameters if values is None else values)
        syms = {s.name: s for s in self.equations.free_symbols}
        rep = {syms.get(k, k) if isinstance(k, str) else k: sp.sympify(v) for k, v in values.items()}
        rep = {k: v for k, v in rep.items() if isinstance(k, sp.Symbol)}
        tw = None if self.twist is None else self.twist.xreplace(rep)
        return ClosedLoop(self.equations.xreplace(rep), self.actuated, self.passive, self.output, self.name,
                          {}, self.readings, tw)

    # -- velocity ---------------------------------------------------------
    def constraint_jacobians(self):
        """``(J_x, J_θ, J_φ)`` = ``∂F/∂x``, ``∂F/∂θ``, ``∂F/∂φ`` (or ``∂F/∂t`` for a twist)."""
        F = sp.Matrix(self.equations)

        def jac(vs):
            if not vs:
                return sp.ImmutableMatrix.zeros(F.rows, 0)
            return sp.ImmutableMatrix(F.jacobian(list(vs)).applyfunc(simplify_entry))

        Jx = self.twist if self.twist is not None else jac(self.output)
        return Jx, jac(self.actuated), jac(self.passive)

    def _elimination(self, C):
        """Left annihilator N of ``C = J_φ`` (k × m), block by block."""
        m, p = C.shape
        if p == 0:
            return sp.ImmutableMatrix.eye(m), [False] * m
        # connected groups of equations that share passive variables
        parent = list(range(m + p))

        def find(i):
            while parent[i] != i:
                parent[i] = parent[parent[i]]
                i = parent[i]
            return i

        for i in range(m):
            for j in range(p):
                if C[i, j] != 0:
                    parent[find(i)] = find(m + j)
        groups = {}
        for i in range(m):
            groups.setdefault(find(i), ([], []))[0].append(i)
        for j in range(p):
            groups.setdefault(find(m + j), ([], []))[1].append(j)
        rows, reduced = [], []
        for eqs, pas in sorted(groups.values(), key=lambda g: (g[0] or [m])[0]):
            if len(eqs) < len(pas):
                names = ", ".join(str(self.passive[j]) for j in pas)
                raise MechanismError(f"passive variables {names} are not fixed by the equations: internal mobility")
            if not pas:
                for i in eqs:
                    r = sp.zeros(1, m)
                    r[i] = 1
                    rows.append(r)
                    reduced.append(False)
                continue
            for S in itertools.combinations(eqs, len(pas)):
                C1 = sp.Matrix(C.extract(list(S), pas))
                d = factor_pieces(block_det(C1))
                if not is_trig_zero(d):
                    break
            else:
                names = ", ".join(str(self.passive[j]) for j in pas)
                raise MechanismError(f"the rates of passive variables {names} are not determined by the loop closure")
            adj = C1.adjugate() if C1.rows > 1 else sp.Matrix([[1]])
            for i in eqs:
                if i in S:
                    continue
                r = sp.zeros(1, m)
                r[i] = d
                coeff = -C.extract([i], pas) * adj
                for a, s in enumerate(S):
                    r[s] = coeff[a]
                rows.append(r.applyfunc(simplify_entry))
                reduced.append(True)
        return sp.ImmutableMatrix(sp.Matrix.vstack(*rows)), reduced

    @cached_property
    def _velocity(self) -> LoopVelocity:
        Jx, Jt, Jp = self.constraint_jacobians()
        N, reduced = self._elimination(Jp)
        if any(reduced):
            A = (N * Jx).applyfunc(simplify_entry).as_mutable()
            B = (N * Jt).applyfunc(simplify_entry).as_mutable()
        else:  # no passive joints: N is the identity
            A, B = sp.Matrix(Jx), sp.Matrix(Jt)
        removed = []
        for i, red in enumerate(reduced):
            if not red:
                continue
            g = sp.gcd_list([e for e in list(A.row(i)) + list(B.row(i)) if e != 0])
            g = sp.factor_terms(g)
            if g.free_symbols and not g.is_positive:
                removed.append(g)
            if g not in (0, 1):
                A[i, :] = A.row(i).applyfunc(lambda e: simplify_entry(sp.cancel(e / g)))
                B[i, :] = B.row(i).applyfunc(lambda e: simplify_entry(sp.cancel(e / g)))
        return LoopVelocity(self, _loop(A, self, "J_x"), _loop(B, self, "J_theta"), N, self.output_rates,
                            tuple(removed))

    def velocity(self) -> LoopVelocity:
        """``J_x ẋ + J_θ θ̇ = 0`` with the passive rates eliminated (cached)."""
        return self._velocity

    def jacobians(self):
        """``(J_x, J_θ)`` of :meth:`velocity`."""
        v = self.velocity()
        return v.J_x, v.J_theta

    # -- singularities ------------------------------------------------------
    def _angles(self):
        trig = self.equations.atoms(sp.sin, sp.cos)
        return [c for c in self.variables if any(t.has(c) for t in trig)]

    def singularities(self, symbolic_limit: int = 3) -> SingularityAnalysis:
        """Types I (``det J_θ = 0``), II (``det J_x = 0``) and III (both), factored.

        ``det J_x`` of a non-diagonal matrix larger than ``symbolic_limit`` is
        not expanded (``det_II`` is ``None`` and type II is empty): evaluate
        :meth:`det_function` ``("II")`` instead.
        """
        v = self.velocity()
        angles = self._angles()

        def det(M):
            if M.rows != M.cols:
                raise MechanismError(f"{self.name}: a {M.rows}x{M.cols} Jacobian has no determinant; "
                                     "the mechanism is not properly actuated")
            if M.rows > symbolic_limit and not M.is_diagonal() and not M.is_lower and not M.is_upper:
                return None
            return factor_pieces(block_det(sp.Matrix(M)))

        dI, dII = det(v.J_theta), det(v.J_x)
        sI, dropI = split_factors(dI, angles)
        sII, dropII = split_factors(dII, angles) if dII is not None else ((), ())
        rd = self.readings
        I = tuple(TypedSingularity("I", (s,), rd.get("I")) for s in sI)
        II = tuple(TypedSingularity("II", (s,), rd.get("II")) for s in sII)
        III = []
        for a in sI:
            for b in sII:
                common = is_trig_zero(a.factor - b.factor) or is_trig_zero(a.factor + b.factor)
                III.append(TypedSingularity("III", (a,) if common else (a, b), rd.get("III")))
        return SingularityAnalysis(I, II, tuple(III), dI, dII, dropI + dropII)

    # -- statics ------------------------------------------------------------
    def actuator_forces(self, wrench, at: Mapping | None = None):
        """Actuator efforts τ that support the wrench ``w`` the platform exerts.

        Convention: ``τᵀ θ̇ = wᵀ t`` (input power = output power), so
        ``τ = -J_θᵀ J_x⁻ᵀ w``. Symbolic for k ≤ 3 (the denominator is
        ``det J_x``: force singularities are type II); with ``at`` (values of
        every variable and free parameter), a numeric least-squares solve that
        also returns the residual ``‖Gᵀ τ - w‖`` (non-zero when ``w`` cannot
        be supported, at a type II singularity).
        """
        v = self.velocity()
        k = v.J_x.rows
        w = sp.Matrix(wrench) if not isinstance(wrench, np.ndarray) else wrench.reshape(-1, 1)
        if w.shape != (k, 1):
            raise MechanismError(f"the wrench must have {k} components (conjugate to {self.output_rates}), "
                                 f"got shape {tuple(w.shape)}")
        if at is None:
            if k > 3:
                raise MechanismError(f"J_x is {k}x{k}: give at= for a numeric solve")
            d = factor_pieces(block_det(sp.Matrix(v.J_x)))
            adjT = sp.Matrix(v.J_x).adjugate().T
            return sp.ImmutableMatrix((-v.J_theta.T * adjT * w).applyfunc(simplify_entry) / d)
        Jx, Jt = (self.lambdify(M, params=None)(self._vector(at)) for M in (v.J_x, v.J_theta))
        G = -np.linalg.solve(Jt, Jx)
        wn = np.asarray(w, dtype=float).ravel()
        tau, *_ = np.linalg.lstsq(G.T, wn, rcond=None)
        return tau, float(np.linalg.norm(G.T @ tau - wn))

    # -- numerics -----------------------------------------------------------
    def _vector(self, values: Mapping):
        by = {str(k): v for k, v in values.items()}
        missing = [str(c) for c in self.variables if str(c) not in by]
        if missing:
            raise MechanismError(f"no value for {', '.join(missing)}")
        return np.array([float(by[str(c)]) for c in self.variables])

    def lambdify(self, expr, args=None, params=None, backend: str = "numpy"):
        """A batch numeric function of ``expr`` (default args: one vector of :attr:`variables`).

        ``expr`` may be ``"J_x"``, ``"J_theta"`` or ``"F"`` (the residuals, a flat vector).

        ``params`` defaults to :attr:`parameters`; see :func:`symkin.lambdify`.
        """
        from ..numeric.dispatch import lambdify

        if isinstance(expr, str):
            expr = {"J_x": self.velocity().J_x, "J_theta": self.velocity().J_theta,
                    "F": list(self.equations)}[expr]
        params = self.parameters if params is None else params
        return lambdify([self.variables] if args is None else args, expr, backend=backend, params=params)

    def det_function(self, kind: str = "II", params=None):
        """``f(q) -> det J`` (``q[..., len(variables)]``) for type ``"I"`` or ``"II"``, by numpy."""
        if kind not in ("I", "II"):
            raise InputError(f"kind must be 'I' or 'II', not {kind!r}")
        f = self.lambdify(self.velocity().J_theta if kind == "I" else self.velocity().J_x, params=params)
        return lambda q: np.linalg.det(f(np.asarray(q, dtype=float)))

    @cached_property
    def _numeric(self):
        F = sp.Matrix(self.equations)
        return (self.lambdify(F), self.lambdify(F.jacobian(list(self.variables))))

    def solve(self, known: Mapping, guess: Mapping, tol: float = 1e-12, maxiter: int = 50) -> dict:
        """Solve the loop closure numerically (Newton) for the variables not in ``known``.

        Returns ``{name: value}`` for every variable. Uses :attr:`parameters`.

        Raises
        ------
        MechanismError
            If the counts do not match or Newton does not converge.
        """
        known = {str(k): float(v) for k, v in known.items()}
        guess = {str(k): float(v) for k, v in guess.items()}
        names = [str(c) for c in self.variables]
        unknown = [i for i, n in enumerate(names) if n not in known]
        if len(unknown) != self.equations.rows:
            raise MechanismError(f"{len(unknown)} unknowns for {self.equations.rows} equations; "
                                 f"give {self.dof} known values")
        q = self._vector({**guess, **known})
        f, df = self._numeric
        r = f(q).ravel()
        for _ in range(maxiter):
            r = f(q).ravel()
            step = np.linalg.lstsq(df(q)[:, unknown], -r, rcond=None)[0]
            q[unknown] += step
            if np.max(np.abs(r)) < tol:  # converged: the step just taken polishes to full precision
                return dict(zip(names, q.tolist()))
        raise MechanismError(f"{self.name}: the loop closure did not converge from the guess (|F| = {np.max(np.abs(r)):.3g})")

    # -- documents ----------------------------------------------------------
    def to_derivation(self, what: str = "all"):
        """A :class:`symkin.Derivation` of the constraints, Jacobians and/or singularities."""
        from ..report.loop_documents import derivation

        return derivation(self, what)

    def _repr_latex_(self):
        return self.to_derivation("jacobian")._repr_latex_()

    def __repr__(self):
        return (f"<ClosedLoop {self.name}: {len(self.actuated)} actuated, {len(self.passive)} passive, "
                f"{len(self.output)} output>")

    # -- legs ---------------------------------------------------------------
    @classmethod
    def from_legs(cls, legs: Sequence, platform_points: Sequence, position: Sequence, actuated: Sequence,
                  orientation: Sequence = (), euler: str = "ZYX", bases: Sequence | None = None,
                  name: str = "parallel", parameters: Mapping | None = None, readings: Mapping | None = None):
        """Loop closure of serial legs whose tips meet platform points: ``tip_i(q_i) = p + R b_i``.

        Parameters
        ----------
        legs : sequence of SerialChain
            Leg i's tip is the origin of its last frame, in the leg's base frame.
        platform_points : sequence of 2- or 3-vectors ``b_i`` in the platform frame
            2-vectors: a planar mechanism (the plane z = 0); 3-vectors: spatial.
        position : the platform's position coordinates (2 or 3 Coordinates)
        actuated : the actuated leg coordinates; every other leg coordinate is passive
        orientation : () (a point platform), one angle (planar) or three Euler angles (spatial)
        bases : optional sequence of 4×4 transforms or translations placing each leg's base

        Raises
        ------
        MechanismError
            Legs and points in different numbers, a leg that is not a chain,
            a tip that leaves the plane, a point of the wrong size, a
            coordinate in two legs or roles, the wrong number of equations.
        """
        return legs_loop(cls, legs, platform_points, position, actuated, orientation, euler, bases, name,
                          parameters, readings)

public(ClosedLoop)  # symkin.ClosedLoop: reprs and pickles name no internal module
