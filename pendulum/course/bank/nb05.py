"""Exercises of notebook 05 (inverse dynamics): registry entries and their solutions.

Each entry computes its expected value at check time from the package or an analytic
formula; ``solution=`` is the code a student would write in the notebook (the instructor
copy inserts it between the answer cell and the check). See ``pendulum/exercises.py``.
"""
import math

import numpy as np

from pendulum.course.bank._common import paper as _paper
from pendulum.course.design import InvalidDesign, Requirement, Specification
from pendulum.course.exercises import exercise

# 05 -- inverse dynamics (paper: Inverse dynamics, eq. 23)

@exercise("05.4", "array", shape=(2,), unit="N m", rtol=1e-6, atol=1e-9,
          hint="statics: M2 holds bar 2 about B, M1 holds both bars about A; bar i receives -M_i (eqs. 20-21).",
          explanation=("Statics: M2 holds bar 2 about B against m2 g l2/2; M1 holds both bars about A"
                       " against m1 g l1/2 + m2 g (l1 + l2/2); bar i receives -M_i."),
          solution="""
# Inverse dynamics at rest: the torques that hold both bars horizontal.
q_flat = np.array([0.0, np.pi / 2, np.pi / 2])
answer_05_4 = pd.inverse_dynamics(q_flat, np.zeros(3), np.zeros(3), P)[1:]
""")
def _holding_torques():
    """Motor torques [M1, M2] that hold both bars horizontal (gamma1 = gamma2 = pi/2) at rest."""
    import pendulum as pd

    # Inverse dynamics at rest; tests/course/test_exercises.py holds it against the statics by hand:
    # M2 = -m2 g l2/2, M1 = -(m1 g l1/2 + m2 g (l1 + l2/2)).
    q = np.array([0.0, math.pi / 2, math.pi / 2])
    return np.asarray(pd.inverse_dynamics(q, np.zeros(3), np.zeros(3), pd.PAPER), dtype=float)[1:]


# 05 -- inverse dynamics, exercises 05.1, 05.2 and 05.5 (notebook 05). The circle is the
# paper's (R = 0.5 m, C1 = 1 m) run at the notebook's omega = 1 rad/s (the paper gives none).

_R05, _OMEGA05 = 0.5, 1.0


def _fk_at(phase):
    """Fk on the circle at omega t = 0 or pi, by the momentum balance of the whole system (analytic).

    Fk is the only horizontal external force, so Fk = sum_i m_i a_x(CM_i). By eq. (23),
    B_x = C1 + R cos(wt), the cart is at x = B_x - s and bar 1's centre at x + s/2, with
    s = sqrt(l1^2 - R^2 sin^2 wt); bar 2 translates, so its centre moves like B. At
    wt = 0 or pi (sin wt = 0): a_x(B) = -R w^2 cos(wt) and s'' = -R^2 w^2 / l1.
    """
    p = _paper()
    R, w = _R05, _OMEGA05
    a_B = -R * w ** 2 * math.cos(phase)
    s_dd = -R ** 2 * w ** 2 / p.l1
    a_cart = a_B - s_dd
    a_bar1 = a_cart + s_dd / 2
    return p.ma * a_cart + p.m1 * a_bar1 + p.m2 * a_B


@exercise("05.2", "number", unit="N", rtol=1e-6, atol=1e-9,
          hint="Fk is the only horizontal external force: Fk = sum of m_i times the horizontal acceleration "
               "of each body's centre. x = C1 + R cos(wt) - s, bar 1's centre at x + s/2, bar 2's centre "
               "moves like B, with s = sqrt(l1^2 - R^2 sin^2(wt)); at t = 0, s'' = -R^2 w^2 / l1.",
          mistakes=((lambda: -(_paper().ma + _paper().m1 + _paper().m2) * _R05 * _OMEGA05 ** 2,
                     "that moves every body like the joint B: the cart and bar 1's centre also carry "
                     "the square-root term of eq. (23), which swings them along x"),
                    (lambda: _fk_at(math.pi), "that is Fk half a turn later (omega t = pi, B leftmost)")),
          explanation=("Fk is the only horizontal external force, so it equals the sum of m_i times "
                       "the horizontal acceleration of each centre; at t = 0 those come from eq. (23)"
                       " by hand."),
          solution="""
# Fk is the only horizontal external force: Fk = sum m_i a_x(CM_i). At t = 0 (sin wt = 0):
# a_x(B) = -R w^2, s'' = -R^2 w^2 / l1 (s = sqrt(l1^2 - R^2 sin^2 wt)), the cart at B_x - s,
# bar 1's centre at the cart + s/2, bar 2's centre moves like B.
R_05, w_05 = 0.5, 1.0
a_B = -R_05 * w_05**2
s_dd = -R_05**2 * w_05**2 / P.l1
answer_05_2 = P.ma * (a_B - s_dd) + P.m1 * (a_B - s_dd / 2) + P.m2 * a_B
# Check by running: the feed-forward by inverse dynamics at t = 0 on a circle run at 1 rad/s.
circle_1 = CircleTrajectory(SIMULATION_1, omega=1.0, radius=0.5, c1=1.0, params=P)
assert np.isclose(pd.inverse_dynamics(*circle_1(0.0), P)[0], answer_05_2, rtol=1e-9)
""")
def _cart_force_rightmost():
    """The feed-forward cart force Fk at t = 0, joint B at the rightmost point of its circle (omega = 1 rad/s, R = 0.5 m), either simulation."""
    # Analytic (momentum balance, see _fk_at); tests/course/test_exercises_05.py holds it against
    # pendulum.inverse_dynamics and against the mass centre's acceleration by finite differences.
    return _fk_at(0.0)


@exercise("05.5", "number", unit="rad/s", rtol=1e-3,
          hint="section 4: M2(t) = -m2 g (l2/2) sin(gamma2) + m2 (l2/2) R w^2 cos(wt - gamma2); "
               "the second term's peak must reach the size of the first.",
          mistakes=((lambda: math.sqrt(_paper().g / _R05),
                     "gravity's moment about B has the lever arm (l2/2) sin(gamma2): keep the sin(gamma2)"),
                    (lambda: math.sqrt(_paper().g * math.sin(math.pi / 4) / _paper().l2),
                     "B's centripetal acceleration is R w^2 with the circle's radius R = 0.5 m, not l2")),
          explanation=("Bar 2 translates with B: M2 = -m2 g (l2/2) sin(gamma2) + m2 (l2/2) R w^2 "
                       "cos(wt - gamma2). The ripple's peak reaches the gravity term at w* = sqrt(g "
                       "sin(gamma2) / R)."),
          solution="""
# Newton-Euler for bar 2 (section 4): the ripple's peak m2 (l2/2) R w^2 equals gravity's m2 g (l2/2) sin(gamma2).
answer_05_5 = np.sqrt(P.g * np.sin(SIMULATION_1) / 0.5)
# Check by running: the speed at which max M2 over a revolution reaches zero, by inverse dynamics.
from scipy.optimize import brentq


def max_M2(w):
    circle = CircleTrajectory(SIMULATION_1, omega=w, radius=0.5, c1=1.0, params=P)
    return tr.FeedForward(circle, P).batch(np.linspace(0, circle.period, 721))[2].max()


assert np.isclose(brentq(max_M2, 1.0, 5.0, xtol=1e-10), answer_05_5, rtol=1e-4)
""")
def _motor2_unloads():
    """The angular speed omega* above which the torque M2 reaches zero somewhere on the circle (simulation 1, gamma2 = pi/4, R = 0.5 m)."""
    # Analytic, Newton-Euler for bar 2 alone (notebook 05, section 4): the peak moment of
    # B's centripetal acceleration, m2 (l2/2) R w^2, equals gravity's, m2 g (l2/2) sin(gamma2).
    # tests/course/test_exercises_05.py finds the same speed from pendulum.inverse_dynamics.
    return math.sqrt(_paper().g * math.sin(math.pi / 4) / _R05)


_WHY05 = ("nearer full extension", "larger motor loads", "faster joints", "bar 2 above its joint")


@exercise("05.1", "choice", choices=_WHY05,
          hint="compare the two reference motions: section 3 (how stretched the arm is), section 4 (the loads), "
               "eq. (23) (which coordinates move), and where E is relative to B (section 2).",
          mistakes=((lambda: "nearer full extension",
                     "that is the paper's explanation, but both circles come equally close to full extension "
                     "(15 degrees between the bars, section 3)"),
                    (lambda: "larger motor loads",
                     "the loads are nearly the same (Fk identical, max |M1| within 1 %, section 4)"),
                    (lambda: "faster joints",
                     "eq. (23) gives both the same x(t) and gamma1(t), and gamma2 is constant in both")),
          explanation=("Both circles come equally close to full extension, need loads within 1 % and "
                       "give the joints the same speeds (eq. 23). What differs is bar 2: below its "
                       "joint B in simulation 1, above it in simulation 2, an inverted pendulum on a "
                       "moving support, whose errors grow faster (section 6)."),
          solution="""
# Measure each candidate on one revolution of both reference motions (eq. 23 at 1 rad/s).
circles = [CircleTrajectory(g2, omega=1.0, radius=0.5, c1=1.0, params=P) for g2 in (SIMULATION_1, SIMULATION_2)]
turn = np.linspace(0, circles[0].period, 361)


def bar2_height(c):  # y_E - y_B: bar 2 keeps its angle all the way round
    pts = pd.positions(c(0.0)[0], P)
    return pts["P2"][1] - pts["P1"][1]


measure = {
    "nearer full extension": lambda c: c.reach(turn)[0].max(),           # max |E - A| / (l1 + l2)
    "larger motor loads": lambda c: np.abs(tr.FeedForward(c, P).batch(turn)).max(),
    "faster joints": lambda c: np.abs(c(turn)[1]).max(),                  # max joint speed
    "bar 2 above its joint": bar2_height,
}
# Simulation 2 leaves first: the explanation is what it clearly has more of.
answer_05_1 = [name for name, m in measure.items() if m(circles[1]) - m(circles[0]) > 0.05 * abs(m(circles[0]))][0]
""")
def _why_simulation_2_leaves_first():
    """Which difference between the two reference motions makes simulation 2 leave its circle first."""
    import pendulum as pd

    from pendulum.analysis.tracking import (SIMULATION_1, SIMULATION_2, CircleTrajectory, FeedForward,
                                            frozen_eigenvalues)

    p = _paper()
    circles = [CircleTrajectory(g2, omega=_OMEGA05, radius=_R05, params=p) for g2 in (SIMULATION_1, SIMULATION_2)]
    t = np.linspace(0.0, circles[0].period, 361)
    # The premise, from the package: simulation 2 has the larger growth rate (frozen in time,
    # mean over a revolution; notebook 05, section 6).
    rates = [frozen_eigenvalues(FeedForward(c, p), t[::4])[:, 0].real.mean() for c in circles]
    if not rates[1] > rates[0]:
        raise RuntimeError("simulation 2 is not the more unstable circle: the question no longer holds")

    def bar2_height(c):  # y_E - y_B from the mechanism's positions
        pts = pd.positions(c(0.0)[0], p)
        return float(pts["P2"][1] - pts["P1"][1])

    # Each candidate measured along one revolution in both simulations (larger = more of it);
    # the explanation is the one that simulation 2 clearly has more of.
    measures = {
        "nearer full extension": lambda c: c.reach(t)[0].max(),
        "larger motor loads": lambda c: np.abs(FeedForward(c, p).batch(t)).max(),
        "faster joints": lambda c: np.abs(c(t)[1]).max(),
        "bar 2 above its joint": bar2_height,
    }
    more = []
    for name, measure in measures.items():
        m1, m2 = measure(circles[0]), measure(circles[1])
        if m2 - m1 > 0.05 * max(abs(m1), abs(m2)):
            more.append(name)
    if len(more) != 1:
        raise RuntimeError(f"expected one distinguishing feature, found {more}")
    return more[0]


_SAME05 = ("bar 2 only translates", "gravity is the same", "t = 0 is symmetric", "the motors cancel out")


@exercise("05.3", "choice", choices=_SAME05,
          hint="Fk is the only horizontal external force: Fk = sum of m_i times each centre's horizontal "
               "acceleration. Which of those accelerations could depend on gamma2?",
          mistakes=((lambda: "gravity is the same",
                     "gravity is vertical: it has no part in the horizontal balance Fk = sum m_i a_x(CM_i)"),
                    (lambda: "t = 0 is symmetric",
                     "Fk is the same in both simulations at every instant (the plot below), not only at t = 0"),
                    (lambda: "the motors cancel out",
                     "M1 and M2 act between the bodies in equal and opposite pairs: they never enter the "
                     "horizontal balance, and they differ between the simulations (the plot below)")),
          explanation=("Fk = sum m_i a_x(CM_i). Eq. (23) gives x(t) and gamma1(t) without gamma2, so the cart and "
                       "bar 1 move alike in both simulations; bar 2 keeps its angle, so it only translates with B "
                       "and its centre's acceleration is B's. gamma2 moves where bar 2's centre is, not how it "
                       "accelerates."),
          solution="""
# Fk = sum m_i a_x(CM_i); x(t), gamma1(t) do not contain gamma2, and bar 2 keeps its angle: it translates with B.
answer_05_3 = "bar 2 only translates"
# Check by running: Fk along a revolution is the same in both simulations, M1 is not.
u_05_3 = [tr.FeedForward(CircleTrajectory(g2, omega=1.0, radius=0.5, c1=1.0, params=P), P).batch(t_rev)
          for g2 in (SIMULATION_1, SIMULATION_2)]
assert np.allclose(u_05_3[0][0], u_05_3[1][0], atol=1e-9) and not np.allclose(u_05_3[0][1], u_05_3[1][1])
""")
def _why_fk_is_the_same():
    """Why the feed-forward cart force is the same in both simulations (exercise 05.2's why)."""
    from pendulum.analysis.tracking import SIMULATION_1, SIMULATION_2, CircleTrajectory, FeedForward

    p = _paper()
    circles = [CircleTrajectory(g2, omega=_OMEGA05, radius=_R05, params=p) for g2 in (SIMULATION_1, SIMULATION_2)]
    t = np.linspace(0.0, circles[0].period, 181)
    loads = [FeedForward(c, p).batch(t) for c in circles]
    # The premises, from the package: Fk agrees at every instant (not only t = 0), the motor torques do not,
    # and bar 2's angle is constant (its centre moves like B: it only translates).
    if not (np.allclose(loads[0][0], loads[1][0], rtol=0, atol=1e-9)
            and np.abs(loads[0][1] - loads[1][1]).max() > 0.1
            and all(np.ptp(c(t)[0][2]) == 0 for c in circles)):
        raise RuntimeError("the premises of exercise 05.3 no longer hold")
    return "bar 2 only translates"


# 05.6 -- a design exercise (pendulum.course.design): the circle's speed within the machine's limits.

_REV05 = 3.0     # [s], one revolution at most this long ("as fast as required")
_FK05 = 30.0     # [N], the cart drive's limit
_M105 = 50.0     # [N m], motor 1's limit
_OMEGA05_RANGE = (0.05, 20.0)  # [rad/s], the speeds the check runs


def _run_05_6(design):
    """Design omega [rad/s]: the feed-forward of simulation 1's circle by inverse dynamics, over one revolution."""
    from pendulum.analysis.tracking import SIMULATION_1, CircleTrajectory, FeedForward

    if isinstance(design, bool) or not isinstance(design, (int, float, np.integer, np.floating)):
        raise InvalidDesign(f"answer_05_6 must be one number, the angular speed omega in rad/s, got {design!r}")
    omega = float(design)
    low, high = _OMEGA05_RANGE
    if not (math.isfinite(omega) and low <= omega <= high):
        raise InvalidDesign(f"omega must be a number in [{low:g}, {high:g}] rad/s, got {design!r}")
    circle = CircleTrajectory(SIMULATION_1, omega=omega, radius=_R05, params=_paper())
    u = FeedForward(circle, _paper()).batch(np.linspace(0.0, circle.period, 721))
    return {"revolution": circle.period, "force": float(np.abs(u[0]).max()), "motor1": float(np.abs(u[1]).max())}


@exercise("05.6", "design", unit="omega in rad/s, one number",
          hint=("the revolution takes 2 pi / omega. Every acceleration of eq. (23) grows like omega^2, and Fk has no "
                "gravity part: Fk's peak is omega^2 times its peak at 1 rad/s (section 4). M1 holds the bars "
                "against gravity too: read its growth off the explorer of section 2."),
          explanation=("The revolution needs omega >= 2 pi / 3 s = 2.09 rad/s. Fk's peak is 3.00 N (rad/s)^-2 "
                       "omega^2 (section 4 at 1 rad/s, scaled by omega^2): at most 30 N for omega <= 3.16 rad/s. "
                       "Motor 1 binds first: its peak passes 50 N m near 2.9 rad/s. Any omega between about 2.1 "
                       "and 2.9 rad/s is right."),
          solution="""
# One revolution in 3 s: omega >= 2 pi / 3 = 2.09 rad/s. Fk's peak grows like omega^2 (3.0 N at 1 rad/s):
# omega <= sqrt(30 / 3) = 3.16 rad/s. Motor 1 binds first (the explorer: about 2.9 rad/s). In between:
answer_05_6 = 2.5
""")
def _circle_speed_spec():
    """Design omega for simulation 1's circle: a revolution within 3 s, |Fk| <= 30 N, |M1| <= 50 N m."""
    # The specification itself is the expected value (pendulum.course.design); tests/course/test_exercises_05.py
    # holds each requirement against designs known to miss it (Fk ~ omega^2 exactly, the period 2 pi / omega).
    return Specification(
        task=("omega for simulation 1's circle (R = 0.5 m, C1 = 1 m, gamma2 = pi/4), feed-forward by inverse "
              "dynamics over one revolution"),
        answer="omega", run=_run_05_6,
        requirements=(Requirement("one revolution", "revolution", _REV05, "too slow", "s"),
                      Requirement("peak |Fk|", "force", _FK05, "saturates", "N"),
                      Requirement("peak |M1|", "motor1", _M105, "saturates", "N m")),
        example=2.5)
