"""The SPH solver: particle kinds and arrays, the model (one step of a scheme), the rigid
bodies, mooring lines and wavemakers, and the numba kernels.  Imports only the scenes
and the theory below it."""
from sphtank.solver.numba_cache import use_solver_cache

# before any kernel module defines a cached function (numba_cache.py says why)
CACHE_FOLDER = use_solver_cache()
