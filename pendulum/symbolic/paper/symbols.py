"""The paper's mechanism (the package's two-bar chain) and the symbols its printed text uses."""
from __future__ import annotations

import sympy as sm

from pendulum.symbolic.mechanism import cart_chain

__all__ = ['MECH', 'N', 'SPRING_DAMPER', 'ABSOLUTE_SPRING_DAMPER', 'Ml1', 'Ml2', 'i_hat', 'j_hat', 'k_hat']

#: The paper's mechanism: a cart and two bars.
MECH = cart_chain(2)
N = MECH.N
i_hat, j_hat, k_hat = N.x, N.y, N.z
_s = MECH.symbols
x, gamma1, gamma2 = MECH.q
xd, gamma1d, gamma2d = MECH.qd
xdd, gamma1dd, gamma2dd = MECH.qdd
g = _s["g"]
m1, m2 = _s["m"]
l1, l2 = _s["l"]
k1, k2 = _s["k"]
b1, b2 = _s["b"]
Fk, Me, Fex, Fey = _s["Fk"], _s["Me"], _s["Fex"], _s["Fey"]
M1, M2 = _s["M"]
#: The spring-damper torques of joints 1 and 2, the paper's ``MI1``, ``MI2``.
Ml1, Ml2 = sm.symbols("M_l1 M_l2")

#: The package's reading of the spring-damper torques: each acts on the
#: relative angle of its joint (the cart does not rotate), relaxed when the
#: chain hangs straight. This is what :func:`pendulum.symbolic.mechanism.cart_chain` models.
SPRING_DAMPER = {
    Ml1: k1 * gamma1 + b1 * gamma1d,
    Ml2: k2 * (gamma2 - gamma1) + b2 * (gamma2d - gamma1d),
}
#: The other reading the paper's text allows: joint 2's spring-damper acting on
#: bar 2's absolute angle. Shown only to demonstrate that the readings differ.
ABSOLUTE_SPRING_DAMPER = {
    Ml1: k1 * gamma1 + b1 * gamma1d,
    Ml2: k2 * gamma2 + b2 * gamma2d,
}
