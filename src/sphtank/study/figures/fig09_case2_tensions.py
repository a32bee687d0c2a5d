"""Fig. 9 analogue: seaward and leeward mooring-line tensions of validation case 2 (Peng
et al. 2013), SPH with the pretension and, when given, the experiment."""
from __future__ import annotations

from ...analysis.case2 import pretension
from .case2_series import series_figure

LINES = ("mooring_seaward", "mooring_leeward")


def make(run, scene, window, path, reference=None):
    """Line tension (N/m, per metre of width) of the seaward and leeward lines against
    time, whole record, the analysis window shaded and the pretension dashed; the
    experiment overlaid where ``reference`` has the column.  Returns {column: RMSE (N/m)
    or NaN}."""
    panels = []
    for name in LINES:
        t0 = pretension(run, name)

        def dashed(ax, t0=t0):
            ax.axhline(t0, color="C2", ls="--", lw=1.0, label=f"pretension {t0:.1f} N/m")

        panels.append((name, f"{name.split('_', 1)[1]} line", "tension (N/m)", False, "N/m", dashed))
    return series_figure(run, scene, window, path, reference, panels, 9,
                         "mooring line tensions per metre width", (10, 6))
