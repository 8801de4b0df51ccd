"""Mechanisms with quasi-velocities and non-holonomic constraints, given as KanesMethod takes them.

Each builder returns a dict of the inputs both methods take (``frame, q_ind,
u_ind, kd_eqs, u_dependent, velocity_constraints, bodies, loads``) and, for the
energy checks, ``energy`` (kinetic plus potential, in q and u) and the symbols.
"""
import sympy as sm
import sympy.physics.mechanics as me


def method_inputs(system):
    """The arguments ``GibbsAppellMethod`` and ``KanesMethod`` share."""
    keys = ("frame", "q_ind", "u_ind", "kd_eqs", "u_dependent", "velocity_constraints", "bodies", "loads")
    return {k: system[k] for k in keys}


def kanes_method(system):
    """SymPy's ``KanesMethod`` on the same inputs, equations formed."""
    kw = method_inputs(system)
    km = me.KanesMethod(kw["frame"], q_ind=kw["q_ind"], u_ind=kw["u_ind"], kd_eqs=kw["kd_eqs"],
                        u_dependent=kw["u_dependent"], velocity_constraints=kw["velocity_constraints"])
    km.kanes_equations(kw["bodies"], kw["loads"])
    return km


def rolling_disk(dependent=True):
    """A thin disk rolling without slip on the horizontal plane ``N.x, N.y`` under gravity ``-g N.z``.

    Coordinates: yaw ``q1``, lean ``q2``, spin ``q3`` and, with ``dependent``,
    the contact point ``x, y``. Speeds: the disk's angular velocity in the
    lean frame, ``u1, u2, u3`` (quasi-velocities: not the coordinates' rates);
    with ``dependent``, ``u4 = x', u5 = y'`` are dependent speeds, fixed by
    the rolling constraint (the disk's material point at the contact has no
    horizontal velocity). Without, the contact point is given zero velocity
    (the constraint built into the kinematics, as in SymPy's own example).
    """
    q1, q2, q3, x, y = me.dynamicsymbols("q1 q2 q3 x y")
    u1, u2, u3, u4, u5 = me.dynamicsymbols("u1:6")
    m, g, r = sm.symbols("m g r", positive=True)
    N = me.ReferenceFrame("N")
    Y = N.orientnew("Y", "Axis", (q1, N.z))
    L = Y.orientnew("L", "Axis", (q2, Y.x))
    R = L.orientnew("R", "Axis", (q3, L.y))
    w_qd = R.ang_vel_in(N)
    R.set_ang_vel(N, u1 * L.x + u2 * L.y + u3 * L.z)
    kd = [(R.ang_vel_in(N) - w_qd).dot(e) for e in L]
    O = me.Point("O")
    O.set_vel(N, 0)
    if dependent:
        C = O.locatenew("C", x * N.x + y * N.y)
        C.set_vel(N, x.diff() * N.x + y.diff() * N.y)
        D = C.locatenew("D", r * L.z)
        D.v2pt_theory(C, N, L)
        contact = D.locatenew("Cd", -r * L.z)  # the disk's material point at the contact
        contact.v2pt_theory(D, N, R)
        kd += [x.diff() - u4, y.diff() - u5]
        q, u_ind, u_dep = [q1, q2, q3, x, y], [u1, u2, u3], [u4, u5]
        constraints = [contact.vel(N).dot(Y.x), contact.vel(N).dot(Y.y)]
    else:
        C = O.locatenew("C", 0)
        C.set_vel(N, 0)
        D = C.locatenew("D", r * L.z)
        D.v2pt_theory(C, N, R)
        q, u_ind, u_dep, constraints = [q1, q2, q3], [u1, u2, u3], [], []
    I = me.inertia(L, m * r**2 / 4, m * r**2 / 2, m * r**2 / 4)
    disk = me.RigidBody("disk", D, R, m, (I, D))
    loads = [(D, -m * g * N.z)]
    T = disk.kinetic_energy(N)
    V = m * g * D.pos_from(O).dot(N.z)
    return dict(frame=N, q_ind=q, u_ind=u_ind, kd_eqs=kd, u_dependent=u_dep, velocity_constraints=constraints,
                bodies=[disk], loads=loads, symbols=dict(m=m, g=g, r=r), points=dict(O=O, C=C, D=D),
                energy=T, potential=V)


def chaplygin_sleigh(thrust=False):
    """A rigid body on a knife edge in the horizontal plane: the Chaplygin sleigh.

    Coordinates ``x, y`` (the knife edge's contact ``P``) and heading ``theta``;
    the mass centre ``G`` lies ``a`` ahead of ``P`` along the body's ``B.x``.
    Speeds: ``u1`` the speed of ``P`` along ``B.x`` and ``u2 = theta'``
    (independent) and ``u3``, its speed across the blade (dependent: the blade
    does not slide sideways). With ``thrust``, a force ``F B.x`` at ``P`` and a
    torque ``T N.z`` on the body.
    """
    x, y, th = me.dynamicsymbols("x y theta")
    u1, u2, u3 = me.dynamicsymbols("u1:4")
    m, a, Izz = sm.symbols("m a I_zz", positive=True)
    F, T = sm.symbols("F T")
    N = me.ReferenceFrame("N")
    B = N.orientnew("B", "Axis", (th, N.z))
    O = me.Point("O")
    O.set_vel(N, 0)
    P = O.locatenew("P", x * N.x + y * N.y)
    P.set_vel(N, x.diff() * N.x + y.diff() * N.y)
    G = P.locatenew("G", a * B.x)
    G.v2pt_theory(P, N, B)
    kd = [(P.vel(N) - u1 * B.x - u3 * B.y).dot(N.x), (P.vel(N) - u1 * B.x - u3 * B.y).dot(N.y), th.diff() - u2]
    # The constraint in the coordinates' rates, as a student would write it.
    constraints = [-sm.sin(th) * x.diff() + sm.cos(th) * y.diff()]
    body = me.RigidBody("sleigh", G, B, m, (me.inertia(B, 0, 0, Izz), G))
    loads = [(P, F * B.x), (B, T * N.z)] if thrust else []
    return dict(frame=N, q_ind=[x, y, th], u_ind=[u1, u2], kd_eqs=kd, u_dependent=[u3],
                velocity_constraints=constraints, bodies=[body], loads=loads,
                symbols=dict(m=m, a=a, Izz=Izz, F=F, T=T), points=dict(O=O, P=P, G=G),
                energy=body.kinetic_energy(N), potential=sm.S.Zero)
