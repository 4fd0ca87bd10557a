r"""The ``symkin`` command.

Sub-commands
------------
``symkin demo``
    Derive the lecture's Z-Y-Z space- and body-fixed angular velocities
    (eqs. 6 and 8) and print them as text and LaTeX.
``symkin robots``
    List the robot catalogue.
``symkin derive [ROBOT] [--what velocities|jacobian|singularities|statics|fk] [--frame N|LINK] [--format text|latex|python|c] [--tip LINK] [-o FILE|DIR/]``
    Closed forms for a catalogue robot (serial, or closed: ``five-bar``,
    ``3-rpr``, ...) or a robot file (``.toml``, ``.urdf``; ``--tip`` picks
    a branched URDF's branch); with no ROBOT, the lecture's planar 3R.
``symkin derive euler SEQ [--frame space|body|both] [--extrinsic] [--format text|latex|python|c] [-o FILE|DIR/]``
    ω = E (rates) for any of the twelve Euler sequences, with det E's
    singular set; ``python``/``c`` write ω(angles, rates) as code.

Documents (``--format text`` or ``latex``) take ``--steps`` (Euler angles:
R, Ṙ, the skew matrix, ω, eqs. 3-8; robots: each propagation step, eqs.
13-16), ``--title``, ``--author``; text also ``--columns N`` (the width lines
are wrapped to: default ``$COLUMNS``, the terminal's, else 80; 0: none);
LaTeX also ``--landscape`` (default A4
portrait), ``--fragment`` (the body only, to ``\input`` into one's own
notes) and ``--width PT`` (the text width the equations are fitted to).

``-o DIR/`` writes ``DIR/<robot>_<what>.<ext>`` (code: named after the
function); ``-o`` never overwrites the robot file it read.

Exit codes: 0 success, 2 usage error, 1 failure. Errors are one line on
stderr (``--debug`` shows the traceback).

Examples
--------
>>> from symkin.cli import main
>>> main(["derive", "euler", "ZYX", "--frame", "body"])  # doctest: +ELLIPSIS
Z-Y-X Euler angles: body-fixed angular velocity
...
0
"""

from __future__ import annotations

import argparse
import os
import pathlib
import re
import sys

import sympy as sp

from .errors import SymkinError
from .output import MIN_COLUMNS, printable, rst_to_text, table_text, text_columns, wrap_text
from .version import __version__

_EULER_NAMES = ("alpha", "beta", "gamma")


def _euler_result(seq: str, frame: str, intrinsic: bool):
    from .spatial.angular_velocity import euler_rate_matrix, euler_singularities, omega_body, omega_space
    from .core.coordinates import coordinates, dot
    from .spatial.rotations import euler, parse_sequence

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
    from .core.latex import latex as lecture_latex

    angles, omega, E, sing = _euler_result(seq, frame, intrinsic)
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


def _cmd_demo(args) -> int:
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


class _Progress:
    """A one-line progress display on stderr (only when stderr is a terminal or forced)."""

    def __init__(self, label: str, enabled: bool):
        self.label = label
        self.enabled = enabled

    def note(self, text: str) -> None:
        """One line of its own (``symkin: panda: jacobian as a program (7 joints, ...)``), when enabled."""
        if self.enabled:
            sys.stderr.write(printable(f"symkin: {text}") + "\n")
            sys.stderr.flush()

    def __call__(self, i: int, n: int) -> None:
        if self.enabled:
            sys.stderr.write("\r" + printable(f"symkin: {self.label}: frame {i}/{n}"))
            if i == n:
                sys.stderr.write("\n")
            sys.stderr.flush()


_EXT = {"text": ".txt", "latex": ".tex", "python": ".py", "c": ".c"}
_SERIAL_WHAT = ("velocities", "jacobian", "singularities", "statics", "fk")


def _latex_options(args) -> dict:
    """``Derivation.to_latex`` options from ``--landscape``, ``--fragment``, ``--width``."""
    opts = {"orientation": "landscape" if args.landscape else "portrait", "fragment": args.fragment}
    if args.width is not None:
        try:
            width = float(args.width.removesuffix("pt"))
        except ValueError:
            raise _Usage(f"--width is the text width in pt (e.g. 345 or 345pt), not {args.width!r}") from None
        if not 150 <= width <= 2000:
            raise _Usage(f"--width {args.width}: expected a text width between 150 and 2000 pt")
        opts["width"] = width
    return opts


def _check_document_options(args) -> None:
    """Document-only options with a format that makes no document are a usage error, not ignored."""
    if args.format != "latex":
        for flag, given in (("--fragment", args.fragment), ("--landscape", args.landscape),
                            ("--width", args.width is not None)):
            if given:
                raise _Usage(f"{flag} shapes a LaTeX document: add --format latex")
    if args.format in ("python", "c"):
        for flag, given in (("--steps", args.steps), ("--title", args.title is not None),
                            ("--author", args.author is not None), ("--constants", args.constants is not None),
                            ("--digits", args.digits is not None)):
            if given:
                raise _Usage(f"{flag} is for documents (--format text or latex), not --format {args.format}")
    if args.digits is not None and args.constants != "decimal":
        raise _Usage("--digits is the precision of --constants decimal: add --constants decimal")
    if args.digits is not None and not 1 <= args.digits <= 15:
        raise _Usage(f"--digits {args.digits}: significant digits between 1 and 15")
    if args.fragment and (args.title is not None or args.author is not None):
        raise _Usage("a --fragment has no title or author (it is \\input into your document, which has them)")
    if args.columns is not None and args.format != "text":
        raise _Usage(f"--columns wraps a text document: it is for --format text, not --format {args.format}")
    if args.columns is not None and 0 != args.columns < MIN_COLUMNS:
        raise _Usage(f"--columns {args.columns}: at least {MIN_COLUMNS} columns (0: no wrapping)")


def _retitle(doc, args):
    if args.title is not None:
        doc.title = args.title
    if args.author is not None:
        doc.author = args.author
    return doc


def _emit(doc, fmt: str, output: str | None, args=None) -> None:
    if args is not None:
        _retitle(doc, args)
    if fmt == "latex":
        opts = _latex_options(args) if args is not None else {}
        if output:
            doc.write(output, **opts)
            sys.stderr.write(printable(f"symkin: wrote {output}") + "\n")
        else:
            sys.stdout.write(doc.to_latex(**opts))
        return
    columns = text_columns(getattr(args, "columns", None), terminal=not output)   # --columns, COLUMNS, 80
    _write_or_print(wrap_text(doc.to_text(), columns and max(columns, MIN_COLUMNS)) + "\n", output)


def _ident(name: str) -> str:
    """A C/Python identifier (and file stem) made of a robot's name."""
    base = re.sub(r"[^A-Za-z0-9_]", "_", name).strip("_") or "robot"
    return "robot_" + base if base[0].isdigit() else base


def _output(output: str | None, stem: str, fmt: str, source: str | None = None) -> str | None:
    """Where ``-o`` writes: the file itself, ``DIR/STEM.ext`` for a directory, never the robot file read."""
    if not output:
        return None
    if output.endswith(("/", os.sep)) or os.path.isdir(output):
        if not os.path.isdir(output):
            raise _Usage(f"-o {output}: no such directory")
        output = os.path.join(output, stem + _EXT[fmt])
    paths = [output] if fmt != "c" else [os.path.splitext(output)[0] + e for e in (".c", ".h")]
    for p in paths:
        if source and os.path.exists(p) and os.path.samefile(p, source):
            raise _Usage(f"-o {output} would overwrite the input robot file {source}; choose another output")
    return output


def _derive_euler(args) -> int:
    from .core.coordinates import dot
    from .report.lecture_documents import euler_derivation
    from .spatial.rotations import parse_sequence

    if not args.sequence:
        raise _Usage("derive euler needs a sequence, e.g. symkin derive euler ZYZ")
    frame = args.frame or "space"
    if frame not in ("space", "body", "both"):
        raise _Usage(f"for Euler angles --frame is 'space', 'body' or 'both', not {frame!r}")
    if args.what not in (None, "velocities"):
        raise _Usage(f"for Euler angles --what is only 'velocities' (omega = E q_dot and the singular set "
                     f"of E; the default), not {args.what!r}")
    if args.tip is not None:
        raise _Usage("--tip chooses a branch of a URDF robot file; Euler angles have none")
    if args.constants is not None:
        raise _Usage("--constants is for a robot's lengths; Euler angles have none")
    intrinsic = not args.extrinsic
    if args.format in ("python", "c") and frame == "both":
        raise _Usage("--frame both is for documents; code is written for one of space or body")
    axes = "".join(parse_sequence(args.sequence)).lower()
    stem = f"euler_{axes}_{'' if intrinsic else 'extrinsic_'}omega_{frame}"
    output = _output(args.output, stem, args.format)
    if args.format in ("python", "c"):  # omega = E(angles) rates, as code
        angles, omega, _, _ = _euler_result(args.sequence, frame, intrinsic)
        _write_code(stem, [angles, dot(angles)], omega, {}, args.format, output)
        return 0
    _emit(euler_derivation(args.sequence, frame, intrinsic, steps=args.steps), args.format, output, args)
    return 0


def _cmd_derive(args) -> int:
    from .model.form import form_line
    from .report.lecture_documents import robot_derivation

    _check_document_options(args)
    if args.target is not None and not args.target.strip():
        raise _Usage("the robot name is empty: give a catalogue name (symkin robots lists them) or a robot file")
    target = args.target or "planar-3r"
    if target == "euler":
        return _derive_euler(args)
    if args.sequence:
        raise _Usage(f"unexpected argument {args.sequence!r} after the robot name")
    if args.extrinsic:
        raise _Usage("--extrinsic is for Euler angles: symkin derive euler SEQ --extrinsic")
    from .parallel.mechanism import ClosedLoop
    from .report import loop_documents

    mech, source = _robot(target, args.tip, not args.no_snap)
    if isinstance(mech, ClosedLoop):
        what = args.what or "jacobian"
        if what not in loop_documents.WHAT:
            raise _Usage(f"for a parallel mechanism --what is one of {', '.join(loop_documents.WHAT)}, not {what!r}")
        if args.format not in ("text", "latex"):
            raise _Usage(f"parallel mechanisms are derived as --format text or latex, not {args.format}")
        if args.frame is not None:
            raise _Usage("--frame is for serial robots and Euler angles, not parallel mechanisms")
        if args.constants is not None:
            raise _Usage("--constants is for serial robots, not parallel mechanisms")
        if args.tool is not None:
            raise _Usage("--tool appends a tool frame to a serial robot, not a parallel mechanism")
        output = _output(args.output, f"{_ident(mech.name)}_{what}", args.format, source)
        if args.steps:
            raise _Usage("--steps shows the propagation steps of a serial robot or the Euler-angle steps; "
                         "a closed mechanism's document has no steps")
        _emit(mech.to_derivation(what), args.format, output, args)
        return 0
    chain = mech if args.tool is None else _with_tool(mech, args.tool)
    what = args.what or "velocities"
    if what not in _SERIAL_WHAT:
        raise _Usage(f"for a serial robot --what is velocities, jacobian, singularities, statics or fk, not {what!r}")
    frame = None
    if args.frame is not None:
        frame = _robot_frame(chain, args.frame)
    show = args.progress or sys.stderr.isatty()
    progress = _Progress(f"deriving {chain.name}", show)
    progress.note(form_line(chain, what, args.form))
    if args.format in ("python", "c"):
        _emit_code(chain, what, frame, args.format, args.output, progress, source, args.form)
        _report_snapped(chain, source)
        return 0
    output = _output(args.output, f"{_ident(chain.name)}_{what}", args.format, source)
    if args.steps and what != "velocities":
        raise _Usage(f"--steps shows each propagation step (eqs. 13-16): it is for --what velocities, not {what}")
    _emit(robot_derivation(chain, what, frame, progress=progress, steps=args.steps, form=args.form,
                           constants=args.constants or "auto", digits=args.digits or 6), args.format, output, args)
    _report_snapped(chain, source)
    return 0


def _with_tool(chain, text: str):
    """``--tool "x y z [roll pitch yaw]"``: :func:`symkin.io.robot_file.tool_argument`, a usage error if bad."""
    from .io.robot_file import RobotFileError, tool_argument

    try:
        return chain.with_tool(*tool_argument(text))
    except RobotFileError as exc:
        raise _Usage(str(exc)) from None


def _robot_frame(chain, text: str) -> int:
    """``--frame`` of a serial robot: a frame number (``3``, ``-1``), else a frame's (link's) name (``tool0``)."""
    try:
        number = int(text)
    except ValueError:
        number = None
    if number is not None:
        return chain.check_index(number)   # out of range: an error of the robot, as before
    from .errors import FrameIndexError

    try:
        return chain.check_index(text)
    except FrameIndexError as exc:   # a joint's name, an unknown name: the command was misused
        raise _Usage(f"--frame: {exc}") from None


def _robot(target: str, tip: str | None, snap: bool = True):
    """``(mechanism, file or None)``: a catalogue name (serial or closed), or a robot file (.toml, .urdf)."""
    from .parallel.catalogue import get as closed
    from .robots.serial import get as serial

    try:
        mech = serial(target)
    except KeyError:
        try:
            mech = closed(target)()
        except KeyError as exc:  # the closed catalogue's message names both catalogues
            unknown = (exc.args[0].replace("unknown mechanism", "unknown robot", 1)
                       .replace("the catalogue has", "closed mechanisms:", 1))
            mech = None
    if mech is not None:
        if tip is not None:
            raise _Usage(f"--tip chooses a branch of a URDF robot file; {target!r} is a catalogue robot")
        return mech, None
    if os.path.splitext(target)[1].lower() in (".toml", ".urdf", ".xml") or os.path.exists(target):
        return _load(target, tip, snap), target
    raise _Usage(f"{unknown}; or a .toml/.urdf robot file")


def _urdf_links(path):
    """``(links, leaves)`` of a URDF that :func:`symkin.io.robot_file.from_urdf` has already accepted."""
    from .io.urdf import MAX_XML_DEPTH
    from .io.xml_text import parse_xml, read_xml

    root = parse_xml(*read_xml(pathlib.Path(path)), MAX_XML_DEPTH)  # read again: as hardened as the first time
    links = [l.get("name") for l in root.findall("link")]
    parents = {p.get("link") for p in root.findall("joint/parent")}
    return links, [l for l in links if l not in parents]


def _load(path: str, tip: str | None, snap: bool = True):
    return _load_unreported(path, tip, snap)


def _report_snapped(chain, path) -> None:
    """After a derivation: what of a URDF was taken as exact (its 1.5708 is pi/2), once, on stderr."""
    snapped = getattr(chain, "snapped", ())
    if snapped:
        shown = ", ".join(f"{s.joint} {s.field} {s.given} -> {sp.sstr(s.exact)}" for s in snapped[:4])
        more = f" and {len(snapped) - 4} more" if len(snapped) > 4 else ""
        sys.stderr.write(printable(f"symkin: took {len(snapped)} decimal value(s) of {path} as exact: {shown}{more} "
                                   "(--no-snap reads them as written)") + "\n")


def _load_unreported(path: str, tip: str | None, snap: bool):
    from .io.robot_file import RobotFileError, from_urdf, load

    is_urdf = os.path.splitext(path)[1].lower() in (".urdf", ".xml")
    if tip is None:
        try:
            return from_urdf(pathlib.Path(path), snap=snap) if is_urdf and os.path.isfile(path) else load(path)
        except RobotFileError as exc:
            if "pass tip=" not in str(exc):
                raise
            leaves = ", ".join(_urdf_links(path)[1])
            raise RobotFileError(f"{path}: {str(exc).split(';')[0]}: choose a branch with --tip LINK "
                                 f"(a leaf link: {leaves})") from None
    if os.path.splitext(path)[1].lower() not in (".urdf", ".xml"):
        raise _Usage(f"--tip chooses a branch of a URDF robot file; {path} is not a .urdf")
    if not os.path.isfile(path):
        raise OSError(f"no such robot file: {path!r}")
    chain = from_urdf(pathlib.Path(path), tip=tip, snap=snap)
    links = _urdf_links(path)[0]
    if tip not in links:
        raise RobotFileError(f"{path}: --tip {tip!r} is not a link of the URDF (links: {', '.join(links)})")
    return chain


def _emit_code(chain, what, frame, fmt, output, progress, source=None, form="auto"):
    """Generated code for FK, the Jacobian or the last frame's twist."""
    N = chain.n_frames
    j = 0 if frame is None else chain.check_index(frame)
    kind = {"fk": "fk", "jacobian": "jacobian", "velocities": "twist"}.get(what)
    if kind is None:
        raise _Usage(f"--format {fmt} writes code for --what fk, jacobian or velocities, not {what}")
    name = f"{_ident(chain.name)}_{kind}"
    output = _output(output, name, fmt, source)
    from .kinematics.program_builders import fk_program, twist_program
    from .model.form import resolve_form

    program = resolve_form(chain, form) == "program"
    if program:  # named intermediates link by link: the statements of the generated code
        expr = {"fk": fk_program, "jacobian": lambda c, f, p: c.jacobian(frame=f, form="program", progress=p),
                "velocities": twist_program}[what](chain, j, progress)
        args = [chain.coordinates] if what != "velocities" else [chain.coordinates, chain.rates]
    elif what == "fk":
        args, expr = [chain.coordinates], chain.transform(N, j)
    elif what == "jacobian":
        chain.link_velocities(progress=progress)
        args, expr = [chain.coordinates], chain.jacobian(frame=j).matrix
    else:
        vel = chain.link_velocities(progress=progress)
        e = vel[N] if j == N else vel.in_frame(j)[N]
        args, expr = [chain.coordinates, chain.rates], e.twist
    params = chain.parameters
    try:
        _write_code(name, args, expr, params, fmt, output)
    except ValueError:
        free = expr.free_symbols if getattr(expr, "form", None) == "program" else sp.ImmutableMatrix(expr).free_symbols
        missing = free - {s for a in args for s in a} - {s for s in free if s.name in {str(k) for k in params}}
        if not (missing and source):
            raise
        names = ", ".join(sorted(map(str, missing)))
        raise SymkinError(f"{source}: {names} {'has' if len(missing) == 1 else 'have'} no value: code needs "
                          f"numbers, so add {'it' if len(missing) == 1 else 'them'} to the file's [values] "
                          "table") from None


def _write_code(name, args, expr, params, fmt, output):
    from .core.code_export import c_code, python_code

    if fmt == "python":
        _write_or_print(python_code(name, args, expr, params), output)
        return
    c, h = c_code(name, args, expr, params)
    if output:
        stem = os.path.splitext(output)[0]
        c = c.replace(f'#include "{name}.h"', f'#include "{os.path.basename(stem)}.h"')
        _write_or_print(c, stem + ".c")
        _write_or_print(h, stem + ".h")
    else:
        sys.stdout.write(f"/* ---- {name}.h ---- */\n{h}\n/* ---- {name}.c ---- */\n{c}")


def _write_or_print(text, output):
    if not output:
        sys.stdout.write(printable(text))   # a terminal acts on control characters from names: shown escaped
        return
    from .output import write_text

    write_text(output, text)
    sys.stderr.write(printable(f"symkin: wrote {output}") + "\n")


def _summary(fn) -> str:
    """A catalogue entry's description: its docstring's first paragraph, as plain text (no RST markup)."""
    return rst_to_text(" ".join((fn.__doc__ or "").strip().split("\n\n")[0].split()))


def _cmd_robots(args) -> int:
    from .robots.serial import CATALOGUE

    from .parallel.catalogue import CATALOGUE as CLOSED

    rows = [(name, "".join(k for k in fn().kinds if k != "fixed"), _summary(fn))
            for name, fn in sorted(CATALOGUE.items())]
    rows += [(name, "closed", _summary(fn)) for name, fn in sorted(CLOSED.items())]
    sys.stdout.write(printable(table_text(rows, text_columns())) + "\n")   # descriptions wrapped to the terminal
    return 0


class _Usage(Exception):
    """A usage error: exit code 2."""


class _Parser(argparse.ArgumentParser):
    """argparse whose errors are one line (``symkin: usage error: ...``), not usage plus message."""

    def error(self, message):
        raise _Usage(f"{message} (see {self.prog} --help)")


def _line(exc) -> str:
    """An exception's message on one line (a KeyError's without its quotes)."""
    msg = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
    return printable(" ".join(str(msg).split()) or type(exc).__name__)


def _parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="symkin",
        description="Symbolic velocity kinematics of manipulators, in the lecture's notation.",
    )
    p.add_argument("--version", action="version", version=f"symkin {__version__}")
    p.add_argument("--debug", action="store_true", help="show tracebacks on errors")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    d = sub.add_parser("demo", help="derive the lecture's Z-Y-Z angular velocities (eqs. 6, 8)")
    d.set_defaults(func=_cmd_demo)

    r = sub.add_parser("robots", help="list the robot catalogue")
    r.set_defaults(func=_cmd_robots)

    der = sub.add_parser(
        "derive",
        help="derive closed forms for a robot or Euler angles",
        description="symkin derive [ROBOT] ...: a catalogue robot (default planar-3r); "
                    "symkin derive euler SEQ: angular velocity of Euler angles.",
    )
    der.add_argument("target", nargs="?", metavar="ROBOT",
                     help="catalogue name (symkin robots), a robot file (.toml, .urdf), or 'euler'")
    der.add_argument("sequence", nargs="?", metavar="SEQ", help="Euler sequence, after 'euler' (e.g. ZYZ)")
    der.add_argument("--what", choices=("velocities", "jacobian", "singularities", "statics", "fk",
                                        "constraints", "all"),
                     help="serial robots: velocities (default), jacobian, singularities, statics, fk; "
                          "parallel mechanisms: jacobian (default), constraints, singularities, all")
    der.add_argument("--frame", help="robot: frame number or link name (URDF: tool0) to describe the last "
                                     "frame's velocity in; "
                                     "euler: space or body")
    der.add_argument("--tip", metavar="LINK", help="URDF robot file with branches: the link the chain ends at")
    der.add_argument("--extrinsic", action="store_true", help="Euler angles about fixed axes")
    der.add_argument("--format", choices=("text", "latex", "python", "c"), default="text",
                     help="text or LaTeX document; python or c: generated code (fk, jacobian, velocities; "
                          "Euler angles: omega from angles and rates)")
    der.add_argument("-o", "--output", metavar="FILE",
                     help="write to FILE (c: FILE.c and FILE.h) instead of standard output; "
                          "DIR/: a file named after the robot in DIR; never the robot file read")
    der.add_argument("--progress", action="store_true", help="show progress and the form taken, even off a terminal")
    der.add_argument("--tool", metavar="'X Y Z [R P Y]'",
                     help="append a tool frame {Tool} to a serial robot (catalogue, TOML, URDF) at X Y Z of the "
                          "last frame, rotated by roll pitch yaw (radians) if given")
    doc = der.add_argument_group("documents (--format text or latex)")
    der.add_argument("--no-snap", action="store_true",
                     help="URDF: read decimal angles as written (by default values within 1e-4 rad of a "
                          "multiple of pi/4 are taken as exact, and reported)")
    der.add_argument("--form", choices=("auto", "closed", "program"), default="auto",
                     help="closed forms, or the program form (named intermediates link by link, linear in the "
                          "number of axes); auto: the program form from 9 joints on")
    doc.add_argument("--constants", choices=("auto", "named", "decimal", "exact"),
                     help="a robot's constant lengths: named l_1, l_2, ... with their values in a table, "
                          "decimals (--digits significant digits, default 6), or exact as the robot has them; "
                          "auto (default): named for a URDF robot, exact otherwise")
    doc.add_argument("--digits", type=int, metavar="N", help="significant digits of --constants decimal (default 6)")
    doc.add_argument("--steps", action="store_true",
                     help="show the steps: Euler angles R, R_dot, the skew matrix, omega (eqs. 3-8); robots: "
                          "each propagation step with its rotation and origin (eqs. 13-16, --what velocities)")
    doc.add_argument("--title", help="the document's title (default: robot and topic)")
    doc.add_argument("--author", help="the document's author (default: none; '' for none)")
    doc.add_argument("--landscape", action="store_true", help="A4 landscape (default: A4 portrait)")
    doc.add_argument("--fragment", action="store_true",
                     help="LaTeX body only (no preamble), to \\input into your own document with amsmath")
    doc.add_argument("--columns", metavar="N", type=int,
                     help="text: wrap lines to N columns (default: $COLUMNS, else the terminal's width, else 80; "
                          "0: no wrapping)")
    doc.add_argument("--width", metavar="PT",
                     help="text width in pt to fit equations to (default: the page's; a fragment: 345)")
    der.set_defaults(func=_cmd_derive)
    return p


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``symkin`` command; returns the exit code."""
    if sys.stdout is None:  # started with its standard output closed (``symkin demo >&-``)
        if sys.stderr is not None:
            sys.stderr.write("symkin: error: standard output is closed: nothing can be printed\n")
        return 1
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help, --version
        return int(exc.code or 0)
    except _Usage as exc:
        sys.stderr.write(f"symkin: usage error: {_line(exc)}\n")
        return 2
    if getattr(args, "func", None) is None:
        (getattr(args, "parser", None) or parser).print_help()
        return 2
    try:
        return args.func(args)
    except _Usage as exc:
        sys.stderr.write(f"symkin: usage error: {_line(exc)}\n")
        return 2
    except KeyboardInterrupt:
        sys.stderr.write("symkin: interrupted\n")
        return 130
    except BrokenPipeError:  # `symkin robots | head`: the reader left; not an error
        try:
            sys.stdout = open(os.devnull, "w")
        except OSError:
            pass
        return 0
    except (SymkinError, ValueError, TypeError, OSError) as exc:
        if args.debug:
            raise
        sys.stderr.write(f"symkin: error: {_line(exc)}\n")
        return 1
    except Exception as exc:  # a bug: still one line; --debug shows the traceback
        if args.debug:
            raise
        sys.stderr.write(f"symkin: error: {type(exc).__name__}: {_line(exc)} (symkin --debug ... shows where)\n")
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
