"""The ``symkin`` command.

Sub-commands
------------
``symkin demo``
    Derive the lecture's Z-Y-Z space- and body-fixed angular velocities
    (eqs. 6 and 8) and print them as text and LaTeX.
``symkin robots``
    List the robot catalogue.
``symkin derive [ROBOT] [--what velocities|jacobian|singularities|statics|fk] [--frame N] [--format text|latex|python|c] [-o FILE]``
    Closed forms for a catalogue robot or a robot file (``.toml``,
    ``.urdf``); with no ROBOT, the lecture's planar 3R.
``symkin derive euler SEQ [--frame space|body] [--extrinsic] [--format text|latex] [-o FILE]``
    ω = E (rates) for any of the twelve Euler sequences, with det E's
    singular set.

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
import sys

import sympy as sp

from . import __version__
from .errors import SymkinError

_EULER_NAMES = ("alpha", "beta", "gamma")


def _euler_result(seq: str, frame: str, intrinsic: bool):
    from .angular import euler_rate_matrix, euler_singularities, omega_body, omega_space
    from .coords import coordinates, dot
    from .rotation import euler, parse_sequence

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
    from .printing import latex as lecture_latex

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

    def __call__(self, i: int, n: int) -> None:
        if self.enabled:
            sys.stderr.write(f"\rsymkin: {self.label}: frame {i}/{n}")
            if i == n:
                sys.stderr.write("\n")
            sys.stderr.flush()


def _emit(doc, fmt: str, output: str | None) -> None:
    if fmt == "latex":
        if output:
            doc.write(output)
            sys.stderr.write(f"symkin: wrote {output}\n")
        else:
            sys.stdout.write(doc.to_latex())
        return
    _write_or_print(doc.to_text() + "\n", output)


def _cmd_derive(args) -> int:
    from .derive import euler_derivation, robot_derivation

    target = args.target or "planar-3r"
    if target == "euler":
        if not args.sequence:
            raise _Usage("derive euler needs a sequence, e.g. symkin derive euler ZYZ")
        frame = args.frame or "space"
        if frame not in ("space", "body"):
            raise _Usage(f"for Euler angles --frame is 'space' or 'body', not {frame!r}")
        _emit(euler_derivation(args.sequence, frame, not args.extrinsic), args.format, args.output)
        return 0
    if args.sequence:
        raise _Usage(f"unexpected argument {args.sequence!r} after the robot name")
    from . import parallel

    mech = parallel.get(target.lower())() if target.lower() in parallel.CATALOGUE else _robot(target)
    if isinstance(mech, parallel.ClosedLoop):
        what = args.what or "jacobian"
        if what not in parallel.WHAT:
            raise _Usage(f"for a parallel mechanism --what is one of {', '.join(parallel.WHAT)}, not {what!r}")
        if args.format not in ("text", "latex"):
            raise _Usage("parallel mechanisms are derived as --format text or latex")
        _emit(parallel.derivation(mech, what), args.format, args.output)
        return 0
    chain = mech
    args.what = args.what or "velocities"
    if args.what not in ("velocities", "jacobian", "singularities", "statics", "fk"):
        raise _Usage(f"for a serial robot --what is velocities, jacobian, singularities, statics or fk, not {args.what!r}")
    frame = None
    if args.frame is not None:
        try:
            frame = int(args.frame)
        except ValueError:
            raise _Usage(f"--frame for a robot is a frame number, not {args.frame!r}") from None
    show = args.progress or sys.stderr.isatty()
    progress = _Progress(f"deriving {chain.name}", show)
    if args.format in ("python", "c"):
        _emit_code(chain, args.what, frame, args.format, args.output, progress)
        return 0
    doc = robot_derivation(chain, args.what, frame, progress=progress)
    _emit(doc, args.format, args.output)
    return 0


def _robot(target: str):
    """A catalogue name, or a robot file (.toml, .urdf)."""
    import os

    from .robotfile import load
    from .robots import CATALOGUE, get

    if target.lower().replace("_", "-") in CATALOGUE:
        return get(target)
    if os.path.splitext(target)[1].lower() in (".toml", ".urdf", ".xml") or os.path.exists(target):
        return load(target)
    raise _Usage(f"unknown robot {target!r}: not a catalogue name ({', '.join(sorted(CATALOGUE))}) "
                 "nor a .toml/.urdf file")


def _emit_code(chain, what, frame, fmt, output, progress):
    """Generated code for FK, the Jacobian or the last frame's twist."""
    import re

    from .codegen import c_code, python_code

    N = chain.n_frames
    j = 0 if frame is None else chain._check_index(frame)
    base = re.sub(r"\W", "_", chain.name).strip("_") or "robot"
    if what == "fk":
        name, args, expr = f"{base}_fk", [chain.coordinates], chain.transform(N, j)
    elif what == "jacobian":
        chain.link_velocities(progress=progress)
        name, args, expr = f"{base}_jacobian", [chain.coordinates], chain.jacobian(frame=j).matrix
    elif what == "velocities":
        vel = chain.link_velocities(progress=progress)
        e = vel[N] if j == N else vel.in_frame(j)[N]
        name, args, expr = f"{base}_twist", [chain.coordinates, chain.rates], e.twist
    else:
        raise _Usage(f"--format {fmt} writes code for --what fk, jacobian or velocities, not {what}")
    params = chain.parameters
    if fmt == "python":
        text = python_code(name, args, expr, params)
        _write_or_print(text, output)
        return
    c, h = c_code(name, args, expr, params)
    if output:
        import os
        stem = os.path.splitext(output)[0]
        h_name = os.path.basename(stem) + ".h"
        c = c.replace(f'#include "{name}.h"', f'#include "{h_name}"')
        _write_or_print(c, stem + ".c")
        _write_or_print(h, stem + ".h")
    else:
        sys.stdout.write(f"/* ---- {name}.h ---- */\n{h}\n/* ---- {name}.c ---- */\n{c}")


def _write_or_print(text, output):
    if not output:
        sys.stdout.write(text)
        return
    from .files import write_text

    write_text(output, text)
    sys.stderr.write(f"symkin: wrote {output}\n")


def _cmd_robots(args) -> int:
    from .robots import CATALOGUE

    for name, fn in sorted(CATALOGUE.items()):
        chain = fn()
        kinds = "".join(k if k != "fixed" else "" for k in chain.kinds)
        first = (fn.__doc__ or "").strip().splitlines()[0]
        sys.stdout.write(f"{name:16s} {kinds:8s} {first}\n")
    from . import parallel

    for name, fn in sorted(parallel.CATALOGUE.items()):
        first = (fn.__doc__ or "").strip().splitlines()[0]
        sys.stdout.write(f"{name:16s} {'closed':8s} {first}\n")
    return 0


class _Usage(Exception):
    """A usage error: exit code 2."""


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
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
    der.add_argument("--frame", help="robot: frame number to describe the last frame's velocity in; "
                                     "euler: space or body")
    der.add_argument("--extrinsic", action="store_true", help="Euler angles about fixed axes")
    der.add_argument("--format", choices=("text", "latex", "python", "c"), default="text",
                     help="text or LaTeX document; python or c: generated code (fk, jacobian, velocities)")
    der.add_argument("-o", "--output", metavar="FILE", help="write to FILE instead of standard output")
    der.add_argument("--progress", action="store_true", help="show progress even when stderr is not a terminal")
    der.set_defaults(func=_cmd_derive)
    return p


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``symkin`` command; returns the exit code."""
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    if getattr(args, "func", None) is None:
        (getattr(args, "parser", None) or parser).print_help()
        return 2
    try:
        return args.func(args)
    except _Usage as exc:
        sys.stderr.write(f"symkin: usage error: {exc}\n")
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
        sys.stderr.write(f"symkin: error: {exc}\n")
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
