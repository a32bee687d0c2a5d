# Validation case 3: the 2D ship section of Sundsdal et al. (2025), free in sway, heave and
# roll on horizontal springs, in regular waves from a flap (config/reference/sundsdal2025/:
# the flume, the section, the rig and the measurements).  This file is their run 3101_3
# (T = 0.897 s, H = 0.024 m), the flap driven by Biesel's flap stroke for the incident wave
# the empty flume measured at the model's centre (2 x 12.2 mm).  The stroke the laboratory
# logged (0.0073 m amplitude, 1.5 m above the hinge) would give H/S = 2.78 at the still
# water level, above the bound of 2 that linear theory sets for any flap: it is not the
# flap's stroke at that height as stated, and is not used (`stroke` with `stroke_height`
# would take it).  x is the laboratory's: from the flap's rest face, which is the tank's
# left end (a paddle at x = 0 closes the tank, as the flume's flap does).
name: sundsdal2025
description: 2D section 0.40 m x 0.256 m, draft 0.20 m, rounded bilges, free in 3 dof on springs; T = 0.897 s, H = 0.0244 m (run 3101_3)
tank:
  length: 11.2     # m: ASSUMPTION, the damping zone from 9.1 m replaces the laboratory's beach
                   # (13.0 m from the flap); the measurement windows end before its reflection returns
  height: 1.3      # m: 0.3 m of freeboard (assumption)
water:
  depth: 1.0       # m (laboratory)
numerics:
  dx: 0.02         # m: a plumbing resolution; the 0.024 m waves need dx <= 0.01 (H over 2 dx)
  h_over_dx: 2.5
  sound_speed_coefficient: 10
  alpha: 0.001
  cfl: 0.2
  integrator: symplectic
  density_diffusion: 0.1
  body_particles: outline   # the bilges' arcs as drawn
wavemaker:
  type: flap
  x: 0.0           # m: the flap's rest face, the tank's end (the laboratory's origin)
  hinge_height: 0.1            # m above the bed (laboratory)
  wave_height: 0.0244          # m: twice the incident amplitude measured at the model's centre
  wave_period: 0.897227        # s: measured (empty-flume run 1101_1)
  second_order: false          # (a flap makes first-order waves here)
  ramp_periods: 5.0            # the laboratory's linear ramp over 5 periods (measured 4.96)
  ramp_shape: linear
damping:
  x_start: 9.1     # m: 0.6 m behind the last probe (assumption, as in case 2)
  length: 2.1      # m: 1.7 L (to the end wall; 11.2 m fills whole dx of 0.04 to 0.005 m)
  strength: 10.0
bodies:
  - name: section
    shape: rectangle
    center: [7.0, 0.928]       # m: the model's centre 7.0 m from the flap; keel at 0.8 m (draft 0.20 m)
    width: 0.40                # m (laboratory beam)
    height: 0.256              # m (laboratory depth)
    corner_radius: 0.0512      # m: the two rounded bilges
    rounded_corners: [bottom_left, bottom_right]
    motion: free
    mass: 79.86                # kg/m: 46.8 kg over the 0.586 m model (it floats about 2.5 mm deep)
    inertia: 1.656             # kg m2/m about the centre of gravity (radius of gyration 0.144 m)
    center_of_gravity: [7.0, 0.906]   # m: KG = 0.106 m above the keel (measured)
    rig:                       # series B: two horizontal springs through the centre of gravity
      sway: {stiffness: 101.9, damping: 14.85}   # N/m and N s/m per m (59.72 N/m, 8.70 N s/m over 0.586 m)
      extra_mass: {sway: 0.517}                   # kg/m: the guide blocks and plate, sway only
run:
  duration: 27.2   # s: the laboratory's window ends 27.10 s after the ramp's start
output:
  every: 0.01
  snapshot_times: []
# probes of the laboratory (WP1-WP4, WP6; WP5 at the model's centre is removed with the model)
gauges:
  - {name: WP1, x: 3.00}
  - {name: WP2, x: 4.95}
  - {name: WP3, x: 5.20}
  - {name: WP4, x: 5.50}
  - {name: WP6, x: 8.50}
