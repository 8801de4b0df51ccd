"""Exercises 08.1-08.4 (notebook 08, swing-up): the registered expected values against
independent sources, and wrong answers rejected."""
import math

import numpy as np
import pytest
from scipy.linalg import expm

import pendulum as pd
from pendulum.course import exercises as ex

from _solved import answer

P = pd.PAPER


def test_08_1_pivot_rate_against_the_linearisation():
    # The cart-pole's bar row with the cart held (x'' = 0): the package's linearisation at upright gives
    # M qdd = (M A[2:, :2]) q; the bar's rate is sqrt(stiffness / inertia) from its (bar, bar) entries.
    p = pd.paper_bars(1)
    M = np.asarray(pd.mass_matrix(pd.upright(1)[:2], p), dtype=float)
    A, _ = pd.linearize(pd.upright(1), p)
    stiff = (M @ A[2:, :2])[1, 1]
    assert math.isclose(ex.expected("08.1"), math.sqrt(stiff / M[1, 1]), rel_tol=1e-9)
    assert ex.verdict("08.1", math.sqrt(1.5 * p.g)).correct
    assert not ex.verdict("08.1", math.sqrt(p.g)).correct      # the point mass at the tip


def test_08_3_growth_time_against_the_linearised_model():
    # Simulate the upright linearisation itself (matrix exponential) from a 1e-9 rad error along the
    # fastest mode: the error reaches 0.1 rad at the expected time.
    A, _ = pd.linearize(pd.upright(), P)
    lam, V = np.linalg.eig(A)
    k = np.argmax(lam.real)
    v = np.real(V[:, k])
    v = 1e-9 * v / np.abs(v[1:3]).max()
    t = ex.expected("08.3")
    grown = expm(A * t) @ v
    assert math.isclose(np.abs(grown[1:3]).max(), 0.1, rel_tol=1e-6)
    assert 2.0 < t < 2.2
    assert not ex.verdict("08.3", math.log(1e8)).correct


def test_08_4_work_is_the_energy_gained():
    # pd.energy (the generated T + V) at upright and hanging at rest.
    gained = pd.energy(pd.upright(), P) - pd.energy(pd.hanging(), P)
    assert math.isclose(ex.expected("08.4"), gained, rel_tol=1e-12)
    assert ex.verdict("08.4", gained).correct
    # the mistake of raising bar 2 by l2 only is recognised as wrong
    assert not ex.verdict("08.4", P.g * (P.m1 * P.l1 + P.m2 * P.l2)).correct


# 08.2 -- a design exercise: the cart-pole's swing-up duration within |x| <= 1.2 m and |Fk| <= 50 N. Each verdict's
# reason: the plan's own peak |x| and |Fk| (pd.swing_up without limits), far from the bounds.

def test_08_2_the_solution_and_another_duration_pass():
    assert ex.verdict("08.2", answer("08.2")).correct
    # A much longer swing (3.6 s, the cart's runs narrow again after 3.2 s) is as right.
    assert ex.verdict("08.2", 3.6).correct


def test_08_2_too_short_saturates():
    # 1 s: the gentlest plan needs about 84 N (pd.swing_up's own refusal names it), well over 50 N.
    with pytest.raises(ValueError, match="too low"):
        pd.swing_up(pd.paper_bars(1), duration=1.0, rail=1.2, force_limit=50.0 / 0.9)
    text = ex.verdict("08.2", 1.0).text
    assert "saturates (plan's peak |Fk|" in text and "leaves the rail" not in text


def test_08_2_too_long_leaves_the_rail():
    # 6 s: the slow pumping runs the cart about 2 m out.
    text = ex.verdict("08.2", 6.0).text
    assert "leaves the rail (plan's peak |x|" in text


def test_08_2_no_plan_and_bad_designs_are_named():
    assert "unstable (no swing-up plan of duration 0.8 s" in ex.verdict("08.2", 0.8).text
    for design, words in (("1.5 s", "must be one number"), (-1.0, "in [0.5, 10]"), (float("nan"), "in [0.5, 10]")):
        text = ex.verdict("08.2", design).text
        assert "not a design the check can run" in text and words in text, text
