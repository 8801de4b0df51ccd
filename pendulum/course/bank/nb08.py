"""Exercises of notebook 08 (swing-up): registry entries and their solutions.

Each entry computes its expected value at check time from the package or an analytic
formula; ``solution=`` is the code a student would write in the notebook (the instructor
copy inserts it between the answer cell and the check). See ``pendulum/exercises.py``.
"""
import math

import numpy as np

from pendulum.course.bank._common import paper as _paper
from pendulum.course.exercises import exercise

# 08 -- swing-up (beyond the paper)


@exercise("08.1", "number", unit="J", rtol=1e-6,
          hint="no dampers, and at rest at both ends: the work of Fk is the change of potential energy. "
               "How far does each bar's centre rise?",
          mistakes=((lambda: _paper().g * (_paper().m1 * _paper().l1 + _paper().m2 * _paper().l2),
                     "bar 2's centre rises by more than l2: it is carried up by bar 1 too, "
                     "from -(l1 + l2/2) to +(l1 + l2/2)"),),
          explanation="Without dampers E changes only by the work of the loads, and at rest at both ends "
                      "E is potential only. Bar 1's centre rises from -l1/2 to +l1/2, bar 2's from "
                      "-(l1 + l2/2) to +(l1 + l2/2): W = m1 g l1 + m2 g (2 l1 + l2).",
          solution="""
# Work = change of potential energy (no dampers, at rest at both ends).
answer_08_1 = p.m1 * p.g * p.l1 + p.m2 * p.g * (2 * p.l1 + p.l2)
assert np.isclose(answer_08_1, pd.energy(plan.y_final, p) - pd.energy(pd.hanging(), p))
""")
def _swing_up_work():
    """The work Fk does from hanging at rest to upright at rest [J]."""
    # tests/course/test_exercises_08.py holds it against pd.energy at both ends and the plan's feed-forward work.
    p = _paper()
    return p.m1 * p.g * p.l1 + p.m2 * p.g * (2 * p.l1 + p.l2)


def _fastest_upright_rate():
    import pendulum as pd

    A, _ = pd.linearize(pd.upright(), pd.PAPER)
    return float(np.linalg.eigvals(A).real.max())


@exercise("08.2", "number", unit="s", rtol=1e-3,
          hint="near upright an error grows like exp(lambda t), with lambda the largest eigenvalue of "
               "the upright A (notebook 06).",
          mistakes=((lambda: math.log(1e8), "divide by the growth rate lambda: exp(lambda t) = 1e8"),),
          explanation="Near upright without feedback the fastest mode grows like exp(lambda t), "
                      "lambda = 8.75 1/s for Table 1; from 1e-9 to 0.1 rad is a factor 1e8, so "
                      "t = ln(1e8) / lambda, about 2.1 s.",
          solution="""
# exp(lambda t) = 0.1 / 1e-9 with lambda the largest eigenvalue of the upright linearisation.
A_up, _ = pd.linearize(plan.y_final, p)
answer_08_2 = np.log(0.1 / 1e-9) / np.linalg.eigvals(A_up).real.max()
""")
def _time_to_grow():
    """Upright, open loop: time for an error of 1e-9 rad to grow to 0.1 rad [s]."""
    # tests/course/test_exercises_08.py holds it against a simulation of the linearised model.
    return math.log(0.1 / 1e-9) / _fastest_upright_rate()


@exercise("08.3", "number", unit="N/m", rtol=1e-6,
          hint="notebook 06, section 3: A's first column is zero, so the (x, x) entry of the Riccati "
               "equation fixes |K_x| = sqrt(Q_xx / R).",
          mistakes=((lambda: 100.0, "K_x = sqrt(Q_xx / R), not Q_xx / R"),
                    (lambda: -10.0, "the size is right; the sign is that of notebook 06's K_x = +1")),
          explanation="K(duration) is the upright gain, and for the upright LQR the (x, x) entry of the "
                      "Riccati equation reads -(S B)_x^2 / R + Q_xx = 0 (no force depends on x), so "
                      "|K_x| = sqrt(Q_xx / R) = sqrt(100) = 10, with the sign of notebook 06's gain.",
          solution="""
# |K_x| = sqrt(Q_xx / R), the sign as in notebook 06 (K_x = +1 for Q = I).
answer_08_3 = np.sqrt(swingup.TRACKING_Q[0, 0] / 1.0)
""")
def _terminal_cart_gain():
    """K_x of the time-varying gain at t = duration, for Q_xx = 100 and R = 1 [N/m]."""
    # tests/course/test_exercises_08.py holds it against the Riccati integration's K(duration).
    from pendulum.analysis.swingup import TRACKING_Q

    return math.sqrt(TRACKING_Q[0, 0] / 1.0)
