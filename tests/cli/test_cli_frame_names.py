"""``symkin derive ROBOT.urdf --frame LINK`` (issue 25.1): a link name selects the frame; a joint name is a usage error."""

import pytest

from symkin.cli import main

pytestmark = pytest.mark.symbolic

URDF = """<robot name="arm">
  <link name="world"/><link name="base_link"/><link name="shoulder_link"/><link name="forearm_link"/>
  <link name="tool0"/>
  <joint name="world_joint" type="fixed"><parent link="world"/><child link="base_link"/></joint>
  <joint name="shoulder_pan_joint" type="revolute"><parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/></joint>
  <joint name="elbow_joint" type="revolute"><parent link="shoulder_link"/><child link="forearm_link"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 1 0"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="forearm_link"/><child link="tool0"/>
    <origin xyz="0.2 0 0"/></joint>
</robot>
"""


@pytest.fixture
def urdf(tmp_path):
    path = tmp_path / "arm.urdf"
    path.write_text(URDF)
    return str(path)


def _run(capsys, *argv):
    rc = main(list(argv))
    out, err = capsys.readouterr()
    return rc, out, err


@pytest.mark.parametrize("fmt", ["text", "python"])
@pytest.mark.parametrize("name,index", [("shoulder_link", "2"), ("tool0", "4"), ("world", "0")])
def test_a_link_name_gives_what_its_frame_number_gives(capsys, urdf, fmt, name, index):
    rc_name, by_name, err = _run(capsys, "derive", urdf, "--what", "jacobian", "--frame", name, "--format", fmt)
    assert rc_name == 0, err   # before: usage error "--frame for a robot is a frame number, not 'tool0'"
    rc_index, by_index, _ = _run(capsys, "derive", urdf, "--what", "jacobian", "--frame", index, "--format", fmt)
    assert rc_index == 0 and by_name == by_index and by_name


def test_a_joint_name_is_a_usage_error_naming_its_child_link(capsys, urdf):
    rc, out, err = _run(capsys, "derive", urdf, "--frame", "elbow_joint")
    assert rc == 2 and out == ""
    assert err == ("symkin: usage error: --frame: 'elbow_joint' is a joint; its child link is 'forearm_link' "
                   "(frame 3)\n")


def test_an_unknown_name_is_a_usage_error_listing_the_links(capsys, urdf):
    rc, _, err = _run(capsys, "derive", urdf, "--frame", "tool")
    assert rc == 2 and err.startswith("symkin: usage error: --frame: frame 'tool' is not a link of arm")
    assert "'tool0' (4)" in err and "'world' (0)" in err and err.count("\n") == 1


def test_a_number_out_of_range_is_still_an_error_of_the_robot(capsys, urdf):
    rc, _, err = _run(capsys, "derive", urdf, "--frame", "9")
    assert rc == 1 and "frame 9 is out of range: arm has frames 0 … 4" in err
