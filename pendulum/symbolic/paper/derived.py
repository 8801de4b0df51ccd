"""The quantities of the printed equations, derived from the mechanism by the package's route."""
from __future__ import annotations

import sympy as sm
import sympy.physics.mechanics as me

from pendulum.symbolic.gibbs_appell import angular_momentum_derivative, partial_velocities
from pendulum.symbolic.mechanism import Mechanism
from pendulum.symbolic.paper.symbols import MECH, N

__all__ = ['derived', 'derived_wrenches', 'eq1_terms', 'wrench_route_forces', 'inertia_route_forces', 'term_units']

# -- The same quantities, derived ----------------------------------------------

def _body_of_points(mech):
    """Which body each named point belongs to (the end effector is bar n's tip)."""
    owner = {mech.points["A"]: 0}
    for i in range(1, mech.n + 1):
        owner[mech.points[f"CM{i}"]] = i
        owner[mech.points[f"P{i}"]] = i
    return owner


def derived_wrenches(mech: Mechanism = MECH):
    """The resultant force and moment about the mass centre of each body (paper eqs. 19-21).

    Collected from the mechanism's own list of applied loads: a force at a
    point other than the mass centre adds its moment ``r x F`` about it. The
    motor and spring-damper torques appear with both their action (on the
    bar) and their reaction (on the body before it).

    Parameters
    ----------
    mech : Mechanism

    Returns
    -------
    list of (Vector, Vector)
        ``(F_i, M_i)`` for the cart, bar 1, ..., bar n.
    """
    owner = _body_of_points(mech)
    frames = {body.frame: i for i, body in enumerate(mech.bodies)}
    wrench = [[me.Vector(0), me.Vector(0)] for _ in mech.bodies]
    for point, force in mech.forces:
        i = owner[point]
        wrench[i][0] += force
        wrench[i][1] += point.pos_from(mech.bodies[i].masscenter).cross(force)
    for frame, torque in mech.torques:
        wrench[frames[frame]][1] += torque
    return [tuple(w) for w in wrench]


def eq1_terms(Hdots=None, wrenches=None, mech: Mechanism = MECH):
    """Eq. (1) term by term: each body's contribution to each of the ``n+1`` equations.

    Parameters
    ----------
    Hdots : list of Vector, optional
        ``H'`` of each body about its mass centre, in the order of
        ``mech.bodies``; default the derived ones (pass the printed eqs. 17-18
        to see what they imply).
    wrenches : list of (Vector, Vector), optional
        ``(F_i, M_i)`` about each mass centre; default :func:`derived_wrenches`.
    mech : Mechanism

    Returns
    -------
    inertia, force : list of list of Expr
        ``inertia[i][k] = v_Gi^k . m_i a_Gi + w_i^k . H'_Gi`` (left-hand side)
        and ``force[i][k] = v_Gi^k . F_i + w_i^k . M_Gi`` (right-hand side).
    """
    N = mech.N
    if Hdots is None:
        Hdots = [angular_momentum_derivative(b, N) for b in mech.bodies]
    if wrenches is None:
        wrenches = derived_wrenches(mech)
    for name, value in (("Hdots", Hdots), ("wrenches", wrenches)):
        if len(value) != len(mech.bodies):
            raise ValueError(f"{name} must have one entry per body ({len(mech.bodies)}), got {len(value)}")
    v, w = partial_velocities(mech)
    d = len(mech.qd)
    inertia, force = [], []
    for i, (body, Hd, (F, M)) in enumerate(zip(mech.bodies, Hdots, wrenches)):
        ma = body.mass * body.masscenter.acc(N)
        inertia.append([v[i][k].dot(ma) + w[i][k].dot(Hd) for k in range(d)])
        force.append([v[i][k].dot(F) + w[i][k].dot(M) for k in range(d)])
    return inertia, force


def wrench_route_forces(wrenches, mech: Mechanism = MECH):
    """The right-hand side of eq. (1): ``sum_i v_Gi^k . F_i + w_i^k . M_Gi`` for each ``k``.

    Parameters
    ----------
    wrenches : list of (Vector, Vector)
        ``(F_i, M_i)`` about each body's mass centre, in the order of ``mech.bodies``.
    mech : Mechanism

    Returns
    -------
    sympy.Matrix, shape (n+1, 1)
    """
    _, force = eq1_terms(wrenches=wrenches, mech=mech)
    return sm.Matrix([sum(col, sm.S.Zero) for col in zip(*force)])


def inertia_route_forces(Hdots, mech: Mechanism = MECH):
    """The left-hand side of eq. (1): ``sum_i v_Gi^k . m_i a_Gi + w_i^k . H'_Gi`` for each ``k``.

    Parameters
    ----------
    Hdots : list of Vector
        ``H'`` of each body about its mass centre, in the order of ``mech.bodies``.
    mech : Mechanism

    Returns
    -------
    sympy.Matrix, shape (n+1, 1)
    """
    inertia, _ = eq1_terms(Hdots=Hdots, mech=mech)
    return sm.Matrix([sum(col, sm.S.Zero) for col in zip(*inertia)])


def term_units(expr, mech: Mechanism = MECH):
    """The SI unit of each additive term of ``expr`` (angles are dimensionless).

    A physically meaningful sum has one unit; a typo that drops a time
    derivative shows up as a second one.

    Parameters
    ----------
    expr : Expr
        In the symbols of ``mech`` (coordinates, their derivatives, lengths,
        masses, gravity).
    mech : Mechanism

    Returns
    -------
    tuple of Expr
        Products of ``sympy.physics.units`` quantities, one per distinct unit,
        sorted by their text (so that printing them is reproducible).
    """
    from sympy.physics import units as u

    s = mech.symbols
    unit = {s["g"]: u.m / u.s**2, s["ma"]: u.kg}
    for m, l in zip(s["m"], s["l"]):
        unit[m], unit[l] = u.kg, u.m
    for i, (q, qd, qdd) in enumerate(zip(mech.q, mech.qd, mech.qdd)):
        length = u.m if i == 0 else 1
        unit[qdd], unit[qd], unit[q] = length / u.s**2, length / u.s, length
    out = set()
    for term in sm.Add.make_args(sm.expand(expr)):
        # trigonometric factors are dimensionless; the derivatives go before the coordinates
        term = term.replace(lambda e: isinstance(e, sm.sin | sm.cos), lambda e: sm.S.One)
        for sym in sorted(unit, key=lambda a: -sm.count_ops(a)):
            term = term.xreplace({sym: unit[sym]})
        out.add(term.as_coeff_Mul()[1])
    return tuple(sorted(out, key=str))


def derived(quantity, mech: Mechanism = MECH):
    """The package's value of a quantity the paper prints (see :data:`EQUATIONS`).

    Parameters
    ----------
    quantity : str
        ``v_A, v_CM1, v_B, v_CM2, w_A, w_CM1, w_CM2, a_A, a_CM1, a_B, a_CM2,
        J_CM1, J_CM2, H'_CM1, H'_CM2, F_A, M_A, F_CM1, M_CM1, F_CM2, M_CM2``.
    mech : Mechanism

    Returns
    -------
    Vector or Expr
    """
    names = {"A": "A", "B": "P1", "CM1": "CM1", "CM2": "CM2"}
    bodies = {"A": 0, "CM1": 1, "CM2": 2}
    kind, _, where = quantity.partition("_")
    if kind in ("v", "a") and where in names:
        point = mech.points[names[where]]
        return point.vel(mech.N) if kind == "v" else point.acc(mech.N)
    if where in bodies:
        body = mech.bodies[bodies[where]]
        if kind == "w":
            return body.frame.ang_vel_in(mech.N)
        if kind == "J" and where != "A":
            return body.inertia.dot(mech.N.z).dot(mech.N.z)
        if kind == "H'":
            return angular_momentum_derivative(body, mech.N)
        if kind in ("F", "M"):
            F, M = derived_wrenches(mech)[bodies[where]]
            return F if kind == "F" else M
    raise ValueError(f"unknown quantity {quantity!r}; known: v_/a_ of A, B, CM1, CM2; "
                     "w_, H'_, F_, M_ of A, CM1, CM2; J_ of CM1, CM2")
