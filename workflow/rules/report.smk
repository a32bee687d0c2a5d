# REPORT.md of a profile (sphtank.reproduction.report): the paper's tables beside ours, the
# conclusions' verdicts, the validation errors, every run's time against the paper's and the
# evidence where we disagree, from the profile's outputs alone.  It also reads, where present,
# the Snakemake benchmark files (benchmarks/**/*.tsv), the run logs (whether a run resumed
# from a checkpoint) and the spread's reruns: the run jobs behind the run.nc and spread-table
# inputs write them, and none is a declared output of its own.


def report_inputs(w):
    p = w.profile
    engine = list(config["engine_cases"])
    cases = engine + ["fixed_box", "peng2013"] + list(STUDY_CASES)
    tables = ["fixed_box_pressure", "case2_rmse", *STUDY_TABLES]
    if "dam_break" in engine:
        tables.append("dam_break_front")
    if "still_water" in engine:
        tables.append("still_water_hydrostatics")
    if spread_cases(p):
        tables.append("run_to_run_spread")
    if PLAN.paper_numerics_profile(p):
        tables.append("numerics_comparison")
    return {
        "runs": [f"results/{p}/cases/{c}/run.nc" for c in cases],
        "cases": [f"results/{p}/cases/{c}/case.yaml" for c in cases],
        "tables": [f"results/{p}/tables/{t}.{ext}" for t in tables for ext in ("csv", "md")],
        "studies": [f"results/{p}/studies/{s}.nc" for s in ("immersion", "length", "density")],
        "conclusions": f"results/{p}/conclusions.md",
    }


rule write_report:
    input:
        unpack(report_inputs),
    output:
        report="results/{profile}/REPORT.md",
    params:
        results_dir=lambda w: f"results/{w.profile}",
    log:
        "results/{profile}/logs/write_report.log",
    script:
        "../scripts/write_report.py"


rule report:
    """`snakemake --cores 2 report`: every analysis, table, figure and REPORT.md of the
    profile rebuilt from its existing simulation outputs, running no simulation
    (sphtank.reproduction.redraw says how; it stops naming any simulation output that is
    missing)."""
    localrule: True
    run:
        from sphtank.reproduction.redraw import drawing_rules, redraw

        redraw(PROFILE, drawing_rules(workflow.rules), cores=workflow.cores)


# tables/numerics_comparison: each headline number with the profile's numerics set beside the
# same with the paper's numerics (the profile named by profiles.<p>.paper_numerics_profile,
# read where its tables are present, never built from here) and the paper's
from sphtank.reproduction.numerics_comparison import COMPARED as _COMPARED

NUMERICS_COMPARED = sorted({stem for stem, *_ in _COMPARED})


def numerics_comparison_inputs(w):
    engine = config["engine_cases"]
    stems = [s for s in NUMERICS_COMPARED
             if not (s == "dam_break_front" and "dam_break" not in engine)
             and not (s == "still_water_hydrostatics" and "still_water" not in engine)]
    return [f"results/{w.profile}/tables/{s}.csv" for s in stems]


rule table_numerics_comparison:
    input:
        numerics_comparison_inputs,
    output:
        csv="results/{profile}/tables/numerics_comparison.csv",
        md="results/{profile}/tables/numerics_comparison.md",
    params:
        twin=lambda w: PLAN.paper_numerics_profile(w.profile),
        numerics_set=lambda w: PLAN.numerics_set(w.profile),
    log:
        "results/{profile}/logs/table_numerics_comparison.log",
    script:
        "../scripts/table_numerics_comparison.py"
