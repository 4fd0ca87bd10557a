"""Benchmark: symkin's operation count against ``sympy.count_ops`` on the sums a singular set checks.

Every size bound (simplification, determinants, factoring) counts the
operations of the expression it is about to work on. The maximal minors of
a 7-axis arm's task rows check each cofactor sum they build: this script
records those sums (for the catalogue Panda, and the xArm7 and Panda URDFs
when the test-only ``example-robot-data`` is installed), then counts them
with :func:`symkin.core.operations.count_ops` (cold: a fresh subtree cache)
and with :func:`sympy.count_ops`, checks the numbers are equal, and prints
the times and the ratio (goal: well below 1), and the singular set's whole
time for each arm.

Usage::

    python benchmarks/bench_count_ops.py [--repeat 3]
"""

from __future__ import annotations

import argparse
import importlib.metadata
import time
from pathlib import Path

import sympy as sp

import symkin.core.determinants as determinants
from symkin import robots
from symkin.core import operations


def arms():
    yield "panda (catalogue)", robots.panda()
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        return
    from symkin.io.urdf import from_urdf

    for rel, tip in (("xarm_description/urdf/xarm7.urdf", "link_eef"),
                     ("panda_description/urdf/panda.urdf", "panda_hand_tcp")):
        hit = [f for f in dist.files or () if str(f).replace("\\", "/").endswith("robots/" + rel)]
        if hit:
            yield f"{rel.split('/')[-1][:-5]} → {tip}", from_urdf(Path(dist.locate_file(hit[0])), tip=tip)


def recorded_sums(chain):
    """The expressions the maximal minors' size checks see, and the singular set's CPU seconds."""
    seen = []
    original = determinants.check_size

    def spy(expr, *args, **kwargs):
        seen.append(expr)
        return original(expr, *args, **kwargs)

    import symkin.core.simplification as simplification

    keep = simplification.check_size
    determinants.check_size = simplification.check_size = spy
    try:
        t0 = time.process_time()
        chain.singularities()
        whole = time.process_time() - t0
    finally:
        determinants.check_size, simplification.check_size = original, keep
    return seen, whole


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)
    print(f"{'arm':<30} {'sums':>5} {'singular set s':>15} {'symkin ms':>10} {'sympy ms':>10} {'ratio':>7}")
    for name, chain in arms():
        sums, whole = recorded_sums(chain)
        best_k = best_s = float("inf")
        for _ in range(args.repeat):
            operations._ops.cache_clear()
            t0 = time.perf_counter()
            mine = [operations.count_ops(e) for e in sums]
            best_k = min(best_k, time.perf_counter() - t0)
            t0 = time.perf_counter()
            theirs = [sp.count_ops(e) for e in sums]
            best_s = min(best_s, time.perf_counter() - t0)
        assert mine == theirs, "symkin's count differs from SymPy's"
        print(f"{name:<30} {len(sums):>5} {whole:>15.1f} {1e3 * best_k:>10.1f} {1e3 * best_s:>10.1f} "
              f"{best_k / best_s:>7.2f}")


if __name__ == "__main__":
    main()
