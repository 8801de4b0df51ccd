"""LQR gain, closed-loop helpers, the PBH test and regions of attraction (pendulum.analysis.lqr).

Expected values come from the Riccati equation's structure (|K_x| = sqrt(Q_xx / R)
because the cart position does not enter the dynamics), from optimality (the gain is
a fixed point of Kleinman's Lyapunov iteration), from the paper (eq. 24 stabilises
its model) and from hand algebra; for the regions of attraction, from symmetry (mirroring
about x = 1), linear theory near the target, exact logic (a start that never reaches the
force limit is not affected by it) and single runs at the package's default tolerance;
never from the code's own output.
"""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.linalg import solve_continuous_lyapunov

import pendulum as pd
from pendulum.analysis import lqr
from pendulum.symbolic.paper import erratum

# The paper's target Xd = [1, pi, pi, 0, 0, 0]: the regions of attraction and the
# hand-computed forces below are built around the cart at x = 1.
XD = lqr.PAPER_XD.copy()


@pytest.fixture(scope="module")
def K():
    """The default design (Q = I, R = 1) about the paper's Xd."""
    return lqr.lqr_gain(XD).K


def test_exported_and_shaped():
    result = pd.lqr_gain()
    assert isinstance(result, lqr.LQRResult)
    assert result.K.shape == (1, 6) and result.S.shape == (6, 6) and result.E.shape == (6,)
    assert result[0] is result.K
    assert pd.lqr_gain is lqr.lqr_gain


def test_paper_gain_is_eq24():
    # Typed from the paper, eq. (24).
    assert lqr.PAPER_K.shape == (1, 6)
    assert lqr.PAPER_K.tolist() == [[1.0, 320.59, -347.43, 4.05, 6.75, -54.07]]
    assert "eq. (24)" in lqr.PAPER_K_SOURCE


@settings(max_examples=15)
@given(q=st.lists(st.floats(0.01, 100.0), min_size=6, max_size=6), r=st.floats(0.01, 100.0),
       ma=st.floats(0.5, 3.0), m2=st.floats(0.5, 3.0), l1=st.floats(0.5, 2.0))
def test_cart_gain_is_sqrt_q_over_r(q, r, ma, m2, l1):
    # The x column of A is zero (the rail is uniform), so the (x, x) entry of
    # A'S + SA - S B R^-1 B'S + Q = 0 reads (SB)_x^2 / R = Q_xx: |K_x| = sqrt(Q_xx / R),
    # whatever the masses, lengths and the other weights.
    params = pd.PAPER.replace(ma=ma, m2=m2, l1=l1)
    K = lqr.lqr_gain(params=params, Q=np.diag(q), R=r).K
    assert abs(K[0, 0]) == pytest.approx(np.sqrt(q[0] / r), rel=1e-7)


@pytest.mark.parametrize("reading", sorted(lqr.Q_READINGS))
def test_gain_is_optimal_kleinman_fixed_point(reading):
    # For the optimal K the closed-loop cost matrix P, from the Lyapunov equation
    # (A - BK)'P + P(A - BK) + Q + K'RK = 0, gives back K = R^-1 B'P (Kleinman 1968):
    # a check by a different equation than the Riccati solver's.
    A, B = pd.linearize(XD, pd.PAPER)
    Q = lqr.weight_matrix(reading)
    R = 1.0
    K = lqr.lqr_gain(Q=Q, R=R).K
    Acl = A - B @ K
    assert np.all(np.linalg.eigvals(Acl).real < 0)
    P = solve_continuous_lyapunov(Acl.T, -(Q + R * K.T @ K))
    assert np.allclose(B.T @ P / R, K, rtol=1e-6, atol=1e-8 * np.abs(K).max())


def test_gain_beats_a_perturbed_gain(K):
    # Optimality, directly: the expected cost from random starts (trace of P) is
    # smallest at the LQR gain; any stabilising perturbation costs more.
    A, B = pd.linearize(XD, pd.PAPER)
    Q, R = np.eye(6), 1.0

    def cost(G):
        Acl = A - B @ G
        assert np.all(np.linalg.eigvals(Acl).real < 0)
        return np.trace(solve_continuous_lyapunov(Acl.T, -(Q + R * G.T @ G)))

    base = cost(K)
    rng = np.random.default_rng(1)
    for _ in range(10):
        dK = rng.normal(size=(1, 6)) * 1e-2 * np.abs(K)
        assert cost(K + dK) > base


def test_default_reading_is_identity_and_reproduces_kx():
    # Q = None is the reading notebook 06 concludes: Q = I (C = the output matrix eye(6)).
    assert np.array_equal(lqr.weight_matrix("output"), np.eye(6))
    K = lqr.lqr_gain().K
    assert np.allclose(K, lqr.lqr_gain(Q=np.eye(6)).K)
    # x does not enter A or B: the paper's Xd (x = 1) and the origin give one gain.
    assert np.array_equal(K, lqr.lqr_gain(XD).K)
    assert K[0, 0] == pytest.approx(lqr.PAPER_K[0, 0], rel=1e-9)   # the paper's K_x = 1
    # Every sign agrees with eq. (24).
    assert np.array_equal(np.sign(K), np.sign(lqr.PAPER_K))


def test_controllability_reading_cannot_give_the_paper():
    # Q = C C' with C = ctrb(A, B): Q_xx is the squared norm of C's first row,
    # so |K_x| = that norm (R = 1), far from the paper's 1.
    import control

    A, B = pd.linearize(XD, pd.PAPER)
    C = control.ctrb(A, B)
    Q = lqr.weight_matrix("controllability")
    assert np.allclose(Q, C @ C.T)
    K = lqr.lqr_gain(Q="controllability").K
    assert abs(K[0, 0]) == pytest.approx(np.linalg.norm(C[0]), rel=1e-7)
    assert abs(K[0, 0]) > 1000
    Qt = lqr.weight_matrix("controllability-transposed")
    assert np.allclose(Qt, C.T @ C)
    # C' C's (x, x) entry is |B|^2 (first column of C is B).
    assert Qt[0, 0] == pytest.approx(float(B[:, 0] @ B[:, 0]), rel=1e-12)


def test_positions_reading():
    C = np.hstack([np.eye(3), np.zeros((3, 3))])
    assert np.array_equal(lqr.weight_matrix("positions"), C.T @ C)


def test_paper_gain_stabilises_package_model():
    # The paper's Figure 7 shows eq. (24) stabilising its model; with the
    # package's conventions (the same as the paper's) the linearised closed loop
    # must be stable too.
    poles = lqr.closed_loop_poles(lqr.PAPER_K)
    assert np.all(poles.real < 0)
    # The cart's slow pair depends on K_x and K_xdot, which the two gains share
    # (1 and 4.05 vs 4.08): within 2 % of each other.
    ours = lqr.closed_loop_poles(lqr.lqr_gain().K)
    assert abs(poles[-1] - ours[-1]) / abs(ours[-1]) < 0.02


def test_closed_loop_poles_are_eigenvalues_sorted(K):
    A, B = pd.linearize(XD, pd.PAPER)
    poles = lqr.closed_loop_poles(K)
    assert np.allclose(np.sort_complex(poles), np.sort_complex(np.linalg.eigvals(A - B @ K)))
    assert np.all(np.diff(poles.real) >= -1e-12)
    # A plant that differs from the design model is honoured.
    heavy = pd.PAPER.replace(ma=2.0)
    Ah, Bh = pd.linearize(XD, heavy)
    assert np.allclose(lqr.closed_loop_matrix(K, heavy), Ah - Bh @ K)
    assert np.allclose(lqr.closed_loop_matrix(K, heavy, XD), Ah - Bh @ K)


def test_feedback_force_by_hand_and_shapes(rng):
    K = lqr.PAPER_K
    y = XD + np.array([0.5, 0.01, -0.02, 0.1, 0.2, -0.3])
    # -K (y - Xd) by hand from eq. (24)'s numbers:
    by_hand = -(1 * 0.5 + 320.59 * 0.01 - 347.43 * -0.02 + 4.05 * 0.1 + 6.75 * 0.2 - 54.07 * -0.3)
    assert lqr.feedback_force(K, y, XD) == pytest.approx(by_hand, rel=1e-12)
    # The default target is the upright state at the origin: 1 m further from it in x
    # adds K_x * 1 = 1 N of push to the left.
    assert lqr.feedback_force(K, y) == pytest.approx(by_hand - 1.0, rel=1e-12)
    batch = XD[:, None] + rng.normal(size=(6, 5)) * 0.1
    F = lqr.feedback_force(K, batch, XD)
    assert F.shape == (5,)
    assert np.allclose(F, [lqr.feedback_force(K, batch[:, i], XD) for i in range(5)])
    traj = XD[:, None, None] + rng.normal(size=(6, 4, 3))
    assert lqr.feedback_force(K, traj, XD).shape == (4, 3)
    assert np.allclose(lqr.feedback_force(K, traj, XD)[2], lqr.feedback_force(K, traj[:, 2], XD))
    # Saturation clips, sign kept.
    assert lqr.feedback_force(K, y, XD, limit=1.0) == pytest.approx(np.sign(by_hand) * 1.0)
    assert np.all(np.abs(lqr.feedback_force(K, traj, XD, limit=2.0)) <= 2.0)


def test_feedback_sign_follows_the_geometry(K):
    # Bar 1 tipped by +d from upright puts its centre at x - (l1/2) sin d, towards
    # -x: the cart must be pushed towards -x to get under it, Fk < 0.
    y = XD + np.array([0, 0.01, 0, 0, 0, 0])
    assert lqr.feedback_force(K, y, XD) < 0
    assert lqr.feedback_force(lqr.PAPER_K, y, XD) < 0
    # The cart right of its target is pushed back to the left: with Q = I, R = 1 the
    # Riccati structure gives |K_x| = sqrt(Q_xx / R) = 1 (see above), so -1 N for 1 m.
    assert lqr.feedback_force(K, XD + np.array([1.0, 0, 0, 0, 0, 0]), XD) == pytest.approx(-1.0)
    assert lqr.feedback_force(K, pd.upright(2, x=1.0)) == pytest.approx(-1.0)   # default target: x = 0


def test_feedback_loads_batch_matches_single_runs(rng, K):
    y0 = XD[:, None] + np.vstack([rng.normal(size=(3, 3)) * 0.05, np.zeros((3, 3))])
    loads = lqr.feedback_loads(K, XD, limit=30.0)
    batch = pd.simulate(y0, (0, 2), loads=loads, t_eval=[2.0])
    for i in range(3):
        one = pd.simulate(y0[:, i], (0, 2), loads=loads, t_eval=[2.0])
        # Error control of a 3-start batch at 1e-10 (RMS over 18 components).
        assert np.allclose(batch.y[:, i, -1], one.y[:, -1], rtol=1e-7, atol=1e-8)


def test_closed_loop_recovers_a_small_tilt(K):
    # Linear theory: poles with Re < -0.3 shrink a 0.05 rad tilt by exp(-0.3 * 30) ~ 1e-4.
    y0 = XD + np.array([0, 0.05, 0.05, 0, 0, 0])
    sol = pd.simulate(y0, (0, 30), loads=lqr.feedback_loads(K, XD), t_eval=[30.0])
    assert np.abs(sol.y[:, -1] - XD).max() < 1e-3


def test_pbh_margins():
    A, B = pd.linearize(XD, pd.PAPER)
    lam, margin = lqr.pbh_margins(A, B)
    # Two falls and the cart's double zero are not asymptotically stable (Re >= 0).
    assert lam.size == 4 and np.all(margin > 0)
    lam_all, margin_all = lqr.pbh_margins(A, B, modes="all")
    assert lam_all.size == 6
    # Margins agree with the definition.
    for l, m in zip(lam_all, margin_all):
        M = np.hstack([l * np.eye(6) - A, B])
        assert m == pytest.approx(np.linalg.svd(M, compute_uv=False).min(), rel=1e-12)
    # An uncontrollable pair: a decoupled unstable mode the input cannot reach.
    A2 = np.diag([1.0, -1.0])
    B2 = np.array([[0.0], [1.0]])
    lam2, margin2 = lqr.pbh_margins(A2, B2)
    assert lam2.tolist() == [1.0] and margin2[0] == pytest.approx(0.0, abs=1e-14)


def test_erratum_row_is_real():
    row = erratum("eq24-lqr-gain")
    assert row.shown_in == "06-lqr"
    # The paper's words give |K_x| ~ 1e3, not 1; the reading that fits differs
    # from the printed gain by more than 30 % in one entry (gamma1dot).
    assert abs(lqr.lqr_gain(Q="controllability").K[0, 0]) > 1000
    rel = np.abs((lqr.lqr_gain().K[0] - lqr.PAPER_K[0]) / lqr.PAPER_K[0])
    assert rel.max() > 0.3 and rel[:4].max() < 0.05


@pytest.mark.parametrize("kwargs, match", [
    (dict(Q=np.eye(5)), "Q must be a finite"),
    (dict(Q=np.triu(np.ones((6, 6)))), "Q must be symmetric"),
    (dict(Q=-np.eye(6)), "positive semi-definite"),
    (dict(Q="cc"), "Q must be one of"),
    (dict(R=0.0), "R must be > 0"),
    (dict(R=-1.0), "R must be > 0"),
    (dict(R=np.ones((2, 2))), "R must be a number > 0"),
    (dict(R=True), "R must be"),
    (dict(y_eq=[1.0, 2.0]), r"y_eq must have shape \(6,\)"),
    (dict(y_eq=[1, np.nan, 0, 0, 0, 0]), "y_eq must be finite"),
])
def test_lqr_gain_rejects_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        lqr.lqr_gain(**kwargs)


def test_helpers_reject_bad_input():
    # The gain's size gives the number of bars (2(n+1) entries), so the messages name that rule.
    with pytest.raises(ValueError, match=r"K must hold 2\(n\+1\) finite gains"):
        lqr.feedback_force(np.ones(5), XD)
    with pytest.raises(ValueError, match=r"K must hold 2\(n\+1\) finite gains"):
        lqr.feedback_loads([1, 2, 3, 4, 5, np.inf])
    with pytest.raises(ValueError, match=r"K must hold 6 finite gains"):
        lqr.closed_loop_matrix(np.ones(8))
    with pytest.raises(ValueError, match=r"y_eq must have shape \(8,\)"):
        lqr.feedback_force(np.ones(8), np.zeros(8), XD)
    with pytest.raises(ValueError, match="limit must be > 0"):
        lqr.feedback_force(lqr.PAPER_K, XD, limit=0.0)
    with pytest.raises(ValueError, match="limit must be > 0"):
        lqr.feedback_loads(lqr.PAPER_K, limit=-1.0)
    with pytest.raises(ValueError, match=r"y must have shape \(6,\)"):
        lqr.feedback_force(lqr.PAPER_K, np.zeros(4))
    with pytest.raises(ValueError, match="A must be square"):
        lqr.pbh_margins(np.ones((2, 3)), np.ones((2, 1)))
    with pytest.raises(ValueError, match="modes must be"):
        lqr.pbh_margins(np.eye(2), np.ones((2, 1)), modes="some")
    with pytest.raises(ValueError, match="reading must be one of"):
        lqr.weight_matrix("identity")


# -- A design model with the wrong masses -------------------------------------

@settings(max_examples=20)
@given(error=st.floats(-0.9, 2.0))
def test_with_mass_error_scales_masses_only(error):
    p = lqr.with_mass_error(pd.PAPER, error)
    for name in ("ma", "m1", "m2"):
        assert getattr(p, name) == pytest.approx(getattr(pd.PAPER, name) * (1 + error))
    for name in ("g", "l1", "l2", "k1", "k2", "b1", "b2"):
        assert getattr(p, name) == getattr(pd.PAPER, name)


@pytest.mark.parametrize("n", [1, 3])
def test_with_mass_error_scales_every_bar(n):
    # Any number of bars: the paper's bars weigh 2 kg and the cart 1 kg (Table 1), so
    # 10 % heavy is 2.2 kg per bar and 1.1 kg for the cart; lengths, springs, dampers unchanged.
    p = lqr.with_mass_error(pd.paper_bars(n), 0.1)
    assert p.n == n and p.ma == pytest.approx(1.1) and p.m == pytest.approx((2.2,) * n)
    assert (p.g, p.l, p.k, p.b) == (pd.PAPER.g, (1.0,) * n, (0.0,) * n, (0.0,) * n)


def test_mass_error_design_still_stabilises():
    # 10 % heavier or lighter design model: the LQR's gain margin keeps the true
    # plant's linearised closed loop stable.
    for error in (-0.1, 0.1):
        Kd = lqr.lqr_gain(params=lqr.with_mass_error(pd.PAPER, error)).K
        assert np.all(lqr.closed_loop_poles(Kd, pd.PAPER).real < 0)


# -- Three bars, and python-control as the oracle ----------------------------

@pytest.fixture(scope="module")
def three_bars():
    """The paper's bars times three, their upright state with the cart at x = 1, and the default design."""
    p3 = pd.paper_bars(3)
    y_eq = pd.upright(3, x=1.0)
    return p3, y_eq, lqr.lqr_gain(y_eq, p3)


def test_three_bar_gain_solves_the_riccati_equation(three_bars):
    # Expected values from the definitions of the LQR, not from the solver: S solves the
    # algebraic Riccati equation A'S + SA - S B R^-1 B'S + Q = 0 (residual small against
    # the size of its terms), K = R^-1 B'S, and E = eig(A - BK) with Re < 0 (S is the
    # stabilising solution). Q = I (8 x 8) and R = 1 are lqr_gain's documented defaults.
    p3, y_eq, (K, S, E) = three_bars
    A, B = pd.linearize(y_eq, p3)
    Q, R = np.eye(8), 1.0
    assert K.shape == (1, 8) and S.shape == (8, 8) and E.shape == (8,)
    assert np.allclose(S, S.T, rtol=0, atol=1e-9 * np.abs(S).max())
    residual = A.T @ S + S @ A - S @ B @ B.T @ S / R + Q
    scale = np.abs(A.T @ S).max() + np.abs(S @ B @ B.T @ S).max()
    assert np.abs(residual).max() < 1e-8 * scale
    assert np.allclose(K, B.T @ S / R, rtol=1e-9, atol=1e-12 * np.abs(K).max())
    assert np.all(E.real < 0)
    # The closed-loop eigenvalues by another route: the package's A - BK, eigenvalues by NumPy.
    Acl = lqr.closed_loop_matrix(K, p3, y_eq)
    assert np.allclose(Acl, A - B @ K)
    assert np.allclose(np.sort_complex(E), np.sort_complex(np.linalg.eigvals(Acl)), rtol=1e-8, atol=1e-8)
    # |K_x| = sqrt(Q_xx / R) = 1 holds for any number of bars (x enters no equation).
    assert abs(K[0, 0]) == pytest.approx(1.0, rel=1e-7)


def test_three_bar_feedback_brings_the_nonlinear_model_back(three_bars):
    # The nonlinear 3-bar model from the lowest bar tilted by 0.02 rad: near y_eq the loop
    # is linear, so the deviation decays like exp(Re(slowest pole) t) (linear theory); after
    # 10 s it must be below that decay times the start's size, with a generous factor 10 for
    # the transient (A - BK is not normal: the cart first runs 0.2 m to get under the bars)
    # and the nonlinearity. An unstable loop would grow like exp(3.5 t) instead.
    p3, y_eq, (K, _, E) = three_bars
    dev0 = np.zeros(8)
    dev0[1] = 0.02
    sol = pd.simulate(y_eq + dev0, (0, 10), p3, lqr.feedback_loads(K, y_eq), t_eval=np.linspace(0, 10, 501))
    slowest = E.real.max()
    assert -1.0 < slowest < 0   # the cart's slow pair (K_x = 1): the bound is not vacuous
    err = np.abs(sol.y - y_eq[:, None]).max(axis=0)
    assert err[-1] < 10 * math.exp(slowest * 10.0) * err[0]
    assert err[-1] < 0.1 * err[0] and err[-1] < 0.02 * err.max()   # converging, not merely staying near
    # Every bar stayed near upright: the linear regime held along the way.
    assert np.abs(sol.y[1:4] - math.pi).max() < 0.1


@pytest.mark.parametrize("params, y_eq", [(pd.PAPER, lqr.PAPER_XD), (pd.paper_bars(3), pd.upright(3, x=1.0))],
                         ids=["two-bars", "three-bars"])
def test_lqr_gain_unpacks_and_matches_python_control(params, y_eq):
    # The independent implementation is python-control itself, called here directly
    # (its default method, on the package's own linearisation) with a weight that is
    # not the default, so the Q and R handed over are the ones used.
    import control

    size = y_eq.size
    Q = np.diag(np.arange(1.0, size + 1))
    R = 0.5
    result = lqr.lqr_gain(y_eq, params, Q=Q, R=R)
    K, S, E = result
    K_ref, S_ref, E_ref = control.lqr(*pd.linearize(y_eq, params), Q, R)
    assert result.K is K and result.S is S and result.E is E
    assert np.allclose(result.K, K_ref, rtol=1e-8, atol=1e-10)
    assert np.allclose(S, S_ref, rtol=1e-8, atol=1e-10)
    assert np.allclose(np.sort_complex(E), np.sort_complex(E_ref), rtol=1e-8, atol=1e-10)
