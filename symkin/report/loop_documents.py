r"""Derivation documents of closed-loop mechanisms (``symkin derive four-bar``).

:func:`derivation` writes the loop-closure equations, the velocity relation
after eliminating the passive rates and the Gosselin–Angeles singularity
types of the mechanism it is given into a :class:`symkin.Derivation`. It only
reads the mechanism (a :class:`symkin.parallel.mechanism.ClosedLoop`, or anything with
the same interface), so this module depends on nothing above the document
level but the catalogue's display names: the title names a catalogue
mechanism as :func:`symkin.parallel.names.display_name` does ("Four-bar
linkage", not the slug ``four-bar``), any other by its own ``name``, as
serial documents use :func:`symkin.robots.serial.display_name`.

Examples
--------
>>> from symkin.parallel import four_bar
>>> print(derivation(four_bar(), "jacobian").to_text().splitlines()[0])
Four-bar linkage: loop-closure velocity analysis
"""

from __future__ import annotations

from ..errors import InputError, InputTypeError
from ..parallel.names import display_name

__all__ = ["WHAT", "derivation"]

#: What :func:`derivation` can derive.
WHAT = ("jacobian", "constraints", "singularities", "all")

#: What :func:`derivation` reads from the mechanism it is given.
_INTERFACE = ("name", "equations", "actuated", "passive", "output", "twist",
              "constraint_jacobians", "velocity", "singularities")


def derivation(mech, what: str = "jacobian"):
    r"""A :class:`symkin.Derivation` of a mechanism (what ``symkin derive stewart --what jacobian`` prints).

    ``what``: ``"constraints"`` (F = 0 and its partial derivatives),
    ``"jacobian"`` (``J_x``, ``J_θ`` after elimination), ``"singularities"``
    (determinants and types I–III) or ``"all"``.
    """
    from .document import Derivation, Tex, comma_parts

    if what not in WHAT:
        raise InputError(f"what must be one of {', '.join(WHAT)}, not {what!r}")
    if not all(hasattr(mech, attr) for attr in _INTERFACE):
        raise InputTypeError(f"derivation() takes a ClosedLoop, not {type(mech).__name__}")
    doc = Derivation(f"{display_name(mech.name)}: loop-closure velocity analysis")
    Jx, Jt, Jp = mech.constraint_jacobians()
    xname = r"\mathbf{t}" if mech.twist is not None else r"\mathbf{x}"
    if what in ("constraints", "all"):
        doc.heading("Loop-closure equations")
        doc.paragraph(["Actuated: ", *comma_parts(mech.actuated), "; passive: ",
                       *(comma_parts(mech.passive) or ["none"]), "; output: ", *comma_parts(mech.output), "."])
        doc.equation(r"\mathbf{F}(\theta, \phi, \mathbf{x})", mech.equations, note=Tex("= 0", "= 0"))
        doc.equation(r"\partial \mathbf{F} / \partial " + xname, Jx)
        doc.equation(r"\partial \mathbf{F} / \partial \theta", Jt)
        if mech.passive:
            doc.equation(r"\partial \mathbf{F} / \partial \phi", Jp)
    v = mech.velocity()
    if what in ("jacobian", "all"):
        doc.heading(["Velocity: ", Tex(r"[J_{x}]\,\dot{%s} + [J_{\theta}]\,\dot{\theta} = \mathbf{0}" % xname,
                                       "[J_x] x_dot + [J_theta] theta_dot = 0")])
        if mech.passive:
            doc.paragraph(["Passive rates eliminated with ", Tex("[N]", "N"), ", ",
                           Tex(r"[N]\,[J_{\phi}] = [0]", "N [J_phi] = 0"), "."])
            doc.equation(r"[N]", v.elimination)
        if mech.twist is not None:
            doc.paragraph(["With respect to the platform twist ", Tex(r"\mathbf{t} = [\mathbf{v};\ \omega]",
                                                                      "[v; omega]"), ":"])
        doc.equation(r"[J_{x}]", v.J_x)
        doc.equation(r"[J_{\theta}]", v.J_theta)
        doc.equation(r"[J_{x}] \dot{" + xname + r"} + [J_{\theta}] \dot{\theta}", v.relation(),
                     note=Tex("= 0", "= 0"))
    if what in ("singularities", "all"):
        s = mech.singularities()
        doc.heading("Singularities (Gosselin-Angeles)")
        doc.paragraph(["Type I where ", Tex(r"\det [J_{\theta}] = 0", "det J_theta = 0"), ":"])
        doc.equation(r"\det [J_{\theta}]", s.det_I)
        if s.det_II is not None:
            doc.paragraph(["Type II where ", Tex(r"\det [J_{x}] = 0", "det J_x = 0"), ":"])
            doc.equation(r"\det [J_{x}]", s.det_II)
        else:
            doc.paragraph([Tex(r"\det [J_{x}]", "det J_x"), " is not expanded symbolically; evaluate it "
                           "numerically (det_function('II'))."])
        for t in s:
            doc.paragraph([f"Type {t.kind}" + (f" ({t.reading})" if t.reading else "")
                           + (": all of these together:" if len(t.conditions) > 1 else ":")],
                          plain=str(t) + (f" -- {t.reading}" if t.reading else ""))
            for c in t.conditions:
                doc.condition(c, numbered=c is t.conditions[0], text=False)
    return doc

