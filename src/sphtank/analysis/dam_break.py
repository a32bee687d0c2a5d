"""The surge front of a dam break against an experiment (Koshizuka & Oka 1996 in
config/reference/): the furthest fluid particle, read at the experiment's times."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd


def read_front_reference(path) -> tuple[np.ndarray, np.ndarray, str]:
    """(t in s, front x in m, source line) of a two-column reference file whose first line
    names the source and whose second line is the header."""
    path = Path(path)
    lines = path.read_text().splitlines()
    data = np.loadtxt(path, skiprows=2, ndmin=2)
    if data.shape[1] < 2 or len(data) == 0:
        raise ValueError(f"{path}: expected two columns (time s, front x m) after two header lines")
    # ASCII only (the distributed file's page range holds a stray U+0096 for its dash)
    source = "".join(c if 32 <= ord(c) < 127 else "-" for c in lines[0].strip())
    return data[:, 0], data[:, 1], source


def front_errors(run, scene, t_ref, x_ref) -> pd.DataFrame:
    """The SPH front (run.nc fluid_x_max, linear in time between outputs) at each reference
    time within the run, against the reference: columns time_s, reference_m, sph_m,
    error_pct, compared.  Points whose front lies within 2h of the end wall (the water
    there is held by the wall, not by the surge) and times beyond the run are kept with
    compared = False."""
    if "fluid_x_max" not in run:
        raise ValueError("run.nc has no fluid_x_max (a run written by an older sphtank): rerun the case")
    t = run.time.values
    x = run.fluid_x_max.values
    sph = np.interp(t_ref, t, x, left=np.nan, right=np.nan)
    reach = scene.tank.length - 2.0 * scene.numerics.h
    compared = (t_ref >= t[0]) & (t_ref <= t[-1]) & (x_ref < reach) & np.isfinite(sph)
    return pd.DataFrame({"time_s": t_ref, "reference_m": x_ref, "sph_m": sph,
                         "error_pct": 100.0 * (sph / x_ref - 1.0), "compared": compared})


def summary(table: pd.DataFrame) -> dict:
    """Mean and largest |error| (%) over the compared points, and where the largest lies."""
    c = table[table.compared]
    if c.empty:
        return {"points": 0, "mean_abs_error_pct": np.nan, "max_abs_error_pct": np.nan, "max_at_s": np.nan}
    a = c.error_pct.abs()
    return {"points": int(len(c)), "mean_abs_error_pct": float(a.mean()),
            "max_abs_error_pct": float(a.max()), "max_at_s": float(c.time_s[a.idxmax()])}
