"""The robot arguments of ``symkin derive``: ROBOT (a catalogue name or a robot file) with ``--tip`` and
``--no-snap``, ``--frame`` (a frame number or a link's name) and ``--tool``; and the note on stderr of what a
URDF's decimals were taken as.

Examples
--------
>>> from symkin.cli.robot_args import robot, robot_frame
>>> arm, source = robot("planar-3r", None)
>>> arm.name, source, robot_frame(arm, "-1"), robot_frame(arm, "Tool")
('planar-3r', None, 4, 4)
"""

from __future__ import annotations

import os
import pathlib
import sys

import sympy as sp

from ..errors import FrameIndexError
from ..output import printable
from .usage import Usage

__all__ = ["robot", "load", "robot_frame", "with_tool", "report_snapped"]


def robot(target: str, tip: str | None, snap: bool = True):
    """``(mechanism, file or None)``: a catalogue name (serial or closed), or a robot file (.toml, .urdf).

    Parameters
    ----------
    target : str
        A name of ``symkin robots`` or the path of a robot file.
    tip : str or None
        ``--tip``: the leaf link a branched URDF's chain ends at.
    snap : bool
        ``not --no-snap``: URDF decimals near multiples of pi/4 taken as exact.

    Raises
    ------
    Usage
        For a name that is no robot's (the message lists both catalogues) or ``--tip`` with a catalogue robot.

    Examples
    --------
    >>> from symkin.cli.robot_args import robot
    >>> robot("five-bar", None)[0].name
    '5-bar RRRRR'
    """
    from ..parallel.catalogue import get as closed
    from ..robots.serial import get as serial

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
            raise Usage(f"--tip chooses a branch of a URDF robot file; {target!r} is a catalogue robot")
        return mech, None
    if os.path.splitext(target)[1].lower() in (".toml", ".urdf", ".xml") or os.path.exists(target):
        return load(target, tip, snap), target
    raise Usage(f"{unknown}; or a .toml/.urdf robot file")


def _urdf_links(path):
    """``(links, leaves)`` of a URDF that :func:`symkin.io.robot_file.from_urdf` has already accepted."""
    from ..io.urdf import MAX_XML_DEPTH
    from ..io.xml_text import parse_xml, read_xml

    root = parse_xml(*read_xml(pathlib.Path(path)), MAX_XML_DEPTH)  # read again: as hardened as the first time
    links = [l.get("name") for l in root.findall("link")]
    parents = {p.get("link") for p in root.findall("joint/parent")}
    return links, [l for l in links if l not in parents]


def load(path: str, tip: str | None, snap: bool = True):
    """The serial chain of a robot file (.toml, .urdf), with the command's words in its errors.

    Parameters
    ----------
    path : str
    tip : str or None
        ``--tip``: a URDF's leaf link; a branched URDF without it is an error listing the leaves.
    snap : bool
        ``not --no-snap``.

    Raises
    ------
    RobotFileError
        For a bad file, a branched URDF without ``--tip`` or a ``--tip`` that is no link of it.
    Usage
        For ``--tip`` with a file that is not a URDF.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from symkin.cli.robot_args import load
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = pathlib.Path(d, "r.toml")
    ...     _ = p.write_text('name = "one"\\nvariables = ["q_1"]\\n[[rows]]\\ntheta = "q_1"\\n')
    ...     load(str(p), None).dof
    1
    """
    from ..io.robot_file import RobotFileError, from_urdf, load as load_file

    is_urdf = os.path.splitext(path)[1].lower() in (".urdf", ".xml")
    if tip is None:
        try:
            return from_urdf(pathlib.Path(path), snap=snap) if is_urdf and os.path.isfile(path) else load_file(path)
        except RobotFileError as exc:
            if "pass tip=" not in str(exc):
                raise
            leaves = ", ".join(_urdf_links(path)[1])
            raise RobotFileError(f"{path}: {str(exc).split(';')[0]}: choose a branch with --tip LINK "
                                 f"(a leaf link: {leaves})") from None
    if not is_urdf:
        raise Usage(f"--tip chooses a branch of a URDF robot file; {path} is not a .urdf")
    if not os.path.isfile(path):
        raise OSError(f"no such robot file: {path!r}")
    chain = from_urdf(pathlib.Path(path), tip=tip, snap=snap)
    links = _urdf_links(path)[0]
    if tip not in links:
        raise RobotFileError(f"{path}: --tip {tip!r} is not a link of the URDF (links: {', '.join(links)})")
    return chain


def with_tool(chain, text: str):
    """``--tool "x y z [roll pitch yaw]"``: :func:`symkin.io.robot_file.tool_argument`, a usage error if bad.

    Examples
    --------
    >>> from symkin.cli.robot_args import with_tool
    >>> from symkin.robots import planar_2r
    >>> with_tool(planar_2r(), "0.1 0 0").n_frames
    4
    """
    from ..io.robot_file import RobotFileError, tool_argument

    try:
        return chain.with_tool(*tool_argument(text))
    except RobotFileError as exc:
        raise Usage(str(exc)) from None


def _integer(text: str) -> int | None:
    try:
        return int(text)
    except ValueError:
        return None


def _reads(chain, text: str) -> tuple:
    """``(frame the number reads, frame the link name reads)``, each None where ``text`` reads as none."""
    number = _integer(text)
    if number is not None and not -chain.n_frames - 1 <= number <= chain.n_frames:
        number = None
    elif number is not None:
        number = chain.check_index(number)
    return number, chain.frame_names().get(text)


def _spelling(chain, frame: int) -> str | None:
    """A ``--frame`` text that reads as ``frame`` only: its number, its negative index or its link's name."""
    named = [n for n, k in chain.frame_names().items() if k == frame]
    for text in (str(frame), str(frame - chain.n_frames - 1), *named):
        if set(_reads(chain, text)) - {None} == {frame}:
            return text
    return None


def robot_frame(chain, text: str) -> int:
    """``--frame`` of a serial robot: a frame number (``3``, ``-1``, counted from the end) or a link's name.

    A URDF may name a link with digits (``<link name="3"/>``). A text that is both a frame number and a
    link's name is that frame when both readings agree, and a usage error naming both readings (and a
    spelling of each that is not ambiguous) when they differ. A number past the robot's frames that names
    a link is that link.

    Parameters
    ----------
    chain : SerialChain
    text : str
        The text after ``--frame``.

    Returns
    -------
    int
        The frame's index ``0 … n_frames``.

    Raises
    ------
    Usage
        For a joint's name, a name that is no link's, or a text whose two readings differ.
    FrameIndexError
        For a number out of range that names no link (an error of the robot, exit code 1).

    Examples
    --------
    >>> from symkin.cli.robot_args import robot_frame
    >>> from symkin.robots import planar_3r
    >>> robot_frame(planar_3r(), "2"), robot_frame(planar_3r(), "-2"), robot_frame(planar_3r(), "Tool")
    (2, 3, 4)
    """
    if _integer(text) is None:
        try:
            return chain.check_index(text)
        except FrameIndexError as exc:   # a joint's name, an unknown name: the command was misused
            raise Usage(f"--frame: {exc}") from None
    number, named = _reads(chain, text)
    if named is None or named == number:
        return chain.check_index(int(text)) if named is None else named   # out of range: an error of the robot
    if number is None:
        return named
    choose = [f"--frame {s} for {what}" for s, what in ((_spelling(chain, number), f"frame {number}"),
                                                         (_spelling(chain, named), f"link {text!r}")) if s]
    how = "; give " + " or ".join(choose) if choose else ""
    raise Usage(f"--frame: {text!r} is frame {number} and also the name of link {text!r} (frame {named}){how}")


def report_snapped(chain, path) -> None:
    """After a derivation: what of a URDF was taken as exact (its 1.5708 is pi/2), once, on stderr.

    Examples
    --------
    >>> from symkin.cli.robot_args import report_snapped
    >>> from symkin.robots import planar_2r
    >>> report_snapped(planar_2r(), None)   # a catalogue robot snapped nothing: no note
    """
    snapped = getattr(chain, "snapped", ())
    if snapped:
        shown = ", ".join(f"{s.joint} {s.field} {s.given} -> {sp.sstr(s.exact)}" for s in snapped[:4])
        more = f" and {len(snapped) - 4} more" if len(snapped) > 4 else ""
        sys.stderr.write(printable(f"symkin: took {len(snapped)} decimal value(s) of {path} as exact: {shown}{more} "
                                   "(--no-snap reads them as written)") + "\n")
