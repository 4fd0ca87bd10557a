"""Gaps the second hardening probe found in reading files (issue 24.9): each a clear error or a right result."""

import os

import pytest
import sympy as sp

from symkin import RobotFileError
from symkin.io.grammar import FUNCTIONS, parse_expr
from symkin.io.mechanism_file import from_toml as mechanism_from_toml
from symkin.io.robot_file import from_toml, load

pytestmark = pytest.mark.symbolic

BOTH = '''name = "angle-and-length"
variables = ["q_1"]
[values]
k = {k}
[[rows]]
alpha = "k"
a = "k"
theta = "q_1"
'''


def test_a_value_used_as_angle_and_length_is_checked_for_degrees():
    with pytest.raises(RobotFileError, match=r"values.k = 90 looks like degrees.*used both in an angle and in a length"):
        from_toml(BOTH.format(k=90), "k.toml")  # before: alpha = a = 90, read as 90 rad
    chain = from_toml(BOTH.format(k=1.5))  # within 2*pi: a fine value for both
    assert chain.parameters[sp.Symbol("k", real=True)] == sp.Rational(3, 2)


MECH = '''kind = "closed-loop"
name = "m"
actuated = ["theta"]
passive = ["psi"]
positive = ["a"]
equations = ["{eq}", "a*sin(theta) - sin(psi)"]
'''


@pytest.mark.parametrize("eq, message", [
    ("a*cos(theta) - sqrt(-1)", r"sqrt\(-1\) is not real \(it is I\)"),
    ("a*cos(theta) - sqrt(-4)*psi", r"sqrt\(-4\) is not real \(it is 2\*I\)"),
    ("psi/(sin(theta)**2 + cos(theta)**2 - 1) - a", r"division by zero .*zero for every value"),
    ("psi/(theta - theta + a - a)", r"division by zero"),
    ("psi/(sqrt(2)*sqrt(2) - 2)", r"division by zero"),
])
def test_mechanism_equations_that_are_not_real_or_divide_by_zero_are_refused(eq, message):
    with pytest.raises(RobotFileError, match=r"^m.toml: equation 1: " + message):
        mechanism_from_toml(MECH.format(eq=eq), "m.toml")  # before: accepted (I, or a zoo/nan loop)


def test_a_divisor_that_only_looks_like_zero_is_kept():
    t = sp.Symbol("theta", real=True)
    e = parse_expr("1/(sin(theta)**2 + cos(theta)**2 - 2)", {"theta": t}, functions=FUNCTIONS)
    assert e.subs(t, 0.3).evalf() == pytest.approx(-1.0)


def test_a_robot_path_with_a_newline_is_read_as_a_path(tmp_path):
    d = tmp_path / "a\nname = 'not this'"
    d.mkdir()
    path = d / "robot.toml"
    path.write_text('name = "from the file"\nvariables = ["q_1"]\n[[rows]]\ntheta = "q_1"\n')
    chain = load(str(path))  # before: the path's own text was parsed as TOML
    assert chain.name == "from the file"
    from symkin.cli.robot_args import load as cli_load
    assert cli_load(str(path), None).name == "from the file"


URDF = """<?xml version="1.0"?>
<robot name="r"><link name="base"/><link name="l1"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="{rpy}"/><axis xyz="0 0 1"/></joint></robot>"""


def test_urdf_rpy_in_degrees_is_refused():
    from symkin.io.urdf import from_urdf
    with pytest.raises(RobotFileError, match=r"rpy = '90 0 0': 90 is larger than 2\*pi .*looks like degrees.*"
                                             r"90 degrees is 1.5708"):
        from_urdf(URDF.format(rpy="90 0 0"))  # before: a rotation of 90 rad about x
    assert from_urdf(URDF.format(rpy="1.5708 0 -6.2")).dof == 1  # radians within 2*pi: fine


def test_rounded_two_pi_is_radians_and_other_negative_roots_are_refused():
    from symkin.io.urdf import from_urdf
    assert from_urdf(URDF.format(rpy="0 0 6.2832")).dof == 1  # 2*pi as exporters round it
    for eq in ("a*cos(theta) - sqrt(1 - pi)", "a*cos(theta) - sqrt(cos(3))", "a*cos(theta) - sqrt(1 - sqrt(3))"):
        with pytest.raises(RobotFileError, match=r"is not real \(.* is negative\)"):
            mechanism_from_toml(MECH.format(eq=eq), "m.toml")
