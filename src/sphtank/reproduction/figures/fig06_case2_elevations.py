"""Fig. 6 analogue: free-surface elevation at the gauges W1-W4 of validation case 2 (the
moored submerged box of Peng et al. 2013), SPH and, when given, the experiment."""
from __future__ import annotations

from sphtank.reproduction.figures.case2_series import series_figure

GAUGES = ("W1", "W2", "W3", "W4")


def make(run, scene, window, path, reference=None):
    """W1..W4 elevation (m) against time, whole record, the analysis window shaded; the
    experiment overlaid where ``reference`` (analysis.case2.Reference) has the gauge.
    Returns {gauge: RMSE / H or NaN}."""
    panels = [(g, f"{g} (x = {float(run.gauge_x.sel(gauge=g)):.2f} m)", "elevation (m)", True, "m", None)
              for g in GAUGES]
    return series_figure(run, scene, window, path, reference, panels, 6, "free surface at W1-W4", (10, 8.5))
