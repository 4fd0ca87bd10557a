"""Tier 2: one configuration given as its argument groups goes straight to the C module's ``call(*parts)``.

``f(q, q_dot, q_ddot)`` or ``M(q)`` with exact float64 vectors is checked,
evaluated and allocated in C (the fast entry, ``NumericFunction._fast``).
Everything else -- lists, float32, a batch, a strided or misaligned
vector, a subclass, a 0-d array, a wrong count or length, an ``out=`` --
comes back as ``NotImplemented`` and takes the general path, which must
give the same numbers or its clear errors. Wrapping ``_fast`` in a
counting function shows which calls the fast entry answered.
"""

import pickle

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import InputTypeError, ShapeError, robots
from symkin.dynamics.programs import gravity_program, inverse_dynamics_program, mass_matrix_program
from symkin.numeric import c_build

pytestmark = [pytest.mark.numeric, pytest.mark.usefixtures("c_backend")]


@pytest.fixture(scope="module")
def arm_params():
    arm = robots.planar_3r(numeric=True).with_inertia("symbolic")
    params = {**{s: 1.0 for s in map(str, arm.bodies[0].free_symbols | arm.bodies[1].free_symbols
                                     | arm.bodies[2].free_symbols)}, "g": 9.81}
    return arm, params


@pytest.fixture(scope="module")
def tau(arm_params):
    arm, params = arm_params
    result = inverse_dynamics_program(arm, False)
    return result.lambdify(backend="c", params=params), result.lambdify(params=params)


@pytest.fixture(scope="module")
def mass(arm_params):
    arm, params = arm_params
    result = mass_matrix_program(arm)
    return result.lambdify(backend="c", params=params), result.lambdify(params=params)


@pytest.fixture(scope="module")
def grav(arm_params):
    arm, params = arm_params
    result = gravity_program(arm)
    return result.lambdify(backend="c", params=params), result.lambdify(params=params)


@pytest.fixture
def spy(monkeypatch):
    """``spy(f)``: wrap ``f._fast``; the list it returns gets True for each call it answered, False for NotImplemented."""
    def wrap(f):
        hits, real = [], f._fast
        assert real is not None

        def fast(*parts):
            res = real(*parts)
            hits.append(res is not NotImplemented)
            return res

        monkeypatch.setattr(f, "_fast", fast)
        return hits
    return wrap


def general(f, *args, monkeypatch):
    """``f(*args)`` on the general path (no fast entry)."""
    with monkeypatch.context() as m:
        m.setattr(f, "_fast", None)
        return f(*args)


def same_bits(a, b):
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


def states(n, k, seed):
    rng = np.random.default_rng(seed)
    return [[rng.normal(size=n) for _ in range(k)] for _ in range(25)]


# -- the fast entry --------------------------------------------------------------------------------------

def test_the_modules_have_the_fast_entry_for_vector_groups(tau, mass, grav):
    for f, _ in (tau, mass, grav):
        assert f._fast is not None and f._fast is f._module.call
        assert "#define SYMKIN_FAST_CALL 1" in f.source and f"numpy {np.__version__}" in f.source
    assert "#define GROUP_LENGTHS 3, 3, 3" in tau[0].source
    assert "#define RESULT_SHAPE 3, 3" in mass[0].source and "#define RESULT_NDIM 2" in mass[0].source


@pytest.mark.parametrize("which, k", [("tau", 3), ("mass", 1), ("grav", 1)])
def test_lean_calls_take_the_fast_entry_bitwise_like_the_general_path(which, k, request, spy, monkeypatch):
    fc, fn = request.getfixturevalue(which)
    hits = spy(fc)
    for args in states(3, k, seed=7 + k):
        got = fc(*args)
        assert hits[-1] is True                                  # answered in C
        assert same_bits(got, general(fc, *args, monkeypatch=monkeypatch))
        assert got.shape == fc.shape and got.flags.c_contiguous
        np.testing.assert_allclose(got, fn(*args), rtol=1e-12, atol=1e-12)
    assert len(hits) == 25


def test_a_read_only_vector_is_read_in_place(tau, spy):
    fc, fn = tau
    q, v, a = states(3, 3, seed=3)[0]
    for x in (q, v, a):
        x.setflags(write=False)
    hits = spy(fc)
    np.testing.assert_allclose(fc(q, v, a), fn(q, v, a), rtol=1e-12, atol=1e-12)
    assert hits == [True]


def test_each_call_returns_a_fresh_writable_array(tau, mass):
    for f, k in ((tau[0], 3), (mass[0], 1)):
        args = states(3, k, seed=11)[0]
        r1, r2 = f(*args), f(*args)
        assert r1 is not r2 and not np.shares_memory(r1, r2)
        assert r1.flags.writeable and r1.flags.owndata and r1.base is None
        keep = r2.copy()
        r1[...] = 1e300
        assert same_bits(r2, keep) and same_bits(f(*args), keep)


def test_the_fast_entry_survives_a_pickle(tau, monkeypatch):
    fc, _ = tau
    again = pickle.loads(pickle.dumps(fc))
    assert again._fast is not None
    q, v, a = states(3, 3, seed=12)[0]
    assert same_bits(again(q, v, a), fc(q, v, a))


def test_a_scalar_result_and_a_scalar_argument(monkeypatch):
    q = sp.symbols("a b c")
    t = sp.Symbol("t")
    s = symkin.lambdify([q], q[0] * q[1] - sp.sin(q[2]), backend="c")   # one group, a 0-d result
    x = np.array([2.0, 3.0, 0.5])
    r = s(x)
    assert s._fast is not None and r.shape == () and same_bits(r, general(s, x, monkeypatch=monkeypatch))
    assert float(r) == pytest.approx(6.0 - np.sin(0.5), abs=1e-15)
    st = symkin.lambdify([q, t], q[0] * t, backend="c")                # a scalar group: no fast entry
    assert st._fast is None and "#define SYMKIN_FAST_CALL" not in st.source
    assert float(st(np.ones(3), 2.0)) == 2.0


def test_the_entry_itself_answers_not_implemented_without_an_error(tau):
    call = tau[0]._module.call
    z = np.zeros(3)
    assert call() is NotImplemented and call(z, z) is NotImplemented and call(z, z, z, z) is NotImplemented
    assert call(z, z, [0.0] * 3) is NotImplemented and call(z, z, None) is NotImplemented
    assert call(z, z, np.zeros(4)) is NotImplemented and call(z, z, np.zeros((1, 3))) is NotImplemented
    assert call(z, z, np.zeros(3, np.float32)) is NotImplemented and call(z, z, np.zeros(3, ">f8")) is NotImplemented
    assert call(z, z, z).shape == (3,)


# -- everything else: the general path, its numbers and its errors ----------------------------------------

def test_other_vectors_fall_back_and_agree(tau, spy, monkeypatch):
    fc, fn = tau
    rng = np.random.default_rng(5)
    Q = rng.normal(size=(3, 4))
    q, v, a = Q[:, 0], Q[:, 1], Q[:, 2]                       # strided columns: not C-contiguous
    assert not q.flags.c_contiguous
    qc, vc, ac = (np.ascontiguousarray(x) for x in (q, v, a))
    want = fc(qc, vc, ac)
    np.testing.assert_allclose(want, fn(qc, vc, ac), rtol=1e-12, atol=1e-12)

    class Sub(np.ndarray):
        pass

    long = rng.normal(size=6)
    misaligned = np.frombuffer(b"\0" + qc.tobytes(), dtype=np.float64, offset=1)
    assert not misaligned.flags.aligned
    hits = spy(fc)
    cases = [((q, v, a), want),
             ((list(qc), list(vc), list(ac)), want),
             ((qc.view(Sub), vc, ac), want),
             ((qc.astype(">f8"), vc, ac), want),
             ((misaligned, vc, ac), want),
             ((long[::2], vc, ac), fc(np.ascontiguousarray(long[::2]), vc, ac)),
             ((qc.astype(np.float32), vc, ac), fc(qc.astype(np.float32).astype(np.float64), vc, ac))]
    for args, expected in cases:
        del hits[:]
        got = fc(*args)
        assert hits == [False]                                # offered to the fast entry, refused
        assert same_bits(got, expected)


def test_a_batch_falls_back_and_agrees(tau, mass, spy):
    fc, fn = tau
    B = [np.random.default_rng(s).normal(size=(5, 3)) for s in (1, 2, 3)]
    hits = spy(fc)
    got = fc(*B)
    assert hits == [False] and got.shape == (5, 3)
    np.testing.assert_allclose(got, fn(*B), rtol=1e-12, atol=1e-12)
    for i in range(5):
        np.testing.assert_allclose(got[i], fc(B[0][i], B[1][i], B[2][i]), rtol=1e-13, atol=1e-12)
    mc, _ = mass
    hits = spy(mc)
    got = mc(B[0])
    assert hits == [False] and got.shape == (5, 3, 3)
    for i in range(5):
        np.testing.assert_allclose(got[i], mc(B[0][i]), rtol=1e-13, atol=1e-12)
    assert hits[1:] == [True] * 5


def test_single_group_fallbacks_agree(mass, spy):
    mc, mn = mass
    Q = np.random.default_rng(8).normal(size=(3, 4))
    want = mc(np.ascontiguousarray(Q[:, 1]))
    hits = spy(mc)
    for x in (Q[:, 1], list(Q[:, 1]), Q[:, 1].astype(">f8"), np.ascontiguousarray(Q[:, 1])):
        assert same_bits(mc(x), want)
    assert hits == [False, False, False, True]
    np.testing.assert_allclose(mc(Q[:, 1]), mn(Q[:, 1]), rtol=1e-12, atol=1e-12)


def test_out_skips_the_fast_entry(tau, mass, spy):
    fc, _ = tau
    q, v, a = states(3, 3, seed=9)[0]
    want = fc(q, v, a)
    hits = spy(fc)
    out = np.empty(3)
    assert fc(q, v, a, out=out) is out and same_bits(out, want)
    mc, _ = mass
    hits_m = spy(mc)
    out = np.empty((3, 3))
    assert mc(q, out=out) is out
    assert hits == [] and hits_m == []
    with pytest.raises(ShapeError, match="out must be a float64 array of shape"):
        fc(q, v, a, out=np.empty(4))


def test_wrong_calls_keep_their_clear_errors(tau, mass, spy):
    fc, _ = tau
    mc, _ = mass
    z = np.zeros(3)
    hits = spy(fc)
    with pytest.raises(ShapeError, match="theta_1_dot"):
        fc(z, np.zeros(4), z)
    with pytest.raises(ShapeError, match="last axis of length 3"):
        fc(np.zeros(2), z, np.zeros(4))
    with pytest.raises(ShapeError, match="last axis of length 3"):
        fc(np.array(1.0), z, z)                               # a 0-d array
    with pytest.raises(InputTypeError, match=r"expected 3 argument\(s\)"):
        fc(z, z)
    with pytest.raises(InputTypeError, match=r"expected 3 argument\(s\)"):
        fc(z, z, z, z)
    with pytest.raises(InputTypeError, match=r"expected 3 argument\(s\)"):
        fc(np.zeros(9))                                       # one packed vector is not three groups
    with pytest.raises(ShapeError, match="do not broadcast"):
        fc(np.zeros((2, 3)), np.zeros((3, 3)), z)
    assert hits == [False] * 7
    hits = spy(mc)
    with pytest.raises(ShapeError, match="last axis of length 3"):
        mc(np.zeros(4))
    with pytest.raises(ShapeError, match="last axis of length 3"):
        mc(np.array(0.5))
    with pytest.raises(InputTypeError, match=r"expected 1 argument\(s\)"):
        mc()
    assert hits == [False] * 3


# -- building ---------------------------------------------------------------------------------------------

def test_without_numpy_headers_the_module_has_no_fast_entry(monkeypatch):
    x = sp.symbols("u v")
    expr = [sp.sin(x[0]) * x[1], x[0] - x[1] ** 2]
    with_fast = symkin.lambdify([x], expr, backend="c")
    monkeypatch.setattr(c_build, "numpy_include", lambda: None)
    plain = symkin.lambdify([x], expr, backend="c")
    assert plain._fast is None and with_fast._fast is not None
    assert "#define SYMKIN_FAST_CALL" not in plain.source and f"numpy {np.__version__}" not in plain.source
    y = np.array([0.3, -1.2])
    assert same_bits(plain(y), with_fast(y))


def test_groups_must_sum_to_the_inputs():
    block = f"    for (int j = 0; j < {c_build.C_BLOCK}; j++) out[j] = 2*in[j];"
    if c_build.numpy_include() is None:
        pytest.skip("no numpy headers")
    with pytest.raises(ValueError, match="summing to 2"):
        c_build.extension_source(2, 1, "    out[0] = in[0] + in[1];", block, groups=(1,))
    name, src = c_build.extension_source(2, 1, "    out[0] = in[0] + in[1];", block, groups=(1, 1), shape=())
    assert "#define RESULT_NDIM 0" in src and name != c_build.extension_source(
        2, 1, "    out[0] = in[0] + in[1];", block, groups=(2,), shape=())[0]
