"""The derivation (SymPy): the mechanism, the Gibbs-Appell method, the cross-checks and the code generator.

:class:`GibbsAppellMethod` (:mod:`pendulum.symbolic.method`) derives the equations of motion of any
mechanism given as ``sympy.physics.mechanics`` bodies and loads. Each mechanism of the package is a
:class:`~pendulum.symbolic.description.Description` made by one factory (``mechanism.cart_chain``,
``robot.two_wheeled_robot``, ``bicycle.whipple``, ``furuta.furuta_pendulum``), which
``pendulum.multibody.MultibodyModel.of`` turns into numbers.
"""
from pendulum.symbolic.method import GibbsAppellMethod

__all__ = ["GibbsAppellMethod"]
