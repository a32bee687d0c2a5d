# Shared helpers of the workflow rules.
import hashlib
from pathlib import Path

PROFILE = config["profile"]
if PROFILE not in config["profiles"]:
    raise ValueError(f"config profile = {PROFILE!r}: must be one of {', '.join(config['profiles'])}")


# the packages whose code decides what a run writes: an edit there reruns the cases
SOLVER_PACKAGES = ("scenes", "solver", "simulation", "output", "theory")


def solver_hash():
    """Content hash of the solver's packages (SOLVER_PACKAGES): an edit of the solver reruns
    the cases; one of the analysis, the reproduction's tables and figures, the benchmarks
    or the command line does not (Snakemake does not track modules that a script imports)."""
    h = hashlib.sha256()
    root = Path(workflow.basedir) / "src" / "sphtank"
    for package in SOLVER_PACKAGES:
        for p in sorted((root / package).rglob("*.py")) + sorted((root / package).rglob("*.yaml")):
            h.update(str(p.relative_to(root)).encode())
            h.update(p.read_bytes())
    h.update((root / "provenance.py").read_bytes())
    return h.hexdigest()[:16]


SOLVER_HASH = solver_hash()

# numba threads of a run job (config run_threads; rules set `threads: RUN_THREADS`)
RUN_THREADS = config.get("run_threads", {}).get(PROFILE, 2)


# The parameter study's cases, generated from config["study"] (sphtank.reproduction.cases).
from sphtank.scenes import merge as _merge, read_yaml as _read_yaml
from sphtank.reproduction import cases as _study

STUDY = config.get("study")
STUDY_CASES = _study.study_cases(STUDY) if STUDY else {}
STUDY_MEMBERS = _study.study_members(STUDY) if STUDY else {}
STUDY_BASE = f"config/cases/{STUDY['base']}.yaml" if STUDY else None
STUDY_BASE_DOC = _read_yaml(Path(STUDY_BASE).read_text()) if STUDY else None


def case_overrides(w):
    """Scene overrides of a case: the study's layout for a study case (an engine case's own
    from config engine_cases), then the profile's."""
    profile = config["profiles"][w.profile]
    if w.case not in STUDY_CASES:
        return _merge(config["engine_cases"].get(w.case) or {}, profile)
    base = STUDY_BASE_DOC
    dx = profile.get("numerics", {}).get("dx")
    case = STUDY_CASES[w.case]
    out = _merge(_study.scene_overrides(case, STUDY, base, dx=dx), profile)
    if case.snapshots:
        out = _merge(out, {"output": {"snapshot_times": list(
            _study.snapshot_times(case, out["run"]["duration"], STUDY))}})
    return out


def check_case_scenes(cases):
    """Validate every scene the workflow will write for this profile before any job runs, so
    that a bad value in config.yaml (a study's d1 that puts the body under the bed) or in a
    case file stops the DAG with the scene's own message instead of failing its write_case
    after the calibrations have run.  About 20 ms a scene; SceneWarnings are left to write_case.
    Returns the cases whose scene asks for snapshots (their run declares fields.nc)."""
    import types
    import warnings

    from sphtank.scenes import SceneError, load

    bad, snapshots = [], []
    for case in cases:
        w = types.SimpleNamespace(profile=PROFILE, case=case)
        base = case_inputs(w)["base"]
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                scene = load(base, case_overrides(w))
        except SceneError as exc:
            origin = "config.yaml study" if case in STUDY_CASES else base
            bad.append(f"{case} (from {origin}, profile {PROFILE}): {exc}")
            continue
        if scene.output.snapshot_times:
            snapshots.append(case)
    if bad:
        raise ValueError(f"{len(bad)} case(s) of the workflow cannot run; nothing was started:\n"
                         + "\n".join(bad))
    return snapshots


def case_wave(case):
    """The calibrated wave (a key of config waves) whose stroke a case's paddle uses, or None."""
    if case in STUDY_CASES:
        return _study.wave_name(STUDY_CASES[case], config["waves"], STUDY_BASE_DOC["wavemaker"]["wave_height"])
    return config.get("calibrated_cases", {}).get(case)


def case_inputs(w):
    """The base scene, and the calibration whose stroke a structure case uses."""
    out = {"base": STUDY_BASE if w.case in STUDY_CASES else f"config/cases/{w.case}.yaml"}
    wave = case_wave(w.case)
    if wave is not None:
        out["calibration"] = f"results/{w.profile}/calibration/{wave}.json"
    return out


CASE2_REFERENCE = Path(workflow.basedir) / "config" / "reference" / "peng2013"


def case2_inputs(w):
    """The case's run and scene, and the experimental series when present."""
    out = {"run": f"results/{w.profile}/cases/peng2013/run.nc",
           "case": f"results/{w.profile}/cases/peng2013/case.yaml"}
    series = CASE2_REFERENCE / "series.csv"
    if series.is_file():
        out["reference"] = str(series)
    return out


def study_runs(study, profile):
    return [f"results/{profile}/cases/{case.name}/run.nc" for _, case in STUDY_MEMBERS[study]]


def study_analyses(study, profile):
    return [f"results/{profile}/cases/{case.name}/analysis.nc" for _, case in STUDY_MEMBERS[study]]


def figure_snapshot_cases(figure):
    """The cases whose snapshots a field figure draws: those of the study nearest the
    figure's parameter values (relative length or density)."""
    study, wanted = STUDY_FIGURES[figure]
    if wanted is None:
        return []
    rows = STUDY_MEMBERS[study]
    key = list(rows[0][0])[0]
    return [min(rows, key=lambda r: abs(r[0][key] - v))[1].name for v in wanted]


# The run-time-against-error benchmark's runs (sphtank.benchmarks.accuracy), by name, per profile.
from sphtank.benchmarks import accuracy as _accuracy


def benchmark_runs(profile):
    spec = config.get("benchmark", {}).get(profile)
    if not spec:
        return {}
    runs = _accuracy.plan(spec["dx"], spec.get("vary_at", []), spec.get("short_dx"),
                          tuple(spec.get("metrics", _accuracy.METRICS)))
    return {r["name"]: r for r in runs}


def fixed_box_face_decay(w):
    """config fixed_box.face_decay_per_m for the profile (1/m): one number, or one per profile."""
    from sphtank.analysis.fixed_box import profile_face_decay

    return profile_face_decay(config["fixed_box"], w.profile)


# Run-to-run spread (config spread, sphtank.reproduction.spread): which study cases a profile reruns,
# and with what.  A replica's scene is its case's case.yaml with the replica's overrides and
# no snapshots (no figure reads a replica's fields).
SPREAD = config.get("spread") or {"replicas": {}, "cases": {}}


def spread_cases(profile):
    """The study cases a profile reruns for the spread (config spread.cases.<profile>), checked
    to be cases of the study: a wrong name stops the DAG, named by its key."""
    cases = list((SPREAD.get("cases") or {}).get(profile) or [])
    unknown = [c for c in cases if c not in STUDY_CASES]
    if unknown:
        raise ValueError(f"config spread.cases.{profile} = {unknown}: not cases of the study; valid: "
                         + ", ".join(STUDY_CASES))
    return cases if SPREAD.get("replicas") else []


def replica_overrides(replica):
    if replica not in SPREAD["replicas"]:
        raise ValueError(f"replica {replica!r}: not in config spread.replicas ({', '.join(SPREAD['replicas'])})")
    return _merge({"output": {"snapshot_times": []}}, SPREAD["replicas"][replica])


def spread_runs(profile):
    """[case, run label, analysis path] of every run of the profile's spread: each case's own
    run (label study.spread.OWN_RUN) and its replicas."""
    from sphtank.reproduction.spread import OWN_RUN

    out = []
    for case in spread_cases(profile):
        out.append([case, OWN_RUN, f"results/{profile}/cases/{case}/analysis.nc"])
        out += [[case, r, f"results/{profile}/spread/{case}/{r}/analysis.nc"] for r in SPREAD["replicas"]]
    return out


def check_spread_scenes():
    """Each replica's scene, on the first spread case's, is valid before any job runs."""
    import types

    from sphtank.scenes import SceneError, load

    cases = spread_cases(PROFILE)
    if not cases:
        return
    w = types.SimpleNamespace(profile=PROFILE, case=cases[0])
    for replica in SPREAD["replicas"]:
        try:
            load(case_inputs(w)["base"], _merge(case_overrides(w), replica_overrides(replica)))
        except SceneError as exc:
            raise ValueError(f"config spread.replicas.{replica}: {exc}") from None


# every scene this profile will write is validated before any job runs; those that ask for
# snapshots run under run_case_fields, which declares their fields.nc
SNAPSHOT_CASES = check_case_scenes([*config["engine_cases"], "fixed_box", "peng2013", *STUDY_CASES])
check_spread_scenes()


def case_pattern(cases, exclude=False):
    """A wildcard constraint matching exactly the given case names (or all others); the case
    wildcard is always followed by '/' in the rules' paths."""
    import re

    names = "|".join(re.escape(c) for c in sorted(cases)) or "(?!)"
    return f"(?!(?:{names})/)[^/]+" if exclude else f"(?:{names})"
