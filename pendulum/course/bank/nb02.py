"""Exercises of notebook 02 (the Gibbs-Appell equations): registry entries and their solutions.

Each entry computes its expected value at check time from the package or an analytic
formula; ``solution=`` is the code a student would write in the notebook (the instructor
copy inserts it between the answer cell and the check). See ``pendulum/exercises.py``.
"""
import math
from functools import lru_cache

import numpy as np

from pendulum.course.bank._common import paper as _paper
from pendulum.course.exercises import exercise

# 02 -- Gibbs-Appell equations (paper: eqs. 1, 14-21)

_Y02 = (0.0, math.pi / 2, 0.0, 0.0, 0.0, 0.0)   # bar 1 horizontal, bar 2 hanging, at rest (exercise 02.2)


@exercise("02.1", "expression",
          hint="M_{gamma1 gamma2} sums m v^(gamma1) . v^(gamma2) + J w^(gamma1) . w^(gamma2) over the bodies; "
               "only one body moves with both gamma1dot (through B) and gamma2dot",
          mistakes=((lambda: _coupling_entry() * 2, "twice too large: CM2 is at l2/2 from B"),),
          explanation=("Only bar 2 moves with both gamma1 (through B) and gamma2; its angular "
                       "velocity has no gamma1 part, so the entry is m2 v_CM2^2 . v_CM2^3."),
          solution="""
# Only bar 2 moves with both speeds: m2 v_CM2^2 . v_CM2^3 (its w^2 . w^3 is zero), from Table 2.
v_02_1, w_02_1 = partial_velocities(mech)
answer_02_1 = paper.tidy(m2 * v_02_1[2][1].dot(v_02_1[2][2]))
""")
def _coupling_entry():
    """The entry M_{gamma1 gamma2} of the mass matrix, in the symbols m_2, l_1, l_2, gamma_1, gamma_2."""
    from pendulum.symbolic.gibbs_appell import equations_of_motion

    # Eq. (1)'s mass matrix; tests/course/test_exercises.py holds it against the hand form
    # m2 (l1 cos g1, l1 sin g1) . (l2/2 cos g2, l2/2 sin g2) = m2 l1 l2 cos(g1 - g2) / 2.
    M, _ = equations_of_motion(2)
    return M[1, 2]


def _bar_one_falling(params):
    # Bar 1 about A with bar 2's whole mass at B, pulled by both weights (the hand route).
    return -(params.m1 / 2 + params.m2) * params.g * params.l1 / ((params.m1 / 3 + params.m2) * params.l1 ** 2)


@exercise("02.2", "number", unit="rad/s^2", rtol=1e-6,
          hint="at gamma1 = pi/2, gamma2 = 0 some entries of M vanish (cos gamma1 = 0, cos(gamma1 - gamma2) = 0); "
               "at rest f is gravity alone. Read off which rows decouple and what they say about xddot and gamma2ddot",
          mistakes=((lambda: -1.5 * _paper().g / _paper().l1,
                     "that is bar 1 alone about its end: bar 2 hangs at B, adds its weight and must be accelerated too"),
                    (lambda: -_bar_one_falling(_paper()),
                     "the sign: bar 1 points along +x0 and falls clockwise, so gamma1 decreases"),
                    (lambda: -(_paper().m1 / 2 + _paper().m2) * _paper().g * _paper().l1
                     / ((_paper().m1 / 3 + _paper().m2) * _paper().l1 ** 2 + _paper().m2 * _paper().l2 ** 2 / 3),
                     "bar 2 does not turn at first (its row gives gamma2ddot = 0): its own rotary inertia does not count")),
          explanation=("At gamma1 = pi/2, gamma2 = 0 the entries M_{x gamma1} = (m1/2 + m2) l1 cos gamma1 and "
                       "M_{gamma1 gamma2} = m2 l1 l2 cos(gamma1 - gamma2) / 2 vanish, and at rest nothing pushes "
                       "along x or turns bar 2, so the x and gamma2 rows give xddot = gamma2ddot = 0: the cart "
                       "stays, bar 2 starts by translating. The gamma1 row is (m1 l1^2/3 + m2 l1^2) gamma1ddot = "
                       "-(m1/2 + m2) g l1: bar 1 falls like a rod with bar 2's mass at its tip, about -11.23 rad/s^2."),
          solution="""
# M and f above at the pose, at rest, no loads; solve M qdd = f.
at_02_2 = dict(zip(mech.params, pd.PAPER.as_tuple())) | {s: 0 for s in mech.inputs}
rest_02_2 = {u: 0 for u in mech.qd}
pose_02_2 = {x: 0, g1: sm.pi / 2, g2: 0}
qdd_02_2 = M.subs(pose_02_2).subs(at_02_2).LUsolve(f.subs(rest_02_2).subs(pose_02_2).subs(at_02_2))
answer_02_2 = float(qdd_02_2[1])
# Check by running: the package's accelerations at that state.
assert np.isclose(answer_02_2, pd.rhs(0.0, np.array([0.0, np.pi / 2, 0.0, 0.0, 0.0, 0.0]), pd.PAPER)[4])
""")
def _bar_one_released_horizontal():
    """gamma1ddot [rad/s^2] at the instant bar 1 is let go horizontal (gamma1 = pi/2), bar 2 hanging, at rest."""
    import pendulum as pd

    # The package's equations of motion; tests/course/test_exercises.py holds it against the hand value
    # -(m1/2 + m2) g l1 / ((m1/3 + m2) l1^2) and xddot = gamma2ddot = 0.
    return float(pd.rhs(0.0, np.array(_Y02), pd.PAPER)[4])



#: Exercises 02.3-02.4 compare after the arm's kinematic equations alpha' = omega_a, beta' = omega_b (an answer
#: built from ``G_bar.acc(N_arm)`` holds alpha'', beta'' ...), and accept the notebook's variable names.
_ARM_KINEMATICS = (("alpha", "omega_a"), ("beta", "omega_b"))
_ARM_ALIASES = (("m_bar", "m"), ("l_bar", "l"), ("g_arm", "g"), ("L_arm", "L"), ("J_arm", "J_r"), ("tau_arm", "tau"))


@lru_cache(maxsize=None)
def _rotary_arm(point_mass=False):
    """The rotary arm of exercises 02.3-02.4 as notebook 02 types it, formed by ``GibbsAppellMethod``
    (cached: it is the same mechanism at every check).

    ``point_mass=True`` gives the bar no inertia about its centre (a known slip). Returns ``(method,
    symbols)``, ``symbols`` the names the answers are written in.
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
    J = 0 if point_mass else m * l**2 / 12
    arm = me.RigidBody("arm", O, A, 0, (me.inertia(A, 0, 0, J_r), O))
    bar = me.RigidBody("bar", G, B, m, (me.inertia(B, J, J, 0), G))
    method = GibbsAppellMethod(N, [alpha, beta], [omega_a, omega_b], [alpha.diff() - omega_a, beta.diff() - omega_b],
                               bodies=[arm, bar], loads=[(G, -m * g * N.z), (A, tau * N.z)])
    method.form_equations()
    return method, {"m": m, "l": l, "L": L, "g": g, "beta": beta, "omega_a": omega_a}


def _arm_dS(method):
    """dS/d(omega_b'), the beta row of the hand work, from a formed method."""
    return method.generalized_inertia_forces()[1]


def _arm_f_beta(centrifugal_inertia):
    """(centrifugal_inertia) omega_a^2 sin(beta) cos(beta) - (m g l/2) sin(beta) in the arm's symbols."""
    import sympy as sm

    s = _rotary_arm()[1]
    m, l, g, beta, w = s["m"], s["l"], s["g"], s["beta"], s["omega_a"]
    return centrifugal_inertia(m, l) * w**2 * sm.sin(beta) * sm.cos(beta) - m * g * l / 2 * sm.sin(beta)


def _arm_dS_without_linear_part():
    # S taken as 1/2 u'^T M u': its derivative is the M row times u', the part linear in u' (b) lost.
    import sympy as sm

    method = _rotary_arm()[0]
    return (method.mass_matrix[1, :] * sm.Matrix(method.udot))[0]


_ANGULAR_ACCELERATION = ("the bar's angular acceleration B_bar.ang_acc_in(N_arm) (name it eps_B or w_dot_B: "
                         "alpha is already the arm's angle)")


@exercise("02.3", "expression", kinematics=_ARM_KINEMATICS, aliases=_ARM_ALIASES,
          hint=("by hand: a_G = G_bar.acc(N_arm) and " + _ANGULAR_ACCELERATION + ", w_B = B_bar.ang_vel_in(N_arm), "
                "I_G = bar.central_inertia; S_bar = 1/2 m a_G.a_G + 1/2 eps_B.I_G.eps_B + eps_B.(w_B x I_G.w_B), and "
                "the arm adds 1/2 J_r omega_a'^2. Differentiate by omega_b' (sm.diff(S, omega_b.diff())); "
                "alpha', alpha'' may stay as they are, the check reads them as omega_a, omega_a'"),
          mistakes=((_arm_dS_without_linear_part,
                     "that is the derivative of 1/2 u'^T M u' (the kinetic energy's second derivatives with "
                     "accelerations in place of speeds): it keeps M but loses the term of S linear in the "
                     "accelerations, here the centrifugal pull of the arm's turning, omega_a^2"),
                    (lambda: _arm_dS(_rotary_arm(point_mass=True)[0]),
                     "that treats the bar as a point mass at G: its own rotation adds 1/2 eps_B.I_G.eps_B + "
                     "eps_B.(w_B x I_G.w_B), with I = m l^2/12 across the bar")),
          explanation=("The tip P turns on a circle and the bar swings about the arm: a_G has the arm's "
                       "centripetal and tangential parts and the swing's; with the bar's rotational terms, "
                       "dS/d(omega_b') = (m l^2/3) omega_b' + (m L l/2) cos(beta) omega_a' - (m l^2/3) "
                       "omega_a^2 sin(beta) cos(beta). The last term, linear in the accelerations in S, is what "
                       "1/2 u'^T M u' would lose."),
          solution="""
# S of the bar (the arm, massless but for J_r, adds 1/2 J_r omega_a'^2, free of omega_b'), by its definition.
a_G_02_3 = G_bar.acc(N_arm)
w_B_02_3 = B_bar.ang_vel_in(N_arm)
eps_B_02_3 = B_bar.ang_acc_in(N_arm)
I_G_02_3 = bar.central_inertia
S_02_3 = (m_bar * a_G_02_3.dot(a_G_02_3) / 2 + eps_B_02_3.dot(I_G_02_3.dot(eps_B_02_3)) / 2
          + eps_B_02_3.dot(w_B_02_3.cross(I_G_02_3.dot(w_B_02_3))))
answer_02_3 = sm.expand(S_02_3.diff(beta.diff(me.dynamicsymbols._t, 2)))
""")
def _rotary_arm_dS():
    """dS/d(omega_b'), by hand from S = 1/2 m a_G.a_G + 1/2 eps.I.eps + eps.(w x I w), for notebook 02's rotary arm."""
    # GibbsAppellMethod's generalized inertia forces; tests/course/test_exercise_02_3.py holds it against the hand
    # result (m l^2/3) omega_b' + (m L l/2) cos(beta) omega_a' - (m l^2/3) omega_a^2 sin(beta) cos(beta).
    return _arm_dS(_rotary_arm()[0])


@exercise("02.4", "expression", kinematics=_ARM_KINEMATICS, aliases=_ARM_ALIASES,
          hint=("dS/d(omega_b') = Q_beta (answer 02.3 on the left; Q_beta = the weight -m g N_arm.z dotted with "
                "G's partial velocity in omega_b, the motor's torque does no work on beta). f_beta is what is left "
                "on the right when the terms with accelerations stay on the left; the method's forcing[1] "
                "checks it"),
          mistakes=((lambda: _arm_f_beta(lambda m, l: 0),
                     "that is S taken as 1/2 u'^T M u' (the kinetic energy's second derivatives with accelerations "
                     "in place of speeds): it keeps M but loses the terms of S linear in the accelerations, here the "
                     "centrifugal pull of the arm's turning, omega_a^2"),
                    (lambda: _arm_f_beta(lambda m, l: m * l**2 / 4),
                     "that treats the bar as a point mass at G: its own rotation adds 1/2 eps_B.I_G.eps_B + "
                     "eps_B.(w_B x I_G.w_B), with I = m l^2/12 across the bar"),
                    (lambda: -_rotary_arm()[0].forcing[1],
                     "the sign is flipped: f is on the right of M u' = f, with Q_beta and minus the "
                     "acceleration-free part of dS/d(omega_b')")),
          explanation=("Q_beta = -(m g l/2) sin(beta), and the acceleration-free part of dS/d(omega_b') is "
                       "-(m l^2/3) omega_a^2 sin(beta) cos(beta), so f_beta = (m l^2/3) omega_a^2 sin(beta) "
                       "cos(beta) - (m g l/2) sin(beta): the arm's turning flings the bar out. GibbsAppellMethod's "
                       "forcing[1] is the same."),
          solution="""
# From 02.3: f_beta = Q_beta - (dS/d omega_b' at zero accelerations); Q_beta from G's partial velocity in omega_b.
t_02_4 = me.dynamicsymbols._t
rates_02_4 = {alpha.diff(t_02_4, 2): 0, beta.diff(t_02_4, 2): 0, alpha.diff(t_02_4): omega_a, beta.diff(t_02_4): omega_b}
v_G_02_4 = G_bar.vel(N_arm).subs({alpha.diff(t_02_4): omega_a, beta.diff(t_02_4): omega_b})
Q_beta_02_4 = v_G_02_4.diff(omega_b, N_arm).dot(-m_bar * g_arm * N_arm.z)
answer_02_4 = sm.simplify(Q_beta_02_4 - answer_02_3.subs(rates_02_4))
# The method is the check: GibbsAppellMethod's beta row of the forcing is the same expression.
ga_02_4 = GibbsAppellMethod(N_arm, [alpha, beta], [omega_a, omega_b], kd_arm, bodies=[arm, bar], loads=loads_arm)
residual_02_4 = ga_02_4.form_equations()
assert sm.simplify(ga_02_4.forcing[1] - answer_02_4) == 0
""")
def _rotary_arm_f_beta():
    """The beta row f_beta of M u' = f for notebook 02's rotary arm (speeds omega_a, omega_b), in omega_a, beta, m, l, g."""
    # GibbsAppellMethod on the arm as notebook 02 types it; tests/course/test_exercise_02_3.py holds it against
    # the hand result (m l^2/3) omega_a^2 sin(beta) cos(beta) - (m g l/2) sin(beta) and KanesMethod.
    return _rotary_arm()[0].forcing[1]
