"""A program-form result behaves like a closed-form one (issue 23: one result protocol).

``Program`` carries the chain's published parameters, so ``lambdify()``
needs no ``params`` for a symbolic catalogue arm at any length, and statics
of a long chain is ``τ = Jᵀ F`` on the Jacobian's program, lambdified as
``f(q, wrench)`` like the closed :class:`symkin.kinematics.statics.JointForces`.

References
----------
Ghosal, lecture 19, eqs. 13-18 (J) and the statics section (τ = Jᵀ F).
"""

import numpy as np
import pytest
import sympy as sp

from symkin import robots
from symkin.core.program import Program
from symkin.robots.random_chains import random_dh_chain

from support import NUMERIC_SLOW_ARMS, slow_when

pytestmark = pytest.mark.numeric

#: Two double-precision evaluations of the same quantity (program vs closed form).
TOL = 1e-12


@pytest.mark.parametrize("name", slow_when(sorted(robots.CATALOGUE), NUMERIC_SLOW_ARMS))
def test_every_catalogue_program_lambdifies_with_the_published_parameters(name):
    arm = robots.get(name)
    P = arm.jacobian(form="program")
    assert isinstance(P, Program) and P.parameters == dict(arm.parameters)
    f = P.lambdify()
    g = robots.get(name, numeric=True).jacobian(form="program").lambdify()
    q = np.random.default_rng(23).uniform(-np.pi, np.pi, arm.dof)
    np.testing.assert_allclose(f(q), g(q), atol=TOL)


@pytest.mark.parametrize("name", slow_when(["planar_2r", "puma560", "ur5"], NUMERIC_SLOW_ARMS))
def test_program_and_closed_lambdify_alike(name):
    arm = robots.get(name)
    f, g = arm.jacobian(form="program").lambdify(), arm.jacobian(form="closed").lambdify()
    q = np.random.default_rng(1).uniform(-np.pi, np.pi, arm.dof)
    np.testing.assert_allclose(f(q), g(q), atol=TOL)


def test_planar_2r_program_lambdify_needs_no_params_and_refuses_with_empty_ones():
    P = robots.planar_2r().jacobian(form="program")
    assert P.lambdify()([0.0, 0.0])[1].tolist() == [2.0, 1.0]  # l_1 = l_2 = 1: the v_y row l_1 + l_2, l_2
    with pytest.raises(ValueError, match="free symbols left after params: l_1, l_2"):
        P.lambdify(params={})


@pytest.mark.parametrize("n", [9, 12, pytest.param(30, marks=pytest.mark.slow)])
def test_a_long_symbolic_chains_auto_jacobian_lambdifies(n):
    ch = random_dh_chain(n, seed=2)
    J = ch.jacobian()
    assert J.form == "program"
    q = np.random.default_rng(n).uniform(-np.pi, np.pi, n)
    np.testing.assert_allclose(J.lambdify()(q), random_dh_chain(n, seed=2, numeric=True).jacobian().lambdify()(q),
                               atol=TOL)


@pytest.mark.parametrize("n", [9, pytest.param(14, marks=pytest.mark.slow)])
def test_joint_forces_of_a_long_chain_are_j_transpose_f(n):
    ch = random_dh_chain(n, seed=0)
    f, m = sp.symbols("f_x f_y f_z"), sp.symbols("n_x n_y n_z")
    tau = ch.joint_forces(f, m, frame=0)
    assert isinstance(tau, Program) and tau.arg_groups[1] == tuple(f) + tuple(m)
    t, J = tau.lambdify(), ch.jacobian().lambdify()
    rng = np.random.default_rng(3)
    for _ in range(3):
        q, w = rng.uniform(-np.pi, np.pi, n), rng.normal(size=6)
        np.testing.assert_allclose(t(q, w), J(q).T @ w, atol=TOL)
    closed = random_dh_chain(4, seed=0).joint_forces(f, m, frame=0)
    assert closed.form == "closed"  # short chains keep the closed form
    with pytest.raises(ValueError, match="form must be"):
        ch.joint_forces(f, m, form="fast")
    with pytest.raises(ValueError, match="method='propagation' is closed"):
        ch.joint_forces(f, m, method="propagation", form="program")


def test_a_pickled_result_holds_no_derived_results_of_its_chain():
    import pickle

    fresh = pickle.dumps(robots.planar_2r().jacobian())
    arm = robots.planar_2r()
    arm.link_velocities(), arm.jacobian(frame=1), arm.singularities(), arm.jacobian_dot()
    later = pickle.dumps(arm.jacobian())
    assert len(later) == len(fresh)
    J = pickle.loads(later)
    assert not any(k.startswith("_") for k in vars(J.chain))  # no caches came along
    assert J.chain.jacobian() == arm.jacobian()  # and they are rebuilt on demand
