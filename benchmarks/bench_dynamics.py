"""Benchmark: the dynamics programs (customised Newton–Euler τ, composite-body M, g) against Kane, Lagrange and Pinocchio.

Symbolic (CPU seconds, SymPy's cache cleared first; operations as
``Program.count_ops()`` -- SymPy's ``count_ops``, sin/cos and powers
included -- and as multiplications + additions from the visual count):

* symkin: ``inverse_dynamics_program`` (τ, no friction), ``mass_matrix_program``
  (M, composite bodies), ``gravity_program`` (g) for the planar 2/3/6-link
  arms (general planar bodies: mass, centre of mass, ZZ), the PUMA 560 with
  Khalil's general standard parameters, and random 6/12/30-axis DH chains;
* peers in the same run: ``sympy.physics.mechanics.KanesMethod`` (planar 2/3/6;
  the PUMA 560 with ``--full``, seconds more) and ``LagrangesMethod`` (planar 2/3),
  their ``τ = M q̈ − forcing`` counted after ``sympy.cse``;
* SYMORO's published count for the PUMA-type arm is quoted, not run;
* τ in the base parameters (Khalil's minimum-operation model:
  :meth:`~symkin.dynamics.base_parameters.BaseParameters.inverse_dynamics_program`)
  for the PUMA 560 and the random chains, the base parameters' time included.

Numeric: the UR5 (catalogue geometry) with its published inertials
(:func:`symkin.robots.with_published_inertia`), the same model built in Pinocchio from the DH numbers by the test
suite's independent builder; symkin's C backend τ, M, g, h one call from
Python and a batch of ``--batch`` states against Pinocchio's ``rnea``,
``crba``, ``computeGeneralizedGravity``, ``nonLinearEffects``,
``computeCoriolisMatrix`` (symkin's C program, Christoffel) and ``aba``
(symkin's articulated-body program); the kernels alone on one packed
state (the C-level cost); the peak memory of a batch against the floor
of its inputs and result. Values are checked against Pinocchio first.
Nothing is asserted.

Usage::

    python benchmarks/bench_dynamics.py [--full] [--batch N] [--rounds R]
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np
import sympy as sp
from sympy.core.cache import clear_cache

HERE = os.path.dirname(__file__)
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "tests"))

import pinocchio as pin  # noqa: E402

import symkin  # noqa: E402
from symkin import Body, SerialChain, coordinates  # noqa: E402
from symkin.dynamics.programs import gravity_program, inverse_dynamics_program, mass_matrix_program  # noqa: E402
from symkin.dynamics.programs import nonlinear_effects_program  # noqa: E402
from bench_numeric import interleave  # noqa: E402
from support.pinocchio_dynamics import build_dynamics_model, random_body  # noqa: E402

#: SYMORO's customised Newton–Euler inverse dynamics of the PUMA-type 6R arm with the general standard
#: parameters and friction, as quoted in issue 26 (Khalil and Kleinfinger 1987; Khalil and Dombre 2002, §9.5).
SYMORO_PUMA_TAU = {"mul": 399, "add": 350}


def mul_add(p) -> int:
    """Multiplications + additions (subtractions, negations and powers counted as one each) of a program."""
    v = sp.count_ops([e for _, e in p.assignments] + list(p.outputs), visual=True)
    counts = {str(s): c for s, c in (v.as_coefficients_dict().items())}
    return sum(int(c) for k, c in counts.items() if k in ("MUL", "ADD", "SUB", "NEG", "POW"))


def planar_chain(n):
    """A planar n-link arm (modified DH, lengths l_i) with general planar bodies: m_i, (cx_i, cy_i), ZZ_i."""
    qs = coordinates(" ".join(f"q_{i}" for i in range(1, n + 1)))
    ls = sp.symbols(f"l_1:{n + 1}", positive=True)
    rows = [{"theta": qs[0]}] + [{"a": ls[i - 1], "theta": qs[i]} for i in range(1, n)]
    arm = SerialChain.from_dh(rows, name=f"planar-{n}", parameters={str(l): 1.0 for l in ls})
    bodies = []
    for i in range(1, n + 1):
        m, cx, cy, zz = sp.symbols(f"m_{i} cx_{i} cy_{i} ZZc_{i}")
        bodies.append(Body(m, com=(cx, cy, 0), inertia=(0, 0, 0, 0, 0, zz)))
    return arm.with_inertia(bodies, gravity=(0, -symkin.model.inertia.GRAVITY, 0)), ls


def symkin_route(arm):
    out = {}
    for key, make in (("tau", lambda: inverse_dynamics_program(arm, False)), ("M", lambda: mass_matrix_program(arm)),
                      ("g", lambda: gravity_program(arm))):
        clear_cache()
        t0 = time.process_time()
        p = make()
        out[key] = (time.process_time() - t0, p.count_ops(), mul_add(p))
    return out


def _cse_counts(exprs):
    reps, red = sp.cse(list(exprs))
    allx = [e for _, e in reps] + list(red)
    return int(sum(sp.count_ops(e) for e in allx))


def kane_planar(n, lagrange=False):
    """τ = M q̈ − forcing of the planar n-link (same bodies) by KanesMethod or LagrangesMethod, counted after cse."""
    import sympy.physics.mechanics as me

    clear_cache()
    t0 = time.process_time()
    q = me.dynamicsymbols(f"q1:{n + 1}")
    u = me.dynamicsymbols(f"u1:{n + 1}")
    g = sp.Symbol("g")
    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    loads, bodies, kd = [], [], []
    prev_frame, joint = N, O
    for i in range(n):
        m, cx, cy, zz, l = sp.symbols(f"m_{i + 1} cx_{i + 1} cy_{i + 1} ZZc_{i + 1} l_{i + 1}")
        F = prev_frame.orientnew(f"F{i}", "Axis", [q[i], prev_frame.z])
        rate = q[i].diff() if lagrange else u[i]
        F.set_ang_vel(prev_frame, rate * prev_frame.z)
        com = joint.locatenew(f"C{i}", cx * F.x + cy * F.y)
        com.v2pt_theory(joint, N, F)
        body = me.RigidBody(f"B{i}", com, F, m, (me.inertia(F, 0, 0, zz), com))
        bodies.append(body)
        loads.append((com, -m * g * N.y))
        nxt = joint.locatenew(f"J{i + 1}", l * F.x)
        nxt.v2pt_theory(joint, N, F)
        prev_frame, joint = F, nxt
        kd.append(q[i].diff() - u[i])
    if lagrange:
        L = me.Lagrangian(N, *bodies)
        lm = me.LagrangesMethod(L, q, forcelist=loads, frame=N)
        lm.form_lagranges_equations()
        qdd = [x.diff().diff() for x in q]
        tau = lm.mass_matrix * sp.Matrix(qdd) - lm.forcing
    else:
        km = me.KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=kd)
        km.kanes_equations(bodies, loads)
        ud = [x.diff() for x in u]
        tau = km.mass_matrix * sp.Matrix(ud) - km.forcing
    t = time.process_time() - t0
    return t, int(sp.count_ops(tau)), _cse_counts(tau)


def kane_puma():
    """The PUMA 560 by KanesMethod with symkin's own link frames (DH) and general bodies about the origins."""
    import sympy.physics.mechanics as me

    arm = symkin.robots.puma560()
    clear_cache()
    t0 = time.process_time()
    n = arm.dof
    q = me.dynamicsymbols(f"q1:{n + 1}")
    u = me.dynamicsymbols(f"u1:{n + 1}")
    g = sp.Symbol("g")
    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    rep = dict(zip(arm.coordinates, q))
    prev, P = N, O
    bodies, loads, kd = [], [], []
    for i, step in enumerate(arm.steps):
        T = step.pre
        R0 = T[:3, :3]
        p = T[:3, 3].xreplace(rep)
        Fa = prev.orientnew(f"A{i}", "DCM", R0) if R0 != sp.eye(3) else prev  # N.dcm(A) = R0
        F = Fa.orientnew(f"F{i}", "Axis", [q[i], Fa.z])
        F.set_ang_vel(Fa, u[i] * Fa.z)
        Pi = P.locatenew(f"O{i + 1}", p[0] * prev.x + p[1] * prev.y + p[2] * prev.z)
        Pi.v2pt_theory(P, N, prev)
        sym = symkin.model.inertia.symbolic_body(i + 1)
        m = sym.mass
        c = sym.com
        com = Pi.locatenew(f"C{i + 1}", c[0] * F.x + c[1] * F.y + c[2] * F.z)
        com.v2pt_theory(Pi, N, F)
        I = sym.inertia
        body = me.RigidBody(f"B{i}", com, F, m, (me.inertia(F, I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[1, 2], I[0, 2]),
                                                 com))
        bodies.append(body)
        loads.append((com, -m * g * N.z))
        kd.append(q[i].diff() - u[i])
        prev, P = F, Pi
    km = me.KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=kd)
    km.kanes_equations(bodies, loads)
    tau = km.mass_matrix * sp.Matrix([x.diff() for x in u]) - km.forcing
    t = time.process_time() - t0
    return t, int(sp.count_ops(tau)), _cse_counts(tau), tau, (q, u)


def symbolic_table(full):
    print("Symbolic: derivation CPU s / count_ops / mul+add (SymPy cache cleared)")
    print(f"{'chain':12s} {'tau s':>7s} {'tau ops':>8s} {'m+a':>6s} {'ops/ax':>7s} {'M s':>6s} {'M ops':>7s} "
          f"{'m+a':>6s} {'g s':>6s} {'g ops':>6s} {'m+a':>5s}")
    cases = {f"planar-{n}": (lambda n=n: planar_chain(n)[0]) for n in (2, 3, 6)}
    cases["puma560"] = lambda: symkin.robots.puma560().with_inertia("symbolic")
    for n in (6, 12, 30):
        cases[f"random-{n}"] = lambda n=n: symkin.robots.random_dh_chain(n, seed=n).with_inertia("symbolic")
    results = {}
    for name, make in cases.items():
        arm = make()
        r = results[name] = symkin_route(arm)
        print(f"{name:12s} {r['tau'][0]:7.2f} {r['tau'][1]:8d} {r['tau'][2]:6d} {r['tau'][1] / arm.dof:7.1f} "
              f"{r['M'][0]:6.2f} {r['M'][1]:7d} {r['M'][2]:6d} {r['g'][0]:6.2f} {r['g'][1]:6d} {r['g'][2]:5d}")
    p = results["puma560"]["tau"]
    print(f"\nPUMA 560 τ: symkin {p[1]} ops ({p[2]} mul+add, no friction); SYMORO (published, with friction) "
          f"{SYMORO_PUMA_TAU['mul']} mul + {SYMORO_PUMA_TAU['add']} add = {sum(SYMORO_PUMA_TAU.values())}")
    print("\nPeers: τ = M q̈ − forcing (CPU s, count_ops raw, count_ops after cse) against symkin's τ program")
    rows = [(f"planar-{n}", "KanesMethod", lambda n=n: kane_planar(n)) for n in (2, 3, 6)]
    rows += [(f"planar-{n}", "LagrangesMethod", lambda n=n: kane_planar(n, lagrange=True)) for n in (2, 3)]
    if full:
        rows.append(("puma560", "KanesMethod", lambda: kane_puma()[:3]))
    else:
        print("  (the PUMA 560 by KanesMethod with --full: seconds more)")
    for name, peer, run in rows:
        t, raw, cse = run()
        s = results[name]["tau"]
        print(f"  {name:10s} {peer:16s} {t:7.2f} s {raw:8d} raw {cse:7d} cse   symkin {s[0]:.2f} s {s[1]} ops: "
              f"time {t / s[0]:6.1f}x, ops(cse) {cse / s[1]:5.1f}x")


#: moro's planar 3-link M, C, g as issue 26 quotes it (not run here).
MORO_PLANAR_3 = 135.0


def moro_line():
    """The planar 3-link's M, C, g: closed forms by each route and programs, against moro's quoted time."""
    out = {}
    for label, kw in (("closed, Lagrange", dict(method="lagrange")), ("closed, Newton-Euler", {}),
                      ("programs", dict(form="program"))):
        times = []
        for _ in range(3):
            arm = planar_chain(3)[0]
            clear_cache()
            t0 = time.process_time()
            arm.mass_matrix(**kw), arm.coriolis_matrix(**kw), arm.gravity_torques(**kw)
            times.append(time.process_time() - t0)
        out[label] = min(times)
    print("\nPlanar 3-link M, C, g (best of 3, CPU s) against moro's quoted "
          f"{MORO_PLANAR_3:.0f} s: " + ", ".join(f"{k} {v:.3f} s ({MORO_PLANAR_3 / v:.0f}x)" for k, v in out.items()))


def base_table():
    """τ in the base parameters (Khalil's minimum-operation model): the program on π' = B π_b."""
    from symkin.dynamics.base_parameters import base_parameters

    print("\nτ in the base parameters (the program run on π' = B π_b; base parameters by the rules): "
          "CPU s / count_ops / mul+add / per axis")
    cases = {"puma560": symkin.robots.puma560}
    for n in (6, 12, 30):
        cases[f"random-{n}"] = lambda n=n: symkin.robots.random_dh_chain(n, seed=n)
    for name, make in cases.items():
        arm = make()
        clear_cache()
        t0 = time.process_time()
        bp = base_parameters(arm, method="rules")
        p = bp.inverse_dynamics_program(arm, friction=False)
        t = time.process_time() - t0
        print(f"  {name:10s} {bp.rank:4d} base parameters  {t:6.2f} s {p.count_ops():6d} {mul_add(p):6d} "
              f"{p.count_ops() / arm.dof:6.1f} per axis")


def ur5_with_bodies():
    arm = symkin.robots.with_published_inertia(symkin.robots.ur5(numeric=True))
    return arm, "the catalogue's published inertials (robots.with_published_inertia)"


def more_programs():
    """The Coriolis matrix and the articulated-body forward dynamics of the PUMA 560, as programs."""
    from symkin.dynamics.articulated import forward_dynamics_program
    from symkin.dynamics.coriolis_program import coriolis_program

    arm = symkin.robots.puma560().with_inertia("symbolic")
    tau = inverse_dynamics_program(arm, False).count_ops()
    clear_cache()
    t0 = time.process_time()
    C = coriolis_program(arm)
    tc = time.process_time() - t0
    clear_cache()
    t0 = time.process_time()
    fd = forward_dynamics_program(arm)
    tf = time.process_time() - t0
    print(f"\nPUMA 560 C(q, q̇) (Christoffel, from M's program): {C.count_ops()} ops ({C.count_ops() / tau:.2f}x τ's "
          f"{tau}), {tc:.2f} s; q̈ by the articulated-body algorithm: {fd.count_ops()} ops, {tf:.2f} s")


def numeric_table(batch, rounds):
    rng = np.random.default_rng(0)
    arm, what = ur5_with_bodies()
    model, G = build_dynamics_model(arm)
    data = model.createData()
    n = arm.dof
    from symkin.dynamics.articulated import forward_dynamics_program
    from symkin.dynamics.coriolis_program import coriolis_program

    progs = {"tau": inverse_dynamics_program(arm, False), "M": mass_matrix_program(arm), "g": gravity_program(arm),
             "h": nonlinear_effects_program(arm), "C": coriolis_program(arm), "fd": forward_dynamics_program(arm, False)}
    fc = {k: p.lambdify(backend="c") for k, p in progs.items()}
    print(f"\nNumeric: UR5 with {what}; ops τ {progs['tau'].count_ops()}, M {progs['M'].count_ops()}, "
          f"g {progs['g'].count_ops()}, h {progs['h'].count_ops()}")

    def crba(q):
        M = pin.crba(model, data, q)
        return np.triu(M) + np.triu(M, 1).T

    worst = 0.0
    for _ in range(20):
        q, v, a = rng.uniform(-np.pi, np.pi, n), rng.normal(size=n), rng.normal(size=n)
        worst = max(worst, np.abs(fc["tau"](q, v, a) - pin.rnea(model, data, q, v, a)).max(),
                    np.abs(fc["M"](q) - crba(q)).max(),
                    np.abs(fc["g"](q) - pin.computeGeneralizedGravity(model, data, q)).max(),
                    np.abs(fc["h"](q, v) - pin.nonLinearEffects(model, data, q, v)).max(),
                    np.abs(fc["C"](q, v) - pin.computeCoriolisMatrix(model, data, q, v)).max(),
                    np.abs(fc["fd"](q, v, a) - pin.aba(model, data, q, v, a)).max())
    print(f"  max |symkin - Pinocchio| over 20 states: {worst:.1e}")
    q, v, a = rng.uniform(-np.pi, np.pi, n), rng.normal(size=n), rng.normal(size=n)
    tau0 = pin.rnea(model, data, q, v, a)
    t = interleave({"pin rnea": lambda: pin.rnea(model, data, q, v, a), "symkin C tau": lambda: fc["tau"](q, v, a),
                    "pin crba": lambda: pin.crba(model, data, q), "symkin C M": lambda: fc["M"](q),
                    "pin gravity": lambda: pin.computeGeneralizedGravity(model, data, q),
                    "symkin C g": lambda: fc["g"](q),
                    "pin nonLinearEffects": lambda: pin.nonLinearEffects(model, data, q, v),
                    "symkin C h": lambda: fc["h"](q, v),
                    "pin computeCoriolisMatrix": lambda: pin.computeCoriolisMatrix(model, data, q, v),
                    "symkin C C": lambda: fc["C"](q, v),
                    "pin aba": lambda: pin.aba(model, data, q, v, tau0),
                    "symkin C fd": lambda: fc["fd"](q, v, tau0)}, rounds, block_s=0.05)
    print("  single call from Python (median µs)")
    for mine, ref in (("symkin C tau", "pin rnea"), ("symkin C M", "pin crba"), ("symkin C g", "pin gravity"),
                      ("symkin C h", "pin nonLinearEffects"), ("symkin C C", "pin computeCoriolisMatrix"),
                      ("symkin C fd", "pin aba")):
        print(f"    {mine:14s} {t[mine] * 1e6:7.2f}   {ref:26s} {t[ref] * 1e6:7.2f}   ratio {t[mine] / t[ref]:5.2f}")
    # the kernel alone (the generated C on one packed state, no argument handling): the C-level cost
    x3, x2, x1 = np.concatenate([q, v, a]), np.concatenate([q, v]), q.copy()
    outs = {k: np.empty(f.shape) for k, f in fc.items()}
    tk = interleave({"tau": lambda: fc["tau"]._kernel(x3, outs["tau"]), "M": lambda: fc["M"]._kernel(x1, outs["M"]),
                     "g": lambda: fc["g"]._kernel(x1, outs["g"]), "C": lambda: fc["C"]._kernel(x2, outs["C"]),
                     "fd": lambda: fc["fd"]._kernel(x3, outs["fd"]), "empty call": lambda: None}, rounds,
                    block_s=0.05)
    base = tk["empty call"]
    print("  the kernel alone, called on one packed state (median µs, a Python call's "
          f"{base * 1e6:.2f} µs subtracted): " + ", ".join(f"{k} {(tk[k] - base) * 1e6:.2f}"
                                                           for k in ("tau", "M", "g", "C", "fd")))
    levels = c_level({k: progs[k] for k in ("tau", "M", "g", "C", "fd")})
    if levels is None:
        print("  (no C compiler: the C-level timing is skipped)")
    else:
        print("  the exported C timed in C (cc -O2, best of 5 runs of 2e6 calls, ns per call): "
              + ", ".join(f"{k} {v:.0f}" for k, v in levels.items())
              + f";  against Pinocchio from Python here: τ {t['pin rnea'] * 1e9 / levels['tau']:.1f}x, "
              f"M {t['pin crba'] * 1e9 / levels['M']:.1f}x (its C++ alone is faster than from Python)")
    Q, V, A = rng.uniform(-np.pi, np.pi, (batch, n)), rng.normal(size=(batch, n)), rng.normal(size=(batch, n))

    def pin_loop(fn):
        def run():
            for k in range(batch):
                fn(k)
        return run

    tb = interleave({"symkin C tau": lambda: fc["tau"](Q, V, A), "symkin C M": lambda: fc["M"](Q),
                     "symkin C g": lambda: fc["g"](Q),
                     "pin rnea loop": pin_loop(lambda k: pin.rnea(model, data, Q[k], V[k], A[k])),
                     "pin crba loop": pin_loop(lambda k: pin.crba(model, data, Q[k]))}, rounds=3)
    import tracemalloc

    tracemalloc.start()
    fc["tau"](Q, V, A)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    floor = (Q.nbytes + V.nbytes + A.nbytes) + batch * n * 8   # the inputs and the result
    print(f"  batch of {batch:,}: τ's peak allocation {peak / 2**20:.1f} MiB beyond its inputs; memory floor "
          f"(inputs + result) {floor / 2**20:.1f} MiB; (inputs + peak) / floor = "
          f"{(Q.nbytes + V.nbytes + A.nbytes + peak) / floor:.2f}")
    print(f"  batch of {batch:,} (ns/state): symkin C τ {tb['symkin C tau'] / batch * 1e9:7.1f}, "
          f"M {tb['symkin C M'] / batch * 1e9:7.1f}, g {tb['symkin C g'] / batch * 1e9:7.1f};  "
          f"Pinocchio in a Python loop: rnea {tb['pin rnea loop'] / batch * 1e9:7.1f}, "
          f"crba {tb['pin crba loop'] / batch * 1e9:7.1f};  ratios τ {tb['symkin C tau'] / tb['pin rnea loop']:.3f}x, "
          f"M {tb['symkin C M'] / tb['pin crba loop']:.3f}x")


_HARNESS = r"""
#include <stdio.h>
#include <time.h>
#include "kernel.h"
int main(void) {
    double in[%(n_in)d], out[%(n_out)d], acc = 0.0;
    for (int k = 0; k < %(n_in)d; k++) in[k] = 0.1 * (k + 1);
    struct timespec t0, t1;
    const long N = %(calls)d;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (long i = 0; i < N; i++) {
        in[i %% %(n_in)d] += 1e-9;            /* a new state each call: nothing to hoist */
        %(name)s(in, out);
        acc += out[i %% %(n_out)d];
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    printf("%%.1f %%g\n", ((t1.tv_sec - t0.tv_sec) * 1e9 + (t1.tv_nsec - t0.tv_nsec)) / N, acc);
    return 0;
}
"""


def c_level(progs, calls=2_000_000):
    """ns per call of the exported C (:func:`symkin.core.code_export.c_code`), timed in C by a loop."""
    import subprocess
    import tempfile

    from symkin.core.code_export import c_code
    from symkin.numeric.c_build import compiler

    cc = compiler()
    if cc is None:
        return None
    out = {}
    with tempfile.TemporaryDirectory() as d:
        for k, p in progs.items():
            name = f"k_{k}"
            c, h = c_code(name, list(p.lambdify_args()), p, params=p.parameters or None)
            n_in = sum(len(g) for g in p.lambdify_args())
            n_out = len(p.outputs)
            for fname, text in (("kernel.c", c), ("kernel.h", h),
                                ("main.c", _HARNESS % dict(n_in=n_in, n_out=n_out, calls=calls, name=name))):
                with open(os.path.join(d, fname), "w") as f:
                    f.write(text.replace(f'#include "{name}.h"', '#include "kernel.h"'))
            exe = os.path.join(d, f"run_{k}")
            subprocess.run([cc, "-O2", "-o", exe, os.path.join(d, "main.c"), os.path.join(d, "kernel.c"), "-lm"],
                           check=True, capture_output=True)
            runs = [float(subprocess.run([exe], check=True, capture_output=True, text=True).stdout.split()[0])
                    for _ in range(5)]
            out[k] = min(runs)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--full", action="store_true", help="also the PUMA 560 by KanesMethod (seconds more)")
    ap.add_argument("--batch", type=int, default=100_000)
    ap.add_argument("--rounds", type=int, default=9)
    args = ap.parse_args(argv)
    symbolic_table(args.full)
    moro_line()
    base_table()
    more_programs()
    numeric_table(args.batch, args.rounds)


if __name__ == "__main__":
    main()
