"""Statics' wrench symbols never collide with a robot's own (issue 24.9)."""

import pytest
import sympy as sp

from symkin import InputError
from symkin.io.robot_file import from_toml
from symkin.kinematics.statics import tip_wrench
from symkin.report.lecture_documents import robot_derivation

pytestmark = pytest.mark.symbolic

ROBOT = '''name = "wrench-names"
variables = ["q_1", "q_2"]
positive = ["f_x", "n_z"]
[[rows]]
theta = "q_1"
[[rows]]
a = "f_x"
theta = "q_2"
[[rows]]
a = "n_z"
'''


def test_the_statics_document_names_the_wrench_apart_from_the_parameters():
    chain = from_toml(ROBOT)
    f, n = tip_wrench(chain)
    assert {str(s) for s in (*f, *n)} == {"F_x", "F_y", "F_z", "N_x", "N_y", "N_z"}
    tau = chain.joint_forces(f, n)
    g = sp.symbols("g_1:7", real=True)  # the same torques with names that cannot collide
    ref = chain.joint_forces(g[:3], g[3:])
    assert (tau.xreplace(dict(zip((*f, *n), g))) - ref).applyfunc(sp.expand) == sp.zeros(2, 1)
    assert {str(s) for s in tau.free_symbols} >= {"f_x", "n_z", "F_x"}  # the lengths stay lengths
    text = robot_derivation(chain, "statics").to_text()
    assert "F_x" in text and "f_x*(-f_x" not in text  # before: tau read f_x*(-f_x*sin(q_1) ...)


def test_a_wrench_symbol_printing_like_a_parameter_is_refused():
    chain = from_toml(ROBOT)
    with pytest.raises(InputError, match="has the name of another symbol of the robot"):
        chain.joint_forces(sp.symbols("f_x f_y f_z", real=True), (0, 0, 0))
    same = sp.Symbol("f_x", positive=True)  # the robot's own symbol: a wrench made of a parameter, on purpose
    assert chain.joint_forces((same, 0, 0), (0, 0, 0)).shape == (2, 1)
