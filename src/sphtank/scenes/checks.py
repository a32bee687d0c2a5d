"""The checks of a scene that need more than one key (the scene must fit in its tank), one
function per section, and the values derived from it (docs/method.md 6): the bodies'
masses, inertias and centres of gravity, their move onto the particle lattice, the
mooring lines' anchors and pretensions, the probes' places on the bodies they sit on.

Every check appends `key = value: what would be valid` to a list of problems, so that a
scene's problems are all reported at once, before anything runs (scenes/load.py raises
them as one SceneError). The derived values are kept apart from the document, so that a
written scene reloads to the same scene.

Why about 500 lines: each check is short, but a scene has many sections; they stay
together so that every problem of a scene is found in one pass.
"""
from __future__ import annotations

import copy
import math

import numpy as np

from sphtank.scenes import geometry
from sphtank.scenes.errors import SceneError, SceneWarning
from sphtank.theory.eos import sound_speed, tait_stiffness

# (delta, h/dx, reset interval): Verlet's leapfrog density step with density diffusion at
# least delta, a kernel wider than h/dx and an Euler reset rarer than every N steps was
# measured unstable in still water (delta 0.1, h 2.5 dx, N 40; N 20, delta 0.05, h 2.0 dx
# and the symplectic scheme held)
VERLET_DIFFUSION_LIMIT = (0.1, 2.0, 20)


def _represented(b: dict, doc: dict):
    """The outline a body's particles represent (numerics.body_particles): snapped to the
    fluid lattice, or as given."""
    num = doc["numerics"]
    dx = num["dx"] if num.get("body_particles", "lattice") == "lattice" else None
    return geometry.outline(b, dx, (doc["water"]["x_min"], 0.0))


def check_geometry(doc: dict) -> dict:
    """The scene's cross-key checks and derived values: returns the bodies, moorings and
    probes with their derived values; raises SceneError (scenes/load.py) with every
    problem found."""
    problems = []
    _check_tank_and_water(doc, problems)
    _check_wavemaker(doc, problems)
    _check_damping(doc, problems)
    derived = _derive_bodies(doc, problems)
    _check_moorings(doc, derived, problems)
    _check_sinking_bodies(doc, derived, problems)
    _check_output(doc, problems)
    _check_numerics(doc, problems)
    _derive_probes(doc, derived, problems)
    _check_points(doc, derived, problems)
    if problems:
        raise SceneError("invalid scene:\n  " + "\n  ".join(problems))
    return derived


def _check_tank_and_water(doc: dict, problems: list) -> None:
    """The water inside its tank, a whole number of particle spacings in depth and length."""
    tank, water, num = doc["tank"], doc["water"], doc["numerics"]
    length, height, dx = tank["length"], tank["height"], num["dx"]
    wm = doc.get("wavemaker")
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


def _check_wavemaker(doc: dict, problems: list) -> None:
    """The wavemaker's wave or motion file, its absorption, its hinge and its room in the tank."""
    wm = doc.get("wavemaker")
    length, dx, num = doc["tank"]["length"], doc["numerics"]["dx"], doc["numerics"]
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
            if ab.get("gauge_offset", 0.0) - 0.5 * ab.get("gauge_width", 0.0) < 0.0:
                problems.append(f"wavemaker.absorption.gauge_width = {ab.get('gauge_width')!r}: the gauge would "
                                f"reach behind the paddle face; must be <= 2 gauge_offset = "
                                f"{2 * ab.get('gauge_offset', 0.0):.4g}")
        if wm.get("type", "piston") != "flap" and "stroke_height" in wm:
            problems.append("wavemaker.stroke_height: only for a flap (a piston's stroke is the same at every height)")
        if wm.get("type") == "flap" and "stroke_height" in wm and "stroke" not in wm:
            problems.append("wavemaker.stroke_height: needs wavemaker.stroke (the stroke given at that height)")
        if wm.get("type") == "flap" and wm.get("hinge_height", 0.0) >= doc["water"]["depth"]:
            problems.append(f"wavemaker.hinge_height = {wm['hinge_height']!r}: must be below the still "
                            f"water level (< water.depth = {doc['water']['depth']!r})")
        # a paddle without room behind it for its travel closes the tank's end instead of the
        # left wall (scenes.lattice.paddle_closes_tank): any x >= 0 is valid
        if wm["x"] >= length - 4 * dx:
            problems.append(f"wavemaker.x = {wm['x']!r}: must be < tank.length - 4 dx = {length - 4 * dx:.4g}")
        _warn_wave_limits(wm, doc["water"]["depth"])
        _check_wave_resolution(wm, doc["water"]["depth"], dx, num["h_over_dx"], problems)


def _check_damping(doc: dict, problems: list) -> None:
    """The damping zone inside the tank."""
    length, dx = doc["tank"]["length"], doc["numerics"]["dx"]
    dz = doc.get("damping")
    if dz is not None and dz["x_start"] >= length:
        problems.append(f"damping.x_start = {dz['x_start']!r}: must be < tank.length = {length!r}")
    elif dz is not None and dz["x_start"] + dz["length"] > length + 0.5 * dx:
        # the zone's strength ramps up over its length: past the end wall it never reaches full
        problems.append(f"damping.length = {dz['length']!r}: the zone from damping.x_start = {dz['x_start']!r} "
                        f"would end at {dz['x_start'] + dz['length']:.6g} m, beyond the end wall "
                        f"(tank.length = {length!r}); must be <= {length - dz['x_start']:.6g}")


def _derive_bodies(doc: dict, problems: list) -> dict:
    """Each body's shape checked against the tank, the paddle, the damping zone and the other
    bodies; its mass properties filled, and its centre of gravity and fairleads moved with
    the outline its particles represent (by at most dx/2). Returns the derived bodies and
    moorings."""
    length, dx = doc["tank"]["length"], doc["numerics"]["dx"]
    wm, dz = doc.get("wavemaker"), doc.get("damping")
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
        rep = _represented(b, doc)
        shift = (0.5 * (rep[:, 0].min() + rep[:, 0].max()) - 0.5 * (x0 + x1),
                 0.5 * (rep[:, 1].min() + rep[:, 1].max()) - 0.5 * (y0 + y1))
        b["shift"] = [float(shift[0]), float(shift[1])] if b.get("motion") == "free" else [0.0, 0.0]
        b["center_of_gravity"] = [b["center_of_gravity"][0] + b["shift"][0],
                                  b["center_of_gravity"][1] + b["shift"][1]]
        for ml in derived["moorings"]:
            if ml.get("body") == b["name"] and "fairlead" in ml:
                ml["fairlead"] = [ml["fairlead"][0] + b["shift"][0], ml["fairlead"][1] + b["shift"][1]]
        rig = b.get("rig") or {}
        if rig and b.get("motion") != "free":
            problems.append(f"{key}.rig: only for a free body (this one is fixed); set motion: free")
        if rig.get("point") is not None:
            b["rig"] = {**rig, "point": [rig["point"][0] + b["shift"][0], rig["point"][1] + b["shift"][1]]}
    return derived


def _check_output(doc: dict, problems: list) -> None:
    """The output times inside the run."""
    out = doc["output"]
    if out["every"] > doc["run"]["duration"]:
        problems.append(f"output.every = {out['every']!r}: longer than the run (run.duration = "
                        f"{doc['run']['duration']!r}), so run.nc would hold the start alone; must be <= "
                        f"{doc['run']['duration']!r}")
    for i, t in enumerate(out["snapshot_times"]):
        if t > doc["run"]["duration"]:
            problems.append(f"output.snapshot_times[{i}] = {t!r}: must be <= run.duration = "
                            f"{doc['run']['duration']!r}")


def _check_numerics(doc: dict, problems: list) -> None:
    """Combinations of numerics keys that do not run."""
    num = doc["numerics"]
    if num["boundary_correction"]["form"] == "mdbc" and num["density_diffusion"] <= 0.0:
        problems.append("numerics.boundary_correction.form = 'mdbc' needs numerics.density_diffusion > 0 "
                        "(e.g. 0.1): without it still water goes unstable at the bed within about 1 s "
                        "(docs/method.md 5.10)")
    if (num["boundary_correction"]["form"] == "mdbc" and num["density_diffusion"] > 0.0
            and num["density_diffusion_form"] == "antuono"):
        import warnings

        warnings.warn("numerics.density_diffusion_form = 'antuono' with boundary_correction.form = 'mdbc': "
                      "measured unstable in still water (dx = 0.04 m: a fluid particle at 894 kg/m3 at 5.3 s; "
                      "with shifting 0.21 sqrt(g d) of spurious flow after 20 s, docs/performance.md); "
                      "'fourtakas' over mdbc holds", SceneWarning, stacklevel=3)
    if num.get("spring_substeps") and num["integrator"] == "verlet":
        problems.append("numerics.spring_substeps = true needs a two-stage integrator "
                        "(numerics.integrator: symplectic, symplectic_pec or predictor_corrector; this scene has 'verlet', "
                        "which advances a body once a step; docs/method.md 7.11)")
    if (num["integrator"] == "verlet" and num["density_diffusion"] >= VERLET_DIFFUSION_LIMIT[0]
            and num["h_over_dx"] > VERLET_DIFFUSION_LIMIT[1] and num["verlet_reset_every"] > VERLET_DIFFUSION_LIMIT[2]):
        import warnings

        warnings.warn(f"numerics.integrator = 'verlet' with density_diffusion = {num['density_diffusion']!r}, "
                      f"h_over_dx = {num['h_over_dx']!r} and verlet_reset_every = {num['verlet_reset_every']!r}: "
                      "measured unstable in still water (delta 0.1, h = 2.5 dx, a reset every 40 steps: a density "
                      "checkerboard near the free surface stopped the run at 0.38 s; docs/method.md 7.5); "
                      "integrator: symplectic, or verlet_reset_every: 20, holds", SceneWarning, stacklevel=3)


def _derive_probes(doc: dict, derived: dict, problems: list) -> None:
    """Probes on a body keep their place relative to the rectangle its particles represent."""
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
            rep = _represented(b, doc)
            for axis, key in ((0, "x"), (1, "y")):
                lo, hi = nom[:, axis].min(), nom[:, axis].max()
                rlo, rhi = rep[:, axis].min(), rep[:, axis].max()
                p[key] = float(rlo + (p[key] - lo) * (rhi - rlo) / (hi - lo))


def _check_points(doc: dict, derived: dict, problems: list) -> None:
    """Probes and gauges inside the tank, in the water, outside the bodies, uniquely named."""
    length, height = doc["tank"]["length"], doc["tank"]["height"]
    wm = doc.get("wavemaker")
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


def paddle_reach(wm: dict, depth: float) -> float:
    """How far the paddle face goes behind its rest position at the still water level, m:
    half its stroke (theory), or the largest backward displacement of a motion file (a
    piston's, or (d - b) tan of a flap's angle; forward is +x, a flap turning clockwise)."""
    if "motion_file" in wm:
        from sphtank.scenes.motion_file import read_motion_file

        try:
            values = read_motion_file(wm["motion_file"])[:, 1]
        except ValueError:
            return 0.0  # reported by _check_wavemaker
        back = max(0.0, -float(values.min()))
        if wm.get("type", "piston") == "flap":
            back = (depth - wm.get("hinge_height", 0.0)) * np.tan(back)
        return back
    return 0.5 * _paddle_stroke(wm, depth)[0]


def _paddle_stroke(wm: dict, depth: float) -> tuple[float, str]:
    """The stroke (m, peak to peak at the still water level) the paddle will make and what it
    is: the given `stroke`, else Biesel's for the target wave (piston, with Madsen's term,
    or flap), 0 for a motion file (its own range is checked when it is read)."""
    from sphtank.theory import linear_waves

    if "stroke" in wm:
        if wm.get("type", "piston") == "flap" and "stroke_height" in wm:  # the stroke at the SWL
            return float(wm["stroke"]) * (depth - wm.get("hinge_height", 0.0)) / wm["stroke_height"], "stroke"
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
        r = b.get("corner_radius", 0.0) or 0.0
        if r > 0.5 * min(b["width"], b["height"]):
            problems.append(f"{key}.corner_radius = {r!r}: must be at most half the shorter side "
                            f"({0.5 * min(b['width'], b['height'])!r} m)")
            return False
        return True
    for k in ("corner_radius", "rounded_corners"):
        if k in b:
            problems.append(f"{key}.{k}: only for shape = rectangle (a polygon's corners are its vertices)")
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
        volume = abs(geometry.signed_area(_represented(b, doc)))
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
        v = _represented(b, doc)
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
        a_sub, (xb, yb) = geometry.submerged(_represented(b, doc), depth)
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
