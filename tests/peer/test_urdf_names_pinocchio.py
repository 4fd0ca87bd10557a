"""URDF names and numbering against Pinocchio's own URDF parser (issue 25.1), on the published URDFs.

Tier 3 (a peer): for every URDF of example-robot-data and every leaf link
of it (each a chain symkin can read), symkin's coordinates are Pinocchio's
``q`` in the same order (the joint of the step carrying each coordinate,
against ``model.names``), and every frame's link name is a Pinocchio body
frame. For the fixed-base arms (and the chains picked from Baxter, Talos
and the pendulums), every frame's placement at random configurations,
asked by link name (``chain.transform("tool0")``), agrees with Pinocchio's
to 1e-9 (read with ``snap=False``: the file's numbers as written).
"""

import importlib.metadata
import xml.etree.ElementTree as ET
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from symkin import RobotFileError
from symkin.io.urdf import from_urdf

import pinocchio as pin   # test extra: a hard requirement, never skipped

pytestmark = [pytest.mark.peer, pytest.mark.slow]

PLACEMENT = 1e-9
N_SAMPLES = 3


def _files():
    dist = importlib.metadata.distribution("example-robot-data")
    return {str(f).replace("\\", "/").split("robots/", 1)[1]: Path(dist.locate_file(f))
            for f in dist.files or () if str(f).endswith(".urdf")}


FILES = _files()

#: (file, tip): the fixed-base serial arms and chains picked from larger robots, placements checked.
ARMS = [
    ("ur_description/urdf/ur3_robot.urdf", "tool0"),
    ("ur_description/urdf/ur5_robot.urdf", "tool0"),
    ("ur_description/urdf/ur10_robot.urdf", "tool0"),
    ("ur_description/urdf/ur5_gripper.urdf", "tool0"),
    ("panda_description/urdf/panda.urdf", "panda_hand_tcp"),
    ("panda_description/urdf/panda.urdf", "panda_leftfinger"),
    ("xarm_description/urdf/xarm7.urdf", "link_eef"),
    ("kinova_description/robots/kinova.urdf", "j2s6s200_link_finger_tip_1"),
    ("z1_description/urdf/z1.urdf", None),
    ("so_arm_description/urdf/so100.urdf", None),
    ("so_arm_description/urdf/so101.urdf", "gripper_frame_link"),
    ("baxter_description/urdf/baxter.urdf", "left_gripper"),
    ("talos_data/robots/talos_left_arm.urdf", "arm_left_7_link"),
    ("double_pendulum_description/urdf/double_pendulum.urdf", None),
    ("double_pendulum_description/urdf/double_pendulum_continuous.urdf", None),
    ("double_pendulum_description/urdf/double_pendulum_simple.urdf", None),
]


def _path(rel):
    assert rel in FILES, f"example-robot-data ships no {rel!r}"
    return FILES[rel]


@lru_cache(maxsize=None)
def _model(path):
    return pin.buildModelFromXML(Path(path).read_text())


def _leaves(path):
    root = ET.parse(path).getroot()
    parents = {j.find("parent").get("link") for j in root.findall("joint")}
    return [link.get("name") for link in root.findall("link") if link.get("name") not in parents and root.findall("joint")]


def _carriers(chain):
    """The joint names of the steps that carry a coordinate, in symkin's order."""
    return [s.joint_name for s in chain.steps if s.joint.variable is not None]


def _check_names(chain, model):
    on_chain = {s.joint_name for s in chain.steps}
    assert _carriers(chain) == [n for n in model.names[1:] if n in set(_carriers(chain))]
    assert [n for n in model.names[1:] if n in on_chain] == [j.name for j in chain.urdf_joints if j.type != "fixed"]
    assert len(_carriers(chain)) == chain.dof
    for i in range(chain.n_frames + 1):
        assert model.existFrame(chain.frame_label(i), pin.BODY), (chain.name, i, chain.frame_label(i))
    assert chain.frame_label(0) == chain.base_name and chain.frame_label(chain.n_frames) == chain.steps[-1].name


@pytest.mark.parametrize("rel", sorted(FILES), ids=[k.split("/")[-1][:-5] for k in sorted(FILES)])
def test_every_published_chain_numbers_its_coordinates_in_pinocchios_order(rel):
    path = FILES[rel]
    leaves = _leaves(path)
    if not leaves:   # ur3.urdf is an empty <robot>, quadrotor_base a single link: nothing else may have none
        assert rel.split("/")[-1] in {"ur3.urdf", "quadrotor_base.urdf"}, rel
        return
    model, read = _model(str(path)), 0
    for leaf in leaves:
        try:
            chain = from_urdf(path, tip=leaf)
        except RobotFileError as exc:   # a mimic of an undefined joint, a second root link
            assert "mimic" in str(exc) or "root link" in str(exc), (leaf, exc)
            continue
        read += 1
        _check_names(chain, model)
        assert [str(q) for q in chain.coordinates] == [f"{'theta' if s.joint.rotates else 'd'}_{k}" for k, s in
                                                       enumerate((s for s in chain.steps if s.joint.variable is not None),
                                                                 start=1)]
    assert read, rel


def _pinocchio_q(model, chain, values):
    """Pinocchio's ``q`` for symkin's coordinate values: every moving step's joint value, continuous as (cos, sin)."""
    q = pin.neutral(model)
    subs = dict(zip(chain.coordinates, values))
    for step in chain.steps:
        if step.joint.value is None:
            continue
        jm = model.joints[model.getJointId(step.joint_name)]
        v = float(step.joint.value.xreplace(subs))   # a mimic step: its multiplier and offset of the source
        q[jm.idx_q:jm.idx_q + jm.nq] = (np.cos(v), np.sin(v)) if jm.nq == 2 else v
    return q


@pytest.mark.parametrize("rel,tip", ARMS, ids=[f"{r.split('/')[-1][:-5]}-{t}" for r, t in ARMS])
def test_every_frame_by_link_name_is_pinocchios_frame(rel, tip, rng):
    path = _path(rel)
    chain = from_urdf(path, tip=tip, snap=False)
    model = _model(str(path))
    data = model.createData()
    _check_names(chain, model)
    raw = chain.with_simplify(None)
    names = [chain.frame_label(i) for i in range(chain.n_frames + 1)]
    poses = sp.lambdify([list(raw.coordinates)], [raw.transform(n) for n in names], "numpy", cse=True)
    for values in rng.uniform(-np.pi, np.pi, (N_SAMPLES, chain.dof)):
        pin.framesForwardKinematics(model, data, _pinocchio_q(model, chain, values))
        for name, T in zip(names, poses(values)):
            expected = data.oMf[model.getFrameId(name, pin.BODY)].homogeneous
            assert np.allclose(np.array(T, dtype=float), expected, rtol=0, atol=PLACEMENT), (rel, name)


def test_pinocchio_numbers_a_world_joint_arm_from_1():
    chain = from_urdf(_path("ur_description/urdf/ur5_robot.urdf"), tip="tool0")
    assert chain.steps[0].joint_name == "world_joint" and chain.steps[0].kind == "fixed"
    assert [str(q) for q in chain.coordinates] == [f"theta_{k}" for k in range(1, 7)]   # before: theta_2 … theta_7
    assert _carriers(chain) == ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                                "wrist_2_joint", "wrist_3_joint"] == list(_model(str(_path(
                                    "ur_description/urdf/ur5_robot.urdf"))).names[1:])
