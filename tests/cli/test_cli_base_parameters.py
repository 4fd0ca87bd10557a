"""``symkin derive ROBOT --what base-parameters`` (issue 27): the regrouped base parameters as a document.

The PUMA 560's 36 base parameters and the regrouped ``ZZ_{1R}`` as the
rules give them (``tests/dynamics/test_base_parameters.py`` checks those
against the numeric rank and SYMORO); the LaTeX compiles (pdflatex, slow);
code formats and options for other documents are usage errors.
"""

import pytest

from symkin.cli import main
from support.latex import compile_tex, require_pdflatex

pytestmark = [pytest.mark.symbolic]


def test_text_document_lists_the_regrouped_parameters(capsys):
    assert main(["derive", "puma560", "--what", "base-parameters"]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0] == "PUMA 560: base inertial parameters"
    assert "Only 36 base parameters" in out and "with 60 parameters" in out
    assert "ZZR_1 = 2*MZ_3*d_3 + M_3*a_2**2" in out and "MXR_2 = MX_2 + M_3*a_2 + M_4*a_2 + M_5*a_2 + M_6*a_2" in out
    assert "The other 24 standard parameters" in out


@pytest.mark.slow
def test_latex_document_compiles(tmp_path, capsys):
    require_pdflatex()
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    assert main(["derive", "puma560", "--what", "base-parameters", "--format", "latex", "-o", f"{out_dir}/"]) == 0
    tex = (out_dir / "puma560_base_parameters.tex")
    text = tex.read_text()
    assert r"ZZ_{1R}" in text and r"MX_{2R}" in text
    compile_tex(str(tex))


@pytest.mark.parametrize("extra, message", [
    (["--format", "c"], "is a document"),
    (["--format", "python"], "is a document"),
    (["--frame", "2"], "--frame describes velocities"),
    (["--steps"], "--steps is for the velocity and dynamics documents"),
])
def test_options_that_do_not_apply(extra, message, capsys):
    assert main(["derive", "puma560", "--what", "base-parameters", *extra]) == 2
    assert message in capsys.readouterr().err
