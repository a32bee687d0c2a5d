name: fixed_box
description: fixed surface-piercing box 0.63 m x 0.15 m, draft 0.075 m, T = 1.0 s,
  H = 0.04 m (case 1)
tank:
  length: 5.44
  height: 0.9
water:
  depth: 0.6
  x_min: 0.2
  x_max: 5.44
numerics:
  dx: 0.02
  h_over_dx: 1.5
  sound_speed_coefficient: 10
  alpha: 0.01
  cfl: 0.2
  integrator: symplectic
  density_diffusion: 0.1
  verlet_reset_every: 40
  xsph_epsilon: 0.0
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
  wave_height: 0.04
  wave_period: 1.0
  second_order: true
  ramp_periods: 2
  absorption:
    enabled: true
    controller: resonant
    gain: frequency
    drift_periods: 4.0
    limit_acceleration: 2.0
    bandwidth: 0.3
    filter_order: 1
    filter_cutoff: 12.0
    gauge_offset: 0.1
    gauge_width: 0.03
  stroke: 0.024351215180973346
  hinge_height: 0.0
  phase: 0.0
damping:
  x_start: 3.13
  length: 2.31
  strength: 10.0
bodies:
- name: box
  center:
  - 2.515
  - 0.6
  width: 0.63
  height: 0.15
  motion: fixed
  shape: rectangle
  dofs:
  - sway
  - heave
  - roll
run:
  duration: 20.0
output:
  every: 0.01
  snapshot_times: []
  probe_correction: hydrostatic
  checkpoint_every: 2.0
  progress_every: 5
probes:
- name: P1
  x: 2.2
  y: 0.6
  body: box
- name: P2
  x: 2.2
  y: 0.562
  body: box
- name: P3
  x: 2.2
  y: 0.525
  body: box
- name: P4
  x: 2.357
  y: 0.525
  body: box
- name: P5
  x: 2.515
  y: 0.525
  body: box
- name: P6
  x: 2.673
  y: 0.525
  body: box
- name: P7
  x: 2.83
  y: 0.525
  body: box
- name: P8
  x: 2.83
  y: 0.562
  body: box
- name: P9
  x: 2.83
  y: 0.6
  body: box
gauges:
- name: U1
  x: 1.0
- name: U2
  x: 1.385
- name: U3
  x: 1.7
- name: F1
  x: 1.4
- name: F2
  x: 1.5
- name: F3
  x: 1.6
- name: F4
  x: 1.7
- name: F5
  x: 1.8
- name: F6
  x: 1.9
- name: F7
  x: 2.0
- name: F8
  x: 2.1
- name: T1
  x: 3.0
fluid:
  reference_density: 1000.0
  gravity: 9.81
  gamma: 7.0
moorings: []
