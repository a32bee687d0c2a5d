"""The Snakemake workflow: the paper profile's DAG holds every case, table and figure of
the study; the smoke profile runs end to end; a figure or a damping-zone edit reruns only
what it touches."""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
sys.path.insert(0, str(ROOT / "src"))
from sphtank.reproduction import cases as study_cases, redraw  # noqa: E402
from sphtank.reproduction.plan import Plan  # noqa: E402
from conftest import assert_figure, csv_blocks  # noqa: E402

CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
STUDY_TABLES = ["table4_floating_immersion", "table5_energy_flux", "table6_fixed_vs_floating",
                "table_length_study", "table_density_study", "fixed_box_pressure", "case2_rmse",
                "dam_break_front", "still_water_hydrostatics", "run_to_run_spread"]
FIGURES = ["fig03_fixed_box_pressure", "fig06_case2_elevations", "fig07_case2_spectra",
           "fig08_case2_motions", "fig09_case2_tensions", "fig10_immersion_elevations",
           "fig11_immersion_motions", "fig12_length_reflection_transmission", "fig13_velocity_fields",
           "fig14_density_elevations", "fig15_density_motions", "fig16_pressure_fields",
           "fig17_pressure_series", "fig_dam_break_front"]


def snakemake(*args, cwd=ROOT, timeout=600):
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    return subprocess.run(SNAKEMAKE + list(args), cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=timeout)


def planned_jobs(*args, cwd=ROOT):
    """(rule, output) of every job a dry run would execute."""
    r = snakemake("-n", *args, cwd=cwd)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    return redraw.planned_jobs(r.stdout + r.stderr)


def test_paper_profile_dag_holds_every_case_table_and_figure():
    jobs = planned_jobs("--config", "profile=paper", "--forceall")
    outputs = {o for _, o in jobs}
    cases = study_cases.study_cases(CONFIG["study"])
    assert len(cases) == 20  # 12 immersion (6 d1, floating and fixed) + 6 new lengths + 2 new densities
    for name in list(cases) + ["fixed_box", "peng2013", "still_water", "dam_break"]:
        assert f"results/paper/cases/{name}/run.nc" in outputs, name
    for name in cases:
        assert f"results/paper/cases/{name}/analysis.nc" in outputs, name
    for wave in CONFIG["waves"]:
        assert f"results/paper/calibration/{wave}.json" in outputs, wave
    for study in ("immersion", "length", "density"):
        assert f"results/paper/studies/{study}.nc" in outputs
    for table in STUDY_TABLES:
        assert f"results/paper/tables/{table}.csv" in outputs, table
    for fig in FIGURES:
        assert f"results/paper/figures/{fig}.png" in outputs, fig
    assert "results/paper/conclusions.md" in outputs
    for case in CONFIG["spread"]["cases"]["paper"]:  # the run-to-run spread's reruns
        for replica in Plan({**CONFIG, "profile": "paper"}, ROOT).replicas("paper"):
            assert f"results/paper/spread/{case}/{replica}/analysis.nc" in outputs, (case, replica)
    # a case two studies share runs once
    runs = [o for r, o in jobs if r in ("run_case", "run_case_fields") and o.endswith("run.nc")]
    assert len(runs) == len(set(runs))


def test_a_case_the_studies_share_is_one_case():
    members = study_cases.study_members(CONFIG["study"])
    shared = {c.name for _, c in members["immersion"]} & {c.name for _, c in members["length"]} \
        & {c.name for _, c in members["density"]}
    assert shared == {"study_lf0.63_T1.0_d1_10cm_rho700_floating"}


def _copy_tree(tree):
    """The workflow's files (the top-level profiles link copied as the folder it points to)."""
    for name in ("Snakefile", "config", "workflow", "src", "profiles"):
        src = ROOT / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, tree / name)


@pytest.fixture(scope="module")
def smoke_tree(tmp_path_factory):
    """A copy of the workflow with the smoke profile run end to end in it."""
    tree = tmp_path_factory.mktemp("workflow")
    _copy_tree(tree)
    r = snakemake("--cores", "2", "--config", "profile=smoke", cwd=tree, timeout=1200)
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-4000:]
    return tree


def test_smoke_profile_writes_every_table_and_figure(smoke_tree):
    """The smoke profile's 1.2 s hold no steady waves, so what its tables can show is what
    does not need them: each study table lists its study's cases beside the paper's own
    numbers, case 1's table holds Mei & Black at every probe, the engine tables their
    measurements, and conclusions.md says that smoke cannot judge the conclusions."""
    from sphtank.reproduction import table_study

    out = smoke_tree / "results" / "smoke"
    for fig in FIGURES:
        assert_figure(out / "figures" / f"{fig}.png")
    for table in STUDY_TABLES:
        assert (out / "tables" / f"{table}.csv").is_file() and (out / "tables" / f"{table}.md").is_file(), table
    members = study_cases.study_members(CONFIG["study"])
    t4 = csv_blocks(out / "tables" / "table4_floating_immersion.csv")[0]
    assert sorted(t4.case) == sorted(c.name for coords, c in members["immersion"] if coords["structure"] == "floating")
    paper4 = table_study.read_table4().sort_values("d1_cm")
    np.testing.assert_allclose(t4.sort_values("d1_cm").paper_Hr_cm.to_numpy(), paper4.Hr_cm.to_numpy())
    fb = csv_blocks(out / "tables" / "fixed_box_pressure.csv")[0]
    assert list(fb.probe) == [f"P{k}" for k in range(1, 10)] and (fb.theory_amplitude_Pa > 0).all()
    sw = csv_blocks(out / "tables" / "still_water_hydrostatics.csv")[0]
    assert np.isfinite(sw.sph).all()
    db = csv_blocks(out / "tables" / "dam_break_front.csv")[0]
    assert np.isfinite(db.sph_m).all() and (np.diff(db.sph_m) >= 0).all()
    text = (out / "conclusions.md").read_text()
    assert "cannot judge the paper's conclusions" in text and "Verdict" not in text


def test_every_result_says_how_it_was_made(smoke_tree):
    """Provenance (issue "Robust"): the run's versions, commit, scene hash and YAML, threads,
    wall time, steps and CPU reach the analysis, the study dataset and every table."""
    import xarray as xr

    from sphtank.provenance import RUN_PROVENANCE

    out = smoke_tree / "results" / "smoke"
    run = xr.open_dataset(out / "cases" / "fixed_box" / "run.nc", engine="netcdf4")
    assert set(RUN_PROVENANCE) <= set(run.attrs)
    for table in ("fixed_box_pressure", "case2_rmse"):
        text = (out / "tables" / f"{table}.csv").read_text()
        assert "# provenance: sphtank" in text and "threads" in text and "# scene: name:" in text, table
    case = next((out / "cases").glob("study_*"))
    ana = xr.open_dataset(case / "analysis.nc", engine="netcdf4")
    assert set(RUN_PROVENANCE) <= set(ana.attrs)
    study = xr.open_dataset(out / "studies" / "density.nc", engine="netcdf4")
    assert {"numba_version", "numpy_version", "cpu"} <= set(study.attrs)
    # every variable says what it is, every number its unit; the CF global attributes
    for name, var in study.data_vars.items():
        assert "long_name" in var.attrs, name
        assert var.dtype.kind in "OSU" or "units" in var.attrs, name
    assert study.attrs["Conventions"].startswith("CF-") and study.attrs["title"] == "sphtank density study, smoke profile"
    hashes = study.run_scene_hash.values.ravel()
    assert all(len(str(h)) == 16 for h in hashes) and np.all(study.run_steps.values > 0)
    assert all(str(y).startswith("name: study_") for y in study.run_scene_yaml.values.ravel())
    text = (out / "tables" / "table_density_study.csv").read_text()
    assert text.count("# run study_") == study.sizes["density"] and "numba" in text


def test_forcing_one_figure_reruns_only_that_figure(smoke_tree):
    jobs = planned_jobs("--config", "profile=smoke", "-f", "results/smoke/figures/fig12_length_reflection_transmission.png",
                        cwd=smoke_tree)
    assert [r for r, _ in jobs] == ["fig_study"]


def test_a_damping_zone_edit_reruns_the_cases_it_touches_and_nothing_else(smoke_tree):
    cfg = yaml.safe_load((smoke_tree / "config" / "config.yaml").read_text())
    cfg["study"]["damping_length"] = 1.6
    edited = smoke_tree / "edited.yaml"
    edited.write_text(yaml.safe_dump(cfg, sort_keys=False))  # Snakemake compares params by their repr
    jobs = planned_jobs("--configfile", str(edited), "--config", "profile=smoke", cwd=smoke_tree)
    ran = {r for r, _ in jobs}
    runs = [o for r, o in jobs if r in ("run_case", "run_case_fields") and o.endswith("run.nc")]
    assert runs and all("/cases/study_" in o for o in runs)
    assert len(runs) == 20
    assert "calibrate_waves" not in ran
    assert not any(o.endswith(("fixed_box_pressure.csv", "case2_rmse.csv")) for _, o in jobs)


def test_a_study_value_that_makes_a_case_impossible_stops_the_dag_before_any_job(tmp_path):
    # d1 = 0.7 m puts the body's top 0.7 m under the still water level of a 0.6 m tank: both
    # the floating and the fixed case are refused while the DAG is built, not after the
    # calibrations (minutes each) have run
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    cfg["study"]["studies"]["immersion"]["d1"] = [0.0, 0.7]
    edited = tmp_path / "edited.yaml"
    edited.write_text(yaml.safe_dump(cfg, sort_keys=False))
    r = snakemake("-n", "--configfile", str(edited), "--config", "profile=quick")
    out = r.stdout + r.stderr
    assert r.returncode != 0
    assert "2 case(s) of the workflow cannot run; nothing was started" in out
    assert ("study_lf0.63_T1.0_d1_70cm_rho700_floating (from config.yaml study, profile quick): invalid scene:\n"
            "  bodies[0] (box): its bottom y = -0.25 m is under or on the bed") in out
    assert "rule calibrate_waves" not in out


def test_a_bad_config_value_is_named_by_its_key(tmp_path):
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    cfg["study"]["studies"]["length"]["pairs"][0][1] = -2.0
    edited = tmp_path / "edited.yaml"
    edited.write_text(yaml.safe_dump(cfg, sort_keys=False))
    r = snakemake("-n", "--configfile", str(edited), "--config", "profile=quick")
    assert r.returncode != 0
    assert "config/config.yaml (with any --configfile/--config) is invalid:\n  " \
           "study.studies.length.pairs[0][1] = -2.0: must be > 0" in r.stdout + r.stderr


@pytest.mark.parametrize("key, value, message", [
    ("cases", ["study_lf9.99_T1.0"], "config spread.cases.quick = ['study_lf9.99_T1.0']: not cases of the study"),
    ("set_replicas", {"cfl_bad": {"numerics": {"cfl": -0.2}}}, "config spread.set_replicas.default.cfl_bad: invalid scene"),
])
def test_a_bad_spread_case_or_replica_stops_the_dag_named_by_its_key(tmp_path, key, value, message):
    """(The quick profile runs the default set, whose replicas are its own: set_replicas.)"""
    cfg = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    if key == "cases":
        cfg["spread"]["cases"]["quick"] = value
    else:
        cfg["spread"]["set_replicas"]["default"] = value
    edited = tmp_path / "edited.yaml"
    edited.write_text(yaml.safe_dump(cfg, sort_keys=False))
    r = snakemake("-n", "--configfile", str(edited), "--config", "profile=quick")
    assert r.returncode != 0 and message in r.stdout + r.stderr, (r.stdout + r.stderr)[-2000:]


def test_benchmark_target_plans_every_accuracy_run_and_the_stress_table():
    jobs = planned_jobs("benchmark", "--config", "profile=quick", "--forceall")
    runs = [out for rule, out in jobs if rule == "benchmark_run"]
    from sphtank.benchmarks import accuracy

    spec = CONFIG["benchmark"]["quick"]
    assert len(runs) == len(accuracy.plan(spec["dx"], spec["vary_at"], spec["short_dx"]))
    assert {rule for rule, _ in jobs} >= {"benchmark_run", "benchmark_accuracy", "benchmark_stress"}


def test_slurm_profile_dry_runs_the_paper_profile():
    jobs = planned_jobs("--workflow-profile", "workflow/profiles/slurm", "--config", "profile=paper",
                        "--forceall")
    assert any(r == "run_case" for r, _ in jobs) and any(r == "fig_study" for r, _ in jobs)


def test_report_of_the_smoke_run_is_written(smoke_tree):
    r = snakemake("--report", "report.html", "--config", "profile=smoke", cwd=smoke_tree, timeout=300)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert (smoke_tree / "report.html").stat().st_size > 10000


def _digests(paths):
    import hashlib

    return {p: hashlib.sha256(p.read_bytes()).hexdigest() for p in paths}


def test_report_target_redraws_every_output_from_the_runs_without_simulating(smoke_tree):
    """`snakemake report` on what a fresh clone holds: outputs with scrambled modification
    times and no Snakemake metadata about them.  With a run.nc missing it stops before
    drawing, naming the file and its rule.  Then, with the run back, the redraw it runs
    (sphtank.reproduction.redraw, here for case 1's table and figure and the dam break's
    table: the whole profile takes about two minutes) brings deleted outputs back equal to
    what the workflow wrote (same code, same runs: byte for byte) and changes no
    simulation output."""
    import random

    from sphtank.reproduction.redraw import redraw

    out = smoke_tree / "results" / "smoke"
    files = sorted(p for p in out.rglob("*") if p.is_file())
    sims = [p for p in files if p.name in ("run.nc", "fields.nc", "case.yaml") or p.parent.name == "calibration"]
    tables = sorted((out / "tables").glob("*.csv")) + sorted((out / "tables").glob("*.md"))
    assert len(sims) > 20 and len(tables) >= 2 * len(STUDY_TABLES)
    before_sims, before_tables = _digests(sims), _digests(tables)
    rng = random.Random(7)
    for p in files:  # a clone's checkout order, not the workflow's
        t = 1.7e9 + rng.uniform(0, 1e6)
        os.utime(p, (t, t))
    shutil.rmtree(smoke_tree / ".snakemake" / "metadata", ignore_errors=True)
    run = out / "cases" / "still_water" / "run.nc"
    kept = run.read_bytes()
    run.unlink()
    r = snakemake("--cores", "2", "report", "--config", "profile=smoke", cwd=smoke_tree, timeout=600)
    assert r.returncode != 0
    assert re.search(r"results/smoke/cases/still_water/run\.nc \(rule run_case\w*\)", r.stdout + r.stderr), \
        (r.stdout + r.stderr)[-3000:]
    assert not run.exists()
    run.write_bytes(kept)
    targets = ["results/smoke/tables/fixed_box_pressure.csv", "results/smoke/figures/fig03_fixed_box_pressure.png",
               "results/smoke/tables/dam_break_front.csv"]
    for t in targets:
        (smoke_tree / t).unlink()
    env = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = str(ROOT / "src")
    try:
        redraw("smoke", ["table_fixed_box_pressure", "fig03_fixed_box_pressure", "table_dam_break_front"], cores=2,
               target=targets, cwd=str(smoke_tree))
    finally:
        if env is None:
            os.environ.pop("PYTHONPATH")
        else:
            os.environ["PYTHONPATH"] = env
    assert _digests(sims) == before_sims
    assert _digests(tables) == before_tables
    assert_figure(out / "figures" / "fig03_fixed_box_pressure.png")


def test_a_plain_snakemake_loads_the_default_profile_and_reruns_an_interrupted_job(tmp_path):
    """`snakemake` with no --cores: the default profile (workflow/profiles/default, reached
    through the top-level profiles link) gives the cores and rerun-incomplete.  Snakemake is
    killed (SIGKILL) while a run_case job runs; the job stops with it (no orphan writing into
    results/), and after `snakemake --unlock` the same command finishes the case."""
    import signal
    import time

    _copy_tree(tmp_path)
    target = "results/smoke/cases/still_water/run.nc"
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    proc = subprocess.Popen(SNAKEMAKE + [target, "--config", "profile=smoke"], cwd=tmp_path, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    log = tmp_path / "results" / "smoke" / "logs" / "run_case" / "still_water.log"
    t0 = time.time()
    while not log.exists() and time.time() - t0 < 300 and proc.poll() is None:
        time.sleep(0.2)
    assert log.exists(), "run_case never started"
    time.sleep(1.0)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    t0 = time.time()
    while time.time() - t0 < 30:  # the job follows its Snakemake within a few seconds
        alive = subprocess.run(["pgrep", "-f", f"{tmp_path}.*run_case"], capture_output=True, text=True).stdout
        if not alive.strip():
            break
        time.sleep(0.5)
    assert not alive.strip(), f"an orphaned run_case job is still running: {alive}"
    assert not (tmp_path / target).exists()
    # a killed Snakemake leaves its lock (Ctrl-C does not): --unlock, then the same command
    unlock = subprocess.run(SNAKEMAKE + ["--unlock", "--config", "profile=smoke"], cwd=tmp_path, env=env,
                            capture_output=True, text=True, timeout=300)
    assert unlock.returncode == 0, unlock.stderr[-2000:]
    r = subprocess.run(SNAKEMAKE + [target, "--config", "profile=smoke"], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=600)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-3000:]
    assert "Using workflow specific profile profiles/default" in out
    assert (tmp_path / target).exists()


def test_a_truncated_input_names_the_rule_that_rebuilds_it_and_the_log_holds_the_traceback(tmp_path):
    import runpy
    import types

    import xarray as xr

    run = tmp_path / "results" / "quick" / "cases" / "fixed_box" / "run.nc"
    run.parent.mkdir(parents=True)
    xr.Dataset({"a": ("time", np.arange(1000.0))}).to_netcdf(run, engine="netcdf4")
    run.write_bytes(run.read_bytes()[:2000])  # truncated: a disk that filled, a copy cut short
    logfile = tmp_path / "table.log"
    smk = types.SimpleNamespace(input=types.SimpleNamespace(run=str(run), case=str(ROOT / "config" / "cases" / "fixed_box.yaml")),
                                output=types.SimpleNamespace(csv=str(tmp_path / "t.csv"), md=str(tmp_path / "t.md")),
                                params=types.SimpleNamespace(window=[8.0, 20.0], face_gauges=[], face_decay=0.0),
                                log=[str(logfile)], threads=1)
    with pytest.raises(RuntimeError, match=r"run.nc cannot be read .*output of rule run_case: delete it and run "
                                           r"snakemake again"):
        runpy.run_path(str(ROOT / "workflow" / "scripts" / "table_fixed_box_pressure.py"), init_globals={"snakemake": smk})


def test_an_uncaught_error_in_a_rule_script_lands_in_its_log(tmp_path):
    code = ("from sphtank.reproduction import rules\nimport types\n"
            f"rules.start(types.SimpleNamespace(log=[{str(tmp_path / 'job.log')!r}], threads=1))\n"
            "raise ValueError('what went wrong')\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=dict(os.environ, PYTHONPATH=str(ROOT / "src")))
    assert r.returncode != 0
    text = (tmp_path / "job.log").read_text()
    assert "Traceback" in text and "ValueError: what went wrong" in text
