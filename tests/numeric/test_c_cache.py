"""The C backend's module cache: verified imports, safe directories, concurrent and failing builds.

Every scenario that loads a cached module runs in a fresh interpreter
(``_run``), so a corrupt file that would crash (SIGBUS) kills that process,
not the test session, and no module loaded here hides what a new process
would find in the cache.
"""

import hashlib
import json
import os
import stat
import subprocess
import sys
import sysconfig
import tempfile
import textwrap

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import CompileError
from symkin.numeric.c_build import cache_dir, compiler
from support.foreign_module import foreign_module

EXT = sysconfig.get_config_var("EXT_SUFFIX")

pytestmark = [
    pytest.mark.numeric,
    pytest.mark.slow,  # builds C modules in fresh interpreters, 4 processes at a time
    pytest.mark.skipif(compiler() is None and not os.environ.get("CI"), reason="no C compiler here"),
]

SCRIPT = textwrap.dedent("""
    import json, sys
    import numpy as np, sympy as sp, symkin
    from symkin.numeric import c_available
    x, y = sp.symbols("x y")
    f = symkin.lambdify([(x, y)], sp.Matrix([sp.cos(x) * y, 3 * sp.sin(x) + {k}]), backend="{backend}")
    file = getattr(getattr(f, "_module", None), "__file__", None)  # the module file imported, for the checks
    print(json.dumps({{"available": c_available(), "value": f(np.array([0.5, 2.0])).tolist(),
                      "backend": f.backend, "reason": getattr(f, "fallback_reason", None), "file": file}}))
""")


def _expected(k):
    return [np.cos(0.5) * 2.0, 3 * np.sin(0.5) + k]


def _env(cache, **extra):
    env = dict(os.environ, SYMKIN_CACHE=str(cache))
    env.update(extra)
    return env


def _run(cache, k=1, backend="c", code=None, env=None, timeout=300):
    code = code or SCRIPT.format(k=k, backend=backend)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout,
                          env=env or _env(cache))


def _ok(p, k=1, available=True):
    assert p.returncode == 0, f"rc={p.returncode}\n{p.stderr[-3000:]}"
    res = json.loads(p.stdout.strip().splitlines()[-1])
    assert res["available"] is available and res["backend"] == "c"
    assert np.allclose(res["value"], _expected(k), atol=1e-12, rtol=0)
    return res


def _modname(file):
    return os.path.basename(file).split(".")[0]


def _modules(cache, modname=""):
    return sorted(n for n in os.listdir(cache) if n.endswith(EXT) and n.startswith(modname))


def _record(cache, modname):
    digest, name = open(os.path.join(cache, modname + ".sha256")).read().split()
    return digest, name


def _sha(path):
    return hashlib.sha256(open(path, "rb").read()).hexdigest()


def _check_consistent(cache):
    """Every record names an existing module with the recorded hash; no temporary files are left."""
    names = os.listdir(cache)
    assert not [n for n in names if n.startswith((".build-", ".tmp-"))], names
    for rec in (n for n in names if n.endswith(".sha256")):
        digest, name = open(os.path.join(cache, rec)).read().split()
        assert name.startswith(rec[:-len(".sha256")]) and _sha(os.path.join(cache, name)) == digest


# ---------------------------------------------------------------------------
# The suite's own cache; the directory's permissions
# ---------------------------------------------------------------------------

def test_suite_uses_a_fresh_private_cache(symkin_cache):
    assert os.environ["SYMKIN_CACHE"] == str(symkin_cache)
    home = os.path.join(os.path.expanduser("~"), ".cache", "symkin")
    assert not os.path.abspath(str(symkin_cache)).startswith(home)
    x = sp.Symbol("x")
    f = symkin.lambdify([x], sp.cos(x) + 0.125, backend="c")
    assert abs(float(f(0.0)) - 1.125) < 1e-15
    assert cache_dir() == str(symkin_cache)
    assert stat.S_IMODE(os.stat(symkin_cache).st_mode) == 0o700
    assert _modules(symkin_cache)
    _check_consistent(symkin_cache)


def test_cache_directory_created_owner_only_with_a_record(tmp_path):
    cache = tmp_path / "a" / "b" / "cache"
    res = _ok(_run(cache))
    assert res["reason"] is None
    assert stat.S_IMODE(os.stat(cache).st_mode) == 0o700
    modname = _modname(res["file"])
    digest, name = _record(cache, modname)  # sha256sum format: "<hash>  <file>"
    assert os.path.dirname(res["file"]) == str(cache)
    assert _modules(cache, modname) == [name] == [os.path.basename(res["file"])] and _sha(cache / name) == digest
    _check_consistent(cache)


@pytest.mark.parametrize("mode", [0o777, 0o770, 0o702, 0o1777, 0o720])
def test_cache_writable_by_others_is_refused(tmp_path, monkeypatch, mode):
    cache = tmp_path / "shared"
    cache.mkdir()
    os.chmod(cache, mode)
    monkeypatch.setenv("SYMKIN_CACHE", str(cache))
    x = sp.Symbol("x")
    with pytest.raises(CompileError, match=r"writable by .*chmod go-w") as exc:
        symkin.lambdify([x], sp.cos(x) + 7, backend="c")
    assert str(cache) in str(exc.value) and exc.value.__cause__ is None
    f = symkin.lambdify([x], sp.cos(x) + 7, backend="c-or-numpy")  # asked to fall back: numpy
    assert f.backend == "numpy" and "writable by" in f.fallback_reason and float(f(0.0)) == 8.0
    assert os.listdir(cache) == []  # nothing written into the unsafe directory
    os.chmod(cache, 0o700)
    assert symkin.lambdify([x], sp.cos(x) + 7, backend="c").backend == "c"


@pytest.mark.skipif(not hasattr(os, "geteuid") or os.geteuid() != 0, reason="chown to another user needs root")
def test_cache_owned_by_another_user_is_refused(tmp_path, monkeypatch):
    cache = tmp_path / "theirs"
    cache.mkdir(mode=0o755)
    os.chown(cache, 65534, 65534)
    monkeypatch.setenv("SYMKIN_CACHE", str(cache))
    x = sp.Symbol("x")
    with pytest.raises(CompileError, match="belongs to uid 65534"):
        symkin.lambdify([x], sp.cos(x) + 9, backend="c")


def test_cache_path_that_is_a_file_gives_one_error(tmp_path, monkeypatch):
    (tmp_path / "file").write_text("not a directory")
    monkeypatch.setenv("SYMKIN_CACHE", str(tmp_path / "file" / "cache"))
    x = sp.Symbol("x")
    with pytest.raises(CompileError, match="cannot create the C cache directory"):
        symkin.lambdify([x], sp.cos(x) + 10, backend="c")


# ---------------------------------------------------------------------------
# Truncated, empty, foreign and redirected files
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("size", [1000, 0])
def test_truncated_or_empty_module_is_rebuilt_under_a_new_name(tmp_path, size):
    cache = tmp_path / "cache"
    _ok(_run(cache))
    bad = {}
    for path in [cache / n for n in _modules(cache)]:  # this function's module and c_available()'s
        bad[path] = path.read_bytes()[:size]
        path.write_bytes(bad[path])  # as a crash or a full disk leaves it
    res = _ok(_run(cache))  # before the fix: "Bus error" (1000 bytes) or "ImportError: file too short" (empty)
    name = os.path.basename(res["file"])
    modname = _modname(name)
    assert cache / (modname + EXT) in bad
    assert all(p.read_bytes() == b for p, b in bad.items())  # not written over (they may be loaded somewhere)
    digest, new = _record(cache, modname)
    assert new == name != modname + EXT and _sha(cache / new) == digest
    assert os.path.basename(_ok(_run(cache))["file"]) == new  # the repair lasts: the next process uses it
    assert len(_modules(cache)) == 4
    _check_consistent(cache)


@pytest.mark.parametrize("record", ["none", "mismatch", "outside"])
def test_foreign_module_under_the_expected_name_is_never_imported(tmp_path, record):
    probe = tmp_path / "probe"
    name = os.path.basename(_ok(_run(probe, k=5), k=5)["file"])  # learn the content-addressed name
    modname = _modname(name)
    cache = tmp_path / "cache"
    cache.mkdir(mode=0o700)
    marker = tmp_path / "PLANTED"
    foreign_module(cache / name, modname, marker)
    planted = (cache / name).read_bytes()
    if record == "mismatch":  # a record, but of other bytes
        (cache / f"{modname}.sha256").write_text(f"{'0' * 64}  {name}\n")
    elif record == "outside":  # a record naming a file elsewhere, with its right hash
        outside = tmp_path / name
        outside.write_bytes(planted)
        (cache / f"{modname}.sha256").write_text(f"{_sha(outside)}  ../{name}\n")
    res = _ok(_run(cache, k=5), k=5)
    assert not marker.exists(), "the planted module was imported"
    assert (cache / name).read_bytes() == planted
    digest, new = _record(cache, modname)
    assert new != name and new == os.path.basename(res["file"]) and _sha(cache / new) == digest


def test_symlinked_module_is_not_followed(tmp_path):
    cache = tmp_path / "cache"
    name = os.path.basename(_ok(_run(cache, k=6), k=6)["file"])
    target = tmp_path / "elsewhere.so"
    os.replace(cache / name, target)
    os.symlink(target, cache / name)  # same bytes, so the same hash: but the link could be re-pointed
    new = os.path.basename(_ok(_run(cache, k=6), k=6)["file"])
    assert (new, new) == _record(cache, _modname(name))[1:] * 2
    assert new != name and not os.path.islink(cache / new) and _sha(cache / new) == _record(cache, _modname(name))[0]


# ---------------------------------------------------------------------------
# Concurrent builds
# ---------------------------------------------------------------------------

CONCURRENT = textwrap.dedent("""
    import json, sys, threading
    import numpy as np, sympy as sp, symkin
    x, = symkin.coordinates("x")
    expr = sp.Matrix([sp.sin(x) * {tag} + sp.cos(k * x) ** 2 + k for k in range({n})])
    want = np.sin(0.5) * {tag} + np.cos(np.arange({n}) * 0.5) ** 2 + np.arange({n})
    errors = []
    def work():
        try:
            f = symkin.lambdify([x], expr, backend="c")
            assert np.allclose(f(np.array([0.5]))[0], want, atol=1e-12), "wrong values"
        except Exception as exc:  # noqa: BLE001 - report it
            errors.append(repr(exc))
    threads = [threading.Thread(target=work) for _ in range({threads})]
    [t.start() for t in threads]
    [t.join() for t in threads]
    print(json.dumps(errors))
""")


def _build_concurrently(cache, processes, threads, tag, n):
    code = CONCURRENT.format(tag=tag, threads=threads, n=n)
    procs = [subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, env=_env(cache)) for _ in range(processes)]
    for p in procs:
        out, err = p.communicate(timeout=600)
        assert p.returncode == 0, f"a builder died with rc={p.returncode} (SIGSEGV is -11, SIGBUS -7)\n{err[-2000:]}"
        assert json.loads(out.strip().splitlines()[-1]) == []
    _check_consistent(cache)
    assert 1 <= len(_modules(cache)) <= processes
    _ok(_run(cache, k=1), k=1)  # and a later process still gets a good module


def _other_filesystem_than_tmp():
    """A fresh directory on a tmpfs (/dev/shm) when that is another filesystem than the temp dir, else skip."""
    shm = "/dev/shm"
    if not os.path.isdir(shm) or not os.access(shm, os.W_OK):
        pytest.skip("no writable /dev/shm (tmpfs) here")
    if os.stat(shm).st_dev == os.stat(tempfile.gettempdir()).st_dev:
        pytest.skip(f"/dev/shm and {tempfile.gettempdir()} are on the same filesystem here")
    return tempfile.mkdtemp(prefix="symkin-test-", dir=shm)


@pytest.mark.parametrize("where", ["tmp", "other-filesystem"])
def test_four_processes_build_the_same_function_into_a_fresh_cache(tmp_path, where):
    base = str(tmp_path) if where == "tmp" else _other_filesystem_than_tmp()
    try:
        _build_concurrently(os.path.join(base, "fresh"), processes=4, threads=1, tag=3, n=12)
    finally:
        if where != "tmp":
            subprocess.run(["rm", "-rf", base], check=False)


def test_cache_on_another_filesystem_than_tmp_with_threads_and_processes():
    """Before the fix: ``shutil.move`` copied over a loaded ``.so`` and killed a builder (SIGSEGV/SIGBUS)."""
    base = _other_filesystem_than_tmp()
    try:
        _build_concurrently(os.path.join(base, "cache"), processes=2, threads=8, tag=4, n=40)  # n: a long build
    finally:
        subprocess.run(["rm", "-rf", base], check=False)


# ---------------------------------------------------------------------------
# No compiler, a failing compiler, a read-only cache: one clear error, or numpy if asked
# ---------------------------------------------------------------------------

def _one_clear_error(p, message):
    assert p.returncode == 1
    assert p.stderr.count("Traceback") == 1 and "During handling" not in p.stderr
    assert "distutils" not in p.stderr and "setuptools" not in p.stderr
    assert f"CompileError: {message}" in p.stderr.strip().splitlines()[-1]


def test_no_compiler_gives_one_clear_error_or_falls_back(tmp_path):
    empty = tmp_path / "bin"
    empty.mkdir()
    env = _env(tmp_path / "cache", PATH=str(empty), CC="")
    _one_clear_error(_run(None, k=11, env=env), "the C backend needs a C compiler")
    p = _run(None, k=11, backend="c-or-numpy", env=env)
    assert p.returncode == 0, p.stderr
    res = json.loads(p.stdout)
    assert res["available"] is False and res["backend"] == "numpy" and "needs a C compiler" in res["reason"]
    assert np.allclose(res["value"], _expected(11), atol=1e-12)


def test_failing_compiler_gives_one_clear_error(tmp_path):
    _one_clear_error(_run(None, k=12, env=_env(tmp_path / "cache", CC="false")), "C compilation failed")


def test_no_compiler_in_process(tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path))
    monkeypatch.delenv("CC", raising=False)
    monkeypatch.setenv("SYMKIN_CACHE", str(tmp_path / "cache"))
    x = sp.Symbol("x")
    with pytest.raises(CompileError, match="needs a C compiler") as exc:
        symkin.lambdify([x], sp.sin(x) + 13, backend="c")
    assert exc.value.__cause__ is None and exc.value.__context__ is None
    f = symkin.lambdify([x], sp.sin(x) + 13, backend="c-or-numpy")
    assert f.backend == "numpy" and f(0.0) == 13.0 and "needs a C compiler" in f.fallback_reason


def _run_read_only(cache, k, backend="c"):
    """Run SCRIPT with ``cache`` read-only: chmod for a user, a read-only bind mount for root."""
    code = SCRIPT.format(k=k, backend=backend)
    if os.geteuid() != 0:
        os.chmod(cache, 0o500)
        try:
            return _run(cache, code=code)
        finally:
            os.chmod(cache, 0o700)
    sh = ('mount --bind "$D" "$D" && mount -o remount,bind,ro "$D" || { echo MOUNT-FAILED; exit 97; }; '
          'exec "$PY" -c "$CODE"')
    p = subprocess.run(["unshare", "-m", "sh", "-c", sh], capture_output=True, text=True, timeout=300,
                       env=_env(cache, D=str(cache), PY=sys.executable, CODE=code))
    if p.returncode == 97 and "MOUNT-FAILED" in p.stdout or "unshare failed" in p.stderr:
        pytest.skip("root ignores file modes, and a read-only bind mount (unshare -m) is not allowed here")
    return p


def test_read_only_cache(tmp_path):
    if os.geteuid() == 0 and not os.path.exists("/usr/bin/unshare") and not os.path.exists("/bin/unshare"):
        pytest.skip("root ignores file modes and unshare is missing")
    cache = tmp_path / "cache"
    cache.mkdir(mode=0o700)
    # empty: nothing can be built, so one clear error, or numpy if asked
    _one_clear_error(_run_read_only(cache, k=14), f"the C cache directory '{cache}' is not writable")
    p = _run_read_only(cache, k=14, backend="c-or-numpy")
    assert p.returncode == 0, p.stderr
    res = json.loads(p.stdout)
    assert res["backend"] == "numpy" and "not writable" in res["reason"]
    assert np.allclose(res["value"], _expected(14), atol=1e-12)
    # holding a verified build: a read-only cache still serves it
    _ok(_run(cache, k=15), k=15)
    _ok(_run_read_only(cache, k=15), k=15)
