"""Equations of motion: the recursive Newton–Euler algorithm and the Lagrangian route, M, C, g, τ.

Free functions of the chain model, above :mod:`symkin.kinematics` in the layers:
:mod:`~symkin.dynamics.recursion` (the Newton–Euler recursion, once for every
form), :mod:`~symkin.dynamics.equations` (τ, M, C, g, energies, friction),
:mod:`~symkin.dynamics.lagrange` (M from the bodies' Jacobians),
:mod:`~symkin.dynamics.results` (the result class), :mod:`~symkin.dynamics.regressor`
(``τ = Y π``), :mod:`~symkin.dynamics.base_parameters` (``π_b = K π``),
:mod:`~symkin.dynamics.derivatives` (∂τ/∂q, ∂τ/∂q̇, ∂q̈/∂q, …),
:mod:`~symkin.dynamics.identification` (excitation, least squares).
"""

from ..lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "newton_euler": ".recursion", "inverse_dynamics": ".equations", "mass_matrix": ".equations",
    "coriolis_matrix": ".equations", "gravity_torques": ".equations", "nonlinear_effects": ".equations",
    "friction_torques": ".equations", "kinetic_energy": ".equations", "potential_energy": ".equations",
    "christoffel_symbols": ".equations", "equations_of_motion": ".equations", "EquationsOfMotion": ".equations",
    "DynamicsMatrix": ".results", "com_mass_matrix": ".lagrange", "spatial_inertia": ".lagrange",
    "regressor": ".regressor", "standard_parameters": ".regressor", "StandardParameters": ".regressor",
    "RegressorMatrix": ".regressor",
    "inverse_dynamics_derivatives": ".derivatives", "forward_dynamics_derivatives": ".derivatives",
    "DynamicsDerivatives": ".derivatives", "ForwardDynamicsDerivatives": ".derivatives",
    "base_parameters": ".base_parameters", "BaseParameters": ".base_parameters",
})
