"""Maps of the region of attraction (:mod:`pendulum.analysis.basins`), as notebook 06 draws them."""
from __future__ import annotations

import numpy as np

__all__ = ["plot_attraction"]

_LABELS = {"x": r"$x(0) - x_d$ [m]", "gamma1": r"$\gamma_1(0) - \pi$ [rad]",
           "gamma2": r"$\gamma_2(0) - \pi$ [rad]", "xdot": r"$\dot x(0)$ [m/s]",
           "gamma1dot": r"$\dot\gamma_1(0)$ [rad/s]", "gamma2dot": r"$\dot\gamma_2(0)$ [rad/s]"}


def plot_attraction(amap, *, ax=None, title=None, vmax=None, colorbar=True):
    """Draw a map: peak force of each converged start in colour, fallen starts
    grey, undecided ones white with a dot.

    Parameters
    ----------
    amap : AttractionMap
    ax : Axes, optional
    title : str, optional
    vmax : float, optional
        Top of the force colour scale [N] (share it between maps compared).
    colorbar : bool, optional

    Returns
    -------
    Axes
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(4.2, 3.6))
    conv = amap.grid("converged")
    fell = amap.grid("fell")
    force = np.where(conv, amap.grid("peak_force"), np.nan)
    dr = (amap.rows[1] - amap.rows[0]) / 2 if amap.rows.size > 1 else 0.5
    dc = (amap.cols[1] - amap.cols[0]) / 2 if amap.cols.size > 1 else 0.5
    extent = (amap.cols[0] - dc, amap.cols[-1] + dc, amap.rows[0] - dr, amap.rows[-1] + dr)
    ax.imshow(np.where(fell, 1.0, np.nan), origin="lower", extent=extent, aspect="auto",
              cmap="Greys", vmin=0, vmax=2.5, interpolation="nearest")
    im = ax.imshow(force, origin="lower", extent=extent, aspect="auto", cmap="viridis",
                   vmin=0, vmax=vmax, interpolation="nearest")
    und = amap.grid("undecided")
    if und.any():
        i, j = np.nonzero(und)
        ax.plot(amap.cols[j], amap.rows[i], "r.", ms=3, label="undecided")
    ax.set_xlabel(_LABELS[amap.names[1]])
    ax.set_ylabel(_LABELS[amap.names[0]])
    if title:
        ax.set_title(title)
    if colorbar:
        ax.figure.colorbar(im, ax=ax, label=r"peak $|F_k|$ [N]")
    return ax
