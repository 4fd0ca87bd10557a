"""The C backend's module cache: one checked directory, verified records, loading exactly what was verified.

:mod:`symkin.numeric.c_build` builds extension modules; this module keeps
them. The cache directory (``$SYMKIN_CACHE``, else ``$XDG_CACHE_HOME/symkin``
or ``~/.cache/symkin``; see :func:`cache_dir`) holds, per module,

* ``_symkin_<digest><EXT_SUFFIX>``: the compiled module, named by a hash of
  its C source, the flags and the Python version; a rebuild after a failed
  verification gets a new name ``_symkin_<digest>.<random><EXT_SUFFIX>``,
  so a file some process may have loaded is never written over;
* ``_symkin_<digest>.sha256``: the record ``<sha256>  <file name>`` (the
  format of ``sha256sum``), written after the module.

Nothing is imported unless the file's SHA-256 matches its record: a missing
record, a truncated or empty file or a foreign file under the expected name
is rebuilt, never loaded. No path is looked up twice: the directory is
opened once without following a symbolic link (:func:`open_cache`), its
owner and mode are checked on that open descriptor, and every record and
module is opened relative to it (``dir_fd``, ``O_NOFOLLOW``); the bytes
that are hashed are read from the module's open descriptor, and exactly
that open file is loaded (:func:`load_open_file`: through
``/proc/self/fd``, or a private copy where there is no ``/proc``). Swapping
the directory or a file for a link to someone else's, at any moment,
therefore gives a refusal or this user's own module, never theirs. A new
module is written under a temporary name and reaches its final name by
``os.link`` (which never replaces a file) or a rename to a fresh name
(:func:`place`), and records by ``os.replace``, so any number of processes
and threads may build the same module at once, whatever filesystem the
cache is on. The directory, and every missing parent, is created
owner-only (``0o700``, whatever the umask); one writable by group or
others, owned by another user or itself a symbolic link is refused, since
whoever can write there could replace the code that runs. Build
directories and temporary files left by a killed process are removed when
they are an hour old (:func:`remove_stale`).

Examples
--------
>>> import os, tempfile
>>> from symkin.numeric.c_cache import cache_dir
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
import sysconfig
import tempfile
import threading

from ..errors import CompileError

__all__ = ["EXT_SUFFIX", "STALE_SECONDS", "cache_dir", "open_cache", "verified", "place", "write_record",
           "claim_temporary", "remove_stale", "load_open_file"]

EXT_SUFFIX = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
#: The hint every refusal of the C backend ends with.
NO_C = "use backend='numpy', or backend='c-or-numpy' to fall back to it"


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


def open_cache(path=None) -> tuple[str, int]:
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
        raise CompileError(f"cannot create the C cache directory {short_path(d)!r}: {exc.strerror or exc}; "
                           f"set SYMKIN_CACHE to a directory of your own, or {NO_C}") from None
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


def short_path(d: str, limit: int = 160) -> str:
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
    >>> from symkin.numeric.c_cache import cache_dir
    >>> d = cache_dir(os.path.join(tempfile.mkdtemp(), "cache"))
    >>> oct(os.stat(d).st_mode & 0o777)
    '0o700'
    >>> os.chmod(d, 0o777)
    >>> cache_dir(d)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    symkin.CompileError: the C cache directory '...cache' is writable by group and others (mode 0o777)...chmod go-w ...
    """
    d, fd = open_cache(path)
    os.close(fd)
    return d


def read_all(fd: int) -> bytes:
    """Every byte of the open file ``fd`` from its start."""
    chunks, offset = [], 0
    while True:
        chunk = os.pread(fd, 1 << 20, offset)
        if not chunk:
            return b"".join(chunks)
        chunks.append(chunk)
        offset += len(chunk)


def open_in(dfd: int, name: str, flags=os.O_RDONLY, mode=0o600) -> int:
    """Open ``name`` in the directory ``dfd``, never through a symbolic link."""
    return os.open(name, flags | _NOFOLLOW | _CLOEXEC | _BINARY, mode, dir_fd=dfd)


def _own_regular_file(fd: int) -> bool:
    st = os.fstat(fd)
    return stat.S_ISREG(st.st_mode) and (not hasattr(os, "geteuid") or st.st_uid == os.geteuid())


def sha256_of(dfd: int, name: str) -> str | None:
    """SHA-256 of the regular file ``name`` in ``dfd`` (not through a link), or None."""
    try:
        fd = open_in(dfd, name)
    except OSError:
        return None
    try:
        return hashlib.sha256(read_all(fd)).hexdigest() if _own_regular_file(fd) else None
    finally:
        os.close(fd)


def _record_name(modname):
    return modname + ".sha256"


def verified(dfd: int, modname: str) -> tuple[str, int] | None:
    """The recorded file of ``modname`` and an open descriptor of it, if its bytes match the record.

    The hash is of the bytes read from the returned descriptor, which is
    what gets loaded: nothing is looked up by name after the check.
    """
    try:
        rfd = open_in(dfd, _record_name(modname))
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
    if not re.fullmatch(re.escape(modname) + r"(\.[0-9a-f]{8,32})?" + re.escape(EXT_SUFFIX), name):
        return None  # a record may only name a file of this module, in this directory
    try:
        fd = open_in(dfd, name)
    except OSError:
        return None
    try:
        if _own_regular_file(fd) and hashlib.sha256(read_all(fd)).hexdigest() == digest:
            return name, fd
    except OSError:
        pass
    os.close(fd)
    return None


def claim_temporary(dfd: int) -> tuple[str, int]:
    """A new file ``.tmp-<random>`` in ``dfd``, created exclusively, and its descriptor."""
    while True:
        name = f".tmp-{secrets.token_hex(8)}"
        try:
            return name, open_in(dfd, name, os.O_RDWR | os.O_CREAT | os.O_EXCL, 0o600)
        except FileExistsError:
            continue


def write_all(fd: int, data: bytes):
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view):]


def write_record(dfd: int, modname: str, text: str):
    tmp, fd = claim_temporary(dfd)
    try:
        try:
            write_all(fd, text.encode("ascii"))
        finally:
            os.close(fd)
        os.replace(tmp, _record_name(modname), src_dir_fd=dfd, dst_dir_fd=dfd)
    except BaseException:
        unlink_quietly(dfd, tmp)
        raise


def unlink_quietly(dfd: int, name: str):
    try:
        os.unlink(name, dir_fd=dfd)
    except OSError:
        pass


def place(dfd: int, modname: str, tmp: str, digest: str) -> str:
    """Give the written file ``tmp`` a final name without ever replacing an existing file."""
    primary = modname + EXT_SUFFIX
    try:
        try:
            os.link(tmp, primary, src_dir_fd=dfd, dst_dir_fd=dfd, follow_symlinks=False)
            return primary  # link fails if the name exists: a loaded file is never replaced
        except FileExistsError:
            if sha256_of(dfd, primary) == digest:
                return primary  # another process placed the very same bytes
        except (OSError, NotImplementedError):
            pass  # no hard links here: a fresh random name below
        while True:  # the primary name holds something else (truncated, foreign): a new name
            name = f"{modname}.{secrets.token_hex(8)}{EXT_SUFFIX}"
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
        unlink_quietly(dfd, tmp)


def remove_stale(dfd: int):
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


_PROC_GUARD = threading.Lock()
_PROC_NAMES_USED: set = set()


def _unused_proc_path(fd: int, extra: list) -> str | None:
    """``/proc/self/fd/N`` for a descriptor of the file ``fd`` whose name this process never loaded before.

    The dynamic loader matches a library's name before its file: a name
    loaded before (a descriptor number since reused) would give back that
    earlier library. Where ``fd``'s number was used, one duplicate is taken
    with a number above every one used (``F_DUPFD_CLOEXEC``) and appended to
    ``extra`` for the caller to close. None where there is no
    ``/proc/self/fd``, or no such number is left (the process's descriptor
    limit): the caller then loads a private copy.
    """
    if not os.path.isdir("/proc/self/fd"):
        return None
    import fcntl

    with _PROC_GUARD:  # loads of different modules may run in several threads at once
        n = fd
        if n in _PROC_NAMES_USED:
            try:
                n = fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, max(_PROC_NAMES_USED) + 1)
            except OSError:  # past the descriptor limit
                return None
            extra.append(n)
        _PROC_NAMES_USED.add(n)
    return f"/proc/self/fd/{n}"


def load_open_file(modname: str, fd: int, shown: str):
    """Import the extension ``modname`` from the open file ``fd`` (no name is looked up again)."""
    copy, extra = None, []
    try:
        proc = _unused_proc_path(fd, extra)
        if proc is None:  # no /proc, or no descriptor number left: a private copy of the verified bytes
            try:
                copy = tempfile.mkdtemp(prefix="symkin-load-")
                proc = os.path.join(copy, modname + EXT_SUFFIX)
                with open(proc, "xb") as fh:
                    fh.write(read_all(fd))
            except OSError as exc:
                raise CompileError(f"cannot load the compiled module {shown!r}: no private copy could be written "
                                   f"({exc.strerror or exc}); {NO_C}") from None
        loader = importlib.machinery.ExtensionFileLoader(modname, proc)
        spec = importlib.util.spec_from_file_location(modname, proc, loader=loader)
        module = importlib.util.module_from_spec(spec)
        loader.exec_module(module)
    except ImportError as exc:
        raise CompileError(f"the compiled module {shown!r} does not load: {exc}; {NO_C}") from None
    finally:
        for e in extra:
            os.close(e)
        if copy is not None:
            shutil.rmtree(copy, ignore_errors=True)
    module.__file__ = shown  # where it is cached, not the descriptor it was read through
    return module
