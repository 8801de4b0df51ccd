"""Annotated diagrams of the mechanism: velocity arrows and free-body diagrams.

Two figures of notebooks 01-02, drawn over :func:`pendulum.viz.plotting.draw_mechanism`:

* :func:`velocity_figure`: at one state, the velocity of each mass centre and its
  partial velocities (paper Table 2), as arrows, with the numbers from
  :func:`mass_centre_velocities`;
* :func:`free_body_figure`: the paper's Figures 2-3, one panel per body, with
  the applied loads of :func:`pendulum.symbolic.mechanism.cart_chain` (the ones eq. 1
  uses, listed by :func:`free_body_loads`) and the loads that do no work and drop out.

:func:`free_body_loads` reads the symbolic mechanism, so it and
:func:`free_body_figure` import SymPy; the velocity functions do not.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pendulum.model import model_of
from pendulum.parameters import PAPER
from pendulum.viz.plotting import draw_mechanism

__all__ = ["mass_centre_velocities", "velocity_figure", "FreeBodyArrow", "free_body_loads", "free_body_figure"]

#: Colours of the partial velocities v^1, v^2, v^3 (one per generalized speed).
_SPEED_COLOURS = ("C2", "C9", "C4", "C5", "C8", "C7")   # not C1: draw_mechanism marks the angles in C1
#: Colours of the velocities of A, CM1, CM2, ... (none shared with the partial velocities).
_POINT_COLOURS = ("C0", "C3", "C6", "C9", "C7", "C5")
#: Where the cart's velocity arrow starts, relative to A [m]: above and left of the cart drawn by
#: draw_mechanism (0.4 m by 0.2 m, centred on A), clear of the label A written up and to the right.
_CART_ARROW_BASE = (-0.2, 0.22)


def mass_centre_velocities(y, params=PAPER, h=1e-6):
    """Position, velocity and partial velocities of the cart centre and each bar's mass centre.

    With the generalized speeds ``u = qdot`` (the paper's choice), the partial
    velocity of a point ``P`` with respect to ``u_k`` is ``d r_P / d q_k``
    (paper eq. 8), and ``v_P = sum_k v_P^k u_k``. The derivatives are taken by
    central differences of the generated positions (error about ``h**2``).

    Parameters
    ----------
    y : array_like, shape (2d,)
        State ``[q, qdot]``.
    params : Parameters, optional
    h : float, optional
        Step of the central difference [m or rad].

    Returns
    -------
    dict
        ``name -> {"r": (2,), "v": (2,), "partial": (d, 2)}`` for ``"A"`` and
        ``"CM1"`` ... ``"CMn"``; ``partial[k]`` is ``v^k`` in m per unit of
        ``u_k`` (m/m for the cart, m/rad for the angles).
    """
    model = model_of(params)
    y = np.asarray(y, dtype=float)
    d = model.d
    q, qd = y[:d], y[d:]
    names = ["A"] + [f"CM{i}" for i in range(1, d)]
    here = model.positions(q, params)
    partial = {name: np.zeros((d, 2)) for name in names}
    for k in range(d):
        step = np.zeros(d)
        step[k] = h
        ahead, behind = model.positions(q + step, params), model.positions(q - step, params)
        for name in names:
            partial[name][k] = (np.asarray(ahead[name]) - np.asarray(behind[name])) / (2 * h)
    return {name: {"r": np.asarray(here[name], dtype=float), "v": partial[name].T @ qd,
                   "partial": partial[name]} for name in names}


def _arrow_legend_handler():
    from matplotlib.legend_handler import HandlerPatch
    from matplotlib.patches import FancyArrow

    def arrow(legend, orig_handle, xdescent, ydescent, width, height, fontsize):
        return FancyArrow(0, 0.5 * height, width, 0, length_includes_head=True, head_width=0.8 * height,
                          head_length=0.4 * height, color=orig_handle.get_facecolor(),
                          linestyle=orig_handle.get_linestyle())

    return {FancyArrow: HandlerPatch(patch_func=arrow)}


def _proxy(color, label, linestyle="-"):
    from matplotlib.patches import FancyArrow

    return FancyArrow(0, 0, 1, 0, color=color, label=label, linestyle=linestyle)


def _speed_names(d):
    return [r"\dot x"] + [rf"\dot\gamma_{i}" for i in range(1, d)]


def _point_tex(name):
    return name if name == "A" else f"{name[:2]}{{{name[2:]}}}"


def velocity_figure(y, params=PAPER, *, time_scale=0.3, partial_scale=0.5):
    """The mechanism at state ``y`` with velocity and partial-velocity arrows.

    Left panel: the velocity ``v`` of ``A`` and of each mass centre, drawn as
    ``time_scale * v`` (the displacement in ``time_scale`` seconds). Right
    panel: the non-zero partial velocities ``v^k`` (paper Table 2), drawn as
    ``partial_scale * v^k``, coloured by the speed ``u_k``.

    Parameters
    ----------
    y : array_like, shape (2d,)
    params : Parameters, optional
    time_scale : float, optional
        Seconds of motion an arrow of the left panel shows [s].
    partial_scale : float, optional
        Unit speeds an arrow of the right panel shows [m/s or rad/s].

    Returns
    -------
    Figure
        Each arrow is a ``Quiver`` with a ``label`` that is in its panel's legend.
    """
    import matplotlib.pyplot as plt

    data = mass_centre_velocities(y, params)
    d = len(data)
    speeds = _speed_names(d)
    fig, (ax_v, ax_p) = plt.subplots(1, 2, figsize=(10, 4.6), sharex=True, sharey=True)
    tips = []
    for ax in (ax_v, ax_p):
        draw_mechanism(y, params, ax=ax, color="0.55")
    handles_v, handles_p = [], []
    for j, (name, item) in enumerate(data.items()):
        r, v = item["r"], item["v"]
        label = rf"$v_{{{_point_tex(name)}}}$"
        # The cart translates, so every point of it moves at v_A: its arrow starts above the cart,
        # where the cart's box and the label A do not hide it.
        base = r + _CART_ARROW_BASE if name == "A" else r
        ax_v.quiver(*base, *v, angles="xy", scale_units="xy", scale=1 / time_scale, color=_POINT_COLOURS[j],
                    width=0.006, zorder=6, label=label)
        handles_v.append(_proxy(_POINT_COLOURS[j], label + (" (drawn above the cart)" if name == "A" else "")))
        tips.append(base + time_scale * v)
        for k, vk in enumerate(item["partial"]):
            if np.hypot(*vk) < 1e-9:
                continue
            ax_p.quiver(*r, *vk, angles="xy", scale_units="xy", scale=1 / partial_scale,
                        color=_SPEED_COLOURS[k], width=0.006, zorder=6,
                        label=rf"$v_{{{_point_tex(name)}}}^{{{k + 1}}}$")
            tips.append(r + partial_scale * vk)
    for k, speed in enumerate(speeds):
        handles_p.append(_proxy(_SPEED_COLOURS[k], rf"$v^{{{k + 1}}}$: per unit ${speed}$"))
    ax_v.set_title(f"velocities of the mass centres (arrow = {time_scale:g} s of motion)")
    ax_p.set_title(rf"partial velocities $v^k$ (arrow = {partial_scale:g} unit of $u_k$)")
    ax_v.legend(handles=handles_v, handler_map=_arrow_legend_handler(), loc="upper left", fontsize="small")
    ax_p.legend(handles=handles_p, handler_map=_arrow_legend_handler(), loc="upper left", fontsize="small")
    _fit_limits(ax_v, np.vstack([np.asarray(tips)] + [item["r"][None] for item in data.values()]))
    fig.tight_layout()
    return fig


def _fit_limits(ax, extra_points, pad=0.35):
    """Limits that hold what the axes already show and ``extra_points`` (arrow tips are not autoscaled)."""
    ax.relim()
    ax.autoscale_view()
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    x0, x1 = min(x0, extra_points[:, 0].min()) - pad, max(x1, extra_points[:, 0].max()) + pad
    y0, y1 = min(y0, extra_points[:, 1].min()) - pad, max(y1, extra_points[:, 1].max()) + pad + 0.6
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)


# -- free-body diagrams ------------------------------------------------------------

@dataclass(frozen=True)
class FreeBodyArrow:
    """One load drawn on a free-body diagram.

    Attributes
    ----------
    body : int
        Index in ``mech.bodies`` (0 the cart).
    site : str
        The point it is drawn at (a key of ``mech.points``).
    kind : {"force", "torque"}
    direction : tuple
        ``(dx, dy)``, a unit vector, for a force; ``(+1,)`` (counter-clockwise)
        or ``(-1,)`` for a torque.
    label : str
        LaTeX of the load's magnitude along ``direction``.
    works : bool
        ``True`` for the applied loads of the mechanism (they enter eq. 1);
        ``False`` for the loads drawn to complete the diagram that do no work
        along any partial velocity and drop out: the reactions, and the cart's
        weight (vertical, while the cart moves along the rail).
    offset : tuple
        Where the arrow starts relative to ``site`` [m] (the rail's forces act
        at the wheels, not at ``A``).
    """

    body: int
    site: str
    kind: str
    direction: tuple
    label: str
    works: bool = True
    offset: tuple = (0.0, 0.0)


def _owner_and_name(mech):
    owner, name = {}, {}
    for key, point in mech.points.items():
        name[point] = key
    owner[mech.points["A"]] = 0
    for i in range(1, mech.n + 1):
        owner[mech.points[f"CM{i}"]] = i
        owner[mech.points[f"P{i}"]] = i
    return owner, name


def _signed(coefficient, reading):
    """``(sign, latex of |coefficient|)``, with the spring-damper laws folded back to ``M_l``."""
    import sympy as sm
    import sympy.physics.mechanics as me

    sign = -1 if sm.sympify(coefficient).could_extract_minus_sign() else 1
    magnitude = sm.expand(sign * coefficient)
    for expr, symbol in reading.items():
        magnitude = magnitude.subs(sm.expand(expr), symbol)
    return sign, me.vlatex(magnitude)


def free_body_loads(mech=None):
    """The loads of the paper's Figures 2-3, body by body.

    The applied forces and torques are read from the mechanism (the loads eq. 1
    uses), each force split into its ``x0`` and ``y0`` components, the
    spring-damper torques written as the paper's ``M_l1``, ``M_l2``. A torque
    is drawn at the joint of its motor (``M_e`` at the end effector). The
    loads that do no work are added with ``works=False``: the cart's weight,
    the rail's normal force, the pin force of each joint on the two bodies
    it joins (equal and opposite), and a couple on the cart (which cannot turn).

    Parameters
    ----------
    mech : Mechanism, optional
        Default :data:`pendulum.symbolic.paper.MECH` (two bars).

    Returns
    -------
    list of FreeBodyArrow
    """
    from pendulum.symbolic import paper

    mech = paper.MECH if mech is None else mech
    owner, name = _owner_and_name(mech)
    frames = {body.frame: i for i, body in enumerate(mech.bodies)}
    reading = {v: k for k, v in paper.SPRING_DAMPER.items()} if mech.n == 2 else {}
    s = mech.symbols
    loads = []
    for point, force in mech.forces:
        for axis, unit in ((mech.N.x, (1.0, 0.0)), (mech.N.y, (0.0, 1.0))):
            c = force.dot(axis)
            if c != 0:
                sign, text = _signed(c, reading)
                direction = (sign * unit[0] + 0.0, sign * unit[1] + 0.0)   # + 0.0: no -0.0
                loads.append(FreeBodyArrow(owner[point], name[point], "force", direction, text))
    joints = ["A"] + [f"P{i}" for i in range(1, mech.n)]
    for frame, torque in mech.torques:
        c = torque.dot(mech.N.z)
        motors = [i for i, Mi in enumerate(s["M"]) if Mi in c.free_symbols]
        site = joints[motors[0]] if motors else "E"
        sign, text = _signed(c, reading)
        # A couple on a body that cannot turn (the cart: eq. 20's reaction) does no work along any partial
        # angular velocity: drawn like the other loads that drop out.
        turns = frame.ang_vel_in(mech.N) != 0
        loads.append(FreeBodyArrow(frames[frame], site, "torque", (sign,), text, works=turns))
    # No work in eq. 1: the cart moves along the rail only (its weight, the rail's forces); pin forces are internal.
    loads.append(FreeBodyArrow(0, "A", "force", (0.0, -1.0), r"m_{a} g", works=False))
    for side in (-0.2, 0.2):
        loads.append(FreeBodyArrow(0, "A", "force", (0.0, 1.0), r"N_{\mathrm{rail}}/2", works=False,
                          offset=(side, -0.57)))
    for i, joint in enumerate(joints):
        tag = "A" if joint == "A" else ("B" if joint == "P1" else joint)
        direction = (-0.6, 0.8)   # the pin forces' directions are unknown: one drawn, its reaction opposite
        loads.append(FreeBodyArrow(i + 1, joint, "force", direction, rf"R_{{{tag}}}", works=False))
        loads.append(FreeBodyArrow(i, joint, "force", (-direction[0], -direction[1]), rf"R_{{{tag}}}", works=False))
    return loads


def _curved_arrow(ax, centre, radius, sign, color, linestyle="-"):
    from matplotlib.patches import FancyArrowPatch

    th = np.linspace(0.3 * np.pi, 1.7 * np.pi, 40)[:: 1 if sign > 0 else -1]
    cx, cy = centre
    ax.plot(cx + radius * np.cos(th[:-2]), cy + radius * np.sin(th[:-2]), color=color, lw=1.4, ls=linestyle,
            zorder=5)
    ax.add_patch(FancyArrowPatch((cx + radius * np.cos(th[-3]), cy + radius * np.sin(th[-3])),
                                 (cx + radius * np.cos(th[-1]), cy + radius * np.sin(th[-1])),
                                 arrowstyle="-|>", mutation_scale=12, color=color, lw=1.4, zorder=5))


def free_body_figure(q=(0.0, 2.4, 1.9), params=PAPER, mech=None, *, length=0.45):
    """The paper's Figures 2-3: each body isolated, with its loads.

    Applied loads (the mechanism's, which enter eq. 1) are solid and coloured,
    force by force; the loads that do no work and drop out (the cart's weight, the
    reactions) are dashed grey.
    Arrows have a nominal length: a free-body diagram shows where and in
    which sense each load acts, not its size.

    Parameters
    ----------
    q : array_like, shape (3,), optional
        The pose drawn ``[x, gamma1, gamma2]`` (default both bars raised, as
        the paper draws them).
    params : Parameters, optional
    mech : Mechanism, optional
    length : float, optional
        Drawn length of a force arrow [m].

    Returns
    -------
    Figure
        Three panels (cart, bar 1, bar 2); every arrow's label is in its panel's legend.
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    loads = free_body_loads(mech)
    model = model_of(params)
    q = np.asarray(q, dtype=float)
    pts = {k: np.asarray(v, dtype=float) for k, v in model.positions(q, params).items()}
    pts["E"] = pts["P2"]
    fig, axes = plt.subplots(1, 3, figsize=(11, 6.4))
    titles = ["cart (Figure 2, eq. 19)", "bar 1 (Figure 3a, eq. 20)", "bar 2 (Figure 3b, eq. 21)"]
    ends = [None, ("A", "P1"), ("P1", "P2")]
    for body, (ax, title) in enumerate(zip(axes, titles)):
        if body == 0:
            x = pts["A"][0]
            ax.add_patch(Rectangle((x - 0.3, -0.12), 0.6, 0.24, fc="0.85", ec="k", zorder=2))
            ax.plot(pts["A"][0], pts["A"][1], "o", color="k", ms=5, zorder=4)
            shown = [pts["A"]]
        else:
            a, b = (pts[e] for e in ends[body])
            ax.plot([a[0], b[0]], [a[1], b[1]], "-", color="0.55", lw=5, solid_capstyle="round", zorder=3)
            cm = pts[f"CM{body}"]
            ax.plot(*cm, "s", color="w", mec="k", ms=6, zorder=4)
            shown = [a, b]
        handles, torques_at = [], {}
        colours = iter(f"C{i}" for i in (0, 1, 2, 3, 4, 5, 6, 8, 9))   # C7 is grey, kept for the loads without work
        for ld in (item for item in loads if item.body == body):
            base = pts[ld.site] + np.asarray(ld.offset)
            colour = next(colours) if ld.works else "0.45"
            style = "-" if ld.works else "--"
            if ld.kind == "force":
                dx, dy = length * np.asarray(ld.direction)
                start = base
                ax.annotate("", xy=start + (dx, dy), xytext=start,
                            arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.6, ls=style,
                                            shrinkA=0, shrinkB=0), zorder=6)
                shown += [start, start + (dx, dy)]
            else:
                radius = 0.12 + 0.07 * torques_at.get(ld.site, 0)   # nested arcs where a joint has two
                torques_at[ld.site] = torques_at.get(ld.site, 0) + 1
                _curved_arrow(ax, base, radius, ld.direction[0], colour, style)
                shown += [base + radius, base - radius]
            where = "the wheels" if any(ld.offset) else {"P1": "B", "P2": "E"}.get(ld.site, ld.site)
            text = f"${ld.label}$ at {where}" + ("" if ld.works else " (no work)")
            if text not in {h.get_label() for h in handles}:
                handles.append(_proxy(colour, text, style))
        shown = np.vstack(shown)
        centre = (shown.min(axis=0) + shown.max(axis=0)) / 2
        half = (shown.max(axis=0) - shown.min(axis=0)).max() / 2 + 0.2   # the same span on both axes
        ax.set_xlim(centre[0] - half, centre[0] + half)
        ax.set_ylim(centre[1] - half, centre[1] + half)
        ax.set_aspect("equal", adjustable="box")
        ax.set_title(title)
        ax.set_xlabel("$x_0$ [m]")
        ax.set_ylabel("$y_0$ [m]")
        ax.legend(handles=handles, handler_map=_arrow_legend_handler(), loc="upper center",
                  bbox_to_anchor=(0.5, -0.2), fontsize="medium", ncol=1, frameon=False)
    fig.tight_layout()
    return fig
