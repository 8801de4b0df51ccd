"""Exercises with checks: ``check("03.1", answer_03_1)`` says whether an answer is right.

Every exercise of the series is a row of :data:`REGISTRY`: an id ``"NN.K"``
(notebook ``NN``, exercise ``K``), what kind of answer it expects (a number, a
whole number, an array of a given shape, True/False, one of a few words, a
SymPy expression), a tolerance, a hint, and a function that computes the
expected value *when the check runs*, from the package or from an analytic
formula -- never a number copied from an earlier output. So if the model
changes, the exercises follow it, and ``tests/test_exercises.py`` holds the
analytic ones against the package.

:func:`check` prints one line that starts with ``[NN.K] correct``,
``[NN.K] not yet`` or ``[NN.K] no answer yet`` (the notebooks' tests look for
these words), followed by what was wrong -- the type, the shape, how far off
the value is, a known slip (a wrong sign, a common mistake) -- and the hint. It
returns ``True`` or ``False`` and never raises on whatever a student passes.

Adding an exercise is a decorated function::

    @exercise("03.1", kind="number", unit="J", rtol=1e-3,
              hint="E = T + V, V = 0 at the rail; at rest T = 0.")
    def _energy_at_rest():
        '''Energy of the resting state with bar 1 horizontal.'''
        import pendulum as pd
        return pd.energy(np.array([0, np.pi / 2, 0, 0, 0, 0]), pd.PAPER)

The cell convention that goes with it (question, answer stub, hidden
solution, check) is in ``CONTRIBUTING.md``; ``python -m pendulum.course lint``
checks a notebook against it.
"""
from __future__ import annotations

import math
import numbers
import re
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

__all__ = ["Exercise", "REGISTRY", "exercise", "register", "check", "expected", "hint", "ids",
           "KINDS", "answer_variable"]

#: Answer kinds :func:`check` knows how to compare.
KINDS = ("number", "integer", "array", "bool", "choice", "expression")

_ID = re.compile(r"^(\d\d)\.(\d+)$")


@dataclass(frozen=True)
class Exercise:
    """One exercise: what is asked, how the answer is computed and compared.

    Attributes
    ----------
    id : str
        ``"NN.K"``: notebook ``NN``, exercise ``K``.
    solve : callable
        ``solve() -> expected value``, computed when the check runs.
    kind : str
        One of :data:`KINDS`.
    question : str
        One line saying what is asked (the notebook's markdown cell says it in full).
    hint : str
        Shown after a wrong answer.
    unit : str
        Unit of the answer, for the messages (``""`` if none).
    rtol, atol : float
        The answer is right if ``|answer - expected| <= atol + rtol |expected|``
        (entry by entry for arrays).
    shape : tuple of int or None
        The expected shape (``kind="array"``); checked against ``solve()`` by the tests.
    unordered : bool
        For arrays: the order of the entries does not matter (eigenvalues).
    choices : tuple of str
        For ``kind="choice"``: the words a student may answer.
    mistakes : tuple of (callable, str)
        Known slips: ``(wrong_value_function, message)``; if an answer matches a
        wrong value, the message says which slip it probably is.
    """

    id: str
    solve: Callable[[], object]
    kind: str
    question: str = ""
    hint: str = ""
    unit: str = ""
    rtol: float = 1e-6
    atol: float = 0.0
    shape: tuple | None = None
    unordered: bool = False
    choices: tuple = ()
    mistakes: tuple = field(default=())

    @property
    def notebook(self):
        """The two-digit number of the notebook the exercise belongs to."""
        return self.id.split(".")[0]

    def describe(self):
        """What kind of answer is expected, in words."""
        unit = f" [{self.unit}]" if self.unit else ""
        if self.kind == "number":
            return f"a number{unit}"
        if self.kind == "integer":
            return "a whole number"
        if self.kind == "array":
            shape = "" if self.shape is None else f" of shape {self.shape}"
            order = ", in any order" if self.unordered else ""
            return f"an array{shape}{unit}{order}"
        if self.kind == "bool":
            return "True or False"
        if self.kind == "choice":
            return "one of " + ", ".join(repr(c) for c in self.choices)
        return "a SymPy expression"


#: All exercises, by id.
REGISTRY: dict[str, Exercise] = {}


def register(id, solve, kind, **options):
    """Add an exercise to :data:`REGISTRY` and return it.

    Parameters
    ----------
    id : str
        ``"NN.K"``, unique.
    solve : callable
        Computes the expected value (called at check time).
    kind : str
        One of :data:`KINDS`.
    **options
        The other fields of :class:`Exercise`.

    Returns
    -------
    Exercise

    Raises
    ------
    ValueError
        On a malformed or duplicate id, an unknown kind, or a negative tolerance.
    """
    if not isinstance(id, str) or not _ID.match(id):
        raise ValueError(f"exercise id must look like 'NN.K' (for example '03.1'), got {id!r}")
    if id in REGISTRY:
        raise ValueError(f"exercise id {id!r} is already registered")
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
    for name in ("rtol", "atol"):
        value = options.get(name, 0.0)
        if not (isinstance(value, numbers.Real) and value >= 0 and math.isfinite(value)):
            raise ValueError(f"{name} must be a finite number >= 0, got {value!r}")
    if kind == "choice" and not options.get("choices"):
        raise ValueError("kind='choice' needs choices=(...)")
    if "shape" in options and options["shape"] is not None:
        options["shape"] = tuple(options["shape"])
    if not options.get("question") and solve.__doc__:
        options["question"] = " ".join(solve.__doc__.split())
    ex = Exercise(id=id, solve=solve, kind=kind, **options)
    REGISTRY[id] = ex
    return ex


def exercise(id, kind, **options):
    """Decorator form of :func:`register`: the decorated function is ``solve``
    and its docstring the question."""
    def wrap(solve):
        register(id, solve, kind, **options)
        return solve
    return wrap


def ids():
    """The registered ids, sorted."""
    return sorted(REGISTRY, key=lambda i: tuple(int(p) for p in i.split(".")))


def answer_variable(id):
    """The stub variable a notebook uses for exercise ``id``: ``"03.1" -> "answer_03_1"``."""
    return "answer_" + id.replace(".", "_")


def expected(id):
    """The expected answer of exercise ``id`` (for instructors and tests).

    Raises
    ------
    ValueError
        If ``id`` is not registered.
    """
    return _get(id).solve()


def hint(id):
    """The hint of exercise ``id``."""
    return _get(id).hint


def _get(id):
    try:
        return REGISTRY[id]
    except (KeyError, TypeError):
        raise ValueError(f"unknown exercise id {id!r}; registered: {', '.join(ids())}") from None


# --------------------------------------------------------------------------- checking

class _Wrong(Exception):
    """Raised inside a comparison with the student-facing reason."""


def _show(value, limit=60):
    """A short, safe description of whatever the student passed."""
    try:
        text = repr(value)
    except Exception:  # a broken __repr__ must not break the check
        text = f"<{type(value).__name__} object>"
    text = " ".join(re.sub(r" at 0x[0-9a-fA-F]+", "", text).split())  # one line, no address
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _fmt(x, digits=6):
    if isinstance(x, complex) or np.iscomplexobj(x):
        x = complex(x)
        if x.imag == 0:
            return f"{x.real:.{digits}g}"
        return f"{x.real:.{digits}g}{x.imag:+.{digits}g}j"
    return f"{float(x):.{digits}g}"


def _digits_to_show(rel):
    """Enough significant digits that a value off by the fraction ``rel`` does
    not print the same as the expected one."""
    if not rel > 0:
        return 6
    return int(min(15, max(6, math.ceil(-math.log10(rel)) + 2)))


def _is_sympy(value):
    return type(value).__module__.startswith("sympy")


def _as_number(value, *, allow_complex=False):
    """A Python float (or complex) from a student's scalar answer, or :class:`_Wrong`."""
    if isinstance(value, (bool, np.bool_)):
        raise _Wrong(f"expected a number, got the boolean {value!r}")
    if isinstance(value, (str, bytes)):
        raise _Wrong(f"expected a number, got the text {_show(value)}: remove the quotes")
    if _is_sympy(value):
        free = getattr(value, "free_symbols", set())
        if free:
            names = ", ".join(sorted(str(s) for s in free))
            raise _Wrong(f"expected a number, got a SymPy expression in {names}: "
                         "substitute the values (.subs({...})) and convert with float(...)")
    if isinstance(value, (list, tuple, dict, set)):
        raise _Wrong(f"expected a single number, got a {type(value).__name__} {_show(value)}")
    if isinstance(value, np.ndarray):
        if value.size != 1:
            raise _Wrong(f"expected a single number, got an array of shape {value.shape}")
        return _as_number(value.reshape(-1)[0].item(), allow_complex=allow_complex)
    try:
        z = complex(value)
    except Exception:
        raise _Wrong(f"expected a number, got {type(value).__name__} {_show(value)}") from None
    if not (math.isfinite(z.real) and math.isfinite(z.imag)):
        raise _Wrong(f"expected a finite number, got {_show(value)}")
    if allow_complex:
        return z
    if z.imag != 0:
        raise _Wrong(f"expected a real number, got the complex number {_fmt(z)}")
    return z.real


def _close(a, e, ex):
    return abs(a - e) <= ex.atol + ex.rtol * abs(e)


def _mistake(answer_value, ex, compare):
    """The message of a known slip the answer matches, or ``None``."""
    for wrong, message in ex.mistakes:
        try:
            if compare(answer_value, wrong()):
                return message
        except Exception:  # a mistake that cannot be evaluated is just not matched
            continue
    return None


def _check_number(answer, e, ex):
    a = _as_number(answer)
    e = float(e)
    if _close(a, e, ex):
        return
    slip = _mistake(a, ex, lambda x, w: _close(x, float(w), ex))
    if slip:
        raise _Wrong(slip)
    if e != 0 and _close(-a, e, ex):
        raise _Wrong("the size is right but the sign is wrong: check the sign convention")
    unit = f" {ex.unit}" if ex.unit else ""
    if e == 0:
        raise _Wrong(f"your value {_fmt(a)}{unit} should be zero (within {_fmt(ex.atol)})")
    rel = (a - e) / abs(e)
    direction = "too large" if rel > 0 else "too small"
    raise _Wrong(f"your value {_fmt(a, _digits_to_show(abs(rel)))}{unit} is {direction} "
                 f"by about {abs(rel) * 100:.2g} %")


def _check_integer(answer, e, ex):
    if isinstance(answer, (bool, np.bool_)):
        raise _Wrong(f"expected a whole number, got the boolean {answer!r}")
    a = _as_number(answer)
    if a != round(a):
        raise _Wrong(f"expected a whole number, got {_fmt(a)}")
    e = int(e)
    if int(round(a)) == e:
        return
    slip = _mistake(int(round(a)), ex, lambda x, w: x == int(w))
    if slip:
        raise _Wrong(slip)
    raise _Wrong(f"{int(round(a))} is {'too many' if a > e else 'too few'}")


def _as_array(answer, shape, complex_ok):
    if isinstance(answer, (str, bytes, bool, np.bool_)) or answer is None:
        raise _Wrong(f"expected an array of shape {shape}, got {type(answer).__name__} {_show(answer)}")
    if _is_sympy(answer):
        free = getattr(answer, "free_symbols", set())
        if free:
            names = ", ".join(sorted(str(s) for s in free))
            raise _Wrong(f"expected numbers, got SymPy entries in {names}: substitute the values")
    try:
        a = np.array(answer, dtype=complex)
    except Exception:
        raise _Wrong(f"expected an array of numbers of shape {tuple(shape)}; your {type(answer).__name__} "
                     "has entries that are not numbers, or rows of different lengths") from None
    if a.shape != tuple(shape):
        if a.size == int(np.prod(shape)):
            raise _Wrong(f"expected shape {tuple(shape)}, got shape {a.shape}: "
                         "the right number of entries, arranged differently (np.reshape?)")
        raise _Wrong(f"expected shape {tuple(shape)}, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise _Wrong("some entries are not finite (nan or inf)")
    if not complex_ok:
        if np.any(a.imag != 0):
            raise _Wrong("expected real numbers, some entries are complex")
        return a.real
    return a


def _match_unordered(a, e):
    """``a`` reordered to best match ``e`` (both 1-D): a minimum-cost assignment."""
    from scipy.optimize import linear_sum_assignment

    cost = np.abs(a[:, None] - e[None, :])
    rows, cols = linear_sum_assignment(cost)
    out = np.empty_like(a)
    out[cols] = a[rows]
    return out


def _check_array(answer, e, ex):
    e = np.asarray(e)
    complex_ok = np.iscomplexobj(e)
    a = _as_array(answer, e.shape, complex_ok)
    if ex.unordered:
        a = _match_unordered(a.ravel(), e.ravel()).reshape(e.shape)
    ok = np.abs(a - e) <= ex.atol + ex.rtol * np.abs(e)
    if ok.all():
        return
    def same(x, w):
        w = np.asarray(w)
        if ex.unordered:
            x = _match_unordered(x.ravel(), w.ravel()).reshape(w.shape)
        return np.allclose(x, w, rtol=ex.rtol, atol=ex.atol)

    slip = _mistake(a, ex, same)
    if slip:
        raise _Wrong(slip)
    if np.all(np.abs(-a - e) <= ex.atol + ex.rtol * np.abs(e)):
        raise _Wrong("the sizes are right but every sign is wrong: check the sign convention")
    bad = np.argwhere(~ok)
    worst = tuple(int(i) for i in np.unravel_index(np.argmax(np.abs(a - e) - ex.rtol * np.abs(e)), e.shape))
    where = worst[0] if len(worst) == 1 else worst
    if ex.unordered:
        raise _Wrong(f"{len(bad)} of {e.size} values do not match any expected value "
                     f"(for example {_fmt(a[worst])})")
    err = abs(a[worst] - e[worst])
    rel = f" ({err / abs(e[worst]) * 100:.2g} % of its size)" if e[worst] != 0 else ""
    raise _Wrong(f"{len(bad)} of {e.size} entries are off; the worst is entry {where}: "
                 f"{_fmt(a[worst])} is off by {_fmt(err)}{rel}")


def _check_bool(answer, e, ex):
    if not isinstance(answer, (bool, np.bool_)):
        raise _Wrong(f"expected True or False, got {type(answer).__name__} {_show(answer)}")
    if bool(answer) != bool(e):
        slip = _mistake(bool(answer), ex, lambda x, w: x == bool(w))
        raise _Wrong(slip or f"{bool(answer)} is not right")


def _normal_word(text):
    return " ".join(str(text).split()).casefold()


def _check_choice(answer, e, ex):
    if not isinstance(answer, str):
        raise _Wrong(f"expected text (one of {', '.join(repr(c) for c in ex.choices)}), "
                     f"got {type(answer).__name__} {_show(answer)}")
    words = {_normal_word(c): c for c in ex.choices}
    a = _normal_word(answer)
    if a not in words:
        raise _Wrong(f"{answer!r} is not one of {', '.join(repr(c) for c in ex.choices)}")
    if a != _normal_word(e):
        slip = _mistake(a, ex, lambda x, w: x == _normal_word(w))
        raise _Wrong(slip or f"{words[a]!r} is not right")


def _plain(expr):
    """``expr`` with time functions ``gamma_1(t)`` (and their derivatives) replaced by
    plain symbols and every symbol by an assumption-free symbol of the same name,
    so that a student's ``sm.symbols('gamma_1 m_2')`` compares equal to the package's."""
    import sympy as sm

    expr = sm.sympify(expr)
    derivs = sorted(expr.atoms(sm.Derivative), key=lambda d: -d.derivative_count)
    subs = {}
    for d in derivs:
        f = d.expr
        name = getattr(getattr(f, "func", None), "__name__", str(f))
        subs[d] = sm.Symbol(name + "_" + "d" * d.derivative_count + "ot")
    expr = expr.xreplace(subs)
    from sympy.core.function import AppliedUndef

    expr = expr.xreplace({f: sm.Symbol(f.func.__name__) for f in expr.atoms(AppliedUndef)})
    return expr.xreplace({s: sm.Symbol(s.name) for s in expr.free_symbols if isinstance(s, sm.Symbol)})


def _check_expression(answer, e, ex):
    import sympy as sm

    e = _plain(e)
    names = {s.name: s for s in e.free_symbols}
    if isinstance(answer, str):
        try:
            answer = sm.sympify(answer, locals=dict(names))
        except Exception:
            raise _Wrong(f"could not read {_show(answer)} as a formula") from None
    if isinstance(answer, (bool, np.bool_)) or answer is None:
        raise _Wrong(f"expected a SymPy expression, got {_show(answer)}")
    if isinstance(answer, numbers.Number) and not isinstance(answer, bool):
        answer = sm.sympify(answer)
    if not _is_sympy(answer) or not isinstance(answer, sm.Expr):
        raise _Wrong(f"expected a SymPy expression, got {type(answer).__name__} {_show(answer)}")
    a = _plain(answer)
    missing = sorted(set(names) - {s.name for s in a.free_symbols})
    extra = sorted({s.name for s in a.free_symbols} - set(names))
    if extra:
        raise _Wrong(f"the expected expression does not contain {', '.join(extra)}"
                     + (f" (but does contain {', '.join(missing)})" if missing else ""))
    try:
        same = _same_expression(a, e)
    except Exception:
        raise _Wrong("your expression cannot be evaluated (division by zero?)") from None
    if not same:
        slip = _mistake(a, ex, lambda x, w: _same_expression(x, _plain(w)))
        if slip:
            raise _Wrong(slip)
        if missing:
            raise _Wrong(f"not equal to the expected expression; it should also contain {', '.join(missing)}")
        raise _Wrong("not equal to the expected expression")


def _same_expression(a, e, points=5):
    """Whether two SymPy expressions agree at random points.

    Equal at random points is equality with probability one; it is also much
    faster than ``simplify`` and never hangs on a long expression.
    """
    import sympy as sm

    rng = np.random.default_rng(20261213)
    symbols = sorted(e.free_symbols | a.free_symbols, key=lambda s: s.name)
    diff = sm.lambdify(symbols, a - e, "numpy")
    scale = sm.lambdify(symbols, e, "numpy")
    for _ in range(points):
        point = rng.uniform(0.3, 2.0, len(symbols))
        d = complex(diff(*point))
        size = abs(complex(scale(*point)))
        if not abs(d) <= 1e-9 * max(1.0, size):
            return False
    return True


_CHECKERS = {"number": _check_number, "integer": _check_integer, "array": _check_array,
             "bool": _check_bool, "choice": _check_choice, "expression": _check_expression}


def check(exercise_id, answer):
    """Check an answer, print what is right or wrong, return whether it is right.

    Parameters
    ----------
    exercise_id : str
        ``"NN.K"``, a key of :data:`REGISTRY`.
    answer : object
        The student's answer; ``None`` or ``...`` means "not answered yet".

    Returns
    -------
    bool
        ``True`` if the answer is right. Never raises on a bad answer: the
        printed line says what is wrong.
    """
    try:
        ex = REGISTRY.get(exercise_id) if isinstance(exercise_id, str) else None
    except Exception:
        ex = None
    if ex is None:
        print(f"[{_show(exercise_id)}] unknown exercise: the registered ids are {', '.join(ids())}")
        return False
    tag = f"[{ex.id}]"
    if answer is None or answer is Ellipsis:
        print(f"{tag} no answer yet: set {answer_variable(ex.id)} to {ex.describe()} "
              "in the answer cell above, run it, then run this cell again.")
        return False
    try:
        value = ex.solve()
    except Exception as exc:
        print(f"{tag} could not compute the expected answer ({type(exc).__name__}: {exc}). "
              "This is a bug in the course, not in your answer: please report it.")
        return False
    try:
        _CHECKERS[ex.kind](answer, value, ex)
    except _Wrong as why:
        hint_text = f" Hint: {ex.hint}" if ex.hint else ""
        print(f"{tag} not yet: {why}.{hint_text}")
        return False
    except Exception as exc:  # whatever the answer does when compared
        print(f"{tag} not yet: your answer could not be compared ({type(exc).__name__}); "
              f"expected {ex.describe()}.")
        return False
    print(f"{tag} correct.")
    return True


# --------------------------------------------------------------------------- exercises
# Each solve() imports what it needs, so that importing this module stays cheap.
# The states and loads are the data of the question; the expected values are
# computed from them.

def _paper():
    import pendulum as pd

    return pd.PAPER


# 00 -- the system (paper: Model, Table 1, Figure 1)

@exercise("00.1", "number", unit="kg", rtol=1e-9,
          hint="every body counts, the cart too (Table 1).",
          mistakes=((lambda: _paper().m1 + _paper().m2, "that is the two bars only: add the cart's mass ma"),))
def _total_mass():
    """Total mass of the paper's system (Table 1)."""
    p = _paper()
    return p.ma + p.m1 + p.m2


@exercise("00.2", "number", unit="kg m^2", rtol=1e-6,
          hint="eq. 16 gives J about the centre of mass; move it to the end with the parallel-axis theorem.",
          mistakes=((lambda: _paper().m1 * _paper().l1 ** 2 / 12,
                     "that is J about the centre of mass (eq. 16): add m1 (l1/2)^2 (parallel axes)"),
                    (lambda: _paper().m1 * _paper().l1 ** 2 / 4,
                     "that treats the bar as a point mass at its centre: add its own J = m1 l1^2 / 12")))
def _bar_inertia_about_end():
    """Moment of inertia of bar 1 about its end A (the joint with the cart)."""
    # Analytic: J_CM = m l^2 / 12 (eq. 16) plus m (l/2)^2; tests/test_exercises.py
    # holds it against the one-bar model's mass matrix.
    p = _paper()
    return p.m1 * p.l1 ** 2 / 12 + p.m1 * (p.l1 / 2) ** 2


# 01 -- kinematics (paper: eqs. 2-13, Table 2)

_Q01 = (0.5, math.pi / 3, math.pi / 2)


@exercise("01.1", "array", shape=(2,), unit="m", rtol=1e-6, atol=1e-9,
          hint="walk A -> B -> E: each bar adds l (sin gamma, -cos gamma); gamma = 0 hangs down.",
          mistakes=((lambda: np.array([_Q01[0] + _paper().l1 * np.cos(_Q01[1]) + _paper().l2 * np.cos(_Q01[2]),
                                       _paper().l1 * np.sin(_Q01[1]) + _paper().l2 * np.sin(_Q01[2])]),
                     "sine and cosine are swapped: the angles are measured from the downward vertical"),))
def _end_effector_position():
    """Position (x0, y0) of the end effector E at x = 0.5 m, gamma1 = pi/3, gamma2 = pi/2 (Table 1 lengths)."""
    import pendulum as pd

    # The package's positions; tests/test_exercises.py holds them against the hand formula
    # E = A + l1 (sin g1, -cos g1) + l2 (sin g2, -cos g2).
    return np.asarray(pd.positions(np.array(_Q01), pd.PAPER)["P2"], dtype=float)


_Y01 = (0.0, math.pi / 2, math.pi / 2, 0.0, 1.0, 1.0)


@exercise("01.2", "number", unit="m/s", rtol=1e-5,
          hint="add the velocities of eqs. 2-4 up to the tip: v_E = v_B + gamma2dot k x r_BE.")
def _end_effector_speed():
    """Speed |v_E| of the end effector with both bars horizontal (gamma = pi/2) turning at 1 rad/s, cart at rest."""
    import pendulum as pd

    # The package's positions differentiated along the motion (central
    # difference, error ~ h^2 ~ 1e-10): independent of eqs. 2-4 typed by hand.
    y = np.array(_Y01)
    q, qd, h = y[:3], y[3:], 1e-5
    ahead = pd.positions(q + h * qd, pd.PAPER)["P2"]
    behind = pd.positions(q - h * qd, pd.PAPER)["P2"]
    return float(np.hypot(*((np.asarray(ahead) - np.asarray(behind)) / (2 * h))))


# 02 -- Gibbs-Appell equations (paper: eqs. 1, 14-21)

@exercise("02.1", "array", shape=(3, 3), rtol=1e-6, atol=1e-9,
          hint="M_kj = sum over bodies of m v^k . v^j + J w^k . w^j with the partial velocities of Table 2.")
def _mass_matrix_hanging():
    """The mass matrix M(q) of the paper's system hanging at rest (x = gamma1 = gamma2 = 0), entries in kg, kg m, kg m^2."""
    import pendulum as pd

    # The generated model; tests/test_exercises.py holds it against M by hand from Table 2's
    # partial velocities (rods about their ends, bar 2's mass at B).
    return np.asarray(pd.mass_matrix(np.zeros(3), pd.PAPER), dtype=float)


@exercise("02.2", "expression",
          hint="only bar 2 moves with both gamma1dot (through B) and gamma2dot: m2 v_CM2^2 . v_CM2^3.",
          mistakes=((lambda: _coupling_entry() * 2, "twice too large: CM2 is at l2/2 from B"),))
def _coupling_entry():
    """The entry M[1, 2] of the mass matrix (coupling gamma1 and gamma2), in the symbols m_2, l_1, l_2, gamma_1, gamma_2."""
    from .gibbs_appell import equations_of_motion

    # Eq. (1)'s mass matrix; tests/test_exercises.py holds it against the hand form
    # m2 (l1 cos g1, l1 sin g1) . (l2/2 cos g2, l2/2 sin g2) = m2 l1 l2 cos(g1 - g2) / 2.
    M, _ = equations_of_motion(2)
    return M[1, 2]


# 03 -- free and damped motion (paper: Damped free fall, Figure 4a)

_Y03 = (0.0, math.pi / 2, 0.0, 0.0, 0.0, 0.0)


@exercise("03.1", "number", unit="J", rtol=1e-6, atol=1e-9,
          hint="E = T + V with V = 0 at the rail's height; at rest T = 0; g = 9.98 in Table 1.",
          mistakes=((lambda: _energy_at_rest() * 9.81 / _paper().g,
                     "you used g = 9.81: Table 1 prints g = 9.98 (see the errata), use pendulum.PAPER.g"),))
def _energy_at_rest():
    """Energy of the state at rest with bar 1 horizontal (gamma1 = pi/2) and bar 2 hanging (gamma2 = 0)."""
    import pendulum as pd

    # The package's energy; tests/test_exercises*.py hold it against the hand value
    # -m2 g l2 / 2 (T = 0, CM1 at the rail's height, CM2 l2/2 below it).
    return float(pd.energy(np.array(_Y03), pd.PAPER))


_Y03_2 = (0.0, math.pi / 2, math.pi / 2, 0.0, 0.0, 0.0)


@exercise("03.2", "number", unit="J", rtol=1e-4,
          hint="the dampers take everything between the start and where the motion ends; "
               "the cart's momentum is conserved (no horizontal force) and starts at zero.")
def _energy_dissipated():
    """Energy the dampers (b1 = b2 = 0.7) dissipate, from both bars horizontal at rest until the motion dies out."""
    import pendulum as pd

    # Conservation law: total horizontal momentum stays zero, so the motion ends
    # hanging at rest; everything in between went into the dampers.
    return float(pd.energy(np.array(_Y03_2), pd.PAPER) - pd.energy(np.array(pd.HANGING), pd.PAPER))


# 03, continued -- notebook 03's exercises at its end (issue 8)

def _mass_centre_x(y, params, bodies=("A", "CM1", "CM2")):
    """x of the mass centre of ``bodies`` (cart A, bars' CM1, CM2) from the package's positions."""
    import pendulum as pd

    pts = pd.positions(np.asarray(y, dtype=float)[:3], params)
    masses = {"A": params.ma, "CM1": params.m1, "CM2": params.m2}
    return float(sum(masses[b] * pts[b][0] for b in bodies) / sum(masses[b] for b in bodies))


@exercise("03.3", "number", unit="m", rtol=1e-3, atol=1e-6,
          hint="no horizontal external force acts and the momentum starts at zero: the mass centre x_G "
               "stays put; where is it relative to the cart once both bars hang at rest?",
          mistakes=((lambda: _Y03_2[0], "the cart does not come back to where it started: the dampers are "
                                        "internal, so it is the mass centre x_G that stays put"),
                    (lambda: _mass_centre_x(_Y03_2, _paper(), ("CM1", "CM2")),
                     "that is the mass centre of the bars alone: the cart's mass counts too")))
def _cart_final_position():
    """Where the cart comes to rest, x [m], after the damped motion (b1 = b2 = 0.7) from both bars horizontal at rest with the cart at x = 0."""
    # Conservation of horizontal momentum (zero at rest): x_G(t) = x_G(0). Hanging at
    # rest, every mass centre is under the cart, so the cart ends at x_G(0).
    # tests/test_exercises_03_04.py holds it against the hand formula and a simulation.
    return _mass_centre_x(_Y03_2, _paper())


# 04 -- all parameters (paper: All parameters, Figure 4b)

_FEX_PAPER = 10.0  # the paper's "Fex = 0 -> 10 N"


@exercise("04.1", "number", unit="m/s^2", rtol=1e-6,
          hint="once the bars stop moving relative to the cart, the three bodies accelerate as one; "
               "which horizontal forces act on the whole?",
          mistakes=((lambda: _FEX_PAPER / _paper().ma, "that accelerates the cart alone: the bars ride along"),
                    (lambda: _FEX_PAPER / (_paper().m1 + _paper().m2), "the cart's mass counts too")))
def _limiting_acceleration():
    """The cart's limiting acceleration in the paper's all-parameters run (Fex = 10 N, Fk = 0)."""
    # Newton's second law for the total mass: only Fk and Fex are horizontal
    # external forces (springs, motors and Me are internal or torques).
    p = _paper()
    return _FEX_PAPER / (p.ma + p.m1 + p.m2)


# 04, continued -- notebook 04's exercises at its end (issue 8)

_T04 = 30.0  # notebook 04's T_END: by then the transient (exp(-0.9 t)) is below 1e-10


def _params04():
    """Figure 4b's joints: dampers b1 = b2 = 5, springs k1 = 40, k2 = 20."""
    return _paper().replace(b1=5, b2=5, k1=40, k2=20)


@exercise("04.2", "number", unit="W", rtol=1e-5,
          hint="impulse-momentum for the whole system, started at rest: (ma + m1 + m2) xdot_G(t) = Fex t; "
               "once the bars have settled every point moves with the cart, and a torque works only "
               "while its angle turns.",
          mistakes=((lambda: _FEX_PAPER ** 2 * _T04 / _paper().ma,
                     "that accelerates the cart alone: the bars ride along"),
                    (lambda: _FEX_PAPER * _limiting_acceleration(),
                     "that is Fex times the acceleration: a power is force times velocity")))
def _load_power_settled():
    """The power [W] of all the loads together (M1, M2, Me, Fex, Fey) at t = 30 s of the all-parameters run."""
    # Analytic: impulse-momentum gives xdot = Fex t / (ma + m1 + m2) once the bars are
    # at rest relative to the cart; then the torques and Fey do no work (constant angles,
    # constant height of E), Fex works at Fex xdot. tests/test_exercises_03_04.py holds
    # it against pendulum.power along a simulation.
    p = _paper()
    return _FEX_PAPER * (_FEX_PAPER * _T04 / (p.ma + p.m1 + p.m2))


_LOADS04_3 = {"Fex": _FEX_PAPER, "Fey": -30.0}  # Figure 4b's tip force; motors and couple off


@exercise("04.3", "choice", choices=("ahead", "behind"),
          hint="in the cart's frame add -m_i a at each mass centre (a = Fex / (ma + m1 + m2)) and compare "
               "the moments about the joint A of the horizontal forces on the hanging chain.",
          mistakes=((lambda: "behind", "that is where E settles when the cart itself is pushed "
                                       "(Fk = 10 N, Fex = 0): here the force pulls at E"),))
def _tip_side_settled():
    """Motors and couple off (M1 = M2 = Me = 0), Figure 4b's springs, dampers and tip force (Fex, Fey) = (10, -30) N: does the end effector E settle ahead of the cart (larger x) or behind it?"""
    import pendulum as pd
    from .equilibrium import settled

    # The statics in the cart's frame (pendulum.equilibrium, no equations of motion).
    p = _params04()
    pts = pd.positions(settled(p, pd.Loads(**_LOADS04_3)).state()[:3], p)
    return "ahead" if pts["P2"][0] > pts["A"][0] else "behind"


# 05 -- inverse dynamics (paper: Inverse dynamics, eq. 23)

@exercise("05.1", "array", shape=(2,), unit="N m", rtol=1e-6, atol=1e-9,
          hint="statics: M2 holds bar 2 about B, M1 holds both bars about A; bar i receives -M_i (eqs. 20-21).")
def _holding_torques():
    """Motor torques [M1, M2] that hold both bars horizontal (gamma1 = gamma2 = pi/2) at rest."""
    import pendulum as pd

    # Inverse dynamics at rest; tests/test_exercises.py holds it against the statics by hand:
    # M2 = -m2 g l2/2, M1 = -(m1 g l1/2 + m2 g (l1 + l2/2)).
    q = np.array([0.0, math.pi / 2, math.pi / 2])
    return np.asarray(pd.inverse_dynamics(q, np.zeros(3), np.zeros(3), pd.PAPER), dtype=float)[1:]


# 05 -- inverse dynamics, exercises 05.2-05.4 (notebook 05). The circle is the
# paper's (R = 0.5 m, C1 = 1 m) run at the notebook's omega = 1 rad/s (the paper gives none).

_R05, _OMEGA05 = 0.5, 1.0


def _fk_at(phase):
    """Fk on the circle at omega t = 0 or pi, by the momentum balance of the whole system (analytic).

    Fk is the only horizontal external force, so Fk = sum_i m_i a_x(CM_i). By eq. (23),
    B_x = C1 + R cos(wt), the cart is at x = B_x - s and bar 1's centre at x + s/2, with
    s = sqrt(l1^2 - R^2 sin^2 wt); bar 2 translates, so its centre moves like B. At
    wt = 0 or pi (sin wt = 0): a_x(B) = -R w^2 cos(wt) and s'' = -R^2 w^2 / l1.
    """
    p = _paper()
    R, w = _R05, _OMEGA05
    a_B = -R * w ** 2 * math.cos(phase)
    s_dd = -R ** 2 * w ** 2 / p.l1
    a_cart = a_B - s_dd
    a_bar1 = a_cart + s_dd / 2
    return p.ma * a_cart + p.m1 * a_bar1 + p.m2 * a_B


@exercise("05.2", "number", unit="N", rtol=1e-6, atol=1e-9,
          hint="Fk is the only horizontal external force: Fk = sum of m_i times the horizontal acceleration "
               "of each body's centre. x = C1 + R cos(wt) - s, bar 1's centre at x + s/2, bar 2's centre "
               "moves like B, with s = sqrt(l1^2 - R^2 sin^2(wt)); at t = 0, s'' = -R^2 w^2 / l1.",
          mistakes=((lambda: -(_paper().ma + _paper().m1 + _paper().m2) * _R05 * _OMEGA05 ** 2,
                     "that moves every body like the joint B: the cart and bar 1's centre also carry "
                     "the square-root term of eq. (23), which swings them along x"),
                    (lambda: _fk_at(math.pi), "that is Fk half a turn later (omega t = pi, B leftmost)")))
def _cart_force_rightmost():
    """The feed-forward cart force Fk at t = 0, joint B at the rightmost point of its circle (omega = 1 rad/s, R = 0.5 m), either simulation."""
    # Analytic (momentum balance, see _fk_at); tests/test_exercises_05.py holds it against
    # pendulum.inverse_dynamics and against the mass centre's acceleration by finite differences.
    return _fk_at(0.0)


@exercise("05.3", "number", unit="rad/s", rtol=1e-3,
          hint="section 4: M2(t) = -m2 g (l2/2) sin(gamma2) + m2 (l2/2) R w^2 cos(wt - gamma2); "
               "the second term's peak must reach the size of the first.",
          mistakes=((lambda: math.sqrt(_paper().g / _R05),
                     "gravity's moment about B has the lever arm (l2/2) sin(gamma2): keep the sin(gamma2)"),
                    (lambda: math.sqrt(_paper().g * math.sin(math.pi / 4) / _paper().l2),
                     "B's centripetal acceleration is R w^2 with the circle's radius R = 0.5 m, not l2")))
def _motor2_unloads():
    """The angular speed omega* above which the torque M2 reaches zero somewhere on the circle (simulation 1, gamma2 = pi/4, R = 0.5 m)."""
    # Analytic, Newton-Euler for bar 2 alone (notebook 05, section 4): the peak moment of
    # B's centripetal acceleration, m2 (l2/2) R w^2, equals gravity's, m2 g (l2/2) sin(gamma2).
    # tests/test_exercises_05.py finds the same speed from pendulum.inverse_dynamics.
    return math.sqrt(_paper().g * math.sin(math.pi / 4) / _R05)


_WHY05 = ("nearer full extension", "larger motor loads", "faster joints", "bar 2 above its joint")


@exercise("05.4", "choice", choices=_WHY05,
          hint="compare the two reference motions: section 3 (how stretched the arm is), section 4 (the loads), "
               "eq. (23) (which coordinates move), and where E is relative to B (section 2).",
          mistakes=((lambda: "nearer full extension",
                     "that is the paper's explanation, but both circles come equally close to full extension "
                     "(15 degrees between the bars, section 3)"),
                    (lambda: "larger motor loads",
                     "the loads are nearly the same (Fk identical, max |M1| within 1 %, section 4)"),
                    (lambda: "faster joints",
                     "eq. (23) gives both the same x(t) and gamma1(t), and gamma2 is constant in both")))
def _why_simulation_2_leaves_first():
    """Which difference between the two reference motions makes simulation 2 leave its circle first."""
    import pendulum as pd

    from .trajectory import SIMULATION_1, SIMULATION_2, CircleTrajectory
    from .tracking import FeedForward, frozen_eigenvalues

    p = _paper()
    circles = [CircleTrajectory(g2, omega=_OMEGA05, radius=_R05, params=p) for g2 in (SIMULATION_1, SIMULATION_2)]
    t = np.linspace(0.0, circles[0].period, 361)
    # The premise, from the package: simulation 2 has the larger growth rate (frozen in time,
    # mean over a revolution; notebook 05, section 6).
    rates = [frozen_eigenvalues(FeedForward(c, p), t[::4])[:, 0].real.mean() for c in circles]
    if not rates[1] > rates[0]:
        raise RuntimeError("simulation 2 is not the more unstable circle: the question no longer holds")

    def bar2_height(c):  # y_E - y_B from the mechanism's positions
        pts = pd.positions(c(0.0)[0], p)
        return float(pts["P2"][1] - pts["P1"][1])

    # Each candidate measured along one revolution in both simulations (larger = more of it);
    # the explanation is the one that simulation 2 clearly has more of.
    measures = {
        "nearer full extension": lambda c: c.reach(t)[0].max(),
        "larger motor loads": lambda c: np.abs(FeedForward(c, p).batch(t)).max(),
        "faster joints": lambda c: np.abs(c(t)[1]).max(),
        "bar 2 above its joint": bar2_height,
    }
    more = []
    for name, measure in measures.items():
        m1, m2 = measure(circles[0]), measure(circles[1])
        if m2 - m1 > 0.05 * max(abs(m1), abs(m2)):
            more.append(name)
    if len(more) != 1:
        raise RuntimeError(f"expected one distinguishing feature, found {more}")
    return more[0]


# 06 -- LQR (paper: Linear quadratic regulator, eq. 24)

def _upright_ab():
    import pendulum as pd

    return pd.linearize(pd.PAPER, pd.UPRIGHT)


def _paper_k():
    """The gain the paper prints (eq. 24), shape (1, 6), used with Fk = -K (y - Xd)."""
    from .lqr import PAPER_K

    return np.asarray(PAPER_K, dtype=float).reshape(1, 6)


@exercise("06.1", "integer",
          hint="count the eigenvalues of A (linearized upright) with a positive real part; "
               "each bar that can fall adds one.")
def _unstable_upright():
    """Number of unstable eigenvalues of the upright equilibrium without control."""
    # tests/test_exercises.py holds it at 2 by the counting argument: one real pair +-lambda per bar
    # (gravity's stiffness is negative in both angles upright), the free cart a double zero.
    A, _ = _upright_ab()
    return int(np.sum(np.linalg.eigvals(A).real > 1e-9))


@exercise("06.2", "bool",
          hint="stable means every eigenvalue of A - B K has a negative real part.")
def _paper_gain_stabilises():
    """Does the paper's gain (eq. 24) with Fk = -K (y - Xd) make the upright equilibrium stable?"""
    # tests/test_exercises.py confirms it on the nonlinear model: a perturbed upright start returns.
    A, B = _upright_ab()
    return bool(np.all(np.linalg.eigvals(A - B @ _paper_k()).real < 0))


@exercise("06.3", "array", shape=(6,), unordered=True, unit="1/s", rtol=1e-3, atol=1e-6,
          hint="the closed loop is d(dy)/dt = (A - B K) dy; np.linalg.eigvals does the rest.",
          mistakes=((lambda: np.linalg.eigvals(_upright_ab()[0] + _upright_ab()[1] @ _paper_k()),
                     "those are the eigenvalues of A + B K: the feedback is Fk = -K (y - Xd)"),))
def _paper_closed_loop_poles():
    """The closed-loop poles with the paper's gain (eq. 24), in any order."""
    # tests/test_exercises.py holds their sum and product against the trace and determinant of A - B K.
    A, B = _upright_ab()
    return np.linalg.eigvals(A - B @ _paper_k())


# 07 -- beyond the paper: n bars on a cart (notebook 07-n-bars, pendulum.chain)

def _chain_bars(n):
    """``n`` bars like the paper's (2 kg, 1 m) on its 1 kg cart, g = 9.98."""
    from .chain import paper_bars

    return paper_bars(n)


def _tree_ops(n, after_cse=False):
    from .chain import expression_size

    return int(expression_size(n)[1 if after_cse else 0])


@exercise("07.1", "integer",
          hint="the tree count is a cubic in n (section 2): its third differences are constant, so continue "
               "the difference table one step (or fit a cubic through the five counts and round).",
          mistakes=((lambda: 3 * _tree_ops(5) - 3 * _tree_ops(4) + _tree_ops(3),
                     "that continues a quadratic (constant second differences): the count is a cubic, "
                     "its third differences are the constant ones"),
                    (lambda: _tree_ops(6, after_cse=True),
                     "that is the count after cse; the question asks for the expression trees")))
def _tree_ops_six_bars():
    """Operation count (sympy.count_ops of the expression trees) of the n = 6 equations, predicted from n = 1..5."""
    # The n = 6 equations derived by eq. (1) and counted (a couple of seconds);
    # tests/test_exercises_07.py holds it against the cubic through n = 2..5.
    return _tree_ops(6)


_F07_PUSH = 1.0  # [N], the push of exercise 07.2


@exercise("07.2", "number", unit="m/s^2", rtol=1e-6,
          hint="at that instant the bar is upright and at rest: gravity has no moment about A and nothing is "
               "centripetal. With H the horizontal force on the bar's foot: m1 a_G = H, "
               "(m1 l1^2 / 12) gamma'' = H l1 / 2 about its centre, and the foot moves with the cart.",
          mistakes=((lambda: _F07_PUSH / (_chain_bars(1).ma + _chain_bars(1).m[0]),
                     "that carries the bar along rigidly: it is pinned at A and starts to turn, "
                     "so it resists less than its whole mass"),
                    (lambda: _F07_PUSH / _chain_bars(1).ma,
                     "that is the cart alone: the bar's foot rides on the cart and pushes back"),
                    (lambda: _F07_PUSH / (_chain_bars(1).ma + _chain_bars(1).m[0] / 3),
                     "m1/3 treats the foot A as a fixed pivot (inertia m l^2/3 about it); A accelerates with the "
                     "cart, so write Newton for the bar's centre and its turning about the centre")))
def _cart_pole_push():
    """The cart's acceleration x'' of the n = 1 chain (paper bar) upright at rest, the instant Fk = 1 N acts."""
    from .chain import ChainLoads, chain_model

    # The package's n = 1 model; tests/test_exercises_07.py holds it against the
    # textbook cart-pole and the analytic Fk / (ma + m1/4).
    m = chain_model(1)
    return float(m.accelerations(0.0, m.upright(), _chain_bars(1), ChainLoads(Fk=_F07_PUSH))[0])


_Q07_3 = (0.4, 0.3, 2.0, -1.0, 2.5, 0.7)  # any state: M[1, 1] does not depend on it


@exercise("07.3", "number", unit="kg m^2", rtol=1e-6,
          hint="with absolute angles, turning gamma1 alone turns bar 1 about A and carries the bars beyond "
               "along without turning them: each is a point mass at bar 1's tip.",
          mistakes=((lambda: _chain_bars(5).m[0] * _chain_bars(5).l[0] ** 2 / 3,
                     "that is bar 1 alone: the four bars on its tip move with it, each like a point mass at "
                     "distance l1 from A"),
                    (lambda: (_chain_bars(5).m[0] / 3 + sum(_chain_bars(5).m[1:])) * _chain_bars(5).l[0] ** 2
                     + sum(m * l ** 2 / 12 for m, l in zip(_chain_bars(5).m[1:], _chain_bars(5).l[1:])),
                     "the bars beyond do not turn when gamma1 alone changes (absolute angles): drop their own "
                     "m l^2 / 12, it belongs to their own diagonal entries"),
                    (lambda: sum(_chain_bars(5).m) * sum(_chain_bars(5).l) ** 2 / 3,
                     "that is the whole chain turning about A as one straight stick (relative angles): "
                     "with absolute angles gamma1 turns bar 1 only")))
def _first_bar_inertia_five_bars():
    """The entry M[1, 1] (the gamma1 diagonal) of the five-bar chain's mass matrix (paper bars), at any state."""
    from .chain import chain_model

    # The generated n = 5 model; tests/test_exercises_07.py holds it against
    # m1 l1^2 / 3 + (m2 + ... + m5) l1^2 at several states.
    return float(chain_model(5).mass_matrix(np.array(_Q07_3), _chain_bars(5))[1, 1])


@exercise("07.4", "integer",
          hint="count the eigenvalues of A (linearized all upright, at rest) with a positive real part; "
               "the spectrum is symmetric (+-lambda) and the free cart adds a double 0.",
          mistakes=((lambda: 2 * 5, "that counts both halves of each pair +-lambda: the -lambda half decays"),
                    (lambda: 5 + 2, "the cart's double eigenvalue 0 has real part 0, not positive"),
                    (lambda: 2, "that is the double pendulum's count (notebook 06): each bar adds one way to fall")))
def _unstable_five_bars():
    """Number of eigenvalues with a positive real part of the five-bar chain (paper bars) linearized upright."""
    from .chain import chain_model

    # The generated Jacobians of the n = 5 model; tests/test_exercises_07.py holds
    # the count against the hand-derived M0, K0 of notebook 07, section 5.1.
    m = chain_model(5)
    A, _ = m.linearize(_chain_bars(5), m.upright(x=1.0))
    eig = np.linalg.eigvals(A)
    return int(np.sum(eig.real > 1e-9 * np.abs(eig).max()))
