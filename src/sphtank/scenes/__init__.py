"""Scenes: a case as YAML, checked against its schema (schema.yaml) key by key before
anything runs, its derived values (masses, inertias, anchors, pretensions) and the
geometry and lattice of its particles.  Imports nothing from the solver.

    from sphtank import scenes
    scene = scenes.load("config/cases/peng2013.yaml", {"numerics": {"dx": 0.02}})
"""
from sphtank.scenes.load import (Body, Damping, Fluid, Gauge, Mooring, Numerics, Output, Probe, Run, Scene,  # noqa: F401
                                 SceneError, SceneWarning, Tank, Water, Wavemaker, from_dict, load, merge,
                                 non_finite, read_yaml, replace, schema, schema_errors, sound_speed,
                                 tait_stiffness, validate)

__all__ = ["Body", "Damping", "Fluid", "Gauge", "Mooring", "Numerics", "Output", "Probe", "Run", "Scene",
           "SceneError", "SceneWarning", "Tank", "Water", "Wavemaker", "from_dict", "load", "merge", "non_finite",
           "read_yaml", "replace", "schema", "schema_errors", "sound_speed", "tait_stiffness", "validate"]
