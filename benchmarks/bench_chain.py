"""Benchmark: serial-chain velocities and forward kinematics (PUMA 560, UR5).

Times, in one run and interleaved, symkin's outward velocity propagation
(``SerialChain.link_velocities()``, lecture eqs. 13-16) plus the base-frame
forward kinematics ``chain.transform(N)`` against the naive SymPy route:
multiply the DH matrices, take the end-effector position ``p(q)``, get
``V = (∂p/∂q) q̇`` and ``ω = vee(Ṙ Rᵀ)`` with ``Ṙ = Σ (∂R/∂q_i) q̇_i``, and
``sympy.trigsimp`` every entry of the FK and of the velocities. SymPy's cache
is cleared before every timed call so that neither side profits from the
other's work; times are CPU (``time.process_time``), medians of the
repetitions.

Both routes start from the same DH rows (``link.dh`` of the catalogue
chains), so they produce expressions in the same symbols and their sizes
(``sympy.count_ops``, before and after ``sympy.cse``) are compared directly.
The results are also checked to agree numerically at random points.

Finally the growth of symkin's derivation time is measured on generic
n-link spatial chains (modified DH, α cycling through π/2, -π/2, 0, symbolic
a_i and d_i), n = 2 ... 12.

Usage::

    python benchmarks/bench_chain.py [--repeat N] [--naive-repeat M]
                                     [--max-n N] [--growth-limit SECONDS]

The naive route takes about a minute per robot, so by default it runs once
(in the first of the interleaved rounds) while symkin runs ``--repeat`` times.
"""

from __future__ import annotations

import argparse
import statistics
import time

import sympy as sp

import symkin
from _common import ROBOTS, agree, cpu, dh_matrix, ops  # benchmarks/_common.py


# ---------------------------------------------------------------------------
# The naive SymPy route
# ---------------------------------------------------------------------------


def naive_route(robot, stages=None):
    """FK by DH products, V by the Jacobian of p, ω = vee(Ṙ Rᵀ), trigsimp per entry.

    Returns ``(V, ω, p, R)`` of the last frame in the base frame; if
    ``stages`` is a dict, the CPU time of each trigsimp stage is added to it.
    """
    tick = time.process_time()

    def lap(name):
        nonlocal tick
        now = time.process_time()
        if stages is not None:
            stages[name] = stages.get(name, 0.0) + now - tick
        tick = now

    chain = robot()  # only for its DH rows and joint variables (no symbolic work)
    q = sp.Matrix(chain.coordinates)
    qd = sp.Matrix(chain.rates)
    T = sp.eye(4)
    for link in chain.links:
        T = T * dh_matrix(*link.dh)
    lap("DH product")
    R = T[:3, :3].applyfunc(sp.trigsimp)
    p = T[:3, 3].applyfunc(sp.trigsimp)
    lap("trigsimp FK")
    V = p.jacobian(q) * qd
    Rdot = sp.zeros(3, 3)
    for qi, qdi in zip(q, qd):
        Rdot += R.diff(qi) * qdi
    W = Rdot * R.T
    w = sp.Matrix([W[2, 1], W[0, 2], W[1, 0]])
    lap("differentiate")
    V = V.applyfunc(sp.trigsimp)
    lap("trigsimp V")
    w = w.applyfunc(sp.trigsimp)
    lap("trigsimp omega")
    return V, w, p, R


# ---------------------------------------------------------------------------
# symkin
# ---------------------------------------------------------------------------

def symkin_route(robot, base=False):
    """New chain, all link velocities (own frames) and ``{}^0_NT``.

    With ``base=True`` also ``.base()[N]``, the end-effector velocities
    described in {0} -- the quantities the naive route produces.
    """
    chain = robot()  # a NEW chain: results are cached on the instance
    vel = chain.link_velocities()
    T = chain.transform(chain.n_frames)
    ee = vel.base()[chain.n_frames] if base else None
    return chain, vel, T, ee


def generic_chain(n):
    q = symkin.coordinates(f"q_1:{n + 1}")
    a = sp.symbols(f"a_1:{n + 1}", positive=True)
    d = sp.symbols(f"d_1:{n + 1}", positive=True)
    alphas = (sp.pi / 2, -sp.pi / 2, 0)
    rows = [{"alpha": alphas[i % 3], "a": a[i], "d": d[i], "theta": q[i]} for i in range(n)]
    return symkin.SerialChain.from_dh(rows, name=f"generic-{n}")


def symkin_generic(n):
    chain = generic_chain(n)
    vel = chain.link_velocities()
    T = chain.transform(n)
    return chain, vel, T


# ---------------------------------------------------------------------------
# Measuring
# ---------------------------------------------------------------------------


def cse_ops(exprs) -> int:
    replacements, reduced = sp.cse(list(exprs))
    return sp.count_ops([rhs for _, rhs in replacements] + list(reduced))


def sizes(V, w, p, R) -> dict:
    V, w, p, R = (list(M) for M in (V, w, p, R))
    return {
        "V": ops(V), "w": ops(w), "p": ops(p), "R": ops(R),
        "total": ops(V + w + p + R),
        "cse vel": cse_ops(V + w), "cse FK": cse_ops(p + R), "cse all": cse_ops(V + w + p + R),
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3, help="interleaved rounds (symkin runs every round)")
    ap.add_argument("--naive-repeat", type=int, default=1,
                    help="rounds in which the slow naive route also runs (default 1)")
    ap.add_argument("--max-n", type=int, default=12, help="largest generic chain in the growth series")
    ap.add_argument("--growth-limit", type=float, default=60.0,
                    help="stop the growth series after a size that takes longer than this (s)")
    args = ap.parse_args(argv)
    naive_rounds = max(1, min(args.naive_repeat, args.repeat))
    wall0 = time.perf_counter()

    times = {name: {"symkin": [], "symkin+base": [], "naive": []} for name in ROBOTS}
    stages = {name: {} for name in ROBOTS}
    last = {}
    for r in range(args.repeat):  # interleaved
        for name, robot in ROBOTS.items():
            dt, _ = cpu(symkin_route, robot)
            times[name]["symkin"].append(dt)
            dt, res = cpu(symkin_route, robot, base=True)
            times[name]["symkin+base"].append(dt)
            last[name, "symkin"] = res
            if r < naive_rounds:
                dt, res = cpu(naive_route, robot, stages[name])
                times[name]["naive"].append(dt)
                last[name, "naive"] = res
    med = {n: {k: statistics.median(v) for k, v in d.items()} for n, d in times.items()}

    print(f"End-effector V, omega (in {{0}}) and FK p, R; median CPU, cache cleared before each call")
    print(f"  symkin: {args.repeat} run(s); naive DH product + per-entry trigsimp: {naive_rounds} run(s)")
    print(f"  'symkin'      = new chain + link_velocities() (own frames) + transform(N)")
    print(f"  'symkin+base' = the same + link_velocities().base()[N] (what is compared below)")
    print()
    hdr = (f"  {'robot':8s} {'route':12s} {'CPU s':>8s} {'naive/x':>8s}   {'ops V':>6s} {'ops w':>6s} "
           f"{'ops p':>6s} {'ops R':>6s} {'total':>6s}   {'cse vel':>7s} {'cse FK':>7s} {'cse all':>7s}")
    print(hdr)
    print("  " + "-" * (len(hdr) - 2))
    verdict = []
    for name in ROBOTS:
        chain, vel, T, ee = last[name, "symkin"]
        ours = sizes(ee.v, ee.omega, T[:3, 3], T[:3, :3])
        theirs = sizes(*last[name, "naive"])
        for route, key, sz in (("symkin", "symkin", None), ("symkin+base", "symkin+base", ours),
                               ("naive", "naive", theirs)):
            t = med[name][key]
            ratio = med[name]["naive"] / t
            row = f"  {name:8s} {route:12s} {t:8.3f} {ratio:7.1f}x"
            if sz is not None:
                row += (f"   {sz['V']:6d} {sz['w']:6d} {sz['p']:6d} {sz['R']:6d} {sz['total']:6d}"
                        f"   {sz['cse vel']:7d} {sz['cse FK']:7d} {sz['cse all']:7d}")
            print(row)
        V, w, p, R = last[name, "naive"]
        syms = sorted(set().union(*(M.free_symbols for M in (V, w, p, R, ee.v, ee.omega, T))),
                      key=sp.default_sort_key)
        err = agree([*ee.v, *ee.omega, *T[:3, 3], *T[:3, :3]], [*V, *w, *p, *R], syms)
        speed = med[name]["naive"] / med[name]["symkin"]
        speed_b = med[name]["naive"] / med[name]["symkin+base"]
        smaller = all(ours[k] <= theirs[k] for k in ("total", "cse all"))
        verdict.append(
            f"  {name:8s} speed-up {speed:6.1f}x ({speed_b:.1f}x incl. base()): "
            f"{'met' if speed >= 10 else 'MISSED'} (goal >= 10x);  size total {ours['total']} vs {theirs['total']}, "
            f"cse {ours['cse all']} vs {theirs['cse all']}: {'met' if smaller else 'MISSED'} "
            f"(goal: symkin <= trigsimp route);  max |symkin - naive| at 3 random points {err:.1e}"
        )
    print()
    print("Goals")
    print("\n".join(verdict))
    print()
    print("Naive route, CPU by stage (median over its runs)")
    names = ("DH product", "trigsimp FK", "differentiate", "trigsimp V", "trigsimp omega")
    print("  " + f"{'robot':8s} " + " ".join(f"{s:>14s}" for s in names))
    for name in ROBOTS:
        print("  " + f"{name:8s} " + " ".join(f"{stages[name].get(s, 0.0) / naive_rounds:14.2f}" for s in names))

    print()
    print(f"symkin growth: generic n-link spatial chain (modified DH, alpha cycling pi/2, -pi/2, 0;")
    print(f"  symbolic a_i, d_i), link_velocities() + transform(n); median of {args.repeat} for n <= 8, 1 run above")
    print(f"  {'n':>3s} {'CPU s':>8s} {'x prev':>7s}   {'ops V_n,w_n (own frame)':>24s} {'ops FK p,R':>11s}")
    prev = None
    stopped = None
    for n in range(2, args.max_n + 1):
        reps = args.repeat if n <= 8 else 1
        samples = []
        for _ in range(reps):
            dt, (chain, vel, T) = cpu(symkin_generic, n)
            samples.append(dt)
        t = statistics.median(samples)
        growth = f"{t / prev:6.2f}x" if prev else f"{'':7s}"
        print(f"  {n:3d} {t:8.3f} {growth}   {ops(list(vel[n].v) + list(vel[n].omega)):24d} "
              f"{ops(list(T[:3, :])):11d}", flush=True)
        prev = t
        if t > args.growth_limit:
            stopped = n
            break
    if stopped is not None and stopped < args.max_n:
        print(f"  stopped after n = {stopped}: it took more than {args.growth_limit:.0f} s")
    print()
    print(f"total wall time {time.perf_counter() - wall0:.0f} s")


if __name__ == "__main__":
    main()
