"""Tier 1: symbolic regressor identities; Tier 2: numeric ``Y π = τ`` of the program form.

Tier 1 (planar 2R and 3R, closed and program forms): ``Y π − τ`` expands
to zero in both parameter orders, the program expands to the closed form,
``Y`` holds no inertial symbol, and the errors. Tier 2: at seeded random
states and random bodies and drives, ``Y(q, q̇, q̈) π`` (numpy backend;
the C backend too for ``C_CASES``, since compiling a regressor takes the C
compiler ~15 s for a 5-axis chain and ~50 s for the Panda's) against the τ
program of the chain with those bodies and drives, for the PUMA 560, UR5,
Panda and random affine chains (any α, affine joints, fixed frames carrying
bodies, prismatic joints): slow, but two small spatial affine chains
(``SMALL_CASES``) are in the fast tier.
"""

import numpy as np
import pytest
import sympy as sp

from symkin import robots
from symkin.core.simplification import trig_equal
from symkin.dynamics.programs import inverse_dynamics_program
from symkin.dynamics.regressor import ORDERS, regressor, standard_parameters
from symkin.errors import InertiaError, InputError
from support.pinocchio_dynamics import random_affine_chain, random_drives, random_inertia

N_STATES = 50
TOL = 1e-10


def _planar(n):
    return {2: robots.planar_2r, 3: robots.planar_3r}[n]().with_inertia("symbolic")


@pytest.mark.symbolic
@pytest.mark.parametrize("n", [2, 3])
@pytest.mark.parametrize("order", list(ORDERS))
def test_closed_regressor_times_parameters_is_tau(n, order):
    arm = _planar(n)
    Y = regressor(arm, form="closed", order=order)
    pi, names = standard_parameters(arm, order=order)
    assert Y.shape == (n, 10 * n) and len(names) == 10 * n
    tau = arm.inverse_dynamics(form="closed", friction=False).matrix
    assert sp.expand(Y.matrix * pi - tau) == sp.zeros(n, 1)


@pytest.mark.symbolic
@pytest.mark.parametrize("n", [2, 3])
def test_program_expands_to_closed_form(n):
    arm = _planar(n)
    for order in ORDERS:
        assert trig_equal(regressor(arm, form="program", order=order).expand(),
                          regressor(arm, form="closed", order=order).matrix)


@pytest.mark.symbolic
@pytest.mark.parametrize("form", ["closed", "program"])
def test_regressor_has_no_inertial_symbols(form):
    from symkin.model.inertia import GRAVITY

    arm = robots.planar_3r().with_inertia("symbolic", gravity=(0, -GRAVITY, 0))
    Y = regressor(arm, form=form, friction=True, armature=True)
    M = Y.expand() if form == "program" else Y.matrix
    assert not (M.free_symbols & arm.inertia_symbols() - arm.gravity_vector().free_symbols)
    assert M.free_symbols & arm.gravity_vector().free_symbols   # gravity stays in


@pytest.mark.symbolic
def test_drive_columns_and_parameters():
    arm = _planar(2)
    every = ("viscous", "coulomb", "offset")
    pi, names = standard_parameters(arm, friction=every, armature=True)
    # the rotor inertias first, then each joint's friction terms: base_parameters' order
    assert names[20:] == ("Ia_1", "Ia_2", "Fv_1", "Fc_1", "Fo_1", "Fv_2", "Fc_2", "Fo_2")
    Y = regressor(arm, form="closed", friction=every, armature=True).matrix
    q1, q2 = arm.coordinates
    assert [Y[1, 21]] + list(Y[1, 25:]) == [q2.rate.rate, q2.rate, sp.sign(q2.rate), 1]
    assert Y[0, 21] == 0 and Y[0, 25:] == sp.zeros(1, 3) and Y[1, 20] == 0 and Y[1, 22:25] == sp.zeros(1, 3)
    tau = arm.inverse_dynamics(form="closed", friction=False).matrix
    extra = sp.Matrix([sum(pi[c] * Y[k, c] for c in range(20, 28)) for k in range(2)])
    assert sp.expand(Y * pi - tau - extra) == sp.zeros(2, 1)
    assert standard_parameters(arm, friction=True).names[20:] == ("Fv_1", "Fc_1", "Fv_2", "Fc_2")
    _, only = standard_parameters(arm, friction=("coulomb", "viscous"))
    assert only[20:] == ("Fv_1", "Fc_1", "Fv_2", "Fc_2")


@pytest.mark.symbolic
def test_errors():
    from symkin import Body

    numeric = robots.planar_2r().with_inertia([Body(1.0, com=(0.5, 0, 0), inertia=(0, 0, 0, 0.1, 0, 0.1))] * 2)
    with pytest.raises(InertiaError, match="must be symbolic.*symbolic_inertia=True"):
        regressor(numeric)
    assert regressor(numeric, symbolic_inertia=True).shape == (2, 20)
    with pytest.raises(InertiaError, match="symbolic_inertia=True"):
        regressor(robots.planar_2r())
    with pytest.raises(InputError, match="unknown friction model 'stiction'.*'viscous', 'coulomb', 'offset'"):
        regressor(_planar(2), friction=("viscous", "stiction"))
    with pytest.raises(InputError, match="order must be one of 'khalil', 'pinocchio'"):
        standard_parameters(_planar(2), order="featherstone")
    with pytest.raises(InputError, match="form must be"):
        regressor(_planar(2), form="lagrange")


def _case(name, rng):
    if name.startswith("random"):
        _, n, seed, conv = name.split("-")
        ch = random_affine_chain(int(n), int(seed), conv)
    else:
        ch = getattr(robots, name)(numeric=True)
    arm = random_inertia(ch, rng, gravity=tuple(rng.normal(size=3) * 5))
    return arm.with_inertia(arm.bodies, drives=random_drives(arm, rng))


CASES = ["puma560", "ur5", "panda", "random-6-1-modified", "random-7-2-standard", "random-9-3-modified"]
#: The cases also run through the C backend (Khalil's order): a DH arm, and a random chain with a fixed
#: frame, a prismatic joint and affine joints.
C_CASES = ("ur5", "random-6-1-modified")


#: Small spatial chains for the fast tier (numpy only): the planar arms of tier 1 leave the moments about
#: x and y (most of the K-matrix) out of ``Y``, and their joints are ``θ = q``.
SMALL_CASES = ["random-4-5-modified", "random-4-3-standard"]


@pytest.mark.numeric
@pytest.mark.parametrize("name", SMALL_CASES)
def test_small_program_regressor_times_parameters_is_tau(name, rng):
    _check_products(name, rng, c_backend=False)


@pytest.mark.numeric
@pytest.mark.slow
@pytest.mark.parametrize("name", CASES)
def test_program_regressor_times_parameters_is_tau(name, rng):
    _check_products(name, rng, c_backend=name in C_CASES)


def _check_products(name, rng, c_backend):
    arm = _case(name, rng)
    n = arm.dof
    tau = inverse_dynamics_program(arm, friction=True).lambdify()
    q, qd, qdd = (rng.uniform(-np.pi, np.pi, (N_STATES, n)) for _ in range(3))
    want = np.asarray(tau(q, qd, qdd)).reshape(N_STATES, n)
    every = ("viscous", "coulomb", "offset")
    for order in ORDERS:
        pi = np.array(standard_parameters(arm, order=order, friction=every, armature=True).vector, float).ravel()
        p = regressor(arm, form="program", order=order, friction=every, armature=True, symbolic_inertia=True)
        for backend in ("numpy", "c") if order == "khalil" and c_backend else ("numpy",):
            Y = np.asarray(p.lambdify(backend=backend)(q, qd, qdd))
            assert Y.shape == (N_STATES, n, len(pi))
            assert np.allclose(Y @ pi, want, rtol=0, atol=TOL * max(1.0, np.abs(want).max()))
    # without the drive columns, Y π is the rigid bodies' τ alone
    rigid = inverse_dynamics_program(arm.with_inertia(arm.bodies, drives=()), friction=False).lambdify()
    pi = np.array(standard_parameters(arm).vector, float).ravel()
    Y = np.asarray(regressor(arm, form="program", symbolic_inertia=True).lambdify()(q, qd, qdd))
    assert np.allclose(Y @ pi, np.asarray(rigid(q, qd, qdd)).reshape(N_STATES, n), rtol=0,
                       atol=TOL * max(1.0, np.abs(want).max()))
