# Base scene of the parameter study (paper Sec. 5): the tank,
# the numerics and the wave every study case shares.  The workflow fills in, per case,
# the body (length, immersion d1, density, floating or fixed), its lines, the gauges
# (which scale with L), the tank length, the damping zone and the duration
# (sphtank.reproduction.cases); the stroke comes from the wave calibration.
name: study_body
description: parameter-study base scene (body, gauges, tank length and duration set per case)
tank:
  length: 8.0      # m: replaced per case (gauges and damping zone scale with L)
  height: 0.9      # m (assumption, as in case 2)
water:
  depth: 0.6       # m (paper, Fig. 13 caption)
numerics:
  dx: 0.02
  h_over_dx: 1.5
  sound_speed_coefficient: 10
  alpha: 0.01
  cfl: 0.2
  integrator: symplectic  # as case 2: Verlet feeds the moored body's ringing on its lines; the study's
                          # fixed bodies run the same scheme so that Table 6 compares like with like
wavemaker:
  type: piston
  x: 0.2           # m (as in case 2)
  wave_height: 0.08  # m (paper)
  wave_period: 1.0   # s: replaced per case
  second_order: true
  ramp_periods: 2
  absorption: {enabled: true}   # assumption: as in cases 1 and 2
damping:
  x_start: 5.4     # m: replaced per case
  length: 2.6      # m: replaced per case
  strength: 10.0   # 1/s (as in case 2)
run:
  duration: 20.0   # s: replaced per case
output:
  every: 0.02      # s (assumption: 50 samples per period at T = 1 s)
  snapshot_times: []
