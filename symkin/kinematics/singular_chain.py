r"""Singular sets and determinants of a chain's Jacobian: the task rows, where they lose rank.

:func:`singularities` and :func:`determinant` take a :class:`~symkin.kinematics.jacobian.Jacobian`,
a chain or a plain matrix (moved here from :mod:`symkin.kinematics.jacobian`; ``symkin.singularities`` and
``symkin.kinematics.determinant`` name them). A chain is analysed through its most compact Jacobian
(:func:`~symkin.kinematics.jacobian.compact_jacobian`); a chain ending in a fixed tail of tool
frames (:mod:`symkin.kinematics.tool_tail`) through that of its last moving frame when the task
is all six rows, whose determinant and maximal minors a rigid tail does not change.

References
----------
Ghosal, lecture 19 (singularities in the velocity domain).

Examples
--------
>>> from symkin import robots
>>> from symkin.kinematics.singular_chain import singularities
>>> [str(c) for c in singularities(robots.planar_2r())]
['sin(theta_2) = 0  (theta_2 = 0, pi)']
"""

from __future__ import annotations

import math

import sympy as sp

from ..errors import InputError, InputTypeError, SizeLimitError
from ..core.singular_sets import SingularSet, size_refusal
from ..model.chain_model import ChainModel
from .tasks import MAX_MINORS, ROW_NAMES, default_task, task_rows
from .jacobian import Jacobian, compact_jacobian, jacobian
from .singular_matrix import jacobian_singularities
from .tool_tail import moving_end
from ..lazy import public

__all__ = ["singularities", "determinant"]


def determinant(J, task=None, rows=None, gram: bool = False):
    """``(det, description)``: the factored determinant of the task rows and what was taken.

    For a redundant task without ``gram``, ``det`` is the tuple of factored
    maximal minors.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.kinematics.singular_chain import determinant
    >>> determinant(robots.planar_3r().jacobian())
    (l_1*l_2*sin(theta_2), 'det J of the planar rows (v_x, v_y, omega_z)')
    """
    J = _as_jacobian(J, task, rows)
    return J.determinant(task=task, rows=rows, gram=gram)


def _all_six(task, rows) -> bool:
    """Whether ``task``/``rows`` ask for all six rows, or leave it to the default task (``None``)."""
    if rows is not None:
        return sorted(rows) == list(range(6))
    return task is None or task_rows(task) == ROW_NAMES


def _as_jacobian(J, task=None, rows=None) -> Jacobian:
    if isinstance(J, Jacobian):
        return J
    if isinstance(J, ChainModel):
        m = moving_end(J)
        if 0 < m < J.n_frames and _all_six(task, rows):
            # a fixed tool tail: all six rows have the wrist's determinant and minors (fewer rows keep the tool
            # point, whose position rows differ from the wrist's)
            C = compact_jacobian(J, m)
            if C.task == ROW_NAMES:
                return C
        return compact_jacobian(J)
    try:
        M = sp.ImmutableMatrix(J)
    except (TypeError, ValueError, sp.SympifyError):
        raise InputTypeError(f"expected a Jacobian, a chain or a matrix, not {type(J).__name__}") from None
    names = ROW_NAMES if M.rows == 6 else tuple(f"row_{i}" for i in range(M.rows))
    coords = tuple(sorted(M.free_symbols, key=sp.default_sort_key))
    return Jacobian.make(M, coordinates=coords, frame=None, link=None, point=sp.ImmutableMatrix.zeros(3, 1),
                            chain=None, row_names=names, task=default_task(M, names)[0])


def singularities(J, task=None, rows=None, gram: bool = False) -> SingularSet:
    """Where the task rows of a Jacobian lose rank, as simple conditions.

    Square task rows: ``det`` fully factored, one condition per factor that
    can vanish. Deficient (fewer joints than rows): the Gram determinant
    ``det(JᵀJ)``. Redundant (more joints than rows): the maximal minors;
    a factor common to all of them is a condition, and the families on
    which they all vanish together are derived in closed form
    (:func:`symkin.kinematics.redundant_families.redundant_families`); with ``gram=True`` also
    the Gram determinant ``Σ minors²``. Factors that can never vanish
    (``1 + l²s²``, positive lengths) are dropped and listed in ``dropped``.

    Parameters
    ----------
    J : Jacobian, SerialChain or Matrix
        A chain is analysed through its most compact Jacobian (frame and
        point chosen to make J block-triangular where possible). A chain
        ending in a fixed tail of tool frames (a flange, a hand, a TCP) is
        analysed at its last moving frame's origin when its task is all six
        rows: the tail moves the reference point and rotates the rows, a
        transformation of determinant one, so the determinant and the
        maximal minors are the same and that Jacobian is the cheaper one.
        For fewer rows (the position rows of a 3-joint arm) the tool point
        matters and is kept.
    task : str or sequence of str, optional
        ``"full"``, ``"position"``, ``"orientation"``, ``"planar"`` or row
        names; default :func:`default_task`.
    rows : sequence of int, optional
        Row indices instead of ``task``.
    gram : bool
        For a redundant task, also form the Gram determinant.

    Returns
    -------
    SingularSet
        The conditions (and families), with ``task``, ``determinant``,
        ``dropped`` and ``description``.

    Examples
    --------
    >>> from symkin import robots, singularities
    >>> s = singularities(robots.puma560())
    >>> s.task
    ('v_x', 'v_y', 'v_z', 'omega_x', 'omega_y', 'omega_z')
    >>> [str(c) for c in s]  # doctest: +NORMALIZE_WHITESPACE
    ['a_3*sin(theta_3) + d_4*cos(theta_3) = 0',
     'a_2*cos(theta_2) + a_3*cos(theta_2 + theta_3) - d_4*sin(theta_2 + theta_3) = 0',
     'sin(theta_5) = 0  (theta_5 = 0, pi)']
    """
    _refuse_too_many_minors(J, task, rows)
    name = f"{J.name}: " if isinstance(J, ChainModel) else ""
    try:
        J = _as_jacobian(J, task, rows)
    except SizeLimitError as exc:
        raise size_refusal(exc, name) from None
    return jacobian_singularities(J, task, rows, gram, name)


def _refuse_too_many_minors(chain, task, rows) -> None:
    """Before any closed form of a long chain: refuse a default task that needs more than MAX_MINORS minors.

    The rows that are not identically zero come from the program form (built in a fraction of a second), so
    a 20-joint planar snake is refused at once instead of after its closed-form Jacobian.
    """
    if not isinstance(chain, ChainModel) or task is not None or rows is not None or chain.dof <= 6:
        return
    P = jacobian(chain, form="program")
    nonzero = sum(1 for r in range(6) if any(e != 0 for e in P.outputs[r, :]))
    if nonzero < chain.dof and math.comb(chain.dof, nonzero) > MAX_MINORS:
        raise InputError(f"{chain.name}: the singular set of {nonzero} task rows of a {chain.dof}-joint chain "
                         f"needs all {math.comb(chain.dof, nonzero)} maximal {nonzero}x{nonzero} minors (more than "
                         f"MAX_MINORS={MAX_MINORS}); choose the rows (task=...) or check configurations "
                         "numerically (the rank of J.lambdify()(q))")


public(singularities, determinant)  # symkin.singularities: reprs and pickles name no internal module
