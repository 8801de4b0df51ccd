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
import time

import numpy as np

from pendulum.model import _model
from pendulum.parameters import (PAPER, LoadValueError, check_choice, check_flag, check_number, check_state,
                         check_time_span, check_times, check_tolerance)

__all__ = ["simulate", "IntegrationError", "DEFAULT_METHOD", "DEFAULT_RTOL", "DEFAULT_ATOL",
           "DEFAULT_TIME_LIMIT"]

DEFAULT_METHOD = "DOP853"
DEFAULT_RTOL = 1e-10
DEFAULT_ATOL = 1e-10
#: Wall-clock budget of one :func:`simulate` call [s]. A whole notebook is kept
#: under 30 s (CONTRIBUTING); the longest of the 976 calls that notebooks 03, 05
#: and 06 make (attraction-map pieces, tracking runs) took 1.5 s on a loaded
#: 2-core machine, and 20 s of chaotic motion at the default tolerances takes
#: 0.1-0.3 s, so even 2000 s of it fits. At 40 times the longest notebook call it
#: is never reached by a legitimate one, and a kernel stuck in a runaway
#: integration answers again within a minute.
DEFAULT_TIME_LIMIT = 60.0

_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")


class IntegrationError(ValueError):
    """The integrator failed or the state stopped being finite."""


def _bounded(solver_class, deadline, time_limit):
    """``solver_class`` that fails once the wall clock passes ``deadline``.

    The check is once a step (``solve_ivp`` calls ``step`` in its loop, a
    public method of every ``OdeSolver``), so the right-hand side itself pays
    nothing. A step has no unbounded inner loop once the right-hand side is
    finite at ``t0`` (checked before): the step-size search only loops forever
    when the first step size is NaN, which a NaN right-hand side at ``t0`` makes.
    """
    if deadline is None:
        return solver_class

    stiff_hint = "" if solver_class.__name__ in ("Radau", "BDF", "LSODA") else \
        ", or try method='Radau' if the motion is stiff"

    def step(self):
        if self.status == "running" and time.perf_counter() > deadline:
            self.status = "failed"
            return (f"stopped at the time limit ({time_limit:g} s of wall clock, after "
                    f"{self.nfev} right-hand-side evaluations); pass a larger time_limit (or None) "
                    f"if so long a run is meant{stiff_hint}")
        return solver_class.step(self)

    return type(solver_class.__name__, (solver_class,), {"step": step})


def _non_finite(message):
    return IntegrationError(f"the state became non-finite during integration ({message}); "
                            "check the loads and the initial state")


def _check_start(fun, t0, start, shape):
    """Raise if the right-hand side is not finite at ``t0``: handed to ``solve_ivp``,
    a NaN there makes its first step size NaN, and its step loop never ends."""
    f0 = np.asarray(fun(t0, start), dtype=float)
    if not np.all(np.isfinite(f0)):
        bad = np.unique(np.nonzero(~np.isfinite(f0.reshape(shape)))[0]).tolist()
        raise IntegrationError(
            f"the right-hand side is not finite at t0 = {t0:g} s (components {bad} of dy/dt): "
            f"the model cannot be evaluated there; check the parameters, the loads and y0 "
            f"(largest |y0| = {np.abs(start).max():.3g})")


def simulate(y0, t_span, params=PAPER, loads=None, *, method=DEFAULT_METHOD,
             rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL, t_eval=None, dense_output=False,
             max_step=math.inf, time_limit=DEFAULT_TIME_LIMIT):
    """Integrate the model from ``y0`` over ``t_span``.

    Parameters
    ----------
    y0 : array_like, shape (2d,) or (2d, N)
        Initial state ``[x, gamma1, ..., gamman, xdot, gamma1dot, ...]``
        (``d = n + 1``, ``n = params.n``), or ``N`` initial states integrated together as one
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
    rtol : float, optional
        Relative tolerance, ``> 0``; default ``1e-10`` (see the module docstring for why).
    atol : float or array_like, shape (2d,), optional
        Absolute tolerance, ``> 0``, or one per state component; default ``1e-10``.
    t_eval : array_like, optional
        Increasing times within ``t_span`` at which to store the solution, at
        least one (default: the solver's steps).
    dense_output : bool, optional
        Keep a continuous solution ``sol(t)``.
    max_step : float, optional
        Largest step the solver may take [s], ``> 0`` (default ``inf``).
    time_limit : float or None, optional
        Wall-clock budget [s], ``> 0``; past it the integration stops with
        :class:`IntegrationError` instead of running on (a kernel that stops
        answering). Default :data:`DEFAULT_TIME_LIMIT`, 60 s: 40 times the
        longest call in the notebooks and twice what a whole notebook may take,
        so no legitimate call reaches it. ``None`` (or ``inf``): no limit.

    Returns
    -------
    OdeResult
        ``solve_ivp``'s result: ``.t``, ``.y`` (shape ``(2d, T)``, or
        ``(2d, N, T)`` for a batch), ``.sol`` (if ``dense_output``), ``.nfev``.

    Raises
    ------
    TypeError
        On an argument of the wrong type (naming it).
    ValueError
        On a bad argument (naming it and the allowed range).
    IntegrationError
        (a ``ValueError``) If the right-hand side is not finite at ``t0``, a
        callable load returns something other than a finite number (naming
        the load and the time), the solver fails, the state becomes
        non-finite or the time limit is reached.
    """
    start_clock = time.perf_counter()
    model = _model(params)  # n bars: from the parameters
    y0 = model._state(y0, "y0")
    if y0.ndim == 2 and y0.shape[1] == 0:
        raise ValueError(f"y0 must hold at least one state: shape ({y0.shape[0]},) or "
                         f"({y0.shape[0]}, N) with N >= 1, got {y0.shape}")
    t0, t1 = check_time_span(t_span)
    method = check_choice("method", method, _METHODS)
    rtol = check_number("rtol", rtol, low=0, strict=True)
    atol = check_tolerance("atol", atol, y0.shape[0])
    if t_eval is not None:
        t_eval = check_times("t_eval", t_eval, t0, t1)
    dense_output = check_flag("dense_output", dense_output)
    max_step = check_number("max_step", max_step, low=0, strict=True, unit="s", finite=False)
    if time_limit is not None:
        time_limit = check_number("time_limit", time_limit, low=0, strict=True, unit="s", finite=False)

    import scipy.integrate  # here, not at import: it costs 0.35 s

    batch = y0.ndim == 2
    if batch:
        fun = model.batch_rhs_function(params, loads, y0.shape[1])
        start = y0.ravel()
        if np.ndim(atol):  # one per component: the same for every state of the batch
            atol = np.repeat(atol, y0.shape[1])
    else:
        fun = model.rhs_function(params, loads)
        start = y0
    deadline = None if time_limit in (None, math.inf) else start_clock + time_limit
    solver = _bounded(getattr(scipy.integrate, method), deadline, time_limit)
    try:
        _check_start(fun, t0, start, y0.shape)
        sol = scipy.integrate.solve_ivp(fun, (t0, t1), start, method=solver, rtol=rtol, atol=atol,
                        t_eval=t_eval, dense_output=dense_output, max_step=max_step)
    except LoadValueError as exc:
        raise IntegrationError(str(exc)) from None
    except (OverflowError, ZeroDivisionError) as exc:
        raise _non_finite(exc) from None
    except ValueError as exc:
        # math.sin(inf) in the generated code: the state overflowed.
        if type(exc) is ValueError and str(exc) == "math domain error":
            raise _non_finite(exc) from None
        raise
    if sol.status != 0:
        where = f" at t = {sol.t[-1]:.6g} s" if sol.t.size else ""
        raise IntegrationError(f"{method} failed{where}: {sol.message}")
    if not np.all(np.isfinite(sol.y)):
        raise IntegrationError("the state became non-finite during integration; "
                               "check the loads and the initial state")
    if batch:
        sol.y = sol.y.reshape(y0.shape + (-1,))
    return sol
