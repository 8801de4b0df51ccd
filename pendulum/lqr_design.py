"""The one LQR design every model shares: weights checked, the solution checked, a failure explained.

:func:`pendulum.lqr_gain` (the cart chain) and :meth:`pendulum.multibody.MultibodyModel.lqr` (any
mechanism) both linearize their plant and hand ``A, B, Q, R`` to :func:`lqr_design`, so the two
have the same defaults (``Q = I``, ``R = 1``), the same checks and the same answer,
an :class:`LQRResult` that unpacks like ``control.lqr``'s ``K, S, E``.

The checks:

* ``Q`` a finite symmetric positive semi-definite ``(n, n)`` matrix, ``R`` a number ``> 0`` or a
  finite symmetric positive definite ``(m, m)`` matrix (:func:`check_weights`), each error naming
  the argument;
* a plant that is not stabilizable, or a mode that ``Q`` leaves undetectable, ends in a
  ``ValueError`` naming the mode (its eigenvalue and the state it moves most) and which of the
  two it is, found by the Popov-Belevitch-Hautus test (:func:`pbh_test`) once the Riccati
  solver has failed or returned a loop that does not decay.

The Popov-Belevitch-Hautus test is asked only after the solver: its verdict needs a tolerance,
while a closed loop that keeps an eigenvalue at zero (the cart's position when ``Q_xx = 0``) is
unambiguous, and no design the solver gets right is refused by a threshold.

This module imports only :mod:`pendulum.checks` (and python-control when a design is made), so any
model layer can use it.
"""
from __future__ import annotations

import sys
from typing import NamedTuple

import numpy as np

from pendulum.checks import check_number, real_array

__all__ = ["LQRResult", "check_Q", "check_R", "check_weights", "check_plant", "lqr_design", "pbh_test", "caller_stacklevel"]

#: A closed-loop eigenvalue counts as decaying when ``Re < -STABLE_MARGIN * max(1, |E|)``:
#: far above the rounding of a zero eigenvalue the solver leaves (2e-16), far below any
#: decay rate worth designing for.
STABLE_MARGIN = 1e-9
#: A Popov-Belevitch-Hautus margin under this (relative to the plant's size) names the mode
#: as uncontrollable or unobserved in the explanation of a failed design.
PBH_TOLERANCE = 1e-7


class LQRResult(NamedTuple):
    """What an LQR design returns; unpacks like ``control.lqr``: ``K, S, E = lqr_gain(...)``."""

    #: Gain, shape ``(m, n)``: the inputs are ``u = -K (x - x_eq)``.
    K: np.ndarray
    #: Solution of the algebraic Riccati equation, shape ``(n, n)``.
    S: np.ndarray
    #: Closed-loop eigenvalues, the eigenvalues of ``A - B K``.
    E: np.ndarray


def check_Q(Q, size):
    """``Q`` as a finite symmetric positive semi-definite ``(size, size)`` array, or a ``ValueError`` naming Q."""
    Q = real_array("Q", Q, f"real numbers (a ({size}, {size}) matrix)")
    if Q.shape != (size, size):
        raise ValueError(f"Q must be a finite ({size}, {size}) matrix (one row per state), got shape {Q.shape}")
    if not np.all(np.isfinite(Q)):
        raise ValueError(f"Q must be finite, got {np.count_nonzero(~np.isfinite(Q))} NaN or infinite entries")
    scale = max(1.0, float(np.abs(Q).max()))
    if not np.allclose(Q, Q.T, rtol=1e-12, atol=1e-12 * scale):
        raise ValueError("Q must be symmetric (Q == Q.T)")
    low = float(np.linalg.eigvalsh(Q).min())
    if low < -1e-12 * scale:
        raise ValueError(f"Q must be positive semi-definite (all eigenvalues >= 0), its smallest is {low:.3g}")
    return Q


def check_R(R, m=1):
    """``R`` as a finite symmetric positive definite ``(m, m)`` array (a number ``r`` means ``r I``),
    or a ``ValueError``/``TypeError`` naming R."""
    if not isinstance(R, (np.ndarray, list, tuple)):  # one value: a number, or a TypeError naming R
        return check_number("R", R, low=0, strict=True) * np.eye(m)
    R = real_array("R", R, f"a real number > 0 or an ({m}, {m}) array")
    if R.shape != (m, m) or not np.all(np.isfinite(R)):
        raise ValueError(f"R must be a number > 0 or a finite ({m}, {m}) array (one row per input), got {R!r}")
    if not np.allclose(R, R.T):
        raise ValueError("R must be symmetric (R == R.T)")
    low = float(np.linalg.eigvalsh(R).min())
    if low <= 0:
        raise ValueError(f"R must be positive definite (all eigenvalues > 0), its smallest is {low:.3g}")
    return R


def check_weights(Q, R, size, inputs=1):
    """``(Q, R)`` checked: ``Q`` a symmetric positive semi-definite ``(size, size)`` matrix,
    ``R`` a number ``> 0`` or a symmetric positive definite ``(inputs, inputs)`` matrix
    (returned as a matrix); each error names the argument."""
    return check_Q(Q, size), check_R(R, inputs)


def check_plant(A, B):
    """``(A, B)`` as float arrays: ``A`` square ``(n, n)``, ``B`` ``(n, m)``, both finite; else naming them."""
    A = real_array("A", A, "real numbers (an (n, n) matrix)")
    B = real_array("B", B, "real numbers (an (n, m) matrix)")
    n = A.shape[0] if A.ndim else 0
    if A.shape != (n, n) or B.ndim != 2 or B.shape[0] != n:
        raise ValueError(f"A must be square (n, n) and B (n, m), got {A.shape} and {B.shape}")
    if not (np.all(np.isfinite(A)) and np.all(np.isfinite(B))):
        raise ValueError("A and B must be finite")
    return A, B


def _sqrt_psd(Q):
    w, V = np.linalg.eigh(Q)
    return (V * np.sqrt(np.clip(w, 0.0, None))) @ V.T


def pbh_test(A, B, Q):
    """The Popov-Belevitch-Hautus test of every mode that does not decay by itself.

    Parameters
    ----------
    A : array_like, shape (n, n)
    B : array_like, shape (n, m)
    Q : array_like, shape (n, n)
        Symmetric positive semi-definite.

    Returns
    -------
    list of (eigenvalue, eigenvector, control_margin, detect_margin)
        For each eigenvalue of ``A`` with ``Re >= 0`` (up to rounding):
        ``sigma_min([lambda I - A, B])`` (zero: the inputs cannot move the mode, the
        plant is not stabilizable) and ``sigma_min([lambda I - A; Q^(1/2)])`` (zero: ``Q``
        does not see it, it is undetectable), both divided by the plant's size
        ``max(1, |A|, |B|, |Q^(1/2)|)``.
    """
    A, B = check_plant(A, B)
    Qh = _sqrt_psd(check_Q(Q, A.shape[0]))
    n = A.shape[0]
    scale = max(1.0, np.linalg.norm(A, 2), np.linalg.norm(B, 2) if B.size else 0.0, np.linalg.norm(Qh, 2))
    lam, vec = np.linalg.eig(A)
    out = []
    for k in np.flatnonzero(lam.real >= -STABLE_MARGIN * max(1.0, float(np.abs(lam).max(initial=0.0)))):
        shifted = lam[k] * np.eye(n) - A
        control_margin = np.linalg.svd(np.hstack([shifted, B]), compute_uv=False).min() / scale
        detect_margin = np.linalg.svd(np.vstack([shifted, Qh]), compute_uv=False).min() / scale
        out.append((complex(lam[k]), vec[:, k], float(control_margin), float(detect_margin)))
    return out


def _mode(lam, vector, names):
    where = ""
    if names is not None:
        where = f" (mostly {names[int(np.argmax(np.abs(vector)))]})"
    value = f"{lam.real:.3g}" if abs(lam.imag) <= 1e-12 * max(1.0, abs(lam)) else f"{lam.real:.3g} ± {abs(lam.imag):.3g}j"
    return f"the mode at eigenvalue {value}{where}"


def _explain(A, B, Q, names):
    """Which mode defeats the design and why, or ``""`` if the PBH test finds none."""
    tests = pbh_test(A, B, Q)
    if not tests:
        return ""
    lam, vector, control_margin, detect_margin = min(tests, key=lambda t: min(t[2], t[3]))
    if control_margin < PBH_TOLERANCE:
        return (f"{_mode(lam, vector, names)} is not stabilizable: the inputs cannot move it (PBH margin "
                f"{control_margin:.2g}). Leave out the states the dynamics do not depend on, or add an input")
    if detect_margin < PBH_TOLERANCE:
        return (f"{_mode(lam, vector, names)} is not detectable: Q does not weight it (PBH margin "
                f"{detect_margin:.2g}), so the design leaves it undamped. Give it a weight in Q")
    return ""


def lqr_design(A, B, Q=None, R=1.0, *, state_names=None, where=""):
    """The LQR gain for ``x' = A x + B u`` with ``control.lqr`` (SciPy's Riccati solver, no slycot).

    Minimises ``int (x' Q x + u' R u) dt``; the feedback is ``u = -K x``.

    Parameters
    ----------
    A : array_like, shape (n, n)
    B : array_like, shape (n, m)
    Q : array_like, shape (n, n), optional
        State weight, symmetric positive semi-definite; default the identity.
    R : float or array_like (m, m), optional
        Input weight, ``> 0`` or symmetric positive definite; default 1 (``R = I``).
    state_names : sequence of str, optional
        The states' names, for naming a mode in an error.
    where : str, optional
        Said after an error (the linearization point, a hint at the caller's options).

    Returns
    -------
    LQRResult
        ``(K, S, E)``: gain ``(m, n)``, Riccati solution ``(n, n)``, closed-loop eigenvalues.

    Raises
    ------
    ValueError
        A bad ``Q`` or ``R`` (naming it); a plant without a stabilizing solution, naming the mode
        that is not stabilizable or not detectable when the PBH test finds it.
    """
    A, B = check_plant(A, B)
    if B.shape[1] == 0:
        raise ValueError("B has no columns: an LQR design needs at least one input")
    Q = np.eye(A.shape[0]) if Q is None else Q
    Q, R = check_weights(Q, R, A.shape[0], B.shape[1])
    import control

    failure = None
    try:
        K, S, E = control.lqr(A, B, Q, R, method="scipy")
    except (ValueError, np.linalg.LinAlgError) as exc:
        failure = f"the Riccati solver failed ({exc})"
    else:
        E = np.asarray(E)
        worst = int(np.argmax(E.real))
        if not E.real[worst] < -STABLE_MARGIN * max(1.0, float(np.abs(E).max())):
            # A mode that Q does not weight and the input leaves alone (the cart's position with
            # Q_xx = 0) is undetectable: the solver returns a gain that leaves its eigenvalue at
            # zero (-2e-16), a loop that does not stabilise.
            failure = f"the closed loop keeps an eigenvalue at {complex(E[worst]):.3g} (Re >= 0 up to rounding)"
    if failure is not None:
        reason = _explain(A, B, Q, state_names) or (
            "Q must weight every mode that the plant does not damp by itself, and the inputs must move "
            "every unstable one")
        tail = f" ({where})" if where else ""
        raise ValueError(f"no stabilising LQR solution for this Q, R and plant: {failure}; {reason}{tail}")
    return LQRResult(np.asarray(K, dtype=float), np.asarray(S, dtype=float), E)


def caller_stacklevel():
    """``stacklevel`` for ``warnings.warn`` pointing at the first frame outside the package,
    so a warning shows the user's line however deep in the package it was raised."""
    frame, level = sys._getframe(2), 2
    while frame is not None and frame.f_globals.get("__name__", "").startswith("pendulum."):
        frame, level = frame.f_back, level + 1
    return level
