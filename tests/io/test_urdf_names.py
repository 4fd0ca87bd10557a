"""URDF names kept (issue 25.1): numbering over coordinates, naming="joints", link and joint names, frames by name.

Tier 1 (symbolic equality): a frame given by its link's name gives the same
result as its index at every entry point that takes a frame.
"""

import pickle

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import FrameIndexError, RobotFileError, coordinates
from symkin.io.urdf import URDFJoint, from_urdf
from symkin.io.urdf_names import MAX_SYMBOL_CHARS, joint_symbol_name
from symkin.kinematics.derivative_programs import jacobian_dot_program
from symkin.kinematics.program_builders import fk_program, twist_program
from symkin.model.joints import Revolute, Step
from symkin.robots import planar_3r

pytestmark = pytest.mark.symbolic


def _joint(name, parent, child, kind="revolute", extra='<axis xyz="0 0 1"/>'):
    return (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            f'{extra}</joint>')


def _robot(links, joints, name="r"):
    return f'<robot name="{name}">' + "".join(f'<link name="{n}"/>' for n in links) + "".join(joints) + "</robot>"


#: A ROS-style arm: a fixed world_joint first, R P R joints, a fixed tool flange; link names with underscores.
ARM = _robot(["world", "base_link", "shoulder_link", "slider_link", "wrist_link", "tool0"], [
    _joint("world_joint", "world", "base_link", "fixed", '<origin xyz="0 0 0.1"/>'),
    _joint("shoulder_pan_joint", "base_link", "shoulder_link", extra='<origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>'),
    _joint("slide_joint", "shoulder_link", "slider_link", "prismatic",
           '<origin xyz="0.2 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="1 0 0"/>'),
    _joint("wrist_joint", "slider_link", "wrist_link", extra='<origin xyz="0 0.1 0"/><axis xyz="0 1 0"/>'),
    _joint("tool_fixed_joint", "wrist_link", "tool0", "fixed", '<origin xyz="0 0 0.05" rpy="0 0 0.5"/>'),
], name="arm")


# ---------------------------------------------------------------------------
# numbering and naming
# ---------------------------------------------------------------------------

def test_numbering_counts_coordinates_not_fixed_joints():
    arm = from_urdf(ARM)
    assert [str(q) for q in arm.coordinates] == ["theta_1", "d_2", "theta_3"]   # before: theta_2, d_3, theta_4
    assert arm.kinds == ("fixed", "R", "P", "R", "fixed")


def test_mimic_joints_take_no_number_unless_they_carry_their_source():
    joints = [_joint("j1", "a", "b"), _joint("jm", "b", "c", extra='<axis xyz="0 0 1"/><mimic joint="j1"/>'),
              _joint("j3", "c", "d")]
    chain = from_urdf(_robot("abcd", joints))
    assert chain.kinds == ("R", "mimic", "R") and [str(q) for q in chain.coordinates] == ["theta_1", "theta_2"]
    # the source j1 is on the other branch: jm carries its coordinate and takes the next number (1 here)
    tree = _robot("abcde", [_joint("j1", "a", "b"), _joint("jf", "a", "c", "fixed", ""),
                            _joint("jm", "c", "d", extra='<axis xyz="0 0 1"/><mimic joint="j1" multiplier="2"/>'),
                            _joint("j4", "d", "e")])
    off = from_urdf(tree, tip="e")
    assert [str(q) for q in off.coordinates] == ["theta_1", "theta_2"] and off.kinds == ("fixed", "R", "R")
    assert off.steps[1].joint.angle == 2 * off.coordinates[0]
    named = from_urdf(tree, tip="e", naming="joints")
    assert [str(q) for q in named.coordinates] == ["q_j1", "q_j4"]   # the carried coordinate is its source's


def test_two_mimics_of_one_off_branch_joint_share_its_coordinate():
    tree = _robot("abcde", [_joint("j1", "a", "b"),
                            _joint("m1", "a", "c", extra='<axis xyz="0 0 1"/><mimic joint="j1"/>'),
                            _joint("m2", "c", "d", extra='<axis xyz="0 0 1"/><mimic joint="j1" multiplier="-1"/>'),
                            _joint("j4", "d", "e")])
    chain = from_urdf(tree, tip="e")
    assert chain.kinds == ("R", "mimic", "R") and [str(q) for q in chain.coordinates] == ["theta_1", "theta_2"]


def test_naming_joints_names_each_coordinate_after_its_joint():
    arm = from_urdf(ARM, naming="joints")
    assert [str(q) for q in arm.coordinates] == ["q_shoulder_pan_joint", "q_slide_joint", "q_wrist_joint"]
    q = arm.coordinates[0]
    assert sp.latex(q) == "q_{shoulder pan joint}" and symkin.latex(q.rate) == r"\dot{q}_{shoulder pan joint}"
    assert symkin.latex(sp.cos(q)) == "c_{shoulder,pan,joint}"
    numbered = from_urdf(ARM)
    rename = dict(zip(numbered.coordinates, arm.coordinates))
    assert arm.transform(5) == numbered.transform(5).xreplace(rename)   # the same chain, other symbols


@pytest.mark.parametrize("given,symbol", [("shoulder_pan_joint", "q_shoulder_pan_joint"), ("arm/joint-1", "q_arm_joint_1"),
                                          ("__elbow__", "q_elbow"), ("1", "q_1"), ("lambda", "q_lambda"),
                                          ("a..b  c", "q_a_b_c"), ("gelenk_ü2", "q_gelenk_2")])
def test_joint_names_map_to_safe_identifiers(given, symbol):
    assert joint_symbol_name(given) == symbol and symbol.isidentifier()


@pytest.mark.parametrize("names,match", [
    (("--", "j2"), "needs an ASCII letter or digit"),
    (("１", "j2"), "needs an ASCII letter or digit"),
    (("arm-1", "arm.1"), "'arm-1' and 'arm.1' both give the coordinate q_arm_1"),
    (("x", "x_dot"), "the name of a rate of q_x"),
    (("x_ddot", "x"), "the name of a rate of q_x"),
    (("j" * MAX_SYMBOL_CHARS, "j2"), "more than 64"),
])
def test_joint_names_that_make_no_safe_distinct_symbol_are_refused(names, match):
    text = _robot("abc", [_joint(names[0], "a", "b"), _joint(names[1], "b", "c")])
    with pytest.raises(RobotFileError, match=match):
        from_urdf(text, naming="joints")
    assert from_urdf(text).dof == 2   # numbered, the same file reads


def test_a_bad_naming_is_refused_before_reading():
    with pytest.raises(RobotFileError, match="naming must be 'numbered' or 'joints', not 'links'"):
        from_urdf("not even xml", naming="links")


# ---------------------------------------------------------------------------
# link and joint names on the steps, urdf_joints
# ---------------------------------------------------------------------------

def test_every_step_keeps_its_link_and_joint_name():
    arm = from_urdf(ARM)
    assert [s.name for s in arm.steps] == ["base_link", "shoulder_link", "slider_link", "wrist_link", "tool0"]
    assert [s.joint_name for s in arm.steps] == ["world_joint", "shoulder_pan_joint", "slide_joint", "wrist_joint",
                                                "tool_fixed_joint"]   # before: names None but for tool0, no joints
    assert arm.base_name == "world"
    assert [arm.frame_label(i) for i in range(6)] == ["world", "base_link", "shoulder_link", "slider_link",
                                                      "wrist_link", "tool0"]
    assert [arm.frame_tex_label(i) for i in range(6)] == ["0", "1", "2", "3", "4", "tool0"]   # LaTeX keeps numbers


def test_urdf_joints_are_the_files_strings():
    arm = from_urdf(ARM)
    assert len(arm.urdf_joints) == arm.n_frames and all(isinstance(j, URDFJoint) for j in arm.urdf_joints)
    assert arm.urdf_joints[0] == URDFJoint("world_joint", "fixed", "world", "base_link", "0 0 0.1", "0 0 0", None)
    assert arm.urdf_joints[2] == URDFJoint("slide_joint", "prismatic", "shoulder_link", "slider_link", "0.2 0 0",
                                           "1.5707963267948966 0 0", "1 0 0")
    bare = from_urdf(_robot("ab", [_joint("j", "a", "b", "continuous", "")]))
    assert bare.urdf_joints == (URDFJoint("j", "continuous", "a", "b", "0 0 0", "0 0 0", "1 0 0"),)  # URDF defaults
    assert symkin.URDFJoint is URDFJoint and symkin.io.URDFJoint is URDFJoint


def test_names_survive_pickling_subs_and_simplifier_changes():
    arm = from_urdf(ARM)
    for other in (pickle.loads(pickle.dumps(arm)), arm.with_simplify(None), arm.subs({})):
        assert [s.joint_name for s in other.steps] == [s.joint_name for s in arm.steps]
        assert other.base_name == "world" and other.check_index("world") == 0 and other.check_index("tool0") == 5
    assert pickle.loads(pickle.dumps(arm)).urdf_joints == arm.urdf_joints


def test_steps_built_positionally_and_old_pickled_steps_have_no_joint_name():
    q, = coordinates("q")
    step = Step(Revolute(q), sp.ImmutableMatrix.eye(4), sp.ImmutableMatrix.eye(4), "elbow", None)
    assert step.joint_name is None and step.name == "elbow"
    old = object.__new__(Step)   # what unpickling a 0.1 step does: its __dict__ has no joint_name
    old.__dict__.update({k: v for k, v in step.__dict__.items() if k != "joint_name"})
    assert old.joint_name is None and old == step
    chain = object.__new__(symkin.SerialChain)
    chain.__setstate__({"steps": (step,), "name": "c", "parameters": {}, "simplifier": None})
    assert chain.base_name is None and chain.check_index("elbow") == 1 and chain.frame_label(0) == "0"


# ---------------------------------------------------------------------------
# frames by name
# ---------------------------------------------------------------------------

def test_a_joint_name_where_a_frame_is_taken_names_its_child_link():
    arm = from_urdf(ARM)
    with pytest.raises(FrameIndexError, match=r"^'shoulder_pan_joint' is a joint; its child link is "
                                              r"'shoulder_link' \(frame 2\)$"):
        arm.jacobian(frame="shoulder_pan_joint")
    with pytest.raises(FrameIndexError, match="'wrist_joint' is a joint; its child link is 'wrist_link'"):
        arm.point_velocity("wrist_joint", (0, 0, 1))


def test_an_unknown_frame_name_lists_the_names():
    arm = from_urdf(ARM)
    with pytest.raises(FrameIndexError, match=r"frame 'tool' is not a link of arm; its frames are 'world' \(0\), "
                                              r"'base_link' \(1\), .*'tool0' \(5\), or an index 0 … 5"):
        arm.transform("tool")
    long = from_urdf(_robot([f"l{i}" for i in range(30)], [_joint(f"j{i}", f"l{i}", f"l{i + 1}") for i in range(29)]))
    with pytest.raises(FrameIndexError, match=r"'l9' \(9\), … \(20 more\), or an index 0 … 29$") as exc:
        long.check_index("nope")
    assert len(str(exc.value)) < 300
    with pytest.raises(FrameIndexError, match="planar-3r names no frames|its frames are 'Tool' \\(4\\)"):
        planar_3r().check_index("base")


def test_a_name_two_frames_share_is_ambiguous():
    t1, t2 = coordinates("theta_1 theta_2")
    chain = symkin.SerialChain.from_dh([{"theta": t1, "name": "arm"}, {"a": 1, "theta": t2, "name": "arm"}])
    with pytest.raises(FrameIndexError, match="frame 'arm' is ambiguous: frames 1, 2 of chain"):
        chain.jacobian(frame="arm")


def test_a_dh_row_name_selects_its_frame():
    chain = planar_3r()
    assert chain.check_index("Tool") == 4 and chain.transform("Tool") == chain.transform(4)


def _program_equal(a, b):
    return a.assignments == b.assignments and sp.Matrix(a.outputs) == sp.Matrix(b.outputs) and a.frame == b.frame


#: (what, call with frames given as names, the same with indices); frames of ARM: world 0 … tool0 5
ENTRY_POINTS = [
    ("transform", lambda c, f: c.transform(f("tool0"), f("shoulder_link"))),
    ("transform-base", lambda c, f: c.transform(f("wrist_link"), f("world"))),
    ("rotation", lambda c, f: c.rotation(f("tool0"), f("slider_link"))),
    ("origin", lambda c, f: c.origin(f("wrist_link"), f("base_link"))),
    ("jacobian-frame", lambda c, f: c.jacobian(frame=f("shoulder_link")).matrix),
    ("jacobian-link", lambda c, f: c.jacobian(frame=f("tool0"), link=f("wrist_link")).matrix),
    ("jacobian-point", lambda c, f: c.jacobian(point=(0, 0, 1), link=f("slider_link")).matrix),
    ("jacobian-program", lambda c, f: c.jacobian(frame=f("slider_link"), form="program")),
    ("point_velocity", lambda c, f: c.point_velocity(f("wrist_link"), (0.1, 0, 0), frame=f("shoulder_link"))),
    ("joint_forces", lambda c, f: c.joint_forces((1, 0, 0), (0, 0, 1), frame=f("wrist_link"))),
    ("described", lambda c, f: c.link_velocities().described(f("wrist_link"), f("base_link")).v),
    ("velocities-item", lambda c, f: c.link_velocities()[f("tool0")].omega),
    ("in_frame", lambda c, f: c.link_velocities().in_frame(f("shoulder_link"))[5].v),
    ("accelerations", lambda c, f: c.link_accelerations()[f("tool0")].omega_dot),
    ("analytical_jacobian", lambda c, f: c.analytical_jacobian("ZYX", frame=f("shoulder_link")).matrix),
    ("jacobian_dot", lambda c, f: c.jacobian_dot(frame=f("shoulder_link"), link=f("wrist_link")).matrix),
    ("jacobian_dot_rates", lambda c, f: c.jacobian_dot_rates(frame=f("slider_link")).matrix),
    ("jacobian_dot-program", lambda c, f: c.jacobian_dot(frame=f("slider_link"), form="program")),
    ("hessian", lambda c, f: sp.Array(c.hessian(frame=f("shoulder_link")).array)),
    ("inverse_jacobian", lambda c, f: c.inverse_jacobian(frame=f("shoulder_link"), task=("v_x", "v_y", "omega_z")).matrix),
    ("fk_program", lambda c, f: fk_program(c, f("shoulder_link"))),
    ("twist_program", lambda c, f: twist_program(c, f("slider_link"))),
    ("jacobian_dot_program", lambda c, f: jacobian_dot_program(c, f("slider_link"))),
    ("frame_label", lambda c, f: c.frame_label(f("slider_link"))),
]


@pytest.mark.parametrize("what,call", ENTRY_POINTS, ids=[e[0] for e in ENTRY_POINTS])
def test_a_frame_by_link_name_equals_it_by_index(what, call):
    arm = from_urdf(ARM)
    index = {n: arm.check_index(n) for n in ("world", "base_link", "shoulder_link", "slider_link", "wrist_link",
                                               "tool0")}
    by_name, by_index = call(arm, lambda n: n), call(arm, lambda n: index[n])
    if hasattr(by_name, "assignments"):
        assert _program_equal(by_name, by_index)
    elif isinstance(by_name, str):
        assert by_name == by_index == "slider_link"
    else:
        assert sp.Matrix(by_name) == sp.Matrix(by_index) if not isinstance(by_name, sp.Array) else by_name == by_index


def test_inverse_velocity_by_name_is_the_same_numeric_jacobian(rng):
    arm = from_urdf(ARM)
    by_name = arm.inverse_velocity(frame="shoulder_link", backend="numpy")
    by_index = arm.inverse_velocity(frame=2, backend="numpy")
    q = rng.uniform(-1, 1, arm.dof)
    assert np.allclose(by_name.pinv(q), by_index.pinv(q), rtol=0, atol=1e-12)


def test_latex_labels_keep_numbers_for_underscored_link_names():
    arm = from_urdf(ARM)
    J = arm.jacobian(frame="shoulder_link")
    assert J.latex_label() == "{}^{2}[J]" and "shoulder" not in J._repr_latex_()
    V = arm.point_velocity("tool0", frame="slider_link")
    assert V.latex_label() == "{}^{3}\\mathbf{t}_{\\mathrm{tool0}}"


def test_a_frame_by_name_is_one_store_entry_with_its_index():
    arm = from_urdf(ARM)
    task = ("v_x", "v_y", "omega_z")
    assert arm.inverse_jacobian(frame="shoulder_link", task=task) is arm.inverse_jacobian(frame=2, task=task)
    assert arm.jacobian(frame="tool0") is arm.jacobian(frame=5) is arm.jacobian(frame=-1)


def test_a_fixed_joint_with_a_mimic_is_a_fixed_frame():
    # Talos' gripper (example-robot-data) has fixed joints carrying <mimic>: they were refused, now they are
    # the fixed frames they are, as urdfdom and Pinocchio read them
    text = """<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
      <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
      <joint name="f" type="fixed"><parent link="b"/><child link="c"/><origin xyz="0.1 0 0"/>
        <mimic joint="j" multiplier="2"/></joint></robot>"""
    chain = from_urdf(text)
    assert chain.kinds == ("R", "fixed") and chain.dof == 1
    assert chain.transform("c") == chain.transform(1) * sp.ImmutableMatrix(
        [[1, 0, 0, sp.Rational(1, 10)], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
