r"""One rule for angle constants, at every entry point that takes an angle.

An angle is in radians unless the caller says ``"degrees"``. In radians, a
*constant* angle -- a number, or the constant term of an expression such
as ``theta_1 + 90`` -- larger than :data:`MAX_ANGLE` = 2π in magnitude is
refused: ``alpha = 90`` looks like degrees, and ``cos(90)`` kept exact
would stall every simplification for minutes. :data:`ANGLE_TOL` of slack
keeps a rounded 2π (``6.2832``, as exporters write it) a radian value. In
degrees every constant is converted exactly (``90`` to ``pi/2``, the float
``12.34`` to ``617*pi/9000`` -- the decimal as written), and ``pi`` in an
angle given in degrees is refused. Symbols are never scaled: a joint
coordinate, or a parameter with no value, is the user's.

The same rule serves the robot files (:mod:`symkin.io.robot_file`, message
``set `angles = "degrees"```) and the Python entry points
(:meth:`~symkin.model.chain_model.ChainModel.from_dh`, :func:`symkin.euler`,
:func:`symkin.rot_x` …, ``joint_rates(at=)``); each names itself, the value
and the fix in its message.

Examples
--------
>>> from symkin.core.angles import angle_value
>>> angle_value(90, "alpha", "degrees")
pi/2
>>> angle_value(90, "alpha")
Traceback (most recent call last):
...
symkin.InputError: alpha = 90 looks like degrees (larger than 2*pi in magnitude); write pi/2 or pass angles="degrees"
"""

from __future__ import annotations

import math

import sympy as sp

from ..errors import InputError

__all__ = ["MAX_ANGLE", "ANGLE_TOL", "ANGLE_UNITS", "check_unit", "angle_value", "too_large"]

#: Largest magnitude of an angle constant in radians: anything larger is taken for degrees and refused.
MAX_ANGLE = 2 * sp.pi
#: Slack above :data:`MAX_ANGLE` (radians): 6.2832, 2π rounded as URDF exporters write it, is radians.
ANGLE_TOL = 1e-3
#: The units an entry point's ``angles=`` (or ``unit=``) keyword accepts.
ANGLE_UNITS = ("radians", "degrees")

_LIMIT = float(MAX_ANGLE) + ANGLE_TOL


def check_unit(unit, what: str = "angles", error=InputError) -> str:
    """``unit`` if it is ``"radians"`` or ``"degrees"``, else ``error`` naming ``what``.

    Examples
    --------
    >>> from symkin.core.angles import check_unit
    >>> check_unit("degrees")
    'degrees'
    >>> check_unit("deg", "unit")
    Traceback (most recent call last):
    ...
    symkin.InputError: unit must be "radians" or "degrees", not 'deg'
    """
    if not isinstance(unit, str) or unit not in ANGLE_UNITS:
        raise error(f'{what} must be "radians" or "degrees", not {unit!r}')
    return unit


def _magnitude(const) -> float:
    """``|const|`` as a float, cheaply for the usual forms (a number, a rational multiple of pi); NaN if none."""
    try:
        coeff, factor = const.as_coeff_Mul()
        if factor is sp.S.One or factor is sp.pi:
            return abs(float(coeff)) * (math.pi if factor is sp.pi else 1.0)
        return float(abs(const))
    except OverflowError:
        return math.inf
    except (TypeError, ValueError):
        return math.nan


def too_large(const) -> bool:
    """Whether a numeric angle constant (radians) is past :data:`MAX_ANGLE` + :data:`ANGLE_TOL`.

    Examples
    --------
    >>> from symkin.core.angles import too_large
    >>> too_large(6.2832), too_large(90), too_large(-7)
    (False, True, True)
    """
    return _magnitude(sp.sympify(const)) > _LIMIT


def _split(value):
    """``(constant, rest)`` of an expression: its additive constant term and the rest."""
    if value.is_Add:
        const = [a for a in value.args if not a.free_symbols]
        return (sp.Add(*const), sp.Add(*[a for a in value.args if a.free_symbols])) if const else (sp.S.Zero, value)
    if value.free_symbols:
        return sp.S.Zero, value
    return value, sp.S.Zero


def _exact(const):
    """``const`` with every float replaced by the decimal it was written as (``12.34`` → ``617/50``)."""
    floats = const.atoms(sp.Float)
    return const.xreplace({f: sp.Rational(str(f)) for f in floats}) if floats else const


def angle_value(value, where: str, unit: str = "radians", *, fix: str = 'pass angles="degrees"',
                declared: str = 'angles="degrees" is given', error=InputError, shown: str | None = None,
                text=str):
    """An angle checked (radians) or converted exactly to radians (degrees).

    Parameters
    ----------
    value : number or SymPy expression
        The angle. Only its constant term is checked or converted; symbols
        are left as they are. A value SymPy cannot read as a scalar
        expression (an array, an object) is returned unchanged in radians:
        the caller's own checks speak for it.
    where : str
        The entry point and argument, for messages (``"SerialChain.from_dh:
        row 1: alpha"``).
    unit : {"radians", "degrees"}
    fix : str
        How to say the angle is in degrees at this entry point (``pass
        angles="degrees"``, ``set `angles = "degrees"```).
    declared : str
        How to say degrees were declared (for ``pi`` in a degree value).
    error : type
        The exception class to raise (``InputError``, ``DHError``,
        ``RobotFileError``).
    shown : str, optional
        The value as the user wrote it (default ``str(value)``).
    text : callable
        Prints the radian value suggested in the hint (default ``str``).

    Returns
    -------
    The value itself in radians (not even sympified, so floats stay
    floats); in degrees the SymPy expression with its constant term
    converted exactly.

    Raises
    ------
    error
        In radians, for a constant past 2π (+ :data:`ANGLE_TOL`) in
        magnitude: "looks like degrees", the radian value to write and
        ``fix``; or "take a multiple of 2*pi off it" if it holds ``pi``.
        In degrees, for ``pi`` in the value or a constant past 360 degrees.
        In both, for a constant that is not a finite real number.

    Examples
    --------
    >>> import sympy as sp
    >>> from symkin.core.angles import angle_value
    >>> t = sp.Symbol("t")
    >>> angle_value(t + 90, "theta", "degrees")
    t + pi/2
    >>> angle_value(6.2832, "theta")   # 2*pi rounded: radians
    6.2832
    >>> angle_value(t + 3 * sp.pi, "theta")
    Traceback (most recent call last):
    ...
    symkin.InputError: theta = t + 3*pi is larger than 2*pi in magnitude; take a multiple of 2*pi off it
    """
    unit = check_unit(unit)
    if unit == "radians" and type(value) in (int, float) and abs(value) <= _LIMIT:  # NaN compares False
        return value  # the common case, without SymPy
    try:
        expr = sp.sympify(value, strict=True) if not isinstance(value, sp.Basic) else value
    except (sp.SympifyError, TypeError, ValueError):
        expr = None
    if not isinstance(expr, sp.Expr):
        if unit == "degrees":
            raise error(f"{where} = {value!r} is not a number or expression, so it cannot be converted from degrees")
        return value
    if expr.is_Symbol:
        return value
    const, rest = _split(expr)
    if not const.is_number:  # e.g. a function of a parameter: nothing to check
        return expr if unit == "degrees" else value

    def refuse(why):  # the message is printed only when it is needed (printing costs more than the check)
        written = shown if shown is not None else expr if isinstance(value, sp.Basic) else value
        return error(f"{where} = {written} {why}")

    size = _magnitude(const)
    if math.isnan(size) or const.is_finite is False or const.is_real is False:
        raise refuse("is not a finite real angle")
    if unit == "degrees":
        if expr.has(sp.pi):
            raise refuse(f"uses pi, but {declared}; write the angle in degrees")
        radians = _exact(const) * sp.pi / 180
        if too_large(radians):
            raise refuse("is larger than 360 degrees in magnitude; take a multiple of 360 off it")
        return rest + radians
    if size > _LIMIT:
        if const.has(sp.pi):
            raise refuse("is larger than 2*pi in magnitude; take a multiple of 2*pi off it")
        raise refuse(f"looks like degrees (larger than 2*pi in magnitude); write {text(_exact(const) * sp.pi / 180)} "
                     f"or {fix}")
    return value
