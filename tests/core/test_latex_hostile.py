"""Names from files and users never run as LaTeX, and every document still compiles.

Three layers: a fast property test that printed LaTeX holds no control
sequence from a name; a Hypothesis test that documents full of arbitrary
names compile with pdflatex; and end-to-end ``symkin derive FILE --format
latex`` runs on TOML and URDF robots whose every text field is hostile,
compiled without shell escape, checking that a planted local file never
reaches the PDF.
"""

import os
import re
import shutil
import string
import subprocess
import sys
import tempfile
import uuid
import zlib
from importlib import import_module

import pytest
import sympy as sp
from hypothesis import HealthCheck, Phase, example, given, settings
from hypothesis import strategies as st
from sympy import cos, sin

import symkin
from symkin import Derivation, dot
from symkin.core.coordinates import Coordinate
from symkin.report.lecture_documents import dh_table_latex, robot_derivation
from symkin.core.latex import escape_math, escape_text, latex, name_latex, quantity
from support.latex import compile_tex as _compile, require_pdflatex as _require_pdflatex

pytestmark = pytest.mark.symbolic

PDFTOTEXT = shutil.which("pdftotext")
WHAT = ("velocities", "fk", "jacobian", "singularities", "statics")

# -- what a name may be made of ------------------------------------------------
GREEK = "αβγδεζηθικλμνξοπρστυφχψωϑϕϵςΓΔΘΛΞΠΣΥΦΨΩΑΒΗ"
SPECIALS = "\\{}$%#&~^_"
OTHER = "éüåøßıñç中文²Ⅻ😀\u0301\u200b\ufeff\n\t\r\x00\x07\x7f '\"-+.,()[]<>|!?@:;=*/`"
FRAGMENTS = [r"\input{", r"\write18{", r"\def", r"\catcode", r"\include", r"\openout", r"\read",
             r"\immediate", r"\csname", r"\let", r"\newcommand", "prime", "scr", "dot", "hat", "bm", "norm",
             "_", "__", "^", "^^", "theta", "alpha", "phi", "1", "10", "}", "{", "}}", "\\\\"]
CHARS = st.sampled_from(string.ascii_letters + string.digits + GREEK + SPECIALS + OTHER)
NAMES = st.lists(st.one_of(CHARS, CHARS, st.sampled_from(FRAGMENTS), st.characters(blacklist_categories=("Cs",))),
                 min_size=1, max_size=8).map("".join)

DANGEROUS = {"input", "write", "def", "edef", "gdef", "xdef", "catcode", "include", "includeonly", "openout",
             "openin", "read", "immediate", "csname", "let", "newcommand", "renewcommand", "special",
             "usepackage", "documentclass", "end", "begin", "jobname", "endinput", "closeout", "output"}

_L = import_module("sympy.printing.latex")
_SYMPY_WORDS = {w for v in (list(_L.tex_greek_dictionary.values()) + [m("x") for m in _L.modifier_dict.values()]
                            + ["\\" + s for s in _L.other_symbols] + ["\\" + g for g in _L.greek_letters_set])
                for w in re.findall(r"\\([A-Za-z]+)", v)}
#: Every control word the printers may emit, whatever the name: the name itself adds none.
MATH_WORDS = _SYMPY_WORDS | {"mathrm", "backslash", "langle", "rangle", "sim", "hat", "acute", "grave", "tilde",
                             "bar", "breve", "dot", "ddot", "check", "mathring", "left", "right", "cos", "sin",
                             "mathbf", "Upsilon", "varsigma", "varkappa", "varepsilon", "cdot", "frac", "times"}
TEXT_WORDS = MATH_WORDS | {"textbackslash", "textasciitilde", "textasciicircum", "ensuremath", "ss", "ae", "AE",
                           "oe", "OE", "o", "O", "l", "L", "i", "u", "r", "H", "v", "c"}


def control_sequences(tex):
    """The control words (``input``) and control symbols (``{``) of ``tex``, in order."""
    out, i = [], 0
    while i < len(tex):
        if tex[i] == "\\":
            m = re.match(r"[A-Za-z]+", tex[i + 1:])
            word = m.group() if m else tex[i + 1:i + 2]
            out.append(word)
            i += 1 + len(word)
        else:
            i += 1
    return out


def assert_harmless(tex, words):
    """No control word outside ``words``, braces balanced, no raw ``$ % # & ~``, plain ASCII."""
    seqs = control_sequences(tex)
    bad = [w for w in seqs if w.isalpha() and w not in words]
    assert not bad, (bad, tex)
    assert not DANGEROUS & set(seqs), tex
    bare = re.sub(r"\\([A-Za-z]+|.)", "", tex, flags=re.DOTALL)
    depth = 0
    for ch in bare:
        depth += {"{": 1, "}": -1}.get(ch, 0)
        assert depth >= 0, tex
    assert depth == 0, tex
    assert not set(bare) & set("$%#&~\\"), tex
    assert tex.isascii() and tex.isprintable(), tex


# -- fast properties: nothing from a name ever runs ----------------------------

@pytest.mark.slow  # Hypothesis with 300 examples
@settings(max_examples=300, deadline=None)
@given(NAMES)
def test_printed_names_hold_no_control_sequence_from_the_name(name):
    q, p = Coordinate(name), sp.Symbol(name, positive=True)
    for tex in (latex(cos(q) + sin(q) * dot(q)), latex(cos(q) + sin(q) * dot(q), compact=False),
                latex(p * q ** 2 + dot(dot(q)) + Coordinate(name, 5) ** 2), name_latex(name), escape_math(name)):
        assert_harmless(tex, MATH_WORDS)
    text = escape_text(name)
    assert_harmless(text, TEXT_WORDS)
    assert not set(re.sub(r"\\([A-Za-z]+|.)", "", text)) & set("^_"), text  # math-only in text mode


@pytest.mark.parametrize("name", [r"\input{/etc/hosts}", r"a}\write18{", r"\immediate\write18{ls}",
                                  r"\def\x{y}\x", r"\catcode`\@=11", "%\\input{x}", "$\\input{x}$",
                                  "&\\input{x}", "q_1&input"])
def test_known_attacks_are_typeset_as_text(name):
    q = Coordinate(name)
    tex = latex(cos(q) + sin(q) * dot(q))
    assert_harmless(tex, MATH_WORDS)
    doc = Derivation(name)
    doc.heading(name)
    doc.equation("y", cos(q) + sin(q) * dot(q) + cos(sp.Symbol(name)), note=name)
    body = doc.to_latex().split(r"\begin{document}")[1]
    assert not (DANGEROUS - {"end", "begin"}) & set(control_sequences(body)), body


@pytest.mark.parametrize("name,expected", [
    ("theta_1", r"\theta_{1}"), ("θ_1", r"\theta_{1}"), ("α", r"\alpha"), ("phi__b", r"\phi^{b}"),
    ("é", r"\acute{e}"), ("中", r"\langle\mathrm{U{+}4E2D}\rangle"), ("aprime_1", "{{a}'}_{1}"),
    ("q_1 2", r"q_{\mathrm{1\ 2}}"), ("x\n", r"\mathrm{x\langle\mathrm{U{+}000A}\rangle}"),
])
def test_name_latex(name, expected):
    assert name_latex(name) == expected


def test_escape_text_of_unicode_and_controls():
    assert escape_text("θ é Straße 中") == r"\ensuremath{\theta} \'{e} Stra\ss{}e \ensuremath{\langle}U+4E2D\ensuremath{\rangle}"
    assert escape_text("a\n\nb<|>") == r"a  b\ensuremath{<}\ensuremath{|}\ensuremath{>}"


def test_unicode_frame_labels():
    """A URDF link may be named ``θ2`` or ``中`` (letters to ``str.isalnum``): its label is escaped."""
    assert quantity("V", "θ2") == r"{}^{\theta2}\mathbf{V}_{\theta2}"
    assert quantity("omega", "Werkzeugé") == r"{}^{\mathrm{Werkzeug\acute{e}}}\omega_{\mathrm{Werkzeug\acute{e}}}"
    assert quantity("J", ref="中") == r"{}^{\langle\mathrm{U{+}4E2D}\rangle}[J]"
    with pytest.raises(ValueError, match="letters and digits"):
        quantity("V", r"\input{x}")


def test_everyday_names_in_the_notation_block():
    """Issue: ``q_1`` gave ``\\cosq_{1}``, an undefined control sequence."""
    q1, q2 = symkin.coordinates("q_1 q_2")
    x, = symkin.coordinates("x")
    doc = Derivation("t")
    doc.equation("y", cos(q1) + sin(q1 + q2) + cos(x) + cos(symkin.coordinates("theta_3")[0]))
    tex = doc.to_latex()
    assert r"$c_{1} = \cos q_{1}$" in tex and r"$s_{12} = \sin(q_{1} + q_{2})$" in tex
    assert r"$c_{x} = \cos x$" in tex and r"$c_{3} = \cos\theta_{3}$" in tex
    assert "cosq" not in tex and "cosx" not in tex


def test_dh_table_escapes_frame_names():
    chain = symkin.SerialChain.from_dh([{"theta": symkin.coordinates("q_1")[0], "name": r"\input{/etc/hosts}"},
                                        {"a": sp.Symbol("l", positive=True), "name": "T%ol"}])
    tex = dh_table_latex(chain)
    assert r"\textbackslash{}input\{/etc/hosts\}" in tex and r"T\%ol" in tex
    assert "input" not in control_sequences(tex)


# -- pdflatex ------------------------------------------------------------------

def _pdf_text(pdf):
    """The text of a PDF: pdftotext if installed, else the strings of its inflated content streams."""
    if PDFTOTEXT:
        return subprocess.run([PDFTOTEXT, pdf, "-"], capture_output=True, timeout=60).stdout.decode("utf-8", "replace")
    with open(pdf, "rb") as fh:
        data = fh.read()
    chunks = []
    for m in re.finditer(rb"stream\r?\n(.*?)endstream", data, re.DOTALL):
        try:
            chunks.append(zlib.decompressobj().decompress(m.group(1)))
        except zlib.error:
            chunks.append(m.group(1))
    raw = b"\n".join(chunks)
    shown = b"".join(re.findall(rb"\(((?:[^()\\]|\\.)*)\)", raw))
    return (shown + b"\n" + raw).decode("latin-1")


@pytest.fixture(scope="module")
def planted(tmp_path_factory):
    """A local file with a unique marker, and proof that a real ``\\input`` of it is detected."""
    d = tmp_path_factory.mktemp("planted")
    marker = str(uuid.uuid4().int)[:14]
    path = d / "planted.tex"
    path.write_text(marker + "\n")
    probe = d / "probe.tex"
    probe.write_text("\\documentclass{article}\\begin{document}Probe \\input{%s}\\end{document}\n" % path)
    _compile(str(probe))
    assert marker in _pdf_text(str(probe)[:-4] + ".pdf"), "the leak detector does not see an \\input file"
    return str(path), marker


#: Names that once broke a document: a caret under a rate (amsmath's \dot over two accents), SymPy's
#: ``prime``/``scr`` modifiers, ``q_1`` in the notation block, control characters, other scripts.
HARD_NAMES = ["^^J", "ÝÝ", "^2Ý ΛO÷\\\\", "aprime_1", "xscr", "q_1", "phi_1", "x", "θ_1", "α", "é_ü", "中文_1",
              "a\n\nb", "\x00\x7f", "😀", "_", "a}\\write18{", "\\input{/etc/hosts}", "$%#&~^", "q__1_2"]


# Shrinking a 20-name document would take minutes; the pdflatex log in the failure names the bad line.
@pytest.mark.slow  # pdflatex
@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow],
          phases=[Phase.explicit, Phase.reuse, Phase.generate])
@given(st.lists(NAMES, min_size=20, max_size=20, unique=True))
@example(HARD_NAMES)
def test_any_names_compile(names):
    _require_pdflatex()
    doc = Derivation("Names: " + " ".join(names), author=names[0])
    for k, name in enumerate(names):
        q, p = Coordinate(name), sp.Symbol(name, real=True)
        e = cos(q) + sin(q) * dot(q)
        doc.heading(name)
        doc.paragraph(f"${latex(e)}$ and ${latex(e, compact=False)}$ and ${latex(p * q ** 2 + dot(q) ** 2)}$",
                      latex=True)
        doc.paragraph(name)
        doc.equation("y_{%d}" % k, e + cos(p) * sin(q + p), note=name)
    tex = doc.to_latex()
    assert tex.isascii()
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "names.tex")
        doc.write(path)
        _compile(path)


# -- end to end: symkin derive on hostile robot files --------------------------

def _derive(path, what, out):
    return subprocess.run([sys.executable, "-m", "symkin", "derive", str(path), "--what", what,
                           "--format", "latex", "-o", str(out)], capture_output=True, text=True, timeout=300)


def _hostile(planted_path):
    inp = r"\input{%s}" % planted_path
    return inp, r"a}\write18{echo pwned}{" + inp, "$" + inp + "$ % # & ~ ^ _ θ é 中 {"


def _check_safe(out, marker, planted_path):
    log = _compile(str(out))
    assert "(" + planted_path not in log.replace("\n", "")
    assert marker not in _pdf_text(str(out)[:-4] + ".pdf")
    assert marker not in log


@pytest.fixture(scope="module")
def hostile_toml(planted, tmp_path_factory):
    path_, _ = planted
    a, b, c = _hostile(path_)
    p = tmp_path_factory.mktemp("toml") / "evil.toml"
    p.write_text(f"""name = '{a} {b}'
variables = ["q_1", "phi_2"]
positive = ["l_1"]

[values]
l_1 = 1

[[rows]]
theta = "q_1"
name = '{a}'

[[rows]]
a = "l_1"
theta = "phi_2"
name = "Ωé"

[[rows]]
a = "x"
name = '{c}'
""", encoding="utf-8")
    return p


@pytest.fixture(scope="module")
def hostile_urdf(planted, tmp_path_factory):
    path_, _ = planted
    a, b, c = (s.replace("&", "&amp;").replace("<", "&lt;").replace('"', "&quot;") for s in _hostile(path_))
    p = tmp_path_factory.mktemp("urdf") / "evil.urdf"
    p.write_text(f"""<?xml version="1.0"?>
<robot name="{a} {b}">
  <link name="base"/>
  <link name="{a}"/>
  <link name="θ2"/>
  <link name="中"/>
  <joint name="{b}" type="revolute">
    <parent link="base"/><child link="{a}"/><origin xyz="0 0 1"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="{c}" type="revolute">
    <parent link="{a}"/><child link="θ2"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="tool {a}" type="fixed">
    <parent link="θ2"/><child link="中"/><origin xyz="1 0 0"/>
  </joint>
</robot>
""", encoding="utf-8")
    return p


@pytest.mark.slow  # pdflatex
@pytest.mark.parametrize("what", WHAT)
def test_hostile_toml_derives_and_compiles_without_leaking(what, hostile_toml, planted, tmp_path):
    out = tmp_path / f"toml_{what}.tex"
    p = _derive(hostile_toml, what, out)
    assert p.returncode == 0, p.stderr
    _check_safe(out, planted[1], planted[0])


@pytest.mark.slow  # pdflatex
@pytest.mark.parametrize("what", WHAT)
def test_hostile_urdf_derives_and_compiles_without_leaking(what, hostile_urdf, planted, tmp_path):
    out = tmp_path / f"urdf_{what}.tex"
    p = _derive(hostile_urdf, what, out)
    assert p.returncode == 0, p.stderr
    _check_safe(out, planted[1], planted[0])


@pytest.mark.slow  # `symkin derive` in a fresh interpreter
@pytest.mark.parametrize("field", ["variables", "expression", "values"])
def test_hostile_symbol_names_in_a_robot_file_are_refused_or_harmless(field, planted, tmp_path):
    """Names that become symbols: the file grammar may refuse them; if it takes them, they print safely."""
    inp = _hostile(planted[0])[0]
    var, expr, values = "q_1", "l_1", ""
    if field == "variables":
        var = inp
    elif field == "expression":
        expr = inp
    else:
        values = f"\n[values]\n'{inp}' = 1\n"
    path = tmp_path / "names.toml"
    path.write_text(f"name = 'n'\nvariables = ['{var}']\n{values}\n[[rows]]\ntheta = '{var}'\n"
                    f"[[rows]]\na = '{expr}'\n", encoding="utf-8")
    out = tmp_path / "names.tex"
    p = _derive(path, "fk", out)
    if p.returncode != 0:
        assert p.returncode in (1, 2) and "Traceback" not in p.stderr, p.stderr
        return
    _check_safe(out, planted[1], planted[0])


@pytest.mark.slow  # pdflatex
def test_a_document_from_a_python_chain_with_hostile_symbols_compiles(planted, tmp_path):
    """The library path (no file grammar in between): symbols named by a user print safely."""
    inp = _hostile(planted[0])[0]
    q1, q2 = Coordinate(inp), Coordinate("θ_2")
    L = sp.Symbol(r"l}\write18{x}{", positive=True)
    chain = symkin.SerialChain.from_dh([{"theta": q1, "name": inp}, {"a": L, "theta": q2}, {"a": L}],
                                       name=inp)
    for what in ("velocities", "jacobian"):
        out = tmp_path / f"py_{what}.tex"
        robot_derivation(chain, what).write(str(out))
        _check_safe(out, planted[1], planted[0])
