"""The result protocol: every matrix-valued result is a SymPy matrix to the world.

The operations table below runs each operation a SymPy user applies to a
Matrix on each result type and on the plain matrix it holds, and requires
the same answer (or the same error). Metadata must stay reachable on the
result and must never leak into the results of operations.
"""

from __future__ import annotations

import copy
import pickle

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import robots
from symkin.core import code_export as codegen
from symkin.report.document import Derivation
from symkin.parallel import four_bar
from symkin.core.results import MatrixResult

pytestmark = pytest.mark.symbolic

Plain = sp.ImmutableDenseMatrix


def _fx():
    return sp.symbols("f_x f_y", real=True)


# name -> (factory, argument groups for numeric evaluation, metadata names that must be reachable)
RESULTS = {
    "jacobian": (lambda: robots.planar_2r().jacobian(), lambda r: [r.coordinates],
                 ("chain", "frame", "link", "point", "task", "row_names", "coordinates")),
    "jacobian-task": (lambda: robots.planar_3r().jacobian(task="planar"), lambda r: [r.coordinates],
                      ("task", "row_names")),
    "jacobian-frame": (lambda: robots.planar_3r().jacobian(frame=2), lambda r: [r.coordinates], ("frame",)),
    "analytical": (lambda: robots.planar_2r().analytical_jacobian("ZYX"),
                   lambda r: [r.coordinates, r.angles], ("sequence", "angles", "geometric", "frame")),
    "link-omega": (lambda: robots.planar_3r().link_velocities()[3].omega,
                   lambda r: [r.chain.coordinates, r.chain.rates], ("quantity", "frame", "described_in")),
    "link-V": (lambda: robots.planar_3r().link_velocities()[3].v,
               lambda r: [r.chain.coordinates, r.chain.rates], ("quantity", "frame", "described_in")),
    "link-twist": (lambda: robots.planar_2r().link_velocities().base()[2].twist,
                   lambda r: [r.chain.coordinates, r.chain.rates], ("quantity",)),
    "point-velocity": (lambda: robots.planar_2r().point_velocity(2, (1, 0, 0)),
                       lambda r: [r.chain.coordinates, r.chain.rates], ("point",)),
    "joint-forces": (lambda: robots.planar_2r().joint_forces((*_fx(), 0), (0, 0, 0), frame=0),
                     lambda r: [r.chain.coordinates, r.wrench_symbols], ("force", "moment", "method")),
    "loop-J_x": (lambda: four_bar().velocity().J_x, lambda r: [r.mechanism.variables], ("mechanism", "name")),
    "loop-J_theta": (lambda: four_bar().velocity().J_theta, lambda r: [r.mechanism.variables],
                     ("mechanism", "name")),
    "loop-forward": (lambda: four_bar().velocity().forward(), lambda r: [r.mechanism.variables], ("name",)),
    "omega-space": (lambda: symkin.omega_space(symkin.euler("ZYZ", symkin.coordinates("alpha beta gamma"))),
                    lambda r: [r.coordinates, [q.rate for q in r.coordinates]], ("quantity", "coordinates")),
    "omega-body": (lambda: symkin.omega_body(symkin.euler("ZYX", symkin.coordinates("alpha beta gamma"))),
                   lambda r: [r.coordinates, [q.rate for q in r.coordinates]], ("quantity", "coordinates")),
    "euler-rate": (lambda: symkin.euler_rate_matrix("ZYZ", symkin.coordinates("alpha beta gamma"), "body"),
                   lambda r: [r.coordinates], ("quantity", "coordinates", "sequence")),
    "rotation-point-velocity": (lambda: symkin.point_velocity(symkin.euler("ZYZ", symkin.coordinates("alpha beta gamma")),
                                                              (1, 0, 0)),
                                lambda r: [r.coordinates, [q.rate for q in r.coordinates]], ("quantity",)),
    "jacobian-dot": (lambda: robots.planar_2r().jacobian_dot(), lambda r: [r.coordinates, [q.rate for q in r.coordinates]],
                     ("chain", "frame", "link", "point", "row_names", "coordinates")),
    "jacobian-dot-rates": (lambda: robots.planar_3r().jacobian_dot_rates(frame=2),
                           lambda r: [r.coordinates, [q.rate for q in r.coordinates]], ("frame", "row_names")),
    "link-omega-dot": (lambda: robots.planar_3r().link_accelerations()[3].omega_dot,
                       lambda r: [r.chain.coordinates, r.chain.rates, [q.rate.rate for q in r.chain.coordinates]],
                       ("quantity", "frame", "described_in")),
    "link-V-dot": (lambda: robots.planar_2r().link_accelerations()[2].v_dot,
                   lambda r: [r.chain.coordinates, r.chain.rates, [q.rate.rate for q in r.chain.coordinates]],
                   ("quantity", "frame")),
    "inverse-jacobian": (lambda: robots.planar_2r().inverse_jacobian(), lambda r: [r.coordinates],
                         ("chain", "frame", "row_names", "singular", "coordinates")),
}

NAMES = sorted(RESULTS)


@pytest.fixture(params=NAMES)
def case(request):
    factory, argf, meta = RESULTS[request.param]
    r = factory()
    return r, r.matrix, argf(r), meta


def _params(r):
    src = getattr(r, "chain", None) or getattr(r, "mechanism", None)
    return dict(src.parameters) if src is not None else {}


def _values(r, groups, rng):
    return [rng.uniform(-1.5, 1.5, len(g)) for g in groups]


def _free_params(r, groups):
    bound = {s for g in groups for s in g}
    return sorted((s for s in r.free_symbols if s not in bound), key=str)


def _numeric_subs(r, groups):
    rng = np.random.default_rng(3)
    return {s: float(rng.uniform(0.5, 1.5)) for s in _free_params(r, groups)}


# --- the table ------------------------------------------------------------------

def test_is_a_matrix_result(case):
    r, M, _, meta = case
    assert isinstance(r, MatrixResult) and isinstance(r, sp.MatrixBase)
    assert type(M) is Plain
    for name in meta:
        getattr(r, name)  # reachable
    assert r.describe()


def test_conversions_keep_shape(case):
    r, M, _, _ = case
    assert sp.sympify(r) == M and sp.sympify(r).shape == M.shape
    assert sp.Matrix(r).shape == M.shape and sp.Matrix(r) == sp.Matrix(M)
    assert sp.ImmutableMatrix(r) == M
    a = np.array(r)
    assert a.shape == M.shape and (a == np.array(M)).all()
    assert r.tolist() == M.tolist()
    assert list(r) == list(M) and len(r) == len(M)


def test_printing_is_the_plain_matrix(case):
    r, M, _, _ = case
    assert str(r) == str(M)
    assert repr(r) == repr(M)
    assert sp.srepr(r) == sp.srepr(M)
    assert sp.latex(r) == sp.latex(M)
    assert sp.pretty(r) == sp.pretty(M)
    assert symkin.latex(r) == symkin.latex(M)
    assert symkin.latex(r, compact=False) == symkin.latex(M, compact=False)
    assert "<" not in str(r)


def test_jupyter_display_is_lecture_notation(case):
    r, M, _, _ = case
    html = r._repr_latex_()
    assert html.startswith("$$") and symkin.latex(M) in html


def test_equality_and_hash(case):
    r, M, _, _ = case
    assert r == M and M == r and r == r
    assert not (r != M)
    assert hash(r) == hash(M)
    assert r != 2 * M + sp.ones(*M.shape)


def test_indexing(case):
    r, M, _, _ = case
    assert r.shape == M.shape and r.rows == M.rows and r.cols == M.cols
    assert r[0] == M[0] and r[0, 0] == M[0, 0]
    assert r[0, :] == M[0, :] and r[:, 0] == M[:, 0]
    assert r[-1] == M[-1]
    with pytest.raises(TypeError):
        r[0, 0] = 1


def test_arithmetic_returns_plain_matrices(case):
    r, M, _, _ = case
    x = sp.Matrix(sp.symbols(f"x_0:{M.cols}"))
    y = sp.Matrix(sp.symbols(f"y_0:{M.rows}")).T
    pairs = [
        (2 * r, 2 * M), (r * 2, M * 2), (r + r, M + M), (r - r, M - M), (-r, -M), (r / 2, M / 2),
        (r + M, 2 * M), (M + r, 2 * M), (r @ x, M @ x), (r * x, M * x), (y @ r, y @ M), (y * r, y * M),
        (r.T, M.T), (r.transpose(), M.transpose()), (r.applyfunc(sp.expand), M.applyfunc(sp.expand)),
        (r.subs(M.free_symbols and {next(iter(sorted(M.free_symbols, key=str))): 0} or {}),
         M.subs(M.free_symbols and {next(iter(sorted(M.free_symbols, key=str))): 0} or {})),
        (r.xreplace({}), M.xreplace({})), (r.evalf(5), M.evalf(5)), (r.as_mutable(), M.as_mutable()),
        (sp.Matrix.hstack(r, r), sp.Matrix.hstack(M, M)), (sp.Matrix.vstack(r, r), sp.Matrix.vstack(M, M)),
        (r.row_join(M), M.row_join(M)), (r.reshape(M.cols, M.rows), M.reshape(M.cols, M.rows)),
        (r.expand(), M.expand()), (r.doit(), M.doit()), (copy.copy(r), M), (copy.deepcopy(r), M),
    ]
    for got, want in pairs:
        assert got == want
        assert not isinstance(got, MatrixResult) or got is r or isinstance(got, type(r))
    for got in (2 * r, r + r, r.T, r.subs({}), r.applyfunc(sp.expand), r @ x, -r, r.evalf(3)):
        assert type(got) in (Plain, sp.MutableDenseMatrix), type(got)
        assert not hasattr(got, "chain") and not hasattr(got, "mechanism")


def test_calculus(case):
    r, M, groups, _ = case
    s = groups[0][0]
    assert r.diff(s) == M.diff(s)
    assert sp.diff(r, s) == sp.diff(M, s)
    t = sp.Symbol("t")
    assert sp.diff(r, t) == sp.diff(M, t)
    if M.cols == 1:
        assert r.jacobian([s]) == M.jacobian([s])
    assert sp.cse(r) == sp.cse(M)
    assert symkin.cse(r) == symkin.cse(M)
    assert symkin.simplify(r) == symkin.simplify(M)
    assert r.free_symbols == M.free_symbols
    assert r.has(s) == M.has(s)


@pytest.mark.slow  # SymPy's inv, adjugate and rank of every result (seconds for the 6x6 ones)
def test_linear_algebra(case):
    r, M, _, _ = case
    if M.rows == M.cols:
        assert r.det(method="berkowitz") == M.det(method="berkowitz")
        assert r.inv() == M.inv()
        assert r.adjugate() == M.adjugate()
    else:
        with pytest.raises(sp.matrices.exceptions.NonSquareMatrixError):
            M.inv()
        with pytest.raises(sp.matrices.exceptions.NonSquareMatrixError):
            r.inv()
    assert r.rank() == M.rank()
    assert (r.T @ r) == (M.T @ M)


def test_lambdify_everywhere(case):
    r, M, groups, _ = case
    rng = np.random.default_rng(11)
    extra = _numeric_subs(r, groups)
    Mn = M.xreplace({k: sp.Float(v) for k, v in extra.items()}) if extra else M
    rn = r.xreplace({k: sp.Float(v) for k, v in extra.items()}) if extra else r
    vals = _values(r, groups, rng)
    want = symkin.lambdify(groups, Mn)(*vals)
    assert np.allclose(symkin.lambdify(groups, rn)(*vals), want)
    # the result's own lambdify: the chain's published parameters, else all symbols must be arguments
    params = {**_params(r), **{str(k): v for k, v in extra.items()}}
    f = r.lambdify(params=params)
    g = symkin.lambdify(groups, M, params=params)
    assert np.allclose(f(*vals), g(*vals))
    # SymPy's own lambdify
    flat = [s for grp in groups for s in grp]
    h = sp.lambdify(flat, rn, "numpy")
    hv = np.array(h(*[v for grp in vals for v in grp]), dtype=float)
    assert hv.shape == M.shape  # SymPy keeps (n, 1); symkin's functions give (n,) for a column
    assert np.allclose(hv.ravel(), np.ravel(want))


def test_code_export(case):
    r, M, groups, _ = case
    extra = {str(k): v for k, v in _numeric_subs(r, groups).items()}
    assert codegen.c_code("f", groups, r, params=extra) == codegen.c_code("f", groups, M, params=extra)
    assert codegen.python_code("f", groups, r, params=extra) == codegen.python_code("f", groups, M, params=extra)


def test_documents(case):
    r, M, _, _ = case
    a, b = Derivation("t"), Derivation("t")
    a.equation("X", r)
    b.equation("X", M)
    assert a.to_latex() == b.to_latex() and a.to_text() == b.to_text()


def test_pickle_keeps_metadata(case):
    r, M, _, meta = case
    back = pickle.loads(pickle.dumps(r))
    assert type(back) is type(r) and back == M
    for name in meta:
        if name not in ("chain", "mechanism", "geometric"):
            assert getattr(back, name) == getattr(r, name)


# --- determinants follow the task rule ----------------------------------------------

def test_det_follows_task_rule():
    J = robots.planar_2r().jacobian()
    assert J.det() == J.singularities().determinant
    assert J.det(rows=[0, 1]) == J.det()
    assert sp.simplify(J.det() - J.matrix[:2, :].det()) == 0
    J3 = robots.planar_3r().jacobian()
    assert J3.det() == J3.det(task="planar") == J3.det(rows=[0, 1, 5])
    with pytest.raises(ValueError, match="unknown task"):
        J3.det(task="cartesian")
    with pytest.raises(ValueError, match="not among"):
        robots.planar_3r().jacobian(task="planar").det(task="full")


def test_plain_matrix_singularities():
    M = robots.planar_2r().jacobian().matrix
    s = symkin.singularities(M)
    assert s.task == ("v_x", "v_y") and [str(c) for c in s] == ["sin(theta_2) = 0  (theta_2 = 0, pi)"]


def test_singular_sets_have_one_interface():
    serial = robots.planar_3r().singularities()
    loop = four_bar().singularities()
    assert "s_{2} = 0" in serial._repr_latex_() and "\\sin" not in serial._repr_latex_()
    assert "\\text{II: }" in loop._repr_latex_()
    for s in (serial, loop):
        assert isinstance(s, symkin.SingularSet)
        assert s._repr_latex_().startswith("$$")
        assert repr(s).startswith("<SingularSet") and "Singularity(" not in repr(s)
        assert s.task and s.description and len(s) == len(list(s))
        assert all(hasattr(c, "holds") and hasattr(c, "latex") for c in s)
