"""Stability under stress (issue "Fast and accurate", item 2): scenes that push the solver
to its edges at coarse resolution (dx = 0.04 m).  Each must either finish with bounded
diagnostics or stop with the engine's clear error (InstabilityError, or SceneError before
any compute), and never write a NaN.  Used by tests/physics/test_stress.py and by the
workflow's benchmark_stress rule, which writes the report table."""
from __future__ import annotations

import copy
import time
from pathlib import Path

import numpy as np
import xarray as xr

from sphtank import scenes
from sphtank.simulation import InstabilityError, from_scene

DX = 0.04
BOX = {"name": "box", "width": 0.40, "height": 0.16, "motion": "free"}


def _tank(cases, **over):
    """The case-2 tank at dx = 0.04 without its body: piston, absorption, damping zone."""
    doc = copy.deepcopy(scenes.load(Path(cases) / "peng2013.yaml").raw)
    for k in ("bodies", "moorings", "probes"):
        doc.pop(k, None)
    doc = scenes.merge(doc, {"numerics": {"dx": DX}, "output": {"every": 0.05, "snapshot_times": []}})
    return scenes.merge(doc, over)


def _still(cases, length, duration, **over):
    doc = copy.deepcopy(scenes.load(Path(cases) / "still_water.yaml").raw)
    doc = scenes.merge(doc, {"tank": {"length": length}, "numerics": {"dx": DX}, "run": {"duration": duration},
                             "output": {"every": 0.1, "snapshot_times": []}, "probes": [],
                             "gauges": [{"name": "G", "x": 0.5 * length}]})
    return scenes.merge(doc, over)


def _moored(cases, stiffness, duration=4.0):
    doc = _tank(cases, run={"duration": duration})
    src = scenes.load(Path(cases) / "peng2013.yaml").raw
    doc["bodies"] = copy.deepcopy(src["bodies"])
    doc["moorings"] = [{**m, "stiffness": stiffness} for m in copy.deepcopy(src["moorings"])]
    return doc


def scenarios(cases):
    """{name: (what it stresses, scene document)}."""
    steep_T = 1.0
    return {
        "still_water_100s": ("100 s of still water (1.2 m tank)", _still(cases, 1.2, 100.0)),
        "steep_waves_over_submerged_box": (
            "H/L = 0.08 (H = 0.123 m, T = 1 s) breaking over a fixed box 4 cm below the SWL",
            {**_tank(cases, wavemaker={"wave_height": 0.123, "wave_period": steep_T}, run={"duration": 6.0}),
             "bodies": [{"name": "box", "center": [2.95, 0.48], "width": 0.40, "height": 0.16,
                         "motion": "fixed"}]}),
        "body_density_300": ("a free box of density 300 in waves (H = 0.046 m)",
                             {**_tank(cases, run={"duration": 5.0}),
                              "bodies": [{**BOX, "center": [2.95, 0.6 - 0.048 + 0.08], "density": 300.0}]}),
        "body_density_950": ("a free box of density 950 in waves (H = 0.046 m)",
                             {**_tank(cases, run={"duration": 5.0}),
                              "bodies": [{**BOX, "center": [2.95, 0.6 - 0.152 + 0.08], "density": 950.0}]}),
        "line_stiffness_1e3": ("case 2's moored box with 1e3 N/m lines", _moored(cases, 1.0e3)),
        "line_stiffness_1e7": ("case 2's moored box with 1e7 N/m lines (2 s: dt <= 0.1 sqrt(M/k))",
                               _moored(cases, 1.0e7, duration=2.0)),
        "body_one_dx_from_wall": ("a fixed box one dx from the end wall (must be refused before compute)",
                                  {**_still(cases, 2.4, 1.0), "bodies": [{"name": "box", "center": [2.4 - DX - 0.2, 0.5],
                                                                   "width": 0.40, "height": 0.16, "motion": "fixed"}]}),
        "cfl_0.6": ("the case-2 wave tank at CFL 0.6 (default 0.2)",
                    _tank(cases, numerics={"cfl": 0.6}, run={"duration": 5.0})),
    }


def run_scenario(name, out_dir, cases):
    """Run one scenario; a row: what happened, when, and the diagnostics that bound it."""
    what, doc = scenarios(cases)[name]
    doc = copy.deepcopy(doc)
    doc["name"] = name
    row = {"scenario": name, "stresses": what, "outcome": "", "message": "", "simulated_s": 0.0,
           "duration_s": doc["run"]["duration"], "max_density_deviation": np.nan,
           "energy_drift": np.nan, "nan_in_output": False, "wall_s": 0.0}
    try:
        scene = scenes.from_dict(doc)
    except scenes.SceneError as exc:
        row.update(outcome="refused before compute", message=" ".join(str(exc).split()))
        return row
    out = Path(out_dir) / name
    t0 = time.perf_counter()
    try:
        from_scene(scene, out).run()
        row["outcome"] = "finished"
    except InstabilityError as exc:
        row.update(outcome="stopped (InstabilityError)", message=str(exc))
    row["wall_s"] = round(time.perf_counter() - t0, 2)
    run_nc = out / "run.nc"
    if run_nc.exists():
        with xr.open_dataset(run_nc) as run:
            run = run.load()
        floats = [v for v in run.data_vars if run[v].dtype.kind == "f" and v not in ("pressure", "elevation")]
        row["nan_in_output"] = bool(any(not np.all(np.isfinite(run[v].values)) for v in floats))
        row["simulated_s"] = float(run.time.values[-1])
        row["max_density_deviation"] = float(np.nanmax(run.max_density_deviation.values))
        e = (run.kinetic_energy + run.potential_energy).values
        row["energy_drift"] = float((e[-1] - e[0]) / abs(e[0])) if e.size > 1 else 0.0
    return row


def report(rows, csv_path, md_path, source=""):
    """The stress table as CSV and Markdown."""
    import pandas as pd

    from sphtank.output.netcdf import write_text

    df = pd.DataFrame(rows)
    write_text(f"# {source}\n" + df.to_csv(index=False, float_format="%.4g"), csv_path)
    write_text("# Stability under stress (dx = 0.04 m)\n\n_" + source + "_\n\n"
               "Each scene must finish with bounded diagnostics or stop with a clear error; "
               "max_density_deviation is the largest |rho/rho0 - 1| of the fluid over the run, "
               "energy_drift the change of kinetic + potential energy over the initial total.\n\n"
               + df.to_markdown(index=False, floatfmt=".4g") + "\n", md_path)
    return df


__all__ = ["scenarios", "run_scenario", "report"]
