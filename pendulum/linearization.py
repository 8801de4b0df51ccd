"""Linearisation of the equations of motion about a state, from the symbolic Jacobian."""
from __future__ import annotations

from .model import numerical_model
from .parameters import PAPER

__all__ = ["linearize", "UPRIGHT", "HANGING"]

#: The paper's LQR target (Section "Linear quadratic regulator"): cart at x = 1,
#: both bars straight up.
UPRIGHT = (1.0, 3.141592653589793, 3.141592653589793, 0.0, 0.0, 0.0)
#: Both bars hanging straight down, cart at the origin.
HANGING = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


def linearize(params=PAPER, y_eq=UPRIGHT, loads=None, inputs=("Fk",), model=None):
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
        inputs, ``"Fk", "M1", "M2", "Me", "Fex", "Fey"`` for the paper's system.

    Returns
    -------
    A : ndarray, shape (6, 6)
    B : ndarray, shape (6, len(inputs))
    """
    model = numerical_model(2) if model is None else model
    names = model.input_names
    try:
        cols = [names.index(name) for name in inputs]
    except ValueError:
        raise ValueError(f"inputs must be names among {names}, got {list(inputs)}") from None
    A, B = model.linearize(params, y_eq, loads)
    return A, B[:, cols]
