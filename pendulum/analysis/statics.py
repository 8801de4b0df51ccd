"""Where the bars settle under constant loads: statics in the cart's accelerating frame, for any n.

Independent of the equations of motion: this module writes the statics by
hand from the geometry of Figure 1 (mechanism.py's conventions: bar i hangs
from the tip of bar i - 1, the first from the cart) and solves it with
Newton's method and ``scipy.optimize.root``.

Once the bars stop moving relative to the cart, the cart and bars move as one
rigid body, and the only horizontal forces on it are ``Fk`` and ``Fex`` (the
rail pushes vertically; gravity, ``Fey`` and the torques have no horizontal
resultant). So the whole system accelerates at

    a = (Fk + Fex) / (ma + m1 + ... + mn).

In the cart's frame each bar then feels, besides gravity, the inertial force
``-m_i a`` at its mass centre. All loads are constant, so the statics is
stationarity of the potential-like function (absolute angles, the cart at 0,
``phi_i = gamma_i - gamma_{i-1}`` the angle of joint i, ``gamma_0 = 0``)

    U(gamma) = sum_i m_i (g y_CMi + a x_CMi) + sum_i k_i phi_i^2 / 2
               + sum_i M_i phi_i - Me gamma_n - Fex x_E - Fey y_E,

whose terms are, in order: gravity and the inertial force; the springs; the
motors (bar i receives ``-M_i``, its predecessor ``+M_i``) and the couple
``Me`` on the last bar; the force at the end effector E. With the paper's
eq. (21) as printed (``reading="paper"``, two bars only) the tip force has the
arm ``l2`` about CM2 instead of ``l2/2``, which adds the couple
``(l2/2)(Fey sin g2 + Fex cos g2)`` on bar 2, i.e. the term
``-(l2/2)(Fex sin g2 - Fey cos g2)`` in ``U``
(see :func:`pendulum.analysis.printed_loads.paper_eq21_loads`).

An equilibrium is stable for bars on a cart of *prescribed* acceleration
``a`` when the Hessian of ``U`` is positive definite; the simulation of the
free cart is the dynamic check of where the motion actually settles.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pendulum.checks import ArgumentTypeError, check_choice, check_flag, check_number, check_state
from pendulum.model import model_of
from pendulum.parameters import PAPER, Loads

__all__ = ["Equilibrium", "READINGS", "MAX_STARTS", "cart_acceleration", "potential", "gradient", "hessian",
           "generalized_forces", "equilibria", "settled"]

#: Readings of the tip force's moment in eq. (21): as derived (force applied at
#: E) or as printed in the paper.
READINGS = ("derived", "paper")

#: The most starting points :func:`equilibria` takes (its grid has
#: ``(2 pi / spacing)^n`` of them): 2e5 take a second; more is a search that
#: would not end in a lesson's time (a larger ``spacing``, or :func:`settled`).
MAX_STARTS = 200_000


@dataclass(frozen=True)
class Equilibrium:
    """A relative equilibrium of the bars in the cart's frame.

    Attributes
    ----------
    gamma : ndarray, shape (n,)
        ``[gamma1, ..., gamman]`` [rad] (absolute angles, 0 hanging).
    acceleration : float
        The cart's (and the whole system's) acceleration [m/s^2].
    U : float
        The potential-like function at ``gamma`` [J].
    eigenvalues : ndarray, shape (n,)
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
        """The full state ``[x, gamma1, ..., gamman, xdot, 0, ..., 0]``."""
        n = self.gamma.size
        return np.concatenate([[x], self.gamma, [xdot], np.zeros(n)])


class _Statics:
    """The constants of one problem (parameters, constant loads, reading), checked once."""

    def __init__(self, params, loads, reading):
        self.n = n = model_of(params).n
        check_choice("reading", reading, READINGS)
        if reading == "paper" and n != 2:
            raise ValueError(f"reading='paper' is the paper's printed eq. (21) for two bars, got n = {n}")
        loads = Loads() if loads is None else loads
        if not isinstance(loads, Loads):
            raise ArgumentTypeError(f"loads must be a Loads object or None, got {type(loads).__name__}")
        values = loads.as_tuple(n)
        for name, v in zip(model_of(params).input_names, values):
            if callable(v):
                raise ValueError(f"loads.{name} must be a constant number for a static equilibrium, "
                                 "got a callable")
        Fk, *M, Me, Fex, Fey = values
        p = params
        self.g, self.m, self.l, self.k = p.g, np.array(p.m), np.array(p.l), np.array(p.k)
        self.M = np.array(M)
        self.Me, self.Fex, self.Fey = Me, Fex, Fey
        self.a = (Fk + Fex) / (p.ma + sum(p.m))
        self.reading = reading
        # First moment of mass about joint j: bar j at l_j / 2, every bar after it at l_j.
        after = np.concatenate([np.cumsum(self.m[::-1])[::-1][1:], [0.0]])
        self.w = (self.m / 2 + after) * self.l
        self.arm = self.l.copy()  # the tip force's arm on each bar's angle
        if reading == "paper":
            self.arm[-1] = 1.5 * self.l[-1]
        k_next = np.concatenate([self.k[1:], [0.0]])
        self.k_next = k_next
        # Motor and couple torques on each angle: M_j - M_{j+1}, and -Me on the last.
        self.torque = self.M - np.concatenate([self.M[1:], [0.0]])
        self.torque[-1] -= Me
        self.periodic = self.k == 0  # joint angles without a spring

    def relative(self, gamma):
        """Joint angles ``phi`` from absolute ``gamma`` (along axis 0)."""
        return np.diff(gamma, axis=0, prepend=0.0)

    def grad(self, G):
        """``dU/dgamma`` at ``G``, shape ``(n,)`` or ``(n, N)``."""
        s, c = np.sin(G), np.cos(G)
        phi = self.relative(G)
        col = (slice(None),) + (None,) * (G.ndim - 1)
        spring = self.k[col] * phi
        spring_next = np.concatenate([spring[1:], np.zeros_like(spring[:1])])
        return (self.w[col] * (self.g * s + self.a * c) + spring - spring_next + self.torque[col]
                - self.arm[col] * (self.Fex * c + self.Fey * s))

    def hess(self, G):
        """The Hessian of ``U`` at ``G``, shape ``(n, n)`` or ``(N, n, n)``."""
        s, c = np.sin(G), np.cos(G)
        col = (slice(None),) + (None,) * (G.ndim - 1)
        diag = (self.w[col] * (self.g * c - self.a * s) + (self.k + self.k_next)[col]
                + self.arm[col] * (self.Fex * s - self.Fey * c))
        n = self.n
        H = np.zeros(G.shape[1:] + (n, n))
        idx = np.arange(n)
        H[..., idx, idx] = np.moveaxis(diag, 0, -1)
        H[..., idx[:-1], idx[1:]] = -self.k[1:]
        H[..., idx[1:], idx[:-1]] = -self.k[1:]
        return H

    def potential(self, gamma):
        s, c = np.sin(gamma), np.cos(gamma)
        xP, yP = np.cumsum(self.l * s), -np.cumsum(self.l * c)
        x0, y0 = np.concatenate([[0.0], xP[:-1]]), np.concatenate([[0.0], yP[:-1]])
        xc, yc = x0 + self.l / 2 * s, y0 - self.l / 2 * c
        phi = self.relative(gamma)
        U = float(np.sum(self.m * (self.g * yc + self.a * xc)) + np.sum(self.k * phi**2) / 2
                  + np.sum(self.M * phi) - self.Me * gamma[-1] - self.Fex * xP[-1] - self.Fey * yP[-1])
        if self.reading == "paper":
            U -= self.l[-1] / 2 * (self.Fex * s[-1] - self.Fey * c[-1])
        return U

    def equilibrium(self, gamma):
        return Equilibrium(gamma, self.a, self.potential(gamma), np.linalg.eigvalsh(self.hess(gamma)))

    def scale(self):
        """A stiffness scale of ``U`` [N m/rad]: makes the descent's time dimensionless."""
        return math.hypot(self.g, self.a) * float(self.m.sum()) * float(self.l.sum()) + float(self.k.sum())


def _check_gamma(name, gamma, n):
    return check_state(name, gamma, n, batch=False)


def cart_acceleration(params=PAPER, loads=None):
    """``(Fk + Fex) / (ma + m1 + ... + mn)`` [m/s^2]: the acceleration once the bars are at rest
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
    return _Statics(params, loads, "derived").a


def potential(gamma, params=PAPER, loads=None, reading="derived"):
    """The potential-like function ``U(gamma)`` of the cart-frame statics [J].

    Parameters
    ----------
    gamma : array_like, shape (n,)
        ``[gamma1, ..., gamman]`` [rad].
    params : Parameters
    loads : Loads or None
        Constant loads.
    reading : {"derived", "paper"}
        The moment of the tip force in eq. (21): as derived or as printed (two bars).

    Returns
    -------
    float
    """
    st = _Statics(params, loads, reading)
    return st.potential(_check_gamma("gamma", gamma, st.n))


def gradient(gamma, params=PAPER, loads=None, reading="derived"):
    """``dU/dgamma``: minus the generalized forces on the bar angles in the cart's
    frame at rest. Zero at an equilibrium.

    Parameters
    ----------
    gamma, params, loads, reading
        As for :func:`potential`.

    Returns
    -------
    ndarray, shape (n,)
    """
    st = _Statics(params, loads, reading)
    return st.grad(_check_gamma("gamma", gamma, st.n))


def hessian(gamma, params=PAPER, loads=None, reading="derived"):
    """Second derivatives of ``U`` [J/rad^2].

    Parameters
    ----------
    gamma, params, loads, reading
        As for :func:`potential`.

    Returns
    -------
    ndarray, shape (n, n)
    """
    st = _Statics(params, loads, reading)
    return st.hess(_check_gamma("gamma", gamma, st.n))


def generalized_forces(gamma, params=PAPER, loads=None, reading="derived"):
    """The generalized forces on the bar angles at rest in the cart's frame, term by term.

    Each entry is ``-dU/dgamma`` of one term of :func:`potential` [N m]; they
    sum to ``-gradient(...)``, so at an equilibrium they cancel.

    Parameters
    ----------
    gamma, params, loads, reading
        As for :func:`potential`.

    Returns
    -------
    dict of str -> ndarray, shape (n,)
        Keys ``"gravity"``, ``"inertial force -m a"``, ``"springs k1, ..., kn"``,
        ``"motors M1, ..., Mn"``, ``"couple Me"``, ``"tip force Fex, Fey"`` and, for
        ``reading="paper"``, ``"extra couple of printed eq. (21)"``.
    """
    st = _Statics(params, loads, reading)
    gamma = _check_gamma("gamma", gamma, st.n)
    s, c = np.sin(gamma), np.cos(gamma)
    spring = st.k * st.relative(gamma)
    couple = np.zeros(st.n)
    couple[-1] = st.Me
    names = lambda letter: ", ".join(f"{letter}{i}" for i in range(1, st.n + 1))
    out = {
        "gravity": -st.g * st.w * s,
        "inertial force -m a": -st.a * st.w * c,
        f"springs {names('k')}": -spring + np.concatenate([spring[1:], [0.0]]),
        f"motors {names('M')}": -(st.M - np.concatenate([st.M[1:], [0.0]])),
        "couple Me": couple,
        "tip force Fex, Fey": st.l * (st.Fex * c + st.Fey * s),
    }
    if reading == "paper":
        out["extra couple of printed eq. (21)"] = (st.arm - st.l) * (st.Fex * c + st.Fey * s)
    return out


def _wrap(v):
    """Angle(s) reduced to (-pi, pi]."""
    return np.pi - np.mod(np.pi - v, 2 * np.pi)


def _search_box(st):
    """Half-widths of the ranges of the joint angles ``phi`` that hold every equilibrium.

    In joint angles the equations are ``k_j phi_j + sum_{i >= j} R_i = 0``
    (``R_i`` the rest of ``dU/dgamma_i``: trigonometric terms and constant
    torques, ``|R_i| <= r_i``), so ``|phi_j| <= sum_{i >= j} r_i / k_j``. Without
    a spring the equations are 2 pi-periodic in that direction and one period
    is enough.
    """
    r = math.hypot(st.g, st.a) * st.w + np.abs(st.torque) + st.arm * math.hypot(st.Fex, st.Fey)
    tail = np.cumsum(r[::-1])[::-1]
    with np.errstate(divide="ignore"):
        return np.where(st.periodic, math.pi, tail / np.where(st.periodic, 1.0, st.k))


def _reduce(gamma, st):
    """One representative of a root in the directions without a spring, where the
    equations are periodic: each such joint angle in ``(-pi, pi]``; with no spring at
    all, each absolute angle."""
    if st.periodic.all():
        return _wrap(gamma)
    phi = st.relative(gamma)
    phi = np.where(st.periodic, _wrap(phi), phi)
    return np.cumsum(phi)


def _distance(u, v, st):
    d = st.relative(u) - st.relative(v)
    return float(np.abs(np.where(st.periodic, _wrap(d), d)).max())


def _newton(st, G, iterations=60, max_step=0.5):
    """Newton's method on ``grad U = 0`` from every column of ``G`` at once, each step at most
    ``max_step`` rad (so a start near a singular Hessian is not thrown a turn away)."""
    for _ in range(iterations):
        with np.errstate(all="ignore"):
            r = st.grad(G)
            H = st.hess(G)
            ok = np.isfinite(r).all(axis=0) & np.isfinite(H).all(axis=(1, 2))
            ok &= np.abs(np.linalg.det(np.where(ok[:, None, None], H, np.eye(st.n)))) > 1e-300
            step = np.zeros_like(G)
            if ok.any():
                step[:, ok] = np.linalg.solve(H[ok], r[:, ok].T[..., None])[..., 0].T
            size = np.abs(step).max(axis=0)
            step *= np.minimum(1.0, max_step / np.where(size > 0, size, 1.0))
            G = np.where(ok, G - step, np.nan)
        if np.all(~np.isfinite(G[0]) | (size < 1e-15)):
            break
    return G


def _polish(st, gamma):
    """``gamma`` refined by ``scipy.optimize.root`` (Powell's hybrid method), or None if no root is there."""
    from scipy.optimize import root

    sol = root(st.grad, gamma, jac=st.hess, method="hybr", tol=1e-13)
    # Judged by the residual: hybr reports "no progress" when it starts on the root.
    x = np.array(sol.x, dtype=float)
    if not (np.all(np.isfinite(x)) and np.abs(st.grad(x)).max() <= 1e-9):
        return None
    return x


def equilibria(params=PAPER, loads=None, reading="derived", *, around=None, spacing=0.5):
    """The relative equilibria of the bars in the cart's frame within one turn of
    ``around``, lowest ``U`` first.

    Newton's method runs from every point of a grid over the window
    ``|phi_j - phi_j(around)| <= pi`` of each joint angle ``phi_j = gamma_j -
    gamma_{j-1}``, cut to a box proven to contain every equilibrium (see
    :func:`_search_box`); ``scipy.optimize.root`` polishes the converged roots,
    and duplicates are merged. The window is one period of the equations in
    each direction, so the cost does not depend on the springs: with stiff
    springs (the box fits in the window) the list is complete; with weak ones
    there are further equilibria a turn or more away, found by moving ``around``
    or, for the one a motion reaches, by :func:`settled`. Directions without a
    spring are periodic, so each root is reported once: with that joint angle in
    ``(-pi, pi]``, or with every angle in ``(-pi, pi]`` if there is no spring.

    Parameters
    ----------
    params : Parameters
    loads : Loads or None
        Constant loads.
    reading : {"derived", "paper"}
        The moment of the tip force in eq. (21): as derived or as printed (two bars).
    around : array_like, shape (n,), optional
        ``[gamma1, ..., gamman]`` [rad] at the centre of the window; default hanging.
    spacing : float, optional
        Grid spacing of the starting points [rad], ``0 < spacing <= 1``; the grid
        may hold at most :data:`MAX_STARTS` points.

    Returns
    -------
    list of Equilibrium

    Raises
    ------
    ValueError
        On a bad argument, or a grid of more than :data:`MAX_STARTS` points
        (many bars at a fine spacing).
    """
    st = _Statics(params, loads, reading)
    n = st.n
    around = np.zeros(n) if around is None else _check_gamma("around", around, n)
    spacing = check_number("spacing", spacing, low=0, high=1, strict=True, unit="rad")
    box = _search_box(st)
    centre = st.relative(around)
    lo = np.where(st.periodic, centre - math.pi, np.maximum(-box, centre - math.pi))
    hi = np.where(st.periodic, centre + math.pi, np.minimum(box, centre + math.pi))
    if np.any(lo > hi):
        return []
    counts = [int(math.ceil((h - l_) / spacing)) + 1 for l_, h in zip(lo, hi)]
    if math.prod(counts) > MAX_STARTS:
        raise ValueError(f"the grid of starts for n = {n} bars at spacing = {spacing:g} rad has "
                         f"{math.prod(counts)} points, more than MAX_STARTS = {MAX_STARTS}: pass a larger "
                         "spacing, or use settled() for the equilibrium a motion reaches")
    axes = [np.linspace(l_, h, c) for l_, h, c in zip(lo, hi, counts)]
    phi = np.stack([a.ravel() for a in np.meshgrid(*axes, indexing="ij")])
    G = _newton(st, np.cumsum(phi, axis=0))
    with np.errstate(invalid="ignore"):
        close = np.isfinite(G).all(axis=0) & (np.abs(st.grad(G)).max(axis=0) < 1e-6)
    found = []
    tol = 1e-9
    for start in G[:, close].T:
        gam = _reduce(start, st)
        if any(_distance(gam, e.gamma, st) < 1e-7 for e in found):
            continue
        gam = _polish(st, gam)
        if gam is None:
            continue
        gam = _reduce(gam, st)
        rel = st.relative(gam)
        # Newton may leave the window; such a root belongs to another turn.
        if np.any(rel < lo - tol) or np.any(rel > hi + tol):
            continue
        if any(_distance(gam, e.gamma, st) < 1e-7 for e in found):
            continue
        found.append(st.equilibrium(gam))
    return sorted(found, key=lambda e: e.U)


def _descend(st, start):
    """The minimum of ``U`` that steepest descent from ``start`` runs into, or None.

    The flow ``dgamma/dtau = -grad U / s`` (``s`` a stiffness scale, so ``tau`` is
    dimensionless) is integrated until the gradient is small, then Newton polishes
    the root. Bounded: ``tau <= 1e4`` and a step budget, so constant torques that
    nothing can hold (``U`` falls without bound) end in None, not in a hang.
    """
    from scipy.integrate import solve_ivp

    s = st.scale()

    def flow(_, g):
        return -st.grad(g) / s

    def close(_, g):
        return np.max(np.abs(st.grad(g))) / s - 1e-6
    close.terminal = True

    g = np.array(start, dtype=float)
    if close(0.0, g) > 0:
        run = solve_ivp(flow, (0.0, 1e4), g, method="LSODA", events=close, rtol=1e-8, atol=1e-10)
        if run.status != 1:   # the flow never came close to a root
            return None
        g = run.y[:, -1]
    x = _polish(st, g)
    if x is None or np.max(np.abs(x - g)) > 1e-2:
        return None
    return st.equilibrium(x)


def settled(params=PAPER, loads=None, reading="derived", start=None, *, lowest=False):
    """The stable relative equilibrium the bars settle in.

    By default, the one reached from ``start`` (the bars at rest there; default
    hanging) by steepest descent of ``U``: a damped motion loses energy in the
    cart's frame and ends at a minimum of ``U``, and for the loads of Figure 4b
    it is the one the simulated motion reaches, for every ``k1`` from 40 down to 0
    (``tests/analysis/test_statics.py``). Unlike a search of all roots, its cost does
    not depend on the springs or grow with n. With ``lowest=True``, the stable
    equilibrium of lowest ``U`` among :func:`equilibria` within one turn of
    ``start`` instead.

    Parameters
    ----------
    params : Parameters
    loads : Loads or None
        Constant loads.
    reading : {"derived", "paper"}
        The moment of the tip force in eq. (21) (``"paper"``: two bars).
    start : array_like, shape (n,), optional
        Angles ``[gamma1, ..., gamman]`` [rad] the bars start from; default hanging.
    lowest : bool, optional
        Return the lowest-``U`` stable equilibrium near ``start`` instead.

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
    st = _Statics(params, loads, reading)
    start = np.zeros(st.n) if start is None else _check_gamma("start", start, st.n)
    if check_flag("lowest", lowest):
        stable = [e for e in equilibria(params, loads, reading, around=start) if e.stable]
        if stable:
            return stable[0]
    else:
        e = _descend(st, start)
        if e is not None and e.stable:
            return e
    raise ValueError("no stable equilibrium: the constant loads cannot be held "
                     "by gravity and the springs" + ("" if lowest else " from this start"))
