"""The dam break's surge-front comparison (analysis.dam_break) and the fluid-extent kernel."""
import numpy as np
import pytest
import xarray as xr

from sphtank.analysis import dam_break
from sphtank.solver.kernels.checks import fluid_extent


def test_fluid_extent_skips_walls_and_bodies():
    x = np.array([-0.1, 0.2, 0.5, 3.9, 4.1])
    y = np.array([0.0, 0.3, 1.2, 0.1, 2.5])
    kind = np.array([1, 0, 0, 0, 2], dtype=np.int8)  # wall, fluid x3, body
    assert fluid_extent(x, y, kind) == (0.2, 3.9, 1.2)
    assert all(np.isnan(fluid_extent(x, y, np.ones(5, dtype=np.int8))))


def _run(t, front):
    return xr.Dataset({"fluid_x_max": ("time", front)}, coords={"time": t})


def test_front_errors_read_the_run_between_outputs_and_leave_out_the_end_wall(load_case):
    scene = load_case("dam_break")  # 4 m tank, h = 0.03 m: the wall's reach starts at 3.94 m
    t = np.linspace(0.0, 1.0, 101)
    run = _run(t, 1.0 + 4.0 * t)  # a front at 4 m/s from x = 1 m
    t_ref = np.array([0.1234, 0.5, 0.74, 1.2])
    x_ref = np.array([1.5, 3.0, 3.95, 5.0])
    table = dam_break.front_errors(run, scene, t_ref, x_ref)
    assert np.allclose(table.sph_m[:3], 1.0 + 4.0 * t_ref[:3], rtol=1e-12)
    assert np.isnan(table.sph_m[3])  # beyond the run
    assert table.compared.tolist() == [True, True, False, False]
    assert np.isclose(table.error_pct[0], 100.0 * ((1.0 + 4.0 * 0.1234) / 1.5 - 1.0))
    stats = dam_break.summary(table)
    errors = np.abs([100 * (1.4936 / 1.5 - 1), 100 * (3.0 / 3.0 - 1)])
    assert stats["points"] == 2 and np.isclose(stats["mean_abs_error_pct"], errors.mean())
    assert np.isclose(stats["max_abs_error_pct"], errors.max()) and stats["max_at_s"] == 0.1234


def test_front_errors_refuse_a_run_without_the_front(load_case):
    with pytest.raises(ValueError, match="fluid_x_max"):
        dam_break.front_errors(xr.Dataset(coords={"time": [0.0, 1.0]}), load_case("dam_break"),
                               np.array([0.5]), np.array([2.0]))


def test_reference_file_reads_times_fronts_and_source():
    from conftest import REFERENCE

    t, x, source = dam_break.read_front_reference(REFERENCE / "dambreak_front_koshizuka_oka_1996.txt")
    assert len(t) == len(x) == 15 and np.all(np.diff(t) > 0) and np.all(np.diff(x) > 0)
    assert "Koshizuka" in source and "421-434" in source and source.isascii()


@pytest.mark.parametrize("status", ["completed", "failed: run unstable at t = 0.717613 s"])
def test_table_states_its_numbers_and_a_stopped_run(tmp_path, load_case, status):
    from conftest import REFERENCE
    from sphtank.reproduction.tables import dam_break_front

    t = np.linspace(0.0, 0.75, 76)
    run = _run(t, 1.0 + 4.0 * t)
    run.attrs.update({"case": "dam_break", "dx_m": 0.02, "git_commit": "0" * 40, "git_dirty": 0,
                      "status": status, "simulated_time_s": 0.75})
    table, stats = dam_break_front(run, load_case("dam_break"), REFERENCE / "dambreak_front_koshizuka_oka_1996.txt",
                                   tmp_path / "t.csv", tmp_path / "t.md")
    md, csv = (tmp_path / "t.md").read_text(), (tmp_path / "t.csv").read_text()
    # 14 points inside the 4 m tank; the last (0.751 s, 4.132 m) lies beyond the run and the wall
    assert stats["points"] == int(table.compared.sum()) == 14
    assert f"{stats['mean_abs_error_pct']:.2f} %" in md and f"{stats['max_abs_error_pct']:.2f} %" in csv
    assert "Koshizuka" in md and "case dam_break, dx = 0.02 m" in md
    assert ("RUN STOPPED at t = 0.750 s" in md) == (status != "completed")
