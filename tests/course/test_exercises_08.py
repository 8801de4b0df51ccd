"""Exercises 08.1-08.3 (notebook 08, swing-up): the registered expected values against
independent sources, and wrong answers rejected."""
import math

import numpy as np
from scipy.linalg import expm

import pendulum as pd
from pendulum.course import exercises as ex
from pendulum.analysis import swingup

P = pd.PAPER


def test_08_1_work_is_the_energy_gained():
    # pd.energy (the generated T + V) at upright and hanging at rest, and the plan's feed-forward work.
    gained = pd.energy(np.array([0, math.pi, math.pi, 0, 0, 0]), P) - pd.energy(np.zeros(6), P)
    assert math.isclose(ex.expected("08.1"), gained, rel_tol=1e-12)
    assert ex.verdict("08.1", gained).correct
    # the mistake of raising bar 2 by l2 only is recognised as wrong
    assert not ex.verdict("08.1", P.g * (P.m1 * P.l1 + P.m2 * P.l2)).correct


def test_08_2_growth_time_against_the_linearised_model():
    # Simulate the upright linearisation itself (matrix exponential) from a 1e-9 rad error along the
    # fastest mode: the error reaches 0.1 rad at the expected time.
    A, _ = pd.linearize(pd.upright(), P)
    lam, V = np.linalg.eig(A)
    k = np.argmax(lam.real)
    v = np.real(V[:, k])
    v = 1e-9 * v / np.abs(v[1:3]).max()
    t = ex.expected("08.2")
    grown = expm(A * t) @ v
    assert math.isclose(np.abs(grown[1:3]).max(), 0.1, rel_tol=1e-6)
    assert 2.0 < t < 2.2
    assert not ex.verdict("08.2", math.log(1e8)).correct


def test_08_3_terminal_cart_gain_from_the_riccati_integration():
    # The Riccati equation integrated backwards gives K(duration); its x entry is sqrt(Q_xx / R).
    _, K = pd.swing_up().gains()
    assert math.isclose(K[-1, 0], ex.expected("08.3"), rel_tol=1e-8)
    assert ex.verdict("08.3", 10.0).correct
    assert not ex.verdict("08.3", -10.0).correct and not ex.verdict("08.3", 100.0).correct
    assert swingup.TRACKING_Q[0, 0] == 100.0
