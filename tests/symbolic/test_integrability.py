"""pendulum.symbolic.integrability: which velocity constraints integrate (Frobenius, Chow), held against
cases decided by hand, and the two-wheeled robot's rolling constraints (issue 29: one combination of three
integrates, two are non-holonomic)."""
import pytest
import sympy as sm
import sympy.physics.mechanics as me

from pendulum.symbolic.integrability import (accessible_directions, allowed_directions, constraint_count,
                                             constraint_matrix, generic_rank, lie_bracket, potential)

T = me.dynamicsymbols._t


def test_robot_one_combination_integrates_two_do_not():
    from pendulum.symbolic.robot import two_wheeled_robot

    rb = two_wheeled_robot()
    x, y, psi, theta, phi_L, phi_R = rb.q
    r, d = (s for s in rb.params if s.name in ("r", "d"))
    count = constraint_count(rb.rolling, rb.q)
    assert (count.coordinates, count.constraints, count.accessible) == (6, 3, 5)
    assert (count.holonomic, count.nonholonomic) == (1, 2)
    # By hand: right forward minus left forward, 2 d psi' = r (phi_R' - phi_L'), x and y drop out and the
    # coefficients are constant: h = 2 d psi - r (phi_R - phi_L) stays constant.
    difference = sm.expand(rb.rolling[1] - rb.rolling[0])
    assert difference == sm.expand(2 * d * psi.diff(T) - r * (phi_R.diff(T) - phi_L.diff(T)))
    (form,), (h,) = count.combinations, count.potentials
    hand = sm.Matrix([[0, 0, 2 * d, 0, r, -r]])
    ratio = sm.simplify(form[2] / hand[2])
    assert (form - ratio * hand).applyfunc(sm.simplify).is_zero_matrix
    assert sm.simplify(h.diff(T) - (form * sm.Matrix([qi.diff(T) for qi in rb.q]))[0]) == 0
    # The sideways constraint alone is not integrable: x' sin(psi) - y' cos(psi) = 0 as a one-form w in
    # (x, y, psi) has w ^ dw = -(sin^2 + cos^2) dx dy dpsi != 0 (by hand).
    w = [-sm.sin(psi), sm.cos(psi), 0]
    dw = sm.Matrix(3, 3, lambda i, j: sm.diff(w[j], [x, y, psi][i]) - sm.diff(w[i], [x, y, psi][j]))
    w_dw = w[0] * dw[1, 2] + w[1] * dw[2, 0] + w[2] * dw[0, 1]
    assert sm.simplify(w_dw) == -1


def test_rolling_coin_is_fully_nonholonomic():
    # A coin rolling upright: x' = r cos(psi) phi', y' = r sin(psi) phi'. Brackets reach all four directions
    # (the textbook example of Chow's theorem), so neither constraint integrates.
    x, y, psi, phi = me.dynamicsymbols("x y psi phi")
    r = sm.Symbol("r", positive=True)
    c = [x.diff(T) - r * sm.cos(psi) * phi.diff(T), y.diff(T) - r * sm.sin(psi) * phi.diff(T)]
    count = constraint_count(c, [x, y, psi, phi])
    assert (count.accessible, count.holonomic, count.nonholonomic) == (4, 0, 2)
    assert count.combinations == ()


def test_holonomic_constraints_are_found_integrable():
    # A bead on a circle of radius R, written through rates: x x' + y y' = 0 integrates to x^2 + y^2 = const;
    # and a wheel rolling on a line, x' = r phi': both holonomic, nothing is reachable by loops.
    x, y, phi = me.dynamicsymbols("x y phi")
    r = sm.Symbol("r", positive=True)
    count = constraint_count([x * x.diff(T) + y * y.diff(T)], [x, y])
    assert (count.holonomic, count.nonholonomic) == (1, 0)
    h = count.potentials[0]
    assert sm.simplify(h / (x**2 + y**2)).is_number                 # x^2 + y^2, up to a factor
    count = constraint_count([x.diff(T) - r * phi.diff(T)], [x, phi])
    assert (count.holonomic, count.nonholonomic) == (1, 0)
    assert sm.simplify(count.potentials[0].diff(x) / count.potentials[0].diff(phi) + 1 / r) == 0


def test_lie_bracket_by_hand():
    # [g1, g2] for the unicycle in (x, y, psi): drive g1 = (cos, sin, 0), turn g2 = (0, 0, 1):
    # dg2/dq g1 - dg1/dq g2 = 0 - (-sin, cos, 0) = (sin, -cos, 0).
    x, y, psi = me.dynamicsymbols("x y psi")
    g1, g2 = sm.Matrix([sm.cos(psi), sm.sin(psi), 0]), sm.Matrix([0, 0, 1])
    assert lie_bracket(g1, g2, [x, y, psi]) == sm.Matrix([sm.sin(psi), -sm.cos(psi), 0])
    assert len(accessible_directions([g1, g2], [x, y, psi])) == 3
    assert generic_rank([g1, g2, lie_bracket(g1, g2, [x, y, psi])]) == 3


def test_potential_of_closed_forms_and_after_dividing_by_an_entry():
    x, y = sm.symbols("x y")
    # y dx + x dy = d(x y): closed as it is.
    assert sm.simplify(potential([y, x], [x, y]) - x * y) == 0
    # y dx + y^2 dy... : y (dx + y dy) is not closed (d(y)/dy = 1 != d(y^2)/dx = 0); divided by its first entry
    # y it is dx + y dy = d(x + y^2/2).
    assert sm.simplify(potential([y, y**2], [x, y]) - (x + y**2 / 2)) == 0
    # y dx - x dy needs the factor 1/y^2, not an entry: the tool says it found none.
    assert potential([y, -x], [x, y]) is None


@pytest.mark.parametrize("bad, error", [
    (lambda q: constraint_matrix([q[0].diff(T) ** 2], q), ValueError),        # not linear in the rates
    (lambda q: constraint_matrix([q[0].diff(T) + 1], q), ValueError),         # not homogeneous
    (lambda q: constraint_count(q[0].diff(T), q), TypeError),                 # not a sequence
    (lambda q: constraint_count([q[0].diff(T)], q[0]), TypeError),            # q not a sequence
    (lambda q: accessible_directions([], q, max_depth=-1), ValueError),
    (lambda q: allowed_directions(sm.eye(2)), ValueError),                    # nothing may move
])
def test_bad_input_is_refused_clearly(bad, error):
    q = me.dynamicsymbols("a b")
    with pytest.raises(error):
        bad(q)
