"""Swing-up (notebook 08): the BVP's plan, the time-varying LQR, limits and bad arguments."""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import pendulum as pd
from pendulum.analysis import swingup as su

P = pd.PAPER


@pytest.fixture(scope="module")
def plan():
    return pd.swing_up()


def settled(plan, params, y0, Fk=None):
    """Simulate the closed loop to duration + 15 s; the worst errors over [duration + 5, duration + 15]."""
    ctl = plan.controller() if Fk is None else Fk
    T = plan.duration
    sol = pd.simulate(y0, (0.0, T + 15.0), params, pd.Loads(Fk=ctl), rtol=1e-8, atol=1e-8,
                      dense_output=True)
    t = np.linspace(0.0, T + 15.0, 1501)
    Y = sol.sol(t)
    late = t >= T + 5.0
    F = np.array([ctl(ti, Y[:, i]) for i, ti in enumerate(t)])
    return (np.abs(Y[1:3, late] - math.pi).max(), np.abs(Y[3:, late]).max(),
            np.abs(Y[0]).max(), np.abs(F).max())


def test_plan_meets_boundary_conditions(plan):
    # Boundary conditions of the BVP: hanging at rest at t = 0, upright at rest at t = duration.
    np.testing.assert_allclose(plan.y[:, 0], pd.hanging(), atol=1e-9)
    np.testing.assert_allclose(plan.y[:, -1], plan.y_final, atol=1e-9)
    np.testing.assert_allclose(plan.y_final, [0.0, math.pi, math.pi, 0, 0, 0], atol=0)
    # At rest with zero cart acceleration at both ends, Fk is zero there (the cart path's terms
    # have x, xdot, xddot zero at both ends).
    assert abs(plan.force[0]) < 1e-9 and abs(plan.force[-1]) < 1e-9
    assert plan.t[0] == 0 and plan.t[-1] == plan.duration
    assert plan.y.shape == (6, plan.t.size) and plan.force.shape == plan.t.shape


def test_plan_solves_the_equations_of_motion(plan):
    # The package's forward model (pd.rhs, the full M qdd = f with Fk applied) driven by the
    # feed-forward must reproduce the plan's own time derivative: the cart path's exact
    # derivatives and the BVP spline's derivative. solve_bvp's tol (1e-4) bounds the residual
    # relative to the accelerations (up to ~100 rad/s^2).
    t = np.linspace(0.0, plan.duration, 301)
    y = plan.state(t)
    _, _, a = plan.path.derivatives(t)
    dz = plan.bvp.sol.sol.derivative()(t)
    ydot = np.vstack([y[3:], a, dz[2], dz[3]])
    F = plan.feedforward(t)
    model = np.column_stack([pd.rhs(ti, y[:, i], P, pd.Loads(Fk=F[i])) for i, ti in enumerate(t)])
    scale = np.abs(ydot[3:]).max()
    assert scale > 10
    assert np.abs(model - ydot).max() < 2e-3 * scale


def test_cart_force_is_the_inverse_dynamics():
    # pendulum.inverse_dynamics (a separate implementation) with qdd = [a, internal
    # accelerations] needs the cart force alone: M1 = M2 = 0 and Fk = cart_force.
    rng = np.random.default_rng(7)
    y = rng.uniform(-2, 2, (6, 5))
    a = rng.uniform(-20, 20, 5)
    g = su.internal_accelerations(y, a)
    tau = pd.inverse_dynamics(y[:3], y[3:], np.vstack([a, g]))
    np.testing.assert_allclose(tau[1:], 0.0, atol=1e-9)
    np.testing.assert_allclose(tau[0], su.cart_force(y, a), rtol=1e-12, atol=1e-9)


def test_node_jacobians_match_the_linearisation():
    # Collocation Jacobians against pendulum.linearize and central differences of cart_force.
    y = np.array([0.3, 1.0, 2.0, 0.2, -0.5, 0.7])
    a = 3.0
    f, F, Df, Da, dFdy, dFda = su._node_jacobians(y, a, P)
    np.testing.assert_allclose(f, pd.rhs(0, y, P, pd.Loads(Fk=F)), atol=1e-12)
    A, B = pd.linearize(y, P, loads=pd.Loads(Fk=F), equilibrium="ignore")   # a moving state, on purpose
    np.testing.assert_allclose(Df - np.outer(B[:, 0], dFdy), A, atol=1e-10)
    h = 1e-6
    fd = [(su.cart_force(y + h * e, a) - su.cart_force(y - h * e, a)) / (2 * h) for e in np.eye(6)]
    np.testing.assert_allclose(dFdy, fd, rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(dFda, (su.cart_force(y, a + h) - su.cart_force(y, a - h)) / (2 * h), rtol=1e-6)


def test_work_of_the_feedforward_is_the_energy_gained(plan):
    # No dampers: the work of Fk over the swing equals the energy gained, at rest at both ends
    # the potential energy of the bars raised from hanging to upright: bar 1's centre rises by
    # l1 (from -l1/2 to +l1/2), bar 2's by 2 l1 + l2 (from -(l1 + l2/2) to +(l1 + l2/2)).
    from scipy.integrate import trapezoid

    work = trapezoid(plan.force * plan.y[3], plan.t)
    gained = P.m1 * P.g * P.l1 + P.m2 * P.g * (2 * P.l1 + P.l2)
    np.testing.assert_allclose(pd.energy(plan.y[:, -1]) - pd.energy(plan.y[:, 0]), gained, rtol=1e-9)
    assert abs(work - gained) < 2e-3 * gained


def test_gain_at_duration_is_the_upright_lqr_gain(plan):
    # The Riccati equation starts from the upright LQR's S, so K(duration) = R^-1 B' S is the
    # upright gain, here from pendulum.lqr_gain (its own linearisation and control.lqr call).
    t, K = plan.gains()
    assert t[-1] == plan.duration
    K_up = pd.lqr_gain(plan.y_final, P, Q=su.TRACKING_Q, R=1.0).K[0]
    np.testing.assert_allclose(K[-1], K_up, rtol=1e-8)
    # ...and after the swing the controller is that upright LQR.
    y = plan.y_final + np.array([0.01, 0.002, -0.001, 0, 0.01, 0])
    ctl = plan.controller()
    assert ctl(plan.duration + 1.0, y) == pytest.approx(-K_up @ (y - plan.y_final), rel=1e-12)


def test_swings_up_and_holds_nominal_and_heavier(plan):
    # Acceptance: upright within 1e-3 rad, speeds below 1e-3 from duration + 5 s to
    # duration + 15 s, cart within the rail, |Fk| within the limit; the same with every mass
    # 5 % heavier than the plan assumed.
    for params in (P, P.replace(ma=1.05 * P.ma, m1=1.05 * P.m1, m2=1.05 * P.m2)):
        angle, speed, x_max, F_max = settled(plan, params, np.zeros(6))
        assert angle < 1e-3 and speed < 1e-3, params
        assert x_max <= plan.rail and F_max <= plan.force_limit, params


@settings(max_examples=3, deadline=None)
@given(d1=st.floats(-0.03, 0.03), d2=st.floats(-0.03, 0.03), dx=st.floats(-0.05, 0.05))
def test_swings_up_from_perturbed_starts(plan, d1, d2, dx):
    # Starts a few hundredths of a radian (and centimetres) from hanging at rest.
    angle, speed, x_max, F_max = settled(plan, P, np.array([dx, d1, d2, 0, 0, 0]))
    assert angle < 1e-3 and speed < 1e-3
    assert x_max <= plan.rail and F_max <= plan.force_limit


def test_feedforward_alone_departs(plan):
    # Open loop, the upright end is unstable (notebook 06's eigenvalue +8.75 1/s): the plan's
    # own model, started exactly, ends visibly off upright by duration, and falls soon after.
    Fk = lambda t, y: float(plan.feedforward(min(t, plan.duration))[0]) if t <= plan.duration else 0.0
    sol = pd.simulate(np.zeros(6), (0.0, plan.duration + 1.0), P, pd.Loads(Fk=Fk), rtol=1e-8, atol=1e-8)
    assert np.abs(sol.y[1:3, -1] - math.pi).max() > 0.5


def test_limits_are_enforced():
    # The default plan needs |x| up to about 1.33 m and |Fk| up to about 83 N (shown in notebook 08).
    with pytest.raises(ValueError, match="rail"):
        pd.swing_up(rail=1.0)
    with pytest.raises(ValueError, match="force_limit"):
        pd.swing_up(force_limit=60.0)


@pytest.mark.parametrize("kwargs, field", [
    ({"duration": -1.0}, "duration"), ({"duration": 0.0}, "duration"),
    ({"duration": math.inf}, "duration"), ({"rail": math.nan}, "rail"), ({"rail": -1.0}, "rail"),
    ({"force_limit": math.inf}, "force_limit"), ({"force_limit": 0.0}, "force_limit"),
    ({"samples": 1}, "samples"), ({"params": "paper"}, "params"),
])
def test_bad_arguments_name_the_field(kwargs, field):
    with pytest.raises(ValueError, match=field):
        pd.swing_up(**kwargs)


def test_controller_clips_at_the_force_limit(plan):
    # A state far from the plan asks for more than force_limit; the actuator saturates.
    ctl = plan.controller()
    y = plan.state(1.0) + np.array([0, 0.5, -0.5, 0, 0, 0])
    assert abs(ctl(1.0, y)) == plan.force_limit
    assert abs(plan.controller(limit=False)(1.0, y)) > plan.force_limit


@pytest.mark.slow  # SLSQP's collocation from the naive guess: 7-80 s, depending on the machine's load
def test_without_warm_start_collocation_then_bvp():
    # Another duration has no shipped start: collocation from the naive guess, then the BVP.
    # Its plan must meet the same boundary conditions and its own limits (checked here against
    # the stored trajectory, independently of swing_up's own check).
    plan = pd.swing_up(duration=3.0, rail=2.0)
    np.testing.assert_allclose(plan.y[:, 0], pd.hanging(), atol=1e-9)
    np.testing.assert_allclose(plan.y[:, -1], plan.y_final, atol=1e-9)
    assert np.abs(plan.y[0]).max() <= 2.0 and np.abs(plan.force).max() <= plan.force_limit
