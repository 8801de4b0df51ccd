"""LQR stabilisation of the double inverted pendulum (paper eq. 24, Figure 7) and the region it recovers.

The gain
--------
The paper linearises the cart and bars about the upright state
``Xd = [1, pi, pi, 0, 0, 0]``, designs an LQR with "``Q = C * C'`` (``C``
being the controllability matrix) and ``R = 1``", prints the gain

    K = [1  320.59  -347.43  4.05  6.75  -54.07]             (eq. 24)

and closes the loop with ``Fk = -K (Y - Xd)``. Read literally (``C`` the
controllability matrix) the recipe cannot give eq. 24: for this plant the cart
position does not enter the dynamics, so the Riccati equation's ``(x, x)``
entry forces ``|K_x| = sqrt(Q_xx / R)``, and ``Q_xx`` of ``C C'`` is about
2e6, not 1. Notebook 06 compares the readings in :data:`Q_READINGS`; the one
that fits is ``C`` = the *output* matrix of ``ss(A, B, eye(6), 0)``, i.e.
``Q = I``, which :func:`lqr_gain` uses by default (erratum ``eq24-lqr-gain``).

All gains here follow the package's conventions (state ``[x, gamma1, gamma2,
xdot, gamma1dot, gamma2dot]``, absolute angles, ``gamma = pi`` upright, ``Fk``
along +x), which are also the paper's: its printed ``K`` stabilises the
package's linearisation with ``u = -K dy``.

The region of attraction
------------------------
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
from typing import NamedTuple

import numpy as np

from pendulum.checks import check_choice, check_number, check_state, real_array
from pendulum.model import linearize, state_names, upright
from pendulum.parameters import PAPER, Loads, check_params
from pendulum.simulation import integrate_until

__all__ = [
    "PAPER_K", "PAPER_K_SOURCE", "PAPER_XD", "Q_READINGS", "LQRResult", "weight_matrix", "lqr_gain",
    "lqr_design", "check_weights", "closed_loop_matrix", "closed_loop_poles", "feedback_force",
    "feedback_loads", "pbh_margins", "STATE_NAMES", "with_mass_error", "Basin", "basin", "AttractionMap",
    "attraction_map", "plot_attraction",
]

#: The gain printed in the paper, eq. (24), for the state
#: ``[x, gamma1, gamma2, xdot, gamma1dot, gamma2dot]``.
PAPER_K = np.array([[1.0, 320.59, -347.43, 4.05, 6.75, -54.07]])
#: The paper's target ``Xd = [1, pi, pi, 0, 0, 0]``: both bars up, the cart at x = 1.
PAPER_XD = upright(2, x=1.0)
PAPER_K_SOURCE = ("Ekman, Martins, Hess, Spinola: Modeling of a double pendulum on a cart using "
                  "the Gibbs-Appell method and implementing LQR control, eq. (24)")

#: The readings of the paper's "Q = C * C'" that notebook 06 compares.
Q_READINGS = {
    "output": "C = eye(6), the output matrix of ss(A, B, eye(6), 0): Q = C C' = I",
    "positions": "C = [eye(3) 0], an output matrix measuring x, gamma1, gamma2: Q = C' C "
                 "(C C' would be 3 x 3)",
    "controllability": "C = ctrb(A, B) = [B AB ... A^5 B]: Q = C C' (the paper's words)",
    "controllability-transposed": "C = ctrb(A, B): Q = C' C",
}


class LQRResult(NamedTuple):
    """What :func:`lqr_gain` returns; unpacks like ``control.lqr``: ``K, S, E = lqr_gain(...)``."""

    #: Gain, shape ``(m, 2d)``: the inputs are ``u = -K (y - y_eq)``.
    K: np.ndarray
    #: Solution of the algebraic Riccati equation, shape ``(2d, 2d)``.
    S: np.ndarray
    #: Closed-loop eigenvalues, the eigenvalues of ``A - B K``.
    E: np.ndarray


def _y_eq(y_eq, params):
    """The state to linearise about: ``y_eq``, checked, or the upright state of ``params``'s bars."""
    n = check_params(params).n
    return check_state("y_eq", upright(n) if y_eq is None else y_eq, 2 * (n + 1), batch=False)


def _q_from_reading(reading, A, B):
    size = A.shape[0]
    if reading == "output":
        return np.eye(size)
    if reading == "positions":
        C = np.hstack([np.eye(size // 2), np.zeros((size // 2, size // 2))])
        return C.T @ C
    import control

    C = control.ctrb(A, B)
    return C @ C.T if reading == "controllability" else C.T @ C


def weight_matrix(reading="output", params=PAPER, y_eq=None, equilibrium="warn"):
    """The state weight ``Q`` for one reading of the paper's "``Q = C * C'``".

    Parameters
    ----------
    reading : str, optional
        A key of :data:`Q_READINGS`; default ``"output"`` (``Q = I``).
    params : Parameters, optional
        Plant used for the controllability matrix (and its size); default the paper's.
    y_eq : array_like, shape (2d,), optional
        Linearisation state; default :func:`pendulum.upright`.
    equilibrium : {"warn", "raise", "ignore"}, optional
        If ``y_eq`` is not an equilibrium of ``params`` (see :func:`pendulum.linearize`).

    Returns
    -------
    ndarray, shape (2d, 2d)
        Symmetric positive semi-definite ``Q``.
    """
    check_choice("reading", reading, tuple(sorted(Q_READINGS)))
    A, B = linearize(_y_eq(y_eq, params), params, equilibrium=equilibrium)
    return _q_from_reading(reading, A, B)


def _check_Q(Q, size):
    Q = real_array("Q", Q, f"real numbers (a ({size}, {size}) matrix)")
    if Q.shape != (size, size) or not np.all(np.isfinite(Q)):
        raise ValueError(f"Q must be a finite ({size}, {size}) matrix, got shape {Q.shape}")
    if not np.allclose(Q, Q.T, rtol=1e-12, atol=1e-12 * max(1.0, np.abs(Q).max())):
        raise ValueError("Q must be symmetric")
    if np.linalg.eigvalsh(Q).min() < -1e-12 * max(1.0, np.abs(Q).max()):
        raise ValueError("Q must be positive semi-definite (all eigenvalues >= 0)")
    return Q


def _check_R(R, m=1):
    if not isinstance(R, (np.ndarray, list, tuple)):  # one value: a number, or a TypeError naming R
        return check_number("R", R, low=0, strict=True) * np.eye(m)
    R = real_array("R", R, f"a real number > 0 or an ({m}, {m}) array")
    if R.shape != (m, m) or not np.all(np.isfinite(R)):
        raise ValueError(f"R must be a number > 0 or a finite ({m}, {m}) array (one row per input), got {R!r}")
    if not np.allclose(R, R.T) or np.linalg.eigvalsh((R + R.T) / 2).min() <= 0:
        raise ValueError("R must be symmetric positive definite")
    return R


def check_weights(Q, R, size, inputs=1):
    """``(Q, R)`` checked: ``Q`` a symmetric positive semi-definite ``(size, size)`` matrix,
    ``R`` a number ``> 0`` or a symmetric positive definite ``(inputs, inputs)`` matrix
    (returned as a matrix); each error names the argument."""
    return _check_Q(Q, size), _check_R(R, inputs)


def lqr_design(A, B, Q, R):
    """``control.lqr(A, B, Q, R)`` (SciPy's Riccati solver, no slycot) as an :class:`LQRResult`,
    with a ``ValueError`` if the problem has no stabilising solution."""
    import control

    try:
        K, S, E = control.lqr(A, B, Q, R, method="scipy")
    except (ValueError, np.linalg.LinAlgError) as exc:
        raise ValueError(f"no stabilising LQR solution for this Q, R and plant: {exc}") from None
    return LQRResult(np.asarray(K, dtype=float), np.asarray(S, dtype=float), np.asarray(E))


def lqr_gain(y_eq=None, params=PAPER, *, Q=None, R=1.0, inputs=("Fk",), equilibrium="warn"):
    """LQR design about ``y_eq``: ``K, S, E`` as ``control.lqr`` returns them.

    Minimises ``int (dy' Q dy + du' R du) dt`` for the linearised plant
    ``d(dy)/dt = A dy + B du`` (:func:`pendulum.linearize` with these
    ``inputs``), with ``control.lqr(..., method="scipy")`` (no slycot needed).
    The feedback is ``u = -K (y - y_eq)``.

    Parameters
    ----------
    y_eq : array_like, shape (2d,), optional
        Equilibrium to stabilise; default :func:`pendulum.upright` for
        ``params.n`` bars (the cart's position does not enter ``A`` or ``B``).
    params : Parameters, optional
        The design model; default the paper's Table 1.
    Q : None, str or array_like (2d, 2d), optional
        State weight. ``None``: the reading notebook 06 concludes the paper
        used (``"output"``, ``Q = I``); a string: a key of :data:`Q_READINGS`;
        or a symmetric positive semi-definite matrix.
    R : float or array_like (m, m), optional
        Weight of the inputs, ``> 0``; default 1 (the paper's).
    inputs : sequence of str, optional
        The actuated loads (default the cart force alone, as in the paper).
    equilibrium : {"warn", "raise", "ignore"}, optional
        If ``y_eq`` is not an equilibrium of ``params`` (a spring ``k1 > 0``
        at upright): warn (default), raise ``ValueError`` or accept it; the
        message says by how much (see :func:`pendulum.linearize`).

    Returns
    -------
    LQRResult
        ``(K, S, E)``: the gain ``K`` (shape ``(m, 2d)``), the Riccati
        solution ``S`` and the closed-loop eigenvalues ``E``.

    Raises
    ------
    ValueError
        On a bad ``Q``, ``R`` or ``y_eq``, or if the LQR has no stabilising
        solution.
    """
    y = _y_eq(y_eq, params)
    A, B = linearize(y, params, inputs=inputs, equilibrium=equilibrium)
    R = _check_R(R, B.shape[1])
    if Q is None or isinstance(Q, str):
        reading = "output" if Q is None else Q
        check_choice("Q", reading, tuple(sorted(Q_READINGS)))
        Q = _q_from_reading(reading, A, B)
    return lqr_design(A, B, _check_Q(Q, A.shape[0]), R)


def _check_K(K, size=None):
    """``K`` as a ``(1, 2d)`` array; ``size`` (``2d``) if known, else taken from ``K``."""
    K = real_array("K", K, "real gains (shape (1, 2d) or (2d,))")
    want = K.size if size is None else size
    if K.size != want or want % 2 or want < 4 or not np.all(np.isfinite(K)):
        raise ValueError(f"K must hold {want if size else '2(n+1)'} finite gains (shape (1, 2d) or (2d,)), "
                         f"got shape {K.shape}")
    return K.reshape(1, want)


def _target(y_eq, size):
    """``y_eq`` checked, or the upright state for a gain of ``size`` entries."""
    return check_state("y_eq", upright(size // 2 - 1) if y_eq is None else y_eq, size, batch=False)


def closed_loop_matrix(K, params=PAPER, y_eq=None, equilibrium="warn"):
    """``A - B K`` of the linearised closed loop (input ``Fk``).

    Parameters
    ----------
    K : array_like, shape (1, 2d) or (2d,)
    params : Parameters, optional
        The plant (which may differ from the model ``K`` was designed for).
    y_eq : array_like, shape (2d,), optional
        Default :func:`pendulum.upright`.
    equilibrium : {"warn", "raise", "ignore"}, optional
        If ``y_eq`` is not an equilibrium of ``params`` (see :func:`pendulum.linearize`).

    Returns
    -------
    ndarray, shape (2d, 2d)
    """
    A, B = linearize(_y_eq(y_eq, params), params, equilibrium=equilibrium)
    return A - B @ _check_K(K, A.shape[0])


def closed_loop_poles(K, params=PAPER, y_eq=None, equilibrium="warn"):
    """Eigenvalues of ``A - B K``, sorted by real part (most negative first).

    Parameters
    ----------
    K : array_like, shape (1, 2d) or (2d,)
    params : Parameters, optional
    y_eq : array_like, shape (2d,), optional
    equilibrium : {"warn", "raise", "ignore"}, optional
        As for :func:`closed_loop_matrix`.

    Returns
    -------
    ndarray of complex, shape (2d,)
    """
    p = np.linalg.eigvals(closed_loop_matrix(K, params, y_eq, equilibrium))
    return p[np.lexsort((p.imag, p.real))]


def feedback_force(K, y, y_eq=None, limit=None):
    """``Fk = -K (y - y_eq)``, optionally clipped to ``[-limit, limit]``.

    Parameters
    ----------
    K : array_like, shape (1, 2d) or (2d,)
    y : array_like, shape (2d,) or (2d, ...)
        One state, a batch ``(2d, N)``, a trajectory ``(2d, T)`` or a batch of
        trajectories ``(2d, N, T)``.
    y_eq : array_like, shape (2d,), optional
        Default :func:`pendulum.upright` (the cart at the origin; the paper's
        target is ``pendulum.upright(2, x=1.0)``). Angles are not wrapped: as
        in the paper, ``gamma = 3 pi`` is two turns away from ``pi``, not upright.
    limit : float, optional
        Actuator saturation [N], ``> 0``; default none.

    Returns
    -------
    float or ndarray of shape ``y.shape[1:]``
    """
    k = _check_K(K)[0]
    size = k.size
    yq = _target(y_eq, size)
    y = np.asarray(y, dtype=float)
    if y.shape[:1] != (size,):
        raise ValueError(f"y must have shape ({size},) or ({size}, ...), got {y.shape}")
    e = y - yq.reshape((size,) + (1,) * (y.ndim - 1))
    u = -np.tensordot(k, e, axes=(0, 0))
    if limit is not None:
        limit = check_number("limit", limit, low=0, strict=True)
        u = np.clip(u, -limit, limit)
    return float(u) if y.ndim == 1 else u


def feedback_loads(K, y_eq=None, limit=None):
    """:class:`~pendulum.Loads` with ``Fk = -K (Y - y_eq)`` (clipped at ``limit``).

    Works for one state and for a batch ``(2d, N)`` (:func:`pendulum.simulate`
    with a batch ``y0``).

    Parameters
    ----------
    K : array_like, shape (1, 2d) or (2d,)
    y_eq : array_like, shape (2d,), optional
        Default :func:`pendulum.upright` (the cart at the origin; the paper's
        ``Xd`` is ``pendulum.upright(2, x=1.0)``).
    limit : float, optional
        Actuator saturation [N], ``> 0``; default none.

    Returns
    -------
    Loads
    """
    k = _check_K(K)[0].copy()
    yq = _target(y_eq, k.size).copy()
    if limit is not None:
        limit = check_number("limit", limit, low=0, strict=True)
    col = yq[:, None]

    def Fk(t, y):
        if y.ndim == 1:
            u = -(k @ (y - yq))
        else:
            u = -(k @ (y - col))
        if limit is not None:
            u = np.clip(u, -limit, limit)
        return float(u) if y.ndim == 1 else u

    return Loads(Fk=Fk)


def pbh_margins(A, B, modes="unstable"):
    """Popov-Belevitch-Hautus test: ``sigma_min([lambda I - A, B])`` per eigenvalue.

    A mode ``lambda`` of ``A`` is uncontrollable exactly when the smallest
    singular value of ``[lambda I - A, B]`` is zero; its size says how far the
    pair is from losing that mode (a distance, unlike the yes/no rank of the
    controllability matrix).

    Parameters
    ----------
    A : array_like, shape (n, n)
    B : array_like, shape (n, m)
    modes : {"unstable", "all"}, optional
        Test the eigenvalues with ``Re >= 0`` (default) or all of them.

    Returns
    -------
    eigenvalues : ndarray of complex, shape (k,)
    margins : ndarray, shape (k,)
    """
    A = np.asarray(A, dtype=float)
    B = np.asarray(B, dtype=float)
    n = A.shape[0]
    if A.shape != (n, n) or B.ndim != 2 or B.shape[0] != n:
        raise ValueError(f"A must be square (n, n) and B (n, m), got {A.shape} and {B.shape}")
    if modes not in ("unstable", "all"):
        raise ValueError(f"modes must be 'unstable' or 'all', got {modes!r}")
    lam = np.linalg.eigvals(A)
    if modes == "unstable":
        # A repeated zero eigenvalue (the cart's free translation) comes back
        # as +-1e-16: count it as not asymptotically stable.
        lam = lam[lam.real >= -1e-9 * max(1.0, np.abs(lam).max())]
    lam = lam[np.lexsort((lam.imag, -lam.real))]
    margins = np.array([np.linalg.svd(np.hstack([l * np.eye(n) - A, B]), compute_uv=False).min()
                        for l in lam])
    return lam, margins


# -- Region of attraction -----------------------------------------------------

#: Names of the state's components, for :func:`attraction_map`'s axes.
#: The paper's state, in order (``pendulum.state_names(n)`` for ``n`` bars).
STATE_NAMES = tuple(state_names(2))


def with_mass_error(params, error):
    """The same parameters with the cart's and every bar's mass times ``1 + error``.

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
    error = check_number("error", error, low=-1, strict=True)
    f = 1.0 + error
    return params.replace(ma=params.ma * f, m=[mi * f for mi in params.m])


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
    yq = _y_eq(y_eq, params)
    size, d = yq.size, yq.size // 2
    k = _check_K(K, size)
    y0 = np.asarray(y0, dtype=float)
    if y0.ndim != 2 or y0.shape[0] != size or y0.shape[1] < 1:
        raise ValueError(f"y0 must have shape ({size}, N) with N >= 1, got {y0.shape}")
    if not np.all(np.isfinite(y0)):
        raise ValueError("y0 must be finite")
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
    yq = _y_eq(y_eq, params)
    b = yq if base is None else check_state("base", base, yq.size, batch=False)
    allowed = tuple(state_names(yq.size // 2 - 1))
    names = tuple(names)
    if len(names) != 2 or any(nm not in allowed for nm in names) or names[0] == names[1]:
        raise ValueError(f"names must be two different names among {allowed}, got {names!r}")
    rows = np.asarray(rows, dtype=float)
    cols = np.asarray(cols, dtype=float)
    for label, v in (("rows", rows), ("cols", cols)):
        if v.ndim != 1 or v.size < 1 or not np.all(np.isfinite(v)):
            raise ValueError(f"{label} must be a non-empty 1-D array of finite offsets")
    R, C = np.meshgrid(rows, cols, indexing="ij")
    y0 = np.repeat(b[:, None], R.size, axis=1)
    y0[allowed.index(names[0])] += R.ravel()
    y0[allowed.index(names[1])] += C.ravel()
    return AttractionMap(names=names, rows=rows, cols=cols,
                         basin=basin(y0, K, params, y_eq=yq, **kwargs))


_LABELS = {"x": r"$x(0) - x_d$ [m]", "gamma1": r"$\gamma_1(0) - \pi$ [rad]",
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
