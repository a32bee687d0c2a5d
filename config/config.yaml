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
    run: {duration: 1.2}
    output: {snapshot_times: [0.0]}
  # (the smoke profile's 1.2 s hold no steady waves: its fixed-box table and figure test
  #  the plumbing only, with the window below clipped to the last period of the run)

# engine validation cases (config/cases/<name>.yaml)
engine_cases: [still_water, dam_break]

# waves calibrated in the empty tank: the stroke that gives H at calibration.x_target
waves:
  case1: {period: 1.0, height: 0.04, x_target: 2.515}  # validation case 1: at the box centre (H assumed)
  case2: {period: 1.0, height: 0.046}      # validation case 2 (Peng et al. 2013)
  study_T0.8: {period: 0.8, height: 0.08}  # parameter study, lf/L = 0.63
  study_T1.0: {period: 1.0, height: 0.08}  # parameter study, lf/L = 0.41 (and the immersion study)
  study_T2.0: {period: 2.0, height: 0.08}  # parameter study, lf/L = 0.09
calibration:
  base: wave_tank    # empty-tank scene under config/cases/ (piston at 0.2 m)
  x_target: 2.95     # m: the body's centroid in case 2 (NOTES.md); assumed for the study too
                     # (a wave's own x_target replaces it)
  first_guess_from: quick   # start from the quick profile's stroke where it exists (fewer runs;
                            # the result is still converged at the profile's own dx)

# structure cases whose paddle stroke comes from a calibration: case -> wave above
calibrated_cases:
  fixed_box: case1
  peng2013: case2

# validation case 1: steady periods used for the comparison (s); a run shorter than the
# window uses its last period instead (and says so in the table)
fixed_box:
  window: [8.0, 20.0]

# validation case 2 (peng2013): steady periods of the RMSE table and the spectra (s)
case2:
  window: [8.0, 20.0]
