"""Energy bookkeeping along a simulated motion: ``E(t) - E(0) = W(t) - D(t)``.

``E`` is the kinetic + gravitational + spring energy (:func:`pendulum.energy`),
``W(t)`` the work the applied loads have done since ``t = 0`` and ``D(t)`` the
energy the joint dampers have dissipated, both integrals of
:func:`pendulum.power` along the trajectory:

    W(t) = int_0^t P_loads dt,    D(t) = int_0^t (b1 g1dot^2 + b2 (g2dot - g1dot)^2) dt.

How the integrals are computed, and why
---------------------------------------
By quadrature of the power on the solver's dense output, not by adding ``W``
and ``D`` to the integrated state:

* the bookkeeping then *checks* a given solution (any result of
  :func:`pendulum.simulate` with ``dense_output=True``) instead of producing a
  different one: augmenting the state would change the step-size control
  (the integrals' errors count too) and need a second integration path;
* the power comes from expressions generated separately from the equations of
  motion (:meth:`pendulum.symbolic.mechanism.Mechanism.load_power`,
  :meth:`~pendulum.symbolic.mechanism.Mechanism.damper_power`), so the balance is a
  real test of the simulated trajectory, evaluated where it is known best;
* on each solver step the dense output is a smooth polynomial, so Gauss-Legendre
  quadrature with a few nodes per step is exact up to the interpolant's own
  error, which is of the order of the integrator's local tolerance.

``tests/test_energy_balance.py`` compares the quadrature with the augmented-state
integration as the independent method.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pendulum.model import numerical_model
from pendulum.parameters import PAPER

__all__ = ["EnergyBalance", "energy_balance"]


@dataclass(frozen=True)
class EnergyBalance:
    """Energy terms at the solver's step times.

    Attributes
    ----------
    t : ndarray, shape (T,)
        The solver's step times (the ends of its steps, starting at ``t0``).
    E, T, V : ndarray, shape (T,)
        Total, kinetic and potential (gravity + springs) energy [J].
    work : ndarray, shape (T,)
        Work of the applied loads since ``t0`` [J].
    dissipated : ndarray, shape (T,)
        Energy dissipated by the dampers since ``t0`` [J], non-decreasing.
    """

    t: np.ndarray
    E: np.ndarray
    T: np.ndarray
    V: np.ndarray
    work: np.ndarray
    dissipated: np.ndarray

    @property
    def residual(self):
        """``E(t) - E(0) - (W(t) - D(t))`` [J]: zero for an exact solution."""
        return self.E - self.E[0] - (self.work - self.dissipated)

    @property
    def scale(self):
        """The largest of ``|E - E(0)|``, ``|W|``, ``D`` and the kinetic energy ``T``
        over the motion [J]: the size of the terms the residual is compared with
        (``T`` makes it meaningful for a conservative motion too, where the
        other three are zero or tiny)."""
        return float(max(np.abs(self.E - self.E[0]).max(), np.abs(self.work).max(),
                         self.dissipated.max(), self.T.max()))

    @property
    def relative_residual(self):
        """``max |residual| / scale`` (0 when nothing happens)."""
        s = self.scale
        return float(np.abs(self.residual).max() / s) if s > 0 else 0.0


def energy_balance(sol, params=PAPER, loads=None, *, nodes=8):
    """Energy, work of the loads and damper losses along a simulated motion.

    Parameters
    ----------
    sol : OdeResult
        From :func:`pendulum.simulate` with ``dense_output=True`` (one initial
        state, not a batch).
    params : Parameters
        The parameters ``sol`` was simulated with.
    loads : Loads or None
        The loads ``sol`` was simulated with.
    nodes : int, optional
        Gauss-Legendre nodes per solver step, ``1 <= nodes <= 30``.

    Returns
    -------
    EnergyBalance

    Raises
    ------
    ValueError
        If ``sol`` has no dense output or is a batch, or ``nodes`` is out of range.
    """
    dense = getattr(sol, "sol", None)
    if dense is None or not hasattr(dense, "ts"):
        raise ValueError("sol must come from pendulum.simulate(..., dense_output=True): "
                         "the work integrals are taken on the dense output")
    model = numerical_model(2)
    if dense(dense.ts[0]).shape != (2 * model.d,):
        raise ValueError(f"sol must be a single motion with a state of shape ({2 * model.d},), "
                         "not a batch")
    if isinstance(nodes, bool) or not isinstance(nodes, int) or not 1 <= nodes <= 30:
        raise ValueError(f"nodes must be an integer with 1 <= nodes <= 30, got {nodes!r}")

    ts = np.asarray(dense.ts, dtype=float)
    if ts[-1] < ts[0]:
        raise ValueError("sol must run forward in time")
    x, w = np.polynomial.legendre.leggauss(nodes)
    h = np.diff(ts)
    tq = (ts[:-1, None] + h[:, None] * (x[None, :] + 1) / 2).ravel()
    Yq = dense(tq)
    if loads is None or loads.is_constant:
        P_loads, P_damp = model.power(tq, Yq, params, loads)
    else:
        # Callable loads are written for one (t, y) at a time (a time-dependent
        # one may branch on t), so evaluate them node by node.
        P = np.array([model.power(ti, Yq[:, i], params, loads) for i, ti in enumerate(tq)])
        P_loads, P_damp = P[:, 0], P[:, 1]
    weights = (h[:, None] * w[None, :] / 2)
    step_work = (weights * np.broadcast_to(P_loads, tq.shape).reshape(h.size, nodes)).sum(axis=1)
    step_loss = (weights * np.broadcast_to(P_damp, tq.shape).reshape(h.size, nodes)).sum(axis=1)
    work = np.concatenate([[0.0], np.cumsum(step_work)])
    dissipated = np.concatenate([[0.0], np.cumsum(step_loss)])
    E, T, V = model.energy(dense(ts), params, parts=True)
    return EnergyBalance(ts, np.asarray(E), np.asarray(T), np.asarray(V), work, dissipated)
