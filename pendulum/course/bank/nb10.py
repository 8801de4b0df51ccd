"""Exercises of notebook 10 (from the paper's LQR to a rig): registry entries and their solutions.

Each entry computes its expected value at check time from :mod:`pendulum.lab`;
``solution=`` is the code a student would write in the notebook (the instructor copy
inserts it between the answer cell and the check). ``tests/course/test_exercises_10.py``
holds each against an independent source.
"""
import math

from pendulum.course.exercises import exercise

# 10 -- beyond the paper: a lab rig (motor, encoders, sampling, delay, observer, C)

#: The sample times [s] exercise 10.4 chooses among, and its start tilt [deg] on bars 1 and 2.
SAMPLE_TIMES_10_4 = (0.01, 0.02, 0.05, 0.10, 0.20)
TILT_10_4 = (3.0, -2.0)
_STABILITY = ("stable", "unstable")


def _rig():
    from pendulum.lab import RIG

    return RIG


@exercise("10.1", "number", unit="N s/m", rtol=1e-6,
          hint="the force is gain (V - K_g K_m xdot / r) with gain = eta_g K_g eta_m K_t / (R_m r): "
               "the coefficient of xdot.",
          mistakes=((lambda: _rig().motor.gain * _rig().motor.K_m / _rig().motor.r,
                     "the motor turns K_g times faster than the pinion: K_g enters twice, once in the "
                     "torque and once in the back-EMF"),
                    (lambda: _rig().motor.K_g * _rig().motor.K_m / _rig().motor.r,
                     "that is the back-EMF in volts per m/s; the damping is that times the force per volt")),
          explanation="The motor turns at K_g xdot / r, so its back-EMF is K_g K_m xdot / r volts, subtracted "
                      "from the supply; the force per volt is eta_g K_g eta_m K_t / (R_m r). Their product, "
                      "(K_g^2 K_t K_m) / (R_m r^2) with lossless gears, is a viscous damper on the cart.",
          solution="""
mot = pendulum.lab.RIG.motor
answer_10_1 = mot.eta_g * mot.K_g * mot.eta_m * mot.K_t / (mot.R_m * mot.r) * mot.K_g * mot.K_m / mot.r
""")
def _back_emf_damping():
    """The back-EMF damping of RIG's motor [N s/m]: the force lost per m/s of cart speed at a fixed voltage."""
    m = _rig().motor
    # Motor.force at two speeds and the same voltage: its slope. tests/course/test_exercises_10.py holds it
    # against the formula written out.
    return float(m.force(0.0, 0.0) - m.force(0.0, 1.0))


@exercise("10.3", "number", unit="rad/s", rtol=1e-6,
          hint="two successive counts differ by a whole number of counts; one count is 2 pi / counts_per_rev "
               "rad, and the difference is divided by the sample time.",
          mistakes=((lambda: 1 / (_rig().counts_per_rev * _rig().sample_time),
                     "a count is a fraction 1/counts_per_rev of a revolution, which is 2 pi rad"),
                    (lambda: 360 / (_rig().counts_per_rev * _rig().sample_time),
                     "that is in degrees per second; the answer is in rad/s")),
          explanation="The difference of two counts over T is a whole number times q / T with q = 2 pi / 4096 rad "
                      "and T = 5 ms: 0.307 rad/s. A bar at rest reads 0 or +-0.307 rad/s, nothing between.",
          solution="""
answer_10_3 = 2 * np.pi / pendulum.lab.RIG.counts_per_rev / pendulum.lab.RIG.sample_time
""")
def _velocity_quantum():
    """The smallest non-zero bar speed [rad/s] a difference of two successive counts of RIG can report."""
    rig = _rig()
    return rig.angle_resolution / rig.sample_time


@exercise("10.2", "choice", choices=_STABILITY,
          hint="sampling at T holds each correction for T, and the delay adds T more: a correction acts on a state "
               "up to 2 T old. A loop that lags by a large fraction of the 0.14 s in which the fastest unstable "
               "motion grows by a factor e cannot keep up.",
          explanation="Every state measured exactly, the continuous K sampled at 50 ms with one sample of delay acts "
                      "on information 50-100 ms old. The loop's eigenvalues leave the unit circle at about 35 ms "
                      "(section 2's figure): at 50 ms it is unstable. The redesign for the sample time "
                      "(section 6) does better.",
          solution="""
K_10_2 = pendulum.lab.continuous_gain(pendulum.lab.RIG)
radius_10_2 = pendulum.lab.sampled_feedback_radius(K_10_2, pendulum.lab.RIG, 0.05, delay=1)
answer_10_2 = "stable" if radius_10_2 < 1 else "unstable"
""")
def _continuous_k_at_50ms():
    """Does the continuous K, sampled at 50 ms with one sample of delay and every state measured exactly,
    still stabilise RIG's linearised plant?"""
    from pendulum.lab import continuous_gain, sampled_feedback_radius

    # The spectral radius of the sampled loop. tests/course/test_exercises_10.py holds the verdict against a
    # simulation of the sampled linear loop and against the radius at a time well inside and well outside.
    radius = sampled_feedback_radius(continuous_gain(_rig()), _rig(), 0.05, delay=1)
    return _STABILITY[radius >= 1]


def balances_at(sample_time):
    """Whether digital_lqr, redesigned for ``sample_time`` [s], balances RIG from :data:`TILT_10_4`."""
    import dataclasses

    import numpy as np

    from pendulum.lab import balanced, closed_loop, digital_lqr

    rig = dataclasses.replace(_rig(), sample_time=sample_time)
    y0 = np.array([0.0, math.pi, math.pi, 0.0, 0.0, 0.0])
    y0[1:3] += np.radians(TILT_10_4)
    return bool(balanced(closed_loop(digital_lqr(rig), rig, y0, 8.0), rig)[0])


@exercise("10.4", "number", unit="s", atol=1e-9,
          hint="redesign for each sample time (dataclasses.replace(pendulum.lab.RIG, sample_time=T), then "
               "pendulum.lab.digital_lqr), run pendulum.lab.closed_loop for 8 s from the tilt and judge with "
               "pendulum.lab.balanced.",
          mistakes=((lambda: 0.20, "that is the largest time of the list, not the largest that balances: run each"),
                    (lambda: 0.10, "section 5's linearised loop with exact states is stable at 100 ms, but the rig's "
                                   "loop also has the counts, the voltage limit and the nonlinear bars: run it")),
          explanation="Redesigned at each sample time, with the delay in the state and the Kalman filter on the "
                      "counts, the LQR balances the paper's cart from this tilt at 50 ms, and not at 100 ms. "
                      "There the linearised loop with exact states is still stable (section 5's table), but in one "
                      "sample the fastest unstable motion grows by a factor exp(7.3 x 0.1), about 2: after the "
                      "tilt the voltage hits its 24 V limit and the bars fall.",
          solution="""
import dataclasses
ok_10_4 = []
for T_10_4 in (0.01, 0.02, 0.05, 0.10, 0.20):
    rig_10_4 = dataclasses.replace(pendulum.lab.RIG, sample_time=T_10_4)
    y0_10_4 = np.array([0.0, np.pi, np.pi, 0.0, 0.0, 0.0])
    y0_10_4[1:3] += np.radians([3.0, -2.0])
    run_10_4 = pendulum.lab.closed_loop(pendulum.lab.digital_lqr(rig_10_4), rig_10_4, y0_10_4, 8.0)
    if pendulum.lab.balanced(run_10_4, rig_10_4)[0]:
        ok_10_4.append(T_10_4)
answer_10_4 = max(ok_10_4)
""")
def _largest_sample_time():
    """The largest of 10, 20, 50, 100 and 200 ms at which digital_lqr, redesigned for it, balances RIG within 8 s
    from gamma = pi + (3, -2) degrees [s]."""
    # The package's loop at each time. tests/course/test_exercises_10.py runs the oracle loop (Lagrange's
    # equations by hand) at the answer and at the next time.
    return max(T for T in SAMPLE_TIMES_10_4 if balances_at(T))


# 10.5 -- a design exercise (pendulum.course.design): the digital LQR's weights for a 50 Hz controller within 12 V.

SAMPLE_TIME_10_5 = 0.02   # [s], a slow microcontroller's 50 Hz
LEAN_10_5 = (3.0, 3.0)    # [deg], both bars leaning the same way, at rest, the cart at the centre
_SETTLE10_5 = 4.5         # [s], the settling time asked (settled: balanced's angle and cart thresholds)
_VMAX10_5 = 12.0          # [V], a 12 V amplifier's range: a design within it runs the same on one
_HORIZON10_5 = 8.0        # [s], the run, as 10.4's
_Q10_5_MAX = 1e8          # the largest weight the check runs; R in _R10_5
_R10_5 = (1e-6, 1e6)


def _run_10_5(design):
    """Design ``(Q, R)``: digital_lqr for RIG at 20 ms, run on the nonlinear model from both bars leaning 3 degrees."""
    import dataclasses

    import numpy as np

    from pendulum.course.bank._common import lqr_weights
    from pendulum.course.design import UNSTABLE, settling_time
    from pendulum.lab import BALANCE, closed_loop, digital_lqr

    Q, R = lqr_weights(design, "answer_10_5", 6, "x, gamma1, gamma2, xdot, gamma1dot, gamma2dot", _Q10_5_MAX,
                       _R10_5)
    rig = dataclasses.replace(_rig(), sample_time=SAMPLE_TIME_10_5)
    try:
        controller = digital_lqr(rig, Q=Q, R=R)
    except (ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
        return {UNSTABLE: f"digital_lqr cannot design a stabilising gain for this Q and R ({exc})"}
    y0 = np.array([0.0, math.pi, math.pi, 0.0, 0.0, 0.0])
    y0[1:3] += np.radians(LEAN_10_5)
    # closed_loop takes fixed Runge-Kutta steps (400 samples of 4): the run ends in bounded time for any gain.
    run = closed_loop(controller, rig, y0, _HORIZON10_5)
    y = run.y[:, 0]
    if run.lost[0]:
        if np.abs(y[0]).max() > rig.rail:
            return {UNSTABLE: f"the cart left the rail (|x| > {rig.rail:g} m)"}
        tilt = math.degrees(np.abs(y[1:3] - math.pi).max())
        return {UNSTABLE: f"a bar fell, {tilt:.0f} degrees from upright when the run gave it up"}
    deviation = np.vstack([np.abs(y[1:3] - math.pi).max(axis=0), y[0]])
    return {"settling": settling_time(run.t, deviation, (BALANCE["angle"], BALANCE["cart"])),
            "volts": float(np.abs(run.volts[0]).max())}


@exercise("10.5", "design",
          unit="(Q, R): Q six weights (x, gamma1, gamma2, xdot, gamma1dot, gamma2dot) or a 6 x 6 matrix, R > 0",
          hint=("start from pendulum.lab.default_weights and read what fails. At rest the Kalman filter starts from "
                "the counts with zero speeds, so the first voltage is -K [x0; 0]: the angle gains times the lean. "
                "A larger R lowers the gains and the voltage and slows the cart's return; q_x / R sets how hard "
                "the cart is pulled back."),
          explanation=("Any Q, R that meets the specification is right. The default weights (R = 1) settle in about "
                       "1.9 s but start with about 13.8 V, the angle gains times the 3 degree lean: "
                       "-(K_gamma1 + K_gamma2) x 0.052 rad. Raising R to 7 lowers it to about 9.4 V and settles "
                       "in about 3.1 s. Q = I with R = 0.001 also passes (about 8.6 V, 3.2 s); Q = I with "
                       "R = 1 leaves the cart creeping back (too slow), and the default Q with R = 0.001 bangs "
                       "between +-24 V and drops the bars."),
          solution="""
# The default weights ask 13.8 V at the first sample (the angle gains times the lean): a dearer volt, R = 7.
Q_10_5, _ = pendulum.lab.default_weights(RIG)
answer_10_5 = (Q_10_5, 7.0)
""")
def _rig_design_spec():
    """Design Q and R of digital_lqr for RIG at 20 ms: from both bars leaning 3 degrees, settle in 4.5 s within 12 V."""
    from pendulum.course.design import Requirement, Specification
    from pendulum.lab import default_weights

    # The specification itself is the expected value (pendulum.course.design): the check runs the design on the
    # rig's nonlinear loop; tests/course/test_exercises_10.py holds each requirement against designs known to miss
    # it, on the oracle loop of tests/lab_oracle.py and by the first voltage -K [x0; 0].
    return Specification(
        task=("Q and R of pendulum.lab.digital_lqr for RIG at a sample time of 20 ms (a 50 Hz microcontroller): "
              "both bars leaning 3 degrees the same way, at rest, the cart at the centre, run 8 s; settled = both "
              "angles within 0.01 rad and the cart within 0.05 m of the centre from then on"),
        answer="(Q, R)", run=_run_10_5,
        requirements=(Requirement("settling time", "settling", _SETTLE10_5, "too slow", "s"),
                      Requirement("peak |V|", "volts", _VMAX10_5, "saturates", "V")),
        example=(default_weights(_rig())[0], 7.0))
