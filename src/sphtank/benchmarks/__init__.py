"""Benchmarks: the engine's speed (sphtank bench), the stress scenes, run time against
error, and the absorbing paddle's reflection."""
