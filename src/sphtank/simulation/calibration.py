"""Wave calibration in the empty tank (the paper's validation case 2): tune the piston stroke until
the wave height at the structure's position equals the target.

Each run measures the first-harmonic height H1 at x_target over the steady periods
(after the ramp, the travel of the wave group to the gauge and two more periods) and
rescales the stroke by H / H1; it stops within `tolerance` or after `max_runs` runs.
The reflection of the empty tank (damping zone) is measured by Goda & Suzuki's
two-point method on gauges a quarter wavelength apart around x_target.
"""
from __future__ import annotations

import json
import logging
import math
from pathlib import Path

import numpy as np

from sphtank import scenes
from sphtank.analysis.harmonics import harmonic
from sphtank.analysis.reflection import goda_suzuki
from sphtank.provenance import provenance
from sphtank.output.netcdf import write_text
from sphtank.simulation import Seconds, Simulation, TimeSeriesWriter
from sphtank.solver.model import Model
from sphtank.theory import linear_waves

log = logging.getLogger("sphtank")


def steady_window(scene, x_target):
    """(t0, t1) of steady waves at x_target (s): ramp + travel at Cg + 2 periods, to the end."""
    wm = scene.wavemaker
    cg = linear_waves.group_speed(wm.wave_period, scene.water.depth)
    t0 = wm.ramp_periods * wm.wave_period + (x_target - wm.x) / cg + 2.0 * wm.wave_period
    t1 = scene.run.duration
    if t1 - t0 < 5.0 * wm.wave_period:
        raise scenes.SceneError(
            f"run.duration = {t1!r}: too short to calibrate at x = {x_target!r}; steady waves start "
            f"at {t0:.2f} s and five periods are needed: must be >= {t0 + 5 * wm.wave_period:.2f} s")
    return t0, t1


def transfer_stroke(wm, depth, g=9.81):
    """(stroke, m, peak to peak, in the scene's convention; the transfer function's name) that
    linear theory gives the scene's wavemaker for its target wave: Biesel's piston (8.2) or
    flap for its hinge height (8.6, at the still water level, or at stroke_height above the
    hinge where the scene gives it)."""
    if wm.type == "flap":
        s = linear_waves.flap_stroke(wm.wave_height, wm.wave_period, depth, wm.hinge_height, g)
        z = depth - wm.hinge_height
        if wm.stroke_height is not None:
            return float(s) * wm.stroke_height / z, (f"Biesel flap, hinge {wm.hinge_height:g} m above the bed, "
                                                      f"stroke at {wm.stroke_height:g} m above the hinge (method.md 8.6)")
        return float(s), f"Biesel flap, hinge {wm.hinge_height:g} m above the bed, stroke at the still water level (method.md 8.6)"
    return float(linear_waves.piston_stroke(wm.wave_height, wm.wave_period, depth, g)), "Biesel piston (method.md 8.2)"


def calibrate(scene, x_target, tolerance=0.02, max_runs=4, out_dir=None):
    """Calibrate the stroke of scene's wavemaker for H at x_target (m) in the empty tank: the
    scene's bodies, their lines and probes are left out (and named in the record).  Returns
    a dict (also written as calibration.json in out_dir when given): `stroke_m` is the last
    run's stroke where it met the target within the tolerance, else that stroke rescaled by
    H / H1 (the linear estimate; `converged` false)."""
    wm = scene.wavemaker
    if wm is None:
        raise scenes.SceneError("wavemaker: missing; a calibration needs a wavemaker scene")
    if wm.motion_file is not None:
        raise scenes.SceneError("wavemaker.motion_file: a paddle driven from a file has no stroke to calibrate; "
                                "give wave_height and wave_period instead")
    removed = [b.name for b in scene.bodies]
    if removed:
        scene = scenes.replace(scene, bodies=[], moorings=[], probes=[])
    if out_dir is None:
        import tempfile
        out_dir = tempfile.mkdtemp(prefix="sphtank-calibration-")
    depth = scene.water.depth
    L = linear_waves.wavelength(wm.wave_period, depth)
    x_last = scene.tank.length - 0.25 * L  # the second gauge stands L/4 behind the target
    if not wm.x < x_target < x_last:
        raise scenes.SceneError(
            f"calibration x_target (--at; config.yaml calibration.x_target) = {x_target!r} m: it and the "
            f"gauge L/4 = {0.25 * L:.4g} m behind it must stand in the water, between the paddle "
            f"(wavemaker.x = {wm.x!r}) and the end wall "
            f"(tank.length = {scene.tank.length!r}); must be > {wm.x!r} and < {x_last:.4g}")
    t0, t1 = steady_window(scene, x_target)
    gauges = [scenes.Gauge("target", x_target), scenes.Gauge("quarter", x_target + 0.25 * L)]
    theory_stroke, transfer = transfer_stroke(wm, depth, scene.fluid.gravity)
    stroke = wm.stroke or theory_stroke
    runs = []
    for r in range(max_runs):
        sc = scenes.replace(scene, wavemaker={"stroke": stroke}, output={"snapshot_times": []})
        model = Model(sc)
        sim = Simulation(model, stop_time=sc.run.duration)
        writer = TimeSeriesWriter(model, Path(out_dir) / f"run{r}.nc", Seconds(sc.output.every),
                                  gauges=gauges, probes=())
        sim.outputs["series"] = writer
        sim.run()
        ds = writer.dataset()
        t = ds.time.values
        fit = harmonic(t, ds.elevation.sel(gauge="target").values, wm.wave_period, window=(t0, t1))
        h1 = 2.0 * float(fit.amplitude[0])
        sep = goda_suzuki(t, ds.elevation.sel(gauge="target").values,
                          ds.elevation.sel(gauge="quarter").values, x_target, x_target + 0.25 * L,
                          wm.wave_period, depth, window=(t0, t1))
        runs.append({"run": r, "stroke_m": stroke, "height_m": h1, "steps": model.steps,
                     "wall_s": round(sim.wall_time, 1), "reflection_coefficient": sep.reflection_coefficient,
                     "incident_height_m": sep.incident_height})
        log.info(f"calibration run {r}: stroke {stroke:.5f} m -> H1 = {h1:.5f} m "
                 f"(target {wm.wave_height} m), K_R = {sep.reflection_coefficient:.3f}")
        if abs(h1 / wm.wave_height - 1.0) <= tolerance:
            break
        stroke *= wm.wave_height / h1
    last = runs[-1]
    converged = abs(last["height_m"] / wm.wave_height - 1.0) <= tolerance
    result = {
        "case": scene.name, "wave_height_target_m": wm.wave_height, "wave_period_s": wm.wave_period,
        "depth_m": depth, "x_target_m": x_target, "window_s": [t0, t1], "tolerance": tolerance,
        "stroke_m": last["stroke_m"] if converged else stroke, "height_achieved_m": last["height_m"],
        "converged": converged, "paddle": wm.type, "transfer_function": transfer,
        "biesel_stroke_m": theory_stroke,
        **({"stroke_height_m": wm.stroke_height} if wm.type == "flap" and wm.stroke_height is not None else {}),
        "bodies_left_out": removed,
        "reflection_coefficient": last["reflection_coefficient"], "runs": runs,
        "dx_m": scene.numerics.dx, "scene_hash": scene.hash(),
        "provenance": {k: v for k, v in provenance().items()},
    }
    write_text(json.dumps(result, indent=2) + "\n", Path(out_dir) / "calibration.json")
    if not math.isfinite(result["height_achieved_m"]) or not np.isfinite(result["reflection_coefficient"]):
        raise RuntimeError(f"calibration of {scene.name} produced non-finite results: {runs}")
    return result


def calibration_scene(base_doc, period, height, x_target, numerics=None, name=None, overrides=None):
    """The empty tank for a wave (T in s, H in m) from a base scene document: a tank long
    enough for x_target + one wavelength of water + a damping zone of 1.5 L (to the cm,
    lengthened to a whole number of particle spacings of water behind the paddle), a
    duration that holds six steady periods at x_target, the scene `overrides` (the structure
    cases' absorbing paddle and integrator) and then the profile's numerics."""
    doc = scenes.merge(scenes.merge(base_doc, overrides or {}), {"numerics": numerics or {}})
    depth = doc["water"]["depth"]
    L = float(linear_waves.wavelength(period, depth))
    length = round(max(doc["tank"]["length"], x_target + 2.5 * L), 2)
    paddle_x = doc["wavemaker"]["x"]
    dx = doc["numerics"]["dx"]  # the water must fill whole cells (config): round up to them
    length = round(paddle_x + math.ceil((length - paddle_x) / dx - 1e-6) * dx, 6)
    t_steady = 2.0 * period * 2 + (x_target - paddle_x) / float(linear_waves.group_speed(period, depth))
    doc = scenes.merge(doc, {
        "name": name or f"waves_T{period:g}_H{height:g}",
        "tank": {"length": length},
        "wavemaker": {"wave_period": period, "wave_height": height},
        "damping": {"x_start": round(length - 1.5 * L, 3), "length": round(1.5 * L, 3)},
        "run": {"duration": round(t_steady + 6.0 * period, 2)},
        "output": {"snapshot_times": []},
        "gauges": [], "probes": []})
    doc["water"].pop("x_max", None)
    return scenes.from_dict(doc)
