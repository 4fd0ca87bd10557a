r"""Jupyter Markdown is inert whatever the names say (issue 24, point 4).

A trusted JupyterLab output renders ``_repr_markdown_`` as HTML (raw HTML
included) and then runs MathJax over the page. Robots, rows, joint
variables, parameters, mechanisms and titles here carry HTML, Markdown and
MathJax payloads; every derivation of them is rendered twice with
markdown-it-py (a maintained CommonMark implementation, ``html=True``):

* as plain CommonMark, math not protected (the worst case for the math);
* as JupyterLab renders it: math taken out first (a port of JupyterLab's
  ``removeMath``), the rest rendered, the math put back, then MathJax's
  search for math over the page's text (a port of MathJax 3's ``FindTeX``,
  JupyterLab's delimiters, ``processEscapes``).

The HTML is parsed with :class:`html.parser.HTMLParser`: no element or
attribute beyond those the same documents have for ordinary names, no
``javascript:``, no event handler; MathJax finds exactly symkin's own math,
none of it with ``\href``, ``\url``, ``\html…`` and the like.
"""

from __future__ import annotations

import dataclasses
import json
import re
from html.parser import HTMLParser

import pytest
import sympy as sp
from markdown_it import MarkdownIt

from symkin import Coordinate, SerialChain
from symkin.io.robot_file import from_toml
from symkin.output import printable
from symkin.parallel import four_bar
from symkin.report.document import Derivation, Tex
from symkin.report.lecture_documents import WHAT, euler_derivation, robot_derivation
from symkin.report.loop_documents import WHAT as LOOP_WHAT, derivation as loop_derivation
from symkin.report.markdown import escape_markdown, inline_math, markdown_math

pytestmark = pytest.mark.symbolic

PAYLOADS = {
    "img": "<img src=x onerror=alert(1)>",
    "script": "<script>alert(1)</script>",
    "href": r"$\href{javascript:alert(1)}{x}$",
    "link": "[x](javascript:alert(1))",
    "image": "![x](javascript:alert(1))",
    "anchor": '<a href="javascript:alert(1)">x</a>',
    "code": "`code`",
    "em": "*em*",
    "table": "| table |",
    "bidi": "a\u202eb",
    "ansi": "\x1b[2J",
    "paren": r"\(\href{javascript:alert(1)}{x}\)",
    "env": r"\begin{x}\style{color:red}{x}\end{x}",
    "autolink": "<javascript:alert(1)>",
    "placeholder": "@@0@@ $$x$$",
}
ORDINARY = "Planar arm, rev. 2 (test)"

#: MathJax / KaTeX commands that emit links, attributes, CSS or HTML.
FORBIDDEN = re.compile(r"\\(?:href|url|html[A-Za-z]*|style|class|cssId|data[A-Za-z]*|unicode|require|mmlToken|"
                       r"bbox|enclose|includegraphics|label)(?![A-Za-z])")


# -- the robots, mechanisms and documents ---------------------------------------------------------
def _toml_arm(name):
    """A planar 2R with a tool, read from a robot file whose robot and row names are ``name``."""
    rows = [("theta = \"q_1\"", "base"), ("a = \"l_1\"\ntheta = \"q_2\"", "elbow"), ("a = \"l_2\"", "tool")]
    text = (f"name = {json.dumps(name)}\nvariables = [\"q_1\", \"q_2\"]\npositive = [\"l_1\", \"l_2\"]\n"
            + "".join(f"[[rows]]\n{row}\nname = {json.dumps(name + ' ' + what)}\n" for row, what in rows))
    return from_toml(text)


def _api_arm(names):
    """The same arm built in Python: joint variables, lengths, rows and robot named by ``names``."""
    q1, q2 = Coordinate(names[0]), Coordinate(names[1])
    l1, l2 = sp.Symbol(names[2], positive=True), sp.Symbol(names[3], positive=True)
    return SerialChain.from_dh([{"theta": q1, "name": names[4]}, {"a": l1, "theta": q2, "name": names[5]},
                                {"a": l2, "name": names[6]}], name=" ".join(names))


def _by_hand(text, symbol, function):
    """A document with every kind of block: title, heading, paragraph, equation with a note, display."""
    x = sp.Symbol(symbol)
    doc = Derivation(text, author=text)
    doc.heading([text, Tex(r"\alpha", "alpha"), x])
    doc.paragraph([text, " and ", x, " and ", sp.Function(function)(x), "."])
    doc.equation(r"y", x + sp.Function(function)(x), note=[text, x])
    doc.display(Tex(r"\omega = \dot{\theta}", "omega = theta_dot"), ref="13")
    return doc


def _documents(arm, text, symbol="x", function="f", every=True):
    """Every kind of derivation of ``arm``, of a four-bar named ``text`` and by hand; ``every=False``: one
    loop document (``"all"`` has every section) and no Euler angles (their names are the title only)."""
    docs = {f"robot {w}": robot_derivation(arm, w) for w in WHAT}
    docs["robot velocities steps"] = robot_derivation(arm, "velocities", steps=True)
    docs.update({f"robot {w} program": robot_derivation(arm, w, form="program")
                 for w in ("fk", "jacobian", "velocities", "statics")})
    docs["robot jacobian titled"] = robot_derivation(arm, "jacobian", title=text)
    docs["link velocities"] = arm.link_velocities().to_derivation()
    docs["link velocities titled"] = arm.link_velocities().to_derivation(title=text)
    base = four_bar()
    mech = dataclasses.replace(base, name=text, readings={k: text for k in base.readings})
    docs.update({f"loop {w}": loop_derivation(mech, w) for w in (LOOP_WHAT if every else ("all",))})
    if every:
        docs["euler"] = euler_derivation("ZYZ", "both", steps=True, title=text)
    docs["by hand"] = _by_hand(text, symbol, function)
    return docs


# -- JupyterLab's pipeline: removeMath (packages/rendermime/src/latex.ts), MathJax 3's FindTeX ------
_MATHSPLIT = re.compile(r"(\$\$?|\\(?:begin|end)\{[a-z]*\*?\}|\\[{}$]|[{}]|(?:\n\s*)+|@@\d+@@|\\\\[()[\]])", re.I)


def remove_math(text):
    """JupyterLab's ``removeMath``: the Markdown with ``@@n@@`` for each math block, and the blocks."""
    math = []
    if "`" in text or "~~~" in text:
        text = text.replace("~", "~T")
        text = re.sub(r"^(?P<fence>`{3,}|(~T){3,})[^`\n]*\n([\s\S]*?)^(?P=fence)`*$",
                      lambda m: m.group(0).replace("$", "~D"), text, flags=re.M)
        text = re.sub(r"(^|[^\\])(`+)([^\n]*?[^`\n])\2(?!`)", lambda m: m.group(0).replace("$", "~D"), text,
                      flags=re.M)

        def de_tilde(t):
            return re.sub(r"~([TD])", lambda m: "~" if m.group(1) == "T" else "$", t)
    else:
        def de_tilde(t):
            return t
    blocks = _MATHSPLIT.split(text.replace("\r\n", "\n").replace("\r", "\n"))

    def process(i, j):
        block = "".join(blocks[i:j + 1]).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
        for k in range(i + 1, j + 1):
            blocks[k] = ""
        blocks[i] = f"@@{len(math)}@@"
        math.append(de_tilde(block))

    start = end = last = None
    braces, i = 0, 1
    while i < len(blocks):
        block = blocks[i]
        if block[:1] == "@":
            blocks[i] = f"@@{len(math)}@@"
            math.append(block)
        elif start is not None:
            if block == end:
                if braces:
                    last = i
                else:
                    process(start, i)
                    start = end = last = None
            elif re.search(r"\n.*\n", block):
                if last is not None:
                    i = last
                    process(start, i)
                start = end = last = None
                braces = 0
            elif block == "{":
                braces += 1
            elif block == "}" and braces:
                braces -= 1
        elif block in ("$", "$$"):
            start, end, braces = i, block, 0
        elif block in ("\\\\(", "\\\\["):
            start, end, braces = i, "\\\\)" if block[-1] == "(" else "\\\\]", 0
        elif block[1:6] == "begin":
            start, end, braces = i, "\\end" + block[6:], 0
        i += 2
    if start is not None and last is not None:
        process(start, last)
    return de_tilde("".join(blocks)), math


def replace_math(html_text, math):
    """JupyterLab's ``replaceMath``."""
    def put(m):
        group = math[int(m.group(1))]
        if group[:3] in ("\\\\(", "\\\\[") and group[-3:] in ("\\\\)", "\\\\]"):
            group = group[1:-3] + group[-2:]
        return group
    return re.sub(r"@@(\d+)@@", put, html_text)


_START = re.compile(r"\$\$|\\\(|\\\[|\$|\\begin\s*\{([^}]*)\}|(\\[\\$]|\\(?:eq)?ref\s*\{[^}]*\})")
_ENDS = {"$$": "$$", "$": "$", "\\(": "\\)", "\\[": "\\]"}


def _find_end(text, i, close, pattern):
    braces = 0
    for m in pattern.finditer(text, i):
        if (m.group(1) if m.groups() and m.group(1) else m.group(0)) == close and braces == 0:
            return text[i:m.start()], m.end()
        if m.group(0) == "{":
            braces += 1
        elif m.group(0) == "}" and braces:
            braces -= 1
    return None


def find_tex(text):
    """MathJax 3's ``FindTeX`` with JupyterLab's options: the math it would typeset in ``text``."""
    found, pos = [], 0
    while (m := _START.search(text, pos)) is not None:
        if m.group(1) is not None:
            close = "{" + m.group(1) + "}"
            pattern = re.compile(r"\\end\s*(\{%s\})|\\(?:[a-zA-Z]|.)|[{}]" % re.escape(m.group(1)), re.S)
            hit = _find_end(text, m.end(), close, pattern)
            hit = hit and (m.group(0) + hit[0] + "\\end" + close, hit[1])
        elif m.group(2) is not None:
            hit = (None if len(m.group(2)) == 2 else m.group(2), m.end())   # an escape is text, a \ref math
        else:
            close = _ENDS[m.group(0)]
            hit = _find_end(text, m.end(), close, re.compile(r"%s|\\(?:[a-zA-Z]|.)|[{}]" % re.escape(close), re.S))
        if hit:
            if hit[0] is not None:
                found.append(hit[0])
            pos = hit[1]
        else:
            pos = m.end()
    return found


class _Page(HTMLParser):
    """Elements, attributes and the text strings MathJax searches (one per run of text between tags)."""

    def __init__(self, html_text):
        super().__init__(convert_charrefs=True)
        self.tags, self.attrs, self.strings, self._text = set(), set(), [], []
        self.feed(html_text)
        self.close()
        self._flush()

    def _flush(self):
        if self._text:
            self.strings.append("".join(self._text))
            self._text = []

    def handle_starttag(self, tag, attrs):
        self._flush()
        self.tags.add(tag)
        self.attrs.update((tag, k, v) for k, v in attrs)

    def handle_endtag(self, tag):
        self._flush()

    def handle_data(self, data):
        self._text.append(data)

    def handle_comment(self, data):
        self.tags.add("<!--")

    def handle_pi(self, data):
        self.tags.add("<?")

    def handle_decl(self, decl):
        self.tags.add("<!")


_COMMONMARK = MarkdownIt("commonmark", {"html": True})
_JUPYTER = MarkdownIt("commonmark", {"html": True}).enable("table")   # marked renders GFM tables


def plain_page(md):
    return _Page(_COMMONMARK.render(md))


def _render_as_marked(text):
    """markdown-it's HTML, but character references kept as written, as marked (JupyterLab's renderer) keeps them."""
    return _JUPYTER.render(re.sub(r"&#(\d+);", lambda m: f"\ue000{m.group(1)}\ue001", text)).translate(
        {0xE000: "&#", 0xE001: ";"})


def jupyter_page(md):
    text, math = remove_math(md)
    page = _Page(replace_math(_render_as_marked(text), math))
    page.math = [m for s in page.strings for m in find_tex(s)]
    page.blocks = math
    return page


def _check_inert(page, base, label):
    assert page.tags <= base.tags, f"{label}: elements {page.tags - base.tags} from a name"
    assert page.attrs <= base.attrs, f"{label}: attributes {page.attrs - base.attrs} from a name"
    for tag, k, v in page.attrs:
        assert not k.startswith("on") and "javascript:" not in (v or "").lower(), (label, tag, k, v)
    assert "script" not in page.tags, label


# -- the tests ------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def ordinary():
    """The pages of the same documents for ordinary names: what symkin itself emits."""
    docs = _documents(_toml_arm(ORDINARY), ORDINARY)
    docs.update({f"api {k}": v for k, v in _documents(_api_arm(["q_1", "q_2", "l_1", "l_2", "base link",
                                                                   "elbow-1", "tool (TCP)"]), ORDINARY).items()})
    return {k: (plain_page(doc._repr_markdown_()), jupyter_page(doc._repr_markdown_())) for k, doc in docs.items()}


def _check_documents(docs, ordinary, prefix):
    for label, doc in docs.items():
        md = doc._repr_markdown_()
        plain, jupyter = ordinary[prefix + label]
        _check_inert(plain_page(md), plain, f"{label}, CommonMark")
        page = jupyter_page(md)
        _check_inert(page, jupyter, f"{label}, Jupyter")
        assert len(page.math) == len(jupyter.math) == len(page.blocks), f"{label}: a name makes math"
        for m in page.math:
            assert not FORBIDDEN.search(m) and "<" not in m and ">" not in m, (label, m)


#: One payload of each kind in the fast tier (raw HTML, ``$`` math, ``\(`` math, Jupyter's placeholder);
#: the Python-API test below has every payload at once.
FAST = ("img", "href", "paren", "placeholder")


@pytest.mark.parametrize("kind", [k if k in FAST else pytest.param(k, marks=pytest.mark.slow) for k in PAYLOADS])
def test_a_named_robot_renders_no_element_attribute_or_math_of_its_name(kind, ordinary):
    payload = PAYLOADS[kind]
    _check_documents(_documents(_toml_arm(payload), payload, symbol=payload, function=payload, every=False),
                     ordinary, "")


def test_every_name_at_once_through_the_python_api(ordinary):
    names = list(PAYLOADS.values())
    docs = _documents(_api_arm(names[:7]), " ".join(names), symbol=names[2], function=names[0] + names[2])
    _check_documents(docs, ordinary, "api ")


@pytest.mark.parametrize("kind", list(PAYLOADS))
def test_jupyter_shows_the_name_exactly(kind):
    """After MathJax's escapes (``\\$`` a dollar, ``\\\\`` a backslash) the heading is the name as printed."""
    payload = PAYLOADS[kind]
    md = robot_derivation(_toml_arm(payload), "fk")._repr_markdown_()
    text, math = remove_math(md)
    heading = re.search(r"<h2>(.*?)</h2>", replace_math(_render_as_marked(text), math), re.S).group(1)
    shown = "".join(_Page(f"<p>{heading}</p>").strings)
    assert re.sub(r"\\([\\$])", r"\1", shown) == printable(payload) + ": forward kinematics"
    assert "\u202e" not in md and "\x1b" not in md


def test_escape_markdown_leaves_nothing_for_commonmark():
    every = "".join(chr(c) for c in range(32, 127)) + "\u202e\x1b\n"
    page = plain_page(escape_markdown(every))
    assert page.tags == {"p"} and page.attrs == set()
    shown = printable(every).replace("\n", "\\n").replace("\\", "\\\\").replace("$", "\\$")  # for MathJax
    assert "".join(page.strings).strip() == shown.strip()
    assert remove_math(escape_markdown("@@0@@ $x$ \\(y\\)")) == (escape_markdown("@@0@@ $x$ \\(y\\)"), [])


def test_math_from_names_keeps_no_html_command_or_delimiter():
    tex = r"\href{javascript:alert(1)}{x} \url{y} \htmlClass{a}{b} \style{c}{d} \unicode{65} <b> [x](y) * ` | $ \\"
    out = markdown_math(tex)
    assert not FORBIDDEN.search(out) and not re.search(r"[<>\[\]*`|]", out.replace("\\|", ""))
    assert "$" not in out.replace(r"\$", "") and not out.endswith("\\")
    assert markdown_math("a}{") == r"a\}{}" and inline_math("") == ""
    assert plain_page(f"${out}$").tags == {"p"}
