# Validation case 3 (Sundsdal et al. 2025, a ship section free in 3 dof on springs): the body
# runs of config sundsdal2025 and their empty-flume runs (write_case and run_case build them,
# sphtank.reproduction.plan says what each is), a table and a figure against the laboratory.
# Not part of `all`: at dx = 0.01 a run takes about 16 h on 2 cores.
#   snakemake --cores 2 validate_sundsdal


def sundsdal_inputs(w):
    return {"case": f"results/{w.profile}/cases/{PLAN.sundsdal_pairs[0][0]}/case.yaml",
            "body": [f"results/{w.profile}/cases/{b}/run.nc" for b, _, _ in PLAN.sundsdal_pairs],
            "empty": [f"results/{w.profile}/cases/{e}/run.nc" for _, e, _ in PLAN.sundsdal_pairs]}


rule table_sundsdal:
    input:
        unpack(sundsdal_inputs),
    output:
        csv="results/{profile}/tables/sundsdal.csv",
        md="results/{profile}/tables/sundsdal.md",
        figure="results/{profile}/figures/fig_sundsdal_raos.png",
    params:
        runs=[r for _, _, r in PLAN.sundsdal_pairs],
        reference_dir=config["sundsdal2025"]["reference"] if "sundsdal2025" in config else "",
    log:
        "results/{profile}/logs/table_sundsdal.log",
    script:
        "../scripts/table_sundsdal.py"


rule validate_sundsdal:
    input:
        f"results/{PROFILE}/tables/sundsdal.csv",
        f"results/{PROFILE}/figures/fig_sundsdal_raos.png",
