name: study_lf0.63_T1.0_d1_10cm_rho550_floating
description: 'parameter study: lf = 0.63 m, T = 1.0 s (lf/L = 0.41), d1 = 0.1 m, density
  550.0 kg/m3, floating'
tank:
  length: 7.96
  height: 0.9
water:
  depth: 0.6
  x_min: 0.2
  x_max: 7.96
numerics:
  dx: 0.01
  h_over_dx: 1.5
  sound_speed_coefficient: 10
  alpha: 0.01
  cfl: 0.201
  integrator: verlet
  verlet_reset_every: 40
  xsph_epsilon: 0.0
  density_diffusion: 0.0
  particle_mass: hydrostatic
  negative_pressure: near_boundaries
  boundary_correction:
    form: mean_hydrostatic
    beta: 0.8
    free_bodies: false
  cells_per_support: 2
  density_bound: 0.1
  sound_speed_depth: 0.6
wavemaker:
  type: piston
  x: 0.2
  wave_height: 0.08
  wave_period: 1.0
  second_order: true
  ramp_periods: 2
  absorption:
    enabled: true
    gain: frequency
    drift_periods: 4.0
    limit_acceleration: 2.0
    gauge_offset: 0.05
  stroke: 0.051702388728969456
  hinge_height: 0.0
  phase: 0.0
damping:
  x_start: 5.63
  length: 2.33
  strength: 10.0
run:
  duration: 16.0
output:
  every: 0.02
  snapshot_times: []
  checkpoint_every: 2.0
  progress_every: 5
gauges:
- name: W1
  x: 0.8004
- name: Wm
  x: 1.2157
- name: W2
  x: 1.5542
- name: W3
  x: 4.5838
- name: W4
  x: 5.0299
probes:
- name: P1
  x: 2.9115
  y: 0.51
  body: box
- name: P2
  x: 3.069
  y: 0.51
  body: box
- name: P3
  x: 3.2265
  y: 0.51
  body: box
- name: P4
  x: 2.9115
  y: 0.34
  body: box
- name: P5
  x: 3.069
  y: 0.34
  body: box
- name: P6
  x: 3.2265
  y: 0.34
  body: box
moorings:
- name: seaward
  body: box
  fairlead:
  - 2.754
  - 0.35
  angle: 120
  stiffness: 1000000.0
  pretension: auto
  damping: 0.0
- name: leeward
  body: box
  fairlead:
  - 3.384
  - 0.35
  angle: 60
  stiffness: 1000000.0
  pretension: auto
  damping: 0.0
bodies:
- name: box
  shape: rectangle
  center:
  - 3.069
  - 0.425
  width: 0.63
  height: 0.15
  motion: free
  density: 550.0
  dofs:
  - sway
  - heave
  - roll
fluid:
  reference_density: 1000.0
  gravity: 9.81
  gamma: 7.0
