"""The digital LQR of a rig: voltage in, encoder counts in, one sample late, and the code a rig would run.

:func:`digital_lqr` designs it, in the steps of notebook 10:

1. the plant linearised about upright with the motor folded in (voltage input,
   back-EMF damping; :func:`pendulum.lab.voltage_plant`);
2. discretised with a zero-order hold at the rig's sample time (``control.c2d``);
3. the delay in the state: the ``delay_samples`` voltages computed but not yet
   applied are states too, so the gain knows about them;
4. ``control.dlqr`` on that augmented system;
5. an estimator of the velocities from the counts: a steady-state Kalman filter
   (``control.dlqe``) with the encoders' quantization as measurement noise
   (variance ``q^2 / 12`` for a step ``q``), or, for comparison, a filtered
   difference of the counts.

The result, a :class:`DigitalController`, is a linear system with one
nonlinearity, the clip to ``+-voltage_limit``; :meth:`DigitalController.step`
runs it and :meth:`DigitalController.to_c` writes it as C99 for a
microcontroller (:mod:`pendulum.lab.export` compiles and loads it).
"""
from __future__ import annotations

import math

import numpy as np

from pendulum.checks import ArgumentTypeError, check_choice, check_number, real_array
from pendulum.lab.rig import Rig, count_scales, upright_counts, voltage_plant

__all__ = ["digital_lqr", "DigitalController", "continuous_gain", "default_weights", "discrete_plant",
           "delayed_plant", "sampled_feedback_radius", "ESTIMATORS"]

ESTIMATORS = ("kalman", "difference")


def _check_rig(rig):
    if not isinstance(rig, Rig):
        raise ArgumentTypeError(f"rig must be a pendulum.lab.Rig, got {type(rig).__name__}")
    return rig


def default_weights(rig):
    """``(Q, R)``: ``Q = diag(1000, 100, ..., 100, 1, ..., 1)`` on ``[x, gamma - pi, rates]``, ``R = 1`` per V^2.

    Read as Bryson's rule: an error of 3 cm on the cart, of 0.1 rad on a bar, of 1 m/s or
    1 rad/s, and 1 V cost the same. The cart's weight is what brings it back to within
    5 cm of the centre in a few seconds (with the paper's ``Q = I`` it is still tens of
    centimetres away after 8 s on :data:`~pendulum.lab.RIG`); the voltage's keeps the motor out of saturation after a tilt of
    a few degrees on both presets.
    """
    n = rig.n
    return np.diag([1e3] + [1e2] * n + [1.0] * (n + 1)), np.eye(1)


def _weights(rig, Q, R):
    Q0, R0 = default_weights(rig)
    size = Q0.shape[0]
    Q = Q0 if Q is None else real_array("Q", Q)
    R = R0 if R is None else np.atleast_2d(real_array("R", R))
    if Q.shape != (size, size) or not np.all(np.isfinite(Q)) or not np.allclose(Q, Q.T):
        raise ValueError(f"Q must be a finite symmetric ({size}, {size}) matrix (one row per state), got shape "
                         f"{Q.shape}")
    if np.linalg.eigvalsh(Q).min() < -1e-12 * max(1.0, np.abs(Q).max()):
        raise ValueError("Q must be positive semi-definite")
    if R.shape != (1, 1) or not np.isfinite(R[0, 0]) or R[0, 0] <= 0:
        raise ValueError(f"R must be a positive number (one input, volts), got {R.tolist()}")
    return Q, R


def continuous_gain(rig, *, Q=None, R=None):
    """The continuous LQR gain of the voltage plant, ``u = -K dy`` [V per m, rad, m/s, rad/s].

    The gain notebook 06 would carry to the rig (with the motor folded in); sampled,
    it is what :func:`sampled_feedback_radius` judges.
    """
    import control

    _check_rig(rig)
    Q, R = _weights(rig, Q, R)
    A, B = voltage_plant(rig)
    K, _, _ = control.lqr(A, B, Q, R)
    return np.asarray(K)


def discrete_plant(rig, sample_time=None):
    """``(Phi, Gamma)``: the voltage plant discretised with a zero-order hold (``control.c2d``)."""
    import control

    _check_rig(rig)
    T = rig.sample_time if sample_time is None else check_number("sample_time", sample_time, low=0.0,
                                                                  high=1.0, strict=True, unit="s")
    A, B = voltage_plant(rig)
    size = A.shape[0]
    sysd = control.c2d(control.ss(A, B, np.eye(size), np.zeros((size, 1))), T, method="zoh")
    return np.asarray(sysd.A), np.asarray(sysd.B)


def delayed_plant(Phi, Gamma, delay):
    """The plant with the ``delay`` voltages not yet applied as states ``[x, u_{k-1}, ..., u_{k-d}]``.

    During sample ``k`` the motor gets ``u_{k-d}``: ``x_{k+1} = Phi x_k + Gamma u_{k-d}``.
    """
    nx = Phi.shape[0]
    if delay == 0:
        return Phi, Gamma
    Pa = np.zeros((nx + delay, nx + delay))
    Pa[:nx, :nx] = Phi
    Pa[:nx, nx + delay - 1] = Gamma[:, 0]
    Pa[nx + 1:, nx:nx + delay - 1] = np.eye(delay - 1)
    Ga = np.zeros((nx + delay, 1))
    Ga[nx, 0] = 1.0
    return Pa, Ga


def sampled_feedback_radius(K, rig, sample_time, delay=0):
    """The spectral radius of a state feedback ``u_k = -K x_k`` applied through a zero-order hold.

    Every state measured exactly; ``delay`` samples between measuring and applying.
    Under 1 the sampled loop is stable (on the linearised plant), over 1 it diverges.
    """
    K = np.atleast_2d(real_array("K", K))
    Phi, Gamma = discrete_plant(rig, sample_time)
    Pa, Ga = delayed_plant(Phi, Gamma, delay)
    Ka = np.hstack([K, np.zeros((1, delay))])
    return float(np.abs(np.linalg.eigvals(Pa - Ga @ Ka)).max())


class DigitalController:
    """A sampled controller: encoder counts in, a voltage out, state kept between samples.

    Made by :func:`digital_lqr`. Between samples it keeps an estimator memory ``w``
    and the ``delay`` voltages already computed but not yet applied (``buf``); each
    :meth:`step` does, with the measured offsets ``e = (counts - upright) * step``:

    * after :meth:`reset`, first ``w = W0 e`` (the bars where the counts say, at rest);
    * the state estimate ``x_hat = Xw w + Xe e`` and ``u = clip(-K [x_hat, buf], +-voltage_limit)``,
      computed as ``H w + J e + Kb buf`` with ``H = -K_x Xw``, ``J = -K_x Xe``;
    * ``w <- P w + Rm e + E a`` with ``a`` the voltage applied during this sample
      (``u`` with no delay, else the oldest of ``buf``), then ``buf <- [u, buf[:-1]]``.

    Attributes
    ----------
    rig : Rig
    sample_time : float
        [s]
    estimator : str
        ``"kalman"`` or ``"difference"``.
    K : ndarray, shape (1, 2d + delay)
        The dlqr gain on ``[x, u_{k-1}, ..., u_{k-d}]``.
    L : ndarray or None
        The Kalman filter's current-estimate gain (``None`` for the difference).
    poles : ndarray
        The eigenvalues of the regulator (``Phi_a - Gamma_a K``) and, for the Kalman filter,
        of the estimator (``Phi - Phi L C``): the design's closed-loop poles.
    reference_counts : ndarray, shape (n + 1,)
        The counts read upright at the centre, which the controller subtracts.
    count_scale : ndarray, shape (n + 1,)
        The size of one count of each encoder [m, rad].
    """

    def __init__(self, rig, K, matrices, estimator, L, poles):
        self.rig = rig
        self.sample_time = rig.sample_time
        self.estimator = estimator
        self.K = K
        self.L = L
        self.poles = poles
        self.W0, self.Xw, self.Xe, self.Kb, self.P, self.Rm, self.E = matrices
        Kx = K[:, :self.Xw.shape[0]]
        self.H, self.J = -Kx @ self.Xw, -Kx @ self.Xe
        self.delay = rig.delay_samples
        self.reference_counts = upright_counts(rig)
        self.count_scale = count_scales(rig)
        self.reset()

    @property
    def memory(self):
        """``(w, pending)``: copies of the estimator's state and of the voltages computed but not yet applied."""
        return self._w.copy(), self._buf.copy()

    def reset(self):
        """Forget the past: the next :meth:`step` starts the estimator from its counts, no voltage pending."""
        self._w = np.zeros(self.P.shape[0])
        self._buf = np.zeros(self.delay)
        self._first = True

    def advance(self, w, buf, e, first):
        """One sample on the memory ``(w, buf)``; arrays of one state or a batch (a column each)."""
        if first:
            w = self.W0 @ e
        u = self.H @ w + self.J @ e
        if self.delay:
            u = u + self.Kb @ buf
        lim = self.rig.voltage_limit
        if w.ndim == 1:  # one controller: Python floats (np.clip on a scalar costs more than the rest)
            u = min(max(float(u[0]), -lim), lim)
            a = float(buf[-1]) if self.delay else u
            w = self.P @ w + self.Rm @ e + self.E * a
            if self.delay:
                buf = np.concatenate(([u], buf[:-1]))
            return u, w, buf
        u = np.minimum(np.maximum(u[0], -lim), lim)
        a = buf[-1] if self.delay else u
        w = self.P @ w + self.Rm @ e + np.multiply.outer(self.E, a)
        if self.delay:
            buf = np.concatenate([u[None], buf[:-1]])
        return u, w, buf

    def step(self, counts):
        """The voltage [V] for this sample's counts, within ``+-voltage_limit``.

        Parameters
        ----------
        counts : sequence of n + 1 integers
            The cart's count, then each bar's (:func:`pendulum.lab.encoder_counts`).

        Returns
        -------
        float
        """
        c = real_array("counts", counts, "integers (the encoders' counts)")
        size = self.rig.n + 1
        if c.shape != (size,):
            raise ValueError(f"counts must hold {size} integers (the cart's count, then one per bar), "
                             f"got shape {c.shape}")
        values = c.tolist()
        if not all(map(math.isfinite, values)):
            raise ValueError(f"counts must be finite integers, got {values}")
        if any(v != round(v) or abs(v) > 2 ** 62 for v in values):
            raise ValueError(f"counts must be whole numbers of counts within +-2^62, got {values}")
        e = (c - self.reference_counts) * self.count_scale
        u, self._w, self._buf = self.advance(self._w, self._buf, e, self._first)
        self._first = False
        return float(u)

    def estimates(self, counts):
        """The state estimates ``x_hat = Xw w + Xe e`` this controller forms from a run of counts.

        Replays the counts from :meth:`reset` (and resets again after), computing its own
        voltages as in the loop: for its own run's counts, the estimates it used.

        Parameters
        ----------
        counts : array_like, shape (n + 1, K)

        Returns
        -------
        ndarray, shape (2(n + 1), K)
            ``[x, gamma - pi, xdot, gammadot]`` estimated at each sample.
        """
        c = real_array("counts", counts, "integers (the encoders' counts)")
        if c.ndim != 2 or c.shape[0] != self.rig.n + 1:
            raise ValueError(f"counts must have shape ({self.rig.n + 1}, K), got {c.shape}")
        self.reset()
        out = np.empty((self.Xw.shape[0], c.shape[1]))
        for k in range(c.shape[1]):
            e = (c[:, k] - self.reference_counts) * self.count_scale
            w = self.W0 @ e if k == 0 else self._w
            out[:, k] = self.Xw @ w + self.Xe @ e
            self.step(c[:, k])
        self.reset()
        return out

    def to_c(self):
        """C99 source of this controller: ``void pendulum_reset(void)`` and
        ``double pendulum_step(const long counts[])`` (see :mod:`pendulum.lab.export`)."""
        from pendulum.lab.export import c_source

        return c_source(self)


def _kalman(rig, Phi, Gamma, C, process_noise):
    """The current-estimate gain ``L`` of the steady-state Kalman filter, from ``control.dlqe``.

    ``dlqe`` returns the predictor's gain ``A P C' (C P C' + RN)^-1`` and ``P``, the
    covariance before a measurement; the estimate after it needs ``P C' (C P C' + RN)^-1``.
    """
    q = count_scales(rig)
    RN = np.diag(q ** 2 / 12)  # a rounding to a step q: uniform, variance q^2 / 12
    # The process noise rides on G with QN = 1: python-control tests G QN G' for symmetry to an absolute
    # 2e-16, which (G QN) G' misses once its entries are large (process_noise of 100 V on RIG).
    G = Gamma * process_noise
    try:
        P = _dlqe_covariance(Phi, G, C, RN)
    except (ValueError, TypeError, np.linalg.LinAlgError):
        # Fine encoders against a large process noise make the Riccati equation ill-conditioned in SI
        # units; in counts (positions per step q, speeds per q / T) it is often well-posed.
        D = np.concatenate([q, q / rig.sample_time])
        try:
            Pz = _dlqe_covariance(Phi * D[None, :] / D[:, None], G / D[:, None], C * D[None, :] / q[:, None],
                                  np.eye(q.size) / 12)
        except (ValueError, TypeError, np.linalg.LinAlgError):
            raise ValueError(f"the Kalman filter cannot be designed for process_noise = {process_noise:g} V "
                             f"against encoder steps of {q[0]:.3g} m and {q[-1]:.3g} rad (cart_resolution, "
                             f"counts_per_rev): its Riccati equation is too ill-conditioned; choose a "
                             f"process_noise nearer 1 V or coarser encoders") from None
        P = D[:, None] * Pz * D[None, :]
    L = P @ C.T @ np.linalg.inv(C @ P @ C.T + RN)
    if not np.all(np.isfinite(L)) or np.abs(np.linalg.eigvals(Phi - Phi @ L @ C)).max() >= 1:
        raise ValueError(f"the Kalman filter designed for process_noise = {process_noise:g} V is not stable "
                         f"(its Riccati equation is too ill-conditioned); choose a process_noise nearer 1 V")
    return L


def _dlqe_covariance(Phi, G, C, RN):
    """``P`` of ``control.dlqe`` with unit process noise on ``G``."""
    import control

    _, P, _ = control.dlqe(Phi, G, C, np.eye(G.shape[1]), RN)
    return np.asarray(P)


def digital_lqr(rig, *, Q=None, R=None, estimator="kalman", process_noise=1.0, cutoff=None):
    """The digital LQR of a rig, with an estimator of the velocities from the counts.

    Parameters
    ----------
    rig : Rig
    Q : array_like, shape (2d, 2d), optional
        The weight on the plant's state ``[x, gamma - pi, xdot, gammadot]`` (SI units); default
        :func:`default_weights`. The voltages pending in the delay get no weight.
    R : float or array_like (1, 1), optional
        The weight on the voltage [1/V^2]; default 1.
    estimator : {"kalman", "difference"}, optional
        ``"kalman"``: a steady-state Kalman filter on the counts, quantization as the
        measurement noise (variance ``q^2 / 12``), a voltage disturbance of rms
        ``process_noise`` per sample as the process noise. ``"difference"``: the
        velocities as differences of successive counts over the sample time, low-pass
        filtered at ``cutoff``.
    process_noise : float, optional
        [V rms], in ``(0, 1e3]``; the Kalman filter's process noise (default 1 V: the
        model's errors as an unknown voltage).
    cutoff : float, optional
        [Hz], in ``(0, 1 / (2 sample_time)]``; the filtered difference's low-pass corner (default
        20 Hz, or a quarter of the sample rate if that is lower).

    Returns
    -------
    DigitalController

    Raises
    ------
    ValueError
        For an argument out of its range, or when the Kalman filter's Riccati equation is too
        ill-conditioned to solve (encoders far finer than the process noise, e.g. 2^24 counts a turn
        against a process noise of 1 kV).
    """
    import control

    _check_rig(rig)
    check_choice("estimator", estimator, ESTIMATORS)
    process_noise = check_number("process_noise", process_noise, low=0.0, high=1e3, strict=True, unit="V")
    T = rig.sample_time
    cutoff = min(20.0, 0.25 / T) if cutoff is None else check_number("cutoff", cutoff, low=0.0, high=0.5 / T,
                                                                      strict=True, unit="Hz")
    Q, R = _weights(rig, Q, R)
    d, delay = rig.n + 1, rig.delay_samples
    nx = 2 * d
    Phi, Gamma = discrete_plant(rig)
    Pa, Ga = delayed_plant(Phi, Gamma, delay)
    Qa = np.zeros((nx + delay, nx + delay))
    Qa[:nx, :nx] = Q
    K, _, E_reg = control.dlqr(Pa, Ga, Qa, R)
    K = np.asarray(K)
    Kb = -K[:, nx:]
    C = np.hstack([np.eye(d), np.zeros((d, d))])  # the encoders read positions only
    W0 = C.T.copy()  # at rest where the counts say
    if estimator == "kalman":
        L = _kalman(rig, Phi, Gamma, C, process_noise)
        IL = np.eye(nx) - L @ C
        matrices = (W0, IL, L, Kb, Phi @ IL, Phi @ L, Gamma[:, 0])  # x_hat = (I - L C) w + L e
        poles = np.concatenate([E_reg, np.linalg.eigvals(Phi @ IL)])
    else:
        L = None
        alpha = math.exp(-2 * math.pi * cutoff * T)
        beta = (1 - alpha) / T
        I, Z = np.eye(d), np.zeros((d, d))
        Fe = np.block([[Z, Z], [-beta * I, alpha * I]])  # memory [p_{k-1}, v_{k-1}] -> [0, v part]
        Ge = np.vstack([I, beta * I])
        matrices = (W0, Fe, Ge, Kb, Fe, Ge, np.zeros(nx))  # x_hat = Fe w + Ge e, kept as the memory
        poles = np.asarray(E_reg)
    return DigitalController(rig, K, matrices, estimator, L, poles)
