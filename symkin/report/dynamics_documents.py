r"""The dynamics document: ``τ = M(q) q̈ + C(q, q̇) q̇ + g(q)`` of a chain, by Lagrange or by Newton–Euler.

:func:`dynamics_derivation` builds a :class:`symkin.Derivation` -- what
``symkin derive ROBOT --what dynamics`` prints or writes -- in the lecture's
notation (``c_{1}``, ``s_{23}``, ``\dot{\theta}_{1}``), fitted to the page
like the velocity documents. The Lagrange route is the one to teach from:
the energies ``T`` and ``U``, each entry of ``M``, the Christoffel symbols
that are not zero, ``C`` and ``g``. The Newton–Euler route gives ``τ``;
with ``steps=True`` each frame's ``{}^{i}\omega_{i}``,
``{}^{i}\dot{\omega}_{i}``, ``{}^{i}\dot{\mathbf{V}}_{i}`` outward, then
each body's inertial wrench and ``{}^{i}\mathbf{f}_{i}``,
``{}^{i}\mathbf{n}_{i}`` inward, as the lecture prints the velocities link
by link. A chain whose dynamics take the program form
(:func:`symkin.dynamics.equations.dynamics_form`) is printed as the
program's named intermediates.

References
----------
Ghosal, lecture 19, eqs. 13–16 (the outward propagation) and eq. 20;
M. W. Spong, S. Hutchinson and M. Vidyasagar, *Robot Modeling and
Control* (2006), §7.3–7.4 (eqs. 7.49–7.61: the Lagrange route; §7.4.1 the
planar 2R arm); J. J. Craig, *Introduction to Robotics*, §6.5 (eqs.
6.45–6.53: the Newton–Euler recursion).

Examples
--------
>>> from symkin import robots
>>> from symkin.report.dynamics_documents import dynamics_derivation
>>> doc = dynamics_derivation(robots.planar_2r().with_inertia("symbolic"))
>>> [lhs for lhs, _ in doc.equations][-2:]
['\\mathbf{C}(\\mathbf{q}, \\dot{\\mathbf{q}})', '\\mathbf{g}(\\mathbf{q})']
"""

from __future__ import annotations

import sympy as sp

from .document import Derivation, Tex, comma_parts
from .lecture_documents import dh_table_latex, dh_table_markdown, dh_table_text
from .urdf_documents import is_urdf, joints_section
from ..core.latex import quantity
from ..core.simplification import simplify_with, trig_equal
from ..dynamics.equations import (christoffel_symbols, coriolis_matrix, dynamics_form, gravity_torques,
                                  inverse_dynamics, kinetic_energy, mass_matrix, potential_energy)
from ..dynamics.recursion import newton_euler, require_inertia
from ..errors import InputError
from ..robots.serial import display_name

__all__ = ["dynamics_derivation", "base_parameters_derivation", "ROUTES"]

#: The routes :func:`dynamics_derivation` can take.
ROUTES = ("lagrange", "newton-euler", "both")

_EOM = Tex(r"\boldsymbol{\tau} = \mathbf{M}(\mathbf{q})\,\ddot{\mathbf{q}} + \mathbf{C}(\mathbf{q}, "
           r"\dot{\mathbf{q}})\,\dot{\mathbf{q}} + \mathbf{g}(\mathbf{q})", "tau = M(q) q_ddot + C(q, q_dot) q_dot + g(q)")


def _index(*ks, n) -> str:
    """``12`` (up to 9 joints) or ``1,12`` (more): the subscripts of ``M_{ij}``, ``c_{ijk}``."""
    return ("," if n > 9 else "").join(str(k + 1) for k in ks)


def _label(chain, i) -> str:
    return chain.frame_tex_label(i)


def _geometry(doc, chain) -> None:
    """The chain's joints: a URDF's as the file writes them (in the decimals of the equations), else its DH table."""
    if is_urdf(chain):
        joints_section(doc, chain, chain, None, constants="exact")
        return
    conv = chain.steps[0].dh[0] if chain.steps[0].dh else "general"
    doc.heading("Denavit-Hartenberg parameters")
    doc.paragraph([f"Convention: {conv} DH. Joint variables: ", *comma_parts(list(chain.coordinates)), "."])
    doc.paragraph(dh_table_latex(chain), latex=True, plain=dh_table_text(chain), markdown=dh_table_markdown(chain))


def _parameters(doc, chain, bodies) -> None:
    """Each body's mass, centre of mass and inertia about it (components in its frame), and gravity."""
    doc.heading("Inertial parameters")
    doc.paragraph(["Body ", Tex("i", "i"), " is rigidly attached to frame ", Tex(r"\{i\}", "{i}"), ": its mass ",
                   Tex("m_{i}", "m_i"), ", the centre of mass ", Tex(r"{}^{i}\mathbf{c}_{i}", "^i c_i"),
                   " and the inertia tensor ", Tex(r"{}^{C_{i}}I_{i}", "^Ci I_i"),
                   " about it, both with components in ", Tex(r"\{i\}", "{i}"), " (for standard parameters, the "
                   "first moment ", Tex(r"\mathbf{h}_{i} = m_{i}\,{}^{i}\mathbf{c}_{i}", "h_i = m_i c_i"),
                   " and the inertia ", Tex(r"{}^{i}I_{i}", "^i I_i"), " about ", Tex("O_{i}", "O_i"), ")."])
    for i, b in enumerate(bodies, start=1):
        if b is None or b.is_massless:
            continue
        lab = _label(chain, i)
        if str(b.mass) != f"m_{lab}":
            doc.equation(f"m_{{{lab}}}", b.mass, numbered=False, plain=f"m_{lab}")
        if any(sp.denom(sp.together(e)).free_symbols for e in b.com):  # standard parameters: h and J about O_i
            doc.equation(r"\mathbf{h}_{%s}" % lab, b.first_moment, entries="xyz", numbered=False, plain=f"h_{lab}")
            doc.equation(r"{}^{%s}I_{%s}" % (lab, lab), b.origin_inertia, numbered=False, plain=f"^{lab} I_{lab}")
            continue
        doc.equation(r"{}^{%s}\mathbf{c}_{%s}" % (lab, lab), b.com, entries="xyz", numbered=False)
        doc.equation(r"{}^{C_{%s}}I_{%s}" % (lab, lab), b.inertia, numbered=False, plain=f"^C{lab} I_{lab}")
    doc.paragraph(["Gravity, in ", Tex(r"\{0\}", "{0}"), ":"])
    doc.equation(r"\mathbf{g}_{0}", chain.gravity_vector(), entries="xyz", numbered=False)
    used = set(chain.gravity_vector().free_symbols)
    for b in bodies:
        if b is not None:
            used |= sp.Matrix([b.mass, *b.com, *b.inertia]).free_symbols
    values = [sp.Eq(k, v, evaluate=False) for k, v in sorted(chain.parameters.items(), key=lambda kv: str(kv[0]))
              if k in used]
    if values:
        doc.paragraph(["Values of these parameters: ", *comma_parts(values), "."],
                      plain="Values of these parameters: " + ", ".join(f"{e.lhs} = {e.rhs}" for e in values) + ".")


def _lagrange(doc, chain) -> None:
    n = chain.dof
    doc.heading("Lagrange's equations")
    doc.paragraph(["With the kinetic energy ", Tex(r"T = \tfrac{1}{2}\,\dot{\mathbf{q}}^{T}\mathbf{M}(\mathbf{q})"
                                                   r"\,\dot{\mathbf{q}}", "T = q_dot^T M q_dot / 2"),
                   " and the potential energy ", Tex("U(\\mathbf{q})", "U(q)"), ", the equations of motion are ",
                   _EOM, "."])
    doc.equation("T", kinetic_energy(chain)[0])
    doc.equation("U", potential_energy(chain)[0])
    doc.heading("Mass matrix")
    doc.paragraph(["The entries ", Tex("M_{ij} = M_{ji}", "M_ij = M_ji"), " of the symmetric mass matrix:"])
    M = mass_matrix(chain, form="closed").matrix
    for i in range(n):
        for j in range(i, n):
            doc.equation(f"M_{{{_index(i, j, n=n)}}}", M[i, j])
    doc.heading("Christoffel symbols")
    doc.paragraph(["Those of the first kind, ", Tex(r"c_{ijk} = \tfrac{1}{2}\left(\frac{\partial M_{kj}}{\partial q_{i}}"
                                                    r" + \frac{\partial M_{ki}}{\partial q_{j}} - \frac{\partial "
                                                    r"M_{ij}}{\partial q_{k}}\right) = c_{jik}",
                                                    "c_ijk = (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k)/2"),
                   ", that are not zero (", Tex(r"i \le j", "i <= j"), "):"])
    c = christoffel_symbols(chain)
    shown = 0
    for k in range(n):
        for i in range(n):
            for j in range(i, n):
                if c[k, i, j] != 0:
                    doc.equation(f"c_{{{_index(i, j, k, n=n)}}}", c[k, i, j])
                    shown += 1
    if not shown:
        doc.paragraph("All are zero: the mass matrix is constant.")
    doc.heading("Coriolis and centrifugal terms, gravity")
    doc.paragraph(["With ", Tex(r"C_{kj} = \sum_{i} c_{ijk}\,\dot{q}_{i}", "C_kj = sum_i c_ijk q_dot_i"),
                   ", the matrix ", Tex(r"\dot{\mathbf{M}} - 2\mathbf{C}", "M_dot - 2C"),
                   " is skew-symmetric; ", Tex(r"g_{k} = \partial U / \partial q_{k}", "g_k = dU/dq_k"), "."])
    C, g = coriolis_matrix(chain, form="closed"), gravity_torques(chain, form="closed")
    doc.equation(C.latex_label(), C.matrix, plain="C(q, q_dot)")
    doc.equation(g.latex_label(), g.matrix, plain="g(q)")


class _Recorder:
    """The ``name`` hook of :func:`symkin.dynamics.recursion.newton_euler` that simplifies and keeps each vector."""

    def __init__(self, chain):
        self.simplifier = chain.simplifier
        self.seen: dict = {}

    def __call__(self, v, hint):
        v = sp.ImmutableMatrix(simplify_with(self.simplifier, sp.ImmutableMatrix(v)))
        self.seen[hint] = v
        return v


def _newton_euler(doc, chain, steps, progress) -> sp.ImmutableMatrix:
    """The recursion's τ, the closed form of :func:`inverse_dynamics`, and with ``steps`` the vectors it was built from."""
    doc.heading(["Recursive Newton", Tex("-", "-"), "Euler algorithm"], plain="Recursive Newton-Euler algorithm")
    tau = inverse_dynamics(chain, form="closed", friction=False, progress=progress).matrix
    if not steps:
        doc.paragraph(["Velocities and accelerations outward from the base, forces and moments inward from "
                       "the tip; the joint efforts:"])
        doc.equation(r"\boldsymbol{\tau}", tau, plain="tau")
        return tau
    rec = _Recorder(chain)
    qd = {q: q.rate for q in chain.coordinates}
    qdd = {q: q.rate.rate for q in chain.coordinates}
    newton_euler(chain, qd, qdd, chain.gravity_vector(), rec)
    doc.paragraph(["Outward, from the base at rest: the lecture's propagation of ", Tex(r"\omega", "omega"),
                   " (eqs. 13, 15) differentiated once. Gravity enters as an upward acceleration of the base, ",
                   Tex(r"{}^{0}\dot{\mathbf{V}}_{0} = -\mathbf{g}_{0}", "^0 V_dot_0 = -g_0"), ", so ",
                   Tex(r"{}^{i}\dot{\mathbf{V}}_{i}", "^i V_dot_i"), " (the acceleration of the origin ",
                   Tex(r"O_{i}", "O_i"), ") includes it. Through a rotary joint:"])
    doc.display(Tex(r"{}^{i}\dot{\omega}_{i} = {}^{i}_{i-1}[R]\,{}^{i-1}\dot{\omega}_{i-1} + {}^{i}\omega_{i} \times "
                    r"\dot{\theta}_{i}\hat{\mathbf{Z}} + \ddot{\theta}_{i}\hat{\mathbf{Z}}",
                    "omega_dot_i = R omega_dot_(i-1) + omega_i x theta_dot_i Z + theta_ddot_i Z"))
    doc.display(Tex(r"{}^{i}\dot{\mathbf{V}}_{i} = {}^{i}_{i-1}[R]\left({}^{i-1}\dot{\mathbf{V}}_{i-1} + "
                    r"{}^{i-1}\dot{\omega}_{i-1} \times {}^{i-1}\mathbf{O}_{i} + {}^{i-1}\omega_{i-1} \times "
                    r"({}^{i-1}\omega_{i-1} \times {}^{i-1}\mathbf{O}_{i})\right)",
                    "V_dot_i = R (V_dot_(i-1) + omega_dot x O_i + omega x (omega x O_i))"))
    N = chain.n_frames
    for i in range(1, N + 1):
        lab = _label(chain, i)
        doc.paragraph([f"Frame {i}:" if lab == str(i) else "Frame ", *([] if lab == str(i) else
                                                                      [Tex(r"\{%s\}:" % lab, f"{{{lab}}}:")])])
        joint = chain.steps[i - 1].joint
        ref = "13" if joint.rotates else "15" if joint.translates else None
        doc.equation(quantity("omega", lab), rec.seen[f"w_{i}"], entries="xyz", ref=ref)
        doc.equation(quantity("omega_dot", lab), rec.seen[f"wd_{i}"], entries="xyz", plain=f"^{lab} omega_dot_{lab}")
        doc.equation(quantity("V_dot", lab), rec.seen[f"a_{i}"], entries="xyz", plain=f"^{lab} V_dot_{lab}")
    doc.paragraph(["Each body's inertial force and moment about its frame's origin, with the first moment ",
                   Tex(r"\mathbf{h}_{i} = m_{i}\,{}^{i}\mathbf{c}_{i}", "h_i = m_i c_i"), " and the inertia ",
                   Tex(r"{}^{i}I_{i}", "I_i"), " about ", Tex("O_{i}", "O_i"), ":"])
    doc.display(Tex(r"{}^{i}\mathbf{F}_{i} = m_{i}\,{}^{i}\dot{\mathbf{V}}_{i} + {}^{i}\dot{\omega}_{i} \times "
                    r"\mathbf{h}_{i} + {}^{i}\omega_{i} \times ({}^{i}\omega_{i} \times \mathbf{h}_{i}), \quad "
                    r"{}^{i}\mathbf{N}_{i} = {}^{i}I_{i}\,{}^{i}\dot{\omega}_{i} + {}^{i}\omega_{i} \times "
                    r"({}^{i}I_{i}\,{}^{i}\omega_{i}) + \mathbf{h}_{i} \times {}^{i}\dot{\mathbf{V}}_{i}",
                    "F_i = m_i a_i + wd x h + w x (w x h), N_i = I wd + w x (I w) + h x a"))
    doc.paragraph(["Inward, from the tip: the force and moment link ", Tex("i-1", "i-1"), " exerts on link ",
                   Tex("i", "i"), " at ", Tex("O_{i}", "O_i"), " (the statics of eq. 20 with the inertial "
                   "wrenches added), and the joint's share ",
                   Tex(r"\tau_{i} = {}^{i}\mathbf{n}_{i} \cdot \hat{\mathbf{Z}}", "tau_i = n_i . Z"),
                   " (a prismatic joint: ", Tex(r"{}^{i}\mathbf{f}_{i} \cdot \hat{\mathbf{Z}}", "f_i . Z"), "):"])
    doc.display(Tex(r"{}^{i}\mathbf{f}_{i} = {}^{i}\mathbf{F}_{i} + {}^{i}_{i+1}[R]\,{}^{i+1}\mathbf{f}_{i+1}, \quad "
                    r"{}^{i}\mathbf{n}_{i} = {}^{i}\mathbf{N}_{i} + {}^{i}_{i+1}[R]\,{}^{i+1}\mathbf{n}_{i+1} + "
                    r"{}^{i}\mathbf{O}_{i+1} \times {}^{i}_{i+1}[R]\,{}^{i+1}\mathbf{f}_{i+1}",
                    "f_i = F_i + R f_(i+1), n_i = N_i + R n_(i+1) + O_(i+1) x R f_(i+1)"), ref="20")
    for i in range(N, 0, -1):
        lab = _label(chain, i)
        if f"F_{i}" in rec.seen:
            doc.equation(r"{}^{%s}\mathbf{F}_{%s}" % (lab, lab), rec.seen[f"F_{i}"], entries="xyz")
            doc.equation(r"{}^{%s}\mathbf{N}_{%s}" % (lab, lab), rec.seen[f"N_{i}"], entries="xyz")
        if f"f_{i}" in rec.seen:
            doc.equation(r"{}^{%s}\mathbf{f}_{%s}" % (lab, lab), rec.seen[f"f_{i}"], entries="xyz")
            doc.equation(r"{}^{%s}\mathbf{n}_{%s}" % (lab, lab), rec.seen[f"n_{i}"], entries="xyz")
    doc.paragraph("The joint efforts:")
    doc.equation(r"\boldsymbol{\tau}", tau, plain="tau")
    return tau


def _program(doc, chain, progress) -> None:
    p = inverse_dynamics(chain, form="program", friction=False, progress=progress)
    doc.heading("Inverse dynamics in program form")
    doc.paragraph(["The recursive Newton", Tex("-", "-"), "Euler algorithm as named intermediate quantities, frame "
                   "by frame (", f"{len(p.assignments)} quantities, {p.count_ops()} operations in all), then the "
                   "joint efforts ", _EOM, " in terms of them."])
    p.to_derivation(doc, r"\tau")


def dynamics_derivation(chain, steps: bool = False, route: str = "lagrange", title: str | None = None,
                        author: str | None = None, form: str = "auto", progress=None) -> Derivation:
    r"""A document of a chain's equations of motion ``τ = M(q) q̈ + C(q, q̇) q̇ + g(q)``.

    Parameters
    ----------
    chain : SerialChain
        With inertial parameters (:meth:`~symkin.model.chain_model.ChainModel.with_inertia`,
        a URDF's ``<inertial>``, a TOML file's row keys ``mass``, ``com``, ``inertia``).
    steps : bool
        For the Newton–Euler route: each frame's ``{}^{i}\omega_{i}``,
        ``{}^{i}\dot{\omega}_{i}``, ``{}^{i}\dot{\mathbf{V}}_{i}`` outward,
        each body's ``F``, ``N`` and ``{}^{i}\mathbf{f}_{i}``,
        ``{}^{i}\mathbf{n}_{i}`` inward.
    route : {"lagrange", "newton-euler", "both"}
        ``"lagrange"``: ``T``, ``U``, each ``M_{ij}``, the nonzero
        Christoffel symbols ``c_{ijk}``, ``C`` and ``g``;
        ``"newton-euler"``: ``τ`` by the recursion; ``"both"``: both, and
        whether they agree (checked symbolically).
    title, author : str, optional
        Default title: the robot and "dynamics"; default no author.
    form : {"auto", "closed", "program"}
        :func:`symkin.dynamics.equations.dynamics_form`: a program (long
        chains) is printed as its named intermediates, whatever the route.
    progress : callable, optional
        ``progress(i, n)`` while a program is built.

    Returns
    -------
    Derivation

    Raises
    ------
    InputError
        For an unknown route.
    InertiaError
        For a chain without inertial parameters (the message says how to add them).

    References
    ----------
    Ghosal, lecture 19, eqs. 13–16 and 20; Spong, Hutchinson and
    Vidyasagar, *Robot Modeling and Control*, §7.3–7.4.1; Craig, eqs. 6.45–6.53.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.report.dynamics_documents import dynamics_derivation
    >>> arm = robots.planar_2r().with_inertia("symbolic", gravity=(0, 0, 0))
    >>> doc = dynamics_derivation(arm, steps=True, route="newton-euler")
    >>> sum(lhs.startswith(r"{}^{2}\mathbf{n}") for lhs, _ in doc.equations)
    1
    >>> "agree" in dynamics_derivation(arm, route="both").to_text()
    True
    """
    if route not in ROUTES:
        raise InputError(f"route must be one of {', '.join(repr(r) for r in ROUTES)}, not {route!r}")
    bodies = require_inertia(chain, "its dynamics document")
    program = dynamics_form(chain, form) == "program"
    if program and steps:
        raise InputError("--steps shows the closed-form recursion; the program form is itself the steps")
    doc = Derivation(title if title is not None else f"{display_name(chain.name)}: dynamics", author)
    _geometry(doc, chain)
    _parameters(doc, chain, bodies)
    if program:
        _program(doc, chain, progress)
        return doc
    if route in ("lagrange", "both"):
        _lagrange(doc, chain)
    if route in ("newton-euler", "both"):
        tau = _newton_euler(doc, chain, steps, progress)
        if route == "both":
            qd = sp.Matrix(chain.rates)
            qdd = sp.Matrix([q.rate.rate for q in chain.coordinates])
            lag = (mass_matrix(chain, form="closed").matrix * qdd + coriolis_matrix(chain, form="closed").matrix * qd
                   + gravity_torques(chain, form="closed").matrix)
            same = trig_equal(sp.ImmutableMatrix(lag), tau)
            doc.paragraph(["The two routes agree: ", _EOM, " (checked symbolically)." if same else
                           " DIFFERS from the recursion's efforts: please report this."],
                          plain="The two routes agree (checked symbolically)." if same else
                          "The two routes DIFFER: please report this.")
    return doc


def base_parameters_derivation(chain, friction: bool = False, armature: bool = False, method: str = "auto",
                               title: str | None = None, author: str | None = None) -> Derivation:
    r"""A document of a chain's base inertial parameters ``π_b = K π``, regrouped, in the lecture's notation.

    The standard parameters of each joint frame (Khalil's ``XX_j … M_j``),
    then each base parameter that regroups others (``ZZ_{1R} = ZZ_{1} +
    YY_{2} + …``), the unchanged ones listed, and the count against the
    numeric rank of the regressor (:func:`symkin.dynamics.base_parameters.base_parameters`).

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.report.dynamics_documents import base_parameters_derivation
    >>> doc = base_parameters_derivation(robots.planar_2r())
    >>> [lhs for lhs, _ in doc.equations]
    ['ZZ_{1R}']
    >>> "4 base parameters" in doc.to_text()
    True

    References
    ----------
    Khalil and Bennis (1995); Khalil and Dombre, §9.8 and ch. 12 (the identification model ``τ = Y_b π_b``).
    """
    from ..dynamics.base_parameters import base_parameters, latex_name

    bp = base_parameters(chain, method=method, friction=friction, armature=armature)
    doc = Derivation(title if title is not None else f"{display_name(chain.name)}: base inertial parameters", author)
    _geometry(doc, chain)
    doc.heading("Standard parameters")
    doc.paragraph(["The efforts are linear in the standard parameters of each joint frame ", Tex("j", "j"),
                   " (about its origin, components in its axes): ",
                   Tex(r"\boldsymbol{\tau} = \mathbf{Y}(\mathbf{q}, \dot{\mathbf{q}}, \ddot{\mathbf{q}})\,"
                       r"\boldsymbol{\pi}", "tau = Y(q, q_dot, q_ddot) pi"),
                   f", with {len(bp.standard)} parameters ",
                   Tex(r"XX_{j}, XY_{j}, XZ_{j}, YY_{j}, YZ_{j}, ZZ_{j}, MX_{j}, MY_{j}, MZ_{j}, M_{j}",
                       "XX_j, XY_j, XZ_j, YY_j, YZ_j, ZZ_j, MX_j, MY_j, MZ_j, M_j"),
                   *([" and the drives' ", Tex("Ia_{j}", "Ia_j")] if armature else []),
                   *([", ", Tex("Fv_{j}, Fc_{j}", "Fv_j, Fc_j")] if friction else []), "."])
    doc.heading("Base parameters")
    how = ("the regrouping rules of Khalil and Bennis" if bp.method == "rules"
           else "the rank of the regressor at random states (pivoted QR)")
    doc.paragraph([f"Only {bp.rank} base parameters can be identified ({how}): ",
                   Tex(r"\boldsymbol{\tau} = \mathbf{Y}_{b}\,\boldsymbol{\pi}_{b}", "tau = Y_b pi_b"),
                   ". Those that regroup others:"])
    same = []
    for name, e in zip(bp.names, bp.base):
        if name == e:
            same.append(name)
        else:
            doc.equation(latex_name(name), e, numbered=False, plain=str(name))
    if same:
        doc.paragraph(["Unchanged: ", *comma_parts(same), "."], plain="Unchanged: "
                      + ", ".join(map(str, same)) + ".")
    dropped = len(bp.standard) - bp.rank
    doc.paragraph([f"The other {dropped} standard parameters have no effect of their own on the efforts."])
    return doc

