"""The symkin command's error paths, options and outputs, end to end in a subprocess.

Every error is one line on stderr (``symkin: usage error: ...`` exit 2, or
``symkin: error: ...`` exit 1), never a traceback; generated code is
checked by its values, not only by its return code.
"""

import ctypes
import importlib.util
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import robots
from symkin.core.coordinates import dot
from symkin.io.robot_file import to_toml
from support import DATA

pytestmark = [pytest.mark.symbolic, pytest.mark.slow]  # `python -m symkin` in a subprocess, each test

RNG = np.random.default_rng(20240519)


def run(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "symkin", *map(str, args)], capture_output=True, text=True,
                          timeout=300, cwd=cwd)


def one_line_error(p, rc, *words):
    """``p`` failed with exit code ``rc`` and one stderr line that contains ``words``."""
    assert p.returncode == rc, (p.returncode, p.stdout, p.stderr)
    assert "Traceback" not in p.stderr, p.stderr
    assert p.stderr.count("\n") == 1 and p.stderr.startswith("symkin: "), p.stderr
    assert ("usage error" if rc == 2 else "error") in p.stderr
    for w in words:
        assert w in p.stderr, (w, p.stderr)
    return p.stderr


def cc():
    return shutil.which("gcc") or shutil.which("cc")


# --- 1. --tip for a branched URDF -------------------------------------------------

BRANCHED = """<?xml version="1.0"?>
<robot name="branchy">
  <link name="base"/><link name="arm"/><link name="left"/><link name="right"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/></joint>
  <joint name="jl" type="revolute"><parent link="arm"/><child link="left"/>
    <origin xyz="1 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="jr" type="prismatic"><parent link="arm"/><child link="right"/>
    <origin xyz="0 1 0" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
</robot>
"""


@pytest.fixture
def branched(tmp_path):
    path = tmp_path / "branchy.urdf"
    path.write_text(BRANCHED)
    return path


def test_tip_chooses_the_branch(branched):
    left = run("derive", branched, "--tip", "left", "--what", "fk")
    assert left.returncode == 0, left.stderr
    assert "theta_2" in left.stdout and "d_2" not in left.stdout
    right = run("derive", branched, "--tip", "right", "--what", "fk", "--columns", "0",   # [T] on one line,
                "--constants", "exact")       # in the numbers from_urdf reads (not named l_k)
    assert right.returncode == 0, right.stderr
    assert "d_2" in right.stdout and "theta_2" not in right.stdout
    # the chain that --tip chose is the one the Python API builds with tip=
    from symkin.io.robot_file import from_urdf
    T = from_urdf(str(branched), tip="right")
    assert f"[T] = {sp.sstr(T.transform(T.n_frames, 0).tolist())}" in right.stdout


def test_branched_urdf_without_tip_says_to_pass_tip(branched):
    one_line_error(run("derive", branched), 1, "--tip", "left", "right")


def test_bad_tips(branched, tmp_path):
    one_line_error(run("derive", branched, "--tip", "nowhere"), 1, "nowhere")
    one_line_error(run("derive", "planar-2r", "--tip", "left"), 2, "--tip")
    toml = tmp_path / "arm.toml"
    toml.write_text(to_toml(robots.planar_2r()))
    one_line_error(run("derive", toml, "--tip", "Tool"), 2, "--tip", "URDF")
    one_line_error(run("derive", "euler", "ZYZ", "--tip", "left"), 2, "--tip")


# --- 2. Euler angles: --what and code formats --------------------------------------

@pytest.mark.parametrize("what", ["jacobian", "fk", "statics", "singularities", "constraints"])
def test_euler_refuses_what_it_does_not_derive(what):
    err = one_line_error(run("derive", "euler", "ZYZ", "--what", what), 2, "Euler angles", repr(what))
    assert "'velocities'" in err
    assert run("derive", "euler", "ZYZ", "--what", "velocities").returncode == 0


def _euler_omega(seq, frame, intrinsic):
    from symkin.cli.commands import euler_result
    angles, omega, _, _ = euler_result(seq, frame, intrinsic)
    return symkin.lambdify([angles, dot(angles)], omega)


@pytest.mark.parametrize("seq,frame,extrinsic", [("ZYZ", "space", False), ("XYZ", "body", True)])
def test_euler_code_is_omega_of_angles_and_rates(tmp_path, seq, frame, extrinsic):
    flags = ["--frame", frame] + (["--extrinsic"] if extrinsic else [])
    want = _euler_omega(seq, frame, not extrinsic)
    a, r = RNG.uniform(-3, 3, 3), RNG.uniform(-2, 2, 3)
    py = tmp_path / "omega.py"
    p = run("derive", "euler", seq, *flags, "--format", "python", "-o", py)
    assert p.returncode == 0, p.stderr
    fn = [v for k, v in _import(py).items() if k.startswith("euler_")][0]
    np.testing.assert_allclose(fn(list(a), list(r)), want(a, r), atol=1e-12)
    if not cc():
        pytest.skip("no C compiler")
    c = tmp_path / "omega.c"
    p = run("derive", "euler", seq, *flags, "--format", "c", "-o", c)
    assert p.returncode == 0, p.stderr
    assert c.read_text().startswith("/* Generated by symkin") and (tmp_path / "omega.h").exists()
    name = f"euler_{seq.lower()}_{'extrinsic_' if extrinsic else ''}omega_{frame}"
    np.testing.assert_allclose(_call_c(c, name, np.r_[a, r], 3), want(a, r), atol=1e-12)


# --- 3. names: suggestions, aliases, closed mechanisms; [values] --------------------

def test_unknown_robot_suggests_names_and_lists_closed_mechanisms():
    err = one_line_error(run("derive", "puma56"), 2, "did you mean puma560")
    for name in ("planar-2r", "five-bar", "3-rpr", "four-bar", "stewart"):
        assert name in err
    assert "did you mean five-bar" in one_line_error(run("derive", "fivebar-x"), 2)


@pytest.mark.parametrize("alias,name", [("5-bar", "five-bar"), ("4-bar", "four-bar"), ("Five_Bar", "five-bar"),
                                        ("3rpr", "3-rpr"), ("planar2r", "planar-2r"), ("PUMA-560", "puma560")])
def test_obvious_aliases(alias, name):
    p = run("derive", alias, "--what", "jacobian")
    assert p.returncode == 0, p.stderr
    assert p.stdout == run("derive", name, "--what", "jacobian").stdout


def test_python_api_keeps_keyerror_with_a_better_message():
    from symkin import parallel
    with pytest.raises(KeyError, match="did you mean puma560.*the catalogue has .*; closed-loop mechanisms are in symkin.parallel.get"):
        robots.get("puma56")
    with pytest.raises(KeyError, match="did you mean five-bar.*the catalogue has .*; serial robots: .*planar-2r"):
        parallel.get("fivebars")
    with pytest.raises(KeyError, match="closed-loop mechanisms are in symkin.parallel.get"):
        robots.get("five-bar")
    assert parallel.get("4-bar") is parallel.four_bar and parallel.get("5-bar") is parallel.five_bar
    assert robots.get("Planar_2R").name == "planar-2r"


def test_free_symbols_of_a_robot_file_point_to_its_values_table(tmp_path):
    path = tmp_path / "arm.toml"
    path.write_text('name = "arm"\nvariables = ["q_1", "q_2"]\n[[rows]]\ntheta = "q_1"\n'
                    '[[rows]]\na = "l_1"\ntheta = "q_2"\n[[rows]]\na = "l_2"\n')
    for fmt in ("python", "c"):
        err = one_line_error(run("derive", path, "--what", "fk", "--format", fmt), 1, "l_1, l_2", "[values]")
        assert "params" not in err and "args" not in err
    assert run("derive", path, "--what", "fk").returncode == 0  # symbolic output needs no values
    path.write_text(path.read_text().replace("[[rows]]", "[values]\nl_1 = 1\nl_2 = 2\n[[rows]]", 1))
    assert run("derive", path, "--what", "fk", "--format", "python").returncode == 0


# --- 4. -o never overwrites the input; -o DIR/ names the files ---------------------

@pytest.mark.parametrize("fmt", ["text", "latex", "python"])
def test_output_over_the_input_file_is_refused(tmp_path, fmt):
    path = tmp_path / "arm.toml"
    text = to_toml(robots.planar_2r())
    path.write_text(text)
    (tmp_path / "sub").mkdir()
    for spelling in (path, tmp_path / "sub" / ".." / "arm.toml", "arm.toml"):
        p = run("derive", path, "--format", fmt, "-o", spelling, cwd=tmp_path)
        one_line_error(p, 2, "overwrite", "arm.toml")
        assert path.read_text() == text
    os.symlink(path, tmp_path / "link.toml")
    one_line_error(run("derive", tmp_path / "link.toml", "-o", path), 2, "overwrite")
    assert path.read_text() == text


def test_c_output_over_the_input_file_is_refused(tmp_path):
    path = tmp_path / "arm.urdf"
    shutil.copy(os.path.join(DATA, "ur5.urdf"), path)
    text = path.read_text()
    one_line_error(run("derive", path, "--what", "fk", "--format", "python", "-o", path), 2, "overwrite")
    assert path.read_text() == text


def test_directory_output_is_named_after_the_robot(tmp_path):
    out = tmp_path / "adir"
    out.mkdir()
    p = run("derive", "planar-2r", "--what", "jacobian", "--format", "c", "-o", f"{out}{os.sep}")
    assert p.returncode == 0, p.stderr
    assert sorted(os.listdir(out)) == ["planar_2r_jacobian.c", "planar_2r_jacobian.h"]
    assert '#include "planar_2r_jacobian.h"' in (out / "planar_2r_jacobian.c").read_text()
    for fmt, name in (("python", "planar_2r_fk.py"), ("latex", "planar_2r_fk.tex"), ("text", "planar_2r_fk.txt")):
        p = run("derive", "planar-2r", "--what", "fk", "--format", fmt, "-o", out)  # no trailing slash
        assert p.returncode == 0, p.stderr
        assert (out / name).stat().st_size > 0
    p = run("derive", "euler", "ZYX", "--format", "c", "-o", out)
    assert p.returncode == 0 and (out / "euler_zyx_omega_space.c").exists()
    assert not [f for f in os.listdir(out) if f.startswith(".")]
    one_line_error(run("derive", "planar-2r", "-o", f"{tmp_path / 'missing'}{os.sep}"), 2, "no such directory")


# --- 5. every error path: one line, no traceback ------------------------------------

@pytest.mark.parametrize("args,rc,words", [
    (("derive", "no-such-robot"), 2, ("unknown robot", "five-bar")),
    (("derive", "missing.toml"), 1, ("no such robot file",)),
    (("derive", "planar-2r", "--frame", "x"), 2, ("--frame",)),
    (("derive", "planar-2r", "--frame", "9"), 1, ("out of range",)),
    (("derive", "four-bar", "--frame", "1"), 2, ("--frame",)),
    (("derive", "euler", "ZYZ", "--frame", "world"), 2, ("space", "body")),
    (("derive", "planar-2r", "--what", "nope"), 2, ("--what", "nope")),
    (("derive", "planar-2r", "--what", "constraints"), 2, ("--what", "constraints")),
    (("derive", "four-bar", "--what", "fk"), 2, ("--what",)),
    (("derive", "planar-2r", "--format", "pdf"), 2, ("--format", "pdf")),
    (("derive", "planar-2r", "--what", "statics", "--format", "c"), 2, ("--format c",)),
    (("derive", "four-bar", "--format", "python"), 2, ("--format",)),
    (("derive", "planar-2r", "--extrinsic"), 2, ("--extrinsic",)),
    (("derive", "planar-2r", "ZYZ"), 2, ("unexpected",)),
    (("derive", "euler"), 2, ("sequence",)),
    (("derive", "euler", "ZZY"), 1, ("unknown Euler sequence",)),
    (("nonsense",), 2, ("nonsense",)),
    (("derive", "--no-such-option"), 2, ("--no-such-option",)),
])
def test_every_error_is_one_line(args, rc, words, tmp_path):
    one_line_error(run(*args, cwd=tmp_path), rc, *words)


def test_unreadable_robot_files_are_one_line(tmp_path):
    (tmp_path / "dir.toml").mkdir()
    one_line_error(run("derive", tmp_path / "dir.toml"), 1)
    bad = tmp_path / "bad.urdf"
    bad.write_bytes(b"\xff\xfe<robot>")
    one_line_error(run("derive", bad), 1, "UTF-8")
    (tmp_path / "broken.urdf").write_text("<robot name='x'>\n<link name='a'>\n")
    one_line_error(run("derive", tmp_path / "broken.urdf"), 1, "XML")
    (tmp_path / "arm.txt").write_text("hello")
    one_line_error(run("derive", tmp_path / "arm.txt"), 1, ".txt")
    one_line_error(run("derive", "planar-2r", "-o", tmp_path / "no" / "such" / "x.txt"), 1, "cannot write")


# --- 5b. every --format of planar-2r, checked by value --------------------------------

def _import(path):
    spec = importlib.util.spec_from_file_location(f"gen_{abs(hash(str(path)))}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return vars(mod)


def _call_c(c_file, name, x, n_out):
    so = c_file.with_suffix(".so")
    r = subprocess.run([cc(), "-shared", "-fPIC", "-std=c99", "-Wall", "-Werror", str(c_file), "-o", str(so),
                        "-lm"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    fn = getattr(ctypes.CDLL(str(so)), name)
    fn.restype = None
    inp, out = (ctypes.c_double * len(x))(*x), (ctypes.c_double * n_out)()
    fn(inp, out)
    return np.array(out[:])


def _planar_2r(what):
    """``(args, expression, function name)`` of the quantity that ``--what`` exports."""
    chain = robots.planar_2r()
    N = chain.n_frames
    if what == "fk":
        return [chain.coordinates], chain.transform(N, 0), "planar_2r_fk"
    vel = chain.link_velocities()
    if what == "jacobian":
        return [chain.coordinates], chain.jacobian(frame=0).matrix, "planar_2r_jacobian"
    return [chain.coordinates, chain.rates], vel.in_frame(0)[N].twist, "planar_2r_twist"  # --frame 0, the default


def _numbers(expr, values):
    """``expr`` (a SymPy object or text) at ``values`` {name: number}."""
    e = sp.Matrix(sp.sympify(expr)) if isinstance(expr, str) else sp.Matrix(expr)
    return np.array(e.xreplace({s: values[s.name] for s in e.free_symbols}), dtype=float)


def _config():
    q, qd = RNG.uniform(-np.pi, np.pi, 2), RNG.uniform(-2, 2, 2)
    values = {"theta_1": q[0], "theta_2": q[1], "theta_1_dot": qd[0], "theta_2_dot": qd[1]}
    values.update({s.name: float(v) for s, v in robots.planar_2r().parameters.items()})
    return q, qd, values


@pytest.mark.parametrize("what,line", [("fk", "^0_Tool [T] = "), ("jacobian", "^0 [J] = "),
                                       ("velocities", "^Tool V_Tool = ")])
def test_text_format_values(what, line):
    p = run("derive", "planar-2r", "--what", what, "--columns", "0")   # each equation on one line
    assert p.returncode == 0, p.stderr
    rhs = [l for l in p.stdout.splitlines() if l.startswith(line)][0][len(line):].split("   (")[0]
    _, _, values = _config()
    args, expr, _ = _planar_2r(what)
    if what == "velocities":
        expr = robots.planar_2r().link_velocities()[3].v
    np.testing.assert_allclose(_numbers(rhs, values).ravel(), _numbers(expr, values).ravel(), atol=1e-12)


def test_latex_format_values():
    from sympy.parsing.sympy_parser import implicit_multiplication, parse_expr, standard_transformations
    p = run("derive", "planar-2r", "--what", "jacobian", "--format", "latex")
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith(r"\documentclass") and p.stdout.rstrip().endswith(r"\end{document}")
    tex = p.stdout.split(r"{}^{0}[J] &= \begin{pmatrix}")[1].split(r"\end{pmatrix}")[0]
    t1, t2 = sp.symbols("theta_1 theta_2")
    # the document's own abbreviations (its Notation paragraph): c_1 = cos θ1, s_12 = sin(θ1 + θ2), ...
    assert r"$s_{12} = \sin(\theta_{1} + \theta_{2})$" in p.stdout
    local = {"c_1": sp.cos(t1), "s_1": sp.sin(t1), "c_2": sp.cos(t2), "s_2": sp.sin(t2),
             "c_12": sp.cos(t1 + t2), "s_12": sp.sin(t1 + t2), "l_1": sp.Symbol("l_1"), "l_2": sp.Symbol("l_2")}
    tr = standard_transformations + (implicit_multiplication,)
    rows = [[parse_expr(e.replace("{", "").replace("}", ""), local_dict=local, transformations=tr)
             for e in row.split("&")] for row in tex.split(r"\\")]
    _, _, values = _config()
    _, J, _ = _planar_2r("jacobian")
    np.testing.assert_allclose(_numbers(rows, values), _numbers(J, values), atol=1e-12)


@pytest.mark.parametrize("what", ["fk", "jacobian", "velocities"])
def test_python_format_values(tmp_path, what):
    out = tmp_path / f"{what}.py"
    p = run("derive", "planar-2r", "--what", what, "--format", "python", "-o", out)
    assert p.returncode == 0, p.stderr
    args, expr, name = _planar_2r(what)
    fn = _import(out)[name]
    want = symkin.lambdify(args, expr, params=robots.planar_2r().parameters)
    for _ in range(3):
        q, qd, _ = _config()
        x = (q, qd) if what == "velocities" else (q,)
        got = np.array(fn(*[list(v) for v in x]), dtype=float)
        np.testing.assert_allclose(got.ravel(), np.ravel(want(*x)), atol=1e-12)


@pytest.mark.parametrize("what", ["fk", "jacobian", "velocities"])
def test_c_format_values(tmp_path, what):
    if not cc():
        pytest.skip("no C compiler")
    out = tmp_path / f"{what}.c"
    p = run("derive", "planar-2r", "--what", what, "--format", "c", "-o", out)
    assert p.returncode == 0, p.stderr
    args, expr, name = _planar_2r(what)
    want = symkin.lambdify(args, expr, params=robots.planar_2r().parameters)
    q, qd, _ = _config()
    x = (q, qd) if what == "velocities" else (q,)
    expected = np.ravel(want(*x))
    np.testing.assert_allclose(_call_c(out, name, np.concatenate(x), expected.size), expected, atol=1e-12)


def test_c_to_stdout_has_both_files():
    p = run("derive", "planar-2r", "--what", "fk", "--format", "c")
    assert p.returncode == 0, p.stderr
    assert "/* ---- planar_2r_fk.h ---- */" in p.stdout and "void planar_2r_fk(const double *in, double *out)" in p.stdout


def test_an_empty_robot_name_is_a_usage_error_not_the_default_robot():
    """Issue 24.10: ``symkin derive ""`` derived planar-3r without a word."""
    for name in ("", "   "):
        p = subprocess.run([sys.executable, "-m", "symkin", "derive", name], capture_output=True, text=True,
                           timeout=120)
        assert p.returncode == 2 and p.stdout == ""
        assert "the robot name is empty" in p.stderr


def test_a_fifo_given_as_a_robot_file_is_refused_at_once(tmp_path):
    """Issue 24.10: a FIFO named like a URDF blocked forever waiting for a writer."""
    fifo = tmp_path / "arm.urdf"
    os.mkfifo(fifo)
    p = subprocess.run([sys.executable, "-m", "symkin", "derive", str(fifo)], capture_output=True, text=True,
                       timeout=60)
    assert p.returncode == 1
    assert "not a regular file" in p.stderr
    from symkin.io.safe_text import read_text

    with pytest.raises(symkin.RobotFileError, match="not a regular file"):
        read_text(tmp_path)                                   # a directory, too


def test_a_closed_standard_output_is_one_clear_line():
    """Issue 24.10: with stdout closed the error was an AttributeError."""
    p = subprocess.run(["bash", "-c", f"'{sys.executable}' -m symkin demo >&-"], capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 1
    assert p.stderr.strip() == "symkin: error: standard output is closed: nothing can be printed"
