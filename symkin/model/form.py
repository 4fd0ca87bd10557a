"""The one rule that picks a result's form: a closed form or a program of named intermediates.

Every ``form=`` argument (the chain's methods, the free functions of
:mod:`symkin.kinematics`, the documents and the ``symkin`` command) goes
through :func:`resolve_form`; :func:`prefers_program` decides ``"auto"``
from the model alone, before anything is derived.

References
----------
Ghosal, lecture 19, eqs. 13-16 (what is propagated, in either form).
"""

from __future__ import annotations

import sympy as sp

from ..errors import InputError

__all__ = ["prefers_program", "resolve_form", "FORMS", "PROGRAM_DOF", "TILT_JOINTS", "constant_trig"]


#: ``form="auto"`` takes the program form from this many joints on (closed forms below).
PROGRAM_DOF = 9


#: What one tilted constant rotation costs a closed form, in joints (see :func:`prefers_program`).
TILT_JOINTS = 2


def tilts(chain) -> int:
    """Constant rotations before the last moving joint that are not axis permutations (an entry not 0 or ±1)."""
    moving = [i for i, s in enumerate(chain.steps) if s.joint.moves is not None]
    return sum(any(e not in (0, 1, -1) for e in M[:3, :3])
               for link in (chain.steps[:moving[-1] + 1] if moving else ()) for M in (link.pre, link.post))


def prefers_program(chain) -> bool:
    """What ``form="auto"`` picks: the program form for :data:`PROGRAM_DOF` joints or more (a tilted constant
    rotation counting as :data:`TILT_JOINTS` joints), or for inexact angles.

    A chain whose constant rotations before its last joint carry decimals
    that are not exactly 0 or ±1 (an unsnapped URDF's ``rpy="1.5708 0
    0.3"``, a DH ``α`` written as ``0.2618``) takes the program form at any
    length: its numbers fold as
    the propagation goes, where a closed form keeps every ``cos(0.2618)``
    residue and its simplification stalls (a 6-axis URDF: 16 s and 13,000
    operations closed, 0.3 s and 283 as a program). Mimic joints and
    joints ``θ = c q + o`` enter the program through their
    :attr:`~symkin.model.joints.Joint.coefficient` like any other.

    The size of the closed form is estimated before anything is derived:
    ``dof + TILT_JOINTS × tilts``, where a tilt is a constant rotation
    before the last joint that is not an axis permutation (an entry other
    than 0 and ±1: Baxter's shoulder mounted at π/4, a DH twist of π/6).
    Each mixes two axes' components in every column after it, and the
    closed form's simplification grows with both: measured (CPU s, closed
    ``{}^0J``) 7 joints and no tilt 1.4 (Panda), 7 and one 20-48 (Panda,
    iiwa, Gen3 with a π/4 tilt; Baxter's left arm 47), 6 and one 3.5-7
    (PUMA, UR5, Stanford), 6 and two 10-25, 3-4 and two 1 or less.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.model.form import prefers_program
    >>> prefers_program(robots.puma560()), prefers_program(robots.puma560(numeric=True))
    (False, False)
    >>> from symkin.robots.random_chains import random_dh_chain
    >>> prefers_program(random_dh_chain(PROGRAM_DOF))
    True
    >>> import sympy as sp
    >>> from symkin import SerialChain, coordinates
    >>> q = coordinates("q_1:8")
    >>> rows = [{"theta": q[0]}] + [{"alpha": sp.pi / 2, "a": 1, "theta": qi} for qi in q[1:]]
    >>> prefers_program(SerialChain.from_dh(rows))
    False
    >>> rows[3]["alpha"] = sp.pi / 4         # 7 joints and one tilt
    >>> prefers_program(SerialChain.from_dh(rows))
    True
    """
    if chain.dof + TILT_JOINTS * tilts(chain) >= PROGRAM_DOF:
        return True
    moving = [i for i, l in enumerate(chain.steps) if l.joint.moves is not None]
    for link in chain.steps[:moving[-1] + 1] if moving else ():  # a tool frame's tilt at the end is harmless
        parts = list(link.pre[:3, :3]) + list(link.post[:3, :3])
        angle = link.joint.value if link.joint.rotates else None
        if angle is not None:
            parts += [sp.cos(angle), sp.sin(angle)]
        if any(constant_trig(e) or any(f not in (0, 1, -1) for f in sp.sympify(e).atoms(sp.Float))
               for e in parts):
            return True
    return False


#: The values ``form=`` takes wherever a result can be a closed form or a program.
FORMS = ("auto", "closed", "program")


def resolve_form(chain, form: str, *, program_allowed: bool = True) -> str:
    """``"closed"`` or ``"program"``: the one rule every ``form=`` argument goes through.

    ``"auto"`` takes the program where :func:`prefers_program` does and
    ``program_allowed`` (the program form is the last frame's origin with
    all six rows: a ``point``, ``link`` or ``task`` keeps the closed form);
    ``"program"`` where it is not allowed is refused.

    Raises
    ------
    ValueError
        For a value that is not one of :data:`FORMS`.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.robots.random_chains import random_dh_chain
    >>> resolve_form(robots.puma560(), "auto"), resolve_form(random_dh_chain(12), "auto")
    ('closed', 'program')
    >>> resolve_form(robots.puma560(), "fast")
    Traceback (most recent call last):
    ...
    symkin.InputError: form must be 'auto', 'closed' or 'program', not 'fast'
    """
    if form not in FORMS:
        raise InputError(f"form must be 'auto', 'closed' or 'program', not {form!r}")
    if form == "auto":
        return "program" if program_allowed and prefers_program(chain) else "closed"
    return form


def constant_trig(e) -> set:
    """``cos(3927/2500)``, ``sin(0.2618)``: trigonometric functions of a number that SymPy left unevaluated."""
    return {f for f in sp.sympify(e).atoms(sp.sin, sp.cos, sp.tan) if f.args[0].is_number}
