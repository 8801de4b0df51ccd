"""Swing-up from hanging to upright with the cart force alone, for any number of bars (notebook 08).

Graichen, Treuer and Zeitz (*Swing-up of the double pendulum on a cart by
feedforward and feedback control with experimental validation*, Automatica 43,
2007) split the task in two; Glück, Eder and Kugi (2013) used the same
structure for the triple pendulum:

* **Feed-forward: a two-point boundary value problem.** With the cart's
  acceleration ``a = xddot`` as the input, the bar rows of ``M(q) qddot = f``
  give ``gamma_ddot`` (the *internal dynamics*,
  :func:`~pendulum.analysis.cart_input.internal_accelerations`) and the cart row
  ``Fk`` (:func:`~pendulum.analysis.cart_input.cart_force`). ``x(t)`` is a
  polynomial with ``x, xdot, xddot`` zero at both ends (:class:`CartPath`);
  ``2 n`` of its coefficients are free, so that the ``2 n`` internal states meet
  ``4 n`` boundary conditions (hanging at rest at ``t = 0``, upright at rest at
  ``t = duration``): :func:`solve_internal_bvp`, by :func:`scipy.integrate.solve_bvp`.
* **Feedback: time-varying LQR** along the nominal trajectory, the Riccati
  differential equation integrated backwards from the upright LQR's ``S``
  (:meth:`SwingUp.controller`), then the upright LQR of notebook 06.

The BVP needs a good initial guess: from a naive one ``solve_bvp`` diverges.
It comes cold from **direct collocation** (:func:`~pendulum.analysis.collocation.collocate`: Hermite-Simpson
defects on a grid, the minimum-``int Fk^2 dt`` plan by SciPy's ``least_squares``
with analytic Jacobians and a continuation in the effort's weight), which
converges from the naive guess; the BVP then polishes it into a solution of the
model's equations. With ``duration=None``, :func:`swing_up` searches for the
shortest duration on a grid whose plan fits the rail and the force limit, each
collocation started from the last one's solution. :mod:`pendulum.analysis.catch`
measures how often the controller catches perturbed plants.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from pendulum.analysis.cart_input import CartInput, CartPath, cart_force, internal_accelerations
from pendulum.analysis.collocation import Collocation, collocate, rescaled_guess
from pendulum.checks import check_integer, check_number
from pendulum.model import model_of
from pendulum.parameters import PAPER, Parameters
from pendulum.simulation import IntegrationError

__all__ = ["swing_up", "SwingUp", "CartPath", "collocate", "Collocation", "solve_internal_bvp",
           "BVPResult", "internal_accelerations", "cart_force", "tracking_q", "DEFAULT_RAIL",
           "DEFAULT_FORCE_LIMIT", "FEEDFORWARD_SHARE", "RAIL_SHARE", "TRACKING_Q", "MAX_BARS"]

#: The largest |x| allowed [m]: a 3 m track (plus the cart) for a 2 m tall pendulum.
DEFAULT_RAIL = 1.5
#: The largest |Fk| allowed [N]: a belt-driven cart's motor, twice the paper machine's weight.
DEFAULT_FORCE_LIMIT = 100.0
#: The share of the force limit the feed-forward may use; the rest is the feedback's,
#: for the model errors it must correct.
FEEDFORWARD_SHARE = 0.9
#: The share of the rail the plan may use, the rest kept for the feedback's excursions.
RAIL_SHARE = 0.95


def tracking_q(n):
    """The LQR state weight along the swing and upright (``R = 1``): positions 100, rates 10.

    Notebook 06's ``Q = I`` leaves the cart creeping back with a 3 s time constant
    (the two-bar poles -0.33 +- 0.30j): after a swing-up with masses 5 % off, the
    cart still moves at 1e-2 m/s 5 s later. Weighting positions 100 and rates 10
    moves that pair to -1.08 +- 0.84j (notebook 08 compares the two). From three bars on
    the cart's weight is 300: with 100 the triple's slowest pole is -0.92 +- 0.71j, and
    a plant with masses 5 % heavier still moves at 1.2e-3 m/s 5 s after the swing
    (300 moves it to -1.26 +- 0.87j).
    """
    n = check_integer("n (number of bars)", n, low=1)
    d = n + 1
    Q = np.diag([100.0] * d + [10.0] * d)
    if n >= 3:
        Q[0, 0] = 300.0
    return Q


#: :func:`tracking_q` for the paper's two bars.
TRACKING_Q = tracking_q(2)
TRACKING_Q.flags.writeable = False


def _time_constant(params):
    return math.sqrt(sum(params.l) / params.n / params.g)


#: The most bars :func:`swing_up` plans: the triple's cold plan takes 20-50 s here, and a four- or
#: five-bar default duration search ran past 30 s without a plan (issue 32).
MAX_BARS = 3


def _check_plannable(params):
    """Refuse, up front and naming ``params``, a model the swing-up cannot be planned for."""
    # The bar count first: model_of would derive a four-bar model before refusing it.
    if isinstance(params, Parameters) and params.n > MAX_BARS:
        raise ValueError(f"params has n = {params.n} bars; swing_up plans n = 1 to {MAX_BARS} (a four-bar "
                         f"duration search runs past 30 s without a plan; the triple's cold plan takes 20-50 s)")
    model = model_of(params)
    if not params.g > 0:
        raise ValueError(f"params.g must be > 0 for a swing-up, got g = {params.g:g}: without gravity there is "
                         f"no hanging or upright equilibrium to swing between")
    # The plan ends upright at rest with Fk = 0 (the path's end): that state must be an equilibrium.
    up = np.r_[0.0, [math.pi] * params.n, [0.0] * (params.n + 1)]
    accel = np.asarray(model.rhs(0.0, up, params), dtype=float)[params.n + 1:]
    if np.abs(accel).max() > 1e-9 * params.g / min(params.l):
        raise ValueError(f"params: the upright at rest (x = 0, every bar at pi) is not an equilibrium of this "
                         f"model (joint springs k = {list(params.k)} pull it back to the hanging rest angles), "
                         f"so no plan can end there at rest; swing_up needs k = 0")


def _frozen(a):
    a = np.array(a, dtype=float)
    a.flags.writeable = False
    return a


# --------------------------------------------------------------------------------------
# The boundary value problem


@dataclass(frozen=True)
class BVPResult:
    """Result of :func:`solve_internal_bvp`."""

    path: CartPath
    sol: object       # scipy's solve_bvp result (``sol.sol(t)``: the internal states)
    success: bool
    message: str
    nodes: int


def solve_internal_bvp(path, t_guess, z_guess, params=PAPER, *, free=None, tol=1e-4, max_nodes=20000, cart=None):
    """Graichen's BVP: the internal dynamics with ``free`` path coefficients unknown.

    Unknowns: ``z = [gamma, gamma_dot](t)`` (``2 n`` states) and the first
    ``free`` coefficients of ``path`` (the rest stay fixed; default ``2 n``, so
    that ``4 n`` boundary conditions fix them). Equations:
    ``z' = [gamma_dot, internal_accelerations(y, a(t; p))]``. Boundary conditions:
    ``z(0) = 0`` (hanging at rest), ``z(T) = [pi..., 0...]`` (upright at rest).

    Parameters
    ----------
    path : CartPath
        The cart path; its first ``free`` coefficients are the initial guess of
        the parameters.
    t_guess : array_like, shape (m,)
        Mesh, from 0 to ``path.duration``.
    z_guess : array_like, shape (2 n, m)
        Initial guess of the internal states on the mesh.
    cart : CartInput, optional
        The model of ``params`` with the cart's acceleration as input (built if not given).

    Returns
    -------
    BVPResult
    """
    from scipy.integrate import solve_bvp

    ci = CartInput(params) if cart is None else cart
    n = ci.n
    free = 2 * n if free is None else check_integer("free", free, low=0)
    coeffs = np.array(path.coefficients, dtype=float)
    fixed = coeffs.copy()
    fixed[:free] = 0.0
    base = CartPath(path.duration, tuple(fixed))
    end = np.r_[[math.pi] * n, [0.0] * n]

    def fun(t, z, p):
        b, bd, bdd = base.terms(t)
        x, xd, a = base.derivatives(t)
        y = np.vstack([x + p @ b[:free], z[:n], xd + p @ bd[:free], z[n:]])
        return np.vstack([z[n:], ci.solve(y, a + p @ bdd[:free])[0]])

    def bc(z0, z1, p):
        return np.concatenate([z0, z1 - end])

    sol = solve_bvp(fun, bc, np.asarray(t_guess, dtype=float), np.asarray(z_guess, dtype=float),
                    p=coeffs[:free], tol=tol, max_nodes=max_nodes)
    coeffs[:free] = sol.p
    return BVPResult(CartPath(path.duration, tuple(float(v) for v in coeffs)), sol,
                     bool(sol.success), str(sol.message), int(sol.x.size))


# --------------------------------------------------------------------------------------
# The plan and its controller


def weights_key(Q, R):
    """The key of a checked ``(Q, R)`` in :class:`SwingUp`'s cache of time-varying gains."""
    return (np.asarray(Q, dtype=float).tobytes(), np.asarray(R, dtype=float).tobytes())


@dataclass(frozen=True, eq=False)
class SwingUp:
    """A swing-up plan (from :func:`swing_up`, or :meth:`from_bvp`): the nominal trajectory and its controller.

    Built whole by :meth:`from_bvp`; what is derived (the sampled trajectory, the force, the end
    state) is computed once, on first use (``functools.cached_property``).

    Attributes
    ----------
    params : Parameters
        The model the plan was computed for.
    bvp : BVPResult
        The BVP's solution; ``bvp.path`` is the cart's path ``x(t)``, the planned input.
    rail, force_limit : float
        The largest ``|x|`` allowed [m], the largest ``|Fk|`` allowed [N].
    collocation : Collocation or None
        The initial guess the BVP was solved from (``None`` for a stored plan).
    tried : tuple of (float, str)
        The durations the search tried and what each gave (``"ok"`` or the limit it broke).
    samples : int
        Points of ``t``, ``y``, ``force``.
    cart : CartInput
        The model with the cart's acceleration as input, shared by everything the plan computes.
    default_gains : (ndarray, ndarray) or None
        ``(t, K)`` of :meth:`gains` for the default weights, if known (a stored plan's), else integrated
        when first asked for.
    t : ndarray, shape (N,)
        Times from 0 to ``duration`` [s] (read-only, as every array here).
    y : ndarray, shape (2d, N)
        The nominal state.
    force : ndarray, shape (N,)
        The feed-forward ``Fk`` [N].
    duration : float
        [s].
    y_final : ndarray, shape (2d,)
        The upright state the plan ends in.
    path : CartPath
    """

    params: Parameters
    bvp: BVPResult
    rail: float
    force_limit: float
    collocation: Collocation = None
    tried: tuple = ()
    samples: int = 501
    cart: CartInput = field(default=None, repr=False)
    default_gains: tuple = field(default=None, repr=False)
    _designs: dict = field(default_factory=dict, init=False, repr=False)

    @classmethod
    def from_bvp(cls, params, bvp, *, rail, force_limit, collocation=None, tried=(), samples=501, cart=None,
                 default_gains=None):
        """The plan of a converged :class:`BVPResult` of ``params``, built whole.

        Parameters
        ----------
        params : Parameters
        bvp : BVPResult
        rail, force_limit : float
            [m], [N], ``> 0``.
        collocation : Collocation, optional
        tried : sequence of (float, str), optional
        samples : int
            ``>= 2``.
        cart : CartInput, optional
            Of ``params`` (built if not given).
        default_gains : (array_like, array_like), optional
            ``(t, K)`` for the default weights (a stored plan's); checked against the plan's size.
        """
        if not isinstance(bvp, BVPResult):
            raise TypeError(f"bvp must be a BVPResult, got {type(bvp).__name__}")
        cart = CartInput(params) if cart is None else cart
        if default_gains is not None:
            tg, K = (_frozen(v) for v in default_gains)
            s = 2 * params.n + 2
            if tg.ndim != 1 or K.shape != (tg.size, s):
                raise ValueError(f"default_gains must be (t, K) with K of shape (len(t), {s}), got {K.shape}")
            default_gains = (tg, K)
        return cls(params, bvp, check_number("rail", rail, low=0, strict=True),
                   check_number("force_limit", force_limit, low=0, strict=True), collocation,
                   tuple((float(T), str(v)) for T, v in tried), check_integer("samples", samples, low=2), cart,
                   default_gains)

    def __post_init__(self):
        # Checks only: the fields are what from_bvp (or the caller) gave, nothing is set here.
        if not isinstance(self.bvp, BVPResult):
            raise TypeError(f"bvp must be a BVPResult, got {type(self.bvp).__name__}")
        if not isinstance(self.cart, CartInput) or self.cart.params != self.params:
            raise TypeError("cart must be the CartInput of params; build a plan with SwingUp.from_bvp")

    @property
    def path(self):
        """The cart's path ``x(t)`` (:class:`CartPath`)."""
        return self.bvp.path

    @property
    def duration(self):
        """Time from hanging to upright [s]."""
        return self.bvp.path.duration

    @cached_property
    def y_final(self):
        n = self.params.n
        return _frozen(np.r_[0.0, [math.pi] * n, [0.0] * (n + 1)])

    @cached_property
    def t(self):
        return _frozen(np.linspace(0.0, self.duration, self.samples))

    @cached_property
    def y(self):
        return _frozen(self.state(self.t))

    @cached_property
    def force(self):
        return _frozen(self.feedforward(self.t))

    def _times(self, t):
        t = np.asarray(t, dtype=float)
        if not np.all(np.isfinite(t)):
            raise ValueError(f"t must be finite times [s], got {t!r}")
        return t

    def state(self, t):
        """The nominal state at times ``t`` (``(2d,)`` or ``(2d, N)``), from the BVP's solution.

        Outside ``[0, duration]`` the plan holds its end states: hanging at rest at
        ``x = 0`` before ``0``, :attr:`y_final` (upright at rest) after ``duration``.
        A time that is not finite is a ``ValueError``.
        """
        t = self._times(t)
        n = self.params.n
        inside = np.clip(t, 0.0, self.duration)
        x, xd, _ = self.path.derivatives(inside)
        z = self.bvp.sol.sol(inside)
        y = np.concatenate([np.asarray(x)[None], z[:n], np.asarray(xd)[None], z[n:]])
        y = np.where(t < 0.0, 0.0, y)
        return np.where(t > self.duration, self.y_final.reshape((-1,) + (1,) * t.ndim), y)

    def feedforward(self, t):
        """The feed-forward force ``Fk(t)`` [N] (array of the shape of ``np.atleast_1d(t)``).

        Zero outside ``[0, duration]``, where the plan holds its end states at rest
        (:meth:`state`); a time that is not finite is a ``ValueError``.
        """
        t = np.atleast_1d(self._times(t))
        _, _, a = self.path.derivatives(t)
        F = self.cart.solve(self.state(t), a)[1]
        return np.where((t < 0.0) | (t > self.duration), 0.0, F)

    def gains(self, Q=None, R=1.0):
        """Time-varying LQR gains along the plan: ``(t, K)`` with ``K`` of shape ``(N, 2d)``.

        ``-dS/dt = A'S + SA - S B R^-1 B' S + Q`` integrated backwards (LSODA) from
        ``S(duration)``, the upright LQR's Riccati solution (:func:`pendulum.lqr_gain`
        at ``y_final``, same ``Q`` and ``R``), so ``K(duration)`` is the upright LQR
        gain; ``A(t)``, ``B(t)``: the model linearised at the nominal state with the
        nominal force held. ``K = R^-1 B' S``. ``Q`` defaults to :func:`tracking_q`.
        """
        return self._design(Q, R)[:2]

    def _design(self, Q, R):
        from scipy.integrate import solve_ivp

        from pendulum.analysis.lqr import check_weights, lqr_gain

        s = self.y_final.size
        Q, R = check_weights(tracking_q(self.params.n) if Q is None else Q, R, s)
        key = weights_key(Q, R)
        if key in self._designs:
            return self._designs[key]
        K_up, S_up, _ = lqr_gain(self.y_final, self.params, Q=Q, R=R)
        if self.default_gains is not None and key == weights_key(*check_weights(tracking_q(self.params.n), 1.0, s)):
            out = (*self.default_gains, np.asarray(K_up, dtype=float).reshape(s))
            self._designs[key] = out
            return out
        Rinv = 1.0 / R[0, 0]
        T = self.duration
        ci = self.cart
        tg = np.linspace(0.0, T, int(round(T / 0.002)) + 1)
        Yg, Fg = self.state(tg), self.feedforward(tg)
        _, _, ag = self.path.derivatives(tg)
        Ag, bg = ci.force_held(Yg, np.vstack([ag, ci.solve(Yg, ag)[0]]), Fg)

        def AB(t):
            u = min(t / tg[1], tg.size - 1.000001)
            i = int(u)
            w = u - i
            return (1 - w) * Ag[i] + w * Ag[i + 1], ((1 - w) * bg[i] + w * bg[i + 1])[:, None]

        def riccati(t, v):
            S = v.reshape(s, s)
            A, B = AB(t)
            SB = S @ B
            dS = -(A.T @ S + S @ A - Rinv * SB @ SB.T + Q)
            return (0.5 * (dS + dS.T)).ravel()

        sol = solve_ivp(riccati, (T, 0.0), np.asarray(S_up, dtype=float).ravel(), method="LSODA",
                        rtol=1e-8, atol=1e-6, dense_output=True)
        if sol.status != 0 or not np.all(np.isfinite(sol.y)):
            raise IntegrationError(f"the Riccati equation failed: {sol.message}")
        S = sol.sol(tg).T.reshape(-1, s, s)
        K = Rinv * np.einsum("pi,pij->pj", bg, S)
        out = (_frozen(tg), _frozen(K), np.asarray(K_up, dtype=float).reshape(s))
        self._designs[key] = out
        return out

    def controller(self, Q=None, R=1.0, *, limit=True):
        """``(t, y) -> Fk``: feed-forward plus time-varying LQR up to ``duration``, then upright LQR.

        For ``0 <= t <= duration``: ``Fk = Fk_nom(t) - K(t) (y - y_nom(t))`` (the
        tables on a 2 ms grid, interpolated linearly); after:
        ``Fk = -K_up (y - y_final)``. With ``limit=True`` the output is clipped
        to ``+-force_limit`` (the actuator saturates). A time that is negative or
        not finite, or a state of the wrong length or not finite, is a ``ValueError``.
        """
        tg, K, K_up = self._design(Q, R)
        Y = self.state(tg)
        F = self.feedforward(tg)
        table = np.column_stack([F, Y.T, K]).tolist()
        dt = tg[1] - tg[0]
        last = len(table) - 1
        T = self.duration
        s = self.y_final.size
        yf = self.y_final.tolist()
        kup = K_up.tolist()
        lim = self.force_limit if limit else math.inf
        rows = range(s)

        def Fk(t, y):
            t = float(t)
            if not 0.0 <= t < math.inf:
                raise ValueError(f"t must be a finite time >= 0 [s], got {t!r}")
            v = y.tolist() if isinstance(y, np.ndarray) else list(y)
            if len(v) != s or not all(isinstance(e, (int, float)) for e in v):
                raise ValueError(f"y must be a state of {s} numbers, got {np.shape(y)}")
            if not math.isfinite(sum(v)):
                raise ValueError(f"y must be finite, got {v}")
            if t <= T:
                u = t / dt
                i = min(int(u), last - 1)
                w = u - i
                r0, r1 = table[i], table[i + 1]
                row = [(1 - w) * a + w * b for a, b in zip(r0, r1)]
                f = row[0] - sum(row[1 + s + j] * (v[j] - row[1 + j]) for j in rows)
            else:
                f = -sum(kup[j] * (v[j] - yf[j]) for j in rows)
            return max(-lim, min(lim, f))

        return Fk


def _attempt(cart, duration, guess, rail, force_limit, intervals, maxiter):
    """Collocation at ``duration``; ``(collocation, verdict)``, verdict ``"ok"``, ``"force"``,
    ``"rail"`` or ``"convergence"`` against the shares of the limits the plan may use."""
    col = collocate(cart.params, duration=duration, intervals=intervals, maxiter=maxiter, guess=guess, cart=cart)
    if not col.success:
        return col, "convergence"
    if np.abs(col.force).max() > FEEDFORWARD_SHARE * force_limit:
        return col, "force"
    if np.abs(col.path.derivatives(np.linspace(0, duration, 201))[0]).max() > RAIL_SHARE * rail:
        return col, "rail"
    return col, "ok"


def _needs(col):
    x = np.abs(col.path.derivatives(np.linspace(0, col.path.duration, 201))[0]).max()
    return f"|Fk| up to {np.abs(col.force).max():.1f} N and |x| up to {x:.2f} m"


def _limit_error(col, verdict, rail, force_limit, where):
    if verdict == "force":
        return ValueError(f"force_limit = {force_limit:g} N is too low for a swing-up {where}: the "
                          f"gentlest plan needs {_needs(col)} (the feed-forward may use "
                          f"{FEEDFORWARD_SHARE:.0%} of the limit, the rest is the feedback's)")
    if verdict == "rail":
        return ValueError(f"rail = {rail:g} m is too short for a swing-up {where}: the gentlest plan needs "
                          f"{_needs(col)} (the plan may use {RAIL_SHARE:.0%} of the rail)")
    return IntegrationError(f"the collocation did not converge {where} "
                            f"(largest defect {col.defect:.1e}, {col.iterations} evaluations)")


def swing_up(params=PAPER, *, duration=None, rail=DEFAULT_RAIL, force_limit=DEFAULT_FORCE_LIMIT,
             samples=501, intervals=None, maxiter=150):
    """Plan a swing-up from hanging at rest (``x = 0``) to upright at rest (``x = 0``), planned cold.

    The initial guess is the minimum-effort direct collocation (:func:`collocate`)
    from the naive guess; the nominal trajectory then solves Graichen's BVP
    (:func:`solve_internal_bvp`) from it. The feed-forward may use
    :data:`FEEDFORWARD_SHARE` of ``force_limit`` and the plan :data:`RAIL_SHARE`
    of the rail; the rest is left to the feedback.

    With ``duration=None`` the duration is searched on a grid of steps ``tau / 2``,
    ``tau = sqrt(mean(l) / g)`` from ``(2 + 3 n) tau`` (2.53 s for Table 1):
    shorter while the plan fits the limits, longer while it needs too much force,
    each collocation started from the last; the shortest duration on the grid
    whose plan fits is taken.

    Parameters
    ----------
    params : Parameters
        The model the plan is computed for: ``n`` from 1 to :data:`MAX_BARS`, ``g > 0``, and no
        joint springs (the upright at rest must be an equilibrium).
    duration : float, optional
        Time from hanging to upright [s], ``> 0``; default: searched.
    rail : float
        The largest ``|x|`` the cart may reach [m], ``> 0``.
    force_limit : float
        The largest ``|Fk|`` [N], ``> 0``.
    samples : int
        Points of the stored trajectory ``t``, ``y``, ``force``.
    intervals, maxiter : int, optional
        Grid and bound of the collocation's evaluations per stage.

    Returns
    -------
    SwingUp

    Raises
    ------
    ValueError
        On a bad argument, naming it (``params`` with more than :data:`MAX_BARS` bars, ``g <= 0``
        or joint springs, refused before any planning); if no plan fits ``rail`` or ``force_limit``
        (naming which, and what the gentlest plan tried needs).
    IntegrationError
        If the collocation or the BVP does not converge.
    """
    _check_plannable(params)
    if duration is not None:
        duration = check_number("duration", duration, low=0, strict=True)
    rail = check_number("rail", rail, low=0, strict=True)
    force_limit = check_number("force_limit", force_limit, low=0, strict=True)
    samples = check_integer("samples", samples, low=2)
    tried = []
    cart = CartInput(params)          # one per plan: the collocations, the BVP and the plan share it
    if duration is not None:
        col, verdict = _attempt(cart, duration, None, rail, force_limit, intervals, maxiter)
        tried.append((duration, verdict))
        if verdict != "ok":
            raise _limit_error(col, verdict, rail, force_limit, f"of duration {duration:g} s")
        good = [col]
    else:
        good = _search(cart, rail, force_limit, intervals, maxiter, tried)
    last = None
    for col in good:
        bvp = solve_internal_bvp(col.path, col.t, col.internal, params, cart=cart)
        if not bvp.success:
            last = IntegrationError(f"the boundary value problem did not converge at duration "
                                    f"{col.path.duration:g} s: {bvp.message}")
            continue
        T = col.path.duration
        plan = SwingUp.from_bvp(params, bvp, rail=rail, force_limit=force_limit, collocation=col, tried=tried,
                                samples=samples, cart=cart)
        y, F = plan.y, plan.force
        x_max, F_max = float(np.abs(y[0]).max()), float(np.abs(F).max())
        if x_max > rail:
            last = ValueError(f"rail = {rail:g} m is too short for the plan of duration {T:g} s: it needs "
                              f"|x| up to {x_max:.3f} m")
        elif F_max > force_limit:
            last = ValueError(f"force_limit = {force_limit:g} N is too low for the plan of duration {T:g} s: "
                              f"it needs |Fk| up to {F_max:.1f} N")
        else:
            return plan
    raise last


def _search(cart, rail, force_limit, intervals, maxiter, tried, steps=6):
    """Collocations that fit the limits, the shortest duration first (see :func:`swing_up`)."""
    tau = _time_constant(cart.params)
    T = (2 + 3 * cart.n) * tau
    col, verdict = _attempt(cart, T, None, rail, force_limit, intervals, maxiter)
    tried.append((T, verdict))
    if verdict == "convergence":
        raise _limit_error(col, verdict, rail, force_limit, f"at duration {T:.2f} s")
    good = [col] if verdict == "ok" else []
    direction = +1 if verdict == "force" else -1
    first = col
    for _ in range(steps):
        T_next = T + direction * tau / 2
        if T_next <= tau:
            break
        nxt, v = _attempt(cart, T_next, rescaled_guess(col, T_next), rail, force_limit, intervals, maxiter)
        tried.append((T_next, v))
        if v == "ok":
            good.insert(0, nxt) if direction < 0 else good.append(nxt)
            if direction > 0:
                break
        elif good or v != ("force" if direction > 0 else "rail"):
            break
        T, col = T_next, nxt
    if not good:
        raise _limit_error(first, verdict, rail, force_limit,
                           f"at durations {tried[0][0]:.2f} to {tried[-1][0]:.2f} s")
    return good
