"""Exercises of notebook 01 (kinematics): registry entries and their solutions.

Each entry computes its expected value at check time from the package or an analytic
formula; ``solution=`` is the code a student would write in the notebook (the instructor
copy inserts it between the answer cell and the check). See ``pendulum/exercises.py``.
"""
import math

import numpy as np

from pendulum.course.bank._common import paper as _paper
from pendulum.course.exercises import exercise

# 01 -- kinematics (paper: eqs. 2-13, Table 2)

_Q01 = (0.5, math.pi / 3, math.pi / 2)


@exercise("01.1", "array", shape=(2,), unit="m", rtol=1e-6, atol=1e-9,
          hint="walk A -> B -> E: each bar adds l (sin gamma, -cos gamma); gamma = 0 hangs down.",
          mistakes=((lambda: np.array([_Q01[0] + _paper().l1 * np.cos(_Q01[1]) + _paper().l2 * np.cos(_Q01[2]),
                                       _paper().l1 * np.sin(_Q01[1]) + _paper().l2 * np.sin(_Q01[2])]),
                     "sine and cosine are swapped: the angles are measured from the downward vertical"),),
          explanation=("Walk from the cart A to B and on to E: each bar adds l (sin gamma, -cos "
                       "gamma), with gamma measured from the downward vertical."),
          solution="""
# The mechanism's position vector of E, evaluated at the given coordinates.
r_E = point["E"].pos_from(O)
at_01_1 = {x: 0.5, g1: sm.pi / 3, g2: sm.pi / 2, l1: 1, l2: 1}  # Table 1: l1 = l2 = 1 m
answer_01_1 = [float(r_E.dot(N.x).subs(at_01_1)), float(r_E.dot(N.y).subs(at_01_1))]
""")
def _end_effector_position():
    """Position (x0, y0) of the end effector E at x = 0.5 m, gamma1 = pi/3, gamma2 = pi/2 (Table 1 lengths)."""
    import pendulum as pd

    # The package's positions; tests/course/test_exercises.py holds them against the hand formula
    # E = A + l1 (sin g1, -cos g1) + l2 (sin g2, -cos g2).
    return np.asarray(pd.positions(np.array(_Q01), pd.PAPER)["P2"], dtype=float)


_Y01 = (0.0, math.pi / 2, math.pi / 2, 0.0, 1.0, 1.0)


@exercise("01.2", "number", unit="m/s", rtol=1e-5,
          hint="add the velocities of eqs. 2-4 up to the tip: v_E = v_B + gamma2dot k x r_BE.",
          explanation=("With the cart at rest and both bars horizontal and turning at 1 rad/s, B "
                       "moves straight down at l1 and E adds l2 in the same direction."),
          solution="""
# The mechanism's velocity of E, evaluated at the given state.
v_E = point["E"].vel(N)
at_01_2 = {mech.qd[0]: 0, mech.qd[1]: 1, mech.qd[2]: 1, g1: sm.pi / 2, g2: sm.pi / 2, l1: 1, l2: 1}
answer_01_2 = float(sm.sqrt(v_E.dot(v_E)).subs(at_01_2))
""")
def _end_effector_speed():
    """Speed |v_E| of the end effector with both bars horizontal (gamma = pi/2) turning at 1 rad/s, cart at rest."""
    import pendulum as pd

    # The package's positions differentiated along the motion (central
    # difference, error ~ h^2 ~ 1e-10): independent of eqs. 2-4 typed by hand.
    y = np.array(_Y01)
    q, qd, h = y[:3], y[3:], 1e-5
    ahead = pd.positions(q + h * qd, pd.PAPER)["P2"]
    behind = pd.positions(q - h * qd, pd.PAPER)["P2"]
    return float(np.hypot(*((np.asarray(ahead) - np.asarray(behind)) / (2 * h))))
