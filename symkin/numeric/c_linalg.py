r"""Damped least squares on batches: ``J^T (J J^T + λ^2 I)^{-1} V`` in one compiled loop, or numpy's LAPACK.

:func:`damped_least_squares` solves the damped normal equations of every
configuration of a batch. With ``backend="c"`` it runs one small compiled
module, the same for every robot (any ``m × n`` with ``m ≤`` :data:`MAX_ROWS`):
per configuration it forms ``A = J J^T + λ^2 I``, factors it by Cholesky
(``A`` is symmetric positive definite for ``λ > 0``), solves and multiplies
by ``J^T``, all in registers and cache, with no temporaries and no per-call
LAPACK dispatch (numpy's ``linalg.solve`` alone costs about 15 µs on one
6 × 6 system). The module is compiled once per machine (about a second)
and then loaded from the verified cache of :mod:`symkin.numeric.c_build`;
:func:`prepare_dls` builds it ahead. ``backend="numpy"`` is the same
formula with numpy's batched LAPACK.

References
----------
Y. Nakamura, *Advanced Robotics: Redundancy and Optimization* (damped least
squares); C. W. Wampler, "Manipulator inverse kinematic solutions based on
vector formulations and damped least-squares methods", IEEE SMC 1986.

Examples
--------
>>> import numpy as np
>>> from symkin.numeric.c_linalg import damped_least_squares
>>> J = np.array([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0]])
>>> damped_least_squares(J, [1.0, 1.0], 0.0001).round(6).tolist()   # ≈ J⁺ V for a small λ
[1.0, 0.5, 0.0]
"""

from __future__ import annotations

import functools
import hashlib
import math
import numbers
import sys

import numpy as np

from ..errors import CompileError, InputError, InputTypeError, ShapeError, SingularConfigurationError
from .c_build import C_FLAGS, load_extension

__all__ = ["MAX_ROWS", "damped_least_squares", "prepare_dls", "dls_source"]

#: The most rows (task rows of a Jacobian) the compiled solver takes; more go to numpy.
MAX_ROWS = 16
_BACKENDS = ("numpy", "c", "c-or-numpy")
_F64 = np.dtype(np.float64)

_DLS_TEMPLATE = r"""
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <string.h>

#define MAXM {max_rows}

/* q = J^T (J J^T + lam2 I)^{-1} v for one configuration: J (m x n, row-major), v (m), q (n). */
static void dls_one(const double *restrict J, const double *restrict v, double *restrict q, int m, int n,
                    double lam2) {
    double L[MAXM * MAXM], z[MAXM];
    for (int i = 0; i < m; i++)
        for (int j = 0; j <= i; j++) {
            const double *a = J + (Py_ssize_t)i * n, *b = J + (Py_ssize_t)j * n;
            double s = i == j ? lam2 : 0.0;
            for (int k = 0; k < n; k++) s += a[k] * b[k];
            L[i * MAXM + j] = s;
        }
    for (int j = 0; j < m; j++) {  /* Cholesky, lower, in place: A = L L^T */
        double d = L[j * MAXM + j];
        for (int k = 0; k < j; k++) d -= L[j * MAXM + k] * L[j * MAXM + k];
        d = sqrt(d);
        L[j * MAXM + j] = d;
        for (int i = j + 1; i < m; i++) {
            double s = L[i * MAXM + j];
            for (int k = 0; k < j; k++) s -= L[i * MAXM + k] * L[j * MAXM + k];
            L[i * MAXM + j] = s / d;
        }
    }
    for (int i = 0; i < m; i++) {  /* L z = v */
        double s = v[i];
        for (int k = 0; k < i; k++) s -= L[i * MAXM + k] * z[k];
        z[i] = s / L[i * MAXM + i];
    }
    for (int i = m - 1; i >= 0; i--) {  /* L^T y = z (y over z) */
        double s = z[i];
        for (int k = i + 1; k < m; k++) s -= L[k * MAXM + i] * z[k];
        z[i] = s / L[i * MAXM + i];
    }
    for (int k = 0; k < n; k++) q[k] = 0.0;
    for (int i = 0; i < m; i++) {
        const double *a = J + (Py_ssize_t)i * n;
        for (int k = 0; k < n; k++) q[k] += a[k] * z[i];
    }
}

static int get(PyObject *o, Py_buffer *b, int flags, Py_ssize_t len) {
    if (PyObject_GetBuffer(o, b, flags | PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0) return -1;
    if (!b->format || strcmp(b->format, "d") != 0 || b->len != len * (Py_ssize_t)sizeof(double)) {
        PyBuffer_Release(b);
        PyErr_SetString(PyExc_ValueError, "dls: float64 arrays of sizes k*m*n, k*m and k*n expected");
        return -1;
    }
    return 0;
}

/* dls(J, V, out, k, m, n, lam2) */
static PyObject *dls(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 7) { PyErr_SetString(PyExc_TypeError, "dls(J, V, out, k, m, n, lam2)"); return NULL; }
    Py_ssize_t k = PyLong_AsSsize_t(args[3]), m = PyLong_AsSsize_t(args[4]), n = PyLong_AsSsize_t(args[5]);
    double lam2 = PyFloat_AsDouble(args[6]);
    if (PyErr_Occurred()) return NULL;
    if (k < 0 || m < 1 || m > MAXM || n < 1) { PyErr_SetString(PyExc_ValueError, "dls: bad sizes"); return NULL; }
    Py_buffer bj, bv, bq;
    if (get(args[0], &bj, 0, k * m * n) < 0) return NULL;
    if (get(args[1], &bv, 0, k * m) < 0) { PyBuffer_Release(&bj); return NULL; }
    if (get(args[2], &bq, PyBUF_WRITABLE, k * n) < 0) { PyBuffer_Release(&bj); PyBuffer_Release(&bv); return NULL; }
    const double *J = (const double *)bj.buf, *v = (const double *)bv.buf;
    double *q = (double *)bq.buf;
    if (k < 64) {
        for (Py_ssize_t c = 0; c < k; c++) dls_one(J + c * m * n, v + c * m, q + c * n, (int)m, (int)n, lam2);
    } else {
        Py_BEGIN_ALLOW_THREADS
        #pragma omp parallel for schedule(static) if (k > 4096)
        for (Py_ssize_t c = 0; c < k; c++) dls_one(J + c * m * n, v + c * m, q + c * n, (int)m, (int)n, lam2);
        Py_END_ALLOW_THREADS
    }
    PyBuffer_Release(&bj); PyBuffer_Release(&bv); PyBuffer_Release(&bq);
    Py_RETURN_NONE;
}

static PyMethodDef methods[] = {
    {"dls", (PyCFunction)(void (*)(void))dls, METH_FASTCALL, "dls(J, V, out, k, m, n, lam2): damped least squares"},
    {NULL, NULL, 0, NULL}
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "@MODNAME@", NULL, -1, methods};

PyMODINIT_FUNC PyInit_@MODNAME@(void) { return PyModule_Create(&module); }
"""


def dls_source() -> tuple[str, str]:
    """The module name and C source of the damped-least-squares solver (equal on equal flags and Python).

    Examples
    --------
    >>> from symkin.numeric.c_linalg import dls_source
    >>> name, src = dls_source()
    >>> name.startswith("_symkin_dls_") and f"PyInit_{name}(void)" in src
    True
    """
    template = _DLS_TEMPLATE.replace("{max_rows}", str(MAX_ROWS))
    digest = hashlib.sha256((template + " ".join(C_FLAGS) + sys.version).encode()).hexdigest()[:16]
    name = f"_symkin_dls_{digest}"
    return name, template.replace("@MODNAME@", name)


@functools.lru_cache(maxsize=None)
def _module():
    return load_extension(*dls_source())


def prepare_dls() -> bool:
    """Compile (or load from the cache) the C solver now, not on the first call; whether it is available.

    Returns
    -------
    bool
        False where the C backend cannot compile here (no compiler, an
        unusable cache): :func:`damped_least_squares` then uses numpy.

    Examples
    --------
    >>> from symkin.numeric.c_linalg import prepare_dls
    >>> isinstance(prepare_dls(), bool)
    True
    """
    try:
        _module()
        return True
    except CompileError:
        return False


def damped_least_squares(J, V, damping: float, backend: str = "numpy"):
    r"""``q̇ = J^T (J J^T + λ^2 I)^{-1} V`` for every configuration of a batch.

    The minimiser of ``|J q̇ - V|^2 + λ^2 |q̇|^2``: the pseudo-inverse's
    least-norm rates where ``J`` is well conditioned, bounded
    (``|q̇| ≤ |V| / (2λ)``) at a singularity.

    Parameters
    ----------
    J : array_like, shape (..., m, n)
        Jacobians (``m`` task rows, ``n`` joints).
    V : array_like, shape (..., m)
        Twists; broadcast against ``J``'s batch.
    damping : float
        ``λ > 0``.
    backend : {"numpy", "c", "c-or-numpy"}
        ``"c"`` runs the compiled solver (compiled on first use, see
        :func:`prepare_dls`); ``"c-or-numpy"`` falls back to numpy where it
        cannot compile, and so does ``"c"`` past :data:`MAX_ROWS` rows.

    Returns
    -------
    ndarray, shape (..., n)

    Raises
    ------
    ValueError
        For ``damping ≤ 0`` or not finite (:class:`symkin.InputError`),
        shapes that do not fit (:class:`symkin.ShapeError`), an unknown
        backend.
    CompileError
        For ``backend="c"`` where the solver cannot compile.

    Examples
    --------
    >>> import numpy as np
    >>> from symkin.numeric.c_linalg import damped_least_squares
    >>> rng = np.random.default_rng(0)
    >>> J, V = rng.normal(size=(4, 6, 7)), rng.normal(size=(4, 6))
    >>> q = damped_least_squares(J, V, 0.1, backend="c-or-numpy")
    >>> lhs = np.concatenate([J, 0.1 * np.broadcast_to(np.eye(7), (4, 7, 7))], axis=1)
    >>> ref = [np.linalg.lstsq(a, np.r_[v, np.zeros(7)], rcond=None)[0] for a, v in zip(lhs, V)]
    >>> bool(np.allclose(q, ref, rtol=1e-10, atol=1e-12))      # argmin |J q - V|² + λ²|q|²
    True
    """
    if not (damping.__class__ is float and 0.0 < damping < math.inf) and not (
            isinstance(damping, numbers.Real) and not isinstance(damping, bool) and math.isfinite(damping)
            and damping > 0):
        raise InputError(f"damping must be a finite number > 0, got {damping!r}")
    if backend not in _BACKENDS:
        raise InputError(f"unknown backend {backend!r}; expected 'numpy', 'c' or 'c-or-numpy'")
    if not (J.__class__ is np.ndarray and J.dtype is _F64):
        J = np.asarray(J)
        if J.dtype.kind not in "biuf":
            raise InputTypeError(f"J must hold real numbers, not {J.dtype} values")
        J = J.astype(float, copy=False)
    if not (V.__class__ is np.ndarray and V.dtype is _F64):
        V = np.asarray(V)
        if V.dtype.kind not in "biuf":
            raise InputTypeError(f"V must hold real numbers, not {V.dtype} values")
        V = V.astype(float, copy=False)
    if J.ndim < 2 or V.ndim < 1 or V.shape[-1] != J.shape[-2]:
        raise ShapeError(f"J must have shape (..., m, n) and V (..., m), got {J.shape} and {V.shape}")
    m, n = J.shape[-2:]
    lam2 = float(damping) ** 2
    if backend != "numpy" and m <= MAX_ROWS and n >= 1:
        try:
            mod = _module()
        except CompileError:
            if backend == "c":
                raise
        else:
            if J.shape[:-2] == V.shape[:-1]:
                S = V.shape[:-1]
            else:
                try:
                    S = np.broadcast_shapes(J.shape[:-2], V.shape[:-1])
                except ValueError:
                    raise ShapeError(f"the batches of J {J.shape[:-2]} and V {V.shape[:-1]} do not broadcast") from None
                J, V = np.broadcast_to(J, S + (m, n)), np.broadcast_to(V, S + (m,))
            if not J.flags.c_contiguous:
                J = np.ascontiguousarray(J)
            if not V.flags.c_contiguous:
                V = np.ascontiguousarray(V)
            out = np.empty(S + (n,))
            mod.dls(J, V, out, out.size // n, m, n, lam2)
            if not np.isfinite(out).all():   # Cholesky broke down: lambda^2 below the rounding of J J^T
                bad = int(np.count_nonzero(~np.isfinite(out).all(axis=-1)))
                raise SingularConfigurationError(
                    f"J J^T + damping^2 I is not positive definite in floating point at {bad} configuration(s): "
                    f"damping {damping!r} is below the rounding of J J^T at a singular J (or J holds a non-finite "
                    "number); use a larger damping")
            return out
    try:
        np.broadcast_shapes(J.shape[:-2], V.shape[:-1])
    except ValueError:
        raise ShapeError(f"the batches of J {J.shape[:-2]} and V {V.shape[:-1]} do not broadcast") from None
    A = J @ np.swapaxes(J, -1, -2)
    i = np.arange(m)
    A[..., i, i] += lam2
    if A.ndim == 2 and V.ndim == 1:
        return J.T @ np.linalg.solve(A, V)
    y = np.linalg.solve(A, V[..., None])
    return (np.swapaxes(J, -1, -2) @ y)[..., 0]
