name: still_water
description: still water, 0.6 m deep, in a 7 m tank (the case 2 tank without paddle
  or body)
tank:
  length: 7.0
  height: 0.9
water:
  depth: 0.6
  x_min: 0.0
  x_max: 7.0
numerics:
  dx: 0.02
  h_over_dx: 1.5
  sound_speed_coefficient: 10
  alpha: 0.01
  cfl: 0.2
  integrator: verlet
  relaxation_time: 4.0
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
run:
  duration: 5.0
output:
  every: 0.01
  snapshot_times:
  - 0.0
  - 5.0
  checkpoint_every: 2.0
  progress_every: 5
probes:
- name: p_0.1
  x: 3.5
  y: 0.1
- name: p_0.3
  x: 3.5
  y: 0.3
- name: p_0.5
  x: 3.5
  y: 0.5
gauges:
- name: G1
  x: 1.0
- name: G2
  x: 3.5
- name: G3
  x: 6.0
fluid:
  reference_density: 1000.0
  gravity: 9.81
  gamma: 7.0
bodies: []
moorings: []
