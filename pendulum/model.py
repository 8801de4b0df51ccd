"""The one numerical model of a cart with ``n`` bars, and the functions of the package on it.

:class:`Model` holds the functions generated from the Gibbs-Appell equations
(:mod:`pendulum.generated`, :mod:`pendulum.symbolic`) for one ``n``; every
function here takes the model from ``params.n``, so the same call works for the
paper's two bars and for three (``pendulum.rhs(t, y, pendulum.paper_bars(3))``).

Argument convention, everywhere in the package: what the function acts on
first (``t, y``, ``q``, a state ``y_eq``, a gain ``K``), then ``params``, then
``loads``; options by keyword. States are ``y = [x, gamma1..gamman, xdot,
gamma1dot..gammandot]``, absolute angles, ``gamma = 0`` hanging, ``pi`` upright;
the cart's position is measured from the origin, and :func:`upright` and
:func:`hanging` put it there unless told otherwise (``upright(2, x=1.0)`` is
the paper's LQR target).
"""
from __future__ import annotations

import math
import warnings
from functools import lru_cache

import numpy as np

from pendulum.checks import (ArgumentTypeError, check_choice, check_flag, check_integer, check_names,
                             check_number, check_state, check_time)
from pendulum.generated import MAX_BARS, check_bars, load
from pendulum.parameters import PAPER, Loads, Parameters, check_load, evaluate_loads

__all__ = ["Model", "model_for", "model_of", "MAX_BARS", "rhs", "forcing", "accelerations", "mass_matrix", "energy", "power",
           "positions", "linearize", "inverse_dynamics", "upright", "hanging", "state_names",
           "NotAnEquilibriumWarning", "equilibrium_residual"]

# A state is taken as an equilibrium when its offset estimate (equilibrium_residual) is
# under this, in the state's own units (m, rad): far above the rounding of an exact
# equilibrium (the paper's upright has sin(pi) = 1.2e-16: offset 1e-16 rad) or of
# one found by a root finder (notebook 04's settled state: 3e-17 rad), and far
# below any offset that changes A visibly (a spring k1 = 5 at upright: 0.4 rad).
_EQUILIBRIUM_TOL = 1e-8
_EQUILIBRIUM_CHOICES = ("warn", "raise", "ignore")


class NotAnEquilibriumWarning(UserWarning):
    """:func:`linearize` (or an LQR design) was asked about a state that is not an equilibrium."""


def state_names(n=2):
    """``['x', 'gamma1', ..., 'gamman', 'xdot', 'gamma1dot', ...]``: the names of the state's entries."""
    n = check_integer("n (number of bars)", n, low=1)
    q = ["x"] + [f"gamma{i}" for i in range(1, n + 1)]
    return q + [name + "dot" for name in q]


def _rest_state(n, x, angle):
    n = check_integer("n (number of bars)", n, low=1)
    y = np.zeros(2 * (n + 1))
    y[0] = check_number("x", x, unit="m")
    y[1:n + 1] = angle
    return y


def upright(n=2, x=0.0):
    """All ``n`` bars straight up (``gamma = pi``), at rest, the cart at ``x`` [m] (default the origin).

    Returns
    -------
    ndarray, shape (2(n+1),)
    """
    return _rest_state(n, x, math.pi)


def hanging(n=2, x=0.0):
    """All ``n`` bars straight down (``gamma = 0``), at rest, the cart at ``x`` [m] (default the origin).

    Returns
    -------
    ndarray, shape (2(n+1),)
    """
    return _rest_state(n, x, 0.0)


class Model:
    """The cart with ``n`` bars: fast numerical functions generated from its equations.

    Get one from :func:`model_for` (or let the functions of :mod:`pendulum`
    take it from ``params.n``); do not build it yourself. The state is
    ``y = [q, qdot]`` of length ``2 d``, ``d = n + 1``; parameters a
    :class:`pendulum.Parameters` with ``n`` bars; loads a :class:`pendulum.Loads`,
    a tuple in the order ``Fk, M1..Mn, Me, Fex, Fey``, or ``None``.

    Attributes
    ----------
    n, d : int
        Number of bars and of coordinates.
    input_names, state_names : tuple of str
    point_names : tuple of str
        The points :meth:`positions` returns.
    """

    def __init__(self, n, use_cache=True):
        self.n = n
        self.d = n + 1
        self.n_params = 2 + 4 * n
        self.n_inputs = n + 4
        code = load(n, use_cache)
        self.code = code
        self.point_names = tuple(code.point_names)
        self.input_names = ("Fk", *[f"M{i}" for i in range(1, n + 1)], "Me", "Fex", "Fey")
        self.state_names = tuple(state_names(n))
        self._shape = (2 * self.d,)
        self.scalar_code = code.math
        self._numpy = code.numpy

    def __repr__(self):
        return f"Model(n={self.n})"

    # -- symbolic (imported and derived on first use) -----------------------
    @property
    def mechanism(self):
        """The :class:`pendulum.symbolic.mechanism.Mechanism` (bodies, loads, symbols)."""
        from pendulum.symbolic.mechanism import cart_chain

        return cart_chain(self.n)

    # -- argument handling -------------------------------------------------
    def parameter_values(self, params):
        """``params`` checked and flat, in the order the generated code takes (``Parameters.as_tuple``)."""
        if type(params) is Parameters and len(params.m) == self.n:  # the usual case, cheaply
            return params.as_tuple()
        if not isinstance(params, Parameters):
            raise ArgumentTypeError(f"params must be a Parameters object, got {type(params).__name__}")
        if params.n != self.n:
            raise ValueError(f"params describe {params.n} bars, this model has n = {self.n}")
        return params.as_tuple()

    def load_values(self, loads):
        """``loads`` (a ``Loads``, a tuple or ``None``) checked and flat, one entry per input."""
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
                L = loads.as_tuple(self.n)
            except AttributeError:
                raise ArgumentTypeError(f"loads must be a Loads object, a tuple or None, "
                                        f"got {type(loads).__name__}") from None
        if len(L) != self.n_inputs:
            raise ValueError(f"loads has {len(L)} entries, the {self.n}-bar model needs {self.n_inputs} "
                             f"({', '.join(self.input_names)})")
        return L

    def checked_state(self, y, name="y", size=None):
        """``y`` as a state (or a batch of states) of this model, checked (``pendulum.checks.check_state``)."""
        return check_state(name, y, 2 * self.d if size is None else size)

    def _evaluate_loads(self, loads, t, y):
        if type(t) is not float:  # checked even when no load reads it: a bad t is a bug upstream
            t = check_time("t", t, y.shape[1] if y.ndim == 2 else None)
        if type(loads) is Loads and loads.is_constant:  # the usual case: numbers, flattened once per n
            return loads.as_tuple(self.n)
        return evaluate_loads(self.load_values(loads), t, y, self.input_names)

    def _coords(self, q):
        return self.checked_state(q, "q", self.d)

    def _call(self, name, y, *rest):
        """Evaluate a generated function on one state (floats) or a batch (arrays)."""
        if y.ndim == 1:
            return np.array(self.scalar_code[name](*y.tolist(), *rest), dtype=float)
        out = self._numpy[name](*y, *rest)
        return np.stack(np.broadcast_arrays(*out, np.empty(y.shape[1:])))[:-1]

    # -- states ------------------------------------------------------------
    def upright(self, x=0.0):
        """:func:`pendulum.upright` for this ``n``."""
        return upright(self.n, x)

    def hanging(self, x=0.0):
        """:func:`pendulum.hanging` for this ``n``."""
        return hanging(self.n, x)

    # -- public functions --------------------------------------------------
    def mass_matrix(self, q, params):
        """``M(q)``, shape ``(d, d)`` (or ``(d, d, N)`` for a batch)."""
        q = self._coords(q)
        out = self._call("mass_matrix", q, *self.parameter_values(params))
        return out.reshape((self.d, self.d) + q.shape[1:])

    def forcing(self, t, y, params, loads=None):
        """``f(q, qdot, t)`` with ``M qddot = f``; shape ``(d,)`` or ``(d, N)``."""
        y = self.checked_state(y)
        L = self._evaluate_loads(loads, t, y)
        return self._call("forcing", y, *L, *self.parameter_values(params))

    def accelerations(self, t, y, params, loads=None):
        """``qddot = M^-1 f``; shape ``(d,)`` or ``(d, N)``."""
        y = self.checked_state(y)
        L = self._evaluate_loads(loads, t, y)
        return self._call("accelerations", y, *L, *self.parameter_values(params))

    def rhs(self, t, y, params, loads=None):
        """``dy/dt = [qdot, qddot]``; shape ``(2d,)`` or ``(2d, N)``."""
        if type(y) is np.ndarray and y.dtype.char == "d" and y.shape == self._shape:  # one state, cheaply
            s = y.tolist()
            if not all(map(math.isfinite, s)):
                raise ValueError(f"y must be finite, got {s}")
        else:
            y = self.checked_state(y)
            s = y.tolist() if y.ndim == 1 else None
        L = self._evaluate_loads(loads, t, y)
        p = self.parameter_values(params)
        if s is not None:
            return np.array(s[self.d:] + list(self.scalar_code["accelerations"](*s, *L, *p)))
        return np.concatenate([y[self.d:], self._call("accelerations", y, *L, *p)])

    def energy(self, y, params, parts=False):
        """Kinetic + gravitational (zero at the rail) + spring energy.

        With ``parts=True`` returns ``(E, T, V)``.
        """
        parts = check_flag("parts", parts)
        y = self.checked_state(y)
        E, T, V = self._call("energy", y, *self.parameter_values(params))
        return (E, T, V) if parts else E

    def power(self, t, y, params, loads=None):
        """``(P_loads, P_dampers)``: power of the applied loads and the (non-negative)
        power dissipated in the joint dampers, so ``dE/dt = P_loads - P_dampers``."""
        y = self.checked_state(y)
        L = self._evaluate_loads(loads, t, y)
        return self._call("power", y, *L, *self.parameter_values(params))

    def positions(self, q, params):
        """Coordinates of the cart ``A``, the bar tips ``P1..Pn`` (``Pn`` is the end
        effector E) and the mass centres ``CM1..CMn``: a dict of arrays ``(2,)`` or ``(2, N)``."""
        q = self._coords(q)
        xy = self._call("positions", q, *self.parameter_values(params))
        return {name: xy[2 * k: 2 * k + 2] for k, name in enumerate(self.point_names)}

    def jacobians(self, y_eq, params, loads=None, t=0.0):
        """Jacobians ``A = d rhs/d y`` and ``B = d rhs/d inputs`` at ``y_eq`` (every input; no checks
        that ``y_eq`` is an equilibrium: :meth:`linearize` does those).

        From the symbolic Jacobians of ``f`` and ``M qddot`` (generated code), not
        finite differences. ``B`` has one column per input, in the order of the
        mechanism's inputs (``Fk`` first). ``y_eq`` need not be an equilibrium:
        the accelerations there are used.
        """
        y, p, L = self._point(y_eq, params, loads, t)
        return self._jacobians(y, p, L)

    def _point(self, y_eq, params, loads, t=0.0):
        """``y_eq``, the parameter tuple and the loads evaluated there, each checked once."""
        y = check_state("y_eq", y_eq, 2 * self.d, batch=False)
        return y, self.parameter_values(params), tuple(self._evaluate_loads(loads, t, y))

    def _jacobians(self, y, p, L):
        s = y.tolist()
        a = self.scalar_code["accelerations"](*s, *L, *p)
        return self.state_space(np.array(self.scalar_code["jacobians"](*s, *a, *L, *p)))

    def state_space(self, entries, inputs=None):
        """``A``, ``B`` from the generated ``jacobians``' entries: ``A = [[0, I], M^-1 J]``, ``B = [0, M^-1 df/dL]``.

        The one place that knows the generated function's layout (``M``, then ``J = df/d(q, qdot)``, then
        ``df/dL``, each row by row), for one state or a batch.

        Parameters
        ----------
        entries : ndarray, shape (E,) or (P, E)
            What ``code.numpy["jacobians"]`` (or the scalar version) returns at a state, or at ``P`` states.
        inputs : int, optional
            Keep only the first ``inputs`` columns of ``B`` (the cart force alone: 1); default all.

        Returns
        -------
        A : ndarray, shape (2d, 2d) or (P, 2d, 2d)
        B : ndarray, shape (2d, k) or (P, 2d, k)
        """
        d, k = self.d, self.n_inputs if inputs is None else inputs
        lead = entries.shape[:-1]
        M = entries[..., : d * d].reshape(*lead, d, d)
        J = entries[..., d * d: 3 * d * d].reshape(*lead, d, 2 * d)
        Bf = entries[..., 3 * d * d:].reshape(*lead, d, self.n_inputs)[..., :k]
        A = np.zeros(lead + (2 * d, 2 * d))
        A[..., :d, d:] = np.eye(d)
        A[..., d:, :] = np.linalg.solve(M, J)
        B = np.zeros(lead + (2 * d, k))
        B[..., d:, :] = np.linalg.solve(M, Bf)
        return A, B

    def _residual(self, y, p, L, A):
        """:func:`equilibrium_residual` on checked values."""
        d = self.d
        s = y.tolist()
        r = np.array(s[d:] + list(self.scalar_code["accelerations"](*s, *L, *p)))
        r[0] = r[d] = 0.0
        offset = float(np.abs(np.linalg.lstsq(A, r, rcond=None)[0]).max())
        k = int(np.argmax(np.abs(r)))
        names = [v + "dot" for v in self.state_names[:d]] + [v + "ddot" for v in self.state_names[:d]]
        return offset, names[k], float(r[k])

    def scalar_function(self, name):
        """The generated function ``name`` (one of ``code.names``) on Python floats.

        Positional arguments as in its source (``q..., [qdot...,] [inputs...,] params...``);
        for callers that evaluate one state at a time in a hot loop and check
        their arguments once themselves.
        """
        if name not in self.code.names:
            raise ValueError(f"name must be one of {sorted(self.code.names)}, got {name!r}")
        return self.scalar_code[name]

    def actuator_matrix(self, params):
        """``G`` with ``f(q, qdot, loads) = f(q, qdot, 0) + G [Fk, M1, ..., Mn]``, shape ``(d, d)``.

        The cart force and the joint motors enter ``f`` through partial
        velocities that do not depend on the state (the cart's x and each
        bar's angular rate), so ``G`` is a constant, found exactly from ``f``
        at unit loads rather than typed by hand.
        """
        p = self.parameter_values(params)
        forcing = self.scalar_code["forcing"]
        zero = [0.0] * (2 * self.d)
        f_ref = np.array(forcing(*zero, *(0.0,) * self.n_inputs, *p))
        G = np.empty((self.d, self.d))
        for j in range(self.d):
            unit = [0.0] * self.n_inputs
            unit[j] = 1.0
            G[:, j] = np.array(forcing(*zero, *unit, *p)) - f_ref
        return G

    def inverse_dynamics_function(self, params):
        """A fast ``tau(q, qd, qdd) -> (Fk, M1, ..., Mn)`` on Python floats, ``params`` checked once, here.

        :meth:`inverse_dynamics` for one instant at a time, in a hot loop (a
        load evaluated at every step): ``tau = G^-1 (M(q) qdd - f(q, qd, 0))``
        with the constant actuator matrix ``G`` (:meth:`actuator_matrix`).
        ``q``, ``qd`` and ``qdd`` are sequences of ``d`` floats, unchecked.
        """
        p = self.parameter_values(params)
        mass, forcing = self.scalar_code["mass_matrix"], self.scalar_code["forcing"]
        zero = (0.0,) * self.n_inputs
        G = np.linalg.inv(self.actuator_matrix(params)).tolist()
        d = self.d
        rows = range(d)

        def tau(q, qd, qdd):
            m = mass(*q, *p)
            f = forcing(*q, *qd, *zero, *p)
            r = [sum(m[d * i + j] * qdd[j] for j in rows) - f[i] for i in rows]
            return tuple(sum(G[i][j] * r[j] for j in rows) for i in rows)

        return tau

    def rhs_function(self, params, loads=None):
        """A fast ``f(t, y)`` for ``solve_ivp``: arguments checked once, here.

        Accepts a state of shape ``(2d,)``; with ``batch=N`` use
        :meth:`batch_rhs_function`.
        """
        p = self.parameter_values(params)
        L = self.load_values(loads)
        acc = self.scalar_code["accelerations"]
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
        p = self.parameter_values(params)
        L = self.load_values(loads)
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

    def linearize(self, y_eq, params, loads=None, *, inputs=("Fk",), equilibrium="warn"):
        """:func:`pendulum.linearize` on this model."""
        check_choice("equilibrium", equilibrium, _EQUILIBRIUM_CHOICES)
        cols = check_names("inputs", inputs, self.input_names)
        y, p, L = self._point(y_eq, params, loads)
        A, B = self._jacobians(y, p, L)
        if not (np.all(np.isfinite(A)) and np.all(np.isfinite(B))):
            raise ValueError(f"the linearisation at y_eq is not finite: the model cannot be evaluated there "
                             f"(largest |y_eq| = {np.abs(y).max():.3g}); "
                             "check y_eq, the parameters and the loads")
        if equilibrium != "ignore":
            offset, name, rate = self._residual(y, p, L, A)
            if offset > _EQUILIBRIUM_TOL:
                message = (f"y_eq is not an equilibrium of these parameters and loads: the bars are not "
                           f"at rest there ({name} = {rate:.3g}), as if the state were off by about "
                           f"{offset:.3g} (m, rad or their rates); A and B describe motion near a moving "
                           "state. Pass equilibrium='ignore' if that is meant")
                if equilibrium == "raise":
                    raise ValueError(message)
                warnings.warn(message, NotAnEquilibriumWarning, stacklevel=_caller_level())
        return A, B[:, cols]

    def inverse_dynamics(self, q, qd, qdd, params):
        """:func:`pendulum.inverse_dynamics` on this model."""
        d = self.d
        q = self.checked_state(q, "q", d)
        qd = self.checked_state(qd, "qd", d)
        qdd = self.checked_state(qdd, "qdd", d)
        if not (q.shape == qd.shape == qdd.shape):
            raise ValueError(f"q, qd and qdd must have the same shape, got {q.shape}, {qd.shape}, {qdd.shape}")
        y = np.concatenate([q, qd])
        f0 = self.forcing(0.0, y, params, (0.0,) * self.n_inputs)
        Mqdd = np.einsum("ij...,j...->i...", self.mass_matrix(q, params), qdd)
        return np.linalg.solve(self.actuator_matrix(params), Mqdd - f0)


def model_for(n=2):
    """The model of a cart with ``n`` bars (built once, then shared).

    Parameters
    ----------
    n : int, optional
        Number of bars, ``1 <= n <= MAX_BARS`` (10), of any integer type; 2 is the
        paper's double pendulum. ``n <= 5`` is shipped; a larger ``n`` is derived
        with SymPy on first use (announced with its expected time, then cached
        on disk).

    Returns
    -------
    Model
    """
    # Checked before the cache: an unhashable n ([]) is named, not a bare TypeError from
    # lru_cache, and 3.0 or True cannot hit the entries of 3 and 1; numpy.int64(3) gets
    # the very model of 3.
    return _shared_model(check_bars(n))


@lru_cache(maxsize=None)
def _shared_model(n):
    return Model(n)


def model_of(params, name="params"):
    """The model of ``params``'s bars: the one check every public function makes of ``params``.

    Parameters
    ----------
    params : Parameters
    name : str, optional
        The argument's name in the message.

    Returns
    -------
    Model

    Raises
    ------
    ArgumentTypeError
        (a ``TypeError``) naming ``name`` if ``params`` is not a :class:`Parameters`.
    ValueError
        If it has more than :data:`MAX_BARS` bars.
    """
    if type(params) is not Parameters and not isinstance(params, Parameters):
        raise ArgumentTypeError(f"{name} must be a Parameters object, got {type(params).__name__}")
    model = _BY_N.get(len(params.m))  # the hot path: one dict lookup
    if model is None:
        n = check_bars(len(params.m), "params.n (number of bars)")
        model = _BY_N[n] = _shared_model(n)
    return model


_BY_N = {}


def mass_matrix(q, params=PAPER):
    """Mass matrix ``M(q)`` of ``M(q) qddot = f``.

    Parameters
    ----------
    q : array_like, shape (d,) or (d, N)
        Coordinates ``[x, gamma1, ..., gamman]``, ``d = n + 1``; or ``N`` of them.
    params : Parameters, optional
        Default: the paper's Table 1.

    Returns
    -------
    ndarray, shape (d, d) or (d, d, N)
    """
    return model_of(params).mass_matrix(q, params)


def forcing(t, y, params=PAPER, loads=None):
    """Forcing ``f`` of ``M(q) qddot = f(q, qdot, t)``.

    Parameters
    ----------
    t : float
    y : array_like, shape (2d,) or (2d, N)
    params : Parameters, optional
    loads : Loads, tuple or None, optional

    Returns
    -------
    ndarray, shape (d,) or (d, N)
    """
    return model_of(params).forcing(t, y, params, loads)


def accelerations(t, y, params=PAPER, loads=None):
    """``qddot = M^-1 f``: shape ``(d,)`` or ``(d, N)`` (arguments as :func:`forcing`)."""
    return model_of(params).accelerations(t, y, params, loads)


def rhs(t, y, params=PAPER, loads=None):
    """``dy/dt = [qdot, qddot]`` of the state.

    Parameters
    ----------
    t : float
    y : array_like, shape (2d,) or (2d, N)
    params : Parameters, optional
    loads : Loads, tuple or None, optional

    Returns
    -------
    ndarray, shape (2d,) or (2d, N)
    """
    model = _BY_N.get(len(params.m)) if type(params) is Parameters else None  # the hot path, inlined
    return (model or model_of(params)).rhs(t, y, params, loads)


def energy(y, params=PAPER, parts=False):
    """Kinetic + gravitational (zero at the rail's height) + spring energy [J].

    Parameters
    ----------
    y : array_like, shape (2d,) or (2d, N)
    params : Parameters, optional
    parts : bool, optional
        Return ``(E, T, V)`` instead of ``E``.

    Returns
    -------
    float or ndarray of shape (N,)
    """
    return model_of(params).energy(y, params, parts=parts)


def power(t, y, params=PAPER, loads=None):
    """``(P_loads, P_dampers)`` [W], so that ``dE/dt = P_loads - P_dampers``.

    ``P_loads`` is the power of the applied loads; ``P_dampers`` the
    (non-negative) power the joint dampers dissipate.
    """
    return model_of(params).power(t, y, params, loads)


def positions(q, params=PAPER):
    """Coordinates of the cart ``A``, the bar tips ``P1..Pn`` (``Pn`` is the end
    effector E) and the mass centres ``CM1..CMn``: a dict of arrays ``(2,)`` or ``(2, N)``."""
    return model_of(params).positions(q, params)


def equilibrium_residual(y, params=PAPER, loads=None, *, A=None):
    """How far ``y`` is from an equilibrium: ``(offset, name, rate)``.

    ``rate`` is the largest entry of ``dy/dt`` at ``y`` that must vanish and
    ``name`` its component (``"gamma1ddot"``, ``"gamma2dot"``, ...); ``offset``
    estimates the state change that would cancel them, the least-squares
    ``|A^+ dy/dt|`` (so it is in the state's units and does not depend on the
    size of the masses or of gravity). ``A`` is the Jacobian at ``y`` if known.

    The cart's ``xdot`` and ``xddot`` are left out: ``x`` and ``xdot`` appear
    nowhere in the equations (a shift or a steady drift of the whole system
    changes nothing), so bars at rest relative to a cart that moves or
    accelerates uniformly (notebook 04's settled state under ``Fex``) have the
    same ``A`` all along and are an equilibrium for linearisation.
    """
    model = model_of(params)
    y, p, L = model._point(y, params, loads)
    if A is None:
        A, _ = model._jacobians(y, p, L)
    return model._residual(y, p, L, A)


def linearize(y_eq=None, params=PAPER, loads=None, *, inputs=("Fk",), equilibrium="warn"):
    """``(A, B)`` of ``d(dy)/dt = A dy + B du`` about ``y_eq``.

    ``A`` and ``B`` come from the symbolic Jacobians of ``f`` and ``M qddot``
    (``qddot`` held at its value at ``y_eq``), evaluated by generated code.

    Parameters
    ----------
    y_eq : array_like, shape (2d,), optional
        State to linearise about; default :func:`upright` (``x`` does not
        enter the equations, so the cart's position does not matter).
    params : Parameters, optional
    loads : Loads, optional
        Loads held during linearisation (default none).
    inputs : sequence of str, optional
        Which loads are inputs (columns of ``B``): names among
        ``"Fk", "M1", ..., "Mn", "Me", "Fex", "Fey"`` (a sequence: one name
        is ``("Fk",)``, not ``"Fk"``).
    equilibrium : {"warn", "raise", "ignore"}, optional
        What to do if ``y_eq`` is not an equilibrium of ``params`` and
        ``loads`` (the bars accelerate or turn there: a spring ``k1 > 0`` at
        upright, a state along a trajectory): issue a
        :class:`NotAnEquilibriumWarning` (default), raise ``ValueError``, or
        accept it (the Jacobian along a trajectory). The message says by how
        much. A cart moving or accelerating uniformly under bars at rest
        relative to it counts as an equilibrium (see :func:`equilibrium_residual`).

    Returns
    -------
    A : ndarray, shape (2d, 2d)
    B : ndarray, shape (2d, len(inputs))
    """
    model = model_of(params)
    return model.linearize(model.upright() if y_eq is None else y_eq, params, loads,
                           inputs=inputs, equilibrium=equilibrium)


def inverse_dynamics(q, qd, qdd, params=PAPER):
    """Actuator loads ``(Fk, M1, ..., Mn)`` that give the accelerations ``qdd``.

    Solves ``M(q) qdd = f(q, qd, loads)`` for the actuated loads, with the
    other loads (``Me, Fex, Fey``) zero and springs and dampers from
    ``params``. The loads enter ``f`` linearly, so the actuator map is found
    exactly from ``f`` at unit loads (:meth:`Model.actuator_matrix`), not typed by hand.

    Parameters
    ----------
    q, qd, qdd : array_like, shape (d,) or (d, N)
        Coordinates, speeds and accelerations (``d = n + 1``); a batch of
        ``N`` instants at once.
    params : Parameters, optional

    Returns
    -------
    ndarray, shape (d,) or (d, N)
        ``[Fk, M1, ..., Mn]``.
    """
    return model_of(params).inverse_dynamics(q, qd, qdd, params)


def _caller_level():
    """``stacklevel`` pointing at the first frame outside the package, so the
    warning shows the user's line (linearize is also reached via lqr_gain)."""
    import sys

    frame, level = sys._getframe(2), 2
    while frame is not None and frame.f_globals.get("__name__", "").startswith("pendulum."):
        frame, level = frame.f_back, level + 1
    return level
