"""The symkin command, end to end in a subprocess."""

import subprocess
import sys

import pytest
from support import DATA

pytestmark = [pytest.mark.symbolic, pytest.mark.slow]  # `python -m symkin` in a subprocess, each test


def run(*args):
    return subprocess.run([sys.executable, "-m", "symkin", *args], capture_output=True, text=True, timeout=300)


def test_demo_prints_eq6_and_eq8_text_and_latex():
    p = run("demo")
    assert p.returncode == 0, p.stderr
    assert "omega_x^s = -sin(alpha)*beta_dot + sin(beta)*cos(alpha)*gamma_dot" in p.stdout
    assert "omega_z^b = cos(beta)*alpha_dot + gamma_dot" in p.stdout
    assert r"\dot{\gamma}" in p.stdout and r"\omega_{x}^{s}" in p.stdout


def test_derive_without_robot_is_the_planar_3r():
    p = run("derive")
    assert p.returncode == 0, p.stderr
    assert "Planar 3R manipulator: link velocities" in p.stdout
    text = " ".join(p.stdout.split())   # wrapped to 80 columns (not a terminal), at spaces
    assert "^0 V_Tool = [-l_1*sin(theta_1)*theta_1_dot - l_2*(theta_1_dot + theta_2_dot)*sin(theta_1 + theta_2)" in text


@pytest.mark.parametrize("frame", ["space", "body"])
def test_derive_euler(frame):
    p = run("derive", "euler", "ZYX", "--frame", frame)
    assert p.returncode == 0, p.stderr
    assert "cos(beta) = 0" in p.stdout


def test_derive_latex_to_stdout():
    p = run("derive", "euler", "ZYZ", "--format", "latex")
    assert p.returncode == 0
    assert p.stdout.startswith(r"\documentclass") and r"\omega^{s}" in p.stdout


def test_derive_fk_and_frame():
    p = run("derive", "puma560", "--what", "fk")
    assert p.returncode == 0, p.stderr
    assert "^0_6 [T] = " in p.stdout
    p = run("derive", "planar-3r", "--frame", "1")
    assert "^1 V_Tool" in p.stdout


def test_progress_on_stderr():
    p = run("derive", "planar-2r", "--progress")
    assert p.returncode == 0
    assert "frame 3/3" in p.stderr


def test_robots_lists_catalogue():
    p = run("robots")
    assert p.returncode == 0
    for name in ("puma560", "ur5", "planar-3r", "panda", "stanford", "scara"):
        assert name in p.stdout


def test_unknown_sequence_is_one_line_error_exit_1():
    p = run("derive", "euler", "ZZY")
    assert p.returncode == 1
    assert p.stderr.count("\n") == 1 and "unknown Euler sequence" in p.stderr
    assert "Traceback" not in p.stderr


@pytest.mark.parametrize("args", [
    ("derive", "euler", "ZYZ", "--frame", "world"),
    ("nonsense",),
    ("derive", "no-such-robot"),
    ("derive", "euler"),
    ("derive", "planar-3r", "--frame", "x"),
])
def test_usage_errors_exit_2(args):
    p = run(*args)
    assert p.returncode == 2, (p.stdout, p.stderr)
    assert "Traceback" not in p.stderr


def test_debug_shows_traceback():
    p = run("--debug", "derive", "euler", "ZZY")
    assert p.returncode != 0 and "Traceback" in p.stderr


@pytest.mark.parametrize("what", ["velocities", "jacobian", "singularities", "statics", "fk"])
@pytest.mark.parametrize("fmt", ["text", "latex"])
def test_every_what_and_document_format(what, fmt):
    p = run("derive", "scara", "--what", what, "--format", fmt)
    assert p.returncode == 0, p.stderr
    assert ("\\documentclass" in p.stdout) == (fmt == "latex")


@pytest.mark.parametrize("what", ["fk", "jacobian", "velocities"])
def test_python_format_is_runnable_code(what, tmp_path):
    out = tmp_path / "gen.py"
    p = run("derive", "planar-3r", "--what", what, "--format", "python", "-o", str(out))
    assert p.returncode == 0, p.stderr
    ns = {}
    exec(compile(out.read_text(), str(out), "exec"), ns)
    fn = [v for k, v in ns.items() if k.startswith("planar_3r_")][0]
    args = ([0.1, 0.2, 0.3],) if what != "velocities" else ([0.1, 0.2, 0.3], [1.0, 0.0, 0.0])
    res = fn(*args)
    assert isinstance(res, list) and res


def test_c_format_writes_compilable_pair(tmp_path):
    import shutil
    out = tmp_path / "ur5_j.c"
    p = run("derive", "ur5", "--what", "jacobian", "--format", "c", "-o", str(out))
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "ur5_j.h").exists()
    cc = shutil.which("gcc") or shutil.which("cc")
    r = subprocess.run([cc, "-c", "-std=c99", "-Wall", "-Werror", str(out), "-o", str(tmp_path / "x.o")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_code_for_statics_is_a_usage_error():
    assert run("derive", "planar-3r", "--what", "statics", "--format", "c").returncode == 2


def test_robot_files_on_the_command_line(tmp_path):
    import os

    p = run("derive", os.path.join(DATA, "ur5.urdf"), "--what", "singularities")
    assert p.returncode == 0, p.stderr
    assert "sin(theta_5) = 0" in p.stdout
    from symkin import robots
    from symkin.io.robot_file import to_toml
    f = tmp_path / "arm.toml"
    f.write_text(to_toml(robots.planar_3r()))
    p = run("derive", str(f))
    assert p.returncode == 0 and "^3 V_3" in p.stdout
    bad = tmp_path / "bad.toml"
    bad.write_text('variables = ["q"]\n[[rows]]\ntheta = "__import__(\'os\')"')
    p = run("derive", str(bad))
    assert p.returncode == 1 and "unexpected character" in p.stderr and "Traceback" not in p.stderr
    assert run("derive", str(tmp_path / "missing.urdf")).returncode == 1


def test_help_everywhere():
    for args in (("--help",), ("derive", "--help"), ("robots", "--help"), ("demo", "--help")):
        p = run(*args)
        assert p.returncode == 0 and "usage:" in p.stdout


@pytest.mark.parametrize("name", ["four-bar", "3-rpr", "stewart"])
def test_parallel_mechanisms_on_the_command_line(name):
    p = run("derive", name, "--what", "jacobian")
    assert p.returncode == 0, p.stderr
    assert "[J_x]" in p.stdout and "[J_theta]" in p.stdout
    assert run("derive", name, "--what", "fk").returncode == 2


def test_derive_singularities_of_a_redundant_arm(tmp_path):
    """A planar 4R is redundant in (v_x, v_y, ω_z): its singular set is a proved family, printed as one."""
    path = tmp_path / "planar4r.toml"
    path.write_text('name = "planar-4r"\nvariables = ["q_1", "q_2", "q_3", "q_4"]\n'
                    '[[rows]]\ntheta = "q_1"\n[[rows]]\na = 1\ntheta = "q_2"\n[[rows]]\na = 1\ntheta = "q_3"\n'
                    '[[rows]]\na = 1\ntheta = "q_4"\n[[rows]]\na = 1\n')
    p = run("derive", str(path), "--what", "singularities", "--columns", "0")   # sentences on one line
    assert p.returncode == 0, p.stderr
    assert "maximal 3x3 minors of the planar rows" in p.stdout
    assert "sin(q_2) = 0  (q_2 = 0, pi) and sin(q_3) = 0  (q_3 = 0, pi)  [rank 2 of 3]" in p.stdout


def test_document_options_reach_the_latex(tmp_path):
    out = tmp_path / "p.tex"
    p = run("derive", "planar-3r", "--format", "latex", "--landscape", "--title", "My 3R & notes",
            "--author", "A. Lecturer", "-o", str(out))
    assert p.returncode == 0, p.stderr
    tex = out.read_text()
    assert "landscape]{geometry}" in tex and r"\title{My 3R \& notes}" in tex and r"\author{A. Lecturer}" in tex
    frag = run("derive", "puma560", "--what", "jacobian", "--format", "latex", "--fragment", "--width", "300pt")
    assert frag.returncode == 0, frag.stderr
    assert r"\documentclass" not in frag.stdout and frag.stdout.startswith("% symkin fragment")
    steps = run("derive", "euler", "ZYZ", "--frame", "both", "--steps")
    assert steps.returncode == 0, steps.stderr
    assert "Space-fixed angular velocity" in steps.stdout and "Body-fixed angular velocity" in steps.stdout
    assert "^A_B [R_dot] = [[" in steps.stdout and "^A_B [Omega]_L = [[0, " in steps.stdout


@pytest.mark.parametrize("args,message", [
    (["derive", "puma560", "--fragment"], "--fragment shapes a LaTeX document: add --format latex"),
    (["derive", "puma560", "--what", "jacobian", "--steps"], "it is for --what velocities, not jacobian"),
    (["derive", "puma560", "--format", "latex", "--width", "wide"], "--width is the text width in pt"),
    (["derive", "puma560", "--format", "latex", "--width", "20"], "between 150 and 2000 pt"),
    (["derive", "puma560", "--format", "latex", "--fragment", "--title", "x"], "a --fragment has no title"),
    (["derive", "puma560", "--format", "c", "--steps"], "--steps is for documents"),
    (["derive", "four-bar", "--steps"], "a closed mechanism's document has no steps"),
    (["derive", "euler", "ZYZ", "--frame", "both", "--format", "python"], "--frame both is for documents"),
])
def test_document_option_misuse_is_a_usage_error(args, message):
    p = run(*args)
    assert p.returncode == 2 and message in p.stderr, p.stderr
    assert "Traceback" not in p.stderr


def test_urdf_decimals_are_reported_as_snapped_and_no_snap_reads_them_as_written():
    path = "tests/data/urdf_decimal/iiwa_like_7axis.urdf"
    p = run("derive", path, "--what", "fk")
    assert p.returncode == 0, p.stderr
    assert "as exact: " in p.stderr and "1.5708 -> pi/2" in p.stderr and "--no-snap" in p.stderr
    raw = run("derive", path, "--what", "fk", "--no-snap", "--form", "program")
    assert raw.returncode == 0, raw.stderr
    assert "as exact" not in raw.stderr
    assert "program form" in raw.stdout


def test_form_program_writes_code_for_a_long_chain(tmp_path):
    out = tmp_path / "snake.py"
    p = run("derive", "snake20", "--what", "jacobian", "--format", "python", "-o", str(out))
    assert p.returncode == 0, p.stderr
    src = out.read_text()
    assert "rho_" in src and "def snake20_jacobian(" in src  # the program's named intermediates as statements
    closed = run("derive", "planar-3r", "--what", "jacobian", "--form", "program")
    assert closed.returncode == 0 and "program form" in closed.stdout


def _acts_on_a_terminal(text):
    """Characters a terminal would act on (C0 and C1 controls but newline and tab, bidi and other format
    characters, line and paragraph separators)."""
    import unicodedata

    return sorted({hex(ord(c)) for c in text
                   if c not in "\n\t" and unicodedata.category(c) in ("Cc", "Cf", "Zl", "Zp")})


def test_control_sequences_from_names_never_reach_the_terminal(tmp_path):
    """Issue 24.7: a TOML name that sets the window title and clears the screen, URDF names with C1 controls
    and a bidi override were written raw by --format text; they are shown escaped, as errors show them."""
    hostile = "\u001b]0;pwned\u0007\u001b[2J\u202e"
    toml = tmp_path / "arm.toml"
    toml.write_text('name = "arm\\u001b]0;pwned\\u0007\\u001b[2J\\u202e"\nvariables = ["q_1"]\n\n'
                    '[[rows]]\ntheta = "q_1"\n\n[[rows]]\na = "1"\nname = "Tool"\n', encoding="utf-8")
    urdf = tmp_path / "arm.urdf"
    urdf.write_text('<robot name="r&#x9b;2J&#x202e;x&#x85;"><link name="base"/><link name="l&#x9b;1"/>'
                    '<joint name="j&#x9b;1" type="revolute"><parent link="base"/><child link="l&#x9b;1"/>'
                    '<origin xyz="0.3 0 0"/><axis xyz="0 0 1"/><limit effort="1" velocity="1" lower="-1" upper="1"/>'
                    '</joint></robot>', encoding="utf-8")
    for path in (toml, urdf):
        for what in ("velocities", "jacobian", "fk"):
            p = run("derive", str(path), "--what", what, "--format", "text", *(["--steps"] if what == "velocities" else []))
            assert p.returncode == 0, p.stderr
            assert _acts_on_a_terminal(p.stdout) == [] and _acts_on_a_terminal(p.stderr) == [], (path.name, what)
    p = run("derive", str(toml), "--format", "text")
    assert "\\x1b]0;pwned\\x07\\x1b[2J\\u202e" in p.stdout       # shown, escaped, as in an error message
    assert hostile not in p.stdout
