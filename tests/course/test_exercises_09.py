"""Exercises 09.1-09.4 (notebook 09, the two-wheeled robot): the registered expected values against
hand formulas, and the named slips recognised."""
import numpy as np
import pytest

from pendulum.course import exercises as ex
from pendulum.symbolic.robot import ROBOT_VALUES

from _solved import answer

P = ROBOT_VALUES
A_FWD = P["m_b"] + 2 * P["m_w"] + 2 * P["J_a"] / P["r"] ** 2      # forward mass, wheels' spin included
B_PITCH = P["I_y"] + P["m_b"] * P["l"] ** 2                          # body about the axle
C = P["m_b"] * P["l"]                                                # their coupling, upright


def test_09_2_start_acceleration_by_hand():
    # By hand: [[a, c], [c, b]] [v', theta''] = [2 tau / r, -2 tau] (the motors' reaction on the body).
    tau = 0.5
    v_dot = 2 * tau * (B_PITCH / P["r"] + C) / (A_FWD * B_PITCH - C**2)
    assert ex.expected("09.2") == pytest.approx(v_dot, rel=1e-12)
    assert ex.verdict("09.2", v_dot).correct
    slip = ex.verdict("09.2", 2 * tau / P["r"] / (P["m_b"] + 2 * P["m_w"]))
    assert not slip.correct and "cart" in slip.text
    no_reaction = np.linalg.solve([[A_FWD, C], [C, B_PITCH]], [2 * tau / P["r"], 0.0])[0]
    slip = ex.verdict("09.2", no_reaction)
    assert not slip.correct and "-tau on the body" in slip.text


def test_09_3_pitch_growth_rate_by_hand():
    # v' = -c theta'' / a (no forward stiffness) into the pitch equation: lambda^2 = m_b g l / (b - c^2/a).
    lam = np.sqrt(P["m_b"] * P["g"] * P["l"] / (B_PITCH - C**2 / A_FWD))
    assert ex.expected("09.3") == pytest.approx(lam, rel=1e-12)
    fixed_axle = np.sqrt(P["m_b"] * P["g"] * P["l"] / B_PITCH)
    assert fixed_axle < lam                                  # rolling wheels make it fall faster
    slip = ex.verdict("09.3", fixed_axle)
    assert not slip.correct and "fixed axle" in slip.text


def _hand_linearization(v0):
    """(y, psi, theta, v, omega_psi, omega_theta) linearized by hand, heading along x at speed v0."""
    I_yaw = P["I_z"] + 2 * P["J_d"] + 2 * P["d"] ** 2 * (P["m_w"] + P["J_a"] / P["r"] ** 2)
    Minv = np.linalg.inv([[A_FWD, C], [C, B_PITCH]])
    A = np.zeros((6, 6))
    A[0, 1] = v0                            # y' = v sin(psi)
    A[1, 4] = A[2, 5] = 1.0
    A[[3, 5], 2] = Minv @ [0.0, P["m_b"] * P["g"] * P["l"]]
    B = np.zeros((6, 2))
    B[[3, 5], :] = Minv @ np.array([[1 / P["r"], 1 / P["r"]], [-1.0, -1.0]])
    B[4] = np.array([-1.0, 1.0]) * P["d"] / (P["r"] * I_yaw)
    return A, B


def test_09_4_sideways_controllability_by_hand():
    ranks = []
    for v0 in (0.0, 0.5):
        A, B = _hand_linearization(v0)
        ranks.append(np.linalg.matrix_rank(np.hstack([np.linalg.matrix_power(A, k) @ B for k in range(6)])))
    assert ranks == [5, 6]
    assert np.array_equal(ex.expected("09.4"), ranks)
    slip = ex.verdict("09.4", np.array([6, 6]))
    assert not slip.correct and "at rest" in slip.text


def test_09_hand_linearization_matches_the_package():
    # The hand model above is the package's linearization restricted to the six states (a check of the
    # hand model itself, so that 09.4's ranks are not a coincidence).
    from pendulum.multibody import MultibodyModel
    from pendulum.symbolic.robot import two_wheeled_robot

    rb = two_wheeled_robot()
    model = MultibodyModel(rb.method, rb.values(), inputs=rb.inputs)
    keep = [1, 2, 3, 6, 7, 8]
    for v0 in (0.0, 0.5):
        A, B = model.linearize(np.r_[np.zeros(6), v0, 0.0, 0.0])
        A_hand, B_hand = _hand_linearization(v0)
        assert np.allclose(A[np.ix_(keep, keep)], A_hand, atol=1e-12)
        assert np.allclose(B[keep], B_hand, atol=1e-12)


def test_09_1_the_difference_integrates_by_hand():
    import sympy as sm
    import sympy.physics.mechanics as me

    from pendulum.symbolic.robot import two_wheeled_robot

    rb = two_wheeled_robot()
    t = me.dynamicsymbols._t
    x, y, psi, theta, phi_L, phi_R = rb.q
    r, d = (s for s in rb.params if s.name in ("r", "d"))
    left, right, sideways = rb.rolling
    # By hand: right minus left is the rate of h = 2 d psi - r (phi_R - phi_L), so it integrates.
    assert sm.expand(right - left - (2 * d * psi - r * (phi_R - phi_L)).diff(t)) == 0
    # The sum, as a one-form in (x, y, psi, phi_L, phi_R), has coefficients 2 cos(psi), 2 sin(psi) on dx, dy:
    # d(2 cos psi)/dpsi = -2 sin psi != 0 = d(coefficient of dpsi)/dx, and no entry divides that away (the
    # dx and dy coefficients would need a common factor making cos and sin both exact in psi alone).
    rates = [qi.diff(t) for qi in (x, y, psi, phi_L, phi_R)]
    w = sm.Matrix([sm.expand(left + right).coeff(rate) for rate in rates])
    assert w[0] == 2 * sm.cos(psi) and w[1] == 2 * sm.sin(psi) and w[2] == 0
    assert ex.expected("09.1") == "difference"
    for slip, words in (("sideways", "parallel parking"), ("sum", "turns with psi"), ("none", "subtract")):
        v = ex.verdict("09.1", slip)
        assert not v.correct and words in v.text
    assert ex.verdict("09.1", " Difference ").correct


def test_09_1_is_asked_before_the_notebook_answers_it():
    import nbformat
    from pathlib import Path

    from pendulum.course.lint import exercise_cells

    name = "09-two-wheeled-robot.ipynb"
    nb = nbformat.read(str(Path(__file__).resolve().parents[2] / "notebooks" / name), as_version=4)
    (found,) = [e for e in exercise_cells(nb, name).exercises if e.id == "09.1"]
    answers = [i for i, c in enumerate(nb.cells) if "2d\\,\\dot\\psi" in c.source or "constraint_count(" in c.source]
    assert answers and found.check < min(answers)


# 09.5 -- a design exercise: the ramp time D of a 0-to-1 m/s speed command, tracked by notebook 09's LQR.

def _smooth_step(s):
    return s**3 * (10 - 15 * s + 6 * s**2)


def test_09_5_the_solution_and_another_ramp_pass():
    assert ex.verdict("09.5", answer("09.5")).correct
    assert ex.verdict("09.5", 2.0).correct


def test_09_5_a_step_tips_the_robot_and_saturates():
    # D = 0.1 s is almost a step: in the first 0.1 s the state has hardly moved, so each motor gives about
    # -K_v * (0 - 1 m/s) = K_v * 1 m/s, over the 0.5 N m limit; and it must lean hard to follow.
    from pendulum.course.bank import nb09
    K_v = abs(nb09._gain09()[0, 2])
    assert K_v * 1.0 > 0.5
    text = ex.verdict("09.5", 0.1).text
    assert "tips the robot (largest pitch" in text and "saturates (largest |tau|" in text
    assert "too slow" not in text


def test_09_5_a_slow_ramp_is_too_slow():
    # D = 6 s: at 4.5 s the command itself is still 0.1 m/s short of 1 m/s (smooth step at s = 0.75: 0.896).
    assert 1.0 - _smooth_step(4.5 / 6.0) > 0.05
    text = ex.verdict("09.5", 6.0).text
    assert "too slow (time to reach 1 m/s" in text and "tips" not in text and "saturates" not in text


def test_09_5_a_design_the_check_cannot_run_is_named():
    for design, words in (("fast", "must be one number"), (0.0, "in [0.05, 8]"), (float("inf"), "in [0.05, 8]")):
        text = ex.verdict("09.5", design).text
        assert "not a design the check can run" in text and words in text, text
