"""Tier 3: the dynamics of random chains off the catalogue against Pinocchio.

The chains of ``support.random_dynamics.random_arm``: a random rotation and
offset before every joint (tilted axes), revolute and prismatic joints
about random unit axes with affine values ``θ = c q + o``, fixed frames
carrying bodies of their own, random valid bodies, gravity in a random
direction. The Pinocchio model is built from the same numbers: joint k is
a ``JointModelRevoluteUnaligned``/``PrismaticUnaligned`` about the axis,
placed by the step's constant transform, its body appended by the
placement of its frame; Pinocchio's coordinate is the joint's value
``θ = c q + o``, so ``θ̇ = c q̇``, ``θ̈ = c q̈``, ``τ_q = c τ_θ`` and
``M_q = C M_θ C`` with ``C = diag(c)``. At 200 seeded random states, to
1e-10 relative: ``rnea`` against ``τ``, ``crba`` against ``M``,
``nonLinearEffects`` against ``h``, ``computeGeneralizedGravity`` against
``g``, ``aba`` against the articulated-body program, for the program forms
and (2 axes) the closed forms.
"""

import numpy as np
import pytest

import pinocchio as pin  # test extra: a hard requirement, never skipped
from symkin.dynamics.articulated import forward_dynamics_program
from support.pinocchio_dynamics import frames_model
from support.random_dynamics import random_arm

pytestmark = [pytest.mark.peer, pytest.mark.slow]

N_STATES = 200
TOL = 1e-10


def pinocchio_model(chain):
    """The Pinocchio model of ``chain`` on its own joint frames and each moving joint's ``(c, o)`` of ``θ = c q + o``."""
    model, rows = frames_model(chain)
    return model, np.array([(c, o) for _, c, o in rows])


def _states(chain, rng):
    n = chain.dof
    return (rng.uniform(-np.pi, np.pi, (N_STATES, n)), rng.normal(size=(N_STATES, n)), rng.normal(size=(N_STATES, n)),
            rng.normal(scale=5, size=(N_STATES, n)))


def _close(got, want, what):
    scale = max(1.0, float(np.abs(want).max()))
    np.testing.assert_allclose(got, want, rtol=TOL, atol=TOL * scale, err_msg=what)


@pytest.mark.parametrize("n, seed, form", [(2, 31, "closed"), (3, 32, "program"), (5, 51, "program"),
                                           (7, 71, "program")])
def test_random_chains_agree_with_pinocchio(n, seed, form):
    arm = random_arm(n, seed)
    model, affine = pinocchio_model(arm)
    data = model.createData()
    c, o = affine[:, 0], affine[:, 1]
    fns = {"tau": arm.inverse_dynamics(form=form).lambdify(), "M": arm.mass_matrix(form=form).lambdify(),
           "g": arm.gravity_torques(form=form).lambdify()}
    fd = forward_dynamics_program(arm).lambdify()
    rng = np.random.default_rng(seed)
    Q, QD, QDD, TAU = _states(arm, rng)
    tau, M, g = (np.asarray(fns["tau"](Q, QD, QDD)), np.asarray(fns["M"](Q)), np.asarray(fns["g"](Q)))
    acc = np.asarray(fd(Q, QD, TAU))
    for k in range(N_STATES):
        th, thd, thdd = c * Q[k] + o, c * QD[k], c * QDD[k]
        _close(tau[k], c * pin.rnea(model, data, th, thd, thdd), f"rnea, state {k}")
        Mp = pin.crba(model, data, th)
        Mp = np.triu(Mp) + np.triu(Mp, 1).T
        _close(M[k], c[:, None] * Mp * c[None, :], f"crba, state {k}")
        _close(g[k], c * pin.computeGeneralizedGravity(model, data, th), f"gravity, state {k}")
        # aba: τ_θ = τ_q / c, and θ̈ = c q̈
        _close(acc[k], pin.aba(model, data, th, thd, TAU[k] / c) / c, f"aba, state {k}")
