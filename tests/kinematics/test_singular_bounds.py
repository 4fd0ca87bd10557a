"""Singular sets of real URDF arms finish or stop early: the bounds on factoring and on irrational family proofs.

Issue 25.2: the xArm7 to ``link_eef`` ran for minutes in the proofs of families through roots such as
``θ_4 = -atan(32551/77027)``, and the SO-101's Gram determinant in ``sympy.factor``. Now the first says which
factor's families it left out (and proves the rest); the second stops with the numeric route.
"""

import importlib.metadata
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import symkin.core.determinants as determinants
from symkin import SizeLimitError, robots
from symkin.io.urdf import from_urdf
from symkin.kinematics.redundant_families import MAX_IRRATIONAL_OPS, costly_roots, redundant_families

pytestmark = pytest.mark.numeric   # tier 2: the families checked by the numeric rank, the bounds by their effect


def _published(rel):
    dist = importlib.metadata.distribution("example-robot-data")
    hits = [f for f in dist.files or () if str(f).replace("\\", "/").endswith("robots/" + rel)]
    assert len(hits) == 1, rel
    return Path(dist.locate_file(hits[0]))


def test_a_small_matrix_is_tried_through_every_root():
    t1, t2 = sp.symbols("theta_1 theta_2")
    f = 3 * sp.sin(t1) + 4 * sp.cos(t1)
    A = sp.Matrix([[1, 0, f], [0, sp.sin(t2), f]])     # minors sin(theta_2), f, -f sin(theta_2): rank 1 where both vanish
    fams = redundant_families(A, (t1, t2), minor_factors=[f, sp.sin(t2)])
    assert costly_roots(A, (t1, t2), [f, sp.sin(t2)]) == ()
    assert [str(c.factor) for fam in fams for c in fam.conditions] == [str(f), "sin(theta_2)"]


def test_a_large_matrix_leaves_irrational_roots_out_and_names_them():
    t1, t2 = sp.symbols("theta_1 theta_2")
    f = 3 * sp.sin(t1) + 4 * sp.cos(t1)
    bulk = sp.Add(*[sp.cos(k * t1) * sp.sin(t2) for k in range(1, 40)], evaluate=True)
    A = sp.Matrix([[1, 0, f], [0, sp.sin(t2), f + sp.sin(t2) * bulk]])
    from symkin.core.operations import count_ops
    assert count_ops(A) > MAX_IRRATIONAL_OPS
    left = costly_roots(A, (t1, t2), [f, sp.sin(t2)])
    assert [str(c.factor) for c in left] == [str(f)]
    fams = redundant_families(A, (t1, t2), minor_factors=[f, sp.sin(t2)])
    assert not any(c.factor == f for fam in fams for c in fam.conditions)


def test_a_large_matrix_names_its_untried_factor_in_the_singular_set_and_its_document():
    from symkin.kinematics.singular_matrix import jacobian_singularities
    from symkin.kinematics.singular_chain import _as_jacobian

    t1, t2 = sp.symbols("theta_1 theta_2")
    f = 3 * sp.sin(t1) + 4 * sp.cos(t1)
    bulk = sp.Add(*[sp.cos(k * t1) * sp.sin(t2) for k in range(1, 40)])
    s = jacobian_singularities(_as_jacobian(sp.Matrix([[1, 0, f], [0, sp.sin(t2), f + sp.sin(t2) * bulk]])))
    assert [c.factor for c in s.untried] == [f]
    assert "1 one-variable factor of the minors not tried" in s.description
    assert robots.puma560().singularities().untried == ()


def test_a_piece_past_the_factoring_bound_is_refused_with_the_numeric_route(monkeypatch):
    monkeypatch.setattr(determinants, "MAX_FACTOR_OPS", 5)
    with pytest.raises(SizeLimitError, match=r"puma560: the singular set is not derived in closed form .*factoring"
                                             r".*past the bound of 5.*numerically"):
        robots.puma560().singularities()


@pytest.mark.slow
def test_xarm7_link_eef_says_which_families_it_left_out_and_the_rest_hold(rng):
    chain = from_urdf(_published("xarm_description/urdf/xarm7.urdf"), tip="link_eef")
    s = chain.singularities()
    assert f"{len(s.untried)} one-variable factors of the minors not tried" in s.description
    assert "numerically" in s.description
    assert len(s.untried) == 2               # theta_4's offset root and a nested radical; str() names each
    for left in s.untried:
        assert left.variables == (chain.coordinates[3],) and any(not (v / sp.pi).is_Rational for v in left.values)
        assert f"not tried: families through {sp.sstr(left.factor)} = 0" in str(s)
    f = chain.jacobian(form="program").lambdify()
    coords = list(chain.coordinates)
    assert s.families
    for fam in s.families:
        Q = rng.uniform(-np.pi, np.pi, (5, len(coords)))
        for c in fam.conditions:
            Q[:, coords.index(c.variables[0])] = float(sorted(c.values, key=sp.default_sort_key)[0])
        for q in Q:
            sv = np.linalg.svd(np.asarray(f(q), dtype=float), compute_uv=False)
            assert sv[-1] < 1e-9 * sv[0], (str(fam), sv)


@pytest.mark.slow
def test_so101_gram_determinant_stops_with_the_numeric_route():
    chain = from_urdf(_published("so_arm_description/urdf/so101.urdf"), tip="gripper_frame_link")
    with pytest.raises(SizeLimitError, match=r"factoring: an expression of \d+ operations is past the bound of "
                                             r"3000.*look for singular configurations numerically"):
        chain.singularities()


@pytest.mark.slow
def test_the_document_of_xarm7_names_the_untried_factors_once():
    from symkin.report import robot_derivation

    chain = from_urdf(_published("xarm_description/urdf/xarm7.urdf"), tip="link_eef")
    text = robot_derivation(chain, "singularities", constants="exact").to_text()
    (line,) = [ln for ln in text.splitlines() if ln.startswith("No family was tried through the roots of ")]
    assert line.count(" = 0") == 2 and "Eq(" not in line and "numerically" in line
    assert "not tried" not in text.split("No family")[0]   # the description's own clause is not repeated
