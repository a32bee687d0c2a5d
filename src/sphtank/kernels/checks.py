"""Run guards and global diagnostics (serial passes over the particles)."""
import numpy as np
from numba import njit

from .rates import FLUID

# guard codes
OK, NOT_FINITE, LEFT_DOMAIN, THROUGH_WALL, DENSITY = 0, 1, 2, 3, 4


@njit(cache=True)
def guard(x, y, vx, vy, rho, kind, rho0, bound, x_lo, x_hi, y_lo, wall_tol, length):
    """First offending particle and what is wrong: (code, index, value).

    NOT_FINITE: a NaN or inf in position, velocity or density (value: the field 0..4);
    LEFT_DOMAIN: a fluid particle outside the walls' outer extent (value: x);
    THROUGH_WALL: a fluid particle beyond a wall's first boundary layer (value: x or y);
    DENSITY: a fluid particle with |rho/rho0 - 1| > bound (value: rho).
    """
    for i in range(x.shape[0]):
        vals = (x[i], y[i], vx[i], vy[i], rho[i])
        for f in range(5):
            if not np.isfinite(vals[f]):
                return NOT_FINITE, i, float(f)
        if kind[i] != FLUID:
            continue
        if x[i] < x_lo or x[i] > x_hi or y[i] < y_lo:
            return LEFT_DOMAIN, i, x[i]
        if x[i] < -wall_tol or x[i] > length + wall_tol:
            return THROUGH_WALL, i, x[i]
        if y[i] < -wall_tol:
            return THROUGH_WALL, i, y[i]
        if abs(rho[i] / rho0 - 1.0) > bound:
            return DENSITY, i, rho[i]
    return OK, -1, 0.0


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
