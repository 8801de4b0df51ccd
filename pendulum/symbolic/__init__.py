"""The derivation (SymPy): the mechanism, the Gibbs-Appell method, the cross-checks and the code generator.

:class:`GibbsAppellMethod` derives the equations of motion of any mechanism given
as ``sympy.physics.mechanics`` bodies and loads.
"""
from pendulum.symbolic.method import GibbsAppellMethod

__all__ = ["GibbsAppellMethod"]
