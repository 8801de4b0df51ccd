"""Comparing a printed expression with its derived twin: tidy forms, differences, agreement."""
from __future__ import annotations

import sympy as sm
import sympy.physics.mechanics as me

from pendulum.symbolic.mechanism import Mechanism
from pendulum.symbolic.paper.symbols import MECH, N, SPRING_DAMPER

__all__ = ['tidy', 'components', 'difference', 'agrees']

# -- Comparing -------------------------------------------------------------

def tidy(expr, mech: Mechanism = MECH):
    """A readable form of an expression of the mechanism, for display (fast, unlike ``trigsimp``).

    Expands, then folds ``cos a cos b + sin a sin b`` into ``cos(a - b)`` and
    ``sin a cos b - cos a sin b`` into ``sin(a - b)`` for every pair of bar
    angles, then collects the accelerations. The result equals ``expr``.

    Parameters
    ----------
    expr : Expr
    mech : Mechanism

    Returns
    -------
    Expr
    """
    expr = sm.expand(expr)
    angles = mech.q[1:]
    for i, a in enumerate(angles):
        for b in angles[i + 1:]:
            # exact rewrites; the leftover products cancel on expansion when the terms pair up
            expr = sm.expand(expr.subs(sm.cos(a) * sm.cos(b), sm.cos(a - b) - sm.sin(a) * sm.sin(b)))
            expr = sm.expand(expr.subs(sm.sin(a) * sm.cos(b), sm.sin(a - b) + sm.cos(a) * sm.sin(b)))
    return sm.collect(expr, mech.qdd)


def components(vector, frame=N):
    """``[x, y, z]`` components of a vector in ``frame``, expanded and trig-simplified."""
    return sm.Matrix([sm.trigsimp(sm.expand(vector.dot(u))) for u in (frame.x, frame.y, frame.z)])


def difference(printed, derived_value, reading=None):
    """``printed - derived``: components for vectors, an expression for scalars.

    Each entry is exactly ``0`` when the two agree identically (proved by
    expansion or ``sm.simplify``), and a non-zero expression when they do not
    (proved by its value at a generic point), so ``difference(...) == 0``
    decides what ``sm.simplify(printed - derived) == 0`` would.

    Parameters
    ----------
    printed, derived_value : Vector, Matrix or Expr
        Both vectors, both matrices of the same shape, or both scalars.
    reading : dict, optional
        Substitution for the paper's spring-damper symbols ``Ml1, Ml2``
        (default :data:`SPRING_DAMPER`, the package's reading).

    Returns
    -------
    sympy.Matrix or Expr
        ``(3, 1)`` components for vectors, the shape of the inputs for matrices.

    Raises
    ------
    ValueError
        If one is a vector and the other a scalar (the print has a different kind of quantity).
    """
    reading = SPRING_DAMPER if reading is None else reading
    if isinstance(printed, me.Vector) != isinstance(derived_value, me.Vector):
        raise ValueError("printed and derived_value must both be vectors or both scalars, got "
                         f"{type(printed).__name__} and {type(derived_value).__name__}")
    if isinstance(printed, me.Vector):
        diff = printed - derived_value
        return sm.Matrix([_simplified(diff.dot(u).xreplace(reading)) for u in (N.x, N.y, N.z)])
    if isinstance(printed, sm.MatrixBase) or isinstance(derived_value, sm.MatrixBase):
        a, b = sm.Matrix(printed), sm.Matrix(derived_value)
        if a.shape != b.shape:
            raise ValueError(f"printed and derived_value must have the same shape, got {a.shape} and {b.shape}")
        diff = a - b
        return diff.applyfunc(lambda e: _simplified(e.xreplace(reading)))
    return _simplified(sm.sympify(printed - derived_value).xreplace(reading))


def _simplified(expr):
    """``expr`` expanded: exactly ``0`` if it is identically zero, else a non-zero expression.

    Most differences vanish on expansion. For the others a numerical value at
    one generic point decides: a value clearly away from zero proves the
    expression is not identically zero (no need for ``simplify``'s time);
    only a value near zero calls ``sm.simplify`` to prove it is zero.
    """
    # doit evaluates the print's sin(pi - gamma2); trig=True opens cos(g1 - g2) into products
    expr = sm.expand(expr.doit(), trig=True)
    if expr == 0:
        return expr
    try:
        value = _value_at_generic_point(expr)
    except TypeError:  # something left that is not a number: let simplify decide
        return sm.simplify(expr)
    if abs(value) > 1e-9:
        return sm.factor_terms(expr)
    return sm.simplify(expr)


def _value_at_generic_point(expr):
    from sympy.core.function import AppliedUndef

    values = (0.31 + 0.173 * k for k in range(10**6))
    # Derivatives before the functions they contain; xreplace matches whole subtrees.
    derivatives = sorted(expr.atoms(sm.Derivative), key=str)
    expr = expr.xreplace({d: next(values) for d in derivatives})
    expr = expr.xreplace({f: next(values) for f in sorted(expr.atoms(AppliedUndef), key=str)})
    expr = expr.xreplace({s: next(values) for s in sorted(expr.free_symbols, key=str)})
    return complex(expr.evalf())


def agrees(printed, derived_value, reading=None):
    """Whether a printed quantity equals the derived one (a vector never equals a scalar)."""
    try:
        d = difference(printed, derived_value, reading)
    except ValueError:
        return False
    return d == sm.zeros(*d.shape) if isinstance(d, sm.MatrixBase) else d == 0
