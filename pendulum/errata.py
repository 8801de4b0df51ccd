"""Where the paper's printed equations and values disagree with the derived model.

Each :class:`Erratum` says which equation, what is printed, what the code
derives, and what follows. Notebooks show :data:`ERRATA` as a table and prove
each row with a cell that would fail if the erratum were not real; tests refer
to rows by ``key``. Where an erratum changes a simulation, the paper-as-printed
variant is offered by an explicit function here (for example
:func:`paper_eq21_loads`), never by a hidden switch in the model.
"""
from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Erratum", "ERRATA", "erratum", "errata_table", "paper_eq21_loads"]


@dataclass(frozen=True)
class Erratum:
    """One disagreement between the paper and the derived model."""

    key: str
    equation: str
    printed: str
    derived: str
    consequence: str


ERRATA = [
    Erratum(
        key="g",
        equation="Table 1",
        printed="g = 9.98 m/s^2",
        derived="g = 9.81 m/s^2 (standard gravity; 9.98 is not a value of g anywhere on Earth)",
        consequence="Likely a transposition typo. The package keeps 9.98 in pendulum.PAPER so results "
                    "compare with the paper's; it changes the linearised poles by sqrt(9.98/9.81) - 1 = 0.9 %.",
    ),
    Erratum(
        key="eq12-angular-acceleration",
        equation="(12), (13)",
        printed="terms gamma_dot * l/2 * cos(gamma) in the accelerations",
        derived="gamma_ddot * l/2 * cos(gamma): the tangential term has the angular acceleration",
        consequence="Typesetting only if the MATLAB code used the angular acceleration; as printed the "
                    "equations are dimensionally wrong (rad/s * m is a velocity).",
    ),
    Erratum(
        key="eq13-l2-for-l1",
        equation="(13)",
        printed="gamma1_dot^2 * l2 * (-sin gamma1) in the x component of a_CM2",
        derived="gamma1_dot^2 * l1 * (-sin gamma1): the centripetal term of the joint B uses bar 1's length",
        consequence="Invisible with the paper's l1 = l2 = 1; wrong for bars of different length.",
    ),
    Erratum(
        key="eq17-18-angular-acceleration",
        equation="(17), (18)",
        printed="H'_CM = J_CM * gamma_dot",
        derived="H'_CM = J_CM * gamma_ddot (eq. 15 itself says J * omega')",
        consequence="Typesetting; with gamma_dot the bars' rotary inertia would act as a damper.",
    ),
    Erratum(
        key="eq21-tip-moment-arm",
        equation="(21)",
        printed="moment of the tip force about CM2: l2 * Fey * sin(pi - g2) + l2 * Fex * sin(pi/2 - g2)",
        derived="(l2/2) * (Fey sin g2 + Fex cos g2): the force acts at E, l2/2 from CM2",
        consequence="As printed, the generalized force of the tip load on gamma2 is 1.5 times the true "
                    "one (l2 + l2/2 instead of l2); it changes the all-parameters case (Figure 4b). "
                    "pendulum.errata.paper_eq21_loads gives the paper-as-printed variant.",
    ),
]


def erratum(key):
    """The :class:`Erratum` with this ``key``."""
    for row in ERRATA:
        if row.key == key:
            return row
    raise ValueError(f"no erratum with key {key!r}; keys: {[r.key for r in ERRATA]}")


def errata_table():
    """The errata as a list of dicts (for ``pandas``-free display in a notebook)."""
    return [{"equation": r.equation, "printed": r.printed, "derived": r.derived,
             "consequence": r.consequence} for r in ERRATA]


def paper_eq21_loads(loads, params):
    """The paper-as-printed reading of eq. (21): the same loads plus the extra couple on bar 2.

    The paper adds the moment ``l2 (Fey sin g2 + Fex cos g2)`` to bar 2's wrench
    at CM2, where the force at E has the arm ``l2/2``; the difference is a couple
    ``(l2/2) (Fey sin g2 + Fex cos g2)`` on bar 2, added here to ``Me``.

    Parameters
    ----------
    loads : Loads
    params : Parameters

    Returns
    -------
    Loads
    """
    import dataclasses

    import numpy as np

    from .parameters import evaluate_loads

    half = params.l2 / 2
    base = loads

    def Me(t, y):
        _, _, _, me, fex, fey = evaluate_loads(base.as_tuple(), t, y)
        return me + half * (fey * np.sin(y[2]) + fex * np.cos(y[2]))

    return dataclasses.replace(loads, Me=Me)
