"""Engine benchmark (`sphtank bench`): speed of the time loop, never a test.

Configurations (issue "Engine"): the still-water tank of validation case 2 (7 m x
0.6 m at dx = 0.01 m, about 42k fluid particles) on 1 and 2 threads, the dam break at
dx = 0.01 with h = 1.5 dx and h = 1.3 dx, and validation case 2 itself (peng2013: paddle,
damping zone, moored body) on 2 threads.  For each: particles, steps, dt,
wall time, particle-steps/s, directed neighbour pairs/s (full step and the rate
evaluation alone), compile time (apart) and the projected wall time of 20 s.

Each configuration is timed `repeats` times, round-robin over the configurations, so
that every one samples the host's slow and fast phases alike: the AMD EPYC host of
the 2-core AMD EPYC host moves a timing by 1.3-2x within minutes while showing no steal.  A row
gives the median of the repeats for each timing and, for the headline numbers, their
smallest and largest value (`<key>_min`, `<key>_max`).
"""
from __future__ import annotations

import copy
import time
from pathlib import Path

import numba
import numpy as np

from sphtank import scenes
from sphtank.solver.model import Model
from sphtank.provenance import provenance



def _scene(cases, name, dx, h_over_dx=1.5, integrator="verlet"):
    return scenes.load(Path(cases) / f"{name}.yaml", {
        "numerics": {"dx": dx, "h_over_dx": h_over_dx, "integrator": integrator},
        "output": {"snapshot_times": []}})


def measure(scene, steps, threads):
    """Time `steps` steps of a scene after a warm-up; return a result row."""
    from sphtank.solver.kernels.rates import count_pairs

    numba.set_num_threads(threads)
    t0 = time.perf_counter()
    model = Model(scene)
    model.advance(model.prepare())
    compile_s = time.perf_counter() - t0
    for _ in range(20):  # past the start-up transient
        model.advance(model.prepare())
    ev0, so0 = model.evaluations, model.sorts
    t0 = time.perf_counter()
    for _ in range(steps):
        model.advance(model.prepare())
    wall = time.perf_counter() - t0
    evals = model.evaluations - ev0
    counts = np.zeros(model.particles.n, dtype=np.int64)
    count_pairs(model.particles.x, model.particles.y, model.cell_of, model.cell_start, model.const, counts)
    pairs = int(counts.sum())
    # the rate evaluation alone, best of 20
    p = model.particles
    best = np.inf
    for _ in range(20):
        t1 = time.perf_counter()
        model.evaluate()
        best = min(best, time.perf_counter() - t1)
    # one re-sort (cell sort, permutation, neighbour lists), best of 10: the 300 steps from
    # rest above hold none, while a developed wave field re-sorts every 10-20 steps
    best_sort = np.inf
    for _ in range(10):
        t1 = time.perf_counter()
        model.sort()
        best_sort = min(best_sort, time.perf_counter() - t1)
    dt = model.last_dt
    per_step = wall / steps
    return {
        "case": scene.name, "dx_m": scene.numerics.dx, "h_over_dx": scene.numerics.h_over_dx,
        "integrator": scene.numerics.integrator, "threads": threads, "particles": int(p.n),
        "fluid_particles": int(np.count_nonzero(p.kind == 0)), "steps": steps, "dt_s": dt,
        "wall_s": round(wall, 4), "ms_per_step": round(1e3 * per_step, 4),
        "particle_steps_per_s": round(p.n * steps / wall),
        "directed_pairs_per_evaluation": pairs,
        "directed_pairs_per_s_full_step": round(pairs * evals / wall),
        "directed_pairs_per_s_rates_only": round(pairs / best),
        "evaluations_per_step": evals / steps, "sorts_per_step": (model.sorts - so0) / steps,
        "ms_per_sort": round(1e3 * best_sort, 3),
        "compile_s": round(compile_s, 2),
        # kernels from rest: a lower bound (no re-sorts, no outputs); see workflow_runs
        "projected_wall_s_for_20s": round(20.0 / dt * per_step, 1),
    }


WORKFLOW_CASES = tuple((profile, case) for profile in ("paper", "paper_paper_numerics")
                       for case in ("peng2013", "fixed_box", "study_lf0.63_T1.0_d1_10cm_rho700_floating")) + \
    (("quick", "peng2013"), ("quick_paper_numerics", "peng2013"))

# PySPH's dam_break_2d example (PySPH 1.0b2: Koshizuka & Oka's column, 1 m x 2 m in a 4 m
# tank) at its own settings, for a side-by-side timing: dx = 0.01 m, h = 1.3 dx,
# c0 = 10 sqrt(2 g H) = 62.6 m/s (H = 2 m), CFL 0.3, 0.25 s; the rest is dam_break.yaml's
PYSPH_SETTINGS = {"numerics": {"dx": 0.01, "h_over_dx": 1.3, "sound_speed_coefficient": 10.0 * 2.0 ** 0.5,
                               "cfl": 0.3}, "run": {"duration": 0.25}, "output": {"snapshot_times": []}}
PYSPH_COMMAND = ("{python} -m pysph.examples.dam_break_2d --openmp --dx 0.01 --tf 0.25 "
                 "--disable-output -d {out}")


def timed_run(scene, threads):
    """Wall time of a whole run of the scene's run.duration (the model's time loop with its
    re-sorts, no outputs), after a first model has compiled the kernels; a result row."""
    numba.set_num_threads(threads)
    warm = Model(scene)
    warm.advance(warm.prepare())
    model = Model(scene)
    duration = scene.run.duration
    t0 = time.perf_counter()
    while model.time < duration - 1e-12:
        model.advance(min(model.prepare(), duration - model.time))
    wall = time.perf_counter() - t0
    n = scene.numerics
    return {"case": scene.name, "dx_m": n.dx, "h_over_dx": n.h_over_dx, "c0_m_s": round(scene.c0, 2),
            "cfl": n.cfl, "integrator": n.integrator, "threads": threads, "particles": int(model.particles.n),
            "simulated_s": duration, "steps": model.steps, "sorts": model.sorts,
            "steps_per_sort": round(model.steps / max(model.sorts, 1), 2), "wall_s": round(wall, 3),
            "ms_per_step": round(1e3 * wall / model.steps, 4), "final_skin_over_h": round(model.skin / model.h, 3)}


def pysph_wall(threads, python=None):
    """Wall time (s) of PySPH's dam_break_2d at PYSPH_SETTINGS on `threads` OpenMP threads,
    after a first run that compiles it; None where `python` (default: this interpreter)
    cannot import pysph."""
    import os
    import subprocess
    import sys
    import tempfile

    python = python or sys.executable
    if subprocess.run([python, "-c", "import pysph"], capture_output=True).returncode != 0:
        return None
    env = {**os.environ, "OMP_NUM_THREADS": str(threads)}
    with tempfile.TemporaryDirectory() as out:
        cmd = PYSPH_COMMAND.format(python=python, out=out).split()
        subprocess.run(cmd, env=env, check=True, capture_output=True)  # compiles
        t0 = time.perf_counter()
        subprocess.run(cmd, env=env, check=True, capture_output=True)
        return time.perf_counter() - t0


def pysph_comparison(cases, threads=2, repeats=2, python=None):
    """The dam break at PySPH's settings, sphtank and (where it is installed) PySPH in
    alternating rounds on the same machine: each round's wall times and their ratio."""
    scene = scenes.load(Path(cases) / "dam_break.yaml", PYSPH_SETTINGS)
    rounds = []
    for _ in range(repeats):
        row = timed_run(scene, threads)
        row["pysph_wall_s"] = pysph_wall(threads, python)
        if row["pysph_wall_s"] is not None:
            row["pysph_wall_s"] = round(row["pysph_wall_s"], 3)
            row["pysph_over_sphtank"] = round(row["pysph_wall_s"] / row["wall_s"], 2)
        rounds.append(row)
        pysph = (f"; PySPH {row['pysph_wall_s']:.1f} s, {row['pysph_over_sphtank']:.1f} times as long"
                 if row["pysph_wall_s"] is not None else "; PySPH not installed")
        print(f"dam break at PySPH's settings (c0 {row['c0_m_s']} m/s, CFL {row['cfl']}, h = {row['h_over_dx']} dx, "
              f"{row['threads']} threads): {row['particles']} particles, {row['steps']} steps, {row['sorts']} re-sorts, "
              f"{row['wall_s']:.2f} s{pysph}")
    return rounds


def workflow_runs(results, cases=WORKFLOW_CASES):
    """What the workflow's own runs of these cases took (results/<profile>/cases/<case>/
    run.nc, where present): wall time, steps, re-sorts, ms per step.  These are whole runs
    with every output, against which the projections from rest above are lower bounds."""
    import xarray as xr

    out = []
    for profile, case in cases:
        path = Path(results) / profile / "cases" / case / "run.nc"
        if not path.is_file():
            continue
        with xr.open_dataset(path) as run:
            a = run.attrs
            if a.get("status") != "completed":
                continue
            steps, sorts, wall = int(a["steps"]), int(a["sorts"]), float(a["wall_time_s"])
            out.append({"profile": profile, "case": case, "dx_m": float(a["dx_m"]),
                        "h_over_dx": round(float(a["h_m"]) / float(a["dx_m"]), 6),
                        "integrator": str(a.get("integrator", "?")),
                        "particles": int(a["particles"]), "simulated_s": float(a["simulated_time_s"]),
                        "wall_s": wall, "steps": steps, "sorts": sorts,
                        "steps_per_sort": round(steps / max(sorts, 1), 2),
                        "ms_per_step": round(1e3 * wall / steps, 3),
                        "git_commit": str(a.get("git_commit", "?")), "threads": int(a.get("numba_threads", 0)),
                        "source": str(path)})
    return out


# timings that vary with the host's phase: a row holds their median over the repeats
TIMED = ("wall_s", "ms_per_step", "particle_steps_per_s", "directed_pairs_per_s_full_step",
         "directed_pairs_per_s_rates_only", "ms_per_sort", "projected_wall_s_for_20s")
# of those, the ones whose smallest and largest value a row gives too
RANGED = ("ms_per_step", "particle_steps_per_s", "directed_pairs_per_s_rates_only",
          "projected_wall_s_for_20s")


def combine_repeats(repeats):
    """One row from the rows of repeated timings of one configuration: the first row's
    description (particles, pairs, dt: the same in every repeat; its compile time, the
    first build being the one that may compile), the median of each TIMED value, the
    smallest and largest of each RANGED one, and `repeats`."""
    row = dict(repeats[0])
    for key in TIMED:
        values = np.array([r[key] for r in repeats], dtype=float)
        median = float(np.median(values))
        row[key] = round(median) if isinstance(repeats[0][key], int) else round(median, 4)
        if key in RANGED:
            row[f"{key}_min"] = type(repeats[0][key])(values.min())
            row[f"{key}_max"] = type(repeats[0][key])(values.max())
    row["repeats"] = len(repeats)
    return row


def engine_configurations(cases, quick=False):
    """(scene, threads) of every engine configuration, in the order of engine.json."""
    dx = 0.02 if quick else 0.01
    out = [(_scene(cases, "still_water", dx), threads) for threads in (1, 2)
           if threads <= numba.config.NUMBA_NUM_THREADS]
    threads = min(2, numba.config.NUMBA_NUM_THREADS)
    out += [(_scene(cases, "dam_break", dx, h_over_dx=hd), threads) for hd in (1.5, 1.3)]
    # validation case 2 as the study runs it: piston with absorption, damping zone, a moored
    # free body (issue "Fast and accurate": 20 s of it at dx = 0.01 under 10 minutes)
    out.append((_scene(cases, "peng2013", dx), threads))
    # validation cases 1 and 2 on the workflow's default numerics (h = 2.5 dx, the symplectic
    # step in its one-evaluation form, diffusion; benchmarks.numerics_sets "default"), which is
    # what the profiles run
    out += [(_default_scene(cases, name, dx), threads) for name in ("fixed_box", "peng2013")]
    return out


def _default_scene(cases, name, dx):
    from sphtank.benchmarks.numerics_sets import NUMERICS_SETS

    numerics = {**NUMERICS_SETS["default"], "dx": dx}
    return scenes.load(Path(cases) / f"{name}.yaml", {"numerics": numerics, "output": {"snapshot_times": []}})


def engine_benchmark(cases, results, steps=200, quick=False, repeats=3):
    configurations = engine_configurations(cases, quick)
    timings = [[] for _ in configurations]
    for _ in range(repeats):  # round-robin: each configuration meets the host's phases alike
        for runs, (scene, threads) in zip(timings, configurations):
            runs.append(measure(scene, steps, threads))
    rows = [combine_repeats(runs) for runs in timings]
    for r in rows:
        print(f"{r['case']:12s} dx={r['dx_m']} h/dx={r['h_over_dx']} {r['integrator']} threads={r['threads']}: "
              f"{r['particles']} particles, median of {r['repeats']}: "
              f"{r['ms_per_step']:.2f} ms/step ({r['ms_per_step_min']:.2f}-{r['ms_per_step_max']:.2f}), "
              f"{r['particle_steps_per_s'] / 1e6:.2f} M particle-steps/s, "
              f"{r['directed_pairs_per_s_rates_only'] / 1e6:.0f} M pairs/s (rates; "
              f"{r['directed_pairs_per_s_rates_only_min'] / 1e6:.0f}-"
              f"{r['directed_pairs_per_s_rates_only_max'] / 1e6:.0f}), "
              f"{r['directed_pairs_per_s_full_step'] / 1e6:.0f} M pairs/s (step), "
              f"20 s in {r['projected_wall_s_for_20s']:.0f} s "
              f"({r['projected_wall_s_for_20s_min']:.0f}-{r['projected_wall_s_for_20s_max']:.0f})")
    runs = workflow_runs(results)
    for r in rows:
        # with the re-sorts of the workflow's developed run of the same case and dx, if any
        match = [w for w in runs if w["case"] == r["case"] and abs(w["dx_m"] - r["dx_m"]) < 1e-12
                 and abs(w["h_over_dx"] - r["h_over_dx"]) < 1e-9 and w["integrator"] == r["integrator"]]
        extra = ""
        if match:
            per_step = r["ms_per_step"] + r["ms_per_sort"] / match[0]["steps_per_sort"]
            r["projected_wall_s_for_20s_with_workflow_sorts"] = round(20.0 / r["dt_s"] * per_step / 1e3, 1)
            extra = (f"; with a re-sort every {match[0]['steps_per_sort']:.1f} steps as in the "
                     f"workflow's run, 20 s in {r['projected_wall_s_for_20s_with_workflow_sorts']:.0f} s")
        print(f"  {r['case']:12s} one re-sort {r['ms_per_sort']:.2f} ms{extra}")
    for w in runs:
        print(f"workflow run {w['source']}: {w['simulated_s']:g} s simulated in {w['wall_s']:.0f} s "
              f"({w['ms_per_step']:.2f} ms/step, a re-sort every {w['steps_per_sort']:.1f} steps; "
              f"commit {w['git_commit'][:10]})")
    prov = provenance()
    prov.pop("scene_yaml", None)
    return {"benchmark": "engine", "steps": steps, "repeats": repeats, "rows": rows,
            "workflow_runs": runs, "provenance": prov}


def feature_scenes(cases, dx=0.02):
    """The wave tank of case 2 built up feature by feature (issue "Fast and accurate",
    item 3): the same particles wherever possible, so that a feature's cost shows as the
    difference of ms per step.  The body is case 2's box (0.40 x 0.15 m at (2.95, 0.423)),
    fully submerged, so fixed, free and moored variants hold the same particles."""
    base = scenes.load(Path(cases) / "peng2013.yaml", {"numerics": {"dx": dx}, "output": {"snapshot_times": []}})
    doc = copy.deepcopy(base.source)
    for key in ("bodies", "moorings", "damping", "probes"):
        doc.pop(key, None)
    box = copy.deepcopy(base.source["bodies"][0])
    fixed = {**{k: v for k, v in box.items() if k not in ("mass", "inertia", "motion")}, "motion": "fixed"}
    variants = [
        ("tank (paddle, no damping zone, no body)", {}),
        ("+ damping zone", {"damping": base.source["damping"]}),
        ("+ damping + fixed body", {"damping": base.source["damping"], "bodies": [fixed]}),
        ("+ damping + free body", {"damping": base.source["damping"], "bodies": [box]}),
        ("+ damping + moored body", {"damping": base.source["damping"], "bodies": [box],
                                     "moorings": base.source["moorings"]}),
    ]
    out = []
    for label, extra in variants:
        d = copy.deepcopy(doc)
        d.update(copy.deepcopy(extra))
        d["name"] = "features"
        out.append((label, scenes.from_dict(d)))
    return out


def feature_benchmark(cases, steps=300, dx=0.02, repeats=3):
    """ms per step of each feature_scenes variant on 2 threads (best of `repeats`
    timings of `steps` steps, after a warm-up past the start-up transient)."""
    threads = min(2, numba.config.NUMBA_NUM_THREADS)
    rows = []
    for label, scene in feature_scenes(cases, dx):
        best = None
        for _ in range(repeats):
            r = measure(scene, steps, threads)
            if best is None or r["ms_per_step"] < best["ms_per_step"]:
                best = r
        best = {"variant": label, **best}
        rows.append(best)
        print(f"{label:42s} {best['particles']:6d} particles  {best['ms_per_step']:.3f} ms/step  "
              f"{best['particle_steps_per_s'] / 1e6:.2f} M particle-steps/s")
    base = rows[0]["ms_per_step"] / rows[0]["particles"]
    for r in rows:
        r["ms_per_step_per_particle_vs_tank"] = round(r["ms_per_step"] / r["particles"] / base, 4)
    prov = provenance()
    prov.pop("scene_yaml", None)
    return {"benchmark": "features", "dx_m": dx, "steps": steps, "repeats": repeats, "rows": rows,
            "provenance": prov}
