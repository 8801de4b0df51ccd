"""Energy bookkeeping E(t) - E(0) = W(t) - D(t) along simulated motions, and the work-precision
comparison of integrators by their energy drift (pendulum.analysis.energy)."""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

import pendulum as pd
from pendulum.analysis import energy as wp
from pendulum.analysis.energy import energy_balance
from pendulum.simulation import DEFAULT_ATOL, DEFAULT_METHOD, DEFAULT_RTOL
from pendulum.analysis.printed_loads import paper_eq21_loads

ALL_PARAMS = pd.PAPER.replace(b1=5, b2=5, k1=40, k2=20)
ALL_LOADS = pd.Loads(M1=-15, M2=15, Me=15, Fex=10, Fey=-30)
UP = [1.0, np.pi, np.pi, 0.0, 0.0, 0.0]
SHORT = (0.0, 5.0)


def _augmented(y0, t_end, params, loads):
    """The other way to get the integrals: integrate W and D with the state."""
    def f(t, z):
        y = z[:6]
        P_loads, P_damp = pd.power(t, y, params, loads)
        return np.concatenate([pd.rhs(t, y, params, loads), [P_loads, P_damp]])

    sol = solve_ivp(f, (0, t_end), np.concatenate([y0, [0.0, 0.0]]), method="DOP853",
                    rtol=1e-11, atol=1e-11)
    return sol.y[6:, -1]


@pytest.mark.parametrize("case", ["damped", "all", "all-paper-eq21", "time-dependent"])
def test_quadrature_matches_augmented_state_integration(case):
    y0 = np.array(UP)
    if case == "damped":
        params, loads, y0 = pd.PAPER.replace(b1=0.7, b2=0.7), None, np.array([0, 2.8, 3.1, 0, 0, 0.0])
    elif case == "all":
        params, loads = ALL_PARAMS, ALL_LOADS
    elif case == "all-paper-eq21":
        params, loads = ALL_PARAMS, paper_eq21_loads(ALL_LOADS, ALL_PARAMS)
    else:
        params = pd.PAPER.replace(b1=0.3, b2=0.2, k1=2.0)
        loads = pd.Loads(Fk=lambda t, y: 3 * np.sin(2 * t), M1=lambda t, y: np.cos(t) + 0.2 * y[4])
        y0 = np.array([0, 0.5, -0.3, 0, 0, 0.0])
    t_end = 4.0
    sol = pd.simulate(y0, (0, t_end), params, loads, dense_output=True)
    b = energy_balance(sol, params, loads)
    W, D = _augmented(y0, t_end, params, loads)
    # Both are integrals of the same power along (two integrations of) the same
    # motion at tolerance 1e-10: they agree to about that, relative to the scale.
    assert abs(b.work[-1] - W) < 1e-8 * b.scale
    assert abs(b.dissipated[-1] - D) < 1e-8 * b.scale
    assert b.relative_residual < 1e-9


def test_work_of_a_constant_cart_force_is_force_times_displacement():
    # P_loads = Fk xdot for a force on the cart alone, so W(t) = Fk (x(t) - x(0))
    # exactly: checks the quadrature against the fundamental theorem of calculus.
    params = pd.PAPER.replace(b1=0.4, b2=0.4)
    loads = pd.Loads(Fk=2.5)
    sol = pd.simulate([0, 1.0, -0.5, 0, 0, 0], (0, 6), params, loads, dense_output=True)
    b = energy_balance(sol, params, loads)
    x = sol.sol(b.t)[0]
    np.testing.assert_allclose(b.work, 2.5 * (x - x[0]), rtol=0, atol=1e-9)


def test_free_motion_conserves_energy_and_loses_nothing():
    sol = pd.simulate([0, 2.0, 1.0, 0, 0, 0], (0, 10), dense_output=True)
    b = energy_balance(sol)
    assert np.all(b.work == 0) and np.all(b.dissipated == 0)
    # Conservation law: the residual is the energy drift, ~1e-9 of the motion's
    # kinetic energy at the default tolerance 1e-10.
    assert b.relative_residual < 1e-8
    assert b.scale == pytest.approx(b.T.max())


def test_damped_energy_never_increases():
    params = pd.PAPER.replace(b1=0.7, b2=0.7)
    sol = pd.simulate([1, np.pi - 0.2, np.pi, 0, 0, 0], (0, 20), params, dense_output=True)
    b = energy_balance(sol, params)
    # dE/dt = -P_dampers <= 0; allow the integrator's tolerance per step.
    assert np.all(np.diff(b.E) <= 1e-9 * b.scale)
    assert np.all(np.diff(b.dissipated) >= 0)
    np.testing.assert_allclose(b.E[0] - b.E, b.dissipated, rtol=0, atol=1e-8 * b.scale)


@settings(max_examples=15, deadline=None)
@given(st.floats(0, 3), st.floats(0, 3), st.floats(0, 10), st.floats(-5, 5), st.floats(-5, 5),
       st.floats(-5, 5), st.floats(-5, 5))
def test_balance_holds_for_any_constant_loads_and_damping(b1, b2, k1, Fk, M2, Fex, Fey):
    params = pd.PAPER.replace(b1=b1, b2=b2, k1=k1)
    loads = pd.Loads(Fk=Fk, M2=M2, Fex=Fex, Fey=Fey)
    sol = pd.simulate([0, 0.7, 2.0, 0.1, -0.5, 1.0], (0, 1.5), params, loads, dense_output=True)
    b = energy_balance(sol, params, loads)
    assert b.relative_residual < 1e-9


def test_more_nodes_do_not_change_the_result():
    # The dense output is smooth on each step: 4 Gauss nodes already integrate
    # it to rounding, so 4 and 12 nodes agree far below the tolerance.
    params, loads = ALL_PARAMS, ALL_LOADS
    sol = pd.simulate(UP, (0, 3), params, loads, dense_output=True)
    b4, b12 = energy_balance(sol, params, loads, nodes=4), energy_balance(sol, params, loads, nodes=12)
    np.testing.assert_allclose(b4.work, b12.work, rtol=0, atol=1e-10 * b12.scale)


def test_energy_balance_bad_input():
    sol = pd.simulate([0, 1.0, 0, 0, 0, 0], (0, 1))
    with pytest.raises(ValueError, match="dense_output"):
        energy_balance(sol)
    sol = pd.simulate([0, 1.0, 0, 0, 0, 0], (0, 1), dense_output=True)
    for nodes in (0, 31, 2.5, True):
        with pytest.raises(ValueError, match="nodes"):
            energy_balance(sol, nodes=nodes)
    batch = pd.simulate(np.array([[0, 1.0, 0, 0, 0, 0]] * 2).T, (0, 1), dense_output=True)
    with pytest.raises(ValueError, match="batch"):
        energy_balance(batch)


# -- Work-precision comparison ------------------------------------------------

@pytest.mark.parametrize("method", ["RK45", "DOP853", "LSODA"])
def test_counted_evaluations_match_scipys_count_where_scipy_counts_all(method):
    # RK45 and DOP853 need no Jacobian; LSODA's finite-difference Jacobians run
    # in its Fortran code through the same (SciPy-counted) function: for these
    # three, SciPy's nfev is an independent count of the same calls.
    (run,) = wp.work_precision(t_span=SHORT, settings=[wp.Setting(method, 1e-6, 1e-9)])
    sol = solve_ivp(pd.model_for(2).rhs_function(pd.PAPER), SHORT, wp.FREE_STATE,
                    method=method, rtol=1e-6, atol=1e-9)
    assert run.nfev == sol.nfev
    assert run.steps == sol.t.size - 1


def test_counted_evaluations_include_radau_jacobians():
    # SciPy's nfev leaves out the 6 evaluations of each finite-difference
    # Jacobian (one per state component): the wrapper must see them.
    (run,) = wp.work_precision(t_span=(0, 2), settings=[wp.Setting("Radau", 1e-4, 1e-7)])
    sol = solve_ivp(pd.model_for(2).rhs_function(pd.PAPER), (0, 2), wp.FREE_STATE,
                    method="Radau", rtol=1e-4, atol=1e-7)
    assert run.nfev >= sol.nfev + 6 * sol.njev


def test_drift_shrinks_with_the_tolerance():
    runs = wp.work_precision(t_span=SHORT, settings=[wp.Setting("DOP853", tol, tol) for tol in (1e-4, 1e-7, 1e-10)])
    drifts = [r.drift for r in runs]
    assert drifts[0] > drifts[1] > drifts[2]
    work = [r.nfev for r in runs]
    assert work[0] < work[1] < work[2]


@pytest.mark.portable  # 20 s of a motion that amplifies rounding: its drift changes between computers
def test_scipy_defaults_lose_the_energy_and_the_package_default_keeps_it():
    # Energy is a constant of motion here (no dampers, no loads): the drift
    # is the integrator's error. SciPy's defaults (like MATLAB ode45's) lose
    # percents of it over 20 s; the package default keeps it below 1e-8.
    loose, ours = wp.work_precision(settings=[wp.Setting("RK45", 1e-3, 1e-6),
                                              wp.Setting(DEFAULT_METHOD, DEFAULT_RTOL, DEFAULT_ATOL)])
    assert loose.drift > 10 * 1e-3   # ten times its rtol: a step tolerance does not bound the global error
    assert ours.drift < 1e-8          # simulation.py: "near 1e-9 of the motion's energy" at the default
    assert ours.final_drift <= ours.drift


def test_drift_is_measured_against_the_energy_above_rest():
    # A direct integration of the same motion gives the same number.
    (run,) = wp.work_precision(t_span=SHORT, settings=[wp.Setting("RK45", 1e-5, 1e-8)])
    sol = pd.simulate(wp.FREE_STATE, SHORT, method="RK45", rtol=1e-5, atol=1e-8)
    E = pd.energy(sol.y)
    rest = pd.energy(np.zeros(6))
    assert run.drift == pytest.approx(np.max(np.abs(E - E[0])) / (E[0] - rest), rel=1e-12)


def test_package_default_is_in_the_notebook_comparison():
    # Notebook 03 rings the default in the plot and its table: it must be one of the runs.
    assert any((s.method, s.rtol, s.atol) == (DEFAULT_METHOD, DEFAULT_RTOL, DEFAULT_ATOL)
               for s in wp.DEFAULT_SETTINGS)


def test_table_has_a_row_per_run():
    runs = wp.work_precision(t_span=(0, 1), settings=wp.DEFAULT_SETTINGS[:2])
    lines = wp.runs_table(runs).splitlines()
    assert len(lines) == 2 + len(runs)
    assert lines[2].startswith(runs[0].setting.label)
    assert "ms" in wp.runs_table(runs, times=True)


def test_work_precision_bad_input():
    with pytest.raises(ValueError, match="Setting.method"):
        wp.Setting("Euler", 1e-3, 1e-6)
    with pytest.raises(ValueError, match="Setting.rtol"):
        wp.Setting("RK45", 0.0, 1e-6)
    with pytest.raises(ValueError, match=r"every damper b_i = 0 required, got b = \(0.1, 0.0\)"):
        wp.work_precision(params=pd.PAPER.replace(b1=0.1))
    with pytest.raises(ValueError, match="energy above rest"):
        wp.work_precision(y0=np.zeros(6))
    with pytest.raises(ValueError, match="repeats"):
        wp.work_precision(repeats=0)
    with pytest.raises(ValueError, match="t_span"):
        wp.work_precision(t_span=(1.0, 1.0))
    with pytest.raises(ValueError, match="settings"):
        wp.work_precision(settings=[("RK45", 1e-3, 1e-6)])
    with pytest.raises(ValueError, match="y0"):
        wp.work_precision(y0=[0.0, math.pi])


def test_energy_balance_for_three_bars_with_every_load():
    # The balance E - E(0) = W - D is a conservation law for any n: three bars with springs,
    # dampers on every joint and a callable cart force, an end-effector force and a motor.
    p = pd.paper_bars(3).replace(k=(5.0, 3.0, 1.0), b=(0.5, 0.3, 0.2))
    loads = pd.Loads(Fk=lambda t, y: math.sin(2 * t), M=(0.0, 0.4, 0.0), Me=0.2, Fex=1.0, Fey=-0.5)
    sol = pd.simulate(pd.upright(3) + 0.1, (0.0, 3.0), p, loads, dense_output=True)
    bal = energy_balance(sol, p, loads)
    assert bal.dissipated[-1] > 0 and abs(bal.work[-1]) > 0
    assert bal.relative_residual < 1e-7
