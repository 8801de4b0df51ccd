"""The sketches and state plots of pendulum.viz.plotting: nothing drawn falls outside the axes, every line named."""
import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import pendulum as pd  # noqa: E402
from pendulum.viz.plotting import draw_mechanism, plot_states  # noqa: E402

UPRIGHT_LOADS = {"M1": -15, "M2": 15, "Me": 15, "Fex": 10, "Fey": -30}  # Figure 4b's, notebook 04


def _drawn_extent(ax, fig):
    """Bounding box, in data coordinates, of every artist drawn (lines, patches, texts)."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    inv = ax.transData.inverted()
    boxes = [a.get_window_extent(renderer) for a in [*ax.lines, *ax.patches, *ax.texts]]
    corners = np.vstack([inv.transform([[b.x0, b.y0], [b.x1, b.y1]]) for b in boxes])
    return corners.min(axis=0), corners.max(axis=0)


@pytest.mark.parametrize("y, loads", [
    ((1.0, math.pi - 0.2, math.pi, 0, 0, 0), None),            # notebook 03's y0: gamma2's arc reached past x = 1.2
    ((1.0, math.pi, math.pi, 0, 0, 0), UPRIGHT_LOADS),         # notebook 04's eq. (22) with the loads
    ((0.3, 0.6, 2.0, 0, 0, 0), {"Fk": 1, "M1": 1, "M2": 1, "Me": 1, "Fex": 1, "Fey": -1}),  # notebook 00
])
def test_nothing_drawn_falls_outside_the_axes(y, loads):
    ax = draw_mechanism(y, pd.PAPER, loads=loads)
    fig = ax.figure
    lo, hi = _drawn_extent(ax, fig)
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    slack = 1e-6
    assert x0 - slack <= lo[0] and hi[0] <= x1 + slack, (lo, hi, (x0, x1))
    assert y0 - slack <= lo[1] and hi[1] <= y1 + slack, (lo, hi, (y0, y1))
    plt.close(fig)


def test_an_upright_chain_is_not_drawn_in_a_strip():
    ax = draw_mechanism((1.0, math.pi, math.pi, 0, 0, 0), pd.PAPER, loads=UPRIGHT_LOADS)
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    assert x1 - x0 >= 0.6 * (y1 - y0) - 1e-9  # min_aspect's default
    plt.close(ax.figure)


def test_a_tip_force_along_the_bar_is_drawn_ending_at_E():
    # Upright, Fey < 0 points down bar 2: drawn from above E to E, so the bar does not hide it.
    ax = draw_mechanism((1.0, math.pi, math.pi, 0, 0, 0), pd.PAPER, loads={"Fey": -30})
    E = pd.positions([1.0, math.pi, math.pi], pd.PAPER)["P2"]
    (arrow,) = ax.patches[1:]  # the cart is patch 0
    tail, head = arrow._posA_posB
    np.testing.assert_allclose(head, E, atol=1e-12)
    assert tail[1] > E[1]
    plt.close(ax.figure)


def test_limits_set_afterwards_win_and_overlays_keep_the_first_chain():
    ax = draw_mechanism((0, 0.3, 0.2, 0, 0, 0), pd.PAPER, annotate=False, label="a")
    first = ax.get_xlim(), ax.get_ylim()
    draw_mechanism((0, 0.35, 0.3, 0, 0, 0), pd.PAPER, ax=ax, annotate=False, color="C1", label="b")
    assert ax.get_xlim()[0] <= first[0][0] and ax.get_ylim()[0] <= first[1][0]
    assert [t.get_text() for t in ax.legend().get_texts()] == ["a", "b"]
    ax.set(xlim=(-3, 3))
    assert ax.get_xlim() == (-3, 3)
    plt.close(ax.figure)


def test_the_dashed_reference_gets_a_legend_entry():
    t = np.linspace(0, 1, 5)
    y = np.zeros((6, 5))
    fig = plot_states(t, y, reference=np.ones(6), reference_label="target", label="run")
    assert [x.get_text() for x in fig.axes[0].get_legend().get_texts()] == ["run", "target"]
    fig_plain = plot_states(t, y, reference=np.ones(6))
    assert fig_plain.axes[0].get_legend() is None  # unchanged without reference_label
    plt.close(fig)
    plt.close(fig_plain)


def test_three_bars_are_drawn_inside_the_axes():
    # The model comes from params.n (no model= argument): a 3-bar state is drawn
    # with its three bars, every point of it inside the limits.
    p = pd.paper_bars(3)
    y = pd.upright(3, x=0.5)
    y[1:4] = (math.pi - 0.3, math.pi + 0.2, 2.0)
    ax = draw_mechanism(y, p, loads={"Fk": 1, "Fex": 1})
    fig = ax.figure
    lo, hi = _drawn_extent(ax, fig)
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    assert x0 - 1e-6 <= lo[0] and hi[0] <= x1 + 1e-6 and y0 - 1e-6 <= lo[1] and hi[1] <= y1 + 1e-6
    E = pd.positions(y[:4], p)["P3"]
    assert x0 <= E[0] <= x1 and y0 <= E[1] <= y1
    plt.close(fig)
