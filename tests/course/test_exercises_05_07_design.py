"""Issue 28 items 2-3 for notebooks 05 and 07: the "why" parts of 05.2 and 07.1 as choices (05.3, 07.2), and the
design exercises 05.6 (a circle speed within a force limit) and 07.6 (a triple's weights), each tested three ways:
its solution passes, a design that misses each requirement gets the matching diagnosis, a second valid design passes.

Each expected verdict has a reason that does not come from the check's own run: for 05.6 the period 2 pi / omega and
the exact scaling of inverse dynamics along eq. (23) (the configuration depends on omega t only, so the speeds scale
like omega and the accelerations like omega^2: Fk, which has no gravity part, is omega^2 times its value at
1 rad/s, and M1 = S + omega^2 D with S and D fixed); for 07.6 the force at the first instant (-K (y0 - Xd), the
state at rest) and the closed-loop poles of the linearisation.
"""
import math

import numpy as np
import pytest

import pendulum as pd
from pendulum.analysis import lqr
from pendulum.analysis.tracking import SIMULATION_1, SIMULATION_2, CircleTrajectory, FeedForward
from pendulum.course import exercises as ex

from _solved import answer as _solution

P = pd.PAPER


def _loads(omega, g2=SIMULATION_1, n=721):
    """The feed-forward over one revolution at phases 2 pi k / (n - 1), whatever omega."""
    circle = CircleTrajectory(g2, omega=omega, radius=0.5, c1=1.0, params=P)
    return FeedForward(circle, P).batch(np.linspace(0.0, circle.period, n))




# --------------------------------------------------------------------------- 05.3: why Fk is the same (and the wrong choices of 05.3 and 07.2)


def test_05_3_the_answer_and_its_premise():
    assert ex.expected("05.3") == "bar 2 only translates"
    # Independent: Fk at t = 0 by the momentum balance (bank nb05._fk_at) has no gamma2 in it; along the whole
    # revolution the two simulations' Fk agree, their M1 does not.
    u1, u2 = _loads(1.0, SIMULATION_1, 181), _loads(1.0, SIMULATION_2, 181)
    assert np.allclose(u1[0], u2[0], rtol=0, atol=1e-9) and np.abs(u1[1] - u2[1]).max() > 0.1
    assert ex.verdict("05.3", "Bar 2 only translates").correct


@pytest.mark.parametrize("id_, choice, words", [
    ("05.3", "gravity is the same", "gravity is vertical"),
    ("05.3", "t = 0 is symmetric", "at every instant"),
    ("05.3", "the motors cancel out", "equal and opposite pairs"),
    ("07.2", "the chain is at rest", "never depends on the speeds"),
    ("07.2", "gravity is not in M", "gravity is not the reason"),
    ("07.2", "the cart is free", "row and column of x")])
def test_each_wrong_choice_is_diagnosed(id_, choice, words):
    v = ex.verdict(id_, choice)
    assert not v.correct and words in v.text, v.text


# --------------------------------------------------------------------------- 05.6: a circle speed


def test_05_6_the_solution_passes_by_a_margin():
    omega = _solution("05.6")
    assert ex.verdict("05.6", omega).correct
    spec = ex.expected("05.6")
    assert spec.assess(spec.example).meets
    # Why: 2 pi / 2.5 = 2.51 s < 3 s; Fk = 2.5^2 x 3 N = 18.75 N < 30 N; M1 8 % below its limit.
    assert 2 * math.pi / omega < 0.9 * 3.0
    assert np.abs(_loads(omega)[1]).max() < 0.95 * 50.0


def test_05_6_the_cart_force_scales_like_omega_squared():
    # Eq. (23) depends on omega t only and Fk has no gravity part: Fk(omega) = omega^2 Fk(1 rad/s), exactly.
    assert np.allclose(_loads(3.5)[0], 3.5 ** 2 * _loads(1.0)[0], rtol=1e-9, atol=1e-9)


def test_05_6_another_valid_design_passes():
    assert ex.verdict("05.6", 2.3).correct   # 2.73 s a revolution, Fk 15.9 N, M1 about 44.6 N m


def test_05_6_too_slow():
    # 2 pi / 1.5 = 4.19 s > 3 s; the loads are smaller than the solution's.
    text = ex.verdict("05.6", 1.5).text
    assert "too slow (one revolution 4.19 s" in text and "saturates" not in text


def test_05_6_motor_1_saturates_first():
    # M1 = S + omega^2 D at fixed phases; S and D from the runs at 1 and 2 rad/s predict M1's peak at 3.1 rad/s.
    u1, u2 = _loads(1.0)[1], _loads(2.0)[1]
    D = (u2 - u1) / 3.0
    predicted = np.abs(u1 - D + 3.1 ** 2 * D).max()
    assert predicted > 51.0 and 3.0 * 3.1 ** 2 < 29.0   # M1 over 50 N m, Fk (3 N (rad/s)^-2 omega^2) under 30 N
    text = ex.verdict("05.6", 3.1).text
    assert "saturates (peak |M1|" in text and "|Fk|" not in text and "too slow" not in text


def test_05_6_the_cart_saturates():
    # Fk's peak at 3.5 rad/s: 3 N x 3.5^2 = 36.75 N > 30 N.
    assert "saturates (peak |Fk| 36.8 N" in ex.verdict("05.6", 3.5).text


@pytest.mark.parametrize("design, words", [("fast", "must be one number"), (True, "must be one number"),
                                           (-1.0, "in [0.05, 20] rad/s"), (float("nan"), "in [0.05, 20] rad/s")])
def test_05_6_a_design_the_check_cannot_run_is_named(design, words):
    text = ex.verdict("05.6", design).text
    assert "not a design the check can run" in text and words in text, text


# --------------------------------------------------------------------------- 07.2: why M_g1g1 is constant


def test_07_2_the_answer_and_its_premise():
    assert ex.expected("07.2") == "only bar 1 turns"
    bars = pd.paper_bars(5)
    by_hand = bars.m[0] * bars.l[0] ** 2 / 3 + sum(bars.m[1:]) * bars.l[0] ** 2   # bar 1 turns, the rest ride its tip
    for q in np.random.default_rng(11).uniform(-3, 3, (4, 6)):
        assert math.isclose(pd.mass_matrix(q, bars)[1, 1], by_hand, rel_tol=1e-12)


# --------------------------------------------------------------------------- 07.6: a triple's weights

Xd3 = pd.upright(3, x=1.0)
BARS3 = pd.paper_bars(3)


def _gain(Q, R):
    return pd.lqr_gain(Xd3, BARS3, Q=np.diag(np.asarray(Q, float)), R=R).K


def _first_force(Q, R):
    return abs(_gain(Q, R)[0, 1:4].sum()) * 0.05   # -K (y0 - Xd), all three angles 0.05 rad, at rest


def _slowest_pole(Q, R):
    return lqr.closed_loop_poles(_gain(Q, R), BARS3, Xd3).real.max()


SECTION_5_2 = ([1000.0, 100, 100, 100, 1, 1, 1, 1], 1.0)


def test_07_6_the_solution_passes():
    design = _solution("07.6")
    assert ex.verdict("07.6", design).correct
    spec = ex.expected("07.6")
    assert spec.assess(spec.example).meets
    # Why it can: the first force is 10 % under the limit, and the slowest pole (-1.47 1/s) shrinks an error
    # to 10 % in ln(10) / 1.47 = 1.6 s, well inside 4.5 s.
    assert _first_force(*design) < 28.0 and _slowest_pole(*design) < -1.4
    m = spec.assess(design).measurements
    assert m["settling"] < 0.95 * 4.5 and m["force"] < 0.95 * 30.0


def test_07_6_another_valid_design_passes():
    other = ([500.0, 100, 100, 100, 1, 1, 1, 1], 1.0)
    assert ex.verdict("07.6", other).correct
    assert not np.allclose(_gain(*other), _gain(*_solution("07.6")), rtol=0.05)


def test_07_6_too_slow():
    # Q = I: the slowest pole -0.28 1/s leaves exp(-0.28 x 4.5) = 28 % of an error after 4.5 s; it starts gently.
    assert _slowest_pole(np.ones(8), 1.0) > -0.3 and _first_force(np.ones(8), 1.0) < 15.0
    text = ex.verdict("07.6", (np.eye(8), 1.0)).text
    assert "too slow" in text and "saturates" not in text


def test_07_6_saturates():
    # Section 5.2's design: the first instant alone asks -K dy0 = 32.1 N > 30 N (notebook 07 prints it).
    assert _first_force(*SECTION_5_2) > 31.5
    text = ex.verdict("07.6", SECTION_5_2).text
    assert "saturates (peak |Fk|" in text and "too slow" not in text


def test_07_6_unstable():
    # q_x = 0: the cart's double zero is unweighted and undamped: no stabilising LQR gain.
    text = ex.verdict("07.6", ([0.0, 1, 1, 1, 1, 1, 1, 1], 1.0)).text
    assert "the design is unstable (the Riccati equation has no stabilising solution" in text


@pytest.mark.parametrize("design, words", [
    ("Q = I", "must be a pair (Q, R)"),
    ((np.ones(6), 1.0), "eight weights or an 8 x 8 matrix, got shape (6,)"),
    (([-1, 1, 1, 1, 1, 1, 1, 1], 1.0), "positive semi-definite"),
    ((np.eye(8), 0.0), "R must be a number in"),
    ((np.eye(8) * 1e9, 1.0), "entries up to"),
    ((np.triu(np.ones((8, 8))), 1.0), "symmetric"),
])
def test_07_6_a_design_the_check_cannot_run_is_named(design, words):
    text = ex.verdict("07.6", design).text
    assert "not a design the check can run" in text and words in text, text
