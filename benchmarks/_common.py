"""Pieces shared by the benchmark scripts: the robots, a hand-written DH
builder for the naive SymPy routes, CPU timing with SymPy's cache cleared,
and numeric agreement checks. Not a test and not part of symkin."""

from __future__ import annotations

import random
import time

import sympy as sp
from sympy.core.cache import clear_cache

import symkin

ROBOTS = {"puma560": symkin.robots.puma560, "ur5": symkin.robots.ur5}


def dh_matrix(convention, alpha, a, d, theta) -> sp.Matrix:
    """The 4x4 DH transform of one row, written out by hand.

    modified (Craig): RotX(α_{i-1}) TransX(a_{i-1}) RotZ(θ_i) TransZ(d_i);
    standard:         RotZ(θ_i) TransZ(d_i) TransX(a_i) RotX(α_i).
    """
    ca, sa, ct, st = sp.cos(alpha), sp.sin(alpha), sp.cos(theta), sp.sin(theta)
    if convention == "modified":
        return sp.Matrix([
            [ct, -st, 0, a],
            [st * ca, ct * ca, -sa, -sa * d],
            [st * sa, ct * sa, ca, ca * d],
            [0, 0, 0, 1],
        ])
    if convention == "standard":
        return sp.Matrix([
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0, sa, ca, d],
            [0, 0, 0, 1],
        ])
    raise ValueError(convention)


def cpu(fn, *args, **kw):
    clear_cache()
    t0 = time.process_time()
    result = fn(*args, **kw)
    return time.process_time() - t0, result


def ops(exprs) -> int:
    return int(sp.count_ops(list(exprs)))


def random_point(symbols, rng):
    return [rng.uniform(0.1, 1.0) if s.is_positive else rng.uniform(-1.0, 1.0) for s in symbols]


def agree(a, b, symbols, points=3, seed=1) -> float:
    """Largest |a - b| over random numeric points (all symbols in [-1, 1]; lengths > 0)."""
    rng = random.Random(seed)
    worst = 0.0
    fa, fb = sp.lambdify(symbols, list(a)), sp.lambdify(symbols, list(b))
    for _ in range(points):
        x = random_point(symbols, rng)
        worst = max(worst, max(abs(u - v) for u, v in zip(fa(*x), fb(*x))))
    return worst
