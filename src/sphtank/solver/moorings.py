"""Mooring lines in time: tension-only linear springs from a fairlead on a body to a fixed
anchor (the paper's light spring model, docs/method.md 6.7).  SI units per unit width."""
from __future__ import annotations

import numpy as np

from sphtank.solver.kernels.body import line_tension


def tension(length, rate, initial_length, pretension, stiffness, damping=0.0):
    """The line law kernels.body.line_tension over arrays (broadcast): T = max(0, T0 +
    k (l - l_initial) + c dl/dt), the damping only on a taut line."""
    args = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in
                                 (length, rate, initial_length, pretension, stiffness, damping)))
    out = np.array([line_tension(*vals) for vals in zip(*(a.ravel() for a in args))]).reshape(args[0].shape)
    return out if out.ndim else float(out)


def line_state(fairlead, anchor, fairlead_velocity):
    """(length, dl/dt, unit vector from fairlead to anchor) of each line; arrays (n, 2).
    (The reference of kernels.body.line_loads in tests/unit/test_mooring.py.)"""
    d = np.asarray(anchor, dtype=float) - np.asarray(fairlead, dtype=float)
    length = np.hypot(d[:, 0], d[:, 1])
    e = d / length[:, None]
    rate = -np.sum(np.asarray(fairlead_velocity) * e, axis=1)  # the fairlead moving away stretches it
    return length, rate, e


__all__ = ["tension", "line_state"]
