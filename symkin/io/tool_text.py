r"""The ``[tool]`` table of a TOML robot file, written back from a chain's tool frame.

:func:`tool_table` is what :func:`symkin.io.robot_file.to_toml` calls for a
chain made with :meth:`symkin.SerialChain.with_tool` (a fixed frame {Tool}
after the DH rows): it writes the table
:func:`~symkin.io.robot_file.from_toml` reads, so that the chain read back
has the same tool transform and Jacobian.

* ``offset`` is the tool centre point's three coordinates in the last frame.
* The rotation is written as ``rotation = [[...], [...], [...]]`` when each
  entry is a number or expression of the file grammar (``+ - * /``, ``pi``:
  ``rot_z(pi/2)``'s 0 and ±1), else as ``rpy = [roll, pitch, yaw]`` (URDF's
  ``Rz(yaw) Ry(pitch) Rx(roll)``, radians), the angles recovered exactly from
  the matrix (``rot_z(pi/4) * rot_y(-1/5)`` gives ``["0", "-0.2", "pi/4"]``).
* A floating-point number (``with_tool(offset=[0.1, 0, 0])``) is written as
  its shortest decimal (``0.1``), which the reader takes as that exact
  decimal: the transform read back equals the float's to the last bit
  (as numbers), though SymPy's ``Float(0.1)`` and ``1/10`` differ as objects.
* ``name`` is the frame's name.

A rotation neither form can write (an angle the file grammar cannot express,
such as ``atan(1/3)``) is refused with a :class:`RobotFileError` naming it.

Examples
--------
>>> import sympy as sp
>>> from symkin import robots
>>> from symkin.spatial.rotations import rot_z
>>> arm = robots.planar_2r().with_tool(rot_z(sp.pi / 4), (sp.Rational(1, 10), 0, 0))
>>> print("\n".join(tool_table(arm.steps[-1])))
[tool]
offset = ["0.1", "0", "0"]
rpy = ["0", "0", "pi/4"]
name = "Tool"
"""

from __future__ import annotations

import sympy as sp

from ..core.coordinates import Coordinate
from ..errors import InputError
from ..model.joints import Fixed, rotation_part, translation_part
from .grammar import RobotFileError, expr_text, parse_number
from .safe_text import toml_string

__all__ = ["tool_table", "is_tool_step"]


def is_tool_step(step) -> bool:
    """Whether ``step`` is a tool frame as :func:`symkin.model.tool.with_tool` appends it.

    A fixed step not built from a DH row, whose constant transform is all in
    ``pre`` (``post`` the identity).

    Examples
    --------
    >>> from symkin import robots
    >>> arm = robots.planar_2r()
    >>> is_tool_step(arm.steps[-1]), is_tool_step(arm.with_tool(offset=(0, 0, 1)).steps[-1])
    (False, True)
    """
    return (isinstance(step.joint, Fixed) and step.dh is None
            and sp.ImmutableMatrix(step.post) == sp.ImmutableMatrix.eye(4))


def _exact(e, what: str):
    """``e`` with each float its shortest decimal, as the file will read it (an exact rational)."""
    e = sp.sympify(e)
    floats = e.atoms(sp.Float)
    if floats:
        e = e.xreplace({f: parse_number(repr(float(f)), f"to_toml: {what}") for f in floats})
    return e


def _text(e, what: str) -> str:
    """The file-grammar text of one entry of the tool, or a RobotFileError naming ``what``."""
    e = _exact(e, what)
    moving = sorted(str(s) for s in e.free_symbols if isinstance(s, Coordinate))
    if moving:
        raise RobotFileError(f"to_toml: the tool's {what} depends on the joint variable {moving[0]}; "
                             "a tool frame is constant")
    try:
        return expr_text(e)
    except RobotFileError as exc:
        raise RobotFileError(f"to_toml: the tool's {what}: {exc}") from None


def _written(e, what: str):
    """:func:`_text` of ``e``, or ``None`` where the file grammar cannot write it."""
    try:
        return _text(e, what)
    except RobotFileError:
        return None


def _angle_of(s, c):
    """The angle whose sine and cosine are ``s`` and ``c``: read off ``sin(a)``/``cos(a)`` (after a
    ``trigsimp`` of the two small entries if need be: ``sin(a)cos(b) - cos(a)sin(b)`` is ``sin(a - b)``),
    else ``atan2``."""
    for s_, c_ in ((s, c), (sp.trigsimp(s), sp.trigsimp(c))):
        for sign, sine in ((1, s_), (-1, -s_)):
            if isinstance(sine, sp.sin) and c_ == sp.cos(sine.args[0]):
                return sign * sine.args[0]
        if sp.count_ops(s) + sp.count_ops(c) > 40:   # trigsimp only small entries
            break
    return sp.atan2(s, c)


def _rpy(R):
    """``(roll, pitch, yaw)`` with ``R = Rz(yaw) Ry(pitch) Rx(roll)`` recovered exactly, or ``None``."""
    from ..spatial.rotations import rot_x, rot_y, rot_z

    minus = -R[2, 0]                                   # sin(pitch)
    pitch = minus.args[0] if isinstance(minus, sp.sin) else sp.asin(minus)
    cp = sp.cos(pitch)
    if cp == 0:                                        # pitch ±π/2: only yaw - roll counts; take roll = 0
        roll, yaw = sp.Integer(0), _angle_of(-R[0, 1], R[1, 1])
    else:
        roll, yaw = _angle_of(R[2, 1] / cp, R[2, 2] / cp), _angle_of(R[1, 0] / cp, R[0, 0] / cp)
    try:
        back = rot_z(yaw) * rot_y(pitch) * rot_x(roll)
    except (InputError, TypeError, ValueError):  # an angle the rotations refuse (past 2π): no roll-pitch-yaw
        return None
    if back == R:
        return roll, pitch, yaw
    if R.free_symbols or back.free_symbols:
        return None
    diff = max(abs(complex(sp.N(e, 40))) for e in back - R)
    return (roll, pitch, yaw) if diff < 1e-30 else None


def tool_table(step) -> list[str]:
    """The lines of the ``[tool]`` table that :func:`~symkin.io.robot_file.from_toml` reads back as ``step``.

    Parameters
    ----------
    step : Step
        The chain's tool frame (:func:`is_tool_step`).

    Returns
    -------
    list of str
        ``[tool]``, then ``offset`` (if not zero), ``rotation`` or ``rpy``
        (if not the identity) and ``name``.

    Raises
    ------
    RobotFileError
        For an offset or rotation the file grammar cannot write (a function
        other than a roll-pitch-yaw, a joint variable), naming which.

    Examples
    --------
    >>> from symkin import robots
    >>> arm = robots.planar_2r().with_tool([[0, -1, 0], [1, 0, 0], [0, 0, 1]], (0.05, 0, 0), name="TCP")
    >>> print("\\n".join(tool_table(arm.steps[-1])))
    [tool]
    offset = ["0.05", "0", "0"]
    rotation = [["0", "-1", "0"], ["1", "0", "0"], ["0", "0", "1"]]
    name = "TCP"
    """
    R, p = sp.ImmutableMatrix(rotation_part(step.pre)), translation_part(step.pre)
    lines = ["[tool]"]
    if not p.is_zero_matrix:
        lines.append("offset = [" + ", ".join(f'"{_text(e, "offset " + "xyz"[k])}"' for k, e in enumerate(p)) + "]")
    if R != sp.ImmutableMatrix.eye(3):
        moving = sorted(str(x) for x in R.free_symbols if isinstance(x, Coordinate))
        if moving:
            raise RobotFileError(f"to_toml: the tool's rotation depends on the joint variable {moving[0]}; "
                                 "a tool frame is constant")
        texts = [[_written(R[i, j], f"rotation [{i}, {j}]") for j in range(3)] for i in range(3)]
        bad = next(((i, j) for i in range(3) for j in range(3) if texts[i][j] is None), None)
        if bad is None:
            lines.append("rotation = [" + ", ".join("[" + ", ".join(f'"{t}"' for t in r) + "]" for r in texts) + "]")
        else:
            rpy = _rpy(sp.ImmutableMatrix(R.applyfunc(lambda e: _exact(e, "rotation"))))
            angles = [_written(a, n) for a, n in zip(rpy or (), ("roll", "pitch", "yaw"))]
            if rpy is None or None in angles:
                raise RobotFileError(
                    f"to_toml: the tool's rotation has entries the robot-file grammar cannot write (only + - * / "
                    f"and pi; entry [{bad[0]}, {bad[1]}] is {sp.sstr(R[bad])}) and is not Rz(yaw) Ry(pitch) "
                    "Rx(roll) of angles it can write; give the tool as such a roll-pitch-yaw or as a matrix of "
                    "numbers")
            lines.append("rpy = [" + ", ".join(f'"{t}"' for t in angles) + "]")
    lines.append(f"name = {toml_string(step.name or 'Tool')}")
    return lines
