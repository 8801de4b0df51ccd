"""The Furuta pendulum (the rotary inverted pendulum): a motor turns an arm in the horizontal plane, and a
pendulum swings freely about the arm's axis at its tip.

The mechanism the recipe of CONTRIBUTING's *New mechanism* section was proven on:
:func:`furuta_pendulum` returns its :class:`~pendulum.symbolic.description.Description`, and
``pendulum.multibody.MultibodyModel.of(furuta_pendulum(), m_r=..., L_r=..., m_p=..., L_p=..., g=...)``
its numerical model.

Conventions:

* ``N`` is the lab's frame, ``N.z`` up along the motor's axis; the arm's frame ``A`` is ``N`` turned
  by the arm angle ``theta`` about ``N.z``; the arm, a uniform rod of mass ``m_r`` and length ``L_r``,
  lies along ``A.x`` from the motor axis;
* the pendulum's frame ``P`` is ``A`` turned by ``alpha`` about the arm's axis ``A.x``; the pendulum, a
  uniform rod of mass ``m_p`` and length ``L_p``, lies along ``P.z`` from the arm's tip: ``alpha = 0``
  is upright, ``alpha = pi`` hanging;
* the motor applies the torque ``tau`` to the arm about ``N.z`` (its reaction goes into the base);
  viscous friction ``-D_r theta'`` acts on the arm, ``-D_p alpha'`` on the pendulum about ``A.x`` (and
  its reaction on the arm);
* coordinates ``q = (theta, alpha)``, speeds their rates ``u = (theta', alpha')``: the state of the
  numerical model is ``(theta, alpha, theta', alpha')``; gravity ``-g N.z``.

Names: ``m_r, L_r, m_p, L_p, g`` (SI units), ``D_r, D_p`` [N m s/rad], 0 by default.
"""
from __future__ import annotations

from functools import lru_cache
from types import MappingProxyType

import sympy as sm
import sympy.physics.mechanics as me

from pendulum.symbolic.description import Parts, energy

__all__ = ["furuta_pendulum", "equations_of_motion", "CONSTANTS"]

#: The names of the constants, in the order of the module docstring.
CONSTANTS = ("m_r", "L_r", "m_p", "L_p", "g", "D_r", "D_p")


@lru_cache(maxsize=None)
def furuta_pendulum():
    """The Furuta pendulum's description: bodies, loads, kinematics, constants by name, the input ``tau``.

    Returns
    -------
    Parts
        See the module docstring for the conventions; ``outputs["energy"]`` is the kinetic plus
        potential energy (zero potential at the arm's height). Cached: every call returns the same
        objects, so equations derived from them share their symbols.
    """
    m_r, L_r, m_p, L_p, g = sm.symbols("m_r L_r m_p L_p g", positive=True)
    D_r, D_p = sm.symbols("D_r D_p", nonnegative=True)
    tau = sm.Symbol("tau")
    theta, alpha = q = me.dynamicsymbols("theta alpha")
    u_theta, u_alpha = u = me.dynamicsymbols("u_theta u_alpha")

    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (theta, N.z))
    A.set_ang_vel(N, u_theta * N.z)
    P = A.orientnew("P", "Axis", (alpha, A.x))
    P.set_ang_vel(A, u_alpha * A.x)

    O = me.Point("O")                               # on the motor axis, at the arm's height
    O.set_vel(N, 0)
    arm_cm = O.locatenew("G_r", L_r / 2 * A.x)
    arm_cm.v2pt_theory(O, N, A)
    tip = O.locatenew("T", L_r * A.x)
    tip.v2pt_theory(O, N, A)
    pend_cm = tip.locatenew("G_p", L_p / 2 * P.z)
    pend_cm.v2pt_theory(tip, N, P)

    # Uniform rods: m L^2 / 12 about any axis across the rod through its centre, nothing about its own axis.
    arm = me.RigidBody("arm", arm_cm, A, m_r, (me.inertia(A, 0, m_r * L_r**2 / 12, m_r * L_r**2 / 12), arm_cm))
    pendulum = me.RigidBody("pendulum", pend_cm, P, m_p,
                            (me.inertia(P, m_p * L_p**2 / 12, m_p * L_p**2 / 12, 0), pend_cm))
    loads = ((arm_cm, -m_r * g * N.z), (pend_cm, -m_p * g * N.z),
             (A, (tau - D_r * u_theta) * N.z + D_p * u_alpha * A.x),
             (P, -D_p * u_alpha * A.x))
    t = me.dynamicsymbols._t
    bodies = (arm, pendulum)
    names = (m_r, L_r, m_p, L_p, g, D_r, D_p)
    return Parts(frame=N, q=tuple(q), u_ind=tuple(u),
                 kd_eqs=(theta.diff(t) - u_theta, alpha.diff(t) - u_alpha), bodies=bodies, loads=loads,
                 constants=MappingProxyType({s.name: s for s in names}), inputs=(tau,),
                 outputs=MappingProxyType({"energy": energy(bodies, N, -g * N.z, O)}),
                 defaults=MappingProxyType({"D_r": 0.0, "D_p": 0.0}))


def equations_of_motion(route="partial"):
    """``(mass_matrix, forcing)`` of the Furuta pendulum in its speeds ``(theta', alpha')``.

    Parameters
    ----------
    route : {"partial", "gibbs", "kane"}, optional
        As :meth:`pendulum.symbolic.description.Description.equations_of_motion`.
    """
    return furuta_pendulum().equations_of_motion(route)
