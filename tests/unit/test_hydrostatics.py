"""A body's still-water hydrostatics (sphtank.scenes.hydrostatics, docs/method.md 6.9), what
`sphtank check` prints: against the closed form for a box and against the published
hydrostatics of the laboratory section with rounded bilges (Sundsdal et al. 2025)."""
import math

import numpy as np
import pytest

from sphtank.scenes import geometry
from sphtank.scenes.hydrostatics import hydrostatics

SECTION = {"shape": "rectangle", "width": 0.4, "height": 0.256, "corner_radius": 0.0512,
           "rounded_corners": ["bottom_left", "bottom_right"]}


def test_a_box_floats_at_its_density_ratio_with_the_closed_form_gm():
    # 0.4 m x 0.2 m at 500 kg/m3: draft 0.1 m; GM = T/2 - KG + B^2 / (12 T)
    v = geometry.rectangle((1.0, 0.65), 0.4, 0.2)  # set 5 cm too high
    h = hydrostatics(v, 500.0 * 0.08, (1.0, 0.65), 0.6)
    assert h.equilibrium_draft == pytest.approx(0.1, abs=1e-9)
    assert h.equilibrium_heave == pytest.approx(-0.05, abs=1e-9)
    assert h.equilibrium_heel == pytest.approx(0.0, abs=1e-9)
    assert h.metacentric_height == pytest.approx(0.05 - 0.1 + 0.4**2 / 1.2, abs=1e-9)
    assert h.displaced_area == pytest.approx(0.4 * 0.05) and h.draft == pytest.approx(0.05)


def test_the_laboratory_section_floats_as_published():
    """46.8 kg over 0.586 m (79.86 kg/m), KG 0.106 m: it floats about 2.5 mm deeper than its
    0.20 m design draft, GM 0.0629 m (the experiment's own numbers); a uniform body of
    778.8 kg/m3 floats at 0.20 m exactly."""
    keel = 0.8
    v = geometry.outline({**SECTION, "center": (7.0, keel + 0.128)})
    h = hydrostatics(v, 79.86, (7.0, keel + 0.106), 1.0)
    assert h.equilibrium_draft - 0.2 == pytest.approx(0.0025, abs=2e-4)
    assert h.metacentric_height == pytest.approx(0.0629, abs=5e-4)
    area, centroid = geometry.area_centroid(v)
    assert hydrostatics(v, 778.8 * area, centroid, 1.0).equilibrium_draft == pytest.approx(0.2, abs=5e-5)


def test_a_centre_of_gravity_off_the_centreline_heels_the_body_until_b_is_under_g():
    v = geometry.rectangle((1.0, 0.6), 0.4, 0.2)
    cog = (1.02, 0.6)
    h = hydrostatics(v, 40.0, cog, 0.6)
    assert h.equilibrium_heel < -0.05  # a heavy right side goes down: clockwise
    c, s = math.cos(h.equilibrium_heel), math.sin(h.equilibrium_heel)
    r = v - np.array(cog)
    placed = np.column_stack([cog[0] + c * r[:, 0] - s * r[:, 1], cog[1] + h.equilibrium_heave + s * r[:, 0] + c * r[:, 1]])
    area, (xb, _) = geometry.submerged(placed, 0.6)
    assert area == pytest.approx(0.04, rel=1e-8) and xb == pytest.approx(cog[0], abs=1e-8)


def test_a_body_heavier_than_its_volume_of_water_sinks():
    v = geometry.rectangle((1.0, 0.6), 0.4, 0.2)
    assert hydrostatics(v, 1200.0 * 0.08, (1.0, 0.6), 0.6).equilibrium_draft is None


def test_the_laboratory_case_file_represents_the_section_and_its_rig():
    """config/cases/sundsdal2025.yaml: the represented outline displaces the published area
    at the set draft, and the rig is the laboratory's per metre (59.72 N/m and 8.70 N s/m
    over the 0.586 m model; 0.303 kg of sway-only mass)."""
    from sphtank import scenes
    from sphtank.scenes.lattice import represented_outline

    from conftest import CASES

    scene = scenes.load(CASES / "sundsdal2025.yaml")
    body = scene.bodies[0]
    h = hydrostatics(represented_outline(scene, 0), body.mass, body.center_of_gravity, scene.water.depth)
    assert h.displaced_area == pytest.approx(0.078875, rel=2e-4) and h.draft == pytest.approx(0.2, abs=1e-12)
    point, k, c, extra = body.rig_constants()
    assert point == body.center_of_gravity
    assert k[0] == pytest.approx(59.72 / 0.586, rel=1e-3) and c[0] == pytest.approx(8.70 / 0.586, rel=1e-3)
    assert extra == pytest.approx((0.303 / 0.586, 0.0, 0.0), rel=1e-3)
