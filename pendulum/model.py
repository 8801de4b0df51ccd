"""The numerical model of a cart with ``n`` bars, generated once from the Gibbs-Appell equations.

:func:`numerical_model` derives the equations (:mod:`pendulum.symbolic.gibbs_appell`),
generates straight-line functions for them (:mod:`pendulum.symbolic.codegen`) and
caches the result, so every caller shares one model; the module-level
functions of :mod:`pendulum` are this model for ``n = 2``.
"""
from __future__ import annotations

import hashlib
import json
import math
import os
from functools import lru_cache
from pathlib import Path

import numpy as np

from pendulum.parameters import (ArgumentTypeError, check_flag, check_integer, check_load, check_state,
                         check_time, evaluate_loads)

__all__ = ["NumericalModel", "numerical_model"]


from pendulum.generated import _Compiled, _cached_sources


class NumericalModel:
    """Fast numerical functions of the ``n``-bar cart (``d = n + 1`` coordinates).

    Use :func:`numerical_model` to get one; do not build it yourself.
    The state is ``y = [q, qdot]`` of length ``2 d``; parameters are anything
    with ``as_tuple()`` in the order of the mechanism's ``params`` (for
    ``n = 2``, :class:`pendulum.Parameters`); loads anything with
    ``as_tuple()`` in the order of its ``inputs`` (for ``n = 2``,
    :class:`pendulum.Loads`), or ``None`` for no loads.
    """

    def __init__(self, n, use_cache=True):
        self.n = n
        self.d = n + 1
        self.n_params = 2 + 4 * n
        self.n_inputs = n + 4
        self.sources, self.point_names = _cached_sources(n, use_cache)
        self.input_names = ("Fk", *[f"M{i}" for i in range(1, n + 1)], "Me", "Fex", "Fey")
        self._math = _Compiled(self.sources, "math")
        self._numpy = _Compiled(self.sources, "numpy")

    # -- argument handling -------------------------------------------------
    def _params(self, params):
        try:
            p = params.as_tuple()
        except AttributeError:
            raise ArgumentTypeError(f"params must be a Parameters object, got {type(params).__name__}") from None
        if len(p) != self.n_params:
            raise ValueError(f"params has {len(p)} values, the {self.n}-bar model needs {self.n_params}")
        return p

    def _loads(self, loads):
        if loads is None:
            return (0.0,) * self.n_inputs
        if isinstance(loads, (tuple, list)):
            L = tuple(loads)
            if len(L) == self.n_inputs:
                # A bare tuple skipped Loads' checks: check it here, naming each entry.
                L = tuple(check_load(f"loads[{i}] ({name})", v)
                          for i, (name, v) in enumerate(zip(self.input_names, L)))
        else:
            try:
                L = loads.as_tuple()
            except AttributeError:
                raise ArgumentTypeError(f"loads must be a Loads object, a tuple or None, "
                                        f"got {type(loads).__name__}") from None
        if len(L) != self.n_inputs:
            raise ValueError(f"loads has {len(L)} entries, the {self.n}-bar model needs {self.n_inputs}")
        return L

    def _state(self, y, name="y", size=None):
        return check_state(name, y, 2 * self.d if size is None else size)

    def _evaluate_loads(self, loads, t, y):
        if type(t) is not float:  # checked even when no load reads it: a bad t is a bug upstream
            t = check_time("t", t, y.shape[1] if y.ndim == 2 else None)
        return evaluate_loads(self._loads(loads), t, y, self.input_names)

    def _coords(self, q):
        return self._state(q, "q", self.d)

    def _call(self, name, y, *rest):
        """Evaluate a generated function on one state (floats) or a batch (arrays)."""
        if y.ndim == 1:
            return np.array(self._math[name](*y.tolist(), *rest), dtype=float)
        out = self._numpy[name](*y, *rest)
        return np.stack(np.broadcast_arrays(*out, np.empty(y.shape[1:])))[:-1]

    # -- public functions --------------------------------------------------
    def mass_matrix(self, q, params):
        """``M(q)``, shape ``(d, d)`` (or ``(d, d, N)`` for a batch)."""
        q = self._coords(q)
        out = self._call("mass_matrix", q, *self._params(params))
        return out.reshape((self.d, self.d) + q.shape[1:])

    def forcing(self, t, y, params, loads=None):
        """``f(q, qdot, t)`` with ``M qddot = f``; shape ``(d,)`` or ``(d, N)``."""
        y = self._state(y)
        L = self._evaluate_loads(loads, t, y)
        return self._call("forcing", y, *L, *self._params(params))

    def accelerations(self, t, y, params, loads=None):
        """``qddot = M^-1 f``; shape ``(d,)`` or ``(d, N)``."""
        y = self._state(y)
        L = self._evaluate_loads(loads, t, y)
        return self._call("accelerations", y, *L, *self._params(params))

    def rhs(self, t, y, params, loads=None):
        """``dy/dt = [qdot, qddot]``; shape ``(2d,)`` or ``(2d, N)``."""
        y = self._state(y)
        L = self._evaluate_loads(loads, t, y)
        p = self._params(params)
        if y.ndim == 1:
            s = y.tolist()
            return np.array(s[self.d:] + list(self._math["accelerations"](*s, *L, *p)))
        return np.concatenate([y[self.d:], self._call("accelerations", y, *L, *p)])

    def energy(self, y, params, parts=False):
        """Kinetic + gravitational (zero at the rail) + spring energy.

        With ``parts=True`` returns ``(E, T, V)``.
        """
        parts = check_flag("parts", parts)
        y = self._state(y)
        E, T, V = self._call("energy", y, *self._params(params))
        return (E, T, V) if parts else E

    def power(self, t, y, params, loads=None):
        """``(P_loads, P_dampers)``: power of the applied loads and the (non-negative)
        power dissipated in the joint dampers, so ``dE/dt = P_loads - P_dampers``."""
        y = self._state(y)
        L = self._evaluate_loads(loads, t, y)
        return self._call("power", y, *L, *self._params(params))

    def positions(self, q, params):
        """Coordinates of the cart ``A``, the bar tips ``P1..Pn`` (``Pn`` is the end
        effector E) and the mass centres ``CM1..CMn``: a dict of arrays ``(2,)`` or ``(2, N)``."""
        q = self._coords(q)
        xy = self._call("positions", q, *self._params(params))
        return {name: xy[2 * k: 2 * k + 2] for k, name in enumerate(self.point_names)}

    def linearize(self, params, y_eq, loads=None, t=0.0):
        """Jacobians ``A = d rhs/d y`` and ``B = d rhs/d inputs`` at ``y_eq``.

        From the symbolic Jacobians of ``f`` and ``M qddot`` (generated code), not
        finite differences. ``B`` has one column per input, in the order of the
        mechanism's inputs (``Fk`` first). ``y_eq`` need not be an equilibrium:
        the accelerations there are used.
        """
        y = self._state(y_eq, "y_eq")
        if y.ndim != 1:
            raise ValueError(f"y_eq must have shape ({2 * self.d},), got {y.shape}")
        p = self._params(params)
        L = self._evaluate_loads(loads, t, y)
        a = self._math["accelerations"](*y.tolist(), *L, *p)
        out = np.array(self._math["jacobians"](*y.tolist(), *a, *L, *p))
        d = self.d
        M = out[: d * d].reshape(d, d)
        J = out[d * d: d * d + 2 * d * d].reshape(d, 2 * d)
        Bf = out[d * d + 2 * d * d:].reshape(d, self.n_inputs)
        A = np.zeros((2 * d, 2 * d))
        A[:d, d:] = np.eye(d)
        A[d:] = np.linalg.solve(M, J)
        B = np.zeros((2 * d, self.n_inputs))
        B[d:] = np.linalg.solve(M, Bf)
        return A, B

    def scalar_function(self, name):
        """The generated function ``name`` (a key of :attr:`sources`) on Python floats.

        Positional arguments as in its source (``q..., [qdot...,] [inputs...,] params...``);
        for callers that evaluate one state at a time in a hot loop and check
        their arguments once themselves.
        """
        if name not in self.sources:
            raise ValueError(f"name must be one of {sorted(self.sources)}, got {name!r}")
        return self._math[name]

    def actuator_matrix(self, params):
        """``G`` with ``f(q, qdot, loads) = f(q, qdot, 0) + G [Fk, M1, ..., Mn]``, shape ``(d, d)``.

        The cart force and the joint motors enter ``f`` through partial
        velocities that do not depend on the state (the cart's x and each
        bar's angular rate), so ``G`` is a constant, found exactly from ``f``
        at unit loads rather than typed by hand.
        """
        p = self._params(params)
        forcing = self._math["forcing"]
        zero = [0.0] * (2 * self.d)
        f_ref = np.array(forcing(*zero, *(0.0,) * self.n_inputs, *p))
        G = np.empty((self.d, self.d))
        for j in range(self.d):
            unit = [0.0] * self.n_inputs
            unit[j] = 1.0
            G[:, j] = np.array(forcing(*zero, *unit, *p)) - f_ref
        return G

    def rhs_function(self, params, loads=None):
        """A fast ``f(t, y)`` for ``solve_ivp``: arguments checked once, here.

        Accepts a state of shape ``(2d,)``; with ``batch=N`` use
        :meth:`batch_rhs_function`.
        """
        p = self._params(params)
        L = self._loads(loads)
        acc = self._math["accelerations"]
        d = self.d
        names = self.input_names
        if all(not callable(v) for v in L):
            tail = tuple(L) + tuple(p)

            def f(t, y):
                s = y.tolist()
                return s[d:] + list(acc(*s, *tail))
        else:
            def f(t, y):
                s = y.tolist()
                return s[d:] + list(acc(*s, *evaluate_loads(L, t, y, names), *p))
        return f

    def batch_rhs_function(self, params, loads, n_states):
        """``f(t, Y)`` on a flattened batch ``Y`` of ``n_states`` states (shape ``(2d * N,)``)."""
        p = self._params(params)
        L = self._loads(loads)
        acc = self._numpy["accelerations"]
        d = self.d
        names = self.input_names
        shape = (2 * d, n_states)

        def f(t, Y):
            y = Y.reshape(shape)
            a = acc(*y, *evaluate_loads(L, t, y, names), *p)
            out = np.empty(shape)
            out[:d] = y[d:]
            for i in range(d):
                out[d + i] = a[i]
            return out.ravel()

        return f


def check_model(model):
    """``model`` if it is a :class:`NumericalModel`, else a ``TypeError`` naming the argument."""
    if not isinstance(model, NumericalModel):
        raise ArgumentTypeError(f"model must be a NumericalModel (pendulum.numerical_model(n)), "
                                f"got {type(model).__name__}")
    return model


@lru_cache(maxsize=None)
def _cached_model(n):
    return NumericalModel(n)


def numerical_model(n: int = 2) -> NumericalModel:
    """The numerical model of a cart with ``n`` bars (built once, then cached).

    Parameters
    ----------
    n : int, optional
        Number of bars, ``>= 1``, of any integer type (``numpy.int64`` too);
        2 is the paper's double pendulum.
    """
    # Checked before the cache, which would take 3.0 or True for the cached 3 or 1;
    # a plain int >= 1 skips the check (every public function calls this).
    if type(n) is not int or n < 1:
        n = check_integer("n (number of bars)", n, low=1)
    return _cached_model(n)
