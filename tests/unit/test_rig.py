"""A body on a laboratory rig (bodies[].rig, docs/method.md 6.10): linear springs and
dampers on its degrees of freedom and extra mass on one, against the analytical solution
of a spring-mass-damper in vacuum (no fluid loads), stepped by the symplectic scheme the
structure cases use (bodies.RigidBodies.symplectic, method.md 7.6-7.7)."""
import math

import numpy as np
import pytest

from sphtank import scenes
from sphtank.solver.bodies import RigidBodies
from sphtank.solver.model import Model

from conftest import CASES

MASS, INERTIA = 80.0, 1.6  # kg/m, kg m2/m
BOX = {"name": "box", "center": [1.0, 0.55], "width": 0.4, "height": 0.2, "motion": "free",
       "mass": MASS, "inertia": INERTIA}


def _bodies(rig, dofs=("sway", "heave", "roll")) -> RigidBodies:
    scene = scenes.load(CASES / "still_water.yaml", {
        "tank": {"length": 2.0}, "numerics": {"dx": 0.04}, "probes": [], "gauges": [],
        "output": {"snapshot_times": []}, "bodies": [{**BOX, "dofs": list(dofs), "rig": rig}]})
    return Model(scene).bodies


def _free_decay(b, d, x0, dt, steps, gravity=True):
    """Displace dof d by x0 from rest and step the body alone; the dof's history."""
    b.gravity = b.gravity if gravity else 0.0
    b.loads[:] = 0.0  # in vacuum: no load from the particles
    b.q[0, d] += x0
    out = np.empty(steps + 1)
    out[0] = b.q[0, d] - b.q0[0, d]
    for n in range(steps):
        b.save()
        b.accelerations_from_loads()
        b.euler_from(0.5 * dt)
        b.accelerations_from_loads()
        b.symplectic(dt)
        out[n + 1] = b.q[0, d] - b.q0[0, d]
    return out


def _damped(t, x0, omega, zeta, offset=0.0):
    """x(t) of m x'' + c x' + k (x - offset) = 0 from x0 at rest: the analytical free decay."""
    wd = omega * math.sqrt(1.0 - zeta**2)
    a = x0 - offset
    return offset + a * np.exp(-zeta * omega * t) * (np.cos(wd * t) + zeta * omega / wd * np.sin(wd * t))


@pytest.mark.parametrize("dof, rig, mass", [
    (0, {"sway": {"stiffness": 101.9, "damping": 14.85}, "extra_mass": {"sway": 0.517}}, MASS + 0.517),
    (2, {"roll": {"stiffness": 50.0, "damping": 1.0}, "extra_mass": {"roll": 0.4}}, INERTIA + 0.4),
])
def test_a_rigs_spring_and_damper_give_the_analytical_free_decay(dof, rig, mass):
    # the rig of the laboratory section (sway: 101.9 N/m and 14.85 N s/m per m, 0.517 kg/m of
    # carriage) and a roll spring; 3 periods, 2000 steps a period
    b = _bodies(rig, dofs=[("sway", "heave", "roll")[dof]])
    name = ("sway", "heave", "roll")[dof]
    k, c = rig[name]["stiffness"], rig[name]["damping"]
    omega, zeta = math.sqrt(k / mass), c / (2.0 * math.sqrt(k * mass))
    period = 2 * math.pi / omega
    dt = period / 2000
    x = _free_decay(b, dof, 0.01, dt, 6000)
    t = dt * np.arange(x.size)
    # the scheme's phase error over 3 periods at omega dt = pi / 1000 is about 1e-5 of the amplitude
    np.testing.assert_allclose(x, _damped(t, 0.01, omega, zeta), atol=2e-5 * 0.01)


def test_heave_on_a_spring_settles_where_the_spring_carries_the_weight():
    # in vacuum the weight M g stretches the heave spring by M g / k; the extra mass moves
    # with the body but weighs nothing
    k, c, extra = 2000.0, 40.0, 20.0
    b = _bodies({"heave": {"stiffness": k, "damping": c}, "extra_mass": {"heave": extra}}, dofs=["heave"])
    m = MASS + extra
    omega, zeta = math.sqrt(k / m), c / (2.0 * math.sqrt(k * m))
    dt = 2 * math.pi / omega / 2000
    x = _free_decay(b, 1, 0.0, dt, 6000)
    t = dt * np.arange(x.size)
    offset = -MASS * b.gravity / k
    np.testing.assert_allclose(x, _damped(t, 0.0, omega, zeta, offset), atol=1e-4 * abs(offset))


def test_a_spring_off_the_centre_of_gravity_turns_the_body():
    # a sway spring at a point 0.1 m below G: a sway displacement gives the moment r x F
    b = _bodies({"point": [1.0, 0.45], "sway": {"stiffness": 100.0}})
    b.q[0, 0] += 0.01
    b.line_forces()
    fx, fy, moment = b.rig_load[0]
    assert fx == pytest.approx(-1.0) and fy == pytest.approx(0.0, abs=1e-12)
    assert moment == pytest.approx(-0.1)  # r x F = r_x F_y - r_y F_x = 0 - (-0.1)(-1.0)


def test_a_rig_on_a_fixed_body_is_refused_before_any_compute():
    with pytest.raises(scenes.SceneError, match=r"bodies\[0\] \(box\).rig: only for a free body"):
        scenes.load(CASES / "still_water.yaml", {"gauges": [], "bodies": [
            {**BOX, "motion": "fixed", "rig": {"sway": {"stiffness": 1.0}}}]})


def test_run_nc_holds_the_rigs_force_on_the_body(tmp_path):
    """A floating box on a sway spring in still water (dx = 0.04 m, 0.3 s): run.nc's
    rig_force_x is the spring's -k sway at every output."""
    import xarray as xr

    from sphtank import simulation

    k = 500.0
    scene = scenes.load(CASES / "still_water.yaml", {
        "tank": {"length": 2.0}, "numerics": {"dx": 0.04, "integrator": "symplectic"}, "probes": [], "gauges": [],
        "run": {"duration": 0.3}, "output": {"snapshot_times": [], "every": 0.05},
        "bodies": [{"name": "box", "center": [1.0, 0.6], "width": 0.4, "height": 0.2, "motion": "free",
                    "density": 500.0, "rig": {"sway": {"stiffness": k}}}]})
    simulation.from_scene(scene, tmp_path).run()
    with xr.open_dataset(tmp_path / "run.nc", engine="netcdf4") as run:
        force = run.rig_force_x.sel(body="box").values
        np.testing.assert_allclose(force, -k * run.sway.sel(body="box").values, rtol=1e-9, atol=1e-12)
        assert "rig" in run.rig_moment.attrs["long_name"]
