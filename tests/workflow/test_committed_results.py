"""The committed tables of every profile under results/ follow from the committed runs by
the current code: each table is rebuilt from its committed run.nc (or study dataset) and
must equal the committed CSV number for number, the '#' provenance lines (which name the
drawing commit) aside.  A change to the analysis or the tables that moves a committed
number fails here; rerun the analysis rules then (docs/workflow.md) and commit what they write."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr
import yaml

from sphtank import scenes
from sphtank.analysis.fixed_box import profile_face_decay
from sphtank.reproduction import conclusions, table_study, tables
from sphtank.reproduction.table_case2 import write as case2_table

from conftest import csv_blocks

ROOT = Path(__file__).resolve().parents[2]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
# the profiles whose results the project commits (the default numerics' and the paper
# numerics' twins), where present; a local smoke run is not among them
COMMITTED = ("quick", "paper", "quick_paper_numerics", "paper_paper_numerics")
PROFILES = [p for p in COMMITTED if (ROOT / "results" / p / "cases").is_dir()]
STUDY_TABLES = {"table4_floating_immersion": ("table4", "immersion"), "table5_energy_flux": ("table5", "immersion"),
                "table6_fixed_vs_floating": ("table6", "immersion"), "table_length_study": ("table_length", "length"),
                "table_density_study": ("table_density", "density")}


def assert_same_tables(rebuilt: Path, committed: Path):
    new, old = csv_blocks(rebuilt), csv_blocks(committed)
    assert len(new) == len(old), committed
    for a, b in zip(new, old):
        assert list(a.columns) == list(b.columns), committed
        for col in a.columns:
            x, y = a[col], b[col]
            if pd.api.types.is_numeric_dtype(x) and pd.api.types.is_numeric_dtype(y):
                np.testing.assert_allclose(x.to_numpy(float), y.to_numpy(float), rtol=1e-9, atol=1e-12,
                                           equal_nan=True, err_msg=f"{committed}: {col}")
            else:
                assert x.astype(str).tolist() == y.astype(str).tolist(), f"{committed}: {col}"


def case_files(profile: str, case: str):
    d = ROOT / "results" / profile / "cases" / case
    if not (d / "run.nc").is_file():
        pytest.skip(f"no committed run of {case} in results/{profile}")
    return d / "run.nc", scenes.load(d / "case.yaml")


@pytest.mark.parametrize("profile", PROFILES)
def test_engine_and_validation_tables_follow_from_the_committed_runs(profile, tmp_path):
    out = ROOT / "results" / profile / "tables"
    run_path, scene = case_files(profile, "dam_break")
    with xr.open_dataset(run_path, engine="netcdf4") as run:
        tables.dam_break_front(run, scene, ROOT / CONFIG["dam_break"]["reference"], tmp_path / "db.csv",
                               tmp_path / "db.md")
    assert_same_tables(tmp_path / "db.csv", out / "dam_break_front.csv")

    run_path, scene = case_files(profile, "still_water")
    with xr.open_dataset(run_path, engine="netcdf4") as run:
        tables.still_water_checks(run, scene, tmp_path / "sw.csv", tmp_path / "sw.md")
    assert_same_tables(tmp_path / "sw.csv", out / "still_water_hydrostatics.csv")

    fb = CONFIG["fixed_box"]
    decay = profile_face_decay(fb, profile)
    run_path, scene = case_files(profile, "fixed_box")
    with xr.open_dataset(run_path, engine="netcdf4") as run:
        tables.fixed_box_pressure(run, scene, tuple(fb["window"]), tmp_path / "fb.csv", tmp_path / "fb.md",
                                  face_gauges=tuple(fb.get("face_gauges", [])), face_decay=decay)
    assert_same_tables(tmp_path / "fb.csv", out / "fixed_box_pressure.csv")

    run_path, scene = case_files(profile, "peng2013")
    with xr.open_dataset(run_path, engine="netcdf4") as run:
        case2_table(run, scene, None, tuple(CONFIG["case2"]["window"]), tmp_path / "c2.csv", tmp_path / "c2.md")
    assert_same_tables(tmp_path / "c2.csv", out / "case2_rmse.csv")


@pytest.mark.parametrize("profile", PROFILES)
def test_study_tables_follow_from_the_committed_study_datasets(profile, tmp_path):
    studies = ROOT / "results" / profile / "studies"
    for name, (function, study) in STUDY_TABLES.items():
        with xr.open_dataset(studies / f"{study}.nc") as ds:
            getattr(table_study, function)(ds.load(), tmp_path / f"{name}.csv", tmp_path / f"{name}.md")
        assert_same_tables(tmp_path / f"{name}.csv", ROOT / "results" / profile / "tables" / f"{name}.csv")


@pytest.mark.parametrize("profile", PROFILES)
@pytest.mark.parametrize("case", ["study_lf0.63_T1.0_d1_10cm_rho700_floating", "study_lf0.63_T1.0_d1_2cm_rho700_fixed"])
def test_a_study_cases_analysis_follows_from_its_committed_run(profile, case):
    from sphtank.analysis.study import analyse_case

    run_path, scene = case_files(profile, case)
    with xr.open_dataset(run_path) as run:
        rebuilt = analyse_case(run.load(), scene)
    with xr.open_dataset(run_path.parent / "analysis.nc") as committed:
        committed = committed.load()
    assert sorted(rebuilt.data_vars) == sorted(committed.data_vars)
    for name in committed.data_vars:
        a, b = rebuilt[name].values, committed[name].values
        if a.dtype.kind in "fc":
            np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-12, equal_nan=True, err_msg=f"{case}: {name}")
        else:
            assert (a == b).all(), f"{case}: {name}"


def _replicas(profile: str) -> dict:
    """The profile's replicas (config spread.replicas, or its numerics set's set_replicas)."""
    from sphtank.reproduction.plan import Plan

    return Plan({**CONFIG, "profile": profile}, ROOT).replicas(profile)


def committed_spread_runs(profile: str) -> dict:
    """{case: {run label: analysis}} of the profile's committed spread (config spread)."""
    from sphtank.reproduction.spread import OWN_RUN

    base = ROOT / "results" / profile
    runs = {}
    for case in (CONFIG.get("spread", {}).get("cases", {}).get(profile) or []):
        paths = {OWN_RUN: base / "cases" / case / "analysis.nc",
                 **{r: base / "spread" / case / r / "analysis.nc" for r in _replicas(profile)}}
        if not all(p.is_file() for p in paths.values()):
            pytest.skip(f"no committed spread of {case} in results/{profile}")
        runs[case] = {}
        for label, p in paths.items():
            with xr.open_dataset(p) as ds:
                runs[case][label] = ds.load()
    return runs


@pytest.mark.parametrize("profile", PROFILES)
def test_spread_table_and_conclusions_follow_from_the_committed_analyses(profile, tmp_path):
    from sphtank.reproduction.spread import read_spread, table_spread

    runs = committed_spread_runs(profile)
    if not runs:
        pytest.skip(f"config spread lists no case for {profile}")
    out = ROOT / "results" / profile
    table_spread(runs, _replicas(profile), profile, tmp_path / "s.csv", tmp_path / "s.md")
    assert_same_tables(tmp_path / "s.csv", out / "tables" / "run_to_run_spread.csv")
    studies = {}
    for name in ("immersion", "length", "density"):
        with xr.open_dataset(out / "studies" / f"{name}.nc") as ds:
            studies[name] = ds.load()
    conclusions.conclusions(studies["immersion"], studies["length"], studies["density"], tmp_path / "c.md",
                            spread=read_spread(out / "tables" / "run_to_run_spread.csv"))

    def body(path):  # the source lines name the drawing commit
        return [line for line in Path(path).read_text().splitlines() if not line.startswith("_study ")]
    assert body(tmp_path / "c.md") == body(out / "conclusions.md")
