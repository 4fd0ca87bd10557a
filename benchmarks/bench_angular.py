"""Benchmark: Z-Y-Z angular velocities and the 24 Euler-rate matrices.

Times, in one run and interleaved, symkin's ``omega_space``/``omega_body`` of
the Z-Y-Z rotation (lecture eqs. 6 and 8) against the plain SymPy route
(``R(t)``, ``Ṙ Rᵀ`` and ``Rᵀ Ṙ``, ``sympy.simplify``, vee), with SymPy's
cache cleared before every repetition so that neither side profits from the
other's work. Prints medians of CPU time and the ratio.

Usage::

    python benchmarks/bench_angular.py [--repeat N]
"""

from __future__ import annotations

import argparse
import statistics
import time

import sympy as sp
from sympy.core.cache import clear_cache

import symkin


def plain_sympy_zyz():
    t = sp.Symbol("t")
    a, b, g = (sp.Function(n)(t) for n in ("alpha", "beta", "gamma"))
    R = sp.rot_axis3(-a) * sp.rot_axis2(-b) * sp.rot_axis3(-g)  # rot_axisN is passive: negate
    Rd = R.diff(t)
    Ws = sp.simplify(Rd * R.T)
    Wb = sp.simplify(R.T * Rd)
    return sp.Matrix([Ws[2, 1], Ws[0, 2], Ws[1, 0]]), sp.Matrix([Wb[2, 1], Wb[0, 2], Wb[1, 0]])


def symkin_zyz():
    a, b, g = symkin.coordinates("alpha beta gamma")
    R = symkin.euler("ZYZ", (a, b, g))
    return symkin.omega_space(R), symkin.omega_body(R)


def symkin_all_E():
    angles = symkin.coordinates("phi_1:4")
    out = []
    for seq in symkin.EULER_SEQUENCES:
        for intrinsic in (True, False):
            for frame in ("space", "body"):
                out.append(symkin.euler_rate_matrix(seq, angles, frame, intrinsic))
    return out


def cpu(fn):
    clear_cache()
    t0 = time.process_time()
    result = fn()
    return time.process_time() - t0, result


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)
    times = {"symkin": [], "sympy": [], "E24": []}
    for _ in range(args.repeat):  # interleaved
        dt, ours = cpu(symkin_zyz)
        times["symkin"].append(dt)
        dt, theirs = cpu(plain_sympy_zyz)
        times["sympy"].append(dt)
        dt, _ = cpu(symkin_all_E)
        times["E24"].append(dt)
    med = {k: statistics.median(v) for k, v in times.items()}
    print(f"Z-Y-Z omega^s and omega^b, median CPU of {args.repeat} (cache cleared each time)")
    print(f"  plain SymPy (Rdot R^T, simplify, vee): {med['sympy']:8.3f} s   ops {sp.count_ops(list(theirs[0]) + list(theirs[1]))}")
    print(f"  symkin omega_space + omega_body      : {med['symkin']:8.3f} s   ops {sp.count_ops(list(ours[0]) + list(ours[1]))}")
    print(f"  ratio sympy / symkin                 : {med['sympy'] / med['symkin']:8.1f} x   (goal >= 30 x)")
    print(f"  all 24 Euler-rate matrices E         : {med['E24']:8.3f} s   (goal: well under 1 s)")


if __name__ == "__main__":
    main()
