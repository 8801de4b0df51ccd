"""Following a prescribed motion: feed-forward from inverse dynamics, and closing the loop.

* :class:`FeedForward`: the loads ``Fk(t), M1(t), M2(t)`` that make a
  :class:`~pendulum.analysis.trajectory.CircleTrajectory` an exact solution of the model
  (paper, section "Inverse dynamics").
* :func:`track`, :func:`divergence_time`: the motion under given loads and its
  end-effector error; how long the open-loop motion stays near the reference,
  for a given integrator and tolerance.
* :func:`frozen_eigenvalues`, :func:`floquet_multipliers`: the open-loop
  system linearised along the reference with the feed-forward held fixed,
  frozen at single instants and over a whole period.
* :class:`ComputedTorque`: feed-forward plus feedback (the paper recommends
  it but does not do it). With three actuators for three coordinates the
  model can be inverted exactly, so the tracking error obeys
  ``e'' + Kd e' + Kp e = 0`` when the controller's model is the plant.
* :func:`random_force`: a smooth random disturbance with a fixed seed.

The loads are evaluated in the integrator's inner loop, so they use the
model's generated straight-line code on Python floats (a few microseconds)
rather than :func:`pendulum.inverse_dynamics` (tens of microseconds, for
batches); the two agree to rounding (tests/test_tracking.py).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pendulum.model import numerical_model
from pendulum.parameters import PAPER, Loads, check_finite_number, check_params as _check_params

__all__ = ["FeedForward", "ComputedTorque", "effector_error", "track", "Run", "divergence_time", "Divergence",
           "frozen_eigenvalues", "floquet_multipliers", "random_force"]


class _FastInverse:
    """``(Fk, M1, M2)`` giving accelerations ``qdd`` at ``(q, qd)``, on Python floats.

    ``M(q) qdd = f(q, qd, loads)`` and the loads enter ``f`` through a constant
    actuator matrix ``G`` (the model's ``actuator_matrix``, also used by
    :func:`pendulum.inverse_dynamics`), so ``tau = G^-1 (M qdd - f(q, qd, 0))``.
    """

    def __init__(self, params):
        model = numerical_model(2)
        self._p = _check_params(params).as_tuple()
        self._mass = model.scalar_function("mass_matrix")
        self._forcing = model.scalar_function("forcing")
        self._zero = (0.0,) * model.n_inputs
        G = model.actuator_matrix(params)
        self._Ginv = np.linalg.inv(G).tolist()

    def __call__(self, q, qd, qdd):
        p = self._p
        m = self._mass(q[0], q[1], q[2], *p)
        f = self._forcing(q[0], q[1], q[2], qd[0], qd[1], qd[2], *self._zero, *p)
        r = [m[3 * i] * qdd[0] + m[3 * i + 1] * qdd[1] + m[3 * i + 2] * qdd[2] - f[i] for i in range(3)]
        G = self._Ginv
        return tuple(G[i][0] * r[0] + G[i][1] * r[1] + G[i][2] * r[2] for i in range(3))


class FeedForward:
    """The inverse-dynamics loads along a trajectory: ``Fk(t), M1(t), M2(t)``.

    Parameters
    ----------
    trajectory : CircleTrajectory
        Anything with ``values(t) -> (x, gamma1, xd, gamma1d, xdd, gamma1dd)``,
        a constant ``gamma2`` and ``__call__(t) -> (q, qd, qdd)``.
    params : Parameters, optional
        The model the feed-forward is computed with (default the
        trajectory's); give other masses to study a wrong model.
    """

    def __init__(self, trajectory, params=None):
        self.trajectory = trajectory
        self.params = _check_params(trajectory.params if params is None else params)
        self._inverse = _FastInverse(self.params)
        self._last = (None, None)

    def __call__(self, t):
        """``(Fk, M1, M2)`` at one time ``t`` (floats)."""
        last_t, last_v = self._last
        if t == last_t:  # the three load callables ask in turn for the same t
            return last_v
        x, g1, xd, g1d, xdd, g1dd = self.trajectory.values(t)
        v = self._inverse((x, g1, self.trajectory.gamma2), (xd, g1d, 0.0), (xdd, g1dd, 0.0))
        self._last = (t, v)
        return v

    def batch(self, t):
        """``[Fk, M1, M2]`` at many times, shape ``(3, N)``, by :func:`pendulum.inverse_dynamics`."""
        from pendulum.inverse import inverse_dynamics

        q, qd, qdd = self.trajectory(np.atleast_1d(np.asarray(t, dtype=float)))
        return inverse_dynamics(q, qd, qdd, self.params)

    def loads(self):
        """The feed-forward as :class:`pendulum.Loads` (functions of time only: open loop)."""
        return Loads(Fk=lambda t, y: self(t)[0], M1=lambda t, y: self(t)[1],
                     M2=lambda t, y: self(t)[2])

    def held(self, t):
        """The feed-forward frozen at its value at ``t``: constant :class:`pendulum.Loads`."""
        Fk, M1, M2 = self(float(t))
        return Loads(Fk=Fk, M1=M1, M2=M2)


class ComputedTorque:
    """Feed-forward plus PD feedback through the inverted model (computed torque).

    ``tau = G^-1 (M(q) v - f(q, qd, 0))`` with
    ``v = qdd_ref + Kd (qd_ref - qd) + Kp (q_ref - q)``, ``Kp = wc^2``,
    ``Kd = 2 zeta wc``. If ``params`` is the plant's, every coordinate's error
    obeys ``e'' + 2 zeta wc e' + wc^2 e = 0``.

    Parameters
    ----------
    trajectory : CircleTrajectory
    params : Parameters, optional
        The controller's model of the plant (default the trajectory's).
    bandwidth : float, optional
        ``wc`` [rad/s], ``> 0``.
    damping : float, optional
        ``zeta``, ``> 0``.
    """

    def __init__(self, trajectory, params=None, bandwidth=10.0, damping=1.0):
        self.trajectory = trajectory
        self.params = _check_params(trajectory.params if params is None else params)
        wc = check_finite_number("bandwidth", bandwidth, low=0, strict=True)
        zeta = check_finite_number("damping", damping, low=0, strict=True)
        self.kp, self.kd = wc * wc, 2 * zeta * wc
        self._inverse = _FastInverse(self.params)
        self._last = (None, None, None)

    def __call__(self, t, y):
        """``(Fk, M1, M2)`` at time ``t`` and state ``y`` (shape (6,))."""
        s = y.tolist() if isinstance(y, np.ndarray) else list(y)
        last_t, last_s, last_v = self._last
        if t == last_t and s == last_s:
            return last_v
        x, g1, xd, g1d, xdd, g1dd = self.trajectory.values(t)
        g2 = self.trajectory.gamma2
        kp, kd = self.kp, self.kd
        v = (xdd + kd * (xd - s[3]) + kp * (x - s[0]),
             g1dd + kd * (g1d - s[4]) + kp * (g1 - s[1]),
             kd * (0.0 - s[5]) + kp * (g2 - s[2]))
        out = self._inverse(s[:3], s[3:], v)
        self._last = (t, s, out)
        return out

    def loads(self):
        """The controller as :class:`pendulum.Loads` (functions of time and state)."""
        return Loads(Fk=lambda t, y: self(t, y)[0], M1=lambda t, y: self(t, y)[1],
                     M2=lambda t, y: self(t, y)[2])


def effector_error(trajectory, t, y, params=PAPER):
    """Distance [m] of the end effector from where the trajectory wants it.

    Parameters
    ----------
    trajectory : CircleTrajectory
    t : array_like, shape (T,)
    y : array_like, shape (6, T)
    params : Parameters
        The plant's parameters (bar lengths).

    Returns
    -------
    ndarray, shape (T,)
    """
    from pendulum.dynamics import positions

    y = np.asarray(y, dtype=float)
    E = positions(y[:3], params)["P2"]
    return np.hypot(*(E - trajectory.effector(np.asarray(t, dtype=float))))


@dataclass(frozen=True)
class Run:
    """A motion from :func:`track`, sampled every ``dt``.

    Attributes
    ----------
    t : ndarray, shape (T,)
        Sample times [s].
    y : ndarray, shape (6, T)
        States.
    error : ndarray, shape (T,)
        End-effector distance from the reference point [m] (:func:`effector_error`).
    nfev : int
        Right-hand-side evaluations used.
    """

    t: np.ndarray
    y: np.ndarray
    error: np.ndarray
    nfev: int

    def departure(self, threshold):
        """First sample time [s] at which ``error > threshold`` (``inf`` if none)."""
        threshold = check_finite_number("threshold", threshold, low=0, strict=True)
        over = np.nonzero(self.error > threshold)[0]
        return float(self.t[over[0]]) if over.size else math.inf


def track(trajectory, loads, params=PAPER, *, t_max=60.0, stop=math.inf, y0=None,
          method="DOP853", rtol=1e-10, atol=None, dt=0.01, chunk=1.0):
    """Integrate from the reference's initial state and record the tracking error.

    The integration runs in pieces of ``chunk`` seconds and ends after the
    piece in which the error first exceeds ``stop``: past a departure the
    motion is violent and costly to integrate, and nothing more is needed.

    Parameters
    ----------
    trajectory : CircleTrajectory
    loads : Loads
        The applied loads (``FeedForward(...).loads()``, ``ComputedTorque(...).loads()``).
    params : Parameters
        The plant.
    t_max : float, optional
        End time [s], ``> 0``.
    stop : float, optional
        Stop once the end-effector error exceeds this [m], ``> 0`` (default never).
    y0 : array_like, shape (6,), optional
        Initial state (default the reference state at ``t = 0``).
    method : str, optional
        A ``solve_ivp`` method.
    rtol, atol : float, optional
        Tolerances; ``atol`` defaults to ``rtol``.
    dt : float, optional
        Sampling interval [s], ``> 0``.
    chunk : float, optional
        Length of each integration piece [s], ``>= dt``.

    Returns
    -------
    Run
    """
    from pendulum.simulation import simulate

    t_max = check_finite_number("t_max", t_max, low=0, strict=True)
    if isinstance(stop, bool) or not (isinstance(stop, (int, float)) and stop > 0):
        raise ValueError(f"stop must be a number > 0 (inf allowed), got {stop!r}")
    dt = check_finite_number("dt", dt, low=0, strict=True)
    chunk = check_finite_number("chunk", chunk, low=dt)
    rtol = check_finite_number("rtol", rtol, low=0, strict=True)
    atol = rtol if atol is None else check_finite_number("atol", atol, low=0, strict=True)
    y = trajectory.state(0.0) if y0 is None else np.asarray(y0, dtype=float)
    ts, ys, es = [], [], []
    t0, nfev = 0.0, 0
    while t0 < t_max:
        t1 = min(t0 + chunk, t_max)
        n = max(2, int(round((t1 - t0) / dt)) + 1)
        sol = simulate(y, (t0, t1), params, loads, method=method, rtol=rtol, atol=atol,
                       t_eval=np.linspace(t0, t1, n))
        nfev += sol.nfev
        err = effector_error(trajectory, sol.t, sol.y, params)
        first = 0 if not ts else 1  # a piece starts where the last one ended
        ts.append(sol.t[first:])
        ys.append(sol.y[:, first:])
        es.append(err[first:])
        if np.any(err > stop):
            break
        y, t0 = sol.y[:, -1], t1
    return Run(np.concatenate(ts), np.concatenate(ys, axis=1), np.concatenate(es), nfev)


@dataclass(frozen=True)
class Divergence:
    """Result of :func:`divergence_time`.

    Attributes
    ----------
    time : float
        First sampled time [s] at which the end-effector error exceeds the
        threshold (``inf`` if it never does before ``t_max``).
    nfev : int
        Right-hand-side evaluations used.
    """

    time: float
    nfev: int


def divergence_time(trajectory, loads, params=PAPER, *, threshold=0.05, t_max=60.0,
                    method="DOP853", rtol=1e-10, atol=None, dt=0.01):
    """When the end effector first strays more than ``threshold`` from the reference.

    :func:`track` from the reference's initial state, stopped at the departure.

    Parameters
    ----------
    trajectory : CircleTrajectory
    loads : Loads
    params : Parameters
        The plant.
    threshold : float, optional
        End-effector distance from the reference point [m], ``> 0``.
    t_max : float, optional
        Give up after this time [s].
    method, rtol, atol, dt
        As for :func:`track`.

    Returns
    -------
    Divergence
    """
    threshold = check_finite_number("threshold", threshold, low=0, strict=True)
    run = track(trajectory, loads, params, t_max=t_max, stop=threshold, method=method,
                rtol=rtol, atol=atol, dt=dt)
    return Divergence(run.departure(threshold), run.nfev)


def frozen_eigenvalues(feedforward, times, params=None):
    """Eigenvalues of the open-loop system linearised at single instants of the reference.

    At each time the state is the reference state and the loads are the
    feed-forward's values held constant (they do not respond to the state:
    open loop). ``A`` is the Jacobian of the right-hand side there (not an
    equilibrium: the accelerations are the reference's).

    Parameters
    ----------
    feedforward : FeedForward
    times : array_like, shape (N,)
    params : Parameters, optional
        The plant (default the feed-forward's model).

    Returns
    -------
    ndarray, shape (N, 6), complex
        Each row sorted by decreasing real part.
    """
    from pendulum.linearization import linearize

    params = feedforward.params if params is None else _check_params(params)
    rows = []
    for t in np.atleast_1d(np.asarray(times, dtype=float)):
        A, _ = linearize(params, feedforward.trajectory.state(float(t)), loads=feedforward.held(t),
                         equilibrium="ignore")  # a moving state, by design
        ev = np.linalg.eigvals(A)
        rows.append(ev[np.lexsort((ev.imag, -ev.real))])
    return np.array(rows)


def floquet_multipliers(feedforward, params=None, rtol=1e-10, atol=1e-12):
    """Floquet multipliers of the open-loop motion about the (periodic) reference.

    The reference and the feed-forward repeat every period ``T = 2 pi /
    omega``, so small errors obey ``de/dt = A(t) e`` with ``A`` periodic; the
    monodromy matrix ``Phi(T)`` (from ``Phi' = A(t) Phi``, ``Phi(0) = I``) maps
    an error to the error one revolution later. A multiplier of modulus
    ``|mu| > 1`` means errors grow, on average, like ``exp(t ln|mu| / T)``.

    Parameters
    ----------
    feedforward : FeedForward
    params : Parameters, optional
        The plant (default the feed-forward's model).
    rtol, atol : float, optional
        Tolerances for integrating ``Phi``.

    Returns
    -------
    ndarray, shape (6,), complex
        The multipliers, by decreasing modulus.
    """
    from scipy.integrate import solve_ivp

    from pendulum.linearization import linearize

    params = feedforward.params if params is None else _check_params(params)
    traj = feedforward.trajectory

    def rhs(t, phi):
        A, _ = linearize(params, traj.state(t), loads=feedforward.held(t), equilibrium="ignore")
        return (A @ phi.reshape(6, 6)).ravel()

    sol = solve_ivp(rhs, (0.0, traj.period), np.eye(6).ravel(), method="DOP853", rtol=rtol, atol=atol)
    if sol.status != 0:
        raise RuntimeError(f"integrating the monodromy matrix failed: {sol.message}")
    mu = np.linalg.eigvals(sol.y[:, -1].reshape(6, 6))
    return mu[np.argsort(-np.abs(mu), kind="stable")]


def random_force(seed, rms, f_max=2.0, n_modes=8):
    """A smooth random force [N]: a sum of sines with random frequencies and phases.

    Smooth, so that an adaptive integrator need not chase jumps; fixed by
    ``seed``, so that a notebook gives the same numbers every run.

    Parameters
    ----------
    seed : int
    rms : float
        Root-mean-square value [N], ``>= 0``.
    f_max : float, optional
        Highest frequency [Hz], ``> 0``; frequencies are uniform in
        ``(f_max / 20, f_max)``.
    n_modes : int, optional
        Number of sines, ``>= 1``.

    Returns
    -------
    callable
        ``force(t, y) -> float``, usable as a field of :class:`pendulum.Loads`.
    """
    rms = check_finite_number("rms", rms, low=0)
    f_max = check_finite_number("f_max", f_max, low=0, strict=True)
    if not isinstance(n_modes, int) or isinstance(n_modes, bool) or n_modes < 1:
        raise ValueError(f"n_modes must be an integer >= 1, got {n_modes!r}")
    rng = np.random.default_rng(seed)
    w = (2 * np.pi * rng.uniform(f_max / 20, f_max, n_modes)).tolist()
    phase = rng.uniform(0, 2 * np.pi, n_modes).tolist()
    # Incommensurate sines of amplitude a have mean square n a^2 / 2.
    a = rms * math.sqrt(2 / n_modes)
    modes = list(zip(w, phase))
    sin = math.sin

    def force(t, y):
        return a * sum(sin(wk * t + pk) for wk, pk in modes)

    return force
