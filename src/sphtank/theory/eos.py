"""The weakly compressible water's equation of state in numpy form (method.md 2.1-2.6): what
the scene's derived values (pretensions, initial densities) need; the time loop's kernels
are solver.kernels.eos."""
from __future__ import annotations

import math

import numpy as np


def sound_speed(coefficient: float, g: float, depth: float) -> float:
    """c0 = coefficient sqrt(g d), m/s (method.md 2.3)."""
    return coefficient * math.sqrt(g * depth)


def tait_stiffness(c0: float, rho0: float, gamma: float) -> float:
    """B = c0^2 rho0 / gamma, Pa (method.md 2.2)."""
    return c0 * c0 * rho0 / gamma


def hydrostatic_density(depth_below_surface, rho0, b, gamma, g):
    """Hydrostatic initial density rho = rho0 (1 + rho0 g (d - y) / B)^(1/gamma)   (method.md 2.6)."""
    return rho0 * (1.0 + rho0 * g * np.asarray(depth_below_surface) / b) ** (1.0 / gamma)
