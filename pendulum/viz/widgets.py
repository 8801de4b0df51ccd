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

import functools
import inspect
import math

import numpy as np

from pendulum.checks import check_number
from pendulum.model import energy, inverse_dynamics, positions
from pendulum.parameters import PAPER
from pendulum.simulation import integrate_until, simulate
from pendulum.viz.redraw import Redrawer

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
    change (:class:`pendulum.viz.redraw.Redrawer`): ``benchmarks/widgets.py`` times a redraw.
    ``continuous_update=False`` on every slider, so dragging costs one redraw, on release."""
    import ipywidgets as widgets
    import matplotlib.pyplot as plt

    current = {name: s.value for name, s in sliders.items()}
    fig, update = build(**current, **fixed)
    plt.close(fig)  # off pyplot's list (the inline backend would show it again); it still renders
    _readable_titles(fig)
    layout, _ = _fit(fig)
    redrawer = Redrawer(fig)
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
    # move of the tilt alone keeps them, and with them the pole axis's pixels (see pendulum.viz.redraw).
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
        # Up to the next half decade (10.5 -> 15): a slider step then keeps the axis (see pendulum.viz.redraw).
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
