r"""The conditions of a singularity document: design and configurations apart, each named where a textbook names it.

``symkin derive puma560 --what singularities`` (and
:func:`symkin.report.lecture_documents.robot_derivation` with
``"singularities"``) lists, after ``det J``:

* **for this design** — factors in the constant parameters alone
  (``a_2 = 0`` of a signed-length table, ``a_2 + a_3 = 0``): if one holds,
  the arm is singular in every configuration;
* **configurations** — factors with joint variables, shoulder, elbow and
  wrist first (named from the geometry by
  :func:`symkin.kinematics.singular_names.read_conditions`), each with the
  joint values it fixes where it has one joint variable
  (``θ_3 ∈ {atan2(−d_4, a_3), atan2(−d_4, a_3) + π}``);
* families (conjunctions) of a redundant arm, as found.

Examples
--------
>>> from symkin import robots
>>> from symkin.report.lecture_documents import robot_derivation
>>> doc = robot_derivation(robots.ur5(), "singularities")
>>> [lhs for lhs, _ in doc.equations][-6:]   # det J; a_2 = 0, a_3 = 0 for this design; shoulder, elbow, wrist
['\\det[J]', 'a_{2}', 'a_{3}', 'a_{2} c_{2} + a_{3} c_{23} + d_{5} s_{234}', 's_{3}', 's_{5}']
"""

from __future__ import annotations

import sympy as sp

from .markdown import escape_markdown, inline_math
from ..core.latex import LectureLatexPrinter, escape_text
from ..core.singular_sets import Singularity
from ..kinematics.singular_names import NAMES, ConditionReading, read_conditions

__all__ = ["condition_sections"]

DESIGN_TEXT = ("Conditions on the constant parameters alone: if one holds, the arm is singular in every "
               "configuration.")
CONFIGURATION_TEXT = "Singular where any one of these holds."


def _run_in(doc, head, parts) -> None:
    """A paragraph with a run-in head (``\\paragraph{Elbow singularity.}``), in LaTeX, plain text and Markdown."""
    pr = LectureLatexPrinter(compact=False)
    tex = "".join(escape_text(p) if isinstance(p, str) else f"${pr.doprint(p)}$" for p in parts)
    plain = "".join(p if isinstance(p, str) else sp.sstr(p) for p in parts)
    md = "".join(escape_markdown(p) if isinstance(p, str) else inline_math(pr.doprint(p)) for p in parts)
    doc.paragraph(r"\paragraph{%s.} %s" % (escape_text(head), tex), latex=True, plain=f"{head}. {plain}",
                  markdown=f"**{escape_markdown(head)}.** {md}")


def _readings(chain, sing) -> tuple:
    singles = [s for s in sing if isinstance(s, Singularity)]
    try:
        return read_conditions(chain, sing)
    except (ArithmeticError, ValueError, TypeError, KeyError, IndexError):  # no numeric geometry: unnamed
        return tuple(ConditionReading(s, s.is_design) for s in singles)


def condition_sections(doc, chain, sing) -> None:
    """Add the conditions of ``sing`` (a chain's :class:`~symkin.SingularSet`) to ``doc``.

    Examples
    --------
    >>> from symkin import Derivation, robots
    >>> from symkin.report.singularity_sections import condition_sections
    >>> arm = robots.puma560()
    >>> doc = Derivation("PUMA 560")
    >>> condition_sections(doc, arm, arm.singularities())
    >>> print(doc.to_text().splitlines()[-2])
    Wrist singularity. The axes of theta_4 and theta_6 are collinear.
    """
    readings = _readings(chain, sing)
    design = [r for r in readings if r.design]
    rank = {n: k for k, n in enumerate(NAMES)}
    configs = sorted((r for r in readings if not r.design), key=lambda r: rank.get(r.name, len(NAMES)))
    if design:
        _run_in(doc, "For this design", [DESIGN_TEXT])
        for r in design:
            doc.condition(r.condition)
    if configs:
        _run_in(doc, "Configurations", [CONFIGURATION_TEXT])
        for r in configs:
            if r.name:
                detail = list(r.detail)
                detail[0] = detail[0][:1].upper() + detail[0][1:]
                _run_in(doc, f"{r.name.capitalize()} singularity", [*detail, "."])
            doc.condition(r.condition)
    families = [s for s in sing if not isinstance(s, Singularity)]
    if families:
        doc.paragraph("Singular on each of these families:")
    for k, s in enumerate(families, start=1):
        doc.paragraph([f"Family {k}: singular where all of these hold together"
                       + (f" ({s.reading})" if getattr(s, "reading", None) else "") + ":"], plain=str(s))
        for c in s.conditions:
            doc.condition(c, numbered=c is s.conditions[0], text=False)
    if not sing.exact:
        doc.paragraph("These families are singular (each proved: every minor vanishes on it); "
                      "the whole singular set is where all the minors vanish together.")
