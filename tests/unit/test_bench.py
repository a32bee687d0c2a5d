"""`sphtank bench`'s bookkeeping (sphtank.benchmarks.engine): which configurations it times and how
it reduces repeated timings to one row.  The timings themselves are never tested."""
import numba

from sphtank.benchmarks import engine as bench
from conftest import CASES


def _row(ms, pairs_per_s, compile_s):
    return {"case": "still_water", "particles": 43768, "dt_s": 1.2e-4, "wall_s": ms * 0.2,
            "ms_per_step": ms, "particle_steps_per_s": round(43768 / ms * 1e3),
            "directed_pairs_per_s_full_step": pairs_per_s // 2,
            "directed_pairs_per_s_rates_only": pairs_per_s, "ms_per_sort": 6.0,
            "projected_wall_s_for_20s": 20.0 / 1.2e-4 * ms / 1e3, "compile_s": compile_s}


def test_combined_row_is_the_median_of_the_repeats_with_their_range():
    # a slow phase of the host in the middle repeat: the median keeps the typical timing
    rows = [_row(3.0, 450_000_000, 2.5), _row(4.5, 300_000_000, 0.0), _row(3.2, 420_000_000, 0.0)]
    row = bench.combine_repeats(rows)
    assert row["repeats"] == 3
    assert row["ms_per_step"] == 3.2
    assert row["ms_per_step_min"] == 3.0 and row["ms_per_step_max"] == 4.5
    assert row["directed_pairs_per_s_rates_only"] == 420_000_000
    assert isinstance(row["directed_pairs_per_s_rates_only"], int)
    assert row["directed_pairs_per_s_rates_only_min"] == 300_000_000
    assert row["directed_pairs_per_s_rates_only_max"] == 450_000_000
    assert abs(row["projected_wall_s_for_20s"] - 20.0 / 1.2e-4 * 3.2e-3) < 1e-3
    # the description is every repeat's, and the compile time is the first build's
    assert row["particles"] == 43768 and row["dt_s"] == 1.2e-4
    assert row["compile_s"] == 2.5


def test_engine_configurations_are_the_engine_issue_item_9_tanks():
    configurations = bench.engine_configurations(CASES)
    described = [(scene.name, scene.numerics.dx, scene.numerics.h_over_dx, threads)
                 for scene, threads in configurations]
    two = min(2, numba.config.NUMBA_NUM_THREADS)
    expected = [("still_water", 0.01, 1.5, 1)]
    if numba.config.NUMBA_NUM_THREADS >= 2:
        expected.append(("still_water", 0.01, 1.5, 2))
    expected += [("dam_break", 0.01, 1.5, two), ("dam_break", 0.01, 1.3, two),
                 ("peng2013", 0.01, 1.5, two), ("fixed_box", 0.01, 2.5, two), ("peng2013", 0.01, 2.5, two)]
    assert described == expected
    # the last two on the workflow's default numerics
    for scene, _ in configurations[-2:]:
        assert scene.numerics.integrator == "symplectic_pec" and scene.numerics.density_diffusion == 0.1
    # the still-water tank of validation case 2: 0.6 m deep, 7 m long
    still = configurations[0][0]
    assert still.water.depth == 0.6
    assert abs(still.tank.length - 7.0) < 0.05


def test_the_pysph_row_is_pysph_dam_break_2d_at_its_own_settings():
    """PySPH's dam_break_2d: the 1 m x 2 m column in a 4 m tank, h = 1.3 dx at dx = 0.01 m,
    c0 = 10 sqrt(2 g H) with H = 2 m, CFL 0.3, 0.25 s."""
    from pathlib import Path

    from sphtank import scenes

    scene = scenes.load(Path(CASES) / "dam_break.yaml", bench.PYSPH_SETTINGS)
    assert scene.water.depth == 2.0 and scene.water.x_max == 1.0 and scene.tank.length == 4.0
    assert abs(scene.numerics.h - 0.013) < 1e-12
    assert abs(scene.c0 - 10.0 * (2.0 * 9.81 * 2.0) ** 0.5) < 1e-9
    assert scene.numerics.cfl == 0.3 and scene.run.duration == 0.25


def test_pysph_timing_is_skipped_where_pysph_is_not_installed():
    import importlib.util
    import sys

    if importlib.util.find_spec("pysph") is not None:
        import pytest

        pytest.skip("PySPH is installed here")
    assert bench.pysph_wall(2, sys.executable) is None


def test_the_step_profile_accounts_for_the_whole_step_and_counts_evaluations():
    """`sphtank bench --profile` (benchmarks.step_profile): the exclusive times of the pieces
    and `other` add up to the run's wall time, a nested call counts once, and the step
    counts one rate evaluation a step on the default numerics (the symplectic step in its
    one-evaluation form, method.md 7.6a) and two with both half steps evaluated (7.6-7.7); the
    t = 0 rates add one."""
    from sphtank import scenes
    from sphtank.benchmarks import step_profile as sp
    from sphtank.benchmarks.numerics_sets import NUMERICS_SETS

    timers = sp.Timers()
    inner = timers.wrap("inner", lambda: sum(range(20000)))
    outer = timers.wrap("outer", lambda: [inner() for _ in range(3)])
    outer()
    assert timers.calls == {"inner": 3, "outer": 1}
    assert 0.0 <= timers.total["outer"] < timers.total["inner"] + timers.total["outer"]

    for name, per_step in (("default", 1), ("default_two_evaluations", 2)):
        scene = scenes.load(CASES / "dam_break.yaml", {"numerics": {**NUMERICS_SETS[name], "dx": 0.04},
                                                       "run": {"duration": 0.02}, "output": {"snapshot_times": []}})
        row = sp.profile_run(scene, threads=1)
        assert row["evaluations"] == per_step * row["steps"] + 1
        assert abs(sum(row["share"].values()) - 1.0) < 1e-3
        assert row["share"]["rate evaluations"] > 0.3 and row["share"]["other"] > -1e-3
