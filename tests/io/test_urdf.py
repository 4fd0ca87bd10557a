"""URDF files: mimic joints, tips, hostile files, realistic files against numpy and Pinocchio.

The reference for the realistic files (``data/arm7_adaptive_gripper.urdf``,
``data/torso_dual_arm.urdf``) is this module's own reading of the XML: the
numbers go through ``float`` and a numpy 4×4 product
``Π origin(xyz, rpy) · motion(axis, q)`` along the path from the root to the
tip, a mimic joint moving by ``multiplier · q + offset``. Pinocchio reads the
same text (``buildModelFromXML(..., mimic=True)``); for a snapped chain (the
default, ``snap=True``) it reads the text with the snapped angles written out
in full precision.

Every ``data/hostile/*.urdf`` is loaded in a child process (a timeout, an
address-space limit) and must be refused with a one-line RobotFileError
within seconds; :data:`HOSTILE` says which message each one gets.
"""

import json
import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache

import numpy as np
import pinocchio as pin  # test extra: a hard requirement, never skipped
import pytest
import sympy as sp

from symkin.io import robot_file as robotfile
from symkin.io.grammar import MAX_FILE_BYTES, RobotFileError
from symkin.io.urdf import MAX_JOINTS, MAX_XML_DEPTH, SNAP_TOL, from_urdf
from support import DATA, FD_STEP, FD_TOL
from support import chain_path

pytestmark = pytest.mark.numeric

DATA = os.path.join(DATA)
ARM = os.path.join(DATA, "arm7_adaptive_gripper.urdf")
TORSO = os.path.join(DATA, "torso_dual_arm.urdf")
#: Agreement with the numpy product and with Pinocchio.
TOL = 1e-9
N_SAMPLES = 20


# ---------------------------------------------------------------------------
# The test's own reading of a URDF (float numbers, numpy products)
# ---------------------------------------------------------------------------

def _vec(text):
    return np.array([float(x) for x in text.split()])


def _snap(x, tol):
    """The multiple of pi/4 within ``tol`` of ``x``, else ``x`` (the rule from_urdf documents)."""
    k = round(x / math.pi * 4)
    return k * math.pi / 4 if abs(x - k * math.pi / 4) <= tol else x


def _joints(text, snap_tol=None):
    """name -> dict(type, parent, child, xyz, rpy, axis, mimic) with float numbers."""
    out = {}
    for j in ET.fromstring(text).findall("joint"):
        o, a, m = j.find("origin"), j.find("axis"), j.find("mimic")
        rpy = _vec(o.get("rpy", "0 0 0")) if o is not None else np.zeros(3)
        mimic = None if m is None else [m.get("joint"), float(m.get("multiplier", 1)), float(m.get("offset", 0))]
        if snap_tol is not None:
            rpy = np.array([_snap(x, snap_tol) for x in rpy])
            if mimic and j.get("type") != "prismatic":
                mimic[2] = _snap(mimic[2], snap_tol)
        out[j.get("name")] = dict(
            type=j.get("type"), parent=j.find("parent").get("link"), child=j.find("child").get("link"),
            xyz=_vec(o.get("xyz", "0 0 0")) if o is not None else np.zeros(3), rpy=rpy,
            axis=_vec(a.get("xyz")) if a is not None else np.array([1.0, 0, 0]), mimic=mimic)
    return out




def _drivers(J, path):
    """The URDF joint behind each symkin coordinate, and the coordinate names symkin should give."""
    own = [jn for jn in path if J[jn]["type"] != "fixed" and J[jn]["mimic"] is None]
    names, out = [], []
    for jn in path:
        src = jn if J[jn]["mimic"] is None else J[jn]["mimic"][0]
        if J[jn]["type"] == "fixed" or src in out or (src != jn and src in own):
            continue
        out.append(src)   # numbered over the coordinates, not over all joints (issue 25.1)
        names.append(("d_" if J[src]["type"] == "prismatic" else "theta_") + str(len(names) + 1))
    return out, names


def _rot(axis, t):
    k = axis / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K


def _rpy(r, p, y):
    return _rot(np.array([0, 0, 1.0]), y) @ _rot(np.array([0, 1.0, 0]), p) @ _rot(np.array([1.0, 0, 0]), r)


def _fk(J, path, values):
    """Numpy 4×4 product along ``path``; ``values`` maps driving joint names to q."""
    T = np.eye(4)
    for jn in path:
        j = J[jn]
        A = np.eye(4)
        A[:3, :3], A[:3, 3] = _rpy(*j["rpy"]), j["xyz"]
        M = np.eye(4)
        if j["type"] != "fixed":
            src, mult, off = j["mimic"] or (jn, 1.0, 0.0)
            q = mult * values[src] + off
            if j["type"] == "prismatic":
                M[:3, 3] = j["axis"] / np.linalg.norm(j["axis"]) * q
            else:
                M[:3, :3] = _rot(j["axis"], q)
        T = T @ A @ M
    return T


def _snapped_text(text, tol):
    """The URDF with every snapped angle written in full precision (for Pinocchio)."""
    root = ET.fromstring(text)
    for j in root.findall("joint"):
        o, m = j.find("origin"), j.find("mimic")
        if o is not None and o.get("rpy"):
            o.set("rpy", " ".join(repr(float(_snap(x, tol))) for x in _vec(o.get("rpy"))))
        if m is not None and j.get("type") != "prismatic":
            m.set("offset", repr(float(_snap(float(m.get("offset", 0)), tol))))
    return ET.tostring(root, encoding="unicode")


# ---------------------------------------------------------------------------
# Cases: (file, tip, snapped, Jacobian too, symkin's simplifier on)
# ---------------------------------------------------------------------------

CASES = [
    (ARM, "tcp", False, False, False),
    (ARM, "tcp", True, True, False),
    (ARM, "link_4", False, True, False),
    (ARM, "camera_link", True, True, True),
    (ARM, "left_fingertip", False, False, False),
    (ARM, "left_fingertip", True, True, False),    # mimic on the chain: no column of its own
    (ARM, "right_fingertip", True, True, False),   # mimicked joint off the chain: the mimic carries it
    (TORSO, "l_tool", False, True, True),          # telescoping lift: prismatic mimic on the chain
    (TORSO, "l_tool", True, True, True),
    (TORSO, "l_finger_mirror", False, True, True),
    (TORSO, "r_finger", True, True, True),
    (TORSO, "r_tool", False, True, True),
    (TORSO, "head_link", False, True, True),
]
IDS = [f"{os.path.basename(f)[:5]}-{tip}-{'snap' if s else 'raw'}" for f, tip, s, _, _ in CASES]


class _Case:
    def __init__(self, path, tip, snap, with_j, simplified):
        text = open(path).read()
        self.snap, self.with_j = snap, with_j
        self.J = _joints(text, SNAP_TOL if snap else None)
        self.path = chain_path(self.J, tip)
        self.drivers, self.names = _drivers(self.J, self.path)
        chain = from_urdf(path, snap=snap, tip=tip)
        self.chain = chain if simplified else chain.with_simplify(None)
        q = list(self.chain.coordinates)
        self.fk = sp.lambdify([q], self.chain.transform(self.chain.n_frames), "numpy", cse=True)
        self.jac = sp.lambdify([q], self.chain.jacobian(form="closed").matrix, "numpy", cse=True) if with_j else None
        self.model = pin.buildModelFromXML(_snapped_text(text, SNAP_TOL) if snap else text, mimic=True)
        self.data = self.model.createData()
        self.frame = self.model.getFrameId(tip)

    def reference(self, q):
        return _fk(self.J, self.path, dict(zip(self.drivers, q)))

    def pinocchio(self, q):
        m, d = self.model, self.data
        qp = pin.neutral(m)
        for name, v in zip(self.drivers, q):
            jm = m.joints[m.getJointId(name)]
            qp[jm.idx_q:jm.idx_q + jm.nq] = (np.cos(v), np.sin(v)) if jm.nq == 2 else v   # continuous: (cos, sin)
        pin.forwardKinematics(m, d, qp)
        pin.updateFramePlacements(m, d)
        Jp = pin.computeFrameJacobian(m, d, qp, self.frame, pin.LOCAL_WORLD_ALIGNED)
        cols = [m.joints[m.getJointId(n)].idx_v for n in self.drivers]
        return d.oMf[self.frame].homogeneous, Jp[:, cols]


@lru_cache(maxsize=None)
def _case(i):
    return _Case(*CASES[i])


@pytest.mark.slow  # long derivations: the realistic files (a 7-axis arm with a gripper, a dual-arm torso)
@pytest.mark.parametrize("i", range(len(CASES)), ids=IDS)
def test_realistic_fk_matches_numpy_product(i, rng):
    c = _case(i)
    assert [str(q) for q in c.chain.coordinates] == c.names
    for q in rng.uniform(-np.pi, np.pi, (N_SAMPLES, c.chain.dof)):
        assert np.allclose(c.fk(q), c.reference(q), rtol=0, atol=TOL)


@pytest.mark.peer
@pytest.mark.slow
@pytest.mark.parametrize("i", range(len(CASES)), ids=IDS)
def test_realistic_fk_and_jacobian_match_pinocchio(i, rng):
    c = _case(i)
    for q in rng.uniform(-np.pi, np.pi, (N_SAMPLES, c.chain.dof)):
        T, Jp = c.pinocchio(q)
        assert np.allclose(c.fk(q), T, rtol=0, atol=TOL)
        if c.with_j:
            assert np.allclose(np.asarray(c.jac(q), float), Jp, rtol=0, atol=TOL)


def _fd_jacobian(f, q, h=FD_STEP):
    """[v; ω] columns by central differences of a 4×4 pose function."""
    cols = []
    R = f(q)[:3, :3]
    for k in range(len(q)):
        e = np.zeros(len(q))
        e[k] = h
        dT = (f(q + e) - f(q - e)) / (2 * h)
        W = dT[:3, :3] @ R.T
        cols.append(np.concatenate([dT[:3, 3], [W[2, 1], W[0, 2], W[1, 0]]]))
    return np.array(cols).T


@pytest.mark.slow  # long derivations: the realistic files (a 7-axis arm with a gripper, a dual-arm torso)
@pytest.mark.parametrize("i", [i for i, c in enumerate(CASES) if c[3] and c[1] in ("left_fingertip", "right_fingertip",
                                                                                     "l_tool", "l_finger_mirror")],
                         ids=lambda i: IDS[i])
def test_mimic_jacobian_is_the_derivative_of_fk(i, rng):
    c = _case(i)
    for q in rng.uniform(-np.pi, np.pi, (5, c.chain.dof)):
        assert np.allclose(np.asarray(c.jac(q), float), _fd_jacobian(c.reference, q), rtol=0, atol=FD_TOL)


# ---------------------------------------------------------------------------
# Mimic joints against the same file with the mimic dropped
# ---------------------------------------------------------------------------

def _without_mimic(text):
    root = ET.fromstring(text)
    for j in root.findall("joint"):
        for m in j.findall("mimic"):
            j.remove(m)
    return ET.tostring(root, encoding="unicode")


@pytest.mark.slow  # long derivations: the realistic files (a 7-axis arm with a gripper, a dual-arm torso)
@pytest.mark.parametrize("path,tip", [(ARM, "left_fingertip"), (TORSO, "l_tool"), (TORSO, "l_finger_mirror")])
def test_mimic_is_the_independent_chain_with_the_angle_substituted(path, tip, rng):
    text = open(path).read()
    # named after the joints: the same joint has the same symbol in both files (numbers shift without the mimics)
    mim = from_urdf(text, tip=tip, naming="joints").with_simplify(None)
    ind = from_urdf(_without_mimic(text), tip=tip, naming="joints").with_simplify(None)
    J = _joints(text, SNAP_TOL)
    steps = chain_path(J, tip)
    on_chain = [jn for jn in steps if J[jn]["mimic"] and J[jn]["mimic"][0] in steps]
    assert on_chain and mim.dof == ind.dof - len(on_chain)
    assert "mimic" in mim.kinds and mim.jacobian(form="closed").shape == (6, mim.dof)
    var = {jn: ind.links[k].joint.variable for k, jn in enumerate(steps)}
    sub = {}   # each mimic step's own coordinate in `ind`, as multiplier·q + offset of `mim`'s coordinates
    for k, jn in enumerate(steps):
        if J[jn]["mimic"]:
            src, mult, off = J[jn]["mimic"]
            step = mim.links[k].joint
            q_src = var[src] if src in steps else (step.variable or step.source)   # off the chain: carried here
            sub[var[jn]] = sp.Float(mult) * q_src + sp.Float(off)
    carried = {var[jn]: mim.links[k].joint.variable for k, jn in enumerate(steps)
               if J[jn]["mimic"] and J[jn]["mimic"][0] not in steps}   # off the chain: the source's symbol
    assert set(mim.coordinates) == {carried.get(v, v) for v in ind.coordinates} - {var[jn] for jn in on_chain}
    q, full = list(mim.coordinates), list(ind.coordinates)
    f_mim = sp.lambdify([q], mim.transform(mim.n_frames), "numpy", cse=True)
    f_sub = sp.lambdify([q], ind.transform(ind.n_frames).xreplace(sub), "numpy", cse=True)
    J_mim = sp.lambdify([q], mim.jacobian(form="closed").matrix, "numpy", cse=True)
    J_ind = sp.lambdify([full], ind.jacobian(form="closed").matrix, "numpy", cse=True)
    # chain rule: d(ind coordinate)/d(mim coordinate)
    D = np.array([[float(sp.diff(sub[v], c)) if v in sub else float(v == c) for c in q] for v in full])
    for x in rng.uniform(-np.pi, np.pi, (10, mim.dof)):
        assert np.allclose(f_mim(x), f_sub(x), rtol=0, atol=TOL)
        vals = dict(zip(q, x))
        y = [float(sub[v].xreplace(vals)) if v in sub else vals[v] for v in full]
        expect = np.asarray(J_ind(y), float) @ D
        assert np.allclose(np.asarray(J_mim(x), float), expect, rtol=0, atol=TOL)


def test_mimic_before_its_joint_and_off_the_branch():
    def joint(name, parent, child, extra=""):
        return (f'<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
                f'<origin xyz="1 0 0"/><axis xyz="0 0 1"/>{extra}</joint>')
    links = "".join(f'<link name="{n}"/>' for n in ("a", "b", "c", "d"))
    # j1 mimics j2, which comes after it on the chain
    before = from_urdf('<robot name="r"><link name="a"/><link name="b"/><link name="c"/>' + joint("j1", "a", "b", '<mimic joint="j2" multiplier="2" offset="0.5"/>')
                       + joint("j2", "b", "c") + "</robot>")
    t2, = before.coordinates
    assert before.kinds == ("mimic", "R") and str(t2) == "theta_1"   # numbered over coordinates (was theta_2)
    assert before.links[0].joint.source == t2 and before.links[0].joint.driven.angle == 2 * t2 + sp.Rational(1, 2)
    # jm mimics j1, which is on the other branch: jm carries j1's coordinate (the first number)
    off = from_urdf(f'<robot name="r">{links}' + joint("j1", "a", "b") + joint("jm", "a", "c", '<mimic joint="j1" multiplier="-1"/>')
                    + joint("j3", "c", "d") + "</robot>", tip="d")
    assert off.kinds == ("R", "R") and [str(q) for q in off.coordinates] == ["theta_1", "theta_2"]
    assert off.links[0].joint.angle == -off.coordinates[0]
    assert off.jacobian().matrix[5, :].tolist() == [[-1, 1]]


# ---------------------------------------------------------------------------
# snap, tip=, limits
# ---------------------------------------------------------------------------

def test_snap_makes_exporter_angles_exact():
    raw, snapped = from_urdf(ARM, tip="tcp", snap=False), from_urdf(ARM, tip="tcp")
    floats = lambda ch: sum(1 for link in ch.links for e in link.pre if isinstance(e, sp.Float))
    assert floats(raw) > 0 and floats(snapped) == 0       # 1.5708, -1.570796, 3.14159 all snap
    assert raw.snapped == () and len(snapped.snapped) > 0
    assert snapped.links[2].pre[:3, :3] == sp.Matrix([[-1, 0, 0], [0, 0, 1], [0, 1, 0]])   # rpy 1.5708 0 3.14159
    assert snapped.links[9].pre[0, 0] == sp.sqrt(2) / 2   # yaw 0.7853981633974483
    strict = from_urdf(ARM, tip="tcp", snap=1e-6)   # 1.5708 is 3.7e-6 from pi/2: kept; -1.570796 (3.3e-7) snaps
    assert isinstance(strict.links[2].pre[1, 1], sp.Float) and strict.links[5].pre[1, 2] == 1
    # the former keywords still work: snap_pi=True, tol=x is snap=x; snap_pi=False is snap=False
    old = from_urdf(ARM, tip="tcp", snap_pi=True, tol=1e-6)
    assert old.snapped == strict.snapped and from_urdf(ARM, tip="tcp", snap_pi=False).snapped == ()


def test_tip_is_checked_on_a_serial_file():
    ur5 = os.path.join(DATA, "ur5.urdf")
    with pytest.raises(RobotFileError, match="tip 'wrist_9_link' is not a link"):
        from_urdf(ur5, tip="wrist_9_link")
    with pytest.raises(RobotFileError, match="tip 'base_link' is the root link"):
        from_urdf(ur5, tip="base_link")
    with pytest.raises(RobotFileError, match="tip must be a link name"):
        from_urdf(ur5, tip=3)
    assert from_urdf(ur5, tip="wrist_1_link").dof == 4


def test_branch_without_tip_names_the_leaves():
    with pytest.raises(RobotFileError, match=r"pass tip= .*'camera_link'.*'tcp'") as info:
        from_urdf(ARM)
    assert "\n" not in str(info.value)
    with pytest.raises(RobotFileError, match="pass tip="):
        robotfile.load(TORSO)


def test_robotfile_keeps_from_urdf_and_load():
    assert robotfile.from_urdf is from_urdf
    assert robotfile.load(os.path.join(DATA, "ur5.urdf")).dof == 6


def test_joint_limit_is_reached_at_once():
    def serial(n):
        return ('<robot name="s">' + "".join(f'<link name="l{i}"/>' for i in range(n + 1))
                + "".join(f'<joint name="j{i}" type="revolute"><parent link="l{i}"/><child link="l{i + 1}"/>'
                          f'<axis xyz="0 0 1"/></joint>' for i in range(n)) + "</robot>")
    assert from_urdf(serial(MAX_JOINTS)).dof == MAX_JOINTS
    with pytest.raises(RobotFileError, match=f"{MAX_JOINTS + 1} joints; at most {MAX_JOINTS}"):
        from_urdf(serial(MAX_JOINTS + 1))


def test_too_large_or_too_deep_refused(tmp_path):
    big = tmp_path / "big.urdf"
    big.write_text('<robot name="r"><link name="a"/>' + "<!-- pad -->" * (MAX_FILE_BYTES // 10) + "</robot>")
    with pytest.raises(RobotFileError, match="larger than"):
        from_urdf(big)
    with pytest.raises(RobotFileError, match="larger than"):
        from_urdf(big.read_text())
    deep = '<robot name="r"><link name="a">' + "<x>" * MAX_XML_DEPTH + "</x>" * MAX_XML_DEPTH + "</link></robot>"
    with pytest.raises(RobotFileError, match=f"nested deeper than {MAX_XML_DEPTH}"):
        from_urdf(deep)


@pytest.mark.parametrize("value,msg", [("nan", "'nan' is not a finite number"), ("-inf", "not a finite number"),
                                       ("1e99999999", "out of range"), ("1e-99999999", "out of range"),
                                       ("1000001", "out of range"), ("1_0", "not a number"), ("0x1p3", "not a number")])
def test_bad_numbers_name_the_joint(value, msg):
    xml = (f'<robot name="r"><link name="a"/><link name="b"/><joint name="elbow" type="revolute"><parent link="a"/>'
           f'<child link="b"/><origin xyz="0 {value} 0"/></joint></robot>')
    with pytest.raises(RobotFileError, match=f"joint 'elbow' origin xyz: .*{msg}"):
        from_urdf(xml)


# ---------------------------------------------------------------------------
# Hostile files: each refused in a child process, within seconds, one line
# ---------------------------------------------------------------------------

HOSTILE_DIR = os.path.join(DATA, "hostile")
HOSTILE = {
    "billion_laughs.urdf": "DTD or entity",
    "external_entity.urdf": "DTD or entity",
    "parameter_entity.urdf": "DTD or entity",
    "doctype_system.urdf": "DTD or entity",
    "huge_exponent_xyz.urdf": r"joint 'j1' origin xyz: '1e99999999' is out of range",
    "tiny_exponent_rpy.urdf": r"joint 'j1' origin rpy: '1e-99999999' is out of range",
    "nan_origin.urdf": r"joint 'j1' origin xyz: 'nan' is not a finite number",
    "inf_axis.urdf": r"joint 'j1' axis: 'inf' is not a finite number",
    "out_of_range_xyz.urdf": r"joint 'j1' origin xyz: '2e6' is out of range",
    "long_number.urdf": "joint 'j1' origin xyz: a number longer than",
    "xacro_expression.urdf": r"joint 'j1' origin rpy: '\$\{pi/2\}' is not a number",
    "mimic_huge_multiplier.urdf": "joint 'j2' <mimic> multiplier: '1e400' is out of range",
    "empty_robot.urdf": "has no links: an empty <robot>",
    "xacro_unexpanded.urdf": "xacro element <xacro:include>",
    "nameless_link.urdf": "<link> number 2 has no name",
    "nameless_parent.urdf": "joint 'j1': <parent> has no link name",
    "nameless_joint.urdf": "<joint> number 1 has no name",
    "duplicate_link.urdf": "two <link> elements are named 'link1'",
    "duplicate_joint.urdf": "two <joint> elements are named 'j1'",
    "two_roots.urdf": r"2 root links \('world', 'base'\)",
    "detached_loop.urdf": "link 'c' \\(joint 'jd'\\) is not connected to the root link 'base'",
    "loop_no_root.urdf": "no root link.*loop",
    "self_joint.urdf": "joint 'j2' joins link 'link1' to itself",
    "child_of_two.urdf": "link 'b' is the child of two joints",
    "too_many_joints.urdf": f"500 joints; at most {MAX_JOINTS}",
    "too_many_links.urdf": "5000 links; at most",
    "deep_nesting.urdf": f"nested deeper than {MAX_XML_DEPTH}",
    "not_robot_root.urdf": "must be <robot>, not <html>",
    "truncated.urdf": "not well-formed",
    "empty_file.urdf": "not well-formed",
    "utf16.urdf": "not UTF-8",
    # issue 24.2: the encoding as the XML parser decides it (UTF-16 without a byte-order mark read as UTF-8 hid
    # its <!DOCTYPE, and expat expanded the entity), NUL refused
    "utf16le_entity.urdf": r"URDF is UTF-16LE text \(no byte-order mark; its first bytes are 3C 00 3F 00\)",
    "utf16be_entity.urdf": r"URDF is UTF-16BE text \(no byte-order mark; its first bytes are 00 3C 00 3F\)",
    "utf16le_bom_entity.urdf": r"URDF is UTF-16LE text \(byte-order mark FF FE\)",
    "utf16be_bom_entity.urdf": r"URDF is UTF-16BE text \(byte-order mark FE FF\)",
    "utf32le_entity.urdf": r"URDF is UTF-32LE text \(no byte-order mark; its first bytes are 3C 00 00 00\)",
    "utf32be_entity.urdf": r"URDF is UTF-32BE text \(no byte-order mark; its first bytes are 00 00 00 3C\)",
    "utf32le_bom_entity.urdf": r"URDF is UTF-32LE text \(byte-order mark FF FE 00 00\)",
    "utf32be_bom_entity.urdf": r"URDF is UTF-32BE text \(byte-order mark 00 00 FE FF\)",
    "utf16le_amplified.urdf": r"URDF is UTF-16LE text \(no byte-order mark",
    "rpy_degrees.urdf": r"rpy = .90 0 0.: 90 is larger than 2\*pi in magnitude, which looks like degrees",
    "nul_byte.urdf": r"URDF contains a NUL character \(U\+0000\) at byte 42",
    "latin1_declared.urdf": "URDF declares encoding 'ISO-8859-1' in its XML declaration, not UTF-8",
    "mimic_unknown.urdf": "joint 'j1' mimics joint 'gripper_joint', which is not defined",
    "mimic_chain.urdf": "joint 'j3' mimics 'j2', which is itself a mimic",
    "mimic_fixed.urdf": "joint 'j2' mimics the fixed joint 'j1'",
    "mimic_zero.urdf": "joint 'j2' <mimic>: multiplier 0",
    "mimic_self.urdf": "joint 'j1' mimics itself",
    "floating_joint.urdf": "joint 'j1' has type 'floating'",
    "zero_axis.urdf": "joint 'j1': joint axis has zero length",
    "wrong_count.urdf": "joint 'j1' origin xyz: expected 3 numbers",
}
#: Extra address space the child may map after its imports, and how long loading may take.
CHILD_MEMORY = 512 * 1024 * 1024
CHILD_SECONDS = 3.0

_CHILD = r"""
import json, resource, sys, time
from symkin.io.grammar import RobotFileError
from symkin.io.urdf import from_urdf
try:
    with open("/proc/self/statm") as fh:
        vm = int(fh.read().split()[0]) * resource.getpagesize()
    resource.setrlimit(resource.RLIMIT_AS, (vm + int(sys.argv[2]), vm + int(sys.argv[2])))
except OSError:
    pass
out = {}
t = time.perf_counter()
try:
    from_urdf(sys.argv[1])
    out["result"] = "accepted"
except RobotFileError as exc:
    out.update(result="refused", message=str(exc))
except BaseException as exc:
    out.update(result=type(exc).__name__, message=str(exc)[:300])
out["seconds"] = time.perf_counter() - t
print(json.dumps(out))
"""


def _hostile_files():
    return sorted(f for f in os.listdir(HOSTILE_DIR) if f.endswith(".urdf"))


def _run_child(name):
    try:
        p = subprocess.run([sys.executable, "-c", _CHILD, os.path.join(HOSTILE_DIR, name), str(CHILD_MEMORY)],
                           capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        return {"result": "timeout"}
    if p.returncode != 0 or not p.stdout.strip():
        return {"result": f"exit {p.returncode}", "message": p.stderr[-300:]}
    return json.loads(p.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def hostile_results():
    with ThreadPoolExecutor(max_workers=max(2, os.cpu_count() or 2)) as pool:
        return dict(zip(_hostile_files(), pool.map(_run_child, _hostile_files())))


def test_every_hostile_file_has_an_expected_message():
    assert set(_hostile_files()) == set(HOSTILE)


@pytest.mark.slow  # a fresh interpreter per hostile file
@pytest.mark.parametrize("name", sorted(HOSTILE))
def test_hostile_file_refused_quickly_in_one_line(name, hostile_results):
    r = hostile_results[name]
    assert r["result"] == "refused", r
    assert "\n" not in r["message"] and len(r["message"]) < 300, r["message"]
    assert r["seconds"] < CHILD_SECONDS, r
    assert re.search(HOSTILE[name], r["message"]), r["message"]


_MIMIC_STATICS = """<robot name="mimic2">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.4 0 0" rpy="1.5708 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/>
    <mimic joint="j1" multiplier="-0.5" offset="0.2"/></joint>
  <joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>"""


def test_mimic_statics_agree_with_the_jacobian(tmp_path, rng):
    """τ = Jᵀ F and the inward recursion agree on a chain with a mimic joint (its effort counts k times)."""
    import sympy as sp
    import symkin
    from symkin.io.robot_file import from_urdf

    p = tmp_path / "mimic2.urdf"
    p.write_text(_MIMIC_STATICS)
    ch = from_urdf(str(p))
    assert len(ch.coordinates) == 2
    f = sp.symbols("f_1:4", real=True)
    nm = sp.symbols("n_1:4", real=True)
    tj = ch.joint_forces(f, nm, method="jacobian")
    tp = ch.joint_forces(f, nm, method="propagation")
    fj = symkin.lambdify([ch.coordinates, f + nm], tj.matrix)
    fp = symkin.lambdify([ch.coordinates, f + nm], tp.matrix)
    for _ in range(5):
        q, w = rng.uniform(-1, 1, 2), rng.uniform(-1, 1, 6)
        assert np.allclose(fj(q, w), fp(q, w), atol=1e-12)
