"""The numerical model of any mechanism derived by :class:`~pendulum.symbolic.GibbsAppellMethod`.

:class:`MultibodyModel` turns the method's symbolic ``mass_matrix``, ``forcing``
and kinematic equations into NumPy functions (``lambdify`` with common
subexpressions shared), and offers what :mod:`pendulum.model` offers for the
cart chain: the right-hand side, simulation with the same no-hang guarantees,
linearization about an equilibrium or a steady motion (numbers from the
symbolic Jacobian, with :func:`pendulum.linearize`'s warning off an equilibrium),
and an LQR gain by the design :func:`pendulum.lqr_gain` uses (:mod:`pendulum.lqr_design`).
States are KanesMethod's: ``q``, then the independent speeds, then the dependent ones.
``inputs`` always names the input symbols; their values, the input vector, are ``r``.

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
import warnings
from typing import Protocol, runtime_checkable

import numpy as np

from pendulum.checks import ArgumentTypeError, check_choice, check_number, check_state, real_array
from pendulum.lqr_design import caller_stacklevel, lqr_design
from pendulum.model import NotAnEquilibriumWarning
from pendulum.simulation import DEFAULT_ATOL, DEFAULT_METHOD, DEFAULT_RTOL, DEFAULT_TIME_LIMIT, IntegrationError, integrate

__all__ = ["MultibodyModel", "SymbolicMethod", "KanesAdapter"]

#: How far from the velocity constraints a state may be and still count as on them.
CONSTRAINT_TOLERANCE = 1e-9
#: A state is an equilibrium (or a steady motion) when the state change that would cancel its
#: rates is under this, in the state's own units: :func:`pendulum.linearize`'s rule.
EQUILIBRIUM_TOLERANCE = 1e-8


@runtime_checkable
class SymbolicMethod(Protocol):
    """What :class:`MultibodyModel` reads of a symbolic method, its equations formed.

    :class:`~pendulum.symbolic.GibbsAppellMethod` implements it; SymPy's ``KanesMethod`` is
    read through :class:`KanesAdapter`. The equations are ``mass_matrix u' = forcing`` (the
    dynamic rows for the independent speeds, then the differentiated velocity constraints) and
    ``q' = kindiffdict()[q']``.
    """

    q: object                     #: the coordinates (a column)
    u: object                     #: the speeds, independent then dependent (a column)
    u_dependent: object           #: the dependent speeds (a column, maybe empty)
    dependent_speeds: object      #: the dependent speeds in ``q`` and the independent speeds
    velocity_constraints: object  #: ``k_nh u + f_nh`` (zero along a motion)
    mass_matrix: object
    forcing: object

    def kindiffdict(self) -> dict:
        """``{q': its expression in the speeds}``."""


class KanesAdapter:
    """SymPy's ``KanesMethod`` seen as a :class:`SymbolicMethod`.

    The one place that reads ``KanesMethod``'s private ``_udep`` (the dependent speeds),
    ``_k_nh`` and ``_f_nh`` (its velocity constraints ``k_nh u + f_nh = 0``): SymPy offers
    no public name for them. The dependent speeds are solved from those rows by
    :func:`pendulum.symbolic.method.solve_linear`, which pivots on numbers (no spurious
    ``1/sin(lean)``).
    """

    def __init__(self, kane):
        import sympy as sm
        from pendulum.symbolic.method import solve_linear

        self._kane = kane
        self.q, self.u = kane.q, kane.u
        self.mass_matrix, self.forcing = kane.mass_matrix, kane.forcing
        self.u_dependent = sm.Matrix(list(kane._udep))
        p = len(kane.u) - len(self.u_dependent)
        k_nh, f_nh = kane._k_nh, kane._f_nh
        if self.u_dependent:
            self.dependent_speeds = -solve_linear(k_nh[:, p:], k_nh[:, :p] * sm.Matrix(kane.u[:p]) + f_nh)
            self.velocity_constraints = k_nh * kane.u + f_nh
        else:
            self.dependent_speeds = self.velocity_constraints = sm.zeros(0, 1)

    def kindiffdict(self):
        return self._kane.kindiffdict()


def _as_symbolic_method(method):
    import sympy.physics.mechanics as me

    if isinstance(method, me.KanesMethod):
        return KanesAdapter(method)
    if getattr(method, "route", True) is None:  # a GibbsAppellMethod not formed yet
        method.form_equations()
    if not isinstance(method, SymbolicMethod):
        raise ArgumentTypeError(f"method must be a GibbsAppellMethod or a KanesMethod with its equations formed "
                                f"(a SymbolicMethod), got {type(method).__name__}")
    return method


def _sequence(name, value, what):
    """``value`` as a list; a bare string or object (an expression, one symbol) is a ``TypeError``."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__") or (hasattr(value, "free_symbols")
                                                                             and not getattr(value, "is_Matrix", False)):
        raise ArgumentTypeError(f"{name} must be a sequence of {what} (a list, even of one), got {value!r}")
    return list(value)


def _null_directions(M):
    """``|v|`` entry by entry, largest over the null space of ``M`` (every direction of a zero matrix)."""
    _, s, vh = np.linalg.svd(M)
    null = np.abs(vh[s <= 1e-10 * max(1.0, s.max())]).max(axis=0, initial=0.0)
    return null if null.any() else np.abs(vh[-1])


def _mapping(name, value):
    from collections.abc import Mapping

    if not isinstance(value, Mapping):
        raise ArgumentTypeError(f"{name} must be a mapping (a dict of symbol or name -> value), got {value!r}")
    return dict(value)


class MultibodyModel:
    """Numbers for a mechanism's equations: right-hand side, simulation, linearization, LQR.

    Parameters
    ----------
    method : SymbolicMethod or sympy.physics.mechanics.KanesMethod
        A :class:`~pendulum.symbolic.GibbsAppellMethod` (one that has not run
        ``form_equations`` is formed here, by the ``"partial"`` route), anything
        else that implements :class:`SymbolicMethod`, or a ``KanesMethod`` with
        its equations formed (read through :class:`KanesAdapter`).
    constants : mapping
        A value for every constant symbol of the equations, keyed by the symbol
        or its name. A symbol declared ``positive`` must get a value ``> 0``, one
        declared ``nonnegative`` a value ``>= 0``.
    inputs : sequence of Symbol, dynamic symbol or str, optional
        The symbols given numbers at run time (forces, torques), or their names
        (as ``constants`` takes them), in the order of the input vector ``r``.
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
    TypeError
        A method that is not a :class:`SymbolicMethod`, ``constants`` or ``outputs``
        not a mapping, ``inputs`` not a sequence (one symbol must be a list of one),
        a value that is not a real number.
    ValueError
        A constant without a value, a name that is not a constant of the
        equations, a value out of its symbol's range or not finite, an input
        name that is no symbol of the equations, a mass matrix singular at every
        state (naming the speeds no inertia resists).
    """

    def __init__(self, method, constants, *, inputs=(), outputs=None):
        import sympy as sm
        import sympy.physics.mechanics as me

        method = _as_symbolic_method(method)
        t = me.dynamicsymbols._t
        q, u = list(method.q), list(method.u)
        u_dep = list(method.u_dependent)
        self.n_q, self.n_u, self.n_dependent = len(q), len(u), len(u_dep)
        self.n_independent = self.n_u - self.n_dependent
        self.state_names = tuple(str(s.func) for s in q + u)
        constants = _mapping("constants", constants)
        outputs = _mapping("outputs", {} if outputs is None else outputs)
        M, F = sm.Matrix(method.mass_matrix), sm.Matrix(method.forcing)
        self.inputs = self._check_inputs(_sequence("inputs", inputs, "symbols or their names"), M, F, q + u)
        self.n_inputs = len(self.inputs)

        ys = [sm.Dummy(name) for name in self.state_names]
        rs = [sm.Dummy(f"r{i}") for i in range(self.n_inputs)]
        plain = dict(zip(q + u, ys)) | dict(zip(self.inputs, rs))
        M, F = M.xreplace(plain), F.xreplace(plain)
        kin = sm.Matrix([method.kindiffdict()[qi.diff(t)] for qi in q]).xreplace(plain)
        stray = set().union(*(me.find_dynamicsymbols(e) for e in (M, F, kin)))
        if stray:
            raise ValueError(f"the equations hold {sorted(map(str, stray))}, which are neither coordinates, "
                             "speeds nor inputs: list them in inputs")
        if u_dep:
            dependent = sm.Matrix(method.dependent_speeds).xreplace(plain)
            constraint = sm.Matrix(method.velocity_constraints).xreplace(plain)
        else:
            dependent = constraint = sm.zeros(0, 1)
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
        self._check_mass_matrix()

    # -- construction --------------------------------------------------------------------
    @staticmethod
    def _check_inputs(inputs, M, F, states):
        """The input symbols: each a symbol or dynamic symbol of the equations, or its name."""
        import sympy as sm
        import sympy.physics.mechanics as me

        present = (M.free_symbols | F.free_symbols | me.find_dynamicsymbols(M) | me.find_dynamicsymbols(F))
        present -= set(states) | {me.dynamicsymbols._t}
        by_name = {(str(s.func) if isinstance(s, sm.Function) else str(s)): s for s in present}
        out = []
        for i, r in enumerate(inputs):
            if isinstance(r, str):
                if r not in by_name:
                    raise ValueError(f"inputs[{i}] = {r!r} is not a symbol of the equations (they have "
                                     f"{', '.join(sorted(by_name)) or 'none'})")
                r = by_name[r]
            elif not isinstance(r, (sm.Symbol, sm.Function)):
                raise ArgumentTypeError(f"inputs[{i}] must be a symbol, a dynamic symbol or its name, got {r!r}")
            if r in out:
                raise ValueError(f"inputs lists {r} twice")
            out.append(r)
        return tuple(out)

    @staticmethod
    def _check_constants(constants, needed):
        by_name = {str(s): s for s in needed}
        values = {}
        for key, value in constants.items():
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

    def _massless(self, M):
        """The speeds along the null vector of a singular mass matrix ``M``, as words."""
        null = _null_directions(M)
        return ", ".join(self.state_names[self.n_q + j] for j in np.flatnonzero(null > 0.1 * null.max()))

    def _check_mass_matrix(self):
        """A mass matrix singular at every state (a zero mass, a coordinate carried only by a massless
        point) is refused at construction, naming the speeds without inertia."""
        rng = np.random.default_rng(20)
        for _ in range(2):  # two generic states: singular at both is singular everywhere but by chance
            y = rng.uniform(0.3, 1.3, self.n_q + self.n_u).tolist()
            try:
                M = np.asarray(self._eqs(y, [0.0] * self.n_inputs, self._pl)[0], dtype=float)
            except (ZeroDivisionError, ValueError, OverflowError):
                return  # not evaluable at that state: rhs() says so where it happens
            if not np.all(np.isfinite(M)) or np.linalg.cond(M) < 1e12:
                return
        raise ValueError(f"the mass matrix is singular at every state: no inertia resists the speeds "
                         f"{self._massless(M)} (a zero mass or inertia in constants, or a coordinate "
                         "moved only by massless points)")

    # -- evaluation ----------------------------------------------------------------------
    def _state(self, y, name="y"):
        return check_state(name, y, self.n_q + self.n_u, batch=False)

    def _input(self, r, name="r"):
        if r is None:
            return np.zeros(self.n_inputs)
        what = f"{self.n_inputs} finite numbers (inputs {', '.join(map(str, self.inputs)) or 'none'})"
        r = real_array(name, r, what)
        r = r.reshape(1) if r.ndim == 0 else r  # one input may be given as a number
        if r.shape != (self.n_inputs,) or not np.all(np.isfinite(r)):
            raise ValueError(f"{name} must be {what}, got {r.tolist()}")
        return r

    def _solve(self, M, F, where):
        """``u' = M^-1 F``, or a ``ValueError`` naming the speeds a singular ``M`` does not resist."""
        try:
            return np.linalg.solve(M, np.asarray(F, dtype=float).reshape(-1))
        except np.linalg.LinAlgError:
            raise ValueError(f"the mass matrix is singular at {where}: no inertia resists the speeds "
                             f"{self._massless(M)} there") from None

    def _rhs(self, y, r):
        M, F, kin = self._eqs(y.tolist(), r.tolist(), self._pl)
        ud = self._solve(np.asarray(M, dtype=float), F, f"y = {y.tolist()}")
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

    def _states(self, y):
        """``y``, one state or states ``y[:, t]``, checked."""
        y = real_array("y", y, "states (real numbers)")
        if y.ndim not in (1, 2) or y.shape[0] != self.n_q + self.n_u:
            raise ValueError(f"y must have shape ({self.n_q + self.n_u},) or ({self.n_q + self.n_u}, T), "
                             f"got {y.shape}")
        if not np.all(np.isfinite(y)):
            raise ValueError(f"y must be finite, got {np.count_nonzero(~np.isfinite(y))} NaN or infinite entries")
        return y

    def _along(self, fn, y, r):
        """``fn`` (a lambdified list) at a state ``y`` or along states ``y[:, t]``: shape ``(k,) + y.shape[1:]``."""
        y = self._states(y)
        values = fn(list(y), list(self._input(r)), self._p)
        return np.stack([np.broadcast_to(np.asarray(v, dtype=float), y.shape[1:]) for v in values])

    def constraint_residual(self, y):
        """The velocity constraints at ``y``: shape ``(n_dependent,)``, or ``(n_dependent, T)`` along ``y[:, t]``."""
        if not self.n_dependent:
            return np.zeros((0,) + self._states(y).shape[1:])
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
    def simulate(self, y0, t_span, *, r=None, method=DEFAULT_METHOD, rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL,
                 t_eval=None, dense_output=False, max_step=math.inf, time_limit=DEFAULT_TIME_LIMIT):
        """Integrate from ``y0`` over ``t_span``, within a wall-clock budget.

        Parameters
        ----------
        y0 : array_like, shape (n_q + n_u,)
            On the velocity constraints (see :meth:`complete_state`).
        t_span : (float, float)
            Start and end time [s].
        r : array_like or callable, optional
            The input vector (the values of :attr:`inputs`, as :meth:`rhs` takes it):
            constant numbers, or ``r(t, y)`` returning them (a feedback law); default zero.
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
        if callable(r):
            law = r

            def fun(t, y):
                try:
                    value = self._input(law(t, y), "r(t, y)")
                except ValueError as exc:
                    raise IntegrationError(f"at t = {t:.6g} s: {exc}") from None
                return self._rhs(y, value)
        else:
            value = self._input(r)

            def fun(t, y):
                return self._rhs(y, value)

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

    def linearize(self, y_eq, r_eq=None, *, equilibrium="warn"):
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
        equilibrium : {"warn", "raise", "ignore"}, optional
            If ``y_eq`` is neither an equilibrium nor a steady motion (a speed's rate
            ``u'``, or the rate of a coordinate the equations depend on, is not zero):
            warn with :class:`pendulum.NotAnEquilibriumWarning` (default), raise
            ``ValueError`` or accept it, as :func:`pendulum.linearize` does.

        Returns
        -------
        A : ndarray, shape (n_q + n_u - n_dependent, n_q + n_u - n_dependent)
        B : ndarray, shape (n_q + n_u - n_dependent, n_inputs)
        """
        check_choice("equilibrium", equilibrium, ("warn", "raise", "ignore"))
        y = self._state(y_eq, "y_eq")
        self._check_on_constraints(y, "y_eq")
        r = self._input(r_eq, "r_eq")
        M, F, kin = self._eqs(y, r, self._p)
        M = np.asarray(M, dtype=float)
        a = self._solve(M, F, "y_eq")
        Jf, JMa, Bf, Jdep = (np.asarray(b, dtype=float) for b in self._jacobian_functions()(y, r, self._p, a))
        n = self.n_q
        lhs = Jf.copy()
        lhs[n:] -= JMa
        A_full = np.vstack([lhs[:n], np.linalg.solve(M, lhs[n:])])
        B_full = np.vstack([Bf[:n], np.linalg.solve(M, Bf[n:])]) if self.n_inputs else np.zeros((len(y), 0))
        if not (np.all(np.isfinite(A_full)) and np.all(np.isfinite(B_full))):
            raise ValueError("the linearization at y_eq is not finite: the model cannot be evaluated there")
        if equilibrium != "ignore":
            self._check_equilibrium(A_full, np.asarray(kin, dtype=float).reshape(-1), a, equilibrium)
        if not self.n_dependent:
            return A_full, B_full
        keep = n + self.n_independent
        T = np.vstack([np.eye(keep), Jdep[:, :keep]])
        return A_full[:keep] @ T, B_full[:keep]

    def _check_equilibrium(self, A_full, qdot, a, equilibrium):
        """Warn (or raise) if the rates that must vanish at an equilibrium or a steady motion do not.

        Those are every speed's rate ``u'``, and ``q'`` of each coordinate the equations depend
        on (a nonzero column of ``A``): a cyclic coordinate (a position on the floor, a wheel's
        angle) may keep changing. The offset is ``pendulum.linearize``'s: the least-squares
        state change ``|A^+ rates|`` that would cancel them, in the state's own units.
        """
        n = self.n_q
        cyclic = ~np.any(A_full[:, :n] != 0, axis=0)
        rates = np.concatenate([np.where(cyclic, 0.0, qdot), a])
        if not rates.any():
            return
        shift = np.linalg.lstsq(A_full, rates, rcond=None)[0]
        offset = float(np.abs(shift).max())
        # A rate no small change of the state cancels (the bar horizontal: its torque does not
        # change to first order) is outside A's range: no offset estimate, but no equilibrium either.
        unexplained = float(np.abs(A_full @ shift - rates).max())
        if offset > EQUILIBRIUM_TOLERANCE or unexplained > EQUILIBRIUM_TOLERANCE * max(1.0, np.abs(A_full).max()):
            k = int(np.argmax(np.abs(rates)))
            size = (f"as if the state were off by about {offset:.3g} (in its own units)"
                    if unexplained <= EQUILIBRIUM_TOLERANCE * max(1.0, np.abs(A_full).max())
                    else "and no small change of the state cancels it")
            message = (f"y_eq is neither an equilibrium nor a steady motion: the rate of {self.state_names[k]} is "
                       f"{rates[k]:.3g}, {size}; A and B describe motion near a moving state. Pass "
                       "equilibrium='ignore' if that is meant")
            if equilibrium == "raise":
                raise ValueError(message)
            warnings.warn(message, NotAnEquilibriumWarning, stacklevel=caller_stacklevel())

    def lqr(self, y_eq, r_eq=None, *, Q=None, R=1.0, states=None, equilibrium="warn"):
        """The LQR gain about ``y_eq``, by the design :func:`pendulum.lqr_gain` uses: ``K, S, E``.

        Parameters
        ----------
        y_eq, r_eq, equilibrium
            As :meth:`linearize` takes them.
        Q : array_like, optional
            State weight, symmetric positive semi-definite (default the identity).
        R : float or array_like, optional
            Input weight, a number ``> 0`` (times the identity; default 1) or a symmetric
            positive definite matrix.
        states : sequence of int, optional
            Indices into the linearized state (``[q, u_ind]``) to control, leaving
            out the coordinates the dynamics do not depend on (a position on the
            floor, a heading); default all.

        Returns
        -------
        pendulum.lqr_design.LQRResult
            ``(K, S, E)``: ``K`` of shape ``(n_inputs, len(states))`` with
            ``r = r_eq - K (x - x_eq)``, the Riccati solution ``S``, the closed-loop
            eigenvalues ``E``.

        Raises
        ------
        ValueError
            A bad ``Q``, ``R`` or ``states``, or no stabilizing solution (naming the mode
            that is not stabilizable or not detectable; a mode the inputs cannot move is
            usually a coordinate to leave out with ``states``).
        """
        if not self.n_inputs:
            raise ValueError("lqr needs inputs: the model was built with inputs=()")
        A, B = self.linearize(y_eq, r_eq, equilibrium=equilibrium)
        names = list(self.state_names[:A.shape[0]])
        if states is not None:
            idx = np.asarray(states)
            if idx.ndim != 1 or idx.size == 0 or not np.issubdtype(idx.dtype, np.integer) \
                    or idx.min() < 0 or idx.max() >= A.shape[0] or len(set(idx.tolist())) != idx.size:
                raise ValueError(f"states must be distinct indices 0..{A.shape[0] - 1} into the linearized "
                                 f"state, got {states!r}")
            A, B = A[np.ix_(idx, idx)], B[idx]
            names = [names[i] for i in idx]
        hint = f"y_eq = {np.asarray(y_eq, dtype=float).tolist()}"
        if states is None:
            hint += "; states=[...] leaves out the coordinates the dynamics do not depend on"
        return lqr_design(A, B, Q, R, state_names=names, where=hint)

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
