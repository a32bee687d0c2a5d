"""The writers a Simulation calls on their schedules: TimeSeriesWriter (gauges, probes,
body loads and motions, line tensions, the paddle and the global diagnostics -> run.nc)
and SnapshotWriter (particle fields -> fields.nc).  Each collects rows in memory, can hand
them to a checkpoint and take them back, and writes its dataset at the end (and at
progress flushes) under the partial name until the run is final (output.netcdf)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import xarray as xr

from sphtank.output import netcdf
from sphtank.solver.kernels import checks
from sphtank.solver.kernels.body import body_loads
from sphtank.solver.kernels.interpolate import probe_pressure, surface_elevation
from sphtank.solver.kinds import KIND_NAMES
from sphtank.solver.model import Model

FIELD_NAMES = ("x", "y", "vx", "vy", "rho")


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
        self._g_corr = -model.const.gy if sc.output.probe_correction == "hydrostatic" else 0.0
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
                                     "motion", "velocity", "tension", "rig",
                                     "mass", "ke", "pe", "dev", "vmax", "n_fluid", "x_min", "x_max", "y_max",
                                     "paddle", "absorption")}
        self.attrs = dict(attrs or {})

    def __call__(self, sim):
        m = self.model
        p, const = m.particles, m.const
        if self.gauges:
            surface_elevation(self.gx, m.field(), m.cell_start, const, const.span, m.bounds[3], self._eta)
        if self.probes:
            probe_pressure(self.px, self.py, m.field(), m.cell_start, const, const.span, self._g_corr, self._pp,
                           self._pw)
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
                                                          p.kind, -const.gy, const.rho0)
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
        rig = np.full((nb, 3), np.nan)
        if rb is not None and rb.has_rig:
            for s_, k_ in enumerate(rb.members):
                rig[k_] = rb.rig_load[s_]
        r["rig"].append(rig)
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
        blank = {"paddle": (np.nan,) * 2, "absorption": (np.nan,) * 3,
                 "rig": np.full((len(self.bodies), 3), np.nan)}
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
        if any(b.rig for b in self.bodies):
            rig = np.array(r["rig"]).reshape(nt, len(self.bodies), 3)
            for c, (name, units, what) in enumerate((
                    ("rig_force_x", "N m-1", "horizontal force of the body's rig (its sway spring and damper)"),
                    ("rig_force_y", "N m-1", "vertical force of the body's rig (its heave spring and damper)"),
                    ("rig_moment", "N", "moment of the body's rig about its centre of gravity, anticlockwise "
                                        "positive (N m per m; method.md 6.10)"))):
                body_vars[name] = (("time", "body"), rig[:, :, c], {"units": units, "long_name": what
                                                                     + " (NaN for a body without a rig)"})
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
                "dt": ("time", np.array(r["dt"]), {"units": "s", "long_name": "stable time step of the last step (7.8-7.10; the step landing on an output time is shortened to it)"}),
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
        netcdf.write_result(ds, self.path, status)


class SnapshotWriter:
    """Particle snapshots at scheduled times -> fields.nc (float32, zlib), in particle-id order."""

    def __init__(self, model: Model, path, every):
        self.model = model
        self.path = Path(path)
        self.schedule = every
        self.times = []
        self.steps = []
        self.fields = {k: [] for k in FIELD_NAMES + ("p",)}
        self.kind = model.particles.in_pid_order("kind")

    def __call__(self, sim):
        m = self.model
        self.times.append(m.time)
        self.steps.append(m.steps)
        for name in FIELD_NAMES:
            self.fields[name].append(m.particles.in_pid_order(name))
        p = np.empty(m.particles.n)
        p[m.particles.pid] = m.pressure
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
        n = self.model.particles.n
        data = {k: (("snapshot", "particle"), np.array(v).reshape(len(self.times), n),
                    {"units": meta[k][0], "long_name": meta[k][1]}) for k, v in self.fields.items()}
        data["kind"] = ("particle", self.kind.astype(np.int8),
                        {"long_name": "particle kind", "flag_values": list(KIND_NAMES),
                         "flag_meanings": " ".join(KIND_NAMES.values()) + " (3 + k: body k)"})
        return xr.Dataset(data, coords={
            "time": ("snapshot", np.array(self.times), {"units": "s", "long_name": "simulated time"}),
            "step": ("snapshot", np.array(self.steps, dtype=np.int64), {"long_name": "step number"}),
            "particle": ("particle", np.arange(n), {"long_name": "particle id"})})

    def finalize(self, sim, status: str):
        ds = self.dataset()
        ds.attrs.update(_provenance(sim))
        ds.attrs.update(sim.run_attrs(status))
        enc = {k: dict(netcdf.ENCODING_FLOAT32) for k in self.fields}
        netcdf.write_result(ds, self.path, status, encoding=enc)


def _provenance(sim) -> dict:
    """The run's provenance as it started (Simulation.run), with the time of this write."""
    from sphtank.provenance import utc_now

    return {**sim.provenance, "created": utc_now()}


__all__ = ["TimeSeriesWriter", "SnapshotWriter", "FIELD_NAMES"]
