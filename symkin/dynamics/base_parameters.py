r"""Base inertial parameters: the identifiable combinations ``π_b = K π`` of the standard parameters.

``τ = Y(q, q̇, q̈) π`` is linear in the standard parameters ``π`` (per moving
joint frame, Khalil's order ``XX, XY, XZ, YY, YZ, ZZ, MX, MY, MZ, M``; then
optionally ``Ia`` per joint, then ``Fv, Fc`` per joint). Some columns of
``Y`` vanish and others are combinations of the rest, so only ``n_b =
rank Y`` combinations can be identified. This module gives them two ways:

* ``method="rules"``: the Khalil–Bennis regrouping rules
  (:mod:`symkin.dynamics.base_rules`), symbolic, for regular chains
  (joints about or along ``z``, exact rotations between joint frames:
  modified DH with ``α ∈ {0, ±π/2}``). The result has readable closed
  forms in the chain's own length symbols, e.g.
  ``ZZR_1 = ZZ_1 + YY_2 + a_2² M_3 + …``.
* ``method="numeric"``: QR with column pivoting of ``Y`` stacked at random
  states. It works for any chain but needs numbers for the lengths
  (a chain with symbolic lengths uses its published :attr:`parameters`);
  the coefficients ``β`` of the dependent columns (``Y_2 = Y_1 β``) are
  floats, those within ``1e-10`` of a simple rational (denominator ≤ 12)
  made exact.

Names: a base parameter that is a standard parameter unchanged keeps its
name (``XY_2``); a regrouped one gets ``R`` after the name (``ZZR_1``,
printed ``ZZ_{1R}``, Khalil's ``ZZ1R``). With the numeric method every
base parameter is named after its pivot column with ``R`` when ``β``
adds others to it.

The identities (tested): ``π_b = K π``, ``Y_b = Y B`` with ``B`` the
selection of the leading column of each base parameter (``K B = 𝟙``),
``Y B K = Y`` and so ``Y π = Y_b π_b``.

References
----------
W. Khalil and F. Bennis, IJRR 14(2), 1995; W. Khalil and E. Dombre,
*Modeling, Identification and Control of Robots*, §9.8 and ch. 12;
M. Gautier, "Numerical calculation of the base inertial parameters of
robots", J. Robotic Systems 8(4), 1991 (the QR route).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import NamedTuple

import numpy as np
import sympy as sp

from ..errors import InputError, ShapeError
from ..model.inertia import STANDARD_NAMES, symbolic_body

__all__ = ["base_parameters", "BaseParameters"]

_METHODS = ("auto", "rules", "numeric")


@dataclass(frozen=True)
class BaseParameters:
    """The base parameters of a chain: ``π_b = K π`` and ``Y_b = Y B``.

    Attributes
    ----------
    standard : tuple of Symbol
        ``π`` (``n_p``): per joint frame the ten standard parameters of the
        body lumped on it, about its origin in its axes (what
        ``standard_parameters(chain, symbolic_inertia=True)`` holds: for a
        chain whose bodies sit on its joint frames -- modified DH, URDFs --
        the symbols of ``with_inertia("symbolic")``; for standard DH, whose
        bodies sit after each row's ``post``, combinations of those), then
        ``Ia_j``, then ``Fv_j, Fc_j`` per joint when asked for.
    base : tuple of Expr
        ``π_b`` (``n_b``), each a linear combination of ``standard``.
    names : tuple of Symbol
        The symbols of the base parameters (``ZZR_1``, ``XY_2``).
    K : Matrix
        ``n_b × n_p``, ``π_b = K π``.
    B : Matrix
        ``n_p × n_b``, the leading column of each base parameter: ``Y_b = Y B``.
    rank : int
    method : str
        ``"rules"`` or ``"numeric"``.
    """

    standard: tuple
    base: tuple
    names: tuple
    K: sp.Matrix
    B: sp.Matrix
    rank: int
    method: str
    chain_name: str = ""
    info: dict = field(default_factory=dict, compare=False)

    def base_regressor(self, Y):
        """``Y_b = Y B`` of a regressor ``Y`` (SymPy matrix or array ``(…, n, n_p)``) in :attr:`standard` order."""
        cols = Y.shape[-1]
        if cols != len(self.standard):
            raise ShapeError(f"Y has {cols} columns; the base parameters of {self.chain_name} combine "
                             f"{len(self.standard)} (the regressor in Khalil's order with the same drive columns)")
        if isinstance(Y, sp.MatrixBase):
            return Y * self.B
        return np.asarray(Y) @ np.asarray(self.B, dtype=float)

    def base_regressor_program(self, Y):
        """``Y_b = Y B`` of a regressor program (:func:`symkin.dynamics.regressor.regressor`, ``form="program"``):
        the base columns only, the statements only they need kept."""
        from ..core.program import Program

        if Y.shape[1] != len(self.standard):
            raise ShapeError(f"Y has {Y.shape[1]} columns; the base parameters of {self.chain_name} combine "
                             f"{len(self.standard)} (the regressor in Khalil's order with the same drive columns)")
        return Program(Y.assignments, sp.Matrix(Y.outputs) * self.B, Y.inputs, "Y_b", None, Y.name,
                       parameters=Y.parameters, arg_groups=Y.arg_groups, share=False)

    def standard_values(self) -> sp.Matrix:
        """``π' = B π_b``: each base parameter in its leading column, zeros elsewhere, so ``Y π' = Y_b π_b = τ``."""
        return self.B * sp.Matrix(self.names)

    def inverse_dynamics_program(self, chain, friction: bool = True):
        r"""``τ(q, q̇, q̈)`` in the base parameters: the customised Newton–Euler program run on ``π' = B π_b``.

        Khalil's route to the fewest operations: with the regrouped
        parameters in place and the eliminated ones zero, every product
        with them folds away (for a revolute joint ``YY``, ``MZ`` and ``M``
        of its link).

        Examples
        --------
        >>> from symkin import robots
        >>> from symkin.dynamics.base_parameters import base_parameters
        >>> arm = robots.puma560()
        >>> bp = base_parameters(arm)
        >>> p = bp.inverse_dynamics_program(arm)
        >>> p.count_ops() < arm.with_inertia("symbolic").inverse_dynamics(form="program").count_ops()
        True

        References
        ----------
        Khalil and Kleinfinger (1987); Khalil and Dombre, §9.5 and §9.8.
        """
        from .programs import inverse_dynamics_program

        n = chain.dof
        if chain.name != self.chain_name or 10 * n > len(self.standard):
            raise InputError(f"these base parameters are {self.chain_name}'s, not {chain.name}'s: the regrouping "
                             "depends on the geometry and the gravity; derive them with base_parameters(chain)")
        vals = list(self.standard_values())
        names = [str(x) for x in self.standard]
        k = 10 * n
        per = [dict(zip(STANDARD_NAMES, vals[10 * j:10 * j + 10])) for j in range(n)]
        extra = dict(zip(names[k:], vals[k:]))
        drives = [_DriveTerms(extra.get(f"Ia_{j}", 0), extra.get(f"Fv_{j}", 0), extra.get(f"Fc_{j}", 0), 0)
                  for j in range(1, n + 1)]
        return inverse_dynamics_program(chain, friction, standard=per, drives=drives)

    def as_dict(self) -> dict:
        """``{name: expression}``."""
        return dict(zip(self.names, self.base))

    def _repr_latex_(self) -> str:
        from ..core.latex import LectureLatexPrinter

        p = LectureLatexPrinter()
        rows = [f"{_latex_name(s)} &= {p.doprint(e)}" for s, e in zip(self.names, self.base) if s != e]
        same = [_latex_name(s) for s, e in zip(self.names, self.base) if s == e]
        if same:
            rows.append(r"&\text{and unchanged: } " + ", ".join(same))
        return "$$\\begin{aligned}" + " \\\\ ".join(rows) + "\\end{aligned}$$"

    def __repr__(self) -> str:
        grouped = sum(1 for s, e in zip(self.names, self.base) if s != e)
        return (f"<BaseParameters of {self.chain_name}: {self.rank} of {len(self.standard)} ({grouped} regrouped), "
                f"method={self.method!r}>")


class _DriveTerms(NamedTuple):
    """The drive terms the τ program reads (a :class:`~symkin.Drive` would refuse a regrouped symbol)."""

    armature: sp.Expr
    viscous: sp.Expr
    coulomb: sp.Expr
    offset: sp.Expr


def _latex_name(s) -> str:
    """``ZZR_1`` → ``ZZ_{1R}``, ``XY_2`` → ``XY_{2}``."""
    head, _, idx = str(s).rpartition("_")
    if head.endswith("R") and head[:-1] in STANDARD_NAMES + ("Ia",):
        return f"{head[:-1]}_{{{idx}R}}"
    return f"{head}_{{{idx}}}"


def _standard_symbols(n, friction, armature):
    per = [[symbolic_body(j).standard()[nm] for nm in STANDARD_NAMES] for j in range(1, n + 1)]
    ia = [_sym(f"Ia_{j}") for j in range(1, n + 1)] if armature else []
    fr = [s for j in range(1, n + 1) for s in (_sym(f"Fv_{j}"), _sym(f"Fc_{j}"))] if friction else []
    return per, ia, fr


def _sym(name):
    return sp.Symbol(name, real=True)


def _numeric_regressor(chain, states, friction=False, armature=False):
    """``Y`` (``S × n × n_p``) of ``chain`` at ``states = (q, q̇, q̈)`` (each ``S × n``), columns in
    :attr:`BaseParameters.standard` order: :func:`symkin.dynamics.regressor.regressor`'s program (the
    parameters of each joint frame, fixed frames lumped in), lambdified with the chain's published lengths and
    ``g = 9.81``; a length without a published value is an ``InputError`` of lambdify naming it.
    """
    from .regressor import regressor

    Y = regressor(chain, form="program", friction=("viscous", "coulomb") if friction else False,
                  armature=armature, symbolic_inertia=True)
    params = {**{str(k): v for k, v in (Y.parameters or {}).items()}, "g": 9.81}
    f = Y.lambdify(params=params)
    Q, QD, QDD = (np.asarray(x, dtype=float) for x in states)
    return np.asarray(f(Q, QD, QDD), dtype=float).reshape(len(Q), chain.dof, -1)


def random_states(chain, samples, seed=0):
    """``samples`` random states ``(q, q̇, q̈)``: angles in ``[−π, π]``, rates and accelerations ``N(0, 1)``."""
    rng = np.random.default_rng(seed)
    n = chain.dof
    return (rng.uniform(-np.pi, np.pi, (samples, n)), rng.standard_normal((samples, n)),
            rng.standard_normal((samples, n)))


def _qr_pivoted(A):
    """``(R, piv)`` of ``A[:, piv] = Q R`` (SciPy if installed, else Householder with column pivoting in NumPy)."""
    try:
        from scipy.linalg import qr
    except ImportError:       # pragma: no cover - scipy is a test dependency
        return _householder_qrp(A)
    _, R, piv = qr(A, mode="economic", pivoting=True)
    return R, piv


def _householder_qrp(A):
    """QR with column pivoting (Businger–Golub), NumPy only: ``(R, piv)``."""
    A = np.array(A, dtype=float)
    m, n = A.shape
    piv = np.arange(n)
    norms = (A ** 2).sum(axis=0)
    for k in range(min(m, n)):
        j = k + int(np.argmax(norms[k:]))
        A[:, [k, j]], norms[[k, j]], piv[[k, j]] = A[:, [j, k]], norms[[j, k]], piv[[j, k]]
        x = A[k:, k]
        alpha = -math.copysign(np.linalg.norm(x), x[0] if x[0] != 0 else 1.0)
        v = x.copy()
        v[0] -= alpha
        vn = np.linalg.norm(v)
        if vn > 0:
            v /= vn
            A[k:, k:] -= 2.0 * np.outer(v, v @ A[k:, k:])
        norms[k + 1:] = (A[k + 1:, k + 1:] ** 2).sum(axis=0)
    return np.triu(A[:min(m, n)]), piv


def _exact(x, tol=1e-10):
    """``x`` as a simple rational (denominator ≤ 12) when it is one to ``tol``, else a rounded Float."""
    fr = Fraction(x).limit_denominator(12)
    if abs(float(fr) - x) <= tol * max(1.0, abs(x)):
        return sp.Rational(fr.numerator, fr.denominator)
    return sp.Float(x, 15)


def _numeric(chain, samples, tol, seed, friction, armature, symbols):
    n_p = len(symbols)
    S = samples if samples is not None else max(20, math.ceil(4 * n_p / chain.dof))
    Y = _numeric_regressor(chain, random_states(chain, S, seed), friction, armature).reshape(-1, n_p)
    R, piv = _qr_pivoted(Y)
    d = np.abs(np.diag(R))
    if tol is None:
        tol = 1e3 * max(Y.shape) * np.finfo(float).eps * d[0]
    rank = int((d > tol).sum())
    ind = sorted(int(i) for i in piv[:rank])
    dep = [int(i) for i in piv[rank:]]
    # Y_2 = Y_1 β by least squares on the independent columns (sorted order, better conditioned than R11⁻¹R12)
    beta = np.linalg.lstsq(Y[:, ind], Y[:, dep], rcond=None)[0] if dep else np.zeros((rank, 0))
    K = sp.zeros(rank, n_p)
    for r, i in enumerate(ind):
        K[r, i] = 1
        for c, j in enumerate(dep):
            if abs(beta[r, c]) > 1e-9 * max(1.0, np.abs(beta).max()):
                K[r, j] = _exact(float(beta[r, c]))
    info = {"samples": S, "tol": float(tol), "diag_R": d, "rows": Y.shape[0]}
    return ind, K, rank, info


def _rules(chain, friction, armature, symbols_per, ia, fr):
    from .base_rules import regroup, regular_frames

    frames = regular_frames(chain)
    g = chain.gravity_vector()      # the chain's, else (0, 0, −g)
    K, ia_left = regroup(frames, symbols_per, g, ia if armature else None)
    names, base, lead = [], [], []
    flat = [s for row in symbols_per for s in row] + list(ia) + list(fr)
    idx = {s: k for k, s in enumerate(flat)}
    for j, (row, syms) in enumerate(zip(K, symbols_per)):
        for e, s in zip(row, syms):
            if e != 0:
                base.append(e)
                names.append(s if e == s else _sym(f"{str(s).rpartition('_')[0]}R_{j + 1}"))
                lead.append(idx[s])
    for e, s in zip(ia_left if armature else [], ia):
        if e != 0:
            base.append(e), names.append(s), lead.append(idx[s])
    for s in fr:
        base.append(s), names.append(s), lead.append(idx[s])
    Km = sp.Matrix([[sp.expand(e).coeff(s) if e.has(s) else 0 for s in flat] for e in base]) if base \
        else sp.zeros(0, len(flat))
    return names, base, lead, Km


def base_parameters(chain, method: str = "auto", samples: int | None = None, tol: float | None = None,
                    seed: int = 0, friction: bool = False, armature: bool = False) -> BaseParameters:
    r"""The base inertial parameters of ``chain``: ``π_b = K π``, ``Y_b = Y B`` (module docstring).

    Parameters
    ----------
    chain : ChainModel
        Any serial chain; its bodies, if any, are replaced by symbolic
        standard parameters (the base parameters depend on the geometry and
        the gravity direction only), its gravity kept (default ``(0, 0, −g)``).
    method : {"auto", "rules", "numeric"}
        ``"auto"``: the rules when the chain is regular, else numeric.
    samples : int, optional
        States stacked by the numeric method (default ``max(20, ⌈4 n_p / n⌉)``).
    tol : float, optional
        Rank tolerance on ``|R_ii|`` of the pivoted QR (default
        ``1e3 · max(rows, n_p) · eps · |R_11|``).
    seed : int
        Of the random states.
    friction, armature : bool
        Add the columns ``Fv_j, Fc_j`` (viscous, Coulomb) and ``Ia_j``
        (rotor inertia, gear ratio 1) per joint. ``Fv_j`` and ``Fc_j`` are
        always base parameters (no inertial column is ``q̇_j`` or
        ``sign q̇_j``); an offset column is not offered.

    Returns
    -------
    BaseParameters

    Raises
    ------
    InputError
        An unknown method, ``samples < 1``, ``tol ≤ 0``, method ``"rules"``
        on a chain that is not regular (saying to use ``"numeric"``).

    Examples
    --------
    >>> from symkin import robots
    >>> from symkin.dynamics.base_parameters import base_parameters
    >>> bp = base_parameters(robots.planar_2r())          # gravity (0, 0, −g): across the plane
    >>> bp.rank, bp.names
    (4, (ZZR_1, ZZ_2, MX_2, MY_2))
    >>> bp.base[0]
    M_2*l_1**2 + ZZ_1
    >>> base_parameters(robots.planar_2r(), method="numeric").rank
    4

    References
    ----------
    Khalil and Bennis (1995); Khalil and Dombre, §9.8; Gautier (1991).
    """
    if friction not in (True, False) and not (isinstance(friction, (tuple, list))
                                               and sorted(set(friction)) == ["coulomb", "viscous"]):
        raise InputError(f"friction must be True (the viscous and Coulomb columns Fv_j, Fc_j) or False, not "
                         f"{friction!r}: the base parameters of other friction models are not derived here")
    friction = bool(friction)
    if method not in _METHODS:
        raise InputError(f"method must be one of {', '.join(_METHODS)}, not {method!r}")
    if samples is not None and (not isinstance(samples, (int, np.integer)) or samples < 1):
        raise InputError(f"samples must be a positive integer, not {samples!r}")
    if tol is not None and not (tol > 0):
        raise InputError(f"tol must be positive, not {tol!r}")
    per, ia, fr = _standard_symbols(chain.dof, friction, armature)
    flat = [s for row in per for s in row] + ia + fr
    used = method
    if method in ("auto", "rules"):
        try:
            names, base, lead, K = _rules(chain, friction, armature, per, ia, fr)
            used = "rules"
        except InputError:
            if method == "rules":
                raise
            used = "numeric"
    info = {}
    if used == "numeric":
        lead, K, _, info = _numeric(chain, samples, tol, seed, friction, armature, flat)
        base = [sp.expand((K[r, :] * sp.Matrix(flat))[0]) for r in range(K.rows)]
        names = [flat[i] if base[r] == flat[i] else _sym(f"{str(flat[i]).rpartition('_')[0]}R_"
                                                             f"{str(flat[i]).rpartition('_')[2]}")
                 for r, i in enumerate(lead)]
    B = sp.zeros(len(flat), len(lead))
    for c, i in enumerate(lead):
        B[i, c] = 1
    return BaseParameters(tuple(flat), tuple(base), tuple(names), K, B, len(base), used, chain.name, info)


#: ``ZZR_1`` → ``ZZ_{1R}``: the LaTeX name of a base parameter (the documents print them so).
latex_name = _latex_name

