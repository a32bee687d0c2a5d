"""The case-1 comparison (analysis.fixed_box) on a synthetic record made from the theory
itself: it must return the theory's amplitudes, zero phase error and K_R, K_T."""
import numpy as np
import xarray as xr

from sphtank.analysis.fixed_box import compare
from sphtank.theory import mei_black


def test_compare_recovers_the_theory_from_a_synthetic_record(load_case):
    scene = load_case("fixed_box", numerics={"dx": 0.005})  # the 0.63 x 0.15 box exactly (no particles built)
    body, d = scene.bodies[0], scene.water.depth
    a, T, rho, g = 0.018, 1.0, 1000.0, 9.81
    th = mei_black.solve(d, body.width, T, draft=0.075, n_modes=80, amplitude=a)
    w, k = th.omega, th.k0
    t = np.arange(0.0, 14.0, 0.01)
    xc = body.center[0]
    names = [gg.name for gg in scene.gauges]
    gx = np.array([gg.x for gg in scene.gauges])
    elev = []
    for x in gx:
        xr_ = x - xc
        if x < xc:  # incident crest at the box centre at t = 0, plus the reflected wave
            z = a * np.exp(1j * (k * xr_ - w * t)) + a * th.r * np.exp(-1j * (k * xr_ + w * t))
        else:
            z = a * th.t * np.exp(1j * (k * xr_ - w * t))
        elev.append(z.real)
    px = np.array([p.x for p in scene.probes])
    py = np.array([p.y for p in scene.probes])
    pres = np.stack([rho * g * (d - y) + th.pressure_series(x - xc, y - d, t) for x, y in zip(px, py)], 1)
    run = xr.Dataset(
        {"elevation": (("time", "gauge"), np.array(elev).T), "pressure": (("time", "probe"), pres),
         "coverage": (("time", "probe"), np.ones_like(pres))},
        coords={"time": t, "gauge": names, "gauge_x": ("gauge", gx), "probe": [p.name for p in scene.probes],
                "probe_x": ("probe", px), "probe_y": ("probe", py)})
    table, waves = compare(run, scene, window=(2.0, 14.0))
    np.testing.assert_allclose(table.ratio, 1.0, atol=1e-6)
    np.testing.assert_allclose(table.phase_error_rad, 0.0, atol=1e-6)
    assert abs(waves["K_R_sph_two_point"] - th.K_R) < 1e-6
    assert abs(waves["K_R_sph_three_gauge"] - th.K_R) < 1e-6
    assert abs(waves["K_T_sph"] - th.K_T) < 1e-6
    assert abs(waves["incident_height_m"] - 2 * a) < 1e-8
