r"""Small pieces of a document's math: the roots a condition gives, and the order of the notation block.

* :func:`roots_note` — ``θ_3 ∈ {atan2(−d_4, a_3), atan2(−d_4, a_3) + π}``
  beside a singular condition (LaTeX and plain text).
* :func:`notation_order` — the notation block lists ``c_1, s_1, c_2, …``
  by joint number, angles named after Greek letters in the alphabet's
  order (``c_α`` before ``c_β``), then sums of angles.

Examples
--------
>>> import sympy as sp
>>> from symkin import Singularity, coordinates
>>> from symkin.report.condition_notes import roots_note
>>> t3, = coordinates("theta_3")
>>> a3, d4 = sp.symbols("a_3 d_4", positive=True)
>>> f = a3*sp.sin(t3) + d4*sp.cos(t3)
>>> print(roots_note(Singularity(f, 1, (a3, d4, t3)))[0])
\theta_{3} \in \{\operatorname{atan2}(- d_{4}, a_{3}), \operatorname{atan2}(- d_{4}, a_{3}) + \pi\}
"""

from __future__ import annotations

import sympy as sp

from ..core.latex import LectureLatexPrinter

__all__ = ["roots_note", "notation_order"]


class _RootPrinter(LectureLatexPrinter):
    r"""The roots of a condition: ``atan2`` as one upright word, ``\operatorname{atan2}(-d_{4}, a_{3})``."""

    def _print_atan2(self, expr, exp=None):
        tex = r"\operatorname{atan2}(%s, %s)" % (self._print(expr.args[0]), self._print(expr.args[1]))
        return tex if exp is None else r"%s^{%s}" % (tex, exp)


def roots_note(singularity):
    r"""``(latex, plain)`` of the joint values a condition fixes, or ``None``.

    From :attr:`symkin.Singularity.solution` (one joint variable, any constant
    parameters), else from ``values`` (a factor in one symbol); ``None`` when
    the factor is the variable itself (``d_3 = 0`` says it already).

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import Singularity, coordinates
    >>> from symkin.report.condition_notes import roots_note
    >>> t5, d3 = coordinates("theta_5 d_3")
    >>> roots_note(Singularity(sp.sin(t5), 1, (t5,), sp.FiniteSet(0, sp.pi)))
    ('\\theta_{5} \\in \\{0, \\pi\\}', 'theta_5 in {0, pi}')
    >>> roots_note(Singularity(d3, 1, (d3,))) is None
    True
    """
    f, v, vals = singularity.factor, singularity.variables, singularity.values
    solved = getattr(singularity, "solution", None)
    if solved is None and isinstance(vals, sp.FiniteSet) and len(v) == 1:
        solved = v[0], tuple(vals)
    if solved is None or f == solved[0]:
        return None
    pr = _RootPrinter(compact=False)
    x, roots = solved
    if len(roots) == 1:
        return f"{pr.doprint(x)} = {pr.doprint(roots[0])}", f"{x} = {sp.sstr(roots[0])}"
    return (r"%s \in \{%s\}" % (pr.doprint(x), ", ".join(pr.doprint(r) for r in roots)),
            f"{x} in {{{', '.join(sp.sstr(r) for r in roots)}}}")


#: The Greek alphabet's order, for angles named after letters (α before β: Euler angles).
GREEK = ("alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa", "lambda", "mu",
         "nu", "xi", "omicron", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi", "omega")


def _angle_key(x):
    name = str(x)
    stem, _, sub = name.rpartition("_")
    if stem and sub.isdigit():
        return (0, int(sub), stem)
    if name.lower() in GREEK:
        return (1, GREEK.index(name.lower()), name)
    return (2, 0, name)


def notation_order(used):
    r"""Sort key of a notation entry ``(letter, index, argument)``: fewer angles first, each angle, ``c`` then ``s``.

    An angle is ordered by its joint number (``theta_2`` before
    ``theta_10``), an angle named after a Greek letter by the alphabet
    (``α, β, γ``; ``φ, ψ``), anything else by name.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.report.condition_notes import notation_order
    >>> a, b, t1, t2, t10 = sp.symbols("alpha beta theta_1 theta_2 theta_10")
    >>> u = [("s", "23", t2 + t1), ("c", "beta", b), ("s", "alpha", a), ("c", "alpha", a), ("c", "10", t10),
    ...      ("c", "2", t2)]
    >>> [x[:2] for x in sorted(u, key=notation_order)]
    [('c', '2'), ('c', '10'), ('c', 'alpha'), ('s', 'alpha'), ('c', 'beta'), ('s', '23')]
    """
    letter, _, arg = used
    terms = sorted(_angle_key(s) for s in arg.free_symbols)
    return (len(terms), terms, letter)
