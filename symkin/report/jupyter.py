r"""Jupyter display in the lecture's notation.

Every symkin result shows itself in Jupyter (through ``_repr_latex_``) in the
lecture's notation, under its name: Jacobians (``{}^{0}[J] = …``), link
velocities (``{}^{3}\omega_{3}``, ``{}^{3}\mathbf{V}_{3}`` in one aligned
block), angular velocities (``{}^{0}\omega_{i}^{s}``, ``{}^{0}_{i}[\Omega]_R``),
joint forces and singular sets, with ``c_{1}``, ``s_{23}`` and
``\dot{\theta}_{1}``.

Plain SymPy expressions (``J.det()``, an entry ``J[0, 0]``) stay plain SymPy
objects, so they compare and hash as SymPy's; they show in SymPy's own
notation (``\sin{\left(\theta_{2} \right)}``) until :func:`init_printing`
switches IPython's display to :func:`lecture_printer`.

* :func:`init_printing` — the one switch: ``sympy.init_printing`` with the
  lecture's LaTeX printer.
* :func:`lecture_printer` — that printer (``sympy.latex``'s signature).
* :func:`lecture_latex` — the display string of any expression or result.

References
----------
Ghosal, lecture 19: notation of eqs. 2, 3, 5, 13–18.

Examples
--------
>>> import symkin
>>> from symkin import robots
>>> from symkin.report.jupyter import lecture_latex
>>> J = robots.planar_2r().jacobian()
>>> print(lecture_latex(J.det()))
$\displaystyle l_{1} l_{2} s_{2}$
>>> print(lecture_latex(J[:2, :]))
$\displaystyle \begin{pmatrix}- l_{1} s_{1} - l_{2} s_{12} & - l_{2} s_{12}\\l_{1} c_{1} + l_{2} c_{12} & l_{2} c_{12}\end{pmatrix}$
"""

from __future__ import annotations

import sympy as sp

from ..core.latex import LectureLatexPrinter, as_printable
from ..errors import InputTypeError
from ..lazy import public

__all__ = ["init_printing", "lecture_printer", "lecture_latex"]

_CONTAINERS = (list, tuple, set, frozenset, dict)


def _printable(expr):
    """``expr`` itself for SymPy objects and containers; numbers sympified; anything else a TypeError."""
    return expr if isinstance(expr, _CONTAINERS) else as_printable(expr)


def lecture_printer(expr, **settings) -> str:
    r"""LaTeX of ``expr`` in the lecture's notation, with ``sympy.latex``'s signature.

    The printer :func:`init_printing` gives IPython: :func:`symkin.latex`
    (``c_{1}``, ``s_{23}``, ``\dot{\theta}_{1}``, matrices in parentheses),
    except that lists, tuples, sets and dicts print as SymPy prints them
    (``\left[ …\right]``), not as matrices.

    Parameters
    ----------
    expr : sympy expression, Matrix, number or container of them
    **settings
        Any ``sympy.latex`` setting (IPython passes ``mode``), and
        ``compact=False`` for SymPy's ``\cos{\left(\theta_{1} \right)}``.

    Returns
    -------
    str

    Raises
    ------
    TypeError
        For objects SymPy cannot print (the message names the type).

    Examples
    --------
    >>> import symkin
    >>> from sympy import cos, sin
    >>> from symkin.report.jupyter import lecture_printer
    >>> t1, t2, t3 = symkin.coordinates("theta_1:4")
    >>> print(lecture_printer(cos(t1) + sin(t2 + t3)))
    s_{23} + c_{1}
    >>> print(lecture_printer([cos(t1), symkin.dot(t1)], mode="inline"))
    $\left[ c_{1}, \  \dot{\theta}_{1}\right]$
    """
    return LectureLatexPrinter(settings).doprint(_printable(expr))


def lecture_latex(obj) -> str:
    r"""The display string, ``$\displaystyle …$``, of an expression or a symkin result.

    For a SymPy expression, matrix or container it is what IPython shows
    after :func:`init_printing` (SymPy's ``$\displaystyle …$`` around
    :func:`lecture_printer`). For a symkin result (a Jacobian, a
    :class:`~symkin.FrameVelocity`, :class:`~symkin.LinkVelocities`, an
    angular velocity, a :class:`~symkin.SingularSet`, …) it is the content of
    its ``_repr_latex_`` (which uses ``$$…$$``), name included:
    ``{}^{3}\omega_{3} = …``.

    Parameters
    ----------
    obj : sympy expression, Matrix, number, container, or symkin result

    Raises
    ------
    TypeError
        For objects that have no LaTeX form.

    Examples
    --------
    >>> import symkin
    >>> from symkin.report.jupyter import lecture_latex
    >>> q, = symkin.coordinates("q")
    >>> print(lecture_latex(symkin.omega_body(symkin.rot_x(q))))
    $\displaystyle {}^{0}\omega_{i}^{b} = \begin{pmatrix}\dot{q}\\0\\0\end{pmatrix}$
    """
    inner = getattr(type(obj), "_lecture_latex", None)
    tex = inner(obj) if callable(inner) else lecture_printer(obj)
    return "$\\displaystyle %s$" % tex


def init_printing(**kwargs):
    r"""Make IPython and Jupyter show plain SymPy expressions in the lecture's notation.

    Calls :func:`sympy.init_printing` with ``latex_printer=``
    :func:`lecture_printer`, so that from then on every SymPy expression and
    matrix a cell returns (``J.det()``, ``J[0, 0]``, ``sympy.Matrix(...)``)
    renders as ``c_{1}``, ``s_{23}``, ``\dot{\theta}_{1}`` instead of
    ``\cos{\left(\theta_{1} \right)}``. symkin's own results display in
    the lecture's notation without it.

    Outside IPython it does what :func:`sympy.init_printing` does there
    (installs SymPy's text printer as ``sys.displayhook``); the LaTeX
    printer is then unused.

    Parameters
    ----------
    **kwargs
        Any argument of :func:`sympy.init_printing` except
        ``latex_printer``. ``use_latex`` defaults to ``"mathjax"``: LaTeX
        text for Jupyter to render, without SymPy's PNG images made with a
        TeX installation (pass ``use_latex=True`` or ``"png"`` for those).
        ``ip`` is the IPython shell (found by SymPy if omitted).

    Returns
    -------
    callable
        The LaTeX printer now in use, :func:`lecture_printer`.

    Raises
    ------
    TypeError
        If ``latex_printer`` is given (use :func:`sympy.init_printing` for
        another printer).

    See Also
    --------
    lecture_latex : the display string of one object.
    sympy.init_printing

    References
    ----------
    Ghosal, *Velocity and Static Analysis of Manipulators*, lecture 19:
    the notation of eqs. 2, 3, 5 and 13–18 (``c_1``, ``s_{23}``,
    ``\dot{\theta}_1``).

    Examples
    --------
    In a notebook, run ``symkin.init_printing()`` once; ``J.det()`` then
    displays as :math:`l_1 l_2 s_2`. Outside IPython:

    >>> import symkin
    >>> from symkin import robots
    >>> printer = symkin.init_printing(pretty_print=False)
    >>> printer is symkin.report.jupyter.lecture_printer
    True
    >>> print(printer(robots.planar_2r().jacobian().det(), mode="plain"))
    l_{1} l_{2} s_{2}
    """
    if "latex_printer" in kwargs:
        raise InputTypeError("symkin.init_printing() sets latex_printer itself; "
                        "call sympy.init_printing(latex_printer=...) for another printer")
    kwargs.setdefault("use_latex", "mathjax")
    sp.init_printing(latex_printer=lecture_printer, **kwargs)
    return lecture_printer

public(init_printing)  # symkin.init_printing: reprs and pickles name no internal module
