"""The absorbing piston in SPH (sphtank.absorption, method.md 8.13-8.16): a finite train
sent to the tank's end wall and back, at dx = 0.04 m to keep CI short.  The same check at
the profile's dx is `snakemake benchmark`'s results/<profile>/benchmark/absorption.csv.

Measured before the absorption fix (the plain (8.8), gauge at 5 dx, no filter) on this
scene at T = 1 s: the paddle velocity's variance above 3 wave frequencies 2.0 % of the
whole after the ramp and 6.9 % while it only absorbs, and the paddle re-reflecting about
half of the wave that came back (a 0.67 Hz wobble besides)."""
import numpy as np
import pytest
import xarray as xr

from sphtank import absorption, simulation
from sphtank.analysis.noise import high_share
from sphtank.analysis.paddle import paddle_reflection

DX = 0.04


@pytest.fixture(scope="module", params=[1.0, 2.0], ids=["T1", "T2"])
def train(request, tmp_path_factory):
    period = request.param
    scene, timing = absorption.train_scene(period, DX)
    out = tmp_path_factory.mktemp(f"train_T{period:g}")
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
