"""Lattice fill of a scene: water at hydrostatic density, two layers of wall particles."""
from __future__ import annotations

import numpy as np

from .config import Scene
from .kernels.eos import hydrostatic_density
from .particles import BODY, FLUID, PADDLE, WALL, Particles, concatenate

WALL_LAYERS = 2


def lattice(x_min, x_max, y_min, y_max, dx):
    """Cell-centred square lattice filling [x_min, x_max] x [y_min, y_max] (m)."""
    nx = int(round((x_max - x_min) / dx))
    ny = int(round((y_max - y_min) / dx))
    xs = x_min + (np.arange(nx) + 0.5) * dx
    ys = y_min + (np.arange(ny) + 0.5) * dx
    gx, gy = np.meshgrid(xs, ys, indexing="xy")
    return gx.ravel(), gy.ravel()


def fluid_block(scene: Scene):
    """Fluid particles of the filled region, hydrostatic density (method.md 2.6), m = rho0 dx^2."""
    w, f, n = scene.water, scene.fluid, scene.numerics
    x, y = lattice(w.x_min, w.x_max, 0.0, w.depth, n.dx)
    rho = hydrostatic_density(w.depth - y, f.reference_density, scene.eos_b, f.gamma, f.gravity)
    return dict(x=x, y=y, rho=rho, mass=np.full(x.size, f.reference_density * n.dx**2),
                kind=np.full(x.size, FLUID))


def tank_walls(scene: Scene):
    """Two layers of fixed boundary particles on the bed and both side walls, on the
    fluid lattice continued outwards: the first layer dx/2 outside the wall line, the
    second dx further out, corners filled (as DualSPHysics lays them out).  Each has
    m = rho0 dx^2 and a hydrostatic density where it touches the initial water.

    (A first layer staggered by dx/2 along the wall, so that the fluid rests in its
    hollows, was tried: the fluid then settles by 1-4 mm at the start and still water
    is no calmer; see the README's engine notes.)
    """
    t, n, w, f = scene.tank, scene.numerics, scene.water, scene.fluid
    dx = n.dx
    th = WALL_LAYERS * dx
    bx, by = lattice(-th, t.length + th, -th, 0.0, dx)  # bed, corners included
    lx, ly = lattice(-th, 0.0, 0.0, t.height, dx)
    rx, ry = lattice(t.length, t.length + th, 0.0, t.height, dx)
    x = np.concatenate([bx, lx, rx])
    y = np.concatenate([by, ly, ry])
    wet = (y < w.depth) & (x > w.x_min - 2 * n.h) & (x < w.x_max + 2 * n.h)
    rho = np.where(wet, hydrostatic_density(np.maximum(w.depth - y, 0.0), f.reference_density,
                                            scene.eos_b, f.gamma, f.gravity), f.reference_density)
    return dict(x=x, y=y, rho=rho, mass=np.full(x.size, f.reference_density * dx**2),
                kind=np.full(x.size, WALL))


def paddle(scene: Scene):
    """Two layers of moving boundary particles behind the paddle face x_p, from the bed up
    to the wall height: x = x_p - dx/2 and x_p - 3 dx/2 (method.md 4, 8)."""
    t, n, w, f = scene.tank, scene.numerics, scene.water, scene.fluid
    dx = n.dx
    xp = scene.wavemaker.x
    x, y = lattice(xp - WALL_LAYERS * dx, xp, 0.0, t.height, dx)
    rho = np.where(y < w.depth, hydrostatic_density(np.maximum(w.depth - y, 0.0), f.reference_density,
                                                    scene.eos_b, f.gamma, f.gravity), f.reference_density)
    return dict(x=x, y=y, rho=rho, mass=np.full(x.size, f.reference_density * dx**2),
                kind=np.full(x.size, PADDLE))


def body_particles(scene: Scene, index: int):
    """Two layers of boundary particles inside a rectangular body's outline, on a lattice
    centred on the body (the outline represented is round(width/dx) dx wide and
    round(height/dx) dx high); kind BODY + index, m = rho0 dx^2."""
    b = scene.bodies[index]
    dx, f, w = scene.numerics.dx, scene.fluid, scene.water
    nx = max(3, int(round(b.width / dx)))
    ny = max(3, int(round(b.height / dx)))
    i, j = np.meshgrid(np.arange(nx), np.arange(ny), indexing="xy")
    i, j = i.ravel(), j.ravel()
    layer = np.minimum.reduce([i, nx - 1 - i, j, ny - 1 - j])
    keep = layer < WALL_LAYERS
    x = b.center[0] + (i[keep] - 0.5 * (nx - 1)) * dx
    y = b.center[1] + (j[keep] - 0.5 * (ny - 1)) * dx
    rho = np.where(y < w.depth, hydrostatic_density(np.maximum(w.depth - y, 0.0), f.reference_density,
                                                    scene.eos_b, f.gamma, f.gravity), f.reference_density)
    return dict(x=x, y=y, rho=rho, mass=np.full(x.size, f.reference_density * dx**2),
                kind=np.full(x.size, BODY + index))


def represented_bounds(scene: Scene, index: int):
    """(x_min, x_max, y_min, y_max) of the outline the body's particles represent, m."""
    b = scene.bodies[index]
    dx = scene.numerics.dx
    hw = 0.5 * max(3, int(round(b.width / dx))) * dx
    hh = 0.5 * max(3, int(round(b.height / dx))) * dx
    return b.center[0] - hw, b.center[0] + hw, b.center[1] - hh, b.center[1] + hh


def _outside_bodies(scene: Scene, x, y):
    """Fluid lattice points at least dx/2 outside every body outline."""
    ok = np.ones(x.size, dtype=bool)
    half = 0.5 * scene.numerics.dx * (1.0 - 1e-9)
    for k in range(len(scene.bodies)):
        x0, x1, y0, y1 = represented_bounds(scene, k)
        ok &= ~((x > x0 - half) & (x < x1 + half) & (y > y0 - half) & (y < y1 + half))
    return ok


def build(scene: Scene) -> Particles:
    """All particles of a scene."""
    fluid = fluid_block(scene)
    if scene.bodies:
        keep = _outside_bodies(scene, fluid["x"], fluid["y"])
        fluid = {key: v[keep] for key, v in fluid.items()}
    parts = [fluid, tank_walls(scene)] + [body_particles(scene, k) for k in range(len(scene.bodies))]
    if scene.wavemaker is not None:
        parts.append(paddle(scene))
    return concatenate(parts)
