"""The paper as printed: its tables and equations typed as SymPy, and its errata against the derivation.

Notebooks 00-02 and ``tests/symbolic/test_paper.py`` hold the printed text against the
model the package derives (:func:`derived`), so the printed text is typed once,
here. Each expression keeps the paper's slips; where a slip is a row of
:data:`ERRATA`, :data:`EQUATIONS` also holds the *minimal* correction of the
print, so that a check can show both that the print disagrees with the
derivation and that the corrected print agrees with it.

The symbols are those of :func:`pendulum.symbolic.mechanism.cart_chain` for ``n = 2``
(the paper's ``gamma_[1]`` is ``gamma_1``, its unit vectors ``(i), (j), (k)``
are ``N.x, N.y, N.z``). The paper's spring-damper torques ``MI1, MI2`` (eqs.
20-21) are the symbols :data:`Ml1`, :data:`Ml2`; the package's reading of them
is :data:`SPRING_DAMPER` (the paper does not print one; see the erratum
``spring-damper-law``).

Each :class:`Erratum` says which equation, what is printed, what the code
derives, and what follows. Notebooks show :data:`ERRATA` as a table and prove
each row with a cell that would fail if the erratum were not real; tests refer
to rows by ``key``. Where an erratum changes a simulation, the paper-as-printed
variant is offered by an explicit function here (for example
:func:`paper_eq21_loads`), never by a hidden switch in the model.

Importing this module imports SymPy (``import pendulum`` alone does not).
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sm
import sympy.physics.mechanics as me

from pendulum.symbolic.gibbs_appell import angular_momentum_derivative, partial_velocities
from pendulum.symbolic.mechanism import Mechanism, cart_chain

__all__ = [
    "MECH", "N", "SPRING_DAMPER", "ABSOLUTE_SPRING_DAMPER", "Ml1", "Ml2", "TABLE1", "table1_rows",
    "TABLE2", "TABLE2_ROWS", "derived_table2", "Equation", "EQUATIONS", "equation", "derived",
    "derived_wrenches", "eq1_terms", "wrench_route_forces", "inertia_route_forces", "term_units",
    "eq10", "EQ13_LATEX", "EQ13_RATES_ONLY", "tidy", "components", "difference", "agrees",
    "Erratum", "ERRATA", "erratum", "errata_table", "paper_eq21_loads",
]

#: The paper's mechanism: a cart and two bars.
MECH = cart_chain(2)
N = MECH.N
_i, _j, _k = N.x, N.y, N.z
_s = MECH.symbols
x, gamma1, gamma2 = MECH.q
xd, gamma1d, gamma2d = MECH.qd
xdd, gamma1dd, gamma2dd = MECH.qdd
g = _s["g"]
m1, m2 = _s["m"]
l1, l2 = _s["l"]
k1, k2 = _s["k"]
b1, b2 = _s["b"]
Fk, Me, Fex, Fey = _s["Fk"], _s["Me"], _s["Fex"], _s["Fey"]
M1, M2 = _s["M"]
#: The spring-damper torques of joints 1 and 2, the paper's ``MI1``, ``MI2``.
Ml1, Ml2 = sm.symbols("M_l1 M_l2")

#: The package's reading of the spring-damper torques: each acts on the
#: relative angle of its joint (the cart does not rotate), relaxed when the
#: chain hangs straight. This is what :func:`pendulum.symbolic.mechanism.cart_chain` models.
SPRING_DAMPER = {
    Ml1: k1 * gamma1 + b1 * gamma1d,
    Ml2: k2 * (gamma2 - gamma1) + b2 * (gamma2d - gamma1d),
}
#: The other reading the paper's text allows: joint 2's spring-damper acting on
#: bar 2's absolute angle. Shown only to demonstrate that the readings differ.
ABSOLUTE_SPRING_DAMPER = {
    Ml1: k1 * gamma1 + b1 * gamma1d,
    Ml2: k2 * gamma2 + b2 * gamma2d,
}


# -- Table 1 ---------------------------------------------------------------

#: Table 1 as printed: (symbol, meaning, unit) and where the package keeps the
#: quantity: ``("Parameters", field)``, ``("Loads", field)`` or ``("model", text)``.
#: The values are *not* typed here: :func:`table1_rows` reads them from a
#: :class:`pendulum.Parameters` (``pendulum.PAPER`` holds the printed ones).
TABLE1 = (
    ("g", "Gravity", "m/s^2", ("Parameters", "g")),
    ("ma", "Mass of the cart", "kg", ("Parameters", "ma")),
    ("m1", "Mass of the first bar", "kg", ("Parameters", "m1")),
    ("m2", "Mass of the second bar", "kg", ("Parameters", "m2")),
    ("l1", "Length of the first bar", "m", ("Parameters", "l1")),
    ("l2", "Length of the second bar", "m", ("Parameters", "l2")),
    ("Fk", "Force applied on the cart", "N", ("Loads", "Fk")),
    ("M1", "Motor Torque applied between the cart and the first bar", "N m", ("Loads", "M1")),
    ("M11", "Spring and Damper Torque applied between the cart and the first bar", "N m",
     ("model", "k1*gamma1 + b1*gamma1dot")),
    ("M2", "Motor Torque applied between the first bar and the second", "N m", ("Loads", "M2")),
    ("M12", "Spring and Damper Torque applied between the first bar and the second", "N m",
     ("model", "k2*(gamma2 - gamma1) + b2*(gamma2dot - gamma1dot)")),
    ("k11", "Spring constant between the cart and the first bar", "N m/rad", ("Parameters", "k1")),
    ("b11", "Damping coefficient between the cart and the first bar", "N m s/rad", ("Parameters", "b1")),
    ("k12", "Spring constant between the first bar and the second", "N m/rad", ("Parameters", "k2")),
    ("b12", "Damping coefficient between the first bar and the second", "N m s/rad", ("Parameters", "b2")),
    ("Fex", "Force Applied on the x0 direction on the end effector", "N", ("Loads", "Fex")),
    ("Fey", "Force Applied on the y0 direction on the end effector", "N", ("Loads", "Fey")),
    ("Me", "Torque applied on the end effector", "N m", ("Loads", "Me")),
)

#: The entries Table 1 gives a number for; the others are "NA" (set per case).
_TABLE1_NUMBERS = ("g", "ma", "m1", "m2", "l1", "l2")


def table1_rows(params):
    """Table 1 with the values taken from ``params``.

    Parameters
    ----------
    params : Parameters
        Normally ``pendulum.PAPER``.

    Returns
    -------
    list of list of str
        ``[symbol, meaning, value, unit, package name]`` per row; entries the
        paper leaves "NA" say so, with the package's default where it has one.
    """
    rows = []
    for symbol, meaning, unit, (kind, name) in TABLE1:
        if kind == "Parameters" and name in _TABLE1_NUMBERS:
            value = f"{getattr(params, name):g}"
        elif kind == "Parameters":
            value = f"NA ({getattr(params, name):g} here)"
        elif kind == "Loads":
            value = "NA (per case)"
        else:
            value = "NA (from k, b)"
        where = f"{kind}.{name}" if kind != "model" else name
        rows.append([symbol, meaning, value, unit, where])
    return rows


# -- Table 2 ---------------------------------------------------------------

#: The rows of Table 2, each with the body (index in ``MECH.bodies``) and
#: whether it is a linear or an angular partial velocity.
TABLE2_ROWS = (("v_A", 0, "v"), ("v_CM1", 1, "v"), ("v_CM2", 2, "v"), ("w_CM1", 1, "w"), ("w_CM2", 2, "w"))

#: Table 2 (partial velocities) as printed: row -> [k=1 (xdot), k=2 (gamma1dot), k=3 (gamma2dot)].
TABLE2 = {
    "v_A": [1 * _i, 0 * _i, 0 * _i],
    "v_CM1": [1 * _i, l1 / 2 * sm.cos(gamma1) * _i + l1 / 2 * sm.sin(gamma1) * _j, 0 * _i],
    "v_CM2": [1 * _i, l1 * sm.cos(gamma1) * _i + l1 * sm.sin(gamma1) * _j,
              l2 / 2 * sm.cos(gamma2) * _i + l2 / 2 * sm.sin(gamma2) * _j],
    "w_CM1": [0 * _k, 1 * _k, 0 * _k],
    "w_CM2": [0 * _k, 0 * _k, 1 * _k],
}


def derived_table2(mech: Mechanism = MECH):
    """Table 2 regenerated from the mechanism (paper eqs. 8-9).

    Returns
    -------
    dict
        Same keys and layout as :data:`TABLE2`.
    """
    v, w = partial_velocities(mech)
    out = {}
    for name, body, kind in TABLE2_ROWS:
        out[name] = list((v if kind == "v" else w)[body])
    return out


# -- Printed equations -------------------------------------------------------

@dataclass(frozen=True)
class Equation:
    """One printed equation (or one quantity of a multi-line equation).

    Attributes
    ----------
    label : str
        The paper's equation number, e.g. ``"(12)"``.
    quantity : str
        Key for :func:`derived`, e.g. ``"a_CM1"``.
    latex : str
        The quantity's name in LaTeX.
    printed : Vector or Expr
        As printed (unit vectors ``(i), (j), (k)`` are ``N.x, N.y, N.z``).
    corrected : Vector or Expr or None
        The smallest edit of the print that agrees with the derivation, when
        the print is wrong; ``None`` when it is right.
    errata : tuple of str
        Keys of the rows of :data:`ERRATA` that explain the
        difference (empty when the print is right).
    """

    label: str
    quantity: str
    latex: str
    printed: object
    corrected: object = None
    errata: tuple = ()


def _a_cm1(rate):
    # eq. (12) with the tangential term's rate as given
    return ((xdd + rate * l1 / 2 * sm.cos(gamma1) + gamma1d**2 * l1 / 2 * (-sm.sin(gamma1))) * _i
            + (rate * l1 / 2 * sm.sin(gamma1) + gamma1d**2 * l1 / 2 * sm.cos(gamma1)) * _j)


def _a_cm2(rate1, rate2, l_centripetal):
    # eq. (13), parenthesised the only way that balances (see EQ13_LATEX)
    return ((xdd + rate1 * l1 * sm.cos(gamma1) + gamma1d**2 * l_centripetal * (-sm.sin(gamma1))
             + rate2 * l2 / 2 * sm.cos(gamma2) + gamma2d**2 * l2 / 2 * (-sm.sin(gamma2))) * _i
            + (rate1 * l1 * sm.sin(gamma1) + gamma1d**2 * l1 * sm.cos(gamma1)
               + rate2 * l2 / 2 * sm.sin(gamma2) + gamma2d**2 * l2 / 2 * sm.cos(gamma2)) * _j)


def _tip_moment(arm):
    # eq. (21)'s moment about CM2
    # unevaluated, so that the print is displayed as printed (SymPy would write sin(gamma2), cos(gamma2))
    return (-M2 - Ml2 + Me + arm * Fey * sm.sin(sm.pi - gamma2, evaluate=False)
            + arm * Fex * sm.sin(sm.pi / 2 - gamma2, evaluate=False)) * _k


#: Every printed equation of the paper's kinematics and kinetics (eqs. 2-7,
#: 11-13, 16-21), in the paper's order.
EQUATIONS = (
    Equation("(2)", "v_A", r"v_A", xd * _i + 0 * _j),
    Equation("(3)", "v_CM1", r"v_{CM1}",
             (xd + gamma1d * l1 / 2 * sm.cos(gamma1)) * _i + (gamma1d * l1 / 2 * sm.sin(gamma1)) * _j),
    Equation("(4)", "v_B", r"v_B",
             (xd + gamma1d * l1 * sm.cos(gamma1)) * _i + (gamma1d * l1 * sm.sin(gamma1)) * _j),
    Equation("(4)", "v_CM2", r"v_{CM2}",
             (xd + gamma1d * l1 * sm.cos(gamma1) + gamma2d * l2 / 2 * sm.cos(gamma2)) * _i
             + (gamma1d * l1 * sm.sin(gamma1) + gamma2d * l2 / 2 * sm.sin(gamma2)) * _j),
    Equation("(5)", "w_A", r"w_A", 0 * _k),
    Equation("(6)", "w_CM1", r"w_{CM1}", gamma1d * _k),
    Equation("(7)", "w_CM2", r"w_{CM2}", gamma2d * _k),
    Equation("(11)", "a_A", r"a_A", xdd * _i),
    Equation("(12)", "a_CM1", r"a_{CM1}", _a_cm1(gamma1d), _a_cm1(gamma1dd), ("eq12-angular-acceleration",)),
    Equation("(13)", "a_CM2", r"a_{CM2}", _a_cm2(gamma1d, gamma2d, l2), _a_cm2(gamma1dd, gamma2dd, l1),
             ("eq12-angular-acceleration", "eq13-l2-for-l1", "eq13-parentheses")),
    Equation("(16)", "J_CM1", r"J_{CM1}", sm.Rational(1, 12) * m1 * l1**2 * _k,
             sm.Rational(1, 12) * m1 * l1**2, ("eq16-inertia-vector",)),
    Equation("(16)", "J_CM2", r"J_{CM2}", sm.Rational(1, 12) * m2 * l2**2 * _k,
             sm.Rational(1, 12) * m2 * l2**2, ("eq16-inertia-vector",)),
    # J_CM from eq. (16) (its scalar part)
    Equation("(17)", "H'_CM1", r"H'_{CM1}", sm.Rational(1, 12) * m1 * l1**2 * gamma1d * _k,
             sm.Rational(1, 12) * m1 * l1**2 * gamma1dd * _k, ("eq17-18-angular-acceleration",)),
    Equation("(18)", "H'_CM2", r"H'_{CM2}", sm.Rational(1, 12) * m2 * l2**2 * gamma2d * _k,
             sm.Rational(1, 12) * m2 * l2**2 * gamma2dd * _k, ("eq17-18-angular-acceleration",)),
    Equation("(19)", "F_A", r"\sum F_{A}", Fk * _i + 0 * _j),
    Equation("(19)", "M_A", r"\sum M_{A}", 0 * _k, (M1 + Ml1) * _k, ("eq19-cart-reaction",)),
    Equation("(20)", "F_CM1", r"\sum F_{CM1}", 0 * _i - m1 * g * _j),
    Equation("(20)", "M_CM1", r"\sum M_{CM1}", (M2 + Ml2 - M1 - Ml1) * _k),
    Equation("(21)", "F_CM2", r"\sum F_{CM2}", Fex * _i + (Fey - m2 * g) * _j),
    Equation("(21)", "M_CM2", r"\sum M_{CM2}", _tip_moment(l2), _tip_moment(l2 / 2), ("eq21-tip-moment-arm",)),
)

EQ13_RATES_ONLY = _a_cm2(gamma1dd, gamma2dd, l2)
"""Eq. (13) with only the rates corrected (``gamma_dot -> gamma_ddot``): still
wrong by the ``l2``-for-``l1`` slip of erratum ``eq13-l2-for-l1``."""

#: Eq. (13) as printed in the paper's LaTeX source, verbatim; its parentheses
#: do not balance (erratum ``eq13-parentheses``).
EQ13_LATEX = (
    r"a_{CM2} = (\ddot{x} + \dot{\gamma}_{[1]} * l1 * \cos(\gamma_{[1]}) + \dot{\gamma}_{[1]}^2 * l2 * "
    r"(-\sin(\gamma_{[1]})) + (\dot{\gamma}_{[2]} * l2/2 * \cos(\gamma_{[2]}) + \dot{\gamma}_{[2]}^2 * "
    r"l2/2 * (-\sin(\gamma_{[2]})))(i) + (\dot{\gamma}_{[1]} * l1 * \sin(\gamma_{[1]}) + "
    r"\dot{\gamma}_{[1]}^2 * l1 * \cos(\gamma_{[1]}) + \dot{\gamma}_{[2]} * l2/2 * \sin(\gamma_{[2]}) + "
    r"(\dot{\gamma}_{[2]}^2 * l2/2 * \cos(\gamma_{[2]}))(j)"
)


def equation(quantity):
    """The :class:`Equation` for ``quantity`` (a key such as ``"a_CM1"``)."""
    for eq in EQUATIONS:
        if eq.quantity == quantity:
            return eq
    raise ValueError(f"no printed equation for quantity {quantity!r}; "
                     f"quantities: {[e.quantity for e in EQUATIONS]}")


def eq10(a_base, alpha, omega, rho):
    """Eq. (10) as printed: acceleration of a point at ``rho`` from a base point of the same body.

    Parameters
    ----------
    a_base : Vector
        Acceleration of the base point (the paper writes ``a_G``).
    alpha, omega : Vector
        Angular acceleration and velocity of the body.
    rho : Vector
        Position of the point relative to the base point.

    Returns
    -------
    Vector
    """
    return a_base + alpha.cross(rho) + omega.cross(omega.cross(rho))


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


# -- Comparing -------------------------------------------------------------

def tidy(expr, mech: Mechanism = MECH):
    """A readable form of an expression of the mechanism, for display (fast, unlike ``trigsimp``).

    Expands, then folds ``cos a cos b + sin a sin b`` into ``cos(a - b)`` and
    ``sin a cos b - cos a sin b`` into ``sin(a - b)`` for every pair of bar
    angles, then collects the accelerations. The result equals ``expr``.

    Parameters
    ----------
    expr : Expr
    mech : Mechanism

    Returns
    -------
    Expr
    """
    expr = sm.expand(expr)
    angles = mech.q[1:]
    for i, a in enumerate(angles):
        for b in angles[i + 1:]:
            # exact rewrites; the leftover products cancel on expansion when the terms pair up
            expr = sm.expand(expr.subs(sm.cos(a) * sm.cos(b), sm.cos(a - b) - sm.sin(a) * sm.sin(b)))
            expr = sm.expand(expr.subs(sm.sin(a) * sm.cos(b), sm.sin(a - b) + sm.cos(a) * sm.sin(b)))
    return sm.collect(expr, mech.qdd)


def components(vector, frame=N):
    """``[x, y, z]`` components of a vector in ``frame``, expanded and trig-simplified."""
    return sm.Matrix([sm.trigsimp(sm.expand(vector.dot(u))) for u in (frame.x, frame.y, frame.z)])


def difference(printed, derived_value, reading=None):
    """``printed - derived``: components for vectors, an expression for scalars.

    Each entry is exactly ``0`` when the two agree identically (proved by
    expansion or ``sm.simplify``), and a non-zero expression when they do not
    (proved by its value at a generic point), so ``difference(...) == 0``
    decides what ``sm.simplify(printed - derived) == 0`` would.

    Parameters
    ----------
    printed, derived_value : Vector, Matrix or Expr
        Both vectors, both matrices of the same shape, or both scalars.
    reading : dict, optional
        Substitution for the paper's spring-damper symbols ``Ml1, Ml2``
        (default :data:`SPRING_DAMPER`, the package's reading).

    Returns
    -------
    sympy.Matrix or Expr
        ``(3, 1)`` components for vectors, the shape of the inputs for matrices.

    Raises
    ------
    ValueError
        If one is a vector and the other a scalar (the print has a different kind of quantity).
    """
    reading = SPRING_DAMPER if reading is None else reading
    if isinstance(printed, me.Vector) != isinstance(derived_value, me.Vector):
        raise ValueError("printed and derived_value must both be vectors or both scalars, got "
                         f"{type(printed).__name__} and {type(derived_value).__name__}")
    if isinstance(printed, me.Vector):
        diff = printed - derived_value
        return sm.Matrix([_simplified(diff.dot(u).xreplace(reading)) for u in (N.x, N.y, N.z)])
    if isinstance(printed, sm.MatrixBase) or isinstance(derived_value, sm.MatrixBase):
        a, b = sm.Matrix(printed), sm.Matrix(derived_value)
        if a.shape != b.shape:
            raise ValueError(f"printed and derived_value must have the same shape, got {a.shape} and {b.shape}")
        diff = a - b
        return diff.applyfunc(lambda e: _simplified(e.xreplace(reading)))
    return _simplified(sm.sympify(printed - derived_value).xreplace(reading))


def _simplified(expr):
    """``expr`` expanded: exactly ``0`` if it is identically zero, else a non-zero expression.

    Most differences vanish on expansion. For the others a numerical value at
    one generic point decides: a value clearly away from zero proves the
    expression is not identically zero (no need for ``simplify``'s time);
    only a value near zero calls ``sm.simplify`` to prove it is zero.
    """
    # doit evaluates the print's sin(pi - gamma2); trig=True opens cos(g1 - g2) into products
    expr = sm.expand(expr.doit(), trig=True)
    if expr == 0:
        return expr
    try:
        value = _value_at_generic_point(expr)
    except TypeError:  # something left that is not a number: let simplify decide
        return sm.simplify(expr)
    if abs(value) > 1e-9:
        return sm.factor_terms(expr)
    return sm.simplify(expr)


def _value_at_generic_point(expr):
    from sympy.core.function import AppliedUndef

    values = (0.31 + 0.173 * k for k in range(10**6))
    # Derivatives before the functions they contain; xreplace matches whole subtrees.
    derivatives = sorted(expr.atoms(sm.Derivative), key=str)
    expr = expr.xreplace({d: next(values) for d in derivatives})
    expr = expr.xreplace({f: next(values) for f in sorted(expr.atoms(AppliedUndef), key=str)})
    expr = expr.xreplace({s: next(values) for s in sorted(expr.free_symbols, key=str)})
    return complex(expr.evalf())


def agrees(printed, derived_value, reading=None):
    """Whether a printed quantity equals the derived one (a vector never equals a scalar)."""
    try:
        d = difference(printed, derived_value, reading)
    except ValueError:
        return False
    return d == sm.zeros(*d.shape) if isinstance(d, sm.MatrixBase) else d == 0


# -- Errata ----------------------------------------------------------------

@dataclass(frozen=True)
class Erratum:
    """One disagreement between the paper and the derived model.

    Attributes
    ----------
    key : str
        Short name tests and notebooks use.
    equation : str
        The paper's equation, table or figure.
    printed, derived, consequence : str
        What the paper prints, what the package derives, what follows.
    shown_in : str, optional
        The notebook whose cells demonstrate the row (each would fail if the
        erratum were not real).
    printed_tex, derived_tex, consequence_tex : str, optional
        The same three texts with the mathematics in LaTeX (``$...$``), for the
        notebooks' tables (:func:`pendulum.viz.tables.errata_markdown`); the plain
        texts above serve ``print`` and terminals.
    """

    key: str
    equation: str
    printed: str
    derived: str
    consequence: str
    shown_in: str = ""
    printed_tex: str = ""
    derived_tex: str = ""
    consequence_tex: str = ""


ERRATA = [
    Erratum(
        key="g",
        equation="Table 1",
        printed="g = 9.98 m/s^2",
        derived="g = 9.81 m/s^2 (standard gravity; 9.98 is not a value of g anywhere on Earth)",
        consequence="Likely a mistyped 9.81 (standard gravity 9.80665). The package keeps 9.98 in pendulum.PAPER so results "
                    "compare with the paper's; it changes the linearised poles by sqrt(9.98/9.81) - 1 = 0.9 %.",
        shown_in="00-the-system",
        printed_tex=r"$g = 9.98\ \mathrm{m/s^2}$",
        derived_tex=r"$g = 9.81\ \mathrm{m/s^2}$ (standard gravity; 9.98 is not a value of $g$ "
                    r"anywhere on Earth)",
        consequence_tex=r"Likely a mistyped 9.81 (standard gravity 9.80665). The package keeps 9.98 "
                        r"in `pendulum.PAPER` so results compare with the paper's; it changes the "
                        r"linearised poles by $\sqrt{9.98/9.81} - 1 = 0.9\,\%$.",
    ),
    Erratum(
        key="eq12-angular-acceleration",
        equation="(12), (13)",
        printed="terms gamma_dot * l/2 * cos(gamma) in the accelerations",
        derived="gamma_ddot * l/2 * cos(gamma): the tangential term has the angular acceleration",
        consequence="Typesetting only if the MATLAB code used the angular acceleration; as printed the "
                    "equations are dimensionally wrong (rad/s * m is a velocity).",
        shown_in="01-kinematics",
        printed_tex=r"terms $\dot\gamma\,\frac{l}{2}\cos\gamma$ in the accelerations",
        derived_tex=r"$\ddot\gamma\,\frac{l}{2}\cos\gamma$: the tangential term has the angular "
                    r"acceleration",
        consequence_tex=r"Typesetting only if the MATLAB code used the angular acceleration; as "
                        r"printed the equations are dimensionally wrong ($\mathrm{rad/s} \cdot "
                        r"\mathrm{m}$ is a velocity).",
    ),
    Erratum(
        key="eq13-l2-for-l1",
        equation="(13)",
        printed="gamma1_dot^2 * l2 * (-sin gamma1) in the x component of a_CM2",
        derived="gamma1_dot^2 * l1 * (-sin gamma1): the centripetal term of the joint B uses bar 1's length",
        consequence="Invisible with the paper's l1 = l2 = 1; wrong for bars of different length.",
        shown_in="01-kinematics",
        printed_tex=r"$\dot\gamma_1^2\, l_2\,(-\sin\gamma_1)$ in the $x$ component of $a_{CM2}$",
        derived_tex=r"$\dot\gamma_1^2\, l_1\,(-\sin\gamma_1)$: the centripetal term of the joint "
                    r"$B$ uses bar 1's length",
        consequence_tex=r"Invisible with the paper's $l_1 = l_2 = 1$; wrong for bars of different "
                        r"length.",
    ),
    Erratum(
        key="eq17-18-angular-acceleration",
        equation="(17), (18)",
        printed="H'_CM = J_CM * gamma_dot",
        derived="H'_CM = J_CM * gamma_ddot (eq. 15 itself says J * omega')",
        consequence="Typesetting; as printed, the bars' rotary inertia would drop out of the mass matrix "
                    "(M[1,1] = m1 l1^2/4 + m2 l1^2 instead of m1 l1^2/3 + m2 l1^2) and come back as a "
                    "velocity term J gamma_dot of the wrong dimension (kg m^2/s, not N m).",
        shown_in="02-gibbs-appell-equations",
        printed_tex=r"$H'_{CM} = J_{CM}\,\dot\gamma$",
        derived_tex=r"$H'_{CM} = J_{CM}\,\ddot\gamma$ (eq. 15 itself says $J\omega'$)",
        consequence_tex=r"Typesetting; as printed, the bars' rotary inertia would drop out of the "
                        r"mass matrix ($M_{22} = m_1 l_1^2/4 + m_2 l_1^2$ instead of $m_1 l_1^2/3 + "
                        r"m_2 l_1^2$) and come back as a velocity term $J\dot\gamma$ of the wrong "
                        r"dimension ($\mathrm{kg\,m^2/s}$, not $\mathrm{N\,m}$).",
    ),
    Erratum(
        key="eq21-tip-moment-arm",
        equation="(21)",
        printed="moment of the tip force about CM2: l2 * Fey * sin(pi - g2) + l2 * Fex * sin(pi/2 - g2)",
        derived="(l2/2) * (Fey sin g2 + Fex cos g2): the force acts at E, l2/2 from CM2",
        consequence="As printed, the generalized force of the tip load on gamma2 is 1.5 times the true "
                    "one (l2 + l2/2 instead of l2); it changes the all-parameters case (Figure 4b). "
                    "pendulum.symbolic.paper.paper_eq21_loads gives the paper-as-printed variant.",
        shown_in="02-gibbs-appell-equations (effect on Figure 4b: 04)",
        printed_tex=r"moment of the tip force about $CM_2$: $l_2 F_{ey}\sin(\pi - \gamma_2) + l_2 "
                    r"F_{ex}\sin(\pi/2 - \gamma_2)$",
        derived_tex=r"$\frac{l_2}{2}(F_{ey}\sin\gamma_2 + F_{ex}\cos\gamma_2)$: the force acts at "
                    r"$E$, $l_2/2$ from $CM_2$",
        consequence_tex=r"As printed, the generalized force of the tip load on $\gamma_2$ is 1.5 "
                        r"times the true one ($l_2 + l_2/2$ instead of $l_2$); it changes the "
                        r"all-parameters case (Figure 4b). `pendulum.symbolic.paper.paper_eq21_loads` gives "
                        r"the paper-as-printed variant.",
    ),
    Erratum(
        key="eq13-parentheses",
        equation="(13)",
        printed="16 opening and 14 closing parentheses: each component of a_CM2 opens one it never closes",
        derived="each component is the sum of all its terms (the only reading that balances; the corrected "
                "eq. 13 then equals the derivation)",
        consequence="Typesetting only.",
        shown_in="01-kinematics",
        printed_tex=r"16 opening and 14 closing parentheses: each component of $a_{CM2}$ opens one "
                    r"it never closes",
        derived_tex=r"each component is the sum of all its terms (the only reading that balances; "
                    r"the corrected eq. 13 then equals the derivation)",
        consequence_tex=r"Typesetting only.",
    ),
    Erratum(
        key="eq16-inertia-vector",
        equation="(16)",
        printed="J_CM = 1/12 * m * l^2 (k): the moment of inertia written as a vector along k",
        derived="J_CM = m l^2 / 12, a scalar (the central inertia dyadic is J k k), so H = J omega is a vector",
        consequence="Notation only; taken literally, neither (J k) . omega (a scalar) nor (J k) x omega (zero) "
                    "is the angular momentum.",
        shown_in="02-gibbs-appell-equations",
        printed_tex=r"$J_{CM} = \frac{1}{12} m l^2\,\mathbf{k}$: the moment of inertia written as a "
                    r"vector",
        derived_tex=r"$J_{CM} = m l^2/12$, a scalar (the central inertia dyadic is "
                    r"$J\,\mathbf{k}\mathbf{k}$), so $\vec H = J\vec\omega$ is a vector",
        consequence_tex=r"Notation only; taken literally, neither $(J\mathbf{k})\cdot\vec\omega$ (a "
                        r"scalar) nor $(J\mathbf{k})\times\vec\omega$ (zero) is the angular "
                        r"momentum.",
    ),
    Erratum(
        key="eq19-cart-reaction",
        equation="(19)",
        printed="sum M = 0 on the cart",
        derived="sum M = M1 + Ml1 on the cart: the reaction of motor 1 and spring-damper 1, which eq. (20) "
                "applies to bar 1 as -M1 - Ml1",
        consequence="None in eq. (1): the cart does not rotate (w_A^k = 0 for every k), so the couple does "
                    "no work and the rail takes it. It would matter for a base that can turn.",
        shown_in="02-gibbs-appell-equations",
        printed_tex=r"$\sum M = 0$ on the cart",
        derived_tex=r"$\sum M = M_1 + M_{l1}$ on the cart: the reaction of motor 1 and "
                    r"spring-damper 1, which eq. 20 applies to bar 1 as $-M_1 - M_{l1}$",
        consequence_tex=r"None in eq. 1: the cart does not rotate ($\vec w_A^{\,k} = 0$ for every "
                        r"$k$), so the couple does no work and the rail takes it. It would matter "
                        r"for a base that can turn.",
    ),
    Erratum(
        key="spring-damper-law",
        equation="Table 1, (20), (21)",
        printed="MI1, MI2 in eqs. (20)-(21) (M11, M12 in Table 1; bl1, kl1 in the text) with no law given",
        derived="package reading: Ml1 = k1 gamma1 + b1 gamma1_dot, Ml2 = k2 (gamma2 - gamma1) + "
                "b2 (gamma2_dot - gamma1_dot): each acts on its joint's relative angle and is relaxed "
                "when the chain hangs straight",
        consequence="An assumption, needed whenever k or b is non-zero (Figure 4b: k1 = 40, k2 = 20, "
                    "b1 = b2 = 5). The other reading, joint 2 acting on gamma2 alone, gives a "
                    "non-symmetric stiffness matrix: no potential energy, so not a spring between two bars.",
        shown_in="02-gibbs-appell-equations",
        printed_tex=r"$M_{l1}$, $M_{l2}$ in eqs. 20-21 (M11, M12 in Table 1; bl1, kl1 in the text) "
                    r"with no law given",
        derived_tex=r"package reading: $M_{l1} = k_1\gamma_1 + b_1\dot\gamma_1$, $M_{l2} = "
                    r"k_2(\gamma_2 - \gamma_1) + b_2(\dot\gamma_2 - \dot\gamma_1)$: each acts on "
                    r"its joint's relative angle and is relaxed when the chain hangs straight",
        consequence_tex=r"An assumption, needed whenever $k$ or $b$ is non-zero (Figure 4b: $k_1 = "
                        r"40$, $k_2 = 20$, $b_1 = b_2 = 5$). The other reading, joint 2 acting on "
                        r"$\gamma_2$ alone, gives a non-symmetric stiffness matrix: no potential "
                        r"energy, so not a spring between two bars.",
    ),
    Erratum(
        key="fig4a-initial-state",
        equation="Damped Free Fall, Figure 4a",
        printed="b1 = b2 = 0.7, no springs or loads; no initial state given (eq. 22 is for the "
                "all-parameters case)",
        derived="notebook 03 uses y0 = [1, pi - 0.2, pi, 0, 0, 0] (pendulum.analysis.energy.FREE_STATE): "
                "eq. (22)'s state with bar 1 tipped by 0.2 rad, released from rest; eq. (22) itself is an "
                "equilibrium (both bars upright), from which nothing would fall",
        consequence="Figure 4a cannot be reproduced curve by curve, only its claim: the motion converges "
                    "to hanging (energy decays as exp(2 Re(lambda) t) of the slowest linearised mode), "
                    "with the cart under the initial mass centre, not back at x = 1.",
        shown_in="03-free-and-damped-motion",
        printed_tex=r"$b_1 = b_2 = 0.7$, no springs or loads; no initial state given (eq. 22 is for "
                    r"the all-parameters case)",
        derived_tex=r"notebook 03 uses $y_0 = [1, \pi - 0.2, \pi, 0, 0, 0]$ "
                    r"(`pendulum.analysis.energy.FREE_STATE`): eq. 22's state with bar 1 tipped by 0.2 "
                    r"rad, released from rest; eq. 22 itself is an equilibrium (both bars upright), "
                    r"from which nothing would fall",
        consequence_tex=r"Figure 4a cannot be reproduced curve by curve, only its claim: the motion "
                        r"converges to hanging (energy decays as $e^{2\,\mathrm{Re}(\lambda) t}$ of "
                        r"the slowest linearised mode), with the cart under the initial mass "
                        r"centre, not back at $x = 1$.",
    ),
    Erratum(
        key="circle-centres",
        equation="Inverse dynamics, simulations 1 and 2, with eq. (23)",
        printed="end-effector circles of radius 0.5 centred (1 + sqrt2/2, +sqrt2/2) for gamma2 = pi/4 and "
                "(1 + sqrt2/2, -sqrt2/2) for gamma2 = 3 pi/4; no angular speed omega given",
        derived="eq. (23) with Table 2's convention puts the joint B, not E, on the circle centred (C1, 0); "
                "E = B + l2 (sin g2, -cos g2) then runs on circles centred (1 + sqrt2/2, -sqrt2/2) for "
                "pi/4 and (1 + sqrt2/2, +sqrt2/2) for 3 pi/4: the printed y signs are swapped",
        consequence="The package follows eq. (23) and the angles (pendulum.analysis.tracking.CircleTrajectory); "
                    "simulation 2 (3 pi/4) has bar 2 above its joint, which is what makes it the more "
                    "unstable case. omega is chosen (1 rad/s, angle = t) and can be changed.",
        shown_in="05-inverse-dynamics",
        printed_tex=r"end-effector circles of radius 0.5 centred $(1 + \frac{\sqrt2}{2}, "
                    r"+\frac{\sqrt2}{2})$ for $\gamma_2 = \pi/4$ and $(1 + \frac{\sqrt2}{2}, "
                    r"-\frac{\sqrt2}{2})$ for $\gamma_2 = 3\pi/4$; no angular speed $\omega$ given",
        derived_tex=r"eq. 23 with Table 2's convention puts the joint $B$, not $E$, on the circle "
                    r"centred $(C_1, 0)$; $E = B + l_2(\sin\gamma_2, -\cos\gamma_2)$ then runs on "
                    r"circles centred $(1 + \frac{\sqrt2}{2}, -\frac{\sqrt2}{2})$ for $\pi/4$ and "
                    r"$(1 + \frac{\sqrt2}{2}, +\frac{\sqrt2}{2})$ for $3\pi/4$: the printed $y$ "
                    r"signs are swapped",
        consequence_tex=r"The package follows eq. 23 and the angles "
                        r"(`pendulum.analysis.tracking.CircleTrajectory`); simulation 2 ($3\pi/4$) has bar "
                        r"2 above its joint, which is what makes it the more unstable case. "
                        r"$\omega$ is chosen (1 rad/s, angle $= t$) and can be changed.",
    ),
    Erratum(
        key="eq24-lqr-gain",
        equation="LQR section, eq. (24)",
        printed="Q = C * C' with C the controllability matrix, R = 1; K = [1 320.59 -347.43 4.05 6.75 -54.07]",
        derived="with C = ctrb(A, B), Q = C C' gives |K_x| = sqrt(Q_xx / R) ~ 1390 (the x column of A is "
                "zero, so the Riccati equation fixes K_x alone), not 1; C read as the output matrix of "
                "ss(A, B, eye(6), 0), i.e. Q = I, gives K = [1 306.71 -334.70 4.08 9.29 -58.71]: K_x exact, "
                "every sign, the angle gains within 4.3 %, xdot 0.6 %, gamma2dot 8.6 %, gamma1dot 38 %",
        consequence="No reading reproduces eq. (24) exactly. g = 9.81 moves the gains further away; no "
                    "single parameter 10 % off brings every entry within 10 % (a heavier cart or upper bar "
                    "fixes the angle gains but pushes gamma1dot's further off), nor do eqs. (17)-(18) as "
                    "typeset: the authors' model or linearisation differed in a way the paper does not "
                    "print. pendulum.lqr_gain uses Q = I, R = 1; the printed gain is "
                    "pendulum.analysis.lqr.PAPER_K. It too stabilises the package's model, and the two gains recover "
                    "nearly the same region of initial states.",
        shown_in="06-lqr",
        printed_tex=r"$Q = C C^T$ with $C$ the controllability matrix, $R = 1$; $K = [1,\ 320.59,\ "
                    r"-347.43,\ 4.05,\ 6.75,\ -54.07]$",
        derived_tex=r"with $C = \mathrm{ctrb}(A, B)$, $Q = C C^T$ gives $\lvert K_x\rvert = "
                    r"\sqrt{Q_{xx}/R} \approx 1390$ (the $x$ column of $A$ is zero, so the Riccati "
                    r"equation fixes $K_x$ alone), not 1; $C$ read as the output matrix of `ss(A, "
                    r"B, eye(6), 0)`, i.e. $Q = I$, gives $K = [1,\ 306.71,\ -334.70,\ 4.08,\ "
                    r"9.29,\ -58.71]$: $K_x$ exact, every sign, the angle gains within 4.3 %, $\dot "
                    r"x$ 0.6 %, $\dot\gamma_2$ 8.6 %, $\dot\gamma_1$ 38 %",
        consequence_tex=r"No reading reproduces eq. 24 exactly. $g = 9.81$ moves the gains further "
                        r"away; no single parameter 10 % off brings every entry within 10 % (a "
                        r"heavier cart or upper bar fixes the angle gains but pushes "
                        r"$\dot\gamma_1$'s further off), nor do eqs. 17-18 as typeset: the authors' "
                        r"model or linearisation differed in a way the paper does not print. "
                        r"`pendulum.lqr_gain` uses $Q = I$, $R = 1$; the printed gain is "
                        r"`pendulum.analysis.lqr.PAPER_K`. It too stabilises the package's model, and the "
                        r"two gains recover nearly the same region of initial states.",
    ),
]


def erratum(key):
    """The :class:`Erratum` with this ``key``."""
    for row in ERRATA:
        if row.key == key:
            return row
    raise ValueError(f"no erratum with key {key!r}; keys: {[r.key for r in ERRATA]}")


def errata_table():
    """The errata as a list of dicts (for ``pandas``-free display in a notebook)."""
    return [{"equation": r.equation, "printed": r.printed, "derived": r.derived,
             "consequence": r.consequence, "shown in": r.shown_in} for r in ERRATA]


def paper_eq21_loads(loads, params):
    """The paper-as-printed reading of eq. (21): the same loads plus the extra couple on bar 2.

    The paper adds the moment ``l2 (Fey sin g2 + Fex cos g2)`` to bar 2's wrench
    at CM2, where the force at E has the arm ``l2/2``; the difference is a couple
    ``(l2/2) (Fey sin g2 + Fex cos g2)`` on bar 2, added here to ``Me``.

    Parameters
    ----------
    loads : Loads
    params : Parameters

    Returns
    -------
    Loads
    """
    import dataclasses

    import numpy as np

    from pendulum.parameters import evaluate_loads

    half = params.l2 / 2
    base = loads

    def Me(t, y):
        _, _, _, me, fex, fey = evaluate_loads(base.as_tuple(), t, y)
        return me + half * (fey * np.sin(y[2]) + fex * np.cos(y[2]))

    return dataclasses.replace(loads, Me=Me)
