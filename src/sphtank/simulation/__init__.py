"""A simulation: a model with scheduled output writers and callbacks (checkpoints,
guards), run to its stop time; and the wave calibration, which runs simulations.

    simulation = Simulation(model, stop_time=20.0)
    simulation.outputs["series"] = TimeSeriesWriter(model, "run.nc", every=Seconds(0.01))
    simulation.run(progress=True)
"""
from sphtank.simulation.loop import (InstabilityError, Interrupted, Progress, Seconds,  # noqa: F401
                                           Simulation, SnapshotWriter, Times, TimeSeriesWriter,
                                           from_scene)

__all__ = ["InstabilityError", "Interrupted", "Progress", "Seconds", "Simulation", "SnapshotWriter", "Times",
           "TimeSeriesWriter", "from_scene"]
