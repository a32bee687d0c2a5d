"""Simulation: a model, scheduled output writers and callbacks, and run().

    simulation = Simulation(model, stop_time=20.0)
    simulation.outputs["series"] = TimeSeriesWriter(model, "run.nc", every=Seconds(0.01))
    simulation.outputs["fields"] = SnapshotWriter(model, "fields.nc", every=Times([0, 10, 20]))
    simulation.run(progress=True)

The time step is shortened so that outputs land exactly on their times.  After
every step the guards check for non-finite values, particles through walls or
out of the domain, and densities beyond numerics.density_bound; a tripped guard
stops the run with an InstabilityError naming the time, step, particle and
quantity, after every writer has written what it has (status attribute "failed").
"""
from __future__ import annotations

import logging
import math
import sys
import time as _time
from pathlib import Path

import numpy as np

from sphtank import provenance
from sphtank.output.writers import FIELD_NAMES, SnapshotWriter, TimeSeriesWriter
from sphtank.scenes.lattice import paddle_closes_tank
from sphtank.simulation.schedules import Seconds, Times
from sphtank.solver.kernels import cache_use, checks
from sphtank.solver.integrators import current_state
from sphtank.solver.kinds import KIND_NAMES
from sphtank.solver.model import Model

log = logging.getLogger("sphtank")

class Interrupted(Exception):
    """The run stopped on request (SIGTERM, SIGINT) after a whole step; its outputs are
    partial and its checkpoint is current."""


class _stop_on_signals:
    """While the run runs, SIGTERM and SIGINT (and SIGHUP) ask it to stop after the step in
    progress; the previous handlers come back afterwards.  Only in the main thread."""

    SIGNALS = ("SIGTERM", "SIGINT", "SIGHUP")

    def __init__(self, sim):
        self.sim = sim
        self.saved = {}

    def __enter__(self):
        import signal
        import threading

        if threading.current_thread() is not threading.main_thread():
            return self
        for name in self.SIGNALS:
            sig = getattr(signal, name, None)
            if sig is not None:
                self.saved[sig] = signal.signal(sig, self._handle)
        return self

    def _handle(self, signum, frame):
        import signal

        self.sim.request_stop(signal.Signals(signum).name)

    def __exit__(self, *exc):
        import signal

        for sig, handler in self.saved.items():
            signal.signal(sig, handler)
        return False


class InstabilityError(RuntimeError):
    """The run went unstable; the message says when, where and what."""

    def __init__(self, message, time, step, particle, quantity):
        super().__init__(message)
        self.time, self.step, self.particle, self.quantity = time, step, particle, quantity


class Progress:
    """Progress of a run.  On a terminal (a TTY stream) one line of simulated time, steps/s
    and ETA, redrawn in place with '\\r' at most every half second and cut to the terminal's
    width (80 columns when it does not say); and a log line every few percent, marked
    `progress` (extra), so that a handler writing to the same terminal can leave it out
    (the command line's does).  Call clear() before other output takes the terminal's line."""

    COLUMNS = 80  # the terminal's width when the stream does not tell it
    REDRAW_S = 0.5  # wall time between redraws of the terminal line, s

    def __init__(self, every_percent: float = 5.0, stream=None, terminal=True):
        self.every = every_percent
        self.stream = stream if stream is not None else sys.stderr
        self.tty = terminal and hasattr(self.stream, "isatty") and self.stream.isatty()
        self.next_percent = every_percent
        self._last_tty = 0.0
        self._shown = 0  # characters of the line now drawn on the terminal
        self._logged_step = None  # the step of the last log line

    def __call__(self, sim, force=False):
        m = sim.model
        frac = m.time / sim.stop_time
        wall = _time.perf_counter() - sim.run_start_wall
        # rate and ETA from this run only: a resumed run starts at run_start_step / run_start_time,
        # and a relaxation before t = 0 is not part of it
        steps = m.steps - sim.run_start_step
        done = (m.time - sim.run_start_time) / (sim.stop_time - sim.run_start_time) \
            if sim.stop_time > sim.run_start_time else 1.0
        rate = steps / wall if wall > 0 else 0.0
        eta = wall * (1 - done) / done if done > 0 else math.inf
        if self.tty and (wall - self._last_tty > self.REDRAW_S or force):
            self._draw(self._terminal_line(sim, frac, rate, eta))
            self._last_tty = wall
            if force:
                self._shown = 0  # the last line stays: the run ends it with a newline
        if (100 * frac >= self.next_percent - 1e-9 or force) and m.steps != self._logged_step:
            self._logged_step = m.steps  # the last call (force) repeats no line of the same step
            line = (f"{sim.model.scene.name}: t = {m.time:.3f} / {sim.stop_time:.3f} s ({100 * frac:.0f} %), "
                    f"step {m.steps}, dt = {m.stable_dt:.2e} s, {rate:.0f} steps/s, ETA {eta:.0f} s")
            log.info(line, extra={"progress": True})
            while self.next_percent <= 100 * frac + 1e-9:
                self.next_percent += self.every
            return True
        return False

    def _terminal_line(self, sim, frac, rate, eta) -> str:
        """The short line for the terminal; a long case name loses its middle to make it fit."""
        m = sim.model
        rest = (f": t {m.time:.3f}/{sim.stop_time:g} s ({100 * frac:.0f} %), dt {m.stable_dt:.1e} s, "
                f"{rate:.0f} steps/s, ETA {self.clock(eta)}")
        room = max(self.columns() - 1 - len(rest), 9)
        name = sim.model.scene.name
        if len(name) > room:
            head = (room - 1) // 2
            name = name[:head] + "~" + name[len(name) - (room - 1 - head):]
        return name + rest

    @staticmethod
    def clock(seconds: float) -> str:
        """A duration in seconds as h:mm:ss (m:ss under an hour); '?' when not finite."""
        if not math.isfinite(seconds):
            return "?"
        minutes, s = divmod(int(round(seconds)), 60)
        h, minutes = divmod(minutes, 60)
        return f"{h}:{minutes:02d}:{s:02d}" if h else f"{minutes}:{s:02d}"

    def columns(self) -> int:
        """The terminal's width in columns (COLUMNS when the stream does not tell it)."""
        import os

        try:
            return os.get_terminal_size(self.stream.fileno()).columns or self.COLUMNS
        except (AttributeError, ValueError, OSError):
            return self.COLUMNS

    def _draw(self, text: str):
        """Redraw the terminal line in place, within columns() - 1 characters."""
        text = text[:self.columns() - 1]
        self.stream.write("\r" + text.ljust(self._shown))
        self.stream.flush()
        self._shown = len(text)

    def clear(self):
        """Erase the terminal line, if one is drawn (before other output takes the line)."""
        if self._shown:
            self.stream.write("\r" + " " * self._shown + "\r")
            self.stream.flush()
            self._shown = 0


# ----------------------------------------------------------------------------- simulation
class Simulation:
    def __init__(self, model: Model, stop_time: float, max_steps: int | None = None):
        self.model = model
        self.stop_time = float(stop_time)
        self.max_steps = max_steps
        self.outputs: dict = {}
        self.callbacks: dict = {}
        self.wall_start = None
        self.run_start_step = 0  # step and simulated time (s) at which this run (or resume) started
        self.run_start_time = 0.0
        self.run_start_wall = None  # perf_counter there (after any relaxation), s
        self.wall_time = 0.0
        self.resumed_wall_time = 0.0  # wall time of the runs before a resume, s
        self.status = "not started"
        self.stop_requested = ""  # set by request_stop (a signal): stop after this step
        self.provenance = None  # output.provenance() as the run (or resume) starts
        # every kernel module imported now, while the source is the run's: the end of the run
        # then only reads their counters (run_attrs), so a module edited during a long run
        # cannot stop it from writing its results
        cache_use()
        sc = model.scene
        self._guard_limits = checks.GuardLimits(sc.fluid.reference_density, sc.numerics.density_bound,
                                                model.bounds[0], model.bounds[1], model.bounds[2],
                                                0.5 * sc.numerics.dx, sc.tank.length,
                                                model.bounds[0] if paddle_closes_tank(sc) else 0.0)
        self._guard_scratch = checks.GuardScratch(np.zeros(checks.GUARD_CHUNKS, dtype=np.int64),
                                                  np.zeros(checks.GUARD_CHUNKS, dtype=np.int64),
                                                  np.zeros(checks.GUARD_CHUNKS))

    def run_attrs(self, status: str) -> dict:
        m = self.model
        loaded, compiled = cache_use()
        return {"status": status, "wall_time_s": round(self.wall_time, 3), "steps": int(m.steps),
                "pair_evaluations": int(m.evaluations), "sorts": int(m.sorts),
                "simulated_time_s": float(m.time), "stop_time_s": self.stop_time,
                "particles": int(m.particles.n),
                # kernel signatures loaded from numba's cache / compiled in this process
                # (bitwise equality between runs holds where both loaded: docs/performance.md)
                "numba_kernels_from_cache": loaded, "numba_kernels_compiled": compiled}

    def _check(self):
        m = self.model
        p = m.particles
        code, i, value = checks.guard(current_state(p), p.kind, self._guard_limits, self._guard_scratch)
        if code == checks.OK:
            return
        pid = int(p.pid[i])
        where = f"particle {pid} ({KIND_NAMES.get(int(p.kind[i]), 'body')}) at (x, y) = ({p.x[i]:.4f}, {p.y[i]:.4f}) m"
        if code == checks.NOT_FINITE:
            qty = FIELD_NAMES[int(value)]
            what = f"{qty} is not finite"
        elif code == checks.LEFT_DOMAIN:
            qty = "position"
            what = "left the domain"
        elif code == checks.THROUGH_WALL:
            qty = "position"
            what = "passed through a wall"
        else:
            qty = "rho"
            what = (f"density {value:.2f} kg/m3 deviates {abs(value / m.const.rho0 - 1):.3f} from rho0, "
                    f"beyond numerics.density_bound = {m.scene.numerics.density_bound}")
        msg = (f"run unstable at t = {m.time:.6f} s, step {m.steps} (dt = {m.last_dt:.3e} s): "
               f"{where}: {what}")
        raise InstabilityError(msg, m.time, m.steps, pid, qty)

    def _check_bodies(self):
        m = self.model
        what = m.bodies.problem(m.scene.tank)
        if what is not None:
            msg = f"run unstable at t = {m.time:.6f} s, step {m.steps} (dt = {m.last_dt:.3e} s): {what}"
            raise InstabilityError(msg, m.time, m.steps, -1, "body state")

    def _next_output_time(self) -> float:
        t = self.model.time
        nxt = self.stop_time
        for w in list(self.outputs.values()) + list(self.callbacks.values()):
            sched = getattr(w, "schedule", None)
            if sched is not None:
                nxt = min(nxt, sched.next_after(t))
        return nxt

    def _fire(self):
        t = self.model.time
        for w in list(self.outputs.values()) + list(self.callbacks.values()):
            sched = getattr(w, "schedule", None)
            if sched is not None and sched.due(t):
                w(self)

    def elapsed(self) -> float:
        """Wall time so far, including the runs before a resume, s."""
        return self.resumed_wall_time + (_time.perf_counter() - self.wall_start if self.wall_start else 0.0)

    def _finalize(self, status):
        self.status = status
        self.wall_time = self.elapsed()
        for w in self.outputs.values():
            w.finalize(self, status)

    def _relax(self, duration, tau):
        """The fluid's settling before t = 0 (Model.relax), under the run's guards."""
        m = self.model
        try:
            steps = m.relax(duration, tau, check=self._check)
        except InstabilityError as e:
            raise InstabilityError(f"during the relaxation before t = 0 ({e.time:.6f} s of "
                                   f"{duration} s): {e}", e.time, e.step, e.particle, e.quantity) from None
        log.info(f"relaxed the fluid for {duration} s before t = 0 (tau = {tau} s, {steps} steps)")

    def request_stop(self, reason: str):
        """Ask the run to stop after the step in progress (a signal handler's call): it then
        saves a checkpoint, writes its outputs as partial with status 'interrupted: reason'
        and raises Interrupted."""
        self.stop_requested = reason

    def _stop(self):
        reason = self.stop_requested
        cb = self.callbacks.get("checkpoint")
        if cb is not None and self.model.steps > 0:
            from sphtank.simulation.checkpoint import save

            save(self, cb.path)
        raise Interrupted(f"{reason} at t = {self.model.time:.6f} s, step {self.model.steps}"
                          + ("; resumable from its checkpoint" if cb is not None else ""))

    def run(self, progress: bool | Progress = False, signals=False):
        """Run to stop_time.  signals=True (the command line, the workflow): SIGTERM and
        SIGINT stop the run cleanly after the step in progress (request_stop) instead of
        killing it mid-step."""
        if signals:
            with _stop_on_signals(self):
                return self._run(progress)
        return self._run(progress)

    def _run(self, progress):
        m = self.model
        prog = progress if isinstance(progress, Progress) else (Progress(m.scene.output.progress_every)
                                                                 if progress else None)
        # the code that runs is the code at the start: a checkout edited while a case runs
        # must not mark its result dirty (or clean)
        self.provenance = provenance.provenance(m.scene)
        self.wall_start = self.run_start_wall = _time.perf_counter()
        self.run_start_step = m.steps
        self.run_start_time = m.time
        self.status = "running"
        try:
            if m.sorts == 0:
                m.sort()  # the cell list that probes and gauges read
            num = m.scene.numerics
            if m.steps == 0 and m.time == 0.0 and num.relaxation_time > 0.0:
                self._relax(num.relaxation_time, num.relaxation_tau)
                self.run_start_wall = _time.perf_counter()
            if m.steps == 0:
                m.initial_rates()  # the t = 0 sample's body loads and dt
                self._fire()
            while m.time < self.stop_time - 1e-12:
                if self.max_steps is not None and m.steps >= self.max_steps:
                    break
                dt_max = m.prepare()
                t_next = self._next_output_time()
                dt = min(dt_max, t_next - m.time)
                m.advance(dt)
                if abs(m.time - t_next) < 1e-9 * max(1.0, t_next):
                    m.time = t_next  # land exactly on output times
                self._check()
                if m.bodies is not None:
                    self._check_bodies()
                self._fire()
                if prog is not None and prog(self):
                    self._flush()
                if self.stop_requested:
                    self._stop()
            if prog is not None:
                prog(self, force=True)
                if prog.tty:
                    prog.stream.write("\n")
        except InstabilityError as exc:
            log.error(str(exc))
            self._finalize(f"failed: {exc}")
            raise
        except Interrupted as exc:
            log.warning(f"interrupted: {exc}")
            self._finalize(f"interrupted: {exc}")
            raise
        except BaseException as exc:  # KeyboardInterrupt too: keep what we have
            self._finalize(f"interrupted: {type(exc).__name__}: {exc}")
            raise
        self._finalize("completed")
        path = getattr(self, "checkpoint_path", None)
        if path is not None and Path(path).exists():
            Path(path).unlink()  # the finished outputs supersede it
        return self

    def _flush(self):
        """Write what the time-series writers have so far (a killed run keeps it)."""
        self.wall_time = self.elapsed()
        for w in self.outputs.values():
            if isinstance(w, TimeSeriesWriter):
                w.finalize(self, "running")


def from_scene(scene, out_dir, checkpoints=False) -> Simulation:
    """The standard simulation of a scene: run.nc and fields.nc in out_dir; with
    checkpoints=True also out_dir/checkpoint.npz every output.checkpoint_every seconds,
    and a resume from it when one of the same scene is there."""
    from sphtank.simulation.checkpoint import NAME, Checkpoint, restore

    out_dir = Path(out_dir)
    model = Model(scene)
    sim = Simulation(model, stop_time=scene.run.duration, max_steps=scene.run.max_steps)
    sim.outputs["series"] = TimeSeriesWriter(model, out_dir / "run.nc", Seconds(scene.output.every))
    if scene.output.snapshot_times:
        sim.outputs["fields"] = SnapshotWriter(model, out_dir / "fields.nc",
                                               Times(scene.output.snapshot_times))
    if checkpoints and scene.output.checkpoint_every > 0:
        path = out_dir / NAME
        sim.callbacks["checkpoint"] = Checkpoint(path, Seconds(scene.output.checkpoint_every))
        sim.checkpoint_path = path
        restore(sim, path)
    return sim


__all__ = ["Simulation", "TimeSeriesWriter", "SnapshotWriter", "Seconds", "Times", "Progress",
           "InstabilityError", "Interrupted", "from_scene"]
