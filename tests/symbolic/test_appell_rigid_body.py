"""Appell's function for one rigid body in 3-D, S = 1/2 m a_G.a_G + 1/2 alpha.I_G.alpha + alpha.(omega x I_G omega)
+ S_0 (notebook 02's optional section, the glossary): GibbsAppellMethod.gibbs_terms() held term by term against
the body built by hand from point masses, for a body that turns about a moving axis (issue 29)."""
import sympy as sm
import sympy.physics.mechanics as me

from pendulum.symbolic import GibbsAppellMethod

T = me.dynamicsymbols._t


def _accelerations(expr, symbols):
    return [s for s in symbols if expr.has(s)]


def test_one_rigid_body_term_by_term():
    # A body of four point masses, fixed in frame B, carried by a turntable (angle alpha about N.z) and
    # tilted about the turntable's x axis (beta): omega = alpha' N.z + beta' A.x, not parallel to I omega.
    alpha, beta = me.dynamicsymbols("alpha beta")
    w_a, w_b = me.dynamicsymbols("w_a w_b")
    L = sm.Symbol("L", positive=True)
    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (alpha, N.z))
    B = A.orientnew("B", "Axis", (beta, A.x))
    O = me.Point("O")
    O.set_vel(N, 0)
    G = O.locatenew("G", L * A.x)
    G.v2pt_theory(O, N, A)
    G.set_vel(B, 0)
    masses = [1, 2, 3, 2]
    offsets = [(1, 0, 1), (0, 1, -1), (-1, 0, 0)]
    # the fourth places the mass centre at G: sum m_i r_i = 0
    last = [-sum(m * o[k] for m, o in zip(masses, offsets)) / sm.Integer(masses[3]) for k in range(3)]
    offsets.append(tuple(last))
    r_vectors = [o[0] * B.x + o[1] * B.y + o[2] * B.z for o in offsets]
    # The central inertia by its definition, sum m (r.r 1 - r r).
    I_G = sum((m * ((r.dot(r)) * me.inertia(B, 1, 1, 1) - (r | r)) for m, r in zip(masses, r_vectors)),
              me.Dyadic(0))
    body = me.RigidBody("body", G, B, sum(masses), (I_G, G))
    ga = GibbsAppellMethod(N, [alpha, beta], [w_a, w_b], [alpha.diff(T) - w_a, beta.diff(T) - w_b], bodies=[body], loads=[])
    ((term_body, translational, rotational),) = ga.gibbs_terms()
    assert term_body is body
    to_u = {alpha.diff(T, 2): w_a.diff(T), beta.diff(T, 2): w_b.diff(T), alpha.diff(T): w_a, beta.diff(T): w_b}
    ud = [w_a.diff(T), w_b.diff(T)]

    # By hand, term 1: G moves on a circle of radius L: a_G = -L alpha'^2 A.x + L alpha'' A.y.
    a_G = -L * w_a**2 * A.x + L * w_a.diff(T) * A.y
    assert sm.expand(translational - sum(masses) * a_G.dot(a_G) / 2) == 0

    # By hand, terms 2-3 against the particles: each point's acceleration from its own position vector
    # (differentiated twice in N by SymPy, no rigid-body formula used); sum 1/2 m a^2 minus the translational
    # term minus the package's rotational term must hold no acceleration (it is S_0).
    particles = 0
    for m, r in zip(masses, r_vectors):
        a_P = (L * A.x + r).dt(N).dt(N).subs(to_u)
        particles += m * a_P.dot(a_P) / 2
    rest = sm.expand(particles - translational - rotational.subs(to_u))
    assert not _accelerations(rest, ud), _accelerations(rest, ud)
    # and the two rotational pieces separately: 1/2 alpha.I.alpha is the quadratic part in u', alpha.(omega x I
    # omega) the linear part, which is not zero for this body (omega is not along a principal axis).
    quadratic = sm.Poly(sm.expand(rotational.subs(to_u)), *ud)
    omega = w_a * N.z + w_b * A.x
    eps = w_a.diff(T) * N.z + w_b.diff(T) * A.x + w_b * (w_a * N.z).cross(A.x)   # d/dt in N of omega, by hand
    assert sm.expand(rotational.subs(to_u) - eps.dot(I_G.dot(eps)) / 2 - eps.dot(omega.cross(I_G.dot(omega)))) == 0
    gyroscopic = sm.expand(eps.dot(omega.cross(I_G.dot(omega))))
    assert _accelerations(gyroscopic, ud) and quadratic.total_degree() == 2
