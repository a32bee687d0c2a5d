"""Damping (sponge) zone at the downstream end (method.md 8.12)."""
from numba import njit, prange

from sphtank.solver.kinds import FLUID


@njit(cache=True, parallel=True)
def damp_velocities(x, vx, vy, kind, x_start, length, beta_max, dt):
    """v <- v max(0, 1 - dt beta_max f^2), f = min(1, (x - x_start)/length), for fluid past x_start."""
    inv_l = 1.0 / length
    for i in prange(x.shape[0]):
        if kind[i] != FLUID or x[i] <= x_start:
            continue
        f = min(1.0, (x[i] - x_start) * inv_l)
        r = max(0.0, 1.0 - dt * beta_max * f * f)
        vx[i] *= r
        vy[i] *= r


@njit(cache=True, parallel=True)
def settle_fluid(kind, vx, vy, vx_stored, vy_stored, factor):
    """Relaxation before t = 0 (numerics.relaxation_time; not in docs/method.md, see
    docs/assumptions.md): every fluid velocity, current and previous, times factor = exp(-dt/tau)."""
    for i in prange(kind.shape[0]):
        if kind[i] != FLUID:
            continue
        vx[i] *= factor
        vy[i] *= factor
        vx_stored[i] *= factor
        vy_stored[i] *= factor
