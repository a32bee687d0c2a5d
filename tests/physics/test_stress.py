"""Stability under stress at dx = 0.04 (sphtank.benchmarks.stress): every scene finishes with bounded
diagnostics or stops with the engine's clear error, and never writes a NaN."""
import pytest

from sphtank.benchmarks import stress
from conftest import CASES

# Measured here (dx = 0.04): every scene but the CFL 0.6 one finishes; the largest fluid
# density deviation is 1.0-2.6 % and the energy drift below 0.4 %; CFL 0.6 stops at
# t = 2.98 s on the density bound; the box one dx from the wall is refused before compute.
FINISH = ["still_water_100s", "steep_waves_over_submerged_box", "body_density_300", "body_density_950",
          "line_stiffness_1e3", "line_stiffness_1e7"]


@pytest.mark.parametrize("name", FINISH)
def test_stressed_scene_finishes_with_bounded_diagnostics(tmp_path, name):
    row = stress.run_scenario(name, tmp_path, CASES)
    assert row["outcome"] == "finished", row["message"]
    assert not row["nan_in_output"]
    assert row["simulated_s"] == pytest.approx(row["duration_s"])
    assert row["max_density_deviation"] < 0.05   # 5 x the 1 % that c0 = 10 sqrt(g d) aims at
    assert abs(row["energy_drift"]) < 0.02       # waves feed in at most a few per mil here


def test_large_cfl_stops_with_the_time_the_step_and_what_blew_up(tmp_path):
    row = stress.run_scenario("cfl_0.6", tmp_path, CASES)
    if row["outcome"] == "finished":  # allowed, if bounded
        assert row["max_density_deviation"] < 0.1 and not row["nan_in_output"]
    else:
        assert row["outcome"] == "stopped (InstabilityError)"
        assert "run unstable at t = " in row["message"] and "step" in row["message"]
        assert "density_bound" in row["message"] or "through a wall" in row["message"]
        assert not row["nan_in_output"] and row["simulated_s"] > 0  # results up to the stop are kept


def test_body_one_dx_from_a_wall_is_refused_before_compute(tmp_path):
    row = stress.run_scenario("body_one_dx_from_wall", tmp_path, CASES)
    assert row["outcome"] == "refused before compute"
    assert "bodies[0] (box)" in row["message"] and "2 dx from its walls" in row["message"]
