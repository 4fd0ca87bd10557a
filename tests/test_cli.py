"""The symkin command, end to end in a subprocess."""

import subprocess
import sys

import pytest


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
    assert "planar-3r: link velocities" in p.stdout
    assert "^0 V_Tool = [-l_1*sin(theta_1)*theta_1_dot - l_2*(theta_1_dot + theta_2_dot)*sin(theta_1 + theta_2)" in p.stdout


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
