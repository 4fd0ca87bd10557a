r"""Determinants that stay in factored form, for singular sets of serial chains and closed loops.

* :func:`block_det` -- a square matrix's determinant, split at zero blocks
  and expanded along the sparsest row or column, so that structure gives
  factors (``a_2 (a_3 s_3 + d_4 c_3)(...)``) instead of one expanded sum;
* :func:`maximal_minors` -- all maximal minors of a wide Jacobian (a 7-axis
  arm's seven 6 × 6 ones) from one shared, memoised expansion;
* :func:`factor_pieces` -- factor a product piece by piece, never expanding it;
* :func:`generic_rank` -- the rank of a symbolic matrix at seeded random
  values of its symbols (the rank it has almost everywhere), so that rows
  whose determinant is identically zero are recognised before any symbolic
  work.

Sums are simplified as they are built (small pieces, never the whole).

References
----------
Ghosal, lecture 19, outline: singularities in the velocity domain (``det J = 0``).

Examples
--------
>>> import sympy as sp
>>> from symkin.core.determinants import block_det, factor_pieces
>>> a, b = sp.symbols("a b")
>>> factor_pieces(block_det(sp.Matrix([[a**2 - b**2, 0], [1, 2*a + 2]])))
2*(a + 1)*(a - b)*(a + b)
"""

from __future__ import annotations

import itertools

import numpy as np
import sympy as sp

from .simplification import check_size, simplify as _simplify
from ..errors import InputError

__all__ = ["block_det", "maximal_minors", "factor_pieces", "generic_rank", "numeric_samples", "RANK_TOL",
           "RANK_SAMPLES", "RANK_SEED", "MAX_DET_OPS", "MAX_FACTOR_OPS"]

#: Relative tolerance of :func:`generic_rank`: a singular value at most ``RANK_TOL`` times the largest
#: counts as zero. Exact dependence leaves round-off (~1e-16) there; independent rows of an arm at a random
#: configuration are many orders of magnitude above it.
RANK_TOL = 1e-9
#: Configurations :func:`generic_rank` takes the rank at (the largest rank found is the generic one).
RANK_SAMPLES = 2
#: Seed of those configurations (fixed: the same matrix always gives the same answer).
RANK_SEED = 20261222
#: Largest dense block, in operations summed over its entries, whose determinant is expanded. A
#: determinant of n × n entries has up to n! products of n entries: the catalogue's compact Jacobians
#: (a wrist centre splits them in 3 × 3 blocks) stay below 1,200; a URDF arm with six decimal-angle
#: joints has 3,600 and its first 3 × 3 minors already pass :data:`MAX_SIMPLIFY_OPS`.
MAX_DET_OPS = 2_500
#: Largest piece of a determinant, in operations, that :func:`factor_pieces` hands to :func:`sympy.factor`.
#: Multivariate factoring (Wang's algorithm) grows with the terms and the trigonometric generators, not
#: with the size alone: the catalogue's largest piece (the Panda's position rows, 2,485 operations in 11
#: generators) factors in 2.7 s; the Gram determinant of a 5-joint URDF arm (SO-101, 5,763 operations in
#: 17 generators) ran for minutes. Past the bound: :class:`~symkin.SizeLimitError`, which the singular set
#: turns into its advice to search numerically.
MAX_FACTOR_OPS = 3_000


# ---------------------------------------------------------------------------
# Determinants in factored form
# ---------------------------------------------------------------------------

def block_det(A):
    """Determinant that keeps products unexpanded where the structure allows.

    A zero block (a wrist centre makes J block-triangular) splits the matrix;
    otherwise cofactor expansion along the sparsest row or column, so that a
    row with one non-zero entry contributes that entry as a *factor*. The
    result factors cheaply and cleanly (``a_2 (a_3 s_3 + d_4 c_3)(...)``).

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.determinants import block_det
    >>> a, b, c = sp.symbols("a b c")
    >>> block_det(sp.Matrix([[a, 0], [c, b]]))
    a*b
    """
    A = sp.Matrix(A)
    n = A.rows
    if n >= 4 and n % 2 == 0:
        h = n // 2
        if A[:h, h:].is_zero_matrix or A[h:, :h].is_zero_matrix:
            return block_det(A[:h, :h]) * block_det(A[h:, h:])
    if n > 2:
        check_size(A, f"determinant of a dense {n}x{n} block", None, total=MAX_DET_OPS)
    return _sparse_det(A)


def _sparse_det(A):
    n = A.rows
    if n == 0:
        return sp.S.One
    if n == 1:
        return A[0, 0]
    if n == 2:
        return _simplify(A[0, 0] * A[1, 1] - A[0, 1] * A[1, 0], group=None)
    zeros_r = [sum(1 for e in A.row(i) if e == 0) for i in range(n)]
    zeros_c = [sum(1 for e in A.col(j) if e == 0) for j in range(n)]
    if max(zeros_c) > max(zeros_r):
        return _sparse_det(A.T)
    i = max(range(n), key=lambda r: zeros_r[r])
    terms = []
    for j in range(n):
        if A[i, j] == 0:
            continue
        minor = A.extract([r for r in range(n) if r != i], [c for c in range(n) if c != j])
        terms.append((-1) ** (i + j) * A[i, j] * _sparse_det(minor))
    if not terms:
        return sp.S.Zero
    if len(terms) == 1:
        return terms[0]
    return _simplify(sp.Add(*terms), group=None)


def maximal_minors(A) -> tuple:
    """All maximal minors of a wide matrix (m × n, n ≥ m), columns in lexicographic order.

    One cofactor expansion shared by all of them: every sub-determinant is
    keyed by its row and column sets and computed once (the seven 6 × 6
    minors of a 7-axis arm share most of their 5 × 5 and smaller ones).
    Expansion is along the sparsest row or column, sums are simplified as
    they are built, as in :func:`block_det`.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.determinants import maximal_minors
    >>> a, b = sp.symbols("a b")
    >>> maximal_minors(sp.Matrix([[1, a, 0], [0, b, 1]]))
    (b, 1, a)
    """
    A = sp.Matrix(A)
    m, n = A.shape
    if n < m:
        raise InputError(f"maximal_minors needs at least as many columns as rows, got {m}x{n}")
    if m > 2:
        check_size(A, f"maximal minors of a {m}x{n} matrix", None, total=MAX_DET_OPS)
    zero = [[A[i, j] == 0 for j in range(n)] for i in range(m)]
    memo: dict = {}

    def det(rows, cols):
        key = (rows, cols)
        if key in memo:
            return memo[key]
        k = len(rows)
        if k == 1:
            out = A[rows[0], cols[0]]
        elif k == 2:
            (r0, r1), (c0, c1) = rows, cols
            out = _simplify(A[r0, c0] * A[r1, c1] - A[r0, c1] * A[r1, c0], group=None)
        else:
            zr = [sum(zero[i][j] for j in cols) for i in rows]
            zc = [sum(zero[i][j] for i in rows) for j in cols]
            terms = []
            if max(zc) > max(zr):
                b = zc.index(max(zc))
                j = cols[b]
                rest = cols[:b] + cols[b + 1:]
                for a, i in enumerate(rows):
                    if not zero[i][j]:
                        terms.append((-1) ** (a + b) * A[i, j] * det(rows[:a] + rows[a + 1:], rest))
            else:
                a = zr.index(max(zr))
                i = rows[a]
                rest = rows[:a] + rows[a + 1:]
                for b, j in enumerate(cols):
                    if not zero[i][j]:
                        terms.append((-1) ** (a + b) * A[i, j] * det(rest, cols[:b] + cols[b + 1:]))
            terms = [t for t in terms if t != 0]
            out = sp.S.Zero if not terms else terms[0] if len(terms) == 1 else _simplify(sp.Add(*terms), group=None)
        memo[key] = out
        return out

    rows = tuple(range(m))
    return tuple(det(rows, cols) for cols in itertools.combinations(range(n), m))


def factor_pieces(d):
    """Factor a product of compact pieces piece by piece (never expand it).

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.determinants import factor_pieces
    >>> x, y = sp.symbols("x y")
    >>> factor_pieces((x**2 - y**2) * (2*x + 2))
    2*(x + 1)*(x - y)*(x + y)
    """
    d = sp.sympify(d)
    if isinstance(d, sp.Mul):
        return sp.Mul(*[factor_pieces(f) for f in d.args])
    if isinstance(d, sp.Pow):
        return factor_pieces(d.base) ** d.exp
    piece = _simplify(d, group=None)
    check_size(piece, "factoring", MAX_FACTOR_OPS, "look for singular configurations numerically instead (the rank "
               "of the Jacobian at sampled configurations)")
    return sp.factor(piece)


# ---------------------------------------------------------------------------
# Generic rank
# ---------------------------------------------------------------------------

def _sample_value(s, rng):
    """A random value for symbol ``s``: an angle-sized one, with the sign its assumptions ask for."""
    if s.is_negative:
        return -rng.uniform(0.5, 1.5)
    if s.is_nonnegative:
        return rng.uniform(0.5, 1.5)
    return rng.uniform(-np.pi, np.pi)


def numeric_samples(A, k: int = RANK_SAMPLES) -> np.ndarray:
    """``A`` at ``k`` seeded random values of all its free symbols, shape ``(k, rows, cols)``, complex.

    Raises ``TypeError`` or ``ValueError`` for an entry without a finite
    number there (an undefined function, a pole).

    Symbols declared non-negative (lengths) get values in ``[0.5, 1.5]``
    (negative ones the opposite), every other symbol (joint angles,
    displacements) one in ``[-π, π]``. The seed is :data:`RANK_SEED`, so
    the same matrix always gives the same numbers.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.determinants import numeric_samples
    >>> x = sp.Symbol("x")
    >>> numeric_samples(sp.Matrix([[sp.sin(x)**2 + sp.cos(x)**2]])).real.round(12).tolist()
    [[[1.0]], [[1.0]]]
    """
    A = sp.Matrix(A)
    syms = sorted(A.free_symbols, key=sp.default_sort_key)
    rng = np.random.default_rng(RANK_SEED)
    out = np.empty((k,) + A.shape, dtype=complex)
    for t in range(k):
        vals = {s: sp.Float(_sample_value(s, rng)) for s in syms}
        B = A.xreplace(vals)
        for i in range(A.rows):
            for j in range(A.cols):
                out[t, i, j] = complex(sp.N(B[i, j]))
    if not np.all(np.isfinite(out)):
        raise InputError("the matrix is not finite at a random configuration")
    return out


def _rank(M) -> int:
    if M.size == 0:
        return 0
    sv = np.linalg.svd(M, compute_uv=False)
    return int(np.sum(sv > RANK_TOL * sv[0])) if sv[0] > 0 else 0


def generic_rank(A, rows=None) -> int:
    """The rank of a matrix of expressions almost everywhere: its largest rank at seeded random points.

    Parameters
    ----------
    A : Matrix or ndarray
        A SymPy matrix, or its :func:`numeric_samples` (reused for several
        row sets without evaluating again).
    rows : sequence of int, optional
        Only these rows.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.determinants import generic_rank
    >>> x, l = sp.symbols("x l")
    >>> J = sp.Matrix([[-l*sp.sin(x), 0], [sp.sin(x), 0], [1, 1]])
    >>> generic_rank(J), generic_rank(J, rows=[0, 1]), generic_rank(J, rows=[1, 2])
    (2, 1, 2)
    """
    S = A if isinstance(A, np.ndarray) else numeric_samples(A)
    if rows is not None:
        S = S[:, list(rows), :]
    return max((_rank(M) for M in S), default=0)
