"""Linearisation of the equations of motion about a state, from the symbolic Jacobian."""
from __future__ import annotations

import warnings

import numpy as np

from pendulum.model import check_model, numerical_model
from pendulum.parameters import PAPER, check_choice, check_names

__all__ = ["linearize", "UPRIGHT", "HANGING", "NotAnEquilibriumWarning", "equilibrium_residual"]

#: The paper's LQR target (Section "Linear quadratic regulator"): cart at x = 1,
#: both bars straight up.
UPRIGHT = (1.0, 3.141592653589793, 3.141592653589793, 0.0, 0.0, 0.0)
#: Both bars hanging straight down, cart at the origin.
HANGING = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)

_EQUILIBRIUM_CHOICES = ("warn", "raise", "ignore")

# A state is taken as an equilibrium when its offset estimate (below) is under
# this, in the state's own units (m, rad): far above the rounding of an exact
# equilibrium (the paper's upright has sin(pi) = 1.2e-16: offset 1e-16 rad) or of
# one found by a root finder (notebook 04's settled state: 3e-17 rad), and far
# below any offset that changes A visibly (a spring k1 = 5 at upright: 0.4 rad).
_EQUILIBRIUM_TOL = 1e-8


class NotAnEquilibriumWarning(UserWarning):
    """:func:`linearize` (or an LQR design) was asked about a state that is not an equilibrium."""


def equilibrium_residual(model, params, y, loads=None, A=None):
    """How far ``y`` is from an equilibrium: ``(offset, name, rate)``.

    ``rate`` is the largest entry of ``dy/dt`` at ``y`` that must vanish and
    ``name`` its component (``"gamma1ddot"``, ``"gamma2dot"``, ...); ``offset``
    estimates the state change that would cancel them, the least-squares
    ``|A^+ dy/dt|`` (so it is in the state's units and does not depend on the
    size of the masses or of gravity). ``A`` is the Jacobian at ``y`` if known.

    The cart's ``xdot`` and ``xddot`` are left out: ``x`` and ``xdot`` appear
    nowhere in the equations (a shift or a steady drift of the whole system
    changes nothing), so bars at rest relative to a cart that moves or
    accelerates uniformly (notebook 04's settled state under ``Fex``) have the
    same ``A`` all along and are an equilibrium for linearisation.
    """
    r = np.array(model.rhs(0.0, y, params, loads), dtype=float)
    r[0] = r[model.d] = 0.0
    if A is None:
        A, _ = model.linearize(params, y, loads)
    offset = float(np.abs(np.linalg.lstsq(A, r, rcond=None)[0]).max())
    k = int(np.argmax(np.abs(r)))
    names = ["x"] + [f"gamma{i}" for i in range(1, model.d)]
    names = [v + "dot" for v in names] + [v + "ddot" for v in names]
    return offset, names[k], float(r[k])


def linearize(params=PAPER, y_eq=UPRIGHT, loads=None, inputs=("Fk",), model=None, equilibrium="warn"):
    """``(A, B)`` of ``d(dy)/dt = A dy + B du`` about ``y_eq``.

    ``A`` and ``B`` come from the symbolic Jacobians of ``f`` and ``M qddot``
    (``qddot`` held at its value at ``y_eq``), evaluated by generated code.

    Parameters
    ----------
    params : Parameters
    y_eq : array_like, shape (6,)
        State to linearise about; default upright at ``x = 1``.
    loads : Loads, optional
        Loads held during linearisation (default none).
    inputs : sequence of str, optional
        Which loads are inputs (columns of ``B``): names among the mechanism's
        inputs, ``"Fk", "M1", "M2", "Me", "Fex", "Fey"`` for the paper's system
        (a sequence: one name is ``("Fk",)``, not ``"Fk"``).
    equilibrium : {"warn", "raise", "ignore"}, optional
        What to do if ``y_eq`` is not an equilibrium of ``params`` and
        ``loads`` (the bars accelerate or turn there: a spring ``k1 > 0`` at
        upright, a state along a trajectory): issue a
        :class:`NotAnEquilibriumWarning` (default), raise ``ValueError``, or
        accept it (the Jacobian along a trajectory). The message says by how
        much. A cart moving or accelerating uniformly under bars at rest
        relative to it counts as an equilibrium (see :func:`equilibrium_residual`).

    Returns
    -------
    A : ndarray, shape (6, 6)
    B : ndarray, shape (6, len(inputs))
    """
    model = numerical_model(2) if model is None else check_model(model)
    check_choice("equilibrium", equilibrium, _EQUILIBRIUM_CHOICES)
    cols = check_names("inputs", inputs, model.input_names)
    A, B = model.linearize(params, y_eq, loads)
    if not (np.all(np.isfinite(A)) and np.all(np.isfinite(B))):
        raise ValueError(f"the linearisation at y_eq is not finite: the model cannot be evaluated there "
                         f"(largest |y_eq| = {np.abs(np.asarray(y_eq, dtype=float)).max():.3g}); "
                         "check y_eq, the parameters and the loads")
    if equilibrium != "ignore":
        offset, name, rate = equilibrium_residual(model, params, y_eq, loads, A)
        if offset > _EQUILIBRIUM_TOL:
            message = (f"y_eq is not an equilibrium of these parameters and loads: the bars are not "
                       f"at rest there ({name} = {rate:.3g}), as if the state were off by about "
                       f"{offset:.3g} (m, rad or their rates); A and B describe motion near a moving "
                       "state. Pass equilibrium='ignore' if that is meant")
            if equilibrium == "raise":
                raise ValueError(message)
            warnings.warn(message, NotAnEquilibriumWarning, stacklevel=_caller_level())
    return A, B[:, cols]


def _caller_level():
    """``stacklevel`` pointing at the first frame outside the package, so the
    warning shows the user's line (linearize is also reached via lqr_gain, ChainModel)."""
    import sys

    frame, level = sys._getframe(2), 2
    while frame is not None and frame.f_globals.get("__name__", "").startswith("pendulum."):
        frame, level = frame.f_back, level + 1
    return level
