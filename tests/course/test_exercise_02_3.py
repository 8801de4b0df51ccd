"""Exercises 02.3-02.4 (notebook 02, the rotary arm by hand, then by GibbsAppellMethod): the registered expected
expressions against the hand derivation and KanesMethod; every correct form accepted (alpha' as a Derivative,
plain symbols, expanded, the notebook's variable names), a sign error in any term refused; the slips named."""
import pytest
import sympy as sm
import sympy.physics.mechanics as me

from pendulum.course import exercises as ex

T = me.dynamicsymbols._t


def _names():
    alpha, beta = me.dynamicsymbols("alpha beta")
    omega_a, omega_b = me.dynamicsymbols("omega_a omega_b")
    m, l, L, J_r, g, tau = sm.symbols("m l L J_r g tau", positive=True)
    return alpha, beta, omega_a, omega_b, m, l, L, J_r, g, tau


def _arm():
    """The arm as notebook 02 types it (cell "the rotary arm"), with the hand's route to S."""
    alpha, beta, omega_a, omega_b, m, l, L, J_r, g, tau = _names()
    N = me.ReferenceFrame("E")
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
    return N, A, B, G, bodies


def _hand_dS():
    # By hand, in the arm's frame: G = (L, -l/2 sin b, -l/2 cos b) turning at omega_a about z; with the bar's
    # inertia m l^2/12 across it, dS/d(omega_b') = (m l^2/3) omega_b' + (m L l/2) cos(b) omega_a'
    # - (m l^2/3) omega_a^2 sin(b) cos(b) (the centrifugal term is the part of S linear in the accelerations).
    _, beta, omega_a, omega_b, m, l, L, _, _, _ = _names()
    return (m * l**2 / 3 * omega_b.diff() + m * L * l / 2 * sm.cos(beta) * omega_a.diff()
            - m * l**2 / 3 * omega_a**2 * sm.sin(beta) * sm.cos(beta))


def _hand_f_beta():
    # By hand: Q_beta = -(m g l/2) sin(beta) (gravity's moment about P, beta = 0 hanging), minus the
    # acceleration-free part of dS/d(omega_b').
    _, beta, omega_a, _, m, l, _, _, g, _ = _names()
    return m * l**2 / 3 * omega_a**2 * sm.sin(beta) * sm.cos(beta) - m * g * l / 2 * sm.sin(beta)


def _as_derivatives(expr):
    """``expr`` written in alpha', beta', alpha'', beta'' (Derivative objects), as the hint's route gives it."""
    alpha, beta, omega_a, omega_b = _names()[:4]
    return expr.subs({omega_a.diff(): alpha.diff(T, 2), omega_b.diff(): beta.diff(T, 2)}).subs(
        {omega_a: alpha.diff(T), omega_b: beta.diff(T)})


def _plain_symbols(expr):
    """``expr`` in plain symbols typed by a student: sm.symbols('omega_a omega_a_dot beta m_bar l_bar g_arm ...')."""
    alpha, beta, omega_a, omega_b, m, l, L, J_r, g, tau = _names()
    s = sm.symbols("omega_a omega_b omega_a_dot omega_b_dot beta m_bar l_bar L_arm g_arm")
    return expr.subs({omega_a.diff(): s[2], omega_b.diff(): s[3]}).subs(
        {omega_a: s[0], omega_b: s[1], beta: s[4], m: s[5], l: s[6], L: s[7], g: s[8]})


def test_02_3_expected_equals_the_hand_derivation():
    assert sm.simplify(ex.expected("02.3") - _hand_dS()) == 0


def test_02_3_the_hints_route_is_accepted():
    # The solution's route: S from its definition with G's acceleration as SymPy gives it (alpha'', beta'',
    # alpha', beta' as Derivative objects), differentiated by beta''.
    N, A, B, G, (arm, bar) = _arm()
    beta = _names()[1]
    a, w, eps, I = G.acc(N), B.ang_vel_in(N), B.ang_acc_in(N), bar.central_inertia
    m = _names()[4]
    S = m * a.dot(a) / 2 + eps.dot(I.dot(eps)) / 2 + eps.dot(w.cross(I.dot(w)))
    answer = sm.expand(S.diff(beta.diff(T, 2)))
    assert answer.has(sm.Derivative) and not answer.has(_names()[2])   # written in alpha', no omega_a at all
    v = ex.verdict("02.3", answer)
    assert v.correct, v.text


def test_02_4_expected_equals_the_hand_derivation_and_kanes_method():
    assert sm.simplify(ex.expected("02.4") - _hand_f_beta()) == 0
    alpha, beta, omega_a, omega_b, m, l, L, J_r, g, tau = _names()
    N, A, B, G, bodies = _arm()
    kane = me.KanesMethod(N, [alpha, beta], [omega_a, omega_b], [alpha.diff() - omega_a, beta.diff() - omega_b])
    kane.kanes_equations(bodies, [(G, -m * g * N.z), (A, tau * N.z)])
    assert sm.simplify(ex.expected("02.4") - kane.forcing[1]) == 0


@pytest.mark.parametrize("id_, hand", [("02.3", _hand_dS), ("02.4", _hand_f_beta)])
@pytest.mark.parametrize("form", ["as is", "derivatives", "plain symbols", "expanded", "double angle",
                                  "derivatives, plain"])
def test_every_correct_form_is_accepted(id_, hand, form):
    expr = hand()
    expr = {"as is": lambda e: e, "derivatives": _as_derivatives, "plain symbols": _plain_symbols,
            "expanded": sm.expand,
            "double angle": lambda e: sm.expand(e).subs(sm.sin(_names()[1]) * sm.cos(_names()[1]), sm.sin(2 * _names()[1]) / 2),
            "derivatives, plain": lambda e: sm.sympify(str(_as_derivatives(e)).replace("(t)", "").replace(
                "Derivative(alpha, (t, 2))", "alpha_ddot").replace("Derivative(beta, (t, 2))", "beta_ddot").replace(
                "Derivative(alpha, t)", "alpha_dot").replace("Derivative(beta, t)", "beta_dot"),
                locals={n: sm.Symbol(n) for n in ("beta", "alpha_dot", "alpha_ddot", "beta_ddot", "beta_dot", "L")})}[form](expr)
    v = ex.verdict(id_, expr)
    assert v.correct, (form, expr, v.text)


@pytest.mark.parametrize("id_, hand", [("02.3", _hand_dS), ("02.4", _hand_f_beta)])
def test_a_sign_error_in_any_term_is_refused(id_, hand):
    terms = sm.Add.make_args(sm.expand(hand()))
    assert len(terms) >= 2
    for k, term in enumerate(terms):
        for form in (lambda e: e, _as_derivatives):
            wrong = form(sm.Add(*terms) - 2 * term)
            v = ex.verdict(id_, wrong)
            assert not v.correct, (term, wrong)
            # a named slip or the term whose sign is wrong
            assert "sign" in v.text or "point mass" in v.text or "1/2 u'^T M u'" in v.text, v.text


def test_02_4_typical_slips_get_their_hints():
    _, beta, omega_a, _, m, l, _, _, g, _ = _names()
    gravity = -m * g * l / 2 * sm.sin(beta)
    lost = ex.verdict("02.4", gravity)            # S from T's second derivatives: the omega_a^2 term lost
    assert not lost.correct and "second derivatives" in lost.text
    point = ex.verdict("02.4", m * l**2 / 4 * omega_a**2 * sm.sin(beta) * sm.cos(beta) + gravity)
    assert not point.correct and "point mass" in point.text
    flipped = ex.verdict("02.4", -(m * l**2 / 3 * omega_a**2 * sm.sin(beta) * sm.cos(beta) + gravity))
    assert not flipped.correct and "sign" in flipped.text


def test_02_3_typical_slips_get_their_hints():
    _, beta, omega_a, omega_b, m, l, L, _, _, _ = _names()
    lost = ex.verdict("02.3", _hand_dS() + m * l**2 / 3 * omega_a**2 * sm.sin(beta) * sm.cos(beta))
    assert not lost.correct and "1/2 u'^T M u'" in lost.text
    # the bar as a point mass at G: (m l^2/4) in place of m l^2/3 in both terms with l^2
    point = (m * l**2 / 4 * omega_b.diff() + m * L * l / 2 * sm.cos(beta) * omega_a.diff()
             - m * l**2 / 4 * omega_a**2 * sm.sin(beta) * sm.cos(beta))
    v = ex.verdict("02.3", point)
    assert not v.correct and "point mass" in v.text


def test_the_hints_do_not_call_the_angular_acceleration_alpha():
    # alpha is the arm's angle in this exercise
    for id_ in ("02.3", "02.4"):
        text = ex.hint(id_)
        assert "alpha_B" not in text and "alpha." not in text and ".alpha" not in text, text
