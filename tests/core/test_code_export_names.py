"""Exported C and Python code carry symbol names only as inert text (issue 24.9)."""

import ast
import os
import shutil
import subprocess

import pytest
import sympy as sp

from symkin.core.code_export import c_code, python_code, write_c

pytestmark = pytest.mark.numeric

NAMES = ["a */ int injected = 42; /*", 'b"""; import os; os.system("true"); """', "c\\\nd", "e\x1b[2J\u202e"]


def test_python_export_keeps_names_in_the_docstring():
    syms = [sp.Symbol(n) for n in NAMES]
    src = python_code("f", syms, sum(syms))
    tree = ast.parse(src)  # before: the name closed the docstring, and the rest ran as code
    fn = next(n for n in tree.body if isinstance(n, ast.FunctionDef))
    assert [type(n).__name__ for n in tree.body] == ["Expr", "Import", "FunctionDef"]
    assert not any(isinstance(n, (ast.Import, ast.Call)) and getattr(getattr(n, "func", None), "attr", "") == "system"
                   for n in ast.walk(fn))
    ns = {}
    exec(compile(tree, "<export>", "exec"), ns)  # noqa: S102 - vetted above
    assert ns["f"](1.0, 2.0, 3.0, 4.0) == 10.0
    assert "\x1b" not in src and "\u202e" not in src


@pytest.mark.skipif(shutil.which("cc") is None and not os.environ.get("CI"), reason="no C compiler")
def test_c_export_keeps_names_in_comments(tmp_path):
    syms = [sp.Symbol(n) for n in NAMES]
    c, h = c_code("f", syms, sum(syms))
    for text in (c, h):
        comment = text.split("*/", 1)[0]
        assert "injected" in comment  # the name is shown ...
        assert "int injected = 42;" not in text.split("*/", 1)[1]  # ... and nothing of it is code
        assert text.isascii()
    paths = write_c(str(tmp_path), "f", syms, sum(syms))
    src = next(p for p in paths if p.endswith(".c"))
    p = subprocess.run(["cc", "-std=c99", "-Wall", "-Werror", "-c", src, "-o", str(tmp_path / "f.o")],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr  # before: 'injected' defined at file scope, or a syntax error
    nm = subprocess.run(["nm", str(tmp_path / "f.o")], capture_output=True, text=True).stdout
    assert "injected" not in nm
