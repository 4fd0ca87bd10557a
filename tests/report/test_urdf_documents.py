"""Documents of URDF robots (issue 25.3): constants named once with their values, joints as the file has them.

Before, a URDF robot's document showed a DH table of "(general joint)" rows
and exact rationals of the file's decimals (``-2183/20000 - 823 c_6/10000``,
``det J = -26673 s_4 s_6 (...)/3200000000``). Now its lengths are named
``l_1, l_2, ...`` (:func:`symkin.model.constants.name_constants`), listed
once with their values in metres, or shown as decimals of a stated
precision (``constants="decimal"``); its joint table is the file's own text.
"""

import importlib.metadata
import re
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from symkin import SerialChain, coordinates, robots
from symkin.cli import main
from symkin.errors import InputError, InputTypeError
from symkin.io.urdf import from_urdf
from symkin.model.constants import name_constants, named_constants
from symkin.model.joints import Revolute, Step, transform
from symkin.report.lecture_documents import robot_derivation
from symkin.report.urdf_documents import (document_chain, urdf_joint_table_latex, urdf_joint_table_markdown,
                                          urdf_joint_table_text)
from symkin.core.latex import escape_text
from symkin.report.markdown import escape_markdown
from support import DATA, EXACT_TOL
from support.latex import compile_tex, pages

pytestmark = pytest.mark.symbolic

UR5 = DATA / "ur5.urdf"
PANDA = DATA / "panda.urdf"
N_SAMPLES = 20

#: The exact values of tests/data/ur5.urdf's lengths, in order of first appearance along the chain.
UR5_LENGTHS = ["0.089159", "0.425", "0.39225", "0.10915", "0.09465", "0.0823"]

TWO_JOINTS = """<robot name="two"><link name="base"/><link name="upper"/><link name="fore"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
    <origin xyz="0 0 0.3" rpy="1.5707963 0 0.2618"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><axis xyz="0 0 1"/>
    <origin xyz="-0.3 0.1234 0"/></joint></robot>"""


def _published(rel):
    dist = importlib.metadata.distribution("example-robot-data")
    hits = [f for f in dist.files or () if str(f).replace("\\", "/").endswith("robots/" + rel)]
    assert len(hits) == 1, f"example-robot-data ships {rel!r} {len(hits)} times"
    return Path(dist.locate_file(hits[0]))


def _brace_group(s, k):
    """``(content, end)`` of the brace group opening at ``s[k] == "{"``."""
    assert s[k] == "{"
    depth = 0
    for j in range(k, len(s)):
        depth += {"{": 1, "}": -1}.get(s[j], 0)
        if depth == 0:
            return s[k + 1:j], j + 1
    raise AssertionError("unbalanced braces")


def long_rationals(tex):
    r"""The ``\frac``\ s and ``p/q`` of a document whose denominator starts with an integer past 1000."""
    found = []
    for m in re.finditer(r"\\frac\s*(?=\{)", tex):
        _, end = _brace_group(tex, m.end())
        den, _ = _brace_group(tex, end)
        lead = re.match(r"\s*(\d+)", den)
        if lead and int(lead.group(1)) > 1000:
            found.append(den)
    found += [m.group(0) for m in re.finditer(r"\d+/(\d+)", tex) if int(m.group(1)) > 1000]
    return found


def _jacobian_function(chain, params=None):
    J = chain.jacobian(form="closed").matrix
    if params:
        J = J.xreplace({k: sp.sympify(v) for k, v in params.items()})
    return sp.lambdify([chain.coordinates], J, "numpy")


# -- naming: symbolic -------------------------------------------------------

def test_ur5_lengths_are_named_once_in_order_and_give_the_numbers_back():
    chain = from_urdf(UR5)
    named = name_constants(chain)
    assert [str(k) for k in named.parameters] == [f"l_{k}" for k in range(1, 7)]
    assert list(named.parameters.values()) == [sp.Rational(x) for x in UR5_LENGTHS]
    assert all(k.is_positive for k in named.parameters)
    back = named.subs(named.parameters)
    for a, b in zip(back.steps, chain.steps):
        assert a.pre == b.pre and a.post == b.post
    assert [s.name for s in named.steps] == [s.name for s in chain.steps]
    assert [getattr(s, "joint_name", None) for s in named.steps] == [getattr(s, "joint_name", None)
                                                                     for s in chain.steps]


def test_equal_magnitudes_share_a_name_and_the_sign_stays():
    q1, q2, q3 = coordinates("theta_1:4")
    chain = SerialChain((Step(Revolute(q1), transform(p=(0, 0, sp.Rational(1, 10)))),
                         Step(Revolute(q2), transform(p=(-sp.Rational(1, 10), sp.Rational(1, 4), 0))),
                         Step(Revolute(q3), post=transform(p=(0, -sp.Rational(1, 4), 0)))))
    named = name_constants(chain)
    l1, l2 = named.parameters
    assert named.parameters == {l1: sp.Rational(1, 10), l2: sp.Rational(1, 4)}
    assert named.steps[0].pre[:3, 3].T.tolist() == [[0, 0, l1]]
    assert named.steps[1].pre[:3, 3].T.tolist() == [[-l1, l2, 0]]
    assert named.steps[2].post[:3, 3].T.tolist() == [[0, -l2, 0]]
    uses = {c.symbol: [(u.frame, u.where, u.axis, u.sign) for u in c.uses] for c in named_constants(chain)}
    assert uses[l1] == [(1, "pre", "z", 1), (2, "pre", "x", -1)]
    assert uses[l2] == [(2, "pre", "y", 1), (3, "post", "y", -1)]


def test_names_skip_the_symbols_the_chain_already_uses():
    l1 = sp.Symbol("l_1", positive=True)
    l2, = coordinates("l_2")           # a joint variable named like a length
    q1, = coordinates("theta_1")
    chain = SerialChain((Step(Revolute(q1), transform(p=(l1, 0, sp.Rational(1, 2)))), Step(Revolute(l2))),
                        parameters={l1: 1})
    named = name_constants(chain)
    assert [str(k) for k in named.parameters] == ["l_1", "l_3"]
    assert named.parameters[sp.Symbol("l_3", positive=True)] == sp.Rational(1, 2)


def test_rotations_dh_rows_and_named_chains_are_left_as_they_are():
    chain = from_urdf(TWO_JOINTS)
    named = name_constants(chain)
    for a, b in zip(named.steps, chain.steps):
        assert a.pre[:3, :3] == b.pre[:3, :3]          # pi/2 exact, the 15-degree yaw's floats kept
    assert chain.steps[0].pre[:3, :3].atoms(sp.Float)
    puma = robots.puma560()
    assert name_constants(puma) is puma                 # DH rows: their table already names the constants
    assert name_constants(named) is named               # nothing left to name


def test_bad_input_is_named():
    with pytest.raises(InputTypeError, match="takes a chain, not int"):
        name_constants(42)
    with pytest.raises(InputError, match="constants must be one of .*not 'roman'"):
        document_chain(from_urdf(TWO_JOINTS), "roman")
    for digits in (0, 16, 2.5, True):
        with pytest.raises(InputError, match="digits is the number of significant digits"):
            document_chain(from_urdf(TWO_JOINTS), "decimal", digits)
    with pytest.raises(InputError, match="constants must be one of"):
        robot_derivation(from_urdf(TWO_JOINTS), "fk", constants="named ")


# -- the documents --------------------------------------------------------------

@pytest.fixture(scope="module")
def ur5_jacobian():
    return robot_derivation(from_urdf(UR5), "jacobian")


def test_a_urdf_document_names_its_constants_and_has_no_long_rationals(ur5_jacobian):
    tex, text = ur5_jacobian.to_latex(), ur5_jacobian.to_text()
    assert long_rationals(tex) == [] and long_rationals(text) == []
    assert "2183" not in tex and "(general joint)" not in tex and "Denavit" not in tex
    for k, value in enumerate(UR5_LENGTHS, start=1):    # listed once, in metres
        assert tex.count(f"$l_{{{k}}}$ & {value}~m &") == 1
        assert re.search(rf"^l_{k} +{re.escape(value)} m ", text, re.M)
    J = dict(ur5_jacobian.equations)["{}^{0}[J]"]
    assert {str(s) for s in J.free_symbols} >= {f"l_{k}" for k in range(2, 7)}   # l_1: the base height


def test_the_exact_constants_are_still_there_when_asked_for():
    tex = robot_derivation(from_urdf(TWO_JOINTS), "fk", constants="exact").to_latex()
    assert long_rationals(tex)       # 1234/10000 = 617/5000: what the option asks for (and what "auto" avoids)
    assert long_rationals(robot_derivation(from_urdf(TWO_JOINTS), "fk").to_latex()) == []


def test_the_joint_table_is_the_urdfs_own_text(ur5_jacobian):
    chain = from_urdf(UR5)
    tex, text, md = urdf_joint_table_latex(chain), urdf_joint_table_text(chain), urdf_joint_table_markdown(chain)
    rows = [("joint_1", "base_link", "shoulder_link", "0 0 0.089159", "0 0 0"),
            ("joint_2", "shoulder_link", "upper_arm_link", "0 0 0", "1.5707963267948966 0 0"),
            ("joint_6", "wrist_2_link", "wrist_3_link", "0 0.0823 0", "-1.5707963267948966 0 0")]
    for name, parent, child, xyz, rpy in rows:
        assert f"{escape_text(name)} & revolute & {escape_text(parent)} $\\to$ {escape_text(child)} \\\\" in tex
        assert f"& 0 0 1 & {xyz} & {rpy} \\\\" in tex          # too wide for one table: two, row by row
        assert re.search(rf"^\d  {name} +revolute  {parent} -> {child}$", text, re.M)
        assert re.search(rf"^\d  0 0 1  {re.escape(xyz)} +{re.escape(rpy)}$", text, re.M)
        assert f"| {escape_markdown(name)} | revolute | {escape_markdown(parent)} → {escape_markdown(child)} |" in md
    assert tex in ur5_jacobian.to_latex()
    assert ur5_jacobian._repr_markdown_().count("| revolute |") == 6


def test_the_joint_table_shows_fixed_and_defaulted_joints():
    text = urdf_joint_table_latex(from_urdf("""<robot name="t"><link name="a"/><link name="b"/><link name="c"/>
      <joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint>
      <joint name="tool" type="fixed"><parent link="b"/><child link="c"/><origin xyz="0 0 0.1"/></joint>
      </robot>"""))
    assert "{}1 & j & continuous & a $\\to$ b & 1 0 0 & 0 0 0 & 0 0 0 \\\\" in text      # URDF's default axis
    assert "{}2 & tool & fixed & b $\\to$ c &  & 0 0 0.1 & 0 0 0 \\\\" in text


HOSTILE = [r"\input{x}", "a&amp;b", "50%", "#1", "x^y_z", "[30cm]", "~", "{", "$x$"]


def _hostile_urdf():
    names = [f"n{k}{h}" for k, h in enumerate(HOSTILE)]
    links = "".join(f'<link name="{n}L"/>' for n in ["root"] + names)
    joints, parent = "", "rootL"
    for n in names:
        joints += (f'<joint name="{n}" type="revolute"><parent link="{parent}"/><child link="{n}L"/>'
                   f'<axis xyz="0 0 1"/><origin xyz="0.1 0 0"/></joint>')
        parent = f"{n}L"
    return f'<robot name="hostile">{links}{joints}</robot>', [n.replace("&amp;", "&") for n in names]


def test_hostile_names_are_text_in_every_format():
    text, names = _hostile_urdf()
    chain = from_urdf(text)
    tex, md = urdf_joint_table_latex(chain), urdf_joint_table_markdown(chain)
    for n in names:
        assert escape_text(n) in tex and escape_markdown(n) in md
    assert r"\input{" not in tex and "$x$" not in tex and "50%" not in tex
    assert "&amp;b" not in tex and "<" not in md.replace("&lt;", "")


@pytest.mark.slow
def test_hostile_names_compile(tmp_path):
    text, _ = _hostile_urdf()
    chain = from_urdf(text, tip="n4x^y_zL")
    path = tmp_path / "hostile.tex"
    robot_derivation(chain, "fk").write(str(path))
    assert pages(compile_tex(str(path))) >= 1


def test_decimals_of_a_stated_precision():
    chain = from_urdf(TWO_JOINTS)
    doc = robot_derivation(chain, "fk", constants="decimal", digits=3, form="closed")
    tex, text = doc.to_latex(), doc.to_text()
    assert "Numbers are shown as decimals rounded to 3 significant digits (lengths in metres)." in text
    assert long_rationals(tex) == [] and "l_{" not in tex and "parameter & value" not in tex
    T = doc.equations[-1][1]
    assert not {s for s in T.free_symbols if s.name.startswith("l_")}
    assert all(f._prec == sp.Float(1, 3)._prec for f in T.atoms(sp.Float))   # cos 15 degrees too
    exact = chain.transform(2)
    q = {c: v for c, v in zip(chain.coordinates, (0.3, -1.1))}
    assert np.allclose(np.array(T.subs(q), float), np.array(exact.subs(q), float), atol=2e-3)
    assert "shoulder & revolute" in tex          # the joints as written, whatever the numbers
    program = robot_derivation(chain, "fk", constants="decimal", digits=3)   # auto: the program form
    assert all(f._prec == sp.Float(1, 3)._prec for _, e in program.equations for f in e.atoms(sp.Float))


def test_unsnapped_angles_keep_their_numbers_shown_as_decimals():
    # auto: names for the lengths of a URDF with unsnapped decimal angles would multiply the closed form's
    # cost (the 6-axis size file's singular set took 86 s named, 14 s in numbers): numbers, as decimals
    path = DATA / "size" / "decimal_6r.urdf"
    raw = from_urdf(path)
    chain, numbers = document_chain(raw, "auto")
    assert chain is raw and numbers == {}
    doc = robot_derivation(from_urdf(TWO_JOINTS, snap=False), "fk", form="closed")
    tex, text = doc.to_latex(), doc.to_text()
    assert long_rationals(tex) == [] and "l_{" not in tex
    assert "Numbers are shown as decimals rounded to 6 significant digits (lengths in metres)." in text
    assert document_chain(from_urdf(DATA / "ur5.urdf"), "auto")[1] is None     # snapped: named, as before


def test_a_catalogue_robot_keeps_its_document_unless_asked():
    puma = robots.puma560()
    assert robot_derivation(puma, "fk").to_latex() == robot_derivation(puma, "fk", constants="exact").to_latex()
    doc = robot_derivation(puma, "fk", constants="decimal", digits=4)
    assert "0.4318" in doc.to_text() and not re.search(r"\ba_2\b", doc.to_text().split("Numbers are shown")[1])
    named = robot_derivation(puma, "fk", constants="named").to_text()
    assert re.search(r"^a_2 +0\.4318 *$", named, re.M)        # the published values, listed once


def test_the_command_takes_constants_and_digits(tmp_path, capsys):
    path = tmp_path / "two.urdf"
    path.write_text(TWO_JOINTS)
    assert main(["derive", str(path), "--what", "fk", "--constants", "decimal", "--digits", "4"]) == 0
    out = capsys.readouterr().out
    assert "rounded to 4 significant digits" in out and "0.1234" in out and "l_1" not in out
    path.write_text(TWO_JOINTS.replace("0.2618", "0"))    # exact rotations: auto names the lengths
    assert main(["derive", str(path), "--what", "fk"]) == 0
    out = capsys.readouterr().out
    assert re.search(r"^l_2 +0\.1234 m ", out, re.M) and "617/5000" not in out
    for argv, message in [(["--digits", "4"], "--digits is the precision of --constants decimal"),
                          (["--constants", "decimal", "--digits", "30"], "--digits 30"),
                          (["--constants", "named", "--format", "python"], "--constants is for documents")]:
        assert main(["derive", str(path), "--what", "fk", *argv]) == 2
        assert message in capsys.readouterr().err
    assert main(["derive", "euler", "ZYZ", "--constants", "named"]) == 2
    assert "Euler angles have none" in capsys.readouterr().err


# -- numeric: the named chain is the same robot -------------------------------------

@pytest.mark.numeric
@pytest.mark.parametrize("source", [UR5, TWO_JOINTS, pytest.param(PANDA, marks=pytest.mark.slow)],
                         ids=["ur5", "two-joints", "panda"])
def test_the_named_jacobian_with_its_values_is_the_original(source, rng):
    chain = from_urdf(source)
    named = name_constants(chain)
    J, Jn = _jacobian_function(chain), _jacobian_function(named, named.parameters)
    for q in rng.uniform(-np.pi, np.pi, (N_SAMPLES, chain.dof)):
        assert np.allclose(np.asarray(Jn(q), float), np.asarray(J(q), float), rtol=0, atol=EXACT_TOL)


@pytest.mark.peer
@pytest.mark.slow
def test_the_named_published_ur5_jacobian_matches_pinocchio(rng):
    pin = pytest.importorskip("pinocchio")
    path = _published("ur_description/urdf/ur5_robot.urdf")
    named = name_constants(from_urdf(path, tip="tool0"))
    Jn = _jacobian_function(named, named.parameters)
    model = pin.buildModelFromUrdf(str(path))
    data, fid = model.createData(), model.getFrameId("tool0")
    for q in rng.uniform(-np.pi, np.pi, (5, named.dof)):
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        world = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
        assert np.allclose(np.asarray(Jn(q), float), world, atol=1e-9)


# -- the pages: compiled, no long rationals --------------------------------------------

DOCUMENTS = [(UR5, None, "jacobian"), (UR5, None, "singularities"),
             ("ur_description/urdf/ur5_robot.urdf", "tool0", "jacobian"),
             ("ur_description/urdf/ur5_robot.urdf", "tool0", "singularities"),
             (PANDA, None, "jacobian"), (PANDA, None, "singularities")]


@pytest.mark.slow
@pytest.mark.parametrize("source,tip,what", DOCUMENTS,
                         ids=["ur5-jacobian", "ur5-singularities", "erd-ur5-jacobian", "erd-ur5-singularities",
                              "panda-jacobian", "panda-singularities"])
def test_urdf_documents_compile_without_long_rationals(source, tip, what, tmp_path):
    path = source if isinstance(source, Path) else _published(source)
    doc = robot_derivation(from_urdf(path, tip=tip), what)
    out = tmp_path / "doc.tex"
    doc.write(str(out))
    tex = out.read_text()
    assert long_rationals(tex) == []
    assert "parameter & value & where" in tex and "origin rpy (rad)" in tex
    log = compile_tex(str(out))
    assert pages(log) >= 1
    assert "Overfull \\hbox" not in log        # the joint and parameter tables fit the page


def test_a_solved_condition_gets_its_numbers_too():
    from symkin.report.urdf_documents import DecimalDerivation

    t3, = coordinates("theta_3")
    l3, l5 = sp.symbols("l_3 l_5", positive=True)

    class Solved:      # what a singular set's condition gives a document
        factor = l3 * sp.cos(t3) - l5 * sp.sin(t3)
        variables, values = (t3,), sp.FiniteSet(sp.atan2(l3, l5), sp.atan2(l3, l5) + sp.pi)
        solution = (t3, (sp.atan2(l3, l5), sp.atan2(l3, l5) + sp.pi))

    doc = DecimalDerivation("d", {l3: sp.Float("0.39225", 6), l5: sp.Float("0.09465", 6)})
    doc.condition(Solved())
    tex = doc.to_latex()
    assert "l_{" not in tex and "0.39225" in tex and "0.09465" in tex
