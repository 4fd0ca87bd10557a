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
"""

import json
import os
import sys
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


@pytest.fixture(scope="module")
def kernel_spec_dir(tmp_path_factory):
    """A kernel spec ``python3`` that runs this interpreter, with the repo on PYTHONPATH."""
    kernels = tmp_path_factory.mktemp("kernels")
    spec = kernels / "python3"
    spec.mkdir()
    pythonpath = os.pathsep.join(p for p in (str(ROOT), os.environ.get("PYTHONPATH")) if p)
    (spec / "kernel.json").write_text(json.dumps({
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": f"Python 3 ({sys.executable})",
        "language": "python",
        "env": {"PYTHONPATH": pythonpath},
    }))
    return kernels


def test_notebooks_exist():
    assert NOTEBOOKS, f"no notebooks found in {NOTEBOOK_DIR}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_is_committed_without_outputs(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    dirty = [i for i, c in enumerate(nb["cells"])
             if c["cell_type"] == "code" and (c.get("outputs") or c.get("execution_count") is not None)]
    assert not dirty, (f"{path.name}: code cells {dirty} have outputs; clear them with "
                       f"`jupyter nbconvert --clear-output --inplace {path.relative_to(ROOT)}`")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_runs(path, kernel_spec_dir):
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
