"""The propagation behind the program form: named quantities link by link, parallel axes merged.

:class:`Walk` goes down a chain keeping each frame as a named rotation
times a pending rotation about one axis (so rotations about parallel axes
are summed as angles before anything is named), and :func:`columns` builds
the Jacobian's columns from it, from the tip backwards. :mod:`symkin.core.program`
and :mod:`symkin.kinematics.program_builders` wrap the results as :class:`symkin.Program` values;
nothing here is public API (the names without an underscore are shared within symkin).

References
----------
Ghosal, lecture 19, eqs. 13-16; Khalil and Kleinfinger (customised symbolic models).
"""

from __future__ import annotations

from typing import NamedTuple

import sympy as sp

from ..core.coordinates import Coordinate
from ..spatial.rotations import rot
from ..errors import InputError
from ..model.form import constant_trig


def fold(e):
    """``cos(3927/2500)`` → a 30-digit float, so the products it enters fold as the propagation goes.

    In an entry that is inexact already (it holds a float), constant
    radicals are folded too (``0.6 + 0.0005·sqrt(429365)``, from an axis
    normalised exactly inside a decimal rotation): kept symbolic, every
    product they enter carries them along and the program grows tenfold.
    """
    e = sp.sympify(e)
    rep = {f: f.evalf(30) for f in constant_trig(e)}
    if e.has(sp.Float):
        rep.update({p: p.evalf(30) for p in e.atoms(sp.Pow) if p.is_number and not p.is_Rational})
    return e.xreplace(rep) if rep else e


class Builder:
    """Names intermediates as they are made; atoms and ±atom are not named (they cost nothing)."""

    def __init__(self, taken):
        self.assignments = []
        self.taken = {str(s) for s in taken}
        self.known = {}  # expression -> its name: a quantity met twice (two joints on one axis) is named once

    def name(self, expr, hint: str):
        expr = sp.sympify(expr)
        if expr.is_Atom or (expr.is_Mul and len(expr.args) == 2 and expr.args[0] in (-1, 1)
                            and expr.args[1].is_Atom):
            return expr
        if expr in self.known:
            return self.known[expr]
        if -expr in self.known:
            return -self.known[-expr]
        base, k = hint, 1
        while hint in self.taken:
            k += 1
            hint = f"{base}_{k}"
        self.taken.add(hint)
        s = sp.Symbol(hint, real=True)
        self.assignments.append((s, expr))
        self.known[expr] = s
        return s


def trig_names(b, expr, cache):
    """Name ``cos``/``sin`` of coordinate arguments in ``expr`` (``c_3``, ``s_3``), once each."""
    rep = {}
    for f in expr.atoms(sp.cos, sp.sin):
        if not f.args[0].atoms(Coordinate):
            continue
        if f not in cache:
            coords = sorted(f.args[0].atoms(Coordinate), key=sp.default_sort_key)
            idx = "".join(_index(c) for c in coords)
            cache[f] = b.name(f, ("c_" if isinstance(f, sp.cos) else "s_") + idx)
        rep[f] = cache[f]
    return expr.xreplace(rep) if rep else expr


def _index(c):
    name = c.base_name if hasattr(c, "base_name") else c.name
    return name.split("_", 1)[1] if "_" in name else name


class _Axis(NamedTuple):
    """One moving joint met by the walk (mimic joints included: one axis each)."""

    rotates: bool      # turns about z (else slides along it)
    driver: Coordinate  # the coordinate whose rate moves it
    coefficient: sp.Expr  # ∂value/∂driver (the joint hook): its rate is coefficient · driver rate
    z: sp.Matrix       # the axis in {0}, named
    where: tuple | None  # (group, u, axis in the group's axes) of a point on a rotary axis
    frame: int         # the frame whose step holds it


def axis_map(chain, axes):
    r"""``E`` (axes × coordinates): ``E[a, k] = ∂θ_a/∂q_k``, so that ``J_q = J_θ E`` and ``θ̇ = E q̇``.

    ``J_θ`` is the Jacobian with one unit-rate column per moving joint; a
    joint ``θ = c q + o`` (a DH ``θ = -q``, a URDF ``<mimic>`` with its
    multiplier) enters its coordinate's column ``c`` times, through the
    joint's own :attr:`~symkin.model.joints.Joint.coefficient` hook.
    """
    coords = list(chain.coordinates)
    E = sp.zeros(len(axes), len(coords))
    for a, ax in enumerate(axes):
        E[a, coords.index(ax.driver)] += ax.coefficient
    return E


def _parallel(u, a) -> int:
    """+1 if ``u == a``, -1 if ``u == -a``, 0 otherwise (exactly; symbolic entries must cancel)."""
    for sign in (1, -1):
        if all(sp.expand(u[k] - sign * a[k]) == 0 for k in range(3)):
            return sign
    return 0


class Walk:
    r"""Base-frame kinematics link by link, with rotations about one axis merged before they are named.

    The chain is cut into *groups*. Within a group the rotation of the
    current frame is ``B · R(a, φ) · C``: ``B`` the group's named rotation
    (entries are symbols), ``R(a, φ)`` a pending rotation about the constant
    axis ``a`` by an angle sum ``φ`` and ``C`` a pending constant rotation;
    a point is ``P_g + B u`` with ``u`` an offset in ``B``'s axes. A joint
    whose axis is ``±a`` (parallel axes: planar groups, ``α = 0`` or ``±π``
    between them) adds ``±q`` to ``φ`` -- so ``c_{23} = cos(q_2 + q_3)`` is
    named once, as a hand derivation writes it, instead of a 3 × 3 product
    -- and offsets along a group collect (``d_6 + d_7 + q_7``) before they
    are rotated. Any other rotary joint closes the group: ``B R(a, φ) C``
    is named (the entries ``r_{i,jk}``) and starts the next one.

    Points are named only where asked for (FK, another frame). The Jacobian
    needs none: :func:`jacobian_program` sums the vectors from each axis to
    the tip backwards in the groups' own axes.
    """

    def __init__(self, chain, progress=None, max_ops=None):
        self.chain = chain
        self.b = Builder(set().union(*[l.transform().free_symbols for l in chain.steps]) if chain.steps else set())
        self.trig = {}
        self.trig_symbols = set()
        self.groups = []  # closed groups: (B, u at the end)
        self.B = sp.eye(3)
        self.pending = (sp.eye(3), None, sp.S.Zero, sp.eye(3))  # (C1, e, φ, C2): C1 R(e, φ) C2
        self.u = sp.zeros(3, 1)
        self.states = [self._state()]
        self.axes = []  # one _Axis per moving joint, in chain order
        self._frames, self._deltas, self._starts = {}, {}, {0: sp.zeros(3, 1)}
        n = len(chain.steps)
        for i, link in enumerate(chain.steps, start=1):
            if progress is not None:
                progress(i - 1, n)
            self._link(i, link)
            self.states.append(self._state())
            if max_ops is not None:
                ops = sum(sp.count_ops(e) for _, e in self.b.assignments)
                if ops > max_ops:
                    raise InputError(f"{chain.name}: the program passes max_ops={max_ops} operations at link {i}")
        if progress is not None:
            progress(n, n)

    # -- the pending rotation -------------------------------------------
    def _state(self):
        return (len(self.groups), self.B, self.pending, self.u)

    def _M(self, pending=None):
        """``C_1 R(e, φ) C_2`` with the sine and cosine of ``φ`` named."""
        C1, e, phi, C2 = self.pending if pending is None else pending
        if e is None:
            return C1
        R = rot(e, phi).applyfunc(lambda x: trig_names(self.b, x, self.trig))
        self.trig_symbols.update(self.trig.values())
        return (C1 * R * C2).applyfunc(sp.expand)

    def _collect(self, e):
        """``a_6 c_6 + a_8 c_6 + d_7 + d_9`` as ``c_6 (a_6 + a_8) + d_7 + d_9``: lengths summed before they are rotated."""
        e = sp.expand(e)
        syms = sorted(e.free_symbols & self.trig_symbols, key=sp.default_sort_key)
        return sp.collect(e, syms) if syms else e

    def _rotate(self, B, u):
        """``B u`` (``u`` collected first), not expanded."""
        return B * u.applyfunc(self._collect)

    def _flush(self, hint):
        """Close the group: name ``B R(a, φ) C`` as the next group's ``B``."""
        if self.pending[1] is None and self.pending[0] == sp.eye(3):
            return
        M = self._M()
        R = (self.B * M).applyfunc(sp.expand)
        self.groups.append((self.B, self.u, M))
        self.B = sp.Matrix(3, 3, [self.b.name(R[r, c], f"r_{hint}_{r + 1}{c + 1}") for r in range(3) for c in range(3)])
        self.pending, self.u = (sp.eye(3), None, sp.S.Zero, sp.eye(3)), sp.zeros(3, 1)

    def _constant(self, T):
        T = T.applyfunc(fold)
        t = T[:3, 3]
        if any(e != 0 for e in t):
            self.u = (self.u + self._M() * t).applyfunc(sp.expand)
        C1, e, phi, C2 = self.pending
        if e is None:
            self.pending = ((C1 * T[:3, :3]).applyfunc(sp.expand), e, phi, C2)
        else:
            self.pending = (C1, e, phi, (C2 * T[:3, :3]).applyfunc(sp.expand))

    def _link(self, i, link):
        joint = link.joint
        if joint.rotates:
            axis = sp.Matrix(joint.axis)
            C1, e, phi, C2 = self.pending
            after = (C2 * link.pre[:3, :3].applyfunc(fold) * axis).applyfunc(sp.expand)
            sign = 0 if e is None else _parallel(after, e)  # the joint turns about the pending axis: merge
            if e is not None and not sign:
                self._flush(i - 1)  # names {0}_{i-1}[R]
            self._constant(link.pre)
            C1, e, phi, C2 = self.pending
            if sign:
                self.pending = (C1, e, phi + sign * joint.value, C2)
            else:
                self.pending = (C1, axis, joint.value, sp.eye(3))
            zb = (C1 * self.pending[3] * axis).applyfunc(sp.expand)  # the axis in B's axes
            z = (self.B * zb).applyfunc(sp.expand)
            z = sp.Matrix([self.b.name(z[k], f"z_{i}_{'xyz'[k]}") for k in range(3)])
            self.axes.append(_Axis(True, joint.driver, joint.coefficient, z, (len(self.groups), self.u, zb), i))
            self._constant(link.post)
            return
        self._constant(link.pre)
        if joint.translates:
            Me = self._M() * sp.Matrix(joint.axis)
            z = (self.B * Me).applyfunc(sp.expand)
            z = sp.Matrix([self.b.name(z[k], f"z_{i}_{'xyz'[k]}") for k in range(3)])
            self.u = (self.u + Me * joint.value).applyfunc(sp.expand)
            self.axes.append(_Axis(False, joint.driver, joint.coefficient, z, None, i))
        self._constant(link.post)

    # -- points and frames on demand ---------------------------------------
    def _group(self, g):
        """``(B, u at the end, M)`` of group ``g`` (the open last group: its ``M`` is None)."""
        return self.groups[g] if g < len(self.groups) else (self.B, self.u, None)

    def delta(self, g):
        r"""``δ_g = B_g u_g``: the displacement across closed group ``g`` in {0}, named."""
        if g not in self._deltas:
            d = self._rotate(*self.groups[g][:2])
            self._deltas[g] = sp.Matrix([self.b.name(d[k], f"delta_{g + 1}_{'xyz'[k]}") for k in range(3)])
        return self._deltas[g]

    def tip(self, j=None):
        """``(g, u)`` of frame ``j``'s origin (default: the last frame)."""
        g, B, pending, u = self.states[len(self.chain.steps) if j is None else j]
        return g, u

    def point(self, j):
        r"""``{}^{0}\mathbf{O}_j``, named."""
        g, u = self.tip(j)
        p = self.point_of_group(g) + self._rotate(self._group(g)[0], u)
        return sp.Matrix([self.b.name(p[k], f"p_{j}_{'xyz'[k]}") for k in range(3)])

    def point_of_group(self, g):
        """Where group ``g`` starts, in {0}: the sum of the groups before it, named."""
        if g not in self._starts:
            p = self.point_of_group(g - 1) + self.delta(g - 1)
            self._starts[g] = sp.Matrix([self.b.name(p[k], f"p_g{g}_{'xyz'[k]}") for k in range(3)])
        return self._starts[g]

    def rotation(self, j):
        r"""``{}^{0}_{j}[R]``, named."""
        if j not in self._frames:
            g, B, pending, u = self.states[j]
            if pending[1] is None and pending[0] == sp.eye(3):
                self._frames[j] = B
            else:
                R = (B * self._M(pending)).applyfunc(sp.expand)
                self._frames[j] = sp.Matrix(3, 3, [self.b.name(R[r, c], f"r_{j}_{r + 1}{c + 1}")
                                                   for r in range(3) for c in range(3)])
        return self._frames[j]


def columns(chain, progress=None, max_ops=None):
    """The walk and the unit-rate columns of its axes in {0} (6 entries each, one per moving joint).

    Column ``a`` is the twist that joint ``a`` gives the tip at unit rate of
    its own value (``θ̇_a = 1``), in terms of the walk's named quantities;
    :func:`axis_map` turns them into the coordinates' columns.
    """
    w = Walk(chain, progress, max_ops)
    b = w.b
    cols, made = {}, {}
    # From the tip backwards, each vector from a rotary axis to the tip described in the axes of its
    # group's named rotation B_g (where the offsets u are): rho_i = (u_j - u_i) + rho_j within a group,
    # and one step M_g = B_g^T B_{g+1} (a few products of c_φ, s_φ) from a group to the one before it.
    # The column is then B_g (zb × rho_i), zb the axis in B_g's axes (a ± unit vector, usually): no
    # offset is ever rotated into {0}.
    ag, au = w.tip()
    rho = sp.zeros(3, 1)
    for c in range(len(w.axes) - 1, -1, -1):
        ax = w.axes[c]
        if not ax.rotates:
            cols[c] = list(ax.z) + [0, 0, 0]
            continue
        g, u, zb = ax.where
        while ag > g:  # back to the start of group ag, then into group ag - 1's axes
            B, U, M = w._group(ag - 1)
            rho = (M * (au + rho)).applyfunc(sp.expand)
            ag, au = ag - 1, U
        r = (au - u + rho).applyfunc(w._collect)
        rho = sp.Matrix([b.name(r[k], f"rho_{c + 1}_{'xyz'[k]}") for k in range(3)])
        au = u
        cross = tuple(sp.expand(x) for x in zb.cross(rho))
        if (g, cross) not in made:  # two axes on one line (moved along it) share z × rho
            B = w._group(g)[0]
            made[(g, cross)] = list((B * sp.Matrix(cross)).applyfunc(sp.expand))
        cols[c] = made[(g, cross)] + list(ax.z)
    cols = [cols[c] for c in range(len(w.axes))]
    return w, cols


def combine(E, cols):
    """``cols E``: columns (lists of entries, one per axis) combined into one per coordinate.

    A coordinate that drives one joint with coefficient 1 keeps that
    column as it is (no product is formed), so ``θ = q`` costs nothing.
    """
    out = []
    for k in range(E.cols):
        terms = [(E[a, k], cols[a]) for a in range(E.rows) if E[a, k] != 0]
        if len(terms) == 1 and terms[0][0] == 1:
            out.append(list(terms[0][1]))
        else:
            size = len(cols[0]) if cols else 0
            out.append([sp.expand(sum((c * col[r] for c, col in terms), sp.S.Zero)) for r in range(size)])
    return out


def coordinate_columns(chain, w, cols):
    """The Jacobian's columns per coordinate, ``J_q = J_θ E`` (:func:`axis_map`), as 6-entry lists."""
    return combine(axis_map(chain, w.axes), cols)
