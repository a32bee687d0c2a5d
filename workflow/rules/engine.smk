# Scenes of a profile and their runs.

rule write_case:
    input:
        unpack(case_inputs),
    output:
        "results/{profile}/cases/{case}/case.yaml",
    params:
        overrides=case_overrides,
    log:
        "results/{profile}/logs/write_case/{case}.log",
    script:
        "../scripts/write_case.py"


rule run_case:
    input:
        case="results/{profile}/cases/{case}/case.yaml",
    output:
        run="results/{profile}/cases/{case}/run.nc",
    params:
        solver=SOLVER_HASH,
    wildcard_constraints:
        case=case_pattern(SNAPSHOT_CASES, exclude=True),
    log:
        "results/{profile}/logs/run_case/{case}.log",
    benchmark:
        "results/{profile}/benchmarks/run_case/{case}.tsv"
    threads: RUN_THREADS
    script:
        "../scripts/run_case.py"


use rule run_case as run_case_fields with:
    output:
        run="results/{profile}/cases/{case}/run.nc",
        fields="results/{profile}/cases/{case}/fields.nc",
    wildcard_constraints:
        case=case_pattern(SNAPSHOT_CASES),
    log:
        "results/{profile}/logs/run_case/{case}.log",
    benchmark:
        "results/{profile}/benchmarks/run_case/{case}.tsv"


rule table_dam_break_front:
    """The engine's dam break: surge front against Koshizuka & Oka (1996)."""
    input:
        run="results/{profile}/cases/dam_break/run.nc",
        case="results/{profile}/cases/dam_break/case.yaml",
        reference=config["dam_break"]["reference"],
    output:
        csv="results/{profile}/tables/dam_break_front.csv",
        md="results/{profile}/tables/dam_break_front.md",
    log:
        "results/{profile}/logs/table_dam_break_front.log",
    script:
        "../scripts/table_dam_break_front.py"


rule fig_dam_break_front:
    input:
        run="results/{profile}/cases/dam_break/run.nc",
        case="results/{profile}/cases/dam_break/case.yaml",
        reference=config["dam_break"]["reference"],
    output:
        "results/{profile}/figures/fig_dam_break_front.png",
    log:
        "results/{profile}/logs/fig_dam_break_front.log",
    script:
        "../scripts/fig_dam_break_front.py"


rule table_still_water:
    """The engine's still water against the engine issue's bounds."""
    input:
        run="results/{profile}/cases/still_water/run.nc",
        case="results/{profile}/cases/still_water/case.yaml",
    output:
        csv="results/{profile}/tables/still_water_hydrostatics.csv",
        md="results/{profile}/tables/still_water_hydrostatics.md",
    log:
        "results/{profile}/logs/table_still_water.log",
    script:
        "../scripts/table_still_water.py"
