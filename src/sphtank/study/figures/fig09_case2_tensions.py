"""Fig. 9 analogue: tension of the seaward and leeward mooring lines of validation case 2
(Peng et al. 2013), SPH and, when given, the experiment, with the pretension."""
from __future__ import annotations

import os
import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from ...analysis.case2 import NO_REFERENCE, analysis_window, pretension, rmse, sph_series  # noqa: E402
from ..style import footer, source_line  # noqa: E402

LINES = ("mooring_seaward", "mooring_leeward")


def _save(fig, path, dpi=120):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        fig.savefig(tmp, dpi=dpi, format="png")
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


def make(run, scene, window, path, reference=None):
    """Line tension (N/m, per metre of width) of the seaward and leeward lines against
    time, whole record, the analysis window shaded and the pretension dashed; the
    experiment overlaid where ``reference`` has the column.  Returns {column: RMSE (N/m)
    or NaN}."""
    H, T = scene.wavemaker.wave_height, scene.wavemaker.wave_period
    window = analysis_window(window, float(run.time[-1]), T)
    fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    out = {}
    for ax, name in zip(axes, LINES):
        side = name.split("_", 1)[1]
        t, x = sph_series(run, name)
        t0 = pretension(run, name)
        ax.axvspan(*window, color="0.92", zorder=0)
        ax.plot(t, x, lw=0.9, label="SPH")
        ax.axhline(t0, color="C2", ls="--", lw=1.0, label=f"pretension {t0:.1f} N/m")
        title = f"{side} line"
        out[name] = float("nan")
        if reference is not None and reference.has(name):
            ax.plot(reference.time, reference.series[name], lw=0.9, ls="--", color="k", label="experiment")
            e, n = rmse(t, x, reference.time, reference.series[name], window)
            out[name] = e
            title += f": RMSE {e:.3f} N/m over {n} samples"
        elif reference is not None:
            title += f": no {name} in the experimental series"
        ax.set_title(title, fontsize=9)
        ax.set_ylabel("tension (N/m)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
    if reference is None:
        axes[0].text(0.99, 0.95, NO_REFERENCE, transform=axes[0].transAxes, ha="right", va="top",
                     fontsize=9, color="C3")
    axes[-1].set_xlabel("t (s)")
    axes[-1].set_xlim(float(run.time[0]), float(run.time[-1]))
    fig.suptitle(f"Ren et al. Fig. 9: case 2 (Peng et al. 2013), mooring line tensions per metre width; "
                 f"T = {T:g} s, H = {H:g} m; grey: analysis window", fontsize=10)
    what = f"window {window[0]:g}-{window[1]:g} s; paper: Ren et al., Fig. 9; " + \
        (reference.describe(short=True) if reference is not None else NO_REFERENCE)
    text = textwrap.fill(source_line(run, what), 170)  # a long experiment path wraps
    footer(fig, text)
    fig.tight_layout(rect=(0, 0.02 + 0.018 * text.count("\n"), 1, 0.97))
    _save(fig, path)
    plt.close(fig)
    return out
