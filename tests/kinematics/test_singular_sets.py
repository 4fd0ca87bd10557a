"""Tier 2: singular sets against the numeric rank of the task rows.

The lecture's *singularities in the velocity domain* (Ghosal, lecture 19,
outline): the configurations where the task rows of the manipulator
Jacobian lose rank, ``det J = 0`` for a square task. For every robot in
:data:`symkin.robots.CATALOGUE` (published parameter values), for the
3-joint RRP arm of the lecture (``d_1 = h = 0.5``) and for the redundant
case of the planar 3R's two position rows, ``chain.singularities()`` is
compared with the numeric singular values of ``J.rows_of(s.task)``
(lambdified, frame 0; rank does not depend on the frame), with a seeded
generator:

1. **on a condition the rank drops**: for each reported
   :class:`~symkin.Singularity` with a joint variable, one joint is solved
   from ``factor = 0`` (grid over ``(-π, π]`` for an R joint, ``[-2, 2]`` for
   a P joint, then ``brentq`` on the sign changes) with the others random,
   and ``σ_min/σ_max < 1e-8`` there; a one-joint factor's roots equal its
   ``values``; every :class:`~symkin.SingularFamily` is singular at every
   combination of its conditions' values;
2. **off the conditions the rank is full**: random configurations where no
   reported item holds (nor is near holding) have ``σ_min/σ_max > 1e-10``;
   parameter-only conditions (``a_2 = 0``) are false at the published
   values and dropped factors do not vanish;
3. **no missed drops**: ``σ_min/σ_max`` minimised from random starts
   (Nelder–Mead); every local minimum below ``1e-7`` lies on a reported
   condition (first-order distance ``|f|/|∇f|`` in joint units) for an exact
   set, and has all maximal minors vanishing (Cauchy–Binet:
   ``sqrt(Σ minor²) = Π σ_i``) for a redundant arm (the Panda);
   the determinant (or the minors) agree with the numeric task rows;
4. the textbook sets and rows, symbolically: planar 2R, planar 3R, RRP,
   a planar 2R with real (not positive) lengths, the redundant 2 × 3 case.

``Singularity.holds`` and ``SingularSet.contains`` are also required to
accept the listed values of a condition in floating point
(``θ_2 = math.pi`` for ``sin θ_2 = 0``).

The Panda's singular set (tens of seconds) and every lambdified function
are computed once per robot (:func:`_case`, cached for the module).

References
----------
Ghosal, lecture 19, outline: singularities in the velocity domain
(``det J = 0``) and in the force domain.
"""

import itertools
import math
from functools import lru_cache

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import brentq, minimize

import symkin
from symkin import SerialChain, SingularFamily, Singularity, robots

from support import NUMERIC_SLOW_ARMS, slow_when

pytestmark = pytest.mark.numeric

#: On a condition: the task rows count as rank-deficient below this σ_min/σ_max.
RANK_DROP = 1e-8
#: Off the conditions: the task rows must have σ_min/σ_max above this.
FULL_RANK = 1e-10
#: A local minimum of σ_min/σ_max below this is a rank drop found by the search.
SEARCH_DROP = 1e-7
#: A found rank drop must be this close (|f|/|∇f|, rad or m) to a reported condition.
NEAR = 1e-4
#: Off-condition samples closer than this to a reported condition are skipped.
AWAY = 1e-3
#: Redundant arm: sqrt(Σ minor²)/σ_max^m at a found rank drop (≤ σ_min/σ_max < 1e-7 if right).
MINOR_DROP = 1e-6

N_ON = 16          # samples of the other joints per condition
N_FAMILY = 6       # samples per value combination of a family
N_OFF = 256        # off-condition configurations
N_STARTS = 24      # starts of the rank-drop search
N_DET = 32         # configurations for the determinant / minors check
GRID = 1441        # grid points for the sign changes of a factor
R_RANGE = (-math.pi, math.pi)
R_GRID = (-math.pi - 0.01, math.pi + 0.01)   # (-π, π] with a margin: roots at ±π change sign inside
P_RANGE = (-2.0, 2.0)
P_BOUNDS = (-3.0, 3.0)  # the search keeps prismatic joints bounded (σ_max grows with them)


def rrp_arm() -> SerialChain:
    """The lecture's 3-joint RRP arm (modified DH), ``h = 0.5``."""
    t1, t2, d3 = symkin.coordinates("theta_1 theta_2 d_3")
    h = sp.Symbol("h", positive=True)
    rows = [{"theta": t1, "d": h}, {"alpha": -sp.pi / 2, "theta": t2}, {"alpha": sp.pi / 2, "d": d3}]
    return SerialChain.from_dh(rows, name="rrp", parameters={h: 0.5})


#: name -> (chain constructor, keyword arguments of ``singularities``).
CASES = {name: (robots.CATALOGUE[name], {}) for name in robots.CLOSED_FORM}  # long chains: too many minors
CASES["rrp"] = (rrp_arm, {})
CASES["planar-3r[v_x,v_y]"] = (robots.planar_3r, {"rows": [0, 1]})
CASE_NAMES = sorted(CASES)


def _wrap(x: float) -> float:
    """An angle in (-π, π]."""
    y = math.remainder(x, 2 * math.pi)
    return math.pi if y <= -math.pi + 1e-12 else y


class _Case:
    """One robot: its singular set and numeric task rows and conditions (published parameters)."""

    def __init__(self, name):
        build, kwargs = CASES[name]
        chain = build()
        self.name = name
        self.chain = chain
        self.sset = chain.singularities(**kwargs)
        self.coords = tuple(chain.coordinates)
        self.n = len(self.coords)
        self.kinds = tuple(chain.kinds[chain.joint_frame(q) - 1] for q in self.coords)
        self.params = {s: float(v) for s, v in chain.parameters.items()}
        J = chain.jacobian()
        self.m = len(self.sset.task)
        self.task_matrix = symkin.lambdify([self.coords], J.rows_of(self.sset.task), params=chain.parameters)
        self._fg = {}   # Singularity -> lambdified (f, ∇_q f)
        for it in self.sset:
            for c in it.conditions:
                if self.joint_vars(c) and c not in self._fg:
                    grad = [sp.diff(c.factor, q) for q in self.coords]
                    self._fg[c] = symkin.lambdify([self.coords], sp.Matrix([c.factor, *grad]),
                                                  params=chain.parameters)

    # -- configurations -------------------------------------------------------
    def sample(self, rng, k):
        cols = [rng.uniform(*R_RANGE, k) if kind == "R" else rng.uniform(*P_RANGE, k) for kind in self.kinds]
        return np.stack(cols, axis=-1)

    def values(self, q):
        """Symbol -> float mapping of the published parameters and the configuration ``q``."""
        out = dict(self.params)
        out.update({c: float(x) for c, x in zip(self.coords, q)})
        return out

    def joint_vars(self, item):
        return [q for q in self.coords if q in item.factor.free_symbols] if isinstance(item, Singularity) \
            else [q for q in self.coords if q in item.variables]

    # -- numbers ----------------------------------------------------------------
    def ratio(self, Q):
        """σ_min/σ_max of the task rows at configurations ``Q`` (..., n)."""
        s = np.linalg.svd(self.task_matrix(np.asarray(Q, dtype=float)), compute_uv=False)
        return s[..., -1] / s[..., 0]

    def _fgrad(self, cond, Q):
        """``[f, ∂f/∂q_1, …]`` at ``Q`` (..., n), shape (..., n + 1)."""
        Q = np.asarray(Q, dtype=float)
        return np.asarray(self._fg[cond](Q)).reshape(Q.shape[:-1] + (self.n + 1,))

    def factor(self, cond, Q):
        return self._fgrad(cond, Q)[..., 0]

    def distance(self, item, Q):
        """First-order joint-space distance ``|f|/|∇f|`` to the item (max over a family's conditions)."""
        out = None
        for c in item.conditions:
            v = self._fgrad(c, Q)
            d = np.abs(v[..., 0]) / np.maximum(np.linalg.norm(v[..., 1:], axis=-1), 1e-300)
            out = d if out is None else np.maximum(out, d)
        return out

    def distance_to_set(self, Q):
        ds = [self.distance(it, Q) for it in self.joint_items]
        return np.min(ds, axis=0)

    @property
    def joint_items(self):
        return [it for it in self.sset if self.joint_vars(it)]

    def describe(self, q):
        return "{" + ", ".join(f"{c}: {x:.12g}" for c, x in zip(self.coords, q)) + "}"


@lru_cache(maxsize=None)
def _case(name) -> _Case:
    return _Case(name)


def _roots(case, cond, q, i):
    """Roots of ``cond.factor`` in joint ``i`` (the others as in ``q``): grid sign changes + brentq."""
    lo, hi = R_GRID if case.kinds[i] == "R" else P_RANGE
    grid = np.linspace(lo, hi, GRID)
    Q = np.repeat(q[None, :], GRID, axis=0)
    Q[:, i] = grid
    f = case.factor(cond, Q)
    roots = list(grid[f == 0.0])

    def h(x):
        qq = q.copy()
        qq[i] = x
        return float(case.factor(cond, qq))

    for a, b, fa, fb in zip(grid[:-1], grid[1:], f[:-1], f[1:]):
        if fa * fb < 0:
            roots.append(brentq(h, a, b, xtol=1e-15, rtol=1e-15))
    return roots


def _unique(xs, tol=1e-9):
    out = []
    for x in sorted(xs):
        if not out or abs(x - out[-1]) > tol:
            out.append(x)
    if len(out) > 1 and abs(out[0] + math.pi) < tol and abs(out[-1] - math.pi) < tol:
        out = out[1:]
    return out


# ---------------------------------------------------------------------------
# 1. On a condition the rank drops
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("name", slow_when(CASE_NAMES, NUMERIC_SLOW_ARMS))
def test_rank_drops_on_each_condition(name, rng):
    """Each reported condition is singular: solved numerically, σ_min/σ_max < 1e-8 there."""
    case = _case(name)
    items = case.joint_items
    assert items, f"{name}: no singular condition in a joint variable: {case.sset!r}"
    for it in items:
        if isinstance(it, SingularFamily):
            continue
        jvars = case.joint_vars(it)
        checked = 0
        for k in range(N_ON):
            q = case.sample(rng, 1)[0]
            i = case.coords.index(jvars[k % len(jvars)])
            for root in _roots(case, it, q, i):
                qq = q.copy()
                qq[i] = root
                r = case.ratio(qq)
                assert r < RANK_DROP, (f"{name}: {it} holds at {case.describe(qq)} "
                                       f"(factor {case.factor(it, qq):.2e}) but σ_min/σ_max = {r:.3e}")
                checked += 1
        assert checked, f"{name}: {it}: no root found in {N_ON} samples; the factor may never vanish"
        if len(it.variables) == 1:
            # one joint, no parameter: the roots do not depend on the other joints and are the listed values
            assert isinstance(it.values, sp.FiniteSet), f"{name}: {it}: values {it.values!r}"
            i = case.coords.index(jvars[0])
            found = _roots(case, it, case.sample(rng, 1)[0], i)
            listed = [float(v) for v in it.values]
            if case.kinds[i] == "R":
                found, listed = [_wrap(x) for x in found], [_wrap(x) for x in listed]
            found, listed = _unique(found), _unique(listed)
            assert len(found) == len(listed) and np.allclose(found, listed, atol=1e-9), \
                f"{name}: {it}: roots {found} in joint {jvars[0]} but listed values {listed}"


@pytest.mark.parametrize("name", slow_when(CASE_NAMES, NUMERIC_SLOW_ARMS))
def test_rank_drops_on_each_family(name, rng):
    """Each family is singular at every combination of its conditions' values, other joints random.

    Single conditions with listed values are checked the same way (they are
    families of one condition).
    """
    case = _case(name)
    checked = 0
    for it in case.joint_items:
        conds = it.conditions
        if isinstance(it, Singularity) and not isinstance(it.values, sp.FiniteSet):
            continue
        for c in conds:
            assert len(case.joint_vars(c)) == 1 and isinstance(c.values, sp.FiniteSet) and len(c.values), \
                f"{name}: condition {c} of {it} is not one joint variable with finitely many values"
        idx = [case.coords.index(case.joint_vars(c)[0]) for c in conds]
        for combo in itertools.product(*[sorted(c.values, key=sp.default_sort_key) for c in conds]):
            Q = case.sample(rng, N_FAMILY)
            for i, v in zip(idx, combo):
                Q[:, i] = float(v)
            r = case.ratio(Q)
            worst = int(np.argmax(r))
            assert r[worst] < RANK_DROP, (f"{name}: {it} at {case.describe(Q[worst])}: "
                                          f"σ_min/σ_max = {r[worst]:.3e}")
            checked += 1
    assert checked >= max(1, len(case.sset.families)), f"{name}: no family or listed value to check"


@pytest.mark.parametrize("name", slow_when(CASE_NAMES, NUMERIC_SLOW_ARMS))
def test_items_hold_at_their_listed_values(name, rng):
    """``holds``/``contains`` accept a condition's listed values as floats (``θ = math.pi``)."""
    case = _case(name)
    failures, checked = [], 0
    for it in case.joint_items:
        conds = it.conditions
        if not all(len(case.joint_vars(c)) == 1 and isinstance(c.values, sp.FiniteSet) for c in conds):
            continue
        idx = [case.coords.index(case.joint_vars(c)[0]) for c in conds]
        for combo in itertools.product(*[sorted(c.values, key=sp.default_sort_key) for c in conds]):
            q = case.sample(rng, 1)[0]
            for i, v in zip(idx, combo):
                q[i] = float(v)
            vals = case.values(q)
            checked += 1
            if not (it.holds(vals) and case.sset.contains(vals)):
                failures.append(f"{it} at {dict(zip([case.coords[i] for i in idx], combo))}")
    if checked == 0:
        pytest.skip(f"{name}: no condition with listed values")
    assert not failures, f"{name}: holds()/contains() is False at listed values: " + "; ".join(failures)


# ---------------------------------------------------------------------------
# 2. Off the conditions the rank is full
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("name", slow_when(CASE_NAMES, NUMERIC_SLOW_ARMS))
def test_full_rank_off_the_conditions(name, rng):
    """Where no reported item holds, the task rows have full rank (σ_min/σ_max > 1e-10)."""
    case = _case(name)
    s = case.sset
    # parameter-only conditions (a_2 = 0) and dropped factors: false / non-zero at the published values
    for it in s:
        if not case.joint_vars(it):
            for c in it.conditions:
                val = float(c.factor.subs(case.params))
                assert not c.holds(case.params) and abs(val) > 1e-9, \
                    f"{name}: parameter condition {c} holds at the published values {case.params}"
    Q = case.sample(rng, N_OFF)
    for d in s.dropped:
        f = symkin.lambdify([case.coords], d, params=case.chain.parameters)
        v = np.abs(np.broadcast_to(f(Q), Q.shape[:-1]))
        assert v.min() > 1e-9, f"{name}: dropped factor {d} vanishes at {case.describe(Q[int(np.argmin(v))])}"
    near = case.distance_to_set(Q)
    keep = np.array([near[k] > AWAY and not s.contains(case.values(q)) for k, q in enumerate(Q)])
    assert keep.sum() >= 0.9 * N_OFF, f"{name}: only {keep.sum()} of {N_OFF} samples are off the conditions"
    r = case.ratio(Q[keep])
    worst = int(np.argmin(r))
    assert r[worst] > FULL_RANK, (f"{name}: rank drops off every reported condition at "
                                  f"{case.describe(Q[keep][worst])}: σ_min/σ_max = {r[worst]:.3e}")


@pytest.mark.parametrize("name", slow_when(CASE_NAMES, NUMERIC_SLOW_ARMS))
def test_determinant_matches_task_rows(name, rng):
    """|det| of the numeric task rows equals the reported determinant; minors obey Cauchy–Binet."""
    case = _case(name)
    s = case.sset
    Q = case.sample(rng, N_DET)
    A = case.task_matrix(Q)
    if s.exact:
        assert s.method == "det" and case.m == case.n, f"{name}: {s.method} on {case.m}x{case.n} rows"
        f = symkin.lambdify([case.coords], s.determinant, params=case.chain.parameters)
        got = np.abs(np.broadcast_to(f(Q), Q.shape[:-1]))
        want = np.abs(np.linalg.det(A))
        scale = np.prod(np.linalg.norm(A, axis=-1), axis=-1)   # Hadamard bound
        assert np.allclose(got, want, rtol=1e-9, atol=1e-12 * scale.max()), \
            f"{name}: |{s.determinant}| != |det J| of rows {s.task}: {got[:3]} vs {want[:3]}"
    else:
        assert s.method == "minors" and case.m < case.n
        assert len(s.minors) == math.comb(case.n, case.m)
        for q, a in zip(Q, A):
            sv = np.linalg.svd(a, compute_uv=False)
            cb = math.sqrt(sum(m * m for m in s.minor_values(case.values(q))))
            assert cb == pytest.approx(np.prod(sv), rel=1e-9, abs=1e-12 * sv[0] ** case.m), \
                f"{name}: sqrt(Σ minor²) = {cb} but Π σ_i = {np.prod(sv)} at {case.describe(q)}"


# ---------------------------------------------------------------------------
# 3. No missed drops
# ---------------------------------------------------------------------------

@lru_cache(maxsize=None)
def _search(name):
    """Local minima ``(q, σ_min/σ_max)`` of the ratio from N_STARTS seeded random starts."""
    case = _case(name)
    rng = np.random.default_rng(20261215)
    bounds = [(-np.inf, np.inf) if k == "R" else P_BOUNDS for k in case.kinds]

    def g(q):
        return float(case.ratio(q)) ** 2

    out = []
    for q0 in case.sample(rng, N_STARTS):
        res = minimize(g, q0, method="Nelder-Mead", bounds=bounds,
                       options=dict(xatol=1e-12, fatol=1e-32, maxfev=1500 * case.n, adaptive=True))
        out.append((res.x, float(case.ratio(res.x))))
    return out


@pytest.mark.slow  # a dense sweep of configurations for rank drops the singular sets miss
@pytest.mark.parametrize("name", CASE_NAMES)
def test_no_missed_rank_drops(name):
    """Every numerically found rank drop lies on the reported set (exact) or zeroes all minors (redundant)."""
    case = _case(name)
    s = case.sset
    assert len(s) > 0, f"{name}: empty singular set"
    drops = [(q, r) for q, r in _search(name) if r < SEARCH_DROP]
    assert len(drops) >= N_STARTS // 2, f"{name}: the search found only {len(drops)} rank drops"
    for q, r in drops:
        if s.exact:
            d = float(case.distance_to_set(q))
            vals = {str(it): f"{float(case.distance(it, q)):.1e}" for it in case.joint_items}
            assert d < NEAR, (f"{name}: missed singularity: σ_min/σ_max = {r:.2e} at {case.describe(q)}, "
                              f"distance to the reported conditions {vals}")
        else:
            sv = np.linalg.svd(case.task_matrix(q), compute_uv=False)
            cb = math.sqrt(sum(m * m for m in s.minor_values(case.values(q)))) / sv[0] ** case.m
            assert cb < MINOR_DROP, (f"{name}: σ_min/σ_max = {r:.2e} at {case.describe(q)} but "
                                     f"sqrt(Σ minor²)/σ_max^{case.m} = {cb:.2e}")


# ---------------------------------------------------------------------------
# 4. Textbook sets and rows
# ---------------------------------------------------------------------------

def test_planar_2r_textbook():
    """Planar 2R: rows v_x, v_y; ``det J = l_1 l_2 s_2``, singular where ``s_2 = 0`` only."""
    ch = robots.planar_2r()
    _, t2 = ch.coordinates
    s = ch.singularities()
    assert s.task == ("v_x", "v_y") and s.method == "det" and s.exact
    assert {it.factor for it in s} == {sp.sin(t2)}
    assert ch.jacobian().rows_of(s.task) == ch.jacobian().matrix[:2, :]


def test_planar_3r_textbook():
    """Planar 3R (the lecture's example): rows v_x, v_y, ω_z; singular where ``s_2 = 0``."""
    ch = robots.planar_3r()
    _, t2, _ = ch.coordinates
    s = ch.singularities()
    assert s.task == ("v_x", "v_y", "omega_z") and s.method == "det" and s.exact
    assert {it.factor for it in s} == {sp.sin(t2)}


def test_rrp_textbook():
    """RRP arm: position rows; ``det = -d_3² s_2``, singular where ``d_3 = 0`` or ``s_2 = 0``."""
    ch = rrp_arm()
    _, t2, d3 = ch.coordinates
    s = ch.singularities()
    assert s.task == ("v_x", "v_y", "v_z") and s.method == "det" and s.exact
    assert {it.factor for it in s} == {d3, sp.sin(t2)}


def test_planar_2r_real_lengths_drop_only_never_zero_factors(rng):
    """Real (not positive) lengths: ``l_2² s_2² + 1`` is never a condition, dropped iff in the determinant."""
    t1, t2 = symkin.coordinates("theta_1 theta_2")
    l1, l2 = sp.symbols("l_1 l_2", real=True)
    ch = SerialChain.from_dh([{"theta": t1}, {"a": l1, "theta": t2}, {"a": l2}], name="2r-real",
                             parameters={l1: 1, l2: sp.Rational(1, 2)})
    never = l2**2 * sp.sin(t2)**2 + 1
    params = {l1: 1.0, l2: 0.5}
    for task, expect_in_det in ((None, False), ("planar", True)):
        s = ch.singularities(task=task)
        in_det = never in {f for f, _ in sp.factor_list(s.determinant)[1]}
        assert in_det == expect_in_det, f"task {s.task}: determinant {s.determinant}"
        factors = {it.factor for it in s}
        assert never not in factors, f"task {s.task}: {never} reported as a condition"
        assert (never in s.dropped) == in_det, f"task {s.task}: dropped {s.dropped}, determinant {s.determinant}"
        assert all(symkin.never_zero(d) for d in s.dropped)
        for it in s:                      # l_1 = 0, l_2 = 0: false at the given lengths
            if not (it.factor.free_symbols & {t1, t2}):
                assert not it.holds(params), f"{it} holds at {params}"
        if task is None:
            assert s.task == ("v_x", "v_y") and sp.sin(t2) in factors
        else:
            # the planar rows of a 2R never lose rank (l_1 ≠ 0), not even at s_2 = 0
            assert s.method == "gram" and factors == {l1}
            f = symkin.lambdify([ch.coordinates], ch.jacobian().rows_of(s.task), params=ch.parameters)
            Q = np.column_stack([rng.uniform(-np.pi, np.pi, 64), np.r_[0.0, np.pi, rng.uniform(-np.pi, np.pi, 62)]])
            sv = np.linalg.svd(f(Q), compute_uv=False)
            assert (sv[:, -1] / sv[:, 0]).min() > 1e-3


def test_planar_3r_two_rows_redundant():
    """Planar 3R, rows v_x, v_y (2 × 3, redundant): non-empty, and its items hold at q = 0 (rank 1)."""
    ch = robots.planar_3r()
    s = ch.singularities(rows=[0, 1])
    assert s.task == ("v_x", "v_y") and s.method == "minors" and not s.exact
    assert len(s) > 0
    zero = {**{q: 0.0 for q in ch.coordinates}, **{k: float(v) for k, v in ch.parameters.items()}}
    assert all(it.holds(zero) for it in s), [str(it) for it in s if not it.holds(zero)]
    assert s.contains(zero)
    assert all(abs(m) < 1e-15 for m in s.minor_values(zero))
    f = symkin.lambdify([ch.coordinates], ch.jacobian().rows_of(s.task), params=ch.parameters)
    assert np.linalg.matrix_rank(f(np.zeros(3)), tol=1e-12) == 1
