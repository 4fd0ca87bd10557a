"""Bad input to the foundation gets an error that names the problem."""

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin import (
    AxisError,
    NotARotationError,
    NotSkewSymmetricError,
    ShapeError,
    UnknownSequenceError,
    coordinates,
)

pytestmark = pytest.mark.symbolic

a, b, g = coordinates("alpha beta gamma")


def test_non_3x3_matrix():
    with pytest.raises(ShapeError, match="3×3"):
        symkin.omega_space(sp.eye(4))
    with pytest.raises(ShapeError, match="3×3"):
        symkin.check_rotation([[1, 0], [0, 1]])


def test_numeric_matrix_not_orthonormal():
    with pytest.raises(NotARotationError, match="not a rotation"):
        symkin.check_rotation(np.diag([1.0, 2.0, 1.0]))
    with pytest.raises(NotARotationError, match="det R"):
        symkin.check_rotation(np.diag([1.0, 1.0, -1.0]))
    assert not symkin.is_rotation([[1, 1, 0], [0, 1, 0], [0, 0, 1]])


def test_symbolic_matrix_not_orthonormal():
    M = sp.Matrix([[sp.cos(a), 0, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(NotARotationError):
        symkin.omega_space(M)


@pytest.mark.parametrize("seq", ["ZZY", "XYY", "ABC", "ZY", "ZYZX", ""])
def test_unknown_sequence(seq):
    with pytest.raises(UnknownSequenceError, match="unknown Euler sequence"):
        symkin.euler(seq, (a, b, g))
    with pytest.raises(UnknownSequenceError):
        symkin.euler_rate_matrix(seq, (a, b, g))


def test_unknown_sequence_says_why_for_repeated_axis():
    with pytest.raises(UnknownSequenceError, match="same axis"):
        symkin.euler("ZZY", (a, b, g))


def test_wrong_number_of_angles():
    with pytest.raises(ShapeError, match="exactly 3 angles, got 2"):
        symkin.euler("ZYZ", (a, b))
    with pytest.raises(ShapeError):
        symkin.euler("ZYZ", a)


def test_zero_axis():
    with pytest.raises(AxisError, match="zero length"):
        symkin.rot((0, 0, 0), a)
    with pytest.raises(AxisError, match="unknown axis"):
        symkin.rot("W", a)
    with pytest.raises(ShapeError, match="3 components"):
        symkin.rot((1, 0), a)


def test_vee_of_non_skew():
    with pytest.raises(NotSkewSymmetricError, match=r"S\[0,1\]"):
        symkin.vee([[0, 1, 0], [1, 0, 0], [0, 0, 0]])
    with pytest.raises(NotSkewSymmetricError, match="diagonal"):
        symkin.vee(sp.eye(3))


def test_dot_of_plain_symbol():
    with pytest.raises(TypeError, match="Coordinate"):
        symkin.dot(sp.Symbol("x"))


def test_frame_keyword():
    with pytest.raises(ValueError, match="frame"):
        symkin.euler_rate_matrix("ZYZ", (a, b, g), frame="world")
