"""The cart carrying a chain of uniform bars, as ``sympy.physics.mechanics`` objects.

This module only *describes* the mechanism (frames, points, bodies, loads and
parameter symbols); :mod:`pendulum.symbolic.gibbs_appell` turns the description into
equations of motion with :class:`pendulum.symbolic.method.GibbsAppellMethod` and
:mod:`pendulum.symbolic.crosscheck` does the same with Kane's and Lagrange's methods.

Conventions (paper Table 2, eqs. 2-7, 19-21):

* generalized coordinates ``q = [x, gamma1, ..., gamman]``, absolute angles,
  ``gamma = 0`` hangs straight down, ``gamma = pi`` points straight up;
* the generalized speeds are the time derivatives ``qdot`` themselves, as in
  the paper's Table 2, whose columns are ``xdot, gamma1dot, gamma2dot``;
* cart centre ``A = (x, 0)``; bar ``i`` starts at joint ``P[i-1]`` (``P[0] = A``)
  and ``CM_i = P[i-1] + l_i/2 (sin g_i, -cos g_i)``, ``P[i] = P[i-1] + l_i (sin
  g_i, -cos g_i)``; the end effector ``E`` is the tip of the last bar;
* joint ``i`` (between body ``i-1`` and bar ``i``) carries a motor torque
  ``M_i`` and a spring-damper torque ``Ml_i = k_i (g_i - g_{i-1}) + b_i
  (gdot_i - gdot_{i-1})`` (``g_0 = 0``: the cart does not rotate); bar ``i``
  receives ``-(M_i + Ml_i)`` and body ``i-1`` the reaction ``+(M_i + Ml_i)``,
  which for ``n = 2`` is the paper's ``M2 + Ml2 - M1 - Ml1`` on bar 1 and
  ``-M2 - Ml2 + ...`` on bar 2;
* ``Fk`` pushes the cart along x; ``Me`` is a torque on the last bar and
  ``(Fex, Fey)`` a force applied at the end effector ``E``;
* gravity ``-g`` along y acts on every bar; the cart's weight is carried by the
  rail and does no work.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import sympy as sm
import sympy.physics.mechanics as me

from pendulum.symbolic.description import Description

__all__ = ["Body", "Mechanism", "cart_chain"]


@dataclass(frozen=True)
class Body:
    """One rigid body of the mechanism.

    ``frame`` is the body-fixed frame (the inertial frame for the cart, which
    only translates); ``inertia`` is the central inertia dyadic.
    """

    name: str
    mass: sm.Symbol
    masscenter: me.Point
    frame: me.ReferenceFrame
    inertia: me.Dyadic


@dataclass(frozen=True)
class Mechanism(Description):
    """A cart with ``n`` bars: everything the equation-deriving methods need.

    A :class:`~pendulum.symbolic.description.Description` whose speeds are the rates ``u_k = q_k'``
    (named ``u_x, u_gamma_1, ...``): ``MultibodyModel.of(cart_chain(n), g=..., m_a=..., m_1=..., ...)``
    is its numerical model (the generated code of :mod:`pendulum.model` is the fast one).

    Attributes
    ----------
    n : int
        Number of bars.
    N : ReferenceFrame
        The inertial frame (x along the rail, y up).
    q, qd, qdd : list of sympy expressions
        Generalized coordinates (dynamic symbols), their first and second time
        derivatives. ``qd`` are also the generalized speeds.
    bodies : list of Body
        The cart, then bar 1 ... bar n.
    rigid_bodies : list of Particle and RigidBody
        The same bodies as ``sympy.physics.mechanics`` objects (the cart a
        particle, each bar a rigid body), as ``KanesMethod`` and
        ``GibbsAppellMethod`` take them.
    points : dict
        Named points: ``A`` (cart), ``CM1..CMn``, ``P1..Pn`` (bar tips, ``P1``
        is the paper's joint B), ``E`` (end effector, same as ``Pn``).
    forces : list of (Point, Vector)
        Applied forces (gravity, ``Fk``, the end-effector force).
    torques : list of (ReferenceFrame, Vector)
        Applied torques (motors, spring-dampers, ``Me``).
    params : list of Symbol
        Parameter symbols in the order ``g, ma, m1..mn, l1..ln, k1..kn, b1..bn``.
    inputs : list of Symbol
        Load symbols in the order ``Fk, M1..Mn, Me, Fex, Fey``.
    """

    n: int
    N: me.ReferenceFrame
    q: list
    qd: list
    qdd: list
    bodies: list
    points: dict
    forces: list
    torques: list
    params: list
    inputs: list
    rigid_bodies: list
    symbols: dict = field(default_factory=dict)

    @property
    def loads(self):
        """``forces`` then ``torques``: the load list ``KanesMethod`` and ``GibbsAppellMethod`` take."""
        return list(self.forces) + list(self.torques)

    @property
    def t(self):
        return me.dynamicsymbols._t

    @property
    def u(self):
        """The speeds ``u_k = q_k'``, one per coordinate (the description's; the equations use ``q'``)."""
        return list(me.dynamicsymbols(" ".join(f"u_{q.name}" for q in self.q), seq=True))

    @property
    def constants(self):
        """``{name: symbol}`` of :attr:`params` (``g, m_a, m_1.., l_1.., k_1.., b_1..``)."""
        return {s.name: s for s in self.params}

    def method_inputs(self):
        u = self.u
        return dict(frame=self.N, q_ind=list(self.q), u_ind=u, kd_eqs=[qd - uk for qd, uk in zip(self.qd, u)],
                    u_dependent=[], velocity_constraints=[], bodies=list(self.rigid_bodies), loads=self.loads)

    def potential_energy(self):
        """Gravitational energy (zero at the rail's height) plus spring energy."""
        s = self.symbols
        V = sm.S.Zero
        for body in self.bodies[1:]:
            V += body.mass * s["g"] * body.masscenter.pos_from(self.points["O"]).dot(self.N.y)
        prev = sm.S.Zero
        for i in range(self.n):
            V += s["k"][i] * (self.q[i + 1] - prev) ** 2 / 2
            prev = self.q[i + 1]
        return V

    def kinetic_energy(self):
        """Translational plus rotational kinetic energy of all bodies."""
        T = sm.S.Zero
        for body in self.bodies:
            v = body.masscenter.vel(self.N)
            w = body.frame.ang_vel_in(self.N)
            T += body.mass * v.dot(v) / 2 + w.dot(body.inertia.dot(w)) / 2
        return T

    def damper_power(self):
        """Power dissipated by the joint dampers (non-negative)."""
        s = self.symbols
        P = sm.S.Zero
        prev = sm.S.Zero
        for i in range(self.n):
            P += s["b"][i] * (self.qd[i + 1] - prev) ** 2
            prev = self.qd[i + 1]
        return P

    def load_power(self):
        """Power of the external loads ``Fk, M_i, Me, Fex, Fey`` (not the dampers)."""
        s = self.symbols
        P = s["Fk"] * self.qd[0]
        prev = sm.S.Zero
        for i in range(self.n):
            # The motor torque acts on bar i as -M_i and on body i-1 as +M_i.
            P += -s["M"][i] * (self.qd[i + 1] - prev)
            prev = self.qd[i + 1]
        P += s["Me"] * self.qd[-1]
        vE = self.points["E"].vel(self.N)
        P += s["Fex"] * vE.dot(self.N.x) + s["Fey"] * vE.dot(self.N.y)
        return P


def _symbols(n):
    idx = range(1, n + 1)
    s = {
        "g": sm.Symbol("g", nonnegative=True),
        "ma": sm.Symbol("m_a", positive=True),
        "m": [sm.Symbol(f"m_{i}", positive=True) for i in idx],
        "l": [sm.Symbol(f"l_{i}", positive=True) for i in idx],
        "k": [sm.Symbol(f"k_{i}", nonnegative=True) for i in idx],
        "b": [sm.Symbol(f"b_{i}", nonnegative=True) for i in idx],
        "Fk": sm.Symbol("F_k"),
        "M": [sm.Symbol(f"M_{i}") for i in idx],
        "Me": sm.Symbol("M_e"),
        "Fex": sm.Symbol("F_ex"),
        "Fey": sm.Symbol("F_ey"),
    }
    params = [s["g"], s["ma"], *s["m"], *s["l"], *s["k"], *s["b"]]
    inputs = [s["Fk"], *s["M"], s["Me"], s["Fex"], s["Fey"]]
    return s, params, inputs


@lru_cache(maxsize=None)
def cart_chain(n: int = 2) -> Mechanism:
    """Describe a cart carrying a chain of ``n`` uniform bars.

    Parameters
    ----------
    n : int, optional
        Number of bars (the paper's system is ``n = 2``).

    Returns
    -------
    Mechanism
        Frames, points, bodies, loads and symbols. The result is cached: every
        caller gets the same objects, so symbols compare equal across modules.
    """
    if not isinstance(n, int) or n < 1:
        raise ValueError(f"n (number of bars) must be an integer >= 1, got {n!r}")
    s, params, inputs = _symbols(n)
    t = me.dynamicsymbols._t
    names = ["x"] + [f"gamma_{i}" for i in range(1, n + 1)]
    q = list(me.dynamicsymbols(" ".join(names)))
    qd = [qi.diff(t) for qi in q]
    qdd = [qi.diff(t, 2) for qi in q]

    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    A = O.locatenew("A", q[0] * N.x)
    A.set_vel(N, qd[0] * N.x)

    bodies = [Body("cart", s["ma"], A, N, me.Dyadic(0))]
    rigid_bodies = [me.Particle("cart", A, s["ma"])]
    points = {"O": O, "A": A}
    forces = [(A, s["Fk"] * N.x)]
    torques = []
    frames = [N]
    joint = A
    for i in range(1, n + 1):
        m, l = s["m"][i - 1], s["l"][i - 1]
        # gamma = 0 hangs down: the bar's frame is N turned by gamma about z,
        # and the bar points along -y of its own frame.
        Bi = N.orientnew(f"B{i}", "Axis", (q[i], N.z))
        Bi.set_ang_vel(N, qd[i] * N.z)
        cm = joint.locatenew(f"CM{i}", -l / 2 * Bi.y)
        cm.v2pt_theory(joint, N, Bi)
        tip = joint.locatenew(f"P{i}", -l * Bi.y)
        tip.v2pt_theory(joint, N, Bi)
        inertia = me.inertia(Bi, 0, 0, m * l**2 / 12)
        bodies.append(Body(f"bar{i}", m, cm, Bi, inertia))
        rigid_bodies.append(me.RigidBody(f"bar{i}", cm, Bi, m, (inertia, cm)))
        points[f"CM{i}"] = cm
        points[f"P{i}"] = tip
        forces.append((cm, -m * s["g"] * N.y))
        prev_angle = q[i - 1] if i > 1 else sm.S.Zero
        prev_rate = qd[i - 1] if i > 1 else sm.S.Zero
        joint_torque = (
            s["M"][i - 1]
            + s["k"][i - 1] * (q[i] - prev_angle)
            + s["b"][i - 1] * (qd[i] - prev_rate)
        )
        torques.append((Bi, -joint_torque * N.z))
        torques.append((frames[-1], joint_torque * N.z))
        frames.append(Bi)
        joint = tip
    points["E"] = joint
    forces.append((joint, s["Fex"] * N.x + s["Fey"] * N.y))
    torques.append((frames[-1], s["Me"] * N.z))
    return Mechanism(n, N, q, qd, qdd, bodies, points, forces, torques, params, inputs, rigid_bodies, s)
