"""The SPH solver: particle kinds and arrays, the model (one step of a scheme), the rigid
bodies, mooring lines and wavemakers, and the numba kernels.  Imports only the scenes
and the theory below it."""
