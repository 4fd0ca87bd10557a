"""``to_toml`` writes a chain's tool frame as the ``[tool]`` table ``from_toml`` reads (issue 25, rough edges).

Tier 1: the chain read back has the same tool transform and Jacobian, equal
as SymPy objects, for an exact and a decimal tool (offset and rotation); a
float tool comes back as its shortest decimals, equal as numbers to the last
bit (tier 2, seeded RNG). Bad input: what the file cannot hold is refused by name.
"""

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import robots
from symkin.io.robot_file import RobotFileError, from_toml, to_toml
from symkin.spatial.rotations import rot_x, rot_y, rot_z

pytestmark = pytest.mark.symbolic

R = sp.Rational

DECIMAL_ARM = '''name = "arm"
variables = ["q_1", "q_2", "q_3"]
positive = ["l"]
[values]
l = 0.3
[[rows]]
theta = "q_1"
[[rows]]
alpha = "pi/2"
a = "l"
theta = "q_2"
[[rows]]
a = 0.25
d = 0.05
theta = "q_3"
[tool]
offset = [0.05, -0.012, 0.1034]
rpy = [0.1, -0.2, 0.7854]
name = "TCP"
'''


def _same(arm, back):
    assert back.n_frames == arm.n_frames and back.kinds == arm.kinds and back.name == arm.name
    assert back.parameters == arm.parameters
    assert [back.frame_label(i) for i in range(back.n_frames + 1)] == \
        [arm.frame_label(i) for i in range(arm.n_frames + 1)]
    N = arm.n_frames
    assert back.transform(N, N - 1) == arm.transform(N, N - 1)          # the tool frame itself
    assert back.transform(N) == arm.transform(N)
    assert back.jacobian(form="closed").matrix == arm.jacobian(form="closed").matrix


@pytest.mark.parametrize("make", [
    lambda: robots.planar_3r().with_tool(rot_z(sp.pi / 4) * rot_x(sp.pi / 6), (0, R(1, 3), R(1, 10))),
    lambda: robots.planar_2r().with_tool([[0, -1, 0], [1, 0, 0], [0, 0, 1]], (R(1, 3), 0, 0), name="TCP"),
    lambda: robots.scara().with_tool(rot_z(-R(3, 10)) * rot_y(R(7, 5)) * rot_x(-3), (0, 0, R(-1, 8))),
    lambda: robots.planar_2r().with_tool(offset=(0, 0, 1)),
    lambda: robots.planar_2r().with_tool(rot_z(R(1, 3)) * rot_y(sp.pi / 2) * rot_x(R(1, 7))),   # pitch π/2
], ids=["rpy-pi", "matrix", "rpy-rationals", "offset-only", "gimbal"])
def test_an_exact_tool_comes_back_equal(make):
    arm = make()
    text = to_toml(arm)
    assert "[tool]" in text
    back = from_toml(text, "arm.toml")
    _same(arm, back)
    assert to_toml(back) == text                                         # and writes the same text again


def test_a_decimal_tool_comes_back_equal():
    arm = from_toml(DECIMAL_ARM, "arm.toml")
    text = to_toml(arm)
    assert 'rpy = ["0.1", "-0.2", "0.7854"]' in text and 'offset = ["0.05", "-0.012", "0.1034"]' in text
    back = from_toml(text, "arm.toml")
    _same(arm, back)
    assert back.frame_label(-1) == "TCP" and to_toml(back) == text


def test_a_tool_parameter_is_declared_and_valued():
    t = sp.Symbol("t", positive=True)
    base = robots.planar_2r()
    arm = type(base)(base.steps, base.name, {**base.parameters, t: R(1, 5)}).with_tool(rot_z(sp.pi / 3), (t, 0, 0))
    text = to_toml(arm)
    assert '"t"' in text.splitlines()[3] and 't = "0.2"' in text
    _same(arm, from_toml(text))
    phi = sp.Symbol("phi", real=True)
    arm = robots.planar_2r().with_tool(rot_z(phi))
    text = to_toml(arm)
    assert 'real = ["phi"]' in text and 'rpy = ["0", "0", "phi"]' in text
    _same(arm, from_toml(text))


@pytest.mark.numeric
def test_a_float_tool_comes_back_as_its_decimals(rng):
    arm = robots.planar_3r().subs().with_tool(rot_z(0.3) * rot_x(-1.1), (0.1, 0, 0.25))
    text = to_toml(arm)
    assert 'offset = ["0.1", "0", "0.25"]' in text and repr(float(arm.steps[-1].pre[0, 1])) in text
    back = from_toml(text)
    assert back.transform(4, 3).atoms(sp.Float) == set()                # exact decimals now
    assert np.array_equal(np.array(back.transform(4, 3), float), np.array(arm.transform(4, 3), float))
    f, g = (symkin.lambdify([c.coordinates], c.jacobian(form="closed").matrix) for c in (arm, back))
    for q in rng.uniform(-np.pi, np.pi, (20, 3)):
        assert np.allclose(f(q), g(q), atol=1e-14, rtol=0)


def test_what_the_file_cannot_hold_is_refused():
    arm = robots.planar_2r()
    with pytest.raises(RobotFileError, match=r"entry \[0, 0\] is cos\(1/5\)\) and is not Rz\(yaw\) Ry\(pitch\)"):
        to_toml(arm.with_tool(rot_x(R(1, 3)) * rot_z(R(1, 5))))          # an rpy of atan's: not in the grammar
    with pytest.raises(RobotFileError, match="only chains built from DH rows .*tool frame after them"):
        to_toml(arm.with_tool(offset=(1, 0, 0)).with_tool(offset=(0, 1, 0)))   # two tools: the file has one
    q, = symkin.coordinates("theta_1")
    with pytest.raises(RobotFileError, match="offset x depends on the joint variable theta_1; a tool frame is"):
        to_toml(arm.with_tool(offset=(q, 0, 0)))
    with pytest.raises(RobotFileError, match="rotation depends on the joint variable theta_1; a tool frame is"):
        to_toml(arm.with_tool(rot_z(q)))
    with pytest.raises(RobotFileError, match="only chains built from DH rows"):
        to_toml(symkin.SerialChain(arm.with_tool(offset=(1, 0, 0)).steps[-1:]))   # a tool frame and no DH row
