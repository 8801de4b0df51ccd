"""Slider explorers for the notebooks, each with a static twin for nbval and web readers.

Every explorer ``*_explorer()`` is an ipywidgets box of sliders over one
figure; its twin ``*_figure(**values)`` draws the same figure for given slider
values, and the sliders start at that function's defaults, so the static
figure in a notebook is exactly what the explorer shows before it is touched.
A notebook shows both, in two cells::

    fig = pendulum.viz.widgets.free_motion_figure()     # checked by nbval, seen on the web

    # NBVAL_IGNORE_OUTPUT
    pendulum.viz.widgets.free_motion_explorer()         # needs a live kernel

(Assign the figure rather than ending the line with ``;``: nbval runs cells
with ``store_history=False``, where IPython does not see the ``;``.)

Explorers:

* :func:`free_motion_explorer` -- joint dampers ``b1, b2`` and the initial
  angles of the free motion (paper: Damped free fall, Figure 4a);
* :func:`circle_speed_explorer` -- the angular speed on the inverse-dynamics
  circle and the loads the feed-forward needs (paper: Inverse dynamics, eq. 23);
* :func:`lqr_explorer` -- the LQR weights ``Q`` (grouped: cart position,
  angles, speeds) and ``R``, the closed-loop poles, and the nonlinear recovery
  from a tilted start (paper: Linear quadratic regulator, eq. 24, Figure 7).

ipywidgets is imported only by the explorers, so the figures need only matplotlib.
"""
from __future__ import annotations

import collections
import functools
import inspect
import math

import numpy as np

from pendulum.checks import check_number
from pendulum.model import energy, inverse_dynamics, positions
from pendulum.parameters import PAPER
from pendulum.simulation import integrate_until, simulate

__all__ = ["free_motion_figure", "free_motion_explorer", "circle_speed_figure", "circle_speed_explorer",
           "lqr_figure", "lqr_explorer"]


def _defaults(fn):
    """The keyword defaults of ``fn``: the explorer's slider start values."""
    return {name: p.default for name, p in inspect.signature(fn).parameters.items()
            if p.default is not inspect.Parameter.empty}


def _fixed(value, digits=2):
    """``value`` at a fixed precision, never ``-0.00`` (a rounding residue is not a sign)."""
    return f"{round(float(value), digits) + 0.0:.{digits}f}"


#: The explorers' image is drawn at most this wide and this tall [CSS px], and shown at exactly that
#: size: a notebook column is about 950 px wide, and sliders plus figure stay within a 700 px window.
IMAGE_WIDTH_PX, IMAGE_HEIGHT_PX = 900, 560

#: The slider's width [CSS px], track and readout included: long enough for fine steps by mouse.
SLIDER_WIDTH_PX = 440

#: The explorers' titles [pt], whatever a static figure uses: at the explorer's 90 dpi, 14 pt is 17.5 px,
#: the size of the course style's axis labels on a projector, not the 12 px of "small".
EXPLORER_TITLE_PT = 14.0

_KEYS_NOTE = ("Drag a slider, or click it and press the arrow keys for one step at a time; "
              "the figure redraws when the slider is released.")


def _canvas(fig):
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    return fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)


def _encode(canvas):
    """The canvas's pixels as PNG bytes, as drawn (no draw here)."""
    import io

    from PIL import Image

    buf = io.BytesIO()
    image = Image.frombuffer("RGBA", canvas.get_width_height(), canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
    # Little compression: the PNG goes to the browser over a local socket, and zlib's default costs time.
    image.save(buf, format="png", compress_level=1)
    return buf.getvalue()


def _png(fig):
    """The figure as PNG bytes, at the figure's own dpi: one Agg draw, without
    ``savefig``'s tight-bbox pass (which draws the figure twice)."""
    canvas = _canvas(fig)
    canvas.draw()
    return _encode(canvas)


class _Redrawer:
    """The explorer's image after a move, redrawing only what the move changed.

    Two layers: the frames (axes, ticks, tick labels, grids, patches), drawn as a
    background, and what moves over them (the lines, texts, titles and legends).
    Most of a draw is text, so a move redraws as little of it as it can:

    * an axis whose moving artists show what they showed (``tilt`` leaves the
      LQR's poles alone) is not drawn at all: its pixels stay;
    * an axis whose limits and artists stay gets its frame back from the
      background, and only its moving artists are drawn over it;
    * an axis with new limits or artists gets its frame drawn again, alone;
    * a legend is drawn once per place and then pasted (its text is fixed;
      ``loc="best"`` only chooses among a few places).

    Each axis owns a tile of the image (its tight box, out to halfway to its
    neighbours); if the tiles overlap, a figure has figure-level artists
    (a suptitle), or a moving artist leaves its tile, the whole figure is drawn
    as before: the frames, then every moving artist. To make kept limits the
    common case, an axis keeps its previous limits when the new data fit inside
    them and span at least half of them (stepping a slider then also compares
    against one fixed scale), and new limits reach out to the next round tick.
    """

    #: Legends kept as pixels, at most this many per explorer (places x legends; a handful in practice).
    SPRITES = 64

    #: Axes' frames kept for limits seen before, at most this many per explorer (a tile is about 0.6 MB):
    #: a slider moved back and forth across a change of limits then finds its frames again.
    FRAMES = 8

    def __init__(self, fig):
        self.fig = fig
        self.canvas = _canvas(fig)
        self.limits = None
        self.frames = None   # per axis: its limits and artists, as last drawn
        self.shown = None    # per axis: what its moving artists showed, as last drawn
        self.tiles = None    # per axis: [its pixels' box, its frame's pixels, its blank pixels], or None
        self.background = None  # the whole figure's frames
        self.cached = collections.OrderedDict()  # (axis, its frame) -> the tile's frame pixels
        self.image = self.pixels = None  # the last image's pixels: a region to restore, an array to compare
        self.sprites = {}
        self.draws = {"full": 0, "frame": 0, "fast": 0, "kept": 0}  # how each image was made, for the tests

    @staticmethod
    def _moving_of(ax):
        out = [*ax.lines, *ax.texts, ax.title, ax._left_title, ax._right_title]
        if ax.get_legend() is not None:
            out.append(ax.get_legend())
        return sorted(out, key=lambda a: a.get_zorder())

    def _moving(self):
        return sorted([a for ax in self.fig.axes for a in self._moving_of(ax)] + self.fig.texts,
                      key=lambda a: a.get_zorder())

    @staticmethod
    def _showing(a):
        """What a moving artist shows, as far as an explorer's update changes it (data, text, visibility)."""
        from matplotlib.legend import Legend
        from matplotlib.lines import Line2D

        if isinstance(a, Line2D):
            return a.get_visible(), a.get_xydata().tobytes()
        if isinstance(a, Legend):
            return a.get_visible(), tuple(t.get_text() for t in a.texts)
        return a.get_visible(), a.get_text(), a.get_position(), a.get_color(), a.get_fontsize()

    def _keep_limits(self):
        if self.limits is None:
            return
        for ax, old in zip(self.fig.axes, self.limits):
            for get, put, (low, high) in ((ax.get_xlim, ax.set_xlim, old[0]), (ax.get_ylim, ax.set_ylim, old[1])):
                lo, hi = get()
                slack = 1e-9 * (high - low)  # the same data autoscale to limits that differ in the last bits
                if low - slack <= lo and hi <= high + slack and hi - lo >= 0.5 * (high - low):
                    put(low, high)
                elif (ax.get_autoscalex_on() if get == ax.get_xlim else ax.get_autoscaley_on()):
                    # New limits: out to the next round tick, so that the next step of the slider likely fits.
                    axis = ax.xaxis if get == ax.get_xlim else ax.yaxis
                    ticks = axis.get_major_locator().tick_values(lo, hi)
                    if len(ticks) > 1 and ticks[1] > ticks[0]:
                        step = ticks[1] - ticks[0]
                        room = 0.02 * (hi - lo)
                        put(step * math.floor((lo - room) / step), step * math.ceil((hi + room) / step))

    def png(self):
        self._keep_limits()
        axes = self.fig.axes
        self.limits = [(ax.get_xlim(), ax.get_ylim()) for ax in axes]
        # The artists themselves, not their ids: a new artist may get a freed one's id.
        frames = [(lim, (*ax.lines, *ax.patches, *ax.collections, *ax.texts, ax.get_legend()))
                  for ax, lim in zip(axes, self.limits)]
        shown = [[self._showing(a) for a in self._moving_of(ax)] for ax in axes]
        if self.frames is None or len(frames) != len(self.frames):
            self._full(frames)
        elif self.tiles is not None:
            if not self._by_axes(frames, shown):
                self._full(frames)
        elif frames == self.frames:  # the whole figure's frames kept: every moving artist drawn over them
            self.canvas.restore_region(self.background)
            renderer = self.canvas.get_renderer()
            for a in self._moving():
                if a.get_visible():
                    self._draw(a, renderer)
            self.draws["fast"] += 1
        else:
            self._full(frames)
        self.frames, self.shown = frames, shown
        self.image = self.canvas.copy_from_bbox(self.fig.bbox)
        self.pixels = np.array(self.canvas.buffer_rgba())
        return _encode(self.canvas)

    def _by_axes(self, frames, shown):
        """Redraw axis by axis what changed; False if anything drawn reached outside its axis's tile."""
        renderer = self.canvas.get_renderer()
        self.canvas.restore_region(self.image)  # the canvas may have been drawn since (a savefig)
        changed = []
        for i, (ax, tile, frame, was, now, before) in enumerate(zip(self.fig.axes, self.tiles, frames, self.frames,
                                                                     shown, self.shown)):
            box, _, blank = tile
            if frame != was and (i, frame) in self.cached:  # limits seen before: their frame kept
                self.cached.move_to_end((i, frame))
                tile[1] = self.cached[(i, frame)]
                self.canvas.restore_region(tile[1])
                self.draws["fast"] += 1
            elif frame != was:
                for a in self._moving_of(ax):
                    a.set_animated(True)  # left out of the frame (new artists too)
                self.canvas.restore_region(blank)
                ax.draw(renderer)
                tile[1] = self.cached[(i, frame)] = self.canvas.copy_from_bbox(box)
                if len(self.cached) > self.FRAMES:
                    self.cached.popitem(last=False)
                self.draws["frame"] += 1
            elif now != before:
                self.canvas.restore_region(tile[1])
                self.draws["fast"] += 1
            else:
                self.draws["kept"] += 1
                continue
            changed.append(box)
            for a in self._moving_of(ax):
                if a.get_visible():
                    self._draw(a, renderer)
        # Outside the tiles redrawn, every pixel must be as it was (new tick labels may be wider, a title
        # longer): one comparison of the pixels, cheaper than the extents of every text.
        pixels = np.asarray(self.canvas.buffer_rgba())
        moved = _words(pixels) != _words(self.pixels)  # a pixel's RGBA as one 32-bit word: one comparison
        H = pixels.shape[0]
        for box in changed:
            moved[H - int(box.y1):H - int(box.y0), int(box.x0):int(box.x1)] = False
        return not moved.any()

    def _full(self, frames):
        """The whole figure: its frames as the background, the tiles, then every moving artist."""
        moving = self._moving()
        for a in moving:
            a.set_animated(True)
        self.canvas.draw()
        self.background = self.canvas.copy_from_bbox(self.fig.bbox)
        self.cached.clear()  # new tiles
        renderer = self.canvas.get_renderer()
        self.tiles = self._tiles(renderer)
        if self.tiles is not None:
            pixels = [self.canvas.copy_from_bbox(box) for box in self.tiles]
            renderer.clear()
            self.fig.patch.draw(renderer)
            blanks = [self.canvas.copy_from_bbox(box) for box in self.tiles]
            for frame in pixels:
                self.canvas.restore_region(frame)
            self.tiles = [[box, frame, blank] for box, frame, blank in zip(self.tiles, pixels, blanks)]
            self.cached.update(((i, key), frame) for i, (key, (_, frame, _)) in enumerate(zip(frames, self.tiles)))
        self.draws["full"] += 1
        for a in moving:
            if a.get_visible():
                self._draw(a, renderer)

    def _tiles(self, renderer):
        """Each axis's pixels: its tight box, out to halfway to the next axis or to the figure's edge;
        None where axis-by-axis redraws are not safe (figure-level artists, overlapping axes)."""
        from matplotlib.transforms import Bbox

        fig = self.fig
        if (fig.texts or fig.lines or fig.patches or fig.images or fig.legends or fig.subfigs or fig.artists
                or fig.patch.get_facecolor()[3] < 1):
            return None
        tight = [ax.get_tightbbox(renderer) for ax in fig.axes]
        W, H = self.canvas.get_width_height(physical=True)
        tiles = []
        for i, b in enumerate(tight):
            x0, y0, x1, y1 = 0.0, 0.0, float(W), float(H)
            for j, o in enumerate(tight):
                if j == i:
                    continue
                beside, above = o.y0 < b.y1 and b.y0 < o.y1, o.x0 < b.x1 and b.x0 < o.x1
                if beside and above:
                    return None
                if beside:
                    x0, x1 = (max(x0, (o.x1 + b.x0) / 2), x1) if o.x1 <= b.x0 else (x0, min(x1, (b.x1 + o.x0) / 2))
                elif above:
                    y0, y1 = (max(y0, (o.y1 + b.y0) / 2), y1) if o.y1 <= b.y0 else (y0, min(y1, (b.y1 + o.y0) / 2))
            tiles.append(Bbox.from_extents(math.floor(x0), math.floor(y0), math.floor(x1), math.floor(y1)))
        for i, a in enumerate(tiles):
            for b in tiles[i + 1:]:
                if a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1:
                    return None
        return tiles

    def _draw(self, a, renderer):
        """Draw a moving artist, a legend from its pixels."""
        from matplotlib.legend import Legend

        if isinstance(a, Legend):
            self._paste(a, renderer)
        else:
            (a.axes or self.fig).draw_artist(a)

    def _paste(self, legend, renderer):
        """Draw ``legend`` from its pixels at its place, drawn once per place on a transparent canvas."""
        from matplotlib.backends.backend_agg import RendererAgg

        at = legend.get_window_extent(renderer)  # loc="best" chooses its place here, as its draw would
        key = (id(legend), *np.round(at.extents, 2), tuple(t.get_text() for t in legend.texts))
        if key not in self.sprites:
            if len(self.sprites) >= self.SPRITES:
                self.sprites.clear()
            W, H = self.canvas.get_width_height(physical=True)
            alone = RendererAgg(W, H, self.fig.dpi)
            alone.clear()
            legend.draw(alone)
            # Two pixels of margin: the frame's antialiased edge.
            x0, y0 = max(math.floor(at.x0) - 2, 0), max(math.floor(at.y0) - 2, 0)
            x1, y1 = min(math.ceil(at.x1) + 2, W), min(math.ceil(at.y1) + 2, H)
            # Rows bottom up, as draw_image takes them (the buffer's run top down).
            self.sprites[key] = (x0, y0, np.array(np.asarray(alone.buffer_rgba())[H - y1:H - y0, x0:x1][::-1]))
        x0, y0, pixels = self.sprites[key]
        gc = renderer.new_gc()
        renderer.draw_image(gc, x0, y0, pixels)
        gc.restore()


def _words(rgba):
    return np.ascontiguousarray(rgba).view(np.uint32)[..., 0]


def _fit(fig):
    """Set ``fig``'s dpi so that its pixels are the CSS pixels it is shown at (no stretching, no blur),
    within :data:`IMAGE_WIDTH_PX` x :data:`IMAGE_HEIGHT_PX`; returns the image's layout."""
    import ipywidgets as widgets

    w_in, h_in = fig.get_size_inches()
    dpi = min(IMAGE_WIDTH_PX / w_in, IMAGE_HEIGHT_PX / h_in)
    fig.set_dpi(dpi)
    width, height = fig.canvas.get_width_height()
    # max_width lets a narrow window shrink it (height follows); otherwise it is shown pixel for pixel.
    return widgets.Layout(width=f"{width}px", height="auto", max_width="100%"), (width, height)


_EXPLORER_CLASS = None


def _explorer_class():
    """An ``ipywidgets.VBox`` whose text form (shown by a viewer without a kernel) says what it is."""
    global _EXPLORER_CLASS
    if _EXPLORER_CLASS is None:
        import ipywidgets as widgets

        class Explorer(widgets.VBox):
            title = "explorer"

            def __repr__(self):
                return f"[{self.title}: run the cell in a live kernel for its sliders; the figure above is its start]"

        _EXPLORER_CLASS = Explorer
    return _EXPLORER_CLASS


def _explorer(build, sliders, fixed, title="explorer"):
    """Sliders over one figure, built once by ``build(**values, **fixed)``, which
    returns ``(fig, update)``; each slider release calls ``update(**values)``,
    which changes the artists' data in place, and the figure is shown again as a
    PNG (an ``ipywidgets.Image``, drawn at the size it is shown). No new figure,
    no layout pass per move, and the frames are redrawn only when their limits
    change (:class:`_Redrawer`): ``benchmarks/widgets.py`` times a redraw.
    ``continuous_update=False`` on every slider, so dragging costs one redraw, on release."""
    import ipywidgets as widgets
    import matplotlib.pyplot as plt

    current = {name: s.value for name, s in sliders.items()}
    fig, update = build(**current, **fixed)
    plt.close(fig)  # off pyplot's list (the inline backend would show it again); it still renders
    _readable_titles(fig)
    layout, _ = _fit(fig)
    redrawer = _Redrawer(fig)
    # The first image is the redrawer's full draw: the moves after it then redraw only what they change.
    image = widgets.Image(value=redrawer.png(), format="png", layout=layout)

    def redraw(_change=None):
        update(**{name: s.value for name, s in sliders.items()})
        image.value = redrawer.png()

    for s in sliders.values():
        s.observe(redraw, names="value")
    controls = widgets.HBox(list(sliders.values()), layout=widgets.Layout(flex_flow="row wrap"))
    note = widgets.HTML(f"<small>{_KEYS_NOTE}</small>")
    box = _explorer_class()([controls, note, image])
    box.title = title
    box.image = image
    box.redraw = redraw  # for tests and benchmarks/widgets.py: one redraw with the current values
    box.redrawer = redrawer
    box.figure = fig
    return box


def _readable_titles(fig):
    """Set every title of ``fig`` (axes titles and the suptitle) to :data:`EXPLORER_TITLE_PT` and lay the
    figure out again. The updates change a title's text only (``Text.set_text``), so the size stays."""
    titles = [ax.title for ax in fig.axes if ax.get_title()]
    if fig._suptitle is not None:
        titles.append(fig._suptitle)
    for t in titles:
        t.set_fontsize(EXPLORER_TITLE_PT)
    fig.tight_layout()


def _float_slider(value, low, high, step, description, readout_format=".2f"):
    import ipywidgets as widgets

    return widgets.FloatSlider(value=value, min=low, max=high, step=step, description=description,
                               continuous_update=False, readout_format=readout_format,
                               style={"description_width": "initial"},
                               layout=widgets.Layout(width=f"{SLIDER_WIDTH_PX}px"))


# --------------------------------------------------------------------------- free and damped motion

def _free_motion_data(b1, b2, gamma1, gamma2, t_end, params, samples, rtol):
    t_end = check_number("t_end", t_end, low=0, strict=True)
    gamma1 = check_number("gamma1", gamma1)
    gamma2 = check_number("gamma2", gamma2)
    p = params.replace(b1=b1, b2=b2)
    y0 = np.array([0.0, gamma1, gamma2, 0.0, 0.0, 0.0])
    t = np.linspace(0.0, t_end, int(samples))
    sol = simulate(y0, (0.0, t_end), p, t_eval=t, rtol=rtol, atol=rtol)
    E = energy(sol.y, p)
    title = (f"unforced motion, b1 = {p.b1:.2f}, b2 = {p.b2:.2f} N m s/rad: "
             f"E = {_fixed(E[0])} J at t = 0, {_fixed(E[-1])} J at t = {t_end:g} s")
    return sol.t, sol.y, title


#: The free-motion explorer's figure [in]: wider and lower than :func:`free_motion_figure`'s (9 x 6.3),
#: so that its code cell, sliders and figure fit a 768 px laptop screen (900 x 333 px at 90 dpi).
FREE_MOTION_EXPLORER_SIZE = (10.0, 3.7)


def _free_motion_build(b1=0.7, b2=0.7, gamma1=math.pi / 2, gamma2=math.pi / 2, *, t_end=10.0, params=PAPER,
                       samples=401, rtol=1e-10, figsize=None):
    import matplotlib.pyplot as plt

    from pendulum.viz.plotting import plot_states

    t, y, title = _free_motion_data(b1, b2, gamma1, gamma2, t_end, params, samples, rtol)
    axes = None if figsize is None else plt.subplots(3, 2, figsize=figsize, sharex=True, squeeze=False)[1]
    fig = plot_states(t, y, title=title, axes=axes)
    lines = [ax.lines[0] for ax in np.array(fig.axes).reshape(-1, 2).T.ravel()]  # x, g1, g2, xd, g1d, g2d

    def update(b1, b2, gamma1, gamma2):
        t, y, title = _free_motion_data(b1, b2, gamma1, gamma2, t_end, params, samples, rtol)
        for line, row in zip(lines, y):
            line.set_data(t, row)
            line.axes.relim()
            line.axes.autoscale_view()
        fig._suptitle.set_text(title)

    return fig, update


def free_motion_figure(b1=0.7, b2=0.7, gamma1=math.pi / 2, gamma2=math.pi / 2, *, t_end=10.0,
                       params=PAPER, samples=401, rtol=1e-10):
    """States of the unforced motion released at rest, with joint dampers ``b1, b2``.

    Parameters
    ----------
    b1, b2 : float
        Damping of joint 1 (cart-bar 1) and joint 2 [N m s/rad], ``>= 0``
        (default the paper's damped free fall, 0.7).
    gamma1, gamma2 : float
        Initial absolute angles [rad] (default both bars horizontal).
    t_end : float
        Simulated time [s], ``> 0``.
    params : Parameters
        Everything else (default Table 1; its ``b1, b2`` are replaced).
    samples : int
        Points plotted.
    rtol : float
        Integration tolerance (``rtol = atol``; default the package's 1e-10; the
        explorer redraws at 1e-8, twice as fast and the same to the eye).

    Returns
    -------
    Figure
        :func:`pendulum.viz.plotting.plot_states`, titled with the energy at the
        start and the end (it only falls, by the dampers' work).
    """
    return _free_motion_build(b1, b2, gamma1, gamma2, t_end=t_end, params=params, samples=samples,
                              rtol=rtol)[0]


def free_motion_explorer(params=PAPER, t_end=10.0):
    """Sliders for ``b1, b2`` and the initial angles over :func:`free_motion_figure`.

    What to try: with no damping the motion never settles and the energy
    stays put; with damping the bars come down to hang and the energy falls to
    the hanging value (no horizontal force acts, so the horizontal momentum
    stays zero and the cart stops too); ``b1 = 0, b2 > 0`` damps only the
    bars' relative motion.

    Returns
    -------
    ipywidgets.VBox
    """
    d = _defaults(free_motion_figure)
    sliders = {
        "b1": _float_slider(d["b1"], 0.0, 5.0, 0.1, "b1 [N m s/rad]"),
        "b2": _float_slider(d["b2"], 0.0, 5.0, 0.1, "b2 [N m s/rad]"),
        # Steps of 3 degrees from -pi: pi/2 and 0 (the defaults people try) lie on the grid,
        # so the live widget starts exactly where the static figure does.
        "gamma1": _float_slider(d["gamma1"], -math.pi, math.pi, math.pi / 60, "gamma1(0) [rad]"),
        "gamma2": _float_slider(d["gamma2"], -math.pi, math.pi, math.pi / 60, "gamma2(0) [rad]"),
    }
    return _explorer(_free_motion_build, sliders, {"t_end": t_end, "params": params, "rtol": 1e-8,
                                                   "figsize": FREE_MOTION_EXPLORER_SIZE},
                     title="free and damped motion explorer")


# --------------------------------------------------------------------------- inverse dynamics circle

def circle_speed_figure(omega=1.0, gamma2=math.pi / 4, *, params=PAPER, samples=241):
    """The feed-forward loads for one turn of the eq. (23) circle at angular speed ``omega``.

    Left: the mechanism at ``t = 0`` and the paths of the joint B and the end
    effector E. Right: ``Fk, M1, M2`` from :func:`pendulum.inverse_dynamics`
    against the angle ``omega t`` on the circle, so that different speeds
    compare on one axis. At ``omega -> 0`` the loads tend to the static ones
    that hold the arm against gravity; the rest grows like ``omega^2``.

    Parameters
    ----------
    omega : float
        Angular speed on the circle [rad/s], ``> 0`` (the paper does not give it).
    gamma2 : float
        Constant angle of bar 2 [rad] (paper: ``pi/4`` simulation 1, ``3 pi/4`` simulation 2).
    params : Parameters
    samples : int

    Returns
    -------
    Figure
    """
    return _circle_speed_build(omega, gamma2, params=params, samples=samples)[0]


def _circle_speed_data(omega, gamma2, params, samples):
    from pendulum.analysis.tracking import CircleTrajectory

    traj = CircleTrajectory(gamma2, omega=omega, params=params)
    t = np.linspace(0.0, traj.period, int(samples))
    q, qd, qdd = traj(t)
    loads = inverse_dynamics(q, qd, qdd, params)
    peak = np.max(np.abs(loads), axis=1)
    title = (f"omega = {omega:.2f} rad/s, one turn: max |Fk| = {_fixed(peak[0], 1)} N,\n"
             f"max |M1| = {_fixed(peak[1], 1)} N m, max |M2| = {_fixed(peak[2], 1)} N m")
    return traj, positions(q, params), np.degrees(omega * t), loads, title


def _circle_speed_path(ax, traj, pts, params):
    from pendulum.viz.plotting import draw_mechanism

    draw_mechanism(traj.state(0.0), params, ax=ax, annotate=False)
    ax.plot(*pts["P1"], "--", color="C1", lw=1, label="joint B")
    ax.plot(*pts["P2"], "-", color="C3", lw=1, label="end effector E")
    ax.legend(loc="lower left", fontsize="small")


def _circle_speed_build(omega=1.0, gamma2=math.pi / 4, *, params=PAPER, samples=241):
    import matplotlib.pyplot as plt

    traj, pts, phase, loads, title = _circle_speed_data(omega, gamma2, params, samples)
    fig, (ax_path, ax_loads) = plt.subplots(1, 2, figsize=(10, 3.8), gridspec_kw={"width_ratios": [1, 1.4]})
    _circle_speed_path(ax_path, traj, pts, params)
    lines = []
    for row, (name, unit) in enumerate((("Fk", "N"), ("M1", "N m"), ("M2", "N m"))):
        lines += ax_loads.plot(phase, loads[row], label=f"{name} [{unit}]")
    ax_loads.set_xlabel(r"angle on the circle $\omega t$ [deg]")
    ax_loads.set_xlim(0, 360)
    ax_loads.grid(True, alpha=0.3)
    ax_loads.legend(loc="best", fontsize="small")
    ax_loads.set_title(title, fontsize="small")
    fig.tight_layout()
    shown = {"gamma2": gamma2}

    def update(omega, gamma2):
        traj, pts, phase, loads, title = _circle_speed_data(omega, gamma2, params, samples)
        if gamma2 != shown["gamma2"]:  # the geometry depends on gamma2 only, not on omega
            ax_path.cla()
            _circle_speed_path(ax_path, traj, pts, params)
            shown["gamma2"] = gamma2
        for line, row in zip(lines, loads):
            line.set_data(phase, row)
        ax_loads.relim()
        ax_loads.autoscale_view(scalex=False)
        ax_loads.title.set_text(title)  # its size kept (the explorer's, see _readable_titles)

    return fig, update


def circle_speed_explorer(params=PAPER):
    """Sliders for the circle's angular speed and bar 2's angle over :func:`circle_speed_figure`.

    Returns
    -------
    ipywidgets.VBox
    """
    import ipywidgets as widgets

    d = _defaults(circle_speed_figure)
    sliders = {
        "omega": _float_slider(d["omega"], 0.1, 5.0, 0.1, "omega [rad/s]"),
        "gamma2": widgets.Dropdown(options=[("simulation 1: pi/4", math.pi / 4), ("simulation 2: 3 pi/4", 3 * math.pi / 4)],
                                   value=d["gamma2"], description="gamma2", style={"description_width": "initial"},
                                   layout=widgets.Layout(width=f"{SLIDER_WIDTH_PX}px")),
    }
    return _explorer(_circle_speed_build, sliders, {"params": params}, title="circle speed explorer")


# --------------------------------------------------------------------------- LQR

def _log_slider(value, low_exp, high_exp, description):
    import ipywidgets as widgets

    return widgets.FloatLogSlider(value=value, base=10, min=low_exp, max=high_exp, step=0.25,
                                  description=description, continuous_update=False, readout_format=".3g",
                                  style={"description_width": "initial"},
                                  layout=widgets.Layout(width=f"{SLIDER_WIDTH_PX}px"))


def lqr_figure(q_x=1.0, q_angles=1.0, q_rates=1.0, R=1.0, tilt_deg=10.0, *, t_end=20.0, params=PAPER,
               samples=481):
    """Closed-loop poles and the nonlinear recovery for the LQR weights
    ``Q = diag(q_x, q_angles, q_angles, q_rates, q_rates, q_rates)`` and ``R``.

    Left: the poles of ``A - B K`` (:func:`pendulum.analysis.lqr.closed_loop_poles`),
    with those of the paper's gain (eq. 24) for reference. Right: the nonlinear
    model (:func:`pendulum.simulate` with :func:`pendulum.analysis.lqr.feedback_loads`)
    started upright at ``x = 1`` with bar 1 tilted by ``tilt_deg``: the
    departures from ``Xd`` and the peak force. The default weights are
    ``Q = I, R = 1``, :func:`pendulum.analysis.lqr.lqr_gain`'s default reading of the
    paper's "``Q = C * C'``" (see :mod:`pendulum.analysis.lqr` and notebook 06).

    Parameters
    ----------
    q_x, q_angles, q_rates : float
        Weights of the cart position, both angles, all speeds; ``>= 0``.
    R : float
        Weight of the force ``Fk``, ``> 0``.
    tilt_deg : float
        Initial tilt of bar 1 from upright [deg].
    t_end : float
        Simulated time [s], ``> 0``.
    params : Parameters
    samples : int

    Returns
    -------
    Figure
    """
    return _lqr_build(q_x, q_angles, q_rates, R, tilt_deg, t_end=t_end, params=params, samples=samples)[0]


#: The LQR explorer's titles: the course style's axes size (12 pt), not "small", for a projector.
_TITLE_SIZE = "medium"

#: :func:`lqr_figure`'s size [in], the explorer's too (900 x 306 px at its 90 dpi): low enough that notebook
#: 06's explorer cell (code, three rows of sliders, the figure) fits a 768 px laptop screen.
LQR_SIZE = (10.0, 3.4)

#: The angle axis of :func:`lqr_figure` is clipped here [deg]: a run that falls is
#: drawn up to the moment a bar passes the horizontal (90 deg), and said to fall.
ANGLE_CLIP_DEG = 120.0


@functools.lru_cache(maxsize=64)
def _lqr_design(q_x, q_angles, q_rates, R, params):
    """``K`` and the closed-loop poles for the weights, kept per weights: a move of the tilt slider
    reuses them (the Riccati solve was a tenth of a move), and moving a weight back finds them again."""
    from pendulum.analysis.lqr import PAPER_XD, closed_loop_poles, lqr_gain

    Q = np.diag([q_x, q_angles, q_angles, q_rates, q_rates, q_rates])
    K = lqr_gain(PAPER_XD, params, Q=Q, R=R).K
    poles = closed_loop_poles(K, params)
    K.flags.writeable = poles.flags.writeable = False  # shared by every call with these weights
    return K, poles


def _lqr_data(q_x, q_angles, q_rates, R, tilt_deg, t_end, params, samples):
    from pendulum.analysis.lqr import PAPER_XD, feedback_force, feedback_loads

    q_x, q_angles, q_rates = (check_number(name, value, low=0)
                              for name, value in (("q_x", q_x), ("q_angles", q_angles), ("q_rates", q_rates)))
    R = check_number("R", R, low=0, strict=True)
    t_end = check_number("t_end", t_end, low=0, strict=True)
    tilt = math.radians(check_number("tilt_deg", tilt_deg))
    Xd = PAPER_XD
    K, poles = _lqr_design(q_x, q_angles, q_rates, R, params)

    y0 = Xd + np.array([0.0, tilt, 0.0, 0.0, 0.0, 0.0])
    # Denser in the first seconds, where a fall happens (a fall drawn from eight samples is a zigzag).
    t = np.union1d(np.linspace(0.0, t_end, int(samples)), np.linspace(0.0, min(3.0, t_end), 151))
    # Pieces, short at first, so that a run that falls is stopped soon after it
    # falls: a spinning bar under a large gain would otherwise cost the slider
    # seconds. rtol = 1e-6, the tolerance of notebook 06's maps: the closed loop is not chaotic, and
    # against 1e-8 the curves move by under 1e-4 of their range and no verdict changes.
    # A large tilt falls within a few tenths of a second, and the bar spinning under the gain after that is
    # most of the cost of a fall: the first second in short pieces stops it soon after the horizontal.
    edges = np.unique(np.clip(np.array([0.0, 0.15, 0.3, 0.5, 0.75, 1.0, 2.0, 3.0, 5.0, 10.0, t_end]), 0.0, t_end))
    t = np.union1d(t, edges)

    def fell(_t, y):  # a bar past the horizontal
        return np.any(np.abs(y[1:3] - math.pi) > math.pi / 2)

    run = integrate_until(y0, t, params, feedback_loads(K, Xd), stop=fell, pieces=np.diff(np.searchsorted(t, edges)),
                          on_error="stop", rtol=1e-6, atol=1e-6)
    T, Y, failed = run.t, run.y, run.failure  # a runaway is said so, never raised inside a slider
    dev = Y - Xd[:, None]
    over = np.any(np.abs(dev[1:3]) > math.pi / 2, axis=0)
    fallen = bool(over.any())
    if fallen:  # draw up to the first sample past the horizontal, not the spinning after it
        keep = int(np.argmax(over)) + 1
        T, Y, dev = T[:keep], Y[:, :keep], dev[:, :keep]
    force = np.max(np.abs(feedback_force(K, Y, Xd)))
    if failed:
        verdict = f"the simulation failed at t = {T[-1]:.1f} s"
    elif fallen:
        verdict = f"falls: past the horizontal at t = {T[-1]:.2f} s"  # one line at the explorer's 14 pt
    elif np.max(np.abs(dev[:, -1])) < 1e-2:
        verdict = "recovers"
    else:
        verdict = f"still upright, not settled at t = {t_end:g} s"
    # Two short lines at the axes' title size: readable from the back of a lecture room.
    title = f"tilt {tilt_deg:.1f} deg: {verdict}\nmax |Fk| = {_fixed(force, 1)} N"
    return poles, T, dev, title, fallen


def _lqr_build(q_x=1.0, q_angles=1.0, q_rates=1.0, R=1.0, tilt_deg=10.0, *, t_end=20.0, params=PAPER,
               samples=481):
    import matplotlib.pyplot as plt

    from pendulum.analysis.lqr import PAPER_K, closed_loop_poles

    paper_poles = closed_loop_poles(PAPER_K, params)
    poles, T, dev, title, fallen = _lqr_data(q_x, q_angles, q_rates, R, tilt_deg, t_end, params, samples)
    fig, (ax_p, ax_t) = plt.subplots(1, 2, figsize=LQR_SIZE, gridspec_kw={"width_ratios": [1, 1.5]})
    ax_p.plot(paper_poles.real, paper_poles.imag, "x", color="0.5", ms=7, label="paper's K (eq. 24)")
    (pole_marks,) = ax_p.plot(poles.real, poles.imag, "o", color="C3", mfc="none", ms=7, label="this Q, R")
    ax_p.axvline(0, color="k", lw=0.8)
    ax_p.set_xlabel("Re [1/s]")
    ax_p.set_ylabel("Im [1/s]")
    ax_p.grid(True, alpha=0.3)
    # The limits as a move sets them (relim counts the axvline, the first autoscale did not), so that a
    # move of the tilt alone keeps them, and with them the pole axis's pixels (see _Redrawer).
    ax_p.relim()
    ax_p.autoscale_view()
    ax_p.legend(loc="best", fontsize="small")
    ax_p.set_title(f"slowest pole Re = {_fixed(poles.real.max(), 3)} 1/s", fontsize=_TITLE_SIZE)
    traces = [ax_t.plot(T, dev[0], label="x - 1 [m]")[0],
              ax_t.plot(T, np.degrees(dev[1]), label="gamma1 - pi [deg]")[0],
              ax_t.plot(T, np.degrees(dev[2]), label="gamma2 - pi [deg]")[0]]
    fell = ax_t.text(0.98, 0.05, "FELL", transform=ax_t.transAxes, ha="right", va="bottom", color="C3",
                     fontsize="x-large", fontweight="bold", visible=fallen)
    ax_t.set_title(title, fontsize=_TITLE_SIZE)
    ax_t.legend(loc="best", fontsize="small")
    ax_t.set_xlabel("$t$ [s]")
    ax_t.grid(True, alpha=0.3)

    def limits(T, dev):
        # A fall takes a fraction of a second: show it over a readable stretch, not over t_end.
        fell_at = T[-1] if fell.get_visible() else None
        ax_t.set_xlim(0.0, t_end if fell_at is None else min(t_end, max(1.0, 2.0 * fell_at)))
        values = np.concatenate([dev[0], np.degrees(dev[1:3]).ravel()])
        # Up to the next half decade (10.5 -> 15): a slider step then keeps the axis (see _Redrawer).
        top = 1.05 * np.max(np.abs(values))
        half = 10.0 ** math.floor(math.log10(top)) / 2 if top > 0 else 1.0
        top = min(half * math.ceil(top / half), ANGLE_CLIP_DEG)
        ax_t.set_ylim(-top, top)

    limits(T, dev)
    fig.tight_layout()

    def update(q_x, q_angles, q_rates, R, tilt_deg):
        poles, T, dev, title, fallen = _lqr_data(q_x, q_angles, q_rates, R, tilt_deg, t_end, params, samples)
        pole_marks.set_data(poles.real, poles.imag)
        ax_p.relim()
        ax_p.autoscale_view()
        ax_p.title.set_text(f"slowest pole Re = {_fixed(poles.real.max(), 3)} 1/s")
        traces[0].set_data(T, dev[0])
        traces[1].set_data(T, np.degrees(dev[1]))
        traces[2].set_data(T, np.degrees(dev[2]))
        fell.set_visible(fallen)
        limits(T, dev)
        ax_t.title.set_text(title)

    return fig, update


def lqr_explorer(params=PAPER, t_end=20.0):
    """Sliders for the LQR weights and the initial tilt over :func:`lqr_figure`.

    What to try: raising ``q_angles`` or lowering ``R`` moves the fast poles
    further left and buys a faster recovery with more force; the slowest pole
    (the cart's return to ``x = 1``) answers to ``q_x / R``; a large enough
    tilt falls whatever the weights: the linear design only knows the
    neighbourhood of upright (notebook 06's region of attraction).

    Returns
    -------
    ipywidgets.VBox
    """

    d = _defaults(lqr_figure)
    sliders = {
        "q_x": _log_slider(d["q_x"], -2, 3, "q_x"),
        "q_angles": _log_slider(d["q_angles"], -2, 4, "q_angles"),
        "q_rates": _log_slider(d["q_rates"], -2, 3, "q_rates"),
        "R": _log_slider(d["R"], -3, 2, "R"),
        "tilt_deg": _float_slider(d["tilt_deg"], -60.0, 60.0, 1.0, "tilt of bar 1 [deg]", readout_format=".0f"),
    }
    return _explorer(_lqr_build, sliders, {"t_end": t_end, "params": params}, title="LQR explorer")
