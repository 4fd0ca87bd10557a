"""Tier 3: symkin's singular sets against the rank of Pinocchio's Jacobian.

The lecture's *singularities in the velocity domain* (Ghosal, lecture 19,
outline): the configurations where the task rows of the manipulator
Jacobian lose rank (``det J = 0`` for a square task). ``chain.singularities()``
derives them symbolically; here they are checked against an independent
peer, Pinocchio's ``computeFrameJacobian(..., LOCAL_WORLD_ALIGNED)`` of the
last frame {N} (rows ``[v; ω]`` of the origin of {N} in base axes, the same
rows as symkin's ``v_x … omega_z``), on a model built from the same DH
numbers by ``_pinocchio_models.build_model`` (see that module). Joint
variables map one to one, as in ``test_jacobian_pinocchio``: the DH
offsets live in the Pinocchio placements, so Pinocchio's ``q`` is symkin's
coordinate vector.

For every robot of :data:`symkin.robots.CATALOGUE` (all of them are DH
chains that ``build_model`` supports: planar 2R/3R, SCARA, Stanford, PUMA
560, UR5, spherical wrist, cylindrical, Panda), published parameter values,
seeded generator, only the rows named in ``s.task``:

1. **on each reported item Pinocchio's rank drops** (σ_min/σ_max < 1e-8):
   a one-joint factor at each listed value (other joints random); a factor
   in several joints solved numerically for one of them (grid sign changes
   + ``brentq``, the others random); a :class:`~symkin.SingularFamily` at
   every combination of its conditions' listed values; a parameter-only
   factor (UR5 ``a_2 = 0``) on a second Pinocchio model built with that
   parameter solved from the factor. symkin's ``holds`` must accept every
   such configuration.
2. **off the reported items Pinocchio's rank is full** (σ_min/σ_max > 1e-9)
   at ≥ 100 random configurations where no item holds, skipping those within
   ``AWAY`` (first-order joint distance ``|f|/|∇f|``) of a condition.
3. **the determinant is Pinocchio's**: for a square task, ``|s.determinant|``
   (lambdified) equals ``|det|`` of Pinocchio's task rows to 1e-9 relative;
   for the redundant Panda, ``sqrt(Σ minor²)`` of ``s.minors`` equals the
   product of the singular values of Pinocchio's rows (Cauchy–Binet), same
   tolerance.

Each robot's singular set (the Panda's takes tens of seconds), Pinocchio
model and lambdified functions are built once per module (:func:`_case`).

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
from scipy.optimize import brentq

import symkin
from symkin import SingularFamily, robots
from symkin.kinematics.tasks import ROW_NAMES

import pinocchio as pin  # test extra: a hard requirement, never skipped
from support.pinocchio_models import build_model

pytestmark = [pytest.mark.peer, pytest.mark.slow]  # every peer test is slow

ROBOTS = sorted(robots.CLOSED_FORM)  # the long chains have too many minors (MAX_MINORS)
REQUIRED = {"puma560", "ur5", "stanford", "planar-2r", "planar-3r", "panda"}

#: On an item: Pinocchio's task rows count as rank-deficient below this σ_min/σ_max.
RANK_DROP = 1e-8
#: Off the items: Pinocchio's task rows must have σ_min/σ_max above this.
FULL_RANK = 1e-9
#: Off-item samples closer than this (|f|/|∇f|, rad or m) to a condition are skipped.
AWAY = 1e-3
#: Relative agreement of symkin's |det| (or sqrt(Σ minor²)) with Pinocchio's.
DET_RTOL = 1e-9

N_ON = 8         # random samples of the other joints per listed value / solved condition
N_FAMILY = 4     # random samples per value combination of a family
N_PARAM = 8      # random configurations on a parameter-only condition
N_OFF = 128      # random configurations for the off-item and determinant checks
MIN_OFF = 100    # at least this many of them must be off the items
GRID = 721       # grid points for the sign changes of a factor in one joint
R_RANGE = (-math.pi, math.pi)
R_GRID = (-math.pi - 0.01, math.pi + 0.01)   # roots at ±π change sign inside
P_RANGE = (-1.0, 1.0)                        # prismatic samples (m), as test_jacobian_pinocchio
P_GRID = (-2.0, 2.0)


class _Case:
    """One robot: symkin's singular set and functions, and its Pinocchio model (published values)."""

    def __init__(self, name):
        chain = robots.get(name)
        self.name, self.chain = name, chain
        self.sset = chain.singularities()
        self.coords = tuple(chain.coordinates)
        self.n = len(self.coords)
        self.kinds = tuple(chain.kinds[chain.joint_frame(q) - 1] for q in self.coords)
        self.params = {s: float(v) for s, v in chain.parameters.items()}
        self.rows = [ROW_NAMES.index(r) for r in self.sset.task]
        self.m = len(self.rows)
        self.model, self.data, self.tip = self._model(chain.subs())
        self._fg = {}   # Singularity -> lambdified [f, ∂f/∂q_1, …]
        for it in self.joint_items:
            for c in it.conditions:
                if c not in self._fg and self.joint_vars(c):
                    grad = [sp.diff(c.factor, q) for q in self.coords]
                    self._fg[c] = symkin.lambdify([self.coords], sp.Matrix([c.factor, *grad]),
                                                  params=chain.parameters)
        s = self.sset
        self.det = self.minors = None
        if s.exact and self.m == self.n:
            self.det = symkin.lambdify([self.coords], sp.Matrix([s.determinant]), params=chain.parameters)
        elif s.minors is not None:
            self.minors = symkin.lambdify([self.coords], sp.Matrix(list(s.minors)), params=chain.parameters)

    @staticmethod
    def _model(numeric_chain):
        model, fids = build_model(numeric_chain)
        return model, model.createData(), fids[numeric_chain.n_frames - 1]

    # -- items ------------------------------------------------------------------
    def joint_vars(self, item):
        return [q for q in self.coords if q in item.variables]

    @property
    def joint_items(self):
        return [it for it in self.sset if self.joint_vars(it)]

    @property
    def param_items(self):
        return [it for it in self.sset if not self.joint_vars(it)]

    # -- configurations -----------------------------------------------------------
    def sample(self, rng, k):
        cols = [rng.uniform(*(R_RANGE if kind == "R" else P_RANGE), k) for kind in self.kinds]
        return np.stack(cols, axis=-1)

    def values(self, q, params=None):
        out = dict(self.params if params is None else params)
        out.update({c: float(x) for c, x in zip(self.coords, q)})
        return out

    def describe(self, q):
        return "{" + ", ".join(f"{c}: {x:.15g}" for c, x in zip(self.coords, q)) + "}"

    # -- Pinocchio ------------------------------------------------------------------
    def task(self, q, model=None):
        """Pinocchio's task rows at ``q``: LOCAL_WORLD_ALIGNED Jacobian of frame N, rows ``s.task``."""
        model, data, tip = (self.model, self.data, self.tip) if model is None else model
        J = pin.computeFrameJacobian(model, data, np.asarray(q, dtype=float), tip, pin.LOCAL_WORLD_ALIGNED)
        return J[self.rows, :]

    def ratio(self, q, model=None):
        s = np.linalg.svd(self.task(q, model), compute_uv=False)
        return s[-1] / s[0]

    # -- symkin's conditions -----------------------------------------------------------
    def fgrad(self, cond, Q):
        Q = np.asarray(Q, dtype=float)
        return np.asarray(self._fg[cond](Q)).reshape(Q.shape[:-1] + (self.n + 1,))

    def distance(self, item, Q):
        """First-order joint distance ``|f|/|∇f|`` to an item (max over a family's conditions)."""
        out = None
        for c in item.conditions:
            v = self.fgrad(c, Q)
            d = np.abs(v[..., 0]) / np.maximum(np.linalg.norm(v[..., 1:], axis=-1), 1e-300)
            out = d if out is None else np.maximum(out, d)
        return out

    def roots(self, cond, q, i):
        """Roots of ``cond.factor`` in joint ``i`` (others as in ``q``): grid sign changes + brentq."""
        grid = np.linspace(*(R_GRID if self.kinds[i] == "R" else P_GRID), GRID)
        Q = np.repeat(q[None, :], GRID, axis=0)
        Q[:, i] = grid
        f = self.fgrad(cond, Q)[:, 0]
        out = list(grid[f == 0.0])

        def h(x):
            qq = q.copy()
            qq[i] = x
            return float(self.fgrad(cond, qq)[0])

        for a, b, fa, fb in zip(grid[:-1], grid[1:], f[:-1], f[1:]):
            if fa * fb < 0:
                out.append(brentq(h, a, b, xtol=1e-15, rtol=4 * np.finfo(float).eps))
        return out


@lru_cache(maxsize=None)
def _case(name) -> _Case:
    return _Case(name)


def _listed(c):
    """A one-joint condition's listed values as floats (``FiniteSet`` required)."""
    assert len(c.variables) == 1 and isinstance(c.values, sp.FiniteSet) and len(c.values), \
        f"condition {c} has no finite list of values: {c.values!r}"
    return [float(v) for v in sorted(c.values, key=sp.default_sort_key)]


def test_required_robots_are_in_the_catalogue():
    assert REQUIRED <= set(ROBOTS), REQUIRED - set(ROBOTS)


# ---------------------------------------------------------------------------
# 1. On a reported item Pinocchio's rank drops
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("name", ROBOTS)
def test_pinocchio_rank_drops_on_each_item(name, rng):
    """On every reported condition and family, Pinocchio's task rows have σ_min/σ_max < 1e-8.

    Parameter-only conditions are checked on a model where they hold
    (:func:`_check_parameter_condition`).

    Can fail: a spurious factor (a condition that is not singular), a wrong
    listed value (``θ = π/2`` instead of ``0``), or a family whose
    conjunction leaves full rank gives an O(1) ratio on Pinocchio's side.
    """
    case = _case(name)
    assert case.joint_items, f"{name}: no singular condition in a joint variable: {case.sset!r}"
    for it in case.joint_items:
        conds = it.conditions
        listed = all(len(c.variables) == 1 and isinstance(c.values, sp.FiniteSet) for c in conds)
        checked = 0
        if isinstance(it, SingularFamily) or listed:
            # listed values (a family: every combination), the other joints random
            idx = [case.coords.index(c.variables[0]) for c in conds]
            for combo in itertools.product(*[_listed(c) for c in conds]):
                for q in case.sample(rng, N_FAMILY if isinstance(it, SingularFamily) else N_ON):
                    q[idx] = combo
                    assert it.holds(case.values(q)), f"{name}: {it} does not hold at its listed values {combo}"
                    r = case.ratio(q)
                    assert r < RANK_DROP, (f"{name}: {it} holds at {case.describe(q)} but Pinocchio's "
                                           f"rows {case.sset.task} have σ_min/σ_max = {r:.3e}")
                    checked += 1
        else:
            # a factor in several symbols: solve for one of its joints, the others random
            jvars = case.joint_vars(it)
            for k in range(N_ON):
                q = case.sample(rng, 1)[0]
                i = case.coords.index(jvars[k % len(jvars)])
                for root in case.roots(it, q, i):
                    qq = q.copy()
                    qq[i] = root
                    assert it.holds(case.values(qq)), f"{name}: {it} does not hold at its root {case.describe(qq)}"
                    r = case.ratio(qq)
                    assert r < RANK_DROP, (f"{name}: {it} holds at {case.describe(qq)} (factor "
                                           f"{case.fgrad(it, qq)[0]:.2e}) but Pinocchio's rows "
                                           f"{case.sset.task} have σ_min/σ_max = {r:.3e}")
                    checked += 1
        assert checked, f"{name}: {it}: no configuration on it was found; the factor may never vanish"
    for it in case.param_items:
        _check_parameter_condition(case, it, rng)


def _check_parameter_condition(case, it, rng):
    """A parameter-only condition (UR5 ``a_2 = 0``) is singular everywhere on a model where it holds.

    The first parameter of each condition is solved from its factor (the
    others at their published values), a second Pinocchio model is built
    with that value, and its task rows must have σ_min/σ_max < 1e-8 at
    random configurations.
    """
    name = case.name
    for c in it.conditions:
        p = sorted(c.variables, key=sp.default_sort_key)[0]
        rest = {k: v for k, v in case.chain.parameters.items() if k != p}
        sols = [s for s in sp.solve(c.factor.subs(rest), p) if s.is_real]
        assert sols, f"{name}: parameter condition {c} has no real solution in {p}"
        params = {**case.chain.parameters, p: sols[0]}
        assert c.holds({k: float(v) for k, v in params.items()}), f"{name}: {c} does not hold at {params}"
        model = case._model(case.chain.subs(params))
        for q in case.sample(rng, N_PARAM):
            r = case.ratio(q, model)
            assert r < RANK_DROP, (f"{name}: {c} holds ({p} = {sols[0]}) but Pinocchio's rows "
                                   f"{case.sset.task} at {case.describe(q)} have σ_min/σ_max = {r:.3e}")


# ---------------------------------------------------------------------------
# 2. Off the reported items Pinocchio's rank is full, and 3. the determinants agree
# ---------------------------------------------------------------------------

def _off_samples(case, rng):
    """``N_OFF`` random configurations with those on or near a reported item removed."""
    Q = case.sample(rng, N_OFF)
    keep = np.ones(len(Q), dtype=bool)
    for it in case.joint_items:
        keep &= case.distance(it, Q) > AWAY
    keep &= np.array([not case.sset.contains(case.values(q)) for q in Q])
    assert keep.sum() >= MIN_OFF, f"{case.name}: only {keep.sum()} of {N_OFF} samples are off the items"
    return Q[keep]


@pytest.mark.parametrize("name", ROBOTS)
def test_pinocchio_full_rank_off_the_items(name, rng):
    """Where no reported item holds, Pinocchio's task rows have σ_min/σ_max > 1e-9.

    Can fail: a missed factor (an elbow or wrist condition left out of the
    set) or task rows that cannot have full rank (a wrong ``s.task``) show
    as a rank drop at a configuration symkin calls regular.
    """
    case = _case(name)
    for q in _off_samples(case, rng):
        r = case.ratio(q)
        assert r > FULL_RANK, (f"{name}: no reported item holds at {case.describe(q)} but Pinocchio's rows "
                               f"{case.sset.task} have σ_min/σ_max = {r:.3e}")


@pytest.mark.parametrize("name", ROBOTS)
def test_determinant_matches_pinocchio(name, rng):
    """``|s.determinant|`` equals ``|det|`` of Pinocchio's task rows (square tasks), 1e-9 relative.

    The redundant Panda: ``sqrt(Σ minor²) = Π σ_i`` of Pinocchio's rows
    (Cauchy–Binet), same tolerance. Can fail: a wrong factor, power or
    constant in the factored determinant, or a determinant of other rows
    or of another point, changes the value by O(1) relative.
    """
    case = _case(name)
    s = case.sset
    Q = _off_samples(case, rng)
    A = np.array([case.task(q) for q in Q])
    if case.det is not None:
        got = np.abs(np.asarray(case.det(Q)).reshape(len(Q)))
        want = np.abs(np.linalg.det(A))
    else:
        assert s.minors is not None and case.m < case.n, f"{name}: {s.method} on {case.m}x{case.n} rows"
        assert len(s.minors) == math.comb(case.n, case.m)
        got = np.sqrt((np.asarray(case.minors(Q)).reshape(len(Q), -1) ** 2).sum(axis=-1))
        want = np.prod(np.linalg.svd(A, compute_uv=False), axis=-1)
    rel = np.abs(got - want) / want
    k = int(np.argmax(rel))
    assert rel[k] <= DET_RTOL, (f"{name}: symkin {got[k]!r} vs Pinocchio {want[k]!r} (relative {rel[k]:.2e}) "
                                f"at {case.describe(Q[k])}; determinant of rows {s.task}")
