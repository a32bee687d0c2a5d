"""Fig. 8 analogue: sway, heave and roll of the moored submerged box of validation case 2
(Peng et al. 2013), SPH and, when given, the experiment."""
from __future__ import annotations

import os
import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from ...analysis.case2 import NO_REFERENCE, analysis_window, rmse, sph_series  # noqa: E402
from ..style import footer, source_line  # noqa: E402

MOTIONS = (("sway", "sway (m)", True), ("heave", "heave (m)", True), ("roll", "roll (rad)", False))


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
    """Sway and heave of the centre of gravity (m) and roll (rad, anticlockwise positive)
    against time, whole record, the analysis window shaded; the experiment overlaid where
    ``reference`` has the column.  Returns {motion: RMSE (sway, heave / H; roll rad) or NaN}."""
    H, T = scene.wavemaker.wave_height, scene.wavemaker.wave_period
    window = analysis_window(window, float(run.time[-1]), T)
    fig, axes = plt.subplots(3, 1, figsize=(10, 7.5), sharex=True)
    out = {}
    for ax, (name, label, per_H) in zip(axes, MOTIONS):
        t, x = sph_series(run, name)
        ax.axvspan(*window, color="0.92", zorder=0)
        ax.plot(t, x, lw=0.9, label="SPH")
        title = name
        out[name] = float("nan")
        if reference is not None and reference.has(name):
            ax.plot(reference.time, reference.series[name], lw=0.9, ls="--", color="k", label="experiment")
            e, n = rmse(t, x, reference.time, reference.series[name], window)
            out[name] = e / H if per_H else e
            title += (f": RMSE/H {e / H:.3f}" if per_H else f": RMSE {e:.4f} rad") + f" over {n} samples"
        elif reference is not None:
            title += f": no {name} in the experimental series"
        ax.set_title(title, fontsize=9)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, loc="upper left")
    if reference is None:
        axes[0].text(0.99, 0.95, NO_REFERENCE, transform=axes[0].transAxes, ha="right", va="top",
                     fontsize=9, color="C3")
    axes[-1].set_xlabel("t (s)")
    axes[-1].set_xlim(float(run.time[0]), float(run.time[-1]))
    fig.suptitle(f"Ren et al. Fig. 8: case 2 (Peng et al. 2013), body motions from rest; "
                 f"T = {T:g} s, H = {H:g} m; grey: analysis window", fontsize=10)
    what = f"window {window[0]:g}-{window[1]:g} s; paper: Ren et al., Fig. 8; " + \
        (reference.describe(short=True) if reference is not None else NO_REFERENCE)
    text = textwrap.fill(source_line(run, what), 170)  # a long experiment path wraps
    footer(fig, text)
    fig.tight_layout(rect=(0, 0.02 + 0.018 * text.count("\n"), 1, 0.97))
    _save(fig, path)
    plt.close(fig)
    return out
