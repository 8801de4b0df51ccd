"""Work-precision comparison of the integrators on the free double pendulum.

Energy drift (a conservation law, no reference solution needed) against
right-hand-side evaluations and wall time, for SciPy's RK45 at its defaults
(= MATLAB ode45's, which the paper used), RK45 tightened, DOP853, LSODA, Radau
and BDF. Notebook 03 shows a shorter list of the same comparison
(:data:`pendulum.analysis.energy.DEFAULT_SETTINGS`, one repetition); this script
adds tighter implicit settings and takes the best of several repetitions.
:mod:`pendulum.simulation`'s default (DOP853, ``rtol = atol = 1e-10``) was
chosen from it.

Usage::

    python benchmarks/work_precision.py [--repeats 3] [--t-end 20]
        [--y0 1 2.9416 3.1416 0 0 0] [--plot work_precision.png]

Timings depend on the machine and its load; the evaluation counts and drifts
do not.
"""
from __future__ import annotations

import argparse
import sys

from pendulum.analysis import energy as wp

EXTRA = (
    wp.Setting("RK23", 1e-6, 1e-9),
    wp.Setting("Radau", 1e-5, 1e-8),
    wp.Setting("Radau", 1e-7, 1e-10),
    wp.Setting("BDF", 1e-6, 1e-9),
    wp.Setting("BDF", 1e-8, 1e-11),
)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3, help="integrations per setting (best time kept)")
    parser.add_argument("--t-end", type=float, default=20.0, help="length of the motion [s]")
    parser.add_argument("--y0", type=float, nargs=6, default=list(wp.FREE_STATE),
                        help="initial state x g1 g2 xdot g1dot g2dot (default: pendulum.analysis.energy.FREE_STATE)")
    parser.add_argument("--plot", help="save the work-precision figure to this file")
    args = parser.parse_args(argv)

    runs = wp.work_precision(args.y0, (0.0, args.t_end), settings=wp.DEFAULT_SETTINGS + EXTRA,
                             repeats=args.repeats)
    print(f"free motion from y0 = {args.y0} over {args.t_end:g} s, best of {args.repeats}")
    print("drift = max |E(t) - E(0)| / (E(0) - E_rest) over the solver's steps\n")
    print(wp.runs_table(runs, times=True))
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        from pendulum.viz.work_precision import plot_work_precision

        plot_work_precision(runs).savefig(args.plot, dpi=100)
        print(f"\nfigure: {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
