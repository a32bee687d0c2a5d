"""The particle noise of a pressure snapshot (analysis.noise.field_pressure_noise, the
numerics issue's Fig. 16 measure): a smooth wave field under the hydrostatic pressure reads
near zero, the same with particle-to-particle noise of a known rms reads that rms."""
import numpy as np
import pytest

from sphtank.analysis.noise import field_pressure_noise

RHO0, G, D, T = 1000.0, 9.81, 0.6, 1.0
DX, K, A = 0.02, 2 * np.pi / 1.54, 400.0  # m, 1/m, Pa: the study's T = 1 s wave at the surface


def _snapshots(noise_pa, seed=1):
    rng = np.random.default_rng(seed)
    gx, gy = np.meshgrid(np.arange(0.01, 3.0, DX), np.arange(0.01, D, DX))
    x, y = gx.ravel(), gy.ravel()
    times = 14.0 + 0.25 * T * np.arange(4)
    ps = [RHO0 * G * (D - y) + A * np.cosh(K * y) / np.cosh(K * D) * np.cos(K * x - 2 * np.pi * t / T)
          + noise_pa * rng.standard_normal(x.size) for t in times]
    return times, [x] * 4, [y] * 4, ps


def test_a_smooth_wave_field_has_no_particle_noise():
    rms, n = field_pressure_noise(*_snapshots(0.0), T, D, RHO0, G, bin_size=0.06)
    # what is left is the wave's own variation inside a 6 cm bin: A k b / sqrt(12) at most
    assert rms < A * K * 0.06 / np.sqrt(12) and n > 10_000


@pytest.mark.parametrize("sigma", [100.0, 1000.0])
def test_particle_noise_reads_its_rms(sigma):
    rms, _ = field_pressure_noise(*_snapshots(sigma), T, D, RHO0, G, bin_size=0.06)
    # 9 particles a bin: the bin means take a ninth of the variance, and the smooth part adds
    # at most the noise-free value in quadrature
    assert rms == pytest.approx(sigma * np.sqrt(1 - 1 / 9), rel=0.05, abs=40.0)
