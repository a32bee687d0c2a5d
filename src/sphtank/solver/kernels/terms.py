"""The physical terms of the pair sums, each written once (docs/method.md 1-5).

Every function here is one term between a particle i and a neighbour j, inlined into the
pair passes of rates.py and interpolate.py (`inline="always"`: numba splices it in before
LLVM sees the loop, so the loop still vectorises). They take the kernel's shape variable
t = 1 - q/2 and q = r/h rather than r, because the passes compute t once per pair and share
it between W and its gradient; a pass over a padded list clamps t at 0 so that pairs
beyond 2h add exactly nothing. The order of the operations inside each is part of the
result: the smoke profile's runs are bit-identical to the loops these terms were cut from,
so keep it when editing.

Sign convention: r_ij = r_i - r_j, v_ij = v_i - v_j, grad_i W_ij = F_ij r_ij (1.4).
"""
from numba import njit


@njit(cache=True, inline="always")
def kernel_shape(q):
    """t = 1 - q/2 of the quintic Wendland kernel (1.1), q = r/h in [0, 2)."""
    return 1.0 - 0.5 * q


@njit(cache=True, inline="always")
def wendland(t, q, ad):
    """W_ij = alpha_D (1 - q/2)^4 (2q + 1)   (1.1), ad = alpha_D = 7/(4 pi h^2) (1.2)."""
    return ad * t * t * t * t * (2.0 * q + 1.0)


@njit(cache=True, inline="always")
def wendland_gradient(t, fc):
    """F_ij = (1/r) dW/dr = fc (1 - q/2)^3 with fc = -5 alpha_D / h^2   (1.3-1.4)."""
    return fc * t * t * t


@njit(cache=True, inline="always")
def continuity(m_j, f_ij, v_dot_r):
    """One neighbour's share of d rho_i/dt = sum_j m_j v_ij . grad_i W_ij   (3.1)."""
    return m_j * f_ij * v_dot_r


@njit(cache=True, inline="always")
def viscosity_mu(h, v_dot_r, r2, eta2):
    """mu_ij = h v_ij . r_ij / (r_ij^2 + eta^2), eta^2 = 0.01 h^2   (3.4)."""
    return h * v_dot_r / (r2 + eta2)


@njit(cache=True, inline="always")
def monaghan_viscosity(alpha, c_i, c_j, mu, rho_i, rho_j):
    """-Pi_ij = alpha cbar_ij mu_ij / rhobar_ij for approaching particles (mu < 0), else 0
    (3.3, 3.5: the arithmetic means, so cbar/rhobar = (c_i + c_j)/(rho_i + rho_j)).

    It returns minus Pi (a value <= 0) because momentum_coefficient subtracts it: written
    as a sum with +Pi, the fast-math loop rounds the momentum differently (by 1e-14)."""
    return alpha * (c_i + c_j) * min(mu, 0.0) / (rho_i + rho_j)


@njit(cache=True, inline="always")
def momentum_coefficient(m_j, p_over_rho2_i, p_over_rho2_j, minus_pi_ij, f_ij):
    """m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) F_ij: one neighbour's share of
    d v_i/dt = -sum_j (this) r_ij   (3.2); minus_pi_ij from monaghan_viscosity."""
    return m_j * (p_over_rho2_i + p_over_rho2_j - minus_pi_ij) * f_ij


@njit(cache=True, inline="always")
def xsph_weight(w_ij, m_j, rho_i, rho_j):
    """m_j W_ij / rhobar_ij = 2 m_j W_ij / (rho_i + rho_j): the weight of v_j - v_i in the
    XSPH drift (3.6), before its coefficient epsilon."""
    return w_ij * 2.0 * m_j / (rho_i + rho_j)


@njit(cache=True, inline="always")
def density_diffusion(rho_i, rho_j, dy, f_ij, r2, eta2, m_j, hydro_i):
    """-(rho_j - rho_i - G_i (y_i - y_j)) (r_ij . grad_i W_ij)/(r^2 + eta^2) V_j:
    one fluid neighbour's share of the delta-SPH diffusion (3.7), before its factor
    2 delta h c0; hydro_i = G_i, the hydrostatic density gradient at i
    (hydrostatic_gradient; 0 for Molteni & Colagrossi's form), takes the hydrostatic part
    out (r_ij . grad_i W_ij = F_ij r^2)."""
    return -((rho_j - rho_i - hydro_i * dy) * f_ij * r2 / (r2 + eta2) * m_j / rho_j)


@njit(cache=True, inline="always")
def hydrostatic_gradient(hydro_c, rho_i, rho0, c0, cs_i):
    """rho_i g / c_i^2 = (rho0 g / c0^2)(rho_i / rho0)(c0 / c_i)^2: the hydrostatic density
    gradient (kg/m4) of the Tait equation at particle i's density and sound speed c_i (2.4),
    the hydrostatic part (3.7) takes out of the diffusion; hydro_c = rho0 g / c0^2 (0 for
    Molteni & Colagrossi's form).  At the bed of a column of depth d it is
    (1 + g d / c0^2)^(2 - gamma) of hydro_c, 0.95 with c0 = 10 sqrt(g d)."""
    r = c0 / cs_i
    return hydro_c * (rho_i / rho0) * r * r


@njit(cache=True, inline="always")
def renormalised_density_diffusion(rho_i, rho_j, grad_dot_r, f_ij, r2, eta2, m_j):
    """-(rho_j - rho_i + (1/2)(<grad rho>_i + <grad rho>_j) . r_ij) (r_ij . grad_i W_ij)/(r^2 + eta^2) V_j:
    one fluid neighbour's share of Antuono et al.'s (2010) diffusion (3.8), before its
    factor 2 delta h c0; grad_dot_r = (1/2)(<grad rho>_i + <grad rho>_j) . r_ij with the
    renormalised gradients of (3.9), so that a linear density field (hydrostatic or not)
    diffuses nothing."""
    return -((rho_j - rho_i + grad_dot_r) * f_ij * r2 / (r2 + eta2) * m_j / rho_j)


@njit(cache=True, inline="always")
def renormalisation_terms(f_ij, dx, dy, v_j):
    """-V_j F_ij (r_ij (x) r_ij): one neighbour's share of the renormalisation matrix
    L_i = sum_j V_j (r_j - r_i) (x) grad_i W_ij (3.9), as (L_xx, L_xy, L_yy)."""
    c = -v_j * f_ij
    return c * dx * dx, c * dx * dy, c * dy * dy


@njit(cache=True, inline="always")
def shifting_weight(w_ij, inv_w_dx, anti_clumping, power):
    """1 + R (W_ij / W(dx))^n: the weight of a neighbour's kernel gradient in the shift
    (3.10, Sun et al. 2017); R = 0 leaves Lind et al.'s (2012) Fickian shift."""
    return 1.0 + anti_clumping * (w_ij * inv_w_dx) ** power


@njit(cache=True, inline="always")
def shepard_volume_weight(w_ij, m_j, rho_j):
    """W_ij V_j = W_ij m_j / rho_j: a fluid neighbour's weight in the boundary and probe
    interpolations (5.2-5.3)."""
    return w_ij * m_j / rho_j


@njit(cache=True, inline="always")
def boundary_pressure(p_over_rho2_j, rho_j, gx, gy, dx, dy):
    """p_j + rho_j g . (r_i - r_j): a fluid neighbour's pressure carried to the boundary
    particle i along gravity (5.3), from the stored p_j/rho_j^2."""
    return p_over_rho2_j * rho_j * rho_j + rho_j * (gx * dx + gy * dy)
