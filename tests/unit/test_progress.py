"""Progress reports the rate and ETA of the run in hand, also after a resume from a checkpoint."""
import io
import re
import time
from types import SimpleNamespace

from sphtank.simulation import Progress


def _sim(steps, t, start_step, start_time, wall):
    model = SimpleNamespace(time=t, steps=steps, last_dt=1e-4, stable_dt=1e-4, scene=SimpleNamespace(name="case"))
    return SimpleNamespace(model=model, stop_time=28.0, run_start_step=start_step,
                           run_start_time=start_time, run_start_wall=time.perf_counter() - wall)


def _numbers(caplog):
    line = caplog.records[-1].getMessage()
    rate = float(re.search(r"([\d.]+) steps/s", line).group(1))
    eta = float(re.search(r"ETA ([\d.]+) s", line).group(1))
    return rate, eta


def test_rate_and_eta_of_a_resumed_run(caplog):
    caplog.set_level("INFO")
    # resumed at t = 18 s (step 150000); 20 s of wall time later 2000 steps took it to t = 19 s
    Progress(stream=io.StringIO())(_sim(152000, 19.0, 150000, 18.0, 20.0), force=True)
    rate, eta = _numbers(caplog)
    assert abs(rate - 100.0) < 1.0          # 2000 steps in 20 s, not 152000 in 20 s
    assert abs(eta - 180.0) < 2.0           # 9 s of simulated time left at 1 s per 20 s


def test_rate_and_eta_of_a_fresh_run(caplog):
    caplog.set_level("INFO")
    Progress(stream=io.StringIO())(_sim(1000, 7.0, 0, 0.0, 10.0), force=True)
    rate, eta = _numbers(caplog)
    assert abs(rate - 100.0) < 1.0
    assert abs(eta - 30.0) < 0.5            # a quarter done in 10 s
