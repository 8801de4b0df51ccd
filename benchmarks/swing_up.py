"""Solve time of the swing-up plan, beside a baseline timed in the same run.

Run: ``python benchmarks/swing_up.py``. Machines here vary about 3x, so each
figure is quoted next to one ``pd.simulate`` of the paper's free motion over
20 s (DOP853, rtol = atol = 1e-10), timed in the same process.
"""
import time

import numpy as np

import pendulum as pd
from pendulum.analysis import swingup

from _timing import best  # benchmarks/_timing.py, next to this script


def main():
    y0 = np.array([0.0, 2.0, 1.0, 0.0, 0.0, 0.0])
    pd.simulate(y0, (0, 1), pd.PAPER)  # warm up (compile the generated code)
    base = best(lambda: pd.simulate(y0, (0, 20), pd.PAPER), repeat=3)
    plan_time = best(pd.swing_up, repeat=3)
    plan = pd.swing_up()
    gains_time = best(lambda: pd.swing_up().gains(), repeat=3)
    print(f"baseline: pd.simulate, free motion over 20 s     {base:6.2f} s")
    print(f"pd.swing_up() (BVP from the warm start)           {plan_time:6.2f} s  "
          f"({plan_time / base:.1f} baselines; {plan.bvp.nodes} mesh nodes)")
    print(f"pd.swing_up() + time-varying LQR (Riccati)        {gains_time:6.2f} s  "
          f"({gains_time / base:.1f} baselines)")
    if "--collocation" in __import__("sys").argv:
        t0 = time.perf_counter()
        col = swingup.collocate(pd.PAPER)
        dt = time.perf_counter() - t0
        print(f"collocate() from the naive guess (50 intervals)  {dt:6.2f} s  "
              f"({dt / base:.1f} baselines; {col.iterations} SLSQP iterations, success {col.success})")


if __name__ == "__main__":
    main()
