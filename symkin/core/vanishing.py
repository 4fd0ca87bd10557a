r"""Which factors of a determinant can vanish: the test a singular set drops factors by.

A singular set lists one condition per factor of ``det J`` that can be zero
for real joint values. :func:`never_zero` proves the others non-zero
(``1 + l_2^2 s_2^2``, ``2 + sin x``, declared-positive lengths), so that
they are dropped and listed apart; :func:`factors_of` splits a product
already factored piece by piece, and :func:`canonical_factor` makes
``-sin b`` and ``sin b`` one factor. (Moved here from
:mod:`symkin.core.singular_sets`, which still exports them.)

References
----------
Ghosal, lecture 19 (singularities in the velocity domain: ``det J = 0``).

Examples
--------
>>> import sympy as sp
>>> from symkin.core.vanishing import factors_of, never_zero
>>> x, l = sp.symbols("x l", real=True)
>>> d = sp.Mul(sp.sin(x), 1 + l**2*sp.sin(x)**2, evaluate=False)
>>> sorted((str(f), never_zero(f)) for f, _ in factors_of(d))
[('l**2*sin(x)**2 + 1', True), ('sin(x)', False)]
"""

from __future__ import annotations

import sympy as sp

from ..lazy import public

__all__ = ["never_zero", "factors_of", "canonical_factor"]



def _term_kind(t):
    """'const' (with value), 'nonneg' (≥ 0 everywhere), 'bounded' (|t| ≤ |c|) or None."""
    c, rest = t.as_coeff_Mul()
    if rest == 1:
        return "const", c
    bounded, nonneg = True, c > 0
    for f in sp.Mul.make_args(rest):
        base, e = f.as_base_exp()
        if not (e.is_Integer and e > 0):
            return None, c
        if isinstance(base, (sp.sin, sp.cos)) and base.args[0].is_extended_real:
            nonneg = nonneg and e % 2 == 0
            continue
        bounded = False
        if not (base.is_nonnegative or (base.is_extended_real and e % 2 == 0)):
            nonneg = False
    if nonneg:
        return "nonneg", c
    if bounded:
        return "bounded", abs(c)
    return None, c


def never_zero(f) -> bool:
    """Whether ``f`` is non-zero for every real value of its symbols.

    True for numbers other than zero, for expressions SymPy knows to be
    positive or negative (declared-positive lengths), and for polynomials in
    real symbols, sines and cosines whose constant exceeds what the bounded
    (sine/cosine-only) terms can take away while every other term is a
    square-like non-negative term: ``1 + l_2^2 s_2^2``, ``d_3^2 + 1``,
    ``2 + sin x``. False means "may vanish", not "vanishes".

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.vanishing import never_zero
    >>> l2, d3, x = sp.symbols("l_2 d_3 x", real=True)
    >>> never_zero(l2**2*sp.sin(x)**2 + 1), never_zero(-(d3**2 + 1)), never_zero(2 + sp.sin(x))
    (True, True, True)
    >>> never_zero(l2**2 + d3**2), never_zero(1 + l2*sp.sin(x)), never_zero(sp.sin(x))
    (False, False, False)
    """
    f = sp.sympify(f)
    if f.is_number:
        return bool(f != 0)
    if f.is_positive or f.is_negative:
        return True
    if not all(s.is_extended_real for s in f.free_symbols):
        return False
    e = sp.expand(f)
    for g in (e, -e):
        const, bound, ok = sp.S.Zero, sp.S.Zero, True
        for t in sp.Add.make_args(g):
            kind, c = _term_kind(t)
            if kind == "const":
                const += c
            elif kind == "bounded":
                bound += c
            elif kind != "nonneg":
                ok = False
                break
        if ok and (const - bound).is_positive:
            return True
    return False


def canonical_factor(f: sp.Expr) -> sp.Expr:
    """Strip a leading sign so that ``-sin(b)`` and ``sin(b)`` are one factor.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.vanishing import canonical_factor
    >>> b = sp.Symbol("b")
    >>> canonical_factor(-sp.sin(b)), canonical_factor(1 - b)
    (sin(b), b - 1)
    """
    if f.could_extract_minus_sign():
        return -f
    return f


def factors_of(d):
    """``[(factor, power)]`` of a product already factored piece by piece (see :func:`symkin.core.determinants.factor_pieces`).

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.vanishing import factors_of
    >>> x, y = sp.symbols("x y")
    >>> factors_of(-2*x**2*(x + y))
    [(x, 2), (x + y, 1)]
    """
    out = []
    for f in sp.Mul.make_args(d):
        base, e = f.as_base_exp()
        if base.free_symbols:
            out.append((base, int(e) if e.is_Integer else 1))
    return out


public(never_zero)  # symkin.never_zero: reprs and pickles name no internal module
