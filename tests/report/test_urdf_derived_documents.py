"""A URDF chain stays one through ``subs`` and ``with_simplify`` (issue 25, rough edges).

Before, ``from_urdf(...).subs()`` and ``.with_simplify(...)`` gave plain
SerialChains: their documents lost the URDF's joint table (names, type,
axis, xyz, rpy) for a DH table of "(general joint)" rows. Tier 1: the
derived chains are URDF chains with the same record of the file, the same
frames and transforms, the same joint table in their documents, and they
pickle; tier 2 (marked): their Jacobian is the original's at seeded random
configurations.
"""

import pickle

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin.io.urdf import URDFChain, from_urdf
from symkin.report.lecture_documents import robot_derivation
from symkin.report.urdf_documents import urdf_joint_table_latex, urdf_joint_table_text

pytestmark = pytest.mark.symbolic

ARM = """<robot name="two"><link name="world"/><link name="base"/><link name="upper"/><link name="fore"/>
  <link name="tool0"/>
  <joint name="world_joint" type="fixed"><parent link="world"/><child link="base"/></joint>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
    <origin xyz="0 0 0.3" rpy="1.5707963 0 0.2618"/></joint>
  <joint name="elbow" type="prismatic"><parent link="upper"/><child link="fore"/><axis xyz="1 0 0"/>
    <origin xyz="-0.3 0.1234 0"/></joint>
  <joint name="flange" type="fixed"><parent link="fore"/><child link="tool0"/><origin xyz="0 0 0.05"/></joint>
  </robot>"""


def _derived():
    arm = from_urdf(ARM)
    return arm, {"subs()": arm.subs(), "subs({})": arm.subs({}), "with_simplify(None)": arm.with_simplify(None),
                 "with_simplifier(trigsimp)": arm.with_simplifier(sp.trigsimp),
                 "both": arm.subs().with_simplify(None)}


def _same_record(arm, chain):
    assert type(chain) is URDFChain
    assert chain.urdf_joints == arm.urdf_joints and chain.snapped == arm.snapped and chain.snapped
    assert chain.base_name == arm.base_name == "world" and chain.name == arm.name
    assert [(s.name, s.joint_name) for s in chain.steps] == [(s.name, s.joint_name) for s in arm.steps]
    assert chain.check_index("tool0") == arm.check_index("tool0") == 4
    assert chain.steps == arm.steps                  # the same joints and constant transforms, step for step


def test_subs_and_with_simplify_keep_the_urdf_record():
    arm, derived = _derived()
    for what, chain in derived.items():
        _same_record(arm, chain)
    assert derived["with_simplify(None)"].simplifier is None
    assert derived["with_simplifier(trigsimp)"].simplifier is sp.trigsimp
    assert derived["subs()"].simplifier is arm.simplifier


def test_their_documents_show_the_urdf_joint_table():
    arm, derived = _derived()
    table_tex, table_text = urdf_joint_table_latex(arm), urdf_joint_table_text(arm)
    assert "shoulder" in table_text and "1.5707963 0 0.2618" in table_text
    for what, chain in derived.items():
        doc = robot_derivation(chain, "fk")
        tex, text = doc.to_latex(), doc.to_text()
        assert "Joints, as the URDF gives them" in text, what
        assert table_tex in tex and table_text in text, what
        assert "Denavit" not in tex and "(general joint)" not in tex, what


def test_they_pickle_as_urdf_chains():
    arm, derived = _derived()
    for what, chain in derived.items():
        back = pickle.loads(pickle.dumps(chain))
        _same_record(arm, back)
        assert back.simplifier is chain.simplifier or back.simplifier == chain.simplifier


@pytest.mark.numeric
def test_their_jacobians_are_the_originals(rng):
    arm, derived = _derived()
    f = symkin.lambdify([arm.coordinates], arm.jacobian(form="closed").matrix)
    for what, chain in derived.items():
        g = symkin.lambdify([chain.coordinates], chain.jacobian(form="closed").matrix)
        for q in rng.uniform(-1.5, 1.5, (10, 2)):
            assert np.allclose(f(q), g(q), atol=1e-12, rtol=0), what
