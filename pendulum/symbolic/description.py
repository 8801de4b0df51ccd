"""What a mechanism is, for the methods and for the numerical model: the one pattern every mechanism follows.

A factory in ``pendulum/symbolic/`` returns a *description*:
:func:`pendulum.symbolic.mechanism.cart_chain` (the cart chain),
:func:`pendulum.symbolic.robot.two_wheeled_robot`, :func:`pendulum.symbolic.bicycle.whipple` and
:func:`pendulum.symbolic.furuta.furuta_pendulum`. Every description is a :class:`Description`:

* :meth:`~Description.method_inputs`, what ``GibbsAppellMethod`` and ``KanesMethod`` take (frame,
  coordinates, speeds, kinematic equations, constraints, bodies, loads);
* :attr:`~Description.method`, the ``GibbsAppellMethod`` with its equations formed by the default
  route, and :meth:`~Description.equations_of_motion`, ``(mass_matrix, forcing)`` by any route;
* :attr:`~Description.constants`, its constant symbols by name, :attr:`~Description.defaults` the
  values of those it has defaults for, :attr:`~Description.inputs` the symbols given numbers at run
  time, :attr:`~Description.outputs` named expressions (an energy).

``pendulum.multibody.MultibodyModel.of(description, **values)`` builds the numerical model from it,
values by name. This module, as all of ``symbolic/``, imports nothing of the package above it.

The derivation routes have one set of names, :data:`DERIVATIONS`: ``"partial"`` and ``"gibbs"``
(``GibbsAppellMethod``'s two routes, :data:`pendulum.symbolic.method.ROUTES`) and ``"kane"``
(SymPy's ``KanesMethod`` on the same inputs, the independent check).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from types import MappingProxyType

import sympy as sm
import sympy.physics.mechanics as me

from pendulum.symbolic.method import ROUTES, GibbsAppellMethod

__all__ = ["DERIVATIONS", "Description", "Parts", "check_route", "energy"]

#: Every name a ``route`` argument takes: ``GibbsAppellMethod``'s routes, then ``"kane"`` (SymPy's ``KanesMethod``).
DERIVATIONS = ROUTES + ("kane",)

_EMPTY = MappingProxyType({})


def check_route(route, allowed=DERIVATIONS):
    """``route`` if it is one of ``allowed``, else a ``ValueError`` naming them."""
    if route not in allowed:
        raise ValueError(f"route must be one of {', '.join(map(repr, allowed))}, got {route!r}")
    return route


class Description:
    """The base of every mechanism's description (see the module docstring).

    A subclass gives :attr:`constants`, :attr:`inputs` and the parts :meth:`method_inputs` reads, and may
    give :attr:`outputs` and :attr:`defaults`; the rest is here.
    """

    #: Named SymPy expressions in the coordinates, speeds, constants and inputs (for example ``"energy"``).
    outputs = _EMPTY
    #: Values of some constants, by name, used where none is given.
    defaults = _EMPTY

    def method_inputs(self):
        """``{frame, q_ind, u_ind, kd_eqs, u_dependent, velocity_constraints, bodies, loads}``.

        From the attributes of those names (``q`` for ``q_ind``); a description that names them
        otherwise gives its own.
        """
        return dict(frame=self.frame, q_ind=list(self.q), u_ind=list(self.u_ind), kd_eqs=list(self.kd_eqs),
                    u_dependent=list(self.u_dependent), velocity_constraints=list(self.velocity_constraints),
                    bodies=list(self.bodies), loads=list(self.loads))

    def gibbs_appell(self, route="partial"):
        """A new ``GibbsAppellMethod`` on :meth:`method_inputs`, its equations formed by ``route``."""
        check_route(route, ROUTES)
        method = GibbsAppellMethod(**self.method_inputs())
        method.form_equations(route)
        return method

    @cached_property
    def method(self):
        """The ``GibbsAppellMethod`` with its equations formed by the default route (derived once)."""
        return self.gibbs_appell()

    def kanes_method(self):
        """SymPy's ``KanesMethod`` on the same inputs, its equations formed (the independent check).

        ``KanesMethod`` does not replace ``q'`` in the loads, so they are given in the speeds.
        """
        kw = self.method_inputs()
        kane = me.KanesMethod(kw["frame"], q_ind=kw["q_ind"], u_ind=kw["u_ind"], kd_eqs=kw["kd_eqs"],
                              u_dependent=kw["u_dependent"], velocity_constraints=kw["velocity_constraints"])
        qdot = kane.kindiffdict()
        loads = [(where, me.msubs(vec, qdot)) for where, vec in kw["loads"]]
        kane.kanes_equations(list(kw["bodies"]), loads)
        return kane

    def equations_of_motion(self, route="partial"):
        """``(mass_matrix, forcing)``: ``mass_matrix u' = forcing`` in ``KanesMethod``'s form and order.

        Parameters
        ----------
        route : {"partial", "gibbs", "kane"}, optional
            :data:`DERIVATIONS`: ``GibbsAppellMethod`` through the partial velocities (the default,
            the one that scales) or by differentiating the Gibbs function, or SymPy's ``KanesMethod``.

        Returns
        -------
        mass_matrix, forcing : sympy.Matrix
            Rows: the independent speeds' equations, then the differentiated velocity constraints;
            columns of ``mass_matrix``: the speeds, independent then dependent.
        """
        check_route(route)
        if route == "kane":
            kane = self.kanes_method()
            return kane.mass_matrix, kane.forcing
        method = self.method if route == ROUTES[0] else self.gibbs_appell(route)
        return method.mass_matrix, method.forcing

    def values(self, **values):
        """``{constant symbol: value}`` from values by name, :attr:`defaults` where none is given.

        Raises
        ------
        ValueError
            A name that is not one of :attr:`constants`, or a constant left without a value.
        """
        constants = self.constants
        unknown = sorted(set(values) - set(constants))
        if unknown:
            raise ValueError(f"unknown constant(s) {unknown}; the constants are {sorted(constants)}")
        merged = {**self.defaults, **values}
        missing = [name for name in constants if name not in merged]
        if missing:
            raise ValueError(f"no value for {missing} (give them by name; the constants are {sorted(constants)})")
        return {constants[name]: merged[name] for name in constants}


@dataclass(frozen=True)
class Parts(Description):
    """A description made of its parts, for a new mechanism (:func:`pendulum.symbolic.furuta.furuta_pendulum`).

    Attributes
    ----------
    frame : ReferenceFrame
        The inertial frame.
    q, u_ind : tuple of dynamic symbols
        Coordinates and independent speeds.
    kd_eqs : tuple
        Kinematic differential equations, each ``= 0``.
    bodies, loads : tuple
        As ``KanesMethod`` takes them; the loads may be written in ``q'`` or in the speeds.
    constants : mapping
        Name -> constant symbol.
    inputs : tuple of Symbol
        The symbols given numbers at run time (torques, forces), in the order of the input vector.
    u_dependent, velocity_constraints : tuple, optional
        Dependent speeds and the constraints that fix them.
    outputs, defaults : mapping, optional
        As :class:`Description`.
    """

    frame: me.ReferenceFrame
    q: tuple
    u_ind: tuple
    kd_eqs: tuple
    bodies: tuple
    loads: tuple
    constants: MappingProxyType
    inputs: tuple = ()
    u_dependent: tuple = ()
    velocity_constraints: tuple = ()
    outputs: MappingProxyType = field(default_factory=lambda: _EMPTY)
    defaults: MappingProxyType = field(default_factory=lambda: _EMPTY)

    @property
    def u(self):
        """The speeds, independent then dependent."""
        return self.u_ind + self.u_dependent


def energy(bodies, frame, gravity, origin):
    """Kinetic plus gravitational potential energy of ``bodies`` (zero potential at ``origin``).

    Parameters
    ----------
    gravity : Vector
        The acceleration of gravity (``-g N.z``).
    """
    T = sum((b.kinetic_energy(frame) for b in bodies), sm.S.Zero)
    V = sum((-b.mass * gravity.dot(b.masscenter.pos_from(origin)) for b in bodies), sm.S.Zero)
    return T + V
