# Still water in the tank of validation case 2 (d = 0.6 m; tank 7 m long).
# The engine's first test: the pressure must stay hydrostatic, the surface level.
name: still_water
description: still water, 0.6 m deep, in a 7 m tank (the case 2 tank without paddle or body)
tank:
  length: 7.0      # m
  height: 0.9      # m, wall height (assumption: 0.3 m of freeboard)
water:
  depth: 0.6       # m (inferred for every case; docs/assumptions.md)
numerics:
  dx: 0.02         # m; the paper's resolution is 0.01
  h_over_dx: 1.5   # paper
  sound_speed_coefficient: 10   # assumption: c0 = 10 sqrt(g d) = 24.3 m/s keeps density variation < 1 %
  alpha: 0.01      # method.md Decisions: 0.01 for waves
  cfl: 0.2         # assumption (DualSPHysics default)
  integrator: verlet
run:
  duration: 5.0    # s
output:
  every: 0.01      # s
  snapshot_times: [0.0, 5.0]
probes:
  - {name: p_0.1, x: 3.5, y: 0.1}
  - {name: p_0.3, x: 3.5, y: 0.3}
  - {name: p_0.5, x: 3.5, y: 0.5}
gauges:
  - {name: G1, x: 1.0}
  - {name: G2, x: 3.5}
  - {name: G3, x: 6.0}
