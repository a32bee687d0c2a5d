"""xarray datasets, atomic netCDF writes and provenance attributes."""
from __future__ import annotations

import datetime as _dt
import os
import platform
import subprocess
from pathlib import Path

import numpy as np

from . import __version__

ENCODING_FLOAT32 = {"dtype": "float32", "zlib": True, "complevel": 4, "shuffle": True}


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


def provenance_comment(attrs, yaml=True, prefix="# ") -> str:
    """'# provenance: ...' (and '# scene: ...' lines holding the scene YAML) for the head of
    a CSV table derived from one run; prefix "" gives the plain lines (Markdown)."""
    a = attrs
    line = (f"{prefix}provenance: sphtank {a.get('sphtank_version', '?')}, commit {str(a.get('git_commit', '?'))[:10]}"
            f"{' (dirty)' if int(a.get('git_dirty', 0)) else ''}, scene {a.get('scene_hash', '?')}, "
            f"numpy {a.get('numpy_version', '?')}, numba {a.get('numba_version', '?')}, "
            f"{a.get('numba_threads', '?')} threads, {float(a.get('wall_time_s', float('nan'))):.0f} s wall, "
            f"{a.get('steps', '?')} steps, CPU {a.get('cpu', '?')}\n")
    if yaml and a.get("scene_yaml"):
        line += "".join(f"{prefix}scene: {row}\n" for row in str(a["scene_yaml"]).rstrip().splitlines())
    return line


def provenance_details(lines, code=False) -> str:
    """A collapsed Markdown block holding provenance lines (the end of a Markdown table):
    a list, or with code=True a code block (keeps a scene YAML's indentation)."""
    body = ("```\n" + "".join(f"{line}\n" for line in lines) + "```\n") if code else \
        "".join(f"- {line}\n" for line in lines)
    return "\n<details><summary>Provenance</summary>\n\n" + body + "\n</details>\n"


def partial_path(path: str | Path) -> Path:
    """Where a result lives until its run ends: run.nc -> run.partial.nc.  Only a run that
    completed (or stopped on an instability, which is its result) takes the final name."""
    path = Path(path)
    return path.with_name(f"{path.stem}.partial{path.suffix}")


def is_final(status: str) -> bool:
    """A run status whose outputs take their final names: completed, or failed (the guards
    stopped it; that is its result).  Running and interrupted runs stay partial."""
    return status == "completed" or status.startswith("failed")


def write_result(ds, path: str | Path, status: str, encoding: dict | None = None) -> Path:
    """Write a run's dataset under its final name when the status is final (and remove the
    partial file), under partial_path(path) otherwise."""
    path = Path(path)
    if is_final(status):
        write_netcdf(ds, path, encoding=encoding)
        partial_path(path).unlink(missing_ok=True)
        return path
    return write_netcdf(ds, partial_path(path), encoding=encoding)


def write_netcdf(ds, path: str | Path, encoding: dict | None = None) -> Path:
    """Write a dataset to a temporary name beside ``path`` and rename it when complete,
    so that an interrupted write never leaves a file that looks finished."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        ds.to_netcdf(tmp, engine="netcdf4", encoding=encoding or {})
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


def write_text(text: str, path: str | Path) -> Path:
    """Atomic text write (tables, JSON)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        tmp.write_text(text)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path
