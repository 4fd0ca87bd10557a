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
>>> from symkin.simplify import trig_reduce
>>> a, b = symbols("a b", real=True)
>>> trig_reduce(sin(a)**2*cos(b) + cos(a)**2*cos(b))
cos(b)
"""

from __future__ import annotations

import sympy as sp
from sympy.polys.polyerrors import CoercionFailed, GeneratorsError, PolynomialError
from sympy.polys.rings import ring

__all__ = ["trig_reduce", "trig_reduce_matrix"]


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
    >>> from symkin.simplify import trig_reduce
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
    for domain in (sp.QQ, sp.EX):
        if domain is sp.QQ and expr.has(sp.Float):
            continue
        try:
            R, *G = ring(gens, domain)
            f = R(expr)
        except (CoercionFailed, GeneratorsError, PolynomialError, ValueError):
            continue
        if n_angles:
            f = f.rem([G[2 * i] ** 2 + G[2 * i + 1] ** 2 - 1 for i in range(n_angles)])
        return f.as_expr()
    return sp.expand(expr)


def trig_reduce_matrix(M) -> sp.ImmutableMatrix:
    """Apply :func:`trig_reduce` to every entry of a matrix.

    Examples
    --------
    >>> from sympy import Matrix, symbols, sin, cos
    >>> from symkin.simplify import trig_reduce_matrix
    >>> x = symbols("x", real=True)
    >>> trig_reduce_matrix(Matrix([[sin(x)**2 + cos(x)**2, 0]]))
    Matrix([[1, 0]])
    """
    return sp.ImmutableMatrix(M.shape[0], M.shape[1], [trig_reduce(e) for e in M])
