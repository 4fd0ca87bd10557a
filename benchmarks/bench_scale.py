"""Benchmark: Jacobians of 6- to 30-axis chains -- program form, closed form, the plain SymPy route; numbers at 30 axes.

Chains: ``symkin.robots.random_chains.random_dh_chain(n, seed)`` for n = 6, 12, 18,
24, 30 and seeds 0, 1, 2 (α ∈ {0, ±π/2}, about 60 % of a and d symbolic,
about one joint in five prismatic).

Symbolic, per chain (CPU seconds, SymPy's cache cleared first; each
contender that may take long runs in a child process killed at
``--timeout`` s):

* symkin's program form ``chain.jacobian(form="program")``: time, operation
  count (``count_ops`` of every statement), ops per axis (goal ≤ 40), peak
  Python memory (tracemalloc);
* symkin's closed form ``chain.jacobian(form="closed")``: time and
  operations after CSE (``symkin.count_ops_cse``);
* the plain SymPy route: DH products, ``p.jacobian(q)`` for the linear rows
  and the joint axes for the angular rows, then ``sympy.cse``, no
  simplification: time and operations after CSE.

The recursive numeric algorithm (per link one rotation and one translation
update, per column one cross product: 27 + 18 + 9 + 6 = 60 multiply/adds for a
general link) is printed for comparison.

Numeric, 30 axes (numbers substituted): the compiled program (C backend)
against Pinocchio's ``computeFrameJacobian(..., LOCAL_WORLD_ALIGNED)``
(which runs the forward kinematics itself), single call, interleaved
medians; and a batch of ``--batch`` configurations against the memory
floor (filling an array of the output's size), as in bench_numeric.py.
Values are checked against Pinocchio first.

Usage::

    python benchmarks/bench_scale.py [--timeout S] [--batch N] [--seeds K] [--quick]

Goals are printed beside the figures; nothing is asserted.
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import os
import sys
import time
import tracemalloc

import numpy as np
import sympy as sp
from sympy.core.cache import clear_cache

sys.path.insert(0, os.path.dirname(__file__))

import symkin  # noqa: E402

from symkin.robots.random_chains import random_dh_chain  # noqa: E402

from _common import dh_matrix  # noqa: E402

AXES = (6, 12, 18, 24, 30)
NUMERIC_ALGORITHM_OPS = 60  # per general link; see the module docstring


def program_route(n, seed):
    """Timed without tracemalloc (it slows SymPy several times over); the peak from a second, traced run."""
    ch = random_dh_chain(n, seed)
    clear_cache()
    t0 = time.process_time()
    P = ch.jacobian(form="program")
    t = time.process_time() - t0
    clear_cache()
    tracemalloc.start()
    random_dh_chain(n, seed).jacobian(form="program")
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return {"time": t, "ops": P.count_ops(), "peak_mb": peak / 2**20, "kinds": "".join(ch.kinds)}


def closed_route(n, seed):
    ch = random_dh_chain(n, seed)
    clear_cache()
    t0 = time.process_time()
    J = ch.jacobian(form="closed").matrix
    t = time.process_time() - t0
    return {"time": t, "cse_ops": symkin.count_ops_cse(J)}


def plain_route(n, seed):
    """DH product, jacobian(), cse: what a SymPy user writes first."""
    ch = random_dh_chain(n, seed)
    clear_cache()
    t0 = time.process_time()
    T = sp.eye(4)
    z, o = [], []
    for link in ch.links:
        convention, alpha, a, d, theta = link.dh
        T = T * dh_matrix(convention, alpha, a, d, theta)
        z.append(T[:3, 2])
        o.append(T[:3, 3])
    p = T[:3, 3]
    q = list(ch.coordinates)
    Jv = p.jacobian(q)
    Jw = sp.Matrix.hstack(*[z[i] if ch.links[i].kind == "R" else sp.zeros(3, 1) for i in range(len(q))])
    J = sp.Matrix.vstack(Jv, Jw)
    reps, reduced = sp.cse(list(J))
    t = time.process_time() - t0
    ops = int(sum(sp.count_ops(e) for _, e in reps) + sum(sp.count_ops(e) for e in reduced))
    return {"time": t, "cse_ops": ops}


def _child(fn, args, queue):
    queue.put(fn(*args))


def with_timeout(fn, args, timeout):
    """``fn(*args)`` in a child process; None if it passes ``timeout`` seconds."""
    queue = mp.Queue()
    proc = mp.Process(target=_child, args=(fn, args, queue))
    proc.start()
    proc.join(timeout)
    if proc.is_alive():
        proc.terminate()
        proc.join()
        return None
    return queue.get() if not queue.empty() else None


def symbolic_table(seeds, timeout, quick):
    print(f"Symbolic: J of frame {{N}} in {{0}}, CPU s (SymPy cache cleared); closed and plain killed at {timeout:.0f} s")
    print(f"{'axes':>4} {'seed':>4} {'joints':<31} {'program s':>9} {'ops':>5} {'ops/ax':>6} {'peak MB':>7} "
          f"{'closed s':>9} {'CSE ops':>7} {'plain s':>8} {'CSE ops':>7}")
    gave_up = {"closed": False, "plain": False}
    results = {}
    for n in AXES:
        for seed in range(seeds):
            pr = program_route(n, seed)
            cl = None if gave_up["closed"] or (quick and n > 12) else with_timeout(closed_route, (n, seed), timeout)
            pl = None if gave_up["plain"] or (quick and n > 12) else with_timeout(plain_route, (n, seed), timeout)
            gave_up["closed"] |= cl is None and n >= 12
            gave_up["plain"] |= pl is None and n >= 12
            results[n, seed] = (pr, cl, pl)
            fmt = lambda r, k, f: (f % r[k]) if r else "—"  # noqa: E731
            print(f"{n:4d} {seed:4d} {pr['kinds']:<31} {pr['time']:9.3f} {pr['ops']:5d} {pr['ops'] / n:6.1f} "
                  f"{pr['peak_mb']:7.1f} {fmt(cl, 'time', '%9.2f'):>9} {fmt(cl, 'cse_ops', '%7d'):>7} "
                  f"{fmt(pl, 'time', '%8.2f'):>8} {fmt(pl, 'cse_ops', '%7d'):>7}", flush=True)
    t6 = np.median([results[6, s][0]["time"] for s in range(seeds)])
    t30 = np.median([results[30, s][0]["time"] for s in range(seeds)])
    t12 = np.median([results[12, s][0]["time"] for s in range(seeds)])
    growth = np.log(t30 / t6) / np.log(30 / 6)
    per_axis = max(results[k][0]["ops"] / k[0] for k in results)
    print(f"\nprogram form: median {t12:.3f} s at 12 axes (goal <= 1 s), {t30:.3f} s at 30 (goal <= 5 s); "
          f"time grows as n^{growth:.2f} between 6 and 30 (goal <= n^2); at most {per_axis:.1f} ops per axis "
          f"(goal <= 40; the recursive numeric algorithm: {NUMERIC_ALGORITHM_OPS} per general link)")
    for n in AXES:
        for seed in range(seeds):
            pr, cl, pl = results[n, seed]
            if cl:
                print(f"  {n:2d} axes seed {seed}: program {pr['ops']} ops = {pr['ops'] / cl['cse_ops']:.2f}x the "
                      f"closed form's {cl['cse_ops']} after CSE; time closed/program "
                      f"{cl['time'] / max(pr['time'], 1e-9):.2f}x"
                      + (f", plain/program {pl['time'] / max(pr['time'], 1e-9):.2f}x ({pl['cse_ops']} ops after CSE)"
                         if pl else ", the plain route did not finish"))


def numeric_table(batch, rounds=15):
    import pinocchio as pin
    from bench_numeric import build_model, interleave

    ch = random_dh_chain(30, 0, numeric=True)
    P = ch.jacobian(form="program")
    f = P.lambdify(backend="c")
    model, fids = build_model(ch)
    data = model.createData()
    fid = fids[ch.n_frames - 1]
    rng = np.random.default_rng(0)
    worst = 0.0
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, ch.dof)
        worst = max(worst, np.abs(f(q) - pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)).max())
    print(f"\nNumeric, 30 axes: compiled program ({f.ops} ops) vs Pinocchio, max |diff| {worst:.1e}")
    q = rng.uniform(-np.pi, np.pi, ch.dof)
    out = np.empty((6, 30))
    single = interleave({
        "pinocchio computeFrameJacobian": lambda: pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED),
        "symkin C f(q)": lambda: f(q),
        "symkin C f(q, out=)": lambda: f(q, out=out),
    }, rounds, block_s=0.05)
    ref = single["pinocchio computeFrameJacobian"]
    for k, v in single.items():
        print(f"  {k:32s} {v * 1e6:8.2f} µs/call   ratio {v / ref:5.2f}  (goal < 1 for symkin)")
    Q = rng.uniform(-np.pi, np.pi, (batch, ch.dof))
    OUT = np.empty((batch, 6, 30))
    floor = np.empty((batch, 6, 30))

    def fill():
        floor[...] = 1.0

    def alloc_fill():
        a = np.empty((batch, 6, 30))
        a[...] = 1.0
        return a

    tb = interleave({"C f(Q)": lambda: f(Q), "C f(Q, out=)": lambda: f(Q, out=OUT), "floor: fill": fill,
                     "floor: empty + fill": alloc_fill}, rounds=7)
    print(f"  batch of {batch:,}: C f(Q) {tb['C f(Q)'] / batch * 1e9:7.1f} ns/config, "
          f"{tb['C f(Q)'] / tb['floor: empty + fill']:.2f}x the memory floor (empty + fill); "
          f"C f(Q, out=) {tb['C f(Q, out=)'] / tb['floor: fill']:.2f}x the floor (fill)   (goal <= 2.5x)")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--batch", type=int, default=100_000)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--quick", action="store_true", help="closed and plain routes only up to 12 axes")
    args = ap.parse_args(argv)
    symbolic_table(args.seeds, args.timeout, args.quick)
    numeric_table(args.batch)


if __name__ == "__main__":
    main()
