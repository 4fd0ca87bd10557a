"""The C source of the backend's extension modules: :func:`symkin.numeric.c_build.extension_source` fills it in.

``eval(x, out)`` (a batch, blocked and in parallel), ``eval_cols(out, n,
*columns)`` (strided columns, read in place), ``call(*parts)`` (one
configuration as its argument groups, the result allocated with numpy's C
API) and, with ``SYMKIN_XLA_FFI``, the kernel as an XLA FFI handler. The
text is part of each module's hash: any change here builds new modules.
"""

EXT_TEMPLATE = r"""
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
