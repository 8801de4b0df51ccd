"""How the cost of the Gibbs-Appell n-bar model grows with n (a measurement, not a test).

Notebook 07 times n = 1..5 in the student's kernel (warm SymPy cache); this script goes further and also times
the code generation, every stage from scratch (SymPy's cache cleared, the
``lru_cache``s bypassed through ``__wrapped__``, no disk cache)::

    /work/venv/bin/python benchmarks/chain_scaling.py --max-n 7
    /work/venv/bin/python benchmarks/chain_scaling.py --stages --max-n 7

``--stages`` splits the Gibbs-Appell derivation into its parts (inertia
forces, active forces, ``expand``, and the split of the residual into
``M = d residual / d qdd`` and ``f``), to show which part grows fastest.
Timings on a shared machine are inflated by other load; the right-hand side is
the best of three runs for that reason. The operation counts are exact.
"""
from __future__ import annotations

import argparse
import math
import time

import numpy as np

import pendulum as pd
from pendulum.model import Model, model_for
from pendulum.symbolic.codegen import expression_size



# Clears SymPy's global cache to time each stage from cold: fine in a benchmark process,
# not in a student's kernel (which is why this lives here and not in the package).
def _first_call_seconds(fn, n):
    """Seconds to compute ``fn(n)`` from scratch, leaving the result in ``fn``'s cache.

    SymPy's own cache is cleared first. If ``n`` is already in ``fn``'s
    ``lru_cache`` (the call was not a miss), the work is done again through
    ``fn.__wrapped__``, so a cache hit is never reported as a cost.
    """
    from sympy.core.cache import clear_cache

    clear_cache()
    misses = fn.cache_info().misses
    start = time.perf_counter()
    fn(n)
    seconds = time.perf_counter() - start
    if fn.cache_info().misses == misses:
        clear_cache()
        start = time.perf_counter()
        fn.__wrapped__(n)
        seconds = time.perf_counter() - start
    return seconds


def measure_cost(n, *, codegen=False, rhs_calls=2000, repeats=3):
    """Wall-clock cost of each stage for ``n`` bars, never from a cache.

    The mechanism (:func:`~pendulum.symbolic.mechanism.cart_chain`) and its Gibbs-Appell
    equations (:func:`~pendulum.symbolic.gibbs_appell.equations_of_motion`) are timed
    one after the other, each after clearing SymPy's cache and each either as
    the call that fills its ``lru_cache`` or, if that was filled before,
    through ``__wrapped__`` (so calling this twice costs the derivation twice
    but never times a lookup). With ``codegen=True`` the code generation is
    timed too, with ``Model(n, use_cache=False)`` (no disk cache).

    Parameters
    ----------
    n : int
    codegen : bool, optional
        Also time the code generation (``cse`` and source of every generated
        function: a few seconds for ``n = 5``). Otherwise the right-hand side
        is that of :func:`pendulum.model_for` (disk-cached).
    rhs_calls, repeats : int, optional
        The ``solve_ivp`` right-hand side is timed as the best of ``repeats``
        runs of ``rhs_calls`` calls (the best run is the least disturbed by
        other load on the machine).

    Returns
    -------
    dict
        ``n``; ``mechanism_s`` (bodies, points and loads), ``equations_s``
        (Gibbs-Appell, paper eq. 1, expanded), ``derivation_s`` (their sum),
        ``codegen_s`` (``None`` unless ``codegen``), ``rhs_us`` (one call,
        microseconds); ``ops_before``, ``ops_after`` from :func:`expression_size`.
    """
    from pendulum.symbolic.gibbs_appell import equations_of_motion
    from pendulum.symbolic.mechanism import cart_chain

    if rhs_calls < 1 or repeats < 1:
        raise ValueError(f"rhs_calls and repeats must be >= 1, got {rhs_calls}, {repeats}")
    mechanism_s = _first_call_seconds(cart_chain, n)
    equations_s = _first_call_seconds(equations_of_motion, n)
    codegen_s = None
    if codegen:
        from sympy.core.cache import clear_cache

        clear_cache()
        start = time.perf_counter()
        model = Model(n, use_cache=False)
        codegen_s = time.perf_counter() - start
    else:
        model = model_for(n)

    params = pd.Parameters.uniform(n, g=9.81, ma=1.0, m=1.0, l=1.0, k=1.0, b=0.1)
    f = model.rhs_function(params)
    y = np.linspace(0.1, 0.9, 2 * (n + 1))
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(rhs_calls):
            f(0.0, y)
        best = min(best, time.perf_counter() - start)
    before, after = expression_size(n)
    return {"n": n, "mechanism_s": mechanism_s, "equations_s": equations_s,
            "derivation_s": mechanism_s + equations_s, "codegen_s": codegen_s,
            "rhs_us": best / rhs_calls * 1e6, "ops_before": before, "ops_after": after}


def stages(max_n):
    """Time the parts of :func:`pendulum.symbolic.gibbs_appell.equations_of_motion` (method eq1)."""
    import sympy as sm
    from sympy.core.cache import clear_cache

    from pendulum.symbolic import gibbs_appell as ga
    from pendulum.symbolic.mechanism import cart_chain

    print(f"{'n':>2} {'inertia s':>9} {'active s':>8} {'expand s':>8} {'split s':>8} {'terms':>6}")
    for n in range(1, max_n + 1):
        mech = cart_chain.__wrapped__(n)
        clear_cache()
        t0 = time.perf_counter()
        lhs = ga.generalized_inertia_forces(mech)
        t1 = time.perf_counter()
        rhs = ga.generalized_active_forces(mech)
        t2 = time.perf_counter()
        residual = sm.expand(lhs - rhs)
        t3 = time.perf_counter()
        ga._split(residual, mech.qdd)
        t4 = time.perf_counter()
        terms = sum(len(sm.Add.make_args(e)) for e in residual)
        print(f"{n:2d} {t1 - t0:9.3f} {t2 - t1:8.3f} {t3 - t2:8.3f} {t4 - t3:8.3f} {terms:6d}", flush=True)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-n", type=int, default=6, help="largest number of bars (default 6)")
    parser.add_argument("--stages", action="store_true", help="time the parts of the derivation instead")
    args = parser.parse_args(argv)
    if args.max_n < 1:
        parser.error("--max-n must be >= 1")
    if args.stages:
        stages(args.max_n)
        return
    rows = []
    print(f"{'n':>2} {'mechanism s':>11} {'equations s':>11} {'codegen s':>9} "
          f"{'rhs us':>7} {'ops tree':>8} {'ops cse':>7}")
    for n in range(1, args.max_n + 1):
        r = measure_cost(n, codegen=True)
        rows.append(r)
        print(f"{n:2d} {r['mechanism_s']:11.3f} {r['equations_s']:11.3f} {r['codegen_s']:9.3f} "
              f"{r['rhs_us']:7.2f} {r['ops_before']:8d} {r['ops_after']:7d}", flush=True)
    if len(rows) >= 2:
        a, b = rows[-2], rows[-1]
        slope = lambda key: math.log(b[key] / a[key]) / math.log(b["n"] / a["n"])
        print(f"local exponents p (cost ~ n^p) between n = {a['n']} and {b['n']}: "
              + ", ".join(f"{key} {slope(key):.2f}" for key in
                          ("equations_s", "codegen_s", "rhs_us", "ops_before", "ops_after")))


if __name__ == "__main__":
    main()
