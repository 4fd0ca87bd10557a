"""Public names where modules meet, and an ``Examples`` section on each of them.

* No module calls a private method (``_name``) of a class defined in another
  symkin module: what crosses a module is public and documented
  (``ChainModel.remake``, ``Jacobian.task_matrix`` / ``generic_rank`` /
  ``describe_task`` / ``independent_task``). Names of SymPy's own printer
  protocol (``printer._print``) are SymPy's public protocol, not ours, and
  ``self._name(...)`` is a class's own business (its method, a base class's,
  or a callable attribute of its own). Before
  issue 25's clean-up, ``model/constants.py`` and ``model/tool.py`` called
  ``chain._remake`` and ``kinematics/singular_matrix.py`` five private
  methods of the Jacobian.
* Every public function, class and method of the modules issue 25 added
  (and the members it added to older ones) has a numpydoc ``Examples``
  section with a doctest; the doctests themselves run in the suite
  (``--doctest-modules``).
"""

import ast
from pathlib import Path

import pytest
from sympy.printing.str import StrPrinter

import symkin

pytestmark = pytest.mark.symbolic

SOURCE = Path(symkin.__file__).parent

#: The modules issue 25 added: each public name in them has an Examples section.
ISSUE_25_MODULES = (
    "core/angles.py", "core/condition_roots.py", "core/latex_layout.py", "io/urdf_names.py", "io/urdf_tree.py",
    "kinematics/singular_chain.py", "kinematics/singular_matrix.py", "kinematics/singular_names.py",
    "kinematics/tool_tail.py", "model/constants.py", "model/tool.py", "numeric/c_linalg.py",
    "report/condition_notes.py", "report/singularity_sections.py", "report/urdf_documents.py",
    "core/operations.py", "core/vanishing.py", "core/latex_names.py", "io/tool_text.py", "parallel/names.py", "cli/__init__.py",
    "cli/commands.py", "cli/robot_args.py", "cli/emission.py", "cli/usage.py",
)

#: Members issue 25 added to older modules (or made public there).
ISSUE_25_MEMBERS = (
    ("core/singular_sets.py", "Singularity.is_design"), ("core/singular_sets.py", "Singularity.solution"),
    ("report/layout.py", "Layout.tag_reserve"), ("model/chain_model.py", "ChainModel.remake"),
    ("kinematics/jacobian.py", "Jacobian.task_matrix"), ("kinematics/jacobian.py", "Jacobian.generic_rank"),
    ("kinematics/jacobian.py", "Jacobian.describe_task"), ("kinematics/jacobian.py", "Jacobian.independent_task"),
)


def _trees():
    return {p: ast.parse(p.read_text()) for p in sorted(SOURCE.rglob("*.py"))}


def _private_methods(trees):
    """``{name: {module paths}}`` of the private (not dunder) methods of symkin's classes."""
    out = {}
    for p, tree in trees.items():
        for node in ast.walk(tree):
            if isinstance(node, ast.ClassDef):
                for m in node.body:
                    if isinstance(m, (ast.FunctionDef, ast.AsyncFunctionDef)) and m.name.startswith("_") \
                            and not m.name.startswith("__"):
                        out.setdefault(m.name, set()).add(p)
    return out


def _foreign_private_calls(trees):
    defined = _private_methods(trees)
    for p, tree in trees.items():
        for node in ast.walk(tree):
            if not (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)):
                continue
            name, receiver = node.func.attr, node.func.value
            if name not in defined or p in defined[name] or hasattr(StrPrinter, name):
                continue
            if isinstance(receiver, ast.Name) and receiver.id in ("self", "cls") or \
                    isinstance(receiver, ast.Call) and getattr(receiver.func, "id", None) == "super":
                continue   # its own (or its base class's) method, or an attribute of its own that is called
            yield f"{p.relative_to(SOURCE)}:{node.lineno}: calls .{name} (a private method of " \
                  f"{', '.join(str(d.relative_to(SOURCE)) for d in sorted(defined[name]))})"


def test_no_module_calls_another_modules_private_method():
    assert list(_foreign_private_calls(_trees())) == []


def test_the_check_sees_a_private_call_across_modules():
    """The rule on two small modules: the call of ``_remake`` from another module is found, its own is not."""
    model = SOURCE / "model" / "chain_model.py"
    other = SOURCE / "model" / "constants.py"
    trees = {model: ast.parse("class ChainModel:\n    def _remake(self):\n        return self._remake()\n"),
             other: ast.parse("def name_constants(chain):\n    return chain._remake()\n")}
    assert list(_foreign_private_calls(trees)) == ["model/constants.py:2: calls ._remake (a private method of "
                                                   "model/chain_model.py)"]


def _has_examples(doc) -> bool:
    lines = (doc or "").splitlines()
    return any(a.strip() == "Examples" and b.strip().startswith("---") for a, b in zip(lines, lines[1:])) \
        and ">>>" in doc


def _public_members(tree):
    """``(qualified name, node)`` of the public functions and classes of a module, and their public methods."""
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)) and not node.name.startswith("_"):
            yield node.name, node
            if isinstance(node, ast.ClassDef):
                for m in node.body:
                    if isinstance(m, (ast.FunctionDef, ast.AsyncFunctionDef)) and not m.name.startswith("_"):
                        yield f"{node.name}.{m.name}", m


@pytest.mark.parametrize("rel", ISSUE_25_MODULES)
def test_each_public_name_of_the_module_has_examples(rel):
    tree = ast.parse((SOURCE / rel).read_text())
    assert _has_examples(ast.get_docstring(tree)), f"{rel}: the module docstring has no Examples"
    missing = [name for name, node in _public_members(tree) if not _has_examples(ast.get_docstring(node))]
    assert missing == [], f"{rel}: no Examples section in {missing}"


@pytest.mark.parametrize("rel,member", ISSUE_25_MEMBERS, ids=[m for _, m in ISSUE_25_MEMBERS])
def test_each_added_member_has_examples(rel, member):
    found = dict(_public_members(ast.parse((SOURCE / rel).read_text())))
    assert member in found, f"{rel} has no {member}"
    assert _has_examples(ast.get_docstring(found[member])), f"{rel}: {member} has no Examples section"


def test_an_examples_heading_needs_its_rule_and_a_doctest():
    assert _has_examples("Text.\n\nExamples\n--------\n>>> 1\n1\n")
    assert not _has_examples("Examples are in the module docstring.\n")
    assert not _has_examples("Examples\n--------\nSee the class.\n")
