"""Exercises with checks: ``check("03.1", answer_03_1)`` says whether an answer is right.

This module is the engine; the exercises themselves live one file per notebook in
:mod:`pendulum.course.bank` (``nb03.py`` for notebook 03, ...), each a row of
:data:`REGISTRY`: an id ``"NN.K"`` (notebook ``NN``, exercise ``K``), what kind of
answer it expects (a number, a whole number, an array of a given shape, True/False,
one of a few words, a SymPy expression), a tolerance, a hint, a function that
computes the expected value *when the check runs*, from the package or from an
analytic formula -- never a number copied from an earlier output -- and the
solution: the code a student would write in the notebook to get the answer.

:func:`check` prints one line, the verdict, and returns ``None`` (so a notebook
shows it once, with no ``Out[...]``). The line starts with ``[NN.K] correct``,
``[NN.K] not yet`` or ``[NN.K] no answer yet`` (the notebooks' tests look for
these words), followed by what was wrong -- the type, the shape, how far off the
value is, a known slip (a wrong sign, a common mistake; for an expression, what differs:
:mod:`pendulum.course.expressions`) -- and the hint. It never
raises on whatever a student passes. :func:`verdict` returns the same as a
:class:`Verdict` (``.correct``, ``.status``, ``.text``) without printing.
:func:`solution` shows an exercise's solution: a student asks for it on purpose.

Adding an exercise is a decorated function in the notebook's file of
``pendulum/course/bank/`` (a new ``nbNN.py`` there is found by itself)::

    from pendulum.course.exercises import exercise

    @exercise("03.1", kind="number", unit="J", rtol=1e-3,
              hint="E = T + V, V = 0 at the rail; at rest T = 0.",
              solution="answer_03_1 = pd.energy(np.array([0, np.pi / 2, 0, 0, 0, 0]), pd.PAPER)")
    def _energy_at_rest():
        '''Energy of the resting state with bar 1 horizontal.'''
        import pendulum as pd
        return pd.energy(np.array([0, np.pi / 2, 0, 0, 0, 0]), pd.PAPER)

The cell convention that goes with it (question, answer cell, check cell; the
solution only in the instructor copy) is in ``CONTRIBUTING.md``;
``python -m pendulum.course lint`` checks a notebook against it.
"""
from __future__ import annotations

import math
import numbers
import re
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

__all__ = ["Exercise", "REGISTRY", "Verdict", "exercise", "register", "check", "verdict", "solution",
           "expected", "hint", "ids", "lookup", "KINDS", "STATUSES", "answer_variable", "verdict_text"]

#: Answer kinds :func:`check` knows how to compare.
KINDS = ("number", "integer", "array", "bool", "choice", "expression", "design")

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
    solution : str
        Python code for the notebook that assigns ``answer_NN_K`` by computing it
        with the package (never a typed number) and prints nothing; it may use the
        notebook's variables defined above the exercise. Shown by :func:`solution`
        and inserted by the instructor copy between the answer and the check.
    explanation : str
        A few sentences on the physics of the solution, shown with it.
    kinematics : tuple of (str, str)
        For expressions: ``(coordinate, speed)`` pairs, the kinematic equations ``coordinate' = speed``;
        an answer written in the coordinate's rates (``Derivative`` objects or plain ``alpha_dot``) is
        compared after they are replaced by the speeds (:mod:`pendulum.course.expressions`).
    aliases : tuple of (str, str)
        For expressions: ``(name, expected name)``, other names a student may give a symbol (the
        notebook's variable ``m_bar`` for the symbol ``m``).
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
    solution: str = ""
    explanation: str = ""
    kinematics: tuple = ()
    aliases: tuple = ()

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
        if self.kind == "design":  # unit= says what the design is (pendulum.course.design)
            return f"a design, {self.unit}"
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
    code = options.get("solution", "")
    if not isinstance(code, str):
        raise ValueError(f"solution must be the code of a notebook cell (a str), got {type(code).__name__}")
    if code:
        options["solution"] = code = _dedent(code)
        if not re.search(rf"^{answer_variable(id)}\s*=", code, re.M):
            raise ValueError(f"solution must assign {answer_variable(id)} (a line '{answer_variable(id)} = ...')")
    if "explanation" in options:
        options["explanation"] = " ".join(str(options["explanation"]).split())
    for name in ("kinematics", "aliases"):
        if name in options:
            pairs = options[name].items() if isinstance(options[name], dict) else options[name]
            options[name] = tuple((str(a), str(b)) for a, b in pairs)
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


def _dedent(code):
    import textwrap

    return textwrap.dedent(code).strip("\n")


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


def lookup(id):
    """The registered :class:`Exercise` of ``id`` (a ``ValueError`` naming the registered ids if there is none)."""
    return _get(id)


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


def _percent(fraction):
    """A fraction as a percentage a reader takes in at a glance: "22 %", "1.5 %", never "2.2e+02 %"."""
    pct = 100 * abs(fraction)
    if pct < 0.01:
        return "less than 0.01 %"
    return f"{pct:.0f} %" if pct >= 10 else f"{float(f'{pct:.2g}'):g} %"


def _how_far(size, expected):
    """How a positive ``size`` compares with the positive ``expected``: "about 22 % too large", or,
    from a factor of 1.5 on, "about 3.1 times too large" (a percentage of hundreds reads badly)."""
    ratio = size / expected
    if ratio >= 1.5 or ratio <= 2 / 3:
        factor = max(ratio, 1 / ratio)
        times = "over a thousand" if factor >= 1000 else f"about {factor:.0f}" if factor >= 10 else f"about {factor:.2g}"
        return f"{times} times too {'large' if ratio > 1 else 'small'}"
    return f"about {_percent(ratio - 1)} too {'large' if ratio > 1 else 'small'}"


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
    shown = _fmt(a, _digits_to_show(abs(a - e) / abs(e)))
    if a == 0:
        raise _Wrong(f"your value is 0{unit}; the answer is not zero")
    size = _how_far(abs(a), abs(e))
    if (a > 0) != (e > 0):
        raise _Wrong(f"your value {shown}{unit} has the wrong sign, and its size is {size}")
    # Sizes, not signed values: "too small" of a negative energy would otherwise mean "too negative".
    raise _Wrong(f"your value {shown}{unit} is {size}" + (" in size" if e < 0 else ""))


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
    rel = f" ({_percent(err / abs(e[worst]))} of its size)" if e[worst] != 0 else ""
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


_TOO_DEEP = "your expression is nested too deeply to compare: expand or simplify it first (sm.expand, sm.simplify)"


def _check_expression(answer, e, ex):
    import sympy as sm

    from pendulum.course import expressions as xp

    positive = xp.positive_names(e, ex.kinematics, ex.aliases)       # masses, lengths: drawn positive
    e = xp.standard_form(e, ex.kinematics, ex.aliases)

    def standard(expr):
        return xp.standard_form(expr, ex.kinematics, ex.aliases, like=e)

    names = {s.name: s for s in e.free_symbols}
    if isinstance(answer, str):
        # The expected names as symbols (so that "beta" is not SymPy's beta function), but a name written
        # as a function of time, "gamma_1(t)" as SymPy prints it, as a function.
        timed = set(re.findall(r"([A-Za-z_]\w*)\(\s*t\s*\)", answer))
        local = {n: (sm.Function(n) if n in timed else sm.Symbol(n)) for n in set(names) | timed}
        try:
            answer = sm.sympify(answer, locals=local)
        except Exception:
            raise _Wrong(f"could not read {_show(answer)} as a formula") from None
    if isinstance(answer, (bool, np.bool_)) or answer is None:
        raise _Wrong(f"expected a SymPy expression, got {_show(answer)}")
    if isinstance(answer, numbers.Number) and not isinstance(answer, bool):
        answer = sm.sympify(answer)
    if not _is_sympy(answer) or not isinstance(answer, sm.Expr):
        raise _Wrong(f"expected a SymPy expression, got {type(answer).__name__} {_show(answer)}")
    try:
        a = standard(answer)
    except RecursionError:
        raise _Wrong(_TOO_DEEP) from None
    missing = sorted(set(names) - {s.name for s in a.free_symbols})
    extra = sorted({s.name for s in a.free_symbols} - set(names))
    if extra:
        rates = [n for n in extra if n.endswith("dot")]
        raise _Wrong(f"the expected expression does not contain {', '.join(extra)}"
                     + (f" (but does contain {', '.join(missing)})" if missing else "")
                     + ("; write each rate with the speeds of the kinematic equations" if rates else ""))
    try:
        point = xp.differing_point(a, e, positive=positive)
    except RecursionError:
        raise _Wrong(_TOO_DEEP) from None
    except ZeroDivisionError:
        raise _Wrong("your expression is infinite or undefined at every point tried (a division by zero?)") from None
    except Exception as exc:
        raise _Wrong(f"your expression cannot be evaluated ({type(exc).__name__}: {_show(exc)})") from None
    if point is not None:
        slip = _mistake(a, ex, lambda x, w: xp.same_expression(x, standard(w), positive=positive))
        if slip:
            raise _Wrong(slip)
        if missing:
            raise _Wrong(f"not equal to the expected expression; it should also contain {', '.join(missing)}")
        raise _Wrong(xp.what_differs(a, e, point, positive))


def _check_design(answer, e, ex):
    from pendulum.course import design  # the engine: any design that meets e, a Specification, is right

    try:
        missed = design.failures(e, answer)
    except design.InvalidDesign as why:
        raise _Wrong(f"this is not a design the check can run: {why}") from None
    if missed:
        raise _Wrong("the design is " + "; ".join(missed))


_CHECKERS = {"number": _check_number, "integer": _check_integer, "array": _check_array,
             "bool": _check_bool, "choice": _check_choice, "expression": _check_expression, "design": _check_design}


#: The verdicts :func:`verdict` gives, as their line says them after ``[NN.K]``.
STATUSES = ("correct", "not yet", "no answer yet", "unknown exercise", "course bug")


@dataclass(frozen=True)
class Verdict:
    """What :func:`check` prints, as data: ``status`` is one of :data:`STATUSES`."""

    id: str
    status: str
    text: str

    @property
    def correct(self):
        return self.status == "correct"

    def __bool__(self):
        return self.correct


def verdict_text(exercise_id, status, detail=""):
    """The line :func:`check` prints: ``[NN.K] <status>[: detail]``, ending with a full stop.

    The course builds use it to write the stored output of a check cell (the
    instructor copy stores ``verdict_text(id, "correct")``).
    """
    if status not in STATUSES:
        raise ValueError(f"status must be one of {STATUSES}, got {status!r}")
    text = f"[{exercise_id}] {status}" + (f": {detail}" if detail else "")
    return text if text.endswith(".") else text + "."


def verdict(exercise_id, answer):
    """Judge an answer without printing: a :class:`Verdict` (true if the answer is right).

    Parameters
    ----------
    exercise_id : str
        ``"NN.K"``, a key of :data:`REGISTRY`.
    answer : object
        The student's answer; ``None`` or ``...`` means "not answered yet".

    Returns
    -------
    Verdict
        Never raises on a bad answer: the text says what is wrong.
    """
    try:
        ex = REGISTRY.get(exercise_id) if isinstance(exercise_id, str) else None
    except Exception:
        ex = None
    if ex is None:
        name = _show(exercise_id)
        return Verdict(name, "unknown exercise", verdict_text(name, "unknown exercise",
                                                              f"the registered ids are {', '.join(ids())}"))
    if answer is None or answer is Ellipsis:
        return Verdict(ex.id, "no answer yet", verdict_text(
            ex.id, "no answer yet", f"set {answer_variable(ex.id)} to {ex.describe()} "
            "in the answer cell above, run it, then run this cell again"))
    try:
        value = ex.solve()
    except Exception as exc:
        return Verdict(ex.id, "course bug", verdict_text(
            ex.id, "course bug", f"could not compute the expected answer ({type(exc).__name__}: {exc}). "
            "This is a bug in the course, not in your answer: please report it"))
    try:
        _CHECKERS[ex.kind](answer, value, ex)
    except _Wrong as why:
        hint_text = f" Hint: {ex.hint}" if ex.hint else ""
        return Verdict(ex.id, "not yet", verdict_text(ex.id, "not yet", f"{why}.{hint_text}"))
    except Exception as exc:  # whatever the answer does when compared
        return Verdict(ex.id, "not yet", verdict_text(
            ex.id, "not yet", f"your answer could not be compared ({type(exc).__name__}); "
            f"expected {ex.describe()}"))
    return Verdict(ex.id, "correct", verdict_text(ex.id, "correct"))


def check(exercise_id, answer):
    """Check an answer and print the verdict, one line (see :func:`verdict`).

    Returns ``None``, so that a notebook shows the verdict once (no ``Out[...]``);
    use :func:`verdict` for a value to test. Under nbgrader it raises instead
    unless the answer is correct (:func:`_report`).
    """
    _report(verdict(exercise_id, answer))


#: Set by nbgrader while it autogrades (``"autograde"``) or validates (``"validate"``) a notebook.
GRADING_ENV = "NBGRADER_EXECUTION"


class NotCorrect(AssertionError):
    """The verdict of a check run by nbgrader on an answer that is not correct. nbgrader scores a
    test cell that raises at 0 and one that runs through at its points."""


def _report(result):
    """Print a check's verdict; under nbgrader (:data:`GRADING_ENV` set) raise it as
    :class:`NotCorrect` instead, unless the answer is correct."""
    import os

    if not result.correct and os.environ.get(GRADING_ENV):
        raise NotCorrect(result.text)
    print(result.text)


def solution(exercise_id):
    """Print the solution of exercise ``exercise_id``: its explanation and its code.

    A deliberate act: nothing in the student notebooks calls it. The code runs in
    the exercise's notebook, below the answer cell (it uses the notebook's
    variables); pasted into a cell there, it fills in the answer.

    Raises
    ------
    ValueError
        If the id is not registered.
    """
    ex = _get(exercise_id)
    lines = [f"[{ex.id}] solution" + (f": {ex.explanation}" if ex.explanation else ""),
             "(To run it: paste it into a new cell below the answer cell, run that cell and the check.)",
             ex.solution if ex.solution else "(no solution written yet)"]
    print("\n\n".join(lines))


# The exercises: one module per notebook in pendulum/course/bank/, registered on import.
from pendulum.course import bank as _bank  # noqa: E402,F401  (after the engine: the bank uses it)
