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
from pendulum.checks import check_integer, check_number
from pendulum.parameters import Loads
from pendulum.simulation import IntegrationError, simulate

__all__ = ["Trial", "perturbed_trials", "run_trial", "catch_rate"]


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


def run_trial(plan, trial, controller, *, noise_rms=2.0, settle=5.0, horizon=8.0, tol=1e-2):
    """Simulate one trial (the package's model) to ``duration + horizon``; the trial with its verdict."""
    T = plan.duration
    push = random_force(seed=trial.seed, rms=noise_rms)
    Fk = lambda t, y: controller(t, y) + (push(t, y) if t <= T else 0.0)
    t = np.linspace(0.0, T + horizon, int(50 * (T + horizon)) + 1)
    try:
        sol = simulate(trial.y0, (0.0, t[-1]), trial.params, Loads(Fk=Fk), rtol=1e-7, atol=1e-7,
                       t_eval=t)
    except IntegrationError:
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
    """``(rate, trials)``: the share of ``count`` random trials caught, and each trial's verdict."""
    ctl = plan.controller() if controller is None else controller
    noise = perturbation.pop("noise_rms", 2.0)
    trials = [run_trial(plan, tr, ctl, noise_rms=noise)
              for tr in perturbed_trials(plan.params, count, seed=seed, **perturbation)]
    return sum(tr.caught for tr in trials) / len(trials), trials
