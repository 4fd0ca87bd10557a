"""A chain's simplifier is honoured by every closed-form derivation (issue 23).

``chain.with_simplify(f)`` gives a chain whose velocities, accelerations,
Jacobians, J̇, Hessian, statics and inverse all go through ``f`` (through
:func:`symkin.core.simplification.simplify_with`); ``None`` simplifies nothing,
anywhere; an explicit ``simplify=`` argument means what it says.
"""

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import robots

pytestmark = pytest.mark.numeric

DERIVATIONS = {
    "velocities": lambda ch: ch.link_velocities()[3].twist,
    "accelerations": lambda ch: ch.link_accelerations()[3].v_dot.matrix,
    "jacobian": lambda ch: ch.jacobian(form="closed").matrix,
    "jacobian_dot": lambda ch: ch.jacobian_dot(form="closed").matrix,
    "hessian": lambda ch: sp.Matrix(ch.hessian(form="closed").array.reshape(12, 2).tolist()),
    "statics": lambda ch: sp.Matrix(ch.joint_forces(sp.symbols("f_x f_y f_z"), (0, 0, 0), frame=0)),
    "inverse": lambda ch: ch.inverse_jacobian().matrix,
}


class Recorder:
    """A simplifier that changes nothing and counts its calls."""

    def __init__(self):
        self.calls = 0

    def __call__(self, expr):
        self.calls += 1
        return expr


@pytest.mark.parametrize("what", list(DERIVATIONS))
def test_every_derivation_goes_through_the_chains_simplifier(what):
    rec = Recorder()
    ch = robots.planar_2r().with_simplify(rec)
    assert ch.simplifier is rec and ch.simplify is rec  # the old name is the same attribute
    DERIVATIONS[what](ch)
    assert rec.calls > 0, f"{what} ignored the chain's simplifier"


@pytest.mark.parametrize("what", list(DERIVATIONS))
def test_no_simplifier_gives_the_same_numbers_unsimplified(what):
    default, raw = robots.planar_2r(), robots.planar_2r().with_simplify(None)
    a, b = DERIVATIONS[what](default), DERIVATIONS[what](raw)
    syms = sorted(a.free_symbols | b.free_symbols, key=str)
    vals = dict(zip(syms, np.random.default_rng(4).uniform(0.2, 1.2, len(syms))))
    np.testing.assert_allclose(np.array(a.subs(vals), dtype=float), np.array(b.subs(vals), dtype=float), atol=1e-12)


def test_an_explicit_simplifier_means_what_it_says():
    arm, rec = robots.planar_2r(), Recorder()
    mine = arm.link_velocities(simplify=rec)
    assert rec.calls > 0 and mine is not arm.link_velocities()  # not the chain's cached result
    raw = robots.planar_2r().with_simplify(None)
    simplified = raw.link_velocities(simplify=symkin.simplify)
    assert simplified is not raw.link_velocities() and raw.link_velocities() is raw.link_velocities()
    assert [e.v for e in simplified] == [e.v for e in arm.link_velocities()]
