"""Every erratum is real: the paper's printed text (pendulum.symbolic.paper) against the derived model.

Each test would fail if the erratum it checks were not real; the expected
values come from the paper's print, hand algebra or physical laws, stated in
comments, never from the package's own output.
"""
import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sm
from hypothesis import given
from hypothesis import strategies as st

import pendulum as pd
from pendulum.symbolic import paper as P
from pendulum.analysis.printed_loads import paper_eq21_loads
from pendulum.symbolic.paper import ERRATA, erratum, errata_table
from pendulum.symbolic.gibbs_appell import equations_of_motion, generalized_active_forces, partial_velocities
from pendulum.viz.tables import errata_markdown, markdown_table, vector_latex

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"
KEYS = {row.key for row in ERRATA}


def test_rows_are_complete_and_keys_unique():
    assert len(KEYS) == len(ERRATA)
    for row in ERRATA:
        for field in ("key", "equation", "printed", "derived", "consequence"):
            assert getattr(row, field).strip(), (row.key, field)
    assert erratum("g").equation == "Table 1"
    with pytest.raises(ValueError, match="no erratum"):
        erratum("no-such-row")
    assert [r["equation"] for r in errata_table()] == [r.equation for r in ERRATA]


def test_latex_texts_are_well_formed():
    # The notebooks' table renders the LaTeX texts: every $ is paired, no bare "|" (it would end a table
    # cell), and the same numbers as the plain texts (the plain and LaTeX versions say one thing).
    import re

    for row in ERRATA:
        for field in ("printed", "derived", "consequence"):
            tex, plain = getattr(row, field + "_tex"), getattr(row, field)
            assert tex.strip() and tex.count("$") % 2 == 0 and "|" not in tex, (row.key, field)
            numbers = lambda text: sorted(re.findall(r"\d+\.\d+", text))
            assert numbers(tex) == numbers(plain), (row.key, field)
    table = errata_markdown(ERRATA)
    assert "gamma_dot" not in table and r"$\dot\gamma\,\frac{l}{2}\cos\gamma$" in table


def test_each_row_names_the_notebook_that_demonstrates_it():
    for row in ERRATA:
        if not row.shown_in:
            continue
        first = row.shown_in.split()[0]
        assert (NOTEBOOKS / f"{first}.ipynb").exists(), (row.key, row.shown_in)


# -- the printed equations, one by one ----------------------------------------

@pytest.mark.parametrize("eq", P.EQUATIONS, ids=lambda e: f"{e.label}-{e.quantity}")
def test_printed_equation_agrees_unless_an_erratum_says_otherwise(eq):
    derived = P.derived(eq.quantity)
    if eq.errata:
        assert set(eq.errata) <= KEYS
        assert not P.agrees(eq.printed, derived)
        assert P.agrees(eq.corrected, derived)
    else:
        assert eq.corrected is None
        assert P.agrees(eq.printed, derived)


def test_every_equation_erratum_is_used_by_a_printed_equation():
    # Rows about printed expressions must be backed by a typed expression.
    used = {key for eq in P.EQUATIONS for key in eq.errata}
    about_expressions = {"eq12-angular-acceleration", "eq13-l2-for-l1", "eq13-parentheses",
                         "eq16-inertia-vector", "eq17-18-angular-acceleration",
                         "eq19-cart-reaction", "eq21-tip-moment-arm"}
    assert about_expressions <= used


@pytest.mark.parametrize("row", [r[0] for r in P.TABLE2_ROWS])
def test_table2_entries_agree(row):
    # The paper's Table 2 is right entry by entry.
    for printed, derived in zip(P.TABLE2[row], P.derived_table2()[row], strict=True):
        assert P.agrees(printed, derived)


def test_table2_would_catch_a_wrong_entry():
    wrong = P.l1 * sm.cos(P.gamma1) * P.N.x + P.l1 * sm.sin(P.gamma1) * P.N.y  # l1 where l1/2 belongs
    assert not P.agrees(wrong, P.derived_table2()["v_CM1"][1])


# -- Table 1: g ------------------------------------------------------------

def _normal_gravity(latitude_deg):
    # WGS 84 Somigliana formula for gravity on the ellipsoid (independent of the package).
    s2 = math.sin(math.radians(latitude_deg)) ** 2
    return 9.7803253359 * (1 + 0.00193185265241 * s2) / math.sqrt(1 - 0.00669437999013 * s2)


def test_g_is_not_a_value_of_gravity_on_earth():
    assert pd.PAPER.g == 9.98  # Table 1 as printed
    g_equator, g_pole = _normal_gravity(0), _normal_gravity(90)
    assert 9.780 < g_equator < 9.781 and 9.832 < g_pole < 9.833
    # Altitude and local anomalies move g by a few hundredths at most.
    assert pd.PAPER.g > g_pole + 0.1
    assert g_equator < 9.81 < g_pole


def test_g_scales_the_open_loop_poles_by_its_square_root():
    # Without springs the linearised stiffness is proportional to g and M is
    # constant, so every eigenvalue scales with sqrt(g): the row's 0.9 %.
    A_paper, _ = pd.linearize(params=pd.PAPER)
    A_std, _ = pd.linearize(params=pd.PAPER.replace(g=9.81))
    ev_paper = np.sort_complex(np.linalg.eigvals(A_paper))
    ev_std = np.sort_complex(np.linalg.eigvals(A_std))
    nonzero = np.abs(ev_std) > 1e-6
    ratio = ev_paper[nonzero] / ev_std[nonzero]
    np.testing.assert_allclose(ratio, math.sqrt(9.98 / 9.81), rtol=1e-9)
    # The row states the percentage; it must be the one the poles show.
    shift = 100 * (np.abs(ratio).mean() - 1)
    assert f"= {shift:.1f} %" in erratum("g").consequence


# -- eqs. 12-13 ----------------------------------------------------------------

@pytest.mark.parametrize("quantity", ["a_CM1", "a_CM2"])
def test_printed_accelerations_mix_units(quantity):
    eq = P.equation(quantity)
    for axis in (P.N.x, P.N.y):
        assert len(P.term_units(eq.printed.dot(axis))) == 2  # m/s and m/s^2 added together
        assert len(P.term_units(eq.corrected.dot(axis))) == 1


def test_eq13_l2_for_l1_only_matters_for_unequal_bars():
    derived = P.derived("a_CM2")
    assert not P.agrees(P.EQ13_RATES_ONLY, derived)
    equal_bars = {P.l2: P.l1}
    assert P.agrees(P.EQ13_RATES_ONLY.subs(equal_bars), derived.subs(equal_bars))
    # The one wrong term, by hand: -gamma1dot^2 (l2 - l1) sin(gamma1) along x.
    d = P.difference(P.EQ13_RATES_ONLY, derived)
    assert sm.simplify(d[0] + P.gamma1d**2 * (P.l2 - P.l1) * sm.sin(P.gamma1)) == 0
    assert d[1] == 0


def test_eq13_parentheses_do_not_balance():
    text = P.EQ13_LATEX
    assert text.count("(") - text.count(")") == 2
    i_part, j_part = text.split("(i)")
    # One unclosed parenthesis in each component.
    assert i_part.count("(") - i_part.count(")") == 1
    assert j_part.count("(") - j_part.count(")") == 1


def test_eq10_as_printed_gives_the_derived_accelerations():
    mech = P.MECH
    bar1, bar2 = mech.bodies[1], mech.bodies[2]
    A, CM1, B, CM2 = (mech.points[n] for n in ("A", "CM1", "P1", "CM2"))
    N = mech.N
    a_cm1 = P.eq10(A.acc(N), bar1.frame.ang_acc_in(N), bar1.frame.ang_vel_in(N), CM1.pos_from(A))
    a_b = P.eq10(A.acc(N), bar1.frame.ang_acc_in(N), bar1.frame.ang_vel_in(N), B.pos_from(A))
    a_cm2 = P.eq10(a_b, bar2.frame.ang_acc_in(N), bar2.frame.ang_vel_in(N), CM2.pos_from(B))
    assert P.agrees(a_cm1, P.derived("a_CM1"))
    assert P.agrees(a_cm2, P.derived("a_CM2"))


# -- eqs. 16-18 ----------------------------------------------------------------

def test_eq16_inertia_as_a_vector_cannot_give_the_angular_momentum():
    bar1 = P.MECH.bodies[1]
    omega = bar1.frame.ang_vel_in(P.N)
    H = bar1.inertia.dot(omega)
    J_vector = P.equation("J_CM1").printed
    assert H != 0 * P.N.z
    assert J_vector.cross(omega) == 0 * P.N.z  # parallel vectors
    assert not isinstance(J_vector.dot(omega), type(H))  # a scalar, not a vector
    # J from eq. 16, by integrating a slender rod: int_{-l/2}^{l/2} s^2 m/l ds.
    s = sm.Symbol("s")
    J = sm.integrate(s**2 * P.m1 / P.l1, (s, -P.l1 / 2, P.l1 / 2))
    assert sm.simplify(H.dot(P.N.z) - J * P.gamma1d) == 0


def test_printed_eq17_18_would_remove_rotary_inertia_from_the_mass_matrix():
    mech = P.MECH
    printed = [0 * P.N.z, P.equation("H'_CM1").printed, P.equation("H'_CM2").printed]
    lhs = P.inertia_route_forces(printed)
    M_printed = lhs.jacobian(mech.qdd)
    # Bar 1 about its end joint with J removed: m1 (l1/2)^2 + m2 l1^2, not m1 l1^2/3 + m2 l1^2.
    assert sm.simplify(M_printed[1, 1] - (P.m1 * P.l1**2 / 4 + P.m2 * P.l1**2)) == 0
    M, _ = equations_of_motion(2)
    assert sm.simplify(M[1, 1] - (P.m1 * P.l1**2 / 3 + P.m2 * P.l1**2)) == 0
    # The corrected print is eq. 1's left-hand side exactly.
    corrected = [0 * P.N.z, P.equation("H'_CM1").corrected, P.equation("H'_CM2").corrected]
    assert sm.simplify(P.inertia_route_forces(corrected).jacobian(mech.qdd) - M) == sm.zeros(3, 3)
    # ...and the printed one has a term of the wrong unit.
    assert P.term_units(P.equation("H'_CM1").printed.dot(P.N.z)) != P.term_units(
        P.equation("H'_CM1").corrected.dot(P.N.z))


# -- eqs. 19-21 ------------------------------------------------------------------

def _printed_wrenches(moment_cm2):
    return [(P.equation("F_A").printed, P.equation("M_A").printed),
            (P.equation("F_CM1").printed, P.equation("M_CM1").printed),
            (P.equation("F_CM2").printed, moment_cm2)]


def test_eq1_terms_sum_to_the_packages_eq1():
    # pendulum.symbolic.gibbs_appell assembles eq. 1 with its own loop; the two must agree.
    from pendulum.symbolic.gibbs_appell import generalized_inertia_forces

    inertia, force = P.eq1_terms()
    lhs = sm.Matrix([sum(c) for c in zip(*inertia)])
    rhs = sm.Matrix([sum(c) for c in zip(*force)])
    assert sm.simplify(lhs - generalized_inertia_forces(P.MECH)) == sm.zeros(3, 1)
    assert sm.simplify(rhs - generalized_active_forces(P.MECH)) == sm.zeros(3, 1)
    with pytest.raises(ValueError, match="wrenches must have one entry per body"):
        P.eq1_terms(wrenches=[])


def test_derived_wrenches_give_the_generalized_active_forces():
    # Two routes to eq. 1's right-hand side: wrenches at the mass centres
    # (the paper's), and each load on its own point's partial velocity.
    lhs = P.wrench_route_forces(P.derived_wrenches())
    assert sm.simplify(lhs - generalized_active_forces(P.MECH)) == sm.zeros(3, 1)


def test_eq19_reaction_on_the_cart_does_no_work():
    M_A = P.derived("M_A")
    assert P.agrees((P.M1 + P.Ml1) * P.N.z, M_A)  # the reaction of eq. 20's -M1 - Ml1
    _, w = partial_velocities(P.MECH)
    assert all(wk.dot(M_A) == 0 for wk in w[0])  # w_A^k = 0: the cart does not turn
    # So the printed ΣM = 0 gives the same generalized forces as the derived one.
    printed = P.wrench_route_forces(_printed_wrenches(P.equation("M_CM2").corrected))
    printed = printed.xreplace(P.SPRING_DAMPER)
    assert sm.simplify(printed - generalized_active_forces(P.MECH)) == sm.zeros(3, 1)


def test_eq21_as_printed_makes_the_tip_force_on_gamma2_one_and_a_half_times():
    printed = P.wrench_route_forces(_printed_wrenches(P.equation("M_CM2").printed))
    d = (printed.xreplace(P.SPRING_DAMPER) - generalized_active_forces(P.MECH)).applyfunc(sm.simplify)
    tip = P.Fey * sm.sin(P.gamma2) + P.Fex * sm.cos(P.gamma2)
    # The extra couple (l2 - l2/2) * tip acts on gamma2 only.
    assert d[0] == 0 and d[1] == 0
    assert sm.simplify(d[2] - P.l2 / 2 * tip) == 0
    # True generalized force of the tip load on gamma2: E's partial velocity . F = l2 * tip.
    Q_true = generalized_active_forces(P.MECH)[2].subs({P.Me: 0, P.M2: 0, P.k2: 0, P.b2: 0, P.g: 0})
    assert sm.simplify(Q_true - P.l2 * tip) == 0
    assert sm.simplify((Q_true + d[2]) / Q_true - sm.Rational(3, 2)) == 0


_finite = st.floats(-3, 3, allow_nan=False)


@given(st.lists(_finite, min_size=6, max_size=6), _finite, _finite, _finite,
       st.floats(0.2, 2.0), st.floats(0.2, 2.0))
def test_paper_eq21_loads_is_the_printed_eq21(y, fex, fey, me_, l1, l2):
    # Independent source: the symbolic difference between the printed and the
    # derived eq. 21, pushed through eq. 1; the variant must add exactly that.
    params = pd.PAPER.replace(l1=l1, l2=l2, k1=3.0, b1=0.5, k2=2.0, b2=0.25)
    loads = pd.Loads(Fk=0.5, M1=-1.0, M2=1.5, Me=me_, Fex=fex, Fey=fey)
    extra = pd.forcing(0.0, y, params, paper_eq21_loads(loads, params)) - pd.forcing(0.0, y, params, loads)
    expected = (l2 / 2) * (fey * math.sin(y[2]) + fex * math.cos(y[2]))
    np.testing.assert_allclose(extra, [0.0, 0.0, expected], atol=1e-12)


def test_spring_damper_reading_is_what_the_model_uses_and_the_only_spring():
    corrected = _printed_wrenches(P.equation("M_CM2").corrected)
    Q_rel = P.wrench_route_forces(corrected).xreplace(P.SPRING_DAMPER)
    Q_abs = P.wrench_route_forces(corrected).xreplace(P.ABSOLUTE_SPRING_DAMPER)
    assert sm.simplify(Q_rel - generalized_active_forces(P.MECH)) == sm.zeros(3, 1)
    assert sm.simplify(Q_abs - Q_rel) != sm.zeros(3, 1)  # the reading matters
    # A spring has a potential: its stiffness matrix -dQ/dq must be symmetric.
    q = P.MECH.q
    springs_only = {P.g: 0, P.b1: 0, P.b2: 0, P.Fk: 0, P.M1: 0, P.M2: 0, P.Me: 0, P.Fex: 0, P.Fey: 0}
    K_rel = -Q_rel.subs(springs_only).jacobian(q)
    K_abs = -Q_abs.subs(springs_only).jacobian(q)
    assert sm.simplify(K_rel - K_rel.T) == sm.zeros(3, 3)
    assert sm.simplify(K_abs - K_abs.T) != sm.zeros(3, 3)
    # By hand, for springs on the joints' relative angles:
    k1, k2 = P.k1, P.k2
    assert sm.simplify(K_rel - sm.Matrix([[0, 0, 0], [0, k1 + k2, -k2], [0, -k2, k2]])) == sm.zeros(3, 3)


# -- Table 1 and the rendering helpers ----------------------------------------

def test_table1_values_are_the_printed_ones():
    rows = {r[0]: r for r in P.table1_rows(pd.PAPER)}
    assert len(rows) == 18  # Table 1 has 18 rows
    printed = {"g": "9.98", "ma": "1", "m1": "2", "m2": "2", "l1": "1", "l2": "1"}
    for symbol, value in printed.items():
        assert rows[symbol][2] == value
    assert all(rows[s][2].startswith("NA") for s in rows if s not in printed)


def test_markdown_table_checks_row_length():
    text = markdown_table(["a", "b"], [[1, "x|y"]])
    assert text.splitlines()[2] == r"| 1 | x\|y |"
    with pytest.raises(ValueError, match=r"rows\[0\] has 1 entries"):
        markdown_table(["a", "b"], [[1]])
    with pytest.raises(ValueError, match="header"):
        markdown_table([], [])
    assert errata_markdown(ERRATA).count("\n") == len(ERRATA) + 1


def test_vector_latex():
    assert vector_latex(0 * P.N.x, P.N) == "0"
    assert vector_latex(P.N.z, P.N) == r"\,\mathbf{k}"


def test_aligned_latex_breaks_a_sum_and_keeps_every_term():
    from pendulum.viz.tables import aligned_latex

    expr = P.M1 - P.M2 + P.l1 * P.gamma1 - 3 * P.Fk
    text = aligned_latex("f_2", expr, per_line=2)
    # by hand: SymPy's printing order, two terms a line, signs carried to the next line
    assert text == r"\begin{aligned} f_2 = {}& - 3 F_{k} + M_{1} \\ &- M_{2} + l_{1} \gamma_{1} \end{aligned}"
    assert text.count(r"\\") == 1
    with pytest.raises(ValueError, match="per_line"):
        aligned_latex("f", expr, per_line=0)


def test_tidy_only_rewrites():
    # tidy folds products into cos(a - b), sin(a - b) for display; the value must not change.
    M, f = equations_of_motion(2)
    for e in list(M) + list(f):
        t = P.tidy(e)
        assert sm.expand(sm.expand_trig(t - e)) == 0
    assert P.tidy(sm.cos(P.gamma1) * sm.cos(P.gamma2) + sm.sin(P.gamma1) * sm.sin(P.gamma2)) == sm.cos(
        P.gamma1 - P.gamma2)


def test_difference_proves_zero_and_non_zero():
    g1 = P.gamma1
    # zero only through sin^2 + cos^2 = 1: needs more than expansion
    assert P.difference(sm.sin(g1) ** 2, 1 - sm.cos(g1) ** 2) == 0
    assert P.difference(sm.cos(g1 - P.gamma2), sm.cos(g1) * sm.cos(P.gamma2) + sm.sin(g1) * sm.sin(P.gamma2)) == 0
    assert P.difference(sm.sin(g1), sm.cos(g1)) != 0
    assert P.difference(sm.Matrix([P.l1, 0]), sm.Matrix([P.l1, P.l2])) == sm.Matrix([0, -P.l2])
    with pytest.raises(ValueError, match="same shape"):
        P.difference(sm.Matrix([1, 2]), sm.Matrix([1, 2, 3]))


def test_term_units():
    from sympy.physics import units as u

    assert P.term_units(P.xdd + P.l1 * P.gamma1dd) == (u.m / u.s**2,)
    assert P.term_units(P.m1 * P.l1 * P.gamma1d**2 + P.m1 * P.l1 * P.gamma1d) == (
        u.kg * u.m / u.s, u.kg * u.m / u.s**2)
    # Loads have no unit in term_units: a load symbol is reported as it is.
    assert P.term_units(P.g * P.m1 + P.Fk) == (P.Fk, u.kg * u.m / u.s**2)


def test_difference_rejects_a_vector_against_a_scalar():
    with pytest.raises(ValueError, match="must both be vectors or both scalars"):
        P.difference(P.N.x, sm.S.One)
    assert not P.agrees(P.N.x, sm.S.One)
    with pytest.raises(ValueError, match="unknown quantity"):
        P.derived("v_Q")
    with pytest.raises(ValueError, match="no printed equation"):
        P.equation("v_Q")


def test_paper_eq21_loads_needs_no_motor_torque():
    # Loads(Fex=1) gives no M: the printed reading is built from Me, Fex, Fey by name.
    y = np.array([0.0, 0.3, 0.7, 0.0, 0.0, 0.0])
    printed = paper_eq21_loads(pd.Loads(Fex=1.0), pd.PAPER)
    extra = pd.forcing(0.0, y, pd.PAPER, printed) - pd.forcing(0.0, y, pd.PAPER, pd.Loads(Fex=1.0))
    # The extra couple (l2/2) Fex cos(g2) acts on gamma2 alone (the derivation of the test above).
    np.testing.assert_allclose(extra, [0.0, 0.0, pd.PAPER.l2 / 2 * math.cos(0.7)], atol=1e-12)
    with pytest.raises(ValueError, match="n = 3"):
        paper_eq21_loads(pd.Loads(Fex=1.0), pd.paper_bars(3))


def test_table1_package_names_are_code_spans():
    # "k1*gamma1 + b1*gamma1dot" outside a code span renders "*gamma1 + b1*" in italics.
    for row in P.table1_rows(pd.PAPER):
        assert row[4].startswith("`") and row[4].endswith("`"), row
