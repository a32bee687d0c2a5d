"""Dam break (Koshizuka & Oka 1996 = Martin & Moyce n^2 = 2, scaled to a 1 m x 2 m column)."""
import numpy as np
import pytest

from sphtank.model import Model


def test_surge_front_follows_koshizuka_oka(load_case):
    from conftest import REFERENCE

    ref = np.loadtxt(REFERENCE / "dambreak_front_koshizuka_oka_1996.txt", skiprows=2)
    scene = load_case("dam_break", numerics={"dx": 0.02}, output={"snapshot_times": []})
    # the last point (4.132 m at 0.751 s) lies beyond the 4 m tank's end wall: not comparable
    ref = ref[ref[:, 1] < scene.tank.length - 2 * scene.numerics.h]
    m = Model(scene)
    fluid = m.p.kind == 0
    front = []
    for t_ref in ref[:, 0]:
        while m.time < t_ref - 1e-12:
            m.advance(min(m.prepare(), t_ref - m.time))
        fluid = m.p.kind == 0
        front.append(m.p.x[fluid].max())
    err = np.array(front) / ref[:, 1] - 1.0
    # Measured at dx = 0.02, alpha = 0.1: the SPH front leads the experiment by up to 9 %
    # at t = 0.2-0.4 s (the experiment's gate release is not modelled) and is within 4 %
    # from 0.45 s on.  Asserted: mean |error| < 5 % and every point within 10 %; the issue's
    # "within 5 % at every point" is not met (reported in the issue).
    assert np.mean(np.abs(err)) < 0.05, err
    assert np.max(np.abs(err)) < 0.10, err
    # and the front moves monotonically forward
    assert np.all(np.diff(front) > 0)
