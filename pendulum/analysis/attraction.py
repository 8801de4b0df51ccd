"""Regions of attraction of the LQR-stabilised pendulum, from nonlinear simulations.

A grid of initial states is integrated as **one** batch by
:func:`pendulum.simulate` (``y0`` of shape ``(6, N)``): the generated
right-hand side is evaluated on all ``N`` states at once, so a 40 x 40 map costs
about as many NumPy calls as a single run. Each start is judged on its own
nonlinear trajectory, never on the linear model:

* it **fell** once a bar is more than ``fall_angle`` (default ``pi/2``, below
  the horizontal) from upright; it is then dropped from the batch at the end of
  the current chunk of time, so a runaway does not force tiny steps on the
  rest;
* it **converged** if at ``t_end`` every component of ``Y - Xd`` (m, rad, m/s,
  rad/s) is below ``tol``;
* otherwise it is **undecided** (still moving at ``t_end``: slow, or a limit
  cycle under saturation).

The batch's error control is the RMS over all ``6 N`` components, so one
member's local error may be up to ``sqrt(6 N)`` times the tolerance a single
run would allow (about 100 times for 1600 starts). A verdict needs far less
than a trajectory: :func:`basin` defaults to RK45 at ``rtol = atol = 1e-6``
(2-3 times cheaper than DOP853 with 20 ms output here), and notebook 06 and
``tests/test_attraction.py`` check starts near the edge of the region against
runs at the package's default ``1e-10``.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from pendulum.analysis.lqr import _check_K, _y_eq, feedback_force, feedback_loads
from pendulum.parameters import PAPER, check_finite_number
from pendulum.simulation import simulate

__all__ = ["STATE_NAMES", "with_mass_error", "Basin", "basin", "AttractionMap",
           "attraction_map", "plot_attraction"]

#: Names of the state's components, for :func:`attraction_map`'s axes.
STATE_NAMES = ("x", "gamma1", "gamma2", "xdot", "gamma1dot", "gamma2dot")


def with_mass_error(params, error):
    """The same parameters with the cart's and both bars' masses times ``1 + error``.

    Used for a design model that is wrong by ``error`` (``0.1`` is 10 % heavy).

    Parameters
    ----------
    params : Parameters
    error : float
        Relative mass error, ``> -1``.

    Returns
    -------
    Parameters
    """
    error = check_finite_number("error", error, low=-1, strict=True)
    f = 1.0 + error
    return params.replace(ma=params.ma * f, m1=params.m1 * f, m2=params.m2 * f)


@dataclass(frozen=True)
class Basin:
    """The fate of each start of a batch (arrays of shape ``(N,)``).

    Attributes
    ----------
    y0 : ndarray, shape (6, N)
    converged, fell : ndarray of bool
    t_fell : ndarray
        Time of the first sample with a bar past ``fall_angle`` (NaN if never).
    peak_force : ndarray
        Largest ``|Fk|`` over the samples [N] (NaN for fallen starts).
    max_tilt : ndarray
        Largest ``|gamma_i - pi|`` of either bar over the samples [rad] (for a
        fallen start, over the samples until it was dropped).
    final_error : ndarray
        ``max |Y(t_end) - Xd|`` (NaN for fallen starts).
    t_end, tol, fall_angle, limit : float
    nfev : int
        Right-hand-side evaluations (each on the whole active batch).
    seconds : float
        Wall-clock time of the integration.
    """

    y0: np.ndarray
    converged: np.ndarray
    fell: np.ndarray
    t_fell: np.ndarray
    peak_force: np.ndarray
    max_tilt: np.ndarray
    final_error: np.ndarray
    t_end: float
    tol: float
    fall_angle: float
    limit: float | None
    nfev: int
    seconds: float

    @property
    def undecided(self):
        """Neither converged nor fell by ``t_end``."""
        return ~(self.converged | self.fell)


def basin(y0, K, params=PAPER, *, y_eq=None, limit=None, t_end=20.0, tol=1e-2,
          fall_angle=math.pi / 2, chunk=(0.03, 2.0), force_dt=0.02, method="RK45",
          rtol=1e-6, atol=1e-6):
    """Integrate every start in ``y0`` under ``Fk = -K (Y - y_eq)`` and classify it.

    Parameters
    ----------
    y0 : array_like, shape (6, N)
        Initial states.
    K : array_like, shape (1, 6) or (6,)
        Feedback gain.
    params : Parameters, optional
        The plant simulated (may differ from the model ``K`` was designed for).
    y_eq : array_like, shape (6,), optional
        Target; default :data:`pendulum.UPRIGHT`.
    limit : float, optional
        Force saturation [N], ``> 0``; default none.
    t_end : float, optional
        Simulated time [s], ``> 0``.
    tol : float, optional
        Convergence tolerance on ``max |Y(t_end) - y_eq|``, ``> 0``.
    fall_angle : float, optional
        A bar farther than this from ``y_eq`` [rad] counts as fallen;
        ``0 < fall_angle <= pi``.
    chunk : (float, float), optional
        Shortest and longest piece [s] the batch is integrated in (rounded to
        whole sampling intervals); fallen starts are dropped between pieces.
        A piece in which nothing fell is followed by one twice as long (up to
        the longest), a piece with a fall by the shortest: a start that has
        fallen keeps spinning ever faster and would force small steps on the
        whole batch until it is dropped.
    force_dt : float, optional
        Sampling interval [s] for the peak force and the fall test, ``> 0``
        (adjusted so that a whole number of intervals fills ``t_end``).
    method : str, optional
        Integrator (see :func:`pendulum.simulate`).
    rtol, atol : float, optional
        Tolerances of the batch integration.

    Returns
    -------
    Basin
    """
    k = _check_K(K)
    yq = _y_eq(y_eq)
    y0 = np.asarray(y0, dtype=float)
    if y0.ndim != 2 or y0.shape[0] != 6 or y0.shape[1] < 1:
        raise ValueError(f"y0 must have shape (6, N) with N >= 1, got {y0.shape}")
    if not np.all(np.isfinite(y0)):
        raise ValueError("y0 must be finite")
    t_end = check_finite_number("t_end", t_end, low=0, strict=True)
    tol = check_finite_number("tol", tol, low=0, strict=True)
    fall_angle = check_finite_number("fall_angle", fall_angle, low=0, strict=True)
    if fall_angle > math.pi:
        raise ValueError(f"fall_angle must be in (0, pi], got {fall_angle!r}")
    try:
        short, longest = (float(c) for c in chunk)
    except (TypeError, ValueError):
        raise ValueError(f"chunk must be a pair (shortest, longest) of durations, got {chunk!r}") from None
    short = check_finite_number("chunk[0]", short, low=0, strict=True)
    longest = check_finite_number("chunk[1]", longest, low=0, strict=True)
    if longest < short:
        raise ValueError(f"chunk must have chunk[1] >= chunk[0], got {chunk!r}")
    force_dt = check_finite_number("force_dt", force_dt, low=0, strict=True)
    if limit is not None:
        limit = check_finite_number("limit", limit, low=0, strict=True)

    n = y0.shape[1]
    loads = feedback_loads(k, yq, limit)
    fell = np.zeros(n, dtype=bool)
    t_fell = np.full(n, np.nan)
    peak = np.abs(feedback_force(k, y0, yq, limit))
    max_tilt = np.maximum(np.abs(y0[1] - yq[1]), np.abs(y0[2] - yq[2]))
    state = y0.copy()
    active = np.arange(n)
    nfev = 0
    start = time.perf_counter()
    # Time runs on one global grid of samples, i * force_dt, and every piece
    # starts and ends on it: two runs that differ only in which starts fell
    # (hence in their pieces) still sample every trajectory at the same times.
    n_end = max(1, int(round(t_end / force_dt)))
    times = np.arange(n_end + 1) * (t_end / n_end)
    short_n = max(1, int(round(short / (t_end / n_end))))
    long_n = max(short_n, int(round(longest / (t_end / n_end))))
    i, step = 0, short_n
    while i < n_end and active.size:
        j = min(i + step, n_end)
        samples = times[i: j + 1]
        sol = simulate(state[:, active], (samples[0], samples[-1]), params, loads, method=method,
                       rtol=rtol, atol=atol, t_eval=samples)
        nfev += sol.nfev
        Y = sol.y  # (6, n_active, len(samples))
        F = np.abs(feedback_force(k, Y, yq, limit))
        tilt = np.maximum(np.abs(Y[1] - yq[1]), np.abs(Y[2] - yq[2]))
        max_tilt[active] = np.maximum(max_tilt[active], tilt.max(axis=1))
        down = tilt > fall_angle
        gone = down.any(axis=1)
        first = np.argmax(down, axis=1)
        peak[active] = np.maximum(peak[active], F.max(axis=1))
        idx = active[gone]
        fell[idx] = True
        t_fell[idx] = samples[first[gone]]
        state[:, active] = Y[:, :, -1]
        active = active[~gone]
        i = j
        step = short_n if gone.any() else min(2 * step, long_n)
    seconds = time.perf_counter() - start
    err = np.abs(state - yq[:, None]).max(axis=0)
    final_error = np.where(fell, np.nan, err)
    # A falling start's force spikes to thousands of newtons as the bars whip
    # round; that number says nothing about the controller, so it is dropped.
    peak = np.where(fell, np.nan, peak)
    converged = ~fell & (err < tol)
    return Basin(y0=y0, converged=converged, fell=fell, t_fell=t_fell, peak_force=peak,
                 max_tilt=max_tilt, final_error=final_error, t_end=t_end, tol=tol, fall_angle=fall_angle,
                 limit=limit, nfev=nfev, seconds=seconds)


@dataclass(frozen=True)
class AttractionMap:
    """A :class:`Basin` on a 2-D grid of initial offsets from ``y_eq``.

    Attributes
    ----------
    names : (str, str)
        The state components varied along the rows and the columns.
    rows, cols : ndarray
        The offsets from ``y_eq`` along each.
    basin : Basin
        Arrays of shape ``(N,)`` with ``N = len(rows) * len(cols)``, row-major.
    """

    names: tuple
    rows: np.ndarray
    cols: np.ndarray
    basin: Basin

    def grid(self, field):
        """A field of :attr:`basin` (``"converged"``, ``"peak_force"``, ...) as (rows, cols)."""
        value = getattr(self.basin, field)
        return np.asarray(value).reshape(self.rows.size, self.cols.size)

    @property
    def converged_fraction(self):
        return float(self.basin.converged.mean())


def attraction_map(K, rows, cols, names=("gamma1", "gamma2"), params=PAPER, *, y_eq=None,
                   base=None, **kwargs):
    """Which offsets ``(rows[i], cols[j])`` from ``y_eq`` the closed loop brings back.

    Parameters
    ----------
    K : array_like, shape (1, 6) or (6,)
    rows, cols : array_like, 1-D
        Offsets added to the components ``names[0]`` and ``names[1]``.
    names : (str, str), optional
        Components among :data:`STATE_NAMES`; default the two bar angles.
    params : Parameters, optional
        The plant simulated.
    y_eq : array_like, shape (6,), optional
        Target; default :data:`pendulum.UPRIGHT`.
    base : array_like, shape (6,), optional
        State the offsets are added to (default ``y_eq``).
    **kwargs
        Passed to :func:`basin` (``limit``, ``t_end``, ``tol``, ...).

    Returns
    -------
    AttractionMap
    """
    yq = _y_eq(y_eq)
    b = yq if base is None else _y_eq(base)
    names = tuple(names)
    if len(names) != 2 or any(nm not in STATE_NAMES for nm in names) or names[0] == names[1]:
        raise ValueError(f"names must be two different names among {STATE_NAMES}, got {names!r}")
    rows = np.asarray(rows, dtype=float)
    cols = np.asarray(cols, dtype=float)
    for label, v in (("rows", rows), ("cols", cols)):
        if v.ndim != 1 or v.size < 1 or not np.all(np.isfinite(v)):
            raise ValueError(f"{label} must be a non-empty 1-D array of finite offsets")
    R, C = np.meshgrid(rows, cols, indexing="ij")
    y0 = np.repeat(b[:, None], R.size, axis=1)
    y0[STATE_NAMES.index(names[0])] += R.ravel()
    y0[STATE_NAMES.index(names[1])] += C.ravel()
    return AttractionMap(names=names, rows=rows, cols=cols,
                         basin=basin(y0, K, params, y_eq=yq, **kwargs))


_LABELS = {"x": r"$x_0 - 1$ [m]", "gamma1": r"$\gamma_1(0) - \pi$ [rad]",
           "gamma2": r"$\gamma_2(0) - \pi$ [rad]", "xdot": r"$\dot x(0)$ [m/s]",
           "gamma1dot": r"$\dot\gamma_1(0)$ [rad/s]", "gamma2dot": r"$\dot\gamma_2(0)$ [rad/s]"}


def plot_attraction(amap, *, ax=None, title=None, vmax=None, colorbar=True):
    """Draw a map: peak force of each converged start in colour, fallen starts
    grey, undecided ones white with a dot.

    Parameters
    ----------
    amap : AttractionMap
    ax : Axes, optional
    title : str, optional
    vmax : float, optional
        Top of the force colour scale [N] (share it between maps compared).
    colorbar : bool, optional

    Returns
    -------
    Axes
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(4.2, 3.6))
    conv = amap.grid("converged")
    fell = amap.grid("fell")
    force = np.where(conv, amap.grid("peak_force"), np.nan)
    dr = (amap.rows[1] - amap.rows[0]) / 2 if amap.rows.size > 1 else 0.5
    dc = (amap.cols[1] - amap.cols[0]) / 2 if amap.cols.size > 1 else 0.5
    extent = (amap.cols[0] - dc, amap.cols[-1] + dc, amap.rows[0] - dr, amap.rows[-1] + dr)
    ax.imshow(np.where(fell, 1.0, np.nan), origin="lower", extent=extent, aspect="auto",
              cmap="Greys", vmin=0, vmax=2.5, interpolation="nearest")
    im = ax.imshow(force, origin="lower", extent=extent, aspect="auto", cmap="viridis",
                   vmin=0, vmax=vmax, interpolation="nearest")
    und = amap.grid("undecided")
    if und.any():
        i, j = np.nonzero(und)
        ax.plot(amap.cols[j], amap.rows[i], "r.", ms=3, label="undecided")
    ax.set_xlabel(_LABELS[amap.names[1]])
    ax.set_ylabel(_LABELS[amap.names[0]])
    if title:
        ax.set_title(title)
    if colorbar:
        ax.figure.colorbar(im, ax=ax, label=r"peak $|F_k|$ [N]")
    return ax
