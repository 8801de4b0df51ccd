"""The paper's eq. (21) as printed, as loads for the numerical model (erratum ``eq21-tip-moment``)."""
from __future__ import annotations

import dataclasses

import numpy as np

from pendulum.checks import ArgumentTypeError
from pendulum.model import model_of
from pendulum.parameters import Loads, evaluate_loads

__all__ = ["paper_eq21_loads"]


def paper_eq21_loads(loads, params):
    """The paper-as-printed reading of eq. (21): the same loads plus the extra couple on bar 2.

    The paper adds the moment ``l2 (Fey sin g2 + Fex cos g2)`` to bar 2's wrench
    at CM2, where the force at E has the arm ``l2/2``; the difference is a couple
    ``(l2/2) (Fey sin g2 + Fex cos g2)`` on bar 2, added here to ``Me``.

    Parameters
    ----------
    loads : Loads
        Numbers or callables; any motor torques given (``Loads(Fex=1)`` needs none).
    params : Parameters
        Two bars: the paper's eq. (21) is printed for them.

    Returns
    -------
    Loads
    """
    model = model_of(params)
    if model.n != 2:
        raise ValueError(f"params must describe the paper's two bars for its eq. (21), got n = {model.n}")
    if not isinstance(loads, Loads):
        raise ArgumentTypeError(f"loads must be a Loads object, got {type(loads).__name__}")
    half = params.l2 / 2
    names = model.input_names[-3:]  # Me, Fex, Fey
    base = (loads.Me, loads.Fex, loads.Fey)

    def Me(t, y):
        me, fex, fey = evaluate_loads(base, t, y, names)
        return me + half * (fey * np.sin(y[2]) + fex * np.cos(y[2]))

    return dataclasses.replace(loads, Me=Me)
