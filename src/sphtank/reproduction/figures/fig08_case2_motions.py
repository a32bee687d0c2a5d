"""Fig. 8 analogue: sway, heave and roll of the moored box of validation case 2 (Peng et
al. 2013), SPH and, when given, the experiment."""
from __future__ import annotations

from sphtank.reproduction.figures.case2_series import series_figure

MOTIONS = (("sway", "sway (m)", True), ("heave", "heave (m)", True), ("roll", "roll (rad)", False))


def make(run, scene, window, path, reference=None):
    """Sway and heave of the centre of gravity (m) and roll (rad, anticlockwise positive)
    against time, whole record, the analysis window shaded; the experiment overlaid where
    ``reference`` has the column.  Returns {motion: RMSE (sway, heave / H; roll rad) or NaN}."""
    panels = [(name, name, label, per_H, "rad", None) for name, label, per_H in MOTIONS]
    return series_figure(run, scene, window, path, reference, panels, 8, "body motions from rest", (10, 7.5))
