"""Load and validate a scene (one case) into frozen dataclasses.

A scene is a YAML file checked against ``schemas/scene.schema.yaml`` (also reachable
as ``workflow/schemas/scene.schema.yaml``).  Every problem is reported before any
compute starts, as ``key = value: what would be valid``.  Units are SI and are
stated once, in the field comments below and in the schema's descriptions.
"""
from __future__ import annotations

import copy
import hashlib
import json
import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import yaml


class SceneError(ValueError):
    """A scene that cannot be run; the message names the key, the value and what is valid."""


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
    boundary_correction: BoundaryCorrection
    cells_per_support: int  # neighbour cells per 2h
    density_bound: float  # guard on |rho/rho0 - 1|, -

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


@dataclass(frozen=True)
class Probe:
    name: str
    x: float  # m
    y: float  # m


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
    shape: str  # rectangle
    center: tuple  # (x, y), m
    width: float  # m
    height: float  # m
    motion: str  # fixed

    @property
    def bounds(self):
        """(x_min, x_max, y_min, y_max) of the outline, m."""
        x, y = self.center
        return x - 0.5 * self.width, x + 0.5 * self.width, y - 0.5 * self.height, y + 0.5 * self.height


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
    source: dict = field(repr=False, compare=False, default_factory=dict)  # the validated YAML, defaults filled
    raw: dict = field(repr=False, compare=False, default_factory=dict)  # the document as given

    @property
    def c0(self) -> float:
        """Reference speed of sound, m/s (method.md 2.3)."""
        n = self.numerics
        return n.sound_speed_coefficient * math.sqrt(self.fluid.gravity * n.sound_speed_depth)

    @property
    def eos_b(self) -> float:
        """Tait stiffness B = c0^2 rho0 / gamma, Pa (method.md 2.2)."""
        return self.c0**2 * self.fluid.reference_density / self.fluid.gamma

    def hash(self) -> str:
        """Content hash of the validated scene (defaults filled), 16 hex digits."""
        text = json.dumps(self.source, sort_keys=True, default=str)
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    def to_yaml(self) -> str:
        return yaml.safe_dump(self.source, sort_keys=False)


# ----------------------------------------------------------------------------- schema
def schema() -> dict:
    """The scene schema as a dict."""
    text = resources.files("sphtank").joinpath("schemas/scene.schema.yaml").read_text()
    return yaml.safe_load(text)


def _path(error_path) -> str:
    parts = []
    for p in error_path:
        if isinstance(p, int):
            parts[-1] = f"{parts[-1]}[{p}]" if parts else f"[{p}]"
        else:
            parts.append(str(p))
    return ".".join(parts) or "<scene>"


def _describe(error) -> str:
    """One line per schema violation: key = value: what would be valid."""
    key = _path(error.absolute_path)
    v = error.validator
    s = error.schema
    if v == "additionalProperties":
        allowed = sorted(s.get("properties", {}))
        extra = sorted(set(error.instance) - set(allowed))
        return f"{key}: unknown key(s) {', '.join(map(repr, extra))}; valid keys: {', '.join(allowed)}"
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
    import jsonschema

    if not isinstance(doc, dict):
        raise SceneError(f"<scene> = {doc!r}: a scene must be a mapping of keys")
    sch = schema()
    validator = jsonschema.Draft202012Validator(sch)
    errors = sorted(validator.iter_errors(doc), key=lambda e: list(map(str, e.absolute_path)))
    if errors:
        raise SceneError("invalid scene:\n  " + "\n  ".join(_describe(e) for e in errors))
    doc = _fill_defaults(copy.deepcopy(doc), sch)
    doc["water"].setdefault("x_max", doc["tank"]["length"])
    if "absorption" in doc.get("wavemaker", {}):
        doc["wavemaker"]["absorption"].setdefault("gauge_offset", 5 * doc["numerics"]["dx"])
    if "wavemaker" in doc and doc["water"]["x_min"] < doc["wavemaker"]["x"]:
        doc["water"]["x_min"] = doc["wavemaker"]["x"]  # the water starts at the paddle face
    doc["numerics"].setdefault("sound_speed_depth", doc["water"]["depth"])
    _check_geometry(doc)
    return doc


def _check_geometry(doc: dict) -> None:
    """Checks that need more than one key: the scene must fit in its tank."""
    problems = []
    tank, water, num = doc["tank"], doc["water"], doc["numerics"]
    length, height, dx = tank["length"], tank["height"], num["dx"]
    if water["depth"] > height:
        problems.append(f"water.depth = {water['depth']!r}: deeper than the tank "
                        f"(tank.height = {height!r}); must be <= {height!r}")
    if water["x_max"] > length:
        problems.append(f"water.x_max = {water['x_max']!r}: must be <= tank.length = {length!r}")
    if water["x_min"] >= water["x_max"]:
        problems.append(f"water.x_min = {water['x_min']!r}: must be < water.x_max = {water['x_max']!r}")
    for key, size in (("tank.length", length), ("tank.height", height), ("water.depth", water["depth"])):
        if size < 4 * dx:
            problems.append(f"{key} = {size!r}: must hold at least 4 particle spacings "
                            f"(>= {4 * dx!r} at numerics.dx = {dx!r})")
    wm = doc.get("wavemaker")
    if wm is not None:
        if "motion_file" not in wm:
            for key in ("wave_height", "wave_period"):
                if key not in wm:
                    problems.append(f"wavemaker.{key}: missing; required unless wavemaker.motion_file is given")
        else:
            from .wavemaker import read_motion_file

            try:
                read_motion_file(wm["motion_file"])
            except ValueError as exc:
                problems.append(str(exc))
        ab = wm.get("absorption")
        if ab is not None:
            if wm.get("type", "piston") != "piston" or "motion_file" in wm:
                problems.append("wavemaker.absorption: only for a piston driven by theory "
                                "(wavemaker.type = piston, no motion_file)")
        if wm.get("type") == "flap" and wm.get("hinge_height", 0.0) >= doc["water"]["depth"]:
            problems.append(f"wavemaker.hinge_height = {wm['hinge_height']!r}: must be below the still "
                            f"water level (< water.depth = {doc['water']['depth']!r})")
        if wm["x"] < 3 * dx + 0.5 * wm.get("stroke", 0.0):
            problems.append(f"wavemaker.x = {wm['x']!r}: the paddle needs room behind it; must be >= "
                            f"3 dx + stroke/2 = {3 * dx + 0.5 * wm.get('stroke', 0.0):.4g}")
        if wm["x"] >= length - 4 * dx:
            problems.append(f"wavemaker.x = {wm['x']!r}: must be < tank.length - 4 dx = {length - 4 * dx:.4g}")
    dz = doc.get("damping")
    if dz is not None and dz["x_start"] >= length:
        problems.append(f"damping.x_start = {dz['x_start']!r}: must be < tank.length = {length!r}")
    boxes = []
    for i, b in enumerate(doc["bodies"]):
        key = f"bodies[{i}] ({b['name']})"
        x0, x1 = b["center"][0] - 0.5 * b["width"], b["center"][0] + 0.5 * b["width"]
        y0, y1 = b["center"][1] - 0.5 * b["height"], b["center"][1] + 0.5 * b["height"]
        for what, size in (("width", b["width"]), ("height", b["height"])):
            if size < 3 * dx:
                problems.append(f"{key}.{what} = {size!r}: narrower than three particle spacings "
                                f"(must be >= {3 * dx!r} at numerics.dx = {dx!r})")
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
            if x0 < o[1] and o[0] < x1 and y0 < o[3] and o[2] < y1:
                problems.append(f"{key}: overlaps bodies[{j}] ({name_o})")
        boxes.append((b["name"], (x0, x1, y0, y1)))
    out = doc["output"]
    for i, t in enumerate(out["snapshot_times"]):
        if t > doc["run"]["duration"]:
            problems.append(f"output.snapshot_times[{i}] = {t!r}: must be <= run.duration = "
                            f"{doc['run']['duration']!r}")
    for i, p in enumerate(doc["probes"]):
        if not (0.0 <= p["x"] <= length and 0.0 <= p["y"] <= height):
            problems.append(f"probes[{i}] ({p['name']}) at ({p['x']!r}, {p['y']!r}): outside the tank; "
                            f"must have 0 <= x <= {length!r} and 0 <= y <= {height!r}")
    for i, g in enumerate(doc["gauges"]):
        if not 0.0 <= g["x"] <= length:
            problems.append(f"gauges[{i}] ({g['name']}) x = {g['x']!r}: outside the tank; "
                            f"must be 0 <= x <= {length!r}")
    for kind in ("probes", "gauges"):
        names = [p["name"] for p in doc[kind]]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            problems.append(f"{kind}: duplicate name(s) {', '.join(dup)}; names must be unique")
    if problems:
        raise SceneError("invalid scene:\n  " + "\n  ".join(problems))


# ----------------------------------------------------------------------------- building
def from_dict(doc: dict) -> Scene:
    """Validate a scene document and build the frozen Scene."""
    d = validate(doc)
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
                      progress_every=out["progress_every"], checkpoint_every=out["checkpoint_every"]),
        probes=tuple(Probe(**p) for p in d["probes"]),
        gauges=tuple(Gauge(**g) for g in d["gauges"]),
        wavemaker=Wavemaker(**{"stroke": None, "motion_file": None, "wave_height": None,
                               "wave_period": None, **d["wavemaker"]}) if "wavemaker" in d else None,
        damping=Damping(**d["damping"]) if "damping" in d else None,
        bodies=tuple(Body(**{**b, "center": tuple(b["center"])}) for b in d["bodies"]),
        source=d,
        raw=copy.deepcopy(doc),
    )


def load(path: str | Path, overrides: dict | None = None) -> Scene:
    """Read a scene YAML file, apply nested overrides (e.g. {"numerics": {"dx": 0.02}}), validate."""
    path = Path(path)
    if not path.exists():
        raise SceneError(f"scene file {str(path)!r} does not exist")
    try:
        doc = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise SceneError(f"scene file {str(path)!r} is not valid YAML: {exc}") from None
    if overrides:
        doc = merge(doc, overrides)
    wm = doc.get("wavemaker") if isinstance(doc, dict) else None
    if isinstance(wm, dict) and isinstance(wm.get("motion_file"), str):
        mf = Path(wm["motion_file"])
        if not mf.is_absolute():
            wm["motion_file"] = str((path.parent / mf).resolve())
    return from_dict(doc)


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


__all__ = ["Scene", "SceneError", "load", "from_dict", "validate", "replace", "merge", "schema"]
