"""Benchmark: geometric Jacobians in every frame and the factored det J (PUMA 560, UR5).

Times, in one run and interleaved, with SymPy's cache cleared before every
timed call (CPU via ``time.process_time``, medians of the repetitions):

(a) symkin: a NEW chain (results are cached per instance) and
    ``chain.jacobian(frame=j)`` for every frame j = 0 ... N. For each frame
    it prints the CPU time (from a new chain, and given the chain's link
    velocities), the raw ``sympy.count_ops``, the operations after CSE
    (``symkin.core.simplification.count_ops_cse``) and that CSE count split into
    multiplications, additions (ADD + SUB), negations, trig calls and the rest
    (``sympy.count_ops(..., visual=True)`` of the CSE replacements + reduced
    expressions). The cheapest frame is marked. Reference for the PUMA: {}^3J
    at the wrist centre is about 9 multiplications + 9 additions, {}^0J
    about 55 / 42.
(b) the factored determinant ``determinant(compact_jacobian(chain))``: from a
    new chain (compact Jacobian included), and given that Jacobian
    (goal: PUMA <= 1 s CPU). For information also ``determinant`` of the
    base-frame Jacobian.
(c) the trigsimp route: multiply the DH matrices (written out here from each
    link's ``link.dh``), ``J_v = dp/dq`` of the last frame's origin, the
    ``J_w`` columns are the joint axes in {0} (z_i of frame i in modified DH,
    z_{i-1} in standard DH), then ``sympy.trigsimp`` every entry. Its time,
    the ratio trigsimp / symkin {}^0J (goal >= 10x) and the CSE operation
    counts (goal: symkin <= trigsimp) are printed, the two Jacobians are
    checked to agree at random points, and entries where symkin's is larger
    are quoted.
(d) the Robotics Toolbox for Python (optional, benchmark-only peer; skipped
    cleanly if ``roboticstoolbox`` is not importable): ``jacob0`` of its
    symbolic models ``rtb.models.DH.Puma560(symbolic=True)`` / ``UR5(...)``
    (numeric lengths, RTB's own frames) and of a ``DHRobot`` built from
    symkin's DH rows (same symbolic lengths and frames, so it is checked
    numerically against symkin). Raw and CSE operation counts; its
    per-entry ``trigsimp`` is tried in a subprocess with a hard time limit.

Usage::

    python benchmarks/bench_jacobian.py [--repeat N] [--naive-repeat M]
                                        [--points K] [--rtb-trigsimp-timeout S]

The trigsimp route takes ~3 s (PUMA) and ~12 s (UR5), so by default it runs
once (in the first round) while symkin runs ``--repeat`` times.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import statistics
import subprocess
import sys
import time

import sympy as sp
from sympy.core.cache import clear_cache

from _common import ROBOTS, agree, cpu, dh_matrix, ops, random_point  # benchmarks/_common.py
from symkin.kinematics.jacobian import compact_jacobian
from symkin.kinematics.singular_chain import determinant
from symkin.core.simplification import count_ops_cse

RTB_MODELS = {"puma560": "Puma560", "ur5": "UR5"}


# ---------------------------------------------------------------------------
# The trigsimp route
# ---------------------------------------------------------------------------


def trigsimp_route(robot, stages=None) -> sp.Matrix:
    """Base-frame geometric Jacobian of the last frame's origin, trigsimp per entry.

    ``J_v = ∂p/∂q``; column k of ``J_ω`` is the axis of joint k in {0} for a
    revolute joint (z_i of frame i, modified DH; z_{i-1}, standard DH) and
    zero for a prismatic one. If ``stages`` is a dict, the CPU time of each
    stage is added to it.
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
    T = sp.eye(4)
    axes = []
    for link in chain.links:
        convention = link.dh[0]
        before = T
        T = T * dh_matrix(*link.dh)
        if link.kind == "fixed":
            continue
        z = (T if convention == "modified" else before)[:3, 2]
        axes.append(z if link.kind == "R" else sp.zeros(3, 1))
    p = T[:3, 3]
    lap("DH product")
    Jv = p.jacobian(q)
    Jw = sp.Matrix.hstack(*axes)
    J = sp.Matrix.vstack(Jv, Jw)
    lap("differentiate")
    J = J.applyfunc(sp.trigsimp)
    lap("trigsimp")
    return J


# ---------------------------------------------------------------------------
# symkin
# ---------------------------------------------------------------------------

def symkin_frame(robot, j):
    """A NEW chain and its Jacobian described in frame j (j = 0: base frame)."""
    chain = robot()
    return chain.jacobian(frame=j).matrix


def symkin_frame_given(chain, j):
    """Jacobian in frame j of a chain whose link velocities are already computed."""
    return chain.jacobian(frame=j).matrix


def symkin_det_fresh(robot):
    """New chain, the compact Jacobian, its factored determinant."""
    chain = robot()
    return determinant(compact_jacobian(chain))


# ---------------------------------------------------------------------------
# Robotics Toolbox for Python (optional peer)
# ---------------------------------------------------------------------------

def rtb_import():
    """``(module, None)`` or ``(None, reason)``."""
    try:
        import roboticstoolbox as rtb  # noqa: F401
    except Exception as exc:  # ImportError, or a broken dependency
        return None, f"{type(exc).__name__}: {exc}"
    return rtb, None


def rtb_robot(rtb, name, variant):
    """RTB robot and the joint symbols it is evaluated at.

    variant "model": ``rtb.models.DH.<Model>(symbolic=True)`` (numeric lengths,
    RTB's frames); "rows": a ``DHRobot`` from symkin's own DH rows (symbolic
    lengths, the same frames as symkin).
    """
    q = sp.symbols(f"q1:{ROBOTS[name]().dof + 1}")
    if variant == "model":
        return getattr(rtb.models.DH, RTB_MODELS[name])(symbolic=True), q
    chain = ROBOTS[name]()
    links = []
    for link, qi in zip(chain.links, q):
        convention, alpha, a, d, theta = link.dh
        if link.kind != "R":
            raise NotImplementedError("only revolute rows are mapped to RTB here")
        cls = rtb.RevoluteMDH if convention == "modified" else rtb.RevoluteDH
        offset = theta - link.joint.variable
        links.append(cls(alpha=alpha, a=a, d=d, offset=offset))
    return rtb.DHRobot(links, name=f"{name}-symkin-rows", symbolic=True), q


def rtb_jacob0(robot_q):
    robot, q = robot_q
    return sp.Matrix(robot.jacob0(q))


def rtb_worker(name, variant):
    """Child process: RTB jacob0 then trigsimp per entry; prints JSON."""
    rtb, reason = rtb_import()
    if rtb is None:
        print(json.dumps({"error": reason}))
        return
    rq = rtb_robot(rtb, name, variant)
    clear_cache()
    t0 = time.process_time()
    J = rtb_jacob0(rq)
    t1 = time.process_time()
    J = J.applyfunc(sp.trigsimp)
    t2 = time.process_time()
    print(json.dumps({"jacob0": t1 - t0, "trigsimp": t2 - t1, "ops": ops(J), "cse": count_ops_cse(list(J))}))


def rtb_trigsimp(name, variant, timeout):
    """Run :func:`rtb_worker` in a subprocess with a hard wall-clock limit."""
    cmd = [sys.executable, os.path.abspath(__file__), "--rtb-worker", name, variant]
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, f"did not finish in {timeout:.0f} s"
    lines = [ln for ln in out.stdout.splitlines() if ln.startswith("{")]
    if out.returncode != 0 or not lines:
        return None, f"failed (rc {out.returncode}): {out.stderr.strip().splitlines()[-1:] or ''}"
    res = json.loads(lines[-1])
    if "error" in res:
        return None, res["error"]
    return res, None


# ---------------------------------------------------------------------------
# Measuring
# ---------------------------------------------------------------------------


def cse_breakdown(exprs) -> dict:
    """Operations after ``sympy.cse``, split by kind (count_ops visual=True)."""
    replacements, reduced = sp.cse(list(exprs))
    visual = sp.count_ops([rhs for _, rhs in replacements] + list(reduced), visual=True)
    counts = {str(k): int(v) for k, v in sp.sympify(visual).as_coefficients_dict().items() if k != 1}
    out = {
        "mul": counts.pop("MUL", 0),
        "add": counts.pop("ADD", 0) + counts.pop("SUB", 0),
        "neg": counts.pop("NEG", 0),
        "trig": sum(counts.pop(k) for k in ("SIN", "COS") if k in counts),
    }
    out["other"] = sum(counts.values())
    out["other_kinds"] = ",".join(sorted(counts))
    out["total"] = sum(out[k] for k in ("mul", "add", "neg", "trig", "other"))
    out["reps"] = len(replacements)
    return out


def det_agrees(d, J, symbols, points=3, seed=2) -> float:
    """Largest |d - det(J)| / max(1, |det J|) at random points (det J by numpy)."""
    import numpy as np

    rng = random.Random(seed)
    fd, fJ = sp.lambdify(symbols, d), sp.lambdify(symbols, J)
    worst = 0.0
    for _ in range(points):
        x = random_point(symbols, rng)
        ref = float(np.linalg.det(np.array(fJ(*x), dtype=float)))
        worst = max(worst, abs(float(fd(*x)) - ref) / max(1.0, abs(ref)))
    return worst


def symbols_of(*mats):
    return sorted(set().union(*(sp.Matrix(M).free_symbols for M in mats)), key=sp.default_sort_key)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3, help="interleaved rounds (symkin runs every round)")
    ap.add_argument("--naive-repeat", type=int, default=1,
                    help="rounds in which the slow trigsimp route also runs (default 1)")
    ap.add_argument("--points", type=int, default=5, help="random points for the numeric checks")
    ap.add_argument("--rtb-trigsimp-timeout", type=float, default=120.0,
                    help="hard limit (s, wall) for trigsimp of RTB's jacob0 in a subprocess; 0 skips it")
    ap.add_argument("--no-rtb", action="store_true", help="skip the Robotics Toolbox peer")
    ap.add_argument("--rtb-worker", nargs=2, metavar=("ROBOT", "VARIANT"), help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.rtb_worker:
        rtb_worker(*args.rtb_worker)
        return
    naive_rounds = max(1, min(args.naive_repeat, args.repeat))
    wall0 = time.perf_counter()

    rtb, rtb_reason = (None, "skipped (--no-rtb)") if args.no_rtb else rtb_import()
    rtb_robots = {}
    if rtb is not None:
        for name in ROBOTS:
            for variant in ("model", "rows"):
                try:
                    rtb_robots[name, variant] = rtb_robot(rtb, name, variant)
                except Exception as exc:
                    rtb_robots[name, variant] = f"{type(exc).__name__}: {exc}"

    frames = {name: range(ROBOTS[name]().n_frames + 1) for name in ROBOTS}
    times = {name: {"fresh": {j: [] for j in frames[name]}, "given": {j: [] for j in frames[name]},
                    "det fresh": [], "det given": [], "det J0": [], "naive": [],
                    "rtb model": [], "rtb rows": []} for name in ROBOTS}
    stages = {name: {} for name in ROBOTS}
    last = {}
    for r in range(args.repeat):  # interleaved
        for name, robot in ROBOTS.items():
            for j in frames[name]:
                dt, res = cpu(symkin_frame, robot, j)
                times[name]["fresh"][j].append(dt)
                last[name, "J", j] = res
                chain = robot()
                chain.link_velocities()  # not timed: the chain's own cache
                dt, _ = cpu(symkin_frame_given, chain, j)
                times[name]["given"][j].append(dt)
            dt, res = cpu(symkin_det_fresh, robot)
            times[name]["det fresh"].append(dt)
            last[name, "det"] = res
            chain = robot()
            Jc = compact_jacobian(chain)  # not timed
            dt, res = cpu(determinant, Jc)
            times[name]["det given"].append(dt)
            last[name, "Jc"] = Jc
            J0 = chain.jacobian(frame=0)  # not timed
            dt, res = cpu(determinant, J0)
            times[name]["det J0"].append(dt)
            last[name, "det J0"] = res
            for variant in ("model", "rows"):
                rq = rtb_robots.get((name, variant))
                if rq is None or isinstance(rq, str):
                    continue
                dt, res = cpu(rtb_jacob0, rq)
                times[name][f"rtb {variant}"].append(dt)
                last[name, "rtb", variant] = res
            if r < naive_rounds:
                dt, res = cpu(trigsimp_route, robot, stages[name])
                times[name]["naive"].append(dt)
                last[name, "naive"] = res

    def med(name, key, j=None):
        v = times[name][key] if j is None else times[name][key][j]
        return statistics.median(v) if v else float("nan")

    print("Geometric Jacobians [V; w] of the last frame's origin; median CPU, SymPy cache cleared before each call")
    print(f"  symkin: {args.repeat} run(s); trigsimp route: {naive_rounds} run(s)")
    verdict = []

    # (a) ------------------------------------------------------------------
    print()
    print("(a) symkin chain.jacobian(frame=j), every frame")
    print("  'new chain' = robot() + jacobian(frame=j) (includes the velocity propagation);")
    print("  'given vel' = jacobian(frame=j) of a chain whose link_velocities() are done.")
    print("  ops after CSE split: mul = MUL, add = ADD + SUB, neg = NEG, trig = SIN + COS, other = the rest")
    sizes = {}
    for name in ROBOTS:
        print()
        hdr = (f"  {name:8s} {'frame':>5s} {'new chain':>10s} {'given vel':>10s}   {'raw ops':>7s} {'CSE ops':>7s}"
               f"   {'mul':>4s} {'add':>4s} {'neg':>4s} {'trig':>4s} {'other':>5s} {'reps':>4s}")
        print(hdr)
        print("  " + "-" * (len(hdr) - 2))
        for j in frames[name]:
            M = last[name, "J", j]
            b = cse_breakdown(M)
            sizes[name, j] = {"raw": ops(M), "cse": count_ops_cse(M), **b}
            assert b["total"] == sizes[name, j]["cse"], (b, sizes[name, j]["cse"])
        cheapest = min(frames[name], key=lambda j: (sizes[name, j]["cse"], sizes[name, j]["raw"]))
        cheapest_raw = min(frames[name], key=lambda j: sizes[name, j]["raw"])
        for j in frames[name]:
            s = sizes[name, j]
            mark = "  <- cheapest" if j == cheapest else ""
            print(f"  {'':8s} {j:5d} {med(name, 'fresh', j):10.3f} {med(name, 'given', j):10.3f}   {s['raw']:7d} "
                  f"{s['cse']:7d}   {s['mul']:4d} {s['add']:4d} {s['neg']:4d} {s['trig']:4d} {s['other']:5d} "
                  f"{s['reps']:4d}{mark}")
        if cheapest_raw != cheapest:
            print(f"  (by raw count_ops the cheapest is frame {cheapest_raw})")
        s0 = sizes[name, 0]
        sc = sizes[name, cheapest]
        line = (f"  {name:8s} cheapest frame {cheapest}: {sc['mul']} mul + {sc['add']} add/sub (+{sc['neg']} neg, "
                f"{sc['trig']} sin/cos) after CSE; frame 0: {s0['mul']} mul + {s0['add']} add/sub")
        if name == "puma560":
            s3 = sizes[name, 3]
            line += (f";  reference {{3}}J ~9 mul + 9 add, {{0}}J ~55 / 42: {{3}}J here {s3['mul']} / {s3['add']} "
                     f"-> {'met' if cheapest == 3 and s3['mul'] <= 9 and s3['add'] <= 9 else 'MISSED'}")
        verdict.append(line)

    # (b) ------------------------------------------------------------------
    print()
    print("(b) factored determinant: determinant(compact_jacobian(chain))")
    for name in ROBOTS:
        d, how = last[name, "det"]
        Jc = last[name, "Jc"]
        dJ0, _ = last[name, "det J0"]
        syms = symbols_of(last[name, "J", 0], sp.Matrix([d]))
        err = det_agrees(d, last[name, "J", 0], syms, args.points)
        err0 = det_agrees(dJ0, last[name, "J", 0], symbols_of(last[name, "J", 0], sp.Matrix([dJ0])), args.points)
        print(f"  {name:8s} new chain + compact J (frame {Jc.frame}) + det: {med(name, 'det fresh'):7.3f} s;  "
              f"given that J: {med(name, 'det given'):7.3f} s;  ({how})")
        print(f"  {'':8s} det = {d}")
        print(f"  {'':8s} ops {ops([d])};  max rel |det - numpy det(symkin 0J)| at {args.points} points {err:.1e}")
        print(f"  {'':8s} for information, determinant(0J) given 0J: {med(name, 'det J0'):7.3f} s, ops {ops([dJ0])} "
              f"(vs {ops([d])}), max rel err {err0:.1e}")
        if ops([dJ0]) > ops([d]):
            print(f"  {'':8s}   det from 0J = {dJ0}")
        if name == "puma560":
            t = med(name, "det fresh")
            verdict.append(f"  {name:8s} det from a new chain {t:.3f} s: {'met' if t <= 1.0 else 'MISSED'} (goal <= 1 s)")

    # (c) ------------------------------------------------------------------
    print()
    print("(c) trigsimp route: DH product, J_v = dp/dq, J_w = joint z-axes in {0}, sympy.trigsimp per entry")
    print("    (reference: ~3.3 s PUMA, ~11.5 s UR5; CSE ops ~76 and ~100)")
    hdr = (f"  {'robot':8s} {'route':16s} {'CPU s':>8s} {'trig/x':>8s}   {'raw ops':>7s} {'CSE ops':>7s}"
           f"   {'mul':>4s} {'add':>4s} {'neg':>4s} {'trig':>4s} {'other':>5s}")
    print(hdr)
    print("  " + "-" * (len(hdr) - 2))
    larger_entries = {}
    for name in ROBOTS:
        ours, theirs = last[name, "J", 0], last[name, "naive"]
        t_ours, t_naive = med(name, "fresh", 0), med(name, "naive")
        bn = cse_breakdown(theirs)
        bn.update(raw=ops(theirs), cse=count_ops_cse(theirs))
        for route, t, s in (("symkin 0J", t_ours, sizes[name, 0]), ("trigsimp", t_naive, bn)):
            print(f"  {name:8s} {route:16s} {t:8.3f} {t_naive / t:7.1f}x   {s['raw']:7d} {s['cse']:7d}   "
                  f"{s['mul']:4d} {s['add']:4d} {s['neg']:4d} {s['trig']:4d} {s['other']:5d}")
        syms = symbols_of(ours, theirs)
        err = agree(ours, theirs, syms, args.points)
        larger = [(k, ops([a]), ops([b]), a, b) for k, (a, b) in enumerate(zip(ours, theirs)) if ops([a]) > ops([b])]
        larger_entries[name] = larger
        ratio = t_naive / t_ours
        smaller = sizes[name, 0]["cse"] <= bn["cse"] and sizes[name, 0]["raw"] <= bn["raw"]
        verdict.append(
            f"  {name:8s} trigsimp / symkin 0J {ratio:6.1f}x: {'met' if ratio >= 10 else 'MISSED'} (goal >= 10x);  "
            f"CSE ops {sizes[name, 0]['cse']} vs {bn['cse']} (raw {sizes[name, 0]['raw']} vs {bn['raw']}): "
            f"{'met' if smaller else 'MISSED'} (goal symkin <= trigsimp);  max |symkin - trigsimp| at "
            f"{args.points} random points {err:.1e};  {len(larger)} of {len(list(ours))} entries larger in symkin"
        )
    print("  trigsimp route, CPU by stage:   " + "   ".join(
        f"{name}: " + ", ".join(f"{k} {v / naive_rounds:.2f}" for k, v in stages[name].items()) for name in ROBOTS))
    for name, larger in larger_entries.items():
        if not larger:
            continue
        print(f"  {name}: entries where symkin's 0J entry has more ops than trigsimp's (row, col: ops symkin / trigsimp)")
        cols = last[name, "J", 0].cols
        for k, oa, ob, a, b in larger:
            print(f"    J[{k // cols},{k % cols}]: {oa} / {ob}")
            print(f"      symkin  : {a}")
            print(f"      trigsimp: {b}")

    # (d) ------------------------------------------------------------------
    print()
    print("(d) Robotics Toolbox for Python, symbolic jacob0 (no simplification)")
    if rtb is None:
        print(f"  RTB unavailable: {rtb_reason}")
    else:
        from importlib.metadata import version

        print(f"  roboticstoolbox-python {version('roboticstoolbox-python')}, "
              f"spatialmath-python {version('spatialmath-python')}")
        print("  'model' = rtb.models.DH.<robot>(symbolic=True): numeric lengths, RTB's own frames (standard DH),")
        print("            not comparable entry by entry with symkin's (different symbols and frames);")
        print("  'rows'  = rtb.DHRobot from symkin's DH rows (RevoluteMDH / RevoluteDH, symbolic lengths).")
        hdr = (f"  {'robot':8s} {'variant':8s} {'CPU s':>8s} {'/symkin':>8s}   {'raw ops':>7s} {'CSE ops':>7s}"
               f"   {'max |rtb - symkin|':>18s}")
        print(hdr)
        print("  " + "-" * (len(hdr) - 2))
        for name in ROBOTS:
            for variant in ("model", "rows"):
                rq = rtb_robots.get((name, variant))
                if isinstance(rq, str):
                    print(f"  {name:8s} {variant:8s} failed to build: {rq}")
                    continue
                J = last[name, "rtb", variant]
                t = med(name, f"rtb {variant}")
                err = ""
                if variant == "rows":
                    ours = last[name, "J", 0]
                    q = rq[1]
                    Jq = J.xreplace(dict(zip(q, ROBOTS[name]().coordinates)))
                    err = f"{agree(ours, Jq, symbols_of(ours, Jq), args.points):18.1e}"
                print(f"  {name:8s} {variant:8s} {t:8.3f} {t / med(name, 'fresh', 0):7.2f}x   {ops(J):7d} "
                      f"{count_ops_cse(list(J)):7d}   {err}")
        if args.rtb_trigsimp_timeout > 0:
            print(f"  trigsimp of every entry of RTB's model jacob0, in a subprocess, limit "
                  f"{args.rtb_trigsimp_timeout:.0f} s wall:")
            for name in ROBOTS:
                res, why = rtb_trigsimp(name, "model", args.rtb_trigsimp_timeout)
                if res is None:
                    print(f"  {name:8s} {why}")
                else:
                    print(f"  {name:8s} jacob0 {res['jacob0']:.3f} s + trigsimp {res['trigsimp']:.2f} s CPU; "
                          f"raw ops {res['ops']}, CSE ops {res['cse']}")

    print()
    print("Goals")
    print("\n".join(verdict))
    print()
    print(f"total wall time {time.perf_counter() - wall0:.0f} s")


if __name__ == "__main__":
    main()
