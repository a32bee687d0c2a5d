# sphtank workflow: the whole study as one DAG.  Thin on purpose: config + rule files.
#   snakemake --cores 2                          # paper profile (dx = 0.01 m)
#   snakemake --cores 2 --config profile=quick   # dx = 0.02 m
import yaml
from snakemake.utils import validate
from sphtank.scenes import schema_errors

configfile: "config/config.yaml"
# each bad value named by its key (Snakemake's own message names neither), then the defaults
with open("workflow/schemas/config.schema.yaml") as _f:
    _problems = schema_errors(config, yaml.safe_load(_f), root="config")
if _problems:
    raise ValueError("config/config.yaml (with any --configfile/--config) is invalid:\n  " + "\n  ".join(_problems))
validate(config, "workflow/schemas/config.schema.yaml")

include: "workflow/rules/common.smk"
include: "workflow/rules/engine.smk"
include: "workflow/rules/calibrate.smk"
include: "workflow/rules/validate.smk"
include: "workflow/rules/case2.smk"
include: "workflow/rules/study.smk"
include: "workflow/rules/benchmark.smk"
include: "workflow/rules/sundsdal.smk"
include: "workflow/rules/report.smk"

# (every scene this profile will write is validated before any job runs: common.smk)


rule all:
    input:
        expand("results/{profile}/cases/{case}/run.nc", profile=PROFILE, case=list(config["engine_cases"])),
        *([f"results/{PROFILE}/tables/dam_break_front.csv", f"results/{PROFILE}/figures/fig_dam_break_front.png"]
          if "dam_break" in config["engine_cases"] else []),
        *([f"results/{PROFILE}/tables/still_water_hydrostatics.csv"] if "still_water" in config["engine_cases"] else []),
        expand("results/{profile}/cases/{case}/analysis.nc", profile=PROFILE, case=["fixed_box", "peng2013"]),
        f"results/{PROFILE}/tables/fixed_box_pressure.csv",
        f"results/{PROFILE}/figures/fig03_fixed_box_pressure.png",
        f"results/{PROFILE}/tables/case2_rmse.csv",
        expand("results/{profile}/figures/{fig}.png", profile=PROFILE,
               fig=["fig06_case2_elevations", "fig07_case2_spectra", "fig08_case2_motions",
                    "fig09_case2_tensions"]),
        rules.study.input,
        *([f"results/{PROFILE}/tables/numerics_comparison.csv"] if PLAN.paper_numerics_profile(PROFILE) else []),
        f"results/{PROFILE}/REPORT.md",
