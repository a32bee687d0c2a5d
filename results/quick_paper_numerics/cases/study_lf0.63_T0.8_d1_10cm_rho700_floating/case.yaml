name: study_lf0.63_T0.8_d1_10cm_rho700_floating
description: 'parameter study: lf = 0.63 m, T = 0.8 s (lf/L = 0.63), d1 = 0.1 m, density
  700 kg/m3, floating'
tank:
  length: 5.88
  height: 0.9
water:
  depth: 0.6
  x_min: 0.2
  x_max: 5.88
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
  wave_period: 0.8
  second_order: true
  ramp_periods: 2
  absorption:
    enabled: true
    gain: frequency
    drift_periods: 4.0
    limit_acceleration: 2.0
    gauge_offset: 0.1
  stroke: 0.09023555408497352
  hinge_height: 0.0
  phase: 0.0
damping:
  x_start: 4.366
  length: 1.514
  strength: 10.0
run:
  duration: 14.4
output:
  every: 0.02
  snapshot_times:
  - 12.8
  - 13.0
  - 13.2
  - 13.4
  checkpoint_every: 2.0
  progress_every: 5
gauges:
- name: W1
  x: 0.8003
- name: Wm
  x: 1.0698
- name: W2
  x: 1.2894
- name: W3
  x: 3.4766
- name: W4
  x: 3.7661
probes:
- name: P1
  x: 2.2255
  y: 0.52
  body: box
- name: P2
  x: 2.383
  y: 0.52
  body: box
- name: P3
  x: 2.5405
  y: 0.52
  body: box
- name: P4
  x: 2.2255
  y: 0.33
  body: box
- name: P5
  x: 2.383
  y: 0.33
  body: box
- name: P6
  x: 2.5405
  y: 0.33
  body: box
moorings:
- name: seaward
  body: box
  fairlead:
  - 2.068
  - 0.35
  angle: 120
  stiffness: 1000000.0
  pretension: auto
  damping: 0.0
- name: leeward
  body: box
  fairlead:
  - 2.698
  - 0.35
  angle: 60
  stiffness: 1000000.0
  pretension: auto
  damping: 0.0
bodies:
- name: box
  shape: rectangle
  center:
  - 2.383
  - 0.425
  width: 0.63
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
