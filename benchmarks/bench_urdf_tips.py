"""Every fixed-base arm of example-robot-data, every leaf link: ⁰J (form="auto") and the singular set, timed.

Issue 25.2's goal: J ≤ 10 s and the singular set ≤ 30 s CPU per robot and
tip, or a clear statement of which form and why. Each (robot, tip) runs in
its own subprocess (a fresh SymPy cache) with a wall-clock limit per call
(``--limit-j``, ``--limit-s``); the table gives the robot, the tip, the
joints, the form ``auto`` took and why (:func:`symkin.model.form.auto_form`),
J's CPU seconds, and the singular set's CPU seconds or the message it gave.
Floating-base and mobile robots (legged robots, humanoids, flying bases) are
skipped with a line saying so.

    .venv/bin/python benchmarks/bench_urdf_tips.py            # all (long: run it on a quiet machine)
    .venv/bin/python benchmarks/bench_urdf_tips.py --quick    # a subset: UR5, Panda, xArm7, Z1, SO-100, pendulum
"""

from __future__ import annotations

import argparse
import importlib.metadata
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

#: The fixed-base arms (and fixed-base hands, fingers, pendulums) of example-robot-data, by path ending.
ARMS = ("ur_description/urdf/", "panda_description/urdf/", "xarm_description/urdf/xarm7.urdf", "kinova.urdf",
        "z1_description/urdf/z1.urdf", "so_arm_description/urdf/", "baxter_description/urdf/baxter.urdf",
        "talos_left_arm.urdf", "double_pendulum_description/urdf/", "asr_twodof_description/urdf/",
        "finger_edu.urdf", "allegro_hand_description/urdf/")
QUICK = {("ur5_robot.urdf", "tool0"), ("panda.urdf", "panda_hand_tcp"), ("xarm7.urdf", "link_eef"),
         ("z1.urdf", "gripperMover"), ("so100.urdf", "jaw"), ("double_pendulum.urdf", "link2")}


def is_arm(rel) -> bool:
    """Whether the file (its path under ``robots/``) is one of :data:`ARMS`: a folder or an exact file name."""
    return any(rel.startswith(a) if a.endswith("/") else (rel == a or rel.endswith("/" + a)) for a in ARMS)


def urdfs():
    dist = importlib.metadata.distribution("example-robot-data")
    found = sorted(str(f).replace("\\", "/") for f in dist.files or () if str(f).endswith(".urdf"))
    return [(f.split("robots/")[-1], Path(dist.locate_file(f))) for f in found]


def leaves(path):
    """``[(leaf link, moving joints on its path)]``: links that are no joint's parent, reached through a moving joint."""
    root = ET.parse(path).getroot()
    joints = {j.get("name"): (j.get("type"), j.find("parent").get("link"), j.find("child").get("link"))
              for j in root.findall("joint")}
    parents = {p for _, p, _ in joints.values()}
    by_child = {c: (t, p) for t, p, c in joints.values()}
    out = []
    for link in (ln.get("name") for ln in root.findall("link")):
        if link in parents or link not in by_child:
            continue
        n, at = 0, link
        while at in by_child:
            t, at = by_child[at]
            n += t in ("revolute", "continuous", "prismatic")
        if n:
            out.append((link, n))
    return out


def child(path, tip, limit_s):
    """In the subprocess: print ``J <cpu s> <form>|<why>`` then ``S <cpu s> <summary>`` (or ``E <message>``)."""
    import signal

    from symkin.errors import SymkinError
    from symkin.io.urdf import from_urdf
    from symkin.model.form import auto_form

    chain = from_urdf(path, tip=tip)
    form, why = auto_form(chain)
    t0 = time.process_time()
    J = chain.jacobian()
    print(f"J {time.process_time() - t0:.2f} {J.form}|{why}", flush=True)
    signal.alarm(int(limit_s))
    t0 = time.process_time()
    try:
        s = chain.singularities()
        print(f"S {time.process_time() - t0:.2f} {len(tuple(s))} conditions ({s.method}, {len(s.task)} rows)",
              flush=True)
    except SymkinError as exc:
        print(f"E {time.process_time() - t0:.2f} {type(exc).__name__}: {' '.join(str(exc).split())[:150]}",
              flush=True)


def run(path, tip, limit_j, limit_s):
    """``(J seconds or message, form, why, singular-set seconds or message)`` from one subprocess."""
    cmd = [sys.executable, __file__, "--child", str(path), tip, str(limit_s)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        out, err = proc.communicate(timeout=limit_j + limit_s + 15)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate()
    j, form, why, s = f"> {limit_j + limit_s} s", "?", "", "-"
    for line in out.splitlines():
        tag, _, rest = line.partition(" ")
        if tag == "J":
            secs, _, fw = rest.partition(" ")
            j, (form, _, why) = secs, fw.partition("|")
            s = f"> {limit_s} s (stopped)"
        elif tag == "S":
            s = rest
        elif tag == "E":
            s = rest
    if j.startswith(">") and err.strip():
        j = err.strip().splitlines()[-1][:120]
    return j, form, why, s


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a subset of robots and tips")
    ap.add_argument("--limit-j", type=float, default=60, help="seconds allowed for J (default 60)")
    ap.add_argument("--limit-s", type=float, default=60, help="seconds allowed for the singular set (default 60)")
    ap.add_argument("--child", nargs=3, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        return child(args.child[0], args.child[1], float(args.child[2]))
    print(f"{'robot':32} {'tip':28} {'dof':>3} {'form (why)':48} {'J s':>8}  singular set")
    for rel, path in urdfs():
        if not is_arm(rel):
            print(f"{rel:32} skipped: floating-base or mobile robot (legged, humanoid, flying or wheeled base)")
            continue
        if not leaves(path) and not args.quick:
            print(f"{rel:32} skipped: no link reached through a moving joint")
        for tip, n in leaves(path):
            if args.quick and (rel.split("/")[-1], tip) not in QUICK:
                continue
            j, form, why, s = run(path, tip, args.limit_j, args.limit_s)
            print(f"{rel.split('/')[-1]:32} {tip:28} {n:>3} {form + ' (' + why + ')':48} {j:>8}  {s}", flush=True)


if __name__ == "__main__":
    main()
