"""Command line: sphtank run | check | calibrate | inspect | bench.

Why about 520 lines: one argparse tree and the terminal output of each command (what
`check` prints before a run, the progress line, the refusals with their remedy), which
share the formatting helpers; the work itself is in the library each command calls."""
from __future__ import annotations

import argparse
import json
import logging
import math
import sys
import time
from pathlib import Path

log = logging.getLogger("sphtank")


class _Console(logging.StreamHandler):
    """The terminal's handler of the sphtank log: the plain message on stderr.  While a
    progress line is live on a TTY (attach it as .progress) the progress records are left
    out (the line shows them; run.log keeps them) and the line is erased before any other
    message, which the line's next redraw then follows."""

    def __init__(self, stream, level):
        super().__init__(stream)
        self.setLevel(level)
        self.setFormatter(logging.Formatter("%(message)s"))
        self.progress = None

    def emit(self, record):
        live = self.progress is not None and self.progress.tty
        if live and getattr(record, "progress", False):
            return
        if live:
            self.progress.clear()
        super().emit(record)


def _console() -> _Console | None:
    """The _Console handler main() put on the sphtank log (None when run otherwise)."""
    return next((h for h in log.handlers if isinstance(h, _Console)), None)


def _say(message: str):
    print(message, file=sys.stderr)


def _set_threads(n):
    import numba

    if n:
        numba.set_num_threads(min(int(n), numba.config.NUMBA_NUM_THREADS))
    return numba.get_num_threads()


def _overrides(pairs):
    """--set numerics.dx=0.02 --set run.duration=2 -> nested dict (values parsed as YAML)."""
    from sphtank.scenes import read_yaml

    import yaml

    out: dict = {}
    for item in pairs or []:
        key, sep, value = item.partition("=")
        parts = key.split(".")
        if not sep or not all(p.strip() for p in parts):
            _refuse(f"--set {item!r}: expected KEY=VALUE with a dotted key, e.g. --set numerics.dx=0.02")
        try:
            parsed = read_yaml(value)  # 1e-9 (no dot) is a number, in a list or mapping too
        except yaml.YAMLError as exc:
            _refuse(f"--set {item!r}: the value {value!r} is not valid YAML ({str(exc).splitlines()[0]})")
        node = out
        for part in parts[:-1]:
            node = node.setdefault(part, {})
            if not isinstance(node, dict):
                _refuse(f"--set {item!r}: {part!r} is given a value and sub-keys")
        node[parts[-1]] = parsed
    return out


def _refuse(message: str):
    print(f"sphtank: {message}", file=sys.stderr)
    raise SystemExit(2)


def _positive(kind):
    """An argparse type: a number of `kind` (int or float) > 0, refused with its value otherwise."""
    def parse(text):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r}: expected a {kind.__name__}") from None
        if not value > 0:
            raise argparse.ArgumentTypeError(f"{text!r}: must be > 0")
        return value
    return parse


def _out_dir(path) -> Path | None:
    """--out as a directory (made if missing); None, with the reason on stderr, if a file is there."""
    out = Path(path)
    if out.exists() and not out.is_dir():
        print(f"sphtank: --out {str(out)!r} is a file; give a directory (made if missing)", file=sys.stderr)
        return None
    out.mkdir(parents=True, exist_ok=True)
    return out


def _load(args):
    """The scene of args.case with its --set overrides; a --set run.duration that shortens
    the case drops the snapshot times past its end (with a warning).  Exit status 2 on an
    invalid scene."""
    from sphtank.scenes import SceneError, load

    try:
        return load(args.case, _overrides(args.set), drop_late_snapshots=True)
    except SceneError as exc:
        print(f"sphtank: {exc}", file=sys.stderr)
        raise SystemExit(2) from None


def _load_holding_warnings(args):
    """_load, with the warnings it gives held back instead of printed: (scene, messages)."""
    import warnings

    from sphtank.scenes import SceneWarning

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", SceneWarning)
        scene = _load(args)
    return scene, [str(w.message) for w in caught]


def _hydrostatics_line(scene, k):
    """A body's hydrostatics (scenes.hydrostatics) for `check`: displaced area and draft as
    its particles represent it, and for a free body where it floats without lines or rig."""
    from sphtank.scenes.hydrostatics import hydrostatics
    from sphtank.scenes.lattice import represented_outline

    b = scene.bodies[k]
    v = represented_outline(scene, k)
    mass = b.mass if b.mass is not None else 0.0
    cog = b.center_of_gravity if b.center_of_gravity is not None else tuple(v.mean(axis=0))
    h = hydrostatics(v, mass, cog, scene.water.depth, scene.fluid.reference_density)
    line = f"displaced area {h.displaced_area:.5g} m2/m, draft {h.draft:.4f} m as represented"
    if not b.is_free:
        return line
    if h.equilibrium_draft is None:
        return line + "; heavier than the water it can displace: it sinks"
    return (line + f"; floating free (no lines, no rig): draft {h.equilibrium_draft:.4f} m, heel "
            f"{h.equilibrium_heel:+.4f} rad, G {h.equilibrium_heave:+.4f} m from where it is set, "
            f"GM {h.metacentric_height:.4f} m" + (" (negative: unstable upright)" if h.metacentric_height < 0 else ""))


def _wave_line(wm, depth: float, dx: float) -> str:
    """The target wave by linear theory (method.md 8.1-8.4) against the particle spacing."""
    from sphtank.theory import linear_waves as lw

    T, H = wm.wave_period, wm.wave_height
    k = float(lw.wavenumber(T, depth))
    L, kd = 2.0 * math.pi / k, k * depth
    from sphtank.simulation.calibration import transfer_stroke

    biesel, _ = transfer_stroke(wm, depth)  # in the scene's convention (a flap's stroke_height)
    where = f" at {wm.stroke_height:g} m above the hinge" if wm.type == "flap" and wm.stroke_height else ""
    stroke = (f"stroke {wm.stroke:.4g} m{where} (Biesel {biesel:.4g} m)" if wm.stroke
              else f"Biesel stroke {biesel:.4g} m")
    return (f"wave: T = {T} s, H = {H} m, L = {L:.4g} m ({L / dx:.0f} dx), H = {H / dx:.2g} dx, kd = {kd:.3g}, "
            f"H/L = {H / L:.3g} ({H / float(lw.breaking_limit(T, depth)):.0%} of Miche's limit), {stroke}")


def _machine_memory() -> int:
    """This machine's memory, bytes (0 when unknown)."""
    import os

    try:
        return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return 0


def _estimate_or_refuse(scene, force: bool, info=_say, warn=_say):
    """Say (info) what a run would need, before anything is allocated; refuse (exit status
    2, on stderr) a case that needs more than half this machine's memory unless force; warn
    of a run of more than 5 million steps, naming what sets its time step."""
    from sphtank.scenes.lattice import estimate

    e = estimate(scene)
    mem = _machine_memory()
    info(f"sphtank: {scene.name}: about {e['particles']} particles, {e['memory_bytes'] / 2**20:.0f} MiB"
         + (f" of this machine's {mem / 2**30:.1f} GiB" if mem else "")
         + f", dt about {e['dt']:.3g} s ({e['dt_limit']}), {e['steps']} steps")
    if mem and e["memory_bytes"] > 0.5 * mem and not force:
        print(f"sphtank: {scene.name} would need {e['memory_bytes'] / 2**30:.1f} GiB, more than half of this "
              f"machine's {mem / 2**30:.1f} GiB (numerics.dx = {scene.numerics.dx}): coarsen numerics.dx, "
              f"shorten the tank, or pass --force", file=sys.stderr)
        raise SystemExit(2)
    if e["steps"] > 5_000_000 or e["dt"] < 0.1 * e["dt_cfl"]:
        warn(f"sphtank: warning: {e['steps']} steps for {scene.run.duration:g} s of simulation; the time step "
             f"{e['dt']:.3g} s is set by {e['dt_limit']}"
             + (f", {e['dt_cfl'] / e['dt']:.0f} times below what the fluid needs" if e["dt"] < e["dt_cfl"] else ""))


def cmd_check(args):
    """Validate a scene and print what a run would cost."""
    from sphtank.solver.model import Model

    scene = _load(args)
    _estimate_or_refuse(scene, args.force)
    threads = _set_threads(args.threads)
    t0 = time.perf_counter()
    model = Model(scene)
    dt = model.prepare()
    compile_s = time.perf_counter() - t0
    model.advance(dt)
    n_probe = 20
    t0 = time.perf_counter()
    for _ in range(n_probe):
        model.advance(model.prepare())
    per_step = (time.perf_counter() - t0) / n_probe
    # the steps from rest hold no re-sort; developed waves re-sort every 10-30 steps
    # (case 2 at dx = 0.01: 11-30, docs/performance.md), a violent flow every few
    sort_s = []
    for _ in range(3):
        t0 = time.perf_counter()
        model.sort()
        sort_s.append(time.perf_counter() - t0)
    per_sort = sorted(sort_s)[1]
    relax = scene.numerics.relaxation_time
    steps = (scene.run.duration + relax) / dt
    c = model.particles.counts()
    print(f"scene {scene.name}: valid ({scene.hash()})")
    print(f"  particles: {c['total']} (fluid {c['fluid']}, wall {c['wall']}, paddle {c['paddle']}, body {c['body']})")
    print(f"  dx = {scene.numerics.dx} m, h = {scene.numerics.h:.4g} m, c0 = {scene.c0:.4g} m/s, "
          f"B = {scene.eos_b:.4g} Pa, integrator {scene.numerics.integrator}")
    wm = scene.wavemaker
    if wm is not None and wm.motion_file is None and wm.wave_period:
        print("  " + _wave_line(wm, scene.water.depth, scene.numerics.dx))
    for k, b in enumerate(scene.bodies):
        if b.is_free:
            print(f"  body {b.name}: free in {', '.join(b.dofs) or 'nothing'}; mass {b.mass:.4g} kg/m, "
                  f"inertia {b.inertia:.4g} kg m2/m, centre of gravity ({b.center_of_gravity[0]:.4f}, "
                  f"{b.center_of_gravity[1]:.4f}) m (moved {b.shift[0]:+.4f}, {b.shift[1]:+.4f} m onto the lattice)")
        else:
            print(f"  body {b.name}: fixed")
        print("    " + _hydrostatics_line(scene, k))
    for ml in scene.moorings:
        print(f"  line {ml.name} ({ml.body}): fairlead ({ml.fairlead[0]:.4f}, {ml.fairlead[1]:.4f}) m, anchor "
              f"({ml.anchor[0]:.4f}, {ml.anchor[1]:.4f}) m, length {ml.initial_length:.4f} m, "
              f"kt {ml.stiffness:.4g} N/m, pretension {ml.pretension:.4g} N/m")
    print(f"  first dt = {dt:.4e} s; about {steps:.0f} steps for {scene.run.duration} s"
          + (f" after {relax} s of relaxation before t = 0" if relax > 0 else ""))
    wall = [steps * (per_step + per_sort / every) for every in (30, 10)]
    print(f"  {per_step * 1e3:.2f} ms per step on {threads} thread(s) at rest, {per_sort * 1e3:.2f} ms per re-sort")
    print(f"  estimated wall time {steps * per_step:.0f} s from rest, {wall[0]:.0f}-{wall[1]:.0f} s with a "
          f"re-sort every 30-10 steps as in developed waves (+ {compile_s:.1f} s start-up; a violent flow "
          f"re-sorts more often and its dt shrinks)")
    return 0


def _previous_run(out: Path) -> tuple[str, str]:
    """What an output directory holds: ('finished', status), ('interrupted', where), or
    ('', '') for nothing of a run."""
    from sphtank.simulation.checkpoint import NAME

    run = out / "run.nc"
    if run.exists():
        import xarray as xr

        try:
            with xr.open_dataset(run, engine="netcdf4") as ds:
                status = str(ds.attrs.get("status", "?"))
                t = float(ds.attrs.get("simulated_time_s", float("nan")))
        except (OSError, ValueError) as exc:
            return "finished", f"unreadable ({exc})"
        return "finished", f"status {status}, t = {t:g} s"
    if (out / NAME).exists() or (out / "run.partial.nc").exists():
        return "interrupted", "an interrupted run (checkpoint and partial outputs)"
    return "", ""


def _clear_run(out: Path):
    """Remove a previous run's outputs and checkpoint from out (run.log is kept)."""
    from sphtank.simulation.checkpoint import NAME

    for name in ("run.nc", "fields.nc", "run.partial.nc", "fields.partial.nc", NAME, "checkpoint.pkl"):
        (out / name).unlink(missing_ok=True)


def cmd_run(args):
    """Run a scene into --out: with run.log (every log line, --quiet or not) and case.yaml."""
    scene, held = _load_holding_warnings(args) if args.quiet else (_load(args), [])
    out = _out_dir(args.out)
    if out is None:
        return 2
    kind, what = _previous_run(out)
    if args.force:
        _clear_run(out)
    elif kind == "finished":
        print(f"sphtank: --out {str(out)!r} holds a finished run ({what}); --force starts the case again "
              f"and replaces it, or give another --out", file=sys.stderr)
        return 2
    elif args.resume and kind != "interrupted":
        print(f"sphtank: --resume: --out {str(out)!r} holds no interrupted run to resume", file=sys.stderr)
        return 2
    handler = logging.FileHandler(out / "run.log")
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
    log.addHandler(handler)
    try:
        for message in held:
            log.warning(f"sphtank: warning: {message}")
        _estimate_or_refuse(scene, args.force, info=log.info, warn=log.warning)
        return _run(scene, out, args)
    finally:
        log.removeHandler(handler)
        handler.close()


def _run(scene, out: Path, args) -> int:
    """The run of cmd_run, its outputs in out; the exit status."""
    from sphtank.simulation.checkpoint import CheckpointError
    from sphtank.simulation import InstabilityError, Interrupted, Progress, from_scene

    threads = _set_threads(args.threads)
    (out / "case.yaml").write_text(scene.to_yaml())
    log.info(f"case {scene.name} ({scene.hash()}) on {threads} thread(s) -> {out}")
    try:
        sim = from_scene(scene, out, checkpoints=True)  # resumes an interrupted run of this scene
    except CheckpointError as exc:
        print(f"sphtank: {exc}", file=sys.stderr)
        return 2
    progress = Progress(scene.output.progress_every, terminal=not args.quiet)
    console = _console()
    if console is not None:
        console.progress = progress
    try:
        sim.run(progress=progress, signals=True)
    except InstabilityError as exc:
        print(f"sphtank: {exc}", file=sys.stderr)
        print(f"sphtank: results up to t = {exc.time:.4f} s are in {out}", file=sys.stderr)
        return 3
    except Interrupted as exc:
        print(f"sphtank: interrupted ({exc}); partial outputs in {out}; the same command resumes it",
              file=sys.stderr)
        return 130 if str(exc).startswith("SIGINT") else 143
    finally:
        if console is not None:
            console.progress = None
    log.info(f"done: {sim.model.steps} steps in {sim.wall_time:.1f} s")
    return 0


def cmd_calibrate(args):
    from sphtank.simulation.calibration import calibrate
    from sphtank.scenes import SceneError

    scene = _load(args)
    if _out_dir(args.out) is None:
        return 2
    _set_threads(args.threads)
    try:
        res = calibrate(scene, args.at, tolerance=args.tolerance, max_runs=args.max_runs, out_dir=args.out)
    except SceneError as exc:  # raised before the first run: no wavemaker, --at outside, too short
        print(f"sphtank: {exc}", file=sys.stderr)
        return 2
    if res["bodies_left_out"]:
        print(f"{scene.name}: calibrated in the empty tank: bodies {', '.join(res['bodies_left_out'])} "
              "(and their lines and probes) left out")
    print(f"{scene.name}: stroke {res['stroke_m']:.5f} m ({res['transfer_function']}: {res['biesel_stroke_m']:.5f} m) gives "
          f"H = {res['height_achieved_m']:.5f} m at x = {args.at} m (target {res['wave_height_target_m']} m) "
          f"after {len(res['runs'])} run(s); empty-tank K_R = {res['reflection_coefficient']:.3f}; "
          f"{'converged' if res['converged'] else 'NOT converged'} -> {Path(args.out) / 'calibration.json'}")
    return 0 if res["converged"] else 4


def cmd_inspect(args):
    import numpy as np
    import xarray as xr

    path = Path(args.file)
    if not path.is_file():
        print(f"sphtank: '{path}' does not exist (give a run.nc or fields.nc written by sphtank run)",
              file=sys.stderr)
        return 2
    try:
        ds = xr.open_dataset(path, engine="netcdf4")
    except (OSError, ValueError) as exc:
        print(f"sphtank: '{path}' is not a readable netCDF file ({exc})", file=sys.stderr)
        return 2
    with ds:
        print(ds)
        keys = ("case", "status", "git_commit", "git_dirty", "scene_hash", "dx_m", "steps",
                "wall_time_s", "numba_threads", "cpu")
        print("\nprovenance:")
        for k in keys:
            if k in ds.attrs:
                print(f"  {k}: {ds.attrs[k]}")
        series = [n for n, v in ds.data_vars.items() if v.dims[:1] == ("time",) and v.ndim <= 2 and v.size]
        if series:
            print(f"\ntime series, t = {float(ds.time[0]):.4g} to {float(ds.time[-1]):.4g} s "
                  f"({ds.sizes['time']} samples): min, max (NaN samples left out)")
        for name in series:
            v = ds[name]
            members = [(None, v)] if v.ndim == 1 else [(m, v.sel({v.dims[1]: m})) for m in v[v.dims[1]].values]
            for member, x in members:
                vals = np.asarray(x.values, dtype=float)
                finite = vals[np.isfinite(vals)]
                label = name if member is None else f"{name}[{member}]"
                rng = f"{finite.min():.6g}, {finite.max():.6g}" if finite.size else "no finite sample"
                nan = f" ({vals.size - finite.size} NaN)" if finite.size < vals.size else ""
                print(f"  {label}: {rng} {v.attrs.get('units', '')}{nan}")
    return 0


DEFAULT_BENCH = "results/benchmark/engine.json"


def cmd_bench(args):
    from sphtank.benchmarks.engine import engine_benchmark, feature_benchmark

    if args.profile:
        from sphtank.benchmarks.step_profile import step_profile

        result = step_profile(args.cases, quick=args.quick)
        path = Path(args.out if args.out != DEFAULT_BENCH else "results/benchmark/step_profile.json")
    elif args.features:
        result = feature_benchmark(args.cases, steps=args.steps, dx=0.02, repeats=args.repeats)
        path = Path(args.out if args.out != DEFAULT_BENCH else "results/benchmark/features.json")
    elif args.pysph:
        from sphtank.benchmarks.engine import PYSPH_COMMAND, PYSPH_SETTINGS, pysph_comparison
        from sphtank.provenance import provenance

        rounds = pysph_comparison(args.cases, threads=2, repeats=args.repeats, python=args.pysph_python)
        prov = provenance()
        prov.pop("scene_yaml", None)
        result = {"benchmark": "pysph_dam_break", "settings": PYSPH_SETTINGS, "pysph_command": PYSPH_COMMAND,
                  "rounds": rounds, "provenance": prov}
        path = Path(args.out if args.out != DEFAULT_BENCH else "results/benchmark/pysph_dam_break.json")
    else:
        result = engine_benchmark(args.cases, args.results, steps=args.steps, quick=args.quick, repeats=args.repeats)
        path = Path(args.out)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(result, indent=2) + "\n")
    print(f"written {path}")
    return 0


EXAMPLES = {
    None: """examples:
  sphtank check config/cases/peng2013.yaml
  sphtank run config/cases/peng2013.yaml --out runs/case2 --threads 2
  sphtank inspect runs/case2/run.nc
each command's --help lists its options and examples""",
    "run": """examples:
  sphtank run config/cases/peng2013.yaml --out runs/case2 --threads 2
  sphtank run config/cases/dam_break.yaml --out runs/db --set numerics.dx=0.01
  sphtank run config/cases/dam_break.yaml --out runs/db_short --set run.duration=0.5 --quiet
the same command resumes an interrupted run; --force starts it again""",
    "check": """examples:
  sphtank check config/cases/peng2013.yaml
  sphtank check config/cases/dam_break.yaml --set numerics.dx=0.01 --threads 2""",
    "calibrate": """examples:
  sphtank calibrate config/cases/wave_tank.yaml --at 2.95 --set run.duration=14 --out runs/cal""",
    "inspect": """examples:
  sphtank inspect runs/case2/run.nc
  sphtank inspect runs/db/fields.nc""",
    "bench": """examples:
  sphtank bench
  sphtank bench --quick --steps 50 --out runs/bench/engine.json
  sphtank bench --features
  sphtank bench --profile
  sphtank bench --pysph --pysph-python ~/pysph-env/bin/python""",
}


def main(argv=None):
    """The command line; returns the exit status.  The sphtank log goes to stderr (errors
    only with run --quiet) while the command runs."""
    args = _parser().parse_args(argv)
    return _with_console_log(args.func, args, quiet=getattr(args, "quiet", False))


def _parser() -> argparse.ArgumentParser:
    """The parser of the command line: its subcommands, their options and examples."""
    from sphtank import __version__

    parser = argparse.ArgumentParser(prog="sphtank", description=__doc__, epilog=EXAMPLES[None],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    def add(name, help):
        return sub.add_parser(name, help=help, description=help, epilog=EXAMPLES[name],
                              formatter_class=argparse.RawDescriptionHelpFormatter)

    def scene_args(p):
        p.add_argument("case", help="scene YAML file")
        p.add_argument("--set", action="append", metavar="KEY=VALUE",
                       help="override a scene value, e.g. --set numerics.dx=0.02 (repeatable)")
        p.add_argument("--threads", type=_positive(int), default=None, help="numba threads (default: all)")

    p = add("run", "run a scene: run.nc (time series) and fields.nc (snapshots)")
    scene_args(p)
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument("--quiet", action="store_true",
                   help="print nothing but errors (run.log keeps every line)")
    p.add_argument("--resume", action="store_true",
                   help="continue the interrupted run in --out from its checkpoint (also the default when one is there)")
    p.add_argument("--force", action="store_true",
                   help="start again: remove a previous run's outputs and checkpoint from --out; also run a case "
                        "larger than half this machine's memory")
    p.set_defaults(func=cmd_run)

    p = add("check", "validate a scene; print particle counts, h, c0, dt, wall time")
    scene_args(p)
    p.add_argument("--force", action="store_true", help="check a case larger than half this machine's memory")
    p.set_defaults(func=cmd_check)

    p = add("calibrate", "tune the paddle stroke in the empty tank -> calibration.json")
    scene_args(p)
    p.add_argument("--at", type=float, required=True, help="x of the structure, m, where H must match")
    p.add_argument("--out", required=True, help="output directory (calibration.json, one run.nc per run)")
    p.add_argument("--tolerance", type=_positive(float), default=0.02, help="relative tolerance on H (default 0.02)")
    p.add_argument("--max-runs", type=_positive(int), default=4)
    p.set_defaults(func=cmd_calibrate)

    p = add("inspect", "summarise a run.nc or fields.nc")
    p.add_argument("file")
    p.set_defaults(func=cmd_inspect)

    p = add("bench", "engine benchmark -> results/benchmark/engine.json")
    p.add_argument("--steps", type=_positive(int), default=200, help="timed steps per configuration")
    p.add_argument("--repeats", type=_positive(int), default=3,
                   help="timings of each configuration: the engine rows give their median and range "
                        "(round-robin over the configurations), --features the best (default 3)")
    p.add_argument("--quick", action="store_true", help="coarse tanks (dx = 0.02), for a smoke test")
    p.add_argument("--features", action="store_true",
                   help="feature cost: the case-2 tank with and without damping zone, fixed, free and "
                        "moored body (dx = 0.02) -> results/benchmark/features.json")
    p.add_argument("--profile", action="store_true",
                   help="where a step's time goes: the dam break (default numerics and PySPH's settings) and "
                        "validation case 2 from rest, each piece of a step timed (dx = 0.01, 2 threads) "
                        "-> results/benchmark/step_profile.json")
    p.add_argument("--pysph", action="store_true",
                   help="the dam break at PySPH's settings (dx = 0.01, h = 1.3 dx, c0 = 62.6 m/s, CFL 0.3, "
                        "0.25 s, 2 threads), and PySPH's dam_break_2d beside it where PySPH is installed, "
                        "in alternating rounds -> results/benchmark/pysph_dam_break.json")
    p.add_argument("--pysph-python", default=None,
                   help="the Python interpreter that has PySPH (default: this one)")
    p.add_argument("--out", default=DEFAULT_BENCH)
    p.add_argument("--cases", default="config/cases", help="the base scenes (default: config/cases of the checkout)")
    p.add_argument("--results", default="results",
                   help="the workflow's results, whose committed runs' times the report quotes (default: results)")
    p.set_defaults(func=cmd_bench)
    return parser


def _with_console_log(func, args, quiet: bool):
    """func(args) with the sphtank log on stderr (INFO and up; ERROR and up when quiet),
    the log's own level, handlers and propagation as they were afterwards."""
    console = _Console(sys.stderr, logging.ERROR if quiet else logging.INFO)
    level, propagate = log.level, log.propagate
    log.addHandler(console)
    log.setLevel(logging.INFO)
    log.propagate = False  # the console is the terminal's one copy of each message
    try:
        return func(args)
    finally:
        log.removeHandler(console)
        log.setLevel(level)
        log.propagate = propagate


if __name__ == "__main__":
    sys.exit(main())
