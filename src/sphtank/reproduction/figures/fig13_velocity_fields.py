"""Fig. 13 analogue: velocity fields around the moored floating body at four phases of one
wave period for lf/L = 0.09, 0.41 and 0.63, the fluid particle velocities mapped onto a
fixed 0.025 m x 0.025 m grid (as the paper does)."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sphtank.solver.kinds import BODY, FLUID, WALL  # noqa: E402
from sphtank.reproduction.figures.fig12_length_reflection_transmission import NAMED, named_indices  # noqa: E402
from sphtank.reproduction.figures.study_style import colorbar_or_blank, finish_study, frame_window, last_snapshots, note_empty, read_fields

CELL = 0.025       # m: grid cell of the paper's velocity maps
HALF_WINDOW = 1.2  # m: x-window half width around the body centre
ARROW_EVERY = 2    # an arrow at every second cell in x and y


def grid_velocity(x, y, vx, vy, cell=CELL, bounds=None):
    """Bin means of the particle velocities on a fixed grid of square cells.

    bounds = (x_min, x_max, y_min, y_max) m (the particles' extent when None); particles
    outside are ignored.  Returns (xc, yc, gvx, gvy): cell centres (nx,), (ny,) m and the
    mean velocities (ny, nx) m/s, NaN in cells that hold no particle."""
    x, y = np.asarray(x, dtype=float).ravel(), np.asarray(y, dtype=float).ravel()
    vx, vy = np.asarray(vx, dtype=float).ravel(), np.asarray(vy, dtype=float).ravel()
    if bounds is None:
        bounds = (x.min(), x.max() + 1e-9, y.min(), y.max() + 1e-9) if x.size else (0.0, cell, 0.0, cell)
    x0, x1, y0, y1 = (float(b) for b in bounds)
    nx = max(1, int(np.ceil((x1 - x0) / cell - 1e-9)))
    ny = max(1, int(np.ceil((y1 - y0) / cell - 1e-9)))
    ix = np.floor((x - x0) / cell).astype(np.int64)
    iy = np.floor((y - y0) / cell).astype(np.int64)
    keep = (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1) & np.isfinite(vx) & np.isfinite(vy)
    ix, iy = np.clip(ix[keep], 0, nx - 1), np.clip(iy[keep], 0, ny - 1)
    flat = iy * nx + ix
    count = np.bincount(flat, minlength=nx * ny).astype(float)
    with np.errstate(invalid="ignore", divide="ignore"):
        gvx = np.bincount(flat, weights=vx[keep], minlength=nx * ny) / count
        gvy = np.bincount(flat, weights=vy[keep], minlength=nx * ny) / count
    gvx[count == 0] = np.nan
    gvy[count == 0] = np.nan
    xc = x0 + cell * (np.arange(nx) + 0.5)
    yc = y0 + cell * (np.arange(ny) + 0.5)
    return xc, yc, gvx.reshape(ny, nx), gvy.reshape(ny, nx)


def _row_grids(f):
    """Grids of one case's last four snapshots in an x-window around the body:
    [(k, time, xc, yc, gvx, gvy, body_xy, wall_xy)], and the window (x0, x1, y0, y1)."""
    kind = np.asarray(f["kind"].values)
    fluid, body, wall = kind == FLUID, kind >= BODY, kind == WALL
    snaps = last_snapshots(f)
    x_all, y_all = np.asarray(f["x"].values, dtype=float), np.asarray(f["y"].values, dtype=float)
    s0 = snaps[0]
    cx = float(np.nanmean(x_all[s0, body])) if body.any() else float(np.nanmean(x_all[s0, fluid]))
    x0, x1 = cx - HALF_WINDOW, cx + HALF_WINDOW
    inx = (x_all[snaps] >= x0) & (x_all[snaps] <= x1) & fluid
    ys = y_all[snaps][inx]
    y0 = float(np.floor(np.nanmin(ys) / CELL) * CELL) if ys.size else 0.0
    y1 = float(np.nanmax(ys)) + CELL if ys.size else y0 + 1.0
    out = []
    for k, s in enumerate(snaps):
        x, y = x_all[s], y_all[s]
        grid = grid_velocity(x[fluid], y[fluid], f["vx"].values[s, fluid], f["vy"].values[s, fluid],
                             CELL, (x0, x1, y0, y1))
        near = (x >= x0) & (x <= x1)
        out.append((k, float(f["time"].values[s]), *grid, (x[body], y[body]), (x[wall & near], y[wall & near])))
    return out, (x0, x1, y0, y1)


def figure(length, fields, path):
    """Velocity magnitude (m/s, colour) and direction (arrows) on the 0.025 m grid, body
    particles in black, walls in grey; rows the cases nearest lf/L = 0.09, 0.41, 0.63,
    columns the snapshots t0 + k T/4.  fields: {case name: fields.nc path}.  Returns the path."""
    idx = named_indices(length, NAMED)
    r = np.asarray(length["relative_length"].values, dtype=float)
    rows = []
    for i in idx:
        case = str(length["case"].values[i])
        f = read_fields(fields.get(case))
        grids, win = _row_grids(f) if f is not None and f.sizes.get("snapshot", 0) else (None, None)
        T = float(length["wave_period"].values[i]) if "wave_period" in length.coords else float("nan")
        lf = float(length["body_length"].values[i]) if "body_length" in length.coords else float("nan")
        rows.append((i, case, T, lf, grids, win))
    mags = [np.hypot(g[4], g[5]) for row in rows if row[4] for g in row[4]]
    finite = np.concatenate([m[np.isfinite(m)] for m in mags]) if mags else np.array([])
    vmax = float(np.percentile(finite, 99)) if finite.size else 1.0
    vmax = vmax if vmax > 0 else 1.0

    aspects = [(w[3] - w[2]) / (w[1] - w[0]) for *_, w in rows if w is not None]
    panel_h = 3.7 * (max(aspects) if aspects else 0.3)
    fig = plt.figure(figsize=(16, (panel_h + 0.7) * len(rows) + 1.3))
    gs = fig.add_gridspec(len(rows), 5, width_ratios=[1, 1, 1, 1, 0.04])
    mappable = None
    for ri, (i, case, T, lf, grids, win) in enumerate(rows):
        for k in range(4):
            ax = fig.add_subplot(gs[ri, k])
            ax.set_title(f"lf/L = {r[i]:.2f} (lf {lf:.2f} m, T {T:g} s), t0 + {k}T/4", fontsize=8)
            if k == 0:
                ax.set_ylabel("y (m)")
            if ri == len(rows) - 1:
                ax.set_xlabel("x (m)")
            if not grids or k >= len(grids):
                note_empty(ax, f"no snapshot in fields.nc of {case}" if grids else f"no fields.nc for {case}")
                continue
            _, t, xc, yc, gvx, gvy, (bx, by), (wx, wy) = grids[k]
            ax.set_title(ax.get_title() + f" = {t:.2f} s", fontsize=8)
            mag = np.ma.masked_invalid(np.hypot(gvx, gvy))
            xe = np.append(xc - CELL / 2, xc[-1] + CELL / 2)
            ye = np.append(yc - CELL / 2, yc[-1] + CELL / 2)
            mappable = ax.pcolormesh(xe, ye, mag, cmap="viridis", vmin=0.0, vmax=vmax, shading="flat")
            s = ARROW_EVERY
            ax.quiver(xc[::s], yc[::s], gvx[::s, ::s], gvy[::s, ::s], angles="xy", scale_units="xy",
                      scale=vmax / (1.5 * s * CELL), width=0.0015, color="white")
            ax.scatter(wx, wy, s=0.5, c="0.6", lw=0)
            ax.scatter(bx, by, s=0.8, c="k", lw=0)
            frame_window(ax, win)
    cax = fig.add_subplot(gs[:, 4])
    colorbar_or_blank(fig, cax, mappable, "|v| (m/s), cell mean of fluid particles")
    fig.suptitle(f"Ren et al. Fig. 13: velocity fields at four phases of one period, "
                 f"{CELL:g} m x {CELL:g} m grid (d1 = 10 cm, 700 kg/m3, "
                 f"H = {length.attrs.get('wave_height_m', '?')} m)", fontsize=10)
    shown = length.isel(relative_length=idx)
    what = (f"x-window body centre +- {HALF_WINDOW:g} m; empty cells blank; arrows every {ARROW_EVERY} cells; "
            "the paper prints no numbers for Fig. 13; paper: Ren et al., Fig. 13")
    return finish_study(fig, shown, what, path)
