r"""Khalil–Bennis regrouping rules: the base inertial parameters of a serial chain, symbolically.

The chain must be regular: every moving joint turns about or slides along the
``z`` axis of its frame, and the constant transform from one joint frame to
the next (fixed frames lumped, the joint's offset included) has an exact
numeric rotation (modified DH with ``α ∈ {0, ±π/2}`` and the like; lengths
may be symbols). With ``(R_j, P_j)`` that transform from frame ``j−1`` to
frame ``j`` at ``q_j = 0``, the parameters are grouped from the tip to the
base, each rule derived from a mass distribution that moves the same way
whether it is attached to link ``j`` or to link ``j−1``:

* **revolute j (general rule).** Matter on the axis ``z_j`` (inertia
  ``diag(c, c, 0)``, first moment ``(0, 0, MZ)``, mass ``M``) is symmetric
  about the axis, so turning about it changes nothing: ``YY_j`` (with
  ``XX_j``), ``MZ_j`` and ``M_j`` move into link ``j−1`` through the
  parallel-axis transform of ``(R_j, P_j)``: ``XXR_j = XX_j − YY_j`` and,
  for ``α_j = 0``, ``P_j = (a, 0, d)``, for instance
  ``ZZR_{j−1} = ZZ_{j−1} + YY_j + a² M_j``,
  ``MXR_{j−1} = MX_{j−1} + a M_j``, ``MZR_{j−1} = MZ_{j−1} + MZ_j + d M_j``.
* **prismatic j (general rule).** Link ``j`` only translates relative to
  ``j−1``: its inertia tensor about its origin enters the kinetic energy
  only as ``½ ωᵀ J ω``, so it moves into link ``j−1`` as ``R_j J R_jᵀ``.
* **near the base (particular rules).** Let ``r1`` be the first revolute
  joint and ``w`` its axis. While every revolute joint ``r1 … j`` is
  parallel to ``w`` (links ``r1 … r2−1``) the angular velocity stays along
  ``w``: of a revolute link's inertia only ``ZZR`` survives; the first
  moment of a prismatic link along ``w`` has no effect (eliminated, e.g.
  ``MXR_j = MX_j − (w_x / w_z) MZ_j``), and if it also slides along ``w``
  its in-plane first moment moves into link ``j−1``. ``MX, MY`` of a
  revolute link of that group vanish when its origin is on the line
  ``r1``, every earlier prismatic joint slides along ``w`` and gravity is
  along ``w``. Links before ``r1`` only translate: only their mass counts.
* **rotor inertia.** ``Ia_j`` groups into ``ZZR_j`` for ``j = r1`` and for
  ``j = r2`` when ``z_{r2} ⊥ w`` (their columns are ``q̈_j`` alone), and
  into ``MR_j`` for a prismatic joint ``j`` that slides across gravity and
  across every earlier prismatic joint while link ``j−1`` does not turn
  (``j < r1``) or turns about the sliding direction: a point mass at
  ``O_j`` then gains only ``½ m q̇_j²`` by riding on link ``j`` instead of
  ``j−1``, so ``MR_j = M_j + Ia_j`` and link ``j−1`` loses that point mass
  (``MR_{j−1} = M_{j−1} − Ia_j + …``).

References
----------
W. Khalil and F. Bennis, "Symbolic calculation of the base inertial
parameters of closed-loop robots", IJRR 14(2), 1995; W. Khalil and
E. Dombre, *Modeling, Identification and Control of Robots*, §9.8 and
ch. 12; M. Gautier and W. Khalil, "Direct calculation of minimum set of
inertial parameters of serial robots", IEEE TRA 6(3), 1990.
"""

from __future__ import annotations

from typing import NamedTuple

import sympy as sp

from ..errors import InputError
from ..model.inertia import STANDARD_NAMES

__all__ = ["regular_frames", "regroup"]

_IDX = {n: k for k, n in enumerate(STANDARD_NAMES)}
_IRREGULAR = "use method=\"numeric\" (a QR rank of the regressor works for any chain)"


class JointFrame(NamedTuple):
    """One moving joint: ``R``, ``P`` from the previous joint frame at ``q = 0``; ``kind`` ``"R"`` or ``"P"``."""

    kind: str
    R: sp.Matrix
    P: sp.Matrix
    driver: object


def regular_frames(chain) -> list[JointFrame]:
    """The chain's moving joint frames, or an :class:`InputError` if its structure is not regular."""
    from ..model.joints import Prismatic, Revolute

    frames, K, drivers = [], sp.eye(4), set()
    for i, step in enumerate(chain.steps):
        K = K * step.pre
        j = step.joint
        if j.moves is not None:
            if not isinstance(j, (Revolute, Prismatic)):
                raise InputError(f"step {i + 1}: a {type(j).__name__} joint is outside the Khalil–Bennis rules; "
                                 + _IRREGULAR)
            if sp.Matrix(j.axis) != sp.Matrix([0, 0, 1]):
                raise InputError(f"step {i + 1}: the joint axis is {list(j.axis)}, not z; " + _IRREGULAR)
            if j.driver in drivers:
                raise InputError(f"step {i + 1}: coordinate {j.driver} drives two joints; " + _IRREGULAR)
            drivers.add(j.driver)
            var = j.variable
            M0 = sp.Matrix(j.motion()).xreplace({var: 0}) if var is not None else sp.Matrix(j.motion())
            T = (K * M0).applyfunc(sp.simplify)
            R = T[:3, :3]
            if any(not e.is_number or e.has(sp.Float) for e in R):
                raise InputError(f"step {i + 1}: the rotation between joint frames is not exact numbers "
                                 f"({R.tolist()}); " + _IRREGULAR)
            frames.append(JointFrame("R" if j.rotates else "P", R, T[:3, 3], j.driver))
            K = sp.eye(4)
        K = K * step.post
    if not frames:
        raise InputError("the chain has no moving joint: it has no inertial parameters to regroup")
    return frames


def _cross(a, b):
    return sp.Matrix([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def moved(pi, R, p):
    r"""Standard parameters ``pi`` (10, Khalil order) of a body in frame ``b`` expressed in ``a``, ``ᵃT_b = (R, p)``.

    ``m' = m``, ``h' = R h + m p``,
    ``J' = R J Rᵀ + m (pᵀp 𝟙 − p pᵀ) + 2 pᵀh'' 𝟙 − p h''ᵀ − h'' pᵀ`` with ``h'' = R h``.
    """
    XX, XY, XZ, YY, YZ, ZZ, MX, MY, MZ, M = pi
    J = sp.Matrix([[XX, XY, XZ], [XY, YY, YZ], [XZ, YZ, ZZ]])
    h = R * sp.Matrix([MX, MY, MZ])
    p = sp.Matrix(p)
    Jp = R * J * R.T + M * ((p.T * p)[0] * sp.eye(3) - p * p.T) + 2 * (p.T * h)[0] * sp.eye(3) - p * h.T - h * p.T
    hp = h + M * p
    return [Jp[0, 0], Jp[0, 1], Jp[0, 2], Jp[1, 1], Jp[1, 2], Jp[2, 2], hp[0], hp[1], hp[2], M]


def _parallel(u, v) -> bool:
    return all(sp.simplify(e) == 0 for e in _cross(u, v))


def regroup(frames, symbols, gravity, armature=None):
    """Group ``symbols`` (per frame, the 10 standard symbols) by the rules; returns per frame the 10 grouped
    expressions (0 where a parameter is eliminated or has no effect) and the armature expressions.

    ``gravity`` is the gravity vector in {0}; ``armature`` one symbol per frame or None.
    """
    n = len(frames)
    K = [list(s) for s in symbols]
    ia = list(armature) if armature is not None else [sp.S.Zero] * n
    g = sp.Matrix(gravity)
    # the first revolute joint r1, its axis w in each frame, and the group r1 … r2−1 of links turning about w
    kinds = [f.kind for f in frames]
    r1 = kinds.index("R") if "R" in kinds else n
    w = [None] * n          # z_{r1} in frame k (k in the group)
    in_group = [False] * n
    on_axis = [False] * n   # origin of frame k on the line of axis r1
    prism_along_w = True    # every prismatic joint before k slides along w
    prism_before = [True] * n
    r2, g_along_w = n, False
    if r1 < n:
        # prismatic joints before r1 slide along w (expressed in frame r1 − 1)?
        Rb = sp.eye(3)
        dirs = []
        for k in range(r1):
            Rb = Rb * frames[k].R
            if frames[k].kind == "P":
                dirs.append(Rb[:, 2])
        Rr1 = Rb * frames[r1].R if r1 > 0 else frames[0].R
        wz0 = Rr1[:, 2]
        prism_along_w = all(_parallel(d, wz0) for d in dirs)
        w[r1], in_group[r1], on_axis[r1] = sp.Matrix([0, 0, 1]), True, True
        prism_before[r1] = prism_along_w
        for k in range(r1 + 1, n):
            fr = frames[k]
            wk = (fr.R.T * w[k - 1]).applyfunc(sp.simplify)
            if fr.kind == "R" and not _parallel(wk, sp.Matrix([0, 0, 1])):
                r2 = k
                break
            in_group[k] = True
            w[k] = wk
            # origin of k on the line r1: the previous origin on it and P_k along w_{k−1}
            on_axis[k] = on_axis[k - 1] and _parallel(fr.P, w[k - 1]) if any(e != 0 for e in fr.P) \
                else on_axis[k - 1]
            if fr.kind == "P" and not _parallel(fr.R[:, 2], w[k - 1]):
                prism_along_w = False
            prism_before[k] = prism_along_w
        g_along_w = _parallel(g, wz0)
    for j in range(n - 1, -1, -1):
        fr, Kj = frames[j], K[j]
        if fr.kind == "R":
            # general rule: matter on the axis z_j moves into link j−1
            yy, mz, m = Kj[_IDX["YY"]], Kj[_IDX["MZ"]], Kj[_IDX["M"]]
            if j > 0:
                axis = [yy, 0, 0, yy, 0, 0, 0, 0, mz, m]
                add = moved(axis, fr.R, fr.P)
                K[j - 1] = [sp.expand(a + b) for a, b in zip(K[j - 1], add)]
            Kj[_IDX["XX"]] = sp.expand(Kj[_IDX["XX"]] - yy)
            for nm in ("YY", "MZ", "M"):
                Kj[_IDX[nm]] = sp.S.Zero
            if in_group[j]:
                for nm in ("XX", "XY", "XZ", "YZ"):
                    Kj[_IDX[nm]] = sp.S.Zero
                if on_axis[j] and prism_before[j] and g_along_w:
                    Kj[_IDX["MX"]] = Kj[_IDX["MY"]] = sp.S.Zero
            if j == r1 or (j == r2 and (w_r2 := _w_at(frames, w, r2)) is not None and
                           sp.simplify(w_r2[2]) == 0):
                Kj[_IDX["ZZ"]] = sp.expand(Kj[_IDX["ZZ"]] + ia[j])
                ia[j] = sp.S.Zero
        else:
            J = Kj[:6]
            if j > 0:
                add = moved(J + [0, 0, 0, 0], fr.R, sp.zeros(3, 1))
                K[j - 1] = [sp.expand(a + b) for a, b in zip(K[j - 1], add[:6])] + K[j - 1][6:]
            for k in range(6):
                Kj[k] = sp.S.Zero
            if j < r1:
                Kj[6] = Kj[7] = Kj[8] = sp.S.Zero
            elif in_group[j]:
                wj = w[j]
                if _parallel(wj, sp.Matrix([0, 0, 1])):
                    # slides along w: MZ has no effect, the in-plane first moment rides on link j−1
                    hx, hy = Kj[6], Kj[7]
                    add = moved([0] * 6 + [hx, hy, 0, 0], fr.R, fr.P)
                    K[j - 1] = [sp.expand(a + b) for a, b in zip(K[j - 1], add)]
                    Kj[6] = Kj[7] = Kj[8] = sp.S.Zero
                elif wj[2] != 0:
                    Kj[6] = sp.expand(Kj[6] - wj[0] / wj[2] * Kj[8])
                    Kj[7] = sp.expand(Kj[7] - wj[1] / wj[2] * Kj[8])
                    Kj[8] = sp.S.Zero
                elif wj[1] != 0:
                    Kj[6] = sp.expand(Kj[6] - wj[0] / wj[1] * Kj[7])
                    Kj[7] = sp.S.Zero
                else:
                    Kj[6] = sp.S.Zero
            if ia[j] != 0 and _slides_alone(frames, j, r1, in_group, w, g):
                # a point mass at O_j on link j moves as one on link j−1 plus ½ m q̇_j²: Ia_j's column
                Kj[9] = sp.expand(Kj[9] + ia[j])
                if j > 0:
                    add = moved([0] * 9 + [-ia[j]], fr.R, fr.P)
                    K[j - 1] = [sp.expand(a + b) for a, b in zip(K[j - 1], add)]
                ia[j] = sp.S.Zero
        K[j] = Kj
    return K, ia


def _w_at(frames, w, r2):
    """The axis ``w`` of r1 expressed in frame ``r2`` (before its joint turns), or None without a group."""
    if r2 >= len(frames) or w[r2 - 1] is None:
        return None
    return (frames[r2].R.T * w[r2 - 1]).applyfunc(sp.simplify)


def _slides_alone(frames, j, r1, in_group, w, g) -> bool:
    """Whether prismatic joint ``j`` slides across gravity, across every earlier prismatic joint and with link
    ``j−1`` not turning (``j < r1``) or turning about the sliding direction: then ``½ m q̇_j²`` is all a point mass
    gains by riding on link ``j`` rather than on ``j−1``, and ``Ia_j`` groups with ``M_j``."""
    Rb, dirs = sp.eye(3), []
    for k in range(min(j, r1) + 1 if j < r1 else r1 + 1):
        Rb = Rb * frames[k].R
        if frames[k].kind == "P" and k < j:
            dirs.append(Rb[:, 2])
    if j < r1:
        zj = Rb[:, 2]
        return all(sp.simplify((d.T * zj)[0]) == 0 for d in dirs + [g])
    if not in_group[j] or not _parallel(frames[j].R[:, 2], w[j - 1]):
        return False
    wz0 = Rb[:, 2]      # z_{r1} in {0}
    if any(sp.simplify((d.T * wz0)[0]) != 0 for d in dirs + [g]):
        return False
    return all(sp.simplify((frames[k].R[:, 2].T * w[k - 1])[0]) == 0
               for k in range(r1 + 1, j) if frames[k].kind == "P")
