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
``symkin derive ROBOT --what dynamics [--steps] [--format text|latex|python|c]``
    ``symkin derive ROBOT --what base-parameters`` (the base inertial parameters, regrouped)
    The equations of motion of a robot with inertial parameters (a URDF's
    ``<inertial>``, a TOML file's inertia rows, a catalogue robot's published
    ones): ``T``, ``U``, ``M``, the Christoffel symbols, ``C``, ``g`` (with
    ``--steps`` also the Newton-Euler recursion frame by frame); ``python``/``c``
    write ``tau(q, q_dot, q_ddot)``, ``M(q)`` and ``g(q)`` as code.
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

The command's parts: :mod:`symkin.cli.commands` (the sub-commands),
:mod:`symkin.cli.robot_args` (ROBOT, ``--tip``, ``--frame``, ``--tool``),
:mod:`symkin.cli.emission` (documents, code, ``-o``) and :mod:`symkin.cli.usage`
(the usage error and its one-line parser); this module holds the parser and :func:`main`.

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

from ..errors import SymkinError
from ..version import __version__
from .commands import cmd_demo, cmd_derive, cmd_robots
from .usage import Parser, Usage, one_line

__all__ = ["main"]


def _parser() -> argparse.ArgumentParser:
    p = Parser(
        prog="symkin",
        description="Symbolic velocity kinematics of manipulators, in the lecture's notation.",
    )
    p.add_argument("--version", action="version", version=f"symkin {__version__}")
    p.add_argument("--debug", action="store_true", help="show tracebacks on errors")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    d = sub.add_parser("demo", help="derive the lecture's Z-Y-Z angular velocities (eqs. 6, 8)")
    d.set_defaults(func=cmd_demo)

    r = sub.add_parser("robots", help="list the robot catalogue")
    r.set_defaults(func=cmd_robots)

    der = sub.add_parser(
        "derive",
        help="derive closed forms for a robot or Euler angles",
        description="symkin derive [ROBOT] ...: a catalogue robot (default planar-3r); "
                    "symkin derive euler SEQ: angular velocity of Euler angles.",
    )
    der.add_argument("target", nargs="?", metavar="ROBOT",
                     help="catalogue name (symkin robots), a robot file (.toml, .urdf), or 'euler'")
    der.add_argument("sequence", nargs="?", metavar="SEQ", help="Euler sequence, after 'euler' (e.g. ZYZ)")
    der.add_argument("--what", choices=("velocities", "jacobian", "singularities", "statics", "fk", "dynamics",
                                        "base-parameters", "constraints", "all"),
                     help="serial robots: velocities (default), jacobian, singularities, statics, fk, dynamics "
                          "(needs inertial parameters), base-parameters (the identifiable combinations of the "
                          "inertial parameters, regrouped); "
                          "parallel mechanisms: jacobian (default), constraints, singularities, all")
    der.add_argument("--frame", help="robot: frame number (negative: from the end) or link name (URDF: tool0) "
                                     "to describe the last frame's velocity in; a number that names another "
                                     "frame's link is refused; euler: space or body")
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
                          "each propagation step with its rotation and origin (eqs. 13-16, --what velocities); "
                          "--what dynamics: the Newton-Euler recursion frame by frame")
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
    der.set_defaults(func=cmd_derive)
    return p


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``symkin`` command; returns the exit code.

    Parameters
    ----------
    argv : list of str, optional
        The arguments after ``symkin``; default ``sys.argv[1:]``.

    Returns
    -------
    int
        0 success, 2 usage error (one line on stderr), 1 failure, 130 interrupted.

    Examples
    --------
    >>> from symkin.cli import main
    >>> main(["derive", "planar-2r", "--frame", "tool0"])   # a usage error: one line on stderr
    2
    """
    if sys.stdout is None:  # started with its standard output closed (``symkin demo >&-``)
        if sys.stderr is not None:
            sys.stderr.write("symkin: error: standard output is closed: nothing can be printed\n")
        return 1
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help, --version
        return int(exc.code or 0)
    except Usage as exc:
        sys.stderr.write(f"symkin: usage error: {one_line(exc)}\n")
        return 2
    if getattr(args, "func", None) is None:
        (getattr(args, "parser", None) or parser).print_help()
        return 2
    try:
        return args.func(args)
    except Usage as exc:
        sys.stderr.write(f"symkin: usage error: {one_line(exc)}\n")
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
        sys.stderr.write(f"symkin: error: {one_line(exc)}\n")
        return 1
    except Exception as exc:  # a bug: still one line; --debug shows the traceback
        if args.debug:
            raise
        sys.stderr.write(f"symkin: error: {type(exc).__name__}: {one_line(exc)} (symkin --debug ... shows where)\n")
        return 1
