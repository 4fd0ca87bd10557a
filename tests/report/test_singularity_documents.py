"""Singularity documents a lecturer hands out (issue 25.3), and the handouts' wording.

* design conditions (constant parameters only) and configurations are two lists;
* configuration conditions are named shoulder / elbow / wrist from the geometry — checked here
  independently: at configurations on each factor's zero set, built from the chain's own
  transforms and its DH convention, the named property holds, and at random ones it does not;
* a condition in one joint variable is solved (``θ_3 = atan2(−d_4, a_3)``, and ``+ π``), each root
  zeroing the factor symbolically;
* titles show the robot's name, no CSE operation counts, ``c_α`` before ``c_β``, ⁰ω_Tool / ⁰V_Tool
  tagged as the lecture's eqs. 17 and 18;
* the PUMA 560 and UR5 documents compile.
"""

import math
import os
import re
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import robots
from symkin.core.condition_roots import condition_roots, joint_variables
from symkin.kinematics.singular_names import read_conditions
from symkin.report.lecture_documents import euler_derivation, robot_derivation
from symkin.robots.random_chains import random_dh_chain
from symkin.robots.serial import CATALOGUE, DISPLAY_NAMES
from support.latex import compile_tex

pytestmark = pytest.mark.symbolic

TOL = 1e-8


# ---------------------------------------------------------------------------
# Geometry, independently of symkin.kinematics.singular_names: DH frames give the axes
# ---------------------------------------------------------------------------

class Frames:
    """Frame origins and z axes in {0} at the published parameters; joint k's axis from the DH convention."""

    def __init__(self, chain):
        self.chain, self.q = chain, list(chain.coordinates)
        vals = dict(chain.parameters)
        Ts = [chain.transform(i) for i in range(chain.n_frames + 1)]
        free = set().union(*(T.free_symbols for T in Ts)) - set(self.q) - set(vals)
        vals.update({s: 0.4 + 0.1 * k for k, s in enumerate(sorted(free, key=str))})  # lengths with no value
        Ts = [T.subs(vals) for T in Ts]
        self._T = sp.lambdify(self.q, Ts, "numpy")
        self.standard = chain.steps[0].dh[0] == "standard"
        self.vals = vals

    def origin_z(self, q):
        Ts = [np.asarray(T, dtype=float) for T in self._T(*q)]
        return [T[:3, 3] for T in Ts], [T[:3, 2] for T in Ts]

    def axis(self, q, k):
        """``(point, direction)`` of joint ``k`` (1-based): z_{k-1} at O_{k-1} (standard), z_k at O_k (modified)."""
        O, z = self.origin_z(q)
        f = k - 1 if self.standard else k
        return O[f], z[f]

    def zeros(self, factor, rng, n=3, solve_for=None):
        """``n`` configurations where ``factor`` vanishes: Newton in one joint variable, the others random."""
        f = factor.subs(self.vals)
        v = solve_for or joint_variables(f)[0]
        fn, dn = sp.lambdify(self.q, f, "math"), sp.lambdify(self.q, sp.diff(f, v), "math")
        i, out = self.q.index(v), []
        while len(out) < n:
            q = rng.uniform(-math.pi, math.pi, len(self.q))
            for _ in range(80):
                q[i] -= fn(*q) / dn(*q)
            if abs(fn(*q)) < 1e-12:
                out.append(q)
        return out


def _cross_norm(a, b):
    return float(np.linalg.norm(np.cross(a, b)))


def _coplanar(line1, line2, point):
    """Two parallel lines and a point in one plane."""
    (a, d), (b, _) = line1, line2
    return abs(float(np.dot(np.cross(b - a, point - a), d)))


def _distance_to_line(p, line):
    a, d = line
    return _cross_norm(p - a, d)


def _in_shoulder_plane(p, axis1, axis2):
    n = np.cross(axis1[1], axis2[1])
    return abs(float(np.dot(p - axis1[0], n / np.linalg.norm(n))))


def _generic(fr, rng, n=5):
    return [rng.uniform(-math.pi, math.pi, len(fr.q)) for _ in range(n)]


def _by_name(chain):
    return {r.name: r for r in read_conditions(chain) if r.name}


# ---------------------------------------------------------------------------
# Design and configuration; names; roots
# ---------------------------------------------------------------------------

def test_ur5_design_conditions_are_kept_apart_from_configurations():
    arm = robots.ur5()
    a2, a3 = sp.symbols("a_2 a_3", real=True)
    readings = read_conditions(arm)
    assert [r.condition.factor for r in readings if r.design] == [a2, a3]
    for r in readings:
        assert r.design == (not joint_variables(r.condition.factor)) == r.condition.is_design
        assert r.name is None or not r.design


@pytest.mark.parametrize("name,expected", [
    ("puma560", {"shoulder": "a_2*cos(theta_2) + a_3*cos(theta_2 + theta_3) - d_4*sin(theta_2 + theta_3)",
                 "elbow": "a_3*sin(theta_3) + d_4*cos(theta_3)", "wrist": "sin(theta_5)"}),
    ("ur5", {"shoulder": "a_2*cos(theta_2) + a_3*cos(theta_2 + theta_3) + d_5*sin(theta_2 + theta_3 + theta_4)",
             "elbow": "sin(theta_3)", "wrist": "sin(theta_5)"}),
    ("stanford", {"shoulder": "sin(theta_2)", "wrist": "sin(theta_5)"}),
    ("spherical-wrist", {"wrist": "sin(theta_5)"}),
    ("planar-3r", {"elbow": "sin(theta_2)"}),
    ("planar-2r", {"elbow": "sin(theta_2)"}),
    ("cylindrical", {"shoulder": "d_3"}),
])
def test_catalogue_conditions_are_named_from_their_geometry(name, expected):
    named = {k: str(r.condition.factor) for k, r in _by_name(robots.get(name)).items()}
    assert named == expected


def test_a_condition_no_name_fits_stays_unnamed():
    """The Stanford arm's d_3 = 0 puts the wrist centre on axis 2 (not axis 1): no textbook name."""
    d3 = [r for r in read_conditions(robots.stanford()) if str(r.condition.factor) == "d_3"]
    assert len(d3) == 1 and d3[0].name is None and not d3[0].design


def test_the_details_name_the_axes():
    puma = _by_name(robots.puma560())
    assert puma["wrist"].text == "the axes of theta_4 and theta_6 are collinear"
    assert puma["elbow"].text.startswith("the axes of theta_2 and theta_3 and the wrist centre lie in one plane")
    assert "the wrist centre lies in the plane through the axis of theta_1" in puma["shoulder"].text
    assert _by_name(robots.ur5())["wrist"].text == "the axes of theta_4 and theta_6 are parallel"  # offset wrist


def test_single_variable_conditions_are_solved_and_each_root_zeroes_the_factor():
    elbow = _by_name(robots.puma560())["elbow"].condition
    t3 = symkin.coordinates("theta_3")[0]
    a3, d4 = sp.symbols("a_3 d_4", positive=True)
    v, roots = elbow.solution
    assert v == t3 and roots == (sp.atan2(-d4, a3, evaluate=False), sp.atan2(-d4, a3, evaluate=False) + sp.pi)
    assert sp.srepr(roots[0]) == sp.srepr(sp.atan2(-d4, a3, evaluate=False))  # printed as the issue asks
    for r in roots:
        assert sp.simplify(elbow.factor.subs(v, r)) == 0
    # signed lengths (the UR5's a_2, a_3 are real, not positive) and a displacement
    q, d = symkin.coordinates("q_1 d_2")
    A, B, C = sp.symbols("A B C", real=True)
    for f in (A * sp.sin(q) + B * sp.cos(q), A * sp.cos(q) - B * sp.sin(q), sp.sin(q), sp.cos(q)):
        v, roots = condition_roots(f)
        assert v == q and len(roots) == 2
        for r in roots:
            assert sp.simplify(sp.expand_trig(f.subs(v, r))) == 0, (f, r)
        assert not np.isclose(*(float((r - roots[0]).subs({A: 0.7, B: -0.3})) for r in roots))
    assert condition_roots(A * d + B) == (d, (-B / A,))
    assert condition_roots(A * sp.sin(q) + B * sp.cos(q) + C) is None          # roots only for some A, B, C
    assert condition_roots(sp.sin(q) * d + A) is None and condition_roots(A + B) is None
    s5 = _by_name(robots.puma560())["wrist"].condition
    assert s5.solution == (symkin.coordinates("theta_5")[0], (0, sp.pi))


def test_solved_roots_are_where_the_rank_drops():
    """Numeric tier: the Jacobian at θ_3 = atan2(−d_4, a_3) (+ π), other joints random, loses rank."""
    arm = robots.puma560()
    elbow = _by_name(arm)["elbow"].condition
    v, roots = elbow.solution
    Jq = sp.lambdify(arm.coordinates, sp.Matrix(arm.jacobian()).subs(arm.parameters), "numpy")
    J = lambda q: Jq(*q)  # noqa: E731
    rng = np.random.default_rng(3)
    for r in roots:
        q = rng.uniform(-math.pi, math.pi, 6)
        q[2] = float(r.subs(arm.parameters))
        s = np.linalg.svd(np.asarray(J(q), dtype=float), compute_uv=False)
        assert s[-1] / s[0] < 1e-12
        q[2] += 0.3
        assert np.linalg.svd(np.asarray(J(q), dtype=float), compute_uv=False)[-1] > 1e-4


# ---------------------------------------------------------------------------
# The names mean what they say (numerically, from the chain's transforms)
# ---------------------------------------------------------------------------

def test_puma_wrist_elbow_shoulder_geometry():
    arm, rng = robots.puma560(), np.random.default_rng(0)
    fr, named = Frames(arm), _by_name(arm)
    W = lambda q: fr.origin_z(q)[0][4]  # noqa: E731  (O_4 = O_5 = O_6: the wrist centre)
    for q in fr.zeros(named["wrist"].condition.factor, rng):
        a4, a6 = fr.axis(q, 4), fr.axis(q, 6)
        assert _cross_norm(a4[1], a6[1]) < TOL and _distance_to_line(a6[0], a4) < TOL      # collinear
    for q in fr.zeros(named["elbow"].condition.factor, rng):
        assert _coplanar(fr.axis(q, 2), fr.axis(q, 3), W(q)) < TOL
    for q in fr.zeros(named["shoulder"].condition.factor, rng, solve_for=symkin.coordinates("theta_2")[0]):
        assert _in_shoulder_plane(W(q), fr.axis(q, 1), fr.axis(q, 2)) < TOL
    for q in _generic(fr, rng):  # none of it holds at random configurations
        assert _cross_norm(fr.axis(q, 4)[1], fr.axis(q, 6)[1]) > 1e-3
        assert _coplanar(fr.axis(q, 2), fr.axis(q, 3), W(q)) > 1e-4
        assert _in_shoulder_plane(W(q), fr.axis(q, 1), fr.axis(q, 2)) > 1e-4


def test_ur5_wrist_elbow_shoulder_geometry():
    arm, rng = robots.ur5(), np.random.default_rng(1)
    fr, named = Frames(arm), _by_name(arm)
    P = lambda q: fr.origin_z(q)[0][5]  # noqa: E731  (O_5: where axes 5 and 6 meet)
    for q in fr.zeros(named["wrist"].condition.factor, rng):
        assert _cross_norm(fr.axis(q, 4)[1], fr.axis(q, 6)[1]) < TOL
        assert _distance_to_line(fr.axis(q, 6)[0], fr.axis(q, 4)) > 1e-3       # parallel, not collinear
    for q in fr.zeros(named["elbow"].condition.factor, rng):
        assert _coplanar(fr.axis(q, 2), fr.axis(q, 3), fr.axis(q, 4)[0]) < TOL   # axes 2, 3, 4 in one plane
    for q in fr.zeros(named["shoulder"].condition.factor, rng, solve_for=symkin.coordinates("theta_2")[0]):
        assert _in_shoulder_plane(P(q), fr.axis(q, 1), fr.axis(q, 2)) < TOL
    for q in _generic(fr, rng):
        assert _cross_norm(fr.axis(q, 4)[1], fr.axis(q, 6)[1]) > 1e-3
        assert _coplanar(fr.axis(q, 2), fr.axis(q, 3), fr.axis(q, 4)[0]) > 1e-4
        assert _in_shoulder_plane(P(q), fr.axis(q, 1), fr.axis(q, 2)) > 1e-4


def test_stanford_and_spherical_wrist_and_planar_geometry():
    rng = np.random.default_rng(2)
    arm = robots.stanford()
    fr, named = Frames(arm), _by_name(arm)
    for q in fr.zeros(named["shoulder"].condition.factor, rng):
        W = fr.origin_z(q)[0][4]
        assert _in_shoulder_plane(W, fr.axis(q, 1), fr.axis(q, 2)) < TOL
        assert _distance_to_line(W, fr.axis(q, 2)) > 1e-3 and _distance_to_line(W, fr.axis(q, 1)) > 1e-3
    wrist = robots.spherical_wrist()
    fw = Frames(wrist)
    for q in fw.zeros(_by_name(wrist)["wrist"].condition.factor, rng):
        assert _cross_norm(fw.axis(q, 1)[1], fw.axis(q, 3)[1]) < TOL          # the axes of theta_4 and theta_6
    planar = robots.planar_3r()
    fp = Frames(planar)
    for q in fp.zeros(_by_name(planar)["elbow"].condition.factor, rng):
        assert _coplanar(fp.axis(q, 1), fp.axis(q, 2), fp.axis(q, 3)[0]) < TOL


def test_random_chains_are_read_from_their_geometry():
    """Random modified-DH chains: design flags follow the joint variables; the named ones hold geometrically."""
    rng = np.random.default_rng(4)
    # seed 2: RRR, orientation rows, sin(q_2) = 0 makes the axes of q_1 and q_3 parallel
    arm = random_dh_chain(3, seed=2)
    fr, read = Frames(arm), read_conditions(arm)
    assert [r.name for r in read] == ["wrist"] and read[0].text == "the axes of q_1 and q_3 are parallel"
    for q in fr.zeros(read[0].condition.factor, rng):
        assert _cross_norm(fr.axis(q, 1)[1], fr.axis(q, 3)[1]) < TOL
    # seed 0: RRP, position rows: q_3 s_2 - a_2 c_2 = 0 puts the tip on axis 1; q_3 = 0 has no name
    arm = random_dh_chain(3, seed=0)
    fr, read = Frames(arm), read_conditions(arm)
    assert [(str(r.condition.factor), r.name) for r in read] == [("q_3", None),
                                                                ("q_3*sin(q_2) - a_2*cos(q_2)", "shoulder")]
    for q in fr.zeros(read[1].condition.factor, rng, solve_for=symkin.coordinates("q_2")[0]):
        assert _distance_to_line(fr.origin_z(q)[0][-1], fr.axis(q, 1)) < TOL
    for n, seed in [(3, 1), (3, 3), (4, 1)]:
        for r in read_conditions(random_dh_chain(n, seed=seed)):
            assert r.design == r.condition.is_design == (not joint_variables(r.condition.factor))


# ---------------------------------------------------------------------------
# The documents
# ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def documents():
    return {n: robot_derivation(robots.get(n), "singularities") for n in ("puma560", "ur5")}


def test_ur5_document_lists_the_design_apart(documents):
    text = documents["ur5"].to_text()
    flat = " ".join(text.split())
    i, j = flat.index("For this design."), flat.index("Configurations.")
    assert i < flat.index("a_2 = 0") < flat.index("a_3 = 0") < j
    assert j < flat.index("Shoulder singularity.") < flat.index("Elbow singularity.") < flat.index(
        "sin(theta_3) = 0") < flat.index("Wrist singularity.") < flat.index("sin(theta_5) = 0")
    tex = documents["ur5"].to_latex()
    assert r"\paragraph{For this design.}" in tex and r"\paragraph{Configurations.}" in tex
    md = documents["ur5"]._repr_markdown_()
    assert "**For this design.**" in md and "**Elbow singularity.**" in md


def test_puma_document_names_and_solves(documents):
    tex = documents["puma560"].to_latex()
    at = tex.index(r"\paragraph{Configurations.}")
    for s in (r"\paragraph{Shoulder singularity.}", r"a_{2} c_{2} + a_{3} c_{23}", r"\paragraph{Elbow singularity.}",
              r"a_{3} s_{3} + d_{4} c_{3}", r"\paragraph{Wrist singularity.}", r"s_{5}"):
        at = tex.index(s, at)  # in this order, after the determinant
    assert (r"\theta_{3} \in \{\operatorname{atan2}(- d_{4}, a_{3}), \operatorname{atan2}(- d_{4}, a_{3}) + \pi\}"
            in tex)
    assert "For this design" not in tex  # a_2 > 0 is dropped (never zero), not a design condition
    text = " ".join(documents["puma560"].to_text().split())
    assert "(theta_3 in {atan2(-d_4, a_3), atan2(-d_4, a_3) + pi})" in text
    assert "Wrist singularity. The axes of theta_4 and theta_6 are collinear." in text


@pytest.mark.slow
def test_singularity_documents_compile(documents, tmp_path):
    for name, doc in documents.items():
        path = tmp_path / f"{name}.tex"
        path.write_text(doc.to_latex(), encoding="utf-8")
        log = compile_tex(str(path))
        assert "Overfull \\hbox" not in log, name


def test_titles_show_the_robots_name(documents):
    assert documents["puma560"].title == "PUMA 560: singularities"
    assert r"\title{PUMA 560: singularities}" in documents["puma560"].to_latex()
    assert documents["ur5"].to_text().startswith("UR5: singularities\n")
    assert robot_derivation(robots.planar_3r(), "jacobian").title == "Planar 3R manipulator: Jacobian"
    assert set(DISPLAY_NAMES) == set(CATALOGUE)
    arm = symkin.SerialChain.from_dh([{"theta": symkin.coordinates("q_1")[0]}], name="my_arm")
    assert robot_derivation(arm, "fk").title == "my_arm: forward kinematics"   # not a catalogue slug: as given
    assert robot_derivation(robots.planar_3r(), "fk", title="Mine").title == "Mine"


@pytest.mark.slow
def test_the_command_titles_with_the_robots_name():
    p = subprocess.run([sys.executable, "-m", "symkin", "derive", "puma560", "--what", "singularities", "--format",
                        "latex"], capture_output=True, text=True, timeout=300,
                       env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)})
    assert p.returncode == 0, p.stderr
    assert r"\title{PUMA 560: singularities}" in p.stdout and r"\paragraph{Elbow singularity.}" in p.stdout


def test_no_operation_counts_in_a_handout():
    for doc in (robot_derivation(robots.planar_3r(), "jacobian"), robot_derivation(robots.spherical_wrist(), "jacobian")):
        for out in (doc.to_text(), doc.to_latex()):
            assert "common-subexpression" not in out and "operations" not in out


def _notation(tex):
    block = tex[tex.index(r"\paragraph{Notation.}"):]
    return re.findall(r"\$([cs])_\{([^}]*)\} =", block[:block.index("\n")])


def test_notation_lists_alpha_before_beta():
    entries = _notation(euler_derivation("ZYZ").to_latex())
    greek = [i for _, i in entries]
    assert greek.index(r"\alpha") < greek.index(r"\beta") < greek.index(r"\gamma")
    assert entries[:2] == [("c", r"\alpha"), ("s", r"\alpha")]                # cosine before sine
    t2, t10 = symkin.coordinates("theta_2 theta_10")
    d = symkin.Derivation("order")
    d.equation("x", sp.cos(t10) + sp.sin(t2) + sp.cos(t2 + t10))
    assert [e[0] for e in _notation(d.to_latex())] == ["s", "c", "c"]            # joint numbers, then sums
    assert _notation(d.to_latex())[:2] == [("s", "2"), ("c", "10")]


def test_planar_3r_tool_velocity_in_base_is_eqs_17_and_18():
    doc = robot_derivation(robots.planar_3r(), "velocities")
    tex = doc.to_latex()
    rows = {k: next(line for line in tex.splitlines() if line.startswith(k))
            for k in (r"{}^{0}\omega_{\mathrm{Tool}}", r"{}^{0}\mathbf{V}_{\mathrm{Tool}}")}
    assert r"lecture eq.~17" in rows[r"{}^{0}\omega_{\mathrm{Tool}}"]
    assert r"lecture eq.~18" in rows[r"{}^{0}\mathbf{V}_{\mathrm{Tool}}"]
    text = doc.to_text()
    assert re.search(r"\^0 V_Tool = .*\(eq\. 18\)", " ".join(text.split()))
    described = robot_derivation(robots.planar_3r(), "velocities", frame=1).to_latex()
    assert "lecture eq.~18" not in described and "lecture eq.~17" not in described   # only in {0}
