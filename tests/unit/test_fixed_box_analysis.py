"""The case-1 comparison (analysis.fixed_box) on a synthetic record made from the theory
itself: it must return the theory's amplitudes, zero phase error and K_R, K_T, and the
fit at the face gauges must refer a (decaying) reflection to the face."""
import numpy as np
import xarray as xr

from sphtank.analysis.fixed_box import compare
from sphtank.theory import mei_black


FACE = tuple(f"F{i}" for i in range(1, 9))


def _synthetic_run(scene, th, a, face_elevation=None):
    """A run.nc-like record of the theory's waves: progressive incident plus reflected waves
    upstream (incident crest at the box centre at t = 0), the transmitted wave downstream,
    the theory's pressures at the probes; face_elevation(x, t) replaces the gauges F1-F8."""
    body, d, rho, g = scene.bodies[0], scene.water.depth, 1000.0, 9.81
    w, k = th.omega, th.k0
    t = np.arange(0.0, 14.0, 0.01)
    xc = body.center[0]
    names = [gg.name for gg in scene.gauges]
    gx = np.array([gg.x for gg in scene.gauges])
    elev = []
    for name, x in zip(names, gx):
        xr_ = x - xc
        if face_elevation is not None and name in FACE:
            elev.append(face_elevation(x, t))
            continue
        if x < xc:
            z = a * np.exp(1j * (k * xr_ - w * t)) + a * th.r * np.exp(-1j * (k * xr_ + w * t))
        else:
            z = a * th.t * np.exp(1j * (k * xr_ - w * t))
        elev.append(z.real)
    px = np.array([p.x for p in scene.probes])
    py = np.array([p.y for p in scene.probes])
    pres = np.stack([rho * g * (d - y) + th.pressure_series(x - xc, y - d, t) for x, y in zip(px, py)], 1)
    return xr.Dataset(
        {"elevation": (("time", "gauge"), np.array(elev).T), "pressure": (("time", "probe"), pres),
         "coverage": (("time", "probe"), np.ones_like(pres))},
        coords={"time": t, "gauge": names, "gauge_x": ("gauge", gx), "probe": [p.name for p in scene.probes],
                "probe_x": ("probe", px), "probe_y": ("probe", py)})


def test_compare_recovers_the_theory_from_a_synthetic_record(load_case):
    scene = load_case("fixed_box", numerics={"dx": 0.005})  # the 0.63 x 0.15 box exactly (no particles built)
    body, d = scene.bodies[0], scene.water.depth
    a, T = 0.018, 1.0
    th = mei_black.solve(d, body.width, T, draft=0.075, n_modes=80, amplitude=a)
    run = _synthetic_run(scene, th, a)
    table, waves = compare(run, scene, window=(2.0, 14.0))
    np.testing.assert_allclose(table.ratio, 1.0, atol=1e-6)
    np.testing.assert_allclose(table.phase_error_rad, 0.0, atol=1e-6)
    assert abs(waves["K_R_sph_two_point"] - th.K_R) < 1e-6
    assert abs(waves["K_R_sph_three_gauge"] - th.K_R) < 1e-6
    assert abs(waves["K_T_sph"] - th.K_T) < 1e-6
    assert abs(waves["incident_height_m"] - 2 * a) < 1e-8
    assert np.isnan(waves["K_R_sph_at_face"])  # no face gauges asked for


def test_face_fit_of_the_full_theory_is_the_theory_through_the_same_fit(load_case):
    """The gauges F1-F8 (0.1-0.8 m off the face) see the evanescent modes too: the fit of the
    theory's own surface there is K_R_theory_at_face, a few thousandths below K_R."""
    scene = load_case("fixed_box", numerics={"dx": 0.005})
    body, d = scene.bodies[0], scene.water.depth
    a, T = 0.018, 1.0
    th = mei_black.solve(d, body.width, T, draft=0.075, n_modes=80, amplitude=a)
    xc = body.center[0]
    run = _synthetic_run(scene, th, a, lambda x, t: (th.free_surface(x - xc) * np.exp(-1j * th.omega * t)).real)
    _, waves = compare(run, scene, window=(2.0, 14.0), face_gauges=FACE, face_decay=0.03)
    assert abs(waves["K_R_sph_at_face_no_decay"] - waves["K_R_theory_at_face"]) < 1e-9
    assert 0.0 < th.K_R - waves["K_R_theory_at_face"] < 0.02
    assert waves["face_gauges_m"] == (1.4, 2.1) and waves["face_gauge_count"] == 8
    # a decay assumed where the field has none raises the value referred to the face
    assert waves["K_R_sph_at_face"] > waves["K_R_sph_at_face_no_decay"] + 0.02


def test_face_fit_refers_a_decaying_reflection_to_the_face(load_case):
    """Incident and reflected waves that lose 4.5 %/m along their paths: the fit with that
    decay recovers the face's K_R exactly, the fit without it reports less."""
    scene = load_case("fixed_box", numerics={"dx": 0.005})
    body, d = scene.bodies[0], scene.water.depth
    a, T, delta = 0.018, 1.0, 0.045
    th = mei_black.solve(d, body.width, T, draft=0.075, n_modes=80, amplitude=a)
    x_face, k, w = body.center[0] - 0.5 * body.width, th.k0, th.omega

    def face(x, t):
        incident = a * np.exp(-delta * (x - x_face)) * np.exp(1j * (k * x - w * t))
        reflected = a * th.K_R * np.exp(-delta * (x_face - x)) * np.exp(-1j * (k * x + w * t) + 0.7j)
        return (incident + reflected).real

    _, waves = compare(_synthetic_run(scene, th, a, face), scene, window=(2.0, 14.0), face_gauges=FACE,
                       face_decay=delta)
    assert abs(waves["K_R_sph_at_face"] - th.K_R) < 1e-6
    assert waves["K_R_sph_at_face_no_decay"] < th.K_R - 0.02  # exp(-2 delta 0.3-0.8 m): 0.93-0.97


def test_face_gauges_the_run_lacks_are_an_error(load_case):
    import pytest

    scene = load_case("fixed_box", numerics={"dx": 0.005})
    body, d = scene.bodies[0], scene.water.depth
    th = mei_black.solve(d, body.width, 1.0, draft=0.075, n_modes=40, amplitude=0.018)
    run = _synthetic_run(scene, th, 0.018)
    with pytest.raises(ValueError, match=r"\['F9'\] are not gauges of this run.*fixed_box.face_gauges"):
        compare(run, scene, window=(2.0, 14.0), face_gauges=FACE + ("F9",))
    with pytest.raises(ValueError, match="three or more"):
        compare(run, scene, window=(2.0, 14.0), face_gauges=FACE[:2])


def test_theory_for_the_incident_at_the_face_when_the_wave_weakens_on_its_way(load_case):
    """U1-U3 see an incident wave of amplitude a; the box meets one 5 % weaker (the SPH waves
    lose amplitude as they travel).  Normalised by the U1-U2 incident the probes and K_T read
    0.95 of theory; by the incident the face fit finds (near-field bias taken off with the
    theory's own surface through the same fit) they read the theory exactly."""
    scene = load_case("fixed_box", numerics={"dx": 0.005})
    body, d = scene.bodies[0], scene.water.depth
    a, T, f = 0.018, 1.0, 0.95
    th = mei_black.solve(d, body.width, T, draft=0.075, n_modes=80, amplitude=a)
    weak = mei_black.solve(d, body.width, T, draft=0.075, n_modes=80, amplitude=f * a)
    xc = body.center[0]
    run = _synthetic_run(scene, weak, f * a,
                         lambda x, t: (weak.free_surface(x - xc) * np.exp(-1j * weak.omega * t)).real)
    upstream = _synthetic_run(scene, th, a)
    run["elevation"].loc[{"gauge": ["U1", "U2", "U3"]}] = upstream.elevation.sel(gauge=["U1", "U2", "U3"])
    table, waves = compare(run, scene, window=(2.0, 14.0), face_gauges=FACE, face_decay=0.0)
    np.testing.assert_allclose(table.ratio, f, atol=1e-6)
    np.testing.assert_allclose(table.ratio_face_incident, 1.0, atol=1e-6)
    assert abs(waves["incident_amplitude_at_face_m"] - f * a) < 1e-9
    assert abs(waves["K_T_sph"] - f * th.K_T) < 1e-6
    assert abs(waves["K_T_sph_at_faces"] - th.K_T) < 1e-6
    # with no face gauges there is no face incident: the face columns equal the upstream ones
    table0, waves0 = compare(run, scene, window=(2.0, 14.0))
    np.testing.assert_allclose(table0.ratio_face_incident, table0.ratio)
    assert np.isnan(waves0["K_T_sph_at_faces"]) and np.isnan(waves0["incident_amplitude_at_face_m"])


def test_table_gives_both_normalisations_and_no_face_numbers_without_face_gauges(load_case, tmp_path):
    from sphtank.reproduction.tables import fixed_box_pressure

    scene = load_case("fixed_box", numerics={"dx": 0.005})
    body, d = scene.bodies[0], scene.water.depth
    th = mei_black.solve(d, body.width, 1.0, draft=0.075, n_modes=80, amplitude=0.018)
    xc = body.center[0]
    run = _synthetic_run(scene, th, 0.018, lambda x, t: (th.free_surface(x - xc) * np.exp(-1j * th.omega * t)).real)
    md = tmp_path / "t.md"
    table, _ = fixed_box_pressure(run, scene, (2.0, 14.0), tmp_path / "t.csv", md, face_gauges=FACE)
    np.testing.assert_allclose(table.error_face_incident_pct, 0.0, atol=1e-4)
    text = md.read_text()
    assert "3.60 cm at the seaward face" in text and "K_T at the faces" in text
    assert "probes with the hydrostatic correction" in text  # fixed_box.yaml sets it
    fixed_box_pressure(run, scene, (2.0, 14.0), tmp_path / "t.csv", md)
    assert "at the seaward face;" not in md.read_text() and "nan cm" not in md.read_text()
