"""MultibodyModel: numbers for any mechanism, checked by conservation laws, constraints and known results."""
import subprocess
import sys

import numpy as np
import pytest
import sympy.physics.mechanics as me

import pendulum as pd
from example_systems import chaplygin_sleigh, kanes_method, method_inputs, rolling_disk
from pendulum import IntegrationError
from pendulum.multibody import MultibodyModel
from pendulum.symbolic import GibbsAppellMethod
from pendulum.symbolic.gibbs_appell import gibbs_appell_method
from pendulum.symbolic.mechanism import cart_chain


@pytest.fixture(scope="module")
def disk():
    system = rolling_disk()
    s = system["symbols"]
    ga = GibbsAppellMethod(**method_inputs(system))
    ga.form_equations()
    energy = me.msubs(system["energy"] + system["potential"], ga.kindiffdict())
    return MultibodyModel(ga, {s["m"]: 2.0, s["g"]: 9.81, s["r"]: 0.3}, outputs={"energy": energy}), s


@pytest.fixture(scope="module")
def sleigh():
    system = chaplygin_sleigh(thrust=True)
    s = system["symbols"]
    ga = GibbsAppellMethod(**method_inputs(system))
    energy = me.msubs(system["energy"], ga.kindiffdict())
    model = MultibodyModel(ga, {"m": 1.5, "a": 0.4, "I_zz": 0.2}, inputs=[s["F"], s["T"]],
                           outputs={"energy": energy})
    return model, system


def test_import_pendulum_imports_neither_this_module_nor_sympy():
    script = ("import sys, pendulum\n"
              "assert 'pendulum.multibody' not in sys.modules\n"
              "import pendulum.multibody\n"
              "assert 'sympy' not in sys.modules, 'pendulum.multibody imported sympy'")
    subprocess.run([sys.executable, "-c", script], check=True)


def test_rolling_disk_conserves_energy_and_keeps_rolling(disk):
    model, _ = disk
    # Leaning, spinning and turning: a general motion, not a special one.
    y0 = model.complete_state([0.3, 0.2, 0.0, 0.1, -0.2], [0.5, 6.0, 1.0])
    sol = model.simulate(y0, (0.0, 3.0), t_eval=np.linspace(0, 3, 301))
    E = model.output("energy", sol.y)
    # Nothing dissipates (rolling forces do no work): E is constant to the integrator's tolerance.
    assert np.ptp(E) < 1e-8 * abs(E[0])
    # The dependent speeds are states of their own; the differentiated constraints keep them on.
    assert np.abs(model.constraint_residual(sol.y)).max() < 1e-8
    assert np.ptp(sol.y[1]) > 0.01  # it did lean and move


def test_sleigh_conserves_energy_and_never_slides(sleigh):
    model, _ = sleigh
    y0 = model.complete_state([0.0, 0.0, 0.3], [1.0, 2.0])
    sol = model.simulate(y0, (0.0, 10.0), t_eval=np.linspace(0, 10, 201))
    E = model.output("energy", sol.y)
    assert np.ptp(E) < 1e-8 * E[0]
    assert np.abs(sol.y[-1]).max() < 1e-8  # the lateral speed u3 (the constraint here is u3 = 0)
    # Chaplygin's result: the sleigh ends up going straight (u2 -> 0) with all the energy in u1 > 0
    # (the mass centre ahead of the blade, a > 0): u1 -> sqrt(2 E / m).
    assert abs(sol.y[4, -1]) < 0.05 and np.isclose(sol.y[3, -1], np.sqrt(2 * E[0] / 1.5), rtol=1e-3)


def test_sleigh_inputs_as_a_feedback_law(sleigh):
    model, _ = sleigh
    y0 = model.complete_state([0.0, 0.0, 0.0], [0.0, 0.0])
    # A constant push F = 3 N along the blade from rest: u1 = F t / m, no turning.
    sol = model.simulate(y0, (0.0, 2.0), r=lambda t, y: [3.0, 0.0], t_eval=[2.0])
    np.testing.assert_allclose(sol.y[3, -1], 3.0 * 2.0 / 1.5, rtol=1e-9)
    np.testing.assert_allclose(model.simulate(y0, (0.0, 2.0), r=[3.0, 0.0], t_eval=[2.0]).y, sol.y,
                               rtol=1e-12, atol=1e-12)


def test_rolling_disk_critical_speed(disk):
    # Upright rolling in a straight line is a steady motion (the spin angle and the contact point move).
    # Its classical stability bound for a uniform thin disk (I = m r^2/4 across, m r^2/2 about the axle):
    # spin rate Omega^2 > g / (3 r) (e.g. Neimark and Fufaev, Dynamics of Nonholonomic Systems).
    model, _ = disk
    g, r = 9.81, 0.3
    critical = np.sqrt(g / (3 * r))

    def largest_growth(omega):
        y = model.complete_state([0.0, 0.0, 0.0, 0.0, 0.0], [0.0, omega, 0.0])
        A, B = model.linearize(y)
        assert B.shape == (8, 0)
        return np.linalg.eigvals(A).real.max()

    assert largest_growth(0.97 * critical) > 1e-3
    assert largest_growth(1.03 * critical) < 1e-9
    assert largest_growth(0.0) > 1.0  # at rest it falls over


def test_linearize_and_lqr_match_the_cart_chain_model():
    # The same cart with one bar through the general route and through the package's generated code.
    mech = cart_chain(1)
    ga, _ = gibbs_appell_method(mech)
    p = pd.paper_bars(1)
    s = mech.symbols
    constants = {s["g"]: p.g, s["ma"]: p.ma, s["m"][0]: p.m[0], s["l"][0]: p.l[0], s["k"][0]: p.k[0],
                 s["b"][0]: p.b[0]}
    model = MultibodyModel(ga, constants, inputs=mech.inputs)
    up = pd.upright(1)
    A, B = model.linearize(up)
    A_ref, B_ref = pd.linearize(up, p)
    np.testing.assert_allclose(A, A_ref, rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(B[:, :1], np.asarray(B_ref)[:, :1], rtol=1e-10, atol=1e-10)
    # LQR on the cart force alone: build the model with that one input.
    others_zero = {s["M"][0]: 0.0, s["Me"]: 0.0, s["Fex"]: 0.0, s["Fey"]: 0.0}
    force_only = MultibodyModel(ga, constants | others_zero, inputs=[s["Fk"]])
    K, S, E = force_only.lqr(up)
    K_ref, S_ref, E_ref = pd.lqr_gain(up, p)
    np.testing.assert_allclose(K, K_ref, rtol=1e-8)
    np.testing.assert_allclose(np.sort_complex(E), np.sort_complex(E_ref), rtol=1e-8)
    np.testing.assert_allclose(force_only.rhs(0.0, up + 0.1), pd.rhs(0.0, up + 0.1, p), rtol=1e-12, atol=1e-12)


# -- bad input ---------------------------------------------------------------------------------

def test_constants_must_be_complete_known_and_in_range():
    system = chaplygin_sleigh()
    ga = GibbsAppellMethod(**method_inputs(system))
    with pytest.raises(ValueError, match="constants: no value for a"):
        MultibodyModel(ga, {"m": 1.0, "I_zz": 0.2})
    with pytest.raises(ValueError, match="constants: mass is not a constant of the equations"):
        MultibodyModel(ga, {"m": 1.0, "a": 0.4, "I_zz": 0.2, "mass": 1.0})
    # m is declared positive: zero or less is no mass.
    with pytest.raises(ValueError, match=r"constants\[m\] must be > 0"):
        MultibodyModel(ga, {"m": 0.0, "a": 0.4, "I_zz": 0.2})
    with pytest.raises(ValueError, match=r"constants\[a\] must be finite"):
        MultibodyModel(ga, {"m": 1.0, "a": float("nan"), "I_zz": 0.2})


def test_states_inputs_and_options_are_checked(sleigh):
    model, _ = sleigh
    y0 = model.complete_state([0.0, 0.0, 0.3], [1.0, 2.0])
    with pytest.raises(ValueError, match="y0"):
        model.simulate(y0[:4], (0.0, 1.0))
    off = y0.copy()
    off[-1] = 0.5  # sliding sideways
    with pytest.raises(ValueError, match="y0 violates the velocity constraints by 0.5"):
        model.simulate(off, (0.0, 1.0))
    with pytest.raises(ValueError, match=r"r must be 2 finite numbers \(inputs F, T\)"):
        model.rhs(0.0, y0, [1.0])
    with pytest.raises(ValueError, match="method"):
        model.simulate(y0, (0.0, 1.0), method="Euler")
    with pytest.raises(ValueError, match="states must be distinct indices"):
        model.lqr(y0, states=[0, 0], equilibrium="ignore")
    with pytest.raises(ValueError, match=r"Q must be a finite \(5, 5\) matrix"):
        model.lqr(y0, Q=np.eye(2), equilibrium="ignore")


def test_integration_ends_in_bounded_time_with_an_error(sleigh):
    model, _ = sleigh
    y0 = model.complete_state([0.0, 0.0, 0.3], [1.0, 2.0])
    with pytest.raises(IntegrationError, match="time limit"):
        model.simulate(y0, (0.0, 1e6), time_limit=0.2)
    with pytest.raises(IntegrationError, match=r"at t = 0.5.*r\(t, y\) must be 2 finite numbers"):
        model.simulate(y0, (0.0, 1.0), r=lambda t, y: [np.inf, 0.0] if t > 0.5 else [0.0, 0.0])
    with pytest.raises(ValueError, match="lqr needs inputs"):
        MultibodyModel(GibbsAppellMethod(**method_inputs(chaplygin_sleigh())),
                       {"m": 1.0, "a": 0.4, "I_zz": 0.2}).lqr(y0)


def test_a_kanes_method_gives_the_same_model(sleigh):
    # KanesMethod on the same inputs is an independent derivation of the same equations.
    model, system = sleigh
    from_kane = MultibodyModel(kanes_method(system), {"m": 1.5, "a": 0.4, "I_zz": 0.2},
                               inputs=[system["symbols"]["F"], system["symbols"]["T"]])
    y = model.complete_state([0.3, -0.2, 0.7], [1.1, -0.4])
    np.testing.assert_allclose(from_kane.complete_state([0.3, -0.2, 0.7], [1.1, -0.4]), y, atol=1e-14)
    np.testing.assert_allclose(from_kane.rhs(0.0, y, [0.3, -0.5]), model.rhs(0.0, y, [0.3, -0.5]),
                               rtol=1e-12, atol=1e-12)
    # A moving state, not an equilibrium: the two Jacobians are compared, not a linear model used.
    A, B = model.linearize(y, [0.3, -0.5], equilibrium="ignore")
    A_k, B_k = from_kane.linearize(y, [0.3, -0.5], equilibrium="ignore")
    np.testing.assert_allclose(A, A_k, rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(B, B_k, rtol=1e-10, atol=1e-10)


def test_plant_is_the_model_for_python_control(sleigh):
    import control

    model, _ = sleigh
    plant = model.plant()
    y = model.complete_state([0.3, -0.2, 0.7], [1.1, -0.4])
    np.testing.assert_allclose(plant.dynamics(0.0, y, [0.3, -0.5]), model.rhs(0.0, y, [0.3, -0.5]), rtol=1e-14)
    assert plant.state_labels == list(model.state_names) and plant.input_labels == ["F", "T"]
    # python-control's numerical Jacobian of the plant against the model's symbolic one (full state).
    lin = control.linearize(plant, y, [0.3, -0.5])
    A, B = model.linearize(y, [0.3, -0.5], equilibrium="ignore")
    np.testing.assert_allclose(lin.A[:5, :5] + lin.A[:5, 5:] @ model_dep_jacobian(model, y), A, atol=1e-5)
    np.testing.assert_allclose(lin.B[:5], B, atol=1e-6)


def model_dep_jacobian(model, y, h=1e-6):
    """d(u_dependent)/d[q, u_ind] by central differences (to reduce the full Jacobian independently)."""
    k = model.n_q + model.n_independent
    cols = []
    for j in range(k):
        e = np.zeros(model.n_q + model.n_u)
        e[j] = h
        cols.append((model.dependent_speeds(y + e) - model.dependent_speeds(y - e)) / (2 * h))
    return np.array(cols).T
