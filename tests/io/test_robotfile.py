"""Robot files: TOML round trip, URDF against DH and Pinocchio, hostile files."""

import os

import numpy as np
import pinocchio as pin  # test extra: a hard requirement, never skipped
import pytest
import sympy as sp

import symkin
from symkin import robots
from symkin.io.robot_file import MAX_FILE_BYTES, RobotFileError, from_toml, from_urdf, load, parse_expr, to_toml
from support import DATA, EXACT_TOL
from support import LONG_ARMS, slow_when

pytestmark = pytest.mark.symbolic

DATA = os.path.join(DATA)


@pytest.mark.parametrize("name", slow_when(sorted(robots.CATALOGUE), LONG_ARMS))
def test_toml_round_trip_is_identical(name, tmp_path):
    ch = robots.get(name)
    path = tmp_path / f"{name}.toml"
    path.write_text(to_toml(ch))
    back = load(path)
    assert back.links == ch.links
    assert back.parameters == ch.parameters and back.name == ch.name
    assert to_toml(back) == to_toml(ch)


def test_toml_reads_exact_values_and_symbols():
    text = '''
name = "two"
variables = ["q_1", "q_2"]
positive = ["l"]
[values]
l = 0.5
[[rows]]
theta = "q_1 + pi/2"
[[rows]]
alpha = "-pi/2"
a = "l"
d = "q_2"
'''
    ch = from_toml(text)
    l = sp.Symbol("l", positive=True)
    assert ch.kinds == ("R", "P") and ch.parameters == {l: sp.Rational(1, 2)}
    assert ch.links[0].dh[4] == symkin.Coordinate("q_1") + sp.pi / 2


def test_expression_grammar():
    q = sp.Symbol("q")
    assert parse_expr("(1 + 2) * q / 4 - -pi", {"q": q}) == 3 * q / 4 + sp.pi
    assert parse_expr("0.4318") == sp.Rational(4318, 10000)
    assert parse_expr("1e-3") == sp.Rational(1, 1000)
    for bad, msg in [("__import__('os')", "unexpected character"), ("os.system", "unexpected character"),
                     ("exec(1)", "function calls are not allowed"), ("q ** 2", "powers are not allowed"),
                     ("lambda: 1", "unexpected character"), ("x", "unknown name 'x'"), ("1/0", "division by zero"),
                     ("(" * 40 + "1" + ")" * 40, "nested deeper"), ("1 +", "incomplete"), ("", "empty"),
                     ("a" * 600, "longer than")]:
        with pytest.raises(RobotFileError, match=msg):
            parse_expr(bad, {"q": q})


@pytest.mark.parametrize("text,msg", [
    ('name = "x"\nrows = [{theta = "q"}]\nvariables = ["q"]\nshell = "rm -rf /"', "unknown key 'shell'"),
    ('variables = ["q"]\n[[rows]]\ntheta = "q"\nlength = 1', r"row 1: unknown key 'length'"),
    ('variables = ["q"]\n[[rows]]\ntheta = "__import__(\'os\').system(\'true\')"', "row 1: theta"),
    ('variables = ["q"]\n[[rows]]\ntheta = "q"\nd = "q"', "both theta and d"),
    ('variables = ["q"]', "needs a non-empty array"),
    ('variables = ["q"]\npositive = ["q"]\n[[rows]]\ntheta = "q"', "both a variable and a parameter"),
    ('this is not toml', "not valid TOML"),
    ('variables = ["q"]\n[values]\nz = 1\n[[rows]]\ntheta = "q"', "not a parameter"),
])
def test_hostile_or_broken_toml(text, msg):
    with pytest.raises(RobotFileError, match=msg):
        from_toml(text)


def test_huge_file_refused_without_reading_it(tmp_path):
    big = tmp_path / "big.toml"
    with open(big, "wb") as fh:
        fh.seek(100 * 1024 * 1024)
        fh.write(b"\n")
    with pytest.raises(RobotFileError, match="larger than"):
        load(big)
    with pytest.raises(RobotFileError, match="larger than"):
        from_toml("#" * (MAX_FILE_BYTES + 1))


def test_xml_entity_expansion_refused():
    bomb = ('<?xml version="1.0"?><!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;">]>'
            '<robot name="x">&lol2;</robot>')
    with pytest.raises(RobotFileError, match="entity"):
        from_urdf(bomb)


@pytest.mark.parametrize("xml,msg", [
    ('<robot name="r"><link name="a"/><joint name="j" type="revolute"><parent link="a"/><child link="b"/></joint></robot>',
     "link 'b', which is not defined"),
    ('<robot name="r"><link name="a"/><link name="b"/>'
     '<joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>'
     '<joint name="j2" type="fixed"><parent link="b"/><child link="a"/></joint></robot>', "loop"),
    ('<robot name="r"><link name="a"/><link name="b"/><link name="c"/>'
     '<joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>'
     '<joint name="j2" type="fixed"><parent link="c"/><child link="b"/></joint></robot>', "child of two joints"),
    ('<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="floating"><parent link="a"/>'
     '<child link="b"/></joint></robot>', "type 'floating'"),
    ('<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="revolute"><parent link="a"/>'
     '<child link="b"/><origin xyz="1 2"/></joint></robot>', "expected 3 numbers"),
    ('<robot><unclosed></robot>', "not well-formed"),
    ('<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="revolute"><parent link="a"/>'
     '<child link="b"/><axis xyz="0 0 0"/></joint></robot>', "zero length"),
])
def test_broken_urdf(xml, msg):
    with pytest.raises((RobotFileError, symkin.DHError), match=msg):
        from_urdf(xml)


def _fk_tip(chain, q):
    f = symkin.lambdify([chain.coordinates], chain.transform(chain.n_frames), params=chain.parameters)
    return f(q)


@pytest.mark.parametrize("urdf,name", [("ur5.urdf", "ur5"),
                                       pytest.param("panda.urdf", "panda", marks=pytest.mark.slow)])
def test_urdf_matches_dh_catalogue(urdf, name, rng):
    u = from_urdf(os.path.join(DATA, urdf))
    dh = robots.get(name, numeric=True)
    assert u.dof == dh.dof
    Q = rng.uniform(-np.pi, np.pi, (50, dh.dof))
    # the URDF's last frame is the DH tip (the Panda's flange is a fixed frame in both)
    assert np.allclose(_fk_tip(u, Q), _fk_tip(dh, Q), atol=1e-12)
    # Jacobians too
    Ju = symkin.lambdify([u.coordinates], u.jacobian(frame=0).matrix)(Q)
    Jd = symkin.lambdify([dh.coordinates], dh.jacobian(frame=0).matrix)(Q)
    assert np.allclose(Ju, Jd, atol=1e-12)


def test_urdf_snap_gives_exact_constants():
    u = from_urdf(os.path.join(DATA, "panda.urdf"))   # snap=True is the default
    dh = robots.panda(numeric=True)
    assert symkin.trig_equal(u.transform(u.n_frames), dh.transform(dh.n_frames))
    assert u.links[1].pre[1, 2] == 1  # rpy -π/2 about x, exactly
    quarter = ('<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="revolute">'
               '<parent link="a"/><child link="b"/><origin rpy="0.7853981633974483 0 0"/><axis xyz="0 0 1"/>'
               '</joint></robot>')
    raw, snapped = from_urdf(quarter, snap=False), from_urdf(quarter)
    assert snapped.links[0].pre[1, 1] == sp.sqrt(2) / 2
    assert isinstance(raw.links[0].pre[1, 1], sp.Float) and abs(float(raw.links[0].pre[1, 1]) - 2 ** -0.5) < 1e-15


@pytest.mark.peer
@pytest.mark.slow
@pytest.mark.parametrize("urdf", ["ur5.urdf", "panda.urdf"])
def test_urdf_matches_pinocchio_parser(urdf, rng):
    path = os.path.join(DATA, urdf)
    model = pin.buildModelFromUrdf(path)
    data = model.createData()
    u = from_urdf(path)
    fT = symkin.lambdify([u.coordinates], u.transform(u.n_frames))
    fJ = symkin.lambdify([u.coordinates], u.jacobian(frame=0).matrix)
    tip = model.getFrameId(model.frames[-1].name)
    for _ in range(30):
        q = rng.uniform(-np.pi, np.pi, model.nq)
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        assert np.allclose(data.oMf[tip].homogeneous, fT(q), atol=EXACT_TOL)
        Jp = pin.computeFrameJacobian(model, data, q, tip, pin.LOCAL_WORLD_ALIGNED)
        assert np.allclose(Jp, fJ(q), atol=EXACT_TOL)


def test_load_checks_extension_and_existence(tmp_path):
    with pytest.raises(OSError, match="no such robot file"):
        load(tmp_path / "nope.toml")
    p = tmp_path / "robot.yaml"
    p.write_text("x: 1")
    with pytest.raises(RobotFileError, match="unknown robot file type"):
        load(p)


def test_urdf_to_toml_refused():
    with pytest.raises(RobotFileError, match="only chains built from DH rows"):
        to_toml(from_urdf(os.path.join(DATA, "ur5.urdf")))
