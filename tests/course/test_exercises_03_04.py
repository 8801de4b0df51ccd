"""Exercises 03.1-03.3 and 04.1-04.3 (notebooks 03 and 04): the registered
expected values agree with independent sources, and wrong answers are rejected."""
import math

import numpy as np
import pytest

import pendulum as pd
from pendulum.analysis import statics as eqm
from pendulum.course import exercises as ex
from pendulum.course.bank import nb03

P = pd.PAPER
M_TOTAL = P.ma + P.m1 + P.m2
# Notebook 04's run (the paper's Figure 4b): joints, loads, eq. (22)'s start, 30 s.
PARAMS04 = P.replace(b1=5, b2=5, k1=40, k2=20)
LOADS04 = pd.Loads(M1=-15, M2=15, Me=15, Fex=10, Fey=-30)
Y0_04 = np.array([1.0, math.pi, math.pi, 0.0, 0.0, 0.0])


def _check(capsys, id_, answer):
    v = ex.verdict(id_, answer)  # what check() prints, as data
    return v.correct, v.text + "\n"


@pytest.fixture(scope="module")
def run04():
    return pd.simulate(Y0_04, (0, 30.0), PARAMS04, LOADS04)


# --------------------------------------------------------------------------- 03

def test_03_1_by_hand_and_slips(capsys):
    # Bar 1 horizontal: CM1 at the rail's height; bar 2 hangs from B: CM2 l2/2 below it.
    assert ex.expected("03.1") == pytest.approx(-P.m2 * P.g * P.l2 / 2, rel=1e-12)
    ok, out = _check(capsys, "03.1", -P.m2 * 9.81 * P.l2 / 2)
    assert not ok and "g = 9.81" in out
    ok, out = _check(capsys, "03.1", -P.m2 * P.g * P.l2)  # CM2 put at the end of bar 2
    assert not ok and "2 times too large in size" in out


def test_03_2_by_hand_and_rejects_the_wrong_end(capsys):
    # Both bars horizontal: E(0) = 0; hanging at rest: V = -g (m1 l1/2 + m2 (l1 + l2/2)).
    assert ex.expected("03.2") == pytest.approx(P.g * (P.m1 * P.l1 / 2 + P.m2 * (P.l1 + P.l2 / 2)), rel=1e-12)
    # Only bar 1's drop (bar 2 forgotten) is wrong.
    ok, out = _check(capsys, "03.2", P.g * P.m1 * P.l1 / 2)
    assert not ok and "too small" in out


def test_03_3_by_hand_and_by_simulation(capsys):
    # Hand formula: x_G(0) with the cart at 0, CM1 at l1/2, CM2 at l1 + l2/2 (both bars horizontal).
    by_hand = (P.m1 * P.l1 / 2 + P.m2 * (P.l1 + P.l2 / 2)) / M_TOTAL
    assert ex.expected("03.3") == pytest.approx(by_hand, rel=1e-12)
    # The damped motion itself: after 60 s the cart is there, at rest, the bars hanging.
    sol = pd.simulate(np.array(nb03._Y03_2), (0, 60), P.replace(b1=0.7, b2=0.7))
    end = sol.y[:, -1]
    assert end[0] == pytest.approx(by_hand, abs=1e-3)
    assert np.abs(end[1:]).max() < 1e-3
    assert ex.verdict("03.3", end[0])  # a student reading the simulation passes
    capsys.readouterr()


@pytest.mark.parametrize("answer, words", [
    (0.0, "mass centre x_G that stays put"),                       # the cart back at its start
    ((P.m1 * P.l1 / 2 + P.m2 * (P.l1 + P.l2 / 2)) / (P.m1 + P.m2), "bars alone"),
    (P.l1 + P.l2, "too large"),                                     # under the end effector
])
def test_03_3_rejects_wrong_answers(answer, words, capsys):
    ok, out = _check(capsys, "03.3", answer)
    assert ok is False and out.startswith("[03.3] not yet") and words in out


# --------------------------------------------------------------------------- 04

def test_04_1_by_simulation(run04, capsys):
    # The equations of motion at the end of the run (transient ~ exp(-0.9 * 30)).
    acc = pd.rhs(30.0, run04.y[:, -1], PARAMS04, LOADS04)[3]
    assert ex.expected("04.1") == pytest.approx(acc, rel=1e-8)
    ok, out = _check(capsys, "04.1", LOADS04.Fex / P.ma)
    assert not ok and "cart alone" in out


def test_04_2_by_simulation(run04, capsys):
    y = run04.y[:, -1]
    P_loads, P_dampers = pd.power(30.0, y, PARAMS04, LOADS04)
    assert ex.expected("04.2") == pytest.approx(P_loads, rel=1e-8)
    # ...and it is Fex times the speed the simulation reached; the dampers are idle.
    assert ex.expected("04.2") == pytest.approx(LOADS04.Fex * y[3], rel=1e-8)
    assert abs(P_dampers) < 1e-12
    assert ex.verdict("04.2", P_loads)
    capsys.readouterr()


@pytest.mark.parametrize("answer, words", [
    (10.0 ** 2 * 30.0 / P.ma, "cart alone"),
    (10.0 * 10.0 / M_TOTAL, "force times velocity"),
    (300.0, "about 2 times too small"),   # the mean rate 0 -> 30 s of Fex's work
])
def test_04_2_rejects_wrong_answers(answer, words, capsys):
    ok, out = _check(capsys, "04.2", answer)
    assert ok is False and out.startswith("[04.2] not yet") and words in out


def _tip_ahead(q, params):
    pts = pd.positions(q, params)
    return float(pts["P2"][0] - pts["A"][0])


def test_04_3_by_simulation_and_small_angle_statics():
    loads = pd.Loads(Fex=10, Fey=-30)
    assert ex.expected("04.3") == "ahead"
    # The simulation from eq. (22) with the motors off ends with E ahead of the cart.
    sol = pd.simulate(Y0_04, (0, 30.0), PARAMS04, loads)
    assert _tip_ahead(sol.y[:3, -1], PARAMS04) > 0
    assert np.abs(sol.y[4:, -1]).max() < 1e-6
    # Small-angle statics by hand about hanging, in the cart's frame (a = Fex / M):
    # generalized forces of Fex at E and of -m_i a at the mass centres, and the
    # stiffness of the springs, gravity and Fey (pulling E down).
    p, a = PARAMS04, loads.Fex / M_TOTAL
    f = np.array([loads.Fex * p.l1 - a * (p.m1 * p.l1 / 2 + p.m2 * p.l1),
                  loads.Fex * p.l2 - a * p.m2 * p.l2 / 2])
    K = np.array([[p.k1 + p.k2 + p.g * (p.m1 / 2 + p.m2) * p.l1 - loads.Fey * p.l1, -p.k2],
                  [-p.k2, p.k2 + p.g * p.m2 * p.l2 / 2 - loads.Fey * p.l2]])
    gamma = np.linalg.solve(K, f)
    assert np.all(gamma > 0)
    assert gamma == pytest.approx(sol.y[1:3, -1], rel=0.05)   # linear vs. nonlinear statics
    # ... and so is how far E settles ahead of the cart: l1 sin g1 + l2 sin g2.
    ahead = p.l1 * math.sin(gamma[0]) + p.l2 * math.sin(gamma[1])
    assert _tip_ahead(sol.y[:3, -1], PARAMS04) == pytest.approx(ahead, rel=0.05)


def test_04_3_mistake_message_is_true(capsys):
    # The slip's message: pushing the cart instead (Fk = 10 N, Fex = 0) puts E behind it.
    pushed = eqm.settled(PARAMS04, pd.Loads(Fk=10, Fey=-30))
    assert _tip_ahead(pushed.state()[:3], PARAMS04) < 0
    ok, out = _check(capsys, "04.3", "behind")
    assert not ok and "pulls at E" in out
    ok, out = _check(capsys, "04.3", "forward")
    assert not ok and "is not one of" in out
    ok, out = _check(capsys, "04.3", " Ahead ")
    assert ok, out
