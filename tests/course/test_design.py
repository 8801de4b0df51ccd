"""Design exercises (issue 28, item 2): the engine, and exercise 06.4 tested three ways.

06.4 asks for Q and R: from bar 1 knocked 0.1 rad off upright, settle in 2 s within 50 N and stay on a rail of
+-0.25 m. Its check runs the design on the nonlinear model. Each expected verdict below has a reason that does not
come from that run: the closed-loop poles of the linearisation (a slowest pole at -0.33 1/s cannot bring a state
within 10 % of its start in 2 s: exp(-0.33 * 2) = 0.52), the force at the first instant (-K (y0 - Xd), exactly
K_gamma1 * 0.1 rad) and LQR theory (with q_x = 0 the cart's double zero is undetectable: no stabilising gain).
"""
import math

import numpy as np
import pytest

import pendulum as pd
from pendulum.analysis import lqr
from pendulum.course import exercises
from pendulum.course.design import (UNSTABLE, Assessment, InvalidDesign, Requirement, Specification, failures,
                                    settling_time)

Xd = lqr.PAPER_XD


def _verdict(design):
    return exercises.verdict("06.4", design)


def _slowest_pole(Q, R):
    return lqr.closed_loop_poles(pd.lqr_gain(Xd, pd.PAPER, Q=np.asarray(Q, float) if np.ndim(Q) == 2
                                             else np.diag(Q), R=R).K, pd.PAPER).real.max()


def _first_force(Q, R):
    K = pd.lqr_gain(Xd, pd.PAPER, Q=np.asarray(Q, float) if np.ndim(Q) == 2 else np.diag(Q), R=R).K
    return abs(K[0, 1]) * 0.1  # -K (y0 - Xd) with y0 - Xd = (0, 0.1, 0, 0, 0, 0)


# --------------------------------------------------------------------------- the engine


def _toy(measured):
    return Specification("a toy", "a number", lambda design: measured(design),
                         (Requirement("time", "t", 2.0, "too slow", "s"),
                          Requirement("margin", "m", 0.5, "not accurate enough", at_most=False)), example=1.0)


def test_a_specification_judges_every_requirement_and_names_each_miss():
    spec = _toy(lambda d: {"t": d, "m": 1.0 / d})
    assert spec.assess(1.0).meets and failures(spec, 1.0) == []
    assert failures(spec, 3.0) == ["too slow (time 3 s, asked <= 2 s)", "not accurate enough (margin 0.333, asked >= 0.5)"]
    assert failures(spec, math.inf)[0] == "too slow (time beyond the run, asked <= 2 s)"
    assert not Requirement("x", "x", 1.0, "bad").met(float("nan"))
    # A run stopped early measures NaN: not a "nan" in the verdict, and the measured miss alone when there is one.
    assert failures(spec, math.nan) == ["time not measured: the run was stopped", "margin not measured: the run was stopped"]
    stopped = _toy(lambda d: {"t": math.inf, "m": math.nan})
    assert failures(stopped, 1.0) == ["too slow (time beyond the run, asked <= 2 s)"]
    assert spec.describe() == "a toy: time <= 2 s; margin >= 0.5"
    unstable = _toy(lambda d: {UNSTABLE: "it falls"})
    assert unstable.assess(1.0) == Assessment({UNSTABLE: "it falls"}, ("unstable (it falls)",))
    with pytest.raises(TypeError, match="must return a Specification"):
        failures(1.0, 1.0)
    with pytest.raises(KeyError, match="measured no 'm'"):
        _toy(lambda d: {"t": 1.0}).assess(1.0)


def test_settling_time():
    t = np.linspace(0.0, 1.0, 11)
    assert settling_time(t, [np.exp(-5 * t)], [0.1]) == pytest.approx(0.5)   # exp(-5 t) <= 0.1 from t = 0.46
    assert settling_time(t, [np.ones(11)], [0.1]) == math.inf
    assert settling_time(t, [np.zeros(11)], [0.1]) == 0.0


# --------------------------------------------------------------------------- exercise 06.4


def test_the_solution_passes():
    item = exercises.REGISTRY["06.4"]
    namespace = {"np": np, "pd": pd}
    exec(item.solution, namespace)
    assert _verdict(namespace["answer_06_4"]).correct
    spec = exercises.expected("06.4")
    assert spec.assess(spec.example).meets
    # Why it can pass: its slowest pole is six times faster than Q = I's, and it starts below the limit.
    Q, R = spec.example
    assert _slowest_pole(Q, R) < -2.0 and _first_force(Q, R) < 40.0


def test_other_valid_designs_pass():
    # Cheaper force instead of heavier weights (R = 0.01, Q = I), and much heavier weights on the cart.
    for design in ((np.eye(6), 0.01), ([1e4, 1, 1, 1e3, 1, 1], 1.0)):
        assert _verdict(design).correct, _verdict(design).text
    assert not np.allclose(pd.lqr_gain(Xd, pd.PAPER, R=0.01).K, pd.lqr_gain(Xd, pd.PAPER, Q=np.diag(
        [1000.0, 1, 1, 100, 1, 1])).K, rtol=0.1)


def test_too_slow():
    # Q = I, R = 1: the slowest pole -0.33 1/s, so 2 s shrink an error by exp(-0.67) ~ 0.5 only.
    assert _slowest_pole(np.eye(6), 1.0) > -0.4
    text = _verdict((np.eye(6), 1.0)).text
    assert "too slow" in text and "saturates" not in text and "rail" not in text


def test_saturates():
    # R = 1e-3: the first instant alone asks K_gamma1 * 0.1 rad = 61 N > 50 N.
    assert _first_force(np.ones(6), 1e-3) > 55.0
    text = _verdict((np.eye(6), 1e-3)).text
    assert "saturates (peak |Fk|" in text and "too slow" not in text and "rail" not in text


def test_leaves_the_rail():
    # q_x = 0.01: K_x = 0.1 N/m, a spring ten times softer than Q = I's; the cart runs 0.65 m the wrong way.
    text = _verdict(([0.01, 1, 1, 1, 1, 1], 1.0)).text
    assert "leaves the rail (cart's excursion" in text


def test_unstable():
    # q_x = 0: nothing weighs the cart's position, whose double zero no gain may leave: no stabilising LQR.
    text = _verdict(([0.0, 1, 1, 1, 1, 1], 1.0)).text
    assert "not yet: the design is unstable (the Riccati equation has no stabilising solution" in text


@pytest.mark.parametrize("design, words", [
    ("Q = I", "must be a pair (Q, R)"),
    (([1, 2, 3], 1.0), "six weights or a 6 x 6 matrix, got shape (3,)"),
    (([-1, 1, 1, 1, 1, 1], 1.0), "positive semi-definite"),
    ((np.eye(6), 0.0), "R must be a number in"),
    ((np.eye(6), float("nan")), "R must be a number in"),
    ((np.triu(np.ones((6, 6))), 1.0), "symmetric"),
])
def test_a_design_the_check_cannot_run_is_named(design, words):
    text = _verdict(design).text
    assert "not a design the check can run" in text and words in text, text


def test_the_run_is_bounded_for_an_extreme_design():
    with pytest.raises(InvalidDesign, match="entries up to"):
        exercises.expected("06.4").assess((np.eye(6) * 1e9, 1.0))
