"""The circle trajectories of eq. (23) (geometry, derivatives, validation), and following them:
feed-forward, open-loop departure, Floquet analysis and computed-torque tracking."""
import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import pendulum as pd
from pendulum.analysis import tracking as tr
from pendulum.analysis.tracking import SIMULATION_1, SIMULATION_2, CircleTrajectory, circle_expressions

P = pd.PAPER
finite = st.floats(-3, 3)
angles = st.floats(-2 * math.pi, 2 * math.pi)
speeds = st.floats(0.1, 5.0)
radii = st.floats(0.05, 0.9)  # l1 = 1: radius must stay below it


@settings(max_examples=30, deadline=None)
@given(gamma2=angles, omega=speeds, radius=radii, c1=st.floats(-2, 2))
def test_effector_and_joint_on_their_circles(gamma2, omega, radius, c1):
    # pendulum.positions is the mechanism's own kinematics, independent of eq. (23):
    # B must be on the circle about (C1, 0) and E on the same circle shifted by
    # l2 (sin g2, -cos g2), both of radius R.
    traj = CircleTrajectory(gamma2, omega=omega, radius=radius, c1=c1)
    t = np.linspace(0, 2 * traj.period, 101)
    pts = pd.positions(traj(t)[0])
    B, E = pts["P1"], pts["P2"]
    l2 = pd.PAPER.l2
    # The geometry computed here, from the positions alone (not through traj.check):
    centre_E = np.array([c1 + l2 * math.sin(gamma2), -l2 * math.cos(gamma2)])
    np.testing.assert_allclose(np.hypot(B[0] - c1, B[1]), radius, rtol=0, atol=1e-12)
    np.testing.assert_allclose(np.hypot(*(E - centre_E[:, None])), radius, rtol=0, atol=1e-12)
    bar2 = np.arctan2(E[0] - B[0], -(E[1] - B[1]))  # E - B = l2 (sin g2, -cos g2)
    np.testing.assert_allclose(np.angle(np.exp(1j * (bar2 - gamma2))), 0, atol=1e-12)
    # ... and the package's own check reports the same (small) departures.
    res = traj.check(t)
    assert max(res.values()) < 1e-12


def test_paper_centres_follow_from_eq23():
    # Analytic: E centre = (C1 + l2 sin g2, -l2 cos g2) with C1 = l2 = 1.
    s = math.sqrt(2) / 2
    np.testing.assert_allclose(CircleTrajectory(SIMULATION_1).effector_centre, [1 + s, -s], atol=1e-15)
    np.testing.assert_allclose(CircleTrajectory(SIMULATION_2).effector_centre, [1 + s, +s], atol=1e-15)
    # ... and the mechanism's kinematics agree: the mean of E over a revolution is the centre.
    for g2 in (SIMULATION_1, SIMULATION_2):
        traj = CircleTrajectory(g2)
        t = np.linspace(0, traj.period, 400, endpoint=False)
        E = pd.positions(traj(t)[0])["P2"]
        np.testing.assert_allclose(E.mean(axis=1), traj.effector_centre, atol=1e-12)


@settings(max_examples=20, deadline=None)
@given(gamma2=angles, omega=speeds, radius=radii, t=st.floats(0, 20))
def test_symbolic_derivatives_match_finite_differences(gamma2, omega, radius, t):
    # Central differences are an independent (approximate) derivative: error ~ h^2 q'''.
    traj = CircleTrajectory(gamma2, omega=omega, radius=radius)
    h = 1e-5
    q_p, qd_p, _ = traj(t + h)
    q_m, qd_m, _ = traj(t - h)
    _, qd, qdd = traj(t)
    scale = 1 + omega**3
    np.testing.assert_allclose((q_p - q_m) / (2 * h), qd, atol=1e-8 * scale)
    np.testing.assert_allclose((qd_p - qd_m) / (2 * h), qdd, atol=1e-8 * scale * omega)


@settings(max_examples=20, deadline=None)
@given(gamma2=angles, omega=speeds, radius=radii)
def test_constant_speed_on_circle(gamma2, omega, radius):
    # The paper's requirement: constant speed R omega along the circle.
    traj = CircleTrajectory(gamma2, omega=omega, radius=radius)
    h = 1e-6
    t = np.linspace(0, traj.period, 50)
    Ep = pd.positions(traj(t + h)[0])["P2"]
    Em = pd.positions(traj(t - h)[0])["P2"]
    speed = np.hypot(*((Ep - Em) / (2 * h)))
    np.testing.assert_allclose(speed, radius * omega, rtol=1e-6)


def test_gamma1_range_and_reach():
    # Analytic from eq. (23) with R/l1 = 1/2: gamma1 = pi/2 + arcsin(sin(wt)/2)
    # spans pi/2 -+ pi/6; the bars come closest to parallel at |g1 - g2| = pi/12
    # for both gamma2 = pi/4 and 3 pi/4, where |E - A| = 2 cos(pi/24).
    for g2 in (SIMULATION_1, SIMULATION_2):
        traj = CircleTrajectory(g2)
        t = np.linspace(0, traj.period, 2401)
        q, _, _ = traj(t)
        assert q[1].min() == pytest.approx(math.pi / 3, abs=1e-9)
        assert q[1].max() == pytest.approx(2 * math.pi / 3, abs=1e-9)
        ratio, angle = traj.reach(t)
        assert angle.min() == pytest.approx(math.pi / 12, abs=1e-6)
        assert ratio.max() == pytest.approx(math.cos(math.pi / 24), abs=1e-9)


def test_scalar_and_batch_agree():
    traj = CircleTrajectory(SIMULATION_2, omega=1.3)
    t = np.array([0.0, 0.4, 2.0])
    Q = traj(t)
    for k, tk in enumerate(t):
        for a, b in zip(traj(tk), Q):
            np.testing.assert_allclose(a, b[:, k], rtol=1e-14, atol=1e-14)
    assert traj.state(t).shape == (6, 3)
    assert traj.state(0.4).shape == (6,)
    assert traj.period == pytest.approx(2 * math.pi / 1.3)


def test_expressions_are_eq23():
    import sympy as sm

    e = circle_expressions()
    t, w, R, l1, C1 = e["symbols"]
    # At t = 0 bar 1 is horizontal and the joint sits at (C1 + R, 0).
    assert sm.simplify(e["gamma1"][0].subs(t, 0) - sm.pi / 2) == 0
    assert sm.simplify(e["x"][0].subs(t, 0) - (C1 + R - l1)) == 0


@pytest.mark.parametrize("kwargs, field", [
    ({"gamma2": float("nan")}, "gamma2"),
    ({"gamma2": 1.0, "omega": 0.0}, "omega"),
    ({"gamma2": 1.0, "omega": -1.0}, "omega"),
    ({"gamma2": 1.0, "radius": 0.0}, "radius"),
    ({"gamma2": 1.0, "radius": 1.0}, "radius"),
    ({"gamma2": 1.0, "c1": float("inf")}, "c1"),
    ({"gamma2": 1.0, "params": (1, 2)}, "params"),
])
def test_trajectory_bad_input(kwargs, field):
    # The message starts with the field's name (a bare substring such as "R" would match almost anything).
    with pytest.raises(ValueError, match=rf"^{field} must"):
        CircleTrajectory(**kwargs)


def test_bad_time_shape():
    with pytest.raises(ValueError, match="t must be"):
        CircleTrajectory(1.0)(np.zeros((2, 2)))



@settings(max_examples=30, deadline=None)
@given(q=st.lists(finite, min_size=3, max_size=3), qd=st.lists(finite, min_size=3, max_size=3),
       qdd=st.lists(finite, min_size=3, max_size=3), k=st.floats(0, 50), b=st.floats(0, 5),
       m=st.floats(0.5, 3))
def test_fast_scalar_inverse_matches_the_batch_inverse(q, qd, qdd, k, b, m):
    # pendulum.inverse_dynamics is a separate implementation (arrays, np.linalg.solve).
    params = P.replace(m1=m, k1=k, b1=b, k2=k / 2, b2=b / 2)
    fast = pd.model_of(params).inverse_dynamics_function(params)(q, qd, qdd)
    ref = pd.inverse_dynamics(np.array(q), np.array(qd), np.array(qdd), params)
    np.testing.assert_allclose(fast, ref, rtol=1e-12, atol=1e-10)


@pytest.mark.parametrize("gamma2", [SIMULATION_1, SIMULATION_2])
def test_feedforward_makes_reference_a_solution(gamma2):
    # The forward model driven by the feed-forward must reproduce the SymPy
    # accelerations of eq. (23) at every reference state.
    traj = CircleTrajectory(gamma2)
    ff = tr.FeedForward(traj)
    loads = ff.loads()
    for t in np.linspace(0, traj.period, 17):
        _, qd, qdd = traj(t)
        np.testing.assert_allclose(pd.rhs(t, traj.state(t), P, loads), np.r_[qd, qdd], atol=1e-11)
    np.testing.assert_allclose(ff.batch([0.3, 1.7])[:, 1], ff(1.7), rtol=1e-12)


def test_feedforward_is_periodic():
    # The reference repeats each revolution, so must the loads.
    traj = CircleTrajectory(SIMULATION_1, omega=1.7)
    ff = tr.FeedForward(traj)
    t = np.linspace(0, traj.period, 9)
    np.testing.assert_allclose(ff.batch(t), ff.batch(t + traj.period), atol=1e-9)


def test_computed_torque_linearises_exactly():
    # With the plant's own model the computed torque gives qdd = v exactly (analytic).
    traj = CircleTrajectory(SIMULATION_2)
    ct = tr.ComputedTorque(traj, bandwidth=7.0, damping=0.8)
    rng = np.random.default_rng(3)
    for t in (0.0, 1.1, 4.0):
        y = traj.state(t) + 0.1 * rng.standard_normal(6)
        q_r, qd_r, qdd_r = traj(t)
        v = qdd_r + ct.kd * (qd_r - y[3:]) + ct.kp * (q_r - y[:3])
        np.testing.assert_allclose(pd.rhs(t, y, P, ct.loads())[3:], v, atol=1e-10)
    assert ct.kp == pytest.approx(49.0) and ct.kd == pytest.approx(2 * 0.8 * 7.0)


def test_computed_torque_error_is_critically_damped():
    # e'' + 2 wc e' + wc^2 e = 0 (zeta = 1), e(0) = e0, e'(0) = 0 has the analytic
    # solution e0 (1 + wc t) exp(-wc t): the x error must follow it.
    traj = CircleTrajectory(SIMULATION_1)
    wc, e0 = 4.0, 0.02
    ct = tr.ComputedTorque(traj, bandwidth=wc)
    y0 = traj.state(0.0) + np.r_[e0, 0, 0, 0, 0, 0]
    run = tr.track(traj, P, ct.loads(), t_max=2.0, y0=y0, rtol=1e-11, dt=0.05, chunk=2.0)
    x_ref = traj(run.t)[0][0]
    np.testing.assert_allclose(run.y[0] - x_ref, e0 * (1 + wc * run.t) * np.exp(-wc * run.t), atol=1e-9)


def test_floquet_symmetries_and_growth():
    traj = CircleTrajectory(SIMULATION_1)
    ff = tr.FeedForward(traj)
    mu = tr.floquet_multipliers(ff)
    # No force depends on x or xdot (the loads are functions of t only, the cart has
    # no damper): shifting x or xdot gives another solution, so 1 is a double multiplier.
    assert np.sum(np.abs(mu - 1) < 1e-6) == 2
    # Undamped mechanics with time-dependent loads is Hamiltonian: the monodromy is
    # similar to a symplectic matrix, so multipliers pair as mu, 1/mu, and det = 1.
    assert abs(mu[0] * mu[-1] - 1) < 1e-4
    assert abs(np.prod(mu) - 1) < 1e-4
    assert abs(mu[0]) > 10  # simulation 1 is unstable


def test_floquet_matches_finite_difference_monodromy():
    # An independent monodromy: central differences of the nonlinear flow over one period.
    traj = CircleTrajectory(SIMULATION_1)
    ff = tr.FeedForward(traj)
    y0 = traj.state(0.0)
    h = 1e-6
    Y0 = np.concatenate([y0[:, None] + h * np.eye(6), y0[:, None] - h * np.eye(6)], axis=1)
    sol = pd.simulate(Y0, (0.0, traj.period), P, ff.loads(), rtol=1e-12, atol=1e-12)
    Yt = sol.y[:, :, -1]
    Phi = (Yt[:, :6] - Yt[:, 6:]) / (2 * h)
    mu_fd = np.linalg.eigvals(Phi)
    mu = tr.floquet_multipliers(ff)
    assert np.max(np.abs(mu_fd)) == pytest.approx(abs(mu[0]), rel=1e-4)


def test_frozen_eigenvalues_match_finite_difference_jacobian():
    traj = CircleTrajectory(SIMULATION_2)
    ff = tr.FeedForward(traj)
    t = 0.9
    y = traj.state(t)
    held = ff.held(t)
    h = 1e-6
    J = np.column_stack([(pd.rhs(t, y + h * e, P, held) - pd.rhs(t, y - h * e, P, held)) / (2 * h)
                         for e in np.eye(6)])
    ev_fd = np.sort(np.linalg.eigvals(J).real)
    ev = tr.frozen_eigenvalues(ff, [t])[0]
    np.testing.assert_allclose(np.sort(ev.real), ev_fd, atol=1e-6)
    # Bar 2 above its joint: an unstable real eigenvalue, first in the sorted row.
    assert ev[0].real > 1 and abs(ev[0].imag) < 1e-9


@pytest.mark.portable  # amplified rounding at rtol 1e-11 sets the tight departure
def test_departure_grows_with_tighter_tolerance():
    # The open-loop departure is amplified integration error: less error, later departure.
    traj = CircleTrajectory(SIMULATION_2)
    loads = tr.FeedForward(traj).loads()
    loose = tr.divergence_time(traj, P, loads, rtol=1e-6, t_max=20)
    tight = tr.divergence_time(traj, P, loads, rtol=1e-11, t_max=20)
    assert math.isfinite(loose.time) and tight.time > loose.time + 1.0


def test_closed_loop_does_not_depart():
    traj = CircleTrajectory(SIMULATION_2)
    ct = tr.ComputedTorque(traj)
    d = tr.divergence_time(traj, P, ct.loads(), threshold=1e-3, t_max=12.0, rtol=1e-9)
    assert d.time == math.inf
    # The same span open loop leaves (simulation 2 departs in a few seconds).
    d_open = tr.divergence_time(traj, P, tr.FeedForward(traj).loads(), threshold=1e-3, t_max=12.0, rtol=1e-9)
    assert d_open.time < 12.0


def test_run_departure_and_stop():
    traj = CircleTrajectory(SIMULATION_2)
    run = tr.track(traj, P, tr.FeedForward(traj).loads(), t_max=30.0, stop=0.01, rtol=1e-8)
    # Stops within one piece (1 s) after the first sample above 'stop'.
    assert run.t[-1] < run.departure(0.01) + 1.0 + 1e-9
    assert run.departure(10.0) == math.inf
    assert np.all(np.diff(run.t) > 0)
    with pytest.raises(ValueError, match="threshold"):
        run.departure(-1)


def test_random_force():
    f = tr.random_force(7, rms=0.3)
    t = np.linspace(0, 2000, 200001)
    values = np.array([f(tk, None) for tk in t[::10]])
    # Mean square of incommensurate sines: sum a^2 / 2 = rms^2 (analytic); a long
    # but finite window leaves a few per cent of beating.
    assert np.sqrt(np.mean(values**2)) == pytest.approx(0.3, rel=0.05)
    g = tr.random_force(7, rms=0.3)
    assert f(1.234, None) == g(1.234, None)
    assert f(1.234, None) != tr.random_force(8, rms=0.3)(1.234, None)


def test_disturbance_composes_with_loads():
    # A random tip force added to the controller's loads acts on the plant as a force at E:
    # its generalized force is E's partial velocity along x times the force, by hand
    # dE_x/dq = (1, l1 cos g1, l2 cos g2) (Table 2 carried to the tip), so the accelerations
    # change by M^-1 of that, while the controller (a function of t and y) is unchanged.
    traj = CircleTrajectory(SIMULATION_1)
    base = tr.ComputedTorque(traj).loads()
    push = tr.random_force(1, 0.1)
    loads = dataclasses.replace(base, Fex=push)
    t = 1.3
    y = traj.state(t) + np.r_[0.01, -0.02, 0.03, 0.0, 0.1, 0.0]
    f = push(t, y)
    assert f != 0.0
    q = y[:3]
    dEx = np.array([1.0, P.l1 * math.cos(q[1]), P.l2 * math.cos(q[2])])
    expected = np.linalg.solve(pd.mass_matrix(q, P), dEx * f)
    change = pd.rhs(t, y, P, loads)[3:] - pd.rhs(t, y, P, base)[3:]
    np.testing.assert_allclose(change, expected, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("call, field", [
    (lambda tj: tr.ComputedTorque(tj, bandwidth=0), "bandwidth"),
    (lambda tj: tr.ComputedTorque(tj, damping=-1), "damping"),
    (lambda tj: tr.FeedForward(tj, params="paper"), "params"),
    (lambda tj: tr.track(tj, P, pd.Loads(), t_max=-1), "t_max"),
    (lambda tj: tr.track(tj, P, pd.Loads(), stop=0), "stop"),
    (lambda tj: tr.track(tj, P, pd.Loads(), dt=0), "dt"),
    (lambda tj: tr.divergence_time(tj, P, pd.Loads(), threshold=0), "threshold"),
    (lambda tj: tr.random_force(0, rms=-1), "rms"),
    (lambda tj: tr.random_force(0, rms=1, n_modes=0), "n_modes"),
])
def test_bad_input(call, field):
    # The message starts with the field's name (a bare substring such as "R" would match almost anything).
    with pytest.raises(ValueError, match=rf"^{field} must"):
        call(CircleTrajectory(SIMULATION_1))


def test_eq23_is_for_two_bars_and_says_so():
    p3 = pd.paper_bars(3)
    with pytest.raises(ValueError, match="two bars for eq. \\(23\\), got n = 3"):
        CircleTrajectory(SIMULATION_1, params=p3)
    traj = CircleTrajectory(SIMULATION_1)
    for cls in (tr.FeedForward, tr.ComputedTorque):
        with pytest.raises(ValueError, match="got n = 3"):
            cls(traj, p3)
