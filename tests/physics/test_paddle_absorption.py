"""The absorbing piston and flap in SPH (sphtank.benchmarks.absorption, docs/method.md 8.13-8.18): an 8-period
train of T = 1 s sent to the end wall of a 3.6 m tank and back, at dx = 0.02 m (about 40 s;
at 0.04 m the returning wave is too small against the surface's particle noise to measure a
few per cent).  The longer trains at T = 1 s and 2 s are `snakemake benchmark`'s
results/<profile>/benchmark/absorption.csv.

Measured before the absorption fix (the plain (8.8), gauge at 5 dx, no filter) on this
scene: the paddle re-reflected 37 % of the wave that came back (32 % at the gauges), and its
velocity held 1.1 % of its variance above 3 wave frequencies after the ramp, 1.9 % while it
only absorbed; now 3.4 % and under 0.01 %.
"""
import numpy as np
import pytest
import xarray as xr

from sphtank.benchmarks import absorption
from sphtank import simulation
from sphtank.analysis.noise import high_share
from sphtank.analysis.paddle import paddle_reflection

DX = 0.02


@pytest.fixture(scope="module", params=["piston", "flap", "file"], ids=["piston_T1", "flap_T1", "file_T1"])
def train(request, tmp_path_factory):
    # the flap hinged at the bed, absorbing at the still water level (method.md 8.18): measured
    # 4.9 % (the piston 3.4 %), the one of the two nearest its bound. file: a piston driven by
    # a motion file that holds the first-order train (8.19)
    period, paddle = 1.0, request.param
    if paddle == "file":
        from sphtank import scenes
        from sphtank.solver.wavemakers import make

        scene, timing = absorption.train_scene(period, DX, periods=8, paddle="piston", second_order=False)
        theory = make(scene.wavemaker, scene.water.depth, scene.fluid.gravity, scene.numerics.h).piston
        t = np.arange(0.0, scene.run.duration + 0.5, 0.005)
        log = tmp_path_factory.mktemp("log") / "paddle.txt"
        np.savetxt(log, np.c_[t, [theory.motion(s)[0] for s in t]], header="time_s displacement_m")
        scene = scenes.replace(scene, wavemaker={"motion_file": str(log)})
    else:
        scene, timing = absorption.train_scene(period, DX, periods=8, paddle=paddle)
    out = tmp_path_factory.mktemp(f"train_{paddle}_T{period:g}")
    simulation.from_scene(scene, out).run()
    return scene, timing, xr.open_dataset(out / "run.nc", engine="netcdf4").load()


def test_paddle_reflects_under_5pct_of_the_wave_that_comes_back(train):
    scene, timing, run = train
    r = paddle_reflection(run, timing, scene.water.depth, scene.wavemaker.x)
    # the wall's reflection is there to absorb (half the train or more, after the tank's decay)
    assert r.a_in > 0.4 * r.a_first
    assert r.k_paddle < 0.05


def test_paddle_velocity_above_3_wave_frequencies_holds_under_1pct(train):
    scene, timing, run = train
    t, u = run.time.values, run.paddle_velocity.values
    T = timing.period
    after_ramp = (timing.t_ramp, float(t[-1]))
    assert high_share(t, u, T, after_ramp) < 0.01
    # while the paddle only absorbs (its own train gone), the returning wave
    assert high_share(t, u, T, timing.returning) < 0.01
