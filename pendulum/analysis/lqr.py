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

The region of attraction of a gain is :mod:`pendulum.analysis.basins`.
"""
from __future__ import annotations

import numpy as np

from pendulum.checks import check_choice, check_gain, check_number, check_state
from pendulum.lqr_design import LQRResult, check_Q, check_plant, check_R, check_weights, lqr_design
from pendulum.model import linearize, state_names, upright
from pendulum.parameters import PAPER, Loads

__all__ = [
    "PAPER_K", "PAPER_K_SOURCE", "PAPER_XD", "Q_READINGS", "LQRResult", "weight_matrix", "lqr_gain",
    "lqr_design", "check_weights", "check_gain", "closed_loop_matrix", "closed_loop_poles", "feedback_force",
    "feedback_loads", "pbh_margins", "with_mass_error",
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
    A, B = linearize(y_eq, params, equilibrium=equilibrium)
    return _q_from_reading(reading, A, B)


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
    A, B = linearize(y_eq, params, inputs=inputs, equilibrium=equilibrium)
    R = check_R(R, B.shape[1])
    if Q is None or isinstance(Q, str):
        reading = "output" if Q is None else Q
        check_choice("Q", reading, tuple(sorted(Q_READINGS)))
        Q = _q_from_reading(reading, A, B)
    # Said with the linearisation state: a far-off y_eq is the usual cause of a failure.
    where = "upright" if y_eq is None else f"y_eq = {np.asarray(y_eq, dtype=float).tolist()}"
    return lqr_design(A, B, check_Q(Q, A.shape[0]), R, state_names=state_names(params.n),
                      where=f"the plant linearised at {where}")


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
    A, B = linearize(y_eq, params, equilibrium=equilibrium)
    return A - B @ check_gain(K, A.shape[0])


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
    k = check_gain(K)[0]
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
    k = check_gain(K)[0].copy()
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
    A, B = check_plant(A, B)
    n = A.shape[0]
    check_choice("modes", modes, ("unstable", "all"))
    lam = np.linalg.eigvals(A)
    if modes == "unstable":
        # A repeated zero eigenvalue (the cart's free translation) comes back
        # as +-1e-16: count it as not asymptotically stable.
        lam = lam[lam.real >= -1e-9 * max(1.0, np.abs(lam).max())]
    lam = lam[np.lexsort((lam.imag, -lam.real))]
    margins = np.array([np.linalg.svd(np.hstack([l * np.eye(n) - A, B]), compute_uv=False).min()
                        for l in lam])
    return lam, margins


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
