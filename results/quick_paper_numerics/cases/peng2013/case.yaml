name: peng2013
description: moored submerged box 0.40 m x 0.15 m, d1 = 0.102 m, T = 1.0 s, H = 0.046
  m (case 2)
tank:
  length: 8.0
  height: 0.9
water:
  depth: 0.6
  x_min: 0.2
  x_max: 8.0
numerics:
  dx: 0.02
  h_over_dx: 1.5
  sound_speed_coefficient: 10
  alpha: 0.01
  cfl: 0.2
  integrator: symplectic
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
  wave_height: 0.046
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
  stroke: 0.028292836267464747
  hinge_height: 0.0
  phase: 0.0
damping:
  x_start: 5.4
  length: 2.6
  strength: 10.0
bodies:
- name: box
  center:
  - 2.95
  - 0.423
  width: 0.4
  height: 0.15
  motion: free
  mass: 42.0
  inertia: 0.64
  shape: rectangle
  dofs:
  - sway
  - heave
  - roll
moorings:
- name: seaward
  body: box
  fairlead:
  - 2.75
  - 0.348
  angle: 120
  stiffness: 1000000.0
  pretension: auto
  damping: 0.0
- name: leeward
  body: box
  fairlead:
  - 3.15
  - 0.348
  angle: 60
  stiffness: 1000000.0
  pretension: auto
  damping: 0.0
run:
  duration: 20.0
output:
  every: 0.01
  snapshot_times: []
  checkpoint_every: 2.0
  progress_every: 5
gauges:
- name: W1
  x: 0.8
- name: W2
  x: 1.55
- name: W3
  x: 4.35
- name: W4
  x: 4.8
fluid:
  reference_density: 1000.0
  gravity: 9.81
  gamma: 7.0
probes: []
