"""Singular sets: where a determinant vanishes, as simple conditions.

A :class:`Singularity` is one factor of a determinant together with the
condition that makes it vanish and, where the factor depends on a single
angle, the values of that angle in ``(-π, π]``.

Examples
--------
>>> from sympy import sin, cos, Symbol
>>> from symkin.singular import singular_conditions
>>> b = Symbol("beta", real=True)
>>> [s.condition for s in singular_conditions(-2*sin(b))]
[Eq(sin(beta), 0)]
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

__all__ = ["Singularity", "singular_conditions"]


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
    """

    factor: sp.Expr
    multiplicity: int
    variables: tuple
    values: object = None

    @property
    def condition(self) -> sp.Eq:
        """The condition ``factor = 0`` as a SymPy equation."""
        return sp.Eq(self.factor, 0)

    def __str__(self) -> str:
        text = f"{self.factor} = 0"
        if (self.values is not None and isinstance(self.values, sp.FiniteSet) and len(self.variables) == 1
                and self.factor != self.variables[0]):
            vals = ", ".join(sp.sstr(v) for v in self.values)
            text += f"  ({self.variables[0]} = {vals})"
        return text


def _canonical_factor(f: sp.Expr) -> sp.Expr:
    """Strip a leading sign so that ``-sin(b)`` and ``sin(b)`` are one factor."""
    if f.could_extract_minus_sign():
        return -f
    return f


def singular_conditions(det, angles=None) -> tuple[Singularity, ...]:
    """Factor ``det`` and list the conditions under which it vanishes.

    Parameters
    ----------
    det : sympy.Expr
        A determinant (already compact: factoring is fast on compact forms).
    angles : iterable of Symbol, optional
        Symbols to be solved for in ``(-π, π]`` when a factor depends on one
        of them only. Defaults to every free symbol.

    Returns
    -------
    tuple of Singularity
        Constant factors and sign dropped; empty if ``det`` never vanishes.

    Examples
    --------
    >>> from sympy import symbols, sin, cos
    >>> from symkin.singular import singular_conditions
    >>> l1, l2, t2 = symbols("l_1 l_2 theta_2", real=True)
    >>> [str(s) for s in singular_conditions(l1*l2*sin(t2), [t2])]
    ['l_1 = 0', 'l_2 = 0', 'sin(theta_2) = 0  (theta_2 = 0, pi)']
    """
    det = sp.sympify(det)
    if det == 0:
        return (Singularity(sp.S.Zero, 1, (), None),)
    angles = set(det.free_symbols if angles is None else angles)
    _, factors = sp.factor_list(det)
    out = []
    for f, m in factors:
        f = _canonical_factor(f)
        if not f.free_symbols or f.is_positive or f.is_negative:
            continue  # constants and factors that cannot vanish (positive link lengths)
        vars_ = tuple(sorted(f.free_symbols, key=sp.default_sort_key))
        values = None
        if len(vars_) == 1 and vars_[0] in angles:
            try:
                values = sp.solveset(f, vars_[0], sp.Interval.Lopen(-sp.pi, sp.pi))
            except (NotImplementedError, ValueError):
                values = None
        out.append(Singularity(f, int(m), vars_, values))
    out.sort(key=lambda s: sp.default_sort_key(s.factor))
    return tuple(out)
