"""Design exercise 03.4 (issue 28, item 2), tested three ways, and the choice 01.2.

03.4 asks for an integrator setting (method, rtol, atol) whose energy drift on notebook 03's free motion over
5 s is at most 1e-6, in at most 5000 right-hand-side evaluations. The expected verdicts have a reason outside
the check's own run: energy.work_precision (notebook 03's section 2, its own counter) measures each setting, and
every design below is at least 20 % inside or outside the budget and a factor 6 inside or outside the drift target.
"""
import numpy as np

from pendulum.analysis import energy
from pendulum.course import exercises

from _solved import answer


def _verdict(id, design):
    return exercises.verdict(id, design)


def _measured(method, rtol, atol):
    return energy.work_precision(t_span=(0.0, 5.0), settings=[energy.Setting(method, rtol, atol)])[0]


def test_03_4_the_solution_passes():
    assert _verdict("03.4", answer("03.4")).correct
    spec = exercises.expected("03.4")
    assert spec.assess(spec.example).meets
    run = _measured(*spec.example)   # the notebook's own measure: well inside both bounds
    assert run.drift < 1e-7 and run.nfev < 4000


def test_03_4_another_valid_design_passes():
    # A lower-order method, looser: fewer evaluations, more drift, both still inside.
    design = ("RK45", 1e-7, 1e-10)
    assert _verdict("03.4", design).correct, _verdict("03.4", design).text
    run = _measured(*design)
    assert run.drift < 1e-6 / 3 and run.nfev < 4000


def test_03_4_not_accurate_enough():
    # SciPy's defaults (like ode45's): notebook 03's table, 2 % of the energy lost within 5 s, cheaply.
    run = _measured("RK45", 1e-3, 1e-6)
    assert run.drift > 1e-3 and run.nfev < 2000
    text = _verdict("03.4", ("RK45", 1e-3, 1e-6)).text
    assert "not accurate enough (energy drift" in text and "too costly" not in text, text


def test_03_4_too_costly():
    # DOP853 at 1e-11: drift ~1e-11, but more than 7000 evaluations.
    run = _measured("DOP853", 1e-11, 1e-13)
    assert run.drift < 1e-8 and run.nfev > 6500
    text = _verdict("03.4", ("DOP853", 1e-11, 1e-13)).text
    assert "too costly (right-hand-side evaluations" in text and "not accurate" not in text, text


def test_03_4_a_runaway_setting_is_stopped():
    # RK23 at rtol = 1e-13 would need ~1e5 steps: the run stops at four times the budget.
    text = _verdict("03.4", ("RK23", 1e-13, 1e-13)).text
    assert "too costly" in text and "nan" not in text and "not accurate" not in text, text


def test_03_4_a_design_the_check_cannot_run_is_named():
    for design, words in ((("DOP853", 1e-8), "must be a triple"), (("Euler", 1e-3, 1e-6), "method must be one of"),
                          (("RK45", 0.0, 1e-6), "rtol must be a number in"), (("RK45", 1e-3, "x"), "numbers")):
        text = _verdict("03.4", design).text
        assert "not a design the check can run" in text and words in text, text


def test_01_2_choice():
    assert _verdict("01.2", exercises.REGISTRY["01.2"].choices[0]).correct
    # -xdot / (l1 cos gamma1) = -1 rad/s by hand: negative, clockwise.
    assert exercises.expected("01.1") < 0
    for wrong, words in ((1, "counter-clockwise turn carries B towards +x"), (2, "changes sign")):
        text = _verdict("01.2", exercises.REGISTRY["01.2"].choices[wrong]).text
        assert "not yet" in text and words in text, text


# --------------------------------------------------------------------------- exercise 04.4
# 04.4 asks for the joints' dampers (b1, b2) of Figure 4b's run: the bars fall from upright (eq. 22) to the
# statics' equilibrium (about 2.8 rad away) and must settle there within 0.01 rad in 3 s, swinging at most 1 rad
# past it. The reasons for each verdict come from the linearisation about that equilibrium, not from the run.


def _modes(b1, b2):
    import pendulum as pd
    from pendulum.analysis.statics import settled

    p = pd.PAPER.replace(b1=b1, b2=b2, k1=40, k2=20)
    loads = pd.Loads(M1=-15, M2=15, Me=15, Fex=10, Fey=-30)
    A, _ = pd.linearize(settled(p, loads).state(), p, loads, equilibrium="ignore")
    lam = np.linalg.eigvals(A)
    lam = lam[np.abs(lam) > 1e-9]          # the cart's free double zero
    return lam.real.max(), (-lam.real / np.abs(lam)).min()   # the slowest decay rate, the lightest damping ratio


def test_04_4_the_solution_passes():
    assert _verdict("04.4", answer("04.4")).correct
    spec = exercises.expected("04.4")
    assert spec.assess(spec.example).meets
    slowest, zeta = _modes(*spec.example)
    # ln(2.8 / 0.01) / 3.0 1/s = 1.9 s to settle, and well damped (linear overshoot exp(-pi zeta / sqrt(1 - zeta^2)) < 0.15)
    assert slowest < -2.5 and zeta > 0.5


def test_04_4_another_valid_design_passes():
    design = (20.0, 20.0)   # equal dampers, stronger at the second joint than the solution's
    assert _verdict("04.4", design).correct, _verdict("04.4", design).text
    slowest, zeta = _modes(*design)
    assert slowest < -2.0 and zeta > 0.4


def test_04_4_too_slow():
    # b = 80: overdamped (zeta = 1), its slowest mode -0.54 1/s needs ln(10) / 0.54 = 4.3 s for the last factor 10 alone.
    slowest, zeta = _modes(80.0, 80.0)
    assert slowest > -0.6 and zeta > 0.99
    text = _verdict("04.4", (80.0, 80.0)).text
    assert "too slow (settling time" in text and "overshoots" not in text, text


def test_04_4_overshoots():
    # b = 5 (the notebook's): its lightest mode has zeta = 0.12, a linear overshoot of exp(-0.38) = 68 % of the fall.
    slowest, zeta = _modes(5.0, 5.0)
    assert zeta < 0.15
    text = _verdict("04.4", (5.0, 5.0)).text
    assert "overshoots (swing past the settled angle" in text, text


def test_04_4_a_design_the_check_cannot_run_is_named():
    for design, words in ((5.0, "must be a pair"), ((5.0, -1.0), "b2 must be a number in [0, 100]"),
                          ((float("nan"), 5.0), "b1 must be a number in")):
        text = _verdict("04.4", design).text
        assert "not a design the check can run" in text and words in text, text
