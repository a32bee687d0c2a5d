"""Checkpoints: the full state of a Simulation, saved at a simulated-time interval and
restored so that a resumed run continues exactly (bitwise on one thread) where the
interrupted one stopped.

A checkpoint is a numpy .npz archive of plain arrays (never a pickle: loading one runs
no code): the particle arrays in their current (cell-sorted) order, the cell and
neighbour lists, the model's scalars, the wavemaker's and the bodies' state and what
every writer has collected, with a format version, the scene's hash and a checksum of
its contents.  It is written to a temporary name and renamed, so a kill during the write
leaves the previous checkpoint intact; one that cannot be read is reported with the
remedy (CheckpointError), one of another scene or format is ignored with a warning.
"""
from __future__ import annotations

import hashlib
import logging
import os
import zipfile
from pathlib import Path

import numpy as np

from sphtank.solver.kernels.cells import CELL_ORDER

log = logging.getLogger("sphtank")

FORMAT = 6  # 1 was a pickle (before 2026-12), 2 named p/rho^2 "pr", 3 had no ghost offsets, 4 a fixed skin
            # and cells sized for it, 5 no rates; a run finding an older one starts from t = 0
NAME = "checkpoint.npz"
MODEL_ARRAYS = ("cell_of", "cell_start", "cell_fluid", "nbr", "nbr_count", "nbr_moving", "near_boundary",
                "pressure", "p_over_rho2", "cs", "x_sorted", "y_sorted", "rate_rows")
MODEL_SCALARS = ("time", "steps", "sorts", "evaluations", "_moved", "_last_step_move", "last_dt",
                 "stable_dt", "skin", "steps_at_sort", "rates_current")
WAVEMAKER_STATE = ("deviation", "correction", "t_step", "last_eta_reflected", "last_signal", "stages",
                   "resonator")


class CheckpointError(RuntimeError):
    """A checkpoint that exists but cannot be used; the message says what to do."""


class Checkpoint:
    """Callback: save the simulation's state every `every` (a schedule) to `path`."""

    def __init__(self, path, every):
        self.path = Path(path)
        self.schedule = every

    def __call__(self, sim):
        if sim.model.steps == 0:
            return
        save(sim, self.path)


def _flatten(state: dict) -> dict:
    """Nested dicts of arrays, scalars and lists of rows -> {'a/b/c': ndarray}."""
    out = {}

    def walk(node, key):
        if isinstance(node, dict):
            out[key + "/__keys__"] = np.array(sorted(map(str, node)), dtype=str)
            for k, v in node.items():
                walk(v, f"{key}/{k}")
        elif isinstance(node, list):
            out[key + "/__list__"] = np.array([len(node)])
            if node:
                out[key] = np.stack([np.asarray(v) for v in node])
        else:
            out[key] = np.asarray(node)

    for k, v in state.items():
        walk(v, k)
    return out


def _unflatten(arrays: dict, key: str):
    if key + "/__keys__" in arrays:
        return {k: _unflatten(arrays, f"{key}/{k}") for k in arrays[key + "/__keys__"].tolist()}
    if key + "/__list__" in arrays:
        n = int(arrays[key + "/__list__"][0])
        return [row for row in arrays[key]] if n else []
    return arrays[key]


def _checksum(arrays: dict) -> str:
    h = hashlib.sha256()
    for k in sorted(arrays):
        a = np.ascontiguousarray(arrays[k])
        h.update(k.encode())
        h.update(str(a.dtype).encode() + str(a.shape).encode())
        h.update(a.tobytes())
    return h.hexdigest()


def save(sim, path):
    m = sim.model
    state = {
        "f": m.particles.f, "i": m.particles.i,
        "arrays": {k: getattr(m, k) for k in MODEL_ARRAYS},
        "scalars": {k: getattr(m, k) for k in MODEL_SCALARS},
        "limits": np.asarray(m.limits, dtype=float),
        "paddle_motion": np.asarray(m.paddle_motion, dtype=float),
        "wavemaker": {k: getattr(m.wavemaker, k) for k in WAVEMAKER_STATE if hasattr(m.wavemaker, k)},
        "writers": {name: w.state() for name, w in sim.outputs.items()},
        "bodies": m.bodies.state() if m.bodies is not None else {},
        "wall_time": sim.elapsed(),
    }
    arrays = _flatten(state)
    meta = {"format": np.array(FORMAT), "scene_hash": np.array(m.scene.hash()),
            "cell_order": np.array(CELL_ORDER), "checksum": np.array(_checksum(arrays))}
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        with open(tmp, "wb") as fh:
            np.savez(fh, **{f"meta/{k}": v for k, v in meta.items()}, **arrays)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    log.info(f"checkpoint at t = {m.time:.4f} s, step {m.steps} -> {path}")


def read(path) -> tuple[dict, dict]:
    """(meta, arrays) of a checkpoint file; CheckpointError when it cannot be read or its
    contents do not match their checksum."""
    path = Path(path)
    remedy = (f"delete {path} to start the case again from t = 0, or rerun with --force "
              "(sphtank run), which does that")
    try:
        with np.load(path, allow_pickle=False) as z:
            data = {k: z[k] for k in z.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile, KeyError) as exc:
        raise CheckpointError(f"checkpoint {path} cannot be read ({type(exc).__name__}: {exc}); {remedy}") from None
    meta = {k[len("meta/"):]: data.pop(k) for k in list(data) if k.startswith("meta/")}
    if "format" not in meta or "checksum" not in meta:
        raise CheckpointError(f"checkpoint {path} is not a sphtank checkpoint (no format or checksum); {remedy}")
    if str(meta["checksum"]) != _checksum(data):
        raise CheckpointError(f"checkpoint {path} is damaged (its contents do not match their checksum); {remedy}")
    return meta, data


def restore(sim, path) -> bool:
    """Load a checkpoint into a freshly built simulation of the same scene.  Returns False
    (and leaves the simulation untouched) when there is none, or it belongs to another
    scene or checkpoint format (a warning says which); raises CheckpointError when it
    cannot be read."""
    path = Path(path)
    old = path.with_suffix(".pkl")
    if old.exists():
        log.warning(f"{old}: a checkpoint of the old pickle format, not read (a pickle can run code); "
                    "the run starts from t = 0")
    if not path.exists():
        return False
    meta, data = read(path)
    m = sim.model
    if int(meta["format"]) != FORMAT:
        log.warning(f"{path}: checkpoint format {int(meta['format'])}, this code reads {FORMAT}: starting from t = 0")
        return False
    if str(meta["scene_hash"]) != m.scene.hash():
        log.warning(f"{path} belongs to another version of the scene ({meta['scene_hash']} != "
                    f"{m.scene.hash()}): starting from t = 0")
        return False
    if data["f"].shape != m.particles.f.shape:
        log.warning(f"{path}: {data['f'].shape[1]} particles, the scene has {m.particles.f.shape[1]}: starting from t = 0")
        return False
    state = {k: _unflatten(data, k) for k in ("arrays", "scalars", "wavemaker", "writers", "bodies")}
    m.particles.f[:] = data["f"]
    m.particles.i[:] = data["i"]
    for k, v in state["arrays"].items():
        a = getattr(m, k)
        if a.shape != v.shape:
            setattr(m, k, v.copy())
        else:
            a[...] = v
    for k, v in state["scalars"].items():
        setattr(m, k, type(getattr(m, k))(v) if not isinstance(getattr(m, k), float) else float(v))
    m.limits = tuple(float(v) for v in data["limits"])
    m.paddle_motion = tuple(float(v) for v in data["paddle_motion"])
    if str(meta["cell_order"]) != CELL_ORDER:
        log.warning(f"{path}: cell lists in {meta['cell_order']}, rebuilt in {CELL_ORDER}")
        m.sort()
    for k, v in state["wavemaker"].items():
        cur = getattr(m.wavemaker, k)
        setattr(m.wavemaker, k, v.copy() if isinstance(cur, np.ndarray) else type(cur)(v))
    if m.bodies is not None:
        m.bodies.load_state(state["bodies"])
        m.bodies.refresh_index(m.particles)
    for name, st in state["writers"].items():
        if name in sim.outputs:
            sim.outputs[name].load_state(st)
    sim.resumed_wall_time = float(data["wall_time"])
    log.info(f"resumed from {path} at t = {m.time:.4f} s, step {m.steps}")
    return True


__all__ = ["Checkpoint", "CheckpointError", "save", "read", "restore", "NAME"]
