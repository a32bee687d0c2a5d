name: dam_break
description: dam break, column 1 m x 2 m in a 4 m tank (Koshizuka & Oka 1996)
tank:
  length: 4.0
  height: 3.0
water:
  depth: 2.0
  x_min: 0.0
  x_max: 1.0
numerics:
  dx: 0.02
  h_over_dx: 1.5
  sound_speed_coefficient: 20
  alpha: 0.1
  cfl: 0.2
  integrator: verlet
  density_bound: 0.2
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
  sound_speed_depth: 2.0
run:
  duration: 1.0
output:
  every: 0.01
  snapshot_times:
  - 0.0
  - 0.3
  - 0.6
  - 1.0
  checkpoint_every: 2.0
  progress_every: 5
gauges:
- name: column
  x: 0.1
fluid:
  reference_density: 1000.0
  gravity: 9.81
  gamma: 7.0
bodies: []
moorings: []
probes: []
