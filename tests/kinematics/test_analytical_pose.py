"""Tier 2: the analytical Jacobian is the derivative of the pose map (seeded RNG).

Ghosal, lecture 19: eqs. 6–10 (Euler-angle rates and angular velocity) and
eqs. 13–16 (the geometric Jacobian's columns). For every catalogue robot, a
few frames {j} and several Euler sequences (intrinsic and extrinsic),
``Ja = chain.analytical_jacobian(seq, frame=j, intrinsic=...)`` evaluated at
``(q, φ(q))`` must equal the central finite difference of the pose map

    q ↦ [ʲp_N(q); φ(ʲ_N R(q))]

built independently from ``chain.transform(N, j)`` and SciPy's Euler-angle
extraction. Two symbolic checks complete it: the columns of joints 1 … j are
exactly zero, and for j = 0 the position rows are the geometric Jacobian's.

Conventions (verified in ``test_sequence_convention_matches_scipy``): symkin's
intrinsic ``"ZYX"`` is SciPy's ``"ZYX"`` and symkin's extrinsic ``"XYZ"``
(``R = Rz(a3) Ry(a2) Rx(a1)``) is SciPy's ``"xyz"`` with the same angle order.
"""

import functools
import warnings
import zlib

import numpy as np
import pytest
import sympy as sp
from scipy.spatial.transform import Rotation

import symkin
from symkin import euler, robots
from symkin.core.simplification import trig_equal

from support import NUMERIC_SLOW_ARMS, slow_when

pytestmark = pytest.mark.numeric

#: Central-difference step and the relative tolerance of the comparison.
FD_H = 1e-6
RTOL = 1e-6
#: Configurations per (robot, frame, sequence) and attempts to find them.
N_CONFIGS = 3
MAX_DRAWS = 60
#: Keep |cos| (Tait–Bryan) or |sin| (proper Euler) of the middle angle above this.
SINGULAR_MARGIN = 0.2
SEED = 20261219

#: (sequence, intrinsic): two intrinsic (one Tait–Bryan, one proper) and two
#: extrinsic (likewise; YXY also gives a non-degenerate proper sequence for
#: the planar arms, whose ZYZ middle angle is 0 or π for every q).
SEQUENCES = [("ZYX", True), ("ZYZ", True), ("XYZ", False), ("YXY", False)]
ROBOTS = sorted(robots.CLOSED_FORM)  # the long chains' closed forms take seconds a case


def _scipy_seq(seq, intrinsic):
    return seq.upper() if intrinsic else seq.lower()


def _is_proper(seq):
    return seq[0] == seq[2]


@functools.lru_cache(maxsize=None)
def _chain(name):
    return robots.get(name)


def _frames(name):
    """Frames 0, 1, a middle one and N - 1 (deduplicated, never N itself)."""
    N = _chain(name).n_frames
    return sorted({j for j in (0, 1, N // 2, N - 1) if 0 <= j < N})


CASES = [(name, j, seq, intr) for name in ROBOTS for j in _frames(name) for seq, intr in SEQUENCES]


def _case_id(case):
    name, j, seq, intr = case
    return f"{name}-j{j}-{seq}-{'intrinsic' if intr else 'extrinsic'}"


@functools.lru_cache(maxsize=None)
def _analytical(name, j, seq, intrinsic):
    """Ja and its numeric form, derived once per (robot, frame, sequence)."""
    Ja = _chain(name).analytical_jacobian(seq, frame=j, intrinsic=intrinsic)
    return Ja, Ja.lambdify()


@functools.lru_cache(maxsize=None)
def _pose_transform(name, j):
    ch = _chain(name)
    return symkin.lambdify([ch.coordinates], ch.transform(ch.n_frames, j), params=ch.parameters)


def _euler_angles(R, seq, intrinsic):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # gimbal-lock warnings of rejected draws
        return Rotation.from_matrix(R).as_euler(_scipy_seq(seq, intrinsic))


def _pose(name, j, seq, intrinsic, q):
    T = np.asarray(_pose_transform(name, j)(np.asarray(q, dtype=float)), dtype=float)
    return T[:3, 3], _euler_angles(T[:3, :3], seq, intrinsic)


def _far_from_singular(seq, phi):
    middle = phi[1]
    return (abs(np.sin(middle)) if _is_proper(seq) else abs(np.cos(middle))) > SINGULAR_MARGIN


def _draw_q(ch, rng):
    q = np.empty(ch.dof)
    for k, var in enumerate(ch.coordinates):
        kind = ch.kinds[ch.joint_frame(var) - 1]
        q[k] = rng.uniform(-np.pi, np.pi) if kind == "R" else rng.uniform(0.2, 1.0)
    return q


@functools.lru_cache(maxsize=None)
def _configs(name, j, seq, intrinsic):
    """Up to N_CONFIGS seeded configurations away from the Euler singularity.

    Returns an empty tuple when none of MAX_DRAWS draws is: the orientation of
    {N} in {j} then keeps the middle angle at its singular value for all q
    (a rotation about one fixed axis, e.g. ZYZ for a planar arm).
    """
    ch = _chain(name)
    rng = np.random.default_rng([SEED, zlib.crc32(_case_id((name, j, seq, intrinsic)).encode())])
    found = []
    for _ in range(MAX_DRAWS):
        q = _draw_q(ch, rng)
        if _far_from_singular(seq, _pose(name, j, seq, intrinsic, q)[1]):
            found.append(q)
            if len(found) == N_CONFIGS:
                break
    return tuple(found)


def _wrap(a):
    """Map angles into (-π, π]."""
    return np.pi - np.mod(np.pi - a, 2 * np.pi)


def _finite_difference(name, j, seq, intrinsic, q):
    cols = []
    for k in range(len(q)):
        dq = np.zeros(len(q))
        dq[k] = FD_H
        p_plus, phi_plus = _pose(name, j, seq, intrinsic, q + dq)
        p_minus, phi_minus = _pose(name, j, seq, intrinsic, q - dq)
        cols.append(np.concatenate([(p_plus - p_minus), _wrap(phi_plus - phi_minus)]) / (2 * FD_H))
    return np.column_stack(cols)


@pytest.mark.peer
@pytest.mark.slow
def test_sequence_convention_matches_scipy():
    """The SciPy names used above describe the same matrices as symkin's sequences."""
    a = sp.symbols("a_1:4", real=True)
    rng = np.random.default_rng(SEED)
    for seq, intrinsic in SEQUENCES:
        f = sp.lambdify(a, euler(seq, a, intrinsic=intrinsic), "numpy")
        for _ in range(5):
            ang = rng.uniform(-np.pi, np.pi, 3)
            R = np.asarray(f(*ang), dtype=float)
            np.testing.assert_allclose(R, Rotation.from_euler(_scipy_seq(seq, intrinsic), ang).as_matrix(),
                                       rtol=0, atol=1e-12)


def test_wrap_helper():
    np.testing.assert_allclose(_wrap(np.array([0.1, 2 * np.pi - 0.1, -2 * np.pi + 0.1, np.pi])),
                               [0.1, -0.1, 0.1, np.pi], atol=1e-15)


@pytest.mark.parametrize("case", slow_when(CASES, NUMERIC_SLOW_ARMS, key=lambda c: c[0]), ids=_case_id)
def test_Ja_matches_pose_finite_differences(case):
    name, j, seq, intrinsic = case
    configs = _configs(*case)
    if not configs:
        pytest.skip(f"{name}: the middle {seq} angle of {{N}} in {{{j}}} is singular for every q")
    Ja, f = _analytical(*case)
    assert Ja.shape == (6, _chain(name).dof)
    for q in configs:
        _, phi = _pose(name, j, seq, intrinsic, q)
        got = np.asarray(f(q, phi), dtype=float)
        fd = _finite_difference(name, j, seq, intrinsic, q)
        scale = max(1.0, np.abs(fd).max())
        np.testing.assert_allclose(got, fd, rtol=RTOL, atol=RTOL * scale,
                                   err_msg=f"{_case_id(case)} at q={q.tolist()}, phi={phi.tolist()}")


@pytest.mark.parametrize("name", slow_when(ROBOTS, NUMERIC_SLOW_ARMS))
def test_every_robot_has_tait_bryan_and_proper_coverage(name):
    """The skips above never remove a Tait–Bryan case, nor every proper one of a robot."""
    tested = {(j, seq, intr) for j in _frames(name) for seq, intr in SEQUENCES if _configs(name, j, seq, intr)}
    for j in _frames(name):
        for seq, intr in SEQUENCES:
            if not _is_proper(seq):
                assert (j, seq, intr) in tested, (name, j, seq, intr)
    assert any(_is_proper(seq) for _, seq, _ in tested), name


@pytest.mark.parametrize("case", slow_when([c for c in CASES if c[1] >= 1], NUMERIC_SLOW_ARMS, key=lambda c: c[0]),
                         ids=_case_id)
def test_columns_of_joints_up_to_j_are_zero(case):
    name, j, seq, intrinsic = case
    ch = _chain(name)
    Ja, _ = _analytical(*case)
    assert Ja.frame == j
    for k, var in enumerate(ch.coordinates):
        if ch.joint_frame(var) <= j:
            assert Ja[:, k].is_zero_matrix is True, (k, Ja[:, k])
        else:
            assert Ja[:, k].is_zero_matrix is not True, (k, "a joint beyond {j} must move the pose")


@pytest.mark.parametrize("name", slow_when(ROBOTS, NUMERIC_SLOW_ARMS))
def test_position_rows_at_base_are_geometric(name):
    ch = _chain(name)
    top = ch.jacobian()[:3, :]
    for seq, intrinsic in SEQUENCES:
        Ja, _ = _analytical(name, 0, seq, intrinsic)
        assert trig_equal(Ja[:3, :], top), (name, seq, intrinsic)
