"""The n-bar chain factory (pendulum.chain) against independent references.

References: sympy.physics.mechanics.KanesMethod (symbolic for n <= 3, numerical
for n = 4), the textbook cart-pole (Barto et al. 1983 / Florian 2007) for
n = 1, the package's own n = 2 model (which the factory must reproduce),
energy balance, and the hand-derived linearisation of an upright chain of
uniform bars.
"""
import math

import numpy as np
import pytest
import sympy as sm
from hypothesis import given, settings
from hypothesis import strategies as st

import pendulum as pd
from pendulum.chain import (ChainLoads, ChainParameters, chain_model, expression_size, measure_cost,
                            paper_bars, textbook_cart_pole_accelerations, textbook_cart_pole_rhs)
from pendulum.symbolic.crosscheck import kane_equations
from pendulum.symbolic.gibbs_appell import equations_of_motion
from pendulum.symbolic.mechanism import cart_chain

positive = st.floats(0.2, 3.0)


def chain_params(n, springs=True):
    zero = st.just(0.0)
    seq = lambda s: st.tuples(*[s] * n)
    return st.builds(ChainParameters, g=st.floats(0, 12), ma=positive, m=seq(positive), l=seq(positive),
                     k=seq(st.floats(0, 30) if springs else zero), b=seq(st.floats(0, 3) if springs else zero))


def chain_states(n):
    angles = st.floats(-2 * math.pi, 2 * math.pi)
    speeds = st.floats(-4, 4)
    return st.tuples(st.floats(-2, 2), *[angles] * n, *[speeds] * (n + 1)).map(np.array)


load = st.floats(-10, 10)


def chain_loads(n):
    return st.builds(ChainLoads, Fk=load, M=st.tuples(*[load] * n), Me=load, Fex=load, Fey=load)


# -- ChainParameters -----------------------------------------------------------

GOOD = dict(g=9.81, ma=1.0, m=(1.0, 2.0, 3.0), l=(0.5, 0.6, 0.7), k=(1.0, 2.0, 3.0), b=(0.1, 0.2, 0.3))


@pytest.mark.parametrize("change, field", [
    (dict(g=-0.1), "g"), (dict(g=math.inf), "g"), (dict(ma=0.0), "ma"), (dict(ma=math.nan), "ma"),
    (dict(m=(1.0, 0.0, 1.0)), "m2"), (dict(m=(1.0, 1.0, -2.0)), "m3"), (dict(l=(0.0, 1.0, 1.0)), "l1"),
    (dict(l=(1.0, math.inf, 1.0)), "l2"), (dict(k=(0.0, -1.0, 0.0)), "k2"), (dict(b=(0.0, 0.0, -1e-9)), "b3"),
    (dict(b=(math.nan, 0.0, 0.0)), "b1"), (dict(m=(1.0, True, 1.0)), "m2"), (dict(g="9.81"), "g"),
])
def test_parameters_reject_bad_values_naming_the_field(change, field):
    with pytest.raises(ValueError, match=rf"^{field} must"):
        ChainParameters(**(GOOD | change))


@pytest.mark.parametrize("change, message", [
    (dict(l=(1.0, 1.0)), "l must have one value per bar"), (dict(k=(0.0,)), "k must have one value per bar"),
    (dict(m=()), "m must hold at least one"), (dict(m=2.0), "m must be a sequence"),
    (dict(l="abc"), "l must be a sequence"),
])
def test_parameters_reject_bad_shapes(change, message):
    with pytest.raises(ValueError, match=message):
        ChainParameters(**(GOOD | change))


def test_zero_gravity_springs_and_dampers_are_allowed():
    p = ChainParameters(0.0, 1.0, (1.0,), (1.0,), (0.0,), (0.0,))
    assert p.g == 0.0 and p.k == (0.0,) and p.b == (0.0,)


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_as_tuple_matches_the_mechanism_symbols_by_name(n):
    # Distinct values, then look each one up by the symbol's own name:
    # a swapped order would put a value under the wrong name.
    p = ChainParameters(9.0, 8.0, tuple(1.0 + i for i in range(n)), tuple(10.0 + i for i in range(n)),
                        tuple(20.0 + i for i in range(n)), tuple(30.0 + i for i in range(n)))
    by_name = {str(s): v for s, v in zip(cart_chain(n).params, p.as_tuple())}
    assert by_name["g"] == p.g and by_name["m_a"] == p.ma
    for i in range(1, n + 1):
        assert (by_name[f"m_{i}"], by_name[f"l_{i}"], by_name[f"k_{i}"], by_name[f"b_{i}"]) == (
            p.m[i - 1], p.l[i - 1], p.k[i - 1], p.b[i - 1])
    assert len(p.as_tuple()) == len(cart_chain(n).params)


def test_from_parameters_keeps_the_paper_order():
    P = pd.Parameters(9.81, 1.1, 2.2, 3.3, 0.4, 0.5, k1=6.0, b1=0.7, k2=8.0, b2=0.9)
    assert ChainParameters.from_parameters(P).as_tuple() == P.as_tuple()


def test_replace_fields_and_entries():
    p = ChainParameters(**GOOD)
    q = p.replace(m2=5.0, k=(0.0, 0.0, 0.0), g=1.0)
    assert q.m == (1.0, 5.0, 3.0) and q.k == (0.0, 0.0, 0.0) and q.g == 1.0
    assert p.m == (1.0, 2.0, 3.0)  # frozen: the original is unchanged
    with pytest.raises(ValueError, match=r"m2 must be a finite number in \[1e-6, 1e6\] kg"):
        p.replace(m2=0.0)
    for bad in ("m4", "x", "m0"):
        with pytest.raises(ValueError, match="unknown parameter"):
            p.replace(**{bad: 1.0})


def test_uniform_and_paper_bars():
    p = paper_bars(3)
    assert p.n == 3 and p.m == (pd.PAPER.m1,) * 3 and p.l == (pd.PAPER.l1,) * 3
    assert p.g == pd.PAPER.g and p.ma == pd.PAPER.ma
    with pytest.raises(ValueError, match="n \\(number of bars\\)"):
        ChainParameters.uniform(0, g=1.0, ma=1.0, m=1.0, l=1.0)


# -- ChainLoads ----------------------------------------------------------------

@pytest.mark.parametrize("kw, field", [
    (dict(Fk=math.nan), "ChainLoads.Fk"), (dict(M=(0.0, math.inf)), "ChainLoads.M2"),
    (dict(Me="1"), "ChainLoads.Me"), (dict(Fex=math.inf), "ChainLoads.Fex"), (dict(Fey=-math.inf), "ChainLoads.Fey"),
])
def test_loads_reject_bad_values_naming_the_field(kw, field):
    with pytest.raises(ValueError, match=rf"^{field} must"):
        ChainLoads(**kw)


@pytest.mark.parametrize("n", [1, 3])
def test_loads_order_matches_the_mechanism_inputs_by_name(n):
    L = ChainLoads(Fk=1.0, M=tuple(10.0 + i for i in range(n)), Me=2.0, Fex=3.0, Fey=4.0)
    by_name = {str(s): v for s, v in zip(cart_chain(n).inputs, L.as_tuple())}
    assert by_name == {"F_k": 1.0, **{f"M_{i}": 9.0 + i for i in range(1, n + 1)},
                       "M_e": 2.0, "F_ex": 3.0, "F_ey": 4.0}


def test_loads_padding_and_length_check():
    assert ChainLoads(Fk=2.0).for_bars(3).as_tuple() == (2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="ChainLoads.M must have 0 or 3 entries"):
        ChainLoads(M=(1.0, 2.0)).for_bars(3)
    f = lambda t, y: 1.0
    assert not ChainLoads(M=(f,)).is_constant and ChainLoads(M=(1.0,)).is_constant


# -- the factory -----------------------------------------------------------------

@pytest.mark.parametrize("bad", [0, -1, 2.0, True, "3"])
def test_chain_model_rejects_bad_n(bad):
    with pytest.raises(ValueError, match="n \\(number of bars\\)"):
        chain_model(bad)


def test_n2_is_the_package_model_symbolically_and_numerically():
    # A wiring check, not a physics one: chain_model(2) must hand out the very
    # equations and generated model the rest of the package uses (chain.py's
    # promise). Their correctness is checked against Kane's method below and in
    # test_derivations.py; the parameter and load packing by the next test.
    m = chain_model(2)
    M, f = m.equations
    M0, f0 = equations_of_motion(2)
    assert (M - M0).is_zero_matrix and (f - f0).is_zero_matrix
    assert m.numerical is pd.numerical_model(2)


@settings(max_examples=30)
@given(chain_states(2), chain_params(2), chain_loads(2))
def test_n2_chain_rhs_equals_pd_rhs(y, cp, cl):
    P = pd.Parameters(cp.g, cp.ma, cp.m[0], cp.m[1], cp.l[0], cp.l[1], k1=cp.k[0], b1=cp.b[0], k2=cp.k[1], b2=cp.b[1])
    L = pd.Loads(cl.Fk, cl.M[0], cl.M[1], cl.Me, cl.Fex, cl.Fey)
    np.testing.assert_array_equal(chain_model(2).rhs(0.0, y, cp, cl), pd.rhs(0.0, y, P, L))


def test_params_for_the_wrong_n_are_refused():
    with pytest.raises(ValueError, match="params describe 2 bars, this model has n = 3"):
        chain_model(3).rhs(0.0, np.zeros(8), paper_bars(2))


@pytest.mark.parametrize("n", [1, 2, 3])
def test_gibbs_appell_equals_kane_symbolically(n):
    M, f = equations_of_motion(n)
    Mk, fk = kane_equations(n)
    assert (M - Mk).applyfunc(sm.expand).is_zero_matrix
    assert (f - fk).applyfunc(sm.expand).is_zero_matrix


def test_generated_n4_model_equals_kane_numerically(rng):
    n = 4
    mech = cart_chain(n)
    Mk, fk = kane_equations(n)
    q = sm.symbols(f"q0:{n + 1}")
    u = sm.symbols(f"u0:{n + 1}")
    plain = dict(zip(mech.qd, u)) | dict(zip(mech.q, q))
    args = [*q, *u, *mech.inputs, *mech.params]
    M_ref = sm.lambdify(args, Mk.xreplace(plain))
    f_ref = sm.lambdify(args, fk.xreplace(plain))
    model = chain_model(n)
    for _ in range(10):
        y = np.concatenate([rng.uniform(-2, 2, 1), rng.uniform(-7, 7, n), rng.uniform(-4, 4, n + 1)])
        p = ChainParameters(rng.uniform(0, 12), rng.uniform(0.2, 3), rng.uniform(0.2, 3, n),
                            rng.uniform(0.2, 3, n), rng.uniform(0, 30, n), rng.uniform(0, 3, n))
        L = ChainLoads(*rng.uniform(-10, 10, 1), rng.uniform(-10, 10, n), *rng.uniform(-10, 10, 3))
        a = [*y, *L.as_tuple(), *p.as_tuple()]
        Mr, fr = np.array(M_ref(*a), dtype=float), np.array(f_ref(*a), dtype=float).ravel()
        np.testing.assert_allclose(model.mass_matrix(y[:n + 1], p), Mr, rtol=1e-12, atol=1e-12 * abs(Mr).max())
        np.testing.assert_allclose(model.forcing(0.0, y, p, L), fr, rtol=1e-11, atol=1e-11 * abs(fr).max())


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
    got = chain_model(1).rhs(0.0, y, p, ChainLoads(Fk=F))
    np.testing.assert_allclose(got, textbook_cart_pole_rhs(0.0, y, p, F), rtol=1e-12, atol=1e-10)


def test_textbook_rhs_checks_its_arguments():
    with pytest.raises(ValueError, match="one bar"):
        textbook_cart_pole_rhs(0.0, np.zeros(4), paper_bars(2))
    with pytest.raises(ValueError, match="k1 and b1 must be 0"):
        textbook_cart_pole_rhs(0.0, np.zeros(4), paper_bars(1).replace(b1=0.1))
    with pytest.raises(ValueError, match="shape"):
        textbook_cart_pole_rhs(0.0, np.zeros(6), paper_bars(1))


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

    model = chain_model(n)
    p = ChainParameters(9.81, 1.0, [1.0 + 0.2 * i for i in range(n)], [0.5 + 0.1 * i for i in range(n)],
                        [5.0 * (i + 1) for i in range(n)], [0.3] * n)
    L = ChainLoads(Fk=1.5, M=[(-1) ** i * 0.8 for i in range(n)], Me=0.4, Fex=-1.0, Fey=2.0)
    y0 = model.hanging()
    y0[1:n + 1] = np.linspace(0.5, 1.5, n)
    sol = model.simulate(y0, (0.0, 2.0), p, L, dense_output=True)
    net = lambda t: np.subtract(*model.power(t, sol.sol(t), p, L))
    work, _ = quad(net, 0.0, 2.0, limit=400, epsabs=1e-11)
    dE = model.energy(sol.y[:, -1], p) - model.energy(y0, p)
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
    model = chain_model(p.n)
    A, B = model.linearize(p, model.upright(x=0.3))
    A0, B0 = _upright_linearisation(p)
    np.testing.assert_allclose(A, A0, rtol=1e-10, atol=1e-10 * abs(A0).max())
    np.testing.assert_allclose(B, B0, rtol=1e-10, atol=1e-12)


# -- cost of the method ----------------------------------------------------------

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


def test_measure_cost_times_from_scratch_and_leaves_the_caches_alone():
    M_before = equations_of_motion(1)
    r = measure_cost(1, rhs_calls=10, repeats=1)
    assert equations_of_motion(1) is M_before  # cached result untouched
    assert (r["ops_before"], r["ops_after"]) == expression_size(1)
    assert r["codegen_s"] is None and r["derivation_s"] == r["mechanism_s"] + r["equations_s"]
    with pytest.raises(ValueError, match="rhs_calls and repeats"):
        measure_cost(1, rhs_calls=0)
