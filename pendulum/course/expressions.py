"""Comparing a student's SymPy expression with the expected one (the ``"expression"`` kind of
:mod:`pendulum.course.exercises`).

Both sides are first written in the same names (:func:`standard_form`):

* functions of time and their ``Derivative`` objects become plain symbols (``gamma_1(t)`` ->
  ``gamma_1``, ``alpha'`` -> ``alpha_dot``), every symbol loses its assumptions;
* names are compared without underscores and braces, so the paper's ``m2`` is ``m_2``;
* an exercise's kinematic equations replace a coordinate's rates by its speed (``alpha_dot`` ->
  ``omega_a``, ``alpha_ddot`` -> ``omega_a_dot``), and its aliases rename the notebook's variable
  names (``m_bar`` -> ``m``).

Then the difference is simplified (cheaply: expansion, bounded in size) and, if that does not
prove it zero, evaluated at random points (:func:`differing_point`) drawn so that every branch is
reached: angles over more than a full turn and both signs, the other symbols over three decades and
both signs -- but for those the expected expression declares positive (``positive=True``: the
package's masses and lengths), drawn positive, so that ``sqrt(g/l)`` and ``sqrt(g)/sqrt(l)`` agree
as they do for a real pendulum. An answer with ``Abs(cos(gamma_1 - gamma_2))`` or
``sqrt(gamma_1**2)`` for ``gamma_1`` is therefore refused; :func:`what_differs` says how it differs (a sign, one term's
sign, an absolute value or case split the expected expression does not have, or the values at a
point).
"""
from __future__ import annotations

import math
import re

import numpy as np

__all__ = ["standard_form", "canonical_name", "positive_names", "same_expression", "differing_point", "what_differs",
           "POINTS", "ANGLE_RANGE", "DECADES"]

#: How many random points an expression is evaluated at.
POINTS = 16
#: Angles (symbols inside a trigonometric function) are drawn from ``[-ANGLE_RANGE, ANGLE_RANGE]`` rad.
ANGLE_RANGE = 2.5 * math.pi
#: Other symbols are ``+-10**u``, ``u`` uniform in ``[-DECADES/2, DECADES/2]`` (lengths, masses, speeds).
DECADES = 3.0
#: Working precision of the evaluation [decimal digits]: far above float's, so that an expanded
#: form whose large terms cancel is not refused for rounding.
DIGITS = 30
#: Relative tolerance of the comparison at a point (the values are computed, and compared, at
#: :data:`DIGITS` digits, so an answer is refused only for a difference far above rounding).
RTOL = 1e-18


def canonical_name(name):
    """The name a symbol is compared by: without ``_``, ``{``, ``}``, ``\\`` and spaces; a trailing
    ``'`` reads ``dot`` (``"m_2"``, ``"m2"`` and ``"m_{2}"`` are one name; ``L`` and ``l`` differ)."""
    name = str(name)
    primes = len(name) - len(name.rstrip("'"))
    return re.sub(r"[_{}\\\s]", "", name.rstrip("'")) + "d" * primes + ("ot" if primes else "")


def _time_functions_to_symbols(expr):
    """``expr`` with functions of time (and their derivatives) as plain symbols: ``alpha(t)`` ->
    ``alpha``, ``Derivative(alpha(t), t)`` -> ``alpha_dot``, twice -> ``alpha_ddot``; every symbol
    assumption-free."""
    import sympy as sm
    from sympy.core.function import AppliedUndef

    expr = sm.sympify(expr)
    derivs = sorted(expr.atoms(sm.Derivative), key=lambda d: -d.derivative_count)
    subs = {}
    for d in derivs:
        f = d.expr
        name = getattr(getattr(f, "func", None), "__name__", str(f))
        subs[d] = sm.Symbol(name + "_" + "d" * d.derivative_count + "ot")
    expr = expr.xreplace(subs)
    expr = expr.xreplace({f: sm.Symbol(f.func.__name__) for f in expr.atoms(AppliedUndef)})
    return expr.xreplace({s: sm.Symbol(s.name) for s in expr.free_symbols if isinstance(s, sm.Symbol)})


def _renames(kinematics=(), aliases=()):
    """Canonical name -> canonical name: each coordinate's rates to its speed's (``alpha' = omega_a``
    gives ``alphadot -> omegaa``, ``alphaddot -> omegaadot``), and the aliases."""
    out = {}
    for coordinate, speed in kinematics:
        c, s = canonical_name(coordinate), canonical_name(speed)
        out[c + "dot"] = s
        out[c + "ddot"] = s + "dot"
        out[c + "dddot"] = s + "ddot"
    for old, new in aliases:
        out[canonical_name(old)] = canonical_name(new)
    return out


def standard_form(expr, kinematics=(), aliases=(), like=None):
    """``expr`` in plain symbols, compared by canonical name, with the kinematic equations substituted.

    Parameters
    ----------
    expr : sympy.Expr
        An expression, possibly in functions of time and their ``Derivative`` objects.
    kinematics : sequence of (str, str)
        ``(coordinate, speed)``: the kinematic equation ``coordinate' = speed``.
    aliases : sequence of (str, str)
        ``(name, expected name)``: another name a student may use for a symbol.
    like : sympy.Expr, optional
        The expected expression in standard form: a symbol whose canonical name (:func:`canonical_name`)
        is one of ``like``'s takes ``like``'s symbol (``m2`` becomes ``m_2``).

    Returns
    -------
    sympy.Expr
        In assumption-free symbols, named as in ``like`` (or ``expr`` itself) where the names agree.
    """
    import sympy as sm

    expr = _time_functions_to_symbols(expr)
    renames = _renames(kinematics, aliases)
    names = {canonical_name(speed) + "d" * k + ("ot" if k else ""): speed + ("_" + "d" * k + "ot" if k else "")
             for _, speed in kinematics for k in range(3)}
    names |= {canonical_name(s.name): s.name for s in (expr if like is None else like).free_symbols}
    subs = {}
    for s in expr.free_symbols:
        name = canonical_name(s.name)
        target = renames.get(name, name)
        subs[s] = sm.Symbol(names.get(target, s.name if target == name else target))
    return expr.xreplace(subs)


def positive_names(expr, kinematics=(), aliases=()):
    """The names, in :func:`standard_form`, of the symbols ``expr`` declares positive (``positive=True``)."""
    import sympy as sm

    expr = sm.sympify(expr)
    positive = [s for s in expr.free_symbols if isinstance(s, sm.Symbol) and s.is_positive]
    renames = _renames(kinematics, aliases)
    return frozenset(renames.get(canonical_name(s.name), canonical_name(s.name)) for s in positive)


def _angles(*exprs):
    """The symbols inside a trigonometric function of any of ``exprs``."""
    from sympy.functions.elementary.hyperbolic import HyperbolicFunction
    from sympy.functions.elementary.trigonometric import TrigonometricFunction

    out = set()
    for expr in exprs:
        for f in expr.atoms(TrigonometricFunction, HyperbolicFunction):
            out |= f.free_symbols
    return out


def _points(symbols, angles, count, positive=frozenset(), seed=20261223):
    """``count`` random points: angles up to :data:`ANGLE_RANGE` in size, of both signs; the others over
    :data:`DECADES` decades around 1, of both signs unless their canonical name is in ``positive``."""
    rng = np.random.default_rng(seed)
    for _ in range(count):
        point = {}
        for s in symbols:
            if s in angles:
                point[s] = rng.uniform(-ANGLE_RANGE, ANGLE_RANGE)
            else:
                sign = rng.choice((-1.0, 1.0))
                point[s] = (1.0 if canonical_name(s.name) in positive else sign) * 10.0 ** rng.uniform(
                    -DECADES / 2, DECADES / 2)
        yield point


def _evaluator(symbols, expr):
    """A function of a point giving ``expr``'s value as an mpmath complex at :data:`DIGITS` digits."""
    import mpmath
    import sympy as sm

    try:
        f = sm.lambdify(symbols, expr, "mpmath")
    except Exception:  # an atom lambdify cannot print: evaluate by substitution
        f = None

    def value(point):
        with mpmath.workdps(DIGITS):
            if f is not None:
                try:
                    return mpmath.mpc(f(*(mpmath.mpf(point[s]) for s in symbols)))
                except (TypeError, NameError):
                    pass
            v = sm.N(expr.xreplace({s: sm.Float(point[s], DIGITS) for s in symbols}), DIGITS)
            return mpmath.mpc(complex(v))
    return value


def _values(a, e, count=POINTS, positive=frozenset()):
    """``[(point, a's value, e's value)]`` at ``count`` random points where both are finite (points
    at a pole are skipped, at most as many again are drawn)."""
    import mpmath

    symbols = sorted(a.free_symbols | e.free_symbols, key=lambda s: s.name)
    fa, fe = _evaluator(symbols, a), _evaluator(symbols, e)
    out = []
    for point in _points(symbols, _angles(a, e), 2 * count, positive):
        try:
            va, ve = fa(point), fe(point)
        except (ZeroDivisionError, ValueError, OverflowError):
            continue
        if all(mpmath.isfinite(v.real) and mpmath.isfinite(v.imag) for v in (va, ve)):
            out.append((point, va, ve))
        if len(out) == count:
            break
    if not out:
        raise ZeroDivisionError("no point where both expressions are finite")
    return out


def _precise(function):
    """``function`` run at :data:`DIGITS` digits: every sum and product of the values too, not only their
    evaluation (a value negated at 15 digits is no longer exactly opposite)."""
    import functools

    @functools.wraps(function)
    def run(*args, **kwargs):
        import mpmath

        with mpmath.workdps(DIGITS):
            return function(*args, **kwargs)
    return run


def _agree(x, y):
    import mpmath

    return abs(x - y) <= RTOL * max(abs(x), abs(y)) + mpmath.mpf(10) ** (5 - DIGITS)


def _cheaply_zero(d, limit=400):
    """Whether ``d`` simplifies to zero by expansion (tried only on short expressions: never hangs)."""
    import sympy as sm

    if d == 0:
        return True
    if sm.count_ops(d) > limit:
        return False
    try:
        return sm.expand(sm.expand_trig(d)) == 0
    except Exception:
        return False


@_precise
def differing_point(a, e, count=POINTS, positive=frozenset()):
    """A point where ``a`` and ``e`` (in standard form) differ, as ``(point, a value, e value)``, or
    ``None`` if they agree (symbolically, or at ``count`` random points: equality with probability one).
    ``positive``: the names drawn positive only (:func:`positive_names` of the expected expression).

    Raises
    ------
    ZeroDivisionError
        If neither expression can be evaluated at any point drawn.
    """
    if _cheaply_zero(a - e):
        return None
    for point, va, ve in _values(a, e, count, positive):
        if not _agree(va, ve):
            return point, va, ve
    return None


def same_expression(a, e, count=POINTS, positive=frozenset()):
    """Whether ``a`` and ``e`` (in standard form) are equal: :func:`differing_point` finds none."""
    return differing_point(a, e, count, positive) is None


#: Functions that make an expression non-smooth or split it into cases.
def _kinks(expr):
    import sympy as sm

    found = set(expr.atoms(sm.Abs, sm.Piecewise, sm.sign, sm.Heaviside, sm.Max, sm.Min))
    for p in expr.atoms(sm.Pow):
        base, power = p.as_base_exp()
        # sqrt(x**2), (x**4)**(1/4), ...: |x| in disguise
        if isinstance(base, sm.Pow) and base.exp.is_even and (power * base.exp).is_integer:
            found.add(p)
    return found


def _show_point(point, digits=3):
    return ", ".join(f"{s} = {v:.{digits}g}" for s, v in sorted(point.items(), key=lambda kv: kv[0].name))


def _show_value(v):
    v = complex(v)
    return f"{v.real:.6g}" if abs(v.imag) <= 1e-12 * max(1.0, abs(v.real)) else f"{v.real:.6g}{v.imag:+.6g}j"


@_precise
def what_differs(a, e, point=None, positive=frozenset()):
    """Why ``a`` is not ``e`` (both in standard form), in words: the whole sign, one term's sign, an
    absolute value or case split that ``e`` does not have, or their values at a point.

    ``point`` is :func:`differing_point`'s result (computed if not given)."""
    import sympy as sm

    if point is None:
        point = differing_point(a, e, positive=positive)
    if point is None:
        return "equal"
    values = _values(a, e, positive=positive)
    if all(_agree(va, -ve) for _, va, ve in values):
        return "the sign of the whole expression is wrong"
    terms = list(dict.fromkeys(sm.Add.make_args(sm.expand(e)) + sm.Add.make_args(sm.expand(sm.expand_trig(e)))))
    if 1 < len(terms) <= 40:
        fe_terms = [_evaluator(sorted(a.free_symbols | e.free_symbols, key=lambda s: s.name), t) for t in terms]
        for t, ft in zip(terms, fe_terms):
            try:
                if all(_agree(va, ve - 2 * ft(p)) for p, va, ve in values):
                    return f"the sign of the term {sm.sstr(t)} is wrong"
            except (ZeroDivisionError, ValueError, OverflowError):
                continue
    kinks = sorted((sm.sstr(k) for k in _kinks(a) - _kinks(e)), key=len)
    where, va, ve = point
    at = f"at {_show_point(where)} yours is {_show_value(va)}, the expected {_show_value(ve)}"
    if kinks:
        return (f"your expression has {kinks[0]}, an absolute value or a case split that the expected "
                f"expression does not have; they differ ({at})")
    return f"not equal to the expected expression ({at})"
