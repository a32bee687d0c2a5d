"""Run guards and global diagnostics (serial passes over the particles)."""
from typing import NamedTuple

import numpy as np
from numba import njit, prange

from sphtank.solver.kinds import FLUID

# guard codes
OK, NOT_FINITE, LEFT_DOMAIN, THROUGH_WALL, DENSITY = 0, 1, 2, 3, 4


GUARD_CHUNKS = 64


class GuardLimits(NamedTuple):
    """What the guard checks against: rho0 (kg/m3), the density bound (|rho/rho0 - 1|), the
    walls' outer extent x_lo, x_hi, y_lo (m), the tolerance past a wall's first layer (m),
    the tank length (m) and the left wall's line (m: 0, or x_lo where a paddle closes the
    tank's end and the water may follow it behind x = 0)."""

    rho0: float
    bound: float
    x_lo: float
    x_hi: float
    y_lo: float
    wall_tol: float
    length: float
    x_left: float


class GuardScratch(NamedTuple):
    """Per chunk: the first offence's code, particle index and value (GUARD_CHUNKS each)."""

    codes: np.ndarray
    where: np.ndarray
    values: np.ndarray


@njit(cache=True, parallel=True)
def guard(state, kind, limits, scratch):
    """First offending particle (lowest index) and what is wrong: (code, index, value);
    chunks of particles are checked in parallel (state: a StepState).

    NOT_FINITE: a NaN or inf in position, velocity or density (value: the field 0..4);
    LEFT_DOMAIN: a fluid particle outside the walls' outer extent (value: x);
    THROUGH_WALL: a fluid particle beyond a wall's first boundary layer (value: x or y);
    DENSITY: a fluid particle with |rho/rho0 - 1| > bound (value: rho).
    """
    x = state.x
    y = state.y
    vx = state.vx
    vy = state.vy
    rho = state.rho
    codes = scratch.codes
    where = scratch.where
    values = scratch.values
    n = x.shape[0]
    codes[:] = OK
    for ch in prange(GUARD_CHUNKS):
        for i in range(ch * n // GUARD_CHUNKS, (ch + 1) * n // GUARD_CHUNKS):
            code, value = _check_one(i, x, y, vx, vy, rho, kind, limits)
            if code != OK:
                codes[ch] = code
                where[ch] = i
                values[ch] = value
                break
    for ch in range(GUARD_CHUNKS):
        if codes[ch] != OK:
            return codes[ch], where[ch], values[ch]
    return OK, -1, 0.0


@njit(cache=True, inline="always")
def _check_one(i, x, y, vx, vy, rho, kind, lim):
    vals = (x[i], y[i], vx[i], vy[i], rho[i])
    for f in range(5):
        if not np.isfinite(vals[f]):
            return NOT_FINITE, float(f)
    if kind[i] != FLUID:
        return OK, 0.0
    if x[i] < lim.x_lo or x[i] > lim.x_hi or y[i] < lim.y_lo:
        return LEFT_DOMAIN, x[i]
    if x[i] < lim.x_left - lim.wall_tol or x[i] > lim.length + lim.wall_tol:
        return THROUGH_WALL, x[i]
    if y[i] < -lim.wall_tol:
        return THROUGH_WALL, y[i]
    if abs(rho[i] / lim.rho0 - 1.0) > lim.bound:
        return DENSITY, rho[i]
    return OK, 0.0


@njit(cache=True)
def fluid_diagnostics(x, y, vx, vy, rho, mass, kind, g, rho0):
    """Fluid mass (kg/m), kinetic energy, potential energy about y = 0 (J/m),
    largest |rho/rho0 - 1|, largest speed (m/s), number of fluid particles."""
    m_tot = 0.0
    ke = 0.0
    pe = 0.0
    dev = 0.0
    v2max = 0.0
    n = 0
    for i in range(x.shape[0]):
        if kind[i] != FLUID:
            continue
        m = mass[i]
        m_tot += m
        v2 = vx[i] * vx[i] + vy[i] * vy[i]
        ke += 0.5 * m * v2
        if v2 > v2max:
            v2max = v2
        pe += m * g * y[i]
        d = abs(rho[i] / rho0 - 1.0)
        if d > dev:
            dev = d
        n += 1
    return m_tot, ke, pe, dev, np.sqrt(v2max), n


@njit(cache=True)
def fluid_extent(x, y, kind):
    """Smallest and largest x and largest y of a fluid particle (m): the surge front of a
    dam break, the run-up or splash height; (nan, nan, nan) with no fluid."""
    x_min = np.inf
    x_max = -np.inf
    y_max = -np.inf
    for i in range(x.shape[0]):
        if kind[i] != FLUID:
            continue
        x_min = min(x_min, x[i])
        x_max = max(x_max, x[i])
        y_max = max(y_max, y[i])
    if x_max < x_min:
        return np.nan, np.nan, np.nan
    return x_min, x_max, y_max
