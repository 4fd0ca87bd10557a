r"""Manipulator Jacobians: geometric (any frame, any point), task rows, singular sets.

The geometric Jacobian maps joint rates to the twist ``[V; ω]`` of a point
fixed in a link (linear rows first, as in the lecture). Its columns are read
off the outward propagation (eqs. 13–16): ``{}^NV_N`` and ``{}^Nω_N`` are
linear in the rates, and column k holds the coefficients of ``q̇_k``, so
``[V; ω] = J q̇`` holds by construction. Described in frame {j},
``{}^jJ = diag({}^j_NR, {}^j_NR) {}^NJ``; a point ``{}^Np`` fixed in {N}
moves with ``V_p = V_N + ω_N × p``.

**Task rows.** A Jacobian's rows are named ``v_x v_y v_z omega_x omega_y
omega_z``. Determinants and singular sets are of a *task*: a preset
(``"full"``, ``"position"``, ``"orientation"``, ``"planar"`` = v_x, v_y,
ω_z) or explicit row names. The default (:func:`default_task`) gives the
textbook answer: the non-zero rows when there are no more of them than
joints (planar 3R → planar rows, 6-axis arms → all rows, 7-axis arms → all
rows by maximal minors); otherwise the position rows when there are as many
as joints (planar 2R → v_x, v_y; RRP, RRR elbow, SCARA without roll →
v_x, v_y, v_z); otherwise the orientation rows when there are as many
(a spherical wrist → ω_x, ω_y, ω_z); for a planar arm described in a frame
tilted against its plane (DH ``α₀ ≠ 0``, a URDF base ``rpy``, joint axes
not along a frame axis), the rows the same rule takes in the plane's own
frame; otherwise the Gram determinant ``det(JᵀJ)`` of the non-zero rows.
Every candidate must have full generic rank, so the default task's
determinant is never identically zero. Every determinant and singular set
says which rows it used, and in which frame when that matters (``rows v_x,
v_y in frame 2``: rows of a frame whose rotation from {0} mixes the task's
axes with others). Rows that are dependent everywhere (an explicit
``task=``) have no singular set: :func:`singularities` raises
:class:`symkin.errors.DependentRowsError` naming a task that works.

``det`` of square task rows does not depend on the frame of description
nor on the reference point (both change J by a factor of determinant one;
likewise every maximal minor), so :func:`singularities` computes it where J
is most compact.

References
----------
Ghosal, lecture 19, eqs. 13–18; the lecture's outline (manipulator
Jacobians, singularities in the velocity domain).

Examples
--------
>>> from symkin import robots
>>> J = robots.planar_3r().jacobian()
>>> J.shape, J.task
((6, 3), ('v_x', 'v_y', 'omega_z'))
>>> [str(s) for s in J.singularities()]
['sin(theta_2) = 0  (theta_2 = 0, pi)']
"""

from __future__ import annotations

import math

from functools import partial

import sympy as sp

from ..errors import InputError, SizeLimitError
from ..core.coordinates import rate_coefficients
from ..core.results import FrameVector, MatrixResult
from ..spatial.rotations import as_vector3
from ..core.simplification import CHAIN, matmul, simplify_with
from ..core.determinants import generic_rank
from .tasks import (MAX_MINORS, ROW_NAMES, default_task, describe_determinant, describe_rows,
                    gram_redundant, row_indices, samples, task_determinant, task_rows)
from . import tool_tail
from .singular_matrix import dependent_note, jacobian_singularities
from ..model.form import resolve_form
from ..model.store import result_key, store_of
from .velocities import link_velocities
from ..lazy import public

__all__ = ["Jacobian", "jacobian", "compact_jacobian", "point_velocity"]


class Jacobian(MatrixResult):
    r"""A geometric Jacobian: a SymPy matrix with what it refers to.

    It is an ``ImmutableMatrix`` (see :mod:`symkin.core.results`): everything a
    SymPy Matrix does works and gives the plain matrix's answer, except the
    two methods redefined on purpose: ``det`` (of the task rows, for any
    shape) and ``lambdify``.

    Attributes
    ----------
    matrix : ImmutableMatrix
        The entries, rows ``row_names`` (``[V; ω]`` for a full Jacobian).
    coordinates : tuple
        The joint variables, one per column.
    frame : int
        The frame whose axes the rows are described in.
    link : int
        The frame (link) the point is fixed in.
    point : ImmutableMatrix
        The point, in the coordinates of ``link``.
    chain : SerialChain or None
    row_names : tuple of str
        The name of each row (``v_x`` … ``omega_z``).
    task : tuple of str
        The rows :meth:`det` and :meth:`singularities` use by default
        (see :func:`default_task`).

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import robots
    >>> J = robots.planar_2r().jacobian()
    >>> J.det(), J.task
    (l_1*l_2*sin(theta_2), ('v_x', 'v_y'))
    >>> (J @ sp.Matrix(J.rates()))[0]
    -l_2*sin(theta_1 + theta_2)*theta_2_dot + (-l_1*sin(theta_1) - l_2*sin(theta_1 + theta_2))*theta_1_dot
    """

    _meta = ("coordinates", "frame", "link", "point", "chain", "row_names", "task")

    @property
    def linear(self) -> sp.ImmutableMatrix:
        """The rows of ``V`` (those of ``v_x, v_y, v_z`` present)."""
        return self._named(("v_x", "v_y", "v_z"))

    @property
    def angular(self) -> sp.ImmutableMatrix:
        """The rows of ``ω`` (those of ``omega_x, omega_y, omega_z`` present)."""
        return self._named(("omega_x", "omega_y", "omega_z"))

    def _named(self, names):
        idx = [i for i, r in enumerate(self.row_names) if r in names]
        return self.matrix.extract(idx, list(range(self.cols)))

    def rates(self):
        """The joint rates, one per column."""
        return tuple(q.rate for q in self.coordinates)

    def rows_of(self, task) -> sp.ImmutableMatrix:
        """The matrix of a task's rows (preset or names).

        Examples
        --------
        >>> from symkin import robots
        >>> robots.planar_2r().jacobian().rows_of("position").shape
        (3, 2)
        """
        return self._named(task_rows(task, self.row_names))

    def task_matrix(self, task=None, rows=None):
        """``(A, names)``: the matrix of the task rows and the names of its rows, in this Jacobian's row order.

        What :meth:`det`, :meth:`determinant` and :meth:`singularities`
        take the determinant of.

        Parameters
        ----------
        task : str or sequence of str, optional
            A preset (``"full"``, ``"position"``, ``"orientation"``,
            ``"planar"``) or row names; default :attr:`task`.
        rows : sequence of int, optional
            Row indices instead of ``task`` (not both).

        Returns
        -------
        (ImmutableMatrix, tuple of str)

        Raises
        ------
        InputError
            Both ``task`` and ``rows``, an unknown preset or row name, a
            repeated row.
        ShapeError
            A row index out of range.

        Examples
        --------
        >>> from symkin import robots
        >>> J = robots.planar_3r().jacobian()
        >>> A, names = J.task_matrix()
        >>> A.shape, names
        ((3, 3), ('v_x', 'v_y', 'omega_z'))
        >>> J.task_matrix(rows=[5, 0])[1]
        ('v_x', 'omega_z')
        """
        if rows is not None and task is not None:
            raise InputError("give task= or rows=, not both")
        if rows is not None:
            idx = row_indices(rows, self.rows)
            names = tuple(self.row_names[i] for i in idx)
            return self.matrix.extract(idx, list(range(self.cols))), names
        names = self.task if task is None else task_rows(task, self.row_names)
        return self._named(names), names

    def determinant(self, task=None, rows=None, gram: bool = False):
        """``(det, description)`` of the task rows; see :func:`determinant`."""
        A, names = self.task_matrix(task, rows)
        return self._cached_determinant(A, names, gram)

    def _cached_determinant(self, A, names, gram):
        """Determinant (or minors) of ``A``, cached on this result.

        For all six rows of the last frame's Jacobian, the determinant and
        every maximal minor are the same in every frame and at every point
        of that frame (both change J by a factor of determinant one), so
        they are computed on the chain's most compact Jacobian; for a chain
        ending in a fixed tail of tool frames, on that of the last moving
        frame's origin (the tail is a rigid twist transformation of
        determinant one, and the wrist's Jacobian is the cheaper). Rows that
        are dependent everywhere (:meth:`generic_rank`) give zero at once,
        and the description says so.
        """
        cache = self.__dict__.setdefault("_determinants", {})
        key = (names, bool(gram))
        if key not in cache:
            rows = self._rows_text(names)
            if gram and A.rows < A.cols:  # Σ minors², from the cached minors
                minors, how = self._cached_determinant(A, names, False)
                cache[key] = (gram_redundant(minors), f"Gram det(J Jᵀ) = Σ minors² of the {rows} (redundant)"
                              + dependent_note(self, A, names))
                return cache[key]
            ch = self.chain
            if names == ROW_NAMES and ch is not None and self.link == ch.n_frames and A.shape == self.shape:
                m = tool_tail.moving_end(ch)   # a fixed tail changes neither the determinant nor the minors
                C = compact_jacobian(ch, None if m in (0, ch.n_frames) else m)
                if C is not self:  # the chain caches C, so its determinants are shared
                    cache[key] = C._cached_determinant(C.matrix, names, gram)
                    return cache[key]
            if self._rank_of(A, names) < min(A.shape) and (A.rows >= A.cols
                                                                 or math.comb(A.cols, A.rows) <= MAX_MINORS):
                d = sp.S.Zero if A.rows >= A.cols else (sp.S.Zero,) * math.comb(A.cols, A.rows)
                cache[key] = (d, describe_determinant(A, rows) + dependent_note(self, A, names))
            else:
                cache[key] = task_determinant(A, names, gram, rows=rows)
        return cache[key]

    def generic_rank(self, task=None, rows=None) -> int:
        """The rank of the task rows almost everywhere: at seeded random configurations, cached.

        :func:`symkin.core.determinants.generic_rank` of the rows at random
        joint values (and parameter values where none is published). Less
        than ``min(A.shape)``: the rows are dependent in every
        configuration, their determinant is identically zero and they have
        no singular set. Rows without numbers to sample count as independent.

        Parameters
        ----------
        task, rows
            As for :meth:`task_matrix` (default :attr:`task`).

        Returns
        -------
        int

        Examples
        --------
        >>> from symkin import robots
        >>> J = robots.planar_3r().jacobian()
        >>> J.generic_rank(), J.generic_rank("position"), J.generic_rank("full")
        (3, 2, 3)
        """
        return self._rank_of(*self.task_matrix(task, rows))

    def _rank_of(self, A, names) -> int:
        """:meth:`generic_rank` of the rows ``A`` named ``names`` (of :meth:`task_matrix`), cached by name."""
        cache = self.__dict__.setdefault("_ranks", {})
        if names not in cache:
            S = samples(A)
            cache[names] = min(A.shape) if S is None else generic_rank(S)  # no numbers: taken as independent
        return cache[names]

    def describe_task(self, task=None, rows=None) -> str:
        """The task rows in words, with the frame they are described in unless their determinant is that of ⁰J's rows.

        The rows of ``{}^jJ`` are ``diag({}^j_0R, {}^j_0R)`` times those of
        ``{}^0J``; when ``{}^j_0R`` maps the task's axes among themselves
        (all six rows; the planar rows of frames whose z axes are parallel),
        the task's determinant is the same in both frames up to sign and
        the frame is not named. Otherwise the text says ``in frame j``.
        :meth:`determinant` and :class:`~symkin.errors.DependentRowsError`
        describe their rows so.

        Parameters
        ----------
        task, rows
            As for :meth:`task_matrix` (default :attr:`task`).

        Returns
        -------
        str

        Examples
        --------
        >>> from symkin import robots
        >>> J = robots.planar_2r().jacobian(frame=2)
        >>> J.describe_task(), J.describe_task(("v_x", "v_z"))
        ('rows v_x, v_y', 'rows v_x, v_z in frame 2')
        """
        return self._rows_text(self.task_matrix(task, rows)[1])

    def _rows_text(self, names) -> str:
        """:meth:`describe_task` of the rows named ``names``."""
        text = describe_rows(names)
        j = self.frame
        if j is None or j == 0 or self.chain is None or tuple(names) == ROW_NAMES or not set(names) <= set(ROW_NAMES):
            return text
        R = self.chain.rotation(j, 0).T  # ^j_0R
        for axes in ([r for r in ("v_x", "v_y", "v_z") if r in names],
                     [r for r in ("omega_x", "omega_y", "omega_z") if r in names]):
            keep = ["xyz".index(r[-1]) for r in axes]
            if any(R[a, b] != 0 for a in keep for b in range(3) if b not in keep):
                return f"{text} in frame {j}"
        return text

    def independent_task(self):
        """``(rows, of_full)``: a task whose rows are independent, to use where the asked rows are dependent.

        This Jacobian's default task (:attr:`task`, of full generic rank by
        construction; empty for a Jacobian that is zero); for a Jacobian of
        a few rows only (``jacobian(task=...)``), the default task of all
        six rows of the same point in the same frame when that is not within
        these rows, and then ``of_full`` is ``True``.
        :class:`~symkin.errors.DependentRowsError` names this task.

        Returns
        -------
        (tuple of str, bool)

        Examples
        --------
        >>> from symkin import robots
        >>> robots.planar_2r().jacobian().independent_task()
        (('v_x', 'v_y'), False)
        >>> J = robots.planar_2r().jacobian(task=("v_z", "omega_x"))   # both rows zero
        >>> J.task, J.independent_task()
        ((), (('v_x', 'v_y'), True))
        """
        ch = self.chain
        if ch is not None and self.row_names != ROW_NAMES and self.frame is not None and self.link is not None:
            try:   # the free function: the chain may be a bare model, without the façade's methods
                full = jacobian(ch, frame=self.frame, point=None if self.point.is_zero_matrix else self.point,
                                link=self.link, form="closed")
            except (TypeError, ValueError):
                return self.task, False
            if not set(full.task) <= set(self.row_names):
                return full.task, True
        return self.task, False

    def det(self, method=None, iszerofunc=None, *, task=None, rows=None):
        """Factored determinant of the task rows (of any J, square or not).

        With ``method`` (or ``iszerofunc``) given this is SymPy's
        ``Matrix.det`` of the whole matrix, unchanged. Otherwise the task
        rule: ``det`` of square task rows; for a deficient task the Gram
        determinant ``det(AᵀA)``; for a redundant task the Gram determinant
        ``det(A Aᵀ)`` in Cauchy–Binet form (``Σ minors²``, common factors
        pulled out). ``rows`` (indices) or ``task`` (preset or names)
        override :attr:`task`.

        Examples
        --------
        >>> from symkin import robots
        >>> J = robots.planar_3r().jacobian()
        >>> J.det(), J.det(task=("v_x", "v_y", "omega_z")), J.det(rows=[0, 1, 5])
        (l_1*l_2*sin(theta_2), l_1*l_2*sin(theta_2), l_1*l_2*sin(theta_2))
        """
        if method is not None or iszerofunc is not None:
            return self.matrix.det(method=method or "bareiss", iszerofunc=iszerofunc)
        A, names = self.task_matrix(task, rows)
        d, _ = self._cached_determinant(A, names, gram=True)
        return d

    def singularities(self, task=None, rows=None, gram: bool = False):
        """Singular set of the task rows, see :func:`singularities`."""
        return jacobian_singularities(self, task=task, rows=rows, gram=gram)

    def lambdify_args(self):
        return (self.coordinates,)

    def default_params(self):
        return None if self.chain is None else self.chain.parameters

    def latex_label(self) -> str:
        return "{}^{%s}[J]" % self.frame

    def describe(self) -> str:
        """What this Jacobian is, in words.

        Examples
        --------
        >>> from symkin import robots
        >>> robots.puma560().jacobian(frame=3).describe()
        'Jacobian 6x6 of the origin of frame 6, described in frame 3; task: full rows (v_x, v_y, v_z, omega_x, omega_y, omega_z)'
        """
        p = "the origin" if self.point.is_zero_matrix else f"point {tuple(self.point)}"
        return (f"Jacobian {self.rows}x{self.cols} of {p} of frame {self.link}, described in frame {self.frame}; "
                f"task: {describe_rows(self.task)}")


def jacobian(chain, frame: int = 0, point=None, link: int | None = None, simplify=CHAIN,
             task=None, form: str = "closed", progress=None):
    r"""Geometric Jacobian ``[V; ω] = J q̇`` of a point fixed in a link.

    Derived once per chain and arguments (the chain's store keeps it) for
    the chain's own simplifier. A link or frame in the chain's fixed tail
    of tool frames (constant steps after the last moving joint: a flange,
    a hand, a TCP) costs what the last moving frame does: its point is
    carried into that frame and a tail frame's constant rotation applied
    to the simplified rows (:mod:`symkin.kinematics.tool_tail`).

    Parameters
    ----------
    chain : ChainModel
    frame : int
        Frame {j} in which V and ω are described (0, an intermediate frame
        such as the PUMA's frame 3, the tool frame).
    point : 3-vector, optional
        A point fixed in ``link``, in that link's coordinates (default: its
        origin).
    link : int, optional
        The link (frame) whose point is followed; default the last frame.
        Columns of joints beyond ``link`` are zero.
    simplify : callable or None
        Applied to each entry (symkin's fast simplifier by default).
    task : str or sequence of str, optional
        Keep only these rows (a preset such as ``"position"`` or row names);
        default all six. The result's :attr:`Jacobian.task` is the default
        task of the rows kept (:func:`default_task`).
    form : {"closed", "program", "auto"}
        ``"closed"`` (the default here; ``chain.jacobian()`` passes
        ``"auto"``): a :class:`Jacobian`; ``"program"``: a
        :class:`symkin.Program` of named intermediates, the last frame's
        origin with all six rows, built link by link
        (:func:`symkin.kinematics.program_builders.jacobian_program`);
        ``"auto"``: as :func:`symkin.model.form.resolve_form` decides.
    progress : callable, optional
        ``progress(i, n)`` while a program is built.

    Returns
    -------
    Jacobian or Program
        6 × n (or the task's rows × n), rows ``[V; ω]``, one column per
        joint variable.

    Raises
    ------
    FrameIndexError, ShapeError, ValueError

    References
    ----------
    Ghosal, lecture 19, eqs. 13–16 (the columns are the coefficients of
    the joint rates in the propagated velocities).

    Examples
    --------
    >>> from symkin import robots
    >>> J = robots.planar_2r().jacobian()
    >>> J.linear[:2, :]
    Matrix([
    [-l_1*sin(theta_1) - l_2*sin(theta_1 + theta_2), -l_2*sin(theta_1 + theta_2)],
    [ l_1*cos(theta_1) + l_2*cos(theta_1 + theta_2),  l_2*cos(theta_1 + theta_2)]])
    >>> robots.planar_2r().jacobian(task="position").shape
    (3, 2)
    >>> jacobian(robots.planar_2r(), form="program").form
    'program'
    """
    plain = point is None and link is None and task is None
    if resolve_form(chain, form, program_allowed=plain) == "program":
        if not plain:
            raise InputError("the program form is the Jacobian of the last frame's origin, all six rows: "
                             "point, link and task need form='closed'")
        if simplify != CHAIN and simplify is not chain.simplifier:
            raise InputError("simplify= shapes closed forms; a program form is not simplified (form='closed')")
        from .program_builders import jacobian_program

        k = chain.check_index(frame)
        return store_of(chain).get(("jacobian", "program", k), lambda: jacobian_program(chain, k, progress))
    if simplify != CHAIN and simplify is not chain.simplifier:
        return _closed(chain, frame, point, link, simplify, task)
    key = result_key("jacobian", chain.check_index(frame), None if point is None else as_vector3(point, "point"),
                     None if link is None else chain.check_index(link, "link"),
                     task if task is None or isinstance(task, str) else tuple(task))
    return store_of(chain).get(key, lambda: _closed(chain, frame, point, link, CHAIN, task))


def _closed(chain, frame, point, link, simplify, task) -> Jacobian:
    """The closed-form Jacobian: the rates' coefficients in the propagated velocities (uncached).

    A link or a frame of description in the chain's fixed tail of tool
    frames is reduced to the last moving frame first
    (:func:`symkin.kinematics.tool_tail.reduced`): the closed form costs
    what that frame's costs, and a tail frame's constant rotation is applied
    to the simplified rows.
    """
    N = chain.n_frames if link is None else chain.check_index(link, "link")
    j = chain.check_index(frame)
    p = sp.ImmutableMatrix.zeros(3, 1) if point is None else as_vector3(point, "point")
    names = ROW_NAMES if task is None else task_rows(task)
    simp = partial(simplify_with, chain.simplifier if simplify == CHAIN else simplify)
    base, j_m, N_m, p_m, R = tool_tail.reduced(chain, j, N, None if point is None else p)
    try:
        if R is None:
            M = sp.ImmutableMatrix(simp(sp.ImmutableMatrix(_raw(base, j_m, N_m, p_m, names if task is not None
                                                                else None))))
        else:   # described in a tail frame: the rows in {m}, simplified, then the constant rotation
            inner = (jacobian(chain, j_m, point, link) if simplify == CHAIN
                     else _closed(chain, j_m, point, link, simplify, None))
            Jv, Jw = inner.matrix[:3, :], inner.matrix[3:, :]
            M = sp.Matrix.vstack(simp(sp.ImmutableMatrix(matmul(R, Jv))), simp(sp.ImmutableMatrix(matmul(R, Jw))))
            M = sp.ImmutableMatrix(M.extract([ROW_NAMES.index(r) for r in names], list(range(M.cols))))
    except SizeLimitError as exc:
        raise SizeLimitError(f"{chain.name}: the closed-form Jacobian in frame {{{j}}}: {exc}") from None
    default, _ = default_task(M, names)
    return Jacobian.make(M, coordinates=chain.coordinates, frame=j, link=N, point=p, chain=chain,
                            row_names=names, task=default)


def _raw(chain, j, N, p, names) -> sp.Matrix:
    """The Jacobian's rows before simplification: rate coefficients of link N's velocities, seen from {j}.

    A tail link or frame is reduced to the last moving frame as in :func:`_closed` (raw rows throughout).
    """
    chain, j, N, p, R = tool_tail.reduced(chain, j, N, p)
    vel = link_velocities(chain)[N]
    rates = chain.rates
    v = vel.v + vel.omega.cross(p) if p is not None else vel.v
    Jv = rate_coefficients(v, rates)
    Jw = rate_coefficients(vel.omega, rates)
    if j != N:
        R_jN = chain.rotation(N, j)
        Jv, Jw = matmul(R_jN, Jv), matmul(R_jN, Jw)
    if R is not None:
        Jv, Jw = matmul(R, Jv), matmul(R, Jw)
    M = sp.Matrix.vstack(Jv, Jw)
    if names is not None:
        M = M.extract([ROW_NAMES.index(r) for r in names], list(range(M.cols)))
    return M


#: Largest raw (unsimplified) Jacobian, in operations over its entries, that :func:`compact_jacobian` tries
#: in a middle frame: the catalogue's have at most 4,400 there; a URDF arm with six decimal-angle joints
#: 15,000 (30 s to simplify, and too large for a determinant anyway); the last frame is the fallback.
COMPACT_RAW_OPS = 10_000

def compact_jacobian(chain, link: int | None = None) -> Jacobian:
    """The Jacobian in the frame and at the point where it is most compact.

    Tries the frames around the middle of the chain (where the Jacobian is
    cheapest: half the joints are seen from either side), with the origin
    of ``link`` (default the last frame) as the point, and returns the one
    with the fewest operations -- for the PUMA 560 frame 3, where the
    wrist-centre Jacobian is block-triangular. All frames give the same
    determinant.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.kinematics.jacobian import compact_jacobian
    >>> J = compact_jacobian(robots.puma560())
    >>> J.frame, J.matrix[:3, 3:].is_zero_matrix
    (3, True)
    """
    N = chain.n_frames if link is None else chain.check_index(link, "link")
    middle = chain.dof // 2
    candidates = sorted({min(max(j, 0), N) for j in (middle - 1, middle, middle + 1)})
    best, stopped = None, None
    for j in candidates + ([N] if N not in candidates else []):
        if j == N and best is not None:
            break  # the last frame is only the fallback where the middle ones are too large
        if j != N:  # seen from a middle frame, a large Jacobian may simplify slowly: judge it raw first
            raw = sum(sp.count_ops(e) for e in _raw(chain, j, N, None, None))
            if raw > COMPACT_RAW_OPS:
                continue
        try:
            J = jacobian(chain, frame=j, link=link)
        except SizeLimitError as exc:  # too large seen from there: another frame may do
            stopped = exc
            continue
        ops = sp.count_ops(J.matrix)
        if best is None or ops < best[0]:
            best = (ops, J)
    if best is None:
        raise stopped
    return best[1]


def point_velocity(chain, link: int, point=None, frame: int = 0) -> FrameVector:
    """``[V; ω]`` of a point fixed in a link, described in ``frame``.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.kinematics.jacobian import point_velocity
    >>> point_velocity(robots.planar_2r(), 2, (1, 0, 0), frame=2)[:2, :].T
    Matrix([[l_1*sin(theta_2)*theta_1_dot, (l_1*cos(theta_2) + 1)*theta_1_dot + theta_2_dot]])
    """
    J = jacobian(chain, frame=frame, point=point, link=link)
    tw = J.matrix * sp.Matrix(chain.rates)
    return FrameVector.make(simplify_with(chain.simplifier, sp.ImmutableMatrix(tw)), quantity="twist", frame=J.link,
                               described_in=J.frame, chain=chain, point=J.point)

public(Jacobian, jacobian)  # symkin.Jacobian …: reprs and pickles name no internal module
