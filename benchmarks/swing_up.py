"""Cold planning time of the swing-up and its catch rate, beside a baseline timed in the same run.

Run: ``python benchmarks/swing_up.py [--trials 100] [--n3] [--only 3] [--store-triple]``. Machines here vary about 3x,
so each time is quoted next to one ``pd.simulate`` of the paper's free motion over 20 s (DOP853,
rtol = atol = 1e-10), timed in the same process just before it. The catch rate is the share of
``--trials`` random perturbed plants (``pendulum.analysis.catch``: masses +-8 %, lengths +-2 %,
g down to 9.81, x0 up to 0.3 m, 2 N rms during the swing) at rest upright by T + 5 s, with its
95 % Wilson score interval. Notebook 08 loads stored runs of 100 (``python -m pendulum.analysis.stored_plans
catch-paper``, ``catch-cart-pole``).
``--store-triple`` also writes the triple's cold plan to the package's data
(``pendulum.analysis.stored_plans``, which notebook 08 loads).
"""
import argparse
import time

import numpy as np

import pendulum as pd
from pendulum.analysis import catch, stored_plans

from _timing import best  # benchmarks/_timing.py, next to this script

Y0 = np.array([0.0, 2.0, 1.0, 0.0, 0.0, 0.0])


def baseline():
    return best(lambda: pd.simulate(Y0, (0, 20), pd.PAPER), repeat=3)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--trials", type=int, default=100)
    ap.add_argument("--n3", action="store_true", help="also the triple (slow)")
    ap.add_argument("--only", type=int, nargs="*", help="only these cases (0: n = 1, 1: n = 2, 2: g = 9.81, 3: n = 3)")
    ap.add_argument("--store-triple", action="store_true",
                    help="write the triple's cold plan to pendulum/analysis/data (implies --n3)")
    args = ap.parse_args()
    args.n3 = args.n3 or args.store_triple
    pd.simulate(Y0, (0, 1), pd.PAPER)  # warm up (compile the generated code)
    cases = [("n = 1, paper_bars(1)", pd.paper_bars(1), {}),
             ("n = 2, PAPER", pd.PAPER, {}),
             ("n = 2, PAPER, g = 9.81", pd.PAPER.replace(g=9.81), {})]
    if args.n3:
        # The triple needs more than the default limits: about 135 N and 2.2 m at 3.5 s.
        params, limits = stored_plans.PLANS["triple"]
        cases.append(("n = 3, paper_bars(3)", params, limits))
    if args.only:
        cases = [cases[i] for i in args.only]
    for label, params, limits in cases:
        base = baseline()
        t0 = time.perf_counter()
        plan = pd.swing_up(params, **limits)
        t_plan = time.perf_counter() - t0
        t0 = time.perf_counter()
        ctl = plan.controller()
        t_ctl = time.perf_counter() - t0
        print(f"{label}: baseline {base:.2f} s; cold plan {t_plan:.2f} s = {t_plan / base:.1f} baselines "
              f"(durations tried {', '.join(f'{T:.2f} {v}' for T, v in plan.tried)}); TVLQR {t_ctl:.2f} s "
              f"= {t_ctl / base:.1f} baselines")
        print(f"   plan: duration {plan.duration:.2f} s, |x| <= {np.abs(plan.y[0]).max():.2f} m of {plan.rail:g}, "
              f"|Fk| <= {np.abs(plan.force).max():.1f} N of {plan.force_limit:g}")
        if args.store_triple and params.n == 3:
            print(f"   stored in {stored_plans.store('triple', plan)[1]}")
        if args.trials:
            t0 = time.perf_counter()
            rate, trials = catch.catch_rate(plan, args.trials, controller=ctl)
            settles = [tr.settle for tr in trials if tr.caught]
            lo, hi = catch.wilson_interval(sum(tr.caught for tr in trials), len(trials))
            print(f"   catch rate {rate:.0%} of {args.trials} perturbed plants (95 % Wilson interval "
                  f"{lo:.1%} to {hi:.1%}); slowest settle "
                  f"{max(settles):.2f} s after T; largest |x| {max(tr.x_max for tr in trials):.2f} m "
                  f"({time.perf_counter() - t0:.0f} s)", flush=True)


if __name__ == "__main__":
    main()
