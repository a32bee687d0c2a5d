"""A run killed with SIGKILL, or stopped by SIGTERM, and resumed from its checkpoint gives
the same result as an uninterrupted run (bitwise on one thread); interrupted writes and runs
leave nothing finished-looking; a damaged checkpoint is reported with the remedy, and a
pickle is never loaded."""
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import xarray as xr
import yaml

from sphtank.output import netcdf as output
from sphtank import simulation
from sphtank.simulation.checkpoint import restore, save


def _scene_file(tmp_path, load_case, moored=False, numerics=None):
    extra = {}
    if moored:  # case 2's free body on its two lines: the body's state is checkpointed too
        case2 = load_case("peng2013").raw
        extra = {"bodies": case2["bodies"], "moorings": case2["moorings"]}
    scene = load_case("still_water", numerics={"dx": 0.04, **(numerics or {})}, run={"duration": 3.0},
                      output={"every": 0.02, "snapshot_times": [1.0, 3.0], "checkpoint_every": 0.25}, **extra)
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(scene.raw))
    return path


def _run(scene, out, env, *extra):
    return subprocess.Popen([sys.executable, "-m", "sphtank.cli", "run", str(scene), "--out", str(out),
                             "--quiet", *extra], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)


# the one-evaluation symplectic step starts each step from the rates of the last one
# (method.md 7.6a): they, carried through the re-sorts, are part of the checkpoint
PEC = {"integrator": "symplectic_pec", "spring_substeps": True}


@pytest.mark.parametrize("moored, how, numerics", [(False, signal.SIGKILL, None), (True, signal.SIGKILL, None),
                                                   (True, signal.SIGTERM, None), (True, signal.SIGKILL, PEC)],
                         ids=["still_water_SIGKILL", "moored_body_SIGKILL", "moored_body_SIGTERM",
                              "moored_body_symplectic_pec_SIGKILL"])
def test_killed_run_resumes_to_the_uninterrupted_result(tmp_path, load_case, moored, how, numerics):
    scene = _scene_file(tmp_path, load_case, moored, numerics)
    env = {**os.environ, "NUMBA_NUM_THREADS": "1"}
    ref = _run(scene, tmp_path / "ref", env)
    assert ref.wait(timeout=600) == 0, ref.stderr.read().decode()
    # the same run, killed once two checkpoints exist
    proc = _run(scene, tmp_path / "cut", env)
    ckpt = tmp_path / "cut" / "checkpoint.npz"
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
    proc.send_signal(how)
    rc = proc.wait()
    assert ckpt.exists()
    assert not (tmp_path / "cut" / "run.nc").exists() and not (tmp_path / "cut" / "fields.nc").exists()
    partial = tmp_path / "cut" / "run.partial.nc"
    if how == signal.SIGTERM:  # a clean stop: partial outputs say so, the exit status too
        assert rc == 143, proc.stderr.read().decode()
        with xr.open_dataset(partial, engine="netcdf4") as ds:
            assert ds.attrs["status"].startswith("interrupted: SIGTERM")
    elif partial.exists():  # a progress flush, marked as not finished
        with xr.open_dataset(partial, engine="netcdf4") as ds:
            assert ds.attrs["status"] == "running"
    again = _run(scene, tmp_path / "cut", env)
    assert again.wait(timeout=600) == 0, again.stderr.read().decode()
    assert not ckpt.exists() and not partial.exists()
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


def test_damaged_checkpoint_is_reported_with_the_remedy(tmp_path, load_case):
    from sphtank.simulation.checkpoint import CheckpointError

    scene = load_case("still_water", numerics={"dx": 0.04}, run={"duration": 0.2}, output={"snapshot_times": []})
    sim = simulation.from_scene(scene, tmp_path / "a")
    for _ in range(20):
        sim.model.advance(sim.model.prepare())
    path = tmp_path / "checkpoint.npz"
    save(sim, path)
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])  # truncated: a full disk, a kill mid-copy
    with pytest.raises(CheckpointError, match="cannot be read.*delete .* or rerun with --force"):
        restore(simulation.from_scene(scene, tmp_path / "b"), path)
    # a flipped byte inside an array: the checksum catches what the archive does not
    save(sim, path)
    with np.load(path) as z:
        arrays = {k: z[k] for k in z.files}
    arrays["f"] = arrays["f"].copy()
    arrays["f"][0, 0] += 1e-9
    np.savez(path, **arrays)
    with pytest.raises(CheckpointError, match="damaged"):
        restore(simulation.from_scene(scene, tmp_path / "c"), path)


def test_a_pickle_checkpoint_is_never_loaded(tmp_path, load_case):
    # a planted checkpoint.pkl that would run code if unpickled: ignored with a warning
    scene = load_case("still_water", numerics={"dx": 0.04}, run={"duration": 0.2}, output={"snapshot_times": []})
    marker = tmp_path / "ran"
    planted = ("import os; os.system('touch " + str(marker) + "')")
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "checkpoint.pkl").write_bytes(
        b"cos\nsystem\n(S'" + f"touch {marker}".encode() + b"'\ntR.")
    sim = simulation.from_scene(scene, tmp_path / "out", checkpoints=True)
    assert sim.model.steps == 0 and not marker.exists(), planted


def test_cli_refuses_a_finished_out_and_starts_again_with_force(tmp_path, load_case):
    scene = tmp_path / "scene.yaml"
    scene.write_text(yaml.safe_dump(load_case("still_water", numerics={"dx": 0.04}, run={"duration": 0.05},
                                              output={"snapshot_times": []}).raw))
    env = {**os.environ, "NUMBA_NUM_THREADS": "1"}
    first = _run(scene, tmp_path / "out", env)
    assert first.wait(timeout=600) == 0
    stamp = (tmp_path / "out" / "run.nc").stat().st_mtime_ns
    again = _run(scene, tmp_path / "out", env)
    assert again.wait(timeout=600) == 2
    err = again.stderr.read().decode()
    assert "holds a finished run (status completed" in err and "--force" in err
    assert (tmp_path / "out" / "run.nc").stat().st_mtime_ns == stamp  # untouched
    forced = _run(scene, tmp_path / "out", env, "--force")
    assert forced.wait(timeout=600) == 0
    assert (tmp_path / "out" / "run.nc").stat().st_mtime_ns != stamp
    resume = _run(scene, tmp_path / "out2", env, "--resume")
    assert resume.wait(timeout=600) == 2 and "no interrupted run" in resume.stderr.read().decode()


def test_a_run_imports_its_kernel_modules_at_its_start_not_its_end(tmp_path, load_case, monkeypatch):
    """run.nc records how many kernels came from numba's cache, which needs every kernel
    module imported. Imported first at the run's end, a module edited during a long run
    (here: any import failing) stopped the finished run from writing anything at all."""
    import pkgutil

    from sphtank.solver import kernels

    kernels._dispatchers.cache_clear()  # as in a fresh process
    scene = load_case("still_water", numerics={"dx": 0.04}, run={"duration": 0.02},
                      output={"every": 0.01, "snapshot_times": []})
    sim = simulation.from_scene(scene, tmp_path)

    def edited_mid_run(*args, **kwargs):  # finding the kernel modules now fails
        raise ImportError("cannot import name 'x' from 'sphtank.solver.kernels.terms' (edited during the run)")

    monkeypatch.setattr(pkgutil, "iter_modules", edited_mid_run)
    sim.run()
    run = xr.open_dataset(tmp_path / "run.nc", engine="netcdf4")
    assert run.attrs["status"] == "completed" and run.sizes["time"] == 3
    assert run.attrs["numba_kernels_from_cache"] + run.attrs["numba_kernels_compiled"] > 0
