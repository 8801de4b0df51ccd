"""Exercises of notebook 06 (LQR): registry entries and their solutions.

Each entry computes its expected value at check time from the package or an analytic
formula; ``solution=`` is the code a student would write in the notebook (the instructor
copy inserts it between the answer cell and the check). See ``pendulum/exercises.py``.
"""
import math

import numpy as np

from pendulum.course.bank._common import lqr_recovery as _lqr_recovery
from pendulum.course.bank._common import lqr_weights as _lqr_weights
from pendulum.course.bank._common import paper as _paper
from pendulum.course.design import Requirement, Specification, settling_time
from pendulum.course.exercises import exercise

# 06 -- LQR (paper: Linear quadratic regulator, eq. 24)

def _upright_ab():
    import pendulum as pd

    return pd.linearize(pd.upright(), pd.PAPER)


def _paper_k():
    """The gain the paper prints (eq. 24), shape (1, 6), used with Fk = -K (y - Xd)."""
    from pendulum.analysis.lqr import PAPER_K

    return np.asarray(PAPER_K, dtype=float).reshape(1, 6)


@exercise("06.1", "integer",
          hint="count the eigenvalues of A (linearized upright) with a positive real part; "
               "each bar that can fall adds one.",
          explanation=("Upright, gravity's stiffness is negative for both bars: each contributes a "
                       "real pair +-lambda, one of them unstable; the free cart adds a double zero."),
          solution="""
# Each bar can fall: one real pair +-lambda per bar; the free cart adds a double zero.
A_up, _ = pd.linearize(pd.upright(), pd.PAPER)
answer_06_1 = int(np.sum(np.linalg.eigvals(A_up).real > 1e-9))
""")
def _unstable_upright():
    """Number of unstable eigenvalues of the upright equilibrium without control."""
    # tests/course/test_exercises.py holds it at 2 by the counting argument: one real pair +-lambda per bar
    # (gravity's stiffness is negative in both angles upright), the free cart a double zero.
    A, _ = _upright_ab()
    return int(np.sum(np.linalg.eigvals(A).real > 1e-9))


_TURN06 = ("both grow", "both fall", "gamma1 grows, gamma2 falls", "gamma1 falls, gamma2 grows")


@exercise("06.2", "choice", choices=_TURN06,
          hint="the push moves the foot A towards +x and bar 1's top is left behind (towards -x). Bar 2's foot is "
               "bar 1's top: where does it go, and what does bar 2's own top, left behind too, do?",
          mistakes=((lambda: "both grow",
                     "bar 1 does tip back, but bar 2 is not welded to it: its foot B goes with bar 1's top, "
                     "towards -x, and its top is left behind, so bar 2 leans the other way"),
                    (lambda: "both fall",
                     "the push moves the cart out from under bar 1's top, which is left behind, towards -x: "
                     "gamma1 grows"),
                    (lambda: "gamma1 falls, gamma2 grows",
                     "both the other way round: the cart leaves bar 1's top behind (towards -x)")),
          explanation=("The push accelerates the foot A towards +x; bar 1's top lags, so bar 1 tips with its top "
                       "towards -x: gamma1 grows. Its top is bar 2's foot B, which therefore moves towards -x while "
                       "bar 2's top lags: bar 2 tips the other way, gamma2 falls. A push turns the two bars in "
                       "opposite senses, which is why the LQR gains on gamma1 and gamma2 have opposite signs."),
          solution="""
# The cart leaves bar 1's top behind (gamma1 grows); bar 1's top carries bar 2's foot towards -x (gamma2 falls).
answer_06_2 = "gamma1 grows, gamma2 falls"
# Check by running: the accelerations the instant a 1 N push starts, both bars upright at rest.
acc_06_2 = pd.accelerations(0.0, pd.upright(), pd.PAPER, pd.Loads(Fk=1.0))
assert acc_06_2[1] > 0 > acc_06_2[2]
""")
def _push_turns_the_bars():
    """A push Fk > 0 on the cart, both bars upright at rest: the signs of gamma1'' and gamma2'' at that instant."""
    import pendulum as pd

    # The package's accelerations; tests/course/test_exercises.py holds their signs against the hand-built
    # upright mass matrix (M0 a = e_x gives a = (7, 9, -3) / 11 for Table 1).
    acc = pd.accelerations(0.0, pd.upright(), pd.PAPER, pd.Loads(Fk=1.0))
    return {(True, True): "both grow", (False, False): "both fall", (True, False): "gamma1 grows, gamma2 falls",
            (False, True): "gamma1 falls, gamma2 grows"}[(bool(acc[1] > 0), bool(acc[2] > 0))]


_FD06 = 1.0  # [N], the constant disturbance force on the cart of exercise 06.3


@exercise("06.3", "number", unit="m", rtol=1e-6, atol=1e-9,
          hint="at rest the net horizontal force is zero, so the controller's Fk must cancel the push; "
               "at rest with the cart not accelerating the bars balance only upright. Which entry of "
               "y - Xd is left to produce Fk = -K (y - Xd)?",
          mistakes=((lambda: 0.0, "the controller does not bring the cart back to Xd: at rest the net "
                                  "horizontal force is zero, so Fk = -Fd, and only x - 1 can produce it"),
                    (lambda: -_FD06 / float(_paper_k()[0, 0]),
                     "the size is right, the direction is not: Fk = -K_x (x - 1) must pull back against the push")),
          explanation="In a steady state nothing accelerates, so the net horizontal force is zero: the "
                      "controller's Fk = -K (y - Xd) equals -Fd. With the cart at rest the bars balance only "
                      "upright, so every entry of y - Xd but x - 1 is zero, and K_x (x - 1) = Fd.",
          solution="""
# At rest nothing accelerates: Fk + Fd = 0, the bars upright, so -K_x (x - 1) = -Fd.
answer_06_3 = 1.0 / Kp[0, 0]
# Check by running: the nonlinear closed loop pushed by Fd = 1 N for 60 s (slowest pole about -0.33 1/s).
pushed = pd.simulate(Xd, (0, 60), p, pd.Loads(Fk=lambda t, y: 1.0 - (Kp @ (y - Xd))[0]))
assert np.isclose(pushed.y[0, -1] - Xd[0], answer_06_3, rtol=1e-4)
""")
def _cart_offset_under_push():
    """With the paper's gain, a constant extra force Fd = 1 N pushes the cart: how far from Xd's x = 1 does the cart settle [m]?"""
    # The linearized closed loop's steady state, (A - B K) dy + B Fd = 0 (exact for the nonlinear
    # model too: the state found is an equilibrium of it); tests/course/test_exercises.py holds it against
    # the analytic Fd / K_x and a nonlinear simulation.
    A, B = _upright_ab()
    return float(-np.linalg.solve(A - B @ _paper_k(), B[:, 0] * _FD06)[0])


# 06.4 -- a design exercise (pendulum.course.design): Q and R for the paper's machine, judged on the nonlinear model.

_PUSH06 = 0.1        # [rad], bar 1 knocked off upright (at rest), the start of exercise 06.4
_SETTLE06 = 2.0      # [s], the settling time asked
_BAND06 = (0.01, 0.05)  # settled: both angles within 0.01 rad (10 % of the push), the cart within 0.05 m of x = 1
_RAIL06 = 0.25       # [m], the cart must stay within x = 1 +- 0.25 m
_FMAX06 = 50.0       # [N], the force the machine can give (its weight, (ma + m1 + m2) g = 49.9 N, rounded)
_HORIZON06 = 6.0     # [s], the run: three times the settling time asked
_WEIGHTS06 = (0.0, 1e8)   # the range of each weight in Q; R in _R06
_R06 = (1e-6, 1e6)


def _design_weights(design):
    """``(Q, R)`` from a student's ``(Q, R)``: Q six weights (its diagonal) or a 6 x 6 matrix, R a number."""
    return _lqr_weights(design, "answer_06_4", 6, "x, gamma1, gamma2, xdot, gamma1dot, gamma2dot", _WEIGHTS06[1], _R06)


def _run_06_4(design):
    """Design ``(Q, R)``: its LQR gain on the paper's model, then the nonlinear loop from bar 1 knocked 0.1 rad."""
    import pendulum as pd
    from pendulum.analysis import lqr

    Q, R = _design_weights(design)
    Xd = lqr.PAPER_XD
    run = _lqr_recovery(Q, R, Xd, pd.PAPER, Xd + np.array([0.0, _PUSH06, 0.0, 0.0, 0.0, 0.0]), _HORIZON06, 1201)
    if isinstance(run, dict):
        return run
    t, y, K = run
    deviation = np.vstack([np.abs(y[1:3] - np.pi).max(axis=0), y[0] - Xd[0]])
    return {"settling": settling_time(t, deviation, _BAND06),
            "force": float(np.abs(lqr.feedback_force(K, y, Xd)).max()),
            "rail": float(np.abs(y[0] - Xd[0]).max())}


def _example06():
    # The solution's design (solution= below): the cart's position and speed weighed up, R = 1.
    return (np.diag([1000.0, 1.0, 1.0, 100.0, 1.0, 1.0]), 1.0)


@exercise("06.4", "design",
          unit="(Q, R): Q six weights (x, gamma1, gamma2, xdot, gamma1dot, gamma2dot) or a 6 x 6 matrix, R > 0",
          hint=("start from Q = I, R = 1 and read what fails. |K_x| = sqrt(q_x / R): a heavier q_x (or a smaller R) "
                "pulls the cart back faster and costs force; a weight on the cart's speed damps its return."),
          explanation=("Any Q, R that meets the specification is right. Q = I is far too slow (its slowest pair, "
                       "-0.33 +- 0.30j, is the cart creeping back); raising q_x to about 1000 moves that pair to "
                       "about -2 1/s, and weighting the cart's speed settles it in about 1 s, with a peak force of "
                       "about 35 N, set mostly by the first instant, K_gamma1 times the push."),
          solution="""
# Q = I is too slow: weigh the cart's position and speed up, keep R = 1 (the force stays near K_gamma1 * 0.1 rad).
answer_06_4 = (np.diag([1000.0, 1.0, 1.0, 100.0, 1.0, 1.0]), 1.0)
""")
def _lqr_design_spec():
    """Design Q and R: from bar 1 knocked 0.1 rad off upright (at rest), settle in 2 s within 50 N, on the rail."""
    # The specification itself is the expected value (pendulum.course.design): the check runs the design on the
    # nonlinear model; tests/course/test_design.py holds each requirement against designs known to miss it.
    return Specification(
        task=("Q and R for the paper's machine: bar 1 knocked 0.1 rad off upright at rest, the cart at x = 1; "
              "settled = both angles within 0.01 rad and the cart within 0.05 m of x = 1 from then on"),
        answer="(Q, R)", run=_run_06_4,
        requirements=(Requirement("settling time", "settling", _SETTLE06, "too slow", "s"),
                      Requirement("peak |Fk|", "force", _FMAX06, "saturates", "N"),
                      Requirement("cart's excursion |x - 1|", "rail", _RAIL06, "leaves the rail", "m")),
        example=_example06())
