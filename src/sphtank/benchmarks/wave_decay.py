"""The empty tank's wave decay for one set of numerics, the measurement behind the decay
table of docs/performance.md:

    python -m sphtank.benchmarks.wave_decay DX '{"alpha": 0.001, "density_diffusion": 0.1}' [OUT]

config/cases/wave_tank.yaml (piston at 0.2 m, d = 0.6 m, T = 1 s) with H = 0.046 m,
lengthened to 11 m with its damping zone over 8.2-11 m, 23 gauges every 0.3 m from 1.0 to
7.6 m, 23 s; the numerics given as JSON override the case's.  It prints one JSON row: the
incident first harmonic's decay fitted with its reflection over 18-23 s
(analysis.reflection.decaying_separation: the window opens a period and more after the
ramped front has settled at the last gauge, 16.25 s by linear theory, method.md 8.20;
an earlier window takes the front's rise for decay), the log-linear
slope of the gauges' first-harmonic amplitudes, K_R, the amplitudes, the steps and the
wall time.  The benchmark's `waves_H04` / `waves_H08` tests (numerics_sets) measure the
same over six wavelengths in a 14 m tank.
"""
from __future__ import annotations

import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from sphtank import scenes, simulation
from sphtank.analysis.reflection import decaying_separation, first_harmonic_amplitudes

HEIGHT, PERIOD, DEPTH = 0.046, 1.0, 0.6  # m, s, m
GAUGES = tuple(round(1.0 + 0.3 * k, 3) for k in range(23))  # 1.0 .. 7.6 m
WINDOW = (18.0, 23.0)  # s: the front settled at the last gauge (8.20) a period and more before


def scene(dx: float, numerics: dict, cases: Path = Path("config/cases")):
    """The decay test's Scene at spacing dx (m) with these numerics overrides."""
    return scenes.load(Path(cases) / "wave_tank.yaml", {
        "tank": {"length": 11.0}, "numerics": {"dx": dx, **numerics},
        "wavemaker": {"wave_height": HEIGHT, "wave_period": PERIOD},
        "damping": {"x_start": 8.2, "length": 2.8}, "run": {"duration": WINDOW[1]},
        "output": {"every": 0.02, "snapshot_times": []},
        "gauges": [{"name": f"g{x:.2f}", "x": float(x)} for x in GAUGES]})


def measure(dx: float, numerics: dict, out: Path) -> dict:
    """Run the test into out and return its row."""
    import xarray as xr

    sc = scene(dx, numerics)
    t0 = time.perf_counter()
    sim = simulation.from_scene(sc, out)
    sim.run()
    wall = time.perf_counter() - t0
    ds = xr.open_dataset(Path(out) / "run.nc", engine="netcdf4").load()
    t = ds.time.values
    etas = [ds.elevation.sel(gauge=f"g{x:.2f}").values for x in GAUGES]
    amp = np.abs(first_harmonic_amplitudes(t, etas, PERIOD, window=WINDOW))
    sep = decaying_separation(t, etas, np.array(GAUGES), PERIOD, DEPTH, x_ref=GAUGES[0], window=WINDOW)
    return {"dx_m": dx, "numerics": numerics, "decay_pct_per_m": round(100.0 * sep.decay, 2),
            "loglinear_pct_per_m": round(-100.0 * np.polyfit(GAUGES, np.log(amp), 1)[0], 2),
            "K_R": round(float(sep.reflection_coefficient), 4), "steps": int(sim.model.steps),
            "wall_s": round(wall, 1), "amplitudes_mm": [round(1000.0 * a, 2) for a in amp]}


def main(argv=None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    if len(args) not in (2, 3):
        print(__doc__)
        return 2
    dx, numerics = float(args[0]), json.loads(args[1])
    if len(args) == 3:
        print(json.dumps(measure(dx, numerics, Path(args[2]))))
    else:
        with tempfile.TemporaryDirectory() as tmp:
            print(json.dumps(measure(dx, numerics, Path(tmp))))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
