"""Exercises of notebook 04 (all parameters): registry entries and their solutions.

Each entry computes its expected value at check time from the package or an analytic
formula; ``solution=`` is the code a student would write in the notebook (the instructor
copy inserts it between the answer cell and the check). See ``pendulum/exercises.py``.
"""
import math

import numpy as np

from pendulum.course.bank._common import paper as _paper
from pendulum.course.design import UNSTABLE, InvalidDesign, Requirement, Specification, settling_time
from pendulum.course.exercises import exercise

# 04 -- all parameters (paper: All parameters, Figure 4b)

_FEX_PAPER = 10.0  # the paper's "Fex = 0 -> 10 N"


@exercise("04.1", "number", unit="m/s^2", rtol=1e-6,
          hint="once the bars stop moving relative to the cart, the three bodies accelerate as one; "
               "which horizontal forces act on the whole?",
          mistakes=((lambda: _FEX_PAPER / _paper().ma, "that accelerates the cart alone: the bars ride along"),
                    (lambda: _FEX_PAPER / (_paper().m1 + _paper().m2), "the cart's mass counts too")),
          explanation=("Only Fex pushes the whole system horizontally (Fk = 0; torques, springs and "
                       "dampers act in pairs inside it). Once the bars are still relative to the cart"
                       " everything accelerates at Fex / (ma + m1 + m2)."),
          solution="""
# Newton's second law for cart + bars: Fex is the only horizontal external force (Fk = 0; the
# torques, springs and dampers are internal pairs). Once settled, every point moves with the cart.
answer_04_1 = loads.Fex / (params.ma + params.m1 + params.m2)
""")
def _limiting_acceleration():
    """The cart's limiting acceleration in the paper's all-parameters run (Fex = 10 N, Fk = 0)."""
    # Newton's second law for the total mass: only Fk and Fex are horizontal
    # external forces (springs, motors and Me are internal or torques).
    p = _paper()
    return _FEX_PAPER / (p.ma + p.m1 + p.m2)


# 04, continued -- notebook 04's exercises at its end (issue 8)

_T04 = 30.0  # notebook 04's T_END: by then the transient (exp(-0.9 t)) is below 1e-10


def _params04():
    """Figure 4b's joints: dampers b1 = b2 = 5, springs k1 = 40, k2 = 20."""
    return _paper().replace(b1=5, b2=5, k1=40, k2=20)


@exercise("04.2", "number", unit="W", rtol=1e-5,
          hint="impulse-momentum for the whole system, started at rest: (ma + m1 + m2) xdot_G(t) = Fex t; "
               "once the bars have settled every point moves with the cart, and a torque works only "
               "while its angle turns.",
          mistakes=((lambda: _FEX_PAPER ** 2 * _T04 / _paper().ma,
                     "that accelerates the cart alone: the bars ride along"),
                    (lambda: _FEX_PAPER * _limiting_acceleration(),
                     "that is Fex times the acceleration: a power is force times velocity")),
          explanation=("Impulse and momentum from rest give the speed at 30 s; then only Fex does "
                       "work (the angles and E's height are constant), at the rate Fex xdot."),
          solution="""
# Impulse-momentum from rest: (ma + m1 + m2) xdot_G = Fex t; settled, every point moves at xdot = xdot_G.
# The torques work only while their angles turn and Fey only while E moves vertically: neither does now.
answer_04_2 = loads.Fex * eqm.cart_acceleration(params, loads) * 30.0   # at t = 30 s
""")
def _load_power_settled():
    """The power [W] of all the loads together (M1, M2, Me, Fex, Fey) at t = 30 s of the all-parameters run."""
    # Analytic: impulse-momentum gives xdot = Fex t / (ma + m1 + m2) once the bars are
    # at rest relative to the cart; then the torques and Fey do no work (constant angles,
    # constant height of E), Fex works at Fex xdot. tests/course/test_exercises_03_04.py holds
    # it against pendulum.power along a simulation.
    p = _paper()
    return _FEX_PAPER * (_FEX_PAPER * _T04 / (p.ma + p.m1 + p.m2))


_LOADS04_3 = {"Fex": _FEX_PAPER, "Fey": -30.0}  # Figure 4b's tip force; motors and couple off


@exercise("04.3", "choice", choices=("ahead", "behind"),
          hint="in the cart's frame add -m_i a at each mass centre (a = Fex / (ma + m1 + m2)) and compare "
               "the moments about the joint A of the horizontal forces on the hanging chain.",
          mistakes=((lambda: "behind", "that is where E settles when the cart itself is pushed "
                                       "(Fk = 10 N, Fex = 0): here the force pulls at E"),),
          explanation=("In the cart's frame, compare the moments about A of the horizontal forces on "
                       "the hanging chain: Fex at E forwards, the inertial forces -m_i a at the "
                       "centres backwards."),
          solution="""
# Moments about A of the horizontal forces on the hanging chain (cart's frame, a = Fex / (ma + m1 + m2)):
# Fex at E, l1 + l2 below A, forwards; -m1 a at CM1 and -m2 a at CM2 backwards.
loads_off = pd.Loads(Fex=loads.Fex, Fey=loads.Fey)
a_off = eqm.cart_acceleration(params, loads_off)
forwards = loads_off.Fex * (params.l1 + params.l2)
backwards = a_off * (params.m1 * params.l1 / 2 + params.m2 * (params.l1 + params.l2 / 2))
answer_04_3 = "ahead" if forwards > backwards else "behind"


def tip_ahead_of_cart(q):
    pts = pd.positions(q, params)
    return float(pts["P2"][0] - pts["A"][0])


# Check by running: where E settles by the statics in the cart's frame, and by a simulation from Y0.
statics = tip_ahead_of_cart(eqm.settled(params, loads_off).state()[:3])
simulated = tip_ahead_of_cart(pd.simulate(y0, (0, T_END), params, loads_off).y[:3, -1])
assert (statics > 0) == (simulated > 0) == (answer_04_3 == "ahead")
""")
def _tip_side_settled():
    """Motors and couple off (M1 = M2 = Me = 0), Figure 4b's springs, dampers and tip force (Fex, Fey) = (10, -30) N: does the end effector E settle ahead of the cart (larger x) or behind it?"""
    import pendulum as pd
    from pendulum.analysis.statics import settled

    # The statics in the cart's frame (pendulum.analysis.statics, no equations of motion).
    p = _params04()
    pts = pd.positions(settled(p, pd.Loads(**_LOADS04_3)).state()[:3], p)
    return "ahead" if pts["P2"][0] > pts["A"][0] else "behind"


# 04.4 -- a design exercise (pendulum.course.design): the joints' dampers for Figure 4b's run.

_LOADS04_4 = {"M1": -15.0, "M2": 15.0, "Me": 15.0, "Fex": _FEX_PAPER, "Fey": -30.0}  # Figure 4b's loads
_SETTLE04 = 3.0      # [s], the settling time asked
_BAND04 = 0.01       # [rad], settled: both angles within it of the statics' equilibrium from then on
_OVERSHOOT04 = 1.0   # [rad], how far either bar may swing past its settled angle
_HORIZON04 = 12.0    # [s], the run: four times the settling time asked
_B04 = (0.0, 100.0)  # [N m s/rad], the dampers one can fit


def _design_dampers(design):
    """``(b1, b2)`` from a student's design, checked."""
    try:
        b1, b2 = (float(b) for b in design)
    except (TypeError, ValueError):
        raise InvalidDesign("answer_04_4 must be a pair of numbers (b1, b2) [N m s/rad]") from None
    low, high = _B04
    for name, value in (("b1", b1), ("b2", b2)):
        if not (math.isfinite(value) and low <= value <= high):
            raise InvalidDesign(f"{name} must be a number in [{low:g}, {high:g}] N m s/rad, got {value!r}")
    return b1, b2


def _run_04_4(design):
    """Figure 4b's run from eq. (22) with the design's dampers: when the bars settle, how far they swing past."""
    import pendulum as pd
    from pendulum.analysis.statics import settled

    b1, b2 = _design_dampers(design)
    p = _params04().replace(b1=b1, b2=b2)
    loads = pd.Loads(**_LOADS04_4)
    # The equilibrium the bars settle to: the statics in the cart's frame (it does not depend on the dampers).
    gamma = np.asarray(settled(p, loads).gamma, dtype=float)
    t = np.linspace(0.0, _HORIZON04, 1201)
    try:
        y = pd.simulate(np.array([1.0, math.pi, math.pi, 0.0, 0.0, 0.0]), (0.0, _HORIZON04), p, loads, t_eval=t,
                        rtol=1e-8, atol=1e-10, time_limit=30.0).y
    except pd.IntegrationError as exc:
        return {UNSTABLE: f"the run could not be simulated ({exc})"}
    deviation = np.abs(y[1:3] - gamma[:, None]).max(axis=0)
    # The bars fall from upright (gamma = pi) towards gamma: swinging past means going below it.
    return {"settling": settling_time(t, deviation[None, :], [_BAND04]),
            "overshoot": float(max(0.0, (gamma[:, None] - y[1:3]).max()))}


@exercise("04.4", "design",
          unit="(b1, b2): the two joints' dampers [N m s/rad], each in [0, 100]",
          hint=("start from the notebook's b1 = b2 = 5 and read what fails. Too little damping lets the bars swing "
                "far past their settled angles and ring for long; too much makes them creep: in between lies the "
                "fastest settling."),
          explanation=("Any pair that meets both bounds is right. With b1 = b2 = 5 the bars swing 1.8 rad past "
                       "their settled angles and take about 6.5 s to settle; b1 = b2 = 80 hardly overshoots but "
                       "creeps (about 7.7 s). b1 = 30, b2 = 10 settles in about 1.8 s with bar 2 swinging 0.37 rad "
                       "past."),
          solution="""
# b = 5 rings, b = 80 creeps: heavy damping at the first joint, which carries both bars, and less at the second.
answer_04_4 = (30.0, 10.0)
""")
def _damper_design_spec():
    """Pick b1, b2 for Figure 4b's run: the bars settle within 0.01 rad of the statics in 3 s, overshoot <= 1 rad."""
    # The specification is the expected value (pendulum.course.design): the check simulates the design;
    # tests/course/test_design_03_04.py holds each requirement against dampers known to miss it.
    return Specification(
        task=("the joints' dampers (b1, b2) for Figure 4b's run from eq. (22) (springs k1 = 40, k2 = 20, its "
              "loads); settled = both angles within 0.01 rad of the statics' equilibrium from then on"),
        answer="(b1, b2)", run=_run_04_4,
        requirements=(Requirement("settling time", "settling", _SETTLE04, "too slow", "s"),
                      Requirement("swing past the settled angle", "overshoot", _OVERSHOOT04, "overshoots", "rad")),
        example=(30.0, 10.0))
