"""An independent Pinocchio model WITH inertias of a numeric DH chain, and random valid inertial data.

The kinematic tree is built as in :mod:`support.pinocchio_models` (the same
numpy DH→SE3 helper ``dh_split``, never symkin's matrices): each step is
``C_pre · M(q) · C_post``, the joint sits at ``C_post(previous) · C_pre`` in
its parent. Frame i is then ``joint frame · M(q) · C_post``, so

* body i (``chain.bodies[i-1]``: mass, centre of mass and inertia about it,
  components in frame i) is ``pin.Inertia(m, c, I_c)`` appended to the joint
  that moves frame i with placement ``C_post``; a body on a fixed frame goes
  to the previous joint with the accumulated placement (to the universe
  before the first joint, where it does not move);
* gravity is ``chain.gravity_vector()`` with the chain's published ``g``
  substituted;
* a DH joint value ``c q + o`` (affine coefficient ``c``) is Pinocchio's
  joint variable ``q_pin = c q`` (``o`` joins the constant placement), so
  ``q_pin = G q`` with the constant matrix ``G`` (``G[j, k]`` = coefficient
  of symkin's coordinate k in Pinocchio's joint j). Then, exactly,
  ``τ = Gᵀ τ_pin(G q, G q̇, G q̈)``, ``M = Gᵀ M_pin G``, ``C = Gᵀ C_pin G``
  (the Christoffel symbols of a linear change of coordinates transform as
  a tensor), ``g = Gᵀ g_pin``, ``h = Gᵀ h_pin``;
* rotor inertia ``N² I_a`` of symkin's coordinate k acts on ``q_k``: it is
  Pinocchio's ``armature`` of the joint driven by k, divided by ``c²``.
"""

import numpy as np
import sympy as sp

import pinocchio as pin  # test extra: a hard requirement, never skipped
from support.pinocchio_models import dh_split
from symkin import Body, Drive
from symkin.model.inertia import GRAVITY


def affine_dh_numbers(link):
    """``(convention, α, a, d, θ, c, q)``: the row's numbers with the joint's value ``c q + o`` split.

    θ (R) or d (P) holds the constant part ``o`` only; ``c`` is the
    coefficient of the coordinate ``q`` (``None`` for a fixed row).
    """
    convention, *vals = link.dh
    q, c = link.joint.variable, 0.0
    if q is not None:
        slot = {"R": 3, "P": 2}[link.kind]   # θ for R, d for P
        dv = sp.diff(vals[slot], q)
        assert not dv.free_symbols, f"not affine in {q}: {vals[slot]}"
        c = float(dv)
        vals = [v.subs(q, 0) if j == slot else v for j, v in enumerate(vals)]
    assert not any(sp.sympify(v).free_symbols for v in vals), f"unsubstituted DH value in {link.dh}"
    return (convention, *(float(v) for v in vals), c, q)


def gravity_numbers(chain):
    """``chain.gravity_vector()`` as floats, the published ``g`` (default 9.81) substituted."""
    g = next((float(v) for k, v in chain.parameters.items() if str(k) == str(GRAVITY)), 9.81)
    vec = sp.Matrix(chain.gravity_vector()).subs(GRAVITY, g)
    return np.array([float(e) for e in vec])


def _inertia(body):
    m = float(body.mass)
    if m == 0:   # a massless body may still turn with inertia (the PUMA's link 1: AKB give only its I_zz)
        I = np.array([[float(body.origin_inertia[i, j]) for j in range(3)] for i in range(3)])
        return pin.Inertia(0.0, np.zeros(3), I)
    c = np.array([float(e) for e in body.com])
    I = np.array([[float(body.inertia[i, j]) for j in range(3)] for i in range(3)])
    return pin.Inertia(m, c, I)


def build_dynamics_model(chain):
    """``(model, G)``: a Pinocchio model of a numeric DH chain with its bodies, gravity and armature.

    ``G`` (``model.nv × chain.dof``) maps symkin's coordinates to
    Pinocchio's joint variables, ``q_pin = G q`` (the identity for the
    chains whose joint values are ``q + o``).
    """
    coords = list(chain.coordinates)
    bodies = chain.bodies if chain.bodies is not None else (None,) * chain.n_frames
    drives = chain.drives or (None,) * chain.dof
    model = pin.Model()
    parent, placement = 0, pin.SE3.Identity()
    rows = []
    for i, (link, body) in enumerate(zip(chain.links, bodies), start=1):
        assert link.dh is not None, f"{chain.name} row {i} is not a DH row"
        convention, alpha, a, d, theta, c, q = affine_dh_numbers(link)
        pre, post = dh_split(convention, alpha, a, d, theta, link.kind)
        if link.kind == "fixed":
            placement = placement * pre
        else:
            jm = pin.JointModelRZ() if link.kind == "R" else pin.JointModelPZ()
            parent = model.addJoint(parent, jm, placement * pre, f"joint_{i}")
            placement = post
            rows.append((coords.index(q), c))
        if body is not None and not body.is_massless:
            model.appendBodyToJoint(parent, _inertia(body), placement)
    G = np.zeros((model.nv, chain.dof))
    for j, (k, c) in enumerate(rows):
        G[j, k] = c
    armature = np.zeros(model.nv)
    for k, drive in enumerate(drives):
        if drive is not None and drive.armature != 0:
            j = int(np.flatnonzero(G[:, k])[0])
            armature[j] = float(drive.armature) / G[j, k] ** 2
    model.armature = armature
    model.gravity.linear = gravity_numbers(chain)
    return model, G


def random_body(rng, name=None):
    """A valid random body: mass in [0.5, 5], centre of mass in a 0.3 cube, a rotated PSD inertia.

    The principal moments ``(b + c, a + c, a + b)`` of three positive
    numbers satisfy the triangle inequality; a random rotation (QR of a
    Gaussian matrix) tilts the principal axes, so every product of inertia
    is non-zero.
    """
    m = rng.uniform(0.5, 5.0)
    com = rng.uniform(-0.3, 0.3, 3)
    a, b, c = rng.uniform(0.01, 0.5, 3)
    Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    I = Q @ np.diag([b + c, a + c, a + b]) @ Q.T
    I = (I + I.T) / 2
    return Body(sp.Float(m), [sp.Float(x) for x in com], sp.Matrix(3, 3, [sp.Float(x) for x in I.ravel()]), name=name)


def random_inertia(chain, rng, gravity=None):
    """``chain.with_inertia(...)`` with a random body on every frame (fixed ones too) and random armature."""
    bodies = [random_body(rng, f"body_{i}") for i in range(1, chain.n_frames + 1)]
    drives = [Drive(rotor_inertia=sp.Float(rng.uniform(0.0, 1e-3)), gear_ratio=sp.Float(rng.uniform(1.0, 30.0)))
              for _ in range(chain.dof)]
    return chain.with_inertia(bodies, gravity=gravity, drives=drives)


def random_drives(chain, rng):
    """One drive per coordinate: random rotor inertia, gear ratio, viscous and Coulomb friction, offset."""
    return [Drive(rotor_inertia=sp.Float(rng.uniform(0.0, 1e-3)), gear_ratio=sp.Float(rng.uniform(1.0, 30.0)),
                  viscous=sp.Float(rng.uniform(0.0, 2.0)), coulomb=sp.Float(rng.uniform(0.0, 1.0)),
                  offset=sp.Float(rng.uniform(-0.5, 0.5))) for _ in range(chain.dof)]


def friction_numbers(chain, qd):
    """``F_v q̇ + F_c sign(q̇) + offset`` of the chain's drives, in numpy, batched over leading axes of ``qd``."""
    out = np.zeros_like(qd, dtype=float)
    for k, d in enumerate(chain.drives or ()):
        if d is not None:
            out[..., k] = float(d.viscous) * qd[..., k] + float(d.coulomb) * np.sign(qd[..., k]) + float(d.offset)
    return out


def random_affine_chain(n, seed, convention="modified"):
    """A random numeric DH chain: ``n`` rows, any α, revolute, prismatic and fixed rows, affine joints.

    Every moving row's value is ``c q + o`` with ``c = ±1`` or a random
    ``±[0.5, 2]`` and a random offset ``o``; about one row in six is fixed
    (possibly the first or last, and never all of them).
    """
    from symkin import SerialChain
    from symkin.core.coordinates import coordinates

    rng = np.random.default_rng(seed)
    kinds = [("fixed" if u < 0.17 else "P" if u < 0.4 else "R") for u in rng.random(n)]
    if all(k == "fixed" for k in kinds):
        kinds[0] = "R"
    m = sum(k != "fixed" for k in kinds)
    qs = coordinates(" ".join(f"q_{i}" for i in range(1, m + 1)))
    qs = list(qs) if isinstance(qs, (tuple, list)) else [qs]
    f = lambda lo, hi: sp.Float(round(float(rng.uniform(lo, hi)), 6))  # noqa: E731
    rows, k = [], 0
    for kind in kinds:
        row = {"alpha": f(-np.pi, np.pi), "a": f(0.0, 0.5) if rng.random() < 0.7 else 0,
               "d": f(-0.3, 0.3), "theta": f(-np.pi, np.pi)}
        if kind != "fixed":
            c = sp.Float(rng.choice([-1.0, 1.0]) * (1.0 if rng.random() < 0.4 else rng.uniform(0.5, 2.0)))
            slot = "theta" if kind == "R" else "d"
            row[slot] = c * qs[k] + row[slot]
            k += 1
        rows.append(row)
    return SerialChain.from_dh(rows, convention=convention, name=f"random-affine-{n}-{convention}-seed-{seed}")


def _se3(T):
    T = np.array(T, dtype=float)
    return pin.SE3(T[:3, :3], T[:3, 3])


def frames_model(chain, bodies: bool = True):
    """Pinocchio's model on symkin's own joint frames (each step's ``pre · motion · post``), and per moving joint
    ``(coordinate index, c, o)`` of ``θ = c q + o``.

    Pinocchio's coordinate is the joint value ``θ``. With ``bodies`` the
    chain's bodies ride where symkin puts them (fixed frames too); without,
    each joint carries a random inertia (for what depends on the kinematics
    only, such as the regressor's columns). Gravity: the chain's, ``g = 9.81``.
    """
    model, parent, placement, rows = pin.Model(), 0, pin.SE3.Identity(), []
    coords = list(chain.coordinates)
    carried = chain.bodies if bodies else (None,) * len(chain.steps)
    for step, body in zip(chain.steps, carried):
        j = step.joint
        if j.moves is None:
            placement = placement * _se3(step.transform())
            if body is not None:
                model.appendBodyToJoint(parent, _inertia(body), placement)
            continue
        axis = np.array(j.axis, float).ravel()
        jm = pin.JointModelRevoluteUnaligned(axis) if j.rotates else pin.JointModelPrismaticUnaligned(axis)
        parent = model.addJoint(parent, jm, placement * _se3(step.pre), f"j{len(rows) + 1}")
        if not bodies:
            model.appendBodyToJoint(parent, pin.Inertia.Random(), pin.SE3.Identity())
        rows.append((coords.index(j.driver), float(j.coefficient), float(j.value.subs(j.driver, 0))))
        placement = _se3(step.post)
        if body is not None:
            model.appendBodyToJoint(parent, _inertia(body), placement)
    model.gravity.linear = np.array(chain.gravity_vector().subs("g", 9.81), float).ravel()
    return model, rows

