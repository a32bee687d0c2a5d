"""sphtank.solver.kernels.cache_use: a run states whether its kernels were compiled in its own
process or loaded from numba's cache (the two can round differently: docs/performance.md), so it must tell the two apart."""
import os
import subprocess
import sys

PROBE = ("from sphtank.solver.kernels import cache_use, wendland, eos\n"
         "wendland.w(0.5, 1.0)\n"
         "eos.tait_pressure(1001.0, 1000.0, 1e5, 7.0)\n"
         "print(*cache_use())\n")


def _counts(cache_dir):
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache_dir)}
    out = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, check=True)
    loaded, compiled = map(int, out.stdout.split())
    return loaded, compiled


def test_a_cold_cache_counts_compiled_kernels_and_a_warm_one_loaded_ones(tmp_path):
    loaded, compiled = _counts(tmp_path)  # empty cache: both kernels compiled here
    assert (loaded, compiled) == (0, 2)
    loaded, compiled = _counts(tmp_path)  # the same cache, now written: both loaded
    assert (loaded, compiled) == (2, 0)
