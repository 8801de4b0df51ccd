"""The two-wheeled robot (pendulum.symbolic.robot): its equations by GibbsAppellMethod against
KanesMethod and LagrangesMethod on the same bodies, hand formulas, and the rolling constraints
along a simulated drive."""
import numpy as np
import pytest
import sympy as sm
import sympy.physics.mechanics as me

from functools import lru_cache

from pendulum.multibody import MultibodyModel
from pendulum.symbolic.robot import ROBOT_VALUES, equations, equations_of_motion, two_wheeled_robot

RB = two_wheeled_robot()


@lru_cache(maxsize=None)
def robot_model(**changes):
    return MultibodyModel.of(RB, **changes)   # the description's method, values, inputs and energy


def _zero(matrix):
    return matrix.applyfunc(lambda e: sm.trigsimp(sm.expand(e))).is_zero_matrix


def test_equations_equal_kanes_method_on_the_same_bodies():
    kane = me.KanesMethod(RB.N, RB.q, RB.u, RB.kd_eqs)
    kane.kanes_equations(RB.bodies, RB.loads)
    ga = RB.method
    assert _zero(ga.mass_matrix - kane.mass_matrix)
    assert _zero(ga.forcing - kane.forcing)
    assert _zero(ga.mass_matrix_full - kane.mass_matrix_full)
    assert _zero(ga.forcing_full - kane.forcing_full)


def test_the_two_routes_agree():
    gibbs = equations_of_motion("gibbs")
    partial = equations_of_motion("partial")
    assert _zero(gibbs[0] - partial[0]) and _zero(gibbs[1] - partial[1])


def test_the_old_name_still_gives_the_method_with_a_warning():
    with pytest.warns(DeprecationWarning, match="two_wheeled_robot"):
        assert equations() is RB.method


def test_hand_formulas_upright():
    # By hand for the upright robot: forward mass m_b + 2 m_w + 2 J_a / r^2, pitch inertia about the
    # axle I_y + m_b l^2, their coupling m_b l; yaw I_z + 2 J_d + 2 d^2 (m_w + J_a / r^2); gravity's pitch
    # moment m_b g l sin(theta); the torque sum drives forward and pitch, the difference yaw.
    g, m_b, l, I_x, I_y, I_z, m_w, r, J_a, J_d, d = RB.params
    tau_L, tau_R = RB.inputs
    ga = RB.method
    upright_rest = {RB.q[3]: 0} | {u: 0 for u in RB.u}
    M0 = ga.mass_matrix.xreplace(upright_rest)
    hand = sm.Matrix([[m_b + 2 * m_w + 2 * J_a / r**2, 0, m_b * l],
                      [0, I_z + 2 * J_d + 2 * d**2 * (m_w + J_a / r**2), 0],
                      [m_b * l, 0, I_y + m_b * l**2]])
    assert _zero(M0 - hand)
    f = ga.forcing.xreplace({u: 0 for u in RB.u})
    assert _zero(f - sm.Matrix([(tau_L + tau_R) / r, d * (tau_R - tau_L) / r,
                                m_b * g * l * sm.sin(RB.q[3]) - tau_L - tau_R]))


def test_rolling_constraints_hold_by_the_kinematic_equations():
    assert [sm.trigsimp(sm.expand(c.xreplace(RB.qd_map))) for c in RB.rolling] == [0, 0, 0]
    # The wheels' contact points, from the points' own kinematics (the speeds), are at rest.
    for name in ("CL", "CR"):
        vel = me.msubs(RB.points[name].vel(RB.N), RB.qd_map)
        assert all(sm.simplify(vel.dot(e)) == 0 for e in (RB.N.x, RB.N.y, RB.N.z))


@pytest.mark.slow
def test_lagranges_method_with_multipliers_gives_the_same_accelerations():
    # A fresh copy of the robot whose velocities are written in the coordinates' rates, as Lagrange
    # needs, with the three rolling constraints and their multipliers.
    rb = two_wheeled_robot.__wrapped__()
    O, N = rb.points["O"], rb.N
    O.set_vel(N, rb.qd[0] * N.x + rb.qd[1] * N.y)
    rb.points["G"].v2pt_theory(O, N, rb.frames["B"])
    for name in ("L", "R"):
        rb.points[name].v2pt_theory(O, N, rb.frames["Y"])
    body = rb.bodies[0]
    V = body.mass * rb.params[0] * rb.points["G"].pos_from(O).dot(N.z)
    torques = [load for load in rb.loads if isinstance(load[0], me.ReferenceFrame)]
    lm = me.LagrangesMethod(me.Lagrangian(N, *rb.bodies) - V, rb.q, forcelist=torques,
                            nonhol_coneqs=rb.rolling, frame=N)
    lm.form_lagranges_equations()
    assert lm.lam_vec.shape == (3, 1) and lm.mass_matrix_full.shape == (15, 15)   # 6 + 6 + 3 unknowns

    values = rb.values()
    ga = RB.method
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = rng.uniform(-1, 1, 6)
        u = rng.uniform(-1, 1, 3)
        tau = rng.uniform(-1, 1, 2)
        at = dict(zip(RB.q, q)) | dict(zip(RB.u, u)) | dict(zip(RB.inputs, tau)) | values
        qd = [float(RB.qd_map[qdi].xreplace(at)) for qdi in RB.qd]
        at_lagrange = at | dict(zip(rb.qd, qd))
        Mf = np.array(me.msubs(lm.mass_matrix_full, at_lagrange), dtype=float)
        Ff = np.array(me.msubs(lm.forcing_full, at_lagrange), dtype=float).ravel()
        solved = np.linalg.solve(Mf, Ff)             # q', q'', lambda
        qdd = solved[6:12]
        psi = q[2]
        from_lagrange = [qdd[0] * np.cos(psi) + qdd[1] * np.sin(psi), qdd[2], qdd[3]]   # v' (no sideways speed)
        M = np.array(ga.mass_matrix.xreplace(at), dtype=float)
        f = np.array(ga.forcing.xreplace(at), dtype=float).ravel()
        assert np.allclose(np.linalg.solve(M, f), from_lagrange, rtol=1e-9, atol=1e-9)


def test_linearization_is_exact():
    robot = robot_model()
    y = np.array([0.3, -0.2, 0.7, 0.2, 1.0, -2.0, 0.4, 0.6, -0.3])
    tau = np.array([0.1, -0.2])
    A, B = robot.linearize(y, tau, equilibrium="ignore")  # a moving state: the Jacobian itself
    # (the package's multibody tests check linearize in general; here the robot's own numbers)
    eps = 1e-6
    A_fd = np.array([(robot.rhs(0, y + eps * e, tau) - robot.rhs(0, y - eps * e, tau)) / (2 * eps)
                     for e in np.eye(9)]).T
    B_fd = np.array([(robot.rhs(0, y, tau + eps * e) - robot.rhs(0, y, tau - eps * e)) / (2 * eps)
                     for e in np.eye(2)]).T
    # central differences: error of order eps^2 times the third derivatives, far below 1e-6
    assert np.allclose(A, A_fd, atol=1e-6) and np.allclose(B, B_fd, atol=1e-6)


def _pitch_growth_rate_by_hand(p):
    # The wheel row and the pitch row of the planar balance problem, eliminated by hand.
    a = p["m_b"] + 2 * p["m_w"] + 2 * p["J_a"] / p["r"] ** 2
    b, c = p["I_y"] + p["m_b"] * p["l"] ** 2, p["m_b"] * p["l"]
    return np.sqrt(p["m_b"] * p["g"] * p["l"] / (b - c**2 / a))


@pytest.mark.parametrize("changes", [{}, {"m_b": 8.0}])
def test_upright_pitch_growth_rate_by_hand(changes):
    # The second case: the values reach the model (a heavier body, checked against the same hand formula).
    A, _ = robot_model(**changes).linearize(np.zeros(9))
    assert np.linalg.eigvals(A).real.max() == pytest.approx(_pitch_growth_rate_by_hand(ROBOT_VALUES | changes),
                                                            rel=1e-12)


def test_energy_is_conserved_without_torques():
    robot = robot_model()
    y0 = np.array([0.0, 0.0, 0.3, 0.4, 0.0, 0.0, 0.5, 1.0, -0.5])
    sol = robot.simulate(y0, (0.0, 3.0))
    E = robot.output("energy", sol.y)
    assert np.ptp(E) < 1e-8 * np.abs(E).max()
    assert np.ptp(sol.y[3]) > 0.5                       # while the body does swing through a large angle


def test_rolling_constraints_held_along_a_simulated_drive():
    # A drive under LQR (pitch, speed, yaw) forward and through a turn, then the rolling read off the
    # positions alone: each wheel centre moves along the heading, and the length of its path is r times
    # the turn of its wheel.
    import control

    robot = robot_model()
    p = ROBOT_VALUES
    z = [2, 3, 6, 7, 8]
    A, B = robot.linearize(np.zeros(9))
    K, _, _ = control.lqr(A[np.ix_(z, z)], B[z], np.diag([100.0, 400.0, 100.0, 1.0, 1.0]), np.eye(2))

    def torques(t, y):
        return -K @ (y[z] - np.array([0.8 * min(t, 1.0), 0.0, 0.4, 0.8 * (t < 1.0), 0.0]))

    t = np.linspace(0.0, 3.0, 6001)
    Y = robot.simulate(np.zeros(9), (0.0, 3.0), r=torques, t_eval=t).y
    heading = np.array([np.cos(Y[2]), np.sin(Y[2])])
    side = p["d"] * np.array([-np.sin(Y[2]), np.cos(Y[2])])
    mid = (heading[:, 1:] + heading[:, :-1]) / 2
    for sign, phi in ((1, Y[4]), (-1, Y[5])):
        step = np.diff(Y[:2] + sign * side, axis=1)
        along = (mid * step).sum(axis=0)
        sideways = mid[0] * step[1] - mid[1] * step[0]
        rolled = p["r"] * np.diff(phi)
        assert np.abs(sideways).sum() < 1e-6 * np.abs(along).sum()
        assert np.allclose(np.cumsum(along), np.cumsum(rolled), atol=1e-6 * np.abs(rolled).sum())
    assert np.ptp(Y[2]) > 0.01 and np.abs(Y[6]).max() > 0.01   # it did turn and drive


def test_bad_input_is_named():
    with pytest.raises(ValueError, match="unknown robot parameter"):
        RB.values(mass=3.0)
    with pytest.raises(ValueError, match="y0"):
        robot_model().simulate(np.zeros(8), (0.0, 1.0))

