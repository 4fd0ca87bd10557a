"""Benchmark: the derivatives of the dynamics (``[∂τ/∂q | ∂τ/∂q̇]`` and ``∂q̈``) against Pinocchio.

Symbolic (CPU seconds, SymPy's cache cleared first; operations as
``Program.count_ops()`` and as multiplications + additions, as in
``bench_dynamics.py``): the derivative program (forward mode through the
customised Newton–Euler ``τ``, no friction) of the PUMA 560 with Khalil's
general standard parameters as symbols and with its published (AKB)
inertials, and of the UR5 with its published inertials; the size against
``τ``'s own program.

Numeric: the PUMA 560 and the UR5 with their published inertials
(:func:`symkin.robots.with_published_inertia`), the same models built in
Pinocchio by the test suite's independent builder; symkin's C backend
``[∂τ/∂q | ∂τ/∂q̇]`` one call from Python against Pinocchio's
``computeRNEADerivatives`` from Python, and symkin's
``forward_dynamics_derivatives`` (C backend; ``M``, ``h`` and the derivative
program in C, the Cholesky and ``−M⁻¹ ∂τ/∂x`` in numpy) against
``computeABADerivatives``; the derivative kernel alone on one packed state;
the exported C timed in C (``bench_dynamics.c_level``). Values are checked
against Pinocchio first. Nothing is asserted.

Usage::

    python benchmarks/bench_derivatives.py [--rounds R]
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

from symkin import robots  # noqa: E402
from symkin.dynamics.derivatives import forward_dynamics_derivatives  # noqa: E402
from symkin.dynamics.derivatives import inverse_dynamics_derivatives_program  # noqa: E402
from symkin.dynamics.programs import inverse_dynamics_program  # noqa: E402
from bench_dynamics import c_level, mul_add  # noqa: E402
from bench_numeric import interleave  # noqa: E402
from support.pinocchio_dynamics import build_dynamics_model  # noqa: E402

#: Pinocchio's computeRNEADerivatives for the UR5 as measured in issue 27's run (µs): C++ alone, from Python.
ISSUE_PIN_RNEA_DERIVATIVES = {"C++": 5.1, "Python": 7.5}


def arms():
    return {"puma560": lambda: robots.with_published_inertia(robots.puma560(numeric=True)),
            "ur5": lambda: robots.with_published_inertia(robots.ur5(numeric=True))}


def symbolic_table():
    print("Symbolic: [∂τ/∂q | ∂τ/∂q̇] program (no friction), derivation CPU s (SymPy cache cleared)")
    print(f"{'chain':22s} {'s':>6s} {'stmts':>6s} {'ops':>6s} {'m+a':>6s} {'τ ops':>6s} {'ratio':>6s}")
    cases = {"puma560 (symbolic)": lambda: robots.puma560().with_inertia("symbolic")}
    cases.update({f"{k} (published)": v for k, v in arms().items()})
    for name, make in cases.items():
        arm = make()
        clear_cache()
        t0 = time.process_time()
        p = inverse_dynamics_derivatives_program(arm, friction=False)
        t = time.process_time() - t0
        tau = inverse_dynamics_program(arm, False).count_ops()
        ops = p.count_ops()
        print(f"{name:22s} {t:6.2f} {len(p.assignments):6d} {ops:6d} {mul_add(p):6d} {tau:6d} {ops / tau:6.2f}")


def numeric_table(name, rounds):
    rng = np.random.default_rng(0)
    arm = arms()[name]()
    model, G = build_dynamics_model(arm)
    assert np.allclose(G, np.eye(arm.dof)), "the catalogue arms' joint values are q + o"
    data = model.createData()
    n = arm.dof
    prog = inverse_dynamics_derivatives_program(arm, friction=False)
    D = prog.lambdify("c")
    fdd = forward_dynamics_derivatives(arm, backend="c", friction=False)
    worst_tau = worst_fd = 0.0
    for _ in range(20):
        q, v, a = rng.uniform(-np.pi, np.pi, n), rng.normal(size=n), rng.normal(size=n)
        dq, dv, _ = pin.computeRNEADerivatives(model, data, q, v, a)
        worst_tau = max(worst_tau, np.abs(np.asarray(D(q, v, a)) - np.hstack([dq, dv])).max())
        aq, av, Minv = pin.computeABADerivatives(model, data, q, v, a)
        mine = fdd(q, v, a)
        worst_fd = max(worst_fd, *(np.abs(x - y).max() for x, y in zip(mine, (aq, av, np.triu(Minv)
                                                                             + np.triu(Minv, 1).T))))
    print(f"\nNumeric: {name} with its published inertials; derivative program {prog.count_ops()} ops")
    print(f"  max |symkin - Pinocchio| over 20 states: ∂τ {worst_tau:.1e}, ∂q̈ {worst_fd:.1e}")
    q, v, a = rng.uniform(-np.pi, np.pi, n), rng.normal(size=n), rng.normal(size=n)
    tau = pin.rnea(model, data, q, v, a)
    t = interleave({"pin computeRNEADerivatives": lambda: pin.computeRNEADerivatives(model, data, q, v, a),
                    "symkin C dtau": lambda: D(q, v, a),
                    "pin computeABADerivatives": lambda: pin.computeABADerivatives(model, data, q, v, tau),
                    "symkin fd derivatives (C)": lambda: fdd(q, v, tau)}, rounds, block_s=0.05)
    print("  single call from Python (median µs)")
    for mine, ref in (("symkin C dtau", "pin computeRNEADerivatives"),
                      ("symkin fd derivatives (C)", "pin computeABADerivatives")):
        print(f"    {mine:26s} {t[mine] * 1e6:7.2f}   {ref:27s} {t[ref] * 1e6:7.2f}   ratio {t[mine] / t[ref]:5.2f}")
    x3, out = np.concatenate([q, v, a]), np.empty(D.shape)
    tk = interleave({"dtau": lambda: D._kernel(x3, out), "empty call": lambda: None}, rounds, block_s=0.05)
    print(f"  the kernel alone on one packed state (a Python call's {tk['empty call'] * 1e6:.2f} µs subtracted): "
          f"{(tk['dtau'] - tk['empty call']) * 1e6:.2f} µs")
    levels = c_level({"dtau": prog})
    if levels is None:
        print("  (no C compiler: the C-level timing is skipped)")
    else:
        c_us = levels["dtau"] / 1e3
        print(f"  the exported C timed in C (cc -O2, best of 5 runs of 2e6 calls): {c_us:.2f} µs per call; "
              f"Pinocchio's computeRNEADerivatives C++ in the issue's run {ISSUE_PIN_RNEA_DERIVATIVES['C++']} µs "
              f"(ratio {c_us / ISSUE_PIN_RNEA_DERIVATIVES['C++']:.2f}), from Python here "
              f"{t['pin computeRNEADerivatives'] * 1e6:.2f} µs (ratio {c_us * 1e-6 / t['pin computeRNEADerivatives']:.2f})")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=9)
    args = ap.parse_args(argv)
    symbolic_table()
    for name in arms():
        numeric_table(name, args.rounds)


if __name__ == "__main__":
    main()
