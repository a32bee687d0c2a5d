"""Rigid bodies' particles: their loads (method.md 6.1-6.2) and rigid placement (6.5)."""
import math

from numba import njit

from sphtank.solver.kinds import BODY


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


@njit(cache=True, inline="always")
def line_tension(length, rate, initial_length, pretension, stiffness, damping):
    """T = max(0, T0 + k (l - l_initial) + c dl/dt), the damping only on a taut line: the
    paper's light spring, tension only (docs/method.md 6.7), N/m per m of width."""
    spring = pretension + stiffness * (length - initial_length)
    t = spring + damping * rate if spring > 0.0 else 0.0
    return max(t, 0.0)


@njit(cache=True)
def line_loads(q, v, line_body, line_local, line_anchor, line_l0, line_t0, line_k, line_c, tension, out):
    """The mooring lines' tensions and loads (docs/method.md 6.7: light linear springs,
    tension only): for line l on body s, fairlead r_l = R_G + Rot(theta) r_l^body moving at
    V + Omega x (r_l - R_G), length l and unit vector e from fairlead to anchor,
    T = max(0, T0 + k (l - l0) + c dl/dt) with the damping only on a taut line; out[s] =
    (Fx, Fy, M about G) = sum over s's lines of T e and (r_l - R_G) x T e.  tension[l] = T."""
    out[:, :] = 0.0
    for n in range(line_body.shape[0]):
        s = line_body[n]
        c = math.cos(q[s, 2])
        sn = math.sin(q[s, 2])
        rx = c * line_local[n, 0] - sn * line_local[n, 1]
        ry = sn * line_local[n, 0] + c * line_local[n, 1]
        dx = line_anchor[n, 0] - (q[s, 0] + rx)
        dy = line_anchor[n, 1] - (q[s, 1] + ry)
        length = math.hypot(dx, dy)
        ex = dx / length
        ey = dy / length
        rate = -((v[s, 0] - v[s, 2] * ry) * ex + (v[s, 1] + v[s, 2] * rx) * ey)
        t = line_tension(length, rate, line_l0[n], line_t0[n], line_k[n], line_c[n])
        tension[n] = t
        fx = t * ex
        fy = t * ey
        out[s, 0] += fx
        out[s, 1] += fy
        out[s, 2] += rx * fy - ry * fx


@njit(cache=True)
def rig_loads(q, v, q0, point0, rig_local, rig_k, rig_c, out):
    """A rig's loads on each body (docs/method.md 6.10): its point P, at point0[s] at the
    start and rig_local[s] from G there, at R_G + Rot(theta) rig_local moving at V + Omega x
    (r_P - R_G); sway F_x = -k_x (x_P - x_P0) - c_x u_P, heave F_y = -k_y (y_P - y_P0) -
    c_y w_P, roll M = -k_r theta - c_r Omega plus (r_P - R_G) x F.  out[s] = (Fx, Fy, M about G)."""
    for s in range(q.shape[0]):
        c = math.cos(q[s, 2])
        sn = math.sin(q[s, 2])
        rx = c * rig_local[s, 0] - sn * rig_local[s, 1]
        ry = sn * rig_local[s, 0] + c * rig_local[s, 1]
        fx = -rig_k[s, 0] * (q[s, 0] + rx - point0[s, 0]) - rig_c[s, 0] * (v[s, 0] - v[s, 2] * ry)
        fy = -rig_k[s, 1] * (q[s, 1] + ry - point0[s, 1]) - rig_c[s, 1] * (v[s, 1] + v[s, 2] * rx)
        out[s, 0] = fx
        out[s, 1] = fy
        out[s, 2] = -rig_k[s, 2] * (q[s, 2] - q0[s, 2]) - rig_c[s, 2] * v[s, 2] + rx * fy - ry * fx


@njit(cache=True)
def body_accelerations(loads, lines, mass, dof_mass, gravity, free, acc):
    """dV/dt = (F + F_moor) / M_d - g M / M_d, dOmega/dt = (M_G + M_moor) / I_d (6.3, 6.10),
    with M_d = dof_mass[s, d] the mass that moves with dof d (M, or M and a rig's extra mass;
    I_G and its extra for roll) and M the body's, whose weight it is; zero for the locked
    degrees of freedom (free[s, d] = 0)."""
    for s in range(loads.shape[0]):
        acc[s, 0] = (loads[s, 0] + lines[s, 0]) / dof_mass[s, 0] * free[s, 0]
        acc[s, 1] = ((loads[s, 1] + lines[s, 1]) / dof_mass[s, 1] - gravity * (mass[s] / dof_mass[s, 1])) * free[s, 1]
        acc[s, 2] = (loads[s, 2] + lines[s, 2]) / dof_mass[s, 2] * free[s, 2]
