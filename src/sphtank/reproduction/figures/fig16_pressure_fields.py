"""Fig. 16 analogue: pressure field and particle distribution around the moored floating
body at four phases of one wave period, 700 kg/m3 (left) and 400 kg/m3 (right)."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sphtank.solver.kinds import BODY, FLUID, WALL  # noqa: E402
from sphtank.reproduction.figures.study_style import colorbar_or_blank, finish_study, frame_window, last_snapshots, note_empty, read_fields

DENSITIES = (700.0, 400.0)  # kg/m3: left and right column, as in the paper
HALF_WINDOW = 1.2           # m: x-window half width around the body centre
PANEL_WIDTH = 6.5           # in


def _window(f):
    """(x0, x1, y0, y1) m around the body of the first of the last four snapshots."""
    kind = np.asarray(f["kind"].values)
    snaps = last_snapshots(f)
    x, y = np.asarray(f["x"].values[snaps], dtype=float), np.asarray(f["y"].values[snaps], dtype=float)
    body, fluid = kind >= BODY, kind == FLUID
    cx = float(np.nanmean(x[0, body])) if body.any() else float(np.nanmean(x[0, fluid]))
    x0, x1 = cx - HALF_WINDOW, cx + HALF_WINDOW
    near = (x >= x0) & (x <= x1) & (fluid | body)
    ys = y[near]
    return (x0, x1, float(np.nanmin(ys)) - 0.03, float(np.nanmax(ys)) + 0.03) if ys.size else (x0, x1, 0.0, 1.0)


def _particle_noise(f, win, density):
    """field_pressure_noise over the figure's snapshots and x-window, bins of 2h (Pa)."""
    from sphtank.analysis.noise import field_pressure_noise

    snaps = last_snapshots(f)
    kind = np.asarray(f["kind"].values)
    fluid = kind == FLUID
    h = float(f.attrs.get("h_m", 1.5 * float(density.attrs.get("dx_m", 0.01))))  # the run's own h
    period = float(density.attrs.get("wave_period_s", 1.0))
    depth = float(density.attrs.get("depth_m", 0.6))
    if len(snaps) < 3:
        return float("nan")
    r, _ = field_pressure_noise(f["time"].values[snaps], [f["x"].values[s][fluid] for s in snaps],
                                [f["y"].values[s][fluid] for s in snaps], [f["p"].values[s][fluid] for s in snaps],
                                period, depth, 1000.0, 9.81, 2.0 * h, window=win[:2])
    return r


def figure(density, fields, path):
    """Fluid particles coloured by pressure p (Pa, one colour scale), body and wall
    particles grey; columns 700 and 400 kg/m3, rows the snapshots t0 + k T/4, each column
    in an x-window around its body.  fields: {case name: fields.nc path}.  Returns the path."""
    rhos = np.asarray(density["density"].values, dtype=float)
    dx = float(density.attrs.get("dx_m", 0.01))
    cols = []
    for rho in DENSITIES:
        hit = np.flatnonzero(np.isclose(rhos, rho))
        case = str(density["case"].values[hit[0]]) if hit.size else None
        f = read_fields(fields.get(case)) if case else None
        ok = f is not None and f.sizes.get("snapshot", 0) > 0
        cols.append((rho, case, f if ok else None, _window(f) if ok else None))
    p_in = []
    for rho, case, f, win in cols:
        if f is None:
            continue
        kind = np.asarray(f["kind"].values)
        for s in last_snapshots(f):
            x, p = f["x"].values[s], f["p"].values[s]
            sel = (kind == FLUID) & (x >= win[0]) & (x <= win[1]) & np.isfinite(p)
            p_in.append(np.asarray(p[sel], dtype=float))
    allp = np.concatenate(p_in) if p_in else np.array([])
    vmin, vmax = (np.percentile(allp, [1, 99]) if allp.size else (0.0, 1.0))
    vmax = vmax if vmax > vmin else vmin + 1.0

    fig = plt.figure(figsize=(2 * PANEL_WIDTH + 1.0, 10))
    gs = fig.add_gridspec(4, 3, width_ratios=[1, 1, 0.03])
    mappable = None
    for c, (rho, case, f, win) in enumerate(cols):
        snaps = last_snapshots(f) if f is not None else []
        size = (dx * 72.0 * PANEL_WIDTH / (2 * HALF_WINDOW)) ** 2
        for k in range(4):
            ax = fig.add_subplot(gs[k, c])
            title = f"{rho:g} kg/m3, t0 + {k}T/4"
            if k == 3:
                ax.set_xlabel("x (m)")
            if c == 0:
                ax.set_ylabel("y (m)")
            if f is None or k >= len(snaps):
                ax.set_title(title, fontsize=9)
                note_empty(ax, f"no fields.nc for {case}" if f is None else "no snapshot")
                continue
            s = snaps[k]
            kind = np.asarray(f["kind"].values)
            x, y, p = f["x"].values[s], f["y"].values[s], f["p"].values[s]
            near = (x >= win[0] - 0.05) & (x <= win[1] + 0.05)
            solid = near & ((kind == WALL) | (kind >= BODY))
            fluid = near & (kind == FLUID)
            ax.scatter(x[solid], y[solid], s=size, c="0.55", lw=0, rasterized=True)
            mappable = ax.scatter(x[fluid], y[fluid], s=size, c=p[fluid], cmap="jet", vmin=vmin, vmax=vmax,
                                  lw=0, rasterized=True)
            ax.set_title(title + f" = {float(f['time'].values[s]):.2f} s", fontsize=9)
            frame_window(ax, win)
    cax = fig.add_subplot(gs[:, 2])
    colorbar_or_blank(fig, cax, mappable, "p (Pa), fluid particles")
    fig.suptitle("Ren et al. Fig. 16: pressure field and particles at four phases of one period "
                 "(left 700 kg/m3, right 400 kg/m3; body and walls grey)", fontsize=10)
    shown = density.isel(density=[int(np.flatnonzero(np.isclose(rhos, r))[0]) for r in DENSITIES
                                  if np.isclose(rhos, r).any()])
    noise = []
    for rho, case, f, win in cols:
        if f is not None:
            r = _particle_noise(f, win, density)
            noise.append(f"{rho:g} kg/m3 {r:.0f} Pa" if np.isfinite(r) else f"{rho:g} kg/m3 n/a")
    what = (f"x-window body centre +- {HALF_WINDOW:g} m; colours 1-99 percentile of p; "
            f"particle noise (rms of p about a field smooth in bins of 2h and in time, "
            f"analysis.noise.field_pressure_noise): {', '.join(noise) or 'n/a'}; "
            "the paper prints no numbers for Fig. 16; paper: Ren et al., Fig. 16")
    return finish_study(fig, shown, what, path)
