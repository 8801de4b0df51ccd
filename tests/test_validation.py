"""Bad input gets a ValueError that names the field and the allowed range."""
import math

import numpy as np
import pytest

import pendulum as pd

GOOD = dict(g=9.81, ma=1.0, m1=2.0, m2=2.0, l1=1.0, l2=1.0)


# The ranges are pendulum.parameters.PARAMETER_RANGES (reasons in its comment):
# masses and lengths in [1e-6, 1e6], g in [0, 1e3], springs and dampers in [0, 1e6].
@pytest.mark.parametrize("field, unit", [("ma", "kg"), ("m1", "kg"), ("m2", "kg"), ("l1", "m"), ("l2", "m")])
@pytest.mark.parametrize("value", [0.0, -1.0, 1e-300, 9.9e-7, 1.01e6, 1e300])
def test_masses_and_lengths_must_be_in_range(field, unit, value):
    with pytest.raises(ValueError, match=rf"^{field} must be a finite number in \[1e-6, 1e6\] {unit}, got"):
        pd.Parameters(**{**GOOD, field: value})
    for edge in (1e-6, 1e6):  # the ends are allowed
        assert getattr(pd.Parameters(**{**GOOD, field: edge}), field) == edge


@pytest.mark.parametrize("field, high", [("g", "1000"), ("k1", "1e6"), ("b1", "1e6"), ("k2", "1e6"), ("b2", "1e6")])
def test_gravity_springs_dampers_must_be_in_range(field, high):
    for bad in (-0.5, 2 * float(high)):
        with pytest.raises(ValueError, match=rf"^{field} must be a finite number in \[0, {high}\]"):
            pd.Parameters(**{**GOOD, field: bad})
    assert getattr(pd.Parameters(**{**GOOD, field: 0.0}), field) == 0.0


@pytest.mark.parametrize("field", list(GOOD) + ["k1", "b2"])
@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_parameters_must_be_finite(field, value):
    with pytest.raises(ValueError, match=rf"{field} must be finite"):
        pd.Parameters(**{**GOOD, field: value})


@pytest.mark.parametrize("value", ["1", None, True, 1 + 2j, np.array([1.0])])
def test_parameters_must_be_real_numbers(value):
    with pytest.raises(TypeError, match="m1 must be a real number"):
        pd.Parameters(**{**GOOD, "m1": value})
    # Also a ValueError, as before the package told the two apart.
    with pytest.raises(ValueError, match="m1 must be a real number"):
        pd.Parameters(**{**GOOD, "m1": value})


def test_replace_validates_and_rejects_unknown_fields():
    with pytest.raises(ValueError, match=r"l2 must be a finite number in \[1e-6, 1e6\] m"):
        pd.PAPER.replace(l2=0)
    with pytest.raises(ValueError, match="unknown parameter"):
        pd.PAPER.replace(mass=1)


@pytest.mark.parametrize("name", ["Fk", "M1", "M2", "Me", "Fex", "Fey"])
def test_loads_must_be_finite_numbers_or_callables(name):
    with pytest.raises(ValueError, match=rf"Loads.{name} must be finite"):
        pd.Loads(**{name: math.nan})
    pd.Loads(**{name: lambda t, y: 0.0})


@pytest.mark.parametrize("y", [np.zeros(5), np.zeros((3, 2)), np.zeros((6, 2, 2)), [[0.0] * 6]])
def test_state_of_wrong_shape(y):
    with pytest.raises(ValueError, match=r"y must have shape \(6,\) or \(6, N\)"):
        pd.rhs(0.0, y, pd.PAPER)
    with pytest.raises(ValueError, match=r"y0 must have shape"):
        pd.simulate(y, (0, 1))


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_state_must_be_finite(bad):
    y = np.zeros(6)
    y[2] = bad
    with pytest.raises(ValueError, match="y must be finite"):
        pd.rhs(0.0, y, pd.PAPER)
    with pytest.raises(ValueError, match="y must be finite"):
        pd.energy(y, pd.PAPER)
    with pytest.raises(ValueError, match="y0 must be finite"):
        pd.simulate(y, (0, 1))
    Y = np.zeros((6, 3))
    Y[1, 2] = bad
    with pytest.raises(ValueError, match="y must be finite"):
        pd.rhs(0.0, Y, pd.PAPER)


def test_mass_matrix_checks_q():
    with pytest.raises(ValueError, match=r"q must have shape \(3,\)"):
        pd.mass_matrix(np.zeros(6), pd.PAPER)


def test_params_and_loads_types():
    with pytest.raises(TypeError, match="params must be a Parameters"):
        pd.rhs(0.0, np.zeros(6), {"g": 9.81})
    with pytest.raises(TypeError, match="loads must be a Loads"):
        pd.rhs(0.0, np.zeros(6), pd.PAPER, 3.0)


@pytest.mark.parametrize("t_span, match", [((1, 0), r"t_span\[1\] > t_span\[0\]"),
                                           ((0, math.nan), r"t_span\[1\] must be finite"),
                                           ("ab", "t_span must be a pair"),
                                           ((0,), "t_span must be a pair")])
def test_simulate_t_span(t_span, match):
    with pytest.raises(ValueError, match=match):
        pd.simulate(np.zeros(6), t_span)


@pytest.mark.parametrize("kw, match", [({"method": "Euler"}, "method must be one of"),
                                       ({"rtol": 0.0}, r"rtol must be a finite number in \[2.22045e-14, 0.1\]"),
                                       ({"atol": -1.0}, r"atol must be a finite number in \(1e-300, 1\]"),
                                       ({"t_eval": [0, 2]}, "t_eval must lie within")])
def test_simulate_options(kw, match):
    with pytest.raises(ValueError, match=match):
        pd.simulate(np.zeros(6), (0, 1), **kw)


def test_integrator_failure_is_reported():
    # A load that blows up: it is named, with the time, as the cause.
    loads = pd.Loads(Fk=lambda t, y: math.inf if t > 0.1 else 0.0)
    with pytest.raises(pd.IntegrationError, match=r"load Fk returned inf at t = 0\.1\d* s"):
        pd.simulate(np.zeros(6), (0, 1), loads=loads)


def test_integrator_failure_is_a_value_error():
    assert issubclass(pd.IntegrationError, ValueError)


def test_linearize_input_names():
    with pytest.raises(ValueError, match="inputs must be names among"):
        pd.linearize(pd.upright(), pd.PAPER, inputs=("F",))
    with pytest.raises(TypeError, match=r"inputs must be a sequence of names.*\('Fk',\)"):
        pd.linearize(pd.upright(), pd.PAPER, inputs="Fk")
    with pytest.raises(ValueError, match=r"y_eq must have shape \(6,\)"):
        pd.linearize(np.zeros((6, 2)), pd.PAPER)


def test_inverse_dynamics_shapes():
    with pytest.raises(ValueError, match="same shape"):
        pd.inverse_dynamics(np.zeros(3), np.zeros(3), np.zeros((3, 2)), pd.PAPER)
    with pytest.raises(ValueError, match=r"qdd must have shape \(3,\)"):
        pd.inverse_dynamics(np.zeros(3), np.zeros(3), np.zeros(4), pd.PAPER)


def test_zero_dimensional_arrays_per_bar():
    # Found by the hypothesis property in test_robustness: a 0-d array has __len__ but no length.
    with pytest.raises(TypeError, match=r"^b must be a number or a sequence"):
        pd.Parameters(g=9.81, ma=1.0, m=(1.0, 1.0), l=(1.0, 1.0), b=np.array("x"))
    # A 0-d NumPy number is one number for every bar, as a Python float is.
    assert pd.Parameters(g=9.81, ma=1.0, m=(1.0, 1.0), l=(1.0, 1.0), b=np.array(0.5)).b == (0.5, 0.5)


def test_atol_below_its_range_is_refused():
    # ATOL_RANGE's lower end (1e-300: below it the error control underflows) is enforced, as documented.
    with pytest.raises(ValueError, match="atol"):
        pd.simulate(pd.hanging(), (0.0, 1.0), atol=1e-320)
