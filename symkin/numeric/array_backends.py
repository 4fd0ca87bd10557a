r"""Numeric functions for JAX, PyTorch and CasADi, from the same CSE as the numpy and C backends.

``symkin.lambdify(args, expr, backend=...)`` (and ``result.lambdify(backend=...)``)
with

* ``"jax"``: a pure function of ``jax.numpy`` arrays, jit-able, vmap-able
  and differentiable; batch-first like numpy (inputs of broadcast shape
  ``S`` give ``S + shape``). Computation happens in the inputs' precision:
  float64 needs JAX's x64 mode on, ``jax.config.update("jax_enable_x64",
  True)`` before the first array is made (JAX's default is float32).
* ``"torch"``: a function of ``torch`` tensors, batch-first, autograd
  through it; the result's dtype and device follow the inputs (no host
  round trips); fine inside an ``nn.Module``'s ``forward``.

  For both, float64 on the CPU runs the C backend's kernel (JAX: an XLA FFI
  custom call; PyTorch: reading the tensor's memory, when no gradient is
  needed) and everything else -- derivatives, float32, GPUs -- the
  element-wise program :attr:`ArrayFunction.pure` (see there for why).
* ``"casadi"``: a ``casadi.Function`` over SX symbols named after the
  coordinates (one input per argument group, ``q`` and ``q_dot`` for a
  chain's coordinates and rates), with the CSE's shared intermediates shared
  in the expression graph, for optimal control (``casadi.Opti``) or
  CasADi's own C code generation; :class:`CasadiCall` calls one from
  Python through CasADi's buffers, without its per-call conversions.

Each is an optional extra -- ``pip install 'symkin[jax]'``, ``[torch]``,
``[casadi]`` -- imported only when asked for; a missing one raises an
``ImportError`` naming the extra. The statements are those of the numpy
backend's CSE (a program form's named intermediates as they are).

Examples
--------
>>> from symkin import robots
>>> J = robots.planar_2r(numeric=True).jacobian(task="position")
>>> f = J.lambdify(backend="casadi")          # needs the casadi extra
>>> f
Function(f:(q[2])->(out[3x2]) SXFunction)
>>> f([0.0, 0.5]).full().round(4).tolist()
[[-0.4794, -0.4794], [1.8776, 0.8776], [0.0, 0.0]]

References
----------
Ghosal, lecture 19 (the quantities these functions compute).
"""

from __future__ import annotations

import importlib
import math
import threading

import numpy as np
import sympy as sp
from sympy.printing.pycode import pycode
from ..errors import InputError, InputTypeError

__all__ = ["ArrayFunction", "array_function", "casadi_function", "CasadiCall", "BACKENDS", "require"]

#: backend -> (module to import, the extra that installs it)
BACKENDS = {"jax": ("jax", "jax"), "torch": ("torch", "torch"), "casadi": ("casadi", "casadi"),
            "dask": ("dask.array", "dask")}


def require(backend: str):
    """Import the module a backend needs, or raise an ``ImportError`` naming the extra to install."""
    module, extra = BACKENDS[backend]
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        raise ImportError(f"backend={backend!r} needs the {module.split('.')[0]} package, which is not installed "
                          f"({exc}); install it with: pip install 'symkin[{extra}]'") from None


# ---------------------------------------------------------------------------
# JAX and PyTorch: generated Python over the array module
# ---------------------------------------------------------------------------

_FUNCS = ("sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "log", "sqrt")


def _namespace(backend):
    if backend == "jax":
        require("jax")
        import jax.numpy as xp

        ns = {name: getattr(xp, {"asin": "arcsin", "acos": "arccos", "atan": "arctan",
                                 "atan2": "arctan2"}.get(name, name)) for name in _FUNCS}
        ns.update(_stack=lambda xs: xp.stack(xs, axis=-1), _asarray=xp.asarray,
                  _broadcast=lambda ps: xp.broadcast_arrays(*ps), _cat=lambda ps: xp.concatenate(ps, axis=-1),
                  _copysign=xp.copysign, _zeros_like=xp.zeros_like)
        return ns
    torch = require("torch")
    ns = {name: getattr(torch, name) for name in _FUNCS if name not in ("asin", "acos", "atan")}
    ns.update(asin=torch.asin, acos=torch.acos, atan=torch.atan, _stack=lambda xs: torch.stack(xs, dim=-1),
              _stack0=lambda xs: torch.stack(xs, dim=0),
              _asarray=torch.as_tensor, _broadcast=lambda ps: torch.broadcast_tensors(*ps),
              _cat=lambda ps: torch.cat(ps, dim=-1), _copysign=torch.copysign, _zeros_like=torch.zeros_like)
    return ns


def _source(fn, backend) -> str:
    """``def f(x)`` over the array module: columns of ``x`` in, ``S + shape`` out.

    For PyTorch the inputs are made contiguous columns first and the
    outputs stacked along a leading axis then moved last: eager element-wise
    kernels on strided columns are several times slower (456 against 131
    ns a configuration for the UR5 Jacobian). For JAX the layout made no measurable difference.
    """
    reps, reduced = fn.cse
    sub = {s: sp.Symbol(f"_x{i}") for i, s in enumerate(fn.symbols)}
    lines = ["def f(x):"]
    # _z carries the batch shape to constant entries (zeros, not x * 0, so that a NaN input leaves them as
    # the numpy and C backends do)
    if backend == "torch":
        lines += ["    _c = x.movedim(-1, 0).contiguous()", "    _z = _zeros_like(_c[0])"]
        lines += [f"    _x{i} = _c[{i}]" for i in range(len(fn.symbols))]
    else:
        lines += ["    _z = _zeros_like(x[..., 0])"]
        lines += [f"    _x{i} = x[..., {i}]" for i in range(len(fn.symbols))]
    for s, e in reps:
        lines.append(f"    {s} = {_code(e.xreplace(sub))}")
    outs = []
    for e in reduced:
        e = e.xreplace(sub)
        # a constant entry (0, 1, l_1 with its value put in) still has the batch shape
        outs.append(f"_z + {_code(e)}" if not e.free_symbols else _code(e))
    if backend == "torch":
        lines.append(f"    return _stack0([{', '.join(outs)}]).movedim(0, -1).reshape(x.shape[:-1] + "
                     f"{tuple(fn.shape)!r})")
    else:
        lines.append(f"    return _stack([{', '.join(outs)}]).reshape(x.shape[:-1] + {tuple(fn.shape)!r})")
    return "\n".join(lines)


def _code(e) -> str:
    text = pycode(e, fully_qualified_modules=False)
    return text.replace("copysign(", "_copysign(")


class ArrayFunction:
    """A JAX or PyTorch function ``f(*args)`` of one of symkin's results (see :mod:`symkin.numeric.array_backends`).

    Attributes
    ----------
    backend : str
        ``"jax"`` or ``"torch"``.
    shape : tuple
        The shape of one result.
    ops : int
        Operations of the statements (the same CSE as the numpy backend).
    source : str
        The generated Python.
    pure : callable
        The statements as element-wise array operations only (``f`` on the
        packed input ``(..., n)``): what runs on GPUs, under autodiff, and
        where :attr:`kernel` is ``"array"``.
    kernel : str
        ``"c"``: float64 inputs on the CPU run symkin's compiled C kernel
        (the C backend's; for JAX through XLA's foreign function interface,
        as jaxlib calls LAPACK; for PyTorch reading the tensor's memory,
        copied only when not contiguous, into a new tensor); everything
        else runs :attr:`pure`. ``"array"``: always :attr:`pure` (no C
        compiler, a JAX or PyTorch too old for it, or ``kernel="array"``
        asked for; see :meth:`without_kernel`).
    kernel_reason : str or None
        Why :attr:`kernel` is ``"array"``.

    Notes
    -----
    Why a C kernel: XLA's CPU code for a straight-line program gives every
    output its own loop, recomputing the sines and cosines each needs, and
    eager PyTorch makes one pass over memory per operation, so both ran
    6-35x slower than the C backend on CPU batches. Derivatives never go
    through the kernel: JAX differentiates :attr:`pure` (a ``custom_jvp``
    whose tangent is :attr:`pure`'s), and a PyTorch tensor that needs a
    gradient, carries a forward-mode tangent, or is being traced
    (``torch.jit.trace``, ``torch.compile``, ``torch.func``) takes
    :attr:`pure`, so autodiff of any order is exact.

    ``jax.export`` refuses the kernel's custom call, and a batch-sharded
    input reaches it gathered (the result comes back replicated): use
    :meth:`without_kernel` for both.
    """

    def __init__(self, fn, backend, kernel: str = "auto"):
        if kernel not in ("auto", "c", "array"):
            raise InputError(f"unknown kernel {kernel!r}; expected 'auto', 'c' or 'array'")
        self.backend = backend
        self.shape = fn.shape
        self.spec = fn.spec
        self.ops = fn.ops
        self.source = _source(fn, backend)
        ns = _namespace(backend)
        ns["pi"] = math.pi
        exec(compile(self.source, f"<symkin {backend} function>", "exec"), ns)  # noqa: S102 -- generated above
        self.pure = ns["f"]
        self._ns = ns
        self._fn = fn
        self._f, self.kernel, self.kernel_reason = self.pure, "array", "kernel='array' was asked for"
        if kernel != "array":
            from .c_build import CompileError

            try:
                self._f = (_jax_with_c if backend == "jax" else _torch_with_c)(fn, self.pure)
                self.kernel, self.kernel_reason = "c", None
            except CompileError as exc:
                if kernel == "c":
                    raise
                self.kernel_reason = str(exc)
            except (AttributeError, ImportError) as exc:   # a JAX or PyTorch without the APIs the kernel needs
                if kernel == "c":
                    raise
                self.kernel_reason = f"this {backend} lacks what the C kernel needs ({exc})"

    def without_kernel(self) -> "ArrayFunction":
        """The same function with :attr:`kernel` ``"array"``: only element-wise array operations.

        What ``jax.export`` needs (it refuses custom calls without a
        compatibility guarantee, such as the kernel's) and what keeps a
        batch-sharded input sharded (XLA gathers the kernel's input onto
        every device).
        """
        return ArrayFunction(self._fn, self.backend, kernel="array")

    def __call__(self, *values):
        if len(values) != len(self.spec):
            names = ", ".join(n for n, _ in self.spec)
            raise InputTypeError(f"expected {len(self.spec)} argument(s) ({names}), got {len(values)}")
        ns = self._ns
        pieces = []
        for (name, k), v in zip(self.spec, values):
            a = ns["_asarray"](v)
            if k is None:
                a = a[..., None]
            elif tuple(a.shape[-1:]) != (k,):
                raise InputError(f"argument {name!r} needs a last axis of length {k}, got shape {tuple(a.shape)}")
            pieces.append(a)
        if len(pieces) > 1:
            dtype = _common_dtype(self.backend, pieces)
            batch = [p[..., :1] for p in pieces]
            shapes = [tuple(b.shape[:-1]) for b in ns["_broadcast"](batch)]
            pieces = [_expand(self.backend, p.astype(dtype) if self.backend == "jax" else p.to(dtype),
                              shapes[0]) for p in pieces]
            x = ns["_cat"](pieces)
        else:
            x = pieces[0]
        return self._f(x)

    def __repr__(self):
        ins = ", ".join(n for n, _ in self.spec)
        return f"<ArrayFunction ({ins}) -> {self.shape}, backend={self.backend}, {self.ops} ops>"


def _common_dtype(backend, pieces):
    if backend == "jax":
        import jax.numpy as jnp

        return jnp.result_type(*pieces)
    import torch

    dtype = pieces[0].dtype
    for p in pieces[1:]:
        dtype = torch.promote_types(dtype, p.dtype)
    return dtype


def _expand(backend, p, S):
    if backend == "jax":
        import jax.numpy as jnp

        return jnp.broadcast_to(p, tuple(S) + tuple(p.shape[-1:]))
    return p.expand(*(tuple(S) + tuple(p.shape[-1:])))


def array_function(fn, backend, kernel: str = "auto"):
    """An :class:`ArrayFunction` from a :class:`symkin.numeric.NumericFunction`'s statements."""
    return ArrayFunction(fn, backend, kernel)


_XLA_TARGETS: set = set()
_XLA_LOCK = threading.Lock()


def _jax_with_c(fn, pure):
    """``pure``, but with float64 on the CPU through the C kernel as an XLA FFI custom call.

    Raises :class:`symkin.numeric.c_build.CompileError` when the kernel cannot be built.
    """
    import jax
    import jax.numpy as jnp
    import jaxlib
    from jax import lax

    from .functions import build_c

    module, _ = build_c(fn, xla_ffi=jaxlib.__version__, include_dirs=[jax.ffi.include_dir()])
    name = module.__name__                       # a hash of the source: one target per kernel and jaxlib
    with _XLA_LOCK:
        if name not in _XLA_TARGETS:
            jax.ffi.register_ffi_target(name, module.xla_handler(), platform="cpu")
            _XLA_TARGETS.add(name)
    shape = tuple(fn.shape)

    def cpu(x):
        out = jax.ShapeDtypeStruct(x.shape[:-1] + shape, x.dtype)
        return jax.ffi.ffi_call(name, out, vmap_method="broadcast_all")(x)

    @jax.custom_jvp
    def f(x):
        if x.dtype != jnp.float64:
            return pure(x)
        return lax.platform_dependent(x, cpu=cpu, default=pure)

    @f.defjvp
    def _jvp(primals, tangents):
        (x,), (t,) = primals, tangents
        return f(x), jax.jvp(pure, (x,), (t,))[1]

    f.xla_target = name
    return f


def _torch_with_c(fn, pure):
    """``pure``, but a float64 CPU tensor that needs no gradient (and is not traced) goes through the C kernel."""
    import torch

    from .functions import NumericFunction

    recipe = list(fn.recipe)
    recipe[4] = "c"
    kernel = NumericFunction(*recipe)._kernel    # raises CompileError without a compiler
    shape = tuple(fn.shape)
    wrapped = getattr(getattr(torch._C, "_functorch", None), "is_functorch_wrapped_tensor", lambda t: False)
    forward_ad = torch.autograd.forward_ad
    is_compiling, is_tracing = torch.compiler.is_compiling, torch.jit.is_tracing

    def f(x):
        # tracing first: under torch.compile and torch.jit.trace nothing below may run (nor be recorded)
        if (not is_compiling() and not is_tracing() and type(x) is torch.Tensor and x.dtype is torch.float64
                and x.device.type == "cpu" and not (x.requires_grad and torch.is_grad_enabled())
                and getattr(forward_ad, "_current_level", -1) < 0 and not wrapped(x)):
            try:
                xn = np.require(x.detach().numpy(), np.float64, "CA")
            except RuntimeError:                 # e.g. a tensor with its negative bit set
                return pure(x)
            out = np.empty(xn.shape[:-1] + shape)
            kernel(xn, out)
            return torch.from_numpy(out)
        return pure(x)

    return f


# ---------------------------------------------------------------------------
# CasADi: the statements as an SX graph
# ---------------------------------------------------------------------------

def _to_casadi(e, env, ca):
    """A SymPy expression as CasADi SX, over ``env`` (symbol -> SX)."""
    cache = {}

    def go(x):
        if x in env:
            return env[x]
        if x in cache:
            return cache[x]
        if x.is_Number or x.is_NumberSymbol:
            r = float(x)
        elif x.is_Add:
            r = 0
            for a in x.args:
                r = r + go(a)
        elif x.is_Mul:
            r = 1
            for a in x.args:
                r = r * go(a)
        elif x.is_Pow:
            base, exp = x.args
            if exp == sp.S.Half:
                r = ca.sqrt(go(base))
            elif exp == -1:
                r = 1 / go(base)
            else:
                r = go(base) ** (int(exp) if exp.is_Integer else float(exp))
        elif isinstance(x, sp.Abs):
            r = ca.fabs(go(x.args[0]))
        elif isinstance(x, sp.atan2):
            r = ca.atan2(go(x.args[0]), go(x.args[1]))
        elif isinstance(x, sp.Function) and x.func.__name__ in _CASADI_FUNCS:
            r = getattr(ca, _CASADI_FUNCS[x.func.__name__])(go(x.args[0]))
        else:
            raise InputTypeError(f"backend='casadi' cannot translate {x.func.__name__} ({x})")
        cache[x] = r
        return r

    return go(e)


_CASADI_FUNCS = {"sin": "sin", "cos": "cos", "tan": "tan", "asin": "asin", "acos": "acos", "atan": "atan",
                 "sinh": "sinh", "cosh": "cosh", "tanh": "tanh", "exp": "exp", "log": "log", "sqrt": "sqrt",
                 "sign": "sign"}


def casadi_function(fn, name: str = "f"):
    """A ``casadi.Function`` of a :class:`symkin.numeric.NumericFunction`'s statements.

    Inputs: one SX column per argument group, its elements named after the
    symbols (``theta_1`` …); the input is called ``q`` for joint
    coordinates, ``q_dot`` for their rates (``x0``, ``x1`` … otherwise).
    Output ``out``: the result's shape (a column for a vector; a
    Hessian's ``(n, 6, n)`` as ``n × 6n``, CasADi matrices being 2-D).
    """
    ca = require("casadi")

    env, inputs, names = {}, [], []
    i = 0
    for k, (label, n) in enumerate(fn.spec):
        syms = fn.symbols[i:i + (n or 1)]
        i += n or 1
        sx = ca.vertcat(*[ca.SX.sym(str(s)) for s in syms])
        for j, s in enumerate(syms):
            env[s] = sx[j]
        inputs.append(sx)
        # a joint coordinate and its rates carry their time-derivative order (symkin.Coordinate.order);
        # numeric knows no coordinates, only that attribute
        orders = {getattr(s, "order", None) for s in syms}
        base = {0: "q", 1: "q_dot", 2: "q_ddot"}.get(orders.pop()) if len(orders) == 1 else None
        names.append(base if base and base not in names else f"x{k}")
    reps, reduced = fn.cse
    for s, e in reps:
        env[s] = _to_casadi(e, env, ca)
    vals = [_to_casadi(e, env, ca) for e in reduced]
    shape = fn.shape
    rows, cols = (shape[0], 1) if len(shape) == 1 else (1, 1) if not shape else (shape[0], int(len(vals) // shape[0]))
    out = ca.SX.zeros(rows, cols)
    for idx, v in enumerate(vals):
        out[idx // cols, idx % cols] = v
    return ca.Function(name, inputs, [out], names, ["out"])


_F64 = np.dtype(np.float64)


class CasadiCall:
    """Call a ``casadi.Function`` from Python without CasADi's per-call conversions.

    ``casadi.Function.__call__`` converts its arguments and results to and
    from ``DM`` on every call (about 16-25 µs). This evaluates through
    CasADi's own fixed buffers (``Function.buffer()``, CasADi >= 3.6): the
    arguments are copied into them, the function runs in CasADi's virtual
    machine, and the result comes back as a new numpy array in row-major
    order. One instance reuses its buffers: call it from one thread at a
    time (make one per thread).

    Parameters
    ----------
    f : casadi.Function
        With dense vector (or scalar) inputs and one dense output, e.g.
        ``result.lambdify(backend="casadi")``.
    shape : tuple, optional
        The result's shape (default: the output's ``(rows, cols)``; a
        column's ``(rows,)``, a 1 x 1 output's ``()``); a Hessian's
        ``(n, 6, n)``, which CasADi holds as ``n x 6n``, needs it given.

    Raises
    ------
    TypeError, ValueError
        For something other than a ``casadi.Function``, sparse or matrix
        inputs, several or sparse outputs, a shape that does not hold the
        output; at call time, arguments of the wrong count, size or type.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.numeric.array_backends import CasadiCall
    >>> J = robots.planar_2r(numeric=True).jacobian(task="position")
    >>> f = CasadiCall(J.lambdify(backend="casadi"))
    >>> f([0.0, 0.5]).round(4).tolist()
    [[-0.4794, -0.4794], [1.8776, 0.8776], [0.0, 0.0]]

    References
    ----------
    Ghosal, lecture 19, eqs. 13–18 (the velocities a Jacobian's columns hold).
    """

    def __init__(self, f, shape=None):
        ca = require("casadi")
        if not isinstance(f, ca.Function):
            raise InputTypeError(f"CasadiCall needs a casadi.Function, got {type(f).__name__}")
        if f.n_out() != 1:
            raise InputError(f"CasadiCall needs a function with one output, {f.name()!r} has {f.n_out()}")
        self.function = f
        for i, name in enumerate(f.name_in()):
            r, c = f.size_in(i)
            if c != 1 and r != 1 or f.nnz_in(i) != r * c:
                raise InputError(f"CasadiCall needs dense vector inputs; {f.name()}'s {name!r} is "
                                 f"{'sparse ' if f.nnz_in(i) != r * c else ''}{r} x {c}")
        rows, cols = f.size_out(0)
        if f.nnz_out(0) != rows * cols:
            raise InputError(f"CasadiCall needs a dense output, {f.name()!r}'s is sparse")
        default = () if rows == cols == 1 else (rows,) if cols == 1 else (rows, cols)
        self.shape = tuple(shape) if shape is not None else default
        if int(np.prod(self.shape)) != rows * cols:
            raise InputError(f"shape {self.shape} does not hold the {rows} x {cols} output")
        # CasADi writes column-major: evaluate the transpose, whose column-major order is the row-major one
        try:
            ins = f.sx_in()
        except RuntimeError:                     # an MX function
            ins = f.mx_in()
        g = ca.Function(f.name(), ins, [f.call(ins)[0].T], f.name_in(), f.name_out())
        self._buf, self._eval = g.buffer()
        self._args = [np.zeros(f.numel_in(i)) for i in range(f.n_in())]
        for i, a in enumerate(self._args):
            self._buf.set_arg(i, memoryview(a))
        res = np.zeros(rows * cols)
        self._buf.set_res(0, memoryview(res))
        self._res = res.reshape(self.shape)       # a view of the buffer

    def __call__(self, *values):
        args = self._args
        if len(values) == 1 == len(args):        # the common case, without the loop (0.2 µs of ~1)
            v, a = values[0], args[0]
            if v.__class__ is not np.ndarray or v.dtype is not _F64 or v.shape != a.shape:
                v = self._checked(a, v)
            a[...] = v
        else:
            if len(values) != len(args):
                raise InputTypeError(f"expected {len(args)} argument(s) ({', '.join(self.function.name_in())}), "
                                f"got {len(values)}")
            for a, v in zip(args, values):
                if v.__class__ is not np.ndarray or v.dtype is not _F64 or v.shape != a.shape:
                    v = self._checked(a, v)
                a[...] = v
        self._eval()
        return self._res.copy()                  # a copy: the buffer is reused by the next call

    def _checked(self, a, v):
        """``v`` as ``a.size`` real numbers, or an error naming the argument."""
        from .functions import as_real_array

        name = self.function.name_in()[next(i for i, b in enumerate(self._args) if b is a)]
        w = as_real_array(v, name)
        if w.size != a.size or (w.ndim > 1 and max(w.shape) != w.size):
            raise InputError(f"argument {name!r} needs {a.size} numbers (a vector), got shape {w.shape}")
        return w.reshape(a.shape)

    def __repr__(self):
        return f"<CasadiCall {self.function.name()}({', '.join(self.function.name_in())}) -> {self.shape}>"
