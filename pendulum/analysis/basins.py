"""The region of attraction of a feedback gain: which starts the closed loop brings back (notebook 06).

A grid of initial states is integrated as **one** batch by
:func:`pendulum.simulation.integrate_until` (``y0`` of shape ``(6, N)``): the
generated right-hand side is evaluated on all ``N`` states at once, so a 40 x 40
map costs about as many NumPy calls as a single run. Each start is judged on its
own nonlinear trajectory, never on the linear model (:func:`basin`):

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
``tests/analysis/test_lqr.py`` check starts near the edge of the region against
runs at the package's default ``1e-10``.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from pendulum.analysis.lqr import check_gain, feedback_force, feedback_loads
from pendulum.checks import check_names, check_number, check_state, real_array
from pendulum.model import model_of
from pendulum.parameters import PAPER
from pendulum.simulation import integrate_until

__all__ = ["Basin", "basin", "AttractionMap", "attraction_map"]


@dataclass(frozen=True)
class Basin:
    """The fate of each start of a batch (arrays of shape ``(N,)``).

    Attributes
    ----------
    y0 : ndarray, shape (2d, N)
    converged, fell : ndarray of bool
    t_fell : ndarray
        Time of the first sample with a bar past ``fall_angle`` (NaN if never).
    peak_force : ndarray
        Largest ``|Fk|`` over the samples [N] (NaN for fallen starts).
    max_tilt : ndarray
        Largest ``|gamma_i - pi|`` of any bar over the samples [rad] (for a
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


def _target(y_eq, params):
    """``y_eq`` checked, or the upright state of ``params``'s bars."""
    model = model_of(params)
    return model.upright() if y_eq is None else check_state("y_eq", y_eq, 2 * model.d, batch=False)


def basin(y0, K, params=PAPER, *, y_eq=None, limit=None, t_end=20.0, tol=1e-2,
          fall_angle=math.pi / 2, chunk=(0.03, 2.0), force_dt=0.02, method="RK45",
          rtol=1e-6, atol=1e-6):
    """Integrate every start in ``y0`` under ``Fk = -K (Y - y_eq)`` and classify it.

    Parameters
    ----------
    y0 : array_like, shape (2d, N)
        Initial states (``d = n + 1`` for ``params.n`` bars).
    K : array_like, shape (1, 2d) or (2d,)
        Feedback gain.
    params : Parameters, optional
        The plant simulated (may differ from the model ``K`` was designed for).
    y_eq : array_like, shape (2d,), optional
        Target; default :func:`pendulum.upright` (the cart at the origin; the paper's
        ``Xd`` is :data:`PAPER_XD`).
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
    yq = _target(y_eq, params)
    size, d = yq.size, yq.size // 2
    k = check_gain(K, size)
    y0 = check_state("y0", y0, size)
    if y0.ndim != 2 or y0.shape[1] < 1:
        raise ValueError(f"y0 must have shape ({size}, N) with N >= 1, got {y0.shape}")
    t_end = check_number("t_end", t_end, low=0, strict=True)
    tol = check_number("tol", tol, low=0, strict=True)
    fall_angle = check_number("fall_angle", fall_angle, low=0, strict=True)
    if fall_angle > math.pi:
        raise ValueError(f"fall_angle must be in (0, pi], got {fall_angle!r}")
    try:
        short, longest = (float(c) for c in chunk)
    except (TypeError, ValueError):
        raise ValueError(f"chunk must be a pair (shortest, longest) of durations, got {chunk!r}") from None
    short = check_number("chunk[0]", short, low=0, strict=True)
    longest = check_number("chunk[1]", longest, low=0, strict=True)
    if longest < short:
        raise ValueError(f"chunk must have chunk[1] >= chunk[0], got {chunk!r}")
    force_dt = check_number("force_dt", force_dt, low=0, strict=True)
    if limit is not None:
        limit = check_number("limit", limit, low=0, strict=True)

    n = y0.shape[1]
    loads = feedback_loads(k, yq, limit)
    fell = np.zeros(n, dtype=bool)
    t_fell = np.full(n, np.nan)
    peak = np.abs(feedback_force(k, y0, yq, limit))
    max_tilt = np.abs(y0[1:d] - yq[1:d, None]).max(axis=0)
    # Time runs on one global grid of samples, i * force_dt, and every piece
    # starts and ends on it: two runs that differ only in which starts fell
    # (hence in their pieces) still sample every trajectory at the same times.
    n_end = max(1, int(round(t_end / force_dt)))
    times = np.arange(n_end + 1) * (t_end / n_end)
    short_n = max(1, int(round(short / (t_end / n_end))))
    long_n = max(short_n, int(round(longest / (t_end / n_end))))
    # Doubling from the shortest piece to the longest; back to the shortest after a fall.
    pieces = [min(short_n * 2**e, long_n) for e in range((long_n // short_n).bit_length() + 1)]

    def judge(samples, Y, active):  # Y: (2d, n_active, len(samples))
        F = np.abs(feedback_force(k, Y, yq, limit))
        tilt = np.abs(Y[1:d] - yq[1:d, None, None]).max(axis=0)
        max_tilt[active] = np.maximum(max_tilt[active], tilt.max(axis=1))
        down = tilt > fall_angle
        gone = down.any(axis=1)
        first = np.argmax(down, axis=1)
        peak[active] = np.maximum(peak[active], F.max(axis=1))
        idx = active[gone]
        fell[idx] = True
        t_fell[idx] = samples[first[gone]]
        return gone

    start = time.perf_counter()
    run = integrate_until(y0, times, params, loads, stop=judge, pieces=pieces, method=method, rtol=rtol,
                          atol=atol)
    state, nfev = run.final, run.nfev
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
    K : array_like, shape (1, 2d) or (2d,)
    rows, cols : array_like, 1-D
        Offsets added to the components ``names[0]`` and ``names[1]``.
    names : (str, str), optional
        Components among :func:`pendulum.state_names` (``x, gamma1, ...``);
        default the first two bar angles.
    params : Parameters, optional
        The plant simulated.
    y_eq : array_like, shape (2d,), optional
        Target; default :func:`pendulum.upright` (the cart at the origin; the paper's
        ``Xd`` is :data:`PAPER_XD`).
    base : array_like, shape (2d,), optional
        State the offsets are added to (default ``y_eq``).
    **kwargs
        Passed to :func:`basin` (``limit``, ``t_end``, ``tol``, ...).

    Returns
    -------
    AttractionMap
    """
    yq = _target(y_eq, params)
    b = yq if base is None else check_state("base", base, yq.size, batch=False)
    allowed = model_of(params).state_names
    index = check_names("names", names, allowed)
    if len(index) != 2 or index[0] == index[1]:
        raise ValueError(f"names must be two different names among {allowed}, got {names!r}")
    names = tuple(names)
    rows, cols = (real_array(label, v, "finite offsets (a non-empty 1-D array)") for label, v in
                  (("rows", rows), ("cols", cols)))
    for label, v in (("rows", rows), ("cols", cols)):
        if v.ndim != 1 or v.size < 1 or not np.all(np.isfinite(v)):
            raise ValueError(f"{label} must be a non-empty 1-D array of finite offsets")
    R, C = np.meshgrid(rows, cols, indexing="ij")
    y0 = np.repeat(b[:, None], R.size, axis=1)
    y0[index[0]] += R.ravel()
    y0[index[1]] += C.ravel()
    return AttractionMap(names=names, rows=rows, cols=cols,
                         basin=basin(y0, K, params, y_eq=yq, **kwargs))
