# The study: which profile, what each profile changes, and the case lists.
# A profile overrides scene values of every case (nested keys as in a scene file).
profile: paper            # paper | quick | smoke  (snakemake --config profile=quick)

profiles:
  paper:                  # the paper's resolution
    numerics: {dx: 0.01}
  quick:                  # half the paper's resolution: minutes per case
    numerics: {dx: 0.02}
  smoke:                  # coarse and short: a test of the workflow, not of the physics
    numerics: {dx: 0.04}
    run: {duration: 0.2}
    output: {snapshot_times: [0.0]}

# engine validation cases (config/cases/<name>.yaml)
engine_cases: [still_water, dam_break]
