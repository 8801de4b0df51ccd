"""The two-wheeled robot: a body balanced on two coaxial wheels that roll without slipping.

This module only *describes* the system as ``sympy.physics.mechanics`` objects (frames,
points, bodies, loads, kinematic equations), PyDy-models style: :func:`two_wheeled_robot`
returns all of it, ready for ``KanesMethod`` or ``GibbsAppellMethod``.

Conventions:

* ``N`` is the floor's frame, ``N.z`` up. The axle's midpoint ``O`` is at ``(x, y, r)``;
* ``Y`` is the heading frame, turned by the yaw angle ``psi`` about ``N.z``: ``Y.x`` points
  forward, ``Y.y`` to the left, along the axle;
* ``B`` is the body, pitched by ``theta`` about ``Y.y``: ``theta > 0`` leans it forward; its
  mass centre ``G`` is ``l`` above ``O`` along ``B.z`` when upright;
* the left wheel ``L`` (centre ``O + d Y.y``) and the right wheel ``R`` (``O - d Y.y``) turn
  by ``phi_L``, ``phi_R`` about ``Y.y`` (angles in the heading frame, positive when rolling
  forward);
* the motor of each wheel, on the body, applies ``tau_L`` (``tau_R``) to its wheel about
  ``Y.y`` and the reaction ``-tau_L`` (``-tau_R``) to the body;
* coordinates ``q = [x, y, psi, theta, phi_L, phi_R]``; the speeds are quasi-velocities
  ``u = [v, omega_psi, omega_theta]``: the forward speed of ``O``, the yaw rate and the
  pitch rate. The rolling constraints hold by construction of the kinematic equations
  ``x' = v cos psi, y' = v sin psi, r phi_L' = v - d omega_psi, r phi_R' = v + d omega_psi``.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass
from functools import cached_property, lru_cache
from types import MappingProxyType

import sympy as sm
import sympy.physics.mechanics as me

from pendulum.symbolic.description import Description

__all__ = ["Robot", "two_wheeled_robot", "equations_of_motion", "ROBOT_VALUES", "ROBOT_UNITS"]

#: Illustrative values of a small balancing robot (SI units, not taken from Li et al.): a 4 kg body with
#: its mass centre 0.2 m above the axle (I_x roll, I_y pitch, I_z yaw about it), 0.5 kg wheels of radius
#: 0.1 m (uniform disks: J_a about the axle, J_d about a diameter), the wheels 2 d = 0.4 m apart.
ROBOT_VALUES = {"g": 9.81, "m_b": 4.0, "l": 0.2, "I_x": 0.08, "I_y": 0.06, "I_z": 0.03,
                "m_w": 0.5, "r": 0.1, "J_a": 0.0025, "J_d": 0.00125, "d": 0.2}

#: The units of :data:`ROBOT_VALUES`.
ROBOT_UNITS = {"g": "m/s^2", "m_b": "kg", "l": "m", "I_x": "kg m^2", "I_y": "kg m^2", "I_z": "kg m^2",
               "m_w": "kg", "r": "m", "J_a": "kg m^2", "J_d": "kg m^2", "d": "m"}


@dataclass(frozen=True)
class Robot(Description):
    """Everything ``KanesMethod`` or ``GibbsAppellMethod`` needs, and the names to read results by.

    A :class:`~pendulum.symbolic.description.Description`: ``MultibodyModel.of(two_wheeled_robot(),
    **changes)`` is the numerical model (:data:`ROBOT_VALUES` by default, ``outputs["energy"]``).

    Attributes
    ----------
    N : ReferenceFrame
        The floor's frame, ``N.z`` up.
    frames : dict
        ``Y`` (heading), ``B`` (body), ``L``, ``R`` (wheels).
    points : dict
        ``O`` (axle midpoint), ``G`` (body mass centre), ``L``, ``R`` (wheel centres),
        ``CL``, ``CR`` (the wheels' material points touching the floor).
    q : list
        ``[x, y, psi, theta, phi_L, phi_R]`` (dynamic symbols).
    u : list
        ``[v, omega_psi, omega_theta]``: forward speed, yaw rate, pitch rate.
    kd_eqs : list
        Six expressions equal to zero: ``q'`` in terms of ``u``.
    bodies : list
        ``RigidBody`` objects: body, left wheel, right wheel.
    loads : list
        Gravity on each body (``(Point, Vector)``) and the motor torques
        (``(ReferenceFrame, Vector)``).
    rolling : list
        The rolling constraints in the coordinates' rates: the contact points' velocity
        components ``CL`` forward, ``CR`` forward, and sideways (the same for both wheels),
        each zero when the wheels roll without slipping.
    params : list of Symbol
        ``g, m_b, l, I_x, I_y, I_z, m_w, r, J_a, J_d, d`` (the keys of :data:`ROBOT_VALUES`).
    inputs : list of Symbol
        ``tau_L, tau_R``.
    """

    N: me.ReferenceFrame
    frames: dict
    points: dict
    q: list
    u: list
    kd_eqs: list
    bodies: list
    loads: list
    rolling: list
    params: list
    inputs: list

    @property
    def qd(self):
        """The coordinates' rates ``q'``."""
        return [qi.diff(me.dynamicsymbols._t) for qi in self.q]

    @cached_property
    def qd_map(self):
        """``{q': its expression in u}``, from :attr:`kd_eqs`."""
        return sm.solve(self.kd_eqs, self.qd, dict=True)[0]

    @cached_property
    def energy(self):
        """Kinetic plus potential energy in ``q`` and ``u`` (zero potential at the axle's height)."""
        T = sum(b.kinetic_energy(self.N) for b in self.bodies)
        V = sum(b.mass * self.params[0] * b.masscenter.pos_from(self.points["O"]).dot(self.N.z) for b in self.bodies)
        return sm.expand((T + V).xreplace(self.qd_map))

    defaults = MappingProxyType(ROBOT_VALUES)

    @property
    def constants(self):
        """``{name: symbol}`` of :attr:`params`."""
        return {s.name: s for s in self.params}

    @property
    def outputs(self):
        return {"energy": self.energy}

    def method_inputs(self):
        return dict(frame=self.N, q_ind=list(self.q), u_ind=list(self.u), kd_eqs=list(self.kd_eqs),
                    u_dependent=[], velocity_constraints=[], bodies=list(self.bodies), loads=list(self.loads))

    def values(self, **changes):
        """``{parameter symbol: value}``: :data:`ROBOT_VALUES`, with keyword changes by name."""
        unknown = set(changes) - set(ROBOT_VALUES)
        if unknown:
            raise ValueError(f"unknown robot parameter(s) {sorted(unknown)}; allowed: {list(ROBOT_VALUES)}")
        merged = ROBOT_VALUES | changes
        return {s: merged[s.name] for s in self.params}


@lru_cache(maxsize=None)
def two_wheeled_robot():
    """The two-wheeled robot as frames, points, bodies, loads and kinematic equations.

    Returns
    -------
    Robot
        See the module docstring for the conventions. Cached: every call returns the same
        objects, so equations derived from them share their symbols.
    """
    g, m_b, l, I_x, I_y, I_z, m_w, r, J_a, J_d, d = params = sm.symbols(
        "g m_b l I_x I_y I_z m_w r J_a J_d d", positive=True)
    tau_L, tau_R = inputs = sm.symbols("tau_L tau_R")
    x, y, psi, theta, phi_L, phi_R = q = me.dynamicsymbols("x y psi theta phi_L phi_R")
    v, omega_psi, omega_theta = u = me.dynamicsymbols("v omega_psi omega_theta")
    xd, yd, psid, thetad, phiLd, phiRd = (qi.diff(me.dynamicsymbols._t) for qi in q)

    N = me.ReferenceFrame("N")
    Y = N.orientnew("Y", "Axis", (psi, N.z))
    B = Y.orientnew("B", "Axis", (theta, Y.y))
    L = Y.orientnew("L", "Axis", (phi_L, Y.y))
    R = Y.orientnew("R", "Axis", (phi_R, Y.y))

    floor = me.Point("floor")
    floor.set_vel(N, 0)
    O = floor.locatenew("O", x * N.x + y * N.y + r * N.z)
    # The rolling constraints in the coordinates' rates: each wheel's material point on the floor
    # (its centre's velocity plus the wheel's spin about it) at rest, forward and sideways.
    v_O = xd * N.x + yd * N.y
    contact_L = v_O + Y.ang_vel_in(N).cross(d * Y.y) + L.ang_vel_in(N).cross(-r * Y.z)
    contact_R = v_O + Y.ang_vel_in(N).cross(-d * Y.y) + R.ang_vel_in(N).cross(-r * Y.z)
    rolling = [contact_L.dot(Y.x), contact_R.dot(Y.x), contact_L.dot(Y.y)]
    # With the forward speed v as a speed, O moves along the heading: the sideways constraint
    # holds by construction, and kd_eqs below make the other two hold.
    O.set_vel(N, v * Y.x)
    G = O.locatenew("G", l * B.z)
    G.v2pt_theory(O, N, B)
    Lc = O.locatenew("Lc", d * Y.y)
    Lc.v2pt_theory(O, N, Y)
    Rc = O.locatenew("Rc", -d * Y.y)
    Rc.v2pt_theory(O, N, Y)
    CL = Lc.locatenew("CL", -r * Y.z)          # the left wheel's material point on the floor
    CL.v2pt_theory(Lc, N, L)
    CR = Rc.locatenew("CR", -r * Y.z)
    CR.v2pt_theory(Rc, N, R)

    # A wheel is symmetric about its axle, so its inertia is the same dyadic in Y as in its own frame.
    body = me.RigidBody("body", G, B, m_b, (me.inertia(B, I_x, I_y, I_z), G))
    wheel_L = me.RigidBody("wheel_L", Lc, L, m_w, (me.inertia(Y, J_d, J_a, J_d), Lc))
    wheel_R = me.RigidBody("wheel_R", Rc, R, m_w, (me.inertia(Y, J_d, J_a, J_d), Rc))

    loads = [(G, -m_b * g * N.z), (Lc, -m_w * g * N.z), (Rc, -m_w * g * N.z),
             (L, tau_L * Y.y), (R, tau_R * Y.y), (B, -(tau_L + tau_R) * Y.y)]

    kd_eqs = [xd - v * sm.cos(psi), yd - v * sm.sin(psi), psid - omega_psi, thetad - omega_theta,
              r * phiLd - (v - d * omega_psi), r * phiRd - (v + d * omega_psi)]

    return Robot(N=N, frames={"Y": Y, "B": B, "L": L, "R": R},
                 points={"O": O, "G": G, "L": Lc, "R": Rc, "CL": CL, "CR": CR},
                 q=list(q), u=list(u), kd_eqs=kd_eqs, bodies=[body, wheel_L, wheel_R], loads=loads,
                 rolling=[sm.expand(c) for c in rolling], params=list(params), inputs=list(inputs))


def equations_of_motion(route="partial"):
    """``(mass_matrix, forcing)`` of the robot in its speeds ``u`` (``KanesMethod``'s form).

    Parameters
    ----------
    route : {"partial", "gibbs", "kane"}, optional
        As :meth:`pendulum.symbolic.description.Description.equations_of_motion`.
    """
    return two_wheeled_robot().equations_of_motion(route)


def equations(route="partial"):
    """Deprecated: ``two_wheeled_robot().method`` (or ``.gibbs_appell(route)``), the formed ``GibbsAppellMethod``."""
    warnings.warn("pendulum.symbolic.robot.equations() is deprecated: use two_wheeled_robot().method (the formed "
                  "GibbsAppellMethod) or equations_of_motion(route)", DeprecationWarning, stacklevel=2)
    rb = two_wheeled_robot()
    return rb.method if route == "partial" else rb.gibbs_appell(route)
