"""The calibration loop (sphtank.simulation.calibration.calibrate) with the tank replaced by a wave
whose height is a known function of the stroke: the rescaling rule, the stop on the
tolerance, the report of a calibration that does not converge, and calibration.json.
The physics of a real calibration is tests/physics/test_wave_tank.py."""
import json

import numpy as np
import pytest
import xarray as xr

from sphtank.simulation import calibration
from sphtank import scenes
from sphtank.theory import linear_waves

T, H, D = 1.0, 0.046, 0.6


class _Tank:
    """Stands in for Model, Simulation and TimeSeriesWriter: a progressive linear wave of
    height response(stroke) at the writer's gauges, sampled every 0.02 s."""

    def __init__(self, response):
        self.response, self.strokes = response, []

    def model(self, scene):
        self.scene = scene
        self.strokes.append(scene.wavemaker.stroke)
        return type("M", (), {"steps": 100})()

    def simulation(self, model, stop_time):
        return type("S", (), {"outputs": {}, "wall_time": 0.0, "run": lambda s: None})()

    def writer(self, model, path, schedule, gauges, probes):
        tank = self

        class W:
            def dataset(self):
                sc = tank.scene
                t = np.arange(0.0, sc.run.duration + 1e-9, 0.02)
                k = 2 * np.pi / linear_waves.wavelength(T, D)
                height = tank.response(sc.wavemaker.stroke)
                eta = np.stack([0.5 * height * np.cos(k * g.x - 2 * np.pi * t / T) for g in gauges], axis=1)
                return xr.Dataset({"elevation": (("time", "gauge"), eta)},
                                  coords={"time": t, "gauge": [g.name for g in gauges]})
        return W()


@pytest.fixture
def tank(monkeypatch):
    def install(response):
        fake = _Tank(response)
        monkeypatch.setattr(calibration, "Model", fake.model)
        monkeypatch.setattr(calibration, "Simulation", fake.simulation)
        monkeypatch.setattr(calibration, "TimeSeriesWriter", fake.writer)
        return fake
    return install


def _scene(load_case, **wavemaker):
    over = {"run": {"duration": 14.0}}
    if wavemaker:
        over["wavemaker"] = wavemaker
    return load_case("wave_tank", **over)


def test_each_run_rescales_the_stroke_by_target_over_height_until_within_tolerance(load_case, tank, tmp_path):
    # a tank that loses 14 % of the height and saturates: H = 0.86 H_Biesel(S) (1 - 5 S)
    biesel = linear_waves.piston_stroke(H, T, D)
    fake = tank(lambda s: 0.86 * H * (s / biesel) * (1.0 - 5.0 * s))
    result = calibration.calibrate(_scene(load_case), 2.95, tolerance=0.02, max_runs=4, out_dir=tmp_path)
    runs = result["runs"]
    assert fake.strokes[0] == pytest.approx(biesel, rel=1e-12)  # no stroke given: Biesel's
    for a, b in zip(runs, runs[1:]):
        assert b["stroke_m"] == pytest.approx(a["stroke_m"] * H / a["height_m"], rel=1e-12)
    # the measured heights are the wave's to the fit's accuracy (a whole number of periods)
    for r in runs:
        assert r["height_m"] == pytest.approx(0.86 * H * (r["stroke_m"] / biesel) * (1 - 5 * r["stroke_m"]), rel=1e-9)
        assert r["reflection_coefficient"] < 1e-6  # a progressive wave reflects nothing
    assert all(abs(r["height_m"] / H - 1) > 0.02 for r in runs[:-1])  # it stops at the first within 2 %
    assert result["converged"] and abs(result["height_achieved_m"] / H - 1) <= 0.02
    assert 2 <= len(runs) <= 4 and result["stroke_m"] == runs[-1]["stroke_m"]
    saved = json.loads((tmp_path / "calibration.json").read_text())
    assert saved["stroke_m"] == result["stroke_m"] and saved["converged"]


def test_a_given_stroke_within_tolerance_takes_one_run(load_case, tank, tmp_path):
    fake = tank(lambda s: H * s / 0.03)
    result = calibration.calibrate(_scene(load_case, stroke=0.0302), 2.95, out_dir=tmp_path)
    assert fake.strokes == [0.0302] and len(result["runs"]) == 1 and result["converged"]


def test_a_calibration_that_runs_out_of_runs_says_it_did_not_converge(load_case, tank, tmp_path):
    # a response that halves at every run's stroke change cannot be met in two runs
    tank(lambda s: 0.5 * H * (s / 0.02) ** 0.1)
    result = calibration.calibrate(_scene(load_case, stroke=0.02), 2.95, max_runs=2, out_dir=tmp_path)
    assert len(result["runs"]) == 2 and not result["converged"]
    assert not json.loads((tmp_path / "calibration.json").read_text())["converged"]


def test_a_run_too_short_for_five_steady_periods_is_refused(load_case):
    with pytest.raises(scenes.SceneError, match="run.duration = 8.0: too short to calibrate"):
        calibration.calibrate(load_case("wave_tank", run={"duration": 8.0}), 2.95)


@pytest.mark.parametrize("x_target", [0.1, 6.7])
def test_a_target_outside_the_water_is_refused_before_any_run(load_case, x_target):
    # wave_tank: paddle at 0.2 m, end wall at 7.0 m; T = 1 s in 0.6 m: L/4 = 0.385 m
    with pytest.raises(scenes.SceneError, match=rf"x_target .* = {x_target} m: .* must be > 0.2 and < 6.615"):
        calibration.calibrate(load_case("wave_tank"), x_target)


def test_cli_calibrate_refuses_bad_input_in_one_line_with_status_2(capsys, tmp_path):
    from conftest import CASES
    from sphtank import cli

    assert cli.main(["calibrate", str(CASES / "wave_tank.yaml"), "--at", "2.95", "--set", "run.duration=8",
                     "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("sphtank: run.duration = 8: too short to calibrate") and "\n" not in err


@pytest.mark.parametrize("dx", [0.01, 0.02, 0.04])
@pytest.mark.parametrize("period", [0.8, 1.0, 2.0])
def test_the_calibration_tank_holds_whole_spacings_of_water(dx, period):
    # the study's waves at each profile's dx: x_target + 2.5 L rounded to the cm is 13.85 m
    # for T = 2.0 s, 682.5 spacings at dx = 0.02; the tank is lengthened to 13.86 m
    import yaml
    from conftest import CASES

    base = yaml.safe_load((CASES / "wave_tank.yaml").read_text())
    scene = calibration.calibration_scene(base, period, 0.08, 2.95, numerics={"dx": dx})
    cells = (scene.tank.length - scene.wavemaker.x) / dx
    assert abs(cells - round(cells)) < 1e-6
    L = linear_waves.wavelength(period, D)
    assert scene.tank.length >= 2.95 + 2.5 * L - 0.005  # room for a wavelength and the 1.5 L zone
    assert scene.damping.x_start + scene.damping.length == pytest.approx(scene.tank.length, abs=0.5 * dx)


def test_a_calibration_that_did_not_converge_returns_the_rescaled_stroke(load_case, tank, tmp_path):
    # the last run's stroke missed; the stroke the calibration reports is the linear estimate
    # that meets the target, S_last H / H_last
    tank(lambda s: 0.5 * H * (s / 0.02) ** 0.1)
    result = calibration.calibrate(_scene(load_case, stroke=0.02), 2.95, max_runs=2, out_dir=tmp_path)
    last = result["runs"][-1]
    assert result["stroke_m"] == pytest.approx(last["stroke_m"] * H / last["height_m"], rel=1e-12)


def test_a_flap_calibrates_from_biesels_flap_stroke_and_says_so(load_case, tank, tmp_path):
    wm = {"type": "flap", "hinge_height": 0.1, "second_order": False}
    fake = tank(lambda s: H)
    result = calibration.calibrate(_scene(load_case, **wm), 2.95, out_dir=tmp_path)
    flap = linear_waves.flap_stroke(H, T, D, 0.1)
    assert fake.strokes[0] == pytest.approx(flap, rel=1e-12) and result["biesel_stroke_m"] == pytest.approx(flap)
    assert result["paddle"] == "flap" and "Biesel flap, hinge 0.1 m" in result["transfer_function"]
    # a stroke logged 1.5 m above the hinge: the same angle, so S (d - b) / z
    tank(lambda s: H)
    at_z = calibration.calibrate(_scene(load_case, **wm, stroke_height=1.5, stroke=0.05), 2.95, out_dir=tmp_path)
    assert at_z["biesel_stroke_m"] == pytest.approx(flap * 1.5 / (D - 0.1), rel=1e-12)
    assert at_z["stroke_height_m"] == 1.5


def test_a_calibration_leaves_the_bodies_out_and_names_them(load_case, tank, tmp_path):
    fake = tank(lambda s: H)
    scene = load_case("peng2013", run={"duration": 14.0})
    result = calibration.calibrate(scene, 1.5, out_dir=tmp_path)
    assert result["bodies_left_out"] == ["box"] and fake.scene.bodies == () and fake.scene.moorings == ()
    assert result["transfer_function"] == "Biesel piston (method.md 8.2)"
