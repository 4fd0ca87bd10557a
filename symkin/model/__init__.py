"""The chain model: joint types with their hooks, DH rows, the chain of steps (constants, forward
kinematics, parameters), the store of derived results, and the one rule that picks a result's form.
"""

from ..lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "Joint": ".joints", "Revolute": ".joints", "Prismatic": ".joints", "Fixed": ".joints", "Mimic": ".joints",
    "Step": ".joints", "Link": ".joints", "transform": ".joints", "rotation_part": ".joints",
    "translation_part": ".joints", "DH_KEYS": ".dh", "dh_link": ".dh", "ChainModel": ".chain_model",
    "Store": ".store", "store_of": ".store", "result_key": ".store", "SLOT": ".store",
    "prefers_program": ".form", "resolve_form": ".form", "FORMS": ".form", "PROGRAM_DOF": ".form",
    "TILT_JOINTS": ".form", "constant_trig": ".form",
})
