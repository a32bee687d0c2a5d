"""The run-to-run spread (sphtank.reproduction.spread) on constructed analyses, and how a
conclusion's margin is set against it (conclusions.Check.settled, conclusions.md)."""
import runpy
import types
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from sphtank.reproduction import spread as sp
from sphtank.reproduction import conclusions as cs
from sphtank.reproduction import table_study as ts
from sphtank.reproduction.table_study import NOT_REPRODUCED, REPRODUCED

from test_study_tables import density_study, immersion_study, length_study

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(autouse=True)
def _no_git(monkeypatch):
    monkeypatch.setattr(ts, "git_commit", lambda: ("feedc0ffee", False))
    monkeypatch.setattr(sp, "git_commit", lambda: ("feedc0ffee", False))


def analysis(hr=0.05, ht1=0.01, sway=(0.03, -0.02), roll=(0.08, -0.05), tension_mean=(250.0, 260.0),
             cfl=0.2, fixed=False):
    """One case's analysis.nc as the study writes it (heights m, motions m and rad, N/m)."""
    nan = float("nan")
    v = {"incident_height": 0.075, "reflected_height": hr, "transmitted_height_1": ht1,
         "sway_max": nan if fixed else sway[0], "sway_min": nan if fixed else sway[1],
         "roll_max": nan if fixed else roll[0], "roll_min": nan if fixed else roll[1]}
    ds = xr.Dataset({k: ((), val) for k, val in v.items()}, coords={"line": list(sp.LINES)})
    tm = np.full(2, nan) if fixed else np.asarray(tension_mean, float)
    for var, scale in (("tension_mean", 1.0), ("tension_amplitude_1", 0.3), ("tension_peak_mean", 2.0),
                       ("tension_max", 3.0)):
        ds[var] = ("line", tm * scale)
    ds.attrs.update(dx_m=0.02, git_commit="abc1234def0", git_dirty=0, scene_hash="0123456789abcdef",
                    scene_yaml=f"numerics:\n  cfl: {cfl}\n", wall_time_s=90.0, steps=1000, numba_threads=2,
                    cpu="test CPU")
    return ds


def test_relative_spread_is_the_largest_gap_between_two_runs_over_the_larger_value():
    assert sp.relative_spread([10.0, 9.5, 10.2]) == pytest.approx(0.7 / 10.2)
    assert sp.relative_spread([-2.0, -2.5]) == pytest.approx(0.5 / 2.5)
    assert sp.relative_spread([3.0, 3.0]) == 0.0
    assert np.isnan(sp.relative_spread([3.0])) and np.isnan(sp.relative_spread([1.0, np.nan]))


def test_spread_frame_holds_each_run_and_skips_what_a_fixed_body_lacks():
    runs = {"floating": {sp.OWN_RUN: analysis(hr=0.0590), "cfl0.199": analysis(hr=0.0597, cfl=0.199),
                         "cfl0.201": analysis(hr=0.0589, sway=(0.031, -0.02), cfl=0.201)},
            "fixed": {sp.OWN_RUN: analysis(ht1=0.010, fixed=True), "cfl0.199": analysis(ht1=0.008, fixed=True)}}
    df = sp.spread_frame(runs)
    row = df[(df.case == "floating") & (df.quantity == "Hr_cm")].iloc[0]
    assert [row[sp.OWN_RUN], row["cfl0.199"], row["cfl0.201"]] == pytest.approx([5.90, 5.97, 5.89])
    assert row.spread_pct == pytest.approx(100 * 0.08 / 5.97)
    sway = df[(df.case == "floating") & (df.quantity == "sway_range_m")].iloc[0]
    assert sway.spread_pct == pytest.approx(100 * 0.001 / 0.051)
    fixed = df[df.case == "fixed"]
    assert set(fixed.quantity) == {"Hi_cm", "Hr_cm", "Ht1_cm"}  # no motions, no lines
    assert np.isnan(fixed["cfl0.201"]).all()  # a run the case does not have
    assert fixed[fixed.quantity == "Ht1_cm"].spread_pct.iloc[0] == pytest.approx(20.0)
    assert sp.largest_range(df, "Ht1_cm", ["floating", "fixed"]) == (pytest.approx(0.2), "fixed")  # cm
    assert sp.largest_range(df, "Hr_cm", ["floating"]) == (pytest.approx(0.08), "floating")
    assert np.isnan(sp.largest_range(df, "Ht1_cm", ["elsewhere"])[0])
    with pytest.raises(ValueError, match="at least two"):
        sp.spread_frame({"alone": {sp.OWN_RUN: analysis()}})


def test_a_verdict_is_settled_only_by_margins_beyond_the_spread():
    # reproduced: every part must stand beyond its spread
    c = cs.floating_immersion_check([-0.02, 0.0, 0.02, 0.05, 0.10, 0.15], [5, 5, 4, 5, 7, 6], [3, 4, 4, 3, 0.3, 2])
    hr, ht = "argmax Hr at d1 = 0.1 m", "argmin Ht1 at d1 = 0.1 m"
    assert c.quantities == {hr: "Hr_cm", ht: "Ht1_cm"}
    assert c.scales == {hr: 7, ht: 2}  # the larger of each pair compared: Hr 7 against 6, Ht1 0.3 against 2
    assert c.settled({hr: 0.10, ht: 0.30}) is True  # margins 1/7 and 0.85
    assert c.settled({hr: 0.15, ht: 0.30}) is False  # Hr's 1/7 lies within 15 %
    assert c.settled({hr: 0.10}) is None  # Ht1's spread not measured
    assert c.margin_part == hr
    # not reproduced: one failed part beyond its spread keeps it (all would have to turn)
    c = cs.density_check([400.0, 550.0, 700.0], [3, 2, 1], [0.049, 0.062, 0.061], [0.105, 0.135, 0.13])
    assert c.verdict == NOT_REPRODUCED and c.decisive_parts() == ["sway range increases", "roll range increases"]
    assert c.settled({"sway range increases": 0.05, "roll range increases": 0.03}) is True  # roll 0.037
    assert c.settled({"sway range increases": 0.05, "roll range increases": 0.05}) is False
    assert c.margin_part == "roll range increases"  # the larger failed margin: 0.005/0.135 > 1/62


def test_conclusions_set_each_margin_against_the_spread_of_its_study(tmp_path):
    length = length_study()  # Hr 7 at lf/L 0.41 against 6 at 0.50: a gap of 1 cm, margin 1/7
    runs = {"study_lf0.63_T1.0": {sp.OWN_RUN: analysis(hr=0.070, ht1=0.005),
                                  "cfl0.199": analysis(hr=0.060, ht1=0.0052, cfl=0.199)}}
    spread = sp.spread_frame(runs)
    summary = cs.conclusions(immersion_study(), length, density_study(), tmp_path / "c.md", spread=spread)
    assert summary.verdict.tolist() == [REPRODUCED] * 4
    # conclusion 3: Hr moved by 1 cm between runs, as much as its gap: not settled
    assert summary.spread_pct[2] == pytest.approx(100 / 7) and summary.one_run_settles[2] == "no"
    # no case of the other studies was rerun
    assert summary.one_run_settles.tolist()[:2] + summary.one_run_settles.tolist()[3:] == ["not measured"] * 3
    md = (tmp_path / "c.md").read_text()
    assert "runs moved it by up to 1 cm at study_lf0.63_T1.0, 14.3 % on the margin's scale" in md
    assert md.count("One run a case does not settle it") == 1 and "Rerun: study_lf0.63_T1.0 (2 runs" in md
    # a small number that moves by much of itself can still be far from the next one: Ht1 of
    # 0.5 cm at lf/L 0.41 moving to 0.7 cm (29 % of itself) against 1.5 cm at 0.50
    runs["study_lf0.63_T1.0"]["cfl0.201"] = analysis(hr=0.070, ht1=0.007, cfl=0.201)
    runs["study_lf0.63_T1.0"]["cfl0.199"] = analysis(hr=0.0695, ht1=0.0052, cfl=0.199)
    summary = cs.conclusions(immersion_study(), length, density_study(), tmp_path / "c2.md",
                             spread=sp.spread_frame(runs))
    assert summary.one_run_settles[2] == "yes"  # gaps 1 cm (Hr) and 1 cm (Ht1) beyond ranges 0.05 and 0.2 cm
    summary = cs.conclusions(immersion_study(), length, density_study(), tmp_path / "c0.md")
    assert summary.one_run_settles.tolist() == ["not measured"] * 4
    assert "config.yaml spread lists no case" in (tmp_path / "c0.md").read_text()


def test_workflow_script_writes_the_spread_table_from_analysis_files(tmp_path):
    runs = []
    for label, hr, cfl in ((sp.OWN_RUN, 0.059, 0.2), ("cfl0.199", 0.060, 0.199)):
        path = tmp_path / f"{label}.nc"
        analysis(hr=hr, cfl=cfl).to_netcdf(path)
        runs.append(["study_x", label, str(path)])
    output = types.SimpleNamespace(csv=str(tmp_path / "s.csv"), md=str(tmp_path / "s.md"))
    smk = types.SimpleNamespace(params=types.SimpleNamespace(runs=runs, replicas={"cfl0.199": {"numerics": {"cfl": 0.199}}}),
                                output=output, wildcards=types.SimpleNamespace(profile="test"),
                                log=[str(tmp_path / "log.txt")])
    runpy.run_path(str(ROOT / "workflow" / "scripts" / "table_spread.py"), init_globals={"snakemake": smk})
    text = Path(output.csv).read_text()
    assert text.startswith("# run-to-run spread, profile test") and "# run study_x / cfl0.199: cfl 0.199" in text
    assert "cfl0.199 (numerics.cfl = 0.199)" in text and "runs equal in every number" not in text
    df = sp.read_spread(output.csv)
    assert df[df.quantity == "Hr_cm"].spread_pct.iloc[0] == pytest.approx(100 * 0.1 / 6.0, rel=1e-5)  # 6 digits in the CSV
    assert "Provenance" in Path(output.md).read_text()


def test_runs_equal_in_every_number_are_named_as_measuring_no_spread():
    # a coarse moored scene whose time step the lines' limit holds: the CFL change changes nothing
    runs = {"coarse": {sp.OWN_RUN: analysis(hr=0.0590), "cfl0.199": analysis(hr=0.0597, cfl=0.199),
                       "cfl0.201": analysis(hr=0.0597, cfl=0.199)},
            "fine": {sp.OWN_RUN: analysis(hr=0.0590), "cfl0.199": analysis(hr=0.0597, cfl=0.199)}}
    assert sp.identical_runs(sp.spread_frame(runs)) == ["coarse: cfl0.199 and cfl0.201"]
