"""The same equations of motion by Kane's and Lagrange's methods (independent oracles).

Both use ``sympy.physics.mechanics``' own implementations on the bodies and loads
of :func:`pendulum.symbolic.mechanism.cart_chain`, so they share the description of the
mechanism with :mod:`pendulum.symbolic.gibbs_appell` but none of its algebra.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sm
import sympy.physics.mechanics as me

from pendulum.symbolic.mechanism import cart_chain

__all__ = ["kane_equations", "lagrange_equations"]


@lru_cache(maxsize=None)
def kane_equations(n: int = 2):
    """``(M, f)`` from ``sympy.physics.mechanics.KanesMethod``, in terms of ``qdd``.

    Kane's method needs generalized speeds that are not time derivatives, so it
    gets its own speeds ``u`` with ``qdot = u``, and the result is mapped back.
    """
    mech = cart_chain(n)
    u = list(me.dynamicsymbols(f"u0:{n + 1}"))
    to_u = {qd: ui for qd, ui in zip(mech.qd, u)}
    N = mech.N
    # Rebuild velocities in terms of u on copies of the points would duplicate
    # the kinematics; substituting qd -> u in the loads and letting KanesMethod
    # use the kinematic differential equations is enough, because KanesMethod
    # replaces qdot by u itself.
    kane = me.KanesMethod(N, q_ind=mech.q, u_ind=u, kd_eqs=[qd - ui for qd, ui in zip(mech.qd, u)])
    loads = [(p, F.subs(to_u)) for p, F in mech.forces] + [(fr, T.subs(to_u)) for fr, T in mech.torques]
    kane.kanes_equations(mech.rigid_bodies, loads)
    back = {ui: qd for qd, ui in zip(mech.qd, u)}
    back.update({ui.diff(me.dynamicsymbols._t): qdd for qdd, ui in zip(mech.qdd, u)})
    M = kane.mass_matrix.subs(back)
    f = kane.forcing.subs(back)
    return sm.ImmutableMatrix(M), sm.ImmutableMatrix(f)


@lru_cache(maxsize=None)
def lagrange_equations(n: int = 2):
    """``(M, f)`` from ``sympy.physics.mechanics.LagrangesMethod``.

    The Lagrangian is ``T - V`` with gravity and springs in ``V``; motors,
    dampers, ``Fk`` and the end-effector loads enter as the force list.
    """
    mech = cart_chain(n)
    L = mech.kinetic_energy() - mech.potential_energy()
    s = mech.symbols
    # Non-conservative loads only: drop gravity and the spring parts.
    conservative = {s["g"]: 0, **{k: 0 for k in s["k"]}}
    loads = [(p, F.subs(conservative)) for p, F in mech.forces]
    loads += [(fr, T.subs(conservative)) for fr, T in mech.torques]
    lm = me.LagrangesMethod(L, mech.q, forcelist=loads, frame=mech.N)
    lm.form_lagranges_equations()
    return sm.ImmutableMatrix(lm.mass_matrix), sm.ImmutableMatrix(lm.forcing)
