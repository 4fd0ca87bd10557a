"""Numeric rough edges (issue 25.5): strided columns read in place by the C kernel, the compiled damped
least squares, and sweeps of a matrix-valued function.

Tier 2 throughout: the C backend against the numpy backend (seeded RNG,
1e-12) on strided, reversed, Fortran-order, sliced, broadcast and
misaligned inputs; damped least squares against the minimiser of
``|J q̇ - V|² + λ²|q̇|²`` from ``numpy.linalg.lstsq`` of the stacked system
``[J; λI] q̇ = [V; 0]`` and against the formula by hand; a sweep's errors.
"""

import logging
import tracemalloc

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import InputError, InputTypeError, ShapeError, SingularConfigurationError, robots
from symkin.kinematics import inverse as inverse_module
from symkin.numeric import c_linalg
from symkin.numeric.c_linalg import damped_least_squares

pytestmark = [pytest.mark.numeric, pytest.mark.usefixtures("c_backend")]  # tests/numeric/conftest.py

TOL = 1e-12
#: Tests that compile C modules (into the session's fresh cache): the slow tier, as conftest.py asks.
compiles = pytest.mark.slow


def _functions(args, M, params=None):
    """``M`` over scalar arguments, C and numpy, and over one vector argument (C)."""
    return (symkin.lambdify(list(args), M, backend="c", params=params),
            symkin.lambdify(list(args), M, backend="numpy", params=params),
            symkin.lambdify([tuple(args)], M, backend="c", params=params))


@pytest.fixture(scope="module")
def ur5():
    """A 6 x 6 matrix of six scalar arguments, every entry depending on all of them (cheap to compile)."""
    x = sp.symbols("x0:6")
    M = sp.Matrix(6, 6, lambda i, j: sp.sin(x[i] - x[j] / 2) * sp.cos(x[(i + j) % 6]) + x[i] * x[j] / 3)
    return _functions(x, M)


@pytest.mark.slow  # the UR5's Jacobian: its derivation and two C compiles
def test_the_ur5_jacobian_on_strided_columns_matches_numpy(rng):
    arm = robots.ur5(numeric=True)
    fc, fn, f1 = _functions(arm.coordinates, arm.jacobian().matrix, arm.parameters)
    Q = rng.uniform(-np.pi, np.pi, (1000, 6))
    for cols in (Q.T, Q[::-1].T, np.asfortranarray(Q).T, [0.3, *Q.T[1:]]):
        np.testing.assert_allclose(fc(*cols), fn(*cols), rtol=0, atol=TOL)
    np.testing.assert_allclose(f1(np.asfortranarray(Q)), fn(*Q.T), rtol=0, atol=TOL)


# ---------------------------------------------------------------------------
# Strided columns
# ---------------------------------------------------------------------------

def _agree(fc, fn, *args):
    got, want = fc(*args), fn(*args)
    assert got.shape == want.shape
    np.testing.assert_allclose(got, want, rtol=0, atol=TOL)
    return got


@compiles
def test_strided_reversed_sliced_and_fortran_columns_match_numpy(ur5, rng):
    fc, fn, f1 = ur5
    Q = rng.uniform(-np.pi, np.pi, (203, 6))      # not a multiple of the block: the tail loop too
    _agree(fc, fn, *Q.T)                                        # strided columns of a C-order batch
    _agree(fc, fn, *Q[::-1].T)                                  # negative strides
    _agree(fc, fn, *Q[::3].T)                                   # sliced rows
    _agree(fc, fn, *np.asfortranarray(Q).T)                     # contiguous columns
    _agree(fc, fn, *[Q[::-1, j] if j % 2 else Q[:, j] for j in range(6)])   # mixed directions
    np.testing.assert_allclose(f1(np.asfortranarray(Q)), fn(*Q.T), rtol=0, atol=TOL)   # one Fortran (N, 6)
    np.testing.assert_allclose(f1(Q[::-1]), fn(*Q[::-1].T), rtol=0, atol=TOL)          # one reversed (N, 6)
    np.testing.assert_allclose(f1(Q[:, ::-1][:, ::-1]), fn(*Q.T), rtol=0, atol=TOL)    # a view, negative column step
    Q3 = rng.uniform(-np.pi, np.pi, (4, 5, 6))
    _agree(fc, fn, *np.moveaxis(Q3, -1, 0))                     # a 2-D batch whose axes merge
    _agree(fc, fn, *np.moveaxis(Q3.transpose(1, 0, 2), -1, 0))  # axes that do not merge: that column copied
    np.testing.assert_allclose(f1(Q3.transpose(1, 0, 2)), fn(*np.moveaxis(Q3.transpose(1, 0, 2), -1, 0)),
                               rtol=0, atol=TOL)


@compiles
def test_scalars_broadcast_against_arrays(ur5, rng):
    fc, fn, _ = ur5
    a, b = rng.uniform(-3, 3, 17), rng.uniform(-3, 3, (9, 1))
    out = _agree(fc, fn, 0.3, a, b, -1.2, a[::-1], 2.0)         # (17,) with (9, 1): a (9, 17) batch
    assert out.shape == (9, 17, 6, 6)
    _agree(fc, fn, 0.1, 0.2, 0.3, 0.4, 0.5, rng.uniform(-3, 3, 40))   # five step-0 columns
    _agree(fc, fn, *[np.float32(0.5)] * 5, rng.uniform(-3, 3, 8).astype(np.float32))   # other dtypes
    _agree(fc, fn, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6)                # one configuration of scalars
    assert fc(*[np.zeros(0)] * 6).shape == (0, 6, 6)             # an empty batch


@compiles
def test_misaligned_columns_are_read_correctly(ur5, rng):
    fc, fn, _ = ur5
    raw = np.zeros(8 * 6 * 50 + 1, dtype=np.uint8)
    Q = np.frombuffer(raw.data, dtype=np.float64, offset=1, count=300).reshape(50, 6)   # unaligned
    assert not Q.flags.aligned
    Q[...] = rng.uniform(-3, 3, (50, 6))
    _agree(fc, fn, *Q.T)


@compiles
def test_strided_call_into_out_and_overlap_refused(ur5, rng):
    fc, fn, _ = ur5
    Q = rng.uniform(-3, 3, (64, 6))
    out = np.empty((64, 6, 6))
    assert fc(*Q.T, out=out) is out
    np.testing.assert_allclose(out, fn(*Q.T), rtol=0, atol=TOL)
    big = np.zeros(64 * 36 + 64 * 6)
    shared_out = big[: 64 * 36].reshape(64, 6, 6)
    col = big[64 * 30: 64 * 31]                                   # inside the output
    with pytest.raises(ShapeError, match="share memory"):
        fc(col, *Q.T[1:], out=shared_out)
    with pytest.raises(ShapeError, match="out must be"):
        fc(*Q.T, out=np.empty((64, 36)))
    with pytest.raises(ShapeError, match="broadcast"):
        fc(Q[:3, 0], *Q.T[1:])


@compiles
def test_strided_columns_are_not_packed_into_a_copy(ur5, rng):
    """The kernel gathers the columns itself: f(*Q.T, out=) allocates nothing near the size of Q."""
    fc, fn, _ = ur5
    Q = rng.uniform(-3, 3, (20000, 6))
    out = np.empty((20000, 6, 6))
    fc(*Q.T, out=out)
    tracemalloc.start()
    try:
        fc(*Q.T, out=out)
        fc(*Q[::-1].T, out=out)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < Q.nbytes / 10, peak           # a packed (N, 6) copy would be Q.nbytes
    np.testing.assert_allclose(out, fn(*Q[::-1].T), rtol=0, atol=TOL)


@compiles
def test_eval_cols_refuses_bad_columns(ur5):
    fc, _, _ = ur5
    mod, out = fc._module, np.empty((4, 36))
    cols = [np.zeros(4)] * 6
    with pytest.raises(TypeError, match="eval_cols"):
        mod.eval_cols(out, 4, *cols[:5])
    with pytest.raises(TypeError, match="float64"):
        mod.eval_cols(out, 4, *cols[:5], np.zeros(4, dtype=np.float32))
    with pytest.raises(TypeError, match="n values"):
        mod.eval_cols(out, 4, *cols[:5], np.zeros(3))
    with pytest.raises(TypeError, match="out must be"):
        mod.eval_cols(np.empty((3, 36)), 4, *cols)
    with pytest.raises(ValueError):
        mod.eval_cols(out, -1, *cols)
    mod.eval_cols(out, 4, *cols[:5], np.ones(1))                  # a length-1 column broadcasts
    assert np.isfinite(out).all()


# ---------------------------------------------------------------------------
# Damped least squares
# ---------------------------------------------------------------------------

def _stacked_lstsq(J, V, lam):
    """argmin |J x - V|² + λ²|x|² as the least-squares solution of [J; λI] x = [V; 0] (no normal equations)."""
    m, n = J.shape[-2:]
    J2, V2 = J.reshape(-1, m, n), np.broadcast_to(V, J.shape[:-1]).reshape(-1, m)
    rows = [np.linalg.lstsq(np.vstack([a, lam * np.eye(n)]), np.r_[v, np.zeros(n)], rcond=None)[0]
            for a, v in zip(J2, V2)]
    return np.array(rows).reshape(J.shape[:-2] + (n,))


@pytest.mark.parametrize("shape", [(6, 6), (6, 7), (3, 2), (1, 4), (16, 3)])
@pytest.mark.parametrize("backend", [pytest.param("c", marks=compiles), "numpy"])
def test_damped_least_squares_is_the_regularised_minimiser(shape, backend, rng):
    J = rng.normal(size=(40,) + shape)
    V = rng.normal(size=(40, shape[0]))
    for lam in (0.5, 0.01):
        got = damped_least_squares(J, V, lam, backend=backend)
        want = _stacked_lstsq(J, V, lam)
        np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9 * np.abs(want).max())
    one = damped_least_squares(J[0], V[0], 0.1, backend=backend)
    np.testing.assert_allclose(one, _stacked_lstsq(J[0], V[0], 0.1), rtol=1e-10, atol=1e-12)


@compiles
def test_damped_least_squares_broadcasts_and_takes_lists(rng):
    J = rng.normal(size=(5, 1, 6, 7))
    V = rng.normal(size=(3, 6))
    got = damped_least_squares(J, V, 0.1, backend="c")
    assert got.shape == (5, 3, 7)
    np.testing.assert_allclose(got, damped_least_squares(J, V, 0.1, backend="numpy"), rtol=1e-11, atol=1e-13)
    np.testing.assert_allclose(damped_least_squares(J[0, 0].tolist(), V[0].tolist(), 0.1, backend="c"),
                               got[0, 0], rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(damped_least_squares(np.asfortranarray(J[:, 0]), V[0], 0.1, backend="c"),
                               got[:, 0], rtol=1e-12, atol=1e-14)
    assert damped_least_squares(np.zeros((0, 6, 7)), np.zeros(6), 0.1, backend="c").shape == (0, 7)
    wide = rng.normal(size=(2, 20, 3))                          # past MAX_ROWS: numpy's solve
    np.testing.assert_allclose(damped_least_squares(wide, rng.normal(size=20), 0.1, backend="c").shape, (2, 3))


@pytest.mark.parametrize("bad", [0, 0.0, -0.1, float("nan"), float("inf"), True, "0.1", None])
def test_damped_least_squares_refuses_bad_damping(bad):
    with pytest.raises(InputError, match="damping"):
        damped_least_squares(np.eye(2), [1.0, 1.0], bad)


@compiles
def test_damped_least_squares_refuses_bad_shapes_and_backends():
    with pytest.raises(ShapeError, match=r"\(\.\.\., m, n\)"):
        damped_least_squares(np.eye(3), np.ones(2), 0.1)
    with pytest.raises(ShapeError, match="broadcast"):
        damped_least_squares(np.ones((4, 3, 3)), np.ones((2, 3)), 0.1, backend="c")
    with pytest.raises(ShapeError, match="broadcast"):
        damped_least_squares(np.ones((4, 3, 3)), np.ones((2, 3)), 0.1, backend="numpy")
    with pytest.raises(InputError, match="backend"):
        damped_least_squares(np.eye(3), np.ones(3), 0.1, backend="fortran")


def _by_hand(J, V, lam):
    Jt = np.swapaxes(J, -1, -2)
    return (Jt @ np.linalg.solve(J @ Jt + lam**2 * np.eye(J.shape[-2]), V[..., None]))[..., 0]


@pytest.fixture(scope="module")
def ur5_iv():
    return robots.ur5(numeric=True).inverse_velocity(backend="c").prepare()


@compiles
def test_inverse_velocity_dls_matches_the_formula_by_hand(ur5_iv, rng):
    iv = ur5_iv
    assert iv._J.backend == "c"
    Q, V = rng.uniform(-3, 3, (30, 6)), rng.normal(size=(30, 6))
    J = iv.jacobian(Q)
    for lam in (inverse_module.DAMPING, 0.2):
        np.testing.assert_allclose(iv.dls(Q, V, damping=lam), _by_hand(J, V, lam), rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(iv.dls(Q, V, damping=lam), _stacked_lstsq(J, V, lam), rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(iv.dls(Q[0], V[0]), _by_hand(J[0], V[0], inverse_module.DAMPING), rtol=1e-9,
                               atol=1e-9)
    np.testing.assert_allclose(iv.dls(Q, V[0]), _by_hand(J, V[0], inverse_module.DAMPING), rtol=1e-9, atol=1e-9)
    with pytest.raises(InputError, match="damping"):
        iv.dls(Q[0], V[0], damping=float("nan"))


@compiles
def test_prepare_builds_the_solver_and_the_hessian_ahead(monkeypatch, rng):
    iv = robots.planar_3r(numeric=True).inverse_velocity(backend="c")
    assert iv.prepare() is iv and c_linalg.prepare_dls()
    assert iv._H is None
    assert iv.prepare(hessian=True) is iv and iv._H is not None
    H = iv._H

    def no_compile(*args, **kw):
        raise AssertionError("compiled after prepare()")

    monkeypatch.setattr(inverse_module, "hessian", no_compile)
    monkeypatch.setattr(c_linalg, "load_extension", no_compile)
    q = rng.uniform(-3, 3, 3)
    assert iv.manipulability_gradient(q).shape == (3,) and iv._H is H
    assert iv.dls(q, [0.1, 0.2, 0.0, 0.0, 0.0, 0.3]).shape == (3,)


@compiles
def test_compiles_are_logged(tmp_path, caplog):
    from symkin.numeric.c_build import C_BLOCK, extension_source, load_extension

    block = f"    for (int j = 0; j < {C_BLOCK}; j++) out[j] = 3*in[j];"
    name, src = extension_source(1, 1, "    out[0] = 3*in[0];", block)
    with caplog.at_level(logging.INFO, logger="symkin.numeric.c_build"):
        load_extension(name, src, str(tmp_path / "cache"))
    messages = [r.getMessage() for r in caplog.records if r.name == "symkin.numeric.c_build"]
    assert any(m.startswith(f"compiling C module {name}") for m in messages), messages
    assert any(m.startswith(f"compiled {name} in ") for m in messages), messages


# ---------------------------------------------------------------------------
# Sweeps of a matrix-valued function
# ---------------------------------------------------------------------------

def test_sweep_of_a_matrix_function_without_measure_says_what_measure_must_be():
    pytest.importorskip("dask")
    from symkin.numeric.sweep import sweep

    J = robots.planar_2r(numeric=True).jacobian(task="position").lambdify()
    grid = [np.linspace(-np.pi, np.pi, 27)] * 2
    with pytest.raises(InputError, match=r"shape \(3, 2\) per configuration.*pass measure=") as err:
        sweep(J, grid, chunk=729)
    assert "reshape" not in str(err.value)
    with pytest.raises(InputError, match=r"measure returned shape \(100, 3\) for a chunk of 100"):
        sweep(J, grid, measure=lambda M, q: M[..., 0], chunk=100)
    with pytest.raises(InputError, match="not numbers"):
        sweep(J, grid, measure=lambda M, q: "x", chunk=100)
    r = sweep(J, grid, measure=lambda M, q: np.abs(np.linalg.det(M[..., :2, :]))[:, None], chunk=100)
    assert r.count == 729 and r.max == pytest.approx(1.0, abs=1e-2)   # a (k, 1) column is one number each


@compiles
def test_dls_too_small_a_damping_at_a_singular_jacobian_is_an_error_not_nan(rng):
    # review finding: the C Cholesky took sqrt of a rounding-negative pivot and returned NaN silently
    A = rng.normal(size=(2000, 6, 3)) @ rng.normal(size=(2000, 3, 7))      # rank 3 of 6
    V = rng.normal(size=(2000, 6))
    with pytest.raises(SingularConfigurationError, match="larger damping"):
        c_linalg.damped_least_squares(A, V, 1e-9, backend="c")
    q = c_linalg.damped_least_squares(A, V, 1e-2, backend="c")
    assert np.isfinite(q).all()


def test_dls_refuses_complex_input():
    with pytest.raises(InputTypeError, match="real numbers"):
        c_linalg.damped_least_squares(np.eye(6, 7) * 1j, np.ones(6), 0.1, backend="numpy")
    with pytest.raises(InputTypeError, match="real numbers"):
        c_linalg.damped_least_squares(np.eye(6, 7), np.ones(6) * 1j, 0.1, backend="numpy")
