"""A run's results do not depend on numba's cache: the same short case run in a process
that compiles every kernel (an empty NUMBA_CACHE_DIR) and in one that loads them all from
that cache gives bit-identical run.nc data (issue "Nothing lost": the committed results
must not depend on whether the machine had compiled before)."""
import os
import subprocess
import sys

import numpy as np
import xarray as xr

SCENE = "config/cases/wave_tank.yaml"


def _run(out, cache):
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache), "NUMBA_NUM_THREADS": "1"}
    cmd = [sys.executable, "-m", "sphtank.cli", "run", SCENE, "--out", str(out), "--quiet",
           "--set", "numerics.dx=0.04", "--set", "run.duration=0.6", "--set", "output.snapshot_times=[]"]
    done = subprocess.run(cmd, env=env, capture_output=True, text=True,
                          cwd=os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
    assert done.returncode == 0, done.stderr
    return xr.open_dataset(out / "run.nc", engine="netcdf4").load()


def test_compiled_and_cached_kernels_give_bit_identical_runs(tmp_path):
    cold = _run(tmp_path / "cold", tmp_path / "cache")
    warm = _run(tmp_path / "warm", tmp_path / "cache")
    assert int(cold.attrs["numba_kernels_from_cache"]) == 0 and int(cold.attrs["numba_kernels_compiled"]) > 0
    assert int(warm.attrs["numba_kernels_compiled"]) == 0 and int(warm.attrs["numba_kernels_from_cache"]) > 0
    for var in ("elevation", "kinetic_energy", "max_speed", "max_density_deviation", "paddle_displacement"):
        np.testing.assert_array_equal(cold[var].values, warm[var].values, err_msg=var)
