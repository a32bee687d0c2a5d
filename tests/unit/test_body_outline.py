"""Bodies laid out along their outline (numerics.body_particles = outline, docs/method.md 4):
any width, draft and position represented as given at any dx, each layer (k + 1/2) dx inside
the outline, the spacing along it within 10 % of dx, the fluid lattice fitted dx/2 outside it;
the lattice layout snaps the same box to the lattice's faces (the paper's layout)."""
import numpy as np
import pytest

from sphtank import scenes
from sphtank.scenes import geometry
from sphtank.scenes.lattice import blocks, outline_layers, represented_bounds


def _box_scene(load_case, dx, layout, width=0.63, height=0.15, center=(2.515, 0.6)):
    return scenes.replace(
        load_case("fixed_box"), numerics={"dx": dx, "body_particles": layout},
        bodies=[{"name": "box", "center": list(center), "width": width, "height": height}])


@pytest.mark.parametrize("dx", [0.04, 0.02, 0.01])
def test_an_outline_layout_represents_the_box_as_given_at_any_dx(load_case, dx):
    """Case 1's box (0.63 m x 0.15 m, draft 0.075 m) is represented to round-off, where the
    lattice layout is off by up to dx/2 on each face (0.070 m of draft at dx = 0.01 on a
    lattice of another origin, 0.080 m at 0.02)."""
    scene = _box_scene(load_case, dx, "outline")
    x0, x1, y0, y1 = represented_bounds(scene, 0)
    assert (x0, x1, y0, y1) == pytest.approx((2.2, 2.83, 0.525, 0.675), abs=1e-12)
    lattice = represented_bounds(_box_scene(load_case, dx, "lattice"), 0)
    assert max(abs(a - b) for a, b in zip(lattice, (2.2, 2.83, 0.525, 0.675))) <= dx / 2 + 1e-12


@pytest.mark.parametrize("dx", [0.02, 0.01])
def test_layers_lie_half_a_spacing_apart_inside_the_outline_and_the_fluid_outside(load_case, dx):
    scene = _box_scene(load_case, dx, "outline")
    parts = dict(blocks(scene))
    v = scene.bodies[0].outline()
    b = parts["body"]
    d = geometry.distance(v, b["x"], b["y"])
    assert geometry.contains(v, b["x"], b["y"]).all()
    layer = np.round(d / dx - 0.5)
    assert set(layer) == {0.0, 1.0}  # two layers (h = 1.5 dx)
    np.testing.assert_allclose(d, (layer + 0.5) * dx, atol=1e-9)
    for k in (0.0, 1.0):  # neighbours along a layer: about dx apart
        pts = np.column_stack([b["x"][layer == k], b["y"][layer == k]])
        gaps = np.sort(np.linalg.norm(pts[:, None] - pts[None], axis=2), axis=1)[:, 1]
        assert np.all(np.abs(gaps / dx - 1.0) <= 0.10 + 1e-9), (k, gaps.min() / dx, gaps.max() / dx)
    f = parts["fluid"]
    df = geometry.distance(v, f["x"], f["y"])
    assert not geometry.contains(v, f["x"], f["y"]).any()
    assert df.min() >= 0.5 * dx * (1 - 1e-9) and df.min() < 1.5 * dx


def test_outline_layers_of_a_polygon_follow_its_faces():
    """A right triangle (legs 0.3 m) at dx = 0.02: every point of layer k is (k + 1/2) dx
    from the outline, inside it, whichever way the vertices run."""
    tri = np.array([[0.0, 0.0], [0.3, 0.0], [0.0, 0.3]])
    for v in (tri, tri[::-1]):
        x, y = outline_layers(v, 0.02, 2)
        d = geometry.distance(tri, x, y)
        assert geometry.contains(tri, x, y).all()
        assert np.all(np.isclose(d, 0.01, atol=1e-9) | np.isclose(d, 0.03, atol=1e-9))


# the laboratory section with rounded bilges (beam 0.40 m, depth 0.256 m, bilge radius
# 0.0512 m): its published submerged area at 0.20 m of draft is 0.078875 m2 per m
SECTION = {"name": "section", "shape": "rectangle", "width": 0.4, "height": 0.256, "corner_radius": 0.0512,
           "rounded_corners": ["bottom_left", "bottom_right"]}


def test_a_rounded_rectangle_has_the_area_and_draft_of_its_arcs():
    v = geometry.outline({**SECTION, "center": (1.0, 0.4 + 0.128)})
    area, (cx, cy) = geometry.area_centroid(v)
    exact = 0.4 * 0.256 - 2 * (1 - np.pi / 4) * 0.0512**2
    assert area == pytest.approx(exact, rel=2e-4)  # 16 chords a quarter circle: 0.0065 % short
    assert geometry.submerged(v, 0.6)[0] == pytest.approx(0.078875, rel=2e-4)
    assert geometry.is_simple(v) and cx == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("dx", [0.02, 0.01])
def test_outline_layers_round_a_bilge_with_the_spacing_of_the_sides(dx):
    v = geometry.outline({**SECTION, "center": (1.0, 0.528)})
    x, y = outline_layers(v, dx, 4)
    assert np.all(geometry.contains(v, x, y))
    near = np.hypot(x[:, None] - x[None, :], y[:, None] - y[None, :])
    np.fill_diagonal(near, np.inf)
    first = np.abs(geometry.distance(v, x, y) - 0.5 * dx) < 0.1 * dx  # the outer layer
    spacing = near[np.ix_(first, first)].min(axis=1)
    assert spacing.min() > 0.9 * dx and spacing.max() < 1.1 * dx
    assert near.min() > 0.6 * dx  # the inner layers fold over bilges of radius < their depth


def test_a_corner_radius_over_half_the_shorter_side_is_refused(load_case):
    with pytest.raises(scenes.SceneError, match=r"corner_radius = 0.2: must be at most half the shorter side"):
        scenes.replace(load_case("fixed_box"), bodies=[{**SECTION, "center": [2.5, 0.6], "corner_radius": 0.2}])


def _gaps(scene, dx):
    """Gaps (in dx) from the box's bottom, left, right and top faces to the nearest fluid
    row or column facing them, the fluid's smallest spacing near the box (in dx), and its
    volume over the water's less the box's."""
    f = dict(blocks(scene))["fluid"]
    v = scene.bodies[0].outline()
    x0, x1, y0, y1 = v[:, 0].min(), v[:, 0].max(), v[:, 1].min(), v[:, 1].max()
    across = (f["x"] > x0) & (f["x"] < x1)
    beside = (f["y"] > y0) & (f["y"] < min(y1, scene.water.depth - dx))
    gaps = [(y0 - f["y"][across & (f["y"] < y0)].max()) / dx,
            (x0 - f["x"][beside & (f["x"] < x0)].max()) / dx,
            (f["x"][beside & (f["x"] > x1)].min() - x1) / dx]
    if y1 < scene.water.depth:
        gaps.append((f["y"][across & (f["y"] > y1)].min() - y1) / dx)
    near = geometry.distance(v, f["x"], f["y"]) < 12 * dx
    p = np.column_stack([f["x"][near], f["y"][near]])
    spacing = np.sort(np.linalg.norm(p[:, None] - p[None], axis=2), axis=1)[:, 1].min() / dx
    w = scene.water
    volume = (f["mass"] / f["rho"]).sum() / ((w.x_max - w.x_min) * w.depth - geometry.submerged(v, w.depth)[0])
    return np.array(gaps), spacing, volume


@pytest.mark.parametrize("dx", [0.04, 0.02, 0.01])
@pytest.mark.parametrize("center, height", [((2.515, 0.6), 0.15), ((2.5137, 0.5313), 0.153), ((2.507, 0.43), 0.13)])
def test_the_fluid_lattice_is_fitted_to_the_outline(load_case, dx, center, height):
    """The fluid meets each face of a box dx/2 off it whatever its place and size: the first
    row or column of the lattice cleared to dx/2 would lie up to 3 dx/2 off (1.3 dx under
    the RAO test's box at dx = 0.025), a gap the box falls into.  The fitted lattice keeps
    every spacing within 1/16 of dx, or 1/(2 n) where n rows are fitted under or over the
    box (method.md 4.1-4.3), and the water's volume to 0.01 %
    (the mass the fit gives each particle), on a box floating, sunk to its top and
    submerged (the last two with fluid over it)."""
    scene = scenes.replace(_box_scene(load_case, dx, "outline"), probes=[],
                           bodies=[{"name": "box", "center": list(center), "width": 0.613, "height": height}])
    gaps, spacing, volume = _gaps(scene, dx)
    np.testing.assert_allclose(gaps, 0.5, atol=1e-6)
    y0, y1 = center[1] - height / 2, center[1] + height / 2
    rows = [round((y0 - dx) / dx)] + ([round((scene.water.depth - dx - y1) / dx)] if y1 < 0.6 else [])
    assert spacing >= 1.0 - max(1.0 / 16, *(0.5 / n for n in rows)) - 1e-9
    assert volume == pytest.approx(1.0, abs=1e-4)


def test_a_column_under_two_bodies_keeps_its_rows(load_case):
    """A floating box over a submerged one: the columns that pass under or over both keep
    the lattice's rows (method.md 4.1-4.3), so no two fluid particles come closer than the
    columns' fit allows; the columns under the floating box alone meet it dx/2 off."""
    dx = 0.02
    scene = scenes.replace(_box_scene(load_case, dx, "outline"), probes=[], bodies=[
        {"name": "top", "center": [2.515, 0.6], "width": 0.613, "height": 0.15},
        {"name": "low", "center": [2.52, 0.25], "width": 0.3, "height": 0.13}])
    f = dict(blocks(scene))["fluid"]
    p = np.column_stack([f["x"], f["y"]])
    near = (np.abs(p[:, 0] - 2.5) < 0.6) & (p[:, 1] < 0.6)
    q = p[near]
    spacing = np.sort(np.linalg.norm(q[:, None] - q[None], axis=2), axis=1)[:, 1].min() / dx
    assert spacing >= 1.0 - 1.0 / 16 - 1e-9
    alone = (np.abs(p[:, 0] - 2.52) > 0.15 + dx) & (np.abs(p[:, 0] - 2.515) < 0.3065) & (p[:, 1] < 0.525)
    first = {}
    for x, y in p[alone]:
        first[round(x, 9)] = max(first.get(round(x, 9), 0.0), y)
    np.testing.assert_allclose((0.525 - np.array(list(first.values()))) / dx, 0.5, atol=1e-6)
