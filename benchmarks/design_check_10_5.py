"""How long exercise 10.5's check takes per answer, beside exercise 10.4's check timed in the same run.

Run: ``python benchmarks/design_check_10_5.py``. 10.5 judges a design by one 8 s run of the rig's loop at 20 ms
(digital_lqr, then closed_loop: 400 samples of 4 fixed Runge-Kutta steps); 10.4's check runs five 8 s loops, one
per sample time. Each figure is the best of three, after one untimed call that loads the model's code.
"""
import numpy as np

import pendulum.lab as lab
from pendulum.course import exercises as ex

from _timing import best  # benchmarks/_timing.py, next to this script

BRYSON = lab.default_weights(lab.RIG)[0]
ANSWERS_10_5 = {"the solution (Bryson's Q, R = 7)": (BRYSON, 7.0), "Q = I, R = 1e-3 (passes)": (np.ones(6), 1e-3),
                "Bryson's Q, R = 0.1 (saturates)": (BRYSON, 0.1), "Q = I, R = 1 (too slow)": (np.eye(6), 1.0),
                "Bryson's Q, R = 1e-3 (unstable)": (BRYSON, 1e-3)}


def main():
    ex.verdict("10.5", ANSWERS_10_5["the solution (Bryson's Q, R = 7)"])  # untimed: imports, the model's code
    baseline = best(lambda: ex.verdict("10.4", 0.05), repeat=3)
    print(f"10.4's check (five 8 s loops), the baseline: {baseline:.2f} s")
    for name, design in ANSWERS_10_5.items():
        t = best(lambda: ex.verdict("10.5", design), repeat=3)
        print(f"10.5's check, {name:34s} {t:.2f} s  ({t / baseline:.2f} x 10.4's)")


if __name__ == "__main__":
    main()
