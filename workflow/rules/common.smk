# Shared helpers of the workflow rules: thin names over the library's plan of the study
# (sphtank.reproduction.plan), which decides what each case is.
from pathlib import Path

import sphtank
from sphtank.reproduction.plan import Plan, case_pattern, solver_hash

PLAN = Plan(config, root=".")
PROFILE = PLAN.profile

# an edit of the solver's packages reruns the cases (plan.solver_hash says which)
SOLVER_HASH = solver_hash(Path(sphtank.__file__).parent)

# numba threads of a run job (config run_threads; rules set `threads: RUN_THREADS`)
RUN_THREADS = config.get("run_threads", {}).get(PROFILE, 2)

# The parameter study's cases, generated from config["study"] (sphtank.reproduction.cases).
STUDY = PLAN.study
STUDY_CASES = PLAN.study_cases
STUDY_MEMBERS = PLAN.study_members
STUDY_BASE = PLAN.study_base
STUDY_BASE_DOC = PLAN.study_base_doc


def case_overrides(w):
    return PLAN.case_overrides(w.profile, w.case)


def case_wave(case):
    return PLAN.case_wave(case)


def case_inputs(w):
    return PLAN.case_inputs(w.profile, w.case)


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
    return PLAN.study_runs(study, profile)


def study_analyses(study, profile):
    return PLAN.study_analyses(study, profile)


def figure_snapshot_cases(figure):
    """The cases whose snapshots a field figure draws (STUDY_FIGURES, study.smk)."""
    study, wanted = STUDY_FIGURES[figure]
    return PLAN.nearest_cases(study, wanted)


def benchmark_runs(profile):
    return PLAN.benchmark_runs(profile)


def numerics_runs(profile):
    return PLAN.numerics_runs(profile)


def fixed_box_face_decay(w):
    """config fixed_box.face_decay_per_m for the profile (1/m): one number, or one per profile."""
    from sphtank.analysis.fixed_box import profile_face_decay

    return profile_face_decay(config["fixed_box"], w.profile)


# Run-to-run spread (config spread, sphtank.reproduction.spread).


def spread_cases(profile):
    return PLAN.spread_cases(profile)


def replica_overrides(replica, profile):
    return PLAN.replica_overrides(replica, profile)


def spread_runs(profile):
    return PLAN.spread_runs(profile)


# every scene this profile will write is validated before any job runs; those that ask for
# snapshots run under run_case_fields, which declares their fields.nc
SNAPSHOT_CASES = PLAN.check_case_scenes([*config["engine_cases"], "fixed_box", "peng2013", *STUDY_CASES,
                                         *PLAN.sundsdal_cases])
PLAN.check_spread_scenes()
