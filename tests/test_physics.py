"""Simulated behaviour held against conservation laws and analytic results."""
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.integrate import simpson

import pendulum as pd


def test_free_motion_conserves_energy():
    # Undamped, unforced: E is a constant of motion (issue's bound: 1e-7 over 20 s).
    y0 = [0.0, 2.0, 1.0, 0.0, 0.0, 0.0]
    sol = pd.simulate(y0, (0, 20), method="DOP853", rtol=1e-10, atol=1e-10)
    E = pd.energy(sol.y)
    assert np.max(np.abs(E - E[0])) / abs(E[0]) < 1e-7


def test_default_tolerances_are_honest():
    # SciPy's RK45 defaults lose the energy; ours do not. The drift is measured
    # against the energy above rest (hanging still), which does not depend on
    # where the zero of height is.
    y0 = [0.0, 2.0, 1.0, 0.0, 0.0, 0.0]
    loose = pd.simulate(y0, (0, 20), method="RK45", rtol=1e-3, atol=1e-6)
    ours = pd.simulate(y0, (0, 20))
    E0 = pd.energy(np.array(y0))
    scale = E0 - pd.energy(np.zeros(6))
    drift = lambda sol: np.max(np.abs(pd.energy(sol.y) - E0)) / scale
    # rtol = 1e-3 bounds each step's local error, not the global one: over 20 s
    # the energy error grows past ten times the requested tolerance ...
    assert drift(loose) > 10 * 1e-3
    # ... while the package default stays within the bound of 1e-7.
    assert drift(ours) < 1e-7


def _all_parameters():
    params = pd.PAPER.replace(b1=5, b2=5, k1=40, k2=20)
    loads = pd.Loads(M1=-15, M2=15, Me=15, Fex=10, Fey=-30)
    return params, loads


@pytest.mark.parametrize("case", ["damped", "all"])
def test_energy_balance(case):
    # E(t) - E(0) = integral of (power of the loads - damper losses): the
    # power expressions are generated separately from the equations of motion.
    if case == "damped":
        params, loads = pd.PAPER.replace(b1=0.7, b2=0.7), None
        y0 = [0.0, 1.5, -1.0, 0.0, 0.0, 0.0]
    else:
        params, loads = _all_parameters()
        y0 = [1.0, np.pi, np.pi, 0.0, 0.0, 0.0]
    sol = pd.simulate(y0, (0, 5), params, loads, dense_output=True)
    t = np.linspace(0, 5, 20001)
    Y = sol.sol(t)
    P_loads, P_damp = pd.power(t, Y, params, loads)
    work = simpson(P_loads - P_damp, x=t)
    dE = pd.energy(Y[:, -1], params) - pd.energy(Y[:, 0], params)
    assert dE == pytest.approx(work, rel=1e-6, abs=1e-6)
    if case == "damped":
        assert np.all(np.diff(pd.energy(Y, params)) <= 1e-9)


def test_all_parameters_cart_acceleration():
    # Once the bars settle, the whole system accelerates as one rigid body:
    # xddot = Fex / (ma + m1 + m2) (Newton's second law for the total mass;
    # Fey, the motors, springs and Me are internal to the x-direction balance).
    params, loads = _all_parameters()
    # The transient decays like exp(-0.9 t) (measured: 4e-3 at 10 s, 2e-6 at 20 s).
    sol = pd.simulate([1.0, np.pi, np.pi, 0, 0, 0], (0, 30), params, loads, dense_output=True)
    t = np.linspace(25, 30, 6)
    acc = pd.rhs(0.0, sol.sol(t), params, loads)[3]
    np.testing.assert_allclose(acc, loads.Fex / (params.ma + params.m1 + params.m2), rtol=1e-7)


@pytest.mark.parametrize("y_eq", [pd.hanging(), pd.upright(2, x=1.0), (0.3, 0, 2 * np.pi, 0, 0, 0)])
def test_equilibria(y_eq):
    # Straight down or straight up, at rest, nothing pushes: no acceleration.
    np.testing.assert_allclose(pd.rhs(0.0, np.array(y_eq), pd.PAPER), 0, atol=1e-12)


def test_stability_of_equilibria():
    A, _ = pd.linearize(pd.hanging(), pd.PAPER)
    assert np.max(np.linalg.eigvals(A).real) < 1e-9          # hanging: marginally stable
    A, _ = pd.linearize(pd.upright(2, x=1.0), pd.PAPER)
    eig = np.linalg.eigvals(A)
    # Upright: unstable. The largest lambda^2 of -K v = lambda^2 M v is at least the
    # Rayleigh quotient of v = e_gamma2: g m2 (l2/2) / (m2 l2^2 / 3) = 3 g / (2 l2).
    p = pd.PAPER
    assert np.max(eig.real) >= np.sqrt(1.5 * p.g / p.l2) - 1e-9
    # Without dampers the linearisation is Hamiltonian: eigenvalues in +- pairs.
    assert np.allclose(np.sort(eig.real), np.sort(-eig.real), atol=1e-9)


angles = st.floats(-3.5, 3.5)
small = st.floats(-2, 2)


@given(st.tuples(small, angles, angles, small, small, small).map(np.array),
       st.tuples(small, small, small).map(np.array))
def test_inverse_dynamics_round_trip(y, qdd):
    params = pd.PAPER.replace(k1=3.0, b1=0.5, k2=2.0, b2=0.3)
    Fk, M1, M2 = pd.inverse_dynamics(y[:3], y[3:], qdd, params)
    acc = pd.rhs(0.0, y, params, pd.Loads(Fk=Fk, M1=M1, M2=M2))[3:]
    np.testing.assert_allclose(acc, qdd, rtol=1e-9, atol=1e-9)


def test_inverse_dynamics_batch_and_static_hold():
    # Holding the bars still at an angle needs the motor torques that cancel
    # gravity (statics by hand): bar 2 horizontal (g2 = pi/2), bar 1 down (g1 = 0):
    # joint 2 carries m2 g l2/2; with M2 acting -M2 on bar 2 that is M2 = -m2 g l2/2.
    p = pd.PAPER
    q = np.array([[0.0, 0.0], [0.0, 0.0], [np.pi / 2, np.pi / 2]])
    zero = np.zeros((3, 2))
    out = pd.inverse_dynamics(q, zero, zero, p)
    np.testing.assert_allclose(out[2], -p.m2 * p.g * p.l2 / 2, rtol=1e-12)
    # Joint 1 holds both bars about A: bar 1 hangs (no moment), bar 2's weight acts
    # l2/2 beside A, and the bars receive -M1, so M1 = -m2 g l2/2 as well.
    np.testing.assert_allclose(out[1], -p.m2 * p.g * p.l2 / 2, rtol=1e-12)
    # No horizontal force is needed to hold a static pose.
    np.testing.assert_allclose(out[0], 0, atol=1e-12)


@given(st.tuples(small, angles, angles, small, small, small).map(np.array))
def test_linearize_matches_finite_differences(y):
    params = pd.PAPER.replace(k1=3.0, b1=0.5, k2=2.0, b2=0.3)
    loads = pd.Loads(Fk=1.0, M1=0.5, Fex=-1.0, Fey=2.0)
    # Any state, not only an equilibrium: the Jacobian itself is under test.
    A, B = pd.linearize(y, params, loads, inputs=("Fk", "M1", "Fey"), equilibrium="ignore")
    h = 1e-6
    A_fd = np.empty((6, 6))
    for j in range(6):
        e = np.zeros(6)
        e[j] = h
        A_fd[:, j] = (pd.rhs(0, y + e, params, loads) - pd.rhs(0, y - e, params, loads)) / (2 * h)
    np.testing.assert_allclose(A, A_fd, rtol=1e-5, atol=1e-5)
    base = loads.as_tuple(2)  # Fk, M1, M2, Me, Fex, Fey
    for col, idx in enumerate([0, 1, 5]):
        up, down = list(base), list(base)
        up[idx] += h
        down[idx] -= h
        as_loads = lambda v: pd.Loads(v[0], v[1:3], *v[3:])  # Loads(Fk, M, Me, Fex, Fey)
        fd = (pd.rhs(0, y, params, as_loads(up)) - pd.rhs(0, y, params, as_loads(down))) / (2 * h)
        np.testing.assert_allclose(B[:, col], fd, rtol=1e-5, atol=1e-6)


def test_batch_simulation_matches_single():
    y0 = np.array([[0, 0.3, -0.2, 0, 0, 0], [0.5, 1.0, 2.0, 0.1, 0, 0]]).T
    t = np.linspace(0, 2, 5)
    batch = pd.simulate(y0, (0, 2), t_eval=t)
    assert batch.y.shape == (6, 2, 5)
    for k in range(2):
        single = pd.simulate(y0[:, k], (0, 2), t_eval=t)
        np.testing.assert_allclose(batch.y[:, k], single.y, rtol=1e-6, atol=1e-7)


@pytest.mark.parametrize("sign", [+1, -1])
def test_linearised_frequencies_from_small_oscillation_theory(sign):
    # Small oscillations about hanging (sign +1) or upright (sign -1): the
    # potential's Hessian by hand is K = sign * g * diag(0, l1 (m1/2 + m2), l2 m2 / 2),
    # and the eigenvalues of the linearisation are sqrt(-w2) for the
    # generalized eigenvalues w2 of (K, M) (Goldstein ch. 6).
    from scipy.linalg import eigh

    p = pd.PAPER
    y_eq = pd.hanging() if sign > 0 else pd.upright()
    M = pd.mass_matrix(np.array(y_eq[:3]), p)
    K = sign * p.g * np.diag([0.0, p.l1 * (p.m1 / 2 + p.m2), p.l2 * p.m2 / 2])
    w2 = eigh(K, M, eigvals_only=True)
    expected = np.sort_complex(np.concatenate([np.sqrt(-w2 + 0j), -np.sqrt(-w2 + 0j)]))
    A, _ = pd.linearize(y_eq, p)
    got = np.sort_complex(np.linalg.eigvals(A))
    np.testing.assert_allclose(np.sort(np.abs(got)), np.sort(np.abs(expected)), rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(np.sort(got.real), np.sort(expected.real), atol=1e-7)
