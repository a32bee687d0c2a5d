"""The numerics-set benchmark's table and figure (results/<profile>/benchmark/): numerics.csv,
numerics.md and fig_numerics_pareto.png from the runs' JSON rows
(sphtank.benchmarks.numerics_sets.measure): each set's errors against its run time, per test.

Kept apart from the runs' module so that a change here redraws the table and the figure
(rule benchmark_numerics) without rerunning the runs."""
from __future__ import annotations

import json

from sphtank.benchmarks.numerics_sets import METRICS, NUMERICS_SETS
from sphtank.reproduction.accuracy_report import pareto_grid, pareto_panel

MARKERS = dict(zip(NUMERICS_SETS, ("o", "s", "D", "^", "v", "P", "*", "X", "h", "p")))
TITLES = {"waves_H04": "empty tank, H = 0.04 m: height decay, %/m",
          "waves_H08": "empty tank, H = 0.08 m: height decay, %/m",
          "still_water": "still water, 20 s: max(|u|/sqrt(g d), hydrostatic error)",
          "floating": "a free box at rest: |mean heave| / dx",
          "case1": "case 1: mean |probe / Mei & Black - 1|, P2-P8",
          "case2": "case 2: 1 - tension share in harmonics 1-3"}
# the measures each test's table shows, after set, dx and wall time
COLUMNS = {"waves_H04": ("decay_pct_per_m", "K_R_tank"), "waves_H08": ("decay_pct_per_m", "K_R_tank"),
           "still_water": ("max_speed_over_sqrt_gd", "hydrostatic_error"),
           "floating": ("mean_heave_over_dx", "heave_std_m"),
           "case1": ("probe_error", "noise_ratio_max", "noise_probe", "noise_line_hz", "noise_line_share",
                     "K_R", "K_T"),
           "case2": ("tension_harmonic_share_min", "slack_fraction_max")}


def source_line(rows, profile, report_prov):
    """Where the rows came from: the runs' commits and CPUs, and the drawing commit."""
    def tag(commit, dirty):
        return f"{str(commit)[:10]}{' (dirty)' if int(dirty) else ''}"

    runs = sorted({tag(r.get("git_commit", "unknown"), r.get("git_dirty", 0)) for r in rows})
    cpus = sorted({str(r.get("cpu", "unknown")) for r in rows})
    line = (f"sphtank.benchmarks.numerics_sets, profile {profile}, {len(rows)} runs, "
            f"commit{'s' if len(runs) > 1 else ''} {', '.join(runs)}, {', '.join(cpus)}")
    drawn = tag(report_prov["git_commit"], report_prov["git_dirty"])
    return line if runs == [drawn] else line + f"; table and figure at commit {drawn}"


def _cell(v):
    if isinstance(v, float):
        return f"{v:.4g}"
    return "" if v is None else str(v)


def report(rows, csv_path, md_path, fig_path, source):
    """Write the CSV (one row per run, nested measures as JSON), the Markdown tables (per
    test: each set's measures and wall time, the Pareto front marked) and the figure."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pandas as pd

    from sphtank.output.netcdf import write_text
    from sphtank.reproduction.style import footer, save_png

    flat = [{k: (json.dumps(v, sort_keys=True) if isinstance(v, dict) else v) for k, v in r.items()} for r in rows]
    df = pd.DataFrame(flat).sort_values(["metric", "dx_m", "set"]).reset_index(drop=True)
    write_text(f"# {source}\n" + df.to_csv(index=False), csv_path)
    lines = ["# Accuracy against run time per numerics set", "", f"Source: {source}", "",
             "Sets and tests: `sphtank.benchmarks.numerics_sets` (docs/performance.md). Each test's "
             "`error` ranks the sets; a set is on the front when no other set at any dx is both faster "
             "and more accurate on that test.", ""]
    metrics = [m for m in METRICS if m in set(df.metric)]
    fig, panels, colours = pareto_grid(metrics, df.dx_m, 5.6, 3.8, 1.0)
    for ax, metric in zip(panels, metrics):
        sub = df[df.metric == metric].reset_index(drop=True)
        front = pareto_panel(ax, sub, lambda r: colours[r.dx_m], lambda r: MARKERS.get(r.set, "x"))
        ax.set_xlabel("wall time of the run, s")
        ax.set_title(TITLES[metric], fontsize=9)
        ax.grid(True, which="both", lw=0.3)
        cols = COLUMNS[metric]
        lines += [f"## {metric}", "", f"{TITLES[metric]}.", "",
                  "| set | dx m | wall s | " + " | ".join(cols) + " | status | on the front |",
                  "|---|---|---|" + "---|" * len(cols) + "---|---|"]
        for i, r in sub.sort_values(["dx_m", "wall_s"], ascending=[False, True]).iterrows():
            vals = " | ".join(_cell(r.get(c)) for c in cols)
            lines.append(f"| {r.set} | {r.dx_m:g} | {r.wall_s:.1f} | {vals} | {r.status} | {'yes' if i in front else ''} |")
        lines.append("")
    handles = [plt.Line2D([], [], ls="", marker=m, color="0.4", label=k) for k, m in MARKERS.items() if k in set(df.set)]
    handles += [plt.Line2D([], [], ls="", marker="o", color=c, label=f"dx = {dx:g} m") for dx, c in colours.items()]
    handles.append(plt.Line2D([], [], ls="", marker="o", mfc="none", mec="crimson", ms=10, label="Pareto front"))
    fig.legend(handles=handles, loc="upper center", ncol=min(len(handles), 5), fontsize=7, frameon=False)
    footer(fig, source)
    fig.tight_layout(rect=(0, 0.03, 1, 1.0 - 0.9 / fig.get_figheight()))
    save_png(fig, fig_path)
    plt.close(fig)
    write_text("\n".join(lines) + "\n", md_path)
    return df


__all__ = ["source_line", "report", "MARKERS"]
