name: study_lf0.40_T2.0_d1_10cm_rho700_floating
description: 'parameter study: lf = 0.4 m, T = 2.0 s (lf/L = 0.09), d1 = 0.1 m, density
  700 kg/m3, floating'
tank:
  length: 18.56
  height: 0.9
water:
  depth: 0.6
  x_min: 0.2
  x_max: 18.56
numerics:
  dx: 0.02
  h_over_dx: 1.5
  sound_speed_coefficient: 10
  alpha: 0.01
  cfl: 0.2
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
  wave_period: 2.0
  second_order: true
  ramp_periods: 2
  absorption:
    enabled: true
    gain: frequency
    drift_periods: 4.0
    limit_acceleration: 2.0
    gauge_offset: 0.1
  stroke: 0.09832552122744874
  hinge_height: 0.0
  phase: 0.0
damping:
  x_start: 12.007
  length: 6.553
  strength: 10.0
run:
  duration: 28.0
output:
  every: 0.02
  snapshot_times:
  - 24.0
  - 24.5
  - 25.0
  - 25.5
  checkpoint_every: 2.0
  progress_every: 5
gauges:
- name: W1
  x: 0.8003
- name: Wm
  x: 1.978
- name: W2
  x: 2.9377
- name: W3
  x: 10.1423
- name: W4
  x: 11.4073
probes:
- name: P1
  x: 6.44
  y: 0.52
  body: box
- name: P2
  x: 6.54
  y: 0.52
  body: box
- name: P3
  x: 6.64
  y: 0.52
  body: box
- name: P4
  x: 6.44
  y: 0.33
  body: box
- name: P5
  x: 6.54
  y: 0.33
  body: box
- name: P6
  x: 6.64
  y: 0.33
  body: box
moorings:
- name: seaward
  body: box
  fairlead:
  - 6.34
  - 0.35
  angle: 120
  stiffness: 1000000.0
  pretension: auto
  damping: 0.0
- name: leeward
  body: box
  fairlead:
  - 6.74
  - 0.35
  angle: 60
  stiffness: 1000000.0
  pretension: auto
  damping: 0.0
bodies:
- name: box
  shape: rectangle
  center:
  - 6.54
  - 0.425
  width: 0.4
  height: 0.15
  motion: free
  density: 700
  dofs:
  - sway
  - heave
  - roll
fluid:
  reference_density: 1000.0
  gravity: 9.81
  gamma: 7.0
