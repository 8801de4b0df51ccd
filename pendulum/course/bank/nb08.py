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


def _one_bar():
    import pendulum as pd

    return pd.paper_bars(1)


@exercise("08.1", "number", unit="1/s", rtol=1e-6,
          hint="with the cart's motion prescribed the bar is a pendulum on a fixed pivot: "
               "I = m l^2 / 3 about the pivot, gravity's torque m g (l/2) sin(theta) near upright.",
          mistakes=((lambda: math.sqrt(_one_bar().g / _one_bar().l1),
                     "that is a point mass at the tip; the uniform bar's inertia is m l^2 / 3 and its "
                     "weight acts at l/2"),
                    (lambda: math.sqrt(_one_bar().g / (_one_bar().l1 / 2)),
                     "a point mass at the centre ignores the bar's inertia about its own centre")),
          explanation="About the pivot, (m l^2 / 3) theta'' = m g (l / 2) theta near upright, so the "
                      "error grows like exp(lambda t) with lambda = sqrt(3 g / (2 l)) = 3.87 1/s "
                      "for l = 1 m and g = 9.98.",
          solution="""
# A uniform bar on a fixed pivot near upright: lambda = sqrt(m g l/2 / (m l^2 / 3)).
bar = pd.paper_bars(1)
answer_08_1 = np.sqrt(3 * bar.g / (2 * bar.l1))
""")
def _pivot_rate():
    """The cart-pole's internal dynamics near upright, cart motion prescribed: the growth rate [1/s]."""
    # tests/course/test_exercises_08.py holds it against the package's linearisation (the bar row).
    p = _one_bar()
    return math.sqrt(3 * p.g / (2 * p.l1))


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
A_up, _ = pd.linearize(pd.upright(), p)
answer_08_2 = np.log(0.1 / 1e-9) / np.linalg.eigvals(A_up).real.max()
""")
def _time_to_grow():
    """Upright, open loop: time for an error of 1e-9 rad to grow to 0.1 rad [s]."""
    # tests/course/test_exercises_08.py holds it against a simulation of the linearised model.
    return math.log(0.1 / 1e-9) / _fastest_upright_rate()


@exercise("08.3", "number", unit="J", rtol=1e-6,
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
answer_08_3 = p.m1 * p.g * p.l1 + p.m2 * p.g * (2 * p.l1 + p.l2)
assert np.isclose(answer_08_3, pd.energy(pd.upright(), p) - pd.energy(pd.hanging(), p))
""")
def _swing_up_work():
    """The work Fk does from hanging at rest to upright at rest [J]."""
    # tests/course/test_exercises_08.py holds it against pd.energy at both ends.
    p = _paper()
    return p.m1 * p.g * p.l1 + p.m2 * p.g * (2 * p.l1 + p.l2)
