"""Serial chains: joints, links, Denavit–Hartenberg rows, forward kinematics.

A chain is a tuple of :class:`Link` steps. Step i takes frame {i-1} to
frame {i} as ``{}^{i-1}_iT = A · M(q_i) · B`` with constant transforms
``A`` (``pre``) and ``B`` (``post``) and a joint motion ``M``:

* :class:`Revolute` -- rotation ``rot(axis, θ)`` about a unit axis of the
  joint frame (θ contains the joint variable, ``θ = q + offset`` allowed);
* :class:`Prismatic` -- translation ``axis · d`` along a unit axis;
* :class:`Fixed` -- no motion (a tool frame, a mounting offset).

Modified DH (Craig; the lecture's own, the default) row i holds
``(α_{i-1}, a_{i-1}, d_i, θ_i)`` and gives ``A = RotX(α_{i-1}) TransX(a_{i-1})``,
``M = RotZ(θ_i) TransZ(d_i)``, ``B = I``, so the joint axis is ``ẑ_i`` and
``{}^{i-1}O_i = (a_{i-1}, -sα d_i, cα d_i)``. Standard DH row i holds
``(θ_i, d_i, a_i, α_i)`` and gives ``A = I``, ``M = RotZ(θ_i) TransZ(d_i)``,
``B = TransX(a_i) RotX(α_i)``: the joint axis is ``ẑ_{i-1}``.

Chains are immutable values: building one does no symbolic work; transforms
and velocities are computed on request and cached on the instance.

References
----------
Ghosal, lecture 19, eqs. 13–16 (R and P joints, axis along ``ẑ_i``).

Examples
--------
>>> from symkin import SerialChain, coordinates
>>> from sympy import symbols
>>> t1, t2 = coordinates("theta_1 theta_2")
>>> l1, l2 = symbols("l_1 l_2", positive=True)
>>> arm = SerialChain.from_dh([{"theta": t1}, {"a": l1, "theta": t2}, {"a": l2}])
>>> arm.coordinates
(theta_1, theta_2)
>>> arm.origin(3).T
Matrix([[l_1*cos(theta_1) + l_2*cos(theta_1 + theta_2), l_1*sin(theta_1) + l_2*sin(theta_1 + theta_2), 0]])
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property

import sympy as sp

from .core.coordinates import Coordinate
from .model.dh import DH_KEYS, dh_link
from .errors import DHError, FrameIndexError, InputError, InputTypeError
from .model.joints import Fixed, Joint, Link, Prismatic, Revolute, rotation_part, transform, translation_part
from .spatial.rotations import as_vector3
from .core.simplification import matmul
from .core.simplification import CHAIN
from .core.simplification import simplify as _simplify

__all__ = [
    "Joint",
    "Revolute",
    "Prismatic",
    "Fixed",
    "Link",
    "SerialChain",
    "transform",
    "DH_KEYS",
]

# ---------------------------------------------------------------------------
# The chain
# ---------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class SerialChain:
    """An open kinematic chain of links, frames {0} … {N}.

    Use :meth:`from_dh` to build one from a DH table, or pass ``links``.

    Attributes
    ----------
    links : tuple of Link
        Step i (1-based) takes frame {i-1} to {i}.
    name : str
    parameters : dict
        Published numeric values of the symbolic parameters, if any
        (use :meth:`subs` to substitute them).
    simplify : callable or None
        What every result of this chain passes through: symkin's fast
        :func:`symkin.simplify` by default; any callable ``expr -> expr``
        (e.g. ``sympy.trigsimp``) or ``None`` for raw products. See
        :meth:`with_simplify`.
    """

    links: tuple
    name: str = "chain"
    parameters: Mapping = field(default_factory=dict)
    simplifier: object = field(default=_simplify, repr=False)

    def __post_init__(self):
        object.__setattr__(self, "links", tuple(self.links))
        seen = {}
        for i, link in enumerate(self.links, start=1):
            if not isinstance(link, Link):
                raise DHError(f"link {i} is a {type(link).__name__}, not a Link")
            q = link.joint.variable
            if q is not None:
                if q in seen:
                    raise DHError(f"coordinate {q} appears in rows {seen[q]} and {i}; each joint needs its own")
                seen[q] = i
        object.__setattr__(self, "parameters", dict(self.parameters))

    # -- construction -------------------------------------------------------
    def __getstate__(self):
        """What a pickle keeps: the model's fields, never the derived results cached on it.

        A result pickles with its chain, so a chain that had computed more
        used to pickle larger (a planar 2R's Jacobian 2.5 kB fresh, 4.9 kB
        later); the caches are rebuilt on demand after loading.
        """
        return {k: v for k, v in self.__dict__.items() if not k.startswith("_")}

    def with_simplify(self, simplify) -> "SerialChain":
        """The same chain with another simplifier (``None`` for none).

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().with_simplify(None).origin(3)[0]
        l_1*cos(theta_1) + l_2*(-sin(theta_1)*sin(theta_2) + cos(theta_1)*cos(theta_2))
        """
        if simplify is not None and not callable(simplify):
            raise InputTypeError(f"simplify must be callable or None, not {type(simplify).__name__}")
        return SerialChain(self.links, self.name, self.parameters, simplify)

    with_simplifier = with_simplify

    @property
    def simplify(self):
        """The old name of :attr:`simplifier` (it read like a method to call); the same object."""
        return self.simplifier

    def _simp(self, M):
        return M if self.simplifier is None else sp.ImmutableMatrix(self.simplifier(sp.ImmutableMatrix(M)))

    @classmethod
    def from_dh(cls, rows: Sequence[Mapping], convention: str = "modified", name: str = "chain",
                parameters: Mapping | None = None) -> "SerialChain":
        """Build a chain from Denavit–Hartenberg rows.

        Parameters
        ----------
        rows : sequence of mappings
            Keys ``alpha``, ``a``, ``d``, ``theta`` (missing keys are 0),
            optionally ``name`` and ``joint`` (``"R"``, ``"P"``, ``"fixed"``,
            checked against where the coordinate is). The joint variable is
            the coordinate in ``theta`` (R) or in ``d`` (P); a row with no
            coordinate is a fixed frame (a tool).
        convention : {"modified", "standard"}
            ``"modified"`` (Craig, the lecture's): row i is
            ``(α_{i-1}, a_{i-1}, d_i, θ_i)``. ``"standard"``: row i is
            ``(θ_i, d_i, a_i, α_i)``.
        name : str
        parameters : mapping, optional
            Numeric values of the symbolic parameters.

        Raises
        ------
        DHError
            For a row that is not a mapping, an unknown key, a coordinate in
            both θ and d or in two rows, a coordinate in α or a.

        Examples
        --------
        >>> from symkin import SerialChain, coordinates
        >>> q1, d2 = coordinates("theta_1 d_2")
        >>> SerialChain.from_dh([{"theta": q1}, {"d": d2}]).kinds
        ('R', 'P')
        """
        if convention not in ("modified", "standard"):
            raise DHError(f"convention must be 'modified' or 'standard', not {convention!r}")
        if isinstance(rows, Mapping) or isinstance(rows, (str, bytes)):
            raise DHError("rows must be a sequence of mappings, one per frame")
        links = tuple(dh_link(r, i, convention) for i, r in enumerate(rows, start=1))
        if not links:
            raise DHError("a chain needs at least one row")
        return cls(links, name, parameters or {})

    # -- structure ----------------------------------------------------------
    @property
    def n_frames(self) -> int:
        """Number of frames after the base: frames are 0 … n_frames."""
        return len(self.links)

    @property
    def kinds(self) -> tuple[str, ...]:
        """Joint kind of each step (``'R'``, ``'P'``, ``'fixed'``)."""
        return tuple(link.kind for link in self.links)

    @property
    def coordinates(self) -> tuple[Coordinate, ...]:
        """The joint variables, in order."""
        return tuple(link.joint.variable for link in self.links if link.joint.variable is not None)

    @property
    def rates(self) -> tuple[Coordinate, ...]:
        """The joint rates ``q̇``, in order."""
        return tuple(q.rate for q in self.coordinates)

    @property
    def dof(self) -> int:
        return len(self.coordinates)

    def frame_label(self, i: int) -> str:
        """Label of frame i in formulas: its link name (``Tool``) or its number.

        Examples
        --------
        >>> from symkin.robots import planar_3r
        >>> [planar_3r().frame_label(i) for i in (0, 3, 4)]
        ['0', '3', 'Tool']
        """
        i = self.check_index(i)
        name = self.links[i - 1].name if i > 0 else None
        return name if name and name.isalnum() else str(i)

    def joint_frame(self, q) -> int:
        """The frame index whose step holds the joint variable ``q``."""
        for i, link in enumerate(self.links, start=1):
            if link.joint.variable == q:
                return i
        raise KeyError(f"{q} is not a joint variable of {self.name}")

    def check_index(self, i, what="frame") -> int:
        """Frame ``i`` as an index ``0 … n_frames`` (negative counts from the end), or a clear error.

        Raises
        ------
        FrameIndexError
            For a non-integer or an index out of range (the message gives the range).

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().check_index(-1), planar_2r().n_frames
        (3, 3)
        """
        if isinstance(i, bool) or not isinstance(i, int):
            raise FrameIndexError(f"{what} index must be an int, got {i!r}")
        if i < 0:
            i += self.n_frames + 1
        if not 0 <= i <= self.n_frames:
            raise FrameIndexError(f"{what} {i} is out of range: {self.name} has frames 0 … {self.n_frames}")
        return i

    _check_index = check_index  # the name the algorithms used before it was public

    # -- forward kinematics -------------------------------------------------
    @cached_property
    def _base_transforms(self) -> tuple:
        Ts = [sp.ImmutableMatrix.eye(4)]
        for link in self.links:
            T = matmul(Ts[-1], link.transform())
            Ts.append(transform(self._simp(rotation_part(T)), self._simp(translation_part(T))))
        return tuple(Ts)

    def transform(self, i: int, j: int = 0) -> sp.ImmutableMatrix:
        """``{}^j_iT``: the pose of frame {i} described in frame {j}.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().transform(3, 1)[:3, 3].T
        Matrix([[l_1 + l_2*cos(theta_2), l_2*sin(theta_2), 0]])
        """
        i, j = self.check_index(i), self.check_index(j)
        if j == 0:
            return self._base_transforms[i]
        if i < j:
            T = self.transform(j, i)
            R, p = rotation_part(T), translation_part(T)
            return transform(R.T, self._simp(-R.T * p))
        T = sp.ImmutableMatrix.eye(4)
        for link in self.links[j:i]:
            T = matmul(T, link.transform())
        return transform(self._simp(rotation_part(T)), self._simp(translation_part(T)))

    def rotation(self, i: int, j: int = 0) -> sp.ImmutableMatrix:
        """``{}^j_iR``: the orientation of frame {i} described in frame {j}.

        Rotations in {0} are built on their own (no positions) unless the full
        transforms are known already; both ways give the same expressions.
        """
        i, j = self.check_index(i), self.check_index(j)
        if j == 0 and "_base_transforms" not in self.__dict__:
            return self._base_rotations[i]
        return rotation_part(self.transform(i, j))

    @cached_property
    def _base_rotations(self) -> tuple:
        Rs = [sp.ImmutableMatrix.eye(3)]
        for link in self.links:
            Rs.append(self._simp(matmul(Rs[-1], rotation_part(link.transform()))))
        return tuple(Rs)

    def origin(self, i: int, j: int = 0) -> sp.ImmutableMatrix:
        """``{}^jO_i``: the origin of frame {i} described in frame {j}."""
        return translation_part(self.transform(i, j))

    # -- parameters ---------------------------------------------------------
    def subs(self, values: Mapping | None = None) -> "SerialChain":
        """A new chain with parameter values substituted (default: published ones).

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().subs({"l_1": 1, "l_2": 2}).origin(3)[0]
        cos(theta_1) + 2*cos(theta_1 + theta_2)
        """
        values = dict(self.parameters if values is None else values)
        by_name = {}
        for link in self.links:
            for M in (link.pre, link.post, link.joint.motion()):
                for s in M.free_symbols:
                    by_name[s.name] = s
        rep = {}
        for k, v in values.items():
            key = by_name.get(k) if isinstance(k, str) else k
            if key is None:
                continue
            if isinstance(v, str):
                raise DHError(f"subs: the value of {k} is the string {v!r}; give a number or SymPy expression "
                              "(strings are never evaluated)")
            try:
                rep[key] = sp.sympify(v, strict=True)
            except (sp.SympifyError, TypeError):
                raise DHError(f"subs: the value of {k} ({v!r}) is not a number or SymPy expression") from None
        new_links = []
        for link in self.links:
            j = link.joint
            if isinstance(j, Revolute):
                j = Revolute(j.angle.xreplace(rep), j.axis.xreplace(rep))
            elif isinstance(j, Prismatic):
                j = Prismatic(j.displacement.xreplace(rep), j.axis.xreplace(rep))
            dh = None if link.dh is None else (link.dh[0],) + tuple(sp.sympify(x).xreplace(rep) for x in link.dh[1:])
            new_links.append(Link(j, link.pre.xreplace(rep), link.post.xreplace(rep), link.name, dh))
        return SerialChain(tuple(new_links), self.name, {}, self.simplifier)

    # -- velocities (symkin.kinematics.velocities) -------------------------------------
    def link_velocities(self, simplify=CHAIN, progress=None, form: str = "closed"):
        """Velocities of every frame by outward propagation (eqs. 13–16).

        ``simplify`` defaults to the chain's own simplifier; the default
        result is cached on the chain. See
        :func:`symkin.kinematics.velocities.link_velocities` for the parameters.

        Parameters
        ----------
        form : {"closed", "program", "auto"}
            ``"closed"`` (the default): simplified closed forms, one
            :class:`symkin.kinematics.velocities.FrameVelocity` per frame;
            ``"program"``: every link's ``[V; ω]`` as the columns of a
            :class:`symkin.core.program.Program` of named intermediates (linear
            in the number of axes; :func:`symkin.kinematics.program_builders.velocities_program`);
            ``"auto"``: the program from :data:`symkin.model.form.PROGRAM_DOF`
            joints on, or for inexact (decimal) angles
            (:func:`symkin.model.form.prefers_program`).

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().link_velocities()[2].v.T
        Matrix([[l_1*sin(theta_2)*theta_1_dot, l_1*cos(theta_2)*theta_1_dot, 0]])
        >>> planar_2r().link_velocities(form="program").shape   # [V; ω] of frames 1, 2, 3
        (6, 3)
        """
        from .kinematics.program_builders import velocities_program
        from .model.form import resolve_form
        from .kinematics.velocities import link_velocities

        if resolve_form(self, form) == "program":
            cache = self.__dict__.setdefault("_jacobians", {})
            if "velocities" not in cache:
                cache["velocities"] = velocities_program(self, progress)
            return cache["velocities"]
        if simplify != CHAIN and simplify is not self.simplifier:  # an explicit simplifier: not the cached result
            return link_velocities(self, simplify, progress)
        cached = self.__dict__.get("_velocities")
        if cached is None:
            cached = link_velocities(self, self.simplifier, progress)
            self.__dict__["_velocities"] = cached
        return cached

    def link_accelerations(self, simplify=CHAIN, progress=None):
        r"""Angular and linear accelerations of every frame, outward from the base (eqs. 13–16 differentiated).

        The default result is cached on the chain; see
        :func:`symkin.kinematics.accelerations.link_accelerations`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().link_accelerations()[2].omega_dot.T
        Matrix([[0, 0, theta_1_ddot + theta_2_ddot]])
        """
        from .kinematics.accelerations import link_accelerations

        if simplify != CHAIN and simplify is not self.simplifier:
            return link_accelerations(self, simplify, progress)
        cached = self.__dict__.get("_accelerations")
        if cached is None:
            cached = link_accelerations(self, self.simplifier, progress)
            self.__dict__["_accelerations"] = cached
        return cached

    # -- Jacobians and statics (symkin.kinematics.jacobian, symkin.kinematics.statics) -----------
    def jacobian(self, frame: int = 0, point=None, link: int | None = None, task=None, form: str = "auto",
                 progress=None):
        """Geometric Jacobian ``[V; ω] = J q̇``; see :func:`symkin.kinematics.jacobian.jacobian`.

        Parameters
        ----------
        form : {"auto", "closed", "program"}
            ``"closed"``: simplified closed-form entries (a :class:`symkin.Jacobian`);
            ``"program"``: a :class:`symkin.core.program.Program` of named
            intermediates, built link by link, linear in the number of axes;
            ``"auto"``: the program for inexact (decimal) angles, else
            closed below :data:`symkin.model.form.PROGRAM_DOF` joints (a
            tilted constant rotation counting as two: Baxter's arm),
            program from there on (:func:`symkin.model.form.prefers_program`).
            The result's ``form`` says which.
        progress : callable, optional
            ``progress(i, n)`` while a program is built.

        Examples
        --------
        >>> from symkin.robots import planar_3r
        >>> J = planar_3r().jacobian()
        >>> J.det(), J.task, J.form
        (l_1*l_2*sin(theta_2), ('v_x', 'v_y', 'omega_z'), 'closed')
        >>> planar_3r().jacobian(form="program").form
        'program'
        """
        from .kinematics.jacobian import jacobian
        from .kinematics.program_builders import jacobian_program
        from .model.form import resolve_form

        plain = point is None and link is None and task is None
        if resolve_form(self, form, program_allowed=plain) == "program":
            if not plain:
                raise InputError("the program form is the Jacobian of the last frame's origin, all six rows: "
                                 "point, link and task need form='closed'")
            key = ("program", frame)
            cache = self.__dict__.setdefault("_jacobians", {})
            if key not in cache:
                cache[key] = jacobian_program(self, self.check_index(frame), progress)
            return cache[key]

        key = (frame, None if point is None else as_vector3(point, "point"), link,
               task if task is None or isinstance(task, str) else tuple(task))
        cache = self.__dict__.setdefault("_jacobians", {})
        if key not in cache:  # (each chain has one simplifier: with_simplify makes another chain)
            cache[key] = jacobian(self, frame, point, link, task=task)
        return cache[key]

    def jacobian_dot(self, frame: int = 0, point=None, link: int | None = None, task=None, form: str = "auto",
                     progress=None):
        """``J̇``, the time derivative of :meth:`jacobian` (same arguments); see :func:`symkin.kinematics.jacobian_derivatives.jacobian_dot`.

        ``form`` as for :meth:`jacobian` (the program form: the last frame's
        origin, all six rows, :func:`symkin.core.program.jacobian_dot_program`).

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().jacobian_dot().shape
        (6, 2)
        """
        return self._one_up("jacobian_dot", frame, point, link, task, form, progress)

    def jacobian_dot_rates(self, frame: int = 0, point=None, link: int | None = None, task=None, form: str = "auto",
                           progress=None):
        """``J̇ q̇``, the velocity-product term of ``V̇ = J q̈ + J̇ q̇``; see :func:`symkin.kinematics.jacobian_derivatives.jacobian_dot_rates`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().jacobian_dot_rates().shape
        (6, 1)
        """
        return self._one_up("jacobian_dot_rates", frame, point, link, task, form, progress)

    def hessian(self, frame: int = 0, point=None, link: int | None = None, task=None, form: str = "auto",
                progress=None):
        """The kinematic Hessian ``∂J/∂q`` (``n × rows × n``); see :func:`symkin.kinematics.jacobian_derivatives.hessian`.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().hessian().shape
        (2, 6, 2)
        """
        return self._one_up("hessian", frame, point, link, task, form, progress)

    def _one_up(self, what, frame, point, link, task, form, progress):
        from .kinematics import jacobian_derivatives as closed
        from .model.form import resolve_form
        from .kinematics import derivative_programs as program_dot

        plain = point is None and link is None and task is None
        if resolve_form(self, form, program_allowed=plain) == "program":
            if not plain:
                raise InputError("the program form is for the last frame's origin, all six rows: "
                                 "point, link and task need form='closed'")
            key = (what, "program", frame)
            maker = getattr(program_dot, f"{what}_program")
        else:
            key = (what, frame, None if point is None else as_vector3(point, "point"), link,
                   task if task is None or isinstance(task, str) else tuple(task))
            maker = None
        cache = self.__dict__.setdefault("_jacobians", {})
        if key not in cache:
            if maker is not None:
                cache[key] = maker(self, self.check_index(frame), progress)
            else:
                cache[key] = getattr(closed, what)(self, frame, point, link, task)
        return cache[key]

    # -- inverse velocity kinematics (symkin.kinematics.inverse) ------------------------
    def inverse_jacobian(self, frame: int | None = None, task=None):
        """Closed-form ``J⁻¹`` of a square Jacobian, with its singular set; see :func:`symkin.kinematics.inverse.inverse_jacobian`.

        Derived once per ``(frame, task)`` and kept on the chain; so is the
        ``ValueError`` where there is none (not square, not compact), raised
        again at once on the next call.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().inverse_jacobian().shape
        (2, 2)
        """
        from .kinematics.inverse import inverse_jacobian

        cache = self.__dict__.setdefault("_jacobians", {})
        key = ("inverse", frame, task if task is None or isinstance(task, str) else tuple(task))
        if key not in cache:
            try:
                cache[key] = inverse_jacobian(self, frame, task)
            except ValueError as exc:
                cache[key] = exc
        found = cache[key]
        if isinstance(found, ValueError):
            raise found.with_traceback(None)
        return found

    def joint_rates(self, twist, frame: int | None = None, task=None, at=None):
        """``q̇ = J⁻¹ V`` for a desired twist; see :func:`symkin.kinematics.inverse.joint_rates`.

        The inverse is this chain's :meth:`inverse_jacobian` (derived on the
        first call, then reused), so calls at many configurations only
        evaluate it.

        Examples
        --------
        >>> from symkin.robots import planar_2r
        >>> planar_2r().joint_rates([0, 1], at={"theta_1": 0, "theta_2": 1.2}).shape
        (2,)
        """
        from .kinematics.inverse import joint_rates

        return joint_rates(self, twist, frame, task, at, inverse=SerialChain.inverse_jacobian)

    def inverse_velocity(self, frame: int = 0, point=None, task=None, backend: str = "c-or-numpy", params=None):
        """Numeric pseudo-inverse, damped least squares, null space, manipulability; see :class:`symkin.kinematics.inverse.InverseVelocity`.

        Examples
        --------
        >>> from symkin.robots import panda
        >>> panda(numeric=True).inverse_velocity(backend="numpy").dof
        7
        """
        from .kinematics.inverse import InverseVelocity

        return InverseVelocity(self, frame, point, task, backend, params)

    def analytical_jacobian(self, euler: str = "ZYX", frame: int = 0, intrinsic: bool = True, angles=None):
        """Analytical Jacobian of the pose of {N} relative to ``frame``; see :func:`symkin.kinematics.analytical.analytical_jacobian`."""
        from .kinematics.analytical import analytical_jacobian

        return analytical_jacobian(self, euler, frame, intrinsic, angles)

    def singularities(self, task=None, rows=None, gram: bool = False):
        """Singular set of the chain's Jacobian; see :func:`symkin.kinematics.jacobian.singularities`.

        Examples
        --------
        >>> from symkin.robots import scara
        >>> s = scara().singularities()
        >>> s.task, [str(c) for c in s]
        (('v_x', 'v_y', 'v_z', 'omega_z'), ['sin(theta_2) = 0  (theta_2 = 0, pi)'])
        """
        from .kinematics.jacobian import singularities

        return singularities(self, task=task, rows=rows, gram=gram)

    def point_velocity(self, link: int, point=None, frame: int = 0):
        """``[V; ω]`` of a point fixed in ``link``; see :func:`symkin.kinematics.jacobian.point_velocity`."""
        from .kinematics.jacobian import point_velocity

        return point_velocity(self, link, point, frame)

    def joint_forces(self, force, moment, frame: int | None = None, method: str = "jacobian", form: str = "auto"):
        """Joint torques/forces for a tip wrench; see :func:`symkin.kinematics.statics.joint_forces`."""
        from .kinematics.statics import joint_forces

        return joint_forces(self, force, moment, frame, method, form)

    def __repr__(self) -> str:
        return f"SerialChain({self.name!r}, {''.join(k if k != 'fixed' else 'F' for k in self.kinds)}, dof={self.dof})"
