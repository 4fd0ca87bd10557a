r"""A tool frame: a constant step appended after a chain's last frame.

:func:`with_tool` is what :meth:`symkin.SerialChain.with_tool`, the
``[tool]`` table of a TOML robot file and ``symkin derive --tool`` call. The
tool frame {Tool} is a :class:`~symkin.model.joints.Fixed` step whose
constant transform is ``{}^{N}_{Tool}T = (R, p)``: ``R`` the rotation of
the tool's axes in the last frame's, ``p`` its origin (the TCP) in the last
frame's coordinates. A fixed tail costs the closed forms nothing
(:mod:`symkin.kinematics.tool_tail`).

References
----------
Ghosal, lecture 19, eqs. 17-18 (the tool frame {Tool}).

Examples
--------
>>> from symkin import robots
>>> arm = robots.planar_2r()
>>> tooled = with_tool(arm, offset=(0, 0, 1))
>>> tooled.n_frames, tooled.kinds[-1], tooled.frame_label(-1)
(4, 'fixed', 'Tool')
>>> tooled.origin(4)[2]
1
"""

from __future__ import annotations

import math
from dataclasses import replace

import sympy as sp

from ..errors import InputError, InputTypeError
from ..spatial.rotations import as_vector3, check_rotation
from .joints import Fixed, Step, transform

__all__ = ["with_tool"]


def with_tool(chain, rotation=None, offset=None, name: str = "Tool"):
    r"""A new chain: ``chain`` with a fixed tool frame appended after its last frame.

    Parameters
    ----------
    chain : ChainModel
    rotation : 3×3 matrix, optional
        ``{}^N_{Tool}R``, the tool's axes in the last frame {N} (exact,
        float or symbolic; checked as a rotation: orthonormal, ``det = +1``).
        Default the identity.
    offset : 3-vector, optional
        ``{}^NO_{Tool}``, the tool centre point in {N}'s coordinates (exact,
        float or symbolic). Default the origin.
    name : str
        The frame's name: ``"Tool"`` prints as {Tool} in formulas and
        documents (:meth:`~symkin.model.chain_model.ChainModel.frame_label`).
        A frame of the chain already so named (the catalogue's last DH row
        ``Tool``) gives the name up and is labelled by its number.

    Returns
    -------
    ChainModel
        Of the chain's class (a :class:`symkin.SerialChain` for a
        SerialChain), one frame longer, with the same name, parameters and
        simplifier.

    Raises
    ------
    NotARotationError, ShapeError
        For a rotation that is not a 3×3 rotation, an offset that is not 3 components.
    InputError
        For an offset with a non-finite number (``nan``, ``inf``), or an empty name.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin import robots
    >>> from symkin.spatial.rotations import rot_z
    >>> arm = with_tool(robots.puma560(), rot_z(-sp.pi / 4), (0, 0, sp.Rational(1, 10)))
    >>> arm.dof, arm.n_frames, arm.frame_label(arm.n_frames)
    (6, 7, 'Tool')
    >>> with_tool(robots.puma560(), [[1, 0, 0], [0, 1, 0], [0, 0, -1]])
    Traceback (most recent call last):
    ...
    symkin.NotARotationError: the tool's rotation is not a rotation: det R = -1, not +1 (a reflection)
    """
    if not isinstance(name, str) or not name.strip():
        raise InputTypeError(f"the tool frame's name must be a non-empty string, not {name!r}")
    R = sp.ImmutableMatrix.eye(3) if rotation is None else check_rotation(rotation, "the tool's rotation")
    p = sp.ImmutableMatrix.zeros(3, 1) if offset is None else as_vector3(offset, "the tool's offset")
    for i, e in enumerate(p):
        if e.is_number and not e.free_symbols and (e.is_real is False or not math.isfinite(complex(e).real)):
            raise InputError(f"the tool's offset component {'xyz'[i]} is {e}: give a finite real number")
    step = Step(Fixed(), pre=transform(R, p), name=name)
    # a frame already called so (the catalogue's DH tool row "Tool") gives its name up: {Tool} is the new one
    steps = tuple(replace(s, name=None) if s.name == name else s for s in chain.steps)
    return chain.remake(steps + (step,))
