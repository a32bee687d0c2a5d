"""Fixed rectangular bodies in still water: the load from the body's particles (6.1-6.2)."""
import numpy as np
import pytest
import xarray as xr

from sphtank import simulation
from sphtank.scenes.lattice import represented_bounds

RHO0, G, DEPTH = 1000.0, 9.81, 0.6


@pytest.fixture(scope="module")
def boxes(tmp_path_factory):
    from sphtank import scenes
    from conftest import CASES

    scene = scenes.load(CASES / "still_water.yaml", {
        "numerics": {"dx": 0.02}, "run": {"duration": 2.0}, "output": {"snapshot_times": []},
        "gauges": [{"name": "G1", "x": 1.0}, {"name": "G3", "x": 6.0}],  # G2 (3.5 m) would read through the box
        "bodies": [{"name": "piercing", "center": [3.5, 0.6], "width": 0.63, "height": 0.15},
                   {"name": "submerged", "center": [5.5, 0.4], "width": 0.4, "height": 0.15}]})
    out = tmp_path_factory.mktemp("boxes")
    simulation.from_scene(scene, out).run()
    return scene, xr.open_dataset(out / "run.nc", engine="netcdf4")


@pytest.mark.parametrize("k", [0, 1])
def test_vertical_force_is_archimedes_within_2pct(boxes, k):
    # measured at dx = 0.02: +0.8 % (surface piercing), +0.4 % (submerged), last second
    scene, run = boxes
    x0, x1, y0, y1 = represented_bounds(scene, k)
    buoyancy = RHO0 * G * (x1 - x0) * (min(DEPTH, y1) - y0)
    last = run.time >= run.time[-1] - 1.0
    fy = float(run.body_force_y.isel(body=k).where(last, drop=True).mean())
    assert abs(fy / buoyancy - 1.0) < 0.02


@pytest.mark.parametrize("k", [0, 1])
def test_first_sample_holds_the_start_states_loads_and_dt(boxes, k):
    # t = 0 records the rates of the hydrostatic start (Model.initial_rates), not zeros:
    # the vertical force is Archimedes' as at rest later (within 2 %), and dt is the first
    # step's stable dt, which still water keeps to within 5 % over the first 0.01 s
    scene, run = boxes
    x0, x1, y0, y1 = represented_bounds(scene, k)
    buoyancy = RHO0 * G * (x1 - x0) * (min(DEPTH, y1) - y0)
    assert abs(float(run.body_force_y.isel(body=k, time=0)) / buoyancy - 1.0) < 0.02
    assert float(run.dt[0]) == pytest.approx(float(run.dt[1]), rel=0.05)


@pytest.mark.parametrize("k", [0, 1])
def test_still_water_exerts_no_net_horizontal_force_or_moment(boxes, k):
    scene, run = boxes
    last = run.time >= run.time[-1] - 1.0
    fy = float(run.body_force_y.isel(body=k).where(last, drop=True).mean())
    fx = float(run.body_force_x.isel(body=k).where(last, drop=True).mean())
    m = float(run.body_moment.isel(body=k).where(last, drop=True).mean())
    assert abs(fx) < 0.005 * fy
    assert abs(m) < 0.005 * fy * scene.bodies[k].width


def test_no_fluid_inside_a_body(boxes):
    scene, _ = boxes
    from sphtank.solver.fill import build

    p = build(scene)
    for k in range(len(scene.bodies)):
        x0, x1, y0, y1 = represented_bounds(scene, k)
        inside = (p.kind == 0) & (p.x > x0) & (p.x < x1) & (p.y > y0) & (p.y < y1)
        assert not inside.any()
        assert np.count_nonzero(p.kind == 3 + k) > 0


def test_body_inputs_are_checked(load_case):
    from sphtank import scenes

    with pytest.raises(scenes.SceneError, match=r"bodies\[0\] \(b\).*under or on the bed"):
        load_case("still_water", bodies=[{"name": "b", "center": [3.0, 0.05], "width": 0.4, "height": 0.15}])
    # the value as the user wrote it, not a float's round-off tail (0.040000000000000036)
    with pytest.raises(scenes.SceneError, match=r"width = 0\.04: narrower than three particle spacings "
                                                r"\(must be >= 0\.06 at numerics\.dx = 0\.02\)"):
        load_case("still_water", bodies=[{"name": "b", "center": [3.0, 0.4], "width": 0.04, "height": 0.15}])
    # exactly three spacings is allowed (the outline's coordinates carry round-off)
    assert load_case("still_water", bodies=[{"name": "b", "center": [2.23, 0.4], "width": 0.06,
                                             "height": 0.15}]).bodies[0].width == pytest.approx(0.06)
    with pytest.raises(scenes.SceneError, match=r"bodies\[1\] \(c\): overlaps bodies\[0\] \(b\)"):
        load_case("still_water", bodies=[{"name": "b", "center": [3.0, 0.4], "width": 0.4, "height": 0.15},
                                         {"name": "c", "center": [3.2, 0.45], "width": 0.4, "height": 0.15}])
    with pytest.raises(scenes.SceneError, match="inside the damping zone"):
        load_case("wave_tank", bodies=[{"name": "b", "center": [4.8, 0.6], "width": 0.4, "height": 0.15}])
