"""Exercises of notebook 02 (the Gibbs-Appell equations): registry entries and their solutions.

Each entry computes its expected value at check time from the package or an analytic
formula; ``solution=`` is the code a student would write in the notebook (the instructor
copy inserts it between the answer cell and the check). See ``pendulum/exercises.py``.
"""
import math

import numpy as np

from pendulum.course.bank._common import paper as _paper
from pendulum.course.exercises import exercise

# 02 -- Gibbs-Appell equations (paper: eqs. 1, 14-21)

@exercise("02.1", "array", shape=(3, 3), rtol=1e-6, atol=1e-9,
          hint="M_kj = sum over bodies of m v^k . v^j + J w^k . w^j with the partial velocities of Table 2.",
          explanation=("Hanging, every partial velocity is horizontal; M_kj sums m v^k . v^j + J w^k "
                       ". w^j over the bodies (Table 2)."),
          solution="""
# Eq. (1)'s mass matrix with Table 1's values, hanging.
table1 = dict(zip(mech.params, pd.PAPER.as_tuple()))
answer_02_1 = np.array(M_eq1.subs(table1).subs({x: 0, g1: 0, g2: 0}), dtype=float)
""")
def _mass_matrix_hanging():
    """The mass matrix M(q) of the paper's system hanging at rest (x = gamma1 = gamma2 = 0), entries in kg, kg m, kg m^2."""
    import pendulum as pd

    # The generated model; tests/course/test_exercises.py holds it against M by hand from Table 2's
    # partial velocities (rods about their ends, bar 2's mass at B).
    return np.asarray(pd.mass_matrix(np.zeros(3), pd.PAPER), dtype=float)


@exercise("02.2", "expression",
          hint="only bar 2 moves with both gamma1dot (through B) and gamma2dot: m2 v_CM2^2 . v_CM2^3.",
          mistakes=((lambda: _coupling_entry() * 2, "twice too large: CM2 is at l2/2 from B"),),
          explanation=("Only bar 2 moves with both gamma1 (through B) and gamma2; its angular "
                       "velocity has no gamma1 part, so the entry is m2 v_CM2^2 . v_CM2^3."),
          solution="""
# Only bar 2 moves with both speeds: m2 v_CM2^2 . v_CM2^3 (its w^2 . w^3 is zero), from Table 2.
v_02_2, w_02_2 = partial_velocities(mech)
answer_02_2 = paper.tidy(m2 * v_02_2[2][1].dot(v_02_2[2][2]))
""")
def _coupling_entry():
    """The entry M[1, 2] of the mass matrix (coupling gamma1 and gamma2), in the symbols m_2, l_1, l_2, gamma_1, gamma_2."""
    from pendulum.symbolic.gibbs_appell import equations_of_motion

    # Eq. (1)'s mass matrix; tests/course/test_exercises.py holds it against the hand form
    # m2 (l1 cos g1, l1 sin g1) . (l2/2 cos g2, l2/2 sin g2) = m2 l1 l2 cos(g1 - g2) / 2.
    M, _ = equations_of_motion(2)
    return M[1, 2]



def _rotary_arm():
    """The rotary arm of exercise 02.3 as notebook 02 types it, formed by ``GibbsAppellMethod``.

    Returns ``(method, symbols)``, ``symbols`` the names the answer is written in.
    """
    import sympy as sm
    import sympy.physics.mechanics as me

    from pendulum.symbolic import GibbsAppellMethod

    alpha, beta = me.dynamicsymbols("alpha beta")
    omega_a, omega_b = me.dynamicsymbols("omega_a omega_b")
    m, l, L, J_r, g, tau = sm.symbols("m l L J_r g tau", positive=True)
    N = me.ReferenceFrame("N_arm")
    A = N.orientnew("A_arm", "Axis", (alpha, N.z))
    B = A.orientnew("B_bar", "Axis", (beta, A.x))
    O = me.Point("O_arm")
    O.set_vel(N, 0)
    P = O.locatenew("P_tip", L * A.x)
    P.v2pt_theory(O, N, A)
    G = P.locatenew("G_bar", -l / 2 * B.z)
    G.v2pt_theory(P, N, B)
    arm = me.RigidBody("arm", O, A, 0, (me.inertia(A, 0, 0, J_r), O))
    bar = me.RigidBody("bar", G, B, m, (me.inertia(B, m * l**2 / 12, m * l**2 / 12, 0), G))
    method = GibbsAppellMethod(N, [alpha, beta], [omega_a, omega_b], [alpha.diff() - omega_a, beta.diff() - omega_b],
                               bodies=[arm, bar], loads=[(G, -m * g * N.z), (A, tau * N.z)])
    method.form_equations()
    return method, {"m": m, "l": l, "g": g, "beta": beta, "omega_a": omega_a}


def _arm_f_beta(centrifugal_inertia):
    """(centrifugal_inertia) omega_a^2 sin(beta) cos(beta) - (m g l/2) sin(beta) in the arm's symbols."""
    import sympy as sm

    s = _rotary_arm()[1]
    m, l, g, beta, w = s["m"], s["l"], s["g"], s["beta"], s["omega_a"]
    return centrifugal_inertia(m, l) * w**2 * sm.sin(beta) * sm.cos(beta) - m * g * l / 2 * sm.sin(beta)


@exercise("02.3", "expression",
          hint=("S needs the accelerations themselves, a_G = G_bar.acc(N_arm) and alpha_B = B_bar.ang_acc_in(N_arm), "
                "with the rotational term 1/2 alpha.I.alpha + alpha.(omega x I.omega); dS/d(omega_b') = Q_beta, and "
                "f_beta is what is left on the right when the terms with accelerations stay on the left"),
          mistakes=((lambda: _arm_f_beta(lambda m, l: 0),
                     "that is S taken as 1/2 u'^T M u' (the kinetic energy's second derivatives with accelerations "
                     "in place of speeds): it keeps M but loses the terms of S linear in the accelerations, here the "
                     "centrifugal pull of the arm's turning, omega_a^2"),
                    (lambda: _arm_f_beta(lambda m, l: m * l**2 / 4),
                     "that treats the bar as a point mass at G: its own rotation adds 1/2 alpha.I.alpha + "
                     "alpha.(omega x I.omega), with I = m l^2/12 across the bar"),
                    (lambda: -_rotary_arm()[0].forcing[1],
                     "the sign is flipped: f is on the right of M u' = f, with Q_beta and minus the "
                     "acceleration-free part of dS/d(omega_b')")),
          explanation=("The tip P turns on a circle and the bar swings about the arm: with the bar's rotational "
                       "terms, dS/d(omega_b') = (m l^2/3) omega_b' + (m L l/2) cos(beta) omega_a' - (m l^2/3) "
                       "omega_a^2 sin(beta) cos(beta), and Q_beta = -(m g l/2) sin(beta), so f_beta = (m l^2/3) "
                       "omega_a^2 sin(beta) cos(beta) - (m g l/2) sin(beta): the arm's turning flings the bar out."),
          solution="""
# The rotary arm typed above, by GibbsAppellMethod: f_beta is the second row of its forcing.
ga_02_3 = GibbsAppellMethod(N_arm, [alpha, beta], [omega_a, omega_b], kd_arm, bodies=[arm, bar], loads=loads_arm)
residual_02_3 = ga_02_3.form_equations()
answer_02_3 = ga_02_3.forcing[1]
""")
def _rotary_arm_f_beta():
    """The beta row f_beta of M u' = f for notebook 02's rotary arm (speeds omega_a, omega_b), in omega_a, beta, m, l, g."""
    # GibbsAppellMethod on the arm as notebook 02 types it; tests/course/test_exercise_02_3.py holds it against
    # the hand result (m l^2/3) omega_a^2 sin(beta) cos(beta) - (m g l/2) sin(beta) and KanesMethod.
    return _rotary_arm()[0].forcing[1]
