"""Exercises of notebook 02 (the Gibbs-Appell equations): registry entries and their solutions.

Each entry computes its expected value at check time from the package or an analytic
formula; ``solution=`` is the code a student would write in the notebook (the instructor
copy inserts it between the answer cell and the check). See ``pendulum/exercises.py``.
"""
import math

import numpy as np

from pendulum.course.bank._common import paper as _paper
from pendulum.course.exercises import exercise

# 02 -- Gibbs-Appell equations (paper: eqs. 1, 14-21)

@exercise("02.1", "array", shape=(3, 3), rtol=1e-6, atol=1e-9,
          hint="M_kj = sum over bodies of m v^k . v^j + J w^k . w^j with the partial velocities of Table 2.",
          explanation=("Hanging, every partial velocity is horizontal; M_kj sums m v^k . v^j + J w^k "
                       ". w^j over the bodies (Table 2)."),
          solution="""
# Eq. (1)'s mass matrix with Table 1's values, hanging.
table1 = dict(zip(mech.params, pd.PAPER.as_tuple()))
answer_02_1 = np.array(M_eq1.subs(table1).subs({x: 0, g1: 0, g2: 0}), dtype=float)
""")
def _mass_matrix_hanging():
    """The mass matrix M(q) of the paper's system hanging at rest (x = gamma1 = gamma2 = 0), entries in kg, kg m, kg m^2."""
    import pendulum as pd

    # The generated model; tests/course/test_exercises.py holds it against M by hand from Table 2's
    # partial velocities (rods about their ends, bar 2's mass at B).
    return np.asarray(pd.mass_matrix(np.zeros(3), pd.PAPER), dtype=float)


@exercise("02.2", "expression",
          hint="only bar 2 moves with both gamma1dot (through B) and gamma2dot: m2 v_CM2^2 . v_CM2^3.",
          mistakes=((lambda: _coupling_entry() * 2, "twice too large: CM2 is at l2/2 from B"),),
          explanation=("Only bar 2 moves with both gamma1 (through B) and gamma2; its angular "
                       "velocity has no gamma1 part, so the entry is m2 v_CM2^2 . v_CM2^3."),
          solution="""
# Only bar 2 moves with both speeds: m2 v_CM2^2 . v_CM2^3 (its w^2 . w^3 is zero), from Table 2.
v_02_2, w_02_2 = partial_velocities(mech)
answer_02_2 = paper.tidy(m2 * v_02_2[2][1].dot(v_02_2[2][2]))
""")
def _coupling_entry():
    """The entry M[1, 2] of the mass matrix (coupling gamma1 and gamma2), in the symbols m_2, l_1, l_2, gamma_1, gamma_2."""
    from pendulum.symbolic.gibbs_appell import equations_of_motion

    # Eq. (1)'s mass matrix; tests/course/test_exercises.py holds it against the hand form
    # m2 (l1 cos g1, l1 sin g1) . (l2/2 cos g2, l2/2 sin g2) = m2 l1 l2 cos(g1 - g2) / 2.
    M, _ = equations_of_motion(2)
    return M[1, 2]
