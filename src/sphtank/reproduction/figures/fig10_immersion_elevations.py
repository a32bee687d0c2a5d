"""Fig. 10 analogue: free-surface elevation at the gauges W1-W4 for the six immersion depths
d1 of the moored floating body (last steady periods), with the paper's Table 4 heights."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sphtank.reproduction.figures.study_style import N_PERIODS, finish_study, fmt_cm, note_empty, paper_row, paper_table, series, steady_span, value

GAUGES = ("W1", "W2", "W3", "W4")


def _paper_heights(structure, d1):
    """(Hr, Ht1, Ht2) in m printed by the paper for this structure and d1, or NaNs."""
    if structure == "fixed":
        row, cols = paper_row(paper_table("table6_fixed_vs_floating"), d1), \
            ("fixed_Hr_cm", "fixed_Ht1_cm", "fixed_Ht2_cm")
    else:
        row, cols = paper_row(paper_table("table4_floating_immersion"), d1), ("Hr_cm", "Ht1_cm", "Ht2_cm")
    if row is None:
        return (float("nan"),) * 3
    return tuple(float(row[c]) / 100.0 for c in cols)


def figure(immersion, path, structure="floating"):
    """Elevation (m) against t (s) at W1-W4 (columns) for each d1 (rows), the last
    N_PERIODS periods of each case's steady window; W1 states Hr and W3 Ht1, Ht2, ours and
    the paper's (Table 4 floating, Table 6 fixed).  Returns the PNG path."""
    ds = immersion.sel(structure=structure)
    T = float(immersion.attrs.get("wave_period_s", np.nan))
    d1s = [float(v) for v in ds["d1"].values]
    fig, axes = plt.subplots(len(d1s), len(GAUGES), figsize=(13, 1.9 * len(d1s) + 1.2),
                             sharex="row", sharey=True, squeeze=False)
    for i, d1 in enumerate(d1s):
        case = ds.isel(d1=i)
        t0, t1 = steady_span(case, T)
        Hr_p, Ht1_p, Ht2_p = _paper_heights(structure, d1)
        for j, g in enumerate(GAUGES):
            ax = axes[i, j]
            t, eta = series(case, "elevation", t0, t1, gauge=g)
            if np.isfinite(eta).any():
                ax.plot(t, eta, lw=0.9)
                ax.set_xlim(t0, t1)
            else:
                note_empty(ax, "no elevation series")
            ax.axhline(0.0, color="0.6", lw=0.5)
            ax.grid(alpha=0.3)
            if j == 0:
                ax.set_ylabel(f"d1 = {100 * d1:g} cm\nelevation (m)", fontsize=8)
            note = None
            if g == "W1":
                note = f"Hr {fmt_cm(value(case, 'reflected_height'))} ({fmt_cm(Hr_p)}) cm"
            elif g == "W3":
                note = (f"Ht1 {fmt_cm(value(case, 'transmitted_height_1'))} ({fmt_cm(Ht1_p)}), "
                        f"Ht2 {fmt_cm(value(case, 'transmitted_height_2'))} ({fmt_cm(Ht2_p)}) cm")
            title = f"{g} (x = {value(case.sel(gauge=g), 'gauge_x'):.2f} m)" if i == 0 else g
            ax.set_title(title + (f": {note}" if note else ""), fontsize=7.5 if note else 8.5)
    for ax in axes[-1]:
        ax.set_xlabel("t (s)")
    fig.suptitle(f"Ren et al. Fig. 10: surface elevation for different immersion depths d1, {structure} "
                 f"structure (T = {T:g} s, H = {immersion.attrs.get('wave_height_m', '?')} m)", fontsize=10)
    table = "Table 6 (fixed)" if structure == "fixed" else "Table 4"
    what = (f"last {N_PERIODS} periods of each steady window; titles: heights SPH (paper {table}) "
            f"(the paper prints no elevation series values); paper: Ren et al., Fig. 10")
    return finish_study(fig, ds, what, path)
