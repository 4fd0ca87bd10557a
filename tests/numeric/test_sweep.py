"""Sweeps on Dask (symkin.numeric.sweep): a local cluster of 2 workers with a memory limit gives the in-memory answer.

Tier 2: the PUMA 560's |det J| over a grid of its three arm joints, chunked
on a ``distributed.LocalCluster`` (2 worker processes, 1 thread each, a
memory limit), against the same function evaluated on the whole grid in
memory: minimum, maximum and where they are, the count of near-singular
configurations and the histogram agree exactly. The compiled function
travels to the workers pickled as its recipe.
"""

import numpy as np
import pytest

from symkin import robots
from symkin.numeric.sweep import sweep

pytestmark = [pytest.mark.numeric, pytest.mark.slow]  # a Dask cluster of worker processes


@pytest.fixture(scope="module")
def client():
    import distributed  # test extra: a hard requirement, never skipped (imported here, not at collection)

    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, memory_limit="1GiB", processes=True,
                                       dashboard_address=None)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def _puma():
    arm = robots.puma560(numeric=True)
    return arm, arm.jacobian(frame=3).lambdify(backend="c")


def _det(J, q):
    return np.abs(np.linalg.det(J))


def test_cluster_sweep_equals_the_in_memory_answer(client):
    arm, f = _puma()
    grid = [np.linspace(-np.pi, np.pi, 31), np.linspace(-np.pi, np.pi, 29), np.linspace(-np.pi, np.pi, 27)]
    fixed = [None, None, None, 0.3, 0.7, 0.0]
    edges = np.linspace(0, 0.2, 11)
    r = sweep(f, grid, measure=_det, fixed=fixed, below=1e-3, bins=edges, chunk=2000, client=client)
    # in memory
    Q = np.stack(np.meshgrid(*grid, indexing="ij"), axis=-1).reshape(-1, 3)
    Q = np.concatenate([Q, np.tile([0.3, 0.7, 0.0], (len(Q), 1))], axis=1)
    m = _det(f(Q), Q)
    assert r.count == len(Q) == 31 * 29 * 27 and r.chunks == -(-len(Q) // 2000)
    assert r.min == m.min() and r.max == m.max()
    np.testing.assert_array_equal(r.argmin, Q[np.argmin(m)])
    np.testing.assert_array_equal(r.argmax, Q[np.argmax(m)])
    assert r.below == np.count_nonzero(m <= 1e-3) > 0
    np.testing.assert_array_equal(r.histogram[0], np.histogram(m, bins=edges)[0])
    # the same without a cluster (Dask's threads)
    again = sweep(f, grid, measure=_det, fixed=fixed, below=1e-3, chunk=5000)
    assert (again.min, again.max, again.below) == (r.min, r.max, r.below)


def test_bad_input_gets_clear_errors():
    arm, f = _puma()
    with pytest.raises(ValueError, match="grid needs at least one non-empty axis"):
        sweep(f, [])
    with pytest.raises(ValueError, match="chunk must be a positive int"):
        sweep(f, [np.zeros(3)] * 6, chunk=0)
    with pytest.raises(ValueError, match="fixed has 1 free slots"):
        sweep(f, [np.zeros(3)] * 2, fixed=[None, 0, 0, 0, 0, 0])
