"""The rigid-body update formulas (bodies.RigidBodies.verlet / symplectic, method.md 7.4-7.7)
on a body on a linear spring in vacuum: why moored scenes use the symplectic scheme.

Case 2's box on its lines rings at 14-22 Hz (the lines' stiffness against the body and
its added mass, omega dt about 0.02-0.05 at dt = 2.4e-4 s).  With the Verlet scheme that
ringing grows from rest even in still water (1 to 19 N/m over 20 s at dx = 0.02) and
fills the tensions of a wave run; with the symplectic scheme it stays at 1-2 N/m."""
import numpy as np

from sphtank.solver.bodies import RigidBodies


def _oscillator(omega):
    b = object.__new__(RigidBodies)
    b.q = np.array([[1e-3, 0.0, 0.0]])
    b.v = np.zeros((1, 3))
    b.v_previous = np.zeros((1, 3))
    b.q_o = np.zeros((1, 3))
    b.v_o = np.zeros((1, 3))
    b.acc = np.zeros((1, 3))
    return b


def _energy(b, omega):
    return 0.5 * (b.v[0, 0] ** 2 + omega**2 * b.q[0, 0] ** 2)


def _run(scheme, omega, dt, steps, reset_every=40):
    b = _oscillator(omega)
    e0 = _energy(b, omega)
    for n in range(steps):
        if scheme == "verlet":
            b.acc[0, 0] = -omega**2 * b.q[0, 0]
            b.verlet(dt, n % reset_every == 0)
        else:  # the two stages of (7.6-7.7), the force evaluated at the half step
            b.save()
            b.acc[0, 0] = -omega**2 * b.q[0, 0]
            b.euler_from(0.5 * dt)
            b.acc[0, 0] = -omega**2 * b.q[0, 0]
            b.symplectic(dt)
    return _energy(b, omega) / e0


def test_symplectic_keeps_a_springs_energy_where_verlet_gains():
    # omega dt = 0.048: the lines' mode of case 2 (about 200 rad/s dry) at its time step
    omega, dt, steps = 200.0, 2.4e-4, 100_000  # 24 s, 760 periods
    assert abs(_run("symplectic", omega, dt, steps) - 1.0) < 1e-3
    assert _run("verlet", omega, dt, steps) > 2.0  # measured 2.7
