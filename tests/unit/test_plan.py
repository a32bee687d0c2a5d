"""The workflow's plan (sphtank.reproduction.plan) on the project's config.yaml: the cases
a profile runs and what each is, decided in the library and read by the rules."""
import re
from pathlib import Path

import pytest
import yaml

from sphtank.reproduction.plan import Plan, case_pattern, solver_hash

ROOT = Path(__file__).resolve().parents[2]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())


def plan(profile="quick", **changes):
    return Plan({**CONFIG, "profile": profile, **changes}, root=ROOT)


def test_the_study_has_the_papers_20_cases_each_once():
    assert len(plan().study_cases) == 20


@pytest.mark.parametrize("profile", ["quick", "paper", "smoke"])
def test_every_case_gets_its_profiles_resolution(profile):
    p = plan(profile)
    dx = CONFIG["profiles"][profile]["numerics"]["dx"]
    for case in [*CONFIG["engine_cases"], "fixed_box", "peng2013", *p.study_cases]:
        assert p.case_overrides(profile, case)["numerics"]["dx"] == dx, case


def test_a_structure_case_reads_its_waves_calibration_and_an_engine_case_none():
    p = plan()
    case = next(iter(p.study_cases))
    inputs = p.case_inputs("quick", case)
    assert inputs["base"] == p.study_base and re.fullmatch(r"results/quick/calibration/\w[\w.]*\.json", inputs["calibration"])
    assert "calibration" not in p.case_inputs("quick", "dam_break")


def test_an_unknown_profile_and_a_wrong_spread_case_are_named():
    with pytest.raises(ValueError, match="config profile = 'fast'"):
        plan("fast")
    bad = {**CONFIG["spread"], "cases": {"quick": ["no_such_case"]}}
    with pytest.raises(ValueError, match=r"config spread.cases.quick = \['no_such_case'\]"):
        plan(spread=bad).spread_cases("quick")


def test_a_replica_has_no_snapshots_and_its_cases_own_run_comes_first():
    p = plan()
    for replica in p.replicas(p.profile):
        assert p.replica_overrides(replica)["output"]["snapshot_times"] == []
    runs = p.spread_runs("quick")
    assert runs and runs[0][2].endswith(f"cases/{runs[0][0]}/analysis.nc")


def test_the_case_pattern_matches_exactly_its_cases():
    only = re.compile(case_pattern(["fixed_box", "peng2013"]))
    others = re.compile(case_pattern(["fixed_box", "peng2013"], exclude=True))
    assert only.fullmatch("fixed_box") and not only.fullmatch("fixed_box2")
    assert others.match("dam_break/") and not others.match("fixed_box/")


def test_the_solver_hash_follows_the_solvers_sources_and_not_the_rest(tmp_path):
    for name in ("scenes", "solver", "simulation", "output", "theory", "analysis"):
        (tmp_path / name).mkdir()
        (tmp_path / name / "a.py").write_text("x = 1\n")
    (tmp_path / "provenance.py").write_text("")
    before = solver_hash(tmp_path)
    (tmp_path / "analysis" / "a.py").write_text("x = 2\n")
    assert solver_hash(tmp_path) == before
    (tmp_path / "solver" / "a.py").write_text("x = 2\n")
    assert solver_hash(tmp_path) != before


def test_a_profile_runs_the_default_numerics_set_and_its_paper_twin_the_case_files():
    p = plan("quick")
    default = CONFIG["numerics_sets"]["default"]
    study_case = next(iter(p.study_cases))
    for case in ["still_water", "fixed_box", "peng2013", study_case]:
        num = p.case_overrides("quick", case)["numerics"]
        assert all(num[k] == v for k, v in default.items()), case
        twin = p.case_overrides("quick_paper_numerics", case)["numerics"]
        assert not set(twin) & set(default) and twin["dx"] == 0.02, (case, twin)
    # the case's own workflow overrides come after the set: the dam break keeps its viscosity
    assert p.case_overrides("quick", "dam_break")["numerics"]["alpha"] == 0.1
    # and the calibration's numerics are the set's with the profile's resolution
    assert p.profile_numerics("quick") == {**default, "dx": 0.02}
    assert p.profile_numerics("quick_paper_numerics") == {"dx": 0.02}


def test_an_unknown_numerics_set_is_named_with_the_valid_ones():
    profiles = {**CONFIG["profiles"], "quick": {"numerics_set": "best", "numerics": {"dx": 0.02}}}
    with pytest.raises(ValueError, match=r"config profiles.quick.numerics_set = 'best': must be one of default, paper"):
        plan("quick", profiles=profiles)


def test_every_profiles_scenes_are_valid_with_its_numerics_set():
    for profile in CONFIG["profiles"]:
        p = plan(profile)
        p.check_case_scenes([*CONFIG["engine_cases"], "fixed_box", "peng2013", *p.study_cases])


def test_validation_case_3_runs_each_laboratory_run_beside_its_empty_flume():
    """Each body run of config sundsdal2025 at its measured period and incident height, long
    enough for the laboratory's window, on the profile's numerics; its empty-flume run the
    same wave without the section, with a gauge at the model's centre."""
    import warnings

    from sphtank.analysis.sundsdal import reference_run
    from sphtank.scenes import load

    p = plan("paper")
    assert [run for _, _, run in p.sundsdal_pairs] == CONFIG["sundsdal2025"]["runs"]
    ref_dir = ROOT / CONFIG["sundsdal2025"]["reference"]
    for body, empty, run in p.sundsdal_pairs:
        ref = reference_run(ref_dir, run)
        assert empty == f"sundsdal_empty_{ref['empty_run']}"
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            b = load(ROOT / p.case_inputs("paper", body)["base"], p.case_overrides("paper", body))
            e = load(ROOT / p.case_inputs("paper", empty)["base"], p.case_overrides("paper", empty))
        assert b.wavemaker.wave_period == ref["T_meas_s"] and b.wavemaker.wave_height == ref["H_inc_m"]
        assert b.run.duration > ref["win_end_rel_t0_s"] and e.run.duration >= b.run.duration
        assert b.numerics.dx == CONFIG["profiles"]["paper"]["numerics"]["dx"]
        assert b.numerics.h_over_dx == CONFIG["numerics_sets"]["default"]["h_over_dx"]
        assert len(b.bodies) == 1 and not e.bodies
        centre = next(g for g in e.gauges if g.name == "centre")
        assert centre.x == b.bodies[0].center[0]


def test_an_unknown_laboratory_run_is_named():
    with pytest.raises(ValueError, match=r"config sundsdal2025.runs: '9999_1' is not a run"):
        plan(sundsdal2025={**CONFIG["sundsdal2025"], "runs": ["9999_1"]})


def test_a_numerics_set_off_the_papers_cfl_has_replicas_half_a_percent_off_its_own():
    """The run-to-run spread moves the CFL number by 0.5 % either way: the default set's 0.3
    to 0.2985 and 0.3015 (config spread.set_replicas), the paper's numerics' 0.2 to 0.199 and
    0.201 (spread.replicas), each case's spread against its own profile's numerics."""
    p = plan()
    for profile in ("quick", "paper", "quick_paper_numerics", "paper_paper_numerics"):
        cfl = p.set_numerics(profile).get("cfl", 0.2)
        steps = sorted(r["numerics"]["cfl"] / cfl for r in p.replicas(profile).values())
        assert steps == pytest.approx([0.995, 1.005], abs=1e-12), profile
    assert p.replicas_key("quick") == "set_replicas.default" and p.replicas_key("quick_paper_numerics") == "replicas"
    bad = {**CONFIG["spread"], "set_replicas": {"defualt": {"a": {}}}}
    with pytest.raises(ValueError, match=r"config spread.set_replicas: 'defualt' not a numerics set; valid: default, paper"):
        plan(spread=bad)
