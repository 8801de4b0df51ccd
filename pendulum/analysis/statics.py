"""Where the bars settle under constant loads: statics in the cart's accelerating frame.

Independent of the equations of motion: this module writes the statics by
hand from the geometry of Figure 1 (mechanism.py's conventions) and solves it
with ``scipy.optimize.root``.

Once the bars stop moving relative to the cart, the three bodies move as one
rigid body, and the only horizontal forces on it are ``Fk`` and ``Fex`` (the
rail pushes vertically; gravity, ``Fey`` and the torques have no horizontal
resultant). So the whole system accelerates at

    a = (Fk + Fex) / (ma + m1 + m2).

In the cart's frame each bar then feels, besides gravity, the inertial force
``-m_i a`` at its mass centre. All loads are constant, so the statics is
stationarity of the potential-like function (relative coordinates, cart at 0)

    U(g1, g2) = sum_i m_i (g y_CMi + a x_CMi) + k1 g1^2 / 2 + k2 (g2 - g1)^2 / 2
                + M1 g1 - M2 (g1 - g2) - Me g2 - Fex x_E - Fey y_E,

whose terms are, in order: gravity and the inertial force; the springs; the
motors (bar i receives ``-M_i``, its predecessor ``+M_i``) and the couple
``Me`` on bar 2; the force at the end effector E. With the paper's eq. (21)
as printed (``reading="paper"``) the tip force has the arm ``l2`` about CM2
instead of ``l2/2``, which adds the couple ``(l2/2)(Fey sin g2 + Fex cos g2)``
on bar 2, i.e. the term ``-(l2/2)(Fex sin g2 - Fey cos g2)`` in ``U``
(see :func:`pendulum.symbolic.paper.paper_eq21_loads`).

An equilibrium is stable for bars on a cart of *prescribed* acceleration
``a`` when the Hessian of ``U`` is positive definite; the simulation of the
free cart is the dynamic check of where the motion actually settles.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pendulum.parameters import PAPER, Loads

__all__ = ["Equilibrium", "READINGS", "cart_acceleration", "potential", "gradient", "hessian",
           "generalized_forces", "equilibria", "settled"]

#: Readings of the tip force's moment in eq. (21): as derived (force applied at
#: E) or as printed in the paper.
READINGS = ("derived", "paper")


@dataclass(frozen=True)
class Equilibrium:
    """A relative equilibrium of the bars in the cart's frame.

    Attributes
    ----------
    gamma : ndarray, shape (2,)
        ``[gamma1, gamma2]`` [rad] (absolute angles, 0 hanging).
    acceleration : float
        The cart's (and the whole system's) acceleration [m/s^2].
    U : float
        The potential-like function at ``gamma`` [J].
    eigenvalues : ndarray, shape (2,)
        Of the Hessian of ``U`` [J/rad^2], ascending.
    """

    gamma: np.ndarray
    acceleration: float
    U: float
    eigenvalues: np.ndarray

    @property
    def stable(self):
        """Whether ``U`` has a strict minimum here."""
        return bool(self.eigenvalues[0] > 0)

    def state(self, x=0.0, xdot=0.0):
        """The full state ``[x, gamma1, gamma2, xdot, 0, 0]``."""
        return np.array([x, self.gamma[0], self.gamma[1], xdot, 0.0, 0.0])


def _constant_loads(loads):
    loads = Loads() if loads is None else loads
    if not isinstance(loads, Loads):
        raise ValueError(f"loads must be a Loads object or None, got {type(loads).__name__}")
    for name in ("Fk", "M1", "M2", "Me", "Fex", "Fey"):
        if callable(getattr(loads, name)):
            raise ValueError(f"loads.{name} must be a constant number for a static equilibrium, "
                             "got a callable")
    return loads


def _check_reading(reading):
    if reading not in READINGS:
        raise ValueError(f"reading must be one of {READINGS}, got {reading!r}")
    return reading


def cart_acceleration(params=PAPER, loads=None):
    """``(Fk + Fex) / (ma + m1 + m2)`` [m/s^2]: the acceleration once the bars are at rest
    relative to the cart (Newton's second law for the whole system along x).

    Parameters
    ----------
    params : Parameters
    loads : Loads or None
        Constant loads.

    Returns
    -------
    float
    """
    loads = _constant_loads(loads)
    return (loads.Fk + loads.Fex) / (params.ma + params.m1 + params.m2)


def _terms(gamma, params, loads, reading):
    p, L = params, _constant_loads(loads)
    g1, g2 = (float(v) for v in gamma)
    a = cart_acceleration(p, L)
    arm2 = 1.5 * p.l2 if _check_reading(reading) == "paper" else p.l2
    return p, L, g1, g2, a, arm2


def _check_gamma(gamma, name="gamma"):
    gamma = np.asarray(gamma, dtype=float)
    if gamma.shape != (2,) or not np.all(np.isfinite(gamma)):
        raise ValueError(f"{name} must be two finite angles [gamma1, gamma2] in rad, got {gamma!r}")
    return gamma


def _grad(g1, g2, p, L, a, arm2):
    s1, c1, s2, c2 = math.sin(g1), math.cos(g1), math.sin(g2), math.cos(g2)
    w1 = (p.m1 / 2 + p.m2) * p.l1  # first moment of mass about joint 1 (bar 2 acts at B)
    w2 = p.m2 * p.l2 / 2
    d1 = (p.g * w1 * s1 + a * w1 * c1 + p.k1 * g1 - p.k2 * (g2 - g1) + L.M1 - L.M2
          - p.l1 * (L.Fex * c1 + L.Fey * s1))
    d2 = (p.g * w2 * s2 + a * w2 * c2 + p.k2 * (g2 - g1) + L.M2 - L.Me
          - arm2 * (L.Fex * c2 + L.Fey * s2))
    return np.array([d1, d2])


def _hess(g1, g2, p, L, a, arm2):
    s1, c1, s2, c2 = math.sin(g1), math.cos(g1), math.sin(g2), math.cos(g2)
    w1 = (p.m1 / 2 + p.m2) * p.l1
    w2 = p.m2 * p.l2 / 2
    h11 = p.g * w1 * c1 - a * w1 * s1 + p.k1 + p.k2 + p.l1 * (L.Fex * s1 - L.Fey * c1)
    h22 = p.g * w2 * c2 - a * w2 * s2 + p.k2 + arm2 * (L.Fex * s2 - L.Fey * c2)
    return np.array([[h11, -p.k2], [-p.k2, h22]])


def potential(gamma, params=PAPER, loads=None, reading="derived"):
    """The potential-like function ``U(gamma1, gamma2)`` of the cart-frame statics [J].

    Parameters
    ----------
    gamma : array_like, shape (2,)
        ``[gamma1, gamma2]`` [rad].
    params : Parameters
    loads : Loads or None
        Constant loads.
    reading : {"derived", "paper"}
        The moment of the tip force in eq. (21): as derived or as printed.

    Returns
    -------
    float
    """
    p, L, g1, g2, a, _ = _terms(_check_gamma(gamma), params, loads, reading)
    s1, c1, s2, c2 = math.sin(g1), math.cos(g1), math.sin(g2), math.cos(g2)
    xc1, yc1 = p.l1 / 2 * s1, -p.l1 / 2 * c1
    xc2, yc2 = p.l1 * s1 + p.l2 / 2 * s2, -p.l1 * c1 - p.l2 / 2 * c2
    xe, ye = p.l1 * s1 + p.l2 * s2, -p.l1 * c1 - p.l2 * c2
    U = p.m1 * (p.g * yc1 + a * xc1) + p.m2 * (p.g * yc2 + a * xc2)
    U += p.k1 * g1**2 / 2 + p.k2 * (g2 - g1) ** 2 / 2
    U += L.M1 * g1 - L.M2 * (g1 - g2) - L.Me * g2 - L.Fex * xe - L.Fey * ye
    if reading == "paper":
        U -= p.l2 / 2 * (L.Fex * s2 - L.Fey * c2)
    return float(U)


def gradient(gamma, params=PAPER, loads=None, reading="derived"):
    """``dU/dgamma``: minus the generalized forces on ``gamma1, gamma2`` in the cart's
    frame at rest. Zero at an equilibrium.

    Parameters
    ----------
    gamma, params, loads, reading
        As for :func:`potential`.

    Returns
    -------
    ndarray, shape (2,)
    """
    p, L, g1, g2, a, arm2 = _terms(_check_gamma(gamma), params, loads, reading)
    return _grad(g1, g2, p, L, a, arm2)


def hessian(gamma, params=PAPER, loads=None, reading="derived"):
    """Second derivatives of ``U`` [J/rad^2].

    Parameters
    ----------
    gamma, params, loads, reading
        As for :func:`potential`.

    Returns
    -------
    ndarray, shape (2, 2)
    """
    p, L, g1, g2, a, arm2 = _terms(_check_gamma(gamma), params, loads, reading)
    return _hess(g1, g2, p, L, a, arm2)


def generalized_forces(gamma, params=PAPER, loads=None, reading="derived"):
    """The generalized forces on ``gamma1, gamma2`` at rest in the cart's frame, term by term.

    Each entry is ``-dU/dgamma`` of one term of :func:`potential` [N m]; they
    sum to ``-gradient(...)``, so at an equilibrium they cancel.

    Parameters
    ----------
    gamma, params, loads, reading
        As for :func:`potential`.

    Returns
    -------
    dict of str -> ndarray, shape (2,)
        Keys ``"gravity"``, ``"inertial force -m a"``, ``"springs k1, k2"``,
        ``"motors M1, M2"``, ``"couple Me"``, ``"tip force Fex, Fey"`` and, for
        ``reading="paper"``, ``"extra couple of printed eq. (21)"``.
    """
    p, L, g1, g2, a, arm2 = _terms(_check_gamma(gamma), params, loads, reading)
    s1, c1, s2, c2 = math.sin(g1), math.cos(g1), math.sin(g2), math.cos(g2)
    w1 = (p.m1 / 2 + p.m2) * p.l1
    w2 = p.m2 * p.l2 / 2
    out = {
        "gravity": -p.g * np.array([w1 * s1, w2 * s2]),
        "inertial force -m a": -a * np.array([w1 * c1, w2 * c2]),
        "springs k1, k2": np.array([-p.k1 * g1 + p.k2 * (g2 - g1), -p.k2 * (g2 - g1)]),
        "motors M1, M2": np.array([-L.M1 + L.M2, -L.M2]),
        "couple Me": np.array([0.0, L.Me]),
        "tip force Fex, Fey": np.array([p.l1 * (L.Fex * c1 + L.Fey * s1), p.l2 * (L.Fex * c2 + L.Fey * s2)]),
    }
    if reading == "paper":
        out["extra couple of printed eq. (21)"] = np.array([0.0, (arm2 - p.l2) * (L.Fex * c2 + L.Fey * s2)])
    return out


def _search_box(params, loads, reading):
    """Ranges of ``gamma1`` and of ``phi = gamma2 - gamma1`` that hold every equilibrium.

    The equations are ``k1 g1 - k2 phi + R1 = 0`` and ``k2 phi + R2 = 0`` with
    ``R1, R2`` bounded (trigonometric terms and constant torques), so
    ``|g1| <= (max|R1| + max|R2|) / k1`` and ``|phi| <= max|R2| / k2``. Without a
    spring the equations are 2 pi-periodic in that direction and one period is
    enough.
    """
    p, L = params, _constant_loads(loads)
    a = cart_acceleration(p, L)
    arm2 = 1.5 * p.l2 if reading == "paper" else p.l2
    F = math.hypot(L.Fex, L.Fey)
    r1 = math.hypot(p.g, a) * (p.m1 / 2 + p.m2) * p.l1 + abs(L.M1 - L.M2) + p.l1 * F
    r2 = math.hypot(p.g, a) * p.m2 * p.l2 / 2 + abs(L.M2 - L.Me) + arm2 * F
    g1 = (r1 + r2) / p.k1 if p.k1 > 0 else math.pi
    phi = r2 / p.k2 if p.k2 > 0 else math.pi
    return g1, phi


def _wrap(v):
    """Angle(s) reduced to (-pi, pi]."""
    return math.pi - (math.pi - v) % (2 * math.pi)


def _reduce(gamma, params):
    """One representative of a root in the directions without a spring, where the
    equations are periodic: ``gamma1`` (both bars turned together) if ``k1 = 0``,
    ``phi = gamma2 - gamma1`` if ``k2 = 0``."""
    if params.k1 == 0 and params.k2 == 0:
        return np.array([_wrap(gamma[0]), _wrap(gamma[1])])
    g1, phi = gamma[0], gamma[1] - gamma[0]
    if params.k1 == 0:
        g1 = _wrap(g1)
    if params.k2 == 0:
        phi = _wrap(phi)
    return np.array([g1, g1 + phi])


def _distance(u, v, params):
    d1, dphi = u[0] - v[0], (u[1] - u[0]) - (v[1] - v[0])
    if params.k1 == 0:
        d1 = _wrap(d1)
    if params.k2 == 0:
        dphi = _wrap(dphi)
    return max(abs(d1), abs(dphi))


def _window(box, centre, periodic):
    """``(low, high)`` of one period about ``centre``, cut to the proven box ``[-box, box]``."""
    if periodic:
        return centre - math.pi, centre + math.pi
    return max(-box, centre - math.pi), min(box, centre + math.pi)


def equilibria(params=PAPER, loads=None, reading="derived", *, around=(0.0, 0.0), spacing=0.5):
    """The relative equilibria of the bars in the cart's frame within one turn of
    ``around``, lowest ``U`` first.

    Starts ``scipy.optimize.root`` (with the analytic Hessian as Jacobian) from
    a grid over the window ``|gamma1 - around[0]| <= pi``,
    ``|(gamma2 - gamma1) - (around[1] - around[0])| <= pi``, cut to a box proven
    to contain every equilibrium (see :func:`_search_box`), keeps the converged
    roots and merges duplicates. The window is one period of the equations in
    each direction, so the cost does not depend on the springs: with stiff
    springs (the box fits in the window) the list is complete; with weak ones
    there are further equilibria a turn or more away, found by moving ``around``
    or, for the one a motion reaches, by :func:`settled`. Directions without a
    spring are periodic, so each root is reported once: with ``gamma1`` in
    ``(-pi, pi]`` if ``k1 = 0``, with ``gamma2 - gamma1`` in ``(-pi, pi]`` if
    ``k2 = 0``, with both angles in ``(-pi, pi]`` if both are 0.

    Parameters
    ----------
    params : Parameters
    loads : Loads or None
        Constant loads.
    reading : {"derived", "paper"}
        The moment of the tip force in eq. (21): as derived or as printed.
    around : array_like, shape (2,), optional
        ``[gamma1, gamma2]`` [rad] at the centre of the window; default hanging.
    spacing : float, optional
        Grid spacing of the starting points [rad], ``0 < spacing <= 1``.

    Returns
    -------
    list of Equilibrium
    """
    from scipy.optimize import root

    _check_reading(reading)
    loads = _constant_loads(loads)
    around = _check_gamma(around, "around")
    if isinstance(spacing, bool) or not isinstance(spacing, (int, float)) or not 0 < spacing <= 1:
        raise ValueError(f"spacing must be a number with 0 < spacing <= 1, got {spacing!r}")
    box1, boxphi = _search_box(params, loads, reading)
    lo1, hi1 = _window(box1, around[0], params.k1 == 0)
    lophi, hiphi = _window(boxphi, around[1] - around[0], params.k2 == 0)
    if lo1 > hi1 or lophi > hiphi:
        return []
    found = []
    a = cart_acceleration(params, loads)
    const = (params, loads, a, 1.5 * params.l2 if reading == "paper" else params.l2)
    for g1 in np.linspace(lo1, hi1, int(math.ceil((hi1 - lo1) / spacing)) + 1):
        for phi in np.linspace(lophi, hiphi, int(math.ceil((hiphi - lophi) / spacing)) + 1):
            # The raw functions: a start where the Hessian is singular can send
            # the iteration to non-finite values, which just means no root here.
            sol = root(lambda g: _grad(g[0], g[1], *const), [g1, g1 + phi],
                       jac=lambda g: _hess(g[0], g[1], *const), method="hybr", tol=1e-13)
            # Judged by the residual: hybr reports "no progress" when a step lands on the root.
            if (not np.all(np.isfinite(sol.x))
                    or np.max(np.abs(_grad(sol.x[0], sol.x[1], *const))) > 1e-9):
                continue
            gam = _reduce(np.array(sol.x, dtype=float), params)
            # Newton may leave the window; such a root belongs to another turn.
            if not (lo1 - 1e-9 <= gam[0] <= hi1 + 1e-9 and lophi - 1e-9 <= gam[1] - gam[0] <= hiphi + 1e-9):
                continue
            if any(_distance(gam, e.gamma, params) < 1e-7 for e in found):
                continue
            found.append(_equilibrium(gam, params, loads, reading))
    return sorted(found, key=lambda e: e.U)


def _equilibrium(gamma, params, loads, reading):
    eig = np.linalg.eigvalsh(hessian(gamma, params, loads, reading))
    return Equilibrium(gamma, cart_acceleration(params, loads), potential(gamma, params, loads, reading), eig)


def _descend(start, params, loads, reading):
    """The minimum of ``U`` that steepest descent from ``start`` runs into, or None.

    The flow ``dgamma/dtau = -grad U / s`` (``s`` a stiffness scale, so ``tau`` is
    dimensionless) is integrated until the gradient is small, then Newton polishes
    the root. Bounded: ``tau <= 1e4`` and a step budget, so constant torques that
    nothing can hold (``U`` falls without bound) end in None, not in a hang.
    """
    from scipy.integrate import solve_ivp
    from scipy.optimize import root

    a = cart_acceleration(params, loads)
    const = (params, loads, a, 1.5 * params.l2 if reading == "paper" else params.l2)
    p = params
    s = math.hypot(p.g, a) * (p.m1 + p.m2) * (p.l1 + p.l2) + p.k1 + p.k2

    def flow(_, g):
        return -_grad(g[0], g[1], *const) / s

    def close(_, g):
        return np.max(np.abs(_grad(g[0], g[1], *const))) / s - 1e-6
    close.terminal = True

    g = np.array(start, dtype=float)
    if close(0.0, g) > 0:
        run = solve_ivp(flow, (0.0, 1e4), g, method="LSODA", events=close, rtol=1e-8, atol=1e-10)
        if run.status != 1:   # the flow never came close to a root
            return None
        g = run.y[:, -1]
    sol = root(lambda v: _grad(v[0], v[1], *const), g, jac=lambda v: _hess(v[0], v[1], *const),
               method="hybr", tol=1e-13)
    # Judge by the residual, as equilibria() does: hybr reports "no progress"
    # when it starts on the root.
    x = np.array(sol.x, dtype=float)
    if not (np.all(np.isfinite(x)) and np.max(np.abs(x - g)) <= 1e-2
            and np.max(np.abs(_grad(x[0], x[1], *const))) <= 1e-9):
        return None
    return _equilibrium(x, params, loads, reading)


def settled(params=PAPER, loads=None, reading="derived", start=None, *, lowest=False, near=None):
    """The stable relative equilibrium the bars settle in.

    By default, the one reached from ``start`` (the bars at rest there; default
    hanging) by steepest descent of ``U``: a damped motion loses energy in the
    cart's frame and ends at a minimum of ``U``, and for the loads of Figure 4b
    it is the one the simulated motion reaches, for every ``k1`` from 40 down to 0
    (``tests/analysis/test_statics.py``). Unlike a search of all roots, its cost does
    not depend on the springs. With ``lowest=True``, the stable equilibrium of
    lowest ``U`` among :func:`equilibria` within one turn of ``start`` instead.

    Parameters
    ----------
    params : Parameters
    loads : Loads or None
        Constant loads.
    reading : {"derived", "paper"}
        The moment of the tip force in eq. (21).
    start : array_like, shape (2,), optional
        Angles ``[gamma1, gamma2]`` [rad] the bars start from; default ``[0, 0]``.
    lowest : bool, optional
        Return the lowest-``U`` stable equilibrium near ``start`` instead.
    near : array_like, shape (2,), optional
        Former name of ``start``, still accepted.

    Returns
    -------
    Equilibrium
        With the angles the motion reaches (not reduced to one turn).

    Raises
    ------
    ValueError
        If there is no stable equilibrium to settle in (for example motor
        torques that gravity and springs cannot hold).
    """
    _check_reading(reading)
    loads = _constant_loads(loads)
    if near is not None:
        if start is not None:
            raise ValueError("give start or near (its former name), not both")
        start = near
    start = np.zeros(2) if start is None else _check_gamma(start, "start")
    if lowest:
        stable = [e for e in equilibria(params, loads, reading, around=start) if e.stable]
        if stable:
            return stable[0]
    else:
        e = _descend(start, params, loads, reading)
        if e is not None and e.stable:
            return e
    raise ValueError("no stable equilibrium: the constant loads cannot be held "
                     "by gravity and the springs" + ("" if lowest else " from this start"))
