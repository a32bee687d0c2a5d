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
    description: per profile, nested scene overrides applied to every case
    additionalProperties: {type: object}
  engine_cases:
    type: array
    items: {type: string}
    description: scene names under config/cases/ run by the engine checks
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
      first_guess_from: {type: string, description: "profile whose calibrated stroke is the first guess (saves runs)"}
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
  fixed_box:
    type: object
    additionalProperties: false
    required: [window]
    properties:
      window: {type: array, items: {type: number}, minItems: 2, maxItems: 2, description: "steady window, s"}
