"""Real robot inputs: URDFs with exporters' decimals, published URDFs, DH files in degrees.

* ``data/urdf_decimal/*.urdf`` are a 6-axis UR-like and a 7-axis iiwa-like
  arm written as exporters write them (``1.5708``, ``-1.570796``,
  ``1.57079632679``, ``3.14159``, offsets carrying the ``cos(1.57079632679)``
  residue, fixed base/flange/tool frames). Every decimal angle there is
  within 1e-5 rad of a multiple of π/4 (checked below), so the snapped
  chain agrees with the file as written to 1e-4 and with the file with the
  exact values written out to 1e-12. The expected snaps are derived here
  from the XML with floats (the documented rule: within ``SNAP_TOL`` of a
  multiple of π/4; ``xyz``/``axis`` below ``TINY`` is 0) and, for the iiwa,
  also listed by hand.
* The URDFs of the ``example-robot-data`` package (a test-only dependency;
  located through its installed file list, never a fixed path) are read
  with and without snapping and compared with Pinocchio reading the same
  file.
* A DH file in degrees is refused at load time with a hint, and
  ``angles = "degrees"`` converts exactly.

The Pinocchio comparisons are the peer tier (marked ``peer`` and ``slow``
where they are defined).
"""

import importlib.metadata
import math
import xml.etree.ElementTree as ET
from functools import lru_cache
from pathlib import Path

import numpy as np
import pinocchio as pin  # test extra: a hard requirement, never skipped
import pytest
import sympy as sp

from symkin.io.grammar import RobotFileError
from symkin.io.robot_file import from_toml, from_urdf, to_toml
from symkin.io.urdf import SNAP_TOL, TINY, Snap, URDFChain
from support import DATA, chain_path

pytestmark = pytest.mark.numeric

DATA = DATA / "urdf_decimal"
UR = DATA / "ur_like_6axis.urdf"
IIWA = DATA / "iiwa_like_7axis.urdf"
N_SAMPLES = 20
#: Snapped chain against the file as written: the files' decimals are within 1e-5 of exact.
SNAP_AGREEMENT = 1e-4
EXACT = 1e-12
#: The published URDFs against Pinocchio.
PUBLISHED = 1e-9


# ---------------------------------------------------------------------------
# The test's own reading of a URDF (floats, numpy)
# ---------------------------------------------------------------------------

def _vec(text):
    return [float(x) for x in (text or "").split()]


def _joints(path):
    """name -> dict(type, parent, child, xyz/rpy/axis as (float, text) lists)."""
    out = {}
    for j in ET.parse(path).getroot().findall("joint"):
        o, a = j.find("origin"), j.find("axis")
        get = lambda e, k, d: (e.get(k, d) if e is not None else d).split()
        out[j.get("name")] = dict(type=j.get("type"), parent=j.find("parent").get("link"),
                                  child=j.find("child").get("link"), xyz=get(o, "xyz", "0 0 0"),
                                  rpy=get(o, "rpy", "0 0 0"), axis=get(a, "xyz", "1 0 0"))
    return out




def _expected_snaps(path, tip):
    """``{(joint, field, text): exact float}`` by the documented rule, from the XML's floats."""
    J = _joints(path)
    out = {}
    for jn in chain_path(J, tip):
        j = J[jn]
        for i, t in enumerate(j["rpy"]):
            x = float(t)
            k = round(x / (math.pi / 4))
            if x != 0 and abs(x - k * math.pi / 4) <= SNAP_TOL:
                out[(jn, f"rpy[{i}]", t)] = k * math.pi / 4
        fields = [("xyz", j["xyz"])] + ([("axis", j["axis"])] if j["type"] != "fixed" else [])
        for name, texts in fields:
            for i, t in enumerate(texts):
                if 0 < abs(float(t)) < TINY:
                    out[(jn, f"{name}[{i}]", t)] = 0.0
    return out


def _exact_text(path, snaps):
    """The URDF with each snapped number written as the float of its exact value."""
    root = ET.parse(path).getroot()
    joints = {j.get("name"): j for j in root.findall("joint")}
    for s in snaps:
        name, idx = s.field.split("[")
        elem = joints[s.joint].find("origin" if name in ("xyz", "rpy") else "axis")
        attr = "xyz" if name == "axis" else name
        parts = elem.get(attr).split()
        assert parts[int(idx[:-1])] == s.given
        parts[int(idx[:-1])] = repr(float(s.exact))
        elem.set(attr, " ".join(parts))
    return ET.tostring(root, encoding="unicode")


def _fk_function(chain):
    """The tip pose of ``chain`` as a numpy function (raw products: the unsnapped chains are large)."""
    ch = chain.with_simplify(None)
    return sp.lambdify([list(ch.coordinates)], ch.transform(ch.n_frames), "numpy", cse=True)


class _Pinocchio:
    """Pinocchio's own URDF parser on a text; ``pose(q)`` at the tip for symkin's coordinates ``q``."""

    def __init__(self, text, tip, moving):
        self.model = pin.buildModelFromXML(text)
        self.data = self.model.createData()
        self.frame = self.model.getFrameId(tip)
        self.joints = [self.model.joints[self.model.getJointId(n)] for n in moving]

    def pose(self, q):
        qp = pin.neutral(self.model)
        for jm, v in zip(self.joints, q):
            qp[jm.idx_q:jm.idx_q + jm.nq] = (np.cos(v), np.sin(v)) if jm.nq == 2 else v   # continuous: (cos, sin)
        pin.forwardKinematics(self.model, self.data, qp)
        pin.updateFramePlacements(self.model, self.data)
        return self.data.oMf[self.frame].homogeneous

    def jacobian(self, q):
        """``[v; ω]`` of the tip frame's origin in the base axes, columns in symkin's joint order."""
        self.pose(q)
        qp = pin.neutral(self.model)
        for jm, v in zip(self.joints, q):
            qp[jm.idx_q:jm.idx_q + jm.nq] = (np.cos(v), np.sin(v)) if jm.nq == 2 else v
        J = pin.computeFrameJacobian(self.model, self.data, qp, self.frame, pin.LOCAL_WORLD_ALIGNED)
        return J[:, [jm.idx_v for jm in self.joints]]


def _moving(path, tip):
    J = _joints(path)
    return [jn for jn in chain_path(J, tip) if J[jn]["type"] != "fixed"]


# ---------------------------------------------------------------------------
# Decimal URDFs written here
# ---------------------------------------------------------------------------

FILES = {"ur": (UR, "tcp"), "iiwa": (IIWA, "tool0")}


@lru_cache(maxsize=None)
def _chain(key, snap=True):
    path, tip = FILES[key]
    return from_urdf(path, snap=snap, tip=tip)


@pytest.mark.parametrize("key", sorted(FILES))
def test_report_lists_exactly_the_values_changed(key):
    path, tip = FILES[key]
    chain = _chain(key)
    assert isinstance(chain, URDFChain) and all(isinstance(s, Snap) for s in chain.snapped)
    got = {(s.joint, s.field, s.given): s.exact for s in chain.snapped}
    assert len(got) == len(chain.snapped)
    want = _expected_snaps(path, tip)
    assert set(got) == set(want)
    for k, exact in got.items():
        # exact values: integer multiples of pi/4, or 0
        assert sp.simplify(exact / (sp.pi / 4)).is_integer, (k, exact)
        assert abs(float(exact) - want[k]) < 1e-15, k
        # the files' decimals are within 1e-5 of the exact value (so 1e-4 agreement below is a bound)
        assert abs(float(k[2]) - float(exact)) < 1e-5, k
    assert {f for _, f, _ in got} >= {"rpy[0]", "rpy[2]", "xyz[1]" if key == "iiwa" else "xyz[2]"}


def test_iiwa_report_by_hand():
    rows = [(s.joint, s.field, s.given, s.exact) for s in _chain("iiwa").snapped]
    p = sp.pi
    assert rows == [
        ("world_iiwa_joint", "rpy[2]", "3.14159", p),
        ("iiwa_joint_2", "rpy[0]", "1.5708", p / 2), ("iiwa_joint_2", "rpy[2]", "3.14159", p),
        ("iiwa_joint_3", "rpy[0]", "1.57079632679", p / 2), ("iiwa_joint_3", "rpy[2]", "3.14159265359", p),
        ("iiwa_joint_4", "xyz[1]", "4.89658e-12", 0), ("iiwa_joint_4", "rpy[0]", "1.5708", p / 2),
        ("iiwa_joint_5", "rpy[0]", "-1.570796", -p / 2), ("iiwa_joint_5", "rpy[2]", "3.14159", p),
        ("iiwa_joint_6", "rpy[0]", "1.57079632679", p / 2),
        ("iiwa_joint_7", "rpy[0]", "-1.570796", -p / 2), ("iiwa_joint_7", "rpy[2]", "3.14159", p),
        ("iiwa_ee_tool0", "rpy[2]", "-0.7854", -p / 4),
    ]
    assert str(_chain("iiwa").snapped[0]) == "joint 'world_iiwa_joint' rpy[2]: 3.14159 -> pi"


def _numbers(chain):
    return [e for link in chain.links for e in link.pre if e.is_number]


@pytest.mark.parametrize("key", sorted(FILES))
def test_snapped_placements_are_exact_and_free_of_residue(key):
    chain = _chain(key)
    nums = _numbers(chain)
    floats = [e for e in nums if isinstance(e, sp.Float)]
    # the UR-like tool is tilted by 0.2617994 rad (15 degrees, not a multiple of pi/4): its sines and
    # cosines are the only floats; no snapped value leaves one
    assert len(floats) == (4 if key == "ur" else 0)
    assert all(e == 0 or abs(e) >= TINY for e in nums)
    assert ("tool0-tcp", "rpy[0]", "0.2617994") not in {(s.joint, s.field, s.given) for s in chain.snapped}
    T = chain.transform(chain.n_frames)   # loads and derives in well under a second
    assert not any(isinstance(a, sp.Float) and abs(a) < 1e-6 for a in T.atoms(sp.Float))


@pytest.mark.parametrize("key", sorted(FILES))
def test_snap_false_reads_every_number_as_written(key):
    path, _ = FILES[key]
    raw = _chain(key, False)
    assert raw.snapped == ()
    nums = _numbers(raw)
    assert any(isinstance(e, sp.Float) and abs(e) < 1e-5 for e in nums)   # cos(1.5708) = -3.7e-6 and the like
    residue = {"ur": "-2.044881182297852e-11", "iiwa": "4.89658e-12"}[key]
    assert sp.Rational(residue) in nums
    assert sp.Rational(residue) not in _numbers(_chain(key))


def test_snap_tolerance_can_be_narrowed_or_turned_off():
    strict = from_urdf(IIWA, snap=1e-6)
    given = {s.given for s in strict.snapped}
    # 1.5708 (3.7e-6 from pi/2), 3.14159 (2.7e-6) and -0.7854 (1.8e-6) stay; -1.570796 (3.3e-7) and the
    # 12-digit values snap; the residue offset is zeroed whatever the angle tolerance
    assert given == {"1.57079632679", "3.14159265359", "-1.570796", "4.89658e-12"}
    assert from_urdf(IIWA, snap=0).snapped == () and from_urdf(IIWA, snap=False).snapped == ()
    wide = from_urdf('<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="revolute">'
                     '<parent link="a"/><child link="b"/><origin rpy="1.571 0 0"/><axis xyz="0 0 1"/></joint></robot>',
                     snap=1e-3)
    assert [(s.given, s.exact) for s in wide.snapped] == [("1.571", sp.pi / 2)]
    for bad in (-1e-4, 0.5, float("nan"), "1e-4", 1):
        with pytest.raises(RobotFileError, match="snap must be True, False or a tolerance"):
            from_urdf(IIWA, snap=bad)


@pytest.mark.peer
@pytest.mark.slow
@pytest.mark.parametrize("key", sorted(FILES))
def test_unsnapped_file_takes_the_float_route_and_matches_pinocchio(key, rng):
    """snap=False: decimals kept as written, so form='auto' takes the program (numbers folded link by
    link; the closed form of the 6-axis one takes 16 s and 13,000 operations) -- and it is right."""
    path, tip = FILES[key]
    chain = _chain(key, snap=False)
    J = chain.jacobian()
    assert J.form == "program" and _chain(key).jacobian().form == "closed"
    f = J.lambdify()
    peer = _Pinocchio(path.read_text(), tip, _moving(path, tip))
    for q in rng.uniform(-np.pi, np.pi, (N_SAMPLES, chain.dof)):
        np.testing.assert_allclose(f(q), peer.jacobian(q), rtol=0, atol=EXACT)


def test_mimic_offsets_snap_as_angles_or_lengths():
    text = ('<robot name="r"><link name="a"/><link name="b"/><link name="c"/><link name="d"/>'
            '<joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>'
            '<joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>'
            '<mimic joint="j1" multiplier="1" offset="1.5708"/></joint>'
            '<joint name="j3" type="prismatic"><parent link="c"/><child link="d"/><axis xyz="3e-12 0 1"/>'
            '<mimic joint="j1" multiplier="1" offset="2e-10"/></joint></robot>')
    ch = from_urdf(text)
    assert [(s.joint, s.field, s.exact) for s in ch.snapped] == [
        ("j2", "mimic offset", sp.pi / 2), ("j3", "axis[0]", 0), ("j3", "mimic offset", 0)]
    assert ch.links[1].joint.driven.angle == ch.coordinates[0] + sp.pi / 2
    assert list(ch.links[2].joint.driven.axis) == [0, 0, 1]
    assert from_urdf(text, snap=False).links[1].joint.driven.angle == ch.coordinates[0] + sp.Rational("1.5708")


@pytest.mark.peer
@pytest.mark.slow
@pytest.mark.parametrize("key", sorted(FILES))
def test_snapped_fk_matches_pinocchio(key, rng):
    """The snapped chain: 1e-4 from the file as written, 1e-12 from the file with the exact values."""
    path, tip = FILES[key]
    chain = _chain(key)
    fk = _fk_function(chain)
    moving = _moving(path, tip)
    assert len(moving) == chain.dof
    as_written = _Pinocchio(path.read_text(), tip, moving)
    exact = _Pinocchio(_exact_text(path, chain.snapped), tip, moving)
    raw = _fk_function(_chain(key, False))
    worst = 0.0
    for q in rng.uniform(-np.pi, np.pi, (N_SAMPLES, chain.dof)):
        T = fk(q)
        assert np.allclose(T, exact.pose(q), rtol=0, atol=EXACT)
        assert np.allclose(raw(q), as_written.pose(q), rtol=0, atol=EXACT)   # snap=False is the file itself
        worst = max(worst, np.abs(T - as_written.pose(q)).max())
    assert 1e-9 < worst <= SNAP_AGREEMENT   # snapping moved the frames, by less than 1e-4


# ---------------------------------------------------------------------------
# Published URDFs: the example-robot-data package
# ---------------------------------------------------------------------------

#: (file below the package's robots/ folder, tip)
PUBLISHED_ARMS = [
    ("ur_description/urdf/ur5_robot.urdf", "tool0"),                       # 1.57079632679, 3.14159265359; branched
    ("panda_description/urdf/panda.urdf", "panda_hand_tcp"),               # float pi/2, -pi/4; branched: fingers
    ("xarm_description/urdf/xarm7.urdf", "link_eef"),                      # 1.5708
    ("kinova_description/robots/kinova.urdf", "j2s6s200_link_finger_tip_1"),   # continuous joints, 0.649 rad; branched
]


@lru_cache(maxsize=None)
def _published(rel):
    dist = importlib.metadata.distribution("example-robot-data")
    hits = [f for f in dist.files or () if str(f).replace("\\", "/").endswith("robots/" + rel)]
    assert len(hits) == 1, f"example-robot-data ships {rel!r} {len(hits)} times"
    path = Path(dist.locate_file(hits[0]))
    assert path.is_file(), path
    return path


@pytest.mark.peer
@pytest.mark.slow
@pytest.mark.parametrize("rel,tip", PUBLISHED_ARMS, ids=[a[0].split("/")[-1][:-5] for a in PUBLISHED_ARMS])
def test_published_urdf_fk_matches_pinocchio(rel, tip, rng):
    path = _published(rel)
    text = path.read_text()
    moving = _moving(path, tip)
    snapped, raw = from_urdf(path, tip=tip), from_urdf(path, tip=tip, snap=False)
    assert snapped.dof == raw.dof == len(moving) >= 6
    assert snapped.snapped and raw.snapped == ()   # each of these files has decimals that snap
    assert {(s.joint, s.field, s.given) for s in snapped.snapped} == set(_expected_snaps(path, tip))
    f_snap, f_raw = _fk_function(snapped), _fk_function(raw)
    as_written = _Pinocchio(text, tip, moving)
    exact = _Pinocchio(_exact_text(path, snapped.snapped), tip, moving)
    for q in rng.uniform(-np.pi, np.pi, (N_SAMPLES, raw.dof)):
        assert np.allclose(f_raw(q), as_written.pose(q), rtol=0, atol=PUBLISHED)
        assert np.allclose(f_snap(q), exact.pose(q), rtol=0, atol=PUBLISHED)
        assert np.allclose(f_snap(q), as_written.pose(q), rtol=0, atol=SNAP_AGREEMENT)


# ---------------------------------------------------------------------------
# DH files in degrees
# ---------------------------------------------------------------------------

#: The KUKA LBR iiwa 14 (standard DH) with its angles written in degrees.
IIWA_DEGREES = """
name = "iiwa14"
convention = "standard"
variables = ["q_1", "q_2", "q_3", "q_4", "q_5", "q_6", "q_7"]
[[rows]]
d = 0.36
alpha = -90
theta = "q_1"
[[rows]]
alpha = 90
theta = "q_2"
[[rows]]
d = 0.42
alpha = 90
theta = "q_3"
[[rows]]
alpha = -90
theta = "q_4"
[[rows]]
d = 0.4
alpha = -90
theta = "q_5"
[[rows]]
alpha = 90
theta = "q_6"
[[rows]]
d = 0.126
theta = "q_7"
"""


def _radians_text():
    out = IIWA_DEGREES
    for deg, rad in (("alpha = -90", 'alpha = "-pi/2"'), ("alpha = 90", 'alpha = "pi/2"')):
        out = out.replace(deg, rad)
    return out


def test_dh_angles_in_degrees_are_refused_with_a_hint():
    with pytest.raises(RobotFileError) as info:
        from_toml(IIWA_DEGREES, "iiwa14.toml")
    msg = str(info.value)
    assert msg == ('iiwa14.toml: row 1: alpha = -90 looks like degrees (larger than 2*pi in magnitude); '
                   'write -pi/2 or set `angles = "degrees"`')
    for text, where, hint in [
        ('variables = ["q"]\n[[rows]]\ntheta = "q + 90"', "row 1: theta = 'q \\+ 90'", "write pi/2 or"),
        ('variables = ["q"]\n[[rows]]\ntheta = "q"\n[[rows]]\nalpha = "45"\ntheta = "-30"', "row 2: alpha = '45'",
         "write pi/4 or"),
        ('variables = ["q"]\nreal = ["phi"]\n[values]\nphi = 180\n[[rows]]\ntheta = "q + phi"', "values.phi = 180",
         "write pi or"),
        ('variables = ["d_1"]\n[[rows]]\ntheta = 12.34\nd = "d_1"', "row 1: theta = 12.34", "write 617\\*pi/9000 or"),
    ]:
        with pytest.raises(RobotFileError, match=f"{where} looks like degrees .*; {hint} set `angles = \"degrees\"`"):
            from_toml(text)
    with pytest.raises(RobotFileError, match=r"row 1: theta = 'q \+ 3\*pi' is larger than 2\*pi"):
        from_toml('variables = ["q"]\n[[rows]]\ntheta = "q + 3*pi"')
    # 2*pi itself, and the lengths, are not angles to check
    assert from_toml('variables = ["q"]\n[[rows]]\ntheta = "q - 2*pi"\nd = 90\na = 1000').dof == 1


def test_angles_degrees_converts_exactly():
    deg = from_toml('angles = "degrees"\n' + IIWA_DEGREES)
    rad = from_toml(_radians_text())
    assert deg.links == rad.links
    assert [link.dh[1] for link in deg.links] == [-sp.pi / 2, sp.pi / 2, sp.pi / 2, -sp.pi / 2, -sp.pi / 2,
                                                  sp.pi / 2, 0]
    text = '''angles = "degrees"
variables = ["q_1", "q_2", "d_3"]
real = ["phi"]
positive = ["l"]
[values]
phi = 30
l = 90
[[rows]]
theta = "q_1 + 45"
alpha = 180
[[rows]]
theta = "q_2 + phi"
alpha = -270
a = "l"
[[rows]]
theta = 12.34
d = "d_3"
'''
    ch = from_toml(text)
    q1, q2 = ch.coordinates[:2]
    phi, l = sp.Symbol("phi", real=True), sp.Symbol("l", positive=True)
    assert [link.dh[1:] for link in ch.links] == [
        (sp.pi, 0, 0, q1 + sp.pi / 4), (-sp.pi * 3 / 2, l, 0, q2 + phi), (0, 0, ch.coordinates[2], sp.Rational(1234, 100) * sp.pi / 180)]
    assert ch.parameters == {phi: sp.pi / 6, l: 90}   # a length is never converted
    # written back in radians, read back the same
    back = from_toml(to_toml(ch))
    assert back.links == ch.links and back.parameters == ch.parameters


def test_angles_key_is_checked():
    for text, msg in [
        ('angles = "grad"\nvariables = ["q"]\n[[rows]]\ntheta = "q"', 'angles must be "radians" or "degrees"'),
        ('angles = "degrees"\nvariables = ["q"]\n[[rows]]\ntheta = "q"\nalpha = "pi/2"',
         "row 1: alpha = 'pi/2' uses pi, but the file says angles = \"degrees\""),
        ('angles = "degrees"\nvariables = ["q"]\nreal = ["k"]\n[values]\nk = 2\n[[rows]]\ntheta = "q + k"\na = "k"',
         "values.k: 'k' is used both in an angle and in a length"),
    ]:
        with pytest.raises(RobotFileError, match=msg):
            from_toml(text)
    assert from_toml('angles = "radians"\n' + _radians_text()).links == from_toml(_radians_text()).links
