"""How the cost of the Gibbs-Appell n-bar model grows with n (a measurement, not a test).

Notebook 07 measures n = 1..5 live; this script goes further and also times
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

from pendulum.chain import measure_cost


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
