"""The sub-commands of ``symkin``: ``demo``, ``robots``, ``derive [ROBOT]`` and ``derive euler SEQ``, each a
function of the parsed command line that returns the exit code (the parser is in :mod:`symkin.cli`).

Examples
--------
>>> from symkin.cli.commands import euler_result
>>> angles, omega, E, singular = euler_result("ZYZ", "body", True)
>>> omega[2]
cos(beta)*alpha_dot + gamma_dot
"""

from __future__ import annotations

import sys

import sympy as sp

from ..errors import SymkinError
from ..output import printable, rst_to_text, table_text, text_columns
from .emission import (Progress, check_document_options, emit, emit_code, emit_dynamics_code, ident, output_path,
                       write_code)
from .robot_args import report_snapped, robot, robot_frame, with_tool
from .usage import Usage

__all__ = ["euler_result", "cmd_demo", "cmd_robots", "cmd_derive", "SERIAL_WHAT"]

_EULER_NAMES = ("alpha", "beta", "gamma")
#: ``--what`` of a serial robot.
SERIAL_WHAT = ("velocities", "jacobian", "singularities", "statics", "fk")


def euler_result(seq: str, frame: str, intrinsic: bool):
    """``(angles, omega, E, singular set)`` of an Euler sequence, with ``omega = E q_dot`` checked.

    Parameters
    ----------
    seq : str
        One of the twelve sequences (``"ZYZ"``, ``"XYZ"``, ...).
    frame : {"space", "body"}
    intrinsic : bool
        Moving axes (``not --extrinsic``).

    Examples
    --------
    >>> from symkin.cli.commands import euler_result
    >>> angles, omega, E, singular = euler_result("ZYX", "space", True)
    >>> angles, E.shape
    ((alpha, beta, gamma), (3, 3))
    """
    from ..spatial.angular_velocity import euler_rate_matrix, euler_singularities, omega_body, omega_space
    from ..core.coordinates import coordinates, dot
    from ..spatial.rotations import euler, parse_sequence

    parse_sequence(seq)
    angles = coordinates(" ".join(_EULER_NAMES))
    R = euler(seq, angles, intrinsic)
    omega = omega_space(R) if frame == "space" else omega_body(R)
    E = euler_rate_matrix(seq, angles, frame, intrinsic)
    if sp.ImmutableMatrix(E * sp.Matrix(dot(angles))).applyfunc(sp.expand) != omega.applyfunc(sp.expand):
        raise SymkinError("internal check failed: E q_dot differs from vee of the derivative of R")
    sing = euler_singularities(seq, angles, intrinsic)
    return angles, omega, E, sing


def _print_euler(seq: str, frame: str, intrinsic: bool, fmt: str, out) -> None:
    from ..core.latex import latex as lecture_latex

    angles, omega, E, sing = euler_result(seq, frame, intrinsic)
    kind = "intrinsic" if intrinsic else "extrinsic"
    sup = "s" if frame == "space" else "b"
    if fmt == "latex":
        names = ("x", "y", "z")
        out.write(f"% omega^{sup} for {seq.upper()} Euler angles ({kind})\n")
        out.write("\\begin{aligned}\n")
        for n, w in zip(names, omega):
            out.write(f"  \\omega_{{{n}}}^{{{sup}}} &= {lecture_latex(w)} \\\\\n")
        out.write("\\end{aligned}\n")
        return
    out.write(f"omega^{sup} ({seq.upper()}, {kind}) = E q_dot:\n")
    for n, w in zip("xyz", omega):
        out.write(f"  omega_{n}^{sup} = {w}\n")
    out.write(f"  E = {sp.sstr(E.tolist())}\n")
    out.write("  singular where: " + "; ".join(str(s) for s in sing) + "\n")


def cmd_demo(args) -> int:
    """``symkin demo``: the lecture's Z-Y-Z space- and body-fixed angular velocities (eqs. 6, 8), text and LaTeX.

    Examples
    --------
    >>> from symkin.cli.commands import cmd_demo
    >>> cmd_demo(None)  # doctest: +ELLIPSIS
    symkin demo: Z-Y-Z Euler angles, R = Rz(alpha) Ry(beta) Rz(gamma)  (lecture eq. 5)
    ...
    0
    """
    out = sys.stdout
    out.write("symkin demo: Z-Y-Z Euler angles, R = Rz(alpha) Ry(beta) Rz(gamma)  (lecture eq. 5)\n\n")
    out.write("Space-fixed angular velocity, vee(dR/dt R^T)  (eq. 6):\n")
    _print_euler("ZYZ", "space", True, "text", out)
    out.write("\nBody-fixed angular velocity, vee(R^T dR/dt)  (eq. 8):\n")
    _print_euler("ZYZ", "body", True, "text", out)
    out.write("\nLaTeX:\n")
    _print_euler("ZYZ", "space", True, "latex", out)
    _print_euler("ZYZ", "body", True, "latex", out)
    return 0


def _derive_euler(args) -> int:
    from ..core.coordinates import dot
    from ..report.lecture_documents import euler_derivation
    from ..spatial.rotations import parse_sequence

    if not args.sequence:
        raise Usage("derive euler needs a sequence, e.g. symkin derive euler ZYZ")
    frame = args.frame or "space"
    if frame not in ("space", "body", "both"):
        raise Usage(f"for Euler angles --frame is 'space', 'body' or 'both', not {frame!r}")
    if args.what not in (None, "velocities"):
        raise Usage(f"for Euler angles --what is only 'velocities' (omega = E q_dot and the singular set "
                    f"of E; the default), not {args.what!r}")
    if args.tip is not None:
        raise Usage("--tip chooses a branch of a URDF robot file; Euler angles have none")
    if args.constants is not None:
        raise Usage("--constants is for a robot's lengths; Euler angles have none")
    intrinsic = not args.extrinsic
    if args.format in ("python", "c") and frame == "both":
        raise Usage("--frame both is for documents; code is written for one of space or body")
    axes = "".join(parse_sequence(args.sequence)).lower()
    stem = f"euler_{axes}_{'' if intrinsic else 'extrinsic_'}omega_{frame}"
    output = output_path(args.output, stem, args.format)
    if args.format in ("python", "c"):  # omega = E(angles) rates, as code
        angles, omega, _, _ = euler_result(args.sequence, frame, intrinsic)
        write_code(stem, [angles, dot(angles)], omega, {}, args.format, output)
        return 0
    emit(euler_derivation(args.sequence, frame, intrinsic, steps=args.steps), args.format, output, args)
    return 0


def _derive_closed(mech, source, args) -> int:
    """``symkin derive`` of a closed mechanism (five-bar, 3-RPR, ...): a document only."""
    from ..report import loop_documents

    what = args.what or "jacobian"
    if what not in loop_documents.WHAT:
        raise Usage(f"for a parallel mechanism --what is one of {', '.join(loop_documents.WHAT)}, not {what!r}")
    if args.format not in ("text", "latex"):
        raise Usage(f"parallel mechanisms are derived as --format text or latex, not {args.format}")
    if args.frame is not None:
        raise Usage("--frame is for serial robots and Euler angles, not parallel mechanisms")
    if args.constants is not None:
        raise Usage("--constants is for serial robots, not parallel mechanisms")
    if args.tool is not None:
        raise Usage("--tool appends a tool frame to a serial robot, not a parallel mechanism")
    output = output_path(args.output, f"{ident(mech.name)}_{what}", args.format, source)
    if args.steps:
        raise Usage("--steps shows the propagation steps of a serial robot or the Euler-angle steps; "
                    "a closed mechanism's document has no steps")
    emit(mech.to_derivation(what), args.format, output, args)
    return 0


def _derive_dynamics(chain, source, args) -> int:
    """``--what dynamics``: the equations of motion as a document, or ``τ``, ``M``, ``g`` as code."""
    from ..dynamics.equations import dynamics_form
    from ..report.dynamics_documents import dynamics_derivation

    if not chain.has_inertia and source is None:   # a catalogue arm: its published parameters, if it has them
        from ..robots.inertials import PUBLISHED, with_published_inertia

        if chain.name in PUBLISHED:
            chain = with_published_inertia(chain)
    bodies = chain.bodies if chain.has_inertia else ()
    if not getattr(chain, "drives", None) and all(b is None or b.is_massless for b in bodies):
        raise Usage(f"{chain.name} has no inertial parameters, so its dynamics cannot be derived: give each link "
                    "its mass, centre of mass and inertia (a TOML robot file: the keys mass, com and inertia; a "
                    "URDF: <inertial> elements with <mass>, <origin xyz> and <inertia>)")
    if args.frame is not None:
        raise Usage("--frame describes velocities and Jacobians; the dynamics are joint efforts (no frame)")
    if args.constants is not None:
        raise Usage("--constants is for the kinematic documents; the dynamics document shows the robot's values")
    form = dynamics_form(chain, args.form)
    show = args.progress or sys.stderr.isatty()
    progress = Progress(f"deriving {chain.name}", show)
    progress.note(f"{chain.name}: dynamics {'in closed form' if form == 'closed' else 'as a program'} "
                  f"({chain.dof} joints)")
    if args.format in ("python", "c"):
        emit_dynamics_code(chain, args.format, args.output, progress, source, form)
        report_snapped(chain, source)
        return 0
    if args.steps and form == "program":
        raise Usage("--steps shows the closed-form Newton-Euler recursion; the program form is itself the steps "
                    "(add --form closed for a short chain)")
    output = output_path(args.output, f"{ident(chain.name)}_dynamics", args.format, source)
    doc = dynamics_derivation(chain, steps=args.steps, route="both" if args.steps else "lagrange", form=form,
                              progress=progress)
    emit(doc, args.format, output, args)
    report_snapped(chain, source)
    return 0


def _derive_base_parameters(chain, source, args) -> int:
    """``--what base-parameters``: the base inertial parameters as a document (they depend on the geometry only)."""
    from ..report.dynamics_documents import base_parameters_derivation

    if args.format in ("python", "c"):
        raise Usage("--what base-parameters is a document (--format text or latex); for the base regressor as "
                    "code use chain.base_parameters().base_regressor_program(chain.regressor(form='program'))")
    for flag, why in (("frame", "--frame describes velocities and Jacobians"),
                      ("constants", "--constants is for the kinematic documents"),
                      ("steps", "--steps is for the velocity and dynamics documents")):
        if getattr(args, flag, None) not in (None, False):
            raise Usage(f"{why}; the base parameters have none")
    output = output_path(args.output, f"{ident(chain.name)}_base_parameters", args.format, source)
    doc = base_parameters_derivation(chain)
    emit(doc, args.format, output, args)
    report_snapped(chain, source)
    return 0


def cmd_derive(args) -> int:
    """``symkin derive [ROBOT]``: a serial robot's or closed mechanism's document or code; ``euler SEQ``: ω = E q̇.

    Examples
    --------
    >>> from symkin.cli import main     # (the parser makes ``args``; main calls this)
    >>> main(["derive", "planar-2r", "--what", "fk"])  # doctest: +ELLIPSIS
    Planar 2R arm: forward kinematics
    ...
    0
    """
    from ..model.form import form_line
    from ..report.lecture_documents import robot_derivation

    check_document_options(args)
    if args.target is not None and not args.target.strip():
        raise Usage("the robot name is empty: give a catalogue name (symkin robots lists them) or a robot file")
    target = args.target or "planar-3r"
    if target == "euler":
        return _derive_euler(args)
    if args.sequence:
        raise Usage(f"unexpected argument {args.sequence!r} after the robot name")
    if args.extrinsic:
        raise Usage("--extrinsic is for Euler angles: symkin derive euler SEQ --extrinsic")
    from ..parallel.mechanism import ClosedLoop

    mech, source = robot(target, args.tip, not args.no_snap)
    if isinstance(mech, ClosedLoop):
        return _derive_closed(mech, source, args)
    chain = mech if args.tool is None else with_tool(mech, args.tool)
    what = args.what or "velocities"
    if what == "dynamics":
        return _derive_dynamics(chain, source, args)
    if what == "base-parameters":
        return _derive_base_parameters(chain, source, args)
    if what not in SERIAL_WHAT:
        raise Usage(f"for a serial robot --what is velocities, jacobian, singularities, statics or fk, not {what!r}")
    frame = None
    if args.frame is not None:
        frame = robot_frame(chain, args.frame)
    show = args.progress or sys.stderr.isatty()
    progress = Progress(f"deriving {chain.name}", show)
    progress.note(form_line(chain, what, args.form))
    if args.format in ("python", "c"):
        emit_code(chain, what, frame, args.format, args.output, progress, source, args.form)
        report_snapped(chain, source)
        return 0
    output = output_path(args.output, f"{ident(chain.name)}_{what}", args.format, source)
    if args.steps and what != "velocities":
        raise Usage(f"--steps shows each propagation step (eqs. 13-16): it is for --what velocities, not {what}")
    emit(robot_derivation(chain, what, frame, progress=progress, steps=args.steps, form=args.form,
                          constants=args.constants or "auto", digits=args.digits or 6), args.format, output, args)
    report_snapped(chain, source)
    return 0


def _summary(fn) -> str:
    """A catalogue entry's description: its docstring's first paragraph, as plain text (no RST markup)."""
    return rst_to_text(" ".join((fn.__doc__ or "").strip().split("\n\n")[0].split()))


def cmd_robots(args) -> int:
    """``symkin robots``: the serial and closed catalogues, one line each, wrapped to the terminal.

    Examples
    --------
    >>> from symkin.cli.commands import cmd_robots
    >>> cmd_robots(None)  # doctest: +ELLIPSIS
    cylindrical ...RPP...Cylindrical arm (RPP), standard DH.
    ...
    0
    """
    from ..robots.serial import CATALOGUE

    from ..parallel.catalogue import CATALOGUE as CLOSED

    rows = [(name, "".join(k for k in fn().kinds if k != "fixed"), _summary(fn))
            for name, fn in sorted(CATALOGUE.items())]
    rows += [(name, "closed", _summary(fn)) for name, fn in sorted(CLOSED.items())]
    sys.stdout.write(printable(table_text(rows, text_columns())) + "\n")   # descriptions wrapped to the terminal
    return 0
