"""Where the paper's print disagrees with the derivation: one Erratum per slip, with its evidence."""
from __future__ import annotations

from dataclasses import dataclass


__all__ = ['Erratum', 'ERRATA', 'erratum', 'errata_table']

# -- Errata ----------------------------------------------------------------

@dataclass(frozen=True)
class Erratum:
    """One disagreement between the paper and the derived model.

    Attributes
    ----------
    key : str
        Short name tests and notebooks use.
    equation : str
        The paper's equation, table or figure.
    printed, derived, consequence : str
        What the paper prints, what the package derives, what follows.
    shown_in : str, optional
        The notebook whose cells demonstrate the row (each would fail if the
        erratum were not real).
    printed_tex, derived_tex, consequence_tex : str, optional
        The same three texts with the mathematics in LaTeX (``$...$``), for the
        notebooks' tables (:func:`pendulum.viz.tables.errata_markdown`); the plain
        texts above serve ``print`` and terminals.
    """

    key: str
    equation: str
    printed: str
    derived: str
    consequence: str
    shown_in: str = ""
    printed_tex: str = ""
    derived_tex: str = ""
    consequence_tex: str = ""


ERRATA = [
    Erratum(
        key="g",
        equation="Table 1",
        printed="g = 9.98 m/s^2",
        derived="g = 9.81 m/s^2 (standard gravity; 9.98 is not a value of g anywhere on Earth)",
        consequence="Likely a mistyped 9.81 (standard gravity 9.80665). The package keeps 9.98 in pendulum.PAPER so results "
                    "compare with the paper's; it changes the linearised poles by sqrt(9.98/9.81) - 1 = 0.9 %.",
        shown_in="00-the-system",
        printed_tex=r"$g = 9.98\ \mathrm{m/s^2}$",
        derived_tex=r"$g = 9.81\ \mathrm{m/s^2}$ (standard gravity; 9.98 is not a value of $g$ "
                    r"anywhere on Earth)",
        consequence_tex=r"Likely a mistyped 9.81 (standard gravity 9.80665). The package keeps 9.98 "
                        r"in `pendulum.PAPER` so results compare with the paper's; it changes the "
                        r"linearised poles by $\sqrt{9.98/9.81} - 1 = 0.9\,\%$.",
    ),
    Erratum(
        key="eq12-angular-acceleration",
        equation="(12), (13)",
        printed="terms gamma_dot * l/2 * cos(gamma) in the accelerations",
        derived="gamma_ddot * l/2 * cos(gamma): the tangential term has the angular acceleration",
        consequence="Typesetting only if the MATLAB code used the angular acceleration; as printed the "
                    "equations are dimensionally wrong (rad/s * m is a velocity).",
        shown_in="01-kinematics",
        printed_tex=r"terms $\dot\gamma\,\frac{l}{2}\cos\gamma$ in the accelerations",
        derived_tex=r"$\ddot\gamma\,\frac{l}{2}\cos\gamma$: the tangential term has the angular "
                    r"acceleration",
        consequence_tex=r"Typesetting only if the MATLAB code used the angular acceleration; as "
                        r"printed the equations are dimensionally wrong ($\mathrm{rad/s} \cdot "
                        r"\mathrm{m}$ is a velocity).",
    ),
    Erratum(
        key="eq13-l2-for-l1",
        equation="(13)",
        printed="gamma1_dot^2 * l2 * (-sin gamma1) in the x component of a_CM2",
        derived="gamma1_dot^2 * l1 * (-sin gamma1): the centripetal term of the joint B uses bar 1's length",
        consequence="Invisible with the paper's l1 = l2 = 1; wrong for bars of different length.",
        shown_in="01-kinematics",
        printed_tex=r"$\dot\gamma_1^2\, l_2\,(-\sin\gamma_1)$ in the $x$ component of $a_{CM2}$",
        derived_tex=r"$\dot\gamma_1^2\, l_1\,(-\sin\gamma_1)$: the centripetal term of the joint "
                    r"$B$ uses bar 1's length",
        consequence_tex=r"Invisible with the paper's $l_1 = l_2 = 1$; wrong for bars of different "
                        r"length.",
    ),
    Erratum(
        key="eq17-18-angular-acceleration",
        equation="(17), (18)",
        printed="H'_CM = J_CM * gamma_dot",
        derived="H'_CM = J_CM * gamma_ddot (eq. 15 itself says J * omega')",
        consequence="Typesetting; as printed, the bars' rotary inertia would drop out of the mass matrix "
                    "(M_gamma1gamma1 = m1 l1^2/4 + m2 l1^2 instead of m1 l1^2/3 + m2 l1^2) and come back as a "
                    "velocity term J gamma_dot of the wrong dimension (kg m^2/s, not N m).",
        shown_in="02-gibbs-appell-equations",
        printed_tex=r"$H'_{CM} = J_{CM}\,\dot\gamma$",
        derived_tex=r"$H'_{CM} = J_{CM}\,\ddot\gamma$ (eq. 15 itself says $J\omega'$)",
        consequence_tex=r"Typesetting; as printed, the bars' rotary inertia would drop out of the "
                        r"mass matrix ($M_{\gamma_1\gamma_1} = m_1 l_1^2/4 + m_2 l_1^2$ instead of $m_1 l_1^2/3 + "
                        r"m_2 l_1^2$) and come back as a velocity term $J\dot\gamma$ of the wrong "
                        r"dimension ($\mathrm{kg\,m^2/s}$, not $\mathrm{N\,m}$).",
    ),
    Erratum(
        key="eq21-tip-moment-arm",
        equation="(21)",
        printed="moment of the tip force about CM2: l2 * Fey * sin(pi - g2) + l2 * Fex * sin(pi/2 - g2)",
        derived="(l2/2) * (Fey sin g2 + Fex cos g2): the force acts at E, l2/2 from CM2",
        consequence="As printed, the generalized force of the tip load on gamma2 is 1.5 times the true "
                    "one (l2 + l2/2 instead of l2); it changes the all-parameters case (Figure 4b). "
                    "pendulum.analysis.printed_loads.paper_eq21_loads gives the paper-as-printed variant.",
        shown_in="02-gibbs-appell-equations (effect on Figure 4b: 04)",
        printed_tex=r"moment of the tip force about $CM_2$: $l_2 F_{ey}\sin(\pi - \gamma_2) + l_2 "
                    r"F_{ex}\sin(\pi/2 - \gamma_2)$",
        derived_tex=r"$\frac{l_2}{2}(F_{ey}\sin\gamma_2 + F_{ex}\cos\gamma_2)$: the force acts at "
                    r"$E$, $l_2/2$ from $CM_2$",
        consequence_tex=r"As printed, the generalized force of the tip load on $\gamma_2$ is 1.5 "
                        r"times the true one ($l_2 + l_2/2$ instead of $l_2$); it changes the "
                        r"all-parameters case (Figure 4b). `pendulum.analysis.printed_loads.paper_eq21_loads` gives "
                        r"the paper-as-printed variant.",
    ),
    Erratum(
        key="eq13-parentheses",
        equation="(13)",
        printed="16 opening and 14 closing parentheses: each component of a_CM2 opens one it never closes",
        derived="each component is the sum of all its terms (the only reading that balances; the corrected "
                "eq. 13 then equals the derivation)",
        consequence="Typesetting only.",
        shown_in="01-kinematics",
        printed_tex=r"16 opening and 14 closing parentheses: each component of $a_{CM2}$ opens one "
                    r"it never closes",
        derived_tex=r"each component is the sum of all its terms (the only reading that balances; "
                    r"the corrected eq. 13 then equals the derivation)",
        consequence_tex=r"Typesetting only.",
    ),
    Erratum(
        key="eq16-inertia-vector",
        equation="(16)",
        printed="J_CM = 1/12 * m * l^2 (k): the moment of inertia written as a vector along k",
        derived="J_CM = m l^2 / 12, a scalar (the central inertia dyadic is J k k), so H = J omega is a vector",
        consequence="Notation only; taken literally, neither (J k) . omega (a scalar) nor (J k) x omega (zero) "
                    "is the angular momentum.",
        shown_in="02-gibbs-appell-equations",
        printed_tex=r"$J_{CM} = \frac{1}{12} m l^2\,\mathbf{k}$: the moment of inertia written as a "
                    r"vector",
        derived_tex=r"$J_{CM} = m l^2/12$, a scalar (the central inertia dyadic is "
                    r"$J\,\mathbf{k}\mathbf{k}$), so $\vec H = J\vec\omega$ is a vector",
        consequence_tex=r"Notation only; taken literally, neither $(J\mathbf{k})\cdot\vec\omega$ (a "
                        r"scalar) nor $(J\mathbf{k})\times\vec\omega$ (zero) is the angular "
                        r"momentum.",
    ),
    Erratum(
        key="eq19-cart-reaction",
        equation="(19)",
        printed="sum M = 0 on the cart",
        derived="sum M = M1 + Ml1 on the cart: the reaction of motor 1 and spring-damper 1, which eq. (20) "
                "applies to bar 1 as -M1 - Ml1",
        consequence="None in eq. (1): the cart does not rotate (w_A^k = 0 for every k), so the couple does "
                    "no work and the rail takes it. It would matter for a base that can turn.",
        shown_in="02-gibbs-appell-equations",
        printed_tex=r"$\sum M = 0$ on the cart",
        derived_tex=r"$\sum M = M_1 + M_{l1}$ on the cart: the reaction of motor 1 and "
                    r"spring-damper 1, which eq. 20 applies to bar 1 as $-M_1 - M_{l1}$",
        consequence_tex=r"None in eq. 1: the cart does not rotate ($\vec w_A^{\,k} = 0$ for every "
                        r"$k$), so the couple does no work and the rail takes it. It would matter "
                        r"for a base that can turn.",
    ),
    Erratum(
        key="spring-damper-law",
        equation="Table 1, (20), (21)",
        printed="MI1, MI2 in eqs. (20)-(21) (M11, M12 in Table 1; bl1, kl1 in the text) with no law given",
        derived="package reading: Ml1 = k1 gamma1 + b1 gamma1_dot, Ml2 = k2 (gamma2 - gamma1) + "
                "b2 (gamma2_dot - gamma1_dot): each acts on its joint's relative angle and is relaxed "
                "when the chain hangs straight",
        consequence="An assumption, needed whenever k or b is non-zero (Figure 4b: k1 = 40, k2 = 20, "
                    "b1 = b2 = 5). The other reading, joint 2 acting on gamma2 alone, gives a "
                    "non-symmetric stiffness matrix: no potential energy, so not a spring between two bars.",
        shown_in="02-gibbs-appell-equations",
        printed_tex=r"$M_{l1}$, $M_{l2}$ in eqs. 20-21 (M11, M12 in Table 1; bl1, kl1 in the text) "
                    r"with no law given",
        derived_tex=r"package reading: $M_{l1} = k_1\gamma_1 + b_1\dot\gamma_1$, $M_{l2} = "
                    r"k_2(\gamma_2 - \gamma_1) + b_2(\dot\gamma_2 - \dot\gamma_1)$: each acts on "
                    r"its joint's relative angle and is relaxed when the chain hangs straight",
        consequence_tex=r"An assumption, needed whenever $k$ or $b$ is non-zero (Figure 4b: $k_1 = "
                        r"40$, $k_2 = 20$, $b_1 = b_2 = 5$). The other reading, joint 2 acting on "
                        r"$\gamma_2$ alone, gives a non-symmetric stiffness matrix: no potential "
                        r"energy, so not a spring between two bars.",
    ),
    Erratum(
        key="fig4a-initial-state",
        equation="Damped Free Fall, Figure 4a",
        printed="b1 = b2 = 0.7, no springs or loads; no initial state given (eq. 22 is for the "
                "all-parameters case)",
        derived="notebook 03 uses y0 = [1, pi - 0.2, pi, 0, 0, 0] (pendulum.analysis.energy.FREE_STATE): "
                "eq. (22)'s state with bar 1 tipped by 0.2 rad, released from rest; eq. (22) itself is an "
                "equilibrium (both bars upright), from which nothing would fall",
        consequence="Figure 4a cannot be reproduced curve by curve, only its claim: the motion converges "
                    "to hanging (energy decays as exp(2 Re(lambda) t) of the slowest linearised mode), "
                    "with the cart under the initial mass centre, not back at x = 1.",
        shown_in="03-free-and-damped-motion",
        printed_tex=r"$b_1 = b_2 = 0.7$, no springs or loads; no initial state given (eq. 22 is for "
                    r"the all-parameters case)",
        derived_tex=r"notebook 03 uses $y_0 = [1, \pi - 0.2, \pi, 0, 0, 0]$ "
                    r"(`pendulum.analysis.energy.FREE_STATE`): eq. 22's state with bar 1 tipped by 0.2 "
                    r"rad, released from rest; eq. 22 itself is an equilibrium (both bars upright), "
                    r"from which nothing would fall",
        consequence_tex=r"Figure 4a cannot be reproduced curve by curve, only its claim: the motion "
                        r"converges to hanging (energy decays as $e^{2\,\mathrm{Re}(\lambda) t}$ of "
                        r"the slowest linearised mode), with the cart under the initial mass "
                        r"centre, not back at $x = 1$.",
    ),
    Erratum(
        key="circle-centres",
        equation="Inverse dynamics, simulations 1 and 2, with eq. (23)",
        printed="end-effector circles of radius 0.5 centred (1 + sqrt2/2, +sqrt2/2) for gamma2 = pi/4 and "
                "(1 + sqrt2/2, -sqrt2/2) for gamma2 = 3 pi/4; no angular speed omega given",
        derived="eq. (23) with Table 2's convention puts the joint B, not E, on the circle centred (C1, 0); "
                "E = B + l2 (sin g2, -cos g2) then runs on circles centred (1 + sqrt2/2, -sqrt2/2) for "
                "pi/4 and (1 + sqrt2/2, +sqrt2/2) for 3 pi/4: the printed y signs are swapped",
        consequence="The package follows eq. (23) and the angles (pendulum.analysis.tracking.CircleTrajectory); "
                    "simulation 2 (3 pi/4) has bar 2 above its joint, which is what makes it the more "
                    "unstable case. omega is chosen (1 rad/s, angle = t) and can be changed.",
        shown_in="05-inverse-dynamics",
        printed_tex=r"end-effector circles of radius 0.5 centred $(1 + \frac{\sqrt2}{2}, "
                    r"+\frac{\sqrt2}{2})$ for $\gamma_2 = \pi/4$ and $(1 + \frac{\sqrt2}{2}, "
                    r"-\frac{\sqrt2}{2})$ for $\gamma_2 = 3\pi/4$; no angular speed $\omega$ given",
        derived_tex=r"eq. 23 with Table 2's convention puts the joint $B$, not $E$, on the circle "
                    r"centred $(C_1, 0)$; $E = B + l_2(\sin\gamma_2, -\cos\gamma_2)$ then runs on "
                    r"circles centred $(1 + \frac{\sqrt2}{2}, -\frac{\sqrt2}{2})$ for $\pi/4$ and "
                    r"$(1 + \frac{\sqrt2}{2}, +\frac{\sqrt2}{2})$ for $3\pi/4$: the printed $y$ "
                    r"signs are swapped",
        consequence_tex=r"The package follows eq. 23 and the angles "
                        r"(`pendulum.analysis.tracking.CircleTrajectory`); simulation 2 ($3\pi/4$) has bar "
                        r"2 above its joint, which is what makes it the more unstable case. "
                        r"$\omega$ is chosen (1 rad/s, angle $= t$) and can be changed.",
    ),
    Erratum(
        key="eq24-lqr-gain",
        equation="LQR section, eq. (24)",
        printed="Q = C * C' with C the controllability matrix, R = 1; K = [1 320.59 -347.43 4.05 6.75 -54.07]",
        derived="with C = ctrb(A, B), Q = C C' gives |K_x| = sqrt(Q_xx / R) ~ 1390 (the x column of A is "
                "zero, so the Riccati equation fixes K_x alone), not 1; C read as the output matrix of "
                "ss(A, B, eye(6), 0), i.e. Q = I, gives K = [1 306.71 -334.70 4.08 9.29 -58.71]: K_x exact, "
                "every sign, the angle gains within 4.3 %, xdot 0.6 %, gamma2dot 8.6 %, gamma1dot 38 %",
        consequence="No reading reproduces eq. (24) exactly. g = 9.81 moves the gains further away; no "
                    "single parameter 10 % off brings every entry within 10 % (a heavier cart or upper bar "
                    "fixes the angle gains but pushes gamma1dot's further off), nor do eqs. (17)-(18) as "
                    "typeset: the authors' model or linearisation differed in a way the paper does not "
                    "print. pendulum.lqr_gain uses Q = I, R = 1; the printed gain is "
                    "pendulum.analysis.lqr.PAPER_K. It too stabilises the package's model, and the two gains recover "
                    "nearly the same region of initial states.",
        shown_in="06-lqr",
        printed_tex=r"$Q = C C^T$ with $C$ the controllability matrix, $R = 1$; $K = [1,\ 320.59,\ "
                    r"-347.43,\ 4.05,\ 6.75,\ -54.07]$",
        derived_tex=r"with $C = \mathrm{ctrb}(A, B)$, $Q = C C^T$ gives $\lvert K_x\rvert = "
                    r"\sqrt{Q_{xx}/R} \approx 1390$ (the $x$ column of $A$ is zero, so the Riccati "
                    r"equation fixes $K_x$ alone), not 1; $C$ read as the output matrix of `ss(A, "
                    r"B, eye(6), 0)`, i.e. $Q = I$, gives $K = [1,\ 306.71,\ -334.70,\ 4.08,\ "
                    r"9.29,\ -58.71]$: $K_x$ exact, every sign, the angle gains within 4.3 %, $\dot "
                    r"x$ 0.6 %, $\dot\gamma_2$ 8.6 %, $\dot\gamma_1$ 38 %",
        consequence_tex=r"No reading reproduces eq. 24 exactly. $g = 9.81$ moves the gains further "
                        r"away; no single parameter 10 % off brings every entry within 10 % (a "
                        r"heavier cart or upper bar fixes the angle gains but pushes "
                        r"$\dot\gamma_1$'s further off), nor do eqs. 17-18 as typeset: the authors' "
                        r"model or linearisation differed in a way the paper does not print. "
                        r"`pendulum.lqr_gain` uses $Q = I$, $R = 1$; the printed gain is "
                        r"`pendulum.analysis.lqr.PAPER_K`. It too stabilises the package's model, and the "
                        r"two gains recover nearly the same region of initial states.",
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
             "consequence": r.consequence, "shown in": r.shown_in} for r in ERRATA]
