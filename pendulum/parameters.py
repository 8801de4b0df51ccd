"""Physical parameters (paper Table 1) and applied loads, validated on construction."""
from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, fields


__all__ = ["Parameters", "PAPER", "Loads", "check_finite_number"]


def check_finite_number(name, value, *, low=None, strict=False):
    """Return ``float(value)`` or raise ``ValueError`` naming ``name`` and the allowed range."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name} must be a real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if low is not None:
        if strict and not value > low:
            raise ValueError(f"{name} must be > {low:g}, got {value!r}")
        if not strict and not value >= low:
            raise ValueError(f"{name} must be >= {low:g}, got {value!r}")
    return value


@dataclass(frozen=True)
class Parameters:
    """Parameters of the double pendulum on a cart (SI units).

    Parameters
    ----------
    g : float
        Gravity [m/s^2], ``>= 0``.
    ma, m1, m2 : float
        Masses of the cart and the two bars [kg], ``> 0``.
    l1, l2 : float
        Bar lengths [m], ``> 0``.
    k1, k2 : float, optional
        Torsional spring constants [N m/rad] of joint 1 (cart-bar 1) and
        joint 2 (bar 1-bar 2), ``>= 0``.
    b1, b2 : float, optional
        Joint damping coefficients [N m s/rad], ``>= 0``.
    """

    g: float
    ma: float
    m1: float
    m2: float
    l1: float
    l2: float
    k1: float = 0.0
    b1: float = 0.0
    k2: float = 0.0
    b2: float = 0.0

    _RULES = {"g": (0, False), "ma": (0, True), "m1": (0, True), "m2": (0, True),
              "l1": (0, True), "l2": (0, True), "k1": (0, False), "b1": (0, False),
              "k2": (0, False), "b2": (0, False)}

    def __post_init__(self):
        for f in fields(self):
            low, strict = self._RULES[f.name]
            object.__setattr__(self, f.name, check_finite_number(f.name, getattr(self, f.name), low=low, strict=strict))
        # Kept once: every right-hand-side call needs it.
        object.__setattr__(self, "_tuple", (self.g, self.ma, self.m1, self.m2, self.l1, self.l2,
                                            self.k1, self.k2, self.b1, self.b2))

    def as_tuple(self):
        """Values in the order of :attr:`pendulum.mechanism.Mechanism.params`:
        ``g, ma, m1, m2, l1, l2, k1, k2, b1, b2``."""
        return self._tuple

    def replace(self, **changes):
        """A copy with some fields changed (validated again)."""
        values = {f.name: getattr(self, f.name) for f in fields(self)}
        unknown = set(changes) - set(values)
        if unknown:
            raise ValueError(f"unknown parameter(s) {sorted(unknown)}; allowed: {sorted(values)}")
        values.update(changes)
        return Parameters(**values)

    @property
    def n(self):
        return 2


#: Table 1 of the paper. ``g = 9.98`` is printed there; it is almost certainly
#: a typo for 9.81 (see :mod:`pendulum.errata`), but the package keeps the
#: printed value so that results can be compared with the paper's.
PAPER = Parameters(g=9.98, ma=1.0, m1=2.0, m2=2.0, l1=1.0, l2=1.0)


_LOAD_NAMES = ("Fk", "M1", "M2", "Me", "Fex", "Fey")


@dataclass(frozen=True)
class Loads:
    """Applied loads; each a number or a callable ``(t, y) -> float``.

    Parameters
    ----------
    Fk : force on the cart along x [N].
    M1 : motor torque between cart and bar 1 [N m] (bar 1 receives ``-M1``).
    M2 : motor torque between bar 1 and bar 2 [N m] (bar 1 receives ``+M2``,
        bar 2 ``-M2``).
    Me : torque on bar 2 [N m].
    Fex, Fey : force applied at the end effector E [N].

    A callable receives the time and the state; for a batch of states
    (shape ``(6, N)``) it may return a scalar or an array of shape ``(N,)``.
    """

    Fk: object = 0.0
    M1: object = 0.0
    M2: object = 0.0
    Me: object = 0.0
    Fex: object = 0.0
    Fey: object = 0.0

    def __post_init__(self):
        for name in _LOAD_NAMES:
            value = getattr(self, name)
            if not callable(value):
                object.__setattr__(self, name, check_finite_number(f"Loads.{name}", value))
        object.__setattr__(self, "_tuple", tuple(getattr(self, name) for name in _LOAD_NAMES))

    def as_tuple(self):
        """The loads in the order of :attr:`pendulum.mechanism.Mechanism.inputs`."""
        return self._tuple

    @property
    def is_constant(self):
        return not any(callable(v) for v in self._tuple)


def evaluate_loads(loads, t, y):
    """Evaluate a tuple of numbers and callables at ``(t, y)``."""
    for v in loads:
        if callable(v):
            return tuple(v(t, y) if callable(v) else v for v in loads)
    return loads
