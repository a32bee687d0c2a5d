"""Density correction of dynamic boundary particles (docs/method.md 4-5)."""
from numba import njit, prange

from sphtank.solver.kernels.eos import tait_density
from sphtank.solver.kernels.rates import B_COUNT, B_MW, B_PW, B_RHO, B_VW, B_Y
from sphtank.solver.kinds import FLUID

# codes of numerics.boundary_correction.form
FORMS = {"none": 0, "mean_hydrostatic": 1, "shepard": 2, "complement": 3}
SHEPARD_MIN = 0.05  # (5.5): below this kernel coverage the continuity density is kept


@njit(cache=True, parallel=True)
def correct_boundary_density(rho, y, kind, bsum, form, beta, rho0, c0, b, gamma, g, uncorrected, clip):
    """Blend each boundary particle's continuity density with the fluid estimate,
    rho_b <- (1 - beta) rho_b + beta rho*   (5.4), then floor rho_b >= rho0 (section 4).

    form 1, mean_hydrostatic (5.7, the default):
        rho* = (1/N) sum_F rho_j + rho0 g (ybar_F - y_b) / c0^2
    form 2, shepard (5.2-5.3): rho* = EoS^-1( sum_F (p_j + rho_j g.(r_b - r_j)) W V_j / sum_F W V_j )
    form 3, complement (5.6): rho* = sum_F m_j W + rho0 (1 - sum_F V_j W)
    A boundary particle with no fluid neighbour keeps its continuity density, and so does
    one whose kind k has uncorrected[k] != 0 (the particles of free bodies, by default:
    the blend makes their pressure follow the fluid instead of their own compression, and
    a free body's heave on the compressible water then gains energy; docs/scenes.md).
    A fluid particle whose pressure the momentum equation clips (clip[i] != 0: next to a
    boundary, numerics.negative_pressure) gets the boundary particles' floor rho >= rho0 too:
    fluid in contact with a boundary is never in tension, and its density keeps no memory
    of an expansion that no pressure resisted.
    """
    inv_c2 = 1.0 / (c0 * c0)
    for i in prange(rho.shape[0]):
        if kind[i] == FLUID:
            if clip[i] != 0 and rho[i] < rho0:
                rho[i] = rho0
            continue
        r = rho[i]
        nf = bsum[B_COUNT, i]
        if form != 0 and nf > 0.0 and uncorrected[kind[i]] == 0:
            if form == 1:
                rs = bsum[B_RHO, i] / nf + rho0 * g * (bsum[B_Y, i] / nf - y[i]) * inv_c2
                r = (1.0 - beta) * r + beta * rs
            elif form == 2:
                sw = bsum[B_VW, i]
                if sw >= SHEPARD_MIN:
                    ps = bsum[B_PW, i] / sw
                    if ps < -0.999 * b:
                        ps = -0.999 * b
                    r = (1.0 - beta) * r + beta * tait_density(ps, rho0, b, gamma)
            else:
                rs = bsum[B_MW, i] + rho0 * (1.0 - bsum[B_VW, i])
                r = (1.0 - beta) * r + beta * rs
        if r < rho0:
            r = rho0
        rho[i] = r
