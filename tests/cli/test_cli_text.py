"""The command's text in a terminal: ``symkin robots`` without reStructuredText, ``symkin derive`` wrapped.

``symkin derive --format text`` wraps its lines to ``--columns N``, else
``$COLUMNS``, else the terminal's width, else 80 (not a terminal, or a file
written with ``-o``); ``--columns 0`` keeps every line whole. Wrapping adds
and removes only whitespace, and breaks an expression at its outermost
``, `` and ``+``/``-`` first (:func:`symkin.output.wrap_text`).
"""

import os
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp

from symkin.cli import main
from symkin.output import MIN_COLUMNS, rst_to_text, text_columns, wrap_text

pytestmark = pytest.mark.symbolic


def _cli(capsys, *args):
    """``symkin ARGS`` in this process: (exit code, stdout, stderr)."""
    rc = main(list(args))
    out, err = capsys.readouterr()
    return rc, out, err


def _content(text: str) -> str:
    """The text without its whitespace and without heading underlines (cut to the width)."""
    lines = [l for l in text.splitlines() if not (l.strip() and set(l.strip()) <= set("-="))]
    return "".join("".join(lines).split())


# ---------------------------------------------------------------------------
# symkin robots: plain text
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("rst,text", [
    ("two RR legs (``ClosedLoop.from_legs``), at the base", "two RR legs (ClosedLoop.from_legs), at the base"),
    (":func:`symkin.load` and :py:meth:`~symkin.SerialChain.jacobian`", "symkin.load and jacobian"),
    (":class:`the chain <symkin.SerialChain>`, :func:`!f`", "the chain, f"),
    ("the angle `theta` in `the lecture <https://example.org/x>`_.", "the angle theta in the lecture."),
    ("a*b, *emphasis*, 2*pi and theta_1_dot", "a*b, *emphasis*, 2*pi and theta_1_dot"),   # no markup: unchanged
])
def test_rst_markup_becomes_plain_text(rst, text):
    assert rst_to_text(rst) == text


def test_robots_prints_plain_text(capsys, monkeypatch):
    """Can fail: the five-bar's ````ClosedLoop.from_legs```` printed as written in its docstring."""
    monkeypatch.setenv("COLUMNS", "80")
    rc, out, err = _cli(capsys, "robots")
    assert rc == 0, err
    assert "`" not in out and ":func:" not in out and ":class:" not in out, out
    five_bar = out[out.index("five-bar"):].split("\nfour-bar")[0]
    assert "(ClosedLoop.from_legs)" in " ".join(five_bar.split())
    assert max(map(len, out.splitlines())) <= 80, out


def test_robots_descriptions_wrap_under_their_column(capsys, monkeypatch):
    monkeypatch.setenv("COLUMNS", "200")
    wide = _cli(capsys, "robots")[1]
    monkeypatch.setenv("COLUMNS", "80")
    narrow = _cli(capsys, "robots")[1]
    assert len(narrow.splitlines()) > len(wide.splitlines())        # snake20's line is 109 characters
    assert max(map(len, narrow.splitlines())) <= 80 < max(map(len, wide.splitlines()))
    column = wide.splitlines()[0].index("Cylindrical")
    continued = [l for l in narrow.splitlines() if l.startswith(" ")]
    assert continued and all(len(l) - len(l.lstrip()) == column for l in continued)
    # the same words, the same names in the first column
    assert narrow.split() == wide.split()


# ---------------------------------------------------------------------------
# symkin derive: wrapped to the width
# ---------------------------------------------------------------------------

DERIVE = {"puma560-jacobian": ("puma560", "--what", "jacobian"),
          "ur5-singularities": ("ur5", "--what", "singularities")}


@pytest.fixture(scope="module")
def whole():
    """Each command's text with --columns 0 (no wrapping): lines past 200 characters."""
    import contextlib
    import io

    texts = {}
    for key, args in DERIVE.items():
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            assert main(["derive", *args, "--columns", "0"]) == 0
        texts[key] = buf.getvalue()
    return texts


@pytest.mark.slow   # two closed-form derivations per width
@pytest.mark.parametrize("width", [80, 100])
@pytest.mark.parametrize("key", list(DERIVE))
def test_derive_text_fits_the_width_with_its_content_unchanged(key, width, whole, capsys):
    """No line past ``--columns``; joined back, the same text; expressions broken at ``, `` and ``+``/``-``.

    Can fail: the unwrapped text (the PUMA's ⁰J on one line of 1,486
    characters), a break that drops or adds a character, or a break inside
    a product or a name.
    """
    assert max(map(len, whole[key].splitlines())) > 120          # what there is to wrap
    rc, out, err = _cli(capsys, "derive", *DERIVE[key], "--columns", str(width))
    assert rc == 0, err
    lines = out.splitlines()
    assert max(map(len, lines)) <= width, max(lines, key=len)
    assert _content(out) == _content(whole[key])
    for original, pieces in _groups(lines, whole[key]):
        assert len(pieces) == 1 or len(original) > width                # a line that fits is kept whole
        if " = " not in original:
            continue
        for prev, nxt in zip(pieces, pieces[1:]):                       # an equation broken between terms
            assert prev.endswith(",") or nxt.lstrip().startswith(("+ ", "- ", "(eq.")), (prev, nxt)
            assert nxt.startswith(" ")                                   # continuations are indented


def _groups(lines, whole):
    """``(original line, the wrapped lines it became)`` for each line of the unwrapped text."""
    out, i = [], 0
    for original in whole.splitlines():
        target, got, pieces = _content(original), "", []
        while got != target or not pieces:
            pieces.append(lines[i])
            got += _content(lines[i])
            i += 1
            assert len(got) <= len(target) or not target, (original, pieces)
        out.append((original, pieces))
    assert i == len(lines)
    return out


@pytest.mark.slow   # a closed-form derivation in a fresh interpreter
def test_derive_wraps_to_80_when_not_a_terminal_and_to_COLUMNS():
    """Piped and no ``$COLUMNS``: 80 columns; ``$COLUMNS=100``: 100; ``-o FILE``: 80 whatever the terminal."""
    env = {k: v for k, v in os.environ.items() if k != "COLUMNS"}
    cmd = [sys.executable, "-m", "symkin", "derive", "planar-3r"]
    piped = subprocess.run(cmd, capture_output=True, text=True, timeout=300, env=env)
    assert piped.returncode == 0, piped.stderr
    wide = subprocess.run(cmd, capture_output=True, text=True, timeout=300, env={**env, "COLUMNS": "100"})
    whole = subprocess.run(cmd + ["--columns", "0"], capture_output=True, text=True, timeout=300, env=env)
    lengths = [max(map(len, p.stdout.splitlines())) for p in (piped, wide, whole)]
    assert lengths[0] <= 80 < lengths[1] <= 100 < lengths[2], lengths
    assert _content(piped.stdout) == _content(wide.stdout) == _content(whole.stdout)


def test_derive_to_a_file_wraps_to_columns(tmp_path, capsys, monkeypatch):
    monkeypatch.delenv("COLUMNS", raising=False)
    out = tmp_path / "v.txt"
    assert _cli(capsys, "derive", "planar-2r", "-o", str(out))[0] == 0
    assert max(map(len, out.read_text().splitlines())) <= 80
    assert _cli(capsys, "derive", "planar-2r", "--columns", "60", "-o", str(out))[0] == 0
    assert 50 < max(map(len, out.read_text().splitlines())) <= 60


@pytest.mark.parametrize("args,words", [
    (("--columns", "10"), f"at least {MIN_COLUMNS} columns"),
    (("--columns", "-1"), f"at least {MIN_COLUMNS} columns"),
    (("--columns", "100", "--format", "latex"), "for --format text, not --format latex"),
    (("--columns", "100", "--format", "python"), "for --format text, not --format python"),
    (("--columns", "wide"), "invalid int value"),
])
def test_bad_columns_are_one_line_usage_errors(args, words, capsys):
    rc, out, err = _cli(capsys, "derive", "planar-2r", *args)
    assert rc == 2 and not out
    assert err.count("\n") == 1 and err.startswith("symkin: usage error: ") and words in err, err


def test_text_columns_order(monkeypatch):
    monkeypatch.setenv("COLUMNS", "123")
    assert text_columns(90) == 90 and text_columns() == 123 and text_columns(terminal=False) == 123
    monkeypatch.delenv("COLUMNS")
    assert text_columns(terminal=False) == 80
    with pytest.raises(ValueError, match="0 .no wrapping. or a positive number"):
        text_columns(-5)


# ---------------------------------------------------------------------------
# wrap_text: identities on random expressions (seeded)
# ---------------------------------------------------------------------------

def _random_expression(rng, symbols, depth=0):
    """A random sum of products of sines, cosines, symbols and sums in brackets: sympy's text of a result."""
    terms = []
    for _ in range(int(rng.integers(1, 5))):
        factors = [sp.Integer(int(rng.choice([-3, -1, 1, 2])))]
        for _ in range(int(rng.integers(1, 4))):
            s = symbols[int(rng.integers(len(symbols)))]
            kind = rng.integers(4 if depth < 2 else 3)
            factors.append(s if kind == 0 else sp.sin(s + symbols[0]) if kind == 1 else sp.cos(s)
                           if kind == 2 else _random_expression(rng, symbols, depth + 1) + 1)
        terms.append(sp.Mul(*factors))
    return sp.Add(*terms)


@pytest.mark.numeric
def test_wrap_text_keeps_the_text_and_the_width_on_random_results():
    """Random vectors and matrices of trigonometric sums, wrapped at random widths: within the width, same text.

    Can fail: a character lost or doubled at a break, a line past the width
    (a long product with no space, an indentation past the middle).
    """
    rng = np.random.default_rng(20251221)
    symbols = sp.symbols("theta_1:7") + sp.symbols("a_2 a_3 d_4 l_1")
    for trial in range(60):
        shape = [(1, 1), (3, 1), (2, 3), (6, 6)][trial % 4]
        M = sp.Matrix(*shape, lambda i, j: _random_expression(rng, symbols))
        rhs = sp.sstr(M.tolist() if shape[1] > 1 else list(M))
        line = f"^{trial} [J] = {rhs}   (eq. {trial})"
        width = int(rng.integers(MIN_COLUMNS, 140))
        wrapped = wrap_text("Title\n=====\n" + line, width)
        assert max(map(len, wrapped.splitlines())) <= width, (width, wrapped)
        assert "".join(wrapped.split()) == "".join(("Title\n=====\n" + line).split())
        assert wrapped.splitlines()[:3] == ["Title", "=====", wrapped.splitlines()[2]]
        assert wrapped.splitlines()[2].startswith(f"^{trial} [J] = ")   # the left-hand side is never broken


@pytest.mark.parametrize("width", [0, None])
def test_wrap_text_zero_width_keeps_every_line(width):
    text = "x = " + " + ".join(f"a_{i}" for i in range(100))
    assert wrap_text(text, width) == text


def test_wrap_text_refuses_a_width_below_the_minimum():
    with pytest.raises(ValueError, match=f"at least {MIN_COLUMNS}"):
        wrap_text("x = 1", MIN_COLUMNS - 1)


def test_wrap_text_breaks_a_sum_at_its_top_level_first():
    """``a*(b + c) + d*(e + f)``: broken between the outer terms, not inside a bracket, when that fits."""
    line = "det[J] = " + " + ".join(f"k_{i}*(x_{i} + y_{i} + z_{i})" for i in range(6))
    lines = wrap_text(line, 60).splitlines()
    assert all(l.lstrip().startswith("+ k_") for l in lines[1:]), lines
    assert {len(l) - len(l.lstrip()) for l in lines[1:]} == {len("det[J] = ")}   # under the first term
    assert all(l.count("(") == l.count(")") for l in lines)
