"""Tier 3: agreement with independent peers (SciPy rotations, sympy.physics.vector)."""

import numpy as np
import pytest
import sympy as sp

from symkin import EULER_SEQUENCES, coordinates, dot, euler, omega_body, omega_space
from support import EXACT_TOL

from scipy.spatial.transform import Rotation as scipy_rotation  # test extra: a hard requirement, never skipped
import sympy.physics.vector as me

pytestmark = [pytest.mark.peer, pytest.mark.slow]  # every peer test is slow

angles = coordinates("alpha beta gamma")
rates = dot(angles)


@pytest.mark.parametrize("intrinsic", [True, False])
@pytest.mark.parametrize("seq", EULER_SEQUENCES)
def test_matrices_agree_with_scipy(seq, intrinsic, rng):
    f = sp.lambdify(angles, euler(seq, angles, intrinsic), "numpy")
    # SciPy: upper-case letters are intrinsic, lower-case extrinsic.
    code = seq if intrinsic else seq.lower()
    for _ in range(25):
        q = rng.uniform(-np.pi, np.pi, 3)
        ours = np.array(f(*q), dtype=float)
        theirs = scipy_rotation.from_euler(code, q).as_matrix()
        assert np.allclose(ours, theirs, atol=EXACT_TOL, rtol=0)


@pytest.mark.parametrize("intrinsic", [True, False])
@pytest.mark.parametrize("seq", ["ZYZ", "ZXZ", "XYX", "ZYX", "XYZ", "YZX"])
def test_angular_velocity_agrees_with_sympy_physics_vector(seq, intrinsic, rng):
    """sympy.physics.vector's Body/Space orientation: ω of B in N, in N (space) and in B (body)."""
    qs = me.dynamicsymbols("q1:4")
    t = me.dynamicsymbols._t
    N = me.ReferenceFrame("N")
    B = me.ReferenceFrame("B")
    B.orient(N, "Body" if intrinsic else "Space", qs, seq)
    w = B.ang_vel_in(N)
    ws_peer = w.to_matrix(N)
    wb_peer = w.to_matrix(B)
    # sympy's dcm(N) maps N components to B components: our R = N.dcm(B).
    R_peer = N.dcm(B)
    sub_rates = {q.diff(t): r for q, r in zip(qs, rates)}
    sub_q = dict(zip(qs, angles))
    ws_peer = ws_peer.subs(sub_rates).subs(sub_q)
    wb_peer = wb_peer.subs(sub_rates).subs(sub_q)
    R_peer = R_peer.subs(sub_q)
    R = euler(seq, angles, intrinsic)
    ours_s, ours_b = omega_space(R), omega_body(R)
    args = list(angles) + list(rates)
    f = sp.lambdify(args, [R, R_peer, ours_s, ws_peer, ours_b, wb_peer], "numpy")
    for _ in range(15):
        x = rng.uniform(-np.pi, np.pi, 6)
        R1, R2, s1, s2, b1, b2 = (np.array(m, dtype=float) for m in f(*x))
        assert np.allclose(R1, R2, atol=EXACT_TOL)
        assert np.allclose(s1, s2, atol=EXACT_TOL)
        assert np.allclose(b1, b2, atol=EXACT_TOL)
