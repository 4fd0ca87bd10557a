r"""Manipulator Jacobians: geometric (any frame, any point), analytical, singular sets.

The geometric Jacobian maps joint rates to the twist ``[V; ω]`` of a point
fixed in a link (linear rows first, as in the lecture). Its columns are read
off the outward propagation (eqs. 13–16): ``{}^NV_N`` and ``{}^Nω_N`` are
linear in the rates, and column k holds the coefficients of ``q̇_k``, so
``[V; ω] = J q̇`` holds by construction. Described in frame {j},
``{}^jJ = diag({}^j_NR, {}^j_NR) {}^NJ``; a point ``{}^Np`` fixed in {N}
moves with ``V_p = V_N + ω_N × p``.

``det J`` does not depend on the frame of description nor on the reference
point (both change J by a factor of determinant one), so
:func:`singularities` computes it where J is most compact.

References
----------
Ghosal, lecture 19, eqs. 13–18; the lecture's outline (manipulator
Jacobians, singularities in the velocity domain).

Examples
--------
>>> from symkin import robots
>>> J = robots.planar_3r().jacobian()
>>> J.shape
(6, 3)
>>> [str(s) for s in J.singularities()]
['sin(theta_2) = 0  (theta_2 = 0, pi)']
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import partial

import itertools

import sympy as sp

from .rotation import _vector3
from .simplification import matmul
from .simplification import simplify as _simplify
from .singular import singular_conditions

__all__ = ["Jacobian", "jacobian", "analytical_jacobian", "singularities", "AnalyticalJacobian"]

_ROW_NAMES = ("v_x", "v_y", "v_z", "omega_x", "omega_y", "omega_z")


@dataclass(frozen=True, eq=False)
class Jacobian:
    """A Jacobian with what it refers to.

    Attributes
    ----------
    matrix : ImmutableMatrix
        6 × n, rows ``[V; ω]``.
    coordinates : tuple
        The joint variables, one per column.
    frame : int
        The frame whose axes the rows are described in.
    link : int
        The frame (link) the point is fixed in.
    point : ImmutableMatrix
        The point, in the coordinates of ``link``.
    chain : SerialChain or None
    """

    matrix: sp.ImmutableMatrix
    coordinates: tuple
    frame: int = 0
    link: int = 0
    point: sp.ImmutableMatrix = field(default_factory=lambda: sp.ImmutableMatrix.zeros(3, 1))
    chain: object = None

    # matrix-like conveniences
    @property
    def shape(self):
        return self.matrix.shape

    def __getitem__(self, key):
        return self.matrix[key]

    def __mul__(self, other):
        return self.matrix * other

    def __iter__(self):
        return iter(self.matrix)

    @property
    def linear(self) -> sp.ImmutableMatrix:
        """The 3 × n rows of ``V``."""
        return self.matrix[:3, :]

    @property
    def angular(self) -> sp.ImmutableMatrix:
        """The 3 × n rows of ``ω``."""
        return self.matrix[3:, :]

    def rates(self):
        return tuple(q.rate for q in self.coordinates)

    def singularities(self, rows=None, gram: bool = False):
        """Singular set, see :func:`singularities`."""
        return singularities(self, rows, gram)

    def det(self, rows=None) -> sp.Expr:
        """Factored determinant (of the non-zero rows, or of ``rows``)."""
        return _determinant(self.matrix, rows)[0]

    def lambdify(self, backend: str = "numpy", params=None):
        """A fast numeric function ``f(q) -> J``; see :func:`symkin.lambdify`.

        ``params`` defaults to the chain's published parameter values.

        Examples
        --------
        >>> from symkin import robots
        >>> f = robots.puma560().jacobian().lambdify()
        >>> f([0, 0, 0, 0, 0, 0]).shape
        (6, 6)
        """
        from .numeric import lambdify

        if params is None and self.chain is not None:
            params = self.chain.parameters
        return lambdify([self.coordinates], self.matrix, backend=backend, params=params)

    def _latex_name(self) -> str:
        return "{}^{%s}[J]" % self.frame

    def _repr_latex_(self) -> str:
        from .printing import latex

        return "$$%s = %s$$" % (self._latex_name(), latex(self.matrix))

    def __repr__(self):
        return f"<Jacobian {self.shape[0]}x{self.shape[1]} of frame {self.link}, described in frame {self.frame}>"


def _coefficients(vec, rates):
    """Matrix of the coefficients of each rate in a 3-vector linear in rates.

    Own-frame velocities come grouped by rates, so ``collect`` reads the
    coefficients without expanding; anything else falls back to expansion.
    """
    rates = list(rates)
    rate_set = set(rates)
    rows = []
    for e in vec:
        d = sp.collect(e, rates, evaluate=False) if e != 0 else {}
        if any(k not in rate_set and k != 1 for k in d) or sp.sympify(d.get(sp.S.One, 0)).has(*rates) \
                or any(c.has(*rates) for c in d.values()):
            ex = sp.expand(e)
            rows.append([ex.coeff(r) for r in rates])
            if sp.expand(ex - sum(ex.coeff(r) * r for r in rates)) != 0:
                raise ValueError(f"velocity component is not linear in the joint rates: {e}")
            continue
        if d.get(sp.S.One, 0) != 0:
            raise ValueError(f"velocity component has a part without joint rates: {d[sp.S.One]}")
        rows.append([d.get(r, sp.S.Zero) for r in rates])
    return sp.Matrix(rows)


def jacobian(chain, frame: int = 0, point=None, link: int | None = None, simplify=_simplify) -> Jacobian:
    r"""Geometric Jacobian ``[V; ω] = J q̇`` of a point fixed in a link.

    Parameters
    ----------
    chain : SerialChain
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

    Returns
    -------
    Jacobian
        6 × n, rows ``[V; ω]``, one column per joint variable.

    Raises
    ------
    FrameIndexError, ShapeError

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
    """
    N = chain.n_frames if link is None else chain._check_index(link, "link")
    j = chain._check_index(frame)
    p = sp.ImmutableMatrix.zeros(3, 1) if point is None else _vector3(point, "point")
    vel = chain.link_velocities()[N]
    rates = chain.rates
    simp = (lambda M: M) if simplify is None else (
        partial(_simplify, group="rates") if simplify is _simplify else simplify)
    v = vel.v + vel.omega.cross(p) if point is not None else vel.v
    Jv = _coefficients(v, rates)
    Jw = _coefficients(vel.omega, rates)
    if j != N:
        R = chain.rotation(N, j)
        Jv, Jw = matmul(R, Jv), matmul(R, Jw)
    M = sp.Matrix.vstack(Jv, Jw)
    M = sp.ImmutableMatrix(simp(sp.ImmutableMatrix(M)))
    return Jacobian(M, chain.coordinates, j, N, p, chain)


def _nonzero_rows(M):
    return [i for i in range(M.rows) if any(e != 0 for e in M.row(i))]


def _determinant(M, rows=None, gram=False):
    """Factored det of the chosen rows; for non-square, Gram determinant or maximal minors."""
    M = sp.Matrix(M)
    if rows is None:
        rows = _nonzero_rows(M)
        how = "non-zero rows"
    else:
        rows = list(rows)
        how = "rows " + ",".join(_ROW_NAMES[r] if M.rows == 6 else str(r) for r in rows)
    A = M.extract(rows, list(range(M.cols)))
    if A.rows == A.cols:
        return _factor(_block_det(A)), f"det J of {how}"
    if A.rows < A.cols:
        if gram:
            return _factor(_block_det(A * A.T)), f"Gram det(J Jᵀ) of {how} (redundant)"
        minors = tuple(_factor(_block_det(A.extract(list(range(A.rows)), list(cols))))
                       for cols in itertools.combinations(range(A.cols), A.rows))
        return minors, f"maximal {A.rows}x{A.rows} minors of {how} (redundant: rank is lost where all vanish)"
    return _factor(_block_det(A.T * A)), f"Gram det(Jᵀ J) of {how} (deficient)"


def _block_det(A):
    """Determinant that keeps products unexpanded where the structure allows.

    A zero block (a wrist centre makes J block-triangular) splits the matrix;
    otherwise cofactor expansion along the sparsest row or column, so that a
    row with one non-zero entry contributes that entry as a *factor*. The
    result factors cheaply and cleanly (``a_2 (a_3 s_3 + d_4 c_3)(...)``).
    """
    n = A.rows
    if n >= 4 and n % 2 == 0:
        h = n // 2
        if A[:h, h:].is_zero_matrix or A[h:, :h].is_zero_matrix:
            return _block_det(A[:h, :h]) * _block_det(A[h:, h:])
    return _sparse_det(A)


def _sparse_det(A):
    n = A.rows
    if n == 1:
        return A[0, 0]
    if n == 2:
        return _simplify(A[0, 0] * A[1, 1] - A[0, 1] * A[1, 0], group=None)
    zeros_r = [sum(1 for e in A.row(i) if e == 0) for i in range(n)]
    zeros_c = [sum(1 for e in A.col(j) if e == 0) for j in range(n)]
    if max(zeros_c) > max(zeros_r):
        return _sparse_det(A.T)
    i = max(range(n), key=lambda r: zeros_r[r])
    terms = []
    for j in range(n):
        if A[i, j] == 0:
            continue
        minor = A.extract([r for r in range(n) if r != i], [c for c in range(n) if c != j])
        terms.append((-1) ** (i + j) * A[i, j] * _sparse_det(minor))
    if not terms:
        return sp.S.Zero
    if len(terms) == 1:
        return terms[0]
    return _simplify(sp.Add(*terms), group=None)


def _factor(d):
    """Factor a product of compact pieces piece by piece (never expand it)."""
    d = sp.sympify(d)
    if isinstance(d, sp.Mul):
        return sp.Mul(*[_factor(f) for f in d.args])
    if isinstance(d, sp.Pow):
        return _factor(d.base) ** d.exp
    return sp.factor(_simplify(d, group=None))


def singularities(J, rows=None, gram: bool = False):
    """Where a Jacobian loses rank, as simple conditions.

    For square J (after dropping rows that are identically zero, e.g. the
    out-of-plane rows of a planar arm), ``det J`` fully factored. For a
    deficient J (fewer columns than rows) the Gram determinant
    ``det(Jᵀ J)``. For a redundant J (more columns than rows) the maximal
    minors (each a square determinant, cheap and factorable): a factor
    common to all of them is a singular condition; ``gram=True`` uses
    ``det(J Jᵀ)`` instead (exact, but large for a 7-axis arm).

    Parameters
    ----------
    J : Jacobian, SerialChain or Matrix
        A chain is analysed through its most compact Jacobian (frame and
        point chosen to make J block-triangular where possible).
    rows : sequence of int, optional
        Task-space rows to keep (default: the non-zero ones).
    gram : bool
        For a redundant J, use the Gram determinant instead of minors.

    Returns
    -------
    tuple of Singularity
        Each factor with its condition (:func:`determinant` gives the
        factored determinant itself).

    Examples
    --------
    >>> from symkin import robots, singularities
    >>> [str(s) for s in singularities(robots.puma560())]  # doctest: +NORMALIZE_WHITESPACE
    ['a_3*sin(theta_3) + d_4*cos(theta_3) = 0',
     'a_2*cos(theta_2) + a_3*cos(theta_2 + theta_3) - d_4*sin(theta_2 + theta_3) = 0',
     'sin(theta_5) = 0  (theta_5 = 0, pi)']
    """
    from .chain import SerialChain

    if isinstance(J, SerialChain):
        J = compact_jacobian(J)
    M = J.matrix if isinstance(J, Jacobian) else sp.Matrix(J)
    d, _ = _determinant(M, rows, gram)
    coords = J.coordinates if isinstance(J, Jacobian) else None
    if isinstance(d, tuple):  # maximal minors: a factor common to all of them is singular
        sets = [{s.factor: s for s in singular_conditions(m, coords)} for m in d]
        common = set(sets[0]).intersection(*sets[1:]) if sets else set()
        return tuple(sorted((sets[0][f] for f in common), key=lambda s: sp.default_sort_key(s.factor)))
    return singular_conditions(d, coords)


def determinant(J, rows=None, gram: bool = False):
    """``(det, description)``: the factored determinant and what was taken.

    For a redundant J without ``gram``, ``det`` is the tuple of factored
    maximal minors.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.jacobians import determinant
    >>> determinant(robots.planar_3r().jacobian())
    (l_1*l_2*sin(theta_2), 'det J of non-zero rows')
    """
    M = J.matrix if isinstance(J, Jacobian) else sp.Matrix(J)
    return _determinant(M, rows, gram)


def compact_jacobian(chain) -> Jacobian:
    """The Jacobian in the frame and at the point where it is most compact.

    Tries the frames around the middle of the chain (where the Jacobian is
    cheapest: half the joints are seen from either side), with the last
    frame's origin as the point, and returns the one with the fewest
    operations -- for the PUMA 560 frame 3, where the wrist-centre Jacobian
    is block-triangular. All frames give the same determinant.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.jacobians import compact_jacobian
    >>> J = compact_jacobian(robots.puma560())
    >>> J.frame, J.matrix[:3, 3:].is_zero_matrix
    (3, True)
    """
    N = chain.n_frames
    middle = chain.dof // 2
    candidates = sorted({min(max(j, 0), N) for j in (middle - 1, middle, middle + 1)})
    best = None
    for j in candidates:
        J = chain.jacobian(frame=j)
        ops = sp.count_ops(J.matrix)
        if best is None or ops < best[0]:
            best = (ops, J)
    return best[1]


@dataclass(frozen=True, eq=False)
class AnalyticalJacobian:
    """``[ṗ; φ̇] = J_a q̇`` with φ Euler angles of the last frame.

    Attributes
    ----------
    matrix : ImmutableMatrix
        6 × n, rows ``[ṗ; φ̇]``; contains the Euler angles ``angles``.
    sequence : str
    angles : tuple of symbols
        The Euler angles of the end-effector orientation.
    extra_singularities : tuple of Singularity
        Where the Euler-rate map E is singular (J_a is undefined there even
        when J is regular).
    geometric : Jacobian
    """

    matrix: sp.ImmutableMatrix
    sequence: str
    angles: tuple
    extra_singularities: tuple
    geometric: Jacobian


def analytical_jacobian(chain, euler: str = "ZYX", frame: int = 0, intrinsic: bool = True,
                        angles=None) -> AnalyticalJacobian:
    """Analytical Jacobian: position and Euler-angle rates, symbolically.

    ``J_a = diag(I, E⁻¹) J`` with ``ω^s = E(φ) φ̇`` from
    :func:`symkin.euler_rate_matrix`; ``E⁻¹ = adj(E) / det E``.

    Parameters
    ----------
    chain : SerialChain
    euler : str
        One of the twelve sequences.
    frame : int
        Frame in which position and orientation are measured.
    angles : sequence of 3 symbols, optional
        Names of the Euler angles (default ``phi_1, phi_2, phi_3``).

    Examples
    --------
    >>> from symkin import robots
    >>> Ja = robots.planar_3r().analytical_jacobian("ZYX")
    >>> Ja.matrix[3, :]
    Matrix([[1, 1, 1]])
    >>> [str(s) for s in Ja.extra_singularities]
    ['cos(phi_2) = 0  (phi_2 = -pi/2, pi/2)']
    """
    from .angular import euler_rate_matrix, euler_singularities
    from .rotation import parse_sequence

    seq = "".join(parse_sequence(euler))
    if angles is None:
        angles = sp.symbols("phi_1:4", real=True)
    J = jacobian(chain, frame=frame)
    E = sp.Matrix(euler_rate_matrix(seq, angles, "space", intrinsic))
    detE = _simplify(E.det(method="berkowitz"), group=None)
    Einv = (E.adjugate() / detE).applyfunc(lambda e: sp.factor_terms(_simplify(sp.together(e) * detE, group=None)) / detE)
    top = J.matrix[:3, :]
    bottom = Einv * J.matrix[3:, :]
    M = sp.Matrix.vstack(top, bottom.applyfunc(lambda e: sp.factor_terms(sp.cancel(e))))
    return AnalyticalJacobian(sp.ImmutableMatrix(M), seq, tuple(angles),
                              euler_singularities(seq, angles, intrinsic), J)


def point_velocity(chain, link: int, point=None, frame: int = 0):
    """``[V; ω]`` of a point fixed in a link, described in ``frame``.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.jacobians import point_velocity
    >>> point_velocity(robots.planar_2r(), 2, (1, 0, 0), frame=2)[:2, :].T
    Matrix([[l_1*sin(theta_2)*theta_1_dot, (l_1*cos(theta_2) + 1)*theta_1_dot + theta_2_dot]])
    """
    J = jacobian(chain, frame=frame, point=point, link=link)
    tw = J.matrix * sp.Matrix(chain.rates)
    return sp.ImmutableMatrix(_simplify(sp.ImmutableMatrix(tw)))
