"""Fig. 6 analogue: free-surface elevation at the gauges W1-W4 of validation case 2 (the
moored submerged box of Peng et al. 2013), SPH and, when given, the experiment."""
from __future__ import annotations

import os
import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from ...analysis.case2 import NO_REFERENCE, analysis_window, rmse, sph_series  # noqa: E402
from ..style import footer, source_line  # noqa: E402

GAUGES = ("W1", "W2", "W3", "W4")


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
    """W1..W4 elevation (m) against time, whole record, the analysis window shaded; the
    experiment overlaid where ``reference`` (analysis.case2.Reference) has the gauge.
    Returns {gauge: RMSE / H or NaN}."""
    H, T = scene.wavemaker.wave_height, scene.wavemaker.wave_period
    window = analysis_window(window, float(run.time[-1]), T)
    fig, axes = plt.subplots(4, 1, figsize=(10, 8.5), sharex=True)
    out = {}
    for ax, name in zip(axes, GAUGES):
        t, eta = sph_series(run, name)
        ax.axvspan(*window, color="0.92", zorder=0)
        ax.plot(t, eta, lw=0.9, label="SPH")
        title = f"{name} (x = {float(run.gauge_x.sel(gauge=name)):.2f} m)"
        out[name] = float("nan")
        if reference is not None and reference.has(name):
            ax.plot(reference.time, reference.series[name], lw=0.9, ls="--", color="k", label="experiment")
            e, n = rmse(t, eta, reference.time, reference.series[name], window)
            out[name] = e / H
            title += f": RMSE/H {e / H:.3f} over {n} samples"
        elif reference is not None:
            title += f": no {name} in the experimental series"
        ax.set_title(title, fontsize=9)
        ax.set_ylabel("elevation (m)")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, loc="upper left")
    if reference is None:
        axes[0].text(0.99, 0.95, NO_REFERENCE, transform=axes[0].transAxes, ha="right", va="top",
                     fontsize=9, color="C3")
    axes[-1].set_xlabel("t (s)")
    axes[-1].set_xlim(float(run.time[0]), float(run.time[-1]))
    fig.suptitle(f"Ren et al. Fig. 6: case 2 (Peng et al. 2013), free surface at W1-W4; "
                 f"T = {T:g} s, H = {H:g} m; grey: analysis window", fontsize=10)
    what = f"window {window[0]:g}-{window[1]:g} s; paper: Ren et al., Fig. 6; " + \
        (reference.describe(short=True) if reference is not None else NO_REFERENCE)
    text = textwrap.fill(source_line(run, what), 170)  # a long experiment path wraps
    footer(fig, text)
    fig.tight_layout(rect=(0, 0.02 + 0.018 * text.count("\n"), 1, 0.97))
    _save(fig, path)
    plt.close(fig)
    return out
