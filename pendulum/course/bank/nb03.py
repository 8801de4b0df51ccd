"""Exercises of notebook 03 (free and damped motion): registry entries and their solutions.

Each entry computes its expected value at check time from the package or an analytic
formula; ``solution=`` is the code a student would write in the notebook (the instructor
copy inserts it between the answer cell and the check). See ``pendulum/exercises.py``.
"""
import math

import numpy as np

from pendulum.course.bank._common import paper as _paper
from pendulum.course.design import InvalidDesign, Requirement, Specification
from pendulum.course.exercises import exercise

# 03 -- free and damped motion (paper: Damped free fall, Figure 4a)

_Y03 = (0.0, math.pi / 2, 0.0, 0.0, 0.0, 0.0)


@exercise("03.1", "number", unit="J", rtol=1e-6, atol=1e-9,
          hint="E = T + V with V = 0 at the rail's height; at rest T = 0; g = 9.98 in Table 1.",
          mistakes=((lambda: _energy_at_rest() * 9.81 / _paper().g,
                     "you used g = 9.81: Table 1 prints g = 9.98 (see the errata), use pendulum.PAPER.g"),),
          explanation=("At rest T = 0. Bar 1 horizontal puts CM1 at the rail's height; CM2 hangs l2/2"
                       " below B: E = V = -m2 g l2 / 2."),
          solution="""
# At rest T = 0. CM1 is at the rail's height (bar 1 horizontal), CM2 l2/2 below B: V = -m2 g l2 / 2.
answer_03_1 = -p.m2 * p.g * p.l2 / 2
# Check by running: the package's energy of that state.
assert np.isclose(answer_03_1, pd.energy(np.array([0.0, np.pi / 2, 0.0, 0.0, 0.0, 0.0]), p))
""")
def _energy_at_rest():
    """Energy of the state at rest with bar 1 horizontal (gamma1 = pi/2) and bar 2 hanging (gamma2 = 0)."""
    import pendulum as pd

    # The package's energy; tests/course/test_exercises*.py hold it against the hand value
    # -m2 g l2 / 2 (T = 0, CM1 at the rail's height, CM2 l2/2 below it).
    return float(pd.energy(np.array(_Y03), pd.PAPER))


_Y03_2 = (0.0, math.pi / 2, math.pi / 2, 0.0, 0.0, 0.0)


@exercise("03.2", "number", unit="J", rtol=1e-4,
          hint="the dampers take everything between the start and where the motion ends; "
               "the cart's momentum is conserved (no horizontal force) and starts at zero.",
          explanation=("No horizontal external force and no initial momentum: the motion can only die"
                       " out hanging at rest (wherever the cart is), so the dampers take E(start) - "
                       "E(hanging)."),
          solution="""
# No horizontal external force: the momentum stays 0, so the motion ends hanging at rest
# (E = E_rest wherever the cart is); the dampers took all the energy in between.
y_flat = np.array([0.0, np.pi / 2, np.pi / 2, 0.0, 0.0, 0.0])
answer_03_2 = float(pd.energy(y_flat, p)) - E_rest
# Check by running: the dampers' work over 60 s (the energy above rest decays like exp(-0.38 t)).
p_damped = p.replace(b1=0.7, b2=0.7)
run_03_2 = pd.simulate(y_flat, (0, 60), p_damped, dense_output=True)
assert np.isclose(energy_balance(run_03_2, p_damped).dissipated[-1], answer_03_2, rtol=1e-6)
""")
def _energy_dissipated():
    """Energy the dampers (b1 = b2 = 0.7) dissipate, from both bars horizontal at rest until the motion dies out."""
    import pendulum as pd

    # Conservation law: total horizontal momentum stays zero, so the motion ends
    # hanging at rest; everything in between went into the dampers.
    return float(pd.energy(np.array(_Y03_2), pd.PAPER) - pd.energy(pd.hanging(), pd.PAPER))


# 03, continued -- notebook 03's exercises at its end (issue 8)

def _mass_centre_x(y, params, bodies=("A", "CM1", "CM2")):
    """x of the mass centre of ``bodies`` (cart A, bars' CM1, CM2) from the package's positions."""
    import pendulum as pd

    pts = pd.positions(np.asarray(y, dtype=float)[:3], params)
    masses = {"A": params.ma, "CM1": params.m1, "CM2": params.m2}
    return float(sum(masses[b] * pts[b][0] for b in bodies) / sum(masses[b] for b in bodies))


@exercise("03.3", "number", unit="m", rtol=1e-3, atol=1e-6,
          hint="no horizontal external force acts and the momentum starts at zero: the mass centre x_G "
               "stays put; where is it relative to the cart once both bars hang at rest?",
          mistakes=((lambda: _Y03_2[0], "the cart does not come back to where it started: the dampers are "
                                        "internal, so it is the mass centre x_G that stays put"),
                    (lambda: _mass_centre_x(_Y03_2, _paper(), ("CM1", "CM2")),
                     "that is the mass centre of the bars alone: the cart's mass counts too")),
          explanation=("Horizontal momentum stays zero, so the mass centre x_G does not move; hanging"
                       " at rest, every centre is under the cart, which therefore ends at x_G(0)."),
          solution="""
# Horizontal momentum is conserved (zero at rest): the mass centre stays at x_G(0), and
# hanging at rest every mass centre is under the cart, so the cart ends at x_G(0).
y_flat = np.array([0.0, np.pi / 2, np.pi / 2, 0.0, 0.0, 0.0])
answer_03_3 = float(mass_centre_x(y_flat, p))
# Check by running: the cart after 60 s of damped motion.
assert abs(pd.simulate(y_flat, (0, 60), p.replace(b1=0.7, b2=0.7)).y[0, -1] - answer_03_3) < 1e-3
""")
def _cart_final_position():
    """Where the cart comes to rest, x [m], after the damped motion (b1 = b2 = 0.7) from both bars horizontal at rest with the cart at x = 0."""
    # Conservation of horizontal momentum (zero at rest): x_G(t) = x_G(0). Hanging at
    # rest, every mass centre is under the cart, so the cart ends at x_G(0).
    # tests/course/test_exercises_03_04.py holds it against the hand formula and a simulation.
    return _mass_centre_x(_Y03_2, _paper())


# 03.4 -- a design exercise (pendulum.course.design): an integrator setting for the free motion of section 2.

_HORIZON03 = 5.0       # [s], notebook 03's T_WORK: before the motion amplifies rounding into the result
_DRIFT03 = 1e-6        # the energy-drift target, max |E - E(0)| / (E(0) - E_rest)
_BUDGET03 = 5000       # right-hand-side evaluations allowed
_CAP03 = 4 * _BUDGET03  # the run stops here: a setting this costly fails the budget whatever its drift
_RTOL03 = (1e-13, 1e-2)
_METHODS03 = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")


class _Costly(Exception):
    pass


def _design_setting(design):
    """``(method, rtol, atol)`` from a student's design, checked."""
    try:
        method, rtol, atol = design
    except (TypeError, ValueError):
        raise InvalidDesign("answer_03_4 must be a triple (method, rtol, atol): method one of "
                            f"{', '.join(_METHODS03)}, rtol and atol numbers") from None
    if method not in _METHODS03:
        raise InvalidDesign(f"the method must be one of {', '.join(_METHODS03)}, got {method!r}")
    try:
        rtol, atol = float(rtol), float(atol)
    except (TypeError, ValueError):
        raise InvalidDesign("rtol and atol must be numbers") from None
    low, high = _RTOL03
    for name, value in (("rtol", rtol), ("atol", atol)):
        if not (math.isfinite(value) and low <= value <= high):
            raise InvalidDesign(f"{name} must be a number in [{low:g}, {high:g}], got {value!r}")
    return method, rtol, atol


def _run_03_4(design):
    """The free motion from FREE_STATE over 5 s with the design's setting: its energy drift and its cost."""
    from scipy.integrate import solve_ivp

    import pendulum as pd
    from pendulum.analysis.energy import FREE_STATE
    from pendulum.model import model_of

    method, rtol, atol = _design_setting(design)
    p = pd.PAPER
    y0 = np.array(FREE_STATE)
    rhs = model_of(p).rhs_function(p)
    count = [0]

    def counted(t, y):
        count[0] += 1
        if count[0] > _CAP03:
            raise _Costly
        return rhs(t, y)

    try:
        sol = solve_ivp(counted, (0.0, _HORIZON03), y0, method=method, rtol=rtol, atol=atol)
    except _Costly:
        # Stopped unfinished: the drift is not measured, the cost already fails the budget four times over.
        return {"nfev": count[0], "drift": math.nan}
    E0, rest = float(pd.energy(y0, p)), float(pd.energy(pd.hanging(), p))
    drift = float(np.abs(pd.energy(sol.y, p) - E0).max() / (E0 - rest)) if sol.status == 0 else math.inf
    return {"drift": drift, "nfev": count[0]}


@exercise("03.4", "design",
          unit="(method, rtol, atol): a solve_ivp method and its tolerances",
          hint=("read section 2's table: which settings drift by less than 1e-6 in 5 s, and which of them cost "
                "fewer than 5000 evaluations? A higher-order method buys digits cheaper."),
          explanation=("Any setting that meets both bounds is right. SciPy's defaults (RK45, 1e-3) are cheap but "
                       "lose 2 % of the energy; DOP853 at rtol = 1e-12 keeps it to 1e-11 but costs about 9000 "
                       "evaluations. DOP853 at rtol = 1e-8, atol = 1e-10 drifts by about 1e-8 for about 3500; RK45 "
                       "at 1e-7 meets the target too, just."),
          solution="""
# Section 2's table: DOP853 at rtol = 1e-8 drifts ~1e-8 in 5 s for ~3500 evaluations, inside both bounds.
answer_03_4 = ("DOP853", 1e-8, 1e-10)
""")
def _tolerance_design_spec():
    """Pick an integrator and tolerances: the free motion's energy drift over 5 s <= 1e-6, in <= 5000 evaluations."""
    # The specification is the expected value (pendulum.course.design): the check integrates the design;
    # tests/course/test_design_03_04.py holds each requirement against settings known to miss it.
    return Specification(
        task=("an integrator setting (method, rtol, atol) for notebook 03's free motion from FREE_STATE over 5 s, "
              "drift = max |E - E(0)| / (E(0) - E_rest)"),
        answer="(method, rtol, atol)", run=_run_03_4,
        requirements=(Requirement("energy drift", "drift", _DRIFT03, "not accurate enough"),
                      Requirement("right-hand-side evaluations", "nfev", _BUDGET03, "too costly")),
        example=("DOP853", 1e-8, 1e-10))
