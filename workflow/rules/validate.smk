# Validation case 1 (fixed box): the comparison with Mei & Black as a table and Fig. 3.

rule table_fixed_box_pressure:
    input:
        run="results/{profile}/cases/fixed_box/run.nc",
        case="results/{profile}/cases/fixed_box/case.yaml",
    output:
        csv="results/{profile}/tables/fixed_box_pressure.csv",
        md="results/{profile}/tables/fixed_box_pressure.md",
    params:
        window=config["fixed_box"]["window"],
        face_gauges=config["fixed_box"].get("face_gauges", []),
        face_decay=fixed_box_face_decay,
    log:
        "results/{profile}/logs/table_fixed_box_pressure.log",
    script:
        "../scripts/table_fixed_box_pressure.py"


rule fig03_fixed_box_pressure:
    input:
        run="results/{profile}/cases/fixed_box/run.nc",
        case="results/{profile}/cases/fixed_box/case.yaml",
    output:
        "results/{profile}/figures/fig03_fixed_box_pressure.png",
    params:
        window=config["fixed_box"]["window"],
        face_gauges=config["fixed_box"].get("face_gauges", []),
        face_decay=fixed_box_face_decay,
    log:
        "results/{profile}/logs/fig03_fixed_box_pressure.log",
    script:
        "../scripts/fig03_fixed_box_pressure.py"
