"""Parameter-study figures (Figs. 10-17) on small synthetic study datasets and fields.nc
files that follow the study-dataset contract; and the velocity gridding of Fig. 13."""
from __future__ import annotations

import importlib

import numpy as np
import pytest
import xarray as xr

from sphtank.solver.kinds import BODY, FLUID, WALL
from sphtank.reproduction.figures import study_style
from sphtank.reproduction.figures.fig13_velocity_fields import grid_velocity

T_END, DT = 12.0, 0.05
GAUGES = ["W1", "Wm", "W2", "W3", "W4"]
PROBES = [f"P{i}" for i in range(1, 7)]
LINES = ["seaward", "leeward"]
SCALARS = {  # name -> (units, typical value)
    "incident_height": ("m", 0.08), "reflected_height": ("m", 0.05), "incident_height_2p": ("m", 0.08),
    "reflected_height_2p": ("m", 0.05), "reflection_coefficient": ("1", 0.6),
    "transmitted_height_1": ("m", 0.03), "transmitted_height_2": ("m", 0.01), "ct1": ("1", 0.4),
    "energy_reflected": ("1", 0.4), "energy_transmitted": ("1", 0.2), "energy_loss": ("1", 0.4),
    "sway_max": ("m", 0.05), "sway_min": ("m", -0.04), "roll_max": ("rad", 0.1), "roll_min": ("rad", -0.08),
    "heave_max": ("m", 0.02), "heave_trough_crest": ("m", -0.03), "heave_trough_trough": ("m", -0.01),
    "theory_reflection_coefficient": ("1", np.nan), "theory_transmission_coefficient": ("1", np.nan),
}
MOTION_SCALARS = {"sway_max", "sway_min", "roll_max", "roll_min", "heave_max", "heave_trough_crest",
                  "heave_trough_trough"}


@pytest.fixture(autouse=True)
def _no_git(monkeypatch):
    monkeypatch.setattr(study_style, "git_commit", lambda: ("feedbeef00", False))


def make_study(name, dims, coords, fixed=None, short=None, extra_coords=None):
    """A synthetic study dataset: dims/coords the parameter dims; fixed(index) -> True
    where the structure is fixed (NaN motions); short(index) -> True where the case's
    record ends at 0.8 T_END (NaN padded)."""
    shape = tuple(len(coords[d]) for d in dims)
    t = np.arange(0.0, T_END + DT / 2, DT)
    n = int(np.prod(shape))
    rng = np.random.default_rng(1)
    idx = list(np.ndindex(*shape))
    nan_motion = np.array([bool(fixed and fixed(i)) for i in idx]).reshape(shape)
    padded = np.array([bool(short and short(i)) for i in idx]).reshape(shape)
    w = 2 * np.pi * t
    elev = 0.04 * np.sin(w[None, :, None] - np.arange(5)[None, None, :]) * np.ones((n, 1, 1))
    motion = np.stack([0.03 * np.sin(w + k) * np.ones((n, 1)) for k in range(3)])  # sway, heave, roll
    press = 1000.0 * 9.81 * 0.1 + 300 * np.sin(w[None, :, None] + np.arange(6)) * np.ones((n, 1, 1))
    tension = 50 + 5 * np.sin(w[None, :, None] + np.arange(2)) * np.ones((n, 1, 1))
    elev, press, tension = (a.reshape(shape + a.shape[1:]) for a in (elev, press, tension))
    motion = motion.reshape((3,) + shape + (len(t),))
    motion[:, nan_motion] = np.nan
    cut = t > 0.8 * T_END
    for a in (elev, press, tension):
        a[padded] = np.where(cut[:, None], np.nan, a[padded])
    motion[:, padded] = np.where(cut, np.nan, motion[:, padded])
    ds = xr.Dataset(coords={**{d: (d, np.asarray(coords[d])) for d in dims}, "time": ("time", t, {"units": "s"}),
                            "gauge": GAUGES, "probe": PROBES, "line": LINES})
    for k, v in (extra_coords or {}).items():
        ds = ds.assign_coords({k: (dims, np.asarray(v), {"units": "m" if k != "wave_period" else "s"})})
    P = list(dims)
    names = np.array([f"{name}_{'_'.join(str(j) for j in i)}" for i in idx]).reshape(shape)
    ds["case"] = (P, names, {"units": "1", "long_name": "case name"})
    for v, (u, typical) in SCALARS.items():
        a = np.full(shape, typical) * (1 + 0.1 * rng.standard_normal(shape))
        if v in MOTION_SCALARS:
            a[nan_motion] = np.nan
        ds[v] = (P, a, {"units": u, "long_name": v})
    ds["tension_max"] = (P + ["line"], np.full(shape + (2,), 60.0), {"units": "N/m", "long_name": "t"})
    ds["tension_mean"] = (P + ["line"], np.full(shape + (2,), 50.0), {"units": "N/m", "long_name": "t"})
    ds["window_start"] = (P, np.full(shape, 4.0), {"units": "s", "long_name": "steady window start"})
    ds["window_end"] = (P, np.where(padded, 0.8 * T_END, T_END), {"units": "s", "long_name": "end"})
    ds["spacing_warning"] = (P, np.full(shape, "", dtype=object), {"units": "1", "long_name": "warning"})
    ds["elevation"] = (P + ["time", "gauge"], elev, {"units": "m", "long_name": "surface elevation"})
    ds["gauge_x"] = (P + ["gauge"], np.broadcast_to([1.0, 1.5, 2.0, 4.0, 4.5], shape + (5,)).copy(),
                     {"units": "m", "long_name": "gauge x"})
    for k, (v, u) in enumerate((("sway", "m"), ("heave", "m"), ("roll", "rad"))):
        ds[v] = (P + ["time"], motion[k], {"units": u, "long_name": v})
    ds["line_tension"] = (P + ["time", "line"], tension, {"units": "N/m", "long_name": "line tension"})
    ds["pressure"] = (P + ["time", "probe"], press, {"units": "Pa", "long_name": "pressure"})
    lf, dx, xc, top, bottom = 0.63, 0.02, 2.95, 0.60, 0.45
    px = np.array([-lf / 4, 0, lf / 4] * 2) + xc
    py = np.array([top + dx] * 3 + [bottom - dx] * 3)
    ds["probe_x"] = (P + ["probe"], np.broadcast_to(px, shape + (6,)).copy(), {"units": "m", "long_name": "x"})
    ds["probe_y"] = (P + ["probe"], np.broadcast_to(py, shape + (6,)).copy(), {"units": "m", "long_name": "y"})
    ds.attrs.update(study=name, profile="test", dx_m=dx, wave_height_m=0.08, depth_m=0.6, wave_period_s=1.0,
                    git_commit="0123456789abcdef", git_dirty=0, sphtank_version="0", created="now")
    return ds


@pytest.fixture
def immersion():
    return make_study("immersion", ("d1", "structure"),
                      {"d1": [-0.02, 0.0, 0.02, 0.05, 0.10, 0.15], "structure": ["floating", "fixed"]},
                      fixed=lambda i: i[1] == 1, short=lambda i: i[0] == 2)


@pytest.fixture
def length():
    r = [0.09, 0.26, 0.38, 0.41, 0.50, 0.52, 0.63]
    return make_study("length", ("relative_length",), {"relative_length": r}, short=lambda i: i[0] == 0,
                      extra_coords={"body_length": [0.40, 0.40, 0.58, 0.63, 0.77, 0.80, 0.63],
                                    "wave_period": [2.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.8],
                                    "wavelength": [4.362, 1.538, 1.538, 1.538, 1.538, 1.538, 0.998]})


@pytest.fixture
def density():
    return make_study("density", ("density",), {"density": [400.0, 550.0, 700.0]}, short=lambda i: i[0] == 1)


def write_fields(path, n_snap=5, times0=10.0):
    """A small fields.nc: a fluid lattice, a bed of wall particles and a body near the
    surface, n_snap snapshots, the last four at t0 + k T/4."""
    gx, gy = np.meshgrid(np.arange(1.5, 4.5, 0.04), np.arange(0.02, 0.6, 0.04))
    fx, fy = gx.ravel(), gy.ravel()
    outside = ~((np.abs(fx - 2.95) < 0.315) & (fy > 0.45))
    fx, fy = fx[outside], fy[outside]
    bx, by = np.meshgrid(np.arange(2.65, 3.26, 0.04), np.arange(0.46, 0.6, 0.04))
    wx = np.arange(1.5, 4.5, 0.04)
    x = np.concatenate([fx, bx.ravel(), wx])
    y = np.concatenate([fy, by.ravel(), np.full(wx.size, -0.02)])
    kind = np.concatenate([np.full(fx.size, FLUID), np.full(bx.size, BODY), np.full(wx.size, WALL)])
    times = np.concatenate([[0.0], times0 + 0.25 * np.arange(4)])[-n_snap:]
    s = len(times)
    ph = 2 * np.pi * times[:, None]
    data = {"x": x + 0.01 * np.sin(ph), "y": np.broadcast_to(y, (s, x.size)),
            "vx": 0.2 * np.cos(ph - x), "vy": 0.1 * np.sin(ph - x),
            "rho": np.full((s, x.size), 1000.0), "p": 9810.0 * (0.6 - y) + 100 * np.sin(ph - x)}
    ds = xr.Dataset({k: (("snapshot", "particle"), np.asarray(v, dtype=np.float32)) for k, v in data.items()},
                    coords={"time": ("snapshot", times, {"units": "s"}), "particle": np.arange(x.size)})
    ds["kind"] = ("particle", kind.astype(np.int8))
    ds.to_netcdf(path)
    return str(path)


def check_png(path):
    from conftest import assert_figure

    assert_figure(path)


@pytest.mark.parametrize("name,study", [
    ("fig10_immersion_elevations", "immersion"), ("fig11_immersion_motions", "immersion"),
    ("fig12_length_reflection_transmission", "length"), ("fig14_density_elevations", "density"),
    ("fig15_density_motions", "density"), ("fig17_pressure_series", "density")])
def test_series_figures_write_png(name, study, tmp_path, request):
    ds = request.getfixturevalue(study)
    mod = importlib.import_module(f"sphtank.reproduction.figures.{name}")
    out = mod.figure(ds, tmp_path / f"{name}.png")
    check_png(out)


@pytest.mark.parametrize("name", ["fig10_immersion_elevations", "fig11_immersion_motions"])
def test_fixed_structure_nan_motions(name, immersion, tmp_path):
    mod = importlib.import_module(f"sphtank.reproduction.figures.{name}")
    check_png(mod.figure(immersion, tmp_path / "fixed.png", structure="fixed"))


def test_all_nan_series_and_windows(density, tmp_path):
    """A study whose series and windows are all NaN (failed runs) still gives figures."""
    ds = density.copy()
    for v in ("elevation", "sway", "heave", "roll", "pressure", "window_start", "window_end",
              "sway_max", "sway_min", "roll_max", "roll_min", "heave_trough_crest", "heave_trough_trough"):
        ds[v] = ds[v] * np.nan
    for name in ("fig14_density_elevations", "fig15_density_motions", "fig17_pressure_series"):
        mod = importlib.import_module(f"sphtank.reproduction.figures.{name}")
        check_png(mod.figure(ds, tmp_path / f"{name}.png"))


def test_fig13_velocity_fields(length, tmp_path):
    from sphtank.reproduction.figures.fig13_velocity_fields import figure

    cases = [str(c) for c in length["case"].values]
    fields = {cases[0]: write_fields(tmp_path / "a.nc"), cases[3]: write_fields(tmp_path / "b.nc", n_snap=1)}
    # the lf/L = 0.63 case has no fields.nc: its row says so
    check_png(figure(length, fields, tmp_path / "fig13.png"))


def test_fig16_pressure_fields(density, tmp_path):
    from sphtank.reproduction.figures.fig16_pressure_fields import figure

    cases = {float(r): str(c) for r, c in zip(density["density"].values, density["case"].values)}
    fields = {cases[700.0]: write_fields(tmp_path / "a.nc"), cases[400.0]: write_fields(tmp_path / "b.nc", 4)}
    check_png(figure(density, fields, tmp_path / "fig16.png"))
    check_png(figure(density, {}, tmp_path / "fig16_empty.png"))


def test_grid_velocity_uniform_field_and_empty_cells():
    rng = np.random.default_rng(0)
    x = rng.uniform(0.0, 0.1, 400)
    y = rng.uniform(0.0, 0.05, 400)
    keep = ~((x > 0.05) & (x < 0.075))  # one empty column of cells: 0.05 <= x < 0.075
    x, y = x[keep], y[keep]
    xc, yc, gvx, gvy = grid_velocity(x, y, np.full(x.size, 0.3), np.full(x.size, -0.1),
                                     cell=0.025, bounds=(0.0, 0.1, 0.0, 0.075))
    assert xc.shape == (4,) and yc.shape == (3,) and gvx.shape == (3, 4)
    np.testing.assert_allclose(xc, [0.0125, 0.0375, 0.0625, 0.0875])
    occupied = np.isfinite(gvx)
    np.testing.assert_allclose(gvx[occupied], 0.3)
    np.testing.assert_allclose(gvy[occupied], -0.1)
    assert np.isnan(gvx[:, 2]).all() and np.isnan(gvy[:, 2]).all()  # the empty column
    assert np.isnan(gvx[2]).all()  # no particle above y = 0.05
    assert occupied[:2, [0, 1, 3]].all()


def test_grid_velocity_bin_mean_and_outside_particles():
    x = np.array([0.01, 0.02, 0.03, 0.5])
    y = np.array([0.01, 0.01, 0.01, 0.01])
    xc, yc, gvx, gvy = grid_velocity(x, y, [1.0, 3.0, 5.0, 100.0], [0.0, 0.0, 2.0, 100.0],
                                     cell=0.025, bounds=(0.0, 0.05, 0.0, 0.025))
    np.testing.assert_allclose(gvx[0], [2.0, 5.0])  # mean of the two in the first cell
    np.testing.assert_allclose(gvy[0], [0.0, 2.0])  # the particle at x = 0.5 is outside


def test_study_source_line(density):
    line = study_style.study_source_line(density.isel(density=[0, 2]), "extra")
    assert "study density (profile test)" in line and "dx = 0.02 m" in line
    assert "run commit 0123456789" in line and "figure commit feedbeef00" in line
    assert "density_0, density_2" in line and "density_1" not in line and line.endswith("; extra")
