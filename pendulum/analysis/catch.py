"""The catch rate of a swing-up: the share of randomly perturbed plants its controller brings to rest upright.

Robotics benchmarks report a controller by the fraction of random trials it
wins. Here a trial is a plant that differs from the plan's model the way a lab's
does: each bar's mass off by up to ``mass_error`` and its length by up to
``length_error`` (uniform), gravity between the plan's and ``g_plant`` (a plan
for Table 1's printed 9.98 run where g = 9.81), the cart starting up to
``offset`` from the plan's start, and a random force of ``noise_rms`` on the
cart during the swing. A trial is caught when, from ``duration + settle`` on,
every angle is within ``1e-2`` rad of upright and every speed below ``1e-2``,
with the cart within the rail all along (the controller's force is clipped at
the limit, the actuator's saturation).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pendulum.analysis.tracking import random_force
from pendulum.checks import ArgumentTypeError, check_integer, check_number
from pendulum.parameters import Loads
from pendulum.simulation import IntegrationError, simulate

__all__ = ["Trial", "perturbed_trials", "run_trial", "catch_rate", "wilson_interval"]


@dataclass(frozen=True)
class Trial:
    """One perturbed plant and start, and how the controller did (``settle`` [s] after ``duration``:
    the first time from which it stays within the tolerances; ``inf`` if never)."""

    params: object
    y0: np.ndarray
    seed: int
    caught: bool = False
    settle: float = np.inf
    x_max: float = np.nan


def perturbed_trials(params, count, *, seed=0, mass_error=0.08, length_error=0.02, g_plant=9.81,
                     offset=0.3):
    """``count`` random plants and starts around ``params`` (see the module's docstring)."""
    count = check_integer("count", count, low=1)
    mass_error = check_number("mass_error", mass_error, low=0, high=0.5)
    length_error = check_number("length_error", length_error, low=0, high=0.5)
    g_plant = check_number("g_plant", g_plant, low=0, strict=True)
    offset = check_number("offset", offset, low=0)
    rng = np.random.default_rng(seed)
    n = params.n
    out = []
    for k in range(count):
        m = [v * (1 + rng.uniform(-mass_error, mass_error)) for v in params.m]
        l = [v * (1 + rng.uniform(-length_error, length_error)) for v in params.l]
        g = rng.uniform(min(params.g, g_plant), max(params.g, g_plant))
        y0 = np.zeros(2 * n + 2)
        y0[0] = rng.uniform(-offset, offset)
        out.append(Trial(params.replace(g=g, m=m, l=l), y0, int(seed * 100003 + k)))
    return out


class _Diverged(FloatingPointError):
    """The integrator handed the controller a non-finite state: the plant ran away (not caught)."""


def _force(value):
    """``value`` as a float if it is one real number (a 0-d array too), else ``None``."""
    if isinstance(value, np.ndarray) and value.shape == () and value.dtype.kind in "iuf":
        value = value[()]
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        return None
    return float(value)


def run_trial(plan, trial, controller, *, noise_rms=2.0, settle=5.0, horizon=8.0, tol=1e-2, index=0):
    """Simulate one trial (the package's model) to ``duration + horizon``; the trial with its verdict.

    A plant that runs away (the integration fails) is a trial not caught. A controller
    that raises, or returns anything but one finite real number, is a bug, not a miss:
    ``ValueError`` (it raised, or returned NaN or inf) or ``TypeError`` (not a number),
    naming trial ``index`` and what the controller did.
    """
    T = plan.duration
    push = random_force(seed=trial.seed, rms=noise_rms)
    bug = []

    def Fk(t, y):
        if not np.all(np.isfinite(y)):
            raise _Diverged("the state is not finite")
        where = f"controller in trial {index} (seed {trial.seed}) at t = {t:.4g} s"
        try:
            out = controller(t, y)
        except Exception as exc:  # the student's bug, reported after the solver has stopped
            bug.append(ValueError(f"the {where} raised {type(exc).__name__}: {exc}"))
            raise
        f = _force(out)
        if f is None:
            bug.append(ArgumentTypeError(f"the {where} returned {out!r} ({type(out).__name__}); "
                                         f"it must return the cart force Fk [N], one real number"))
        elif not np.isfinite(f):
            bug.append(ValueError(f"the {where} returned {f!r}; it must return a finite force Fk [N]"))
        if bug:
            raise bug[-1]
        return f + (push(t, y) if t <= T else 0.0)

    t = np.linspace(0.0, T + horizon, int(50 * (T + horizon)) + 1)
    try:
        sol = simulate(trial.y0, (0.0, t[-1]), trial.params, Loads(Fk=Fk), rtol=1e-7, atol=1e-7,
                       t_eval=t)
    except IntegrationError:
        if bug:
            raise bug[0] from None
        return Trial(trial.params, trial.y0, trial.seed, False, np.inf, np.nan)
    Y = sol.y
    n = trial.params.n
    bad = (np.abs(Y[1:n + 1] - np.pi).max(axis=0) > tol) | (np.abs(Y[n + 1:]).max(axis=0) > tol)
    x_max = float(np.abs(Y[0]).max())
    last_bad = t[bad].max() if bad.any() else 0.0
    settle_time = last_bad - T if last_bad < t[-1] else np.inf
    caught = bool(settle_time <= settle and x_max <= plan.rail)
    return Trial(trial.params, trial.y0, trial.seed, caught, float(max(settle_time, 0.0)), x_max)


def catch_rate(plan, count=100, *, seed=0, controller=None, **perturbation):
    """``(rate, trials)``: the share of ``count`` random trials caught, and each trial's verdict.

    Parameters
    ----------
    plan : SwingUp
        From :func:`~pendulum.analysis.swingup.swing_up` or
        :func:`~pendulum.analysis.stored_plans.stored_plan`.
    count : int
        Trials, ``>= 1``.
    seed : int
        Seed of the perturbations (:func:`perturbed_trials`).
    controller : callable, optional
        ``(t, y) -> Fk`` [N]; default ``plan.controller()``.
    **perturbation
        ``noise_rms`` [N] and the keywords of :func:`perturbed_trials`.

    Raises
    ------
    TypeError
        If ``plan`` is not a plan or ``controller`` not callable; if the controller
        returns anything but a number (naming the trial).
    ValueError
        If the controller raises or returns NaN or inf, naming the trial and the error.
    """
    from pendulum.analysis.swingup import SwingUp

    if not isinstance(plan, SwingUp):
        raise ArgumentTypeError(f"plan must be a SwingUp (from pendulum.swing_up or stored_plan), "
                                f"got {type(plan).__name__}")
    if controller is not None and not callable(controller):
        raise ArgumentTypeError(f"controller must be a callable (t, y) -> Fk, got {type(controller).__name__}")
    ctl = plan.controller() if controller is None else controller
    noise = check_number("noise_rms", perturbation.pop("noise_rms", 2.0), low=0, unit="N")
    trials = [run_trial(plan, tr, ctl, noise_rms=noise, index=k)
              for k, tr in enumerate(perturbed_trials(plan.params, count, seed=seed, **perturbation))]
    return sum(tr.caught for tr in trials) / len(trials), trials


def wilson_interval(successes, trials, confidence=0.95):
    """The Wilson score interval ``(low, high)`` of a success probability from ``successes`` of ``trials``.

    ``(p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n)`` with ``p = successes / trials`` and
    ``z`` the normal quantile of ``(1 + confidence) / 2`` (Wilson, 1927). Unlike ``p -+ z sqrt(p(1-p)/n)``
    it stays inside [0, 1] and does not shrink to a point when every trial succeeds: 100 of 100
    gives about 0.963 to 1.

    Parameters
    ----------
    successes, trials : int
        ``0 <= successes <= trials``, ``trials >= 1``.
    confidence : float
        In (0, 1).
    """
    from statistics import NormalDist

    trials = check_integer("trials", trials, low=1)
    successes = check_integer("successes", successes, low=0, high=trials)
    confidence = check_number("confidence", confidence, low=0, high=1, strict=True)
    if confidence >= 1:
        raise ValueError(f"confidence must be in (0, 1), got {confidence!r}")
    z = NormalDist().inv_cdf((1 + confidence) / 2)
    p = successes / trials
    centre = (p + z * z / (2 * trials)) / (1 + z * z / trials)
    half = z / (1 + z * z / trials) * (p * (1 - p) / trials + z * z / (4 * trials * trials)) ** 0.5
    return max(0.0, centre - half), min(1.0, centre + half)
