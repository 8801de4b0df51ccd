"""Equations of motion of a :class:`~pendulum.symbolic.mechanism.Mechanism` by the Gibbs-Appell method.

The cart chain is handed to the general :class:`~pendulum.symbolic.method.GibbsAppellMethod`
as its ``sympy.physics.mechanics`` bodies and loads, with speeds ``u = q'``;
the results are written back in ``q', q''``. Two readings of the method, loops
over bodies so nothing here is specific to two bars (the routes of
:data:`pendulum.symbolic.description.DERIVATIONS`):

``"partial"``
    the paper's eq. (1): for each generalized speed ``u_k``,
    ``sum_i v_Gi^k . m_i a_Gi + w_i^k . H'_Gi = sum_i v_Gi^k . F_i + w_i^k . M_Gi``;
``"gibbs"``
    the Gibbs function ``S = sum_i 1/2 m_i a_Gi . a_Gi + 1/2 alpha_i . I_i . alpha_i
    + alpha_i . (w_i x I_i . w_i)`` differentiated with respect to the
    accelerations ``udot_k``, minus the generalized active forces.

Both give ``M(q) qdd = f(q, qd, loads)``.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sm
import sympy.physics.mechanics as me

from pendulum.symbolic.description import check_route
from pendulum.symbolic.mechanism import Mechanism, cart_chain
from pendulum.symbolic.method import ROUTES, GibbsAppellMethod

__all__ = [
    "gibbs_appell_method",
    "partial_velocities",
    "generalized_active_forces",
    "generalized_inertia_forces",
    "gibbs_function",
    "angular_momentum_derivative",
    "equations_of_motion",
]


def partial_velocities(mech: Mechanism):
    """Partial velocities of every body's mass centre and partial angular velocities.

    Returns
    -------
    v, w : list of list of Vector
        ``v[i][k]`` is the partial velocity of body ``i``'s mass centre with
        respect to speed ``k`` (paper eq. 8, Table 2); ``w[i][k]`` the partial
        angular velocity (eq. 9).
    """
    N = mech.N
    v = me.partial_velocity([b.masscenter.vel(N) for b in mech.bodies], mech.qd, N)
    w = me.partial_velocity([b.frame.ang_vel_in(N) for b in mech.bodies], mech.qd, N)
    return v, w


def angular_momentum_derivative(body, N):
    """``H'`` of a body about its mass centre in ``N`` (paper eqs. 14-18)."""
    omega = body.frame.ang_vel_in(N)
    alpha = body.frame.ang_acc_in(N)
    return body.inertia.dot(alpha) + omega.cross(body.inertia.dot(omega))


def gibbs_appell_method(mech: Mechanism):
    """The mechanism as a :class:`~pendulum.symbolic.method.GibbsAppellMethod`, speeds ``u_k = q_k'``.

    Returns
    -------
    method : GibbsAppellMethod
        Equations not yet formed.
    to_rates : dict
        ``{u_k: q_k', u_k': q_k''}``: ``expr.xreplace(to_rates)`` writes a result
        of the method in the mechanism's own symbols.
    """
    method = GibbsAppellMethod(**mech.method_inputs())
    t = me.dynamicsymbols._t
    to_rates = dict(zip(mech.u, mech.qd)) | {uk.diff(t): qdd for uk, qdd in zip(mech.u, mech.qdd)}
    return method, to_rates


def generalized_active_forces(mech: Mechanism):
    """``F_k = sum over loads of (partial velocity) . load``, one per speed.

    Every applied force and torque is projected on the partial (angular)
    velocity of the point or frame it acts on, so the end-effector force acts
    through ``E``'s own partial velocities and its moment arm is never typed by
    hand (compare the paper's eq. 21 in the errata).
    """
    method, to_rates = gibbs_appell_method(mech)
    return method.generalized_active_forces().xreplace(to_rates)


def generalized_inertia_forces(mech: Mechanism):
    """Left-hand side of the paper's eq. (1): ``sum_i v^k . m a + w^k . H'``."""
    method, to_rates = gibbs_appell_method(mech)
    return method.generalized_inertia_forces("partial").xreplace(to_rates)


def gibbs_function(mech: Mechanism, drop_linear_terms: bool = False):
    """The Gibbs function ("acceleration energy") ``S`` of the mechanism.

    Parameters
    ----------
    mech : Mechanism
    drop_linear_terms : bool, optional
        Keep only the part of ``S`` that is quadratic in the accelerations,
        ``1/2 qdd^T M qdd``. This is the classic mistake: the terms of ``S``
        linear in ``qdd`` carry the centripetal and Coriolis terms, so the
        equations it gives are wrong. Offered so a test and a notebook can
        show that the cross-checks catch it.
    """
    method, to_rates = gibbs_appell_method(mech)
    S = method.gibbs_function().xreplace(to_rates)
    S = sm.expand(S)
    if drop_linear_terms:
        qdd = mech.qdd
        Hs = sm.hessian(S, qdd)
        S = (sm.Matrix(qdd).T * Hs * sm.Matrix(qdd))[0, 0] / 2
    return S


def _split(residual, qdd):
    """``residual = M qdd - f``  ->  ``(M, f)``."""
    M = residual.jacobian(qdd)
    f = -residual.subs({a: 0 for a in qdd})
    return M, f


#: The route names this module's first version used: notebook 02 still passes ``"eq1"``.
_FORMER = {"eq1": "partial"}


@lru_cache(maxsize=None)
def equations_of_motion(n: int = 2, route: str = "partial", drop_linear_terms: bool = False):
    """Mass matrix and forcing, ``M(q) qdd = f(q, qd, loads)``, by Gibbs-Appell.

    Parameters
    ----------
    n : int, optional
        Number of bars (2: the paper's system).
    route : {"partial", "gibbs"}, optional
        ``"partial"``: the paper's eq. (1) with partial velocities; ``"gibbs"``:
        derivatives of the Gibbs function (``"eq1"`` is accepted for ``"partial"``).
    drop_linear_terms : bool, optional
        Only with ``route="gibbs"``: see :func:`gibbs_function`.

    Returns
    -------
    M : sympy.Matrix, shape (n+1, n+1)
    f : sympy.Matrix, shape (n+1, 1)
        In the dynamic symbols of :func:`pendulum.symbolic.mechanism.cart_chain`,
        not simplified (call ``sm.trigsimp`` on an entry to display it).
    """
    route = check_route(_FORMER.get(route, route), ROUTES)
    mech = cart_chain(n)
    if drop_linear_terms:
        if route != "gibbs":
            raise ValueError("drop_linear_terms only applies to route='gibbs'")
        S = gibbs_function(mech, drop_linear_terms=True)
        residual = sm.Matrix([S.diff(a) for a in mech.qdd]) - generalized_active_forces(mech)
        M, f = _split(sm.expand(residual), mech.qdd)
        return sm.ImmutableMatrix(M), sm.ImmutableMatrix(f)
    ga, to_rates = gibbs_appell_method(mech)
    ga.form_equations(route)
    M = ga.mass_matrix.xreplace(to_rates).applyfunc(sm.expand)
    f = ga.forcing.xreplace(to_rates).applyfunc(sm.expand)
    return sm.ImmutableMatrix(M), sm.ImmutableMatrix(f)
