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

from ..errors import CompileError, InputError
from .c_template import EXT_TEMPLATE as _EXT_TEMPLATE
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
        raise InputError(f"argument groups {groups} must be positive lengths summing to {n_in}, "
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
    InputError
        ``groups`` that do not sum to ``n_in``, or a negative ``shape``
        (a ``ValueError`` too).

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
