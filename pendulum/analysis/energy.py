"""Energy as a check on simulated motions: the balance ``E - E(0) = W - D``, and integrators' drift.

The energy balance
------------------
``E`` is the kinetic + gravitational + spring energy (:func:`pendulum.energy`),
``W(t)`` the work the applied loads have done since ``t = 0`` and ``D(t)`` the
energy the joint dampers have dissipated, both integrals of
:func:`pendulum.power` along the trajectory (:func:`energy_balance`):

    W(t) = int_0^t P_loads dt,    D(t) = int_0^t sum_i b_i (gidot - g(i-1)dot)^2 dt

(``g0dot = 0``: joint 1 turns relative to the cart), for any number of bars.

The integrals are taken by quadrature of the power on the solver's dense
output, not by adding ``W`` and ``D`` to the integrated state:

* the bookkeeping then *checks* a given solution (any result of
  :func:`pendulum.simulate` with ``dense_output=True``) instead of producing a
  different one: augmenting the state would change the step-size control
  (the integrals' errors count too) and need a second integration path;
* the power comes from expressions generated separately from the equations of
  motion (:meth:`pendulum.symbolic.mechanism.Mechanism.load_power`,
  :meth:`~pendulum.symbolic.mechanism.Mechanism.damper_power`), so the balance is a
  real test of the simulated trajectory, evaluated where it is known best;
* on each solver step the dense output is a smooth polynomial, so Gauss-Legendre
  quadrature with a few nodes per step is exact up to the interpolant's own
  error, which is of the order of the integrator's local tolerance.

``tests/analysis/test_energy.py`` compares the quadrature with the augmented-state
integration as the independent method.

The work-precision comparison
-----------------------------
Without dampers and loads the energy is a constant of motion, so how far
``E(t)`` wanders from ``E(0)`` measures the integrator's error without a
reference solution (which this motion, sensitive to its initial state, would make
unreliable anyway).
:func:`work_precision` runs each integrator setting on the same motion and
records that drift against the work: right-hand-side evaluations and wall time.
It is shown in notebook 03 and run with repetitions by
``benchmarks/work_precision.py``; :mod:`pendulum.simulation`'s default method
and tolerances were chosen from it.

The right-hand side is wrapped in a counter: ``solve_ivp``'s own ``nfev``
leaves out the evaluations that Radau and BDF spend on finite-difference
Jacobians, and those are real work.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from pendulum.checks import check_choice, check_integer, check_number, check_state, check_time_span
from pendulum.model import model_of
from pendulum.parameters import PAPER
from pendulum.simulation import METHODS, IntegrationError

__all__ = [
    "EnergyBalance", "energy_balance", "Setting", "WorkPrecisionRun", "DEFAULT_SETTINGS", "FREE_STATE",
    "work_precision", "runs_table",
]


@dataclass(frozen=True)
class EnergyBalance:
    """Energy terms at the solver's step times.

    Attributes
    ----------
    t : ndarray, shape (T,)
        The solver's step times (the ends of its steps, starting at ``t0``).
    E, T, V : ndarray, shape (T,)
        Total, kinetic and potential (gravity + springs) energy [J].
    work : ndarray, shape (T,)
        Work of the applied loads since ``t0`` [J].
    dissipated : ndarray, shape (T,)
        Energy dissipated by the dampers since ``t0`` [J], non-decreasing.
    """

    t: np.ndarray
    E: np.ndarray
    T: np.ndarray
    V: np.ndarray
    work: np.ndarray
    dissipated: np.ndarray

    @property
    def residual(self):
        """``E(t) - E(0) - (W(t) - D(t))`` [J]: zero for an exact solution."""
        return self.E - self.E[0] - (self.work - self.dissipated)

    @property
    def scale(self):
        """The largest of ``|E - E(0)|``, ``|W|``, ``D`` and the kinetic energy ``T``
        over the motion [J]: the size of the terms the residual is compared with
        (``T`` makes it meaningful for a conservative motion too, where the
        other three are zero or tiny)."""
        return float(max(np.abs(self.E - self.E[0]).max(), np.abs(self.work).max(),
                         self.dissipated.max(), self.T.max()))

    @property
    def relative_residual(self):
        """``max |residual| / scale`` (0 when nothing happens)."""
        s = self.scale
        return float(np.abs(self.residual).max() / s) if s > 0 else 0.0


def energy_balance(sol, params=PAPER, loads=None, *, nodes=8):
    """Energy, work of the loads and damper losses along a simulated motion.

    Parameters
    ----------
    sol : OdeResult
        From :func:`pendulum.simulate` with ``dense_output=True`` (one initial
        state, not a batch).
    params : Parameters
        The parameters ``sol`` was simulated with.
    loads : Loads or None
        The loads ``sol`` was simulated with.
    nodes : int, optional
        Gauss-Legendre nodes per solver step, ``1 <= nodes <= 30``.

    Returns
    -------
    EnergyBalance

    Raises
    ------
    ValueError
        If ``sol`` has no dense output or is a batch, or ``nodes`` is out of range.
    """
    dense = getattr(sol, "sol", None)
    if dense is None or not hasattr(dense, "ts"):
        raise ValueError("sol must come from pendulum.simulate(..., dense_output=True): "
                         "the work integrals are taken on the dense output")
    model = model_of(params)
    if dense(dense.ts[0]).shape != (2 * model.d,):
        raise ValueError(f"sol must be a single motion with a state of shape ({2 * model.d},), "
                         "not a batch")
    nodes = check_integer("nodes", nodes, low=1, high=30)

    ts = np.asarray(dense.ts, dtype=float)
    if ts[-1] < ts[0]:
        raise ValueError("sol must run forward in time")
    x, w = np.polynomial.legendre.leggauss(nodes)
    h = np.diff(ts)
    tq = (ts[:-1, None] + h[:, None] * (x[None, :] + 1) / 2).ravel()
    Yq = dense(tq)
    if loads is None or loads.is_constant:
        P_loads, P_damp = model.power(tq, Yq, params, loads)
    else:
        # Callable loads are written for one (t, y) at a time (a time-dependent
        # one may branch on t), so evaluate them node by node.
        P = np.array([model.power(ti, Yq[:, i], params, loads) for i, ti in enumerate(tq)])
        P_loads, P_damp = P[:, 0], P[:, 1]
    weights = (h[:, None] * w[None, :] / 2)
    step_work = (weights * np.broadcast_to(P_loads, tq.shape).reshape(h.size, nodes)).sum(axis=1)
    step_loss = (weights * np.broadcast_to(P_damp, tq.shape).reshape(h.size, nodes)).sum(axis=1)
    work = np.concatenate([[0.0], np.cumsum(step_work)])
    dissipated = np.concatenate([[0.0], np.cumsum(step_loss)])
    E, T, V = model.energy(dense(ts), params, parts=True)
    return EnergyBalance(ts, np.asarray(E), np.asarray(T), np.asarray(V), work, dissipated)


# -- Work-precision comparison ------------------------------------------------

#: The free motion compared: the paper's eq. (22) state (x = 1, both bars up)
#: with bar 1 tipped by 0.2 rad, released from rest. It falls through the whole
#: range of motion (a hard test, sensitive to the initial state); notebook 03
#: uses it for the damped case too.
FREE_STATE = (1.0, math.pi - 0.2, math.pi, 0.0, 0.0, 0.0)

@dataclass(frozen=True)
class Setting:
    """One integrator setting to compare.

    Parameters
    ----------
    method : str
        A ``solve_ivp`` method.
    rtol, atol : float
        Tolerances, ``> 0``.
    label : str, optional
        Name in tables and legends (default ``"method rtol"``).
    """

    method: str
    rtol: float
    atol: float
    label: str = ""

    def __post_init__(self):
        check_choice("Setting.method", self.method, METHODS)
        for name in ("rtol", "atol"):
            object.__setattr__(self, name, check_number(f"Setting.{name}", getattr(self, name),
                                                               low=0, strict=True))
        if not self.label:
            object.__setattr__(self, "label", f"{self.method} {self.rtol:.0e}")


@dataclass(frozen=True)
class WorkPrecisionRun:
    """The outcome of one setting.

    Attributes
    ----------
    setting : Setting
    nfev : int
        Right-hand-side evaluations, counted by a wrapper (including those of
        finite-difference Jacobians).
    steps : int
        Accepted steps.
    seconds : float
        Wall time of the integration, the best of the repetitions.
    drift : float
        ``max |E(t) - E(0)| / (E(0) - E_rest)`` over the solver's steps, where
        ``E_rest`` is the energy hanging at rest: the energy error as a
        fraction of the energy the motion has to spend.
    final_drift : float
        The same at the last step only.
    """

    setting: Setting
    nfev: int
    steps: int
    seconds: float
    drift: float
    final_drift: float


#: The comparison of notebook 03: SciPy's RK45 at its defaults (``rtol=1e-3``,
#: ``atol=1e-6``: the same Dormand-Prince pair and default tolerances as MATLAB's
#: ode45, which the paper names, but SciPy's error norm and first step differ,
#: so the run is *like* ode45's defaults, not the same), then each method at a
#: few tolerances.
DEFAULT_SETTINGS = (
    Setting("RK45", 1e-3, 1e-6, "RK45 SciPy defaults (like ode45's)"),
    Setting("RK45", 1e-6, 1e-9),
    Setting("RK45", 1e-9, 1e-12),
    Setting("DOP853", 1e-3, 1e-6),
    Setting("DOP853", 1e-6, 1e-9),
    Setting("DOP853", 1e-8, 1e-10),
    Setting("DOP853", 1e-10, 1e-10),
    Setting("DOP853", 1e-12, 1e-12),
    Setting("LSODA", 1e-3, 1e-6),
    Setting("LSODA", 1e-6, 1e-9),
    Setting("LSODA", 1e-9, 1e-12),
    # Radau is implicit and, in SciPy, Python around LAPACK: about a second
    # per setting here, so only loose tolerances (tighter ones are in the
    # benchmark script).
    Setting("Radau", 1e-3, 1e-6),
    Setting("Radau", 1e-4, 1e-7),
)


def _energy_scale(y0, params, model):
    rest = model.hanging()
    scale = float(model.energy(np.asarray(y0, float), params)) - float(model.energy(rest, params))
    if not scale > 0:
        raise ValueError("y0 must hold energy above rest (hanging still); the drift is measured "
                         f"relative to it, got E(y0) - E_rest = {scale!r} J")
    return scale


def work_precision(y0=FREE_STATE, t_span=(0.0, 20.0), params=PAPER, settings=DEFAULT_SETTINGS,
                   *, repeats=1):
    """Integrate the free motion with each setting; record work and energy drift.

    Parameters
    ----------
    y0 : array_like, shape (6,), optional
        Initial state (default :data:`FREE_STATE`); must hold energy above rest.
    t_span : (float, float), optional
        Default 20 s.
    params : Parameters, optional
        Must be conservative: ``b1 = b2 = 0`` (springs are allowed). Default the
        paper's Table 1.
    settings : sequence of Setting, optional
        Default :data:`DEFAULT_SETTINGS`.
    repeats : int, optional
        Integrations per setting; the wall time is the best of them, ``>= 1``.

    Returns
    -------
    list of WorkPrecisionRun
        In the order of ``settings``.
    """
    from scipy.integrate import solve_ivp

    model = model_of(params)
    if any(params.b):
        raise ValueError("params must be conservative for an energy-drift comparison: every damper "
                         f"b_i = 0 required, got b = {params.b}")
    y0 = check_state("y0", y0, 2 * model.d, batch=False)
    t0, t1 = check_time_span(t_span)
    repeats = check_integer("repeats", repeats, low=1)
    settings = list(settings)
    if not all(isinstance(s, Setting) for s in settings):
        raise ValueError("settings must be a sequence of Setting")
    E0 = float(model.energy(y0, params))
    scale = _energy_scale(y0, params, model)
    rhs = model.rhs_function(params)

    runs = []
    for s in settings:
        best = math.inf
        for _ in range(repeats):
            count = [0]

            def counted(t, y):
                count[0] += 1
                return rhs(t, y)

            start = time.perf_counter()
            sol = solve_ivp(counted, (t0, t1), y0, method=s.method, rtol=s.rtol, atol=s.atol)
            best = min(best, time.perf_counter() - start)
        if sol.status != 0:
            raise IntegrationError(f"{s.label} failed: {sol.message}")
        err = np.abs(model.energy(sol.y, params) - E0) / scale
        runs.append(WorkPrecisionRun(s, count[0], sol.t.size - 1, best, float(err.max()), float(err[-1])))
    return runs


def runs_table(runs, *, times=False):
    """A fixed-width text table of the runs (drift to two significant digits).

    Parameters
    ----------
    runs : sequence of WorkPrecisionRun
    times : bool, optional
        Include the wall time (print such a table in a cell whose output
        nbval ignores: it changes from run to run).

    Returns
    -------
    str
    """
    width = max(len(r.setting.label) for r in runs)
    head = f"{'setting':<{width}}  {'rhs evals':>9}  {'steps':>6}  {'max drift':>9}"
    head += "  {:>8}".format("time") if times else ""
    lines = [head, "-" * len(head)]
    for r in runs:
        line = f"{r.setting.label:<{width}}  {r.nfev:>9d}  {r.steps:>6d}  {r.drift:>9.1e}"
        if times:
            line += f"  {1e3 * r.seconds:>5.0f} ms"
        lines.append(line)
    return "\n".join(lines)
