"""Figures and the animation of the two-wheeled robot (notebook 09).

States are ``[x, y, psi, theta, phi_L, phi_R, v, omega_psi, omega_theta]``
(:mod:`pendulum.symbolic.robot`'s order: coordinates, then quasi-velocities); ``values`` is a
dict of the robot's parameters by name (``pendulum.symbolic.robot.ROBOT_VALUES``).
"""
import numpy as np

__all__ = ["draw_robot", "plot_drive", "animate_drive", "wheel_tracks"]

_BODY_HEIGHT = 2.0   # the body drawn from the axle to twice its mass centre's height (illustration)


def wheel_tracks(y, values):
    """The wheel centres' floor positions ``(x_L, y_L), (x_R, y_R)`` along states ``y`` (9 x m).

    Parameters
    ----------
    y : array_like, shape (9,) or (9, m)
    values : dict
        Needs ``d``, the half distance between the wheels [m].

    Returns
    -------
    left, right : ndarray, shape (2,) or (2, m)
    """
    y = np.asarray(y, dtype=float)
    side = values["d"] * np.array([-np.sin(y[2]), np.cos(y[2])])
    centre = y[:2]
    return centre + side, centre - side


def _top_segments(y, values):
    """Segments of the top view: the axle, the left and right wheels' footprints, the heading arrow's shaft."""
    r = values["r"]
    heading = np.array([np.cos(y[2]), np.sin(y[2])])
    left, right = wheel_tracks(y, values)
    return [np.c_[left, right], np.c_[left - r * heading, left + r * heading],
            np.c_[right - r * heading, right + r * heading], np.c_[y[:2], y[:2] + 1.5 * r * heading]]


def _side_segments(y, values):
    """Segments of the side view (from the left, in the heading frame): the spoke, the body, its mass centre."""
    r, l = values["r"], values["l"]
    spoke = np.array([np.sin(y[4]), np.cos(y[4])]) * r     # phi_L about Y.y turns the wheel forward
    lean = np.array([np.sin(y[3]), np.cos(y[3])])
    G = np.array([0.0, r]) + l * lean
    return [np.c_[[0.0, r], [spoke[0], r + spoke[1]]], np.c_[[0.0, r], [0.0, r] + _BODY_HEIGHT * l * lean],
            G[:, None]]


def _top_view(ax, y, values, color="C0", labels=False):
    """Draw the robot from above; returns the lines (axle, left wheel, right wheel, heading)."""
    styles = [dict(color="0.3", lw=2, label="axle"), dict(color=color, lw=6, solid_capstyle="butt", label="wheels"),
              dict(color=color, lw=6, solid_capstyle="butt"), dict(color="C3", lw=1.5, label="heading")]
    if not labels:
        for st in styles:
            st.pop("label", None)
    return [ax.plot(*seg, **st)[0] for seg, st in zip(_top_segments(y, values), styles)]


def _side_view(ax, y, values, color="C0", labels=False):
    """Draw the robot from its left: the wheel, its spoke, the pitched body and its mass centre."""
    r = values["r"]
    s = np.linspace(0, 2 * np.pi, 60)
    ax.plot(r * np.cos(s), r + r * np.sin(s), color="0.3", lw=1.5, label="wheel" if labels else None)
    styles = [dict(color="0.3", lw=1), dict(color=color, lw=5, solid_capstyle="round"),
              dict(color="k", marker="o", ms=5, ls="none")]
    if labels:
        styles[1]["label"], styles[2]["label"] = "body", "mass centre $G$"
    return [ax.plot(*seg, **st)[0] for seg, st in zip(_side_segments(y, values), styles)]


def draw_robot(y, values, *, axes=None):
    """The robot at one state: top view and side view.

    Parameters
    ----------
    y : array_like, shape (9,)
    values : dict
        The robot's parameters by name.
    axes : pair of Axes, optional
        Where to draw (top view, side view); a new figure if not given.

    Returns
    -------
    fig : Figure
    """
    import matplotlib.pyplot as plt

    y = np.asarray(y, dtype=float)
    if axes is None:
        fig, axes = plt.subplots(1, 2, figsize=(8, 3.4), gridspec_kw={"width_ratios": [1.4, 1]})
    fig = axes[0].figure
    top, side = axes
    _top_view(top, y, values, labels=True)
    reach = 3 * values["d"]
    top.set(xlim=(y[0] - reach, y[0] + reach), ylim=(y[1] - reach, y[1] + reach), aspect="equal",
            xlabel="$x$ [m]", ylabel="$y$ [m]", title=f"from above: heading $\\psi$ = {np.degrees(y[2]):.0f}°")
    _side_view(side, y, values, labels=True)
    h = _BODY_HEIGHT * values["l"] + values["r"]
    side.axhline(0, color="0.5", lw=1)
    side.set(xlim=(-0.7 * h, 0.7 * h), ylim=(-0.05, 1.1 * h), aspect="equal",
             xlabel="forward [m]", ylabel="height [m]",
             title=f"from the left: pitch $\\theta$ = {np.degrees(y[3]):.0f}°")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="small", loc="upper left")
    fig.tight_layout()
    return fig


def plot_drive(t, y, torques, values, *, path_reference=None, speed_reference=None, title=None):
    """A drive: the path from above with both wheel tracks, the motor torques, the forward speed and the pitch.

    Parameters
    ----------
    t : array_like, shape (m,)
        Times [s].
    y : array_like, shape (9, m)
        States at ``t``.
    torques : array_like, shape (2, m)
        ``tau_L, tau_R`` at ``t`` [N m].
    values : dict
        The robot's parameters by name.
    path_reference : array_like, shape (2, k), optional
        A reference path to draw under the drive's.
    speed_reference : array_like, shape (m,), optional
        The reference forward speed at ``t`` [m/s], drawn under ``v``.
    title : str, optional

    Returns
    -------
    fig : Figure
    """
    import matplotlib.pyplot as plt

    t, y, torques = (np.asarray(a, dtype=float) for a in (t, y, torques))
    fig = plt.figure(figsize=(10, 6.6))
    grid = fig.add_gridspec(3, 2, width_ratios=[1.1, 1])
    top = fig.add_subplot(grid[:, 0])
    left, right = wheel_tracks(y, values)
    if path_reference is not None:
        top.plot(*np.asarray(path_reference), color="0.6", lw=3, alpha=0.6, label="reference path")
    top.plot(*y[:2], color="C0", label="axle midpoint $O$")
    top.plot(*left, color="C1", lw=1, ls="--", label="left wheel")
    top.plot(*right, color="C2", lw=1, ls="--", label="right wheel")
    for i, k in enumerate(np.linspace(0, len(t) - 1, 6).astype(int)):
        _top_view(top, y[:, k], values, color="C0", labels=i == 0)
    top.set(aspect="equal", xlabel="$x$ [m]", ylabel="$y$ [m]", title="from above (robot drawn every "
            f"{t[-1] / 5:.1f} s)")
    # below the view, where it hides no part of the path, whichever way the drive turns
    top.legend(fontsize="small", loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2)
    top.grid(True, alpha=0.3)
    ax_tau = fig.add_subplot(grid[0, 1])
    ax_tau.plot(t, torques[0], color="C1", label=r"$\tau_L$ (left)")
    ax_tau.plot(t, torques[1], color="C2", ls="--", label=r"$\tau_R$ (right)")
    ax_tau.set(ylabel="motor torque [N m]")
    ax_tau.legend(fontsize="small")
    ax_v = fig.add_subplot(grid[1, 1], sharex=ax_tau)
    if speed_reference is not None:
        ax_v.plot(t, np.asarray(speed_reference, dtype=float), color="0.6", lw=3, alpha=0.6, label="reference")
    ax_v.plot(t, y[6], color="C0", label="forward speed $v$")
    ax_v.axhline(0.0, color="0.3", lw=0.8)
    ax_v.set(ylabel="speed [m/s]")
    ax_v.legend(fontsize="small")
    ax_pitch = fig.add_subplot(grid[2, 1], sharex=ax_tau)
    ax_pitch.plot(t, np.degrees(y[3]), color="C0", label=r"pitch $\theta$")
    ax_pitch.set(xlabel="$t$ [s]", ylabel="pitch [deg]")
    ax_pitch.legend(fontsize="small")
    for ax in (ax_tau, ax_v, ax_pitch):
        ax.grid(True, alpha=0.3)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return fig


def animate_drive(t, y, values, *, fps=10, dpi=60, figsize=(8, 3.4)):
    """An animation of a drive (top view with the path so far, side view with the pitch).

    Parameters
    ----------
    t : array_like, shape (m,)
        Times [s], evenly spaced at ``1 / fps``.
    y : array_like, shape (9, m)
    values : dict
    fps, dpi, figsize : optional

    Returns
    -------
    matplotlib.animation.FuncAnimation
        Show it with ``pendulum.viz.animation.animation_html`` in a cell marked ``# NBVAL_IGNORE_OUTPUT``.
    """
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation

    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    fig, (top, side) = plt.subplots(1, 2, figsize=figsize, dpi=dpi, gridspec_kw={"width_ratios": [1.4, 1]})
    pad = 3 * values["d"]
    top.set(xlim=(y[0].min() - pad, y[0].max() + pad), ylim=(y[1].min() - pad, y[1].max() + pad),
            aspect="equal", xlabel="$x$ [m]", ylabel="$y$ [m]")
    h = _BODY_HEIGHT * values["l"] + values["r"]
    side.set(xlim=(-0.7 * h, 0.7 * h), ylim=(-0.05, 1.1 * h), aspect="equal", xlabel="forward [m]",
             ylabel="height [m]")
    side.axhline(0, color="0.5", lw=1)
    trail, = top.plot([], [], color="C0", lw=1)
    for ax in (top, side):
        ax.grid(True, alpha=0.3)
        ax.locator_params(nbins=4)             # fewer tick labels: text layout is most of a frame's cost
    top_lines = _top_view(top, y[:, 0], values)
    side_lines = _side_view(side, y[:, 0], values)
    # the first frame's titles, so that tight_layout leaves room for them
    top_title = top.set_title(f"t = {t[0]:.1f} s", fontsize="small")
    side_title = side.set_title(f"pitch {np.degrees(y[3, 0]):+.1f}°", fontsize="small")
    fig.tight_layout()

    def update(k):
        trail.set_data(y[0, :k + 1], y[1, :k + 1])
        for line, seg in zip(top_lines, _top_segments(y[:, k], values)):
            line.set_data(*seg)
        for line, seg in zip(side_lines, _side_segments(y[:, k], values)):
            line.set_data(*seg)
        top_title.set_text(f"t = {t[k]:.1f} s")
        side_title.set_text(f"pitch {np.degrees(y[3, k]):+.1f}°")
        return [trail, *top_lines, *side_lines, top_title, side_title]

    anim = FuncAnimation(fig, update, frames=len(t), interval=1000 / fps, blit=False)
    plt.close(fig)
    return anim
