"""Task rows: names of the twist's rows, presets, the default task of a Jacobian, and task determinants.

A task is a choice of rows of ``[V; ω]`` (``("v_x", "v_y", "omega_z")``
for a planar arm). :func:`default_task` picks, for a given Jacobian, the
rows a user of the lecture would take: a preset whose rows have full
generic rank, the rows in the arm's plane for a tilted planar arm, or the
non-zero rows. :func:`task_determinant` is the determinant (square rows),
Gram determinant (deficient) or maximal minors (redundant) of those rows.

References
----------
Ghosal, lecture 19, eq. 18 (the planar 3R's rows) and its singular set.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import sympy as sp

from ..core.determinants import RANK_TOL, block_det, factor_pieces, generic_rank, maximal_minors, numeric_samples
from ..core.singular_sets import factors_of
from ..errors import InputError, ShapeError

__all__ = ["ROW_NAMES", "TASKS", "task_rows", "default_task", "task_determinant", "MAX_MINORS"]


#: Names of the six rows of a twist ``[V; ω]``, in order.
ROW_NAMES = ("v_x", "v_y", "v_z", "omega_x", "omega_y", "omega_z")


#: Named tasks (row presets).
TASKS = {
    "full": ROW_NAMES,
    "position": ROW_NAMES[:3],
    "orientation": ROW_NAMES[3:],
    "planar": ("v_x", "v_y", "omega_z"),
}


def task_rows(task, row_names=ROW_NAMES) -> tuple:
    """Resolve a task (preset name or row names) against the rows a matrix has.

    Parameters
    ----------
    task : str or sequence of str
        ``"full"``, ``"position"``, ``"orientation"``, ``"planar"``, or row
        names such as ``("v_x", "v_y")``.
    row_names : sequence of str
        The rows available (in order).

    Returns
    -------
    tuple of str
        The task's rows, in the matrix's row order.

    Raises
    ------
    ValueError
        Unknown preset, unknown or repeated row name, or a row the matrix
        does not have.

    Examples
    --------
    >>> from symkin.kinematics.tasks import task_rows
    >>> task_rows("planar"), task_rows(("omega_z", "v_x"))
    (('v_x', 'v_y', 'omega_z'), ('v_x', 'omega_z'))
    """
    if isinstance(task, str):
        if task not in TASKS:
            raise InputError(f"unknown task {task!r}; use one of {', '.join(TASKS)} or row names "
                             f"from {', '.join(ROW_NAMES)}")
        names = TASKS[task]
    else:
        names = tuple(task)
        if not names or not all(isinstance(n, str) for n in names):
            raise InputError(f"a task is a preset name or a non-empty sequence of row names, not {task!r}")
        bad = [n for n in names if n not in ROW_NAMES]
        if bad:
            raise InputError(f"unknown row name {bad[0]!r}; rows are named {', '.join(ROW_NAMES)}")
        if len(set(names)) != len(names):
            raise InputError(f"task {task!r} names a row twice")
    missing = [n for n in names if n not in row_names]
    if missing:
        raise InputError(f"row {missing[0]} is not among this Jacobian's rows ({', '.join(row_names)})")
    return tuple(n for n in row_names if n in names)


def default_task(M, row_names=ROW_NAMES) -> tuple:
    """``(rows, reason)``: the task rows whose rank is the arm's singular set.

    The textbook choice, in this order, each taken only if its rows have
    full generic rank (:func:`symkin.core.determinants.generic_rank`: rank
    ``min(rows, joints)`` at seeded random configurations), so that the
    task's determinant is never identically zero:

    1. the non-zero rows, when there are no more of them than joints
       (planar 3R → planar rows, 6-axis arms → all rows, 7-axis arms → all
       rows by maximal minors);
    2. the position rows, when as many are non-zero as there are joints
       (planar 2R → v_x, v_y; RRP, SCARA without roll → v_x, v_y, v_z);
    3. the orientation rows, likewise (a spherical wrist);
    4. for a **planar arm** (the angular rows have rank one and a constant
       direction ``u``, the joint axes' common direction, and ``uᵀ J_v ≡ 0``)
       described in a frame tilted against its plane, the rows the presets
       would take in the plane's own frame: with rank three the planar rows
       (v in the plane, ω about u), with two joints the two velocities in
       the plane, with one joint ω. The rows are taken greedily -- the
       position rows most nearly in the plane first (smallest ``|u_i|``),
       then the angular row most nearly along ``u`` -- each kept if it
       raises the rank. They are a constant invertible combination of the
       rows in the plane's own frame, so the determinant (or each minor) is
       the planar one times a constant and the singular set is the planar
       arm's (``sin θ₂ = 0`` for a 2R);
    5. otherwise the Gram determinant ``det(JᵀJ)`` of the non-zero rows when
       J has full column rank (it is the same in every frame); when it has
       not (dependent columns), the first rows in row order that reach its
       rank (a redundant task).

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import robots, SerialChain, coordinates
    >>> from symkin.kinematics.tasks import default_task
    >>> default_task(robots.planar_2r().jacobian().matrix)
    (('v_x', 'v_y'), 'position rows: more non-zero twist rows than joints')

    A planar 2R whose plane is tilted by α₀ = 0.3 about x₀: its ω rows
    ``(ω_y, ω_z)`` are two but dependent, so the in-plane rows are taken:

    >>> t1, t2 = coordinates("theta_1 theta_2")
    >>> arm = SerialChain.from_dh([{"alpha": sp.Rational(3, 10), "theta": t1}, {"a": 1, "theta": t2}, {"a": 1}])
    >>> default_task(arm.jacobian(form="closed").matrix)[0]
    ('v_x', 'v_y')
    """
    return _default_task(sp.ImmutableMatrix(M), tuple(row_names))


@functools.lru_cache(maxsize=256)
def _default_task(M, row_names):
    nz_idx = [i for i in range(M.rows) if any(e != 0 for e in M.row(i))]
    nz = tuple(row_names[i] for i in nz_idx)
    n = M.cols
    if not nz:
        return nz, "non-zero rows"
    S = samples(M)
    if S is None:  # entries without numbers (undefined functions): the presets by their non-zero rows alone
        pos = tuple(x for x in nz if x in TASKS["position"])
        ori = tuple(x for x in nz if x in TASKS["orientation"])
        if len(nz) <= n:
            return nz, "non-zero rows"
        if len(pos) == n:
            return pos, "position rows: more non-zero twist rows than joints"
        if len(ori) == n:
            return ori, "orientation rows: more non-zero twist rows than joints (a wrist)"
        return nz, "non-zero rows (Gram determinant: fewer joints than rows, and not a positioning arm)"

    def full(names):
        return generic_rank(S, [row_names.index(r) for r in names]) == min(len(names), n)

    r = generic_rank(S, nz_idx)
    if len(nz) <= n and r == len(nz):
        return nz, "non-zero rows"
    pos = tuple(x for x in nz if x in TASKS["position"])
    if len(pos) == n and full(pos):
        return pos, "position rows: more non-zero twist rows than joints"
    ori = tuple(x for x in nz if x in TASKS["orientation"])
    if len(ori) == n and full(ori):
        return ori, "orientation rows: more non-zero twist rows than joints (a wrist)"
    u = _plane_normal(S, row_names)
    if u is not None:  # a planar arm in a frame tilted against its plane: the presets as in the plane's own frame
        lin = sorted((x for x in nz if x in TASKS["position"]), key=lambda x: round(abs(u["xyz".index(x[-1])]), 9))
        ang = sorted((x for x in nz if x in TASKS["orientation"]), key=lambda x: -round(abs(u["xyz".index(x[-1])]), 9))
        r_v = generic_rank(S, [row_names.index(x) for x in lin])
        normal = ", ".join(f"{c:.3g}" for c in u)
        why = f"planar rows: the joint axes are all along ({normal}) in this frame, the motion in the plane normal to it"
        if r == 3:                                # v in the plane and ω about u (the planar rows); redundant past 3
            return _greedy_rows(S, row_names, lin + ang, 3), why
        if n == 2 and r_v == 2:                   # the two velocities in the plane (a planar 2R)
            return _greedy_rows(S, row_names, lin, 2), why
        if n == 1 and ang:                        # ω about u
            return _greedy_rows(S, row_names, ang, 1), why
    if r == n:
        return nz, "non-zero rows (Gram determinant: fewer joints than rows, and not a positioning arm)"
    rows = _greedy_rows(S, row_names, nz, r)
    return rows, f"rows of full rank: J has rank {r} < {n} joints everywhere (dependent columns)"


def samples(M):
    """:func:`symkin.core.determinants.numeric_samples` of ``M``, or None where it has no numbers."""
    try:
        return numeric_samples(M)
    except (TypeError, ValueError, ArithmeticError):
        return None


def _greedy_rows(S, row_names, order, k):
    """The first ``k`` rows of ``order`` that each raise the generic rank, in the matrix's row order."""
    chosen = []
    for x in order:
        if len(chosen) == k:
            break
        if generic_rank(S, [row_names.index(y) for y in chosen + [x]]) == len(chosen) + 1:
            chosen.append(x)
    return tuple(x for x in row_names if x in chosen)


def _plane_normal(S, row_names):
    """The joint axes' common direction ``u`` of a planar arm (numbers), or None.

    Planar: at every sample the angular rows have rank one with the same
    direction (up to sign), and the linear rows have no component along it.
    Needs all six twist rows.
    """
    if tuple(row_names) != ROW_NAMES:
        return None
    u0 = None
    for M in S:
        Jv, Jw = M[:3], M[3:]
        if generic_rank(Jw[None]) != 1:
            return None
        U, _, _ = np.linalg.svd(Jw)
        u = U[:, 0].real
        if not np.allclose(U[:, 0].imag, 0, atol=RANK_TOL):
            return None
        if u0 is not None and abs(abs(u @ u0) - 1) > RANK_TOL ** 0.5:
            return None
        scale = max(np.linalg.norm(Jv), np.linalg.norm(Jw))
        if np.linalg.norm(u @ Jv) > RANK_TOL ** 0.5 * scale:
            return None
        u0 = u
    k = int(np.argmax(np.abs(u0)))
    return u0 * np.sign(u0[k])


def describe_rows(rows) -> str:
    for name, preset in TASKS.items():
        if tuple(rows) == preset:
            return f"{name} rows ({', '.join(rows)})"
    return f"rows {', '.join(rows)}"


def row_indices(rows, n):
    try:
        idx = [int(r) for r in rows]
    except (TypeError, ValueError):
        raise InputError(f"rows= takes row indices, not {rows!r}; use task= for row names") from None
    bad = [r for r in idx if not 0 <= r < n]
    if bad:
        raise ShapeError(f"row index {bad[0]} out of range for a matrix with {n} rows")
    if len(set(idx)) != len(idx):
        raise InputError(f"rows {rows!r} repeat a row")
    return sorted(idx)


def gram_redundant(minors):
    """``det(A Aᵀ) = Σ m_k²`` (Cauchy–Binet), with the factors common to all minors pulled out.

    The minors are products of irreducible factors (:func:`symkin.core.determinants.factor_pieces`),
    so the common part is read off their factor lists without factoring again.
    """
    def key(f):
        return -f if f.could_extract_minus_sign() else f

    lists = []
    for m in minors:
        if m == 0:
            continue
        coeff = sp.Mul(*[f for f in sp.Mul.make_args(m) if not f.free_symbols])
        fs = {}
        for f, k in factors_of(m):  # signs do not matter: every term is squared
            fs[key(f)] = fs.get(key(f), 0) + k
        lists.append((coeff, fs))
    if not lists:
        return sp.S.Zero
    common = {f: min(fs.get(f, 0) for _, fs in lists) for f in lists[0][1]}
    common = {f: k for f, k in common.items() if k > 0}
    g = sp.Mul(*[f ** k for f, k in common.items()])
    rest = sp.Add(*[(c * sp.Mul(*[f ** (k - common.get(f, 0)) for f, k in fs.items()])) ** 2 for c, fs in lists])
    return g ** 2 * rest


#: The most maximal minors a redundant task's singular set is derived from (C(joints, rows) of them).
MAX_MINORS = 120


def task_determinant(A, names, gram=False, rows=None):
    """``(det, description)`` of a task matrix ``A`` with rows ``names`` (uncached; see :meth:`Jacobian.determinant`).

    Square: det. Deficient (fewer columns): Gram ``det(AᵀA)``. Redundant:
    the tuple of factored maximal minors, or with ``gram`` the Gram
    determinant ``det(A Aᵀ) = Σ minors²``. ``rows`` is the rows' text in
    the description (default :func:`describe_rows` of ``names``).
    """
    A = sp.Matrix(A)
    how = rows if rows is not None else describe_rows(names) if names else "no rows"
    if A.rows == A.cols:
        return factor_pieces(block_det(A)), describe_determinant(A, how)
    if A.rows > A.cols:
        return factor_pieces(block_det(A.T * A)), describe_determinant(A, how)
    count = math.comb(A.cols, A.rows)
    if count > MAX_MINORS:
        raise InputError(f"the singular set of the {how} with {A.cols} joints needs all {count} maximal "
                         f"{A.rows}x{A.rows} minors (more than MAX_MINORS={MAX_MINORS}); choose fewer rows "
                         "(task=...) or check configurations numerically (the rank of J.lambdify()(q))")
    minors = tuple(factor_pieces(m) for m in maximal_minors(A))
    if gram:
        return gram_redundant(minors), f"Gram det(J Jᵀ) = Σ minors² of the {how} (redundant)"
    return minors, describe_determinant(A, how)


def describe_determinant(A, how) -> str:
    """What :func:`task_determinant` takes of ``A`` (whose rows are ``how``), in words."""
    if A.rows == A.cols:
        return f"det J of the {how}"
    if A.rows > A.cols:
        return f"Gram det(JᵀJ) of the {how} (fewer joints than rows)"
    return (f"the {math.comb(A.cols, A.rows)} maximal {A.rows}x{A.rows} minors of the {how} "
            "(redundant: rank is lost where all vanish together)")
