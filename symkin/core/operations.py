r"""Operation counts of expressions, as :func:`sympy.count_ops` gives them, memoised over shared subtrees.

Every size bound in symkin (:data:`~symkin.core.simplification.MAX_SIMPLIFY_OPS`,
:data:`~symkin.core.determinants.MAX_DET_OPS`, …) is stated in the operations
:func:`sympy.count_ops` counts. SymPy counts them by building a symbolic sum
of operation names and negating and splitting every product it meets again,
each time it is called: a cofactor expansion that checks each sum it builds
spends half its time there (the maximal minors of a 7-axis arm: 10 of 22 s),
recounting the sub-determinants it counted a moment before.

:func:`count_ops` gives the same number (the same rules, node by node) from
integer arithmetic, and keeps each subtree's count (SymPy's expressions are
immutable and hashed), so an expression built from counted pieces costs only
its new nodes. It is exact on evaluated (canonical) expressions, which is
what SymPy's arithmetic builds; where SymPy's rules rebuild a product that
could re-evaluate (a number times a sum, numeric radicals), it takes SymPy's
own path. A product made with ``evaluate=False`` may count differently. It
relies on two internals that SymPy 1.12-1.14 share (``_coeff_isneg``,
``Mul._new_rawargs``); the tests compare it with :func:`sympy.count_ops`. Expressions it does not walk (relations, containers, objects
that are not :class:`~sympy.core.expr.Expr`) go to :func:`sympy.count_ops`.

Examples
--------
>>> import sympy as sp
>>> from symkin.core.operations import count_ops
>>> x, y = sp.symbols("x y")
>>> e = -x/3 + sp.sin(x*y)**2 - 1/(x + y)
>>> count_ops(e), sp.count_ops(e)
(8, 8)
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp
from sympy.core.function import _coeff_isneg
from sympy.core.operations import LatticeOp
from sympy.simplify.radsimp import fraction

__all__ = ["count_ops"]

#: Subtrees whose counts are kept (least recently used beyond it are dropped).
CACHE_SIZE = 1 << 17


def count_ops(expr) -> int:
    """The operations of ``expr``, equal to ``sympy.count_ops(expr)`` (not visual).

    Parameters
    ----------
    expr : sympy expression, Matrix or anything :func:`sympy.count_ops` takes
        A matrix counts the sum over its entries.

    Returns
    -------
    int

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.operations import count_ops
    >>> a, b = sp.symbols("a b")
    >>> count_ops(sp.Matrix([[a*b, -a], [2*a/b, sp.cos(a) - b]]))
    6
    """
    if isinstance(expr, sp.MatrixBase):
        return sum(count_ops(e) for e in expr)
    if isinstance(expr, sp.Expr) and not expr.is_Relational:
        try:
            return _ops(expr)
        except (RecursionError, AttributeError):   # a very deep tree, an argument that is not Basic
            pass
    return int(sp.count_ops(expr))


@lru_cache(maxsize=CACHE_SIZE)
def _ops(a) -> int:
    """``count_ops`` of a subtree: its node's operations, then those of what SymPy's loop would walk next.

    Below the top, SymPy's loop takes every node (relations and pairs inside a
    ``Piecewise`` too) by the same rules, and so does this.
    """
    n, more = _node(a)
    return n + sum(_ops(c) for c in more)


def _isneg(a) -> bool:
    """``sympy.core.function._coeff_isneg``: a negative number, or a product led by one.

    From the number's own digits: SymPy asks the new number's assumptions, which cost more than the count.
    """
    if a.is_Mul:
        a = a.args[0]
    elif a.is_MatMul:
        return _coeff_isneg(a)
    if not a.is_Number:
        return False
    if a.is_Rational:
        return a.p < 0
    if a.is_Float and a._mpf_[1]:
        return a._mpf_[0] == 1
    return bool(a.is_extended_negative)


def _negated(a):
    """``-a`` of a Mul with a negative number first, as SymPy's loop forms it, without a new flatten where it can."""
    args = a.args
    if args[0] is sp.S.NegativeOne:
        return a.as_two_terms()[1]
    if (len(args) == 2 and args[1].is_Add) or any(t.is_number for t in args[1:]):
        return -a     # a number times a sum distributes, numeric radicals merge: SymPy's own product
    return a._new_rawargs(-args[0], *args[1:])


def _numerator(a):
    """``fraction(a)[0]`` where the denominator is only an integer (``a`` itself if there is none), else None.

    None for a non-product, a power with a negative or symbolic-product exponent, and the rare shapes where
    SymPy's product would re-evaluate (a rational times one sum, numeric radicals beside the rational).
    """
    if not a.is_Mul:
        return None
    args = a.args
    for t in args:
        if t.is_commutative and (t.is_Pow or isinstance(t, sp.exp)):
            ex = t.as_base_exp()[1]
            if ex.is_negative or (not ex.is_positive and ex.is_Mul):
                return None
    c = args[0]
    if not (c.is_Rational and not c.is_Integer):
        return a
    rest = args[1:]
    if (len(rest) == 1 and rest[0].is_Add) or any(t.is_number for t in rest):
        return None   # SymPy's rebuilt numerator would distribute the number, or merge numeric radicals
    if c.p != 1:
        return a._new_rawargs(sp.Integer(c.p), *rest)
    return rest[0] if len(rest) == 1 else a._new_rawargs(*rest)


def _node(a):
    """``(operations of this node, subexpressions still to count)``, the rules of ``sympy.count_ops``."""
    if a.is_Rational:
        if a is sp.S.One:
            return 0, ()
        return int(a.p < 0) + int(a.q != 1), ()
    n = 0
    if a.is_Mul:
        if _isneg(a):
            n += 1
            a = _negated(a)
        num = _numerator(a)
        if num is a:        # no denominator: a product, counted below
            pass
        elif num is not None:   # an integer denominator (a rational coefficient): DIV, then the numerator
            return n + 1, (num,)
        else:               # a denominator of symbols: SymPy's own split (rare in kinematics)
            num, den = fraction(a)
            if num.is_Integer:
                return n + 1 + int(bool(num < 0)), (den,)
            if den is not sp.S.One:
                return n + 1, ((num,) if den.is_Integer else (den, num))
    elif a.is_Add:
        args = a.args
        negs = [_isneg(ai) for ai in args]
        n = len(args) - 1 + int(all(negs))
        return n, tuple((_negated(ai) if ai.is_Mul else -ai) if neg else ai for ai, neg in zip(args, negs))
    if a.is_Pow and a.exp is sp.S.NegativeOne:
        return n + 1, (a.base,)
    if a == sp.S.Exp1:
        return n + 1, ()
    if a.is_Pow and a.base == sp.S.Exp1:
        return n + 1, (a.exp,)
    if a.is_Mul or isinstance(a, LatticeOp):
        n += len(a.args) - 1
    elif a.args and (a.is_Pow or a.is_Function or isinstance(a, (sp.Derivative, sp.Integral, sp.Sum))):
        n += 1
    return n, (() if a.is_Symbol else a.args)


