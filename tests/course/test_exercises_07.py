"""Exercises 07.1-07.4 (notebook 07, n bars on a cart): the registered expected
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


def test_07_2_swing_frequency_on_a_free_cart(capsys):
    # By hand (the registry's explanation): horizontal momentum (ma + m) x'' + m (l/2) g'' = 0 and the
    # moments about A, (m l^2/3) g'' + m (l/2) x'' = -m g (l/2) g; eliminating x'' gives omega^2.
    p = paper_bars(1)
    ma, m, l, g = p.ma, p.m[0], p.l[0], p.g
    omega = math.sqrt(m * g * l / 2 / (m * l ** 2 / 3 - (m * l / 2) ** 2 / (ma + m)))
    assert ex.expected("07.2") == pytest.approx(omega, rel=1e-9)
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
    ok, out = _check(capsys, "07.2", math.sqrt(3 * g / (2 * l)))
    assert not ok and "fixed pivot" in out


def test_07_3_push_on_the_upright_cart_pole(capsys):
    p = paper_bars(1)
    F = 1.0
    # Textbook cart-pole (Barto et al. 1983, corrected by Florian 2007) at gamma = pi, at rest.
    xdd, _ = textbook_cart_pole_accelerations(math.pi, 0.0, F, p.g, p.ma, p.m[0], p.l[0])
    assert ex.expected("07.3") == pytest.approx(xdd, rel=1e-12)
    # Analytic: a uniform rod pushed sideways at an end resists like a quarter of its mass.
    assert ex.expected("07.3") == pytest.approx(F / (p.ma + p.m[0] / 4), rel=1e-12)
    ok, out = _check(capsys, "07.3", F / (p.ma + p.m[0]))
    assert not ok and "rigidly" in out
    ok, out = _check(capsys, "07.3", -ex.expected("07.3"))
    assert not ok and "sign" in out


def test_07_3_gravity_does_not_enter_at_the_instant_of_the_push():
    # Upright and at rest, gravity has no moment about A: x'' is the same for any g.
    for g in (0.0, 1.0, 30.0):
        acc = pd.accelerations(0.0, pd.upright(1), paper_bars(1).replace(g=g), pd.Loads(Fk=1.0))
        assert acc[0] == pytest.approx(ex.expected("07.3"), rel=1e-12)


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


def test_07_4_one_unstable_mode_per_upright_bar(capsys):
    p = paper_bars(5)
    y = np.array([1.0, 0.0, 0.0, np.pi, np.pi, np.pi] + [0.0] * 6)   # bars 1-2 hanging, 3-5 upright
    # By hand: the potential's Hessian in absolute angles is diagonal, +g l_j (m_j/2 + masses beyond)
    # for a hanging bar, minus that for an upright one (V = -g l_j (m_j/2 + beyond) cos gamma_j).
    ms, l = np.array(p.m), np.array(p.l)
    beyond = np.array([ms[j + 1:].sum() for j in range(p.n)])
    K = np.diag([0.0, *(p.g * l * (ms / 2 + beyond) * np.array([1, 1, -1, -1, -1]))])
    M = np.asarray(pd.mass_matrix(y[:6], p), dtype=float)
    A, _ = pd.linearize(y, p)
    assert np.allclose(M @ A[6:, :6], -K, atol=1e-9)          # the generated Jacobian is that stiffness
    # Sylvester: M > 0, so lambda^2 (the eigenvalues of -M^-1 K) has as many positive values as K has
    # negative entries, each a real pair +-lambda.
    assert np.all(np.linalg.eigvalsh(M) > 0)          # three negative entries of K, by construction above
    assert np.sum(np.linalg.eigvals(A).real > 1e-9) == 3
    assert ex.expected("07.4") == 3
    for wrong in (5, 6, 2):
        ok, out = _check(capsys, "07.4", wrong)
        assert not ok and out.startswith("[07.4] not yet")
