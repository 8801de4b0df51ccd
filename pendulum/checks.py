"""The package's argument checks: one way to reject a bad argument everywhere.

Every public function checks its arguments with these, so a wrong type is a
``TypeError`` (:class:`ArgumentTypeError`) and a bad value a ``ValueError``,
each message naming the argument and its allowed range.
"""
from __future__ import annotations

import math
import numbers

import numpy as np

__all__ = ["ArgumentTypeError", "is_real", "check_number", "check_gain", "check_integer", "check_flag", "check_choice", "check_names",
           "real_array", "check_state", "check_time_span", "check_time", "check_times", "check_tolerance"]


class ArgumentTypeError(TypeError, ValueError):
    """An argument of the wrong type.

    A ``TypeError``, and also a ``ValueError`` because the package raised
    ``ValueError`` for every bad argument before it told the two apart: code
    written then (``except ValueError``) keeps working. NumPy's ``AxisError``
    (a ``ValueError`` and an ``IndexError``) does the same.
    """


def _g(x):
    """``1e-06`` as ``1e-6`` and ``1e+06`` as ``1e6``: ranges read as written in the docs."""
    return f"{x:g}".replace("e-0", "e-").replace("e+0", "e").replace("e+", "e")


def _range_text(low, high, strict, unit):
    unit = f" {unit}" if unit else ""
    if low is not None and high is not None:
        return f"in {'(' if strict else '['}{_g(low)}, {_g(high)}]{unit}"
    if low is not None:
        return f"{'>' if strict else '>='} {_g(low)}{unit}"
    if high is not None:
        return f"<= {_g(high)}{unit}"
    return ""


def is_real(value):
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


def check_number(name, value, *, low=None, high=None, strict=False, unit="", finite=True):
    """Return ``float(value)``, or raise naming ``name`` and the allowed range.

    Parameters
    ----------
    name : str
        The argument's name, as the caller knows it (``"l1"``, ``"t_span[0]"``).
    value : object
        Any real number (``int``, ``float``, NumPy scalars, ``Fraction``); not a
        ``bool``, a string, a complex number or an array.
    low, high : float, optional
        Bounds: ``value >= low`` (``> low`` if ``strict``) and ``value <= high``.
    unit : str, optional
        Shown after the range in the message.
    finite : bool, optional
        ``False`` lets ``+-inf`` through (still subject to the bounds); NaN is
        always rejected.

    Raises
    ------
    ArgumentTypeError
        (a ``TypeError``) if ``value`` is not a real number.
    ValueError
        If it is NaN, infinite (unless ``finite=False``) or out of range.
    """
    rng = _range_text(low, high, strict, unit)
    if not is_real(value):
        kind = type(value).__name__
        raise ArgumentTypeError(f"{name} must be a real number{' ' + rng if rng else ''}, "
                                f"got {value!r} ({kind})")
    value = float(value)
    if math.isnan(value) or (finite and math.isinf(value)):
        if finite:
            raise ValueError(f"{name} must be finite{', ' + rng if rng else ''}, got {value!r}")
        raise ValueError(f"{name} must be a number{' ' + rng if rng else ''} (inf allowed), got {value!r}")
    too_low = low is not None and (value <= low if strict else value < low)
    too_high = high is not None and value > high
    if too_low or too_high:
        what = f"a finite number {rng}" if low is not None and high is not None else rng
        raise ValueError(f"{name} must be {what}, got {value!r}")
    return value


def check_integer(name, value, *, low=None, high=None):
    """Return ``int(value)`` for any integer type (``int``, ``numpy.int64``, ...), not ``bool``.

    Raises
    ------
    ArgumentTypeError
        If ``value`` is not an integer (a float ``3.0`` is not).
    ValueError
        If it is out of ``[low, high]``.
    """
    rng = _range_text(low, high, False, "")
    if not isinstance(value, numbers.Integral) or isinstance(value, (bool, np.bool_)):
        raise ArgumentTypeError(f"{name} must be an integer{' ' + rng if rng else ''}, "
                                f"got {value!r} ({type(value).__name__})")
    value = int(value)
    if (low is not None and value < low) or (high is not None and value > high):
        raise ValueError(f"{name} must be an integer {rng}, got {value!r}")
    return value


def check_flag(name, value):
    """Return ``bool(value)`` for ``True``/``False`` (or NumPy's); anything else is a ``TypeError``."""
    if not isinstance(value, (bool, np.bool_)):
        raise ArgumentTypeError(f"{name} must be True or False, got {value!r} ({type(value).__name__})")
    return bool(value)


def check_choice(name, value, choices):
    """Return ``value`` if it is one of ``choices`` (strings), else raise naming them."""
    if not isinstance(value, str):
        raise ArgumentTypeError(f"{name} must be one of {tuple(choices)}, got {value!r} "
                                f"({type(value).__name__})")
    if value not in choices:
        raise ValueError(f"{name} must be one of {tuple(choices)}, got {value!r}")
    return value


def check_names(name, values, allowed):
    """Indices in ``allowed`` of a sequence of names; a bare string is refused, not split into letters."""
    if isinstance(values, (str, bytes)):
        raise ArgumentTypeError(f"{name} must be a sequence of names among {tuple(allowed)}, "
                                f"got the string {values!r} (write ({values!r},) for one name)")
    try:
        values = list(values)
    except TypeError:
        raise ArgumentTypeError(f"{name} must be a sequence of names among {tuple(allowed)}, "
                                f"got {values!r}") from None
    bad = [v for v in values if not isinstance(v, str) or v not in allowed]
    if bad or not values:
        raise ValueError(f"{name} must be names among {tuple(allowed)}, got {values}")
    return [allowed.index(v) for v in values]


def _bad_element(value):
    """The first entry of a (nested) list or tuple that is not a real number, else ``None``."""
    for v in value:
        if isinstance(v, (list, tuple)):
            bad = _bad_element(v)
            if bad is not None:
                return bad
        elif not is_real(v) and not (isinstance(v, np.ndarray) and v.dtype.kind in "iuf"):
            return (v,)
    return None


def real_array(name, value, what="real numbers"):
    """``value`` as a float array; a ``TypeError`` naming ``name`` for complex, boolean,
    string or object entries (which ``numpy.asarray(..., dtype=float)`` would convert or
    drop silently)."""
    if isinstance(value, (str, bytes)) or value is None:
        raise ArgumentTypeError(f"{name} must hold {what}, got {value!r}")
    if isinstance(value, (list, tuple)):
        # NumPy turns True into 1.0 in a mixed list before the dtype can tell.
        bad = _bad_element(value)
        if bad is not None:
            raise ArgumentTypeError(f"{name} must hold {what}, got an entry {bad[0]!r} "
                                    f"({type(bad[0]).__name__})")
    try:
        arr = np.asarray(value)
    except ValueError:  # a ragged nesting
        raise ValueError(f"{name} must hold {what} in a regular (not ragged) shape, got {value!r}") from None
    kind = arr.dtype.kind
    if kind == "f":
        return arr if arr.dtype == np.float64 else arr.astype(float)
    if kind in "iu":
        return arr.astype(float)
    if kind == "O" and all(map(is_real, arr.ravel().tolist())):
        return arr.astype(float)
    dtype = {"b": "booleans", "c": "complex numbers", "U": "strings", "S": "bytes"}.get(kind, "objects")
    raise ArgumentTypeError(f"{name} must hold {what}, got {dtype} (dtype {arr.dtype})")


def _state_shape(size, batch):
    return f"({size},) or ({size}, N)" if batch else f"({size},)"


def check_state(name, value, size, *, batch=True):
    """A state (or ``size`` coordinates) as a float array of shape ``(size,)`` or ``(size, N)``.

    Parameters
    ----------
    name : str
        The argument's name (``"y"``, ``"y0"``, ``"q"``).
    value : array_like
    size : int
        Length of one state.
    batch : bool, optional
        Allow a batch of ``N`` states (shape ``(size, N)``).

    Raises
    ------
    ArgumentTypeError
        For entries that are not real numbers.
    ValueError
        For a wrong shape or a non-finite entry.
    """
    if type(value) is np.ndarray and value.dtype.char == "d":  # the common case, cheaply
        y = value
    else:
        y = real_array(name, value, f"real numbers (shape {_state_shape(size, batch)})")
    if y.ndim not in ((1, 2) if batch else (1,)) or y.shape[0] != size:
        raise ValueError(f"{name} must have shape {_state_shape(size, batch)}, got {y.shape}")
    if y.ndim == 1:
        s = y.tolist()
        if not all(map(math.isfinite, s)):
            raise ValueError(f"{name} must be finite, got {s}")
    elif not np.isfinite(y).all():
        raise ValueError(f"{name} must be finite (non-finite entries at columns "
                         f"{np.unique(np.nonzero(~np.isfinite(y))[1])[:10].tolist()})")
    return y


def check_time_span(value, name="t_span"):
    """``(t0, t1)`` as floats with ``t1 > t0``, from a pair of real numbers [s]."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
        raise ArgumentTypeError(f"{name} must be a pair of numbers (t0, t1) [s], got {value!r}")
    try:
        t0, t1 = value
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a pair of numbers (t0, t1) [s], got {value!r}") from None
    t0 = check_number(f"{name}[0]", t0, unit="s")
    t1 = check_number(f"{name}[1]", t1, unit="s")
    if not t1 > t0:
        raise ValueError(f"{name} must have {name}[1] > {name}[0], got {value!r}")
    return t0, t1


def check_time(name, value, n_states=None):
    """A time [s]: a finite number, or for a batch of ``n_states`` states also one
    time per state (a finite array of shape ``(n_states,)``)."""
    if n_states is not None and isinstance(value, (np.ndarray, list, tuple)) and np.ndim(value) == 1:
        t = real_array(name, value, f"times [s] (one, or one per state: shape ({n_states},))")
        if t.shape != (n_states,) or not np.all(np.isfinite(t)):
            raise ValueError(f"{name} must be a finite time, or {n_states} of them (one per state), "
                             f"got shape {t.shape}")
        return t
    return check_number(name, value, unit="s")


def check_times(name, value, t0, t1):
    """Increasing finite times within ``[t0, t1]``, as a 1-D float array (at least one)."""
    t = real_array(name, value, f"times in [{_g(t0)}, {_g(t1)}] s")
    if t.ndim != 1 or t.size == 0:
        raise ValueError(f"{name} must be a 1-D array of at least one time in [{_g(t0)}, {_g(t1)}] s "
                         f"(or None for the solver's own steps), got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise ValueError(f"{name} must hold finite times")
    if t.min() < t0 or t.max() > t1:
        raise ValueError(f"{name} must lie within t_span = ({_g(t0)}, {_g(t1)})")
    if t.size > 1 and np.any(np.diff(t) <= 0):
        raise ValueError(f"{name} must be strictly increasing")
    return t


def check_tolerance(name, value, size, *, low=0.0, high=None):
    """A solver tolerance: a number in ``(low, high]``, or a finite array of ``size`` entries each
    in that range (one per state component, as ``solve_ivp`` accepts for ``atol``)."""
    if is_real(value):
        return check_number(name, value, low=low, high=high, strict=True)
    rng = f"in ({_g(low)}, {_g(high)}]" if high is not None else f"> {_g(low)}"
    tol = real_array(name, value, f"numbers {rng} (one, or an array of shape ({size},))")
    if tol.shape != (size,):
        raise ValueError(f"{name} must be a number {rng} or an array of shape ({size},), got shape {tol.shape}")
    if not (np.all(np.isfinite(tol)) and np.all(tol > low) and (high is None or np.all(tol <= high))):
        raise ValueError(f"{name} must have finite entries {rng}, got {tol.tolist()}")
    return tol


def check_gain(K, size=None):
    """A cart-chain feedback gain ``K`` as a ``(1, 2d)`` array; ``size`` (``2d``) if known, else taken from ``K``."""
    K = real_array("K", K, "real gains (shape (1, 2d) or (2d,))")
    want = K.size if size is None else size
    if K.size != want or want % 2 or want < 4 or not np.all(np.isfinite(K)):
        raise ValueError(f"K must hold {want if size else '2(n+1)'} finite gains (shape (1, 2d) or (2d,)), "
                         f"got shape {K.shape}")
    return K.reshape(1, want)
