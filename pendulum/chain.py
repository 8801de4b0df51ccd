"""A cart carrying a chain of ``n`` uniform bars: parameters, loads and the model in one object.

Nothing here derives anything. The mechanism is :func:`pendulum.symbolic.mechanism.cart_chain`,
its equations come from the same Gibbs-Appell code as the paper's system
(:func:`pendulum.symbolic.gibbs_appell.equations_of_motion`), and the numbers from the
same generated, disk-cached model (:func:`pendulum.numerical_model`). This
module adds what a user of an ``n``-bar chain needs around them:

* :class:`ChainParameters` and :class:`ChainLoads`, validated like
  :class:`pendulum.Parameters` and :class:`pendulum.Loads`, with ``as_tuple()``
  in the order of the mechanism's ``params`` and ``inputs``;
* :func:`chain_model`, one object holding the symbolic equations (derived on
  first use), the numerical model, simulation and linearisation;
* :func:`textbook_cart_pole_accelerations`, the classic cart-pole equations,
  an independent reference for ``n = 1``;
* :func:`expression_size` and :func:`measure_cost`, how the cost of the
  method grows with ``n`` (notebook 07, ``benchmarks/chain_scaling.py``).

State ``y = [x, gamma_1..gamma_n, xdot, gamma_1dot..gamma_ndot]``, absolute
angles, ``gamma = 0`` hanging, ``gamma = pi`` upright (see
:mod:`pendulum.symbolic.mechanism`).
"""
from __future__ import annotations

import math
import re
import time
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from pendulum.model import NumericalModel, numerical_model
from pendulum.parameters import (PAPER, ArgumentTypeError, check_finite_number, check_integer, check_load,
                         check_parameter)

__all__ = [
    "ChainParameters", "ChainLoads", "ChainModel", "chain_model", "paper_bars",
    "textbook_cart_pole_accelerations", "textbook_cart_pole_rhs",
    "expression_size", "measure_cost",
]


def _check_n(n):
    return check_integer("n (number of bars)", n, low=1)


def _sequence(name, values):
    """A tuple from a sequence (a string or a mapping is not a sequence of values)."""
    if isinstance(values, (str, bytes, dict)) or not hasattr(values, "__len__"):
        raise ArgumentTypeError(f"{name} must be a sequence with one value per bar, got {values!r}")
    return tuple(values)


_KINDS = {"m": "mass", "l": "length", "k": "spring", "b": "damper"}


@dataclass(frozen=True, init=False)
class ChainParameters:
    """Parameters of a cart carrying ``n`` uniform bars (SI units).

    Parameters
    ----------
    g : float
        Gravity [m/s^2], in ``[0, 1e3]``.
    ma : float
        Mass of the cart [kg], in ``[1e-6, 1e6]``.
    m : sequence of float
        Masses of bar 1 (at the cart) ... bar n [kg], each in ``[1e-6, 1e6]``; its length is ``n``.
    l : sequence of float
        Lengths of the bars [m], each in ``[1e-6, 1e6]``; same length as ``m``.
    k : sequence of float, optional
        Torsional spring constants of joints 1..n [N m/rad] (joint i joins
        body i-1 and bar i, body 0 being the cart), each in ``[0, 1e6]``; default 0.
    b : sequence of float, optional
        Damping coefficients of joints 1..n [N m s/rad], each in ``[0, 1e6]``; default 0.

    The ranges are :data:`pendulum.parameters.PARAMETER_RANGES`, as for
    :class:`pendulum.Parameters`.

    Raises
    ------
    TypeError
        If a value is not a real number.
    ValueError
        Naming the field (``m2``, ``l3``, ...) and its allowed range.
    """

    g: float
    ma: float
    m: tuple
    l: tuple
    k: tuple
    b: tuple

    def __init__(self, g, ma, m, l, k=None, b=None):
        set_ = lambda name, value: object.__setattr__(self, name, value)
        set_("g", check_parameter("g", g, "g"))
        set_("ma", check_parameter("ma", ma, "mass"))
        m = _sequence("m", m)
        n = len(m)
        if n < 1:
            raise ValueError("m must hold at least one bar mass (n >= 1), got ()")
        values = {"m": m, "l": _sequence("l", l),
                  "k": (0.0,) * n if k is None else _sequence("k", k),
                  "b": (0.0,) * n if b is None else _sequence("b", b)}
        for name, seq in values.items():
            if len(seq) != n:
                raise ValueError(f"{name} must have one value per bar ({n}, as m), got {len(seq)}")
            kind = _KINDS[name]
            set_(name, tuple(check_parameter(f"{name}{i}", v, kind) for i, v in enumerate(seq, start=1)))
        # Kept once: every right-hand-side call needs it.
        set_("_tuple", (self.g, self.ma, *self.m, *self.l, *self.k, *self.b))

    @property
    def n(self):
        """Number of bars."""
        return len(self.m)

    def as_tuple(self):
        """Values in the order of :attr:`pendulum.symbolic.mechanism.Mechanism.params`:
        ``g, ma, m1..mn, l1..ln, k1..kn, b1..bn``."""
        return self._tuple

    def replace(self, **changes):
        """A copy with some values changed, validated again.

        Accepts the fields (``g``, ``ma``, ``m``, ``l``, ``k``, ``b``) and single
        entries by their names (``m2=1.5``, ``k1=10``).
        """
        values = {"g": self.g, "ma": self.ma, "m": list(self.m), "l": list(self.l),
                  "k": list(self.k), "b": list(self.b)}
        entries = {}
        for key, value in changes.items():
            match = re.fullmatch(r"([mlkb])([1-9][0-9]*)", key)
            if key in values:
                values[key] = value
            elif match and int(match.group(2)) <= self.n:
                entries[key] = (match.group(1), int(match.group(2)) - 1, value)
            else:
                raise ValueError(f"unknown parameter {key!r}; allowed: g, ma, m, l, k, b, or "
                                 f"an entry m1..m{self.n}, l1..l{self.n}, k1..k{self.n}, b1..b{self.n}")
        for name, i, value in entries.values():
            seq = list(values[name])
            seq[i] = value
            values[name] = seq
        return ChainParameters(**values)

    @classmethod
    def uniform(cls, n, *, g, ma, m, l, k=0.0, b=0.0):
        """``n`` identical bars of mass ``m`` and length ``l`` (and joints ``k``, ``b``)."""
        _check_n(n)
        return cls(g, ma, (m,) * n, (l,) * n, (k,) * n, (b,) * n)

    @classmethod
    def from_parameters(cls, params):
        """The same values as a :class:`pendulum.Parameters` (the paper's ``n = 2``)."""
        return cls(params.g, params.ma, (params.m1, params.m2), (params.l1, params.l2),
                   (params.k1, params.k2), (params.b1, params.b2))

    def __repr__(self):
        fmt = lambda seq: "(" + ", ".join(f"{v:g}" for v in seq) + ")"
        return (f"ChainParameters(n={self.n}, g={self.g:g}, ma={self.ma:g}, m={fmt(self.m)}, "
                f"l={fmt(self.l)}, k={fmt(self.k)}, b={fmt(self.b)})")


def paper_bars(n):
    """``n`` bars like the paper's (Table 1): cart 1 kg, bars 2 kg and 1 m, g = 9.98, no springs.

    Returns
    -------
    ChainParameters
    """
    return ChainParameters.uniform(n, g=PAPER.g, ma=PAPER.ma, m=PAPER.m1, l=PAPER.l1)


_load = check_load


@dataclass(frozen=True, init=False)
class ChainLoads:
    """Applied loads of an ``n``-bar chain; each a number or a callable ``(t, y) -> float``.

    Parameters
    ----------
    Fk : force on the cart along x [N].
    M : sequence, optional
        Motor torques ``M1..Mn`` of joints 1..n [N m] (bar i receives ``-Mi``,
        body i-1 ``+Mi``, as in :class:`pendulum.Loads`). Empty (the default)
        means no motor torques, for any ``n``.
    Me : torque on the last bar [N m].
    Fex, Fey : force at the end effector (tip of the last bar) [N].

    Raises
    ------
    ValueError
        Naming the load (``ChainLoads.M2``, ...) if a number is not finite.
    """

    Fk: object
    M: tuple
    Me: object
    Fex: object
    Fey: object

    def __init__(self, Fk=0.0, M=(), Me=0.0, Fex=0.0, Fey=0.0):
        set_ = lambda name, value: object.__setattr__(self, name, value)
        set_("Fk", _load("ChainLoads.Fk", Fk))
        set_("M", tuple(_load(f"ChainLoads.M{i}", v)
                        for i, v in enumerate(_sequence("ChainLoads.M", M), start=1)))
        set_("Me", _load("ChainLoads.Me", Me))
        set_("Fex", _load("ChainLoads.Fex", Fex))
        set_("Fey", _load("ChainLoads.Fey", Fey))
        set_("_tuple", (self.Fk, *self.M, self.Me, self.Fex, self.Fey))

    def as_tuple(self):
        """The loads in the order of :attr:`pendulum.symbolic.mechanism.Mechanism.inputs`:
        ``Fk, M1..Mn, Me, Fex, Fey``."""
        return self._tuple

    def for_bars(self, n):
        """The same loads with ``M`` padded to ``n`` zeros if it is empty.

        Raises
        ------
        ValueError
            If ``M`` has neither 0 nor ``n`` entries.
        """
        _check_n(n)
        if not self.M:
            return ChainLoads(self.Fk, (0.0,) * n, self.Me, self.Fex, self.Fey)
        if len(self.M) != n:
            raise ValueError(f"ChainLoads.M must have 0 or {n} entries (one per joint), got {len(self.M)}")
        return self

    @property
    def is_constant(self):
        """No load is a callable."""
        return not any(callable(v) for v in self.as_tuple())


class ChainModel:
    """The cart with ``n`` bars: symbolic equations, numerical model, simulation, linearisation.

    Get one from :func:`chain_model`. Parameters are :class:`ChainParameters`
    (for ``n = 2`` a :class:`pendulum.Parameters` works too: same order);
    loads a :class:`ChainLoads`, a :class:`pendulum.Loads` for ``n = 2``, a
    tuple in the order ``Fk, M1..Mn, Me, Fex, Fey``, or ``None``.

    Attributes
    ----------
    n : int
        Number of bars; ``d = n + 1`` coordinates, state of length ``2 d``.
    numerical : NumericalModel
        The generated model, shared with :func:`pendulum.numerical_model`.
    """

    def __init__(self, n, numerical):
        self.n = n
        self.d = n + 1
        self.numerical = numerical

    def __repr__(self):
        return f"ChainModel(n={self.n})"

    # -- symbolic (imported and derived on first use) -----------------------
    @property
    def mechanism(self):
        """The :class:`pendulum.symbolic.mechanism.Mechanism` (bodies, loads, symbols)."""
        from pendulum.symbolic.mechanism import cart_chain

        return cart_chain(self.n)

    @property
    def equations(self):
        """``(M, f)`` with ``M(q) qdd = f``, by the Gibbs-Appell method (paper eq. 1)."""
        from pendulum.symbolic.gibbs_appell import equations_of_motion

        return equations_of_motion(self.n)

    def kane_equations(self):
        """``(M, f)`` by ``sympy.physics.mechanics.KanesMethod`` (the independent oracle)."""
        from pendulum.symbolic.crosscheck import kane_equations

        return kane_equations(self.n)

    # -- states -----------------------------------------------------------
    def state_names(self):
        """``['x', 'gamma1', ..., 'xdot', 'gamma1dot', ...]``."""
        q = ["x"] + [f"gamma{i}" for i in range(1, self.n + 1)]
        return q + [name + "dot" for name in q]

    def upright(self, x=0.0):
        """All bars straight up (``gamma = pi``), cart at ``x``, at rest."""
        y = np.zeros(2 * self.d)
        y[0] = check_finite_number("x", x)
        y[1:self.d] = math.pi
        return y

    def hanging(self, x=0.0):
        """All bars straight down (``gamma = 0``), cart at ``x``, at rest."""
        y = np.zeros(2 * self.d)
        y[0] = check_finite_number("x", x)
        return y

    # -- argument checks ----------------------------------------------------
    def _params(self, params):
        n = getattr(params, "n", None)
        if n is not None and n != self.n:
            raise ValueError(f"params describe {n} bars, this model has n = {self.n}")
        return params

    def _loads(self, loads):
        return loads.for_bars(self.n) if isinstance(loads, ChainLoads) else loads

    # -- numerical functions (the generated model) --------------------------
    def mass_matrix(self, q, params):
        """``M(q)``, shape ``(d, d)`` or ``(d, d, N)``."""
        return self.numerical.mass_matrix(q, self._params(params))

    def forcing(self, t, y, params, loads=None):
        """``f`` of ``M qdd = f``, shape ``(d,)`` or ``(d, N)``."""
        return self.numerical.forcing(t, y, self._params(params), self._loads(loads))

    def accelerations(self, t, y, params, loads=None):
        """``qdd = M^-1 f``, shape ``(d,)`` or ``(d, N)``."""
        return self.numerical.accelerations(t, y, self._params(params), self._loads(loads))

    def rhs(self, t, y, params, loads=None):
        """``dy/dt``, shape ``(2d,)`` or ``(2d, N)``."""
        return self.numerical.rhs(t, y, self._params(params), self._loads(loads))

    def energy(self, y, params, parts=False):
        """Kinetic + gravitational (zero at the rail) + spring energy [J]; ``(E, T, V)`` with ``parts``."""
        return self.numerical.energy(y, self._params(params), parts=parts)

    def power(self, t, y, params, loads=None):
        """``(P_loads, P_dampers)`` [W] with ``dE/dt = P_loads - P_dampers``."""
        return self.numerical.power(t, y, self._params(params), self._loads(loads))

    def positions(self, q, params):
        """Cart ``A``, bar tips ``P1..Pn`` (``Pn`` is the end effector) and ``CM1..CMn``."""
        return self.numerical.positions(q, self._params(params))

    def simulate(self, y0, t_span, params, loads=None, **options):
        """:func:`pendulum.simulate` on this model (same options and defaults)."""
        from pendulum.simulation import simulate

        return simulate(y0, t_span, self._params(params), self._loads(loads),
                        model=self.numerical, **options)

    def linearize(self, params, y_eq, loads=None, inputs=("Fk",), equilibrium="warn"):
        """:func:`pendulum.linearize` on this model: ``(A, B)`` about ``y_eq``.

        ``inputs`` are names among ``Fk, M1..Mn, Me, Fex, Fey``; ``equilibrium``
        as there (warn if ``y_eq`` is not an equilibrium).
        """
        from pendulum.linearization import linearize

        return linearize(self._params(params), y_eq, self._loads(loads), inputs=inputs,
                         model=self.numerical, equilibrium=equilibrium)


# typed: 3.0 and True must not hit the entries of 3 and 1 and skip the check.
@lru_cache(maxsize=None, typed=True)
def chain_model(n: int) -> ChainModel:
    """The model of a cart carrying ``n`` uniform bars (built once, then shared).

    Parameters
    ----------
    n : int
        Number of bars, ``>= 1``; ``n = 2`` is the paper's double pendulum and
        gives the very model the rest of the package uses.

    Returns
    -------
    ChainModel
        Its numerical model is :func:`pendulum.numerical_model` (generated
        source cached on disk, keyed by a hash of the derivation's source
        files); its symbolic equations are derived on first access.
    """
    checked = _check_n(n)
    if type(n) is not int:  # numpy.int64(3): the very model of 3, shared
        return chain_model(checked)
    return ChainModel(n, numerical_model(n))


# -- the textbook cart-pole, an independent reference for n = 1 --------------

def textbook_cart_pole_accelerations(gamma, gammadot, Fk, g, mc, mp, l, lib=math):
    """``(xddot, gammaddot)`` of the textbook cart-pole, in this package's convention.

    The equations are those of Barto, Sutton and Anderson (1983) as corrected by
    Florian (2007, "Correct equations for the dynamics of the cart-pole
    system"), without friction, for a uniform pole of half-length ``h = l/2``
    and angle ``theta`` from the upward vertical, positive clockwise:

    ``theta'' = (g sin th + cos th (-F - mp h th'^2 sin th)/(mc + mp)) / (h (4/3 - mp cos^2 th/(mc + mp)))``,
    ``x'' = (F + mp h (th'^2 sin th - th'' cos th)) / (mc + mp)``.

    The package's ``gamma`` is measured from the downward vertical,
    counter-clockwise, so ``theta = pi - gamma`` (both put the pole's centre at
    ``x + h sin``), ``theta' = -gamma'`` and ``gamma'' = -theta''``.

    Parameters
    ----------
    gamma, gammadot : float or array or sympy expression
    Fk : force on the cart [N]
    g, mc, mp, l : gravity, cart mass, pole mass, pole length (full length)
    lib : module, optional
        Where ``sin`` and ``cos`` come from: ``math`` (default), ``numpy`` for
        arrays, ``sympy`` for symbols.

    Returns
    -------
    xddot, gammaddot
    """
    h = l / 2
    th = lib.pi - gamma
    thd = -gammadot
    s, c = lib.sin(th), lib.cos(th)
    total = mc + mp
    # Exact 4/3 for SymPy (``Rational``), a float for math and numpy.
    four_thirds = lib.Rational(4, 3) if hasattr(lib, "Rational") else 4 / 3
    temp = (Fk + mp * h * thd**2 * s) / total
    thdd = (g * s - c * temp) / (h * (four_thirds - mp * c**2 / total))
    xdd = temp - mp * h * thdd * c / total
    return xdd, -thdd


def textbook_cart_pole_rhs(t, y, params, Fk=0.0):
    """``dy/dt`` of the textbook cart-pole, state ``[x, gamma, xdot, gammadot]``.

    Parameters
    ----------
    t : float
    y : array_like, shape (4,)
    params : ChainParameters
        One bar; its spring and damper must be zero (the textbook has none).
    Fk : float or callable ``(t, y)``

    Returns
    -------
    ndarray, shape (4,)
    """
    if params.n != 1:
        raise ValueError(f"params must describe one bar (n = 1) for the cart-pole, got n = {params.n}")
    if params.k[0] or params.b[0]:
        raise ValueError("the textbook cart-pole has no joint spring or damper: k1 and b1 must be 0")
    y = np.asarray(y, dtype=float)
    if y.shape != (4,):
        raise ValueError(f"y must have shape (4,), got {y.shape}")
    F = Fk(t, y) if callable(Fk) else Fk
    xdd, gdd = textbook_cart_pole_accelerations(y[1], y[3], F, params.g, params.ma,
                                                params.m[0], params.l[0])
    return np.array([y[2], y[3], xdd, gdd])


# -- cost of the method as n grows ---------------------------------------------

def _lower_and_forcing(n):
    """The expressions the generated ``accelerations`` function computes before its solve."""
    from pendulum.symbolic.gibbs_appell import equations_of_motion

    M, f = equations_of_motion(n)
    d = n + 1
    return [M[i, j] for i in range(d) for j in range(i + 1)] + list(f)


def expression_size(n):
    """Operation counts of the ``n``-bar equations, before and after common subexpressions.

    Counts ``sympy.count_ops`` over the lower triangle of ``M`` and the entries
    of ``f`` (what the generated code evaluates before its ``LDL^T`` solve),
    first as trees, then after ``sympy.cse`` as the code generator calls it
    (the shared subexpressions counted once each). Deterministic.

    Returns
    -------
    before, after : int
    """
    import sympy as sm

    exprs = _lower_and_forcing(_check_n(n))
    before = sum(sm.count_ops(e) for e in exprs)
    replacements, reduced = sm.cse(exprs, symbols=sm.numbered_symbols("_c"), order="none")
    after = sum(sm.count_ops(e) for _, e in replacements) + sum(sm.count_ops(e) for e in reduced)
    return before, after


def _first_call_seconds(fn, n):
    """Seconds to compute ``fn(n)`` from scratch, leaving the result in ``fn``'s cache.

    SymPy's own cache is cleared first. If ``n`` is already in ``fn``'s
    ``lru_cache`` (the call was not a miss), the work is done again through
    ``fn.__wrapped__``, so a cache hit is never reported as a cost.
    """
    from sympy.core.cache import clear_cache

    clear_cache()
    misses = fn.cache_info().misses
    start = time.perf_counter()
    fn(n)
    seconds = time.perf_counter() - start
    if fn.cache_info().misses == misses:
        clear_cache()
        start = time.perf_counter()
        fn.__wrapped__(n)
        seconds = time.perf_counter() - start
    return seconds


def measure_cost(n, *, codegen=False, rhs_calls=2000, repeats=3):
    """Wall-clock cost of each stage for ``n`` bars, never from a cache.

    The mechanism (:func:`~pendulum.symbolic.mechanism.cart_chain`) and its Gibbs-Appell
    equations (:func:`~pendulum.symbolic.gibbs_appell.equations_of_motion`) are timed
    one after the other, each after clearing SymPy's cache and each either as
    the call that fills its ``lru_cache`` or, if that was filled before,
    through ``__wrapped__`` (so calling this twice costs the derivation twice
    but never times a lookup). With ``codegen=True`` the code generation is
    timed too, with ``NumericalModel(n, use_cache=False)`` (no disk cache).

    Parameters
    ----------
    n : int
    codegen : bool, optional
        Also time the code generation (``cse`` and source of every generated
        function: a few seconds for ``n = 5``). Otherwise the right-hand side
        is that of :func:`pendulum.numerical_model` (disk-cached).
    rhs_calls, repeats : int, optional
        The ``solve_ivp`` right-hand side is timed as the best of ``repeats``
        runs of ``rhs_calls`` calls (the best run is the least disturbed by
        other load on the machine).

    Returns
    -------
    dict
        ``n``; ``mechanism_s`` (bodies, points and loads), ``equations_s``
        (Gibbs-Appell, paper eq. 1, expanded), ``derivation_s`` (their sum),
        ``codegen_s`` (``None`` unless ``codegen``), ``rhs_us`` (one call,
        microseconds); ``ops_before``, ``ops_after`` from :func:`expression_size`.
    """
    from pendulum.symbolic.gibbs_appell import equations_of_motion
    from pendulum.symbolic.mechanism import cart_chain

    _check_n(n)
    if rhs_calls < 1 or repeats < 1:
        raise ValueError(f"rhs_calls and repeats must be >= 1, got {rhs_calls}, {repeats}")
    mechanism_s = _first_call_seconds(cart_chain, n)
    equations_s = _first_call_seconds(equations_of_motion, n)
    codegen_s = None
    if codegen:
        from sympy.core.cache import clear_cache

        clear_cache()
        start = time.perf_counter()
        model = NumericalModel(n, use_cache=False)
        codegen_s = time.perf_counter() - start
    else:
        model = numerical_model(n)

    params = ChainParameters.uniform(n, g=9.81, ma=1.0, m=1.0, l=1.0, k=1.0, b=0.1)
    f = model.rhs_function(params)
    y = np.linspace(0.1, 0.9, 2 * (n + 1))
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(rhs_calls):
            f(0.0, y)
        best = min(best, time.perf_counter() - start)
    before, after = expression_size(n)
    return {"n": n, "mechanism_s": mechanism_s, "equations_s": equations_s,
            "derivation_s": mechanism_s + equations_s, "codegen_s": codegen_s,
            "rhs_us": best / rhs_calls * 1e6, "ops_before": before, "ops_after": after}
