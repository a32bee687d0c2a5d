"""Validation case 3's comparison (sphtank.analysis.sundsdal): on synthetic records of known
harmonics it recovers the RAOs, phase leads, means, K_R and K_T the laboratory defines; the
rectangle's linear theory meets its long-wave limits; the reference rows are read as the
laboratory wrote them."""
import numpy as np
import pytest
import xarray as xr

from sphtank.analysis import sundsdal
from sphtank.theory.linear_waves import wavenumber
from conftest import ROOT

REFERENCE = ROOT / "config" / "reference" / "sundsdal2025"
T, D, A = 0.897227, 1.0, 0.0122


def _section():
    from sphtank import scenes

    return sundsdal.section_of(scenes.load(ROOT / "config" / "cases" / "sundsdal2025.yaml"))


SECTION = _section()


def test_the_section_is_the_laboratorys():
    """Beam, draft, KG and rig as config/reference/sundsdal2025/model_properties.csv gives them."""
    props = {r["property"]: r for r in sundsdal.read_csv(REFERENCE / "model_properties.csv")}
    assert SECTION["beam"] == pytest.approx(props["beam_B"]["value"])
    assert SECTION["draft"] == pytest.approx(props["draft_d"]["value"])
    assert SECTION["kg"] == pytest.approx(props["KG_measured"]["value"], abs=1e-6)
    assert SECTION["inertia"] == pytest.approx(1.6560, rel=1e-3)  # per metre: 0.9704 kg m2 over 0.586 m
    assert SECTION["mass"] == pytest.approx(79.863, rel=1e-3)
    assert SECTION["sway_stiffness"] == pytest.approx(101.91, rel=1e-3)
    assert SECTION["sway_extra_mass"] == pytest.approx(0.5171, rel=1e-3)


def _records(motions, K_R, K_T, centre_phase=0.7):
    """Empty and body runs: the incident wave a cos(w t - centre_phase) at the centre (x = 7),
    incident plus reflected waves upstream, K_T a downstream, and each dof
    mean + X cos(w t - centre_phase + lead)."""
    w, k = 2 * np.pi / T, float(wavenumber(T, D))
    t = np.arange(0.0, 27.2, 0.01)
    xs = {"WP2": 4.95, "WP3": 5.20, "WP4": 5.50, "WP6": 8.50, "centre": 7.0}

    def incident(x):  # a crest travelling +x, with phase centre_phase at x = 7
        return A * np.cos(w * t - centre_phase - k * (x - 7.0))

    empty = xr.Dataset({"elevation": (("time", "gauge"), np.column_stack([incident(x) for x in xs.values()]))},
                       coords={"time": t, "gauge": list(xs), "gauge_x": ("gauge", list(xs.values()))})
    body_eta = [incident(x) + K_R * A * np.cos(w * t + k * (x - 7.0) + 0.3) if name != "WP6"
                else K_T * A * np.cos(w * t - 1.1) for name, x in xs.items()]
    body = xr.Dataset({"elevation": (("time", "gauge"), np.column_stack(body_eta))},
                      coords={"time": t, "gauge": list(xs), "gauge_x": ("gauge", list(xs.values()))})
    for dof, (mean, amp, lead) in motions.items():
        body[dof] = (("time", "body"), (mean + amp * np.cos(w * t - centre_phase + np.radians(lead)))[:, None])
    return empty, body


def test_the_comparison_recovers_known_harmonics():
    ref = sundsdal.reference_run(REFERENCE, "3101_3")
    k = float(wavenumber(T, D))
    motions = {"sway": (0.004, 0.0046, -60.0), "heave": (-0.001, 0.0037, -114.0), "roll": (0.002, 0.0045, 170.0)}
    empty, body = _records(motions, K_R=0.4, K_T=0.55)
    rows = {r["quantity"]: r for r in sundsdal.compare(ref, body, empty, D, SECTION)}
    assert rows["sway/a"]["sph"] == pytest.approx(0.0046 / A, rel=1e-6)
    assert rows["heave/a"]["sph"] == pytest.approx(0.0037 / A, rel=1e-6)
    assert rows["roll/(k a)"]["sph"] == pytest.approx(0.0045 / (k * A), rel=1e-6)
    for dof, (mean, _, lead) in motions.items():
        assert rows[f"{dof} phase"]["sph"] == pytest.approx(lead, abs=1e-4)
        assert rows[f"mean {dof}"]["sph"] == pytest.approx(mean, abs=1e-9)
    assert rows["K_R"]["sph"] == pytest.approx(0.4, abs=1e-3)
    assert rows["K_T"]["sph"] == pytest.approx(0.55, rel=1e-6)
    # the laboratory's own numbers beside ours: its RAOs over its own incident amplitude
    assert rows["heave/a"]["camera"] == pytest.approx(ref["heave_RAO_cam"], rel=1e-3)
    assert rows["roll/(k a)"]["independent"] == pytest.approx(ref["roll_RAO_acc_over_ka"], rel=1e-3)
    assert rows["sway/a"]["independent"] == pytest.approx(ref["sway_RAO_spring"], rel=1e-3)
    # a phase 170 deg against the camera's near -180 is 10-ish degrees off, not 350
    assert abs(rows["roll phase"]["sph_minus_measured"]) <= 180.0


def test_the_drift_force_is_the_momentum_flux_the_laboratory_computed():
    """Method 9.7 against the laboratory's own drift coefficient from its K_R and K_T
    (drift_coef_from_Kr_Kt_momentum_flux, computed independently of this code), and Maruo's
    deep-water limit: a wall (K_R = 1, K_T = 0) in deep water feels (1/2) rho g a^2."""
    from sphtank.theory.linear_waves import drift_force_coefficient, mean_drift_force

    checked = 0
    for ref in sundsdal.read_csv(REFERENCE / "body_runs.csv"):
        if np.isfinite(ref["drift_coef_from_Kr_Kt_momentum_flux"]):
            c = drift_force_coefficient(ref["T_meas_s"], D, ref["Kr_MF_WP234"], ref["Kt_WP6"])
            assert c == pytest.approx(ref["drift_coef_from_Kr_Kt_momentum_flux"], rel=2e-3), ref["run"]
            checked += 1
    assert checked >= 10
    assert mean_drift_force(0.01, 0.5, 10.0, 1.0, 0.0) == pytest.approx(0.5 * 1000.0 * 9.81 * 1e-4, rel=1e-9)
    # a transparent body feels nothing; shallow water carries more momentum (the factor 3/2)
    assert drift_force_coefficient(1.0, 0.6, 0.0, 1.0) == pytest.approx(0.0, abs=1e-12)
    assert drift_force_coefficient(20.0, 0.1, 1.0, 0.0) == pytest.approx(3.0, rel=1e-3)


def test_the_drift_force_row_is_the_rigs_mean_force_and_the_theorys():
    """SPH's drift force is minus the rig's mean horizontal force over the window; the theory's
    mean sway is its momentum-flux drift force over the rig's sway spring."""
    from sphtank.theory.linear_waves import mean_drift_force

    ref = sundsdal.reference_run(REFERENCE, "3101_3")
    motions = {"sway": (0.004, 0.0046, -60.0), "heave": (-0.001, 0.0037, -114.0), "roll": (0.002, 0.0045, 170.0)}
    empty, body = _records(motions, K_R=0.4, K_T=0.55)
    t = body.time.values
    body["rig_force_x"] = (("time", "body"), (-0.45 + 0.3 * np.sin(2 * np.pi * t / T))[:, None])
    rows = {r["quantity"]: r for r in sundsdal.compare(ref, body, empty, D, SECTION)}
    assert rows["drift force"]["sph"] == pytest.approx(0.45, abs=0.01)
    assert rows["drift force"]["independent"] == pytest.approx(ref["drift_force_per_m_N_m"])
    th = sundsdal.theory_raos(T, D, **SECTION)
    drift = mean_drift_force(A, T, D, th["K_R"][0], th["K_T"][0])
    assert rows["drift force"]["theory"] == pytest.approx(drift, rel=1e-9)
    assert rows["mean sway"]["theory"] == pytest.approx(drift / SECTION["sway_stiffness"], rel=1e-9)
    assert rows["mean sway"]["independent"] == pytest.approx(ref["sway_mean_spring_m"])
    # without a rig there is no measured force to compare
    assert np.isnan(sundsdal.sph_drift_force(body.drop_vars("rig_force_x"), (10.0, 20.0)))


def test_the_rectangle_theory_follows_a_long_wave():
    """Far above its heave and roll periods (about 1.2 s) the section rides the wave: heave/a
    and roll/(k a) tend to 1 in phase with the crest, and the wave passes (K_T -> 1)."""
    th = sundsdal.theory_raos(3.0, D, **SECTION)
    assert th["heave"][0] == pytest.approx(1.0, abs=0.03) and abs(th["heave"][1]) < 1.0
    assert th["roll"][0] == pytest.approx(1.0, abs=0.03)
    assert th["K_T"][0] == pytest.approx(1.0, abs=0.01) and th["K_R"][0] < 0.05


def test_the_rectangle_theory_at_the_laboratory_period_is_near_the_measurement():
    """At T = 0.897 s (run 3101_3) the rectangle without bilges gives the measured heave phase
    within 10 degrees and heave/a within 0.12 of the two estimates' 0.30-0.35 (the theory
    line of the comparison, not a bound on SPH)."""
    ref = sundsdal.reference_run(REFERENCE, "3101_3")
    th = sundsdal.theory_raos(T, D, **SECTION)
    assert abs(th["heave"][1] - ref["heave_phase_cam_deg"]) < 10.0
    assert abs(th["heave"][0] - 0.5 * (ref["heave_RAO_cam"] + ref["heave_RAO_acc"])) < 0.12


def test_run_names_stay_names():
    rows = sundsdal.read_csv(REFERENCE / "body_runs.csv")
    assert rows[0]["run"] == "3012_1" and rows[0]["empty_run"] == "1012_1"
    assert isinstance(rows[0]["T_meas_s"], float)
    with pytest.raises(KeyError, match="9999_9"):
        sundsdal.reference_run(REFERENCE, "9999_9")


def test_the_table_and_figure_state_their_source_and_the_laboratorys_numbers(tmp_path):
    from sphtank.reproduction import table_sundsdal

    motions = {"sway": (0.0, 0.0046, -60.0), "heave": (0.0, 0.0037, -114.0), "roll": (0.0, 0.0045, 170.0)}
    empty, body = _records(motions, K_R=0.4, K_T=0.55)
    body.attrs.update({"case": "sundsdal_3101_3", "dx_m": 0.01, "git_commit": "abc1234def", "git_dirty": 0,
                       "status": "completed"})
    t = table_sundsdal.write([("3101_3", body, empty)], REFERENCE, D, SECTION, tmp_path / "t.csv", tmp_path / "t.md")
    md = (tmp_path / "t.md").read_text()
    assert "case sundsdal_3101_3, dx = 0.01 m, run commit abc1234def" in md
    ref = sundsdal.reference_run(REFERENCE, "3101_3")
    row = t[t["quantity"] == "heave/a"].iloc[0]
    assert row["camera"] == pytest.approx(ref["heave_RAO_cam"], rel=1e-3) and row["sph"] == pytest.approx(0.0037 / A)
    assert f"{ref['Kt_WP6']:.4g}" in md
    table_sundsdal.figure(t, D, SECTION, tmp_path / "f.png", body)
    assert (tmp_path / "f.png").stat().st_size > 20_000
