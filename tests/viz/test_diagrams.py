"""The annotated diagrams draw what the mechanics says.

Expected values: the paper's printed Table 2 and eqs. 2-4 (typed in pendulum.symbolic.paper, checked against the
derivation in tests/symbolic/test_paper.py), evaluated at a state, and the signs of the printed eqs. 19-21.
"""
import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.quiver import Quiver

import pendulum as pd
from pendulum.viz import diagrams
from pendulum.symbolic import paper as P

Y = np.array([0.2, 0.6, 1.4, 0.5, 1.0, -0.8])


def _at(expr, y=Y, params=pd.PAPER):
    values = {P.x: y[0], P.gamma1: y[1], P.gamma2: y[2], P.xd: y[3], P.gamma1d: y[4], P.gamma2d: y[5],
              P.l1: params.l1, P.l2: params.l2}
    # derivatives first: they contain the coordinates
    return float(expr.subs({k: v for k, v in values.items() if k in (P.xd, P.gamma1d, P.gamma2d)}).subs(values))


def _xy(vector):
    return np.array([_at(vector.dot(P.N.x)), _at(vector.dot(P.N.y))])


def test_partial_velocities_are_the_printed_table2():
    data = diagrams.mass_centre_velocities(Y)
    for name in ("v_A", "v_CM1", "v_CM2"):
        point = name[2:]
        for k, printed in enumerate(P.TABLE2[name]):
            np.testing.assert_allclose(data[point]["partial"][k], _xy(printed), atol=1e-8)


def test_velocities_are_the_printed_eqs_2_to_4():
    data = diagrams.mass_centre_velocities(Y)
    for eq, point in (("(2)", "A"), ("(3)", "CM1"), ("(4)", "CM2")):
        printed = next(e for e in P.EQUATIONS if e.label == eq and e.quantity == f"v_{point}").printed
        np.testing.assert_allclose(data[point]["v"], _xy(printed), atol=1e-8)


def _legend_texts(ax):
    return {t.get_text() for t in ax.get_legend().get_texts()}


def test_velocity_figure_arrows_point_along_the_velocities_and_are_labelled():
    fig = diagrams.velocity_figure(Y, time_scale=0.3, partial_scale=0.5)
    ax_v, ax_p = fig.axes
    data = diagrams.mass_centre_velocities(Y)
    arrows = {q.get_label(): q for ax in (ax_v, ax_p) for q in ax.collections if isinstance(q, Quiver)}
    for point, tex in (("A", "A"), ("CM1", "CM{1}"), ("CM2", "CM{2}")):
        q = arrows[f"$v_{{{tex}}}$"]
        # The cart translates, so v_A may start anywhere on it: it starts above the cart's box
        # (0.2 m tall, centred on the rail), where the box does not hide it; the others at their points.
        base = data[point]["r"] + (diagrams._CART_ARROW_BASE if point == "A" else 0.0)
        np.testing.assert_allclose([q.X[0], q.Y[0]], base)
        if point == "A":
            assert q.Y[0] > 0.1 + 0.05
        np.testing.assert_allclose([q.U[0], q.V[0]], data[point]["v"])
        assert q.scale == pytest.approx(1 / 0.3)
    # the partial velocities: the non-zero entries of Table 2, 1 + 2 + 3 arrows
    partial = [label for label in arrows if "^" in label]
    assert len(partial) == 6
    np.testing.assert_allclose([arrows["$v_{CM{2}}^{2}$"].U[0], arrows["$v_{CM{2}}^{2}$"].V[0]],
                               _xy(P.TABLE2["v_CM2"][1]), atol=1e-8)
    # every arrow is named in its legend: the velocities by point, the partial velocities by speed
    assert {f"$v_{{{t}}}$" for t in ("CM{1}", "CM{2}")} | {"$v_{A}$ (drawn above the cart)"} <= _legend_texts(ax_v)
    assert len([t for t in _legend_texts(ax_p) if t.startswith("$v^")]) == 3
    for ax in fig.axes:
        assert "[m]" in ax.get_xlabel() and "[m]" in ax.get_ylabel()
        # nothing clipped: every arrow tip inside the limits
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        for q in (c for c in ax.collections if isinstance(c, Quiver)):
            tip = np.array([q.X[0], q.Y[0]]) + np.array([q.U[0], q.V[0]]) / q.scale
            assert x0 < tip[0] < x1 and y0 < tip[1] < y1
    plt.close(fig)


def test_free_body_loads_are_eqs_19_to_21():
    loads = diagrams.free_body_loads()
    applied = {(ld.body, ld.label, ld.kind, ld.direction) for ld in loads if ld.works}
    # Eq. 19: F_k along +x on the cart (and the reaction of joint 1's torques, erratum eq19-cart-reaction).
    # Eq. 20: -m1 g along y; M2 + Ml2 - M1 - Ml1. Eq. 21: Fex, Fey - m2 g; -M2 - Ml2 + Me.
    # The cart's couple does no work (the cart cannot turn): drawn, but dashed like the reactions.
    expected = {(0, "F_{k}", "force", (1.0, 0.0)),
                (1, "g m_{1}", "force", (0.0, -1.0)), (1, "M_{1} + M_{l1}", "torque", (-1,)),
                (1, "M_{2} + M_{l2}", "torque", (1,)),
                (2, "g m_{2}", "force", (0.0, -1.0)), (2, "F_{ex}", "force", (1.0, 0.0)),
                (2, "F_{ey}", "force", (0.0, 1.0)), (2, "M_{2} + M_{l2}", "torque", (-1,)),
                (2, "M_{e}", "torque", (1,))}
    assert applied == expected
    assert [(ld.kind, ld.direction) for ld in loads if ld.body == 0 and ld.label == "M_{1} + M_{l1}"] == [("torque", (1,))]
    assert not any(ld.works for ld in loads if ld.body == 0 and ld.kind == "torque")
    # The tip force is drawn at E, the weights at the mass centres.
    sites = {ld.label: ld.site for ld in loads if ld.works and ld.kind == "force"}
    assert sites == {"F_{k}": "A", "g m_{1}": "CM1", "g m_{2}": "CM2", "F_{ex}": "E", "F_{ey}": "E"}
    # Each pin force acts on the two bodies it joins, equal and opposite.
    for tag in ("R_{A}", "R_{B}"):
        pair = [ld for ld in loads if ld.label == tag]
        assert len(pair) == 2 and not any(ld.works for ld in pair)
        np.testing.assert_allclose(np.add(pair[0].direction, pair[1].direction), 0.0)


def test_free_body_loads_sum_to_the_derived_resultant_forces():
    # The applied forces drawn on each body, summed, are eqs. 19-21's resultant forces.
    loads = diagrams.free_body_loads()
    symbols = {"F_{k}": P.Fk, "g m_{1}": P.g * P.m1, "g m_{2}": P.g * P.m2, "F_{ex}": P.Fex, "F_{ey}": P.Fey}
    for body, quantity in enumerate(("F_A", "F_CM1", "F_CM2")):
        total = sum((symbols[ld.label] * (ld.direction[0] * P.N.x + ld.direction[1] * P.N.y)
                     for ld in loads if ld.works and ld.kind == "force" and ld.body == body), 0 * P.N.x)
        printed = P.equation(quantity).printed
        assert P.agrees(total, printed), quantity


def test_free_body_figure_is_labelled():
    fig = diagrams.free_body_figure()
    assert len(fig.axes) == 3
    loads = diagrams.free_body_loads()
    for body, ax in enumerate(fig.axes):
        assert "[m]" in ax.get_xlabel() and "[m]" in ax.get_ylabel()
        texts = _legend_texts(ax)
        for ld in loads:
            if ld.body == body:
                assert any(t.startswith(f"${ld.label}$") for t in texts), (body, ld.label)
    plt.close(fig)


def test_three_bars_take_the_model_from_params():
    # The model comes from params.n (no model= argument). Expected values by hand:
    # v_A = (xdot, 0); each mass centre's velocity is the joint's below it plus
    # (l_i / 2) gamma_i' (cos gamma_i, sin gamma_i), each joint's the previous plus l_i gamma_i' (cos, sin).
    p = pd.paper_bars(3).replace(l=(1.0, 0.8, 0.6))
    y = np.array([0.2, 0.6, 1.4, -0.3, 0.5, 1.0, -0.8, 0.4])
    data = diagrams.mass_centre_velocities(y, p)
    assert list(data) == ["A", "CM1", "CM2", "CM3"]
    joint = np.array([y[4], 0.0])
    np.testing.assert_allclose(data["A"]["v"], joint, atol=1e-8)
    for i in range(3):
        turn = p.l[i] * y[5 + i] * np.array([np.cos(y[1 + i]), np.sin(y[1 + i])])
        np.testing.assert_allclose(data[f"CM{i + 1}"]["v"], joint + turn / 2, atol=1e-8)
        joint = joint + turn
    fig = diagrams.velocity_figure(y, p)
    assert len([q for q in fig.axes[0].collections if isinstance(q, Quiver)]) == 4  # A and three mass centres
    plt.close(fig)
