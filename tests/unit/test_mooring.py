"""Mooring lines (tension-only springs), their pretensions, and body geometry."""
import math

import numpy as np
import pytest

from sphtank.scenes import geometry, moorings as mooring
from sphtank.solver import moorings as lines

RHO0, G = 1000.0, 9.81


def test_slack_line_carries_no_tension():
    # shorter than its rest length l_initial - T0/k: slack, whatever its damping or rate
    l_i, t0, k = 0.4, 100.0, 1e6
    rest = l_i - t0 / k
    t = lines.tension([rest - 1e-3, rest - 1e-6, 0.1], [5.0, -5.0, 0.0], l_i, t0, k, damping=50.0)
    assert np.all(t == 0.0)


def test_taut_line_is_hookean():
    l_i, t0, k = 0.4, 100.0, 1e6
    dl = np.array([-5e-5, 0.0, 1e-4, 1e-3])
    t = lines.tension(l_i + dl, 0.0, l_i, t0, k)
    assert np.allclose(t, t0 + k * dl, rtol=1e-12)
    # slope = stiffness
    assert np.allclose(np.diff(t) / np.diff(dl), k, rtol=1e-9)
    # damping adds c dl/dt while taut
    assert lines.tension(l_i, 0.2, l_i, t0, k, damping=30.0) == pytest.approx(t0 + 6.0, rel=1e-12)


def test_anchor_on_bed_at_sixty_degrees():
    xa, ya = mooring.anchor_on_bed((2.75, 0.348), 120.0)
    assert ya == 0.0
    assert math.degrees(math.atan2(0.348, 2.75 - xa)) == pytest.approx(60.0, abs=1e-9)
    xb, _ = mooring.anchor_on_bed((3.15, 0.348), 60.0)
    assert xb - 3.15 == pytest.approx(2.75 - xa, rel=1e-12)


def test_pretensions_balance_net_buoyancy_of_sixty_degree_lines():
    # case 2 body: 0.40 m x 0.15 m, 42 kg/m, centroid (2.95, 0.423), d = 0.6: fully submerged
    v = geometry.rectangle((2.95, 0.423), 0.40, 0.15)
    area, (xb, yb) = geometry.submerged(v, 0.6)
    buoyancy, weight = RHO0 * G * area, 42.0 * G
    fair = [(2.75, 0.348), (3.15, 0.348)]
    anch = [mooring.anchor_on_bed(fair[0], 120.0), mooring.anchor_on_bed(fair[1], 60.0)]
    t0, residual = mooring.solve_pretensions(fair, anch, [None, None], (2.95, 0.423),
                                             buoyancy - weight, buoyancy * (xb - 2.95))
    # the lines' pull balances the net buoyancy: forces and moment to 1e-9 relative
    e = np.array(anch) - np.array(fair)
    e /= np.linalg.norm(e, axis=1)[:, None]
    f = (t0[:, None] * e).sum(axis=0)
    assert abs(f[0]) < 1e-9 * buoyancy
    assert abs(f[1] + (buoyancy - weight)) < 1e-9 * buoyancy
    assert np.max(np.abs(residual)) < 1e-9 * buoyancy
    # and each is (B - W) / (2 sin 60)
    assert t0 == pytest.approx([(buoyancy - weight) / (2 * math.sin(math.radians(60)))] * 2, rel=1e-9)


def test_pretensions_that_cannot_balance_are_refused():
    # two horizontal lines cannot hold a net buoyancy
    with pytest.raises(mooring.PretensionError, match="cannot hold the body"):
        mooring.solve_pretensions([(1.0, 0.4), (1.4, 0.4)], [(0.5, 0.4), (1.9, 0.4)], [None, None],
                                  (1.2, 0.4), 100.0, 0.0)
    # a line would have to push (negative tension): buoyancy below weight with lines to the bed
    with pytest.raises(mooring.PretensionError):
        mooring.solve_pretensions([(1.0, 0.3), (1.4, 0.3)], [(0.8, 0.0), (1.6, 0.0)], [None, None],
                                  (1.2, 0.4), -50.0, 0.0)


def test_polygon_properties():
    v = geometry.rectangle((1.0, 0.5), 0.4, 0.15)
    area, c = geometry.area_centroid(v)
    assert area == pytest.approx(0.06, rel=1e-12) and c == pytest.approx((1.0, 0.5), abs=1e-12)
    # homogeneous box: I = M (B^2 + D^2) / 12 (6.6); Table 3: 42 kg -> 0.64 kg m2
    assert 700 * geometry.polar_moment(v, c) == pytest.approx(42 * (0.16 + 0.0225) / 12, rel=1e-12)
    assert 700 * geometry.polar_moment(v, c) == pytest.approx(0.64, abs=0.005)
    # half under water
    a_sub, (xs, ys) = geometry.submerged(v, 0.5)
    assert a_sub == pytest.approx(0.03, rel=1e-12) and ys == pytest.approx(0.5 - 0.0375, abs=1e-12)
    tri = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    assert geometry.contains(tri, [0.2, 0.8], [0.2, 0.8]).tolist() == [True, False]
    assert geometry.distance(tri, [0.2], [-0.1])[0] == pytest.approx(0.1, abs=1e-12)
    assert not geometry.is_simple(np.array([[0, 0], [1, 1], [1, 0], [0, 1]], dtype=float))


def test_a_written_scene_reloads_to_the_same_scene(load_case):
    # derived values (mass from density, the move onto the lattice, anchors from angles,
    # pretensions) stay out of the document: a case.yaml written by the workflow reloads
    # without applying them twice
    import yaml

    from sphtank import scenes

    for name in ("peng2013",):
        s = load_case(name)
        again = scenes.from_dict(yaml.safe_load(s.to_yaml()))
        assert again.bodies == s.bodies and again.moorings == s.moorings and again.hash() == s.hash()
    s = load_case("still_water", bodies=[{"name": "b", "center": [3.0, 0.57], "width": 0.4, "height": 0.15,
                                          "motion": "free", "density": 700.0}])
    again = scenes.from_dict(yaml.safe_load(s.to_yaml()))
    assert again.bodies == s.bodies
    assert s.bodies[0].mass == pytest.approx(42.0) and s.bodies[0].inertia == pytest.approx(0.63875)


def test_line_kernel_is_the_array_law_on_moving_bodies():
    """kernels.body.line_loads (the time loop's) against mooring.line_state and
    mooring.tension (the same law over arrays) for two rolled, moving bodies with taut,
    damped and slack lines: tensions and (Fx, Fy, M about G) to round-off."""
    from sphtank.solver.kernels.body import line_loads

    rng = np.random.default_rng(7)
    q = np.array([[2.0, 0.45, 0.12], [4.0, 0.50, -0.3]])
    v = rng.normal(scale=0.2, size=(2, 3))
    body = np.array([0, 0, 1, 1, 1])
    local = rng.uniform(-0.3, 0.3, size=(5, 2))
    anchor = np.c_[q[body, 0] + rng.uniform(-1.0, 1.0, 5), np.zeros(5)]
    th = q[body, 2]
    r = np.c_[np.cos(th) * local[:, 0] - np.sin(th) * local[:, 1], np.sin(th) * local[:, 0] + np.cos(th) * local[:, 1]]
    pos = q[body, :2] + r
    # stretched by 0.5-3 mm, the last one 0.1 m slack
    l0 = np.hypot(*(anchor - pos).T) - np.array([0.002, 0.001, 0.003, 0.0005, -0.1])
    t0, k, c = np.full(5, 40.0), np.full(5, 1e4), np.array([0.0, 50.0, 0.0, 20.0, 10.0])
    tension, out = np.zeros(5), np.zeros((2, 3))
    line_loads(q, v, body, local, anchor, l0, t0, k, c, tension, out)
    # the reference, from the fairleads' rigid motion
    vel = np.c_[v[body, 0] - v[body, 2] * r[:, 1], v[body, 1] + v[body, 2] * r[:, 0]]
    length, rate, e = lines.line_state(pos, anchor, vel)
    t = lines.tension(length, rate, l0, t0, k, c)
    assert t[-1] == 0.0 and np.all(t[:-1] > 0.0)
    assert np.allclose(tension, t, rtol=1e-13, atol=0.0)
    ref = np.zeros((2, 3))
    for n in range(5):
        f = t[n] * e[n]
        ref[body[n]] += (f[0], f[1], r[n, 0] * f[1] - r[n, 1] * f[0])
    assert np.allclose(out, ref, rtol=1e-12, atol=1e-12 * np.abs(ref).max())
