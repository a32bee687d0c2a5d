# Validation case 2 (paper Sec. 4.2): the submerged, moored box of Peng et al.
# (2013), 0.40 m x 0.15 m, its top face d1 = 0.102 m below the still water level, held by a
# seaward and a leeward line at 60 degrees from the bed.  The stroke comes from the wave
# calibration (results/<profile>/calibration/case2.json) when the workflow writes the case.
name: peng2013
description: moored submerged box 0.40 m x 0.15 m, d1 = 0.102 m, T = 1.0 s, H = 0.046 m (case 2)
tank:
  length: 8.0      # m: ASSUMPTION; 48222 particles at dx = 0.01 (paper) fit about 7.8 m of water
  height: 0.9      # m (assumption)
water:
  depth: 0.6       # m (inferred from the centroid, the height and d1; docs/assumptions.md)
numerics:
  dx: 0.02
  h_over_dx: 1.5
  sound_speed_coefficient: 10
  alpha: 0.01
  cfl: 0.2
  integrator: symplectic  # the moored body rings on its stiff lines and Verlet (7.4-7.5) feeds the
                          # ringing: 72-77 N/m of tension noise in 2 of 3 runs at dx = 0.02, 5 N/m with this
                          # (docs/method.md 7; tests/unit/test_body_integration.py)
wavemaker:
  type: piston
  x: 0.2           # m (paper)
  wave_height: 0.046
  wave_period: 1.0
  second_order: true
  ramp_periods: 2
  absorption: {enabled: true}   # assumption: as in case 1 (the paper's wavemaker absorbs)
damping:
  x_start: 5.4     # m: 0.6 m behind gauge W4 (assumption)
  length: 2.6      # m: about 1.5 L + the rest of the tank (paper: about 1.5 L)
  strength: 10.0
bodies:
  - name: box
    center: [2.95, 0.423]   # m (paper): top face at 0.498 = 0.6 - 0.102
    width: 0.40
    height: 0.15
    motion: free
    mass: 42.0              # kg/m (paper; density 700)
    inertia: 0.64           # kg m2/m about the centre of gravity (paper)
moorings:                   # the paper's light springs at the bottom corners, 60 degrees from the bed
  - {name: seaward, body: box, fairlead: [2.75, 0.348], angle: 120, stiffness: 1.0e+6}
  - {name: leeward, body: box, fairlead: [3.15, 0.348], angle: 60, stiffness: 1.0e+6}
run:
  duration: 20.0   # s (paper)
output:
  every: 0.01
  snapshot_times: []
# gauges (paper): W1, W2 1.95 m and 1.2 m seaward of the seaward face (x = 2.75 m),
# W3, W4 1.2 m and 1.65 m leeward of the leeward face (x = 3.15 m)
gauges:
  - {name: W1, x: 0.80}
  - {name: W2, x: 1.55}
  - {name: W3, x: 4.35}
  - {name: W4, x: 4.80}
