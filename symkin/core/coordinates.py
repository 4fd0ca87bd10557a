"""Time-varying coordinates, their rates, and differentiation in time.

Representation
--------------
A coordinate is a :class:`Coordinate`, a subclass of SymPy's ``Symbol`` that
is real by default and carries a derivative ``order`` (0 for the coordinate
itself, 1 for its rate, 2 for its acceleration). It is a plain symbol as far
as SymPy is concerned -- ``lambdify``, ``cse``, ``subs`` and the printers treat
it like any other symbol -- yet the expression itself says which of its
symbols vary in time: :func:`time_derivative` differentiates by the chain rule
over the ``Coordinate`` atoms it finds, and leaves every other symbol (a link
length, a mass) constant.

Why not a registry or ``Function('q')(t)``? A rate map stored in a module
global would be shared by every notebook cell and every chain, and two
derivations could trip over each other's entries. ``Function('q')(t)`` makes
every expression carry ``t`` and every rate a ``Derivative`` object, which is
slow to simplify and must be replaced by symbols before code generation. With
``Coordinate`` the rate of a coordinate is a pure function of the coordinate
(``dot(q)`` is always the same symbol), so nothing global is ever mutated.

Examples
--------
>>> from symkin import coordinates, dot, time_derivative
>>> from sympy import sin, Symbol, latex
>>> theta, = coordinates("theta")
>>> l = Symbol("l", positive=True)
>>> time_derivative(l * sin(theta))
l*cos(theta)*theta_dot
>>> latex(dot(theta))
'\\\\dot{\\\\theta}'
"""

from __future__ import annotations

from collections.abc import Iterable

import sympy as sp
from sympy.core.cache import cacheit
from sympy.printing.conventions import split_super_sub
from sympy.printing.latex import translate
from sympy.printing.pretty.pretty_symbology import pretty_symbol
from sympy.printing.pretty.stringpict import prettyForm
from ..errors import InputError, InputTypeError
from ..lazy import public

__all__ = [
    "Coordinate",
    "Rate",
    "coordinates",
    "coordinate",
    "dot",
    "time_derivative",
    "coordinates_of",
    "rate_coefficients",
]

_LATEX_ACCENTS = {1: r"\dot{%s}", 2: r"\ddot{%s}", 3: r"\dddot{%s}", 4: r"\ddddot{%s}"}
_PRETTY_MODIFIER = {1: "dot", 2: "ddot"}


def _rate_name(name: str, order: int) -> str:
    if order == 0:
        return name
    if order == 1:
        return f"{name}_dot"
    if order == 2:
        return f"{name}_ddot"
    return f"{name}_d{order}"


class Coordinate(sp.Symbol):
    """A real symbol that stands for a time-varying coordinate, or its rate.

    Parameters
    ----------
    name : str
        Name of the underlying coordinate (``"theta_1"``). Subscripts follow
        SymPy's convention (``theta_1`` prints as ``\\theta_{1}``).
    order : int, optional
        Time-derivative order: 0 for the coordinate, 1 for its rate, ...
    **assumptions
        SymPy assumptions; ``real=True`` unless stated otherwise.

    Notes
    -----
    The SymPy ``name`` of a rate is ``<name>_dot`` (``_ddot`` for order 2), a
    valid Python identifier, so generated code stays readable; its LaTeX is
    ``\\dot{\\theta}_{1}`` as in the lecture.

    Examples
    --------
    >>> from symkin import Coordinate
    >>> q = Coordinate("theta_1")
    >>> q.rate
    theta_1_dot
    >>> q.rate.base is q, q.rate.order
    (True, 1)
    """

    __slots__ = ("base_name", "order")

    def __new__(cls, name: str, order: int = 0, **assumptions):
        if not isinstance(name, str) or not name:
            raise InputTypeError(f"a coordinate name must be a non-empty str, not {name!r}")
        if not isinstance(order, int) or order < 0:
            raise InputError(f"derivative order must be a non-negative int, not {order!r}")
        assumptions.setdefault("real", True)
        cls._sanitize(assumptions, cls)
        if cls is Coordinate and order > 0:
            cls = Rate
        return Coordinate._new_cached(cls, name, order, **assumptions)

    @staticmethod
    @cacheit
    def _new_cached(cls, name, order, **assumptions):
        obj = sp.Symbol.__xnew__(cls, _rate_name(name, order), **assumptions)
        obj.base_name = name
        obj.order = order
        return obj

    def __getnewargs_ex__(self):
        return ((self.base_name, self.order), self._assumptions_orig)

    def _hashable_content(self):
        return (self.base_name, self.order) + self._assumptions0

    @property
    def base(self) -> "Coordinate":
        """The coordinate this is a rate of (itself when ``order == 0``)."""
        if self.order == 0:
            return self
        return Coordinate(self.base_name, 0, **self._assumptions_orig)

    @property
    def rate(self) -> "Coordinate":
        """The time derivative of this coordinate, as a symbol."""
        return Coordinate(self.base_name, self.order + 1, **self._assumptions_orig)

    # -- printing hooks (SymPy's own protocol; no global state) -------------
    def _latex(self, printer):
        name, supers, subs = split_super_sub(self.base_name)
        core = translate(name)
        if self.order:
            accent = _LATEX_ACCENTS.get(self.order)
            if accent is None:
                core = r"%s^{(%d)}" % (core, self.order)
            else:
                core = accent % core
        if subs:
            core += "_{%s}" % " ".join(translate(s) for s in subs)
        if supers:
            core += "^{%s}" % " ".join(translate(s) for s in supers)
        return core

    def _pretty(self, printer):
        name, supers, subs = split_super_sub(self.base_name)
        modifier = _PRETTY_MODIFIER.get(self.order, "")
        text = name + modifier
        if subs:
            text += "_" + "_".join(subs)
        if supers:
            text += "^" + "^".join(supers)
        if self.order > 2:
            return prettyForm(self.name)
        return prettyForm(pretty_symbol(text))

    def _sympyrepr(self, printer):
        extra = "" if self.order == 0 else f", order={self.order}"
        return f"Coordinate({self.base_name!r}{extra})"


class Rate(Coordinate):
    """The time derivative of a :class:`Coordinate` (made by ``dot(q)``).

    A separate class only so that rates sort after lengths and sines in
    products: ``l_1*sin(theta_2)*theta_1_dot`` prints in the lecture's
    order ``l_1 s_2 \\dot{\\theta}_1``.

    Examples
    --------
    >>> from symkin import coordinates, dot
    >>> from sympy import Symbol, sin
    >>> q, = coordinates("q")
    >>> Symbol("l") * sin(q) * dot(q)
    l*sin(q)*q_dot
    """

    __slots__ = ()

    @classmethod
    def class_key(cls):
        return 4, 50, cls.__name__


def coordinates(names: str | Iterable[str], **assumptions) -> tuple[Coordinate, ...]:
    """Create time-varying coordinates, one per name.

    Parameters
    ----------
    names : str or iterable of str
        Names separated by spaces or commas, with SymPy's range syntax
        (``"theta_1:4"`` gives ``theta_1, theta_2, theta_3``).
    **assumptions
        SymPy assumptions; coordinates are ``real`` by default.

    Returns
    -------
    tuple of Coordinate
        Always a tuple, even for a single name.

    Examples
    --------
    >>> from symkin import coordinates
    >>> coordinates("alpha beta gamma")
    (alpha, beta, gamma)
    >>> coordinates("theta_1:4")
    (theta_1, theta_2, theta_3)
    """
    if isinstance(names, str):
        made = sp.symbols(names, cls=Coordinate, seq=True, **assumptions)
    else:
        made = tuple(Coordinate(n, **assumptions) for n in names)
    if not made:
        raise InputError("coordinates() needs at least one name")
    return tuple(made)


def coordinate(name: str, **assumptions) -> Coordinate:
    """Create one time-varying coordinate.

    Examples
    --------
    >>> from symkin import coordinate
    >>> coordinate("d_3")
    d_3
    """
    return Coordinate(name, **assumptions)


def dot(q):
    """The rate symbol of a coordinate (elementwise for sequences and matrices).

    Parameters
    ----------
    q : Coordinate, sequence of Coordinate, or Matrix of Coordinate

    Returns
    -------
    Coordinate or tuple or Matrix
        ``q.rate``: a plain symbol that prints as ``\\dot{q}``.

    Examples
    --------
    >>> from symkin import coordinates, dot
    >>> a, b = coordinates("alpha beta")
    >>> dot(a), dot((a, b)), dot(dot(a))
    (alpha_dot, (alpha_dot, beta_dot), alpha_ddot)
    """
    if isinstance(q, Coordinate):
        return q.rate
    if isinstance(q, sp.MatrixBase):
        return q.applyfunc(dot)
    if isinstance(q, (tuple, list)):
        return type(q)(dot(x) for x in q)
    raise InputTypeError(
        f"dot() takes a Coordinate (made by symkin.coordinates), not {type(q).__name__} "
        f"{q!r}; a plain Symbol is treated as a constant"
    )


def coordinates_of(expr) -> tuple[Coordinate, ...]:
    """The coordinates (of any order) an expression contains, sorted by name.

    Examples
    --------
    >>> from symkin import coordinates, coordinates_of, dot
    >>> from sympy import cos
    >>> a, b = coordinates("a b")
    >>> coordinates_of(cos(a) * dot(b))
    (a, b_dot)
    """
    expr = sp.sympify(expr)
    atoms = expr.atoms(Coordinate)
    return tuple(sorted(atoms, key=lambda c: (c.base_name, c.order)))


def time_derivative(expr):
    """Differentiate with respect to time by the chain rule over coordinates.

    ``d/dt f(q, q̇, p) = Σ ∂f/∂q q̇ + Σ ∂f/∂q̇ q̈``, where the sums run over the
    :class:`Coordinate` atoms of ``expr``; every other symbol is constant.

    Parameters
    ----------
    expr : sympy expression or Matrix

    Returns
    -------
    Same kind as ``expr`` (an ``ImmutableMatrix`` for matrix input).

    Examples
    --------
    >>> from symkin import coordinates, time_derivative
    >>> from sympy import cos, Matrix
    >>> q, = coordinates("q")
    >>> time_derivative(Matrix([cos(q), q**2]))
    Matrix([
    [-sin(q)*q_dot],
    [    2*q*q_dot]])
    """
    if isinstance(expr, sp.MatrixBase):
        return sp.ImmutableMatrix(expr.rows, expr.cols, [time_derivative(e) for e in expr])
    expr = sp.sympify(expr)
    coords = sorted(expr.atoms(Coordinate), key=sp.default_sort_key)
    return sp.Add(*[expr.diff(c) * c.rate for c in coords])


def rate_coefficients(vec, rates):
    """Matrix of the coefficients of each rate in a vector linear in rates (a Jacobian's rows, eqs. 17-18).

    Own-frame velocities come grouped by rates, so ``collect`` reads the
    coefficients without expanding; anything else falls back to expansion.

    Examples
    --------
    >>> t1, t2 = coordinates("theta_1 theta_2")
    >>> rate_coefficients(sp.Matrix([2 * t1.rate + sp.cos(t2) * t2.rate, 0]), (t1.rate, t2.rate))
    Matrix([
    [2, cos(theta_2)],
    [0,            0]])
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
                raise InputError(f"velocity component is not linear in the joint rates: {e}")
            continue
        if d.get(sp.S.One, 0) != 0:
            raise InputError(f"velocity component has a part without joint rates: {d[sp.S.One]}")
        rows.append([d.get(r, sp.S.Zero) for r in rates])
    return sp.Matrix(rows)


public(Coordinate, Rate, coordinate, coordinates, coordinates_of, dot, time_derivative)  # symkin.Coordinate …: reprs and pickles name no internal module
