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
    log:
        "results/{profile}/logs/run_case/{case}.log",
    benchmark:
        "results/{profile}/benchmarks/run_case/{case}.tsv"
    threads: RUN_THREADS
    script:
        "../scripts/run_case.py"
