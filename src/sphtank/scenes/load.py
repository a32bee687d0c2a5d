"""Load and validate a scene (one case) into frozen dataclasses.

A scene is a YAML file checked against ``schemas/scene.schema.yaml`` (also reachable
as ``workflow/schemas/scene.schema.yaml``).  Every problem is reported before any
compute starts, as ``key = value: what would be valid``.  Units are SI and are
stated once, in the field comments below and in the schema's descriptions.
"""
from __future__ import annotations

import copy
import functools
import hashlib
import json
import math
import re
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from sphtank.scenes import geometry
from sphtank.theory.eos import sound_speed, tait_stiffness


class _SceneLoader(yaml.SafeLoader):
    """YAML as PyYAML reads it (1.1), except that a number in exponent form without a dot
    (1e6, 2E-3) is a float, as in YAML 1.2, rather than text: `stiffness: 1e6` means 1.0e+6."""


_SceneLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float", re.compile(r"^[-+]?(?:\d+\.?\d*|\.\d+)[eE][-+]?\d+$"), list("-+0123456789."))


def read_yaml(text: str) -> Any:
    """Parse a scene (or a --set value) with _SceneLoader."""
    return yaml.load(text, Loader=_SceneLoader)


class SceneError(ValueError):
    """A scene that cannot be run; the message names the key, the value and what is valid."""


class SceneWarning(UserWarning):
    """A scene that runs but asks for something outside a theory's range (the wave is
    beyond the breaking limit, or Madsen's second-order term outside its validity)."""


# ----------------------------------------------------------------------------- dataclasses
@dataclass(frozen=True)
class Tank:
    length: float  # inner length, m (walls at x = 0 and x = length)
    height: float  # wall height above the bed (bed at y = 0), m


@dataclass(frozen=True)
class Water:
    depth: float  # still water depth, m
    x_min: float  # left end of the filled region, m
    x_max: float  # right end of the filled region, m


@dataclass(frozen=True)
class Fluid:
    reference_density: float  # rho0, kg/m3
    gravity: float  # g, m/s2, acting along -y
    gamma: float  # Tait exponent, -


@dataclass(frozen=True)
class BoundaryCorrection:
    form: str  # mean_hydrostatic | shepard | complement | none  (method.md 5)
    beta: float  # weight of the fluid estimate in (5.4), -
    free_bodies: bool = False  # correct the particles of free bodies too


@dataclass(frozen=True)
class Numerics:
    dx: float  # initial particle spacing, m
    h_over_dx: float  # smoothing length over spacing, -
    sound_speed_coefficient: float  # c0 / sqrt(g d), -
    sound_speed_depth: float  # d used in c0, m
    alpha: float  # artificial viscosity, -
    cfl: float  # Courant number, -
    integrator: str  # predictor_corrector | symplectic | verlet
    verlet_reset_every: int  # steps between Verlet's Euler resets
    xsph_epsilon: float  # XSPH factor, - (0 = off)
    density_diffusion: float  # delta-SPH coefficient, - (0 = off)
    particle_mass: str  # hydrostatic (m = rho_initial dx^2) | reference (m = rho0 dx^2)
    negative_pressure: str  # near_boundaries | all | keep: which fluid the momentum equation clips at p = 0
    boundary_correction: BoundaryCorrection
    cells_per_support: int  # neighbour cells per 2h
    density_bound: float  # guard on |rho/rho0 - 1|, -
    relaxation_time: float = 0.0  # damped settling of the fluid before t = 0, s (0 = none)
    relaxation_tau: float = 0.3  # its velocity damping time constant, s

    @property
    def h(self) -> float:
        """Smoothing length, m."""
        return self.h_over_dx * self.dx


@dataclass(frozen=True)
class Run:
    duration: float  # simulated time, s
    max_steps: int | None  # optional step limit


@dataclass(frozen=True)
class Output:
    every: float  # time-series interval, s
    snapshot_times: tuple[float, ...]  # particle snapshot times, s
    progress_every: float  # percent between log lines
    checkpoint_every: float = 2.0  # simulated time between checkpoints, s (0 = none)
    probe_correction: str = "none"  # none | hydrostatic (kernels.interpolate.probe_pressure)


@dataclass(frozen=True)
class Probe:
    name: str
    x: float  # m (for a probe on a body: on the outline its particles represent)
    y: float  # m
    body: str | None = None  # the body whose surface the probe sits on


@dataclass(frozen=True)
class Gauge:
    name: str
    x: float  # m


@dataclass(frozen=True)
class Wavemaker:
    type: str  # piston | flap
    x: float  # rest position of the paddle face, m
    hinge_height: float  # flap hinge above the bed, m
    motion_file: str | None  # time series of the paddle motion (absolute path)
    wave_height: float | None  # H, m (target; required without motion_file)
    wave_period: float | None  # T, s
    stroke: float | None  # S0 override, m
    second_order: bool  # Madsen's term
    ramp_periods: float  # ramp length, periods
    phase: float  # rad
    absorption: dict | None = None  # active absorption settings (schema: wavemaker.absorption)
    periods: float | None = None  # finite wave train: periods before the ramp-down


@dataclass(frozen=True)
class Damping:
    x_start: float  # m
    length: float  # m
    strength: float  # beta_max, 1/s


@dataclass(frozen=True)
class Body:
    name: str
    shape: str  # rectangle | polygon
    center: tuple  # (x, y), m: rectangle centre, or origin of the polygon's vertices
    width: float | None = None  # rectangle: m
    height: float | None = None  # rectangle: m
    vertices: tuple | None = None  # polygon: ((x, y), ...) relative to center, m
    motion: str = "fixed"  # fixed | free
    dofs: tuple = ("sway", "heave", "roll")  # free body: the degrees of freedom that move
    mass: float | None = None  # kg per m width (filled from density when that is given)
    inertia: float | None = None  # about the centre of gravity, kg m2 per m width
    center_of_gravity: tuple | None = None  # (x, y), m (filled: centroid of the outline)
    density: float | None = None  # kg/m3, homogeneous body
    shift: tuple = (0.0, 0.0)  # m: a free body's move onto the fluid lattice (<= dx/2), CoG and fairleads included

    def outline(self, dx: float | None = None, origin=(0.0, 0.0)):
        """Absolute vertices (n, 2), m; with dx (and the fluid lattice's origin) the
        outline its particles represent (geometry.outline)."""
        from sphtank.scenes.geometry import outline

        return outline({"shape": self.shape, "center": self.center, "width": self.width,
                        "height": self.height, "vertices": self.vertices}, dx, origin)

    @property
    def bounds(self):
        """(x_min, x_max, y_min, y_max) of the outline, m."""
        v = self.outline()
        return float(v[:, 0].min()), float(v[:, 0].max()), float(v[:, 1].min()), float(v[:, 1].max())

    @property
    def is_free(self) -> bool:
        return self.motion == "free"


@dataclass(frozen=True)
class Mooring:
    name: str
    body: str  # name of the body
    fairlead: tuple  # (x, y) at the initial position, m
    anchor: tuple  # (x, y), m
    stiffness: float  # kt, N/m per m width
    pretension: float  # T0 at the initial length, N/m (solved when given as auto)
    damping: float = 0.0  # N s/m per m width

    @property
    def initial_length(self) -> float:
        return math.hypot(self.anchor[0] - self.fairlead[0], self.anchor[1] - self.fairlead[1])


@dataclass(frozen=True)
class Scene:
    name: str
    description: str
    tank: Tank
    water: Water
    fluid: Fluid
    numerics: Numerics
    run: Run
    output: Output
    probes: tuple[Probe, ...]
    gauges: tuple[Gauge, ...]
    wavemaker: Wavemaker | None = None
    damping: Damping | None = None
    bodies: tuple = ()
    moorings: tuple = ()
    source: dict = field(repr=False, compare=False, default_factory=dict)  # the validated YAML, defaults filled
    raw: dict = field(repr=False, compare=False, default_factory=dict)  # the document as given

    @property
    def c0(self) -> float:
        """Reference speed of sound, m/s (method.md 2.3)."""
        n = self.numerics
        return sound_speed(n.sound_speed_coefficient, self.fluid.gravity, n.sound_speed_depth)

    @property
    def eos_b(self) -> float:
        """Tait stiffness B = c0^2 rho0 / gamma, Pa (method.md 2.2)."""
        return tait_stiffness(self.c0, self.fluid.reference_density, self.fluid.gamma)

    def hash(self) -> str:
        """Content hash of the validated scene (defaults filled), 16 hex digits."""
        text = json.dumps(self.source, sort_keys=True, default=str)
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    def to_yaml(self) -> str:
        return yaml.safe_dump(self.source, sort_keys=False)


# ----------------------------------------------------------------------------- schema
@functools.lru_cache(maxsize=1)
def _schema_and_validator():
    """The parsed scene schema and its validator, once per process (parsing the schema's
    YAML took 80 % of a scene's validation: 45 of 56 ms)."""
    import jsonschema

    sch = yaml.safe_load(resources.files("sphtank").joinpath("scenes/schema.yaml").read_text())
    return sch, jsonschema.Draft202012Validator(sch)


def schema() -> dict:
    """The scene schema as a dict (a copy: change it freely)."""
    return copy.deepcopy(_schema_and_validator()[0])


def _path(error_path, root: str = "<scene>") -> str:
    parts = []
    for p in error_path:
        if isinstance(p, int):
            parts[-1] = f"{parts[-1]}[{p}]" if parts else f"[{p}]"
        else:
            parts.append(str(p))
    return ".".join(parts) or root


def _did_you_mean(key, allowed) -> str:
    """' (did you mean 'x'?)' naming the valid key closest to an unknown one, or ''."""
    import difflib

    close = difflib.get_close_matches(str(key), allowed, n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _describe(error, root: str = "<scene>") -> str:
    """One line per schema violation: key = value: what would be valid."""
    key = _path(error.absolute_path, root)
    v = error.validator
    s = error.schema
    if v == "additionalProperties":
        allowed = sorted(s.get("properties", {}))
        extra = sorted(set(error.instance) - set(allowed))
        named = ", ".join(repr(k) + _did_you_mean(k, allowed) for k in extra)
        return f"{key}: unknown key(s) {named}; valid keys: {', '.join(allowed)}"
    if v == "required":
        return f"{key}: missing required key; {error.message}"
    if v in ("minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"):
        lo = s.get("minimum", s.get("exclusiveMinimum"))
        hi = s.get("maximum", s.get("exclusiveMaximum"))
        lo_op = ">=" if "minimum" in s else ">"
        hi_op = "<=" if "maximum" in s else "<"
        rng = " and ".join(p for p in [f"{lo_op} {lo}" if lo is not None else "",
                                        f"{hi_op} {hi}" if hi is not None else ""] if p)
        what = s.get("description", "")
        return f"{key} = {error.instance!r}: must be {rng}" + (f" ({what})" if what else "")
    if v == "enum":
        return f"{key} = {error.instance!r}: must be one of {', '.join(map(repr, s['enum']))}"
    if v == "type":
        return f"{key} = {error.instance!r}: must be of type {s['type']}"
    return f"{key} = {error.instance!r}: {error.message}"


def non_finite(doc: Any, root: str = "<scene>") -> list[str]:
    """One line for every number in doc that is NaN or infinite (YAML .nan, .inf), named by
    its key: a NaN compares false against every bound, so the schema alone lets it through."""
    out = []

    def walk(node, path):
        if isinstance(node, dict):
            for k, v in node.items():
                walk(v, path + [str(k)])
        elif isinstance(node, (list, tuple)):
            for i, v in enumerate(node):
                walk(v, path + [i])
        elif isinstance(node, float) and not math.isfinite(node):
            out.append(f"{_path(path, root)} = {node!r}: must be a finite number")

    walk(doc, [])
    return out


def schema_errors(doc: Any, sch: dict, root: str = "<scene>") -> list[str]:
    """Every non-finite number and every violation of the JSON schema sch by doc, one line
    each (key = value: what would be valid), in key order; root names the document itself.
    The workflow checks config.yaml with it, so a bad value there is named by its key."""
    import jsonschema

    errors = jsonschema.Draft202012Validator(sch).iter_errors(doc)
    return non_finite(doc, root) + [_describe(e, root) for e in sorted(errors, key=lambda e: list(map(str, e.absolute_path)))]


def _fill_defaults(node: Any, sch: dict) -> Any:
    """Fill schema defaults into a validated document (objects and arrays of objects)."""
    if sch.get("type") == "object" and isinstance(node, dict):
        for key, sub in sch.get("properties", {}).items():
            if key not in node and "default" in sub:
                node[key] = copy.deepcopy(sub["default"])
            if key in node:
                node[key] = _fill_defaults(node[key], sub)
    elif sch.get("type") == "array" and isinstance(node, list) and "items" in sch:
        node = [_fill_defaults(item, sch["items"]) for item in node]
    return node


def validate(doc: dict) -> dict:
    """Validate a scene document; return a copy with defaults filled.  Raises SceneError."""
    if not isinstance(doc, dict):
        raise SceneError(f"<scene> = {doc!r}: a scene must be a mapping of keys")
    sch, validator = _schema_and_validator()
    errors = non_finite(doc) + [_describe(e) for e in sorted(validator.iter_errors(doc),
                                                             key=lambda e: list(map(str, e.absolute_path)))]
    if errors:
        raise SceneError("invalid scene:\n  " + "\n  ".join(errors))
    doc = _fill_defaults(copy.deepcopy(doc), sch)
    doc["water"].setdefault("x_max", doc["tank"]["length"])
    if "absorption" in doc.get("wavemaker", {}):
        doc["wavemaker"]["absorption"].setdefault("gauge_offset", 5 * doc["numerics"]["dx"])
        doc["wavemaker"]["absorption"].setdefault("gauge_width", doc["numerics"]["h_over_dx"] * doc["numerics"]["dx"])
    if "wavemaker" in doc and doc["water"]["x_min"] < doc["wavemaker"]["x"]:
        doc["water"]["x_min"] = doc["wavemaker"]["x"]  # the water starts at the paddle face
    doc["numerics"].setdefault("sound_speed_depth", doc["water"]["depth"])
    doc["_derived"] = _check_geometry(doc)
    return doc


def _check_geometry(doc: dict) -> dict:
    """Checks that need more than one key: the scene must fit in its tank.  Returns the
    bodies and moorings with their derived values (mass and inertia from a density, the
    centre of gravity, the move onto the lattice, anchors from angles, pretensions),
    kept apart from the document so that a written scene reloads to the same scene."""
    problems = []
    tank, water, num = doc["tank"], doc["water"], doc["numerics"]
    length, height, dx = tank["length"], tank["height"], num["dx"]
    wm = doc.get("wavemaker")
    if water["depth"] > height:
        problems.append(f"water.depth = {water['depth']!r}: deeper than the tank "
                        f"(tank.height = {height!r}); must be <= {height!r}")
    if water["x_max"] > length:
        problems.append(f"water.x_max = {water['x_max']!r}: must be <= tank.length = {length!r}")
    if water["x_min"] >= water["x_max"]:
        problems.append(f"water.x_min = {water['x_min']!r}: must be < water.x_max = {water['x_max']!r}")
    relax = num.get("relaxation_time", 0.0)
    start, left = ("the paddle", doc["wavemaker"]["x"]) if "wavemaker" in doc else ("wall", 0.0)
    if relax > 0 and (water["x_min"] > left + 1e-9 or water["x_max"] < length - 1e-9):
        problems.append(f"numerics.relaxation_time = {relax!r}: the water (x {water['x_min']:.4g} to "
                        f"{water['x_max']:.4g} m) does not reach from {start} "
                        f"to wall ({left:.4g} to {length:.4g} m), so it would collapse while it settles; "
                        f"the relaxation is for water at rest across the tank (leave it out or set 0)")
    for key, size in (("tank.length", length), ("tank.height", height), ("water.depth", water["depth"])):
        if size < 4 * dx:
            problems.append(f"{key} = {size!r}: must hold at least 4 particle spacings "
                            f"(>= {4 * dx:.4g} at numerics.dx = {dx!r})")
    # The water is a lattice of whole cells (scene.lattice).  A span that is not a whole
    # number of dx puts the last fluid column up to dx/2 too near the wall layer (a 6.47 m
    # tank at dx = 0.02 put fluid 0.01 m from the end wall's first layer, and a particle went
    # through the wall at 0.35 s), and a depth that is not stands the water up to dx/2 off
    # the still water level every gauge and the hydrostatic start refer to.
    def _whole(size):
        cells = size / dx
        if abs(cells - round(cells)) <= 1e-6 * max(1.0, cells):
            return None
        return cells, math.floor(cells) * dx, math.ceil(cells) * dx

    bad = _whole(water["depth"])
    if bad:
        problems.append(f"water.depth = {water['depth']!r}: {bad[0]:.4g} particle spacings; the water must "
                        f"fill a whole number of numerics.dx = {dx!r}: set it to {bad[1]:.6g} or {bad[2]:.6g}")
    x0, x1 = water["x_min"], water["x_max"]
    bad = _whole(x1 - x0)
    if bad:
        # name the keys the user set: x_max defaults to tank.length, x_min to the paddle's x
        end = "tank.length" if abs(x1 - length) < 1e-12 else "water.x_max"
        start = "wavemaker.x" if wm is not None and abs(x0 - wm["x"]) < 1e-12 else "water.x_min"
        ends = [x0 + bad[1]] + ([x0 + bad[2]] if end == "tank.length" or x0 + bad[2] <= length + 1e-12 else [])
        starts = [x for x in (x1 - bad[2], x1 - bad[1]) if x >= 0.0]
        problems.append(f"water from x = {x0:.6g} ({start}) to {x1:.6g} m ({end}): {bad[0]:.4g} particle "
                        f"spacings; the water must fill a whole number of numerics.dx = {dx!r}: set {end} to "
                        + " or ".join(f"{x:.6g}" for x in ends) + f", or {start} to "
                        + " or ".join(f"{x:.6g}" for x in starts))
    if wm is not None:
        if "motion_file" not in wm:
            for key in ("wave_height", "wave_period"):
                if key not in wm:
                    problems.append(f"wavemaker.{key}: missing; required unless wavemaker.motion_file is given")
        else:
            from sphtank.scenes.motion_file import read_motion_file

            try:
                read_motion_file(wm["motion_file"])
            except ValueError as exc:
                problems.append(str(exc))
        ab = wm.get("absorption")
        if ab is not None:
            if wm.get("type", "piston") != "piston" or "motion_file" in wm:
                problems.append("wavemaker.absorption: only for a piston driven by theory "
                                "(wavemaker.type = piston, no motion_file)")
            if ab.get("gauge_offset", 0.0) - 0.5 * ab.get("gauge_width", 0.0) < 0.0:
                problems.append(f"wavemaker.absorption.gauge_width = {ab.get('gauge_width')!r}: the gauge would "
                                f"reach behind the paddle face; must be <= 2 gauge_offset = "
                                f"{2 * ab.get('gauge_offset', 0.0):.4g}")
        if wm.get("type") == "flap" and wm.get("hinge_height", 0.0) >= doc["water"]["depth"]:
            problems.append(f"wavemaker.hinge_height = {wm['hinge_height']!r}: must be below the still "
                            f"water level (< water.depth = {doc['water']['depth']!r})")
        stroke, which = _paddle_stroke(wm, doc["water"]["depth"])
        if wm["x"] < 3 * dx + 0.5 * stroke:
            problems.append(f"wavemaker.x = {wm['x']!r}: the paddle needs room behind it for its {which} "
                            f"{stroke:.4g} m; must be >= 3 dx + stroke/2 = {3 * dx + 0.5 * stroke:.4g}")
        if wm["x"] >= length - 4 * dx:
            problems.append(f"wavemaker.x = {wm['x']!r}: must be < tank.length - 4 dx = {length - 4 * dx:.4g}")
        _warn_wave_limits(wm, doc["water"]["depth"])
        _check_wave_resolution(wm, doc["water"]["depth"], dx, num["h_over_dx"], problems)
    dz = doc.get("damping")
    if dz is not None and dz["x_start"] >= length:
        problems.append(f"damping.x_start = {dz['x_start']!r}: must be < tank.length = {length!r}")
    elif dz is not None and dz["x_start"] + dz["length"] > length + 0.5 * dx:
        # the zone's strength ramps up over its length: past the end wall it never reaches full
        problems.append(f"damping.length = {dz['length']!r}: the zone from damping.x_start = {dz['x_start']!r} "
                        f"would end at {dz['x_start'] + dz['length']:.6g} m, beyond the end wall "
                        f"(tank.length = {length!r}); must be <= {length - dz['x_start']:.6g}")
    boxes = []
    derived = {"bodies": copy.deepcopy(doc["bodies"]), "moorings": copy.deepcopy(doc["moorings"])}
    for i, b in enumerate(derived["bodies"]):
        key = f"bodies[{i}] ({b['name']})"
        shape_ok = _check_body_shape(b, key, problems)
        if not shape_ok:
            boxes.append((b["name"], None))
            continue
        v = geometry.outline(b)
        x0, x1, y0, y1 = v[:, 0].min(), v[:, 0].max(), v[:, 1].min(), v[:, 1].max()
        for what, size in (("width", x1 - x0), ("height", y1 - y0)):
            if size < 3 * dx * (1 - 1e-9):   # the outline's round-off must not reject 3 dx itself
                problems.append(f"{key}.{what} = {size:.4g}: narrower than three particle spacings "
                                f"(must be >= {3 * dx:.4g} at numerics.dx = {dx!r})")
        if x0 < 2 * dx or x1 > length - 2 * dx:
            problems.append(f"{key}: spans x = {x0:.4g} .. {x1:.4g} m; must lie inside the tank, "
                            f"2 dx from its walls ({2 * dx:.4g} .. {length - 2 * dx:.4g})")
        if y0 < 2 * dx:
            problems.append(f"{key}: its bottom y = {y0:.4g} m is under or on the bed; must be >= {2 * dx:.4g} "
                            "(a body resting on the bed is not supported)")
        if wm is not None and x0 < wm["x"] + 0.5 * wm.get("stroke", 0.0) + 2 * dx:
            problems.append(f"{key}: starts at x = {x0:.4g} m, within the paddle's reach; must be > "
                            f"{wm['x'] + 0.5 * wm.get('stroke', 0.0) + 2 * dx:.4g}")
        if dz is not None and x1 > dz["x_start"]:
            problems.append(f"{key}: ends at x = {x1:.4g} m, inside the damping zone "
                            f"(damping.x_start = {dz['x_start']!r}); the zone must start behind the body")
        for j, (name_o, o) in enumerate(boxes):
            if o is not None and x0 < o[1] and o[0] < x1 and y0 < o[3] and o[2] < y1:
                problems.append(f"{key}: overlaps bodies[{j}] ({name_o})")
        boxes.append((b["name"], (x0, x1, y0, y1)))
        _fill_mass_properties(b, key, v, problems)
        # the particles represent the outline snapped to the fluid lattice (geometry.outline):
        # a free body's centre of gravity and fairleads move with it, by at most dx/2
        rep = geometry.outline(b, dx, (water["x_min"], 0.0))
        shift = (0.5 * (rep[:, 0].min() + rep[:, 0].max()) - 0.5 * (x0 + x1),
                 0.5 * (rep[:, 1].min() + rep[:, 1].max()) - 0.5 * (y0 + y1))
        b["shift"] = [float(shift[0]), float(shift[1])] if b.get("motion") == "free" else [0.0, 0.0]
        b["center_of_gravity"] = [b["center_of_gravity"][0] + b["shift"][0],
                                  b["center_of_gravity"][1] + b["shift"][1]]
        for ml in derived["moorings"]:
            if ml.get("body") == b["name"] and "fairlead" in ml:
                ml["fairlead"] = [ml["fairlead"][0] + b["shift"][0], ml["fairlead"][1] + b["shift"][1]]
    _check_moorings(doc, derived, problems)
    _check_sinking_bodies(doc, derived, problems)
    out = doc["output"]
    if out["every"] > doc["run"]["duration"]:
        problems.append(f"output.every = {out['every']!r}: longer than the run (run.duration = "
                        f"{doc['run']['duration']!r}), so run.nc would hold the start alone; must be <= "
                        f"{doc['run']['duration']!r}")
    for i, t in enumerate(out["snapshot_times"]):
        if t > doc["run"]["duration"]:
            problems.append(f"output.snapshot_times[{i}] = {t!r}: must be <= run.duration = "
                            f"{doc['run']['duration']!r}")
    derived["probes"] = copy.deepcopy(doc["probes"])
    outlines = {b["name"]: b for b in derived["bodies"]}
    for i, p in enumerate(derived["probes"]):
        b = outlines.get(p.get("body", ""), None)
        if "body" in p and b is None:
            problems.append(f"probes[{i}] ({p['name']}).body = {p['body']!r}: no such body "
                            f"({', '.join(map(repr, outlines)) or 'the scene has none'})")
        elif b is not None and b.get("shape", "rectangle") == "rectangle" and "width" in b and "height" in b:
            # the point keeps its place relative to the rectangle its particles represent
            nom = geometry.outline(b)
            rep = geometry.outline(b, dx, (water["x_min"], 0.0))
            for axis, key in ((0, "x"), (1, "y")):
                lo, hi = nom[:, axis].min(), nom[:, axis].max()
                rlo, rhi = rep[:, axis].min(), rep[:, axis].max()
                p[key] = float(rlo + (p[key] - lo) * (rhi - rlo) / (hi - lo))
    for i, p in enumerate(doc["probes"]):
        if not (0.0 <= p["x"] <= length and 0.0 <= p["y"] <= height):
            problems.append(f"probes[{i}] ({p['name']}) at ({p['x']!r}, {p['y']!r}): outside the tank; "
                            f"must have 0 <= x <= {length!r} and 0 <= y <= {height!r}")
    for i, g in enumerate(doc["gauges"]):
        if not 0.0 <= g["x"] <= length:
            problems.append(f"gauges[{i}] ({g['name']}) x = {g['x']!r}: outside the tank; "
                            f"must be 0 <= x <= {length!r}")
        elif wm is not None and g["x"] <= wm["x"]:
            problems.append(f"gauges[{i}] ({g['name']}) x = {g['x']!r}: at or behind the paddle "
                            f"(wavemaker.x = {wm['x']!r}), where there is no water; must be > {wm['x']!r}")
    _check_points_against_bodies(doc, derived["bodies"], problems)
    for kind in ("probes", "gauges"):
        names = [p["name"] for p in doc[kind]]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            problems.append(f"{kind}: duplicate name(s) {', '.join(dup)}; names must be unique")
    if problems:
        raise SceneError("invalid scene:\n  " + "\n  ".join(problems))
    return derived


def _check_points_against_bodies(doc: dict, bodies: list, problems: list) -> None:
    """A probe more than dx/2 inside a body (as the scene places it at t = 0) has no fluid
    to read; a gauge through a body that pierces the still water level has no free surface
    above it.  Both are refused (a probe on the body's surface, as in case 1, is the rule)."""
    dx, depth = doc["numerics"]["dx"], doc["water"]["depth"]
    for b in bodies:
        if not _has_outline(b):
            continue  # reported by the body checks
        v = geometry.outline(b)
        for i, p in enumerate(doc["probes"]):
            if geometry.contains(v, p["x"], p["y"]) and geometry.distance(v, p["x"], p["y"]) > 0.5 * dx:
                problems.append(f"probes[{i}] ({p['name']}) at ({p['x']!r}, {p['y']!r}): inside body "
                                f"{b['name']!r}, where there is no fluid; put it on the body's surface "
                                f"or in the water")
        x_lo, x_hi = float(v[:, 0].min()), float(v[:, 0].max())
        for i, g in enumerate(doc["gauges"]):
            if geometry.contains(v, g["x"], depth) and geometry.distance(v, g["x"], depth) > 0.5 * dx:
                problems.append(f"gauges[{i}] ({g['name']}) x = {g['x']!r}: through body {b['name']!r}, "
                                f"which pierces the still water level there (x {x_lo:.4g} to {x_hi:.4g} m), "
                                f"so there is no free surface to read; place it outside that span")


DEPTH_BREAKING = 0.78  # McCowan's H/d of a solitary wave at breaking: no wave stands higher in this depth


def _warn_wave_limits(wm: dict, depth: float) -> None:
    """Warn (SceneWarning) when the target wave is beyond Miche's breaking limit or asks
    for Madsen's second-order term outside H L^2 / d^3 < 8 pi^2 / 3 (method.md 8.5)."""
    import warnings

    from sphtank.theory import linear_waves

    H, T = wm.get("wave_height"), wm.get("wave_period")
    if "motion_file" in wm or not H or not T or H <= 0 or T <= 0:
        return
    h_max = float(linear_waves.breaking_limit(T, depth))
    if H > h_max:
        warnings.warn(f"wavemaker.wave_height = {H!r}: beyond the breaking limit H_max = {h_max:.4g} m "
                      f"(Miche, T = {T!r} s, d = {depth!r} m); the wave will break", SceneWarning, stacklevel=3)
    if H > DEPTH_BREAKING * depth:
        warnings.warn(f"wavemaker.wave_height = {H!r}: H/d = {H / depth:.3g} is beyond the depth-limited "
                      f"breaking index {DEPTH_BREAKING} (d = {depth!r} m); the wave breaks as it leaves the "
                      "paddle", SceneWarning, stacklevel=3)
    if wm.get("second_order", True) and not linear_waves.madsen_valid(H, T, depth):
        u = float(linear_waves.ursell_number(H, T, depth))
        warnings.warn(f"wavemaker.second_order = true with wave_height = {H!r}, wave_period = {T!r}: "
                      f"H L^2/d^3 = {u:.3g} is outside Madsen's validity (< 8 pi^2/3 = 26.3, method.md 8.5)",
                      SceneWarning, stacklevel=3)


# The target wave against the particle spacing: below four kernel supports (8 h, 12 dx at
# the paper's h = 1.5 dx) a crest and the next trough share a kernel support and the wave is
# smoothed away, so the scene is refused; below 20 spacings it is carried, but poorly (the
# committed cases have 25, the smoke profile's T = 0.8 s wave at dx = 0.04 m, to 154).
WAVE_MIN_SUPPORTS = 4
WAVE_FEW_SPACINGS = 20


def _paddle_stroke(wm: dict, depth: float) -> tuple[float, str]:
    """The stroke (m, peak to peak at the still water level) the paddle will make and what it
    is: the given `stroke`, else Biesel's for the target wave (piston, with Madsen's term,
    or flap), 0 for a motion file (its own range is checked when it is read)."""
    from sphtank.theory import linear_waves

    if "stroke" in wm:
        return float(wm["stroke"]), "stroke"
    H, T = wm.get("wave_height"), wm.get("wave_period")
    if "motion_file" in wm or not H or not T or H <= 0 or T <= 0:
        return 0.0, "stroke"
    if wm.get("type", "piston") == "flap":
        return float(linear_waves.flap_stroke(H, T, depth, wm.get("hinge_height", 0.0))), "Biesel stroke"
    s = float(linear_waves.piston_stroke(H, T, depth))
    if wm.get("second_order", True):
        s += 2.0 * abs(float(linear_waves.madsen_second_order_amplitude(H, T, depth)))
    return s, "Biesel stroke"


def _check_wave_resolution(wm: dict, depth: float, dx: float, h_over_dx: float, problems: list) -> None:
    """Refuse a target wave shorter than WAVE_MIN_SUPPORTS kernel supports; warn
    (SceneWarning) below WAVE_FEW_SPACINGS particle spacings per linear wavelength (8.1)."""
    import warnings

    from sphtank.theory import linear_waves

    T = wm.get("wave_period")
    if "motion_file" in wm or not T or T <= 0:
        return
    L = float(linear_waves.wavelength(T, depth))
    shortest = 2.0 * WAVE_MIN_SUPPORTS * h_over_dx * dx
    if L < shortest:
        t_min = 2.0 * math.pi / linear_waves.dispersion_from_k(2.0 * math.pi / shortest, depth)
        problems.append(f"wavemaker.wave_period = {T!r}: its wavelength {L:.4g} m (d = {depth!r} m) spans "
                        f"{L / dx:.3g} particle spacings, less than {WAVE_MIN_SUPPORTS} kernel supports "
                        f"(8 h = {shortest:.4g} m at numerics.dx = {dx!r}); set wave_period >= {t_min:.3g} s "
                        f"or numerics.dx <= {L / (2.0 * WAVE_MIN_SUPPORTS * h_over_dx):.3g}")
    elif L < WAVE_FEW_SPACINGS * dx:
        warnings.warn(f"wavemaker.wave_period = {T!r}: its wavelength {L:.4g} m spans only {L / dx:.3g} "
                      f"particle spacings (numerics.dx = {dx!r}); SPH damps a wave this short "
                      f"(at least {WAVE_FEW_SPACINGS} are advised)", SceneWarning, stacklevel=3)


def _has_outline(b: dict) -> bool:
    """Whether geometry.outline can draw the body (what it lacks, _check_body_shape reports)."""
    if b.get("shape", "rectangle") == "polygon":
        return "vertices" in b
    return "width" in b and "height" in b


def _check_body_shape(b: dict, key: str, problems: list) -> bool:
    """A rectangle needs width and height, a polygon vertices forming a simple outline."""
    if b.get("shape", "rectangle") == "rectangle":
        missing = [k for k in ("width", "height") if k not in b]
        if missing:
            problems.append(f"{key}: missing {' and '.join(missing)}; a rectangle needs width and height (m)")
            return False
        if "vertices" in b:
            problems.append(f"{key}.vertices: only for shape = polygon (this body is a rectangle)")
        return True
    if "vertices" not in b:
        problems.append(f"{key}: missing vertices; a polygon needs at least three (x, y) vertices")
        return False
    for k in ("width", "height"):
        if k in b:
            problems.append(f"{key}.{k}: only for shape = rectangle (this body is a polygon)")
    v = np.asarray(b["vertices"], dtype=float)
    if abs(geometry.signed_area(v)) <= 0.0 or not geometry.is_simple(v):
        problems.append(f"{key}.vertices = {b['vertices']!r}: must outline a simple polygon "
                        "(no crossing edges, non-zero area), in order around it")
        return False
    return True


def _fill_mass_properties(b: dict, key: str, v, problems: list) -> None:
    """A free body's mass, inertia about its centre of gravity and that centre, per unit
    width, from its density (homogeneous) or as given; written into the document."""
    area, centroid = geometry.area_centroid(v)
    b.setdefault("center_of_gravity", list(centroid))
    if b.get("motion", "fixed") != "free":
        return
    if "density" in b and "mass" in b:
        problems.append(f"{key}: give density (a homogeneous body) or mass and inertia, not both")
        return
    if "density" in b:
        b["mass"] = b["density"] * area
        b["inertia"] = b["density"] * geometry.polar_moment(v, b["center_of_gravity"])
    elif "mass" not in b:
        problems.append(f"{key}: a free body needs its density (kg/m3) or its mass (kg/m) and inertia (kg m2/m)")
    elif "inertia" not in b and "roll" in b.get("dofs", ("roll",)):
        problems.append(f"{key}: inertia missing; a body free in roll needs its inertia about the "
                        "centre of gravity (kg m2/m)")
    else:
        b.setdefault("inertia", 1.0)  # unused: roll is locked


def _check_sinking_bodies(doc: dict, derived: dict, problems: list) -> None:
    """An unmoored body free in heave that is heavier than the water its represented volume
    displaces would sink onto the bed, where the model has no contact: refused before it
    gets there."""
    dx, rho0 = doc["numerics"]["dx"], doc["fluid"]["reference_density"]
    for i, b in enumerate(derived["bodies"]):
        if (b.get("motion") != "free" or "mass" not in b or "heave" not in b.get("dofs", ("heave",))
                or any(ml["body"] == b["name"] for ml in derived["moorings"]) or not _has_outline(b)):
            continue
        volume = abs(geometry.signed_area(geometry.outline(b, dx, (doc["water"]["x_min"], 0.0))))
        if b["mass"] > rho0 * volume:
            problems.append(f"bodies[{i}] ({b['name']}): mass {b['mass']:.4g} kg/m is more than the "
                            f"{rho0 * volume:.4g} kg/m of water its whole volume displaces ({volume:.4g} m2 as its "
                            f"particles represent it at dx = {dx!r}), so, free in heave and unmoored, it would sink "
                            f"onto the bed, which the model does not support; moor it, fix it, lock heave (dofs) "
                            f"or lighten it")


def _check_moorings(doc: dict, derived: dict, problems: list) -> None:
    """Each line: a free body, a fairlead on it, an anchor in the tank; the pretensions of
    the auto lines balance each body's net buoyancy in still water (docs/method.md 6.7)."""
    from sphtank.scenes import moorings as mooring
    from sphtank.theory.eos import hydrostatic_density

    tank, dx, depth = doc["tank"], doc["numerics"]["dx"], doc["water"]["depth"]
    bodies = {b["name"]: b for b in derived["bodies"]}
    free = sorted(n for n, b in bodies.items() if b.get("motion") == "free")
    names = [ml["name"] for ml in derived["moorings"]]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        problems.append(f"moorings: duplicate name(s) {', '.join(dup)}; names must be unique")
    ok_lines = []
    for i, ml in enumerate(derived["moorings"]):
        key = f"moorings[{i}] ({ml['name']})"
        b = bodies.get(ml["body"])
        if b is None or b.get("motion") != "free":
            problems.append(f"{key}.body = {ml['body']!r}: must name a free body "
                            f"({', '.join(map(repr, free)) or 'the scene has none'})")
            continue
        if ("anchor" in ml) == ("angle" in ml):
            problems.append(f"{key}: give either anchor (x, y) or angle (degrees), not {'both' if 'anchor' in ml else 'neither'}")
            continue
        if not _has_outline(b):
            continue
        v = geometry.outline(b, dx, (doc["water"]["x_min"], 0.0))
        xf, yf = ml["fairlead"]
        if not (geometry.contains(v, [xf], [yf])[0] or geometry.distance(v, [xf], [yf])[0] <= dx):
            problems.append(f"{key}.fairlead = {ml['fairlead']!r}: not on the body {ml['body']!r}; must be "
                            "inside its outline or within dx of it")
            continue
        if "angle" in ml:
            ml["anchor"] = list(mooring.anchor_on_bed(ml["fairlead"], ml.pop("angle")))
        xa, ya = ml["anchor"]
        if not (0.0 <= xa <= tank["length"] and 0.0 <= ya <= tank["height"]):
            problems.append(f"{key}.anchor = ({xa:.4g}, {ya:.4g}): outside the tank; the line is longer than the "
                            f"geometry allows (anchors need 0 <= x <= {tank['length']!r}, 0 <= y <= {tank['height']!r})")
            continue
        if ya >= depth:
            problems.append(f"{key}.anchor = ({xa:.4g}, {ya:.4g}): above the still water level; a taut mooring "
                            f"is anchored in the water, on or above the bed: must have 0 <= y < water.depth = {depth!r}")
            continue
        if math.hypot(xa - xf, ya - yf) < dx:
            problems.append(f"{key}: the line from fairlead to anchor is shorter than dx = {dx!r}")
            continue
        ok_lines.append(ml)
    for name in free:
        lines = [ml for ml in ok_lines if ml["body"] == name]
        if not lines or not any(ml.get("pretension", "auto") == "auto" for ml in lines):
            continue
        b = bodies[name]
        rho0, g, gamma = doc["fluid"]["reference_density"], doc["fluid"]["gravity"], doc["fluid"]["gamma"]
        a_sub, (xb, yb) = geometry.submerged(geometry.outline(b, dx, (doc["water"]["x_min"], 0.0)), depth)
        # the model's water is compressible: its hydrostatic density (method.md 2.6) at the
        # centroid of the submerged part, exact for a density linear in depth (0.3 % above
        # rho0 at case 2's body, +0.9 % on its net buoyancy)
        num = doc["numerics"]
        c0 = sound_speed(num["sound_speed_coefficient"], g, num["sound_speed_depth"])
        rho_b = float(hydrostatic_density(max(depth - yb, 0.0), rho0, tait_stiffness(c0, rho0, gamma), gamma, g))
        buoyancy = rho_b * g * a_sub
        xg = b["center_of_gravity"][0]
        fixed = [None if ml.get("pretension", "auto") == "auto" else ml["pretension"] for ml in lines]
        try:
            t0, _ = mooring.solve_pretensions([ml["fairlead"] for ml in lines], [ml["anchor"] for ml in lines],
                                              fixed, b["center_of_gravity"], buoyancy - b.get("mass", 0.0) * g,
                                              buoyancy * (xb - xg))
        except mooring.PretensionError as exc:
            problems.append(f"moorings of body {name!r}: {exc}")
            continue
        for ml, t in zip(lines, t0):
            ml["pretension"] = float(t)
    for i, ml in enumerate(ok_lines):
        t0 = ml.get("pretension", "auto")
        if t0 == "auto":
            continue
        length = math.hypot(ml["anchor"][0] - ml["fairlead"][0], ml["anchor"][1] - ml["fairlead"][1])
        if t0 / ml["stiffness"] >= length:
            problems.append(f"moorings ({ml['name']}).pretension = {t0:.4g}: leaves the line no rest length "
                            f"(T0 / stiffness >= its length {length:.4g} m at stiffness {ml['stiffness']:.4g} N/m)")


# ----------------------------------------------------------------------------- building
def from_dict(doc: dict) -> Scene:
    """Validate a scene document and build the frozen Scene."""
    d = validate(doc)
    derived = d.pop("_derived")
    out = d["output"]
    times = set(float(t) for t in out["snapshot_times"])
    if "snapshot_every" in out:
        n = int(math.floor(d["run"]["duration"] / out["snapshot_every"] + 1e-9))
        times.update(round(k * out["snapshot_every"], 12) for k in range(n + 1))
    num = d["numerics"]
    return Scene(
        name=d["name"],
        description=d.get("description", ""),
        tank=Tank(**d["tank"]),
        water=Water(**d["water"]),
        fluid=Fluid(**d["fluid"]),
        numerics=Numerics(**{**num, "boundary_correction": BoundaryCorrection(**num["boundary_correction"])}),
        run=Run(duration=d["run"]["duration"], max_steps=d["run"].get("max_steps")),
        output=Output(every=out["every"], snapshot_times=tuple(sorted(times)),
                      progress_every=out["progress_every"], checkpoint_every=out["checkpoint_every"],
                      probe_correction=out.get("probe_correction", "none")),
        probes=tuple(Probe(**p) for p in derived["probes"]),
        gauges=tuple(Gauge(**g) for g in d["gauges"]),
        wavemaker=Wavemaker(**{"stroke": None, "motion_file": None, "wave_height": None,
                               "wave_period": None, **d["wavemaker"]}) if "wavemaker" in d else None,
        damping=Damping(**d["damping"]) if "damping" in d else None,
        bodies=tuple(_body(b) for b in derived["bodies"]),
        moorings=tuple(Mooring(**{**ml, "fairlead": tuple(ml["fairlead"]), "anchor": tuple(ml["anchor"])})
                       for ml in derived["moorings"]),
        source=d,
        raw=copy.deepcopy(doc),
    )


def _body(b: dict) -> Body:
    b = dict(b)
    for key in ("center", "center_of_gravity", "shift"):
        if b.get(key) is not None:
            b[key] = tuple(b[key])
    if b.get("vertices") is not None:
        b["vertices"] = tuple(tuple(v) for v in b["vertices"])
    b["dofs"] = tuple(b.get("dofs", ()))
    return Body(**b)


def load(path: str | Path, overrides: dict | None = None, drop_late_snapshots: bool = False) -> Scene:
    """Read a scene YAML file, apply nested overrides (e.g. {"numerics": {"dx": 0.02}}), validate.
    With drop_late_snapshots (the command line's --set), overrides that shorten run.duration
    drop the file's output.snapshot_times past the new end, with one SceneWarning naming
    them; otherwise such times are refused like any other."""
    path = Path(path)
    if not path.exists():
        raise SceneError(f"scene file {str(path)!r} does not exist")
    if not path.is_file():
        raise SceneError(f"scene file {str(path)!r} is not a file")
    try:
        doc = read_yaml(path.read_text(encoding="utf-8"))
    except UnicodeDecodeError as exc:
        raise SceneError(f"scene file {str(path)!r} is not text (UTF-8 YAML): byte {exc.start} is "
                         f"0x{exc.object[exc.start]:02x}") from None
    except yaml.YAMLError as exc:
        raise SceneError(f"scene file {str(path)!r} is not valid YAML: {exc}") from None
    if overrides:
        doc = merge(doc, overrides)
        if drop_late_snapshots:
            _drop_late_snapshots(doc, overrides)
    wm = doc.get("wavemaker") if isinstance(doc, dict) else None
    if isinstance(wm, dict) and isinstance(wm.get("motion_file"), str):
        mf = Path(wm["motion_file"])
        if not mf.is_absolute():
            wm["motion_file"] = str((path.parent / mf).resolve())
    return from_dict(doc)


def _is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _drop_late_snapshots(doc: Any, overrides: dict) -> None:
    """Remove from doc the output.snapshot_times after run.duration when the overrides set
    run.duration but not output.snapshot_times; one SceneWarning names the times dropped.
    Anything malformed is left to validate, which names it."""
    import warnings

    run, out = overrides.get("run"), overrides.get("output")
    if not isinstance(run, dict) or "duration" not in run or (isinstance(out, dict) and "snapshot_times" in out):
        return
    duration = doc.get("run", {}).get("duration") if isinstance(doc.get("run"), dict) else None
    times = doc.get("output", {}).get("snapshot_times") if isinstance(doc.get("output"), dict) else None
    if not _is_number(duration) or not isinstance(times, list):
        return
    late = [t for t in times if _is_number(t) and t > duration]
    if not late:
        return
    doc["output"]["snapshot_times"] = [t for t in times if not (_is_number(t) and t > duration)]
    warnings.warn(f"output.snapshot_times {', '.join(f'{t!r}' for t in late)} s: after the end of the run "
                  f"(run.duration = {duration!r} s, overridden); dropped", SceneWarning, stacklevel=3)


def merge(base: dict, over: dict) -> dict:
    """Recursive dict merge: values of ``over`` replace those of ``base``."""
    out = copy.deepcopy(base)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def replace(scene: Scene, **overrides) -> Scene:
    """A new validated Scene with nested overrides applied to the document it was made from
    (so that derived defaults, such as water.x_max from tank.length, follow the overrides)."""
    return from_dict(merge(scene.raw, overrides))


__all__ = ["Scene", "SceneError", "SceneWarning", "read_yaml", "schema_errors", "load", "from_dict", "validate", "replace", "merge", "schema"]
