"""Fast numeric functions from symbolic results: CSE, broadcasting, a compiled backend.

``symkin.lambdify(args, expr)`` returns a callable that evaluates a scalar,
vector or matrix expression

* with common subexpressions eliminated (always; on a *flat* list of
  entries, since ``sympy.lambdify(..., cse=True)`` silently skips CSE for
  nested lists);
* on batches, batch first: inputs of common (broadcast) shape ``S`` give an
  output of shape ``S + expr.shape``; constant entries broadcast too (plain
  ``sympy.lambdify`` builds a ragged object array there);
* into a preallocated array with ``out=``.

An argument that is a sequence of k symbols (``chain.coordinates``) takes an
array whose last axis has length k; a scalar symbol takes an array of any
shape. Backends:

``"numpy"``
    SymPy's NumPy printer for batches and its ``math`` printer for a single
    configuration (no array temporaries: the fast path for one call). Where
    ``math`` raises (division by zero, a domain error, an overflow) the
    configuration is evaluated as a batch of one, so one configuration
    gives the same inf/nan (and numpy's warning) as a batch.
``"c"``
    A small CPython extension generated with SymPy's C printer and compiled
    with the system C compiler (``cc``): a tight loop over the batch,
    vectorised sines and cosines (glibc's libmvec) and OpenMP threads for
    large batches. Optional: it needs a C compiler and Python headers at
    run time, nothing else (no numba/LLVM download); compiled modules are
    cached by content hash in an owner-only directory and imported only
    after their SHA-256 is checked (see :mod:`symkin.numeric.c_build`).
    :func:`c_available` says whether it works here; without a compiler, or
    with an unusable cache, it raises one :class:`CompileError`. Inputs
    are read where they lie: one packed C-order ``(..., n)`` array
    directly, anything else (six columns of a batch, ``f(*Q.T)``; reversed
    or sliced rows; Fortran order; scalars broadcast against arrays) as
    one pointer and stride per scalar input, gathered block by block
    inside the kernel, with no packed copy of the batch. One
    configuration given as exact float64 vectors of its argument groups
    (``tau(q, q_dot, q_ddot)``, ``M(q)``) is checked, evaluated and its
    result allocated in C, in one call of the module's ``call(*parts)``;
    anything else takes the general path.
``"c-or-numpy"``
    ``"c"`` where it works, else ``"numpy"``: the function's ``backend``
    says which one it got and ``fallback_reason`` why it fell back.

``out=`` must be a C-contiguous, writable float64 array of the result's
shape that shares no memory with the input.

Examples
--------
>>> import numpy as np, symkin
>>> from symkin import robots
>>> arm = robots.planar_3r(numeric=True)
>>> f = symkin.lambdify([arm.coordinates], arm.jacobian().matrix)
>>> f(np.zeros((4, 3))).shape
(4, 6, 3)
>>> float(np.linalg.det(f([0.1, 0.5, 0.2])[[0, 1, 5]]))  # l1 l2 sin(θ2)
0.383540...
"""

from __future__ import annotations

import functools
from collections.abc import Mapping

import numpy as np
import sympy as sp
from sympy.printing.c import C99CodePrinter

from .c_build import C_BLOCK, C_FLAGS, CompileError, extension_source, load_extension  # noqa: F401 (C_FLAGS)
from ..errors import InputError, InputTypeError, ShapeError
from ..lazy import public

__all__ = ["NumericFunction", "RECIPE_VERSION", "from_recipe", "as_real_array", "build_c", "c_available", "CompileError", "prepare", "prepare_program", "param_map",
           "c_kernel_body", "c_block_body"]


# ---------------------------------------------------------------------------
# Preparing the expression
# ---------------------------------------------------------------------------

def _flatten_args(args):
    """``[q_seq, t]`` -> ([symbols...], [(name, k or None), ...])."""
    if isinstance(args, (sp.Symbol,)) or (isinstance(args, sp.MatrixBase)):
        args = [args]
    if not isinstance(args, (list, tuple)):
        raise InputTypeError(f"args must be a symbol or a sequence of symbols / symbol sequences, got {type(args).__name__}")
    flat, spec = [], []
    for a in args:
        if isinstance(a, sp.Symbol):
            flat.append(a)
            spec.append((str(a), None))
        elif isinstance(a, (list, tuple, sp.MatrixBase)):
            syms = list(a)
            if not syms or not all(isinstance(s, sp.Symbol) for s in syms):
                raise InputTypeError(f"argument {a!r} must be a symbol or a non-empty sequence of symbols")
            flat.extend(syms)
            spec.append((",".join(map(str, syms)), len(syms)))
        else:
            raise InputTypeError(f"argument {a!r} is not a symbol or a sequence of symbols")
    if len(set(flat)) != len(flat):
        dup = [s for s in flat if flat.count(s) > 1][0]
        raise InputError(f"symbol {dup} appears twice in args")
    return flat, spec


def param_map(params, symbols) -> dict:
    """``{symbol: value}`` of ``params`` (keys: symbols or their names) for the ``symbols`` an expression has.

    Raises
    ------
    TypeError
        If ``params`` is not a mapping or a value is not a number or SymPy expression.
    """
    if not params:
        return {}
    if not isinstance(params, Mapping):
        raise InputTypeError("params must be a mapping {symbol or name: value}")
    by_name = {s.name: s for s in symbols}
    rep = {}
    for k, v in params.items():
        key = by_name.get(k) if isinstance(k, str) else k
        if key is None:
            continue
        try:
            rep[key] = sp.sympify(v, strict=True)
        except (sp.SympifyError, TypeError):
            raise InputTypeError(f"parameter {k} = {v!r} is not a number") from None
    return rep


def _substitute(expr, params):
    rep = param_map(params, expr.free_symbols)
    return expr.xreplace(rep) if rep else expr


def prepare(args, expr, params):
    """``(flat symbols, argument spec, entries, shape)``: what every backend and exporter prints.

    The arguments flattened (with how to split the inputs again), the
    expression's entries with ``params`` substituted, and its shape. Shared
    by :func:`lambdify` and :mod:`symkin.core.code_export`, so a function and its
    exported code always agree.
    """
    flat, spec = _flatten_args(args)
    if isinstance(expr, sp.NDimArray):  # a kinematic Hessian (n, 6, n): entries in C order
        shape = tuple(int(k) for k in expr.shape)
        expr = sp.ImmutableMatrix(len(expr), 1, list(sp.flatten(expr.tolist())))
        expr = _substitute(expr, params)
        free = expr.free_symbols - set(flat)
        if free:
            names = ", ".join(sorted(map(str, free)))
            raise InputError(f"free symbols left after params: {names}; add them to args or give values in params")
        return flat, spec, list(expr), shape
    if isinstance(expr, sp.MatrixBase):
        expr = sp.ImmutableMatrix(expr)
        shape = (expr.rows,) if expr.cols == 1 and expr.rows > 1 else expr.shape  # a column vector gives (..., n)
    elif isinstance(expr, (list, tuple)):
        expr = sp.ImmutableMatrix(expr)
        shape = (len(expr),) if expr.cols == 1 else expr.shape
    else:
        expr = sp.sympify(expr)
        shape = ()
    expr = _substitute(expr, params)
    free = expr.free_symbols - set(flat)
    if free:
        names = ", ".join(sorted(map(str, free)))
        raise InputError(f"free symbols left after params: {names}; add them to args or give values in params")
    entries = list(expr) if isinstance(expr, sp.MatrixBase) else [expr]
    return flat, spec, entries, shape


# ---------------------------------------------------------------------------
# The callable
# ---------------------------------------------------------------------------

_F64 = np.dtype(np.float64)


class NumericFunction:
    """A compiled numeric function ``f(*args, out=None)``.

    Attributes
    ----------
    shape : tuple
        Shape of one result.
    n_inputs : int
        Number of scalar inputs per configuration.
    backend : str
        ``"numpy"`` or ``"c"``: the backend in use.
    fallback_reason : str or None
        Why ``backend="c-or-numpy"`` fell back to numpy (the
        :class:`CompileError` message); None otherwise.
    ops : int
        Arithmetic operations of the generated code (after CSE).
    source : str
        The generated code (Python for numpy, C for c).
    recipe : tuple
        What rebuilds it (symbols, argument spec, entries, shape, backend,
        statements): a pickle holds this and :data:`RECIPE_VERSION`.
    """

    def __init__(self, flat, spec, entries, shape, backend, program=None):
        self.recipe = (tuple(flat), tuple(spec), tuple(entries), tuple(shape), backend,
                        None if program is None else (tuple(program[0]), tuple(program[1])))
        self.symbols = tuple(flat)
        self.spec = tuple(spec)
        self.shape = tuple(shape)
        self.n_inputs = len(flat)
        self._one_seq = len(spec) == 1 and spec[0][1] is not None
        self._vec_lengths = tuple(k for _, k in spec) if len(spec) > 1 and all(k for _, k in spec) else None
        self._last = (len(flat),)
        self.n_outputs = len(entries)
        self.entries = tuple(entries)
        # a program form is its own CSE: its named intermediates become the statements as they are
        reps, reduced = sp.cse(entries) if program is None else (list(program[0]), list(program[1]))
        self.cse = (reps, reduced)
        self.ops = int(sum(sp.count_ops(r) for _, r in reps) + sum(sp.count_ops(e) for e in reduced))
        dummies = [sp.Dummy(f"x{i}") for i in range(len(flat))]
        self._dummies = dummies
        self.fallback_reason = None
        if backend == "c-or-numpy":
            try:
                self._module, self.source = build_c(self)
                backend = "c"
            except CompileError as exc:
                self.fallback_reason = str(exc)
                backend = "numpy"
        elif backend == "c":
            self._module, self.source = build_c(self)
        self.backend = backend
        #: the module's ``call(*parts)``: one configuration given as its vector argument groups, straight to the
        #: kernel, the result allocated in C; None for numpy, a scalar argument or without numpy's headers
        self._fast = getattr(self._module, "call", None) if backend == "c" else None
        if backend == "numpy":
            sub = dict(zip(flat, dummies))
            statements = ([(v, e.xreplace(sub)) for v, e in reps], [e.xreplace(sub) for e in reduced])
            self._math = sp.lambdify([dummies], statements[1], modules="math", cse=lambda _: statements)
            self._batch = sp.lambdify(dummies, statements[1], modules="numpy", cse=lambda _: statements)
            self._const = [i for i, e in enumerate(entries) if not e.free_symbols]
            self.source = _python_source(self)
        elif backend == "c":
            self._kernel = self._module.eval
        else:
            raise InputError(f"unknown backend {backend!r}; expected 'numpy', 'c' or 'c-or-numpy'")

    # -- argument handling ---------------------------------------------------
    def _pieces(self, values):
        """The arguments as float64 arrays with a last axis of inputs, and their broadcast batch shape."""
        if len(values) != len(self.spec):
            names = ", ".join(n for n, _ in self.spec)
            raise InputTypeError(f"expected {len(self.spec)} argument(s) ({names}), got {len(values)}")
        if len(values) == 1 and self.spec[0][1] is not None:
            x = as_real_array(values[0], self.spec[0][0])
            if x.shape[-1:] != (self.spec[0][1],):
                raise ShapeError(
                    f"argument {self.spec[0][0]!r} needs a last axis of length {self.spec[0][1]}, got shape {x.shape}")
            return [x], x.shape[:-1]
        pieces = []
        for (name, k), v in zip(self.spec, values):
            a = as_real_array(v, name)
            if k is None:
                a = a[..., None]
            elif a.shape[-1:] != (k,):
                raise ShapeError(f"argument {name!r} needs a last axis of length {k}, got shape {a.shape}")
            pieces.append(a)
        try:
            S = np.broadcast_shapes(*[p.shape[:-1] for p in pieces])
        except ValueError:
            shapes = ", ".join(f"{n}: {p.shape[:-1]}" for (n, _), p in zip(self.spec, pieces))
            raise ShapeError(f"argument shapes do not broadcast ({shapes})") from None
        return pieces, S

    def _pack(self, values):
        if not self.spec:  # a function of no arguments: one configuration of nothing
            if values:
                self._pieces(values)  # raises: too many arguments
            return np.empty((0,), _F64)
        pieces, S = self._pieces(values)
        if len(pieces) == 1 and pieces[0].shape[:-1] == S:
            return pieces[0]
        return np.concatenate([np.broadcast_to(p, S + p.shape[-1:]) for p in pieces], axis=-1)

    def _strided(self, values, out):
        """The C backend on a batch as it lies in memory: one strided 1-D column per scalar input, no packing copy.

        Columns of a C- or Fortran-order array, a reversed or sliced one, or
        a scalar broadcast against arrays (a step of 0) are read in place by
        the kernel (``eval_cols``); only a column that cannot be seen as one
        strided axis (a broadcast over several non-mergeable axes) or is
        misaligned is copied, that column alone.
        """
        pieces, S = self._pieces(values)
        if out is not None:
            want = S + self.shape
            if isinstance(out, np.ndarray) and out.dtype == np.float64 and out.shape == want:
                for p in pieces:
                    self._check_out(out, S, p)
            else:
                self._check_out(out, S, pieces[0])  # raises
        else:
            out = np.empty(S + self.shape)
        n = out.size // self.n_outputs
        if n == 0:
            return out
        cols = []
        for p in pieces:
            for j in range(p.shape[-1]):
                c = p[..., j]
                if c.shape != S:
                    c = np.broadcast_to(c, S)
                if c.ndim != 1:
                    c = _one_axis(c, n)
                if not c.flags.aligned:
                    c = np.require(c, _F64, "A")
                cols.append(c)
        self._module.eval_cols(out, n, *cols)
        return out

    def _check_out(self, out, S, x):
        want = S + self.shape
        if not isinstance(out, np.ndarray) or out.dtype != np.float64 or out.shape != want:
            got = f"{out.dtype} array of shape {out.shape}" if isinstance(out, np.ndarray) else type(out).__name__
            raise ShapeError(f"out must be a float64 array of shape {want}, got {got}")
        if not (out.flags.c_contiguous and out.flags.aligned):
            raise ShapeError("out must be C-contiguous")
        if not out.flags.writeable:
            raise ShapeError("out must be writable")
        # the array the kernel reads, whatever came in (an ndarray subclass, a memoryview, an np.memmap
        # are read in place, not copied): results must not overwrite inputs still to be read
        if np.may_share_memory(out, x) and np.shares_memory(out, x):
            raise ShapeError("out must not share memory with the input (results would overwrite inputs "
                             "still to be read); pass a separate array")
        return out

    def _single(self, x):
        """One configuration (a float64 vector): plain floats, as a batch of one where ``math`` raises."""
        try:
            return np.fromiter(self._math(x.tolist()), _F64, self.n_outputs)
        except (ArithmeticError, ValueError, TypeError):  # 1/0, sqrt(-1), exp(1000), a complex power
            return self._numpy(x[None], np.empty((1, self.n_outputs)))[0]

    def _numpy(self, x, out):
        flat = out.reshape(x.shape[:-1] + (self.n_outputs,))  # a view: out is C-contiguous
        for k, c in enumerate(self._batch(*np.moveaxis(x, -1, 0))):
            flat[..., k] = c  # constants (0, 1) broadcast here
        return out

    def __call__(self, *values, out=None):
        if out is None and self._fast is not None:
            # one configuration as its argument groups (q, q_dot, …), each an exact float64 vector of its
            # length: checked, evaluated and allocated in C, the leanest call a controller makes. Anything
            # else comes back as NotImplemented and takes the general path below (conversions, batches,
            # broadcasting and its clear errors).
            res = self._fast(*values)
            if res is not NotImplemented:
                return res
        x = values[0] if len(values) == 1 else None
        one = self._one_seq
        if (x is None and self._vec_lengths is not None and len(values) == len(self._vec_lengths)
                and (self.backend != "c" or getattr(values[0], "ndim", 0) == 1)):
            # several vector arguments (q, q_dot) as float64 arrays of one batch shape: one concatenation
            for v, k in zip(values, self._vec_lengths):
                if not (v.__class__ is np.ndarray and v.dtype is _F64 and v.shape[-1:] == (k,)
                        and v.shape[:-1] == values[0].shape[:-1]):
                    break
            else:
                x, one = np.concatenate(values, axis=-1), True
        if x.__class__ is np.ndarray and x.shape == self._last and x.dtype is _F64 and one:
            # leanest path: one configuration as a float64 vector
            if self.backend == "c":
                if out is None:
                    out = np.empty(self.shape)
                elif not (out.__class__ is np.ndarray and out.shape == self.shape and out.dtype is _F64
                          and out.flags.c_contiguous and out.flags.behaved) or np.may_share_memory(out, x):
                    self._check_out(out, (), x)  # raises, unless only the quick overlap test was unsure
                if not (x.flags.c_contiguous and x.flags.aligned):
                    x = np.require(x, _F64, "CA")  # e.g. a column Q[:, i] of a (6, N) batch
                self._kernel(x, out)
                return out
            if out is None:
                return self._single(x).reshape(self.shape)
        if (x.__class__ is np.ndarray and x.dtype == np.float64 and one
                and x.shape[-1:] == self._last and x.flags.c_contiguous):
            S = x.shape[:-1]  # fast path: one float64 array, already packed
        elif self.backend == "c" and self.n_inputs and self.n_outputs and not (
                one and x is not None and np.ndim(x) <= 1):  # a batch (or a mix) as it lies: strided columns
            return self._strided(values, out)
        else:
            x = self._pack(values)
            S = x.shape[:-1]
        if out is not None:
            self._check_out(out, S, x)
        if self.backend == "c":
            x = np.require(x, _F64, "CA")
            if out is None:
                out = np.empty(S + self.shape)
            self._kernel(x, out)
            return out
        if not S:  # one configuration: plain floats, no array temporaries
            res = self._single(x).reshape(self.shape)
            if out is None:
                return res
            out[...] = res
            return out
        return self._numpy(x, np.empty(S + self.shape) if out is None else out)

    def __reduce__(self):
        # pickled as its recipe (symbols, statements): a Dask worker rebuilds it, the C backend from the
        # verified on-disk cache where it shares the machine's file system, compiling once otherwise
        return (from_recipe, (RECIPE_VERSION, self.recipe))

    def __repr__(self):
        ins = ", ".join(n for n, _ in self.spec)
        return f"<NumericFunction ({ins}) -> {self.shape}, backend={self.backend}, {self.ops} ops>"


def _one_axis(c, n):
    """``c`` (``n`` values over several axes) as a 1-D view with one stride where its axes merge, else a 1-D copy."""
    try:
        return np.reshape(c, (n,), copy=False)
    except ValueError:
        return np.ascontiguousarray(c).reshape(n)
    except TypeError:  # numpy < 2.1 has no copy=: setting the shape of a view never copies
        v = c.view()
        try:
            v.shape = (n,)
        except AttributeError:
            return np.ascontiguousarray(c).reshape(n)
        return v


#: The layout of :attr:`NumericFunction.recipe` (what a pickle holds); a pickle of another layout is refused.
RECIPE_VERSION = 1


def from_recipe(version, recipe) -> "NumericFunction":
    """The :class:`NumericFunction` a pickle holds: its recipe, checked against :data:`RECIPE_VERSION`.

    Examples
    --------
    >>> import pickle, sympy as sp
    >>> x = sp.Symbol("x")
    >>> f = NumericFunction(*prepare([x], sp.cos(x), None), "numpy")
    >>> float(pickle.loads(pickle.dumps(f))(0.0))
    1.0
    >>> from_recipe(0, f.recipe)
    Traceback (most recent call last):
    ...
    symkin.InputError: this numeric function was pickled with recipe version 0; this symkin reads version 1: lambdify the result again
    """
    if version != RECIPE_VERSION:
        raise InputError(f"this numeric function was pickled with recipe version {version}; this symkin reads "
                         f"version {RECIPE_VERSION}: lambdify the result again")
    return NumericFunction(*recipe)


def as_real_array(v, name):
    """``v`` as a float64 array, or an error naming the argument (non-numeric data, complex numbers)."""
    try:
        a = np.asarray(v)
    except Exception as exc:  # noqa: BLE001 - report what numpy said
        raise InputTypeError(f"argument {name!r} could not be read as an array: {exc}") from None
    if a.dtype.kind not in "biuf":
        raise InputTypeError(f"argument {name!r} must be real numbers, got dtype {a.dtype}")
    return a.astype(np.float64, copy=False)


def prepare_program(args, program, params):
    """:func:`prepare` for a :class:`symkin.core.program.Program`: also its statements, parameters substituted."""
    flat, spec = _flatten_args(args)
    out = program.outputs
    shape = (out.rows,) if out.cols == 1 and out.rows > 1 else out.shape
    shape = getattr(program, "array_shape", None) or shape  # a Hessian's (n, 6, n), its rows stacked
    reps, entries = program.cse()
    rep = param_map(params, program.free_symbols)
    if rep:
        reps = [(s, e.xreplace(rep)) for s, e in reps]
        entries = [e.xreplace(rep) for e in entries]
    free = program.free_symbols - set(flat) - set(rep)
    if free:
        names = ", ".join(sorted(map(str, free)))
        raise InputError(f"free symbols left after params: {names}; add them to args or give values in params")
    return flat, spec, entries, shape, reps


# ---------------------------------------------------------------------------
# Code
# ---------------------------------------------------------------------------

def _python_source(fn) -> str:
    from sympy.printing.pycode import pycode

    reps, reduced = fn.cse
    sub = dict(zip(fn.symbols, fn._dummies))
    lines = [f"def f({', '.join(str(d) for d in fn._dummies)}):"]
    for s, e in reps:
        lines.append(f"    {s} = {pycode(e.xreplace(sub))}")
    lines.append(f"    return [{', '.join(pycode(e.xreplace(sub)) for e in reduced)}]")
    return "\n".join(lines)


class _KernelPrinter(C99CodePrinter):
    """C99 printer for kernels: inputs and outputs as array elements."""


def c_kernel_body(symbols, entries, in_name="in", out_name="out", indent="    ", cse=None):
    """C statements computing ``out[k]`` from ``in[i]`` with CSE (SymPy's C printer).

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.numeric import c_kernel_body
    >>> x = sp.Symbol("x")
    >>> print(c_kernel_body([x], [sp.sin(x)**2, 2*sp.sin(x)]))
        const double x0 = sin(in[0]);
        out[0] = pow(x0, 2);
        out[1] = 2*x0;
    """
    ins = [sp.Symbol(f"{in_name}[{i}]") for i in range(len(symbols))]
    sub = dict(zip(symbols, ins))
    reps, reduced = _statements(entries, sub, cse)
    p = _KernelPrinter()
    lines = []
    for s, e in reps:
        lines.append(f"{indent}const double {s} = {p.doprint(e)};")
    for k, e in enumerate(reduced):
        lines.append(f"{indent}{out_name}[{k}] = {p.doprint(sp.Float(e) if e.is_number else e)};")
    return "\n".join(lines)


def _statements(entries, sub, cse):
    """``sympy.cse`` of the entries, or the given ``(statements, outputs)``, with ``sub`` put in."""
    if cse is None:
        return sp.cse([sp.sympify(e).xreplace(sub) for e in entries])
    return [(v, e.xreplace(sub)) for v, e in cse[0]], [sp.sympify(e).xreplace(sub) for e in cse[1]]


def c_block_body(symbols, entries, block: int, n_in: int, n_out: int, indent="    ", cse=None):
    """C statements for a block of ``block`` configurations, one loop per statement.

    Each CSE statement becomes ``for (j...) x0[j] = ...;`` over the block, a
    loop GCC vectorises (with glibc's vector sin/cos); inputs are read as
    ``in[j*n_in + i]`` and outputs written as ``out[j*n_out + k]``.
    """
    ins = [sp.Symbol(f"in[j*{n_in} + {i}]") for i in range(len(symbols))]
    sub = dict(zip(symbols, ins))
    reps, reduced = _statements(entries, sub, cse)
    vec = {s: sp.Symbol(f"{s}[j]") for s, _ in reps}
    p = _KernelPrinter()
    lines = []
    for s, _ in reps:
        lines.append(f"{indent}double {s}[{block}];")
    loop = f"{indent}for (int j = 0; j < {block}; j++) "
    for s, e in reps:
        lines.append(f"{loop}{s}[j] = {p.doprint(e.xreplace(vec))};")
    for k, e in enumerate(reduced):
        e = sp.Float(e) if e.is_number else e.xreplace(vec)
        lines.append(f"{loop}out[j*{n_out} + {k}] = {p.doprint(e)};")
    return "\n".join(lines)


def build_c(fn, xla_ffi=None, include_dirs=()):
    """The C extension of ``fn`` (a :class:`NumericFunction`) and its source: built, or loaded from the cache.

    Where every argument is a sequence of symbols the module also has the
    fast one-call entry ``call(*parts)`` (see
    :func:`symkin.numeric.c_build.extension_source`).

    Parameters
    ----------
    fn : NumericFunction
        Its symbols, entries, statements, argument spec and shape.
    xla_ffi : str, optional
        jaxlib's version: also export the kernel as an XLA FFI handler.
    include_dirs : sequence of str, optional
        Further header directories (the XLA FFI headers).

    Returns
    -------
    (module, source)
        The loaded extension module and its C source.

    Raises
    ------
    CompileError
        No compiler, a failed compilation or an unusable cache.
    """
    body = c_kernel_body(fn.symbols, fn.entries, cse=fn.cse)
    block_body = c_block_body(fn.symbols, fn.entries, C_BLOCK, fn.n_inputs, fn.n_outputs, cse=fn.cse)
    groups = tuple(k for _, k in fn.spec) if fn.spec and all(k is not None for _, k in fn.spec) else None
    modname, source = extension_source(fn.n_inputs, fn.n_outputs, body, block_body, xla_ffi=xla_ffi,
                                       groups=groups, shape=fn.shape)
    return load_extension(modname, source, include_dirs=include_dirs), source


@functools.lru_cache(maxsize=None)
def c_available() -> bool:
    """Whether the C backend can compile and load here (cached).

    Examples
    --------
    >>> from symkin.numeric import c_available
    >>> isinstance(c_available(), bool)
    True
    """
    try:
        x = sp.Symbol("x")
        f = NumericFunction(*prepare([x], sp.cos(x), None), "c")
        return bool(abs(f(0.0) - 1.0) < 1e-15)
    except (CompileError, OSError, ImportError):
        return False

public(NumericFunction)  # symkin.NumericFunction: reprs and pickles name no internal module
