"""The Furuta pendulum (pendulum.symbolic.furuta), built by CONTRIBUTING's *New mechanism* recipe: its
equations against KanesMethod's on the same bodies, the upright growth rate against a formula derived by
hand below, energy conservation, and LQR balance through the shared design in a simulation."""
import numpy as np
import pytest
import sympy as sm

from pendulum.multibody import MultibodyModel
from pendulum.symbolic.furuta import CONSTANTS, equations_of_motion, furuta_pendulum

#: A small lab rig's size (of the order of a Quanser QUBE-Servo 2: a 9.5 g-class arm, a 13 cm pendulum);
#: any positive values would do, the checks below hold for all.
RIG = {"m_r": 0.095, "L_r": 0.085, "m_p": 0.024, "L_p": 0.129, "g": 9.81}


def _zero(matrix):
    return matrix.applyfunc(lambda e: sm.trigsimp(sm.expand(e))).is_zero_matrix


@pytest.fixture(scope="module")
def model():
    return MultibodyModel.of(furuta_pendulum(), **RIG)


def test_equations_equal_kanes_method_and_the_gibbs_function_route():
    M, F = equations_of_motion()
    for route in ("kane", "gibbs"):
        M_other, F_other = equations_of_motion(route)
        assert _zero(M - M_other) and _zero(F - F_other), route


def upright_growth_rate(m_r, L_r, m_p, L_p, g):
    """By hand (Lagrange, linearized at alpha = 0, theta' = alpha' = 0, no damping or torque).

    The pendulum's centre is at ``L_r A.x + l P.z`` with ``l = L_p / 2``; its speed squared is
    ``(L_r^2 + l^2 sin^2 alpha) theta'^2 - 2 L_r l cos alpha theta' alpha' + l^2 alpha'^2``, its spin
    ``alpha' A.x + theta' N.z`` with ``m_p L_p^2 / 12`` about the rod's cross axes; the arm turns about
    its end (``m_r L_r^2 / 3``). At ``alpha = 0`` the mass matrix is
    ``[[m_r L_r^2 / 3 + m_p L_r^2, -m_p L_r l], [-m_p L_r l, m_p l^2 + m_p L_p^2 / 12 = m_p L_p^2 / 3]]``
    and ``V = m_p g l cos alpha`` gives the stiffness ``-m_p g l`` on ``alpha`` alone. So
    ``det(M lambda^2 - diag(0, m_p g l)) = 0``: ``lambda^2 = M11 m_p g l / det M`` (besides ``lambda = 0``).
    """
    l = L_p / 2
    M11, M12, M22 = m_r * L_r**2 / 3 + m_p * L_r**2, -m_p * L_r * l, m_p * L_p**2 / 3
    return np.sqrt(M11 * m_p * g * l / (M11 * M22 - M12**2))


@pytest.mark.parametrize("values", [RIG, {"m_r": 1.3, "L_r": 0.4, "m_p": 0.7, "L_p": 0.9, "g": 3.7}])
def test_upright_growth_rate_is_the_hand_formula(values):
    A, B = MultibodyModel.of(furuta_pendulum(), **values).linearize(np.zeros(4))
    eig = np.linalg.eigvals(A)
    assert np.isclose(eig.real.max(), upright_growth_rate(**values), rtol=1e-10)
    # the other eigenvalues: its mirror image and the arm's double zero (no spring on theta)
    assert np.isclose(eig.real.min(), -upright_growth_rate(**values), rtol=1e-10)
    assert np.sum(np.abs(eig) < 1e-9) == 2
    assert B.shape == (4, 1) and B[2, 0] > 0   # the motor's torque speeds the arm up


def test_energy_is_conserved_without_damping_and_falls_with_it(model):
    # A conservation law: no torque, no friction, E = T + V is constant along the motion.
    y0 = np.array([0.0, 0.3, 2.0, -1.0])
    run = model.simulate(y0, (0.0, 3.0), t_eval=np.linspace(0.0, 3.0, 61))
    E = model.output("energy", run.y)
    assert np.ptp(E) < 1e-8 * np.abs(E).max()
    damped = MultibodyModel.of(furuta_pendulum(), **RIG, D_r=1e-3, D_p=1e-4)
    E_damped = damped.output("energy", damped.simulate(y0, (0.0, 3.0), t_eval=np.linspace(0.0, 3.0, 61)).y)
    assert np.all(np.diff(E_damped) < 0)   # the dampers only take energy out


def test_lqr_balances_it_from_a_tenth_of_a_radian(model):
    K, _, poles = model.lqr(np.zeros(4), Q=np.diag([1.0, 10.0, 0.1, 0.1]), R=np.array([[10.0]]))
    assert np.all(np.real(poles) < 0)
    y0 = np.array([0.0, 0.1, 0.0, 0.0])
    t = np.linspace(0.0, 5.0, 501)
    free = model.simulate(y0, (0.0, 2.0))
    assert np.abs(free.y[1]).max() > 1.0   # without the motor it falls
    run = model.simulate(y0, (0.0, 5.0), r=lambda t, y: -K @ y, t_eval=t)
    assert np.abs(run.y[1]).max() < 0.2            # it never went far
    assert np.abs(run.y[:, -1]).max() < 1e-3       # and is upright and at rest after 5 s


def test_values_are_given_by_name():
    assert set(furuta_pendulum().constants) == set(CONSTANTS)
    with pytest.raises(ValueError, match="unknown constant.*'mass'"):
        MultibodyModel.of(furuta_pendulum(), **RIG, mass=1.0)
    with pytest.raises(ValueError, match="no value for \\['g'\\]"):
        MultibodyModel.of(furuta_pendulum(), **{k: v for k, v in RIG.items() if k != "g"})
    with pytest.raises(ValueError, match="m_p"):
        MultibodyModel.of(furuta_pendulum(), **RIG | {"m_p": -0.1})


@pytest.mark.parametrize("kw, match", [
    (dict(Q=np.diag([1.0, -1.0, 1.0, 1.0])), r"Q must be positive semi-definite"),
    (dict(Q=np.full((4, 4), np.nan)), r"Q must be finite"),
    (dict(R=[[0.0]]), r"R must be positive definite"),
    (dict(R=-1.0), r"R must be > 0"),
])
def test_lqr_weights_are_checked_by_the_shared_design(model, kw, match):
    # The same checks, and the same words, as the cart chain's pd.lqr_gain and the robot's MultibodyModel.lqr
    # (tests/test_robustness_multibody.py): the Furuta pendulum lands on the one design, not a weaker path.
    with pytest.raises(ValueError, match=match):
        model.lqr(np.zeros(4), **kw)


def test_an_unweighted_arm_angle_is_refused_as_undetectable(model):
    # theta enters no equation (the motor axis is vertical) and Q = diag(0, 1, 1, 1) leaves it out of the cost:
    # the Riccati solution keeps its eigenvalue at 0, which the design names instead of returning that gain.
    with pytest.raises(ValueError, match=r"eigenvalue 0 \(mostly theta\) is not detectable"):
        model.lqr(np.zeros(4), Q=np.diag([0.0, 1.0, 1.0, 1.0]))
