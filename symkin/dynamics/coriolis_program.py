r"""``C(q, q̇)`` of long chains as a program: the Christoffel form from the program of ``M``.

With ``p = M q̇`` (the generalised momentum) the Christoffel symbols sum to

    C = ½ Ṁ + ½ (∂p/∂q − (∂p/∂q)ᵀ),    Ṁ = Σ_i q̇_i ∂M/∂q_i,

since ``Σ_i c_{ijk} q̇_i = ½ (Σ_i q̇_i ∂M_{kj}/∂q_i + ∂p_k/∂q_j − ∂p_j/∂q_k)``.
Both pieces are forward-mode derivatives of the straight-line program of
``M`` (:func:`symkin.dynamics.programs.mass_matrix_program`): every
intermediate ``u = f(…)`` gets its derivative ``du = Σ ∂f/∂x dx`` as a
named statement (zeros folded), once along ``q̇`` for ``Ṁ`` and once per
coordinate for ``∂p/∂q``. So the program is ``n + 1`` times the size of
``M``'s (O(n³) for the composite-body ``M``'s O(n²): the PUMA 560's 1,729
operations against τ's 609), and ``Ṁ − 2C = ∂pᵀ/∂q − ∂p/∂q`` is
skew-symmetric by construction.

References
----------
Spong, Hutchinson and Vidyasagar, *Robot Modeling and Control*, eqs.
7.55–7.58 and Property 7.2; Ghosal, lecture 19, eqs. 13–16.
"""

from __future__ import annotations

import sympy as sp

from ..core.program import Program
from ..kinematics.program_propagation import Builder
from .programs import mass_matrix_program

__all__ = ["coriolis_program", "directional_derivative"]


def directional_derivative(b, assignments, outputs, tangent: dict, tag: str):
    """The derivative of a program's outputs along ``tangent`` (input symbol → its rate), as named statements.

    ``b`` is the :class:`~symkin.kinematics.program_propagation.Builder` the
    new statements go to (``d{tag}_<name>``); the program's own assignments
    must be in ``b`` already. Returns the outputs' derivatives (a matrix).
    """
    d = dict(tangent)
    for s, e in assignments:
        de = sp.S.Zero
        for x in e.free_symbols:
            dx = d.get(x)
            if dx is not None and dx != 0:
                de += sp.diff(e, x) * dx
        de = sp.expand(de)
        if de != 0:
            d[s] = b.name(de, f"d{tag}_{s}")

    def out(e):
        r = sp.S.Zero
        for x in e.free_symbols:
            dx = d.get(x)
            if dx is not None and dx != 0:
                r += sp.diff(e, x) * dx
        return sp.expand(r)

    return sp.Matrix(outputs).applyfunc(out)


def coriolis_program(chain, progress=None) -> Program:
    r"""``C(q, q̇)`` (Christoffel-consistent: ``Ṁ − 2C`` skew) as a :class:`symkin.Program`.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.coriolis_program import coriolis_program
    >>> from symkin.core.simplification import trig_equal
    >>> arm = robots.planar_3r().with_inertia("symbolic")
    >>> p = coriolis_program(arm)
    >>> p.shape, trig_equal(p.expand(), arm.coriolis_matrix().matrix)
    ((3, 3), True)

    References
    ----------
    Spong, Hutchinson and Vidyasagar, eqs. 7.55–7.58.
    """
    Mp = mass_matrix_program(chain, progress)
    coords = tuple(chain.coordinates)
    rates = tuple(chain.rates)
    n = len(coords)
    b = Builder({s for s, _ in Mp.assignments} | Mp.free_symbols | set(rates))
    b.assignments = list(Mp.assignments)
    b.known = {e: s for s, e in Mp.assignments}
    M = sp.Matrix(Mp.outputs)
    Mdot = directional_derivative(b, Mp.assignments, M, dict(zip(coords, rates)), "t")
    # p = M q̇, named, then ∂p/∂q_j column by column
    p_stmts, first = [], len(b.assignments)
    for k in range(n):
        pk = b.name(sp.expand(sum((M[k, i] * rates[i] for i in range(n)), sp.S.Zero)), f"mom_{k + 1}")
        p_stmts.append(pk)
    base = list(Mp.assignments) + b.assignments[first:]   # what p depends on: M's program, not Ṁ's statements
    P = sp.Matrix(p_stmts)
    Jp = sp.zeros(n, n)
    for j, q in enumerate(coords):
        Jp[:, j] = directional_derivative(b, base, P, {q: sp.S.One}, f"q{j + 1}")
    C = ((Mdot + Jp - Jp.T) / 2).applyfunc(sp.expand)
    return Program(b.assignments, C, coords + rates, "C", None, chain.name, parameters=chain.parameters,
                   arg_groups=(coords, rates))
