"""The paddle's motion (solver.wavemakers, docs/method.md 8.3-8.6): the ramp's shapes and a
flap's stroke given at a height above its hinge, as laboratories log them."""
import math

import pytest

from sphtank import scenes
from sphtank.solver import wavemakers

from conftest import CASES


def test_a_linear_ramp_grows_the_stroke_in_proportion_to_time():
    T = 1.2
    p = wavemakers.Piston.for_wave(0.04, T, 1.0, 9.81, ramp_periods=5.0, second_order=False, ramp_shape="linear")
    s = wavemakers.Piston.for_wave(0.04, T, 1.0, 9.81, ramp_periods=5.0, second_order=False)
    crest = 0.25 * T  # sin = 1, cos = 0: X = f S0/2, U = f' S0/2
    for k in range(5):
        t = crest + k * T
        x, u = p.motion(t)
        assert x == pytest.approx(t / (5 * T) * 0.5 * p.stroke, rel=1e-12)
        assert u == pytest.approx(0.5 * p.stroke / (5 * T), rel=1e-9)
    assert p.motion(1.25 * T)[0] != pytest.approx(s.motion(1.25 * T)[0])  # not the smoothstep
    assert p.motion(5.25 * T) == pytest.approx(s.motion(5.25 * T))    # after the ramp: the same wave


def test_a_flaps_stroke_given_above_its_hinge_sets_its_angle():
    """The laboratory flap of Sundsdal et al. (2025): hinge 0.1 m above the bed in 1.0 m of
    water, its stroke logged 1.5 m above the hinge, angle = atan(WM / 1.5)."""
    wm = 0.00906  # m, the logged amplitude at T = 1.238 s, H = 0.024 m
    flap = wavemakers.Flap.for_wave(0.024, 1.238, 1.0, 9.81, hinge_height=0.1, stroke=2 * wm, stroke_height=1.5,
                                    ramp_shape="linear", ramp_periods=5.0)
    assert flap.amplitude == pytest.approx(math.atan(wm / 1.5), rel=1e-12)
    theta, _ = flap.motion(5 * 1.238 + 0.25 * 1.238)
    assert theta == pytest.approx(math.atan(wm / 1.5), rel=1e-9)
    at_swl = wavemakers.Flap.for_wave(0.024, 1.238, 1.0, 9.81, hinge_height=0.1, stroke=2 * wm)
    assert at_swl.amplitude == pytest.approx(math.atan(wm / 0.9), rel=1e-12)


def _flap(**wm):
    # (the case file's piston asks for Madsen's second order: a flap must say false)
    return {"wavemaker": {"type": "flap", "x": 0.3, "hinge_height": 0.1, "wave_height": 0.04, "wave_period": 1.0,
                          "second_order": False, **wm}}


def test_a_flap_refuses_second_order_and_a_stroke_height_without_a_stroke():
    with pytest.raises(scenes.SceneError, match="wavemaker.second_order = true: second-order generation is the piston's only"):
        scenes.load(CASES / "wave_tank.yaml", _flap(second_order=True))
    with pytest.raises(scenes.SceneError, match="wavemaker.stroke_height: needs wavemaker.stroke"):
        scenes.load(CASES / "wave_tank.yaml", _flap(stroke_height=1.5))
    with pytest.raises(scenes.SceneError, match="wavemaker.stroke_height: only for a flap"):
        scenes.load(CASES / "wave_tank.yaml", {"wavemaker": {"stroke_height": 1.5}})
    scene = scenes.load(CASES / "wave_tank.yaml", _flap(stroke=0.02, stroke_height=1.5, ramp_shape="linear"))
    motion = wavemakers.make(scene.wavemaker, scene.water.depth, 9.81)
    assert motion.amplitude == pytest.approx(math.atan(0.01 / 1.5)) and motion.ramp_shape == "linear"
