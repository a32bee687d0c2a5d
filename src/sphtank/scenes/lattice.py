"""The lattice of a scene's particles: water at hydrostatic density, layers of boundary
particles on the bed and walls (two, more where the kernel support 2h reaches past them),
the paddle and the bodies, as blocks of arrays by role (solver.fill gives them their kinds);
and what a scene would cost, from its geometry alone (estimate)."""
from __future__ import annotations

import math

import numpy as np

from sphtank.scenes import geometry
from sphtank.scenes.load import Scene
from sphtank.scenes.moorings import spring_step_bounds
from sphtank.theory.eos import hydrostatic_density

WALL_LAYERS = 2  # the paper's (h = 1.5 dx); wall_layers() adds layers for wider kernels


def wall_layers(numerics) -> int:
    """Layers of boundary particles on walls, paddle and bodies (method.md 4).

    The first fluid row rests dx/2 off the wall line and layer k lies (k - 1/2) dx
    behind it, k dx from that row; the layers that row's support 2h reaches are those
    with k dx < 2h.  Two for h/dx <= 1.5 (the paper's), three up to 2.0, four up to 2.5:
    with only two at h = 2 dx the wall lacks a third of the density sum it needs, and
    still water sinks through the bed at 0.16 s.
    """
    return max(WALL_LAYERS, math.ceil(2.0 * numerics.h_over_dx - 1e-9) - 1)


def paddle_reach(scene: Scene) -> float:
    """How far the paddle face goes behind its rest position at the still water level, m
    (checks.paddle_reach); 0 without a wavemaker."""
    from sphtank.scenes.checks import paddle_reach as reach

    if scene.wavemaker is None:
        return 0.0
    return reach(scene.source["wavemaker"], scene.water.depth)


def paddle_closes_tank(scene: Scene) -> bool:
    """A paddle with less room behind it than its travel and 3 dx (wavemaker.x < 3 dx +
    paddle_reach) stands at the tank's left end: the left wall is left out, the paddle's
    layers close the tank (below a flap's hinge its fixed part), and the bed reaches back
    under the paddle's rearmost position (bed_start)."""
    wm = scene.wavemaker
    return wm is not None and wm.x < 3.0 * scene.numerics.dx + paddle_reach(scene)


def rearmost_x(scene: Scene) -> float:
    """The smallest x a boundary particle can reach, m: the bed's start (bed_start), or
    for a paddle at the tank's end its outer layer at the top of its backward travel if
    that lies further back (a flap's top goes back (H_tank - b)/(d - b) times as far as its
    face at the still water level)."""
    n = scene.numerics
    x = bed_start(scene)
    if paddle_closes_tank(scene):
        wm, reach = scene.wavemaker, paddle_reach(scene)
        if wm.type == "flap":
            reach *= (scene.tank.height - wm.hinge_height) / (scene.water.depth - wm.hinge_height)
        x = min(x, wm.x - wall_layers(n) * n.dx - reach)
    return x


def bed_start(scene: Scene) -> float:
    """The x where the bed's layers begin, m: under the left wall (-layers dx), or for a
    paddle at the tank's end a whole number of dx further back, past its rearmost layer
    by dx (a retracting piston keeps the bed under it)."""
    n = scene.numerics
    x = -wall_layers(n) * n.dx
    if paddle_closes_tank(scene):
        need = scene.wavemaker.x - wall_layers(n) * n.dx - paddle_reach(scene) - n.dx
        if scene.wavemaker.type == "flap":  # below the hinge the flap does not move
            need = scene.wavemaker.x - (wall_layers(n) + 1) * n.dx
        x -= max(0, math.ceil((x - need) / n.dx - 1e-9)) * n.dx
    return x


def lattice(x_min, x_max, y_min, y_max, dx):
    """Cell-centred square lattice filling [x_min, x_max] x [y_min, y_max] (m)."""
    nx = int(round((x_max - x_min) / dx))
    ny = int(round((y_max - y_min) / dx))
    xs = x_min + (np.arange(nx) + 0.5) * dx
    ys = y_min + (np.arange(ny) + 0.5) * dx
    gx, gy = np.meshgrid(xs, ys, indexing="xy")
    return gx.ravel(), gy.ravel()


def lattice_mass(scene: Scene, rho):
    """Mass of fluid, wall and paddle particles of initial density rho, kg per m of width:
    rho dx^2 (numerics.particle_mass = hydrostatic: each particle's volume m/rho is its
    lattice cell, so the initial state is the compressed column at rest) or rho0 dx^2
    (reference, SPHysics: volumes up to rho0 g d / c0^2 short of dx^2 at the bed, and the
    column settles with pressures about 2 % above hydrostatic; docs/validation.md)."""
    dx2 = scene.numerics.dx**2
    if scene.numerics.particle_mass == "hydrostatic":
        return np.asarray(rho, dtype=float) * dx2
    return np.full(np.shape(rho), scene.fluid.reference_density * dx2)


def fluid_block(scene: Scene):
    """Fluid particles of the filled region, hydrostatic density (method.md 2.6), m from
    lattice_mass times each particle's cell area over dx^2 (1 on the plain lattice; with
    body_particles = outline the lattice is fitted to the bodies, fit_to_bodies)."""
    w, f, n = scene.water, scene.fluid, scene.numerics
    x, y = lattice(w.x_min, w.x_max, 0.0, w.depth, n.dx)
    cell = np.ones(x.size)
    if scene.bodies and n.body_particles == "outline":
        x, y, cell = fit_to_bodies(scene, x, y)
    rho = hydrostatic_density(w.depth - y, f.reference_density, scene.eos_b, f.gamma, f.gravity)
    return dict(x=x, y=y, rho=rho, mass=lattice_mass(scene, rho) * cell)


FIT_BAND = 8  # lattice spacings over which fit_to_bodies blends its shift of columns back to zero


def _fit_map(src, dst, dx):
    """The piecewise-linear map through knots src -> dst (increasing), identity outside; and
    the cell length (m) it gives each point p: map(p + dx/2) - map(p - dx/2)."""
    def f(p):
        return np.interp(p, src, dst, left=np.nan, right=np.nan)

    def apply(p):
        q = f(p)
        return np.where(np.isnan(q), p, q)

    return apply, lambda p: apply(p + 0.5 * dx) - apply(p - 0.5 * dx)


def _vertical_extent(v, x):
    """The lowest and highest crossing of each vertical line x with the polygon v's edges
    (nan where the line misses it), m, and 1/cos of the slope of the edge crossed there."""
    lo = np.full(np.shape(x), np.inf)
    hi = np.full(np.shape(x), -np.inf)
    sec_lo = np.ones(np.shape(x))
    sec_hi = np.ones(np.shape(x))
    for i in range(len(v)):
        (x1, y1), (x2, y2) = v[i], v[(i + 1) % len(v)]
        if x1 == x2:
            continue
        t = (x - x1) / (x2 - x1)
        on = (t >= 0.0) & (t <= 1.0)
        yc = y1 + np.clip(t, 0.0, 1.0) * (y2 - y1)
        sec = math.hypot(x2 - x1, y2 - y1) / abs(x2 - x1)
        lower, higher = on & (yc < lo), on & (yc > hi)
        lo, sec_lo = np.where(lower, yc, lo), np.where(lower, sec, sec_lo)
        hi, sec_hi = np.where(higher, yc, hi), np.where(higher, sec, sec_hi)
    miss = ~np.isfinite(lo)
    return np.where(miss, np.nan, lo), np.where(miss, np.nan, hi), sec_lo, sec_hi


# fit_to_bodies fits the rows under (over) an edge no steeper than this (1/cos of its slope, 45 deg)
FIT_STEEPEST = math.sqrt(2.0)


def fit_to_bodies(scene: Scene, x, y):
    """The fluid lattice (x, y, m) fitted to the bodies' outlines (method.md 4.1-4.3): a lattice
    cleared to dx/2 off an outline leaves the first row anywhere from dx/2 to 3 dx/2 off it
    (a gap the body falls into at the start).  The columns are moved so that one lies dx/2
    beyond each body's leftmost and rightmost point, spaced evenly between those two and
    blended back to the lattice over FIT_BAND spacings outside (each moves less than dx/2,
    a spacing changes by at most 1/(2 FIT_BAND)); in each column that passes under (over) a
    body where its outline slopes by 45 deg or less (FIT_STEEPEST) the rows from the bed's
    first row (the water's top row) to the row nearest the point dx/2 off the outline below
    (above) it are spaced evenly, that row on that point.  A body whose
    blend band would overlap an earlier one's keeps the lattice's columns, a column that
    passes under or over two bodies its rows.  Returns x, y (m) and each particle's cell
    area over dx^2."""
    dx, w = scene.numerics.dx, scene.water
    outlines = sorted((represented_outline(scene, k) for k in range(len(scene.bodies))),
                      key=lambda v: float(v[:, 0].min()))
    # columns: knots (lattice column -> where it goes) for each body in turn
    src, dst = [], []
    col = lambda p: w.x_min + (np.round((p - w.x_min) / dx - 0.5) + 0.5) * dx  # noqa: E731 (nearest column)
    for v in outlines:
        left, right = float(v[:, 0].min()) - 0.5 * dx, float(v[:, 0].max()) + 0.5 * dx
        cl, cr = col(left), col(right)
        knots = [cl - FIT_BAND * dx, cl, cr, cr + FIT_BAND * dx]
        goes = [cl - FIT_BAND * dx, left, right, cr + FIT_BAND * dx]
        if cr <= cl or (src and knots[0] < src[-1] - 1e-12):
            continue
        src += knots
        dst += goes
    cell_x = np.ones(x.size)
    if src:
        apply, length = _fit_map(np.array(src), np.array(dst), dx)
        cell_x = length(x) / dx
        x = apply(x)
    # rows: in each column under (over) a body, even spacing from the bed's first row (the
    # top row) to the row dx/2 below (above) the body
    cell_y = np.ones(x.size)
    y = np.array(y, dtype=float)
    top = (round(w.depth / dx) - 0.5) * dx
    extents = [_vertical_extent(v, x) for v in outlines]
    crossed = sum(np.isfinite(e[0]).astype(int) for e in extents)  # bodies over each column
    for lo, hi, sec_lo, sec_hi in extents:
        for is_under in (True, False):
            edge, sec = (lo, sec_lo) if is_under else (hi, sec_hi)
            target = edge - 0.5 * dx * sec if is_under else edge + 0.5 * dx * sec
            end = 0.5 * dx if is_under else top
            fits = (np.isfinite(edge) & (sec <= FIT_STEEPEST) & (crossed == 1)
                    & ((target - end >= dx) if is_under else (end - target >= dx)))
            if not fits.any():
                continue
            # the lattice row nearest the target, and the rows between it and the end
            row = (np.round(target / dx - 0.5) + 0.5) * dx
            between = fits & ((y >= end - 1e-12) & (y <= row + 1e-12) if is_under
                              else (y >= row - 1e-12) & (y <= end + 1e-12))
            scale = (target - end) / (row - end)  # > 0: row and target are on the same side of end
            y_new = end + (y - end) * scale
            # the two end rows' cells keep their outer half (to the bed or surface, to the outline)
            edge_row = between & ((np.abs(y - end) < 1e-9) | (np.abs(y - row) < 1e-9))
            cell_y = np.where(between, np.where(edge_row, 0.5 * (1.0 + scale), scale), cell_y)
            y = np.where(between, y_new, y)
    return x, y, cell_x * cell_y


def tank_walls(scene: Scene):
    """Two layers (wall_layers) of fixed boundary particles on the bed and both side
    walls, on the fluid lattice continued outwards: the first layer dx/2 outside the wall
    line, each next one dx further out, corners filled (as DualSPHysics lays them out).
    Each has a hydrostatic density where it touches the initial water, and m from
    lattice_mass.

    (A first layer staggered by dx/2 along the wall, so that the fluid rests in its
    hollows, was tried: the fluid then settles by 1-4 mm at the start and still water
    is no calmer; see docs/validation.md.)
    """
    t, n, w, f = scene.tank, scene.numerics, scene.water, scene.fluid
    dx = n.dx
    th = wall_layers(n) * dx
    x0 = bed_start(scene)
    bx, by = lattice(x0, t.length + th, -th, 0.0, dx)  # bed, corners included
    rx, ry = lattice(t.length, t.length + th, 0.0, t.height, dx)
    if paddle_closes_tank(scene):  # the paddle is the tank's left end
        x = np.concatenate([bx, rx])
        y = np.concatenate([by, ry])
    else:
        lx, ly = lattice(-th, 0.0, 0.0, t.height, dx)
        x = np.concatenate([bx, lx, rx])
        y = np.concatenate([by, ly, ry])
    wet = (y < w.depth) & (x > w.x_min - 2 * n.h) & (x < w.x_max + 2 * n.h)
    rho = np.where(wet, hydrostatic_density(np.maximum(w.depth - y, 0.0), f.reference_density,
                                            scene.eos_b, f.gamma, f.gravity), f.reference_density)
    # mirror through the nearest point of the tank's inside (x in [0, L], y >= 0; from the
    # bed's start where the paddle closes the tank): the corner for a corner particle (method.md 5.8)
    gx = 2.0 * (np.clip(x, x0 if paddle_closes_tank(scene) else 0.0, t.length) - x)
    gy = 2.0 * (np.maximum(y, 0.0) - y)
    return dict(x=x, y=y, rho=rho, mass=lattice_mass(scene, rho), ghost_dx=gx, ghost_dy=gy)


def paddle(scene: Scene):
    """Two layers (wall_layers) of moving boundary particles behind the paddle face x_p,
    from the bed up to the wall height: x = x_p - dx/2, x_p - 3 dx/2, ... (method.md 4,
    8); m from lattice_mass."""
    t, n, w, f = scene.tank, scene.numerics, scene.water, scene.fluid
    dx = n.dx
    xp = scene.wavemaker.x
    x, y = lattice(xp - wall_layers(n) * dx, xp, 0.0, t.height, dx)
    rho = np.where(y < w.depth, hydrostatic_density(np.maximum(w.depth - y, 0.0), f.reference_density,
                                                    scene.eos_b, f.gamma, f.gravity), f.reference_density)
    # mirrored through the face x_p (method.md 5.8)
    return dict(x=x, y=y, rho=rho, mass=lattice_mass(scene, rho), ghost_dx=2.0 * (xp - x), ghost_dy=np.zeros(x.size))


def represented_outline(scene: Scene, index: int):
    """The outline a body's particles represent: with numerics.body_particles = lattice a
    rectangle snapped to the faces of the fluid lattice (round(width/dx) by round(height/dx)
    cells, within dx/2 of the given centre), a polygon as given; with outline, the body as
    given.  (n, 2) vertices, m."""
    if scene.numerics.body_particles == "outline":
        return scene.bodies[index].outline()
    return scene.bodies[index].outline(scene.numerics.dx, (scene.water.x_min, 0.0))


def represented_bounds(scene: Scene, index: int):
    """(x_min, x_max, y_min, y_max) of the outline the body's particles represent, m."""
    v = represented_outline(scene, index)
    return float(v[:, 0].min()), float(v[:, 0].max()), float(v[:, 1].min()), float(v[:, 1].max())


def _lattice_near(scene: Scene, v, margin):
    """Points of the fluid lattice (cell centres x_min + (i + 1/2) dx, (j + 1/2) dx) over the
    bounding box of outline v widened by margin."""
    dx, ox = scene.numerics.dx, scene.water.x_min
    i0 = int(np.floor((v[:, 0].min() - margin - ox) / dx))
    i1 = int(np.ceil((v[:, 0].max() + margin - ox) / dx))
    j0 = int(np.floor((v[:, 1].min() - margin) / dx))
    j1 = int(np.ceil((v[:, 1].max() + margin) / dx))
    gi, gj = np.meshgrid(np.arange(i0, i1), np.arange(j0, j1), indexing="xy")
    return ox + (gi.ravel() + 0.5) * dx, (gj.ravel() + 0.5) * dx


def body_particles(scene: Scene, index: int):
    """Two layers (wall_layers) of boundary particles inside a body's represented outline;
    m = rho0 dx^2.  numerics.body_particles = lattice: the points of the fluid lattice
    inside the outline less than wall_layers dx from it (so the fluid meets each face of a
    rectangle dx/2 outside it, as at the walls).  outline: layer k on the outline moved
    (k + 1/2) dx inwards (outline_layers)."""
    dx, f, w = scene.numerics.dx, scene.fluid, scene.water
    v = represented_outline(scene, index)
    if scene.numerics.body_particles == "outline":
        x, y = outline_layers(v, dx, wall_layers(scene.numerics))
    else:
        x, y = _lattice_near(scene, v, 0.0)
        keep = geometry.contains(v, x, y) & (geometry.distance(v, x, y) < wall_layers(scene.numerics) * dx)
        x, y = x[keep], y[keep]
    rho = np.where(y < w.depth, hydrostatic_density(np.maximum(w.depth - y, 0.0), f.reference_density,
                                                    scene.eos_b, f.gamma, f.gravity), f.reference_density)
    cx, cy = geometry.closest_point(v, x, y)  # mirrored through the nearest point of the outline (5.8)
    return dict(x=x, y=y, rho=rho, mass=np.full(x.size, f.reference_density * dx**2),
                ghost_dx=2.0 * (cx - x), ghost_dy=2.0 * (cy - y))


# an outline's vertex turning by more than this (rad) is a corner: the particles of a
# layer are spaced along each run of edges between corners (a rounded corner's chords
# turn by 0.1 rad and are one run with the sides they join)
SHARP_TURN = 0.35


def outline_layers(v, dx, layers):
    """Points on the polygon v moved (k + 1/2) dx inwards, k = 0 .. layers - 1 (each vertex
    along its corner's bisector by the mitre length), each run of edges between corners
    (SHARP_TURN) of each moved polygon cut into floor(length/dx + 1/2) equal pieces by arc
    length (at least one), a point at the start of each: spacing within 10 % of dx along
    runs of 4.5 dx or more.  A point of a moved polygon that lies nearer the outline than
    its layer's depth less dx/4 (a rounded corner of radius below the depth, folded over),
    or within dx/2 of an earlier point of its layer (where the fold's two sides meet), is
    left out.  Returns x, y (m)."""
    v = np.asarray(v, dtype=float)
    if geometry.signed_area(v) < 0.0:
        v = v[::-1]
    xs, ys = [], []
    n = len(v)
    turn = np.empty(n)
    for i in range(n):
        e_in, e_out = v[i] - v[i - 1], v[(i + 1) % n] - v[i]
        turn[i] = abs(math.atan2(e_in[0] * e_out[1] - e_in[1] * e_out[0], float(e_in @ e_out)))
    corners = np.flatnonzero(turn > SHARP_TURN)
    if corners.size == 0:
        corners = np.array([0])
    smooth = corners.size < n
    for k in range(layers):
        d = (k + 0.5) * dx
        moved = np.empty_like(v)
        for i in range(n):
            e_in = v[i] - v[i - 1]
            e_out = v[(i + 1) % n] - v[i]
            n_in = np.array([-e_in[1], e_in[0]]) / np.hypot(*e_in)  # inward for an anticlockwise polygon
            n_out = np.array([-e_out[1], e_out[0]]) / np.hypot(*e_out)
            moved[i] = v[i] + d * (n_in + n_out) / (1.0 + float(n_in @ n_out))
        if not smooth:  # every vertex a corner: each edge its own run
            for i in range(n):
                a, b = moved[i], moved[(i + 1) % n]
                pieces = max(1, int(math.floor(float(np.hypot(*(b - a))) / dx + 0.5 + 1e-9)))
                t = np.arange(pieces) / pieces
                xs.append(a[0] + t * (b[0] - a[0]))
                ys.append(a[1] + t * (b[1] - a[1]))
            continue
        lx, ly = [], []
        for c, start in enumerate(corners):
            end = corners[(c + 1) % corners.size]
            stop = end if end > start else end + n
            run = moved[np.arange(start, stop + 1) % n]
            seg = np.hypot(*np.diff(run, axis=0).T)
            s_at = np.concatenate([[0.0], np.cumsum(seg)])
            pieces = max(1, int(math.floor(float(s_at[-1]) / dx + 0.5 + 1e-9)))
            s_want = s_at[-1] * np.arange(pieces) / pieces
            lx.append(np.interp(s_want, s_at, run[:, 0]))
            ly.append(np.interp(s_want, s_at, run[:, 1]))
        x, y = np.concatenate(lx), np.concatenate(ly)
        keep = geometry.distance(v, x, y) > d - 0.25 * dx
        x, y = x[keep], y[keep]
        close = np.hypot(x[:, None] - x[None, :], y[:, None] - y[None, :]) < 0.5 * dx
        first = ~np.any(np.tril(close, -1), axis=1)  # no earlier point of the layer within dx/2
        xs.append(x[first])
        ys.append(y[first])
    return np.concatenate(xs), np.concatenate(ys)


def _outside_bodies(scene: Scene, x, y):
    """Fluid lattice points outside every body outline and at least dx/2 from it."""
    ok = np.ones(x.size, dtype=bool)
    half = 0.5 * scene.numerics.dx * (1.0 - 1e-9)
    for k in range(len(scene.bodies)):
        v = represented_outline(scene, k)
        near = np.flatnonzero((x > v[:, 0].min() - half) & (x < v[:, 0].max() + half)
                              & (y > v[:, 1].min() - half) & (y < v[:, 1].max() + half))
        bad = geometry.contains(v, x[near], y[near]) | (geometry.distance(v, x[near], y[near]) < half)
        ok[near[bad]] = False
    return ok


def blocks(scene: Scene) -> list:
    """The scene's particles as (role, block): ("fluid", ...) outside every body, ("walls",
    ...), ("body", ...) per body in scene order, ("paddle", ...) when it has a wavemaker;
    each block a dict of x, y (m), rho (kg/m3) and mass (kg per m of width) arrays, and for
    the boundary blocks ghost_dx, ghost_dy: where each particle's ghost node lies, from the
    particle, m (modified DBC, method.md 5.8)."""
    fluid = fluid_block(scene)
    if scene.bodies:
        keep = _outside_bodies(scene, fluid["x"], fluid["y"])
        fluid = {key: v[keep] for key, v in fluid.items()}
    out = [("fluid", fluid), ("walls", tank_walls(scene))]
    out += [("body", body_particles(scene, k)) for k in range(len(scene.bodies))]
    if scene.wavemaker is not None:
        out.append(("paddle", paddle(scene)))
    return out


# bytes per particle of a Model: the particles' float and integer fields and their sort
# scratch (2 x (15 float64 + 2 int64)), the rates, pressure and step-limit arrays (9 float64),
# the boundary sums (6 float64), four int64 indices, a neighbour list of about 48 int32 and
# two int8 flags; each snapshot kept in memory until the run ends adds 6 float64
MODEL_BYTES = 2 * (15 * 8 + 2 * 8) + 9 * 8 + 6 * 8 + 4 * 8 + 48 * 4 + 2
SNAPSHOT_BYTES = 6 * 8


def estimate(scene: Scene) -> dict:
    """What a run of the scene would need, from its geometry alone (nothing allocated):
    particles, memory (bytes), the time step (s) and steps of the run, and what limits dt
    (the CFL number on c0, or a mooring line's stiffness)."""
    t, n, w = scene.tank, scene.numerics, scene.water
    dx = n.dx
    th = wall_layers(n) * dx
    fluid = round((w.x_max - w.x_min) / dx) * round(w.depth / dx)
    for b in scene.bodies:
        v = np.asarray(b.outline(), dtype=float)
        inside = max(0.0, min(v[:, 1].max(), w.depth) - max(v[:, 1].min(), 0.0))
        fluid -= int(inside * (v[:, 0].max() - v[:, 0].min()) / dx**2)
    walls = (t.length + 2 * th) * th / dx**2 + 2 * th * t.height / dx**2
    paddle_n = th * t.height / dx**2 if scene.wavemaker is not None else 0.0
    bodies = sum(geometry.perimeter(np.asarray(b.outline(), dtype=float)) * wall_layers(n) / dx
                 for b in scene.bodies)
    total = int(max(fluid, 0) + walls + paddle_n + bodies)
    dt = dt_cfl = n.cfl * n.h / scene.c0
    limit = "the CFL number on c0"
    for b in scene.bodies:  # the bounds of solver.bodies.RigidBodies (method.md 7.8; 7.11 lifts them)
        if not b.is_free or n.spring_substeps:
            continue
        lines = [ml for ml in scene.moorings if ml.body == b.name]
        for bound, what in spring_step_bounds(b, lines, n.spring_step_fraction):
            if bound < dt:
                dt, limit = bound, f"body {b.name!r}'s {what}"
    snaps = len(scene.output.snapshot_times)
    return {"particles": total, "memory_bytes": total * (MODEL_BYTES + snaps * SNAPSHOT_BYTES),
            "dt": dt, "dt_cfl": dt_cfl, "steps": int(math.ceil((scene.run.duration + n.relaxation_time) / dt)),
            "dt_limit": limit}
