"""Plain SymPy symbols and strings never silently become constants or code (issue: everyday input)."""

import pytest
import sympy as sp

import symkin
from symkin import SerialChain, robots
from symkin.errors import CoordinateError, DHError, ShapeError

pytestmark = pytest.mark.symbolic


def test_plain_symbol_in_theta_is_refused_with_the_fix():
    with pytest.raises(DHError, match=r"row 1: .*plain SymPy symbol q1.*symkin\.coordinates\('q1'\)"):
        SerialChain.from_dh([{"theta": sp.Symbol("q1")}, {"a": 1}])


def test_constant_theta_parameter_is_allowed_when_declared_fixed():
    phi0 = sp.Symbol("phi_0")
    q, = symkin.coordinates("q")
    ch = SerialChain.from_dh([{"theta": q}, {"theta": phi0, "a": 1, "joint": "fixed"}])
    assert ch.kinds == ("R", "fixed") and ch.jacobian().shape == (6, 1)


def test_rotation_of_plain_symbols_is_refused():
    with pytest.raises(CoordinateError, match=r"symkin\.coordinates\('a'\)"):
        symkin.omega_space(symkin.rot_z(sp.Symbol("a")))
    with pytest.raises(CoordinateError):
        symkin.omega_body(symkin.rot_x(sp.Symbol("b")))
    a, = symkin.coordinates("a")
    assert symkin.omega_space(symkin.rot_z(a))[2] == symkin.dot(a)  # with a coordinate it works


def test_strings_are_never_evaluated():
    with pytest.raises(DHError, match="string"):
        robots.planar_2r().subs({"l_1": "__import__('builtins').print('evaluated')"})
    with pytest.raises(ShapeError, match="string"):
        robots.planar_2r().joint_forces(("f", 0, 0), (0, 0, 0))
    with pytest.raises(ShapeError, match="string"):
        robots.planar_2r().joint_forces((0, 0, 0), "0 0 0")
