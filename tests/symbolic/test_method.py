"""GibbsAppellMethod against SymPy's KanesMethod on the same inputs (an independent implementation).

Kane's equations and the Gibbs-Appell equations are the same equations
(``-Fr*_r = dS/d(u'_r)``), so with the same bodies, loads, speeds and
constraints, ``mass_matrix``, ``forcing`` and their ``_full`` forms must agree
entry by entry, at any state (on the constraints or off them).
"""
import doctest
import random

import numpy as np
import pytest
import sympy as sm
import sympy.physics.mechanics as me

import pendulum.symbolic.method
from example_systems import chaplygin_sleigh, kanes_method, method_inputs, rolling_disk
from pendulum.symbolic import GibbsAppellMethod
from pendulum.symbolic.gibbs_appell import gibbs_appell_method
from pendulum.symbolic.mechanism import cart_chain

t = me.dynamicsymbols._t
SYSTEMS = {"rolling disk, contact fixed": lambda: rolling_disk(dependent=False),
           "rolling disk, dependent speeds": rolling_disk,
           "Chaplygin sleigh, pushed": lambda: chaplygin_sleigh(thrust=True)}


def _at_random(exprs, seed, rates=()):
    """Every matrix in ``exprs`` as floats, all symbols and dynamic symbols set to one random draw."""
    free = set()
    for e in exprs:
        free |= me.find_dynamicsymbols(e) | (e.free_symbols - {t})
    rng = random.Random(seed)
    values = {s: rng.uniform(-1.4, 1.4) for s in sorted(free - set(rates), key=str)}
    values = {**{r: rng.uniform(-1.4, 1.4) for r in rates}, **values}
    return [np.array(me.msubs(e, values).evalf(), dtype=float) for e in exprs]


def _assert_same(ours, theirs, seeds=(1, 2, 3)):
    for seed in seeds:
        for a, b in zip(_at_random(ours, seed), _at_random(theirs, seed)):
            np.testing.assert_allclose(a, b, rtol=1e-11, atol=1e-11)


@pytest.mark.parametrize("name, route", [
    pytest.param(name, route, marks=[pytest.mark.slow] if (name, route) == ("rolling disk, dependent speeds", "gibbs")
                 else []) for name in SYSTEMS for route in ("partial", "gibbs")])
def test_agrees_with_kanes_method(name, route):
    system = SYSTEMS[name]()
    km = kanes_method(system)
    ga = GibbsAppellMethod(**method_inputs(system))
    ga.form_equations(route)
    assert ga.mass_matrix.shape == km.mass_matrix.shape
    _assert_same([ga.mass_matrix, ga.forcing, ga.mass_matrix_full, ga.forcing_full],
                 [km.mass_matrix, km.forcing, km.mass_matrix_full, km.forcing_full])


def test_sleigh_rhs_agrees_with_kanes_method():
    system = chaplygin_sleigh(thrust=True)
    ga = GibbsAppellMethod(**method_inputs(system))
    ga.form_equations()
    _assert_same([ga.rhs()], [kanes_method(system).rhs()])


def test_routes_agree_symbolically_on_the_sleigh():
    system = chaplygin_sleigh(thrust=True)
    out = {}
    for route in ("partial", "gibbs"):
        ga = GibbsAppellMethod(**method_inputs(system))
        out[route] = (ga.form_equations(route), ga.mass_matrix, ga.forcing)
    for a, b in zip(out["partial"], out["gibbs"]):
        assert (a - b).applyfunc(sm.simplify).is_zero_matrix


def test_sleigh_by_hand():
    # By hand (Neimark and Fufaev): with u1 the blade's speed along B.x and u2 = theta',
    # m (u1' - a u2^2) = F and (Izz + m a^2) u2' + m a u1 u2 = T, the lateral speed zero.
    system = chaplygin_sleigh(thrust=True)
    s = system["symbols"]
    u1, u2 = system["u_ind"]
    ga = GibbsAppellMethod(**method_inputs(system))
    residual = ga.form_equations().xreplace({system["u_dependent"][0]: 0})
    expected = sm.Matrix([s["m"] * (u1.diff(t) - s["a"] * u2**2) - s["F"],
                          (s["Izz"] + s["m"] * s["a"] ** 2) * u2.diff(t) + s["m"] * s["a"] * u1 * u2 - s["T"]])
    assert (residual - expected).applyfunc(sm.simplify).is_zero_matrix
    assert sm.simplify(ga.dependent_speeds[0]) == 0


@pytest.mark.parametrize("route", ["partial", "gibbs"])
@pytest.mark.parametrize("n", [1, 2, 3])
def test_cart_chain_agrees_with_kanes_method_exactly(n, route):
    # The same bodies, loads and speeds (u = q') handed to both methods.
    mech = cart_chain(n)
    ga, _ = gibbs_appell_method(mech)
    ga.form_equations(route)
    km = me.KanesMethod(mech.N, q_ind=ga.q, u_ind=ga.u, kd_eqs=[qd - u for qd, u in zip(mech.qd, ga.u)])
    km.kanes_equations(mech.rigid_bodies, [(where, me.msubs(vec, ga.kindiffdict())) for where, vec in mech.loads])
    assert (ga.mass_matrix_full - km.mass_matrix_full).applyfunc(sm.expand).is_zero_matrix
    assert (ga.forcing_full - km.forcing_full).applyfunc(sm.expand).is_zero_matrix


def test_gibbs_function_keeps_each_body_s_terms():
    system = rolling_disk(dependent=False)
    ga = GibbsAppellMethod(**method_inputs(system))
    (body, _, _), = ga.gibbs_terms()
    assert body is system["bodies"][0]
    S = ga.gibbs_function()
    S_acc = ga.gibbs_function(accelerations_only=True)
    rest = sm.expand(S - S_acc)
    assert not rest.has(*ga.udot) and all(term.has(*ga.udot) for term in sm.Add.make_args(S_acc))
    # Independent of the method: the accelerations' quadratic form in S is the speeds' in the
    # kinetic energy (velocities linear and homogeneous in u, coefficients free of u).
    plain = {a: sm.Dummy() for a in ga.udot}
    plain_u = {u: sm.Dummy() for u in ga.u}
    H_S = sm.hessian(S.xreplace(plain), list(plain.values()))
    T = me.msubs(system["energy"], ga.kindiffdict())
    H_T = sm.hessian(T.xreplace(plain_u), list(plain_u.values()))
    assert (H_S - H_T).applyfunc(sm.simplify).is_zero_matrix


def test_docstring_example():
    assert doctest.testmod(pendulum.symbolic.method, optionflags=doctest.NORMALIZE_WHITESPACE).failed == 0


def test_mass_matrix_before_form_equations_is_an_error():
    ga = GibbsAppellMethod(**method_inputs(chaplygin_sleigh()))
    with pytest.raises(ValueError, match="form_equations"):
        ga.mass_matrix
    with pytest.raises(ValueError, match="route"):
        ga.form_equations("lagrange")


# -- bad input -------------------------------------------------------------------------------

def _sleigh_with(**changes):
    kw = method_inputs(chaplygin_sleigh(thrust=True))
    kw.update(changes)
    return kw


def test_load_on_a_point_outside_the_system():
    kw = _sleigh_with()
    stray = me.Point("Q")  # never located, no velocity
    with pytest.raises(ValueError, match=r"loads\[0\] acts on point Q, which is not part of the system"):
        GibbsAppellMethod(**{**kw, "loads": [(stray, kw["frame"].x)]})
    loose = me.ReferenceFrame("Loose")
    with pytest.raises(ValueError, match=r"loads\[0\] acts on frame Loose, which is not part of the system"):
        GibbsAppellMethod(**{**kw, "loads": [(loose, kw["frame"].z)]})


def test_speed_without_kinematic_equation():
    kw = _sleigh_with()
    extra = me.dynamicsymbols("u9")
    kw["u_ind"] = kw["u_ind"] + [extra]
    kw["u_dependent"], kw["velocity_constraints"] = [], []
    with pytest.raises(ValueError, match=r"speed u9\(t\) has no kinematic equation"):
        GibbsAppellMethod(**kw)


def test_coordinate_without_kinematic_equation():
    kw = _sleigh_with()
    x, y, th = kw["q_ind"]
    u1, u2 = kw["u_ind"]
    kw["kd_eqs"] = [kw["kd_eqs"][0], kw["kd_eqs"][0] + u2, th.diff() - u2]  # y' appears in none
    with pytest.raises(ValueError, match=r"coordinate y\(t\) has no kinematic equation"):
        GibbsAppellMethod(**kw)


def test_velocity_on_an_undeclared_rate():
    system = chaplygin_sleigh(thrust=True)
    kw = method_inputs(system)
    N, P = system["frame"], system["points"]["P"]
    z = me.dynamicsymbols("z")
    lifted = P.locatenew("L", z * N.z)
    lifted.set_vel(N, P.vel(N) + z.diff() * N.z)
    particle = me.Particle("rider", lifted, sm.Symbol("m_r"))
    with pytest.raises(ValueError, match=r"particle 'rider' depends on \['Derivative\(z\(t\), t\)'\]"):
        GibbsAppellMethod(**{**kw, "bodies": system["bodies"] + [particle]})


def test_body_of_another_system():
    # Another sleigh, built again: its frame N is not this system's N, so its bodies have no velocity in it.
    with pytest.raises(ValueError, match=r"body 'sleigh' is not part of the system"):
        GibbsAppellMethod(**_sleigh_with(bodies=chaplygin_sleigh()["bodies"]))


def test_constraints_that_cannot_be_solved_for_the_dependent_speeds():
    kw = _sleigh_with()
    u1 = kw["u_ind"][0]
    kw["velocity_constraints"] = [u1 - 1]  # free of the dependent speed u3
    with pytest.raises(ValueError, match=r"cannot be solved for the dependent speeds \[u3\(t\)\]"):
        GibbsAppellMethod(**kw)


def test_body_listed_twice():
    kw = _sleigh_with()
    with pytest.raises(ValueError, match=r"bodies lists body 'sleigh' twice"):
        GibbsAppellMethod(**{**kw, "bodies": kw["bodies"] * 2})


@pytest.mark.parametrize("change, message", [
    (lambda kw: {"kd_eqs": kw["kd_eqs"][:2]}, r"kd_eqs must hold one kinematic differential equation per "
                                              r"coordinate: got 2 for 3"),
    (lambda kw: {"velocity_constraints": kw["velocity_constraints"] * 2},
     r"velocity_constraints must hold one constraint per dependent speed: got 2 for 1"),
    (lambda kw: {"u_ind": kw["u_ind"] + kw["u_dependent"]}, r"must not repeat a symbol: u3"),
    (lambda kw: {"kd_eqs": [e**2 for e in kw["kd_eqs"]]}, r"kd_eqs must be linear"),
])
def test_mismatched_or_malformed_inputs(change, message):
    kw = _sleigh_with()
    kw.update(change(kw))
    with pytest.raises(ValueError, match=message):
        GibbsAppellMethod(**kw)


def test_wrong_types():
    kw = _sleigh_with()
    with pytest.raises(TypeError, match=r"bodies\[0\] must be a sympy.physics.mechanics RigidBody or Particle"):
        GibbsAppellMethod(**{**kw, "bodies": ["sleigh"]})
    with pytest.raises(TypeError, match=r"loads\[0\] must be a \(Point, Vector\)"):
        GibbsAppellMethod(**{**kw, "loads": [(kw["frame"].x, kw["frame"].x)]})
    with pytest.raises(TypeError, match="frame must be"):
        GibbsAppellMethod(**{**kw, "frame": None})
