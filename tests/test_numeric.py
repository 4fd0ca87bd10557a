"""Numeric functions: every backend against evalf and finite differences; batches; bad input."""

import ctypes
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import ShapeError, coordinates, robots
from symkin.codegen import c_code, python_code, write_c, write_python
from symkin.numeric import c_available
from conftest import EXACT_TOL, FD_STEP, FD_TOL

BACKENDS = ["numpy", "c"]


@pytest.fixture(scope="module", autouse=True)
def _c_backend_present():
    if not c_available():
        if os.environ.get("CI"):
            pytest.fail("the C backend (cc + Python headers) must work in CI")
        pytest.skip("no C compiler here")


@pytest.fixture(scope="module")
def puma():
    ch = robots.puma560()
    return ch, ch.jacobian().matrix, ch.transform(6)


@pytest.mark.parametrize("backend", BACKENDS)
def test_matches_evalf_at_random_points(backend, puma, rng):
    ch, J, _ = puma
    f = symkin.lambdify([ch.coordinates], J, backend=backend, params=ch.parameters)
    Jn = J.subs(ch.parameters)
    for _ in range(5):
        q = rng.uniform(-np.pi, np.pi, 6)
        exact = np.array(Jn.subs(dict(zip(ch.coordinates, q))).evalf(30), dtype=float)
        assert np.allclose(f(q), exact, atol=EXACT_TOL, rtol=0)


@pytest.mark.parametrize("backend", BACKENDS)
def test_jacobian_function_matches_finite_differences_of_fk_function(backend, puma, rng):
    ch, J, T = puma
    fJ = symkin.lambdify([ch.coordinates], J, backend=backend, params=ch.parameters)
    fT = symkin.lambdify([ch.coordinates], T, backend=backend, params=ch.parameters)
    Q = rng.uniform(-np.pi, np.pi, (50, 6))
    Js = fJ(Q)
    for k in range(6):
        e = np.zeros(6)
        e[k] = FD_STEP
        dT = (fT(Q + e) - fT(Q - e)) / (2 * FD_STEP)
        assert np.allclose(Js[:, :3, k], dT[:, :3, 3], atol=FD_TOL)
        R = fT(Q)[:, :3, :3]
        W = dT[:, :3, :3] @ np.swapaxes(R, -1, -2)
        w = np.stack([W[:, 2, 1], W[:, 0, 2], W[:, 1, 0]], axis=-1)
        assert np.allclose(Js[:, 3:, k], w, atol=FD_TOL)


@pytest.mark.parametrize("backend", BACKENDS)
def test_batch_equals_single_calls(backend, puma, rng):
    ch, J, _ = puma
    f = symkin.lambdify([ch.coordinates], J, backend=backend, params=ch.parameters)
    Q = rng.uniform(-3, 3, (3, 37, 6))  # odd size: exercises the C tail after full blocks
    batch = f(Q)
    assert batch.shape == (3, 37, 6, 6)
    for idx in np.ndindex(3, 37):
        assert np.array_equal(batch[idx], f(Q[idx])) or np.allclose(batch[idx], f(Q[idx]), atol=EXACT_TOL)
    # the determinant works on the batch
    assert np.linalg.det(batch).shape == (3, 37)


@pytest.mark.parametrize("backend", BACKENDS)
def test_constant_entries_broadcast_and_out(backend):
    x, y = coordinates("x y")
    M = sp.Matrix([[sp.cos(x), 0, 1], [y, 2, sp.sin(x) * y]])
    f = symkin.lambdify([x, y], M, backend=backend)
    X = np.linspace(0, 1, 5)
    r = f(X, 2.0)  # y broadcasts against x
    assert r.shape == (5, 2, 3) and r.dtype == np.float64
    assert np.all(r[:, 0, 1] == 0) and np.all(r[:, 0, 2] == 1) and np.all(r[:, 1, 1] == 2)
    assert np.allclose(r[:, 1, 0], 2.0)
    out = np.full((5, 2, 3), np.nan)
    assert f(X, 2.0, out=out) is out and np.allclose(out, r)
    assert f(0.5, 3.0).shape == (2, 3)


@pytest.mark.parametrize("backend", BACKENDS)
def test_scalar_and_vector_expressions(backend):
    x, = coordinates("x")
    f = symkin.lambdify([x], sp.sin(x) ** 2, backend=backend)
    assert f(np.zeros(4)).shape == (4,)
    assert abs(float(f(0.3)) - np.sin(0.3) ** 2) < EXACT_TOL
    g = symkin.lambdify([x], [sp.sin(x), sp.cos(x)], backend=backend)
    assert g(np.zeros(3)).shape == (3, 2)


@pytest.mark.parametrize("backend", BACKENDS)
def test_nan_in_nan_out(backend, puma):
    ch, J, _ = puma
    f = symkin.lambdify([ch.coordinates], J, backend=backend, params=ch.parameters)
    q = np.zeros((20, 6))
    q[3, 4] = np.nan
    r = f(q)
    assert np.isnan(r[3]).any() and not np.isnan(r[2]).any()


def test_generated_code_really_shares_subexpressions(puma):
    ch, J, _ = puma
    f = symkin.lambdify([ch.coordinates], J, params=ch.parameters)
    raw = sum(sp.count_ops(e) for e in J.subs(ch.parameters))
    assert f.ops < raw
    assert "x0 = " in f.source and f.source.count(" = ") > 5
    fc = symkin.lambdify([ch.coordinates], J, backend="c", params=ch.parameters)
    assert "const double x0" in fc.source and "x0[j] = " in fc.source  # scalar kernel and vectorised block share CSE


def test_bad_input_errors():
    x, y = coordinates("x y")
    l = sp.Symbol("l")
    with pytest.raises(ValueError, match="free symbols left after params: l"):
        symkin.lambdify([x], l * x)
    f = symkin.lambdify([x, y], x + y)
    with pytest.raises(TypeError, match="expected 2 argument"):
        f(1.0)
    with pytest.raises(ShapeError, match="do not broadcast"):
        f(np.zeros(3), np.zeros(4))
    with pytest.raises(TypeError, match="real numbers"):
        f(np.array(["a"]), 1.0)
    g = symkin.lambdify([(x, y)], x * y)
    with pytest.raises(ShapeError, match="last axis of length 2"):
        g(np.zeros((5, 3)))
    with pytest.raises(ShapeError, match="out must be a float64 array of shape"):
        g(np.zeros((5, 2)), out=np.zeros(4))
    with pytest.raises(ValueError, match="unknown backend"):
        symkin.lambdify([x], x, backend="fortran")


def test_jacobian_lambdify_convenience():
    f = robots.ur5().jacobian().lambdify(backend="c")
    assert f(np.zeros((10, 6))).shape == (10, 6, 6)


def test_c_export_compiles_with_gcc_and_matches(tmp_path, puma, rng):
    ch, J, _ = puma
    cc = shutil.which("gcc") or shutil.which("cc")
    assert cc, "gcc is needed for this test"
    c_path, h_path = write_c(str(tmp_path), "puma_jacobian", [ch.coordinates], J, ch.parameters)
    lib = tmp_path / "libpuma.so"
    p = subprocess.run([cc, "-O2", "-std=c99", "-Wall", "-Werror", "-shared", "-fPIC", c_path, "-o", str(lib), "-lm"],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    so = ctypes.CDLL(str(lib))
    ref = symkin.lambdify([ch.coordinates], J, params=ch.parameters)
    Q = rng.uniform(-3, 3, (25, 6))
    out = np.zeros((25, 36))
    dp = ctypes.POINTER(ctypes.c_double)
    so.puma_jacobian_batch(ctypes.c_size_t(25), Q.ctypes.data_as(dp), out.ctypes.data_as(dp))
    assert np.allclose(out.reshape(25, 6, 6), ref(Q), atol=EXACT_TOL)
    assert "#define PUMA_JACOBIAN_N_IN 6" in open(h_path).read()


def test_python_export_runs_without_symkin(tmp_path, puma, rng):
    ch, J, _ = puma
    path = write_python(str(tmp_path / "pj.py"), "puma_jacobian", [ch.coordinates], J, ch.parameters)
    q = rng.uniform(-3, 3, 6)
    code = (f"import sys, json; sys.modules['symkin'] = None; sys.path.insert(0, {str(tmp_path)!r});"
            f"import pj; print(json.dumps(pj.puma_jacobian({q.tolist()!r})))")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    import json
    got = np.array(json.loads(p.stdout))
    ref = symkin.lambdify([ch.coordinates], J, params=ch.parameters)(q)
    assert np.allclose(got, ref, atol=EXACT_TOL)


def test_export_name_checked():
    x, = coordinates("x")
    with pytest.raises(ValueError, match="identifier"):
        c_code("bad name", [x], x)
    with pytest.raises(ValueError, match="identifier"):
        python_code("class", [x], x)
