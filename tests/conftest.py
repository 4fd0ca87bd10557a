"""Shared fixtures and the one place where numeric tolerances live."""

import numpy as np
import pytest

#: Agreement of two double-precision evaluations of the same closed form.
EXACT_TOL = 1e-12
#: Central finite differences with step FD_STEP: error O(h²) ≈ 1e-10, plus rounding.
FD_STEP = 1e-5
FD_TOL = 1e-7


@pytest.fixture
def rng():
    """A seeded generator, so every numeric test is reproducible."""
    return np.random.default_rng(20261214)
