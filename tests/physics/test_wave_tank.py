"""Piston wave tank at dx = 0.02 m: the generated wave against linear theory (method.md 8)."""
import numpy as np
import pytest
import xarray as xr

from sphtank import simulation
from sphtank.analysis.harmonics import harmonic
from sphtank.theory import linear_waves

T, H, D = 1.0, 0.046, 0.6


@pytest.fixture(scope="module")
def wave_tank(tmp_path_factory):
    from sphtank import config
    from conftest import CASES

    scene = config.load(CASES / "wave_tank.yaml", {"run": {"duration": 6.0},
                                                   "output": {"snapshot_times": [6.0]}})
    out = tmp_path_factory.mktemp("wave_tank")
    simulation.from_scene(scene, out).run()
    return (scene, xr.open_dataset(out / "run.nc", engine="netcdf4"),
            xr.open_dataset(out / "fields.nc", engine="netcdf4"))


def _fit(run, gauge, window=(3.0, 6.0)):
    return harmonic(run.time.values, run.elevation.sel(gauge=gauge).values, T, window=window,
                    n_harmonics=2)


def test_wave_height_near_paddle_is_biesels_within_10pct(wave_tank):
    # x = 1.0 m is half a wavelength from the paddle; measured H1 = 0.0434 m (-6 %):
    # the artificial viscosity (alpha = 0.01) at 2.3 particles per wave height
    _, run, _ = wave_tank
    h1 = 2.0 * _fit(run, "x1.0").amplitude[0]
    assert abs(h1 / H - 1.0) < 0.10


def test_wavelength_from_gauge_phases_within_3pct_of_linear_theory(wave_tank):
    _, run, _ = wave_tank
    dphi = (_fit(run, "x2.0").phase[0] - _fit(run, "x1.0").phase[0]) % (2.0 * np.pi)
    wavelength = 2.0 * np.pi * 1.0 / dphi  # gauges 1.0 m apart, less than one wavelength
    assert abs(wavelength / linear_waves.wavelength(T, D) - 1.0) < 0.03


def test_no_fluid_behind_the_paddle_and_mass_conserved(wave_tank):
    scene, run, fields = wave_tank
    fluid = fields.kind.values == 0
    x = fields.x.values[-1][fluid]
    stroke = linear_waves.piston_stroke(H, T, D)
    assert x.min() > scene.wavemaker.x - 0.5 * stroke - 0.5 * scene.numerics.dx
    assert np.all(run.fluid_mass.values == run.fluid_mass.values[0])
    assert float(run.max_density_deviation.max()) < 0.02
