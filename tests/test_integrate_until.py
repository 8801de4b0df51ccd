"""Piecewise integration until a test holds (pendulum.simulation.integrate_until).

Expected values come from physics worked out by hand (a rod pendulum's
small-angle quarter period, uniform translation without gravity), from the
schedule of pieces counted by hand, and from one continuous simulate call;
never from the function's own output.
"""
import math

import numpy as np
import pytest

import pendulum as pd
from pendulum.simulation import IntegrationError, integrate_until

#: Bar 1 a rod pendulum: a cart too heavy to move (1e6 kg) and a bar 2 too light to matter (1e-6 kg).
ROD = pd.PAPER.replace(ma=1e6, m2=1e-6)
THETA0 = 0.01  # rad from hanging: the period exceeds the small-angle one by THETA0^2 / 16 = 6e-6


def test_rod_pendulum_stops_in_the_piece_of_its_quarter_period():
    # A uniform rod about its end: omega^2 = (m g l / 2) / (m l^2 / 3) = 3 g / (2 l); released
    # from rest at THETA0 it first passes hanging after a quarter period, pi / (2 omega).
    t_quarter = math.pi / 2 * math.sqrt(2 * ROD.l1 / (3 * ROD.g))
    dt = 1e-3
    times = np.arange(0, 1001) * dt
    calls = []

    def passed_hanging(t, y):
        calls.append(t.size - 1)
        return bool(np.any(y[1] < 0))

    run = integrate_until([0.0, THETA0, THETA0, 0.0, 0.0, 0.0], times, ROD, stop=passed_hanging, pieces=[10])
    assert run.stopped and run.failure is None and run.y.shape == (6, run.t.size)
    first = run.t[np.argmax(run.y[1] < 0)]
    assert t_quarter - 1e-4 < first < t_quarter + dt + 1e-4  # the first sample past it
    assert run.t[-1] - first < 10 * dt  # and no further than the end of that piece
    assert calls == [10] * len(calls) and run.t[-1] == pytest.approx(10 * dt * len(calls), abs=1e-12)
    np.testing.assert_array_equal(run.t, times[: run.t.size])
    np.testing.assert_array_equal(run.final, run.y[:, -1])
    # The same samples as one continuous run, to the tolerance (the pieces restart the solver).
    whole = pd.simulate([0.0, THETA0, THETA0, 0.0, 0.0, 0.0], (0.0, run.t[-1]), ROD, t_eval=run.t)
    np.testing.assert_allclose(run.y, whole.y, rtol=0, atol=1e-9)


def test_batch_drops_each_run_at_its_crossing_and_restarts_the_pieces():
    # Without gravity, a chain moving as one body with speed v translates: x = v t. Crossing x = 1
    # happens at t = 1 / v: 0.5 s for v = 2, 1 s for v = 1, never for v = 0.
    free = pd.PAPER.replace(g=0.0)
    v = np.array([2.0, 1.0, 0.0])
    y0 = np.zeros((6, 3))
    y0[1], y0[2] = 0.3, -0.4  # any angles: they do not change
    y0[3] = v
    times = np.linspace(0.0, 3.0, 301)  # dt = 0.01
    seen = []

    def crossed(t, y, index):
        seen.append((t.size - 1, index.tolist()))
        return y[0, :, -1] > 1.0

    run = integrate_until(y0, times, free, stop=crossed, pieces=(5, 10, 20))
    # Pieces by hand: 5, 10, 20, 20 samples end at 0.55 s, past v = 2's crossing; again from 5:
    # 0.60, 0.70, 0.90, 1.10 s, past v = 1's; then 1.15, 1.25 and 20 at a time to 2.85, 15 to 3.0.
    assert [n for n, _ in seen] == [5, 10, 20, 20, 5, 10, 20, 20, 5, 10] + [20] * 8 + [15]
    assert [ix for _, ix in seen[:5]] == [[0, 1, 2]] * 4 + [[1, 2]]
    assert seen[8][1] == [2] and seen[-1][1] == [2]
    assert run.stopped.tolist() == [True, True, False] and run.y is None
    np.testing.assert_allclose(run.final[0], [2.0 * 0.55, 1.0 * 1.10, 0.0], atol=1e-9)
    np.testing.assert_allclose(run.final[1:3], y0[1:3], atol=1e-9)
    assert run.t[-1] == 3.0


def test_a_failing_piece_ends_the_run_or_raises():
    # A load that turns NaN after 0.5 s: the pieces of 0.1 s up to 0.5 s succeed.
    loads = pd.Loads(Fk=lambda t, y: math.nan if t > 0.5 else 0.0)
    times = np.linspace(0.0, 1.0, 101)
    never = lambda t, y: False  # noqa: E731
    run = integrate_until(pd.hanging(), times, pd.PAPER, loads, stop=never, pieces=[10], on_error="stop")
    assert "Fk" in run.failure and not run.stopped
    assert run.t[-1] == pytest.approx(0.5) and run.y.shape == (6, 51)
    with pytest.raises(IntegrationError, match="Fk"):
        integrate_until(pd.hanging(), times, pd.PAPER, loads, stop=never, pieces=[10])


def test_time_limit_bounds_the_whole_call():
    with pytest.raises(IntegrationError, match="time limit"):
        integrate_until(pd.upright(), np.linspace(0, 1, 11), stop=lambda t, y: False, pieces=[1], time_limit=1e-9)


@pytest.mark.parametrize("kwargs, error, field", [
    ({"times": [0.0, 1.0, 1.0]}, ValueError, "times"),
    ({"times": [0.0]}, ValueError, "times"),
    ({"times": "0 1"}, TypeError, "times"),
    ({"stop": None}, TypeError, "stop"),
    ({"stop": lambda t, y: "yes"}, TypeError, "stop"),
    ({"stop": lambda t, y: np.array([True, False])}, ValueError, "stop"),
    ({"pieces": []}, ValueError, "pieces"),
    ({"pieces": 3}, TypeError, "pieces"),
    ({"pieces": [2, 0]}, ValueError, r"pieces\[1\]"),
    ({"pieces": [1.5]}, TypeError, r"pieces\[0\]"),
    ({"on_error": "ignore"}, ValueError, "on_error"),
    ({"time_limit": 0}, ValueError, "time_limit"),
    ({"y0": np.zeros((6, 2, 2))}, ValueError, "y0"),
    ({"rtol": -1.0}, ValueError, "rtol"),
])
def test_bad_input(kwargs, error, field):
    args = {"y0": pd.hanging(), "times": [0.0, 0.5, 1.0], "stop": lambda t, y: False, "pieces": [1], **kwargs}
    with pytest.raises(error, match=rf"^{field} must"):
        integrate_until(args.pop("y0"), args.pop("times"), **args)
