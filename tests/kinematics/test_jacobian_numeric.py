"""Tier 2: Jacobians, statics and force-domain singularities against finite differences.

For each robot in :data:`symkin.robots.CATALOGUE`, with the published
parameter values substituted (``chain.subs()``), at ``N_SAMPLES`` seeded
random configurations ``q``, rates ``q̇`` and wrenches ``F = [f; n]``:

* (a) ``{}^0J q̇`` equals central finite differences of the numeric FK of the
  last frame N along ``q(t) = q + t q̇`` (``V`` from the origin ``{}^0O_N``,
  ``ω = vee(Ṙ Rᵀ)``); ``{}^NJ q̇`` and ``{}^jJ q̇`` (one intermediate frame j)
  equal the same twist described in {N} and {j} (``{}^0_kRᵀ`` times it);
* (b) ``J(point=p) q̇`` equals the FD velocity of the point ``p`` fixed in {N};
* (c) statics by virtual work: ``joint_forces(f, n, frame=0, method=m)``,
  for both methods, equals ``τ_i = f·∂p/∂q_i + n·vee(∂R/∂q_i Rᵀ)`` (FD along
  each joint in turn), and for the same wrench described in {N} both
  methods agree with each other and with the virtual work;
* (d) force-domain singularities of the PUMA 560 (θ5 = 0, π) and the planar
  3R (θ2 = 0, π; rows vx, vy, ωz): ``null_wrench`` is one-dimensional,
  ``Jᵀ F = 0`` for it (also through ``joint_forces``), manipulability
  vanishes; at regular configurations ``null_wrench`` is empty and the
  manipulability equals the closed-form ``|det J|``;
* sanity checks: the comparisons above reject a wrong rate, a wrong frame
  of description, the origin in place of the point and a wrench in the
  wrong frame.

Everything symbolic is built and lambdified once per robot (cached), then
evaluated in a loop over samples. The tolerances come from ``conftest``.
"""

from functools import lru_cache

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import robots
from support import EXACT_TOL, FD_STEP, FD_TOL
from support import NUMERIC_SLOW_ARMS, slow_when

pytestmark = pytest.mark.numeric

ROBOTS = sorted(robots.CLOSED_FORM)  # closed forms; the long chains: test_program.py
N_SAMPLES = 200
#: A point fixed in the last frame, in its coordinates (m).
POINT = (0.1, -0.2, 0.3)


def _vee(W):
    """``(W[2,1], W[0,2], W[1,0])`` of a (…, 3, 3) array."""
    return np.stack([W[..., 2, 1], W[..., 0, 2], W[..., 1, 0]], axis=-1)


class _Numeric:
    """Lambdified FK, Jacobians and joint torques of one robot (published parameters)."""

    def __init__(self, name):
        chain = robots.get(name).subs()
        self.chain = chain
        self.N = N = chain.n_frames
        self.mid = N // 2                      # an intermediate frame, 0 < mid < N
        assert 0 < self.mid < N
        self.kinds = [k for k in chain.kinds if k != "fixed"]
        q = list(chain.coordinates)
        f = list(sp.symbols("f_x f_y f_z", real=True))
        n = list(sp.symbols("n_x n_y n_z", real=True))
        T = sp.Matrix.vstack(chain.transform(self.mid), chain.transform(N))
        J = {
            "base": chain.jacobian(frame=0).matrix,
            "last": chain.jacobian(frame=N).matrix,
            "mid": chain.jacobian(frame=self.mid).matrix,
            "point": chain.jacobian(frame=0, point=POINT).matrix,
        }
        tau = {
            (m, j): chain.joint_forces(f, n, frame=j, method=m).as_mutable()
            for m in ("jacobian", "propagation") for j in (0, N)
        }
        # chain.subs() must leave nothing but joint variables (and the wrench)
        for M in (T, *J.values()):
            assert M.free_symbols <= set(q), M.free_symbols - set(q)
            assert M.shape[-1] in (4, chain.dof)
        for M in tau.values():
            assert M.shape == (chain.dof, 1)
            assert M.free_symbols <= set(q + f + n), M.free_symbols - set(q + f + n)
        self._T = sp.lambdify(q, T, "numpy", cse=True)
        self._J = {k: sp.lambdify(q, M, "numpy", cse=True) for k, M in J.items()}
        self._tau = {k: sp.lambdify(q + f + n, M, "numpy", cse=True) for k, M in tau.items()}

    def fk(self, q):
        """``({}^0_{mid}T, {}^0_NT)``, shape (2, 4, 4)."""
        return np.asarray(self._T(*q), dtype=float).reshape(2, 4, 4)

    def J(self, which, q):
        """A numeric 6 × n Jacobian: ``which`` in base, last, mid, point."""
        return np.asarray(self._J[which](*q), dtype=float).reshape(6, len(self.kinds))

    def tau(self, method, frame, q, f, n):
        """``joint_forces(f, n, frame, method)`` at q, shape (n,)."""
        return np.asarray(self._tau[(method, frame)](*q, *f, *n), dtype=float).reshape(-1)

    def samples(self, rng, n=N_SAMPLES):
        """Random ``(q, q̇)`` pairs: angles in (-π, π), displacements in (-1, 1) m."""
        half = np.array([np.pi if k == "R" else 1.0 for k in self.kinds])
        q = rng.uniform(-1, 1, size=(n, len(self.kinds))) * half
        qd = rng.normal(size=(n, len(self.kinds)))
        return q, qd


@lru_cache(maxsize=None)
def _numeric(name):
    return _Numeric(name)


def _fd_twists(num, q, qd):
    """Central differences of the FK along q + t q̇.

    Returns the base-frame twists ``[V, ω]`` of frames mid and N (2, 6), the
    base-frame velocity of the point ``POINT`` fixed in {N} (3,), the
    rotations ``{}^0_{mid}R, {}^0_NR`` (2, 3, 3) and the skew-symmetry
    residual of ``Ṙ Rᵀ`` (zero for a true rotation path, so a non-orthogonal
    FK would not slip through ``vee``).
    """
    Tp, Tm, T = num.fk(q + FD_STEP * qd), num.fk(q - FD_STEP * qd), num.fk(q)
    Td = (Tp - Tm) / (2 * FD_STEP)
    R = T[:, :3, :3]
    W = Td[:, :3, :3] @ np.swapaxes(R, 1, 2)          # Ṙ Rᵀ, frame by frame
    twist = np.hstack([Td[:, :3, 3], _vee(W)])
    p = np.asarray(POINT)
    v_point = Td[1, :3, :3] @ p + Td[1, :3, 3]        # d/dt ({}^0_NR p + {}^0O_N)
    skew = np.abs(W + np.swapaxes(W, 1, 2)).max()
    return twist, v_point, R, skew


def _fd_virtual_work(num, q, f, n):
    """``τ_i = f·∂p/∂q_i + n·vee(∂R/∂q_i Rᵀ)`` for the last frame, by central FD in each q_i."""
    R = num.fk(q)[1, :3, :3]
    tau = np.empty(len(q))
    for i in range(len(q)):
        e = np.zeros(len(q))
        e[i] = FD_STEP
        dT = (num.fk(q + e)[1] - num.fk(q - e)[1]) / (2 * FD_STEP)
        tau[i] = f @ dT[:3, 3] + n @ _vee(dT[:3, :3] @ R.T)
    return tau


def _worst(sym, fd):
    """(index, symkin value, FD value) of the largest |sym - fd|."""
    err = np.abs(sym - fd)
    k = int(err.argmax())
    return k, sym.flat[k], fd.flat[k]


# ---------------------------------------------------------------------------
# (a) J q̇ in the base, the last and an intermediate frame; (b) a point
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("frame", ["base", "last", "mid"])
@pytest.mark.parametrize("name", slow_when(ROBOTS, NUMERIC_SLOW_ARMS))
def test_jacobian_times_rates_matches_finite_differences(name, frame, rng):
    """``{}^kJ q̇ = diag({}^0_kRᵀ, {}^0_kRᵀ) [V_N; ω_N]`` with the twist from FD, k = 0, N, mid.

    Can fail: a wrong axis, sign or cross-product order in a column, a
    column in the wrong place, or J described in the wrong frame (a
    missing or transposed ``{}^j_NR``) changes ``J q̇`` by O(|q̇|) at
    generic configurations (see ``test_wrong_rates_frames_points_are_rejected``),
    far above FD_TOL. The skew check fails if the FK rotation is not
    orthogonal along the path.
    """
    num = _numeric(name)
    for q, qd in zip(*num.samples(rng)):
        twist, _, R, skew = _fd_twists(num, q, qd)
        assert skew < FD_TOL, f"{name}: Ṙ Rᵀ not skew (residual {skew:.2e}) at q={q!r}"
        expect = twist[1]                           # twist of {N} in base axes
        if frame != "base":
            Rk = R[0] if frame == "mid" else R[1]   # {}^0_kR
            expect = np.concatenate([Rk.T @ expect[:3], Rk.T @ expect[3:]])
        sym = num.J(frame, q) @ qd
        assert np.abs(sym - expect).max() < FD_TOL, (
            f"{name} J in {frame} frame: [V,ω] index/symkin/FD = {_worst(sym, expect)} at q={q!r}, q̇={qd!r}"
        )


@pytest.mark.parametrize("name", slow_when(ROBOTS, NUMERIC_SLOW_ARMS))
def test_point_jacobian_matches_finite_differences(name, rng):
    """``J(point=p) q̇ = [d/dt({}^0_NR p + {}^0O_N); ω_N]`` for ``p = POINT`` fixed in {N}.

    Can fail: dropping ``ω × p``, the wrong sign or order of the cross
    product, or reading ``p`` in base coordinates instead of {N}'s changes
    the linear rows by O(|ω| |p|) at generic configurations.
    """
    num = _numeric(name)
    for q, qd in zip(*num.samples(rng)):
        twist, v_point, _, _ = _fd_twists(num, q, qd)
        expect = np.concatenate([v_point, twist[1, 3:]])
        sym = num.J("point", q) @ qd
        assert np.abs(sym - expect).max() < FD_TOL, (
            f"{name} point {POINT}: [V,ω] index/symkin/FD = {_worst(sym, expect)} at q={q!r}, q̇={qd!r}"
        )


# ---------------------------------------------------------------------------
# (c) statics by virtual work
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("method", ["jacobian", "propagation"])
@pytest.mark.parametrize("name", slow_when(ROBOTS, NUMERIC_SLOW_ARMS))
def test_joint_forces_equal_virtual_work(name, method, rng):
    """For F described in {0}, ``joint_forces(f, n, frame=0, method)`` = FD virtual work.

    The same physical wrench described in {N} (``{}^0_NRᵀ f``, ``{}^0_NRᵀ n``)
    must give the same τ as well. Can fail: a transposed rotation in the
    inward recursion, a missing ``P × f`` moment term, the moment read about
    the wrong point, a sign error, or a wrench not re-described into the
    frame of J changes τ by O(|F|).
    """
    num = _numeric(name)
    qs, _ = num.samples(rng)
    for q in qs:
        f, n = rng.normal(size=3), rng.normal(size=3)
        expect = _fd_virtual_work(num, q, f, n)
        R = num.fk(q)[1, :3, :3]
        got0 = num.tau(method, 0, q, f, n)
        gotN = num.tau(method, num.N, q, R.T @ f, R.T @ n)
        assert np.abs(got0 - expect).max() < FD_TOL, (
            f"{name} {method}, F in {{0}}: joint/symkin/FD = {_worst(got0, expect)} at q={q!r}, f={f!r}, n={n!r}"
        )
        assert np.abs(gotN - expect).max() < FD_TOL, (
            f"{name} {method}, F in {{N}}: joint/symkin/FD = {_worst(gotN, expect)} at q={q!r}, f={f!r}, n={n!r}"
        )


@pytest.mark.parametrize("name", slow_when(ROBOTS, NUMERIC_SLOW_ARMS))
def test_jacobian_and_propagation_statics_agree(name, rng):
    """``Jᵀ F`` and the inward recursion give the same τ for a wrench described in {N}.

    Both are closed forms evaluated in double precision, so they agree to
    EXACT_TOL. Can fail: any frame, sign or moment-arm error in one method
    and not the other changes τ by O(|F|) at generic configurations.
    """
    num = _numeric(name)
    qs, _ = num.samples(rng)
    for q in qs:
        f, n = rng.normal(size=3), rng.normal(size=3)
        tj = num.tau("jacobian", num.N, q, f, n)
        tp = num.tau("propagation", num.N, q, f, n)
        assert np.abs(tj - tp).max() < EXACT_TOL, (
            f"{name}, F in {{N}}: joint/jacobian/propagation = {_worst(tj, tp)} at q={q!r}, f={f!r}, n={n!r}"
        )


# ---------------------------------------------------------------------------
# Sanity: the comparisons above can fail
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("name", slow_when(ROBOTS, NUMERIC_SLOW_ARMS))
def test_wrong_rates_frames_points_are_rejected(name, rng):
    """Each comparison above misses by more than its threshold when fed a wrong input.

    * a rate off by 1 (every joint in turn): the twist changes by a unit
      axis (ω for R, V for P);
    * ``{}^NJ q̇`` compared with the base-frame twist: ``{}^0_NR ≠ I`` at a
      generic configuration;
    * ``J(point=p) q̇`` compared with the velocity of the origin of {N}: the
      two differ by ``ω × {}^0_NR p``;
    * the joint torques of a wrench described in {0} computed as if it were
      described in {N} (both methods).
    """
    num = _numeric(name)
    qs, qds = num.samples(rng, n=5)
    for q, qd in zip(qs, qds):
        twist, v_point, _, _ = _fd_twists(num, q, qd)
        for k in range(len(qd)):
            wrong = qd.copy()
            wrong[k] += 1.0
            miss = np.abs(num.J("base", q) @ wrong - twist[1]).max()
            assert miss > FD_TOL, f"{name}: rate {k} error undetected (miss {miss:.2e})"
        miss = np.abs(num.J("last", q) @ qd - twist[1]).max()
        assert miss > FD_TOL, f"{name}: frame of description undetected (miss {miss:.2e})"
        miss = np.abs(num.J("point", q) @ qd - twist[1]).max()
        assert miss > FD_TOL, f"{name}: point vs origin undetected (miss {miss:.2e})"
        assert np.abs(v_point - twist[1, :3]).max() > FD_TOL
        f, n = rng.normal(size=3), rng.normal(size=3)
        expect = _fd_virtual_work(num, q, f, n)
        for method in ("jacobian", "propagation"):
            miss = np.abs(num.tau(method, num.N, q, f, n) - expect).max()
            assert miss > FD_TOL, f"{name} {method}: wrench frame error undetected (miss {miss:.2e})"


# ---------------------------------------------------------------------------
# (d) force-domain singularities
# ---------------------------------------------------------------------------

PLANAR_ROWS = [0, 1, 5]    # v_x, v_y, ω_z: the non-zero rows of a planar arm


def _puma_det(q):
    """``|det J|`` of the PUMA 560 in closed form (the factors of ``singularities()``).

    ``a_2 (a_3 s_3 + d_4 c_3)(a_2 c_2 + a_3 c_23 - d_4 s_23) s_5``; the
    determinant does not depend on the frame of description nor the point.
    """
    p = {str(k): float(v) for k, v in robots.puma560().parameters.items()}
    a2, a3, d4 = p["a_2"], p["a_3"], p["d_4"]
    _, t2, t3, _, t5, _ = q
    return abs(a2 * (a3 * np.sin(t3) + d4 * np.cos(t3))
               * (a2 * np.cos(t2) + a3 * np.cos(t2 + t3) - d4 * np.sin(t2 + t3)) * np.sin(t5))


def _planar3r_det(q):
    """``|det J|`` of the planar 3R's rows vx, vy, ωz: ``l_1 l_2 |sin θ_2|``."""
    p = {str(k): float(v) for k, v in robots.planar_3r().parameters.items()}
    return abs(p["l_1"] * p["l_2"] * np.sin(q[1]))


CASES = {   # robot -> (singular joint index, rows kept, closed-form |det J|)
    "puma560": (4, slice(None), _puma_det),
    "planar-3r": (1, PLANAR_ROWS, _planar3r_det),
}


@pytest.mark.parametrize("value", [0.0, np.pi], ids=["0", "pi"])
@pytest.mark.parametrize("name", slow_when(sorted(CASES), NUMERIC_SLOW_ARMS))
def test_null_wrench_at_singular_configuration(name, value, rng):
    """At θ5 = 0, π (PUMA) / θ2 = 0, π (planar 3R): a wrench with no joint torque.

    ``null_wrench(J)`` has exactly one column (the other singular factors do
    not vanish at random values of the remaining joints), it is a unit
    vector, ``Jᵀ F = 0`` for it, ``joint_forces`` of it (both methods) is
    zero, and the manipulability vanishes. Can fail: a Jacobian that is
    regular where the lecture says it is singular, or a null-space basis
    that is not in the left null space.
    """
    num = _numeric(name)
    k, rows, _ = CASES[name]
    qs, _ = num.samples(rng, n=20)
    for q in qs:
        q = q.copy()
        q[k] = value
        J = num.J("base", q)
        Jr = J[rows, :]
        F = symkin.null_wrench(Jr)
        assert F.shape == (Jr.shape[0], 1), f"{name}: null wrench {F.shape} at q={q!r}"
        assert np.isclose(np.linalg.norm(F), 1.0, atol=EXACT_TOL, rtol=0)
        assert np.abs(Jr.T @ F).max() < EXACT_TOL, f"{name}: Jᵀ F = {(Jr.T @ F).ravel()} at q={q!r}"
        F6 = np.zeros(6)
        F6[rows] = F[:, 0]
        for method in ("jacobian", "propagation"):
            tau = num.tau(method, 0, q, F6[:3], F6[3:])
            assert np.abs(tau).max() < EXACT_TOL, f"{name} {method}: τ = {tau} at q={q!r}"
        m = float(symkin.manipulability(Jr))
        assert m < EXACT_TOL, f"{name}: manipulability {m!r} at singular q={q!r}"
        assert symkin.condition_number(Jr) > 1 / EXACT_TOL


def test_planar_3r_null_wrench_is_a_force_along_the_arm(rng):
    """Planar 3R at θ2 = 0: the null wrench is a force along the stretched links 1-2.

    Its line of action passes through joints 1, 2 (and 3, which lies on the
    same line), so the force is along ``(cos θ1, sin θ1)`` through the base
    origin and the moment about the tip is ``n_z = -(p × f)_z``. Can fail: a
    different null direction (wrong rows, wrong J) is not parallel to it.
    """
    num = _numeric("planar-3r")
    qs, _ = num.samples(rng, n=20)
    for q in qs:
        q = q.copy()
        q[1] = 0.0
        p = num.fk(q)[1, :3, 3]
        u = np.array([np.cos(q[0]), np.sin(q[0])])
        expect = np.array([u[0], u[1], -(p[0] * u[1] - p[1] * u[0])])
        F = symkin.null_wrench(num.J("base", q)[PLANAR_ROWS, :])[:, 0]
        cross = np.linalg.norm(np.cross(F, expect / np.linalg.norm(expect)))
        assert cross < EXACT_TOL, f"null wrench {F} not parallel to {expect} at q={q!r}"


@pytest.mark.parametrize("name", slow_when(sorted(CASES), NUMERIC_SLOW_ARMS))
def test_no_null_wrench_at_regular_configurations(name, rng):
    """Away from the singular set: no null wrench, manipulability = closed-form |det J| > 0.

    Can fail: a rank-deficient J (a duplicated or zero column), or a
    manipulability that is not ``|det J|`` for square J.
    """
    num = _numeric(name)
    _, rows, det = CASES[name]
    for q in num.samples(rng)[0]:
        Jr = num.J("base", q)[rows, :]
        F = symkin.null_wrench(Jr)
        assert F.shape == (Jr.shape[0], 0), f"{name}: spurious null wrench at q={q!r}"
        m = float(symkin.manipulability(Jr))
        assert m > EXACT_TOL, f"{name}: manipulability {m!r} at q={q!r}"
        assert np.isclose(m, det(q), rtol=0, atol=EXACT_TOL), f"{name}: {m!r} vs |det J| = {det(q)!r} at q={q!r}"
