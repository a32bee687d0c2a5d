"""Where numba keeps the solver's compiled kernels: a folder per version of the solver's
sources.

numba's cache checks only the file that defines a cached function. A pair loop of
kernels/rates.py inlines the terms of kernels/terms.py and reads the kind codes of
kinds.py as compile-time constants, so an edit of those files alone would leave the
compiled loop of the old terms in the cache (measured: an XSPH weight changed in
terms.py did not change the rates). Keying the cache folder on a hash of every source
file of the solver makes any edit of the solver compile afresh.

The folder is <base>/<hash>, base being $NUMBA_CACHE_DIR where the user sets it, else
$XDG_CACHE_HOME/sphtank/numba (~/.cache/sphtank/numba). It must be chosen before the
first kernel is defined: sphtank/solver/__init__.py calls `use_solver_cache` first.
"""
from __future__ import annotations

import hashlib
import os
from pathlib import Path

SOLVER = Path(__file__).resolve().parent


def solver_source_hash(root: Path = SOLVER) -> str:
    """sha256 over the relative paths and contents of every .py file of the solver, hex."""
    digest = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(b"\0")
        digest.update(path.read_bytes())
        digest.update(b"\0")
    return digest.hexdigest()


def cache_base() -> Path:
    if os.environ.get("NUMBA_CACHE_DIR"):
        return Path(os.environ["NUMBA_CACHE_DIR"])
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "sphtank" / "numba"


def use_solver_cache() -> Path:
    """Point numba's cache at the folder of this version of the solver; returns it."""
    from numba.core import config

    folder = cache_base() / solver_source_hash()[:16]
    config.CACHE_DIR = str(folder)
    return folder
