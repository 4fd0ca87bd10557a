r"""One result protocol: matrix-valued results that *are* SymPy matrices.

Every matrix-valued result of symkin (serial and analytical Jacobians,
closed-loop ``J_x`` / ``J_θ``, link twists, joint forces, …) is an instance
of a subclass of :class:`MatrixResult`, itself a subclass of SymPy's
``ImmutableDenseMatrix``. To SymPy, numpy and every printer it *is* the
plain matrix: ``sympify``, ``sympy.Matrix``, ``np.array``, ``str``,
``sympy.latex``, ``sympy.lambdify``, ``cse``, ``subs``, ``diff``,
arithmetic and ``@`` give exactly what they give on the plain matrix, and
``J == J.matrix`` holds with equal hashes.

The metadata (chain, frame, point, task rows, coordinates, …) lives on the
result itself and nowhere else: every operation returns a plain
``ImmutableMatrix`` (``(2*J).frame`` is an ``AttributeError``, never a
silently stale frame). SymPy builds the results of operations through
``_new``/``_fromrep``/``func``/``type(self)(…)``; all four produce plain
matrices here, so a derived matrix can never pretend to be a Jacobian.

Methods a result adds or redefines, on purpose and documented on each class:
``lambdify(backend=, params=)``, and, for Jacobians, ``det`` (of the task
rows, see :mod:`symkin.kinematics.jacobian`) and ``singularities``. Everything else
is the SymPy Matrix API unchanged.

The result protocol
-------------------
What a caller (``lambdify``, statics, inverse velocity, documents, the
command) may ask of any symkin result, closed form or
:class:`symkin.Program` alike, so that neither is ever a branch in a caller:

``form``
    ``"closed"`` or ``"program"``.
``lambdify_args()``
    The argument groups of its numeric function (a tuple of symbol
    sequences: the joint coordinates; for J̇ also their rates …).
``default_params()``
    The published parameter values it is evaluated with by default (its
    chain's or mechanism's), or ``None``.
``lambdify(backend=, params=)``
    ``symkin.lambdify(lambdify_args(), self, …)`` with those defaults.
``latex_label``
    The lecture's symbol for it (``{}^{0}J``), where it has one.
``make(value, **meta)`` (classmethod)
    How symkin builds a result: the value and its metadata (``_meta``).

Examples
--------
>>> import numpy as np, sympy as sp
>>> from symkin import robots
>>> J = robots.planar_2r().jacobian()
>>> sp.Matrix(J).shape, np.array(J).shape
((6, 2), (6, 2))
>>> J == J.matrix, hash(J) == hash(J.matrix)
(True, True)
>>> type(2 * J).__name__, type(J.T).__name__
('ImmutableDenseMatrix', 'ImmutableDenseMatrix')
>>> J.frame, J.task
(0, ('v_x', 'v_y'))

References
----------
Ghosal, lecture 19, eqs. 13–18 (the quantities these results carry).
"""

from __future__ import annotations

import sympy as sp
from sympy.core.basic import Basic
from sympy.core.containers import Tuple
from sympy.core.numbers import Integer
from ..errors import InputTypeError
from ..lazy import public

__all__ = ["MatrixResult", "ArrayResult", "FrameVector", "AngularQuantity"]

_Plain = sp.ImmutableDenseMatrix


def _rebuild(cls, matrix, meta):
    """What a pickle of symkin 0.1 calls (``symkin.result._rebuild``): kept so that those pickles load."""
    return cls.make(matrix, **meta)


class _Result:
    """What matrix and array results share: pickling with their metadata, ``lambdify``, ``srepr``.

    A subclass keeps its plain SymPy value in ``_plain`` and lists its
    metadata names in ``_meta``.
    """

    _meta: tuple = ()

    def __reduce_ex__(self, protocol):
        # the class's own constructor, so a pickle names symkin.<Class> and nothing else
        return type(self).from_pickle, (self._plain, {k: getattr(self, k) for k in self._meta})

    @classmethod
    def from_pickle(cls, value, meta):
        """What a pickle of a result calls: :meth:`make` with the metadata it kept."""
        return cls.make(value, **meta)

    def __reduce__(self):
        return self.__reduce_ex__(2)

    def lambdify_args(self):
        """The argument groups of :meth:`lambdify` (a tuple of symbol sequences)."""
        raise NotImplementedError(f"{type(self).__name__} does not say its arguments")

    def default_params(self):
        return None

    def lambdify(self, backend: str = "numpy", params=None):
        """A fast broadcasting numeric function of this result.

        The same as ``symkin.lambdify(args, self, backend=backend,
        params=params)`` with ``args`` the result's own argument groups (for
        a Jacobian the joint coordinates; see each class): a batch of shape
        ``S`` gives ``S + self.shape``. ``params`` defaults to the published
        parameter values of the chain or mechanism the result comes from;
        pass ``{}`` to keep every parameter symbolic (``lambdify`` then
        refuses, naming the free ones).

        Examples
        --------
        >>> from symkin import robots
        >>> f = robots.puma560().jacobian().lambdify()
        >>> f([0, 0, 0, 0, 0, 0]).shape
        (6, 6)
        """
        from ..numeric.dispatch import lambdify

        if params is None:
            params = self.default_params()
        return lambdify(list(self.lambdify_args()), self._plain, backend=backend, params=params)

    def _sympyrepr(self, printer) -> str:
        return printer._print(self._plain)  # srepr names the plain class, so eval(srepr(J)) works


class MatrixResult(_Result, _Plain):
    """Base of symkin's matrix-valued results: an ``ImmutableMatrix`` with metadata.

    Subclasses list their metadata names in ``_meta`` and are built with
    :meth:`make`; calling the class like a matrix constructor gives a
    plain ``ImmutableMatrix`` (this is what SymPy's internals do).

    Attributes
    ----------
    matrix : ImmutableMatrix
        The same entries as a plain SymPy matrix (no metadata).

    Examples
    --------
    >>> from symkin.core.results import MatrixResult
    >>> import sympy as sp
    >>> r = MatrixResult.make(sp.Matrix([[1, 2]]))
    >>> r.matrix, type(r.matrix).__name__
    (Matrix([[1, 2]]), 'ImmutableDenseMatrix')
    """

    latex_label = None  # a LaTeX name shown in Jupyter, e.g. "{}^{0}[J]"
    form = "closed"  # closed-form entries (a symkin.core.program.Program says "program")

    # --- construction: SymPy's generic paths give plain matrices -----------
    def __new__(cls, *args, **kwargs):
        return _Plain(*args, **kwargs)

    @classmethod
    def _new(cls, *args, **kwargs):
        return _Plain._new(*args, **kwargs)

    @classmethod
    def _fromrep(cls, rep):
        return _Plain._fromrep(rep)

    @property
    def func(self):
        return _Plain

    @classmethod
    def make(cls, matrix, **meta):
        """Build a result from a matrix (anything ``ImmutableMatrix`` takes) and metadata."""
        unknown = set(meta) - set(cls._meta)
        if unknown:
            raise InputTypeError(f"{cls.__name__} has no metadata {sorted(unknown)}")
        plain = matrix.matrix if isinstance(matrix, MatrixResult) else _Plain(matrix)
        rep = plain._rep
        rows, cols = rep.shape
        obj = Basic.__new__(cls, Integer(rows), Integer(cols), Tuple(*plain._args[2].args, sympify=False))
        obj._rows, obj._cols, obj._rep = rows, cols, rep
        obj._plain = plain
        for name in cls._meta:
            object.__setattr__(obj, name, meta.get(name))
        return obj

    def __hash__(self):
        return hash(self._plain)  # Basic's hash would mix in the class name

    def __getnewargs__(self):
        return self.args

    # --- the plain matrix ----------------------------------------------------
    @property
    def matrix(self) -> sp.ImmutableMatrix:
        """The entries as a plain ``ImmutableMatrix`` (no metadata)."""
        return self._plain

    # --- display -------------------------------------------------------------
    def _lecture_latex(self) -> str:
        """The display without delimiters: ``label = matrix`` in the lecture's notation."""
        from .latex import latex

        body = latex(self.matrix)
        label = self.latex_label() if callable(self.latex_label) else None
        return "%s = %s" % (label, body) if label else body

    def _repr_latex_(self) -> str:
        """Jupyter's display: ``$$label = matrix$$`` (c_{1}, s_{23}, \\dot{\\theta}_{1})."""
        return "$$%s$$" % self._lecture_latex()

    def describe(self) -> str:
        """One line saying what this result is (its metadata, in words)."""
        return f"{type(self).__name__} {self.rows}x{self.cols}"


_PlainArray = sp.ImmutableDenseNDimArray


class ArrayResult(_Result, _PlainArray):
    """Base of symkin's array-valued results (a kinematic Hessian): an ``ImmutableDenseNDimArray`` with metadata.

    The array counterpart of :class:`MatrixResult`: to SymPy and numpy it
    is the plain array (``sympy.Array(H)``, ``np.array(H.tolist())``,
    indexing, ``subs``, ``diff``, arithmetic give the plain array's
    answers and plain arrays), ``H == H.array`` with equal hashes, and the
    metadata lives on the result only.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.results import ArrayResult
    >>> a = ArrayResult.make(sp.Array([[[1, 2]], [[3, 4]]]))
    >>> a.shape, a == a.array, type(2 * a).__name__, type(a[0]).__name__
    ((2, 1, 2), True, 'ImmutableDenseNDimArray', 'ImmutableDenseNDimArray')
    """

    latex_label = None
    form = "closed"

    def __new__(cls, *args, **kwargs):
        return _PlainArray(*args, **kwargs)

    @classmethod
    def _new(cls, *args, **kwargs):
        return _PlainArray._new(*args, **kwargs)

    @property
    def func(self):
        return _PlainArray

    @classmethod
    def make(cls, array, **meta):
        """Build a result from an array (anything ``ImmutableDenseNDimArray`` takes) and metadata."""
        unknown = set(meta) - set(cls._meta)
        if unknown:
            raise InputTypeError(f"{cls.__name__} has no metadata {sorted(unknown)}")
        plain = array.array if isinstance(array, ArrayResult) else _PlainArray(array)
        obj = Basic.__new__(cls, *plain.args)
        obj._shape, obj._array, obj._rank, obj._loop_size = plain._shape, plain._array, plain._rank, plain._loop_size
        obj._plain = plain
        for name in cls._meta:
            object.__setattr__(obj, name, meta.get(name))
        return obj

    def __hash__(self):
        return hash(self._plain)

    def __eq__(self, other):
        return self._plain == (other._plain if isinstance(other, ArrayResult) else other)

    def __ne__(self, other):
        return not self == other

    @property
    def array(self) -> sp.ImmutableDenseNDimArray:
        """The entries as a plain ``ImmutableDenseNDimArray`` (no metadata)."""
        return self._plain


def _chain_args(chain):
    return (chain.coordinates, chain.rates)


class FrameVector(MatrixResult):
    r"""A frame quantity (``{}^jω_i``, ``{}^jV_i``, a twist ``[V; ω]``) of a chain.

    Attributes
    ----------
    quantity : str
        ``"omega"``, ``"V"`` or ``"twist"``.
    frame : int
        The moving frame i.
    described_in : int
        The frame j whose axes the components are in.
    chain : SerialChain
    point : ImmutableMatrix or None
        For a twist of a point other than the origin, its coordinates in {i}.

    ``lambdify()`` takes ``(coordinates, rates)``, and the joint
    accelerations too for ``omega_dot``, ``V_dot`` and ``twist_dot``.

    Examples
    --------
    >>> from symkin import robots
    >>> w = robots.planar_2r().link_velocities()[2].omega
    >>> w.T, w.quantity, w.frame, w.described_in
    (Matrix([[0, 0, theta_1_dot + theta_2_dot]]), 'omega', 2, 2)
    >>> float(w.lambdify()([0, 0], [1.0, 2.0])[2])
    3.0
    """

    _meta = ("quantity", "frame", "described_in", "chain", "point")

    def lambdify_args(self):
        if self.quantity in ("omega_dot", "V_dot", "twist_dot"):  # accelerations: q, q_dot and q_ddot
            return _chain_args(self.chain) + (tuple(q.rate.rate for q in self.chain.coordinates),)
        return _chain_args(self.chain)

    def default_params(self):
        return None if self.chain is None else self.chain.parameters

    def latex_label(self):
        from .latex import quantity

        if self.chain is None:
            return quantity(self.quantity, self.frame, self.described_in or 0)
        label = self.chain.frame_tex_label(self.frame)
        ref = self.chain.frame_tex_label(self.described_in) if self.described_in else 0
        return quantity(self.quantity, label, ref)


#: ``AngularQuantity.quantity`` → (kind of :func:`symkin.core.latex.quantity`, moving frame, reference frame)
_ANGULAR_LABELS = {
    "omega_s": ("omega_s", "i", 0), "omega_b": ("omega_b", "i", 0),
    "Omega_R": ("Omega_R", "i", 0), "Omega_L": ("Omega_L", "i", 0),
    "E_s": ("E_s", None, None), "E_b": ("E_b", None, None),
    "V_s": ("V", "p", 0), "V_b": ("V", "p", "i"),
}


class AngularQuantity(MatrixResult):
    r"""A quantity of a rotating frame {i} relative to {0} (:mod:`symkin.spatial.angular_velocity`).

    What :func:`symkin.omega_space`, :func:`symkin.omega_body`,
    :func:`symkin.Omega_R`, :func:`symkin.Omega_L`,
    :func:`symkin.euler_rate_matrix` and :func:`symkin.point_velocity`
    return: the plain matrix to SymPy and numpy, shown in Jupyter under the
    lecture's name.

    Attributes
    ----------
    quantity : str
        ``"omega_s"`` (``{}^0ω_i^s``), ``"omega_b"`` (``{}^0ω_i^b``),
        ``"Omega_R"`` (``{}^0_i[Ω]_R``), ``"Omega_L"`` (``{}^0_i[Ω]_L``),
        ``"E_s"``/``"E_b"`` (Euler-rate matrices), ``"V_s"`` (``{}^0V_p``)
        or ``"V_b"`` (``{}^iV_p``).
    coordinates : tuple of Coordinate
        The angles (for Euler-rate matrices in the order of the columns).
    sequence : str or None
        The Euler sequence of an Euler-rate matrix.

    ``lambdify()`` takes ``(coordinates, rates)``, or ``(coordinates,)`` for
    an Euler-rate matrix (it holds no rates).

    References
    ----------
    Ghosal, lecture 19, eqs. 3–12.

    Examples
    --------
    >>> import symkin
    >>> q, = symkin.coordinates("q")
    >>> w = symkin.omega_space(symkin.rot_z(q))
    >>> w.T, w.quantity, w.coordinates
    (Matrix([[0, 0, q_dot]]), 'omega_s', (q,))
    >>> w._repr_latex_()
    '$${}^{0}\\omega_{i}^{s} = \\begin{pmatrix}0\\\\0\\\\\\dot{q}\\end{pmatrix}$$'
    """

    _meta = ("quantity", "coordinates", "sequence")

    def lambdify_args(self):
        qs = tuple(self.coordinates or ())
        if self.quantity in ("E_s", "E_b"):
            return (qs,)
        return (qs, tuple(q.rate for q in qs))

    def latex_label(self):
        from .latex import quantity

        kind, i, ref = _ANGULAR_LABELS[self.quantity]
        return quantity(kind, i, ref)

    def describe(self) -> str:
        seq = f" ({self.sequence})" if self.sequence else ""
        names = ", ".join(str(q) for q in self.coordinates or ())
        return f"{self.quantity}{seq} {self.rows}x{self.cols} in {names or 'no coordinates'}"

public(AngularQuantity, FrameVector, MatrixResult, ArrayResult)  # symkin.AngularQuantity …: reprs and pickles name no internal module
