"""Piston wavemaker kinematics: Biesel first order, Madsen's second-order term and a
smoothstep ramp (method.md 8.1-8.6).  The paddle is two layers of moving boundary
particles; this module only gives their displacement X(t) and velocity U(t).

Not yet here (issue "Numerical wave tank"): active absorption (8.7-8.11), the flap, a
paddle driven from a time-series file, and calibration of the stroke.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from .theory import linear_waves


def smoothstep(t, ramp_time):
    """Ramp f = 3 tau^2 - 2 tau^3, tau = t / T_r (f = 1 for t >= T_r), and df/dt   (8.6)."""
    if ramp_time <= 0.0 or t >= ramp_time:
        return 1.0, 0.0
    if t <= 0.0:
        return 0.0, 0.0
    tau = t / ramp_time
    return tau * tau * (3.0 - 2.0 * tau), 6.0 * tau * (1.0 - tau) / ramp_time


@dataclass(frozen=True)
class Piston:
    """X(t) = f(t) [ (S0/2) sin(w t + delta) + a2 sin(2 w t + 2 delta) ]   (8.3-8.4, 8.6)."""

    stroke: float  # S0, peak-to-peak, m
    a2: float  # Madsen second-order amplitude, m (0: first order only)
    omega: float  # rad/s
    phase: float  # delta, rad
    ramp_time: float  # s

    @classmethod
    def for_wave(cls, wave_height, wave_period, depth, g, ramp_periods=2.0, second_order=True,
                 stroke=None, phase=0.0):
        """The paddle that makes a wave of height H (m) and period T (s) in depth d (m);
        `stroke` (m) overrides Biesel's S0 = H / m1 (as a calibration does)."""
        s0 = linear_waves.piston_stroke(wave_height, wave_period, depth, g) if stroke is None else stroke
        a2 = linear_waves.madsen_second_order_amplitude(wave_height, wave_period, depth, g) if second_order else 0.0
        if stroke is not None and second_order:
            # keep Madsen's term consistent with the stroke actually used
            a2 *= (stroke / linear_waves.piston_stroke(wave_height, wave_period, depth, g)) ** 2
        return cls(stroke=float(s0), a2=float(a2), omega=2.0 * math.pi / wave_period, phase=phase,
                   ramp_time=ramp_periods * wave_period)

    def motion(self, t):
        """Displacement X (m) and velocity U (m/s) of the paddle at time t (s)."""
        f, df = smoothstep(t, self.ramp_time)
        arg = self.omega * t + self.phase
        x0 = 0.5 * self.stroke * math.sin(arg) + self.a2 * math.sin(2.0 * arg)
        u0 = 0.5 * self.stroke * self.omega * math.cos(arg) + 2.0 * self.omega * self.a2 * math.cos(2.0 * arg)
        return f * x0, f * u0 + df * x0
