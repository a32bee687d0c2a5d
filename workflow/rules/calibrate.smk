# Wave calibration in the empty tank (the paper's validation case 2): one JSON per wave of config["waves"].

rule calibrate_waves:
    input:
        base=f"config/cases/{config['calibration']['base']}.yaml",
    output:
        "results/{profile}/calibration/{wave}.json",
    params:
        wave=lambda w: config["waves"][w.wave],
        x_target=lambda w: config["waves"][w.wave].get("x_target", config["calibration"]["x_target"]),
        numerics=lambda w: PLAN.profile_numerics(w.profile),
        overrides=config["calibration"].get("overrides", {}),
        skip_profiles=config["calibration"].get("skip_profiles", []),
        solver=SOLVER_HASH,
    log:
        "results/{profile}/logs/calibrate_waves/{wave}.log",
    benchmark:
        "results/{profile}/benchmarks/calibrate_waves/{wave}.tsv"
    threads: RUN_THREADS
    script:
        "../scripts/calibrate_waves.py"


rule calibrate:
    input:
        expand("results/{profile}/calibration/{wave}.json", profile=PROFILE, wave=list(config["waves"])),
