"""Benchmark: damped least squares against the same formula by hand, and strided columns against one packed array.

(a) ``chain.inverse_velocity().dls(q, V)`` (C backend) for the UR5 and the
    Panda, one configuration per call and a batch, against the same
    ``J^T (J J^T + λ^2 I)^{-1} V`` written by hand with numpy on the same
    compiled Jacobian (``J = iv.jacobian(q)``); the ratio (goal: ≤ 1). Also
    the time of ``inverse_velocity()`` (derivation and the Jacobian's
    compile, or its load from the cache) and of ``prepare()``.
(b) The UR5 Jacobian lambdified over six scalar arguments, C backend, on a
    ``(N, 6)`` batch: ``f(*Q.T)`` (strided columns), reversed rows,
    Fortran order, and a scalar broadcast, side by side with one
    contiguous ``(N, 6)`` array to the function of one vector argument,
    and the memory floor (``np.copyto`` of the input's and output's sizes
    into a preallocated array); each with ``out=`` preallocated and
    without (a fresh output array pays its page faults). Goal: ≤ 1.5× the
    floor with ``out=``, and strided ≈ contiguous. Also ``f`` on a packed
    copy (``np.concatenate`` of the columns first: what the call did before).

Times are the best of ``--repeat`` runs (the machine may be shared).

Usage::

    python benchmarks/bench_numeric_edges.py [--n 100000] [--repeat 15] [--calls 2000]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import symkin
from symkin import robots
from symkin.kinematics.inverse import DAMPING


def best(fn, repeat: int) -> float:
    fn()
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def per_call(fn, calls: int, repeat: int = 5) -> float:
    """Best over ``repeat`` loops of the mean time of one call, in µs."""
    fn()
    out = []
    for _ in range(repeat):
        t = time.perf_counter()
        for _ in range(calls):
            fn()
        out.append((time.perf_counter() - t) / calls)
    return min(out) * 1e6


def bench_dls(calls: int, repeat: int) -> None:
    print("(a) inverse_velocity().dls against J^T (J J^T + λ^2 I)^{-1} V by hand (numpy), C backend")
    lam = DAMPING
    rng = np.random.default_rng(0)
    for name in ("ur5", "panda"):
        arm = getattr(robots, name)(numeric=True)
        t = time.perf_counter()
        iv = arm.inverse_velocity(backend="c")
        made = time.perf_counter() - t
        t = time.perf_counter()
        iv.prepare()
        prep = time.perf_counter() - t
        print(f"    {name}: inverse_velocity() {made:5.2f} s, prepare() {prep:5.3f} s, J {iv.rows}x{iv.dof}")
        eye = np.eye(iv.rows)
        for batch in ((), (1000,)):
            q = rng.uniform(-2, 2, batch + (iv.dof,))
            V = rng.normal(size=batch + (iv.rows,))

            def hand():
                J = iv.jacobian(q)
                if not batch:
                    return J.T @ np.linalg.solve(J @ J.T + lam**2 * eye, V)
                Jt = np.swapaxes(J, -1, -2)
                return (Jt @ np.linalg.solve(J @ Jt + lam**2 * eye, V[..., None]))[..., 0]

            err = float(np.abs(iv.dls(q, V) - hand()).max())
            n = calls if not batch else max(calls // 100, 5)
            ours, theirs = per_call(lambda: iv.dls(q, V), n), per_call(hand, n)
            label = "one configuration" if not batch else f"batch of {batch[0]}"
            print(f"      {label:18} dls {ours:9.1f} µs   by hand {theirs:9.1f} µs   ratio {ours / theirs:4.2f}"
                  f"   max |diff| {err:.1e}")


def bench_strided(n: int, repeat: int) -> None:
    print(f"(b) UR5 Jacobian over six scalar arguments, C backend, N = {n}")
    arm = robots.ur5(numeric=True)
    J = arm.jacobian()
    f6 = symkin.lambdify(list(arm.coordinates), J.matrix, backend="c", params=arm.parameters)
    f1 = symkin.lambdify([arm.coordinates], J.matrix, backend="c", params=arm.parameters)
    Q = np.random.default_rng(1).uniform(-3, 3, (n, 6))
    QF = np.asfortranarray(Q)
    out = np.empty((n,) + f6.shape)
    src = np.empty(Q.size + out.size)
    dst = np.empty_like(src)
    src[:] = 1.0
    floor = best(lambda: np.copyto(dst, src), repeat)
    rows = {
        "contiguous (N, 6), f(Q)": (lambda: f1(Q), lambda: f1(Q, out=out)),
        "strided columns, f(*Q.T)": (lambda: f6(*Q.T), lambda: f6(*Q.T, out=out)),
        "reversed rows, f(*Q[::-1].T)": (lambda: f6(*Q[::-1].T), lambda: f6(*Q[::-1].T, out=out)),
        "Fortran order, f(*QF.T)": (lambda: f6(*QF.T), lambda: f6(*QF.T, out=out)),
        "a scalar broadcast, f(0.3, *Q.T[1:])": (lambda: f6(0.3, *Q.T[1:]), lambda: f6(0.3, *Q.T[1:], out=out)),
        "packed copy first (the former path)": (lambda: f1(np.concatenate([c[:, None] for c in Q.T], axis=1)),
                                                lambda: f1(np.concatenate([c[:, None] for c in Q.T], axis=1),
                                                           out=out)),
    }
    mb = (Q.nbytes + out.nbytes) / 2**20
    print(f"    memory floor: np.copyto of {mb:.1f} MB (input + output) {floor * 1e3:7.2f} ms")
    print(f"    {'call':40} {'out=None':>10} {'x floor':>8} {'out=':>10} {'x floor':>8}")
    for label, (fresh, into) in rows.items():
        a, b = best(fresh, repeat), best(into, repeat)
        print(f"    {label:40} {a * 1e3:7.2f} ms {a / floor:7.2f}x {b * 1e3:7.2f} ms {b / floor:7.2f}x")
    err = float(np.abs(f6(*Q[::-1].T) - f1(Q[::-1])).max())
    print(f"    max |strided - contiguous| {err:.1e}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=100_000)
    ap.add_argument("--repeat", type=int, default=15)
    ap.add_argument("--calls", type=int, default=2000)
    args = ap.parse_args()
    bench_dls(args.calls, args.repeat)
    bench_strided(args.n, args.repeat)


if __name__ == "__main__":
    main()
