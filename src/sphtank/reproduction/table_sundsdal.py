"""Validation case 3 (Sundsdal et al. 2025): SPH against the laboratory, run by run (table)
and as RAO curves against the period beside the rectangle's linear theory (figure), each
stating where its numbers came from."""
from __future__ import annotations

import numpy as np
import pandas as pd

from sphtank.analysis import sundsdal
from sphtank.output.netcdf import provenance_comment, provenance_details, write_text
from sphtank.reproduction.style import source_line


def table(pairs, reference_dir, depth: float, section: dict) -> pd.DataFrame:
    """The rows of analysis.sundsdal.compare for each (run name, body run, empty run) of pairs
    (run.nc datasets), in one table."""
    rows = []
    for run, body, empty in pairs:
        rows += sundsdal.compare(sundsdal.reference_run(reference_dir, run), body, empty, depth, section)
    return pd.DataFrame(rows)


def write(pairs, reference_dir, depth, section, csv_path, md_path) -> pd.DataFrame:
    """table() as CSV and Markdown, headed by the first body run's source line and provenance."""
    t = table(pairs, reference_dir, depth, section)
    first = pairs[0][1]
    src = source_line(first, f"runs {', '.join(r for r, _, _ in pairs)}; laboratory: Sundsdal et al. (2025)")
    write_text(f"# {src}\n" + provenance_comment(first.attrs) + t.to_csv(index=False, float_format="%.5g",
                                                                           na_rep="NaN"), csv_path)
    md = ("# Validation case 3: the ship section of Sundsdal et al. (2025), SPH against the laboratory\n\n"
          f"_{src}_\n\n"
          "Per run: the first harmonic of sway, heave and roll of the centre of gravity over the "
          "laboratory's window (the same seconds after the ramp's start) as sway/a, heave/a and "
          "roll/(k a), a the incident amplitude at the model's centre without the model (SPH: its "
          "empty-flume run; the laboratory: its own); phases in degrees leading the incident crest "
          "at the model's centre; mean offsets in m and rad, and the mean drift force in N/m (SPH: "
          "minus the rig's mean force; the laboratory: the springs'; theory: the waves' momentum "
          "flux with the theory's K_R and K_T, method.md 9.7, its mean sway that force over the "
          "spring); K_R (Mansard & Funke, WP2-WP4) and "
          "K_T (WP6 over a). camera and independent are the laboratory's two estimates (the "
          "accelerometer for heave and roll, the spring force for sway), their difference the "
          "measurement's uncertainty (measured_spread); theory is the linear radiation theory of a "
          "rectangle of the same beam and draft on the same spring (the bilges left out).\n\n"
          + t.to_markdown(index=False, floatfmt=".4g") + "\n")
    md += provenance_details(provenance_comment(first.attrs, prefix="").splitlines(), code=True)
    write_text(md, md_path)
    return t


def figure(t: pd.DataFrame, depth, section, path, run_for_source):
    """RAO curves (heave/a, roll/(k a), sway/a) against the period: the laboratory's two
    estimates as a bar between them, SPH as points, the rectangle's theory as a line."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from sphtank.reproduction.style import finish

    periods = np.linspace(0.6, 1.6, 121)
    theory = [sundsdal.theory_raos(T, depth, **section) for T in periods]
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.6))
    for ax, (dof, quantity) in zip(axes, (("heave", "heave/a"), ("roll", "roll/(k a)"), ("sway", "sway/a"))):
        rows = t[t["quantity"] == quantity]
        ax.plot(periods, [th[dof][0] for th in theory], color="0.5", lw=1.2, label="rectangle, linear theory")
        lo = rows[["camera", "independent"]].min(axis=1)
        hi = rows[["camera", "independent"]].max(axis=1)
        mid = 0.5 * (lo + hi)
        ax.errorbar(rows["period_s"], mid, yerr=[mid - lo, hi - mid], fmt="s", color="k", ms=3, capsize=4,
                    label="laboratory (camera to independent)")
        ax.plot(rows["period_s"], rows["sph"], "o", mfc="none", mec="C3", mew=1.5, ms=8, label="SPH")
        # the inviscid theory's resonance peaks would flatten the measured points: the axis
        # goes to twice the largest measured or SPH value
        top = np.nanmax(np.r_[hi.to_numpy(float), rows["sph"].to_numpy(float)])
        if np.isfinite(top) and top > 0:
            ax.set_ylim(0.0, 2.0 * top)
        ax.set_xlabel("T (s)")
        ax.set_ylabel(quantity)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    finish(fig, run_for_source, "validation case 3 (Sundsdal et al. 2025): RAOs against the period; "
           "each run's a from its empty-flume run", path)
