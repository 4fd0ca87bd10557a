"""Execute every notebook in ``notebooks/`` top to bottom; a cell that raises fails the test.

The notebooks are committed without outputs. Each one runs in a fresh kernel
started from *this* interpreter (``sys.executable -m ipykernel_launcher``),
through a private kernel spec named ``python3``, so the kernel imports the
same symkin that pytest does -- whatever ``python3`` kernel the user or the
system may have installed elsewhere. The repository root is put on the
kernel's ``PYTHONPATH`` as well, and the kernel's working directory is
``notebooks/``.

Needs ``nbclient``, ``nbformat`` and ``ipykernel`` (the test extra). Without
them the tests are skipped -- except under CI (the ``CI`` environment variable
set), where they fail with a message saying what to install.

A notebook that uses an optional numeric backend (JAX, PyTorch, CasADi,
Dask) runs again with each backend missing: a directory of stub packages
that raise ``ModuleNotFoundError`` on import goes first on the kernel's
``PYTHONPATH``, as if the backend were not installed. Every cell must still
run (the backend's own cells print a note and skip), and the note must be
printed. ``make notebooks`` installs the ``notebooks`` extra, which must hold
every package the notebooks import but PyTorch.
"""

import ast
import json
import os
import re
import sys
import tomllib
from importlib.metadata import packages_distributions
from pathlib import Path

import pytest
from support import ROOT

pytestmark = [pytest.mark.numeric, pytest.mark.slow]  # a Jupyter kernel per notebook

NOTEBOOK_DIR = ROOT / "notebooks"
NOTEBOOKS = sorted(NOTEBOOK_DIR.glob("*.ipynb"))
#: Seconds a single cell may take (the notebooks take seconds in all).
CELL_TIMEOUT = 600


def _require_jupyter():
    """Import the execution stack, or skip (locally) / fail (under CI)."""
    try:
        import ipykernel  # noqa: F401
        import jupyter_client
        import nbclient
        import nbformat
    except ImportError as exc:
        msg = (f"executing the notebooks needs nbclient, nbformat and ipykernel ({exc}); "
               f"install them with: {sys.executable} -m pip install nbclient nbformat ipykernel")
        if os.environ.get("CI"):
            pytest.fail(msg, pytrace=False)
        pytest.skip(msg)
    return jupyter_client, nbclient, nbformat


def _kernel_specs(kernels: Path, first: tuple[str, ...] = (), env: dict | None = None) -> Path:
    """A kernel spec ``python3`` in ``kernels`` that runs this interpreter: ``first``, then the repo on PYTHONPATH."""
    spec = kernels / "python3"
    spec.mkdir(parents=True)
    pythonpath = os.pathsep.join(p for p in (*first, str(ROOT), os.environ.get("PYTHONPATH")) if p)
    (spec / "kernel.json").write_text(json.dumps({
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": f"Python 3 ({sys.executable})",
        "language": "python",
        "env": {"PYTHONPATH": pythonpath, **(env or {})},
    }))
    return kernels


@pytest.fixture(scope="module")
def kernel_spec_dir(tmp_path_factory):
    """A kernel spec ``python3`` that runs this interpreter, with the repo on PYTHONPATH."""
    return _kernel_specs(tmp_path_factory.mktemp("kernels"))


def test_notebooks_exist():
    assert NOTEBOOKS, f"no notebooks found in {NOTEBOOK_DIR}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_is_committed_without_outputs(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    dirty = [i for i, c in enumerate(nb["cells"])
             if c["cell_type"] == "code" and (c.get("outputs") or c.get("execution_count") is not None)]
    assert not dirty, (f"{path.name}: code cells {dirty} have outputs; clear them with "
                       f"`jupyter nbconvert --clear-output --inplace {path.relative_to(ROOT)}`")


def _run(path, kernel_spec_dir):
    """Execute the notebook at ``path`` in a kernel of ``kernel_spec_dir``; the executed notebook."""
    jupyter_client, nbclient, nbformat = _require_jupyter()
    from jupyter_client.kernelspec import KernelSpecManager
    from jupyter_client.manager import KernelManager

    nb = nbformat.read(path, as_version=4)
    ksm = KernelSpecManager(kernel_dirs=[str(kernel_spec_dir)], ensure_native_kernel=False)
    km = KernelManager(kernel_name="python3", kernel_spec_manager=ksm)
    assert km.kernel_spec.argv[0] == sys.executable
    client = nbclient.NotebookClient(
        nb,
        km=km,
        kernel_name="python3",
        timeout=CELL_TIMEOUT,
        allow_errors=False,  # the first failing cell raises CellExecutionError
        resources={"metadata": {"path": str(NOTEBOOK_DIR)}},
    )
    try:
        client.execute()
    except nbclient.exceptions.CellExecutionError as exc:
        pytest.fail(f"{path.name}: a cell failed:\n{exc}", pytrace=False)
    ran = [c for c in nb.cells if c.cell_type == "code" and c.get("execution_count")]
    assert ran, f"{path.name}: no code cell was executed"
    return nb


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_runs(path, kernel_spec_dir):
    _run(path, kernel_spec_dir)


#: An optional backend -> the modules its absence hides (as if its extra were not installed).
BACKENDS = {"torch": ("torch",), "jax": ("jax", "jaxlib"), "casadi": ("casadi",), "dask": ("dask", "distributed")}


def _code(path) -> str:
    nb = json.loads(path.read_text(encoding="utf-8"))
    return "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")


def _uses(path, modules) -> bool:
    """Whether the notebook imports one of ``modules`` (``import m``, ``from m ...`` or ``optional("m", ...)``)."""
    names = "|".join(map(re.escape, modules))
    return re.search(rf"^\s*(?:import|from)\s+(?:{names})\b|\boptional\(\s*[\"'](?:{names})\b",
                     _code(path), re.M) is not None


ABSENT = [(p, b) for p in NOTEBOOKS for b in BACKENDS if _uses(p, BACKENDS[b])]


def test_the_backend_notebooks_are_found():
    assert {b for p, b in ABSENT if p.name.startswith("07_")} == set(BACKENDS)


@pytest.mark.parametrize("path,backend", ABSENT, ids=[f"{p.name}-without-{b}" for p, b in ABSENT])
def test_notebook_runs_without_an_optional_backend(path, backend, tmp_path):
    """Every cell runs with ``backend`` not importable; its cells say they are skipped.

    Can fail: a cell of another section that uses a name the missing
    backend's cell sets (07's CasADi cells used the PyTorch cell's
    ``target``), or an unguarded ``import`` of the backend.
    """
    stubs = tmp_path / "stubs"
    for module in BACKENDS[backend]:
        (stubs / module).mkdir(parents=True)
        (stubs / module / "__init__.py").write_text(
            f"raise ModuleNotFoundError(\"No module named '{module}' (hidden by the notebook test)\", "
            f"name={module!r})\n")
    kernels = _kernel_specs(tmp_path / "kernels", first=(str(stubs),), env={"SYMKIN_SWEEP_POINTS": "8000"})
    nb = _run(path, kernels)
    printed = "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", ()))
    assert "hidden by the notebook test" in printed and "is not installed" in printed, (
        f"{path.name} without {backend}: no note saying it is missing; printed:\n{printed[-3000:]}")


def _imported(path) -> set[str]:
    """Top-level modules a notebook imports (``import``, ``from``, ``optional("m", ...)``), magics left out."""
    found = set()
    source = "\n".join(l for l in _code(path).splitlines() if not l.lstrip().startswith(("%", "!")))
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0:
            found.add(node.module.split(".")[0])
        elif (isinstance(node, ast.Call) and getattr(node.func, "id", None) == "optional" and node.args
              and isinstance(node.args[0], ast.Constant)):
            found.add(node.args[0].value.split(".")[0])
    return found


def test_make_notebooks_installs_what_the_notebooks_import_but_pytorch():
    """The ``notebooks`` extra (``make notebooks``) holds every third-party package a notebook imports, but torch.

    Can fail: a notebook that starts using a package the extra lacks (07's
    ``import distributed`` under a JupyterLab-and-Matplotlib extra).
    """
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    name = lambda req: re.split(r"[\s\[<>=!~;]", req, maxsplit=1)[0].lower().replace("_", "-")  # noqa: E731
    extra = {name(r) for r in project["optional-dependencies"]["notebooks"]}
    have = extra | {name(r) for r in project["dependencies"]} | {"ipython"}   # IPython: JupyterLab's kernel
    dists = packages_distributions()
    modules = set().union(*map(_imported, NOTEBOOKS)) - set(sys.stdlib_module_names) - {"symkin"}
    needed = {m: {d.lower().replace("_", "-") for d in dists.get(m, [m])} for m in modules}
    missing = {m: d for m, d in needed.items() if not d & have and m != "torch"}
    assert not missing, f"the notebooks import {sorted(missing)}, not in the notebooks extra {sorted(extra)}"
    assert "torch" in modules and "torch" not in extra, "PyTorch stays out of `make notebooks` (a large download)"
