"""Notebook 05's exercises 05.1, 05.2 and 05.5 (05.4 is in test_exercises.py): the registered answers agree with independent
sources, and wrong answers are rejected (with the known slips named)."""
import math

import numpy as np
import pytest
from scipy.optimize import brentq

import pendulum as pd
from pendulum.course import exercises as ex
from pendulum.analysis.tracking import FeedForward, floquet_multipliers
from pendulum.analysis.tracking import SIMULATION_1, SIMULATION_2, CircleTrajectory

P = pd.PAPER


def _check(capsys, id_, answer):
    v = ex.verdict(id_, answer)  # what check() prints, as data
    return v.correct, v.text + "\n"


def _circle(g2, omega=1.0):
    return CircleTrajectory(g2, omega=omega, radius=0.5, c1=1.0, params=P)


# --------------------------------------------------------------------------- 05.2: Fk at t = 0

def _mass_centre_x(q):
    """x of the system's mass centre from the mechanism's points (cart at A, bar centres midway)."""
    pts = pd.positions(q, P)
    A, B, E = (np.asarray(pts[k], dtype=float) for k in ("A", "P1", "P2"))
    return (P.ma * A[0] + P.m1 * (A[0] + B[0]) / 2 + P.m2 * (B[0] + E[0]) / 2) / (P.ma + P.m1 + P.m2)


@pytest.mark.parametrize("g2", [SIMULATION_1, SIMULATION_2])
def test_cart_force_against_inverse_dynamics_and_the_mass_centre(g2):
    expected = ex.expected("05.2")
    circle = _circle(g2)
    # The package's inverse dynamics at t = 0 (the analytic value is its momentum balance).
    assert pd.inverse_dynamics(*circle(0.0), P)[0] == pytest.approx(expected, rel=1e-9, abs=1e-12)
    # Newton's second law for the whole system, with the mass centre's acceleration by a
    # central difference of the mechanism's positions along eq. (23) (error ~ h^2).
    h = 1e-4
    xc = [_mass_centre_x(circle(t)[0]) for t in (-h, 0.0, h)]
    a = (xc[0] - 2 * xc[1] + xc[2]) / h ** 2
    assert (P.ma + P.m1 + P.m2) * a == pytest.approx(expected, rel=1e-5)


def test_cart_force_slips_are_named(capsys):
    total = P.ma + P.m1 + P.m2
    ok, out = _check(capsys, "05.2", -total * 0.5 * 1.0 ** 2)   # every body moving like B
    assert ok is False and "every body like the joint B" in out
    # Half a turn later, B leftmost: the same balance at omega t = pi, from the package.
    fk_pi = pd.inverse_dynamics(*_circle(SIMULATION_1)(math.pi), P)[0]
    ok, out = _check(capsys, "05.2", fk_pi)
    assert ok is False and "half a turn later" in out
    ok, out = _check(capsys, "05.2", -ex.expected("05.2"))
    assert ok is False and "sign is wrong" in out
    ok, out = _check(capsys, "05.2", 0.0)
    assert ok is False and out.startswith("[05.2] not yet")


# --------------------------------------------------------------------------- 05.5: motor 2 unloads

def _max_M2(g2, omega):
    circle = _circle(g2, omega)
    t = np.linspace(0.0, circle.period, 1441)  # the angles omega t hold gamma2 exactly
    return FeedForward(circle, P).batch(t)[2].max()


@pytest.mark.parametrize("g2", [SIMULATION_1, SIMULATION_2])
def test_motor2_unloads_where_inverse_dynamics_says(g2):
    expected = ex.expected("05.5")
    # Root of "max of M2 over a revolution" in omega, by the package's inverse dynamics:
    # the same for both simulations (sin pi/4 = sin 3pi/4).
    assert brentq(lambda w: _max_M2(g2, w), 1.0, 5.0, xtol=1e-12) == pytest.approx(expected, rel=1e-8)
    # Just below, motor 2 pushes all the way round; just above, somewhere it pulls.
    assert _max_M2(g2, 0.99 * expected) < 0 < _max_M2(g2, 1.01 * expected)


def test_motor2_wrong_answers_are_rejected(capsys):
    ok, out = _check(capsys, "05.5", math.sqrt(P.g / 0.5))
    assert ok is False and "keep the sin(gamma2)" in out
    ok, out = _check(capsys, "05.5", math.sqrt(P.g * math.sin(math.pi / 4) / P.l2))
    assert ok is False and "not l2" in out
    # omega* = sqrt(g sin(pi/4) / R) = sqrt(9.98 * 0.70711 / 0.5) = 3.7569 rad/s (Table 1's g,
    # the paper's R = 0.5 m). Read off the explorer's 0.1 rad/s steps, 3.8 is 1.1 % off,
    # outside the exercise's rtol = 1e-3; 3.757 is within 1e-4 of it.
    assert math.sqrt(9.98 * math.sin(math.pi / 4) / 0.5) == pytest.approx(3.7569, abs=1e-4)
    ok, out = _check(capsys, "05.5", 3.8)
    assert ok is False and "too large" in out
    ok, out = _check(capsys, "05.5", 3.757)
    assert ok is True


# --------------------------------------------------------------------------- 05.1: why simulation 2 leaves first

def test_why_simulation_2_leaves_first_against_floquet_and_geometry():
    assert ex.expected("05.1") == "bar 2 above its joint"
    # Independent of the solve's measures: the Floquet rates over a whole revolution
    # (notebook 05, section 6) make simulation 2 the more unstable case ...
    rate = {g2: math.log(abs(floquet_multipliers(FeedForward(_circle(g2), P))[0])) / (2 * math.pi)
            for g2 in (SIMULATION_1, SIMULATION_2)}
    assert rate[SIMULATION_2] > 3 * rate[SIMULATION_1] > 0
    # ... and by hand (Table 2: E - B = l2 (sin gamma2, -cos gamma2)) bar 2 points up only there,
    # while the reach (eq. 23: min angle between the bars pi/12 in both) is the same.
    assert -P.l2 * math.cos(SIMULATION_2) > 0 > -P.l2 * math.cos(SIMULATION_1)
    t = np.linspace(0.0, 2 * math.pi, 721)
    for g2 in (SIMULATION_1, SIMULATION_2):
        assert _circle(g2).reach(t)[1].min() == pytest.approx(math.pi / 12, abs=1e-6)


@pytest.mark.parametrize("answer, words", [
    ("nearer full extension", "paper's explanation"),
    ("larger motor loads", "nearly the same"),
    ("faster joints", "the same x(t)"),
    ("simulation 2", "is not one of"),
    (2, "expected text"),
])
def test_why_wrong_answers_are_rejected(answer, words, capsys):
    ok, out = _check(capsys, "05.1", answer)
    assert ok is False and out.startswith("[05.1] not yet") and words in out


def test_why_accepts_any_case_and_spacing(capsys):
    ok, _ = _check(capsys, "05.1", "  Bar 2  above its JOINT ")
    assert ok is True
