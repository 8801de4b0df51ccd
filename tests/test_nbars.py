"""The cart with n bars (one Parameters, one Loads, one Model for every n) against independent references.

References: sympy.physics.mechanics.KanesMethod (symbolic for n <= 3, numerical
for n = 4), the textbook cart-pole (Barto et al. 1983 / Florian 2007, in
tests/oracles.py) for n = 1, energy balance and conservation, the hand-derived
linearisation of an upright chain of uniform bars, the forward model as the
oracle of the inverse dynamics, and python-control's own simulation and
finite-difference linearisation of :func:`pendulum.plant`.
"""
import dataclasses
import math

import numpy as np
import pytest
import sympy as sm
from hypothesis import given, settings
from hypothesis import strategies as st

import pendulum as pd
from oracles import textbook_cart_pole_accelerations, textbook_cart_pole_rhs
from pendulum.symbolic.codegen import expression_size
from pendulum.symbolic.crosscheck import kane_equations
from pendulum.symbolic.gibbs_appell import equations_of_motion
from pendulum.symbolic.mechanism import cart_chain

positive = st.floats(0.2, 3.0)


def chain_params(n, springs=True):
    zero = st.just(0.0)
    seq = lambda s: st.tuples(*[s] * n)
    return st.builds(pd.Parameters, g=st.floats(0, 12), ma=positive, m=seq(positive), l=seq(positive),
                     k=seq(st.floats(0, 30) if springs else zero), b=seq(st.floats(0, 3) if springs else zero))


def chain_states(n):
    angles = st.floats(-2 * math.pi, 2 * math.pi)
    speeds = st.floats(-4, 4)
    return st.tuples(st.floats(-2, 2), *[angles] * n, *[speeds] * (n + 1)).map(np.array)


load = st.floats(-10, 10)


def chain_loads(n):
    return st.builds(pd.Loads, Fk=load, M=st.tuples(*[load] * n), Me=load, Fex=load, Fey=load)


# -- Parameters ------------------------------------------------------------------

GOOD = dict(g=9.81, ma=1.0, m=(1.0, 2.0, 3.0), l=(0.5, 0.6, 0.7), k=(1.0, 2.0, 3.0), b=(0.1, 0.2, 0.3))


@pytest.mark.parametrize("change, field", [
    (dict(g=-0.1), "g"), (dict(g=math.inf), "g"), (dict(ma=0.0), "ma"), (dict(ma=math.nan), "ma"),
    (dict(m=(1.0, 0.0, 1.0)), "m2"), (dict(m=(1.0, 1.0, -2.0)), "m3"), (dict(l=(0.0, 1.0, 1.0)), "l1"),
    (dict(l=(1.0, math.inf, 1.0)), "l2"), (dict(k=(0.0, -1.0, 0.0)), "k2"), (dict(b=(0.0, 0.0, -1e-9)), "b3"),
    (dict(b=(math.nan, 0.0, 0.0)), "b1"), (dict(m=(1.0, True, 1.0)), "m2"), (dict(g="9.81"), "g"),
])
def test_parameters_reject_bad_values_naming_the_field(change, field):
    with pytest.raises(ValueError, match=rf"^{field} must"):
        pd.Parameters(**(GOOD | change))


@pytest.mark.parametrize("change, message", [
    (dict(l=(1.0, 1.0)), "l must have one value per bar"), (dict(k=(0.0,)), "k must have one value per bar"),
    (dict(m=()), "m must hold at least one"), (dict(m=2.0), "m must be a sequence"),
    (dict(l="abc"), "l must be a sequence"), (dict(k=None), "k must be a number or a sequence"),
    (dict(b="0"), "b must be a number or a sequence"),
])
def test_parameters_reject_bad_shapes(change, message):
    with pytest.raises(ValueError, match=message):
        pd.Parameters(**(GOOD | change))


def test_zero_gravity_springs_and_dampers_are_allowed():
    p = pd.Parameters(0.0, 1.0, (1.0,), (1.0,), (0.0,), (0.0,))
    assert p.g == 0.0 and p.k == (0.0,) and p.b == (0.0,)


def test_a_number_for_k_or_b_is_the_same_for_every_joint():
    p = pd.Parameters(9.81, 1.0, (1.0, 2.0, 3.0), (1.0, 1.0, 1.0), k=2.5, b=0.5)
    assert p.k == (2.5, 2.5, 2.5) and p.b == (0.5, 0.5, 0.5)
    assert pd.Parameters(9.81, 1.0, (1.0,), (1.0,)).k == (0.0,)  # the default: no springs, no dampers


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_as_tuple_matches_the_mechanism_symbols_by_name(n):
    # Distinct values, then look each one up by the symbol's own name:
    # a swapped order would put a value under the wrong name.
    p = pd.Parameters(9.0, 8.0, tuple(1.0 + i for i in range(n)), tuple(10.0 + i for i in range(n)),
                      tuple(20.0 + i for i in range(n)), tuple(30.0 + i for i in range(n)))
    by_name = {str(s): v for s, v in zip(cart_chain(n).params, p.as_tuple())}
    assert by_name["g"] == p.g and by_name["m_a"] == p.ma
    for i in range(1, n + 1):
        assert (by_name[f"m_{i}"], by_name[f"l_{i}"], by_name[f"k_{i}"], by_name[f"b_{i}"]) == (
            p.m[i - 1], p.l[i - 1], p.k[i - 1], p.b[i - 1])
    assert len(p.as_tuple()) == len(cart_chain(n).params)


# NEW. Expected values: the constructor's own arguments (a round trip must give back
# what went in); dataclasses.astuple gives the fields g, ma, m, l, k, b in the order
# the constructor takes them, as_tuple the mechanism's flat order (checked by name above).
@given(st.integers(1, 4).flatmap(chain_params))
def test_tuple_round_trips(p):
    assert pd.Parameters(*dataclasses.astuple(p)) == p
    assert pd.Parameters.from_tuple(p.as_tuple()) == p
    assert pd.Parameters.from_tuple(p.as_tuple()).as_tuple() == p.as_tuple()


def test_paper_keywords_read_back():
    # NEW. Expected values: the keywords typed here. The old two-bar Parameters' field
    # order (k1, b1, k2, b2) differed from as_tuple's (k1, k2, b1, b2), so rebuilding
    # from the flat tuple swapped b1 and k2; with distinct values every swap shows.
    p = pd.Parameters(9.81, 1.1, m1=2.2, m2=1.7, l1=0.9, l2=0.6, k1=3.0, b1=0.4, k2=5.0, b2=0.7)
    assert (p.g, p.ma, p.m1, p.m2, p.l1, p.l2, p.k1, p.b1, p.k2, p.b2) == (
        9.81, 1.1, 2.2, 1.7, 0.9, 0.6, 3.0, 0.4, 5.0, 0.7)
    assert (p.m, p.l, p.k, p.b) == ((2.2, 1.7), (0.9, 0.6), (3.0, 5.0), (0.4, 0.7))
    assert p == pd.Parameters(9.81, 1.1, (2.2, 1.7), (0.9, 0.6), (3.0, 5.0), (0.4, 0.7))
    for rebuilt in (pd.Parameters(*dataclasses.astuple(p)), pd.Parameters.from_tuple(p.as_tuple())):
        assert (rebuilt.k1, rebuilt.b1, rebuilt.k2, rebuilt.b2) == (3.0, 0.4, 5.0, 0.7)
    # Entries not given are 0 for springs and dampers; every bar needs its mass and length.
    q = pd.Parameters(g=9.98, ma=1, m1=2, m2=2, l1=1, l2=1, k2=4.0)
    assert q.k == (0.0, 4.0) and q.b == (0.0, 0.0) and q == pd.PAPER.replace(k2=4.0)
    assert pd.PAPER.m1 == 2.0 and pd.paper_bars(3).k3 == 0.0
    with pytest.raises(AttributeError):
        pd.PAPER.m3  # noqa: B018
    with pytest.raises(ValueError, match="k3 given, but there are only 2 bars"):
        pd.Parameters(g=9.98, ma=1, m1=2, m2=2, l1=1, l2=1, k3=1.0)
    with pytest.raises(ValueError, match="give m either as a sequence or by entries"):
        pd.Parameters(9.98, 1.0, (2.0, 2.0), (1.0, 1.0), m1=2.0)


def test_replace_fields_and_entries():
    p = pd.Parameters(**GOOD)
    q = p.replace(m2=5.0, k=(0.0, 0.0, 0.0), g=1.0)
    assert q.m == (1.0, 5.0, 3.0) and q.k == (0.0, 0.0, 0.0) and q.g == 1.0
    assert p.m == (1.0, 2.0, 3.0)  # frozen: the original is unchanged
    with pytest.raises(ValueError, match=r"m2 must be a finite number in \[1e-6, 1e6\] kg"):
        p.replace(m2=0.0)
    for bad in ("m4", "x", "m0"):
        with pytest.raises(ValueError, match="unknown parameter"):
            p.replace(**{bad: 1.0})


def test_uniform_and_paper_bars():
    p = pd.paper_bars(3)
    assert p.n == 3 and p.m == (pd.PAPER.m1,) * 3 and p.l == (pd.PAPER.l1,) * 3
    assert p.g == pd.PAPER.g and p.ma == pd.PAPER.ma
    assert pd.paper_bars(2) == pd.PAPER
    with pytest.raises(ValueError, match="n \\(number of bars\\)"):
        pd.Parameters.uniform(0, g=1.0, ma=1.0, m=1.0, l=1.0)


# -- Loads ---------------------------------------------------------------------

@pytest.mark.parametrize("kw, field", [
    (dict(Fk=math.nan), "Loads.Fk"), (dict(M=(0.0, math.inf)), "Loads.M2"), (dict(M3=math.nan), "Loads.M3"),
    (dict(Me="1"), "Loads.Me"), (dict(Fex=math.inf), "Loads.Fex"), (dict(Fey=-math.inf), "Loads.Fey"),
])
def test_loads_reject_bad_values_naming_the_field(kw, field):
    with pytest.raises(ValueError, match=rf"^{field} must"):
        pd.Loads(**kw)


@pytest.mark.parametrize("n", [1, 3])
def test_loads_order_matches_the_mechanism_inputs_by_name(n):
    L = pd.Loads(Fk=1.0, M=tuple(10.0 + i for i in range(n)), Me=2.0, Fex=3.0, Fey=4.0)
    by_name = {str(s): v for s, v in zip(cart_chain(n).inputs, L.as_tuple())}
    assert by_name == {"F_k": 1.0, **{f"M_{i}": 9.0 + i for i in range(1, n + 1)},
                       "M_e": 2.0, "F_ex": 3.0, "F_ey": 4.0}
    assert L.as_tuple() == L.as_tuple(n)


def test_loads_padding_and_length_check():
    assert pd.Loads(Fk=2.0).as_tuple(3) == (2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    # Motor torques not given are zero: M = (1, 2) on three joints leaves M3 = 0.
    assert pd.Loads(M=(1.0, 2.0)).as_tuple(3) == (0.0, 1.0, 2.0, 0.0, 0.0, 0.0, 0.0)
    assert pd.Loads(M2=0.5).as_tuple(3) == (0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0)
    L = pd.Loads(M1=0.5, M3=-1.0)
    assert (L.M1, L.M2, L.M3, L.M4) == (0.5, 0.0, -1.0, 0.0) and L.M == (0.5, 0.0, -1.0)
    with pytest.raises(ValueError, match="Loads.M has 4 motor torques, but there are only 3 joints"):
        pd.Loads(M=(1.0, 2.0, 3.0, 4.0)).as_tuple(3)
    with pytest.raises(ValueError, match="needs n"):
        pd.Loads(Fk=1.0).as_tuple()
    with pytest.raises(ValueError, match="either as M=.* or as M1="):
        pd.Loads(M=(1.0,), M2=1.0)
    f = lambda t, y: 1.0
    assert not pd.Loads(M=(f,)).is_constant and pd.Loads(M=(1.0,)).is_constant


def test_loads_for_the_wrong_number_of_bars_are_refused():
    with pytest.raises(ValueError, match="only 2 joints"):
        pd.rhs(0.0, np.zeros(6), pd.PAPER, pd.Loads(M=(1.0, 2.0, 3.0)))
    with pytest.raises(ValueError, match="the 3-bar model needs 7"):
        pd.rhs(0.0, np.zeros(8), pd.paper_bars(3), (0.0,) * 6)


# -- the model for n bars ---------------------------------------------------------

@pytest.mark.parametrize("bad", [0, -1, 2.0, True, "3"])
def test_model_for_rejects_bad_n(bad):
    with pytest.raises(ValueError, match="n \\(number of bars\\)"):
        pd.model_for(bad)


def test_one_model_per_n_and_the_functions_take_it_from_params():
    # A wiring check, not a physics one: every n has one shared model, built from the
    # very equations the rest of the package derives (their correctness is checked
    # against Kane's method below and in test_derivations.py), and the module-level
    # functions pick it by params.n.
    m = pd.model_for(2)
    assert m is pd.model_for(2) and m.n == 2 and m.d == 3 and pd.model_for(3).n == 3
    assert m.state_names == tuple(pd.state_names(2)) == ("x", "gamma1", "gamma2", "xdot", "gamma1dot", "gamma2dot")
    assert m.input_names == ("Fk", "M1", "M2", "Me", "Fex", "Fey")
    y = np.array([0.1, 0.5, 2.0, 0.3, -1.0, 0.4, 0.2, 0.1])
    p3 = pd.paper_bars(3)
    assert np.array_equal(pd.rhs(0.0, y, p3), pd.model_for(3).rhs(0.0, y, p3))
    np.testing.assert_array_equal(pd.upright(3, x=1.0), [1.0, math.pi, math.pi, math.pi, 0, 0, 0, 0])
    np.testing.assert_array_equal(pd.hanging(1), np.zeros(4))
    np.testing.assert_array_equal(pd.model_for(3).upright(), pd.upright(3))


@settings(max_examples=30)
@given(chain_params(2), chain_loads(2))
def test_paper_keywords_give_the_same_parameters_and_loads_as_sequences(cp, cl):
    # The two ways of writing the paper's parameters and loads are one object (so one model),
    # with the values in the mechanism's order either way.
    P = pd.Parameters(cp.g, cp.ma, m1=cp.m[0], m2=cp.m[1], l1=cp.l[0], l2=cp.l[1], k1=cp.k[0], b1=cp.b[0],
                      k2=cp.k[1], b2=cp.b[1])
    L = pd.Loads(cl.Fk, M1=cl.M[0], M2=cl.M[1], Me=cl.Me, Fex=cl.Fex, Fey=cl.Fey)
    assert P == cp and L == cl
    assert P.as_tuple() == (cp.g, cp.ma, *cp.m, *cp.l, *cp.k, *cp.b)
    assert L.as_tuple(2) == (cl.Fk, *cl.M, cl.Me, cl.Fex, cl.Fey)


def test_params_for_the_wrong_n_are_refused():
    with pytest.raises(ValueError, match="params describe 2 bars, this model has n = 3"):
        pd.model_for(3).rhs(0.0, np.zeros(8), pd.paper_bars(2))
    with pytest.raises(ValueError, match=r"y must have shape \(8,\)"):
        pd.rhs(0.0, np.zeros(6), pd.paper_bars(3))


@pytest.mark.parametrize("n", [1, 2, pytest.param(3, marks=pytest.mark.slow)])
def test_gibbs_appell_equals_kane_symbolically(n):
    M, f = equations_of_motion(n)
    Mk, fk = kane_equations(n)
    assert (M - Mk).applyfunc(sm.expand).is_zero_matrix
    assert (f - fk).applyfunc(sm.expand).is_zero_matrix


@pytest.fixture(scope="module")
def kane_n4():
    """Kane's M and f of four bars, lambdified (derived once for the module)."""
    n = 4
    mech = cart_chain(n)
    Mk, fk = kane_equations(n)
    q = sm.symbols(f"q0:{n + 1}")
    u = sm.symbols(f"u0:{n + 1}")
    plain = dict(zip(mech.qd, u)) | dict(zip(mech.q, q))
    args = [*q, *u, *mech.inputs, *mech.params]
    return sm.lambdify(args, Mk.xreplace(plain)), sm.lambdify(args, fk.xreplace(plain))


@pytest.mark.slow
def test_generated_n4_model_equals_kane_numerically(kane_n4, rng):
    n = 4
    M_ref, f_ref = kane_n4
    model = pd.model_for(n)
    for _ in range(10):
        y = np.concatenate([rng.uniform(-2, 2, 1), rng.uniform(-7, 7, n), rng.uniform(-4, 4, n + 1)])
        p = pd.Parameters(rng.uniform(0, 12), rng.uniform(0.2, 3), rng.uniform(0.2, 3, n),
                          rng.uniform(0.2, 3, n), rng.uniform(0, 30, n), rng.uniform(0, 3, n))
        L = pd.Loads(*rng.uniform(-10, 10, 1), rng.uniform(-10, 10, n), *rng.uniform(-10, 10, 3))
        a = [*y, *L.as_tuple(), *p.as_tuple()]
        Mr, fr = np.array(M_ref(*a), dtype=float), np.array(f_ref(*a), dtype=float).ravel()
        np.testing.assert_allclose(model.mass_matrix(y[:n + 1], p), Mr, rtol=1e-12, atol=1e-12 * abs(Mr).max())
        np.testing.assert_allclose(model.forcing(0.0, y, p, L), fr, rtol=1e-11, atol=1e-11 * abs(fr).max())
        np.testing.assert_allclose(pd.mass_matrix(y[:n + 1], p), Mr, rtol=1e-12, atol=1e-12 * abs(Mr).max())


def test_n1_is_the_textbook_cart_pole_symbolically():
    mech = cart_chain(1)
    s = mech.symbols
    M, f = equations_of_motion(1)
    # The textbook has only the cart force and gravity: no joint spring, damper or other load.
    only_Fk = {s["k"][0]: 0, s["b"][0]: 0, s["M"][0]: 0, s["Me"]: 0, s["Fex"]: 0, s["Fey"]: 0}
    acc = M.LUsolve(f).xreplace(only_Fk)
    ref = textbook_cart_pole_accelerations(mech.q[1], mech.qd[1], s["Fk"], s["g"], s["ma"], s["m"][0],
                                           s["l"][0], lib=sm)
    assert all(sm.simplify(a - r) == 0 for a, r in zip(acc, ref))


@given(chain_states(1), chain_params(1, springs=False), load)
def test_n1_rhs_equals_textbook_numerically(y, p, F):
    got = pd.rhs(0.0, y, p, pd.Loads(Fk=F))
    np.testing.assert_allclose(got, textbook_cart_pole_rhs(0.0, y, p, F), rtol=1e-12, atol=1e-10)


def test_textbook_rhs_checks_its_arguments():
    with pytest.raises(ValueError, match="one bar"):
        textbook_cart_pole_rhs(0.0, np.zeros(4), pd.paper_bars(2))
    with pytest.raises(ValueError, match="k1 and b1 must be 0"):
        textbook_cart_pole_rhs(0.0, np.zeros(4), pd.paper_bars(1).replace(b1=0.1))
    with pytest.raises(ValueError, match="shape"):
        textbook_cart_pole_rhs(0.0, np.zeros(6), pd.paper_bars(1))


@pytest.mark.slow
def test_a_vanishing_last_bar_leaves_the_shorter_chain():
    # Bar 3 with no mass, no length and a free, unpowered joint exerts nothing on
    # the first three rows; Me acts on the last bar, so it is off in both.
    M3, f3 = equations_of_motion(3)
    M2, f2 = equations_of_motion(2)
    s3, s2 = cart_chain(3).symbols, cart_chain(2).symbols
    gone = {s3["m"][2]: 0, s3["l"][2]: 0, s3["k"][2]: 0, s3["b"][2]: 0, s3["M"][2]: 0, s3["Me"]: 0}
    assert (M3[:3, :3].xreplace(gone) - M2).applyfunc(sm.expand).is_zero_matrix
    assert (f3[:3, :].xreplace(gone) - f2.xreplace({s2["Me"]: 0})).applyfunc(sm.expand).is_zero_matrix


@pytest.mark.parametrize("n", [1, 3, 4])
def test_energy_balance_with_every_load(n):
    # dE/dt = P_loads - P_dampers (work-energy theorem), integrated along a motion.
    from scipy.integrate import quad

    p = pd.Parameters(9.81, 1.0, [1.0 + 0.2 * i for i in range(n)], [0.5 + 0.1 * i for i in range(n)],
                      [5.0 * (i + 1) for i in range(n)], [0.3] * n)
    L = pd.Loads(Fk=1.5, M=[(-1) ** i * 0.8 for i in range(n)], Me=0.4, Fex=-1.0, Fey=2.0)
    y0 = pd.hanging(n)
    y0[1:n + 1] = np.linspace(0.5, 1.5, n)
    sol = pd.simulate(y0, (0.0, 2.0), p, L, dense_output=True)
    net = lambda t: np.subtract(*pd.power(t, sol.sol(t), p, L))
    work, _ = quad(net, 0.0, 2.0, limit=400, epsabs=1e-11)
    dE = pd.energy(sol.y[:, -1], p) - pd.energy(y0, p)
    assert abs(dE - work) < 1e-7 * max(1.0, abs(dE))


def _upright_linearisation(p):
    """A, B about the upright chain at rest from the textbook formulas for uniform bars.

    Mass matrix (q = [x, gamma_1..gamma_n], all gamma = pi, every cos(gj - gk) = 1):
    ``M_xx = ma + sum m``, ``M_xj = -l_j (m_j/2 + sum_{i>j} m_i)``,
    ``M_jj = l_j^2 (m_j/3 + sum_{i>j} m_i)``, ``M_jk = l_j l_k (m_k/2 + sum_{i>k} m_i)`` (j < k).
    Gravity and springs: Hessian of ``V`` is ``-g l_j (m_j/2 + sum_{i>j} m_i)`` on the diagonal
    plus the joint springs ``k_j (g_j - g_{j-1})^2/2``; damping ``b_j (gd_j - gd_{j-1})``.
    """
    n, m, l = p.n, np.array(p.m), np.array(p.l)
    beyond = lambda j: m[j + 1:].sum()
    d = n + 1
    M = np.zeros((d, d))
    M[0, 0] = p.ma + m.sum()
    for j in range(n):
        M[0, j + 1] = M[j + 1, 0] = -l[j] * (m[j] / 2 + beyond(j))
        M[j + 1, j + 1] = l[j] ** 2 * (m[j] / 3 + beyond(j))
        for k in range(j + 1, n):
            M[j + 1, k + 1] = M[k + 1, j + 1] = l[j] * l[k] * (m[k] / 2 + beyond(k))
    K = np.zeros((d, d))
    Cd = np.zeros((d, d))
    for j in range(n):
        K[j + 1, j + 1] -= p.g * l[j] * (m[j] / 2 + beyond(j))
    for j in range(n):  # joint j+1 couples gamma_j (or the cart's fixed angle) and gamma_{j+1}
        e = np.zeros(d)
        e[j + 1] = 1.0
        if j > 0:
            e[j] = -1.0
        K += p.k[j] * np.outer(e, e)
        Cd += p.b[j] * np.outer(e, e)
    A = np.zeros((2 * d, 2 * d))
    A[:d, d:] = np.eye(d)
    A[d:, :d] = -np.linalg.solve(M, K)
    A[d:, d:] = -np.linalg.solve(M, Cd)
    B = np.zeros((2 * d, 1))
    B[d:, 0] = np.linalg.solve(M, np.eye(d)[0])
    return A, B


@settings(max_examples=15)
@given(st.integers(1, 4).flatmap(lambda n: chain_params(n)))
def test_upright_linearisation_equals_the_hand_derivation(p):
    # Joint 1's spring is relaxed at gamma_1 = 0, so it would push the upright chain:
    # only without it is upright an equilibrium, which the hand derivation assumes.
    p = p.replace(k1=0.0)
    A, B = pd.linearize(pd.upright(p.n, x=0.3), p)
    A0, B0 = _upright_linearisation(p)
    np.testing.assert_allclose(A, A0, rtol=1e-10, atol=1e-10 * abs(A0).max())
    np.testing.assert_allclose(B, B0, rtol=1e-10, atol=1e-12)
    # The model's own method is the same call.
    A1, B1 = pd.model_for(p.n).linearize(pd.upright(p.n), p)
    np.testing.assert_array_equal(A1, A) and np.testing.assert_array_equal(B1, B)


# -- three bars through the public functions (NEW) --------------------------------

P3 = pd.paper_bars(3)


def test_three_bars_simulate_and_linearize_shapes_and_the_hand_derivation():
    # Expected values: the state has 2 (n + 1) = 8 entries; A and B are the hand
    # derivation of the upright chain of uniform bars (_upright_linearisation above).
    y0 = pd.upright(3) + np.array([0.0, 0.01, -0.02, 0.03, 0, 0, 0, 0])
    sol = pd.simulate(y0, (0.0, 0.5), P3, t_eval=[0.0, 0.25, 0.5])
    assert sol.y.shape == (8, 3) and np.array_equal(sol.y[:, 0], y0)
    assert pd.rhs(0.0, y0, P3).shape == (8,) and pd.mass_matrix(y0[:4], P3).shape == (4, 4)
    assert pd.linearize(params=P3)[0].shape == (8, 8)  # y_eq by default: upright(3)
    A, B = pd.linearize(pd.upright(3, x=1.0), P3)
    assert A.shape == (8, 8) and B.shape == (8, 1)
    A0, B0 = _upright_linearisation(P3)
    np.testing.assert_allclose(A, A0, rtol=1e-10, atol=1e-10 * abs(A0).max())
    np.testing.assert_allclose(B, B0, rtol=1e-10, atol=1e-12)
    _, B_all = pd.linearize(pd.upright(3), P3, inputs=("Fk", "M1", "M2", "M3", "Me", "Fex", "Fey"))
    assert B_all.shape == (8, 7)
    # A motor column: M3 acts -M3 on bar 3 (and +M3 on bar 2), so its column is -M^-1 e_3 + M^-1 e_2.
    M = pd.mass_matrix(pd.upright(3)[:4], P3)
    np.testing.assert_allclose(B_all[4:, 3], np.linalg.solve(M, [0.0, 0.0, 1.0, -1.0]), rtol=1e-12, atol=1e-12)


@settings(max_examples=40)
@given(chain_states(3), st.tuples(*[st.floats(-5, 5)] * 4).map(np.array))
def test_three_bars_inverse_dynamics_then_forward_accelerations(y, qdd):
    # Oracle: the forward model. The loads inverse_dynamics returns, applied, must give qdd back.
    p = P3.replace(k=(3.0, 2.0, 1.0), b=(0.5, 0.3, 0.1))
    tau = pd.inverse_dynamics(y[:4], y[4:], qdd, p)
    assert tau.shape == (4,)
    acc = pd.accelerations(0.0, y, p, pd.Loads(Fk=tau[0], M=tau[1:]))
    np.testing.assert_allclose(acc, qdd, rtol=1e-9, atol=1e-9)


def test_three_bars_inverse_dynamics_batch(rng):
    p = P3.replace(k=(3.0, 2.0, 1.0), b=(0.5, 0.3, 0.1))
    y = np.vstack([rng.uniform(-2, 2, (1, 5)), rng.uniform(-7, 7, (3, 5)), rng.uniform(-4, 4, (4, 5))])
    qdd = rng.uniform(-5, 5, (4, 5))
    tau = pd.inverse_dynamics(y[:4], y[4:], qdd, p)
    assert tau.shape == (4, 5)
    for k in range(5):
        np.testing.assert_allclose(tau[:, k], pd.inverse_dynamics(y[:4, k], y[4:, k], qdd[:, k], p), rtol=1e-12)
        acc = pd.accelerations(0.0, y[:, k], p, pd.Loads(Fk=tau[0, k], M=tau[1:, k]))
        np.testing.assert_allclose(acc, qdd[:, k], rtol=1e-9, atol=1e-9)


def test_three_bars_free_motion_conserves_energy():
    # NEW. Oracle: conservation of energy (no dampers, no loads: E is a constant of
    # motion). The default tolerances (rtol = atol = 1e-10) keep the drift of the
    # two-bar chain near 1e-9 of its energy (pendulum.simulation); 1e-8 leaves room.
    y0 = pd.hanging(3)
    y0[1:4] = (2.0, 1.0, -0.5)
    sol = pd.simulate(y0, (0.0, 10.0), P3)
    E = pd.energy(sol.y, P3)
    E_rest = pd.energy(pd.hanging(3), P3)  # relative to the energy above rest, not to the rail's height
    assert np.max(np.abs(E - E[0])) / (E[0] - E_rest) < 1e-8


# -- pendulum.plant, the python-control system (NEW) --------------------------------

@pytest.mark.parametrize("params", [pd.PAPER.replace(b1=0.2, k2=3.0), P3], ids=["two bars", "three bars"])
def test_plant_response_is_the_simulation_with_the_same_force(params):
    # Oracle: pd.simulate with the force as a callable load. input_output_response
    # holds the input as sampled at the times T and interpolates it linearly between
    # them: with steps of 1e-3 s the interpolation misses sin(2t) by at most
    # (1e-3)^2 / 8 * 4 = 5e-7 N, whose effect on the state over 2 s is below 1e-7
    # (measured: 6e-8 for two bars, 2e-7 for three).
    import control

    n = params.n
    plant = pd.plant(params, inputs=("Fk",))
    assert plant.nstates == 2 * (n + 1) and plant.ninputs == 1 and plant.noutputs == 2 * (n + 1)
    assert list(plant.state_labels) == pd.state_names(n) and list(plant.input_labels) == ["Fk"]
    y0 = pd.hanging(n)
    y0[1:n + 1] = np.linspace(0.3, -0.2, n)
    T = np.linspace(0.0, 2.0, 2001)
    resp = control.input_output_response(plant, T, np.sin(2 * T), y0, solve_ivp_method="DOP853",
                                         solve_ivp_kwargs=dict(rtol=1e-11, atol=1e-11))
    sol = pd.simulate(y0, (0.0, 2.0), params, pd.Loads(Fk=lambda t, y: math.sin(2 * t)), t_eval=[2.0])
    np.testing.assert_allclose(resp.states[:, -1], sol.y[:, -1], rtol=0, atol=1e-6)
    np.testing.assert_allclose(resp.outputs[:, -1], resp.states[:, -1])  # the outputs are the state


def test_plant_other_inputs_and_held_loads():
    # An input named in inputs replaces its entry of loads; the others are held.
    import control

    params = pd.PAPER.replace(k1=2.0, b2=0.1)
    plant = pd.plant(params, inputs=("M2", "Fey"), loads=pd.Loads(Fk=1.0, M2=99.0, Fex=-0.5))
    assert list(plant.input_labels) == ["M2", "Fey"]
    y = np.array([0.1, 0.4, -0.3, 0.2, 0.5, -0.1])
    np.testing.assert_allclose(plant.dynamics(0.0, y, [0.7, 2.0]),
                               pd.rhs(0.0, y, params, pd.Loads(Fk=1.0, M2=0.7, Fex=-0.5, Fey=2.0)), rtol=1e-14)
    with pytest.raises(ValueError, match="inputs must be names among"):
        pd.plant(params, inputs=("F",))
    assert isinstance(plant, control.NonlinearIOSystem)


@pytest.mark.parametrize("params, y_eq", [(pd.PAPER, pd.upright(2, x=1.0)), (pd.PAPER, pd.hanging(2)),
                                          (P3.replace(b=(0.1, 0.2, 0.3)), pd.upright(3))],
                         ids=["two bars upright", "two bars hanging", "three bars upright, damped"])
def test_control_linearize_of_the_plant_is_pd_linearize(params, y_eq):
    # Oracle: python-control's own linearisation of the plant, forward differences with
    # eps = 1e-6 (control.nlsys.NonlinearIOSystem.linearize): an error of about
    # eps |d2f| ~ 1e-5 at most against the symbolic Jacobians of pd.linearize (measured: 1e-8).
    import control

    inputs = ("Fk", "M1")
    lin = control.linearize(pd.plant(params, inputs=inputs), y_eq, [0.0, 0.0])
    A, B = pd.linearize(y_eq, params, inputs=inputs)
    np.testing.assert_allclose(lin.A, A, rtol=1e-5, atol=1e-5 * max(1.0, abs(A).max()))
    np.testing.assert_allclose(lin.B, B, rtol=1e-5, atol=1e-5 * max(1.0, abs(B).max()))
    np.testing.assert_allclose(lin.C, np.eye(len(y_eq)), atol=1e-8)  # the outputs are the state


# -- cost of the method ----------------------------------------------------------

@pytest.mark.slow
def test_expression_size_grows_and_the_tree_count_is_cubic():
    sizes = [expression_size(n) for n in range(1, 6)]
    before = [b for b, _ in sizes]
    after = [a for _, a in sizes]
    assert all(x < y for x, y in zip(before, before[1:])) and all(x < y for x, y in zip(after, after[1:]))
    assert all(a < b for b, a in sizes)  # cse never adds operations
    # O(n^2) entries of M and rows x terms of f, each with O(n) expanded terms: a cubic in n,
    # so its third differences are constant (two of them from five points).
    third = np.diff(before, 3)
    assert third[0] == third[1] > 0
