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


def spring_step_bounds(body, lines, fraction):
    """The time-step bounds (7.8) a free body's springs set, [(dt s, what)]: its lines
    dt <= f sqrt(M / sum k), in roll dt <= f sqrt(I_G / sum k |r_f - R_G|^2), and each rig
    spring dt <= f sqrt(M_d / k_d) on its degree of freedom (M_d with the rig's extra
    mass), f = fraction.  body: scenes.Body (free); lines: its Moorings.  The one rule of
    solver.bodies.RigidBodies and of the run estimate (lattice.estimate)."""
    out = []
    k = np.array([ml.stiffness for ml in lines], dtype=float)
    k_sum = k.sum()
    if k_sum > 0:
        out.append((fraction * math.sqrt(body.mass / k_sum),
                    f"lines (dt <= {fraction:g} sqrt(M / sum k), M = {body.mass:.4g} kg/m, sum k = {k_sum:.4g} N/m2)"))
    if lines and "roll" in body.dofs:
        r = np.array([ml.fairlead for ml in lines], dtype=float).reshape(-1, 2) - np.asarray(body.center_of_gravity)
        kr = float((k * np.sum(r**2, axis=1)).sum())
        if kr > 0:
            out.append((fraction * math.sqrt(body.inertia / kr),
                        f"lines in roll (dt <= {fraction:g} sqrt(I_G / sum k r^2), I_G = {body.inertia:.4g} "
                        f"kg m2/m, sum k r^2 = {kr:.4g} N)"))
    _, rig_k, _, extra = body.rig_constants()
    for d, name in enumerate(("sway", "heave", "roll")):
        if rig_k[d] > 0 and name in body.dofs:
            m = (body.mass, body.mass, body.inertia)[d] + extra[d]
            out.append((fraction * math.sqrt(m / rig_k[d]), f"rig in {name} (dt <= {fraction:g} sqrt(M / k))"))
    return out
