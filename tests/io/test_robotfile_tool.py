"""A first-class tool frame (issue 25.2): ``chain.with_tool``, ``[tool]`` in TOML robot files, bad input."""

import numpy as np
import pytest
import sympy as sp

from symkin import robots
from symkin.errors import InputError, InputTypeError, NotARotationError, ShapeError
from symkin.io.robot_file import RobotFileError, from_toml
from symkin.spatial.rotations import rot_x, rot_y, rot_z

pytestmark = pytest.mark.symbolic

ARM = '''variables = ["q_1", "q_2"]
positive = ["l"]
{head}
[[rows]]
theta = "q_1"
[[rows]]
a = "l"
theta = "q_2"
{tool}'''


def _toml(tool, head=""):
    return from_toml(ARM.format(tool=tool, head=head), "arm.toml")


def test_with_tool_appends_a_fixed_frame():
    arm = robots.planar_2r()
    R = rot_z(sp.pi / 4)
    tooled = arm.with_tool(R, (1, 0, sp.Rational(1, 2)))
    assert type(tooled) is type(arm) and tooled.name == arm.name and tooled.parameters == arm.parameters
    assert tooled.n_frames == arm.n_frames + 1 and tooled.kinds[-1] == "fixed" and tooled.dof == arm.dof
    assert tooled.frame_label(tooled.n_frames) == "Tool"
    T = tooled.transform(tooled.n_frames, arm.n_frames)
    assert T[:3, :3] == R and list(T[:3, 3]) == [1, 0, sp.Rational(1, 2)]
    assert arm.with_tool(offset=[0.1, 0, 0]).steps[-1].pre[0, 3] == sp.Float(0.1)
    assert arm.with_tool(name="TCP").frame_label(-1) == "TCP"
    # the tool point's velocity: V_tool = V_N + ω × (⁰R_N p)
    J, J3 = tooled.jacobian(form="closed"), arm.jacobian(form="closed")
    r = arm.rotation(arm.n_frames) * sp.Matrix([1, 0, sp.Rational(1, 2)])
    shifted = J3.matrix[:3, :] - sp.Matrix([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]]) * J3.matrix[3:, :]
    assert (sp.expand(sp.expand_trig(J.matrix[:3, :] - shifted))).is_zero_matrix


@pytest.mark.parametrize("rotation,offset,name,error,words", [
    ([[1, 0, 0], [0, 1, 0], [0, 0, -1]], None, "Tool", NotARotationError, "tool's rotation"),
    ([[2, 0, 0], [0, 1, 0], [0, 0, 1]], None, "Tool", NotARotationError, "tool's rotation"),
    ([[1, 0], [0, 1]], None, "Tool", ShapeError, "tool's rotation"),
    (None, (1, 2), "Tool", ShapeError, "tool's offset"),
    (None, "0 0 1", "Tool", ShapeError, "tool's offset"),
    (None, (0, float("nan"), 0), "Tool", InputError, "component y"),
    (None, (sp.I, 0, 0), "Tool", InputError, "component x is I: give a finite real"),
    (None, None, "", InputTypeError, "name"),
    (None, None, 3, InputTypeError, "name"),
])
def test_with_tool_bad_input(rotation, offset, name, error, words):
    with pytest.raises(error, match=words):
        robots.planar_2r().with_tool(rotation, offset, name)


def test_toml_tool_offset_and_rpy():
    arm = _toml('[tool]\noffset = ["l/2", 0, 0.1]\nrpy = [0.1, -0.2, "pi/4"]')
    T = arm.transform(arm.n_frames, arm.n_frames - 1)
    l = sp.Symbol("l", positive=True)
    assert list(T[:3, 3]) == [l / 2, 0, sp.Rational(1, 10)]
    expected = rot_z(sp.pi / 4) * rot_y(-sp.Rational(1, 5)) * rot_x(sp.Rational(1, 10))
    assert np.allclose(np.array(T[:3, :3], float), np.array(expected, float), atol=1e-14)
    assert arm.frame_label(arm.n_frames) == "Tool"


def test_toml_tool_degrees_rotation_and_name():
    arm = _toml('[tool]\noffset = [0, 0, 1]\nrpy = [0, 0, 90]\nname = "TCP"', head='angles = "degrees"')
    assert arm.transform(arm.n_frames, arm.n_frames - 1)[:3, :3] == rot_z(sp.pi / 2)
    assert arm.frame_label(-1) == "TCP"
    arm = _toml('[tool]\nrotation = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]')
    assert arm.transform(arm.n_frames, arm.n_frames - 1)[:3, :3] == rot_z(sp.pi / 2)
    assert arm.transform(arm.n_frames, arm.n_frames - 1)[:3, 3].is_zero_matrix


@pytest.mark.parametrize("tool,words", [
    ('[tool]\noffset = [0, 0]', "tool.offset must be a list of 3 entries"),
    ('[tool]\noffset = "0 0 1"', "tool.offset must be a list of 3 entries"),
    ('[tool]\nrpy = [0, 0, 90]', "tool.rpy = 90 looks like degrees"),
    ('[tool]\nrpy = [0, 0, 1]\nrotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]', "rpy or rotation, not both"),
    ('[tool]\nrotation = [[1, 0, 0], [0, 1, 0], [0, 0, -1]]', "tool.rotation is not a rotation"),
    ('[tool]\nrotation = [[1, 0, 0], [0, 1, 0]]', "tool.rotation must be a list of 3 rows"),
    ('[tool]\noffst = [0, 0, 1]', "tool: unknown key 'offst'"),
    ('[tool]\nname = ""', "tool.name must be a non-empty string"),
    ('[tool]\noffset = ["__import__", 0, 0]', "tool.offset"),
    ('tool = 3', "'tool' must be a table"),
])
def test_toml_tool_bad_input(tool, words):
    with pytest.raises(RobotFileError, match=words) as exc:
        _toml("", head=tool) if tool.startswith("tool =") else _toml(tool)
    assert str(exc.value).startswith("arm.toml")


def test_toml_tool_parameter_value_is_used():
    arm = from_toml(ARM.format(head="", tool='[values]\nl = 1\nt = "1/5"\n[tool]\noffset = [0, 0, "t"]'), "arm.toml")
    assert sp.Symbol("t", real=True) in arm.parameters


def test_with_tool_takes_over_the_name_tool():
    arm = robots.planar_2r()
    assert arm.frame_label(arm.n_frames) == "Tool"
    tooled = arm.with_tool(offset=(1, 0, 0))
    assert [tooled.frame_label(i) for i in range(tooled.n_frames + 1)] == ["0", "1", "2", "3", "Tool"]


# -- the command ------------------------------------------------------------------------------------

def _derive(capsys, *argv):
    from symkin.cli import main

    code = main(["derive", *argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_cli_tool_on_catalogue_and_toml(capsys, tmp_path):
    code, out, err = _derive(capsys, "planar-2r", "--what", "jacobian", "--tool", "1 0 0", "--progress")
    assert code == 0 and "frame {Tool}" in out
    assert "symkin: planar-2r: jacobian in closed form (2 joints, no tilted constant rotation)" in err
    assert "(l_2 + 1)*cos(theta_1 + theta_2)" in out            # the tool point one unit beyond the last frame
    robot = tmp_path / "arm.toml"
    robot.write_text(ARM.format(head="", tool="[values]\nl = 1"))
    code, out, err = _derive(capsys, str(robot), "--what", "jacobian", "--tool", "0, 0, 1/2, 0, 0, pi/2")
    assert code == 0 and "frame {Tool}" in out


def test_cli_tool_on_urdf(capsys):
    import importlib.metadata

    dist = importlib.metadata.distribution("example-robot-data")
    path = [dist.locate_file(f) for f in dist.files if str(f).endswith("ur_description/urdf/ur5_robot.urdf")][0]
    code, out, err = _derive(capsys, str(path), "--tip", "tool0", "--what", "jacobian", "--format", "python",
                             "--tool", "0 0 0.1", "--progress")
    assert code == 0 and "def " in out
    assert "jacobian in closed form (6 joints" in err


@pytest.mark.parametrize("tool,words", [
    ("0 0", "--tool takes 3 numbers"),
    ("0 0 0 0 0 90", "--tool yaw = 90 looks like degrees"),
    ("0 0 foo", "--tool entry 3: unknown name 'foo'"),
])
def test_cli_tool_bad_input(capsys, tool, words):
    code, out, err = _derive(capsys, "planar-2r", "--what", "jacobian", "--tool", tool)
    assert code == 2 and words in err and out == ""
