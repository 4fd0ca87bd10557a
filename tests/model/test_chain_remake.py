"""``ChainModel.remake``: the public way one chain is derived from another (issue 25: it was ``_remake``,
called from ``model/constants.py`` and ``model/tool.py``).

Tier 1 (symbolic equality): the class (or ``derived_class``), name, parameters, simplifier and base name it
keeps or replaces, what the derived chains built on it keep, its bad input. Tier 2: a chain remade from the
first k steps has the first k frames of the original (forward kinematics at seeded random configurations).
"""

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import SerialChain, robots
from symkin.errors import DHError, InputTypeError
from symkin.io.urdf import URDFChain, from_urdf
from symkin.model.chain_model import ChainModel
from symkin.model.constants import name_constants
from symkin.model.store import store_of

pytestmark = pytest.mark.symbolic

URDF = '''<robot name="r"><link name="base_link"/><link name="upper"/><link name="tool0"/>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="upper"/><axis xyz="0 0 1"/>
    <origin xyz="0 0 0.089159"/></joint>
  <joint name="j2" type="revolute"><parent link="upper"/><child link="tool0"/><axis xyz="0 1 0"/>
    <origin xyz="-0.425 0 0"/></joint></robot>'''


def test_remake_keeps_what_it_is_not_given():
    arm = robots.puma560()
    arm.jacobian()
    again = arm.remake(arm.steps)
    assert type(again) is SerialChain and again is not arm
    assert (again.steps, again.name, again.parameters, again.base_name) == (arm.steps, arm.name, arm.parameters,
                                                                             arm.base_name)
    assert again.simplifier is arm.simplifier
    assert len(store_of(again)) == 0 < len(store_of(arm))      # a new chain: a new, empty store


def test_remake_replaces_what_it_is_given():
    arm = robots.planar_3r()
    two = arm.remake(arm.steps[:2], name="two", parameters={}, simplifier=None)
    assert (two.name, two.parameters, two.simplifier, two.dof) == ("two", {}, None, 2)
    assert arm.remake(arm.steps, simplifier=sp.trigsimp).simplifier is sp.trigsimp
    assert arm.remake(arm.steps, simplifier="chain").simplifier is arm.simplifier


def test_a_bare_model_remakes_a_bare_model():
    arm = robots.planar_2r()
    bare = ChainModel(arm.steps, arm.name, arm.parameters, arm.simplifier, base_name="floor")
    again = bare.remake(bare.steps[:1])
    assert type(again) is ChainModel and again.base_name == "floor" and again.dof == 1


def test_a_urdf_chain_remakes_a_plain_chain_with_its_base_name():
    arm = from_urdf(URDF)
    assert type(arm) is URDFChain and arm.base_name == "base_link"
    # chains of other steps are plain (the file's record describes the file's steps); all keep the base name
    for derived in (arm.remake(arm.steps), name_constants(arm), arm.with_tool(None, (0, 0, sp.Rational(1, 10)))):
        assert type(derived) is SerialChain, derived
        assert derived.base_name == "base_link"
        assert derived.frame_label(0) == arm.frame_label(0)
    for derived in (arm.with_simplify(None), arm.subs({})):
        assert derived.base_name == "base_link" and derived.frame_label(0) == arm.frame_label(0)
    named = name_constants(arm)
    assert named.parameters == {sp.Symbol("l_1", positive=True): sp.Rational(89159, 1000000),
                                sp.Symbol("l_2", positive=True): sp.Rational(17, 40)}
    assert named.simplifier is arm.simplifier and named.name == arm.name


def test_remake_refuses_bad_input():
    arm = robots.planar_2r()
    with pytest.raises(InputTypeError, match="a chain's name must be a string, not int"):
        arm.remake(arm.steps, name=3)
    with pytest.raises(InputTypeError, match="parameters must be a mapping"):
        arm.remake(arm.steps, parameters=[("l_1", 1)])
    with pytest.raises(InputTypeError, match="simplifier must be callable, None or 'chain', not 'trig'"):
        arm.remake(arm.steps, simplifier="trig")
    with pytest.raises(InputTypeError, match="simplifier must be callable"):
        arm.remake(arm.steps, simplifier=1.5)
    with pytest.raises(DHError, match="step 1 is a str, not a Step"):
        arm.remake(("R",))
    with pytest.raises(DHError, match="appears in rows 1 and 2"):
        arm.remake((arm.steps[0], arm.steps[0]))


@pytest.mark.numeric
@pytest.mark.parametrize("name", ["puma560", "ur5", "scara"])
def test_a_remade_head_has_the_frames_of_the_chain(name, rng):
    arm = robots.CATALOGUE[name]()
    for k in range(1, arm.n_frames):
        head = arm.remake(arm.steps[:k])
        coords = head.coordinates
        f = symkin.lambdify([coords], sp.Matrix(head.transform(k)), params=arm.parameters, backend="numpy")
        g = symkin.lambdify([arm.coordinates], sp.Matrix(arm.transform(k)), params=arm.parameters,
                            backend="numpy")
        for q in rng.uniform(-np.pi, np.pi, (4, arm.dof)):
            np.testing.assert_allclose(np.asarray(f(q[:len(coords)])).reshape(4, 4),
                                       np.asarray(g(q)).reshape(4, 4), atol=1e-12)
