"""numba kernels: arrays and scalars in, results written into preallocated arrays.

Nothing here allocates inside the time loop or knows about config objects; the
Python driver (sphtank.solver.model) strips those before calling.
"""


import functools


@functools.lru_cache(maxsize=None)
def _dispatchers() -> tuple:
    """Every numba dispatcher defined in sphtank.solver.kernels.* and sphtank.solver.integrators (found
    once: the set is fixed after import; each is counted where it is defined, not where
    it is imported)."""
    import importlib
    import pkgutil

    modules = [importlib.import_module(f"{__name__}.{m.name}") for m in pkgutil.iter_modules(__path__)]
    modules.append(importlib.import_module("sphtank.solver.integrators"))
    return tuple(obj for module in modules for obj in vars(module).values()
                 if hasattr(getattr(obj, "stats", None), "cache_hits")
                 and getattr(obj, "__module__", None) == module.__name__)


def cache_use() -> tuple[int, int]:
    """(loaded, compiled): how many kernel signatures this process has so far loaded from
    numba's on-disk cache and how many it compiled itself.

    A kernel compiled in the running process can round differently from the same kernel
    loaded from the cache (the pair loop's fastmath lets LLVM reassociate and contract), so
    two runs of one scene are bitwise equal only where both loaded (docs/performance.md).
    run.nc records both counts for that reason."""
    stats = [d.stats for d in _dispatchers()]
    return (sum(sum(st.cache_hits.values()) for st in stats),
            sum(sum(st.cache_misses.values()) for st in stats))
