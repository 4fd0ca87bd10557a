"""``lambdify``: one entry point from a symbolic result to a numeric function, whatever the backend.

numpy and C give a :class:`symkin.numeric.functions.NumericFunction`; JAX,
PyTorch and CasADi wrap its statements (:mod:`symkin.numeric.array_backends`).
"""

from __future__ import annotations

from collections.abc import Mapping

from ..errors import InputError
from .array_backends import array_function, casadi_function, require
from .functions import NumericFunction, prepare, prepare_program
from ..lazy import public

__all__ = ["lambdify"]


def lambdify(args, expr, backend: str = "numpy", params: Mapping | None = None, kernel: str = "auto"
             ) -> NumericFunction:
    """Turn a symbolic result into a fast, broadcasting numeric function.

    Parameters
    ----------
    args : symbol, sequence of symbols, or sequence of those
        As in ``sympy.lambdify``; a sequence (e.g. ``chain.coordinates``)
        becomes one array argument whose last axis holds its symbols.
    expr : expression, Matrix, or list
    backend : {"numpy", "c", "c-or-numpy", "jax", "torch", "casadi"}
        ``"c-or-numpy"`` asks for the C backend and falls back to numpy
        where it cannot compile (the result's ``backend`` and
        ``fallback_reason`` say what happened). ``"jax"``, ``"torch"`` and
        ``"casadi"`` need their extras and return a
        :class:`symkin.numeric.array_backends.ArrayFunction` or a ``casadi.Function``
        (see :mod:`symkin.numeric.array_backends`).
    params : mapping, optional
        Values for parameters (link lengths), substituted before code
        generation; keys are symbols or their names.
    kernel : {"auto", "c", "array"}
        For ``"jax"`` and ``"torch"``: whether float64 on the CPU runs the C
        kernel (``"auto"``: where it compiles) or always the element-wise
        program (``"array"``: what ``jax.export`` and sharded inputs need);
        see :class:`symkin.numeric.array_backends.ArrayFunction`.

    Returns
    -------
    NumericFunction
        ``f(*values, out=None)``; inputs of broadcast shape ``S`` give
        ``S + shape``.

    Raises
    ------
    ValueError
        If a free symbol is left that is neither an argument nor a parameter.
    CompileError
        For ``backend="c"`` without a C compiler, with an unusable cache
        directory or a failed compilation (one message saying what to do).
    TypeError, ShapeError
        At call time, for a wrong number of arguments, non-numeric data,
        shapes that do not broadcast, or an ``out`` of the wrong shape or
        layout or overlapping the input.

    Examples
    --------
    >>> import numpy as np, sympy as sp, symkin
    >>> x, = symkin.coordinates("x")
    >>> l = sp.Symbol("l")
    >>> f = symkin.lambdify([x], sp.Matrix([[l*sp.cos(x), 0], [0, 1]]), params={"l": 2})
    >>> f(np.array([0.0, np.pi])).round(12).tolist()
    [[[2.0, 0.0], [0.0, 1.0]], [[-2.0, 0.0], [0.0, 1.0]]]
    >>> g = symkin.lambdify([x], sp.cos(x), backend="c-or-numpy")  # C where it compiles
    >>> g.backend in ("c", "numpy"), float(g(0.0))
    (True, 1.0)
    """
    other = backend if backend in ("jax", "torch", "casadi") else None
    if other is not None:
        require(other)  # a missing extra says which one before any work
        backend = "numpy"
    elif backend not in ("numpy", "c", "c-or-numpy"):
        raise InputError(f"unknown backend {backend!r}; expected 'numpy', 'c', 'c-or-numpy', 'jax', 'torch' or "
                         "'casadi'")
    if getattr(expr, "form", None) == "program":  # a symkin.core.program.Program: its statements are the code
        flat, spec, entries, shape, reps = prepare_program(args, expr, params)
        fn = NumericFunction(flat, spec, entries, shape, backend, program=(reps, entries))
    else:
        flat, spec, entries, shape = prepare(args, expr, params)
        fn = NumericFunction(flat, spec, entries, shape, backend)
    if other == "casadi":
        return casadi_function(fn)
    if other is not None:
        return array_function(fn, other, kernel)
    return fn

public(lambdify)  # symkin.lambdify: reprs and pickles name no internal module
