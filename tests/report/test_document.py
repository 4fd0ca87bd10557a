"""Derivation documents: content, bad input, and the pdflatex round trip."""

import os
import re
import shutil
import subprocess
import sys

import pytest
import sympy as sp

import symkin
from symkin import Derivation, robots
from symkin.report.lecture_documents import euler_derivation, robot_derivation

pytestmark = pytest.mark.symbolic

PDFLATEX = shutil.which("pdflatex")


def _require_pdflatex():
    if PDFLATEX is None:
        if os.environ.get("CI"):
            pytest.fail("pdflatex is missing in CI: .ci/run must install TeX Live")
        pytest.skip("pdflatex not installed on this machine (CI installs it)")


def _compile(tex_path):
    _require_pdflatex()
    d = os.path.dirname(tex_path)
    p = subprocess.run([PDFLATEX, "-interaction=nonstopmode", "-halt-on-error", os.path.basename(tex_path)],
                       cwd=d, capture_output=True, text=True, timeout=240)
    assert p.returncode == 0, p.stdout[-3000:]
    pdf = tex_path[:-4] + ".pdf"
    assert os.path.getsize(pdf) > 1000
    with open(pdf, "rb") as fh:
        assert fh.read(5) == b"%PDF-"
    m = re.search(r"Output written on .*?\((\d+) pages?", p.stdout.replace("\n", ""))
    assert m, p.stdout[-2000:]
    return int(m.group(1))


def test_document_structure():
    doc = robot_derivation(robots.planar_3r())
    tex = doc.to_latex()
    assert tex.startswith(r"\documentclass") and tex.rstrip().endswith(r"\end{document}")
    assert r"\begin{align}" in tex
    assert r"$s_{23} = \sin(\theta_{2} + \theta_{3})$" in tex  # definitions block
    assert r"{}^{3}\mathbf{V}_{3} &= " in tex
    assert r"\tag*{\footnotesize lecture eq.~14\quad\normalsize(\theequation)}" in tex
    assert tex.count(r"\refstepcounter{equation}") == len(doc.equations)  # one number each


@pytest.mark.slow  # pdflatex
@pytest.mark.parametrize("name", sorted(robots.CATALOGUE))
def test_every_catalogue_robot_compiles(name, tmp_path):
    path = str(tmp_path / f"{name}.tex")
    robot_derivation(robots.get(name)).write(path)
    assert _compile(path) >= 1


@pytest.mark.slow  # pdflatex
@pytest.mark.parametrize("seq", ["ZYZ", "ZYX", "XYX"])
def test_euler_documents_compile(seq, tmp_path):
    path = str(tmp_path / f"{seq}.tex")
    euler_derivation(seq, "body").write(path)
    assert _compile(path) >= 1


@pytest.mark.slow  # pdflatex
def test_cli_latex_file_compiles(tmp_path):
    out = tmp_path / "planar3r.tex"
    p = subprocess.run([sys.executable, "-m", "symkin", "derive", "planar-3r", "--format", "latex", "-o", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert _compile(str(out)) >= 1


@pytest.mark.slow  # pdflatex
def test_hostile_text_is_escaped_and_compiles(tmp_path):
    x = sp.Symbol("we{ird}\\name")
    doc = Derivation("Title with _ & % $ # ~ ^ \\ {braces}")
    doc.heading("a_b & c")
    doc.paragraph("50% of {this} costs $5 #1 ~")
    doc.equation("y", x + 1, note="note_with_underscore & more")
    path = str(tmp_path / "hostile.tex")
    doc.write(path)
    assert _compile(path) >= 1


def test_unbalanced_lhs_rejected():
    with pytest.raises(ValueError, match="unbalanced braces"):
        Derivation("t").equation("{}^{0", sp.S.One)


@pytest.mark.slow  # `symkin derive` in a fresh interpreter
def test_unwritable_path_is_a_clear_error(tmp_path):
    doc = Derivation("t")
    with pytest.raises(OSError, match="cannot write"):
        doc.write(str(tmp_path / "no" / "such" / "dir" / "x.tex"))
    p = subprocess.run([sys.executable, "-m", "symkin", "derive", "planar-2r", "--format", "latex",
                        "-o", str(tmp_path / "missing" / "x.tex")], capture_output=True, text=True, timeout=300)
    assert p.returncode == 1
    assert "cannot write" in p.stderr and "Traceback" not in p.stderr and p.stderr.count("\n") == 1


def test_text_format():
    text = robot_derivation(robots.planar_3r()).to_text()
    assert "^3 V_3 = [l_2*sin(theta_3)*theta_2_dot + (l_1*sin(theta_2 + theta_3) + l_2*sin(theta_3))*theta_1_dot" in text
    assert "Tool   0            l_3" in text
