"""Exercises of notebook 09 (the two-wheeled robot): registry entries and their solutions.

Each entry computes its expected value at check time from the package (the robot's equations by
``GibbsAppellMethod`` and their numerical model); ``tests/course/test_exercises_09.py`` holds each
against a hand formula. ``solution=`` is the code a student would write in the notebook.
"""
from functools import lru_cache

import numpy as np

from pendulum.course.design import UNSTABLE, InvalidDesign, Requirement, Specification, settling_time
from pendulum.course.exercises import exercise

# 09 -- beyond the paper: the two-wheeled robot (notebook 09-two-wheeled-robot)

_TAU09_2 = 0.5  # [N m], each motor's torque in exercise 09.2
_V09_4 = 0.5    # [m/s], the forward speed of exercise 09.4


@lru_cache(maxsize=None)
def _model():
    """The robot's numerical model (``MultibodyModel`` of its Gibbs-Appell equations), built once."""
    from pendulum.multibody import MultibodyModel
    from pendulum.symbolic.robot import two_wheeled_robot

    rb = two_wheeled_robot()
    return MultibodyModel(rb.method, rb.values(), inputs=rb.inputs)


def _values():
    from pendulum.symbolic.robot import ROBOT_VALUES

    return ROBOT_VALUES


def _planar(values, wheel_inertia=True):
    """The upright robot's forward/pitch inertia by hand: a = m_b + 2 m_w + 2 J_a/r^2, b = I_y + m_b l^2, c = m_b l."""
    p = values
    a = p["m_b"] + 2 * p["m_w"] + (2 * p["J_a"] / p["r"] ** 2 if wheel_inertia else 0.0)
    return a, p["I_y"] + p["m_b"] * p["l"] ** 2, p["m_b"] * p["l"]


def _start_wrong(rhs_pitch=-2 * _TAU09_2, wheel_inertia=True):
    a, b, c = _planar(_values(), wheel_inertia)
    f = np.array([2 * _TAU09_2 / _values()["r"], rhs_pitch])
    return float(np.linalg.solve([[a, c], [c, b]], f)[0])


@exercise("09.2", "number", unit="m/s^2", rtol=1e-6,
          hint="upright and at rest nothing is centripetal and gravity has no arm: only the torques act. "
               "Each motor pushes its wheel forward and the body backward (the reaction), so the forward "
               "equation gets 2 tau / r and the pitch equation -2 tau; the two are coupled by m_b l.",
          mistakes=((lambda: 2 * _TAU09_2 / _values()["r"] / (_values()["m_b"] + 2 * _values()["m_w"]),
                     "that is a cart pushed by 2 tau / r: the wheels must also be spun up (J_a), and the body "
                     "pitches, which couples back into the forward motion"),
                    (lambda: _start_wrong(rhs_pitch=0.0),
                     "the motors sit on the body: the torque on each wheel comes with -tau on the body"),
                    (lambda: _start_wrong(wheel_inertia=False),
                     "the wheels' spin takes torque too: add 2 J_a / r^2 to the forward mass")),
          explanation=("At rest upright, (m_b + 2 m_w + 2 J_a/r^2) v' + m_b l theta'' = 2 tau / r and "
                       "m_b l v' + (I_y + m_b l^2) theta'' = -2 tau: the wheels drive forward, the reaction "
                       "tips the body back. Solving the two gives v' > 0 and theta'' < 0."),
          solution="""
# Upright at rest only the torques act: the robot's M u' = f with tau_L = tau_R = 0.5 N m.
ga_09_2 = rb.method
rest_09_2 = {s: 0 for s in rb.q + rb.u} | {rb.inputs[0]: 0.5, rb.inputs[1]: 0.5}
accelerations_09_2 = ga_09_2.mass_matrix.xreplace(values).xreplace(rest_09_2).LUsolve(
    ga_09_2.forcing.xreplace(values).xreplace(rest_09_2))
answer_09_2 = float(accelerations_09_2[0])
""")
def _start_acceleration():
    """The forward acceleration v' [m/s^2] of the robot upright at rest the instant both motors apply 0.5 N m."""
    import sympy as sm

    from pendulum.symbolic.robot import two_wheeled_robot

    rb = two_wheeled_robot()
    ga = rb.method
    rest = {s: 0 for s in rb.q + rb.u} | dict.fromkeys(rb.inputs, _TAU09_2)
    values = rb.values()
    acc = ga.mass_matrix.xreplace(values).xreplace(rest).LUsolve(ga.forcing.xreplace(values).xreplace(rest))
    return float(sm.N(acc[0]))


@exercise("09.3", "number", unit="1/s", rtol=1e-6,
          hint="linearize upright at rest with no torque: the forward equation has no stiffness, so "
               "(m_b + 2 m_w + 2 J_a/r^2) v' = -m_b l theta''; put that into the pitch equation "
               "m_b l v' + (I_y + m_b l^2) theta'' = m_b g l theta.",
          mistakes=((lambda: float(np.sqrt(_values()["m_b"] * _values()["g"] * _values()["l"]
                                           / (_values()["I_y"] + _values()["m_b"] * _values()["l"] ** 2))),
                     "that is the body on a fixed axle: here the wheels roll back as the body falls forward, "
                     "which makes it fall faster"),
                    (lambda: float(np.sqrt(_values()["g"] / _values()["l"])),
                     "that is a point mass on a massless stick of length l: the body has its own I_y, and "
                     "the wheels roll")),
          explanation=("With v' = -m_b l theta'' / a (a = m_b + 2 m_w + 2 J_a/r^2) the pitch equation becomes "
                       "(I_y + m_b l^2 - (m_b l)^2 / a) theta'' = m_b g l theta: lambda^2 = m_b g l divided by "
                       "that reduced inertia."),
          solution="""
# Eliminate v' (no stiffness forward) from the linearized pitch equation: lambda^2 = m_b g l / reduced inertia.
p_09_3 = {s.name: value for s, value in values.items()}
a_09_3 = p_09_3["m_b"] + 2 * p_09_3["m_w"] + 2 * p_09_3["J_a"] / p_09_3["r"] ** 2
reduced_09_3 = p_09_3["I_y"] + p_09_3["m_b"] * p_09_3["l"] ** 2 - (p_09_3["m_b"] * p_09_3["l"]) ** 2 / a_09_3
answer_09_3 = float(np.sqrt(p_09_3["m_b"] * p_09_3["g"] * p_09_3["l"] / reduced_09_3))
""")
def _pitch_growth_rate():
    """The growth rate lambda [1/s] of the robot's unstable pitch mode, upright at rest without control."""
    A, _ = _model().linearize(np.zeros(9))
    return float(np.linalg.eigvals(A).real.max())


#: States of exercise 09.4's controllability test: y, psi, theta, v, omega_psi, omega_theta.
SIDEWAYS_STATES = [1, 2, 3, 6, 7, 8]


@exercise("09.4", "array", shape=(2,), rtol=0, atol=0,
          hint="count the directions the torques can push the state into, with the sideways position y "
               "among the states: at rest, can any torque move the axle sideways? Moving forward, a small "
               "heading error psi gives y' = v psi.",
          mistakes=((lambda: np.array([6, 6]), "at rest no wheel torque moves the axle sideways: "
                     "y' = v sin(psi) is zero at v = 0 whatever psi"),
                    (lambda: np.array([5, 5]), "moving forward, a heading error makes a sideways speed "
                     "y' = v psi, and the heading is controllable: y becomes reachable"),
                    (lambda: np.array([6, 5]), "the other way round: at rest y cannot move")),
          explanation=("At rest y' = v sin(psi) linearizes to 0: no input reaches y, rank 5. At speed v0 the "
                       "linearization has y' = v0 psi, the heading is steered by the torque difference, so y is "
                       "reached through psi: rank 6. The sideways position is reached only by driving."),
          solution="""
# Ranks of [B, AB, ..., A^5 B] on (y, psi, theta, v, omega_psi, omega_theta), at rest and at 0.5 m/s.
ranks_09_4 = []
for v0 in (0.0, 0.5):
    A_09_4, B_09_4 = robot.linearize(np.r_[np.zeros(6), v0, 0.0, 0.0])
    keep = [1, 2, 3, 6, 7, 8]
    ranks_09_4.append(np.linalg.matrix_rank(control.ctrb(A_09_4[np.ix_(keep, keep)], B_09_4[keep])))
answer_09_4 = np.array(ranks_09_4)
""")
def _sideways_ranks():
    """The ranks of the controllability matrix of (y, psi, theta, v, omega_psi, omega_theta), linearized at rest
    and at 0.5 m/s forward."""
    import control

    ranks = []
    for v0 in (0.0, _V09_4):
        A, B = _model().linearize(np.r_[np.zeros(6), v0, 0.0, 0.0])
        keep = SIDEWAYS_STATES
        ranks.append(np.linalg.matrix_rank(control.ctrb(A[np.ix_(keep, keep)], B[keep])))
    return np.array(ranks)


#: The rolling constraints' order in ``two_wheeled_robot().rolling``: left forward, right forward, sideways.
_COMBINATIONS = {"sum": (1, 1, 0), "difference": (-1, 1, 0), "sideways": (0, 0, 1)}


@lru_cache(maxsize=None)
def _integrable_combination():
    """Which combination of the three rolling constraints integrates: 'sum', 'difference', 'sideways' or 'none'."""
    import sympy as sm

    from pendulum.symbolic.integrability import constraint_matrix, integrable_combinations
    from pendulum.symbolic.robot import two_wheeled_robot

    # The Frobenius test of pendulum.symbolic.integrability on the robot's constraints; tests/course/
    # test_exercises_09.py holds it against the hand derivation (right minus left: 2 d psi' = r (phi_R' - phi_L'),
    # constant coefficients) and against a hand test of the sum and the sideways constraint.
    rb = two_wheeled_robot()
    found = integrable_combinations(constraint_matrix(rb.rolling, rb.q), rb.q)
    if not found:
        return "none"
    (weights, _), = found
    for word, pattern in _COMBINATIONS.items():
        if sm.Matrix(pattern).cross(weights[:, 0]).applyfunc(sm.simplify).is_zero_matrix:
            return word
    raise RuntimeError(f"the integrable combination {list(weights)} is none of {sorted(_COMBINATIONS)}")


@exercise("09.1", "choice", choices=("sum", "difference", "sideways", "none"),
          hint="write each combination out: which one loses x' and y', and are the coefficients of what is left "
               "constant (a rate of a function of the coordinates) or do they turn with psi?",
          mistakes=((lambda: "sideways", "the sideways constraint x' sin(psi) - y' cos(psi) = 0 is the one "
                     "that cannot be integrated: its coefficients turn with psi, and driving and turning make a "
                     "sideways step (parallel parking)"),
                    (lambda: "sum", "the sum ties the forward motion x' cos(psi) + y' sin(psi) to the wheels, but "
                     "its direction turns with psi: no function of position has it as its rate"),
                    (lambda: "none", "subtract the left wheel's forward constraint from the right's: x' and y' "
                     "drop out, and what is left has constant coefficients")),
          explanation=("Right minus left: 2 d psi' - r (phi_R' - phi_L') = 0, with constant coefficients, is the "
                       "rate of 2 d psi - r (phi_R - phi_L): the heading is fixed by the wheel angles, psi = "
                       "r (phi_R - phi_L) / (2 d) + const. The Frobenius test finds that allowed motions and their "
                       "brackets reach five of the six directions: that one combination integrates, the other "
                       "two constraints do not."),
          solution="""
# The Frobenius test on the three rolling constraints: the integrable combination's weights (left, right, sideways).
from pendulum.symbolic.integrability import constraint_matrix, integrable_combinations
(weights_09_1, form_09_1), = integrable_combinations(constraint_matrix(rb.rolling, rb.q), rb.q)
answer_09_1 = {(1, 1, 0): "sum", (-1, 1, 0): "difference", (1, -1, 0): "difference",
               (0, 0, 1): "sideways"}[tuple(int(sm.sign(w)) for w in weights_09_1)]
""")
def _which_combination_integrates():
    """Which combination of the three rolling constraints (left forward, right forward, sideways) integrates to a
    relation h(q) = const: the 'sum' of the forward ones, their 'difference', the 'sideways' one, or 'none'."""
    return _integrable_combination()


# 09.5 -- a design exercise (pendulum.course.design): a speed command that does not tip the robot.

_V09_5 = 1.0                  # [m/s], the speed the command ends at
_PITCH09_5 = 10.0             # [deg], the largest lean allowed
_TAU09_5 = 0.5                # [N m], each motor's limit
_REACH09_5 = 4.5              # [s], the robot must be within 0.02 m/s of 1 m/s from then on
_RAMPS09_5 = (0.05, 8.0)      # [s], the ramp times the check runs
_HORIZON09_5 = 8.0            # [s], the run
_STATES09 = [2, 3, 6, 7, 8]   # psi, theta, v, omega_psi, omega_theta: notebook 09's controlled state


def _gain09():
    """Notebook 09's LQR gain: Bryson's rule with 0.1 rad, 0.05 rad, 0.1 m/s, 1 rad/s, 1 rad/s and 1 N m."""
    Q = np.diag(1 / np.array([0.1, 0.05, 0.1, 1.0, 1.0]) ** 2)
    return _model().lqr(np.zeros(9), states=_STATES09, Q=Q, R=np.eye(2))[0]


def _run_09_5(design):
    """Design ``D``: a smooth step of the speed reference from 0 to 1 m/s over D s, tracked by notebook 09's LQR."""
    try:
        D = float(design)
    except (TypeError, ValueError):
        raise InvalidDesign("answer_09_5 must be one number, the ramp time D [s]") from None
    low, high = _RAMPS09_5
    if not (np.isfinite(D) and low <= D <= high):
        raise InvalidDesign(f"the ramp time D must be a number of seconds in [{low:g}, {high:g}], got {design!r}")
    K = _gain09()

    def torques(t, state):
        s = min(max(t / D, 0.0), 1.0)
        reference = np.array([0.0, 0.0, _V09_5 * s**3 * (10 - 15 * s + 6 * s**2), 0.0, 0.0])
        return -K @ (state[_STATES09] - reference)

    t = np.linspace(0.0, _HORIZON09_5, 801)
    try:
        Y = _model().simulate(np.zeros(9), (0.0, _HORIZON09_5), r=torques, t_eval=t).y
    except ValueError as exc:  # the package's IntegrationError: the run did not finish
        return {UNSTABLE: f"the closed loop could not be simulated ({exc})"}
    if np.abs(Y[3]).max() > np.pi / 3:
        return {UNSTABLE: f"the robot falls ({np.degrees(np.abs(Y[3]).max()):.0f} degrees of pitch)"}
    tau = np.array([torques(ti, yi) for ti, yi in zip(t, Y.T)])
    return {"pitch": float(np.degrees(np.abs(Y[3]).max())), "torque": float(np.abs(tau).max()),
            "reach": settling_time(t, [Y[6] - _V09_5], [0.02])}


@exercise("09.5", "design", unit="D [s], the ramp time of the speed command",
          hint=("a command that changes fast asks the robot to accelerate hard, and it can only accelerate by "
                "leaning forward first (section 7): halve or double D and read what fails."),
          explanation=("Any D that meets the specification is right. The lean and the torque grow as D shrinks "
                       "(about 15 degrees and 1 N m for a step-like 0.1 s, 7 degrees and 0.2 N m at 2 s), and the "
                       "robot is within 0.02 m/s of the speed at most about 1 s after the command ends, so D from "
                       "about 1.2 s to 4 s passes."),
          solution="""
# A gentle ramp: the lean (and the torque) it asks shrinks as D grows; the robot arrives at most ~1 s after D.
answer_09_5 = 2.5
""")
def _speed_command_spec():
    """Design the ramp time D of a 0-to-1 m/s speed command: pitch <= 10 deg, |tau| <= 0.5 N m, there in 4.5 s."""
    # The specification itself is the expected value (pendulum.course.design): the check runs the design on the
    # nonlinear robot; tests/course/test_exercises_09.py holds each requirement against designs known to miss it.
    return Specification(
        task=("D for a speed command from rest to 1 m/s (a smooth step over D s) tracked by notebook 09's LQR on "
              "the nonlinear robot; reached = within 0.02 m/s of 1 m/s from then on"),
        answer="D [s]", run=_run_09_5,
        requirements=(Requirement("largest pitch", "pitch", _PITCH09_5, "tips the robot", "deg"),
                      Requirement("largest |tau|", "torque", _TAU09_5, "saturates", "N m"),
                      Requirement("time to reach 1 m/s", "reach", _REACH09_5, "too slow", "s")),
        example=2.5)
