"""pdflatex for the tests: compiled without shell escape, halting on the first error."""

import os
import re
import shutil
import subprocess

import pytest

PDFLATEX = shutil.which("pdflatex")


def require_pdflatex():
    if PDFLATEX is None:
        if os.environ.get("CI"):
            pytest.fail("pdflatex is missing in CI: .ci/run must install TeX Live")
        pytest.skip("pdflatex not installed on this machine (CI installs it)")


def compile_tex(tex_path):
    """pdflatex without shell escape; returns the log text (asserting success)."""
    require_pdflatex()
    d, base = os.path.split(tex_path)
    p = subprocess.run([PDFLATEX, "-no-shell-escape", "-interaction=nonstopmode", "-halt-on-error", base],
                       cwd=d, capture_output=True, timeout=120)
    log = p.stdout.decode("latin-1")
    assert p.returncode == 0, log[-3000:]
    with open(tex_path[:-4] + ".pdf", "rb") as fh:
        assert fh.read(5) == b"%PDF-"
    return log


def pages(log: str) -> int:
    """The page count pdflatex's log reports."""
    m = re.search(r"Output written on .*?\((\d+) pages?", log.replace("\n", ""))
    assert m, log[-2000:]
    return int(m.group(1))
