"""Benchmark: numeric Jacobian and FK evaluation (PUMA 560, UR5) against Pinocchio and peers.

Times, in one run and interleaved (each round runs every contender once, in a
rotated order), wall clock by ``time.perf_counter``, medians over the rounds:

* the base-frame geometric Jacobian ``chain.jacobian(frame=0)`` (6 x 6, rows
  ``[V; ω]`` of the last frame's origin in {0}) -- Pinocchio's
  ``computeFrameJacobian(model, data, q, fid, LOCAL_WORLD_ALIGNED)`` of the
  last frame is the reference;
* the forward kinematics ``chain.transform(N)`` (4 x 4) -- Pinocchio's
  ``forwardKinematics`` + ``updateFramePlacement`` + ``data.oMf[fid].homogeneous``.

Single call (µs/call; ratio = t / t_pinocchio; goals C <= 1x, numpy <= 5x):
Pinocchio, symkin's numpy backend ``f(q)``, its C backend ``f(q)`` and
``f(q, out=...)``, plain ``sympy.lambdify([q], J, "numpy", cse=True)``, and,
if importable, the Robotics Toolbox ``DHRobot.jacob0`` / ``fkine`` (a robot
built from symkin's DH rows) and modern_robotics ``JacobianSpace`` /
``FKinSpace`` (screw axes from symkin's FK at q = 0).

Batch of ``--batch`` configurations (µs/config; speed-up = t_pinocchio_loop /
t, goal >= 25x; ratio to the memory floor, goal <= 2.5x): a Python loop over
Pinocchio (results stored into a preallocated array), symkin's numpy and C
backends with and without ``out=``, and the memory floor -- writing an
array of the output's size (``out[...] = 1.0`` on a preallocated array, and
``np.empty`` + fill). Allocating contenders are compared with the
``np.empty`` + fill floor, ``out=`` contenders with the preallocated one.

symkin's Jacobian and FK are checked against Pinocchio (max |diff|) at a
few random configurations, for both backends, single and batch; the peers
too (modern_robotics' space Jacobian ``[ω; v_O]`` is converted to the
end-effector point: ``v_p = v_O + ω × p``).

The Pinocchio model is built independently from the same DH numbers (the
``(convention, α, a, d, θ)`` of each ``link.dh`` row with the published
parameters substituted) through this file's own numpy DH -> SE3 helper.

Usage::

    python benchmarks/bench_numeric.py [--batch N] [--rounds R] [--batch-rounds B]
                                       [--block-ms MS] [--no-peers]
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time

import numpy as np
import sympy as sp

import symkin
from symkin.numeric import c_available

import pinocchio as pin

ROBOTS = {"puma560": symkin.robots.puma560, "ur5": symkin.robots.ur5}


# ---------------------------------------------------------------------------
# An independent DH -> Pinocchio model (copied from the tier-3 test helper)
# ---------------------------------------------------------------------------

def _rot_x(t):
    c, s = np.cos(t), np.sin(t)
    return pin.SE3(np.array([[1, 0, 0], [0, c, -s], [0, s, c]]), np.zeros(3))


def _rot_z(t):
    c, s = np.cos(t), np.sin(t)
    return pin.SE3(np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]), np.zeros(3))


def _trans_x(a):
    return pin.SE3(np.eye(3), np.array([a, 0.0, 0.0]))


def _trans_z(d):
    return pin.SE3(np.eye(3), np.array([0.0, 0.0, d]))


def dh_split(convention, alpha, a, d, theta, kind):
    """``(C_pre, C_post)`` with step = C_pre · M(q) · C_post (M = RotZ or TransZ).

    modified DH (Craig): RotX(α_{i-1}) TransX(a_{i-1}) RotZ(θ_i) TransZ(d_i);
    standard DH:         RotZ(θ_i) TransZ(d_i) TransX(a_i) RotX(α_i).
    ``theta`` (R) or ``d`` (P) is the constant part only (the joint offset).
    """
    if convention == "modified":
        head = _rot_x(alpha) * _trans_x(a)
        if kind == "R":
            return head, _rot_z(theta) * _trans_z(d)
        if kind == "P":
            return head * _rot_z(theta), _trans_z(d)
        return head * _rot_z(theta) * _trans_z(d), None
    tail = _trans_x(a) * _rot_x(alpha)
    if kind == "R":
        return pin.SE3.Identity(), _rot_z(theta) * _trans_z(d) * tail
    if kind == "P":
        return _rot_z(theta), _trans_z(d) * tail
    return _rot_z(theta) * _trans_z(d) * tail, None


def dh_numbers(link):
    """The row's (convention, α, a, d, θ) as floats, joint variable set to 0."""
    convention, *vals = link.dh
    q = link.joint.variable
    if q is not None:
        slot = {"R": 3, "P": 2}[link.kind]   # θ for R, d for P
        assert sp.diff(vals[slot], q) == 1, f"expected variable + offset, got {vals[slot]}"
        vals = [v.subs(q, 0) if j == slot else v for j, v in enumerate(vals)]
    assert not any(sp.sympify(v).free_symbols for v in vals), f"unsubstituted DH value in {link.dh}"
    return (convention, *(float(v) for v in vals))


def build_model(chain):
    """``(model, frame_ids)`` of a numeric DH chain; ``frame_ids[i-1]`` is symkin's frame i."""
    model = pin.Model()
    parent, placement = 0, pin.SE3.Identity()
    frame_ids = []
    for i, link in enumerate(chain.links, start=1):
        convention, alpha, a, d, theta = dh_numbers(link)
        pre, post = dh_split(convention, alpha, a, d, theta, link.kind)
        if link.kind == "fixed":
            placement = placement * pre
        else:
            jm = pin.JointModelRZ() if link.kind == "R" else pin.JointModelPZ()
            parent = model.addJoint(parent, jm, placement * pre, f"joint_{i}")
            placement = post
        frame_ids.append(model.addFrame(pin.Frame(f"frame_{i}", parent, placement, pin.FrameType.OP_FRAME)))
    assert model.nq == model.nv == chain.dof
    return model, frame_ids


# ---------------------------------------------------------------------------
# Optional peers
# ---------------------------------------------------------------------------

def try_import(name):
    try:
        return __import__(name), None
    except Exception as exc:  # ImportError, or a broken dependency
        return None, f"{type(exc).__name__}: {exc}"


def rtb_robot(rtb, numeric_chain):
    """A ``DHRobot`` from symkin's (numeric) DH rows: same frames as symkin."""
    links = []
    for link in numeric_chain.links:
        if link.kind != "R":
            raise NotImplementedError("only revolute rows are mapped to RTB here")
        convention, alpha, a, d, theta = dh_numbers(link)
        cls = rtb.RevoluteMDH if convention == "modified" else rtb.RevoluteDH
        links.append(cls(alpha=alpha, a=a, d=d, offset=theta))
    return rtb.DHRobot(links, name=numeric_chain.name + "-symkin-rows")


def mr_screws(chain, T_fns):
    """``(Slist, M)`` for modern_robotics: space screw axes at q = 0 and the home pose.

    Joint i's axis is the z axis of its joint frame in {0} at q = 0 (frame i
    in modified DH, frame i-1 in standard DH); v = -ω × p.
    """
    q0 = np.zeros(chain.dof)
    cols = []
    for i, link in enumerate(chain.links, start=1):
        if link.kind != "R":
            raise NotImplementedError("only revolute joints are mapped to modern_robotics here")
        frame = i if link.dh[0] == "modified" else i - 1
        T = T_fns[frame](q0)
        w, p = T[:3, 2], T[:3, 3]
        cols.append(np.concatenate([w, -np.cross(w, p)]))
    return np.array(cols).T, T_fns[chain.n_frames](q0)


# ---------------------------------------------------------------------------
# Timing helpers
# ---------------------------------------------------------------------------

def per_call(fn, n):
    """Mean seconds per call of ``fn()`` over ``n`` calls."""
    t0 = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t0) / n


def calibrate(fn, block_s):
    """Calls per timing block so that one block takes about ``block_s``."""
    n = 1
    while True:
        t = per_call(fn, n) * n
        if t > block_s / 4 or n > 1_000_000:
            return max(1, int(n * block_s / max(t, 1e-9)))
        n *= 4


def interleave(contenders, rounds, block_s=None):
    """Median seconds per call (batch: per batch) of each contender, rounds rotated.

    ``contenders``: dict name -> zero-argument callable. With ``block_s``
    each sample is the mean of a block of calls (single-call timing);
    without, each sample is one call (batch timing).
    """
    names = list(contenders)
    reps = {k: calibrate(f, block_s) for k, f in contenders.items()} if block_s else {k: 1 for k in names}
    samples = {k: [] for k in names}
    for r in range(rounds):
        order = names[r % len(names):] + names[:r % len(names)]
        for k in order:
            samples[k].append(per_call(contenders[k], reps[k]))
    return {k: statistics.median(v) for k, v in samples.items()}


# ---------------------------------------------------------------------------
# One robot
# ---------------------------------------------------------------------------

class Bench:
    def __init__(self, name, robot, args, rtb, mr):
        self.name = name
        chain = robot()
        self.chain = chain
        n = chain.n_frames
        self.dof = chain.dof
        params = chain.parameters
        t0 = time.perf_counter()
        J = chain.jacobian(frame=0)
        T = chain.transform(n)
        self.t_derive = time.perf_counter() - t0

        t0 = time.perf_counter()
        self.J = {b: J.lambdify(backend=b) for b in self.backends}
        self.T = {b: symkin.lambdify([chain.coordinates], T, backend=b, params=params) for b in self.backends}
        self.t_lambdify = time.perf_counter() - t0
        self.ops = {"J": self.J["numpy"].ops, "T": self.T["numpy"].ops}

        num = {k: v for k, v in params.items()}
        qs = list(chain.coordinates)
        self.sp_J = sp.lambdify([qs], J.matrix.xreplace(num), "numpy", cse=True)
        self.sp_T = sp.lambdify([qs], sp.Matrix(T).xreplace(num), "numpy", cse=True)

        self.model, self.frame_ids = build_model(chain.subs())
        self.data = self.model.createData()
        self.fid = self.frame_ids[-1]

        self.rtb = self.mr = None
        self.peer_notes = []
        if rtb is not None:
            try:
                self.rtb = rtb_robot(rtb, chain.subs())
            except Exception as exc:  # noqa: BLE001 - report, do not fail the benchmark
                self.peer_notes.append(f"RTB model failed: {type(exc).__name__}: {exc}")
        if mr is not None:
            try:
                T_fns = [symkin.lambdify([chain.coordinates], chain.transform(i), params=params)
                         for i in range(n + 1)]
                self.mr_S, self.mr_M = mr_screws(chain, T_fns)
                self.mr = mr
            except Exception as exc:  # noqa: BLE001
                self.peer_notes.append(f"modern_robotics setup failed: {type(exc).__name__}: {exc}")

        rng = np.random.default_rng(args.seed)
        self.Q = rng.uniform(-np.pi, np.pi, size=(args.batch, self.dof))
        self.q = self.Q[0].copy()
        self.checks_q = rng.uniform(-np.pi, np.pi, size=(args.checks, self.dof))

    @property
    def backends(self):
        return ("numpy", "c") if c_available() else ("numpy",)

    # -- Pinocchio ------------------------------------------------------------
    def pin_J(self, q):
        return pin.computeFrameJacobian(self.model, self.data, q, self.fid, pin.LOCAL_WORLD_ALIGNED)

    def pin_T(self, q):
        pin.forwardKinematics(self.model, self.data, q)
        pin.updateFramePlacement(self.model, self.data, self.fid)
        return self.data.oMf[self.fid].homogeneous

    # -- peers -----------------------------------------------------------------
    def mr_J_geometric(self, q):
        """modern_robotics' space Jacobian [ω; v_O] -> [v_p; ω] at the end-effector origin."""
        Js = self.mr.JacobianSpace(self.mr_S, q)
        p = self.mr.FKinSpace(self.mr_M, self.mr_S, q)[:3, 3]
        w, v = Js[:3], Js[3:]
        return np.vstack([v + np.cross(w.T, p).T, w])

    # -- checks ------------------------------------------------------------------
    def check(self):
        """Max |diff| against Pinocchio, per quantity and route."""
        res = {}

        def upd(key, a, b):
            res[key] = max(res.get(key, 0.0), float(np.max(np.abs(np.asarray(a, dtype=float) - b))))

        Qc = np.ascontiguousarray(self.checks_q)
        for kind, fns, sp_f, pin_f in (("J", self.J, self.sp_J, self.pin_J), ("FK", self.T, self.sp_T, self.pin_T)):
            ref = np.array([pin_f(q).copy() for q in Qc])
            for b, f in fns.items():
                for q, r in zip(Qc, ref):
                    upd(f"{kind} symkin {b} f(q)", f(q), r)
                upd(f"{kind} symkin {b} batch", f(Qc), ref)
                out = np.empty(ref.shape)
                f(Qc, out=out)
                upd(f"{kind} symkin {b} batch out=", out, ref)
            for q, r in zip(Qc, ref):
                upd(f"{kind} sympy.lambdify", sp_f(q), r)
            if self.rtb is not None:
                for q, r in zip(Qc, ref):
                    upd(f"{kind} RTB", self.rtb.jacob0(q) if kind == "J" else self.rtb.fkine(q).A, r)
            if self.mr is not None:
                for q, r in zip(Qc, ref):
                    got = self.mr_J_geometric(q) if kind == "J" else self.mr.FKinSpace(self.mr_M, self.mr_S, q)
                    upd(f"{kind} modern_robotics", got, r)
        return res

    # -- timing ------------------------------------------------------------------
    def single(self, kind, args):
        q = self.q
        fns = self.J if kind == "J" else self.T
        shape = (6, self.dof) if kind == "J" else (4, 4)
        c = {}
        c["Pinocchio"] = (lambda: self.pin_J(q)) if kind == "J" else (lambda: self.pin_T(q))
        f_np = fns["numpy"]
        c["symkin numpy f(q)"] = lambda: f_np(q)
        if "c" in fns:
            f_c = fns["c"]
            out = np.empty(shape)
            c["symkin C f(q)"] = lambda: f_c(q)
            c["symkin C f(q, out=)"] = lambda: f_c(q, out=out)
        sp_f = self.sp_J if kind == "J" else self.sp_T
        c["sympy.lambdify cse"] = lambda: sp_f(q)
        if self.rtb is not None:
            r = self.rtb
            c["RTB jacob0" if kind == "J" else "RTB fkine"] = (lambda: r.jacob0(q)) if kind == "J" else (lambda: r.fkine(q))
        if self.mr is not None:
            mr, S, M = self.mr, self.mr_S, self.mr_M
            c["MR JacobianSpace" if kind == "J" else "MR FKinSpace"] = (
                (lambda: mr.JacobianSpace(S, q)) if kind == "J" else (lambda: mr.FKinSpace(M, S, q)))
        for f in c.values():  # warm-up
            for _ in range(20):
                f()
        return interleave(c, args.rounds, args.block_ms / 1000)

    def batch(self, kind, args):
        Q = self.Q
        N = len(Q)
        fns = self.J if kind == "J" else self.T
        shape = (N, 6, self.dof) if kind == "J" else (N, 4, 4)
        out_pin = np.empty(shape)
        model, data, fid = self.model, self.data, self.fid

        if kind == "J":
            def pin_loop():
                for k in range(N):
                    out_pin[k] = pin.computeFrameJacobian(model, data, Q[k], fid, pin.LOCAL_WORLD_ALIGNED)
        else:
            def pin_loop():
                oMf = data.oMf
                for k in range(N):
                    pin.forwardKinematics(model, data, Q[k])
                    pin.updateFramePlacement(model, data, fid)
                    out_pin[k] = oMf[fid].homogeneous

        c = {"Pinocchio loop": pin_loop}
        outs = {b: np.empty(shape) for b in fns}
        for b, f in fns.items():
            label = "numpy" if b == "numpy" else "C"
            c[f"symkin {label} f(Q)"] = (lambda f=f: f(Q))
            c[f"symkin {label} f(Q, out=)"] = (lambda f=f, o=outs[b]: f(Q, out=o))
        floor = np.empty(shape)
        floor.fill(0.0)  # touch the pages

        def floor_prealloc():
            floor[...] = 1.0

        def floor_alloc():
            a = np.empty(shape)
            a.fill(1.0)
            return a

        c["floor: out[...] = 1.0"] = floor_prealloc
        c["floor: np.empty + fill"] = floor_alloc
        for f in c.values():  # warm-up: C compile is done; this starts the OpenMP threads
            f()
        t = interleave(c, args.batch_rounds)
        return {k: v / N for k, v in t.items()}


# ---------------------------------------------------------------------------
# Report
# ---------------------------------------------------------------------------

def us(t):
    return t * 1e6


def goal_single(name):
    if name.startswith("symkin C"):
        return 1.0
    if name.startswith("symkin numpy"):
        return 5.0
    return None


def print_single(kind, t):
    ref = t["Pinocchio"]
    print(f"  single call, {kind}:  {'contender':24s} {'µs/call':>9s} {'ratio':>8s}   goal")
    for k, v in t.items():
        g = goal_single(k)
        mark = "" if g is None else f"<= {g:.0f}x  {'met' if v / ref <= g else 'MISSED'}"
        print(f"  {'':17s}{k:24s} {us(v):9.3f} {v / ref:7.2f}x   {mark}")


def print_batch(kind, t, N):
    ref = t["Pinocchio loop"]
    fl_pre, fl_alloc = t["floor: out[...] = 1.0"], t["floor: np.empty + fill"]
    print(f"  batch of {N}, {kind}:  {'contender':24s} {'µs/config':>9s} {'speed-up':>9s} {'/floor':>7s}"
          f" {'/prealloc':>9s}   goals, C backend (speed-up >= 25x, /floor <= 2.5x)")
    for k, v in t.items():
        floor = fl_pre if ("out=" in k or k.startswith("floor: out")) else fl_alloc
        row = f"  {'':17s}{k:24s} {us(v):9.3f} {ref / v:8.1f}x {v / floor:6.2f}x {v / fl_pre:8.2f}x"
        if k.startswith("symkin C"):
            ok1, ok2 = ref / v >= 25, v / floor <= 2.5
            row += f"   {'met' if ok1 else 'MISSED'} / {'met' if ok2 else 'MISSED'}"
        print(row)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--batch", type=int, default=100_000, help="configurations in the batch (default 1e5)")
    ap.add_argument("--rounds", type=int, default=41, help="interleaved rounds, single-call timing")
    ap.add_argument("--batch-rounds", type=int, default=11, help="interleaved rounds, batch timing")
    ap.add_argument("--block-ms", type=float, default=2.0, help="length of one single-call timing block (ms)")
    ap.add_argument("--checks", type=int, default=5, help="random configurations for the agreement check")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--no-peers", action="store_true", help="skip the Robotics Toolbox and modern_robotics")
    args = ap.parse_args(argv)
    wall0 = time.perf_counter()

    rtb, rtb_reason = (None, "skipped (--no-peers)") if args.no_peers else try_import("roboticstoolbox")
    mr, mr_reason = (None, "skipped (--no-peers)") if args.no_peers else try_import("modern_robotics")

    print("symkin numeric evaluation vs Pinocchio: base-frame geometric Jacobian [v; w] of the last frame, FK 4x4")
    print(f"  python {platform.python_version()}, numpy {np.__version__}, sympy {sp.__version__}, "
          f"pinocchio {pin.__version__}, CPUs {os.cpu_count()}, {platform.processor() or platform.machine()}")
    env = ", ".join(f"{k}={os.environ.get(k)!r}" for k in ("OPENBLAS_CORETYPE", "OMP_NUM_THREADS", "OMP_WAIT_POLICY"))
    print(f"  {env}; C backend available: {c_available()}")
    print(f"  load average at start: {' '.join(f'{x:.2f}' for x in os.getloadavg())} (other processes share the CPUs)")
    print(f"  roboticstoolbox: {rtb.__version__ if rtb else rtb_reason}")
    print(f"  modern_robotics: {getattr(mr, '__version__', 'imported') if mr else mr_reason}")
    print(f"  timing: time.perf_counter, medians; single call: {args.rounds} interleaved rounds of ~{args.block_ms:g} ms"
          f" blocks (order rotated each round); batch: {args.batch_rounds} interleaved rounds")
    noop = lambda: None  # noqa: E731
    print(f"  Python loop + call of a no-op lambda: {us(interleave({'noop': noop}, 5, 0.01)['noop']):.3f} µs/call")
    print()

    for name, robot in ROBOTS.items():
        b = Bench(name, robot, args, rtb, mr)
        print(f"=== {name} (dof {b.dof}; derive J + FK {b.t_derive:.2f} s, symkin.lambdify x4 {b.t_lambdify:.2f} s;"
              f" ops after CSE: J {b.ops['J']}, FK {b.ops['T']})")
        for note in b.peer_notes:
            print(f"  note: {note}")
        errs = b.check()
        print(f"  agreement with Pinocchio, max |diff| over {args.checks} random configurations:")
        for k, v in errs.items():
            print(f"    {k:32s} {v:.1e}")
        for kind in ("J", "FK"):
            print_single(kind, b.single(kind, args))
        for kind in ("J", "FK"):
            print_batch(kind, b.batch(kind, args), args.batch)
        print(flush=True)

    print(f"load average at end: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print(f"total wall time {time.perf_counter() - wall0:.0f} s")


if __name__ == "__main__":
    main()
