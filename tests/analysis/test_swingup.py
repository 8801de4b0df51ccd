"""Swing-up (notebook 08): cold plans for one and two bars, their controllers on an independent model,
limits, the duration search and bad arguments."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import pendulum as pd
from pendulum.analysis import catch, swingup as su
from oracles import chain_rhs

P = pd.PAPER


@pytest.fixture(scope="module")
def cart_pole():
    return pd.swing_up(pd.paper_bars(1))


@pytest.fixture(scope="module")
def paper():
    return pd.swing_up(P)


def on_oracle(plan, params, y0=None, extra=5.0):
    """The controller on the hand-written Lagrange model (tests/oracles.py) to duration + extra + 3 s:
    the largest angle error and speed from duration + extra on, and the largest |x| and |Fk| overall."""
    ctl = plan.controller()
    y0 = np.zeros(plan.y_final.size) if y0 is None else y0
    T = plan.duration
    t = np.linspace(0.0, T + extra + 3.0, 801)
    sol = solve_ivp(chain_rhs, (0.0, t[-1]), y0, args=(params, ctl), rtol=1e-8, atol=1e-8, t_eval=t)
    assert sol.success
    n = params.n
    late = t >= T + extra
    F = np.array([ctl(ti, sol.y[:, i]) for i, ti in enumerate(t)])
    return (np.abs(sol.y[1:n + 1, late] - math.pi).max(), np.abs(sol.y[n + 1:, late]).max(),
            np.abs(sol.y[0]).max(), np.abs(F).max())


def heavier(params):
    return params.replace(ma=1.05 * params.ma, m=[1.05 * v for v in params.m])


@pytest.mark.parametrize("name", ["cart_pole", "paper"])
def test_at_rest_upright_by_T_plus_5_on_an_independent_model(name, request):
    # Acceptance of issue 24: exact masses and every mass +5 %, the controller run on a model written
    # by hand (Lagrange, tests/oracles.py), not the package's right-hand side.
    plan = request.getfixturevalue(name)
    for params in (plan.params, heavier(plan.params)):
        angle, speed, x_max, F_max = on_oracle(plan, params)
        assert angle < 1e-3 and speed < 1e-3, params
        assert x_max <= plan.rail and F_max <= plan.force_limit, params


@pytest.mark.parametrize("name", ["cart_pole", "paper"])
def test_plan_meets_boundary_conditions_and_limits(name, request):
    plan = request.getfixturevalue(name)
    n = plan.params.n
    np.testing.assert_allclose(plan.y[:, 0], pd.hanging(n), atol=1e-9)
    np.testing.assert_allclose(plan.y[:, -1], pd.upright(n), atol=1e-9)
    # The path's factor s^3 (1 - s)^3: at rest with zero acceleration at both ends, so Fk = 0 there.
    assert abs(plan.force[0]) < 1e-9 and abs(plan.force[-1]) < 1e-9
    assert np.abs(plan.y[0]).max() <= plan.rail and np.abs(plan.force).max() <= plan.force_limit
    # The search's verdicts: the chosen duration fitted, the next shorter one tried did not.
    shorter = [v for T, v in plan.tried if T < plan.duration - 1e-9]
    assert shorter and shorter[-1] != "ok" or min(T for T, _ in plan.tried) == plan.duration


@pytest.mark.parametrize("name", ["cart_pole", "paper"])
def test_plan_solves_the_independent_equations(name, request):
    # The hand-written model driven by the feed-forward reproduces the plan's own time derivative
    # (the cart path's exact derivatives, the BVP spline's derivative), to solve_bvp's tolerance.
    plan = request.getfixturevalue(name)
    n = plan.params.n
    t = np.linspace(0.0, plan.duration, 201)
    y = plan.state(t)
    _, _, a = plan.path.derivatives(t)
    dz = plan.bvp.sol.sol.derivative()(t)
    ydot = np.vstack([y[n + 1:], a, dz[n:]])
    F = plan.feedforward(t)
    model = np.column_stack([chain_rhs(0, y[:, i], plan.params, F[i]) for i in range(t.size)])
    assert np.abs(model - ydot).max() < 2e-3 * np.abs(ydot[n + 1:]).max()


def test_work_of_the_feedforward_is_the_energy_gained(paper):
    # No dampers, at rest at both ends: the work of Fk is the potential energy raised,
    # bar 1's centre by l1, bar 2's by 2 l1 + l2.
    from scipy.integrate import trapezoid

    work = trapezoid(paper.force * paper.y[3], paper.t)
    gained = P.m1 * P.g * P.l1 + P.m2 * P.g * (2 * P.l1 + P.l2)
    assert abs(work - gained) < 5e-3 * gained


def test_cart_force_is_the_inverse_dynamics():
    # pendulum.inverse_dynamics (a separate route) with qdd = [a, internal accelerations] needs the
    # cart force alone, for one, two and three bars.
    rng = np.random.default_rng(7)
    for n in (1, 2, 3):
        p = pd.paper_bars(n)
        y = rng.uniform(-2, 2, (2 * n + 2, 5))
        a = rng.uniform(-20, 20, 5)
        g = su.internal_accelerations(y, a, p)
        tau = pd.inverse_dynamics(y[:n + 1], y[n + 1:], np.vstack([a, g]), p)
        np.testing.assert_allclose(tau[1:], 0.0, atol=1e-9)
        np.testing.assert_allclose(tau[0], su.cart_force(y, a, p), rtol=1e-12, atol=1e-9)


def test_collocation_jacobians_against_differences():
    # CartInput.linear (the batch Jacobians) against central differences of its own solve.
    from pendulum.analysis.cart_input import CartInput

    ci = CartInput(pd.paper_bars(3))
    y = np.array([0.3, 1.0, 2.0, -1.0, 0.2, -0.5, 0.7, 0.1])
    a = 3.0
    rhs, F, Df, Da, dFdy, dFda = (v[0] for v in ci.linear(y[:, None], np.array([a])))
    np.testing.assert_allclose(rhs, chain_rhs(0, y, ci.params, F), atol=1e-10)
    h = 1e-6

    def full(yy, aa):
        gdd, FF = ci.solve(yy, aa)
        return np.concatenate([yy[4:], [aa], gdd]), FF

    for j, e in enumerate(np.eye(8)):
        (rp, Fp), (rm, Fm) = full(y + h * e, a), full(y - h * e, a)
        np.testing.assert_allclose(Df[:, j], (rp - rm) / (2 * h), atol=1e-5)
        assert dFdy[j] == pytest.approx((Fp - Fm) / (2 * h), abs=1e-5)
    (rp, Fp), (rm, Fm) = full(y, a + h), full(y, a - h)
    np.testing.assert_allclose(Da, (rp - rm) / (2 * h), atol=1e-5)
    assert dFda == pytest.approx((Fp - Fm) / (2 * h), rel=1e-6)


def test_gain_at_duration_is_the_upright_lqr_gain(cart_pole):
    # The Riccati equation starts from the upright LQR's S, so K(duration) = R^-1 b(T)' S equals
    # lqr_gain's R^-1 B' S exactly when the plan's input column b(T) (cart_input's batch assembly)
    # is the model's B at upright (Model.jacobians): two assemblies of the same linearisation.
    t, K = cart_pole.gains()
    assert t[-1] == cart_pole.duration
    K_up = pd.lqr_gain(cart_pole.y_final, cart_pole.params, Q=su.tracking_q(1)).K[0]
    np.testing.assert_allclose(K[-1], K_up, rtol=1e-6)


def test_feedforward_alone_departs(cart_pole):
    # Open loop, the upright end is unstable (the cart-pole's upright eigenvalue, about 5.5 1/s):
    # started exactly, the plan's own model's small error at T grows more than tenfold in the next second.
    plan = cart_pole
    Fk = lambda t, y: float(plan.feedforward(t)[0]) if t <= plan.duration else 0.0
    T = plan.duration
    sol = pd.simulate(np.zeros(4), (0.0, T + 1.0), plan.params, pd.Loads(Fk=Fk), t_eval=[T, T + 1.0],
                      rtol=1e-10, atol=1e-10)
    err = np.abs(sol.y[1] - math.pi)
    assert err[1] > 10 * err[0]


def test_catch_rate_under_model_errors(cart_pole):
    # Issue 24's perturbations (masses +-8 %, lengths +-2 %, g down to 9.81, x0 up to 0.3 m, 2 N rms
    # during the swing), a few trials here; benchmarks/swing_up.py runs 100 per n.
    rate, trials = catch.catch_rate(cart_pole, 4, seed=1)
    assert rate == 1.0, [(t.settle, t.x_max) for t in trials]


def test_controller_rejects_bad_arguments_and_clips(cart_pole):
    ctl = cart_pole.controller()
    y = np.zeros(4)
    for t in (math.nan, -1.0, math.inf):
        with pytest.raises(ValueError, match="t must"):
            ctl(t, y)
    with pytest.raises(ValueError, match="y must"):
        ctl(0.5, np.array([0.0, math.nan, 0.0, 0.0]))
    with pytest.raises(ValueError, match="y must"):
        ctl(0.5, np.zeros(3))
    # A state off the plan along K(0.5) by twice the force limit's worth of feedback.
    tg, K = cart_pole.gains()
    k = K[np.searchsorted(tg, 0.5)]
    far = cart_pole.state(0.5) + 3 * cart_pole.force_limit * k / (k @ k)
    assert abs(ctl(0.5, far)) == cart_pole.force_limit
    assert abs(cart_pole.controller(limit=False)(0.5, far)) > cart_pole.force_limit


def test_plan_arrays_are_read_only(cart_pole):
    for name in ("t", "y", "force", "y_final"):
        with pytest.raises(ValueError):
            getattr(cart_pole, name)[0] = 1.0


def test_limits_name_what_the_plan_needs():
    # The cart-pole's plans need about 40 N and 0.6 m (test above): 10 N and 0.2 m cannot do.
    with pytest.raises(ValueError, match=r"force_limit = 10 N .* needs \|Fk\| up to"):
        pd.swing_up(pd.paper_bars(1), duration=1.3, force_limit=10.0)
    with pytest.raises(ValueError, match=r"rail = 0.2 m .* needs"):
        pd.swing_up(pd.paper_bars(1), duration=1.3, rail=0.2)


@pytest.mark.parametrize("kwargs, field", [
    ({"duration": -1.0}, "duration"), ({"duration": 0.0}, "duration"),
    ({"duration": math.inf}, "duration"), ({"rail": math.nan}, "rail"), ({"rail": -1.0}, "rail"),
    ({"force_limit": math.inf}, "force_limit"), ({"force_limit": 0.0}, "force_limit"),
    ({"samples": 1}, "samples"), ({"params": "paper"}, "params"),
])
def test_bad_arguments_name_the_field(kwargs, field):
    with pytest.raises((ValueError, TypeError), match=field):
        pd.swing_up(**kwargs)


@pytest.mark.slow  # a cold plan for g = 9.81, 20-30 s on a loaded 2-core machine
def test_errata_gravity_at_default_limits():
    params = P.replace(g=9.81)
    plan = pd.swing_up(params)
    for p in (params, heavier(params)):
        angle, speed, x_max, F_max = on_oracle(plan, p)
        assert angle < 1e-3 and speed < 1e-3 and x_max <= plan.rail and F_max <= plan.force_limit


@pytest.mark.slow  # the triple: a cold plan of 30-50 s on a loaded 2-core machine
def test_triple_swings_up_on_the_independent_model():
    # Three of Table 1's bars need more than the default limits (the gentlest plan at 3.5 s needs
    # about 135 N and 2.2 m): rail 2.5 m, 160 N.
    params = pd.paper_bars(3)
    plan = pd.swing_up(params, rail=2.5, force_limit=160.0)
    np.testing.assert_allclose(plan.y[:, -1], pd.upright(3), atol=1e-9)
    for p in (params, heavier(params)):
        angle, speed, x_max, F_max = on_oracle(plan, p)
        assert angle < 1e-3 and speed < 1e-3 and x_max <= plan.rail and F_max <= plan.force_limit, (angle, speed)


def test_default_limits_too_small_for_the_triple_say_so():
    # At one duration (no search) the message names the broken limit and what the plan needs.
    with pytest.raises(ValueError, match=r"force_limit = 100 N .* needs \|Fk\| up to 1[0-9]{2}\.[0-9] N"):
        pd.swing_up(pd.paper_bars(3), duration=3.5, rail=3.0)


# --------------------------------------------------------------------------------------
# The stored triple plan (pendulum.analysis.stored_plans), which notebook 08 loads instead of planning

REMAKE = "python -m pendulum.analysis.stored_plans triple"


@pytest.fixture(scope="module")
def stored_triple():
    from pendulum.analysis.stored_plans import stored_plan

    return stored_plan("triple")


def test_stored_triple_meets_boundary_conditions_and_limits(stored_triple):
    plan = stored_triple
    np.testing.assert_allclose(plan.y[:, 0], pd.hanging(3), atol=1e-9)
    np.testing.assert_allclose(plan.y[:, -1], pd.upright(3), atol=1e-9)
    assert abs(plan.force[0]) < 1e-9 and abs(plan.force[-1]) < 1e-9
    assert (plan.rail, plan.force_limit) == (2.5, 160.0)
    assert np.abs(plan.y[0]).max() <= plan.rail and np.abs(plan.force).max() <= plan.force_limit
    # The file's state and path solve the hand-written model's equations (as a fresh plan does,
    # test_plan_solves_the_independent_equations): the stored spline is the BVP's solution.
    t = np.linspace(0.0, plan.duration, 201)
    y = plan.state(t)
    _, _, a = plan.path.derivatives(t)
    ydot = np.vstack([y[4:], a, plan.bvp.sol.sol.derivative()(t)[3:]])
    F = plan.feedforward(t)
    model = np.column_stack([chain_rhs(0, y[:, i], plan.params, F[i]) for i in range(t.size)])
    assert np.abs(model - ydot).max() < 2e-3 * np.abs(ydot[4:]).max()


def test_stored_triple_gains_end_at_the_upright_lqr_gain(stored_triple):
    # The stored Riccati solution started from the upright S: its last gain is pendulum.lqr_gain's,
    # computed now by control.lqr, so the file's gains belong to these weights and this model.
    t, K = stored_triple.gains()
    assert t[-1] == pytest.approx(stored_triple.duration)
    K_up = pd.lqr_gain(stored_triple.y_final, stored_triple.params, Q=su.tracking_q(3)).K[0]
    np.testing.assert_allclose(K[-1], K_up, rtol=1e-6)


def test_stored_plan_refuses_a_stale_file(tmp_path):
    from pendulum.analysis import stored_plans

    with np.load(stored_plans.plan_path("triple")) as f:
        data = {k: f[k] for k in f.files}
    for field, value in (("key", "0" * 20), ("format", stored_plans.FORMAT + 1),
                         ("params", data["params"] * 1.01)):
        path = tmp_path / f"{field}.npz"
        np.savez(path, **{**data, field: value})
        with pytest.raises(ValueError, match=REMAKE):
            stored_plans.stored_plan("triple", path=path)
    with pytest.raises(ValueError, match=f"missing .*{REMAKE}"):
        stored_plans.stored_plan("triple", path=tmp_path / "none.npz")
    with pytest.raises(ValueError, match="name must be one of"):
        stored_plans.stored_plan("quadruple")


def test_stored_triple_gains_are_the_riccati_solution_along_it(stored_triple):
    # A staleness check of the stored gains: the Riccati equation integrated now along the stored plan
    # (another tracking_q or R moves them by tens of percent). The backward Riccati equation is stable,
    # so LSODA's rtol = 1e-8 run agrees with the stored one far inside 1e-3 on any machine.
    from pendulum.analysis.stored_plans import stored_plan

    _, K_now = stored_plan("triple", stored_gains=False).gains()
    _, K_stored = stored_triple.gains()
    assert np.abs(K_stored - K_now).max() < 1e-3 * np.abs(K_now).max()


def peaks(plan):
    return np.abs(plan.y[0]).max(), np.abs(plan.force).max()


@pytest.mark.slow  # a cold plan of the triple, 20-50 s on a loaded 2-core machine, and four oracle runs
@pytest.mark.portable  # a cold plan: its path coefficients move with the last bit of the arithmetic
def test_stored_triple_is_the_cold_plan(stored_triple):
    # Issue 27: two cold plans of the triple on different CPUs or BLAS builds differ by up to 1.2 % in
    # their path coefficients (the minimum-effort collocation is nearly flat along some directions, so
    # where least_squares stops depends on rounding). What a plan guarantees is compared instead: the
    # duration, the limits, and the catch on the independent model.
    from pendulum.analysis.stored_plans import PLANS

    params, limits = PLANS["triple"]
    fresh = pd.swing_up(params, **limits)
    # The duration search walks a fixed grid, (2 + 3 n) tau - k tau / 2: the same point of it.
    assert fresh.duration == pytest.approx(stored_triple.duration, abs=1e-12)
    # Both within the limits, and needing the same: a changed planner (weights, grid, path size)
    # moves the peaks by tens of percent, a 1.2 % change of coefficients by about as much.
    for plan in (fresh, stored_triple):
        x_max, F_max = peaks(plan)
        assert x_max <= plan.rail and F_max <= plan.force_limit
    np.testing.assert_allclose(peaks(fresh), peaks(stored_triple), rtol=0.03)
    # Both controllers on the hand-written model, exact masses and every mass +5 %.
    for plan in (stored_triple, fresh):
        for p in (params, heavier(params)):
            angle, speed, x_max, F_max = on_oracle(plan, p)
            assert angle < 1e-3 and speed < 1e-3, (p, angle, speed)
            assert x_max <= plan.rail and F_max <= plan.force_limit, (p, x_max, F_max)


# --------------------------------------------------------------------------------------
# Bad input (issue 32): refused up front or reported, each message naming the argument


@pytest.mark.parametrize("params, words", [
    (P.replace(k=1.0), r"params: the upright at rest .* not an equilibrium .*k = "),
    (P.replace(g=0.0), r"params\.g must be > 0"),
    (pd.paper_bars(4), r"params has n = 4 bars; swing_up plans n = 1 to 3"),
    (pd.paper_bars(5), r"params has n = 5 bars"),
])
def test_swing_up_refuses_unplannable_models_up_front(params, words):
    import time

    t0 = time.perf_counter()
    with pytest.raises(ValueError, match=words):
        pd.swing_up(params, rail=3.0, force_limit=300.0)
    # Before any planning: a cold plan of the cart-pole alone takes about a second.
    assert time.perf_counter() - t0 < 1.0


def test_plan_holds_its_end_states_outside_its_time_range(cart_pole):
    # The docstring's domain: hanging at rest before 0, upright at rest after duration, zero force.
    T = cart_pole.duration
    np.testing.assert_array_equal(cart_pole.state(T + 5.0), pd.upright(1))
    np.testing.assert_array_equal(cart_pole.state(-1.0), pd.hanging(1))
    np.testing.assert_array_equal(cart_pole.feedforward([-1.0, T + 5.0]), [0.0, 0.0])
    # Inside, unchanged: the stored samples are the state at the stored times.
    np.testing.assert_allclose(cart_pole.state(cart_pole.t[1:-1]), cart_pole.y[:, 1:-1], rtol=0, atol=0)
    with pytest.raises(ValueError, match="t must be finite"):
        cart_pole.state(math.nan)


@pytest.mark.parametrize("controller, error, words", [
    (lambda t, y: y[99], ValueError, r"controller in trial 0 .* raised IndexError"),
    (lambda t, y: "push", TypeError, r"controller in trial 0 .* returned 'push' \(str\)"),
    (lambda t, y: math.nan, ValueError, r"controller in trial 0 .* returned nan"),
])
def test_catch_rate_reports_a_broken_controller(cart_pole, controller, error, words):
    # A bug in the controller is not "0 % caught": the first trial stops the run, naming itself.
    with pytest.raises(error, match=words):
        catch.catch_rate(cart_pole, count=2, controller=controller)


def test_catch_rate_refuses_what_is_not_a_plan(cart_pole):
    with pytest.raises(TypeError, match="plan must be a SwingUp"):
        catch.catch_rate("plan")
    with pytest.raises(TypeError, match="controller must be a callable"):
        catch.catch_rate(cart_pole, controller=3.0)


def test_wilson_interval_against_closed_forms():
    z2 = 1.959963984540054 ** 2       # the normal 97.5 % quantile, squared
    # Every trial a success: the interval is [n / (n + z^2), 1] (the formula with p = 1).
    for n in (6, 100):
        lo, hi = catch.wilson_interval(n, n)
        assert lo == pytest.approx(n / (n + z2), rel=1e-12) and hi == 1.0
    # Half the trials: symmetric about 1/2, half-width z sqrt(1/4n + z^2/4n^2) / (1 + z^2/n).
    lo, hi = catch.wilson_interval(50, 100)
    half = math.sqrt(z2) * math.sqrt(0.25 / 100 + z2 / 4e4) / (1 + z2 / 100)
    assert (lo, hi) == (pytest.approx(0.5 - half, rel=1e-12), pytest.approx(0.5 + half, rel=1e-12))
    for args, field in (((3, 2), "successes"), ((1, 0), "trials"), ((1, 2, 1.0), "confidence")):
        with pytest.raises(ValueError, match=field):
            catch.wilson_interval(*args)


def test_swing_up_plan_is_built_whole(cart_pole):
    # Issue 30: SwingUp comes whole from SwingUp.from_bvp. Its derived parts are cached properties of
    # what it was built from, nothing is set on the frozen object afterwards, and no module writes
    # another's private state or sets attributes behind the dataclass's back.
    import dataclasses
    import inspect

    from pendulum.analysis import stored_plans

    rebuilt = su.SwingUp.from_bvp(cart_pole.params, cart_pole.bvp, rail=cart_pole.rail,
                                  force_limit=cart_pole.force_limit, collocation=cart_pole.collocation,
                                  tried=cart_pole.tried)
    np.testing.assert_array_equal(rebuilt.y, cart_pole.y)
    np.testing.assert_array_equal(rebuilt.force, cart_pole.force)
    np.testing.assert_array_equal(rebuilt.state(rebuilt.t), rebuilt.y)
    # Its fields are exactly what from_bvp was given (or derived from them: the one CartInput).
    assert rebuilt.bvp is cart_pole.bvp and rebuilt.cart.params == cart_pole.params
    for name in ("params", "bvp", "rail", "force_limit", "tried"):
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(rebuilt, name, None)
    for module in (su, stored_plans):
        source = inspect.getsource(module)
        assert "object.__setattr__" not in source, module.__name__
    assert "._designs" not in inspect.getsource(stored_plans) and "_frozen" not in inspect.getsource(stored_plans)
    with pytest.raises(TypeError, match="bvp must be a BVPResult"):
        su.SwingUp.from_bvp(cart_pole.params, "bvp", rail=1.0, force_limit=1.0)


def test_stored_catch_run_is_what_the_plan_gives(paper):
    # The stored 100 trials (notebook 08) belong to this plan: the same duration on the search's grid,
    # and two of its trials run again now give the stored verdicts and settle times (to two steps of
    # run_trial's 50 Hz grid, which the last bit can move a threshold crossing by).
    from pendulum.analysis.stored_plans import stored_catch_run

    run = stored_catch_run("paper")
    assert run.count >= 100 and run.duration == pytest.approx(paper.duration, abs=1e-12)
    ctl = paper.controller()
    for k, trial in enumerate(catch.perturbed_trials(paper.params, run.count, seed=run.seed)[:2]):
        again = catch.run_trial(paper, trial, ctl, index=k)
        assert again.caught == run.caught[k]
        assert again.settle == pytest.approx(run.settle[k], abs=0.04)


def test_stored_catch_run_refuses_a_stale_file(tmp_path):
    from pendulum.analysis import stored_plans

    with np.load(stored_plans.plan_path("triple").with_name("paper_catch.npz")) as f:
        data = {k: f[k] for k in f.files}
    for field, value in (("key", "0" * 20), ("count", 7), ("params", data["params"] * 1.01)):
        path = tmp_path / f"{field}.npz"
        np.savez(path, **{**data, field: value})
        with pytest.raises(ValueError, match="python -m pendulum.analysis.stored_plans catch-paper"):
            stored_plans.stored_catch_run("paper", path=path)
    with pytest.raises(ValueError, match="name must be one of"):
        stored_plans.stored_catch_run("triple")
