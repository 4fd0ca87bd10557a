r"""A fixed tail of tool frames: the Jacobian of the last moving frame, moved rigidly.

A chain often ends in constant steps after its last moving joint: a flange
offset, a hand mounted at a −π/4 yaw, a TCP offset (URDF ``fixed`` joints,
:meth:`symkin.SerialChain.with_tool`). Every frame {N} of that tail is
rigidly attached to the last moving frame {m}, so its Jacobian is the one of
{m} moved by a constant transform ``{}^m_NT = (R_t, p_t)``, never a new
derivation:

* a point ``{}^Np`` fixed in {N} is the point ``{}^mp = R_t {}^Np + p_t``
  fixed in {m} (twist order ``[V; ω]``: moving the reference point by
  ``r = {}^0_mR {}^mp`` gives ``V' = V + ω × r``, i.e.
  ``J' = [[I, −[r]×], [0, I]] J``, which the outward recursion applies
  inside {m} as ``V_m + ω_m × {}^mp``);
* described in a tail frame {j} (``j > m``), the rows are
  ``diag({}^j_mR, {}^j_mR)`` times those described in {m}, a constant
  rotation applied to the simplified closed form.

So the closed form costs what the last moving frame's costs: the velocities
are propagated over the moving part of the chain only (:func:`moving_part`,
kept in the chain's store), and a tilted tool (Panda's hand at −π/4, its
TCP) no longer mixes the components of every term before simplification.
Both twist transformations have determinant one, so the determinant and the
maximal minors of all six rows are those of {m}'s Jacobian.

References
----------
Ghosal, lecture 19, eqs. 13-16 and 18 (a point fixed in a link; describing
a twist in another frame).

Examples
--------
>>> import sympy as sp
>>> from symkin import SerialChain, coordinates
>>> from symkin.kinematics.tool_tail import moving_end, reduced
>>> t1, t2 = coordinates("theta_1 theta_2")
>>> arm = SerialChain.from_dh([{"theta": t1}, {"a": 1, "theta": t2}, {"a": 1}, {"alpha": sp.pi / 2, "d": 2}])
>>> moving_end(arm), arm.n_frames
(2, 4)
>>> head, j, N, p, R = reduced(arm, 4, 4, None)
>>> head.n_frames, j, N, p.T, R
(2, 2, 2, Matrix([[1, -2, 0]]), Matrix([
[1,  0, 0],
[0,  0, 1],
[0, -1, 0]]))
"""

from __future__ import annotations

import sympy as sp

from ..core.simplification import matmul
from ..model.chain_model import ChainModel
from ..model.joints import rotation_part, translation_part
from ..model.store import store_of
from ..spatial.rotations import as_vector3

__all__ = ["moving_end", "tail_transform", "moving_part", "reduced"]


def moving_end(chain) -> int:
    """The last frame whose step moves (a joint variable, a mimic joint): 0 for a chain that does not move.

    Frames after it form the fixed tail (:func:`tail_transform`).

    Examples
    --------
    >>> from symkin import robots
    >>> moving_end(robots.planar_3r()), robots.planar_3r().n_frames
    (3, 4)
    """
    return max((i for i, s in enumerate(chain.steps, start=1) if s.joint.moves is not None), default=0)


def tail_transform(chain, N: int) -> sp.ImmutableMatrix:
    r"""``{}^m_NT``: the constant pose of tail frame {N} in the last moving frame {m} (identity for N ≤ m).

    Examples
    --------
    >>> from symkin import robots
    >>> tail_transform(robots.planar_3r(), 4)[:3, 3].T
    Matrix([[l_3, 0, 0]])
    """
    m = moving_end(chain)
    T = sp.ImmutableMatrix.eye(4)
    for step in chain.steps[m:N]:
        T = matmul(T, step.transform())
    return sp.ImmutableMatrix(T)


def moving_part(chain) -> ChainModel:
    """The chain up to its last moving frame (the same steps, name, parameters and simplifier), kept in the store.

    Its velocities and rotations are those of the chain's frames 0 … m:
    propagated once, without the tail.

    Examples
    --------
    >>> from symkin import robots
    >>> moving_part(robots.planar_3r()).n_frames
    3
    """
    m = moving_end(chain)
    if m in (0, chain.n_frames):
        return chain
    return store_of(chain).get(("moving part",), lambda: ChainModel(chain.steps[:m], chain.name, chain.parameters,
                                                                    chain.simplifier))


def reduced(chain, j: int, N: int, p):
    r"""``(model, j', N', p', R)``: where the Jacobian of point ``p`` of link {N} described in {j} is derived.

    For a link in the fixed tail, the point is carried into the last moving
    frame {m} (``p' = {}^m_NR p + {}^mO_N``, ``N' = m``); for a frame of
    description in the tail, the rows are described in {m} (``j' = m``) and
    ``R = {}^j_mR`` (constant) describes them in {j} afterwards, else
    ``R`` is ``None``. ``model`` is :func:`moving_part` of the chain when
    either happens (``p`` may be ``None``: the origin). Frames are checked
    indices.

    Parameters
    ----------
    chain : ChainModel
    j : int
        The frame the rows are described in (``0 … n_frames``).
    N : int
        The link whose point moves.
    p : sequence of 3 or None
        The point, components in {N}; ``None`` for the origin of {N}.

    Returns
    -------
    tuple
        ``(model, j', N', p', R)``: the chain itself and the arguments
        unchanged (``R`` ``None``) where neither frame is in the tail.

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.kinematics.tool_tail import reduced
    >>> arm = robots.planar_3r()                  # frame 4 is the fixed tip, l_3 along x_3
    >>> reduced(arm, 0, 3, None)
    (SerialChain('planar-3r', RRRF, dof=3), 0, 3, None, None)
    >>> head, j, N, p, R = reduced(arm, 0, 4, (0, 1, 0))
    >>> head.n_frames, j, N, p.T, R
    (3, 0, 3, Matrix([[l_3, 1, 0]]), None)
    """
    m = moving_end(chain)
    if m == 0 or (N <= m and j <= m):
        return chain, j, N, p, None
    if N > m:
        T = tail_transform(chain, N)
        local = sp.ImmutableMatrix.zeros(3, 1) if p is None else as_vector3(p, "point")
        p = sp.ImmutableMatrix(matmul(rotation_part(T), local) + translation_part(T))
        N = m
    R = None
    if j > m:
        R = sp.ImmutableMatrix(rotation_part(tail_transform(chain, j)).T)
        j = m
    return moving_part(chain), j, N, p, R
