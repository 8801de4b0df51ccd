"""Slider redraw times of the explorers in pendulum.viz.widgets, beside a baseline timed in the same run.

A redraw is what one slider release costs the kernel: the explorer's ``update``
(simulation or inverse dynamics, artists changed in place) and the PNG the
``ipywidgets.Image`` then shows. The baseline, timed in the same process, is one
``pendulum.simulate`` of the free motion over 10 s (package defaults), so that
numbers from a loaded or a fast machine can be compared by their ratio.

    python benchmarks/widgets.py            # best of 5 sequences, per slider move
    python benchmarks/widgets.py --old path/to/old_widgets.py
        # also time an older widgets module's redraw (its explorers' redraw, or,
        # for a module without, a new figure per move), for a before/after in one run
"""
import argparse
import importlib.util
import io
import math
import statistics
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import pendulum as pd  # noqa: E402
from pendulum.viz import widgets  # noqa: E402
from pendulum.viz.plotting import use_course_style  # noqa: E402

# Slider moves per explorer: (name, value) pairs applied one after another, each a redraw.
MOVES = {
    "free_motion (03)": [("b1", 0.0), ("b2", 2.0), ("gamma1", 1.0), ("b1", 0.7), ("gamma1", math.pi / 2)],
    "circle_speed (05)": [("omega", 2.0), ("omega", 4.0), ("gamma2", 3 * math.pi / 4), ("omega", 1.0),
                          ("gamma2", math.pi / 4)],
    "lqr (06)": [("R", 0.01), ("q_angles", 100.0), ("tilt_deg", 40.0), ("tilt_deg", 10.0), ("R", 1.0),
                 # the browser benchmark's large moves (End, Home): a fall each
                 ("tilt_deg", 60.0), ("tilt_deg", -60.0), ("tilt_deg", 10.0)],
}
# Arrow-key steps from the start (one slider step each): what fine control costs.
STEPS = {
    "free_motion (03)": [("b1", 0.8), ("b1", 0.9), ("b1", 1.0), ("b2", 0.8)],
    "circle_speed (05)": [("omega", 1.1), ("omega", 1.2), ("omega", 1.3), ("omega", 1.4)],
    "lqr (06)": [("tilt_deg", 11.0), ("tilt_deg", 12.0), ("tilt_deg", 13.0), ("R", 10 ** 0.25)],
}
FACTORIES = {"free_motion (03)": "free_motion_explorer", "circle_speed (05)": "circle_speed_explorer",
             "lqr (06)": "lqr_explorer"}
FIGURES = {"free_motion (03)": "free_motion_figure", "circle_speed (05)": "circle_speed_figure",
           "lqr (06)": "lqr_figure"}


def _png(fig):
    buf = io.BytesIO()
    fig.savefig(buf, format="png", bbox_inches="tight")  # what the inline backend does for display(fig)
    return len(buf.getvalue())


def baseline(repeat):
    y0 = np.array([0.0, 2.0, 1.0, 0.0, 0.0, 0.0])
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        pd.simulate(y0, (0, 10), pd.PAPER)
        times.append(time.perf_counter() - t)
    return min(times)


def new_redraws(name, repeat, module=widgets, moves=MOVES):
    """Each move's redraw, as a slider release triggers it, in a sequence of moves on a fresh explorer;
    the best of ``repeat`` sequences per move. (Re-timing one move with unchanged values would time
    a redraw that keeps every axis, which is not what the move cost.)"""
    best = [math.inf] * len(moves[name])
    for _ in range(repeat):
        box = getattr(module, FACTORIES[name])()
        by_key = {}
        for c in box.children[0].children:
            for key in ("b1", "b2", "gamma1", "gamma2", "omega", "q_x", "q_angles", "q_rates", "R", "tilt"):
                if c.description.startswith(key):
                    by_key.setdefault(key, c)
        for k, (key, value) in enumerate(moves[name]):
            control = by_key["tilt" if key == "tilt_deg" else key]
            t = time.perf_counter()
            control.value = value  # the explorer's observer redraws
            best[k] = min(best[k], time.perf_counter() - t)
        plt.close(box.figure)
    return best


def old_redraws(module, name, repeat):
    figure = getattr(module, FIGURES[name])
    import inspect

    values = {k: p.default for k, p in inspect.signature(figure).parameters.items()
              if p.default is not inspect.Parameter.empty and p.kind is inspect.Parameter.POSITIONAL_OR_KEYWORD}
    times = []
    for key, value in MOVES[name]:
        values[key] = value
        best = math.inf
        for _ in range(repeat):
            t = time.perf_counter()
            fig = figure(**values)
            _png(fig)
            plt.close(fig)
            best = min(best, time.perf_counter() - t)
        times.append(best)
    return times


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--old", help="path of an older pendulum/widgets.py to time beside this one")
    args = ap.parse_args()
    use_course_style()
    old = None
    if args.old:
        spec = importlib.util.spec_from_file_location("pendulum._old_widgets", args.old)
        old = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(old)
    base = baseline(args.repeat)
    print(f"baseline: one pd.simulate of the free motion over 10 s: {base * 1e3:.0f} ms")
    print(f"{'explorer':26s}  {'redraw, median [s]':>18s}  {'max [s]':>8s}  {'/ baseline':>10s}"
          + ("  old median [s]  old max [s]" if old else ""))
    for moves, kind in ((MOVES, "moves"), (STEPS, "steps")):
        for name in moves:
            new = new_redraws(name, args.repeat, moves=moves)
            line = (f"{name + ', ' + kind:26s}  {statistics.median(new):18.3f}  {max(new):8.3f}  "
                    f"{statistics.median(new) / base:10.1f}")
            if old:
                # An older module with in-place explorers is timed the same way; one without, by its figures.
                was = (new_redraws(name, args.repeat, old, moves) if hasattr(old, "_explorer")
                       else old_redraws(old, name, args.repeat))
                line += f"  {statistics.median(was):14.3f}  {max(was):11.3f}"
            print(line)


if __name__ == "__main__":
    main()
