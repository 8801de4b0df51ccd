"""Which velocity constraints integrate: the Frobenius test on Pfaffian constraints ``A(q) q' = 0``.

A constraint on the rates, ``a(q) . q' = 0``, is *holonomic* if some combination of the constraints
is the time derivative of a relation ``h(q) = 0``: then a coordinate can be dropped. The test
(Frobenius; Chow's theorem for the other side) works on the *allowed directions*, the vector fields
``g_i(q)`` with ``A g_i = 0``:

1. take Lie brackets ``[f, g] = (dg/dq) f - (df/dq) g`` of the allowed directions, and of the
   brackets, until the span stops growing (:func:`accessible_directions`);
2. the span's dimension ``r`` is how many directions loops of allowed motions reach; ``n - r``
   combinations of the constraints integrate, the other ``k - (n - r)`` do not
   (:func:`constraint_count`);
3. the combinations that integrate are the covectors ``c^T A`` that vanish on the whole span
   (:func:`integrable_combinations`), and :func:`potential` gives their ``h(q)``.

Everything is SymPy; ranks are generic ranks, evaluated at random points (a rank that drops only on
special configurations, such as a singular pose, is not what decides integrability).

Example: a coin rolling upright, ``x' = r cos(psi) phi'``, ``y' = r sin(psi) phi'``: brackets reach all of
``(x, y, psi, phi)`` (``r = 4``), so neither constraint integrates.
"""
from __future__ import annotations

import random
from dataclasses import dataclass

import sympy as sm

__all__ = ["constraint_matrix", "allowed_directions", "lie_bracket", "accessible_directions",
           "generic_rank", "integrable_combinations", "potential", "constraint_count", "ConstraintCount"]


def _coordinates(q):
    if isinstance(q, (sm.Basic, str)) or not hasattr(q, "__iter__"):
        raise TypeError(f"q must be a sequence of coordinates (symbols or functions of time), got {q!r}")
    q = list(q)
    if not q:
        raise ValueError("q must name at least one coordinate")
    for qi in q:
        if not isinstance(qi, (sm.Symbol, sm.Function)) and not getattr(qi, "is_Function", False):
            raise TypeError(f"each coordinate must be a SymPy symbol or function of time, got {qi!r}")
    return q


def constraint_matrix(constraints, q):
    """``A(q)`` of constraints linear in the rates, ``A(q) q' = 0``.

    Parameters
    ----------
    constraints : sequence of sympy.Expr
        Each ``= 0``, linear and homogeneous in the rates ``q_i'`` (``Derivative(q_i(t), t)``).
    q : sequence
        The coordinates, functions of time (``dynamicsymbols``); plain symbols work too, their rates
        then being the symbols ``<name>_dot``.

    Returns
    -------
    sympy.Matrix
        ``k x n``, in the coordinates (no rates).

    Raises
    ------
    ValueError
        If a constraint is not linear and homogeneous in the rates.
    """
    q = _coordinates(q)
    if isinstance(constraints, sm.Basic) or not hasattr(constraints, "__iter__"):
        raise TypeError("constraints must be a sequence of expressions, each = 0")
    t = sm.Symbol("t")
    rates = [qi.diff(t) if qi.free_symbols & {t} else sm.Symbol(f"{qi}_dot") for qi in q]
    rows = sm.Matrix(list(constraints))
    A = rows.jacobian(rates)
    rest = (rows - A * sm.Matrix(rates)).applyfunc(sm.expand)
    bad = [i for i, r in enumerate(rest) if r != 0]
    if bad or any(a.has(*rates) for a in A):
        raise ValueError(f"constraint {bad[0] if bad else 0} is not linear and homogeneous in the rates "
                         f"{', '.join(str(r) for r in rates)}")
    return A


def allowed_directions(A):
    """The directions the constraints allow: a basis of the null space of ``A(q)``, as columns."""
    basis = sm.Matrix(A).nullspace(simplify=True)
    if not basis:
        raise ValueError("the constraints allow no motion at all (A has full column rank)")
    return [b.applyfunc(sm.simplify) for b in basis]


def lie_bracket(f, g, q):
    """``[f, g] = (dg/dq) f - (df/dq) g`` of two vector fields on the coordinates ``q``."""
    q = _coordinates(q)
    f, g = sm.Matrix(f), sm.Matrix(g)
    if f.shape != (len(q), 1) or g.shape != (len(q), 1):
        raise ValueError(f"f and g must be columns of {len(q)} entries, got shapes {f.shape} and {g.shape}")
    return (g.jacobian(q) * f - f.jacobian(q) * g).applyfunc(_tidy)


def _tidy(expr):
    # trigsimp of the expanded form: enough for the sines and cosines of rolling constraints, and much
    # faster than simplify on every entry of every bracket
    return sm.trigsimp(sm.expand(expr))


def generic_rank(vectors, points=3, seed=0):
    """The rank of the columns ``vectors`` at random values of every symbol in them (the largest of
    ``points`` tries): their rank everywhere but on special configurations."""
    vectors = [sm.Matrix(v) for v in vectors]
    if not vectors:
        return 0
    M = sm.Matrix.hstack(*vectors)
    from sympy.core.function import AppliedUndef

    atoms = sorted(M.atoms(AppliedUndef), key=str) + sorted(M.free_symbols, key=str)
    rng = random.Random(seed)
    best = 0
    for _ in range(points):
        at = {a: sm.Rational(rng.randint(-97, 97), rng.randint(7, 31)) for a in atoms}
        best = max(best, M.xreplace(at).evalf(30).rank(iszerofunc=lambda x: abs(x) < 1e-20))
    return best


def accessible_directions(fields, q, max_depth=4):
    """The allowed directions and their iterated Lie brackets, up to the largest span.

    Parameters
    ----------
    fields : sequence of sympy.Matrix
        Vector fields (columns of ``len(q)`` entries).
    q : sequence
        The coordinates.
    max_depth : int
        The deepest bracket taken (a bracket of brackets of ... ``max_depth`` levels).

    Returns
    -------
    list of sympy.Matrix
        Linearly independent (generically) fields spanning the distribution's involutive closure.
    """
    q = _coordinates(q)
    if not (isinstance(max_depth, int) and 0 <= max_depth <= 10):
        raise ValueError(f"max_depth must be a whole number in [0, 10], got {max_depth!r}")
    basis = []
    for f in fields:
        if generic_rank(basis + [f]) > len(basis):
            basis.append(sm.Matrix(f))
    layer = list(basis)
    for depth in range(max_depth):
        new = []
        for i, f in enumerate(basis):
            for j, g in enumerate(layer):
                if depth == 0 and j <= i:      # [f, f] = 0 and [g, f] = -[f, g]: nothing new
                    continue
                h = lie_bracket(f, g, q)
                if generic_rank(basis + new + [h]) > len(basis) + len(new):
                    new.append(h)
        if not new or len(basis) + len(new) >= len(q):
            basis += new
            break
        basis += new
        layer = new
    return basis[:len(q)]


def integrable_combinations(A, q, max_depth=4, span=None):
    """The combinations ``c(q)^T A(q)`` of the constraints that vanish on every accessible direction.

    Those combinations annihilate an involutive distribution, so each is (up to a factor) the
    differential of a relation ``h(q) = const`` (Frobenius); :func:`potential` finds ``h``.

    Returns
    -------
    list of (sympy.Matrix, sympy.Matrix)
        ``(c, c^T A)``: the combination's weights (``k`` entries) and the one-form it gives (``n`` entries,
        a row).
    """
    q = _coordinates(q)
    A = sm.Matrix(A)
    if span is None:
        span = accessible_directions(allowed_directions(A), q, max_depth)
    AG = (A * sm.Matrix.hstack(*span)).applyfunc(_tidy)
    out = []
    for c in AG.T.nullspace(simplify=True):
        c = c.applyfunc(sm.simplify)
        out.append((c, (c.T * A).applyfunc(sm.simplify)))
    return out


def potential(one_form, q):
    """``h(q)`` with ``dh = w(q) . dq`` for the one-form ``w``, possibly after dividing ``w`` by one of its
    entries (an integrating factor), or ``None`` if neither is closed.

    Returns
    -------
    sympy.Expr or None
        ``h``, zero at ``q = 0`` up to a constant; ``w . q' = 0`` then says ``h(q)`` stays constant.
    """
    q = _coordinates(q)
    w = sm.Matrix(one_form).reshape(len(q), 1)
    candidates = [w] + [(w / e).applyfunc(sm.simplify) for e in w if e != 0 and not e.is_number]
    for v in candidates:
        J = v.jacobian(q)
        if not (J - J.T).applyfunc(sm.simplify).is_zero_matrix:
            continue
        h = sm.Integer(0)
        for qi, vi in zip(q, v):
            h += sm.integrate(sm.simplify(vi - h.diff(qi)), qi)
        return sm.simplify(h)
    return None


@dataclass(frozen=True)
class ConstraintCount:
    """How many velocity constraints integrate (:func:`constraint_count`)."""

    coordinates: int      #: n
    constraints: int      #: k, independent (the rank of A)
    accessible: int       #: r, the dimension reached by allowed motions and their brackets
    holonomic: int        #: n - r: combinations that integrate (a coordinate each can be dropped)
    nonholonomic: int     #: k - (n - r)
    combinations: tuple   #: the integrable one-forms, as rows
    potentials: tuple     #: their h(q) (None where none was found)


def constraint_count(constraints, q, max_depth=4):
    """Count and name the integrable combinations of velocity constraints.

    Parameters
    ----------
    constraints : sequence of sympy.Expr
        Constraints linear in the rates (see :func:`constraint_matrix`).
    q : sequence
        The coordinates, functions of time.
    max_depth : int
        The deepest Lie bracket taken.

    Returns
    -------
    ConstraintCount
    """
    q = _coordinates(q)
    A = constraint_matrix(constraints, q)
    k = generic_rank([A.T[:, i] for i in range(A.rows)])
    span = accessible_directions(allowed_directions(A), q, max_depth)
    r = len(span)
    combos = integrable_combinations(A, q, max_depth, span=span)
    forms = tuple(form for _, form in combos)
    return ConstraintCount(len(q), k, r, len(q) - r, k - (len(q) - r), forms,
                           tuple(potential(f, q) for f in forms))
