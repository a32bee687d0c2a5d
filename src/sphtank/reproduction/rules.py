"""What the workflow's scripts share: a log that holds the traceback of a failure, the
job's stop when Snakemake dies, and inputs read with the name of the rule that rebuilds
them.  Each script starts with ``rules.start(snakemake)``.
"""
from __future__ import annotations

import logging
import os
import re
import signal
import sys
import threading
import time
import traceback
from pathlib import Path

log = logging.getLogger("sphtank")

# result path patterns -> the rule that writes them (the first match wins)
PRODUCERS = (
    (r"/spread/[^/]+/[^/]+/(run|fields)(\.partial)?\.nc$", "run_replica"),
    (r"/spread/[^/]+/[^/]+/analysis\.nc$", "analyse_replica"),
    (r"/spread/[^/]+/[^/]+/case\.yaml$", "write_replica"),
    (r"/cases/[^/]+/(run|fields)(\.partial)?\.nc$", "run_case"),
    (r"/cases/[^/]+/analysis\.nc$", "analyse_case"),
    (r"/cases/[^/]+/case\.yaml$", "write_case"),
    (r"/studies/[^/]+\.nc$", "collect_study"),
    (r"/calibration/[^/]+\.json$", "calibrate_waves"),
    (r"/benchmark/runs/[^/]+\.json$", "benchmark_run"),
)


def producer(path) -> str | None:
    """The workflow rule that writes a result file, or None."""
    p = "/" + str(Path(path)).replace(os.sep, "/")
    for pattern, rule in PRODUCERS:
        if re.search(pattern, p):
            return rule
    return None


def broken_input(path, exc) -> RuntimeError:
    """The error for an input that cannot be read: what, why, and which rule rebuilds it."""
    rule = producer(path)
    how = (f"it is the output of rule {rule}: delete it and run snakemake again to rebuild it"
           if rule else "restore it from git (a committed input) or rebuild it")
    return RuntimeError(f"{path} cannot be read ({type(exc).__name__}: {exc}); {how}")


def open_dataset(path, **kwargs):
    """xarray.open_dataset (netCDF4 engine) of a workflow input, naming the rule that
    rebuilds it when the file is truncated or not netCDF."""
    import xarray as xr

    try:
        ds = xr.open_dataset(path, engine="netcdf4", **kwargs)
    except (OSError, ValueError, RuntimeError, KeyError) as exc:
        raise broken_input(path, exc) from None
    if producer(path) in ("run_case", "run_replica") and ("time" not in ds.variables or "status" not in ds.attrs):
        ds.close()
        raise broken_input(path, ValueError("no time axis or run status: not a run written by sphtank"))
    return ds


def start(smk, threads=False):
    """Set up a script's job: its log file (snakemake.log[0]) holds every message and the
    traceback of an uncaught error; the job stops (SIGTERM) when the Snakemake process
    that started it dies; with threads=True numba gets the rule's threads."""
    logging.basicConfig(filename=smk.log[0], level=logging.INFO,
                        format="%(asctime)s %(levelname)s %(message)s", force=True)

    def excepthook(kind, value, tb):
        logging.getLogger("sphtank").error("".join(traceback.format_exception(kind, value, tb)).rstrip())
        sys.__excepthook__(kind, value, tb)

    sys.excepthook = excepthook
    stop_with_parent()
    if threads:
        import numba

        numba.set_num_threads(min(int(smk.threads), numba.config.NUMBA_NUM_THREADS))
    return logging.getLogger("sphtank")


def stop_with_parent(poll_s: float = 2.0):
    """Send this process SIGTERM when its parent dies (a killed Snakemake leaves no job
    writing into results/): Linux's PR_SET_PDEATHSIG where available, and a thread that
    watches the parent's pid everywhere."""
    parent = os.getppid()
    try:
        import ctypes

        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        libc.prctl(1, int(signal.SIGTERM), 0, 0, 0)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass

    def watch():
        while True:
            time.sleep(poll_s)
            if os.getppid() != parent:
                os.kill(os.getpid(), signal.SIGTERM)
                return

    threading.Thread(target=watch, name="stop-with-parent", daemon=True).start()


__all__ = ["start", "open_dataset", "broken_input", "producer", "stop_with_parent"]
