# Validation case 1 (paper Sec. 4.1): a fixed, semi-immersed box, 0.63 m wide and
# 0.15 m high, its front face 2.0 m from the wavemaker and its back face 0.3 m from the
# damping zone; depth 0.6 m; the nine pressure probes of Table 1 on its surface.
name: fixed_box
description: fixed surface-piercing box 0.63 m x 0.15 m, draft 0.075 m, T = 1.0 s, H = 0.04 m (case 1)
tank:
  length: 5.44     # m: paddle 0.2 + 2.0 + box 0.63 + 0.3 + damping 2.31 (inferred: about 5.4 m)
  height: 0.9      # m (assumption)
water:
  depth: 0.6       # m (inferred from the paper; docs/assumptions.md)
numerics:
  dx: 0.02
  h_over_dx: 1.5
  sound_speed_coefficient: 10
  alpha: 0.01
  cfl: 0.2
  integrator: symplectic  # as cases 2 and the study, whose waves share the calibration's numerics
  density_diffusion: 0.1  # ASSUMPTION, not in the paper (delta-SPH): at dx = 0.02 it turns the
                          # box-bottom pressure noise of +-2000 Pa into a +-400 Pa acoustic ringing
                          # and brings probe 6 from 1.24 to 0.99 of Mei & Black (docs/assumptions.md)
wavemaker:
  type: piston
  x: 0.2           # m (assumption: as in case 2)
  wave_height: 0.04   # m: ASSUMPTION, the paper does not give H for case 1 (small steepness)
  wave_period: 1.0    # s: inferred (lf/L = 0.41 as in the study)
  second_order: true
  ramp_periods: 2
  absorption: {enabled: true}   # the paper's "active absorbing wavemaker"
damping:
  x_start: 3.13    # m: 0.3 m behind the box's back face (paper)
  length: 2.31     # m: 1.5 L (assumption, as in case 2)
  strength: 10.0
bodies:
  - {name: box, center: [2.515, 0.6], width: 0.63, height: 0.15, motion: fixed}
run:
  duration: 20.0   # s (paper)
output:
  every: 0.01
  snapshot_times: []
  probe_correction: hydrostatic  # each neighbour's pressure carried to the probe's height (method.md
                                 # 5.3 at a point): P2 and P8, 0.038 m below the still water level,
                                 # see the surface in troughs within their 2h; plain Shepard reads
                                 # them at 0.83 and 0.87 of Mei & Black, corrected 0.94 and 0.90
                                 # (dx = 0.02, same run; docs/assumptions.md)
# Table 1 probes, on the box surface (coordinates relative to the box centre (2.515, 0.6));
# fluid-only Shepard interpolation at the surface point, so a wet surface point has a
# kernel coverage of about 1/2 and a dry one (probes 1 and 9 in troughs) reads 0.
probes:
  - {name: P1, x: 2.200, y: 0.600, body: box}
  - {name: P2, x: 2.200, y: 0.562, body: box}
  - {name: P3, x: 2.200, y: 0.525, body: box}
  - {name: P4, x: 2.357, y: 0.525, body: box}
  - {name: P5, x: 2.515, y: 0.525, body: box}
  - {name: P6, x: 2.673, y: 0.525, body: box}
  - {name: P7, x: 2.830, y: 0.525, body: box}
  - {name: P8, x: 2.830, y: 0.562, body: box}
  - {name: P9, x: 2.830, y: 0.600, body: box}
gauges:
  - {name: U1, x: 1.000}   # upstream pair a quarter wavelength apart (Goda & Suzuki)
  - {name: U2, x: 1.385}
  - {name: U3, x: 1.700}   # third gauge for Mansard & Funke
  # eight gauges 0.1 m apart close in front of the seaward face (2.2 m), for K_R at the face
  # with little decay between gauges and face (config.yaml fixed_box.face_gauges)
  - {name: F1, x: 1.400}
  - {name: F2, x: 1.500}
  - {name: F3, x: 1.600}
  - {name: F4, x: 1.700}
  - {name: F5, x: 1.800}
  - {name: F6, x: 1.900}
  - {name: F7, x: 2.000}
  - {name: F8, x: 2.100}
  - {name: T1, x: 3.000}   # transmitted, 0.17 m behind the back face
