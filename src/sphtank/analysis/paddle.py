"""The absorbing paddle's own measures, from a run's gauges and paddle record.

A finite wave train leaves the paddle, reflects from the tank's end wall and comes back;
an absorbing paddle should send nothing out again.  Gauges near the paddle separate the
wave coming in (the wall's reflection) from the wave going out (the paddle's re-reflection)
while both pass them, after the train itself has gone by.  Then

    K_paddle = (a_out / a_in) exp(2 delta s),

with a_out, a_in the separated first-harmonic amplitudes (Mansard & Funke, x increasing
away from the paddle: out is their "incident", in their "reflected"), s the gauges' mean
distance from the paddle face and delta (1/m) the wave's amplitude decay along the tank,
measured in the same run: the outgoing train at the same gauges before it reached the
wall against the wall's reflection of it, delta = ln(a_out,first / a_in) / (2 (L_w - s)),
L_w the wall's distance from the paddle.  The wall is taken as a perfect reflector, which
overstates delta and so K_paddle (a bound from above).

Units: t in s, lengths in m, periods in s.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sphtank.analysis.noise import high_share
from sphtank.analysis.reflection import mansard_funke

__all__ = ["TrainTiming", "PaddleReflection", "paddle_reflection"]


@dataclass(frozen=True)
class TrainTiming:
    """The windows of a finite train's passes at gauges s_near..s_far (m from the paddle
    face): ramp-up ends at t_ramp, the train stops at t_stop and has gone at t_gone (times
    at the paddle, s); cg the group speed (m/s), wall the end wall's distance (m)."""

    period: float
    cg: float
    wall: float
    s_near: float
    s_far: float
    t_ramp: float
    t_stop: float
    t_gone: float

    @property
    def first_pass(self):
        """The outgoing train, steady at every gauge, before the wall's reflection arrives
        (half a period of margin at each end for the group's spreading)."""
        m = 0.5 * self.period
        end = min(self.t_stop + self.s_near / self.cg, (2 * self.wall - self.s_far) / self.cg) - m
        return self.t_ramp + self.s_far / self.cg + m, end

    @property
    def returning(self):
        """The wall's reflection and the paddle's re-reflection of it, both steady at every
        gauge, after the outgoing train has passed."""
        m = 0.5 * self.period
        start = max(self.t_ramp + (2 * self.wall + self.s_far) / self.cg, self.t_gone + self.s_far / self.cg) + m
        return start, self.t_stop + (2 * self.wall - self.s_far) / self.cg - m


@dataclass(frozen=True)
class PaddleReflection:
    """K_paddle (decay-corrected) and K_raw = a_out / a_in at the gauges; the amplitudes
    (m), delta (1/m), the windows (s) and the paddle velocity's share of variance above
    three wave frequencies over the returning window."""

    k_paddle: float
    k_raw: float
    a_out: float
    a_in: float
    a_first: float
    decay: float
    first_window: tuple
    returning_window: tuple
    paddle_high_share: float


def paddle_reflection(run, timing: TrainTiming, depth: float, paddle_x: float) -> PaddleReflection:
    """The paddle's reflection coefficient from a finite-train run (module docstring)."""
    t = run.time.values
    xs = run.gauge_x.values - paddle_x
    etas = [run.elevation.isel(gauge=j).values for j in range(xs.size)]
    T = timing.period
    w1, w2 = timing.first_pass, timing.returning
    for name, (a, b) in (("first pass", w1), ("returning", w2)):
        if b - a < T - 1e-9 or b > t[-1] + 1e-9:
            raise ValueError(f"the {name} window {a:.3f}-{b:.3f} s holds no whole period of {T:g} s "
                             f"within the record (to {t[-1]:.3f} s): lengthen the train or the tank")
    first = mansard_funke(t, etas, xs, T, depth, window=w1)
    back = mansard_funke(t, etas, xs, T, depth, window=w2)
    s = float(xs.mean())
    a_out, a_in = back.incident_amplitude, back.reflected_amplitude
    decay = float(np.log(first.incident_amplitude / a_in) / (2.0 * (timing.wall - s)))
    k_raw = a_out / a_in
    share = high_share(t, run.paddle_velocity.values, T, w2) if "paddle_velocity" in run else float("nan")
    return PaddleReflection(k_paddle=float(k_raw * np.exp(2.0 * decay * s)), k_raw=float(k_raw),
                            a_out=float(a_out), a_in=float(a_in), a_first=float(first.incident_amplitude),
                            decay=decay, first_window=w1, returning_window=w2, paddle_high_share=share)
