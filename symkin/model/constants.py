r"""Named constants: a chain's constant lengths as parameters ``l_1, l_2, …`` with their values.

A chain read from a URDF holds its lengths as exact rationals of the file's
decimals (``0.10915`` is ``2183/20000``), and every derived expression
carries them: ``−2183/20000 − 823 c_6/10000``. :func:`name_constants` gives
the same chain with each distinct constant length replaced by a positive
symbol whose value is kept in ``chain.parameters``, so derivations print as
``−l_4 − l_6 c_6`` and ``chain.subs(chain.parameters)`` gives the numbers
back exactly.

What is named
    The translation parts (the three entries of the last column) of each
    step's constant transforms ``pre`` and ``post``: each entry that is a
    nonzero number. Entries of equal magnitude share one symbol, and the
    sign stays in the expression (``-0.425`` and ``0.425`` are ``-l_2`` and
    ``l_2``). Rotations are kept as they are (a URDF's are exact multiples
    of π/4, or floats for other angles), and so are joint motions (a
    prismatic ``<mimic>`` offset stays a number). Steps built from a DH row
    are left alone: their constants are the entries of their DH table.

The names
    ``l_k`` (a length), numbered ``k = 1, 2, …`` in order of first
    appearance along the chain: step by step from the base, ``pre`` before
    ``post``, x before y before z. ``l`` is neither the letter of a joint
    variable (``theta_i``, ``d_i``) nor of the tip wrench (``f_x`` …
    ``n_z``), so a name never stands for two things; a name the chain
    already uses (a parameter, a coordinate, any symbol of its steps) is
    skipped, the count going on to the next free one.

Examples
--------
>>> from symkin.io.urdf import from_urdf
>>> from symkin.model.constants import name_constants, named_constants
>>> arm = from_urdf('''<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
...   <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
...     <origin xyz="0 0 0.089159"/></joint>
...   <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
...     <origin xyz="-0.425 0 0.089159"/></joint></robot>''')
>>> named = name_constants(arm)
>>> named.parameters
{l_1: 89159/1000000, l_2: 17/40}
>>> named.origin(2).T
Matrix([[-l_2*cos(theta_1), -l_2*sin(theta_1), 2*l_1]])
>>> named.subs(named.parameters).origin(2) == arm.origin(2)
True
>>> [(c.symbol, c.uses) for c in named_constants(arm)][1]
(l_2, (ConstantUse(frame=2, where='pre', axis='x', sign=-1),))
"""

from __future__ import annotations

import dataclasses
from typing import NamedTuple

import sympy as sp

from ..errors import InputTypeError
from .joints import transform, rotation_part, translation_part

__all__ = ["name_constants", "named_constants", "NamedConstant", "ConstantUse", "LETTER"]

#: The letter of the named lengths: ``l_1``, ``l_2``, …
LETTER = "l"


class ConstantUse(NamedTuple):
    """Where a named constant stands: entry ``axis`` of the translation of step ``frame``'s ``where``.

    Attributes
    ----------
    frame : int
        The step (1-based: it takes frame {frame-1} to {frame}).
    where : {"pre", "post"}
        The constant transform before or after the joint's motion (a
        URDF joint's ``<origin>`` is its ``pre``).
    axis : {"x", "y", "z"}
    sign : {1, -1}
        The entry is ``sign · symbol``.

    Examples
    --------
    >>> from symkin import SerialChain, coordinates
    >>> from symkin.model.constants import named_constants
    >>> from symkin.model.joints import Revolute, Step, transform
    >>> q1, q2 = coordinates("theta_1 theta_2")
    >>> arm = SerialChain((Step(Revolute(q1)), Step(Revolute(q2), transform(p=(0, -0.5, 0)))))
    >>> named_constants(arm)[0].uses
    (ConstantUse(frame=2, where='pre', axis='y', sign=-1),)
    """

    frame: int
    where: str
    axis: str
    sign: int


class NamedConstant(NamedTuple):
    """A constant length of a chain with its name: ``symbol = value`` (``value > 0``), used at ``uses``.

    Attributes
    ----------
    symbol : Symbol
        ``l_k``, positive (module docstring).
    value : Expr
        The magnitude, exactly as the chain has it.
    uses : tuple of ConstantUse
        Every entry it stands for, signed.

    Examples
    --------
    >>> from symkin import SerialChain, coordinates
    >>> from symkin.model.constants import named_constants
    >>> from symkin.model.joints import Revolute, Step, transform
    >>> q1, q2 = coordinates("theta_1 theta_2")
    >>> arm = SerialChain((Step(Revolute(q1), transform(p=(0, 0, 0.5))), Step(Revolute(q2), transform(p=(0.5, 0, 0)))))
    >>> c, = named_constants(arm)
    >>> c.symbol, c.value, c.symbol.is_positive, len(c.uses)
    (l_1, 0.500000000000000, True, 2)
    """

    symbol: sp.Symbol
    value: sp.Expr
    uses: tuple


def _used_names(chain) -> set:
    names = {str(k) for k in chain.parameters}
    for step in chain.steps:
        for M in (step.pre, step.post, step.joint.motion()):
            names.update(s.name for s in M.free_symbols)
    names.update(q.name for q in chain.coordinates)
    return names


def _magnitude(e):
    """``(|e|, sign)`` of a nonzero real number entry, or ``None`` for anything else."""
    e = sp.sympify(e)
    if not e.is_number or e.is_zero or not e.is_comparable:
        return None
    return (e, 1) if e > 0 else (-e, -1)


def named_constants(chain) -> tuple:
    """The constants :func:`name_constants` names, in order: a tuple of :class:`NamedConstant`.

    Parameters
    ----------
    chain : ChainModel
        Any chain (a :class:`~symkin.io.urdf.URDFChain`, a chain of
        :class:`~symkin.model.joints.Step` values); steps built from DH rows
        are skipped.

    Returns
    -------
    tuple of NamedConstant
        One per distinct magnitude, numbered in order of first appearance
        (module docstring), each with the places it stands.

    Raises
    ------
    InputTypeError
        If ``chain`` is not a chain (has no ``steps``).

    Examples
    --------
    >>> from symkin import SerialChain, coordinates
    >>> from symkin.model.joints import Revolute, Step, transform
    >>> q, = coordinates("theta_1")
    >>> arm = SerialChain((Step(Revolute(q), transform(p=(0.5, 0, -0.5))),))
    >>> c, = named_constants(arm)
    >>> c.symbol, c.value, [u.sign for u in c.uses]
    (l_1, 0.500000000000000, [1, -1])
    """
    steps = getattr(chain, "steps", None)
    if not isinstance(steps, tuple):
        raise InputTypeError(f"named_constants takes a chain, not {type(chain).__name__}")
    used = _used_names(chain)
    found: dict = {}          # magnitude -> [uses]
    for i, step in enumerate(steps, start=1):
        if step.dh is not None:
            continue
        for where in ("pre", "post"):
            p = translation_part(getattr(step, where))
            for k, e in enumerate(p):
                m = _magnitude(e)
                if m is not None:
                    found.setdefault(m[0], []).append(ConstantUse(i, where, "xyz"[k], m[1]))
    out, k = [], 0
    for value, uses in found.items():
        k += 1
        while f"{LETTER}_{k}" in used:
            k += 1
        out.append(NamedConstant(sp.Symbol(f"{LETTER}_{k}", positive=True), value, tuple(uses)))
    return tuple(out)


def name_constants(chain):
    r"""The same chain with each distinct constant length a positive symbol ``l_k``, its value a parameter.

    The returned chain's ``parameters`` are the given chain's plus
    ``{l_k: value}`` (exact, as the chain had them), so
    ``named.subs(named.parameters)`` is the original chain's geometry and
    derivations of ``named`` are the original's with the values written as
    names. What is named and how the names are chosen: the module
    docstring (translations of ``pre``/``post`` only; rotations and DH
    rows untouched; ``l_k`` skips names the chain uses).

    Parameters
    ----------
    chain : ChainModel

    Returns
    -------
    ChainModel
        A chain of the class the given one derives (a
        :class:`~symkin.io.urdf.URDFChain` gives a plain
        :class:`~symkin.chain.SerialChain`), same name and simplifier, each
        step keeping its other fields (names, joint). A chain with no
        constant length is returned unchanged.

    Raises
    ------
    InputTypeError
        If ``chain`` is not a chain.

    Examples
    --------
    >>> from symkin import SerialChain, coordinates
    >>> from symkin.model.joints import Revolute, Step, transform
    >>> q1, q2 = coordinates("theta_1 theta_2")
    >>> arm = SerialChain((Step(Revolute(q1)), Step(Revolute(q2), transform(p=(0.3, 0, 0))),
    ...                    Step(Revolute(coordinates("theta_3")[0]), transform(p=(-0.3, 0.1, 0)))))
    >>> named = name_constants(arm)
    >>> named.parameters
    {l_1: 0.300000000000000, l_2: 0.100000000000000}
    >>> named.steps[2].pre[:3, 3].T      # the sign stays in the expression
    Matrix([[-l_1, l_2, 0]])

    References
    ----------
    Ghosal, lecture 19: the link lengths and offsets of eqs. 13–18 as symbols.
    """
    constants = named_constants(chain)
    if not constants:
        return chain
    entry = {}
    for c in constants:
        for u in c.uses:
            entry[(u.frame, u.where, "xyz".index(u.axis))] = u.sign * c.symbol
    steps = []
    for i, step in enumerate(chain.steps, start=1):
        new = {}
        for where in ("pre", "post"):
            T = getattr(step, where)
            p = [entry.get((i, where, k), e) for k, e in enumerate(translation_part(T))]
            if p != list(translation_part(T)):
                new[where] = transform(rotation_part(T), p)
        steps.append(dataclasses.replace(step, **new) if new else step)
    params = dict(chain.parameters)
    params.update({c.symbol: c.value for c in constants})
    return chain.remake(tuple(steps), parameters=params)
