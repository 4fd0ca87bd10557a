"""The singular set of a Jacobian's task rows, from the Jacobian alone (no chain is derived here).

:func:`jacobian_singularities` is the matrix-level half of
:func:`symkin.kinematics.singular_chain.singularities`: it takes a
:class:`~symkin.kinematics.jacobian.Jacobian` (or anything with its
determinant methods) and never builds one, so
:meth:`Jacobian.singularities <symkin.kinematics.jacobian.Jacobian.singularities>`
and the chain-level function share it without an import circle.

It reads the Jacobian through its public methods only:
:meth:`~symkin.kinematics.jacobian.Jacobian.task_matrix`,
:meth:`~symkin.kinematics.jacobian.Jacobian.generic_rank`,
:meth:`~symkin.kinematics.jacobian.Jacobian.determinant`,
:meth:`~symkin.kinematics.jacobian.Jacobian.describe_task` and
:meth:`~symkin.kinematics.jacobian.Jacobian.independent_task`.

Examples
--------
>>> from symkin import robots
>>> from symkin.kinematics.singular_matrix import jacobian_singularities
>>> J = robots.planar_3r().jacobian()
>>> jacobian_singularities(J, task="planar").determinant
l_1*l_2*sin(theta_2)

References
----------
Ghosal, *Velocity and Static Analysis of Manipulators*, the singularities after eq. 18 (det J = 0).
"""

from __future__ import annotations

import sympy as sp

from ..errors import DependentRowsError, SizeLimitError
from ..core.singular_sets import SingularSet, size_refusal, split_factors
from .tasks import describe_determinant, gram_redundant

__all__ = ["jacobian_singularities"]


def jacobian_singularities(J, task=None, rows=None, gram: bool = False, name: str = "") -> SingularSet:
    """The singular set of the task rows of the Jacobian ``J`` (see :func:`symkin.singularities`).

    ``name`` (``"puma560: "``) starts the message of a size refusal.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.kinematics.singular_matrix import jacobian_singularities
    >>> [str(c) for c in jacobian_singularities(robots.planar_2r().jacobian())]
    ['sin(theta_2) = 0  (theta_2 = 0, pi)']
    """
    A, names = J.task_matrix(task, rows)
    coords = J.coordinates
    r = J.generic_rank(task, rows)
    if r < min(A.shape):
        raise DependentRowsError(f"{describe_determinant(A, J.describe_task(task, rows))}: {_dependent_advice(J)} "
                                 f"(rank {r} < {min(A.shape)} in every configuration, so the determinant is "
                                 "identically zero and names no singular set)")
    try:
        d, how = J.determinant(task, rows)
    except SizeLimitError as exc:
        raise size_refusal(exc, name, f"the determinant of {A.rows}x{A.cols} task rows") from None
    if not isinstance(d, tuple):
        conds, dropped = split_factors(d, coords, factored=True)
        method = "det" if A.rows == A.cols else "gram"
        return SingularSet(conds, task=names, method=method, determinant=d, dropped=dropped, description=how,
                           frame=J.frame)
    from .redundant_families import costly_roots, redundant_families

    # a minor that is identically zero vanishes everywhere: rank is lost where the others vanish together
    found = [split_factors(m, coords, factored=True) for m in d if m != 0]
    sets = [{s.factor: s for s in c} for c, _ in found]
    common = set(sets[0]).intersection(*sets[1:]) if sets else set()
    conds = tuple(sorted((sets[0][f] for f in common), key=lambda s: sp.default_sort_key(s.factor)))
    factors = {s.factor for c, _ in found for s in c}
    angles = None
    if J.chain is not None:   # a coordinate is an angle unless it drives a joint that slides
        angles = {q for q in coords if not J.chain.steps[J.chain.joint_frame(q) - 1].joint.translates}
    params = None if J.chain is None else J.chain.parameters
    fams = redundant_families(A, coords, params, factors, angles=angles)
    fams = tuple(f for f in fams if not any(c.factor in common for c in f.conditions))
    skipped = costly_roots(A, coords, factors - common, angles)
    if skipped:
        how += (f"; families through {len(skipped)} one-variable factor{'s' if len(skipped) > 1 else ''} of the "
                "minors not tried (roots that are not rational multiples of pi: an exact proof would take "
                "minutes; they are listed in untried: test such configurations numerically)")
    det = gram_redundant(d) if gram else d
    return SingularSet(conds + fams, task=names, method="minors", determinant=det, exact=False,
                       description=how, minors=d, frame=J.frame, untried=skipped)


def dependent_note(J, A, names) -> str:
    """``": identically zero: ..."`` when the rows ``A`` of ``J`` are dependent everywhere, else ``""``.

    ``(A, names)`` as :meth:`~symkin.kinematics.jacobian.Jacobian.task_matrix`
    gives them; the advice names :meth:`~symkin.kinematics.jacobian.Jacobian.independent_task`.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.kinematics.singular_matrix import dependent_note
    >>> J = robots.planar_2r().jacobian()
    >>> dependent_note(J, *J.task_matrix())
    ''
    >>> dependent_note(J, *J.task_matrix(("v_z", "omega_x")))
    ": identically zero, these rows are dependent everywhere; choose task=('v_x', 'v_y'), whose rows are independent"
    """
    if not names or J.generic_rank(task=names) >= min(A.shape):
        return ""
    return ": identically zero, " + _dependent_advice(J)


def _dependent_advice(J) -> str:
    rows, of_full = J.independent_task()
    if not rows:
        return "the rows are dependent everywhere (J is zero): no task has a singular set"
    where = " of all six rows" if of_full else ""
    return f"these rows are dependent everywhere; choose task={rows!r}{where}, whose rows are independent"
