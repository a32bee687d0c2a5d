"""Parameter-study tables (Tables 4-6, relative length, density) and conclusions.md on
synthetic study datasets that follow the study-dataset contract, and the conclusions'
checks on constructed numbers and on the paper's own Tables 4 and 6."""
import runpy
import types
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from sphtank.reproduction import conclusions as cs
from sphtank.reproduction import table_study as ts
from sphtank.reproduction.table_study import NOT_REPRODUCED, REPRODUCED, UNDECIDED

ROOT = Path(__file__).resolve().parents[2]
D1 = [-0.02, 0.0, 0.02, 0.05, 0.10, 0.15]
RELATIVE_LENGTH = [0.0917, 0.26, 0.377, 0.41, 0.50, 0.52, 0.631]
BODY_LENGTH = [0.40, 0.40, 0.58, 0.63, 0.77, 0.80, 0.63]
WAVE_PERIOD = [2.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.8]
WAVELENGTH = {2.0: 4.362, 1.0: 1.538, 0.8: 0.998}
DENSITY = [400.0, 550.0, 700.0]
H = 0.08
CG_RATIO = 0.473
GAUGES = ["W1", "Wm", "W2", "W3", "W4"]
PROBES = [f"P{i}" for i in range(1, 7)]
LINES = ["seaward", "leeward"]
UNITS = {"incident_height": "m", "reflected_height": "m", "incident_height_2p": "m",
         "reflected_height_2p": "m", "transmitted_height_1": "m", "transmitted_height_2": "m",
         "sway_max": "m", "sway_min": "m", "roll_max": "rad", "roll_min": "rad", "heave_max": "m",
         "heave_trough_crest": "m", "heave_trough_trough": "m", "window_start": "s", "window_end": "s"}
MOTIONS = ("sway_max", "sway_min", "roll_max", "roll_min", "heave_max", "heave_trough_crest",
           "heave_trough_trough")


@pytest.fixture(autouse=True)
def _no_git(monkeypatch):
    monkeypatch.setattr(ts, "git_commit", lambda: ("feedc0ffee", False))


def _paper_floating():
    t4 = ts.read_table4()
    return {"reflected_height": t4.Hr_cm / 100, "transmitted_height_1": t4.Ht1_cm / 100,
            "transmitted_height_2": t4.Ht2_cm / 100, "ct1": t4.Ct1}


def _fixed_satisfying_conclusion_2():
    return {"reflected_height": np.array([6.0, 4.8, 3.5, 2.4, 1.5, 1.2]) / 100,
            "transmitted_height_1": np.array([1.5, 0.6, 1.7, 3.0, 4.3, 6.0]) / 100}


def _per_point(n, given, fixed=False):
    """Every scalar variable of the contract for n points; `given` overrides (arrays of n)."""
    v = {"incident_height": np.full(n, 0.078), "transmitted_height_2": np.full(n, 0.01)}
    v["reflected_height"] = np.linspace(0.03, 0.06, n)
    v["transmitted_height_1"] = np.linspace(0.05, 0.02, n)
    v.update({k: np.asarray(a, dtype=float) for k, a in given.items() if k != "ct1"})
    v["incident_height_2p"] = v["incident_height"] * 1.01
    v["reflected_height_2p"] = v["reflected_height"] * 0.98
    v["reflection_coefficient"] = v["reflected_height"] / v["incident_height"]
    v["ct1"] = np.asarray(given["ct1"], float) if "ct1" in given else v["transmitted_height_1"] / H
    hi = v["incident_height"]
    v["energy_reflected"] = (v["reflected_height"] / hi) ** 2
    v["energy_transmitted"] = (v["transmitted_height_1"] / hi) ** 2 + CG_RATIO * (v["transmitted_height_2"] / hi) ** 2
    v["energy_loss"] = 1 - v["energy_reflected"] - v["energy_transmitted"]
    ramp = np.linspace(1.0, 2.0, n)
    v.update(sway_max=0.02 * ramp, sway_min=-0.03 * ramp, roll_max=0.05 * ramp, roll_min=-0.04 * ramp,
             heave_max=0.01 * ramp, heave_trough_crest=-0.008 * ramp, heave_trough_trough=-0.012 * ramp)
    v.update({k: np.asarray(given[k], float) for k in MOTIONS if k in given})
    if fixed:
        v.update({k: np.full(n, np.nan) for k in MOTIONS})
    v["theory_reflection_coefficient"] = np.full(n, 0.35) if fixed else np.full(n, np.nan)
    v["theory_transmission_coefficient"] = np.full(n, 0.6) if fixed else np.full(n, np.nan)
    v["window_start"], v["window_end"] = np.full(n, 8.0), np.full(n, 16.0)
    return v


def make_study(study, dims, coords, points, cases, fixed_mask=None, nt=6):
    """A study dataset following the contract: dims (name -> values, in P order), points
    (var -> array of shape P), cases (str array of shape P), fixed_mask (bool of shape P)."""
    shape = tuple(len(v) for v in dims.values())
    p = tuple(dims)
    fixed_mask = np.zeros(shape, bool) if fixed_mask is None else fixed_mask
    data = {}
    for var, a in points.items():
        data[var] = (p, np.asarray(a, float).reshape(shape),
                     {"units": UNITS.get(var, "1"), "long_name": var.replace("_", " ")})
    data["case"] = (p, np.asarray(cases, dtype=object).reshape(shape), {"units": "1", "long_name": "case name"})
    warn = "two-point spacing 0.49 L is next to the singular L/2"
    data["spacing_warning"] = (p, np.full(shape, warn, dtype=object), {"units": "1", "long_name": "warning"})
    tension_max = np.stack([np.full(shape, 180.0), np.full(shape, 150.0)], -1)
    tension_max[fixed_mask] = np.nan
    data["tension_max"] = (p + ("line",), tension_max, {"units": "N m-1", "long_name": "peak tension"})
    data["tension_mean"] = (p + ("line",), tension_max - 40, {"units": "N m-1", "long_name": "mean tension"})
    data["tension_peak_mean"] = (p + ("line",), tension_max - 10, {"units": "N m-1", "long_name": "period peaks"})
    data["tension_amplitude_1"] = (p + ("line",), tension_max - 160, {"units": "N m-1", "long_name": "amplitude"})
    data["tension_wave_fraction"] = (p + ("line",), tension_max / 1000, {"units": "1", "long_name": "fraction"})
    t = np.linspace(0.0, 1.0, nt)
    wave = 0.04 * np.cos(2 * np.pi * t)
    data["elevation"] = (p + ("time", "gauge"), np.broadcast_to(wave[:, None], shape + (nt, 5)).copy(),
                         {"units": "m", "long_name": "free-surface elevation"})
    data["gauge_x"] = (p + ("gauge",), np.broadcast_to([1.0, 1.4, 1.8, 4.0, 4.5], shape + (5,)).copy(),
                       {"units": "m", "long_name": "gauge position"})
    for var, unit in (("sway", "m"), ("heave", "m"), ("roll", "rad")):
        series = np.broadcast_to(0.01 * np.sin(2 * np.pi * t), shape + (nt,)).copy()
        series[fixed_mask] = np.nan
        data[var] = (p + ("time",), series, {"units": unit, "long_name": var})
    data["line_tension"] = (p + ("time", "line"), np.full(shape + (nt, 2), 140.0),
                            {"units": "N m-1", "long_name": "line tension"})
    data["pressure"] = (p + ("time", "probe"), np.full(shape + (nt, 6), 500.0), {"units": "Pa", "long_name": "pressure"})
    data["probe_x"] = (p + ("probe",), np.full(shape + (6,), 3.0), {"units": "m", "long_name": "probe x"})
    data["probe_y"] = (p + ("probe",), np.full(shape + (6,), 0.5), {"units": "m", "long_name": "probe y"})
    ds = xr.Dataset(data, coords={**dims, **coords, "time": t, "gauge": GAUGES, "probe": PROBES, "line": LINES})
    ds.attrs.update(study=study, profile="test", dx_m=0.02, wave_height_m=H, depth_m=0.6, wave_period_s=1.0,
                    git_commit="abc1234def0", git_dirty=0, sphtank_version="0.1.0", created="2026-01-01")
    return ds


def immersion_study(floating=None, fixed=None):
    """Immersion study: floating defaults to the paper's Table 4, fixed to numbers that
    satisfy conclusion 2; each a dict var -> array over D1."""
    fl = _per_point(6, _paper_floating() if floating is None else floating)
    fx = _per_point(6, _fixed_satisfying_conclusion_2() if fixed is None else fixed, fixed=True)
    points = {k: np.stack([fl[k], fx[k]], 1) for k in fl}
    cases = np.array([[f"study_{s}_d1_{d:+.2f}" for s in ("floating", "fixed")] for d in D1])
    mask = np.zeros((6, 2), bool)
    mask[:, 1] = True
    return make_study("immersion", {"d1": D1, "structure": ["floating", "fixed"]}, {}, points, cases, mask)


def length_study(reflected=None, transmitted=None):
    """Relative-length study; by default the smallest Ht1 and largest Hr are at lf/L = 0.41."""
    hr = np.array([1.0, 3.0, 5.0, 7.0, 6.0, 5.5, 4.0]) / 100 if reflected is None else reflected
    ht = np.array([7.0, 5.0, 2.0, 0.5, 1.5, 2.5, 3.0]) / 100 if transmitted is None else transmitted
    points = _per_point(7, {"reflected_height": hr, "transmitted_height_1": ht})
    coords = {"body_length": ("relative_length", BODY_LENGTH), "wave_period": ("relative_length", WAVE_PERIOD),
              "wavelength": ("relative_length", [WAVELENGTH[T] for T in WAVE_PERIOD])}
    cases = [f"study_lf{lf:.2f}_T{T:.1f}" for lf, T in zip(BODY_LENGTH, WAVE_PERIOD)]
    return make_study("length", {"relative_length": RELATIVE_LENGTH}, coords, points, cases)


def density_study(**given):
    """Density study; by default Ht1 falls and the motion ranges grow with density."""
    values = {"transmitted_height_1": np.array([3.0, 2.0, 1.0]) / 100}
    values.update(given)
    points = _per_point(3, values)
    return make_study("density", {"density": DENSITY}, {}, points, [f"study_rho{r:.0f}" for r in DENSITY])


def _read_csv(path):
    text = Path(path).read_text()
    assert text.startswith("# study ")
    return pd.read_csv(path, comment="#")


# --- the tables ------------------------------------------------------------------------------

TABLES = [("table4", immersion_study), ("table5", immersion_study), ("table6", immersion_study),
          ("table_length", length_study), ("table_density", density_study)]


@pytest.mark.parametrize("name, study", TABLES)
def test_every_table_writes_csv_and_markdown_with_finite_numbers_for_finite_inputs(tmp_path, name, study):
    df = getattr(ts, name)(study(), tmp_path / f"{name}.csv", tmp_path / f"{name}.md")
    back = _read_csv(tmp_path / f"{name}.csv")
    assert list(back.columns) == list(df.columns) and len(back) == len(df)
    numbers = back.select_dtypes("number")
    if name == "table6":  # linear theory exists for the fixed box only
        fixed = back.structure == "fixed"
        assert np.isfinite(numbers[fixed]).all().all()
        assert np.isfinite(numbers[~fixed].drop(columns=["theory_K_R", "theory_K_T"])).all().all()
        assert back[~fixed][["theory_K_R", "theory_K_T"]].isna().all().all()
    else:
        assert np.isfinite(numbers).all().all()
    md = (tmp_path / f"{name}.md").read_text()
    assert md.startswith("# ") and "_study " in md and "run commit abc1234def" in md
    assert md.isascii() and back.case.notna().all()


def test_table4_differences_are_zero_when_ours_equal_the_paper(tmp_path):
    df = ts.table4(immersion_study(), tmp_path / "t4.csv", tmp_path / "t4.md")
    diffs = df[[c for c in df.columns if c.startswith("diff_")]].to_numpy(float)
    assert diffs.shape == (6, 4)
    np.testing.assert_allclose(diffs, 0.0, atol=1e-12)
    assert df.d1_cm.tolist() == [-2, 0, 2, 5, 10, 15]


def test_table4_states_the_spacing_warning_once(tmp_path):
    ts.table4(immersion_study(), tmp_path / "t4.csv", tmp_path / "t4.md")
    assert (tmp_path / "t4.md").read_text().count("singular L/2") == 1


def test_table5_differences_are_ours_minus_the_paper(tmp_path):
    study = immersion_study()
    df = ts.table5(study, tmp_path / "t5.csv", tmp_path / "t5.md")
    np.testing.assert_allclose(df.sph_E_reflected, study.energy_reflected.sel(structure="floating"))
    np.testing.assert_allclose(df.diff_E_loss, df.sph_E_loss - df.paper_E_loss, atol=1e-9)
    np.testing.assert_allclose(df.sph_Hi_cm, 7.8)


def test_table6_has_a_fixed_and_a_floating_row_per_d1_and_notes_the_minus_2cm_mismatch(tmp_path):
    df = ts.table6(immersion_study(), tmp_path / "t6.csv", tmp_path / "t6.md")
    assert all(list(g) == ["fixed", "floating"] for _, g in df.groupby("d1_cm").structure)
    row = df[(df.structure == "floating") & (df.d1_cm == -2)].iloc[0]
    assert (row.paper_Hr_cm, row.paper_Ht1_cm, row.paper_Ht2_cm, row.paper_Ct1) == (5.52, 3.77, 0.42, 0.47)
    md = (tmp_path / "t6.md").read_text()
    assert "d1 = -2 cm: Table 6 (5.52, 3.77, 0.42, 0.47) against Table 4 (5.23, 3.18, 0.24, 0.40)" in md
    fixed = df[df.structure == "fixed"]
    np.testing.assert_allclose(fixed.sph_K_T, fixed.sph_Ht1_cm / fixed.sph_Hi_cm)
    assert (fixed.theory_K_R == 0.35).all()


def test_paper_floating_rows_of_table6_differ_from_table4_only_at_minus_2cm():
    mismatch = ts.paper_floating_mismatch()
    assert [m[0] for m in mismatch] == [-2.0]


def test_length_table_keeps_the_geometry_of_each_lf_over_L(tmp_path):
    df = ts.table_length(length_study(), tmp_path / "l.csv", tmp_path / "l.md")
    assert df.body_length_m.tolist() == BODY_LENGTH and df.wave_period_s.tolist() == WAVE_PERIOD
    assert df.paper_mass_kg.tolist() == [42.0, 42.0, 60.9, 66.15, 80.85, 84.0, 66.15]
    assert "Fig. 12" in (tmp_path / "l.md").read_text()


def test_density_table_carries_motion_ranges_and_both_line_tensions(tmp_path):
    df = ts.table_density(density_study(), tmp_path / "d.csv", tmp_path / "d.md")
    np.testing.assert_allclose(df.sway_range_m, df.sway_max_m - df.sway_min_m)
    assert (df.tension_max_seaward_N_m == 180).all() and (df.tension_max_leeward_N_m == 150).all()
    # each statistic in its own column, per line, in the study's order (no mix-up of lines)
    assert (df.tension_mean_seaward_N_m == 140).all() and (df.tension_mean_leeward_N_m == 110).all()
    assert (df.tension_amplitude_1_seaward_N_m == 20).all() and (df.tension_peak_mean_leeward_N_m == 140).all()
    assert (df.tension_wave_fraction_seaward == 0.18).all() and (df.tension_wave_fraction_leeward == 0.15).all()
    assert df.paper_mass_kg.tolist() == [37.8, 51.98, 66.15]


# --- the conclusions' checks -------------------------------------------------------------------

def test_floating_check_reproduced_when_both_extremes_are_at_10cm():
    c = cs.floating_immersion_check(D1, [5, 5, 4, 5, 7, 6], [3, 4, 4, 3, 0.3, 2])
    assert c.verdict == REPRODUCED


@pytest.mark.parametrize("hr, ht", [([5, 5, 4, 8, 7, 6], [3, 4, 4, 3, 0.3, 2]),
                                    ([5, 5, 4, 5, 7, 6], [3, 4, 4, 0.1, 0.3, 2])])
def test_floating_check_not_reproduced_when_either_extreme_moves_off_10cm(hr, ht):
    assert cs.floating_immersion_check(D1, hr, ht).verdict == NOT_REPRODUCED


def test_fixed_check_reproduced_when_hr_falls_from_2cm_and_ht1_is_smallest_at_0():
    assert cs.fixed_immersion_check(D1, [6, 4.8, 3.5, 2.4, 1.5, 1.2], [1.5, 0.6, 1.7, 3, 4.3, 6]).verdict == REPRODUCED


@pytest.mark.parametrize("hr, ht", [([6, 4.8, 1.5, 2.4, 3.5, 4.2], [1.5, 0.6, 1.7, 3, 4.3, 6]),
                                    ([6, 4.8, 3.5, 2.4, 1.5, 1.2], [0.5, 0.6, 1.7, 3, 4.3, 6])])
def test_fixed_check_not_reproduced_when_hr_rises_or_ht1_minimum_moves(hr, ht):
    assert cs.fixed_immersion_check(D1, hr, ht).verdict == NOT_REPRODUCED


def test_fixed_check_ignores_the_reflection_below_2cm():
    # Hr may rise between -2 and 2 cm: the conclusion speaks of d1 >= 2 cm only.
    assert cs.fixed_immersion_check(D1, [1, 2, 3.5, 2.4, 1.5, 1.2], [1.5, 0.6, 1.7, 3, 4.3, 6]).verdict == REPRODUCED


def test_length_check_reproduced_when_ht1_minimum_and_hr_maximum_coincide_near_0_4():
    assert cs.relative_length_check(RELATIVE_LENGTH, [1, 3, 5, 7, 6, 5.5, 4], [7, 5, 2, 0.5, 1.5, 2.5, 3]).verdict \
        == REPRODUCED
    # 0.377 is within 0.05 of 0.4 without being the point closest to it
    assert cs.relative_length_check(RELATIVE_LENGTH, [1, 3, 7, 6, 6, 5.5, 4], [7, 5, 0.5, 2, 1.5, 2.5, 3]).verdict \
        == REPRODUCED


@pytest.mark.parametrize("hr, ht", [([1, 3, 5, 6, 7, 5.5, 4], [7, 5, 2, 1.5, 0.5, 2.5, 3]),  # at 0.50
                                    ([1, 3, 5, 6, 7, 5.5, 4], [7, 5, 2, 0.5, 1.5, 2.5, 3])])  # Hr max elsewhere
def test_length_check_not_reproduced_when_the_minimum_is_far_from_0_4_or_hr_peaks_elsewhere(hr, ht):
    assert cs.relative_length_check(RELATIVE_LENGTH, hr, ht).verdict == NOT_REPRODUCED


def test_density_check_reproduced_when_ht1_falls_and_motions_grow():
    assert cs.density_check(DENSITY, [3, 2, 1], [0.02, 0.03, 0.04], [0.05, 0.07, 0.09]).verdict == REPRODUCED


@pytest.mark.parametrize("ht, sway, roll", [([3, 2, 2.5], [0.02, 0.03, 0.04], [0.05, 0.07, 0.09]),
                                            ([3, 2, 1], [0.02, 0.05, 0.04], [0.05, 0.07, 0.09]),
                                            ([3, 2, 1], [0.02, 0.03, 0.04], [0.09, 0.07, 0.05])])
def test_density_check_not_reproduced_when_ht1_rises_or_a_motion_shrinks(ht, sway, roll):
    assert cs.density_check(DENSITY, ht, sway, roll).verdict == NOT_REPRODUCED


def test_a_verdict_states_the_margin_it_turns_on():
    # reproduced: Hr 7 at 10 cm against 6 at 15 cm turns on 1/7; Ht1 0.3 against 2 on 0.85
    c = cs.floating_immersion_check(D1, [5, 5, 4, 5, 7, 6], [3, 4, 4, 3, 0.3, 2])
    assert c.margins["argmax Hr at d1 = 0.1 m"] == pytest.approx(1 / 7)
    assert c.margins["argmin Ht1 at d1 = 0.1 m"] == pytest.approx(1.7 / 2)
    assert c.margin == pytest.approx(1 / 7)  # one part turning turns the verdict
    # not reproduced: the sway range falls from 62 to 61 mm (1/62), the roll range from 0.135 to 0.13
    c = cs.density_check(DENSITY, [3, 2, 1], [0.049, 0.062, 0.061], [0.105, 0.135, 0.13])
    assert c.verdict == NOT_REPRODUCED
    assert c.margins["sway range increases"] == pytest.approx(1 / 62)
    assert c.margins["Ht1 decreases"] == pytest.approx(1 / 3)  # holds: its smallest relative step, 3 -> 2
    assert c.margin == pytest.approx(0.005 / 0.135)  # every failed part has to turn: the larger
    # an argmin off its point: the margin is how far the point's Ht1 is above the minimum
    c = cs.relative_length_check(RELATIVE_LENGTH, [1, 3, 5, 6, 7, 5.5, 4], [7, 5, 2, 1.5, 0.5, 2.5, 3])
    assert c.margins["argmin Ht1 near lf/L = 0.4"] == pytest.approx(1.0 / 1.5)
    assert cs.fixed_immersion_check(D1, [6, 4.8, 3.5, 2.4, 1.5, 1.2], [1.5, 0.6, 1.7, 3, 4.3, 6]).margin \
        == pytest.approx(0.9 / 1.5)  # the trend part has no margin; Ht1 0.6 against 1.5


@pytest.mark.parametrize("check, args", [
    (cs.floating_immersion_check, (D1, [5, 5, 4, 5, np.nan, 6], [3, 4, 4, 3, 0.3, 2])),
    (cs.fixed_immersion_check, (D1, [6, 4.8, 3.5, 2.4, 1.5, 1.2], [np.nan] * 6)),
    (cs.relative_length_check, (RELATIVE_LENGTH, [np.nan] * 7, [7, 5, 2, 0.5, 1.5, 2.5, 3])),
    (cs.density_check, (DENSITY, [3, 2, 1], [np.nan] * 3, [0.05, 0.07, 0.09])),
    (cs.floating_immersion_check, ([-0.02, 0.0, 0.05], [5, 5, 4], [3, 4, 4])),  # no d1 = 0.10 m
])
def test_every_check_cannot_be_decided_on_nans_or_a_missing_point(check, args):
    assert check(*args).verdict == UNDECIDED


# --- the paper's own numbers -------------------------------------------------------------------

def test_paper_tables_4_and_6_satisfy_conclusion_1_under_the_check():
    checks = cs.paper_checks()
    assert checks["Table 4"].verdict == REPRODUCED
    assert checks["Table 6 floating"].verdict == REPRODUCED


def test_paper_table6_fixed_satisfies_conclusion_2_read_as_a_trend():
    # Table 6 fixed Hr (cm) over d1 = 2, 5, 10, 15 cm: 3.50, 2.39, 1.48, 2.18 -- a falling
    # trend (rank correlation -0.8) that is not strictly monotone; the check says both.
    c = cs.paper_checks()["Table 6 fixed"]
    assert c.parts == {"Hr falls with d1 for d1 >= 0.02 m": True, "argmin Ht1 at d1 = 0 m": True}
    assert c.verdict == REPRODUCED and "-0.80" in c.found and "0.1 to 0.15" in c.found


def test_fixed_check_not_reproduced_when_hr_trend_is_flat():
    assert cs.fixed_immersion_check(D1, [6, 4.8, 3.5, 2.4, 3.6, 3.0], [1.5, 0.6, 1.7, 3, 4.3, 6]).verdict \
        == NOT_REPRODUCED


# --- conclusions.md ------------------------------------------------------------------------------

def test_conclusions_reproduced_on_studies_built_to_satisfy_them(tmp_path):
    summary = cs.conclusions(immersion_study(), length_study(), density_study(), tmp_path / "c.md")
    assert summary.verdict.tolist() == [REPRODUCED] * 4
    md = (tmp_path / "c.md").read_text()
    assert md.isascii() and md.count("**Test.**") == 4 and md.count("**Verdict: reproduced.**") == 4
    assert "Table 6 fixed" in md and "5.52" in md


def test_conclusions_not_reproduced_on_studies_built_to_violate_them(tmp_path):
    floating = _paper_floating()
    floating["reflected_height"] = np.array([8, 5, 4, 5, 7, 6]) / 100
    fixed = _fixed_satisfying_conclusion_2()
    fixed["reflected_height"] = fixed["reflected_height"][::-1].copy()
    length = length_study(transmitted=np.array([0.5, 5, 2, 7, 1.5, 2.5, 3]) / 100)
    density = density_study(transmitted_height_1=np.array([1.0, 2.0, 3.0]) / 100)
    summary = cs.conclusions(immersion_study(floating, fixed), length, density, tmp_path / "c.md")
    assert summary.verdict.tolist() == [NOT_REPRODUCED] * 4


def test_conclusions_say_a_smoke_run_cannot_judge_them(tmp_path):
    # every height NaN (runs that end before steady waves reach the gauges): no verdicts
    nan6 = {"reflected_height": np.full(6, np.nan), "transmitted_height_1": np.full(6, np.nan)}
    immersion = immersion_study(nan6, nan6)
    length = length_study(np.full(7, np.nan), np.full(7, np.nan))
    density = density_study(transmitted_height_1=np.full(3, np.nan))
    summary = cs.conclusions(immersion, length, density, tmp_path / "c.md")
    assert summary.verdict.tolist() == [cs.NOT_JUDGED] * 4
    md = (tmp_path / "c.md").read_text()
    assert "cannot judge the paper's conclusions" in md and "Verdict" not in md and REPRODUCED not in md


def test_conclusions_cannot_be_decided_where_one_study_point_is_missing(tmp_path):
    floating = _paper_floating()
    floating["reflected_height"] = floating["reflected_height"].copy()
    floating["reflected_height"][2] = np.nan
    summary = cs.conclusions(immersion_study(floating), length_study(), density_study(), tmp_path / "c.md")
    assert summary.verdict.tolist()[0] == UNDECIDED
    assert "**Verdict: cannot be decided.**" in (tmp_path / "c.md").read_text()


# --- the Snakemake adapter -----------------------------------------------------------------------

@pytest.mark.parametrize("table", ["table6", "conclusions"])
def test_workflow_script_writes_its_outputs_from_study_files(tmp_path, table):
    inputs = {}
    for name, make in (("immersion", immersion_study), ("length", length_study), ("density", density_study)):
        inputs[name] = str(tmp_path / f"{name}.nc")
        make().to_netcdf(inputs[name])
    output = types.SimpleNamespace(md=str(tmp_path / "out.md"), csv=str(tmp_path / "out.csv"))
    smk = types.SimpleNamespace(input=types.SimpleNamespace(**inputs), output=output,
                                params=types.SimpleNamespace(table=table), log=[str(tmp_path / "log.txt")])
    runpy.run_path(str(ROOT / "workflow" / "scripts" / "table_study.py"), init_globals={"snakemake": smk})
    assert Path(output.md).exists() and Path(output.csv).exists() == (table != "conclusions")
