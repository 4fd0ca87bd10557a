"""Tier 3: forward kinematics and link velocities against Pinocchio.

For each catalogue robot, a Pinocchio model is built independently from the
same DH numbers (``_pinocchio_models.build_model``): the (convention, α, a,
d, θ) values of each row, read from ``link.dh`` with the published
parameters substituted, go through that module's own numpy DH→SE3 helper
(not symkin's ``Link`` matrices):

* modified DH (Craig):  ``RotX(α_{i-1}) TransX(a_{i-1}) RotZ(θ_i) TransZ(d_i)``;
* standard DH:          ``RotZ(θ_i) TransZ(d_i) TransX(a_i) RotX(α_i)``.

Each step is split as ``C_pre · M(q) · C_post`` with ``M`` = RotZ(q)
(``JointModelRZ``) or TransZ(q) (``JointModelPZ``); the joint sits at
``C_post(previous) · C_pre`` in its parent joint, so for standard DH the
revolute joint lands at the pose of frame i-1 (its axis is ``ẑ_{i-1}``) and
``TransX(a) RotX(α)`` moves into the next placement. Fixed rows (tools)
only accumulate. Every symkin frame 1 … N gets an ``OP_FRAME``.

At ``N_SAMPLES`` seeded random configurations and rates, to EXACT_TOL:

* ``data.oMf[f]`` against symkin's lambdified ``chain.transform(i)``;
* ``getFrameVelocity(..., LOCAL)`` against the own-frame ``vel[i].v``, ``vel[i].omega``;
* ``getFrameVelocity(..., LOCAL_WORLD_ALIGNED)`` against ``vel.base()[i]``.
"""

from functools import lru_cache

import numpy as np
import pytest
import sympy as sp

from symkin import robots
from support import EXACT_TOL

import pinocchio as pin  # test extra: a hard requirement, never skipped
from support.pinocchio_models import build_model

pytestmark = [pytest.mark.peer, pytest.mark.slow]  # every peer test is slow

ROBOTS = sorted(robots.CATALOGUE)
REQUIRED = {"puma560", "ur5"}   # the brief's must-haves; the rest come for free
N_SAMPLES = 50


# ---------------------------------------------------------------------------
# Both models, built once per robot
# ---------------------------------------------------------------------------

class _Pair:
    """A Pinocchio model and symkin's lambdified FK/velocities for one robot."""

    def __init__(self, name):
        chain = robots.get(name).subs()
        self.n = chain.n_frames
        self.kinds = [k for k in chain.kinds if k != "fixed"]

        model, self.frame_ids = build_model(chain)
        self.model, self.data = model, model.createData()

        qs, qds = list(chain.coordinates), list(chain.rates)
        frames = range(1, self.n + 1)
        vel = chain.link_velocities()
        base = vel.base()
        self._T = sp.lambdify(qs, sp.Matrix.vstack(*[chain.transform(i) for i in frames]), "numpy", cse=True)
        own = sp.Matrix([[*vel[i].v, *vel[i].omega] for i in frames])
        world = sp.Matrix([[*base[i].v, *base[i].omega] for i in frames])
        self._Vo = sp.lambdify(qs + qds, own, "numpy", cse=True)
        self._Vb = sp.lambdify(qs + qds, world, "numpy", cse=True)

    def symkin(self, q, qd):
        """symkin's ``{}^0_iT`` (N, 4, 4), own-frame and base ``[V, ω]`` (N, 6), frames 1 … N."""
        T = np.asarray(self._T(*q), dtype=float).reshape(self.n, 4, 4)
        return T, np.asarray(self._Vo(*q, *qd), dtype=float), np.asarray(self._Vb(*q, *qd), dtype=float)

    def pinocchio(self, q, qd):
        """The same three arrays from Pinocchio."""
        model, data = self.model, self.data
        pin.forwardKinematics(model, data, q, qd)
        pin.updateFramePlacements(model, data)
        T = np.stack([data.oMf[f].homogeneous for f in self.frame_ids])
        local, world = [], []
        for f in self.frame_ids:
            m = pin.getFrameVelocity(model, data, f, pin.LOCAL)
            local.append(np.concatenate([m.linear, m.angular]))
            m = pin.getFrameVelocity(model, data, f, pin.LOCAL_WORLD_ALIGNED)
            world.append(np.concatenate([m.linear, m.angular]))
        return T, np.array(local), np.array(world)

    def samples(self, rng, n=N_SAMPLES):
        """Random ``(q, q̇)``: angles in (-π, π), displacements in (-1, 1) m."""
        half = np.array([np.pi if k == "R" else 1.0 for k in self.kinds])
        return rng.uniform(-1, 1, size=(n, len(half))) * half, rng.normal(size=(n, len(half)))


@lru_cache(maxsize=None)
def _pair(name):
    return _Pair(name)


def _where(a, b):
    """(frame 1-based, component, a value, b value) of the largest |a - b|."""
    err = np.abs(a - b)
    idx = np.unravel_index(err.argmax(), err.shape)
    return idx[0] + 1, idx[1:], a[idx], b[idx]


def test_required_robots_are_in_the_catalogue():
    assert REQUIRED <= set(ROBOTS)


@pytest.mark.parametrize("name", ROBOTS)
def test_forward_kinematics_matches_pinocchio(name, rng):
    """``data.oMf`` equals ``chain.transform(i)`` for every frame 1 … N.

    Can fail: a wrong α sign, a swapped a/d, an offset dropped or the
    standard-DH axis on ``ẑ_i`` instead of ``ẑ_{i-1}`` moves some frame by
    O(link length) or rotates it by O(1) at generic configurations.
    """
    pair = _pair(name)
    for q, qd in zip(*pair.samples(rng)):
        T_sym, _, _ = pair.symkin(q, qd)
        T_pin, _, _ = pair.pinocchio(q, qd)
        assert np.allclose(T_sym, T_pin, atol=EXACT_TOL, rtol=0), (
            f"{name}: frame/entry/symkin/pinocchio = {_where(T_sym, T_pin)} at q={q!r}"
        )


@pytest.mark.parametrize("name", ROBOTS)
def test_frame_velocities_match_pinocchio(name, rng):
    """LOCAL ↔ ``vel[i]`` (own frame) and LOCAL_WORLD_ALIGNED ↔ ``vel.base()[i]``.

    Both Pinocchio frame velocities are the velocity of the frame's origin
    and its angular velocity relative to the world, described in the frame
    (LOCAL) or in world axes (LOCAL_WORLD_ALIGNED): symkin's ``{}^iV_i,
    {}^iω_i`` and ``{}^0V_i, {}^0ω_i``. Can fail: a missing ``ω × O`` term,
    a wrong rotation direction in the propagation, or an unrotated base
    description changes a component by O(|q̇|).
    """
    pair = _pair(name)
    for q, qd in zip(*pair.samples(rng)):
        _, own, base = pair.symkin(q, qd)
        _, local, world = pair.pinocchio(q, qd)
        assert np.allclose(own, local, atol=EXACT_TOL, rtol=0), (
            f"{name} LOCAL: frame/[V,ω] index/symkin/pinocchio = {_where(own, local)} at q={q!r}, q̇={qd!r}"
        )
        assert np.allclose(base, world, atol=EXACT_TOL, rtol=0), (
            f"{name} LOCAL_WORLD_ALIGNED: frame/[V,ω] index/symkin/pinocchio = {_where(base, world)} "
            f"at q={q!r}, q̇={qd!r}"
        )
