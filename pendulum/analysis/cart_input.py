"""The cart's acceleration as the input: internal dynamics, cart force and the cart's path.

With ``a = xddot`` given, the bar rows of ``M(q) qddot = f(q, qdot) + G[:, 0] Fk``
fix the bar accelerations (the *internal dynamics*) and the cart row the force
``Fk`` that produces ``a``. Both are solved together, for any number of bars,
from the model's mass matrix, forcing and actuator matrix:
``[M[:, 1:], -G[:, 0]] [gamma_ddot; Fk] = f - M[:, 0] a``.
:class:`CartPath` is the polynomial path ``x(t)`` that starts and ends at rest
at ``x = 0``; notebook 08 and :mod:`pendulum.analysis.swingup` plan with it.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pendulum.model import model_of
from pendulum.parameters import PAPER

__all__ = ["internal_accelerations", "cart_force", "CartInput", "CartPath"]


class CartInput:
    """The model of ``params`` with the cart's acceleration as its input (checked once, here).

    Parameters
    ----------
    params : Parameters
    """

    def __init__(self, params):
        self.model = model_of(params)
        self.params = params
        self.n = self.model.n
        self.d = self.model.d
        self.G0 = self.model.actuator_matrix(self.params)[:, 0]

    def solve(self, y, a):
        """``(gamma_ddot, Fk)`` at states ``y`` (``(2d,)`` or ``(2d, N)``) for cart accelerations ``a``."""
        y = np.asarray(y, dtype=float)
        d = self.d
        yb = y.reshape(2 * d, -1)
        a = np.broadcast_to(np.asarray(a, dtype=float), yb.shape[1:])
        M = np.moveaxis(self.model.mass_matrix(yb[:d], self.params), -1, 0)          # (N, d, d)
        f = self.model.forcing(0.0, yb, self.params, None).T                          # (N, d)
        system = np.concatenate([M[:, :, 1:], np.broadcast_to(-self.G0[:, None], (M.shape[0], d, 1))], axis=2)
        out = np.linalg.solve(system, (f - M[:, :, 0] * a[:, None])[..., None])[..., 0].T
        if y.ndim == 1:
            return out[:-1, 0], float(out[-1, 0])
        return out[:-1], out[-1]

    def linear(self, y, a):
        """At states ``y`` (shape ``(2d, P)``) with the cart's acceleration ``a`` (``(P,)``) the input.

        Returns ``(rhs, Fk, Df, Da, dFdy, dFda)``, each with the points first:
        ``rhs`` ``(P, 2d)`` is ``dy/dt``, ``Df = d rhs / dy`` ``(P, 2d, 2d)`` and
        ``Da = d rhs / da`` ``(P, 2d)`` with ``a`` held, and the force ``Fk`` ``(P,)``
        with its derivatives ``dFdy`` ``(P, 2d)`` and ``dFda`` ``(P,)``. From the
        linearisation with ``Fk`` held (``A``, ``b``, as :meth:`pendulum.Model.jacobians`):
        holding ``xddot = a`` instead gives ``dFk/dy = -A[d] / b[d]`` and ``dFk/da = 1 / b[d]``.
        """
        d = self.d
        y = np.asarray(y, dtype=float)
        a = np.asarray(a, dtype=float)
        gdd, F = self.solve(y, a)
        A, b = self.force_held(y, np.vstack([a, gdd]), F)
        dFdy = -A[:, d, :] / b[:, d, None]
        dFda = 1.0 / b[:, d]
        rhs = np.concatenate([y[d:], a[None], gdd]).T
        return rhs, F, A + b[:, :, None] * dFdy[:, None, :], b * dFda[:, None], dFdy, dFda

    def force_held(self, y, qdd, F):
        """``A (P, 2d, 2d)``, ``b (P, 2d)``: the model linearised at each of the states ``y``
        (``(2d, P)``, accelerations ``qdd``) with ``Fk = F`` held.

        :meth:`pendulum.Model.jacobians` for a batch: the same generated ``jacobians``
        (the NumPy version, ``model.code.numpy``) assembled by the same
        :meth:`pendulum.Model.state_space`, ``A = [[0, I], M^-1 J]``, ``b = [0, M^-1 df/dFk]``.
        """
        model = self.model
        P = y.shape[1]
        loads = [np.asarray(F, dtype=float)] + [0.0] * (model.n_inputs - 1)
        out = model.code.numpy["jacobians"](*y, *qdd, *loads, *self.params.as_tuple())
        out = np.stack(np.broadcast_arrays(*out, np.empty(P)))[:-1].T            # (P, entries)
        A, b = model.state_space(out, inputs=1)
        return A, b[..., 0]


def internal_accelerations(y, a, params=PAPER):
    """The bar accelerations ``gamma_ddot`` when the cart accelerates at ``a``: the internal dynamics.

    Parameters
    ----------
    y : array_like, shape (2d,) or (2d, N)
    a : float or array_like, shape (N,)
        Cart acceleration [m/s^2].
    params : Parameters

    Returns
    -------
    ndarray, shape (n,) or (n, N)
    """
    return CartInput(params).solve(y, a)[0]


def cart_force(y, a, params=PAPER):
    """The cart force ``Fk`` [N] that gives the cart acceleration ``a`` at ``y`` (float or ``(N,)``)."""
    return CartInput(params).solve(y, a)[1]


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

    @staticmethod
    def _combine(s, q, dq, ddq, T):
        B, dB, ddB = _bump(s)
        # d/ds of q(2 s - 1) is 2 q'(u)
        return (B * q, (dB * q + 2.0 * B * dq) / T,
                (ddB * q + 4.0 * dB * dq + 4.0 * B * ddq) / T ** 2)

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
        from numpy.polynomial import legendre

        s = np.asarray(t, dtype=float) / self.duration
        u = 2.0 * s - 1.0
        unit = np.eye(len(self.coefficients))           # column k: the coefficients of term k
        return self._combine(s, legendre.legval(u, unit), legendre.legval(u, legendre.legder(unit)),
                             legendre.legval(u, legendre.legder(unit, 2)), self.duration)
