"""Provenance: how a result was made (the package and library versions, the git commit
and whether the sources were edited, the CPU, the time), as the attributes every run,
analysis, study dataset and table carries.  The lowest layer: imports nothing of sphtank
but its version."""
from __future__ import annotations

import datetime as _dt
import platform
import subprocess
from pathlib import Path

import numpy as np

from sphtank import __version__


# What makes a result: the package, the workflow's rules and scripts, the config and the
# Snakefile. results/ is left out, so a campaign that leaves finished results uncommitted
# does not mark the runs after them dirty.
SOURCE_PATHS = ("src", "workflow", "config", "Snakefile")


def git_commit() -> tuple[str, bool]:
    """(commit, dirty) of the sphtank checkout, or ('unknown', False) outside git.

    dirty: a tracked file under SOURCE_PATHS differs from the commit."""
    here = Path(__file__).resolve().parent
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True,
                                text=True, timeout=5).stdout.strip()
        root = subprocess.run(["git", "rev-parse", "--show-toplevel"], cwd=here, capture_output=True,
                              text=True, timeout=5).stdout.strip()
        status = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--",
                                 *SOURCE_PATHS], cwd=root or here, capture_output=True, text=True,
                                timeout=5).stdout.strip()
        return (commit or "unknown"), bool(status)
    except (OSError, subprocess.SubprocessError):
        return "unknown", False


def cpu_name() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def utc_now() -> str:
    """The current UTC time, ISO 8601 to the second (the 'created' attribute)."""
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def provenance(scene=None) -> dict:
    """Global attributes that say how a result was made."""
    import numba
    import xarray

    commit, dirty = git_commit()
    attrs = {
        "sphtank_version": __version__,
        "git_commit": commit,
        "git_dirty": int(dirty),
        "numpy_version": np.__version__,
        "numba_version": numba.__version__,
        "xarray_version": xarray.__version__,
        "numba_threads": int(numba.get_num_threads()),
        "cpu": cpu_name(),
        "host_python": platform.python_version(),
        "created": utc_now(),
    }
    if scene is not None:
        attrs.update({"case": scene.name, "scene_hash": scene.hash(), "scene_yaml": scene.to_yaml(),
                      "dx_m": scene.numerics.dx, "h_m": scene.numerics.h, "c0_m_s": scene.c0,
                      "integrator": scene.numerics.integrator,
                      "boundary_correction": scene.numerics.boundary_correction.form})
    return attrs


# What a run's result must say of how it was made (issue "Robust"): carried from run.nc
# into every analysis, study dataset and table derived from it.
RUN_PROVENANCE = ("sphtank_version", "git_commit", "git_dirty", "numpy_version", "numba_version",
                  "numba_threads", "cpu", "scene_hash", "scene_yaml", "wall_time_s", "steps",
                  "numba_kernels_compiled", "numba_kernels_from_cache")


def run_provenance(attrs) -> dict:
    """The RUN_PROVENANCE entries of a run.nc's attributes (those present)."""
    return {k: attrs[k] for k in RUN_PROVENANCE if k in attrs}
