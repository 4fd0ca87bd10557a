"""Three ways a name once broke a LaTeX document (issue 24.6), each compiled with pdflatex.

* a row name starting with ``[`` after ``\\`` was read as a dimension
  (``[30cm]``: 3 pages instead of 1; ``[x]``: ``! Missing number``);
* non-ASCII digits passed ``str.isdigit()`` raw into a frame's label
  (``١``, ``１``, ``१२``: ``Unicode character ... not set up``);
* a name of 200,000 characters made a line pdflatex cannot read.
"""

import pytest

from symkin.io.grammar import MAX_LABEL_CHARS
from symkin.io.mechanism_file import from_toml as from_mechanism_toml
from symkin.io.robot_file import from_toml
from symkin.io.urdf import from_urdf
from symkin.report.lecture_documents import dh_table_latex, frame_tex, robot_derivation
from symkin import RobotFileError
from support.latex import compile_tex, pages

pytestmark = pytest.mark.symbolic

ROW_NAMES = ["[30cm]", "[x]", "*", "١٢"]


def _robot(names):
    rows = "".join(f"""
[[rows]]
{k}
name = "{n}"
""" for n, k in zip(names, ['theta = "q_1"', 'a = "l_1"\ntheta = "q_2"', 'a = "l_2"\ntheta = "q_3"', 'a = "l_3"']))
    return f"""name = "names"
variables = ["q_1", "q_2", "q_3"]
positive = ["l_1", "l_2", "l_3"]
{rows}"""


def test_a_frame_label_is_raw_only_for_ascii_digits():
    assert frame_tex("12") == "12" and frame_tex("x") == "x"
    for label in ("١", "١٢", "１", "१२", "²"):
        tex = frame_tex(label)
        assert tex.isascii() and tex != label, (label, tex)  # before: returned unchanged


def test_a_data_row_never_starts_with_a_bracket():
    table = dh_table_latex(from_toml(_robot(ROW_NAMES)))
    rows = table.split("\\\\")[1:]
    for row in rows:
        assert not row.lstrip().startswith(("[", "*")), row


@pytest.mark.slow  # pdflatex, five documents twice
@pytest.mark.parametrize("what", ["velocities", "jacobian", "singularities", "statics", "fk"])
def test_bracket_star_and_foreign_digit_names_compile_to_the_same_pages(what, tmp_path):
    plain = robot_derivation(from_toml(_robot(["one", "two", "three", "four"])), what)
    hostile = robot_derivation(from_toml(_robot(ROW_NAMES)), what)
    counts = []
    for name, doc in (("plain", plain), ("hostile", hostile)):
        path = tmp_path / f"{name}.tex"
        doc.write(str(path))
        counts.append(pages(compile_tex(str(path))))  # before: '! Missing number' for [x]
    assert counts[0] == counts[1], counts  # before: [30cm] added two pages of vertical space


URDF = """<?xml version="1.0"?>
<robot name="digits">
  <link name="base"/><link name="{a}"/><link name="{b}"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="{a}"/>
    <origin xyz="0 0 1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="{a}"/><child link="{b}"/>
    <origin xyz="1 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
"""


@pytest.mark.slow  # pdflatex
def test_a_urdf_link_named_in_arabic_digits_compiles(tmp_path):
    chain = from_urdf(URDF.format(a="١٢", b="１"))
    path = tmp_path / "digits.tex"
    robot_derivation(chain, "velocities").write(str(path))
    compile_tex(str(path))  # before: 'Unicode character ١ (U+0661) not set up for use with LaTeX'


@pytest.mark.parametrize("where", ["robot", "row"])
def test_an_overlong_name_in_a_robot_file_is_refused(where):
    long = "n" * (MAX_LABEL_CHARS + 1)
    text = _robot(["a", "b", "c", "d"])
    text = text.replace('name = "names"', f'name = "{long}"') if where == "robot" else \
        text.replace('name = "b"', f'name = "{long}"')
    with pytest.raises(RobotFileError, match=f"is {MAX_LABEL_CHARS + 1} characters long.*at most {MAX_LABEL_CHARS}"):
        from_toml(text, "long.toml")
    from_toml(text.replace(long, "n" * MAX_LABEL_CHARS))  # the limit itself is fine


def test_an_overlong_urdf_or_mechanism_name_is_refused():
    long = "n" * 200_000  # the file stays under the 1 MB limit
    with pytest.raises(RobotFileError, match="200000 characters long"):
        from_urdf(URDF.format(a=long, b="b"))
    with pytest.raises(RobotFileError, match="200000 characters long"):
        from_urdf(URDF.replace('robot name="digits"', f'robot name="{long}"').format(a="a", b="b"))
    mech = f'''kind = "closed-loop"
name = "{long}"
actuated = ["theta"]
passive = ["phi"]
equations = ["cos(theta) + cos(phi) - 1"]
'''
    with pytest.raises(RobotFileError, match="200000 characters long"):
        from_mechanism_toml(mech)


def test_an_undefined_function_name_is_printed_like_a_symbol_name():
    """Before: sympy.Function(r"\\href{javascript:...}{x}") printed its name raw (Python API only)."""
    import sympy as sp
    from symkin.core.latex import latex
    x = sp.Symbol("x")
    tex = latex(sp.Function(r"\href{javascript:alert(1)}{x}")(x) + sp.Function(r"\input{/etc/passwd}")(x))
    assert "\\href" not in tex and "\\input" not in tex and "\\backslash{}href" in tex
    assert latex(sp.Function("f_1")(x)) == r"f_{1}{(x)}"  # plain parentheses around short content (issue 25.3)
