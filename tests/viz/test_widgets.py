"""pendulum.viz.widgets: the static figures show what their explorers start with, and say true things."""
import inspect
import math
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import pendulum as pd  # noqa: E402
from pendulum.analysis import basins  # noqa: E402
from pendulum.viz import redraw, widgets  # noqa: E402

EXPLORERS = [(widgets.free_motion_explorer, widgets.free_motion_figure),
             (widgets.circle_speed_explorer, widgets.circle_speed_figure),
             (widgets.lqr_explorer, widgets.lqr_figure)]


def _controls(box):
    return {c.description: c for c in box.children[0].children}


@pytest.mark.parametrize("explorer, figure", EXPLORERS)
def test_sliders_start_at_the_static_figure(explorer, figure):
    box = explorer()
    defaults = {k: v.default for k, v in inspect.signature(figure).parameters.items()
                if v.kind is inspect.Parameter.POSITIONAL_OR_KEYWORD}
    values = [c.value for c in box.children[0].children]
    assert values == pytest.approx(list(defaults.values()))
    assert all(getattr(c, "continuous_update", False) is False for c in box.children[0].children
               if hasattr(c, "continuous_update"))


def test_explorer_redraws_with_the_slider_values():
    import ipywidgets

    calls = []

    def fake_build(a=1.0, *, fixed=None):
        calls.append(("build", a, fixed))
        fig, ax = plt.subplots()
        (line,) = ax.plot([0, 1], [0, a])

        def update(a):
            calls.append(("update", a))
            line.set_data([0, 1], [0, a])

        return fig, update

    slider = ipywidgets.FloatSlider(value=1.0)
    box = widgets._explorer(fake_build, {"a": slider}, {"fixed": "kept"})
    first = box.image.value
    slider.value = 2.5
    # Built once, then updated in place (no new figure per move), and the image changes.
    assert calls == [("build", 1.0, "kept"), ("update", 2.5)]
    assert box.image.value != first and bytes(box.image.value).startswith(b"\x89PNG")
    assert plt.get_fignums() == [], "the explorer's figure is not left on pyplot's list"


@pytest.mark.parametrize("explorer, figure", EXPLORERS)
def test_redraw_after_moves_equals_the_static_figure(explorer, figure):
    # Updating the artists in place must draw what a fresh static figure draws for the
    # same values: move every slider away and back, then compare the titles and data.
    box = explorer()
    controls = list(box.children[0].children)
    start = [c.value for c in controls]
    for c in controls:
        if hasattr(c, "options"):
            c.value = c.options[-1][1]
        else:
            c.value = min(c.max, c.value * 1.5 + 1) if not isinstance(c, __import__("ipywidgets").FloatLogSlider) \
                else c.value * 10 ** c.step
    for c, v in zip(controls, start):
        c.value = v
    fresh = figure()
    assert _title(box.figure) == _title(fresh)
    for ax_a, ax_b in zip(box.figure.axes, fresh.axes):
        for la, lb in zip(ax_a.lines, ax_b.lines):
            assert np.allclose(la.get_ydata(), lb.get_ydata(), rtol=1e-4, atol=1e-6)
    plt.close(fresh)


def _title(fig):
    return " ".join(t.get_text() for t in fig.texts) + " ".join(ax.get_title() for ax in fig.axes)


def test_free_motion_figure_energy():
    # Undamped: the energy in the title is the same at both ends (conservation);
    # damped: it falls (the dampers only take energy).
    fig = widgets.free_motion_figure(b1=0.0, b2=0.0, t_end=3.0, samples=61)
    E = [float(v) for v in re.findall(r"E = (-?\d+\.\d+) J at t = 0, (-?\d+\.\d+) J", _title(fig))[0]]
    assert E[0] == pytest.approx(E[1], abs=0.01)
    assert E[0] == pytest.approx(pd.energy(np.array([0, math.pi / 2, math.pi / 2, 0, 0, 0])), abs=0.01)
    plt.close(fig)
    fig = widgets.free_motion_figure(t_end=3.0, samples=61)
    E = [float(v) for v in re.findall(r"E = (-?\d+\.\d+) J at t = 0, (-?\d+\.\d+) J", _title(fig))[0]]
    # The fall is the dampers' work, by another route: their power integrated along the
    # same motion (pendulum.analysis.energy), with the default b1 = b2 = 0.7.
    from pendulum.analysis.energy import energy_balance

    damped = pd.PAPER.replace(b1=0.7, b2=0.7)
    sol = pd.simulate([0, math.pi / 2, math.pi / 2, 0, 0, 0], (0, 3.0), damped, dense_output=True)
    D = energy_balance(sol, damped).dissipated[-1]
    assert D > 1.0  # the dampers have taken something: not the undamped case again
    assert E[1] == pytest.approx(E[0] - D, abs=0.01)
    assert "-0.00" not in _title(fig)
    plt.close(fig)


def test_circle_speed_figure_tends_to_statics():
    # At omega -> 0 the feed-forward is the static holding torque, whatever the
    # phase: bar 2 at gamma2 = pi/4 is held by M2 = -m2 g (l2/2) sin(gamma2)
    # (gravity's moment about B; bar 2 receives -M2).
    p = pd.PAPER
    fig = widgets.circle_speed_figure(omega=1e-3)
    M2 = fig.axes[1].lines[2].get_ydata()
    assert M2 == pytest.approx(-p.m2 * p.g * p.l2 / 2 * math.sin(math.pi / 4), rel=1e-5)
    plt.close(fig)


def test_lqr_figure_verdicts():
    from scipy.linalg import solve_continuous_are

    fig = widgets.lqr_figure(q_x=2.0, R=0.5, t_end=20.0)
    assert "recovers" in _title(fig)
    # The poles drawn are those of A - B K with K = R^-1 B' P from the Riccati
    # equation solved here (scipy), not through pendulum.analysis.lqr / control.
    from pendulum.analysis.lqr import PAPER_XD

    A, B = pd.linearize(PAPER_XD, pd.PAPER)
    Q = np.diag([2.0, 1, 1, 1, 1, 1])
    P = solve_continuous_are(A, B, Q, np.array([[0.5]]))
    poles = np.linalg.eigvals(A - B @ (B.T @ P / 0.5))
    drawn = fig.axes[0].lines[1]
    drawn = np.asarray(drawn.get_xdata()) + 1j * np.asarray(drawn.get_ydata())
    assert np.sort_complex(drawn) == pytest.approx(np.sort_complex(poles), rel=1e-6)
    assert f"slowest pole Re = {poles.real.max():.3f}" in _title(fig)
    plt.close(fig)
    fig = widgets.lqr_figure(tilt_deg=60.0, t_end=4.0)
    assert "falls" in _title(fig)
    # A fall is drawn up to the bar passing the horizontal, on an axis clipped to +-120 deg,
    # not the spinning after it (which reached thousands of degrees).
    ax = fig.axes[1]
    assert max(np.abs(line.get_ydata()).max() for line in ax.lines) < 180
    assert ax.get_ylim()[1] <= widgets.ANGLE_CLIP_DEG
    assert ax.get_xlim()[1] < 4.0  # the fall is shown over a readable stretch, not the whole run
    assert any(t.get_text() == "FELL" and t.get_visible() for t in ax.texts)
    plt.close(fig)


@pytest.mark.parametrize("call, field", [
    (lambda: widgets.free_motion_figure(b1=-1), "b1"),
    (lambda: widgets.free_motion_figure(t_end=0), "t_end"),
    (lambda: widgets.circle_speed_figure(omega=0), "omega"),
    (lambda: widgets.lqr_figure(R=0), "R"),
    (lambda: widgets.lqr_figure(q_x=-1), "q_x"),
])
def test_bad_values_raise_naming_the_field(call, field):
    # The message starts with the field's name (a bare substring such as "R" would match almost anything).
    with pytest.raises(ValueError, match=rf"^{field} must"):
        call()


def test_lqr_figure_verdict_turns_where_the_batch_does():
    # Notebook 06 sweeps bar 1's tilt with basins.basin (one batch, its own tolerances);
    # the explorer's verdict (one start, 20 s) must turn at the same degree,
    # and the explorer's start (10 deg) must be inside.
    from pendulum.analysis import lqr

    # The explorer starts at the paper's Xd (the cart at x = 1): so does the sweep.
    K = pd.lqr_gain(lqr.PAPER_XD).K
    tilt = np.arange(0.0, 41.0)
    starts = np.repeat(lqr.PAPER_XD[:, None], tilt.size, axis=1)
    starts[1] += np.radians(tilt)
    sweep = basins.basin(starts, K, pd.PAPER, y_eq=lqr.PAPER_XD, t_end=30.0)
    n_ok = int(sweep.converged.sum())
    assert sweep.converged[:n_ok].all() and sweep.fell[n_ok:].all()
    edge = tilt[n_ok - 1]
    assert 10.0 < edge
    for value, verdict in ((edge, "recovers"), (edge + 1, "falls")):
        fig = widgets.lqr_figure(tilt_deg=value)
        assert verdict in _title(fig), (value, _title(fig))
        plt.close(fig)


@pytest.mark.parametrize("explorer, figure", EXPLORERS)
def test_explorer_is_shown_pixel_for_pixel_within_the_window(explorer, figure):
    box = explorer()
    width, height = box.figure.canvas.get_width_height()
    # The image is displayed at the size it is drawn (no stretching: a 648 px PNG was shown at 949 px).
    assert box.image.layout.width == f"{width}px" and box.image.layout.height == "auto"
    assert width <= widgets.IMAGE_WIDTH_PX and height <= widgets.IMAGE_HEIGHT_PX
    assert max(width / widgets.IMAGE_WIDTH_PX, height / widgets.IMAGE_HEIGHT_PX) == pytest.approx(1, abs=0.01)
    # Wide tracks for fine control, and the note that says the arrow keys step.
    assert all(c.layout.width == f"{widgets.SLIDER_WIDTH_PX}px" for c in box.children[0].children)
    assert "arrow keys" in box.children[1].value
    plt.close(box.figure)


@pytest.mark.parametrize("explorer, figure", EXPLORERS)
def test_explorer_text_form_is_readable(explorer, figure):
    # What a viewer without a kernel shows: a sentence, not "VBox(children=(HBox(...".
    box = explorer()
    text = box._repr_mimebundle_()["text/plain"]
    assert not text.startswith("VBox(") and "explorer" in text and "live kernel" in text
    plt.close(box.figure)


def _pixels(png):
    import io

    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=int)


def _complete_draw(fig):
    """The figure drawn the ordinary way, every artist at once (no layers, no pasted legends)."""
    for a in fig.findobj():
        a.set_animated(False)
    return _pixels(redraw.figure_png(fig))


def _same_picture(a, b):
    # The same picture up to antialiasing at a few edges (a pasted legend's blend rounds differently).
    return a.shape == b.shape and np.mean(np.abs(a - b) > 8) < 1e-3


def _step(control):
    import ipywidgets

    if hasattr(control, "options"):
        values = [v for _, v in control.options]
        control.value = values[(values.index(control.value) + 1) % len(values)]
    elif isinstance(control, ipywidgets.FloatLogSlider):
        control.value = min(control.value * control.base ** control.step, control.base ** control.max)
    else:
        control.value = min(control.value + control.step, control.max)


@pytest.mark.parametrize("explorer, figure", EXPLORERS)
def test_a_move_draws_what_a_full_draw_draws(explorer, figure):
    # The shortcuts (axes kept, frames restored, frames of one axis redrawn, legends pasted) must give
    # the image a complete draw of the same figure gives, after each of a sequence of moves.
    box = explorer()
    controls = box.children[0].children
    for control in (controls[0], controls[-1], controls[-1], controls[0]):
        _step(control)
        assert _same_picture(_pixels(bytes(box.image.value)), _complete_draw(box.figure)), control.description
    box.redraw()  # the same values again: nothing to draw
    assert _same_picture(_pixels(bytes(box.image.value)), _complete_draw(box.figure))
    draws = box.redrawer.draws
    # Most of the five redraws took a shortcut (a move that changes limits of 03's figure, which has a
    # suptitle and so no tiles, draws it whole).
    assert draws["fast"] + draws["frame"] + draws["kept"] >= 3, draws
    plt.close(box.figure)


def test_lqr_tilt_move_leaves_the_poles_alone():
    # The tilt does not change the design: its move keeps the pole axis's pixels as they were, and
    # redraws the trace axis only (the poles and their legend are not drawn again).
    box = widgets.lqr_explorer()
    tilt = dict(zip(_slider_names(widgets.lqr_explorer), box.children[0].children))["tilt_deg"]
    before = _pixels(bytes(box.image.value))
    tilt.value = 11.0
    after = _pixels(bytes(box.image.value))
    draws = box.redrawer.draws
    assert draws["kept"] == 1 and draws["full"] == 1, draws
    height = after.shape[0]
    (poles, _, _), (traces, _, _) = box.redrawer.tiles
    rows = slice(height - int(poles.y1), height - int(poles.y0))
    assert np.array_equal(after[rows, int(poles.x0):int(poles.x1)], before[rows, int(poles.x0):int(poles.x1)])
    rows = slice(height - int(traces.y1), height - int(traces.y0))
    assert not np.array_equal(after[rows, int(traces.x0):int(traces.x1)], before[rows, int(traces.x0):int(traces.x1)])
    assert _same_picture(after, _complete_draw(box.figure))
    plt.close(box.figure)


def test_lqr_frames_seen_before_are_found_again():
    # A fall (60 deg) and a recovery (10 deg) have different time axes; back and forth, the fall's frame is
    # drawn once and then found again, as is the start's (drawn with the first image), and the image is
    # still what a complete draw gives.
    box = widgets.lqr_explorer()
    tilt = dict(zip(_slider_names(widgets.lqr_explorer), box.children[0].children))["tilt_deg"]
    for value in (60.0, 10.0, 60.0, 10.0, 60.0):
        tilt.value = value
    assert box.redrawer.draws["frame"] == 1 and box.redrawer.draws["full"] == 1, box.redrawer.draws
    assert _same_picture(_pixels(bytes(box.image.value)), _complete_draw(box.figure))
    plt.close(box.figure)


def test_a_move_that_reaches_into_another_axis_draws_everything():
    # The safety net: a title grown over the neighbouring axis's tile is caught (its pixels outside its
    # own tile changed) and the whole figure is drawn, so the neighbour's pixels are not left stale.
    import ipywidgets

    def build(a=1.0):
        fig, (left, right) = plt.subplots(1, 2, figsize=(8, 3))
        (line,) = left.plot([0, 1], [0, 1])
        right.plot([0, 1], [1, 0])
        left.set_title("short")
        fig.tight_layout()

        def update(a):
            line.set_data([0, 1], [0, a])
            left.set_title("a title far too long for its axis, " * int(a) if a > 1 else "short")

        return fig, update

    slider = ipywidgets.FloatSlider(value=1.0, min=0.0, max=3.0)
    box = widgets._explorer(build, {"a": slider}, {})
    assert box.redrawer.tiles is not None
    slider.value = 0.5   # the short title: the left axis alone
    assert box.redrawer.draws == {"full": 1, "frame": 0, "fast": 1, "kept": 1}
    slider.value = 3.0   # over the right axis: caught, drawn whole
    assert box.redrawer.draws["full"] == 2
    assert _same_picture(_pixels(bytes(box.image.value)), _complete_draw(box.figure))
    plt.close(box.figure)


def test_free_motion_explorer_fits_a_laptop_screen():
    # A 768 px screen leaves about 625 px to the page (browser bars and the taskbar; headless Chromium
    # at 1366 x 768 gives the same), and JupyterLab's menu, tabs and toolbar take about 120 of it: a
    # notebook view about 504 px high. The cell's code, its two rows of sliders and the note took 155 px
    # in benchmarks/widgets_browser.py: the image may be at most about 349 px high.
    box = widgets.free_motion_explorer()
    width, height = box.figure.canvas.get_width_height()
    assert height <= 345 and width <= widgets.IMAGE_WIDTH_PX
    plt.close(box.figure)
    # Only the explorer's figure is shorter: the static one (stored in notebook 03) keeps plot_states's size.
    fig = widgets.free_motion_figure(t_end=1.0, samples=11)
    assert tuple(fig.get_size_inches()) == pytest.approx((9.0, 6.3))
    plt.close(fig)


def _titles(fig):
    out = [ax.title for ax in fig.axes if ax.get_title()]
    return out + ([fig._suptitle] if fig._suptitle is not None else [])


@pytest.mark.parametrize("explorer, moves", [
    (widgets.free_motion_explorer, {"b1": 5.0}),
    (widgets.circle_speed_explorer, {"omega": 5.0}),
    (widgets.lqr_explorer, {"tilt_deg": -60.0}),   # the longest title: a fall, with a four-digit force
])
def test_explorer_titles_are_readable_and_not_clipped(explorer, moves):
    box = explorer()
    fig = box.figure
    by_name = {name: c for name, c in zip(_slider_names(explorer), box.children[0].children)}
    for name, value in moves.items():
        by_name[name].value = value
    renderer = fig.canvas.get_renderer()
    for t in _titles(fig):
        # A title's letters at least 16 px on the image shown pixel for pixel (font size in pt x dpi / 72),
        # kept after the move (the updates change the text only).
        assert t.get_fontsize() * fig.dpi / 72 >= 16
        box_ = t.get_window_extent(renderer)
        assert box_.x0 >= 0 and box_.x1 <= fig.bbox.x1 and box_.y1 <= fig.bbox.y1, t.get_text()
    plt.close(fig)


def _slider_names(explorer):
    figure = {widgets.free_motion_explorer: widgets.free_motion_figure,
              widgets.circle_speed_explorer: widgets.circle_speed_figure,
              widgets.lqr_explorer: widgets.lqr_figure}[explorer]
    return [k for k, v in inspect.signature(figure).parameters.items() if v.kind is inspect.Parameter.POSITIONAL_OR_KEYWORD]


@pytest.mark.parametrize("values", [{"tilt_deg": 60.0}, {"tilt_deg": 25.0}, {"R": 0.1, "tilt_deg": 25.0}])
def test_lqr_explorer_after_a_large_move_answers_what_the_static_figure_does(values):
    # The explorer's shortcuts (the design kept per weights, the frames kept) must not change its answer:
    # after a large move its titles and curves are those of lqr_figure at the same setting.
    box = widgets.lqr_explorer()
    by_name = dict(zip(_slider_names(widgets.lqr_explorer), box.children[0].children))
    by_name["tilt_deg"].value = -60.0   # somewhere else first (a fall), then the large move
    for name, value in values.items():
        by_name[name].value = value
    fresh = widgets.lqr_figure(**values)
    assert _title(box.figure) == _title(fresh)
    for ax_a, ax_b in zip(box.figure.axes, fresh.axes):
        for la, lb in zip(ax_a.lines, ax_b.lines):
            assert np.allclose(la.get_xdata(), lb.get_xdata()) and np.allclose(la.get_ydata(), lb.get_ydata())
    plt.close(fresh)
    plt.close(box.figure)
