"""The run-time-against-error benchmark's bookkeeping (sphtank.benchmarks.accuracy): the run plan,
the Pareto front and the observed convergence order."""
import math

import numpy as np
import pytest

from sphtank.benchmarks import accuracy
from sphtank.reproduction import accuracy_report
from sphtank.theory import linear_waves
from conftest import CASES


def test_plan_varies_one_choice_at_a_time_only_where_asked():
    runs = accuracy.plan([0.04, 0.02], vary_at=[0.04], short_dx=0.005)
    per_dx = {dx: [r for r in runs if r["dx"] == dx and not r["short"]] for dx in (0.04, 0.02)}
    n_metrics = len(accuracy.METRICS)
    assert len(per_dx[0.04]) == n_metrics * (1 + len(accuracy.VARIATIONS))
    assert len(per_dx[0.02]) == n_metrics and all(r["changed"] == "default" for r in per_dx[0.02])
    for r in per_dx[0.04]:
        differs = [k for k in accuracy.DEFAULT if r["choice"][k] != accuracy.DEFAULT[k]]
        assert len(differs) == (0 if r["changed"] == "default" else 1)
    short = [r for r in runs if r["short"]]
    assert len(short) == 1 and short[0]["metric"] == "hydrostatic" and short[0]["dx"] == 0.005
    assert len({r["name"] for r in runs}) == len(runs)  # names are unique (one JSON each)


def test_pareto_front_keeps_only_runs_nothing_beats_in_both():
    wall = [1.0, 2.0, 3.0, 4.0, 2.5, np.nan]
    error = [0.5, 0.2, 0.3, 0.1, 0.2, 0.0]
    # run 2 is beaten by run 1 (faster and better); run 4 ties run 1's error but is slower
    assert accuracy.pareto_front(wall, error) == [0, 1, 3]


def test_observed_order_of_a_power_law_is_its_exponent():
    rows = [{"metric": "waves", "changed": "default", "short": False, "dx_m": dx, "error": 3.0 * dx ** 1.7}
            for dx in (0.04, 0.02, 0.01)]
    rows.append({"metric": "waves", "changed": "integrator=symplectic", "short": False, "dx_m": 0.02,
                 "error": 1.0})
    (order,) = accuracy.convergence_orders(rows)
    assert order["metric"] == "waves" and order["observed_order"] == pytest.approx(1.7, abs=0.005)


def test_wave_scene_holds_both_gauges_and_steady_periods_before_the_damping_zone():
    from sphtank.simulation.calibration import steady_window

    run = accuracy.plan([0.04], [], metrics=("waves",))[0]
    scene = accuracy.scene_for(run, CASES)
    x2, x4 = accuracy.wave_gauges()
    L = linear_waves.wavelength(1.0, 0.6)
    assert x2 - 0.2 == pytest.approx(2 * L) and x4 - 0.2 == pytest.approx(4 * L)
    assert scene.damping.x_start > x4 and scene.damping.length >= 1.5 * L - 0.04
    t0, t1 = steady_window(scene, x4)
    assert t1 - t0 >= 5.0 - 1e-9  # at least five steady periods at 4 L


def test_hydrostatic_run_measures_the_probe_pressure_error(tmp_path):
    # dx = 0.04, 1 s: a real (coarse) run; its error is the larger probe deviation
    run = accuracy.plan([0.04], [], short_dx=None, metrics=("hydrostatic",))[0]
    run = {**run, "short": True}
    row = accuracy.measure(run, CASES, tmp_path)
    assert row["status"] == "finished" and row["steps"] > 0 and row["wall_s"] > 0
    assert row["error"] == max(abs(row["p_0.1_error"]), abs(row["p_0.3_error"]))
    assert row["error"] < 0.05  # hydrostatic within 5 % even at dx = 0.04 (measured 2 %)
    assert math.isfinite(row["wall_s"])


def test_source_line_names_the_runs_commit_and_cpu_and_a_later_report_commit():
    rows = [{"git_commit": "a" * 40, "git_dirty": 0, "cpu": "AMD EPYC"}] * 3
    same = accuracy_report.source_line(rows, "quick", {"git_commit": "a" * 40, "git_dirty": 0})
    assert same == "sphtank.benchmarks.accuracy, profile quick, 3 runs, commit aaaaaaaaaa, AMD EPYC"
    later = accuracy_report.source_line(rows + [{}], "quick", {"git_commit": "b" * 40, "git_dirty": 1})
    assert later == ("sphtank.benchmarks.accuracy, profile quick, 4 runs, commits aaaaaaaaaa, unknown, AMD EPYC, unknown; "
                     "tables and figure at commit bbbbbbbbbb (dirty)")
