"""Prescribed motion of the paddle's boundary particles."""
from numba import njit, prange

from .rates import PADDLE


@njit(cache=True, parallel=True)
def move_piston(x, vx, x_ref, kind, displacement, velocity):
    """Piston particles: x = x_ref + X(t), vx = U(t)."""
    for i in prange(x.shape[0]):
        if kind[i] == PADDLE:
            x[i] = x_ref[i] + displacement
            vx[i] = velocity
