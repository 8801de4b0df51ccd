"""The generated numerical model against the symbolic equations and physics."""
import math

import numpy as np
import pytest
import sympy as sm
from hypothesis import given
from hypothesis import strategies as st

import pendulum as pd
from pendulum.symbolic.gibbs_appell import equations_of_motion
from pendulum.symbolic.mechanism import cart_chain

angles = st.floats(-2 * math.pi, 2 * math.pi)
speeds = st.floats(-5, 5)
states = st.tuples(st.floats(-2, 2), angles, angles, speeds, speeds, speeds).map(np.array)
positive = st.floats(0.1, 5.0)
params_st = st.builds(pd.Parameters, g=st.floats(0, 12), ma=positive, m1=positive, m2=positive,
                      l1=positive, l2=positive, k1=st.floats(0, 50), b1=st.floats(0, 5),
                      k2=st.floats(0, 50), b2=st.floats(0, 5))
load = st.floats(-20, 20)
loads_st = st.builds(pd.Loads, Fk=load, M1=load, M2=load, Me=load, Fex=load, Fey=load)


def _lambdified():
    """M and f from SymPy's own lambdify (the slow, obvious route) as the reference."""
    mech = cart_chain(2)
    M, f = equations_of_motion(2)
    qs = sm.symbols("q0:3")
    us = sm.symbols("u0:3")
    rep = dict(zip(mech.qd, us)) | dict(zip(mech.q, qs))
    args = [*qs, *us, *mech.inputs, *mech.params]
    return (sm.lambdify(args, M.xreplace(rep), "numpy"), sm.lambdify(args, f.xreplace(rep), "numpy"))


@pytest.fixture(scope="module")
def lambdified():
    """Built once per module, when a test first needs it (not at import)."""
    return _lambdified()


@given(y=states, params=params_st, loads=loads_st)
def test_generated_matches_lambdify(lambdified, y, params, loads):
    args = [*y, *loads.as_tuple(2), *params.as_tuple()]
    M_ref = np.array(lambdified[0](*args), dtype=float)
    f_ref = np.array(lambdified[1](*args), dtype=float).ravel()
    np.testing.assert_allclose(pd.mass_matrix(y[:3], params), M_ref, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(pd.forcing(0.0, y, params, loads), f_ref, rtol=1e-10, atol=1e-9)
    # The unrolled LDL^T solve against LAPACK.
    acc = pd.rhs(0.0, y, params, loads)[3:]
    np.testing.assert_allclose(acc, np.linalg.solve(M_ref, f_ref), rtol=1e-8, atol=1e-8)


@given(st.lists(states, min_size=1, max_size=8), params_st, loads_st)
def test_batch_matches_single(ys, params, loads):
    Y = np.stack(ys, axis=1)
    np.testing.assert_allclose(pd.rhs(0.0, Y, params, loads),
                               np.stack([pd.rhs(0.0, y, params, loads) for y in ys], axis=1), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(pd.energy(Y, params), [pd.energy(y, params) for y in ys], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(pd.forcing(0.0, Y, params, loads),
                               np.stack([pd.forcing(0.0, y, params, loads) for y in ys], axis=1), rtol=1e-12, atol=1e-12)


@given(states, params_st)
def test_mass_matrix_symmetric_positive_definite(y, params):
    M = pd.mass_matrix(y[:3], params)
    np.testing.assert_allclose(M, M.T, rtol=0, atol=1e-12)
    assert np.all(np.linalg.eigvalsh(M) > 0)


@given(states, params_st)
def test_kinetic_energy_is_quadratic_form_of_mass_matrix(y, params):
    # T = 1/2 u^T M u: the energy function and the mass matrix are generated separately.
    E, T, V = pd.energy(y, params, parts=True)
    M = pd.mass_matrix(y[:3], params)
    assert T == pytest.approx(0.5 * y[3:] @ M @ y[3:], rel=1e-12, abs=1e-12)
    assert E == pytest.approx(T + V, rel=1e-12, abs=1e-12)


@given(states, params_st)
def test_potential_energy_from_positions(y, params):
    # V = g (m1 y_CM1 + m2 y_CM2) + springs, with the mass centres from the positions function.
    pos = pd.positions(y[:3], params)
    _, _, V = pd.energy(y, params, parts=True)
    g1, g2 = y[1], y[2]
    expected = params.g * (params.m1 * pos["CM1"][1] + params.m2 * pos["CM2"][1])
    expected += 0.5 * params.k1 * g1**2 + 0.5 * params.k2 * (g2 - g1) ** 2
    assert V == pytest.approx(expected, rel=1e-12, abs=1e-12)
    # The conventions of the issue: CM1 = A + l1/2 (sin g1, -cos g1), E = B + l2 (sin g2, -cos g2).
    np.testing.assert_allclose(pos["CM1"], [y[0] + params.l1 / 2 * np.sin(g1), -params.l1 / 2 * np.cos(g1)], atol=1e-12)
    np.testing.assert_allclose(pos["P2"] - pos["P1"], [params.l2 * np.sin(g2), -params.l2 * np.cos(g2)], atol=1e-12)


@given(states, params_st, loads_st)
def test_power_is_the_time_derivative_of_energy(y, params, loads):
    # dE/dt by the chain rule with the numerical gradient (central differences)
    # must equal P_loads - P_dampers, the generated power expressions.
    dy = pd.rhs(0.0, y, params, loads)
    h = 1e-6
    dE = (pd.energy(y + h * dy, params) - pd.energy(y - h * dy, params)) / (2 * h)
    P_loads, P_damp = pd.power(0.0, y, params, loads)
    assert P_damp >= 0
    assert dE == pytest.approx(P_loads - P_damp, rel=1e-5, abs=1e-4)


@given(states, params_st)
def test_actuator_matrix_is_the_state_independent_load_map(y, params):
    # f is affine in the loads; for Fk, M1, M2 the map must be the same at every state
    # (inverse dynamics and the tracking controller rely on it), and by the
    # paper's signs it is [[1, 0, 0], [0, -1, 1], [0, 0, -1]] (bar 1 gets -M1 + M2, bar 2 -M2).
    G = pd.model_for(2).actuator_matrix(params)
    np.testing.assert_array_equal(G, [[1, 0, 0], [0, -1, 1], [0, 0, -1]])
    f0 = pd.forcing(0.0, y, params)
    for j, name in enumerate(["Fk", "M1", "M2"]):
        col = pd.forcing(0.0, y, params, pd.Loads(**{name: 1.0})) - f0
        np.testing.assert_allclose(col, G[:, j], atol=1e-9)


def test_scalar_function_names():
    m = pd.model_for(2)
    assert m.scalar_function("mass_matrix")(0.0, 0.0, 0.0, *pd.PAPER.as_tuple())[0] == pytest.approx(5.0)
    with pytest.raises(ValueError, match="name must be one of"):
        m.scalar_function("nope")
