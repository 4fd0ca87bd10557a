r"""The joint values a singular condition fixes: one joint variable, constant parameters.

A factor of a determinant that contains one joint variable (a
:class:`~symkin.core.coordinates.Coordinate`) and any number of constant
parameters fixes that joint: ``a_3 s_3 + d_4 c_3 = 0`` gives
``θ_3 = atan2(−d_4, a_3)`` and ``θ_3 = atan2(−d_4, a_3) + π``; ``s_5 = 0``
gives ``θ_5 = 0, π``; ``d_3 − a_1 = 0`` (a prismatic joint) ``d_3 = a_1``.
A factor in constant parameters only (``a_2 = 0``) is a condition on the
design, not on the configuration.

* :func:`joint_variables` — the coordinates a factor involves.
* :func:`condition_roots` — ``(variable, roots)`` of a factor in one joint variable, or ``None``.

Examples
--------
>>> import sympy as sp
>>> from symkin import coordinates
>>> from symkin.core.condition_roots import condition_roots
>>> t3, = coordinates("theta_3")
>>> a3, d4 = sp.symbols("a_3 d_4", positive=True)
>>> condition_roots(a3*sp.sin(t3) + d4*sp.cos(t3))
(theta_3, (atan2(-d_4, a_3), atan2(-d_4, a_3) + pi))
"""

from __future__ import annotations

import sympy as sp

from .coordinates import Coordinate

__all__ = ["joint_variables", "condition_roots"]


def joint_variables(f) -> tuple:
    """The joint variables (:class:`~symkin.core.coordinates.Coordinate` atoms) of ``f``, sorted.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import coordinates
    >>> from symkin.core.condition_roots import joint_variables
    >>> t2, t3 = coordinates("theta_2 theta_3")
    >>> joint_variables(sp.Symbol("a_2") * sp.cos(t2 + t3)), joint_variables(sp.Symbol("a_2"))
    ((theta_2, theta_3), ())
    """
    return tuple(sorted((s for s in sp.sympify(f).free_symbols if isinstance(s, Coordinate)),
                        key=sp.default_sort_key))


def _trig_in(f, v) -> bool:
    return any(v in g.free_symbols for g in f.atoms(sp.sin, sp.cos, sp.tan))


def condition_roots(f):
    r"""``(variable, roots)`` where ``f = 0`` fixes its only joint variable (roots a tuple), else ``None``.

    * ``f`` in the variable alone: its roots, angles in ``(-π, π]`` (a joint
      that turns: ``f`` has sines or cosines of it), displacements over the
      reals (``f`` is a polynomial in it);
    * ``A \sin θ + B \cos θ`` with constant-parameter ``A, B``:
      ``θ = \operatorname{atan2}(−B, A)`` and that plus ``π`` (printed as
      written: the signs of ``A`` and ``B`` need not be known);
    * linear in a displacement ``d``: ``d = −C/B``.

    Anything else (two joint variables, ``A \sin θ + B \cos θ + C`` with
    ``C ≠ 0``, whose roots exist only for some parameters) gives ``None``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import coordinates
    >>> from symkin.core.condition_roots import condition_roots
    >>> t5, d3 = coordinates("theta_5 d_3")
    >>> a1 = sp.Symbol("a_1", positive=True)
    >>> condition_roots(sp.sin(t5)), condition_roots(d3 - a1), condition_roots(a1 + sp.sin(t5) * d3)
    ((theta_5, (0, pi)), (d_3, (a_1,)), None)
    """
    f = sp.sympify(f)
    jv = joint_variables(f)
    if len(jv) != 1:
        return None
    v = jv[0]
    angle = _trig_in(f, v)
    if f.free_symbols == {v}:
        domain = sp.Interval.Lopen(-sp.pi, sp.pi) if angle else sp.S.Reals
        try:
            roots = sp.solveset(f, v, domain)
        except (NotImplementedError, ValueError):
            return None
        return (v, tuple(sorted(roots, key=sp.default_sort_key))) if isinstance(roots, sp.FiniteSet) and len(roots) else None
    if not angle:
        p = sp.Poly(f, v) if f.is_polynomial(v) else None
        if p is None or p.degree() != 1:
            return None
        B, C = p.all_coeffs()
        return v, (sp.cancel(-C / B),)
    S, K = sp.Dummy("S"), sp.Dummy("K")
    g = sp.expand(f).subs({sp.sin(v): S, sp.cos(v): K})
    if v in g.free_symbols or not g.is_polynomial(S, K):
        return None
    p = sp.Poly(g, S, K)
    if p.total_degree() != 1:
        return None
    A, B, C = p.coeff_monomial(S), p.coeff_monomial(K), p.coeff_monomial(1)
    if C != 0 or A == 0 or B == 0:
        return None
    r = sp.atan2(-B, A, evaluate=False)
    return v, (r, r + sp.pi)
