"""A figure redrawn as PNG after a change of its artists' data, drawing only what changed.

The slider explorers of :mod:`pendulum.viz.widgets` show their figure as a PNG
(an ``ipywidgets.Image``) and redraw it after every move; most of a complete
Agg draw is text (tick labels, titles, legends), which a move mostly leaves as
it was. :class:`Redrawer` keeps what a move leaves alone as pixels and draws the
rest: ``benchmarks/widgets.py`` and ``benchmarks/widgets_browser.py`` time it.
"""
import collections
import io
import math

import numpy as np

__all__ = ["figure_canvas", "encode_png", "figure_png", "Redrawer"]


def figure_canvas(fig):
    """The Agg canvas that draws ``fig``: its own, or a new one for a figure of another backend.

    Parameters
    ----------
    fig : Figure

    Returns
    -------
    FigureCanvasAgg
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    return fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)


def encode_png(canvas):
    """The canvas's pixels as PNG bytes, as drawn (no draw here).

    Parameters
    ----------
    canvas : FigureCanvasAgg

    Returns
    -------
    bytes
    """
    from PIL import Image

    buf = io.BytesIO()
    image = Image.frombuffer("RGBA", canvas.get_width_height(), canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
    # Little compression: the PNG goes to the browser over a local socket, and zlib's default costs time.
    image.save(buf, format="png", compress_level=1)
    return buf.getvalue()


def figure_png(fig):
    """The figure as PNG bytes, at the figure's own dpi: one Agg draw, without
    ``savefig``'s tight-bbox pass (which draws the figure twice).

    Parameters
    ----------
    fig : Figure

    Returns
    -------
    bytes
    """
    canvas = figure_canvas(fig)
    canvas.draw()
    return encode_png(canvas)


class Redrawer:
    """A figure's image after a change of its artists, redrawing only what changed.

    Two layers: the frames (axes, ticks, tick labels, grids, patches), drawn as a
    background, and what moves over them (the lines, texts, titles and legends).
    Most of a draw is text, so a redraw draws as little of it as it can:

    * an axis whose moving artists show what they showed (notebook 06's tilt
      leaves the poles alone) is not drawn at all: its pixels stay;
    * an axis whose limits and artists stay gets its frame back as pixels, and
      only its moving artists are drawn over it;
    * an axis with new limits or artists gets its frame drawn again, alone, and
      kept for those limits (a slider moved back and forth finds it again);
    * a legend is drawn once per place and then pasted (its text is fixed;
      ``loc="best"`` only chooses among a few places).

    Each axis owns a tile of the image (its tight box, out to halfway to its
    neighbours). The whole figure is drawn, frames then every moving artist,
    when the tiles would overlap or the figure has figure-level artists (a
    suptitle: then a redraw that keeps every axis's frame draws all moving
    artists over the kept frames), and when a redraw changed a pixel outside the
    tiles it redrew (wider tick labels, a longer title). To make kept limits the
    common case, an axis keeps its previous limits when the new data fit inside
    them and span at least half of them (stepping a slider then also compares
    against one fixed scale), and new limits reach out to the next round tick.

    What a redraw compares is the moving artists' data, text, visibility,
    position, colour and size, and the axes' limits and artists: a change of
    anything else must come with new artists.

    Parameters
    ----------
    fig : Figure
        Drawn by Agg at its own dpi (:func:`figure_canvas`); the redrawer is then
        its only painter (another draw of it, a ``savefig``, is undone at the next
        :meth:`png`).
    """

    #: Legends kept as pixels, at most this many per explorer (places x legends; a handful in practice).
    SPRITES = 64

    #: Axes' frames kept for limits seen before, at most this many per explorer (a tile is about 0.6 MB):
    #: a slider moved back and forth across a change of limits then finds its frames again.
    FRAMES = 8

    def __init__(self, fig):
        self.fig = fig
        self.canvas = figure_canvas(fig)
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
        """The figure as it now is, drawn as little as it can be.

        Returns
        -------
        bytes
            The image as PNG, ``fig``'s size at its dpi.
        """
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
        return encode_png(self.canvas)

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
