"""What the tests share: tolerances, where the data are, the slow cases, and oracles built from FK alone.

Every test file imports from here (``from support import EXACT_TOL``); the
Pinocchio model builder of the peer tests is :mod:`support.pinocchio_models`
(it imports Pinocchio, which the other tiers do not need).
"""

from pathlib import Path

import numpy as np
import pytest

from symkin import lambdify

#: The tests directory, its data, and the project root.
TESTS = Path(__file__).resolve().parents[1]
DATA = TESTS / "data"
ROOT = TESTS.parent

#: Agreement of two double-precision evaluations of the same closed form.
EXACT_TOL = 1e-12
#: Central finite differences with step FD_STEP: error O(h²) ≈ 1e-10, plus rounding.
FD_STEP = 1e-5
FD_TOL = 1e-7

# -- the slow cases of parametrised tests ------------------------------------
#: The 7-, 12- and 20-axis arms of the catalogue: their derivations take seconds
#: where a 6-axis arm takes a fraction, in every tier.
LONG_ARMS = frozenset({"panda", "iiwa14", "gen3", "mobile-iiwa", "snake20"})
#: The 6-axis arms: finite differences of their closed forms take 0.2-2 s a case,
#: so the fast tier checks the numerics on the small arms (and these arms symbolically).
SIX_AXIS_ARMS = frozenset({"puma560", "ur5", "stanford"})
#: The arms a numeric (tier 2) test leaves to the slow run.
NUMERIC_SLOW_ARMS = LONG_ARMS | SIX_AXIS_ARMS


def slow_when(cases, slow, key=None):
    """*cases* for ``parametrize``, those whose ``key(case)`` (default: the case) is in *slow* marked slow.

    For a single parametrised argument (a case may be a tuple, passed whole);
    the ids are those of the plain cases.
    """
    key = key or (lambda case: case)
    return [pytest.param(case, marks=pytest.mark.slow) if key(case) in slow else case for case in cases]


# -- finite-difference oracles from the chain's forward kinematics alone ----
#: Central-difference step for Jacobians from FK, and for derivatives of Jacobians.
FD_H = 1e-6
#: What central differences of double-precision FK agree to.
FD_ATOL = 1e-6


def fk_function(chain):
    """``q -> {}^{0}_{N}T`` as numbers: each step's own 4 x 4 transform evaluated, then multiplied in numpy.

    Nothing symbolic is multiplied or simplified, so the oracle shares no
    code with the chain's propagation, Jacobians or programs.
    """
    steps = [lambdify([chain.coordinates], link.transform(), params=chain.parameters or None)
             for link in chain.links]

    def fk(q):
        T = np.eye(4)
        for step in steps:
            T = T @ np.reshape(step(q), (4, 4))
        return T
    return fk


def fd_jacobian(fk, q, h=FD_H):
    """The geometric Jacobian ``[V; ω]`` of {N}'s origin in {0} by central differences of FK."""
    q = np.asarray(q, dtype=float)
    R = fk(q)[:3, :3]
    cols = []
    for k in range(q.size):
        dq = np.zeros(q.size)
        dq[k] = h
        Tp, Tm = fk(q + dq), fk(q - dq)
        dp = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
        W = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ R.T  # Ω = Ṙ Rᵀ (lecture eq. 3)
        cols.append(np.concatenate([dp, [W[2, 1], W[0, 2], W[1, 0]]]))
    return np.array(cols).T


def fd_along(f, q, direction, h=FD_H):
    """``d/dt f(q + t u)`` at ``t = 0`` by central differences."""
    return (f(q + h * direction) - f(q - h * direction)) / (2 * h)


# -- walking a URDF's joint tree ---------------------------------------------
def chain_path(joints, tip):
    """The joint names from the root to ``tip``, given ``{joint: {"parent": link, "child": link, ...}}``."""
    by_child = {v["child"]: k for k, v in joints.items()}
    path, link = [], tip
    while link in by_child:
        path.append(by_child[link])
        link = joints[by_child[link]]["parent"]
    return path[::-1]
