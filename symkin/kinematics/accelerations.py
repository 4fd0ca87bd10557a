r"""Link-by-link accelerations, outward from the base: one derivative up from eqs. 13–16.

For step i of a chain, ``{}^{i-1}_iT = A · M(q_i) · B`` (see
:mod:`symkin.chain`), the velocities propagate as in
:mod:`symkin.kinematics.velocities` and the accelerations with them (Craig's
outward recursion):

* a constant step ``(R, t)`` (``A``, ``B``): ``ω̇' = Rᵀ ω̇`` and
  ``V̇' = Rᵀ (V̇ + ω̇ × t + ω × (ω × t))``;
* an R joint about ``ẑ``: ``ω̇' = Rᵀ ω̇ + (Rᵀ ω) × θ̇ ẑ + θ̈ ẑ`` and
  ``V̇' = Rᵀ V̇``;
* a P joint along ``ẑ``: ``ω̇' = ω̇`` and
  ``V̇' = V̇ + ω̇ × d ẑ + ω × (ω × d ẑ) + 2 ω × ḋ ẑ + d̈ ẑ``.

``{}^{i}\dot{ω}_i`` is the angular acceleration of frame i and
``{}^{i}\dot{\mathbf{V}}_i`` the (classical) acceleration of its origin,
both relative to {0} and described in {i}. Joint accelerations are the
coordinates' second rates (``θ̈_1`` is ``theta_1_ddot``), plain symbols like
the rates. Each component is simplified as it is built.

References
----------
Ghosal, lecture 19, eqs. 13–16 (the velocities differentiated once more);
J. J. Craig, *Introduction to Robotics*, eqs. 6.32–6.35.

Examples
--------
>>> from symkin.robots import planar_2r
>>> acc = planar_2r().link_accelerations()
>>> acc[2].omega_dot.T
Matrix([[0, 0, theta_1_ddot + theta_2_ddot]])
>>> acc[2].v_dot.T
Matrix([[l_1*sin(theta_2)*theta_1_ddot - l_1*cos(theta_2)*theta_1_dot**2, l_1*sin(theta_2)*theta_1_dot**2 + l_1*cos(theta_2)*theta_1_ddot, 0]])
"""

from __future__ import annotations

from functools import partial

from collections.abc import Callable
from dataclasses import dataclass, field

import sympy as sp

from ..core.coordinates import time_derivative
from .velocities import FrameSequence, aligned
from ..core.results import FrameVector
from ..core.simplification import CHAIN, matmul, simplify_with
from ..errors import InputError
from ..model.store import store_of
from ..lazy import public

__all__ = ["FrameAcceleration", "LinkAccelerations", "link_accelerations", "MAX_OPS"]

#: The size limit of one link's closed-form accelerations (``count_ops``), see :func:`link_accelerations`.
MAX_OPS = 40_000
#: :meth:`LinkAccelerations.in_frame` simplifies the rotated components up to this size (a 7-axis arm's
#: last link, about 10,000 operations, would take 40 s); larger ones are kept as rotated products.
SIMPLIFY_OPS = 2_000


@dataclass(frozen=True)
class FrameAcceleration:
    r"""Angular acceleration of one frame and the acceleration of its origin, relative to {0}.

    Attributes
    ----------
    frame : int
    omega_dot : FrameVector
        ``{}^{j}\dot{ω}_i`` (3×1).
    v_dot : FrameVector
        ``{}^{j}\dot{\mathbf{V}}_i``, the classical acceleration of the origin O_i (3×1).
    described_in : int
    chain : SerialChain

    Examples
    --------
    >>> from symkin.robots import planar_2r
    >>> print(planar_2r().link_accelerations()[1]._lecture_latex())
    \begin{aligned}{}^{1}\dot{\omega}_{1} &= \begin{pmatrix}0\\0\\\ddot{\theta}_{1}\end{pmatrix} \\ {}^{1}\dot{\mathbf{V}}_{1} &= \begin{pmatrix}0\\0\\0\end{pmatrix}\end{aligned}
    """

    frame: int
    omega_dot: sp.ImmutableMatrix
    v_dot: sp.ImmutableMatrix
    described_in: int
    chain: object = field(default=None, repr=False, compare=False)

    def __post_init__(self):
        for name, kind in (("omega_dot", "omega_dot"), ("v_dot", "V_dot")):
            object.__setattr__(self, name, FrameVector.make(
                getattr(self, name), quantity=kind, frame=self.frame, described_in=self.described_in,
                chain=self.chain, point=None))

    @property
    def twist_dot(self) -> FrameVector:
        """``[V̇; ω̇]`` (6×1), linear first as the twists."""
        return FrameVector.make(sp.ImmutableMatrix.vstack(self.v_dot.matrix, self.omega_dot.matrix),
                                   quantity="twist_dot", frame=self.frame, described_in=self.described_in,
                                   chain=self.chain, point=None)

    def _lecture_rows(self) -> list:
        from ..core.latex import latex

        return [r"%s &= %s" % (x.latex_label(), latex(x.matrix)) for x in (self.omega_dot, self.v_dot)]

    def _lecture_latex(self) -> str:
        return aligned(self._lecture_rows())

    def _repr_latex_(self) -> str:
        return "$$%s$$" % self._lecture_latex()


class LinkAccelerations(FrameSequence):
    """Accelerations of frames 0 … N of a chain, each in its own frame (a read-only sequence).

    ``acc[i]`` is a :class:`FrameAcceleration`; :meth:`in_frame` describes
    all of them in another frame. Jupyter shows every link's in one
    aligned block, and ``to_derivation()`` makes a document of them.
    """

    _vectors = (("omega_dot", "omega_dot"), ("V_dot", "v_dot"))
    _title = "Link accelerations"

    def in_frame(self, j: int) -> "LinkAccelerations":
        r"""The same accelerations described in frame {j}: ``{}^{j}\dot{ω}_i = {}^{j}_{i}R\,{}^{i}\dot{ω}_i``.

        Components are simplified when they are small (:data:`SIMPLIFY_OPS`).
        """
        j = self._chain.check_index(j)
        out = []
        for e in self._entries:
            if e.described_in == j:
                out.append(e)
                continue
            R = self._chain.rotation(e.described_in, j)  # from the frame it is described in
            wd, a = matmul(R, e.omega_dot.matrix), matmul(R, e.v_dot.matrix)
            if sp.count_ops(list(e.omega_dot) + list(e.v_dot)) <= SIMPLIFY_OPS:
                simp = self._chain.simplifier
                wd, a = simplify_with(simp, wd), simplify_with(simp, a)
            out.append(FrameAcceleration(e.frame, sp.ImmutableMatrix(wd), sp.ImmutableMatrix(a), j, self._chain))
        return LinkAccelerations(self._chain, out, j)

    def base(self) -> "LinkAccelerations":
        """Accelerations described in {0}."""
        return self.in_frame(0)

    def __repr__(self):
        where = "own frames" if self._described_in is None else f"frame {self._described_in}"
        return f"<LinkAccelerations of {self._chain.name}: {len(self)} frames, described in {where}>"


def _rigid(R, t, w, wd, v, a):
    """A constant step ``(R, t)``: the new frame's ω, ω̇, V, V̇ from the old one's."""
    if any(x != 0 for x in t):
        v = v + w.cross(t)
        a = a + wd.cross(t) + w.cross(w.cross(t))
    if R != sp.eye(3):
        w, wd, v, a = (matmul(R.T, x) for x in (w, wd, v, a))
    return w, wd, v, a


def _joint(joint, w, wd, v, a):
    """Through the joint's motion: rotation about, or translation along, its axis."""
    M = joint.motion()
    RM, pM = M[:3, :3], M[:3, 3]
    w_rel, v_rel = joint.rates()
    wd_rel, a_rel = time_derivative(w_rel), time_derivative(v_rel)
    w, wd, v, a = _rigid(RM, pM, w, wd, v, a)
    # the relative motion (R: θ̇ ẑ, θ̈ ẑ; P: ḋ ẑ, d̈ ẑ), with its Coriolis terms
    wd = wd + w.cross(w_rel) + wd_rel
    a = a + 2 * w.cross(v_rel) + a_rel
    return w + w_rel, wd, v + v_rel, a


def link_accelerations(chain, simplify: Callable | str | None = CHAIN, progress: Callable | None = None,
                       max_ops: int | None = MAX_OPS) -> LinkAccelerations:
    r"""Angular and linear accelerations of every frame, link by link from the base.

    Parameters
    ----------
    chain : SerialChain
        Any joints (R, P, fixed, mimic); at least one moving.
    simplify : callable or None
        Applied to each link's components (symkin's simplifier, grouped by
        joint rates, by default); ``None`` keeps raw products.
    progress : callable, optional
        ``progress(i, n)`` after frame i of n.
    max_ops : int or None
        Stop with a ``ValueError`` when one link's closed forms (from the
        fourth link on) pass this many operations; long chains want the program form
        (``chain.jacobian_dot_rates(form="program")``).

    Returns
    -------
    LinkAccelerations
        ``acc[i].omega_dot``, ``acc[i].v_dot`` in frame {i}; ``acc[0]`` is zero
        (the base is at rest).

    Raises
    ------
    ValueError
        For a chain without a moving joint (its accelerations are zero),
        or past ``max_ops``.

    References
    ----------
    Ghosal, lecture 19, eqs. 13–16, differentiated; Craig, eqs. 6.32–6.35.

    Examples
    --------
    >>> from symkin.robots import planar_3r
    >>> from symkin.kinematics.accelerations import link_accelerations
    >>> link_accelerations(planar_3r())[3].omega_dot.T
    Matrix([[0, 0, theta_1_ddot + theta_2_ddot + theta_3_ddot]])
    """
    if not chain.coordinates:
        raise InputError(f"{chain.name} has no moving joint: every frame is at rest, its accelerations are zero")
    if (simplify == CHAIN or simplify is chain.simplifier) and max_ops == MAX_OPS:
        return store_of(chain).get(("accelerations",),
                                   lambda: _outward(chain, chain.simplifier, progress, max_ops))
    return _outward(chain, simplify, progress, max_ops)


def _outward(chain, simplify, progress, max_ops) -> LinkAccelerations:
    """The outward recursion of the accelerations, uncached."""
    simp = partial(simplify_with, chain.simplifier if simplify == CHAIN else simplify)
    zero = sp.ImmutableMatrix.zeros(3, 1)
    w = wd = v = a = zero
    entries = [FrameAcceleration(0, zero, zero, 0, chain)]
    for i, link in enumerate(chain.steps, start=1):
        w, wd, v, a = _rigid(link.pre[:3, :3], link.pre[:3, 3], w, wd, v, a)
        w, wd, v, a = _joint(link.joint, w, wd, v, a)
        w, wd, v, a = _rigid(link.post[:3, :3], link.post[:3, 3], w, wd, v, a)
        w, wd, v, a = (sp.ImmutableMatrix(simp(sp.ImmutableMatrix(x))) for x in (w, wd, v, a))
        if max_ops is not None and i > 3:
            ops = sp.count_ops(list(wd) + list(a))
            if ops > max_ops:
                raise InputError(f"{chain.name}: the closed-form accelerations of link {i} of {chain.n_frames} "
                                 f"pass max_ops={max_ops} operations ({ops}); use the program form "
                                 "(chain.jacobian_dot_rates(form='program')) or raise max_ops")
        entries.append(FrameAcceleration(i, wd, a, i, chain))
        if progress is not None:
            progress(i, chain.n_frames)
    return LinkAccelerations(chain, entries, None)

public(FrameAcceleration, LinkAccelerations, link_accelerations)  # symkin.FrameAcceleration …: reprs and pickles name no internal module
