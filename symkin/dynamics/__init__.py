"""Equations of motion (the next step: Newton-Euler, Lagrange, M, C, g and their regressor).

Empty for now: this is its room in the layers, above :mod:`symkin.kinematics`.
"""

__all__: list = []
