"""The absorbing piston's controller (wavemaker.AbsorbingPiston, method.md 8.7-8.11)."""
import math

import numpy as np
import pytest

from sphtank.wavemaker import AbsorbingPiston, Piston

T, D, G = 1.0, 0.6, 9.81


def _paddle(filter_time=0.0):
    piston = Piston.for_wave(0.04, T, D, G, ramp_periods=2.0, second_order=False)
    return AbsorbingPiston(piston, D, G, gauge_offset=0.1, limit_acceleration=1e9, filter_time=filter_time)


def _reflected(paddle, t, eta_r):
    # the elevation the gauge would read for a reflected wave eta_r on top of the target
    return paddle.target_elevation(t) + eta_r


def test_unfiltered_gain_acts_on_the_reflected_wave_at_once():
    paddle = _paddle()
    t = 2.5  # after the ramp
    paddle.start_step(t, 1e-4, _reflected(paddle, t, 0.01))
    assert paddle.last_eta_reflected == pytest.approx(0.01, rel=1e-12)
    assert paddle.correction == pytest.approx(-paddle.gain * 0.01 - paddle.deviation / paddle.drift_time, rel=1e-12)


@pytest.mark.parametrize("tau", [0.01, 0.05])
def test_filter_is_first_order_low_pass_with_its_time_constant(tau):
    # a step of the reflected elevation: the filtered eta_R rises as 1 - exp(-t / tau)
    paddle = _paddle(filter_time=tau)
    t, dt = 2.5, 2e-4
    for _ in range(int(round(tau / dt))):
        paddle.start_step(t, dt, _reflected(paddle, t, 0.01))
        paddle.end_step(dt)
        t += dt
    assert paddle.last_eta_reflected == pytest.approx(0.01 * (1.0 - math.exp(-1.0)), rel=1e-9)


def test_filter_passes_the_waves_frequency_with_its_lag():
    # a reflected wave of the paddle's frequency: amplitude 1/sqrt(1 + (w tau)^2), lag atan(w tau)
    tau, dt = 0.02, 2e-4
    w = 2.0 * math.pi / T
    paddle = _paddle(filter_time=tau)
    ts = np.arange(2.0, 8.0, dt)
    out = np.empty_like(ts)
    for n, t in enumerate(ts):
        paddle.start_step(t, dt, _reflected(paddle, t, 0.01 * math.cos(w * t)))
        paddle.end_step(dt)
        out[n] = paddle.last_eta_reflected
    late = ts >= 4.0
    c, s = np.cos(w * ts[late]), np.sin(w * ts[late])
    a, b = np.linalg.lstsq(np.c_[c, s], out[late], rcond=None)[0]
    assert math.hypot(a, b) == pytest.approx(0.01 / math.sqrt(1.0 + (w * tau) ** 2), rel=2e-3)
    assert math.atan2(b, a) == pytest.approx(math.atan(w * tau), abs=2e-3)
