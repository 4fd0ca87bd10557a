"""symkin.core.operations.count_ops gives sympy.count_ops' number on every kind of expression symkin builds."""

import random

import pytest
import sympy as sp

from symkin import robots
from symkin.core.operations import count_ops

pytestmark = pytest.mark.numeric  # tier 2: an identity with SymPy's own count, on seeded random expressions

x, y, z = sp.symbols("x y z")
a = sp.Symbol("a", positive=True)


def _random_expr(rng, depth):
    """A seeded random expression over sums, products, powers, quotients, functions and numbers."""
    if depth == 0 or rng.random() < 0.2:
        return rng.choice([x, y, z, a, sp.Integer(rng.randint(-3, 3)), sp.Rational(rng.randint(-5, 5), rng.randint(1, 4)),
                           sp.Float(rng.uniform(-2, 2)), sp.pi, sp.E])
    k = rng.randint(0, 8)
    sub = lambda: _random_expr(rng, depth - 1)  # noqa: E731
    if k == 0:
        return sp.Add(*[sub() for _ in range(rng.randint(2, 4))])
    if k == 1:
        return sp.Mul(*[sub() for _ in range(rng.randint(2, 4))])
    if k == 2:
        return -sub()
    if k == 3:
        return sub() / sub()
    if k == 4:
        return sub() ** rng.choice([2, -1, -2, sp.Rational(1, 2), y])
    if k == 5:
        return rng.choice([sp.sin, sp.cos, sp.exp, sp.Abs, sp.sign])(sub())
    if k == 6:
        return sp.atan2(sub(), sub())
    if k == 7:
        return sp.Max(sub(), sub())
    return sp.Piecewise((sub(), x > 0), (sub(), True))


@pytest.mark.parametrize("seed", range(40))
def test_random_expressions_count_as_sympy_counts(seed):
    rng = random.Random(seed)
    for _ in range(25):
        try:
            e = _random_expr(rng, 4)
        except (ZeroDivisionError, ValueError):
            continue
        assert count_ops(e) == sp.count_ops(e), e


@pytest.mark.parametrize("name", ["planar_3r", "puma560", "stanford", "scara"])
def test_catalogue_jacobians_count_as_sympy_counts(name):
    J = getattr(robots, name)().jacobian(frame=0).matrix
    assert count_ops(J) == sum(sp.count_ops(e) for e in J)
    assert all(count_ops(e) == sp.count_ops(e) for e in J)


def test_quirks_of_sympy_are_kept():
    # -(x + y) counts NEG only (SymPy walks the sum's terms without its ADD); 1/x is DIV, x**-2 DIV and POW
    for e, n in [(sp.Mul(-1, x + y, evaluate=False), None), (1 / x, 1), (x ** -2, 2), (-2 / (3 * x), 3),
                 (sp.Eq(x, y), 1), (sp.Piecewise((x, x > 0), (y, True)), 1), (sp.E, 1), (sp.S.One, 0)]:
        assert count_ops(e) == sp.count_ops(e)
        if n is not None:
            assert count_ops(e) == n


def test_numeric_radicals_beside_a_rational_count_as_sympy_rebuilds_them():
    # found in review: SymPy's fraction() rebuilds the numerator with Mul(*numer), which merges the radicals
    e = sp.Rational(2, 9) * sp.sqrt(3) * sp.Integer(3) ** sp.Rational(3, 4) * sp.Integer(6) ** sp.Rational(1, 4) * sp.I
    assert count_ops(e) == sp.count_ops(e)
    assert count_ops(-e) == sp.count_ops(-e)
    assert count_ops(e * x + sp.sqrt(2) * y / 3) == sp.count_ops(e * x + sp.sqrt(2) * y / 3)


def test_other_objects_go_to_sympy():
    assert count_ops(sp.Tuple(x + y, x * y)) == sp.count_ops(sp.Tuple(x + y, x * y)) == 2
    assert count_ops([x + 1, x - 1]) == sp.count_ops([x + 1, x - 1])
    assert count_ops(x > y) == sp.count_ops(x > y)


def test_a_deep_tree_is_counted():
    e = x
    for k in range(1, 151):
        e = sp.sin(e + k)
    assert count_ops(e) == sp.count_ops(e) == 300
