"""Exercises of notebook 07 (n bars): registry entries and their solutions.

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

# 07 -- beyond the paper: n bars on a cart (notebook 07-n-bars)

def _chain_bars(n):
    """``n`` bars like the paper's (2 kg, 1 m) on its 1 kg cart, g = 9.98."""
    from pendulum.parameters import paper_bars

    return paper_bars(n)



@exercise("07.3", "number", unit="rad/s", rtol=1e-4,
          hint="two coordinates, x and gamma; the cart is free, so horizontal momentum gives x'' in terms of "
               "gamma''; then the bar's moment about A (inertia m1 l1^2 / 3) with the foot accelerating.",
          mistakes=((lambda: math.sqrt(3 * _chain_bars(1).g / (2 * _chain_bars(1).l[0])),
                     "that is the bar on a fixed pivot: the free cart moves back and forth under it, "
                     "which makes the swing faster"),
                    (lambda: math.sqrt(_chain_bars(1).g / _chain_bars(1).l[0]),
                     "that is a point mass on a string of length l1: the bar's mass is spread along it"),
                    (lambda: math.sqrt(_chain_bars(1).g / _chain_bars(1).l[0] * 3 / 2) / (2 * math.pi),
                     "that is a frequency in Hz for a fixed pivot: the answer is in rad/s, and the cart is free")),
          explanation="Momentum: (ma + m1) x'' + m1 (l1/2) gamma'' = 0. Moments about A with the foot "
                      "accelerating: (m1 l1^2/3) gamma'' + m1 (l1/2) x'' = -m1 g (l1/2) gamma. Eliminating x'' "
                      "gives omega^2 = (m1 g l1/2) / (m1 l1^2/3 - m1^2 l1^2 / (4 (ma + m1))).",
          solution="""
# Momentum (free cart): (ma + m1) x'' = -m1 (l1/2) gamma''. Moments about A: (m1 l1^2/3) gamma''
# + m1 (l1/2) x'' = -m1 g (l1/2) gamma. Eliminate x'': omega^2 = stiffness / effective inertia.
bar_07_3 = pd.paper_bars(1)
ma_1, m_1, l_1 = bar_07_3.ma, bar_07_3.m[0], bar_07_3.l[0]
inertia_1 = m_1 * l_1**2 / 3 - (m_1 * l_1 / 2) ** 2 / (ma_1 + m_1)
answer_07_3 = float(np.sqrt(m_1 * bar_07_3.g * l_1 / 2 / inertia_1))
# Check by running: the eigenvalues of the n = 1 chain linearized hanging are 0, 0, +-i omega.
A1, _ = pd.linearize(pd.hanging(1), bar_07_3)
assert np.isclose(np.abs(np.linalg.eigvals(A1).imag).max(), answer_07_3)
""")
def _one_bar_swing_frequency():
    """The angular frequency [rad/s] of small swings of the n = 1 chain (paper bar on its free cart) hanging at rest."""
    from pendulum.model import hanging, linearize

    # The generated n = 1 model linearized hanging: eigenvalues 0, 0, +-i omega.
    # tests/course/test_exercises_07.py holds it against the hand formula (momentum + moments about A).
    A, _ = linearize(hanging(1), _chain_bars(1))
    return float(np.abs(np.linalg.eigvals(A).imag).max())


_F07_PUSH = 1.0  # [N], the push of exercise 07.4


@exercise("07.4", "number", unit="m/s^2", rtol=1e-6,
          hint="at that instant the bar is upright and at rest: gravity has no moment about A and nothing is "
               "centripetal. With H the horizontal force on the bar's foot: m1 a_G = H, "
               "(m1 l1^2 / 12) gamma'' = H l1 / 2 about its centre, and the foot moves with the cart.",
          mistakes=((lambda: _F07_PUSH / (_chain_bars(1).ma + _chain_bars(1).m[0]),
                     "that carries the bar along rigidly: it is pinned at A and starts to turn, "
                     "so it resists less than its whole mass"),
                    (lambda: _F07_PUSH / _chain_bars(1).ma,
                     "that is the cart alone: the bar's foot rides on the cart and pushes back"),
                    (lambda: _F07_PUSH / (_chain_bars(1).ma + _chain_bars(1).m[0] / 3),
                     "m1/3 treats the foot A as a fixed pivot (inertia m l^2/3 about it); A accelerates with the "
                     "cart, so write Newton for the bar's centre and its turning about the centre")),
          explanation=("At that instant gravity has no moment and nothing moves: with H the push of "
                       "the cart on the bar's foot, m1 a_G = H and (m1 l1^2/12) gamma'' = H l1/2, the"
                       " foot moving with the cart, so Fk = (ma + m1/4) x''."),
          solution="""
# Bar upright at rest: H = m1 a_G (H the push of the cart on the bar's foot), (m1 l1^2 / 12) gamma'' = H l1 / 2,
# a_G = x'' + (l1 / 2) gamma'' (the foot moves with the cart): a_G = x'' / 4, so Fk = (ma + m1 / 4) x''.
bar = pd.paper_bars(1)
answer_07_4 = 1.0 / (bar.ma + bar.m[0] / 4)
# Check by running: the chain model's accelerations at that instant.
assert np.isclose(pd.accelerations(0.0, pd.upright(1), bar, pd.Loads(Fk=1.0))[0], answer_07_4)
""")
def _cart_pole_push():
    """The cart's acceleration x'' of the n = 1 chain (paper bar) upright at rest, the instant Fk = 1 N acts."""
    from pendulum.model import accelerations, upright
    from pendulum.parameters import Loads

    # The package's n = 1 model; tests/course/test_exercises_07.py holds it against the
    # textbook cart-pole and the analytic Fk / (ma + m1/4).
    return float(accelerations(0.0, upright(1), _chain_bars(1), Loads(Fk=_F07_PUSH))[0])


_Q07_1 = (0.4, 0.3, 2.0, -1.0, 2.5, 0.7)  # any state: M_{gamma1 gamma1} does not depend on it


@exercise("07.1", "number", unit="kg m^2", rtol=1e-6,
          hint="with absolute angles, turning gamma1 alone turns bar 1 about A and carries the bars beyond "
               "along without turning them: each is a point mass at bar 1's tip.",
          mistakes=((lambda: _chain_bars(5).m[0] * _chain_bars(5).l[0] ** 2 / 3,
                     "that is bar 1 alone: the four bars on its tip move with it, each like a point mass at "
                     "distance l1 from A"),
                    (lambda: (_chain_bars(5).m[0] / 3 + sum(_chain_bars(5).m[1:])) * _chain_bars(5).l[0] ** 2
                     + sum(m * l ** 2 / 12 for m, l in zip(_chain_bars(5).m[1:], _chain_bars(5).l[1:])),
                     "the bars beyond do not turn when gamma1 alone changes (absolute angles): drop their own "
                     "m l^2 / 12, it belongs to their own diagonal entries"),
                    (lambda: sum(_chain_bars(5).m) * sum(_chain_bars(5).l) ** 2 / 3,
                     "that is the whole chain turning about A as one straight stick (relative angles): "
                     "with absolute angles gamma1 turns bar 1 only")),
          explanation=("With absolute angles, turning gamma1 alone turns bar 1 about A and carries "
                       "the other bars along without turning them: m1 l1^2/3 plus each further mass "
                       "at distance l1."),
          solution="""
# Turning gamma1 alone turns bar 1 about A and carries the four bars beyond along without turning them.
bars5 = pd.paper_bars(5)
answer_07_1 = bars5.m[0] * bars5.l[0] ** 2 / 3 + sum(bars5.m[1:]) * bars5.l[0] ** 2
# Check by running: the generated five-bar model at some state.
q_any = np.array([0.4, 0.3, 2.0, -1.0, 2.5, 0.7])
assert np.isclose(pd.mass_matrix(q_any, bars5)[1, 1], answer_07_1)
""")
def _first_bar_inertia_five_bars():
    """The entry M_{gamma1 gamma1} (row and column of gamma1, M[1, 1] in code) of the five-bar chain's mass matrix (paper bars), at any state."""
    from pendulum.model import mass_matrix

    # The generated n = 5 model; tests/course/test_exercises_07.py holds it against
    # m1 l1^2 / 3 + (m2 + ... + m5) l1^2 at several states.
    return float(mass_matrix(np.array(_Q07_1), _chain_bars(5))[1, 1])


@exercise("07.5", "number", unit="1/s", rtol=1e-4,
          hint="linearise the one-bar chain upright as in 07.3: the mass matrix is the same up to the sign of its "
               "coupling entry, which enters squared; gravity's stiffness changes sign.",
          mistakes=((lambda: math.sqrt(3 * _chain_bars(1).g / (2 * _chain_bars(1).l[0])),
                     "that is the bar on a fixed pivot: the free cart slides back under the falling bar, which "
                     "makes the fall faster"),
                    (lambda: math.sqrt(_chain_bars(1).g / _chain_bars(1).l[0]),
                     "that is a point mass on a massless rod of length l1: the bar's mass is spread along it")),
          explanation=("Upright, M is the hanging one with the sign of its coupling entry m1 l1/2 flipped; it "
                       "enters the effective inertia m1 l1^2/3 - (m1 l1/2)^2/(ma + m1) squared. Gravity's "
                       "stiffness m1 g l1/2 changes sign, so the swing +-i omega of 07.3 becomes the real pair "
                       "+-lambda with lambda = omega: the bar falls away at the rate it swings hanging."),
          solution="""
# Upright: the same effective inertia as hanging (07.3), gravity's stiffness negative: lambda = omega.
bar_07_5 = pd.paper_bars(1)
inertia_07_5 = bar_07_5.m[0] * bar_07_5.l[0] ** 2 / 3 - (bar_07_5.m[0] * bar_07_5.l[0] / 2) ** 2 / (bar_07_5.ma + bar_07_5.m[0])
answer_07_5 = float(np.sqrt(bar_07_5.m[0] * bar_07_5.g * bar_07_5.l[0] / 2 / inertia_07_5))
# Check by running: the eigenvalues of the n = 1 chain linearized upright are 0, 0, +-lambda.
A_07_5, _ = pd.linearize(pd.upright(1), bar_07_5)
assert np.isclose(np.linalg.eigvals(A_07_5).real.max(), answer_07_5)
""")
def _one_bar_fall_rate():
    """The rate lambda [1/s] at which the n = 1 chain (paper bar on its free cart) falls from upright, uncontrolled."""
    from pendulum.model import linearize, upright

    # The generated n = 1 model linearized upright: eigenvalues 0, 0, +-lambda.
    # tests/course/test_exercises_07.py holds it against the hand formula and against 07.3's omega.
    A, _ = linearize(upright(1), _chain_bars(1))
    return float(np.linalg.eigvals(A).real.max())


_BONE07 = ("only bar 1 turns", "the chain is at rest", "gravity is not in M", "the cart is free")


@exercise("07.2", "choice", choices=_BONE07,
          hint="M depends on the state only through cos(gamma_j - gamma_k) between two bars that both turn; "
               "when gamma1 alone changes, which bars turn?",
          mistakes=((lambda: "the chain is at rest",
                     "M never depends on the speeds, only on the angles; the question is why this entry does not "
                     "depend on the angles either"),
                    (lambda: "gravity is not in M",
                     "true of every entry, yet M_{gamma1 gamma2} changes with the state: gravity is not the reason"),
                    (lambda: "the cart is free",
                     "the cart's freedom shapes the row and column of x, and they change with the angles; "
                     "M_{gamma1 gamma1} is the kinetic energy of turning gamma1 alone")),
          explanation=("With absolute angles, changing gamma1 alone turns bar 1 about A and carries the bars beyond "
                       "along without turning them: each moves like bar 1's tip, at speed l1 gamma1' whatever the "
                       "angles. The angles enter M only through cos(gamma_j - gamma_k), between two bars that both "
                       "turn, off the diagonal."),
          solution="""
# gamma1 alone turns bar 1 only: the others translate with its tip, at speed l1 gamma1' at every state.
answer_07_2 = "only bar 1 turns"
# Check by running: at random states M[1, 1] stays, M[1, 2] does not.
M_07_2 = [pd.mass_matrix(q, bars5) for q in np.random.default_rng(5).uniform(-3, 3, (5, 6))]
assert np.ptp([M[1, 1] for M in M_07_2]) < 1e-12 and np.ptp([M[1, 2] for M in M_07_2]) > 0.1
""")
def _why_the_entry_is_constant():
    """Why M_{gamma1 gamma1} of the five-bar chain is the same at every state (exercise 07.1's why)."""
    from pendulum.model import mass_matrix

    # The premise, from the package: the entry stays at random states, its neighbour M_{gamma1 gamma2} does not.
    states = np.random.default_rng(5).uniform(-3.0, 3.0, (5, 6))
    M = [mass_matrix(q, _chain_bars(5)) for q in states]
    if not (np.ptp([m[1, 1] for m in M]) < 1e-9 and np.ptp([m[1, 2] for m in M]) > 0.1):
        raise RuntimeError("the premise of exercise 07.2 no longer holds")
    return "only bar 1 turns"


# 07.6 -- a design exercise (pendulum.course.design): Q and R for the triple inverted pendulum.

_LEAN07 = 0.05           # [rad], the whole chain leaning as one (section 5.3's start)
_SETTLE07 = 4.5          # [s], the settling time asked
_BAND07 = (0.005, 0.05)  # settled: every angle within 0.005 rad (10 % of the lean), the cart within 0.05 m of x = 1
_FMAX07 = 30.0           # [N], the force limit
_HORIZON07 = 10.0        # [s], the run
_Q07_MAX = 1e8
_R07 = (1e-6, 1e6)


def _triple_weights(design):
    """``(Q, R)`` from a student's answer: Q eight weights or an 8 x 8 matrix, R a number."""
    return _lqr_weights(design, "answer_07_6", 8, "x, gamma1, gamma2, gamma3, then their speeds", _Q07_MAX, _R07)


def _run_07_6(design):
    """Design ``(Q, R)``: its LQR gain for three paper bars, then the nonlinear loop from the chain leaning 0.05 rad."""
    import pendulum as pd
    from pendulum.analysis import lqr

    Q, R = _triple_weights(design)
    Xd = pd.upright(3, x=1.0)
    start = Xd + np.concatenate([[0.0], np.full(3, _LEAN07), np.zeros(4)])
    run = _lqr_recovery(Q, R, Xd, _chain_bars(3), start, _HORIZON07, 2001)
    if isinstance(run, dict):
        return run
    t, y, K = run
    deviation = np.vstack([np.abs(y[1:4] - np.pi).max(axis=0), y[0] - Xd[0]])
    return {"settling": settling_time(t, deviation, _BAND07),
            "force": float(np.abs(lqr.feedback_force(K, y, Xd)).max())}


@exercise("07.6", "design",
          unit="(Q, R): Q eight weights (x, gamma1, gamma2, gamma3, then their speeds) or an 8 x 8 matrix, R > 0",
          hint=("start from section 5.2's Q and R and read what fails. |K_x| = sqrt(q_x / R): q_x sets how hard the "
                "cart is pulled back (faster, and more force at the first instant); a weight on the cart's speed "
                "damps its return."),
          explanation=("Any Q, R that meets the specification is right. Section 5.2's design settles in about 3.7 s "
                       "but starts with 32.1 N; Q = I is far too slow (its slowest pole is -0.28 1/s). Halving q_x "
                       "to 500 lowers the first force to about 27 N and settles in about 4.1 s."),
          solution="""
# Section 5.2's design pushes 32 N at the first instant: a softer pull on the cart (q_x = 500), its speed weighed.
answer_07_6 = ([500.0, 1.0, 1.0, 1.0, 50.0, 1.0, 1.0, 1.0], 1.0)
""")
def _triple_design_spec():
    """Design Q and R: from the three bars leaning 0.05 rad as one (at rest), settle in 4.5 s within 30 N."""
    # The specification itself is the expected value (pendulum.course.design); tests/course/test_exercises_07.py
    # holds each requirement against designs known to miss it (the first force -K dy0, the slowest pole).
    return Specification(
        task=("Q and R for three paper bars on the cart: all three leaning 0.05 rad as one, at rest, the cart at "
              "x = 1; settled = every angle within 0.005 rad and the cart within 0.05 m of x = 1 from then on"),
        answer="(Q, R)", run=_run_07_6,
        requirements=(Requirement("settling time", "settling", _SETTLE07, "too slow", "s"),
                      Requirement("peak |Fk|", "force", _FMAX07, "saturates", "N")),
        example=([500.0, 1.0, 1.0, 1.0, 50.0, 1.0, 1.0, 1.0], 1.0))
