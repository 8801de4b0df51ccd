"""The work-precision figure of the integrators (:func:`pendulum.analysis.energy.work_precision`, notebook 03)."""
from __future__ import annotations

from pendulum.analysis.energy import Setting
from pendulum.simulation import DEFAULT_ATOL, DEFAULT_METHOD, DEFAULT_RTOL

__all__ = ["plot_work_precision"]


def plot_work_precision(runs, *, highlight=None):
    """Energy drift against right-hand-side evaluations and against wall time.

    One line per method, through its tolerances; the default settings of
    :func:`pendulum.simulate` (or ``highlight``, a :class:`Setting`) ringed.

    Parameters
    ----------
    runs : sequence of WorkPrecisionRun
    highlight : Setting, optional

    Returns
    -------
    Figure
    """
    import matplotlib.pyplot as plt

    if highlight is None:
        highlight = Setting(DEFAULT_METHOD, DEFAULT_RTOL, DEFAULT_ATOL)
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), sharey=True)
    methods = list(dict.fromkeys(r.setting.method for r in runs))
    floor = 1e-16
    for k, method in enumerate(methods):
        mine = [r for r in runs if r.setting.method == method]
        for ax, xs in zip(axes, ([r.nfev for r in mine], [r.seconds for r in mine])):
            ax.loglog(xs, [max(r.drift, floor) for r in mine], "o-", color=f"C{k}", label=method)
    for r in runs:
        s = r.setting
        if (s.method, s.rtol, s.atol) == (highlight.method, highlight.rtol, highlight.atol):
            for ax, xv in zip(axes, (r.nfev, r.seconds)):
                ax.loglog([xv], [max(r.drift, floor)], "o", ms=14, mfc="none", mec="k",
                          label="package default")
    axes[0].set_xlabel("right-hand-side evaluations")
    axes[1].set_xlabel("wall time [s]")
    axes[0].set_ylabel(r"max $|E(t) - E(0)|\,/\,(E(0) - E_{rest})$")
    from matplotlib.ticker import NullFormatter

    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
        ax.xaxis.set_minor_formatter(NullFormatter())  # minor labels collide on a short log axis
    axes[0].legend(fontsize="small")
    fig.tight_layout()
    return fig
