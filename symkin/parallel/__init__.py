r"""Parallel (closed-loop) manipulators: loop-closure Jacobians, singularity types, statics.

A closed-loop mechanism is described by its loop-closure equations
``F(θ, φ, x) = 0`` in the actuated joint variables θ, the passive joint
variables φ and the output (platform) variables x. Differentiating in time,

.. math:: J_x \dot x + J_θ \dot θ + J_φ \dot φ = 0 .

The passive rates are eliminated by a left annihilator ``N`` of ``J_φ``
(``N J_φ = 0``, built from cofactors, one block per group of equations that
share passive variables), which leaves ``J_x ẋ + J_θ θ̇ = 0`` with
``J_x = N ∂F/∂x`` and ``J_θ = N ∂F/∂θ``. When the platform moves in space the
output rates are its twist ``t = [v; ω]`` rather than the pose-coordinate
rates, so that ``J_x`` carries no Euler-angle artefacts.

Singularities follow Gosselin & Angeles (1990): type I where ``det J_θ = 0``
(the output loses a direction of motion: a workspace boundary), type II where
``det J_x = 0`` (the platform gains a direction of motion with the actuators
locked: uncontrollable) and type III where both vanish.

Statics: with ``θ̇ = G t``, ``G = -J_θ⁻¹ J_x``, the actuator efforts τ that
support a wrench ``w`` exerted *by* the platform on its environment satisfy
``τᵀ θ̇ = wᵀ t`` for all motions (virtual work, frictionless passive joints),
so ``Gᵀ τ = w`` and ``τ = -J_θᵀ J_x⁻ᵀ w``: the force-domain singular set is
``det J_x = 0``, the type II set.

References
----------
C. Gosselin and J. Angeles, "Singularity analysis of closed-loop kinematic
chains", IEEE Trans. Robotics and Automation 6(3), 281–290, 1990.
A. Ghosal, *Robotics: Fundamental Concepts and Analysis*, OUP 2006, ch. 4–5,
and the NPTEL lecture series (lecture 19 outline: parallel manipulator
Jacobian, singularities, statics).

Examples
--------
>>> from symkin.parallel import four_bar
>>> fb = four_bar()
>>> v = fb.velocity()
>>> v.J_x, v.J_theta
(Matrix([[c*sin(phi - psi)]]), Matrix([[-a*sin(phi - theta)]]))
>>> [str(s) for s in fb.singularities().II]
['II: sin(phi - psi) = 0']
"""

from __future__ import annotations

import warnings

from ..lazy import attach

_getattr, __dir__, __all__ = attach(__name__, {
    "ClosedLoop": ".mechanism", "LoopMatrix": ".mechanism", "LoopVelocity": ".mechanism",
    "SingularityAnalysis": ".mechanism", "TypedSingularity": ".mechanism", "KINDS": ".mechanism",
    "MechanismError": "..errors", "platform_twist_jacobian": ".serial_legs",
    "CATALOGUE": ".catalogue", "five_bar": ".catalogue", "five_bar_ik": ".catalogue", "four_bar": ".catalogue",
    "get": ".catalogue", "stewart_gough": ".catalogue", "three_rpr": ".catalogue",
})


def __getattr__(name):
    if name in ("derivation", "WHAT"):  # symkin 0.1 exported the loop document here; it is a report now
        warnings.warn(f"symkin.parallel.{name} is deprecated: use mechanism.to_derivation(what) "
                      f"(or symkin.report.loop_documents.{name})", DeprecationWarning, stacklevel=2)
        import importlib

        return getattr(importlib.import_module("symkin.report.loop_documents"), name)
    return _getattr(name)
