"""Tables 1 and 2 of the paper as printed, and Table 2 derived from the mechanism."""
from __future__ import annotations

import sympy as sm

from pendulum.symbolic.gibbs_appell import partial_velocities
from pendulum.symbolic.mechanism import Mechanism
from pendulum.symbolic.paper.symbols import i_hat, j_hat, k_hat, gamma1, gamma2, l1, l2, MECH

__all__ = ['TABLE1', 'table1_rows', 'TABLE2', 'TABLE2_ROWS', 'derived_table2']

# -- Table 1 ---------------------------------------------------------------

#: Table 1 as printed: (symbol, meaning, unit) and where the package keeps the
#: quantity: ``("Parameters", field)``, ``("Loads", field)`` or ``("model", text)``.
#: The values are *not* typed here: :func:`table1_rows` reads them from a
#: :class:`pendulum.Parameters` (``pendulum.PAPER`` holds the printed ones).
TABLE1 = (
    ("g", "Gravity", "m/s^2", ("Parameters", "g")),
    ("ma", "Mass of the cart", "kg", ("Parameters", "ma")),
    ("m1", "Mass of the first bar", "kg", ("Parameters", "m1")),
    ("m2", "Mass of the second bar", "kg", ("Parameters", "m2")),
    ("l1", "Length of the first bar", "m", ("Parameters", "l1")),
    ("l2", "Length of the second bar", "m", ("Parameters", "l2")),
    ("Fk", "Force applied on the cart", "N", ("Loads", "Fk")),
    ("M1", "Motor Torque applied between the cart and the first bar", "N m", ("Loads", "M1")),
    ("M11", "Spring and Damper Torque applied between the cart and the first bar", "N m",
     ("model", "k1*gamma1 + b1*gamma1dot")),
    ("M2", "Motor Torque applied between the first bar and the second", "N m", ("Loads", "M2")),
    ("M12", "Spring and Damper Torque applied between the first bar and the second", "N m",
     ("model", "k2*(gamma2 - gamma1) + b2*(gamma2dot - gamma1dot)")),
    ("k11", "Spring constant between the cart and the first bar", "N m/rad", ("Parameters", "k1")),
    ("b11", "Damping coefficient between the cart and the first bar", "N m s/rad", ("Parameters", "b1")),
    ("k12", "Spring constant between the first bar and the second", "N m/rad", ("Parameters", "k2")),
    ("b12", "Damping coefficient between the first bar and the second", "N m s/rad", ("Parameters", "b2")),
    ("Fex", "Force Applied on the x0 direction on the end effector", "N", ("Loads", "Fex")),
    ("Fey", "Force Applied on the y0 direction on the end effector", "N", ("Loads", "Fey")),
    ("Me", "Torque applied on the end effector", "N m", ("Loads", "Me")),
)

#: The entries Table 1 gives a number for; the others are "NA" (set per case).
_TABLE1_NUMBERS = ("g", "ma", "m1", "m2", "l1", "l2")


def table1_rows(params):
    """Table 1 with the values taken from ``params``.

    Parameters
    ----------
    params : Parameters
        Normally ``pendulum.PAPER``.

    Returns
    -------
    list of list of str
        ``[symbol, meaning, value, unit, package name]`` per row; entries the
        paper leaves "NA" say so, with the package's default where it has one.
    """
    rows = []
    for symbol, meaning, unit, (kind, name) in TABLE1:
        if kind == "Parameters" and name in _TABLE1_NUMBERS:
            value = f"{getattr(params, name):g}"
        elif kind == "Parameters":
            value = f"NA ({getattr(params, name):g} here)"
        elif kind == "Loads":
            value = "NA (per case)"
        else:
            value = "NA (from k, b)"
        # A code span, so Markdown does not read the products' "*" as emphasis.
        where = f"`{kind}.{name}`" if kind != "model" else f"`{name}`"
        rows.append([symbol, meaning, value, unit, where])
    return rows


# -- Table 2 ---------------------------------------------------------------

#: The rows of Table 2, each with the body (index in ``MECH.bodies``) and
#: whether it is a linear or an angular partial velocity.
TABLE2_ROWS = (("v_A", 0, "v"), ("v_CM1", 1, "v"), ("v_CM2", 2, "v"), ("w_CM1", 1, "w"), ("w_CM2", 2, "w"))

#: Table 2 (partial velocities) as printed: row -> [k=1 (xdot), k=2 (gamma1dot), k=3 (gamma2dot)].
TABLE2 = {
    "v_A": [1 * i_hat, 0 * i_hat, 0 * i_hat],
    "v_CM1": [1 * i_hat, l1 / 2 * sm.cos(gamma1) * i_hat + l1 / 2 * sm.sin(gamma1) * j_hat, 0 * i_hat],
    "v_CM2": [1 * i_hat, l1 * sm.cos(gamma1) * i_hat + l1 * sm.sin(gamma1) * j_hat,
              l2 / 2 * sm.cos(gamma2) * i_hat + l2 / 2 * sm.sin(gamma2) * j_hat],
    "w_CM1": [0 * k_hat, 1 * k_hat, 0 * k_hat],
    "w_CM2": [0 * k_hat, 0 * k_hat, 1 * k_hat],
}


def derived_table2(mech: Mechanism = MECH):
    """Table 2 regenerated from the mechanism (paper eqs. 8-9).

    Returns
    -------
    dict
        Same keys and layout as :data:`TABLE2`.
    """
    v, w = partial_velocities(mech)
    out = {}
    for name, body, kind in TABLE2_ROWS:
        out[name] = list((v if kind == "v" else w)[body])
    return out
