"""Wave tanks at dx = 0.02 m: the generated wave against linear theory (method.md 8).

Generation is compared with theory at the paddle: the first-harmonic heights at two
gauges (1 m and 2 m from the origin, each fitted over its own steady periods) give the
decay rate of the wave along the tank (artificial viscosity), and the height is
extrapolated back to the paddle face.  Measured at dx = 0.02 m, alpha = 0.01: the wave
loses about 4 % per metre.
"""
import numpy as np
import pytest
import xarray as xr

from sphtank import scenes
from sphtank import simulation
from sphtank.analysis.harmonics import harmonic
from sphtank.theory import linear_waves

T, H, D = 1.0, 0.046, 0.6
DURATION = 9.0  # s; the piston's tank runs 10 s, three steady periods at 2.95 m (the calibration's gauge)
# the flap and file-driven tanks are 5 m long, the damping zone of wave_tank.yaml (2.3 m, 1.5 L)
# from 2.7 m: their gauges at 1 m and 2 m see the same waves as in the 7 m tank for 30 % fewer particles
SHORT_TANK = {"tank": {"length": 5.0}, "damping": {"x_start": 2.7, "length": 2.3}}


def _run(tmp_path_factory, name, duration=DURATION, **over):
    from conftest import CASES

    base = {"run": {"duration": duration}, "output": {"snapshot_times": [duration]}}
    scene = scenes.load(CASES / "wave_tank.yaml", scenes.merge(base, over))
    out = tmp_path_factory.mktemp(name)
    simulation.from_scene(scene, out).run()
    return (scene, xr.open_dataset(out / "run.nc", engine="netcdf4"),
            xr.open_dataset(out / "fields.nc", engine="netcdf4"))


@pytest.fixture(scope="module")
def piston(tmp_path_factory):
    return _run(tmp_path_factory, "piston", duration=10.0)


@pytest.fixture(scope="module")
def flap(tmp_path_factory):
    return _run(tmp_path_factory, "flap", wavemaker={"type": "flap", "hinge_height": 0.0, "second_order": False}, **SHORT_TANK)


@pytest.fixture(scope="module")
def from_file(tmp_path_factory):
    """The Biesel piston motion (first order, with its ramp) written as a laboratory log, the
    paddle at the tank's end (x = 0: no left wall, the bed under the retracting paddle)."""
    from sphtank.solver.wavemakers import Piston

    motion = Piston.for_wave(H, T, D, 9.81, ramp_periods=2.0, second_order=False)
    t = np.arange(0.0, DURATION + 0.5, 0.01)
    path = tmp_path_factory.mktemp("log") / "paddle.txt"
    np.savetxt(path, np.c_[t, [motion.motion(s)[0] for s in t]], header="time_s displacement_m")
    return _run(tmp_path_factory, "file", wavemaker={"motion_file": str(path), "second_order": False, "x": 0.0},
                **SHORT_TANK)


def _fit(scene, run, gauge):
    x = float(run.gauge_x.sel(gauge=gauge))
    t0 = 2.0 * T + (x - scene.wavemaker.x) / linear_waves.group_speed(T, D) + 2.0 * T
    return harmonic(run.time.values, run.elevation.sel(gauge=gauge).values, T,
                    window=(t0, float(run.time[-1])))


def _height_at_paddle(scene, run):
    h1 = 2.0 * _fit(scene, run, "x1.0").amplitude[0]
    h2 = 2.0 * _fit(scene, run, "x2.0").amplitude[0]
    decay = np.log(h1 / h2) / 1.0  # per metre, gauges 1 m apart
    return h1 * np.exp(decay * (1.0 - scene.wavemaker.x)), decay


@pytest.mark.parametrize("tank", ["piston", "flap", "from_file"])
def test_generated_height_is_the_theorys_within_5pct(tank, request):
    scene, run, _ = request.getfixturevalue(tank)
    h0, decay = _height_at_paddle(scene, run)
    assert 0.0 < decay < 0.1  # the wave decays along the tank, by less than 10 % a metre
    assert abs(h0 / H - 1.0) < 0.05


def test_wavelength_from_gauge_phases_within_3pct_of_linear_theory(piston):
    scene, run, _ = piston
    dphi = (_fit(scene, run, "x2.0").phase[0] - _fit(scene, run, "x1.0").phase[0]) % (2.0 * np.pi)
    wavelength = 2.0 * np.pi * 1.0 / dphi  # gauges 1 m apart, less than one wavelength
    assert abs(wavelength / linear_waves.wavelength(T, D) - 1.0) < 0.03


@pytest.mark.parametrize("tank", ["piston", "flap", "from_file"])
def test_no_fluid_behind_the_paddle_and_mass_conserved(tank, request):
    scene, run, fields = request.getfixturevalue(tank)
    fluid = fields.kind.values == 0
    x = fields.x.values[-1][fluid]
    stroke = linear_waves.piston_stroke(H, T, D)
    assert x.min() > scene.wavemaker.x - 0.5 * stroke - 0.5 * scene.numerics.dx
    m = run.fluid_mass.values  # masses differ by depth: equal to round-off after re-sorts
    assert np.allclose(m, m[0], rtol=1e-13, atol=0.0)
    assert float(run.max_density_deviation.max()) < 0.02


def test_motion_file_errors_name_the_problem(tmp_path):
    from conftest import CASES

    bad = tmp_path / "bad.txt"
    bad.write_text("0 0\n0.1 0.001\n0.1 0.002\n0.3 0.003\n")
    with pytest.raises(scenes.SceneError, match="times must increase; row 3"):
        scenes.load(CASES / "wave_tank.yaml", {"wavemaker": {"motion_file": str(bad)}})
    bad.write_text("0 0\n0.1 nan\n0.2 0.002\n0.3 0.003\n")
    with pytest.raises(scenes.SceneError, match="row 2 holds NaN"):
        scenes.load(CASES / "wave_tank.yaml", {"wavemaker": {"motion_file": str(bad)}})
    with pytest.raises(scenes.SceneError, match="does not exist"):
        scenes.load(CASES / "wave_tank.yaml", {"wavemaker": {"motion_file": str(tmp_path / "none.txt")}})


def test_calibrated_empty_tank_meets_height_reflection_and_level(tmp_path, piston):
    """The empty tank of case 2 (d = 0.6 m, dx = 0.02, T = 1.0 s, H = 0.046 m), calibrated
    over 16 s: H at x = 2.95 m within 3 % of the target, the damping zone's reflection
    coefficient below 0.10 (Goda & Suzuki on the calibration's gauge pair a quarter
    wavelength apart), and the mean water level within 2 mm of the still level over the
    last four periods of the 16 s.  The first stroke is Biesel's rescaled by what the piston
    fixture (the same tank and paddle with Biesel's stroke, 10 s) reaches at 2.95 m over
    its three steady periods, as the calibration's second run would be: the 16 s run then
    usually lands within the 2 % at once (the rescaling loop itself is
    tests/unit/test_calibration.py).  (The quick profile's calibration of the same wave,
    results/quick/calibration/case2.json, converged in two runs: Biesel's stroke gives
    0.86 H at 2.95 m, the wave's decay; K_R 0.02.)  About 80 s (one run)."""
    from conftest import CASES
    from sphtank.simulation.calibration import calibrate

    scene0, run0, _ = piston
    first = linear_waves.piston_stroke(H, T, D) * H / (2.0 * _fit(scene0, run0, "x2.95").amplitude[0])
    scene = scenes.load(CASES / "wave_tank.yaml", {"run": {"duration": 16.0}, "output": {"every": 0.02},
                                                   "wavemaker": {"stroke": float(first)}})
    result = calibrate(scene, 2.95, tolerance=0.02, max_runs=4, out_dir=tmp_path)
    assert result["converged"] and abs(result["height_achieved_m"] / H - 1.0) < 0.03
    assert result["reflection_coefficient"] < 0.10
    run = xr.open_dataset(tmp_path / f"run{len(result['runs']) - 1}.nc", engine="netcdf4")
    late = run.elevation.where(run.time >= 12.0, drop=True)
    assert float(np.abs(late.mean(dim="time")).max()) < 0.002
