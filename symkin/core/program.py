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
>>> from symkin.kinematics.program_builders import jacobian_program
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

from collections.abc import Mapping

import sympy as sp

from ..errors import InputError, InputTypeError
from ..lazy import public

__all__ = ["Program"]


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
        from ..numeric.dispatch import lambdify

        if params is None:
            params = self.default_params()
        return lambdify(list(self.lambdify_args()) if args is None else args, self, backend=backend,
                        params=params)

    # -- the result protocol (as symkin.core.results's closed forms have it) -----
    def lambdify_args(self) -> tuple:
        """The argument groups: :attr:`arg_groups`, else the inputs by derivative order (``q``, ``q̇``)."""
        if self.arg_groups is not None:
            return self.arg_groups
        orders = {}
        for s in self.inputs:
            orders.setdefault(getattr(s, "order", 0), []).append(s)
        return tuple(tuple(orders[k]) for k in sorted(orders))

    def default_params(self):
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

public(Program)  # symkin.Program: reprs and pickles name no internal module
