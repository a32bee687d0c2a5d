# Empty wave tank of validation case 2: piston at x = 0.2 m, d = 0.6 m,
# T = 1.0 s, H = 0.046 m, damping zone about 1.5 L long at the downstream end.
name: wave_tank
description: empty tank, piston wavemaker, T = 1.0 s, H = 0.046 m, d = 0.6 m (case 2 without the body)
tank:
  length: 7.0      # m (assumption: body at 2.95 m, then 1.75 m of water before the zone)
  height: 0.9      # m (assumption)
water:
  depth: 0.6       # m
numerics:
  dx: 0.02
  h_over_dx: 1.5
  sound_speed_coefficient: 10
  alpha: 0.01
  cfl: 0.2
  integrator: verlet
wavemaker:
  type: piston
  x: 0.2           # m (paper)
  wave_height: 0.046
  wave_period: 1.0
  second_order: true
  ramp_periods: 2
damping:
  x_start: 4.7     # m: 1.5 L = 2.3 m before the end wall (paper: about 1.5 L)
  length: 2.3      # m
  strength: 10.0   # 1/s (DualSPHysics default redumax)
run:
  duration: 10.0
output:
  every: 0.02
  snapshot_times: []
gauges:
  - {name: x1.0, x: 1.0}
  - {name: x2.0, x: 2.0}
  - {name: x2.95, x: 2.95}
  - {name: x3.5, x: 3.5}
  - {name: x4.0, x: 4.0}
