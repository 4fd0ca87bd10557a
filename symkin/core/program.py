r"""Program form: a result as a straight-line sequence of named intermediate quantities.

For long chains a closed form is the wrong shape: the entries of a 12-axis
Jacobian are sums of hundreds of products, and a 30-axis one cannot be
expanded at all. What a hand derivation (or SYMORO's customised symbolic
model) writes instead is a *program*: per link the sine and cosine of the
joint, the entries of the base-frame rotation ``{}^{0}_{i}[R]`` and the
origin ``{}^{0}\mathbf{O}_{i}``, each named and computed from the previous
link's, and the results in terms of them. :class:`Program` is that: an
ordered tuple of assignments ``(symbol, expression)`` and an output matrix.
It is built directly by the propagation, one link at a time -- never by
expanding and then running CSE -- so its size and the time to build it grow
linearly with the number of axes. Constants fold as they go: with
``α ∈ {0, ±π/2}`` most products are zero or a sign and cost nothing.
Rotations about parallel axes are merged before they are named (the planar
2R's ``c_{12} = cos(q_1 + q_2)``, not ``c_1 c_2 - s_1 s_2``) and offsets
along a group are summed before they are rotated, as by hand.

A :class:`Program` is not a SymPy matrix (its entries mean nothing without
the assignments), so ``sympy.Matrix(p)`` and ``np.array(p)`` raise a
``TypeError`` naming :meth:`Program.expand` (the closed form) and
:meth:`Program.lambdify` (numbers); ``p.subs(values)`` evaluates it.

Examples
--------
>>> from symkin import robots
>>> from symkin.core.program import jacobian_program
>>> p = jacobian_program(robots.planar_2r())
>>> p.shape, p.form, [str(s) for s, _ in p.assignments]
((6, 2), 'program', ['c_1', 's_1', 'h_1', 'c_12', 's_12', 'rho_2_x', 'rho_2_y', 'rho_1_x', 'rho_1_y'])
>>> p.assignments[5:]                 # from each axis to the tip, summed from the tip backwards
((rho_2_x, c_12*l_2), (rho_2_y, l_2*s_12), (rho_1_x, c_1*l_1 + rho_2_x), (rho_1_y, l_1*s_1 + rho_2_y))
>>> p.outputs[:, 0].T                 # column 1: z_1 x rho_1 over z_1
Matrix([[-rho_1_y, rho_1_x, 0, 0, 0, 1]])
>>> from symkin.core.simplification import trig_equal
>>> trig_equal(p.expand(), robots.planar_2r().jacobian().matrix)
True

References
----------
Ghosal, lecture 19, eqs. 13-16 (the propagation); Khalil and Kleinfinger,
"Minimum operations and minimum parameters of the dynamic models of tree
structure robots" (customised symbolic models).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import sympy as sp

from ..kinematics.program_propagation import _Builder, _columns, _constant_trig, _fold, _trig_names, _Walk, coordinate_columns
from ..errors import InputError, InputTypeError

__all__ = ["Program", "prefers_program", "resolve_form", "FORMS", "jacobian_program", "fk_program", "twist_program", "statics_program", "velocities_program",
           "PROGRAM_DOF", "wrench_symbols"]

#: ``form="auto"`` takes the program form from this many joints on (closed forms below).
PROGRAM_DOF = 9
#: What one tilted constant rotation costs a closed form, in joints (see :func:`prefers_program`).
TILT_JOINTS = 2


def _tilts(chain) -> int:
    """Constant rotations before the last moving joint that are not axis permutations (an entry not 0 or ±1)."""
    moving = [i for i, l in enumerate(chain.links) if l.kind != "fixed"]
    return sum(any(e not in (0, 1, -1) for e in M[:3, :3])
               for link in (chain.links[:moving[-1] + 1] if moving else ()) for M in (link.pre, link.post))


def prefers_program(chain) -> bool:
    """What ``form="auto"`` picks: the program form for :data:`PROGRAM_DOF` joints or more (a tilted constant
    rotation counting as :data:`TILT_JOINTS` joints), or for inexact angles.

    A chain whose constant rotations before its last joint carry decimals
    that are not exactly 0 or ±1 (an unsnapped URDF's ``rpy="1.5708 0
    0.3"``, a DH ``α`` written as ``0.2618``) takes the program form at any
    length: its numbers fold as
    the propagation goes, where a closed form keeps every ``cos(0.2618)``
    residue and its simplification stalls (a 6-axis URDF: 16 s and 13,000
    operations closed, 0.3 s and 283 as a program). Mimic joints and
    joints ``θ = c q + o`` enter the program through their
    :attr:`~symkin.model.joints.Joint.coefficient` like any other.

    The size of the closed form is estimated before anything is derived:
    ``dof + TILT_JOINTS × tilts``, where a tilt is a constant rotation
    before the last joint that is not an axis permutation (an entry other
    than 0 and ±1: Baxter's shoulder mounted at π/4, a DH twist of π/6).
    Each mixes two axes' components in every column after it, and the
    closed form's simplification grows with both: measured (CPU s, closed
    ``{}^0J``) 7 joints and no tilt 1.4 (Panda), 7 and one 20-48 (Panda,
    iiwa, Gen3 with a π/4 tilt; Baxter's left arm 47), 6 and one 3.5-7
    (PUMA, UR5, Stanford), 6 and two 10-25, 3-4 and two 1 or less.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.core.program import prefers_program
    >>> prefers_program(robots.puma560()), prefers_program(robots.puma560(numeric=True))
    (False, False)
    >>> from symkin.robots.random_chains import random_dh_chain
    >>> prefers_program(random_dh_chain(PROGRAM_DOF))
    True
    >>> import sympy as sp
    >>> from symkin import SerialChain, coordinates
    >>> q = coordinates("q_1:8")
    >>> rows = [{"theta": q[0]}] + [{"alpha": sp.pi / 2, "a": 1, "theta": qi} for qi in q[1:]]
    >>> prefers_program(SerialChain.from_dh(rows))
    False
    >>> rows[3]["alpha"] = sp.pi / 4         # 7 joints and one tilt
    >>> prefers_program(SerialChain.from_dh(rows))
    True
    """
    if chain.dof + TILT_JOINTS * _tilts(chain) >= PROGRAM_DOF:
        return True
    moving = [i for i, l in enumerate(chain.links) if l.joint.moves is not None]
    for link in chain.links[:moving[-1] + 1] if moving else ():  # a tool frame's tilt at the end is harmless
        parts = list(link.pre[:3, :3]) + list(link.post[:3, :3])
        angle = link.joint.value if link.joint.moves == "R" else None
        if angle is not None:
            parts += [sp.cos(angle), sp.sin(angle)]
        if any(_constant_trig(e) or any(f not in (0, 1, -1) for f in sp.sympify(e).atoms(sp.Float))
               for e in parts):
            return True
    return False


#: The values ``form=`` takes wherever a result can be a closed form or a program.
FORMS = ("auto", "closed", "program")


def resolve_form(chain, form: str, *, program_allowed: bool = True) -> str:
    """``"closed"`` or ``"program"``: the one rule every ``form=`` argument goes through.

    ``"auto"`` takes the program where :func:`prefers_program` does and
    ``program_allowed`` (the program form is the last frame's origin with
    all six rows: a ``point``, ``link`` or ``task`` keeps the closed form);
    ``"program"`` where it is not allowed is refused.

    Raises
    ------
    ValueError
        For a value that is not one of :data:`FORMS`.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.robots.random_chains import random_dh_chain
    >>> resolve_form(robots.puma560(), "auto"), resolve_form(random_dh_chain(12), "auto")
    ('closed', 'program')
    >>> resolve_form(robots.puma560(), "fast")
    Traceback (most recent call last):
    ...
    symkin.InputError: form must be 'auto', 'closed' or 'program', not 'fast'
    """
    if form not in FORMS:
        raise InputError(f"form must be 'auto', 'closed' or 'program', not {form!r}")
    if form == "auto":
        return "program" if program_allowed and prefers_program(chain) else "closed"
    return form


class Program:
    r"""A result as named intermediates ``u_k = f_k(q, u_1..u_{k-1})`` and outputs in terms of them.

    Attributes
    ----------
    assignments : tuple of (Symbol, Expr)
        In order; each expression uses inputs, parameters and earlier symbols.
    outputs : ImmutableMatrix
        The result's entries in terms of them.
    inputs : tuple of Symbol
        The coordinates (and rates) the program reads.
    kind : str
        What it computes (``"jacobian"``, ``"fk"``).
    frame : int or None
        The frame of description.
    form : str
        ``"program"`` (closed-form results say ``"closed"``).

    Examples
    --------
    >>> from symkin import robots
    >>> p = robots.planar_2r().jacobian(form="program")
    >>> p.count_ops() > 0, p.rows, p.cols
    (True, 6, 2)
    >>> import sympy as sp
    >>> sp.Matrix(p)
    Traceback (most recent call last):
    ...
    symkin.InputTypeError: a program form is not a matrix of closed forms: use p.expand() for the closed form, p.subs(values) or p.lambdify() for numbers
    """

    form = "program"

    def __init__(self, assignments, outputs, inputs, kind: str, frame=None, name: str = "program",
                 share: bool = True, array_shape=None, parameters: Mapping | None = None, arg_groups=None):
        outputs = sp.ImmutableMatrix(outputs)
        #: published values of the chain's symbolic parameters: what :meth:`lambdify` substitutes by default
        self.parameters = dict(parameters or {})
        #: the argument groups of :meth:`lambdify` (default: the inputs grouped by derivative order)
        self.arg_groups = None if arg_groups is None else tuple(tuple(g) for g in arg_groups)
        #: for a Hessian: the shape ``(n, 6, n)`` whose C-order entries the outputs' rows hold (lambdify gives it)
        self.array_shape = None if array_shape is None else tuple(array_shape)
        assignments = _live(assignments, outputs)
        if share:
            taken = {str(s) for s, _ in assignments} | {str(s) for s in outputs.free_symbols}
            assignments, outputs = _shared(list(assignments), outputs, taken)
        self.outputs = outputs
        self.assignments = tuple(assignments)
        self.inputs = tuple(inputs)
        self.kind = kind
        self.frame = frame
        self.name = name

    # -- shape, size ------------------------------------------------------
    @property
    def shape(self):
        return self.outputs.shape

    @property
    def rows(self):
        return self.outputs.rows

    @property
    def cols(self):
        return self.outputs.cols

    def count_ops(self) -> int:
        """Arithmetic operations of the whole program (``sympy.count_ops`` of every assignment and output)."""
        return int(sum(sp.count_ops(e) for _, e in self.assignments) + sum(sp.count_ops(e) for e in self.outputs))

    @property
    def matrix(self):
        raise InputTypeError(_NOT_A_MATRIX)

    # -- values -----------------------------------------------------------
    def subs(self, values: Mapping) -> sp.ImmutableMatrix:
        """The outputs with ``values`` (symbol or name → value) put in, through the assignments in order.

        Numbers give numbers; symbols give (small) expressions where they
        fold. Exact: no floating point unless ``values`` has floats.
        """
        from ..numeric.functions import param_map

        if not isinstance(values, Mapping):
            raise InputTypeError("subs takes a mapping {symbol or name: value}")
        env = param_map(values, self.free_symbols)
        for s, e in self.assignments:
            env[s] = e.xreplace(env)
        return self.outputs.xreplace(env)

    @property
    def free_symbols(self) -> set:
        """Inputs and parameters (not the intermediates)."""
        named = {s for s, _ in self.assignments}
        out = set().union(*[e.free_symbols for _, e in self.assignments], self.outputs.free_symbols)
        return out - named

    def expand(self, max_ops: int | None = 200_000) -> sp.ImmutableMatrix:
        """The closed form: every intermediate substituted back (no simplification).

        Raises
        ------
        ValueError
            If the result would pass ``max_ops`` operations (counted as the
            substitution goes); use :meth:`lambdify` or :meth:`subs` instead.
        """
        env = {}
        for s, e in self.assignments:
            env[s] = e.xreplace(env)
            if max_ops is not None and sp.count_ops(env[s]) > max_ops:
                raise InputError(f"the closed form of this {self.kind} passes max_ops={max_ops} operations at "
                                 f"{s}; keep the program form (p.lambdify(), p.subs(values)) or raise max_ops")
        return self.outputs.xreplace(env)

    def lambdify(self, backend: str = "numpy", params: Mapping | None = None, args=None):
        """A fast numeric function of the coordinates (see :func:`symkin.lambdify`): the program, as code.

        The assignments become the statements of the generated code as they
        are (no CSE over an expanded form). One argument per kind of input:
        ``f(q)``, or ``f(q, q_dot)`` for velocities, ``f(q, wrench)`` for
        statics. ``params`` defaults to the published values of the chain's
        parameters (:attr:`parameters`), as for every closed-form result;
        pass ``{}`` to keep them symbolic (``lambdify`` then names them).

        Examples
        --------
        >>> from symkin import robots
        >>> f = robots.planar_2r().jacobian(form="program").lambdify()   # l_1, l_2 from the catalogue
        >>> f([0.0, 0.0])[1].tolist()          # the v_y row at θ = 0: l_1 + l_2, l_2
        [2.0, 1.0]
        """
        from ..numeric.functions import lambdify

        if params is None:
            params = self._default_params()
        return lambdify(list(self._lambdify_args()) if args is None else args, self, backend=backend,
                        params=params)

    # -- the result protocol (as symkin.core.results's closed forms have it) -----
    def _lambdify_args(self) -> tuple:
        """The argument groups: :attr:`arg_groups`, else the inputs by derivative order (``q``, ``q̇``)."""
        if self.arg_groups is not None:
            return self.arg_groups
        orders = {}
        for s in self.inputs:
            orders.setdefault(getattr(s, "order", 0), []).append(s)
        return tuple(tuple(orders[k]) for k in sorted(orders))

    def _default_params(self):
        return self.parameters or None

    def cse(self):
        """``(replacements, reduced)`` in the format of ``sympy.cse``: the program as it is."""
        return list(self.assignments), list(self.outputs)

    # -- printing -----------------------------------------------------------
    def to_derivation(self, doc, lhs: str) -> None:
        """Add the intermediates (as equations) and the result ``lhs = outputs`` to a :class:`symkin.Derivation`."""
        from .latex import LectureLatexPrinter

        p = LectureLatexPrinter()
        for s, e in self.assignments:
            doc.equation(p.doprint(s), e, numbered=False, plain=str(s))
        doc.equation(lhs, self.outputs)

    def _repr_latex_(self) -> str:
        from .latex import LectureLatexPrinter

        p = LectureLatexPrinter()
        rows = [f"{p.doprint(s)} &= {p.doprint(e)}" for s, e in self.assignments[:60]]
        if len(self.assignments) > 60:
            rows.append(r"&\vdots \quad \text{(%d more)}" % (len(self.assignments) - 60))
        rows.append(r"\text{%s} &= %s" % (self.kind, p.doprint(self.outputs)))
        return "$$\\begin{aligned}" + " \\\\ ".join(rows) + "\\end{aligned}$$"

    def __repr__(self) -> str:
        return (f"<Program {self.kind} of {self.name}: {self.rows}x{self.cols}, {len(self.assignments)} "
                f"intermediates, {self.count_ops()} ops>")

    # -- not a matrix -------------------------------------------------------
    def _sympy_(self):
        raise InputTypeError(_NOT_A_MATRIX)

    def __array__(self, *args, **kwargs):
        raise InputTypeError(_NOT_A_MATRIX)

    def __iter__(self):
        raise InputTypeError(_NOT_A_MATRIX)

    def __getitem__(self, key):
        raise InputTypeError(_NOT_A_MATRIX)


_NOT_A_MATRIX = ("a program form is not a matrix of closed forms: use p.expand() for the closed form, "
                 "p.subs(values) or p.lambdify() for numbers")


# ---------------------------------------------------------------------------
# Building programs by the propagation
# ---------------------------------------------------------------------------

def _shared(assignments, outputs, taken):
    """One pass of common-subexpression elimination over the statements (not an expanded form).

    Products and sums that several statements share (``r_{3,11} c_4`` in a
    rotation entry and in a position) become named ``h_k`` statements placed
    just before their first use; kept only if the count goes down.

    Returns ``(assignments, outputs)``.
    """
    exprs = [e for _, e in assignments] + list(outputs)
    names = (sp.Symbol(f"h_{k}", real=True) for k in range(1, 10**6) if f"h_{k}" not in taken)
    reps, reduced = sp.cse(exprs, symbols=names, order="none")
    if not reps:
        return assignments, outputs
    before = sum(sp.count_ops(e) for e in exprs)
    after = sum(sp.count_ops(e) for _, e in reps) + sum(sp.count_ops(e) for e in reduced)
    if after >= before:
        return assignments, outputs
    n = len(assignments)
    first = {}  # rep symbol -> index of the first statement (or n: an output) that needs it
    for k, e in enumerate(reduced):
        for sym in e.free_symbols:
            first.setdefault(sym, min(k, n))
    for sym, e in reversed(reps):  # a rep is needed where the reps using it are
        at = first.get(sym, n)
        for dep in e.free_symbols:
            first[dep] = min(first.get(dep, n), at)
    slots = {}
    for sym, e in reps:
        slots.setdefault(first.get(sym, n), []).append((sym, e))
    out = []
    for k in range(n):
        out += slots.get(k, [])
        out.append((assignments[k][0], reduced[k]))
    out += slots.get(n, [])
    return _tidy(out, sp.ImmutableMatrix(outputs.rows, outputs.cols, reduced[n:]), {sym for sym, _ in reps})


def _tidy(statements, outputs, temps):
    """Copy propagation after CSE: ``p = h`` gives the name ``p`` to ``h``'s statement; ``h = -x`` is inlined."""
    rename, out, where = {}, [], {}
    for sym, e in statements:
        e = e.xreplace(rename)
        if e in temps and e in where:        # p_2_x = h_1: h_1's statement takes the name p_2_x
            k = where.pop(e)
            out[k] = (sym, out[k][1])
            rename[e] = sym
            where[sym] = k
            continue
        if sym in temps and (e.is_Atom or (e.is_Mul and len(e.args) == 2 and e.args[0] == -1 and e.args[1].is_Atom)):
            rename[sym] = e                  # h_3 = -p_3_y: no statement for a sign
            continue
        where[sym] = len(out)
        out.append((sym, e))

    def final(e):  # statements emitted before a rename still use the old name: rename everywhere
        for _ in range(len(rename) + 1):
            new = e.xreplace(rename)
            if new == e:
                return e
            e = new
        return e

    return [(sym, final(e)) for sym, e in out], outputs.applyfunc(final)


def _live(assignments, outputs) -> tuple:
    """The assignments the outputs need (directly or through others), in order: dead ones dropped."""
    assignments = list(assignments)
    needed = set(outputs.free_symbols)
    keep = []
    for s, e in reversed(assignments):
        if s in needed:
            keep.append((s, e))
            needed |= e.free_symbols
    return tuple(reversed(keep))


def fk_program(chain, frame: int = 0, progress: Callable | None = None) -> Program:
    r"""``{}^{0}_{N}T`` (or described in ``frame``) as a program.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.core.program import fk_program
    >>> from symkin.core.simplification import trig_equal
    >>> arm = robots.puma560()
    >>> trig_equal(fk_program(arm).expand(), arm.transform(arm.n_frames))
    True
    """
    w = _Walk(chain, progress)
    N = len(chain.links)
    R, p = w.rotation(N), w.point(N)
    if frame:
        j = chain.check_index(frame)
        Rj, pj = w.rotation(j), w.point(j)
        R, p = Rj.T * R, Rj.T * (p - pj)
        R = R.applyfunc(sp.expand)
        p = p.applyfunc(sp.expand)
    T = sp.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return Program(w.b.assignments, T, chain.coordinates, "fk", frame, chain.name,
                   parameters=chain.parameters)


def jacobian_program(chain, frame: int = 0, progress: Callable | None = None,
                     max_ops: int | None = None) -> Program:
    r"""The geometric Jacobian ``[V; ω]`` of frame {N}'s origin, described in ``frame``, as a program.

    Column ``i``: ``z_i × ({}^{0}\mathbf{O}_N - o_i)`` over ``z_i`` for a
    rotary joint, ``z_i`` over 0 for a prismatic one (``z_i`` the joint axis
    in {0}, ``o_i`` a point on it). The vector ``ρ_i`` from the axis to the
    tip is built from the tip backwards in the axes of the named rotation
    ``B`` of the joint's group of parallel axes (see :class:`symkin.kinematics.program_propagation._Walk`), where
    the offsets are plain sums of lengths: ``ρ_i = (u_j - u_i) + ρ_j`` from
    the next axis ``j`` in the group, one sparse rotation step between
    groups; the column is ``B (ẑ_B × ρ_i)`` and no offset is rotated into
    {0} -- the customised symbolic model's way (Khalil and Kleinfinger).

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.core.program import jacobian_program
    >>> p = jacobian_program(robots.planar_3r())
    >>> p.assignments[-2:]              # ρ_1 in the base axes, from ρ_2
    ((rho_1_x, c_1*l_1 + rho_2_x), (rho_1_y, l_1*s_1 + rho_2_y))

    Parameters
    ----------
    chain : SerialChain
    frame : int
        The frame of description (0: the base).
    progress : callable, optional
        ``progress(i, n)`` as the links are passed.
    max_ops : int, optional
        Stop with a ``ValueError`` past this many operations.

    References
    ----------
    Ghosal, lecture 19, eqs. 13-18 (the columns are the rates' contributions).
    """
    w, cols = _columns(chain, progress, max_ops)
    cols = coordinate_columns(chain, w, cols)
    J = sp.Matrix(6, len(cols), lambda r, c: cols[c][r]) if cols else sp.zeros(6, 0)
    if frame:
        Rj = w.rotation(chain.check_index(frame)).T
        J = sp.Matrix.vstack((Rj * J[:3, :]).applyfunc(sp.expand), (Rj * J[3:, :]).applyfunc(sp.expand))
    return Program(w.b.assignments, J, chain.coordinates, "jacobian", frame, chain.name,
                   parameters=chain.parameters)


def twist_program(chain, frame: int = 0, progress: Callable | None = None) -> Program:
    r"""The last frame's twist ``[V; ω] = J q̇`` (eqs. 13-18 summed up), described in ``frame``, as a program.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.core.program import twist_program
    >>> from symkin.core.simplification import trig_equal
    >>> arm = robots.planar_3r()
    >>> trig_equal(twist_program(arm).expand(), arm.link_velocities().base()[4].twist)
    True
    """
    J = jacobian_program(chain, frame, progress)
    rates = sp.Matrix([q.rate for q in chain.coordinates])
    return Program(J.assignments, J.outputs * rates, tuple(chain.coordinates) + tuple(rates), "twist", frame,
                   chain.name,
                   parameters=chain.parameters)


def wrench_symbols(chain, F) -> tuple:
    """The wrench's own symbols in ``[f; n]``, in order of appearance: neither coordinates nor chain parameters.

    They are the second argument group of a statics result's ``lambdify``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import robots
    >>> from symkin.core.program import wrench_symbols
    >>> f_y, f_x, n_z = sp.symbols("f_y f_x n_z")
    >>> wrench_symbols(robots.planar_2r(), sp.Matrix([f_y, f_x, sp.Symbol("l_1"), 0, 0, n_z]))
    (f_y, f_x, n_z)
    """
    pnames = {str(k) for k in chain.parameters}
    wrench = []
    for e in F:
        for x in sorted(sp.sympify(e).free_symbols, key=sp.default_sort_key):
            if x not in wrench and x not in chain.coordinates and str(x) not in pnames:
                wrench.append(x)
    return tuple(wrench)


def statics_program(chain, force, moment, frame: int = 0, progress: Callable | None = None) -> Program:
    r"""Joint torques and forces ``τ = [J]^T [f; n]`` for a wrench at the last frame's origin, as a program.

    ``force`` and ``moment`` are 3-vectors described in ``frame``.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import robots
    >>> from symkin.core.program import statics_program
    >>> from symkin.core.simplification import trig_equal
    >>> f, n = sp.Matrix(sp.symbols("f_x f_y f_z")), sp.Matrix(sp.symbols("n_x n_y n_z"))
    >>> arm = robots.scara()
    >>> trig_equal(statics_program(arm, f, n).expand(), arm.joint_forces(f, n, frame=0))
    True
    """
    J = jacobian_program(chain, frame, progress)
    F = sp.Matrix.vstack(sp.Matrix(force), sp.Matrix(moment))
    if F.shape != (6, 1):
        raise InputError(f"force and moment must be 3-vectors, got shapes {sp.Matrix(force).shape} and "
                         f"{sp.Matrix(moment).shape}")
    wrench = wrench_symbols(chain, F)
    return Program(J.assignments, J.outputs.T * F, tuple(chain.coordinates) + wrench, "statics", frame,
                   chain.name, parameters=chain.parameters, arg_groups=(chain.coordinates, wrench))


def velocities_program(chain, progress: Callable | None = None, max_ops: int | None = None) -> Program:
    r"""Every link's velocities in its own frame (eqs. 13-16) as a program: column i is ``[{}^{i}V_i; {}^{i}ω_i]``.

    The lecture's outward propagation, one link at a time, with each
    link's ``ω`` and ``V`` components named (``w_3_x``, ``v_3_x``) and the
    next link's written in terms of them -- the same recursion as
    :meth:`SerialChain.link_velocities`, without expanding or simplifying,
    so it stays linear in the number of axes.

    Parameters
    ----------
    chain : SerialChain
        R, P and fixed joints.
    progress : callable, optional
        ``progress(i, n)`` as the links are passed.
    max_ops : int, optional
        Stop with a ``ValueError`` past this many operations.

    Returns
    -------
    Program
        ``6 × N`` outputs (frames 1 … N), inputs the coordinates and rates.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.core.program import velocities_program
    >>> arm = robots.planar_3r()
    >>> p = velocities_program(arm)
    >>> p.shape, p.kind                  # frames 1-3 and the tool frame {4}
    ((6, 4), 'velocities')
    >>> from symkin.core.simplification import trig_equal
    >>> vel = arm.link_velocities()
    >>> all(trig_equal(p.expand()[:, i - 1], vel[i].twist) for i in range(1, 5))
    True

    References
    ----------
    Ghosal, lecture 19, eqs. 13-16.
    """
    b = _Builder(set().union(*[l.transform().free_symbols for l in chain.links], chain.rates)
                 if chain.links else set())
    trig = {}
    w, v = sp.zeros(3, 1), sp.zeros(3, 1)
    cols = []
    n = len(chain.links)

    def step(R, t, w, v):  # a rigid step: V' = R^T (V + ω × t), ω' = R^T ω
        R, t = R.applyfunc(lambda e: _trig_names(b, _fold(e), trig)), t.applyfunc(_fold)
        if any(e != 0 for e in t):
            v = v + w.cross(t)
        return (R.T * w).applyfunc(sp.expand), (R.T * v).applyfunc(sp.expand)

    for i, link in enumerate(chain.links, start=1):
        if progress is not None:
            progress(i - 1, n)
        w, v = step(link.pre[:3, :3], link.pre[:3, 3], w, v)
        M = link.joint.motion()
        w, v = step(M[:3, :3], M[:3, 3], w, v)
        dw, dv = link.joint.rates()
        w, v = w + dw, v + dv
        w, v = step(link.post[:3, :3], link.post[:3, 3], w, v)
        w = sp.Matrix([b.name(w[k], f"w_{i}_{'xyz'[k]}") for k in range(3)])
        v = sp.Matrix([b.name(v[k], f"v_{i}_{'xyz'[k]}") for k in range(3)])
        cols.append(list(v) + list(w))
        if max_ops is not None and sum(sp.count_ops(e) for _, e in b.assignments) > max_ops:
            raise InputError(f"{chain.name}: the program passes max_ops={max_ops} operations at link {i}")
    if progress is not None:
        progress(n, n)
    V = sp.Matrix(6, n, lambda r, c: cols[c][r]) if cols else sp.zeros(6, 0)
    return Program(b.assignments, V, tuple(chain.coordinates) + tuple(chain.rates), "velocities", None, chain.name,
                   parameters=chain.parameters)
