$schema: "https://json-schema.org/draft/2020-12/schema"
title: sphtank study configuration (config/config.yaml)
type: object
additionalProperties: false
required: [profile, profiles, engine_cases]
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
