"""Closed-loop mechanisms as TOML: round trip, the equation grammar, hostile files, the CLI."""

import subprocess
import sys

import pytest
import sympy as sp

from symkin.io.mechanism_file import from_toml, to_toml
from symkin.parallel import MechanismError, five_bar, four_bar, stewart_gough, three_rpr
from symkin.io.robot_file import RobotFileError, load, parse_expr

pytestmark = pytest.mark.symbolic


@pytest.mark.parametrize("make", [four_bar, five_bar, three_rpr])
def test_round_trip(make, tmp_path):
    m = make()
    path = tmp_path / "m.toml"
    path.write_text(to_toml(m))
    back = load(path)
    assert back.equations == m.equations and back.parameters == m.parameters
    assert (back.actuated, back.passive, back.output) == (m.actuated, m.passive, m.output)
    # the loaded mechanism analyses the same
    assert [str(s) for s in back.singularities()] == [str(s) for s in m.singularities()]


@pytest.mark.slow  # long derivation: the Stewart-Gough platform
def test_stewart_round_trip_keeps_the_twist_map():
    m = stewart_gough()
    back = from_toml(to_toml(m))
    assert back.twist == m.twist and back.equations == m.equations
    assert {k.name: float(v) for k, v in back.parameters.items()} == {k.name: float(v) for k, v in m.parameters.items()}
    with pytest.raises(RobotFileError, match="equal-length rows"):
        from_toml(to_toml(m).replace("twist = [", "twist = [[\"1\"],", 1))


def test_equation_grammar_allows_only_whitelisted_functions_and_small_powers():
    x = sp.Symbol("x")
    f = {"sin": sp.sin, "cos": sp.cos, "sqrt": sp.sqrt}
    assert parse_expr("sin(x)**2 + cos(x)**2", {"x": x}, functions=f) == sp.sin(x) ** 2 + sp.cos(x) ** 2
    for bad, msg in [("exp(x)", "function calls are not allowed"), ("x**x", "whole number"),
                     ("x**99", "whole number"), ("__import__('os')", "unexpected character")]:
        with pytest.raises(RobotFileError, match=msg):
            parse_expr(bad, {"x": x}, functions=f)
    with pytest.raises(RobotFileError, match="powers are not allowed"):
        parse_expr("x**2", {"x": x})  # robot files (DH rows) allow no powers


@pytest.mark.parametrize("text,err,msg", [
    ('kind = "closed-loop"\nactuated = ["t"]\nequations = ["t"]\nexec = "x"', RobotFileError, "unknown key 'exec'"),
    ('kind = "serial"\nactuated = ["t"]\nequations = ["t"]', RobotFileError, "closed-loop"),
    ('kind = "closed-loop"\nactuated = ["t"]\nequations = ["os.system(1)"]', RobotFileError, "unexpected character"),
    ('kind = "closed-loop"\nactuated = ["t"]\noutput = ["x"]\nequations = ["t - x", "t + x"]',
     MechanismError, "equation"),
    ('kind = "closed-loop"\nactuated = ["t"]\noutput = ["t"]\nequations = ["t"]', MechanismError, "t"),
])
def test_hostile_or_broken_mechanism_files(text, err, msg):
    with pytest.raises(err, match=msg):
        from_toml(text)


@pytest.mark.slow  # `symkin derive` in a fresh interpreter
def test_cli_reads_a_mechanism_file(tmp_path):
    path = tmp_path / "fourbar.toml"
    path.write_text(to_toml(four_bar()))
    p = subprocess.run([sys.executable, "-m", "symkin", "derive", str(path), "--what", "singularities"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert "II: sin(phi - psi) = 0" in p.stdout
