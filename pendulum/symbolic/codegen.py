"""Turn SymPy expressions into straight-line Python functions, once.

``lambdify`` plus ``numpy.linalg.solve`` costs 15-25 us a call for this model,
mostly in array construction; a straight-line function over Python floats,
with common subexpressions shared (``cse``) and the small symmetric solve
``M qdd = f`` unrolled as an LDL^T factorisation, costs a few microseconds.
:func:`model_module` writes the functions of the ``n``-bar model as the text of
a Python module that imports ``sin``, ``cos`` from :mod:`math`;
:mod:`pendulum.generated` imports it and rebinds the same functions to NumPy's
``sin``, ``cos`` for a batch of states (every operation is elementwise).
"""
from __future__ import annotations

import numbers

import sympy as sm
from sympy.printing.pycode import PythonCodePrinter

__all__ = ["function_source", "ldl_solve_source", "model_sources", "model_module"]

#: The functions the generated code may call: module globals that :mod:`pendulum.generated`
#: binds to :mod:`math` (floats) or NumPy (arrays). :func:`model_module` checks the code uses no other.
GLOBALS = ("cos", "sin", "tan")


class _Printer(PythonCodePrinter):
    """Prints ``sin(x)`` rather than ``math.sin(x)``; the namespace decides which."""

    def _print_known_func(self, expr):
        name = type(expr).__name__
        return f"{name}({', '.join(self._print(a) for a in expr.args)})"

    _print_sin = _print_cos = _print_tan = _print_known_func

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.as_base_exp()
        if exp == 2:  # x*x is faster than x**2 for floats and arrays alike
            b = self.parenthesize(base, 1000)
            return f"{b}*{b}"
        if exp == -1:
            return f"1/{self.parenthesize(base, 1000)}"
        return super()._print_Pow(expr, rational=rational)


_printer = _Printer({"fully_qualified_modules": False, "standard": "python3"})


def _names(symbols):
    return [str(s) for s in symbols]


def function_source(name, args, outputs, extra_lines=(), returns=None):
    """Source of ``def name(*args)`` computing ``outputs`` with shared subexpressions.

    Parameters
    ----------
    name : str
    args : list of Symbol
        Positional arguments, in order.
    outputs : list of Expr
        Expressions to compute; stored in variables ``_o0, _o1, ...``.
    extra_lines : list of str, optional
        Code appended after the outputs (for example an unrolled solve).
    returns : str, optional
        The return expression; default is the tuple of outputs.
    """
    replacements, reduced = sm.cse(list(outputs), symbols=sm.numbered_symbols("_c"), order="none")
    lines = [f"def {name}({', '.join(_names(args))}):"]
    for sym, expr in replacements:
        lines.append(f"    {sym} = {_printer.doprint(expr)}")
    for i, expr in enumerate(reduced):
        lines.append(f"    _o{i} = {_printer.doprint(expr)}")
    lines.extend("    " + line for line in extra_lines)
    if returns is None:
        returns = "(" + "".join(f"_o{i}, " for i in range(len(reduced))) + ")"
    lines.append(f"    return {returns}")
    return "\n".join(lines) + "\n"


def ldl_solve_source(d, M, f, out):
    """Lines solving ``M a = f`` for a symmetric positive definite ``d x d`` ``M``.

    ``M(i, j)`` and ``f(i)`` give the variable names of the entries (lower
    triangle used); the solution is stored in ``out(i)``. Straight-line LDL^T
    (no square roots, no pivoting: a mass matrix is positive definite).
    """
    lines = []
    L = lambda i, j: f"_L{i}_{j}"
    D = lambda i: f"_D{i}"
    for j in range(d):
        acc = " - ".join([M(j, j)] + [f"{L(j, k)}*{L(j, k)}*{D(k)}" for k in range(j)])
        lines.append(f"{D(j)} = {acc}")
        for i in range(j + 1, d):
            acc = " - ".join([M(i, j)] + [f"{L(i, k)}*{L(j, k)}*{D(k)}" for k in range(j)])
            lines.append(f"{L(i, j)} = ({acc})/{D(j)}")
    for i in range(d):  # forward: L z = f
        acc = " - ".join([f(i)] + [f"{L(i, k)}*_z{k}" for k in range(i)])
        lines.append(f"_z{i} = {acc}")
    for i in reversed(range(d)):  # diagonal and backward: L^T a = D^-1 z
        acc = " - ".join([f"_z{i}/{D(i)}"] + [f"{L(k, i)}*{out(k)}" for k in range(i + 1, d)])
        lines.append(f"{out(i)} = {acc}")
    return lines


def _plain_symbols(mech):
    """Map the dynamic symbols to plain symbols usable as Python argument names."""
    base = ["x"] + [f"gamma{i}" for i in range(1, mech.n + 1)]
    q = [sm.Symbol(b) for b in base]
    u = [sm.Symbol(b + "dot") for b in base]
    a = [sm.Symbol(b + "ddot") for b in base]
    mapping = {}
    for dyn, plain in zip(mech.qdd, a):
        mapping[dyn] = plain
    for dyn, plain in zip(mech.qd, u):
        mapping[dyn] = plain
    for dyn, plain in zip(mech.q, q):
        mapping[dyn] = plain
    return q, u, a, mapping


def model_sources(n):
    """Generate the source of every numerical function of the ``n``-bar model.

    Returns
    -------
    sources : dict
        Function name -> source of its ``def``.
    points : list of str
        The points ``positions`` returns, in order.
    """
    from pendulum.symbolic.gibbs_appell import equations_of_motion
    from pendulum.symbolic.mechanism import cart_chain

    mech = cart_chain(n)
    M, f = equations_of_motion(n)
    q, u, a, plain = _plain_symbols(mech)
    M = M.xreplace(plain)
    f = f.xreplace(plain)
    d = n + 1
    P, L = list(mech.params), list(mech.inputs)
    src = {}

    lower = [(i, j) for i in range(d) for j in range(i + 1)]
    index = {ij: k for k, ij in enumerate(lower)}
    Mname = lambda i, j: f"_o{index[(max(i, j), min(i, j))]}"
    fname = lambda i: f"_o{len(lower) + i}"
    solve = ldl_solve_source(d, Mname, fname, lambda i: f"_a{i}")
    src["accelerations"] = function_source(
        "accelerations", q + u + L + P, [M[i, j] for i, j in lower] + list(f),
        extra_lines=solve, returns="(" + "".join(f"_a{i}, " for i in range(d)) + ")")
    src["mass_matrix"] = function_source("mass_matrix", q + P, list(M))
    src["forcing"] = function_source("forcing", q + u + L + P, list(f))

    T = mech.kinetic_energy().xreplace(plain)
    V = mech.potential_energy().xreplace(plain)
    src["energy"] = function_source("energy", q + u + P, [T + V, T, V])
    src["power"] = function_source(
        "power", q + u + L + P,
        [mech.load_power().xreplace(plain), mech.damper_power().xreplace(plain)])

    O, N = mech.points["O"], mech.N
    names = ["A"] + [f"P{i}" for i in range(1, n + 1)] + [f"CM{i}" for i in range(1, n + 1)]
    coords = []
    for name in names:
        r = mech.points[name].pos_from(O)
        coords += [r.dot(N.x).xreplace(plain), r.dot(N.y).xreplace(plain)]
    src["positions"] = function_source("positions", q + P, coords)

    # Linearisation: d(qdd)/dy = M^-1 (df/dy - d(M a)/dy |_a), B = M^-1 df/dinputs.
    Ma = M * sm.Matrix(a)
    y = q + u
    J = f.jacobian(y) - Ma.jacobian(y)
    Bf = f.jacobian(L)
    src["jacobians"] = function_source(
        "jacobians", q + u + a + L + P, list(M) + list(J) + list(Bf))
    return src, names


def model_module(n, keys):
    """The text of the module ``chain<n>.py``: every function of the ``n``-bar model.

    ``keys`` (name -> value, e.g. ``{"KEY": ...}``) become string constants at the
    top, which :mod:`pendulum.generated` checks before it imports the module.
    """
    sources, points = model_sources(n)
    used = set()
    for name, src in sources.items():
        (code,) = [c for c in compile(src, name, "exec").co_consts if hasattr(c, "co_names")]
        used.update(code.co_names)
    if not used <= set(GLOBALS):
        raise ValueError(f"generated code calls {sorted(used - set(GLOBALS))}, not in codegen.GLOBALS")
    lines = [
        f'"""The numerical functions of the {n}-bar cart model, generated from its Gibbs-Appell equations.',
        "",
        "Generated by ``python -m pendulum.regenerate`` (pendulum.symbolic.codegen): do not edit.",
        "pendulum.generated uses it only while KEY (or EXACT_KEY, the same hash over the exact bytes)",
        "is the key of the current derivation; it calls these functions on floats and rebinds them",
        "to NumPy's sin, cos for arrays.",
        '"""',
    ]
    if used:
        lines.append(f"from math import {', '.join(sorted(used))}")
    lines.append("")
    lines += [f'{name} = "{value}"' for name, value in keys.items()]
    lines.append(f"NAMES = {tuple(sources)!r}")
    lines.append(f"POINTS = {tuple(points)!r}")
    for src in sources.values():
        lines += ["", "", src.rstrip("\n")]
    return "\n".join(lines) + "\n"


# -- how big the generated code's input is ----------------------------------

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

    if isinstance(n, bool) or not isinstance(n, numbers.Integral) or n < 1:
        raise ValueError(f"n (number of bars) must be an integer >= 1, got {n!r}")
    exprs = _lower_and_forcing(int(n))
    before = sum(sm.count_ops(e) for e in exprs)
    replacements, reduced = sm.cse(exprs, symbols=sm.numbered_symbols("_c"), order="none")
    after = sum(sm.count_ops(e) for _, e in replacements) + sum(sm.count_ops(e) for e in reduced)
    return before, after
