"""pendulum: a cart carrying n bars, derived by the Gibbs-Appell method and stabilised by LQR.

A teaching package that follows Ekman, Martins, Hess and Spinola, *Modeling of a
double pendulum on a cart using the Gibbs-Appell method and implementing LQR
control*. Its layers are its folders:

* this package: the parameters (:mod:`pendulum.parameters`), the one numerical
  model for any number of bars (:mod:`pendulum.model`) and simulation
  (:mod:`pendulum.simulation`);
* :mod:`pendulum.symbolic`: the derivation (the Gibbs-Appell method,
  ``GibbsAppellMethod``, in :mod:`pendulum.symbolic.method`; the cart chain's
  equations in :mod:`pendulum.symbolic.gibbs_appell`; every mechanism's
  description in :mod:`pendulum.symbolic.description`), the cross-checks, the
  paper's printed equations and the code generator (imported on demand:
  ``import pendulum`` does not import SymPy);
* :mod:`pendulum.analysis`: one module per topic of the series (energy, statics,
  tracking, LQR, basins of attraction, swing-up);
* :mod:`pendulum.viz`: plots, animations, widgets, tables;
* :mod:`pendulum.course`: the course tooling (exercises, student and
  instructor copies, the book), which nothing else imports.

Every function takes the number of bars from its ``params`` (a
:class:`Parameters`), so the same calls work for the paper's two bars and for
three; see :mod:`pendulum.model` for the argument convention.
"""
from pendulum.iosystem import plant
from pendulum.model import (Model, NotAnEquilibriumWarning, accelerations, energy, forcing, hanging, inverse_dynamics,
                            linearize, mass_matrix, model_for, model_of, positions, power, rhs, state_names,
                            upright)
from pendulum.parameters import PAPER, Loads, Parameters, paper_bars
from pendulum.simulation import IntegrationError, integrate, simulate

__version__ = "0.1.0"

# Loaded on first use: they import SciPy or python-control, and ``import pendulum`` stays light.
_LAZY = {"lqr_gain": "pendulum.analysis.lqr", "swing_up": "pendulum.analysis.swingup",
         "SwingUp": "pendulum.analysis.swingup"}


def __getattr__(name):
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'pendulum' has no attribute {name!r}")


__all__ = [
    "Parameters", "PAPER", "paper_bars", "Loads",
    "mass_matrix", "forcing", "accelerations", "rhs", "energy", "power", "positions",
    "simulate", "integrate", "IntegrationError", "inverse_dynamics", "linearize", "plant",
    "upright", "hanging", "state_names", "NotAnEquilibriumWarning", "model_for", "model_of", "Model", "lqr_gain",
    "swing_up", "SwingUp",
]
