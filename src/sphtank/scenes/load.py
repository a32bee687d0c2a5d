"""Load and validate a scene (one case) into frozen dataclasses.

A scene is a YAML file checked against ``scenes/schema.yaml`` (also reachable
as ``workflow/schemas/scene.schema.yaml``).  Every problem is reported before any
compute starts, as ``key = value: what would be valid``.  Units are SI and are
stated once, in the field comments below and in the schema's descriptions.

Why about 480 lines: most of it is the scene's frozen dataclasses, one per section of
schema.yaml, with each field's unit.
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

import yaml

from sphtank.scenes.checks import check_geometry
from sphtank.scenes.errors import SceneError, SceneWarning
from sphtank.theory.eos import sound_speed, tait_stiffness


class _SceneLoader(yaml.SafeLoader):
    """YAML as PyYAML reads it (1.1), except that a number in exponent form without a dot
    (1e6, 2E-3) is a float, as in YAML 1.2, rather than text: `stiffness: 1e6` means 1.0e+6."""


_SceneLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float", re.compile(r"^[-+]?(?:\d+\.?\d*|\.\d+)[eE][-+]?\d+$"), list("-+0123456789."))


def read_yaml(text: str) -> Any:
    """Parse a scene (or a --set value) with _SceneLoader."""
    return yaml.load(text, Loader=_SceneLoader)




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
class Shifting:
    enabled: bool  # shift the fluid after each step (method.md 3.10-3.12)
    coefficient: float  # A of (3.10), -
    anti_clumping: float  # R of (3.10), -
    anti_clumping_power: int  # n of (3.10)
    surface_threshold: float  # lambda below which the shift is tangential (3.11), -
    isolated_threshold: float  # lambda below which there is no shift (3.11), -
    max_shift: float  # bound on one step's shift, in dx (3.12)
    correct_velocity: bool  # the velocity follows the shift along its gradient (3.10)


@dataclass(frozen=True)
class Numerics:
    dx: float  # initial particle spacing, m
    h_over_dx: float  # smoothing length over spacing, -
    sound_speed_coefficient: float  # c0 / sqrt(g d), -
    sound_speed_depth: float  # d used in c0, m
    alpha: float  # artificial viscosity, -
    cfl: float  # Courant number, -
    integrator: str  # predictor_corrector | symplectic | symplectic_pec | verlet
    verlet_reset_every: int  # steps between Verlet's Euler resets
    xsph_epsilon: float  # XSPH factor, - (0 = off)
    density_diffusion: float  # delta-SPH coefficient, - (0 = off)
    density_diffusion_form: str  # fourtakas | molteni_colagrossi | antuono (method.md 3.7-3.9)
    particle_mass: str  # hydrostatic (m = rho_initial dx^2) | reference (m = rho0 dx^2)
    negative_pressure: str  # near_boundaries | all | keep: which fluid the momentum equation clips at p = 0
    boundary_correction: BoundaryCorrection
    body_particles: str  # lattice | outline (method.md 4)
    shifting: Shifting
    cells_per_support: int  # neighbour cells per 2h
    density_bound: float  # guard on |rho/rho0 - 1|, -
    relaxation_time: float = 0.0  # damped settling of the fluid before t = 0, s (0 = none)
    relaxation_tau: float = 0.3  # its velocity damping time constant, s
    spring_step_fraction: float = 0.1  # a line's or rig spring's step bound, dt <= f sqrt(M / k) (7.8)
    spring_substeps: bool = False  # the lines and rigs in substeps inside a fluid step (7.11)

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
    ramp_shape: str = "smoothstep"  # smoothstep | linear (8.6)
    stroke_height: float | None = None  # flap: height above the hinge where `stroke` is given, m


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
    corner_radius: float = 0.0  # rectangle: m, the radius of its rounded corners (0: sharp)
    rounded_corners: tuple = ("bottom_left", "bottom_right", "top_right", "top_left")  # which corners
    motion: str = "fixed"  # fixed | free
    dofs: tuple = ("sway", "heave", "roll")  # free body: the degrees of freedom that move
    mass: float | None = None  # kg per m width (filled from density when that is given)
    inertia: float | None = None  # about the centre of gravity, kg m2 per m width
    center_of_gravity: tuple | None = None  # (x, y), m (filled: centroid of the outline)
    density: float | None = None  # kg/m3, homogeneous body
    shift: tuple = (0.0, 0.0)  # m: a free body's move onto the fluid lattice (<= dx/2), CoG and fairleads included
    rig: dict = field(default_factory=dict)  # free body: springs, dampers, extra mass per dof (schema)

    def rig_constants(self):
        """(point (x, y) m, stiffness (sway, heave, roll), damping (sway, heave, roll), extra
        mass (sway, heave, roll)) of the body's rig; zeros where it has none."""
        rig = self.rig or {}
        point = tuple(rig.get("point") or self.center_of_gravity)
        k = tuple(float((rig.get(d) or {}).get("stiffness", 0.0)) for d in ("sway", "heave", "roll"))
        c = tuple(float((rig.get(d) or {}).get("damping", 0.0)) for d in ("sway", "heave", "roll"))
        e = tuple(float((rig.get("extra_mass") or {}).get(d, 0.0)) for d in ("sway", "heave", "roll"))
        return point, k, c, e

    def outline(self, dx: float | None = None, origin=(0.0, 0.0)):
        """Absolute vertices (n, 2), m; with dx (and the fluid lattice's origin) the
        outline its particles represent (geometry.outline)."""
        from sphtank.scenes.geometry import outline

        return outline({"shape": self.shape, "center": self.center, "width": self.width,
                        "height": self.height, "vertices": self.vertices, "corner_radius": self.corner_radius,
                        "rounded_corners": self.rounded_corners}, dx, origin)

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
    wm = doc.get("wavemaker")
    if isinstance(wm, dict) and wm.get("type") == "flap" and wm.get("second_order") is True:
        # the schema's default (true) is the piston's; said of a flap it would be ignored
        errors.append("wavemaker.second_order = true: second-order generation is the piston's only (Madsen, "
                      "method.md 8.4); a flap makes first-order waves here: remove the key or set it false")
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
    doc["_derived"] = check_geometry(doc)
    return doc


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
        numerics=Numerics(**{**num, "boundary_correction": BoundaryCorrection(**num["boundary_correction"]),
                             "shifting": Shifting(**num["shifting"])}),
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
    if b.get("rounded_corners") is not None:
        b["rounded_corners"] = tuple(b["rounded_corners"])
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
