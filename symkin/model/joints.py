"""Joint kinds and chain steps: the pieces a :class:`~symkin.chain.SerialChain` is made of.

A step ``{}^{i-1}_iT = pre · joint.motion() · post``: :class:`Revolute`
(rotation about a unit axis by an angle containing the joint variable),
:class:`Prismatic` (translation along a unit axis), :class:`Fixed`,
:class:`Mimic` (an R or P motion driven by another joint's coordinate, as a
URDF ``<mimic>``: it has no coordinate, so no Jacobian column). Each kind
has three hooks: ``motion()``, ``rates()`` (the relative ``(ω, v)`` in the
moving frame, eqs. 13 and 16) and ``variable``; and three that say how the
joint's value depends on the coordinate that drives it (``moves``,
``value``, ``driver`` and ``coefficient`` = ∂value/∂driver), which every
program builder reads instead of assuming ``θ = q``.

References
----------
Ghosal, lecture 19, eqs. 13–16.

Examples
--------
>>> from symkin import coordinates
>>> from symkin.model.joints import Prismatic
>>> d, = coordinates("d")
>>> Prismatic(d).rates()[1].T
Matrix([[0, 0, d_dot]])
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from typing import ClassVar

import sympy as sp

from ..core.coordinates import Coordinate, time_derivative
from ..errors import DHError
from ..spatial.rotations import as_vector3, rot
from ..core.simplification import matmul
from ..lazy import public

__all__ = ["Joint", "Revolute", "Prismatic", "Fixed", "Mimic", "Step", "Link", "transform", "rotation_part", "translation_part"]

_Z = sp.ImmutableMatrix([0, 0, 1])


def transform(R=None, p=None) -> sp.ImmutableMatrix:
    """Homogeneous 4×4 transform from a rotation and a translation.

    Examples
    --------
    >>> from symkin.chain import transform
    >>> transform(p=(1, 2, 3))[:3, 3].T
    Matrix([[1, 2, 3]])
    """
    R = sp.eye(3) if R is None else sp.Matrix(R)
    p = sp.zeros(3, 1) if p is None else sp.Matrix(as_vector3(p, "translation"))
    T = sp.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return sp.ImmutableMatrix(T)


def rotation_part(T):
    """The 3 × 3 rotation block of a 4 × 4 transform."""
    return sp.ImmutableMatrix(T[:3, :3])


def translation_part(T):
    """The 3 × 1 translation column of a 4 × 4 transform."""
    return sp.ImmutableMatrix(T[:3, 3])


# ---------------------------------------------------------------------------
# Joint types: each a type with its hooks, never a string compared elsewhere
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class Joint(ABC):
    """Base class of joint types (as ``sympy.physics.mechanics.Joint``): a type with its hooks.

    A new joint type subclasses this and defines :meth:`motion` and
    :meth:`rates`; what the recursions, Jacobians, statics and (next)
    dynamics need from a joint they ask through these hooks -- its
    :meth:`motion_subspace` ``S`` (τ = Sᵀ f), whether it :attr:`rotates`
    or :attr:`translates`, its :attr:`value`, :attr:`driver` and
    :attr:`coefficient` -- never by its name.

    Examples
    --------
    >>> from symkin import coordinates
    >>> from symkin.model.joints import Prismatic, Revolute
    >>> q, d = coordinates("q d")
    >>> Revolute(q).motion_subspace().T, Prismatic(d).motion_subspace().T
    (Matrix([[0, 0, 0, 0, 0, 1]]), Matrix([[0, 0, 1, 0, 0, 0]]))
    >>> Revolute(q).kind, Revolute(q).rotates, Prismatic(d).translates
    ('R', True, True)

    References
    ----------
    Ghosal, lecture 19, eqs. 13–16 (R and P joints) and eq. 20 (τ = Jᵀ F).
    """

    #: Short name of the type in tables and reprs: ``"R"``, ``"P"``, ``"fixed"``, ``"mimic"``.
    kind: ClassVar[str] = "joint"

    @abstractmethod
    def motion(self) -> sp.ImmutableMatrix:
        """The 4×4 joint motion ``M`` in the joint frame."""

    @abstractmethod
    def rates(self) -> tuple[sp.ImmutableMatrix, sp.ImmutableMatrix]:
        """Relative ``(ω, v)`` of the joint, described in the moving frame."""

    @property
    def rotates(self) -> bool:
        """Whether the joint turns (its value is an angle about :attr:`axis`)."""
        return self.moves == "R"

    @property
    def translates(self) -> bool:
        """Whether the joint slides (its value is a displacement along :attr:`axis`)."""
        return self.moves == "P"

    def motion_subspace(self) -> sp.ImmutableMatrix:
        """``S``: the joint's twist ``[v; ω]`` at unit rate of its :attr:`value`, in the moving frame (6 × 1).

        ``[0; axis]`` for a joint that turns, ``[axis; 0]`` for one that
        slides, zero for a fixed one: the relative twist is ``S θ̇`` and the
        effort a wrench ``f`` needs at the joint is ``Sᵀ f``.
        """
        zero = sp.ImmutableMatrix.zeros(3, 1)
        if self.rotates:
            return sp.ImmutableMatrix.vstack(zero, self.axis)
        if self.translates:
            return sp.ImmutableMatrix.vstack(self.axis, zero)
        return sp.ImmutableMatrix.zeros(6, 1)

    def effort(self, force, moment):
        """The joint's share ``Sᵀ [f; n]`` of a wrench (force and moment in the joint's frame): ``nᵀ axis``
        for a joint that turns, ``fᵀ axis`` for one that slides, 0 for a fixed one."""
        S = self.motion_subspace()
        return (S[:3, :].T * sp.Matrix(force) + S[3:, :].T * sp.Matrix(moment))[0]

    @property
    def variable(self) -> Coordinate | None:
        """The joint variable, or ``None`` for a fixed joint."""
        return None

    #: The motion the type gives: ``"R"`` (turns about :attr:`axis`), ``"P"`` (slides along it) or ``None``.
    #: Read it through :attr:`rotates` and :attr:`translates`.
    moves: ClassVar[str | None] = None

    @property
    def value(self) -> sp.Expr | None:
        """The joint's angle (R) or displacement (P) as an expression of its driver; ``None`` if fixed."""
        return None

    @property
    def driver(self) -> Coordinate | None:
        """The coordinate whose rate moves the joint (its own variable, or a mimicked joint's)."""
        return None

    @property
    def coefficient(self) -> sp.Expr:
        r"""``∂value/∂driver``: the factor on the driver's rate in the joint's rate (1 for ``θ = q``).

        A joint ``θ = c q + o`` turns at ``c q̇``, so its Jacobian column is
        ``c`` times the unit-rate column; a fixed joint has coefficient 0.
        Constant for the affine joints DH tables and URDF ``<mimic>`` give;
        any other dependence on the driver gives an expression in it.

        Examples
        --------
        >>> from symkin import coordinates
        >>> from symkin.model.joints import Revolute, Mimic, Fixed
        >>> q, = coordinates("q")
        >>> Revolute(-q).coefficient, Mimic(Revolute(2 * q + 1)).coefficient, Fixed().coefficient
        (-1, 2, 0)

        References
        ----------
        Ghosal, lecture 19, eqs. 13 and 16 (the relative rates ``θ̇ ẑ`` and ``ḋ ẑ``).
        """
        if self.driver is None:
            return sp.S.Zero
        return sp.diff(self.value, self.driver)

    @property
    def affine(self) -> bool:
        """Whether :attr:`coefficient` is a constant (the joint's value is ``c q + o``)."""
        return not (sp.sympify(self.coefficient).atoms(Coordinate))


def _unit_axis(axis) -> sp.ImmutableMatrix:
    k = as_vector3(axis, "joint axis")
    n2 = sum((e**2 for e in k), sp.S.Zero)
    if n2.is_number and n2 == 0:
        raise DHError(f"joint axis has zero length: {tuple(k)}")
    if n2.is_number and n2 != 1:
        k = k / sp.sqrt(n2)
    return sp.ImmutableMatrix(k)


def _single_coordinate(expr, what: str) -> Coordinate:
    cs = [c for c in sp.sympify(expr).atoms(Coordinate) if c.order == 0]
    if len(cs) != 1:
        raise DHError(f"{what} must contain exactly one joint coordinate, found {len(cs)}: {expr}")
    return cs[0]


@dataclass(frozen=True)
class Revolute(Joint):
    """A rotary (R) joint: rotation by ``angle`` about ``axis``.

    Examples
    --------
    >>> from symkin import coordinates
    >>> from symkin.chain import Revolute
    >>> q, = coordinates("q")
    >>> Revolute(q).rates()[0].T
    Matrix([[0, 0, q_dot]])
    """

    angle: sp.Expr
    axis: sp.ImmutableMatrix = field(default=_Z)
    moves = "R"
    kind = "R"

    def __post_init__(self):
        object.__setattr__(self, "angle", sp.sympify(self.angle))
        object.__setattr__(self, "axis", _unit_axis(self.axis))
        _single_coordinate(self.angle, "a revolute joint angle")

    @property
    def variable(self):
        return _single_coordinate(self.angle, "a revolute joint angle")

    @property
    def value(self):
        return self.angle

    @property
    def driver(self):
        return self.variable

    def motion(self):
        return transform(rot(self.axis, self.angle))

    def rates(self):
        return self.axis * time_derivative(self.angle), sp.ImmutableMatrix.zeros(3, 1)


@dataclass(frozen=True)
class Prismatic(Joint):
    """A prismatic (P) joint: translation by ``displacement`` along ``axis``."""

    displacement: sp.Expr
    axis: sp.ImmutableMatrix = field(default=_Z)
    moves = "P"
    kind = "P"

    def __post_init__(self):
        object.__setattr__(self, "displacement", sp.sympify(self.displacement))
        object.__setattr__(self, "axis", _unit_axis(self.axis))
        _single_coordinate(self.displacement, "a prismatic joint displacement")

    @property
    def variable(self):
        return _single_coordinate(self.displacement, "a prismatic joint displacement")

    @property
    def value(self):
        return self.displacement

    @property
    def driver(self):
        return self.variable

    def motion(self):
        return transform(p=self.axis * self.displacement)

    def rates(self):
        return sp.ImmutableMatrix.zeros(3, 1), self.axis * time_derivative(self.displacement)


@dataclass(frozen=True)
class Fixed(Joint):
    """No motion: the frame is rigidly attached to the previous one."""

    kind = "fixed"

    def motion(self):
        return sp.ImmutableMatrix.eye(4)

    def rates(self):
        z = sp.ImmutableMatrix.zeros(3, 1)
        return z, z


@dataclass(frozen=True)
class Mimic(Joint):
    """A joint that follows another: ``q_m = multiplier · q + offset`` (a URDF ``<mimic>``).

    ``driven`` is the motion written in the mimicked joint's coordinate ``q``
    (a :class:`Revolute` or :class:`Prismatic` whose angle or displacement
    is ``multiplier · q + offset``). The joint has no variable of its own, so
    a chain has no Jacobian column for it; its rates are ``multiplier · q̇``
    about its axis, and propagation adds them to ``q``'s column.

    Examples
    --------
    >>> from symkin import coordinates
    >>> from symkin.model.joints import Mimic, Revolute
    >>> q, = coordinates("q")
    >>> m = Mimic(Revolute(2 * q + 1))
    >>> m.variable is None, m.source, m.rates()[0].T
    (True, q, Matrix([[0, 0, 2*q_dot]]))
    """

    driven: Joint
    kind = "mimic"

    def __post_init__(self):
        if type(self.driven) not in (Revolute, Prismatic):
            raise DHError(f"a mimic joint follows a revolute or prismatic motion, not {type(self.driven).__name__}")

    @property
    def source(self) -> Coordinate:
        """The coordinate of the mimicked joint."""
        return self.driven.variable

    @property
    def axis(self) -> sp.ImmutableMatrix:
        return self.driven.axis

    @property
    def moves(self) -> str:
        """``"R"`` or ``"P"``: the kind of motion it follows."""
        return self.driven.moves

    @property
    def value(self):
        return self.driven.value

    @property
    def driver(self):
        return self.source

    def motion(self):
        return self.driven.motion()

    def rates(self):
        return self.driven.rates()


@dataclass(frozen=True)
class Step:
    """One step ``{}^{i-1}_iT = pre · joint.motion() · post`` of a chain: frame {i-1} to frame {i}.

    (symkin 0.1 called it ``Link``; that name is left for the rigid body
    attached to frame {i}, and stays importable as an alias.)

    Attributes
    ----------
    joint : Joint
    pre, post : sympy.ImmutableMatrix
        The constant transforms before and after the joint's motion.
    name : str or None
        The name of frame {i}: its link's name (a URDF chain names every
        frame after its child link, ``"shoulder_link"``); frames can be
        selected by it (``chain.jacobian(frame="tool0")``).
    dh : tuple or None
        ``(convention, alpha, a, d, theta)`` when built from a DH row.
    joint_name : str or None
        The name of the joint that moves frame {i} (a URDF joint's,
        ``"shoulder_pan_joint"``); ``None`` where the source names none.
        Added last, so steps built positionally and pickles of older
        versions (which have none) keep working.

    Examples
    --------
    >>> from symkin import coordinates
    >>> from symkin.model.joints import Revolute, Step
    >>> q, = coordinates("q")
    >>> Step(Revolute(q), name="elbow").kind
    'R'
    """

    joint: Joint
    pre: sp.ImmutableMatrix = field(default_factory=lambda: sp.ImmutableMatrix.eye(4))
    post: sp.ImmutableMatrix = field(default_factory=lambda: sp.ImmutableMatrix.eye(4))
    name: str | None = None
    dh: tuple | None = None  # (convention, alpha, a, d, theta) when built from a DH row
    joint_name: str | None = None  # the URDF joint's name (``name`` is its child link's); last, for old pickles

    @property
    def kind(self) -> str:
        """The joint type's :attr:`Joint.kind`: ``"R"``, ``"P"``, ``"fixed"`` or ``"mimic"``."""
        return self.joint.kind

    def transform(self) -> sp.ImmutableMatrix:
        return matmul(matmul(self.pre, self.joint.motion()), self.post)


#: symkin 0.1's name of :class:`Step`.
Link = Step

public(Joint, Revolute, Prismatic, Fixed, Mimic, Step, Link)  # symkin.Joint …: reprs and pickles name no internal module
