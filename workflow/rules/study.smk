# The parameter study (paper Sec. 5): every case from config["study"] (common.smk
# STUDY_CASES), analysed one by one, gathered into one dataset per study, then Tables 4-6,
# the length and density tables, conclusions.md and Figs. 10-17.

# the validation cases' analysis.nc holds the noise spectra of their raw signals over the
# windows of their tables
VALIDATION_WINDOWS = {"fixed_box": config["fixed_box"]["window"], "peng2013": config["case2"]["window"]}


rule analyse_case:
    input:
        run="results/{profile}/cases/{case}/run.nc",
        case="results/{profile}/cases/{case}/case.yaml",
    output:
        "results/{profile}/cases/{case}/analysis.nc",
    params:
        fixed_theory=lambda w: w.case in STUDY_CASES and STUDY_CASES[w.case].structure == "fixed",
        window=lambda w: None if w.case in STUDY_CASES else VALIDATION_WINDOWS[w.case],
    log:
        "results/{profile}/logs/analyse_case/{case}.log",
    script:
        "../scripts/analyse_case.py"


rule collect_study:
    input:
        runs=lambda w: study_runs(w.study, w.profile),
        analyses=lambda w: study_analyses(w.study, w.profile),
    output:
        "results/{profile}/studies/{study}.nc",
    params:
        coords=lambda w: [coords for coords, _ in STUDY_MEMBERS[w.study]],
        dims=lambda w: list(STUDY_MEMBERS[w.study][0][0])[:1] + (["structure"] if w.study == "immersion" else []),
    wildcard_constraints:
        study="immersion|length|density",
    log:
        "results/{profile}/logs/collect_study/{study}.log",
    script:
        "../scripts/collect_study.py"


STUDY_TABLES = {  # table -> the studies it reads
    "table4_floating_immersion": ["immersion"],
    "table5_energy_flux": ["immersion"],
    "table6_fixed_vs_floating": ["immersion"],
    "table_length_study": ["length"],
    "table_density_study": ["density"],
}
STUDY_TABLE_FUNCTION = {"table4_floating_immersion": "table4", "table5_energy_flux": "table5",
                        "table6_fixed_vs_floating": "table6", "table_length_study": "table_length",
                        "table_density_study": "table_density"}


rule table_study:
    input:
        unpack(lambda w: {s: f"results/{w.profile}/studies/{s}.nc" for s in STUDY_TABLES[w.table]}),
    output:
        csv="results/{profile}/tables/{table}.csv",
        md="results/{profile}/tables/{table}.md",
    params:
        table=lambda w: STUDY_TABLE_FUNCTION[w.table],
    wildcard_constraints:
        table="|".join(STUDY_TABLES),
    log:
        "results/{profile}/logs/table_study/{table}.log",
    script:
        "../scripts/table_study.py"


# The run-to-run spread: the cases of config spread rerun with each replica's change.
rule write_replica:
    input:
        base="results/{profile}/cases/{case}/case.yaml",
    output:
        "results/{profile}/spread/{case}/{replica}/case.yaml",
    params:
        overrides=lambda w: replica_overrides(w.replica, w.profile),
    wildcard_constraints:
        case="[^/]+",
        replica="[^/]+",
    log:
        "results/{profile}/logs/write_replica/{case}/{replica}.log",
    script:
        "../scripts/write_case.py"


rule run_replica:
    input:
        case="results/{profile}/spread/{case}/{replica}/case.yaml",
    output:
        run="results/{profile}/spread/{case}/{replica}/run.nc",
    params:
        solver=SOLVER_HASH,
    wildcard_constraints:
        case="[^/]+",
        replica="[^/]+",
    log:
        "results/{profile}/logs/run_replica/{case}/{replica}.log",
    benchmark:
        "results/{profile}/benchmarks/run_replica/{case}/{replica}.tsv"
    threads: RUN_THREADS
    script:
        "../scripts/run_case.py"


rule analyse_replica:
    input:
        run="results/{profile}/spread/{case}/{replica}/run.nc",
        case="results/{profile}/spread/{case}/{replica}/case.yaml",
    output:
        "results/{profile}/spread/{case}/{replica}/analysis.nc",
    params:
        fixed_theory=lambda w: STUDY_CASES[w.case].structure == "fixed",
        window=None,
    wildcard_constraints:
        case="[^/]+",
        replica="[^/]+",
    log:
        "results/{profile}/logs/analyse_replica/{case}/{replica}.log",
    script:
        "../scripts/analyse_case.py"


rule table_run_to_run_spread:
    input:
        lambda w: [path for _, _, path in spread_runs(w.profile)],
    output:
        csv="results/{profile}/tables/run_to_run_spread.csv",
        md="results/{profile}/tables/run_to_run_spread.md",
    params:
        runs=lambda w: spread_runs(w.profile),
        replicas=lambda w: PLAN.replicas(w.profile),
    log:
        "results/{profile}/logs/table_run_to_run_spread.log",
    script:
        "../scripts/table_spread.py"


def conclusions_inputs(w):
    out = {s: f"results/{w.profile}/studies/{s}.nc" for s in ("immersion", "length", "density")}
    if spread_cases(w.profile):
        out["spread"] = f"results/{w.profile}/tables/run_to_run_spread.csv"
    return out


rule write_conclusions:
    input:
        unpack(conclusions_inputs),
    output:
        md="results/{profile}/conclusions.md",
    params:
        table="conclusions",
    log:
        "results/{profile}/logs/write_conclusions.log",
    script:
        "../scripts/table_study.py"


STUDY_FIGURES = {  # figure -> (study, the snapshot cases it reads: parameter values)
    "fig10_immersion_elevations": ("immersion", None),
    "fig11_immersion_motions": ("immersion", None),
    "fig12_length_reflection_transmission": ("length", None),
    "fig13_velocity_fields": ("length", [0.09, 0.41, 0.63]),
    "fig14_density_elevations": ("density", None),
    "fig15_density_motions": ("density", None),
    "fig16_pressure_fields": ("density", [700.0, 400.0]),
    "fig17_pressure_series": ("density", None),
}


rule fig_study:
    input:
        study=lambda w: f"results/{w.profile}/studies/{STUDY_FIGURES[w.figure][0]}.nc",
        fields=lambda w: [f"results/{w.profile}/cases/{c}/fields.nc" for c in figure_snapshot_cases(w.figure)],
    output:
        "results/{profile}/figures/{figure}.png",
    params:
        figure=lambda w: w.figure,
        fields_cases=lambda w: figure_snapshot_cases(w.figure),
    wildcard_constraints:
        figure="|".join(STUDY_FIGURES),
    log:
        "results/{profile}/logs/fig_study/{figure}.log",
    script:
        "../scripts/fig_study.py"


rule spread:
    input:
        [f"results/{PROFILE}/tables/run_to_run_spread.csv"] if spread_cases(PROFILE) else [],


rule study:
    input:
        expand("results/{profile}/tables/{table}.csv", profile=PROFILE, table=list(STUDY_TABLES)),
        f"results/{PROFILE}/conclusions.md",
        expand("results/{profile}/figures/{figure}.png", profile=PROFILE, figure=list(STUDY_FIGURES)),
