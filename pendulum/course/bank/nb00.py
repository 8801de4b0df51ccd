"""Exercises of notebook 00 (the system): registry entries and their solutions.

Each entry computes its expected value at check time from the package or an analytic
formula; ``solution=`` is the code a student would write in the notebook (the instructor
copy inserts it between the answer cell and the check). See ``pendulum/exercises.py``.
"""
import math

import numpy as np

from pendulum.course.bank._common import paper as _paper
from pendulum.course.exercises import exercise

# 00 -- the system (paper: Model, Table 1, Figure 1)

_M1_00 = 5.0  # [N m], the motor torque of exercise 00.1


@exercise("00.1", "choice", choices=("+x", "-x", "stays"),
          hint="bar 1 receives -M1 (eq. 20): which way does it start to turn, and where does its mass go? "
               "Then: which horizontal external force acts on cart + bars together?",
          mistakes=((lambda: "-x", "that is the way bar 1's centre goes (it receives -M1 and turns clockwise, "
                                   "towards -x); no horizontal external force acts, so the mass centre stays "
                                   "and the cart moves the other way"),
                    (lambda: "stays", "the torque is internal, so the mass centre stays; the parts do not: "
                                      "bar 1 swings one way and the cart goes the other")),
          explanation="M1 acts between the cart and bar 1: bar 1 receives -M1 and starts to turn clockwise, "
                      "its centre towards -x. Nothing pushes the system horizontally (Fk = Fex = 0), so the "
                      "mass centre does not accelerate along x, and the cart starts towards +x.",
          solution="""
# Bar 1 receives -M1 (eq. 20) and swings clockwise, towards -x; horizontal momentum stays zero
# (no horizontal external force), so the cart goes the other way. By running: the accelerations
# at the first instant, hanging at rest with M1 = 5 N m.
xdd, g1dd, g2dd = pd.rhs(0.0, pd.hanging(), pd.PAPER, pd.Loads(M1=5.0))[3:]
assert g1dd < 0  # bar 1 starts clockwise
answer_00_1 = "+x" if xdd > 0 else "-x"
""")
def _cart_under_motor_one():
    """Hanging at rest, motor 1 switched on (M1 = 5 N m, nothing else): which way does the cart start to move?"""
    import pendulum as pd

    # The package's equations of motion at the first instant; tests/course/test_exercises.py holds the
    # direction against the hand mass matrix and the momentum balance sum m_i a_x,i = 0.
    xdd = pd.rhs(0.0, pd.hanging(), pd.PAPER, pd.Loads(M1=_M1_00))[3]
    return "stays" if abs(xdd) < 1e-12 else ("+x" if xdd > 0 else "-x")


@exercise("00.2", "number", unit="kg m^2", rtol=1e-6,
          hint="eq. 16 gives J about the centre of mass; move it to the end with the parallel-axis theorem.",
          mistakes=((lambda: _paper().m1 * _paper().l1 ** 2 / 12,
                     "that is J about the centre of mass (eq. 16): add m1 (l1/2)^2 (parallel axes)"),
                    (lambda: _paper().m1 * _paper().l1 ** 2 / 4,
                     "that treats the bar as a point mass at its centre: add its own J = m1 l1^2 / 12")),
          explanation=("A bar turning about its end: its own J about the centre (eq. 16, m l^2/12) "
                       "plus its mass at the centre's distance l/2 (parallel axes): m l^2/3."),
          solution="""
# Eq. 16 gives J about the centre; the parallel-axis theorem moves it to the end A.
answer_00_2 = pd.PAPER.m1 * pd.PAPER.l1**2 / 12 + pd.PAPER.m1 * (pd.PAPER.l1 / 2) ** 2
""")
def _bar_inertia_about_end():
    """Moment of inertia of bar 1 about its end A (the joint with the cart)."""
    # Analytic: J_CM = m l^2 / 12 (eq. 16) plus m (l/2)^2; tests/course/test_exercises.py
    # holds it against the one-bar model's mass matrix.
    p = _paper()
    return p.m1 * p.l1 ** 2 / 12 + p.m1 * (p.l1 / 2) ** 2
