"""A run killed with SIGKILL and resumed from its checkpoint gives the same result as an
uninterrupted run (bitwise on one thread); interrupted writes leave nothing finished-looking."""
import os
import pickle
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import xarray as xr
import yaml

from sphtank import output, simulation
from sphtank.checkpoint import restore, save
from sphtank.model import Model


def _scene_file(tmp_path, load_case, moored=False):
    extra = {}
    if moored:  # case 2's free body on its two lines: the body's state is checkpointed too
        case2 = load_case("peng2013").raw
        extra = {"bodies": case2["bodies"], "moorings": case2["moorings"]}
    scene = load_case("still_water", numerics={"dx": 0.04}, run={"duration": 3.0},
                      output={"every": 0.02, "snapshot_times": [1.0, 3.0], "checkpoint_every": 0.25}, **extra)
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(scene.raw))
    return path


def _run(scene, out, env):
    return subprocess.Popen([sys.executable, "-m", "sphtank.cli", "run", str(scene), "--out", str(out),
                             "--quiet"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)


@pytest.mark.parametrize("moored", [False, True], ids=["still_water", "moored_body"])
def test_killed_run_resumes_to_the_uninterrupted_result(tmp_path, load_case, moored):
    scene = _scene_file(tmp_path, load_case, moored)
    env = {**os.environ, "NUMBA_NUM_THREADS": "1"}
    ref = _run(scene, tmp_path / "ref", env)
    assert ref.wait(timeout=600) == 0, ref.stderr.read().decode()
    # the same run, killed once two checkpoints exist
    proc = _run(scene, tmp_path / "cut", env)
    ckpt = tmp_path / "cut" / "checkpoint.pkl"
    t0 = time.time()
    seen = 0.0
    while time.time() - t0 < 600:
        if ckpt.exists() and ckpt.stat().st_mtime != seen:
            if seen:
                break
            seen = ckpt.stat().st_mtime
        if proc.poll() is not None:
            pytest.fail("the run finished before it could be killed")
        time.sleep(0.005)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert ckpt.exists()
    partial = tmp_path / "cut" / "run.nc"
    if partial.exists():  # a progress flush, marked as not finished
        with xr.open_dataset(partial, engine="netcdf4") as ds:
            assert ds.attrs["status"] == "running"
    again = _run(scene, tmp_path / "cut", env)
    assert again.wait(timeout=600) == 0, again.stderr.read().decode()
    assert not ckpt.exists()
    for name in ("run.nc", "fields.nc"):
        with xr.open_dataset(tmp_path / "ref" / name, engine="netcdf4") as a, \
                xr.open_dataset(tmp_path / "cut" / name, engine="netcdf4") as b:
            assert a.attrs["status"] == b.attrs["status"] == "completed"
            assert a.attrs["steps"] == b.attrs["steps"]
            for var in a.data_vars:
                np.testing.assert_array_equal(a[var].values, b[var].values, err_msg=f"{name}:{var}")


def test_interrupted_netcdf_write_leaves_no_finished_file(tmp_path, monkeypatch):
    ds = xr.Dataset({"a": ("x", np.arange(10.0))})
    target = tmp_path / "run.nc"

    def broken(self, path, *args, **kwargs):
        with open(path, "wb") as fh:  # half a file, then the job dies
            fh.write(b"CDF\x01")
        raise KeyboardInterrupt

    monkeypatch.setattr(xr.Dataset, "to_netcdf", broken)
    with pytest.raises(KeyboardInterrupt):
        output.write_netcdf(ds, target)
    assert not target.exists()
    assert list(tmp_path.iterdir()) == []


def test_interrupted_text_write_keeps_the_previous_file(tmp_path, monkeypatch):
    target = tmp_path / "table.csv"
    output.write_text("old\n", target)

    def broken(self, *args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(type(target), "write_text", broken)
    with pytest.raises(KeyboardInterrupt):
        output.write_text("new\n", target)
    monkeypatch.undo()
    assert target.read_text() == "old\n"


def test_checkpoint_in_the_row_cell_order_resumes_with_its_lists_rebuilt(tmp_path, load_case):
    """A checkpoint written before the cells ran in columns (no cell_order, lists in row
    order) resumes: the particles are kept and the cell and neighbour lists rebuilt, so
    that they are exactly those a fresh sort of the same particles gives."""
    scene = load_case("still_water", numerics={"dx": 0.04}, run={"duration": 0.2},
                      output={"snapshot_times": []})
    sim = simulation.from_scene(scene, tmp_path / "a")
    for _ in range(50):
        sim.model.advance(sim.model.prepare())
    path = tmp_path / "old.pkl"
    save(sim, path)
    with open(path, "rb") as fh:
        state = pickle.load(fh)
    del state["cell_order"]
    for name in ("cell_of", "cell_start", "nbr"):  # what the row-order lists would not match
        state["arrays"][name] = np.zeros_like(state["arrays"][name])
    with open(path, "wb") as fh:
        pickle.dump(state, fh)
    again = simulation.from_scene(scene, tmp_path / "b")
    assert restore(again, path)
    m, fresh = again.model, Model(scene)
    order_a, order_b = np.argsort(sim.model.p.pid), np.argsort(m.p.pid)  # the sort may reorder them
    np.testing.assert_array_equal(sim.model.p.f[:, order_a], m.p.f[:, order_b])
    fresh.p.f[:] = m.p.f
    fresh.p.i[:] = m.p.i
    fresh.sort()
    for name in ("cell_of", "cell_start", "nbr_count"):
        np.testing.assert_array_equal(getattr(m, name), getattr(fresh, name), err_msg=name)
    assert m.time == sim.model.time and m.steps == sim.model.steps
    again.run()  # and the resumed run finishes
    assert again.model.time == pytest.approx(0.2)
