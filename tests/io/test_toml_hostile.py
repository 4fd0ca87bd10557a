"""Hostile robot and mechanism files: refused at once with a one-line error naming the problem, or derived right.

The first part checks each refusal in-process (mistyped and unused
variables, nested powers, out-of-range numbers, oversized entries and
files, reserved and duplicate names, TOML injection through text fields).
The second runs every file of ``tests/data/hostile/`` -- TOML written here,
URDF added by the URDF reader's tests -- plus a 50 MB and a 500-row file
generated in a temporary directory, through ``python -m symkin derive`` under
a time and an address-space limit.
"""

import ast
import itertools
import math
import os
import re
import resource
import string
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
import sympy as sp

import symkin
from symkin.io.grammar import FUNCTIONS, MAX_EXPR_CHARS, MAX_ROWS, RobotFileError, parse_expr
from symkin.io.safe_text import toml_string
from symkin.io.mechanism_file import from_toml as mechanism_from_toml
from symkin.io.mechanism_file import to_toml as mechanism_to_toml
from symkin.parallel import MechanismError, four_bar, stewart_gough
from symkin.io.robot_file import from_toml, load, to_toml
from support import DATA

pytestmark = pytest.mark.symbolic

HOSTILE = os.path.join(DATA, "hostile")
#: Each CLI run must finish within this many seconds ...
RUN_SECONDS = 20
#: ... and this much address space.
RUN_BYTES = 2 << 30
#: A refusal is reached within this many seconds, in-process.
FAST = 3.0

TWO_ROWS = 'variables = ["q_1", "q_2"]\npositive = ["l"]\n'
ROWS = '[[rows]]\ntheta = "q_1"\n[[rows]]\na = "l"\ntheta = "q_2"\n'
MECH = ('kind = "closed-loop"\nname = "four-bar"\nactuated = ["theta"]\npassive = ["phi"]\noutput = ["psi"]\n'
        'positive = ["a", "b", "c", "d"]\n')
EQ2 = "a*sin(theta) + b*sin(phi) - c*sin(psi)"


def mech(eq1, eq2=EQ2, extra=""):
    return MECH + f'equations = ["{eq1}", "{eq2}"]\n' + extra


def refused(read, text, msg, name="hostile.toml", err=RobotFileError):
    """``read(text, name)`` raises ``err`` matching ``msg`` within FAST seconds, naming the file."""
    t = time.perf_counter()
    with pytest.raises(err, match=msg) as info:
        read(text, name)
    assert time.perf_counter() - t < FAST
    assert str(info.value).startswith(name + ": ") and "\n" not in str(info.value)
    return str(info.value)


# ---------------------------------------------------------------------------
# 1. A mistyped variable is an error, not a fixed joint
# ---------------------------------------------------------------------------

TYPO = 'variables = ["q_1", "q_2", "q_3"]\npositive = ["l"]\n' + ROWS + '[[rows]]\na = "l"\ntheta = "q3"\n'


def test_mistyped_variable_names_row_and_suggests_the_variable():
    refused(from_toml, TYPO, r"^hostile.toml: row 3: theta = 'q3' is not a variable; did you mean 'q_3'\? "
                             r"\(declare it in `values`")
    refused(from_toml, TYPO.replace('theta = "q3"', 'theta = "q3 + pi/2"'),
            r"row 3: theta = 'q3 \+ pi/2': 'q3' is not a variable; did you mean 'q_3'")
    prismatic = 'variables = ["theta_1", "d_2"]\n[[rows]]\ntheta = "theta_1"\n[[rows]]\nd = "d2"\n'
    refused(from_toml, prismatic, r"row 2: d = 'd2' is not a variable; did you mean 'd_2'")


def test_unused_or_doubly_used_variable_refused():
    unused = 'variables = ["q_1", "q_2", "q_3"]\npositive = ["l"]\n' + ROWS
    refused(from_toml, unused, r"variable 'q_3' is used by no row \(each variable is the theta or d of exactly one row\)")
    twice = TWO_ROWS + ROWS.replace('theta = "q_2"', 'theta = "q_1"')
    refused(from_toml, twice, r"variable 'q_1' is used by rows 1 and 2")
    cancelled = TWO_ROWS + ROWS.replace('theta = "q_2"', 'theta = "q_2 - q_2"')
    refused(from_toml, cancelled, r"variable 'q_2' is used by no row")


def test_declared_parameters_are_not_typos():
    text = 'variables = ["theta_1", "d_3"]\n{decl}\n[[rows]]\ntheta = "theta_1"\nd = "d_2"\n[[rows]]\nd = "d_3"\n'
    refused(from_toml, text.format(decl=""), r"row 1: d = 'd_2' is not a variable; did you mean 'd_3'")
    for decl in ('positive = ["d_2"]', 'real = ["d_2"]', '[values]\nd_2 = 0.25'):
        body = text.format(decl=decl) if not decl.startswith("[") else text.format(decl="") + decl + "\n"
        ch = from_toml(body)
        assert ch.kinds == ("R", "P") and [str(q) for q in ch.coordinates] == ["theta_1", "d_3"]
    # a name that resembles no variable is still a real parameter
    ch = from_toml(TWO_ROWS + ROWS.replace('theta = "q_2"', 'theta = "q_2 + offset"'))
    assert ch.links[1].dh[4] == symkin.Coordinate("q_2") + sp.Symbol("offset", real=True)


# ---------------------------------------------------------------------------
# 2. Nested powers: the degree and expanded size of an expression are bounded
# ---------------------------------------------------------------------------

def test_power_tower_refused_at_once():
    tower = "a*cos(theta)+b*cos(phi)"
    for _ in range(8):
        tower = f"({tower})**8"
    refused(mechanism_from_toml, mech(tower + " - c*cos(psi) - d"), r"equation 1: degree 128 is more than MAX_DEGREE")
    one = "a*cos(theta)"
    for _ in range(3):
        one = f"({one})**8"
    refused(mechanism_from_toml, mech(one + " + b*cos(phi) - c*cos(psi) - d"), r"equation 1: degree \d+ is more")
    seven = "(a*cos(theta) + b*cos(phi) + c*cos(psi) + d + a*sin(theta) + b*sin(phi) + c*sin(psi))**8"
    refused(mechanism_from_toml, mech(seven + " - d"), r"equation 1: expands to about 5764801 terms, more than MAX_TERMS")
    refused(mechanism_from_toml, mech(EQ2, "(a + b + c)**8*sin(theta) - sin(phi) - sin(psi)"),
            r"equation 2: expands to about 6561 terms")


def test_degree_and_size_limits_are_where_documented():
    x, y = sp.symbols("x y")
    s = {"x": x, "y": y}
    assert parse_expr("(x + y)**8", s, functions=FUNCTIONS) == (x + y) ** 8  # degree 8, 256 terms
    assert parse_expr("(x*y)**8", s, functions=FUNCTIONS) == x ** 8 * y ** 8  # degree 16
    assert parse_expr("(2 + 3)**8*x", s, functions=FUNCTIONS) == 390625 * x  # numbers do not grow
    assert parse_expr("sin((x + y)**8)**8", s, functions=FUNCTIONS) == sp.sin((x + y) ** 8) ** 8
    for bad, msg in [("((x*y)**8)**2", "degree 32"), ("((x + y)**8)**2", "65536 terms"), ("(x*y*x)**8", "degree 24"),
                     ("(x + y + 1 + x*y + 2*x + 3*y)**4", "1296 terms"), ("x**9", "whole number up to 8")]:
        with pytest.raises(RobotFileError, match=msg):
            parse_expr(bad, s, "m.toml: equation 1", functions=FUNCTIONS)


# ---------------------------------------------------------------------------
# 3. Numbers outside a sane range, NaN and infinities
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("number", ["1e99999999", "1e9999", "1e-99999999", "1e31", "1e-31",
                                    "0.1234567890123456789012345678901", "1" * 40])
@pytest.mark.parametrize("place", ["row", "value", "equation", "mechanism value",
                                   pytest.param("twist", marks=pytest.mark.slow)])  # a Stewart-Gough file
def test_number_out_of_range_refused_at_once_naming_the_place(number, place):
    msg = r"(out of range|significant digits)"
    if place == "row":
        refused(from_toml, TWO_ROWS + ROWS.replace('a = "l"', f'a = "{number}*l"'), r"row 2: a: the number .*" + msg)
    elif place == "value":
        refused(from_toml, TWO_ROWS + f'[values]\nl = "{number}"\n' + ROWS, r"values.l: the number .*" + msg)
    elif place == "equation":
        refused(mechanism_from_toml, mech(f"{number}*a*cos(theta) + b*cos(phi) - c*cos(psi) - d"),
                r"equation 1: the number .*" + msg)
    elif place == "mechanism value":
        refused(mechanism_from_toml, mech("a*cos(theta) + b*cos(phi) - c*cos(psi) - d", extra=f'[values]\na = "{number}"\n'),
                r"values.a: the number .*" + msg)
    else:
        text = re.sub(r'(twist = \[\n    \[)"[^"]*"', rf'\1"{number}"', mechanism_to_toml(stewart_gough()), count=1)
        refused(mechanism_from_toml, text, r"twist\[0\]\[0\]: the number .*" + msg)


@pytest.mark.parametrize("literal,msg", [("nan", "nan is not a finite number"), ("inf", "inf is not a finite number"),
                                         ("-inf", "-inf is not a finite number"), ("+nan", "nan is not a finite"),
                                         ("1e300", r"1e\+300 is out of range"), ("5e-324", "out of range"),
                                         ("9" * 40, "out of range"), ("9" * 5000, "not valid TOML: Exceeds the limit")])
def test_toml_number_literals_refused(literal, msg):
    refused(from_toml, TWO_ROWS + f"[values]\nl = {literal}\n" + ROWS, msg)
    refused(from_toml, TWO_ROWS + ROWS.replace('a = "l"', f"a = {literal}"), msg)
    refused(mechanism_from_toml, mech("a*cos(theta) + b*cos(phi) - c*cos(psi) - d", extra=f"[values]\na = {literal}\n"), msg)


def test_numbers_in_range_are_exact():
    assert parse_expr("1e30") == 10 ** 30 and parse_expr("1e-30") == sp.Rational(1, 10 ** 30)
    assert parse_expr("0.4318") == sp.Rational(4318, 10000) and parse_expr("000.5e1") == 5
    assert parse_expr(1e-05) == sp.Rational(1, 100000) and parse_expr(0.1) == sp.Rational(1, 10)
    assert parse_expr("0e99999999") == 0 and parse_expr("0.0") == 0


# ---------------------------------------------------------------------------
# 4. Oversized entries and files
# ---------------------------------------------------------------------------

def test_product_of_48_sums_refused_at_once():
    letters = [ch for ch in string.ascii_letters if ch not in "ceEINOQS"]
    prod = "*".join(f"({x}+{y}+c+e)" for x, y in list(itertools.combinations(letters, 2))[:48])  # 479 characters
    assert len(prod) < MAX_EXPR_CHARS
    refused(from_toml, TWO_ROWS + ROWS.replace('a = "l"', f'a = "{prod}"'), r"row 2: a: expands to about 1024 terms")
    # four such sums (256 terms) are still a robot
    four = "*".join(f"(a_{i} + b_{i} + c_{i} + e_{i})" for i in range(4))
    assert from_toml(TWO_ROWS + ROWS.replace('a = "l"', f'a = "{four}"')).dof == 2


def _rows(n):
    return ('variables = [' + ", ".join(f'"q_{i}"' for i in range(1, n + 1)) + ']\npositive = ["l"]\n'
            + "".join(f'[[rows]]\nalpha = "pi/2"\na = "l"\ntheta = "q_{i}"\n' for i in range(1, n + 1)))


def test_row_limit():
    refused(from_toml, _rows(500), rf"500 rows, more than MAX_ROWS = {MAX_ROWS}")
    t = time.perf_counter()
    assert from_toml(_rows(MAX_ROWS)).dof == MAX_ROWS
    assert time.perf_counter() - t < 10 * FAST
    eqs = ", ".join(['"theta - phi"'] * (MAX_ROWS + 1))
    refused(mechanism_from_toml, MECH + f"equations = [{eqs}]\n", rf"{MAX_ROWS + 1} equations, more than MAX_ROWS")


# ---------------------------------------------------------------------------
# 5. Names: SymPy's constants, duplicates, the name pattern
# ---------------------------------------------------------------------------

SHADOWS = ["pi", "E", "I", "S", "N", "sin", "oo", "zoo", "nan", "sqrt", "cos", "Q", "O"]


@pytest.mark.parametrize("n", SHADOWS)
def test_names_shadowing_sympy_refused_everywhere(n):
    bad = rf"'{n}' is not a valid name"
    refused(from_toml, f'variables = ["{n}"]\n[[rows]]\ntheta = "{n}"\n', r"variables: " + bad)
    refused(from_toml, TWO_ROWS.replace('["l"]', f'["l", "{n}"]') + ROWS, r"positive: " + bad)
    refused(from_toml, TWO_ROWS + f'real = ["{n}"]\n' + ROWS, r"real: " + bad)
    refused(from_toml, TWO_ROWS + f'[values]\n{n} = 1\n' + ROWS, r"values: " + bad)
    if n != "pi":  # pi in a row is the constant, as documented
        refused(from_toml, TWO_ROWS + ROWS.replace('a = "l"', f'a = "l*{n}"'), r"row 2: a: " + bad)
        refused(mechanism_from_toml, mech(f"a*cos(theta) + b*cos(phi) - c*cos(psi) - d*{n}"), r"equation 1: " + bad)
    refused(mechanism_from_toml, mech("a*cos(theta) + b*cos(phi) - c*cos(psi) - d").replace('["phi"]', f'["{n}"]'),
            r"passive: " + bad)
    refused(mechanism_from_toml, mech("a*cos(theta) + b*cos(phi) - c*cos(psi) - d").replace('"d"]', f'"d", "{n}"]'),
            r"positive: " + bad)


def test_pi_in_a_row_is_the_constant():
    ch = from_toml(TWO_ROWS + ROWS.replace('a = "l"', 'alpha = "pi/2"\na = "l"'))
    assert ch.links[1].dh[1] == sp.pi / 2


@pytest.mark.parametrize("text,msg", [
    ('variables = ["q", "q"]\n[[rows]]\ntheta = "q"\n', r"variables: 'q' is declared twice"),
    (TWO_ROWS.replace('["l"]', '["l", "l"]') + ROWS, r"positive: 'l' is declared twice"),
    (TWO_ROWS + 'real = ["q_2"]\n' + ROWS, r"'q_2' is declared both a variable and a parameter"),
    (TWO_ROWS + 'real = ["l"]\n' + ROWS, r"'l' is declared both positive and real"),
    (TWO_ROWS + '[values]\nq_1 = 1\n' + ROWS, r"value given for 'q_1', which is a variable"),
    (TWO_ROWS + ROWS.replace('theta = "q_1"', 'theta = "q_1"\nname = "F"') + 'name = "F"\n',
     r"row 2: name 'F' is also the name of row 1"),
])
def test_duplicate_names_refused(text, msg):
    refused(from_toml, text, msg)


def test_duplicate_mechanism_names_refused():
    refused(mechanism_from_toml, mech("a*cos(theta) + b*cos(phi) - c*cos(psi) - d").replace('"d"]', '"d", "phi"]'),
            r"'phi' is declared both a variable and a parameter")
    refused(mechanism_from_toml, mech("a*cos(theta) + b*cos(phi) - c*cos(psi) - d").replace('["psi"]', '["psi", "psi"]'),
            r"output: 'psi' is declared twice")
    refused(mechanism_from_toml, mech("a*cos(theta) + b*cos(phi) - c*cos(psi) - d").replace('["psi"]', '["theta"]'),
            r"theta is declared both actuated and output", err=MechanismError)


@pytest.mark.parametrize("n", ["1q", "q-1", "_q", "q.x", "qü", "", "q" * 65, "q_dot", "theta_1_ddot", "x_d3",
                               "\\input", "q 1", "__import__"])
def test_names_outside_the_pattern_refused(n):
    refused(from_toml, f'variables = [{toml_string(n)}]\n[[rows]]\ntheta = "q"\n', r"variables: .* is not a valid name")
    refused(mechanism_from_toml, mech(EQ2).replace('["psi"]', f"[{toml_string(n)}]"), r"output: .* is not a valid name")


def test_text_fields_cannot_inject_toml():
    arm = symkin.robots.planar_2r()
    evil = 'arm"\nshell = "rm -rf /"\n[x]\r\t\x00\x7f\\u0041 \\'
    arm = symkin.SerialChain(arm.links, evil, arm.parameters)
    text = to_toml(arm)
    assert "\nshell" not in text
    back = from_toml(text)
    assert back.name == evil and back.links == arm.links
    m = four_bar()
    m = type(m)(m.equations, m.actuated, m.passive, m.output, evil, m.parameters,
                {"II": evil, "odd key": "a \\ b \"c\""}, m.twist)
    back = mechanism_from_toml(mechanism_to_toml(m))
    assert back.name == evil and back.readings == m.readings


# ---------------------------------------------------------------------------
# 6. The corpus, through the command line
# ---------------------------------------------------------------------------

DANGEROUS = ("input", "include", "write", "write18", "immediate", "openout", "openin", "read", "csname",
             "endcsname", "catcode", "def", "edef", "let", "usepackage", "newcommand", "renewcommand",
             "special", "directlua", "ShellEscape")
FORMATS = ("text", "latex", "python", "c")
WHATS = ("velocities", "jacobian", "singularities", "statics")


def _generated(directory):
    """The big files, written at test time: a 50 MB file and a 500-row file."""
    big = os.path.join(directory, "big_50mb.toml")
    with open(big, "w") as fh:
        fh.write("# expect: refused larger than the 1000000-byte limit\n" + TWO_ROWS)
        line = "# " + "x" * 1022 + "\n"
        fh.write(line * (50 * 1024))
        fh.write(ROWS)
    rows = os.path.join(directory, "rows_500.toml")
    with open(rows, "w") as fh:
        fh.write(f"# expect: refused 500 rows, more than MAX_ROWS = {MAX_ROWS}\n" + _rows(500))
    return {"big_50mb.toml": big, "rows_500.toml": rows}


def _corpus():
    return sorted(f for f in os.listdir(HOSTILE) if f.endswith((".toml", ".urdf")))


def _expectation(text):
    """``("ok" | "refused" | None, regex or None)`` from an ``expect:`` line near the top of the file."""
    m = re.search(r"^\W*expect:\s*(ok|refused)\b[ \t]*(.*?)[ \t]*(?:-->)?[ \t]*$", text[:2000], re.MULTILINE)
    return (m.group(1), m.group(2) or None) if m else (None, None)


def _limit_child():
    resource.setrlimit(resource.RLIMIT_AS, (RUN_BYTES, RUN_BYTES))


def _run(path, what, fmt, out_dir):
    args = [sys.executable, "-m", "symkin", "derive", path, "--what", what, "--format", fmt]
    if fmt == "c":
        args += ["-o", os.path.join(out_dir, f"{what}.c")]
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
    t = time.perf_counter()
    try:
        p = subprocess.run(args, capture_output=True, text=True, timeout=RUN_SECONDS, preexec_fn=_limit_child,
                           env=env, cwd=out_dir)
    except subprocess.TimeoutExpired:
        return what, fmt, None, "", f"timed out after {RUN_SECONDS} s", time.perf_counter() - t
    return what, fmt, p.returncode, p.stdout, p.stderr, time.perf_counter() - t


def _python_fk_agrees(src, path):
    """The generated Python FK, checked to be only imports and functions, agrees with the chain read in-process."""
    tree = ast.parse(src)
    assert all(isinstance(n, (ast.Import, ast.ImportFrom, ast.FunctionDef)) or
               (isinstance(n, ast.Expr) and isinstance(n.value, ast.Constant)) for n in tree.body)
    assert {a.name for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom)) for a in n.names} <= {"math"}
    ns = {}
    exec(compile(tree, "<generated>", "exec"), ns)  # noqa: S102  (our generator's output, vetted above)
    f = next(v for k, v in ns.items() if callable(v) and k.endswith("_fk"))
    chain = load(path)
    ref = symkin.lambdify([chain.coordinates], chain.transform(chain.n_frames), params=chain.parameters)
    rng = np.random.default_rng(7)
    for _ in range(5):
        q = rng.uniform(-math.pi, math.pi, chain.dof)
        assert np.allclose(np.array(f(q), dtype=float), ref(q), atol=1e-12)


def _check(name, path, text, run):
    what, fmt, rc, out, err, seconds = run
    label = f"{name} --what {what} --format {fmt}"
    expect, pattern = _expectation(text)
    assert rc is not None, f"{label}: {err}"
    assert rc in (0, 1, 2), f"{label}: exit {rc}: {err[-2000:]}"
    assert "Traceback" not in err, f"{label}: traceback on stderr:\n{err[-2000:]}"
    if rc:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("symkin: "), f"{label}: not a one-line error: {err[-2000:]!r}"
        if expect == "refused" and pattern and rc == 1:
            assert re.search(pattern, lines[0]), f"{label}: {lines[0]!r} does not match {pattern!r}"
        assert expect != "ok" or rc == 2, f"{label}: a good file was refused: {lines[0]}"
        return
    assert expect != "refused", f"{label}: a hostile file was accepted"
    assert out.strip() or fmt == "c", f"{label}: no output"
    if fmt == "latex":
        words = set(re.findall(r"\\+([A-Za-z]+)", text)) & set(DANGEROUS)
        for w in words | {"write18", "input", "immediate"}:
            hit = re.search(r"\\" + w + r"(?![A-Za-z])", out)
            assert hit is None, f"{label}: unescaped \\{w} in the LaTeX: ...{out[max(0, hit.start() - 60):hit.end() + 20]}..."
        assert out.startswith("\\documentclass")
    if fmt == "python":
        ast.parse(out)
        if what == "fk" and path.endswith(".toml"):
            _python_fk_agrees(out, path)


def _runs_of(path, out_dir):
    """fk in every format; the other --what in text when the file loads; LaTeX of every --what for good files."""
    with open(path, encoding="utf-8", errors="replace") as fh:
        text = fh.read(200_000)
    runs = [_run(path, "fk", f, out_dir) for f in FORMATS]
    if runs[0][2] != 1:  # not refused at load time (a mechanism's fk is a usage error, exit 2)
        runs += [_run(path, w, "text", out_dir) for w in WHATS]
        if re.search(r"\\[A-Za-z]", text):
            runs += [_run(path, w, "latex", out_dir) for w in WHATS]
    return text, runs


@pytest.fixture(scope="module")
def corpus_runs(tmp_path_factory):
    """Every corpus file's CLI runs, three files at a time (each run is a fresh interpreter)."""
    generated = _generated(str(tmp_path_factory.mktemp("hostile")))
    paths = {name: generated.get(name) or os.path.join(HOSTILE, name) for name in CORPUS}
    dirs = {name: str(tmp_path_factory.mktemp("out")) for name in CORPUS}
    with ThreadPoolExecutor(3) as pool:
        futures = {name: pool.submit(_runs_of, paths[name], dirs[name]) for name in CORPUS}
        return {name: (paths[name], *f.result()) for name, f in futures.items()}


CORPUS = _corpus() + ["big_50mb.toml", "rows_500.toml"]


@pytest.mark.slow  # a fresh interpreter per file and format (minutes)
@pytest.mark.parametrize("name", CORPUS)
def test_corpus_through_the_cli(name, corpus_runs):
    """Each run exits 0 with a right result, or 1/2 with one line naming the problem; in time and memory."""
    path, text, runs = corpus_runs[name]
    for run in runs:
        _check(name, path, text, run)
    if name == "latex_mech_fields.toml":
        sing = next(r for r in runs if r[:2] == ("singularities", "text"))
        assert "II: sin(phi - psi) = 0" in sing[3]
    if name == "latex_text_fields.toml":
        fk = next(r for r in runs if r[:2] == ("fk", "text"))
        assert "Joint variables: q_1, q_2" in fk[3]
