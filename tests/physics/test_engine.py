"""Engine facts: neighbour search against brute force, thread determinism, guards."""
import numba
import numpy as np
import pytest
import xarray as xr
from scipy.spatial import cKDTree

from sphtank import scenes
from sphtank import simulation
from sphtank.solver.kernels.rates import count_pairs
from sphtank.solver.model import Model


def _scene(load_case, **over):
    base = {"numerics": {"dx": 0.04}, "output": {"snapshot_times": []}}
    return scenes.replace(load_case("still_water"), **scenes.merge(base, over))


@pytest.mark.parametrize("cps", [1, 2])
def test_cell_list_finds_every_pair_within_2h(load_case, cps):
    scene = _scene(load_case, numerics={"dx": 0.04, "cells_per_support": cps})
    m = Model(scene)
    for _ in range(30):
        m.advance(m.prepare())
    m.prepare()
    p = m.particles
    got = np.zeros(p.n, dtype=np.int64)
    count_pairs(p.x, p.y, m.cell_of, m.cell_start, m.const, got)
    tree = cKDTree(np.c_[p.x, p.y])
    # pairs at exactly 2h (lattice diagonals) have W = 0 and may fall either side
    lo = np.bincount(tree.query_pairs(2 * m.h * (1 - 1e-9), output_type="ndarray").ravel(), minlength=p.n)
    hi = np.bincount(tree.query_pairs(2 * m.h * (1 + 1e-9), output_type="ndarray").ravel(), minlength=p.n)
    assert np.all(got >= lo) and np.all(got <= hi)


@pytest.mark.parametrize("integrator", ["verlet", "predictor_corrector", "symplectic", "symplectic_pec"])
def test_one_and_two_threads_agree_to_1e_12_over_100_steps(load_case, integrator):
    if numba.config.NUMBA_NUM_THREADS < 2:
        pytest.skip("needs two numba threads")
    scene = _scene(load_case, numerics={"dx": 0.04, "integrator": integrator})
    states, before = [], numba.get_num_threads()
    try:
        for threads in (1, 2):
            numba.set_num_threads(threads)
            m = Model(scene)
            for _ in range(100):
                m.advance(m.prepare())
            order = np.argsort(m.particles.pid)
            states.append(np.stack([m.particles.x[order], m.particles.y[order], m.particles.vx[order], m.particles.vy[order], m.particles.rho[order]]))
    finally:
        numba.set_num_threads(before)  # one under pytest-xdist (conftest), all otherwise
    assert np.max(np.abs(states[0] - states[1])) <= 1e-12


def test_density_guard_stops_run_and_keeps_results(load_case, tmp_path):
    scene = _scene(load_case, numerics={"dx": 0.04, "density_bound": 0.001}, run={"duration": 1.0},
                   output={"every": 0.001, "snapshot_times": [0.0]})
    sim = simulation.from_scene(scene, tmp_path)
    with pytest.raises(simulation.InstabilityError) as exc:
        sim.run()
    msg = str(exc.value)
    assert "t = " in msg and "step" in msg and "particle" in msg and "density" in msg
    assert exc.value.quantity == "rho" and exc.value.step > 0
    run = xr.open_dataset(tmp_path / "run.nc", engine="netcdf4")
    assert run.attrs["status"].startswith("failed")
    assert run.sizes["time"] >= 1 and np.all(np.isfinite(run.fluid_mass.values))
    assert xr.open_dataset(tmp_path / "fields.nc", engine="netcdf4").sizes["snapshot"] == 1


def test_nan_guard_names_particle_and_quantity(load_case, tmp_path):
    scene = _scene(load_case, run={"duration": 0.05})
    sim = simulation.from_scene(scene, tmp_path)
    m = sim.model
    m.prepare()
    k = int(np.flatnonzero(m.particles.kind == 0)[10])
    m.particles.vx[k] = np.nan
    with pytest.raises(simulation.InstabilityError) as exc:
        sim.run()
    assert exc.value.quantity in ("x", "vx", "rho", "y", "vy")
    assert "not finite" in str(exc.value) and "particle" in str(exc.value)


def test_outputs_land_exactly_on_their_times(load_case, tmp_path):
    scene = _scene(load_case, run={"duration": 0.1}, output={"every": 0.0125, "snapshot_times": []})
    sim = simulation.from_scene(scene, tmp_path)
    sim.run()
    run = xr.open_dataset(tmp_path / "run.nc", engine="netcdf4")
    np.testing.assert_allclose(run.time.values, np.arange(9) * 0.0125, atol=1e-12)
    # the dt recorded is the stable step (7.8-7.10), not the one shortened to land on the
    # output time: at rest the acoustic limit C_CFL h / c, within 5 % of C_CFL h / c0
    n = scene.numerics
    c0 = n.sound_speed_coefficient * np.sqrt(scene.fluid.gravity * scene.water.depth)
    np.testing.assert_allclose(run.dt.values[1:], n.cfl * n.h / c0, rtol=0.05)


@pytest.mark.parametrize("extras", [(0.0, 0.0, "fourtakas"), (0.5, 0.1, "fourtakas"),
                                    (0.0, 0.1, "molteni_colagrossi"), (0.5, 0.1, "antuono")])
def test_fast_pair_kernel_equals_reference_loop(load_case, extras):
    """The neighbour-list kernel computes the same rates as the plain gather loop
    (to round-off), in a dam break where fluid, walls, a body and free surface all meet;
    with Antuono's diffusion also the same renormalised density gradients (3.9), which the
    reference computes by its own loop and a 2x2 solve."""
    from sphtank.solver.kernels.rates import CellList, PairRates
    from sphtank.solver.kernels.reference import density_gradient_reference, pair_rates_reference

    xsph, ddt, form = extras
    scene = scenes.replace(load_case("dam_break"), numerics={"dx": 0.04, "xsph_epsilon": xsph,
                                                             "density_diffusion": ddt,
                                                             "density_diffusion_form": form},
                           output={"snapshot_times": []},
                           bodies=[{"name": "box", "center": [1.6, 0.3], "width": 0.4, "height": 0.2}])
    m = Model(scene)
    for _ in range(300):
        m.advance(m.prepare())
    m.prepare()
    p = m.particles
    ref = [np.zeros(p.n) for _ in range(6)]
    bsum = np.zeros_like(m.bsum)
    cells = CellList(m.cell_of, m.cell_start, m.cell_fluid)
    state = m.pair_state()._replace(grad_rho_x=np.zeros(p.n), grad_rho_y=np.zeros(p.n))
    if form == "antuono":
        density_gradient_reference(state, cells, m.const)
    pair_rates_reference(state, cells, m.const, PairRates(*ref, bsum))
    m.evaluate()
    if form == "antuono":
        fluid = p.kind == 0
        scale = np.max(np.abs(state.grad_rho_y))
        assert scale > 0 and np.count_nonzero(state.grad_rho_y[fluid]) > 0.9 * fluid.sum()
        for got, want in ((m.grad_rho_x, state.grad_rho_x), (m.grad_rho_y, state.grad_rho_y)):
            assert np.max(np.abs(got - want)) <= 1e-9 * scale
    for got, want in zip([m.ax, m.ay, m.drho, m.xsx, m.xsy], ref[:5]):
        assert np.max(np.abs(got - want)) <= 1e-11 * (np.max(np.abs(want)) + 1e-30)
    np.testing.assert_allclose(m.bsum, bsum, rtol=1e-11, atol=1e-9)
    # |mu|max: the fast kernel's 8-norm bound lies between the max and 1.6 times it
    assert np.all(m.mu_max >= ref[5] * (1 - 1e-12)) and np.all(m.mu_max <= 1.6 * ref[5] + 1e-12)


def test_renormalised_density_gradient_is_exact_for_a_linear_field_to_the_free_surface(load_case):
    """(3.9) renormalised: L_i^-1 sum_j (rho_j - rho_i) grad W V_j returns a uniform
    gradient exactly wherever det L_i passes its threshold, interior, wall-side and at the
    free surface alike (the renormalisation undoes the truncated support), and Antuono's
    diffusion (3.8) of that field vanishes between particles that both have it."""
    scene = scenes.replace(load_case("dam_break"), numerics={"dx": 0.04, "density_diffusion": 0.1,
                                                             "density_diffusion_form": "antuono"},
                           output={"snapshot_times": []})
    m = Model(scene)
    m.prepare()
    p = m.particles
    fluid = p.kind == 0
    a = np.array([4.0, -9.0])  # kg/m4
    p.rho[fluid] = 1000.0 + a[0] * p.x[fluid] + a[1] * p.y[fluid]
    m.evaluate()
    have = fluid & ((m.grad_rho_x != 0.0) | (m.grad_rho_y != 0.0))
    assert have.sum() >= fluid.sum() - 4  # only the block's corners fall below the threshold
    np.testing.assert_allclose(m.grad_rho_x[have], a[0], rtol=1e-9)
    np.testing.assert_allclose(m.grad_rho_y[have], a[1], rtol=1e-9)
    drho_with = m.drho.copy()
    off = Model(scenes.replace(scene, numerics={"density_diffusion": 0.0}), particles=p)
    off.sort()
    off.evaluate()
    np.testing.assert_allclose(drho_with[fluid], off.drho[fluid], atol=1e-9 * np.abs(off.drho[fluid]).max() + 1e-9)


@pytest.mark.parametrize("start_width", [None, 8])
def test_neighbour_lists_hold_exactly_the_pairs_within_the_reach(load_case, start_width):
    """The Verlet lists (branch-free build) against a k-d tree in a developed dam break
    with a body: same neighbours, counts of moving neighbours, boundary flags and padding;
    a row too narrow for the longest list (start_width 8) is widened, not truncated."""
    from sphtank.solver.kinds import BODY, FLUID
    from sphtank.solver.kernels.rates import LIST_PAD

    scene = scenes.replace(load_case("dam_break"), numerics={"dx": 0.04}, output={"snapshot_times": []},
                           bodies=[{"name": "box", "center": [1.6, 0.3], "width": 0.4, "height": 0.2}])
    m = Model(scene)
    for _ in range(300):
        m.advance(m.prepare())
    if start_width is not None:
        m.nbr = np.zeros((m.particles.n, start_width), dtype=np.int32)
    m.sort()
    p = m.particles
    assert m.nbr.shape[1] > m.nbr_count.max()
    tree = cKDTree(np.c_[p.x, p.y])
    reach = m.list_reach
    for i in range(p.n):
        cnt = m.nbr_count[i]
        got = m.nbr[i, :cnt]
        sure = set(tree.query_ball_point([p.x[i], p.y[i]], reach * (1 - 1e-9))) - {i}
        maybe = set(tree.query_ball_point([p.x[i], p.y[i]], reach * (1 + 1e-9))) - {i}
        assert len(set(got)) == cnt and sure <= set(got) <= maybe
        kinds = p.kind[got]
        assert m.nbr_moving[i] == np.count_nonzero((kinds == FLUID) | (kinds >= BODY))
        assert m.near_boundary[i] == (p.kind[i] == FLUID and np.any(kinds != FLUID))
        padded = min(-(-cnt // LIST_PAD) * LIST_PAD, m.nbr.shape[1])
        assert np.all(m.nbr[i, cnt:padded] == i)


def test_lists_keep_every_pair_within_2h_between_re_sorts_of_a_fast_surge(load_case):
    """The re-sort policy (method.md 7.12-7.13) in a dam break, the fastest flow the project
    runs: at every step the lists of the last sort hold every pair now within 2h (a k-d tree
    over the current positions), while the skin grows past its lower bound with the surge and
    a re-sort comes every several steps."""
    from sphtank.solver.model import SKIN_MAX, SKIN_MIN

    scene = scenes.replace(load_case("dam_break"), numerics={"dx": 0.04}, output={"snapshot_times": []})
    m = Model(scene)
    while m.time < 0.3:  # the surge under way (front near 2 sqrt(g H) t)
        m.advance(m.prepare())
    sorts, steps = m.sorts, m.steps
    skins = []
    for _ in range(60):
        m.prepare()
        skins.append(m.skin / m.h)
        p = m.particles
        pairs = cKDTree(np.c_[p.x, p.y]).query_pairs(2 * m.h * (1 - 1e-9), output_type="ndarray")
        listed = np.zeros(len(pairs), dtype=bool)
        for k, (i, j) in enumerate(pairs):
            listed[k] = j in m.nbr[i, :m.nbr_count[i]]
        assert listed.all(), f"{np.count_nonzero(~listed)} pairs within 2h missing at step {m.steps}"
        m.advance(m.stable_dt)
    assert SKIN_MIN < max(skins) <= SKIN_MAX
    assert (m.steps - steps) / (m.sorts - sorts) > 3


def test_the_list_skin_minimises_the_cost_model():
    """list_skin (7.13) against the cost model it solves, k (1 + s/2h)^2 + REBUILD_COST 2u/s
    per step: no skin 10 % either side costs less; and its bounds."""
    from sphtank.solver.model import REBUILD_COST, SKIN_MAX, SKIN_MIN, list_skin

    h = 0.013
    for u, k in ((3e-4, 1), (5e-4, 2), (1e-3, 2)):
        s = list_skin(u, h, k)
        assert SKIN_MIN * h < s < SKIN_MAX * h

        def cost(s):
            return k * (1 + s / (2 * h)) ** 2 + REBUILD_COST * 2 * u / s

        assert cost(s) <= min(cost(0.9 * s), cost(1.1 * s))
    assert list_skin(0.0, h, 2) == SKIN_MIN * h
    assert list_skin(1.0, h, 1) == SKIN_MAX * h


def test_a_run_records_the_commit_it_started_from(load_case, tmp_path, monkeypatch):
    """An edit of the checkout while a case runs does not change what ran: run.nc names
    the commit (and cleanliness) of the start, not of the last write."""
    from sphtank import provenance

    calls = []

    def commit():
        calls.append(1)
        return ("start0000a", False) if len(calls) == 1 else ("edited000b", True)

    monkeypatch.setattr(provenance, "git_commit", commit)
    scene = _scene(load_case, run={"duration": 0.02}, output={"every": 0.005, "snapshot_times": [0.01]})
    simulation.from_scene(scene, tmp_path).run()
    for name in ("run.nc", "fields.nc"):
        with xr.open_dataset(tmp_path / name, engine="netcdf4") as ds:
            assert (ds.attrs["git_commit"], ds.attrs["git_dirty"]) == ("start0000a", 0)
    assert len(calls) == 1


def _pec_dam_break(load_case):
    """The dam break at dx = 0.04 m on the default set's kernel and diffusion with the
    one-evaluation symplectic step (method.md 7.6a), sorted, its t = 0 rates evaluated."""
    wide = {"h_over_dx": 2.5, "density_diffusion": 0.1, "density_diffusion_form": "fourtakas"}
    scene = scenes.replace(load_case("dam_break"), **{"numerics": {"dx": 0.04, "integrator": "symplectic_pec", **wide},
                                                      "output": {"snapshot_times": []}})
    m = Model(scene)
    m.sort()
    m.initial_rates()
    return m


def test_the_pec_step_evaluates_once_and_carries_its_rates_through_re_sorts(load_case):
    """The one-evaluation symplectic step (method.md 7.6a) starts each step from the rates of
    the previous half step: one evaluation a step, and after a re-sort those rates must still
    belong to their particles. The dam break at dx = 0.04 m re-sorts 16 times in 400 steps;
    at each, the carried rates against rates evaluated afresh at the same state differ by
    at most 3.3 % of the largest |D| (continuity) and 19 % of the largest |a| (half a step of
    a violent flow apart); with the rates left in their old order after a re-sort, 279 % and
    100 % (measured)."""
    m = _pec_dam_break(load_case)
    worst, fluid = [], None
    for k in range(400):
        sorts = m.sorts
        dt = m.prepare()
        if m.sorts > sorts and k > 5:
            fluid = m.particles.kind == 0
            carried = np.stack([m.ax, m.drho]).copy()
            m.evaluate()
            m.add_gravity()
            fresh = np.stack([m.ax, m.drho])
            worst.append(np.abs(carried - fresh)[:, fluid].max(axis=1) / np.abs(fresh[:, fluid]).max(axis=1))
            m.ax[:], m.drho[:] = carried
            m.evaluations -= 1
        m.advance(dt)
    assert m.evaluations == m.steps + 1  # the t = 0 rates, then one a step
    assert len(worst) >= 5
    ax_gap, drho_gap = np.max(worst, axis=0)
    assert drho_gap < 0.1 and ax_gap < 0.5


def test_the_pec_half_step_closes_the_boundary_density_with_sums_of_its_own_state(load_case):
    """The one-evaluation step's half step (method.md 7.6a) must close the boundary density
    (method.md 5.7) with the fluid sums of the predicted state, not those of the evaluation a
    step before: with a step-old closure still water's acoustic column mode grew at
    dx = 0.01 (kinetic energy 0.009 -> 1.3 J/m over 5-17 s, 0.081 sqrt(g d) of flow after
    20 s; with the sums refreshed, or two evaluations a step, it decays). In a dam break the
    sums the closure reads equal a fresh boundary pass at that state."""
    from sphtank.solver.kernels.rates import PairRates, boundary_sums

    m = _pec_dam_break(load_case)
    for _ in range(60):  # into the collapse
        m.advance(m.prepare())
    gaps = []
    close = m.close_density

    def checked_close():
        if not gaps:  # the half step's closure: compare with the sums of this very state
            read = m.bsum.copy()
            m.eos()
            fresh = np.zeros_like(m.bsum)
            boundary_sums(m.pair_state(), m.neighbours(), m.const,
                          PairRates(np.zeros_like(m.ax), np.zeros_like(m.ay), np.zeros_like(m.drho),
                                    np.zeros_like(m.xsx), np.zeros_like(m.xsy), np.zeros_like(m.mu_max), fresh))
            gaps.append(np.max(np.abs(read - fresh)) / np.max(np.abs(fresh)))
        close()

    m.close_density = checked_close
    m.advance(m.prepare())
    assert gaps and gaps[0] < 1e-12
