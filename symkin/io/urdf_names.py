r"""Coordinates of a URDF chain: numbered (``theta_1``, ``d_2``) or named after the URDF joints.

:func:`symkin.io.urdf.from_urdf` gives each coordinate a name in one of two
ways (its ``naming=``):

``"numbered"`` (the default)
    ``theta_i`` for a revolute or continuous joint, ``d_i`` for a prismatic
    one, ``i = 1 … n`` counting the coordinates along the chain: fixed
    joints and ``<mimic>`` joints (which have no coordinate of their own)
    are not counted, so a ROS ``world_joint`` in front of a UR5 leaves its
    variables ``theta_1 … theta_6``. A ``<mimic>`` joint whose source joint
    is off the chain carries the source's coordinate, and that takes the
    next number.

``"joints"``
    ``q_<joint>``: ``shoulder_pan_joint`` moves by ``q_shoulder_pan_joint``
    (LaTeX ``q_{shoulder pan joint}``, rate ``\dot{q}_{shoulder pan
    joint}``, compact cosine ``c_{shoulder,pan,joint}``). The ``q_`` in
    front makes every name a valid Python, C and SymPy identifier (a joint
    may be called ``1`` or ``lambda``), sets the joint's name as the
    subscript of one letter (the joint's own name as a SymPy symbol would
    print as the italic word ``shoulder`` with subscripts ``pan joint``),
    and keeps clear of symkin's own names (``c_1``, ``s_1``, ``l_1``,
    ``theta_1``). A ``<mimic>`` joint carrying its off-chain source's
    coordinate names it after the source joint.

    The joint's name is mapped character by character: ASCII letters and
    digits are kept; every run of other characters (``_``, ``-``, ``.``,
    ``/``, a space, any non-ASCII letter) becomes one ``_``, and ``_`` at
    either end is dropped: ``arm/joint-1`` → ``q_arm_joint_1``,
    ``__elbow__`` → ``q_elbow``. Refused with a
    :class:`~symkin.io.grammar.RobotFileError`: a name with no ASCII letter
    or digit (``"１"``, ``"--"``), one longer than :data:`MAX_SYMBOL_CHARS`
    characters after mapping, two joints whose names map to the same
    symbol (``arm-1`` and ``arm.1``), and a name that is another's rate
    (``x_dot`` beside ``x``: ``q_x_dot`` is the rate of ``q_x``).

Examples
--------
>>> from symkin.io.urdf_names import joint_symbol_name
>>> joint_symbol_name("shoulder_pan_joint"), joint_symbol_name("arm/joint-1")
('q_shoulder_pan_joint', 'q_arm_joint_1')
"""

from __future__ import annotations

import re

from ..core.coordinates import Coordinate
from .grammar import RobotFileError

__all__ = ["NAMINGS", "MAX_SYMBOL_CHARS", "joint_symbol_name", "Numbering"]

#: The values of ``from_urdf(naming=...)``.
NAMINGS = ("numbered", "joints")
#: Longest coordinate name ``naming="joints"`` makes (``q_`` and the mapped joint name).
MAX_SYMBOL_CHARS = 64

_OTHER = re.compile(r"[^A-Za-z0-9]+")
_RATE = re.compile(r"(.+)_(?:dot|ddot|d\d+)")


def _show(name) -> str:
    r = repr(name)
    return r if len(r) <= 60 else r[:57] + "...'"


def joint_symbol_name(joint: str) -> str:
    """The coordinate name ``naming="joints"`` gives the joint ``joint`` (module docstring).

    Raises
    ------
    RobotFileError
        For a name with no ASCII letter or digit, or too long once mapped.

    Examples
    --------
    >>> from symkin.io.urdf_names import joint_symbol_name
    >>> joint_symbol_name("__elbow__"), joint_symbol_name("1")
    ('q_elbow', 'q_1')
    >>> joint_symbol_name("--")
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: joint '--': naming='joints' needs an ASCII letter or digit in the joint's name to name its coordinate after (use naming='numbered')
    """
    ident = _OTHER.sub("_", joint).strip("_")
    if not ident:
        raise RobotFileError(f"joint {_show(joint)}: naming='joints' needs an ASCII letter or digit in the joint's "
                             "name to name its coordinate after (use naming='numbered')")
    name = "q_" + ident
    if len(name) > MAX_SYMBOL_CHARS:
        raise RobotFileError(f"joint {_show(joint)}: its coordinate name would have {len(name)} characters, more "
                             f"than {MAX_SYMBOL_CHARS} (use naming='numbered')")
    return name


class Numbering:
    """Hands out the chain's coordinates in order, numbered or named after joints, checking the names.

    Parameters
    ----------
    naming : {"numbered", "joints"}
        How coordinates are named (module docstring; :data:`NAMINGS`).

    Attributes
    ----------
    naming : str
    count : int
        How many coordinates were handed out.
    owner : dict
        Coordinate name → joint name, for ``naming="joints"``.

    Raises
    ------
    RobotFileError
        For a ``naming`` not in :data:`NAMINGS`.

    Examples
    --------
    >>> from symkin.io.urdf_names import Numbering
    >>> numbers = Numbering("numbered")
    >>> numbers.coordinate("R", "shoulder"), numbers.coordinate("P", "slide"), numbers.count
    (theta_1, d_2, 2)
    >>> Numbering("names")
    Traceback (most recent call last):
    ...
    symkin.RobotFileError: naming must be 'numbered' or 'joints', not 'names'
    """

    def __init__(self, naming):
        if naming not in NAMINGS:
            raise RobotFileError(f"naming must be 'numbered' or 'joints', not {naming!r}")
        self.naming, self.count, self.owner = naming, 0, {}

    def coordinate(self, kind: str, joint: str) -> Coordinate:
        """The next coordinate: of a revolute (``"R"``) or prismatic (``"P"``) joint named ``joint``.

        Parameters
        ----------
        kind : {"R", "P"}
            The joint's type (``theta_i`` or ``d_i`` when numbered).
        joint : str
            The URDF joint's name (the coordinate's name when ``naming="joints"``).

        Returns
        -------
        Coordinate

        Raises
        ------
        RobotFileError
            With ``naming="joints"``: the name cannot name a coordinate
            (:func:`joint_symbol_name`), two joints give the same coordinate,
            or one coordinate would be the name of another's rate.

        Examples
        --------
        >>> from symkin.io.urdf_names import Numbering
        >>> named = Numbering("joints")
        >>> named.coordinate("R", "shoulder_pan_joint"), named.coordinate("R", "elbow")
        (q_shoulder_pan_joint, q_elbow)
        >>> named.coordinate("R", "shoulder-pan-joint")
        Traceback (most recent call last):
        ...
        symkin.RobotFileError: joints 'shoulder_pan_joint' and 'shoulder-pan-joint' both give the coordinate q_shoulder_pan_joint with naming='joints' (use naming='numbered', or rename one)
        """
        self.count += 1
        if self.naming == "numbered":
            return Coordinate(f"{'theta' if kind == 'R' else 'd'}_{self.count}")
        name = joint_symbol_name(joint)
        if name in self.owner:
            raise RobotFileError(f"joints {_show(self.owner[name])} and {_show(joint)} both give the coordinate "
                                 f"{name} with naming='joints' (use naming='numbered', or rename one)")
        taken = dict(self.owner, **{name: joint})
        for other, whose in taken.items():   # one name the rate of another: q_x_dot beside q_x
            rate = _RATE.fullmatch(other)
            if rate and rate.group(1) in taken and (name in (other, rate.group(1))):
                raise RobotFileError(f"joint {_show(whose)} gives the coordinate {other}, the name of a rate of "
                                     f"{rate.group(1)} (joint {_show(taken[rate.group(1)])}); use "
                                     "naming='numbered', or rename one")
        self.owner[name] = joint
        return Coordinate(name)
