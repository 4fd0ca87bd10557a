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

__all__ = ["prefers_program", "auto_form", "form_line", "resolve_form", "FORMS", "PROGRAM_DOF", "TILT_JOINTS", "constant_trig"]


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

    Constant steps after the last moving joint are not counted: a fixed
    tail of tool frames is applied to the last moving frame's Jacobian as
    a twist transformation (:mod:`symkin.kinematics.tool_tail`), so it
    adds nothing. Measured on the published URDFs of example-robot-data
    (``benchmarks/bench_urdf_tips.py``, CPU s of ``{}^0J`` with ``auto``,
    on a loaded two-core machine): Panda to ``panda_hand`` 2.2 and to
    ``panda_hand_tcp`` 2.4-2.7 closed (55 and 92 s before the tail was
    reduced), xArm7 2.3, UR5 ``tool0`` 0.7, Baxter's 4 joints and one
    tilt 2.1-2.9, 5 and one 6.9-8.8 (closed); its 7-joint arms and the
    Panda's 8-joint fingers (one tilt each) take the program, 0.3-0.5.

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
    return auto_form(chain)[0] == "program"


def auto_form(chain) -> tuple[str, str]:
    """``(form, why)``: what :func:`prefers_program` decides and the reason in words, before anything is derived.

    The reason names what the estimate counted, as the ``symkin`` command's
    progress line prints it (``"7 joints, 1 tilted constant rotation"``,
    ``"decimal angles before the last joint"``). Constant steps after the
    last moving joint (a flange, a hand, a TCP) are not counted: the
    Jacobian of that fixed tail is the last moving frame's moved rigidly
    (:mod:`symkin.kinematics.tool_tail`).

    Examples
    --------
    >>> from symkin import robots
    >>> auto_form(robots.puma560())
    ('closed', '6 joints, no tilted constant rotation')
    >>> import sympy as sp
    >>> from symkin import SerialChain, coordinates
    >>> q = coordinates("q_1:8")
    >>> rows = [{"theta": q[0]}] + [{"alpha": sp.pi / 2, "a": 1, "theta": qi} for qi in q[1:]]
    >>> rows[3]["alpha"] = sp.pi / 4
    >>> auto_form(SerialChain.from_dh(rows))
    ('program', '7 joints, 1 tilted constant rotation')
    >>> auto_form(SerialChain.from_dh(rows).with_tool(sp.Matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]]) / 1))
    ('program', '7 joints, 1 tilted constant rotation')
    """
    n, t = chain.dof, tilts(chain)
    counted = f"{n} joint{'s' if n != 1 else ''}, " + (f"{t} tilted constant rotation{'s' if t != 1 else ''}"
                                                         if t else "no tilted constant rotation")
    if n + TILT_JOINTS * t >= PROGRAM_DOF:
        return "program", counted
    moving = [i for i, l in enumerate(chain.steps) if l.joint.moves is not None]
    for link in chain.steps[:moving[-1] + 1] if moving else ():  # a tool frame's tilt at the end is harmless
        parts = list(link.pre[:3, :3]) + list(link.post[:3, :3])
        angle = link.joint.value if link.joint.rotates else None
        if angle is not None:
            parts += [sp.cos(angle), sp.sin(angle)]
        if any(constant_trig(e) or any(f not in (0, 1, -1) for f in sp.sympify(e).atoms(sp.Float))
               for e in parts):
            return "program", f"{n} joints, decimal angles before the last joint"
    return "closed", counted


def form_line(chain, what: str, form: str = "auto") -> str:
    """The ``symkin`` command's progress line: which form a derivation takes and why (:func:`auto_form`).

    Examples
    --------
    >>> from symkin import robots
    >>> form_line(robots.puma560(), "jacobian")
    'puma560: jacobian in closed form (6 joints, no tilted constant rotation)'
    >>> form_line(robots.puma560(), "jacobian", "program")
    'puma560: jacobian as a program (--form program)'
    """
    if what == "singularities":
        return f"{chain.name}: singularities from closed forms (a determinant needs the closed-form Jacobian)"
    taken, why = auto_form(chain) if form == "auto" else (form, f"--form {form}")
    return f"{chain.name}: {what} {'as a program' if taken == 'program' else 'in closed form'} ({why})"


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
