"""The JAX, PyTorch and CasADi backends (symkin.numeric.array_backends) against the numpy backend.

Tier 2: for the catalogue's Jacobians (closed forms) and a long chain's
program form, every backend equals the numpy backend to 1e-12 in float64
on seeded random batches, both through the C kernel (float64 on the CPU)
and through the element-wise ``.pure`` program; autodiff identities
(``jax.jacfwd``, ``jax.grad`` and torch autograd of the FK position against
the Jacobian's linear rows; dJ/dq against central differences; second
derivatives through the kernel equal those of ``.pure``); jit, nested vmap,
``torch.func.vmap``, dtype and device following the input, use inside an
``nn.Module``; without a C compiler the element-wise programs run.
CasADi: the function with named inputs, :class:`CasadiCall` through
CasADi's buffers, and CasADi's own generated C compiled and run against
symkin's exported C and its C backend. Importing symkin imports none of
them, and a missing one names its extra.
"""

import importlib
import subprocess
import sys
import warnings

import numpy as np
import pytest

from symkin import robots
from symkin.robots.random_chains import random_dh_chain
from symkin.numeric import c_available

pytestmark = [pytest.mark.numeric, pytest.mark.slow]  # imports JAX, PyTorch and CasADi; compiles CasADi's C

# JAX, PyTorch and CasADi (test extra: hard requirements, never skipped) are imported when the first
# test here runs, not when pytest collects the file: the fast tier deselects it and should not pay
# seconds of imports for it.
jax = jnp = torch = ca = None


@pytest.fixture(scope="module", autouse=True)
def _libraries():
    global jax, jnp, torch, ca
    import casadi as ca
    import jax
    import jax.numpy as jnp
    import torch

    jax.config.update("jax_enable_x64", True)

ARMS = sorted(robots.CLOSED_FORM)
TOL = 1e-12


def _batch(chain, rng, n=64):
    half = np.array([np.pi if k == "R" else 0.5 for k in chain.kinds if k in ("R", "P")])
    return rng.uniform(-1, 1, (n, len(half))) * half


@pytest.mark.parametrize("name", ARMS)
def test_every_backend_equals_numpy_on_the_catalogue_jacobians(name, rng):
    arm = robots.get(name, numeric=True)
    J = arm.jacobian()
    ref = J.lambdify()
    Q = _batch(arm, rng)
    want = ref(Q)
    fj, ft = J.lambdify(backend="jax"), J.lambdify(backend="torch")
    assert fj.kernel == ft.kernel == ("c" if c_available() else "array")
    # float64 on the CPU runs the C kernel; .pure is the element-wise program (GPUs, autodiff): both checked
    np.testing.assert_allclose(np.asarray(fj(jnp.asarray(Q))), want, atol=TOL)
    np.testing.assert_allclose(np.asarray(jax.jit(fj)(jnp.asarray(Q))), want, atol=TOL)
    np.testing.assert_allclose(np.asarray(jax.jit(fj.pure)(jnp.asarray(Q))), want, atol=TOL)
    np.testing.assert_allclose(ft(torch.as_tensor(Q)).numpy(), want, atol=TOL)
    np.testing.assert_allclose(ft.pure(torch.as_tensor(Q)).numpy(), want, atol=TOL)
    fc = J.lambdify(backend="casadi")
    assert isinstance(fc, ca.Function) and fc.name_in() == ["q"]
    for q, w in zip(Q[:8], want[:8]):
        np.testing.assert_allclose(np.array(fc(q)), w, atol=TOL)


def test_a_long_chains_program_and_its_rates(rng):
    ch = random_dh_chain(20, seed=3, numeric=True)
    P, Jdq = ch.jacobian(), ch.jacobian_dot_rates()
    assert P.form == "program"
    Q, V = rng.uniform(-3, 3, (16, 20)), rng.normal(size=(16, 20))
    want = P.lambdify()(Q)
    np.testing.assert_allclose(np.asarray(jax.jit(P.lambdify(backend="jax"))(jnp.asarray(Q))), want, atol=1e-11)
    np.testing.assert_allclose(P.lambdify(backend="torch")(torch.as_tensor(Q)).numpy(), want, atol=1e-11)
    np.testing.assert_allclose(np.asarray(jax.jit(P.lambdify(backend="jax").pure)(jnp.asarray(Q))), want, atol=1e-11)
    np.testing.assert_allclose(P.lambdify(backend="torch").pure(torch.as_tensor(Q)).numpy(), want, atol=1e-11)
    want = Jdq.lambdify()(Q, V)
    got = Jdq.lambdify(backend="jax")(jnp.asarray(Q), jnp.asarray(V))
    np.testing.assert_allclose(np.asarray(got), want, atol=1e-11)
    fc = Jdq.lambdify(backend="casadi")
    assert fc.name_in() == ["q", "q_dot"]
    np.testing.assert_allclose(np.array(fc(Q[0], V[0])).ravel(), want[0], atol=1e-11)


@pytest.mark.parametrize("name", ["puma560", "ur5", "stanford"])
def test_autodiff_of_the_forward_kinematics_is_the_jacobian(name, rng):
    import symkin

    arm = robots.get(name, numeric=True)
    N = arm.n_frames
    p = arm.transform(N)[:3, 3]
    J = arm.jacobian().lambdify()
    fk_j = symkin.lambdify([arm.coordinates], p, params=arm.parameters, backend="jax")
    fk_t = symkin.lambdify([arm.coordinates], p, params=arm.parameters, backend="torch")
    for q in _batch(arm, rng, 5):
        np.testing.assert_allclose(np.asarray(jax.jacfwd(fk_j)(jnp.asarray(q))), J(q)[:3], atol=TOL)
        jt = torch.autograd.functional.jacobian(fk_t, torch.as_tensor(q))
        np.testing.assert_allclose(jt.numpy(), J(q)[:3], atol=TOL)
        # a scalar through jax.grad: d|p|²/dq = 2 pᵀ J_v
        g = jax.grad(lambda x: jnp.sum(fk_j(x) ** 2))(jnp.asarray(q))
        np.testing.assert_allclose(np.asarray(g), 2 * np.asarray(fk_j(jnp.asarray(q))) @ J(q)[:3], atol=1e-11)


def test_vmap_broadcasting_dtype_and_device_follow_the_input(rng):
    arm = robots.puma560(numeric=True)
    fj, ft = arm.jacobian().lambdify(backend="jax"), arm.jacobian().lambdify(backend="torch")
    Q = _batch(arm, rng, 6)
    np.testing.assert_allclose(np.asarray(jax.vmap(fj)(jnp.asarray(Q))), np.asarray(fj(jnp.asarray(Q))), atol=TOL)
    assert fj(jnp.zeros(6)).shape == (6, 6) and fj(jnp.zeros((2, 3, 6))).shape == (2, 3, 6, 6)
    t32 = ft(torch.zeros(4, 6, dtype=torch.float32))
    assert t32.dtype == torch.float32 and t32.shape == (4, 6, 6) and t32.device.type == "cpu"
    assert t32[0, 5, 0].item() == 1.0           # a constant entry (ω_z of joint 1) broadcast to the batch
    # inside an nn.Module, gradients reach a parameter
    fk = arm.jacobian().lambdify(backend="torch")

    class Reach(torch.nn.Module):
        def __init__(self):
            super().__init__()
            self.q = torch.nn.Parameter(torch.zeros(6, dtype=torch.float64))

        def forward(self):
            return fk(self.q)[:3].pow(2).sum()

    m = Reach()
    m().backward()
    assert m.q.grad is not None and m.q.grad.shape == (6,)
    # two arguments broadcast against each other
    fd = arm.jacobian_dot_rates().lambdify(backend="torch")
    out = fd(torch.as_tensor(Q), torch.ones(6, dtype=torch.float64))
    assert out.shape == (6, 6)


def test_the_cpu_kernels_keep_every_transformation_and_derivative(rng):
    """The C kernel (XLA FFI for JAX, on the tensor's memory for PyTorch) under jit, vmap and autodiff of two orders."""
    if not c_available():
        pytest.skip("no C compiler: the kernels are the element-wise programs (tested above)")
    arm = robots.ur5(numeric=True)
    fj, ft, fc = (arm.jacobian().lambdify(backend=b) for b in ("jax", "torch", "c"))
    Q = _batch(arm, rng, 12)
    Qj, Qt = jnp.asarray(Q), torch.as_tensor(Q)
    # it really is the custom call on the CPU, and .pure really is not
    assert "custom_call" in jax.jit(fj).lower(Qj).as_text() and fj.kernel == "c"
    assert "custom_call" not in jax.jit(fj.pure).lower(Qj).as_text()
    # nested vmap (the batch axis put in front) and jit of vmap; an empty batch; float32 takes .pure
    nested = jax.jit(jax.vmap(jax.vmap(fj)))(Qj.reshape(3, 4, 6))
    np.testing.assert_allclose(np.asarray(nested).reshape(12, 6, 6), fc(Q), atol=TOL)
    assert fj(jnp.zeros((0, 6))).shape == (0, 6, 6) and ft(torch.zeros(0, 6, dtype=torch.float64)).shape == (0, 6, 6)
    f32 = fj(Qj.astype(jnp.float32))
    assert f32.dtype == jnp.float32 and np.abs(np.asarray(f32) - fc(Q)).max() < 1e-5
    # first and second derivatives: the kernel's custom_jvp differentiates .pure, so they agree exactly,
    # and dJ/dq matches central differences of the C backend
    q = Q[0]
    dJ = np.asarray(jax.jit(jax.jacfwd(fj))(jnp.asarray(q)))
    h = 1e-6
    fd = np.stack([(fc(q + h * e) - fc(q - h * e)) / (2 * h) for e in np.eye(6)], axis=-1)
    np.testing.assert_allclose(dJ, fd, atol=1e-8)
    np.testing.assert_allclose(dJ, np.asarray(jax.jacfwd(fj.pure)(jnp.asarray(q))), atol=1e-14)
    H = jax.hessian(lambda x: fj(x)[0, 1])(jnp.asarray(q))
    np.testing.assert_allclose(np.asarray(H), np.asarray(jax.hessian(lambda x: fj.pure(x)[0, 1])(jnp.asarray(q))),
                               atol=1e-13)
    g = jax.jit(jax.vmap(jax.grad(lambda x: jnp.sum(fj(x) ** 2))))(Qj)
    g_pure = jax.vmap(jax.grad(lambda x: jnp.sum(fj.pure(x) ** 2)))(Qj)
    np.testing.assert_allclose(np.asarray(g), np.asarray(g_pure), atol=1e-12)
    # PyTorch: a tensor needing a gradient takes .pure (autograd), under no_grad the kernel; torch.func.vmap
    # (wrapped tensors) and strided inputs work
    x = Qt[0].clone().requires_grad_(True)
    (ft(x) ** 2).sum().backward()
    np.testing.assert_allclose(x.grad.numpy(), np.asarray(jax.grad(lambda v: jnp.sum(fj(v) ** 2))(Qj[0])),
                               atol=1e-12)
    with torch.no_grad():
        np.testing.assert_allclose(ft(x).numpy(), fc(Q[0]), atol=TOL)
    np.testing.assert_allclose(torch.func.vmap(ft)(Qt).numpy(), fc(Q), atol=TOL)
    strided = torch.as_tensor(np.asfortranarray(Q))
    assert not strided.is_contiguous()
    np.testing.assert_allclose(ft(strided).numpy(), fc(Q), atol=TOL)


def test_the_kernels_step_aside_for_tracing_forward_mode_and_export(rng):
    """torch.jit.trace, torch.compile(fullgraph) and forward-mode AD see .pure; without_kernel exports."""
    if not c_available():
        pytest.skip("no C compiler")
    import torch.autograd.forward_ad as fwAD
    from jax import export

    import symkin

    arm = robots.ur5(numeric=True)
    J = arm.jacobian()
    ft, fj, fc = J.lambdify(backend="torch"), J.lambdify(backend="jax"), J.lambdify(backend="c")
    q = _batch(arm, rng, 2)
    with fwAD.dual_level():
        dual = fwAD.make_dual(torch.as_tensor(q[0]), torch.ones(6, dtype=torch.float64))
        tangent = fwAD.unpack_dual(ft(dual)).tangent
    h = 1e-6
    want = (fc(q[0] + h) - fc(q[0] - h)) / (2 * h)          # the derivative along (1, ..., 1)
    assert tangent is not None
    np.testing.assert_allclose(tangent.numpy(), want, atol=1e-8)
    with warnings.catch_warnings():   # the tracer's notes that the argument checks are recorded as constants
        warnings.simplefilter("ignore")
        traced = torch.jit.trace(lambda x: ft(x), torch.as_tensor(q[0]))   # not a recorded constant
        compiled = torch.compile(lambda x: ft(x), fullgraph=True)
        np.testing.assert_allclose(traced(torch.as_tensor(q[1])).numpy(), fc(q[1]), atol=TOL)
        np.testing.assert_allclose(compiled(torch.as_tensor(q)).numpy(), fc(q), atol=TOL)
    # NaN in, constant entries unchanged, in the kernel and in .pure alike (as the numpy and C backends)
    bad = q[0].copy()
    bad[0] = np.nan
    for got in (np.asarray(fj(jnp.asarray(bad))), np.asarray(fj.pure(jnp.asarray(bad))),
                ft.pure(torch.as_tensor(bad)).numpy()):
        np.testing.assert_array_equal(np.isnan(got), np.isnan(fc(bad)))
    # jax.export refuses the kernel's custom call; without_kernel() and kernel="array" export
    spec = jax.ShapeDtypeStruct((5, 6), jnp.float64)
    with pytest.raises(ValueError, match="custom calls"):
        export.export(jax.jit(fj))(spec)
    for plain in (fj.without_kernel(), symkin.lambdify([arm.coordinates], J, backend="jax", kernel="array")):
        assert plain.kernel == "array"
        exported = export.export(jax.jit(plain))(spec)
        np.testing.assert_allclose(np.asarray(exported.call(jnp.asarray(q[[0, 1, 0, 1, 0]]))),
                                   fc(q[[0, 1, 0, 1, 0]]), atol=TOL)


def test_the_xla_handler_refuses_what_it_was_not_built_for():
    if not c_available():
        pytest.skip("no C compiler")
    fj = robots.ur5(numeric=True).jacobian().lambdify(backend="jax")
    name = fj._f.xla_target
    call = lambda arg, out: jax.ffi.ffi_call(name, out)(arg)  # noqa: E731
    f64 = jnp.float64
    np.testing.assert_array_equal(np.asarray(call(jnp.zeros((2, 6)), jax.ShapeDtypeStruct((2, 6, 6), f64))),
                                  np.asarray(fj(jnp.zeros((2, 6)))))
    for arg, out, msg in ((jnp.zeros((2, 5)), jax.ShapeDtypeStruct((2, 6, 6), f64), "last axis"),
                          (jnp.zeros((2, 6), jnp.float32), jax.ShapeDtypeStruct((2, 6, 6), f64), "float64"),
                          (jnp.zeros(()), jax.ShapeDtypeStruct((6, 6), f64), "last axis"),
                          (jnp.zeros((2, 6)), jax.ShapeDtypeStruct((1, 6, 6), f64), "size")):
        with pytest.raises(Exception, match=msg):
            np.asarray(call(arg, out))
    with pytest.raises(Exception, match="one array argument"):
        np.asarray(jax.ffi.ffi_call(name, jax.ShapeDtypeStruct((2, 6, 6), f64))(jnp.zeros((2, 6)), jnp.zeros(3)))


def test_without_a_compiler_the_array_backends_run_their_element_wise_programs(rng, tmp_path, monkeypatch):
    from symkin.numeric.array_backends import array_function
    from symkin.numeric.c_build import CompileError
    from symkin.numeric import NumericFunction

    arm = robots.planar_3r(numeric=True)
    fn = arm.jacobian().lambdify()
    Q = _batch(arm, rng, 5)
    monkeypatch.setenv("SYMKIN_CACHE", str(tmp_path / "cache"))   # nothing cached to load
    monkeypatch.setenv("PATH", str(tmp_path))                       # and no cc, gcc or clang
    monkeypatch.delenv("CC", raising=False)
    for backend, conv in (("jax", jnp.asarray), ("torch", torch.as_tensor)):
        f = array_function(fn, backend)
        assert f.kernel == "array" and "C compiler" in f.kernel_reason
        np.testing.assert_allclose(np.asarray(f(conv(Q))), fn(Q), atol=TOL)
        with pytest.raises(CompileError, match="C compiler"):
            array_function(fn, backend, kernel="c")
    assert array_function(fn, "jax", kernel="array").kernel_reason == "kernel='array' was asked for"
    with pytest.raises(ValueError, match="unknown kernel 'gpu'"):
        array_function(fn, "jax", kernel="gpu")
    assert isinstance(fn, NumericFunction)


def test_casadi_codegen_agrees_with_symkins_c_export(tmp_path, rng, monkeypatch):
    """CasADi's own C (compiled here, loaded as an external) against symkin's C export and C backend."""
    arm = robots.ur5(numeric=True)
    J = arm.jacobian()
    fc = J.lambdify(backend="casadi")
    monkeypatch.chdir(tmp_path)           # CasADi writes the file into the working directory
    src = tmp_path / fc.generate("ur5_jac.c", {"with_header": False})
    lib = tmp_path / "ur5_jac.so"
    subprocess.run(["cc", "-O2", "-shared", "-fPIC", str(src), "-o", str(lib)], check=True)
    ext = ca.external(fc.name(), str(lib))
    # symkin's own C export (symkin.core.code_export.write_c), compiled the same way and called through ctypes
    import ctypes

    from symkin.core.code_export import write_c

    c_path, _ = write_c(str(tmp_path), "ur5_jacobian", [arm.coordinates], J, arm.parameters)
    so = tmp_path / "ur5_jacobian.so"
    subprocess.run(["cc", "-O2", "-shared", "-fPIC", c_path, "-o", str(so), "-lm"], check=True)
    exported = ctypes.CDLL(str(so)).ur5_jacobian
    dp = ctypes.POINTER(ctypes.c_double)
    mine = J.lambdify(backend="c")
    for q in _batch(arm, rng, 10):
        out = np.empty(36)
        exported(np.ascontiguousarray(q).ctypes.data_as(dp), out.ctypes.data_as(dp))
        np.testing.assert_allclose(np.array(ext(q)), out.reshape(6, 6), atol=TOL)
        np.testing.assert_allclose(np.array(ext(q)), mine(q), atol=TOL)
    # an optimal-control use: the SX graph composes (one Gauss-Newton step towards a reachable point)
    q = ca.SX.sym("q", 6)
    assert ca.Function("jj", [q], [ca.mtimes(fc(q).T, fc(q))]).size_out(0) == (6, 6)


def test_casadi_call_through_casadis_buffers_equals_the_c_backend(rng):
    from symkin.numeric.array_backends import CasadiCall

    arm = robots.ur5(numeric=True)
    Q, V = _batch(arm, rng, 6), rng.normal(size=(6, 6))
    J, Jdq, H = arm.jacobian(), arm.jacobian_dot_rates(), arm.hessian()
    fJ, fd = CasadiCall(J.lambdify(backend="casadi")), CasadiCall(Jdq.lambdify(backend="casadi"))
    fH = CasadiCall(H.lambdify(backend="casadi"), shape=H.shape)
    cJ, cd, cH = (r.lambdify(backend="c-or-numpy") for r in (J, Jdq, H))
    assert fJ.shape == (6, 6) and fd.shape == (6,) and fH.shape == (6, 6, 6)
    first = fJ(Q[0])
    for q, v in zip(Q, V):
        np.testing.assert_allclose(fJ(q), cJ(q), atol=TOL)
        np.testing.assert_allclose(fd(q, v), cd(q, v), atol=TOL)
        np.testing.assert_allclose(fH(list(q)), cH(q), atol=TOL)
    np.testing.assert_allclose(first, cJ(Q[0]), atol=TOL)     # a later call did not overwrite an earlier result
    with pytest.raises(TypeError, match=r"expected 2 argument\(s\) \(q, q_dot\), got 1"):
        fd(Q[0])
    with pytest.raises(ValueError, match=r"'q' needs 6 numbers \(a vector\), got shape \(5,\)"):
        fJ(np.zeros(5))
    with pytest.raises(TypeError, match="needs a casadi.Function"):
        CasadiCall(cJ)
    with pytest.raises(ValueError, match=r"shape \(5, 7\) does not hold the 6 x 6 output"):
        CasadiCall(J.lambdify(backend="casadi"), shape=(5, 7))
    # arguments are checked (a scalar, None, complex, a matrix are refused); a DM or a column is a vector
    for bad, err, msg in ((0.5, ValueError, r"'q' needs 6 numbers \(a vector\), got shape \(\)"),
                          (None, TypeError, "must be real numbers"), (np.ones(6) * 1j, TypeError, "complex"),
                          (np.zeros((2, 3)), ValueError, r"got shape \(2, 3\)")):
        with pytest.raises(err, match=msg):
            fJ(bad)
    np.testing.assert_allclose(fJ(ca.DM(Q[0])), cJ(Q[0]), atol=TOL)
    np.testing.assert_allclose(fJ(Q[0].reshape(6, 1)), cJ(Q[0]), atol=TOL)
    # a general casadi.Function: matrix or sparse inputs are refused, a scalar output has shape ()
    with pytest.raises(ValueError, match="dense vector inputs.*2 x 2"):
        x = ca.SX.sym("x", 2, 2)
        CasadiCall(ca.Function("m", [x], [x[0, 1]]))
    s = ca.SX.sym("s")
    twice = CasadiCall(ca.Function("twice", [s], [2 * s]))
    assert twice(3.0) == 6.0 and twice(3.0).shape == ()
    assert CasadiCall(ca.Function("c", [], [ca.DM([1.0, 2.0])]))().tolist() == [1.0, 2.0]


def test_importing_symkin_imports_no_backend_and_a_missing_one_names_its_extra(monkeypatch):
    code = "import symkin, sys; print([m for m in ('jax', 'torch', 'casadi', 'dask') if m in sys.modules])"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
    import symkin.numeric.array_backends as backends

    real = importlib.import_module

    def missing(name, *a, **k):
        if name.split(".")[0] in ("jax", "torch", "casadi", "dask"):
            raise ImportError(f"No module named {name!r}")
        return real(name, *a, **k)

    monkeypatch.setattr(backends.importlib, "import_module", missing)
    for backend, extra in (("jax", "jax"), ("torch", "torch"), ("casadi", "casadi")):
        with pytest.raises(ImportError, match=rf"pip install 'symkin\[{extra}\]'"):
            robots.planar_2r(numeric=True).jacobian().lambdify(backend=backend)
    with pytest.raises(ValueError, match="unknown backend 'tensorflow'"):
        robots.planar_2r(numeric=True).jacobian().lambdify(backend="tensorflow")
