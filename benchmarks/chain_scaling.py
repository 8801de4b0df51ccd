"""How the cost of the Gibbs-Appell n-bar model grows with n (a measurement, not a test).

Notebook 07 measures n = 1..5 live; this script goes further and also times
the code generation, every stage from scratch (SymPy's cache cleared, the
``lru_cache``s bypassed through ``__wrapped__``, no disk cache)::

    /work/venv/bin/python benchmarks/chain_scaling.py --max-n 7

Timings on a shared machine are inflated by other load; the right-hand side is
the best of three runs for that reason. The operation counts are exact.
"""
from __future__ import annotations

import argparse
import math

from pendulum.chain import measure_cost


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-n", type=int, default=6, help="largest number of bars (default 6)")
    args = parser.parse_args(argv)
    if args.max_n < 1:
        parser.error("--max-n must be >= 1")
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
