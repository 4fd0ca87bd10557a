"""Every error symkin raises on bad input is a SymkinError and the builtin it replaces (issue 23).

The rule is checked on the source itself (no bare ``raise ValueError`` /
``raise TypeError`` left in ``symkin/``), and each class is public as
``symkin.X``: its ``__module__`` says so, so tracebacks, reprs and pickles
never name an internal module path.
"""

import ast
import pickle
from pathlib import Path

import pytest

import symkin
from symkin import errors

pytestmark = pytest.mark.symbolic

SOURCE = Path(symkin.__file__).parent


@pytest.mark.parametrize("name", errors.__all__)
def test_each_error_is_public_a_symkin_error_and_pickles(name):
    cls = getattr(errors, name)
    assert issubclass(cls, symkin.SymkinError) or cls is symkin.SymkinError
    assert cls.__module__ == "symkin" and getattr(symkin, name) is cls
    exc = pickle.loads(pickle.dumps(cls("a message")))
    assert type(exc) is cls and str(exc) == "a message"
    assert b"symkin.errors" not in pickle.dumps(cls("x"))


def test_bad_input_errors_still_are_the_builtins_users_catch():
    assert issubclass(symkin.InputError, ValueError) and issubclass(symkin.InputTypeError, TypeError)
    assert issubclass(symkin.SingularConfigurationError, ValueError)
    assert issubclass(symkin.CompileError, RuntimeError)
    with pytest.raises(ValueError, match="form must be"):
        symkin.robots.planar_2r().jacobian(form="fast")
    with pytest.raises(symkin.InputError, match="form must be"):
        symkin.robots.planar_2r().jacobian(form="fast")


def _bare_raises(path):
    tree = ast.parse(path.read_text(), str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Raise) and node.exc is not None:
            exc = node.exc.func if isinstance(node.exc, ast.Call) else node.exc
            if isinstance(exc, ast.Name) and exc.id in ("ValueError", "TypeError"):
                yield f"{path.name}:{node.lineno} raises {exc.id}"


def test_no_module_raises_a_bare_value_or_type_error():
    found = [hit for path in sorted(SOURCE.rglob("*.py")) for hit in _bare_raises(path)]
    assert not found, "raise symkin.InputError / InputTypeError (or a more specific SymkinError): " + "; ".join(found)


def test_the_old_module_paths_still_hold_the_moved_classes():
    from symkin.numeric.c_build import CompileError
    from symkin.io.grammar import RobotFileError
    from symkin.kinematics.inverse import SingularConfigurationError

    assert (CompileError, RobotFileError, SingularConfigurationError) == (
        symkin.CompileError, symkin.RobotFileError, symkin.SingularConfigurationError)
