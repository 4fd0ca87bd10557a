"""Free functions of the chain model: the outward and inward recursions, velocities, accelerations,
task rows, Jacobians, analytical Jacobians, J-dot and Hessians, inverse velocity, statics, the
singular families of redundant arms, and the program builders (lecture eqs. 13-18).
"""

from ..lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "FrameVelocity": ".velocities", "FrameSequence": ".velocities", "LinkVelocities": ".velocities",
    "link_velocities": ".velocities", "FrameAcceleration": ".accelerations",
    "LinkAccelerations": ".accelerations", "link_accelerations": ".accelerations",
    "MAX_OPS": ".accelerations", "ROW_NAMES": ".tasks", "TASKS": ".tasks", "task_rows": ".tasks",
    "default_task": ".tasks", "task_determinant": ".tasks", "MAX_MINORS": ".tasks", "Jacobian": ".jacobian",
    "jacobian": ".jacobian", "singularities": ".singular_chain", "determinant": ".singular_chain",
    "compact_jacobian": ".jacobian", "point_velocity": ".jacobian", "AnalyticalJacobian": ".analytical",
    "analytical_jacobian": ".analytical", "POSE_ROWS": ".analytical", "JacobianDot": ".jacobian_derivatives",
    "JacobianDotRates": ".jacobian_derivatives", "Hessian": ".jacobian_derivatives",
    "hessian": ".jacobian_derivatives", "jacobian_dot": ".jacobian_derivatives",
    "jacobian_dot_rates": ".jacobian_derivatives", "SingularConfigurationError": ".inverse",
    "InverseJacobian": ".inverse", "JointRates": ".inverse", "InverseVelocity": ".inverse",
    "inverse_jacobian": ".inverse", "joint_rates": ".inverse", "MAX_INVERSE_OPS": ".inverse",
    "DAMPING": ".inverse", "JointForces": ".statics", "joint_forces": ".statics",
    "manipulability": ".statics", "manipulability_gradient": ".statics", "condition_number": ".statics",
    "velocity_ellipsoid": ".statics", "force_ellipsoid": ".statics", "null_wrench": ".statics",
    "redundant_families": ".redundant_families", "fk_program": ".program_builders",
    "jacobian_program": ".program_builders", "twist_program": ".program_builders",
    "statics_program": ".program_builders", "velocities_program": ".program_builders",
    "wrench_symbols": ".program_builders", "jacobian_dot_program": ".derivative_programs",
    "jacobian_dot_rates_program": ".derivative_programs", "hessian_program": ".derivative_programs",
})
