"""Tier 3: geometric Jacobians against Pinocchio's ``computeFrameJacobian``.

For each catalogue robot (the PUMA 560 and the UR5 are required; the rest
are cheap), the Pinocchio model is built independently from the same DH
numbers by ``_pinocchio_models.build_model`` (see that module and
``test_chain_pinocchio``), with one ``OP_FRAME`` per symkin frame 1 … N and
one more at the point ``POINT`` fixed in the last frame {N}.

At ``N_SAMPLES`` seeded random configurations, to EXACT_TOL (both sides
are closed forms in double precision; Pinocchio's rows are ``[v; ω]`` like
symkin's):

* ``computeFrameJacobian(..., LOCAL_WORLD_ALIGNED)`` of frame N against
  ``chain.jacobian(frame=0)``: velocity of the origin of {N} and angular
  velocity, in base axes;
* ``computeFrameJacobian(..., LOCAL)`` of frame N against
  ``chain.jacobian(frame=N)``: the same, in the axes of {N};
* ``LOCAL_WORLD_ALIGNED`` of the point frame against
  ``chain.jacobian(frame=0, point=POINT)``.
"""

from functools import lru_cache

import numpy as np
import pytest
import sympy as sp

from symkin import robots
from support import EXACT_TOL

import pinocchio as pin  # test extra: a hard requirement, never skipped
from support.pinocchio_models import build_model

pytestmark = [pytest.mark.peer, pytest.mark.slow]  # every peer test is slow

ROBOTS = sorted(robots.CLOSED_FORM)  # closed forms; the long chains: test_catalogue_scale.py
REQUIRED = {"puma560", "ur5"}   # the brief's must-haves; the rest come for free
N_SAMPLES = 50
#: A point fixed in the last frame, in its coordinates (m).
POINT = (0.1, -0.2, 0.3)

#: case -> (Pinocchio reference frame, use the point frame, symkin jacobian kwargs(N))
CASES = {
    "world-aligned": (pin.LOCAL_WORLD_ALIGNED, False, lambda N: {"frame": 0}),
    "local": (pin.LOCAL, False, lambda N: {"frame": N}),
    "point-world-aligned": (pin.LOCAL_WORLD_ALIGNED, True, lambda N: {"frame": 0, "point": POINT}),
}


class _Pair:
    """A Pinocchio model and symkin's lambdified Jacobians of one robot."""

    def __init__(self, name):
        chain = robots.get(name).subs()
        self.N = N = chain.n_frames
        self.kinds = [k for k in chain.kinds if k != "fixed"]
        self.model, fids = build_model(chain, extra_frames=[(N, POINT)])
        self.data = self.model.createData()
        self.tip, self.point = fids[N - 1], fids[N]
        q = list(chain.coordinates)
        self._J = {}
        for case, (_, _, kwargs) in CASES.items():
            M = chain.jacobian(**kwargs(N)).matrix
            assert M.shape == (6, chain.dof)
            assert M.free_symbols <= set(q), M.free_symbols - set(q)
            self._J[case] = sp.lambdify(q, M, "numpy", cse=True)

    def symkin(self, case, q):
        return np.asarray(self._J[case](*q), dtype=float).reshape(6, len(self.kinds))

    def pinocchio(self, case, q):
        ref, at_point, _ = CASES[case]
        fid = self.point if at_point else self.tip
        return pin.computeFrameJacobian(self.model, self.data, q, fid, ref)

    def samples(self, rng, n=N_SAMPLES):
        """Random configurations: angles in (-π, π), displacements in (-1, 1) m."""
        half = np.array([np.pi if k == "R" else 1.0 for k in self.kinds])
        return rng.uniform(-1, 1, size=(n, len(half))) * half


@lru_cache(maxsize=None)
def _pair(name):
    return _Pair(name)


def _where(a, b):
    """((row, column), a value, b value) of the largest |a - b|."""
    err = np.abs(a - b)
    idx = np.unravel_index(err.argmax(), err.shape)
    return idx, a[idx], b[idx]


def test_required_robots_are_in_the_catalogue():
    assert REQUIRED <= set(ROBOTS)


@pytest.mark.parametrize("case", sorted(CASES))
@pytest.mark.parametrize("name", ROBOTS)
def test_jacobian_matches_pinocchio(name, case, rng):
    """symkin's ``{}^0J``, ``{}^NJ`` and point Jacobian equal Pinocchio's frame Jacobians.

    Can fail: a column of the wrong joint, a wrong axis sign, a missing
    ``ω × p`` term, or J described in the wrong frame (LOCAL and
    LOCAL_WORLD_ALIGNED differ by ``{}^0_NR``) changes an entry by O(1)
    at generic configurations (see ``test_cases_are_distinguishable``).
    """
    pair = _pair(name)
    for q in pair.samples(rng):
        sym, ref = pair.symkin(case, q), pair.pinocchio(case, q)
        assert ref.shape == sym.shape
        assert np.allclose(sym, ref, atol=EXACT_TOL, rtol=0), (
            f"{name} {case}: (row, col)/symkin/pinocchio = {_where(sym, ref)} at q={q!r}"
        )


@pytest.mark.parametrize("name", ROBOTS)
def test_cases_are_distinguishable(name, rng):
    """Sanity: the three Pinocchio Jacobians differ from each other by more than EXACT_TOL.

    So the comparison above would catch symkin returning J in the wrong
    frame or at the wrong point (the origin of {N} instead of ``POINT``).
    """
    pair = _pair(name)
    for q in pair.samples(rng, n=5):
        refs = {case: pair.pinocchio(case, q) for case in CASES}
        for a in CASES:
            for b in CASES:
                if a < b:
                    gap = np.abs(refs[a] - refs[b]).max()
                    assert gap > EXACT_TOL, f"{name}: {a} and {b} coincide at q={q!r}"
