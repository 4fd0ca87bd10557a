r"""Sweeps larger than memory: a compiled function over a grid, chunk by chunk on Dask, reduced on the fly.

:func:`sweep` evaluates ``f`` (any symkin numeric function: numpy or C
backend) at every point of a Cartesian grid of configurations -- ``10^8``
to ``10^{12}`` of them if need be -- without ever holding them. The grid is
cut into chunks of consecutive flat indices; a Python generator yields the
chunks' ``(start, stop)`` bounds one at a time, and at most a few chunks
per worker thread are in flight at once (back-pressure): a new chunk is
submitted only when one has come back. Each task turns its bounds into its
own configurations (the flat indices unravelled over the grid's axes, on
the worker), evaluates ``f`` on them as one batch, measures one number per
configuration (``|det J|``, the manipulability, a condition number) and
returns only what the reductions need (minimum and maximum with where they
are, a histogram, the count below a threshold), which the client folds into
the running result as it arrives. Peak memory, on the client as on each
worker, is a few chunks whatever the grid's size: the client never holds a
task graph, a list of futures or an index array proportional to the grid.

With a ``distributed.Client`` the chunks run on its workers -- a local
cluster or, unchanged, a real one; without one, on Dask's default
scheduler (the current ``distributed`` client if there is one, else local
threads). ``max_chunks`` stops after the grid's first chunks (a trial run to
time a sweep), ``progress(done, total)`` reports each chunk (and stops the
sweep by raising). A grid has at most :data:`MAX_POINTS` points (flat
indices are ``int64``); a larger one is refused up front.

Needs the ``dask`` extra (``pip install 'symkin[dask]'``); importing symkin
does not import Dask.

References
----------
Ghosal, lecture 19 (singular configurations: where ``det J = 0``).

Examples
--------
>>> import numpy as np
>>> from symkin import robots
>>> from symkin.numeric.sweep import sweep
>>> arm = robots.planar_2r(numeric=True)
>>> J = arm.jacobian(task="position").lambdify()
>>> grid = [np.linspace(-np.pi, np.pi, 101), np.linspace(-np.pi, np.pi, 101)]
>>> r = sweep(J, grid, measure=lambda M, q: np.abs(np.linalg.det(M[..., :2, :])), below=1e-9, chunk=2000)
>>> r.count, r.below                                   # θ_2 = -π, 0, π: 3 rows of 101
(10201, 303)
>>> round(r.max, 6), round(float(r.argmax[1]), 4)      # |l_1 l_2 sin θ_2| is largest at θ_2 = ±π/2
(1.0, -1.5708)
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field

import numpy as np
from ..errors import InputError

__all__ = ["MAX_POINTS", "SweepResult", "sweep", "memory_mb"]

#: The most points a grid may have: ``2**63 - 1``, the largest ``int64``. Every point is
#: named by its flat index in grid order, an ``int64`` (what ``numpy.unravel_index`` takes).
MAX_POINTS = int(np.iinfo(np.int64).max)

#: Chunks in flight per worker thread: enough to keep a worker busy while results travel back.
IN_FLIGHT_PER_THREAD = 3


@dataclass
class SweepResult:
    """What :func:`sweep` kept of a grid: reductions of one number per configuration.

    Attributes
    ----------
    count : int
        Configurations evaluated.
    min, max : float
        Extreme measured values.
    argmin, argmax : ndarray
        The configurations where they occur (the first such in grid order).
    below : int or None
        How many configurations measured ``≤ below`` (e.g. the singular mask's size).
    histogram : (counts, edges) or None
        Of the measured values, for the ``bins`` asked for.
    chunks : int
        Chunks evaluated (all the grid's unless ``max_chunks`` stopped the sweep).
    complete : bool
        Whether the whole grid was evaluated (``False`` after ``max_chunks``:
        the reductions are then over the grid's first ``count`` points).
    """

    count: int
    min: float
    max: float
    argmin: np.ndarray
    argmax: np.ndarray
    below: int | None = None
    histogram: tuple | None = None
    chunks: int = 0
    extra: dict = field(default_factory=dict)
    complete: bool = True


def _configurations(index, axes, shape, fixed):
    """The grid points with flat indices ``index`` as a ``(k, n)`` batch (fixed coordinates filled in)."""
    cols = np.unravel_index(index, shape)
    q = np.empty(index.shape + (len(fixed),))
    it = iter(zip(axes, cols))
    for j, value in enumerate(fixed):
        if value is None:
            a, c = next(it)
            q[..., j] = a[c]
        else:
            q[..., j] = value
    return q


def _block(index, f, measure, axes, shape, fixed, below, edges):
    """One chunk: evaluate, measure, reduce to a small record array (the only thing kept)."""
    q = _configurations(index, axes, shape, fixed)
    m = _one_number_each(measure(f(q), q), measure, len(index))
    ok = np.isfinite(m)
    lo = int(np.argmin(np.where(ok, m, np.inf))) if ok.any() else 0
    hi = int(np.argmax(np.where(ok, m, -np.inf))) if ok.any() else 0
    rec = np.zeros(1, dtype=_record(len(edges) - 1))
    rec["count"] = len(index)
    rec["min"], rec["max"] = (m[lo], m[hi]) if ok.any() else (np.inf, -np.inf)
    rec["imin"], rec["imax"] = index[lo], index[hi]
    rec["below"] = int(np.count_nonzero(m <= below)) if below is not None else 0
    if len(edges) > 1:
        rec["hist"][0] = np.histogram(m[ok], bins=edges)[0]
    return rec


def _one_number_each(values, measure, k: int) -> np.ndarray:
    """The measured values of a chunk of ``k`` configurations as shape ``(k,)``, or an error saying what ``measure=`` must be."""
    try:
        m = np.asarray(values, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(f"the measure returned something that is not numbers ({exc}); measure(values, Q) must "
                         f"return one number per configuration") from None
    if m.shape in ((k,), (k, 1)) or (k == 1 and m.size == 1):
        return m.reshape(k)
    each = m.shape[1:] if m.shape[:1] == (k,) else m.shape
    if measure is _identity:
        raise InputError(f"f gives a value of shape {each} per configuration, and a sweep keeps one number per "
                         f"configuration: pass measure=, a function measure(values, Q) -> shape (k,) for values of "
                         f"shape (k,) + {each} and Q of shape (k, n), e.g. measure=lambda J, q: "
                         f"np.abs(np.linalg.det(J)) for a square Jacobian")
    raise InputError(f"measure returned shape {m.shape} for a chunk of {k} configurations; it must return one "
                     f"number per configuration, shape ({k},)")


def _record(bins: int) -> np.dtype:
    """The record a chunk comes back as: its count, extremes and where, count below, histogram of ``bins`` bins."""
    return np.dtype([("count", "i8"), ("min", "f8"), ("max", "f8"), ("imin", "i8"), ("imax", "i8"),
                     ("below", "i8"), ("hist", "i8", (max(bins, 1),))])


def _identity(values, q):
    """The default measure: the function's values themselves (a scalar ``f``)."""
    return values


def _chunk_task(start, stop, static):
    """One task: the chunk of flat indices ``[start, stop)``, built here on the worker, evaluated and reduced."""
    return _block(np.arange(start, stop, dtype=np.int64), *static)


def _bounds(total: int, chunk: int, n: int) -> Iterator[tuple[int, int]]:
    """The first ``n`` chunks' ``(start, stop)``, lazily: nothing proportional to the grid is ever built."""
    for i in range(n):
        yield i * chunk, min((i + 1) * chunk, total)


class _Fold:
    """The running reduction of chunk records, whatever order they arrive in.

    Ties go to the smaller flat index, so the result is the one a pass in
    grid order gives: the first configuration reaching the extreme.
    """

    def __init__(self, bins: int):
        self.count = self.below = self.chunks = 0
        self.hist = np.zeros(max(bins, 1), dtype=np.int64)
        self.min, self.max = (np.inf, -1), (-np.inf, -1)   # (value, flat index); index -1: nothing yet

    def add(self, rec) -> None:
        (r,) = rec
        self.count += int(r["count"])
        self.below += int(r["below"])
        self.hist += r["hist"]
        self.chunks += 1
        lo, hi = (float(r["min"]), int(r["imin"])), (float(r["max"]), int(r["imax"]))
        if self.min[1] < 0 or lo[0] < self.min[0] or (lo[0] == self.min[0] and lo[1] < self.min[1]):
            self.min = lo
        if self.max[1] < 0 or hi[0] > self.max[0] or (hi[0] == self.max[0] and hi[1] < self.max[1]):
            self.max = hi


class _Inline:
    """An executor that runs each task as it is submitted (Dask's synchronous scheduler, for debugging)."""

    _max_workers = 1

    def submit(self, fn, *args):
        from concurrent.futures import Future

        fut = Future()
        try:
            fut.set_result(fn(*args))
        except Exception as exc:  # handed to the caller through the future, as a pool would
            fut.set_exception(exc)
        return fut

    def shutdown(self, **kwargs):
        pass


class _Threads:
    """Chunks on a pool of threads here (or inline): what runs them when there is no ``distributed`` client."""

    def __init__(self, pool):
        import concurrent.futures

        self.pool, self.cf = pool, concurrent.futures

    def share(self, static):
        return static

    def submit(self, fn, *args):
        return self.pool.submit(fn, *args)

    def wait(self, pending):
        return self.cf.wait(pending, return_when=self.cf.FIRST_COMPLETED)

    def threads(self) -> int:
        return self.pool._max_workers

    def cancel(self, pending):
        for fut in pending:
            fut.cancel()

    def close(self):
        self.pool.shutdown(wait=True, cancel_futures=True)


class _Cluster:
    """Chunks on a ``distributed.Client``'s workers."""

    def __init__(self, client):
        import distributed

        self.client, self.distributed = client, distributed

    def share(self, static):   # shipped once to every worker, not once per task
        return self.client.scatter([static], broadcast=True, hash=False)[0]

    def submit(self, fn, *args):
        return self.client.submit(fn, *args, pure=False)

    def wait(self, pending):
        return self.distributed.wait(pending, return_when="FIRST_COMPLETED")

    def threads(self) -> int:   # workers may come and go: asked again now and then
        return sum(self.client.nthreads().values())

    def cancel(self, pending):
        if pending:
            self.client.cancel(list(pending))

    def close(self):
        pass


def _runner(client):
    """What runs the chunks: ``client``'s cluster, else Dask's default (a current client, sync, or threads)."""
    if client is not None:
        return _Cluster(client)
    import dask
    from dask.base import get_scheduler
    from dask.local import get_sync

    scheduler = get_scheduler()
    owner = getattr(scheduler, "__self__", None)   # the current distributed client's .get
    if owner is not None and hasattr(owner, "scatter") and hasattr(owner, "nthreads"):
        return _Cluster(owner)
    if scheduler is get_sync:
        return _Threads(_Inline())
    from concurrent.futures import ThreadPoolExecutor

    from dask.system import CPU_COUNT

    return _Threads(ThreadPoolExecutor(int(dask.config.get("num_workers", None) or CPU_COUNT),
                                       thread_name_prefix="symkin-sweep"))


def sweep(f: Callable, grid: Sequence, *, measure: Callable | None = None, fixed: Sequence | None = None,
          below: float | None = None, bins=None, chunk: int = 1 << 16, client=None,
          max_chunks: int | None = None, progress: Callable | None = None) -> SweepResult:
    r"""Evaluate ``f`` over the Cartesian product of ``grid``, ``chunk`` configurations at a time, and reduce.

    Parameters
    ----------
    f : callable
        A batch-first numeric function of one configuration argument
        (``f(Q)`` with ``Q`` of shape ``(k, n)``), e.g. ``J.lambdify()``.
    grid : sequence of 1-D arrays
        One axis per free coordinate, in order; the grid has
        ``Π len(axis)`` points, which need not fit in memory.
    measure : callable, optional
        ``measure(values, Q)`` → one number per configuration (shape
        ``(k,)``) from ``f``'s values (shape ``(k,) + f.shape``) and the
        configurations ``Q`` (shape ``(k, n)``). Default: ``values``
        themselves, for a scalar ``f``; a vector or matrix ``f`` (a
        Jacobian) needs one (``lambda J, Q: np.abs(np.linalg.det(J))``),
        and without it the sweep stops at the first chunk with an
        :class:`symkin.InputError` saying so (a sweep keeps reductions of
        one number per configuration, never the values themselves).
    fixed : sequence, optional
        The full configuration with ``None`` where a grid axis goes and a
        number where a coordinate is held (default: every coordinate on the grid).
    below : float, optional
        Count the configurations measuring ``≤ below`` (a singular mask).
    bins : array of edges, optional
        A histogram of the measured values.
    chunk : int
        Configurations per task: memory per worker is a few chunks, and so
        is the client's (at most ``3 ×`` the workers' threads in flight).
    client : distributed.Client, optional
        Run on its workers (default: Dask's default scheduler -- the current
        ``distributed`` client if there is one, the synchronous scheduler if
        configured, else a pool of Dask's ``num_workers`` threads here).
    max_chunks : int, optional
        Evaluate only the grid's first ``max_chunks`` chunks (its first
        ``max_chunks × chunk`` points in grid order) and return their
        reductions, with ``complete=False`` if the grid had more: a trial
        run, to time a sweep or check a measure before the whole grid.
    progress : callable, optional
        ``progress(done, total)`` after each chunk is folded in (``total``:
        the chunks this call evaluates). An exception it raises stops the
        sweep (chunks in flight are cancelled) and propagates.

    Returns
    -------
    SweepResult

    Raises
    ------
    ValueError
        For an empty grid, a grid of more than :data:`MAX_POINTS` points, a
        non-positive chunk or ``max_chunks``, ``fixed`` whose ``None``
        count differs from the number of grid axes, or a measure (or a
        vector ``f`` without one) that does not give one number per
        configuration (all :class:`symkin.InputError`).
    ImportError
        Without Dask, naming the extra.

    Examples
    --------
    The first 3 chunks of a ``10^{12}``-point grid, in the time and memory of 3 chunks:

    >>> import numpy as np
    >>> from symkin.numeric.sweep import sweep
    >>> axis = np.linspace(0.0, 1.0, 10**6)
    >>> seen = []
    >>> r = sweep(lambda q: q.sum(axis=1), [axis, axis], chunk=1000, max_chunks=3,
    ...           progress=lambda done, total: seen.append((done, total)))
    >>> r.count, r.chunks, r.complete, seen[-1]
    (3000, 3, False, (3, 3))
    >>> float(r.min), r.argmin.tolist()
    (0.0, [0.0, 0.0])
    >>> sweep(lambda q: q[:, :, None] * q[:, None, :], [axis, axis], max_chunks=1)   # a matrix f needs measure=
    Traceback (most recent call last):
    ...
    symkin.InputError: f gives a value of shape (2, 2) per configuration, and a sweep keeps one number per configuration: pass measure=, ...
    >>> sweep(lambda q: q.sum(axis=1), [axis] * 4)
    Traceback (most recent call last):
    ...
    symkin.InputError: the grid has 10^24 points (... = 1000000 × 1000000 × 1000000 × 1000000), more than symkin.numeric.sweep.MAX_POINTS = 2**63 - 1 ≈ 9.2e18 ...
    """
    from .array_backends import require

    require("dask")
    axes = [np.asarray(a, dtype=float).reshape(-1) for a in grid]
    if not axes or any(a.size == 0 for a in axes):
        raise InputError("grid needs at least one non-empty axis")
    if not (isinstance(chunk, (int, np.integer)) and chunk > 0):
        raise InputError(f"chunk must be a positive int, got {chunk!r}")
    if max_chunks is not None and not (isinstance(max_chunks, (int, np.integer)) and max_chunks > 0):
        raise InputError(f"max_chunks must be a positive int or None, got {max_chunks!r}")
    fixed = [None] * len(axes) if fixed is None else list(fixed)
    if sum(v is None for v in fixed) != len(axes):
        raise InputError(f"fixed has {sum(v is None for v in fixed)} free slots (None) for {len(axes)} grid axes")
    shape = tuple(a.size for a in axes)
    total = int(np.prod(shape, dtype=object))
    if total > MAX_POINTS:
        raise InputError(f"the grid has {_size(total)} points ({total} = {' × '.join(map(str, shape))}), more than "
                         f"symkin.numeric.sweep.MAX_POINTS = 2**63 - 1 ≈ 9.2e18 (points are named by int64 flat "
                         f"indices): sweep it in parts (hold a coordinate with fixed=) or on a coarser grid")
    chunk = int(chunk)
    edges = np.asarray(bins, dtype=float) if bins is not None else np.zeros(0)
    n_chunks = -(-total // chunk)
    todo = n_chunks if max_chunks is None else min(n_chunks, int(max_chunks))
    fold = _Fold(len(edges) - 1)
    run = _runner(client)
    pending: set = set()
    try:
        static = run.share((f, measure or _identity, axes, shape, fixed, below, edges))
        chunks, window = _bounds(total, chunk, todo), 0
        for rounds in itertools.count():
            if rounds % 64 == 0:   # count the workers' threads again now and then
                window = IN_FLIGHT_PER_THREAD * max(run.threads(), 1)
            for start, stop in chunks:   # top up to `window` in flight, then wait for one to come back
                pending.add(run.submit(_chunk_task, start, stop, static))
                if len(pending) >= window:
                    break
            if not pending:
                break
            done, pending = run.wait(pending)
            pending = set(pending)
            for fut in done:
                fold.add(fut.result())
                if progress is not None:
                    progress(fold.chunks, todo)
    finally:
        run.cancel(pending)
        run.close()
    pick = lambda i: _configurations(np.array([i]), axes, shape, fixed)[0]  # noqa: E731
    return SweepResult(count=fold.count, min=float(fold.min[0]), max=float(fold.max[0]),
                       argmin=pick(fold.min[1]), argmax=pick(fold.max[1]),
                       below=fold.below if below is not None else None,
                       histogram=(fold.hist, edges) if len(edges) > 1 else None,
                       chunks=fold.chunks, complete=todo == n_chunks)


def _size(n: int) -> str:
    """``10^21`` for a power of ten, else ``1.2e21``: a grid's size at a glance."""
    digits = str(n)
    return f"10^{len(digits) - 1}" if digits.strip("0") == "1" else f"{n:.2g}"


def memory_mb() -> tuple[float, float]:
    """This process's resident memory now and at its peak, in MB (e.g. ``client.run(memory_mb)`` on Dask workers).

    The peak is Linux's ``VmHWM``, the high-water mark of this process's
    own memory. ``resource.getrusage``'s ``ru_maxrss`` is not used there:
    it carries over the parent's size from before ``exec``, so a worker
    started from a large process (one with PyTorch and JAX loaded) reports
    the parent's size. Elsewhere ``ru_maxrss`` is what there is.

    Examples
    --------
    >>> from symkin.numeric.sweep import memory_mb
    >>> now, peak = memory_mb()
    >>> 0 < now <= peak
    True
    """
    try:
        with open("/proc/self/status", encoding="ascii") as fh:
            fields = dict(line.split(":", 1) for line in fh if ":" in line)
        return int(fields["VmRSS"].split()[0]) / 1024, int(fields["VmHWM"].split()[0]) / 1024
    except (OSError, KeyError, ValueError):
        import resource
        import sys

        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / (2**20 if sys.platform == "darwin" else 1024)
        try:
            import psutil

            now = psutil.Process().memory_info().rss / 2**20
        except ImportError:
            now = peak
        return now, peak
