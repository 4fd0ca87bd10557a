r"""Ready-made derivations: a robot's FK and velocities, Euler-angle rates.

These build :class:`symkin.Derivation` documents -- what ``symkin derive``
prints or writes -- from the lower layers; a notebook can call them too.

Examples
--------
>>> from symkin import robots
>>> from symkin.report.lecture_documents import robot_derivation
>>> doc = robot_derivation(robots.planar_3r(), "velocities")
>>> len(doc.equations)
10
"""

from __future__ import annotations

import re
from collections.abc import Callable

import sympy as sp

from .document import Derivation, Tex, comma_parts
from .markdown import escape_markdown, inline_math
from .urdf_documents import DecimalDerivation, document_chain, is_urdf, joints_section
from ..core.latex import LectureLatexPrinter, escape_math, escape_text, quantity
from ..core.simplification import trig_equal
from ..errors import InputError
from ..kinematics.statics import tip_wrench
from ..robots.serial import display_name

__all__ = ["robot_derivation", "euler_derivation", "dh_table_latex", "dh_table_text", "dh_table_markdown",
           "frame_tex", "WHAT"]

#: What ``robot_derivation`` can derive.
WHAT = ("velocities", "jacobian", "singularities", "statics", "fk")


def dh_table_latex(chain) -> str:
    r"""The chain's DH table as a LaTeX ``tabular`` (in lecture notation).

    Frame names come from the robot file: they are escaped (:func:`symkin.core.latex.escape_text`).

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.report.lecture_documents import dh_table_latex
    >>> print(dh_table_latex(robots.planar_2r()).splitlines()[2])
    $i$ & $\alpha_{i-1}$ & $a_{i-1}$ & $d_i$ & $\theta_i$ & joint \\ \hline
    """
    p = LectureLatexPrinter(compact=False)
    conv = chain.steps[0].dh[0] if chain.steps and chain.steps[0].dh else None
    if conv == "standard":
        cols = [r"$\theta_i$", r"$d_i$", r"$a_i$", r"$\alpha_i$"]
        order = (4, 3, 2, 1)
    else:
        cols = [r"$\alpha_{i-1}$", r"$a_{i-1}$", r"$d_i$", r"$\theta_i$"]
        order = (1, 2, 3, 4)
    lines = [r"\begin{tabular}{c|cccc|c}", r"\hline", "$i$ & " + " & ".join(cols) + r" & joint \\ \hline"]
    for i, link in enumerate(chain.steps, start=1):
        # each data row starts with {}: after the previous row's \\, a [ would open an optional argument
        label = "{}" + (escape_text(link.name) if link.name else str(i))
        kind = escape_text(str(link.kind))
        if link.dh is None:
            lines.append(f"{label} & \\multicolumn{{4}}{{c|}}{{(general joint)}} & {kind} \\\\")
            continue
        vals = " & ".join(f"${p.doprint(link.dh[k])}$" for k in order)
        lines.append(f"{label} & {vals} & {kind} \\\\")
    lines += [r"\hline", r"\end{tabular}"]
    return "\n".join(lines)


def dh_table_text(chain) -> str:
    """The chain's DH table as aligned plain text.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.report.lecture_documents import dh_table_text
    >>> print(dh_table_text(robots.planar_2r()))
    i      alpha_{i-1}  a_{i-1}  d_i  theta_i  joint
    1      0            0        0    theta_1  R
    2      0            l_1      0    theta_2  R
    Tool   0            l_2      0    0        fixed
    """
    conv = chain.steps[0].dh[0] if chain.steps and chain.steps[0].dh else None
    if conv == "standard":
        head, order = ["theta_i", "d_i", "a_i", "alpha_i"], (4, 3, 2, 1)
    else:
        head, order = ["alpha_{i-1}", "a_{i-1}", "d_i", "theta_i"], (1, 2, 3, 4)
    rows = [["i"] + head + ["joint"]]
    for i, link in enumerate(chain.steps, start=1):
        label = link.name or str(i)
        vals = [sp.sstr(link.dh[k]) for k in order] if link.dh else ["(general)", "", "", ""]
        rows.append([label] + vals + [link.kind])
    widths = [max(len(r[c]) for r in rows) for c in range(len(rows[0]))]
    widths[0] = max(widths[0], 5)
    return "\n".join("  ".join(x.ljust(w) for x, w in zip(r, widths)).rstrip() for r in rows)


def dh_table_markdown(chain) -> str:
    """The chain's DH table as a Markdown table with lecture-notation math (for Jupyter).

    Row names and joint kinds are escaped (:func:`symkin.report.markdown.escape_markdown`),
    the entries' math made safe (:func:`symkin.report.markdown.markdown_math`).

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.report.lecture_documents import dh_table_markdown
    >>> print(dh_table_markdown(robots.planar_2r()).splitlines()[2])
    | 1 | $0$ | $0$ | $0$ | $\\theta_{1}$ | R |
    """
    p = LectureLatexPrinter(compact=False)
    conv = chain.steps[0].dh[0] if chain.steps and chain.steps[0].dh else None
    if conv == "standard":
        cols, order = [r"$\theta_i$", r"$d_i$", r"$a_i$", r"$\alpha_i$"], (4, 3, 2, 1)
    else:
        cols, order = [r"$\alpha_{i-1}$", r"$a_{i-1}$", r"$d_i$", r"$\theta_i$"], (1, 2, 3, 4)
    lines = ["| $i$ | " + " | ".join(cols) + " | joint |", "|" + "---|" * (len(cols) + 2)]
    for i, link in enumerate(chain.steps, start=1):
        label, kind = escape_markdown(link.name or str(i)), escape_markdown(str(link.kind))
        if link.dh is None:
            lines.append(f"| {label} | (general joint) | | | | {kind} |")
            continue
        lines.append(f"| {label} | " + " | ".join(inline_math(p.doprint(link.dh[k])) for k in order) + f" | {kind} |")
    return "\n".join(lines)


def frame_tex(label) -> str:
    r"""A frame's name in math: ``3`` stays, ``Tool`` is upright (``\mathrm{Tool}``).

    Examples
    --------
    >>> from symkin.report.lecture_documents import frame_tex
    >>> frame_tex(3), frame_tex("Tool")
    ('3', '\\mathrm{Tool}')
    """
    s = str(label)
    if s.isascii() and (s.isdigit() or len(s) == 1 and s.isalpha()):  # not ١٢ or １: pdflatex has no glyph
        return s
    return escape_math(s)


def _frame(chain, i) -> Tex:
    lab = chain.frame_tex_label(i)
    return Tex(r"\{%s\}" % frame_tex(lab), "{%s}" % lab)


def robot_derivation(chain, what: str = "velocities", frame: int | None = None,
                     progress: Callable | None = None, steps: bool = False, title: str | None = None,
                     author: str | None = None, form: str = "auto", constants: str = "auto",
                     digits: int = 6) -> Derivation:
    r"""A derivation document for a chain.

    Parameters
    ----------
    chain : SerialChain
    what : {"velocities", "jacobian", "singularities", "statics", "fk"}
        ``"velocities"``: link-by-link ``{}^iω_i``, ``{}^i\mathbf{V}_i``
        (eqs. 13–16) and the last frame's velocities in {0} (or in
        ``frame``); ``"jacobian"``: ``{}^jJ`` (j = ``frame``, default 0) and
        the most compact one; ``"singularities"``: ``det J`` (or the maximal
        minors) and its conditions; ``"statics"``: joint torques for a
        symbolic tip wrench by ``Jᵀ F`` and by inward propagation; ``"fk"``:
        each step ``{}^{i-1}_iT`` and ``{}^0_NT``.
    frame : int, optional
        The frame of description (velocities, Jacobian, wrench).
    progress : callable, optional
        ``progress(i, n)`` during the propagation.
    steps : bool
        For ``"velocities"``: each propagation step with the rotation
        ``{}^{i}_{i-1}[R]`` and the origin ``{}^{i-1}\mathbf{O}_{i}`` it uses.
    title, author : str, optional
        The document's title (default: robot and topic) and author (default none).
    form : {"auto", "closed", "program"}
        For fk, jacobian, velocities (the last frame's twist) and statics:
        closed forms, or the program form (named intermediates link by
        link, :mod:`symkin.core.program`); ``"auto"`` takes the program form from
        :data:`symkin.model.form.PROGRAM_DOF` joints on (a tilted constant
        rotation counting as two joints) and for decimal angles
        (:func:`symkin.model.form.prefers_program`).
    constants : {"auto", "named", "decimal", "exact"}
        How the chain's constant lengths appear: ``"named"`` as parameters
        ``l_1, l_2, …`` (:func:`symkin.model.constants.name_constants`)
        whose values are listed once in a table; ``"decimal"`` as decimals
        of ``digits`` significant digits (stated in the document; the
        chain's published parameters too); ``"exact"`` as the chain has
        them; ``"auto"`` (default): named for a URDF robot, whose document
        also lists its joints as the file writes them
        (:mod:`symkin.report.urdf_documents`), exact otherwise.
    digits : int
        Significant digits for ``constants="decimal"``.

    References
    ----------
    Ghosal, lecture 19, eqs. 13–18.

    Examples
    --------
    >>> from symkin import robots
    >>> doc = robot_derivation(robots.planar_3r(), steps=True)
    >>> sum(lhs.startswith("{}^{2}_{1}") for lhs, _ in doc.equations)
    1
    """
    from ..model.form import resolve_form

    if what not in WHAT:
        raise InputError(f"--what must be one of {', '.join(WHAT)} here, not {what!r}")
    program = resolve_form(chain, form) == "program"
    if program and what == "singularities":
        if form == "program":
            raise InputError("singularities need the closed-form Jacobian (its determinant); use form='closed'")
        program = False
    if program and steps:
        raise InputError("--steps shows the closed-form propagation; the program form is itself the steps")
    titles = {"velocities": "link velocities", "fk": "forward kinematics", "jacobian": "Jacobian",
              "singularities": "singularities", "statics": "statics"}
    source = chain
    chain, numbers = document_chain(chain, constants, digits)  # a URDF's lengths as l_1, l_2, ... (or decimals)
    doc = Derivation(title if title is not None else f"{display_name(chain.name)}: {titles[what]}", author)
    if numbers is not None:
        doc = DecimalDerivation(doc.title, numbers, author, digits)
    conv = chain.steps[0].dh[0] if chain.steps[0].dh else "general"
    pr = LectureLatexPrinter()
    if not is_urdf(source):
        doc.heading("Denavit-Hartenberg parameters")
        doc.paragraph([f"Convention: {conv} DH. Joint variables: ", *comma_parts(list(chain.coordinates)), "."])
        shown = chain if numbers is None else chain.subs(numbers)  # the table in the numbers of the equations
        doc.paragraph(dh_table_latex(shown), latex=True, plain=dh_table_text(shown), markdown=dh_table_markdown(shown))
    joints_section(doc, source, chain, numbers, digits, constants)  # a URDF's joints as written; named constants' values
    if program:
        _program_sections(doc, chain, what, 0 if frame is None else chain.check_index(frame), progress)
        return doc
    if what == "fk":
        doc.heading("Link transforms")
        for i in range(1, chain.n_frames + 1):
            doc.equation(quantity("T", chain.frame_tex_label(i), chain.frame_tex_label(i - 1)), chain.transform(i, i - 1))
        N = chain.n_frames
        doc.heading("End-effector pose")
        doc.equation(quantity("T", chain.frame_tex_label(N), 0), chain.transform(N))
        return doc
    if what in ("jacobian", "singularities", "statics"):
        chain.link_velocities(progress=progress)
        _jacobian_sections(doc, chain, what, frame)
        return doc
    vel = chain.link_velocities(progress=progress)
    doc.heading(["Outward propagation, each link in its own frame (eqs. 13", Tex("-", "-"), "16)"],
                plain="Outward propagation, each link in its own frame (eqs. 13-16)")
    if steps:
        turns = any(st.joint.rotates for st in chain.steps)      # which of eqs. 13-16 the chain needs
        slides = any(st.joint.translates for st in chain.steps)
        doc.paragraph(["The base is at rest, ", Tex(r"{}^{0}\omega_{0} = {}^{0}\mathbf{V}_{0} = \mathbf{0}",
                                                   "^0 omega_0 = ^0 V_0 = 0"),
                       ", and each link's velocities follow from the previous link's, with ",
                       Tex(r"\hat{\mathbf{Z}} = (0,\ 0,\ 1)^{T}", "Z = (0, 0, 1)^T"),
                       (". Through a rotary joint:" if turns else ". Through a prismatic joint:")])
        if turns:
            doc.display(Tex(r"{}^{i}\omega_{i} = {}^{i}_{i-1}[R]\,{}^{i-1}\omega_{i-1} + \dot{\theta}_{i}\,"
                            r"\hat{\mathbf{Z}}", "omega_i = R omega_(i-1) + theta_dot_i Z"), ref="13")
            doc.display(Tex(r"{}^{i}\mathbf{V}_{i} = {}^{i}_{i-1}[R]\left({}^{i-1}\mathbf{V}_{i-1} + {}^{i-1}"
                            r"\omega_{i-1} \times {}^{i-1}\mathbf{O}_{i}\right)",
                            "V_i = R (V_(i-1) + omega_(i-1) x O_i)"), ref="14")
            if slides:
                doc.paragraph("Through a prismatic joint:")
        if conv == "standard":
            doc.paragraph("In a standard-DH row the joint moves about the previous frame's Z axis and the row's "
                          "constant part follows as one more rigid step; the rotation and origin shown for each "
                          "link are those of its whole step.")
        if slides:
            doc.display(Tex(r"{}^{i}\omega_{i} = {}^{i}_{i-1}[R]\,{}^{i-1}\omega_{i-1}", "omega_i = R omega_(i-1)"),
                        ref="15")
            doc.display(Tex(r"{}^{i}\mathbf{V}_{i} = {}^{i}_{i-1}[R]\left({}^{i-1}\mathbf{V}_{i-1} + {}^{i-1}"
                            r"\omega_{i-1} \times {}^{i-1}\mathbf{O}_{i}\right) + \dot{d}_{i}\,\hat{\mathbf{Z}}",
                            "V_i = R (V_(i-1) + omega_(i-1) x O_i) + d_dot_i Z"), ref="16")
    for e in vel[1:]:
        i = e.frame
        lab, prev = chain.frame_tex_label(i), chain.frame_tex_label(i - 1)
        joint = chain.steps[i - 1].joint
        if steps:
            what_joint = "rotary joint" if joint.rotates else "prismatic joint" if joint.translates else "fixed frame"
            doc.paragraph([f"Link {i}" if lab == str(i) else "Frame ", *([] if lab == str(i) else [_frame(chain, i)]),
                           f" ({what_joint}", *([", ", Tex(pr.doprint(chain.coordinates[_joint_index(chain, i)]),
                                                           str(chain.coordinates[_joint_index(chain, i)]))]
                                                if joint.variable is not None else []), "):"])
            doc.equation(quantity("R", prev, lab), chain.rotation(i, i - 1).T)
            doc.equation(quantity("O", lab, prev), chain.origin(i, i - 1), entries="xyz")
        doc.equation(quantity("omega", lab), e.omega, ref=_ref(chain, i, "omega"), entries="xyz")
        doc.equation(quantity("V", lab), e.v, ref=_ref(chain, i, "V"), entries="xyz")
    N = chain.n_frames
    j = 0 if frame is None else chain.check_index(frame)
    if j != N:
        described = vel.described(N, j)
        doc.heading(["Last frame described in frame ", _frame(chain, j)],
                    plain=f"Last frame described in frame {{{chain.frame_tex_label(j)}}}")
        lab = chain.frame_tex_label(N)
        in_base = j == 0  # the lecture's eqs. 17-18: the last frame's velocities rewritten in {0}
        doc.equation(quantity("omega", lab, chain.frame_tex_label(j)), described.omega, entries="xyz",
                     ref="17" if in_base else None)
        doc.equation(quantity("V", lab, chain.frame_tex_label(j)), described.v, entries="xyz",
                     ref="18" if in_base else None)
    return doc


def _program_sections(doc, chain, what, j, progress):
    from ..kinematics.program_builders import fk_program, statics_program, twist_program

    N = chain.n_frames
    if what == "fk":
        p, lhs = fk_program(chain, j, progress), quantity("T", chain.frame_tex_label(N), chain.frame_tex_label(j))
    elif what == "jacobian":
        p, lhs = chain.jacobian(frame=j, form="program", progress=progress), quantity("J", ref=chain.frame_tex_label(j))
    elif what == "velocities":
        p, lhs = twist_program(chain, j, progress), quantity("twist", chain.frame_tex_label(N), chain.frame_tex_label(j))
    else:
        f, n = tip_wrench(chain)  # f_x ... n_z, unless the robot has parameters of those names
        p, lhs = statics_program(chain, f, n, j, progress), r"\tau"
    topic = {"fk": "End-effector pose", "jacobian": "Geometric Jacobian", "velocities": "Velocity of the last frame",
             "statics": "Joint torques and forces for a tip wrench"}[what]
    doc.heading([f"{topic} in program form, described in frame ", _frame(chain, j)])
    doc.paragraph(["Named intermediate quantities, link by link: the sine and cosine of each joint, the "
                   "entries ", Tex(r"r_{i,jk}", "r_i_jk"), " of ", Tex(r"{}^{0}_{i}[R]", "R_i"), ", the origins ",
                   Tex(r"p_{i}", "p_i"), ", the joint axes ", Tex(r"z_{i}", "z_i"), " and offsets ",
                   Tex(r"\rho_{i}", "rho_i"), f" ({len(p.assignments)} quantities, {p.count_ops()} operations in all),"
                   " then the result in terms of them."])
    p.to_derivation(doc, lhs)


def _joint_index(chain, i):
    """The index in ``chain.coordinates`` of frame ``i``'s joint variable."""
    k = sum(1 for link in chain.steps[:i - 1] if link.joint.variable is not None)
    return min(k, len(chain.coordinates) - 1)


_J_ROWS = Tex(r"[\mathbf{V};\ \omega]", "[V; omega]")


def _jacobian_sections(doc, chain, what, frame):
    from ..kinematics.jacobian import compact_jacobian
    from .singularity_sections import condition_sections

    N = chain.n_frames
    j = 0 if frame is None else chain.check_index(frame)
    if what == "jacobian":
        J = chain.jacobian(frame=j, form="closed")  # this section shows closed forms (auto may take a program)
        doc.heading(["Geometric Jacobian ", _J_ROWS, " of frame ", _frame(chain, N), ", described in frame ",
                     _frame(chain, j)])
        name = quantity("J", ref=chain.frame_tex_label(j))
        doc.equation(name, J.matrix)
        C = compact_jacobian(chain)
        if C.frame != j:
            doc.heading(["The most compact description: frame ", _frame(chain, C.frame)])
            name = quantity("J", ref=chain.frame_tex_label(C.frame))
            doc.equation(name, C.matrix)
        return
    if what == "singularities":
        doc.heading("Singularities in the velocity domain")
        try:
            sing = chain.singularities()
        except ValueError as exc:  # a long redundant chain: too many minors to derive
            doc.paragraph(["Not derived symbolically: ", *_math_words(str(exc).split(": ", 1)[-1]), "."])
            return
        C = compact_jacobian(chain)
        d = sing.determinant if sing.minors is None else sing.minors
        doc.paragraph(["From the Jacobian described in frame ", _frame(chain, C.frame), ": ",
                       *_math_words(sing.description.split("; families through")[0]), "."])
        if isinstance(d, tuple):
            for k, m in enumerate(d, start=1):
                doc.equation(r"\Delta_{%d}" % k, m)
        else:
            doc.equation(r"\det[J]", d)
        if sing.dropped:
            doc.paragraph(["Factors that never vanish (dropped): ",
                           *comma_parts(list(sing.dropped)), "."])
        if sing.untried:
            roots = [p for k, c in enumerate(sing.untried) for p in ([", "] if k else []) + [c.factor, " = 0"]]
            doc.paragraph(["No family was tried through the roots of ", *roots,
                           " (they are not rational multiples of ", sp.pi, ", and an exact proof would take "
                           "minutes): test such configurations numerically."])
        condition_sections(doc, chain, sing)  # design and configurations apart, named from the geometry
        return
    f, n = tip_wrench(chain)  # f_x ... n_z, unless the robot has parameters of those names
    doc.heading(["Joint torques and forces for a wrench ", Tex(r"\mathcal{F} = [\mathbf{f};\ \mathbf{n}]",
                                                               "F = [f; n]"),
                 " at the origin of frame ", _frame(chain, N), ", described in frame ", _frame(chain, j)])
    tj = chain.joint_forces(f, n, frame=j, method="jacobian", form="closed")
    tp = chain.joint_forces(f, n, frame=j, method="propagation")
    doc.paragraph(["By the transpose of the Jacobian, ",
                   Tex(r"\tau = [J]^{T}\,\mathcal{F}", "tau = J^T F"), ":"])
    doc.equation(r"\tau", tj)
    same = trig_equal(tj, tp)
    doc.paragraph(["By inward propagation of forces and moments from the tip"
                   + (" (equal to the above, checked symbolically):" if same else
                      " (it DIFFERS from the above: please report this):")])
    doc.equation(r"\tau", tp)


_WORDS = [  # plain-text phrases of the singular-set descriptions, and their math
    (r"det\(JᵀJ\)", r"\det([J]^{T}[J])"), (r"det\(J Jᵀ\)", r"\det([J][J]^{T})"),
    (r"Σ minors²", r"\sum_{k} \Delta_{k}^{2}"), (r"det J\b", r"\det[J]"),
    (r"\b([0-9]+)x([0-9]+)\b", r"%s \times %s"), (r"\bomega_([xyz])\b", r"\omega_{%s}"), (r"\bv_([xyz])\b", r"v_{%s}"),
]
_WORD = re.compile("|".join(f"(?:{p})" for p, _ in _WORDS))


def _math_words(text):
    r"""Plain text with row names, sizes and determinants as math (``omega_x`` → ``\omega_{x}``).

    Examples
    --------
    >>> from symkin.report.lecture_documents import _math_words
    >>> [p if isinstance(p, str) else p.latex for p in _math_words("det J of rows (v_x, omega_z), 6x6")]
    ['', '\\det[J]', ' of rows (', 'v_{x}', ', ', '\\omega_{z}', '), ', '6 \\times 6', '']
    """
    out, k = [], 0
    for m in _WORD.finditer(text):
        out.append(text[k:m.start()])
        for pat, rep in _WORDS:
            one = re.fullmatch(pat, m.group(0))
            if one:
                out.append(Tex(rep % one.groups(), m.group(0)))
                break
        k = m.end()
    out.append(text[k:])
    return out



def _ref(chain, i, which):
    joint = chain.steps[i - 1].joint
    if joint.rotates:
        return "13" if which == "omega" else "14"
    if joint.translates:
        return "15" if which == "omega" else "16"
    return None


def euler_derivation(seq: str, frame: str = "space", intrinsic: bool = True, steps: bool = False,
                     title: str | None = None, author: str | None = None) -> Derivation:
    r"""Angular velocity of Euler angles ``(α, β, γ)``: ``R``, ``ω``, ``E``, singular set.

    Parameters
    ----------
    seq : str
        One of the 12 sequences (``"ZYZ"``, ``"Z-Y-X"``, ...).
    frame : {"space", "body", "both"}
        ``ω^s`` (eqs. 3-6), ``ω^b`` (eqs. 7-8), or both in one document.
    intrinsic : bool
        Rotations about the moving axes (``R = R_1 R_2 R_3``) or the fixed ones.
    steps : bool
        Show ``Ṙ``, then ``Ṙ Rᵀ`` (or ``Rᵀ Ṙ``) as a skew matrix, before
        reading ``ω`` off it (eq. 3 or 7).
    title, author : str, optional

    References
    ----------
    Ghosal, lecture 19, eqs. 3–8 (Z-Y-Z: eqs. 5, 6, 8).

    Examples
    --------
    >>> from symkin.report.lecture_documents import euler_derivation
    >>> doc = euler_derivation("ZYZ")
    >>> [lhs for lhs, _ in doc.equations][:2]
    ['{}^{A}_{B}[R]', '\\omega^{s}']
    >>> [lhs for lhs, _ in euler_derivation("ZYZ", "both", steps=True).equations][:4]
    ['{}^{A}_{B}[R]', '{}^{A}_{B}[\\dot{R}]', '{}^{A}_{B}[\\Omega]_R', '\\omega^{s}']
    """
    from ..spatial.angular_velocity import Omega_L, Omega_R, euler_rate_matrix, euler_singularities, omega_body, omega_space
    from ..core.coordinates import coordinates, time_derivative
    from ..spatial.rotations import euler, parse_sequence

    axes = "".join(parse_sequence(seq))
    if frame not in ("space", "body", "both"):
        raise InputError(f"frame must be 'space', 'body' or 'both', not {frame!r}")
    a = coordinates("alpha beta gamma")
    R = euler(axes, a, intrinsic)
    lecture = axes == "ZYZ" and intrinsic
    kind = "intrinsic (moving axes)" if intrinsic else "extrinsic (fixed axes)"
    which = {"space": "space-fixed", "body": "body-fixed", "both": "space- and body-fixed"}[frame]
    name = "-".join(axes)
    doc = Derivation(title if title is not None else f"{name} Euler angles: {which} angular velocity", author)
    doc.paragraph([f"Sequence {name}, {kind}, angles ", Tex(r"\alpha, \beta, \gamma", "alpha, beta, gamma"), "."])
    doc.equation("{}^{A}_{B}[R]", R, ref="5" if lecture else None)
    if steps:
        doc.paragraph(["Its time derivative, entry by entry (", Tex(r"\dot{\alpha}, \dot{\beta}, \dot{\gamma}",
                                                                   "alpha_dot, beta_dot, gamma_dot"),
                       " are the rates):"])
        doc.equation(r"{}^{A}_{B}[\dot{R}]", time_derivative(R), plain="^A_B [R_dot]")
    frames = ("space", "body") if frame == "both" else (frame,)
    for f in frames:
        space = f == "space"
        if frame == "both":
            doc.heading("Space-fixed angular velocity" if space else "Body-fixed angular velocity")
        if steps:
            prod = r"[\dot{R}][R]^{T}" if space else r"[R]^{T}[\dot{R}]"
            doc.paragraph(["The product ", Tex(prod, "R_dot R^T" if space else "R^T R_dot"),
                           " is skew-symmetric, with the components of ",
                           Tex(r"\omega^{%s}" % ("s" if space else "b"), "omega^" + ("s" if space else "b")),
                           " in the places eq. %s gives them:" % ("3" if space else "7")])
            Om = (Omega_R if space else Omega_L)(R)
            doc.equation(r"{}^{A}_{B}[\Omega]_%s" % ("R" if space else "L"), getattr(Om, "matrix", Om),
                         ref="3" if space else "7")
        w = (omega_space if space else omega_body)(R)
        doc.equation(r"\omega^{%s}" % ("s" if space else "b"), getattr(w, "matrix", w), entries="xyz",
                     ref=("6" if space else "8") if lecture else None)
        E = euler_rate_matrix(axes, a, f, intrinsic)
        doc.paragraph(["As a linear map of the rates, ", Tex(r"\omega^{%s} = [E_{%s}]\,(\dot{\alpha}, \dot{\beta}, "
                                                            r"\dot{\gamma})^{T}" % (f[0], f[0]),
                                                            f"omega^{f[0]} = E_{f[0]} (alpha_dot, beta_dot, gamma_dot)"),
                       ":"])
        doc.equation("[E_%s]" % f[0], getattr(E, "matrix", E))
    if frame == "both":
        doc.paragraph(["The two are related by ", Tex(r"\omega^{s} = [R]\,\omega^{b}", "omega^s = R omega^b"),
                       " (eq. 10)."])
    sing = euler_singularities(axes, a, intrinsic)
    doc.heading(["Singular set of ", Tex("[E]", "E")], plain="Singular set of E")
    doc.paragraph(["The rates cannot be found from ", Tex(r"\omega", "omega"), " where ",
                   Tex(r"\det[E] = 0", "det E = 0"), ":"])
    for s in sing:
        doc.condition(s)
    return doc
