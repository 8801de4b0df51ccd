"""pendulum.course.exercises: check() accepts right answers, explains wrong ones, never raises;
the registered expected values agree with independent sources."""
import math
import re

import numpy as np
import pytest
import sympy as sm
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import pendulum as pd
from pendulum.course import exercises as ex
from pendulum.course.bank import nb01, nb03


def _check(capsys, id_, answer):
    # The verdict as data (check() prints its .text and returns None; see test_check_prints_the_verdict_once).
    v = ex.verdict(id_, answer)
    return v.correct, v.text + "\n"


# --------------------------------------------------------------------------- the registry

@pytest.mark.parametrize("id_", ex.ids())
def test_every_exercise_accepts_its_own_answer(id_, capsys):
    value = ex.expected(id_)
    item = ex.REGISTRY[id_]
    if item.kind == "number":
        assert isinstance(value, float) and math.isfinite(value)
    elif item.kind == "integer":
        assert isinstance(value, int) and not isinstance(value, bool)
    elif item.kind == "array":
        assert isinstance(value, np.ndarray) and value.shape == item.shape
    elif item.kind == "bool":
        assert isinstance(value, bool)
    elif item.kind == "expression":
        assert isinstance(value, sm.Expr)
    elif item.kind == "choice":
        assert value in item.choices
    elif item.kind == "design":  # the expected value is a specification; its own answer, the design it names
        value = value.example
    assert item.question, "every exercise says what it asks"
    ok, out = _check(capsys, id_, value)
    assert ok is True and out.startswith(f"[{id_}] correct")
    for empty in (None, ...):
        ok, out = _check(capsys, id_, empty)
        assert ok is False and out.startswith(f"[{id_}] no answer yet")
        assert ex.answer_variable(id_) in out


@pytest.mark.parametrize("id_", [i for i in ex.ids() if ex.REGISTRY[i].mistakes])
def test_known_mistakes_are_wrong_and_named(id_, capsys):
    for wrong, message in ex.REGISTRY[id_].mistakes:
        ok, out = _check(capsys, id_, wrong())
        assert ok is False
        assert out.startswith(f"[{id_}] not yet") and message in out


@pytest.mark.parametrize("id_", ex.ids())
def test_every_exercise_has_a_solution_shown_only_on_request(id_, capsys):
    item = ex.REGISTRY[id_]
    # Code for the notebook that assigns the answer, compiles, and prints nothing (the instructor
    # copy stores no output for it); the package computes the value, no number is typed in.
    assert re.search(rf"^{ex.answer_variable(id_)}\s*=", item.solution, re.M), item.solution
    compile(item.solution, f"<solution {id_}>", "exec")
    assert "print(" not in item.solution and "display(" not in item.solution
    ex.solution(id_)
    out = capsys.readouterr().out
    assert out.startswith(f"[{id_}] solution") and item.solution in out


def test_the_bank_has_one_module_per_notebook():
    from pendulum.course import bank as exercise_bank

    assert exercise_bank.MODULES == [f"nb{nn}" for nn in sorted({i[:2] for i in ex.ids()})]
    for id_ in ex.ids():
        assert ex.REGISTRY[id_].solve.__module__ == f"pendulum.course.bank.nb{id_[:2]}"


def test_registered_values_against_independent_sources():
    p = pd.PAPER
    # 00.1: hanging at rest under M1 alone, q'' = M^-1 Q with M by hand from Table 2's partial velocities
    # (rods about their ends, bar 2's mass at B) and Q = (0, -M1, 0) (bar 1 receives -M1, eq. 20; the
    # couple on the cart does no work).
    M_hang = np.array([[p.ma + p.m1 + p.m2, (p.m1 / 2 + p.m2) * p.l1, p.m2 * p.l2 / 2],
                       [(p.m1 / 2 + p.m2) * p.l1, (p.m1 / 3 + p.m2) * p.l1 ** 2, p.m2 * p.l1 * p.l2 / 2],
                       [p.m2 * p.l2 / 2, p.m2 * p.l1 * p.l2 / 2, p.m2 * p.l2 ** 2 / 3]])
    xdd, g1dd, g2dd = np.linalg.solve(M_hang, [0.0, -5.0, 0.0])
    # Momentum: no horizontal external force, so sum m_i a_x,i = 0 (hanging: a_x = x'' + arm * gamma'').
    assert abs(p.ma * xdd + p.m1 * (xdd + p.l1 / 2 * g1dd) + p.m2 * (xdd + p.l1 * g1dd + p.l2 / 2 * g2dd)) < 1e-12
    assert g1dd < 0 < xdd and ex.expected("00.1") == "+x"
    # 00.2: the one-bar model's mass matrix entry of gamma1 is the bar's inertia about its end.
    one_bar = pd.Parameters(p.g, p.ma, m=(p.m1,), l=(p.l1,))
    M1 = pd.mass_matrix(np.array([0.0, 0.3]), one_bar)
    assert ex.expected("00.2") == pytest.approx(M1[1, 1], rel=1e-12)
    # 01.1: by hand, v_B = (xdot + l1 cos(g1) g1dot, l1 sin(g1) g1dot) (eq. 4); its x0 part vanishes for
    # g1dot = -xdot / (l1 cos g1) = -0.5 / (1 * 1/2) = -1 rad/s.
    assert ex.expected("01.1") == pytest.approx(-nb01._XD01 / (p.l1 * math.cos(nb01._G01)), rel=1e-8)
    assert ex.expected("01.1") == pytest.approx(-1.0, rel=1e-8)
    # 01.3: both bars horizontal, turning at 1 rad/s: v_E = (0, l1 + l2) (eq. 4 carried to the tip).
    assert ex.expected("01.3") == pytest.approx(p.l1 + p.l2, rel=1e-8)
    # 02.2: bar 1 horizontal, bar 2 hanging, at rest. By hand, M there is [[ma+m1+m2, 0, m2 l2/2],
    # [0, (m1/3+m2) l1^2, 0], [m2 l2/2, 0, m2 l2^2/3]] (cos g1 = cos(g1-g2) = 0) and f = (0, -(m1/2+m2) g l1, 0):
    # the x and gamma2 rows give xdd = g2dd = 0, the gamma1 row a rod about A with bar 2's mass at B.
    M = np.array([[p.ma + p.m1 + p.m2, 0.0, p.m2 * p.l2 / 2], [0.0, (p.m1 / 3 + p.m2) * p.l1 ** 2, 0.0],
                  [p.m2 * p.l2 / 2, 0.0, p.m2 * p.l2 ** 2 / 3]])
    xdd, g1dd, g2dd = np.linalg.solve(M, [0.0, -(p.m1 / 2 + p.m2) * p.g * p.l1, 0.0])
    assert xdd == pytest.approx(0.0, abs=1e-12) and g2dd == pytest.approx(0.0, abs=1e-12)
    assert ex.expected("02.2") == pytest.approx(g1dd, rel=1e-12)
    assert ex.expected("02.2") == pytest.approx(-3 * 9.98 / (8 / 3), rel=1e-12)   # Table 1: m1 = m2 = 2, l1 = 1
    # 03.1: CM1 at the rail's height, CM2 l2/2 below it: E = V = -m2 g l2 / 2.
    assert ex.expected("03.1") == pytest.approx(-p.m2 * p.g * p.l2 / 2, rel=1e-12)
    # 04.1: Newton for the total mass holds at every instant for the mass centre, so the
    # model's accelerations at eq. (22)'s start (at rest: no centripetal terms) under the
    # all-parameters loads must give a_G = Fex / (ma + m1 + m2) (the registry's formula is
    # the same law written for the settled motion; tests/course/test_exercises_03_04.py checks it
    # at the end of the simulated run).
    P4 = p.replace(b1=5, b2=5, k1=40, k2=20)
    L4 = pd.Loads(M1=-15, M2=15, Me=15, Fex=10, Fey=-30)
    y = np.array([1.0, math.pi, math.pi, 0.0, 0.0, 0.0])
    xdd, g1dd, g2dd = pd.rhs(0.0, y, P4, L4)[3:]
    a_G = (p.ma * xdd + p.m1 * (xdd + p.l1 / 2 * math.cos(y[1]) * g1dd)
           + p.m2 * (xdd + p.l1 * math.cos(y[1]) * g1dd + p.l2 / 2 * math.cos(y[2]) * g2dd)) / (p.ma + p.m1 + p.m2)
    assert abs(g1dd) > 1 and abs(g2dd) > 1  # the bars do move: the check is not trivial
    assert ex.expected("04.1") == pytest.approx(a_G, rel=1e-10)
    # 05.4: statics by hand: bar 2 about B, both bars about A (bar i receives -M_i).
    M2 = -p.m2 * p.g * p.l2 / 2
    M1 = -(p.m1 * p.g * p.l1 / 2 + p.m2 * p.g * (p.l1 + p.l2 / 2))
    assert ex.expected("05.4") == pytest.approx([M1, M2], rel=1e-9)
    # 06.1: upright, gravity's stiffness is negative in both bar coordinates:
    # two real pairs +-lambda, one unstable per bar; the free cart adds a double zero.
    assert ex.expected("06.1") == 2


def test_expression_exercise_accepts_the_hand_form(capsys):
    # 02.1 by hand: m2 v_CM2^(gamma1) . v_CM2^(gamma2) + J2 w^1 . w^2 (= 0)
    #             = m2 (l1 cos g1, l1 sin g1) . (l2/2 cos g2, l2/2 sin g2).
    m2, l1, l2, g1, g2 = sm.symbols("m_2 l_1 l_2 gamma_1 gamma_2", positive=True)
    ok, out = _check(capsys, "02.1", m2 * l1 * l2 * sm.cos(g1 - g2) / 2)
    assert ok, out
    ok, out = _check(capsys, "02.1", "m_2*l_1*l_2*cos(gamma_1 - gamma_2)/2")
    assert ok, out
    ok, out = _check(capsys, "02.1", "l_1*l_2*m_2*cos(gamma_1(t) - gamma_2(t))/2")   # as SymPy prints it
    assert ok, out
    ok, out = _check(capsys, "02.1", m2 * l1 * sm.cos(g1 - g2) / 2)
    assert not ok and "l_2" in out


def test_energy_dissipated_by_simulation():
    # 03.2 by simulation: after 60 s of damped motion the energy has fallen to
    # the hanging value (conservation of horizontal momentum, which starts at 0).
    p = pd.PAPER.replace(b1=0.7, b2=0.7)
    y0 = np.array(nb03._Y03_2)
    sol = pd.simulate(y0, (0, 60), p, rtol=1e-9, atol=1e-9)
    dissipated = pd.energy(y0, p) - pd.energy(sol.y[:, -1], p)
    assert ex.expected("03.2") == pytest.approx(dissipated, rel=1e-6)


def test_push_turns_the_bars_oppositely(capsys):
    # 06.2 by hand: upright at rest, M0 a = e_x (no velocity terms, gravity has no moment yet), with
    # M0 from the upright mass matrix's formulas (notebook 07, section 5.1) for Table 1: m_a = 1, m_i = 2, l_i = 1.
    M0 = np.array([[5.0, -3.0, -1.0], [-3.0, 8 / 3, 1.0], [-1.0, 1.0, 2 / 3]])
    a = np.linalg.solve(M0, [1.0, 0.0, 0.0])
    assert a == pytest.approx(np.array([7.0, 9.0, -3.0]) / 11, rel=1e-12)
    assert ex.expected("06.2") == "gamma1 grows, gamma2 falls"       # 9/11 > 0 > -3/11
    assert ex.verdict("06.2", "gamma1 grows, gamma2 falls").correct
    for wrong, word in (("both grow", "not welded"), ("both fall", "gamma1 grows"), ("gamma1 falls, gamma2 grows", "other way")):
        ok, out = _check(capsys, "06.2", wrong)
        assert not ok and word in out


def test_paper_gain_by_simulation():
    # The paper's Fk = -K (y - Xd) brings a perturbed upright state back on the nonlinear model
    # (the slowest pole, about -0.33 1/s, sets 40 s): the gain exercise 06.3 uses is stabilizing.
    Xd = pd.upright(2, x=1.0)     # the paper's target
    # eq. (24) as printed: K = [1 320.59 -347.43 4.05 6.75 -54.07].
    K = np.array([1.0, 320.59, -347.43, 4.05, 6.75, -54.07])
    loads = pd.Loads(Fk=lambda t, y: -K @ (y - Xd))
    sol = pd.simulate(Xd + np.array([0.0, 0.05, -0.05, 0.0, 0.0, 0.0]), (0, 40), pd.PAPER, loads)
    assert np.max(np.abs(sol.y[:, -1] - Xd)) < 1e-4


def test_cart_offset_under_a_push():
    # 06.3: in a steady state nothing accelerates, so Fk = -Fd, the bars rest upright, and
    # -K_x (x - 1) = -Fd: x - 1 = Fd / K_x with eq. (24)'s K_x = 1 (the paper's print).
    assert ex.expected("06.3") == pytest.approx(1.0 / 1.0, rel=1e-9)
    # The nonlinear closed loop pushed by Fd = 1 N settles there (slowest pole about -0.33 1/s: 60 s).
    Xd = pd.upright(2, x=1.0)     # the paper's target
    K = np.array([1.0, 320.59, -347.43, 4.05, 6.75, -54.07])  # eq. (24) as printed
    sol = pd.simulate(Xd, (0, 60), pd.PAPER, pd.Loads(Fk=lambda t, y: 1.0 - K @ (y - Xd)))
    assert sol.y[0, -1] - Xd[0] == pytest.approx(ex.expected("06.3"), rel=1e-5)
    assert np.abs(sol.y[1:, -1] - Xd[1:]).max() < 1e-6  # the bars upright and everything at rest


# --------------------------------------------------------------------------- wrong answers

@pytest.mark.parametrize("answer, words", [
    ("5", "text"), (True, "boolean"), ([5.0], "single number"), (5 + 1j, "complex"),
    (float("nan"), "finite"), (sm.Symbol("m"), "SymPy expression"), (object(), "expected a number"),
])
def test_number_rejects_wrong_types(answer, words, capsys):
    ok, out = _check(capsys, "00.2", answer)
    assert ok is False and out.startswith("[00.2] not yet") and words in out


def test_number_reports_how_far_off(capsys):
    right = ex.expected("03.1")
    ok, out = _check(capsys, "03.1", right * 1.1)
    # 10 % more negative than expected: the size is compared, not the signed value.
    assert not ok and "about 10 % too large in size" in out and "Hint:" in out
    # Beyond a factor of two a ratio, never a percentage in scientific notation.
    ok, out = _check(capsys, "03.1", right * 3.2)
    assert not ok and "about 3.2 times too large in size" in out and "e+" not in out
    ok, out = _check(capsys, "03.1", right / 40)
    assert not ok and "about 40 times too small in size" in out
    # The wrong sign and the wrong size (the case that printed "too large by about 2.2e+02 %").
    ok, out = _check(capsys, "03.1", -1.2 * right)
    assert not ok and "wrong sign, and its size is about 20 % too large" in out
    ok, out = _check(capsys, "03.1", 0)
    assert not ok and "not zero" in out
    ok, out = _check(capsys, "03.1", -right)
    assert not ok and "sign" in out
    ok, out = _check(capsys, "03.1", right * (1 + 1e-9))  # inside rtol = 1e-6
    assert ok


def test_number_accepts_numpy_and_sympy_scalars(capsys):
    # 00.2: m1 l1^2 / 12 + m1 (l1 / 2)^2 = 2/12 + 2/4 = 2/3 kg m^2 with Table 1's m1 = 2 kg, l1 = 1 m.
    for answer in (np.float32(2 / 3), np.array(2 / 3), sm.Rational(2, 3), sm.Float(2 / 3)):
        ok, out = _check(capsys, "00.2", answer)
        assert ok, out
    # 06.1: a whole number, given as a NumPy integer.
    ok, out = _check(capsys, "06.1", np.int64(2))
    assert ok, out


def _hanging_mass_matrix():
    # Hanging, by hand from Table 2's partial velocities (rods about their ends, bar 2's mass at B).
    p = pd.PAPER
    return np.array([[p.ma + p.m1 + p.m2, (p.m1 / 2 + p.m2) * p.l1, p.m2 * p.l2 / 2],
                     [(p.m1 / 2 + p.m2) * p.l1, (p.m1 / 3 + p.m2) * p.l1 ** 2, p.m2 * p.l1 * p.l2 / 2],
                     [p.m2 * p.l2 / 2, p.m2 * p.l1 * p.l2 / 2, p.m2 * p.l2 ** 2 / 3]])


@pytest.fixture
def array_exercises():
    # Array exercises of their own (the engine's array kind, whatever the notebooks ask): the
    # hanging mass matrix, and the position of E at x = 0.5, gamma = (pi/3, pi/2).
    ex.register("99.8", lambda: np.asarray(pd.mass_matrix(np.zeros(3), pd.PAPER), dtype=float), "array",
                shape=(3, 3), rtol=1e-6, atol=1e-9)
    ex.register("99.9", lambda: np.asarray(pd.positions(np.array([0.5, math.pi / 3, math.pi / 2]), pd.PAPER)["P2"]),
                "array", shape=(2,), unit="m", rtol=1e-6, atol=1e-9)
    yield
    ex.REGISTRY.pop("99.8", None)
    ex.REGISTRY.pop("99.9", None)


@pytest.mark.parametrize("answer, words", [
    ([1.0, 2.0, 3.0], "expected shape (2,), got shape (3,)"),
    ([[1.0, 2.0]], "arranged differently"),
    ("ab", "expected an array"),
    ([1.0, "a"], "not numbers"),
    ([[1.0, 2.0], [3.0]], "different lengths"),
])
def test_array_rejects_wrong_shape_and_type(answer, words, capsys, array_exercises):
    ok, out = _check(capsys, "99.9", answer)
    assert ok is False and out.startswith("[99.9] not yet") and words in out


def test_array_reports_the_worst_entry(capsys, array_exercises):
    right = _hanging_mass_matrix()
    assert ex.expected("99.8") == pytest.approx(right, abs=1e-12)   # the package's M is the hand one
    wrong = right.copy()
    wrong[1, 2] += 0.5
    ok, out = _check(capsys, "99.8", wrong)
    assert not ok and "1 of 9 entries" in out and "(1, 2)" in out and "off by 0.5" in out
    ok, out = _check(capsys, "99.8", right.tolist())
    assert ok, out


def test_unordered_array_accepts_any_order(capsys):
    # The closed-loop poles with eq. (24)'s gain: their order does not matter.
    A, B = pd.linearize(pd.upright(), pd.PAPER)
    K = np.array([[1.0, 320.59, -347.43, 4.05, 6.75, -54.07]])
    poles = np.linalg.eigvals(A - B @ K)
    try:
        ex.register("99.7", lambda: poles, "array", shape=(6,), unordered=True, rtol=1e-3, atol=1e-6)
        rng = np.random.default_rng(1)
        ok, out = _check(capsys, "99.7", rng.permutation(poles))
        assert ok, out
        ok, out = _check(capsys, "99.7", poles.real)  # the imaginary parts dropped
        assert not ok and "do not match" in out
    finally:
        ex.REGISTRY.pop("99.7", None)


@pytest.mark.parametrize("id_, answer, words", [
    ("06.1", 2.5, "whole number"), ("06.1", "2", "text"), ("06.1", True, "boolean"),
    ("06.1", 3, "too many"), ("06.2", 1, "expected text"), ("06.2", "up", "is not one of"),
    ("02.1", 3, "should also contain"), ("02.1", "m_2*(", "could not read"), ("02.1", [1], "SymPy expression"),
])
def test_other_kinds_reject_with_a_reason(id_, answer, words, capsys):
    ok, out = _check(capsys, id_, answer)
    assert ok is False and out.startswith(f"[{id_}] not yet") and words in out


def test_unknown_ids_are_reported(capsys):
    for bad in ("98.9", 3.1, None, ["x"]):
        ok, out = _check(capsys, bad, 1.0)
        assert ok is False and "unknown exercise" in out and "00.1" in out


class _Hostile:
    """An answer whose every conversion raises."""

    def __repr__(self):
        raise RuntimeError("repr")

    def __float__(self):
        raise RuntimeError("float")

    def __complex__(self):
        raise RuntimeError("complex")

    def __array__(self, *args, **kwargs):
        raise RuntimeError("array")

    def __eq__(self, other):
        raise RuntimeError("eq")

    __hash__ = object.__hash__


@pytest.mark.parametrize("id_", ex.ids())
def test_hostile_answer_does_not_raise(id_, capsys):
    ok, out = _check(capsys, id_, _Hostile())
    assert ok is False and out.startswith(f"[{id_}] not yet")


_ANSWERS = st.one_of(
    st.none(), st.booleans(), st.integers(), st.floats(allow_nan=True, allow_infinity=True),
    st.complex_numbers(), st.text(max_size=8), st.binary(max_size=4),
    st.lists(st.floats(allow_nan=True), max_size=7),
    st.lists(st.lists(st.integers(-3, 3), max_size=3), max_size=3),
    st.dictionaries(st.text(max_size=2), st.integers(), max_size=2),
    hnp.arrays(np.float64, hnp.array_shapes(min_dims=0, max_dims=2, max_side=6)),
    hnp.arrays(np.complex128, st.sampled_from([(6,), (2,), (3, 3)])),
)


@settings(max_examples=40, deadline=None)
@given(id_=st.sampled_from(ex.ids()), answer=_ANSWERS)
def test_check_never_raises(id_, answer):
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        returned = ex.check(id_, answer)
    out = buf.getvalue()
    v = ex.verdict(id_, answer)
    assert returned is None, "check() shows its verdict once: printed, no Out[...]"
    assert out.count("\n") == 1 and out.startswith(f"[{id_}] ")
    assert out == v.text + "\n" and v.status in ex.STATUSES
    assert ("] correct." in out) == v.correct == bool(v)


# --------------------------------------------------------------------------- registering

def test_register_validates_and_an_exercise_is_a_few_lines(capsys):
    try:
        ex.register("99.1", lambda: 2.0 * 3.0, "number", hint="multiply", rtol=1e-9)
        assert ex.verdict("99.1", 6.0) and not ex.verdict("99.1", 7.0)
        ex.check("99.1", 7.0)
        assert "Hint: multiply" in capsys.readouterr().out
        with pytest.raises(ValueError, match="already registered"):
            ex.register("99.1", lambda: 1.0, "number")
    finally:
        ex.REGISTRY.pop("99.1", None)
    with pytest.raises(ValueError, match="NN.K"):
        ex.register("3.1", lambda: 1.0, "number")
    with pytest.raises(ValueError, match="kind must be one of"):
        ex.register("99.2", lambda: 1.0, "float")
    with pytest.raises(ValueError, match="rtol"):
        ex.register("99.3", lambda: 1.0, "number", rtol=-1)
    with pytest.raises(ValueError, match="choices"):
        ex.register("99.4", lambda: "a", "choice")
    with pytest.raises(ValueError, match="must assign answer_99_8"):
        ex.register("99.8", lambda: 1.0, "number", solution="x = 1.0")
    with pytest.raises(ValueError, match="must be the code"):
        ex.register("99.8", lambda: 1.0, "number", solution=1.0)
    try:
        ex.register("99.6", lambda: "Radau", "choice", choices=("RK45", "Radau"))
        assert ex.verdict("99.6", "  radau ") and not ex.verdict("99.6", "RK45")
        assert not ex.verdict("99.6", "Euler") and not ex.verdict("99.6", 3)
        out = " ".join(ex.verdict("99.6", a).text for a in ("RK45", "Euler", 3))
        assert "'RK45' is not right" in out and "is not one of" in out and "expected text" in out
    finally:
        ex.REGISTRY.pop("99.6", None)
    assert not {"99.2", "99.3", "99.4", "99.8"} & set(ex.REGISTRY)


def test_broken_solver_is_reported_not_raised(capsys):
    def broken():
        raise ZeroDivisionError("boom")

    try:
        ex.register("99.5", broken, "number")
        ok, out = _check(capsys, "99.5", 1.0)
        assert ok is False and "bug in the course" in out and "boom" in out
    finally:
        ex.REGISTRY.pop("99.5", None)


# --------------------------------------------------------------------------- expressions (issue 32)
# An expression answer is compared after the kinematic equations and the names are made the same, then
# simplified, then evaluated at random points over every branch (angles over more than a full turn and
# negative, the other symbols over decades and both signs): see pendulum/course/expressions.py.

_M2, _L1, _L2, _G1, _G2 = sm.symbols("m_2 l_1 l_2 gamma_1 gamma_2")
_RIGHT_02_1 = _M2 * _L1 * _L2 * sm.cos(_G1 - _G2) / 2      # by hand (test_expression_exercise_accepts_the_hand_form)


@pytest.mark.parametrize("answer, words", [
    (_M2 * _L1 * _L2 * sm.Abs(sm.cos(_G1 - _G2)) / 2, "Abs(cos(gamma_1 - gamma_2))"),   # the two cases
    (_M2 * _L1 * _L2 * sm.cos(sm.sqrt(_G1**2) - _G2) / 2, "sqrt(gamma_1**2)"),
    (sm.Piecewise((_RIGHT_02_1, _G1 - _G2 < sm.pi / 2), (0, True)), "Piecewise"),
    (-_RIGHT_02_1, "sign of the whole expression"),
    (_M2 * _L1 * _L2 * (sm.cos(_G1) * sm.cos(_G2) - sm.sin(_G1) * sm.sin(_G2)) / 2, "sign of the term"),
    (_M2 * _L1 * _L2 * sm.cos(_G1 + _G2) / 2, "sign of the term"),   # cos(a + b): the sin sin term flipped
    (_M2 * _L1 * _L2 * sm.sin(_G1 - _G2) / 2, "not equal"),
    (_RIGHT_02_1 + 1 / (_G1 - _G1), "infinite or undefined"),                       # zoo: no point to compare at
])
def test_02_1_wrong_forms_are_refused_and_say_what_differs(answer, words):
    v = ex.verdict("02.1", answer)
    assert not v.correct and words in v.text, v.text


def _paper_names(expr):
    # The paper's names: m2, l1, gamma1 for m_2, l_1, gamma_1.
    return expr.xreplace({s: sm.Symbol(s.name.replace("_", "")) for s in expr.free_symbols})


def _time_functions(expr):
    t = sm.Symbol("t")
    return expr.xreplace({s: sm.Function(s.name)(t) for s in expr.free_symbols if s.name.startswith("gamma")})


def _positive(expr):
    return expr.xreplace({s: sm.Symbol(s.name, positive=True) for s in expr.free_symbols})


_REWRITES = {"expand_trig": lambda e: sm.expand(sm.expand_trig(e)), "factor": sm.factor,
             "trigsimp": sm.trigsimp, "paper names": _paper_names, "functions of time": _time_functions,
             "positive symbols": _positive, "float half": lambda e: e.xreplace({sm.Rational(1, 2): 0.5}),
             "even cosine": lambda e: e.subs(sm.cos(_G1 - _G2), sm.cos(_G2 - _G1), evaluate=False),
             "text": str}


@settings(max_examples=30, deadline=None)
@given(steps=st.lists(st.sampled_from(sorted(_REWRITES)), min_size=1, max_size=3))
def test_02_1_every_right_form_is_accepted(steps):
    answer = _RIGHT_02_1
    steps = [s for s in steps if s != "text"] + ["text"] * ("text" in steps)   # typed text comes last
    for step in steps:
        answer = _REWRITES[step](answer)
    v = ex.verdict("02.1", answer)
    assert v.correct, (steps, answer, v.text)


def _wrong_variants(e, data):
    """A variant of ``e`` drawn by hypothesis: a sign slip in one term, an absolute value, sqrt(x**2), a
    case split, a factor, a sine for a cosine, a symbol negated."""
    terms = sm.Add.make_args(sm.expand(sm.expand_trig(e)))
    symbols = sorted(e.free_symbols, key=lambda s: s.name)
    kind = data.draw(st.sampled_from(["term sign", "Abs", "sqrt", "Piecewise", "factor", "sin", "negated"]))
    s = data.draw(st.sampled_from(symbols))
    if kind == "term sign":
        k = data.draw(st.integers(0, len(terms) - 1))
        return kind, sm.Add(*terms) - 2 * terms[k]
    if kind == "Abs":
        return kind, e.xreplace({s: sm.Abs(s)}) if data.draw(st.booleans()) else sm.Abs(e)
    if kind == "sqrt":
        return kind, e.xreplace({s: sm.sqrt(s**2)})
    if kind == "Piecewise":
        return kind, sm.Piecewise((e, s > 0), (data.draw(st.sampled_from([0, -e, 2 * e])), True))
    if kind == "factor":
        return kind, e * data.draw(st.sampled_from([2, 3, -1, sm.Rational(1, 2), sm.Rational(2, 3)]))
    if kind == "sin":
        return kind, e.replace(sm.cos, sm.sin)
    return kind, e.xreplace({s: -s})


def _differs_by_hand(a, e, positive):
    # The oracle, independent of the checker's points: SymPy's own evaluation at a few fixed points with
    # negative values (but for the symbols the exercise declares positive, masses and lengths) and angles
    # beyond a quarter turn.
    symbols = sorted(a.free_symbols | e.free_symbols, key=lambda s: s.name)
    for values in ([-1.3, 0.7, 2.9, -0.4, 1.9, -2.6, 4.1, 0.9], [2.2, -3.7, -0.8, 1.6, -5.0, 0.35, -1.1, 3.3]):
        at = {s: sm.Float(abs(v) if s.name in positive else v, 40) for s, v in zip(symbols, values * 2)}
        if abs(sm.N((a - e).xreplace(at), 40)) > 1e-20:
            return True
    return False


@settings(max_examples=40, deadline=None)
@given(id_=st.sampled_from(["02.1", "02.4"]), data=st.data())
def test_wrong_variants_are_refused(id_, data):
    from hypothesis import assume

    from pendulum.course import expressions as xp

    raw = ex.expected(id_)
    positive = {s.name for s in raw.free_symbols if s.is_positive}     # the package's masses and lengths
    e = xp.standard_form(raw, ex.REGISTRY[id_].kinematics)
    kind, wrong = _wrong_variants(e, data)
    assume(_differs_by_hand(wrong, e, positive))      # Abs(l) for a length l > 0 is right, not a slip
    v = ex.verdict(id_, wrong)
    assert not v.correct and v.text.startswith(f"[{id_}] not yet"), (kind, wrong)


def test_a_deeply_nested_answer_is_named_as_such():
    import sys

    deep = _G1
    for _ in range(150):
        deep = sm.cos(deep)
    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(250)          # the depth a deeper answer would reach at the default limit
    try:
        v = ex.verdict("02.1", deep * _M2 * _L1 * _L2 * _G2)
    finally:
        sys.setrecursionlimit(limit)
    assert not v.correct and "nested too deeply" in v.text, v.text


def test_symbols_the_exercise_declares_positive_are_drawn_positive():
    # sqrt(g/l) and sqrt(g)/sqrt(l) are the same for g, l > 0 (a pendulum's rate), not for g > 0 > l; and
    # Abs(m_2) is m_2 for a mass. Angles and speeds keep both signs: Abs(cos(...)) is still refused above.
    g, l = sm.symbols("g l", positive=True)
    try:
        ex.register("99.8", lambda: sm.sqrt(g / l), "expression")
        assert ex.verdict("99.8", sm.sqrt(sm.Symbol("g")) / sm.sqrt(sm.Symbol("l"))).correct
        assert not ex.verdict("99.8", sm.sqrt(l / g)).correct
    finally:
        ex.REGISTRY.pop("99.8", None)
    assert ex.verdict("02.1", sm.Abs(_M2) * _L1 * _L2 * sm.cos(_G1 - _G2) / 2).correct
