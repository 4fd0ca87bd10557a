"""Building, caching and verifying the C backend's extension modules.

:func:`symkin.lambdify` with ``backend="c"`` prints a small CPython extension
(:func:`extension_source`) and asks :func:`load_extension` for it. The cache
directory (``$SYMKIN_CACHE``, else ``$XDG_CACHE_HOME/symkin`` or
``~/.cache/symkin``; see :func:`cache_dir`) holds, per module,

* ``_symkin_<digest><EXT_SUFFIX>``: the compiled module, named by a hash of
  its C source, the flags and the Python version; a rebuild after a failed
  verification gets a new name ``_symkin_<digest>.<random><EXT_SUFFIX>``,
  so a file some process may have loaded is never written over;
* ``_symkin_<digest>.sha256``: the record ``<sha256>  <file name>`` (the
  format of ``sha256sum``), written after the module.

Nothing is imported unless the file's SHA-256 matches its record: a missing
record, a truncated or empty file or a foreign file under the expected name
is rebuilt, never loaded. No path is looked up twice: the directory is
opened once without following a symbolic link, its owner and mode are
checked on that open descriptor, and every record and module is opened
relative to it (``dir_fd``, ``O_NOFOLLOW``); the bytes that are hashed are
read from the module's open descriptor, and exactly that open file is loaded
(through ``/proc/self/fd``, or a private copy where there is no ``/proc``).
Swapping the directory or a file for a link to someone else's, at any
moment, therefore gives a refusal or this user's own module, never theirs.
Builds happen in a private temporary directory; the result is written into
the cache under a temporary name and reaches its final name by ``os.link``
(which never replaces a file) or a rename to a fresh name, and records by
``os.replace``, so any number of processes and threads may build the same
module at once, whatever filesystem the cache is on. The directory, and
every missing parent, is created owner-only (``0o700``, whatever the
umask); one writable by group or others, owned by another user or itself a
symbolic link is refused, since whoever can write there could replace the
code that runs. Build directories and temporary files left by a killed
process are removed when they are an hour old.

Examples
--------
>>> import os, tempfile
>>> from symkin.numeric.c_build import cache_dir
>>> d = cache_dir(os.path.join(tempfile.mkdtemp(), "cache"))
>>> oct(os.stat(d).st_mode & 0o777)
'0o700'
"""

from __future__ import annotations

import hashlib
import importlib.machinery
import importlib.util
import os
import re
import secrets
import shutil
import stat
import subprocess
import sys
import sysconfig
import tempfile
import threading

from ..errors import CompileError, SymkinError

__all__ = ["CompileError", "C_FLAGS", "C_BLOCK", "compiler", "cache_dir", "extension_source", "load_extension"]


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

_EXT = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
_NO_C = "use backend='numpy', or backend='c-or-numpy' to fall back to it"

_EXT_TEMPLATE = r"""
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#define N_IN {n_in}
#define N_OUT {n_out}

#define BLOCK {block}

static inline void kernel(const double *restrict in, double *restrict out) {{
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
#ifdef SYMKIN_XLA_FFI
    {{"xla_handler", xla_capsule, METH_NOARGS, "the kernel as an XLA FFI handler (a PyCapsule)"}},
#endif
    {{NULL, NULL, 0, NULL}}
}};

static struct PyModuleDef module = {{PyModuleDef_HEAD_INIT, "{modname}", NULL, -1, methods}};

PyMODINIT_FUNC PyInit_{modname}(void) {{ return PyModule_Create(&module); }}
"""


# ---------------------------------------------------------------------------
# Compiler and cache directory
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


def _default_cache() -> str:
    return os.environ.get("SYMKIN_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"), "symkin")


_NOFOLLOW = getattr(os, "O_NOFOLLOW", 0)
_CLOEXEC = getattr(os, "O_CLOEXEC", 0)
_DIRECTORY = getattr(os, "O_DIRECTORY", 0)
_BINARY = getattr(os, "O_BINARY", 0)
#: Seconds after which a build directory or temporary file in the cache is
#: taken to be left by a killed process and removed.
STALE_SECONDS = 3600


def _make_private_dirs(d: str):
    """Create ``d`` and every missing parent with mode 0o700, whatever the umask."""
    missing = []
    head = d
    while head and not os.path.lexists(head):
        missing.append(head)
        parent = os.path.dirname(head)
        if parent == head:
            break
        head = parent
    for p in reversed(missing):
        try:
            os.mkdir(p, 0o700)  # the umask can only take bits away from 0o700
        except FileExistsError:
            pass


def _open_cache(path=None) -> tuple[str, int]:
    """The cache directory's absolute path and an open descriptor of it, checked on the descriptor."""
    d = os.path.abspath(os.path.expanduser(os.fspath(path if path is not None else _default_cache())))
    try:
        _make_private_dirs(d)
        fd = os.open(d, os.O_RDONLY | _DIRECTORY | _NOFOLLOW | _CLOEXEC)
    except OSError as exc:
        if os.path.islink(d):
            raise CompileError(f"the C cache directory {d!r} is a symbolic link, which could be re-pointed to "
                               f"someone else's code at any moment; set SYMKIN_CACHE to the directory itself"
                               ) from None
        if os.path.lexists(d) and not os.path.isdir(d):
            raise CompileError(f"the C cache path {d!r} is not a directory; set SYMKIN_CACHE to a directory"
                               ) from None
        raise CompileError(f"cannot create the C cache directory {_short(d)!r}: {exc.strerror or exc}; "
                           f"set SYMKIN_CACHE to a directory of your own, or {_NO_C}") from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISDIR(st.st_mode):
            raise CompileError(f"the C cache path {d!r} is not a directory; set SYMKIN_CACHE to a directory")
        uid = os.geteuid() if hasattr(os, "geteuid") else None
        if uid is not None and st.st_uid != uid:
            raise CompileError(f"the C cache directory {d!r} belongs to uid {st.st_uid}, not to you (uid {uid}), "
                               f"who could replace the code it holds; set SYMKIN_CACHE to a directory of your own")
        if st.st_mode & 0o022:
            who = " and ".join(w for w, bit in (("group", 0o020), ("others", 0o002)) if st.st_mode & bit)
            raise CompileError(f"the C cache directory {d!r} is writable by {who} (mode "
                               f"{oct(st.st_mode & 0o7777)}), who could replace the code it holds; fix: "
                               f"chmod go-w {d!r}, or set SYMKIN_CACHE to a private directory")
    except BaseException:
        os.close(fd)
        raise
    return d, fd


def _short(d: str, limit: int = 160) -> str:
    """A path cut in the middle for a message (a 4000-character path would hide the message)."""
    return d if len(d) <= limit else d[:limit // 2] + "..." + d[-limit // 2:]


def cache_dir(path=None) -> str:
    """The C backend's cache directory, created owner-only and checked.

    Parameters
    ----------
    path : str, optional
        The directory; by default ``$SYMKIN_CACHE``, else
        ``$XDG_CACHE_HOME/symkin`` or ``~/.cache/symkin``.

    Returns
    -------
    str
        Its absolute path. A missing directory, and every missing parent, is
        created with mode ``0o700`` (whatever the umask); an existing one is
        used as it is if it is safe.

    Raises
    ------
    CompileError
        If the directory cannot be created, is not a directory, is a
        symbolic link, belongs to another user or is writable by its group
        or by others (anyone who can write there could replace the compiled
        code that runs). The message names the directory and the fix.

    Notes
    -----
    The check is made on the open directory, not on its name; the builds
    (:func:`load_extension`) work from that open descriptor, so a directory
    swapped after the check is never used.

    Examples
    --------
    >>> import os, tempfile
    >>> from symkin.numeric.c_build import cache_dir
    >>> d = cache_dir(os.path.join(tempfile.mkdtemp(), "cache"))
    >>> oct(os.stat(d).st_mode & 0o777)
    '0o700'
    >>> os.chmod(d, 0o777)
    >>> cache_dir(d)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    symkin.CompileError: the C cache directory '...cache' is writable by group and others (mode 0o777)...chmod go-w ...
    """
    d, fd = _open_cache(path)
    os.close(fd)
    return d


# ---------------------------------------------------------------------------
# Source, verification, build
# ---------------------------------------------------------------------------

def extension_source(n_in: int, n_out: int, body: str, block_body: str, xla_ffi: str | None = None
                     ) -> tuple[str, str]:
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

    Returns
    -------
    (name, source) : tuple of str
        ``name`` is ``_symkin_`` and a hash of the source, the flags and the
        Python version: equal inputs give equal names.

    Examples
    --------
    >>> from symkin.numeric.c_build import C_BLOCK, extension_source
    >>> block = f"    for (int j = 0; j < {C_BLOCK}; j++) out[j] = 2*in[j];"
    >>> name, src = extension_source(1, 1, "    out[0] = 2*in[0];", block)
    >>> name.startswith("_symkin_") and f"PyInit_{name}(void)" in src
    True
    >>> extension_source(1, 1, "    out[0] = 2*in[0];", block)[0] == name
    True
    """
    template = _EXT_TEMPLATE.format(n_in=n_in, n_out=n_out, body=body, block_body=block_body,
                                    block=C_BLOCK, modname="@MODNAME@")
    if xla_ffi is not None:
        template = f"/* XLA FFI handler for jaxlib {xla_ffi} */\n#define SYMKIN_XLA_FFI 1\n" + template
    digest = hashlib.sha256((template + " ".join(C_FLAGS) + " two-step" + sys.version).encode()).hexdigest()[:16]
    modname = f"_symkin_{digest}"
    return modname, template.replace("@MODNAME@", modname)


def _read_all(fd: int) -> bytes:
    """Every byte of the open file ``fd`` from its start."""
    chunks, offset = [], 0
    while True:
        chunk = os.pread(fd, 1 << 20, offset)
        if not chunk:
            return b"".join(chunks)
        chunks.append(chunk)
        offset += len(chunk)


def _open_in(dfd: int, name: str, flags=os.O_RDONLY, mode=0o600) -> int:
    """Open ``name`` in the directory ``dfd``, never through a symbolic link."""
    return os.open(name, flags | _NOFOLLOW | _CLOEXEC | _BINARY, mode, dir_fd=dfd)


def _own_regular_file(fd: int) -> bool:
    st = os.fstat(fd)
    return stat.S_ISREG(st.st_mode) and (not hasattr(os, "geteuid") or st.st_uid == os.geteuid())


def _sha256_of(dfd: int, name: str) -> str | None:
    """SHA-256 of the regular file ``name`` in ``dfd`` (not through a link), or None."""
    try:
        fd = _open_in(dfd, name)
    except OSError:
        return None
    try:
        return hashlib.sha256(_read_all(fd)).hexdigest() if _own_regular_file(fd) else None
    finally:
        os.close(fd)


def _record_name(modname):
    return modname + ".sha256"


def _verified(dfd: int, modname: str) -> tuple[str, int] | None:
    """The recorded file of ``modname`` and an open descriptor of it, if its bytes match the record.

    The hash is of the bytes read from the returned descriptor, which is
    what gets loaded: nothing is looked up by name after the check.
    """
    try:
        rfd = _open_in(dfd, _record_name(modname))
    except OSError:
        return None
    try:
        if not _own_regular_file(rfd):
            return None
        fields = os.pread(rfd, 4096, 0).decode("ascii").split()
    except (OSError, ValueError):
        return None
    finally:
        os.close(rfd)
    if len(fields) != 2 or not re.fullmatch(r"[0-9a-f]{64}", fields[0]):
        return None
    digest, name = fields
    if not re.fullmatch(re.escape(modname) + r"(\.[0-9a-f]{8,32})?" + re.escape(_EXT), name):
        return None  # a record may only name a file of this module, in this directory
    try:
        fd = _open_in(dfd, name)
    except OSError:
        return None
    try:
        if _own_regular_file(fd) and hashlib.sha256(_read_all(fd)).hexdigest() == digest:
            return name, fd
    except OSError:
        pass
    os.close(fd)
    return None


def _temporary_in(dfd: int) -> tuple[str, int]:
    """A new file ``.tmp-<random>`` in ``dfd``, created exclusively, and its descriptor."""
    while True:
        name = f".tmp-{secrets.token_hex(8)}"
        try:
            return name, _open_in(dfd, name, os.O_RDWR | os.O_CREAT | os.O_EXCL, 0o600)
        except FileExistsError:
            continue


def _write_fd(fd: int, data: bytes):
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view):]


def _write_record(dfd: int, modname: str, text: str):
    tmp, fd = _temporary_in(dfd)
    try:
        try:
            _write_fd(fd, text.encode("ascii"))
        finally:
            os.close(fd)
        os.replace(tmp, _record_name(modname), src_dir_fd=dfd, dst_dir_fd=dfd)
    except BaseException:
        _unlink_quietly(dfd, tmp)
        raise


def _unlink_quietly(dfd: int, name: str):
    try:
        os.unlink(name, dir_fd=dfd)
    except OSError:
        pass


def _place(dfd: int, modname: str, tmp: str, digest: str) -> str:
    """Give the written file ``tmp`` a final name without ever replacing an existing file."""
    primary = modname + _EXT
    try:
        try:
            os.link(tmp, primary, src_dir_fd=dfd, dst_dir_fd=dfd, follow_symlinks=False)
            return primary  # link fails if the name exists: a loaded file is never replaced
        except FileExistsError:
            if _sha256_of(dfd, primary) == digest:
                return primary  # another process placed the very same bytes
        except (OSError, NotImplementedError):
            pass  # no hard links here: a fresh random name below
        while True:  # the primary name holds something else (truncated, foreign): a new name
            name = f"{modname}.{secrets.token_hex(8)}{_EXT}"
            try:
                os.link(tmp, name, src_dir_fd=dfd, dst_dir_fd=dfd, follow_symlinks=False)
                return name
            except FileExistsError:
                continue
            except (OSError, NotImplementedError):
                try:
                    os.stat(name, dir_fd=dfd, follow_symlinks=False)
                    continue
                except FileNotFoundError:
                    os.rename(tmp, name, src_dir_fd=dfd, dst_dir_fd=dfd)
                    return name
    finally:
        _unlink_quietly(dfd, tmp)


def _remove_stale(dfd: int):
    """Remove build directories and temporary files that a killed process left, once an hour old."""
    import time
    now = time.time()
    try:
        entries = list(os.scandir(dfd))
    except OSError:
        return
    for entry in entries:
        if not entry.name.startswith((".build-", ".tmp-")):
            continue
        try:
            st = entry.stat(follow_symlinks=False)
            if now - st.st_mtime < STALE_SECONDS:
                continue
            if stat.S_ISDIR(st.st_mode):
                shutil.rmtree(entry.name, dir_fd=dfd, ignore_errors=True)
            else:
                os.unlink(entry.name, dir_fd=dfd)
        except OSError:
            pass


def _compile(d: str, dfd: int, modname: str, source: str, include_dirs=()) -> tuple[str, int]:
    """Build ``modname`` and place it in the cache ``dfd``; its name and an open, verified descriptor."""
    cc = compiler()
    if cc is None:
        raise CompileError(f"the C backend needs a C compiler (cc, gcc or clang on PATH, or $CC); {_NO_C}")
    _remove_stale(dfd)
    try:  # claimed before compiling, so a read-only cache says so at once
        tmp_name, tmp_fd = _temporary_in(dfd)
    except OSError as exc:
        raise CompileError(f"the C cache directory {_short(d)!r} is not writable ({exc.strerror or exc}); "
                           f"set SYMKIN_CACHE to a writable directory of your own, or {_NO_C}") from None
    build = None
    try:
        build = tempfile.mkdtemp(prefix="symkin-build-")  # private (0o700), outside the cache
        src, out = modname + ".c", modname + _EXT
        with open(os.path.join(build, src), "w", encoding="utf-8") as fh:
            fh.write(source)
        include = sysconfig.get_paths()["include"]
        obj = modname + ".o"
        steps = ([cc, *C_COMPILE_FLAGS, f"-I{include}", *(f"-I{i}" for i in include_dirs), "-c", src, "-o", obj],
                 [cc, *C_LINK_FLAGS, obj, "-o", out, "-lm"])
        for cmd in steps:
            try:  # relative names in the build directory: the same source gives the same bytes
                p = subprocess.run(cmd, capture_output=True, text=True, cwd=build)
            except OSError as exc:
                raise CompileError(f"cannot run the C compiler {cc!r}: {exc.strerror or exc}; {_NO_C}") from None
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
        _write_fd(tmp_fd, data)
        os.close(tmp_fd)
        tmp_fd = None
        name = _place(dfd, modname, tmp_name, digest)
        _write_record(dfd, modname, f"{digest}  {name}\n")
        fd = _open_in(dfd, name)
        if hashlib.sha256(_read_all(fd)).hexdigest() != digest:  # only this user can write here
            os.close(fd)
            raise CompileError(f"the module just written to the C cache {_short(d)!r} changed before it was "
                               f"loaded; is another process of yours writing there?")
        return name, fd
    except OSError as exc:
        raise CompileError(f"cannot write to the C cache directory {_short(d)!r}: {exc.strerror or exc}; "
                           f"set SYMKIN_CACHE to a writable directory of your own, or {_NO_C}") from None
    finally:
        if tmp_fd is not None:
            os.close(tmp_fd)
        _unlink_quietly(dfd, tmp_name)
        if build is not None:
            shutil.rmtree(build, ignore_errors=True)


_LOADED: dict = {}
_LOCKS: dict = {}
_LOCKS_GUARD = threading.Lock()
_PROC_NAMES_USED: set = set()


def _unused_proc_path(fd: int, extra: list) -> str | None:
    """``/proc/self/fd/N`` for a descriptor of the file ``fd`` whose name this process never loaded before.

    The dynamic loader matches a library's name before its file: a name
    loaded before (a descriptor number since reused) would give back that
    earlier library. Duplicates of ``fd`` are taken until a fresh number
    comes up; the extra ones are appended to ``extra`` for the caller to
    close. None where there is no ``/proc/self/fd``.
    """
    if not os.path.isdir("/proc/self/fd"):
        return None
    n = fd
    with _LOCKS_GUARD:  # loads of different modules may run in several threads at once
        while f"/proc/self/fd/{n}" in _PROC_NAMES_USED:
            n = os.dup(fd)
            extra.append(n)
        path = f"/proc/self/fd/{n}"
        _PROC_NAMES_USED.add(path)
    return path


def _load_open_file(modname: str, fd: int, shown: str):
    """Import the extension ``modname`` from the open file ``fd`` (no name is looked up again)."""
    copy, extra = None, []
    proc = _unused_proc_path(fd, extra)
    if proc is None:  # no /proc: load a private copy of the verified bytes
        copy = tempfile.mkdtemp(prefix="symkin-load-")
        proc = os.path.join(copy, modname + _EXT)
        with open(proc, "xb") as fh:
            fh.write(_read_all(fd))
    try:
        loader = importlib.machinery.ExtensionFileLoader(modname, proc)
        spec = importlib.util.spec_from_file_location(modname, proc, loader=loader)
        module = importlib.util.module_from_spec(spec)
        loader.exec_module(module)
    except ImportError as exc:
        raise CompileError(f"the compiled module {shown!r} does not load: {exc}; {_NO_C}") from None
    finally:
        for e in extra:
            os.close(e)
        if copy is not None:
            shutil.rmtree(copy, ignore_errors=True)
    module.__file__ = shown  # where it is cached, not the descriptor it was read through
    return module


def load_extension(modname: str, source: str, directory=None, include_dirs=()):
    """Import the compiled extension ``modname``, building and caching it if needed.

    A cached file is imported only if its SHA-256 matches its record;
    anything else (no record, a truncated, empty or foreign file) is rebuilt
    under a new name. Safe from several threads and processes at once.

    Parameters
    ----------
    modname, source : str
        As returned by :func:`extension_source`.
    directory : str, optional
        The cache directory (default: :func:`cache_dir`).
    include_dirs : sequence of str, optional
        Further header directories for the compiler (the XLA FFI headers).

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
    d, dfd = _open_cache(directory)
    try:
        key = (d, modname)
        with _LOCKS_GUARD:
            lock = _LOCKS.setdefault(key, threading.Lock())
        with lock:
            if key in _LOADED:
                return _LOADED[key]
            name, fd = _verified(dfd, modname) or _compile(d, dfd, modname, source, include_dirs)
            try:
                # libgomp reads its settings when it is first loaded (with the first
                # compiled module). Its default busy-wait after a parallel loop steals a
                # core from the caller on small machines and in Jupyter; passive waiting
                # costs nothing measurable here. A user's own setting is respected.
                os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
                module = _load_open_file(modname, fd, os.path.join(d, name))
            finally:
                os.close(fd)
            _LOADED[key] = module
            return module
    finally:
        os.close(dfd)
