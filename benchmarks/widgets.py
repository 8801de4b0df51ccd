"""Redraw time of each slider explorer in ``pendulum.widgets`` (issue 12).

Run: ``python benchmarks/widgets.py``. A redraw is what an explorer does when a
slider is released: call its static twin ``*_figure(**values)`` and display the
figure, which in JupyterLab's inline backend means rendering it to PNG
(``IPython.core.pylabtools.print_figure``, the call the inline backend makes),
then closing it. The script times exactly that, for each explorer at its slider
start values and at a few moved values, and prints it beside a baseline timed in
the same run (one ``pendulum.simulate`` of the free motion over 10 s from both
bars horizontal, package defaults), so that a slow or loaded machine shows.
Target (issue 12): a redraw of notebook 03's damped-motion explorer within 0.3 s.
"""
import math
import time
import timeit

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from IPython.core.pylabtools import print_figure  # noqa: E402

import pendulum as pd  # noqa: E402
from pendulum import widgets  # noqa: E402
from pendulum.plotting import use_course_style  # noqa: E402

TARGET = 0.3  # s, notebook 03's slider (issue 12)

#: Explorer -> (its figure function, the slider values timed: the start values first).
CASES = {
    "free_motion (notebook 03)": (widgets.free_motion_figure, [
        {}, {"b1": 0.0, "b2": 0.0}, {"b1": 5.0, "b2": 5.0}, {"gamma1": math.pi - 0.2, "gamma2": math.pi}]),
    "circle_speed (notebook 05)": (widgets.circle_speed_figure, [
        {}, {"omega": 5.0}, {"gamma2": 3 * math.pi / 4}]),
    "lqr (notebook 06)": (widgets.lqr_figure, [
        {}, {"q_angles": 1e4}, {"R": 1e-3}, {"tilt_deg": 40.0}]),
}


def best(fn, repeat=3):
    """The fastest of ``repeat`` calls [s]: the least disturbed by the machine's other work."""
    return min(timeit.repeat(fn, number=1, repeat=repeat))


def redraw(figure_fn, values, split=None):
    """One redraw as the explorer does it: the figure, rendered as the inline backend renders it.
    With ``split`` (a list), appends (figure time, render time)."""
    t0 = time.perf_counter()
    fig = figure_fn(**values)
    t1 = time.perf_counter()
    print_figure(fig, "png", bbox_inches="tight")
    plt.close(fig)
    if split is not None:
        split.append((t1 - t0, time.perf_counter() - t1))


def main():
    use_course_style()
    y0 = np.array([0.0, math.pi / 2, math.pi / 2, 0.0, 0.0, 0.0])
    pd.simulate(y0, (0, 10), pd.PAPER)  # imports and first-call costs
    base = best(lambda: pd.simulate(y0, (0, 10), pd.PAPER))
    print(f"baseline: pd.simulate, free motion over 10 s (DOP853, rtol = atol = 1e-10): {1e3 * base:.0f} ms")
    print(f"{'explorer':28}  {'slider values':34}  {'redraw [ms]':>11}  {'x baseline':>10}  "
          f"{'figure fn [ms]':>14}  {'PNG [ms]':>8}")
    worst = {}
    for name, (fn, cases) in CASES.items():
        redraw(fn, {})  # first-call costs (imports, matplotlib fonts)
        for values in cases:
            split = []
            t = best(lambda: redraw(fn, values, split))
            worst[name] = max(worst.get(name, 0.0), t)
            t_fig, t_png = min(split, key=sum)
            shown = ", ".join(f"{k}={v:.3g}" for k, v in values.items()) or "start values"
            print(f"{name:28}  {shown:34}  {1e3 * t:11.0f}  {t / base:10.1f}  {1e3 * t_fig:14.0f}  {1e3 * t_png:8.0f}")
    w = worst["free_motion (notebook 03)"]
    print(f"notebook 03's slider: slowest redraw {1e3 * w:.0f} ms, target {1e3 * TARGET:.0f} ms: "
          f"{'met' if w <= TARGET else 'NOT met'}")


if __name__ == "__main__":
    main()
