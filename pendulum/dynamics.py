"""The paper's double pendulum on a cart as plain functions of ``(t, y, params, loads)``.

Each function is the ``n = 2`` :class:`~pendulum.model.NumericalModel` (built on
first use, then shared). State ``y = [x, gamma1, gamma2, xdot, gamma1dot,
gamma2dot]``; a batch of states has shape ``(6, N)``.
"""
from __future__ import annotations

from pendulum.model import numerical_model
from pendulum.parameters import PAPER

__all__ = ["mass_matrix", "forcing", "rhs", "energy", "power", "positions"]


def mass_matrix(q, params=PAPER):
    """Mass matrix ``M(q)``, shape ``(3, 3)``.

    Parameters
    ----------
    q : array_like, shape (3,) or (3, N)
        ``[x, gamma1, gamma2]``.
    params : Parameters
    """
    return numerical_model(2).mass_matrix(q, params)


def forcing(t, y, params=PAPER, loads=None):
    """Forcing ``f`` of ``M(q) qddot = f(q, qdot, t)``; shape ``(3,)`` or ``(3, N)``.

    Parameters
    ----------
    t : float
    y : array_like, shape (6,) or (6, N)
    params : Parameters
    loads : Loads or None
    """
    return numerical_model(2).forcing(t, y, params, loads)


def rhs(t, y, params=PAPER, loads=None):
    """``dy/dt`` of the state; shape ``(6,)`` or ``(6, N)``.

    Parameters
    ----------
    t : float
    y : array_like, shape (6,) or (6, N)
    params : Parameters
    loads : Loads or None
    """
    return numerical_model(2).rhs(t, y, params, loads)


def energy(y, params=PAPER, parts=False):
    """Kinetic + gravitational (zero at the rail's height) + spring energy [J].

    Parameters
    ----------
    y : array_like, shape (6,) or (6, N)
    params : Parameters
    parts : bool, optional
        Return ``(E, T, V)`` instead of ``E``.

    Returns
    -------
    float or ndarray of shape (N,)
    """
    return numerical_model(2).energy(y, params, parts=parts)


def power(t, y, params=PAPER, loads=None):
    """``(P_loads, P_dampers)`` [W], so that ``dE/dt = P_loads - P_dampers``.

    ``P_loads`` is the power of ``Fk, M1, M2, Me, Fex, Fey``; ``P_dampers`` the
    (non-negative) power the joint dampers dissipate.
    """
    return numerical_model(2).power(t, y, params, loads)


def positions(q, params=PAPER):
    """Coordinates of ``A`` (cart), ``P1`` (the joint B), ``P2`` (the end
    effector E), ``CM1``, ``CM2``: a dict of arrays of shape ``(2,)`` or ``(2, N)``."""
    return numerical_model(2).positions(q, params)
