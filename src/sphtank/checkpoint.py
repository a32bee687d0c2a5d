"""Checkpoints: the full state of a Simulation, saved at a simulated-time interval and
restored so that a resumed run continues exactly (bitwise on one thread) where the
interrupted one stopped.

A checkpoint holds the particle arrays in their current (cell-sorted) order, the cell
and neighbour lists, the model's scalars, the wavemaker's state and what every writer
has collected.  It is written to a temporary name and renamed, so a kill during the
write leaves the previous checkpoint intact.
"""
from __future__ import annotations

import logging
import os
import pickle
from pathlib import Path

from .kernels.cells import CELL_ORDER

log = logging.getLogger("sphtank")

MODEL_ARRAYS = ("cell_of", "cell_start", "cell_fluid", "nbr", "nbr_count", "nbr_moving", "near_boundary",
                "pressure", "pr", "cs")
MODEL_SCALARS = ("time", "steps", "sorts", "evaluations", "_moved", "_last_step_move", "last_dt",
                 "stable_dt", "limits")
WAVEMAKER_STATE = ("deviation", "correction", "t_step", "last_eta_reflected", "last_signal", "stages", "resonator")


class Checkpoint:
    """Callback: save the simulation's state every `every` (a schedule) to `path`."""

    def __init__(self, path, every):
        self.path = Path(path)
        self.schedule = every

    def __call__(self, sim):
        if sim.model.steps == 0:
            return
        save(sim, self.path)


def save(sim, path):
    m = sim.model
    state = {
        "scene_hash": m.scene.hash(),
        "cell_order": CELL_ORDER,
        "f": m.p.f.copy(), "i": m.p.i.copy(),
        "arrays": {k: getattr(m, k).copy() for k in MODEL_ARRAYS},
        "scalars": {k: getattr(m, k) for k in MODEL_SCALARS},
        "wavemaker": {k: _copy(getattr(m.wavemaker, k)) for k in WAVEMAKER_STATE if hasattr(m.wavemaker, k)},
        "paddle_motion": m.paddle_motion,
        "writers": {name: w.state() for name, w in sim.outputs.items()},
        "bodies": m.bodies.state() if m.bodies is not None else {},
        "wall_time": sim.elapsed(),
    }
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    with open(tmp, "wb") as fh:
        pickle.dump(state, fh, protocol=pickle.HIGHEST_PROTOCOL)
    os.replace(tmp, path)
    log.info(f"checkpoint at t = {m.time:.4f} s, step {m.steps} -> {path}")


def restore(sim, path) -> bool:
    """Load a checkpoint into a freshly built simulation of the same scene.  Returns False
    (and leaves the simulation untouched) when there is none or it belongs to another scene."""
    path = Path(path)
    if not path.exists():
        return False
    with open(path, "rb") as fh:
        state = pickle.load(fh)
    m = sim.model
    if state["scene_hash"] != m.scene.hash():
        log.warning(f"{path} belongs to another version of the scene ({state['scene_hash']} != "
                    f"{m.scene.hash()}): starting from t = 0")
        return False
    if state["f"].shape != m.p.f.shape:
        return False
    m.p.f[:] = state["f"]
    m.p.i[:] = state["i"]
    for k, v in state["arrays"].items():
        a = getattr(m, k)
        if a.shape != v.shape:
            setattr(m, k, v.copy())
        else:
            a[...] = v
    for k, v in state["scalars"].items():
        setattr(m, k, v)
    order = state.get("cell_order", "rows")  # no tag: written before session 18, in rows
    if order != CELL_ORDER:
        # the particles stand; the cell and neighbour lists are rebuilt in this code's order
        log.warning(f"{path}: cell lists in {order}, rebuilt in {CELL_ORDER}")
        m.sort()
    for k, v in state["wavemaker"].items():
        setattr(m.wavemaker, k, _copy(v))
    m.paddle_motion = tuple(state.get("paddle_motion", (0.0, 0.0)))
    if m.bodies is not None:
        m.bodies.load_state(state.get("bodies", {}))
        m.bodies.refresh_index(m.p)
    for name, st in state["writers"].items():
        if name in sim.outputs:
            sim.outputs[name].load_state(st)
    sim.resumed_wall_time = state["wall_time"]
    log.info(f"resumed from {path} at t = {m.time:.4f} s, step {m.steps}")
    return True


def _copy(v):
    return v.copy() if hasattr(v, "copy") else v


__all__ = ["Checkpoint", "save", "restore"]
