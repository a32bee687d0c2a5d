"""Fig. 12 analogue: reflected and transmitted wave heights against the relative body
length lf/L of the moored floating body (d1 = 10 cm, 700 kg/m3)."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sphtank.reproduction.figures.study_style import finish_study, paper_row, paper_table  # noqa: E402

NAMED = (0.09, 0.41, 0.63)  # lf/L of the three cases the paper discusses (Fig. 13)
STUDY_D1 = 0.10  # m: immersion of the length study; its lf/L = 0.41 case is Table 4's d1 = 10 cm
CURVES = (("reflected_height", "Hr/H", "o"), ("transmitted_height_1", "Ht1/H", "s"),
          ("transmitted_height_2", "Ht2/H", "^"))


def named_indices(length, targets=NAMED):
    """Index along relative_length of the point nearest each target lf/L."""
    r = np.asarray(length["relative_length"].values, dtype=float)
    return [int(np.nanargmin(np.abs(r - t))) for t in targets]


def figure(length, path):
    """Hr/H, Ht1/H and Ht2/H (H the nominal wave height) against lf/L, markers with lines;
    the three named cases marked; open markers: the paper's Table 4 (d1 = 10 cm) heights
    for the same body and wave as lf/L = 0.41.  Returns the PNG path."""
    H = float(length.attrs.get("wave_height_m", 0.08))
    r = np.asarray(length["relative_length"].values, dtype=float)
    fig, ax = plt.subplots(figsize=(9.5, 5))
    top = 1.0
    for k, (name, label, marker) in enumerate(CURVES):
        y = np.asarray(length[name].values, dtype=float) / H if name in length else np.full(r.shape, np.nan)
        ax.plot(r, y, marker=marker, lw=1.2, color=f"C{k}", label=f"{label} (SPH)")
        top = max(top, float(np.nanmax(y))) if np.isfinite(y).any() else top
    lf = length["body_length"].values if "body_length" in length.coords else np.full(r.shape, np.nan)
    T = length["wave_period"].values if "wave_period" in length.coords else np.full(r.shape, np.nan)
    for i in named_indices(length):
        ax.axvline(r[i], color="0.5", ls=":", lw=1)
        last = r[i] >= np.nanmax(r)
        ax.text(r[i], 0.99, f" lf/L = {r[i]:.2f} \n lf {float(lf[i]):.2f} m, T {float(T[i]):.1f} s ",
                transform=ax.get_xaxis_transform(), fontsize=7, va="top", ha="right" if last else "left",
                color="0.3")
    row = paper_row(paper_table("table4_floating_immersion"), STUDY_D1)
    i41 = named_indices(length, (0.41,))[0]
    if row is not None:
        top = max(top, float(row["Hr_cm"]) / 100.0 / H)
        for k, (col, label) in enumerate((("Hr_cm", "Hr/H"), ("Ht1_cm", "Ht1/H"), ("Ht2_cm", "Ht2/H"))):
            ax.plot([r[i41]], [float(row[col]) / 100.0 / H], marker=CURVES[k][2], ms=10, mfc="none",
                    mec=f"C{k}", ls="none", label=f"{label} paper Table 4 (d1 = 10 cm)")
    ax.set_xlabel("relative body length lf/L")
    ax.set_ylabel("wave height / H")
    ax.set_ylim(0.0, 1.2 * top)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.set_title(f"Ren et al. Fig. 12: reflection and transmission against lf/L (H = {H:g} m)", fontsize=10)
    what = ("H = nominal wave height; the paper prints no numbers for Fig. 12 (open markers: its Table 4 "
            "row d1 = 10 cm, the same body and wave as lf/L = 0.41); paper: Ren et al., Fig. 12")
    return finish_study(fig, length, what, path)
