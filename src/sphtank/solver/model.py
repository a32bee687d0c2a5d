"""The SPH model: particles, constants, cell list and one step of the chosen scheme.

A step is ``dt_max = model.prepare()`` (sort if needed, rates at the current
state, the stable time step) then ``model.advance(dt)`` with dt <= dt_max (the
Simulation shortens it to land on output times).  Python only calls kernels here.
"""
from __future__ import annotations

import math

import numpy as np

from sphtank.solver import integrators as integrator, wavemakers as wavemaker
from sphtank.solver.integrators import current_state, stored_state
from sphtank.scenes.lattice import rearmost_x, wall_layers
from sphtank.solver.fill import build
from sphtank.solver.bodies import RigidBodies
from sphtank.scenes import Scene
from sphtank.solver.kernels import wendland
from sphtank.solver.kernels.boundary import FORMS, MDBC, Ghosts, correct_boundary_density, mdbc_density
from sphtank.solver.kernels.cells import largest_displacement, permute_rows, sort_by_cell
from sphtank.solver.kernels.damping import damp_velocities, settle_fluid
from sphtank.solver.kernels.eos import update_pressure
from sphtank.solver.kernels.interpolate import Field, surface_elevation
from sphtank.solver.kernels.paddle import move_flap, move_piston
from sphtank.solver.kernels.shifting import ShiftingConstants, ShiftWork, apply_shifts, shift_displacements
from sphtank.solver.kernels.state import StepRates
from sphtank.solver.kinds import BODY, PADDLE
from sphtank.solver.kernels.rates import (DIFFUSION_FORMS, LIST_PAD, N_BSUM, CellList, Constants, Neighbours, PairRates,
                                          PairState,
                                          boundary_sums, build_neighbour_lists, padded_length, pair_rates,
                                          pair_rates_renormalised, step_limits)
from sphtank.solver.particles import Particles

# The neighbour lists' skin (method.md 7.12), in units of h: the lists hold every pair within
# 2h + skin and are rebuilt (a re-sort) when a particle may have moved skin/2.  Chosen at each
# re-sort from the displacement per step measured since the last one, between these bounds.
SKIN_MIN = 0.1  # waves (a re-sort every 13-45 steps) want less; below this a re-sort would
                # come every few steps in a fast surge for a saving of at most 2 % (docs/performance.md)
SKIN_MAX = 0.4  # the cells are sized for it; longer lists fall out of the caches (the dam break
                # at h = 1.3 dx: 0.3 h took 0.64 of 0.1 h's time, 0.5 h 0.75, 0.8 h 1.18)
# What one re-sort (cell sort, permutation, lists) costs in rate evaluations: 2.6 at
# h = 1.3 dx without diffusion, 1.2 at h = 2.5 dx with it (measured on 2 threads); the
# chosen skin varies as its square root
REBUILD_COST = 2.0


def list_skin(step_move: float, h: float, evaluations: int) -> float:
    """The skin s (m) that minimises the cost per step of the rate evaluations, which grows as
    the list's area (1 + s/2h)^2, plus the re-sorts, one every s / (2 u) steps for a
    displacement u (m) per step:  s^2 (1 + s/2h) = 2 REBUILD_COST u h / evaluations   (7.13),
    within [SKIN_MIN h, SKIN_MAX h]."""
    rhs = 2.0 * REBUILD_COST * step_move * h / evaluations
    s = math.sqrt(rhs)
    for _ in range(3):  # fixed point of s = sqrt(rhs / (1 + s/2h)), from below
        s = math.sqrt(rhs / (1.0 + 0.5 * s / h))
    return min(max(s, SKIN_MIN * h), SKIN_MAX * h)


def pair_constants(scene: Scene, skin: float):
    """(Constants, (x0, x1, y0, y1)): the kernels' constants and the cell grid over the tank
    and its walls, num.cells_per_support cells per support 2h + skin (m)."""
    num, fl = scene.numerics, scene.fluid
    h = num.h
    ad, fc = wendland.constants(h)
    cps = num.cells_per_support
    s = (2.0 * h + skin) / cps
    margin = (wall_layers(num) + 1) * num.dx
    x0, y0 = min(-margin, rearmost_x(scene) - num.dx), -margin
    x1 = scene.tank.length + margin
    y1 = max(scene.tank.height, scene.water.depth) + 2.0 * h
    ncx = int(math.ceil((x1 - x0) / s))
    ncy = int(math.ceil((y1 - y0) / s))
    const = Constants(h=h, inv_h=1.0 / h, four_h2=4.0 * h * h, ad=ad, fc=fc, eta2=0.01 * h * h,
                      alpha=num.alpha, rho0=fl.reference_density, c0=scene.c0, b=scene.eos_b,
                      gamma=fl.gamma, gx=0.0, gy=-fl.gravity, xsph=num.xsph_epsilon, ddt=num.density_diffusion,
                      ddt_c=2.0 * num.density_diffusion * h * scene.c0,
                      hydro_c=(fl.reference_density * fl.gravity / scene.c0**2
                               if num.density_diffusion_form == "fourtakas" else 0.0),
                      x0=x0, y0=y0, inv_s=1.0 / s, ncx=ncx, ncy=ncy, span=cps,
                      skin=skin, ddt_form=DIFFUSION_FORMS[num.density_diffusion_form])
    return const, (x0, x1, y0, y1)


def shifting_constants(num, ad: float) -> ShiftingConstants:
    """numerics.shifting as the kernels see it (3.10-3.12), the step's scale left 0; ad the
    Wendland alpha_D (1/m^2)."""
    sh = num.shifting
    q = num.dx / num.h
    return ShiftingConstants(
        scale=0.0, anti_clumping=sh.anti_clumping, power=sh.anti_clumping_power,
        inv_w_dx=1.0 / (ad * (1.0 - 0.5 * q) ** 4 * (2.0 * q + 1.0)), surface=sh.surface_threshold,
        isolated=sh.isolated_threshold, max_shift=sh.max_shift * num.dx, correct_velocity=sh.correct_velocity)


class Model:
    def __init__(self, scene: Scene, particles: Particles | None = None):
        self.scene = scene
        num, fl = scene.numerics, scene.fluid
        self.particles = p = particles if particles is not None else build(scene)
        n = p.n
        h = num.h
        self.h = h
        self.skin = SKIN_MIN * h  # the skin of the current lists (list_skin at each re-sort), m
        self.const, self.bounds = pair_constants(scene, SKIN_MAX * h)
        ncells = self.const.ncx * self.const.ncy
        self._renormalised = num.density_diffusion > 0.0 and num.density_diffusion_form == "antuono"
        # buffers, allocated once
        self.cell_of = np.zeros(n, dtype=np.int64)
        self.cell_start = np.zeros(ncells + 1, dtype=np.int64)
        self.cell_fluid = np.zeros(ncells, dtype=np.int64)
        self._order = np.zeros(n, dtype=np.int64)
        self._counts = np.zeros(ncells, dtype=np.int64)
        self._fscratch = np.zeros_like(p.f)
        self._iscratch = np.zeros_like(p.i)
        self.pressure = np.zeros(n)
        self.p_over_rho2 = np.zeros(n)  # p / rho^2
        self.cs = np.zeros(n)  # local sound speed
        # the rates of the last evaluation as rows of one array, so that a re-sort can carry
        # them with the particles for a scheme that starts a step from them (7.6a)
        self.rate_rows = np.zeros((6 + N_BSUM, n))
        self.ax, self.ay, self.drho, self.xsx, self.xsy, self.mu_max = self.rate_rows[:6]
        self.bsum = self.rate_rows[6:]
        self.rates_current = False  # rate_rows hold the rates the coming step may start from (7.6a)
        self.grad_rho_x, self.grad_rho_y = np.zeros(n), np.zeros(n)  # (3.9), Antuono's diffusion only
        self._shifting = num.shifting.enabled
        if self._shifting:  # (3.10-3.12): the shifts of a step, and the constants but the step's scale
            self.shift_work = ShiftWork(np.ones(n), np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n),
                                        np.zeros((6, n)))
            self.shifting_const = shifting_constants(num, self.const.ad)
        self.rates = StepRates(self.ax, self.ay, self.drho, self.xsx, self.xsy)
        # neighbour lists within 2h + skin, rebuilt at every sort
        self.nbr = np.zeros((n, 32), dtype=np.int32)  # widened at a sort if too narrow
        self.nbr_count = np.zeros(n, dtype=np.int64)
        self.nbr_moving = np.zeros(n, dtype=np.int64)
        # the positions at the last sort (in the sorted order), whose distance to the current
        # ones decides the next re-sort (7.12)
        self.x_sorted = np.zeros(n)
        self.y_sorted = np.zeros(n)
        self.steps_at_sort = 0
        self.form = FORMS[num.boundary_correction.form]
        # modified DBC (5.8-5.10): each kind's turn of the ghost offsets from their reference
        # pose (walls and a piston never turn; a flap and the bodies do), updated with the
        # boundaries' motion
        self._ghost_cos = np.ones(BODY + len(scene.bodies))
        self._ghost_sin = np.zeros(BODY + len(scene.bodies))
        # kinds whose particles keep their continuity density (free bodies, unless asked)
        self._uncorrected = np.zeros(BODY + len(scene.bodies), dtype=np.int64)
        if not num.boundary_correction.free_bodies:
            for kb, b in enumerate(scene.bodies):
                if b.is_free:
                    self._uncorrected[BODY + kb] = 1
        # fluid whose negative pressure the momentum equation clips (numerics.negative_pressure):
        # near_boundary is refreshed at every sort; the other modes use a constant flag
        self.near_boundary = np.zeros(n, dtype=np.int8)
        mode = num.negative_pressure
        self._clip_all = None if mode == "near_boundaries" else np.full(n, 1 if mode == "all" else 0,
                                                                          dtype=np.int8)
        self.scheme = integrator.make(num)
        wm = scene.wavemaker
        self.wavemaker = None if wm is None else wavemaker.make(wm, scene.water.depth, fl.gravity, h)
        self._flap = wm is not None and wm.type == "flap"
        self._absorbing = isinstance(self.wavemaker, wavemaker.AbsorbingPiston)
        if self._absorbing:
            self._gauge_x = wm.x + self.wavemaker.gauge_points
            self._gauge_eta = np.zeros(self._gauge_x.size)
        self.paddle_motion = (0.0, 0.0)  # the paddle's displacement (m) or angle (rad) and its rate, as last applied
        # free bodies and their moorings: only when the scene has them
        self.bodies = RigidBodies(scene, p) if any(b.is_free for b in scene.bodies) else None
        self.time = 0.0
        self.steps = 0
        self.sorts = 0
        self.evaluations = 0
        self._moved = math.inf  # bound on any particle's displacement since the last sort, m
        self._last_step_move = 0.0
        self.last_dt = 0.0  # the step taken last (shortened where it lands on an output time), s
        self.stable_dt = 0.0  # the stable step (7.8-7.10) prepare() found for it, s
        self.limits = (0.0, 0.0, 0.0, 0.0)
        self.eos()

    # ------------------------------------------------------------------ pieces
    @property
    def clip(self):
        """Per-particle flag: the momentum equation uses max(p, 0) and the density is floored
        at rho0 (numerics.negative_pressure)."""
        return self.near_boundary if self._clip_all is None else self._clip_all

    def eos(self):
        update_pressure(self.particles.rho, self.const, self.clip, self.pressure, self.p_over_rho2, self.cs)

    def sort(self):
        """Sort particles by cell, rebuild the cell list and the neighbour lists, the latter
        with the skin that the displacement per step since the last sort asks for (7.12-7.13)."""
        p, const = self.particles, self.const
        since = self.steps - self.steps_at_sort
        if self.sorts > 0 and since > 0:
            moved = largest_displacement(p.x, p.y, self.x_sorted, self.y_sorted)
            self.skin = list_skin(moved / since, self.h, self.scheme.evaluations)
        cells = CellList(self.cell_of, self.cell_start, self.cell_fluid)
        sort_by_cell(p.x, p.y, p.kind, const, cells, self._order, self._counts)
        permute_rows(p.f, self._order, self._fscratch)
        permute_rows(p.i, self._order, self._iscratch)
        if self.scheme.reuses_rates:
            permute_rows(self.rate_rows, self._order, self._fscratch)
        if self.bodies is not None:
            self.bodies.refresh_index(p)
        reach2 = self.list_reach ** 2
        while True:
            longest = build_neighbour_lists(p.x, p.y, p.kind, cells, const, reach2, self.neighbours(),
                                            self.near_boundary)
            if longest < self.nbr.shape[1]:   # complete only below the width
                break
            width = padded_length(int(longest * 1.25)) + LIST_PAD
            self.nbr = np.zeros((p.n, width), dtype=np.int32)
        # per-particle derived arrays follow the particles (the clip flags just refreshed)
        self.eos()
        self.x_sorted[:] = p.x
        self.y_sorted[:] = p.y
        self.steps_at_sort = self.steps
        self.sorts += 1
        self._moved = 0.0

    @property
    def list_reach(self) -> float:
        """The reach of the current neighbour lists, 2h + skin (m)."""
        return 2.0 * self.h + self.skin

    def neighbours(self) -> Neighbours:
        """The neighbour lists of the last sort (rates.Neighbours; nbr is re-allocated when widened)."""
        return Neighbours(self.nbr, self.nbr_count, self.nbr_moving)

    def field(self) -> Field:
        """The rows a probe or a gauge reads (interpolate.Field), as views of the particles'."""
        p = self.particles
        return Field(p.x, p.y, p.rho, p.mass, self.pressure, p.kind)

    def pair_state(self) -> PairState:
        """The state the pair sums read, as views of the particles' rows (valid through sorts)."""
        p = self.particles
        return PairState(p.x, p.y, p.vx, p.vy, p.rho, p.mass, self.p_over_rho2, self.cs, p.kind,
                         self.grad_rho_x, self.grad_rho_y)

    def evaluate(self):
        """Rates at the current state (one pair loop)."""
        kernel = pair_rates_renormalised if self._renormalised else pair_rates
        kernel(self.pair_state(), self.neighbours(), self.const,
               self.pair_rates_out())
        self.evaluations += 1

    def pair_rates_out(self) -> PairRates:
        """The arrays a pair pass writes its rates into (views of rate_rows)."""
        return PairRates(self.ax, self.ay, self.drho, self.xsx, self.xsy, self.mu_max, self.bsum)

    def refresh_boundary_sums(self):
        """The boundary particles' continuity rate and density-correction sums at the current
        state (the boundary pass alone, about 3 % of an evaluation), the EOS first: for a
        step that starts from older rates (7.6a), whose density closure would otherwise read
        sums a whole step old."""
        self.eos()
        boundary_sums(self.pair_state(), self.neighbours(), self.const, self.pair_rates_out())

    def _rates_and_dt(self) -> float:
        """Rates at the current state, gravity on the fluid, and the stable dt (7.8-7.10),
        no longer than the stiffest mooring line allows."""
        self.evaluate()
        self.add_gravity()
        return self._stable_dt()

    def _stable_dt(self) -> float:
        """The stable dt (7.8-7.10) from the limits of the last evaluation, no longer than
        the stiffest mooring line allows."""
        fmax, cmax, mumax, _ = self.limits
        dt = integrator.stable_dt(self.scene.numerics.cfl, self.h, fmax, cmax, mumax)
        if self.bodies is None or self.bodies.substepping:
            return dt
        return min(dt, self.bodies.dt_limit)

    def initial_rates(self):
        """Rates and the stable dt at the current state, without a step: what the first
        sample (t = 0) records as body loads and dt before any step has evaluated them.
        Changes no particle state (the first step's prepare() evaluates the same rates again)."""
        self.stable_dt = self._rates_and_dt()
        self.rates_current = True

    def add_gravity(self):
        """Gravity on the fluid, and the limits of the time step (7.9-7.10)."""
        p, const = self.particles, self.const
        self.limits = step_limits(self.ax, self.ay, p.vx, p.vy, self.cs, self.mu_max, p.kind,
                                  const.gx, const.gy)
        return self.limits

    def close_density(self):
        """Boundary density correction and floor (method.md 5), then the EOS."""
        p, const = self.particles, self.const
        bc = self.scene.numerics.boundary_correction
        form = self.form
        if form == MDBC:
            mdbc_density(self.pair_state(), Ghosts(p.ghost_dx, p.ghost_dy, self._ghost_cos, self._ghost_sin),
                         self.cell_start, const)
            form = FORMS["none"]  # what follows: the floors alone
        correct_boundary_density(p.rho, p.y, p.kind, self.bsum, form, bc.beta, const, self._uncorrected, self.clip)
        self.eos()

    def accelerate_bodies(self):
        """Free bodies' accelerations from the rates just evaluated (6.1-6.3)."""
        if self.bodies is not None:
            self.bodies.accelerate(self)

    def move_boundaries(self, t):
        """Boundary kinematics at time t: the paddle, if the scene has one (prescribed),
        and the particles of free bodies at their bodies' current state."""
        if self.bodies is not None:
            self.bodies.place(self.particles)
            if self.form == MDBC:
                self.bodies.turn(self._ghost_cos, self._ghost_sin)
        if self.wavemaker is not None:
            value, rate = self.wavemaker.motion(t)
            self.paddle_motion = (value, rate)
            p = self.particles
            if self._flap and self.form == MDBC:  # the flap turns clockwise by value (rad)
                self._ghost_cos[PADDLE] = math.cos(value)
                self._ghost_sin[PADDLE] = -math.sin(value)
            if self._flap:
                move_flap(p.x, p.y, p.vx, p.vy, p.x_ref, p.y_ref, p.kind, self.scene.wavemaker.x,
                          self.scene.wavemaker.hinge_height, value, rate)
            else:
                move_piston(p.x, p.vx, p.x_ref, p.kind, value, rate)

    def relax(self, duration: float, tau: float, check=None) -> int:
        """Settle the fluid before t = 0 (numerics.relaxation_time, relaxation_tau; s).

        Walls, paddle and bodies are held where they start (no paddle motion, no
        absorption, no body dynamics); the fluid is stepped for `duration` with its
        velocities damped by exp(-dt/tau) each step, then set to rest.  Positions and
        densities keep what they reached: the lattice's bottom row, which starts above the
        bed particles, has slid into their hollows (docs/validation.md).  Time and step
        count start again from 0.  check(), if given, runs after every step (the guards).
        Returns the number of relaxation steps.
        """
        p = self.particles
        held = self.bodies, self.wavemaker, self._absorbing
        self.bodies, self.wavemaker, self._absorbing = None, None, False
        steps = 0
        try:
            while self.time < duration - 1e-12:
                dt = min(self.prepare(), duration - self.time)
                self.advance(dt)
                settle_fluid(p.kind, p.vx, p.vy, p.vx_stored, p.vy_stored, math.exp(-dt / tau))
                steps += 1
                if check is not None:
                    check()
        finally:
            self.bodies, self.wavemaker, self._absorbing = held
        settle_fluid(p.kind, p.vx, p.vy, p.vx_stored, p.vy_stored, 0.0)
        self.rates_current = False  # those of a moving fluid, now at rest
        self.time, self.steps, self.last_dt, self.stable_dt = 0.0, 0, 0.0, 0.0
        self.sort()  # the bodies' particle index follows the order the relaxation left
        return steps

    def shift(self, dt: float, speed: float):
        """Particle shifting after a step (3.10-3.12): dr = -A h U dt sum_j (...) grad W_ij V_j
        with U = speed, the largest particle speed at the step's start, m/s; the densities and velocities
        follow and the EOS is evaluated again."""
        p = self.particles
        sc = self.shifting_const._replace(scale=self.scene.numerics.shifting.coefficient * self.h * speed * dt)
        shift_displacements(self.pair_state(), self.neighbours(), self.const, sc, self.shift_work)
        self._moved += apply_shifts(p.kind, current_state(p), stored_state(p), self.shift_work)
        self.eos()

    # ------------------------------------------------------------------ a step
    def prepare(self) -> float:
        """Sort if a particle may come within 2h of one outside its list in the coming step
        (7.12), evaluate rates; return the stable dt (s)."""
        margin = 2.0 * self._last_step_move  # the coming step's move, with room for it to grow
        if self._moved + margin > 0.5 * self.skin:
            # the running bound says maybe: measure (it then starts again from the measured value)
            p = self.particles
            self._moved = largest_displacement(p.x, p.y, self.x_sorted, self.y_sorted)
            if self._moved + margin > 0.5 * self.skin:
                self.sort()
        if self.scheme.reuses_rates and self.rates_current:
            dt = self._stable_dt()  # the step starts from the last evaluation's rates (7.6a)
        else:
            dt = self._rates_and_dt()
            if self.bodies is not None:
                self.accelerate_bodies()
        if self._absorbing:
            const = self.const
            surface_elevation(self._gauge_x, self.field(), self.cell_start, const, const.span, self.bounds[3],
                              self._gauge_eta)
            self.wavemaker.start_step(self.time, dt, _mean_finite(self._gauge_eta) - self.scene.water.depth)
        self.stable_dt = dt
        return dt

    def advance(self, dt: float):
        """Advance by dt using the rates of prepare()."""
        fmax, _, _, vmax = self.limits
        self.scheme.step(self, dt)
        self.rates_current = self.scheme.reuses_rates  # its half step's rates start the next step
        if self._shifting:
            self.shift(dt, vmax)
        if self._absorbing:
            self.wavemaker.end_step(dt)
        dz = self.scene.damping
        if dz is not None:
            damp_velocities(self.particles.x, self.particles.vx, self.particles.vy, self.particles.kind, dz.x_start, dz.length,
                            dz.strength, dt)
        move = dt * (vmax + dt * fmax)
        self._last_step_move = move
        self._moved += move
        self.time += dt
        self.steps += 1
        self.last_dt = dt


def _mean_finite(values) -> float:
    """Mean of the finite entries (NaN when none: a dry gauge)."""
    ok = np.isfinite(values)
    return float(values[ok].mean()) if ok.any() else math.nan
