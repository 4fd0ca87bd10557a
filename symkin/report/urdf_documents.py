r"""What a document of a URDF robot shows first: its joints as the file has them, its constants by name.

A URDF robot has no DH table: each joint is placed by an ``<origin xyz rpy>``
and turns about an ``<axis>``. Its document (:func:`symkin.report.lecture_documents.robot_derivation`)
therefore lists

* the joints as the file writes them (:func:`urdf_joint_table_latex` and its
  text and Markdown twins): joint name, type, parent → child link, axis,
  origin xyz and rpy -- the strings of the file, escaped, never re-typed;
* the constant lengths by name, with their values listed once
  (:func:`parameter_table_latex`): ``l_1 = 0.089159`` m, where each is used.
  The derivation runs on :func:`symkin.model.constants.name_constants`'s
  chain, so the equations read ``l_4 + l_6 c_5`` instead of
  ``2183/20000 + 823 c_5/10000``;
* or, with ``constants="decimal"``, every constant as a decimal of
  ``digits`` significant digits (the document says so), never as a long
  rational.

:func:`document_chain` decides which chain a document derives, and
:class:`DecimalDerivation` writes its numbers as decimals.

Examples
--------
>>> from symkin.io.urdf import from_urdf
>>> from symkin.report.urdf_documents import document_chain, parameter_table_text
>>> arm = from_urdf('''<robot name="r"><link name="a"/><link name="b"/>
...   <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
...     <origin xyz="0 0 0.089159"/></joint></robot>''')
>>> named, numbers = document_chain(arm, "auto")
>>> named.origin(1).T, numbers
(Matrix([[0, 0, l_1]]), None)
>>> print(parameter_table_text(arm, named))
parameter  value       where
l_1        0.089159 m  j1 origin z = l_1
"""

from __future__ import annotations

import math
from collections import namedtuple
from decimal import Decimal

import sympy as sp

from .document import Derivation, Tex, comma_parts
from .markdown import escape_markdown, inline_math
from .tex_width import text_width
from ..core.latex import LectureLatexPrinter, escape_text
from ..errors import InputError, InputTypeError
from ..model.constants import name_constants, named_constants

__all__ = ["CONSTANTS", "document_chain", "DecimalDerivation", "is_urdf", "urdf_joints", "urdf_joint_rows",
           "urdf_joint_table_latex", "urdf_joint_table_text", "urdf_joint_table_markdown",
           "parameter_table_latex", "parameter_table_text", "parameter_table_markdown", "joints_section"]

#: How a document shows a chain's constants: ``"auto"`` (named for a URDF robot, as the chain has
#: them otherwise), ``"named"``, ``"decimal"`` (``digits`` significant digits) or ``"exact"`` (as the chain has them).
CONSTANTS = ("auto", "named", "decimal", "exact")

_Joint = namedtuple("URDFJoint", "name type parent child xyz rpy axis")  # the fields of io.urdf's URDFJoint


def is_urdf(chain) -> bool:
    """Whether ``chain`` was read from a URDF (a :class:`~symkin.io.urdf.URDFChain`).

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.io.urdf import from_urdf
    >>> from symkin.report.urdf_documents import is_urdf
    >>> arm = from_urdf('''<robot name="r"><link name="a"/><link name="b"/>
    ...   <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    ...   </joint></robot>''')
    >>> is_urdf(arm), is_urdf(robots.planar_2r())
    (True, False)
    """
    from ..io.urdf import URDFChain

    return isinstance(chain, URDFChain)


def document_chain(chain, constants: str = "auto", digits: int = 6):
    """``(chain to derive, decimal values or None)`` for a document showing constants as ``constants`` says.

    Parameters
    ----------
    chain : SerialChain
    constants : {"auto", "named", "decimal", "exact"}
        ``"named"``: :func:`~symkin.model.constants.name_constants` (the
        values are listed in the document); ``"decimal"``: the named chain,
        with ``{l_k: value}`` (and the chain's own published parameters) as
        decimals to put into every expression; ``"exact"``: the chain as
        it is; ``"auto"``: ``"named"`` for a URDF robot, ``"exact"`` otherwise
        -- but a URDF robot with a decimal constant rotation (an angle not
        snapped) keeps its numbers, shown as decimals (``{}``): names for
        its lengths would multiply the cost of its closed forms.
    digits : int
        Significant digits of the decimals (1 to 15).

    Returns
    -------
    (SerialChain, dict or None)

    Raises
    ------
    InputError
        For an unknown ``constants`` or a ``digits`` out of range.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.report.urdf_documents import document_chain
    >>> chain, numbers = document_chain(robots.puma560(), "decimal", digits=3)
    >>> numbers
    {a_2: 0.432, a_3: 0.0203, d_3: 0.150, d_4: 0.432}
    """
    if constants not in CONSTANTS:
        raise InputError(f"constants must be one of {', '.join(map(repr, CONSTANTS))}, not {constants!r}")
    if isinstance(digits, bool) or not isinstance(digits, int) or not 1 <= digits <= 15:
        raise InputError(f"digits is the number of significant digits of the decimals, 1 to 15, not {digits!r}")
    if constants == "exact" or constants == "auto" and not is_urdf(chain):
        return chain, None
    if constants == "auto" and _inexact_rotations(chain):
        # unsnapped decimal angles: symbols for the lengths would multiply the closed form's cost (a 6-axis
        # URDF's singular set: 86 s named against 15 s in numbers), so the numbers stay, shown as decimals
        return chain, {}
    named = name_constants(chain)
    if constants != "decimal":
        return named, None
    return named, {k: _decimal(v, digits) for k, v in named.parameters.items()
                   if isinstance(k, sp.Symbol) and sp.sympify(v).is_number}


def _inexact_rotations(chain) -> bool:
    """Whether a constant rotation of ``chain`` holds a decimal (an angle the URDF reader did not snap)."""
    return any(M[:3, :3].atoms(sp.Float) for step in chain.steps for M in (step.pre, step.post))


def _decimal(v, digits):
    """``v`` as a Float of ``digits`` significant digits; a whole number as an Integer (``1``, not ``1.00``)."""
    v = sp.sympify(v)
    if v.is_Integer or v.is_Float and v == int(v):
        return sp.Integer(int(v))
    return sp.Float(v, digits)


class _Substituted:
    """A singular set's condition with numbers put in (what :meth:`Derivation.condition` reads)."""

    def __init__(self, s, rep):
        self._s, self._rep = s, rep

    def __getattr__(self, name):
        return self._put(getattr(self._s, name))

    def _put(self, v):
        if isinstance(v, (sp.Basic, sp.MatrixBase)):
            return v.xreplace(self._rep)
        if isinstance(v, tuple):   # (variable, roots) of a solved condition: nested
            return tuple(self._put(x) for x in v)
        return v


#: A rational whose denominator is larger than this is shown as a decimal by :class:`DecimalDerivation`
#: (1229/10000 is 0.1229; 1/2 and 3/4 stay).
LONG_DENOMINATOR = 1000


class DecimalDerivation(Derivation):
    """A :class:`~symkin.report.document.Derivation` that writes the given symbols as decimals.

    Every expression given to :meth:`equation`, :meth:`condition`,
    :meth:`paragraph` or :meth:`heading` has ``values`` (``{symbol: Float}``)
    put in first, so the document shows numbers where the derivation had
    names (products and sums of them evaluated), and every decimal in it
    (the sines and cosines of a URDF's other angles too) is rounded to
    ``digits`` significant digits.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.report.urdf_documents import DecimalDerivation
    >>> l = sp.Symbol("l_1", positive=True)
    >>> doc = DecimalDerivation("d", {l: sp.Float("0.089159", 6)})
    >>> doc.equation("x", 2 * l)
    >>> doc.equations
    [('x', 0.178318)]
    """

    def __init__(self, title: str, values: dict, author: str | None = None, digits: int = 6):
        super().__init__(title, author)
        self.values, self.digits = dict(values), digits

    def _put(self, x):
        if isinstance(x, (sp.Basic, sp.MatrixBase)):
            x = x.xreplace(self.values)
            # a URDF's decimals read as exact rationals (1229/10000) are shown as decimals too
            long = {r: sp.Float(r, self.digits) for r in x.atoms(sp.Rational) if r.q > LONG_DENOMINATOR}
            x = x.xreplace(long) if long else x
            return x.xreplace({f: sp.Float(f, self.digits) for f in x.atoms(sp.Float)})
        if isinstance(x, (list, tuple)):
            return [self._put(p) for p in x]
        return x

    def equation(self, lhs, rhs, note=None, *args, **kwargs):
        """:meth:`Derivation.equation <symkin.report.document.Derivation.equation>` with the values put into ``rhs`` and ``note``.

        A :class:`~symkin.Jacobian` (or any result with a ``matrix``) is written as its matrix.

        Examples
        --------
        >>> import sympy as sp
        >>> from symkin.report.urdf_documents import DecimalDerivation
        >>> doc = DecimalDerivation("d", {sp.Symbol("l_1"): sp.Float("0.089159", 6)})
        >>> doc.equation("y", sp.Matrix([sp.Symbol("l_1"), sp.Rational(1229, 10000), sp.Rational(1, 2)]))
        >>> doc.equations[0][1].T
        Matrix([[0.089159, 0.1229, 1/2]])
        """
        mat = getattr(rhs, "matrix", None)
        rhs = mat if isinstance(mat, sp.MatrixBase) else rhs
        super().equation(lhs, self._put(rhs), self._put(note) if note is not None else None, *args, **kwargs)

    def condition(self, singularity, *args, **kwargs):
        """:meth:`Derivation.condition <symkin.report.document.Derivation.condition>` with the values put into the factor and its roots.

        Examples
        --------
        >>> import sympy as sp
        >>> from symkin import coordinates
        >>> from symkin.core.singular_sets import Singularity
        >>> from symkin.report.urdf_documents import DecimalDerivation
        >>> t3, l = coordinates("theta_3")[0], sp.Symbol("l_1", positive=True)
        >>> doc = DecimalDerivation("d", {l: sp.Float("0.089159", 6)})
        >>> doc.condition(Singularity(l * sp.sin(t3) + sp.cos(t3), 1, (t3, l)))
        >>> print(doc.to_text().splitlines()[-1])
        0.089159*sin(theta_3) + cos(theta_3) = 0   (theta_3 in {-1.48187, -1.48187 + pi})
        """
        super().condition(_Substituted(singularity, self.values), *args, **kwargs)

    def paragraph(self, text, latex: bool = False, *args, **kwargs):
        """:meth:`Derivation.paragraph <symkin.report.document.Derivation.paragraph>` with the values put into its SymPy parts.

        Trusted LaTeX (``latex=True``) is left as it is.

        Examples
        --------
        >>> import sympy as sp
        >>> from symkin.report.urdf_documents import DecimalDerivation
        >>> doc = DecimalDerivation("d", {sp.Symbol("l_1"): sp.Float("0.089159", 6)})
        >>> doc.paragraph(["the offset is ", 2 * sp.Symbol("l_1"), " m"])
        >>> doc.to_text().splitlines()[-1]
        'the offset is 0.178318 m'
        """
        super().paragraph(text if latex else self._put(text), latex, *args, **kwargs)

    def heading(self, text, *args, **kwargs):
        """:meth:`Derivation.heading <symkin.report.document.Derivation.heading>` with the values put into its SymPy parts.

        Examples
        --------
        >>> import sympy as sp
        >>> from symkin.report.urdf_documents import DecimalDerivation
        >>> doc = DecimalDerivation("d", {sp.Symbol("l_1"): sp.Float("0.5", 6)})
        >>> doc.heading(["At a height of ", 2 * sp.Symbol("l_1"), " m"])
        >>> doc.to_text().splitlines()[-2]
        'At a height of 1.00000 m'
        """
        super().heading(self._put(text), *args, **kwargs)


# ---------------------------------------------------------------------------
# The joints as the URDF writes them
# ---------------------------------------------------------------------------

def _num(x) -> str:
    """A number of the model as short decimal text (exact decimals as they are, others to 10 digits)."""
    x = sp.nsimplify(x) if isinstance(x, sp.Float) and x == int(x) else x
    if isinstance(x, sp.Integer):
        return str(int(x))
    if isinstance(x, sp.Rational):
        q = x.q
        while q % 2 == 0:
            q //= 2
        while q % 5 == 0:
            q //= 5
        if q == 1:  # a finite decimal: exactly
            return format(Decimal(x.p) / Decimal(x.q), "f")
    v = float(x)
    return "0" if abs(v) < 1e-12 else f"{v:.10g}"


def _rpy(R) -> tuple:
    """``(roll, pitch, yaw)`` of ``R = Rz(yaw) Ry(pitch) Rx(roll)`` (numbers)."""
    r = [[float(R[i, j]) for j in range(3)] for i in range(3)]
    return (math.atan2(r[2][1], r[2][2]), math.atan2(-r[2][0], math.hypot(r[0][0], r[1][0])),
            math.atan2(r[1][0], r[0][0]))


def _fallback_joints(chain) -> tuple:
    J = _Joint
    out, parent = [], "base"
    for i, st in enumerate(chain.steps, start=1):
        child = st.name or f"frame {i}"
        kind = {"R": "revolute", "P": "prismatic", "fixed": "fixed", "mimic": "mimic"}.get(st.kind, st.kind)
        axis = getattr(st.joint, "axis", None)
        out.append(J(getattr(st, "joint_name", None) or f"joint {i}", kind, parent, child,
                     " ".join(_num(x) for x in st.pre[:3, 3]),
                     " ".join("0" if abs(a) < 1e-12 else f"{a:.10g}" for a in _rpy(st.pre)),
                     "" if axis is None or st.kind == "fixed" else " ".join(_num(x) for x in axis)))
        parent = child
    return tuple(out)


def urdf_joint_rows(chain) -> tuple:
    """The joint table's rows: ``(name, type, parent, child, axis, xyz, rpy)`` strings, one per step.

    The fields of :func:`urdf_joints` in the tables' column order, an
    empty axis as ``""`` and an empty origin as ``"0 0 0"``.

    Examples
    --------
    >>> from symkin.io.urdf import from_urdf
    >>> from symkin.report.urdf_documents import urdf_joint_rows
    >>> arm = from_urdf('''<robot name="r"><link name="a"/><link name="b"/>
    ...   <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    ...     <origin xyz="0 0 0.089159"/></joint></robot>''')
    >>> urdf_joint_rows(arm)
    (('j1', 'revolute', 'a', 'b', '0 0 1', '0 0 0.089159', '0 0 0'),)
    """
    return tuple((str(j.name), str(j.type), str(j.parent), str(j.child), str(j.axis or ""), str(j.xyz or "0 0 0"),
                  str(j.rpy or "0 0 0")) for j in urdf_joints(chain))


def urdf_joints(chain) -> tuple:
    """The chain's joints as its URDF writes them: ``chain.urdf_joints``, or read off the steps.

    Each entry has the fields ``name, type, parent, child, xyz, rpy, axis``
    (strings as the file writes them). A chain that does not carry them
    gets them rebuilt from its steps: names from ``Step.joint_name`` and
    ``Step.name`` (else the frame numbers), xyz and rpy from ``pre`` as
    decimals.

    Examples
    --------
    >>> from symkin.io.urdf import from_urdf
    >>> from symkin.report.urdf_documents import urdf_joints
    >>> arm = from_urdf('''<robot name="r"><link name="a"/><link name="b"/>
    ...   <joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    ...     <origin xyz="0 0 0.089159" rpy="0 0 0.5"/></joint></robot>''')
    >>> j, = urdf_joints(arm)
    >>> j.name, j.xyz, j.rpy, j.axis
    ('j1', '0 0 0.089159', '0 0 0.5', '0 0 1')
    """
    given = getattr(chain, "urdf_joints", None)
    return tuple(given) if given else _fallback_joints(chain)


def urdf_joint_table_latex(chain) -> str:
    r"""The URDF's joints as a LaTeX ``tabular``: name, type, parent → child, axis, origin xyz and rpy.

    Every name and number is the file's text, escaped
    (:func:`symkin.core.latex.escape_text`): names are input, never LaTeX.
    A table estimated wider than :data:`TABLE_WIDTH` (long link names, ROS's
    17-digit angles) is set as two, one under the other: the joints and
    their links, then their axes and origins, row by row.

    Examples
    --------
    >>> from symkin.io.urdf import from_urdf
    >>> from symkin.report.urdf_documents import urdf_joint_table_latex
    >>> arm = from_urdf('''<robot name="r"><link name="a"/><link name="b_%c"/>
    ...   <joint name="j$1" type="revolute"><parent link="a"/><child link="b_%c"/><axis xyz="0 0 1"/>
    ...   </joint></robot>''')
    >>> print(urdf_joint_table_latex(arm).splitlines()[4])
    {}1 & j\$1 & revolute & a $\to$ b\_\%c & 0 0 1 & 0 0 0 & 0 0 0 \\
    """
    rows = []
    for i, (name, kind, parent, child, axis, xyz, rpy) in enumerate(urdf_joint_rows(chain), start=1):
        rows.append([str(i), escape_text(name), escape_text(kind),
                     f"{escape_text(parent)} $\\to$ {escape_text(child)}", escape_text(axis), escape_text(xyz),
                     escape_text(rpy)])
    head = ["$i$", "joint", "type", r"parent $\to$ child", "axis", "origin xyz (m)", "origin rpy (rad)"]
    widths = [max(text_width(r[c], TABLE_SIZE) for r in rows + [head]) + 2 * _COLSEP for c in range(len(head))]
    if sum(widths) <= TABLE_WIDTH:
        return _tabular("r|llllll", head, rows)
    return _tabular("r|lll", head[:4], [r[:4] for r in rows]) + "\n" + _tabular("r|lll", [head[0]] + head[4:],
                                                                                 [[r[0]] + r[4:] for r in rows])


#: Font size (pt) of the tables (``\small`` of an 11 pt document), and the widest a one-line joint table
#: may be estimated (pt): A4 portrait's text width, less a little (the estimate errs wide by some 10%);
#: a wider table is set as two.
TABLE_SIZE, TABLE_WIDTH = 10.0, 470.0
_COLSEP = 6.0     # LaTeX's \tabcolsep


def _tabular(spec, head, rows) -> str:
    lines = [r"\par\smallskip\noindent{\small", r"\begin{tabular}{%s}" % spec, r"\hline", " & ".join(head) + r" \\ \hline"]
    lines += ["{}" + " & ".join(r) + r" \\" for r in rows]   # {}: after \\, a [ would open an optional argument
    return "\n".join(lines + [r"\hline", r"\end{tabular}}\par\smallskip"])


def _aligned(rows) -> str:
    widths = [max(len(r[c]) for r in rows) for c in range(len(rows[0]))]
    return "\n".join("  ".join(x.ljust(w) for x, w in zip(r, widths)).rstrip() for r in rows)


def urdf_joint_table_text(chain) -> str:
    """The URDF's joints as aligned plain text (the strings of the file), in two tables of 80 columns or so.

    Examples
    --------
    >>> from symkin.io.urdf import from_urdf
    >>> from symkin.report.urdf_documents import urdf_joint_table_text
    >>> arm = from_urdf('''<robot name="r"><link name="a"/><link name="b"/>
    ...   <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    ...     <origin xyz="0 0 0.089159"/></joint></robot>''')
    >>> print(urdf_joint_table_text(arm))
    i  joint  type      parent -> child
    1  j1     revolute  a -> b
    <BLANKLINE>
    i  axis   origin xyz (m)  origin rpy (rad)
    1  0 0 1  0 0 0.089159    0 0 0
    """
    names, places = [["i", "joint", "type", "parent -> child"]], [["i", "axis", "origin xyz (m)", "origin rpy (rad)"]]
    for i, (name, kind, parent, child, axis, xyz, rpy) in enumerate(urdf_joint_rows(chain), start=1):
        names.append([str(i), name, kind, f"{parent} -> {child}"])
        places.append([str(i), axis, xyz, rpy])
    return _aligned(names) + "\n\n" + _aligned(places)


def urdf_joint_table_markdown(chain) -> str:
    """The URDF's joints as a Markdown table (for Jupyter), every cell escaped.

    Examples
    --------
    >>> from symkin.io.urdf import from_urdf
    >>> from symkin.report.urdf_documents import urdf_joint_table_markdown
    >>> arm = from_urdf('''<robot name="r"><link name="a"/><link name="b"/>
    ...   <joint name="j*1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    ...   </joint></robot>''')
    >>> print(urdf_joint_table_markdown(arm).splitlines()[2])
    | 1 | j\\*1 | revolute | a → b | 0 0 1 | 0 0 0 | 0 0 0 |
    """
    lines = ["| $i$ | joint | type | parent → child | axis | origin xyz (m) | origin rpy (rad) |", "|" + "---|" * 7]
    for i, (name, kind, parent, child, axis, xyz, rpy) in enumerate(urdf_joint_rows(chain), start=1):
        cells = [escape_markdown(name), escape_markdown(kind),
                 f"{escape_markdown(parent)} → {escape_markdown(child)}",
                 escape_markdown(axis), escape_markdown(xyz), escape_markdown(rpy)]
        lines.append(f"| {i} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


# ---------------------------------------------------------------------------
# The named constants, listed once
# ---------------------------------------------------------------------------

def _parameter_rows(source, named) -> list:
    """``[(symbol, value text, unit, where)]`` of the named chain's parameters that appear in it."""
    unit = "m" if is_urdf(source) else ""
    joint_names = [r[0] for r in urdf_joint_rows(source)] if is_urdf(source) else None
    where = {}
    for c in named_constants(source):
        where[c.symbol] = tuple((joint_names[u.frame - 1] if joint_names else f"step {u.frame}",
                                 ("origin " if u.where == "pre" else "after the joint, ") + u.axis,
                                 "-" if u.sign < 0 else "") for u in c.uses)
    used = set()
    for st in named.steps:
        for M in (st.pre, st.post, st.joint.motion()):
            used |= M.free_symbols
    rows = []
    for k, v in named.parameters.items():
        if isinstance(k, sp.Symbol) and k in used:
            v = sp.sympify(v)
            rows.append((k, _num(v) if v.is_number else sp.sstr(v), unit if k in where else "", where.get(k, ())))
    return rows


def parameter_table_latex(source, named) -> str:
    r"""The parameters of ``named`` with their values (and, for named lengths, where ``source`` has them).

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.report.urdf_documents import parameter_table_latex
    >>> print(parameter_table_latex(robots.planar_2r(), robots.planar_2r()).splitlines()[4])
    {}$l_{1}$ & 1 &  \\
    """
    p = LectureLatexPrinter(compact=False)
    lines = [r"\par\smallskip", r"\begin{tabular}{l|r|l}", r"\hline", r"parameter & value & where \\ \hline"]
    for k, v, unit, where in _parameter_rows(source, named):
        places = ", ".join(r"%s %s${} = %s%s$" % (escape_text(who), escape_text(what), sign, p.doprint(k))
                           for who, what, sign in where)
        lines.append("{}$%s$ & %s%s & %s \\\\" % (p.doprint(k), escape_text(v), unit and "~" + unit, places))
    lines += [r"\hline", r"\end{tabular}\par\smallskip"]
    return "\n".join(lines)


def parameter_table_text(source, named) -> str:
    """The parameters of ``named`` with their values, as aligned text (see :func:`parameter_table_latex`).

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.report.urdf_documents import parameter_table_text
    >>> print(parameter_table_text(robots.planar_2r(), robots.planar_2r()))
    parameter  value  where
    l_1        1
    l_2        1
    """
    rows = [["parameter", "value", "where"]]
    for k, v, u, w in _parameter_rows(source, named):
        rows.append([str(k), (v + " " + u).strip(), ", ".join(f"{who} {what} = {sign}{k}" for who, what, sign in w)])
    return _aligned(rows)


def parameter_table_markdown(source, named) -> str:
    """The parameters of ``named`` with their values, as a Markdown table (every cell escaped).

    Examples
    --------
    >>> from symkin.io.urdf import from_urdf
    >>> from symkin.report.urdf_documents import document_chain, parameter_table_markdown
    >>> arm = from_urdf('''<robot name="r"><link name="a"/><link name="b"/>
    ...   <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    ...     <origin xyz="0 0 0.089159"/></joint></robot>''')
    >>> print(parameter_table_markdown(arm, document_chain(arm, "named")[0]))
    | parameter | value | where |
    |---|---|---|
    | $l_{1}$ | 0\\.089159 m | j1 origin z $= l_{1}$ |
    """
    p = LectureLatexPrinter(compact=False)
    lines = ["| parameter | value | where |", "|---|---|---|"]
    for k, v, unit, where in _parameter_rows(source, named):
        places = ", ".join(f"{escape_markdown(who + ' ' + what)} {inline_math(f'= {sign}{p.doprint(k)}')}"
                           for who, what, sign in where)
        lines.append(f"| {inline_math(p.doprint(k))} | {escape_markdown((v + ' ' + unit).strip())} | {places} |")
    return "\n".join(lines)


def joints_section(doc, source, chain, numbers, digits: int = 6, constants: str = "auto") -> bool:
    """Write a URDF robot's joint table and its constants into ``doc``; ``False`` (nothing written) otherwise.

    ``source`` is the chain as given (a URDF chain carries its joints),
    ``chain`` the one derived (named), ``numbers`` the decimals of
    :func:`document_chain` (``None`` for names), ``constants`` the
    option they come from. A chain that is not from a URDF gets only its
    parameter table here (``constants="named"``) or the statement of the
    decimals' precision; its DH table is the caller's.

    Raises
    ------
    InputTypeError
        For a ``doc`` that is not a :class:`~symkin.report.document.Derivation`.

    Examples
    --------
    >>> from symkin.io.urdf import from_urdf
    >>> from symkin.report.document import Derivation
    >>> from symkin.report.urdf_documents import document_chain, joints_section
    >>> arm = from_urdf('''<robot name="r"><link name="a"/><link name="b"/>
    ...   <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    ...     <origin xyz="0 0 0.089159"/></joint></robot>''')
    >>> named, numbers = document_chain(arm)
    >>> doc = Derivation("r")
    >>> joints_section(doc, arm, named, numbers)
    True
    >>> print(doc.to_text().splitlines()[-1])
    l_1        0.089159 m  j1 origin z = l_1
    """
    if not isinstance(doc, Derivation):
        raise InputTypeError(f"joints_section writes into a Derivation, not {type(doc).__name__}")
    urdf = is_urdf(source)
    if urdf:
        doc.heading("Joints, as the URDF gives them")
        doc.paragraph(["Joint variables: ", *comma_parts(list(chain.coordinates)),
                       ". Each joint's frame is placed in its parent's by the joint's origin (xyz in metres, "
                       "roll, pitch and yaw in radians, ",
                       Tex(r"[R] = R_{z}(\mathrm{yaw})\,R_{y}(\mathrm{pitch})\,R_{x}(\mathrm{roll})",
                           "R = Rz(yaw) Ry(pitch) Rx(roll)"),
                       ") and turns or slides about its axis, given in its own frame."])
        doc.paragraph(urdf_joint_table_latex(source), latex=True, plain=urdf_joint_table_text(source),
                      markdown=urdf_joint_table_markdown(source))
    listed = constants == "named" or constants == "auto" and urdf
    rows = _parameter_rows(source, chain) if listed else []
    if numbers is not None:
        if urdf or numbers:
            doc.paragraph(f"Numbers are shown as decimals rounded to {digits} significant digits"
                          + (" (lengths in metres)." if urdf else "."))
    elif rows:
        doc.heading("Parameters")
        doc.paragraph(["The constant lengths of the joints' origins are written as ",
                       *comma_parts([r[0] for r in rows]),
                       " (equal lengths share a name; a sign in an origin stays in the expressions), with the values:"
                       if urdf else " with the values:"])
        doc.paragraph(parameter_table_latex(source, chain), latex=True, plain=parameter_table_text(source, chain),
                      markdown=parameter_table_markdown(source, chain))
    return urdf


