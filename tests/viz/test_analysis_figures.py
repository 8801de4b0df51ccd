"""The figures of the analyses (viz.attraction, viz.work_precision): what they draw and label."""
import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import pendulum as pd  # noqa: E402
from pendulum.analysis import basins, energy  # noqa: E402
from pendulum.viz.attraction import plot_attraction  # noqa: E402
from pendulum.viz.work_precision import plot_work_precision  # noqa: E402


def test_attraction_map_is_drawn_with_labelled_axes():
    K = pd.lqr_gain(pd.upright(2, x=1.0)).K
    offsets = np.array([-0.05, 0.0, 2.0])  # the last start falls: grey
    amap = basins.attraction_map(K, offsets, offsets, y_eq=pd.upright(2, x=1.0), t_end=2.0)
    ax = plot_attraction(amap, title="map")
    assert "gamma_2" in ax.get_xlabel() and "[rad]" in ax.get_xlabel()
    assert "gamma_1" in ax.get_ylabel() and ax.get_title() == "map"
    assert amap.basin.fell.any() and len(ax.images) == 2  # fallen starts, and the force of the others
    plt.close(ax.figure)  # pyplot's list stays as it was (tests/viz/test_widgets.py checks it)


def test_work_precision_figure_has_one_line_per_method_and_the_default_ringed():
    runs = energy.work_precision(t_span=(0.0, 0.5), settings=[energy.Setting("RK45", 1e-6, 1e-9),
                                                             energy.Setting("DOP853", 1e-10, 1e-10)])
    fig = plot_work_precision(runs)
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert labels == ["RK45", "DOP853", "package default"]
    assert fig.axes[1].get_xlabel() == "wall time [s]"
    plt.close(fig)
