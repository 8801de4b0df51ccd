"""Integrating equations of motion with ``scipy.integrate.solve_ivp``, guarded so that every call ends.

:func:`integrate` integrates any right-hand side ``fun(t, y)`` and guarantees
an answer in bounded time: the right-hand side is checked finite at ``t0``, the
wall-clock cost is estimated from the rate of the first steps (a span that
would take hours fails at once, saying how long), a budget ends any run,
and a load that fails is named. :func:`simulate` integrates the model of
``params`` with it.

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

from pendulum.checks import (ArgumentTypeError, check_choice, check_flag, check_integer, check_number, check_state,
                             check_time_span, check_times, check_tolerance, real_array)
from pendulum.model import model_of
from pendulum.parameters import PAPER, LoadValueError

__all__ = ["integrate", "simulate", "integrate_until", "PiecewiseRun", "IntegrationError", "DEFAULT_METHOD",
           "DEFAULT_RTOL", "DEFAULT_ATOL", "DEFAULT_TIME_LIMIT", "RTOL_RANGE", "ATOL_RANGE", "METHODS"]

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
#: Allowed ``rtol``: SciPy raises anything below ``100 eps`` to that with only a
#: warning (a silent change of what was asked), and above 0.1 the step control
#: accepts errors of the size of the motion itself: no result means anything.
RTOL_RANGE = (100 * np.finfo(float).eps, 0.1)
#: Allowed ``atol`` (per component): the states are in m and rad (and their
#: rates), so an absolute error of more than 1 (a radian, a metre) lets the
#: solver step over the whole motion; below 1e-300 it underflows.
ATOL_RANGE = (1e-300, 1.0)
#: The cost estimate (see :func:`integrate`): taken once this much wall clock
#: has passed (or this fraction of the budget, if later), and fatal when the
#: projected total exceeds the budget this many times over. The rate of the
#: first steps is a rough guide (a motion speeds up or calms down), hence the
#: margin; a legitimate call is never near it (the budget is itself 40 times the
#: longest notebook call).
_ESTIMATE_AFTER = (0.5, 0.02)
_ESTIMATE_MARGIN = 4.0

METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")


class IntegrationError(ValueError):
    """The integrator failed or the state stopped being finite."""


def _seconds(x):
    return f"{x:.3g} s" if x < 3600 else f"{x / 3600:.3g} h" if x < 3.6e6 else f"{x / 3.15576e7:.3g} years"


def _bounded(solver_class, t_span, start_clock, time_limit):
    """``solver_class`` that fails once the wall clock passes the budget, or as soon as
    the rate of its first steps shows that the span cannot be done within it.

    The check is once a step (``solve_ivp`` calls ``step`` in its loop, a
    public method of every ``OdeSolver``), so the right-hand side itself pays
    nothing. A step has no unbounded inner loop once the right-hand side is
    finite at ``t0`` (checked before): the step-size search only loops forever
    when the first step size is NaN, which a NaN right-hand side at ``t0`` makes.
    """
    if time_limit is None or time_limit == math.inf:
        return solver_class
    t0, t1 = t_span
    deadline = start_clock + time_limit
    estimate_after = max(_ESTIMATE_AFTER[0], _ESTIMATE_AFTER[1] * time_limit)
    stiff_hint = "" if solver_class.__name__ in ("Radau", "BDF", "LSODA") else \
        ", or try method='Radau' if the motion is stiff"

    def step(self):
        if self.status == "running":
            now = time.perf_counter()
            if now > deadline:
                self.status = "failed"
                return (f"stopped at the time limit ({time_limit:g} s of wall clock, after "
                        f"{self.nfev} right-hand-side evaluations); pass a larger time_limit (or None) "
                        f"if so long a run is meant{stiff_hint}")
            first = self.__dict__.setdefault("_first_step", (now, self.t))  # the rate, not the start-up
            if now > first[0] + estimate_after and self.t > first[1]:
                projected = (now - first[0]) * (t1 - first[1]) / (self.t - first[1])
                if projected > _ESTIMATE_MARGIN * time_limit:
                    self.status = "failed"
                    return (f"would take about {_seconds(projected)} of wall clock at the rate of its first "
                            f"steps ({self.t - first[1]:.3g} s of the {t1 - t0:.3g} s span in "
                            f"{now - first[0]:.2g} s), past the time limit of {time_limit:g} s; "
                            f"integrate a shorter span, loosen rtol/atol, or pass a larger time_limit "
                            f"(or None){stiff_hint}")
        return solver_class.step(self)

    return type(solver_class.__name__, (solver_class,), {"step": step})


def _non_finite(message):
    return IntegrationError(f"the state became non-finite during integration ({message}); "
                            "check the loads and the initial state")


def _check_start(fun, t0, start, shape):
    """Raise if the right-hand side is not finite at ``t0``: handed to ``solve_ivp``,
    a NaN there makes its first step size NaN, and its step loop never ends."""
    f0 = np.asarray(fun(t0, start), dtype=float)
    if f0.shape != start.shape:
        raise IntegrationError(f"the right-hand side returned shape {f0.shape} at t0 = {t0:g} s, "
                               f"the state has shape {start.shape}")
    if not np.all(np.isfinite(f0)):
        bad = np.unique(np.nonzero(~np.isfinite(f0.reshape(shape)))[0]).tolist()
        raise IntegrationError(
            f"the right-hand side is not finite at t0 = {t0:g} s (components {bad} of dy/dt): "
            f"the model cannot be evaluated there; check the parameters, the loads and y0 "
            f"(largest |y0| = {np.abs(start).max():.3g})")


def _failure(method, sol, fun):
    """The message of a failed ``solve_ivp``, with the size of ``dy/dt`` where it stopped:
    SciPy's "required step size is less than spacing between numbers" means a
    right-hand side too large to follow, and that is what the user can act on."""
    # With t_eval, a failure before its first time leaves sol.t and sol.y as empty lists.
    t, y = np.asarray(sol.t, dtype=float), np.asarray(sol.y, dtype=float)
    where = f" at t = {t[-1]:.6g} s" if t.size else ""
    extra = ""
    if t.size and "step size" in sol.message:
        try:
            rate = float(np.abs(np.asarray(fun(t[-1], y[:, -1]), dtype=float)).max())
        except Exception:  # only a hint: the failure itself is reported either way
            rate = math.nan
        extra = (f"; |dy/dt| reached {rate:.3g} there: a load or a state far beyond the model's "
                 "scale, check the loads and the initial state")
    return IntegrationError(f"{method} failed{where}: {sol.message}{extra}")


def _options(t_span, size, method, rtol, atol, t_eval, dense_output, max_step, time_limit, events):
    """The integration options checked once, each error naming its argument."""
    t0, t1 = check_time_span(t_span)
    opts = {
        "method": check_choice("method", method, METHODS),
        "rtol": check_number("rtol", rtol, low=RTOL_RANGE[0], high=RTOL_RANGE[1]),
        "atol": check_tolerance("atol", atol, size, low=ATOL_RANGE[0], high=ATOL_RANGE[1]),
        "t_eval": None if t_eval is None else check_times("t_eval", t_eval, t0, t1),
        "dense_output": check_flag("dense_output", dense_output),
        "max_step": check_number("max_step", max_step, low=0, strict=True, unit="s", finite=False),
    }
    if time_limit is not None:
        time_limit = check_number("time_limit", time_limit, low=0, strict=True, unit="s", finite=False)
    if events is not None and not (callable(events) or all(map(callable, events))):
        raise ArgumentTypeError(f"events must be a callable or a sequence of callables, got {events!r}")
    opts["events"] = events
    return (t0, t1), time_limit, opts


def _solve(fun, y0, shape, t_span, time_limit, start_clock, opts):
    """``solve_ivp`` on checked arguments, under the guards of :func:`integrate`."""
    import scipy.integrate  # here, not at import: it costs 0.35 s

    method = opts.pop("method")
    solver = _bounded(getattr(scipy.integrate, method), t_span, start_clock, time_limit)
    try:
        _check_start(fun, t_span[0], y0, shape)
        sol = scipy.integrate.solve_ivp(fun, t_span, y0, method=solver, **opts)
    except LoadValueError as exc:
        raise IntegrationError(str(exc)) from None
    except (OverflowError, ZeroDivisionError) as exc:
        raise _non_finite(f"{type(exc).__name__}: {exc}") from None
    except ValueError as exc:
        # math.sin(inf) in the generated code: the state overflowed.
        if type(exc) is ValueError and str(exc) == "math domain error":
            raise _non_finite(exc) from None
        raise
    if sol.status == -1:
        raise _failure(method, sol, fun)
    if not np.all(np.isfinite(sol.y)):
        raise IntegrationError("the state became non-finite during integration; "
                               "check the loads and the initial state")
    return sol


def integrate(fun, y0, t_span, *, method=DEFAULT_METHOD, rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL, t_eval=None,
              dense_output=False, max_step=math.inf, time_limit=DEFAULT_TIME_LIMIT, events=None):
    """Integrate ``dy/dt = fun(t, y)`` from ``y0`` over ``t_span``, ending in bounded time.

    The guarded core of :func:`simulate`, for any right-hand side (a
    derived symbolic system, an augmented state).

    Parameters
    ----------
    fun : callable
        ``fun(t, y) -> array_like`` of the shape of ``y``.
    y0 : array_like, shape (N,)
        Initial state, finite.
    t_span : (float, float)
        Start and end time [s], ``t_span[1] > t_span[0]``.
    method : str, optional
        A ``solve_ivp`` method; default ``"DOP853"``.
    rtol : float, optional
        Relative tolerance, in :data:`RTOL_RANGE`; default ``1e-10``.
    atol : float or array_like, shape (N,), optional
        Absolute tolerance, in :data:`ATOL_RANGE`, or one per component; default ``1e-10``.
    t_eval : array_like, optional
        Increasing times within ``t_span`` at which to store the solution, at
        least one (default: the solver's steps).
    dense_output : bool, optional
        Keep a continuous solution ``sol(t)``.
    max_step : float, optional
        Largest step the solver may take [s], ``> 0`` (default ``inf``).
    time_limit : float or None, optional
        Wall-clock budget [s], ``> 0``; default :data:`DEFAULT_TIME_LIMIT`
        (60 s). Past it the integration stops with :class:`IntegrationError`;
        and once the first steps show that the span would take more than four
        times the budget at their rate, it stops then, with that estimate.
        ``None`` (or ``inf``): no limit.
    events : callable or sequence of callables, optional
        As for ``solve_ivp``.

    Returns
    -------
    OdeResult
        ``solve_ivp``'s result: ``.t``, ``.y`` (shape ``(N, T)``), ``.sol``
        (if ``dense_output``), ``.nfev``, ``.t_events`` (with ``events``).

    Raises
    ------
    TypeError
        On an argument of the wrong type (naming it).
    ValueError
        On a bad argument (naming it and the allowed range).
    IntegrationError
        (a ``ValueError``) If the right-hand side is not finite at ``t0``, a
        load fails or returns something other than a finite number (naming
        the load and the time), the solver fails, the state becomes
        non-finite, the time limit is reached or would be, by the estimate.
    """
    start_clock = time.perf_counter()
    if not callable(fun):
        raise ArgumentTypeError(f"fun must be a callable fun(t, y), got {fun!r} ({type(fun).__name__})")
    y0 = real_array("y0", y0, "real numbers (a state of shape (N,))")
    if y0.ndim != 1 or y0.size == 0:
        raise ValueError(f"y0 must be a state of shape (N,) with N >= 1, got shape {y0.shape}")
    y0 = check_state("y0", y0, y0.size, batch=False)
    t_span, time_limit, opts = _options(t_span, y0.size, method, rtol, atol, t_eval, dense_output, max_step,
                                        time_limit, events)
    return _solve(fun, y0, y0.shape, t_span, time_limit, start_clock, opts)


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
    method, rtol, atol, t_eval, dense_output, max_step, time_limit
        As for :func:`integrate` (``atol`` may be one per component of a state).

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
        (a ``ValueError``) As for :func:`integrate`.
    """
    start_clock = time.perf_counter()
    model = model_of(params)  # n bars: from the parameters
    y0 = model.checked_state(y0, "y0")
    if y0.ndim == 2 and y0.shape[1] == 0:
        raise ValueError(f"y0 must hold at least one state: shape ({y0.shape[0]},) or "
                         f"({y0.shape[0]}, N) with N >= 1, got {y0.shape}")
    t_span, time_limit, opts = _options(t_span, y0.shape[0], method, rtol, atol, t_eval, dense_output, max_step,
                                        time_limit, None)
    if y0.ndim == 1:
        return _solve(model.rhs_function(params, loads), y0, y0.shape, t_span, time_limit, start_clock, opts)
    if np.ndim(opts["atol"]):  # one per component: the same for every state of the batch
        opts["atol"] = np.repeat(opts["atol"], y0.shape[1])
    sol = _solve(model.batch_rhs_function(params, loads, y0.shape[1]), y0.ravel(), y0.shape, t_span, time_limit,
                 start_clock, opts)
    sol.y = sol.y.reshape(y0.shape + (-1,))
    return sol


# -------------------------------------------------------------- piece by piece, until a test holds

class PiecewiseRun:
    """What :func:`integrate_until` returns.

    Attributes
    ----------
    t : ndarray, shape (T,)
        The sample times reached: ``times[0]`` up to the end of the last piece integrated.
    y : ndarray, shape (2d, T), or None
        One initial state: the states at ``t``. A batch: ``None`` (its samples are
        seen by ``stop`` only; keeping them all could take much memory).
    final : ndarray, shape (2d,) or (2d, N)
        Each run's state at the end of its last piece.
    stopped : bool or ndarray of bool, shape (N,)
        Whether ``stop`` ended the run (``False``: it reached ``times[-1]``, or failed).
    nfev : int
        Right-hand-side evaluations, over all pieces.
    failure : str or None
        With ``on_error="stop"``, the message of the :class:`IntegrationError` that
        ended the integration; else ``None``.
    """

    def __init__(self, t, y, final, stopped, nfev, failure):
        self.t, self.y, self.final, self.stopped, self.nfev, self.failure = t, y, final, stopped, nfev, failure


def _stop_verdict(value, n):
    """The answer of ``stop``: a bool (``n is None``) or a bool array of shape ``(n,)``."""
    shape = () if n is None else (n,)
    verdict = np.asarray(value)
    if verdict.dtype != bool:
        raise ArgumentTypeError(f"stop must return {'True or False' if n is None else 'booleans'}, "
                                f"got {value!r} ({type(value).__name__})")
    if verdict.shape != shape:
        raise ValueError(f"stop must return one boolean per running state, shape {shape}, "
                         f"got shape {verdict.shape}")
    return verdict


def integrate_until(y0, times, params=PAPER, loads=None, *, stop, pieces, on_error="raise",
                    method=DEFAULT_METHOD, rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL,
                    time_limit=DEFAULT_TIME_LIMIT):
    """Integrate piece by piece over the sample times ``times`` until ``stop`` says a run is over.

    Each piece is one :func:`simulate` call from one sample time to a later one,
    sampled at every time of ``times`` in between (both ends included), started
    from the state sampled at the end of the piece before. After each piece
    ``stop`` sees its samples; a run it ends (a state that left a region, a bar
    that fell) is integrated no further, so a runaway costs one piece, not the
    rest of the span, and in a batch it no longer forces small steps on the others.
    Every piece advances by at least one sample, so there are at most
    ``len(times) - 1`` of them, and ``time_limit`` bounds the whole call.

    Parameters
    ----------
    y0 : array_like, shape (2d,) or (2d, N)
        The state at ``times[0]``, or ``N`` of them integrated together as one
        batch (see :func:`simulate`).
    times : array_like, shape (T,)
        Strictly increasing sample times [s], ``T >= 2``: the runs start at
        ``times[0]`` and end at ``times[-1]`` at the latest.
    params : Parameters, optional
        As for :func:`simulate`.
    loads : Loads, optional
        As for :func:`simulate`.
    stop : callable
        One state: ``stop(t, y) -> bool``, with the piece's sample times ``t``,
        shape ``(S,)``, and states ``y``, shape ``(2d, S)``; ``True`` ends the run
        after this piece. A batch: ``stop(t, y, index) -> ndarray of bool, shape
        (n,)``, with the ``n`` runs still going, ``y`` of shape ``(2d, n, S)``,
        and their columns ``index`` in ``y0``; the runs marked ``True`` end.
    pieces : sequence of int
        How many sampling intervals of ``times`` each piece spans, ``>= 1``, in
        turn; the last is repeated, and the final piece ends at ``times[-1]``
        (shorter if need be). After a piece in which a run of a batch ended,
        the sequence starts again from its first entry.
    on_error : {"raise", "stop"}, optional
        On an :class:`IntegrationError` in a piece: raise it (default), or end
        the integration there and return the samples before that piece, with
        the message in ``failure``.
    method, rtol, atol
        As for :func:`simulate`, for every piece.
    time_limit : float or None, optional
        Wall-clock budget of the whole call [s], ``> 0``: each piece gets what
        is left of it. Default :data:`DEFAULT_TIME_LIMIT`; ``None`` (or ``inf``):
        no limit.

    Returns
    -------
    PiecewiseRun

    Raises
    ------
    TypeError
        If ``stop`` is not callable or returns something other than booleans,
        or ``pieces`` holds something other than integers (naming it).
    ValueError
        On a bad ``times``, ``pieces``, ``on_error`` or ``time_limit``, a
        ``stop`` answer of the wrong shape, or any argument :func:`simulate`
        rejects (naming it).
    IntegrationError
        (a ``ValueError``) With ``on_error="raise"``, as for :func:`simulate`,
        and when the time limit is reached.
    """
    start_clock = time.perf_counter()
    times = check_times("times", times, -math.inf, math.inf)
    if times.size < 2:
        raise ValueError(f"times must hold at least two times (the start and the end), got {times.size}")
    if not callable(stop):
        raise ArgumentTypeError(f"stop must be a callable stop(t, y) (stop(t, y, index) for a batch), "
                                f"got {stop!r} ({type(stop).__name__})")
    if isinstance(pieces, (str, bytes)) or not hasattr(pieces, "__len__"):
        raise ArgumentTypeError(f"pieces must be a sequence of integers >= 1, got {pieces!r}")
    pieces = [check_integer(f"pieces[{k}]", p, low=1) for k, p in enumerate(pieces)]
    if not pieces:
        raise ValueError("pieces must hold at least one number of sampling intervals")
    on_error = check_choice("on_error", on_error, ("raise", "stop"))
    if time_limit is not None:
        time_limit = check_number("time_limit", time_limit, low=0, strict=True, unit="s", finite=False)
    deadline = None if time_limit in (None, math.inf) else start_clock + time_limit
    options = {"method": method, "rtol": rtol, "atol": atol}
    final = real_array("y0", y0, "a state (finite real numbers)").copy()
    if final.ndim not in (1, 2):
        raise ValueError(f"y0 must have shape (2d,) or (2d, N), got {final.shape}")
    batch = final.ndim == 2
    running = np.arange(final.shape[1]) if batch else None
    stopped = np.zeros(final.shape[1], dtype=bool) if batch else False
    samples = None if batch else [final[:, None]]
    i, k, last, nfev, failure = 0, 0, times.size - 1, 0, None

    def out_of_time():
        return IntegrationError(f"stopped at the time limit ({time_limit:g} s of wall clock) after "
                                f"t = {times[i]:g} s and {nfev} right-hand-side evaluations; pass a larger "
                                "time_limit (or None) if so long a run is meant")

    while i < last:  # each piece ends at a later sample: at most last pieces
        j = min(i + pieces[min(k, len(pieces) - 1)], last)
        left = None if deadline is None else deadline - time.perf_counter()
        try:
            if left is not None and left <= 0:
                raise out_of_time()
            sol = simulate(final[:, running] if batch else final, (times[i], times[j]), params, loads,
                           t_eval=times[i: j + 1], time_limit=left, **options)
        except IntegrationError as exc:
            if deadline is not None and time.perf_counter() >= deadline:
                exc = out_of_time()  # simulate's message would name what was left, not the budget
            if on_error == "raise":
                raise exc from None
            failure = str(exc)
            break
        nfev += sol.nfev
        i = j
        if batch:
            done = _stop_verdict(stop(sol.t, sol.y, running.copy()), running.size)
            final[:, running] = sol.y[:, :, -1]
            stopped[running[done]] = True
            running = running[~done]
            k = 0 if done.any() else k + 1
            if running.size == 0:
                break
        else:
            stopped = bool(_stop_verdict(stop(sol.t, sol.y), None))
            final = sol.y[:, -1]
            samples.append(sol.y[:, 1:])
            k += 1
            if stopped:
                break
    y = None if batch else np.concatenate(samples, axis=1)
    return PiecewiseRun(times[: i + 1], y, final, stopped, nfev, failure)

