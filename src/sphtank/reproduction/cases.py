"""The case matrix of the parameter study (paper Sec. 5),
generated from the parameter lists of config/config.yaml `study`, not written by hand.

Each case is one body (length lf, immersion d1 = still water level to top face, density,
floating on its two 60-degree lines or fixed) in one wave (T; H from the base scene).
A case that two studies share has one name, so it runs once.  The layout follows the
paper: gauges at multiples of L from the body's faces; the body's seaward face sits
`paddle_to_W1` + 1.27 L from the piston; the damping zone starts `W4_to_damping` behind
W4 and is `damping_length` L long; the run lasts until every gauge has held
`steady_periods` steady periods (analysis.study.steady_times).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from sphtank.analysis.study import steady_times
from sphtank.theory import linear_waves


@dataclass(frozen=True)
class StudyCase:
    body_length: float   # m
    wave_period: float   # s
    d1: float            # m, still water level to the top face (negative: top above it)
    density: float       # kg/m3
    structure: str       # "floating" (moored) or "fixed"
    snapshots: bool = False

    @property
    def name(self) -> str:
        return (f"study_lf{self.body_length:.2f}_T{self.wave_period:.1f}_d1_{100 * self.d1:.0f}cm"
                f"_rho{self.density:.0f}_{self.structure}")


def study_members(study_cfg):
    """{study: [(coords, StudyCase), ...]} in the order of the config's lists."""
    s = study_cfg["studies"]
    out = {}
    if "immersion" in s:
        c = s["immersion"]
        out["immersion"] = [({"d1": float(d1), "structure": st},
                             StudyCase(c["body_length"], c["wave_period"], float(d1), c["density"], st,
                                       c.get("snapshots", False)))
                            for st in c["structure"] for d1 in c["d1"]]
    if "length" in s:
        c = s["length"]
        rows = []
        for lf, T in c["pairs"]:
            L = float(linear_waves.wavelength(T, 0.6 if "depth" not in c else c["depth"]))
            rows.append(({"relative_length": round(lf / L, 4), "body_length": float(lf), "wave_period": float(T),
                          "wavelength": L},
                         StudyCase(float(lf), float(T), c["d1"], c["density"], "floating", c.get("snapshots", False))))
        out["length"] = rows
    if "density" in s:
        c = s["density"]
        out["density"] = [({"density": float(r)},
                           StudyCase(c["body_length"], c["wave_period"], c["d1"], float(r), "floating",
                                     c.get("snapshots", False)))
                          for r in c["density"]]
    return out


def study_cases(study_cfg):
    """{case name: StudyCase}: each case once (snapshots if any study that has it asks)."""
    cases = {}
    for rows in study_members(study_cfg).values():
        for _, case in rows:
            old = cases.get(case.name)
            if old is not None and old.snapshots and not case.snapshots:
                continue
            cases[case.name] = case
    return cases


def wave_name(case: StudyCase, waves, height):
    """The calibrated wave of config `waves` with this case's period and height."""
    for name, w in waves.items():
        if math.isclose(w["period"], case.wave_period) and math.isclose(w["height"], height):
            return name
    raise ValueError(f"study case {case.name}: no wave in config waves with period = {case.wave_period} s "
                     f"and height = {height} m; add one (e.g. study_T{case.wave_period:g}: "
                     f"{{period: {case.wave_period}, height: {height}}})")


def scene_overrides(case: StudyCase, study_cfg, base_doc, dx=None):
    """The scene document overrides (nested dict) that make base_doc this case; dx (m,
    default the base scene's) places the pressure probes one spacing off the faces."""
    depth = base_doc["water"]["depth"]
    paddle_x = base_doc["wavemaker"]["x"]
    ramp = base_doc["wavemaker"].get("ramp_periods", 2)
    T, lf, h = case.wave_period, case.body_length, study_cfg["body_height"]
    L = float(linear_waves.wavelength(T, depth))
    sea, lee = study_cfg["gauges_seaward"], study_cfg["gauges_leeward"]
    x_s = round(paddle_x + study_cfg["paddle_to_W1"] + max(sea.values()) * L, 3)   # seaward face
    x_l = x_s + lf
    gauges = [{"name": g, "x": round(x_s - a * L, 4)} for g, a in sea.items()]
    gauges += [{"name": g, "x": round(x_l + a * L, 4)} for g, a in lee.items()]
    x_damp = round(max(g["x"] for g in gauges) + study_cfg["W4_to_damping"], 3)
    damp_len = round(study_cfg["damping_length"] * L, 3)
    # a whole multiple of 0.04 m of water behind the piston: the lattice of every profile
    # (dx = 0.01, 0.02, 0.04) ends exactly at the end wall; the damping zone runs to it
    tank_length = round(paddle_x + math.ceil((x_damp + damp_len - paddle_x) / 0.04 - 1e-9) * 0.04, 3)
    y_top = depth - case.d1
    y_c, y_b = y_top - 0.5 * h, y_top - h
    xc = x_s + 0.5 * lf
    t_s = steady_times(paddle_x, x_s, [g["x"] for g in gauges], T, depth, ramp)
    duration = round(math.ceil((t_s.max() + study_cfg["steady_periods"] * T) / T) * T, 6)
    body = {"name": "box", "shape": "rectangle", "center": [round(xc, 4), round(y_c, 4)],
            "width": lf, "height": h}
    dx_probe = dx if dx is not None else base_doc["numerics"]["dx"]
    probes = []
    for i, (side, y) in enumerate((("above", y_top), ("below", y_b))):
        for j, fx in enumerate((-0.25, 0.0, 0.25)):
            probes.append({"name": f"P{3 * i + j + 1}", "x": round(xc + fx * lf, 4),
                           "y": round(y + (dx_probe if side == "above" else -dx_probe), 4), "body": "box"})
    doc = {
        "name": case.name,
        "description": (f"parameter study: lf = {lf} m, T = {T} s (lf/L = {lf / L:.2f}), d1 = {case.d1} m, "
                        f"density {case.density} kg/m3, {case.structure}"),
        "tank": {"length": tank_length},
        "wavemaker": {"wave_period": T},
        "damping": {"x_start": x_damp, "length": round(tank_length - x_damp, 4)},
        "run": {"duration": duration},
        "gauges": gauges,
        "probes": probes,
    }
    if case.structure == "floating":
        body.update(motion="free", density=case.density)
        k = study_cfg["mooring_stiffness"]
        doc["moorings"] = [
            {"name": "seaward", "body": "box", "fairlead": [round(x_s, 4), round(y_b, 4)], "angle": 120, "stiffness": k},
            {"name": "leeward", "body": "box", "fairlead": [round(x_l, 4), round(y_b, 4)], "angle": 60, "stiffness": k}]
    else:
        body.update(motion="fixed")
        # a fixed top near the still water level carries a film one or two particles thick
        # that, without density diffusion, loses density until the run stops (measured at
        # dx = 0.02: d1 = 2 cm fails at 0.46 s); config study.fixed_density_diffusion, where
        # given, sets the fixed bodies' delta-SPH apart from the numerics set's
        if "fixed_density_diffusion" in study_cfg:
            doc["numerics"] = {"density_diffusion": study_cfg["fixed_density_diffusion"]}
    doc["bodies"] = [body]
    return doc


def snapshot_times(case: StudyCase, duration, study_cfg):
    """Snapshot times (s) of a case that asks for them (Figs. 13 and 16): four phases
    t0 + k T/4 of one steady period, t0 = duration - n T (n = snapshot_periods_before_end),
    moved to the start of a run too short for that; () otherwise."""
    if not case.snapshots:
        return ()
    T = case.wave_period
    t0 = max(0.0, duration - study_cfg.get("snapshot_periods_before_end", 2) * T)
    return tuple(round(t0 + k * T / 4, 6) for k in range(4) if t0 + k * T / 4 <= duration + 1e-9)


__all__ = ["snapshot_times", "StudyCase", "study_members", "study_cases", "wave_name", "scene_overrides"]
