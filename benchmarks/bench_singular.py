"""Benchmark: singular sets of the catalogue and the redundant Panda's Gram determinant.

Side by side in one run, CPU seconds with SymPy's cache cleared:

(a) ``chain.singularities()`` for every catalogue robot (fresh chain each
    time: Jacobian, task rows, factored determinant or minors, families);
(b) the Panda (7 axes): symkin's maximal minors and Gram determinant
    ``det(J Jᵀ) = Σ minors²`` (``J.det()``) against the plain SymPy routes on
    the same base-frame Jacobian — ``(J*J.T).det(method="berkowitz")`` and the
    seven 6 × 6 minors by ``Matrix.det()`` — each in a subprocess with a time
    cap (``--cap``, default 120 s); a capped run prints "> cap".

Every symkin result is checked numerically against numpy (Cauchy–Binet:
``Σ minors² = det(J Jᵀ)`` at random configurations). The printed ratio is
peer time / symkin time (a lower bound when the peer hit the cap).

Run::

    python benchmarks/bench_singular.py [--cap SECONDS]
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import time

import numpy as np
import sympy as sp
from sympy.core.cache import clear_cache

import symkin
from symkin import robots


def cpu(fn):
    clear_cache()
    t0 = time.process_time()
    out = fn()
    return time.process_time() - t0, out


def _peer(kind, queue):
    ch = robots.panda()
    J = sp.Matrix(ch.jacobian().matrix)
    t0 = time.process_time()
    if kind == "gram":
        out = [(J * J.T).det(method="berkowitz")]
    else:
        out = [J.extract(list(range(6)), [c for c in range(7) if c != k]).det() for k in range(7)]
    dt = time.process_time() - t0
    queue.put((dt, int(sp.count_ops(out))))


def peer_time(kind, cap):
    q = mp.Queue()
    p = mp.Process(target=_peer, args=(kind, q))
    p.start()
    p.join(cap)
    if p.is_alive():
        p.terminate()
        p.join()
        return None, None
    return q.get()


def check_gram(ch, gram, minors, points=3, seed=5):
    rng = np.random.default_rng(seed)
    fJ = symkin.lambdify([ch.coordinates], ch.jacobian().matrix, params=ch.parameters)
    fg = symkin.lambdify([ch.coordinates], sp.Matrix([gram]), params=ch.parameters)
    fm = symkin.lambdify([ch.coordinates], sp.Matrix(list(minors)), params=ch.parameters)
    worst = 0.0
    for _ in range(points):
        q = rng.uniform(-np.pi, np.pi, ch.dof)
        A = fJ(q)
        ref = np.linalg.det(A @ A.T)
        worst = max(worst, abs(float(np.ravel(fg(q))[0]) - ref) / ref, abs(float(np.sum(fm(q) ** 2)) - ref) / ref)
    return worst


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cap", type=float, default=120.0, help="seconds allowed to each plain SymPy route")
    args = ap.parse_args(argv)

    print("(a) singular sets of the catalogue (fresh chain, CPU s)")
    for name in robots.CATALOGUE:
        dt, s = cpu(lambda: robots.get(name).singularities())
        print(f"  {name:16s} {dt:7.2f} s  {s.method:6s} rows {','.join(s.task)}  {len(s)} item(s)")

    print("\n(b) Panda: maximal minors and Gram det(J Jᵀ)")
    ch = robots.panda()
    dt_min, (minors, _) = cpu(lambda: ch.jacobian().determinant(gram=False))
    dt_gram, gram = cpu(lambda: ch.jacobian().det())
    dt_fresh, _ = cpu(lambda: robots.panda().jacobian().det())
    err = check_gram(ch, gram, minors)
    print(f"  symkin minors (fresh chain)        {dt_min:8.2f} s")
    print(f"  symkin Gram from cached minors     {dt_gram:8.2f} s")
    print(f"  symkin Gram, fresh chain           {dt_fresh:8.2f} s   {sp.count_ops(gram):>9} ops "
          f"(Cauchy–Binet check: rel. err {err:.1e})")
    for kind, label in (("minors", "SymPy Matrix.det() of the 7 minors"), ("gram", "SymPy (J Jᵀ).det(berkowitz)")):
        t, n_ops = peer_time(kind, args.cap)
        if t is None:
            print(f"  {label:34s} > {args.cap:.0f} s   ratio > {args.cap / dt_fresh:.0f}x")
        else:
            print(f"  {label:34s} {t:8.2f} s   {n_ops:>9} ops (unexpanded, unfactored)  ratio {t / dt_fresh:.1f}x")


if __name__ == "__main__":
    main()
