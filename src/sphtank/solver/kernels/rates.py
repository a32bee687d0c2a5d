"""The pair loop: continuity, momentum with Monaghan viscosity, XSPH, and the
fluid sums that the boundary density correction needs (docs/method.md 3.1-3.7, 5).

Gather form: particle i sums over its neighbours j and writes only its own rates,
so every sum runs in the same (cell-sorted) order whatever the thread count and
the results are bitwise identical on 1 and 2 threads.

Why about 600 lines: the neighbour lists and the passes over them share their padding,
index mask and fast-math flags, which must stay together for the loops to vectorise.

The passes take the state, the lists, the constants and the rates as named tuples
(PairState, Neighbours, Constants, PairRates) and read each array into a local, one
statement each, before their prange loop; the per-particle sums they call (_moving_sums,
_fluid_sums, _boundary_sums) take those locals.  numba 0.68 drops a parallel loop's
writes through a named tuple, or into arrays unpacked from one in a single tuple
assignment (solver/integrators.py), and the per-particle sums must inline into the loop
as plain array reads for it to vectorise.
"""
from typing import NamedTuple

import numpy as np
from numba import njit, prange

from sphtank.solver.kernels.terms import (boundary_pressure, continuity, density_diffusion, hydrostatic_gradient,
                                          kernel_shape, momentum_coefficient, monaghan_viscosity,
                                          renormalisation_terms, renormalised_density_diffusion,
                                          shepard_volume_weight, viscosity_mu, wendland, wendland_gradient,
                                          xsph_weight)
from sphtank.solver.kinds import BODY, FLUID

# numerics.density_diffusion_form as the kernels see it (Constants.ddt_form): Molteni &
# Colagrossi's form is Fourtakas et al.'s with hydro_c = 0 (3.7); Antuono et al.'s needs the
# renormalised density gradients first (3.8-3.9)
DIFFUSION_FORMS = {"fourtakas": 0, "molteni_colagrossi": 1, "antuono": 2}
ANTUONO = DIFFUSION_FORMS["antuono"]
# below this determinant of the renormalisation matrix L_i (1 for a full support, about
# 1/4 at a flat free surface) a particle's support is too one-sided to invert: its
# density gradient is taken as zero there, and its pairs diffuse as in (3.7) (ASSUMPTION)
RENORMALISATION_MIN_DET = 0.05

# rows of the boundary-sum array bsum (fluid neighbours of a boundary particle)
B_COUNT, B_RHO, B_Y, B_VW, B_MW, B_PW = range(6)
N_BSUM = 6


class Constants(NamedTuple):
    """Everything a kernel needs that is not an array.  SI units."""

    h: float  # smoothing length, m
    inv_h: float
    four_h2: float  # (2h)^2, m^2
    ad: float  # alpha_D = 7/(4 pi h^2), 1/m^2
    fc: float  # -5 alpha_D / h^2, gradient factor (1.4)
    eta2: float  # 0.01 h^2, m^2 (3.4)
    alpha: float  # artificial viscosity
    rho0: float  # kg/m3
    c0: float  # m/s
    b: float  # Tait B, Pa
    gamma: float
    gx: float  # gravity vector, m/s2
    gy: float
    xsph: float  # XSPH epsilon (0 = off)
    ddt: float  # delta-SPH density diffusion coefficient delta (0 = off)
    ddt_c: float  # delta h c0 * 2, m^2/s
    hydro_c: float  # rho0 g / c0^2, kg/m4: the hydrostatic density gradient at the surface (3.7)
    x0: float  # cell grid origin, m
    y0: float
    inv_s: float  # 1 / cell size, 1/m
    ncx: int  # cells along x
    ncy: int  # cells along y
    span: int  # cells scanned either side (1: cells >= 2h, 2: cells >= h)
    skin: float  # cell-list skin, m: particles move less than skin/2 between sorts
    ddt_form: int  # DIFFUSION_FORMS[numerics.density_diffusion_form]


# The kernels take the state, the neighbours and the rates as named tuples. A parallel kernel
# reads each array out of its tuple by attribute, into a local, before its prange loop:
# numba 0.68's parfors silently drop the writes to an array unpacked from a tuple
# (`a, b = t`) or indexed through one inside the loop (`t.a[i] = ...`), numba issue 2651's
# family; test_engine.py's fast-against-reference test catches it.
class PairState(NamedTuple):
    """The particle state the pair sums read (rows of Particles and the EOS's outputs)."""

    x: np.ndarray  # m
    y: np.ndarray
    vx: np.ndarray  # m/s
    vy: np.ndarray
    rho: np.ndarray  # kg/m3
    mass: np.ndarray  # kg per m of width
    p_over_rho2: np.ndarray  # p / rho^2, m^5 / (kg s^2), max(p, 0)/rho^2 where clipped (2.1)
    cs: np.ndarray  # local sound speed, m/s (2.4)
    kind: np.ndarray  # FLUID, WALL, PADDLE, BODY + k (solver/kinds.py)
    grad_rho_x: np.ndarray  # renormalised density gradient of the fluid, kg/m4 (3.9; Antuono's
    grad_rho_y: np.ndarray  # diffusion only: written by pair_rates, zero otherwise)


class Neighbours(NamedTuple):
    """The Verlet lists of the last sort (build_neighbour_lists)."""

    nbr: np.ndarray  # (n, width) int32, padded rows
    count: np.ndarray  # neighbours per particle
    n_moving: np.ndarray  # fluid and body neighbours per particle


class CellList(NamedTuple):
    """The cell list of the last sort (cells.sort_by_cell)."""

    cell_of: np.ndarray
    cell_start: np.ndarray
    cell_fluid: np.ndarray


class PairRates(NamedTuple):
    """What the pair sums write: the rates of (3.1)-(3.7) and the boundary sums of (5)."""

    ax: np.ndarray  # m/s2, without gravity
    ay: np.ndarray
    drho: np.ndarray  # kg/(m3 s)
    xsx: np.ndarray  # XSPH drift, m/s
    xsy: np.ndarray
    mu_max: np.ndarray  # max_j |mu_ij| (3.4, 7.10), m/s
    bsum: np.ndarray  # (N_BSUM, n) fluid sums of the boundary particles


@njit(cache=True, parallel=True)
def count_pairs(x, y, cell_of, cell_start, const, out):
    """Directed neighbour pairs within 2h per particle (for benchmarks)."""
    n = x.shape[0]
    ncx = const.ncx
    ncy = const.ncy
    span = const.span
    for i in prange(n):
        c = cell_of[i]
        cix = c // ncy
        ciy = c - cix * ncy
        cnt = 0
        for ix in range(max(cix - span, 0), min(cix + span, ncx - 1) + 1):
            col = ix * ncy
            for j in range(cell_start[col + max(ciy - span, 0)],
                           cell_start[col + min(ciy + span, ncy - 1) + 1]):
                dx = x[i] - x[j]
                dy = y[i] - y[j]
                if dx * dx + dy * dy < const.four_h2 and j != i:
                    cnt += 1
        out[i] = cnt


@njit(cache=True)
def step_limits(ax, ay, vx, vy, cs, mu_max, kind, gx, gy):
    """Largest |f| over fluid (force per unit mass incl. gravity, 7.9), largest sound
    speed, largest |mu| (7.10) and largest speed; adds gravity to the fluid in place."""
    fmax = 0.0
    cmax = 0.0
    mmax = 0.0
    vmax = 0.0
    for i in range(ax.shape[0]):
        if kind[i] == FLUID:
            ax[i] += gx
            ay[i] += gy
            f2 = ax[i] * ax[i] + ay[i] * ay[i]
            if f2 > fmax:
                fmax = f2
        if cs[i] > cmax:
            cmax = cs[i]
        if mu_max[i] > mmax:
            mmax = mu_max[i]
        v2 = vx[i] * vx[i] + vy[i] * vy[i]
        if v2 > vmax:
            vmax = v2
    return np.sqrt(fmax), cmax, mmax, np.sqrt(vmax)


# ----------------------------------------------------------------------------- fast kernel
# Neighbour lists are padded (with the particle itself) to a multiple of LIST_PAD, the
# number of float64 lanes in the pair loop's vectors: LLVM vectorises it 4 wide (AVX2, and
# its default 256-bit vectors on AVX-512), so no list ends in a scalar remainder.  8 (the
# float32 prototype's width) computed up to 7 zero pairs more per particle: 4 gives the same
# rates bitwise and a step 0.91-0.96 of the time (docs/performance.md).
LIST_PAD = 4
FASTMATH = {"nnan", "ninf", "nsz", "arcp", "contract", "reassoc"}
# The list kernels read j = nbr[i, jj] & INDEX_MASK: the mask tells LLVM that j is not
# negative, which drops numba's wrap-around test and lets the vector gathers use 32-bit
# indices (rates 2.8 -> 2.1 ms on the 43.8k still-water tank, 2 threads).
INDEX_MASK = 0x7FFFFFFF


@njit(cache=True, inline="always")
def padded_length(cnt):
    """The length of a neighbour list of cnt entries with its padding (LIST_PAD)."""
    return ((cnt + LIST_PAD - 1) // LIST_PAD) * LIST_PAD


@njit(cache=True, parallel=True)
def build_neighbour_lists(x, y, kind, cells, const, reach2, neighbours, near_boundary):
    """Neighbour lists within the reach 2h + skin (Verlet lists), rebuilt at every sort.

    nbr[i, :count[i]] are the neighbours j != i in cell-sorted order; the list is padded
    with i itself up to a multiple of LIST_PAD (the self pair contributes exactly zero).
    n_moving[i] counts the fluid and body neighbours (0: a boundary particle to skip).
    near_boundary[i] = 1 for a fluid particle with a wall, paddle or body particle within
    the reach (numerics.negative_pressure = near_boundaries), else 0.

    The scan is branch-free: every candidate j is stored at the next free slot and the
    slot advances only when j is inside the reach; the kinds (n_moving, near_boundary)
    are read afterwards over the list alone.  In a developed flow the inside/outside
    test is unpredictable, and the branch version spent most of its time in
    mispredictions (8 ms against 5.4 ms for this one on 48k particles, 2 threads).  A
    store past the row's end lands on its last slot, so a list is complete only when it
    is shorter than the row: returns the longest list, and if that is not below
    nbr.shape[1] the caller enlarges nbr and calls again.  cells: the CellList of the sort;
    neighbours: the Neighbours to fill (nbr, count, n_moving)."""
    cell_of = cells.cell_of
    cell_start = cells.cell_start
    nbr = neighbours.nbr
    count = neighbours.count
    n_moving = neighbours.n_moving
    n = x.shape[0]
    ncx = const.ncx
    ncy = const.ncy
    span = const.span
    last = nbr.shape[1] - 1
    longest = 0
    for i in prange(n):
        c = cell_of[i]
        cix = c // ncy
        ciy = c - cix * ncy
        xi = x[i]
        yi = y[i]
        cnt = 0
        mov = 0
        bnd = 0
        for ix in range(max(cix - span, 0), min(cix + span, ncx - 1) + 1):
            col = ix * ncy
            for j in range(cell_start[col + max(ciy - span, 0)],
                           cell_start[col + min(ciy + span, ncy - 1) + 1]):
                dx = xi - x[j]
                dy = yi - y[j]
                inside = np.int64((dx * dx + dy * dy < reach2) & (j != i))
                nbr[i, min(cnt, last)] = j
                cnt += inside
        # the kinds over the finished list (about 28 entries) rather than over the ~60
        # candidates of the scan: the same counts and flags in 0.73 of the build's time
        for jj in range(min(cnt, last + 1)):
            kj = kind[nbr[i, jj]]
            mov += np.int64((kj == FLUID) | (kj >= BODY))
            bnd |= np.int64(kj != FLUID)
        count[i] = cnt
        n_moving[i] = mov
        near_boundary[i] = bnd if kind[i] == FLUID else 0
        if cnt <= last:
            for q in range(cnt, min(padded_length(cnt), last + 1)):
                nbr[i, q] = i
        longest = max(longest, cnt)
    return longest


@njit(cache=True, inline="always", fastmath=FASTMATH, error_model="numpy")
def _moving_sums(i, x, y, vx, vy, rho, mass, p_over_rho2, cs, nbr, nb, const):
    """Continuity, momentum and a bound on |mu|max of a fluid or body particle over its
    padded neighbour list, branch-free so that it vectorises (3.1-3.5).

    A max-reduction does not vectorise, so |mu|max (7.10) is bounded by the 8-norm
    (sum_j mu^8)^(1/8) over the neighbours: never below the max and at most
    N^(1/8) = 1.5 times it for N = 30 neighbours (a slightly shorter, safe dt)."""
    xi = x[i]
    yi = y[i]
    vxi = vx[i]
    vyi = vy[i]
    rhoi = rho[i]
    p_over_rho2_i = p_over_rho2[i]
    csi = cs[i]
    d_rho = 0.0
    a_x = 0.0
    a_y = 0.0
    mum = 0.0
    for jj in range(nb):
        j = nbr[i, jj] & INDEX_MASK
        dx = xi - x[j]
        dy = yi - y[j]
        r2 = dx * dx + dy * dy
        q = np.sqrt(r2) * const.inv_h
        t = max(kernel_shape(q), 0.0)
        fw = wendland_gradient(t, const.fc)
        dvx = vxi - vx[j]
        dvy = vyi - vy[j]
        vdotr = dvx * dx + dvy * dy
        mj = mass[j]
        d_rho += continuity(mj, fw, vdotr)
        mu = viscosity_mu(const.h, vdotr, r2, const.eta2)
        visc = monaghan_viscosity(const.alpha, csi, cs[j], mu, rhoi, rho[j])
        coef = momentum_coefficient(mj, p_over_rho2_i, p_over_rho2[j], visc, fw)
        a_x -= coef * dx
        a_y -= coef * dy
        inside = 1.0 if r2 < const.four_h2 else 0.0
        m2 = mu * mu * inside
        m4 = m2 * m2
        mum += m4 * m4
    return d_rho, a_x, a_y, np.sqrt(np.sqrt(np.sqrt(mum)))  # not pow: 2.1 -> 1.8 ms


@njit(cache=True, inline="always", fastmath=FASTMATH, error_model="numpy")
def _fluid_sums(i, x, y, vx, vy, rho, mass, p_over_rho2, cs, kind, nbr, nb, const):
    """A fluid particle's continuity, momentum and |mu|max bound (3.1-3.5, as _moving_sums),
    XSPH drift (3.6) and delta-SPH density diffusion (3.7, over its fluid neighbours) in one
    branch-free loop over its padded list: the pair's distance, kernel and gathers are
    computed once for all of them.  Two loops (a pass each) over the same list took 1.4
    times as long (docs/performance.md, "Where a step's time goes").  The continuity and
    momentum lines repeat _moving_sums' (each term is terms.py's): the two loops calling one
    per-pair helper that returns the four shares ran 1.2-1.5 times as long (measured side by
    side, fastmath and the numpy error model on the helper too)."""
    xi = x[i]
    yi = y[i]
    vxi = vx[i]
    vyi = vy[i]
    rhoi = rho[i]
    p_over_rho2_i = p_over_rho2[i]
    csi = cs[i]
    hydro_i = hydrostatic_gradient(const.hydro_c, rhoi, const.rho0, const.c0, csi)
    d_rho = 0.0
    a_x = 0.0
    a_y = 0.0
    mum = 0.0
    s_x = 0.0
    s_y = 0.0
    dd = 0.0
    for jj in range(nb):
        j = nbr[i, jj] & INDEX_MASK
        dx = xi - x[j]
        dy = yi - y[j]
        r2 = dx * dx + dy * dy
        q = np.sqrt(r2) * const.inv_h
        t = max(kernel_shape(q), 0.0)
        fw = wendland_gradient(t, const.fc)
        dvx = vxi - vx[j]
        dvy = vyi - vy[j]
        vdotr = dvx * dx + dvy * dy
        mj = mass[j]
        rhoj = rho[j]
        d_rho += continuity(mj, fw, vdotr)
        mu = viscosity_mu(const.h, vdotr, r2, const.eta2)
        visc = monaghan_viscosity(const.alpha, csi, cs[j], mu, rhoi, rhoj)
        coef = momentum_coefficient(mj, p_over_rho2_i, p_over_rho2[j], visc, fw)
        a_x -= coef * dx
        a_y -= coef * dy
        inside = 1.0 if r2 < const.four_h2 else 0.0
        m2 = mu * mu * inside
        m4 = m2 * m2
        mum += m4 * m4
        fl = 1.0 if kind[j] == FLUID else 0.0
        w = wendland(t, q, const.ad)
        wv = xsph_weight(w, mj, rhoi, rhoj) * fl
        s_x -= wv * dvx
        s_y -= wv * dvy
        dd += density_diffusion(rhoi, rhoj, dy, fw, r2, const.eta2, mj, hydro_i) * fl
    return (d_rho, a_x, a_y, np.sqrt(np.sqrt(np.sqrt(mum))),
            const.xsph * s_x, const.xsph * s_y, const.ddt_c * dd)


@njit(cache=True, inline="always", fastmath=FASTMATH, error_model="numpy")
def _fluid_extras_renormalised(i, x, y, vx, vy, rho, mass, kind, grad_rho_x, grad_rho_y, nbr, nb, const):
    """The XSPH drift (3.6) and Antuono et al.'s diffusion (3.8), which needs the renormalised
    gradients of every neighbour first (_density_gradient_pass): a loop and a pass of its own
    after _moving_pass, so that the other forms' fused loop (_fluid_sums) stays as it is."""
    xi = x[i]
    yi = y[i]
    vxi = vx[i]
    vyi = vy[i]
    rhoi = rho[i]
    gxi = grad_rho_x[i]
    gyi = grad_rho_y[i]
    s_x = 0.0
    s_y = 0.0
    dd = 0.0
    for jj in range(nb):
        j = nbr[i, jj] & INDEX_MASK
        dx = xi - x[j]
        dy = yi - y[j]
        r2 = dx * dx + dy * dy
        q = np.sqrt(r2) * const.inv_h
        t = max(kernel_shape(q), 0.0)
        fl = 1.0 if kind[j] == FLUID else 0.0
        mj = mass[j]
        rhoj = rho[j]
        w = wendland(t, q, const.ad)
        wv = xsph_weight(w, mj, rhoi, rhoj) * fl
        s_x -= wv * (vxi - vx[j])
        s_y -= wv * (vyi - vy[j])
        gdr = 0.5 * ((gxi + grad_rho_x[j]) * dx + (gyi + grad_rho_y[j]) * dy)
        dd += renormalised_density_diffusion(rhoi, rhoj, gdr, wendland_gradient(t, const.fc), r2, const.eta2, mj) * fl
    return const.xsph * s_x, const.xsph * s_y, const.ddt_c * dd


@njit(cache=True, inline="always", fastmath=FASTMATH, error_model="numpy")
def renormalisation_matrix(i, x, y, rho, mass, kind, nbr, nb, const, fluid_only):
    """L_i = sum_j V_j (r_j - r_i) (x) grad_i W_ij of (3.9) as (L_xx, L_xy, L_yy), over the
    fluid neighbours (fluid_only) or over every neighbour (the shifting's lambda_i, 3.11)."""
    xi = x[i]
    yi = y[i]
    lxx = 0.0
    lxy = 0.0
    lyy = 0.0
    for jj in range(nb):
        j = nbr[i, jj] & INDEX_MASK
        dx = xi - x[j]
        dy = yi - y[j]
        q = np.sqrt(dx * dx + dy * dy) * const.inv_h
        fw = wendland_gradient(max(kernel_shape(q), 0.0), const.fc)
        if fluid_only:
            fw *= 1.0 if kind[j] == FLUID else 0.0
        l_xx, l_xy, l_yy = renormalisation_terms(fw, dx, dy, mass[j] / rho[j])
        lxx += l_xx
        lxy += l_xy
        lyy += l_yy
    return lxx, lxy, lyy


@njit(cache=True, inline="always", fastmath=FASTMATH, error_model="numpy")
def renormalised_field_gradient(i, x, y, f, rho, mass, kind, nbr, nb, const, lxx, lxy, lyy):
    """<grad f>_i = L_i^-1 sum_j (f_j - f_i) grad_i W_ij V_j over the fluid neighbours (3.9),
    given L_i; zero where det L_i < RENORMALISATION_MIN_DET."""
    xi = x[i]
    yi = y[i]
    fi = f[i]
    g_x = 0.0
    g_y = 0.0
    for jj in range(nb):
        j = nbr[i, jj] & INDEX_MASK
        dx = xi - x[j]
        dy = yi - y[j]
        q = np.sqrt(dx * dx + dy * dy) * const.inv_h
        fw = wendland_gradient(max(kernel_shape(q), 0.0), const.fc) * (1.0 if kind[j] == FLUID else 0.0)
        c = (f[j] - fi) * fw * mass[j] / rho[j]
        g_x += c * dx
        g_y += c * dy
    det = lxx * lyy - lxy * lxy
    if det < RENORMALISATION_MIN_DET:
        return 0.0, 0.0
    return (lyy * g_x - lxy * g_y) / det, (lxx * g_y - lxy * g_x) / det


@njit(cache=True, inline="always", fastmath=FASTMATH, error_model="numpy")
def renormalised_gradient(i, x, y, rho, mass, kind, nbr, nb, const):
    """(<grad rho>_i, L_i): the renormalised density gradient (3.9) over the fluid neighbours
    and its matrix, as (g_x, g_y, L_xx, L_xy, L_yy).  Antuono's diffusion and the shifting
    use it."""
    lxx, lxy, lyy = renormalisation_matrix(i, x, y, rho, mass, kind, nbr, nb, const, True)
    g_x, g_y = renormalised_field_gradient(i, x, y, rho, rho, mass, kind, nbr, nb, const, lxx, lxy, lyy)
    return g_x, g_y, lxx, lxy, lyy


@njit(cache=True, parallel=True, fastmath=FASTMATH, error_model="numpy")
def _density_gradient_pass(state, neighbours, const):
    """The fluid's renormalised density gradients (3.9) into state.grad_rho_x, _y (zero for
    the other kinds): Antuono et al.'s diffusion (3.8) reads them for both particles of a pair."""
    x = state.x
    y = state.y
    rho = state.rho
    mass = state.mass
    kind = state.kind
    grad_rho_x = state.grad_rho_x
    grad_rho_y = state.grad_rho_y
    nbr = neighbours.nbr
    count = neighbours.count
    for i in prange(x.shape[0]):
        g_x = 0.0
        g_y = 0.0
        if kind[i] == FLUID:
            g_x, g_y, _, _, _ = renormalised_gradient(i, x, y, rho, mass, kind, nbr, padded_length(count[i]), const)
        grad_rho_x[i] = g_x
        grad_rho_y[i] = g_y


@njit(cache=True)
def pair_rates(state, neighbours, const, rates):
    """The rates of reference.pair_rates_reference (same equations, same outputs) over neighbour
    lists, in passes: the fluid and body particles' sums (_moving_pass, or _fused_pass with
    the fluid's XSPH and delta-SPH sums in the same loop where the scene has them), then the
    boundary particles' (_boundary_pass).  Each particle's sums run over its own list in a fixed order, so
    the result does not depend on the thread count.  Body particles are boundary
    particles (their density from the fluid side, 4-5) that also get the momentum sum,
    m_a times which is their load (6.1), so they are in both passes.  xsx, xsy are
    written only with XSPH or delta-SPH on (zero otherwise, as allocated).

    One loop holding every branch (fluid, body, boundary, extras) cost the vectorised
    loop its speed: inside the time loop at dx = 0.01 on the AMD host a step in passes
    takes 0.88 (case 2), 0.93 (case 1, delta-SPH), 0.92 (still water) and 0.88 (dam break)
    of that kernel's (docs/performance.md)."""
    if const.xsph > 0.0 or const.ddt > 0.0:
        _fused_pass(state, neighbours, const, rates)
    else:
        _moving_pass(state, neighbours, const, rates)
    _boundary_pass(state, neighbours, const, rates)


@njit(cache=True)
def boundary_sums(state, neighbours, const, rates):
    """The boundary particles' pass of pair_rates alone: their continuity rate and the fluid
    sums of the density correction at the current state (method.md 5), for a scheme whose
    step starts from older rates (7.6a)."""
    _boundary_pass(state, neighbours, const, rates)


@njit(cache=True)
def pair_rates_renormalised(state, neighbours, const, rates):
    """pair_rates with Antuono et al.'s diffusion (3.8): the renormalised density gradients
    (3.9) first, then the fluid's extras with them.  A kernel of its own, which the model
    calls only for that form, so that a run without it never compiles its passes."""
    _moving_pass(state, neighbours, const, rates)
    _density_gradient_pass(state, neighbours, const)
    _fluid_extras_renormalised_pass(state, neighbours, const, rates)
    _boundary_pass(state, neighbours, const, rates)


@njit(cache=True, parallel=True, fastmath=FASTMATH, error_model="numpy")
def _moving_pass(state, neighbours, const, rates):
    """Fluid and body particles: one branch-free, vectorised loop each over the padded
    list (3.1-3.5); zero rates for the wall and paddle particles, zero bsum for the fluid."""
    x = state.x
    y = state.y
    vx = state.vx
    vy = state.vy
    rho = state.rho
    mass = state.mass
    p_over_rho2 = state.p_over_rho2
    cs = state.cs
    kind = state.kind
    nbr = neighbours.nbr
    count = neighbours.count
    ax = rates.ax
    ay = rates.ay
    drho = rates.drho
    mu_max = rates.mu_max
    bsum = rates.bsum
    for i in prange(x.shape[0]):
        ki = kind[i]
        a_x = 0.0
        a_y = 0.0
        mum = 0.0
        if ki == FLUID or ki >= BODY:
            d_rho, a_x, a_y, mum = _moving_sums(i, x, y, vx, vy, rho, mass, p_over_rho2, cs, nbr,
                                                padded_length(count[i]), const)
            if ki == FLUID:
                drho[i] = d_rho
                for r in range(N_BSUM):
                    bsum[r, i] = 0.0
        ax[i] = a_x
        ay[i] = a_y
        mu_max[i] = mum


@njit(cache=True, parallel=True, fastmath=FASTMATH, error_model="numpy")
def _fused_pass(state, neighbours, const, rates):
    """Where XSPH or delta-SPH is on: the fluid particles' sums in one loop over each list
    (_fluid_sums: 3.1-3.7), the body particles' moving sums (_moving_sums); zero rates for
    the wall and paddle particles, zero bsum and the drift for the fluid."""
    x = state.x
    y = state.y
    vx = state.vx
    vy = state.vy
    rho = state.rho
    mass = state.mass
    p_over_rho2 = state.p_over_rho2
    cs = state.cs
    kind = state.kind
    nbr = neighbours.nbr
    count = neighbours.count
    ax = rates.ax
    ay = rates.ay
    drho = rates.drho
    xsx = rates.xsx
    xsy = rates.xsy
    mu_max = rates.mu_max
    bsum = rates.bsum
    for i in prange(x.shape[0]):
        ki = kind[i]
        a_x = 0.0
        a_y = 0.0
        mum = 0.0
        s_x = 0.0
        s_y = 0.0
        if ki == FLUID:
            d_rho, a_x, a_y, mum, s_x, s_y, dd = _fluid_sums(i, x, y, vx, vy, rho, mass, p_over_rho2, cs, kind,
                                                             nbr, padded_length(count[i]), const)
            drho[i] = d_rho + dd
            for r in range(N_BSUM):
                bsum[r, i] = 0.0
        elif ki >= BODY:
            _, a_x, a_y, mum = _moving_sums(i, x, y, vx, vy, rho, mass, p_over_rho2, cs, nbr,
                                            padded_length(count[i]), const)
        ax[i] = a_x
        ay[i] = a_y
        mu_max[i] = mum
        xsx[i] = s_x
        xsy[i] = s_y


@njit(cache=True, parallel=True, fastmath=FASTMATH, error_model="numpy")
def _fluid_extras_renormalised_pass(state, neighbours, const, rates):
    """The fluid's XSPH drift (3.6) and Antuono et al.'s diffusion (3.8), added to the continuity
    rate of _moving_pass, after _density_gradient_pass (zero drift for the other kinds)."""
    x = state.x
    y = state.y
    vx = state.vx
    vy = state.vy
    rho = state.rho
    mass = state.mass
    kind = state.kind
    grad_rho_x = state.grad_rho_x
    grad_rho_y = state.grad_rho_y
    nbr = neighbours.nbr
    count = neighbours.count
    drho = rates.drho
    xsx = rates.xsx
    xsy = rates.xsy
    for i in prange(x.shape[0]):
        s_x = 0.0
        s_y = 0.0
        if kind[i] == FLUID:
            s_x, s_y, dd = _fluid_extras_renormalised(i, x, y, vx, vy, rho, mass, kind, grad_rho_x, grad_rho_y,
                                                      nbr, padded_length(count[i]), const)
            drho[i] += dd
        xsx[i] = s_x
        xsy[i] = s_y


@njit(cache=True, parallel=True, fastmath=FASTMATH, error_model="numpy")
def _boundary_pass(state, neighbours, const, rates):
    """Wall, paddle and body particles: continuity and the fluid sums of the density
    correction (_boundary_sums)."""
    x = state.x
    y = state.y
    vx = state.vx
    vy = state.vy
    rho = state.rho
    mass = state.mass
    p_over_rho2 = state.p_over_rho2
    kind = state.kind
    nbr = neighbours.nbr
    count = neighbours.count
    n_moving = neighbours.n_moving
    drho = rates.drho
    bsum = rates.bsum
    for i in prange(x.shape[0]):
        if kind[i] != FLUID:
            _boundary_sums(i, x, y, vx, vy, rho, mass, p_over_rho2, kind, nbr, count[i], n_moving[i], const,
                           drho, bsum)


@njit(cache=True, inline="always")
def _boundary_sums(i, x, y, vx, vy, rho, mass, p_over_rho2, kind, nbr, cnt, n_mov, const, drho, bsum):
    """A boundary particle: continuity from fluid and body neighbours, and the sums over
    fluid neighbours that the density correction uses (method.md 4, 5)."""
    d_rho = 0.0
    b_n = 0.0
    b_rho = 0.0
    b_y = 0.0
    b_vw = 0.0
    b_mw = 0.0
    b_pw = 0.0
    if n_mov > 0:
        xi = x[i]
        yi = y[i]
        for jj in range(cnt):
            j = nbr[i, jj] & INDEX_MASK
            kj = kind[j]
            if kj != FLUID and kj < BODY:
                continue
            dx = xi - x[j]
            dy = yi - y[j]
            r2 = dx * dx + dy * dy
            if r2 >= const.four_h2:
                continue
            q = np.sqrt(r2) * const.inv_h
            t = kernel_shape(q)
            mj = mass[j]
            d_rho += continuity(mj, wendland_gradient(t, const.fc), (vx[i] - vx[j]) * dx + (vy[i] - vy[j]) * dy)
            if kj == FLUID:
                rhoj = rho[j]
                wij = wendland(t, q, const.ad)
                vw = shepard_volume_weight(wij, mj, rhoj)
                b_n += 1.0
                b_rho += rhoj
                b_y += y[j]
                b_vw += vw
                b_mw += wij * mj
                b_pw += boundary_pressure(p_over_rho2[j], rhoj, const.gx, const.gy, dx, dy) * vw
    drho[i] = d_rho
    bsum[B_COUNT, i] = b_n
    bsum[B_RHO, i] = b_rho
    bsum[B_Y, i] = b_y
    bsum[B_VW, i] = b_vw
    bsum[B_MW, i] = b_mw
    bsum[B_PW, i] = b_pw
