"""Exercises 07.1-07.5 (notebook 07, n bars on a cart): the registered expected
values against independent sources, and wrong answers rejected."""
import math

import numpy as np
import pytest

from pendulum.course import exercises as ex
import pendulum as pd
from oracles import textbook_cart_pole_accelerations
from pendulum import paper_bars


def _check(capsys, id_, answer):
    v = ex.verdict(id_, answer)  # what check() prints, as data
    return v.correct, v.text + "\n"


def test_07_3_swing_frequency_on_a_free_cart(capsys):
    # By hand (the registry's explanation): horizontal momentum (ma + m) x'' + m (l/2) g'' = 0 and the
    # moments about A, (m l^2/3) g'' + m (l/2) x'' = -m g (l/2) g; eliminating x'' gives omega^2.
    p = paper_bars(1)
    ma, m, l, g = p.ma, p.m[0], p.l[0], p.g
    omega = math.sqrt(m * g * l / 2 / (m * l ** 2 / 3 - (m * l / 2) ** 2 / (ma + m)))
    assert ex.expected("07.3") == pytest.approx(omega, rel=1e-9)
    # A third source: a small swing simulated with the chain model, its period from the
    # upward zero crossings of gamma (amplitude 0.01 rad: the nonlinear shift is ~1e-5).
    y0 = pd.hanging(1)
    y0[1] = 0.01
    t = np.linspace(0.0, 10.0, 20001)
    sol = pd.simulate(y0, (0.0, 10.0), p, t_eval=t, rtol=1e-10, atol=1e-12)
    gam = sol.y[1]
    up = np.nonzero((gam[:-1] < 0) & (gam[1:] >= 0))[0]
    # linear interpolation of each crossing between samples
    crossings = t[up] - gam[up] * (t[up + 1] - t[up]) / (gam[up + 1] - gam[up])
    period = np.diff(crossings).mean()
    assert 2 * math.pi / period == pytest.approx(omega, rel=1e-4)
    # The fixed pivot (sqrt(3 g / 2 l)) is a named slip.
    ok, out = _check(capsys, "07.3", math.sqrt(3 * g / (2 * l)))
    assert not ok and "fixed pivot" in out


def test_07_4_push_on_the_upright_cart_pole(capsys):
    p = paper_bars(1)
    F = 1.0
    # Textbook cart-pole (Barto et al. 1983, corrected by Florian 2007) at gamma = pi, at rest.
    xdd, _ = textbook_cart_pole_accelerations(math.pi, 0.0, F, p.g, p.ma, p.m[0], p.l[0])
    assert ex.expected("07.4") == pytest.approx(xdd, rel=1e-12)
    # Analytic: a uniform rod pushed sideways at an end resists like a quarter of its mass.
    assert ex.expected("07.4") == pytest.approx(F / (p.ma + p.m[0] / 4), rel=1e-12)
    ok, out = _check(capsys, "07.4", F / (p.ma + p.m[0]))
    assert not ok and "rigidly" in out
    ok, out = _check(capsys, "07.4", -ex.expected("07.4"))
    assert not ok and "sign" in out


def test_07_4_gravity_does_not_enter_at_the_instant_of_the_push():
    # Upright and at rest, gravity has no moment about A: x'' is the same for any g.
    for g in (0.0, 1.0, 30.0):
        acc = pd.accelerations(0.0, pd.upright(1), paper_bars(1).replace(g=g), pd.Loads(Fk=1.0))
        assert acc[0] == pytest.approx(ex.expected("07.4"), rel=1e-12)


def test_07_1_first_diagonal_entry_is_state_independent(capsys):
    p = paper_bars(5)
    # Analytic (absolute angles): bar 1 about its end plus the bars beyond as point masses at its tip.
    hand = p.m[0] * p.l[0] ** 2 / 3 + sum(p.m[1:]) * p.l[0] ** 2
    assert ex.expected("07.1") == pytest.approx(hand, rel=1e-12)
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = np.concatenate([rng.uniform(-2, 2, 1), rng.uniform(-7, 7, 5)])
        assert pd.mass_matrix(q, p)[1, 1] == pytest.approx(hand, rel=1e-12)
    for wrong, word in ((p.m[0] * p.l[0] ** 2 / 3, "bar 1 alone"), (sum(p.m) * sum(p.l) ** 2 / 3, "straight stick")):
        ok, out = _check(capsys, "07.1", wrong)
        assert not ok and word in out


def test_07_5_upright_fall_rate_equals_the_hanging_swing(capsys):
    p = paper_bars(1)
    m, l, ma, g = p.m[0], p.l[0], p.ma, p.g
    # By hand: momentum (free cart) and moments about A give the effective inertia
    # m l^2/3 - (m l/2)^2 / (ma + m) = 2/3 - 1/3 = 1/3 kg m^2; gravity's stiffness upright is -m g l/2.
    lam = math.sqrt(m * g * l / 2 / (m * l**2 / 3 - (m * l / 2) ** 2 / (ma + m)))
    assert lam == pytest.approx(math.sqrt(3 * 9.98), rel=1e-12)
    assert ex.expected("07.5") == pytest.approx(lam, rel=1e-9)
    # The same number as 07.3's hanging swing (the stiffness only changes sign).
    assert ex.expected("07.5") == pytest.approx(ex.expected("07.3"), rel=1e-9)
    # And the nonlinear model falls at that rate: a 1e-6 tilt grows by e^(lambda t) (the -lambda part has died).
    sol = pd.simulate(pd.upright(1) + np.array([0, 1e-6, 0, 0]), (0, 2.0), p, t_eval=[1.0, 2.0], rtol=1e-12, atol=1e-14)
    tilt = sol.y[1] - np.pi
    assert math.log(tilt[1] / tilt[0]) == pytest.approx(lam, rel=1e-3)
    ok, out = _check(capsys, "07.5", math.sqrt(3 * g / (2 * l)))
    assert not ok and "fixed pivot" in out
