"""Tier 3: the long-chain catalogue arms (iiwa14, gen3, mobile-iiwa, snake20) against Pinocchio.

Each arm, with its published parameters (``numeric=True``), is compared with
two Pinocchio models:

* ``dh`` -- ``_pinocchio_models.build_model``, built from the same DH rows
  through that module's own numpy DH→SE3 helper (checks symkin's forward
  kinematics and Jacobians for this table);
* ``axes`` -- ``_pinocchio_models.build_axes_model``, built from the joint
  axes and the tool pose at q = 0 written below (:data:`AXES`) from the
  published geometry, without any DH table (checks the table itself: a
  wrong α sign, θ offset or length moves the flange by O(0.1 m)).

At ``N_SAMPLES`` seeded random configurations (angles in (-π, π),
displacements in (-1, 1) m), to EXACT_TOL (1e-12):

* FK: symkin's ``chain.transform(N)`` (rotation and position of the last
  frame) against ``data.oMf`` of the tool frame;
* J: the base-frame geometric Jacobian (rows ``[v; ω]``, velocity of the
  origin of the last frame, base axes) against
  ``computeFrameJacobian(..., LOCAL_WORLD_ALIGNED)``. For the 7-axis arms
  ``chain.jacobian()`` (closed form); for the 12- and 20-axis arms
  ``chain.jacobian(form="program")``, and the closed form
  ``chain.jacobian(form="closed")`` as well (both derive in under 60 s:
  about 5 s CPU each, measured on a 2-core machine); the program form of
  the 7-axis arms is checked too.

symkin's results are evaluated with ``symkin.lambdify`` and
``result.lambdify()`` (numpy backend) on all samples at once.
"""

import subprocess
import sys
from functools import lru_cache

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import robots
from support import EXACT_TOL

import pinocchio as pin  # test extra: a hard requirement, never skipped
from support.pinocchio_models import build_axes_model, build_model

pytestmark = [pytest.mark.peer, pytest.mark.slow]  # every peer test is slow

ARMS = ("iiwa14", "gen3", "mobile-iiwa", "snake20")
N_SAMPLES = 200
#: A mistake in a table or a model moves something by at least this much (m or rad) somewhere.
GROSS = 1e-6

X, Y, Z = np.eye(3)
I3 = np.eye(3)


def _iiwa_axes(base=(0.0, 0.0, 0.0)):
    """KUKA LBR iiwa 14 R820 stretched out (q = 0): axes ẑ, ŷ, ẑ, -ŷ, ẑ, ŷ, ẑ (KUKA's positive
    directions) with joints 2, 4, 6 at 0.360, 0.780, 1.180 m above the arm's base and the
    flange at 1.306 m, parallel to the base."""
    b = np.asarray(base, dtype=float)
    h = np.array([0.0, 0.360, 0.360, 0.780, 0.780, 1.180, 1.180])
    dirs = [Z, Y, Z, -Y, Z, Y, Z]
    return [("R", a, b + hi * Z) for a, hi in zip(dirs, h)], (I3, b + 1.306 * Z)


def _gen3_axes():
    """Kinova Gen3 7-DoF (spherical wrist) stretched out, from the user guide's lengths:
    joints 2, 4, 6 turn about ŷ at 0.1564 + 0.1284, then + 0.2104 + 0.2104, then
    + 0.2084 + 0.1059 m; joints 1, 3, 5, 7 about -ẑ (the base frame is turned by π about x̂,
    as in Kinova's description), joint 3 offset sideways by 0.0054 + 0.0064 m and joints 5, 7
    by a further 0.0064 + 0.0064 m (towards -ŷ); the interface 0.1059 + 0.0615 m above joint 6,
    parallel to the base."""
    z2 = 0.1564 + 0.1284
    z4 = z2 + 0.2104 + 0.2104
    z6 = z4 + 0.2084 + 0.1059
    y3 = -(0.0054 + 0.0064)
    y5 = y3 - (0.0064 + 0.0064)
    joints = [("R", -Z, (0, 0, 0)), ("R", Y, (0, 0, z2)), ("R", -Z, (0, y3, z2)), ("R", Y, (0, y3, z4)),
              ("R", -Z, (0, y5, z4)), ("R", Y, (0, y5, z6)), ("R", -Z, (0, y5, z6))]
    return joints, (I3, np.array([0, y5, z6 + 0.1059 + 0.0615]))


def _mobile_iiwa_axes():
    """The mobile base (x, y, yaw at the origin), the lift (+ẑ) and the torso pitch (+ŷ) at
    (a_B, 0, h_B) = (0.2, 0, 0.4), the iiwa 14 l_T = 0.3 m above the pitch axis."""
    a_b, h_b, l_t = 0.2, 0.4, 0.3
    base = [("P", X, (0, 0, 0)), ("P", Y, (0, 0, 0)), ("R", Z, (0, 0, 0)), ("P", Z, (a_b, 0, h_b)),
            ("R", Y, (a_b, 0, h_b))]
    arm, tool = _iiwa_axes((a_b, 0, h_b + l_t))
    return base + arm, tool


def _snake20_axes():
    """Twenty parallel ẑ axes 0.1 m apart along x̂, the tool 0.1 m beyond the last one."""
    return [("R", Z, (0.1 * k, 0, 0)) for k in range(20)], (I3, np.array([2.0, 0, 0]))


#: name -> (joints, tool) at q = 0, for build_axes_model.
AXES = {"iiwa14": _iiwa_axes(), "gen3": _gen3_axes(), "mobile-iiwa": _mobile_iiwa_axes(),
        "snake20": _snake20_axes()}

#: (name, form) of the Jacobians checked: ``None`` is ``chain.jacobian()`` (closed form for 7 axes).
JACOBIANS = [("iiwa14", None), ("gen3", None),
             ("mobile-iiwa", "program"), ("snake20", "program"),
             ("mobile-iiwa", "closed"), ("snake20", "closed"),
             ("iiwa14", "program"), ("gen3", "program")]
#: The form ``chain.jacobian()`` must pick: closed below 9 axes.
EXPECTED_FORM = {None: "closed", "closed": "closed", "program": "program"}


class _Arm:
    """One catalogue arm: its numeric chain, symkin's lambdified FK, and both Pinocchio models."""

    def __init__(self, name):
        self.name = name
        self.chain = chain = robots.get(name, numeric=True)
        self.N = chain.n_frames
        self.q = tuple(chain.coordinates)
        self.kinds = [chain.kinds[chain.joint_frame(q) - 1] for q in self.q]
        T = chain.transform(self.N)
        assert T.free_symbols <= set(self.q), T.free_symbols - set(self.q)
        self.fk = symkin.lambdify([self.q], T)
        model, fids = build_model(chain)
        axes_model, tool = build_axes_model(*AXES[name])
        self.models = {"dh": (model, model.createData(), fids[-1]),
                       "axes": (axes_model, axes_model.createData(), tool)}

    def samples(self, rng, n=N_SAMPLES):
        half = np.array([np.pi if k == "R" else 1.0 for k in self.kinds])
        return rng.uniform(-1, 1, size=(n, len(half))) * half

    def pin_fk(self, which, Q):
        model, data, fid = self.models[which]
        out = []
        for q in Q:
            pin.framesForwardKinematics(model, data, q)
            out.append(data.oMf[fid].homogeneous.copy())
        return np.array(out)

    def pin_jacobian(self, which, Q, ref=pin.LOCAL_WORLD_ALIGNED):
        model, data, fid = self.models[which]
        return np.array([pin.computeFrameJacobian(model, data, q, fid, ref) for q in Q])


@lru_cache(maxsize=None)
def _arm(name):
    return _Arm(name)


@lru_cache(maxsize=None)
def _jacobian(name, form):
    """symkin's base-frame Jacobian of ``name`` (numeric) and its lambdified function."""
    chain = _arm(name).chain
    J = chain.jacobian() if form is None else chain.jacobian(form=form)
    return J, J.lambdify()


def _worst(a, b):
    """(sample, entry, a value, b value) of the largest |a - b|."""
    err = np.abs(a - b)
    idx = np.unravel_index(err.argmax(), err.shape)
    return idx[0], idx[1:], a[idx], b[idx]


# ---------------------------------------------------------------------------
# The catalogue entries
# ---------------------------------------------------------------------------

def test_new_arms_are_in_the_catalogue_with_their_shape():
    """Names, aliases, axes, joint kinds and the named last frame of each new arm."""
    expect = {"iiwa14": ("R" * 7, 7, "Flange"), "gen3": ("R" * 7, 8, "Flange"),
              "mobile-iiwa": ("PPRPR" + "R" * 7, 14, "Flange"), "snake20": ("R" * 20, 21, "Tool")}
    for name, (kinds, n_frames, last) in expect.items():
        assert name in robots.CATALOGUE
        for numeric in (False, True):
            chain = robots.get(name, numeric=numeric)
            assert chain.name == name
            assert "".join(k for k in chain.kinds if k != "fixed") == kinds
            assert chain.n_frames == n_frames
            assert chain.frame_label(n_frames) == last
    for alias, name in (("iiwa", "iiwa14"), ("KUKA_iiwa", "iiwa14"), ("iiwa-14", "iiwa14"),
                        ("kinova-gen3", "gen3"), ("mobile_iiwa", "mobile-iiwa"), ("snake", "snake20")):
        assert robots.get(alias).name == name


def test_symbolic_by_default_published_numbers_with_numeric():
    """Lengths are symbols with published values; ``numeric=True`` leaves only the joint coordinates."""
    published = {"iiwa14": {"d_1": 0.360, "d_3": 0.420, "d_5": 0.400, "d_7": 0.126},
                 "gen3": {"d_1": -0.2848, "d_2": -0.0118, "d_3": -0.4208, "d_4": -0.0128, "d_5": -0.3143,
                          "d_7": -0.1674},
                 "mobile-iiwa": {"d_bs": 0.360, "d_se": 0.420, "d_ew": 0.400, "d_wf": 0.126, "h_B": 0.4,
                                 "a_B": 0.2, "l_T": 0.3},
                 "snake20": {f"l_{i}": 0.1 for i in range(1, 21)}}
    for name, values in published.items():
        chain = robots.get(name)
        got = {str(s): float(v) for s, v in chain.parameters.items()}
        assert got == pytest.approx(values, abs=1e-15)
        assert {str(s) for s in chain.transform(chain.n_frames).free_symbols} \
            - {str(q) for q in chain.coordinates} == set(values)
        numeric = robots.get(name, numeric=True)
        assert numeric.parameters == {}
        assert numeric.transform(numeric.n_frames).free_symbols <= set(numeric.coordinates)


def test_robots_command_lists_the_new_arms():
    p = subprocess.run([sys.executable, "-m", "symkin", "robots"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    names = {line.split()[0] for line in p.stdout.splitlines() if line.strip()}
    assert set(ARMS) <= names, set(ARMS) - names


# ---------------------------------------------------------------------------
# Forward kinematics and Jacobians against Pinocchio
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("which", ["dh", "axes"])
@pytest.mark.parametrize("name", ARMS)
def test_forward_kinematics_matches_pinocchio(name, which, rng):
    """Rotation and position of the last frame equal Pinocchio's ``oMf`` of its tool frame.

    Can fail: a wrong α sign, a dropped θ offset, a swapped a/d or a
    wrong length (``axes``: of the table; ``dh``: of symkin's products)
    moves the flange by O(0.1 m) or turns it by O(1) at generic q.
    """
    arm = _arm(name)
    Q = arm.samples(rng)
    T_sym = np.asarray(arm.fk(Q), dtype=float)
    T_pin = arm.pin_fk(which, Q)
    assert T_sym.shape == T_pin.shape == (N_SAMPLES, 4, 4)
    for part, sl in (("rotation", np.s_[:, :3, :3]), ("position", np.s_[:, :3, 3])):
        assert np.allclose(T_sym[sl], T_pin[sl], atol=EXACT_TOL, rtol=0), (
            f"{name} vs {which} model, {part}: sample/entry/symkin/pinocchio = {_worst(T_sym[sl], T_pin[sl])}")


@pytest.mark.parametrize("which", ["dh", "axes"])
@pytest.mark.parametrize("name, form", JACOBIANS, ids=[f"{n}-{f or 'default'}" for n, f in JACOBIANS])
def test_base_jacobian_matches_pinocchio(name, form, which, rng):
    """``{}^0J`` (rows ``[v; ω]``, origin of the last frame) equals ``computeFrameJacobian(LOCAL_WORLD_ALIGNED)``.

    Can fail: a column of the wrong joint, a reversed axis, a missing
    ``ẑ × (O_N - O_i)`` term, a prismatic column with an angular part, or
    J described in the last frame instead of the base changes entries by
    O(1) (see ``test_comparisons_can_fail``).
    """
    arm = _arm(name)
    J, f = _jacobian(name, form)
    assert J.form == EXPECTED_FORM[form]
    assert J.shape == (6, len(arm.q))
    Q = arm.samples(rng)
    J_sym = np.asarray(f(Q), dtype=float)
    J_pin = arm.pin_jacobian(which, Q)
    assert J_sym.shape == J_pin.shape == (N_SAMPLES, 6, len(arm.q))
    assert np.allclose(J_sym, J_pin, atol=EXACT_TOL, rtol=0), (
        f"{name} J ({J.form}) vs {which} model: sample/(row, col)/symkin/pinocchio = {_worst(J_sym, J_pin)}")


# ---------------------------------------------------------------------------
# The comparisons above can fail
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("name", ARMS)
def test_comparisons_can_fail(name, rng):
    """Each mistake the comparisons guard against changes the reference by far more than EXACT_TOL.

    * a joint turning the other way (``q_k → -q_k`` in the reference) moves
      the flange or changes J, for every joint k;
    * J in the last frame's axes (LOCAL) differs from J in base axes;
    * a length off by 1 mm in the table (symbolic chain, one published
      value changed) moves the flange away from the ``axes`` model;
    * the references change from sample to sample (no constant answer).
    """
    arm = _arm(name)
    Q = arm.samples(rng, n=20)
    T = arm.pin_fk("axes", Q)
    J = arm.pin_jacobian("axes", Q)
    for k in range(len(arm.q)):
        Qk = Q.copy()
        Qk[:, k] *= -1
        gap = max(np.abs(arm.pin_fk("axes", Qk) - T).max(), np.abs(arm.pin_jacobian("axes", Qk) - J).max())
        assert gap > GROSS, f"{name}: reversing joint {k + 1} goes unnoticed"
    local = arm.pin_jacobian("axes", Q, pin.LOCAL)
    assert np.abs(local - J).max() > GROSS
    assert np.ptp(T[:, :3, 3], axis=0).max() > 0.1 and np.ptp(J, axis=0).max() > 0.1

    chain = robots.get(name)
    first = sorted(chain.parameters, key=str)[0]
    wrong = chain.subs({**chain.parameters, first: chain.parameters[first] + sp.Rational(1, 1000)})
    T_wrong = np.asarray(symkin.lambdify([arm.q], wrong.transform(wrong.n_frames))(Q), dtype=float)
    assert np.abs(T_wrong - T).max() > 1e-4, f"{name}: {first} + 1 mm goes unnoticed"
