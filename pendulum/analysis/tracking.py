"""The paper's circle trajectories (eq. 23, Figures 5-6) and following them, open and closed loop.

The reference
-------------
Eq. (23) prescribes

    gamma1(t) = pi/2 + arcsin(R/l1 sin(omega t)),
    x(t)      = C1 + R cos(omega t) - l1 cos(gamma1(t) - pi/2),

with ``gamma2`` held constant. With the package convention
``B = A + l1 (sin gamma1, -cos gamma1)`` (paper Table 2) this gives
``B = (C1 + R cos(omega t), R sin(omega t))``: it is the *joint B* that runs on
the circle of radius ``R`` centred ``(C1, 0)``. The end effector
``E = B + l2 (sin gamma2, -cos gamma2)`` is ``B`` shifted by a constant vector,
so it runs on a circle of the same radius centred
``(C1 + l2 sin gamma2, -l2 cos gamma2)``: for ``gamma2 = pi/4`` that is
``(C1 + sqrt2/2, -sqrt2/2)``, for ``gamma2 = 3 pi/4`` ``(C1 + sqrt2/2, +sqrt2/2)``,
the opposite signs of ``y`` to the centres the paper states (erratum
``circle-centres`` in :mod:`pendulum.symbolic.paper`).

The paper does not give ``omega``; :class:`CircleTrajectory` takes it as an
argument (default 1 rad/s, the reading of "the angle in the red circle varies
with time (t)" as angle = t). The time derivatives are taken by SymPy once
(:func:`circle_expressions`) and turned into functions of ``t`` (cached), never
by finite differences.

Following it
------------
* :class:`FeedForward`: the loads ``Fk(t), M1(t), M2(t)`` that make a
  :class:`CircleTrajectory` an exact solution of the model (paper, section
  "Inverse dynamics").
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

The loads are evaluated in the integrator's inner loop, so they use
:meth:`pendulum.Model.inverse_dynamics_function` (the generated straight-line
code on Python floats, a few microseconds) rather than
:func:`pendulum.inverse_dynamics` (tens of microseconds, for batches); the two
agree to rounding (tests/analysis/test_tracking.py).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from pendulum.checks import check_integer, check_number, check_state
from pendulum.model import inverse_dynamics, linearize, model_of, positions
from pendulum.parameters import PAPER, Loads
from pendulum.simulation import IntegrationError, integrate_until

__all__ = [
    "circle_expressions", "CircleTrajectory", "SIMULATION_1", "SIMULATION_2", "FeedForward",
    "ComputedTorque", "effector_error", "track", "TrackingRun", "divergence_time", "Divergence",
    "frozen_eigenvalues", "floquet_multipliers", "random_force",
]


# -- The reference: eq. (23) ----------------------------------------------------

#: The paper's two cases: bar 2 at a constant inclination gamma2.
SIMULATION_1 = math.pi / 4
SIMULATION_2 = 3 * math.pi / 4


@lru_cache(maxsize=None)
def circle_expressions():
    """Eq. (23) and its first two time derivatives, as SymPy expressions.

    Returns
    -------
    dict
        ``"symbols"``: ``(t, omega, R, l1, C1)``; ``"x"`` and ``"gamma1"``:
        lists ``[value, first derivative, second derivative]``.
    """
    import sympy as sm

    t, omega = sm.symbols("t omega", real=True)
    R, l1 = sm.symbols("R l_1", positive=True)
    C1 = sm.Symbol("C_1", real=True)
    gamma1 = sm.pi / 2 + sm.asin(R / l1 * sm.sin(omega * t))
    x = C1 + R * sm.cos(omega * t) - l1 * sm.cos(gamma1 - sm.pi / 2)
    return {
        "symbols": (t, omega, R, l1, C1),
        "x": [x, x.diff(t), x.diff(t, 2)],
        "gamma1": [gamma1, gamma1.diff(t), gamma1.diff(t, 2)],
    }


@lru_cache(maxsize=None)
def _circle_function(backend):
    """``f(t, omega, R, l1, C1) -> (x, gamma1, xd, gamma1d, xdd, gamma1dd)``, generated once."""
    import sympy as sm

    e = circle_expressions()
    outputs = [e["x"][0], e["gamma1"][0], e["x"][1], e["gamma1"][1], e["x"][2], e["gamma1"][2]]
    return sm.lambdify(e["symbols"], outputs, modules=backend, cse=True)


class CircleTrajectory:
    """The motion of eq. (23): joint B on a circle, bar 2 at a constant angle.

    Parameters
    ----------
    gamma2 : float
        Constant absolute angle of bar 2 [rad] (paper: ``pi/4`` in simulation 1,
        ``3 pi/4`` in simulation 2).
    omega : float, optional
        Angular speed on the circle [rad/s], ``> 0``; the paper does not state it.
    radius : float, optional
        Circle radius ``R`` [m], ``0 < R < l1`` (``R >= l1`` would need bar 1
        vertical, where ``arcsin`` in eq. 23 has an infinite derivative).
    c1 : float, optional
        ``C1`` of eq. (23): x of the centre of the joint's circle [m].
    params : Parameters, optional
        Supplies ``l1`` and ``l2`` (default the paper's Table 1).
    """

    def __init__(self, gamma2, omega=1.0, radius=0.5, c1=1.0, params=PAPER):
        _two_bar_model(params)
        self.gamma2 = check_number("gamma2", gamma2)
        self.omega = check_number("omega", omega, low=0, strict=True)
        self.radius = check_number("radius", radius, low=0, strict=True)
        if not self.radius < params.l1:
            raise ValueError(f"radius must be < l1 = {params.l1:g} m (0 < radius < l1), got {radius!r}")
        self.c1 = check_number("c1", c1)
        self.params = params
        self._args = (self.omega, self.radius, params.l1, self.c1)
        self._math = _circle_function("math")
        self._numpy = _circle_function("numpy")

    @property
    def period(self):
        """Time of one revolution, ``2 pi / omega`` [s]."""
        return 2 * math.pi / self.omega

    @property
    def joint_centre(self):
        """Centre of the circle of joint B, ``(C1, 0)`` (eq. 23)."""
        return np.array([self.c1, 0.0])

    @property
    def effector_centre(self):
        """Centre of the circle of the end effector, ``(C1 + l2 sin gamma2, -l2 cos gamma2)``."""
        l2 = self.params.l2
        return np.array([self.c1 + l2 * math.sin(self.gamma2), -l2 * math.cos(self.gamma2)])

    def values(self, t):
        """The six numbers ``x, gamma1, xd, gamma1d, xdd, gamma1dd`` at one time (floats, fast)."""
        return self._math(t, *self._args)

    def __call__(self, t):
        """``q, qd, qdd`` at time(s) ``t``.

        Parameters
        ----------
        t : float or array_like, shape (N,)

        Returns
        -------
        q, qd, qdd : ndarray, shape (3,) or (3, N)
        """
        if np.ndim(t) == 0:
            x, g1, xd, g1d, xdd, g1dd = self._math(float(t), *self._args)
            return (np.array([x, g1, self.gamma2]), np.array([xd, g1d, 0.0]),
                    np.array([xdd, g1dd, 0.0]))
        t = np.asarray(t, dtype=float)
        if t.ndim != 1:
            raise ValueError(f"t must be a number or a 1-D array, got shape {t.shape}")
        x, g1, xd, g1d, xdd, g1dd = np.broadcast_arrays(*self._numpy(t, *self._args))
        zero = np.zeros_like(t)
        return (np.array([x, g1, zero + self.gamma2]), np.array([xd, g1d, zero]),
                np.array([xdd, g1dd, zero]))

    def state(self, t):
        """Reference state ``[x, gamma1, gamma2, xd, gamma1d, gamma2d]``, shape (6,) or (6, N)."""
        q, qd, _ = self(t)
        return np.concatenate([q, qd])

    def effector(self, t):
        """Where the end effector should be: ``centre + R (cos omega t, sin omega t)``."""
        wt = self.omega * np.asarray(t, dtype=float)
        return self.effector_centre.reshape((2,) + (1,) * wt.ndim) + self.radius * np.array([np.cos(wt), np.sin(wt)])

    def check(self, t):
        """Largest departures from the intended geometry over the times ``t``.

        The positions come from the mechanism's own kinematics
        (:func:`pendulum.positions`), not from eq. (23), so this checks eq. (23).

        Returns
        -------
        dict
            ``"joint_radius"``: max ``| |B - (C1, 0)| - R |`` [m];
            ``"effector_radius"``: max ``| |E - effector_centre| - R |`` [m];
            ``"effector_point"``: max ``|E - effector(t)|`` [m];
            ``"gamma2"``: max ``|gamma2(t) - gamma2|`` [rad] (the bar's angle
            read from the positions of B and E).
        """
        t = np.atleast_1d(np.asarray(t, dtype=float))
        q, _, _ = self(t)
        pts = positions(q, self.params)
        B, E = pts["P1"], pts["P2"]
        rB = np.hypot(*(B - self.joint_centre[:, None]))
        rE = np.hypot(*(E - self.effector_centre[:, None]))
        # gamma2 from the drawn bar: E - B = l2 (sin g2, -cos g2).
        dx, dy = E - B
        g2 = np.arctan2(dx, -dy)
        dg = np.angle(np.exp(1j * (g2 - self.gamma2)))
        return {
            "joint_radius": float(np.max(np.abs(rB - self.radius))),
            "effector_radius": float(np.max(np.abs(rE - self.radius))),
            "effector_point": float(np.max(np.hypot(*(E - self.effector(t))))),
            "gamma2": float(np.max(np.abs(dg))),
        }

    def reach(self, t):
        """How stretched the arm is: ``|E - A| / (l1 + l2)`` and the angle between the bars.

        Full extension (the paper's near-singular configuration) is
        ``|E - A| = l1 + l2``, ``gamma1 = gamma2``.

        Returns
        -------
        ratio : ndarray, shape (N,)
            ``|E - A| / (l1 + l2)``, 1 at full extension.
        angle : ndarray, shape (N,)
            ``|gamma1 - gamma2|`` [rad], 0 at full extension.
        """
        t = np.atleast_1d(np.asarray(t, dtype=float))
        q, _, _ = self(t)
        pts = positions(q, self.params)
        ratio = np.hypot(*(pts["P2"] - pts["A"])) / (self.params.l1 + self.params.l2)
        return ratio, np.abs(q[1] - q[2])


# -- Following the reference ---------------------------------------------------

def _two_bar_model(params):
    """The model of ``params``, which must be the paper's two bars: eq. (23) moves bar 1 and holds bar 2."""
    model = model_of(params)
    if model.n != 2:
        raise ValueError(f"params must describe the paper's two bars for eq. (23), got n = {model.n}")
    return model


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
        self.params = trajectory.params if params is None else params
        self._inverse = _two_bar_model(self.params).inverse_dynamics_function(self.params)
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
        self.params = trajectory.params if params is None else params
        self._inverse = _two_bar_model(self.params).inverse_dynamics_function(self.params)
        wc = check_number("bandwidth", bandwidth, low=0, strict=True)
        zeta = check_number("damping", damping, low=0, strict=True)
        self.kp, self.kd = wc * wc, 2 * zeta * wc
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
    y = np.asarray(y, dtype=float)
    E = positions(y[:3], params)["P2"]
    return np.hypot(*(E - trajectory.effector(np.asarray(t, dtype=float))))


@dataclass(frozen=True)
class TrackingRun:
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
        threshold = check_number("threshold", threshold, low=0, strict=True)
        over = np.nonzero(self.error > threshold)[0]
        return float(self.t[over[0]]) if over.size else math.inf


#: The most samples :func:`track` takes (``t_max / dt``): 1e6 states are 48 MB.
_MAX_SAMPLES = 1e6


def track(trajectory, params=PAPER, loads=None, *, t_max=60.0, stop=math.inf, y0=None,
          method="DOP853", rtol=1e-10, atol=None, dt=0.01, chunk=1.0):
    """Integrate from the reference's initial state and record the tracking error.

    The integration runs in pieces of ``chunk`` seconds and ends after the
    piece in which the error first exceeds ``stop``: past a departure the
    motion is violent and costly to integrate, and nothing more is needed.

    Parameters
    ----------
    trajectory : CircleTrajectory
    params : Parameters
        The plant.
    loads : Loads
        The applied loads (``FeedForward(...).loads()``, ``ComputedTorque(...).loads()``).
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
    TrackingRun
    """
    t_max = check_number("t_max", t_max, low=0, strict=True)
    stop = check_number("stop", stop, low=0, strict=True, unit="m", finite=False)
    dt = check_number("dt", dt, low=0, strict=True)
    chunk = check_number("chunk", chunk, low=dt)
    rtol = check_number("rtol", rtol, low=0, strict=True)
    atol = rtol if atol is None else check_number("atol", atol, low=0, strict=True)
    if t_max / dt > _MAX_SAMPLES:
        raise ValueError(f"t_max / dt must be at most {_MAX_SAMPLES:.0e} samples, got t_max = {t_max:g} s, "
                         f"dt = {dt:g} s")
    y = trajectory.state(0.0) if y0 is None else check_state("y0", y0, 2 * model_of(params).d, batch=False)
    # Pieces of chunk seconds (the last one shorter), each sampled every dt or a little less.
    edges = [0.0]
    while edges[-1] < t_max:  # at most t_max / chunk <= t_max / dt pieces
        edges.append(min(edges[-1] + chunk, t_max))
    counts = [max(1, int(round((t1 - t0) / dt))) for t0, t1 in zip(edges[:-1], edges[1:])]
    times = np.concatenate([[0.0]] + [np.linspace(t0, t1, n + 1)[1:]
                                      for t0, t1, n in zip(edges[:-1], edges[1:], counts)])

    def departed(t, y):
        return bool(np.any(effector_error(trajectory, t, y, params) > stop))

    run = integrate_until(y, times, params, loads, stop=departed, pieces=counts, method=method, rtol=rtol,
                          atol=atol)
    return TrackingRun(run.t, run.y, effector_error(trajectory, run.t, run.y, params), run.nfev)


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


def divergence_time(trajectory, params=PAPER, loads=None, *, threshold=0.05, t_max=60.0,
                    method="DOP853", rtol=1e-10, atol=None, dt=0.01):
    """When the end effector first strays more than ``threshold`` from the reference.

    :func:`track` from the reference's initial state, stopped at the departure.

    Parameters
    ----------
    trajectory : CircleTrajectory
    params : Parameters
        The plant.
    loads : Loads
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
    threshold = check_number("threshold", threshold, low=0, strict=True)
    run = track(trajectory, params, loads, t_max=t_max, stop=threshold, method=method,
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
    params = feedforward.params if params is None else params
    rows = []
    for t in np.atleast_1d(np.asarray(times, dtype=float)):
        A, _ = linearize(feedforward.trajectory.state(float(t)), params, feedforward.held(t),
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

    params = feedforward.params if params is None else params
    traj = feedforward.trajectory

    def rhs(t, phi):
        A, _ = linearize(traj.state(t), params, feedforward.held(t), equilibrium="ignore")
        return (A @ phi.reshape(6, 6)).ravel()

    sol = solve_ivp(rhs, (0.0, traj.period), np.eye(6).ravel(), method="DOP853", rtol=rtol, atol=atol)
    if sol.status != 0:
        raise IntegrationError(f"integrating the monodromy matrix failed: {sol.message}")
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
    rms = check_number("rms", rms, low=0)
    f_max = check_number("f_max", f_max, low=0, strict=True)
    n_modes = check_integer("n_modes", n_modes, low=1)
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
