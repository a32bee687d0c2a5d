# Validation case 2 (Peng et al. 2013, the moored submerged box): the RMSE table (the
# paper's Table 2) and Figs. 6-9.  The experimental series, when a user has them, go in
# config/reference/peng2013/series.csv (format: sphtank.analysis.case2); without it the
# table's RMSE column is NaN, "experimental series not available".


rule table_case2_rmse:
    input:
        unpack(case2_inputs),
    output:
        csv="results/{profile}/tables/case2_rmse.csv",
        md="results/{profile}/tables/case2_rmse.md",
    params:
        window=config["case2"]["window"],
        reference_dir=str(CASE2_REFERENCE),
    log:
        "results/{profile}/logs/table_case2_rmse.log",
    script:
        "../scripts/table_case2_rmse.py"


rule fig06_case2_elevations:
    input:
        unpack(case2_inputs),
    output:
        "results/{profile}/figures/fig06_case2_elevations.png",
    params:
        window=config["case2"]["window"],
        reference_dir=str(CASE2_REFERENCE),
        figure="fig06_case2_elevations",
    log:
        "results/{profile}/logs/fig06_case2_elevations.log",
    script:
        "../scripts/fig_case2.py"


rule fig07_case2_spectra:
    input:
        unpack(case2_inputs),
    output:
        "results/{profile}/figures/fig07_case2_spectra.png",
    params:
        window=config["case2"]["window"],
        reference_dir=str(CASE2_REFERENCE),
        figure="fig07_case2_spectra",
    log:
        "results/{profile}/logs/fig07_case2_spectra.log",
    script:
        "../scripts/fig_case2.py"


rule fig08_case2_motions:
    input:
        unpack(case2_inputs),
    output:
        "results/{profile}/figures/fig08_case2_motions.png",
    params:
        window=config["case2"]["window"],
        reference_dir=str(CASE2_REFERENCE),
        figure="fig08_case2_motions",
    log:
        "results/{profile}/logs/fig08_case2_motions.log",
    script:
        "../scripts/fig_case2.py"


rule fig09_case2_tensions:
    input:
        unpack(case2_inputs),
    output:
        "results/{profile}/figures/fig09_case2_tensions.png",
    params:
        window=config["case2"]["window"],
        reference_dir=str(CASE2_REFERENCE),
        figure="fig09_case2_tensions",
    log:
        "results/{profile}/logs/fig09_case2_tensions.log",
    script:
        "../scripts/fig_case2.py"
