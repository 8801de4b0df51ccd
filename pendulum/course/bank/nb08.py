"""Exercises of notebook 08 (swing-up): registry entries and their solutions.

Each entry computes its expected value at check time from the package or an analytic
formula; ``solution=`` is the code a student would write in the notebook (the instructor
copy inserts it between the answer cell and the check). See ``pendulum/exercises.py``.
"""
import math

import numpy as np

from pendulum.course.bank._common import paper as _paper
from pendulum.course.design import UNSTABLE, InvalidDesign, Requirement, Specification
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


@exercise("08.3", "number", unit="s", rtol=1e-3,
          hint="near upright an error grows like exp(lambda t), with lambda the largest eigenvalue of "
               "the upright A (notebook 06).",
          mistakes=((lambda: math.log(1e8), "divide by the growth rate lambda: exp(lambda t) = 1e8"),),
          explanation="Near upright without feedback the fastest mode grows like exp(lambda t), "
                      "lambda = 8.75 1/s for Table 1; from 1e-9 to 0.1 rad is a factor 1e8, so "
                      "t = ln(1e8) / lambda, about 2.1 s.",
          solution="""
# exp(lambda t) = 0.1 / 1e-9 with lambda the largest eigenvalue of the upright linearisation.
A_up, _ = pd.linearize(pd.upright(), p)
answer_08_3 = np.log(0.1 / 1e-9) / np.linalg.eigvals(A_up).real.max()
""")
def _time_to_grow():
    """Upright, open loop: time for an error of 1e-9 rad to grow to 0.1 rad [s]."""
    # tests/course/test_exercises_08.py holds it against a simulation of the linearised model.
    return math.log(0.1 / 1e-9) / _fastest_upright_rate()


@exercise("08.4", "number", unit="J", rtol=1e-6,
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
answer_08_4 = p.m1 * p.g * p.l1 + p.m2 * p.g * (2 * p.l1 + p.l2)
assert np.isclose(answer_08_4, pd.energy(pd.upright(), p) - pd.energy(pd.hanging(), p))
""")
def _swing_up_work():
    """The work Fk does from hanging at rest to upright at rest [J]."""
    # tests/course/test_exercises_08.py holds it against pd.energy at both ends.
    p = _paper()
    return p.m1 * p.g * p.l1 + p.m2 * p.g * (2 * p.l1 + p.l2)


# 08.2 -- a design exercise (pendulum.course.design): the cart-pole's swing-up duration for a rail and a motor.

_RAIL08 = 1.2        # [m], the plan's cart must stay within |x| <= 1.2 m (the rail of pd.swing_up)
_FMAX08 = 50.0       # [N], the plan's peak |Fk| (the feed-forward; the motor's limit)
_DURATIONS08 = (0.5, 10.0)   # [s], the durations the check plans (a plan takes well under 10 s in this range)


def _run_08_2(design):
    """Design ``T``: the cart-pole's swing-up plan of that duration, planned without limits, then measured."""
    import pendulum as pd

    try:
        T = float(design)
    except (TypeError, ValueError):
        raise InvalidDesign("answer_08_2 must be one number, the duration T [s]") from None
    low, high = _DURATIONS08
    if not (math.isfinite(T) and low <= T <= high):
        raise InvalidDesign(f"the duration T must be a number of seconds in [{low:g}, {high:g}], got {design!r}")
    try:
        # Limits far beyond the specification: the plan of duration T itself, whatever it needs, is measured.
        plan = pd.swing_up(pd.paper_bars(1), duration=T, rail=1e3, force_limit=1e6)
    except ValueError as exc:  # pd.IntegrationError included: the collocation or the BVP did not converge
        return {UNSTABLE: f"no swing-up plan of duration {T:g} s was found ({exc}): too short for the bar to be "
                          "carried over the top"}
    return {"rail": float(np.abs(plan.y[0]).max()), "force": float(np.abs(plan.force).max())}


@exercise("08.2", "design", unit="T [s], the plan's duration",
          hint=("try a few durations with pd.swing_up(bar, duration=T, rail=1.2, force_limit=50) and read what "
                "fails. A short swing needs a hard push; a long one pumps with wide runs of the cart."),
          explanation=("Any T that meets the specification is right. Below about 1.2 s the plan needs more than "
                       "50 N (84 N at 1 s); from about 1.25 s to 4.5 s its peak force stays near 40-44 N and the "
                       "cart within about 1.1 m; at 5 s and beyond the cart runs more than 1.2 m out (2.0 m at 6 s)."),
          solution="""
# 1.11 s (the search's choice for 100 N) needs about 60 N: a little longer, and the push falls to about 40 N.
answer_08_2 = 1.5
""")
def _swing_up_duration_spec():
    """Design the cart-pole's swing-up duration T: the plan within |x| <= 1.2 m and |Fk| <= 50 N."""
    # The specification itself is the expected value (pendulum.course.design): the check plans the design;
    # tests/course/test_exercises_08.py holds each requirement against durations known to miss it.
    return Specification(
        task="T for the cart-pole's swing-up plan (pd.paper_bars(1)), from hanging at rest to upright at rest at x = 0",
        answer="T [s]", run=_run_08_2,
        requirements=(Requirement("plan's peak |x|", "rail", _RAIL08, "leaves the rail", "m"),
                      Requirement("plan's peak |Fk|", "force", _FMAX08, "saturates", "N")),
        example=1.5)
