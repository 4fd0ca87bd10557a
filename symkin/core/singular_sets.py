r"""Singular sets: where a determinant (or a set of minors) vanishes.

* :class:`Singularity` — one factor of a determinant with the condition
  that makes it vanish and, where the factor depends on a single angle, the
  values of that angle in ``(-π, π]``.
* :class:`SingularFamily` — a conjunction of conditions (``s_2 = 0`` *and*
  ``θ_4 = 0``), the shape a singular set of a redundant arm takes.
* :class:`SingularSet` — what :func:`symkin.singularities` returns for serial
  chains and closed loops alike: a sequence of the above together with the
  task rows, the factored determinant, the factors dropped because they
  can never vanish, and whether the list is the whole set.
* :func:`never_zero` — the test that drops such factors (``1 + l_2^2 s_2^2``,
  ``d_3^2 + 1``, declared-positive lengths).
* determinants that stay in factored form, shared by serial and
  closed-loop analyses, are in :mod:`symkin.core.determinants`.

References
----------
Ghosal, lecture 19, outline: singularities in the velocity domain
(``det J = 0``) and in the force domain.

Examples
--------
>>> from sympy import sin, cos, Symbol
>>> from symkin.core.singular_sets import singular_conditions
>>> b = Symbol("beta", real=True)
>>> [s.condition for s in singular_conditions(-2*sin(b))]
[Eq(sin(beta), 0)]
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import sympy as sp

from .determinants import block_det, factor_pieces, maximal_minors  # noqa: F401 (moved there; importable here)
from .vanishing import canonical_factor, factors_of, never_zero  # noqa: F401 (factors_of: importable here)
from .simplification import MAX_SIMPLIFY_OPS, check_size
from ..errors import InputError
from ..lazy import public

__all__ = ["Singularity", "Conjunction", "SingularFamily", "SingularSet", "singular_conditions", "split_factors",
           "never_zero", "factors_of"]

#: Tolerance of :meth:`Singularity.holds`: ``|f| ≤ tol · max(‖∇f‖, Σ|terms|)``.
HOLD_TOL = 1e-8


# ---------------------------------------------------------------------------
# Numeric evaluation of a condition
# ---------------------------------------------------------------------------

@functools.lru_cache(maxsize=4096)
def _numeric(f: sp.Expr):
    """``(symbols, value, scale, gradient)`` of ``f`` as plain-float functions.

    ``scale`` is the sum of the magnitudes of the terms (0 for one term),
    ``gradient`` the list of partial derivatives in every free symbol.
    """
    syms = tuple(sorted(f.free_symbols, key=sp.default_sort_key))
    terms = sp.Add.make_args(sp.expand(f)) if f.is_Add else (f,)
    scale = sp.Add(*[sp.Abs(t) for t in terms]) if len(terms) > 1 else sp.S.Zero
    grad = [sp.diff(f, x) for x in syms]
    return (syms, sp.lambdify(syms, f, "math"), sp.lambdify(syms, scale, "math"),
            sp.lambdify(syms, grad, "math"))


def _values_for(syms, values: Mapping):
    by_name = {str(k): v for k, v in values.items()}
    out = []
    for s in syms:
        if s in values:
            out.append(float(values[s]))
        elif str(s) in by_name:
            out.append(float(by_name[str(s)]))
        else:
            raise KeyError(f"no value for {s}")
    return out


def _holds(f, values, tol):
    """``|f| ≤ tol · max(‖∇f‖, Σ|terms|)``: within ``tol`` of the zero set, or cancelling to ``tol``."""
    syms, fv, sv, gv = _numeric(f)
    x = _values_for(syms, values)
    val = abs(fv(*x))
    if val == 0.0:
        return True
    return val <= tol * max(math.hypot(*gv(*x)) if syms else 0.0, sv(*x))


# ---------------------------------------------------------------------------
# Conditions
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class Singularity:
    """One vanishing factor of a determinant.

    Attributes
    ----------
    factor : sympy.Expr
        An irreducible factor of the determinant (sign and constants removed).
    multiplicity : int
        Its power in the factored determinant.
    variables : tuple of Symbol
        The free symbols of ``factor`` (joint variables and parameters).
    values : sympy.Set or None
        For a factor in one variable, its roots in ``(-π, π]`` (angles) as a
        SymPy set; ``None`` otherwise.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.singular_sets import Singularity
    >>> t = sp.Symbol("theta_2", real=True)
    >>> s = Singularity(sp.sin(t), 1, (t,), sp.FiniteSet(0, sp.pi))
    >>> str(s), s.holds({t: 0.0}), s.holds({"theta_2": 1.0})
    ('sin(theta_2) = 0  (theta_2 = 0, pi)', True, False)
    """

    factor: sp.Expr
    multiplicity: int
    variables: tuple
    values: object = None

    @property
    def condition(self) -> sp.Eq:
        """The condition ``factor = 0`` as a SymPy equation."""
        return sp.Eq(self.factor, 0)

    @property
    def conditions(self) -> tuple:
        """``(self,)``: a single condition is a conjunction of one."""
        return (self,)

    @property
    def is_design(self) -> bool:
        """Whether the factor has no joint variable: a condition on the design (``a_2 = 0``), singular everywhere.

        Joint variables are :class:`~symkin.core.coordinates.Coordinate`
        symbols (:func:`symkin.core.condition_roots.joint_variables`); any
        other symbol is a constant parameter of the design.

        Examples
        --------
        >>> import sympy as sp
        >>> from symkin import coordinates
        >>> from symkin.core.singular_sets import Singularity
        >>> t5, = coordinates("theta_5")
        >>> a2 = sp.Symbol("a_2")
        >>> Singularity(a2, 1, (a2,)).is_design, Singularity(sp.sin(t5), 1, (t5,)).is_design
        (True, False)
        """
        from .condition_roots import joint_variables

        return not joint_variables(self.factor)

    @property
    def solution(self):
        """``(joint variable, roots)`` where the factor has one joint variable, else ``None``.

        ``a_3 s_3 + d_4 c_3`` gives ``(θ_3, (atan2(−d_4, a_3), atan2(−d_4, a_3) + π))``; see
        :func:`symkin.core.condition_roots.condition_roots`.

        ``roots`` is a tuple (angles in ``(-π, π]``); ``None`` for a design
        condition or a factor in several joint variables.

        Examples
        --------
        >>> import sympy as sp
        >>> from symkin import coordinates
        >>> from symkin.core.singular_sets import Singularity
        >>> t2, t3 = coordinates("theta_2 theta_3")
        >>> a3, d4 = sp.symbols("a_3 d_4", positive=True)
        >>> Singularity(a3 * sp.sin(t3) + d4 * sp.cos(t3), 1, (t3, a3, d4)).solution
        (theta_3, (atan2(-d_4, a_3), atan2(-d_4, a_3) + pi))
        >>> Singularity(sp.sin(t2 + t3), 1, (t2, t3)).solution is None
        True
        """
        from .condition_roots import condition_roots

        return condition_roots(self.factor)

    def holds(self, values: Mapping, tol: float = HOLD_TOL) -> bool:
        """Whether the condition holds numerically at ``values`` (symbol or name → number).

        ``|factor| ≤ tol · max(‖∇factor‖, Σ|terms|)``: the configuration is
        within about ``tol`` of the zero set (first order), or the terms
        cancel to a relative ``tol``. ``values`` must give every symbol of
        the factor (joint variables and parameters).
        """
        return _holds(self.factor, values, tol)

    def _solved(self) -> str | None:
        if (self.values is not None and isinstance(self.values, sp.FiniteSet) and len(self.variables) == 1
                and self.factor != self.variables[0]):
            return ", ".join(sp.sstr(v) for v in self.values)
        return None

    def __str__(self) -> str:
        text = f"{self.factor} = 0"
        vals = self._solved()
        if vals is not None:
            text += f"  ({self.variables[0]} = {vals})"
        return text

    def latex(self) -> str:
        r"""The condition in the lecture's notation, e.g. ``s_{2} = 0 \quad (\theta_{2} = 0, \pi)``."""
        from .latex import latex

        text = f"{latex(self.factor)} = 0"
        if self._solved() is not None:
            vals = ", ".join(latex(v) for v in self.values)
            text += r" \quad (%s = %s)" % (latex(self.variables[0]), vals)
        return text

    def _lecture_latex(self) -> str:
        return self.latex()

    def _repr_latex_(self) -> str:
        """Jupyter's display: :meth:`latex` as display math."""
        return "$$%s$$" % self.latex()


class Conjunction:
    """What a conjunction of conditions can do: the base of :class:`SingularFamily` and of closed-loop types.

    Subclasses have a ``conditions`` tuple of :class:`Singularity`.
    """

    conditions: tuple

    @property
    def condition(self):
        """The conjunction as a SymPy ``And`` of equations (an ``Eq`` for one)."""
        return sp.And(*[c.condition for c in self.conditions])

    @property
    def variables(self) -> tuple:
        return tuple(sorted({v for c in self.conditions for v in c.variables}, key=sp.default_sort_key))

    def holds(self, values: Mapping, tol: float = HOLD_TOL) -> bool:
        """Whether every condition holds numerically at ``values``."""
        return all(c.holds(values, tol) for c in self.conditions)

    def latex(self) -> str:
        return r" \;\wedge\; ".join(c.latex() for c in self.conditions)

    def _lecture_latex(self) -> str:
        return self.latex()

    def _repr_latex_(self) -> str:
        """Jupyter's display: :meth:`latex` as display math."""
        return "$$%s$$" % self.latex()


@dataclass(frozen=True)
class SingularFamily(Conjunction):
    """A conjunction of conditions that together make the task rows lose rank.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.singular_sets import Singularity, SingularFamily
    >>> a, b = sp.symbols("theta_2 theta_4", real=True)
    >>> fam = SingularFamily((Singularity(sp.sin(a), 1, (a,)), Singularity(b, 1, (b,))), "axes 1, 3, 5 collinear")
    >>> str(fam), fam.holds({a: 0, b: 0}), fam.holds({a: 0, b: 1})
    ('sin(theta_2) = 0 and theta_4 = 0  [axes 1, 3, 5 collinear]', True, False)
    """

    conditions: tuple
    reading: str | None = None

    def __str__(self) -> str:
        text = " and ".join(str(c) for c in self.conditions)
        return text + (f"  [{self.reading}]" if self.reading else "")


#: What to do where a singular set is too large to derive in closed form.
NUMERIC_SEARCH = ("look for singular configurations numerically instead: the smallest singular value or the "
                  "manipulability (symkin.kinematics.statics.manipulability) of "
                  "chain.jacobian(form='program').lambdify() at sampled configurations, e.g. over a grid with "
                  "symkin.numeric.sweep.sweep")


def size_refusal(exc, name: str = "", stage: str | None = None):
    """The singular set's :class:`~symkin.SizeLimitError`: the stage that stopped, and the numeric search instead.

    Examples
    --------
    >>> from symkin import SizeLimitError
    >>> from symkin.core.singular_sets import size_refusal
    >>> e = size_refusal(SizeLimitError("simplification: 9000 operations; derive the program form instead"),
    ...                  "arm: ", "the determinant")
    >>> str(e)[:95]
    'arm: the singular set is not derived in closed form (the determinant: simplification: 9000 oper'
    """
    from ..errors import SizeLimitError

    detail = str(exc).split("; derive the program form instead")[0]
    where = f"{stage}: " if stage else ""
    return SizeLimitError(f"{name}the singular set is not derived in closed form ({where}{detail}); {NUMERIC_SEARCH}")


def split_factors(det, angles=None, factored: bool = False) -> tuple[tuple, tuple]:
    """``(conditions, dropped)``: the vanishing factors of ``det`` and those that cannot vanish.

    Parameters
    ----------
    det : sympy.Expr
        A determinant (already compact: factoring is fast on compact forms).
    angles : iterable of Symbol, optional
        Symbols to be solved for in ``(-π, π]`` when a factor depends on one
        of them only. Defaults to every free symbol.
    factored : bool
        ``det`` is already a product of irreducible factors (the output of
        :func:`symkin.core.determinants.factor_pieces`): read them off instead of factoring again.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.singular_sets import split_factors
    >>> l1, l2, t2 = sp.symbols("l_1 l_2 theta_2", real=True)
    >>> cond, dropped = split_factors(l1**2*(l2**2*sp.sin(t2)**2 + 1), [t2])
    >>> [str(s) for s in cond], dropped
    (['l_1 = 0'], (l_2**2*sin(theta_2)**2 + 1,))
    """
    det = sp.sympify(det)
    if det == 0:
        return (Singularity(sp.S.Zero, 1, (), None),), ()
    angles = set(det.free_symbols if angles is None else angles)
    if not factored:
        check_size(det, "factoring", MAX_SIMPLIFY_OPS)
    factors = factors_of(det) if factored else sp.factor_list(det)[1]
    out, dropped = [], []
    for f, m in factors:
        f = canonical_factor(f)
        if not f.free_symbols:
            continue
        if never_zero(f):
            dropped.append(f)
            continue
        vars_ = tuple(sorted(f.free_symbols, key=sp.default_sort_key))
        values = None
        if len(vars_) == 1 and vars_[0] in angles:
            try:
                values = sp.solveset(f, vars_[0], sp.Interval.Lopen(-sp.pi, sp.pi))
            except (NotImplementedError, ValueError):
                values = None
        out.append(Singularity(f, int(m), vars_, values))
    out.sort(key=lambda s: sp.default_sort_key(s.factor))
    return tuple(out), tuple(sorted(dropped, key=sp.default_sort_key))


def singular_conditions(det, angles=None) -> tuple[Singularity, ...]:
    """Factor ``det`` and list the conditions under which it vanishes.

    Factors that can never vanish (:func:`never_zero`) are left out; use
    :func:`split_factors` to see them.

    Returns
    -------
    tuple of Singularity
        Constant factors and sign dropped; empty if ``det`` never vanishes.

    Examples
    --------
    >>> from sympy import symbols, sin, cos
    >>> from symkin.core.singular_sets import singular_conditions
    >>> l1, l2, t2 = symbols("l_1 l_2 theta_2", real=True)
    >>> [str(s) for s in singular_conditions(l1*l2*sin(t2), [t2])]
    ['l_1 = 0', 'l_2 = 0', 'sin(theta_2) = 0  (theta_2 = 0, pi)']
    """
    return split_factors(det, angles)[0]


# ---------------------------------------------------------------------------
# The set
# ---------------------------------------------------------------------------

class SingularSet(Sequence):
    r"""Where a Jacobian's task rows lose rank: conditions, and how they were found.

    A sequence of :class:`Singularity` (each alone makes the rank drop) and
    :class:`SingularFamily` items (conjunctions), in that order.

    Attributes
    ----------
    task : tuple of str
        The rows whose rank was analysed (``("v_x", "v_y")``); for a closed
        loop the Jacobians' names.
    method : str
        ``"det"`` (square task rows), ``"gram"`` (``det(JᵀJ)`` of a
        deficient J), ``"minors"`` (maximal minors of a redundant J),
        ``"types"`` (Gosselin–Angeles types of a closed loop).
    determinant : sympy.Expr or tuple or None
        The factored determinant, or the tuple of factored maximal minors.
    dropped : tuple of sympy.Expr
        Factors of the determinant that can never vanish (see
        :func:`never_zero`), left out of the conditions.
    exact : bool
        ``True`` when the items are the whole set (a factored determinant); ``False`` for a
        redundant arm, where the set is the common zero set of the minors and the items are the
        families derived in closed form (each singular; :meth:`minor_values` tests the rest).
    description : str
        One line saying what was taken: the rows, and the frame they are
        described in (``in frame 2``) when their determinant differs from
        that of the same rows of ``{}^0J``.
    frame : int or None
        The frame whose axes the task rows are components along (None for
        a plain matrix or a closed loop).
    untried : tuple of Singularity
        Factors of the minors no family was tried through (``costly_roots``).

    Examples
    --------
    >>> from symkin import robots
    >>> s = robots.planar_2r().singularities()
    >>> s.task, [str(c) for c in s]
    (('v_x', 'v_y'), ['sin(theta_2) = 0  (theta_2 = 0, pi)'])
    >>> s.determinant
    l_1*l_2*sin(theta_2)
    """

    untried = ()   # (instances pickled before it existed)

    def __init__(self, items=(), *, task=(), method="det", determinant=None, dropped=(), exact=True,
                 description="", minors=None, frame=None, untried=()):
        self._items = tuple(items)
        self.untried = tuple(untried)
        self.task = tuple(task)
        self.method = method
        self.determinant = determinant
        self.dropped = tuple(dropped)
        self.exact = exact
        self.description = description
        self.minors = minors
        self.frame = frame

    # -- sequence -------------------------------------------------------------
    def __getitem__(self, i):
        return self._items[i]

    def __len__(self):
        return len(self._items)

    def __eq__(self, other):
        if isinstance(other, SingularSet):
            return self._items == other._items and self.task == other.task
        if isinstance(other, (tuple, list)):
            return self._items == tuple(other)
        return NotImplemented

    __hash__ = None

    @property
    def conditions(self) -> tuple:
        """The single conditions (each one alone is singular)."""
        return tuple(s for s in self._items if isinstance(s, Singularity))

    @property
    def families(self) -> tuple:
        """The conjunctions (redundant arms, closed-loop type III)."""
        return tuple(s for s in self._items if not isinstance(s, Singularity))

    # -- numbers --------------------------------------------------------------
    def contains(self, values: Mapping, tol: float = HOLD_TOL) -> bool:
        """Whether some listed condition or family holds at ``values`` (numerically)."""
        return any(s.holds(values, tol) for s in self._items)

    def minor_values(self, values: Mapping):
        """The maximal minors evaluated at ``values`` (redundant arms), as floats."""
        if self.minors is None:
            raise InputError(f"this singular set was found by {self.method!r}; it has no minors")
        out = []
        for m in self.minors:
            syms, fv, _, _ = _numeric(sp.sympify(m))
            out.append(float(fv(*_values_for(syms, values))))
        return out

    # -- display --------------------------------------------------------------
    def __str__(self) -> str:
        lines = [self.description or f"singular set ({self.method})"]
        lines += [f"  {s}" for s in self._items] or ["  (none: the task rows never lose rank)"]
        if self.dropped:
            lines.append("  dropped (never zero): " + ", ".join(sp.sstr(d) for d in self.dropped))
        if not self.exact:
            lines.append("  (the listed families are singular; the whole set is where all minors vanish)")
        lines += [f"  not tried: families through {sp.sstr(c.factor)} = 0" for c in self.untried]
        return "\n".join(lines)

    def __repr__(self) -> str:
        items = "; ".join(str(s) for s in self._items) or "none"
        return f"<SingularSet of {', '.join(self.task) or '?'} by {self.method}: {items}>"

    def _lecture_latex(self) -> str:
        """One condition (or family) a line, in a ``gathered`` block (no delimiters)."""
        rows = [s.latex() for s in self._items] or [r"\text{none: the task rows never lose rank}"]
        return r"\begin{gathered} %s \end{gathered}" % r" \\ ".join(rows)

    def _repr_latex_(self) -> str:
        return "$$%s$$" % self._lecture_latex()

public(SingularFamily, SingularSet, Singularity, singular_conditions)  # symkin.SingularFamily …: reprs and pickles name no internal module
