"""``symkin derive ROBOT.urdf --frame LINK`` (issue 25.1): a link name selects the frame; a joint name is a usage error.

A link named with digits (issue 25, house-keeping): a number that is also another frame's link name is a usage
error naming both readings and a spelling of each that is not ambiguous.
"""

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


# -- a link named with digits (a URDF may: <link name="3"/>) -----------------------------------------------
DIGITS = """<robot name="digits">
  <link name="world"/><link name="base_link"/><link name="4"/><link name="3"/><link name="9"/>
  <joint name="world_joint" type="fixed"><parent link="world"/><child link="base_link"/></joint>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="4"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="revolute"><parent link="4"/><child link="3"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 1 0"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="3"/><child link="9"/>
    <origin xyz="0.2 0 0"/></joint>
</robot>
"""   # frames: world 0, base_link 1, '4' 2, '3' 3, '9' 4


@pytest.fixture
def digits(tmp_path):
    path = tmp_path / "digits.urdf"
    path.write_text(DIGITS)
    return str(path)


@pytest.mark.parametrize("fmt", ["text", "python"])
def test_a_number_that_names_another_frames_link_is_a_usage_error_naming_both(capsys, digits, fmt):
    rc, out, err = _run(capsys, "derive", digits, "--what", "jacobian", "--frame", "4", "--format", fmt)
    assert rc == 2 and out == ""   # before: frame 4 (the number won silently), exit 0
    assert err == ("symkin: usage error: --frame: '4' is frame 4 and also the name of link '4' (frame 2); "
                   "give --frame -1 for frame 4 or --frame 2 for link '4'\n")


def test_the_spellings_the_error_offers_choose_each_reading(capsys, digits):
    jac = ("derive", digits, "--what", "jacobian", "--format", "python", "--frame")
    results = {f: _run(capsys, *jac, f) for f in ("-1", "9", "2", "-3")}
    assert all(rc == 0 and out for rc, out, _ in results.values())
    assert results["-1"][1] == results["9"][1]      # frame 4, the number's reading, is link '9'
    assert results["2"][1] == results["-3"][1]      # frame 2, link '4'
    assert results["-1"][1] != results["2"][1]      # the two readings are different frames


def test_a_number_naming_the_link_of_the_same_frame_is_accepted(capsys, digits):
    rc, by_digits, err = _run(capsys, "derive", digits, "--what", "jacobian", "--frame", "3", "--format", "python")
    assert rc == 0, err
    _, by_index, _ = _run(capsys, "derive", digits, "--what", "jacobian", "--frame", "-2", "--format", "python")
    assert by_digits == by_index


def test_a_number_past_the_frames_that_names_a_link_is_that_link(capsys, digits):
    rc, by_digits, err = _run(capsys, "derive", digits, "--what", "jacobian", "--frame", "9", "--format", "python")
    assert rc == 0, err   # only one reading exists: link '9' (frame 4)
    assert _run(capsys, "derive", digits, "--what", "jacobian", "--frame", "-1", "--format", "python")[1] == by_digits
    rc, _, err = _run(capsys, "derive", digits, "--frame", "5")
    assert rc == 1 and "frame 5 is out of range: digits has frames 0 … 4" in err   # names no link: as before


def test_the_error_offers_only_spellings_that_are_not_ambiguous_themselves():
    """Links named by other frames' numbers, negatives too: frame 2 has no unambiguous spelling ('2', '-2' and
    its own name '-1' each name another frame too), so the message offers none for it; every offered one works."""
    from symkin.cli.robot_args import robot_frame
    from symkin.cli.usage import Usage
    from symkin.io.urdf import from_urdf

    links = ["world", "-2", "-1", "2"]   # frames 0 … 3
    joints = "".join(f'<joint name="j{k}" type="revolute"><parent link="{a}"/><child link="{b}"/>'
                     f'<origin xyz="0.1 0 0"/><axis xyz="0 0 1"/></joint>'
                     for k, (a, b) in enumerate(zip(links, links[1:])))
    chain = from_urdf("<robot name='r'>" + "".join(f'<link name="{n}"/>' for n in links) + joints + "</robot>")
    with pytest.raises(Usage) as e:
        robot_frame(chain, "2")
    assert str(e.value) == ("--frame: '2' is frame 2 and also the name of link '2' (frame 3); "
                            "give --frame 3 for link '2'")
    offered = 0
    for text in [str(k) for k in range(-4, 4)] + links:
        try:
            robot_frame(chain, text)
            continue
        except Usage as exc:
            hints = str(exc).split("; give ")[1].split(" or ") if "; give " in str(exc) else []
        for hint in hints:
            spelling, reading = hint.removeprefix("--frame ").split(" for ")
            want = int(reading.removeprefix("frame ")) if reading.startswith("frame ") \
                else chain.frame_names()[reading.removeprefix("link ").strip("'")]
            assert robot_frame(chain, spelling) == want, (text, hint)
            offered += 1
    assert offered >= 3
