"""Work-precision comparison of ``solve_ivp`` integrators on the free double pendulum.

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

from pendulum.model import numerical_model
from pendulum.parameters import PAPER, check_finite_number

__all__ = ["Setting", "Run", "DEFAULT_SETTINGS", "FREE_STATE", "work_precision",
           "runs_table", "plot_work_precision"]

#: The free motion compared: the paper's eq. (22) state (x = 1, both bars up)
#: with bar 1 tipped by 0.2 rad, released from rest. It falls through the whole
#: range of motion (a hard test, sensitive to the initial state); notebook 03
#: uses it for the damped case too.
FREE_STATE = (1.0, math.pi - 0.2, math.pi, 0.0, 0.0, 0.0)

_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")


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
        if self.method not in _METHODS:
            raise ValueError(f"Setting.method must be one of {_METHODS}, got {self.method!r}")
        for name in ("rtol", "atol"):
            object.__setattr__(self, name, check_finite_number(f"Setting.{name}", getattr(self, name),
                                                               low=0, strict=True))
        if not self.label:
            object.__setattr__(self, "label", f"{self.method} {self.rtol:.0e}")


@dataclass(frozen=True)
class Run:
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
    rest = np.zeros(2 * model.d)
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
    list of Run
        In the order of ``settings``.
    """
    from scipy.integrate import solve_ivp

    model = numerical_model(2)
    if params.b1 != 0 or params.b2 != 0:
        raise ValueError("params must be conservative for an energy-drift comparison: "
                         f"b1 = b2 = 0 required, got b1={params.b1}, b2={params.b2}")
    y0 = model._state(y0, "y0")
    if y0.ndim != 1:
        raise ValueError(f"y0 must have shape (6,), got {y0.shape}")
    t0, t1 = (check_finite_number(f"t_span[{i}]", v) for i, v in enumerate(t_span))
    if not t1 > t0:
        raise ValueError(f"t_span must have t_span[1] > t_span[0], got {t_span!r}")
    if isinstance(repeats, bool) or not isinstance(repeats, int) or repeats < 1:
        raise ValueError(f"repeats must be an integer >= 1, got {repeats!r}")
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
            raise RuntimeError(f"{s.label} failed: {sol.message}")
        err = np.abs(model.energy(sol.y, params) - E0) / scale
        runs.append(Run(s, count[0], sol.t.size - 1, best, float(err.max()), float(err[-1])))
    return runs


def runs_table(runs, *, times=False):
    """A fixed-width text table of the runs (drift to two significant digits).

    Parameters
    ----------
    runs : sequence of Run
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


def plot_work_precision(runs, *, highlight=None):
    """Energy drift against right-hand-side evaluations and against wall time.

    One line per method, through its tolerances; the default settings of
    :func:`pendulum.simulate` (or ``highlight``, a :class:`Setting`) ringed.

    Parameters
    ----------
    runs : sequence of Run
    highlight : Setting, optional

    Returns
    -------
    Figure
    """
    import matplotlib.pyplot as plt

    from pendulum.simulation import DEFAULT_ATOL, DEFAULT_METHOD, DEFAULT_RTOL

    if highlight is None:
        highlight = Setting(DEFAULT_METHOD, DEFAULT_RTOL, DEFAULT_ATOL)
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), sharey=True)
    methods = list(dict.fromkeys(r.setting.method for r in runs))
    floor = 1e-16
    for k, method in enumerate(methods):
        mine = [r for r in runs if r.setting.method == method]
        for ax, xs in zip(axes, ([r.nfev for r in mine], [r.seconds for r in mine])):
            ax.loglog(xs, [max(r.drift, floor) for r in mine], "o-", color=f"C{k}", label=method)
    for r in runs:
        s = r.setting
        if (s.method, s.rtol, s.atol) == (highlight.method, highlight.rtol, highlight.atol):
            for ax, xv in zip(axes, (r.nfev, r.seconds)):
                ax.loglog([xv], [max(r.drift, floor)], "o", ms=14, mfc="none", mec="k",
                          label="package default")
    axes[0].set_xlabel("right-hand-side evaluations")
    axes[1].set_xlabel("wall time [s]")
    axes[0].set_ylabel(r"max $|E(t) - E(0)|\,/\,(E(0) - E_{rest})$")
    from matplotlib.ticker import NullFormatter

    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
        ax.xaxis.set_minor_formatter(NullFormatter())  # minor labels collide on a short log axis
    axes[0].legend(fontsize="small")
    fig.tight_layout()
    return fig
