"""Benchmark: closed-form inverses in the base frame, repeated joint rates, and the form auto picks for Baxter.

Each case runs in a fresh chain (results are cached per instance) with
SymPy's cache cleared; CPU time (``time.process_time``) and wall time are
printed, since the machine may be shared.

(a) ``chain.joint_rates(V, at=q)`` after ``chain.inverse_jacobian()``
    (PUMA 560): the derivation once, then the median of ``--calls`` calls at
    random configurations, and how many times ``symkin.kinematics.inverse.inverse_jacobian``
    ran (goal: once; it used to run on every call, ≈0.8 s each).
(b) ``inverse_jacobian(frame=0)`` of the PUMA 560, the UR5, the Stanford arm
    and the ABB IRB 120 (defined below from ABB's DH table, symbolic
    lengths; it is not in the catalogue): from a new chain, and the compact
    frame's inverse alone for comparison (goal: a few seconds; the frame-0
    inverse used to take 14 s for the PUMA and 33-42 s for the IRB 120).
    Each frame-0 inverse is checked against ``{}^cJ^{-1} diag({}^c_0R, {}^c_0R)``
    at random configurations.
(c) Baxter's left arm (``baxter.urdf`` of the test-only ``example-robot-data``
    package, base to ``left_gripper``, snapped): what ``form="auto"`` picks
    and the times of ``jacobian()``, ``jacobian_dot()`` and ``hessian()``
    in that form. With ``--closed`` also the closed forms (about a minute
    for ``jacobian(frame=0)`` alone).

Usage::

    python benchmarks/bench_inverse.py [--calls N] [--closed] [--skip-irb]
"""

from __future__ import annotations

import argparse
import importlib.metadata
import statistics
import time
from pathlib import Path

import numpy as np
import sympy as sp
from sympy import pi
from sympy.core.cache import clear_cache

import symkin.kinematics.inverse
import symkin.core.simplification
from symkin import SerialChain, coordinates, robots


def irb120() -> SerialChain:
    """ABB IRB 120 in standard DH (ABB's product specification): d1 = 0.29, a2 = 0.27, a3 = 0.07, d4 = 0.302, d6 = 0.072 m."""
    t = coordinates("theta_1:7")
    d1, a2, a3, d4, d6 = sp.symbols("d_1 a_2 a_3 d_4 d_6", positive=True)
    rows = [
        {"theta": t[0], "d": d1, "alpha": -pi / 2},
        {"theta": t[1] - pi / 2, "a": a2},
        {"theta": t[2], "a": a3, "alpha": -pi / 2},
        {"theta": t[3], "d": d4, "alpha": pi / 2},
        {"theta": t[4], "alpha": -pi / 2},
        {"theta": t[5] + pi, "d": d6},
    ]
    R = sp.Rational
    vals = {d1: R("0.29"), a2: R("0.27"), a3: R("0.07"), d4: R("0.302"), d6: R("0.072")}
    return SerialChain.from_dh(rows, "standard", name="irb120", parameters=vals)


def timed(fn, *args, **kw):
    clear_cache()
    c0, w0 = time.process_time(), time.perf_counter()
    out = fn(*args, **kw)
    return time.process_time() - c0, time.perf_counter() - w0, out


def bench_joint_rates(calls: int, rng) -> None:
    print("(a) PUMA 560: joint_rates(V, at=q) after inverse_jacobian()")
    arm = robots.puma560()
    derived = []
    original = symkin.kinematics.inverse.inverse_jacobian

    def counting(*args, **kw):
        derived.append(args[1:])
        return original(*args, **kw)

    symkin.kinematics.inverse.inverse_jacobian = counting
    try:
        cpu, wall, _ = timed(arm.inverse_jacobian)
        print(f"    inverse_jacobian()            cpu {cpu:6.2f} s  wall {wall:6.2f} s")
        for frame in (None, 0):
            cpus, walls = [], []
            for _ in range(calls):
                q = dict(zip(arm.coordinates, rng.uniform(-3, 3, 6)))
                q["theta_5"] = rng.uniform(0.3, 2.8)        # away from s5 = 0
                cpu, wall, _ = timed(arm.joint_rates, rng.normal(size=6), frame=frame, at=q)
                cpus.append(cpu)
                walls.append(wall)
            print(f"    joint_rates(frame={frame!s:4}, at=) first cpu {cpus[0]:6.3f} s, median of {calls} "
                  f"cpu {statistics.median(cpus):6.3f} s  wall {statistics.median(walls):6.3f} s")
    finally:
        symkin.kinematics.inverse.inverse_jacobian = original
    print(f"    symkin.kinematics.inverse.inverse_jacobian ran {len(derived)} times: {derived}")


def bench_base_inverses(skip_irb: bool, rng) -> None:
    print("(b) inverse_jacobian(frame=0), each from a new chain")
    arms = {"puma560": robots.puma560, "ur5": robots.ur5, "stanford": robots.stanford}
    if not skip_irb:
        arms["irb120"] = irb120
    for name, make in arms.items():
        cpu_c, wall_c, Jc = timed(make().inverse_jacobian)
        arm = make()
        cpu, wall, J0 = timed(arm.inverse_jacobian, frame=0)
        ops = symkin.core.simplification.count_ops_cse(J0.matrix)
        # against the compact frame's inverse turned into frame 0 (numbers)
        f0, fc = J0.lambdify(), Jc.lambdify()
        R = sp.lambdify([arm.coordinates, list(arm.parameters)], arm.rotation(0, Jc.frame), "numpy")
        worst = 0.0
        for _ in range(5):
            q = rng.uniform(-3, 3, 6)
            Rq = np.asarray(R(q, [float(v) for v in arm.parameters.values()]), float)
            D = np.kron(np.eye(2), Rq)
            worst = max(worst, float(np.abs(f0(q) - fc(q) @ D).max() / max(1.0, np.abs(f0(q)).max())))
        print(f"    {name:9} compact (frame {Jc.frame}) cpu {cpu_c:6.2f} s wall {wall_c:6.2f} s | frame 0 cpu "
              f"{cpu:6.2f} s wall {wall:6.2f} s, {ops} ops after CSE, rel. diff to the rotated compact one "
              f"{worst:.1e}")


def _baxter() -> SerialChain:
    from symkin.io.robot_file import from_urdf

    dist = importlib.metadata.distribution("example-robot-data")
    hits = [f for f in dist.files or () if str(f).replace("\\", "/").endswith("robots/baxter_description/urdf/baxter.urdf")]
    return from_urdf(Path(dist.locate_file(hits[0])), tip="left_gripper")


def bench_baxter(closed: bool) -> None:
    print("(c) Baxter's left arm (base to left_gripper, snapped)")
    try:
        _baxter()
    except (importlib.metadata.PackageNotFoundError, IndexError):
        print("    example-robot-data is not installed: skipped")
        return
    from symkin.model import form as program

    arm = _baxter()
    tilts = program.tilts(arm)
    print(f"    {arm.dof} joints, {tilts} tilted constant rotation(s); prefers_program: {program.prefers_program(arm)}")
    forms = ["auto"] + (["closed"] if closed else [])
    for form in forms:
        arm = _baxter()
        for what in ("jacobian", "jacobian_dot", "hessian"):
            cpu, wall, r = timed(getattr(arm, what), frame=0, form=form)
            print(f"    {what:12}(form={form!r:8}) -> {r.form:7} cpu {cpu:6.2f} s  wall {wall:6.2f} s")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--calls", type=int, default=10)
    ap.add_argument("--closed", action="store_true", help="also Baxter's closed forms (minutes)")
    ap.add_argument("--skip-irb", action="store_true", help="leave out the IRB 120 (its frame-0 inverse)")
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    bench_joint_rates(args.calls, rng)
    bench_base_inverses(args.skip_irb, rng)
    bench_baxter(args.closed)


if __name__ == "__main__":
    main()
