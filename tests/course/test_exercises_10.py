"""Exercises 10.1-10.4 (notebook 10, a lab rig): the registered expected values against independent
sources (the issue's formulas written out, a simulation of the sampled linear loop, the oracle loop of
tests/lab_oracle.py), and named mistakes rejected."""
import dataclasses
import math

import numpy as np
import pytest

import pendulum.lab as lab
from lab_oracle import balance_failures, motor_force, oracle_loop
from pendulum.course import exercises as ex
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
