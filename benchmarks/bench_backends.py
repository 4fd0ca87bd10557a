"""Benchmark: the UR5 Jacobian in every backend (numpy, C, JAX, PyTorch, CasADi) against Pinocchio, and Dask sweeps.

In one run, interleaved medians (``bench_numeric.interleave``), wall clock:

* single call ``f(q)`` of the base-frame Jacobian (6 x 6): symkin numpy, C,
  ``jax.jit`` (after warm-up, ``block_until_ready``), torch (float64 CPU
  tensors), CasADi (the ``Function`` called from Python with a numpy
  vector, and CasADi's own generated C compiled and called through ctypes
  on fixed buffers, as C/C++ optimal-control code calls it), Pinocchio's
  ``computeFrameJacobian(LOCAL_WORLD_ALIGNED)``;
* a batch of ``--batch`` configurations: numpy, C, jax (jit), torch (both
  run the C kernel for float64 on the CPU), their ``.pure`` element-wise
  programs (what runs under autodiff and on GPUs), and CasADi's ``map``
  for reference;
* the set-up times printed separately: symbolic derivation, lambdify per
  backend, JAX's trace + compile (first jitted call), CasADi's Function
  build.

Goals printed beside: jax and torch batches within 3x of the C backend;
CasADi single call <= 2x Pinocchio.

Dask: ``symkin.numeric.sweep`` of the PUMA 560's ``|det J|`` (the factored closed
form, compiled) over ``--sweep`` grid points with a local cluster of 1 and
of 2 worker processes (1 thread each); throughput and the workers' peak
resident memory. Goal: 2 workers >= 1.6x one worker.

Usage::

    python benchmarks/bench_backends.py [--batch N] [--rounds R] [--sweep N] [--no-sweep]
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))

import symkin  # noqa: E402

# JAX, PyTorch and Pinocchio are imported in main(), not here: Dask's worker processes re-import this
# file as their main module, and should not carry hundreds of MB of libraries they do not use.
jax = jnp = torch = pin = build_model = interleave = CasadiCall = None


def setup():
    arm = symkin.robots.ur5(numeric=True)
    t0 = time.perf_counter()
    J = arm.jacobian()
    times = {"derivation (closed form)": time.perf_counter() - t0}
    fns = {}
    for b in ("numpy", "c", "jax", "torch", "casadi"):
        t0 = time.perf_counter()
        fns[b] = J.lambdify(backend=b)
        times[f"lambdify {b}"] = time.perf_counter() - t0
    jit = jax.jit(fns["jax"])
    q0 = jnp.asarray(np.zeros(6))
    t0 = time.perf_counter()
    jit(q0).block_until_ready()
    times["jax trace + compile (one q)"] = time.perf_counter() - t0
    fns["jax pure"] = jax.jit(fns["jax"].pure)   # the element-wise program alone (XLA's own CPU code)
    fns["torch pure"] = fns["torch"].pure
    fns["jax"] = jit
    t0 = time.perf_counter()
    fns["casadi call"] = CasadiCall(fns["casadi"])
    times["CasadiCall (buffers)"] = time.perf_counter() - t0
    return arm, fns, times


def casadi_c(fc, q, out):
    """CasADi's own generated C for ``fc``, compiled here and called through ctypes on fixed buffers.

    This is how a C/C++ optimal-control code calls it (no Python DM
    conversion per call): ``f(arg, res, iw, w, mem)``.
    """
    import ctypes
    import subprocess
    import tempfile

    d = tempfile.mkdtemp(prefix="symkin-casadi-")
    here = os.getcwd()
    os.chdir(d)            # CasADi writes the file into the working directory
    try:
        src = os.path.join(d, fc.generate("ur5_jac.c", {"with_header": False}))
    finally:
        os.chdir(here)
    lib = os.path.join(d, "ur5_jac.so")
    subprocess.run(["cc", "-O3", "-march=native", "-shared", "-fPIC", src, "-o", lib], check=True)
    so = ctypes.CDLL(lib)
    fn = getattr(so, fc.name())
    n_iw, n_w = fc.sz_iw(), fc.sz_w()
    dp = ctypes.POINTER(ctypes.c_double)
    arg = (dp * max(fc.sz_arg(), 1))(q.ctypes.data_as(dp))
    res = (dp * max(fc.sz_res(), 1))(out.ctypes.data_as(dp))
    iw = (ctypes.c_longlong * max(n_iw, 1))()
    w = (ctypes.c_double * max(n_w, 1))()
    return lambda: fn(arg, res, iw, w, 0)


def single(arm, fns, rounds):
    model, fids = build_model(arm)
    data = model.createData()
    fid = fids[arm.n_frames - 1]
    rng = np.random.default_rng(0)
    q = rng.uniform(-np.pi, np.pi, 6)
    qj, qt = jnp.asarray(q), torch.as_tensor(q)
    ref = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
    got = {"numpy": fns["numpy"](q), "c": fns["c"](q), "jax": np.asarray(fns["jax"](qj)),
           "torch": fns["torch"](qt).numpy(), "casadi": np.array(fns["casadi"](q)),
           "casadi call": fns["casadi call"](q)}
    worst = max(np.abs(v - ref).max() for v in got.values())
    print(f"UR5 J, one configuration: max |diff| against Pinocchio over the backends {worst:.1e}")
    out = np.zeros(36)   # CasADi writes column-major
    cc = casadi_c(fns["casadi"], q, out)
    cc()
    assert np.abs(out.reshape(6, 6).T - ref).max() < 1e-12
    t = interleave({
        "pinocchio computeFrameJacobian": lambda: pin.computeFrameJacobian(model, data, q, fid,
                                                                           pin.LOCAL_WORLD_ALIGNED),
        "casadi generated C (ctypes)": cc,
        "symkin numpy": lambda: fns["numpy"](q),
        "symkin C": lambda: fns["c"](q),
        "symkin jax (jit)": lambda: fns["jax"](qj).block_until_ready(),
        "symkin torch": lambda: fns["torch"](qt),
        "symkin casadi (Function call)": lambda: fns["casadi"](q),
        "symkin casadi (CasadiCall)": lambda: fns["casadi call"](q),
    }, rounds, block_s=0.05)
    ref_t = t["pinocchio computeFrameJacobian"]
    for k, v in t.items():
        goal = "  (goal <= 2 for casadi)" if "symkin casadi" in k else ""
        print(f"  {k:32s} {v * 1e6:9.2f} µs/call   {v / ref_t:6.2f}x Pinocchio{goal}")


def batch(arm, fns, n, rounds):
    rng = np.random.default_rng(1)
    Q = rng.uniform(-np.pi, np.pi, (n, 6))
    Qj, Qt = jnp.asarray(Q), torch.as_tensor(Q)
    fns["jax"](Qj).block_until_ready()          # trace for this batch shape first
    fns["jax pure"](Qj).block_until_ready()
    t0 = time.perf_counter()
    fns["jax"](jnp.asarray(Q[:n // 2])).block_until_ready()
    print(f"\nbatch of {n:,}: (jax trace + compile for a new batch shape {time.perf_counter() - t0:.2f} s)")
    want = fns["c"](Q)
    for name, got in (("numpy", fns["numpy"](Q)), ("jax", np.asarray(fns["jax"](Qj))),
                      ("torch", fns["torch"](Qt).numpy()), ("jax pure", np.asarray(fns["jax pure"](Qj))),
                      ("torch pure", fns["torch pure"](Qt).numpy())):
        diff = np.abs(got - want)
        if not diff.max() < 1e-12:      # say where, so that a rare failure can be diagnosed
            i = np.unravel_index(np.nanargmax(diff), diff.shape)
            raise SystemExit(f"{name} differs from the C backend by {diff.max():.3e} at {i} (got {got[i]!r}, "
                             f"C {want[i]!r}, q = {Q[i[0]].tolist()}); {int((diff > 1e-12).sum())} entries off")
    cmap = fns["casadi"].map(n, "thread", 2)
    t = interleave({
        "symkin C": lambda: fns["c"](Q),
        "symkin numpy": lambda: fns["numpy"](Q),
        "symkin jax (jit)": lambda: fns["jax"](Qj).block_until_ready(),
        "symkin torch": lambda: fns["torch"](Qt),
        "jax .pure (XLA element-wise)": lambda: fns["jax pure"](Qj).block_until_ready(),
        "torch .pure (eager element-wise)": lambda: fns["torch pure"](Qt),
        "casadi map (2 threads)": lambda: cmap(Q.T),
    }, rounds)
    c = t["symkin C"]
    for k, v in t.items():
        goal = "  (goal <= 3 for jax, torch)" if k in ("symkin jax (jit)", "symkin torch") else ""
        print(f"  {k:32s} {v / n * 1e9:9.1f} ns/config  {v / c:6.2f}x C{goal}")


def sweep_table(points):
    import distributed

    from symkin.numeric.sweep import memory_mb, sweep

    puma = symkin.robots.puma560(numeric=True)
    det = puma.jacobian().det()
    f = symkin.lambdify([puma.coordinates], det, params=puma.parameters, backend="c")
    side = int(round(points ** (1 / 3)))
    grid = [np.linspace(-np.pi, np.pi, side)] * 3
    fixed = [None, None, None, 0.0, 0.5, 0.0]
    print(f"\nDask sweep: PUMA 560 |det J| (factored, {f.ops} ops, C) over {side ** 3:,} configurations, "
          "chunks of 2^20")
    rates = {}
    for workers in (1, 2):
        cluster = distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                           memory_limit="2GiB", dashboard_address=None)
        client = distributed.Client(cluster)
        sweep(f, [np.linspace(-1, 1, 8)] * 3, fixed=fixed, measure=lambda v, q: np.abs(v), client=client)  # warm
        t0 = time.perf_counter()
        r = sweep(f, grid, fixed=fixed, measure=lambda v, q: np.abs(v), below=1e-6, chunk=1 << 20, client=client)
        dt = time.perf_counter() - t0
        peak = max(p for _, p in client.run(memory_mb).values())
        rates[workers] = r.count / dt
        print(f"  {workers} worker(s): {dt:6.2f} s, {rates[workers] / 1e6:6.1f} M configurations/s, "
              f"peak worker RSS {peak:.0f} MB; min {r.min:.2e} at {np.round(r.argmin[1:3], 3)}, "
              f"{r.below:,} with |det J| <= 1e-6")
        client.close()
        cluster.close()
    print(f"  2 workers / 1 worker: {rates[2] / rates[1]:.2f}x   (goal >= 1.6x)")


def main(argv=None):
    global jax, jnp, torch, pin, build_model, interleave, CasadiCall
    import jax
    import jax.numpy as jnp
    import pinocchio as pin
    import torch
    from bench_numeric import build_model, interleave

    from symkin.numeric.array_backends import CasadiCall

    jax.config.update("jax_enable_x64", True)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--batch", type=int, default=100_000)
    ap.add_argument("--rounds", type=int, default=11)
    ap.add_argument("--sweep", type=int, default=10**8)
    ap.add_argument("--no-sweep", action="store_true")
    args = ap.parse_args(argv)
    arm, fns, times = setup()
    print("set-up times (s): " + ", ".join(f"{k} {v:.3f}" for k, v in times.items()))
    single(arm, fns, args.rounds)
    batch(arm, fns, args.batch, args.rounds)
    if not args.no_sweep:
        sweep_table(args.sweep)


if __name__ == "__main__":
    main()
