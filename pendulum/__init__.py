"""pendulum: the double pendulum on a cart, derived by the Gibbs-Appell method.

A teaching package that follows Ekman, Martins, Hess and Spinola, *Modeling of a
double pendulum on a cart using the Gibbs-Appell method and implementing LQR
control*. The symbolic model lives in :mod:`pendulum.symbolic.mechanism` and
:mod:`pendulum.symbolic.gibbs_appell` (imported on demand: ``import pendulum`` does not
import SymPy); the numerical functions below are generated from it once.
"""
from pendulum.dynamics import energy, forcing, mass_matrix, positions, power, rhs
from pendulum.inverse import inverse_dynamics
from pendulum.linearization import HANGING, UPRIGHT, NotAnEquilibriumWarning, linearize
from pendulum.analysis.lqr import lqr_gain
from pendulum.model import NumericalModel, numerical_model
from pendulum.parameters import PAPER, Loads, Parameters
from pendulum.simulation import IntegrationError, simulate

__version__ = "0.1.0"


def __getattr__(name):
    # swing_up, SwingUp (notebook 08) load on first use: importing them here would add ~9 ms.
    if name in ("swing_up", "SwingUp"):
        from pendulum.analysis import swingup

        return getattr(swingup, name)
    raise AttributeError(f"module 'pendulum' has no attribute {name!r}")


__all__ = [
    "Parameters", "PAPER", "Loads",
    "mass_matrix", "forcing", "rhs", "energy", "power", "positions",
    "simulate", "IntegrationError", "inverse_dynamics", "linearize",
    "UPRIGHT", "HANGING", "NotAnEquilibriumWarning", "numerical_model", "NumericalModel", "lqr_gain",
    "swing_up", "SwingUp",
]
