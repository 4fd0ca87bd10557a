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


@pytest.mark.parametrize("frame", ["space", "body"])
def test_derive_euler(frame):
    p = run("derive", "euler", "ZYX", "--frame", frame)
    assert p.returncode == 0, p.stderr
    assert "cos(beta) = 0" in p.stdout


def test_unknown_sequence_is_one_line_error_exit_1():
    p = run("derive", "euler", "ZZY")
    assert p.returncode == 1
    assert p.stderr.count("\n") == 1 and "unknown Euler sequence" in p.stderr
    assert "Traceback" not in p.stderr


def test_usage_error_exit_2():
    p = run("derive", "euler", "ZYZ", "--frame", "world")
    assert p.returncode == 2
    p = run("nonsense")
    assert p.returncode == 2
