"""Building the C backend's extension modules (kept and verified by :mod:`symkin.numeric.c_cache`).

:func:`symkin.lambdify` with ``backend="c"`` prints a small CPython extension
(:func:`extension_source`) and asks :func:`load_extension` for it: a module
whose record verifies is loaded from the cache; anything else is compiled
in a private temporary directory, written into the cache under a fresh
name, recorded and loaded from the very file descriptor that was hashed.
See :mod:`symkin.numeric.c_cache` for what the cache holds and why a swap
of its directory or files can never load someone else's code.

Examples
--------
>>> import os, tempfile
>>> from symkin.numeric.c_build import cache_dir
>>> d = cache_dir(os.path.join(tempfile.mkdtemp(), "cache"))
>>> oct(os.stat(d).st_mode & 0o777)
'0o700'
"""

from __future__ import annotations

import functools
import hashlib
import logging
import os
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import threading
import time

from ..errors import CompileError
from .c_cache import (EXT_SUFFIX, NO_C, cache_dir, claim_temporary, load_open_file, open_cache, open_in, place,
                      read_all, remove_stale, short_path, unlink_quietly, verified, write_all, write_record)

__all__ = ["CompileError", "C_FLAGS", "C_BLOCK", "compiler", "cache_dir", "extension_source", "load_extension",
           "numpy_include"]


#: Flags for the C backend. -ffast-math lets GCC call glibc's vectorised
#: sin/cos (libmvec); kernels have no comparisons, so NaN still propagates.
#: Compilation and linking are separate steps: linking a shared object with
#: -ffast-math pulls in GCC's crtfastmath.o, which sets flush-to-zero and
#: denormals-are-zero for the *whole process* when the module is loaded
#: (``float("5e-324")`` then gives 0.0 in Python and numpy).
C_COMPILE_FLAGS = ("-O3", "-ffast-math", "-fopenmp", "-fPIC", "-march=native")
C_LINK_FLAGS = ("-shared", "-fopenmp")
C_FLAGS = C_COMPILE_FLAGS + C_LINK_FLAGS
#: Configurations per vectorised block in the C backend.
C_BLOCK = 16


_EXT_TEMPLATE = r"""
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stddef.h>
#include <string.h>
#ifdef SYMKIN_FAST_CALL
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>
#endif

#define N_IN {n_in}
#define N_OUT {n_out}

#define BLOCK {block}

/* One compiled copy, called by every path (eval, eval_cols, call): a configuration gives bitwise the same
   result whichever way it came in, as -ffast-math may compile inlined copies differently. */
static __attribute__((noinline)) void kernel(const double *restrict in, double *restrict out) {{
{body}
}}

static void kernel_block(const double *restrict in, double *restrict dst) {{
    double out[BLOCK * N_OUT];  /* written stridedly in cache, copied out contiguously */
{block_body}
    memcpy(dst, out, sizeof out);
}}

static void run(const double *x, double *y, Py_ssize_t n) {{
    Py_ssize_t nb = n / BLOCK;
    #pragma omp parallel for schedule(static) if (n > 8192)
    for (Py_ssize_t b = 0; b < nb; b++) kernel_block(x + b * BLOCK * N_IN, y + b * BLOCK * N_OUT);
    for (Py_ssize_t i = nb * BLOCK; i < n; i++) kernel(x + i * N_IN, y + i * N_OUT);
}}

#if N_IN > 0
/* The same loop over N_IN strided columns (a pointer and a step in doubles each; a step of 0 broadcasts
   a scalar, a negative one reads backwards): each block's inputs are gathered into a small buffer in
   cache and evaluated as above, so f(*Q.T) of a (N, N_IN) batch reads Q once, in place. */
static inline void gather(const double *const *col, const Py_ssize_t *step, Py_ssize_t i0, int count,
                          double *restrict in) {{
    for (int a = 0; a < N_IN; a++) {{
        const double *c = col[a] + i0 * step[a];
        const Py_ssize_t s = step[a];
        for (int j = 0; j < count; j++) in[j * N_IN + a] = c[j * s];
    }}
}}

static void run_cols(const double *const *col, const Py_ssize_t *step, double *y, Py_ssize_t n) {{
    Py_ssize_t nb = n / BLOCK;
    #pragma omp parallel for schedule(static) if (n > 8192)
    for (Py_ssize_t b = 0; b < nb; b++) {{
        double in[BLOCK * N_IN];
        gather(col, step, b * BLOCK, BLOCK, in);
        kernel_block(in, y + b * BLOCK * N_OUT);
    }}
    for (Py_ssize_t i = nb * BLOCK; i < n; i++) {{
        double in[N_IN];
        gather(col, step, i, 1, in);
        kernel(in, y + i * N_OUT);
    }}
}}

static PyObject *eval_cols(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {{
    if (nargs != N_IN + 2) {{ PyErr_SetString(PyExc_TypeError, "eval_cols(out, n, *columns)"); return NULL; }}
    Py_ssize_t n = PyLong_AsSsize_t(args[1]);
    if (n < 0) {{ if (!PyErr_Occurred()) PyErr_SetString(PyExc_ValueError, "n must be >= 0"); return NULL; }}
    Py_buffer by, bc[N_IN];
    const double *col[N_IN];
    Py_ssize_t step[N_IN];
    if (PyObject_GetBuffer(args[0], &by, PyBUF_C_CONTIGUOUS | PyBUF_WRITABLE | PyBUF_FORMAT) < 0) return NULL;
    int got = 0;
    const char *bad = NULL;
    if (!by.format || strcmp(by.format, "d") != 0 || by.len != n * (Py_ssize_t)(sizeof(double) * N_OUT))
        bad = "out must be a float64 array of n results";
    for (; !bad && got < N_IN; got++) {{
        if (PyObject_GetBuffer(args[2 + got], &bc[got], PyBUF_STRIDES | PyBUF_FORMAT) < 0) break;
        Py_buffer *b = &bc[got];
        if (!b->format || strcmp(b->format, "d") != 0 || b->ndim != 1) bad = "columns must be 1-D float64 arrays";
        else if (b->shape[0] != n && !(b->shape[0] == 1 && n >= 1)) bad = "each column needs n values";
        else if (((size_t)b->buf % sizeof(double)) != 0 || b->strides[0] % (Py_ssize_t)sizeof(double) != 0)
            bad = "columns must be aligned";
        col[got] = (const double *)b->buf;
        step[got] = b->shape[0] == 1 ? 0 : b->strides[0] / (Py_ssize_t)sizeof(double);
    }}
    if (!bad && got == N_IN) {{
        double *y = (double *)by.buf;
        if (n < BLOCK) {{
            run_cols(col, step, y, n);
        }} else {{
            Py_BEGIN_ALLOW_THREADS
            run_cols(col, step, y, n);
            Py_END_ALLOW_THREADS
        }}
    }}
    int failed = bad != NULL || got < N_IN;
    for (int a = 0; a < got; a++) PyBuffer_Release(&bc[a]);  /* a refused column was acquired and counted */
    PyBuffer_Release(&by);
    if (failed) {{
        if (bad) PyErr_SetString(PyExc_TypeError, bad);
        return NULL;
    }}
    Py_RETURN_NONE;
}}
#endif

#ifdef SYMKIN_FAST_CALL
/* One configuration given as its N_GROUPS argument groups (q, q_dot, ...): call(*parts) returns the result as a
   new float64 array of the function's shape (RESULT_SHAPE), allocated here. Each part must be an exact ndarray
   (no subclass), float64 in native byte order, 1-D, of its group's length, C-contiguous and aligned; anything
   else (lists, other dtypes, a batch, a strided slice, a wrong count) returns NotImplemented with no error set,
   and the caller takes its general path, which converts what it can and raises its own clear errors. */
static const Py_ssize_t group_length[N_GROUPS] = {{GROUP_LENGTHS}};
static const npy_intp result_shape[] = {{RESULT_SHAPE}};

static PyObject *call(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {{
    if (nargs != N_GROUPS) Py_RETURN_NOTIMPLEMENTED;
#if N_GROUPS == 1
    const double *in = NULL;
#else
    double in[N_IN];  /* the groups' lengths sum to N_IN */
    double *at = in;
#endif
    for (Py_ssize_t a = 0; a < N_GROUPS; a++) {{
        PyObject *o = args[a];
        if (!PyArray_CheckExact(o)) Py_RETURN_NOTIMPLEMENTED;
        PyArrayObject *x = (PyArrayObject *)o;
        if (PyArray_NDIM(x) != 1 || PyArray_DIM(x, 0) != group_length[a] || PyArray_TYPE(x) != NPY_DOUBLE
                || !PyArray_ISCARRAY_RO(x))  /* C-contiguous, aligned, native byte order */
            Py_RETURN_NOTIMPLEMENTED;
#if N_GROUPS == 1
        in = (const double *)PyArray_DATA(x);  /* read in place */
#else
        memcpy(at, PyArray_DATA(x), sizeof(double) * (size_t)group_length[a]);
        at += group_length[a];
#endif
    }}
    PyObject *res = PyArray_SimpleNew(RESULT_NDIM, result_shape, NPY_DOUBLE);
    if (res == NULL) return NULL;
    kernel(in, (double *)PyArray_DATA((PyArrayObject *)res));
    return res;
}}
#endif

static PyObject *eval(PyObject *self, PyObject *const *args, Py_ssize_t nargs) {{
    if (nargs != 2) {{ PyErr_SetString(PyExc_TypeError, "eval(x, out)"); return NULL; }}
    Py_buffer bx, by;
    if (PyObject_GetBuffer(args[0], &bx, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0) return NULL;
    if (PyObject_GetBuffer(args[1], &by, PyBUF_C_CONTIGUOUS | PyBUF_WRITABLE | PyBUF_FORMAT) < 0) {{ PyBuffer_Release(&bx); return NULL; }}
    if (!bx.format || strcmp(bx.format, "d") != 0 || !by.format || strcmp(by.format, "d") != 0) {{
        PyBuffer_Release(&bx); PyBuffer_Release(&by);
        PyErr_SetString(PyExc_TypeError, "input and output must be float64 arrays");
        return NULL;
    }}
#if N_IN > 0
    Py_ssize_t n = bx.len / (Py_ssize_t)(sizeof(double) * N_IN);
#elif N_OUT > 0
    Py_ssize_t n = by.len / (Py_ssize_t)(sizeof(double) * N_OUT);  /* no inputs: the batch is the output's */
#else
    Py_ssize_t n = 0;
#endif
    if (bx.len != n * (Py_ssize_t)(sizeof(double) * N_IN) || by.len != n * (Py_ssize_t)(sizeof(double) * N_OUT)) {{
        PyBuffer_Release(&bx); PyBuffer_Release(&by);
        PyErr_SetString(PyExc_ValueError, "input and output sizes do not match");
        return NULL;
    }}
    const double *x = (const double *)bx.buf;
    double *y = (double *)by.buf;
    if (n < BLOCK) {{
        for (Py_ssize_t i = 0; i < n; i++) kernel(x + i * N_IN, y + i * N_OUT);
    }} else {{
        Py_BEGIN_ALLOW_THREADS
        run(x, y, n);
        Py_END_ALLOW_THREADS
    }}
    PyBuffer_Release(&bx); PyBuffer_Release(&by);
    Py_RETURN_NONE;
}}

#ifdef SYMKIN_XLA_FFI
/* The same kernel as an XLA FFI handler (XLA's C API, version XLA_FFI_API_MAJOR.MINOR), for the JAX
   backend on CPU: one float64 argument (..., N_IN), one float64 result (..., N_OUT), row-major.
   The Python side only ever calls it with those (symkin.numeric.array_backends). */
#include "xla/ffi/api/c_api.h"

static XLA_FFI_Error *xla_error(const XLA_FFI_Api *api, const char *message) {{
    XLA_FFI_Error_Create_Args e = {{XLA_FFI_Error_Create_Args_STRUCT_SIZE, NULL, message,
                                   XLA_FFI_Error_Code_INVALID_ARGUMENT}};
    return api->XLA_FFI_Error_Create(&e);
}}

static XLA_FFI_Error *xla_handler(XLA_FFI_CallFrame *frame) {{
    if (frame->struct_size < XLA_FFI_CallFrame_STRUCT_SIZE)
        return xla_error(frame->api, "symkin kernel: XLA's call frame is older than the headers it was built with");
    if (frame->extension_start != NULL && frame->extension_start->type == XLA_FFI_Extension_Metadata) {{
        XLA_FFI_Metadata_Extension *ext = (XLA_FFI_Metadata_Extension *)frame->extension_start;
        if (ext->extension_base.struct_size < XLA_FFI_Metadata_Extension_STRUCT_SIZE
                || ext->metadata->struct_size < XLA_FFI_Metadata_STRUCT_SIZE)
            return xla_error(frame->api, "symkin kernel: XLA's metadata query is older than the headers");
        XLA_FFI_Metadata *m = ext->metadata;
        m->api_version.struct_size = XLA_FFI_Api_Version_STRUCT_SIZE;
        m->api_version.extension_start = NULL;
        m->api_version.major_version = XLA_FFI_API_MAJOR;
        m->api_version.minor_version = XLA_FFI_API_MINOR;
        m->traits = 0;
        m->state_type_id.type_id = 0;
        return NULL;
    }}
    if (frame->stage != XLA_FFI_ExecutionStage_EXECUTE)
        return xla_error(frame->api, "symkin kernel: called outside the execute stage");
    if (frame->args.size != 1 || frame->rets.size != 1 || frame->args.types[0] != XLA_FFI_ArgType_BUFFER
            || frame->rets.types[0] != XLA_FFI_RetType_BUFFER)
        return xla_error(frame->api, "symkin kernel: expects one array argument and one array result");
    const XLA_FFI_Buffer *x = (const XLA_FFI_Buffer *)frame->args.args[0];
    XLA_FFI_Buffer *y = (XLA_FFI_Buffer *)frame->rets.rets[0];
    if (x->dtype != XLA_FFI_DataType_F64 || y->dtype != XLA_FFI_DataType_F64)
        return xla_error(frame->api, "symkin kernel: argument and result must be float64");
    if (x->rank < 1 || x->dims[x->rank - 1] != N_IN)
        return xla_error(frame->api, "symkin kernel: the argument's last axis must hold the inputs");
    Py_ssize_t n = 1, m = 1;
    for (int64_t i = 0; i + 1 < x->rank; i++) n *= (Py_ssize_t)x->dims[i];
    for (int64_t i = 0; i < y->rank; i++) m *= (Py_ssize_t)y->dims[i];
    if (m != n * N_OUT)
        return xla_error(frame->api, "symkin kernel: the result's size does not match the argument's batch");
    run((const double *)x->data, (double *)y->data, n);
    return NULL;
}}

static PyObject *xla_capsule(PyObject *self, PyObject *unused) {{
    return PyCapsule_New((void *)xla_handler, NULL, NULL);
}}
#endif

static PyMethodDef methods[] = {{
    {{"eval", (PyCFunction)(void (*)(void))eval, METH_FASTCALL, "eval(x, out): evaluate a batch"}},
#if N_IN > 0
    {{"eval_cols", (PyCFunction)(void (*)(void))eval_cols, METH_FASTCALL,
      "eval_cols(out, n, *columns): evaluate a batch of n read from N_IN strided 1-D columns"}},
#endif
#ifdef SYMKIN_FAST_CALL
    {{"call", (PyCFunction)(void (*)(void))call, METH_FASTCALL,
      "call(*parts): one configuration's result as a new array, or NotImplemented for anything but exact "
      "float64 vectors of the argument groups' lengths"}},
#endif
#ifdef SYMKIN_XLA_FFI
    {{"xla_handler", xla_capsule, METH_NOARGS, "the kernel as an XLA FFI handler (a PyCapsule)"}},
#endif
    {{NULL, NULL, 0, NULL}}
}};

static struct PyModuleDef module = {{PyModuleDef_HEAD_INIT, "{modname}", NULL, -1, methods}};

PyMODINIT_FUNC PyInit_{modname}(void) {{
#ifdef SYMKIN_FAST_CALL
    import_array();  /* returns NULL with an ImportError set if numpy's C API cannot be loaded */
#endif
    return PyModule_Create(&module);
}}
"""


# ---------------------------------------------------------------------------
# Compiler
# ---------------------------------------------------------------------------

def compiler() -> str | None:
    """Path of the C compiler the backend uses: ``$CC``, else ``cc``, ``gcc`` or ``clang``.

    Returns
    -------
    str or None
        The first of them found on ``PATH``, or None.

    Examples
    --------
    >>> import os
    >>> from symkin.numeric.c_build import compiler
    >>> cc = compiler()
    >>> cc is None or os.path.isabs(cc)
    True
    """
    for cc in (os.environ.get("CC"), "cc", "gcc", "clang"):
        if cc and shutil.which(cc):
            return shutil.which(cc)
    return None


@functools.lru_cache(maxsize=None)
def numpy_include() -> str | None:
    """numpy's C header directory, or None where its headers are missing (cached).

    Every C build gets it as an include directory; without it an
    extension is built without its fast one-call entry (``call``), and
    calls take the general path.

    Returns
    -------
    str or None
        ``numpy.get_include()`` if it holds ``numpy/arrayobject.h``.

    Examples
    --------
    >>> import os
    >>> from symkin.numeric.c_build import numpy_include
    >>> d = numpy_include()
    >>> d is None or os.path.isfile(os.path.join(d, "numpy", "arrayobject.h"))
    True
    """
    import numpy

    d = numpy.get_include()
    return d if os.path.isfile(os.path.join(d, "numpy", "arrayobject.h")) else None


def _fast_call_prefix(n_in: int, groups, shape) -> str:
    """The defines that switch on ``call(*parts)``, or "" where it cannot be built (see :func:`extension_source`)."""
    if groups is None or numpy_include() is None:
        return ""
    import numpy

    groups = tuple(int(k) for k in groups)
    shape = tuple(int(k) for k in shape)
    if not groups or min(groups) < 1 or sum(groups) != n_in or min(shape, default=0) < 0:
        raise ValueError(f"argument groups {groups} must be positive lengths summing to {n_in}, "
                         f"and the result's shape {shape} non-negative")
    return (f"/* fast one-call entry, built against numpy {numpy.__version__} */\n"
            "#define SYMKIN_FAST_CALL 1\n"
            f"#define N_GROUPS {len(groups)}\n"
            f"#define GROUP_LENGTHS {', '.join(map(str, groups))}\n"
            f"#define RESULT_NDIM {len(shape)}\n"
            f"#define RESULT_SHAPE {', '.join(map(str, shape)) or '1  /* unused: a 0-d result */'}\n")


def extension_source(n_in: int, n_out: int, body: str, block_body: str, xla_ffi: str | None = None,
                     groups=None, shape=None) -> tuple[str, str]:
    """The module name and C source of an extension with ``eval(x, out)``.

    Parameters
    ----------
    n_in, n_out : int
        Scalars read and written per configuration.
    body : str
        C statements computing ``out[k]`` from ``in[i]`` for one
        configuration (see :func:`symkin.numeric.c_kernel_body`).
    block_body : str
        The same for a block of :data:`C_BLOCK` configurations
        (see :func:`symkin.numeric.c_block_body`).
    xla_ffi : str, optional
        Also export the kernel as an XLA FFI handler (``xla_handler()``, a
        PyCapsule for ``jax.ffi.register_ffi_target``); the string (jaxlib's
        version) goes into the source, so another jaxlib gets its own
        module. Compile with ``include_dirs=[jax.ffi.include_dir()]``.
    groups : sequence of int, optional
        The lengths of the function's argument groups (``(6, 6, 6)`` for
        ``tau(q, q_dot, q_ddot)``), summing to ``n_in``: also export
        ``call(*parts)``, which returns one configuration's result as a new
        float64 array of ``shape``, or ``NotImplemented`` (no error set)
        unless it gets exactly one exact, aligned, C-contiguous float64
        vector of each group's length. Needs numpy's headers
        (:func:`numpy_include`); without them the module has no ``call``.
        numpy's version goes into the source, so a module cached for
        another numpy is never loaded.
    shape : tuple of int, optional
        The shape of one result (default ``(n_out,)``), for ``call``.

    Returns
    -------
    (name, source) : tuple of str
        ``name`` is ``_symkin_`` and a hash of the source, the flags and the
        Python version: equal inputs give equal names.

    Raises
    ------
    ValueError
        ``groups`` that do not sum to ``n_in``, or a negative ``shape``.

    Examples
    --------
    >>> from symkin.numeric.c_build import C_BLOCK, extension_source
    >>> block = f"    for (int j = 0; j < {C_BLOCK}; j++) out[j] = 2*in[j];"
    >>> name, src = extension_source(1, 1, "    out[0] = 2*in[0];", block)
    >>> name.startswith("_symkin_") and f"PyInit_{name}(void)" in src
    True
    >>> extension_source(1, 1, "    out[0] = 2*in[0];", block)[0] == name
    True
    >>> extension_source(1, 1, "    out[0] = 2*in[0];", block, groups=(1,))[0] != name
    True
    """
    template = _EXT_TEMPLATE.format(n_in=n_in, n_out=n_out, body=body, block_body=block_body,
                                    block=C_BLOCK, modname="@MODNAME@")
    template = _fast_call_prefix(n_in, groups, (n_out,) if shape is None else shape) + template
    if xla_ffi is not None:
        template = f"/* XLA FFI handler for jaxlib {xla_ffi} */\n#define SYMKIN_XLA_FFI 1\n" + template
    digest = hashlib.sha256((template + " ".join(C_FLAGS) + " two-step" + sys.version).encode()).hexdigest()[:16]
    modname = f"_symkin_{digest}"
    return modname, template.replace("@MODNAME@", modname)


def _compile(d: str, dfd: int, modname: str, source: str, include_dirs=()) -> tuple[str, int]:
    """Build ``modname`` and place it in the cache ``dfd``; its name and an open, verified descriptor."""
    cc = compiler()
    if cc is None:
        raise CompileError(f"the C backend needs a C compiler (cc, gcc or clang on PATH, or $CC); {NO_C}")
    remove_stale(dfd)
    try:  # claimed before compiling, so a read-only cache says so at once
        tmp_name, tmp_fd = claim_temporary(dfd)
    except OSError as exc:
        raise CompileError(f"the C cache directory {short_path(d)!r} is not writable ({exc.strerror or exc}); "
                           f"set SYMKIN_CACHE to a writable directory of your own, or {NO_C}") from None
    build = None
    try:
        src, out = modname + ".c", modname + EXT_SUFFIX
        try:
            build = tempfile.mkdtemp(prefix="symkin-build-")  # private (0o700), outside the cache
            with open(os.path.join(build, src), "w", encoding="utf-8") as fh:
                fh.write(source)
        except OSError as exc:
            raise CompileError(f"cannot write the C source to a temporary directory ({tempfile.gettempdir()!r}: "
                               f"{exc.strerror or exc}); set TMPDIR to a writable directory, or {NO_C}") from None
        include = sysconfig.get_paths()["include"]
        include_dirs = [*include_dirs, *([numpy_include()] if numpy_include() else [])]  # the XLA build's too
        obj = modname + ".o"
        steps = ([cc, *C_COMPILE_FLAGS, f"-I{include}", *(f"-I{i}" for i in include_dirs), "-c", src, "-o", obj],
                 [cc, *C_LINK_FLAGS, obj, "-o", out, "-lm"])
        for cmd in steps:
            try:  # relative names in the build directory: the same source gives the same bytes
                p = subprocess.run(cmd, capture_output=True, text=True, cwd=build)
            except OSError as exc:
                raise CompileError(f"cannot run the C compiler {cc!r}: {exc.strerror or exc}; {NO_C}") from None
            if p.returncode != 0:
                break
        if p.returncode != 0:
            hint = (f" (Python headers missing in {include}: install the python3-dev package)"
                    if "Python.h" in p.stderr else "")
            raise CompileError(f"C compilation failed{hint} ({cc} {C_FLAGS[0]} ...): {p.stderr.strip()[:2000]}")
        try:
            with open(os.path.join(build, out), "rb") as fh:
                data = fh.read()
        except OSError:
            data = b""
        if not data:
            raise CompileError(f"the C compiler {cc!r} reported success but wrote no module")
        digest = hashlib.sha256(data).hexdigest()
        if os.fstat(tmp_fd).st_nlink == 0:  # a compile of over an hour: another process took it for stale
            os.close(tmp_fd)
            tmp_fd = None
            tmp_name, tmp_fd = claim_temporary(dfd)
        write_all(tmp_fd, data)
        os.close(tmp_fd)
        tmp_fd = None
        name = place(dfd, modname, tmp_name, digest)
        write_record(dfd, modname, f"{digest}  {name}\n")
        fd = open_in(dfd, name)
        try:
            same = hashlib.sha256(read_all(fd)).hexdigest() == digest  # only this user can write here
        except BaseException:
            os.close(fd)
            raise
        if not same:
            os.close(fd)
            raise CompileError(f"the module just written to the C cache {short_path(d)!r} changed before it was "
                               f"loaded; is another process of yours writing there?")
        return name, fd
    except OSError as exc:
        raise CompileError(f"cannot write to the C cache directory {short_path(d)!r}: {exc.strerror or exc}; "
                           f"set SYMKIN_CACHE to a writable directory of your own, or {NO_C}") from None
    finally:
        if tmp_fd is not None:
            os.close(tmp_fd)
        unlink_quietly(dfd, tmp_name)
        if build is not None:
            shutil.rmtree(build, ignore_errors=True)


#: Compiles are logged here at INFO (the module, its size, the seconds taken): a first use on a machine can take
#: seconds to tens of seconds for a long closed form, every later one loads from the cache.
log = logging.getLogger(__name__)

_LOADED: dict = {}
_LOCKS: dict = {}
_LOCKS_GUARD = threading.Lock()
_PROC_NAMES_USED: set = set()


def load_extension(modname: str, source: str, directory=None, include_dirs=()):
    """Import the compiled extension ``modname``, building and caching it if needed.

    A cached file is imported only if its SHA-256 matches its record;
    anything else (no record, a truncated, empty or foreign file) is rebuilt
    under a new name. Safe from several threads and processes at once. A
    compile is logged at INFO on :data:`log` before it starts and when it
    ends (with the seconds taken): a first use on a machine can take tens
    of seconds for a long closed form, a load from the cache milliseconds.

    Parameters
    ----------
    modname, source : str
        As returned by :func:`extension_source`.
    directory : str, optional
        The cache directory (default: :func:`cache_dir`).
    include_dirs : sequence of str, optional
        Further header directories for the compiler (the XLA FFI headers);
        numpy's (:func:`numpy_include`) is always added.

    Returns
    -------
    module
        The extension module (loaded once per process and directory).

    Raises
    ------
    CompileError
        No compiler, a failed compilation, an unsafe or unwritable cache
        directory, or a module that does not load; one message saying what
        to do.

    Examples
    --------
    >>> import os, tempfile
    >>> from symkin.numeric.c_build import C_BLOCK, compiler, extension_source, load_extension
    >>> block = f"    for (int j = 0; j < {C_BLOCK}; j++) out[j] = 2*in[j];"
    >>> name, src = extension_source(1, 1, "    out[0] = 2*in[0];", block)
    >>> d = os.path.join(tempfile.mkdtemp(), "cache")
    >>> if compiler():
    ...     import array
    ...     out = array.array("d", [0.0])
    ...     load_extension(name, src, d).eval(array.array("d", [1.5]), out)
    ...     assert out[0] == 3.0 and os.path.exists(os.path.join(d, name + ".sha256"))
    """
    d, dfd = open_cache(directory)
    try:
        key = (d, modname)
        with _LOCKS_GUARD:
            lock = _LOCKS.setdefault(key, threading.Lock())
        with lock:
            if key in _LOADED:
                return _LOADED[key]
            found = verified(dfd, modname)
            if found is None:
                log.info("compiling C module %s (%d lines of C; once per machine, cached afterwards) ...",
                         modname, source.count("\n"))
                start = time.perf_counter()
                found = _compile(d, dfd, modname, source, include_dirs)
                log.info("compiled %s in %.1f s", modname, time.perf_counter() - start)
            name, fd = found
            try:
                # libgomp reads its settings when it is first loaded (with the first
                # compiled module). Its default busy-wait after a parallel loop steals a
                # core from the caller on small machines and in Jupyter; passive waiting
                # costs nothing measurable here. A user's own setting is respected.
                os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
                module = load_open_file(modname, fd, os.path.join(d, name))
            finally:
                os.close(fd)
            _LOADED[key] = module
            return module
    finally:
        os.close(dfd)
