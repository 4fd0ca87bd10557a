"""Fixtures of the numeric tests: the C backend, for the test modules that compile with it.

A module that needs the C backend says so in its ``pytestmark``
(``pytest.mark.usefixtures("c_backend")``). Without a working C compiler
(``cc`` and the Python headers) its tests are skipped -- except under CI
(``CI`` set, as the CI runner's environment has it; ``.ci/run`` installs
the compilers), where the C backend must work and its absence fails the
tests instead of skipping them quietly.
"""

import os

import pytest

from symkin.numeric import c_available


def require_c_backend():
    """Skip the calling test without a working C backend; fail it instead under CI."""
    if not c_available():
        if os.environ.get("CI"):
            pytest.fail("the C backend (cc + Python headers) must work in CI")
        pytest.skip("no C compiler here")


@pytest.fixture(scope="module")
def c_backend():
    """The C backend is there (:func:`require_c_backend`), checked once per module that uses it."""
    require_c_backend()
