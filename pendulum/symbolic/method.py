"""The Gibbs-Appell method for any mechanism: :class:`GibbsAppellMethod`, in the language of SymPy's ``KanesMethod``.

The speeds ``u`` may be any quasi-velocities, related to the coordinates by
kinematic differential equations; non-holonomic constraints are velocity
constraints solved for the dependent speeds, so no multipliers appear. For each
independent speed ``u_r`` the method writes::

    dS/d(udot_r) = Q_r,

where ``S = sum over bodies of 1/2 m a.a + 1/2 alpha.I.alpha + alpha.(omega x I.omega)``
is the Gibbs function, ``Q_r`` the generalized active force, and the dependent
accelerations follow the independent ones through the differentiated
constraints, ``d(udot_dep)/d(udot_ind) = A_rs`` (SymPy's ``Ars``), so that::

    dS/d(udot_r) = dS/d(udot_r)|_all + sum_s A_sr dS/d(udot_s)|_all.

Two routes give the same equations:

``"gibbs"``
    build ``S`` and differentiate it (the textbook route; ``S`` grows with the
    square of the bodies' acceleration terms, so keep it for small systems);
``"partial"``
    the chain rule through the partial velocities, ``dS/d(udot_r) = sum m a.v_r +
    (I.alpha + omega x I.omega).w_r``, never forming ``S`` (it scales).
"""
from __future__ import annotations

import random
import sys

import sympy as sm
import sympy.physics.mechanics as me

from pendulum.symbolic.algebra import Dots, jacobian, pythagoras, rate
from pendulum.symbolic.validation import Progress, as_expression, as_sequence, numerically_singular

__all__ = ["GibbsAppellMethod", "ROUTES", "INV_METHODS", "solve_linear"]

#: The ways :meth:`GibbsAppellMethod.form_equations` can derive ``dS/d(udot)``.
ROUTES = ("partial", "gibbs")
#: The ``inv_method`` values :meth:`GibbsAppellMethod.rhs` passes to SymPy's ``Matrix.inv``.
INV_METHODS = ("GE", "LU", "ADJ", "CH", "LDL")
#: Above this many speeds, :meth:`GibbsAppellMethod.form_equations` reports its progress on
#: stderr (a 16-bar chain takes minutes), as the package does for a long cart-chain derivation.
PROGRESS_SPEEDS = 10

_t = me.dynamicsymbols._t


def _derivatives(expr):
    """The time derivatives in ``expr`` (a scalar, Matrix or Vector), read off its measure numbers as they are.

    (``find_dynamicsymbols`` would first express a vector in one frame, which
    costs more than the check is worth.)
    """
    parts = [m for m, _ in expr.args] if isinstance(expr, me.Vector) else [sm.sympify(expr)]
    return {d for p in parts for d in p.atoms(sm.Derivative)}


def _sub_vector(vec, mapping):
    return me.msubs(vec, mapping) if vec != 0 else me.Vector(0)


def solve_linear(A, B):
    """``X`` with ``A X = B``: no spurious singularities from the choice of pivots.

    SymPy's ``LUsolve`` pivots on the first nonzero entry of a column; a pivot such
    as ``sin(lean)`` or ``cos(yaw)`` then divides the solution by what the system
    does not (an upright disk, a heading of 90 degrees). Here Gauss-Jordan
    elimination takes the numbers among the entries as pivots while there are
    any (kinematic equations are mostly ``q' - u``), and the block that is left
    is solved as ``adj(A) B / det(A)`` with the determinant simplified
    (``cos^2 + sin^2`` of a rotation is 1).
    """
    A, B = sm.Matrix(A), sm.Matrix(B)
    n = A.shape[0]
    rows, cols, order = list(range(n)), list(range(n)), []
    while rows:
        numbers = [(abs(A[i, j]) != 1, i, j) for i in rows for j in cols if A[i, j].is_number and A[i, j] != 0]
        if not numbers:
            break
        _, p, c = min(numbers)
        rows.remove(p)
        cols.remove(c)
        order.append((p, c))
        for i in range(n):
            if i != p and A[i, c] != 0:
                factor = A[i, c] / A[p, c]
                A[i, :] = A[i, :] - factor * A[p, :]
                B[i, :] = B[i, :] - factor * B[p, :]
    X = sm.zeros(n, B.shape[1])
    if rows:  # the rows left have zeros in the eliminated columns
        core = A.extract(rows, cols)
        det = core.det(method="berkowitz")
        if det.is_Add and sm.count_ops(det) < 400:  # only a sum can simplify away (cos^2 + sin^2)
            det = pythagoras(det)
        if det == 0:
            raise ValueError("the matrix is singular")
        adj = core.adjugate(method="berkowitz")
        Xc = (adj * B.extract(rows, list(range(B.shape[1])))) / det
        for k, c in enumerate(cols):
            X[c, :] = Xc[k, :]
    for p, c in reversed(order):
        rest = sum((A[p, j] * X[j, :] for j in range(n) if j != c and A[p, j] != 0), sm.zeros(1, B.shape[1]))
        X[c, :] = (B[p, :] - rest) / A[p, c]
    return X


class GibbsAppellMethod:
    """Equations of motion by the Gibbs-Appell method, for bodies and loads as ``KanesMethod`` takes them.

    Parameters
    ----------
    frame : sympy.physics.vector.ReferenceFrame
        The inertial frame.
    q_ind : sequence of dynamic symbols
        Generalized coordinates.
    u_ind : sequence of dynamic symbols
        Independent generalized speeds (any quasi-velocities).
    kd_eqs : sequence of expressions
        Kinematic differential equations, one per coordinate, each ``= 0`` and
        linear in ``q'`` and ``u``.
    u_dependent : sequence of dynamic symbols, optional
        Dependent speeds, one per velocity constraint.
    velocity_constraints : sequence of expressions, optional
        Non-holonomic (or differentiated holonomic) constraints, each ``= 0`` and
        linear in the speeds, solvable for ``u_dependent``.
    bodies : sequence of RigidBody or Particle
    loads : sequence of (Point, Vector) or (ReferenceFrame, Vector)
        Forces on points and torques on frames.

    Raises
    ------
    TypeError
        A body that is neither a ``RigidBody`` nor a ``Particle``, a load that is
        not a ``(Point or ReferenceFrame, Vector)`` pair.
    ValueError
        Mismatched lengths (``kd_eqs`` and ``q_ind``, ``velocity_constraints`` and
        ``u_dependent``), a speed without a kinematic equation, kinematic equations
        that cannot be solved for ``q'``, constraints that cannot be solved for the
        dependent speeds, a body listed twice, a load on a point or frame that is
        not part of the system (no velocity in ``frame``), velocities that depend
        on a rate that is neither a speed nor a coordinate's.

    Examples
    --------
    A particle on a rail pushed by ``F``:

    >>> import sympy as sm, sympy.physics.mechanics as me
    >>> x, u = me.dynamicsymbols("x u")
    >>> m, F = sm.symbols("m F")
    >>> N = me.ReferenceFrame("N"); O = me.Point("O"); O.set_vel(N, 0)
    >>> P = O.locatenew("P", x * N.x); P.set_vel(N, u * N.x)
    >>> ga = GibbsAppellMethod(N, [x], [u], [x.diff() - u], bodies=[me.Particle("p", P, m)],
    ...                        loads=[(P, F * N.x)])
    >>> ga.form_equations()
    Matrix([[-F + m*Derivative(u(t), t)]])
    >>> ga.rhs()
    Matrix([
    [u(t)],
    [ F/m]])
    """

    def __init__(self, frame, q_ind, u_ind, kd_eqs, *, u_dependent=(), velocity_constraints=(), bodies, loads):
        if not isinstance(frame, me.ReferenceFrame):
            raise TypeError(f"frame must be a sympy.physics.mechanics ReferenceFrame, got {type(frame).__name__}")
        self._frame = frame
        self._q = self._symbols("q_ind", q_ind)
        self._u_ind = self._symbols("u_ind", u_ind)
        self._u_dep = self._symbols("u_dependent", u_dependent, allow_empty=True)
        if not self._q:
            raise ValueError("q_ind must name at least one generalized coordinate")
        if not self._u_ind:
            raise ValueError("u_ind must name at least one independent speed")
        everything = self._q + self._u_ind + self._u_dep
        twice = sorted({str(s) for s in everything if everything.count(s) > 1})
        if twice:
            raise ValueError(f"q_ind, u_ind and u_dependent must not repeat a symbol: {', '.join(twice)} "
                             "appear more than once")
        self._names = {str(s.func) for s in everything}
        self._bodies = self._check_bodies(as_sequence("bodies", bodies, "RigidBody or Particle"))
        kd_eqs = [as_expression(f"kd_eqs[{i}]", e)
                  for i, e in enumerate(as_sequence("kd_eqs", kd_eqs, "expressions (= 0)"))]
        for i, e in enumerate(kd_eqs):
            self._no_plain_twins(e, f"kd_eqs[{i}]")
        self._kinematics(kd_eqs)
        constraints = [as_expression(f"velocity_constraints[{i}]", e) for i, e in
                       enumerate(as_sequence("velocity_constraints", velocity_constraints, "expressions (= 0)"))]
        for i, e in enumerate(constraints):
            self._no_plain_twins(e, f"velocity_constraints[{i}]")
        self._constraints(constraints)
        self._velocities = [self._body_velocities(b) for b in self._bodies]
        loads = [] if loads is None else as_sequence("loads", loads, "(Point or ReferenceFrame, Vector) pairs")
        self._loads = self._check_loads(loads)
        self._formed = None

    def _no_plain_twins(self, expr, what):
        """Refuse a plain ``sm.Symbol('u')`` that stands where the speed ``u(t)`` was meant.

        SymPy takes it as a constant, so its rate is zero and the equations come out ``0 = 0``
        or the speed seems to have no kinematic equation.
        """
        parts = [m for m, _ in expr.args] if isinstance(expr, me.Vector) else [sm.sympify(expr)]
        twins = sorted({str(x) for p in parts for x in p.free_symbols
                        if isinstance(x, sm.Symbol) and str(x) in self._names})
        if twins:
            raise ValueError(f"{what} holds the plain symbol{'s' * (len(twins) > 1)} {', '.join(twins)}, where "
                             f"the coordinate or speed {twins[0]}(t) was meant: make it with "
                             "sympy.physics.mechanics.dynamicsymbols, not sympy.Symbol (a plain symbol is a "
                             "constant, its rate zero)")

    # -- the inputs --------------------------------------------------------
    @staticmethod
    def _symbols(name, seq, allow_empty=False):
        try:
            out = list(seq)
        except TypeError:
            raise TypeError(f"{name} must be a sequence of dynamic symbols, got {type(seq).__name__}") from None
        for s in out:
            if not (isinstance(s, sm.Function) and s.args == (_t,)):
                raise TypeError(f"{name} must hold dynamic symbols (functions of t made by "
                                f"sympy.physics.mechanics.dynamicsymbols), got {s!r}")
        return out

    @staticmethod
    def _check_bodies(bodies):
        out = list(bodies)
        if not out:
            raise ValueError("bodies must hold at least one RigidBody or Particle")
        for i, b in enumerate(out):
            if not isinstance(b, (me.RigidBody, me.Particle)):
                raise TypeError(f"bodies[{i}] must be a sympy.physics.mechanics RigidBody or Particle, "
                                f"got {type(b).__name__}")
            for j in range(i):
                if out[j] is b:
                    raise ValueError(f"bodies lists body {b.name!r} twice (positions {j} and {i})")
            mass = sm.sympify(b.mass)
            if mass.is_negative or mass.is_extended_real is False:
                raise ValueError(f"bodies[{i}] ({b.name!r}) has mass {mass}: a mass must be a real number >= 0 "
                                 "(or a symbol not declared negative)")
        return out

    def _kinematics(self, kd_eqs):
        q, u = self._q, self._u_ind + self._u_dep
        if len(kd_eqs) != len(q):
            raise ValueError(f"kd_eqs must hold one kinematic differential equation per coordinate: "
                             f"got {len(kd_eqs)} for {len(q)} coordinates in q_ind")
        qdot = [qi.diff(_t) for qi in q]
        kd = sm.Matrix(kd_eqs)
        k_kqdot, k_ku = jacobian(kd, qdot), jacobian(kd, u)
        f_k = kd.xreplace({**dict.fromkeys(qdot, 0), **dict.fromkeys(u, 0)})
        nonlinear = [s for s in qdot + u if s in me.find_dynamicsymbols(k_kqdot.row_join(k_ku).row_join(f_k))]
        if nonlinear:
            raise ValueError(f"kd_eqs must be linear in the speeds and in q', but are nonlinear in {nonlinear}")
        for j, uj in enumerate(u):
            if k_ku[:, j].is_zero_matrix:
                raise ValueError(f"speed {uj} has no kinematic equation: it appears in none of kd_eqs "
                                 "(every speed must relate to the coordinates' rates)")
        for i, qi in enumerate(q):
            if k_kqdot[:, i].is_zero_matrix:
                raise ValueError(f"coordinate {qi} has no kinematic equation: its rate {qdot[i]} appears "
                                 "in none of kd_eqs")
        if numerically_singular(k_kqdot):
            raise ValueError("kd_eqs cannot be solved for the coordinates' rates q' (their Jacobian "
                             "with respect to q' is singular)")
        solved = solve_linear(k_kqdot, -(k_ku * sm.Matrix(u) + f_k))
        self._qdot_map = dict(zip(qdot, solved))
        # q'' in u' and u, for accelerations built by differentiating velocities in q'.
        # (The q' of v.diff(t) are first derivatives of coordinates: xreplace finds them, faster than msubs.)
        self._rates = dict(zip(q, qdot)) | {ui: ui.diff(_t) for ui in u}
        self._qddot_map = {qd.diff(_t): rate(v, self._rates).xreplace(self._qdot_map)
                           for qd, v in self._qdot_map.items()}
        self._qddot_map.update(self._qdot_map)

    def _constraints(self, constraints):
        m, p = len(self._u_dep), len(self._u_ind)
        if len(constraints) != m:
            raise ValueError(f"velocity_constraints must hold one constraint per dependent speed: "
                             f"got {len(constraints)} for {m} speeds in u_dependent")
        u = self._u_ind + self._u_dep
        if not m:
            self._constraint_k, self._constraint_f = sm.zeros(0, len(u)), sm.zeros(0, 1)
            self._Ars = sm.zeros(0, p)
            self._f_dnh = sm.zeros(0, 1)
            self._dependent = sm.zeros(0, 1)
            return
        vel = sm.Matrix(constraints).xreplace(self._qdot_map)  # (they hold rates, not their derivatives)
        k_nh = jacobian(vel, u)
        f_nh = vel.xreplace(dict.fromkeys(u, 0))
        nonlinear = [s for s in u if s in me.find_dynamicsymbols(k_nh)]
        if nonlinear:
            raise ValueError(f"velocity_constraints must be linear in the speeds, but are nonlinear in {nonlinear}")
        B_ind, B_dep = k_nh[:, :p], k_nh[:, p:]
        if numerically_singular(B_dep):
            raise ValueError(f"velocity_constraints cannot be solved for the dependent speeds "
                             f"{self._u_dep}: their Jacobian with respect to u_dependent is singular")
        self._constraint_k, self._constraint_f = k_nh, f_nh
        solved = solve_linear(B_dep, B_ind.row_join(f_nh))
        self._Ars = -solved[:, :p]
        self._dependent = self._Ars * sm.Matrix(self._u_ind) - solved[:, p:]
        f_dnh = (k_nh.applyfunc(lambda e: rate(e, self._rates)) * sm.Matrix(u)
                 + f_nh.applyfunc(lambda e: rate(e, self._rates)))
        self._f_dnh = f_dnh.xreplace(self._qdot_map)

    def _in_speeds(self, vec, what):
        """``vec`` with q' replaced by the speeds; raise if another rate remains."""
        self._no_plain_twins(vec, what)
        out = _sub_vector(vec, self._qdot_map)
        stray = _derivatives(out) - set(self._u_ind + self._u_dep)
        if stray:
            raise ValueError(f"{what} depends on {sorted(map(str, stray))}, neither a speed nor the rate of a "
                             "coordinate in q_ind: add the coordinate and its kinematic equation")
        return out

    def _body_velocities(self, body):
        N = self._frame
        if isinstance(body, me.RigidBody):
            try:
                v = body.masscenter.vel(N)
                w = body.frame.ang_vel_in(N)
            except ValueError as exc:
                raise ValueError(f"body {body.name!r} is not part of the system: {exc}") from None
            return (self._in_speeds(v, f"the velocity of body {body.name!r}"),
                    self._in_speeds(w, f"the angular velocity of body {body.name!r}"))
        try:
            v = body.point.vel(N)
        except ValueError as exc:
            raise ValueError(f"body {body.name!r} is not part of the system: {exc}") from None
        return (self._in_speeds(v, f"the velocity of particle {body.name!r}"), None)

    def _check_loads(self, loads):
        N = self._frame
        out = []
        for i, load in enumerate(loads):
            if not (isinstance(load, tuple) and len(load) == 2 and isinstance(load[1], me.Vector)
                    and isinstance(load[0], (me.Point, me.ReferenceFrame))):
                raise TypeError(f"loads[{i}] must be a (Point, Vector) or (ReferenceFrame, Vector) pair, "
                                f"got {load!r}")
            where, vec = load
            try:
                vel = where.vel(N) if isinstance(where, me.Point) else where.ang_vel_in(N)
            except ValueError:
                kind = "point" if isinstance(where, me.Point) else "frame"
                raise ValueError(f"loads[{i}] acts on {kind} {where.name}, which is not part of the system: "
                                 f"its {'velocity' if kind == 'point' else 'angular velocity'} in {N.name} "
                                 "is not defined") from None
            for frame in {f for _, f in vec.args}:
                try:
                    frame.dcm(N)
                except ValueError:
                    raise ValueError(f"loads[{i}]'s vector is expressed in frame {frame.name}, which is not "
                                     f"oriented relative to {N.name} (orient it, or write the vector in a "
                                     "frame of the system)") from None
            self._no_plain_twins(vec, f"loads[{i}]'s vector")
            vel = self._in_speeds(vel, f"loads[{i}]'s {where.name}")
            out.append((where, vec, vel))
        return out

    # -- the method ---------------------------------------------------------
    def _partials(self, vec):
        """Partial velocities with respect to every speed (independent then dependent)."""
        if vec is None:
            return None
        return me.partial_velocity([vec], self.u, self._frame)[0]

    def _accelerations(self, body):
        """``(a, alpha, omega, I)`` of a body in the speeds and their rates."""
        N = self._frame
        if isinstance(body, me.RigidBody):
            a = _sub_vector(body.masscenter.acc(N), self._qddot_map)
            alpha = _sub_vector(body.frame.ang_acc_in(N), self._qddot_map)
            omega = _sub_vector(body.frame.ang_vel_in(N), self._qdot_map)
            return a, alpha, omega, body.central_inertia
        return _sub_vector(body.point.acc(N), self._qddot_map), None, None, None

    def gibbs_terms(self):
        """The Gibbs function body by body: ``[(body, 1/2 m a.a, 1/2 alpha.I.alpha + alpha.(omega x I.omega))]``.

        The rotational term is zero for a particle. Everything is in the
        coordinates, the speeds and their rates (``q'`` replaced by ``kd_eqs``).
        """
        out = []
        for body in self._bodies:
            a, alpha, omega, I = self._accelerations(body)
            translational = body.mass * a.dot(a) / 2
            if alpha is None:
                rotational = sm.S.Zero
            else:
                rotational = alpha.dot(I.dot(alpha)) / 2 + alpha.dot(omega.cross(I.dot(omega)))
            out.append((body, translational, rotational))
        return out

    def gibbs_function(self, accelerations_only=False):
        """The Gibbs function ("acceleration energy") ``S``, for display.

        Parameters
        ----------
        accelerations_only : bool, optional
            Keep only the terms that hold an acceleration ``u'`` (the rest does not
            enter the equations).

        Returns
        -------
        sympy.Expr
            The sum over bodies of ``1/2 m a.a + 1/2 alpha.I.alpha +
            alpha.(omega x I.omega)`` in the rates of all speeds; the dependent
            ones follow from the constraints (``d(u_dep')/d(u_ind') = Ars``).
        """
        S = sm.S.Zero
        udot = self.udot
        for _, translational, rotational in self.gibbs_terms():
            for term in (translational, rotational):
                if accelerations_only:
                    term = sm.Add(*[a for a in sm.Add.make_args(sm.expand(term)) if a.has(*udot)])
                S += term
        return S

    def _inertia_partial(self):
        """``dS/d(u'_k)`` for every speed by the chain rule, split as ``MM u' + nonMM``.

        ``dS/d(u'_k) = sum m a.v_k + (I.alpha + omega x I.omega).w_k``, and since
        ``da/d(u'_k) = v_k`` and ``d(alpha)/d(u'_k) = w_k``, the part in ``u'`` is
        ``MM_kj = sum m v_k.v_j + w_k.I.w_j``: ``S`` itself is never formed.
        """
        o = len(self.u)
        MM, nonMM = sm.zeros(o, o), sm.zeros(o, 1)
        rest = dict.fromkeys(self.udot, 0)
        dot = Dots()
        progress = Progress(f"{o} speeds and {len(self._bodies)} bodies", len(self._bodies),
                             o > PROGRESS_SPEEDS)
        for count, (body, (v, w)) in enumerate(zip(self._bodies, self._velocities), 1):
            progress.step(count, f"inertia forces of body {body.name!r}")
            a, alpha, omega, I = self._accelerations(body)
            vk, wk = self._partials(v), self._partials(w)
            ma_rest = body.mass * _sub_vector(a, rest)
            if alpha is not None:
                Hd_rest = I.dot(_sub_vector(alpha, rest)) + omega.cross(I.dot(omega))
                Iw = [I.dot(wj) for wj in wk]
            for k in range(o):
                nonMM[k] += dot(vk[k], ma_rest)
                mv = body.mass * vk[k]
                for j in range(k, o):
                    MM[k, j] += dot(mv, vk[j])
                if alpha is not None:
                    nonMM[k] += dot(wk[k], Hd_rest)
                    for j in range(k, o):
                        MM[k, j] += dot(wk[k], Iw[j])
        for k in range(o):
            for j in range(k):
                MM[k, j] = MM[j, k]
        progress.done()
        return MM, nonMM

    def _plain_rates(self):
        """``u'`` as plain symbols and back: SymPy differentiates with respect to a symbol far faster."""
        plain = {a: sm.Dummy(f"{a.args[0].func.__name__}d") for a in self.udot}
        return plain, {v: k for k, v in plain.items()}

    def _inertia_gibbs(self):
        """``dS/d(u'_k)`` for every speed by differentiating ``S`` itself, split as ``MM u' + nonMM``."""
        plain, back = self._plain_rates()
        rates = [plain[a] for a in self.udot]
        S = self.gibbs_function().xreplace(plain)
        dS = sm.Matrix([S.diff(a) for a in rates])
        MM = dS.jacobian(rates).xreplace(back)
        nonMM = dS.xreplace(dict.fromkeys(rates, 0)).xreplace(back)
        return MM, nonMM

    def _active_forces(self):
        """``Q_k = sum over loads of (partial velocity) . load``, for every speed (not yet constrained).

        The loads on one point or frame are added first: one set of dot products each.
        """
        Q = [sm.S.Zero] * len(self.u)
        dot = Dots()
        for where, vec, vel in self._grouped_loads():
            parts = self._partials(vel)
            for k in range(len(Q)):
                Q[k] += dot(parts[k], vec)
        return sm.Matrix(Q)

    def _grouped_loads(self):
        """``[(point or frame, sum of its loads in the speeds, its velocity)]``, in the order first met."""
        grouped = {}
        for where, vec, vel in self._loads:
            before = grouped.get(where, (me.Vector(0), vel))[0]
            grouped[where] = (before + _sub_vector(vec, self._qdot_map), vel)
        return [(where, vec, vel) for where, (vec, vel) in grouped.items()]

    def generalized_active_forces(self):
        """``Q_r``, one per independent speed: the loads projected on the (constrained) partial velocities.

        Returns
        -------
        sympy.Matrix, shape (len(u_ind), 1)
            ``Q_ind + Ars^T Q_dep`` (KanesMethod's ``Fr``).
        """
        return self._constrained(self._active_forces())

    def generalized_inertia_forces(self, route="partial"):
        """``dS/d(u'_r)``, one per independent speed (KanesMethod's ``-Fr*``).

        Parameters
        ----------
        route : {"partial", "gibbs"}, optional
            As in :meth:`form_equations`.

        Returns
        -------
        sympy.Matrix, shape (len(u_ind), 1)
            Linear in the rates ``u'`` of all speeds.
        """
        MM, nonMM = self._inertia(route)
        return MM * sm.Matrix(self.udot) + nonMM

    def _inertia(self, route):
        """``(MM, nonMM)`` with ``dS/d(u'_r) = MM u' + nonMM`` for the independent speeds."""
        if route not in ROUTES:
            raise ValueError(f"route must be one of {ROUTES}, got {route!r}")
        MM, nonMM = self._inertia_partial() if route == "partial" else self._inertia_gibbs()
        return self._constrained(MM), self._constrained(nonMM)

    def _constrained(self, column):
        """Rows for the independent speeds: ``X_ind + Ars^T X_dep``."""
        p = len(self._u_ind)
        if not self._u_dep:
            return column
        return column[:p, :] + self._Ars.T * column[p:, :]

    def form_equations(self, route="partial"):
        """Derive ``dS/d(u'_r) - Q_r = 0`` for the independent speeds.

        Parameters
        ----------
        route : {"partial", "gibbs"}, optional
            ``"partial"``: the chain rule through the partial velocities (scales);
            ``"gibbs"``: differentiate the Gibbs function (the textbook route).
            Both give the same equations.

        Returns
        -------
        sympy.Matrix, shape (len(u_ind), 1)
            The residuals ``dS/d(u'_r) - Q_r`` (zero along a motion).
        """
        MM, nonMM = self._inertia(route)
        if len(self.u) > PROGRESS_SPEEDS:
            print("pendulum: the generalized active forces (the loads on the partial velocities)",
                  file=sys.stderr, flush=True)
        Q = self.generalized_active_forces()
        self._k_d, self._f_d = MM, Q - nonMM
        self._formed = route
        return MM * sm.Matrix(self.udot) + nonMM - Q

    # -- results, with KanesMethod's names and meaning -----------------------
    def _need(self):
        if self._formed is None:
            raise ValueError("call form_equations() first")

    @property
    def frame(self):
        return self._frame

    @property
    def q(self):
        """The coordinates, as a column."""
        return sm.Matrix(self._q)

    @property
    def u(self):
        """The speeds, independent then dependent, as a column."""
        return sm.Matrix(self._u_ind + self._u_dep)

    @property
    def u_ind(self):
        return sm.Matrix(self._u_ind)

    @property
    def u_dependent(self):
        return sm.Matrix(self._u_dep)

    @property
    def udot(self):
        """The rates of the speeds, in the order of :attr:`u`."""
        return [self._rates[ui] for ui in self._u_ind + self._u_dep]

    @property
    def bodies(self):
        return list(self._bodies)

    @property
    def loads(self):
        return [(where, vec) for where, vec, _ in self._loads]

    @property
    def route(self):
        """The route :meth:`form_equations` took (``None`` before it ran)."""
        return self._formed

    def kindiffdict(self):
        """``{q': its expression in the speeds}``, from ``kd_eqs``."""
        return dict(self._qdot_map)

    @property
    def Ars(self):
        """``d(u_dep)/d(u_ind)``: the dependent speeds are ``Ars u_ind + (a part free of speeds)``."""
        return self._Ars

    @property
    def dependent_speeds(self):
        """The dependent speeds solved from the constraints, in ``q`` and ``u_ind`` (a column)."""
        return self._dependent

    @property
    def velocity_constraints(self):
        """The constraints with ``q'`` replaced: ``k_nh u + f_nh`` (a column, zero along a motion)."""
        return self._constraint_k * self.u + self._constraint_f if self._u_dep else sm.zeros(0, 1)

    @property
    def mass_matrix(self):
        """Rows: ``dS/d(u'_r) - Q_r = 0`` for the independent speeds, then the differentiated constraints."""
        self._need()
        return sm.Matrix.vstack(self._k_d, self._constraint_k)

    @property
    def forcing(self):
        """Right-hand side of ``mass_matrix u' = forcing``."""
        self._need()
        return sm.Matrix.vstack(self._f_d, -self._f_dnh)

    @property
    def mass_matrix_kin(self):
        return sm.eye(len(self._q))

    @property
    def forcing_kin(self):
        return sm.Matrix([self._qdot_map[qi.diff(_t)] for qi in self._q])

    @property
    def mass_matrix_full(self):
        """``diag(I, mass_matrix)`` for the states ``q``, ``u_ind``, ``u_dependent``."""
        return sm.diag(sm.eye(len(self._q)), self.mass_matrix)  # u_ind is never empty

    @property
    def forcing_full(self):
        return sm.Matrix.vstack(self.forcing_kin, self.forcing)

    def rhs(self, inv_method=None):
        """``[q'; u']`` solved symbolically (small systems; a numerical model solves numerically).

        Parameters
        ----------
        inv_method : {None, "GE", "LU", "ADJ", "CH", "LDL"}, optional
            ``None``: SymPy's ``LUsolve``; otherwise how ``Matrix.inv`` inverts the mass matrix.

        Raises
        ------
        ValueError
            An unknown ``inv_method``; a mass matrix singular at every state (a zero mass or
            inertia, a coordinate moved only by massless points), naming the speeds it does
            not resist.
        """
        self._need()
        if inv_method is not None and inv_method not in INV_METHODS:
            raise ValueError(f"inv_method must be None or one of {INV_METHODS}, got {inv_method!r}")
        M = self.mass_matrix
        if numerically_singular(M):
            raise ValueError(f"the mass matrix is singular at every state: no inertia resists the speeds "
                             f"{', '.join(self._massless(M))} (a zero mass or inertia, or a coordinate moved "
                             "only by massless points)")
        if inv_method is None:
            ud = M.LUsolve(self.forcing)
        else:
            ud = M.inv(inv_method) * self.forcing
        return sm.Matrix.vstack(self.forcing_kin, ud)

    def _massless(self, M):
        """The speeds along the null vector of ``M`` at a generic point."""
        import numpy as np

        rng = random.Random(20)
        free = sorted(me.find_dynamicsymbols(M) | (M.free_symbols - {_t}), key=str)
        number = me.msubs(M, {s: rng.uniform(0.3, 1.3) for s in free})
        try:
            _, s, vh = np.linalg.svd(np.array(number.evalf(), dtype=float))
        except TypeError:
            return [str(s.func) for s in self._u_ind + self._u_dep]
        # every direction of the null space (a zero matrix: every speed)
        null = np.abs(vh[s <= 1e-10 * max(1.0, s.max())]).max(axis=0, initial=0.0)
        if not null.any():
            null = np.abs(vh[-1])
        return [str(self.u[j].func) for j in np.flatnonzero(null > 0.1 * null.max())]
