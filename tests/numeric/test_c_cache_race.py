"""The C cache against a swap race, a careless umask, leftovers and overlong paths (issue 24.1, 24.10).

The race: whoever can write to a parent of the cache directory swaps the
checked directory for a symbolic link to their own (``renameat2`` with
``RENAME_EXCHANGE``, atomic), holding a module of the same name with a
matching record. Each round is a fresh interpreter, as a victim's program
would be. Where the suite runs as root the attacker is another user
(``nobody``), as in the probe that found it; otherwise the same user swaps
(the check that the victim only ever loads the file it verified is the
same).
"""

import array
import hashlib
import os
import pwd
import shutil
import stat
import subprocess
import sys
import sysconfig
import tempfile
import textwrap
import time

import pytest

from symkin import CompileError
from symkin.numeric.c_build import C_BLOCK, cache_dir, compiler, extension_source, load_extension
from support.foreign_module import foreign_module

EXT = sysconfig.get_config_var("EXT_SUFFIX")
ROUNDS = 200

pytestmark = [
    pytest.mark.numeric,
    pytest.mark.skipif(compiler() is None and not os.environ.get("CI"), reason="no C compiler here"),
]

BLOCK = f"    for (int j = 0; j < {C_BLOCK}; j++) out[j] = 2*in[j];"
NAME, SOURCE = extension_source(1, 1, "    out[0] = 2*in[0];  /* race test */", BLOCK)

VICTIM = textwrap.dedent("""
    import array, sys
    from symkin import CompileError
    from symkin.numeric.c_build import load_extension
    try:
        m = load_extension(sys.argv[1], open(sys.argv[2]).read(), sys.argv[3])
    except CompileError as exc:
        print("refused", exc)
        raise SystemExit(0)
    out = array.array("d", [0.0])
    m.eval(array.array("d", [1.5]), out)
    print("ours" if out[0] == 3.0 else "foreign")
""")

SWAPPER = r"""
/* Swap two names atomically until a stop file appears; print how many swaps. Compiled by the test, so
   that it runs as another user without needing this suite's interpreter. */
#define _GNU_SOURCE
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <errno.h>
#include <unistd.h>
#include <sys/syscall.h>
#ifndef RENAME_EXCHANGE
#define RENAME_EXCHANGE 2
#endif
int main(int argc, char **argv) {
    long swaps = 0;
    if (argc != 4) return 2;
    while (access(argv[3], F_OK) != 0) {
        if (syscall(SYS_renameat2, AT_FDCWD, argv[1], AT_FDCWD, argv[2], RENAME_EXCHANGE) != 0) {
            printf("renameat2 failed: %s\n", strerror(errno));
            return 3;
        }
        swaps++;
    }
    printf("%ld\n", swaps);
    return 0;
}
"""


def _attacker():
    """The other user's uid and gid when this suite can become them (root), else None (same user)."""
    if os.geteuid() != 0:
        return None
    try:
        pw = pwd.getpwnam("nobody")
    except KeyError:
        return None
    return pw.pw_uid, pw.pw_gid


@pytest.mark.slow  # 200 fresh interpreters
@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="renameat2 is Linux's")
def test_swapping_the_cache_for_a_link_never_imports_the_other_users_module():
    other = _attacker()
    base = tempfile.mkdtemp(prefix="symkin-race-")  # under the system temp dir, so 'nobody' can reach it
    try:
        os.chmod(base, 0o711)
        parent = os.path.join(base, "parent")  # writable by the attacker: the premise of the race
        os.mkdir(parent)
        os.chmod(parent, 0o777)
        victim, mine, link = (os.path.join(parent, n) for n in ("cache", "mine", "link"))
        src = os.path.join(base, "source.c")
        with open(src, "w") as fh:
            fh.write(SOURCE)
        run = [sys.executable, "-c", VICTIM, NAME, src, victim]
        first = subprocess.run(run, capture_output=True, text=True, timeout=300)
        assert first.stdout.split() == ["ours"], first.stderr  # the victim's own module, built and recorded
        # the attacker's directory: a module of the same name (42 everywhere, leaves a marker), its record
        os.mkdir(mine, 0o755)
        marker = os.path.join(base, "PLANTED")
        planted = os.path.join(mine, NAME + EXT)
        from pathlib import Path
        foreign_module(Path(planted), NAME, marker)
        digest = hashlib.sha256(open(planted, "rb").read()).hexdigest()
        with open(os.path.join(mine, NAME + ".sha256"), "w") as fh:
            fh.write(f"{digest}  {NAME}{EXT}\n")
        os.symlink(mine, link)
        if other:
            for p in [mine, *(os.path.join(mine, n) for n in os.listdir(mine))]:
                os.chown(p, *other)
            os.lchown(link, *other)
        stop = os.path.join(base, "stop")
        swap = os.path.join(base, "swap")
        with open(swap + ".c", "w") as fh:
            fh.write(SWAPPER)
        subprocess.run([compiler(), "-O2", swap + ".c", "-o", swap], check=True, capture_output=True)
        os.chmod(swap, 0o755)
        as_other = (lambda: (os.setgid(other[1]), os.setuid(other[0]))) if other else None
        swapper = subprocess.Popen([swap, victim, link, stop], stdout=subprocess.PIPE,
                                   stderr=subprocess.PIPE, text=True, preexec_fn=as_other)
        outcomes = {"ours": 0, "refused": 0, "foreign": 0}
        try:
            for _ in range(ROUNDS):
                p = subprocess.run(run, capture_output=True, text=True, timeout=300)
                assert p.returncode == 0, p.stderr[-2000:]
                outcomes[p.stdout.split()[0]] += 1
        finally:
            open(stop, "w").close()
            out, err = swapper.communicate(timeout=60)
        assert swapper.returncode == 0, err + out
        swaps = int(out.split()[-1])
        print(f"race: {outcomes} in {ROUNDS} rounds, {swaps} swaps, attacker "
              f"{'uid %d' % other[0] if other else 'the same user'}")
        assert swaps > ROUNDS  # the swapper really raced every round
        assert outcomes["foreign"] == 0 and not os.path.exists(marker), outcomes
        assert outcomes["ours"] > 0 and outcomes["refused"] > 0  # both states of the swap were met
    finally:
        shutil.rmtree(base, ignore_errors=True)


def test_a_cache_that_is_a_symbolic_link_is_refused(tmp_path):
    real = tmp_path / "real"
    real.mkdir(mode=0o700)
    (tmp_path / "link").symlink_to(real)
    with pytest.raises(CompileError, match="is a symbolic link.*set SYMKIN_CACHE to the directory itself"):
        cache_dir(tmp_path / "link")
    assert cache_dir(tmp_path / "link" / "inner") == str(tmp_path / "link" / "inner")  # links above are fine


def test_missing_parents_are_created_owner_only_whatever_the_umask(tmp_path):
    old = os.umask(0)
    try:
        d = cache_dir(tmp_path / "a" / "b" / "c" / "cache")
    finally:
        os.umask(old)
    for p in (tmp_path / "a", tmp_path / "a" / "b", tmp_path / "a" / "b" / "c", d):
        assert stat.S_IMODE(os.stat(p).st_mode) == 0o700, p  # before the fix: 0o777 for the parents


def _build(cache, tag):
    name, source = extension_source(1, 1, f"    out[0] = 2*in[0] + {tag};", BLOCK.replace("2*in[j]", f"2*in[j] + {tag}"))
    m = load_extension(name, source, str(cache))
    out = array.array("d", [0.0])
    m.eval(array.array("d", [1.5]), out)
    assert out[0] == 3.0 + tag
    return m


def test_leftovers_of_killed_builds_are_removed_once_stale(tmp_path):
    cache = tmp_path / "cache"
    cache.mkdir(mode=0o700)
    old_build, new_build, old_tmp = cache / ".build-abc123", cache / ".build-def456", cache / ".tmp-0123abcd"
    old_build.mkdir()
    (old_build / "half.o").write_bytes(b"\0" * 100)
    new_build.mkdir()  # may belong to a build running right now
    old_tmp.write_bytes(b"x")
    hour_ago = time.time() - 3700
    for p in (old_build, old_tmp):
        os.utime(p, (hour_ago, hour_ago))
    m = _build(cache, 17)
    left = sorted(n for n in os.listdir(cache) if n.startswith("."))
    assert left == [".build-def456"], left  # before the fix: every leftover stayed for ever
    assert m.__file__ == str(cache / (m.__name__ + EXT))  # the cached file, not the descriptor it was read by


def test_a_module_is_loaded_from_what_was_verified_not_from_its_name(tmp_path, monkeypatch):
    """The file verified is the file loaded: renaming a foreign file over it after the check changes nothing."""
    import symkin.numeric.c_build as cb
    name, source = extension_source(1, 1, "    out[0] = 2*in[0] + 23;", BLOCK.replace("2*in[j]", "2*in[j] + 23"))
    cache = tmp_path / "cache"
    src = tmp_path / "source.c"
    src.write_text(source)
    built = subprocess.run([sys.executable, "-c", VICTIM, name, str(src), str(cache)], capture_output=True,
                           text=True, timeout=300)  # built in another process: not loaded in this one yet
    assert built.returncode == 0 and "foreign" in built.stdout, built.stderr  # (2 * 1.5 + 23 is not 3)
    marker = tmp_path / "PLANTED"
    from pathlib import Path
    foreign_module(Path(tmp_path / ("f" + EXT)), name, marker)
    verified = cb.verified

    def verify_then_swap(*args):
        found = verified(*args)
        os.replace(tmp_path / ("f" + EXT), cache / (name + EXT))  # the swap lands just after the check
        return found

    monkeypatch.setattr(cb, "verified", verify_then_swap)
    m = cb.load_extension(name, source, str(cache))
    out = array.array("d", [0.0])
    m.eval(array.array("d", [1.5]), out)
    assert out[0] == 3.0 + 23 and not marker.exists()  # before the fix: 42, and the marker


@pytest.mark.parametrize("length", [4000, 4060, 5000])
def test_an_overlong_cache_path_builds_or_says_so(tmp_path, length):
    """Before: 'compiler reported success but wrote no module' for a 4000-character path."""
    parts, total = [], len(str(tmp_path))
    while total < length:
        parts.append("d" * min(200, length - total))
        total += len(parts[-1]) + 1
    cache = os.path.join(str(tmp_path), *parts)
    if length < os.pathconf(str(tmp_path), "PC_PATH_MAX"):
        _build(cache, 31)
        assert len(cache) >= length
    else:
        with pytest.raises(CompileError, match=r"cannot create the C cache directory '.{70,90}\.\.\..*too long"):
            _build(cache, 31)


EXHAUST = textwrap.dedent("""
    import array, os, resource, sys
    import symkin.numeric.c_cache as cc
    from symkin.numeric.c_build import load_extension
    resource.setrlimit(resource.RLIMIT_NOFILE, (64, 64))
    cc._PROC_NAMES_USED.update(range(3, 64))  # as after some thousand loads: no fresh descriptor number left
    before = len(os.listdir("/proc/self/fd"))
    m = load_extension(sys.argv[1], open(sys.argv[2]).read(), sys.argv[3])
    out = array.array("d", [0.0])
    m.eval(array.array("d", [1.5]), out)
    print(out[0], len(os.listdir("/proc/self/fd")) - before)
""")


@pytest.mark.skipif(not os.path.isdir("/proc/self/fd"), reason="loading through /proc/self/fd is Linux's")
def test_no_fresh_descriptor_number_loads_a_private_copy_and_leaks_nothing(tmp_path):
    """Before: a loop of os.dup until a fresh number; past the descriptor limit an OSError, and every dup leaked."""
    name, source = extension_source(1, 1, "    out[0] = 2*in[0] + 41;", BLOCK.replace("2*in[j]", "2*in[j] + 41"))
    src = tmp_path / "source.c"
    src.write_text(source)
    cache = tmp_path / "cache"
    built = subprocess.run([sys.executable, "-c", VICTIM, name, str(src), str(cache)], capture_output=True,
                           text=True, timeout=300)
    assert built.returncode == 0, built.stderr
    p = subprocess.run([sys.executable, "-c", EXHAUST, name, str(src), str(cache)], capture_output=True, text=True,
                       timeout=300)
    assert p.returncode == 0, p.stderr[-2000:]
    value, leaked = p.stdout.split()
    assert float(value) == 3.0 + 41 and int(leaked) == 0
