"""Small pieces of symbolic algebra the Gibbs-Appell method is fast with: the same results as SymPy's own
calls, term for term, at a fraction of their cost (``benchmarks/derivations.py`` times the method against
``KanesMethod``).

Each one avoids what costs in SymPy: building 3 x 3 matrices for every dot product of two vectors
(:class:`Dots`), and differentiating with respect to functions of time instead of plain symbols
(:func:`rate`, :func:`jacobian`); :func:`pythagoras` finds a rotation's determinant without ``trigsimp``.
"""
from __future__ import annotations

import sympy as sm
import sympy.physics.mechanics as me
from sympy.core.function import AppliedUndef

__all__ = ["Dots", "rate", "jacobian", "pythagoras"]

_t = me.dynamicsymbols._t


class Dots:
    """``a.dot(b)`` for Vectors, term for term what ``Vector.dot`` computes, without building its matrices.

    ``Vector.dot`` multiplies a row, a 3 x 3 direction cosine matrix and a column as
    SymPy matrices for every pair of frames; here the cosines of each pair of frames
    are looked up once and the sums written out, which is most of a derivation's time saved.
    """

    def __init__(self):
        self._cosines = {}

    def __call__(self, a, b):
        terms = []
        for ca, fa in a.args:
            for cb, fb in b.args:
                if fa == fb:
                    terms += [cb[i] * ca[i] for i in range(3)]
                    continue
                D = self._cosines.get((fb, fa))
                if D is None:
                    D = self._cosines[(fb, fa)] = fb.dcm(fa).tolist()
                terms += [sm.Add(*[cb[i] * D[i][j] for i in range(3)]) * ca[j] for j in range(3)]
        return sm.Add(*terms)


def rate(expr, rates):
    """``d expr/dt`` by the chain rule through plain stand-ins for its functions of time.

    The same as ``expr.diff(t)``; SymPy differentiates with respect to a plain symbol
    far faster than with respect to a function of ``t``. ``rates`` caches each
    function's rate (``{f: f'}``) from one call to the next.
    """
    expr = sm.sympify(expr)
    funcs = expr.atoms(sm.Derivative) | {f for f in expr.atoms(AppliedUndef) if f.args == (_t,)}
    if not funcs:
        return expr.diff(_t)
    stand = {f: sm.Dummy() for f in sorted(funcs, key=sm.default_sort_key)}
    plain = expr.xreplace(stand)  # a Derivative is replaced whole, before the function inside it
    for f in stand:
        if f not in rates:
            rates[f] = f.diff(_t)
    rate = sm.Add(*[plain.diff(d) * rates[f] for f, d in stand.items()]) + plain.diff(_t)
    return rate.xreplace({d: f for f, d in stand.items()})


def jacobian(matrix, variables):
    """``matrix.jacobian(variables)`` for rates and speeds (functions of t), through plain stand-ins for them."""
    stand = {v: sm.Dummy() for v in variables}
    return matrix.xreplace(stand).jacobian(list(stand.values())).xreplace({d: v for v, d in stand.items()})


def pythagoras(expr):
    """``expr`` simplified: the number it is once ``sin(x)**2 = 1 - cos(x)**2`` (as a rotation's determinant
    usually is, and cheaply found), else ``trigsimp(expr)``."""
    reduced = sm.expand(expr.replace(lambda e: e.is_Pow and e.exp == 2 and isinstance(e.base, sm.sin),
                                     lambda e: 1 - sm.cos(e.base.args[0]) ** 2))
    return reduced if reduced.is_number else sm.trigsimp(expr)
