"""The paper's printed equations (eqs. 2-7, 10-13, 16-21) typed as SymPy, slips included."""
from __future__ import annotations

from dataclasses import dataclass
import sympy as sm

from pendulum.symbolic.paper.symbols import i_hat, j_hat, k_hat, Fex, Fey, Fk, g, gamma1, gamma1d, gamma1dd, gamma2, gamma2d, gamma2dd, l1, l2, M1, m1, M2, m2, Me, Ml1, Ml2, xd, xdd

__all__ = ['Equation', 'EQUATIONS', 'equation', 'eq10', 'EQ13_LATEX', 'EQ13_RATES_ONLY']

# -- Printed equations -------------------------------------------------------

@dataclass(frozen=True)
class Equation:
    """One printed equation (or one quantity of a multi-line equation).

    Attributes
    ----------
    label : str
        The paper's equation number, e.g. ``"(12)"``.
    quantity : str
        Key for :func:`derived`, e.g. ``"a_CM1"``.
    latex : str
        The quantity's name in LaTeX.
    printed : Vector or Expr
        As printed (unit vectors ``(i), (j), (k)`` are ``N.x, N.y, N.z``).
    corrected : Vector or Expr or None
        The smallest edit of the print that agrees with the derivation, when
        the print is wrong; ``None`` when it is right.
    errata : tuple of str
        Keys of the rows of :data:`ERRATA` that explain the
        difference (empty when the print is right).
    """

    label: str
    quantity: str
    latex: str
    printed: object
    corrected: object = None
    errata: tuple = ()


def _a_cm1(rate):
    # eq. (12) with the tangential term's rate as given
    return ((xdd + rate * l1 / 2 * sm.cos(gamma1) + gamma1d**2 * l1 / 2 * (-sm.sin(gamma1))) * i_hat
            + (rate * l1 / 2 * sm.sin(gamma1) + gamma1d**2 * l1 / 2 * sm.cos(gamma1)) * j_hat)


def _a_cm2(rate1, rate2, l_centripetal):
    # eq. (13), parenthesised the only way that balances (see EQ13_LATEX)
    return ((xdd + rate1 * l1 * sm.cos(gamma1) + gamma1d**2 * l_centripetal * (-sm.sin(gamma1))
             + rate2 * l2 / 2 * sm.cos(gamma2) + gamma2d**2 * l2 / 2 * (-sm.sin(gamma2))) * i_hat
            + (rate1 * l1 * sm.sin(gamma1) + gamma1d**2 * l1 * sm.cos(gamma1)
               + rate2 * l2 / 2 * sm.sin(gamma2) + gamma2d**2 * l2 / 2 * sm.cos(gamma2)) * j_hat)


def _tip_moment(arm):
    # eq. (21)'s moment about CM2
    # unevaluated, so that the print is displayed as printed (SymPy would write sin(gamma2), cos(gamma2))
    return (-M2 - Ml2 + Me + arm * Fey * sm.sin(sm.pi - gamma2, evaluate=False)
            + arm * Fex * sm.sin(sm.pi / 2 - gamma2, evaluate=False)) * k_hat


#: Every printed equation of the paper's kinematics and kinetics (eqs. 2-7,
#: 11-13, 16-21), in the paper's order.
EQUATIONS = (
    Equation("(2)", "v_A", r"v_A", xd * i_hat + 0 * j_hat),
    Equation("(3)", "v_CM1", r"v_{CM1}",
             (xd + gamma1d * l1 / 2 * sm.cos(gamma1)) * i_hat + (gamma1d * l1 / 2 * sm.sin(gamma1)) * j_hat),
    Equation("(4)", "v_B", r"v_B",
             (xd + gamma1d * l1 * sm.cos(gamma1)) * i_hat + (gamma1d * l1 * sm.sin(gamma1)) * j_hat),
    Equation("(4)", "v_CM2", r"v_{CM2}",
             (xd + gamma1d * l1 * sm.cos(gamma1) + gamma2d * l2 / 2 * sm.cos(gamma2)) * i_hat
             + (gamma1d * l1 * sm.sin(gamma1) + gamma2d * l2 / 2 * sm.sin(gamma2)) * j_hat),
    Equation("(5)", "w_A", r"w_A", 0 * k_hat),
    Equation("(6)", "w_CM1", r"w_{CM1}", gamma1d * k_hat),
    Equation("(7)", "w_CM2", r"w_{CM2}", gamma2d * k_hat),
    Equation("(11)", "a_A", r"a_A", xdd * i_hat),
    Equation("(12)", "a_CM1", r"a_{CM1}", _a_cm1(gamma1d), _a_cm1(gamma1dd), ("eq12-angular-acceleration",)),
    Equation("(13)", "a_CM2", r"a_{CM2}", _a_cm2(gamma1d, gamma2d, l2), _a_cm2(gamma1dd, gamma2dd, l1),
             ("eq12-angular-acceleration", "eq13-l2-for-l1", "eq13-parentheses")),
    Equation("(16)", "J_CM1", r"J_{CM1}", sm.Rational(1, 12) * m1 * l1**2 * k_hat,
             sm.Rational(1, 12) * m1 * l1**2, ("eq16-inertia-vector",)),
    Equation("(16)", "J_CM2", r"J_{CM2}", sm.Rational(1, 12) * m2 * l2**2 * k_hat,
             sm.Rational(1, 12) * m2 * l2**2, ("eq16-inertia-vector",)),
    # J_CM from eq. (16) (its scalar part)
    Equation("(17)", "H'_CM1", r"H'_{CM1}", sm.Rational(1, 12) * m1 * l1**2 * gamma1d * k_hat,
             sm.Rational(1, 12) * m1 * l1**2 * gamma1dd * k_hat, ("eq17-18-angular-acceleration",)),
    Equation("(18)", "H'_CM2", r"H'_{CM2}", sm.Rational(1, 12) * m2 * l2**2 * gamma2d * k_hat,
             sm.Rational(1, 12) * m2 * l2**2 * gamma2dd * k_hat, ("eq17-18-angular-acceleration",)),
    Equation("(19)", "F_A", r"\sum F_{A}", Fk * i_hat + 0 * j_hat),
    Equation("(19)", "M_A", r"\sum M_{A}", 0 * k_hat, (M1 + Ml1) * k_hat, ("eq19-cart-reaction",)),
    Equation("(20)", "F_CM1", r"\sum F_{CM1}", 0 * i_hat - m1 * g * j_hat),
    Equation("(20)", "M_CM1", r"\sum M_{CM1}", (M2 + Ml2 - M1 - Ml1) * k_hat),
    Equation("(21)", "F_CM2", r"\sum F_{CM2}", Fex * i_hat + (Fey - m2 * g) * j_hat),
    Equation("(21)", "M_CM2", r"\sum M_{CM2}", _tip_moment(l2), _tip_moment(l2 / 2), ("eq21-tip-moment-arm",)),
)

EQ13_RATES_ONLY = _a_cm2(gamma1dd, gamma2dd, l2)
"""Eq. (13) with only the rates corrected (``gamma_dot -> gamma_ddot``): still
wrong by the ``l2``-for-``l1`` slip of erratum ``eq13-l2-for-l1``."""

#: Eq. (13) as printed in the paper's LaTeX source, verbatim; its parentheses
#: do not balance (erratum ``eq13-parentheses``).
EQ13_LATEX = (
    r"a_{CM2} = (\ddot{x} + \dot{\gamma}_{[1]} * l1 * \cos(\gamma_{[1]}) + \dot{\gamma}_{[1]}^2 * l2 * "
    r"(-\sin(\gamma_{[1]})) + (\dot{\gamma}_{[2]} * l2/2 * \cos(\gamma_{[2]}) + \dot{\gamma}_{[2]}^2 * "
    r"l2/2 * (-\sin(\gamma_{[2]})))(i) + (\dot{\gamma}_{[1]} * l1 * \sin(\gamma_{[1]}) + "
    r"\dot{\gamma}_{[1]}^2 * l1 * \cos(\gamma_{[1]}) + \dot{\gamma}_{[2]} * l2/2 * \sin(\gamma_{[2]}) + "
    r"(\dot{\gamma}_{[2]}^2 * l2/2 * \cos(\gamma_{[2]}))(j)"
)


def equation(quantity):
    """The :class:`Equation` for ``quantity`` (a key such as ``"a_CM1"``)."""
    for eq in EQUATIONS:
        if eq.quantity == quantity:
            return eq
    raise ValueError(f"no printed equation for quantity {quantity!r}; "
                     f"quantities: {[e.quantity for e in EQUATIONS]}")


def eq10(a_base, alpha, omega, rho):
    """Eq. (10) as printed: acceleration of a point at ``rho`` from a base point of the same body.

    Parameters
    ----------
    a_base : Vector
        Acceleration of the base point (the paper writes ``a_G``).
    alpha, omega : Vector
        Angular acceleration and velocity of the body.
    rho : Vector
        Position of the point relative to the base point.

    Returns
    -------
    Vector
    """
    return a_base + alpha.cross(rho) + omega.cross(omega.cross(rho))
