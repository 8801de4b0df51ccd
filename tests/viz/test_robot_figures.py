"""The two-wheeled robot's figures (pendulum.viz.robot): geometry of the wheel tracks, labelled axes and
legends, an animation with one frame per state."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import pendulum.viz.robot as vr  # noqa: E402
from pendulum.symbolic.robot import ROBOT_VALUES  # noqa: E402


def _drive(n=12):
    t = np.linspace(0.0, 2.0, n)
    y = np.zeros((9, n))
    y[0], y[2], y[3], y[4] = 0.4 * t, 0.3 * t, 0.05 * np.sin(t), 4 * t
    return t, y


def test_wheel_tracks_are_the_axle_length_apart_and_across_the_heading():
    _, y = _drive()
    left, right = vr.wheel_tracks(y, ROBOT_VALUES)
    gap = left - right
    assert np.allclose(np.hypot(*gap), 2 * ROBOT_VALUES["d"])                 # 2d apart
    heading = np.array([np.cos(y[2]), np.sin(y[2])])
    assert np.allclose((gap * heading).sum(axis=0), 0)                        # across the heading
    assert np.allclose((left + right) / 2, y[:2])                             # centred on O
    assert np.all(heading[0] * gap[1] - heading[1] * gap[0] > 0)              # the left wheel on the left


def test_figures_have_units_and_legends():
    t, y = _drive()
    fig = vr.draw_robot(y[:, 3], ROBOT_VALUES)
    for ax in fig.axes:
        assert "[m]" in ax.get_xlabel() and "[m]" in ax.get_ylabel() and ax.get_legend() is not None
    plt.close(fig)
    fig = vr.plot_drive(t, y, np.vstack([np.sin(t), np.cos(t)]) * 0.1, ROBOT_VALUES)
    assert all(ax.get_legend() is not None for ax in fig.axes)
    assert {"motor torque [N m]", "speed [m/s]", "pitch [deg]", "$y$ [m]"} <= {ax.get_ylabel() for ax in fig.axes}
    # the robots drawn along the path are in the top view's legend too, not only the paths
    top_legend = {text.get_text() for text in fig.axes[0].get_legend().get_texts()}
    assert {"axle midpoint $O$", "left wheel", "right wheel", "axle", "wheels", "heading"} <= top_legend
    plt.close(fig)


def test_animation_has_a_frame_per_state():
    t, y = _drive(5)
    anim = vr.animate_drive(t, y, ROBOT_VALUES, fps=5)
    assert len(list(anim.new_frame_seq())) == 5
