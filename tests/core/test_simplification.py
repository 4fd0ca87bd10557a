"""The fast simplifier: value-preserving (Hypothesis), idempotent, compact."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings, strategies as st
from sympy import cos, sin

from symkin import coordinates, dot, robots
from symkin.core.simplification import count_ops_cse, cse, is_trig_zero, simplify, trig_reduce
from support import EXACT_TOL

pytestmark = pytest.mark.numeric

q = coordinates("q_1:4")
qd = dot(q)
L = sp.symbols("l_1:3", positive=True)
ATOMS = [sin(q[0]), cos(q[0]), sin(q[1]), cos(q[1]), sin(q[2]), cos(q[2]),
         sin(q[0] + q[1]), cos(q[1] + q[2]), L[0], L[1], qd[0], qd[1]]

term = st.builds(lambda c, fs: c * sp.Mul(*fs), st.integers(-3, 3),
                 st.lists(st.sampled_from(ATOMS), min_size=1, max_size=4))
poly = st.lists(term, min_size=1, max_size=7).map(lambda ts: sp.Add(*ts))
ARGS = list(q) + list(L) + list(qd)


def _value(expr, pts):
    f = sp.lambdify(ARGS, expr, "numpy")
    return np.array([f(*p) for p in pts], dtype=float)


POINTS = np.random.default_rng(7).uniform(-2, 2, size=(12, len(ARGS)))


@settings(max_examples=60, deadline=None)
@given(poly, st.sampled_from(["rates", "terms", None]))
def test_value_preserved_at_random_points(expr, group):
    out = simplify(expr, group)
    assert np.allclose(_value(out, POINTS), _value(expr, POINTS), atol=EXACT_TOL * 100, rtol=EXACT_TOL * 100)
    assert is_trig_zero(out - expr)


@settings(max_examples=60, deadline=None)
@given(poly, st.sampled_from(["rates", "terms", None]))
def test_idempotent(expr, group):
    once = simplify(expr, group)
    assert simplify(once, group) == once


def test_angle_sum_collapse_and_pythagoras():
    a, b, c = q
    assert simplify(cos(a) * cos(b) - sin(a) * sin(b)) == cos(a + b)
    assert simplify(sin(a) * cos(b) + cos(a) * sin(b)) == sin(a + b)
    assert simplify(cos(a) * cos(b) + sin(a) * sin(b)) == cos(a - b)
    # three angles build up step by step
    e = sp.expand(sp.expand_trig(cos(a + b + c)))
    assert simplify(e) == cos(a + b + c)
    assert simplify(L[0] * sin(a) ** 2 + L[0] * cos(a) ** 2) == L[0]
    assert trig_reduce(sin(a) ** 2 + cos(a) ** 2 - 1) == 0


def test_common_length_factored():
    a, b, _ = q
    e = L[0] * L[1] * sin(a) * qd[0] + L[0] * L[1] * cos(b) * qd[0]
    assert simplify(e) == L[0] * L[1] * (sin(a) + cos(b)) * qd[0]


def test_cse_shares_subexpressions():
    J = robots.puma560().link_velocities().base()[6].v
    reps, red = cse(J)
    assert len(reps) > 0 and red.shape == (3, 1)
    assert count_ops_cse(J) < sum(sp.count_ops(e) for e in J)
