"""numba kernels: arrays and scalars in, results written into preallocated arrays.

Nothing here allocates inside the time loop or knows about config objects; the
Python driver (sphtank.model) strips those before calling.
"""


def cache_use() -> tuple[int, int]:
    """(loaded, compiled): how many kernel signatures this process has so far loaded from
    numba's on-disk cache and how many it compiled itself.

    A kernel compiled in the running process can round differently from the same kernel
    loaded from the cache (the pair loop's fastmath lets LLVM reassociate and contract), so
    two runs of one scene are bitwise equal only where both loaded (README, engine layout).
    run.nc records both counts for that reason."""
    import importlib
    import pkgutil

    loaded = compiled = 0
    modules = [importlib.import_module(f"{__name__}.{m.name}") for m in pkgutil.iter_modules(__path__)]
    modules.append(importlib.import_module("sphtank.integrator"))
    for module in modules:
        for obj in vars(module).values():
            stats = getattr(obj, "stats", None)
            if stats is not None and hasattr(stats, "cache_hits") and getattr(obj, "__module__", None) == module.__name__:
                loaded += sum(stats.cache_hits.values())
                compiled += sum(stats.cache_misses.values())
    return loaded, compiled
