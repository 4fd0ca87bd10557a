"""Shared fixtures (tolerances and helpers are in support.py)."""

import numpy as np
import pytest


@pytest.fixture
def rng():
    """A seeded generator, so every numeric test is reproducible."""
    return np.random.default_rng(20261214)
