"""Integrating the equations of motion with ``scipy.integrate.solve_ivp``.

Default method and tolerances come from the work-precision comparison in
``benchmarks/work_precision.py`` (also shown in notebook 03): for the free
double pendulum over 20 s, SciPy's defaults (RK45, ``rtol=1e-3``) make the
energy wrong by 14 % to more than 100 % (depending on the start); DOP853 at
``rtol = atol = 1e-10`` keeps the energy drift near 1e-9 of the motion's energy
for about 20k right-hand-side evaluations (0.1-0.3 s per 20 s of chaotic
motion), 4 to 11 times less drift than RK45 at equal work. That is what we use.
"""
from __future__ import annotations

import math

import numpy as np

from .model import numerical_model
from .parameters import PAPER, check_finite_number

__all__ = ["simulate", "IntegrationError", "DEFAULT_METHOD", "DEFAULT_RTOL", "DEFAULT_ATOL"]

DEFAULT_METHOD = "DOP853"
DEFAULT_RTOL = 1e-10
DEFAULT_ATOL = 1e-10

_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")


class IntegrationError(ValueError):
    """The integrator failed or the state stopped being finite."""


def simulate(y0, t_span, params=PAPER, loads=None, *, method=DEFAULT_METHOD,
             rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL, t_eval=None, dense_output=False,
             max_step=math.inf, model=None):
    """Integrate the model from ``y0`` over ``t_span``.

    Parameters
    ----------
    y0 : array_like, shape (2d,) or (2d, N)
        Initial state ``[x, gamma1, gamma2, xdot, gamma1dot, gamma2dot]`` for the
        paper's system, or ``N`` initial states integrated together as one
        system (the right-hand side is evaluated on all of them at once; the
        error control is then over the whole batch).
    t_span : (float, float)
        Start and end time [s], ``t_span[1] > t_span[0]``.
    params : Parameters, optional
        Default: the paper's Table 1.
    loads : Loads, optional
        Applied loads; default none.
    method : str, optional
        A ``solve_ivp`` method; default ``"DOP853"``.
    rtol, atol : float, optional
        Tolerances; default ``1e-10`` both (see the module docstring for why).
    t_eval : array_like, optional
        Times at which to store the solution (default: the solver's steps).
    dense_output : bool, optional
        Keep a continuous solution ``sol(t)``.
    max_step : float, optional
        Largest step the solver may take.
    model : NumericalModel, optional
        Another model (for example :func:`pendulum.numerical_model` with
        ``n = 3``); default the paper's double pendulum.

    Returns
    -------
    OdeResult
        ``solve_ivp``'s result: ``.t``, ``.y`` (shape ``(2d, T)``, or
        ``(2d, N, T)`` for a batch), ``.sol`` (if ``dense_output``), ``.nfev``.

    Raises
    ------
    ValueError
        On a bad argument (naming it and the allowed range).
    IntegrationError
        If the solver fails or the state becomes non-finite.
    """
    model = numerical_model(2) if model is None else model
    y0 = model._state(y0, "y0")
    try:
        t0, t1 = (float(v) for v in t_span)
    except (TypeError, ValueError):
        raise ValueError(f"t_span must be a pair of numbers (t0, t1), got {t_span!r}") from None
    check_finite_number("t_span[0]", t0)
    check_finite_number("t_span[1]", t1)
    if not t1 > t0:
        raise ValueError(f"t_span must have t_span[1] > t_span[0], got {t_span!r}")
    if method not in _METHODS:
        raise ValueError(f"method must be one of {_METHODS}, got {method!r}")
    check_finite_number("rtol", rtol, low=0, strict=True)
    check_finite_number("atol", atol, low=0, strict=True)
    if t_eval is not None:
        t_eval = np.asarray(t_eval, dtype=float)
        if t_eval.ndim != 1 or not np.all(np.isfinite(t_eval)):
            raise ValueError("t_eval must be a 1-D array of finite times")
        if t_eval.size and (t_eval.min() < t0 or t_eval.max() > t1):
            raise ValueError(f"t_eval must lie within t_span = ({t0:g}, {t1:g})")

    from scipy.integrate import solve_ivp  # here, not at import: it costs 0.35 s

    batch = y0.ndim == 2
    if batch:
        fun = model.batch_rhs_function(params, loads, y0.shape[1])
        start = y0.ravel()
    else:
        fun = model.rhs_function(params, loads)
        start = y0
    try:
        sol = solve_ivp(fun, (t0, t1), start, method=method, rtol=rtol, atol=atol,
                        t_eval=t_eval, dense_output=dense_output, max_step=max_step)
    except (OverflowError, ZeroDivisionError) as exc:
        raise IntegrationError(f"the state became non-finite during integration ({exc}); "
                               "check the loads and the initial state") from None
    if sol.status != 0:
        where = f" at t = {sol.t[-1]:.6g} s" if sol.t.size else ""
        raise IntegrationError(f"{method} failed{where}: {sol.message}")
    if not np.all(np.isfinite(sol.y)):
        raise IntegrationError("the state became non-finite during integration; "
                               "check the loads and the initial state")
    if batch:
        sol.y = sol.y.reshape(y0.shape + (-1,))
    return sol
