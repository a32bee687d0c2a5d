$schema: "https://json-schema.org/draft/2020-12/schema"
title: sphtank study configuration (config/config.yaml)
type: object
additionalProperties: false
required: [profile, profiles, engine_cases, waves, calibration]
properties:
  profile:
    type: string
    default: paper
    description: which entry of profiles to run; results go to results/<profile>/
  profiles:
    type: object
    description: per profile, nested scene overrides applied to every case, and the numerics set it runs
    additionalProperties:
      type: object
      properties:
        numerics_set: {type: string, description: "a key of numerics_sets (default: default)"}
        paper_numerics_profile: {type: string, description: "the profile of the same resolution with the paper's numerics, whose tables go beside this one's (tables/numerics_comparison)"}
  numerics_sets:
    type: object
    description: named `numerics` overrides put on every case file before its workflow overrides; a profile runs `default` unless it names another
    additionalProperties: {type: object}
  run_threads:
    type: object
    description: numba threads of each run job per profile (default 2)
    additionalProperties: {type: integer, minimum: 1}
  engine_cases:
    type: object
    additionalProperties: {type: [object, "null"]}
    description: scene names under config/cases/ run by the engine checks, each with scene overrides of its own (applied before the profile's)
  waves:
    type: object
    description: waves to calibrate, name -> {period (s), height (m)}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [period, height]
      properties:
        period: {type: number, exclusiveMinimum: 0}
        height: {type: number, exclusiveMinimum: 0}
        x_target: {type: number, exclusiveMinimum: 0, description: "x where H must match, m (default calibration.x_target)"}
  calibration:
    type: object
    additionalProperties: false
    required: [base, x_target]
    properties:
      base: {type: string, description: "empty-tank scene under config/cases/"}
      x_target: {type: number, exclusiveMinimum: 0, description: "x where H must match, m"}
      skip_profiles: {type: array, items: {type: string}, description: "profiles that take Biesel's stroke without a calibration run (plumbing tests)"}
      overrides: {type: object, description: "scene overrides of the calibration's empty tank (before the profile's), e.g. the structure cases' absorbing paddle and integrator"}
  calibrated_cases:
    type: object
    description: structure case -> wave of `waves` whose calibrated stroke its paddle uses
    additionalProperties: {type: string}
  case2:
    type: object
    additionalProperties: false
    required: [window]
    properties:
      window: {type: array, items: {type: number}, minItems: 2, maxItems: 2, description: "steady window, s"}
  sundsdal2025:
    type: object
    additionalProperties: false
    required: [reference, runs]
    description: validation case 3 (target validate_sundsdal, not part of `all`)
    properties:
      reference: {type: string, description: "the laboratory's harmonic fits (body_runs.csv, ...), path from the project root"}
      runs:
        type: array
        minItems: 1
        items: {type: string, pattern: "^[0-9]+_[0-9]+$"}
        description: "body runs of body_runs.csv to run (each with its empty-flume run), e.g. 3101_3"
  dam_break:
    type: object
    additionalProperties: false
    required: [reference]
    properties:
      reference: {type: string, description: "surge-front data (time s, front x m; first line its source), path from the project root"}
  fixed_box:
    type: object
    additionalProperties: false
    required: [window]
    properties:
      window: {type: array, items: {type: number}, minItems: 2, maxItems: 2, description: "steady window, s"}
      face_gauges:
        type: array
        minItems: 3
        items: {type: string}
        description: gauges of the case close in front of the seaward face, for K_R at the face
      face_decay_per_m:
        description: >-
          amplitude decay (1/m) of the SPH waves assumed in the face fit: one number, or one per
          profile (a profile without its own entry is an error)
        oneOf:
          - {type: number, minimum: 0, maximum: 0.5}
          - {type: object, additionalProperties: {type: number, minimum: 0, maximum: 0.5}}
  benchmark:
    type: object
    description: per profile, the runs of the run-time-against-error benchmark (sphtank.benchmarks.accuracy)
    additionalProperties:
      type: object
      additionalProperties: false
      required: [dx]
      properties:
        dx: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, description: "particle spacings, m"}
        vary_at: {type: array, items: {type: number, exclusiveMinimum: 0}, description: "dx at which each numerical choice is varied"}
        short_dx: {type: [number, "null"], exclusiveMinimum: 0, description: "dx of a short (1 s) hydrostatic run"}
        metrics: {type: array, minItems: 1, items: {enum: [hydrostatic, waves, fixed_box, heave_decay]}}
  benchmark_numerics:
    type: object
    description: per profile, the runs of the accuracy-per-numerics-set benchmark (sphtank.benchmarks.numerics_sets), a list of (dx, sets, metrics)
    additionalProperties:
      type: array
      items:
        type: object
        additionalProperties: false
        required: [dx]
        properties:
          dx: {type: number, exclusiveMinimum: 0, description: "particle spacing, m"}
          sets: {type: array, minItems: 1, items: {enum: [paper, fourtakas, molteni_colagrossi, antuono, antuono_shifting, fourtakas_mdbc, fourtakas_wide, combined, default, default_two_evaluations]}}
          metrics: {type: array, minItems: 1, items: {enum: [waves_H04, waves_H08, still_water, floating, case1, case2]}}
  spread:
    type: object
    description: run-to-run spread, each listed study case rerun once per replica (sphtank.reproduction.spread)
    additionalProperties: false
    required: [replicas, cases]
    properties:
      replicas:
        type: object
        minProperties: 1
        description: "replica label -> scene overrides (nested keys as in a scene file): a numerical change that leaves the physics as it is"
        propertyNames: {pattern: "^[A-Za-z0-9_.-]+$"}
        additionalProperties: {type: object}
      set_replicas:
        type: object
        description: "numerics set -> its own replicas (label -> scene overrides), in place of replicas for the profiles that run that set (a set whose CFL number is not the paper's 0.2)"
        additionalProperties:
          type: object
          minProperties: 1
          propertyNames: {pattern: "^[A-Za-z0-9_.-]+$"}
          additionalProperties: {type: object}
      cases:
        type: object
        description: "profile -> study case names to rerun (none: no spread for that profile)"
        additionalProperties:
          type: array
          uniqueItems: true
          items: {type: string}
  study:
    type: object
    description: the parameter study (paper Sec. 5); cases generated by sphtank.reproduction.cases
    additionalProperties: false
    required: [base, body_height, mooring_stiffness, gauges_seaward, gauges_leeward, paddle_to_W1,
               W4_to_damping, damping_length, steady_periods, studies]
    properties:
      base: {type: string, description: "base scene under config/cases/"}
      body_height: {type: number, exclusiveMinimum: 0, description: "m"}
      mooring_stiffness: {type: number, exclusiveMinimum: 0, description: "N/m per line"}
      gauges_seaward:
        type: object
        description: "gauge name -> distance seaward of the seaward face, in L; must hold W1, Wm, W2"
        required: [W1, Wm, W2]
        additionalProperties: {type: number, exclusiveMinimum: 0}
      gauges_leeward:
        type: object
        description: "gauge name -> distance leeward of the leeward face, in L; must hold W3, W4"
        required: [W3, W4]
        additionalProperties: {type: number, exclusiveMinimum: 0}
      paddle_to_W1: {type: number, exclusiveMinimum: 0, description: "m between the piston and W1"}
      W4_to_damping: {type: number, minimum: 0, description: "m between W4 and the damping zone"}
      damping_length: {type: number, exclusiveMinimum: 0, description: "damping zone length, in L"}
      steady_periods: {type: integer, minimum: 1, description: "steady periods at every gauge"}
      fixed_density_diffusion: {type: number, minimum: 0, maximum: 1, description: "delta-SPH coefficient of the fixed-body cases"}
      snapshot_periods_before_end: {type: number, minimum: 0, description: "snapshots start this many T before the end"}
      studies:
        type: object
        additionalProperties: false
        properties:
          immersion:
            type: object
            additionalProperties: false
            required: [d1, structure, body_length, wave_period, density]
            properties:
              d1: {type: array, minItems: 1, items: {type: number}, description: "m, SWL to top face"}
              structure: {type: array, minItems: 1, items: {enum: [floating, fixed]}}
              body_length: {type: number, exclusiveMinimum: 0}
              wave_period: {type: number, exclusiveMinimum: 0}
              density: {type: number, exclusiveMinimum: 0}
              snapshots: {type: boolean}
          length:
            type: object
            additionalProperties: false
            required: [pairs, d1, density]
            properties:
              pairs:
                type: array
                minItems: 1
                description: "(body length m, wave period s) pairs"
                items: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}}
              d1: {type: number}
              density: {type: number, exclusiveMinimum: 0}
              snapshots: {type: boolean}
          density:
            type: object
            additionalProperties: false
            required: [density, body_length, wave_period, d1]
            properties:
              density: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
              body_length: {type: number, exclusiveMinimum: 0}
              wave_period: {type: number, exclusiveMinimum: 0}
              d1: {type: number}
              snapshots: {type: boolean}
