"""The Whipple bicycle of the benchmark (Meijaard, Papadopoulos, Ruina and Schwab 2007), linearized.

Four rigid bodies, the rear wheel ``R``, the rear frame ``B`` (with the rider), the front frame ``H``
(fork and handlebar) and the front wheel ``F``; knife-edge wheels rolling without slip on a flat floor.
:func:`whipple` describes it in ``sympy.physics.mechanics`` terms, the inputs both ``KanesMethod`` and
:class:`pendulum.symbolic.GibbsAppellMethod` take; :func:`benchmark_matrices` derives its equations of
motion with either and linearizes them about upright straight running, in the paper's form

    M q'' + v C1 q' + (g K0 + v**2 K2) q = f,    q = (roll phi, steer delta).

Conventions are the paper's: x forward, y to the right, z down, the origin at the rear contact; the
parameters are its Table 1 under its names (:data:`BENCHMARK`).

Coordinates: yaw, roll, pitch (of the rear frame), the rear wheel's angle, steer (about the steer
axis, pointing down), the front wheel's angle. Speeds are their rates; roll, steer and the rear
wheel's rates are independent, yaw, pitch and the front wheel's rates depend on them through the
front wheel's rolling (three velocity constraints: the front contact point of the wheel has zero
velocity; its vertical component is the time derivative of the holonomic constraint that the front
wheel touches the floor). The rear wheel's rolling is built into the kinematics: the rear contact
point of the wheel has zero velocity, and every velocity is carried from it. So the pitch is kept as a
coordinate whose rate the constraints fix, and the holonomic constraint itself is used only at the
linearization point: it holds there with zero pitch (the paper's reference configuration), and its
gradient there gives the pitch to first order in roll and steer (zero, by the bicycle's symmetry).

Why the kinematics are expanded: the linear equations need the velocities only to first order in the
small angles (roll, pitch, steer). Yaw and the wheels' angles never appear: every vector is written
in the yawed frame or a body's own, and the wheels are axisymmetric. Every velocity is ``V(q) u`` and
every acceleration ``(dV/dq q') u + V u'``; the only large speeds are the wheels' spin rates, whose
angles do not enter ``V``, so ``dV/dq`` is always multiplied by a small rate. ``V`` to first order is
wrong by ``O(q**2)`` and ``dV/dq`` by ``O(q)``, so the velocities, partial velocities, accelerations
and constraints, and every product of them the methods form, are right to first order. Expanding the
point velocities, the angular velocities and the constraints before the equations are formed thus
changes nothing in the linear equations and keeps the expressions small (with the exact kinematics,
``KanesMethod``'s forcing has some 10**6 operations instead of 10**4). The tests hold the result to
the paper's matrices to eight digits and, at another parameter set, to its closed-form expressions.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np
import sympy as sm
import sympy.physics.mechanics as me

from pendulum.symbolic.description import DERIVATIONS, Description, check_route

__all__ = ["BENCHMARK", "NAMES", "Whipple", "whipple", "equations_of_motion", "linear_coefficients",
           "benchmark_matrices"]

#: The benchmark's parameters (the paper's Table 1), SI units, under the paper's names.
BENCHMARK = MappingProxyType({"w": 1.02, "c": 0.08, "lam": math.pi / 10, "g": 9.81,
             "rR": 0.3, "mR": 2.0, "IRxx": 0.0603, "IRyy": 0.12,
             "xB": 0.3, "zB": -0.9, "mB": 85.0, "IBxx": 9.2, "IByy": 11.0, "IBzz": 2.8, "IBxz": 2.4,
             "xH": 0.9, "zH": -0.7, "mH": 4.0, "IHxx": 0.05892, "IHyy": 0.06, "IHzz": 0.00708,
             "IHxz": -0.00756,
             "rF": 0.35, "mF": 3.0, "IFxx": 0.1405, "IFyy": 0.28})

#: The parameters' names, in the paper's order.
NAMES = tuple(BENCHMARK)

_POSITIVE = ("w", "g", "rR", "mR", "IRxx", "IRyy", "mB", "IBxx", "IByy", "IBzz", "mH", "IHxx", "IHyy", "IHzz",
             "rF", "mF", "IFxx", "IFyy")


def _parameters(par):
    """``par`` checked and completed: a dict of floats under :data:`NAMES`."""
    if par is None:
        return dict(BENCHMARK)
    if not isinstance(par, Mapping):
        raise TypeError(f"par must be a dict of the benchmark's parameters {NAMES}, got {type(par).__name__}")
    unknown = sorted(set(par) - set(NAMES), key=str)
    if unknown:
        raise ValueError(f"par has unknown names {unknown}; the parameters are {NAMES}")
    missing = [k for k in NAMES if k not in par]
    if missing:
        raise ValueError(f"par is missing {missing}")
    out = {k: _real(f"par[{k!r}]", par[k]) for k in NAMES}
    bad = [k for k in _POSITIVE if out[k] <= 0]
    if bad:
        raise ValueError(f"par: {bad} must be > 0 (masses, radii, the wheelbase, g and the principal "
                         f"inertias), got {[out[k] for k in bad]}")
    if not -math.pi / 2 < out["lam"] < math.pi / 2:
        raise ValueError(f"par['lam'] (steer axis tilt) must be in (-pi/2, pi/2) rad, got {out['lam']!r}")
    _physical(out)
    return out


def _physical(p):
    """Refuse a parameter set no bicycle has (each check one the benchmark passes with room to spare)."""
    # A body's inertia matrix is positive definite; the frames' xz blocks are the ones that can fail.
    for body, name in (("B", "rear frame"), ("H", "front frame")):
        xx, zz, xz = p[f"I{body}xx"], p[f"I{body}zz"], p[f"I{body}xz"]
        if not xx * zz > xz ** 2:
            raise ValueError(f"par: the {name}'s inertia is not positive definite: I{body}xx * I{body}zz = "
                             f"{xx * zz:.4g} must exceed I{body}xz**2 = {xz ** 2:.4g}")
    # z points down from the floor: a mass centre above the floor has z < 0 (the benchmark's
    # rider zB = -0.9 m; +0.9 m, the sign slip, puts him under the floor and the bicycle upside down).
    for body, name in (("B", "rear frame and rider"), ("H", "front frame")):
        if not p[f"z{body}"] < 0:
            raise ValueError(f"par['z{body}'] = {p[f'z{body}']!r} m puts the {name}'s mass centre at or below "
                             "the floor: z points down, so it must be < 0")
    # Two wheels in one plane cannot pass through each other: their centres (0, -rR) and (w, -rF)
    # are at least rR + rF apart.
    gap = math.hypot(p["w"], p["rR"] - p["rF"])
    if not gap >= p["rR"] + p["rF"]:
        raise ValueError(f"par['w'] (wheelbase) = {p['w']!r} m puts the wheels through each other: their centres "
                         f"are {gap:.4g} m apart, less than rR + rF = {p['rR'] + p['rF']:.4g} m")


def _real(name, value):
    # symbolic/ is a leaf (it imports nothing of the package above it), so its two checks are here.
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a real number, got {value!r} ({type(value).__name__})")
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return float(value)


def _first_order(expr, small):
    """``expr``, a polynomial in the symbols ``small``, their sines and cosines (and the speeds),
    expanded to first order in ``small`` about zero.

    ``sin x = x`` and ``cos x = 1`` to first order, so the expansion is the polynomial's part of
    degree at most one once they are put in (much faster than differentiating). Anything else of a
    small symbol (``sin(2 x)``, ``1/cos x``) is refused by ``Poly``, not expanded wrongly.
    """
    plain = [sm.Dummy() for _ in small]
    replace = {}
    for x, d in zip(small, plain):
        replace.update({sm.sin(x): d, sm.cos(x): sm.S.One, x: d})
    expr = sm.sympify(expr).xreplace(replace)
    others = sorted(me.find_dynamicsymbols(expr), key=str)
    stand_ins = [sm.Dummy() for _ in others]
    poly = sm.Poly(expr.xreplace(dict(zip(others, stand_ins))), *plain, *stand_ins)
    k = len(plain)
    kept = sm.Add(*[c * sm.Mul(*[g ** e for g, e in zip(poly.gens, powers)])
                    for powers, c in poly.terms() if sum(powers[:k]) <= 1])
    return kept.xreplace({**dict(zip(plain, small)), **dict(zip(stand_ins, others))})


def _first_order_vector(vec, frame, small):
    """``vec`` with each component in ``frame`` expanded to first order in ``small``."""
    m = vec.to_matrix(frame)
    return sum((_first_order(m[i], small) * e for i, e in enumerate((frame.x, frame.y, frame.z))),
               me.Vector(0))


@dataclass(frozen=True)
class Whipple(Description):
    """The bicycle as ``sympy.physics.mechanics`` objects: what ``KanesMethod`` and
    ``GibbsAppellMethod`` take, and what the linearization needs.

    A :class:`~pendulum.symbolic.description.Description` with its numbers put in (no constants, no
    inputs): ``MultibodyModel.of(whipple(par))`` is its numerical model, right to first order about
    upright straight running (the kinematics are expanded; see the module docstring).

    Attributes
    ----------
    frame : ReferenceFrame
        The floor (inertial; z down).
    q : tuple
        Coordinates: yaw, roll, pitch, rear wheel angle, steer, front wheel angle.
    u_ind, u_dependent : tuple
        Independent speeds (roll, steer, rear wheel rates) and dependent ones (yaw, pitch, front
        wheel rates); the speed of each coordinate is its rate.
    kd_eqs : tuple
        ``q' - u`` for each coordinate.
    velocity_constraints : tuple
        The front wheel's contact point at rest: its lateral, vertical and forward velocity, each zero.
    holonomic : Expr
        The front contact's height above the floor (zero), exact in the coordinates.
    bodies, loads : tuple
        The four rigid bodies (rear wheel, rear frame, front frame, front wheel) and gravity on each.
    par : dict
        The parameters used (floats, the paper's names).
    """

    frame: me.ReferenceFrame
    q: tuple
    u_ind: tuple
    u_dependent: tuple
    kd_eqs: tuple
    velocity_constraints: tuple
    holonomic: sm.Expr
    bodies: tuple
    loads: tuple
    par: dict

    constants = MappingProxyType({})
    inputs = ()

    @property
    def u(self):
        """All speeds: independent, then dependent."""
        return self.u_ind + self.u_dependent

    def operating_point(self, v):
        """Upright straight running at forward speed ``v``: ``{q: 0, u: ...}`` (wheels spinning)."""
        point = {x: 0 for x in self.q + self.u}
        point[self.u_ind[2]] = -v / self.par["rR"]
        point[self.u_dependent[2]] = -v / self.par["rF"]
        return point


def whipple(par=None):
    """The benchmark bicycle's bodies, loads, kinematics and constraints, numbers substituted.

    Parameters
    ----------
    par : dict, optional
        All of :data:`NAMES` (the paper's Table 1 names, SI units); default :data:`BENCHMARK`.

    Returns
    -------
    Whipple
        The inputs of ``KanesMethod`` / ``GibbsAppellMethod``; the kinematics expanded to first order
        in roll, pitch and steer about upright (see the module's docstring: exact for the linear
        equations).

    Raises
    ------
    ValueError
        Unknown or missing names, a non-positive mass, radius, wheelbase, ``g`` or principal inertia,
        a steer axis tilt outside (-pi/2, pi/2); a set no bicycle has: a frame's inertia not positive
        definite, a mass centre at or below the floor (``zB``, ``zH`` must be < 0: z points down),
        wheels that pass through each other (a wheelbase too short for the radii).
    """
    p = _parameters(par)
    n = {k: sm.Float(v) for k, v in p.items()}
    q = tuple(me.dynamicsymbols("yaw roll pitch theta_R steer theta_F"))
    u = tuple(me.dynamicsymbols("u_yaw u_roll u_pitch u_R u_steer u_F"))
    yaw, roll, pitch, theta_r, steer, theta_f = q
    u_yaw, u_roll, u_pitch, u_r, u_steer, u_f = u
    small = (roll, pitch, steer)

    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (yaw, N.z))  # yawed: heading, floor axes
    L = A.orientnew("L", "Axis", (roll, A.x))  # rolled: the rear wheel's plane
    B = L.orientnew("B", "Axis", (pitch, L.y))  # rear frame: the paper's axes at zero pitch
    axis = sm.sin(n["lam"]) * B.x + sm.cos(n["lam"]) * B.z  # steer axis, pointing down
    H = B.orientnew("H", "Axis", (steer, axis))  # front frame: the paper's axes at zero steer
    R = B.orientnew("R", "Axis", (theta_r, B.y))
    F = H.orientnew("F", "Axis", (theta_f, H.y))
    A.set_ang_vel(N, u_yaw * N.z)
    L.set_ang_vel(A, u_roll * A.x)
    B.set_ang_vel(L, u_pitch * L.y)
    H.set_ang_vel(B, u_steer * axis)
    R.set_ang_vel(B, u_r * B.y)
    F.set_ang_vel(H, u_f * H.y)

    # Every point is carried from the rear wheel's contact point, at rest (rolling).
    rear_contact = me.Point("rear_contact")
    rear_contact.set_vel(N, 0)
    Ro = rear_contact.locatenew("Ro", -n["rR"] * L.z)
    Ro.v2pt_theory(rear_contact, N, R)
    Bo = Ro.locatenew("Bo", n["xB"] * B.x + (n["zB"] + n["rR"]) * B.z)
    Bo.v2pt_theory(Ro, N, B)
    # where the steer axis meets the floor in the reference configuration: fixed in B and in H
    S = Ro.locatenew("S", (n["w"] + n["c"]) * B.x + n["rR"] * B.z)
    S.v2pt_theory(Ro, N, B)
    Ho = S.locatenew("Ho", (n["xH"] - n["w"] - n["c"]) * H.x + n["zH"] * H.z)
    Ho.v2pt_theory(S, N, H)
    Fo = S.locatenew("Fo", -n["c"] * H.x - n["rF"] * H.z)
    Fo.v2pt_theory(S, N, H)
    # From the front wheel's centre down its plane to the floor: A.z - (A.z.H.y) H.y, normalized.
    # A.z.H.y vanishes upright, so the norm is 1 to second order and H.y is needed only upright (A.y).
    tilt = A.z.dot(H.y)
    down = A.z - tilt * H.y
    down_unit = A.z - _first_order(tilt, small) * A.y
    holonomic = (Fo.pos_from(rear_contact) + n["rF"] * down / sm.sqrt(1 - tilt ** 2)).dot(A.z)

    for point in (Ro, Bo, Ho, Fo):
        point.set_vel(N, _first_order_vector(point.vel(N), A, small))
    omega = {B: _first_order_vector(B.ang_vel_in(N), B, small),
             H: _first_order_vector(H.ang_vel_in(N), H, small)}
    omega[R] = omega[B] + u_r * B.y
    omega[F] = omega[H] + u_f * H.y
    for frame, w in omega.items():
        frame.set_ang_vel(N, w)
    v_contact = Fo.vel(N) + omega[F].cross(n["rF"] * down_unit)
    constraints = tuple(_first_order(v_contact.dot(e), small) for e in (A.y, A.z, A.x))

    bodies = (me.RigidBody("rear_wheel", Ro, R, n["mR"], (me.inertia(B, n["IRxx"], n["IRyy"], n["IRxx"]), Ro)),
              me.RigidBody("rear_frame", Bo, B, n["mB"],
                           (me.inertia(B, n["IBxx"], n["IByy"], n["IBzz"], 0, 0, n["IBxz"]), Bo)),
              me.RigidBody("front_frame", Ho, H, n["mH"],
                           (me.inertia(H, n["IHxx"], n["IHyy"], n["IHzz"], 0, 0, n["IHxz"]), Ho)),
              me.RigidBody("front_wheel", Fo, F, n["mF"], (me.inertia(H, n["IFxx"], n["IFyy"], n["IFxx"]), Fo)))
    loads = tuple((b.masscenter, b.mass * n["g"] * A.z) for b in bodies)
    return Whipple(frame=N, q=q, u_ind=(u_roll, u_steer, u_r), u_dependent=(u_yaw, u_pitch, u_f),
                   kd_eqs=tuple(qi.diff(me.dynamicsymbols._t) - ui for qi, ui in zip(q, u)),
                   velocity_constraints=constraints, holonomic=holonomic, bodies=bodies, loads=loads, par=p)


def equations_of_motion(model, route="partial"):
    """``(mass_matrix, forcing)`` of ``model`` in ``KanesMethod``'s form and order.

    Rows: the dynamical equations of the independent speeds, then the derivatives of the velocity
    constraints; columns: ``model.u`` (independent, then dependent speeds).

    Parameters
    ----------
    model : Whipple
    route : {"partial", "gibbs", "kane"}, optional
        As :meth:`pendulum.symbolic.description.Description.equations_of_motion`:
        ``GibbsAppellMethod`` by the chain rule through the partial velocities (the one that scales)
        or by differentiating the Gibbs function, or SymPy's ``KanesMethod``.
    """
    check_route(route)
    if route == "kane":
        return model.equations_of_motion(route)
    ga = model.gibbs_appell(route)  # not model.method: a Whipple is built anew for each par
    return ga.mass_matrix, ga.forcing


def _jacobian_at(expr, variables, point):
    """``d expr / d variables`` at ``point``: each column with everything else put in first, which keeps
    the expressions differentiated small."""
    expr = expr.xreplace({k: v for k, v in point.items() if k not in variables})
    cols = []
    for x in variables:
        others = {y: point[y] for y in variables if y != x}
        cols.append(expr.xreplace(others).diff(x).xreplace({x: point[x]}))
    return sm.Matrix.hstack(*cols)


def linear_coefficients(model, mass_matrix, forcing):
    """The benchmark's ``M, C1, K0, K2`` from the equations of motion (see :func:`equations_of_motion`).

    Linearized about upright straight running at a symbolic forward speed ``v``: the equations and
    the velocity constraints are differentiated at the operating point, the dependent speeds and
    their rates eliminated with the linearized constraints, the pitch with the gradient of the
    holonomic constraint there. Every coefficient is then a polynomial in ``v``, whose ``v**0``,
    ``v**1`` and ``v**2`` parts are read off exactly.

    Returns
    -------
    M, C1, K0, K2 : ndarray, shape (2, 2)
        Rows and columns: roll, steer.

    Raises
    ------
    RuntimeError
        If the equations do not have the benchmark's structure (the rear wheel's speed coupled to roll
        or steer, a damping term not proportional to ``v``, a stiffness with a ``v`` term): a sign
        that they are wrong.
    """
    v = sm.Symbol("v")
    point = model.operating_point(v)
    yaw, roll, pitch, theta_r, steer, theta_f = model.q
    small = [roll, pitch, steer]
    u = list(model.u)
    nu = len(model.u_ind)
    absent = (mass_matrix.free_symbols | forcing.free_symbols) - {me.dynamicsymbols._t}
    if absent:
        raise RuntimeError(f"the equations of motion contain parameters {absent}")
    ignorable = {yaw, theta_r, theta_f} & me.find_dynamicsymbols(mass_matrix.row_join(forcing))
    if ignorable:
        raise RuntimeError(f"the equations of motion depend on {ignorable}")
    M0 = mass_matrix.xreplace(point)
    Fq = _jacobian_at(forcing, small, point)
    Fu = _jacobian_at(forcing, u, point)
    con = sm.Matrix(model.velocity_constraints)
    if any(abs(float(c)) > 1e-12 for c in con.xreplace(point).subs(v, 1)):
        raise RuntimeError("the operating point violates the velocity constraints")
    B0 = _jacobian_at(con, u, point)
    Cq = _jacobian_at(con, small, point)
    hol = sm.Matrix([model.holonomic])
    if abs(float(hol.xreplace(point)[0])) > 1e-12:
        raise RuntimeError("the operating point violates the holonomic constraint")
    hq = _jacobian_at(hol, small, point)
    # the small coordinates (roll, pitch, steer) in terms of roll and steer
    Tq = sm.Matrix([[1, 0], [-hq[0] / hq[1], -hq[2] / hq[1]], [0, 1]])
    solve_dep = B0[:, nu:].inv()
    Tu_u = sm.Matrix.vstack(sm.eye(nu), -solve_dep * B0[:, :nu])
    Tu_q = sm.Matrix.vstack(sm.zeros(nu, 2), -solve_dep * Cq * Tq)
    # the dynamical rows with the dependent accelerations eliminated by the constraint rows
    D = M0[nu:, nu:].inv()

    def reduce(X):
        return X[:nu, :] - M0[:nu, nu:] * D * X[nu:, :]

    Mi = reduce(M0[:, :nu])
    Kq = reduce(Fq) * Tq + reduce(Fu) * Tu_q
    Ku = reduce(Fu) * Tu_u

    def part(X, k):
        return np.array([[float(sm.expand(x).coeff(v, k)) for x in row] for row in X.tolist()])

    M = np.array(Mi.tolist(), dtype=float)
    stiff = [-part(Kq, k) for k in range(3)]
    damp = [-part(Ku, k) for k in range(3)]
    scale = np.abs(M).max()
    leftover = max(np.abs(M[:2, 2]).max(), np.abs(M[2, :2]).max(), np.abs(stiff[1]).max(),
                   np.abs(damp[0]).max(), np.abs(damp[2]).max(), np.abs(damp[1][:2, 2]).max())
    if leftover > 1e-9 * scale:
        raise RuntimeError(f"the linear equations do not have the benchmark's form (a term of {leftover:.3g})")
    return M[:2, :2], damp[1][:2, :2], stiff[0][:2, :] / model.par["g"], stiff[2][:2, :]


def benchmark_matrices(par=None, *, route="partial"):
    """The benchmark's ``M, C1, K0, K2`` (roll, steer) for the paper's parameters ``par``.

    Derives the Whipple bicycle's equations of motion (:func:`whipple`, :func:`equations_of_motion`) and
    linearizes them about upright straight running (:func:`linear_coefficients`), so that
    ``M q'' + v C1 q' + (g K0 + v**2 K2) q = f`` with ``q = (roll, steer)``.

    Parameters
    ----------
    par : dict, optional
        Every name of :data:`NAMES` (SI units, the paper's Table 1); default :data:`BENCHMARK`.
    route : {"partial", "gibbs", "kane"}, optional
        How the equations are derived (:func:`equations_of_motion`, :data:`DERIVATIONS`):
        ``GibbsAppellMethod``'s partial-velocity route by default.

    Returns
    -------
    M, C1, K0, K2 : ndarray, shape (2, 2)

    Raises
    ------
    ValueError
        Unknown or missing names in ``par``, a non-positive mass, radius or inertia (named), or a
        physically impossible set (as :func:`whipple` refuses it).

    Examples
    --------
    >>> M, C1, K0, K2 = benchmark_matrices()  # some 10-20 s
    >>> print(M.round(8))
    [[80.81722     2.31941332]
     [ 2.31941332  0.29784188]]
    """
    check_route(route, DERIVATIONS)
    model = whipple(par)
    return linear_coefficients(model, *equations_of_motion(model, route))
