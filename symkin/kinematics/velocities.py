"""Link-by-link velocity propagation, outward from the base (eqs. 13–16).

For step i of a chain, ``{}^{i-1}_iT = A · M(q_i) · B`` (see
:mod:`symkin.chain`). With ``{}^{i-1}O_i`` the origin of the moving joint
frame in {i-1} and ``{}^i_{i-1}R`` its rotation,

* R joint (eqs. 13–14): ``{}^iω_i = {}^i_{i-1}R {}^{i-1}ω_{i-1} + θ̇_i k̂`` and
  ``{}^iV_i = {}^i_{i-1}R ({}^{i-1}V_{i-1} + {}^{i-1}ω_{i-1} × {}^{i-1}O_i)``;
* P joint (eqs. 15–16): ``{}^iω_i = {}^i_{i-1}R {}^{i-1}ω_{i-1}`` and
  ``{}^iV_i = {}^i_{i-1}R ({}^{i-1}V_{i-1} + {}^{i-1}ω_{i-1} × {}^{i-1}O_i) + ḋ_i k̂``;
* a constant ``B`` (standard DH, tool offsets) is one more rigid step.

``{}^iω_i`` and ``{}^iV_i`` are the velocities of frame i relative to {0},
described in {i}: they are not zero. Each component is simplified as it is
built (:func:`symkin.core.simplification.simplify`, grouped by joint rates), so
expressions stay compact all the way out.

References
----------
Ghosal, lecture 19, eqs. 13–18.

Examples
--------
>>> from symkin.robots import planar_3r
>>> vel = planar_3r().link_velocities()
>>> vel[2].v.T
Matrix([[l_1*sin(theta_2)*theta_1_dot, l_1*cos(theta_2)*theta_1_dot, 0]])
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import partial

import sympy as sp

from ..core.results import FrameVector
from ..core.simplification import CHAIN, matmul, simplify_with
from ..core.simplification import simplify as _simplify
from ..errors import InputError, SizeLimitError
from ..model.form import resolve_form
from ..model.store import store_of
from ..lazy import public

__all__ = ["FrameVelocity", "FrameSequence", "LinkVelocities", "link_velocities"]


@dataclass(frozen=True)
class FrameVelocity:
    """Angular and linear velocity of one frame, relative to {0}.

    Attributes
    ----------
    frame : int
        The frame i whose origin and orientation move.
    omega : ImmutableMatrix
        ``{}^jω_i`` (3×1).
    v : ImmutableMatrix
        ``{}^jV_i``, velocity of the origin O_i (3×1).
    described_in : int
        j, the frame whose axes the components refer to.

    In Jupyter both show in one aligned block, ``{}^{3}\\omega_{3} = (…)``
    over ``{}^{3}\\mathbf{V}_{3} = (…)``, in the lecture's notation.

    Examples
    --------
    >>> from symkin.robots import planar_3r
    >>> print(planar_3r().link_velocities()[2]._repr_latex_())
    $$\\begin{aligned}{}^{2}\\omega_{2} &= \\begin{pmatrix}0\\\\0\\\\\\dot{\\theta}_{1} + \\dot{\\theta}_{2}\\end{pmatrix} \\\\ {}^{2}\\mathbf{V}_{2} &= \\begin{pmatrix}l_{1} s_{2} \\dot{\\theta}_{1}\\\\l_{1} c_{2} \\dot{\\theta}_{1}\\\\0\\end{pmatrix}\\end{aligned}$$
    """

    frame: int
    omega: sp.ImmutableMatrix
    v: sp.ImmutableMatrix
    described_in: int
    chain: object = field(default=None, repr=False, compare=False)

    def __post_init__(self):
        for name in ("omega", "v"):
            object.__setattr__(self, name, FrameVector.make(
                getattr(self, name), quantity="V" if name == "v" else "omega", frame=self.frame,
                described_in=self.described_in, chain=self.chain, point=None))

    @property
    def twist(self) -> FrameVector:
        """``[V; ω]`` (6×1), linear first as in the lecture."""
        return FrameVector.make(sp.ImmutableMatrix.vstack(self.v.matrix, self.omega.matrix), quantity="twist",
                                   frame=self.frame, described_in=self.described_in, chain=self.chain, point=None)

    def _lecture_rows(self) -> list:
        from ..core.latex import latex

        return [r"%s &= %s" % (x.latex_label(), latex(x.matrix)) for x in (self.omega, self.v)]

    def _lecture_latex(self) -> str:
        """``{}^iω_i`` and ``{}^iV_i`` as one ``aligned`` block (no delimiters)."""
        return aligned(self._lecture_rows())

    def _repr_latex_(self) -> str:
        return "$$%s$$" % self._lecture_latex()


def aligned(rows) -> str:
    return "\\begin{aligned}" + " \\\\ ".join(rows) + "\\end{aligned}"


class FrameSequence(Sequence):
    """Per-frame values 0 … N of a chain: ``seq[i]`` by frame index (negative from the end), a slice, ``len``."""

    def __init__(self, chain, entries, described_in=None):
        self._chain = chain
        self._entries = tuple(entries)
        self._described_in = described_in

    def __getitem__(self, i):
        if isinstance(i, slice):
            return self._entries[i]
        return self._entries[self._chain.check_index(i)]

    def __len__(self):
        return len(self._entries)

    @property
    def chain(self):
        return self._chain

    #: (quantity kind, attribute) of the two vectors each entry holds, and the documents' default title
    _vectors = (("omega", "omega"), ("V", "v"))
    _title = "Link velocities"

    def to_derivation(self, title: str | None = None):
        """These values as a :class:`symkin.Derivation` (lecture notation), one equation per vector.

        References
        ----------
        Ghosal, lecture 19, eqs. 13–18.
        """
        from ..report.document import Derivation
        from ..core.latex import quantity

        doc = Derivation(title or f"{self._title} of {self._chain.name}")
        j = self._described_in
        for e in self._entries[1:]:
            lab = self._chain.frame_tex_label(e.frame)
            ref = lab if j is None else self._chain.frame_tex_label(j) if j else "0"
            for kind, attr in self._vectors:
                doc.equation(quantity(kind, lab, ref), getattr(e, attr))
        return doc

    def _lecture_latex(self) -> str:
        """Every link's vectors (frames 1 … N) as one ``aligned`` block."""
        shown = self._entries[1:] or self._entries
        return aligned([row for e in shown for row in e._lecture_rows()])

    def _repr_latex_(self) -> str:
        return "$$%s$$" % self._lecture_latex()


class LinkVelocities(FrameSequence):
    """Velocities of frames 0 … N of a chain (a read-only sequence).

    ``vel[i]`` is a :class:`FrameVelocity`; :meth:`in_frame` describes all
    of them in another frame, :meth:`base` in {0}. In Jupyter the
    velocities of links 1 … N show in one aligned block in the lecture's
    notation (``{}^{1}\\omega_{1}``, ``{}^{1}\\mathbf{V}_{1}``, …).
    """

    def __init__(self, chain, entries, described_in=None, simplify=None):
        super().__init__(chain, entries, described_in)
        self._simplify = simplify

    def in_frame(self, j: int, group: str | None = "terms") -> "LinkVelocities":
        """The same velocities described in frame {j}: ``{}^jω_i = {}^j_iR {}^iω_i``.

        Components are regrouped by geometric term (``l_2 s_{12}(θ̇_1+θ̇_2)``),
        the form of a derivative of a position (the lecture's eq. 18).
        """
        j = self._chain.check_index(j)
        out = [self.described(e.frame, j, group) for e in self._entries]
        return LinkVelocities(self._chain, out, j, self._simplify)

    def described(self, i: int, j: int, group: str | None = "terms") -> FrameVelocity:
        """Link ``i``'s velocities described in frame {j} alone (what :meth:`in_frame` does for every link).

        Raises
        ------
        SizeLimitError
            Where the closed form is too large to simplify, naming the link
            and the frame.

        Examples
        --------
        >>> from symkin import robots
        >>> v = robots.planar_2r().link_velocities()
        >>> v.described(2, 0).omega.T
        Matrix([[0, 0, theta_1_dot + theta_2_dot]])
        """
        e = self[i]
        j = self._chain.check_index(j)
        if e.described_in == j:
            return e
        simp = self._simplify if self._simplify is not _DEFAULT else partial(_simplify, group=group)
        R = self._chain.rotation(e.described_in, j)  # from the frame it is described in
        w = matmul(R, e.omega)
        v = matmul(R, e.v)
        if simp is not None:
            try:
                w, v = simp(w), simp(v)
            except SizeLimitError as exc:
                raise SizeLimitError(f"{self._chain.name}: the closed-form velocities of link {i} described in "
                                     f"frame {{{j}}}: {exc}") from None
        return FrameVelocity(e.frame, sp.ImmutableMatrix(w), sp.ImmutableMatrix(v), j, self._chain)

    def base(self) -> "LinkVelocities":
        """Velocities described in {0} (``{}^0ω_i``, ``{}^0V_i``)."""
        return self.in_frame(0)

    def __repr__(self):
        where = "own frames" if self._described_in is None else f"frame {self._described_in}"
        return f"<LinkVelocities of {self._chain.name}: {len(self)} frames, described in {where}>"


_DEFAULT = _simplify


#: The size limit of one link's closed-form velocities (``count_ops`` of ω and V), see :func:`link_velocities`.
MAX_OPS = 20_000


def link_velocities(chain, simplify: Callable | str | None = CHAIN, progress: Callable | None = None,
                    max_ops: int | None = MAX_OPS, form: str = "closed"):
    """Outward propagation of ``{}^iω_i`` and ``{}^iV_i`` for frames 0 … N.

    The result for the chain's own simplifier is kept in the chain's store
    (:func:`symkin.model.store.store_of`) and derived once.

    Parameters
    ----------
    chain : ChainModel
    simplify : callable, None or "chain"
        Applied to each 3-vector as it is built (through
        :func:`symkin.core.simplification.simplify_with`); the default ``"chain"``
        is the chain's :attr:`~symkin.SerialChain.simplifier`, whose default groups by
        joint rates (the lecture's printed form of ``{}^3V_3``); any callable
        taking an expression or matrix works (e.g. ``sympy.trigsimp``);
        ``None`` keeps the raw products.
    progress : callable, optional
        Called as ``progress(i, n)`` after frame i of n is done (the CLI
        prints a progress line with it).
    max_ops : int or None
        Stop with a ``ValueError`` when one link's closed-form ω and V pass
        this many operations (default :data:`MAX_OPS`): long chains have
        closed forms too large to be useful; their program forms
        (``chain.link_velocities(form="program")``,
        ``chain.jacobian(form="program")``) stay linear. ``None``: no limit.
        (Closed forms only, as is ``simplify``.)
    form : {"closed", "program", "auto"}
        ``"closed"`` (the default): simplified closed forms, one
        :class:`FrameVelocity` per frame; ``"program"``: every link's
        ``[V; ω]`` as the columns of a :class:`symkin.Program` of named
        intermediates (linear in the number of axes;
        :func:`symkin.kinematics.program_builders.velocities_program`);
        ``"auto"``: as :func:`symkin.model.form.resolve_form` decides.

    Returns
    -------
    LinkVelocities or Program
        Entry i holds frame i's velocities described in frame i.

    Raises
    ------
    ValueError
        Past ``max_ops``, naming the link and the program form.

    References
    ----------
    Ghosal, lecture 19, eqs. 13 and 14 (R joints), 15 and 16 (P joints).

    Examples
    --------
    >>> from symkin.robots import planar_3r
    >>> from symkin.kinematics.velocities import link_velocities
    >>> link_velocities(planar_3r())[3].omega.T
    Matrix([[0, 0, theta_1_dot + theta_2_dot + theta_3_dot]])
    >>> link_velocities(planar_3r(), form="program").shape   # [V; ω] of frames 1 … 4
    (6, 4)
    """
    own = simplify == CHAIN or simplify is chain.simplifier
    if resolve_form(chain, form) == "program":
        if not own:
            raise InputError("simplify= shapes closed forms; a program form is not simplified (form='closed')")
        from .program_builders import velocities_program

        return store_of(chain).get(("velocities", "program"), lambda: velocities_program(chain, progress))
    if own and max_ops == MAX_OPS:
        return store_of(chain).get(("velocities",), lambda: _outward(chain, chain.simplifier, progress, max_ops))
    return _outward(chain, simplify, progress, max_ops)


def _outward(chain, simplify, progress, max_ops) -> LinkVelocities:
    """The outward recursion itself (eqs. 13-16), uncached."""
    simp = partial(simplify_with, chain.simplifier if simplify == CHAIN else simplify)
    zero = sp.ImmutableMatrix.zeros(3, 1)
    w, v = zero, zero
    entries = [FrameVelocity(0, zero, zero, 0, chain)]
    for i, link in enumerate(chain.steps, start=1):
        RA, pA = link.pre[:3, :3], link.pre[:3, 3]
        M = link.joint.motion()
        RM, pM = M[:3, :3], M[:3, 3]
        O = pA + matmul(RA, pM)                        # {}^{i-1}O_i of the moving joint frame
        R_back = matmul(RA, RM).T                      # {}^i_{i-1}R
        w_rel, v_rel = link.joint.rates()
        v = matmul(R_back, v + w.cross(O)) + v_rel     # eqs. 14 / 16
        w = matmul(R_back, w) + w_rel                  # eqs. 13 / 15
        if link.post != sp.eye(4):                     # a constant offset B: one rigid step more
            RB, pB = link.post[:3, :3], link.post[:3, 3]
            v = matmul(RB.T, v + w.cross(pB))
            w = matmul(RB.T, w)
        if simp is not None:
            try:
                w, v = simp(sp.ImmutableMatrix(w)), simp(sp.ImmutableMatrix(v))
            except SizeLimitError as exc:
                raise SizeLimitError(f"{chain.name}: the closed-form velocities of link {i}: {exc}") from None
        w, v = sp.ImmutableMatrix(w), sp.ImmutableMatrix(v)
        if max_ops is not None and i > 3:
            ops = sp.count_ops(list(w) + list(v))
            if ops > max_ops:
                raise InputError(f"{chain.name}: the closed-form velocities of link {i} of {chain.n_frames} pass "
                                 f"max_ops={max_ops} operations ({ops}); use the program form "
                                 "(chain.link_velocities(form='program'), chain.jacobian(form='program'), "
                                 "symkin derive --form program) or raise max_ops")
        entries.append(FrameVelocity(i, w, v, i, chain))
        if progress is not None:
            progress(i, chain.n_frames)
    return LinkVelocities(chain, entries, None, chain.simplifier if simplify == CHAIN else simplify)

public(FrameVelocity, LinkVelocities, link_velocities)  # symkin.FrameVelocity …: reprs and pickles name no internal module
