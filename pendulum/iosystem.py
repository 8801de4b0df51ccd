"""The nonlinear model as a python-control I/O system (:func:`plant`), for ``control.input_output_response`` and friends."""
from __future__ import annotations

import math

import numpy as np

from pendulum.checks import check_names
from pendulum.model import model_of
from pendulum.parameters import LOAD_LIMIT, PAPER, evaluate_loads

__all__ = ["plant"]


def plant(params=PAPER, inputs=("Fk",), loads=None, *, name="cart"):
    """The nonlinear plant as a python-control system, states and inputs named.

    A student can then use ``control.linearize``, ``control.feedback`` or
    ``control.input_output_response`` on it.

    Parameters
    ----------
    params : Parameters, optional
    inputs : sequence of str, optional
        The loads that are the system's inputs, names among ``Fk, M1..Mn,
        Me, Fex, Fey`` (default the cart force alone, as in the paper).
    loads : Loads, optional
        The other loads, held as given (numbers or callables ``(t, y)``);
        an input named in ``inputs`` replaces its entry here.
    name : str, optional
        The system's name.

    Returns
    -------
    control.NonlinearIOSystem
        States ``x, gamma1, ..., gamma1dot, ...``; inputs as ``inputs``;
        outputs the full state (the same names). Its update function raises
        ``ValueError`` for a state or an input that is not finite (a NaN ``U``
        or ``X0`` handed to ``control.input_output_response``), naming it.
        python-control itself pads a short ``X0`` with zeros (with a warning).
    """
    import control

    model = model_of(params)
    cols = check_names("inputs", inputs, model.input_names)
    p = model.parameter_values(params)
    base = list(model.load_values(loads))
    acc = model.scalar_code["accelerations"]
    d = model.d
    names = model.input_names

    input_names = [names[c] for c in cols]
    size = 2 * d

    def update(t, x, u, _params):
        # python-control hands any array here: checked, so a NaN input ends in an error naming
        # it rather than in a solver whose step size turned NaN (which never returns).
        s = np.asarray(x, dtype=float).ravel().tolist()
        if len(s) != size or not all(map(math.isfinite, s)):
            raise ValueError(f"the plant's state x must be {size} finite numbers ({', '.join(model.state_names)}), "
                             f"got {s} at t = {t:.6g} s")
        v = np.asarray(u, dtype=float).ravel().tolist()
        if len(v) != len(cols) or not all(-LOAD_LIMIT <= vj <= LOAD_LIMIT for vj in v):
            what = "a finite number" if len(cols) == 1 else f"{len(cols)} finite numbers"
            raise ValueError(f"the plant's input u ({', '.join(input_names)}) must be {what} within "
                             f"+-{LOAD_LIMIT:.0e} N or N m, got {v} at t = {t:.6g} s")
        L = list(evaluate_loads(base, t, np.asarray(s), names))
        for j, c in enumerate(cols):
            L[c] = v[j]
        return np.array(s[d:] + list(acc(*s, *L, *p)))

    return control.nlsys(update, None, states=list(model.state_names), inputs=input_names,
                         outputs=list(model.state_names), name=name)
