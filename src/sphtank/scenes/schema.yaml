# JSON Schema (written as YAML) of a sphtank scene: one case of the study.
# Units are SI and stated once here, in each description.  Defaults are filled in
# by sphtank.scenes when a key is absent.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: sphtank scene
type: object
additionalProperties: false
required: [name, tank, water, numerics, run]
properties:
  name:
    type: string
    pattern: "^[A-Za-z0-9_.-]+$"
    description: case name, used in file names and provenance
  description:
    type: string
    default: ""
  tank:
    type: object
    additionalProperties: false
    required: [length, height]
    description: a 2D box, bed at y = 0, walls at x = 0 and x = length, open at the top
    properties:
      length: {type: number, exclusiveMinimum: 0, description: "inner length of the tank, m"}
      height: {type: number, exclusiveMinimum: 0, description: "height of the side walls above the bed, m"}
  water:
    type: object
    additionalProperties: false
    required: [depth]
    properties:
      depth: {type: number, exclusiveMinimum: 0, description: "still water depth (height of the filled region above the bed), m"}
      x_min: {type: number, minimum: 0, default: 0.0, description: "left end of the filled region, m"}
      x_max: {type: number, exclusiveMinimum: 0, description: "right end of the filled region, m (default: tank length)"}
  fluid:
    type: object
    additionalProperties: false
    default: {}
    properties:
      reference_density: {type: number, exclusiveMinimum: 0, default: 1000.0, description: "rho0, kg/m3"}
      gravity: {type: number, minimum: 0, default: 9.81, description: "g, m/s2 (acts along -y)"}
      gamma: {type: number, exclusiveMinimum: 1, default: 7.0, description: "Tait exponent (method.md 2.1)"}
  numerics:
    type: object
    additionalProperties: false
    required: [dx]
    properties:
      dx: {type: number, exclusiveMinimum: 0, maximum: 1.0, description: "initial particle spacing, m"}
      h_over_dx: {type: number, minimum: 1.0, maximum: 2.5, default: 1.5, description: "smoothing length over spacing (paper: 1.5)"}
      sound_speed_coefficient: {type: number, minimum: 5, maximum: 100, default: 10.0,
                                description: "c0 = coefficient * sqrt(g * depth) (method.md 2.3)"}
      sound_speed_depth: {type: number, exclusiveMinimum: 0,
                          description: "depth used in c0 and B, m (default: water.depth)"}
      alpha: {type: number, minimum: 0, maximum: 1, default: 0.01, description: "Monaghan artificial viscosity alpha (method.md 3.3)"}
      cfl: {type: number, exclusiveMinimum: 0, maximum: 1.0, default: 0.2, description: "Courant number C_CFL (method.md 7.8)"}
      integrator: {enum: [predictor_corrector, symplectic, symplectic_pec, verlet], default: verlet,
                   description: "time-stepping scheme (method.md 7.1-7.7); symplectic_pec: the symplectic step from the previous half step's rates, one rate evaluation a step (7.6a)"}
      verlet_reset_every: {type: integer, minimum: 2, default: 40, description: "Verlet: an Euler step every N steps (method.md 7.5)"}
      xsph_epsilon: {type: number, minimum: 0, maximum: 1, default: 0.0, description: "XSPH velocity smoothing (method.md 3.6); 0 = off"}
      density_diffusion: {type: number, minimum: 0, maximum: 1, default: 0.0,
                          description: "delta-SPH density diffusion coefficient delta (not in the paper; method.md 3.7-3.9); 0 = off"}
      density_diffusion_form:
        enum: [fourtakas, molteni_colagrossi, antuono]
        default: fourtakas
        description: >-
          the form of the density diffusion between fluid particles (method.md 3.7-3.9; not in the
          paper). fourtakas: Fourtakas et al. (2019), the density difference less its hydrostatic
          part (3.7); molteni_colagrossi: Molteni & Colagrossi (2009), the plain density difference
          (3.7 without the hydrostatic part: a still column diffuses towards uniform density);
          antuono: Antuono et al. (2010), the difference less the renormalised density gradients'
          linear part (3.8-3.9; one more pass over the neighbours).
      particle_mass:
        enum: [hydrostatic, reference]
        default: hydrostatic
        description: >-
          mass of the fluid, wall and paddle particles (ASSUMPTION; the paper does not say).
          hydrostatic: m = rho(y) dx^2 with the initial hydrostatic density (2.6), so that every
          particle's volume m/rho is its lattice cell; reference: m = rho0 dx^2 (SPHysics,
          DualSPHysics), whose volumes are up to rho0 g d / c0^2 too small at the bed.
          Body particles always have m = rho0 dx^2 (docs/method.md 6.1).
      negative_pressure:
        enum: [near_boundaries, all, keep]
        default: near_boundaries
        description: >-
          fluid pressure below zero in the momentum equation (3.2) (ASSUMPTION, not in the
          paper). near_boundaries: a fluid particle with a wall, paddle or body particle
          within 2h (+ the list skin) uses max(p, 0), so that a film one or two particles
          thick over a body cannot go into tension (without it the film over a fixed top near
          the SWL is tensile-unstable and the run stops); fluid elsewhere keeps its EOS
          pressure. all: every fluid particle is clipped (a free surface then loses its
          cohesion: surface particles drift to low density). keep: the EOS as written.
          Probes and diagnostics report the EOS pressure in every mode.
      boundary_correction:
        type: object
        additionalProperties: false
        default: {}
        description: density correction of boundary particles (docs/method.md 5)
        properties:
          form: {enum: [mean_hydrostatic, shepard, complement, mdbc, none], default: mean_hydrostatic,
                 description: "mean_hydrostatic = reading (B) 5.7 (the paper's corrected DBC); shepard = 5.2-5.3; complement = reading (A) 5.6; mdbc = modified DBC, English et al. 2022 (5.8-5.10: the density extrapolated from a ghost node mirrored into the fluid, for walls, paddle and bodies, beta and free_bodies not used); none = plain DBC"}
          beta: {type: number, minimum: 0, maximum: 1, default: 0.8, description: "weight of the fluid estimate (5.4)"}
          free_bodies:
            type: boolean
            default: false
            description: >-
              apply the correction to the particles of free bodies too, as the paper does for its
              floating body (ASSUMPTION; true in the workflow's default numerics: without it they
              keep their continuity density and the floor rho0, and a body in waves drifts up and
              heels; with the paper's kernel and alpha = 0.01 the correction made a free box's
              heave gain energy, so a scene without the key keeps false)
      body_particles:
        enum: [lattice, outline]
        default: lattice
        description: >-
          how a body's boundary particles are laid out (method.md 4). lattice: the fluid lattice's
          points inside the outline, so a rectangle is represented snapped to the lattice's cell
          faces (its size and place within dx/2 of the given ones; the paper's layout). outline:
          layers (k + 1/2) dx inside the given outline, spaced about dx along it, and the fluid
          lattice fitted to the outline, meeting it dx/2 off (method.md 4.1-4.3), so any size, draft
          and immersion is represented as given
      shifting:
        type: object
        additionalProperties: false
        default: {}
        description: >-
          particle shifting of the fluid (method.md 3.10-3.12; not in the paper): after each step
          every fluid particle moves down its neighbourhood's concentration gradient, tangentially
          near the free surface, and its density follows the move along the renormalised density
          gradient
        properties:
          enabled: {type: boolean, default: false, description: "shift the fluid particles after each step"}
          coefficient: {type: number, exclusiveMinimum: 0, maximum: 50, default: 4.0,
                        description: "A in dr = -A h U_max dt sum_j (1 + R (W_ij/W(dx))^n) grad W_ij V_j (3.10); 4 = Sun et al. (2017)'s CFL Ma (2h)^2"}
          anti_clumping: {type: number, minimum: 0, maximum: 1, default: 0.2,
                          description: "R of (3.10), Sun et al.'s 0.2; 0 = Lind et al.'s (2012) Fickian shift"}
          anti_clumping_power: {type: integer, minimum: 1, maximum: 8, default: 4, description: "n of (3.10)"}
          surface_threshold: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.55,
                              description: "lambda_i (the smaller eigenvalue of L_i over fluid and boundary neighbours: 1 in the interior and beside a wall, about 0.5 at a flat free surface) below which a particle is a surface particle; a particle with one within 2h shifts along the surface only (3.11; Marrone et al. 2010's threshold)"}
          isolated_threshold: {type: number, minimum: 0, maximum: 1, default: 0.2,
                               description: "lambda_i below which a particle is not shifted at all (a splash; 3.11; ASSUMPTION)"}
          max_shift: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.1,
                      description: "the largest shift of one step, in dx (3.12; ASSUMPTION)"}
          correct_velocity: {type: boolean, default: true,
                             description: "carry each shifted particle's velocity along its renormalised gradient, as its density (3.10; false: the velocity stays, and the shift diffuses the flow)"}
      cells_per_support: {type: integer, enum: [1, 2], default: 2,
                          description: "neighbour cells per kernel support 2h (1: cells 2h, 3x3 scan; 2: cells h, 5x5 scan)"}
      density_bound: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.1,
                      description: "guard: a fluid density deviation |rho/rho0 - 1| beyond this stops the run"}
      relaxation_time: {type: number, minimum: 0, maximum: 100,
                        description: "s of damped settling of the fluid before t = 0, walls, paddle and bodies held (water at rest across the tank only); absent or 0: none"}
      spring_step_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.5,
                             description: "f of the step bound of a body's lines and rig springs, dt <= f sqrt(M / k) and f sqrt(I_G / sum k r^2) in roll (method.md 7.8); absent: 0.1"}
      spring_substeps: {type: boolean,
                        description: "integrate a free body's lines and rig springs in substeps within their step bound inside each fluid step, the hydrodynamic loads held, so that the CFL number alone sets the fluid's step (two-stage integrators only; method.md 7.11); absent: false"}
      relaxation_tau: {type: number, exclusiveMinimum: 0, maximum: 100,
                       description: "s, the settling's velocity damping time constant; absent: 0.3"}
  run:
    type: object
    additionalProperties: false
    required: [duration]
    properties:
      duration: {type: number, exclusiveMinimum: 0, description: "simulated time, s"}
      max_steps: {type: integer, minimum: 1, description: "stop after this many steps (benchmarks)"}
  output:
    type: object
    additionalProperties: false
    default: {}
    properties:
      every: {type: number, exclusiveMinimum: 0, default: 0.02, description: "interval of gauge, probe and diagnostic output, s"}
      snapshot_times: {type: array, items: {type: number, minimum: 0}, default: [],
                       description: "times of particle snapshots written to fields.nc, s"}
      snapshot_every: {type: number, exclusiveMinimum: 0, description: "interval of particle snapshots, s (adds to snapshot_times)"}
      checkpoint_every: {type: number, minimum: 0, default: 2.0,
                         description: "simulated time between checkpoints of `sphtank run`, s (0 = none); a rerun resumes from the last"}
      progress_every: {type: number, exclusiveMinimum: 0, maximum: 50, default: 5,
                       description: "log a progress line every this many percent"}
      probe_correction:
        enum: [none, hydrostatic]
        description: >-
          pressure probes: none (absent: none), the plain fluid-only Shepard average;
          hydrostatic, each neighbour's pressure carried to the probe's height first
          (method.md 5.3 at a point; kernels.interpolate.probe_pressure)
  wavemaker:
    type: object
    additionalProperties: false
    required: [x]
    description: a paddle of two layers of moving boundary particles (method.md 8.1-8.6)
    properties:
      type: {enum: [piston, flap], default: piston, description: "piston (translating) or flap (hinged)"}
      x: {type: number, minimum: 0, description: "rest position of the paddle face, m; the water starts here. With less room behind it than 3 dx and its backward travel (half the stroke at the still water level) the paddle closes the tank's end: the left wall is left out and the bed reaches back under the paddle (x = 0: a paddle at the tank's end, as in a laboratory flume)"}
      hinge_height: {type: number, minimum: 0, default: 0.0, description: "flap: hinge height above the bed, m (below it the paddle is a fixed wall)"}
      motion_file: {type: string, description: "paddle motion from a file: time (s) and displacement (m, piston) or angle (rad, flap) per line; relative to the scene file"}
      wave_height: {type: number, exclusiveMinimum: 0, description: "target wave height H, m"}
      wave_period: {type: number, exclusiveMinimum: 0, description: "wave period T, s"}
      stroke: {type: number, exclusiveMinimum: 0, description: "paddle stroke S0 (peak to peak), m; default Biesel's H / m1 (8.2)"}
      second_order: {type: boolean, default: true, description: "add Madsen's second-order term (8.4)"}
      ramp_periods: {type: number, minimum: 0, default: 2.0, description: "ramp length in periods (8.6)"}
      ramp_shape: {enum: [smoothstep, linear], description: "the ramp's shape (8.6): smoothstep (absent: the default) or linear, as many laboratories ramp"}
      stroke_height: {type: number, exclusiveMinimum: 0, description: "flap: height above the hinge at which `stroke` is given, m (a laboratory logs its flap's stroke there); absent: the still water level"}
      phase: {type: number, default: 0.0, description: "paddle phase delta, rad"}
      periods: {type: number, exclusiveMinimum: 0, description: "generate this many periods, then ramp down (a finite wave train); default: no end"}
      absorption:
        type: object
        additionalProperties: false
        description: "active wave absorption of the piston or the flap after the ramp (docs/method.md 8.7-8.18); for a motion_file paddle from ramp_periods periods after the file's first sample, at the file's frequency (wave_period where given, else its spectrum's peak) and first order (8.19)"
        properties:
          enabled: {type: boolean, default: true}
          controller: {enum: [resonant, plain], default: resonant, description: "resonant: eta_R filtered by a resonator at the wave's frequency and compensated there for the gauge's distance, the paddle's near field and the filters' lag (8.14-8.17); plain: (8.7-8.8) unfiltered, which reflects about a third of an incoming T = 1 s wave"}
          gauge_offset: {type: number, exclusiveMinimum: 0, description: "distance of the absorption gauge's centre from the paddle's rest face, m (default 5 dx)"}
          gauge_width: {type: number, minimum: 0, description: "the gauge is the mean surface elevation over this width around its centre, m (default h; 0: one point)"}
          gain: {enum: [frequency, shallow], default: frequency, description: "plain controller: omega/m1(kd) (exact for the paddle's frequency) or sqrt(g/d) (8.8); the resonant one takes omega/m1"}
          drift_periods: {type: number, exclusiveMinimum: 0, default: 4.0, description: "drift correction time constant, periods"}
          limit_acceleration: {type: number, exclusiveMinimum: 0, default: 2.0, description: "limit on the correction's acceleration, times the theoretical maximum (8.11)"}
          bandwidth: {type: number, minimum: 0.05, maximum: 1.0, default: 0.3, description: "damping ratio of the resonator (8.14): wider answers a changing reflection sooner, narrower leaves other frequencies and the acoustic band further out"}
          filter_order: {type: integer, minimum: 0, maximum: 4, default: 1, description: "first-order low-pass stages on eta_R before the resonator (8.14)"}
          filter_cutoff: {type: number, minimum: 2, maximum: 50, default: 12.0, description: "corner frequency of each low-pass stage, times the wave frequency (8.14)"}
  damping:
    type: object
    additionalProperties: false
    required: [x_start, length]
    description: damping (sponge) zone at the downstream end (method.md 8.12)
    properties:
      x_start: {type: number, exclusiveMinimum: 0, description: "start of the zone, m"}
      length: {type: number, exclusiveMinimum: 0, description: "length L over which the damping rises to full, m"}
      strength: {type: number, exclusiveMinimum: 0, default: 10.0, description: "beta_max, 1/s"}
  bodies:
    type: array
    default: []
    description: rigid bodies of two layers of boundary particles inside their outline (method.md 4, 6)
    items:
      type: object
      additionalProperties: false
      required: [name, center]
      properties:
        name: {type: string}
        shape: {enum: [rectangle, polygon], default: rectangle,
                description: "rectangle (width, height) or polygon (vertices)"}
        center: {type: array, items: {type: number}, minItems: 2, maxItems: 2,
                 description: "(x, y), m: the rectangle's centre, or the origin of a polygon's vertices"}
        width: {type: number, exclusiveMinimum: 0, description: "rectangle: length along x, m"}
        height: {type: number, exclusiveMinimum: 0, description: "rectangle: height along y, m"}
        corner_radius: {type: number, minimum: 0,
                        description: "rectangle: radius of its rounded corners, m (absent or 0: sharp; at most half the shorter side)"}
        rounded_corners:
          type: array
          items: {enum: [bottom_left, bottom_right, top_right, top_left]}
          uniqueItems: true
          minItems: 1
          description: "rectangle: the corners corner_radius rounds (absent: all four; [bottom_left, bottom_right]: a section's bilges)"
        vertices:
          type: array
          minItems: 3
          items: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
          description: "polygon: vertices (x, y) relative to center, m, in order around the outline"
        motion: {enum: [fixed, free], default: fixed,
                 description: "fixed, or free in the degrees of freedom `dofs` (with or without moorings)"}
        dofs:
          type: array
          items: {enum: [sway, heave, roll]}
          uniqueItems: true
          default: [sway, heave, roll]
          description: "free body: the degrees of freedom that move (the others are locked)"
        density: {type: number, exclusiveMinimum: 0,
                  description: "homogeneous body: density, kg/m3 (mass and inertia from the outline, per m width)"}
        mass: {type: number, exclusiveMinimum: 0, description: "mass per unit width, kg/m (instead of density)"}
        inertia: {type: number, exclusiveMinimum: 0,
                  description: "moment of inertia about the centre of gravity per unit width, kg m2/m (with mass)"}
        center_of_gravity: {type: array, items: {type: number}, minItems: 2, maxItems: 2,
                            description: "(x, y), m; default: the centroid of the outline"}
        rig:
          type: object
          additionalProperties: false
          description: >-
            free body: a laboratory rig's linear springs and dampers on its degrees of freedom,
            neutral where the scene sets the body (method.md 6.10): sway F = -k (x_P - x_P0) - c u_P
            and heave F = -k (y_P - y_P0) - c w_P at the rig's point P, roll M = -k theta - c Omega;
            per m of width
          properties:
            point: {type: array, items: {type: number}, minItems: 2, maxItems: 2,
                    description: "(x, y) where the sway and heave springs act, m; default: the centre of gravity"}
            sway:
              type: object
              additionalProperties: false
              properties:
                stiffness: {type: number, minimum: 0, default: 0.0, description: "N/m per m of width"}
                damping: {type: number, minimum: 0, default: 0.0, description: "N s/m per m of width"}
            heave:
              type: object
              additionalProperties: false
              properties:
                stiffness: {type: number, minimum: 0, default: 0.0, description: "N/m per m of width"}
                damping: {type: number, minimum: 0, default: 0.0, description: "N s/m per m of width"}
            roll:
              type: object
              additionalProperties: false
              properties:
                stiffness: {type: number, minimum: 0, default: 0.0, description: "N m/rad per m of width"}
                damping: {type: number, minimum: 0, default: 0.0, description: "N m s/rad per m of width"}
            extra_mass:
              type: object
              additionalProperties: false
              description: >-
                inertia that moves with one degree of freedom only (a carriage on rails): kg/m for
                sway and heave, kg m2/m for roll; it adds no weight
              properties:
                sway: {type: number, minimum: 0, default: 0.0}
                heave: {type: number, minimum: 0, default: 0.0}
                roll: {type: number, minimum: 0, default: 0.0}
  moorings:
    type: array
    default: []
    description: >-
      mooring lines: each a tension-only linear spring from a fairlead on a body to a fixed
      anchor, T = max(0, T0 + k (l - l_initial)) + c dl/dt when taut (docs/method.md 6.7)
    items:
      type: object
      additionalProperties: false
      required: [name, body, fairlead, stiffness]
      properties:
        name: {type: string}
        body: {type: string, description: "name of a free body"}
        fairlead: {type: array, items: {type: number}, minItems: 2, maxItems: 2,
                   description: "(x, y) of the attachment point at the initial position, m"}
        anchor: {type: array, items: {type: number}, minItems: 2, maxItems: 2,
                 description: "(x, y) of the fixed anchor, m (or give angle)"}
        angle:
          type: number
          exclusiveMinimum: 0
          exclusiveMaximum: 180
          description: >-
            instead of anchor: the line runs from the fairlead down to the bed at this
            angle from the +x axis measured clockwise, degrees (120: down to seaward at 60
            degrees from the bed; 60: down to leeward)
        stiffness: {type: number, exclusiveMinimum: 0, description: "kt, N/m per m width"}
        pretension:
          oneOf: [{enum: [auto]}, {type: number, minimum: 0}]
          default: auto
          description: >-
            T0 at the initial length, N/m; auto: the pretensions of all auto lines of
            the body balance its weight, buoyancy and buoyancy moment in still water
        damping: {type: number, minimum: 0, default: 0.0, description: "linear line damping c, N s/m per m width"}
  probes:
    type: array
    default: []
    description: pressure probes (fluid-only Shepard interpolation at a point)
    items:
      type: object
      additionalProperties: false
      required: [name, x, y]
      properties:
        name: {type: string}
        x: {type: number, description: "m"}
        y: {type: number, description: "m"}
        body:
          type: string
          description: >-
            a rectangle body whose surface the probe sits on: the point keeps its place
            relative to the outline the particles represent (scaled about it)
  gauges:
    type: array
    default: []
    description: free-surface gauges (elevation above the still water level at x)
    items:
      type: object
      additionalProperties: false
      required: [name, x]
      properties:
        name: {type: string}
        x: {type: number, description: "m"}
