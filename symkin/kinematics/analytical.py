r"""The analytical Jacobian: rates of a pose (position and Euler angles).

``J_a`` maps joint rates to the rates of the pose of {N} *relative to a
frame {j}*: ``[d({}^jp_N)/dt; φ̇]`` with φ the Euler angles of
``{}^j_NR``. For ``j = 0`` this is the usual ``diag(I, E⁻¹) {}^0J``.

For ``j > 0`` frame {j} moves with the first j joints, and those joints
move {j} and {N} together as one body: they change neither ``{}^jp_N`` nor
``{}^j_NR``. The other joints do not move {j}, so their columns are those
of the geometric Jacobian described in {j}. Hence

``J_a = diag(I, E⁻¹(φ)) {}^jJ  with the columns of joints 1 … j set to zero``,

with ``E`` the space-fixed Euler-rate map of the sequence
(``{}^jω_{N/j} = E(φ) φ̇``). This is exactly the derivative of the pose
of ``{}^j_NT`` (the tests check it against finite differences).

References
----------
Ghosal, lecture 19, eqs. 6–10 (Euler-angle rates and angular velocity) and
eqs. 13–16 (the geometric Jacobian's columns).

Examples
--------
>>> from symkin import robots
>>> Ja = robots.planar_3r().analytical_jacobian("ZYX")
>>> Ja.shape, Ja.angles
((6, 3), (phi_1, phi_2, phi_3))
>>> Ja[3, :]
Matrix([[1, 1, 1]])
"""

from __future__ import annotations

import sympy as sp

from ..spatial.angular_velocity import euler_rate_matrix, euler_singularities
from .jacobian import jacobian
from .tasks import task_determinant, default_task
from ..core.results import MatrixResult
from ..spatial.rotations import parse_sequence
from ..core.simplification import simplify as _simplify
from ..core.singular_sets import SingularSet, split_factors
from ..errors import InputError
from ..lazy import public

__all__ = ["AnalyticalJacobian", "analytical_jacobian", "POSE_ROWS"]

#: Names of the rows of an analytical Jacobian: position rates, then Euler-angle rates.
POSE_ROWS = ("p_x", "p_y", "p_z", "phi_1", "phi_2", "phi_3")


class AnalyticalJacobian(MatrixResult):
    r"""``[ṗ; φ̇] = J_a q̇``: a SymPy matrix with what it refers to.

    Attributes
    ----------
    matrix : ImmutableMatrix
        6 × n, rows ``[ṗ; φ̇]`` (:data:`POSE_ROWS`); contains the Euler
        angles ``angles``.
    sequence : str
    intrinsic : bool
    angles : tuple of symbols
        The Euler angles of ``{}^j_NR``.
    frame : int
        The frame {j} the pose is measured relative to.
    extra_singularities : tuple of Singularity
        Where the Euler-rate map E is singular (J_a is undefined there even
        when J is regular).
    geometric : Jacobian
        ``{}^jJ`` (all columns).
    chain : SerialChain
    coordinates : tuple
        The joint variables.

    Examples
    --------
    >>> from symkin import robots
    >>> Ja = robots.planar_2r().analytical_jacobian("ZYX")
    >>> f = Ja.lambdify()
    >>> f([0.0, 0.5], [0.0, 0.0, 0.0]).shape
    (6, 2)
    """

    _meta = ("sequence", "intrinsic", "angles", "frame", "extra_singularities", "geometric", "chain",
             "coordinates")

    def lambdify_args(self):
        return (self.coordinates, self.angles)

    def default_params(self):
        return None if self.chain is None else self.chain.parameters

    def latex_label(self) -> str:
        return "{}^{%s}[J]_{a}" % self.frame

    @property
    def row_names(self) -> tuple:
        return POSE_ROWS

    @property
    def task(self) -> tuple:
        """The rows :meth:`det` uses (as :func:`symkin.kinematics.tasks.default_task`)."""
        return default_task(self.matrix, POSE_ROWS)[0]

    def det(self, method=None, iszerofunc=None):
        """Factored determinant of the task rows (SymPy's ``det`` when ``method`` is given).

        ``det J_a = det J / det E`` (up to the task rows): its zeros are the
        arm's singularities, its poles :attr:`extra_singularities`.

        Examples
        --------
        >>> from symkin import robots
        >>> robots.planar_3r().analytical_jacobian("ZYX").det()
        l_1*l_2*sin(theta_2)
        """
        if method is not None or iszerofunc is not None:
            return self.matrix.det(method=method or "bareiss", iszerofunc=iszerofunc)
        names = self.task
        A = self.matrix.extract([POSE_ROWS.index(r) for r in names], list(range(self.cols)))
        num, den = sp.fraction(sp.cancel(sp.together(task_determinant(A, names, gram=True)[0])))
        return sp.factor(num) / sp.factor(den) if den != 1 else sp.factor(num)

    def singularities(self) -> SingularSet:
        """Zeros of :meth:`det` (the arm's) and, as ``dropped``-free extras, E's singular set.

        Examples
        --------
        >>> from symkin import robots
        >>> s = robots.planar_3r().analytical_jacobian("ZYX").singularities()
        >>> [str(c) for c in s]
        ['sin(theta_2) = 0  (theta_2 = 0, pi)', 'cos(phi_2) = 0  (phi_2 = -pi/2, pi/2)']
        """
        num, _ = sp.fraction(sp.together(self.det()))
        conds, dropped = split_factors(num, self.coordinates + tuple(self.angles))
        items = tuple(sorted(set(conds) | set(self.extra_singularities), key=lambda s: sp.default_sort_key(s.factor)))
        return SingularSet(items, task=self.task, method="det", determinant=self.det(), dropped=dropped,
                           description=f"det J_a of rows {', '.join(self.task)} and the poles of E⁻¹")


def analytical_jacobian(chain, euler: str = "ZYX", frame: int = 0, intrinsic: bool = True,
                        angles=None) -> AnalyticalJacobian:
    """Analytical Jacobian: rates of the position and Euler angles of {N} relative to {j}.

    Parameters
    ----------
    chain : SerialChain
    euler : str
        One of the twelve sequences.
    frame : int
        The frame {j} the pose ``{}^j_NT`` is measured relative to.
    intrinsic : bool
        Intrinsic (moving axes) or extrinsic Euler angles.
    angles : sequence of 3 symbols, optional
        Names of the Euler angles (default ``phi_1, phi_2, phi_3``).

    Returns
    -------
    AnalyticalJacobian

    Raises
    ------
    UnknownSequenceError, FrameIndexError

    References
    ----------
    Ghosal, lecture 19, eqs. 6–10 and 13–16.

    Examples
    --------
    >>> from symkin import robots
    >>> Ja = robots.planar_3r().analytical_jacobian("ZYX", frame=1)
    >>> Ja[:, 0].T   # joint 1 moves frame 1 and the tip together
    Matrix([[0, 0, 0, 0, 0, 0]])
    >>> [str(s) for s in Ja.extra_singularities]
    ['cos(phi_2) = 0  (phi_2 = -pi/2, pi/2)']
    """
    seq = "".join(parse_sequence(euler))
    if angles is None:
        angles = sp.symbols("phi_1:4", real=True)
    angles = tuple(angles)
    if len(angles) != 3:
        raise InputError(f"an Euler-angle set has 3 angles, got {len(angles)}")
    G = jacobian(chain, frame=frame)
    j = G.frame
    M = sp.Matrix(G.matrix)
    for k, q in enumerate(chain.coordinates):
        if chain.joint_frame(q) <= j:
            M[:, k] = sp.zeros(6, 1)
    E = sp.Matrix(euler_rate_matrix(seq, angles, "space", intrinsic))
    detE = _simplify(E.det(method="berkowitz"), group=None)
    Einv = (E.adjugate() / detE).applyfunc(
        lambda e: sp.factor_terms(_simplify(sp.together(e) * detE, group=None)) / detE)
    bottom = (Einv * M[3:, :]).applyfunc(lambda e: sp.factor_terms(sp.cancel(e)))
    A = sp.Matrix.vstack(M[:3, :], bottom)
    return AnalyticalJacobian.make(A, sequence=seq, intrinsic=intrinsic, angles=angles, frame=j,
                                      extra_singularities=euler_singularities(seq, angles, intrinsic),
                                      geometric=G, chain=chain, coordinates=chain.coordinates)

public(AnalyticalJacobian, analytical_jacobian)  # symkin.AnalyticalJacobian …: reprs and pickles name no internal module
