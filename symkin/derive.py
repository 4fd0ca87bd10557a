r"""Ready-made derivations: a robot's FK and velocities, Euler-angle rates.

These build :class:`symkin.Derivation` documents -- what ``symkin derive``
prints or writes -- from the lower layers; a notebook can call them too.

Examples
--------
>>> from symkin import robots
>>> from symkin.derive import robot_derivation
>>> doc = robot_derivation(robots.planar_3r(), "velocities")
>>> len(doc.equations)
10
"""

from __future__ import annotations

from collections.abc import Callable

import sympy as sp

from .document import Derivation
from .printing import LectureLatexPrinter, escape_text, latex, quantity

__all__ = ["robot_derivation", "euler_derivation", "dh_table_latex", "dh_table_text", "WHAT"]

#: What ``robot_derivation`` can derive.
WHAT = ("velocities", "jacobian", "singularities", "statics", "fk")


def dh_table_latex(chain) -> str:
    r"""The chain's DH table as a LaTeX ``tabular`` (in lecture notation).

    Frame names come from the robot file: they are escaped (:func:`symkin.printing.escape_text`).

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.derive import dh_table_latex
    >>> print(dh_table_latex(robots.planar_2r()).splitlines()[2])
    $i$ & $\alpha_{i-1}$ & $a_{i-1}$ & $d_i$ & $\theta_i$ & joint \\ \hline
    """
    p = LectureLatexPrinter(compact=False)
    conv = chain.links[0].dh[0] if chain.links and chain.links[0].dh else None
    if conv == "standard":
        cols = [r"$\theta_i$", r"$d_i$", r"$a_i$", r"$\alpha_i$"]
        order = (4, 3, 2, 1)
    else:
        cols = [r"$\alpha_{i-1}$", r"$a_{i-1}$", r"$d_i$", r"$\theta_i$"]
        order = (1, 2, 3, 4)
    lines = [r"\begin{tabular}{c|cccc|c}", r"\hline", "$i$ & " + " & ".join(cols) + r" & joint \\ \hline"]
    for i, link in enumerate(chain.links, start=1):
        label = escape_text(link.name) if link.name else str(i)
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
    >>> from symkin.derive import dh_table_text
    >>> print(dh_table_text(robots.planar_2r()))
    i      alpha_{i-1}  a_{i-1}  d_i  theta_i  joint
    1      0            0        0    theta_1  R
    2      0            l_1      0    theta_2  R
    Tool   0            l_2      0    0        fixed
    """
    conv = chain.links[0].dh[0] if chain.links and chain.links[0].dh else None
    if conv == "standard":
        head, order = ["theta_i", "d_i", "a_i", "alpha_i"], (4, 3, 2, 1)
    else:
        head, order = ["alpha_{i-1}", "a_{i-1}", "d_i", "theta_i"], (1, 2, 3, 4)
    rows = [["i"] + head + ["joint"]]
    for i, link in enumerate(chain.links, start=1):
        label = link.name or str(i)
        vals = [sp.sstr(link.dh[k]) for k in order] if link.dh else ["(general)", "", "", ""]
        rows.append([label] + vals + [link.kind])
    widths = [max(len(r[c]) for r in rows) for c in range(len(rows[0]))]
    widths[0] = max(widths[0], 5)
    return "\n".join("  ".join(x.ljust(w) for x, w in zip(r, widths)).rstrip() for r in rows)


def robot_derivation(chain, what: str = "velocities", frame: int | None = None,
                     progress: Callable | None = None) -> Derivation:
    r"""A derivation document for a chain.

    Parameters
    ----------
    chain : SerialChain
    what : {"velocities", "jacobian", "singularities", "statics", "fk"}
        ``"velocities"``: link-by-link ``{}^iω_i``, ``{}^i\mathbf{V}_i``
        (eqs. 13–16) and the last frame's velocities in {0} (or in
        ``frame``); ``"jacobian"``: ``{}^jJ`` (j = ``frame``, default 0) and
        the most compact one; ``"singularities"``: factored ``det J`` and
        its conditions; ``"statics"``: joint torques for a symbolic tip
        wrench by ``Jᵀ F`` and by inward propagation; ``"fk"``: each step
        ``{}^{i-1}_iT`` and ``{}^0_NT``.
    frame : int, optional
        The frame of description (velocities, Jacobian, wrench).
    progress : callable, optional
        ``progress(i, n)`` during the propagation.

    References
    ----------
    Ghosal, lecture 19, eqs. 13–18.
    """
    if what not in WHAT:
        raise ValueError(f"--what must be one of {', '.join(WHAT)} here, not {what!r}")
    titles = {"velocities": "link velocities", "fk": "forward kinematics", "jacobian": "Jacobian",
              "singularities": "singularities", "statics": "statics"}
    doc = Derivation(f"{chain.name}: {titles[what]}")
    doc.heading("Denavit-Hartenberg parameters")
    conv = chain.links[0].dh[0] if chain.links[0].dh else "general"
    pr = LectureLatexPrinter()
    doc.paragraph(f"Convention: {escape_text(str(conv))} DH. Joint variables: "
                  + ", ".join(f"${pr.doprint(q)}$" for q in chain.coordinates) + ".", latex=True,
                  plain=f"Convention: {conv} DH. Joint variables: {', '.join(str(q) for q in chain.coordinates)}.")
    doc.paragraph(dh_table_latex(chain), latex=True, plain=dh_table_text(chain))
    if what == "fk":
        doc.heading("Link transforms")
        for i in range(1, chain.n_frames + 1):
            doc.equation(quantity("T", chain.frame_label(i), chain.frame_label(i - 1)), chain.transform(i, i - 1))
        N = chain.n_frames
        doc.heading("End-effector pose")
        doc.equation(quantity("T", chain.frame_label(N), 0), chain.transform(N))
        return doc
    if what in ("jacobian", "singularities", "statics"):
        chain.link_velocities(progress=progress)
        _jacobian_sections(doc, chain, what, frame)
        return doc
    vel = chain.link_velocities(progress=progress)
    doc.heading("Outward propagation, each link in its own frame (eqs. 13-16)")
    for e in vel[1:]:
        lab = chain.frame_label(e.frame)
        doc.equation(quantity("omega", lab), e.omega, note=_note(chain, e.frame, "omega"))
        doc.equation(quantity("V", lab), e.v, note=_note(chain, e.frame, "V"))
    N = chain.n_frames
    j = 0 if frame is None else chain._check_index(frame)
    if j != N:
        described = vel.in_frame(j)[N]
        doc.heading(f"Last frame described in frame {{{chain.frame_label(j)}}}")
        lab = chain.frame_label(N)
        doc.equation(quantity("omega", lab, chain.frame_label(j)), described.omega)
        doc.equation(quantity("V", lab, chain.frame_label(j)), described.v)
    return doc


def _jacobian_sections(doc, chain, what, frame):
    from .jacobians import compact_jacobian
    from .simplification import count_ops_cse, trig_equal

    N = chain.n_frames
    j = 0 if frame is None else chain._check_index(frame)
    if what == "jacobian":
        J = chain.jacobian(frame=j)
        doc.heading(f"Geometric Jacobian [V; omega] of frame {chain.frame_label(N)}, described in frame {chain.frame_label(j)}")
        doc.equation(quantity("J", ref=chain.frame_label(j)), J.matrix, note=f"{count_ops_cse(J.matrix)} ops after CSE")
        C = compact_jacobian(chain)
        if C.frame != j:
            doc.heading(f"The most compact description: frame {chain.frame_label(C.frame)}")
            doc.equation(quantity("J", ref=chain.frame_label(C.frame)), C.matrix,
                         note=f"{count_ops_cse(C.matrix)} ops after CSE")
        return
    if what == "singularities":
        C = compact_jacobian(chain)
        sing = chain.singularities()
        d = sing.determinant if sing.minors is None else sing.minors
        doc.heading("Singularities in the velocity domain")
        doc.paragraph(f"From the Jacobian described in frame {chain.frame_label(C.frame)}: {sing.description}.")
        if isinstance(d, tuple):
            for k, m in enumerate(d, start=1):
                doc.equation(r"\Delta_{%d}" % k, m)
        else:
            doc.equation(r"\det[J]", d)
        if sing.dropped:
            doc.paragraph("Factors that never vanish (dropped): " + ", ".join(sp.sstr(f) for f in sing.dropped) + ".")
        for s in sing:
            if hasattr(s, "factor"):
                doc.equation(LectureLatexPrinter().doprint(s.factor), sp.S.Zero, plain=sp.sstr(s.factor),
                             note=None if s.values is None else f"{s.variables[0]} in {sp.sstr(s.values)}")
            else:
                doc.paragraph("$%s$" % s.latex(), latex=True, plain=str(s))
        if not sing.exact:
            doc.paragraph("These families are singular (each proved: every minor vanishes on it); "
                          "the whole singular set is where all the minors vanish together.")
        return
    f = sp.Matrix(sp.symbols("f_x f_y f_z", real=True))
    n = sp.Matrix(sp.symbols("n_x n_y n_z", real=True))
    lab = chain.frame_label(j)
    doc.heading(f"Joint torques and forces for a wrench [f; n] at the origin of frame {chain.frame_label(N)}, "
                f"described in frame {lab}")
    tj = chain.joint_forces(f, n, frame=j, method="jacobian")
    tp = chain.joint_forces(f, n, frame=j, method="propagation")
    doc.equation(r"\tau", tj, note="tau = J^T F")
    same = trig_equal(tj, tp)
    doc.equation(r"\tau", tp, note="inward propagation" + (" (equal)" if same else " (DIFFERS)"))


def _note(chain, i, which):
    kind = chain.links[i - 1].kind
    if kind == "R":
        return "eq. 13" if which == "omega" else "eq. 14"
    if kind == "P":
        return "eq. 15" if which == "omega" else "eq. 16"
    return "fixed"


def euler_derivation(seq: str, frame: str = "space", intrinsic: bool = True) -> Derivation:
    r"""Angular velocity of Euler angles ``(α, β, γ)``: ``R``, ``ω``, ``E``, singular set.

    References
    ----------
    Ghosal, lecture 19, eqs. 5–8 (Z-Y-Z).

    Examples
    --------
    >>> from symkin.derive import euler_derivation
    >>> doc = euler_derivation("ZYZ")
    >>> [lhs for lhs, _ in doc.equations][:2]
    ['{}^{A}_{B}[R]', '\\omega^{s}']
    """
    from .angular import euler_rate_matrix, euler_singularities, omega_body, omega_space
    from .coords import coordinates
    from .rotation import euler, parse_sequence

    axes = "".join(parse_sequence(seq))
    if frame not in ("space", "body"):
        raise ValueError(f"frame must be 'space' or 'body', not {frame!r}")
    a = coordinates("alpha beta gamma")
    R = euler(axes, a, intrinsic)
    kind = "intrinsic (moving axes)" if intrinsic else "extrinsic (fixed axes)"
    doc = Derivation(f"{'-'.join(axes)} Euler angles: {'space' if frame == 'space' else 'body'}-fixed angular velocity")
    doc.paragraph(f"Sequence {'-'.join(axes)}, {kind}, angles alpha, beta, gamma.")
    doc.equation("{}^{A}_{B}[R]", R, note="eq. 5" if axes == "ZYZ" and intrinsic else None)
    if frame == "space":
        w = omega_space(R)
        doc.equation(r"\omega^{s}", w, note="eq. 6" if axes == "ZYZ" and intrinsic else None)
        doc.equation("[E_s]", euler_rate_matrix(axes, a, "space", intrinsic))
    else:
        w = omega_body(R)
        doc.equation(r"\omega^{b}", w, note="eq. 8" if axes == "ZYZ" and intrinsic else None)
        doc.equation("[E_b]", euler_rate_matrix(axes, a, "body", intrinsic))
    sing = euler_singularities(axes, a, intrinsic)
    doc.heading("Singular set of E")
    for s in sing:
        doc.equation(r"\det[E] = 0 \Leftrightarrow " + latex(s.factor, compact=False), sp.S.Zero,
                     note=f"{s.variables[0]} in {sp.sstr(s.values)}" if s.values is not None else None)
    return doc
