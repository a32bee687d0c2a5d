"""Mooring lines in a scene: where a line at an angle meets the bed, and the pretensions
that hold a body in still-water equilibrium at its initial position (the paper's light
spring model, docs/method.md 6.7).  SI units per unit width: forces N/m, stiffness N/m
per m, lengths m.  The tension law in time is solver.moorings."""
from __future__ import annotations

import math

import numpy as np


def anchor_on_bed(fairlead, angle_deg: float):
    """The anchor where a line leaving the fairlead at angle_deg (from the +x axis,
    measured clockwise: 120 = down to seaward at 60 degrees from the bed, 60 = down to
    leeward) meets the bed y = 0."""
    a = math.radians(angle_deg)
    xf, yf = fairlead
    return (xf + yf * math.cos(a) / math.sin(a), 0.0)


class PretensionError(ValueError):
    pass


def solve_pretensions(fairleads, anchors, fixed, cog, net_vertical, buoyancy_moment=0.0, tol=1e-9):
    """Pretensions T0 of the lines with fixed[i] = None ("auto") so that, with the other
    lines at their given T0, the lines balance the body's net buoyancy in still water
    (docs/method.md 6.7: the vertical components carry buoyancy minus weight, the
    horizontal components cancel):
        sum_i T_i e_i + (0, net_vertical) = 0,
    with e_i the unit vector from fairlead to anchor and net_vertical = buoyancy - weight
    (N/m).  Least squares over the auto lines (the minimum-norm set when several balance).
    Returns (T0, residual (Fx, Fy, M about the centre of gravity)): the moment left by the
    lines and the buoyancy moment (buoyancy (x_B - x_G), N m/m, anticlockwise) is reported,
    not balanced (it is zero for a symmetric body on symmetric lines).  Raises
    PretensionError when no non-negative set balances the forces to tol relative."""
    fairleads = np.asarray(fairleads, dtype=float).reshape(-1, 2)
    anchors = np.asarray(anchors, dtype=float).reshape(-1, 2)
    n = len(fairleads)
    d = anchors - fairleads
    e = d / np.hypot(d[:, 0], d[:, 1])[:, None]
    r = fairleads - np.asarray(cog, dtype=float)
    cols = np.stack([e[:, 0], e[:, 1], r[:, 0] * e[:, 1] - r[:, 1] * e[:, 0]])  # (3, n)
    target = np.array([0.0, -net_vertical])
    t = np.zeros(n)
    auto = [i for i in range(n) if fixed[i] is None]
    rhs = target.copy()
    for i in range(n):
        if fixed[i] is not None:
            t[i] = float(fixed[i])
            rhs -= cols[:2, i] * t[i]
    if auto:
        sol, *_ = np.linalg.lstsq(cols[:2, auto], rhs, rcond=None)
        t[auto] = sol
    residual = cols @ t + np.array([0.0, net_vertical, buoyancy_moment])
    scale = max(abs(net_vertical), 1.0)
    if auto and (np.max(np.abs(residual[:2])) > tol * scale or np.any(t[auto] < -tol * scale)):
        raise PretensionError(
            f"the lines cannot hold the body at its initial position: net buoyancy {net_vertical:.4g} N/m; "
            f"the best pretensions {', '.join(f'{v:.4g}' for v in t)} N/m leave (Fx, Fy) = "
            f"({residual[0]:.3g}, {residual[1]:.3g}) N/m"
            + ("" if np.all(t[auto] >= -tol * scale) else " and need a line to push")
            + "; move the body, change the lines, or give the pretensions")
    return np.maximum(t, 0.0), residual


__all__ = ["anchor_on_bed", "solve_pretensions", "PretensionError"]
