"""pendulum.lab: the digital LQR of a rig, run on a plant written in the tests (tests/lab_oracle.py),
not on the package's model; its validation; its C export against its step."""
import dataclasses
import math

import numpy as np
import pytest

import pendulum.lab as lab
from pendulum.lab.export import c_compiler, compile_c
from lab_oracle import balance_failures, motor_force, oracle_loop



def assert_balanced(rig, t, ys, commanded):
    failures = balance_failures(rig, t, ys, commanded)
    assert not failures, failures


# A start tilt of 2-3 degrees on both bars, in the three sign patterns that matter (the same
# way, opposite ways), for the balance tests.
TILTS = [(2.5, 2.0), (3.0, -2.0), (-2.0, 3.0)]


@pytest.fixture(scope="module")
def rig_controller():
    return lab.digital_lqr(lab.RIG)


@pytest.mark.slow
@pytest.mark.portable
@pytest.mark.parametrize("tilt", TILTS)
def test_balances_the_paper_cart_from_a_tilt(rig_controller, tilt):
    t, ys, _, u = oracle_loop(rig_controller, lab.RIG, tilt)
    assert_balanced(lab.RIG, t, ys, u)


@pytest.mark.slow
@pytest.mark.portable
@pytest.mark.parametrize("change", ["masses +5%", "masses -5%", "R_m +10%"])
def test_balances_a_plant_it_was_not_designed_for(rig_controller, change):
    rig = lab.RIG
    p, motor = rig.params, rig.motor
    if change.startswith("masses"):
        s = 1.05 if "+" in change else 0.95
        p = p.replace(ma=p.ma * s, m=[m * s for m in p.m])
    else:
        motor = dataclasses.replace(motor, R_m=motor.R_m * 1.10)
    t, ys, _, u = oracle_loop(rig_controller, rig, (2.5, -2.5), params=p, motor=motor)
    assert_balanced(rig, t, ys, u)


@pytest.mark.slow
@pytest.mark.portable
def test_balances_at_a_doubled_sample_time_redesigned():
    rig = dataclasses.replace(lab.RIG, sample_time=2 * lab.RIG.sample_time)
    c = lab.digital_lqr(rig)
    assert c.sample_time == pytest.approx(0.01)
    t, ys, _, u = oracle_loop(c, rig, (3.0, -2.0))
    assert_balanced(rig, t, ys, u)


@pytest.mark.slow
@pytest.mark.portable
@pytest.mark.parametrize("tilt", [(2.5, 2.0), (3.0, -2.0)])
def test_balances_the_teaching_rig(tilt):
    rig = lab.TEACHING_RIG
    t, ys, _, u = oracle_loop(lab.digital_lqr(rig), rig, tilt)
    assert_balanced(rig, t, ys, u)


@pytest.mark.portable
def test_the_voltage_limit_is_a_clip_not_a_rescale():
    # A 24 V limit cut to 3 V: the commanded volts hit +-3 exactly (clipped), never beyond.
    rig = dataclasses.replace(lab.RIG, voltage_limit=3.0)
    t, ys, applied, u = oracle_loop(lab.digital_lqr(rig), rig, (3.0, 3.0), duration=1.0)
    assert np.abs(u).max() == pytest.approx(3.0, abs=0)
    assert np.abs(applied).max() <= 3.0


def test_the_delay_is_one_sample_as_built(rig_controller):
    # The voltage computed from sample k's counts reaches the motor at sample k + 1: with the
    # rig's one sample, applied[k + 1] is commanded[k], and nothing is applied during sample 0.
    _, _, applied, commanded = oracle_loop(rig_controller, lab.RIG, (2.0, 2.0), duration=0.2)
    assert applied[0] == 0.0
    np.testing.assert_array_equal(applied[1:], commanded[:-1])


@pytest.mark.portable
def test_the_package_loop_agrees_with_the_oracle_loop(rig_controller):
    # The package's closed_loop (its generated equations, its RK4) against the loop here (Lagrange's
    # equations by hand, the motor, encoders and delay written here): the same controller, start,
    # rig and steps give the same counts, so the runs agree far below the verdict's thresholds: to
    # 1e-6, not to the last bit, because the two ways of solving for the accelerations round
    # differently and under other BLAS kernels (OPENBLAS_CORETYPE) that grows to about 3e-9 in 2 s.
    rig = lab.RIG
    t, ys, applied, _ = oracle_loop(rig_controller, rig, (2.5, -2.0), duration=2.0)
    res = lab.closed_loop(rig_controller, rig, ys[0], 2.0, substeps=2)
    assert np.abs(res.y[:, 0, :len(t)].T - ys).max() < 1e-6
    assert np.abs(res.volts[0] - applied).max() < 1e-6


def test_motor_force_is_the_issue_formula():
    m = lab.Motor(R_m=2.0, K_t=0.05, K_m=0.06, K_g=3.0, r=0.02, eta_m=0.9, eta_g=0.8)
    for V, xdot in [(12.0, 0.0), (-5.0, 0.3), (0.0, -1.2)]:
        assert m.force(V, xdot) == pytest.approx(motor_force(m, V, xdot), rel=1e-14)
    # at the no-load speed the back-EMF cancels the supply: V = K_g K_m xdot / r
    assert m.force(6.0, 6.0 * m.r / (m.K_g * m.K_m)) == pytest.approx(0.0, abs=1e-12)


def test_voltage_plant_folds_the_motor_in():
    # A = A_F - B_F damping e_xdot', B = gain B_F, with the damping and gain read off the formula
    import pendulum as pd

    rig = lab.TEACHING_RIG
    A, B = lab.voltage_plant(rig)
    AF, BF = pd.linearize(pd.upright(2), rig.params)
    gain = motor_force(rig.motor, 1.0, 0.0)
    damping = -motor_force(rig.motor, 0.0, 1.0)
    np.testing.assert_allclose(B, gain * BF, rtol=1e-12)
    np.testing.assert_allclose(A[:, 3], AF[:, 3] - damping * BF[:, 0], rtol=1e-12)
    np.testing.assert_allclose(np.delete(A, 3, axis=1), np.delete(AF, 3, axis=1), rtol=1e-12)


def test_encoder_counts_as_the_issue_defines_them():
    rig = lab.RIG
    y = np.array([0.123456, math.pi, math.pi + 0.01, 0, 0, 0])
    c = lab.encoder_counts(y, rig)
    assert c.tolist() == [round(0.123456 / rig.cart_resolution), rig.counts_per_rev // 2,
                          round((math.pi + 0.01) * rig.counts_per_rev / (2 * math.pi))]


def _converged_filter_gain(rig, process_noise):
    # Another method: iterate the Kalman filter's covariance from P = I until it stops changing;
    # its measurement-update gain must be the steady-state current-estimate gain L.
    Phi, Gamma = lab.discrete_plant(rig)
    d = rig.n + 1
    C = np.hstack([np.eye(d), np.zeros((d, d))])
    q = np.array([rig.cart_resolution] + [2 * math.pi / rig.counts_per_rev] * rig.n)
    RN, QN = np.diag(q ** 2 / 12), Gamma @ Gamma.T * process_noise ** 2
    P = np.eye(2 * d)
    for _ in range(20000):
        G = P @ C.T @ np.linalg.inv(C @ P @ C.T + RN)
        P = Phi @ (P - G @ C @ P) @ Phi.T + QN
    return G


def test_kalman_gain_is_the_converged_time_varying_filter():
    c = lab.digital_lqr(lab.RIG)
    np.testing.assert_allclose(c.L, _converged_filter_gain(lab.RIG, 1.0), rtol=1e-6, atol=1e-9)


def test_a_large_process_noise_is_designed_too():
    # process_noise = 100 V is in the documented range; python-control's absolute symmetry test on
    # G QN G' refused it (a TypeError from inside dlqe) before the noise rode on G.
    # The counts are then trusted almost fully and the covariance is nearly singular: the two methods agree to
    # 1e-5 of the gain's largest entry (about 1), not to 1e-6 of each entry.
    c = lab.digital_lqr(lab.RIG, process_noise=100.0)
    assert np.abs(np.linalg.eigvals(c.P)).max() < 1
    np.testing.assert_allclose(c.L, _converged_filter_gain(lab.RIG, 100.0), rtol=1e-4, atol=1e-5)


@pytest.mark.parametrize("cpr, cart, T, noise", [(2 ** 24, 1e-7, 0.05, 1e3), (2 ** 20, 1e-7, 0.05, 1.0),
                                                  (2 ** 24, 2e-9, 0.2, 1.0), (2 ** 24, 1e-5, 0.005, 100.0)])
def test_extreme_encoders_give_a_stable_filter_or_a_clear_error(cpr, cart, T, noise):
    # Fine encoders against a large process noise, all within the documented ranges: scipy's Riccati solver
    # raised "Reordering of (A, B) failed" from deep inside on these. Now a stable filter, or the package's own
    # ValueError naming the arguments.
    rig = dataclasses.replace(lab.RIG, counts_per_rev=cpr, cart_resolution=cart, sample_time=T)
    try:
        c = lab.digital_lqr(rig, process_noise=noise)
    except ValueError as e:
        assert "Kalman filter" in str(e) and "process_noise" in str(e), e
    else:
        assert np.abs(c.poles).max() < 1


def test_every_pole_inside_the_unit_circle():
    for rig in (lab.RIG, lab.TEACHING_RIG):
        assert np.abs(lab.digital_lqr(rig).poles).max() < 1


def test_continuous_gain_fails_when_sampled_slowly():
    # The continuous K, sampled: stable at the rig's 5 ms, unstable at 0.5 s (half a second
    # between corrections is longer than the fastest unstable time constant, about 0.14 s:
    # the largest eigenvalue of the voltage plant's A, checked here too).
    A, _ = lab.voltage_plant(lab.RIG)
    assert 0.12 < 1 / np.linalg.eigvals(A).real.max() < 0.16
    rig = lab.RIG
    K = lab.continuous_gain(rig)
    assert lab.sampled_feedback_radius(K, rig, 0.005) < 1
    assert lab.sampled_feedback_radius(K, rig, 0.5) > 1


def test_step_and_reset_repeat():
    c = lab.digital_lqr(lab.RIG)
    seq = [[0, 2048 + k, 2048 - k] for k in (5, 4, 3, 2)]
    first = [c.step(s) for s in seq]
    c.reset()
    assert [c.step(s) for s in seq] == first


@pytest.mark.skipif(c_compiler() is None, reason="no C compiler on this machine")
@pytest.mark.parametrize("estimator", ["kalman", "difference"])
@pytest.mark.parametrize("rig", [lab.RIG, dataclasses.replace(lab.TEACHING_RIG, delay_samples=0),
                                 dataclasses.replace(lab.RIG, delay_samples=3)], ids=["RIG", "no-delay", "3-delay"])
def test_c_export_agrees_with_step(rig, estimator):
    c = lab.digital_lqr(rig, estimator=estimator)
    src = c.to_c()
    assert "void pendulum_reset(void)" in src and "double pendulum_step(const long counts[])" in src
    cc = compile_c(c)  # cc -std=c99 -pedantic -Wall -Werror
    rng = np.random.default_rng(1)
    up = np.array([0] + [rig.counts_per_rev // 2] * rig.n)
    for _ in range(2):
        c.reset()
        cc.reset()
        for k in range(400):
            counts = up + rng.integers(-40, 41, size=rig.n + 1) * (1 + (k % 7 == 0) * 20)
            assert abs(cc.step(counts) - c.step(counts)) <= 1e-9


@pytest.mark.slow
@pytest.mark.skipif(c_compiler() is None, reason="no C compiler on this machine")
def test_c_export_balances_in_the_loop(rig_controller):
    cc = compile_c(rig_controller)
    t, ys, _, u = oracle_loop(cc, lab.RIG, (2.0, -3.0))
    assert_balanced(lab.RIG, t, ys, u)


@pytest.mark.parametrize("counts, match", [([0, 2048], "counts must hold 3"), ([0, 2048, float("nan")], "finite"),
                                           ([0, 2048, 2048.5], "whole numbers"), ([[0, 1, 2]], "counts must hold 3")])
def test_bad_counts_are_refused(rig_controller, counts, match):
    with pytest.raises(ValueError, match=match):
        rig_controller.step(counts)


@pytest.mark.parametrize("change, match", [
    (dict(sample_time=0.0), r"sample_time must be a finite number in \(0, 1\] s"),
    (dict(sample_time=-0.01), r"sample_time must be a finite number in \(0, 1\] s"),
    (dict(delay_samples=-1), r"delay_samples must be an integer in \[0, 10\]"),
    (dict(voltage_limit=float("nan")), "voltage_limit must be finite"),
    (dict(rail=0.0), r"rail must be a finite number in \(0, 100\] m"),
    (dict(counts_per_rev=4096.0), "counts_per_rev must be an integer"),
])
def test_bad_rig_fields_are_refused(change, match):
    with pytest.raises((ValueError, TypeError), match=match):
        dataclasses.replace(lab.RIG, **change)


@pytest.mark.parametrize("field, value", [("R_m", -1.0), ("R_m", 0.0), ("K_t", -0.1), ("r", 0.0),
                                          ("eta_g", 1.5), ("eta_m", 0.0)])
def test_bad_motor_fields_are_refused(field, value):
    with pytest.raises(ValueError, match=rf"{field} must be a finite number in \("):
        dataclasses.replace(lab.RIG.motor, **{field: value})


def test_other_bad_arguments():
    with pytest.raises(TypeError, match="rig must be a pendulum.lab.Rig"):
        lab.digital_lqr(lab.RIG.params)
    with pytest.raises(ValueError, match="estimator must be one of"):
        lab.digital_lqr(lab.RIG, estimator="luenberger")
    with pytest.raises(ValueError, match=r"Q must be a finite symmetric \(6, 6\)"):
        lab.digital_lqr(lab.RIG, Q=np.eye(5))
    with pytest.raises(ValueError, match="R must be a positive number"):
        lab.digital_lqr(lab.RIG, R=-1.0)
    with pytest.raises(ValueError, match="voltage must be finite"):
        lab.RIG.motor.force(float("nan"), 0.0)
    with pytest.raises(TypeError, match="params must be a Parameters"):
        dataclasses.replace(lab.RIG, params=None)


def test_wilson_interval_known_values():
    # Wilson's interval for 0 of 10 is (0, z^2 / (n + z^2)) = (0, 0.2775); for 10 of 10 the mirror.
    low, high = lab.wilson_interval(0, 10)
    assert low == 0.0 and high == pytest.approx(1.959963984540054 ** 2 / (10 + 1.959963984540054 ** 2))
    low, high = lab.wilson_interval(10, 10)
    assert high == 1.0 and low == pytest.approx(10 / (10 + 1.959963984540054 ** 2))


@pytest.mark.parametrize("n", [1, 3])
def test_any_number_of_bars(n):
    # The same design for a cart-pole and a triple (paper bars): stable poles, n + 1 counts, and for the
    # cart-pole a balance on the oracle plant (tests/oracles.py's chain is written for any n).
    import pendulum as pd

    rig = dataclasses.replace(lab.RIG, params=pd.paper_bars(n))
    c = lab.digital_lqr(rig)
    assert np.abs(c.poles).max() < 1
    assert c.K.shape == (1, 2 * (n + 1) + rig.delay_samples)
    with pytest.raises(ValueError, match=f"counts must hold {n + 1}"):
        c.step([0] * (n + 2))
    if n == 1:
        t, ys, _, u = oracle_loop(c, rig, (2.5,), duration=8.0)
        assert_balanced(rig, t, ys, u)


def test_perturbed_trials_stay_in_their_ranges():
    rng = np.random.default_rng(3)
    params, motors, friction = lab.perturbed_trials(lab.RIG, 200, rng, friction=10.0)
    p0 = lab.RIG.params
    ratios = np.array([[p.ma / p0.ma, *(m / m0 for m, m0 in zip(p.m, p0.m))] for p in params])
    assert 0.95 <= ratios.min() < 0.96 and 1.04 < ratios.max() <= 1.05
    r = np.array([m.R_m for m in motors]) / lab.RIG.motor.R_m
    assert 0.90 <= r.min() < 0.92 and 1.08 < r.max() <= 1.10
    assert 0.0 <= friction.min() and friction.max() <= 10.0


def test_estimates_of_a_rig_at_rest_upright_are_zero(rig_controller):
    counts = np.repeat(lab.upright_counts(lab.RIG)[:, None], 50, axis=1)
    np.testing.assert_array_equal(rig_controller.estimates(counts), 0.0)
    np.testing.assert_array_equal(lab.counts_to_deviation(counts, lab.RIG), 0.0)
