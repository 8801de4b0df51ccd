"""Figures the notebooks share: states against time, energy terms, the mechanism drawn."""
from __future__ import annotations

import numpy as np

from pendulum.model import model_of
from pendulum.parameters import PAPER

__all__ = ["state_labels", "plot_states", "plot_energy", "draw_mechanism", "use_course_style"]


def state_labels(n=2):
    """Axis labels with units for the state of an ``n``-bar cart."""
    q = ["$x$ [m]"] + [rf"$\gamma_{i}$ [rad]" for i in range(1, n + 1)]
    u = [r"$\dot x$ [m/s]"] + [rf"$\dot\gamma_{i}$ [rad/s]" for i in range(1, n + 1)]
    return q + u


def plot_states(t, y, *, labels=None, axes=None, title=None, reference=None, reference_label=None, **line_kw):
    """The coordinates (left column) and speeds (right column) against time.

    Parameters
    ----------
    t : array_like, shape (T,)
    y : array_like, shape (2d, T)
    labels : list of str, optional
        Default :func:`state_labels`.
    axes : array of Axes, optional
        Draw into these (shape ``(d, 2)``), for overlaying several runs.
    title : str, optional
    reference : array_like, shape (2d,) or (2d, T), optional
        Drawn dashed (a target state or a reference trajectory).
    reference_label : str, optional
        Names the dashed line; with it, and with a ``label=`` for the run, the
        first panel gets a legend of both.
    **line_kw
        Passed to ``Axes.plot`` (for example ``label=``).

    Returns
    -------
    Figure
    """
    import matplotlib.pyplot as plt

    t = np.asarray(t)
    y = np.asarray(y)
    d = y.shape[0] // 2
    labels = state_labels(d - 1) if labels is None else labels
    if axes is None:
        fig, axes = plt.subplots(d, 2, figsize=(9, 1.9 * d + 0.6), sharex=True, squeeze=False)
    else:
        fig = axes.flat[0].figure
    for i in range(2 * d):
        ax = axes[i % d, i // d]
        ax.plot(t, y[i], **line_kw)
        if reference is not None:
            r = np.asarray(reference)
            ax.plot(t, r[i] * np.ones_like(t) if r.ndim == 1 else r[i], "k--", lw=0.8,
                    label=reference_label if i == 0 else None)
        ax.set_ylabel(labels[i])
        ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("$t$ [s]")
    if reference is not None and reference_label is not None:
        axes[0, 0].legend(loc="best", fontsize="small")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return fig


def plot_energy(t, curves, *, ax=None, title=None, ylabel="energy [J]"):
    """Several energy-like curves against time, each named: ``curves = {label: values}``.

    Returns
    -------
    Figure
    """
    import matplotlib.pyplot as plt

    if ax is None:
        fig, ax = plt.subplots(figsize=(8, 3.2))
    else:
        fig = ax.figure
    for label, values in curves.items():
        ax.plot(t, values, label=label)
    ax.set_xlabel("$t$ [s]")
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return fig


def _chain_xy(q, params):
    model = model_of(params)
    pts = model.positions(q, params)
    n = model.n
    joints = np.array([pts["A"]] + [pts[f"P{i}"] for i in range(1, n + 1)])
    cms = np.array([pts[f"CM{i}"] for i in range(1, n + 1)])
    return joints, cms


def draw_mechanism(y, params=PAPER, *, ax=None, cart_width=0.4, cart_height=0.2,
                   annotate=True, loads=None, color="C0", label=None, min_aspect=0.6):
    """Draw the cart and bars at state ``y`` (or coordinates ``q``).

    With ``annotate=True`` the angles ``gamma_i`` (from the downward vertical,
    counter-clockwise) and the points are labelled; ``loads`` (a dict such as
    ``{"Fk": 1, "Fex": 1, "Fey": -1}``) draws arrows for the named forces at
    the cart and the end effector, and curved arrows for torques ``M1, M2, Me``
    in the direction each acts on the bar drawn. A force at the end effector
    that would lie along the last bar is drawn ending at E instead of starting
    there, so the bar does not hide it.

    The axes' data limits take in everything drawn (angle arcs, torque
    circles, arrows and a margin for their labels), and are widened to at least
    ``min_aspect`` times their height, so that an upright chain is not drawn in
    a strip too narrow for its labels. Limits set afterwards (``ax.set(xlim=...)``)
    win, as before.

    ``label`` names the chain's line for a legend (``ax.legend()``).

    Returns
    -------
    Axes
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import FancyArrowPatch, Rectangle

    y = np.asarray(y, dtype=float)

    model = model_of(params)
    d = model.d
    q = y[:d]
    joints, cms = _chain_xy(q, params)
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 5))
    ax.axhline(0, color="0.6", lw=1, zorder=0)
    x = q[0]
    ax.add_patch(Rectangle((x - cart_width / 2, -cart_height / 2), cart_width, cart_height,
                           fc="0.85", ec="k", zorder=2))
    ax.plot(joints[:, 0], joints[:, 1], "-", color=color, lw=4, solid_capstyle="round", zorder=3, label=label)
    chain_length = float(np.sum(np.hypot(*np.diff(joints, axis=0).T)))
    # Points the drawing reaches beyond the joints (arcs, arrows, label anchors): they set the limits.
    reach = [np.array([x - cart_width / 2, -cart_height / 2]), np.array([x + cart_width / 2, cart_height / 2])]
    ax.plot(joints[:-1, 0], joints[:-1, 1], "o", color="k", ms=5, zorder=4)
    ax.plot(cms[:, 0], cms[:, 1], "s", color="w", mec="k", ms=5, zorder=4)
    ax.plot(*joints[-1], "o", color="C3", ms=7, zorder=4)
    if annotate:
        names = ["A"] + (["B"] if d - 1 >= 2 else []) + [f"P{i}" for i in range(2, d - 1)] + ["E"]
        if d - 1 == 1:
            names = ["A", "E"]
        for (px, py), name in zip(joints, names):
            ax.annotate(name, (px, py), xytext=(6, 6), textcoords="offset points")
        for i, (px, py) in enumerate(cms, start=1):
            ax.annotate(f"CM{i}", (px, py), xytext=(6, -12), textcoords="offset points", fontsize="small")
        for i in range(1, d):
            jx, jy = joints[i - 1]
            L = np.hypot(*(joints[i] - joints[i - 1]))
            r = 0.3 * L
            ax.plot([jx, jx], [jy, jy - 1.2 * r], ":", color="0.4", lw=1)
            g = q[i]
            th = np.linspace(-np.pi / 2, -np.pi / 2 + g, 30)
            ax.plot(jx + r * np.cos(th), jy + r * np.sin(th), color="C1", lw=1)
            reach += [np.array([jx + r * np.cos(a), jy + r * np.sin(a)]) for a in th]
            mid = -np.pi / 2 + g / 2
            anchor = np.array([jx + 1.15 * r * np.cos(mid), jy + 1.15 * r * np.sin(mid)])
            ax.annotate(rf"$\gamma_{i}$", anchor, color="C1", ha="center", va="center")
            reach.append(anchor + 0.06 * chain_length * np.sign([np.cos(mid), np.sin(mid)]))
    if loads:
        scale = 0.35
        E = joints[-1]
        arrows = {"Fk": ((x, 0.0), (loads.get("Fk", 0), 0)),
                  "Fex": (E, (loads.get("Fex", 0), 0)), "Fey": (E, (0, loads.get("Fey", 0)))}
        back = joints[-2] - joints[-1]  # from E along the last bar
        back = back / (np.hypot(*back) or 1.0)
        for name, (base, vec) in arrows.items():
            if name in loads and loads[name]:
                v = np.sign(vec) * scale
                tail, head = np.array(base, dtype=float), np.array(base, dtype=float) + v
                text_at = head  # the label at the free end of the arrow
                if name != "Fk" and float(np.dot(v, back)) > 0.8 * scale:
                    tail, head = tail - v, tail  # along the bar: draw it ending at E
                    text_at = tail
                ax.add_patch(FancyArrowPatch(tuple(tail), tuple(head), arrowstyle="-|>", mutation_scale=12,
                                             color="C2", lw=1.5, zorder=6))
                ax.annotate(f"${name[0]}_{{{name[1:]}}}$", tuple(text_at),
                            color="C2", xytext=(3, 3), textcoords="offset points")
                reach += [tail, head, text_at + 0.08 * chain_length]
        torque_at = {"M1": (0, -1), "M2": (1, -1), "Me": (d - 2, +1)}  # (joint index, sign on the bar drawn)
        for name, (j, sign) in torque_at.items():
            if loads.get(name):
                cx, cy = joints[j] if name != "Me" else cms[-1]
                s = np.sign(loads[name]) * sign
                # Three quarters of a circle, scaled to the chain so it stays readable,
                # arrowhead at the end that shows the sense of rotation.
                r = 0.09 * chain_length
                th = np.linspace(0.25 * np.pi, 1.75 * np.pi, 40)[:: 1 if s > 0 else -1]
                ax.plot(cx + r * np.cos(th[:-2]), cy + r * np.sin(th[:-2]), color="C4", lw=1.3, zorder=5)
                ax.add_patch(FancyArrowPatch((cx + r * np.cos(th[-3]), cy + r * np.sin(th[-3])),
                                             (cx + r * np.cos(th[-1]), cy + r * np.sin(th[-1])),
                                             arrowstyle="-|>", mutation_scale=12, color="C4", lw=1.3,
                                             zorder=5))
                ax.annotate(f"${name[0]}_{{{name[1:]}}}$", (cx - 0.7 * r, cy + 0.7 * r), color="C4",
                            xytext=(-2, 2), textcoords="offset points", ha="right", va="bottom")
                reach += [np.array([cx - r, cy - r]), np.array([cx + r, cy + r]),
                          np.array([cx - 0.7 * r - 0.08 * chain_length, cy + 0.7 * r + 0.05 * chain_length])]
    if annotate:
        # Room for the point labels (written up and to the right of each point).
        reach += [p + 0.08 * chain_length for p in np.vstack([joints, cms])]
    pts = np.vstack([joints, cms, np.array(reach)])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = 0.04 * chain_length
    lo, hi = lo - pad, hi + pad
    width, height = hi - lo
    if width < min_aspect * height:  # widen about the middle: a sketch, not a strip
        mid = 0.5 * (lo[0] + hi[0])
        lo[0], hi[0] = mid - 0.5 * min_aspect * height, mid + 0.5 * min_aspect * height
    ax.update_datalim(np.array([lo, hi]))
    ax.autoscale_view()
    ax.set_aspect("equal")
    ax.set_xlabel("$x_0$ [m]")
    ax.set_ylabel("$y_0$ [m]")
    return ax


def use_course_style():
    """Matplotlib settings shared by the notebooks: figures readable on a laptop and a projector.

    110 dpi, so a figure 9 in wide is about 1000 px, the width of a notebook column; 12 pt text
    (about 18 px at that dpi) and lines thick enough to see from the back of a room. Titles are
    never cut off: the figures lay themselves out with ``tight_layout``. Saved images take their
    figure's own dpi, so an animation made at a low dpi (small, for the notebook's size) stays so.
    """
    import matplotlib as mpl

    mpl.rcParams.update({"figure.dpi": 110, "savefig.dpi": "figure", "figure.figsize": (8, 4),
                         "font.size": 12, "axes.titlesize": "medium", "axes.labelsize": "medium",
                         "legend.fontsize": "small", "xtick.labelsize": "small", "ytick.labelsize": "small",
                         "lines.linewidth": 1.8, "figure.autolayout": False})
