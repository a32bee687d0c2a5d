# Dam break of Koshizuka & Oka (1996), the scaled set-up of config/reference/: a water
# column 1 m wide and 2 m high against the left wall of a 4 m tank.
name: dam_break
description: dam break, column 1 m x 2 m in a 4 m tank (Koshizuka & Oka 1996)
tank:
  length: 4.0      # m
  height: 3.0      # m (assumption: high enough that no water leaves the tank)
water:
  depth: 2.0       # m, column height
  x_min: 0.0
  x_max: 1.0       # m, column width
numerics:
  dx: 0.02
  h_over_dx: 1.5
  sound_speed_coefficient: 20  # assumption: c0 = 20 sqrt(2 g) = 88.6 m/s, > 10 x the surge speed
  alpha: 0.1                   # assumption: violent flow, the usual dam-break value
  cfl: 0.2
  integrator: verlet
  density_bound: 0.2           # guard (default 0.1): where the surge hits the right wall (t = 0.7 s) the
                               # corner particles compress by about v / c0 (water hammer): 8.3 % at
                               # dx = 0.02, past 10 % at dx = 0.01 (measured: the paper profile's run
                               # stopped on the default bound at 0.69 s)
run:
  duration: 1.0
output:
  every: 0.01
  snapshot_times: [0.0, 0.3, 0.6, 1.0]
gauges:
  - {name: column, x: 0.1}
