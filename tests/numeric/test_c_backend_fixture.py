"""The shared C-backend fixture of tests/numeric/conftest.py: skip without a compiler, fail under CI.

Tier 2 (identities of the test set-up): the helper the fixture calls,
loaded from the conftest file, with ``c_available`` replaced.
"""

import importlib.util
from pathlib import Path

import pytest

pytestmark = pytest.mark.numeric


@pytest.fixture
def conftest():
    spec = importlib.util.spec_from_file_location("numeric_conftest_copy", Path(__file__).with_name("conftest.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_missing_compiler_skips_outside_ci(conftest, monkeypatch):
    monkeypatch.setattr(conftest, "c_available", lambda: False)
    monkeypatch.delenv("CI", raising=False)
    with pytest.raises(pytest.skip.Exception, match="no C compiler here"):
        conftest.require_c_backend()


def test_a_missing_compiler_fails_in_ci(conftest, monkeypatch):
    monkeypatch.setattr(conftest, "c_available", lambda: False)
    monkeypatch.setenv("CI", "true")
    with pytest.raises(pytest.fail.Exception, match="must work in CI"):
        conftest.require_c_backend()


def test_a_working_compiler_passes(conftest, monkeypatch):
    monkeypatch.setattr(conftest, "c_available", lambda: True)
    monkeypatch.setenv("CI", "true")
    assert conftest.require_c_backend() is None


@pytest.mark.parametrize("name", ["test_numeric.py", "test_numeric_edges.py"])
def test_the_c_modules_use_the_shared_fixture(name):
    text = Path(__file__).with_name(name).read_text()
    assert 'pytest.mark.usefixtures("c_backend")' in text and "def _c_backend_present" not in text
