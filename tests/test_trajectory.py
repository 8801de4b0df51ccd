"""The circle trajectories of eq. (23): geometry, derivatives, validation."""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import pendulum as pd
from pendulum.analysis.trajectory import SIMULATION_1, SIMULATION_2, CircleTrajectory, circle_expressions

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
def test_bad_input(kwargs, field):
    # The message starts with the field's name (a bare substring such as "R" would match almost anything).
    with pytest.raises(ValueError, match=rf"^{field} must"):
        CircleTrajectory(**kwargs)


def test_bad_time_shape():
    with pytest.raises(ValueError, match="t must be"):
        CircleTrajectory(1.0)(np.zeros((2, 2)))
