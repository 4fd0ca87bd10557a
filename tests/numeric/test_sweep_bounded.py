"""Sweeps whose memory does not grow with the grid (symkin.numeric.sweep, issue 24 point 8).

Tier 2: chunks are generated lazily and at most a few per worker thread are
in flight, so a ``10^{12}``-point grid stopped after its first chunks runs in
seconds under a memory cap that the old whole-graph ``dask.array`` version
exceeded before any chunk ran; a grid past ``MAX_POINTS`` (``2**63 - 1``,
the flat ``int64`` index) is refused at once with an error naming its size;
and the chunked reductions equal numpy's over the whole grid -- ties to the
first point in grid order, NaN and ``±inf`` left out of the extremes --
whatever order the chunks come back in, on threads, on Dask's synchronous
scheduler and on a ``distributed`` client.
"""

import json
import os
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

from symkin.errors import InputError
from symkin.numeric.sweep import IN_FLIGHT_PER_THREAD, MAX_POINTS, _configurations, sweep

pytestmark = pytest.mark.numeric


def _f(q):
    """A cheap scalar over the grid, with ties, zeros of both signs, NaN and ±inf in it."""
    v = np.round(np.sin(q[:, 0]) * np.cos(2 * q[:, 1]), 1) * (q[:, 2] if q.shape[1] > 2 else 1.0)
    v[(q[:, 0] == q[:, 1])] = np.nan
    v[np.isclose(q[:, 0] + q[:, 1], 1.5)] = np.inf
    v[np.isclose(q[:, 0] - q[:, 1], 1.5)] = -np.inf
    return v


def _reference(grid, fixed, below, edges, n=None):
    """The in-memory answer (the first ``n`` points in grid order): what :func:`sweep` must give exactly."""
    Q = np.stack(np.meshgrid(*grid, indexing="ij"), axis=-1).reshape(-1, len(grid))
    full = np.empty((len(Q), len(fixed)))
    full[:, [j for j, v in enumerate(fixed) if v is None]] = Q
    for j, v in enumerate(fixed):
        if v is not None:
            full[:, j] = v
    full = full[:n]
    m = _f(full)
    ok = np.isfinite(m)
    lo = int(np.argmin(np.where(ok, m, np.inf))) if ok.any() else 0
    hi = int(np.argmax(np.where(ok, m, -np.inf))) if ok.any() else 0
    return dict(count=len(full), min=m[lo] if ok.any() else np.inf, max=m[hi] if ok.any() else -np.inf,
                argmin=full[lo], argmax=full[hi], below=int(np.count_nonzero(m <= below)),
                hist=np.histogram(m[ok], bins=edges)[0])


def _check(r, ref):
    assert r.count == ref["count"]
    assert r.min == ref["min"] and r.max == ref["max"]
    np.testing.assert_array_equal(r.argmin, ref["argmin"])
    np.testing.assert_array_equal(r.argmax, ref["argmax"])
    assert r.below == ref["below"]
    np.testing.assert_array_equal(r.histogram[0], ref["hist"])


GRID = [np.linspace(0, 3, 23), np.linspace(0, 3, 19), np.array([-1.0, 0.0, 2.0])]
FIXED = [None, 0.25, None, None]
EDGES = np.linspace(-1, 1, 9)


@pytest.mark.parametrize("chunk", [1, 7, 64, 5000])
def test_threads_equal_the_in_memory_answer_whatever_the_order_chunks_return(chunk):
    grid = GRID[:2]
    r = sweep(_f, grid, below=0.0, bins=EDGES, chunk=chunk)
    _check(r, _reference(grid, [None, None], 0.0, EDGES))
    assert r.complete and r.chunks == -(-23 * 19 // chunk)


def test_sync_scheduler_and_fixed_coordinates():
    import dask

    with dask.config.set(scheduler="sync"):
        r = sweep(_f, GRID, fixed=FIXED, below=0.1, bins=EDGES, chunk=11)
    _check(r, _reference(GRID, FIXED, 0.1, EDGES))


def test_no_finite_value_and_all_ties():
    nan = sweep(lambda q: np.full(len(q), np.nan), GRID[:2], chunk=10, below=0.0)
    assert (nan.count, nan.min, nan.max, nan.below) == (23 * 19, np.inf, -np.inf, 0)
    np.testing.assert_array_equal(nan.argmin, [0.0, 0.0])    # the grid's first point, as before
    flat = sweep(lambda q: np.zeros(len(q)), GRID[:2], chunk=3)
    np.testing.assert_array_equal(flat.argmin, [0.0, 0.0])
    np.testing.assert_array_equal(flat.argmax, [0.0, 0.0])
    signed = sweep(lambda q: np.where(q[:, 0] > 1, 0.0, -0.0), GRID[:2], chunk=5)   # -0.0 == 0.0: the first
    np.testing.assert_array_equal(signed.argmin, [0.0, 0.0])
    assert np.signbit(signed.min)


def test_max_chunks_is_the_grid_prefix():
    grid = GRID[:2]
    r = sweep(_f, grid, below=0.0, bins=EDGES, chunk=13, max_chunks=5)
    _check(r, _reference(grid, [None, None], 0.0, EDGES, n=65))
    assert (r.chunks, r.complete) == (5, False)
    whole = sweep(_f, grid, chunk=13, max_chunks=10**9)
    assert whole.complete and whole.count == 23 * 19
    with pytest.raises(ValueError, match="max_chunks must be a positive int or None"):
        sweep(_f, grid, max_chunks=0)


def test_progress_reports_each_chunk_and_stops_a_huge_sweep_by_raising():
    seen = []
    sweep(_f, GRID[:2], chunk=100, progress=lambda done, total: seen.append((done, total)))
    assert seen == [(i, 5) for i in range(1, 6)]

    calls, lock = [0], threading.Lock()

    def counted(q):
        with lock:
            calls[0] += 1
        return q[:, 0] + q[:, 1]

    class Enough(Exception):
        pass

    def stop(done, total):
        assert total == 10**12 // 1000
        if done == 3:
            raise Enough

    import dask

    axis = np.linspace(0, 1, 10**6)
    t = time.perf_counter()
    with pytest.raises(Enough), dask.config.set(scheduler="threads"):   # here, whatever client may be current
        sweep(counted, [axis, axis], chunk=1000, progress=stop)
    assert time.perf_counter() - t < 30
    threads = int(dask.config.get("num_workers", None) or os.cpu_count())
    assert calls[0] <= 3 + IN_FLIGHT_PER_THREAD * threads   # back-pressure: only the window was ever submitted


def test_grids_past_max_points_are_refused_at_once():
    assert MAX_POINTS == 2**63 - 1
    t = time.perf_counter()
    with pytest.raises(InputError, match=r"the grid has 10\^21 points .* more than symkin.numeric.sweep.MAX_POINTS "
                                         r"= 2\*\*63 - 1"):
        sweep(lambda q: q[:, 0], [np.arange(10.0)] * 21)
    with pytest.raises(ValueError, match=r"the grid has 9.2e\+18 points \(9223372036854775808 = 2 × 2 × "):
        sweep(lambda q: q[:, 0], [np.arange(2.0)] * 63)     # 2**63 = MAX_POINTS + 1
    assert time.perf_counter() - t < 2
    # exactly MAX_POINTS: accepted, its first chunk evaluated, its last point decoded
    shape = (49, 73, 127, 337, 92737, 649657)
    axes = [np.arange(float(n)) for n in shape]
    r = sweep(lambda q: q.sum(axis=1), axes, chunk=1000, max_chunks=1)
    assert (r.count, r.complete, r.min) == (1000, False, 0.0)
    last = _configurations(np.array([MAX_POINTS - 1]), axes, shape, [None] * 6)[0]
    np.testing.assert_array_equal(last, np.array(shape) - 1.0)


@pytest.mark.slow  # starts an in-process distributed client
def test_distributed_client_equals_the_in_memory_answer():
    import distributed

    with distributed.Client(processes=False, n_workers=2, threads_per_worker=1, dashboard_address=None) as client:
        grid = GRID[:2]
        r = sweep(_f, grid, below=0.0, bins=EDGES, chunk=9, client=client)
        _check(r, _reference(grid, [None, None], 0.0, EDGES))
        part = sweep(_f, grid, below=0.0, bins=EDGES, chunk=9, client=client, max_chunks=4)
        _check(part, _reference(grid, [None, None], 0.0, EDGES, n=36))
        again = sweep(_f, grid, below=0.0, bins=EDGES, chunk=9)        # the current client, found by Dask
        _check(again, _reference(grid, [None, None], 0.0, EDGES))
        deadline = time.monotonic() + 10       # futures are released through the client's event loop
        while client.futures and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not client.futures                                      # nothing left behind on the cluster


# ---------------------------------------------------------------------------
# A 10^12-point grid under a memory cap, in a child process
# ---------------------------------------------------------------------------

CAP_MB = 1536  # the old version needed ~1.8 GB (and rising) before its first chunk; this one ~150 MB in all

CHILD = textwrap.dedent("""
    import json, resource, sys, time
    cap = int(sys.argv[1]) << 20
    resource.setrlimit(resource.RLIMIT_AS, (cap, cap))   # set here, before any import: no preexec_fn in a threaded parent
    import numpy as np
    import distributed
    from symkin.numeric.sweep import sweep, memory_mb

    N, CHUNK, STOP = 10**6, 1 << 16, 4
    axis = np.arange(N, dtype=float)          # a point's coordinates are its indices: a chunk knows where it is

    def f(q):
        return np.abs(np.sin(q[:, 0]) * np.cos(q[:, 1]))

    def stop_after_the_first_chunks(values, q):   # works with any sweep(): stops from inside the work itself
        if q[0, 0] * N + q[0, 1] >= STOP * CHUNK:
            raise RuntimeError("enough")
        return values

    out = {}
    for name in ("threads", "client"):
        client = (distributed.Client(processes=False, n_workers=1, threads_per_worker=2, dashboard_address=None)
                  if name == "client" else None)
        c0, t0 = time.process_time(), time.perf_counter()
        try:
            sweep(f, [axis, axis], measure=stop_after_the_first_chunks, chunk=CHUNK, client=client)
            stopped = False
        except RuntimeError as exc:
            stopped = str(exc) == "enough"
        r = sweep(f, [axis, axis], chunk=CHUNK, client=client, max_chunks=STOP)
        out[name] = dict(stopped=stopped, count=r.count, chunks=r.chunks, complete=r.complete,
                         cpu_s=time.process_time() - c0, wall_s=time.perf_counter() - t0)
        if client is not None:
            client.close()
    out["peak_mb"] = memory_mb()[1]
    out["ru_maxrss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(json.dumps(out))
""")


@pytest.mark.slow  # a child process with Dask and a distributed client under an address-space cap
def test_a_10_to_the_12_grid_stopped_after_its_first_chunks_runs_under_a_memory_cap(tmp_path):
    script = tmp_path / "capped_sweep.py"
    script.write_text(CHILD)
    env = dict(os.environ, MALLOC_ARENA_MAX="2", OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1",
               DASK_NUM_WORKERS="2")   # address space, not memory, is capped: keep thread arenas and pools few
    t = time.perf_counter()
    try:
        proc = subprocess.run([sys.executable, str(script), str(CAP_MB)], capture_output=True, text=True, env=env,
                              timeout=240)
    except subprocess.TimeoutExpired:
        pytest.fail(f"a 10^12-point sweep stopped after 4 chunks did not finish in 240 s under {CAP_MB} MB")
    wall = time.perf_counter() - t
    assert proc.returncode == 0, f"under {CAP_MB} MB of address space:\n{proc.stderr[-3000:]}"
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    print(f"\n10^12 grid, 4 chunks of 65536, cap {CAP_MB} MB: {json.dumps(out)}; child wall {wall:.1f} s")
    for name in ("threads", "client"):
        run = out[name]
        assert run["stopped"], name
        assert (run["count"], run["chunks"], run["complete"]) == (4 << 16, 4, False), name
        assert run["wall_s"] < 60, name
    assert out["peak_mb"] < 600    # a few chunks (a 65536-point chunk is ~10 MB of work), not the grid's 10^12
