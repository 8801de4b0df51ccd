"""Direct collocation of the swing-up: the initial guess of Graichen's BVP (notebook 08).

The internal dynamics ``z' = f(z, a)`` (:class:`~pendulum.analysis.cart_input.CartInput`)
are transcribed on a grid by Hermite-Simpson's rule, and SciPy's ``least_squares``
solves the defects together with a small effort term: :func:`collocate`. Its steps are
named: :class:`Transcription` (the grid, the unknowns and the equations with their analytic
Jacobians), :func:`solve_continuation` (the penalty continuation in the effort's weight), and
:func:`collocate`, which puts them together. :mod:`pendulum.analysis.swingup` uses the result
as the BVP's initial guess.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pendulum.analysis.cart_input import CartInput, CartPath
from pendulum.checks import check_integer, check_number
from pendulum.parameters import PAPER

__all__ = ["Collocation", "Transcription", "collocate", "solve_continuation", "naive_guess", "rescaled_guess",
           "EFFORT_UNIT"]

#: The unit of the effort term ``int (Fk / EFFORT_UNIT)^2 dt / T`` [N]: it scales the effort
#: against the defects (rad, rad/s); it is not a force limit.
EFFORT_UNIT = 100.0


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

    @property
    def internal(self):
        """The internal states ``[gamma, gamma_dot]`` on the grid, shape ``(2 n, N)``."""
        d = self.y.shape[0] // 2
        return self.y[np.r_[1:d, d + 1:2 * d]]


def naive_guess(t, n):
    """Every angle ``pi (3 s^2 - 2 s^3)``, the cart at rest: shape ``(2 n, N)``."""
    s = t / t[-1]
    Z = np.zeros((2 * n, t.size))
    Z[:n] = math.pi * (3 * s ** 2 - 2 * s ** 3)
    Z[n:] = math.pi * 6 * (s - s ** 2) / t[-1]
    return Z


def rescaled_guess(col, duration):
    """A guess for ``duration`` from a collocation at another duration: the same path and
    angles in ``s = t / T``, the rates scaled by ``T_old / T_new``."""
    Z = col.internal.copy()
    n = Z.shape[0] // 2
    Z[n:] *= col.path.duration / duration
    return np.array(col.path.coefficients), Z


class Transcription:
    """The swing-up on a Hermite-Simpson grid: unknowns, defects, forces, and their Jacobians.

    Unknowns ``v``: the ``K`` path coefficients ``c``, then the internal states ``z`` at the
    ``N - 1`` inner nodes (``z = 0`` first and ``z = [pi..., 0...]`` last are fixed). The
    defect of interval ``k`` is ``z_{k+1} - z_k - h/6 (f_k + 4 f_m + f_{k+1})``, ``f_m`` at the
    interpolated midpoint ``(z_k + z_{k+1})/2 + h/8 (f_k - f_{k+1})``.

    Parameters
    ----------
    cart : CartInput
    duration : float
        [s].
    intervals, n_terms : int
        ``N`` and ``K``.
    """

    def __init__(self, cart, duration, intervals, n_terms):
        self.cart = cart
        n, d = cart.n, cart.d
        self.n, self.d, self.m = n, d, 2 * n
        self.T, self.N, self.K = duration, intervals, n_terms
        self.h = duration / intervals
        self.t = np.linspace(0.0, duration, intervals + 1)
        basis = CartPath(duration, (0.0,) * n_terms)
        self.nodes = tuple(b.T for b in basis.terms(self.t))                  # x = X c, xdot = XD c, xddot = XDD c
        self.mids = tuple(b.T for b in basis.terms(self.t[:-1] + self.h / 2))
        self.iz = np.r_[1:d, d + 1:2 * d]
        self.z_end = np.r_[[math.pi] * n, [0.0] * n]
        self.n_var = n_terms + self.m * (intervals - 1)
        w = np.sqrt(np.r_[np.full(intervals + 1, self.h / 3), np.full(intervals, 2 * self.h / 3)] / duration)
        w /= EFFORT_UNIT
        w[0] = w[intervals] = math.sqrt(self.h / 6 / duration) / EFFORT_UNIT
        self.weights = w                                                     # Simpson's weights of int Fk^2 dt / T
        self._memo = {}

    def unknowns(self, c, Z):
        """``v`` from coefficients ``c`` and states ``Z`` of shape ``(2 n, N + 1)``."""
        return np.concatenate([c, Z[:, 1:-1].T.ravel()])

    def states(self, v):
        """The internal states at every node, shape ``(N + 1, 2 n)``."""
        return np.vstack([np.zeros(self.m), v[self.K:].reshape(self.N - 1, self.m), self.z_end])

    def _col(self, k):
        return slice(self.K + self.m * (k - 1), self.K + self.m * k)

    def _points(self, basis, Z, c):
        # f = dz/dt, Fk and their derivatives by z and by c, at many grid points at once.
        Xp, XDp, XDDp = basis
        d, iz = self.d, self.iz
        y = np.zeros((2 * d, Z.shape[0]))
        y[0], y[d] = Xp @ c, XDp @ c
        y[iz] = Z.T
        rhs, F, Df, Da, dFdy, dFda = self.cart.linear(y, XDDp @ c)
        Dc = Df[:, iz, 0, None] * Xp[:, None] + Df[:, iz, d, None] * XDp[:, None] + Da[:, iz, None] * XDDp[:, None]
        Fc = dFdy[:, :1] * Xp + dFdy[:, d:d + 1] * XDp + dFda[:, None] * XDDp
        return rhs[:, iz], F, Df[:, iz][:, :, iz], Dc, dFdy[:, iz], Fc

    def _evaluate(self, v):
        # Nodes: f, Fk, df/dz, df/dc, dFk/dz, dFk/dc. Midpoints: f, Fk and their derivatives
        # by z_k, z_{k+1} and c (the midpoint state depends on all three).
        key = v.tobytes()
        if key not in self._memo:
            self._memo.clear()
            h, I = self.h, np.eye(self.m)
            c, Z = v[:self.K], self.states(v)
            f, F, Dz, Dc, Fz, Fc = self._points(self.nodes, Z, c)
            zm = (Z[:-1] + Z[1:]) / 2 + h / 8 * (f[:-1] - f[1:])
            fm, Fm, Dzm, Dcm, Fzm, Fcm = self._points(self.mids, zm, c)
            dz0, dz1, dzc = I / 2 + h / 8 * Dz[:-1], I / 2 - h / 8 * Dz[1:], h / 8 * (Dc[:-1] - Dc[1:])
            mids = (fm, Fm, Dzm @ dz0, Dzm @ dz1, Dcm + Dzm @ dzc, np.einsum("pi,pij->pj", Fzm, dz0),
                    np.einsum("pi,pij->pj", Fzm, dz1), Fcm + np.einsum("pi,pij->pj", Fzm, dzc))
            self._memo[key] = ((f, F, Dz, Dc, Fz, Fc), mids)
        return self._memo[key]

    def forces(self, v):
        """Fk at the nodes then the midpoints, and its Jacobian."""
        N, K = self.N, self.K
        (_, F, _, _, Fz, Fc), mids = self._evaluate(v)
        J = np.zeros((2 * N + 1, self.n_var))
        J[:N + 1, :K] = Fc
        J[N + 1:, :K] = mids[7]
        for k in range(1, N):
            J[k, self._col(k)] = Fz[k]
            J[N + k, self._col(k)] = mids[6][k - 1]
            J[N + 1 + k, self._col(k)] = mids[5][k]
        return np.concatenate([F, mids[1]]), J

    def defects(self, v):
        """The Hermite-Simpson defects, flat: ``2 n`` per interval."""
        (f, *_), mids = self._evaluate(v)
        Z = self.states(v)
        return (Z[1:] - Z[:-1] - self.h / 6 * (f[:-1] + 4 * mids[0] + f[1:])).ravel()

    def defects_jacobian(self, v):
        """The defects' Jacobian by ``v``, shape ``(2 n N, n_var)``."""
        h, m, K, I = self.h, self.m, self.K, np.eye(self.m)
        (_, _, Dz, Dc, _, _), mids = self._evaluate(v)
        J = np.zeros((m * self.N, self.n_var))
        Jc = -h / 6 * (Dc[:-1] + 4 * mids[4] + Dc[1:])
        for k in range(self.N):
            r = slice(m * k, m * (k + 1))
            if k > 0:
                J[r, self._col(k)] = -I - h / 6 * (Dz[k] + 4 * mids[2][k])
            if k + 1 < self.N:
                J[r, self._col(k + 1)] = I - h / 6 * (Dz[k + 1] + 4 * mids[3][k])
            J[r, :K] = Jc[k]
        return J

    def residuals(self, v, mu):
        """The defects, then ``sqrt(mu)`` times the weighted forces: least squares' residuals."""
        (_, F, *_), mids = self._evaluate(v)
        return np.concatenate([self.defects(v), math.sqrt(mu) * self.weights * np.concatenate([F, mids[1]])])

    def jacobian(self, v, mu):
        """The Jacobian of :meth:`residuals`."""
        _, JF = self.forces(v)
        return np.vstack([self.defects_jacobian(v), math.sqrt(mu) * self.weights[:, None] * JF])

    def result(self, v, evaluations, message):
        """The :class:`Collocation` at unknowns ``v``."""
        X, XD, XDD = self.nodes
        c, Z = v[:self.K], self.states(v)
        F, _ = self.forces(v)
        d = self.d
        y = np.zeros((2 * d, self.N + 1))
        y[0], y[d] = X @ c, XD @ c
        y[self.iz] = Z.T
        defect = float(np.abs(self.defects(v)).max())
        return Collocation(self.t, y, XDD @ c, F[:self.N + 1], CartPath(self.T, tuple(float(x) for x in c)),
                           evaluations, defect, bool(defect < 1e-5), message)


def solve_continuation(problem, v, weights, maxiter):
    """Levenberg-Marquardt on ``problem``'s residuals for each effort weight ``mu`` in turn, each
    started from the last one's answer: ``(v, evaluations, message)``."""
    from scipy.optimize import least_squares

    evaluations, message = 0, ""
    for mu in weights:
        res = least_squares(problem.residuals, v, jac=problem.jacobian, args=(mu,), method="lm",
                            max_nfev=maxiter, xtol=1e-12, ftol=1e-12, gtol=1e-12)
        v = res.x
        evaluations += res.nfev
        message = str(res.message)
    return v, evaluations, message


def collocate(params=PAPER, *, duration, intervals=None, n_terms=None, maxiter=150, guess=None, cart=None):
    """The minimum-``int Fk^2 dt`` swing-up on a Hermite-Simpson collocation grid (SciPy's least squares).

    Unknowns: the ``n_terms`` coefficients ``c`` of the cart's path
    (:class:`~pendulum.analysis.cart_input.CartPath`) and the internal states
    ``z = [gamma, gamma_dot]`` at the inner nodes of ``intervals`` equal intervals
    (``z = 0`` first, hanging at rest, and ``z = [pi..., 0...]`` last, upright at rest,
    are fixed). Equations: the Hermite-Simpson defects of the internal dynamics
    (:class:`Transcription`). There are more unknowns than defects:
    :func:`scipy.optimize.least_squares` (Levenberg-Marquardt) minimises the squared
    defects plus ``mu int (Fk / 100 N)^2 dt / T`` (the effort, which picks the gentlest
    plan among the many), with ``mu`` lowered from ``1e-2`` to ``1e-6`` (from ``1e-4``
    when a ``guess`` is given; each stage started from the last), so that the defects
    end near ``1e-7``: a penalty continuation towards the minimum-effort plan
    (:func:`solve_continuation`). The Jacobians are analytic (the generated ones behind
    :meth:`pendulum.Model.jacobians`). The rail and the force limit are not constraints
    here: :func:`~pendulum.analysis.swingup.swing_up` checks them.

    Parameters
    ----------
    params : Parameters
    duration : float
        [s], ``> 0``.
    intervals, n_terms : int, optional
        Grid and path size; default ``10 + 10 n`` and ``4 n + 4``.
    maxiter : int
        Bound on the Jacobian evaluations of each of the solver's stages.
    guess : (c, z), optional
        Starting point: ``n_terms`` coefficients and ``z`` of shape ``(2 n, intervals + 1)``;
        default the naive one (the cart at rest, every angle ``pi (3 s^2 - 2 s^3)``).
    cart : CartInput, optional
        The model of ``params`` with the cart's acceleration as input (built if not given).

    Returns
    -------
    Collocation
        ``success`` when the largest defect is below ``1e-5`` rad (or rad/s): close enough for the BVP.
    """
    cart = CartInput(params) if cart is None else cart
    n = cart.n
    T = check_number("duration", duration, low=0, strict=True)
    N = check_integer("intervals", 10 + 10 * n if intervals is None else intervals, low=2)
    K = check_integer("n_terms", 4 * n + 4 if n_terms is None else n_terms, low=2 * n)
    maxiter = check_integer("maxiter", maxiter, low=1)
    problem = Transcription(cart, T, N, K)
    if guess is None:
        c0, Z0 = np.zeros(K), naive_guess(problem.t, n)
    else:
        c0, Z0 = (np.asarray(v, dtype=float) for v in guess)
    # From a naive guess the large weight first keeps the steps gentle; a guess from a
    # neighbouring solution starts at the smaller ones.
    weights = (1e-2, 1e-4, 1e-6) if guess is None else (1e-4, 1e-6)
    v, evaluations, message = solve_continuation(problem, problem.unknowns(c0, Z0), weights, maxiter)
    return problem.result(v, evaluations, message)
