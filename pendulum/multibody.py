"""The numerical model of any mechanism derived by :class:`~pendulum.symbolic.GibbsAppellMethod`.

:class:`MultibodyModel` turns the method's symbolic ``mass_matrix``, ``forcing``
and kinematic equations into NumPy functions (``lambdify`` with common
subexpressions shared), and offers what :mod:`pendulum.model` offers for the
cart chain: the right-hand side, simulation with the same no-hang guarantees,
linearization about an equilibrium or a steady motion (numbers from the
symbolic Jacobian), and an LQR gain through ``control.lqr``. States are
KanesMethod's: ``q``, then the independent speeds, then the dependent ones.

``import pendulum`` does not import this module, and this module imports SymPy
only when a model is built.

Examples
--------
>>> import sympy as sm, sympy.physics.mechanics as me
>>> from pendulum.symbolic import GibbsAppellMethod
>>> x, u = me.dynamicsymbols("x u")
>>> m, k = sm.symbols("m k", positive=True)
>>> N = me.ReferenceFrame("N"); O = me.Point("O"); O.set_vel(N, 0)
>>> P = O.locatenew("P", x * N.x); P.set_vel(N, u * N.x)
>>> ga = GibbsAppellMethod(N, [x], [u], [x.diff() - u], bodies=[me.Particle("p", P, m)],
...                        loads=[(P, -k * x * N.x)])
>>> model = MultibodyModel(ga, {m: 2.0, k: 8.0})
>>> model.rhs(0.0, [0.5, 0.0]).tolist()
[0.0, -2.0]
"""
from __future__ import annotations

import math

import numpy as np

from pendulum.checks import check_choice, check_number, check_state
from pendulum.simulation import DEFAULT_ATOL, DEFAULT_METHOD, DEFAULT_RTOL, DEFAULT_TIME_LIMIT, IntegrationError, integrate

__all__ = ["MultibodyModel"]

#: How far from the velocity constraints a state may be and still count as on them.
CONSTRAINT_TOLERANCE = 1e-9


class MultibodyModel:
    """Numbers for a mechanism's equations: right-hand side, simulation, linearization, LQR.

    Parameters
    ----------
    method : GibbsAppellMethod or sympy.physics.mechanics.KanesMethod
        With its equations formed (a ``GibbsAppellMethod`` that has not run
        ``form_equations`` is formed here, by the ``"partial"`` route).
    constants : mapping
        A value for every constant symbol of the equations, keyed by the symbol
        or its name. A symbol declared ``positive`` must get a value ``> 0``, one
        declared ``nonnegative`` a value ``>= 0``.
    inputs : sequence of Symbol or dynamic symbol, optional
        The symbols given numbers at run time (forces, torques), in the order of
        the input vector ``r``.
    outputs : mapping, optional
        Name -> SymPy expression in the coordinates, speeds, constants and inputs
        (for example ``{"energy": T + V}``), evaluated by :meth:`output`.

    Attributes
    ----------
    state_names : tuple of str
        ``q``, then ``u_ind``, then ``u_dependent``.
    n_q, n_u, n_dependent, n_inputs : int

    Raises
    ------
    ValueError
        A constant without a value, a name that is not a constant of the
        equations, a value out of its symbol's range or not finite.
    """

    def __init__(self, method, constants, *, inputs=(), outputs=None):
        import sympy as sm
        import sympy.physics.mechanics as me

        if getattr(method, "route", True) is None:  # a GibbsAppellMethod not formed yet
            method.form_equations()
        t = me.dynamicsymbols._t
        q, u = list(method.q), list(method.u)
        u_dep = list(method.u_dependent if hasattr(method, "dependent_speeds") else method._udep)
        self.n_q, self.n_u, self.n_dependent = len(q), len(u), len(u_dep)
        self.n_independent = self.n_u - self.n_dependent
        self.state_names = tuple(str(s.func) for s in q + u)
        self.inputs = tuple(inputs)
        self.n_inputs = len(self.inputs)

        ys = [sm.Dummy(name) for name in self.state_names]
        rs = [sm.Dummy(f"r{i}") for i in range(self.n_inputs)]
        plain = dict(zip(q + u, ys)) | dict(zip(self.inputs, rs))
        M = method.mass_matrix.xreplace(plain)
        F = method.forcing.xreplace(plain)
        kin = sm.Matrix([method.kindiffdict()[qi.diff(t)] for qi in q]).xreplace(plain)
        stray = set().union(*(me.find_dynamicsymbols(e) for e in (M, F, kin)))
        if stray:
            raise ValueError(f"the equations hold {sorted(map(str, stray))}, which are neither coordinates, "
                             "speeds nor inputs: list them in inputs")
        if u_dep:
            dependent = sm.Matrix(self._dependent_expressions(method, sm)).xreplace(plain)
            constraint = sm.Matrix(self._constraint_expressions(method)).xreplace(plain)
        else:
            dependent = constraint = sm.zeros(0, 1)
        outputs = dict(outputs or {})
        out_exprs = {name: sm.sympify(e).xreplace(plain) for name, e in outputs.items()}

        needed = set().union(*(e.free_symbols for e in (M, F, kin, dependent, constraint, *out_exprs.values())))
        needed -= set(ys) | set(rs) | {t}
        self.constants = self._check_constants(constants, needed)
        ps = sorted(self.constants, key=str)
        self._p = np.array([self.constants[s] for s in ps], dtype=float)
        self._pl = self._p.tolist()
        args = (ys, rs, ps)

        self._args = args
        self._exprs = {"M": M, "F": F, "kin": kin, "dependent": dependent, "constraint": constraint}
        # One state at a time: math's functions on Python floats beat NumPy's on scalars.
        self._eqs = sm.lambdify(args, [M, F, kin], modules=["math", "numpy"], cse=True)
        self._dependent_fn = sm.lambdify(args, dependent, modules="numpy", cse=True) if u_dep else None
        self._constraint_fn = sm.lambdify(args, list(constraint), modules="numpy", cse=True) if u_dep else None
        self._outputs = {name: sm.lambdify(args, [e], modules="numpy", cse=True) for name, e in out_exprs.items()}
        self._jacobians = None

    # -- construction --------------------------------------------------------------------
    @staticmethod
    def _dependent_expressions(method, sm):
        if hasattr(method, "dependent_speeds"):
            return list(method.dependent_speeds)
        # KanesMethod: solve its constraint rows k_nh u + f_nh = 0 for the dependent speeds.
        p = len(method.u) - len(method._udep)
        k_nh, f_nh = method._k_nh, method._f_nh
        from pendulum.symbolic.method import _solve  # pivots on numbers: no spurious 1/sin(lean)

        return list(-_solve(k_nh[:, p:], k_nh[:, :p] * sm.Matrix(method.u[:p]) + f_nh))

    @staticmethod
    def _constraint_expressions(method):
        if hasattr(method, "dependent_speeds"):
            return list(method.velocity_constraints)
        return list(method._k_nh * method.u + method._f_nh)

    @staticmethod
    def _check_constants(constants, needed):
        by_name = {str(s): s for s in needed}
        values = {}
        for key, value in dict(constants).items():
            symbol = by_name.get(key) if isinstance(key, str) else key
            if symbol not in needed:
                raise ValueError(f"constants: {key} is not a constant of the equations "
                                 f"(they have {', '.join(sorted(by_name)) or 'none'})")
            low = 0 if (symbol.is_positive or symbol.is_nonnegative) else None
            values[symbol] = check_number(f"constants[{symbol}]", value, low=low, strict=bool(symbol.is_positive))
        missing = sorted(str(s) for s in needed - set(values))
        if missing:
            raise ValueError(f"constants: no value for {', '.join(missing)}")
        return values

    # -- evaluation ----------------------------------------------------------------------
    def _state(self, y, name="y"):
        return check_state(name, y, self.n_q + self.n_u, batch=False)

    def _input(self, r):
        if r is None:
            return np.zeros(self.n_inputs)
        r = np.asarray(r, dtype=float)
        r = r.reshape(1) if r.ndim == 0 else r  # one input may be given as a number
        if r.shape != (self.n_inputs,) or not np.all(np.isfinite(r)):
            raise ValueError(f"r (inputs {', '.join(map(str, self.inputs)) or 'none'}) must be {self.n_inputs} "
                             f"finite numbers, got {r.tolist()}")
        return r

    def _rhs(self, y, r):
        M, F, kin = self._eqs(y.tolist(), r.tolist(), self._pl)
        ud = np.linalg.solve(np.asarray(M, dtype=float), np.asarray(F, dtype=float).reshape(-1))
        return np.concatenate([np.asarray(kin, dtype=float).reshape(-1), ud])

    def rhs(self, t, y, r=None):
        """``dy/dt`` at state ``y`` with inputs ``r`` (default zero).

        Parameters
        ----------
        t : float
            Time [s] (the equations do not depend on it explicitly).
        y : array_like, shape (n_q + n_u,)
        r : array_like, shape (n_inputs,), optional

        Returns
        -------
        ndarray, shape (n_q + n_u,)
        """
        return self._rhs(self._state(y), self._input(r))

    def mass_matrix(self, y):
        """The mass matrix (KanesMethod's ``mass_matrix``) at ``y``, shape ``(n_u, n_u)``."""
        return np.asarray(self._eqs(self._state(y), np.zeros(self.n_inputs), self._p)[0], dtype=float)

    def dependent_speeds(self, y):
        """The dependent speeds the constraints give at the coordinates and independent speeds of ``y``."""
        y = self._state(y)
        if not self.n_dependent:
            return np.zeros(0)
        return np.asarray(self._dependent_fn(y, np.zeros(self.n_inputs), self._p), dtype=float).reshape(-1)

    def complete_state(self, q, u_ind):
        """The full state ``[q, u_ind, u_dependent]`` on the constraints.

        Parameters
        ----------
        q : array_like, shape (n_q,)
        u_ind : array_like, shape (n_u - n_dependent,)
        """
        q = check_state("q", q, self.n_q, batch=False)
        u_ind = check_state("u_ind", u_ind, self.n_independent, batch=False)
        y = np.concatenate([q, u_ind, np.zeros(self.n_dependent)])
        y[self.n_q + self.n_independent:] = self.dependent_speeds(y)
        return y

    def _along(self, fn, y, r):
        """``fn`` (a lambdified list) at a state ``y`` or along states ``y[:, t]``: shape ``(k,) + y.shape[1:]``."""
        y = np.asarray(y, dtype=float)
        if y.ndim not in (1, 2) or y.shape[0] != self.n_q + self.n_u:
            raise ValueError(f"y must have shape ({self.n_q + self.n_u},) or ({self.n_q + self.n_u}, T), "
                             f"got {y.shape}")
        values = fn(list(y), list(self._input(r)), self._p)
        return np.stack([np.broadcast_to(np.asarray(v, dtype=float), y.shape[1:]) for v in values])

    def constraint_residual(self, y):
        """The velocity constraints at ``y``: shape ``(n_dependent,)``, or ``(n_dependent, T)`` along ``y[:, t]``."""
        if not self.n_dependent:
            return np.zeros((0,) + np.shape(y)[1:])
        return self._along(self._constraint_fn, y, None)

    def output(self, name, y, r=None):
        """The output ``name`` at a state ``y`` (a float) or along states ``y[:, t]`` (shape ``(T,)``)."""
        check_choice("name", name, tuple(self._outputs))
        return self._along(self._outputs[name], y, r)[0]

    def _check_on_constraints(self, y, name):
        if self.n_dependent:
            gap = np.abs(self.constraint_residual(y)).max()
            if not gap <= CONSTRAINT_TOLERANCE * max(1.0, np.abs(y).max()):
                raise ValueError(f"{name} violates the velocity constraints by {gap:.3g}: build it with "
                                 "complete_state(q, u_ind)")

    # -- simulation -----------------------------------------------------------------------
    def simulate(self, y0, t_span, *, inputs=None, method=DEFAULT_METHOD, rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL,
                 t_eval=None, dense_output=False, max_step=math.inf, time_limit=DEFAULT_TIME_LIMIT):
        """Integrate from ``y0`` over ``t_span``, within a wall-clock budget.

        Parameters
        ----------
        y0 : array_like, shape (n_q + n_u,)
            On the velocity constraints (see :meth:`complete_state`).
        t_span : (float, float)
            Start and end time [s].
        inputs : array_like or callable, optional
            The inputs ``r``: constant numbers, or ``inputs(t, y)`` returning them
            (a feedback law); default zero.
        method, rtol, atol, t_eval, dense_output, max_step, time_limit
            As :func:`pendulum.simulate` takes them (DOP853, ``1e-10``, a 60 s budget).

        Returns
        -------
        scipy.integrate.OdeResult
            ``t``, ``y`` (shape ``(n_q + n_u, T)``) and the solver's counters.

        Raises
        ------
        ValueError
            A bad argument, or ``y0`` off the constraints.
        pendulum.IntegrationError
            The integrator failed, the state stopped being finite, or the time limit passed.
        """
        y0 = self._state(y0, "y0")
        self._check_on_constraints(y0, "y0")
        if callable(inputs):
            law = inputs

            def fun(t, y):
                try:
                    r = self._input(law(t, y))
                except ValueError as exc:
                    raise IntegrationError(f"inputs(t, y) at t = {t:.6g} s: {exc}") from None
                return self._rhs(y, r)
        else:
            r = self._input(inputs)

            def fun(t, y):
                return self._rhs(y, r)

        return integrate(fun, y0, t_span, method=method, rtol=rtol, atol=atol, t_eval=t_eval,
                         dense_output=dense_output, max_step=max_step, time_limit=time_limit)

    def plant(self, *, name="mechanism"):
        """The nonlinear system as a python-control system, states and inputs named.

        For ``control.input_output_response``, ``control.feedback`` and the like.
        The state is the full ``[q, u_ind, u_dependent]``; start it on the
        constraints (:meth:`complete_state`).

        Returns
        -------
        control.NonlinearIOSystem
            States :attr:`state_names`, inputs named after :attr:`inputs`, outputs the state.
        """
        import control

        def update(t, x, r, _params):
            return self._rhs(np.asarray(x, dtype=float), np.asarray(r, dtype=float).reshape(-1))

        states = list(self.state_names)
        return control.nlsys(update, None, states=states, inputs=[str(r) for r in self.inputs] or 0,
                             outputs=states, name=name)

    # -- linearization and LQR ------------------------------------------------------------
    def _jacobian_functions(self):
        """``d f_full/dy``, ``d(M a)/dy`` (``a`` held), ``d f_full/dr`` and ``d u_dep/dy``, lambdified once."""
        if self._jacobians is None:
            import sympy as sm
            ys, rs, ps = self._args
            e = self._exprs
            a = [sm.Dummy(f"a{i}") for i in range(self.n_u)]
            f_full = sm.Matrix.vstack(e["kin"], e["F"])
            Ma = e["M"] * sm.Matrix(a)
            blocks = [f_full.jacobian(ys), Ma.jacobian(ys),
                      f_full.jacobian(rs) if rs else sm.zeros(f_full.shape[0], 0),
                      e["dependent"].jacobian(ys) if self.n_dependent else sm.zeros(0, len(ys))]
            self._jacobians = sm.lambdify((ys, rs, ps, a), blocks, modules="numpy", cse=True)
        return self._jacobians

    def linearize(self, y_eq, r_eq=None):
        """``A, B`` of the motion linearized about ``y_eq`` (an equilibrium or a steady motion).

        With dependent speeds, the state is ``x = [q, u_ind]`` (the dependent speeds
        follow from it on the constraints): ``A = S (dy'/dy) T``, with ``T = dy/dx``
        from the solved constraints and ``S`` picking the rows of ``x``.
        ``dy'/dy = M_full^-1 (df_full/dy - d(M_full a)/dy)``, with ``a = y'`` at
        ``y_eq`` held fixed: numbers from the symbolic Jacobians.

        Parameters
        ----------
        y_eq : array_like, shape (n_q + n_u,)
            On the constraints. A steady motion need not have ``y' = 0``: the
            cyclic coordinates (a wheel's angle, a heading) keep changing.
        r_eq : array_like, shape (n_inputs,), optional
            The inputs there (default zero).

        Returns
        -------
        A : ndarray, shape (n_q + n_u - n_dependent, n_q + n_u - n_dependent)
        B : ndarray, shape (n_q + n_u - n_dependent, n_inputs)
        """
        y = self._state(y_eq, "y_eq")
        self._check_on_constraints(y, "y_eq")
        r = self._input(r_eq)
        M, F, _ = self._eqs(y, r, self._p)
        M = np.asarray(M, dtype=float)
        a = np.linalg.solve(M, np.asarray(F, dtype=float).reshape(-1))
        Jf, JMa, Bf, Jdep = (np.asarray(b, dtype=float) for b in self._jacobian_functions()(y, r, self._p, a))
        n = self.n_q
        lhs = Jf.copy()
        lhs[n:] -= JMa
        A_full = np.vstack([lhs[:n], np.linalg.solve(M, lhs[n:])])
        B_full = np.vstack([Bf[:n], np.linalg.solve(M, Bf[n:])]) if self.n_inputs else np.zeros((len(y), 0))
        if not self.n_dependent:
            return A_full, B_full
        keep = n + self.n_independent
        T = np.vstack([np.eye(keep), Jdep[:, :keep]])
        return A_full[:keep] @ T, B_full[:keep]

    def lqr(self, y_eq, r_eq=None, *, Q=None, R=None, states=None):
        """The LQR gain about ``y_eq`` through ``control.lqr``: ``K, S, E``.

        Parameters
        ----------
        y_eq, r_eq
            As :meth:`linearize` takes them.
        Q, R : array_like, optional
            Weights (default identities of the right sizes).
        states : sequence of int, optional
            Indices into the linearized state (``[q, u_ind]``) to control, leaving
            out the coordinates the dynamics do not depend on (a position on the
            floor, a heading); default all.

        Returns
        -------
        K : ndarray, shape (n_inputs, len(states))
            ``r = r_eq - K (x - x_eq)``.
        S : ndarray
            The Riccati solution.
        E : ndarray
            The closed-loop eigenvalues.
        """
        import control

        if not self.n_inputs:
            raise ValueError("lqr needs inputs: the model was built with inputs=()")
        A, B = self.linearize(y_eq, r_eq)
        if states is not None:
            idx = np.asarray(states)
            if idx.ndim != 1 or idx.size == 0 or not np.issubdtype(idx.dtype, np.integer) \
                    or idx.min() < 0 or idx.max() >= A.shape[0] or len(set(idx.tolist())) != idx.size:
                raise ValueError(f"states must be distinct indices 0..{A.shape[0] - 1} into the linearized "
                                 f"state, got {states!r}")
            A, B = A[np.ix_(idx, idx)], B[idx]
        Q = np.eye(A.shape[0]) if Q is None else np.asarray(Q, dtype=float)
        R = np.eye(B.shape[1]) if R is None else np.asarray(R, dtype=float)
        if Q.shape != A.shape:
            raise ValueError(f"Q must be {A.shape[0]} x {A.shape[0]}, got shape {Q.shape}")
        if R.shape != (B.shape[1], B.shape[1]):
            raise ValueError(f"R must be {B.shape[1]} x {B.shape[1]}, got shape {R.shape}")
        K, S, E = control.lqr(A, B, Q, R, method="scipy")  # no slycot needed
        return np.asarray(K), np.asarray(S), np.asarray(E)

    @classmethod
    def of(cls, description, **values):
        """The numerical model of a mechanism's description, its constants' values given by name.

        Parameters
        ----------
        description : pendulum.symbolic.description.Description
            What a factory of ``pendulum/symbolic/`` returns (``furuta_pendulum()``, ``two_wheeled_robot()``,
            ``cart_chain(n)``, ``whipple()``): its ``method``, ``constants``, ``inputs`` and ``outputs``.
        **values : float
            A value for each of ``description.constants`` by name; ``description.defaults`` fill in the rest.

        Raises
        ------
        ValueError
            An unknown name, a constant without a value, a value out of its symbol's range.
        """
        return cls(description.method, description.values(**values), inputs=description.inputs,
                   outputs=dict(description.outputs))
