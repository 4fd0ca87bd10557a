"""Fast, targeted trigonometric simplification.

SymPy's ``simplify`` and ``trigsimp`` search through many rewrite rules and
take seconds to minutes on a manipulator's matrices. Kinematic expressions
are far more regular: sums of products of sines and cosines of the joint
angles, multiplied by rates and link lengths. This module exploits that.

:func:`trig_reduce` computes the normal form of such a polynomial modulo the
Pythagorean identities ``sin²x + cos²x = 1``: in sparse polynomial
arithmetic (``sympy.polys.rings``, far faster than ``expand``) it divides by
``sin²x + cos²x - 1``, so every ``sin(x)**n`` with ``n ≥ 2`` becomes
``sin(x)**(n % 2) * (1 - cos(x)**2)**(n // 2)``. The normal form is unique, so two expressions are equal
as trigonometric polynomials exactly when their normal forms are identical,
and any expression whose true value is multilinear in ``(cos x, sin x)``
(every angular velocity built from elementary rotations is) comes out in
exactly that multilinear, product form.

Examples
--------
>>> from sympy import symbols, sin, cos
>>> from symkin.core.simplification import trig_reduce
>>> a, b = symbols("a b", real=True)
>>> trig_reduce(sin(a)**2*cos(b) + cos(a)**2*cos(b))
cos(b)
"""

from __future__ import annotations

import sympy as sp
from sympy.polys.polyerrors import CoercionFailed, GeneratorsError, PolynomialError
from sympy.polys.rings import ring

from .operations import count_ops
from .coordinates import Coordinate
from ..errors import InputError
from ..lazy import public

__all__ = ["trig_reduce", "trig_reduce_matrix", "simplify", "simplify_with", "CHAIN", "is_trig_zero", "trig_equal", "cse", "count_ops_cse"]


def _trig_generators(expr: sp.Expr) -> tuple[list, int]:
    """Generators (sin x, cos x for each argument x, then the other symbols)."""
    args = sorted({f.args[0] for f in expr.atoms(sp.sin, sp.cos)}, key=sp.default_sort_key)
    gens: list = []
    for x in args:
        gens += [sp.sin(x), sp.cos(x)]
    others = sorted(expr.free_symbols, key=sp.default_sort_key)
    return gens + others, len(args)


def trig_reduce(expr) -> sp.Expr:
    """Normal form of a trigonometric polynomial modulo ``sin² + cos² = 1``.

    The expression is converted to a sparse polynomial in ``sin x, cos x``
    (for every argument ``x`` that occurs) and the other symbols, divided by
    the Gröbner basis ``{sin²x + cos²x - 1}`` (lex order, sines first) and
    converted back. The remainder is unique, so this is also a zero test.

    Parameters
    ----------
    expr : sympy expression
        A polynomial in sines and cosines (of any arguments) and other
        symbols. Anything else (``sqrt``, ``exp``, ...) is kept as an opaque
        coefficient.

    Returns
    -------
    sympy.Expr
        The expanded expression with no ``sin(x)**2`` left; it is zero exactly
        when ``expr`` is identically zero as a trigonometric polynomial.

    Examples
    --------
    >>> from sympy import symbols, sin, cos
    >>> from symkin.core.simplification import trig_reduce
    >>> x, y = symbols("x y", real=True)
    >>> trig_reduce((cos(x)*cos(y) - sin(x)*sin(y))**2 + (sin(x)*cos(y) + cos(x)*sin(y))**2)
    1
    """
    expr = sp.sympify(expr)
    if expr.is_Atom:
        return expr
    gens, n_angles = _trig_generators(expr)
    if not gens:
        return sp.expand(expr)
    f, G = _to_ring(expr, gens)
    if f is None:
        return sp.expand(expr)
    if n_angles:
        f = f.rem([G[2 * i] ** 2 + G[2 * i + 1] ** 2 - 1 for i in range(n_angles)])
    return f.as_expr()


def _to_ring(expr, gens):
    """``expr`` as a sparse polynomial in ``gens`` (exact rationals, floats, or anything)."""
    for domain in (sp.QQ, sp.RR, sp.EX):
        if (domain is sp.QQ and expr.has(sp.Float)) or (domain is sp.RR and not expr.has(sp.Float)):
            continue
        try:
            R, *G = ring(gens, domain)
            return R(expr), G
        except (CoercionFailed, GeneratorsError, PolynomialError, ValueError):
            continue
    return None, None


def is_trig_zero(expr) -> bool:
    """Exact zero test for trigonometric polynomials.

    First the fast normal form; if that is not already zero, sines and
    cosines of angle sums are expanded (``sin(a+b) → sa cb + ca sb``) and
    the normal form is taken again, which makes the test complete for
    polynomials in sines and cosines of integer combinations of angles.

    Examples
    --------
    >>> from sympy import symbols, sin, cos
    >>> from symkin.core.simplification import is_trig_zero
    >>> a, b = symbols("a b", real=True)
    >>> is_trig_zero(sin(a + b) - sin(a)*cos(b) - cos(a)*sin(b)), is_trig_zero(sin(a))
    (True, False)
    """
    r = trig_reduce(expr)
    if r == 0:
        return True
    return trig_reduce(sp.expand_trig(r)) == 0


def trig_equal(a, b) -> bool:
    """Whether two expressions or matrices are identically equal (see :func:`is_trig_zero`).

    Examples
    --------
    >>> from sympy import symbols, cos, sin, Matrix
    >>> from symkin.core.simplification import trig_equal
    >>> x = symbols("x", real=True)
    >>> trig_equal(Matrix([cos(2*x)]), Matrix([cos(x)**2 - sin(x)**2]))
    True
    """
    if isinstance(a, sp.MatrixBase) or isinstance(b, sp.MatrixBase):
        A, B = sp.Matrix(a), sp.Matrix(b)
        if A.shape != B.shape:
            return False
        return all(is_trig_zero(x - y) for x, y in zip(A, B))
    return is_trig_zero(sp.sympify(a) - sp.sympify(b))


def trig_reduce_matrix(M) -> sp.ImmutableMatrix:
    """Apply :func:`trig_reduce` to every entry of a matrix.

    Examples
    --------
    >>> from sympy import Matrix, symbols, sin, cos
    >>> from symkin.core.simplification import trig_reduce_matrix
    >>> x = symbols("x", real=True)
    >>> trig_reduce_matrix(Matrix([[sin(x)**2 + cos(x)**2, 0]]))
    Matrix([[1, 0]])
    """
    return sp.ImmutableMatrix(M.shape[0], M.shape[1], [trig_reduce(e) for e in M])


# ---------------------------------------------------------------------------
# Angle-sum collapse and compact grouping
# ---------------------------------------------------------------------------

def _is_rate(g) -> bool:
    return isinstance(g, Coordinate) and g.order >= 1


def _poly_terms(expr: sp.Expr, reduce: bool = True) -> dict:
    """Expanded terms of ``expr`` as ``{frozenset((gen, exp), ...): coeff}``.

    With ``reduce``, the Pythagorean normal form is taken when it has no
    more terms than the plain expansion (it removes ``sin² + cos²``; it
    would only lengthen a lone ``sin²``).
    """
    gens, n_angles = _trig_generators(expr)
    if not gens:
        return {frozenset(): expr} if expr != 0 else {}
    f, G = _to_ring(expr, gens)
    if f is None:
        return {frozenset(): sp.expand(expr)}
    if reduce and n_angles:
        monoms = f.monoms()
        if any(m[2 * i] >= 2 for m in monoms for i in range(n_angles)):  # a sin² to reduce
            fr = f.rem([G[2 * i] ** 2 + G[2 * i + 1] ** 2 - 1 for i in range(n_angles)])
            best = fr if len(fr.terms()) <= len(f.terms()) else f
        else:
            best = f
        # the other direction, cos² → 1 - sin², is worth trying only if a cos² occurs
        if any(m[2 * i + 1] >= 2 for m in monoms for i in range(n_angles)):
            swapped = list(gens)
            for i in range(n_angles):
                swapped[2 * i], swapped[2 * i + 1] = gens[2 * i + 1], gens[2 * i]

            def swap(m):
                m = list(m)
                for i in range(n_angles):
                    m[2 * i], m[2 * i + 1] = m[2 * i + 1], m[2 * i]
                return tuple(m)

            R2, *G2 = ring(swapped, f.ring.domain)
            f2 = R2.from_dict({swap(m): c for m, c in f.terms()})
            f2 = f2.rem([G2[2 * i] ** 2 + G2[2 * i + 1] ** 2 - 1 for i in range(n_angles)])
            if len(f2.terms()) < len(best.terms()):
                best, gens = f2, swapped
        f = best
    to_sympy = f.ring.domain.to_sympy
    out = {}
    for monom, coeff in f.terms():
        key = frozenset((gens[i], e) for i, e in enumerate(monom) if e)
        out[key] = to_sympy(coeff)
    return out


def _mono_expr(key) -> sp.Expr:
    return sp.Mul(*[g**e for g, e in key])


def _terms_expr(terms: dict) -> sp.Expr:
    return sp.Add(*[c * _mono_expr(k) for k, c in terms.items()])


def _collapse_pass(terms: dict) -> tuple[dict, bool]:
    """One pass of sum/difference-angle collapse over all pairs of arguments.

    For two arguments A, B and each remaining monomial m, the terms
    ``m (a cAcB + b cAsB + c sAcB + d sAsB)`` are rewritten where the
    coefficients match exactly: ``a = -d`` gives ``a cos(A+B)``, ``a = d``
    gives ``a cos(A-B)``, ``b = c`` gives ``b sin(A+B)`` and ``c = -b`` gives
    ``c sin(A-B)``. Each rewrite turns two terms into one.
    """
    args = set()
    for key in terms:
        for g, _ in key:
            if isinstance(g, (sp.sin, sp.cos)):
                args.add(g.args[0])
    args = sorted(args, key=sp.default_sort_key)
    changed = False
    for ia in range(len(args)):
        for ib in range(ia + 1, len(args)):
            A, B = args[ia], args[ib]
            sA, cA, sB, cB = sp.sin(A), sp.cos(A), sp.sin(B), sp.cos(B)
            buckets: dict = {}
            for key, coeff in terms.items():
                d = dict(key)
                fa = [g for g in (sA, cA) if d.get(g) == 1]
                fb = [g for g in (sB, cB) if d.get(g) == 1]
                if len(fa) != 1 or len(fb) != 1:
                    continue
                rest = frozenset((g, e) for g, e in key if g not in (fa[0], fb[0]))
                kind = ("c" if fa[0] is cA or fa[0] == cA else "s") + ("c" if fb[0] == cB else "s")
                buckets.setdefault(rest, {})[kind] = (key, coeff)
            if not buckets:
                continue
            new_terms = []
            for rest, kinds in buckets.items():
                cc, cs, sc, ss = (kinds.get(k) for k in ("cc", "cs", "sc", "ss"))
                if cc and ss and cc[1] == -ss[1]:
                    new_terms.append((rest, cc[1] * sp.cos(A + B), (cc[0], ss[0])))
                elif cc and ss and cc[1] == ss[1]:
                    new_terms.append((rest, cc[1] * sp.cos(A - B), (cc[0], ss[0])))
                if cs and sc and cs[1] == sc[1]:
                    new_terms.append((rest, cs[1] * sp.sin(A + B), (cs[0], sc[0])))
                elif cs and sc and sc[1] == -cs[1]:
                    new_terms.append((rest, sc[1] * sp.sin(A - B), (cs[0], sc[0])))
            if not new_terms:
                continue
            changed = True
            for rest, value, used in new_terms:
                for k in used:
                    terms.pop(k, None)
                addition = _poly_terms(sp.expand(value * _mono_expr(rest)), reduce=False)
                for k, c in addition.items():
                    s = terms.get(k, 0) + c
                    if s == 0:
                        terms.pop(k, None)
                    else:
                        terms[k] = s
            return terms, changed  # arguments changed: restart with the new set
    return terms, changed


def _greedy_factor(terms: list[tuple[frozenset, sp.Expr]]) -> sp.Expr:
    """Nested factoring of a sum of monomials (multivariate Horner, greedy).

    Repeatedly pulls out the factor shared by most terms; a sum whose
    factors are all distinct (``l1 c1 + l2 c12``) is left as it is.
    """
    if len(terms) <= 1:
        return sp.Add(*[c * _mono_expr(k) for k, c in terms])
    counts: dict = {}
    for key, _ in terms:
        for g, _e in key:
            counts[g] = counts.get(g, 0) + 1
    top = max(counts.values(), default=0)
    if top < 2:
        return sp.Add(*[c * _mono_expr(k) for k, c in terms])
    # the factor shared by most terms; ties broken by SymPy's order, so the result is deterministic
    best = min((g for g, n in counts.items() if n == top), key=sp.default_sort_key)
    inner, outer = [], []
    for key, c in terms:
        d = dict(key)
        if best in d:
            new = frozenset((g, x - 1 if g == best else x) for g, x in key if not (g == best and x == 1))
            inner.append((new, c))
        else:
            outer.append((key, c))
    return best * _greedy_factor(inner) + _greedy_factor(outer)


def _group(terms: dict, group: str | None) -> sp.Expr:
    if group is None:
        return _terms_expr(terms)
    split: dict = {}
    for key, c in terms.items():
        rate = frozenset((g, e) for g, e in key if _is_rate(g))
        rest = frozenset((g, e) for g, e in key if not _is_rate(g))
        split.setdefault(rate, []).append((rest, c))
    if group == "rates":
        out = []
        for rate, items in split.items():
            out.append(_mono_expr(rate) * _greedy_factor(items))
        return sp.Add(*out)
    if group == "terms":
        by_rest: dict = {}
        for rate, items in split.items():
            for rest, c in items:
                by_rest.setdefault(rest, []).append((rate, c))
        by_sum: dict = {}
        for rest, items in by_rest.items():
            rsum = sp.factor_terms(sp.Add(*[c * _mono_expr(r) for r, c in items]))
            coeff, core = rsum.as_coeff_Mul()
            by_sum.setdefault(core, []).append((rest, coeff))
        return sp.Add(*[core * _greedy_factor(items) for core, items in by_sum.items()])
    raise InputError(f"group must be 'rates', 'terms' or None, not {group!r}")


def _simplify_scalar(expr, group):
    expr = sp.sympify(expr)
    if expr.is_Atom:
        return expr
    terms = _poly_terms(expr)
    collapsed = False
    for _ in range(64):
        terms, changed = _collapse_pass(terms)
        if not changed:
            break
        collapsed = True
    if collapsed:  # composite angles may now pair up as sin² + cos²
        terms = _poly_terms(_terms_expr(terms))
    return _group(terms, group)


#: Largest expression, in operations (:func:`sympy.count_ops`), that :func:`simplify` takes on.
#: Measured on one core: the catalogue's largest expressions (a 12-axis mobile arm's velocities in {0},
#: the inward statics of a mimic chain) have 4,800-8,100 operations and simplify in 10-22 s; a general
#: symbolic 6R's Jacobian in {0} has entries of 7,900 (minutes for all 36), seen from frame 2 of 5,600
#: (11 s each). Operations are a proxy for the cost (which grows with the expanded terms and the
#: coefficients' digits), so the bound sits above everything the catalogue derives; past it the work
#: would run for minutes: :class:`~symkin.SizeLimitError` instead, saying what to do.
MAX_SIMPLIFY_OPS = 12_000
#: Largest matrix, in operations summed over its entries, that :func:`simplify` takes on. The catalogue's
#: Jacobians have at most 1,200 in their own frames and 44,000 in {0} (the 12-axis mobile arm: 12 s).
MAX_SIMPLIFY_TOTAL = 60_000

#: What to do when a closed form is too large, said by every stage that stops.
SIZE_ADVICE = ("derive the program form instead (form='program'; symkin derive --form program), which "
               "grows linearly with the chain")


def check_size(expr, stage: str, limit: int | None, advice: str = SIZE_ADVICE, total: int | None = None) -> int:
    """The operations of ``expr`` (the largest entry of a matrix), or :class:`~symkin.SizeLimitError` past ``limit``.

    Parameters
    ----------
    expr : sympy expression or Matrix
    stage : str
        The stage that would work on it, for the message ("simplification").
    limit : int or None
        The bound; None checks nothing.
    advice : str, optional
        What to do instead, for the message.
    total : int, optional
        A bound on the operations summed over a matrix's entries.

    Returns
    -------
    int
        The operations counted.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.simplification import check_size
    >>> x = sp.Symbol("x")
    >>> check_size(sp.sin(x) + x**2, "simplification", 10)
    3
    >>> check_size(sum(sp.sin(k * x) for k in range(1, 9)), "simplification", 10, "shorten it")
    Traceback (most recent call last):
    ...
    symkin.SizeLimitError: simplification: an expression of 22 operations is past the bound of 10 (the work would grow far faster than its size); shorten it
    """
    if limit is None and total is None:
        return 0
    from ..errors import SizeLimitError

    entries = list(expr) if isinstance(expr, sp.MatrixBase) else [expr]
    counts = [count_ops(e) for e in entries]
    ops = max(counts, default=0)
    if limit is not None and ops > limit:
        raise SizeLimitError(f"{stage}: an expression of {ops} operations is past the bound of {limit} "
                             f"(the work would grow far faster than its size); {advice}")
    if total is not None and sum(counts) > total:
        what = (f"a matrix of {sum(counts)} operations (over its {len(counts)} entries)"
                if isinstance(expr, sp.MatrixBase) else f"an expression of {sum(counts)} operations")
        raise SizeLimitError(f"{stage}: {what} is past the bound of {total} (the work would grow far faster "
                             f"than its size); {advice}")
    return ops


def simplify(expr, group: str | None = "rates", max_ops: int | None = None):
    """Compact form of a kinematic expression, fast.

    Steps, all in sparse polynomial arithmetic on the expanded terms:

    1. normal form modulo ``sin² + cos² = 1`` (kept where it shortens);
    2. angle-sum collapse: ``cos a cos b - sin a sin b → cos(a+b)``,
       ``sin a cos b + cos a sin b → sin(a+b)`` and the difference forms,
       repeated so that sums of three or more angles build up (``c_123``);
    3. grouping: ``group="rates"`` collects the coefficient of each joint
       rate (each coefficient is then a column entry of a Jacobian, the
       form the lecture prints for ``{}^3V_3``), ``group="terms"`` collects
       each geometric term with its sum of rates (the form of a derivative of
       a position, as the lecture's eq. 18), ``None`` leaves the sum flat.
       Coefficients are factored greedily (common link lengths and sines
       pulled out) where that saves operations.

    The value never changes (each step is an identity) and the result is a
    fixed point: ``simplify(simplify(e)) == simplify(e)``.

    Parameters
    ----------
    expr : sympy expression or Matrix
    group : {"rates", "terms", None}
    max_ops : int, optional
        The largest expression (operations, the largest entry of a matrix)
        taken on; default :data:`MAX_SIMPLIFY_OPS`, and
        :data:`MAX_SIMPLIFY_TOTAL` for a matrix, read when called;
        ``math.inf`` lifts both.

    Raises
    ------
    SizeLimitError
        Past ``max_ops``, before any work, saying to take the program form.

    References
    ----------
    Ghosal, lecture 19, eqs. 17–18 (the planar 3R velocities as printed).

    Examples
    --------
    >>> from symkin import coordinates, dot
    >>> from symkin.core.simplification import simplify
    >>> from sympy import sin, cos, symbols
    >>> t2, t3 = coordinates("theta_2 theta_3")
    >>> l1, l2 = symbols("l_1 l_2", positive=True)
    >>> simplify(l1*dot(t2)*(sin(t2)*cos(t3) + cos(t2)*sin(t3)) + l2*sin(t3)*dot(t2))
    (l_1*sin(theta_2 + theta_3) + l_2*sin(theta_3))*theta_2_dot
    """
    check_size(expr, "simplification", MAX_SIMPLIFY_OPS if max_ops is None else max_ops,
               total=MAX_SIMPLIFY_TOTAL if max_ops is None else None)
    if isinstance(expr, sp.MatrixBase):
        return sp.ImmutableMatrix(expr.rows, expr.cols, [_simplify_scalar(e, group) for e in expr])
    return _simplify_scalar(expr, group)


def cse(exprs, **kwargs):
    """Common-subexpression elimination over results, shapes kept.

    A thin wrapper over ``sympy.cse`` that accepts one expression, one
    matrix or a list of them (never a nested list, on which SymPy's
    lambdify silently skips CSE) and returns ``(replacements, reduced)``
    with ``reduced`` in the same structure as the input.

    Examples
    --------
    >>> from sympy import sin, cos, symbols, Matrix
    >>> from symkin.core.simplification import cse
    >>> x = symbols("x")
    >>> reps, red = cse(Matrix([sin(x)*cos(x), 2*sin(x)*cos(x)]))
    >>> len(reps), red.shape
    (1, (2, 1))
    """
    single = not isinstance(exprs, (list, tuple))
    items = [exprs] if single else list(exprs)
    items = [sp.ImmutableMatrix(e) if isinstance(e, sp.MatrixBase) else sp.sympify(e) for e in items]
    reps, reduced = sp.cse(items, **kwargs)
    return reps, reduced[0] if single else reduced


def count_ops_cse(exprs) -> int:
    """Arithmetic operations after CSE: the cost of evaluating ``exprs``.

    Examples
    --------
    >>> from sympy import sin, symbols
    >>> from symkin.core.simplification import count_ops_cse
    >>> x = symbols("x")
    >>> count_ops_cse([sin(x) + 1, 2*(sin(x) + 1)])  # x0 = sin(x); x0 + 1; 2*x0 + 2
    4
    """
    reps, reduced = cse(exprs if isinstance(exprs, (list, tuple)) else [exprs])
    total = sum(count_ops(r) for _, r in reps)
    for e in reduced:
        total += count_ops(e)
    return int(total)


def matmul(A, B) -> sp.ImmutableMatrix:
    """Product of symbolic matrices without SymPy's zero tests.

    ``Matrix.__mul__`` asks every partial sum whether it is zero, which on
    kinematic expressions triggers slow assumption queries; here structural
    zeros (the many 0 entries of rotations) are skipped and nothing else is
    asked. The value is the same.

    Examples
    --------
    >>> from sympy import Matrix, symbols
    >>> from symkin.core.simplification import matmul
    >>> a, b = symbols("a b")
    >>> matmul(Matrix([[a, 0], [0, 1]]), Matrix([b, 1])).T
    Matrix([[a*b, 1]])
    """
    if A.cols != B.rows:
        raise InputError(f"cannot multiply {A.rows}x{A.cols} by {B.rows}x{B.cols}")
    out = []
    for i in range(A.rows):
        row = [A[i, k] for k in range(A.cols)]
        for j in range(B.cols):
            out.append(sp.Add(*[a * B[k, j] for k, a in enumerate(row) if a != 0 and B[k, j] != 0]))
    return sp.ImmutableMatrix(A.rows, B.cols, out)


#: ``simplify=CHAIN`` (the default of the chain's derivations): use the chain's own :attr:`~symkin.SerialChain.simplifier`.
CHAIN = "chain"


def simplify_with(simplifier, expr, group: str | None = "rates"):
    """Apply a simplifier the way every derivation does: one rule, so a chain's choice holds everywhere.

    ``simplifier`` is :func:`simplify` (applied with the grouping the
    derivation asks for), any other callable ``expr -> expr`` (applied as
    it is), or ``None`` (nothing is done). A chain's
    :attr:`~symkin.SerialChain.simplifier` goes through here in every
    derivation, closed-form velocities, accelerations, Jacobians, J̇, the
    Hessian, statics and the inverse alike.

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> e = sp.sin(x)**2 + sp.cos(x)**2
    >>> simplify_with(simplify, e), simplify_with(None, e) == e, simplify_with(sp.trigsimp, e)
    (1, True, 1)
    """
    if simplifier is None:
        return expr
    if simplifier is simplify:
        return simplify(expr, group=group)
    return simplifier(expr)

public(count_ops_cse, cse, simplify, trig_equal, trig_reduce)  # symkin.count_ops_cse …: reprs and pickles name no internal module
