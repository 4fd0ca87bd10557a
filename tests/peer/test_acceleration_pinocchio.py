"""Tier 3: J̇ and accelerations against Pinocchio, every catalogue robot.

The Pinocchio model of each robot is built independently from the same DH
numbers (``_pinocchio_models.build_model``). At ``N_STATES`` seeded random
states ``(q, q̇, q̈)``, to 1e-10:

* ``computeJointJacobiansTimeVariation`` + ``getFrameJacobianTimeVariation``
  of the last frame, ``LOCAL_WORLD_ALIGNED``, against ``chain.jacobian_dot()``
  (closed forms for the arms below nine axes, the program form for the long
  chains), and ``LOCAL`` against ``chain.jacobian_dot(frame=N)`` (the time
  derivative of the Jacobian described in the moving frame);
* ``forwardKinematics(q, q̇, q̈)`` + ``getFrameClassicalAcceleration`` of the
  last frame, ``LOCAL_WORLD_ALIGNED``, against ``J q̈ + J̇ q̇``, and the link
  accelerations propagated outward (``chain.link_accelerations()``, the
  arms below nine axes) rotated into {0}.
"""

from functools import lru_cache

import numpy as np
import pytest

import pinocchio as pin  # test extra: a hard requirement, never skipped
import symkin
from symkin import robots
from support.pinocchio_models import build_model

pytestmark = [pytest.mark.peer, pytest.mark.slow]  # every peer test is slow

N_STATES = 200
TOL = 1e-10


@lru_cache(maxsize=None)
def _pair(name):
    chain = robots.get(name, numeric=True)
    model, fids = build_model(chain)
    N = chain.n_frames
    f = {"J": chain.jacobian().lambdify(), "Jd": chain.jacobian_dot().lambdify(),
         "JdN": chain.jacobian_dot(frame=N).lambdify(), "Jdq": chain.jacobian_dot_rates().lambdify()}
    if name in robots.CLOSED_FORM:
        acc = chain.link_accelerations()[N].twist_dot
        args = [chain.coordinates, chain.rates, [q.rate.rate for q in chain.coordinates]]
        f["acc"] = symkin.lambdify(args, acc.matrix, params=chain.parameters)
        f["R"] = symkin.lambdify([chain.coordinates], chain.rotation(N), params=chain.parameters)
    return chain, model, model.createData(), fids[N - 1], f


def _states(chain, rng):
    half = np.array([np.pi if k == "R" else 0.5 for k in chain.kinds if k in ("R", "P")])
    for _ in range(N_STATES):
        yield (rng.uniform(-1, 1, len(half)) * half, rng.normal(size=len(half)), rng.normal(size=len(half)))


@pytest.mark.parametrize("name", robots.CATALOGUE)
def test_jacobian_dot_matches_pinocchio(name, rng):
    chain, model, data, fid, f = _pair(name)
    worst = 0.0
    for q, qd, _ in _states(chain, rng):
        pin.computeJointJacobiansTimeVariation(model, data, q, qd)
        pin.updateFramePlacements(model, data)
        for ref, mine in ((pin.LOCAL_WORLD_ALIGNED, f["Jd"](q, qd)), (pin.LOCAL, f["JdN"](q, qd))):
            theirs = pin.getFrameJacobianTimeVariation(model, data, fid, ref)
            worst = max(worst, np.abs(mine - theirs).max())
    assert worst <= TOL, worst


@pytest.mark.parametrize("name", robots.CATALOGUE)
def test_classical_acceleration_matches_pinocchio(name, rng):
    chain, model, data, fid, f = _pair(name)
    worst = 0.0
    for q, qd, qdd in _states(chain, rng):
        pin.forwardKinematics(model, data, q, qd, qdd)
        pin.updateFramePlacements(model, data)
        a = pin.getFrameClassicalAcceleration(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
        theirs = np.concatenate([a.linear, a.angular])
        mine = f["J"](q) @ qdd + f["Jdq"](q, qd)
        worst = max(worst, np.abs(mine - theirs).max())
        if "acc" in f:  # the outward propagation, in {N}, rotated into {0}
            own, R = f["acc"](q, qd, qdd), f["R"](q)
            worst = max(worst, np.abs(np.concatenate([R @ own[:3], R @ own[3:]]) - theirs).max())
    assert worst <= TOL, worst


def test_the_comparison_can_fail(rng):
    """A wrong J̇ (the transpose's rates swapped in) is caught: the tolerance is not vacuous."""
    chain, model, data, fid, f = _pair("puma560")
    q, qd, _ = next(_states(chain, rng))
    pin.computeJointJacobiansTimeVariation(model, data, q, qd)
    theirs = pin.getFrameJacobianTimeVariation(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
    assert np.abs(f["Jd"](q, qd[::-1]) - theirs).max() > 1e-3
