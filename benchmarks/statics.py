"""Cost of the cart-frame statics search against the spring constant k1.

Run: ``python benchmarks/statics.py``. With Figure 4b's loads and k1 from the
paper's 40 down to 0, times ``settled`` (steepest descent from eq. 22's angles,
the root the motion reaches) and ``equilibria`` (all roots within one turn),
each beside k1 = 40 in the same run and beside a baseline that does not depend on
the search (one ``pendulum.simulate`` of the same case over 20 s), so that a
machine's speed drift shows. Target: every k1 within a factor 2 of k1 = 40.
"""
import math

import numpy as np

import pendulum as pd
from pendulum.analysis import statics as eqm

from _timing import best  # benchmarks/_timing.py, next to this script

LOADS = pd.Loads(M1=-15, M2=15, Me=15, Fex=10, Fey=-30)
K1 = (40.0, 1.0, 0.1, 0.01, 1e-6, 1e-9, 0.0)


def main():
    params = {k1: pd.PAPER.replace(b1=5, b2=5, k1=k1, k2=20) for k1 in K1}
    y0 = np.array([1.0, math.pi, math.pi, 0, 0, 0])
    eqm.settled(params[40.0], LOADS)                     # imports and first-call costs
    base = best(lambda: pd.simulate(y0, (0, 20), params[40.0], LOADS, method="RK45", rtol=1e-6, atol=1e-9))
    print(f"baseline: simulate Figure 4b over 20 s (RK45, rtol 1e-6): {1e3 * base:.1f} ms")
    print(f"{'k1':>8}  {'settled [ms]':>12}  {'x k1=40':>7}  {'equilibria [ms]':>15}  {'x k1=40':>7}  roots")
    ref = None
    for k1 in K1:
        p = params[k1]
        ts = best(lambda: eqm.settled(p, LOADS, start=(math.pi, math.pi)))
        te = best(lambda: eqm.equilibria(p, LOADS))
        ref = ref or (ts, te)
        print(f"{k1:8g}  {1e3 * ts:12.2f}  {ts / ref[0]:7.2f}  {1e3 * te:15.1f}  {te / ref[1]:7.2f}  "
              f"{len(eqm.equilibria(p, LOADS)):5d}")


if __name__ == "__main__":
    main()
