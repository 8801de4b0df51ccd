"""The checks :class:`~pendulum.symbolic.GibbsAppellMethod` makes of what it is given, and its progress lines.

``symbolic/`` is a leaf (it imports nothing of the package above it), so these are its own: each
error names the argument, as :mod:`pendulum.checks` does for the numerical layers.
"""
from __future__ import annotations

import random
import sys
import time

import sympy as sm
import sympy.physics.mechanics as me

__all__ = ["as_sequence", "as_expression", "numerically_singular", "Progress"]

_t = me.dynamicsymbols._t


def as_sequence(name, value, what):
    """``value`` as a list; a bare expression, string or object is a ``TypeError`` naming ``name``."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__") or (
            isinstance(value, sm.Basic) and not getattr(value, "is_Matrix", False)):
        raise TypeError(f"{name} must be a sequence of {what} (a list, even of one), got {value!r} "
                        f"({type(value).__name__})")
    return list(value)


def as_expression(name, value):
    """An expression ``= 0``: ``sm.Eq(lhs, rhs)`` counts as ``lhs - rhs``; anything else must be SymPy's."""
    if isinstance(value, sm.Equality):
        return value.lhs - value.rhs
    try:
        return sm.sympify(value, strict=True)
    except (sm.SympifyError, TypeError):
        raise TypeError(f"{name} must be a SymPy expression (= 0) or sm.Eq(lhs, rhs), got {value!r} "
                        f"({type(value).__name__})") from None


class Progress:
    """One line per step on stderr while a long derivation runs, with the seconds gone."""

    def __init__(self, what, steps, enabled):
        self.what, self.steps, self.enabled = what, steps, enabled
        self.start = time.perf_counter()
        if enabled:
            print(f"pendulum: forming the equations of {what} ({steps} steps; minutes for a long chain)",
                  file=sys.stderr, flush=True)

    def step(self, k, label):
        if self.enabled:
            print(f"pendulum: {label} ({k} of {self.steps}), {time.perf_counter() - self.start:.0f} s",
                  file=sys.stderr, flush=True)

    def done(self):
        if self.enabled:
            print(f"pendulum: inertia forces formed in {time.perf_counter() - self.start:.0f} s",
                  file=sys.stderr, flush=True)


def numerically_singular(matrix):
    """Whether ``matrix`` is singular at a generic point (random values for every symbol).

    A symbolic determinant of a few trigonometric entries can take longer to
    simplify than the whole derivation; a rank at random arguments cannot be
    fooled except on a set of measure zero, and is drawn again once to be sure.
    """
    import numpy as np

    free = sorted(me.find_dynamicsymbols(matrix), key=str)
    free += sorted(matrix.free_symbols - {_t}, key=str)
    for attempt in range(2):
        rng = random.Random(20 + attempt)
        values = {s: rng.uniform(0.3, 1.3) for s in free}
        number = me.msubs(matrix, values).subs(_t, rng.uniform(0.3, 1.3))
        try:
            a = np.array(number.evalf(), dtype=float)
        except TypeError:
            return True
        if np.linalg.matrix_rank(a) == min(a.shape):
            return False
    return True
