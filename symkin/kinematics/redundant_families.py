r"""Closed-form families of a redundant Jacobian's singular set.

A redundant task matrix ``A`` (m × n, n > m) loses rank where *all* its
maximal minors vanish together. That set has no common factor in general
(the Panda's seven 6 × 6 minors share none), so a list of factors is
empty although the set is not. This module finds its families that can be
stated in closed form: minimal conjunctions of joint values
(``sin θ_2 = 0`` and ``θ_4 = 0`` — joints 1, 3 and 5 collinear) under which
``A`` is rank-deficient for *every* value of the other joints.

How: the candidate values of each joint are the roots of the minors'
one-variable factors and the axis-aligning values ``0, ±π/2, π`` (``0``
for a prismatic joint). In a task matrix past :data:`MAX_IRRATIONAL_OPS`
operations, a factor of a turning joint gives its roots only if all of them
are rational multiples of π, whose sines and cosines are exact short
numbers: a root such as ``θ_4 = -atan(32551/77027)`` (a URDF arm's offset
link) makes every substituted entry a quadratic irrational, and the proof
of a family through it took 5-50 s each (minutes for a 7-axis arm).
:func:`costly_roots` names the factors left out, so that the singular set
can say so. Conjunctions of up to ``depth`` of them are
screened numerically (random values of the other joints; numeric rank of
``A``), smallest first, and each survivor is **proved** symbolically: the
values are substituted into ``A`` and every maximal minor of the result is
shown to be identically zero (exact trigonometric zero test). Where all the
roots of a factor (``θ_2 ∈ {0, π}``) give families, they are merged into
the factor's condition (``sin θ_2 = 0``).

The result is a list of sufficient conditions, each exact; the singular
set may contain more (it is the common zero set of the minors, which
:class:`symkin.core.singular_sets.SingularSet` keeps for numeric membership tests).

References
----------
Ghosal, lecture 19, outline (singularities in the velocity domain); for the
structure of redundant singular sets, the rank-deficiency of all maximal
minors (Cauchy–Binet: ``det(A Aᵀ) = Σ minors²``).

Examples
--------
>>> import sympy as sp
>>> from symkin import robots
>>> from symkin.kinematics.redundant_families import redundant_families
>>> ch = robots.planar_3r()
>>> J = ch.jacobian(task=("v_x", "v_y"))
>>> [str(f) for f in redundant_families(J.matrix, ch.coordinates, ch.parameters)]
['sin(theta_2) = 0  (theta_2 = 0, pi) and sin(theta_3) = 0  (theta_3 = 0, pi)  [rank 1 of 2]']
"""

from __future__ import annotations

import functools
import itertools

import numpy as np
import sympy as sp

from ..core.simplification import is_trig_zero
from ..core.determinants import block_det
from ..core.operations import count_ops
from ..core.singular_sets import Singularity, SingularFamily

__all__ = ["redundant_families", "costly_roots"]

#: Singular-value ratio below which a numeric task matrix counts as rank-deficient.
RANK_TOL = 1e-9
#: Largest task matrix (operations over its entries) whose families are also tried through roots that are no
#: rational multiple of π. The catalogue's 7-axis task rows have 250-292 operations and no such roots; the
#: xArm7's (464) have them, and each proof through one took 5-50 s.
MAX_IRRATIONAL_OPS = 200
_ANGLES = (sp.S.Zero, sp.pi / 2, sp.pi, -sp.pi / 2)


def _numeric_matrix(A, coords, params):
    """``f(Q) -> (k, m, n)`` with parameters at their values (random positive where none)."""
    from ..numeric.dispatch import lambdify

    rng = np.random.default_rng(20261216)
    by_name = {str(k): v for k, v in (params or {}).items()}
    values = {}
    for s in sorted(A.free_symbols - set(coords), key=sp.default_sort_key):
        values[s] = by_name[str(s)] if str(s) in by_name else sp.Float(rng.uniform(0.3, 1.3))
    return lambdify([coords], A, params=values)


def _rank_deficient(mats) -> bool:
    s = np.linalg.svd(mats, compute_uv=False)
    return bool(np.all(s[:, -1] <= RANK_TOL * np.maximum(s[:, 0], 1e-300)))


def _rank_reading(mat) -> str:
    s = np.linalg.svd(mat, compute_uv=False)
    r = int(np.sum(s > RANK_TOL * s[0]))
    return f"rank {r} of {mat.shape[0]}"


def _proved(A, rep) -> bool:
    """Every maximal minor of ``A`` with ``rep`` substituted is identically zero."""
    B = sp.Matrix(A.xreplace(rep))
    m, n = B.shape
    for cols in itertools.combinations(range(n), m):
        if not is_trig_zero(block_det(B.extract(list(range(m)), list(cols)))):
            return False
    return True


def _one_variable_roots(coords, angles, minor_factors):
    """``[(factor, q, values)]``: the one-variable factors of the minors with at most four roots, and the roots."""
    out = []
    for f in sorted(set(minor_factors), key=sp.default_sort_key):  # the same order in every process
        syms = f.free_symbols & set(coords)
        if len(syms) != 1 or f.free_symbols - syms:
            continue
        (q,) = syms
        vals = _roots(f, q, q in angles)
        if vals is not None:
            out.append((f, q, vals))
    return out


@functools.lru_cache(maxsize=1024)
def _roots(f, q, angle: bool):
    """The at most four roots of ``f`` in ``q`` ((-π, π] for an angle), or None; kept, as the families and
    :func:`costly_roots` both ask for the same factors."""
    try:
        vals = sp.solveset(f, q, sp.Interval.Lopen(-sp.pi, sp.pi) if angle else sp.S.Reals)
    except (NotImplementedError, ValueError):
        return None
    return vals if isinstance(vals, sp.FiniteSet) and 0 < len(vals) <= 4 else None


def _exact_angle(v) -> bool:
    """Whether ``v`` is a rational multiple of π (sine and cosine exact and short)."""
    return (v / sp.pi).is_Rational is True


def costly_roots(A, coords, minor_factors, angles=None) -> tuple:
    """The one-variable factors whose roots :func:`redundant_families` does not try on ``A``.

    In a task matrix past :data:`MAX_IRRATIONAL_OPS` operations, a factor
    of a turning joint with a root that is not a rational multiple of π
    (an ``atan`` of a URDF's offsets, a nested radical) is left out, all
    its roots with it: the exact proof of a family through such a root
    substitutes quadratic irrationals into every entry and took minutes for
    a 7-axis arm.

    Returns
    -------
    tuple of Singularity
        The factor with its roots, one per factor left out.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.kinematics.redundant_families import costly_roots
    >>> t = sp.Symbol("theta_4")
    >>> f = 3*sp.sin(t) + 4*sp.cos(t)
    >>> costly_roots(sp.Matrix([[f, sp.sin(t)]]), [t], [f, sp.sin(t)])   # small: every root is tried
    ()
    >>> big = sp.Matrix([[f, sum(sp.sin(k*t) for k in range(1, 90))]])
    >>> [str(c) for c in costly_roots(big, [t], [f, sp.sin(t)])]
    ['3*sin(theta_4) + 4*cos(theta_4) = 0  (theta_4 = -atan(4/3), pi - atan(4/3))']
    """
    if not _exact_only(A):
        return ()
    coords = tuple(coords)
    angles = set(coords) if angles is None else set(angles)
    return tuple(Singularity(f, 1, (q,), vals) for f, q, vals in _one_variable_roots(coords, angles, minor_factors)
                 if q in angles and not all(_exact_angle(v) for v in vals))


def _exact_only(A) -> bool:
    """Whether families of ``A`` are tried only through roots that are rational multiples of π."""
    return count_ops(sp.ImmutableMatrix(A)) > MAX_IRRATIONAL_OPS


def _candidates(coords, angles, minor_factors, exact_only=False):
    """Candidate values per joint: roots of one-variable factors (exact ones only if asked), axis-aligning values."""
    roots = {q: [] for q in coords}
    sources = {}
    for f, q, vals in _one_variable_roots(coords, angles, minor_factors):
        if exact_only and q in angles and not all(_exact_angle(v) for v in vals):
            continue   # costly_roots: left out (see the module's notes)
        sources.setdefault(q, []).append(Singularity(f, 1, (q,), vals))
        roots[q] += [v for v in vals if v not in roots[q]]
    for q in coords:
        if q in angles:
            for f in (sp.sin(q), sp.cos(q)):
                if not any(s.factor == f for s in sources.get(q, [])):
                    vals = sp.solveset(f, q, sp.Interval.Lopen(-sp.pi, sp.pi))
                    sources.setdefault(q, []).append(Singularity(f, 1, (q,), vals))
        extra = _ANGLES if q in angles else (sp.S.Zero,)
        roots[q] += [v for v in extra if v not in roots[q]]
    return roots, sources


def _merge(found, sources):
    """Replace a joint value by its factor's condition where every combination is a found family.

    ``{θ_2 = 0, θ_4 = 0}`` and ``{θ_2 = π, θ_4 = 0}`` become ``sin θ_2 = 0 and
    θ_4 = 0``; a merge is kept only if the whole product of the merged value
    sets is covered by proved families.
    """
    def covered(combo):
        return any(all(combo.get(q) == v for q, v in f.items()) for f in found)

    out, seen = [], set()
    for fam in found:
        choice = {q: (None, (v,)) for q, v in fam.items()}  # q -> (condition or None, values)
        for q in sorted(fam, key=sp.default_sort_key):
            for s in sources.get(q, []):
                if fam[q] not in s.values or len(s.values) < 2:
                    continue
                trial = dict(choice)
                trial[q] = (s, tuple(s.values))
                keys = list(trial)
                if all(covered(dict(zip(keys, vals)))
                       for vals in itertools.product(*[trial[k][1] for k in keys])):
                    choice = trial
                    break
        conds = tuple(c if c is not None else Singularity(q - vals[0], 1, (q,), sp.FiniteSet(vals[0]))
                      for q, (c, vals) in sorted(choice.items(), key=lambda kv: sp.default_sort_key(kv[0])))
        key = tuple(str(c) for c in conds)
        if key not in seen:
            seen.add(key)
            out.append(conds)
    return out


def redundant_families(A, coords, params=None, minor_factors=(), depth: int = 3, samples: int = 6,
                       angles=None) -> tuple:
    """Minimal closed-form families on which a redundant ``A`` loses rank.

    Parameters
    ----------
    A : Matrix (m × n, n > m)
        The task rows of a Jacobian.
    coords : sequence of Symbol
        The joint variables (columns).
    params : mapping, optional
        Values of the other symbols for the numeric screening (random
        positive values where none is given); the proof is symbolic.
    minor_factors : iterable of Expr
        Factors of the minors; their one-variable roots are candidate values.
    depth : int
        Largest number of joint values in a conjunction.
    samples : int
        Random configurations per numeric screening.
    angles : set of Symbol, optional
        The coordinates that are angles (of joints that turn: their values
        are taken in (-π, π]); default all of them.

    Returns
    -------
    tuple of SingularFamily
        Each proved: the minors vanish identically on it.
    """
    A = sp.ImmutableMatrix(A)
    coords = tuple(coords)
    angles = set(coords) if angles is None else set(angles)
    evaluate = _numeric_matrix(A, coords, params)
    roots, sources = _candidates(coords, angles, minor_factors, _exact_only(A))
    rng = np.random.default_rng(7)
    atoms = [(q, v) for q in coords for v in roots[q]]
    found: list[dict] = []
    for size in range(1, depth + 1):
        for combo in itertools.combinations(atoms, size):
            qs = [q for q, _ in combo]
            if len(set(qs)) != size:
                continue
            fam = dict(combo)
            if any(all(fam.get(q) == v for q, v in f.items()) for f in found):
                continue  # contains a smaller family
            Q = rng.uniform(-np.pi, np.pi, (samples, len(coords)))
            for q, v in fam.items():
                Q[:, coords.index(q)] = float(v)
            if not _rank_deficient(evaluate(Q)):
                continue
            if _proved(A, fam):
                found.append(fam)
    families = []
    for conds in _merge(found, sources):
        rep = {c.variables[0]: next(iter(c.values)) for c in conds}
        Q = rng.uniform(-np.pi, np.pi, (1, len(coords)))
        for q, v in rep.items():
            Q[0, coords.index(q)] = float(v)
        families.append(SingularFamily(tuple(conds), _rank_reading(evaluate(Q)[0])))
    return tuple(sorted(families, key=lambda f: (len(f.conditions), str(f))))
