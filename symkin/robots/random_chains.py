r"""Random DH chains of any length, for benchmarks and scale tests.

:func:`random_dh_chain` draws what the scale benchmark of issue 13 uses:
``α_{i-1} ∈ {0, ±π/2}``, about 60 % of the lengths ``a_{i-1}`` and offsets
``d_i`` symbolic (the rest zero), about one joint in five prismatic, with a
fixed seed. ``numeric=True`` gives the same chain with every symbolic
length replaced by a number in [0.05, 0.5] (``chain.parameters`` holds them
for the symbolic one).

Examples
--------
>>> from symkin.robots.random_chains import random_dh_chain
>>> ch = random_dh_chain(12, seed=0)
>>> ch.dof, ch.name
(12, 'random-12-seed-0')
>>> "".join(ch.kinds) == "".join(random_dh_chain(12, seed=0).kinds)
True
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from ..chain import SerialChain
from ..core.coordinates import coordinates
from ..errors import InputError

__all__ = ["random_dh_chain"]


def random_dh_chain(n: int, seed: int = 0, symbolic: float = 0.6, prismatic: float = 0.2,
                    numeric: bool = False) -> SerialChain:
    """A random ``n``-axis modified-DH chain (reproducible from ``seed``).

    Parameters
    ----------
    n : int
        Number of joints (≥ 1).
    seed : int
    symbolic : float
        Probability that a length ``a_{i-1}`` or offset ``d_i`` is a symbol (else 0).
    prismatic : float
        Probability that a joint is prismatic (its ``d_i`` is the coordinate).
    numeric : bool
        Numbers for the lengths instead of symbols.

    Raises
    ------
    ValueError
        For ``n < 1`` or probabilities outside [0, 1].
    """
    if not isinstance(n, int) or n < 1:
        raise InputError(f"a chain needs at least one joint, not n={n!r}")
    if not (0 <= symbolic <= 1 and 0 <= prismatic <= 1):
        raise InputError("symbolic and prismatic are probabilities in [0, 1]")
    rng = np.random.default_rng(seed)
    alphas = [0, sp.pi / 2, -sp.pi / 2]
    rows, params = [], {}
    kinds = ["P" if rng.random() < prismatic else "R" for _ in range(n)]
    qs = coordinates(" ".join(f"q_{i}" for i in range(1, n + 1)))
    if n == 1:
        qs = (qs,) if not isinstance(qs, tuple) else qs
    for i in range(1, n + 1):
        alpha = alphas[int(rng.integers(3))] if i > 1 else 0
        a = d = sp.S.Zero
        if i > 1 and rng.random() < symbolic:
            a = sp.Symbol(f"a_{i - 1}", positive=True)
            params[a.name] = round(float(rng.uniform(0.05, 0.5)), 3)
        if rng.random() < symbolic:
            d = sp.Symbol(f"d_{i}", positive=True)
            params[d.name] = round(float(rng.uniform(0.05, 0.5)), 3)
        q = qs[i - 1]
        row = {"alpha": alpha, "a": a}
        if kinds[i - 1] == "P":
            row.update(d=d + q if d != 0 else q, theta=0)
        else:
            row.update(d=d, theta=q)
        rows.append(row)
    chain = SerialChain.from_dh(rows, name=f"random-{n}-seed-{seed}", parameters=params)
    if numeric:
        return chain.subs({k: sp.Float(v) for k, v in params.items()})
    return chain
