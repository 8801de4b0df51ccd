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

_XD01, _G01 = 0.5, math.pi / 3   # the cart's speed [m/s] and bar 1's angle [rad] of exercise 01.1


def _rate_for_vertical_b(xdot, gamma1, l1):
    # v_B . i = xdot + l1 cos(gamma1) gamma1dot = 0 (the hand route a mistake table can vary).
    return -xdot / (l1 * math.cos(gamma1))


@exercise("01.1", "number", unit="rad/s", rtol=1e-6, atol=1e-9,
          hint="B moves with the cart and, as bar 1 turns, on a circle about A: v_B = v_A + gamma1dot k x r_AB. "
               "Write its x0 component and set it to zero.",
          mistakes=((lambda: -_rate_for_vertical_b(_XD01, _G01, _paper().l1),
                     "the sign: with bar 1 below the rail, a counter-clockwise turn (gamma1dot > 0) carries B "
                     "towards +x, the way the cart already goes"),
                    (lambda: -_XD01 / (_paper().l1 * math.sin(_G01)),
                     "sine for cosine: B's velocity from the turn is l1 gamma1dot (cos gamma1, sin gamma1), "
                     "perpendicular to the bar"),
                    (lambda: -_XD01 / _paper().l1,
                     "only the x0 part of B's circular motion, l1 cos(gamma1) gamma1dot, can cancel the cart's speed")),
          explanation=("B moves with the cart, xdot along x0, and from bar 1's turn at l1 gamma1dot along "
                       "(cos gamma1, sin gamma1), perpendicular to the bar. The x0 parts cancel when gamma1dot = "
                       "-xdot / (l1 cos gamma1) = -1 rad/s: bar 1 turns clockwise and B moves straight down."),
          solution="""
# B's velocity is the time derivative of its position (the next section does it for every point).
v_B_x_01 = r["B"].dt(N).dot(N.x)                  # xdot + l1 cos(gamma1) gamma1dot
rate_01 = sm.Symbol("rate")
v_B_x_01 = v_B_x_01.subs({x.diff(t): 0.5, g1.diff(t): rate_01}).subs({g1: sm.pi / 3, l1: pd.PAPER.l1})
answer_01_1 = float(sm.solve(v_B_x_01, rate_01)[0])
""")
def _rate_for_joint_b_straight_down():
    """The rate gamma1dot that stops B moving along x0 while the cart runs at xdot = 0.5 m/s, gamma1 = pi/3."""
    import pendulum as pd

    # B's velocity is linear in the speeds: v_B . i = xdot dxB/dx + gamma1dot dxB/dgamma1, the
    # derivatives by central differences of the package's positions (error ~ h^2 ~ 1e-12);
    # tests/course/test_exercises.py holds it against the hand value -xdot / (l1 cos gamma1).
    h = 1e-6
    def x_B(x, g1):
        return float(pd.positions(np.array([x, g1, 0.0]), pd.PAPER)["P1"][0])
    along_x = (x_B(h, _G01) - x_B(-h, _G01)) / (2 * h)
    along_g1 = (x_B(0.0, _G01 + h) - x_B(0.0, _G01 - h)) / (2 * h)
    return float(-_XD01 * along_x / along_g1)


_Y01 = (0.0, math.pi / 2, math.pi / 2, 0.0, 1.0, 1.0)


@exercise("01.3", "number", unit="m/s", rtol=1e-5,
          hint="add the velocities of eqs. 2-4 up to the tip: v_E = v_B + gamma2dot k x r_BE.",
          explanation=("With the cart at rest and both bars horizontal and turning at 1 rad/s, B "
                       "moves straight down at l1 and E adds l2 in the same direction."),
          solution="""
# The mechanism's velocity of E, evaluated at the given state.
v_E = point["E"].vel(N)
at_01_3 = {mech.qd[0]: 0, mech.qd[1]: 1, mech.qd[2]: 1, g1: sm.pi / 2, g2: sm.pi / 2, l1: 1, l2: 1}
answer_01_3 = float(sm.sqrt(v_E.dot(v_E)).subs(at_01_3))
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


_TURN01 = ("clockwise: its turn must carry B towards -x, against the cart",
           "counter-clockwise: B must keep up with the cart",
           "either way: only the size of the rate matters")


@exercise("01.2", "choice", choices=_TURN01,
          hint="below the rail (gamma1 = pi/3) the turn moves B at l1 gamma1dot (cos gamma1, sin gamma1): which sign "
               "of gamma1dot gives an x0 part opposite to the cart's xdot = 0.5 m/s?",
          mistakes=((lambda: _TURN01[1],
                     "with bar 1 below the rail a counter-clockwise turn carries B towards +x, the way the cart "
                     "already goes: B would move along x0 faster, not stop"),
                    (lambda: _TURN01[2],
                     "the turn's part along x0, l1 cos(gamma1) gamma1dot, changes sign with gamma1dot: only one "
                     "sign can cancel the cart's speed")),
          explanation=("The turn adds l1 cos(gamma1) gamma1dot to B's velocity along x0; with cos(pi/3) > 0 it "
                       "cancels xdot > 0 only for gamma1dot < 0: bar 1 turns clockwise, B swinging back against "
                       "the cart's motion (exercise 01.1's rate is negative)."),
          solution="""
# B's x0 velocity is xdot + l1 cos(gamma1) gamma1dot: with xdot > 0 and cos(pi/3) > 0, gamma1dot < 0 (clockwise).
answer_01_2 = "clockwise: its turn must carry B towards -x, against the cart"
""")
def _bar_turns_which_way():
    """Which way bar 1 turns (exercise 01.1's rate) so that B has no velocity along x0, and why."""
    # The sign of exercise 01.1's rate (the package's positions, differentiated); the hand value
    # -xdot / (l1 cos gamma1) = -1 rad/s is negative: clockwise.
    return _TURN01[0] if _rate_for_joint_b_straight_down() < 0 else _TURN01[1]
