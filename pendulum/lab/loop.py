"""The sampled loop: a controller reading the rig's encoders, its volts held and delayed, on the nonlinear model.

:func:`closed_loop` runs many trials at once (one column of a batch each), every
trial with its own bars, motor and cart friction, so a catch rate over parameter
errors costs about as much as one run. Between samples the voltage is held; the
cart force ``gain V - (damping + friction) xdot`` follows the cart's speed, so the
model (the package's own generated equations, :mod:`pendulum.model`) is integrated
by classical Runge-Kutta with ``substeps`` fixed steps a sample: the inputs jump at
every sample, which an adaptive solver would have to find again each time.

:func:`balanced` is the verdict of notebook 10 and its tests; :func:`catch_rate`
the share of randomly perturbed plants caught, with its 95 % (Wilson) interval.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from pendulum.checks import ArgumentTypeError, check_integer, check_number, real_array
from pendulum.lab.rig import Motor, Rig, encoder_counts
from pendulum.model import model_for, upright
from pendulum.parameters import Parameters

__all__ = ["LoopResult", "closed_loop", "balanced", "catch_rate", "CatchRate", "wilson_interval",
           "perturbed_trials", "tilted_starts", "BALANCE", "MAX_STEP"]

#: The verdict's thresholds (issue 31): over the last ``window`` seconds every angle within
#: ``angle`` of upright [rad], the cart within ``cart`` of the centre [m], its speed under
#: ``speed`` [m/s]; and the cart never past the rail.
BALANCE = {"window": 1.0, "angle": 0.01, "cart": 0.05, "speed": 0.1}

#: The longest Runge-Kutta step of :func:`closed_loop` by default [s]: a fifth of the fastest open-loop
#: time constant of the presets (TEACHING_RIG: about 1/40 s), where RK4 is accurate to well under a count.
MAX_STEP = 0.005

# A trial is given up once a bar is this far from upright [rad] (it has fallen) or the cart
# has left the rail; its state is then frozen, so a fallen trial cannot overflow the batch.
_FALLEN = 1.0


class LoopResult(NamedTuple):
    """What :func:`closed_loop` returns (``N`` trials, ``K`` samples)."""

    #: Sample times [s], shape ``(K + 1,)``.
    t: np.ndarray
    #: The state at each sample, shape ``(2d, N, K + 1)``.
    y: np.ndarray
    #: The voltage applied during each sample [V], shape ``(N, K)``.
    volts: np.ndarray
    #: Whether a trial left the rail or fell (and was frozen), shape ``(N,)``.
    lost: np.ndarray


def _per_trial(name, values, kind, size):
    if isinstance(values, kind):
        return [values] * size
    values = list(values)
    if len(values) != size or not all(isinstance(v, kind) for v in values):
        raise ValueError(f"{name} must be one {kind.__name__} or {size} of them (one per trial)")
    return values


def closed_loop(controller, rig, y0, duration, *, params=None, motor=None, friction=0.0, substeps=None):
    """Run ``controller`` on the rig's nonlinear model, through its encoders, hold and delay.

    At each sample ``k`` (``t = k T``) the encoders read the state
    (:func:`~pendulum.lab.encoder_counts`), the controller returns a voltage, and the
    voltage computed at sample ``k - delay_samples`` is applied until sample ``k + 1``.

    Parameters
    ----------
    controller : DigitalController or an object with ``reset()`` and ``step(counts)``
        A :class:`~pendulum.lab.DigitalController` runs every trial at once; anything
        else (the compiled C, :func:`pendulum.lab.export.compile_c`) one trial.
    rig : Rig
        The sensors, timing and limits (and, by default, the true bars and motor).
    y0 : array_like, shape (2d,) or (2d, N)
        Start states (one per trial).
    duration : float
        [s], in ``(0, 600]``.
    params : Parameters or sequence of N Parameters, optional
        The true bars (default ``rig.params``): the plant the controller does not know.
    motor : Motor or sequence of N Motors, optional
        The true motor (default ``rig.motor``).
    friction : float or array_like (N,), optional
        Viscous cart friction [N s/m], in ``[0, 1e4]``, on top of the back-EMF.
    substeps : int, optional
        Runge-Kutta steps per sample, in ``[1, 100]``; default: steps of at most
        :data:`MAX_STEP`.

    Returns
    -------
    LoopResult
    """
    if not isinstance(rig, Rig):
        raise ArgumentTypeError(f"rig must be a pendulum.lab.Rig, got {type(rig).__name__}")
    duration = check_number("duration", duration, low=0.0, high=600.0, strict=True, unit="s")
    if substeps is None:
        substeps = max(1, math.ceil(rig.sample_time / MAX_STEP - 1e-9))
    substeps = check_integer("substeps", substeps, low=1, high=100)
    d = rig.n + 1
    y = real_array("y0", y0)
    if y.ndim == 1:
        y = y[:, None]
    if y.ndim != 2 or y.shape[0] != 2 * d or not np.all(np.isfinite(y)):
        raise ValueError(f"y0 must be finite with shape ({2 * d},) or ({2 * d}, N), got {np.shape(y0)}")
    N = y.shape[1]
    batch = hasattr(controller, "advance")  # the Python controller steps many trials at once; the C one, one
    if not batch and N != 1:
        raise ValueError("a controller without a batch form (the compiled C) runs one trial: y0 of shape (2d,)")
    plist = _per_trial("params", rig.params if params is None else params, Parameters, N)
    if any(p.n != rig.n for p in plist):
        raise ValueError(f"params must describe {rig.n} bars, as the rig")
    mlist = _per_trial("motor", rig.motor if motor is None else motor, Motor, N)
    fr = np.broadcast_to(real_array("friction", friction), (N,)).astype(float)
    if not np.all(np.isfinite(fr)) or fr.min() < 0 or fr.max() > 1e4:
        raise ValueError("friction must be in [0, 1e4] N s/m (one number, or one per trial)")
    p = np.array([q.as_tuple() for q in plist]).T  # (n_params, N): each trial its own bars
    gain = np.array([m.gain for m in mlist])
    damp = np.array([m.damping for m in mlist]) + fr
    acc = model_for(rig.n).code.numpy["accelerations"]
    zeros = np.zeros(N)
    others = (zeros,) * (rig.n + 3)  # M1..Mn, Me, Fex, Fey

    T = rig.sample_time
    K = int(math.ceil(duration / T - 1e-9))
    h = T / substeps
    ys = np.empty((2 * d, N, K + 1))
    volts = np.empty((N, K))
    lost = np.zeros(N, dtype=bool)
    pending = [np.zeros(N)] * rig.delay_samples  # computed, not yet applied: oldest last
    controller.reset()
    w, buf = None, None
    if batch:
        w, buf = controller.memory
        w, buf = w[:, None] * np.ones(N), buf[:, None] * np.ones(N)
    up = upright(rig.n)[:, None]

    def f(state, V):
        F = gain * V - damp * state[d]
        a = acc(*state, F, *others, *p)
        return np.concatenate([state[d:], np.array(np.broadcast_arrays(*a, zeros))[:-1]])

    with np.errstate(all="ignore"):  # a fallen trial may overflow before it is frozen: it is then lost
        _run(K, ys, y, lost, volts, pending, controller, batch, w, buf, rig, f, h, substeps, up, d)
    return LoopResult(np.arange(K + 1) * T, ys, volts, lost)


def _run(K, ys, y, lost, volts, pending, controller, batch, w, buf, rig, f, h, substeps, up, d):
    for k in range(K):
        ys[:, :, k] = y
        counts = encoder_counts(y, rig)
        if batch:
            e = (counts - controller.reference_counts[:, None]) * controller.count_scale[:, None]
            u, w, buf = controller.advance(w, buf, e, k == 0)
        else:
            u = np.array([controller.step(counts[:, 0])])
        if rig.delay_samples:
            pending = [u] + pending
            V = pending.pop()
        else:
            V = u
        V = np.where(lost, 0.0, V)
        volts[:, k] = V
        for _ in range(substeps):
            k1 = f(y, V)
            k2 = f(y + h / 2 * k1, V)
            k3 = f(y + h / 2 * k2, V)
            k4 = f(y + h * k3, V)
            y = np.where(lost, y, y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4))
            lost |= (np.abs(y[0]) > rig.rail) | (np.abs(y[1:d] - up[1:d]) > _FALLEN).any(axis=0)
            lost |= ~np.isfinite(y).all(axis=0)
    ys[:, :, K] = y


def balanced(result, rig):
    """Per trial: balanced by the end (the thresholds of :data:`BALANCE`), never off the rail.

    Returns
    -------
    ndarray of bool, shape (N,)
    """
    d = rig.n + 1
    last = result.t >= result.t[-1] - BALANCE["window"] - 1e-12
    y = result.y[:, :, last]
    angles = np.abs(y[1:d] - math.pi).max(axis=(0, 2)) < BALANCE["angle"]
    cart = np.abs(y[0]).max(axis=1) < BALANCE["cart"]
    speed = np.abs(y[d]).max(axis=1) < BALANCE["speed"]
    on_rail = np.abs(result.y[0]).max(axis=1) <= rig.rail
    return angles & cart & speed & on_rail & ~result.lost


def wilson_interval(successes, trials, z=1.959963984540054):
    """The Wilson score interval of a binomial proportion (95 % by default): ``(low, high)``."""
    trials = check_integer("trials", trials, low=1)
    successes = check_integer("successes", successes, low=0, high=trials)
    phat = successes / trials
    centre = (phat + z * z / (2 * trials)) / (1 + z * z / trials)
    half = z * math.sqrt(phat * (1 - phat) / trials + z * z / (4 * trials * trials)) / (1 + z * z / trials)
    # At 0 or all successes one end is exactly 0 or 1; rounding must not move it.
    low = 0.0 if successes == 0 else max(0.0, centre - half)
    high = 1.0 if successes == trials else min(1.0, centre + half)
    return low, high


def tilted_starts(rig, trials, rng, tilt=(2.0, 3.0)):
    """Start states: every bar tilted by ``tilt`` degrees (uniform in the range, random sign), at rest."""
    y = np.repeat(upright(rig.n)[:, None], trials, axis=1)
    size = rng.uniform(*tilt, size=(rig.n, trials)) * rng.choice([-1.0, 1.0], size=(rig.n, trials))
    y[1:rig.n + 1] += np.radians(size)
    return y


def perturbed_trials(rig, trials, rng, *, mass_error=0.05, resistance_error=0.10, friction=0.0):
    """Random true plants: every mass and the motor's resistance off by up to the given fractions.

    Each mass (cart and bars) and ``R_m`` is scaled by a factor uniform in ``1 +- error``;
    the cart friction is uniform in ``[0, friction]`` [N s/m].

    Returns
    -------
    params : list of Parameters
    motors : list of Motor
    friction : ndarray, shape (trials,)
    """
    import dataclasses

    p0, m0 = rig.params, rig.motor
    f = lambda e, size=None: rng.uniform(1 - e, 1 + e, size=size)
    params = [p0.replace(ma=p0.ma * f(mass_error), m=[m * f(mass_error) for m in p0.m]) for _ in range(trials)]
    motors = [dataclasses.replace(m0, R_m=m0.R_m * f(resistance_error)) for _ in range(trials)]
    return params, motors, rng.uniform(0.0, friction, size=trials)


class CatchRate(NamedTuple):
    """What :func:`catch_rate` returns."""

    caught: int
    trials: int
    low: float
    high: float

    @property
    def rate(self):
        return self.caught / self.trials


def catch_rate(controller, rig, trials=100, *, seed=0, duration=8.0, tilt=(2.0, 3.0), mass_error=0.05,
               resistance_error=0.10, friction=0.0):
    """The share of random plants (:func:`perturbed_trials`) and tilts the controller balances.

    Returns
    -------
    CatchRate
        ``caught`` of ``trials`` and the 95 % Wilson interval ``(low, high)``.
    """
    trials = check_integer("trials", trials, low=1, high=10000)
    rng = np.random.default_rng(seed)
    y0 = tilted_starts(rig, trials, rng, tilt)
    params, motors, fr = perturbed_trials(rig, trials, rng, mass_error=mass_error,
                                          resistance_error=resistance_error, friction=friction)
    result = closed_loop(controller, rig, y0, duration, params=params, motor=motors, friction=fr)
    caught = int(balanced(result, rig).sum())
    return CatchRate(caught, trials, *wilson_interval(caught, trials))
