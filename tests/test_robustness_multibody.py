"""Issue 32 for the newer APIs: the shared LQR design, MultibodyModel, GibbsAppellMethod and the bicycle
under bad input. Every case ends, within seconds, in a right result or in the package's own
``TypeError``/``ValueError`` naming the argument (the issue's acceptance), or in a warning where the
call is legitimate but risky (linearizing off an equilibrium).

The cart-pole used here is built by hand; its upright LQR is compared with ``control.lqr`` on the same
matrices (an independent path), and its undetectable and unstabilizable modes follow from its
structure (the cart's position enters no equation; a horizontal bar is not turned by a horizontal force).
"""
import io
import math
import time
import warnings
from contextlib import redirect_stderr

import control  # imported here: its first import (seconds) is not the time of a case
import numpy as np
import pytest
import sympy as sm
import sympy.physics.mechanics as me

import pendulum as pd
from pendulum.lqr_design import LQRResult, check_weights, lqr_design, pbh_test
from pendulum.model import NotAnEquilibriumWarning
from pendulum.multibody import KanesAdapter, MultibodyModel, SymbolicMethod
from pendulum.symbolic import GibbsAppellMethod
from pendulum.symbolic import method as method_module
from pendulum.symbolic import robot as robot_module
from test_robustness import raises_quickly, time_limit

X, TH = me.dynamicsymbols("x theta")
U1, U2 = me.dynamicsymbols("u1 u2")
SYM = dict(zip("m M l g F".split(), sm.symbols("m M l g F")))
VALUES = {"m": 1.0, "M": 2.0, "l": 0.5, "g": 9.81}
UP = np.zeros(4)                              # the bar up (P = C + l B.y, theta = 0)
HORIZONTAL = np.array([0.0, np.pi / 2, 0.0, 0.0])


def cartpole_method():
    """A cart (mass M, pushed by F) carrying a point mass m on a massless rod of length l."""
    m, M, l, g, F = (SYM[k] for k in "m M l g F".split())
    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    C = O.locatenew("C", X * N.x)
    C.set_vel(N, U1 * N.x)
    B = N.orientnew("B", "Axis", (TH, N.z))
    B.set_ang_vel(N, U2 * N.z)
    P = C.locatenew("P", l * B.y)
    P.v2pt_theory(C, N, B)
    return GibbsAppellMethod(N, [X, TH], [U1, U2], [X.diff() - U1, TH.diff() - U2],
                             bodies=[me.Particle("cart", C, M), me.Particle("bob", P, m)],
                             loads=[(C, F * N.x), (P, -m * g * N.y)])


@pytest.fixture(scope="module")
def cartpole():
    return MultibodyModel(cartpole_method(), VALUES, inputs=[SYM["F"]])


@pytest.fixture(scope="module")
def robot():
    rb = robot_module.two_wheeled_robot()
    return MultibodyModel(rb.method, rb.values(), inputs=rb.inputs)


def rail(velocity=None, kd_eqs=None, mass=None, loads=None, bodies=None, force=None):
    """A particle on a rail held by a unit spring; each argument replaces one part of it
    (``force``: the vector of the particle's one load)."""
    x, u = me.dynamicsymbols("x u")
    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    P = O.locatenew("P", x * N.x)
    P.set_vel(N, (u if velocity is None else velocity) * N.x)
    return GibbsAppellMethod(N, [x], [u], [x.diff() - u] if kd_eqs is None else kd_eqs,
                             bodies=[me.Particle("p", P, sm.Symbol("m") if mass is None else mass)]
                             if bodies is None else bodies,
                             loads=[(P, -x * N.x if force is None else force)] if loads is None else loads)


# -- the one LQR design ----------------------------------------------------------------------------

def test_both_models_return_the_shared_result_and_agree_with_control(cartpole):
    result = cartpole.lqr(UP)
    assert isinstance(result, LQRResult) and isinstance(pd.lqr_gain(), LQRResult)
    K, S, E = result  # unpacks as control.lqr's triple
    A, B = cartpole.linearize(UP)
    K_ref, S_ref, E_ref = control.lqr(A, B, np.eye(4), np.eye(1))  # the same defaults, Q = I, R = 1
    np.testing.assert_allclose(K, K_ref, rtol=1e-9)
    np.testing.assert_allclose(np.sort_complex(E), np.sort_complex(E_ref), rtol=1e-9)
    # R = 1 (a number) and R = [[1]] are the same design, as in pd.lqr_gain.
    np.testing.assert_allclose(cartpole.lqr(UP, R=[[1.0]]).K, K, rtol=1e-12)


@pytest.mark.parametrize("kw, error, match", [
    (dict(R=[[0.0]]), ValueError, r"R must be positive definite .* smallest is 0"),
    (dict(R=[[-1.0]]), ValueError, r"R must be positive definite"),
    (dict(R=0.0), ValueError, r"R must be > 0"),
    (dict(R="one"), TypeError, r"R must be"),
    (dict(R=np.eye(2)), ValueError, r"R must be a number > 0 or a finite \(1, 1\) array"),
    (dict(Q=-np.eye(4)), ValueError, r"Q must be positive semi-definite"),
    (dict(Q=np.diag([1.0, -1.0, 1.0, 1.0])), ValueError, r"Q must be positive semi-definite"),
    (dict(Q=np.full((4, 4), np.nan)), ValueError, r"Q must be finite"),
    (dict(Q=np.triu(np.ones((4, 4)))), ValueError, r"Q must be symmetric"),
    (dict(Q=np.eye(3)), ValueError, r"Q must be a finite \(4, 4\) matrix"),
    (dict(Q=[["a"] * 4] * 4), TypeError, r"Q must hold real numbers"),
])
def test_multibody_lqr_weights_are_checked_as_lqr_gain_checks_them(cartpole, kw, error, match):
    raises_quickly(error, match, cartpole.lqr, UP, **kw)


def test_the_same_weight_errors_on_the_cart_chain():
    # One check serves both: the same bad R gets the same words from pd.lqr_gain.
    raises_quickly(ValueError, r"R must be positive definite", pd.lqr_gain, R=[[-1.0]])
    raises_quickly(ValueError, r"Q must be finite", pd.lqr_gain, Q=np.full((6, 6), np.nan))


def test_an_undetectable_mode_is_refused_naming_it(cartpole):
    # Q = diag(0, 1, 1, 1): the cart's position x enters neither the equations nor the cost, so the
    # Riccati solution leaves its eigenvalue at 0 (the issue: "a closed-loop eigenvalue of exactly 0").
    raises_quickly(ValueError, r"eigenvalue 0 \(mostly x\) is not detectable: Q does not weight it",
                   cartpole.lqr, UP, Q=np.diag([0.0, 1.0, 1.0, 1.0]))


def test_a_mode_the_inputs_cannot_move_is_refused_with_the_hint_at_states(robot):
    # The robot's position on the floor and its wheels' angles enter no equation and no torque moves
    # them back: not stabilizable. The message names the mode and points at states=.
    raises_quickly(ValueError, r"eigenvalue 0 \(mostly x\) is not stabilizable.*states=",
                   robot.lqr, np.zeros(9))


def test_lqr_design_on_matrices_names_the_unstabilizable_mode():
    # x' = x + 0 u next to a controllable integrator: the unstable mode at +1 cannot be moved.
    A = np.diag([1.0, 0.0])
    B = np.array([[0.0], [1.0]])
    raises_quickly(ValueError, r"eigenvalue 1 \(mostly a\) is not stabilizable",
                   lqr_design, A, B, state_names=["a", "b"])
    (lam, _, control_margin, _), _ = pbh_test(A, B, np.eye(2))
    assert lam == 1.0 and control_margin == 0.0  # [1 I - A, B] has a zero first row


def test_check_weights_is_shared():
    Q, R = check_weights(np.eye(2), 2.0, 2)
    np.testing.assert_array_equal(R, [[2.0]])
    from pendulum.analysis import lqr as analysis_lqr
    assert analysis_lqr.check_weights is check_weights and analysis_lqr.LQRResult is LQRResult


def test_lqr_about_a_non_equilibrium_warns_and_then_refuses_naming_the_state(cartpole):
    # The bar horizontal: it falls, so the state is no equilibrium (warned), and a horizontal force
    # does not turn a horizontal bar to first order: no stabilizing gain there.
    with time_limit(), pytest.warns(NotAnEquilibriumWarning, match="rate of u2 is 19.6"), \
            pytest.raises(ValueError, match=r"no stabilising LQR solution.*y_eq = \[0.0, 1.57"):
        cartpole.lqr(HORIZONTAL)


# -- MultibodyModel -----------------------------------------------------------------------------------

def test_linearize_off_an_equilibrium_warns_as_pd_linearize_does(cartpole):
    # g / l = 19.62 1/s^2 is the bob's angular acceleration with the rod horizontal (a massless rod,
    # the cart's reaction only along x): the size the warning quotes.
    with pytest.warns(NotAnEquilibriumWarning, match=r"rate of u2 is 19.6"):
        cartpole.linearize(HORIZONTAL)
    raises_quickly(ValueError, "y_eq is neither an equilibrium nor a steady motion",
                   cartpole.linearize, HORIZONTAL, equilibrium="raise")
    raises_quickly(ValueError, "equilibrium must be one of", cartpole.linearize, UP, equilibrium="maybe")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        cartpole.linearize(HORIZONTAL, equilibrium="ignore")
        cartpole.linearize(UP)          # an equilibrium: silent
        cartpole.linearize([0.0, np.pi, 0.0, 0.0])


def test_a_steady_motion_is_not_warned_about(robot):
    # Driving straight at 0.5 m/s: x and the wheels' angles change, but they enter no equation.
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        robot.linearize(np.r_[np.zeros(6), 0.5, 0.0, 0.0])


def test_inputs_by_name_as_constants_take_them(cartpole):
    by_name = MultibodyModel(cartpole_method(), VALUES, inputs=["F"])
    assert by_name.inputs == (SYM["F"],)
    np.testing.assert_array_equal(by_name.rhs(0.0, [0.0, 0.3, 0.1, 0.0], [2.0]),
                                  cartpole.rhs(0.0, [0.0, 0.3, 0.1, 0.0], [2.0]))
    raises_quickly(ValueError, r"inputs\[0\] = 'G' is not a symbol of the equations \(they have F, ",
                   MultibodyModel, cartpole_method(), VALUES, inputs=["G"])
    raises_quickly(ValueError, "inputs lists F twice", MultibodyModel, cartpole_method(), VALUES,
                   inputs=["F", SYM["F"]])


@pytest.mark.parametrize("kw, error, match", [
    (dict(inputs=SYM["F"]), TypeError, r"inputs must be a sequence of symbols or their names \(a list, even"),
    (dict(inputs="F"), TypeError, r"inputs must be a sequence"),
    (dict(inputs=[1.5]), TypeError, r"inputs\[0\] must be a symbol"),
    (dict(constants=None), TypeError, r"constants must be a mapping"),
    (dict(constants=[1.0, 2.0]), TypeError, r"constants must be a mapping"),
    (dict(constants=dict(VALUES, m="2")), TypeError, r"constants\[m\] must be a real number, got '2'"),
    (dict(constants=dict(VALUES, m=np.array([1.0, 2.0]))), TypeError, r"constants\[m\] must be a real number"),
    (dict(outputs=[1]), TypeError, r"outputs must be a mapping"),
    (dict(method="kane"), TypeError, r"method must be a GibbsAppellMethod or a KanesMethod"),
])
def test_construction_arguments_are_named(kw, error, match):
    args = dict(method=cartpole_method(), constants=VALUES, inputs=[SYM["F"]]) | kw
    raises_quickly(error, match, lambda: MultibodyModel(args.pop("method"), args.pop("constants"), **args))


def test_a_zero_mass_is_named_at_construction_and_in_rhs():
    # M = 0 and m = 0: nothing resists the cart's or the bar's motion; the symbols carry no sign.
    raises_quickly(ValueError, r"mass matrix is singular at every state: no inertia resists the speeds u1",
                   MultibodyModel, cartpole_method(), dict(VALUES, M=0.0, m=0.0), inputs=["F"])
    # m = 0 alone: the rod's angle is carried by a massless point only.
    raises_quickly(ValueError, r"no inertia resists the speeds u2 .*massless points",
                   MultibodyModel, cartpole_method(), dict(VALUES, m=0.0), inputs=["F"])


@pytest.mark.parametrize("call, error, match", [
    (lambda m: m.rhs(0.0, ["a", 0, 0, 0]), TypeError, r"y must hold real numbers"),
    (lambda m: m.rhs(0.0, UP, "push"), TypeError, r"r must hold .*inputs F"),
    (lambda m: m.rhs(0.0, UP, [np.nan]), ValueError, r"r must be 1 finite numbers \(inputs F\)"),
    (lambda m: m.linearize(UP, r_eq=[1.0, 2.0]), ValueError, r"r_eq must be 1 finite numbers"),
    (lambda m: m.constraint_residual([np.nan, 0.0, 0.0, 0.0]), ValueError, r"y must be finite"),
    (lambda m: m.output("energy", UP), ValueError, r"name must be one of"),
    (lambda m: m.lqr(UP, states=[0, 0]), ValueError, r"states must be distinct indices"),
])
def test_evaluation_arguments_are_named(cartpole, call, error, match):
    raises_quickly(error, match, call, cartpole)


def test_nan_state_in_constraint_residual_of_a_constrained_model():
    from example_systems import chaplygin_sleigh, method_inputs

    model = MultibodyModel(GibbsAppellMethod(**method_inputs(chaplygin_sleigh())), {"m": 1.0, "a": 0.4, "I_zz": 0.2})
    raises_quickly(ValueError, r"y must be finite, got 1 NaN", model.constraint_residual,
                   [0.0, np.nan, 0.0, 0.0, 0.0, 0.0])


def test_a_feedback_law_is_r_and_inputs_is_only_the_symbols(cartpole):
    # r(t, y) = -K y about upright: the closed loop of the shared design returns to upright.
    K, _, E = cartpole.lqr(UP)
    y0 = np.array([0.0, 0.1, 0.0, 0.0])
    # Ten time constants of the slowest closed-loop mode: linear theory leaves exp(-10) of the start.
    T = 10.0 / np.abs(E.real).min()
    sol = cartpole.simulate(y0, (0.0, T), r=lambda t, y: -K @ y, t_eval=[T])
    assert np.abs(sol.y[:, -1]).max() < 1e-2 * np.abs(y0).max()


def test_the_protocol_and_the_kanes_adapter():
    from example_systems import chaplygin_sleigh, kanes_method

    ga = cartpole_method()
    ga.form_equations()
    assert isinstance(ga, SymbolicMethod)
    adapted = KanesAdapter(kanes_method(chaplygin_sleigh()))
    assert isinstance(adapted, SymbolicMethod) and len(adapted.u_dependent) == 1


# -- GibbsAppellMethod ---------------------------------------------------------------------------------

def test_a_plain_symbol_where_a_speed_is_meant_is_named_not_zero():
    # Before: the velocity u * N.x with u = sm.Symbol("u") was a constant, and the equations 0 = 0.
    raises_quickly(ValueError, r"velocity of particle 'p' holds the plain symbol u, where the coordinate or "
                               r"speed u\(t\) was meant: make it with sympy.physics.mechanics.dynamicsymbols",
                   rail, velocity=sm.Symbol("u"))
    x, _ = me.dynamicsymbols("x u")
    # Before: "u has no kinematic equation", although the student wrote u there.
    raises_quickly(ValueError, r"kd_eqs\[0\] holds the plain symbol u", rail, kd_eqs=[x.diff() - sm.Symbol("u")])


def test_an_equation_object_in_kd_eqs_means_lhs_minus_rhs():
    x, u = me.dynamicsymbols("x u")
    with_eq = rail(kd_eqs=[sm.Eq(x.diff(), u)])
    assert with_eq.form_equations() == rail().form_equations()
    raises_quickly(TypeError, r"kd_eqs\[0\] must be a SymPy expression", rail, kd_eqs=[object()])


@pytest.mark.parametrize("kw, match", [
    (lambda: dict(kd_eqs=me.dynamicsymbols("x").diff() - me.dynamicsymbols("u")),
     r"kd_eqs must be a sequence of expressions \(= 0\) \(a list, even of one\), got .* \(Add\)"),
    (lambda: dict(bodies=me.Particle("q", me.Point("Q"), 1)), r"bodies must be a sequence of RigidBody or Particle"),
    (lambda: dict(loads=7), r"loads must be a sequence of \(Point or ReferenceFrame, Vector\) pairs"),
    (lambda: dict(loads=[(me.Point("Q"), 1)]), r"loads\[0\] must be a \(Point, Vector\)"),
])
def test_a_bare_object_where_a_sequence_goes_is_named(kw, match):
    raises_quickly(TypeError, match, lambda: rail(**kw()))


def test_no_loads_may_be_none():
    # As KanesMethod's forcelist: None is no loads, the free particle's equation m u' = 0.
    x, u = me.dynamicsymbols("x u")
    N = me.ReferenceFrame("N")
    P = me.Point("P")
    P.set_vel(N, u * N.x)
    ga = GibbsAppellMethod(N, [x], [u], [x.diff() - u], bodies=[me.Particle("p", P, 2)], loads=None)
    assert ga.form_equations() == sm.Matrix([[2 * u.diff()]])


def test_a_load_in_an_unconnected_frame_fails_at_construction_with_its_index():
    C = me.ReferenceFrame("C")  # oriented relative to nothing
    # Before: accepted here, and an error without the load's index only in form_equations().
    raises_quickly(ValueError, r"loads\[0\]'s vector is expressed in frame C, which is not oriented relative to",
                   rail, force=C.x)
    raises_quickly(ValueError, r"loads\[0\] acts on frame C, which is not part of the system", rail,
                   loads=[(C, C.z)])


def test_a_negative_mass_is_refused():
    raises_quickly(ValueError, r"bodies\[0\] \('p'\) has mass -1: a mass must be a real number >= 0", rail, mass=-1)
    raises_quickly(ValueError, r"has mass m", rail, mass=sm.Symbol("m", negative=True))


def test_rhs_names_an_unknown_inv_method_and_a_singular_mass_matrix():
    ga = rail()
    ga.form_equations()
    raises_quickly(ValueError, r"inv_method must be None or one of \('GE', 'LU'", ga.rhs, "XX")
    assert ga.rhs("LU") == ga.rhs()  # a known one still works
    massless = rail(mass=0)
    massless.form_equations()
    # Before: SymPy's "Matrix det == 0; not invertible", naming nothing.
    raises_quickly(ValueError, r"mass matrix is singular at every state: no inertia resists the speeds u ",
                   massless.rhs)


def test_a_mass_matrix_singular_at_one_state_is_named_in_rhs():
    # The particle's velocity u sin(x) N.x: its mass matrix m sin(x)^2 vanishes at x = 0 only, so the
    # model is built (generic states are fine) and rhs() there names the speed, not NumPy's "Singular matrix".
    x, u = me.dynamicsymbols("x u")
    model = MultibodyModel(rail(velocity=u * sm.sin(x)), {"m": 1.0})
    assert np.isfinite(model.rhs(0.0, [0.5, 0.0])).all()
    raises_quickly(ValueError, r"mass matrix is singular at y = \[0.0, 0.0\]: no inertia resists the speeds u there",
                   model.rhs, 0.0, [0.0, 0.0])


def test_long_derivations_report_progress(monkeypatch):
    # Over PROGRESS_SPEEDS speeds the derivation prints a line per body on stderr, as the cart chain's
    # long derivations do; below it, nothing. A threshold of 1 stands in for an 11-bar chain (minutes).
    monkeypatch.setattr(method_module, "PROGRESS_SPEEDS", 1)
    err = io.StringIO()
    with redirect_stderr(err), time_limit():
        cartpole_method().form_equations()
    lines = err.getvalue().splitlines()
    assert lines[0].startswith("pendulum: forming the equations of 2 speeds and 2 bodies")
    assert "body 'bob' (2 of 2)" in lines[2] and "inertia forces formed in" in lines[3]
    assert "generalized active forces" in lines[4] and len(lines) == 5
    monkeypatch.setattr(method_module, "PROGRESS_SPEEDS", 10)
    err = io.StringIO()
    with redirect_stderr(err):
        cartpole_method().form_equations()
    assert err.getvalue() == ""


# -- the bicycle -------------------------------------------------------------------------------------

@pytest.mark.parametrize("changes, match", [
    # z points down: +0.9 m is the sign slip that puts the rider under the floor.
    (dict(zB=0.9), r"par\['zB'\] = 0.9 m puts the rear frame and rider's mass centre at or below the floor"),
    (dict(zH=0.0), r"par\['zH'\] = 0.0 m puts the front frame"),
    (dict(w=1e-9), r"par\['w'\] \(wheelbase\) = 1e-09 m puts the wheels through each other"),
    # IBxx IBzz = 9.2 * 2.8 = 25.76 < IBxz**2 = 36: the rear frame's xz block is indefinite.
    (dict(IBxz=6.0), r"the rear frame's inertia is not positive definite: IBxx \* IBzz = 25.76"),
    (dict(IHxz=-0.03), r"the front frame's inertia is not positive definite"),
    (dict(mB=-85.0), r"must be > 0"),
    (dict(zB="low"), r"par\['zB'\] must be a real number"),
    (dict(zB=np.array([1.0])), r"par\['zB'\] must be a real number"),
])
def test_an_impossible_bicycle_is_refused(changes, match):
    from pendulum.symbolic import bicycle

    error = TypeError if isinstance(changes.get("zB"), (str, np.ndarray)) else ValueError
    raises_quickly(error, match, bicycle.whipple, dict(bicycle.BENCHMARK, **changes))


def test_the_benchmark_passes_the_physical_checks_with_room():
    from pendulum.symbolic import bicycle

    p = dict(bicycle.BENCHMARK)
    bicycle.whipple(p)  # accepted
    # The margins (from Table 1): IBxx IBzz / IBxz^2 = 25.76 / 5.76, the wheels' centres 1.02 m apart
    # against rR + rF = 0.65 m.
    assert p["IBxx"] * p["IBzz"] > 4 * p["IBxz"] ** 2
    assert math.hypot(p["w"], p["rR"] - p["rF"]) > 1.5 * (p["rR"] + p["rF"])

