"""Swing-up from hanging to upright with the cart force alone (notebook 08).

Graichen, Treuer and Zeitz (*Swing-up of the double pendulum on a cart by
feedforward and feedback control with experimental validation*, Automatica 43,
2007) split the task in two:

* **Feed-forward: a two-point boundary value problem.** The cart position
  ``x(t)`` is the flat output of the cart subsystem: take its acceleration
  ``a = xddot`` as the input, and the two bar rows of ``M(q) qddot = f`` give
  ``gamma_ddot`` as a function of ``(gamma, gamma_dot, a)`` (the *internal
  dynamics*, :func:`internal_accelerations`); the cart row then gives ``Fk``
  (:func:`cart_force`). ``x(t)`` is a polynomial with ``x, xdot, xddot`` zero at
  both ends (:class:`CartPath`); four of its coefficients are free parameters,
  so that the four internal states meet eight boundary conditions (hanging at
  rest at ``t = 0``, upright at rest at ``t = duration``):
  :func:`solve_internal_bvp`, by :func:`scipy.integrate.solve_bvp`.
* **Feedback: time-varying LQR** along the nominal trajectory, the Riccati
  differential equation integrated backwards from the upright LQR's ``S``
  (:meth:`SwingUp.controller`), then the upright LQR of notebook 06.

The BVP needs a good initial guess. From a naive one (angles ramping from 0 to
pi, the cart at rest) ``solve_bvp`` does not converge for Table 1's heavy 1 m
bars (notebook 08 shows it). The guess comes from **direct collocation**
(:func:`collocate`: trapezoidal defects on a grid, minimum ``int Fk^2 dt``
subject to the rail and the force limit, by SLSQP), which converges from the
naive guess; the BVP then polishes it into a solution of the model's equations.
Collocation on 50 intervals takes about 140 times one 20 s simulation (15 s on
a quiet 2-core machine, ``benchmarks/swing_up.py --collocation``), too slow for
a notebook, so the solution for the defaults is shipped (:data:`WARM_START`) and the BVP
re-solved from it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from pendulum.checks import check_number
from pendulum.model import model_for, model_of
from pendulum.parameters import PAPER, Parameters
from pendulum.simulation import IntegrationError


def _check_params(params):
    model_of(params)
    return params

__all__ = ["swing_up", "SwingUp", "CartPath", "collocate", "Collocation", "solve_internal_bvp",
           "internal_accelerations", "cart_force", "DEFAULT_DURATION", "DEFAULT_RAIL",
           "DEFAULT_FORCE_LIMIT", "WARM_START", "COLLOCATED", "shipped_start", "TRACKING_Q"]

#: Defaults (notebook 08 explains them). 2.5 s: about 8 of the bars' time constants
#: sqrt(l/g) = 0.32 s; the plan then needs |x| <= 1.33 m and |Fk| <= 83 N, 1.7 times the
#: machine's weight (5 kg x 9.98 = 50 N). In trials with minimum-force collocation, a
#: shorter swing needed more force and a longer one more rail (at 4 s it ran into a
#: +-2 m rail).
DEFAULT_DURATION = 2.5
#: The largest |x| allowed [m]: a 3 m track (plus the cart) for a 2 m tall pendulum.
DEFAULT_RAIL = 1.5
#: The largest |Fk| allowed [N]: a belt-driven cart's motor; 1.2 times the plan's
#: peak, leaving room for the feedback (+5 % masses need 87 N).
DEFAULT_FORCE_LIMIT = 100.0

#: The LQR state weight, along the swing and upright (``R = 1``). Notebook 06's
#: ``Q = I`` leaves the cart creeping back with a 3 s time constant (poles
#: -0.33 +- 0.30j): after a swing-up with masses 5 % off, the cart still moves at
#: 1e-2 m/s 5 s later. Weighting positions 100 and rates 10 moves that pair to
#: -1.08 (notebook 08 compares the two).
TRACKING_Q = np.diag([100.0, 100.0, 100.0, 10.0, 10.0, 10.0])

#: Terms of the cart's polynomial path (:class:`CartPath`); the BVP frees the first four.
N_TERMS = 12
N_FREE = 4

#: Hanging at rest, the cart at x = 0.
_HANGING = np.zeros(6)


def _upright(x):
    return np.array([x, math.pi, math.pi, 0.0, 0.0, 0.0])


# --------------------------------------------------------------------------------------
# The model with the cart's acceleration as the input


def _bar_rows(y, a, params):
    """``M``, ``f`` at ``y`` (batch ``(6, N)``) and the bar accelerations for cart acceleration ``a``."""
    model = model_for(2)
    M = model.mass_matrix(y[:3], params)                      # (3, 3, N)
    f = model.forcing(0.0, y, params, (0.0,) * model.n_inputs)  # (3, N)
    r1 = f[1] - M[1, 0] * a
    r2 = f[2] - M[2, 0] * a
    det = M[1, 1] * M[2, 2] - M[1, 2] * M[2, 1]
    g1dd = (r1 * M[2, 2] - M[1, 2] * r2) / det
    g2dd = (M[1, 1] * r2 - M[2, 1] * r1) / det
    return M, f, g1dd, g2dd


def internal_accelerations(y, a, params=PAPER):
    """``(gamma1_ddot, gamma2_ddot)`` when the cart accelerates at ``a``: the internal dynamics.

    The two bar rows of ``M(q) qddot = f(q, qdot)`` (no loads on the bars)
    solved for the bar accelerations with ``xddot = a`` given.

    Parameters
    ----------
    y : array_like, shape (6,) or (6, N)
    a : float or array_like, shape (N,)
        Cart acceleration [m/s^2].
    params : Parameters

    Returns
    -------
    ndarray, shape (2,) or (2, N)
    """
    y = np.asarray(y, dtype=float)
    yb = y.reshape(6, -1)
    _, _, g1dd, g2dd = _bar_rows(yb, np.broadcast_to(np.asarray(a, dtype=float), yb.shape[1:]),
                                 _check_params(params))
    out = np.array([g1dd, g2dd])
    return out[:, 0] if y.ndim == 1 else out


def cart_force(y, a, params=PAPER):
    """The cart force ``Fk`` [N] that gives the cart acceleration ``a`` at ``y``.

    The cart row of ``M qddot = f + G [Fk, 0, 0]`` with the bar accelerations
    of :func:`internal_accelerations`; ``G[0, 0] = 1``
    (:meth:`~pendulum.model.Model.actuator_matrix`).
    """
    y = np.asarray(y, dtype=float)
    yb = y.reshape(6, -1)
    a = np.broadcast_to(np.asarray(a, dtype=float), yb.shape[1:])
    params = _check_params(params)
    M, f, g1dd, g2dd = _bar_rows(yb, a, params)
    G00 = model_for(2).actuator_matrix(params)[0, 0]
    F = (M[0, 0] * a + M[0, 1] * g1dd + M[0, 2] * g2dd - f[0]) / G00
    return float(F[0]) if y.ndim == 1 else F


class _NodeJacobians:
    """At one state: the right-hand side with input ``a``, ``Fk`` and their Jacobians.

    From the model's symbolic Jacobians (the generated ``jacobians`` function
    that :func:`pendulum.linearize` uses, at ``y`` with ``Fk`` held): keeping
    ``xddot = a`` fixed, ``dFk/dy = -A[3] / B[3]`` and ``dFk/da = 1 / B[3]``.
    On Python floats (the collocation calls it at every node of every iterate).
    """

    def __init__(self, params):
        model = model_for(2)
        self.p = _check_params(params).as_tuple()
        self.mass = model.scalar_function("mass_matrix")
        self.forcing = model.scalar_function("forcing")
        self.jacobians = model.scalar_function("jacobians")
        self.zero = (0.0,) * model.n_inputs
        self.G00 = float(model.actuator_matrix(params)[0, 0])

    def linear(self, y, a):
        """``(Fk, A, B, rhs)``: the force giving cart acceleration ``a`` at ``y``, and the
        model linearised there with that force held (as :func:`pendulum.linearize`)."""
        p = self.p
        x, g1, g2, xd, g1d, g2d = (float(v) for v in y)
        a = float(a)
        M = self.mass(x, g1, g2, *p)
        f = self.forcing(x, g1, g2, xd, g1d, g2d, *self.zero, *p)
        r1 = f[1] - M[3] * a
        r2 = f[2] - M[6] * a
        det = M[4] * M[8] - M[5] * M[7]
        g1dd = (r1 * M[8] - M[5] * r2) / det
        g2dd = (M[4] * r2 - M[7] * r1) / det
        F = (M[0] * a + M[1] * g1dd + M[2] * g2dd - f[0]) / self.G00
        out = np.array(self.jacobians(x, g1, g2, xd, g1d, g2d, a, g1dd, g2dd, F, *self.zero[1:], *p))
        Mm = out[:9].reshape(3, 3)
        J = out[9:27].reshape(3, 6)
        Bf = out[27:].reshape(3, -1)[:, 0]
        A = np.zeros((6, 6))
        A[:3, 3:] = np.eye(3)
        A[3:] = np.linalg.solve(Mm, J)
        b = np.zeros(6)
        b[3:] = np.linalg.solve(Mm, Bf)
        return F, A, b, np.array([xd, g1d, g2d, a, g1dd, g2dd])

    def __call__(self, y, a):
        F, A, b, rhs = self.linear(y, a)
        dFdy = -A[3] / b[3]
        dFda = 1.0 / b[3]
        return rhs, F, A + np.outer(b, dFdy), b * dFda, dFdy, dFda


def _node_jacobians(y, a, params):
    """:class:`_NodeJacobians` at one state (for tests and one-off calls)."""
    return _NodeJacobians(params)(y, a)


# --------------------------------------------------------------------------------------
# The cart's path: the flat output


def _bump(s):
    """``B = 64 s^3 (1 - s)^3`` and its first two derivatives in ``s``, in factored form
    (so that they vanish exactly at ``s = 0`` and ``s = 1``)."""
    r = 1.0 - s
    return (64.0 * s ** 3 * r ** 3, 192.0 * s ** 2 * r ** 2 * (r - s),
            384.0 * s * r * ((r - s) ** 2 - s * r))


@dataclass(frozen=True)
class CartPath:
    """``x(t) = 64 s^3 (1 - s)^3 sum_k c_k P_k(2 s - 1)`` [m], ``s = t / T``.

    ``P_k`` are Legendre polynomials (well conditioned on the interval). The
    factor ``s^3 (1 - s)^3`` makes ``x, xdot, xddot`` zero at ``t = 0`` and
    ``t = T`` for every choice of the coefficients ``c_k``: every path starts
    and ends at ``x = 0`` at rest with zero acceleration (and hence, hanging or
    upright at rest, with ``Fk = 0``). ``64 s^3 (1 - s)^3`` is 1 at ``s = 1/2``.
    """

    duration: float
    coefficients: tuple

    def __post_init__(self):
        from numpy.polynomial import legendre

        q = legendre.leg2poly(np.asarray(self.coefficients, dtype=float))
        # q(u), q'(u), q''(u) in powers of u = 2 s - 1, highest first (Horner at one time)
        polys = [q, np.polynomial.polynomial.polyder(q), np.polynomial.polynomial.polyder(q, 2)]
        object.__setattr__(self, "_horner", tuple(tuple(float(v) for v in p[::-1]) for p in polys))

    @staticmethod
    def _combine(s, q, dq, ddq, T):
        B, dB, ddB = _bump(s)
        # d/ds of q(2 s - 1) is 2 q'(u)
        return (B * q, (dB * q + 2.0 * B * dq) / T,
                (ddB * q + 4.0 * dB * dq + 4.0 * B * ddq) / T ** 2)

    def at(self, t):
        """``(x, xdot, xddot)`` at one time ``t`` (floats; fast)."""
        s = t / self.duration
        u = 2.0 * s - 1.0
        vals = []
        for p in self._horner:
            v = 0.0
            for ck in p:
                v = v * u + ck
            vals.append(v)
        return self._combine(s, *vals, self.duration)

    def derivatives(self, t):
        """``(x, xdot, xddot)`` at times ``t`` (arrays of the shape of ``t``)."""
        from numpy.polynomial import legendre

        s = np.asarray(t, dtype=float) / self.duration
        u = 2.0 * s - 1.0
        c = np.asarray(self.coefficients, dtype=float)
        return self._combine(s, legendre.legval(u, c), legendre.legval(u, legendre.legder(c)),
                             legendre.legval(u, legendre.legder(c, 2)), self.duration)

    def terms(self, t):
        """``(b, bdot, bddot)``: each term ``b_k`` (unit coefficient) and its time
        derivatives at times ``t``, each of shape ``(K, N)``; ``x = c @ b``."""
        K = len(self.coefficients)
        out = [CartPath(self.duration, tuple(np.eye(K)[k])).derivatives(t) for k in range(K)]
        return tuple(np.array([o[j] for o in out]) for j in range(3))


# --------------------------------------------------------------------------------------
# Direct collocation: the initial guess


@dataclass(frozen=True)
class Collocation:
    """Result of :func:`collocate`: the trajectory on the grid, the force, and how it went."""

    t: np.ndarray
    y: np.ndarray
    a: np.ndarray
    force: np.ndarray
    path: CartPath
    iterations: int
    defect: float
    success: bool
    message: str


def collocate(params=PAPER, *, duration=DEFAULT_DURATION, rail=DEFAULT_RAIL,
              force_limit=DEFAULT_FORCE_LIMIT, intervals=50, n_terms=N_TERMS, maxiter=300,
              guess=None):
    """Minimum-``int Fk^2 dt`` swing-up on a trapezoidal collocation grid (SLSQP).

    The same unknowns as the BVP, discretised: the coefficients ``c`` of the
    cart's path (:class:`CartPath`, all ``n_terms`` of them free here) and the
    internal states ``z = [gamma1, gamma2, gamma1dot, gamma2dot]`` at the
    ``intervals + 1`` nodes. Constraints: the trapezoidal defects
    ``z_{k+1} - z_k - h/2 (f_k + f_{k+1}) = 0`` of the internal dynamics;
    ``z = 0`` first (hanging at rest), ``z = [pi, pi, 0, 0]`` last (upright at
    rest); ``|x| <= rail`` (at four times as many points as nodes);
    ``|Fk| <= force_limit`` at the nodes. The Jacobians come from the model's
    symbolic Jacobians (:func:`_node_jacobians`), not finite differences.

    Parameters
    ----------
    guess : (c, z), optional
        Starting point: ``n_terms`` coefficients and ``z`` of shape ``(4, n)``;
        default the naive one: the cart at rest (``c = 0``) and both angles
        ``pi (3 s^2 - 2 s^3)``, ``s = t / duration``.

    Returns
    -------
    Collocation
    """
    from scipy.optimize import minimize

    params = _check_params(params)
    n = intervals + 1
    T = duration
    h = T / intervals
    t = np.linspace(0.0, T, n)
    w = np.full(n, h)
    w[0] = w[-1] = h / 2
    K = n_terms
    path0 = CartPath(T, (0.0,) * K)
    X, XD, XDD = (b.T for b in path0.terms(t))              # x = X c, xdot = XD c, xddot = XDD c
    X_rail = path0.terms(np.linspace(0.0, T, 4 * intervals + 1))[0].T
    if guess is None:
        s = t / T
        Z0 = np.zeros((4, n))
        Z0[0] = Z0[1] = math.pi * (3 * s ** 2 - 2 * s ** 3)
        Z0[2] = Z0[3] = math.pi * 6 * (s - s ** 2) / T
        c0 = np.zeros(K)
    else:
        c0, Z0 = (np.asarray(v, dtype=float) for v in guess)
    v0 = np.concatenate([c0, Z0.T.ravel()])
    iz = [1, 2, 4, 5]
    node_jacobians = _NodeJacobians(params)
    memo = {}

    def unpack(v):
        return v[:K], v[K:].reshape(n, 4)

    def nodes(v):
        key = v.tobytes()
        if key not in memo:
            memo.clear()
            c, Z = unpack(v)
            x, xd, a = X @ c, XD @ c, XDD @ c
            out = []
            for i in range(n):
                y = np.array([x[i], Z[i, 0], Z[i, 1], xd[i], Z[i, 2], Z[i, 3]])
                f, F, Df, Da, dFdy, dFda = node_jacobians(y, a[i])
                # derivatives with respect to z and to c (through x, xdot, a)
                fz = f[iz]
                dfz = Df[iz][:, iz]
                dfc = np.outer(Df[iz, 0], X[i]) + np.outer(Df[iz, 3], XD[i]) + np.outer(Da[iz], XDD[i])
                dFz = dFdy[iz]
                dFc = dFdy[0] * X[i] + dFdy[3] * XD[i] + dFda * XDD[i]
                out.append((fz, F, dfz, dfc, dFz, dFc))
            memo[key] = out
        return memo[key]

    def objective(v):
        return float(w @ np.array([e[1] for e in nodes(v)]) ** 2)

    def objective_grad(v):
        g = np.zeros_like(v)
        for i, (_, F, _, _, dFz, dFc) in enumerate(nodes(v)):
            g[:K] += 2 * w[i] * F * dFc
            g[K + 4 * i: K + 4 * i + 4] = 2 * w[i] * F * dFz
        return g

    end = np.array([math.pi, math.pi, 0.0, 0.0])

    def defects(v):
        _, Z = unpack(v)
        f = np.array([e[0] for e in nodes(v)])
        d = (Z[1:] - Z[:-1] - h / 2 * (f[1:] + f[:-1])).ravel()
        return np.concatenate([d, Z[0], Z[-1] - end])

    def defects_jac(v):
        E = nodes(v)
        J = np.zeros((4 * intervals + 8, K + 4 * n))
        I = np.eye(4)
        for k in range(intervals):
            r = slice(4 * k, 4 * k + 4)
            J[r, K + 4 * k: K + 4 * k + 4] = -I - h / 2 * E[k][2]
            J[r, K + 4 * k + 4: K + 4 * k + 8] = I - h / 2 * E[k + 1][2]
            J[r, :K] = -h / 2 * (E[k][3] + E[k + 1][3])
        J[4 * intervals: 4 * intervals + 4, K: K + 4] = I
        J[4 * intervals + 4:, K + 4 * intervals:] = I
        return J

    def margins(v):
        c, _ = unpack(v)
        F = np.array([e[1] for e in nodes(v)])
        xr = X_rail @ c
        return np.concatenate([force_limit - F, force_limit + F, rail - xr, rail + xr])

    def margins_jac(v):
        J = np.zeros((n, K + 4 * n))
        for i, (_, _, _, _, dFz, dFc) in enumerate(nodes(v)):
            J[i, :K] = dFc
            J[i, K + 4 * i: K + 4 * i + 4] = dFz
        R = np.zeros((X_rail.shape[0], K + 4 * n))
        R[:, :K] = X_rail
        return np.vstack([-J, J, -R, R])

    res = minimize(objective, v0, jac=objective_grad, method="SLSQP",
                   constraints=[{"type": "eq", "fun": defects, "jac": defects_jac},
                                {"type": "ineq", "fun": margins, "jac": margins_jac}],
                   options={"maxiter": maxiter, "ftol": 1e-10})
    c, Z = unpack(res.x)
    F = np.array([e[1] for e in nodes(res.x)])
    return Collocation(t, np.vstack([X @ c, Z[:, 0], Z[:, 1], XD @ c, Z[:, 2], Z[:, 3]]), XDD @ c,
                       F, CartPath(T, tuple(float(v) for v in c)), int(res.nit),
                       float(np.abs(defects(res.x)).max()), bool(res.success), str(res.message))


# --------------------------------------------------------------------------------------
# The boundary value problem


@dataclass(frozen=True)
class BVPResult:
    """Result of :func:`solve_internal_bvp`."""

    path: CartPath
    sol: object       # scipy's solve_bvp result (``sol.sol(t)``: the four internal states)
    success: bool
    message: str
    nodes: int


def solve_internal_bvp(path, t_guess, z_guess, params=PAPER, *, free=N_FREE, tol=1e-4,
                       max_nodes=20000):
    """Graichen's BVP: the internal dynamics with ``free`` path coefficients unknown.

    Unknowns: ``z = [gamma1, gamma2, gamma1dot, gamma2dot](t)`` and the first
    ``free`` coefficients of ``path`` (the rest stay fixed). Equations:
    ``z' = [gamma_dot, internal_accelerations(y, a(t; p))]``. Boundary conditions
    (eight, for four states and four parameters): ``z(0) = 0`` (hanging at rest),
    ``z(T) = [pi, pi, 0, 0]`` (upright at rest).

    Parameters
    ----------
    path : CartPath
        The cart path; its first ``free`` coefficients are the initial guess of
        the parameters.
    t_guess : array_like, shape (m,)
        Mesh, from 0 to ``path.duration``.
    z_guess : array_like, shape (4, m)
        Initial guess of the internal states on the mesh.

    Returns
    -------
    BVPResult
    """
    from scipy.integrate import solve_bvp

    params = _check_params(params)
    coeffs = np.array(path.coefficients, dtype=float)
    fixed = coeffs.copy()
    fixed[:free] = 0.0
    base = CartPath(path.duration, tuple(fixed))

    def fun(t, z, p):
        b, bd, bdd = base.terms(t)
        x, xd, a = base.derivatives(t)
        x = x + p @ b[:free]
        xd = xd + p @ bd[:free]
        a = a + p @ bdd[:free]
        y = np.vstack([x, z[0], z[1], xd, z[2], z[3]])
        g = internal_accelerations(y, a, params)
        return np.vstack([z[2], z[3], g[0], g[1]])

    end = np.array([math.pi, math.pi, 0.0, 0.0])

    def bc(z0, z1, p):
        return np.concatenate([z0, z1 - end])

    sol = solve_bvp(fun, bc, np.asarray(t_guess, dtype=float), np.asarray(z_guess, dtype=float),
                    p=coeffs[:free], tol=tol, max_nodes=max_nodes)
    coeffs[:free] = sol.p
    return BVPResult(CartPath(path.duration, tuple(float(v) for v in coeffs)), sol,
                     bool(sol.success), str(sol.message), int(sol.x.size))


# --------------------------------------------------------------------------------------
# The shipped warm start

#: The default plan's solution (Table 1, ``duration = 2.5 s``), shipped so that
#: :func:`swing_up` need not run the 10-30 s collocation: obtained by
#: ``collocate(PAPER, duration=2.5, rail=1.5, force_limit=100, intervals=50)``
#: from the naive guess (50 SLSQP iterations, about 15 s), then
#: ``solve_internal_bvp`` from the collocation's path and internal states; the
#: BVP's path coefficients (8 digits) and its internal states at 51 equally
#: spaced times (6 digits) are kept. ``tests/analysis/test_swingup.py`` checks that the BVP re-solved from this
#: start meets its boundary conditions and the equations of motion.
WARM_START = {
    "duration": 2.5,
    "coefficients": [
        4.7859639, 1.6253867, 17.151445, 12.994453,
        17.300905, 14.662898, 9.5506421, 10.152264,
        3.9826182, 3.9010219, 1.1495116, 0.95641174,
    ],
    # gamma1, gamma2, gamma1dot, gamma2dot at 51 equally spaced times
    "states": [
        [
            0.0, -0.00884625, -0.0692041, -0.196044, -0.354724, -0.499993, -0.604114, -0.65565,
            -0.651622, -0.594204, -0.497403, -0.387063, -0.281446, -0.188152, -0.110389, -0.048639,
            -0.000199105, 0.0407572, 0.081601, 0.128221, 0.181982, 0.242765, 0.328553, 0.473445,
            0.681075, 0.926414, 1.17567, 1.39958, 1.58647, 1.7393, 1.86498, 1.96942,
            2.05716, 2.13253, 2.20043, 2.26644, 2.33605, 2.41367, 2.50148, 2.59887,
            2.70292, 2.81044, 2.92028, 3.03325, 3.14756, 3.25188, 3.32259, 3.33163,
            3.26785, 3.17449, 3.14159,
        ],
        [
            0.0, 0.00290651, 0.0213919, 0.0494741, 0.050075, -0.00468673, -0.109263, -0.246662,
            -0.408644, -0.595376, -0.79272, -0.964293, -1.08622, -1.15398, -1.17031, -1.13941,
            -1.06455, -0.946573, -0.782914, -0.566664, -0.286703, 0.0625033, 0.44407, 0.777438,
            1.01632, 1.16132, 1.24904, 1.32922, 1.42663, 1.53965, 1.65987, 1.78095,
            1.89921, 2.01247, 2.11954, 2.2202, 2.31508, 2.40507, 2.49073, 2.57233,
            2.65014, 2.72438, 2.7945, 2.85918, 2.91794, 2.9719, 3.02056, 3.06088,
            3.09672, 3.13045, 3.14159,
        ],
        [
            0.0, -0.547179, -1.9207, -3.02003, -3.16657, -2.55372, -1.5759, -0.477121,
            0.63371, 1.61877, 2.15625, 2.19737, 2.00452, 1.71686, 1.3918, 1.08718,
            0.870359, 0.79352, 0.86109, 1.00807, 1.13462, 1.35095, 2.22216, 3.57863,
            4.63631, 5.06121, 4.80513, 4.11458, 3.37509, 2.76265, 2.28431, 1.90779,
            1.61608, 1.41499, 1.31995, 1.33885, 1.46067, 1.6516, 1.85881, 2.02624,
            2.12406, 2.17281, 2.22522, 2.29017, 2.24573, 1.84578, 0.882543, -0.571918,
            -1.84477, -1.51234, -4.33681e-19,
        ],
        [
            0.0, 0.17801, 0.547922, 0.432586, -0.510743, -1.65036, -2.46898, -2.99937,
            -3.48911, -3.94068, -3.81161, -2.97285, -1.89391, -0.827284, 0.159416, 1.06521,
            1.92606, 2.80122, 3.76795, 4.92106, 6.30922, 7.54759, 7.4003, 5.78651,
            3.7725, 2.15596, 1.53647, 1.75135, 2.13152, 2.35873, 2.42892, 2.40254,
            2.32077, 2.20578, 2.07638, 1.95232, 1.84591, 1.75541, 1.67195, 1.59281,
            1.52066, 1.44735, 1.35239, 1.23266, 1.12275, 1.03532, 0.896256, 0.72956,
            0.730145, 0.519126, 1.18585e-19,
        ],
    ],
}


#: The collocation's own result behind :data:`WARM_START` (its path coefficients, 8 digits,
#: and internal states at its 51 nodes, 6 digits): notebook 08's optional section
#: re-solves the BVP from it.
COLLOCATED = {
    "duration": 2.5,
    "coefficients": [
        5.6415562, 3.4244979, 18.574901, 14.136034,
        17.300905, 14.662898, 9.5506421, 10.152264,
        3.9826182, 3.9010219, 1.1495116, 0.95641174,
    ],
    "states": [
        [
            0.0, -0.0134665, -0.0715999, -0.18759, -0.336431, -0.479007, -0.586859, -0.646677,
            -0.65466, -0.613775, -0.536357, -0.442295, -0.348709, -0.263965, -0.190204, -0.126076,
            -0.0673131, -0.0072861, 0.0610666, 0.141631, 0.230683, 0.316631, 0.398857, 0.506626,
            0.669806, 0.88188, 1.11363, 1.33879, 1.54134, 1.71578, 1.86405, 1.99095,
            2.10112, 2.19876, 2.28822, 2.37432, 2.4616, 2.55311, 2.64911, 2.74685,
            2.84192, 2.931, 3.01421, 3.09451, 3.17319, 3.24326, 3.28641, 3.28062,
            3.22413, 3.16344, 3.14159,
        ],
        [
            0.0, 0.00413997, 0.0198584, 0.0404689, 0.0390588, -0.00830708, -0.10378, -0.236184,
            -0.397001, -0.58145, -0.775488, -0.95235, -1.08886, -1.17619, -1.21463, -1.20695,
            -1.15558, -1.06092, -0.919684, -0.72284, -0.45429, -0.0955416, 0.341794, 0.784865,
            1.14773, 1.39891, 1.55531, 1.65188, 1.72452, 1.79671, 1.87666, 1.96385,
            2.05549, 2.149, 2.24224, 2.33345, 2.4212, 2.50455, 2.5833, 2.65807,
            2.72984, 2.79886, 2.86386, 2.92246, 2.9727, 3.01435, 3.04889, 3.07977,
            3.11049, 3.13384, 3.14159,
        ],
        [
            0.0, -0.53866, -1.78668, -2.85294, -3.10068, -2.60237, -1.71173, -0.680986,
            0.361683, 1.2737, 1.82301, 1.93947, 1.804, 1.58572, 1.36475, 1.20033,
            1.15019, 1.25089, 1.48322, 1.73935, 1.82272, 1.61522, 1.67381, 2.63698,
            3.89019, 4.59276, 4.67709, 4.32936, 3.77283, 3.20454, 2.72643, 2.34943,
            2.05755, 1.84783, 1.73084, 1.71292, 1.77836, 1.88195, 1.95833, 1.95124,
            1.85135, 1.71214, 1.61619, 1.59563, 1.55145, 1.2515, 0.474503, -0.706157,
            -1.5535, -0.873921, 0.0,
        ],
        [
            0.0, 0.165599, 0.463137, 0.361283, -0.417684, -1.47695, -2.34196, -2.95421,
            -3.47847, -3.89948, -3.86205, -3.21242, -2.24798, -1.24504, -0.292582, 0.599481,
            1.45552, 2.33074, 3.3188, 4.55493, 6.18707, 8.16287, 9.33055, 8.3923,
            6.12245, 3.92449, 2.33144, 1.53137, 1.3745, 1.51295, 1.68503, 1.80263,
            1.863, 1.87718, 1.85266, 1.79572, 1.71422, 1.61985, 1.53003, 1.46076,
            1.41, 1.3508, 1.24927, 1.09471, 0.914848, 0.751273, 0.630126, 0.605099,
            0.623997, 0.309991, 0.0,
        ],
    ],
}

def shipped_start(which="bvp"):
    """``(path, t, z)`` of a shipped solution: ``"bvp"`` (:data:`WARM_START`) or
    ``"collocation"`` (:data:`COLLOCATED`); ``z`` holds the internal states on ``t``."""
    table = {"bvp": WARM_START, "collocation": COLLOCATED}
    if which not in table:
        raise ValueError(f"which must be 'bvp' or 'collocation', got {which!r}")
    data = table[which]
    z = np.array(data["states"], dtype=float)
    t = np.linspace(0.0, data["duration"], z.shape[1])
    return CartPath(data["duration"], tuple(data["coefficients"])), t, z


def _warm_start(duration, params):
    if params != PAPER or duration != WARM_START["duration"]:
        return None
    return shipped_start("bvp")


# --------------------------------------------------------------------------------------
# The plan and its controller


def _check_positive(name, value):
    return check_number(name, value, low=0, strict=True)


@dataclass(frozen=True, eq=False)
class SwingUp:
    """A swing-up plan (from :func:`swing_up`): the nominal trajectory and its controller.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Times from 0 to ``duration`` [s].
    y : ndarray, shape (6, N)
        The nominal state.
    force : ndarray, shape (N,)
        The feed-forward ``Fk`` [N].
    duration, rail, force_limit : float
        [s], the largest ``|x|`` allowed [m], the largest ``|Fk|`` allowed [N].
    y_final : ndarray, shape (6,)
        The upright state the plan ends in.
    params : Parameters
        The model the plan was computed for.
    path : CartPath
        The cart's path ``x(t)``, the planned input (not a flat output: the bars' motion is the BVP's).
    bvp : BVPResult
    """

    t: np.ndarray
    y: np.ndarray
    force: np.ndarray
    duration: float
    rail: float
    force_limit: float
    y_final: np.ndarray
    params: Parameters
    path: CartPath
    bvp: BVPResult
    _controllers: dict = field(default_factory=dict, repr=False)

    def state(self, t):
        """The nominal state at times ``t`` (``(6,)`` or ``(6, N)``), from the BVP's solution."""
        t = np.asarray(t, dtype=float)
        x, xd, _ = self.path.derivatives(t)
        z = self.bvp.sol.sol(t)
        return np.array([x, z[0], z[1], xd, z[2], z[3]])

    def feedforward(self, t):
        """The feed-forward force ``Fk(t)`` [N] (array of the shape of ``t``)."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        _, _, a = self.path.derivatives(t)
        return cart_force(self.state(t), a, self.params)

    def gains(self, Q=None, R=1.0):
        """Time-varying LQR gains along the plan: ``(t, K)`` with ``K`` of shape ``(N, 6)``.

        ``-dS/dt = A'S + SA - S B R^-1 B' S + Q`` integrated backwards (LSODA) from
        ``S(duration)``, the upright LQR's Riccati solution (``control.lqr`` of the
        linearisation at ``y_final``, same ``Q`` and ``R``), so ``K(duration)`` is
        the upright LQR gain; ``A(t)``, ``B(t)`` from the model's symbolic
        Jacobians (the generated code behind :func:`pendulum.linearize`) at the
        nominal state with the nominal force. ``K = R^-1 B' S``. ``Q`` defaults
        to :data:`TRACKING_Q`.
        """
        return self._design(Q, R)[:2]

    def _design(self, Q, R):
        from scipy.integrate import solve_ivp

        from pendulum.analysis.lqr import check_weights, lqr_gain

        Q, R = check_weights(TRACKING_Q if Q is None else Q, R, 6)
        key = (Q.tobytes(), R.tobytes())
        if key in self._controllers:
            return self._controllers[key]
        # The terminal condition: the upright LQR about y_final, designed as in
        # notebook 06 (pendulum.lqr_gain) with the same weights.
        K_up, S_up, _ = lqr_gain(self.y_final, self.params, Q=Q, R=R)
        Rinv = 1.0 / R[0, 0]
        T = self.duration
        node = _NodeJacobians(self.params)
        z_of = self.bvp.sol.sol
        path = self.path

        def AB(t):
            x, xd, a = path.at(t)
            z = z_of(t)
            F, A, b, _ = node.linear((x, z[0], z[1], xd, z[2], z[3]), a)
            return A, b[:, None]

        def riccati(t, s):
            S = s.reshape(6, 6)
            A, B = AB(t)
            SB = S @ B
            dS = -(A.T @ S + S @ A - Rinv * SB @ SB.T + Q)
            return (0.5 * (dS + dS.T)).ravel()

        sol = solve_ivp(riccati, (T, 0.0), np.asarray(S_up, dtype=float).ravel(), method="LSODA",
                        rtol=1e-8, atol=1e-6, dense_output=True)
        if sol.status != 0 or not np.all(np.isfinite(sol.y)):
            raise IntegrationError(f"the Riccati equation failed: {sol.message}")
        tg = np.linspace(0.0, T, int(round(T / 0.002)) + 1)
        S = sol.sol(tg).T.reshape(-1, 6, 6)
        K = np.empty((tg.size, 6))
        for i, ti in enumerate(tg):
            _, B = AB(ti)
            K[i] = Rinv * (B.T @ S[i])[0]
        out = (tg, K, np.asarray(K_up, dtype=float).reshape(6), sol)
        self._controllers[key] = out
        return out

    def controller(self, Q=None, R=1.0, *, limit=True):
        """``(t, y) -> Fk``: feed-forward plus time-varying LQR up to ``duration``, then upright LQR.

        For ``t <= duration``: ``Fk = Fk_nom(t) - K(t) (y - y_nom(t))`` (the
        tables on a 2 ms grid, interpolated linearly); after:
        ``Fk = -K_up (y - y_final)``. With ``limit=True`` the output is clipped
        to ``+-force_limit`` (the actuator saturates).
        """
        tg, K, K_up, _ = self._design(Q, R)
        Y = self.state(tg)
        F = self.feedforward(tg)
        table = np.column_stack([F, Y.T, K]).tolist()   # 13 numbers per grid time
        dt = tg[1] - tg[0]
        last = len(table) - 1
        T = self.duration
        yf = self.y_final.tolist()
        kup = K_up.tolist()
        lim = self.force_limit if limit else math.inf

        def Fk(t, y):
            s = y.tolist() if isinstance(y, np.ndarray) else list(y)
            if t <= T:
                u = t / dt
                i = min(int(u), last - 1)
                w = u - i
                r0, r1 = table[i], table[i + 1]
                row = [(1 - w) * a + w * b for a, b in zip(r0, r1)]
                f = row[0] - sum(row[7 + j] * (s[j] - row[1 + j]) for j in range(6))
            else:
                f = -sum(kup[j] * (s[j] - yf[j]) for j in range(6))
            return max(-lim, min(lim, f))

        return Fk


def swing_up(params=PAPER, *, duration=DEFAULT_DURATION, rail=DEFAULT_RAIL,
             force_limit=DEFAULT_FORCE_LIMIT, samples=501, intervals=40, maxiter=300):
    """Plan a swing-up from hanging at rest (``x = 0``) to upright at rest (``x = 0``).

    The nominal trajectory solves Graichen's BVP (:func:`solve_internal_bvp`).
    Its initial guess is the shipped :data:`WARM_START` for the paper's model
    and the default duration (about a second; the rail and the force limit are
    then checked, not optimised), else a direct collocation (:func:`collocate`
    with these limits, bounded by ``maxiter`` iterations of SLSQP on
    ``intervals`` intervals: minutes).

    Parameters
    ----------
    params : Parameters
        The model the plan is computed for.
    duration : float
        Time from hanging to upright [s], ``> 0``.
    rail : float
        The largest ``|x|`` the cart may reach [m], ``> 0``.
    force_limit : float
        The largest ``|Fk|`` [N], ``> 0``.
    samples : int
        Points of the stored trajectory ``t``, ``y``, ``force``.
    intervals, maxiter : int
        Grid and iteration bound of the collocation (when there is no warm start).

    Returns
    -------
    SwingUp

    Raises
    ------
    ValueError
        On a bad argument, naming it; if the plan needs more than ``rail`` or
        ``force_limit`` (naming which).
    IntegrationError
        If the collocation or the BVP does not converge.
    """
    params = _check_params(params)
    duration = _check_positive("duration", duration)
    rail = _check_positive("rail", rail)
    force_limit = _check_positive("force_limit", force_limit)
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 2:
        raise ValueError(f"samples must be an integer >= 2, got {samples!r}")
    start = _warm_start(duration, params)
    if start is None:
        col = collocate(params, duration=duration, rail=rail, force_limit=force_limit,
                        intervals=intervals, maxiter=maxiter)
        if not col.success or col.defect > 1e-8:
            raise IntegrationError(f"the collocation did not converge in {col.iterations} iterations "
                                   f"({col.message}); the duration {duration:g} s may need more rail "
                                   f"({rail:g} m) or force ({force_limit:g} N)")
        path = col.path
        t_guess, z_guess = col.t, col.y[[1, 2, 4, 5]]
    else:
        path, t_guess, z_guess = start
    bvp = solve_internal_bvp(path, t_guess, z_guess, params)
    if not bvp.success:
        raise IntegrationError(f"the boundary value problem did not converge: {bvp.message}")
    t = np.linspace(0.0, duration, samples)
    plan = SwingUp(t, np.empty((6, 0)), np.empty(0), duration, rail, force_limit, _upright(0.0),
                   params, bvp.path, bvp)
    y = plan.state(t)
    F = plan.feedforward(t)
    object.__setattr__(plan, "y", y)
    object.__setattr__(plan, "force", F)
    x_max = float(np.abs(y[0]).max())
    if x_max > rail:
        raise ValueError(f"rail = {rail:g} m is too short for the plan: it needs |x| up to {x_max:.3f} m "
                         "(the BVP's free parameters move the collocation's path; allow more rail "
                         "or choose another duration)")
    F_max = float(np.abs(F).max())
    if F_max > force_limit:
        raise ValueError(f"force_limit = {force_limit:g} N is too low for the plan: it needs "
                         f"|Fk| up to {F_max:.1f} N")
    return plan
