"""The ``symkin`` command.

Sub-commands
------------
``symkin demo``
    Derive the lecture's Z-Y-Z space- and body-fixed angular velocities
    (eqs. 6 and 8) and print them as text and LaTeX.
``symkin derive euler SEQ [--frame space|body] [--extrinsic] [--format text|latex]``
    ω = E (rates) for any of the twelve Euler sequences, with det E's
    singular set.

Exit codes: 0 success, 2 usage error, 1 failure. Errors are one line on
stderr (``--debug`` shows the traceback).

Examples
--------
>>> from symkin.cli import main
>>> main(["derive", "euler", "ZYX", "--frame", "body"])  # doctest: +ELLIPSIS
omega^b (ZYX, intrinsic) = E q_dot:
...
0
"""

from __future__ import annotations

import argparse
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
    angles, omega, E, sing = _euler_result(seq, frame, intrinsic)
    kind = "intrinsic" if intrinsic else "extrinsic"
    sup = "s" if frame == "space" else "b"
    if fmt == "latex":
        names = ("x", "y", "z")
        out.write(f"% omega^{sup} for {seq.upper()} Euler angles ({kind})\n")
        out.write("\\begin{aligned}\n")
        for n, w in zip(names, omega):
            out.write(f"  \\omega_{{{n}}}^{{{sup}}} &= {sp.latex(w)} \\\\\n")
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


def _cmd_derive_euler(args) -> int:
    _print_euler(args.sequence, args.frame, not args.extrinsic, args.format, sys.stdout)
    return 0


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

    der = sub.add_parser("derive", help="derive closed forms")
    dsub = der.add_subparsers(dest="target", metavar="TARGET")
    e = dsub.add_parser("euler", help="angular velocity of Euler angles, omega = E q_dot")
    e.add_argument("sequence", help="one of ZYZ ZXZ YXY YZY XYX XZX XYZ XZY YXZ YZX ZXY ZYX")
    e.add_argument("--frame", choices=("space", "body"), default="space")
    e.add_argument("--extrinsic", action="store_true", help="fixed-axis (extrinsic) angles")
    e.add_argument("--format", choices=("text", "latex"), default="text")
    e.set_defaults(func=_cmd_derive_euler)
    der.set_defaults(func=None, parser=der)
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
    except KeyboardInterrupt:
        sys.stderr.write("symkin: interrupted\n")
        return 130
    except (SymkinError, ValueError, TypeError, OSError) as exc:
        if args.debug:
            raise
        sys.stderr.write(f"symkin: error: {exc}\n")
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
