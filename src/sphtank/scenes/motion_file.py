"""A paddle motion logged by a laboratory: the file format and its checks."""
from __future__ import annotations

from pathlib import Path

import numpy as np


def read_motion_file(path):
    """Read and check a paddle time series; raises ValueError naming what is wrong."""
    path = Path(path)
    if not path.exists():
        raise ValueError(f"wavemaker.motion_file = {str(path)!r}: file does not exist")
    text = path.read_text().replace(",", " ")
    rows = [line.split("#", 1)[0].split() for line in text.splitlines()]
    rows = [r for r in rows if r]
    try:
        data = np.array([[float(v) for v in r[:2]] for r in rows])
    except ValueError:
        raise ValueError(f"wavemaker.motion_file = {str(path)!r}: every line must hold two numbers "
                         "(time in s, displacement in m or angle in rad)") from None
    if data.ndim != 2 or data.shape[0] < 4 or data.shape[1] != 2:
        raise ValueError(f"wavemaker.motion_file = {str(path)!r}: needs at least 4 rows of (time, value)")
    if not np.all(np.isfinite(data)):
        bad = int(np.flatnonzero(~np.all(np.isfinite(data), axis=1))[0])
        raise ValueError(f"wavemaker.motion_file = {str(path)!r}: row {bad + 1} holds NaN or inf")
    if np.any(np.diff(data[:, 0]) <= 0):
        bad = int(np.flatnonzero(np.diff(data[:, 0]) <= 0)[0])
        raise ValueError(f"wavemaker.motion_file = {str(path)!r}: times must increase; row {bad + 2} "
                         f"(t = {data[bad + 1, 0]}) does not follow row {bad + 1} (t = {data[bad, 0]})")
    return data
