"""Benchmark: the regressor Y (τ = Y π) and the base parameters, against SYMORO's and SymPyBotics' counts and Pinocchio.

Symbolic (CPU seconds, SymPy's cache cleared first; operations as
``Program.count_ops()`` and as multiplications + additions, the count of
``bench_dynamics.mul_add``):

* symkin's regressor program (Khalil's order, general symbolic standard
  parameters) for the PUMA 560, the UR5 and random 6/12/30-axis DH chains;
  the published counts of the peers for the PUMA-type arm are quoted, not
  run (SYMORO 1,323 mul + 749 add; SymPyBotics 812 + 516, base regressor
  624 + 397, its base parameters in 9.1 s);
* the base parameters (:func:`symkin.dynamics.base_parameters.base_parameters`,
  by the regrouping rules and by the numeric rank), their number and CPU
  seconds, and the base regressor's count.

Numeric: the UR5 (catalogue geometry) regressor from symkin's C backend,
one call from Python and the kernel alone, against Pinocchio's
``computeJointTorqueRegressor`` on a model with the same joint frames
(values checked first). Nothing is asserted.

Usage::

    python benchmarks/bench_identification.py [--rounds R]
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np
from sympy.core.cache import clear_cache

HERE = os.path.dirname(__file__)
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "tests"))

import pinocchio as pin  # noqa: E402

import symkin  # noqa: E402
from symkin.dynamics.regressor import regressor  # noqa: E402
from bench_dynamics import c_level, mul_add  # noqa: E402
from bench_numeric import interleave  # noqa: E402
from support.pinocchio_dynamics import frames_model  # noqa: E402

#: Published counts of the PUMA-type arm's regressor (issue 27).
PEERS = {"SYMORO regressor": 1323 + 749, "SymPyBotics regressor": 812 + 516,
         "SymPyBotics base regressor": 624 + 397}


def _timed(make):
    clear_cache()
    t0 = time.process_time()
    out = make()
    return time.process_time() - t0, out


def symbolic_table():
    print("Symbolic: the regressor program (general standard parameters; CPU s after clearing SymPy's cache)")
    print(f"{'chain':12s} {'shape':>9s} {'s':>6s} {'ops':>7s} {'m+a':>7s} {'m+a/axis':>9s}")
    cases = {"puma560": lambda: symkin.robots.puma560().with_inertia("symbolic"),
             "ur5": lambda: symkin.robots.ur5().with_inertia("symbolic")}
    for n in (6, 12, 30):
        cases[f"random-{n}"] = lambda n=n: symkin.robots.random_dh_chain(n, seed=n).with_inertia("symbolic")
    out = {}
    for name, make in cases.items():
        arm = make()
        t, Y = _timed(lambda: regressor(arm, form="program"))
        ma = mul_add(Y)
        out[name] = (t, Y, ma)
        print(f"{name:12s} {str(Y.shape):>9s} {t:6.2f} {Y.count_ops():7d} {ma:7d} {ma / arm.dof:9.1f}")
    ma = out["puma560"][2]
    print("  PUMA 560 against the published counts (mul + add): "
          + ", ".join(f"{k} {v} ({v / ma:.2f}x symkin's {ma})" for k, v in PEERS.items() if "base" not in k))
    return out


def base_table():
    try:
        from symkin.dynamics.base_parameters import base_parameters
    except ImportError:
        print("\n(base parameters: not available)")
        return
    print("\nBase parameters (CPU s; SymPyBotics' PUMA: 9.1 s)")
    for name, make in (("puma560", lambda: symkin.robots.puma560().with_inertia("symbolic")),
                       ("random-12", lambda: symkin.robots.random_dh_chain(12, seed=12).with_inertia("symbolic"))):
        arm = make()
        for method in ("rules", "numeric"):
            try:
                t, bp = _timed(lambda: base_parameters(arm, method=method))
            except (symkin.SymkinError, ValueError) as exc:
                print(f"  {name:10s} {method:8s} refused: {exc}")
                continue
            print(f"  {name:10s} {method:8s} {t:6.2f} s  {bp.rank} base parameters of {len(bp.standard)}")
        bp = base_parameters(arm, method="rules")
        t, Yb = _timed(lambda: bp.base_regressor_program(regressor(arm, form="program")))
        print(f"  {name:10s} base regressor program {Yb.shape}: {Yb.count_ops()} ops, {mul_add(Yb)} mul + add, "
              f"{t:.2f} s (SymPyBotics' PUMA: {PEERS['SymPyBotics base regressor']})")


def numeric_table(rounds):
    rng = np.random.default_rng(0)
    arm = symkin.robots.with_published_inertia(symkin.robots.ur5(numeric=True))
    model = frames_model(arm, bodies=False)[0]
    data = model.createData()
    Yp = regressor(arm, form="program", order="pinocchio", symbolic_inertia=True)
    f = Yp.lambdify(backend="c")
    n = arm.dof
    worst = 0.0
    for _ in range(20):
        q, v, a = rng.uniform(-np.pi, np.pi, n), rng.normal(size=n), rng.normal(size=n)
        worst = max(worst, np.abs(f(q, v, a) - pin.computeJointTorqueRegressor(model, data, q, v, a)).max())
    print(f"\nNumeric: UR5 regressor ({Yp.shape[0]} x {Yp.shape[1]}, {Yp.count_ops()} ops); "
          f"max |symkin - Pinocchio| over 20 states: {worst:.1e}")
    q, v, a = rng.uniform(-np.pi, np.pi, n), rng.normal(size=n), rng.normal(size=n)
    x, out = np.concatenate([q, v, a]), np.empty(f.shape)
    t = interleave({"pin computeJointTorqueRegressor": lambda: pin.computeJointTorqueRegressor(model, data, q, v, a),
                    "symkin C Y": lambda: f(q, v, a), "kernel": lambda: f._kernel(x, out),
                    "empty call": lambda: None}, rounds, block_s=0.05)
    print(f"  one call from Python (median µs): symkin C {t['symkin C Y'] * 1e6:.2f}, Pinocchio "
          f"{t['pin computeJointTorqueRegressor'] * 1e6:.2f}, ratio "
          f"{t['symkin C Y'] / t['pin computeJointTorqueRegressor']:.2f}; the kernel alone "
          f"{(t['kernel'] - t['empty call']) * 1e6:.2f} µs")
    levels = c_level({"Y": Yp})
    if levels is not None:
        print(f"  the exported C timed in C (cc -O2): Y {levels['Y'] / 1e3:.2f} µs per call")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=9)
    args = ap.parse_args(argv)
    symbolic_table()
    base_table()
    numeric_table(args.rounds)


if __name__ == "__main__":
    main()
