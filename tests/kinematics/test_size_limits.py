"""Every symbolic stage is bounded by size and says which stage stopped and what to do (issue 24.3).

Before: a 563-byte TOML of a general symbolic 6R ran ``--what jacobian`` past
189 s CPU inside the simplifier; a 1.1 KB URDF with six 4-decimal joints ran
``--what singularities`` past 244 s CPU and 832 MB in the determinant.
"""

import math
import os
import resource
import subprocess
import sys
import time

import pytest
import sympy as sp

from symkin import SizeLimitError
from symkin.core.determinants import MAX_DET_OPS, block_det
from symkin.core.simplification import MAX_SIMPLIFY_OPS, check_size, simplify
from support import DATA

pytestmark = pytest.mark.symbolic

SIZE = os.path.join(DATA, "size")
CPU_SECONDS = 30
PEAK_BYTES = 1 << 30


def _big(n_angles=12, depth=4):
    q = sp.symbols(f"q_1:{n_angles + 1}", real=True)
    e = sp.Integer(1)
    for _ in range(depth):
        e = sp.expand(e * sum(sp.cos(x) * sp.sin(y) for x, y in zip(q, q[1:] + q[:1])))
    return e


def test_simplify_refuses_an_expression_past_the_bound_at_once():
    e = _big()
    assert sp.count_ops(e) > MAX_SIMPLIFY_OPS
    t = time.process_time()
    with pytest.raises(SizeLimitError, match=r"^simplification: an expression of \d+ operations is past the bound "
                                             r"of 12000 .*program form"):
        simplify(e)
    assert time.process_time() - t < 5  # refused before any work
    small = sp.sin(sp.Symbol("x")) ** 2 + sp.cos(sp.Symbol("x")) ** 2
    assert simplify(small, max_ops=math.inf) == 1  # the bound can be lifted


def test_a_matrix_is_bounded_over_all_its_entries():
    x = sp.Symbol("x")
    M = sp.Matrix(6, 6, lambda i, j: sum(sp.cos((i + j + k) * x) * sp.sin(k * x) for k in range(1, 300)))
    assert max(sp.count_ops(e) for e in M) < MAX_SIMPLIFY_OPS
    with pytest.raises(SizeLimitError, match=r"a matrix of \d+ operations \(over its 36 entries\)"):
        simplify(M)
    assert check_size(M, "x", None) == 0  # no bound: nothing counted


def test_a_dense_determinant_is_refused_before_expansion():
    x = sp.symbols("x_1:5", real=True)
    M = sp.Matrix(4, 4, lambda i, j: sum(sp.cos(k * x[i]) * sp.sin(k * x[j]) for k in range(1, 40)))
    assert sum(sp.count_ops(e) for e in M) > MAX_DET_OPS
    t = time.process_time()
    with pytest.raises(SizeLimitError, match=r"^determinant of a dense 4x4 block: a matrix of"):
        block_det(M)
    assert time.process_time() - t < 5
    assert block_det(sp.Matrix([[x[0], 0], [x[1], x[2]]])) == x[0] * x[2]  # small ones as before


def _run(name, what, form="auto"):
    """``symkin derive`` in a fresh interpreter: (returncode, stderr, CPU seconds, peak bytes)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    cap = lambda: resource.setrlimit(resource.RLIMIT_CPU, (4 * CPU_SECONDS, 4 * CPU_SECONDS))  # noqa: E731
    p = subprocess.run([sys.executable, "-m", "symkin", "derive", os.path.join(SIZE, name), "--what", what,
                        "--form", form], capture_output=True, text=True, timeout=20 * CPU_SECONDS, preexec_fn=cap,
                       env=dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1"))
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return p, cpu, after.ru_maxrss * 1024  # the largest child so far: an upper bound for this one


@pytest.mark.slow  # a fresh interpreter per run, up to ~15 s CPU each
@pytest.mark.parametrize("name", ["general_6r.toml", "decimal_6r.urdf"])
@pytest.mark.parametrize("what, form", [("jacobian", "auto"), ("singularities", "auto"), ("fk", "auto"),
                                        ("statics", "auto")])
def test_small_files_are_answered_in_bounded_time_and_memory(name, what, form):
    p, cpu, peak = _run(name, what, form)
    print(f"{name} --what {what} --form {form}: rc {p.returncode}, {cpu:.1f} s CPU, peak <= {peak / 2**20:.0f} MB")
    assert p.returncode in (0, 1), p.stderr[-2000:]
    assert cpu <= CPU_SECONDS, f"{cpu:.1f} s CPU"  # before: past 189 s (jacobian) and 244 s (singularities)
    assert peak <= PEAK_BYTES
    if p.returncode == 1:  # a refusal: one line naming the stage and what to do
        lines = p.stderr.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in p.stderr, p.stderr[-2000:]
        assert ("the closed-form" in lines[0] and "program form" in lines[0]), lines[0]
    elif what == "singularities":  # the document says why it stopped, and the numeric search instead
        assert "not derived in closed form" in p.stdout and "determinant" in p.stdout and "numerically" in p.stdout
    elif form == "auto":  # a general symbolic 6R's Jacobian derives, as a program
        assert "program" in p.stdout.lower() or "Program" in p.stdout, p.stdout[:500]


def test_a_document_refuses_an_expression_nobody_reads():
    from symkin import Derivation
    from symkin.report.document import MAX_DOCUMENT_OPS
    x = sp.Symbol("x")
    huge = sp.Matrix(4, 4, lambda i, j: sp.Add(*[sp.cos(k * x + i) * sp.sin(x + j) ** 2 for k in range(1, MAX_DOCUMENT_OPS // 64)]))
    doc = Derivation("big")
    with pytest.raises(SizeLimitError, match=r"^document: a matrix of \d+ operations \(over its 16 entries\) is past the bound of 120000 .*program form"):
        doc.equation("y", huge)  # refused before any layout
    doc.equation("y", sp.cos(x))  # an ordinary one still goes in
    assert doc.equations
