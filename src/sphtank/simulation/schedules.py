"""When a writer or callback acts: every `interval` seconds of simulated time, or at given
times.  The Simulation shortens its time step so that these land exactly."""
from __future__ import annotations

import math


class Seconds:
    """Every `interval` seconds of simulated time, starting at t = 0."""

    def __init__(self, interval: float):
        if not interval > 0:
            raise ValueError(f"output interval {interval!r}: must be > 0 s")
        self.interval = float(interval)

    def next_after(self, t: float) -> float:
        k = math.floor(t / self.interval + 1e-9) + 1
        return k * self.interval

    def due(self, t: float) -> bool:
        k = round(t / self.interval)
        return abs(t - k * self.interval) < 1e-9


class Times:
    """At the given times (s)."""

    def __init__(self, times):
        self.times = sorted(float(t) for t in times)

    def next_after(self, t: float) -> float:
        for s in self.times:
            if s > t + 1e-9:
                return s
        return math.inf

    def due(self, t: float) -> bool:
        return any(abs(t - s) < 1e-9 for s in self.times)


__all__ = ["Seconds", "Times"]
