"""The digital LQR of a rig (pendulum.lab): design time and one step in Python and in C, beside a baseline.

Run: ``python benchmarks/lab.py [--rates] [--trials 100]``. Machines here vary about 3x, so each time
is quoted next to one ``pd.simulate`` of the paper's free motion over 20 s (DOP853, rtol = atol =
1e-10), timed in the same process just before it. A step is timed over 2000 calls on the counts of
a tilted start. The C is the controller's ``to_c()`` compiled by ``cc -std=c99 -O2``, timed twice:
called from Python through ``ctypes`` (mostly the call's overhead), and in a compiled loop of a
million calls, as a microcontroller would run it.

``--rates`` also prints, per preset, the catch rate over parameter errors (masses +-5 %, R_m +-10 %,
cart friction up to 10 N s/m, tilts of 2-3 degrees; notebook 10, section 7) with its 95 % Wilson
interval, and the sample times at which the redesigned controller balances every one of 20 tilted
starts of the nominal plant.
"""
import argparse
import dataclasses
import subprocess
import tempfile
from pathlib import Path

import numpy as np

import pendulum as pd
import pendulum.lab as lab

from _timing import best  # benchmarks/_timing.py, next to this script

Y0 = np.array([0.0, 2.0, 1.0, 0.0, 0.0, 0.0])
STEPS = 2000


def baseline():
    return best(lambda: pd.simulate(Y0, (0, 20), pd.PAPER), repeat=3)


def per_step(controller, counts):
    def run():
        controller.reset()
        for _ in range(STEPS):
            controller.step(counts)
    return best(run, repeat=3) / STEPS


DRIVER = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>
#include "pendulum_controller.c"
int main(void)
{
    const long counts[] = {COUNTS};
    const long reps = 1000000;
    double sink = 0.0;
    struct timespec t0, t1;
    pendulum_reset();
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (long i = 0; i < reps; ++i) sink += pendulum_step(counts);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    printf("%.6e %g\n", ((t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec)) / reps, sink);
    return 0;
}
"""


def native_step(controller, counts):
    """One ``pendulum_step`` timed in C itself (a million calls in a compiled loop), no Python in between [s]."""
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        (tmp / "pendulum_controller.c").write_text(controller.to_c())
        (tmp / "driver.c").write_text(DRIVER.replace("COUNTS", ", ".join(str(int(c)) for c in counts)))
        subprocess.run([lab.c_compiler(), "-std=c99", "-O2", "-o", str(tmp / "driver"), str(tmp / "driver.c")],
                       check=True, timeout=60)
        runs = [float(subprocess.run([str(tmp / "driver")], capture_output=True, text=True, check=True,
                                     timeout=60).stdout.split()[0]) for _ in range(3)]
    return min(runs)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rates", action="store_true", help="also the catch rates and the workable sample times")
    ap.add_argument("--trials", type=int, default=100)
    args = ap.parse_args()
    pd.simulate(Y0, (0, 1), pd.PAPER)  # warm up (load the generated code)
    lab.digital_lqr(lab.RIG)  # warm up (import python-control)
    base = baseline()
    print(f"baseline: one 20 s pd.simulate of the paper's system: {base * 1e3:.1f} ms")
    for name, rig in (("RIG", lab.RIG), ("TEACHING_RIG", lab.TEACHING_RIG)):
        t_design = best(lambda: lab.digital_lqr(rig), repeat=3)
        ctrl = lab.digital_lqr(rig)
        y = pd.upright(rig.n)
        y[1:rig.n + 1] += np.radians(2.5)
        counts = lab.encoder_counts(y, rig)
        t_py = per_step(ctrl, counts)
        line = (f"{name:13s} design {t_design * 1e3:6.1f} ms ({t_design / base:.2f} x baseline); "
                f"one step: Python {t_py * 1e6:5.1f} us ({t_py / base:.1e} x)")
        if lab.c_compiler() is not None:
            t_c = per_step(lab.compile_c(ctrl), counts)
            t_n = native_step(ctrl, counts)
            line += (f", C via ctypes {t_c * 1e6:5.1f} us, C in a C loop {t_n * 1e9:5.0f} ns "
                     f"({t_n / base:.1e} x; Python / C = {t_py / t_n:.0f})")
        else:
            line += ", C: no compiler here"
        print(line + f"; the sample time is {rig.sample_time * 1e6:.0f} us")
    if not args.rates:
        return
    for name, rig, grid in (("RIG", lab.RIG, (0.005, 0.01, 0.02, 0.05, 0.06, 0.07, 0.08, 0.1)),
                            ("TEACHING_RIG", lab.TEACHING_RIG, (0.002, 0.005, 0.01, 0.02, 0.03, 0.04, 0.05))):
        r = lab.catch_rate(lab.digital_lqr(rig), rig, args.trials, seed=7, friction=10.0)
        print(f"{name:13s} catch rate {r.caught} of {r.trials} = {r.rate:.2f}, 95 % interval [{r.low:.2f}, {r.high:.2f}]")
        caught = []
        for T in grid:
            rig_T = dataclasses.replace(rig, sample_time=T)
            starts = lab.tilted_starts(rig_T, 20, np.random.default_rng(0))
            k = int(lab.balanced(lab.closed_loop(lab.digital_lqr(rig_T), rig_T, starts, 8.0), rig_T).sum())
            caught.append(f"{T * 1e3:.0f} ms: {k}/20")
        print(f"{name:13s} redesigned at each sample time, starts balanced: " + ", ".join(caught))


if __name__ == "__main__":
    main()
