"""The absorbing paddle's check: a finite wave train sent to a reflecting wall and back.

The tank holds only the piston and water (no damping zone): the piston sends `periods`
periods of a regular wave (ramped up and down), the end wall reflects them, and the
paddle, now only absorbing, should send nothing out again.  Three gauges near the paddle
separate what comes in from what goes out (analysis.paddle).  The wall stands far enough
that the outgoing train has passed the gauges before its reflection's steady part
arrives, and the train is long enough for two whole periods of returning wave at every
gauge.  Used by tests/physics/test_paddle_absorption.py (coarse dx) and by `snakemake
benchmark`'s benchmark_absorption rule (the profile's dx), which writes
results/<profile>/benchmark/absorption.{csv,md}.
"""
from __future__ import annotations

import math
import tempfile
import time
from pathlib import Path

import pandas as pd
import xarray as xr

from sphtank import scenes
from sphtank import simulation
from sphtank.analysis.paddle import TrainTiming, paddle_reflection
from sphtank.theory import linear_waves

DEPTH, PADDLE_X, G = 0.6, 0.2, 9.81
# per period: (ramp periods, train periods); a longer wave gets a shorter ramp so that its tank stays short
TRAINS = {1.0: (2, 16), 2.0: (1, 5)}
# At dx = 0.04 m the returning wave (4-6 mm after 13 m of decay) is too small against the
# surface's particle noise to measure a reflection of a few per cent: measure at 0.02 m.
# The T = 2 s train stays short (a 9 m tank, 19 s): in an 18 m closed tank its run's kinetic
# energy grew tenfold over 30 s at dx = 0.02 with the absorption on or off alike, a defect
# of the long-wave runs for the numerics issue, not of the paddle.


def _train(period, periods=None):
    ramp, n = TRAINS.get(float(period), (2, 16))
    return ramp, (n if periods is None else int(periods))


def train_timing(period, dx, depth=DEPTH, periods=None):
    """Gauges, wall distance and train of the check for a wave period (s) at dx (m); periods:
    the train's length (default TRAINS: a returning window of 7-10 periods)."""
    ramp, periods = _train(period, periods)
    L = float(linear_waves.wavelength(period, depth))
    cg = float(linear_waves.group_speed(period, depth))
    # 1.5 depths out, the paddle's near field is under 2 % of its wave at T >= 0.8 s (E(x) of
    # method.md 8.13): nearer, the correction's evanescent elevation reads as a reflected wave
    s_near = 1.5 * depth
    s_far = s_near + 0.2 * L
    # the outgoing train's tail must have passed the far gauge when the re-reflected steady
    # part reaches it: 2 wall / cg >= (periods + ramp) T - ramp T, rounded up to whole dx
    wall = periods * period * cg / 2.0 + 0.1
    wall = math.ceil(wall / dx) * dx
    return TrainTiming(period=float(period), cg=cg, wall=wall, s_near=s_near, s_far=s_far,
                       t_ramp=ramp * period, t_stop=periods * period, t_gone=(periods + ramp) * period)


def train_scene(period, dx, wave_height=0.04, absorption=None, name=None, depth=DEPTH, second_order=True,
                periods=None, paddle="piston", hinge_height=0.0):
    """The scene of the check (scenes.Scene) and its timing.  absorption: the
    wavemaker.absorption section (default: enabled, with the schema's defaults); paddle:
    piston, or flap hinged hinge_height (m) above the bed (first order)."""
    timing = train_timing(period, dx, depth, periods)
    ramp, periods = _train(period, periods)
    s = (timing.s_near, 0.5 * (timing.s_near + timing.s_far), timing.s_far)
    duration = math.ceil(timing.returning[1] / 0.5) * 0.5 + 0.5
    doc = {
        "name": name or f"paddle_reflection_T{period:g}",
        "description": f"a {periods}-period train of T = {period:g} s sent to a wall {timing.wall:.2f} m away and back",
        "tank": {"length": PADDLE_X + timing.wall, "height": depth + 0.3},
        "water": {"depth": depth},
        "numerics": {"dx": dx},
        "wavemaker": {"type": paddle, "x": PADDLE_X, "wave_height": wave_height, "wave_period": period,
                      "second_order": second_order and paddle == "piston", "ramp_periods": ramp, "periods": periods,
                      "absorption": {"enabled": True} if absorption is None else dict(absorption),
                      **({"hinge_height": hinge_height} if paddle == "flap" else {})},
        "run": {"duration": duration},
        "output": {"every": 0.01, "snapshot_times": []},
        "gauges": [{"name": f"A{j + 1}", "x": PADDLE_X + v} for j, v in enumerate(s)],
    }
    return scenes.from_dict(doc), timing


def measure(period, dx, out_dir=None, wave_height=0.04, absorption=None, threads=None, second_order=True,
            periods=None):
    """Run the check; a row: the paddle's reflection coefficient and what it rests on."""
    scene, timing = train_scene(period, dx, wave_height=wave_height, absorption=absorption,
                                second_order=second_order, periods=periods)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(out_dir) if out_dir is not None else Path(tmp)
        if threads is not None:
            import numba

            numba.set_num_threads(min(int(threads), numba.config.NUMBA_NUM_THREADS))
        t0 = time.perf_counter()
        simulation.from_scene(scene, out).run()
        wall = time.perf_counter() - t0
        with xr.open_dataset(out / "run.nc", engine="netcdf4") as run:
            r = paddle_reflection(run.load(), timing, scene.water.depth, PADDLE_X)
    return {"period_s": period, "dx_m": dx, "wave_height_m": wave_height, "wall_distance_m": timing.wall,
            "k_paddle": r.k_paddle, "k_raw": r.k_raw, "a_out_m": r.a_out, "a_in_m": r.a_in,
            "a_first_m": r.a_first, "decay_per_m": r.decay, "returning_window_s": f"{r.returning_window[0]:.2f}-"
            f"{r.returning_window[1]:.2f}", "paddle_high_share": r.paddle_high_share, "wall_time_s": wall}


def report(rows, csv_path, md_path, source=""):
    """The check's table as CSV and Markdown, each row against the issue's bound of 5 %."""
    from sphtank.output.netcdf import write_text

    df = pd.DataFrame(rows)
    write_text(f"# {source}\n" + df.to_csv(index=False, float_format="%.4g"), csv_path)
    lines = [f"- T = {r.period_s:g} s, dx = {r.dx_m:g} m: the paddle re-reflects {100 * r.k_paddle:.1f} % of the "
             f"wave that comes back ({100 * r.k_raw:.1f} % at the gauges before the tank's decay of "
             f"{100 * r.decay_per_m:.1f} %/m is taken out), against the bound of 5 %; its velocity holds "
             f"{100 * r.paddle_high_share:.2f} % of its variance above 3 wave frequencies while it absorbs"
             for r in df.itertuples()]
    write_text("# The absorbing paddle's reflection\n\n_" + source + "_\n\n"
               "A finite train of H = 0.04 m sent to the tank's end wall and back (sphtank.benchmarks.absorption): "
               "three gauges 0.9 m and more from the paddle separate the wave the wall returns (a_in) from "
               "what the paddle sends out again (a_out), once the train itself has passed.\n\n"
               + "\n".join(lines) + "\n\n" + df.to_markdown(index=False, floatfmt=".4g") + "\n", md_path)
    return df
