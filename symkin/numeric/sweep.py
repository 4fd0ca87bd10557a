r"""Sweeps larger than memory: a compiled function over a grid, chunk by chunk on Dask, reduced on the fly.

:func:`sweep` evaluates ``f`` (any symkin numeric function: numpy or C
backend) at every point of a Cartesian grid of configurations -- ``10^8``
to ``10^{10}`` of them if need be -- without ever holding them: the grid is
a lazy ``dask.array`` of point *indices*, each chunk turns its indices into
configurations, evaluates ``f`` on them as one batch, measures one number
per configuration (``|det J|``, the manipulability, a condition number) and
keeps only what the reductions need (minimum and maximum with where they
are, a histogram, the count below a threshold). Peak memory is a few chunks
per worker, whatever the grid's size. With a ``distributed.Client`` the
chunks run on its workers -- a local cluster or, unchanged, a real one;
without one, on Dask's local threads.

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

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from ..errors import InputError

__all__ = ["SweepResult", "sweep", "memory_mb"]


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
        Chunks the grid was cut into.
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
    m = np.asarray(measure(f(q), q), dtype=float).reshape(len(index))
    ok = np.isfinite(m)
    lo = int(np.argmin(np.where(ok, m, np.inf))) if ok.any() else 0
    hi = int(np.argmax(np.where(ok, m, -np.inf))) if ok.any() else 0
    rec = np.zeros(1, dtype=[("count", "i8"), ("min", "f8"), ("max", "f8"), ("imin", "i8"), ("imax", "i8"),
                             ("below", "i8"), ("hist", "i8", (max(len(edges) - 1, 1),))])
    rec["count"] = len(index)
    rec["min"], rec["max"] = (m[lo], m[hi]) if ok.any() else (np.inf, -np.inf)
    rec["imin"], rec["imax"] = index[lo], index[hi]
    rec["below"] = int(np.count_nonzero(m <= below)) if below is not None else 0
    if len(edges) > 1:
        rec["hist"][0] = np.histogram(m[ok], bins=edges)[0]
    return rec


def sweep(f: Callable, grid: Sequence, *, measure: Callable | None = None, fixed: Sequence | None = None,
          below: float | None = None, bins=None, chunk: int = 1 << 16, client=None) -> SweepResult:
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
        ``(k,)``); default ``values`` themselves (for a scalar ``f``).
    fixed : sequence, optional
        The full configuration with ``None`` where a grid axis goes and a
        number where a coordinate is held (default: every coordinate on the grid).
    below : float, optional
        Count the configurations measuring ``≤ below`` (a singular mask).
    bins : array of edges, optional
        A histogram of the measured values.
    chunk : int
        Configurations per task: memory per worker is a few chunks.
    client : distributed.Client, optional
        Run on its workers (default: Dask's threads here).

    Returns
    -------
    SweepResult

    Raises
    ------
    ValueError
        For an empty grid, a non-positive chunk, or ``fixed`` whose ``None``
        count differs from the number of grid axes.
    ImportError
        Without Dask, naming the extra.
    """
    from .array_backends import require

    da = require("dask")
    import dask

    axes = [np.asarray(a, dtype=float).reshape(-1) for a in grid]
    if not axes or any(a.size == 0 for a in axes):
        raise InputError("grid needs at least one non-empty axis")
    if not (isinstance(chunk, (int, np.integer)) and chunk > 0):
        raise InputError(f"chunk must be a positive int, got {chunk!r}")
    fixed = [None] * len(axes) if fixed is None else list(fixed)
    if sum(v is None for v in fixed) != len(axes):
        raise InputError(f"fixed has {sum(v is None for v in fixed)} free slots (None) for {len(axes)} grid axes")
    shape = tuple(a.size for a in axes)
    total = int(np.prod(shape, dtype=object))
    measure = measure or (lambda values, q: values)
    edges = np.asarray(bins, dtype=float) if bins is not None else np.zeros(0)
    index = da.arange(total, chunks=int(chunk), dtype=np.int64)
    recs = index.map_blocks(_block, f, measure, axes, shape, fixed, below, edges, dtype=np.dtype(
        [("count", "i8"), ("min", "f8"), ("max", "f8"), ("imin", "i8"), ("imax", "i8"), ("below", "i8"),
         ("hist", "i8", (max(len(edges) - 1, 1),))]), chunks=((1,) * index.numblocks[0],))
    if client is not None:
        (out,) = client.compute([recs], sync=True)
    else:
        (out,) = dask.compute(recs)
    lo, hi = int(np.argmin(out["min"])), int(np.argmax(out["max"]))
    pick = lambda i: _configurations(np.array([i]), axes, shape, fixed)[0]  # noqa: E731
    return SweepResult(count=int(out["count"].sum()), min=float(out["min"][lo]), max=float(out["max"][hi]),
                       argmin=pick(int(out["imin"][lo])), argmax=pick(int(out["imax"][hi])),
                       below=int(out["below"].sum()) if below is not None else None,
                       histogram=(out["hist"].sum(axis=0), edges) if len(edges) > 1 else None,
                       chunks=len(out))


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
