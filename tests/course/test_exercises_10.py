"""Exercises 10.1-10.5 (notebook 10, a lab rig): the registered expected values against independent
sources (the issue's formulas written out, a simulation of the sampled linear loop, the oracle loop of
tests/lab_oracle.py), and named mistakes rejected.

The design exercise 10.5 is tested three ways: its solution passes, a design that misses each requirement gets
the matching diagnosis, a second, different design passes. Each verdict is held against the oracle loop (the
plant by Lagrange's equations written in the tests, its own encoders, hold and delay) and a hand reason: the
first voltage -K [x0; 0] (at rest the Kalman filter starts from the counts with zero speeds) and the slowest
closed-loop pole of the sampled linear loop. Every design is at least 20 % inside or outside each bound
(settling 4.5 s, peak 12 V) on the oracle.
"""
import dataclasses
import math

import numpy as np
import pytest

import pendulum
import pendulum.lab as lab
from _solved import answer
from lab_oracle import balance_failures, motor_force, oracle_loop
from pendulum.course import exercises as ex
from pendulum.course.design import settling_time
from pendulum.course.bank import nb10


def test_10_1_back_emf_damping_is_the_formula():
    # issue 31: F = eta_g K_g eta_m K_t (V - K_g K_m xdot / r) / (R_m r); the damping is -dF/dxdot,
    # here K_g^2 K_t K_m / (R_m r^2) for RIG's lossless gears.
    m = lab.RIG.motor
    assert ex.expected("10.1") == pytest.approx(m.K_g ** 2 * m.K_t * m.K_m / (m.R_m * m.r ** 2), rel=1e-12)
    assert ex.expected("10.1") == pytest.approx(-motor_force(m, 0.0, 1.0), rel=1e-12)
    v = ex.verdict("10.1", m.gain * m.K_m / m.r)
    assert not v.correct and "K_g enters twice" in v.text


def test_10_3_velocity_quantum():
    # One count of 4096 a turn over 5 ms: 2 pi / 4096 / 0.005 rad/s; the difference of the counts of a
    # slowly turning bar takes only whole multiples of it (checked on a sampled ramp).
    q = 2 * math.pi / 4096 / 0.005
    assert ex.expected("10.3") == pytest.approx(q, rel=1e-12)
    t = np.arange(200) * 0.005
    counts = np.rint((math.pi + 0.05 * t) * 4096 / (2 * math.pi))
    speeds = np.diff(counts) * (2 * math.pi / 4096) / 0.005
    assert set(np.round(speeds / q, 9)) <= {0.0, 1.0}
    assert not ex.verdict("10.3", 1 / (4096 * 0.005)).correct


def _sampled_linear_loop_grows(T, delay, steps=400):
    # The linearised plant's exact zero-order-hold step from scipy's matrix exponential (not control.c2d),
    # the continuous K applied to the exact state, one sample late: does the state grow?
    from scipy.linalg import expm

    A, B = lab.voltage_plant(lab.RIG)
    K = lab.continuous_gain(lab.RIG)
    n = A.shape[0]
    M = expm(np.block([[A, B], [np.zeros((1, n + 1))]]) * T)
    Phi, Gam = M[:n, :n], M[:n, n:]
    x = np.zeros(n)
    x[1] = 1e-3
    queue = [0.0] * delay
    for _ in range(steps):
        queue.append(float(-(K @ x)[0]))
        x = Phi @ x + Gam[:, 0] * queue.pop(0)
    return np.abs(x).max() > 1.0


def test_10_2_continuous_k_at_50_ms_with_delay():
    assert ex.expected("10.2") == "unstable"
    assert _sampled_linear_loop_grows(0.05, 1)
    assert not _sampled_linear_loop_grows(0.005, 1)  # the same loop at the rig's 5 ms settles
    assert not ex.verdict("10.2", "stable").correct


@pytest.mark.slow
@pytest.mark.portable
def test_10_4_largest_sample_time_on_the_oracle_plant():
    # The answer balances on the plant written in the tests; the next time of the list does not.
    best = ex.expected("10.4")
    assert best in nb10.SAMPLE_TIMES_10_4[:-1]
    following = nb10.SAMPLE_TIMES_10_4[nb10.SAMPLE_TIMES_10_4.index(best) + 1]
    for T, ok in ((best, True), (following, False)):
        rig = dataclasses.replace(lab.RIG, sample_time=T)
        t, ys, _, u = oracle_loop(lab.digital_lqr(rig), rig, nb10.TILT_10_4)
        assert (not balance_failures(rig, t, ys, u)) == ok, T


# --------------------------------------------------------------------------- 10.5: a 50 Hz controller within 12 V

RIG_10_5 = dataclasses.replace(lab.RIG, sample_time=nb10.SAMPLE_TIME_10_5)
BRYSON = lab.default_weights(lab.RIG)[0]
SETTLE, VMAX = 4.5, 12.0   # the specification, as notebook 10's question states it


def _controller(Q, R):
    Q = np.asarray(Q, dtype=float)
    return lab.digital_lqr(RIG_10_5, Q=np.diag(Q) if Q.ndim == 1 else Q, R=R)


def _first_voltage(Q, R):
    # At rest the Kalman filter's first estimate is the counts' positions with zero speeds, so the first
    # voltage is -K [e0; 0]: the angle gains times the lean as 4096-count encoders read it (34 counts for 3 deg).
    lean = np.rint(np.radians(nb10.LEAN_10_5) * 4096 / (2 * math.pi)) * 2 * math.pi / 4096
    return float(-(_controller(Q, R).K[0, 1:3] @ lean))


def _slowest_time_constant(Q, R):
    # The regulator's slowest closed-loop pole of the sampled linear loop (delay in the state): tau = -T / ln|z|.
    c = _controller(Q, R)
    z = np.abs(c.poles[:7]).max()
    return -RIG_10_5.sample_time / math.log(z)


def _oracle(Q, R):
    """Peak commanded |V| and settling time of the design on the oracle loop (inf: not settled by 8 s)."""
    t, ys, _, commanded = oracle_loop(_controller(Q, R), RIG_10_5, nb10.LEAN_10_5)
    if t[-1] < 8.0 - 1e-9:
        return np.abs(commanded).max(), math.inf, True
    # The oracle is the plant; the settling rule is the course's one (angles 0.01 rad, cart 0.05 m), as the
    # question states it.
    settle = settling_time(t, [ys[:, 1] - math.pi, ys[:, 2] - math.pi, ys[:, 0]], [0.01, 0.01, 0.05])
    return float(np.abs(commanded).max()), settle, False


def _passes_with_margin(Q, R):
    volts, settle, lost = _oracle(Q, R)
    assert not lost and volts < 0.8 * VMAX and settle < 0.8 * SETTLE, (volts, settle)


@pytest.mark.portable
def test_10_5_the_solution_passes_by_a_margin():
    Q, R = answer("10.5", pendulum=pendulum, RIG=lab.RIG)
    assert ex.verdict("10.5", (Q, R)).correct
    spec = ex.expected("10.5")
    assert spec.assess(spec.example).meets
    # Why it can: the first voltage, the angle gains times the lean, is 9.4 V (22 % under 12 V), and the slowest
    # pole's time constant, 1.3 s, leaves 4.5 s for three of them.
    assert _first_voltage(Q, R) < 0.8 * VMAX and _slowest_time_constant(Q, R) < SETTLE / 3
    _passes_with_margin(Q, R)
    m = spec.assess((Q, R)).measurements
    assert m["volts"] < 0.8 * VMAX and m["settling"] < 0.8 * SETTLE


@pytest.mark.portable
def test_10_5_another_valid_design_passes():
    # Q = I with a cheap volt: every error weighed alike; its gain differs from the solution's (the cart's speed
    # gain -4.8 against +0.5 V s/m). 8.6 V and 3.2 s on the oracle.
    other = (np.ones(6), 1e-3)
    assert not np.allclose(_controller(*other).K, _controller(BRYSON, 7.0).K, rtol=0.05)
    assert ex.verdict("10.5", other).correct
    _passes_with_margin(*other)


@pytest.mark.portable
def test_10_5_the_default_weights_with_a_cheaper_volt_saturate():
    # R = 0.1: the first voltage -K [x0; 0] is 27.5 V, more than the 24 V amplifier gives: the run clips at
    # 24 V, twice the 12 V asked; it still settles fast (tau 0.4 s).
    design = (BRYSON, 0.1)
    assert _first_voltage(*design) > 24.0 and _slowest_time_constant(*design) < 0.5
    volts, settle, lost = _oracle(*design)
    assert not lost and volts > 1.2 * VMAX and settle < 0.8 * SETTLE
    text = ex.verdict("10.5", design).text
    assert "saturates (peak |V| 24 V, asked <= 12 V)" in text and "too slow" not in text, text


@pytest.mark.portable
def test_10_5_q_identity_is_too_slow():
    # Q = I, R = 1: the cart is barely weighed (K_x 0.8 V/m); the slowest pole, |z| = 0.9988, has a time constant
    # of 16 s, so the cart's excursion is not back within 0.05 m in 8 s. Its first voltage is 6.9 V.
    design = (np.eye(6), 1.0)
    assert _slowest_time_constant(*design) > 2 * 8.0 and _first_voltage(*design) < 0.8 * VMAX
    volts, settle, lost = _oracle(*design)
    assert not lost and volts < 0.8 * VMAX and settle > 1.2 * SETTLE
    text = ex.verdict("10.5", design).text
    assert "too slow (settling time beyond the run, asked <= 4.5 s)" in text and "saturates" not in text, text


@pytest.mark.portable
def test_10_5_too_cheap_a_volt_drops_the_bars():
    # The default Q with R = 0.001: the first voltage would be 65 V, nearly three times what the amplifier gives;
    # the loop bangs between +-24 V and the bars fall, on the oracle plant too.
    design = (BRYSON, 1e-3)
    assert _first_voltage(*design) > 2.5 * 24.0
    assert _oracle(*design)[2]
    text = ex.verdict("10.5", design).text
    assert "the design is unstable (a bar fell" in text, text


@pytest.mark.parametrize("design, words", [
    ("Q = default", "must be a pair (Q, R)"),
    ((np.ones(5), 1.0), "six weights or a 6 x 6 matrix, got shape (5,)"),
    (([-1, 1, 1, 1, 1, 1], 1.0), "positive semi-definite"),
    ((np.eye(6), 0.0), "R must be a number in [1e-06, 1e+06]"),
    ((np.eye(6), float("nan")), "R must be a number in"),
    ((np.eye(6) * 1e9, 1.0), "entries up to 1e+08"),
    ((np.triu(np.ones((6, 6))), 1.0), "symmetric"),
])
def test_10_5_a_design_the_check_cannot_run_is_named(design, words):
    text = ex.verdict("10.5", design).text
    assert "not a design the check can run" in text and words in text, text


@pytest.mark.portable
def test_10_5_the_corners_of_the_allowed_ranges_are_judged():
    # The check designs and runs them (fixed Runge-Kutta steps) like any other. Q = 0: nothing pulls the cart back
    # (K_x = 0), so it never returns to the centre: too slow. Q = 1e8 I with R = 1e-6 is Q = I at R = 1e-14: with
    # the delay in the state Q = I's gain converges as R -> 0 (the same at R = 1e-8), and that gain passes
    # (as Q = I at R = 1e-3 does, above).
    assert abs(_controller(np.zeros(6), 1e6).K[0, 0]) < 1e-9
    assert "too slow" in ex.verdict("10.5", (np.zeros(6), 1e6)).text
    assert np.allclose(_controller(np.ones(6), 1e-14).K, _controller(np.ones(6), 1e-8).K, rtol=1e-3)
    assert ex.verdict("10.5", (np.eye(6) * 1e8, 1e-6)).correct
