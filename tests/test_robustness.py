"""No call hangs, and every bad argument gets a TypeError or ValueError naming it.

Every call that could hang runs under :func:`time_limit` (SIGALRM), so a hang
fails its test within seconds instead of stopping CI. The expected messages
come from the issue's wording ("naming the load and the time", "naming the
field and the allowed range"); the ranges from
``pendulum.parameters.PARAMETER_RANGES``.
"""
import contextlib
import math
import re
import signal
import time
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import pendulum as pd
from pendulum.analysis import statics as eqm
from pendulum.model import NotAnEquilibriumWarning

Y = np.array([0.0, 2.0, 1.0, 0.0, 0.0, 0.0])
SECONDS = 5.0  # the acceptance bound for every case


class Hang(BaseException):
    """Raised by the alarm; a BaseException, so no ``except Exception`` in the code under test eats it."""


@contextlib.contextmanager
def time_limit(seconds=SECONDS):
    def on_alarm(signum, frame):
        raise Hang(f"still running after {seconds} s")

    previous = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def raises_quickly(exc, match, fn, *args, **kwargs):
    """``fn(*args, **kwargs)`` raises ``exc`` matching ``match`` within :data:`SECONDS`."""
    start = time.perf_counter()
    with time_limit(), pytest.raises(exc, match=match):
        fn(*args, **kwargs)
    assert time.perf_counter() - start < SECONDS


def raw_parameters(**changes):
    """The paper's :class:`pendulum.Parameters` with entries changed (``l1=1e300``) past its
    range checks (built without calling the constructor), to exercise the check of the
    right-hand side at t0 on its own."""
    fields = {"g": pd.PAPER.g, "ma": pd.PAPER.ma, **{name: list(getattr(pd.PAPER, name)) for name in "mlkb"}}
    for key, value in changes.items():
        if key in ("g", "ma"):
            fields[key] = value
        else:
            fields[key[0]][int(key[1:]) - 1] = value
    p = object.__new__(pd.Parameters)
    for name, value in fields.items():
        object.__setattr__(p, name, value if name in ("g", "ma") else tuple(value))
    object.__setattr__(p, "_tuple", (p.g, p.ma, *p.m, *p.l, *p.k, *p.b))
    return p


# -- the hangs of the issue ------------------------------------------------------

def test_tuple_of_loads_is_validated():
    raises_quickly(ValueError, r"loads\[0\] \(Fk\) must be finite, in \[-1e12, 1e12\], got nan",
                   pd.simulate, Y, (0, 1), pd.PAPER, (np.nan, 0, 0, 0, 0, 0))


def test_nan_load_at_start():
    raises_quickly(pd.IntegrationError, r"load Fk returned nan at t = 0 s",
                   pd.simulate, Y, (0, 1), pd.PAPER, pd.Loads(Fk=lambda t, y: float("nan")))


def test_huge_length_is_rejected_at_construction():
    raises_quickly(ValueError, r"^l1 must be a finite number in \[1e-6, 1e6\] m, got 1e\+300",
                   pd.PAPER.replace, l1=1e300)


@pytest.mark.parametrize("changes", [dict(l1=1e300), dict(l1=1e-300), dict(l2=1e-300)])
def test_non_finite_rhs_at_start_ends_at_once(changes):
    # Past Parameters' checks (raw_parameters), the model gives NaN or divides
    # by zero at t0; before the fix, solve_ivp's first step looped forever on NaN.
    raises_quickly(pd.IntegrationError, "right-hand side is not finite at t0 = 0 s|non-finite",
                   pd.simulate, Y, (0, 1), raw_parameters(**changes))


def test_non_finite_rhs_from_the_initial_state():
    # gamma1dot^2 = 1e320 overflows: the culprit, y0, is named with its size.
    raises_quickly(pd.IntegrationError, r"not finite at t0.*y0 \(largest \|y0\| = 1e\+160\)",
                   pd.simulate, [0, 1, 1, 0, 1e160, 0], (0, 1))


def test_time_limit_ends_a_long_integration():
    start = time.perf_counter()
    raises_quickly(pd.IntegrationError, r"DOP853 failed at t = .* stopped at the time limit \(0\.2 s",
                   pd.simulate, Y, (0, 1e6), time_limit=0.2)
    assert time.perf_counter() - start < 1.0  # the limit, plus one step and the start-up


def test_time_limit_none_or_inf_means_no_limit():
    for limit in (None, math.inf):
        assert pd.simulate(Y, (0, 0.1), time_limit=limit).status == 0


@pytest.mark.parametrize("limit, error", [(0, ValueError), (-1.0, ValueError), (math.nan, ValueError),
                                          ("1", TypeError), (True, TypeError)])
def test_time_limit_is_checked(limit, error):
    raises_quickly(error, "time_limit must be", pd.simulate, Y, (0, 1), time_limit=limit)


# -- loads that return something that is not a finite number ------------------------

BAD_LOAD_VALUES = [(math.inf, "inf"), (math.nan, "nan"), (None, r"None \(NoneType\)"),
                   ("3", r"'3' \(str\)"), (np.ones(3), r"an array of shape \(3,\)")]


@pytest.mark.parametrize("name", ["Fk", "M1", "M2", "Me", "Fex", "Fey"])
@pytest.mark.parametrize("value, shown", BAD_LOAD_VALUES)
def test_bad_load_value_names_the_load_and_the_time(name, value, shown):
    loads = pd.Loads(**{name: lambda t, y: value})
    raises_quickly(ValueError, rf"^load {name} returned {shown} at t = 0\.25 s", pd.rhs, 0.25, Y, pd.PAPER, loads)
    raises_quickly(pd.IntegrationError, rf"^load {name} returned {shown} at t = 0 s",
                   pd.simulate, Y, (0, 1), pd.PAPER, loads)


def test_bad_load_value_later_in_the_integration():
    loads = pd.Loads(M2=lambda t, y: math.inf if t > 0.3 else 0.0)
    raises_quickly(pd.IntegrationError, r"^load M2 returned inf at t = 0\.3\d* s", pd.simulate, Y, (0, 1),
                   pd.PAPER, loads)


def test_bad_load_value_in_a_batch():
    Y3 = np.tile(Y[:, None], (1, 3))
    ok = pd.Loads(Fk=lambda t, y: np.zeros(y.shape[1]))
    assert pd.simulate(Y3, (0, 0.1), loads=ok).y.shape[:2] == (6, 3)
    for value in (np.full(3, np.nan), np.ones(4)):
        raises_quickly(pd.IntegrationError, r"^load Fk returned an array.*array of shape \(3,\) for this batch",
                       pd.simulate, Y3, (0, 0.1), pd.PAPER, pd.Loads(Fk=lambda t, y: value))


def test_numpy_scalars_from_a_load_are_accepted():
    # What a load computed with NumPy returns (np.float64, a 0-d array) is a number.
    for value in (np.float64(1.5), np.array(1.5), 1.5, 3):
        r = pd.rhs(0.0, Y, pd.PAPER, pd.Loads(Fk=lambda t, y: value))
        assert np.array_equal(r, pd.rhs(0.0, Y, pd.PAPER, pd.Loads(Fk=1.5 if value != 3 else 3.0)))


def test_load_that_cannot_take_t_and_y():
    with pytest.raises(TypeError, match=r"Loads.Fk must be a callable of \(t, y\)"):
        pd.Loads(Fk=lambda t: 0.0)
    with pytest.raises(TypeError, match=r"Loads.M2 must be a callable of \(t, y\)"):
        pd.Loads(M=(0.0, lambda: 0.0))
    with pytest.raises(TypeError, match=r"Loads.M3 must be a callable of \(t, y\)"):
        pd.Loads(M3=lambda: 0.0)


# -- raw or misleading errors, and inputs accepted silently ---------------------------

def test_tiny_lengths_are_rejected_with_the_range():
    for value in (1e-300, 1e-200):
        raises_quickly(ValueError, r"^l1 must be a finite number in \[1e-6, 1e6\] m", pd.PAPER.replace, l1=value)
    raises_quickly(ValueError, r"^l2 must be a finite number in \[1e-6, 1e6\] m", pd.Parameters,
                   9.81, 1.0, (1.0, 1.0), (1.0, 1e-300))


def test_every_corner_of_the_parameter_ranges_evaluates():
    # The ranges were chosen so that the model can be evaluated anywhere in them:
    # every combination of the extreme values gives a finite rhs, energy and A.
    import itertools

    lo, hi = 1e-6, 1e6
    for g, ma, m1, m2, l1, l2, k in itertools.product((0.0, 1e3), *[(lo, hi)] * 5, (0.0, hi)):
        p = pd.Parameters(g=g, ma=ma, m1=m1, m2=m2, l1=l1, l2=l2, k1=k, k2=k, b1=k, b2=k)
        for y in (pd.upright(2, x=1.0), [0.3, 2.0, -1.0, 1.0, -2.0, 3.0]):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", NotAnEquilibriumWarning)  # the second state moves
                A, B = pd.model_for(2).linearize(y, p)
            assert np.all(np.isfinite(pd.rhs(0.0, y, p, pd.Loads(Fk=1e3, M1=-1e3)))) and np.isfinite(pd.energy(y, p))
            assert np.all(np.isfinite(A)) and np.all(np.isfinite(B))


@pytest.mark.parametrize("t_eval", [[], np.zeros((2, 2))])
def test_t_eval_empty_or_not_1d(t_eval):
    raises_quickly(ValueError, "t_eval must be a 1-D array of at least one time", pd.simulate, Y, (0, 1),
                   t_eval=t_eval)


def test_t_eval_not_increasing():
    raises_quickly(ValueError, "t_eval must be strictly increasing", pd.simulate, Y, (0, 1), t_eval=[0.5, 0.2])


def test_empty_batch():
    raises_quickly(ValueError, r"y0 must hold at least one state.*got \(6, 0\)", pd.simulate, np.zeros((6, 0)), (0, 1))
    # rhs of an empty batch is an empty batch (a valid array operation).
    assert pd.rhs(0.0, np.zeros((6, 0))).shape == (6, 0)


@pytest.mark.parametrize("y0, shown", [
    (["a", 0, 0, 0, 0, 0], r"an entry 'a' \(str\)"),
    (Y + 1j, r"complex numbers"),
    ([True, 0, 0, 0, 0, 0], r"an entry True \(bool\)"),
    (np.zeros(6, dtype=bool), "booleans"),
    ([None] * 6, r"an entry None"),
    ("000000", "got '000000'"),
    ([[0.0] * 2, [0.0]] * 3, "regular"),
])
def test_y0_of_the_wrong_type(y0, shown):
    error = ValueError if shown == "regular" else TypeError
    raises_quickly(error, rf"^y0 must hold real numbers.*{shown}", pd.simulate, y0, (0, 1))


@pytest.mark.parametrize("t_span, error, match", [
    ((False, True), TypeError, r"t_span\[0\] must be a real number, got False"),
    ((0, True), TypeError, r"t_span\[1\] must be a real number, got True"),
    (("0", "1"), TypeError, r"t_span\[0\] must be a real number, got '0'"),
    ("01", TypeError, "t_span must be a pair"),
    ((0, 1, 2), ValueError, "t_span must be a pair"),
    (3.0, TypeError, "t_span must be a pair"),
    ((0, 1j), TypeError, r"t_span\[1\] must be a real number"),
])
def test_t_span(t_span, error, match):
    raises_quickly(error, match, pd.simulate, Y, t_span)


@pytest.mark.parametrize("kw, error, match", [
    ({"max_step": math.nan}, ValueError, r"max_step must be a number > 0 s \(inf allowed\), got nan"),
    ({"max_step": 0.0}, ValueError, "max_step must be > 0"),
    ({"max_step": "1"}, TypeError, "max_step must be a real number"),
    ({"rtol": "1e-6"}, TypeError, "rtol must be a real number"),
    ({"atol": np.full(5, 1e-9)}, ValueError, r"atol must be a number in \(1e-300, 1\] or an array of shape \(6,\)"),
    ({"atol": np.array([1e-9] * 5 + [-1.0])}, ValueError, r"atol must have finite entries in \(1e-300, 1\]"),
    ({"atol": [1e-9] * 5 + [1j]}, TypeError, "atol must hold"),
    ({"method": 3}, TypeError, "method must be one of"),
    ({"dense_output": "yes"}, TypeError, "dense_output must be True or False"),
    # The number of bars comes from params: a state of two bars for three is named.
    ({"params": pd.paper_bars(3)}, ValueError, r"y0 must have shape \(8,\) or \(8, N\), got \(6,\)"),
])
def test_simulate_options_of_the_wrong_type_or_value(kw, error, match):
    raises_quickly(error, match, pd.simulate, Y, (0, 1), **kw)


def test_inputs_as_a_bare_string():
    raises_quickly(TypeError, r"^inputs must be a sequence of names.*got the string 'Fk' \(write \('Fk',\)",
                   pd.linearize, pd.upright(), pd.PAPER, inputs="Fk")
    # The sequence form still works and gives the Fk column.
    A, B = pd.linearize(pd.upright(), pd.PAPER, inputs=["Fk"])
    assert B.shape == (6, 1)


def test_any_integer_type_counts_bars():
    # numpy.int64 is an integer (numbers.Integral) and gives the very model of the int.
    assert pd.model_for(np.int64(3)) is pd.model_for(3)
    assert pd.model_for(np.int32(3)) is pd.model_for(3)
    assert pd.Parameters.uniform(np.int64(3), g=9.81, ma=1, m=1, l=1).n == 3
    assert pd.upright(np.int64(3)).shape == (8,) and pd.state_names(np.int16(1)) == ["x", "gamma1", "xdot",
                                                                                      "gamma1dot"]
    # A float or a bool is not a number of bars, even when 3 and 1 are cached.
    pd.model_for(1)
    for bad in (3.0, True):
        for fn in (pd.model_for, pd.upright, pd.hanging, pd.state_names):
            with pytest.raises(TypeError, match=r"n \(number of bars\) must be an integer >= 1"):
                fn(bad)


def test_array_atol_is_accepted_and_means_one_per_component():
    # solve_ivp's documentation: a scalar atol applies to every component, so
    # the array of six equal values must give the very same steps.
    scalar = pd.simulate(Y, (0, 2), atol=1e-9)
    array = pd.simulate(Y, (0, 2), atol=np.full(6, 1e-9))
    assert np.array_equal(scalar.t, array.t) and np.array_equal(scalar.y, array.y)
    # For a batch, the six values apply to every state of it.
    Y2 = np.stack([Y, Y + 0.1], axis=1)
    b_scalar = pd.simulate(Y2, (0, 1), atol=1e-9)
    b_array = pd.simulate(Y2, (0, 1), atol=[1e-9] * 6)
    assert np.array_equal(b_scalar.y, b_array.y)
    # Looser tolerances on the angles and their rates take fewer steps: each entry is used.
    tight = pd.simulate(Y, (0, 2), rtol=1e-6, atol=1e-9)
    loose = pd.simulate(Y, (0, 2), rtol=1e-6, atol=[1e-9, 1e-2, 1e-2, 1e-9, 1e-2, 1e-2])
    assert loose.t.size < tight.t.size


# -- linearising about a state that is not an equilibrium -------------------------------

def test_linearize_off_an_equilibrium_warns_by_how_much():
    p = pd.PAPER.replace(k1=5)
    # The spring twists joint 1 by pi at upright: its torque 5 pi accelerates bar 1.
    rate = pd.rhs(0.0, pd.upright(), p)[4]
    assert abs(rate) > 1
    with pytest.warns(NotAnEquilibriumWarning, match=rf"gamma1ddot = {rate:.3g}\), as if the state were off by "
                                                     r"about 0\.\d+") as record:
        pd.linearize(pd.upright(), p)
    assert record[0].filename == __file__  # the warning points at the caller's line
    with pytest.warns(NotAnEquilibriumWarning, match="not an equilibrium") as record:
        pd.model_for(2).linearize(pd.upright(), p)  # the model's method too
    assert record[0].filename == __file__
    with pytest.raises(ValueError, match="not an equilibrium"):
        pd.linearize(pd.upright(), p, equilibrium="raise")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        pd.linearize(pd.upright(), p, equilibrium="ignore")
    with pytest.raises(ValueError, match="equilibrium must be one of"):
        pd.linearize(pd.upright(), p, equilibrium="no")
    # Three bars: the same spring on joint 1 of paper_bars(3).
    with pytest.warns(NotAnEquilibriumWarning, match="gamma1ddot"):
        pd.linearize(pd.upright(3), pd.paper_bars(3).replace(k1=5))


def test_lqr_gain_off_an_equilibrium_warns_once_at_the_caller():
    p = pd.PAPER.replace(k1=5)
    with pytest.warns(NotAnEquilibriumWarning, match="not an equilibrium") as record:
        pd.lqr_gain(params=p)
    assert len(record) == 1 and record[0].filename == __file__
    with pytest.raises(ValueError, match="not an equilibrium"):
        pd.lqr_gain(params=p, equilibrium="raise")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        pd.lqr_gain(params=p, equilibrium="ignore")
        pd.lqr_gain()  # the paper's upright: an equilibrium, silent


def test_linearize_at_equilibria_is_silent():
    from pendulum.analysis import statics as eqm

    params = pd.PAPER.replace(b1=5, b2=5, k1=40, k2=20)
    loads = pd.Loads(M1=-15, M2=15, Me=15, Fex=10, Fey=-30)
    # Notebook 04's settled state, from the cart-frame statics (no equations of
    # motion): the bars rest relative to a cart that accelerates uniformly.
    settled = eqm.equilibria(params, loads)[0].state()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        pd.linearize(pd.upright(2, x=1.0), pd.PAPER)
        pd.linearize(pd.hanging(), pd.PAPER.replace(b1=0.7, b2=0.7))
        pd.linearize(settled, params, loads)
        pd.linearize(pd.upright(3, x=1.0), pd.Parameters.uniform(3, g=9.98, ma=1, m=2, l=1))
        pd.linearize(pd.hanging(4), pd.paper_bars(4).replace(b=0.3))
    # A bar turning is not an equilibrium, even with the bars upright.
    with pytest.warns(NotAnEquilibriumWarning, match="gamma2dot"):
        pd.linearize([1.0, np.pi, np.pi, 0.0, 0.0, 0.3], pd.PAPER)


# -- the property: malformed arguments of every public function ---------------------------

def _public_calls():
    """``{(function, argument): (call, valid arguments)}`` for each public function."""
    p, L = pd.PAPER, pd.Loads()
    q = pd.upright()[:3]
    fast = dict(time_limit=2.0)  # so that a valid but enormous t_span ends quickly too
    calls = {
        "Parameters": (pd.Parameters, dict(g=9.81, ma=1.0, m1=2.0, m2=2.0, l1=1.0, l2=1.0, k1=0.0, b2=0.0)),
        "Loads": (pd.Loads, dict(Fk=0.0, M1=0.0, Fey=0.0)),
        "Loads(M)": (pd.Loads, dict(Fk=0.0, M=(0.0, 0.0), Me=0.0)),
        "mass_matrix": (pd.mass_matrix, dict(q=q, params=p)),
        "forcing": (pd.forcing, dict(t=0.0, y=Y, params=p, loads=L)),
        "rhs": (pd.rhs, dict(t=0.0, y=Y, params=p, loads=L)),
        "energy": (pd.energy, dict(y=Y, params=p, parts=False)),
        "power": (pd.power, dict(t=0.0, y=Y, params=p, loads=L)),
        "positions": (pd.positions, dict(q=q, params=p)),
        "simulate": (lambda **kw: pd.simulate(**{**fast, **kw}),
                     dict(y0=Y, t_span=(0.0, 0.05), params=p, loads=L, method="RK45", rtol=1e-6, atol=1e-9,
                          t_eval=[0.0, 0.05], dense_output=False, max_step=1.0, time_limit=2.0)),
        "inverse_dynamics": (pd.inverse_dynamics, dict(q=q, qd=np.zeros(3), qdd=np.zeros(3), params=p)),
        "linearize": (pd.linearize, dict(y_eq=pd.upright(), params=p, loads=L, inputs=("Fk",),
                                         equilibrium="ignore")),
        "model_for": (pd.model_for, dict(n=2)),
        "model_of": (pd.model_of, dict(params=p)),
        "integrate": (lambda **kw: pd.integrate(**{**fast, **kw}),
                      dict(fun=lambda t, y: -y, y0=[1.0, 0.5], t_span=(0.0, 0.05), method="RK45", rtol=1e-6,
                           atol=1e-9, t_eval=[0.0, 0.05], dense_output=False, max_step=1.0, time_limit=2.0)),
        "equilibria": (lambda **kw: eqm.equilibria(**kw), dict(params=p, loads=L, reading="derived",
                                                              around=[0.0, 0.0], spacing=1.0)),
        "settled": (lambda **kw: eqm.settled(**kw), dict(params=p, loads=L, reading="derived", start=[0.0, 0.0])),
        "upright": (pd.upright, dict(n=2, x=0.0)),
        "hanging": (pd.hanging, dict(n=2, x=0.0)),
        "state_names": (pd.state_names, dict(n=2)),
        "plant": (pd.plant, dict(params=p, inputs=("Fk",), loads=L)),
        # Through a lambda: pd.lqr_gain is loaded on first use, not when this table is built.
        "lqr_gain": (lambda **kw: pd.lqr_gain(**kw),
                     dict(params=p, Q=None, R=1.0, y_eq=pd.upright(), equilibrium="ignore")),
        "Parameters(m, l)": (pd.Parameters, dict(g=9.81, ma=1.0, m=(1.0, 2.0), l=(1.0, 1.0), k=(0.0, 0.0),
                                                 b=0.0)),
    }
    return {(name, arg): (fn, kwargs) for name, (fn, kwargs) in calls.items() for arg in kwargs}


CALLS = _public_calls()
JUNK = [None, True, "", "abc", b"1", 1j, -1, 0, 0.0, 1e-300, 1e300, -1e300, math.nan, math.inf, -math.inf,
        [], (), [math.nan] * 6, np.zeros(5), np.zeros((6, 0)), np.zeros((6, 2)), np.full(6, 1e200),
        np.array("x"), np.zeros(6, dtype=complex), object(), {"a": 1}, lambda t, y: math.nan, np.int64(7),
        [1, 2], ("Fk",), "Fk", (0, 1e300)]
junk = st.one_of(st.sampled_from(JUNK), st.floats(allow_nan=True, allow_infinity=True),
                 st.integers(-10**6, 10**6), st.text(max_size=3), st.complex_numbers(max_magnitude=1e3),
                 st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=7),
                 st.lists(st.one_of(st.floats(-1e3, 1e3), st.booleans(), st.none()), min_size=6, max_size=6))


@settings(max_examples=250, deadline=8000, suppress_health_check=[HealthCheck.too_slow])
@given(case=st.sampled_from(sorted(CALLS)), value=junk)
def test_malformed_arguments_never_hang_and_are_named(case, value):
    name, arg = case
    fn, kwargs = CALLS[case]
    # A valid but large number of bars is derived by SymPy (cost ~ n^4, n = 5 takes
    # seconds): slow by nature, not malformed.
    assume(not (arg == "n" and isinstance(value, (int, np.integer)) and not isinstance(value, bool) and value > 5))
    with warnings.catch_warnings():
        # Overflow warnings on enormous but valid values are not the point here.
        warnings.simplefilter("ignore", RuntimeWarning)
        try:
            with time_limit():
                fn(**{**kwargs, arg: value})
        except pd.IntegrationError:
            pass  # valid arguments whose motion cannot be integrated: reported in time, not hung
        except (TypeError, ValueError) as exc:
            message = str(exc)
            # The argument by its name, or for a load or a parameter, the field's own name.
            names = {re.escape(n) for n in (arg, f"Loads.{arg}", "n (number of bars)" if arg == "n" else arg)}
            if arg in ("m", "l", "k", "b", "M"):  # or one entry of the sequence: m2, Loads.M3, ...
                names |= {rf"{arg}\d+", rf"Loads\.{arg}\d+"}
            assert any(re.search(rf"(^|[^\w.]){n}(\W|$)", message) for n in names), \
                f"{name}({arg}={value!r}) raised {type(exc).__name__} not naming {arg}: {message}"


def test_time_of_a_batch_may_be_one_per_state():
    # energy_balance evaluates power at one quadrature time per state: each column
    # must equal the single-state call at its own time (here with a time-dependent load).
    loads = pd.Loads(Fk=lambda t, y: 2.0 * t)
    t = np.array([0.0, 0.5, 1.5])
    Y3 = np.array([Y, Y + 0.1, Y - 0.2]).T
    batch = pd.rhs(t, Y3, pd.PAPER, pd.Loads(Fk=lambda t, y: 2.0 * t))
    for k in range(3):
        assert np.allclose(batch[:, k], pd.rhs(float(t[k]), Y3[:, k], pd.PAPER, loads), rtol=1e-13, atol=1e-13)
    with pytest.raises(ValueError, match=r"t must be a finite time, or 3 of them"):
        pd.rhs(np.zeros(2), Y3)
    with pytest.raises(TypeError, match="t must be a real number"):
        pd.rhs(np.zeros(2), Y)  # one state, one time


# -- what slipped through the argument checks ------------------------------------------------------

@pytest.mark.filterwarnings("ignore:invalid value encountered in multiply:RuntimeWarning")  # control, on U = inf
def test_plant_refuses_a_nan_or_infinite_input():
    # python-control's solver would otherwise loop on a NaN step size (NaN) or fail with a RuntimeError (inf).
    import control

    plant = pd.plant(pd.PAPER)
    T = np.linspace(0.0, 1.0, 11)
    for U in (np.nan, np.inf):
        raises_quickly(ValueError, r"the plant's input u \(Fk\) must be a finite number within",
                       control.input_output_response, plant, T, U=U, X0=pd.upright())
    with time_limit(), pytest.raises(ValueError, match="the plant's state x must be 6 finite numbers"):
        plant.dynamics(0.0, [0.0, np.nan, 0.0, 0.0, 0.0, 0.0], [0.0])
    with time_limit(), pytest.raises(ValueError, match="the plant's state x must be 6 finite numbers"):
        plant.dynamics(0.0, [0.0, 1.0, 0.0], [0.0])


def test_lqr_refuses_a_weight_that_leaves_the_cart_position_undetectable():
    # Q_xx = 0: x enters neither the dynamics nor the cost, so the Riccati solution leaves the
    # closed loop a pole at zero (-2e-16): not the stabilising gain the docstring promises.
    # The message names the mode (eigenvalue 0, the cart's position) and what is wrong with it.
    raises_quickly(ValueError, r"no stabilising LQR solution.*eigenvalue 0 \(mostly x\) is not detectable: Q",
                   pd.lqr_gain, Q=np.diag([0.0, 1, 1, 1, 1, 1]))


@pytest.mark.parametrize("kw, match", [({"rtol": 10.0}, r"rtol must be a finite number in \[2.22045e-14, 0.1\]"),
                                       ({"atol": 10.0}, r"atol must be a finite number in \(1e-300, 1\]"),
                                       ({"rtol": 1e-16}, "rtol must be"),
                                       ({"atol": [1e-9] * 5 + [2.0]}, r"atol must have finite entries in \(1e-300, 1\]")])
def test_tolerances_out_of_range_are_refused(kw, match):
    raises_quickly(ValueError, match, pd.simulate, Y, (0, 1), **kw)


def test_a_load_that_raises_is_named():
    raises_quickly(pd.IntegrationError, r"load Fk raised ZeroDivisionError \(division by zero\) at t = 0 s",
                   pd.simulate, Y, (0, 1), loads=pd.Loads(Fk=lambda t, y: 1 / 0))
    # Later in the run, and in a batch.
    late = pd.Loads(M2=lambda t, y: math.sqrt(-1.0) if t > 0.2 else 0.0)
    raises_quickly(pd.IntegrationError, r"load M2 raised ValueError \(math domain error\) at t = 0\.2",
                   pd.simulate, Y, (0, 1), loads=late)


def test_a_huge_load_is_named_not_left_to_the_step_size():
    # 1e300 N is finite, but far past anything the parameter ranges can balance (LOAD_LIMIT).
    raises_quickly(pd.IntegrationError, r"load Fk returned 1e\+300 at t = 0 s; a load must return a finite "
                   r"number within \+-1e\+12", pd.simulate, Y, (0, 1), loads=pd.Loads(Fk=lambda t, y: 1e300))
    raises_quickly(ValueError, r"Loads.Fk must be a finite number in \[-1e12, 1e12\]", pd.Loads, Fk=1e300)


def test_a_missing_entry_is_named():
    raises_quickly(ValueError, r"m2 missing: m given by entries needs m1..m2",
                   pd.Parameters, g=9.98, ma=1, m1=2, l1=1, l2=1)
    raises_quickly(ValueError, r"l3 given, but there are only 2 bars",
                   pd.Parameters, g=9.98, ma=1, m=(2, 2), l1=1, l2=1, l3=1)


def test_a_span_that_would_take_years_fails_at_once_with_the_estimate():
    # The rate of the first steps (x 1e12 s of span) projects far past the 60 s budget: it says so
    # within seconds instead of running the whole budget.
    start = time.perf_counter()
    with time_limit(10.0), pytest.raises(pd.IntegrationError, match=r"would take about .* years of wall clock "
                                                                       r"at the rate of its first steps"):
        pd.simulate(Y, (0.0, 1e12))
    assert time.perf_counter() - start < 10.0


def test_integrate_guards_any_right_hand_side():
    # The guarded core on its own: a harmonic oscillator (exact solution cos t), a NaN at t0, the estimate.
    from pendulum.simulation import integrate

    sol = integrate(lambda t, y: [y[1], -y[0]], [1.0, 0.0], (0.0, 1.0), t_eval=[1.0])
    assert sol.y[0, -1] == pytest.approx(math.cos(1.0), abs=1e-9)
    raises_quickly(pd.IntegrationError, "not finite at t0", integrate, lambda t, y: [math.nan], [1.0], (0, 1))
    raises_quickly(TypeError, "fun must be a callable", integrate, None, [1.0], (0, 1))
    with time_limit(10.0), pytest.raises(pd.IntegrationError, match="would take about"):
        integrate(lambda t, y: [y[1], -y[0]], [1.0, 0.0], (0.0, 1e12))


@pytest.mark.parametrize("n", [11, 20])
def test_more_bars_than_the_maximum_are_refused_before_any_derivation(n):
    from pendulum.generated import load

    raises_quickly(ValueError, rf"must be at most MAX_BARS = 10, got {n}", pd.rhs, 0.0, pd.hanging(n),
                   pd.paper_bars(n))
    raises_quickly(ValueError, rf"must be at most MAX_BARS = 10, got {n}", pd.model_for, n)
    raises_quickly(ValueError, rf"must be at most MAX_BARS = 10, got {n}", load, n)


def test_tracking_takes_params_before_loads():
    from pendulum.analysis import tracking as tr

    traj = tr.CircleTrajectory(tr.SIMULATION_1)
    run = tr.track(traj, pd.PAPER, tr.FeedForward(traj).loads(), t_max=0.05, dt=0.01)
    assert run.error.max() < 1e-6  # the feed-forward makes the reference a solution (tests/analysis)
    raises_quickly(TypeError, "params must be a Parameters object", tr.track, traj, tr.FeedForward(traj).loads())


def test_a_failure_before_the_first_output_time_is_reported():
    # solve_ivp leaves sol.t a list when it fails before the first t_eval: the budget ends first here.
    raises_quickly(pd.IntegrationError, r"DOP853 failed: stopped at the time limit", pd.simulate, Y, (0.0, 1e6),
                   t_eval=[1e6], time_limit=0.2)
