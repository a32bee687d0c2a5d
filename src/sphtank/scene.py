"""Lattice fill of a scene: water at hydrostatic density, two layers of wall particles."""
from __future__ import annotations

import numpy as np

from .config import Scene
from .kernels.eos import hydrostatic_density
from .particles import FLUID, WALL, Particles, concatenate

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
    """Two staggered layers of fixed boundary particles on the bed and both side walls.

    The first layer lies dx/2 outside the wall line, offset by dx/2 along the wall from
    the fluid lattice so that the first fluid row rests in its hollows (an aligned
    layer leaves the fluid on top of its particles, an unstable equilibrium); the
    second layer, dx further out, is staggered against the first (Crespo et al. 2007).
    Each boundary particle has m = rho0 dx^2.
    """
    t, n, w, f = scene.tank, scene.numerics, scene.water, scene.fluid
    dx = n.dx
    xs, ys = [], []
    nbx = int(round(t.length / dx))
    nwy = int(round(t.height / dx))
    for layer in range(WALL_LAYERS):
        off = 0.0 if layer % 2 == 0 else 0.5  # first layer on the lattice nodes, second between
        # bed: from outside the left wall to outside the right wall
        i = np.arange(-WALL_LAYERS, nbx + WALL_LAYERS + 1 - (1 if off else 0))
        xs.append((i + off) * dx)
        ys.append(np.full(i.size, -(layer + 0.5) * dx))
        # side walls, from the bed line up to the wall height
        j = np.arange(0 if off == 0.0 else 0, nwy + 1 - (1 if off else 0))
        for xw in (-(layer + 0.5) * dx, t.length + (layer + 0.5) * dx):
            xs.append(np.full(j.size, xw))
            ys.append((j + off) * dx)
    x = np.concatenate(xs)
    y = np.concatenate(ys)
    # hydrostatic where the wall touches water initially, rho0 elsewhere
    wet = (y < w.depth) & (x > w.x_min - 2 * n.h) & (x < w.x_max + 2 * n.h)
    rho = np.where(wet, hydrostatic_density(np.maximum(w.depth - y, 0.0), f.reference_density,
                                            scene.eos_b, f.gamma, f.gravity), f.reference_density)
    return dict(x=x, y=y, rho=rho, mass=np.full(x.size, f.reference_density * dx**2),
                kind=np.full(x.size, WALL))


def build(scene: Scene) -> Particles:
    """All particles of a scene."""
    return concatenate([fluid_block(scene), tank_walls(scene)])
