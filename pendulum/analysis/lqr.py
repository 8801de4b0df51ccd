"""LQR stabilisation of the double inverted pendulum (paper eq. 24, Figure 7).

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
"""
from __future__ import annotations

import numpy as np

from pendulum.linearization import UPRIGHT, linearize
from pendulum.parameters import PAPER, Loads, check_choice, check_finite_number, check_state, real_array

__all__ = ["PAPER_K", "PAPER_K_SOURCE", "Q_READINGS", "weight_matrix", "lqr_gain",
           "closed_loop_matrix", "closed_loop_poles", "feedback_force", "feedback_loads",
           "pbh_margins"]

#: The gain printed in the paper, eq. (24), for the state
#: ``[x, gamma1, gamma2, xdot, gamma1dot, gamma2dot]``.
PAPER_K = np.array([[1.0, 320.59, -347.43, 4.05, 6.75, -54.07]])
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


def _y_eq(y_eq):
    return check_state("y_eq", UPRIGHT if y_eq is None else y_eq, 6, batch=False)


def _q_from_reading(reading, A, B):
    if reading == "output":
        return np.eye(6)
    if reading == "positions":
        C = np.hstack([np.eye(3), np.zeros((3, 3))])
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
        Plant used for the controllability matrix; default the paper's.
    y_eq : array_like, shape (6,), optional
        Linearisation state; default :data:`pendulum.UPRIGHT`.
    equilibrium : {"warn", "raise", "ignore"}, optional
        If ``y_eq`` is not an equilibrium of ``params`` (see :func:`pendulum.linearize`).

    Returns
    -------
    ndarray, shape (6, 6)
        Symmetric positive semi-definite ``Q``.
    """
    check_choice("reading", reading, tuple(sorted(Q_READINGS)))
    if reading in ("output", "positions"):
        return _q_from_reading(reading, None, None)
    A, B = linearize(params, _y_eq(y_eq), equilibrium=equilibrium)
    return _q_from_reading(reading, A, B)


def _check_Q(Q):
    Q = real_array("Q", Q, "real numbers (a (6, 6) matrix)")
    if Q.shape != (6, 6) or not np.all(np.isfinite(Q)):
        raise ValueError(f"Q must be a finite (6, 6) matrix, got shape {Q.shape}")
    if not np.allclose(Q, Q.T, rtol=1e-12, atol=1e-12 * max(1.0, np.abs(Q).max())):
        raise ValueError("Q must be symmetric")
    if np.linalg.eigvalsh(Q).min() < -1e-12 * max(1.0, np.abs(Q).max()):
        raise ValueError("Q must be positive semi-definite (all eigenvalues >= 0)")
    return Q


def _check_R(R):
    if not isinstance(R, (np.ndarray, list, tuple)):  # one value: a number, or a TypeError naming R
        return np.array([[check_finite_number("R", R, low=0, strict=True)]])
    R = real_array("R", R, "a real number > 0 (or a (1, 1) array)")
    if R.shape != (1, 1) or not np.isfinite(R[0, 0]) or not R[0, 0] > 0:
        raise ValueError(f"R must be a number > 0 or a (1, 1) array holding one, got {R!r}")
    return R


def lqr_gain(params=PAPER, Q=None, R=1.0, y_eq=None, equilibrium="warn"):
    """LQR gain ``K`` for ``Fk = -K (Y - y_eq)``, from the linearisation at ``y_eq``.

    Minimises ``int (dy' Q dy + R Fk^2) dt`` for the linearised plant
    ``d(dy)/dt = A dy + B Fk`` (:func:`pendulum.linearize`, input ``Fk`` only),
    with ``control.lqr(..., method="scipy")`` (no slycot needed).

    Parameters
    ----------
    params : Parameters, optional
        The design model; default the paper's Table 1.
    Q : None, str or array_like (6, 6), optional
        State weight. ``None``: the reading notebook 06 concludes the paper
        used (``"output"``, ``Q = I``); a string: a key of :data:`Q_READINGS`;
        or a symmetric positive semi-definite matrix.
    R : float, optional
        Weight of the force, ``> 0``; default 1 (the paper's).
    y_eq : array_like, shape (6,), optional
        Equilibrium to stabilise; default :data:`pendulum.UPRIGHT`.
    equilibrium : {"warn", "raise", "ignore"}, optional
        If ``y_eq`` is not an equilibrium of ``params`` (a spring ``k1 > 0``
        at upright): warn (default), raise ``ValueError`` or accept it; the
        message says by how much (see :func:`pendulum.linearize`).

    Returns
    -------
    ndarray, shape (1, 6)

    Raises
    ------
    ValueError
        On a bad ``Q``, ``R`` or ``y_eq``, or if the LQR has no stabilising
        solution.
    """
    import control

    y = _y_eq(y_eq)
    R = _check_R(R)
    A, B = linearize(params, y, equilibrium=equilibrium)
    if Q is None or isinstance(Q, str):
        reading = "output" if Q is None else Q
        check_choice("Q", reading, tuple(sorted(Q_READINGS)))
        Q = _q_from_reading(reading, A, B)
    Q = _check_Q(Q)
    try:
        K, _, _ = control.lqr(A, B, Q, R, method="scipy")
    except (ValueError, np.linalg.LinAlgError) as exc:
        raise ValueError(f"no stabilising LQR solution for this Q, R and plant: {exc}") from None
    return np.asarray(K, dtype=float).reshape(1, 6)


def _check_K(K):
    K = real_array("K", K, "6 real gains (shape (1, 6) or (6,))")
    if K.size != 6 or not np.all(np.isfinite(K)):
        raise ValueError(f"K must hold 6 finite gains (shape (1, 6) or (6,)), got shape {K.shape}")
    return K.reshape(1, 6)


def closed_loop_matrix(K, params=PAPER, y_eq=None, equilibrium="warn"):
    """``A - B K`` of the linearised closed loop.

    Parameters
    ----------
    K : array_like, shape (1, 6) or (6,)
    params : Parameters, optional
        The plant (which may differ from the model ``K`` was designed for).
    y_eq : array_like, shape (6,), optional
    equilibrium : {"warn", "raise", "ignore"}, optional
        If ``y_eq`` is not an equilibrium of ``params`` (see :func:`pendulum.linearize`).

    Returns
    -------
    ndarray, shape (6, 6)
    """
    A, B = linearize(params, _y_eq(y_eq), equilibrium=equilibrium)
    return A - B @ _check_K(K)


def closed_loop_poles(K, params=PAPER, y_eq=None, equilibrium="warn"):
    """Eigenvalues of ``A - B K``, sorted by real part (most negative first).

    Parameters
    ----------
    K : array_like, shape (1, 6) or (6,)
    params : Parameters, optional
    y_eq : array_like, shape (6,), optional
    equilibrium : {"warn", "raise", "ignore"}, optional
        As for :func:`closed_loop_matrix`.

    Returns
    -------
    ndarray of complex, shape (6,)
    """
    p = np.linalg.eigvals(closed_loop_matrix(K, params, y_eq, equilibrium))
    return p[np.lexsort((p.imag, p.real))]


def feedback_force(K, y, y_eq=None, limit=None):
    """``Fk = -K (y - y_eq)``, optionally clipped to ``[-limit, limit]``.

    Parameters
    ----------
    K : array_like, shape (1, 6) or (6,)
    y : array_like, shape (6,) or (6, ...)
        One state, a batch ``(6, N)``, a trajectory ``(6, T)`` or a batch of
        trajectories ``(6, N, T)``.
    y_eq : array_like, shape (6,), optional
        Default :data:`pendulum.UPRIGHT`. Angles are not wrapped: as in the
        paper, ``gamma = 3 pi`` is two turns away from ``pi``, not upright.
    limit : float, optional
        Actuator saturation [N], ``> 0``; default none.

    Returns
    -------
    float or ndarray of shape ``y.shape[1:]``
    """
    k = _check_K(K)[0]
    yq = _y_eq(y_eq)
    y = np.asarray(y, dtype=float)
    if y.shape[:1] != (6,):
        raise ValueError(f"y must have shape (6,) or (6, ...), got {y.shape}")
    e = y - yq.reshape((6,) + (1,) * (y.ndim - 1))
    u = -np.tensordot(k, e, axes=(0, 0))
    if limit is not None:
        limit = check_finite_number("limit", limit, low=0, strict=True)
        u = np.clip(u, -limit, limit)
    return float(u) if y.ndim == 1 else u


def feedback_loads(K, y_eq=None, limit=None):
    """:class:`~pendulum.Loads` with ``Fk = -K (Y - y_eq)`` (clipped at ``limit``).

    Works for one state and for a batch ``(6, N)`` (:func:`pendulum.simulate`
    with a batch ``y0``).

    Parameters
    ----------
    K : array_like, shape (1, 6) or (6,)
    y_eq : array_like, shape (6,), optional
        Default :data:`pendulum.UPRIGHT` (the paper's ``Xd``).
    limit : float, optional
        Actuator saturation [N], ``> 0``; default none.

    Returns
    -------
    Loads
    """
    k = _check_K(K)[0].copy()
    yq = _y_eq(y_eq).copy()
    if limit is not None:
        limit = check_finite_number("limit", limit, low=0, strict=True)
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
