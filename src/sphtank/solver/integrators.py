"""Time-stepping schemes (method.md 7.1-7.7, 7.6a) and the variable time step (7.8-7.10).

Each scheme is a recipe over the rate evaluation ``model.evaluate()``: the whole
step of each is readable in one method below.  Free rigid bodies (bodies.py) are advanced
by the same formulas as the fluid, on their centre of gravity and roll angle.  The update kernels move fluid
particles only; boundary particles get their density from continuity, the
correction of method.md 5 and the floor rho >= rho0, and their positions from
their kinematics (fixed walls never move).

The kernels take the state as StepState and the rates as StepRates and read each array
into a local by its own statement before the prange loop: numba 0.68 drops the writes of
a parallel loop into arrays unpacked from a named tuple in one tuple assignment
(``x, y = s.x, s.y``) or written through it (``s.x[i] = ...``); tests/unit/test_integrators.py
checks each kernel against its formula.
"""
from __future__ import annotations

import math
from numba import njit, prange

from sphtank.solver.kernels.state import StepState
from sphtank.solver.kinds import FLUID


def current_state(p) -> StepState:
    """The particles' current rows as a StepState."""
    return StepState(p.x, p.y, p.vx, p.vy, p.rho)


def stored_state(p) -> StepState:
    """The particles' stored rows (x_stored, ..., rho_stored) as a StepState."""
    return StepState(p.x_stored, p.y_stored, p.vx_stored, p.vy_stored, p.rho_stored)


@njit(cache=True, parallel=True)
def save_state(now, start):
    """Copy the start-of-step state: start <- now."""
    x = now.x
    y = now.y
    vx = now.vx
    vy = now.vy
    rho = now.rho
    xo = start.x
    yo = start.y
    vxo = start.vx
    vyo = start.vy
    rho_o = start.rho
    for i in prange(x.shape[0]):
        xo[i] = x[i]
        yo[i] = y[i]
        vxo[i] = vx[i]
        vyo[i] = vy[i]
        rho_o[i] = rho[i]


@njit(cache=True, parallel=True)
def euler_from(kind, dt, now, start, rates):
    """phi = phi_o + dt Phi with the position rate taken at the current velocity:
    the SPHysics predictor (dt/2, current = start state) and corrector (dt, current =
    predicted state), whose final phi^{n+1} = 2 phi^{n+1/2} - phi^n   (7.1-7.3)."""
    x = now.x
    y = now.y
    vx = now.vx
    vy = now.vy
    rho = now.rho
    xo = start.x
    yo = start.y
    vxo = start.vx
    vyo = start.vy
    rho_o = start.rho
    ax = rates.ax
    ay = rates.ay
    drho = rates.drho
    xsx = rates.xsx
    xsy = rates.xsy
    for i in prange(x.shape[0]):
        if kind[i] == FLUID:
            x[i] = xo[i] + dt * (vx[i] + xsx[i])
            y[i] = yo[i] + dt * (vy[i] + xsy[i])
            vx[i] = vxo[i] + dt * ax[i]
            vy[i] = vyo[i] + dt * ay[i]
        rho[i] = rho_o[i] + dt * drho[i]


@njit(cache=True, parallel=True)
def symplectic_correct(kind, dt, now, start, rates):
    """DualSPHysics symplectic corrector (7.7):  v = v^n + dt F^{n+1/2},
    r = r^n + dt (v^n + v^{n+1})/2,  rho = rho^n (2 - eps)/(2 + eps), eps = -(D/rho)^{n+1/2} dt."""
    x = now.x
    y = now.y
    vx = now.vx
    vy = now.vy
    rho = now.rho
    xo = start.x
    yo = start.y
    vxo = start.vx
    vyo = start.vy
    rho_o = start.rho
    ax = rates.ax
    ay = rates.ay
    drho = rates.drho
    xsx = rates.xsx
    xsy = rates.xsy
    for i in prange(x.shape[0]):
        e = -drho[i] / rho[i] * dt
        rho[i] = rho_o[i] * (2.0 - e) / (2.0 + e)
        if kind[i] == FLUID:
            ux = vxo[i] + dt * ax[i]
            uy = vyo[i] + dt * ay[i]
            x[i] = xo[i] + dt * (0.5 * (vxo[i] + ux) + xsx[i])
            y[i] = yo[i] + dt * (0.5 * (vyo[i] + uy) + xsy[i])
            vx[i] = ux
            vy[i] = uy


@njit(cache=True, parallel=True)
def verlet_update(kind, dt, euler, now, previous, rates):
    """Verlet (7.4): v^{n+1} = v^{n-1} + 2 dt F^n, r^{n+1} = r^n + dt v^n + dt^2 F^n / 2,
    rho^{n+1} = rho^{n-1} + 2 dt D^n; with euler = True the decoupling step (7.5)
    v^{n+1} = v^n + dt F^n, rho^{n+1} = rho^n + dt D^n.  previous holds the n-1 state
    (its velocities and density; its positions are not used) and is advanced to n."""
    x = now.x
    y = now.y
    vx = now.vx
    vy = now.vy
    rho = now.rho
    vx_previous = previous.vx
    vy_previous = previous.vy
    rho_previous = previous.rho
    ax = rates.ax
    ay = rates.ay
    drho = rates.drho
    xsx = rates.xsx
    xsy = rates.xsy
    for i in prange(x.shape[0]):
        r = rho[i]
        if euler:
            rho[i] = r + dt * drho[i]
        else:
            rho[i] = rho_previous[i] + 2.0 * dt * drho[i]
        rho_previous[i] = r
        if kind[i] == FLUID:
            ux = vx[i]
            uy = vy[i]
            x[i] += dt * (ux + xsx[i]) + 0.5 * dt * dt * ax[i]
            y[i] += dt * (uy + xsy[i]) + 0.5 * dt * dt * ay[i]
            if euler:
                vx[i] = ux + dt * ax[i]
                vy[i] = uy + dt * ay[i]
            else:
                vx[i] = vx_previous[i] + 2.0 * dt * ax[i]
                vy[i] = vy_previous[i] + 2.0 * dt * ay[i]
            vx_previous[i] = ux
            vy_previous[i] = uy


def stable_dt(cfl, h, fmax, cmax, mumax):
    """dt = C_CFL min( min sqrt(h/|f|), h / (c_max + max |mu|) )   (7.8-7.10), s."""
    dt_f = math.sqrt(h / fmax) if fmax > 0.0 else math.inf
    dt_cv = h / (cmax + mumax)
    return cfl * min(dt_f, dt_cv)


def _half_step(m, dt):
    """The shared first stage of both two-evaluation schemes: save phi^n, predict
    phi^{n+1/2} = phi^n + (dt/2) Phi^n (7.1 = 7.6), close the density and evaluate there."""
    p = m.particles
    now, start = current_state(p), stored_state(p)
    save_state(now, start)
    euler_from(p.kind, 0.5 * dt, now, start, m.rates)
    if m.bodies is not None:
        m.bodies.save()
        if m.bodies.substepping:
            m.bodies.advance_from_start(0.5 * dt)
        else:
            m.bodies.euler_from(0.5 * dt)
    m.move_boundaries(m.time + 0.5 * dt)
    if m.scheme.reuses_rates:  # the closure's sums at the predicted state, not a step old (7.6a)
        m.refresh_boundary_sums()
    m.close_density()
    m.evaluate()
    m.add_gravity()
    m.accelerate_bodies()


def _two_stage_step(m, dt, correct, correct_bodies):
    """The half step, then the scheme's correction of phi^n to phi^{n+1} with the rates
    at n + 1/2 (correct: a kernel of this module; correct_bodies: the same for the free
    bodies), the boundaries moved to t + dt and the density closed."""
    p = m.particles
    _half_step(m, dt)
    correct(p.kind, dt, current_state(p), stored_state(p), m.rates)
    if m.bodies is not None:
        if m.bodies.substepping:
            m.bodies.advance_from_start(dt)
        else:
            correct_bodies(m.bodies, dt)
    m.move_boundaries(m.time + dt)
    m.close_density()


class PredictorCorrector:
    """SPHysics predictor-corrector (7.1-7.3): two rate evaluations a step."""

    evaluations = 2
    reuses_rates = False

    def step(self, m, dt):
        _two_stage_step(m, dt, euler_from, lambda bodies, dt: bodies.euler_from(dt))


class Symplectic:
    """DualSPHysics symplectic position-Verlet (7.6-7.7): two rate evaluations a step."""

    evaluations = 2
    reuses_rates = False

    def step(self, m, dt):
        _two_stage_step(m, dt, symplectic_correct, lambda bodies, dt: bodies.symplectic(dt))


class SymplecticPEC(Symplectic):
    """The symplectic step of (7.6-7.7) in predict-evaluate-correct form (7.6a): its half
    step starts from the rates evaluated at the previous step's half step instead of rates
    evaluated afresh at the start, so one rate evaluation a step.  The model's prepare()
    then evaluates nothing and takes the stable dt from those rates' limits."""

    evaluations = 1
    reuses_rates = True


class Verlet:
    """Verlet (7.4-7.5): one rate evaluation a step, an Euler step every N steps."""

    evaluations = 1
    reuses_rates = False

    def __init__(self, reset_every):
        self.reset_every = reset_every

    def step(self, m, dt):
        p = m.particles
        euler = m.steps == 0 or (m.steps % self.reset_every) == 0
        verlet_update(p.kind, dt, euler, current_state(p), stored_state(p), m.rates)
        if m.bodies is not None:
            m.bodies.verlet(dt, euler)
        m.move_boundaries(m.time + dt)
        m.close_density()


def make(numerics):
    if numerics.integrator == "predictor_corrector":
        return PredictorCorrector()
    if numerics.integrator == "symplectic":
        return Symplectic()
    if numerics.integrator == "symplectic_pec":
        return SymplecticPEC()
    return Verlet(numerics.verlet_reset_every)
