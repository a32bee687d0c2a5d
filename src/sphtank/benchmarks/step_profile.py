"""Where a step's time goes (`sphtank bench --profile`): a benchmark, never a test.

Each configuration runs a whole short run (its `run.duration`, after a first model has
compiled the kernels) with every piece of a step timed from Python: the Model's methods
(rate evaluation, re-sort, density closure, step limits, boundary kinematics, body
accelerations), the integrator's update kernels, the free bodies' update, the absorbing
paddle's gauges and the damping zone.  Times are exclusive (a piece called inside another,
such as the equation of state inside a re-sort, counts once, for the outer one); what no
timer holds (the Python of prepare() and advance(), the displacement check) is `other`.
The timers cost a few microseconds a call, under 1 % of a step at dx = 0.01 m.

Configurations: the dam break at dx = 0.01 m, 0.25 s, on the workflow's default numerics
(benchmarks.numerics_sets "default") and at PySPH's settings (engine.PYSPH_SETTINGS), and
validation case 2 (piston with absorption, damping zone, moored box) at dx = 0.01 m, 0.3 s
from rest, on the default numerics; 2 threads.  `quick`: dx = 0.02 m.
"""
from __future__ import annotations

import time
from contextlib import contextmanager
from pathlib import Path

import numba

from sphtank import scenes
from sphtank.solver.model import Model

# category of each timed piece (the keys name what is wrapped: a Model method, a kernel of
# solver.integrators or solver.model, a method of the bodies or of the wavemaker)
CATEGORIES = {
    "evaluate": "rate evaluations",
    "sort": "re-sorts",
    "save_state": "integrator kernels", "euler_from": "integrator kernels",
    "symplectic_correct": "integrator kernels", "verlet_update": "integrator kernels",
    "close_density": "density closure",
    "add_gravity": "step limits",
    "move_boundaries": "paddle and body kinematics",
    "accelerate_bodies": "bodies", "bodies.save": "bodies", "bodies.advance_from_start": "bodies",
    "bodies.symplectic": "bodies", "bodies.euler_from": "bodies", "bodies.verlet": "bodies",
    "surface_elevation": "absorption", "wavemaker.start_step": "absorption", "wavemaker.end_step": "absorption",
    "damp_velocities": "damping zone",
}
MODEL_METHODS = ("evaluate", "sort", "close_density", "add_gravity", "move_boundaries", "accelerate_bodies")
INTEGRATOR_KERNELS = ("save_state", "euler_from", "symplectic_correct", "verlet_update")
MODEL_KERNELS = ("surface_elevation", "damp_velocities")
BODY_METHODS = ("save", "advance_from_start", "symplectic", "euler_from", "verlet")
WAVEMAKER_METHODS = ("start_step", "end_step")


class Timers:
    """Exclusive wall time and calls per name, nested calls subtracted from their caller."""

    def __init__(self):
        self.total, self.calls, self._stack = {}, {}, []

    def wrap(self, name, func):
        def timed(*args, **kwargs):
            self._stack.append(0.0)
            t0 = time.perf_counter()
            try:
                return func(*args, **kwargs)
            finally:
                elapsed = time.perf_counter() - t0
                inner = self._stack.pop()
                self.total[name] = self.total.get(name, 0.0) + elapsed - inner
                self.calls[name] = self.calls.get(name, 0) + 1
                if self._stack:
                    self._stack[-1] += elapsed
        return timed


@contextmanager
def _instrumented(model, timers):
    """Wrap the model's methods, the kernels the step calls through module globals, and the
    bodies' and wavemaker's methods in timers; undo it all afterwards."""
    from sphtank.solver import integrators, model as model_module

    saved = []
    for name in INTEGRATOR_KERNELS:
        saved.append((integrators, name, getattr(integrators, name)))
        setattr(integrators, name, timers.wrap(name, getattr(integrators, name)))
    for name in MODEL_KERNELS:
        saved.append((model_module, name, getattr(model_module, name)))
        setattr(model_module, name, timers.wrap(name, getattr(model_module, name)))
    for name in MODEL_METHODS:
        setattr(model, name, timers.wrap(name, getattr(model, name)))
    for owner, prefix, names in ((model.bodies, "bodies", BODY_METHODS),
                                 (model.wavemaker, "wavemaker", WAVEMAKER_METHODS)):
        for name in names if owner is not None else ():
            if hasattr(owner, name):
                setattr(owner, name, timers.wrap(f"{prefix}.{name}", getattr(owner, name)))
    try:
        yield
    finally:
        for module, name, func in saved:
            setattr(module, name, func)


def profile_run(scene, threads=2) -> dict:
    """One configuration's row: the whole run of scene.run.duration with each piece timed."""
    numba.set_num_threads(threads)
    warm = Model(scene)  # compiles (or loads) every kernel outside the timing
    warm.advance(warm.prepare())
    m = Model(scene)
    m.sort()
    timers = Timers()
    duration = scene.run.duration
    with _instrumented(m, timers):
        t0 = time.perf_counter()
        m.initial_rates()
        while m.time < duration - 1e-12:
            m.advance(min(m.prepare(), duration - m.time))
        wall = time.perf_counter() - t0
    shares = {}
    for name, seconds in timers.total.items():
        cat = CATEGORIES[name]
        shares[cat] = shares.get(cat, 0.0) + seconds
    shares["other"] = wall - sum(shares.values())
    n = scene.numerics
    evaluate_s = timers.total.get("evaluate", 0.0)
    sort_s = timers.total.get("sort", 0.0)
    return {
        "case": scene.name, "dx_m": n.dx, "h_over_dx": n.h_over_dx, "integrator": n.integrator, "cfl": n.cfl,
        "density_diffusion": n.density_diffusion, "threads": threads, "particles": int(m.particles.n),
        "simulated_s": duration, "steps": m.steps, "evaluations": m.evaluations, "sorts": m.sorts,
        "evaluations_per_step": round(m.evaluations / max(m.steps, 1), 4),
        "wall_s": round(wall, 3), "ms_per_step": round(1e3 * wall / max(m.steps, 1), 4),
        "ms_per_evaluation": round(1e3 * evaluate_s / max(timers.calls.get("evaluate", 0), 1), 4),
        "ms_per_sort": round(1e3 * sort_s / max(timers.calls.get("sort", 0), 1), 4),
        "share": {k: round(v / wall, 4) for k, v in sorted(shares.items(), key=lambda kv: -kv[1])},
    }


def profile_scenes(cases, quick=False):
    """(label, scene) of each configuration (module docstring)."""
    from sphtank.benchmarks.engine import PYSPH_SETTINGS
    from sphtank.benchmarks.numerics_sets import NUMERICS_SETS

    dx = 0.02 if quick else 0.01
    cases = Path(cases)
    default = NUMERICS_SETS["default"]
    quiet = {"snapshot_times": []}
    pysph = scenes.merge(PYSPH_SETTINGS, {"numerics": {"dx": dx}})
    return [
        ("dam break, default numerics", scenes.load(cases / "dam_break.yaml", {
            "numerics": {**default, "dx": dx}, "run": {"duration": 0.25}, "output": quiet})),
        ("dam break, PySPH's settings", scenes.load(cases / "dam_break.yaml", pysph)),
        ("validation case 2 from rest, default numerics", scenes.load(cases / "peng2013.yaml", {
            "numerics": {**default, "dx": dx}, "run": {"duration": 0.3}, "output": quiet})),
    ]


def step_profile(cases, quick=False, threads=2) -> dict:
    """Every configuration's row, with provenance: what `sphtank bench --profile` writes."""
    from sphtank.provenance import provenance

    threads = min(threads, numba.config.NUMBA_NUM_THREADS)
    rows = []
    for label, scene in profile_scenes(cases, quick):
        row = {"configuration": label, **profile_run(scene, threads)}
        rows.append(row)
        top = ", ".join(f"{k} {100 * v:.1f} %" for k, v in list(row["share"].items())[:4])
        print(f"{label}: {row['particles']} particles, {row['steps']} steps, {row['ms_per_step']:.3f} ms/step, "
              f"{row['evaluations_per_step']:g} evaluations a step; {top}", flush=True)
    prov = provenance()
    prov.pop("scene_yaml", None)
    return {"benchmark": "step_profile", "quick": quick, "configurations": rows, "provenance": prov}


__all__ = ["Timers", "profile_run", "profile_scenes", "step_profile", "CATEGORIES"]
