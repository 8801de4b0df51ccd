"""A lab rig: the cart driven by a DC motor through a pinion, read by encoders, controlled at a sample rate.

The model of notebooks 03-08 takes the cart force ``Fk`` as its input and every
state as measured. A rig in a control lab is different (notebook 10):

* the input is the motor's **voltage**; the force it gives falls with the cart's
  speed, because the turning motor is a generator too (**back-EMF**),
  :meth:`Motor.force`;
* the sensors are **encoders** that count ticks: the cart's position and each
  bar's angle, rounded to a count, and no velocity at all, :func:`encoder_counts`;
* a controller computes a voltage once per **sample time** and the voltage is
  held (zero-order hold), applied ``delay_samples`` samples after the counts
  it came from.

:class:`Rig` holds all of that with the bars' :class:`pendulum.Parameters`;
:data:`RIG` and :data:`TEACHING_RIG` are two of them, documented with where
their numbers come from. :func:`voltage_plant` is the linearised plant with the
motor folded in (voltage input), the start of :func:`pendulum.lab.digital_lqr`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from pendulum.checks import ArgumentTypeError, check_integer, check_number, real_array
from pendulum.model import linearize, upright
from pendulum.parameters import PAPER, Parameters

__all__ = ["Motor", "Rig", "RIG", "TEACHING_RIG", "encoder_counts", "counts_to_deviation",
           "upright_counts", "voltage_plant", "MOTOR_RANGES", "RIG_RANGES"]

#: Allowed ranges ``(low, high, strict, unit)`` of the motor's fields. Resistances from a
#: milliohm (a large servo motor) to a kilo-ohm (a tiny coreless one); torque and back-EMF
#: constants of any DC motor from a watch motor to an industrial drive; gearboxes up to
#: 1000:1; pinions from a millimetre to a metre. Efficiencies are fractions, 1 = lossless.
MOTOR_RANGES = {
    "R_m": (1e-3, 1e3, True, "ohm"),
    "K_t": (1e-6, 1e2, True, "N m/A"),
    "K_m": (1e-6, 1e2, True, "V s/rad"),
    "K_g": (1e-3, 1e3, True, ""),
    "r": (1e-3, 1.0, True, "m"),
    "eta_m": (0.0, 1.0, True, ""),
    "eta_g": (0.0, 1.0, True, ""),
}

#: Allowed ranges of a rig's numeric fields (``counts_per_rev`` and ``delay_samples`` are
#: integers). Encoders from 16 counts a turn to 2^24; cart resolutions from a nanometre to a
#: centimetre a count; sample times up to a second (a controller slower than that balances
#: nothing a course meets); a delay of up to 10 samples; supplies up to 1 kV; rails up to 100 m.
RIG_RANGES = {
    "counts_per_rev": (16, 2 ** 24),
    "cart_resolution": (1e-9, 1e-2, True, "m per count"),
    "sample_time": (0.0, 1.0, True, "s"),
    "delay_samples": (0, 10),
    "voltage_limit": (0.0, 1e3, True, "V"),
    "rail": (0.0, 100.0, True, "m"),
}


def _checked(cls, obj, ranges):
    for f in fields(cls):
        if f.name not in ranges:
            continue
        bounds = ranges[f.name]
        value = getattr(obj, f.name)
        if len(bounds) == 2:
            value = check_integer(f.name, value, low=bounds[0], high=bounds[1])
        else:
            low, high, strict, unit = bounds
            value = check_number(f.name, value, low=low, high=high, strict=strict, unit=unit)
        object.__setattr__(obj, f.name, value)


@dataclass(frozen=True)
class Motor:
    """A DC motor driving the cart through a gearbox and a pinion on a rack (or a belt).

    Parameters
    ----------
    R_m : float
        Armature resistance [ohm], in ``(1e-3, 1e3]``.
    K_t : float
        Torque constant [N m/A], in ``(1e-6, 1e2]``.
    K_m : float
        Back-EMF constant [V s/rad], in ``(1e-6, 1e2]`` (equal to ``K_t`` in SI units for
        an ideal motor).
    K_g : float
        Gear ratio (motor turns per pinion turn), in ``(1e-3, 1e3]``.
    r : float
        Pinion radius [m], in ``(1e-3, 1]``.
    eta_m, eta_g : float, optional
        Motor and gearbox efficiencies, in ``(0, 1]``; default 1 (lossless).

    Notes
    -----
    The armature's inductance is left out: its time constant (a millisecond or
    less) is shorter than a sample. The current is then ``(V - K_m w) / R_m``
    with the motor's speed ``w = K_g xdot / r``, and the force on the cart
    ``eta_g K_g eta_m K_t i / r``:

    ``F = eta_g K_g eta_m K_t (V - K_g K_m xdot / r) / (R_m r) = gain V - damping xdot``.
    """

    R_m: float
    K_t: float
    K_m: float
    K_g: float
    r: float
    eta_m: float = 1.0
    eta_g: float = 1.0

    def __post_init__(self):
        _checked(Motor, self, MOTOR_RANGES)

    @property
    def gain(self):
        """The force per volt at standstill, ``eta_g K_g eta_m K_t / (R_m r)`` [N/V]."""
        return self.eta_g * self.K_g * self.eta_m * self.K_t / (self.R_m * self.r)

    @property
    def damping(self):
        """The back-EMF's viscous damping of the cart, ``gain K_g K_m / r`` [N s/m]."""
        return self.gain * self.K_g * self.K_m / self.r

    def force(self, voltage, xdot):
        """The force on the cart [N] at ``voltage`` [V] and cart speed ``xdot`` [m/s] (numbers or arrays).

        Returns
        -------
        float or ndarray
            ``eta_g K_g eta_m K_t (V - K_g K_m xdot / r) / (R_m r)``.
        """
        v = real_array("voltage", voltage)
        s = real_array("xdot", xdot)
        for name, a in (("voltage", v), ("xdot", s)):
            if not np.all(np.isfinite(a)):
                raise ValueError(f"{name} must be finite, got {a.tolist()}")
        out = self.gain * v - self.damping * s
        return float(out) if out.ndim == 0 else out


@dataclass(frozen=True)
class Rig:
    """A cart with bars, a motor, encoders and a sampled controller's timing and limits.

    Parameters
    ----------
    params : Parameters
        The cart and its bars (any number of them).
    motor : Motor
    counts_per_rev : int
        Counts per revolution of each bar's encoder (quadrature counts), in ``[16, 2^24]``.
    cart_resolution : float
        The cart encoder's step [m per count], in ``(1e-9, 1e-2]``.
    sample_time : float
        The controller's period [s], in ``(0, 1]``.
    delay_samples : int
        The voltage computed from the counts of sample ``k`` is applied from sample
        ``k + delay_samples`` on (held until the next), in ``[0, 10]``.
    voltage_limit : float
        The amplifier's limit [V], in ``(0, 1e3]``: the voltage is clipped to ``+-voltage_limit``.
    rail : float
        Half the rail's length [m], in ``(0, 100]``: the cart must stay within ``+-rail``
        of the centre.

    A frozen dataclass: change a field with ``dataclasses.replace(rig, sample_time=0.01)``
    (checked again).
    """

    params: Parameters
    motor: Motor
    counts_per_rev: int
    cart_resolution: float
    sample_time: float
    delay_samples: int
    voltage_limit: float
    rail: float

    def __post_init__(self):
        if not isinstance(self.params, Parameters):
            raise ArgumentTypeError(f"params must be a Parameters object, got {type(self.params).__name__}")
        if not isinstance(self.motor, Motor):
            raise ArgumentTypeError(f"motor must be a Motor, got {type(self.motor).__name__}")
        _checked(Rig, self, RIG_RANGES)

    @property
    def n(self):
        """The number of bars."""
        return self.params.n

    @property
    def angle_resolution(self):
        """A bar encoder's step, ``2 pi / counts_per_rev`` [rad per count]."""
        return 2 * math.pi / self.counts_per_rev


def upright_counts(rig):
    """The counts read with the cart at the centre and every bar up: ``[0, cpr/2, ..., cpr/2]``."""
    return np.array([0.0] + [rig.counts_per_rev / 2] * rig.n)


def count_scales(rig):
    """The size of one count of each encoder, ``[cart_resolution, angle_resolution, ...]`` [m, rad]."""
    return np.array([rig.cart_resolution] + [rig.angle_resolution] * rig.n)


def encoder_counts(y, rig):
    """The encoders' counts of a state (or a batch of states): ``n + 1`` integers each.

    ``round(x / cart_resolution)`` for the cart, ``round(gamma_i counts_per_rev / (2 pi))``
    for bar ``i`` (``x`` and ``gamma_i`` as in the package's state, so upright reads
    ``counts_per_rev / 2``).

    Parameters
    ----------
    y : array_like, shape (2(n+1),) or (2(n+1), N)
    rig : Rig

    Returns
    -------
    ndarray of int64, shape (n+1,) or (n+1, N)
    """
    y = real_array("y", y)
    d = rig.n + 1
    if y.ndim not in (1, 2) or y.shape[0] != 2 * d:
        raise ValueError(f"y must have shape ({2 * d},) or ({2 * d}, N), got {y.shape}")
    q = y[:d]
    s = count_scales(rig)
    return np.rint(q / (s if q.ndim == 1 else s[:, None])).astype(np.int64)


def counts_to_deviation(counts, rig):
    """Counts as the measured offsets from upright at the centre, ``[x, gamma_1 - pi, ...]`` [m, rad]."""
    c = np.asarray(counts, dtype=float)
    ref, s = upright_counts(rig), count_scales(rig)
    if c.ndim == 2:
        ref, s = ref[:, None], s[:, None]
    return (c - ref) * s


def voltage_plant(rig, params=None):
    """``(A, B)`` of the plant linearised about upright with the motor folded in: the input is volts.

    The cart force is ``Fk = gain V - damping xdot`` (:class:`Motor`), so with the
    package's ``(A_F, B_F)`` (:func:`pendulum.linearize`, input ``Fk``):
    ``A = A_F - B_F damping e_xdot'`` and ``B = B_F gain``.

    Parameters
    ----------
    rig : Rig
    params : Parameters, optional
        The bars to linearise (default ``rig.params``).

    Returns
    -------
    A : ndarray, shape (2d, 2d)
    B : ndarray, shape (2d, 1)
    """
    p = rig.params if params is None else params
    A, B = linearize(upright(p.n), p)
    A = A.copy()
    A[:, p.n + 1] -= B[:, 0] * rig.motor.damping
    return A, B * rig.motor.gain


# The motor of commercial teaching carts: values as printed, to the digits kept here, in Quanser's IP02
# cart manuals (R_m = 2.6 ohm, K_t = K_m of about 7.7e-3 in SI units, a 3.71:1 planetary gearbox, a
# 6.35 mm pinion on a rack), with lossless gears (the manuals' efficiencies are left out), run here from
# a 12 V amplifier as issue 31 asks.
_TEACHING_MOTOR = Motor(R_m=2.6, K_t=7.68e-3, K_m=7.68e-3, K_g=3.71, r=6.35e-3)

#: A rig of the size of commercial teaching rigs: a cart of 1 kg, a lower bar of 0.2 kg and
#: 0.5 m, an upper bar of 0.12 kg and 0.35 m (the 0.1-0.25 kg, 0.3-0.6 m bars of such rigs),
#: g = 9.81; the IP02-class motor above (about 21 N per 12 V at standstill, back-EMF damping
#: about 8 N s/m); 4096-count encoders on the bars (1024-line quadrature encoders, the usual
#: ones), 2.3e-5 m per count on the cart (of the order of the IP02's rack encoder); 500 Hz, one sample of
#: delay, +-12 V, a rail of +-0.4 m (an 0.8 m track's usable half).
TEACHING_RIG = Rig(params=Parameters(g=9.81, ma=1.0, m=(0.2, 0.12), l=(0.5, 0.35)), motor=_TEACHING_MOTOR,
                   counts_per_rev=4096, cart_resolution=2.3e-5, sample_time=0.002, delay_samples=1,
                   voltage_limit=12.0, rail=0.4)

#: The paper's Table 1 cart (1 kg, bars of 2 kg and 1 m, g = 9.98 as printed), with a motor
#: sized for it: a 24 V servo motor (R_m = 1 ohm, K_t = K_m = 0.1, the class of a 200 W
#: brushed motor) through a 4:1 gearbox on a 2.5 cm pinion: 16 N/V, so 384 N at standstill
#: from 24 V (notebook 10's design uses most of that for a moment after a 3 degree tilt), a
#: back-EMF damping of 256 N s/m and a no-load speed of 1.5 m/s; 4096-count encoders on the bars,
#: 1e-5 m per count on the cart; 200 Hz, one sample of delay, +-24 V, a rail of +-1.5 m.
RIG = Rig(params=PAPER, motor=Motor(R_m=1.0, K_t=0.1, K_m=0.1, K_g=4.0, r=0.025),
          counts_per_rev=4096, cart_resolution=1e-5, sample_time=0.005, delay_samples=1,
          voltage_limit=24.0, rail=1.5)
