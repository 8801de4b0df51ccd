"""Exercise 02.3 (notebook 02, the rotary arm by hand and by GibbsAppellMethod): the registered expected
expression against the hand derivation and KanesMethod, and the typical slips recognised."""
import sympy as sm
import sympy.physics.mechanics as me

from pendulum.course import exercises as ex


def _names():
    alpha, beta = me.dynamicsymbols("alpha beta")
    omega_a, omega_b = me.dynamicsymbols("omega_a omega_b")
    m, l, L, J_r, g, tau = sm.symbols("m l L J_r g tau", positive=True)
    return alpha, beta, omega_a, omega_b, m, l, L, J_r, g, tau


def test_02_3_expected_equals_the_hand_derivation():
    # By hand: the bar about its pivot P has inertia m l^2/3 across it and ~0 along it; the arm's turning
    # omega_a about the vertical flings it out with (m l^2/3) omega_a^2 sin(beta) cos(beta); gravity's
    # moment about P is -(m g l/2) sin(beta) (beta = 0 hanging).
    _, beta, omega_a, _, m, l, _, _, g, _ = _names()
    hand = m * l**2 / 3 * omega_a**2 * sm.sin(beta) * sm.cos(beta) - m * g * l / 2 * sm.sin(beta)
    assert sm.simplify(ex.expected("02.3") - hand) == 0
    assert ex.verdict("02.3", hand).correct


def test_02_3_expected_equals_kanes_method():
    alpha, beta, omega_a, omega_b, m, l, L, J_r, g, tau = _names()
    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (alpha, N.z))
    B = A.orientnew("B", "Axis", (beta, A.x))
    O = me.Point("O")
    O.set_vel(N, 0)
    P = O.locatenew("P", L * A.x)
    P.v2pt_theory(O, N, A)
    G = P.locatenew("G", -l / 2 * B.z)
    G.v2pt_theory(P, N, B)
    bodies = [me.RigidBody("arm", O, A, 0, (me.inertia(A, 0, 0, J_r), O)),
              me.RigidBody("bar", G, B, m, (me.inertia(B, m * l**2 / 12, m * l**2 / 12, 0), G))]
    kane = me.KanesMethod(N, [alpha, beta], [omega_a, omega_b], [alpha.diff() - omega_a, beta.diff() - omega_b])
    kane.kanes_equations(bodies, [(G, -m * g * N.z), (A, tau * N.z)])
    assert sm.simplify(ex.expected("02.3") - kane.forcing[1]) == 0


def test_02_3_typical_slips_get_their_hints():
    _, beta, omega_a, _, m, l, _, _, g, _ = _names()
    gravity = -m * g * l / 2 * sm.sin(beta)
    lost = ex.verdict("02.3", gravity)            # S from T's second derivatives: the omega_a^2 term lost
    assert not lost.correct and "second derivatives" in lost.text
    point = ex.verdict("02.3", m * l**2 / 4 * omega_a**2 * sm.sin(beta) * sm.cos(beta) + gravity)
    assert not point.correct and "point mass" in point.text
    flipped = ex.verdict("02.3", -(m * l**2 / 3 * omega_a**2 * sm.sin(beta) * sm.cos(beta) + gravity))
    assert not flipped.correct and "sign" in flipped.text
