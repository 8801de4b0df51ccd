"""The Gibbs-Appell equations against Kane's and Lagrange's methods (independent oracles)."""
import numpy as np
import pytest
import sympy as sm

from pendulum.symbolic.crosscheck import kane_equations, lagrange_equations
from pendulum.symbolic.gibbs_appell import equations_of_motion
from pendulum.symbolic.mechanism import cart_chain


def _is_zero(matrix):
    return all(sm.simplify(e) == 0 for e in matrix)


def _numeric(M, f, mech, rng):
    """Evaluate M and f at a random state, parameters and loads."""
    values = {}
    for s in list(mech.params) + list(mech.inputs):
        values[s] = rng.uniform(0.5, 2.0)
    for a, b, c in zip(mech.q, mech.qd, mech.qdd):
        values[c] = rng.uniform(-3, 3)
        values[b] = rng.uniform(-3, 3)
        values[a] = rng.uniform(-3, 3)
    M = np.array(me_subs(M, values), dtype=float)
    f = np.array(me_subs(f, values), dtype=float)
    return M, f


def me_subs(expr, values):
    import sympy.physics.mechanics as me

    return me.msubs(expr, values)


@pytest.mark.parametrize("other", ["gibbs", "kane", "lagrange"])
def test_methods_agree_symbolically(other):
    M, f = equations_of_motion(2, "partial")
    M2, f2 = {"gibbs": lambda: equations_of_motion(2, "gibbs"),
              "kane": lambda: kane_equations(2),
              "lagrange": lambda: lagrange_equations(2)}[other]()
    assert _is_zero(M - M2)
    assert _is_zero(f - f2)


@pytest.mark.parametrize("other", [lambda: equations_of_motion(2, "gibbs"), kane_equations, lagrange_equations])
def test_methods_agree_numerically(other, rng):
    mech = cart_chain(2)
    M, f = equations_of_motion(2)
    M2, f2 = other() if other.__name__ == "<lambda>" else other(2)
    for _ in range(5):
        seed = rng.integers(1 << 30)
        a, b = _numeric(M, f, mech, np.random.default_rng(seed))
        c, d = _numeric(M2, f2, mech, np.random.default_rng(seed))
        np.testing.assert_allclose(a, c, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(b, d, rtol=1e-12, atol=1e-12)


def test_dropping_linear_terms_of_gibbs_function_is_caught():
    # The classic mistake: S = 1/2 qdd^T M qdd only. The mass matrix is still
    # right (it is the Hessian of S), but the centripetal terms are lost, and
    # the cross-check against Kane's method must notice.
    M, f = kane_equations(2)
    Mw, fw = equations_of_motion(2, "gibbs", drop_linear_terms=True)
    assert _is_zero(M - Mw)
    assert not _is_zero(f - fw)
    # What is lost is exactly velocity-squared: it vanishes when the bars are at rest.
    mech = cart_chain(2)
    at_rest = {u: 0 for u in mech.qd}
    assert _is_zero((f - fw).subs(at_rest))


def test_mass_matrix_is_hessian_of_kinetic_energy():
    # Independent of every method: T = 1/2 qd^T M qd for a scleronomic system.
    mech = cart_chain(2)
    M, _ = equations_of_motion(2)
    T = mech.kinetic_energy()
    assert _is_zero(sm.hessian(T, mech.qd) - M)


def test_paper_textbook_entries():
    # Hand derivation for uniform rods (rod about its end: m l^2 / 3; joint B
    # carries bar 2's whole mass): the entries of M for the paper's system.
    mech = cart_chain(2)
    s = mech.symbols
    ma, (m1, m2), (l1, l2) = s["ma"], s["m"], s["l"]
    g1, g2 = mech.q[1], mech.q[2]
    expected = sm.Matrix([
        [ma + m1 + m2, (m1 / 2 + m2) * l1 * sm.cos(g1), m2 * l2 / 2 * sm.cos(g2)],
        [(m1 / 2 + m2) * l1 * sm.cos(g1), m1 * l1**2 / 3 + m2 * l1**2, m2 * l1 * l2 / 2 * sm.cos(g1 - g2)],
        [m2 * l2 / 2 * sm.cos(g2), m2 * l1 * l2 / 2 * sm.cos(g1 - g2), m2 * l2**2 / 3],
    ])
    M, _ = equations_of_motion(2)
    assert _is_zero(M - expected)


def test_equations_of_motion_rejects_bad_route_and_keeps_the_old_name():
    with pytest.raises(ValueError, match="route must be one of 'partial', 'gibbs', got 'newton'"):
        equations_of_motion(2, "newton")
    # notebook 02 passes "eq1", the first name of the partial-velocity route (paper eq. 1)
    assert equations_of_motion(2, "eq1") == equations_of_motion(2, "partial")
    with pytest.raises(ValueError, match="n \\(number of bars\\)"):
        cart_chain(0)
