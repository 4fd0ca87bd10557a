"""Rotations (elementary, Euler sequences, axis-angle) and angular velocity: Ω_R, Ω_L, ω^s, ω^b and
the Euler-rate maps (lecture eqs. 1-8). Room for spatial inertia.
"""

from ..lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "as_vector3": ".rotations", "ELEMENTARY": ".rotations", "rot_x": ".rotations", "rot_y": ".rotations",
    "rot_z": ".rotations", "rot_axis": ".rotations", "rot": ".rotations", "skew": ".rotations",
    "vee": ".rotations", "euler": ".rotations", "EULER_SEQUENCES": ".rotations", "PROPER_EULER": ".rotations",
    "TAIT_BRYAN": ".rotations", "euler_factors": ".rotations", "parse_sequence": ".rotations",
    "is_rotation": ".rotations", "check_rotation": ".rotations", "is_skew_symmetric": ".rotations",
    "as_matrix": ".rotations", "Omega_R": ".angular_velocity", "Omega_L": ".angular_velocity",
    "omega_space": ".angular_velocity", "omega_body": ".angular_velocity",
    "euler_rate_matrix": ".angular_velocity", "euler_singularities": ".angular_velocity",
    "point_velocity": ".angular_velocity",
})
