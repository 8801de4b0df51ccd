"""Shared by the benchmark scripts: the best of several wall-clock timings."""
import time


def best(fn, repeat=5):
    """The shortest of ``repeat`` timings of ``fn()`` [s]: the least disturbed by the rest of the machine."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def best_cold(fn, repeat=5):
    """As :func:`best`, with SymPy's cache cleared (not timed) before each run: a derivation from cold."""
    from sympy.core.cache import clear_cache

    times = []
    for _ in range(repeat):
        clear_cache()
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)
