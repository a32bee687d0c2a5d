# Benchmarks (issue "Fast and accurate"): the stress table.  `snakemake --cores 2 benchmark`.

rule benchmark_stress:
    input:
        "src/sphtank/stress.py",
    output:
        csv="results/{profile}/benchmark/stress.csv",
        md="results/{profile}/benchmark/stress.md",
    params:
        solver=SOLVER_HASH,
    log:
        "results/{profile}/logs/benchmark_stress.log",
    benchmark:
        "results/{profile}/benchmarks/benchmark_stress.tsv"
    threads: 2
    script:
        "../scripts/benchmark_stress.py"


rule benchmark:
    input:
        f"results/{PROFILE}/benchmark/stress.csv",
