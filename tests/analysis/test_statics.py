"""Cart-frame statics (pendulum.analysis.statics) against analytic cases and the dynamic model."""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import pendulum as pd
from pendulum.analysis import statics as eqm
from pendulum.analysis.printed_loads import paper_eq21_loads

ALL_PARAMS = pd.PAPER.replace(b1=5, b2=5, k1=40, k2=20)
ALL_LOADS = pd.Loads(M1=-15, M2=15, Me=15, Fex=10, Fey=-30)

angles = st.floats(-4, 4)
load = st.floats(-20, 20)


def test_unloaded_pendulum_has_the_four_textbook_equilibria():
    # sin g1 = sin g2 = 0: each bar straight down or straight up; only both
    # down is a minimum of the potential (the others have a bar on top).
    found = eqm.equilibria(pd.PAPER)
    got = sorted((round(e.gamma[0], 9), round(e.gamma[1], 9), e.stable) for e in found)
    pi = round(math.pi, 9)
    assert got == [(0.0, 0.0, True), (0.0, pi, False), (pi, 0.0, False), (pi, pi, False)]
    # Hanging: U = -g (m1 l1/2 + m2 (l1 + l2/2)) (the rail is the zero of height).
    p = pd.PAPER
    assert found[0].U == pytest.approx(-p.g * (p.m1 * p.l1 / 2 + p.m2 * (p.l1 + p.l2 / 2)), rel=1e-12)


@settings(max_examples=15)
@given(st.floats(-30, 30))
def test_accelerating_cart_bars_line_up_with_the_effective_gravity(Fk):
    # A cart force alone: a = Fk / (ma + m1 + m2); in the cart's frame gravity
    # and the inertial force add to (-a, -g) per unit mass and both bars hang
    # along it: tan(gamma) = -a / g.
    p = pd.PAPER
    loads = pd.Loads(Fk=Fk)
    e = eqm.settled(p, loads)
    a = Fk / (p.ma + p.m1 + p.m2)
    assert e.acceleration == pytest.approx(a, rel=1e-12, abs=1e-15)
    np.testing.assert_allclose(e.gamma, [-math.atan2(a, p.g)] * 2, atol=1e-10)


@settings(max_examples=15)
@given(st.floats(1, 50), st.floats(1, 50), load, load, load)
def test_springs_and_motors_without_gravity(k1, k2, M1, M2, Me):
    # g = 0, no forces: the statics is linear, k2 (g2 - g1) = Me - M2 and
    # k1 g1 = Me - M1 (torque balance of bar 2, then of both bars together).
    p = pd.PAPER.replace(g=0.0, k1=k1, k2=k2)
    loads = pd.Loads(M1=M1, M2=M2, Me=Me)
    g1 = (Me - M1) / k1
    exact = [g1, g1 + (Me - M2) / k2]
    # U is then a convex quadratic: one root, which descent from hanging must reach
    # and a search of the turn around it must find alone.
    np.testing.assert_allclose(eqm.settled(p, loads).gamma, exact, rtol=1e-10, atol=1e-10)
    found = eqm.equilibria(p, loads, around=exact)
    assert len(found) == 1 and found[0].stable
    np.testing.assert_allclose(found[0].gamma, exact, rtol=1e-10, atol=1e-10)


@settings(max_examples=40)
@given(st.tuples(angles, angles).map(np.array), load, load, load, load, load, st.sampled_from(eqm.READINGS))
def test_gradient_and_hessian_are_derivatives_of_the_potential(gamma, Fk, M1, Me, Fex, Fey, reading):
    p = ALL_PARAMS
    loads = pd.Loads(Fk=Fk, M1=M1, M2=3.0, Me=Me, Fex=Fex, Fey=Fey)
    h = 1e-6
    eye = np.eye(2)
    fd = [(eqm.potential(gamma + h * e, p, loads, reading) - eqm.potential(gamma - h * e, p, loads, reading))
          / (2 * h) for e in eye]
    np.testing.assert_allclose(eqm.gradient(gamma, p, loads, reading), fd, rtol=1e-6, atol=1e-5)
    fd2 = np.array([(eqm.gradient(gamma + h * e, p, loads, reading) - eqm.gradient(gamma - h * e, p, loads, reading))
                    / (2 * h) for e in eye]).T
    np.testing.assert_allclose(eqm.hessian(gamma, p, loads, reading), fd2, rtol=1e-6, atol=1e-5)


@settings(max_examples=40)
@given(st.tuples(angles, angles).map(np.array), load, load, load, load, load, load)
def test_statics_by_hand_matches_the_gibbs_appell_model(gamma, Fk, M1, M2, Me, Fex, Fey):
    # Bars at rest relative to a cart accelerating at a: the dynamic model's
    # generalized forces minus the inertia of that acceleration, f - M [a, 0, 0],
    # are the forces the statics has to balance: -dU/dgamma, for any angles.
    p = ALL_PARAMS
    loads = pd.Loads(Fk=Fk, M1=M1, M2=M2, Me=Me, Fex=Fex, Fey=Fey)
    for reading, model_loads in (("derived", loads), ("paper", paper_eq21_loads(loads, p))):
        a = eqm.cart_acceleration(p, loads)
        y = np.array([0.3, gamma[0], gamma[1], 0.0, 0.0, 0.0])
        f = pd.forcing(0.0, y, p, model_loads)
        M = pd.mass_matrix(y[:3], p)
        Q = f - M @ np.array([a, 0.0, 0.0])
        # The cart's row is Newton's law for the whole system along x: at rest
        # f_x = Fk + Fex and M_xx = ma + m1 + m2, so it balances for any angles.
        assert Q[0] == pytest.approx(0.0, abs=1e-9)
        np.testing.assert_allclose(-eqm.gradient(gamma, p, loads, reading), Q[1:], rtol=1e-10, atol=1e-9)


@pytest.mark.parametrize("reading", eqm.READINGS)
def test_all_parameters_case_settles_at_the_cart_frame_equilibrium(reading):
    # Figure 4b: the simulation of the free cart (transient ~exp(-0.9 t)) ends
    # where the independent statics puts it, and accelerates at Fex / (total mass).
    loads = ALL_LOADS if reading == "derived" else paper_eq21_loads(ALL_LOADS, ALL_PARAMS)
    sol = pd.simulate([1, np.pi, np.pi, 0, 0, 0], (0, 30), ALL_PARAMS, loads)
    found = eqm.equilibria(ALL_PARAMS, ALL_LOADS, reading)
    assert [e.stable for e in found] == [True]  # a single equilibrium: nothing to choose
    np.testing.assert_allclose(sol.y[1:3, -1], found[0].gamma, atol=1e-6)
    np.testing.assert_allclose(sol.y[4:, -1], 0, atol=1e-5)
    assert found[0].acceleration == pytest.approx(10 / 5)


@pytest.mark.parametrize("reading", eqm.READINGS)
def test_generalized_forces_term_by_term_sum_to_minus_the_gradient(reading):
    g = np.array([0.4, -1.1])
    loads = pd.Loads(Fk=2.0, M1=-15, M2=15, Me=15, Fex=10, Fey=-30)
    terms = eqm.generalized_forces(g, ALL_PARAMS, loads, reading)
    assert len(terms) == (7 if reading == "paper" else 6)
    np.testing.assert_allclose(sum(terms.values()), -eqm.gradient(g, ALL_PARAMS, loads, reading), atol=1e-12)
    # Gravity alone, by hand: bar 1 carries its own weight at l1/2 and bar 2's
    # at l1; bar 2 its own at l2/2 (restoring: minus sin).
    p = ALL_PARAMS
    np.testing.assert_allclose(terms["gravity"], [-p.g * (p.m1 / 2 + p.m2) * p.l1 * math.sin(0.4),
                                                  -p.g * p.m2 * p.l2 / 2 * math.sin(-1.1)], rtol=1e-12)


def test_paper_reading_differs_by_the_extra_couple():
    # The printed eq. (21) adds (l2/2)(Fey sin g2 + Fex cos g2) to bar 2's
    # generalized force, so the gradients differ by exactly that, on gamma2 only.
    g = np.array([0.4, -1.1])
    d = eqm.gradient(g, ALL_PARAMS, ALL_LOADS, "paper") - eqm.gradient(g, ALL_PARAMS, ALL_LOADS)
    extra = ALL_PARAMS.l2 / 2 * (ALL_LOADS.Fey * math.sin(g[1]) + ALL_LOADS.Fex * math.cos(g[1]))
    np.testing.assert_allclose(d, [0.0, -extra], atol=1e-12)


def test_settled_picks_the_lowest_or_the_one_reached_from_a_start():
    # A spring weak enough to leave several minima: bar 1 hanging after one
    # turn about the joint strains it by k1 2 pi ~ 19 N m, less than the
    # g (m1/2 + m2) l1 ~ 30 N m gravity can hold, so g1 ~ +-2 pi are minima too.
    p = pd.PAPER.replace(k1=3.0, k2=0.0)
    turn = [e for e in eqm.equilibria(p, around=(2 * math.pi, 2 * math.pi)) if e.stable]
    assert len(turn) == 1 and 5 < turn[0].gamma[0] < 2 * math.pi   # the spring pulls it back a little
    # Hanging is the lowest U (U = -g (...) + 0 spring energy); a start near the
    # turned minimum descends to that one.
    assert eqm.settled(p).gamma[0] == pytest.approx(0.0, abs=1e-12)
    assert eqm.settled(p, lowest=True).gamma[0] == pytest.approx(0.0, abs=1e-12)
    np.testing.assert_allclose(eqm.settled(p, start=turn[0].gamma + 0.3).gamma, turn[0].gamma, atol=1e-10)


# Figure 4b's loads with k1 from the paper's 40 down to nothing: the number of
# equilibria grows like 1/k1 (the old search grew its grid the same way and hung
# at 1e-6), but the one the motion reaches does not move far.
@pytest.mark.parametrize("k1", [40.0, 1.0, 0.1, 1e-6, 0.0])
def test_settled_is_where_the_simulated_motion_ends(k1):
    # Independent oracle: the equations of motion, integrated from eq. (22)'s
    # state until the bars are at rest relative to the cart.
    p = ALL_PARAMS.replace(k1=k1)
    end = pd.simulate(np.array([1.0, math.pi, math.pi, 0, 0, 0]), (0, 150), p, ALL_LOADS,
                      rtol=1e-9, atol=1e-9).y[:, -1]
    assert np.abs(end[4:]).max() < 1e-6          # settled
    e = eqm.settled(p, ALL_LOADS, start=(math.pi, math.pi))
    assert e.stable
    np.testing.assert_allclose(e.gamma, end[1:3], atol=1e-6)


@pytest.mark.parametrize("k1", [1e-6, 1e-9])
def test_equilibria_with_a_vanishing_spring_search_one_turn(k1):
    # The old grid was 2 box / spacing wide with box ~ 1/k1 (a 3.9 TiB grid at
    # 1e-9); now it is one period, so it returns, and every root is in the window.
    p = ALL_PARAMS.replace(k1=k1)
    found = eqm.equilibria(p, ALL_LOADS)
    assert found and all(abs(e.gamma[0]) <= math.pi + 1e-9 for e in found)
    for e in found:
        assert np.abs(eqm.gradient(e.gamma, p, ALL_LOADS)).max() < 1e-9


def test_bad_input():
    with pytest.raises(ValueError, match="reading"):
        eqm.equilibria(pd.PAPER, None, "printed")
    with pytest.raises(ValueError, match="loads.Me"):
        eqm.equilibria(ALL_PARAMS, paper_eq21_loads(ALL_LOADS, ALL_PARAMS))
    with pytest.raises(ValueError, match="gamma"):
        eqm.potential([0.0, 1.0, 2.0])
    with pytest.raises(ValueError, match="spacing"):
        eqm.equilibria(spacing=0)
    with pytest.raises(ValueError, match="start"):
        eqm.settled(start=[0.0, float("nan")])
    with pytest.raises(ValueError, match="around"):
        eqm.equilibria(around=[0.0])
    # Motor torque beyond what gravity can hold, no springs: no equilibrium.
    p = pd.PAPER
    too_much = 1.1 * p.g * (p.m1 / 2 + p.m2) * p.l1
    for lowest in (False, True):
        with pytest.raises(ValueError, match="no stable equilibrium"):
            eqm.settled(p, pd.Loads(M1=too_much), lowest=lowest)


def test_a_root_found_on_the_first_step_counts():
    # Hypothesis found this case: with g = 0 the statics is linear, scipy's hybr lands on the root
    # at once and then reports "not making good progress"; the root must still be found, at the
    # angles of the linear torque balance (k1 g1 = Me - M1, k2 (g2 - g1) = Me - M2).
    p = pd.PAPER.replace(g=0.0, k1=15.0, k2=5.0)
    loads = pd.Loads(M1=1.0, M2=2.8735351562500004, Me=0.5)
    (found,) = eqm.equilibria(p, loads)
    g1 = (loads.Me - loads.M1) / p.k1
    assert found.gamma == pytest.approx([g1, g1 + (loads.Me - loads.M2) / p.k2], abs=1e-9)


# -- n bars: the same statics for three, against the equations of motion -------------------------

def test_three_free_bars_have_two_to_the_n_equilibria_one_stable():
    # No springs, no loads: dU/dgamma_j = g w_j sin(gamma_j), so each bar is straight down or up:
    # 2^3 = 8 equilibria, and only all three down is a minimum (any bar up can fall).
    p = pd.paper_bars(3)
    found = eqm.equilibria(p)
    assert len(found) == 2**3
    assert [e.stable for e in found].count(True) == 1
    np.testing.assert_allclose(found[0].gamma, 0.0, atol=1e-12)
    assert found[0].stable
    # The independent route: the Gibbs-Appell model, started at rest there, does not accelerate.
    for e in found:
        np.testing.assert_allclose(pd.accelerations(0.0, e.state(), p), 0.0, atol=1e-9)


def test_three_bars_under_loads_are_at_rest_in_the_model():
    # Every load and spring at once: at each equilibrium the model's bars do not accelerate
    # and the cart accelerates at (Fk + Fex) / (total mass), Newton's law for the whole system.
    p = pd.paper_bars(3).replace(k=(40.0, 20.0, 10.0), b=(1.0, 1.0, 1.0))
    loads = pd.Loads(Fk=3.0, M=(-5.0, 5.0, 2.0), Me=4.0, Fex=10.0, Fey=-30.0)
    found = eqm.equilibria(p, loads)
    assert found and any(e.stable for e in found)
    for e in found:
        acc = pd.accelerations(0.0, e.state(), p, loads)
        assert acc[0] == pytest.approx((3.0 + 10.0) / (p.ma + sum(p.m)), rel=1e-9)
        np.testing.assert_allclose(acc[1:], 0.0, atol=1e-8)


def test_three_bar_gradient_is_the_models_generalized_force_at_rest():
    # As test_statics_by_hand_matches_the_gibbs_appell_model, for three bars at random angles.
    p = pd.paper_bars(3).replace(k=(4.0, 2.0, 1.0))
    loads = pd.Loads(Fk=1.0, M=(-2.0, 1.0, 0.5), Me=0.7, Fex=2.0, Fey=-3.0)
    a = eqm.cart_acceleration(p, loads)
    for gamma in np.random.default_rng(3).uniform(-4, 4, (10, 3)):
        y = np.concatenate([[0.3], gamma, np.zeros(4)])
        Q = pd.forcing(0.0, y, p, loads) - pd.mass_matrix(y[:4], p) @ np.array([a, 0.0, 0.0, 0.0])
        assert Q[0] == pytest.approx(0.0, abs=1e-9)
        np.testing.assert_allclose(-eqm.gradient(gamma, p, loads), Q[1:], rtol=1e-10, atol=1e-9)
    assert eqm.settled(p, loads).stable


def test_paper_reading_is_for_two_bars_and_a_fine_grid_is_refused():
    with pytest.raises(ValueError, match="n = 3"):
        eqm.equilibria(pd.paper_bars(3), reading="paper")
    with pytest.raises(ValueError, match="MAX_STARTS"):
        eqm.equilibria(pd.paper_bars(5), spacing=0.1)


def test_three_damped_bars_come_to_rest_where_settled_says():
    # The dynamic route: three damped bars under constant loads, released from upright, come to rest
    # relative to the cart; the statics by hand (no equations of motion) must put them there.
    p = pd.paper_bars(3).replace(k=(30.0, 20.0, 10.0), b=(10.0, 8.0, 6.0))
    loads = pd.Loads(M=(-5.0, 5.0, 2.0), Me=3.0, Fex=4.0, Fey=-6.0)
    end = pd.simulate(pd.upright(3, x=1.0), (0.0, 60.0), p, loads, rtol=1e-9, atol=1e-9).y[:, -1]
    assert np.abs(end[5:]).max() < 1e-6  # at rest relative to the cart
    e = eqm.settled(p, loads, start=[math.pi] * 3)
    assert e.stable
    np.testing.assert_allclose(e.gamma, end[1:4], atol=1e-6)
