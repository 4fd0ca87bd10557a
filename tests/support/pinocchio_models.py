"""An independent DH -> Pinocchio model builder, shared by the tier-3 tests.

The Pinocchio model is built from the same DH numbers as symkin's chain:
the (convention, α, a, d, θ) values of each row, read from ``link.dh`` with
the published parameters substituted, go through this module's own numpy
DH→SE3 helper (not symkin's ``Link`` matrices):

* modified DH (Craig):  ``RotX(α_{i-1}) TransX(a_{i-1}) RotZ(θ_i) TransZ(d_i)``;
* standard DH:          ``RotZ(θ_i) TransZ(d_i) TransX(a_i) RotX(α_i)``.

Each step is split as ``C_pre · M(q) · C_post`` with ``M`` = RotZ(q)
(``JointModelRZ``) or TransZ(q) (``JointModelPZ``); the joint sits at
``C_post(previous) · C_pre`` in its parent joint, so for standard DH the
revolute joint lands at the pose of frame i-1 (its axis is ``ẑ_{i-1}``) and
``TransX(a) RotX(α)`` moves into the next placement. Fixed rows (tools)
only accumulate. Every symkin frame 1 … N gets an ``OP_FRAME``.
"""

import numpy as np
import sympy as sp

import pinocchio as pin  # test extra: a hard requirement, never skipped


def _rot_x(t):
    c, s = np.cos(t), np.sin(t)
    return pin.SE3(np.array([[1, 0, 0], [0, c, -s], [0, s, c]]), np.zeros(3))


def _rot_z(t):
    c, s = np.cos(t), np.sin(t)
    return pin.SE3(np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]), np.zeros(3))


def _trans_x(a):
    return pin.SE3(np.eye(3), np.array([a, 0.0, 0.0]))


def _trans_z(d):
    return pin.SE3(np.eye(3), np.array([0.0, 0.0, d]))


def dh_split(convention, alpha, a, d, theta, kind):
    """``(C_pre, C_post)`` with step = C_pre · M(q) · C_post.

    ``theta`` (R) or ``d`` (P) is the constant part only (the joint offset);
    RotZ and TransZ commute, so the z motion can be pulled out of the
    ``RotZ(θ) TransZ(d)`` pair on either side.
    """
    if convention == "modified":
        head = _rot_x(alpha) * _trans_x(a)
        if kind == "R":
            return head, _rot_z(theta) * _trans_z(d)
        if kind == "P":
            return head * _rot_z(theta), _trans_z(d)
        return head * _rot_z(theta) * _trans_z(d), None
    tail = _trans_x(a) * _rot_x(alpha)
    if kind == "R":
        return pin.SE3.Identity(), _rot_z(theta) * _trans_z(d) * tail
    if kind == "P":
        return _rot_z(theta), _trans_z(d) * tail
    return _rot_z(theta) * _trans_z(d) * tail, None


def dh_numbers(link):
    """The row's (convention, α, a, d, θ) as floats, joint variable set to 0."""
    convention, *vals = link.dh
    q = link.joint.variable
    if q is not None:
        slot = {"R": 3, "P": 2}[link.kind]   # θ for R, d for P
        assert sp.diff(vals[slot], q) == 1, f"expected variable + offset, got {vals[slot]}"
        vals = [v.subs(q, 0) if j == slot else v for j, v in enumerate(vals)]
    assert not any(sp.sympify(v).free_symbols for v in vals), f"unsubstituted DH value in {link.dh}"
    return (convention, *(float(v) for v in vals))


def build_model(chain, extra_frames=()):
    """``(model, frame_ids)``: a Pinocchio model of a numeric DH chain.

    ``frame_ids[i-1]`` is the ``OP_FRAME`` of symkin's frame i (1 … N).
    ``extra_frames`` is a sequence of ``(i, p)``: one more ``OP_FRAME`` per
    entry, at the point ``p`` fixed in frame i (coordinates of frame i);
    their ids follow, in order, at ``frame_ids[N:]``.
    """
    model = pin.Model()
    parent, placement = 0, pin.SE3.Identity()   # pose of frame i-1 in the parent joint
    frame_ids, where = [], []
    for i, link in enumerate(chain.links, start=1):
        assert link.dh is not None, f"{chain.name} row {i} is not a DH row"
        convention, alpha, a, d, theta = dh_numbers(link)
        pre, post = dh_split(convention, alpha, a, d, theta, link.kind)
        if link.kind == "fixed":
            placement = placement * pre
        else:
            jm = pin.JointModelRZ() if link.kind == "R" else pin.JointModelPZ()
            parent = model.addJoint(parent, jm, placement * pre, f"joint_{i}")
            placement = post
        frame_ids.append(model.addFrame(pin.Frame(f"frame_{i}", parent, placement, pin.FrameType.OP_FRAME)))
        where.append((parent, placement))
    for k, (i, p) in enumerate(extra_frames):
        parent, placement = where[i - 1]
        offset = pin.SE3(np.eye(3), np.asarray(p, dtype=float))
        frame_ids.append(model.addFrame(pin.Frame(f"point_{k}_in_{i}", parent, placement * offset,
                                                  pin.FrameType.OP_FRAME)))
    assert model.nq == model.nv == chain.dof
    return model, frame_ids


def build_axes_model(joints, tool):
    """``(model, tool_id)``: a Pinocchio model from the joint axes at q = 0, not from a DH table.

    The product-of-exponentials description of an arm, written from its
    published geometry: ``joints`` is a sequence of ``(kind, axis, point)``
    with kind ``"R"`` or ``"P"``, the unit ``axis`` (positive direction) and
    a ``point`` on it, both in base coordinates with every joint at 0;
    ``tool`` is ``(R, p)``, the pose of the tool frame at q = 0. Every joint
    frame is parallel to the base at q = 0 and sits at its point, so each
    joint is placed in its parent by the translation between the two points
    and moves about (R: ``JointModelRevoluteUnaligned``) or along
    (P: ``JointModelPrismaticUnaligned``) its axis. The tool is an
    ``OP_FRAME`` of the last joint.
    """
    model = pin.Model()
    parent, at = 0, np.zeros(3)
    for k, (kind, axis, point) in enumerate(joints, start=1):
        axis, point = np.asarray(axis, dtype=float), np.asarray(point, dtype=float)
        assert abs(np.linalg.norm(axis) - 1) < 1e-15, f"joint {k}: axis {axis} is not a unit vector"
        jm = {"R": pin.JointModelRevoluteUnaligned, "P": pin.JointModelPrismaticUnaligned}[kind](axis)
        parent = model.addJoint(parent, jm, pin.SE3(np.eye(3), point - at), f"joint_{k}")
        at = point
    R, p = tool
    placement = pin.SE3(np.asarray(R, dtype=float), np.asarray(p, dtype=float) - at)
    tool_id = model.addFrame(pin.Frame("tool", parent, placement, pin.FrameType.OP_FRAME))
    assert model.nq == model.nv == len(joints)
    return model, tool_id
