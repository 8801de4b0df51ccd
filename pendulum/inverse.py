"""Inverse dynamics: the cart force and joint torques that realise a motion."""
from __future__ import annotations

import numpy as np

from pendulum.model import check_model, numerical_model
from pendulum.parameters import PAPER

__all__ = ["inverse_dynamics"]


def inverse_dynamics(q, qd, qdd, params=PAPER, model=None):
    """Actuator loads ``(Fk, M1, ..., Mn)`` that give the accelerations ``qdd``.

    Solves ``M(q) qdd = f(q, qd, loads)`` for the actuated loads, with the
    other loads (``Me, Fex, Fey``) zero and springs and dampers from
    ``params``. The loads enter ``f`` linearly, so the actuator map is found
    exactly from ``f`` at unit loads
    (:meth:`~pendulum.model.NumericalModel.actuator_matrix`), not typed by hand.

    Parameters
    ----------
    q, qd, qdd : array_like, shape (d,) or (d, N)
        Coordinates, speeds and accelerations (``d = 3`` for the paper's system);
        a batch of ``N`` instants at once.
    params : Parameters

    Returns
    -------
    ndarray, shape (d,) or (d, N)
        ``[Fk, M1, M2]`` for the paper's system.
    """
    model = numerical_model(2) if model is None else check_model(model)
    d = model.d
    q = model._state(q, "q", d)
    qd = model._state(qd, "qd", d)
    qdd = model._state(qdd, "qdd", d)
    if not (q.shape == qd.shape == qdd.shape):
        raise ValueError(f"q, qd and qdd must have the same shape, got {q.shape}, {qd.shape}, {qdd.shape}")
    y = np.concatenate([q, qd])
    zero = (0.0,) * model.n_inputs
    f0 = model.forcing(0.0, y, params, zero)
    M = model.mass_matrix(q, params)
    Mqdd = np.einsum("ij...,j...->i...", M, qdd)
    G = model.actuator_matrix(params)
    return np.linalg.solve(G, Mqdd - f0)
