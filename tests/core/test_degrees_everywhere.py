"""Degrees caught at every entry point that takes an angle (issue 25.4), by the rule of symkin.core.angles.

In radians a constant angle past 2*pi in magnitude is refused with a message naming the entry
point, the value and the fix (``angles="degrees"`` / ``unit="degrees"`` or the radian value to
write); in degrees it is converted exactly (90 -> pi/2). 6.2832, 2*pi rounded as exporters write
it, stays radians everywhere. Symbols are never touched.
"""

import math

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import DHError, InputError, RobotFileError, SerialChain, coordinates, robots
from symkin.core.angles import ANGLE_TOL, MAX_ANGLE, angle_value, check_unit, too_large
from symkin.io.robot_file import from_toml
from symkin.spatial.rotations import EULER_SEQUENCES, euler_factors, rot_axis

pytestmark = pytest.mark.symbolic

t1, t2, t3 = coordinates("theta_1 theta_2 theta_3")
d3 = coordinates("d_3")[0]
l1, l2 = sp.symbols("l_1 l_2", positive=True)
ROUNDED_TWO_PI = 6.2832  # > 2*pi by 7e-6: radians, as URDF exporters round 2*pi


def _rows(alpha2, theta2_offset=0):
    return [{"theta": t1}, {"alpha": alpha2, "a": l1, "theta": t2 + theta2_offset}, {"a": l2, "d": d3}]


# --- the rule itself -----------------------------------------------------------------------------

def test_the_rule_is_the_toml_loaders_and_its_tolerance_the_urdf_calibration():
    from symkin.io import robot_file
    assert robot_file.MAX_ANGLE is MAX_ANGLE and MAX_ANGLE == 2 * sp.pi
    assert ANGLE_TOL == 1e-3  # the URDF loader's calibration ("2 pi rounded to 6.2832 is radians")
    assert not too_large(ROUNDED_TWO_PI) and not too_large(-ROUNDED_TWO_PI) and not too_large(2 * sp.pi)
    assert too_large(2 * math.pi + 2e-3) and too_large(7) and too_large(-90)


def test_degrees_convert_exactly_and_floats_as_written():
    assert angle_value(90, "x", "degrees") == sp.pi / 2
    assert angle_value(-45, "x", "degrees") == -sp.pi / 4
    assert angle_value(12.34, "x", "degrees") == sp.Rational(617, 9000) * sp.pi
    assert angle_value(sp.Float("0.1"), "x", "degrees") == sp.pi / 1800
    assert angle_value(t1 + 90, "x", "degrees") == t1 + sp.pi / 2   # the coordinate is never scaled
    assert angle_value(t1, "x", "degrees") is t1


def test_radians_are_returned_untouched():
    for v in (0.3, 1, ROUNDED_TWO_PI, -ROUNDED_TWO_PI, sp.pi, t1 + sp.pi / 2, np.float64(1.5)):
        assert angle_value(v, "x") is v


# --- SerialChain.from_dh (alpha, theta offsets, parameters; lengths are not angles) --------------

def test_from_dh_refuses_alpha_in_degrees_naming_row_value_and_fix():
    with pytest.raises(DHError) as exc:
        SerialChain.from_dh(_rows(90))
    assert str(exc.value) == ('row 2: alpha = 90 looks like degrees (larger than 2*pi in magnitude); '
                              'write pi/2 or pass angles="degrees" to from_dh')


def test_from_dh_refuses_a_theta_offset_in_degrees():
    with pytest.raises(DHError, match=r"row 2: theta = theta_2 - 30 looks like degrees .*write -pi/6 or pass "
                                      r'angles="degrees"'):
        SerialChain.from_dh(_rows(0, -30))
    with pytest.raises(DHError, match=r"row 2: theta = theta_2 \+ 3\*pi is larger than 2\*pi in magnitude; take a "
                                      r"multiple of 2\*pi off it"):
        SerialChain.from_dh(_rows(0, 3 * sp.pi))


def test_from_dh_in_degrees_equals_the_chain_in_radians_symbolically():
    deg = SerialChain.from_dh(_rows(90, -30), angles="degrees")
    rad = SerialChain.from_dh(_rows(sp.pi / 2, -sp.pi / 6))
    assert deg.steps == rad.steps
    assert deg.transform(0, 3) == rad.transform(0, 3)
    assert deg.jacobian().matrix == rad.jacobian().matrix
    assert not deg.transform(0, 3).has(sp.cos(90))   # no cos(90) anywhere


def test_from_dh_lengths_and_prismatic_variables_are_not_angles():
    chain = SerialChain.from_dh([{"theta": t1, "a": 500, "d": 90}, {"d": d3, "a": 1000}], angles="degrees")
    step = chain.steps[0]
    assert step.dh[2:] == (500, 90, t1)


def test_from_dh_standard_convention_too():
    deg = SerialChain.from_dh([{"theta": t1, "alpha": -90}, {"theta": t2}], "standard", angles="degrees")
    assert deg.steps == SerialChain.from_dh([{"theta": t1, "alpha": -sp.pi / 2}, {"theta": t2}], "standard").steps
    with pytest.raises(DHError, match=r"row 1: alpha = -90 looks like degrees"):
        SerialChain.from_dh([{"theta": t1, "alpha": -90}, {"theta": t2}], "standard")


def test_from_dh_parameter_values_used_only_in_angles_follow_the_rule():
    beta = sp.Symbol("beta", real=True)
    rows = [{"theta": t1, "alpha": beta, "a": l1}, {"theta": t2}]
    with pytest.raises(DHError, match=r"parameters\['beta'\] = 90 looks like degrees .*write pi/2 or pass "
                                      r'angles="degrees" to from_dh'):
        SerialChain.from_dh(rows, parameters={beta: 90, l1: 700})
    chain = SerialChain.from_dh(rows, parameters={beta: 90, l1: 700}, angles="degrees")
    assert chain.parameters == {beta: sp.pi / 2, l1: 700}   # the length is not scaled


def test_from_dh_parameter_in_an_angle_and_a_length_has_no_one_unit_in_degrees():
    k = sp.Symbol("k", real=True)
    rows = [{"theta": t1 + k, "a": k}, {"theta": t2}]
    with pytest.raises(DHError, match=r"'k' is used both in an angle and in a length"):
        SerialChain.from_dh(rows, parameters={k: 2}, angles="degrees")
    with pytest.raises(DHError, match=r"parameters\['k'\] = 90 looks like degrees.*used both in an angle and in a"):
        SerialChain.from_dh(rows, parameters={k: 90})


# --- euler, rot_x / rot_y / rot_z, rot_axis, rot (axis-angle) ------------------------------------

@pytest.mark.parametrize("seq", EULER_SEQUENCES)
@pytest.mark.parametrize("intrinsic", [True, False])
def test_every_euler_sequence_refuses_degrees_and_converts_them(seq, intrinsic):
    with pytest.raises(InputError) as exc:
        symkin.euler(seq, (10, 0.5, -0.25), intrinsic)
    assert str(exc.value) == (f'Euler {seq}: angle 1 = 10 looks like degrees (larger than 2*pi in magnitude); '
                              'write pi/18 or pass unit="degrees"')
    with pytest.raises(InputError, match=rf"Euler {seq}: angle 3 = -120 looks like degrees.*write -2\*pi/3"):
        symkin.euler(seq, (0.5, 0.25, -120), intrinsic)
    deg = symkin.euler(seq, (90, -45, 30), intrinsic, unit="degrees")
    assert deg == symkin.euler(seq, (sp.pi / 2, -sp.pi / 4, sp.pi / 6), intrinsic)
    assert symkin.euler(seq, (t1, 90, t2), intrinsic, unit="degrees") == symkin.euler(seq, (t1, sp.pi / 2, t2),
                                                                                      intrinsic)


@pytest.mark.parametrize("name", ["x", "y", "z"])
def test_elementary_rotations(name):
    f = getattr(symkin, f"rot_{name}")
    with pytest.raises(InputError, match=rf'^rot_{name}: angle = 90 looks like degrees \(larger than 2\*pi in '
                                         r'magnitude\); write pi/2 or pass unit="degrees"$'):
        f(90)
    with pytest.raises(InputError, match=rf"rot_{name}: angle = theta_1 \+ 180 looks like degrees.*write pi "):
        f(t1 + 180)
    assert f(90, unit="degrees") == f(sp.pi / 2)
    assert f(t1 - 90, unit="degrees") == f(t1 - sp.pi / 2)
    assert rot_axis(name, 60, unit="degrees") == f(sp.pi / 3)
    assert f(ROUNDED_TWO_PI) == f(sp.Float(ROUNDED_TWO_PI))   # accepted


def test_axis_angle():
    with pytest.raises(InputError, match=r'^rot: angle = 45 looks like degrees.*write pi/4 or pass unit="degrees"$'):
        symkin.rot((1, 1, 0), 45)
    with pytest.raises(InputError, match=r"rot_y: angle = 45 looks like degrees"):
        symkin.rot("Y", 45)
    assert symkin.rot((1, 1, 0), 45, unit="degrees") == symkin.rot((1, 1, 0), sp.pi / 4)
    assert symkin.rot((0, 0, 3), -30, unit="degrees") == symkin.rot_z(-sp.pi / 6)


def test_euler_angle_functions_without_a_unit_keyword_refuse_through_euler_factors():
    with pytest.raises(InputError, match=r"Euler ZYX: angle 2 = 90 looks like degrees"):
        symkin.euler_rate_matrix("ZYX", (0, 90, 0))
    with pytest.raises(InputError, match=r"Euler ZYX: angle 1 = 90 looks like degrees"):
        robots.planar_2r().analytical_jacobian("ZYX", angles=(90, 0, 0))
    assert euler_factors("ZYZ", (90, 0, t1), unit="degrees") == [("Z", sp.pi / 2), ("Y", 0), ("Z", t1)]


# --- joint_rates(at=) and InverseJacobian.at ------------------------------------------------------

def test_joint_rates_at_refuses_degrees_for_revolute_coordinates():
    arm = robots.planar_2r()
    with pytest.raises(InputError) as exc:
        arm.joint_rates([0, 1], at={"theta_1": 30, "theta_2": 60})
    assert str(exc.value) == ("joint_rates: at['theta_1'] = 30 looks like degrees (larger than 2*pi in magnitude); "
                              'write pi/6 or pass angles="degrees"')
    with pytest.raises(InputError, match=r"InverseJacobian.at: values\['theta_2'\] = 60 looks like degrees"):
        arm.inverse_jacobian().at({"theta_1": 0.5, "theta_2": 60})


def test_joint_rates_at_in_degrees_equals_radians_exactly():
    arm = robots.planar_2r()
    deg = arm.joint_rates([0, 1], at={"theta_1": 30, "theta_2": 60}, angles="degrees")
    rad = arm.joint_rates([0, 1], at={"theta_1": sp.pi / 6, "theta_2": sp.pi / 3})
    np.testing.assert_array_equal(deg, rad)
    Jinv = arm.inverse_jacobian()
    assert Jinv.at({"theta_1": 30, "theta_2": 60}, angles="degrees") == Jinv.at({t1: sp.pi / 6, t2: sp.pi / 3})


def test_joint_rates_at_leaves_prismatic_values_and_parameters_alone():
    arm = SerialChain.from_dh([{"theta": t1}, {"alpha": -sp.pi / 2, "d": d3}], name="rp")
    rad = arm.joint_rates([0.1, 0.2], at={"theta_1": 1.0, "d_3": 90.0})   # d_3 = 90 is a length: fine
    deg = arm.joint_rates([0.1, 0.2], at={"theta_1": math.degrees(1.0), "d_3": 90.0}, angles="degrees")
    np.testing.assert_allclose(deg, rad, rtol=1e-12)


def test_rounded_two_pi_is_radians_in_from_dh_and_euler():
    assert SerialChain.from_dh(_rows(ROUNDED_TWO_PI, -ROUNDED_TWO_PI)).steps[1].dh[1] == ROUNDED_TWO_PI
    for seq in ("ZYZ", "XYZ"):
        R = np.array(symkin.euler(seq, (ROUNDED_TWO_PI, -ROUNDED_TWO_PI, 0)).evalf(), dtype=float)
        np.testing.assert_allclose(R, np.eye(3), atol=1e-4)
    with pytest.raises(DHError, match="looks like degrees"):   # ... but not past the rounding slack
        SerialChain.from_dh(_rows(2 * math.pi + 2 * ANGLE_TOL))


def test_joint_rates_at_rounded_two_pi_is_radians():
    arm = robots.planar_2r()
    np.testing.assert_allclose(arm.joint_rates([0, 1], at={"theta_1": ROUNDED_TWO_PI, "theta_2": 1.2}),
                               arm.joint_rates([0, 1], at={"theta_1": 0.0, "theta_2": 1.2}), atol=1e-4)


# --- the TOML loader, now on the shared rule -------------------------------------------------------

def test_toml_rounded_two_pi_is_radians_and_its_messages_are_unchanged():
    chain = from_toml(f'variables = ["q"]\n[[rows]]\nalpha = {ROUNDED_TWO_PI}\ntheta = "q"', "r.toml")
    assert chain.dof == 1
    with pytest.raises(RobotFileError) as exc:
        from_toml('variables = ["q"]\n[[rows]]\nalpha = -90\ntheta = "q"', "r.toml")
    assert str(exc.value) == ('r.toml: row 1: alpha = -90 looks like degrees (larger than 2*pi in magnitude); '
                              'write -pi/2 or set `angles = "degrees"`')
    assert from_toml('angles = "degrees"\nvariables = ["q"]\n[[rows]]\nalpha = -90\ntheta = "q"').steps == \
        SerialChain.from_dh([{"alpha": -sp.pi / 2, "theta": coordinates("q")[0]}]).steps
    with pytest.raises(RobotFileError, match=r"r.toml: row 1: alpha = 720 is larger than 360 degrees in magnitude"):
        from_toml('angles = "degrees"\nvariables = ["q"]\n[[rows]]\nalpha = 720\ntheta = "q"', "r.toml")


# --- bad input at every entry point ----------------------------------------------------------------

@pytest.mark.parametrize("call, error, message", [
    (lambda: SerialChain.from_dh(_rows(0), angles="deg"), DHError, r'angles must be "radians" or "degrees", not '
                                                                     r"'deg'"),
    (lambda: symkin.euler("ZYZ", (0, 0, 0), unit="Degrees"), InputError, r'unit must be "radians" or "degrees"'),
    (lambda: symkin.rot_x(0, unit=None), InputError, r'unit must be "radians" or "degrees", not None'),
    (lambda: robots.planar_2r().joint_rates([0, 1], at={"theta_1": 0, "theta_2": 1}, angles="rad"), InputError,
     r'angles must be "radians" or "degrees", not \'rad\''),
    (lambda: SerialChain.from_dh(_rows(sp.pi / 2), angles="degrees"), DHError,
     r'row 2: alpha = pi/2 uses pi, but angles="degrees" was given; write the angle in degrees'),
    (lambda: symkin.euler("ZYZ", (sp.pi, 0, 0), unit="degrees"), InputError,
     r'Euler ZYZ: angle 1 = pi uses pi, but unit="degrees" was given'),
    (lambda: SerialChain.from_dh(_rows(720), angles="degrees"), DHError,
     r"row 2: alpha = 720 is larger than 360 degrees in magnitude; take a multiple of 360 off it"),
    (lambda: symkin.rot_z(float("nan")), InputError, r"rot_z: angle = nan is not a finite real angle"),
    (lambda: symkin.rot_z(sp.oo), InputError, r"rot_z: angle = oo is not a finite real angle"),
    (lambda: symkin.euler("XYZ", (0, float("inf"), 0), unit="degrees"), InputError,
     r"Euler XYZ: angle 2 = inf is not a finite real angle"),
    (lambda: symkin.rot_x(3 * sp.I), InputError, r"rot_x: angle = 3\*I is not a finite real angle"),
    (lambda: symkin.rot_y(np.float64(90.0)), InputError, r"rot_y: angle = 90.0 looks like degrees.*write pi/2"),
    (lambda: symkin.euler("ZYX", np.array([0, 0, 180])), InputError, r"Euler ZYX: angle 3 = 180 looks like degr"),
    (lambda: SerialChain.from_dh([{"theta": t1 - 1e6}]), DHError, r"row 1: theta = theta_1 - 1000000.0 looks like "
                                                                  r"degrees.*write -50000\*pi/9"),
    (lambda: robots.planar_2r().joint_rates([0, 1], at={"theta_1": -7, "theta_2": 1}), InputError,
     r"at\['theta_1'\] = -7 looks like degrees.*write -7\*pi/180 or pass"),
    (lambda: robots.planar_2r().joint_rates([0, 1], at={"theta_1": "30", "theta_2": 1}, angles="degrees"),
     InputError, r"at\['theta_1'\] = '30' is not a number or expression, so it cannot be converted from degrees"),
])
def test_errors_hostile_angles_are_named(call, error, message):
    with pytest.raises(error, match=message):
        call()


def test_check_unit_error_class_is_the_callers():
    with pytest.raises(RobotFileError, match="angles must be"):
        check_unit("grad", "angles", RobotFileError)


# --- tier 2: numbers, and tier 3: SciPy's Rotation as the peer ------------------------------------

@pytest.mark.numeric
def test_degrees_match_numpy_radians_at_random_angles(rng):
    for seq in EULER_SEQUENCES:
        deg = rng.uniform(-360, 360, 3).round(3)
        R_deg = np.array(symkin.euler(seq, tuple(float(x) for x in deg), unit="degrees").evalf(), dtype=float)
        R_rad = np.array(symkin.euler(seq, tuple(np.radians(deg))).evalf(), dtype=float)
        np.testing.assert_allclose(R_deg, R_rad, atol=1e-12)
    arm = robots.planar_2r()
    for _ in range(5):
        q = rng.uniform(-170, 170, 2).round(2)
        if abs(math.sin(math.radians(q[1]))) < 0.1:
            continue
        V = rng.normal(size=2)
        got = arm.joint_rates(V, at={"theta_1": float(q[0]), "theta_2": float(q[1])}, angles="degrees")
        want = arm.joint_rates(V, at={"theta_1": math.radians(q[0]), "theta_2": math.radians(q[1])})
        np.testing.assert_allclose(got, want, rtol=1e-10, atol=1e-12)


@pytest.mark.peer
@pytest.mark.slow
@pytest.mark.parametrize("seq", EULER_SEQUENCES)
def test_euler_in_degrees_agrees_with_scipy(seq, rng):
    from scipy.spatial.transform import Rotation

    deg = rng.uniform(-180, 180, 3).round(4)
    for intrinsic in (True, False):
        ours = np.array(symkin.euler(seq, tuple(float(x) for x in deg), intrinsic, unit="degrees").evalf(),
                        dtype=float)
        theirs = Rotation.from_euler(seq if intrinsic else seq.lower(), deg, degrees=True).as_matrix()
        np.testing.assert_allclose(ours, theirs, atol=1e-12)


def test_the_euler_rate_matrix_takes_the_unit_its_hint_names():
    b = symkin.coordinates("beta")[0]
    with pytest.raises(symkin.InputError, match='unit="degrees"'):
        symkin.euler_rate_matrix("ZYZ", (90, b, 0))
    assert symkin.euler_rate_matrix("ZYZ", (90, b, 0), unit="degrees") == symkin.euler_rate_matrix(
        "ZYZ", (sp.pi / 2, b, 0))
