"""Benchmark: J̇ and J̇ q̇ of the PUMA 560 and the UR5 -- symbolic against differentiating J, numeric against Pinocchio.

Symbolic (CPU seconds, SymPy's cache cleared first, the Jacobian's own
derivation included in every route):

* symkin: ``chain.jacobian_dot()`` and ``chain.jacobian_dot_rates()`` (from
  the Jacobian's columns, simplified), operations after CSE
  (``symkin.count_ops_cse``);
* the ``J.diff(t)`` route a SymPy user writes: DH products, ``p.jacobian(q)``
  and the joint axes for ``J``, every coordinate replaced by a function of
  ``t``, ``J.diff(t)``, the derivatives put back as rate symbols, ``cse``
  (no simplification); ``J̇ q̇`` as that ``J̇`` times ``q̇``;
* the same on symkin's compact ``J`` (``chain.jacobian().matrix`` entries
  differentiated by the chain rule) -- what differentiating every entry
  costs even from a good ``J``.

Numeric (single call, µs, interleaved medians; batch of ``--batch`` states
against the memory floor): symkin's compiled ``J̇ q̇`` (C backend, numpy
backend) against Pinocchio's ``forwardKinematics(q, v, 0)`` +
``getFrameClassicalAcceleration`` (the same quantity), and symkin's
``J̇`` against ``computeJointJacobiansTimeVariation`` +
``getFrameJacobianTimeVariation``. Values are checked against Pinocchio
first. Goals: C single call <= 1x Pinocchio, batch within 2.5x the memory
floor -- printed against two floors: writing the output alone (the
Jacobian benchmarks' floor; J̇ q̇ writes 6 numbers per state but reads 12,
so this one is out of reach) and reading the inputs plus writing the
output. Nothing is asserted.

Usage::

    python benchmarks/bench_acceleration.py [--batch N] [--rounds R]
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np
import sympy as sp
from sympy.core.cache import clear_cache

sys.path.insert(0, os.path.dirname(__file__))

import pinocchio as pin  # noqa: E402

import symkin  # noqa: E402
from bench_numeric import build_model, interleave  # noqa: E402
from _common import dh_matrix  # noqa: E402

ROBOTS = ("puma560", "ur5")


def symkin_route(name):
    clear_cache()
    arm = symkin.robots.get(name)
    t0 = time.process_time()
    Jd = arm.jacobian_dot()
    t1 = time.process_time()
    Jdq = arm.jacobian_dot_rates()
    t2 = time.process_time()
    return {"Jd s": t1 - t0, "Jd ops": symkin.count_ops_cse(Jd.matrix),
            "Jdq s": t2 - t0, "Jdq ops": symkin.count_ops_cse(Jdq.matrix)}   # J̇ q̇ from scratch: J, J̇ included


def _diff_t(J, coords):
    t = sp.Symbol("t")
    fs = {q: sp.Function(q.name)(t) for q in coords}
    Jt = J.xreplace(fs).diff(t)
    back = {sp.Derivative(fs[q], t): q.rate for q in coords}
    back.update({fs[q]: q for q in coords})
    return Jt.xreplace(back)


def _cse_ops(M):
    reps, red = sp.cse(list(M))
    return int(sum(sp.count_ops(e) for _, e in reps) + sum(sp.count_ops(e) for e in red))


def plain_route(name):
    """DH product, jacobian(), J.diff(t), cse: what a SymPy user writes first."""
    clear_cache()
    arm = symkin.robots.get(name)
    t0 = time.process_time()
    T = sp.eye(4)
    z, o = [], []
    for link in arm.links:
        convention, alpha, a, d, theta = link.dh
        z.append(T[:3, 2])
        o.append(T[:3, 3])
        T = T * dh_matrix(convention, alpha, a, d, theta)
        if convention == "modified":
            z[-1], o[-1] = T[:3, 2], T[:3, 3]
    q = list(arm.coordinates)
    Jv = T[:3, 3].jacobian(q)
    moving = [i for i, l in enumerate(arm.links) if l.kind in ("R", "P")]
    Jw = sp.Matrix.hstack(*[z[i] if arm.links[i].kind == "R" else sp.zeros(3, 1) for i in moving])
    J = sp.Matrix.vstack(Jv, Jw)
    Jd = _diff_t(J, q)
    ops_jd = _cse_ops(Jd)
    t1 = time.process_time()
    Jdq = Jd * sp.Matrix([c.rate for c in q])
    ops_jdq = _cse_ops(Jdq)
    t2 = time.process_time()
    return {"Jd s": t1 - t0, "Jd ops": ops_jd, "Jdq s": t2 - t0, "Jdq ops": ops_jdq}


def entrywise_route(name):
    """symkin's compact J, every entry differentiated by the chain rule, cse."""
    clear_cache()
    arm = symkin.robots.get(name)
    t0 = time.process_time()
    J = arm.jacobian().matrix
    Jd = symkin.time_derivative(J)
    ops_jd = _cse_ops(Jd)
    t1 = time.process_time()
    return {"Jd s": t1 - t0, "Jd ops": ops_jd}


def symbolic_table():
    print("Symbolic: J̇ and J̇ q̇ in {0}, CPU s (SymPy cache cleared, J's own derivation included)")
    print(f"{'robot':10s} {'route':28s} {'J̇ s':>7s} {'J̇ ops':>7s} {'J̇q̇ s':>7s} {'J̇q̇ ops':>8s}")
    for name in ROBOTS:
        rows = {"symkin (columns)": symkin_route(name), "plain SymPy J.diff(t)": plain_route(name),
                "symkin J, entries d/dt": entrywise_route(name)}
        for route, r in rows.items():
            print(f"{name:10s} {route:28s} {r['Jd s']:7.2f} {r['Jd ops']:7d} "
                  f"{r.get('Jdq s', float('nan')):7.2f} {r.get('Jdq ops', 0):8d}")
        s, p = rows["symkin (columns)"], rows["plain SymPy J.diff(t)"]
        print(f"{'':10s} ratios plain/symkin: J̇ time {p['Jd s'] / s['Jd s']:.2f}x, ops {p['Jd ops'] / s['Jd ops']:.2f}x;"
              f" J̇q̇ ops {p['Jdq ops'] / s['Jdq ops']:.2f}x")


def numeric_table(batch, rounds):
    print(f"\nNumeric: J̇ q̇ and J̇ of the last frame in {{0}}, single call and a batch of {batch:,}")
    rng = np.random.default_rng(0)
    for name in ROBOTS:
        arm = symkin.robots.get(name, numeric=True)
        model, fids = build_model(arm)
        data = model.createData()
        fid = fids[arm.n_frames - 1]
        fc = arm.jacobian_dot_rates().lambdify(backend="c")
        fn = arm.jacobian_dot_rates().lambdify(backend="numpy")
        jd = arm.jacobian_dot().lambdify(backend="c")
        zero = np.zeros(arm.dof)

        def pin_jdq(q, v):
            pin.forwardKinematics(model, data, q, v, zero)
            a = pin.getFrameClassicalAcceleration(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
            return np.concatenate([a.linear, a.angular])

        def pin_jd(q, v):
            pin.computeJointJacobiansTimeVariation(model, data, q, v)
            pin.updateFramePlacements(model, data)
            return pin.getFrameJacobianTimeVariation(model, data, fid, pin.LOCAL_WORLD_ALIGNED)

        worst = 0.0
        for _ in range(20):
            q, v = rng.uniform(-np.pi, np.pi, arm.dof), rng.normal(size=arm.dof)
            worst = max(worst, np.abs(fc(q, v) - pin_jdq(q, v)).max(), np.abs(fn(q, v) - pin_jdq(q, v)).max(),
                        np.abs(jd(q, v) - pin_jd(q, v)).max())
        q, v = rng.uniform(-np.pi, np.pi, arm.dof), rng.normal(size=arm.dof)
        out = np.empty(6)
        t = interleave({"pinocchio J̇q̇ (classical acc.)": lambda: pin_jdq(q, v), "symkin C J̇q̇": lambda: fc(q, v),
                        "symkin C J̇q̇ out=": lambda: fc(q, v, out=out), "symkin numpy J̇q̇": lambda: fn(q, v),
                        "pinocchio J̇ (time variation)": lambda: pin_jd(q, v), "symkin C J̇": lambda: jd(q, v)},
                       rounds, block_s=0.05)
        print(f"{name}: {fc.ops} ops (J̇q̇), {jd.ops} ops (J̇); max |diff| against Pinocchio {worst:.1e}")
        for k, ref in (("pinocchio J̇q̇ (classical acc.)", None), ("symkin C J̇q̇", "pinocchio J̇q̇ (classical acc.)"),
                       ("symkin C J̇q̇ out=", "pinocchio J̇q̇ (classical acc.)"),
                       ("symkin numpy J̇q̇", "pinocchio J̇q̇ (classical acc.)"),
                       ("pinocchio J̇ (time variation)", None), ("symkin C J̇", "pinocchio J̇ (time variation)")):
            ratio = "" if ref is None else f"ratio {t[k] / t[ref]:5.2f}  (goal <= 1 for C)"
            print(f"  {k:34s} {t[k] * 1e6:8.2f} µs/call   {ratio}")
        Q, Vb = rng.uniform(-np.pi, np.pi, (batch, arm.dof)), rng.normal(size=(batch, arm.dof))
        OUT, floor = np.empty((batch, 6)), np.empty((batch, 6))

        def fill():
            floor[...] = 1.0

        def alloc_fill():
            a = np.empty((batch, 6))
            a[...] = 1.0
            return a

        IN = np.empty((batch, 2 * arm.dof))

        def read_write():  # the traffic any kernel needs: read q and q_dot, write the result
            np.concatenate((Q, Vb), axis=-1, out=IN)
            floor[...] = 1.0

        tb = interleave({"C": lambda: fc(Q, Vb), "C out=": lambda: fc(Q, Vb, out=OUT), "fill": fill,
                         "empty + fill": alloc_fill, "read + write": read_write}, rounds=7)
        print(f"  batch: C {tb['C'] / batch * 1e9:6.1f} ns/state = {tb['C'] / tb['empty + fill']:.2f}x the output "
              f"floor (empty + fill), {tb['C out='] / tb['read + write']:.2f}x (out=) the read-inputs + "
              f"write-outputs floor   (goal <= 2.5x)")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--batch", type=int, default=100_000)
    ap.add_argument("--rounds", type=int, default=15)
    args = ap.parse_args(argv)
    symbolic_table()
    numeric_table(args.batch, args.rounds)


if __name__ == "__main__":
    main()
