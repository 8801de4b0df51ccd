"""The paper's printed tables and equations, typed as SymPy exactly as printed.

Notebooks 00-02 and ``tests/test_errata.py`` hold these against the model the
package derives (:func:`derived`), so the printed text is typed once, here.
Each expression keeps the paper's slips; where a slip is a row of
:data:`pendulum.symbolic.errata.ERRATA`, :data:`EQUATIONS` also holds the *minimal*
correction of the print, so that a check can show both that the print
disagrees with the derivation and that the corrected print agrees with it.

The symbols are those of :func:`pendulum.symbolic.mechanism.cart_chain` for ``n = 2``
(the paper's ``gamma_[1]`` is ``gamma_1``, its unit vectors ``(i), (j), (k)``
are ``N.x, N.y, N.z``). The paper's spring-damper torques ``MI1, MI2`` (eqs.
20-21) are the symbols :data:`Ml1`, :data:`Ml2`; the package's reading of them
is :data:`SPRING_DAMPER` (the paper does not print one; see the erratum
``spring-damper-law``).

Importing this module imports SymPy (``import pendulum`` alone does not).
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sm
import sympy.physics.mechanics as me

from pendulum.symbolic.gibbs_appell import angular_momentum_derivative, partial_velocities
from pendulum.symbolic.mechanism import Mechanism, cart_chain

__all__ = [
    "MECH", "N", "SPRING_DAMPER", "ABSOLUTE_SPRING_DAMPER", "Ml1", "Ml2",
    "TABLE1", "table1_rows", "TABLE2", "TABLE2_ROWS", "derived_table2",
    "Equation", "EQUATIONS", "equation", "derived", "derived_wrenches",
    "eq1_terms", "wrench_route_forces", "inertia_route_forces", "term_units", "eq10",
    "EQ13_LATEX", "EQ13_RATES_ONLY", "tidy", "components", "difference", "agrees",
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
        Keys of the rows of :data:`pendulum.symbolic.errata.ERRATA` that explain the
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
