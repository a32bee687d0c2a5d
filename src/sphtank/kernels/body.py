"""Rigid bodies' particles: their loads (method.md 6.1-6.2) and rigid placement (6.5)."""
import math

from numba import njit

from .rates import BODY


@njit(cache=True)
def body_loads(x, y, ax, ay, mass, kind, xc, yc, out):
    """out[k] = (Fx, Fy, M) of body k: F = sum_a m_a dv_a/dt|SPH (6.1, gravity excluded),
    M = sum_a (x_a - xc) F_a,y - (y_a - yc) F_a,x about (xc[k], yc[k]), anticlockwise
    positive (per unit width: N/m and N m/m).  A pass over all particles: for output times."""
    out[:, :] = 0.0
    for i in range(x.shape[0]):
        b = kind[i] - BODY
        if b < 0:
            continue
        fx = mass[i] * ax[i]
        fy = mass[i] * ay[i]
        out[b, 0] += fx
        out[b, 1] += fy
        out[b, 2] += (x[i] - xc[b]) * fy - (y[i] - yc[b]) * fx


@njit(cache=True)
def moving_body_loads(index, slot, x, y, ax, ay, mass, q, out):
    """The loads (6.2) of the moving bodies over their particles only: index holds the
    particles, slot[n] the moving body of index[n]; q[s] = (X_G, Y_G, theta) of body s.
    out[s] = (Fx, Fy, M about the centre of gravity, anticlockwise positive)."""
    out[:, :] = 0.0
    for n in range(index.shape[0]):
        i = index[n]
        s = slot[n]
        fx = mass[i] * ax[i]
        fy = mass[i] * ay[i]
        out[s, 0] += fx
        out[s, 1] += fy
        out[s, 2] += (x[i] - q[s, 0]) * fy - (y[i] - q[s, 1]) * fx


@njit(cache=True)
def place_body_particles(index, slot, x_ref, y_ref, q, v, x, y, vx, vy):
    """Rigid placement of body particles by exact rotation about the centre of gravity:
    r_a = R_G + Rot(theta) r_a^body, with r_a^body = (x_ref, y_ref) the particle's offset at
    theta = 0, and velocity v_a = V + Omega x (r_a - R_G), theta anticlockwise positive:
    u_a = U - Omega (y_a - Y_G), w_a = W + Omega (x_a - X_G)   (6.4-6.5, 6.3 note)."""
    for n in range(index.shape[0]):
        i = index[n]
        s = slot[n]
        c = math.cos(q[s, 2])
        sn = math.sin(q[s, 2])
        rx = c * x_ref[i] - sn * y_ref[i]
        ry = sn * x_ref[i] + c * y_ref[i]
        x[i] = q[s, 0] + rx
        y[i] = q[s, 1] + ry
        vx[i] = v[s, 0] - v[s, 2] * ry
        vy[i] = v[s, 1] + v[s, 2] * rx
