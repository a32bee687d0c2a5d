"""The accuracy-per-numerics-set benchmark (sphtank.benchmarks.numerics_sets): its plan, the
scenes its sets make, the measures on signals whose answer is known, and the report."""
import json
import math

import numpy as np
import pytest
import xarray as xr

from sphtank.benchmarks import numerics_sets as ns
from sphtank.theory import linear_waves


def test_plan_runs_every_set_and_test_at_each_dx_and_refuses_unknown_names():
    runs = ns.plan([0.02, 0.01], ["paper", "combined"], ("case1", "waves_H04"))
    assert [r["name"] for r in runs] == ["paper_case1_dx0.02", "paper_waves_H04_dx0.02", "combined_case1_dx0.02",
                                         "combined_waves_H04_dx0.02", "paper_case1_dx0.01", "paper_waves_H04_dx0.01",
                                         "combined_case1_dx0.01", "combined_waves_H04_dx0.01"]
    assert len(ns.plan([0.02])) == len(ns.NUMERICS_SETS) * len(ns.METRICS)
    with pytest.raises(ValueError, match="numerics set 'best'"):
        ns.plan([0.02], ["best"])
    with pytest.raises(ValueError, match="metric 'waves'"):
        ns.plan([0.02], ["paper"], ("waves",))


@pytest.mark.parametrize("name", list(ns.NUMERICS_SETS))
def test_each_set_reaches_every_scene(name):
    for metric in ns.METRICS:
        scene = ns.scene_for({"set": name, "metric": metric, "dx": 0.02}, "config/cases")
        num = scene.numerics
        want = ns.NUMERICS_SETS[name]
        assert num.density_diffusion == want["density_diffusion"]
        assert num.boundary_correction.form == want["boundary_correction"]["form"]
        assert num.body_particles == want["body_particles"] and num.shifting.enabled == want["shifting"]["enabled"]
        if "density_diffusion_form" in want:
            assert num.density_diffusion_form == want["density_diffusion_form"]


def test_the_wave_gauges_span_six_wavelengths_all_steady_in_the_window():
    assert 6.0 <= ns.wavelengths_covered() < 6.2
    scene = ns.scene_for({"set": "paper", "metric": "waves_H08", "dx": 0.02}, "config/cases")
    wm = scene.wavemaker
    settled = linear_waves.front_settled_time(ns.WAVE_GAUGES[-1] - wm.x, 1.0, 0.6, wm.ramp_periods * 1.0)
    assert settled + 1.0 <= ns.WAVE_WINDOW[0] and ns.WAVE_GAUGES[-1] < scene.damping.x_start
    assert scene.wavemaker.wave_height == 0.08 and scene.run.duration == ns.WAVE_WINDOW[1]


def test_wave_decay_recovers_the_decay_of_a_damped_wave_beside_its_reflection():
    k = 2 * math.pi / linear_waves.wavelength(1.0, 0.6)
    t = np.arange(0.0, ns.WAVE_WINDOW[1], 0.02)
    x = np.array(ns.WAVE_GAUGES)
    delta = 0.012  # 1/m: 1.2 %/m
    eta = (0.02 * np.exp(-delta * x)[:, None] * np.cos(k * x[:, None] - 2 * math.pi * t[None])
           + 0.001 * np.exp(delta * x)[:, None] * np.cos(k * x[:, None] + 2 * math.pi * t[None] + 0.3))
    ds = xr.Dataset({"elevation": (("gauge", "time"), eta)},
                    coords={"gauge": [f"g{v:.2f}" for v in x], "time": t})
    decay, kr = ns.wave_decay(ds)
    assert decay == pytest.approx(1.2, abs=1e-3)
    assert kr == pytest.approx(0.05 * math.exp(2 * delta * x[0]), rel=1e-3)


def test_floating_measure_is_the_mean_heave_in_spacings():
    t = np.arange(0.0, 4.0, 0.01)
    heave = np.where(t < 2.5, 0.01 * np.sin(9 * t), 0.003 + 0.001 * np.sin(2 * math.pi * 2 * t))
    ds = xr.Dataset({"heave": (("body", "time"), heave[None])}, coords={"time": t})
    scene = ns.scene_for({"set": "paper", "metric": "floating", "dx": 0.02}, "config/cases")
    err, extra = ns._measure_floating(ds, scene)
    assert err == pytest.approx(0.15, abs=2e-3) and extra["heave_std_m"] == pytest.approx(0.001 / math.sqrt(2), rel=0.02)
    assert scene.bodies[0].mass == pytest.approx(0.5 * 1000.0 * 0.4 * 0.2)


def test_case2_measure_counts_harmonic_share_and_slack():
    t = np.arange(0.0, 20.0, 0.01)
    clean = 40.0 + 20.0 * np.cos(2 * math.pi * t)
    rng = np.random.default_rng(0)
    noisy = np.maximum(40.0 + 20.0 * np.cos(2 * math.pi * t) + rng.normal(0, 30.0, t.size), 0.0)
    ds = xr.Dataset({"line_tension": (("line", "time"), np.vstack([clean, noisy])),
                     "line_pretension": ("line", [40.0, 40.0])},
                    coords={"line": ["seaward", "leeward"], "time": t})
    scene = type("S", (), {"wavemaker": type("W", (), {"wave_period": 1.0})()})()
    err, extra = ns._measure_case2(ds, scene)
    assert extra["tension_harmonic_share"]["seaward"] == pytest.approx(1.0, abs=1e-9)
    assert extra["tension_harmonic_share"]["leeward"] < 0.5
    assert err == pytest.approx(1.0 - extra["tension_harmonic_share"]["leeward"])
    assert extra["slack_fraction"]["seaward"] == 0.0 and extra["slack_fraction_max"] > 0.05


def test_report_writes_the_table_the_markdown_and_the_figure(tmp_path):
    from sphtank.reproduction import numerics_report

    rows = []
    for s, wall, err in (("paper", 10.0, 0.05), ("combined", 14.0, 0.01), ("antuono", 20.0, 0.03)):
        rows.append({"name": f"{s}_waves_H04_dx0.02", "set": s, "metric": "waves_H04", "dx_m": 0.02, "wall_s": wall,
                     "error": err, "decay_pct_per_m": 100 * err, "K_R_tank": 0.01, "status": "finished",
                     "git_commit": "abc", "git_dirty": 0, "cpu": "test", "noise_ratios": {"P2": 0.1}})
    source = numerics_report.source_line(rows, "quick", {"git_commit": "abc", "git_dirty": 0})
    df = numerics_report.report(rows, tmp_path / "n.csv", tmp_path / "n.md", tmp_path / "f.png", source)
    text = (tmp_path / "n.md").read_text()
    assert "| combined | 0.02 | 14.0 | 1 | 0.01 | finished | yes |" in text
    assert "| antuono | 0.02 | 20.0 |" in text and "| antuono | 0.02 | 20.0 | 3 | 0.01 | finished |  |" in text
    assert (tmp_path / "f.png").stat().st_size > 10000 and len(df) == 3
    assert json.loads(df.noise_ratios[0]) == {"P2": 0.1}


def test_the_decay_tests_gauges_stand_before_the_damping_zone_and_see_steady_waves():
    """sphtank.benchmarks.wave_decay: the 23 gauges lie between the paddle's evanescent field
    (its first mode, exp(-pi x / d), down to 2 % at the first gauge) and the damping zone,
    and the ramped front has settled at the last gauge (within 0.5 % of the steady height,
    linear theory, method.md 8.20) a period before the window opens.  (The window of
    12-17 s this replaces took the front's rise at the far gauges for decay: 1.32 %/m at
    dx = 0.02 on the default numerics, 0.91 over 18-23 s of the same run.)"""
    from sphtank.benchmarks import wave_decay as wd

    sc = wd.scene(0.02, {"alpha": 0.001, "density_diffusion": 0.1})
    assert sc.numerics.alpha == 0.001 and sc.numerics.density_diffusion == 0.1
    xs = [g.x for g in sc.gauges]
    assert math.exp(-math.pi * (min(xs) - sc.wavemaker.x) / sc.water.depth) < 0.02 and max(xs) < sc.damping.x_start
    settled = linear_waves.front_settled_time(max(xs) - sc.wavemaker.x, wd.PERIOD, wd.DEPTH,
                                              sc.wavemaker.ramp_periods * wd.PERIOD)
    assert settled + wd.PERIOD <= wd.WINDOW[0] and sc.run.duration == wd.WINDOW[1]
    assert wd.main([]) == 2  # the usage, not a run


def test_the_benchmarks_default_set_is_the_workflows():
    """The set the benchmark measures as `default` is the one every profile runs
    (config/config.yaml numerics_sets.default, over the paper's)."""
    import yaml
    from pathlib import Path

    from sphtank.scenes import merge

    config = yaml.safe_load((Path(__file__).resolve().parents[2] / "config" / "config.yaml").read_text())
    assert ns.NUMERICS_SETS["default"] == merge(ns.PAPER, config["numerics_sets"]["default"])


def test_the_config_schema_names_every_set():
    import yaml
    from pathlib import Path

    schema = yaml.safe_load((Path(__file__).resolve().parents[2] / "workflow" / "schemas" / "config.schema.yaml").read_text())
    entry = schema["properties"]["benchmark_numerics"]["additionalProperties"]["items"]["properties"]["sets"]
    assert entry["items"]["enum"] == list(ns.NUMERICS_SETS)
