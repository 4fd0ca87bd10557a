r"""What a singular condition means: design or configuration, and the textbook's name read from the geometry.

A factor of ``det J`` in the constant parameters only (``a_2 = 0``) is a
condition on the **design**: if it holds, the arm is singular everywhere.
A factor with joint variables is a **configuration** condition, and some
of these have a name in the textbooks (Spong, Hutchinson & Vidyasagar,
§4.10; Craig, §5.9). The name is read from the chain's geometry at
configurations on the factor's zero set (found numerically, parameters at
their published values), never from a table of robots:

* **wrist** — two of the last three joints' axes become parallel (they
  were not): collinear for a spherical wrist (PUMA's, the Stanford arm's
  ``s_5 = 0``), parallel for the UR5's offset wrist;
* **elbow** — two parallel joint axes and what follows them (a third
  parallel axis, else the wrist point) come to lie in one plane: the arm
  is stretched out or folded back (PUMA's ``a_3 s_3 + d_4 c_3 = 0``, the
  UR5's and the planar arms' ``s_3 = 0`` / ``s_2 = 0``);
* **shoulder** — the wrist point lies on axis 1, or, with a shoulder
  offset, in the plane through axis 1 parallel to axis 2 (and not on
  axis 2): PUMA's ``a_2 c_2 + a_3 c_{23} − d_4 s_{23} = 0``, the Stanford
  arm's ``s_2 = 0``.

The wrist point is where the last two joint axes meet, for a Jacobian of
the full twist (the wrist centre where the last three meet); otherwise the
origin of the last frame. A property names a factor only if it holds at
every sampled zero of the factor and fails at random configurations; a
factor no property fits stays unnamed.

Examples
--------
>>> from symkin import robots
>>> from symkin.kinematics.singular_names import read_conditions
>>> for r in read_conditions(robots.puma560()):
...     print(f"{r.name}: {r.text}")
elbow: the axes of theta_2 and theta_3 and the wrist centre lie in one plane (the arm stretched out or folded back)
shoulder: the wrist centre lies in the plane through the axis of theta_1 parallel to the axis of theta_2
wrist: the axes of theta_4 and theta_6 are collinear
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..core.singular_sets import Singularity

__all__ = ["ConditionReading", "read_conditions", "NAMES"]

#: The names, in the order the documents list them (from the base out).
NAMES = ("shoulder", "elbow", "wrist")

_FULL = {"v_x", "v_y", "v_z", "omega_x", "omega_y", "omega_z"}
_TOL = 1e-7


@dataclass(frozen=True)
class ConditionReading:
    """A singular condition with what it means.

    Attributes
    ----------
    condition : Singularity
    design : bool
        ``True``: the factor has no joint variable (singular for every configuration of that design).
    name : str or None
        ``"shoulder"``, ``"elbow"``, ``"wrist"`` (:data:`NAMES`), or ``None`` where no textbook name fits.
    detail : tuple
        The geometric reading as parts (strings and joint variables) for a document.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.kinematics.singular_names import read_conditions
    >>> (r,) = read_conditions(robots.planar_2r())
    >>> r.condition.factor, r.design, r.name
    (sin(theta_2), False, 'elbow')
    >>> r.detail[:2]
    ('the axes of ', theta_1)
    """

    condition: Singularity
    design: bool
    name: str | None = None
    detail: tuple = ()

    @property
    def text(self) -> str:
        """:attr:`detail` as plain text.

        Examples
        --------
        >>> import sympy as sp
        >>> from symkin import coordinates
        >>> from symkin.core.singular_sets import Singularity
        >>> from symkin.kinematics.singular_names import ConditionReading
        >>> t5, = coordinates("theta_5")
        >>> r = ConditionReading(Singularity(sp.sin(t5), 1, (t5,)), False, "wrist",
        ...                      ("the axes of ", t5, " and theta_6 are collinear"))
        >>> r.text
        'the axes of theta_5 and theta_6 are collinear'
        """
        return "".join(p if isinstance(p, str) else str(p) for p in self.detail)


class _Geometry:
    """Joint axes in {0} as numbers, at the published parameter values (random ones where none is given)."""

    def __init__(self, chain, rng):
        self.chain, self.coords = chain, tuple(chain.coordinates)
        known = {s: float(v) for s, v in dict(chain.parameters or {}).items()}
        syms = set()
        for k in range(chain.n_frames + 1):
            syms |= chain.transform(k).free_symbols
        self.params = {s: known.get(s, float(rng.uniform(0.3, 1.0))) for s in syms if s not in self.coords}
        self.joints, frames = [], []
        for i, st in enumerate(chain.steps, start=1):
            if (st.joint.rotates or st.joint.translates) and st.joint.variable in self.coords:
                F = chain.transform(i - 1) * st.pre
                frames.append(sp.Matrix.vstack(F[:3, 3], F[:3, :3] * st.joint.axis))
                self.joints.append((st.joint.variable, bool(st.joint.rotates)))
        tip = chain.transform(chain.n_frames)[:3, 3]
        args = list(self.coords) + list(self.params)
        self._f = sp.lambdify(args, sp.Matrix.hstack(*frames, sp.Matrix.vstack(tip, sp.zeros(3, 1))), "numpy")
        self.scale = max([1.0] + [abs(v) for v in self.params.values()])

    def at(self, q):
        """``[(point, unit direction)]`` of the moving joints, and the tip, at joint values ``q``."""
        M = np.asarray(self._f(*q, *self.params.values()), dtype=float)
        lines = [(M[:3, k], M[3:, k] / np.linalg.norm(M[3:, k])) for k in range(M.shape[1] - 1)]
        return lines, M[:3, -1]

    def sample(self, rng):
        turns = dict(reversed(self.joints))
        return np.array([rng.uniform(-np.pi, np.pi) if turns.get(q, True) else rng.uniform(0.2, 1.2)
                         for q in self.coords])


def _parallel(d1, d2):
    return np.linalg.norm(np.cross(d1, d2)) < _TOL


def _meet(l1, l2, scale):
    """The point where two non-parallel lines meet, or ``None``."""
    (a, u), (b, v) = l1, l2
    n = np.cross(u, v)
    if np.linalg.norm(n) < 1e-6 or abs(np.dot(b - a, n)) / np.linalg.norm(n) > _TOL * scale:
        return None
    t = np.dot(np.cross(b - a, v), n) / np.dot(n, n)
    return a + t * u


def _on_line(p, line, scale):
    a, u = line
    return np.linalg.norm(np.cross(p - a, u)) < _TOL * scale


class _Reader:
    def __init__(self, chain, task, rng):
        self.g, self.rng = _Geometry(chain, rng), rng
        rev = [k for k, (_, turns) in enumerate(self.g.joints) if turns]
        self.rev, self.wrist = rev, rev[-3:] if len(rev) >= 3 else []
        generic = [self.g.at(self.g.sample(rng)) for _ in range(2)]
        self.point, self.point_name = None, "the origin of the last frame"
        full = set(task) >= _FULL
        if full and len(rev) >= 2 and rev[-2:] == [len(self.g.joints) - 2, len(self.g.joints) - 1]:
            meets = [_meet(ls[rev[-2]], ls[rev[-1]], self.g.scale) for ls, _ in generic]
            if all(m is not None for m in meets):
                self.point = "meet"
                three = len(rev) >= 3 and all(_on_line(m, ls[rev[-3]], self.g.scale) for m, (ls, _) in zip(meets, generic))
                self.point_name = "the wrist centre" if three else "the wrist point"
        # pairs of revolute axes parallel in every configuration (and not collinear): elbow candidates
        self.pairs = [(j, k) for a, j in enumerate(rev) for k in rev[a + 1:]
                      if all(_parallel(ls[j][1], ls[k][1]) and not _on_line(ls[k][0], ls[j], self.g.scale)
                             for ls, _ in generic)]

    def wrist_point(self, lines, tip):
        if self.point == "meet":
            return _meet(lines[self.rev[-2]], lines[self.rev[-1]], self.g.scale * 1e3)
        return tip

    def properties(self):
        """``[(name, detail parts, test(lines, tip) -> bool)]`` of this chain."""
        q = [v for v, _ in self.g.joints]
        s, props = self.g.scale, []
        for a, j in enumerate(self.wrist):
            for k in self.wrist[a + 1:]:
                def wrist(ls, tip, j=j, k=k):
                    return _parallel(ls[j][1], ls[k][1])

                props.append(("wrist", j, k, wrist))
        generic = [self.g.at(self.g.sample(self.rng))[0] for _ in range(2)]
        for j, k in self.pairs:
            later = [m for m in self.rev if m > k and all(_parallel(ls[m][1], ls[j][1]) for ls in generic)]
            for m in later[:1] or [None]:
                def elbow(ls, tip, j=j, k=k, m=m):
                    d = ls[j][1]
                    e = ls[m][0] if m is not None else self.wrist_point(ls, tip)
                    if e is None:
                        return False
                    return abs(np.dot(np.cross(ls[k][0] - ls[j][0], e - ls[j][0]), d)) < _TOL * s * s

                props.append(("elbow", j, k, m, elbow))
        if self.g.joints and self.g.joints[0][1]:
            def on_axis(ls, tip):
                p = self.wrist_point(ls, tip)
                return p is not None and _on_line(p, ls[0], s)

            props.append(("shoulder", 0, None, on_axis))
            if len(self.g.joints) > 1 and self.g.joints[1][1]:
                def plane(ls, tip):
                    p, n = self.wrist_point(ls, tip), np.cross(ls[0][1], ls[1][1])
                    if p is None or np.linalg.norm(n) < 1e-6 or _on_line(p, ls[1], s):
                        return False
                    return abs(np.dot(p - ls[0][0], n / np.linalg.norm(n))) < _TOL * s

                props.append(("shoulder", 0, 1, plane))
        return q, props

    def detail(self, prop, q, lines, tip):
        if prop[0] == "wrist":
            j, k = prop[1], prop[2]
            meet = _meet(lines[j], lines[k], self.g.scale) is not None or _on_line(lines[k][0], lines[j], self.g.scale)
            return ("the axes of ", q[j], " and ", q[k], " are collinear" if meet else " are parallel")
        if prop[0] == "elbow":
            j, k, m = prop[1], prop[2], prop[3]
            what = ("the axes of ", q[j], ", ", q[k], " and ", q[m]) if m is not None else \
                ("the axes of ", q[j], " and ", q[k], f" and {self.point_name}")
            return what + (" lie in one plane (the arm stretched out or folded back)",)
        if prop[2] is None:
            return (f"{self.point_name} lies on the axis of ", q[0])
        return (f"{self.point_name} lies in the plane through the axis of ", q[0], " parallel to the axis of ", q[1])


def _zeros(g, cond, rng, n, tries=40):
    """Up to ``n`` configurations where ``cond`` holds (Newton in one joint variable, the others random)."""
    f = cond.factor
    syms = list(g.coords) + list(g.params)
    jv = [v for v in g.coords if v in f.free_symbols]
    if not jv or f.free_symbols - set(syms):
        return []
    fv, dv = sp.lambdify(syms, f, "math"), [sp.lambdify(syms, sp.diff(f, v), "math") for v in jv]
    idx = [g.coords.index(v) for v in jv]
    vals = {str(s): x for s, x in g.params.items()}
    out = []
    for t in range(tries):
        if len(out) >= n:
            break
        q, k = g.sample(rng), t % len(jv)
        try:
            for _ in range(60):
                d = dv[k](*q, *g.params.values())
                if d == 0:
                    break
                q[idx[k]] -= fv(*q, *g.params.values()) / d
        except (ArithmeticError, ValueError):
            continue
        vals.update({str(v): x for v, x in zip(g.coords, q)})
        if np.all(np.isfinite(q)) and cond.holds(vals, 1e-10):
            out.append(q.copy())
    return out


def read_conditions(chain, singular_set=None, seed: int = 0, samples: int = 3) -> tuple:
    """Each single condition of a chain's singular set, read: design or configuration, and its name.

    Parameters
    ----------
    chain : SerialChain
    singular_set : SingularSet, optional
        Default ``chain.singularities()``. Families (conjunctions of a
        redundant arm) are left out.
    seed : int
        Seeds the configurations sampled on and off each zero set.
    samples : int
        Zeros of each factor a property must hold at.

    Returns
    -------
    tuple of ConditionReading
        In the singular set's order.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.kinematics.singular_names import read_conditions
    >>> for r in read_conditions(robots.ur5()):
    ...     print(r.condition.factor, "(design)" if r.design else r.name)
    a_2 (design)
    a_3 (design)
    a_2*cos(theta_2) + a_3*cos(theta_2 + theta_3) + d_5*sin(theta_2 + theta_3 + theta_4) shoulder
    sin(theta_3) elbow
    sin(theta_5) wrist
    """
    sing = chain.singularities() if singular_set is None else singular_set
    rng = np.random.default_rng(seed)
    conds = [c for c in sing if isinstance(c, Singularity)]
    if not any(not c.is_design for c in conds):
        return tuple(ConditionReading(c, c.is_design) for c in conds)
    reader = _Reader(chain, sing.task, rng)
    q, props = reader.properties()
    generic = [reader.g.at(reader.g.sample(rng)) for _ in range(2)]
    props = [p for p in props if not any(p[-1](ls, tip) for ls, tip in generic)]
    out = []
    for c in conds:
        if c.is_design:
            out.append(ConditionReading(c, True))
            continue
        zeros = _zeros(reader.g, c, rng, samples)
        at = [reader.g.at(z) for z in zeros]
        found = None
        if len(zeros) == samples:
            for name in NAMES[::-1]:   # wrist, elbow, shoulder: the most specific first
                hit = next((p for p in props if p[0] == name and all(p[-1](ls, tip) for ls, tip in at)), None)
                if hit is not None:
                    found = ConditionReading(c, False, name, reader.detail(hit, q, *at[0]))
                    break
        out.append(found or ConditionReading(c, False))
    return tuple(out)
