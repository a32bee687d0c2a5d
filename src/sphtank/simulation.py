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
import xarray as xr

from . import output
from .kernels import cache_use, checks
from .kernels.body import body_loads
from .kernels.interpolate import probe_pressure, surface_elevation
from .model import Model
from .particles import KIND_NAMES

log = logging.getLogger("sphtank")

FIELD_NAMES = ("x", "y", "vx", "vy", "rho")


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


# ----------------------------------------------------------------------------- schedules
class Seconds:
    """Every `interval` seconds of simulated time, starting at t = 0."""

    def __init__(self, interval: float):
        if not interval > 0:
            raise ValueError(f"output interval {interval!r}: must be > 0 s")
        self.interval = float(interval)

    def next_after(self, t: float) -> float:
        k = math.floor(t / self.interval + 1e-9) + 1
        return k * self.interval

    def due(self, t: float) -> bool:
        k = round(t / self.interval)
        return abs(t - k * self.interval) < 1e-9


class Times:
    """At the given times (s)."""

    def __init__(self, times):
        self.times = sorted(float(t) for t in times)

    def next_after(self, t: float) -> float:
        for s in self.times:
            if s > t + 1e-9:
                return s
        return math.inf

    def due(self, t: float) -> bool:
        return any(abs(t - s) < 1e-9 for s in self.times)


# ----------------------------------------------------------------------------- writers
class TimeSeriesWriter:
    """Gauges, pressure probes and global diagnostics at scheduled times -> run.nc."""

    def __init__(self, model: Model, path, every, gauges=None, probes=None, attrs=None):
        sc = model.scene
        self.model = model
        self.path = Path(path)
        self.schedule = every
        self.gauges = tuple(gauges if gauges is not None else sc.gauges)
        self.probes = tuple(probes if probes is not None else sc.probes)
        self.gx = np.array([g.x for g in self.gauges], dtype=float)
        self.px = np.array([p.x for p in self.probes], dtype=float)
        self.py = np.array([p.y for p in self.probes], dtype=float)
        self._eta = np.zeros(len(self.gauges))
        self._pp = np.zeros(len(self.probes))
        self._pw = np.zeros(len(self.probes))
        self._g_corr = -model.k.gy if sc.output.probe_correction == "hydrostatic" else 0.0
        self.bodies = sc.bodies
        self._bxc = np.array([b.center[0] for b in self.bodies], dtype=float)
        self._byc = np.array([b.center[1] for b in self.bodies], dtype=float)
        self._loads = np.zeros((len(self.bodies), 3))
        rb = model.bodies
        if rb is not None:  # free bodies: loads about their moving centre of gravity
            for s_, k_ in enumerate(rb.members):
                self._bxc[k_], self._byc[k_] = rb.q0[s_, 0], rb.q0[s_, 1]
        self._bx0, self._by0 = self._bxc.copy(), self._byc.copy()
        self.rows = {k: [] for k in ("time", "step", "dt", "elevation", "pressure", "coverage", "loads",
                                     "motion", "velocity", "tension",
                                     "mass", "ke", "pe", "dev", "vmax", "n_fluid", "x_min", "x_max", "y_max",
                                     "paddle", "absorption")}
        self.attrs = dict(attrs or {})

    def __call__(self, sim):
        m = self.model
        p, k = m.p, m.k
        if self.gauges:
            surface_elevation(self.gx, p.x, p.y, p.rho, p.mass, m.pressure, p.kind, m.cell_start,
                              k, k.span, m.bounds[3], self._eta)
        if self.probes:
            probe_pressure(self.px, self.py, p.x, p.y, p.rho, p.mass, m.pressure, p.kind,
                           m.cell_start, k, k.span, self._g_corr, self._pp, self._pw)
        nb = len(self.bodies)
        motion = np.zeros((nb, 3))
        velocity = np.zeros((nb, 3))
        rb = m.bodies
        if rb is not None:
            for s_, k_ in enumerate(rb.members):
                self._bxc[k_], self._byc[k_] = rb.q[s_, 0], rb.q[s_, 1]
                motion[k_] = rb.q[s_] - rb.q0[s_]
                velocity[k_] = rb.v[s_]
            rb.line_forces()  # tensions at this state
        if self.bodies:
            body_loads(p.x, p.y, m.ax, m.ay, p.mass, p.kind, self._bxc, self._byc, self._loads)
        mass, ke, pe, dev, vmax, nf = checks.fluid_diagnostics(p.x, p.y, p.vx, p.vy, p.rho, p.mass,
                                                          p.kind, -k.gy, k.rho0)
        x_min, x_max, y_max = checks.fluid_extent(p.x, p.y, p.kind)
        r = self.rows
        r["time"].append(m.time)
        r["step"].append(m.steps)
        r["dt"].append(m.stable_dt)
        r["elevation"].append(self._eta - m.scene.water.depth)
        r["pressure"].append(self._pp.copy())
        r["coverage"].append(self._pw.copy())
        r["loads"].append(self._loads.copy())
        r["motion"].append(motion)
        r["velocity"].append(velocity)
        r["tension"].append(rb.tension.copy() if rb is not None else np.zeros(0))
        r["mass"].append(mass)
        r["ke"].append(ke)
        r["pe"].append(pe)
        r["dev"].append(dev)
        r["vmax"].append(vmax)
        r["n_fluid"].append(nf)
        r["x_min"].append(x_min)
        r["x_max"].append(x_max)
        r["y_max"].append(y_max)
        r["paddle"].append(m.paddle_motion)
        wm = m.wavemaker if m._absorbing else None
        r["absorption"].append((wm.last_eta_reflected, wm.last_signal, wm.correction) if wm is not None
                               else (math.nan,) * 3)

    def state(self):
        return {k: list(v) for k, v in self.rows.items()}

    def load_state(self, st):
        n = len(st["time"])
        # a checkpoint written before a diagnostic existed resumes with NaN for its rows so far
        blank = {"paddle": (np.nan,) * 2, "absorption": (np.nan,) * 3}
        self.rows = {k: list(st[k]) if k in st else [blank.get(k, np.nan)] * n for k in self.rows}

    def dataset(self) -> xr.Dataset:
        r = self.rows
        nt = len(r["time"])
        ng, npb = len(self.gauges), len(self.probes)
        elev = np.array(r["elevation"]).reshape(nt, ng)
        pres = np.array(r["pressure"]).reshape(nt, npb)
        cov = np.array(r["coverage"]).reshape(nt, npb)
        loads = np.array(r["loads"]).reshape(nt, len(self.bodies), 3)
        body_vars = {}
        if self.bodies:
            for c, (name, units, what) in enumerate((("body_force_x", "N m-1", "horizontal hydrodynamic force"),
                                                     ("body_force_y", "N m-1", "vertical hydrodynamic force (buoyancy included, weight not)"),
                                                     ("body_moment", "N", "hydrodynamic moment about the body centre, anticlockwise positive (N m per m)"))):
                body_vars[name] = (("time", "body"), loads[:, :, c],
                                   {"units": units, "long_name": what + ", summed over the body's particles (6.1-6.2), "
                                    "from the rates of the step's start"})
            motion = np.array(r["motion"]).reshape(nt, len(self.bodies), 3)
            velocity = np.array(r["velocity"]).reshape(nt, len(self.bodies), 3)
            for c, (name, units, what) in enumerate((
                    ("sway", "m", "horizontal displacement of the centre of gravity from its initial position"),
                    ("heave", "m", "vertical displacement of the centre of gravity from its initial position"),
                    ("roll", "rad", "roll angle from the initial position, anticlockwise positive"))):
                body_vars[name] = (("time", "body"), motion[:, :, c], {"units": units, "long_name": what + " (0 for a fixed body)"})
            for c, (name, units, what) in enumerate((("sway_velocity", "m s-1", "horizontal velocity of the centre of gravity"),
                                                     ("heave_velocity", "m s-1", "vertical velocity of the centre of gravity"),
                                                     ("roll_velocity", "rad s-1", "roll rate, anticlockwise positive"))):
                body_vars[name] = (("time", "body"), velocity[:, :, c], {"units": units, "long_name": what})
        lines = self.model.scene.moorings
        if lines:
            body_vars["line_tension"] = (("time", "line"), np.array(r["tension"]).reshape(nt, len(lines)),
                                         {"units": "N m-1", "long_name": "mooring line tension per unit width "
                                          "(tension-only spring, T = max(0, T0 + k (l - l_initial)) + c dl/dt)"})
        body_vars.update(self._paddle_vars(nt))
        ds = xr.Dataset(
            {
                **body_vars,
                "elevation": (("time", "gauge"), elev,
                              {"units": "m", "long_name": "free-surface elevation above still water level"}),
                "pressure": (("time", "probe"), pres,
                             {"units": "Pa", "long_name": "gauge pressure, fluid-only Shepard interpolation"
                              + (" with the hydrostatic correction (method.md 5.3)" if self._g_corr else "")}),
                "coverage": (("time", "probe"), cov,
                             {"units": "1", "long_name": "fluid kernel coverage sum V_j W at the probe (1 wet, 0 dry)"}),
                "step": ("time", np.array(r["step"], dtype=np.int64), {"units": "1", "long_name": "step number"}),
                "dt": ("time", np.array(r["dt"]), {"units": "s", "long_name": "stable time step of the last step (7.8-7.11; the step landing on an output time is shortened to it)"}),
                "fluid_mass": ("time", np.array(r["mass"]), {"units": "kg m-1", "long_name": "fluid mass per unit width"}),
                "kinetic_energy": ("time", np.array(r["ke"]), {"units": "J m-1", "long_name": "fluid kinetic energy per unit width"}),
                "potential_energy": ("time", np.array(r["pe"]), {"units": "J m-1", "long_name": "fluid potential energy about the bed per unit width"}),
                "max_density_deviation": ("time", np.array(r["dev"]), {"units": "1", "long_name": "largest |rho/rho0 - 1| over the fluid"}),
                "max_speed": ("time", np.array(r["vmax"]), {"units": "m s-1", "long_name": "largest fluid particle speed"}),
                "fluid_particles": ("time", np.array(r["n_fluid"], dtype=np.int64), {"units": "1", "long_name": "number of fluid particles"}),
                "fluid_x_min": ("time", np.array(r["x_min"]), {"units": "m", "long_name": "smallest x of a fluid particle"}),
                "fluid_x_max": ("time", np.array(r["x_max"]), {"units": "m", "long_name": "largest x of a fluid particle (the surge front of a dam break)"}),
                "fluid_y_max": ("time", np.array(r["y_max"]), {"units": "m", "long_name": "largest y of a fluid particle (run-up, splash)"}),
            },
            coords={
                "time": ("time", np.array(r["time"]), {"units": "s", "long_name": "simulated time"}),
                "gauge": ("gauge", [g.name for g in self.gauges], {"long_name": "free-surface gauge"}),
                "gauge_x": ("gauge", self.gx, {"units": "m", "long_name": "gauge position"}),
                "probe": ("probe", [p.name for p in self.probes], {"long_name": "pressure probe"}),
                "probe_x": ("probe", self.px, {"units": "m", "long_name": "probe x"}),
                "probe_y": ("probe", self.py, {"units": "m", "long_name": "probe y"}),
                "body": ("body", [b.name for b in self.bodies], {"long_name": "rigid body"}),
                "body_x": ("body", self._bx0, {"units": "m", "long_name": "body reference point x "
                                               "(centre of a fixed body, initial centre of gravity of a free one)"}),
                "body_y": ("body", self._by0, {"units": "m", "long_name": "body reference point y"}),
                "body_motion": ("body", [b.motion for b in self.bodies], {"long_name": "fixed or free"}),
                **({"line": ("line", [ml.name for ml in lines], {"long_name": "mooring line"}),
                    "line_body": ("line", [ml.body for ml in lines], {"long_name": "body the line holds"}),
                    "line_pretension": ("line", [ml.pretension for ml in lines],
                                        {"units": "N m-1", "long_name": "pretension T0 at the initial length"}),
                    "line_stiffness": ("line", [ml.stiffness for ml in lines], {"units": "N m-2", "long_name": "kt"})}
                   if lines else {}),
            },
        )
        ds.attrs.update(self.attrs)
        return ds

    def _paddle_vars(self, nt):
        """The paddle's motion as applied and, with active absorption, what drove its correction."""
        wm = self.model.scene.wavemaker
        if wm is None:
            return {}
        motion = np.array(self.rows["paddle"], dtype=float).reshape(nt, 2)
        flap = wm.type == "flap"
        out = {
            "paddle_displacement": ("time", motion[:, 0],
                                    {"units": "rad" if flap else "m",
                                     "long_name": "flap angle, top towards +x" if flap
                                     else "piston displacement from its rest position"}),
            "paddle_velocity": ("time", motion[:, 1],
                                {"units": "rad s-1" if flap else "m s-1",
                                 "long_name": "flap angular velocity" if flap else "piston velocity"}),
        }
        if self.model._absorbing:
            ab = np.array(self.rows["absorption"], dtype=float).reshape(nt, 3)
            out["absorption_elevation"] = ("time", ab[:, 0], {
                "units": "m", "long_name": "reflected elevation eta_R = eta_M - eta_T at the absorption gauge, "
                "unfiltered (8.7, 8.13)"})
            out["absorption_signal"] = ("time", ab[:, 1], {
                "units": "m", "long_name": "filtered and compensated elevation e_c the gain acts on (8.14-8.16)"})
            out["absorption_velocity"] = ("time", ab[:, 2], {
                "units": "m s-1", "long_name": "paddle velocity beyond the target, u_c + u_d (8.8, 8.10)"})
        return out

    def finalize(self, sim, status: str):
        ds = self.dataset()
        ds.attrs.update(_provenance(sim))
        ds.attrs.update(sim.run_attrs(status))
        output.write_result(ds, self.path, status)


class SnapshotWriter:
    """Particle snapshots at scheduled times -> fields.nc (float32, zlib), in particle-id order."""

    def __init__(self, model: Model, path, every):
        self.model = model
        self.path = Path(path)
        self.schedule = every
        self.times = []
        self.steps = []
        self.fields = {k: [] for k in FIELD_NAMES + ("p",)}
        self.kind = model.p.in_pid_order("kind")

    def __call__(self, sim):
        m = self.model
        self.times.append(m.time)
        self.steps.append(m.steps)
        for name in FIELD_NAMES:
            self.fields[name].append(m.p.in_pid_order(name))
        p = np.empty(m.p.n)
        p[m.p.pid] = m.pressure
        self.fields["p"].append(p)

    def state(self):
        return {"times": list(self.times), "steps": list(self.steps),
                "fields": {k: list(v) for k, v in self.fields.items()}}

    def load_state(self, st):
        self.times, self.steps = list(st["times"]), list(st["steps"])
        self.fields = {k: list(v) for k, v in st["fields"].items()}

    def dataset(self) -> xr.Dataset:
        meta = {"x": ("m", "x position"), "y": ("m", "y position"), "vx": ("m s-1", "x velocity"),
                "vy": ("m s-1", "y velocity"), "rho": ("kg m-3", "density"), "p": ("Pa", "pressure")}
        n = self.model.p.n
        data = {k: (("snapshot", "particle"), np.array(v).reshape(len(self.times), n),
                    {"units": meta[k][0], "long_name": meta[k][1]}) for k, v in self.fields.items()}
        data["kind"] = ("particle", self.kind.astype(np.int8),
                        {"long_name": "particle kind", "flag_values": list(KIND_NAMES),
                         "flag_meanings": " ".join(KIND_NAMES.values()) + " (3 + k: body k)"})
        return xr.Dataset(data, coords={
            "time": ("snapshot", np.array(self.times), {"units": "s", "long_name": "simulated time"}),
            "step": ("snapshot", np.array(self.steps, dtype=np.int64), {"long_name": "step number"}),
            "particle": ("particle", np.arange(n), {"long_name": "particle id"})})

    def _paddle_vars(self, nt):
        """The paddle's motion as applied and, with active absorption, what drove its correction."""
        wm = self.model.scene.wavemaker
        if wm is None:
            return {}
        motion = np.array(self.rows["paddle"], dtype=float).reshape(nt, 2)
        flap = wm.type == "flap"
        out = {
            "paddle_displacement": ("time", motion[:, 0],
                                    {"units": "rad" if flap else "m",
                                     "long_name": "flap angle, top towards +x" if flap
                                     else "piston displacement from its rest position"}),
            "paddle_velocity": ("time", motion[:, 1],
                                {"units": "rad s-1" if flap else "m s-1",
                                 "long_name": "flap angular velocity" if flap else "piston velocity"}),
        }
        if self.model._absorbing:
            ab = np.array(self.rows["absorption"], dtype=float).reshape(nt, 3)
            out["absorption_elevation"] = ("time", ab[:, 0], {
                "units": "m", "long_name": "reflected elevation eta_R = eta_M - eta_T at the absorption gauge, "
                "unfiltered (8.7, 8.13)"})
            out["absorption_signal"] = ("time", ab[:, 1], {
                "units": "m", "long_name": "filtered and compensated elevation e_c the gain acts on (8.14-8.16)"})
            out["absorption_velocity"] = ("time", ab[:, 2], {
                "units": "m s-1", "long_name": "paddle velocity beyond the target, u_c + u_d (8.8, 8.10)"})
        return out

    def finalize(self, sim, status: str):
        ds = self.dataset()
        ds.attrs.update(_provenance(sim))
        ds.attrs.update(sim.run_attrs(status))
        enc = {k: dict(output.ENCODING_FLOAT32) for k in self.fields}
        output.write_result(ds, self.path, status, encoding=enc)


def _provenance(sim) -> dict:
    """The run's provenance as it started (Simulation.run), with the time of this write."""
    return {**sim.provenance, "created": output.utc_now()}


class Progress:
    """Progress on a terminal (simulated time, steps/s, ETA) and a log line every few percent."""

    def __init__(self, every_percent: float = 5.0, stream=None, terminal=True):
        self.every = every_percent
        self.stream = stream if stream is not None else sys.stderr
        self.tty = terminal and hasattr(self.stream, "isatty") and self.stream.isatty()
        self.next_percent = every_percent
        self._last_tty = 0.0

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
        line = (f"{sim.model.scene.name}: t = {m.time:.3f} / {sim.stop_time:.3f} s ({100 * frac:.0f} %), "
                f"step {m.steps}, dt = {m.stable_dt:.2e} s, {rate:.0f} steps/s, ETA {eta:.0f} s")
        if self.tty and (wall - self._last_tty > 0.5 or force):
            self.stream.write("\r" + line + " " * 4)
            self.stream.flush()
            self._last_tty = wall
        if 100 * frac >= self.next_percent - 1e-9 or force:
            log.info(line)
            while self.next_percent <= 100 * frac + 1e-9:
                self.next_percent += self.every
            return True
        return False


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
        sc = model.scene
        self._guard_args = (sc.fluid.reference_density, sc.numerics.density_bound,
                            model.bounds[0], model.bounds[1], model.bounds[2],
                            0.5 * sc.numerics.dx, sc.tank.length,
                            np.zeros(checks.GUARD_CHUNKS, dtype=np.int64),
                            np.zeros(checks.GUARD_CHUNKS, dtype=np.int64), np.zeros(checks.GUARD_CHUNKS))

    def run_attrs(self, status: str) -> dict:
        m = self.model
        loaded, compiled = cache_use()
        return {"status": status, "wall_time_s": round(self.wall_time, 3), "steps": int(m.steps),
                "pair_evaluations": int(m.evaluations), "sorts": int(m.sorts),
                "simulated_time_s": float(m.time), "stop_time_s": self.stop_time,
                "particles": int(m.p.n),
                # kernel signatures loaded from numba's cache / compiled in this process
                # (bitwise equality between runs holds where both loaded: README, engine layout)
                "numba_kernels_from_cache": loaded, "numba_kernels_compiled": compiled}

    def _check(self):
        m = self.model
        p = m.p
        code, i, value = checks.guard(p.x, p.y, p.vx, p.vy, p.rho, p.kind, *self._guard_args)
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
            what = (f"density {value:.2f} kg/m3 deviates {abs(value / m.k.rho0 - 1):.3f} from rho0, "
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
            from .checkpoint import save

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
        self.provenance = output.provenance(m.scene)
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
    from .checkpoint import NAME, Checkpoint, restore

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
