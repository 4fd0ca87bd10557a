"""Bad chain input gets a clear error naming the row and the problem."""

import pytest
import sympy as sp

from symkin import DHError, FrameIndexError, SerialChain, coordinates, robots

pytestmark = pytest.mark.symbolic

q1, q2 = coordinates("q_1 q_2")


def test_unknown_key_names_row_and_key():
    with pytest.raises(DHError, match=r"row 2: unknown key 'length'"):
        SerialChain.from_dh([{"theta": q1}, {"length": 1, "theta": q2}])


def test_standard_names_in_wrong_keys_get_a_hint():
    with pytest.raises(DHError, match=r"row 1: unknown key 'r'.*use 'a'"):
        SerialChain.from_dh([{"theta": q1, "r": 1}], "standard")


def test_coordinate_in_theta_and_d():
    with pytest.raises(DHError, match=r"row 1: coordinate q_1 appears in both theta and d"):
        SerialChain.from_dh([{"theta": q1, "d": q1}])


def test_coordinate_in_two_rows():
    with pytest.raises(DHError, match=r"rows 1 and 2"):
        SerialChain.from_dh([{"theta": q1}, {"theta": q1 + 1}])


def test_row_not_a_mapping():
    with pytest.raises(DHError, match=r"row 2 must be a mapping"):
        SerialChain.from_dh([{"theta": q1}, [0, 1, 0, q2]])


def test_rows_not_a_sequence():
    with pytest.raises(DHError, match="sequence of mappings"):
        SerialChain.from_dh({"theta": q1})


def test_coordinate_in_alpha():
    with pytest.raises(DHError, match=r"row 1: alpha .* contains a joint coordinate"):
        SerialChain.from_dh([{"alpha": q1}])


def test_declared_joint_kind_mismatch():
    with pytest.raises(DHError, match=r"declared a P joint but the coordinate is in theta"):
        SerialChain.from_dh([{"theta": q1, "joint": "P"}])


def test_unknown_convention():
    with pytest.raises(DHError, match="convention"):
        SerialChain.from_dh([{"theta": q1}], convention="craig")


def test_string_values_are_not_parsed():
    with pytest.raises(DHError, match="string"):
        SerialChain.from_dh([{"theta": q1, "a": "__import__('os')"}])


def test_non_real_value():
    with pytest.raises(DHError, match="not real"):
        SerialChain.from_dh([{"theta": q1, "a": sp.I}])


@pytest.mark.parametrize("i,j", [(5, 0), (0, 7), (-9, 0)])
def test_transform_index_out_of_range(i, j):
    ch = robots.planar_3r()
    with pytest.raises(FrameIndexError, match=r"out of range: planar-3r has frames 0 … 4"):
        ch.transform(i, j)


def test_transform_index_type():
    with pytest.raises(FrameIndexError, match="must be an int"):
        robots.planar_3r().transform(1.5)


def test_unknown_robot():
    with pytest.raises(KeyError, match="unknown robot 'puma'"):
        robots.get("puma")
