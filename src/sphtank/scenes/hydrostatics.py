"""A body's hydrostatics in still water, per unit width (docs/method.md 6.9): its displaced
area where the scene places it, the draft and heel at which it floats free (buoyancy
rho0 g A equal to its weight, the centre of buoyancy under the centre of gravity), and its
metacentric height there, GM = (y_B - y_G) + b^3 / (12 A) with b the waterline's length.

What `sphtank check` prints for each body, so that a user sees before a run whether the
mass, the centre of gravity and the outline they typed float the body where they put it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sphtank.scenes import geometry


@dataclass(frozen=True)
class Hydrostatics:
    displaced_area: float  # m2 per m, below the still water level where the scene places the body
    draft: float  # m, the deepest point below the still water level there
    equilibrium_heave: float | None  # m, the free-floating position's rise of G over the scene's (None: sinks)
    equilibrium_draft: float | None  # m
    equilibrium_heel: float | None  # rad, anticlockwise
    metacentric_height: float | None  # GM at equilibrium, m (negative: the upright body capsizes)


def _placed(v, cog, heave, heel):
    """The outline v turned by heel about cog and raised by heave (m)."""
    c, s = math.cos(heel), math.sin(heel)
    r = v - np.asarray(cog)
    return np.column_stack([cog[0] + c * r[:, 0] - s * r[:, 1], cog[1] + heave + s * r[:, 0] + c * r[:, 1]])


def _waterline(v, level):
    """Length of the waterline y = level cut through the outline, m."""
    part = geometry.clip_below(v, level + 1e-12)
    on = part[np.abs(part[:, 1] - level) < 1e-9] if len(part) else part
    return float(on[:, 0].max() - on[:, 0].min()) if len(on) >= 2 else 0.0


def hydrostatics(v, mass, cog, level, rho0=1000.0, tol=1e-10) -> Hydrostatics:
    """The Hydrostatics of outline v (n, 2, m) of mass (kg/m) with its centre of gravity at
    cog (m) on still water at y = level (m)."""
    v = np.asarray(v, dtype=float)
    area, _ = geometry.submerged(v, level)
    draft = max(0.0, level - float(v[:, 1].min()))
    need = mass / rho0
    total, _ = geometry.area_centroid(v)
    if need >= total:
        return Hydrostatics(area, draft, None, None, None, None)

    def residual(heave, heel):
        a, (xb, _) = geometry.submerged(_placed(v, cog, heave, heel), level)
        return np.array([a - need, xb - cog[0]])

    # heave by bisection upright (the submerged area falls monotonically as the body rises)
    lo, hi = level - float(v[:, 1].max()) - 1e-9, level - float(v[:, 1].min()) + 1e-9
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if residual(mid, 0.0)[0] > 0.0:
            lo = mid
        else:
            hi = mid
    heave, heel = 0.5 * (lo + hi), 0.0
    # then heave and heel together (Newton, numerical Jacobian), from upright: an unstable
    # upright body turns to the heel where it floats
    for _ in range(60):
        r = residual(heave, heel)
        if np.all(np.abs(r) < tol):
            break
        eps = 1e-7
        jac = np.column_stack([(residual(heave + eps, heel) - r) / eps, (residual(heave, heel + eps) - r) / eps])
        if abs(np.linalg.det(jac)) < 1e-14:  # upright and neutral in heel: kick it
            heel += 1e-3
            continue
        step = np.linalg.solve(jac, -r)
        heave += float(np.clip(step[0], -0.05, 0.05))
        heel += float(np.clip(step[1], -0.2, 0.2))
    placed = _placed(v, cog, heave, heel)
    a, (xb, yb) = geometry.submerged(placed, level)
    b = _waterline(placed, level)
    gm = (yb - (cog[1] + heave)) + b**3 / (12.0 * a)
    return Hydrostatics(area, draft, heave, level - float(placed[:, 1].min()), heel, gm)


__all__ = ["Hydrostatics", "hydrostatics"]
