"""Numeric functions: every backend against evalf and finite differences; batches; bad input."""

import ctypes
import json
import shutil
import subprocess
import sys
import warnings

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import InputTypeError, ShapeError, coordinates, robots
from symkin.core.code_export import c_code, python_code, write_c, write_python
from support import EXACT_TOL, FD_STEP, FD_TOL
from support import NUMERIC_SLOW_ARMS, slow_when

pytestmark = [pytest.mark.numeric, pytest.mark.usefixtures("c_backend")]  # tests/numeric/conftest.py

BACKENDS = ["numpy", pytest.param("c", marks=pytest.mark.slow)]  # the C backend: a C compile per case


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
    # the determinant works on the batch, with the values of single determinants
    dets = np.linalg.det(batch)
    assert dets.shape == (3, 37)
    assert np.allclose(dets, [[np.linalg.det(f(Q[i, j])) for j in range(37)] for i in range(3)], atol=EXACT_TOL)


@pytest.mark.parametrize("backend", BACKENDS)
def test_one_configuration_from_a_non_contiguous_column(backend, puma, rng):
    """``f(Q[:, 0])`` with ``Q`` of shape (6, N): a strided vector is one configuration too."""
    ch, J, _ = puma
    f = symkin.lambdify([ch.coordinates], J, backend=backend, params=ch.parameters)
    Q = rng.uniform(-3, 3, (6, 7))
    assert not Q[:, 0].flags.c_contiguous
    for i in range(7):
        assert np.array_equal(f(Q[:, i]), f(np.ascontiguousarray(Q[:, i])))
    assert np.allclose(f(Q.T), np.stack([f(Q[:, i]) for i in range(7)]), atol=EXACT_TOL)
    assert np.allclose(f(Q[:, 2]), f(Q.T[2].copy()), atol=EXACT_TOL)
    out = np.empty((6, 6))
    assert f(Q[:, 3], out=out) is out and np.array_equal(out, f(Q[:, 3].copy()))
    assert np.array_equal(f(Q.T[::2]), f(np.ascontiguousarray(Q.T[::2])))  # a strided batch
    exact = np.array(J.subs(ch.parameters).subs(dict(zip(ch.coordinates, Q[:, 0]))).evalf(30), dtype=float)
    assert np.allclose(f(Q[:, 0]), exact, atol=EXACT_TOL)


class _Tagged(np.ndarray):
    """An ndarray subclass, as units or xarray-like libraries make them: a view, never a copy."""


@pytest.mark.parametrize("backend", BACKENDS)
def test_out_overlapping_an_input_that_is_not_a_plain_ndarray_is_refused(backend, tmp_path):
    """Issue 24.5: a subclass view, a memoryview and an np.memmap are read in place by the kernel; an out=
    over the same memory gave wrong numbers (max error 1.99 on the PUMA Jacobian) instead of an error."""
    arm = robots.puma560(numeric=True)
    f = arm.jacobian().lambdify(backend=backend)
    n = 8
    Q = np.random.default_rng(24).uniform(-2, 2, (n, 6))
    want = f(Q.copy())
    mm = np.memmap(tmp_path / "buf.f64", dtype=np.float64, mode="w+", shape=(n * 6 + n * 36,))
    plain = np.zeros(n * 6 + n * 36)
    for buf, wrap in ((plain, lambda a: a.view(_Tagged)), (plain, memoryview), (mm, lambda a: a)):
        buf[:n * 6] = Q.ravel()
        q_in = wrap(buf[:n * 6].reshape(n, 6))
        for out in (buf[3:3 + n * 36].reshape(n, 6, 6), buf[:n * 36].reshape(n, 6, 6)):  # shifted, and in place
            before = np.array(buf)
            with pytest.raises(ShapeError, match="share memory with the input"):
                f(q_in, out=out)
            assert np.array_equal(np.asarray(buf), before)            # refused before anything is written
        got = f(q_in, out=buf[n * 6:].reshape(n, 6, 6))             # disjoint parts of one buffer are fine
        np.testing.assert_allclose(got, want, atol=EXACT_TOL)
        np.testing.assert_allclose(f(wrap(buf[:6])), want[0], atol=EXACT_TOL)   # one configuration


@pytest.mark.parametrize("backend", BACKENDS)
def test_out_overlapping_the_input_is_refused(backend):
    x, = coordinates("x")
    f = symkin.lambdify([(x,)], [sp.sin(x), 2 * x], backend=backend)
    buf = np.linspace(0, 1, 81)
    X = buf[:80].reshape(40, 2)[:, :1]  # not contiguous: the C path copies it, numpy reads it in place
    ref = f(X.copy())
    for x_in in (buf[:40].reshape(40, 1), buf[:80:2].reshape(40, 1)):
        before = buf.copy()
        with pytest.raises(ShapeError, match="share memory with the input"):
            f(x_in, out=buf[1:].reshape(40, 2))  # shifted by one element: the classic wrong-values case
        assert np.array_equal(buf, before)  # refused before anything is written
    with pytest.raises(ShapeError, match="share memory with the input"):
        f(buf[:1], out=buf[:2])  # one configuration, in place
    # disjoint parts of one buffer are fine
    big = np.zeros(40 + 80)
    big[:40] = buf[:40]
    assert np.allclose(f(big[:40].reshape(40, 1), out=big[40:].reshape(40, 2)), f(buf[:40].reshape(40, 1)))
    assert np.allclose(big[40:].reshape(40, 2), f(buf[:40].reshape(40, 1)), atol=EXACT_TOL)
    assert ref.shape == (40, 2)
    with pytest.raises(ShapeError, match="writable"):
        ro = np.zeros((40, 2))
        ro.flags.writeable = False
        f(buf[:40].reshape(40, 1), out=ro)
    with pytest.raises(ShapeError, match="C-contiguous"):
        f(np.zeros((3, 1)), out=np.zeros((2, 3)).T)


SINGULAR = [  # (expression of x, points where it is inf, nan or overflows)
    (lambda x: 1 / x, [0.0, -0.0]),
    (lambda x: sp.sqrt(x), [-1.0]),
    (lambda x: sp.log(x), [0.0, -2.0]),
    (lambda x: sp.exp(x), [1000.0]),
    (lambda x: sp.sin(x) / x, [0.0]),
    (lambda x: x ** sp.Rational(1, 3) * sp.cos(x), [-8.0]),
    (lambda x: sp.cos(x), [np.inf, -np.inf, np.nan]),
    (lambda x: sp.tan(x) + x ** -2, [0.0, np.inf]),
]


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("expr, points", SINGULAR)
def test_one_configuration_has_batch_semantics(backend, expr, points):
    """inf/nan, never ZeroDivisionError or a math domain error, and the same values as a batch."""
    x, = coordinates("x")
    e = expr(x)
    f = symkin.lambdify([x], [e, x + 1], backend=backend)
    g = symkin.lambdify([(x,)], [e, x + 1], backend=backend)
    pts = np.array(points + [0.5])
    # numpy: bit for bit; C: vectorised sin/cos of a batch may differ from the scalar call in the last bit
    same = (np.testing.assert_array_equal if backend == "numpy"
            else lambda a, b: np.testing.assert_allclose(a, b, rtol=0, atol=EXACT_TOL, equal_nan=True))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        batch = f(pts)
        for i, p in enumerate(pts):
            same(f(p), batch[i])  # a Python float
            same(f(np.float64(p)), batch[i])
            same(g(np.array([p])), batch[i])  # the float64-vector fast path
            same(g([p]), batch[i])
            out = np.empty(2)
            assert g(np.array([p]), out=out) is out
            same(out, batch[i])
    if backend == "numpy":
        assert not np.isfinite(batch[:-1, 0]).any() and np.isfinite(batch[-1]).all()
        for p in pts:  # numpy's usual behaviour: a RuntimeWarning exactly where the batch gives one
            assert _warns(lambda: f(float(p))) == _warns(lambda: f(np.array([p])))
            assert _warns(lambda: g(np.array([p]))) == _warns(lambda: f(np.array([p])))


def _warns(call) -> bool:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        call()
    return any(issubclass(w.category, RuntimeWarning) for w in caught)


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
    X = np.array([0.0, 0.4, -1.3, 2.0])
    assert np.allclose(f(X), np.sin(X) ** 2, atol=EXACT_TOL, rtol=0)
    g = symkin.lambdify([x], [sp.sin(x), sp.cos(x)], backend=backend)
    r = g(X)
    assert r.shape == (4, 2)
    assert np.allclose(r, np.stack([np.sin(X), np.cos(X)], axis=-1), atol=EXACT_TOL, rtol=0)
    assert np.allclose(g(0.7), [np.sin(0.7), np.cos(0.7)], atol=EXACT_TOL, rtol=0)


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


@pytest.mark.parametrize("robot", slow_when(["ur5", "puma560"], NUMERIC_SLOW_ARMS))
@pytest.mark.parametrize("backend", BACKENDS)
def test_jacobian_lambdify_convenience(robot, backend, rng):
    ch = getattr(robots, robot)()
    f = ch.jacobian().lambdify(backend=backend)
    Jn = ch.jacobian().matrix.subs(ch.parameters)
    Q = rng.uniform(-np.pi, np.pi, (6, 10))  # one configuration per column
    batch = f(Q.T)
    assert batch.shape == (10, 6, 6)
    for i in (0, 3, 9):
        exact = np.array(Jn.subs(dict(zip(ch.coordinates, Q[:, i]))).evalf(30), dtype=float)
        assert np.allclose(batch[i], exact, atol=EXACT_TOL, rtol=0)
        assert np.allclose(f(Q[:, i]), exact, atol=EXACT_TOL, rtol=0)  # a strided column
    assert np.allclose(f(np.zeros((10, 6))), np.array(Jn.subs({q: 0 for q in ch.coordinates}), dtype=float),
                       atol=EXACT_TOL, rtol=0)


@pytest.mark.slow  # gcc on the exported C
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


def _run_exported(tmp_path, module, call):
    """Import ``module`` from tmp_path in a fresh interpreter where symkin, sympy and numpy cannot load."""
    code = ("import sys, json\n"
            "for m in ('symkin', 'sympy', 'numpy', 'mpmath'): sys.modules[m] = None\n"
            f"sys.path.insert(0, {str(tmp_path)!r})\n"
            f"import {module}\n"
            f"print(json.dumps({module}.{call}))\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


def test_python_export_runs_without_symkin(tmp_path, puma, rng):
    ch, J, _ = puma
    path = write_python(str(tmp_path / "pj.py"), "puma_jacobian", [ch.coordinates], J, ch.parameters)
    assert path == str(tmp_path / "pj.py")
    q = rng.uniform(-3, 3, 6)
    got = _run_exported(tmp_path, "pj", f"puma_jacobian({q.tolist()!r})")
    # a list of 6 rows of 6 floats, with the values of the closed form
    assert isinstance(got, list) and len(got) == 6
    assert all(isinstance(row, list) and len(row) == 6 and all(isinstance(v, float) for v in row) for row in got)
    exact = np.array(J.subs(ch.parameters).subs(dict(zip(ch.coordinates, q))).evalf(30), dtype=float)
    assert np.allclose(np.array(got), exact, atol=EXACT_TOL, rtol=0)


def test_python_export_scalar_vector_and_mixed_arguments(tmp_path):
    x, y = coordinates("x y")
    l = sp.Symbol("l")
    write_python(str(tmp_path / "ex_s.py"), "s", [x, y], l * sp.cos(x) * y + 1 / (1 + y ** 2), {"l": 3})
    write_python(str(tmp_path / "ex_v.py"), "v", [(x, y)], sp.Matrix([sp.sin(x), x * y, 2]))
    write_python(str(tmp_path / "ex_m.py"), "m", [x, (y,)], sp.Matrix([[x, y], [0, sp.pi]]))
    s = _run_exported(tmp_path, "ex_s", "s(0.3, -1.5)")
    assert isinstance(s, float) and abs(s - (3 * np.cos(0.3) * -1.5 + 1 / (1 + 1.5 ** 2))) < EXACT_TOL
    v = _run_exported(tmp_path, "ex_v", "v([0.3, -1.5])")
    assert v == pytest.approx([np.sin(0.3), 0.3 * -1.5, 2.0], abs=EXACT_TOL) and len(v) == 3
    m = _run_exported(tmp_path, "ex_m", "m(0.25, [4.0])")
    assert m == [[0.25, 4.0], [0.0, pytest.approx(np.pi, abs=EXACT_TOL)]]


def test_export_name_checked():
    x, = coordinates("x")
    with pytest.raises(ValueError, match="identifier"):
        c_code("bad name", [x], x)
    with pytest.raises(ValueError, match="identifier"):
        python_code("class", [x], x)


def test_loading_a_c_function_keeps_subnormal_numbers():
    """-ffast-math at link time would set flush-to-zero for the whole process (crtfastmath.o)."""
    import sympy as sp

    x, = symkin.coordinates("x")
    f = symkin.lambdify([x], sp.Matrix([sp.sin(x) * 5]), backend="c")
    assert np.allclose(f(np.array([0.5])), 5 * np.sin(0.5))
    tiny = np.nextafter(0.0, 1.0)
    assert float("5e-324") == tiny > 0.0
    assert np.float64(tiny) * 1.0 > 0.0 and np.float64(1e-310) / 10.0 > 0.0


@pytest.mark.parametrize("backend", BACKENDS)
def test_a_function_of_no_arguments(backend):
    """Before: 'need at least one array to concatenate', and a C kernel dividing by N_IN = 0 (SIGILL)."""
    f = symkin.lambdify([], sp.Matrix([1.5, sp.pi]), backend=backend)
    assert np.array_equal(f(), [1.5, np.pi]) and f().shape == (2,)
    assert float(symkin.lambdify([], sp.Float(3), backend=backend)()) == 3.0
    with pytest.raises(InputTypeError, match=r"expected 0 argument\(s\)"):
        f(1.0)
    if backend == "c":  # the kernel itself: the batch is the output's; inputs are refused
        import array
        out = array.array("d", [0.0] * 6)
        f._module.eval(array.array("d"), out)
        assert list(out) == [1.5, np.pi] * 3
        with pytest.raises(ValueError, match="sizes do not match"):
            f._module.eval(array.array("d", [1.0]), out)
