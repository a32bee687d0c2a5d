"""The engine's still-water checks from one run.nc (the engine issue's criteria): pressure
against hydrostatics at each probe, the peak speed after the first second, the mean free
surface, the fluid mass."""
from __future__ import annotations

import numpy as np
import pandas as pd

# the engine issue's bounds
PRESSURE_BOUND = 0.02  # |p / (rho0 g (d - y)) - 1| over the last second
SPEED_BOUND = 0.02  # peak speed after the first second / sqrt(g d)
SETTLE_S = 1.0  # s: the speed bound applies after this
AVERAGE_S = 1.0  # s: pressures averaged over the last second (the column rings at 4 d / c0)
LEVEL_S = 0.5  # s: the mean free surface over the last half second, bound dx / 2


def hydrostatic_error(run, probe, window_s, rho0, g, depth) -> float:
    """p / (rho0 g (d - y)) - 1 at a probe, p averaged over the run's last window_s seconds."""
    y = float(run.probe_y.sel(probe=probe))
    p = float(run.pressure.sel(probe=probe).where(run.time >= run.time[-1] - window_s, drop=True).mean())
    return p / (rho0 * g * (depth - y)) - 1.0


def checks(run, scene) -> pd.DataFrame:
    """One row per check: check, sph, bound, unit, within (sph and bound in the same unit;
    pressures and speed in % of their reference)."""
    rho0, g, d = scene.fluid.reference_density, scene.fluid.gravity, scene.water.depth
    t = run.time
    rows = []
    for name in run.probe.values:
        y = float(run.probe_y.sel(probe=name))
        err = 100.0 * hydrostatic_error(run, name, AVERAGE_S, rho0, g, d)
        rows.append({"check": f"pressure at {name} (y = {y:g} m), last {AVERAGE_S:g} s, vs rho0 g (d - y)",
                     "sph": err, "bound": 100.0 * PRESSURE_BOUND, "unit": "%", "within": abs(err) < 100 * PRESSURE_BOUND})
    after = run.max_speed.where(t >= SETTLE_S, drop=True)
    peak = 100.0 * float(after.max()) / np.sqrt(g * d) if after.size else np.nan
    rows.append({"check": f"peak fluid speed after {SETTLE_S:g} s, vs sqrt(g d)", "sph": peak,
                 "bound": 100.0 * SPEED_BOUND, "unit": "%", "within": bool(peak < 100.0 * SPEED_BOUND)})
    if run.sizes.get("gauge", 0):
        level = float(run.elevation.where(t >= t[-1] - LEVEL_S, drop=True).mean())
        rows.append({"check": f"mean free surface over the gauges, last {LEVEL_S:g} s", "sph": level,
                     "bound": 0.5 * scene.numerics.dx, "unit": "m", "within": abs(level) < 0.5 * scene.numerics.dx})
    m = run.fluid_mass.values
    drift = float(np.max(np.abs(m / m[0] - 1.0)))
    rows.append({"check": "fluid mass, largest relative change", "sph": drift, "bound": 1e-12, "unit": "1",
                 "within": drift < 1e-12})
    return pd.DataFrame(rows)
