"""numba kernels: arrays and scalars in, results written into preallocated arrays.

Nothing here allocates inside the time loop or knows about config objects; the
Python driver (sphtank.model) strips those before calling.
"""
