"""Animations of a simulated motion, as self-contained HTML (``FuncAnimation.to_jshtml``)."""
from __future__ import annotations

import numpy as np

from pendulum.model import model_of
from pendulum.parameters import PAPER

__all__ = ["animate", "animation_html"]


def animate(sol, params=PAPER, *, fps=20, duration=None, trace=True, others=(),
            labels=None, xlim=None, ylim=None, dpi=60, figsize=(6, 3.6), title=None):
    """Animate the cart and bars along a simulation result.

    Parameters
    ----------
    sol : OdeResult
        From :func:`pendulum.simulate` with ``dense_output=True`` (or with
        ``t`` and ``y`` at the frame times).
    params : Parameters
        The system simulated (its ``n`` bars are drawn).
    fps : int, optional
        Frames per second of the animation (and of the sampling of ``sol``).
    duration : float, optional
        Seconds of motion to show (default all of ``sol``).
    trace : bool, optional
        Draw the end effector's path.
    others : sequence of OdeResult, optional
        More motions drawn in the same axes (for example open loop against
        closed loop); each gets its own colour.
    labels : sequence of str, optional
        Legend labels, one for ``sol`` and each of ``others``.
    xlim, ylim : (float, float), optional
        Axis limits (default: fitted to the motion).
    dpi, figsize : optional
        Kept small so that a notebook with an animation stays a few MB. The axes
        fill the figure (equal scales; the limits given are widened to its shape)
        and the legend sits below them.

    Returns
    -------
    matplotlib.animation.FuncAnimation
    """
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation
    from matplotlib.patches import Rectangle

    model = model_of(params)
    runs = [sol, *others]
    t0 = sol.t[0]
    t1 = sol.t[-1] if duration is None else min(sol.t[-1], t0 + duration)
    frames = max(2, int(round((t1 - t0) * fps)) + 1)
    times = np.linspace(t0, t1, frames)
    chains = []
    for run in runs:
        if getattr(run, "sol", None) is not None:
            Y = run.sol(times)
        else:
            Y = np.array([np.interp(times, run.t, row) for row in run.y])
        pts = model.positions(Y[: model.d], params)
        chain = np.stack([pts["A"]] + [pts[f"P{i}"] for i in range(1, model.n + 1)])  # (n+1, 2, T)
        chains.append(chain)
    allx = np.concatenate([c[:, 0].ravel() for c in chains])
    ally = np.concatenate([c[:, 1].ravel() for c in chains])
    fig, ax = plt.subplots(figsize=figsize, dpi=dpi)
    pad = 0.3
    ax.set_xlim(xlim or (allx.min() - pad, allx.max() + pad))
    ax.set_ylim(ylim or (min(ally.min(), -0.2) - pad, max(ally.max(), 0.2) + pad))
    ax.axhline(0, color="0.6", lw=1, zorder=0)
    ax.set_xlabel("$x_0$ [m]")
    ax.set_ylabel("$y_0$ [m]")
    if title:
        ax.set_title(title)
    artists = []
    for k, chain in enumerate(chains):
        color = f"C{k}"
        cart = Rectangle((0, -0.1), 0.4, 0.2, fc="0.85", ec=color, zorder=2)
        ax.add_patch(cart)
        (bars,) = ax.plot([], [], "-o", color=color, lw=3, ms=4, zorder=3,
                          label=None if labels is None else labels[k])
        (path,) = ax.plot([], [], "-", color=color, lw=0.8, alpha=0.6)
        artists.append((cart, bars, path, chain))
    bottom = 0.0
    if labels is not None:
        # Below the axes, outside them: inside, it covered the top of the upright bars.
        fig.legend(loc="lower center", ncol=len(runs), fontsize="small", frameon=False)
        bottom = 0.09 * 3.6 / figsize[1]
    stamp = ax.text(0.02, 0.95, "", transform=ax.transAxes, va="top")
    fig.tight_layout(rect=(0.0, bottom, 1.0, 1.0))
    # Equal scales, and the axes fill the figure: widen the shorter of the two ranges to the
    # shape of the axes box (set_aspect alone would shrink the box to the limits' shape).
    box = ax.get_position()
    box_ratio = (box.height * figsize[1]) / (box.width * figsize[0])
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    if (y1 - y0) / (x1 - x0) < box_ratio:
        half, mid = 0.5 * (x1 - x0) * box_ratio, 0.5 * (y0 + y1)
        ax.set_ylim(mid - half, mid + half)
    else:
        half, mid = 0.5 * (y1 - y0) / box_ratio, 0.5 * (x0 + x1)
        ax.set_xlim(mid - half, mid + half)
    ax.set_aspect("equal", adjustable="box")

    def update(i):
        out = []
        for cart, bars, path, chain in artists:
            cart.set_x(chain[0, 0, i] - 0.2)
            bars.set_data(chain[:, 0, i], chain[:, 1, i])
            if trace:
                path.set_data(chain[-1, 0, : i + 1], chain[-1, 1, : i + 1])
            out += [cart, bars, path]
        stamp.set_text(f"t = {times[i]:.1f} s")
        return out + [stamp]

    anim = FuncAnimation(fig, update, frames=frames, interval=1000 / fps, blit=True)
    plt.close(fig)
    return anim


def animation_html(anim, embed_limit_mb=8):
    """The animation as an HTML widget (no ffmpeg needed), for ``IPython.display.HTML``.

    Self-contained: matplotlib's player links the Font Awesome icon font from a
    CDN for its buttons; here the link is left out and each icon is a text
    symbol, so the animation shows and plays offline, in Jupyter and on the
    book's pages alike.

    Mark the cell that shows it ``# NBVAL_IGNORE_OUTPUT``: the HTML holds
    random element ids.
    """
    import re

    import matplotlib

    with matplotlib.rc_context({"animation.embed_limit": embed_limit_mb}):
        html = anim.to_jshtml(default_mode="once")
    # Each button has its title and aria-label; the symbol is decoration (U+FE0E: text, not emoji).
    symbols = {"minus": "\u2212", "plus": "+", "pause": "\u275a\u275a",
               "play": "\u25b6\ufe0e", "play fa-flip-horizontal": "\u25c0\ufe0e",
               "step-forward": "\u25b6\ufe0e|", "step-backward": "|\u25c0\ufe0e",
               "fast-forward": "\u25b6\ufe0e\u25b6\ufe0e|", "fast-backward": "|\u25c0\ufe0e\u25c0\ufe0e"}
    html = re.sub(r"<link\b[^>]*font-awesome[^>]*>\s*", "", html, flags=re.I)
    return re.sub(r'<i class="fa fa-([\w -]+)"></i>',
                  lambda m: f'<span aria-hidden="true">{symbols[m[1]]}</span>' if m[1] in symbols else m[0], html)
