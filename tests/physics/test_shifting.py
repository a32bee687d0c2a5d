"""Particle shifting (docs/method.md 3.10-3.12) on a still column in a 1 m tank at dx = 0.04 m:
it spreads a disordered fluid towards the lattice, never moves the flat free surface along
its normal, stays within its bound, and carries each particle's density along the
hydrostatic gradient it moves through."""
import math

import numpy as np
import pytest

from sphtank import scenes
from sphtank.solver.kernels import terms
from sphtank.solver.integrators import current_state, stored_state
from sphtank.solver.kernels.shifting import apply_shifts, shift_displacements
from sphtank.solver.model import Model

DX = 0.04


def _model(load_case, **shifting):
    scene = scenes.replace(load_case("still_water"), tank={"length": 1.0}, numerics={
        "dx": DX, "shifting": {"enabled": True, **shifting}}, output={"snapshot_times": []},
        probes=[], gauges=[])
    m = Model(scene)
    m.prepare()
    return m


def _shifts(m, scale):
    sc = m.shifting_const._replace(scale=scale)
    shift_displacements(m.pair_state(), m.neighbours(), m.const, sc, m.shift_work)
    w = m.shift_work
    return w.shift_x.copy(), w.shift_y.copy(), w.shift_rho.copy()


def _spacing_spread(m):
    """Relative spread of the kernel sums sum_j W_ij V_j of the interior fluid (1 on a
    regular lattice, up to its own small deficit): how uneven the particles are."""
    from scipy.spatial import cKDTree

    p = m.particles
    fluid = np.flatnonzero(p.kind == 0)
    h = m.h
    pts = np.column_stack([p.x, p.y])
    tree = cKDTree(pts)
    interior = fluid[(p.y[fluid] < 0.6 - 3 * h) & (p.x[fluid] > 3 * h) & (p.x[fluid] < 1.0 - 3 * h)
                     & (p.y[fluid] > 3 * h)]
    sums = []
    for i in interior:
        js = np.array(tree.query_ball_point(pts[i], 2 * h))
        q = np.hypot(p.x[js] - p.x[i], p.y[js] - p.y[i]) / h
        sums.append(np.sum(terms.wendland(1 - q / 2, q, m.const.ad) * p.mass[js] / p.rho[js]))
    return float(np.std(sums))


def test_shifting_weight_by_hand():
    w, w_dx = 40.0, 100.0
    assert terms.shifting_weight(w, 1.0 / w_dx, 0.2, 4) == pytest.approx(1.0 + 0.2 * 0.4**4, rel=1e-14)
    assert terms.shifting_weight(w, 1.0 / w_dx, 0.0, 4) == 1.0


def test_shifting_spreads_a_disordered_fluid(load_case):
    """Fluid positions jittered by up to 0.25 dx: 20 shifts (no flow) make the kernel sums of
    the interior at least twice as even."""
    m = _model(load_case)
    p = m.particles
    fluid = p.kind == 0
    rng = np.random.default_rng(3)
    p.x[fluid] += rng.uniform(-0.25, 0.25, fluid.sum()) * DX
    p.y[fluid] += rng.uniform(-0.25, 0.25, fluid.sum()) * DX
    m.sort()
    before = _spacing_spread(m)
    for _ in range(40):
        _shifts(m, 0.02 * m.h * m.h)
        apply_shifts(p.kind, current_state(p), stored_state(p), m.shift_work)
        m.sort()
    after = _spacing_spread(m)
    assert after < 0.5 * before, (before, after)


def test_shift_along_a_flat_free_surface_and_every_shift_bounded(load_case):
    """The fluid below the top row jittered, the top row only along the surface: the top
    row's shifts run along the surface (without the projection of 3.11 its concentration
    deficit would push it up, out of the water), and the bound (3.12) holds for a scale
    large enough to need it."""
    m = _model(load_case, max_shift=0.05)
    p = m.particles
    fluid = p.kind == 0
    top = fluid & (p.y > 0.6 - DX)
    rng = np.random.default_rng(11)
    below = fluid & ~top
    p.x[fluid] += rng.uniform(-0.2, 0.2, fluid.sum()) * DX
    p.y[below] += rng.uniform(-0.2, 0.2, below.sum()) * DX
    m.sort()
    top = (p.kind == 0) & (p.y > 0.6 - DX)
    sx, sy, _ = _shifts(m, 50.0 * m.h * m.h)
    d = np.hypot(sx, sy)
    # the fluid within 2h of a side wall (not shifted) excepted
    top &= (p.x > 3 * m.h) & (p.x < 1.0 - 3 * m.h)
    assert top.sum() > 10 and np.count_nonzero(d[top]) > 10
    assert np.all(np.abs(sy[top]) <= 0.3 * d[top])
    assert d.max() <= 0.05 * DX * (1 + 1e-12)
    assert d.max() > 0.049 * DX  # the bound is what holds them
    free = _model(load_case, max_shift=0.05, surface_threshold=1e-6)  # no projection: up and out
    fp = free.particles
    fp.f[:], fp.i[:] = p.f, p.i  # every row: m's re-sort has reordered its particles
    free.sort()
    fsx, fsy, _ = _shifts(free, 50.0 * free.h * free.h)
    ftop = (fp.kind == 0) & (fp.y > 0.6 - DX) & (fp.x > 3 * m.h) & (fp.x < 1.0 - 3 * m.h)
    assert np.median(fsy[ftop]) > 0.5 * np.median(np.hypot(fsx, fsy)[ftop])


def test_a_shift_carries_the_hydrostatic_density_it_moves_through(load_case):
    """An interior particle shifted by dy changes its density by d rho/dy dy, the column's own
    gradient of (2.6) at its height (renormalised, 3.9), to 1 %."""
    from sphtank.theory.eos import hydrostatic_density

    m = _model(load_case)
    p = m.particles
    fluid = p.kind == 0
    rng = np.random.default_rng(5)
    p.y[fluid] += rng.uniform(-0.1, 0.1, fluid.sum()) * DX
    p.rho[fluid] = hydrostatic_density(0.6 - p.y[fluid], 1000.0, m.const.b, m.const.gamma, 9.81)
    m.sort()
    sx, sy, srho = _shifts(m, 0.05 * m.h * m.h)
    interior = (p.kind == 0) & (p.y < 0.6 - 3 * m.h) & (p.y > 3 * m.h) & (p.x > 3 * m.h) & (p.x < 1.0 - 3 * m.h)
    moved = interior & (np.abs(sy) > 1e-3 * DX)
    assert moved.sum() > 20
    b, gamma = m.const.b, m.const.gamma
    gradient = -1000.0**2 * 9.81 / (b * gamma) * (1 + 1000.0 * 9.81 * (0.6 - p.y[moved]) / b) ** (1 / gamma - 1)
    np.testing.assert_allclose((srho / sy)[moved], gradient, rtol=0.01)
    assert math.isfinite(srho.sum())


def test_a_wall_is_not_a_free_surface_and_the_fluid_beside_it_is_not_shifted(load_case):
    """The wall's layers fill the support of the fluid beside them (wall_layers): on the
    lattice the first fluid row beside the side wall and the bed is full (lambda > 0.9, not
    a surface).  The fluid jittered: a particle with a wall particle in its support is not
    shifted, the interior is.  (Summed over fluid only, a wall read as a free surface and at
    contact lines and in the paddle's corner the shift led into the wall; counted like fluid
    and shifted, the fluid beside a wall was pushed off it each step and carried the density
    of where it landed, and the empty wave tank's water rose by 0.17 m in 17 s.)"""
    m = _model(load_case)
    p = m.particles
    fluid = np.flatnonzero(p.kind == 0)
    _shifts(m, 0.0)
    beside_wall = fluid[(p.x[fluid] < DX) & (p.y[fluid] > 3 * m.h) & (p.y[fluid] < 0.6 - 3 * m.h)]
    on_bed = fluid[(p.y[fluid] < DX) & (p.x[fluid] > 3 * m.h) & (p.x[fluid] < 1.0 - 3 * m.h)]
    assert beside_wall.size >= 4 and on_bed.size >= 4
    assert m.shift_work.fullness[beside_wall].min() > 0.9 and m.shift_work.fullness[on_bed].min() > 0.9
    rng = np.random.default_rng(7)
    f = p.kind == 0
    p.x[f] += rng.uniform(-0.2, 0.2, f.sum()) * DX
    p.y[f] += rng.uniform(-0.2, 0.2, f.sum()) * DX
    m.sort()
    sx, sy, _ = _shifts(m, 0.05 * m.h * m.h)
    d = np.hypot(sx, sy)
    f = p.kind == 0
    gap = np.minimum.reduce([p.x - 0.0, 1.0 - p.x, p.y - 0.0])  # distance to the side walls and the bed
    near = f & (gap < 2 * m.h - 0.5 * DX - 0.2 * DX)  # the wall's first layer (dx/2 out) within 2h
    far = f & (gap > 2 * m.h + 0.5 * DX) & (p.y < 0.6 - 3 * m.h)
    assert near.sum() > 20 and far.sum() > 20
    assert np.all(d[near] == 0.0)
    assert np.count_nonzero(d[far]) == far.sum()


def test_a_shift_carries_the_velocity_of_where_it_lands(load_case):
    """A linear shear vx = a y, vy = b x over the jittered interior: a particle shifted by
    (sx, sy) gains (a sy, b sx), the renormalised gradient (3.9) exact for a linear field to
    round-off; with correct_velocity off it gains nothing (and the shift diffuses the flow:
    the empty tank's wave lost 6.6 %/m at dx = 0.02 against 4.4 %/m unshifted)."""
    a, b = 0.3, -0.2  # 1/s
    for correct in (True, False):
        m = _model(load_case, correct_velocity=correct)
        p = m.particles
        fluid = p.kind == 0
        rng = np.random.default_rng(9)
        p.x[fluid] += rng.uniform(-0.15, 0.15, fluid.sum()) * DX
        p.y[fluid] += rng.uniform(-0.15, 0.15, fluid.sum()) * DX
        m.sort()
        p.vx[:] = a * p.y
        p.vy[:] = b * p.x
        _shifts(m, 0.05 * m.h * m.h)
        w = m.shift_work
        interior = (p.kind == 0) & (p.y < 0.6 - 3 * m.h) & (p.y > 3 * m.h) & (p.x > 3 * m.h) & (p.x < 1.0 - 3 * m.h)
        moved = interior & (np.hypot(w.shift_x, w.shift_y) > 1e-3 * DX)
        assert moved.sum() > 20
        if correct:
            np.testing.assert_allclose(w.shift_vx[moved], a * w.shift_y[moved], rtol=1e-6, atol=1e-12)
            np.testing.assert_allclose(w.shift_vy[moved], b * w.shift_x[moved], rtol=1e-6, atol=1e-12)
        else:
            assert np.all(w.shift_vx == 0.0) and np.all(w.shift_vy == 0.0)
