"""Physical parameters (paper Table 1) and applied loads of a cart with n bars, validated on construction."""
from __future__ import annotations

import inspect
import re
from dataclasses import dataclass

import numpy as np

from pendulum.checks import ArgumentTypeError, is_real, check_integer, check_number

__all__ = ["Parameters", "PAPER", "paper_bars", "Loads", "PARAMETER_RANGES", "LoadValueError",
           "check_parameter", "check_load", "LOAD_LIMIT", "check_load_value", "evaluate_loads"]


class LoadValueError(ValueError):
    """A callable load raised, or returned something that is not a finite number within range."""


#: Allowed ranges ``(low, high, unit)`` of each kind of physical parameter.
#: Masses and lengths: 1e-6 to 1e6 (a milligram to a thousand tonnes, a micron to a
#: thousand kilometres) holds every cart and bar a course meets with six orders of
#: magnitude to spare around the paper's 1-2 kg and 1 m, and keeps the model
#: evaluable: the mass matrix's entries are products like m l^2 (here within
#: 1e-18..1e18) and its pivots are divided by, so l1 = 1e-300 underflows l1^2 to
#: zero (ZeroDivisionError) and l1 = 1e300 overflows to inf (a NaN right-hand side).
#: Gravity: 0 (a horizontal table) up to 1e3 m/s^2 (about 100 g; the Sun's
#: surface is 274). Springs and dampers enter the forcing linearly, so any finite
#: value evaluates; the cap 1e6 (1e4 times the notebooks' stiffest, 40 N m/rad)
#: catches a unit slip or a stray exponent.
PARAMETER_RANGES = {
    "g": (0.0, 1e3, "m/s^2"),
    "mass": (1e-6, 1e6, "kg"),
    "length": (1e-6, 1e6, "m"),
    "spring": (0.0, 1e6, "N m/rad"),
    "damper": (0.0, 1e6, "N m s/rad"),
}


def check_parameter(name, value, kind):
    """``float(value)`` for a physical parameter of ``kind`` (a key of :data:`PARAMETER_RANGES`)."""
    low, high, unit = PARAMETER_RANGES[kind]
    return check_number(name, value, low=low, high=high, unit=unit)


_KINDS = {"m": "mass", "l": "length", "k": "spring", "b": "damper"}
_ENTRY = re.compile(r"([mlkb])([1-9][0-9]*)")


def _sequence(name, values, n=None):
    """A tuple from a sequence of values; a scalar too if ``n`` is given (one value for every bar)."""
    if n is not None and getattr(values, "ndim", None) == 0 and getattr(values, "dtype", None) is not None \
            and values.dtype.kind in "iuf":
        values = values.item()  # a 0-d NumPy number is one number
    if n is not None and is_real(values):
        return (values,) * n
    # A 0-d NumPy array has __len__ but no length: it is not a sequence either.
    if (isinstance(values, (str, bytes, dict)) or not hasattr(values, "__len__")
            or getattr(values, "ndim", 1) == 0):
        per_bar = "a number or a sequence" if n is not None else "a sequence"
        raise ArgumentTypeError(f"{name} must be {per_bar} with one value per bar, got {values!r}")
    return tuple(values)


def _entries(name, entries, n):
    """Values ``name1 .. name_n`` given as keywords (``m1=2.0, m2=2.0``), as a tuple."""
    missing = [f"{name}{i}" for i in range(1, n + 1) if i not in entries]
    extra = sorted(i for i in entries if i > n)
    if extra:
        raise ValueError(f"{name}{extra[-1]} given, but there are only {n} bars (m has {n} entries)")
    if missing:
        raise ValueError(f"{', '.join(missing)} missing: {name} given by entries needs {name}1..{name}{n}, "
                         f"one per bar (n = {n}, the largest index of m or l given)")
    return tuple(entries[i] for i in range(1, n + 1))


@dataclass(frozen=True, init=False)
class Parameters:
    """Parameters of a cart carrying ``n`` bars (SI units); ``n = len(m)``.

    Parameters
    ----------
    g : float
        Gravity [m/s^2], in ``[0, 1e3]``.
    ma : float
        Mass of the cart [kg], in ``[1e-6, 1e6]``.
    m : sequence of float
        Masses of bar 1 (at the cart) ... bar n [kg], each in ``[1e-6, 1e6]``.
    l : sequence of float
        Lengths of the bars [m], each in ``[1e-6, 1e6]``; one per bar, as ``m``.
    k : float or sequence of float, optional
        Torsional spring constants of joints 1..n [N m/rad] (joint 1 joins the
        cart and bar 1, joint i bars i-1 and i), each in ``[0, 1e6]``; a number
        is the same for every joint. Default 0.
    b : float or sequence of float, optional
        Joint damping coefficients [N m s/rad], each in ``[0, 1e6]``; default 0.
    m1, m2, l1, l2, k1, b1, k2, b2, ... : float, optional
        The same values one entry at a time, in the paper's notation
        (``Parameters(g=9.98, ma=1, m1=2, m2=2, l1=1, l2=1)``); ``m1 .. mn`` and
        ``l1 .. ln`` then all have to be given. They read back the same way
        (``PAPER.m1``, ``p.k2``).

    The ranges (:data:`PARAMETER_RANGES`, reasons in its comment) keep the
    model evaluable in floating point.

    Notes
    -----
    :meth:`as_tuple` gives the values flat, in the order of the mechanism's
    symbols (``g, ma, m1..mn, l1..ln, k1..kn, b1..bn``: what the generated code
    takes); :meth:`from_tuple` reads them back, so
    ``Parameters.from_tuple(p.as_tuple()) == p``, and the fields ``g, ma, m, l,
    k, b`` are the constructor's arguments, so
    ``Parameters(*dataclasses.astuple(p)) == p``.

    Raises
    ------
    TypeError
        If a value is not a real number, or ``m``, ``l`` is not a sequence.
    ValueError
        Naming the field (``m2``, ``l3``, ...) and its allowed range, or if
        the sequences do not have one value per bar.
    """

    g: float
    ma: float
    m: tuple
    l: tuple
    k: tuple
    b: tuple

    def __init__(self, g, ma, m=None, l=None, k=0.0, b=0.0, **entries):
        set_ = lambda name, value: object.__setattr__(self, name, value)
        set_("g", check_parameter("g", g, "g"))
        set_("ma", check_parameter("ma", ma, "mass"))
        by_entry = {"m": {}, "l": {}, "k": {}, "b": {}}
        for key, value in entries.items():
            match = _ENTRY.fullmatch(key)
            if not match:
                raise ArgumentTypeError(f"Parameters got an unknown argument {key!r}; allowed: g, ma, m, l, "
                                        "k, b, or entries m1, l1, k1, b1, m2, ...")
            by_entry[match.group(1)][int(match.group(2))] = value
        values = {"m": m, "l": l, "k": k, "b": b}
        for name in "mlkb":
            if by_entry[name] and values[name] is not None and (name in "ml" or values[name] != 0.0):
                raise ValueError(f"give {name} either as a sequence or by entries "
                                 f"({name}1, {name}2, ...), not both")
        if m is None and not by_entry["m"]:
            raise ArgumentTypeError("Parameters needs the bar masses: m=(m1, ..., mn), or m1=, m2=, ...")
        m = _sequence("m", m) if m is not None else None
        n = len(m) if m is not None else max(by_entry["m"] | by_entry["l"])
        if n < 1:
            raise ValueError("m must hold at least one bar mass (n >= 1), got ()")
        for name in "mlkb":
            if by_entry[name]:
                values[name] = _entries(name, by_entry[name], n) if name in "ml" else \
                    tuple(by_entry[name].get(i, 0.0) for i in range(1, n + 1))
                if name in "kb" and max(by_entry[name]) > n:
                    raise ValueError(f"{name}{max(by_entry[name])} given, but there are only {n} bars")
            elif values[name] is None and name == "l":  # k=None, b=None: refused by _sequence, by name
                raise ArgumentTypeError(f"Parameters needs the bar lengths: l=(l1, ..., l{n}), or l1=, l2=, ...")
            else:
                values[name] = _sequence(name, values[name], n if name in "kb" else None)
            if len(values[name]) != n:
                raise ValueError(f"{name} must have one value per bar ({n}, as m), got {len(values[name])}")
            set_(name, tuple(check_parameter(f"{name}{i}", v, _KINDS[name])
                             for i, v in enumerate(values[name], start=1)))
        # Kept once: every right-hand-side call needs it.
        set_("_tuple", (self.g, self.ma, *self.m, *self.l, *self.k, *self.b))

    def __getattr__(self, name):
        # m1, l2, k3, ...: the paper's notation, read back (only called for missing attributes).
        match = _ENTRY.fullmatch(name)
        if match and name != "_tuple":
            values = object.__getattribute__(self, match.group(1))
            i = int(match.group(2))
            if i <= len(values):
                return values[i - 1]
        raise AttributeError(f"'Parameters' object has no attribute {name!r}")

    @property
    def n(self):
        """Number of bars."""
        return len(self.m)

    def as_tuple(self):
        """The values flat, in the order of the mechanism's ``params``:
        ``g, ma, m1..mn, l1..ln, k1..kn, b1..bn``."""
        return self._tuple

    @classmethod
    def from_tuple(cls, values):
        """The inverse of :meth:`as_tuple`: ``2 + 4 n`` values in its order."""
        values = tuple(values)
        n, rest = divmod(len(values) - 2, 4)
        if rest or n < 1:
            raise ValueError(f"values must be g, ma and four per bar (2 + 4 n of them), got {len(values)}")
        g, ma, *bars = values
        return cls(g, ma, *(bars[i * n:(i + 1) * n] for i in range(4)))

    def replace(self, **changes):
        """A copy with some values changed, validated again.

        Accepts the fields (``g``, ``ma``, ``m``, ``l``, ``k``, ``b``) and single
        entries by their names (``m2=1.5``, ``k1=10``).
        """
        values = {"g": self.g, "ma": self.ma, "m": list(self.m), "l": list(self.l),
                  "k": list(self.k), "b": list(self.b)}
        for key, value in changes.items():
            match = _ENTRY.fullmatch(key)
            if key in values:
                values[key] = value
            elif match and int(match.group(2)) <= self.n:
                seq = list(values[match.group(1)])
                seq[int(match.group(2)) - 1] = value
                values[match.group(1)] = seq
            else:
                raise ValueError(f"unknown parameter {key!r}; allowed: g, ma, m, l, k, b, or "
                                 f"an entry m1..m{self.n}, l1..l{self.n}, k1..k{self.n}, b1..b{self.n}")
        return Parameters(**values)

    @classmethod
    def uniform(cls, n, *, g, ma, m, l, k=0.0, b=0.0):
        """``n`` identical bars of mass ``m`` and length ``l`` (and joints ``k``, ``b``)."""
        n = check_integer("n (number of bars)", n, low=1)
        return cls(g, ma, (m,) * n, (l,) * n, k, b)

    def __repr__(self):
        fmt = lambda seq: "(" + ", ".join(f"{v:g}" for v in seq) + ")"
        return (f"Parameters(g={self.g:g}, ma={self.ma:g}, m={fmt(self.m)}, l={fmt(self.l)}, "
                f"k={fmt(self.k)}, b={fmt(self.b)})")


#: Table 1 of the paper. ``g = 9.98`` is printed there; it is almost certainly
#: a typo for 9.81 (see :mod:`pendulum.symbolic.paper`), but the package keeps the
#: printed value so that results can be compared with the paper's.
PAPER = Parameters(g=9.98, ma=1.0, m=(2.0, 2.0), l=(1.0, 1.0))


def paper_bars(n):
    """``n`` bars like the paper's (Table 1): cart 1 kg, bars 2 kg and 1 m, g = 9.98, no springs.

    Returns
    -------
    Parameters
        ``paper_bars(2) == PAPER``.
    """
    return Parameters.uniform(n, g=PAPER.g, ma=PAPER.ma, m=PAPER.m1, l=PAPER.l1)


_LOAD_NAMES = ("Fk", "M1", "M2", "Me", "Fex", "Fey")

#: The largest load magnitude accepted [N or N m], given or returned by a callable.
#: The heaviest body the ranges allow (1e6 kg) under the strongest gravity (1e3
#: m/s^2) weighs 1e9 N; a load a thousand times that moves nothing the model can
#: describe, and 1e300 would only end in the solver's step-size failure.
LOAD_LIMIT = 1e12


def check_load(name, value):
    """A load as given: a callable ``(t, y) -> number`` unchanged, else a finite number as ``float``."""
    if callable(value):
        try:
            inspect.signature(value).bind(0.0, None)
        except TypeError:  # found now, not as a bare TypeError deep inside an integration
            raise ArgumentTypeError(f"{name} must be a callable of (t, y); {value!r} cannot be called "
                                    "with two arguments") from None
        except ValueError:  # no signature to read (some built-ins): let it be
            pass
        return value
    if not is_real(value):
        raise ArgumentTypeError(f"{name} must be a finite number or a callable (t, y) -> number, "
                                f"got {value!r} ({type(value).__name__})")
    return check_number(name, value, low=-LOAD_LIMIT, high=LOAD_LIMIT)


@dataclass(frozen=True, init=False)
class Loads:
    """Applied loads of a cart with ``n`` bars; each a number or a callable ``(t, y) -> float``.

    Parameters
    ----------
    Fk : force on the cart along x [N].
    M : sequence, optional
        Motor torques ``M1..Mn`` of joints 1..n [N m]: motor i acts between
        body i-1 (the cart for i = 1) and bar i; bar i receives ``-Mi``, body
        i-1 ``+Mi``. Empty (the default) means no motor torques, for any ``n``.
    Me : torque on the last bar [N m].
    Fex, Fey : force at the end effector (the tip of the last bar) [N].
    M1, M2, ... : optional
        The motor torques one at a time, in the paper's notation
        (``Loads(M1=0.5)``; missing ones are 0). They read back the same way
        (``loads.M2``).

    A callable receives the time and the state; for a batch of states
    (shape ``(2(n+1), N)``) it may return a scalar or an array of shape ``(N,)``.
    What it returns is checked at each evaluation: anything but a finite
    number within ``+-LOAD_LIMIT`` (or such an array), or an exception raised
    by the callable, ends in a ``ValueError`` naming the load and the time.
    A number given is held to the same range.
    """

    Fk: object
    M: tuple
    Me: object
    Fex: object
    Fey: object

    def __init__(self, Fk=0.0, M=(), Me=0.0, Fex=0.0, Fey=0.0, **torques):
        set_ = lambda name, value: object.__setattr__(self, name, value)
        by_index = {}
        for key, value in torques.items():
            match = re.fullmatch(r"M([1-9][0-9]*)", key)
            if not match:
                raise ArgumentTypeError(f"Loads got an unknown argument {key!r}; allowed: Fk, M, Me, Fex, Fey, "
                                        "or motor torques M1, M2, ...")
            by_index[int(match.group(1))] = value
        M = _sequence("Loads.M", M)
        if by_index:
            if M:
                raise ValueError("give the motor torques either as M=(...) or as M1=, M2=, ..., not both")
            M = tuple(by_index.get(i, 0.0) for i in range(1, max(by_index) + 1))
        set_("Fk", check_load("Loads.Fk", Fk))
        set_("M", tuple(check_load(f"Loads.M{i}", v) for i, v in enumerate(M, start=1)))
        set_("Me", check_load("Loads.Me", Me))
        set_("Fex", check_load("Loads.Fex", Fex))
        set_("Fey", check_load("Loads.Fey", Fey))
        set_("_tuples", {})  # as_tuple(n) for each n asked (every right-hand-side call asks)
        set_("_constant", not any(callable(v) for v in (self.Fk, *self.M, self.Me, self.Fex, self.Fey)))

    def __getattr__(self, name):
        match = re.fullmatch(r"M([1-9][0-9]*)", name)
        if match:
            i, M = int(match.group(1)), object.__getattribute__(self, "M")
            return M[i - 1] if i <= len(M) else 0.0  # a motor not given pushes nothing
        raise AttributeError(f"'Loads' object has no attribute {name!r}")

    def as_tuple(self, n=None):
        """The loads flat, in the order of the mechanism's ``inputs``: ``Fk, M1..Mn, Me, Fex, Fey``.

        Parameters
        ----------
        n : int, optional
            Number of bars; needed when no motor torque was given. Torques not
            given are 0 (``Loads(M1=0.5).as_tuple(3)`` has ``M2 = M3 = 0``).
            Default: one per torque given.

        Raises
        ------
        ValueError
            If ``M`` has more than ``n`` entries.
        """
        cached = self._tuples.get(n)
        if cached is not None:
            return cached
        M = self.M
        if n is not None and len(M) != n:
            if len(M) > n:
                raise ValueError(f"Loads.M has {len(M)} motor torques, but there are only {n} joints")
            M = M + (0.0,) * (n - len(M))
        elif n is None and not M:
            raise ValueError("Loads.as_tuple needs n (the number of bars) when no motor torque is given")
        values = self._tuples[n] = (self.Fk, *M, self.Me, self.Fex, self.Fey)
        return values

    @property
    def is_constant(self):
        """No load is a callable."""
        return self._constant


def check_load_value(name, value, t, n_states=None):
    """What a callable load returned at ``t``, checked: a finite number within
    ``+-LOAD_LIMIT``, or for a batch of ``n_states`` states also such an array of
    shape ``(n_states,)``.

    Raises
    ------
    LoadValueError
        (a ``ValueError``) naming the load and the time.
    """
    if type(value) is float and -LOAD_LIMIT <= value <= LOAD_LIMIT:  # the hot loop's usual case
        return value
    if is_real(value):
        v = float(value)
        if -LOAD_LIMIT <= v <= LOAD_LIMIT:
            return v
        what = repr(v)
    elif isinstance(value, np.ndarray) and value.dtype.kind in "iuf":
        if value.ndim == 0 or (n_states is not None and value.shape == (n_states,)):
            if (np.abs(value) <= LOAD_LIMIT).all():
                return float(value) if value.ndim == 0 else value
            what = "a value out of range" if value.ndim == 0 else "an array with entries out of range"
        else:
            what = f"an array of shape {value.shape}"
    else:
        what = f"{value!r} ({type(value).__name__})"
    shape = "" if n_states is None else f" (or an array of shape ({n_states},) for this batch)"
    raise LoadValueError(f"load {name} returned {what} at t = {t:.6g} s; a load must return "
                         f"a finite number within +-{LOAD_LIMIT:.0e}{shape}")


def _call_load(name, load, t, y):
    try:
        return load(t, y)
    except Exception as exc:  # named here: inside the solver it would read as a non-finite state
        raise LoadValueError(f"load {name} raised {type(exc).__name__} ({exc}) at t = {t:.6g} s") from exc


def evaluate_loads(loads, t, y, names=_LOAD_NAMES):
    """Evaluate a tuple of numbers and callables at ``(t, y)``, checking what the callables return."""
    for v in loads:
        if callable(v):
            break
    else:
        return loads
    out = []
    for name, v in zip(names, loads):
        if callable(v):
            v = _call_load(name, v, t, y)
            if type(v) is not float or not -LOAD_LIMIT <= v <= LOAD_LIMIT:
                v = check_load_value(name, v, t, y.shape[1] if y.ndim == 2 else None)
        out.append(v)
    return out
