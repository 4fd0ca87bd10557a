r"""Legs of parallel mechanisms: loop closure of serial legs meeting a platform.

The building blocks below :class:`symkin.parallel.mechanism.ClosedLoop` that know
nothing of it: the twist Jacobian of equations written in platform points
(:func:`platform_twist_jacobian`), the loop closure of serial legs whose tips
meet platform points (:func:`legs_loop`, the body of
:meth:`ClosedLoop.from_legs <symkin.parallel.mechanism.ClosedLoop.from_legs>`, which
receives the mechanism class), and the two small helpers the core shares
(:func:`simplify_entry`, :func:`as_coordinates`).

Examples
--------
>>> from symkin import coordinates
>>> from symkin.parallel.serial_legs import as_coordinates
>>> x, y = coordinates("x y")
>>> as_coordinates(x, "output")
(x,)
>>> as_coordinates((x, x), "output")
Traceback (most recent call last):
...
symkin.MechanismError: output variable x is listed twice
"""

from __future__ import annotations

import sympy as sp

from ..chain import SerialChain, transform
from ..core.coordinates import Coordinate
from ..errors import MechanismError
from ..spatial.rotations import euler as euler_matrix
from ..spatial.rotations import rot_z
from ..core.simplification import simplify

__all__ = ["simplify_entry", "as_coordinates", "platform_twist_jacobian", "legs_loop"]


def simplify_entry(e):
    """Simplify one expression of a loop-closure equation or Jacobian (no rate grouping)."""
    return simplify(e, group=None)


def as_coordinates(seq, role) -> tuple:
    """``seq`` (one Coordinate or a sequence) as a tuple of distinct order-0 Coordinates.

    Raises
    ------
    MechanismError
        An entry that is not a symkin Coordinate (or is a rate), or one listed twice;
        ``role`` names the variables in the message.
    """
    if isinstance(seq, Coordinate):
        seq = (seq,)
    seq = tuple(seq)
    for c in seq:
        if not isinstance(c, Coordinate) or c.order != 0:
            raise MechanismError(f"{role} variable {c!r} must be a symkin Coordinate (made by symkin.coordinates)")
    if len(set(seq)) != len(seq):
        dup = next(c for c in seq if seq.count(c) > 1)
        raise MechanismError(f"{role} variable {dup} is listed twice")
    return seq


def platform_twist_jacobian(F, points, p, R, body_points) -> sp.ImmutableMatrix:
    """``∂F/∂[v; ω]`` for equations written in placeholder platform points.

    ``F`` depends on the platform through world points ``P_i`` (the symbols
    in ``points[i]``); ``P_i = p + R b_i`` moves with ``Ṗ_i = v + ω × R b_i``,
    so ``∂F/∂t = Σ_i ∂F/∂P_i [I, -[R b_i]×]``, evaluated at ``P_i = p + R b_i``.
    """
    F = sp.Matrix(F)
    J = sp.zeros(F.rows, 6)
    rep = {}
    for P, b in zip(points, body_points):
        P = sp.Matrix(P)
        r = sp.Matrix(R) * sp.Matrix(b)
        dP = F.jacobian(P)
        skew = sp.Matrix([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
        J += dP.row_join(-dP * skew)
        rep.update({P[k]: sp.Matrix(p)[k] + r[k] for k in range(3)})
    return sp.ImmutableMatrix(J.xreplace(rep).applyfunc(simplify_entry))


def legs_loop(cls, legs, platform_points, position, actuated, orientation=(), euler="ZYX", bases=None,
              name="parallel", parameters=None, readings=None):
    """The body of :meth:`ClosedLoop.from_legs <symkin.parallel.mechanism.ClosedLoop.from_legs>`.

    ``cls`` is the mechanism class to build (called as
    ``cls(F, actuated, passive, output, name, parameters, readings, twist)``);
    the other arguments are those of ``from_legs``, documented there.
    """
    legs, pts = list(legs), [sp.Matrix(b) for b in platform_points]
    if not legs:
        raise MechanismError("from_legs needs at least one leg")
    if len(pts) != len(legs):
        raise MechanismError(f"{len(legs)} legs but {len(pts)} platform points: each leg must meet one point")
    dim = pts[0].rows
    if dim not in (2, 3) or any(b.shape != (dim, 1) for b in pts):
        raise MechanismError("platform points must all be 2-vectors (planar) or all 3-vectors (spatial)")
    p = as_coordinates(position, "position")
    if len(p) != dim:
        raise MechanismError(f"a {'planar' if dim == 2 else 'spatial'} platform needs {dim} position coordinates")
    ori = as_coordinates(orientation, "orientation")
    if dim == 2 and len(ori) not in (0, 1) or dim == 3 and len(ori) not in (0, 3):
        raise MechanismError(f"orientation must be {'() or one angle' if dim == 2 else '() or three Euler angles'}")
    if not ori:
        R = sp.eye(3)
    else:
        R = sp.Matrix(rot_z(ori[0]) if dim == 2 else euler_matrix(euler, ori))
    bases = [None] * len(legs) if bases is None else list(bases)
    if len(bases) != len(legs):
        raise MechanismError(f"{len(bases)} bases for {len(legs)} legs")
    eqs, owner, placeholders, body = [], {}, [], []
    for i, (leg, b, T) in enumerate(zip(legs, pts, bases), start=1):
        if not isinstance(leg, SerialChain):
            raise MechanismError(f"leg {i} is a {type(leg).__name__}, not a SerialChain")
        for q in leg.coordinates:
            if q in owner:
                raise MechanismError(f"coordinate {q} is in legs {owner[q]} and {i}; each joint belongs to one leg")
            owner[q] = i
        if T is None:
            T = sp.eye(4)
        else:
            T = sp.Matrix(T)
            if T.shape != (4, 4):
                T = sp.Matrix(transform(p=list(T) + [0] * (3 - len(T))))
        tip = (T * sp.Matrix.vstack(sp.Matrix(leg.origin(leg.n_frames)), sp.Matrix([1])))[:3, :]
        tip = tip.applyfunc(simplify_entry)
        b3 = sp.Matrix(list(b) + [0] * (3 - dim))
        if dim == 2 and tip[2] != 0:
            raise MechanismError(f"leg {i}'s tip leaves the plane z = 0 ({tip[2]} ≠ 0): it cannot meet "
                                 "a planar platform point")
        if not tip.atoms(Coordinate):
            raise MechanismError(f"leg {i} has no joint that moves its tip: it does not reach the platform")
        P = sp.Matrix(sp.symbols(f"_P{i}x _P{i}y _P{i}z", real=True))
        placeholders.append(P)
        body.append(b3)
        eqs += list(tip[:dim, :] - P[:dim, :])
    roles = set(p) | set(ori)
    both = [q for q in owner if q in roles]
    if both:
        raise MechanismError(f"coordinate {both[0]} is both a leg joint and a platform coordinate")
    act = as_coordinates(actuated, "actuated")
    for q in act:
        if q not in owner:
            raise MechanismError(f"actuated variable {q} is not a joint of any leg")
    passive = tuple(q for leg in legs for q in leg.coordinates if q not in act)
    pvec = sp.Matrix(list(p) + [0] * (3 - dim))
    rep = {}
    for P, b3 in zip(placeholders, body):
        r = R * b3
        rep.update({P[k]: simplify_entry(pvec[k] + r[k]) for k in range(3)})
    F = sp.Matrix(eqs)
    tw = None
    if dim == 3 and ori:
        tw = platform_twist_jacobian(F, placeholders, pvec, R, body)
    return cls(F.xreplace(rep).applyfunc(simplify_entry), act, passive, p + ori, name,
               dict(parameters or {}), dict(readings or {}), tw)
