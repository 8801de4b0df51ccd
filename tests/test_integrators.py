"""The work-precision comparison (pendulum.analysis.integrators)."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import pendulum as pd
from pendulum.analysis import integrators as wp
from pendulum.simulation import DEFAULT_ATOL, DEFAULT_METHOD, DEFAULT_RTOL

SHORT = (0.0, 5.0)


@pytest.mark.parametrize("method", ["RK45", "DOP853", "LSODA"])
def test_counted_evaluations_match_scipys_count_where_scipy_counts_all(method):
    # RK45 and DOP853 need no Jacobian; LSODA's finite-difference Jacobians run
    # in its Fortran code through the same (SciPy-counted) function: for these
    # three, SciPy's nfev is an independent count of the same calls.
    (run,) = wp.work_precision(t_span=SHORT, settings=[wp.Setting(method, 1e-6, 1e-9)])
    sol = solve_ivp(pd.numerical_model(2).rhs_function(pd.PAPER), SHORT, wp.FREE_STATE,
                    method=method, rtol=1e-6, atol=1e-9)
    assert run.nfev == sol.nfev
    assert run.steps == sol.t.size - 1


def test_counted_evaluations_include_radau_jacobians():
    # SciPy's nfev leaves out the 6 evaluations of each finite-difference
    # Jacobian (one per state component): the wrapper must see them.
    (run,) = wp.work_precision(t_span=(0, 2), settings=[wp.Setting("Radau", 1e-4, 1e-7)])
    sol = solve_ivp(pd.numerical_model(2).rhs_function(pd.PAPER), (0, 2), wp.FREE_STATE,
                    method="Radau", rtol=1e-4, atol=1e-7)
    assert run.nfev >= sol.nfev + 6 * sol.njev


def test_drift_shrinks_with_the_tolerance():
    runs = wp.work_precision(t_span=SHORT, settings=[wp.Setting("DOP853", tol, tol) for tol in (1e-4, 1e-7, 1e-10)])
    drifts = [r.drift for r in runs]
    assert drifts[0] > drifts[1] > drifts[2]
    work = [r.nfev for r in runs]
    assert work[0] < work[1] < work[2]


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


def test_bad_input():
    with pytest.raises(ValueError, match="Setting.method"):
        wp.Setting("Euler", 1e-3, 1e-6)
    with pytest.raises(ValueError, match="Setting.rtol"):
        wp.Setting("RK45", 0.0, 1e-6)
    with pytest.raises(ValueError, match="b1 = b2 = 0"):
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
