"""Cell-linked list: particles sorted by cell (counting sort), cells scanned as column strips.

Cell c = ix * ncy + iy on a grid of origin (x0, y0) and size s (columns, y fastest);
the particles of a cell are the contiguous range cell_start[c] .. cell_start[c + 1] of
the sorted arrays, so the iy - span .. iy + span cells of one column are one contiguous
strip.  Columns, because a wave tank is long and shallow: a particle's neighbours then
lie within a few hundred places of it in the sorted arrays (a few columns of ncy cells)
instead of a few thousand (rows of ncx cells), and the pair loop's gathers hit the
nearer caches (its fluid pass 0.92 of the time of the row order's on case 2 at dx = 0.01).
Particles outside the grid are clamped into its edge cells, which keeps every pair
(the distance test decides) at the cost of longer strips.
"""
import numpy as np
from numba import njit, prange

# checkpoints record the cell order of their cell and neighbour lists (sphtank.simulation.checkpoint)
CELL_ORDER = "columns"


@njit(cache=True, inline="always")
def cell_xy(x, y, x0, y0, inv_s, ncx, ncy):
    """Clamped cell coordinates of a point."""
    ix = int(np.floor((x - x0) * inv_s))
    iy = int(np.floor((y - y0) * inv_s))
    if ix < 0:
        ix = 0
    elif ix >= ncx:
        ix = ncx - 1
    if iy < 0:
        iy = 0
    elif iy >= ncy:
        iy = ncy - 1
    return ix, iy


@njit(cache=True)
def sort_by_cell(x, y, kind, const, cells, order, counts):
    """Counting sort by cell on the grid of const (x0, y0, inv_s, ncx, ncy).  Writes into
    cells (a rates.CellList): cell_of (cell of each particle, before sorting), cell_start
    (ncx*ncy + 1) and cell_fluid (number of fluid particles per cell); and order (sorted
    position k holds old particle order[k])."""
    x0 = const.x0
    y0 = const.y0
    inv_s = const.inv_s
    ncx = const.ncx
    ncy = const.ncy
    cell_of = cells.cell_of
    cell_start = cells.cell_start
    cell_fluid = cells.cell_fluid
    n = x.shape[0]
    ncell = ncx * ncy
    counts[:] = 0
    cell_fluid[:] = 0
    for i in range(n):
        ix, iy = cell_xy(x[i], y[i], x0, y0, inv_s, ncx, ncy)
        c = ix * ncy + iy
        cell_of[i] = c
        counts[c] += 1
        if kind[i] == 0:
            cell_fluid[c] += 1
    cell_start[0] = 0
    for c in range(ncell):
        cell_start[c + 1] = cell_start[c] + counts[c]
    counts[:] = 0
    for i in range(n):
        c = cell_of[i]
        order[cell_start[c] + counts[c]] = i
        counts[c] += 1
    # cell_of now in sorted order
    for c in range(ncell):
        for k in range(cell_start[c], cell_start[c + 1]):
            cell_of[k] = c


@njit(cache=True, parallel=True)
def permute_rows(a, order, scratch):
    """a[:, k] <- a[:, order[k]] for a 2D (fields, particles) array, through scratch."""
    nf, n = a.shape
    for k in prange(n):
        o = order[k]
        for f in range(nf):
            scratch[f, k] = a[f, o]
    for k in prange(n):
        for f in range(nf):
            a[f, k] = scratch[f, k]


@njit(cache=True)
def largest_displacement(x, y, x_sorted, y_sorted):
    """max_i |r_i - r_i at the last sort| (m): how far any particle (fluid, wall, paddle or
    body) has moved since the neighbour lists were built (method.md 7.12).  A serial pass,
    called only when the running bound says a re-sort may be due."""
    d2 = 0.0
    for i in range(x.shape[0]):
        dx = x[i] - x_sorted[i]
        dy = y[i] - y_sorted[i]
        r2 = dx * dx + dy * dy
        if r2 > d2:
            d2 = r2
    return np.sqrt(d2)
