"""The paper as printed: its tables and equations typed as SymPy, and its errata against the derivation.

Notebooks 00-02 and ``tests/symbolic/test_paper.py`` hold the printed text against the
model the package derives (:func:`derived`), so the printed text is typed once,
here. Each expression keeps the paper's slips; where a slip is a row of
:data:`ERRATA`, :data:`EQUATIONS` also holds the *minimal* correction of the
print, so that a check can show both that the print disagrees with the
derivation and that the corrected print agrees with it.

The symbols are those of :func:`pendulum.symbolic.mechanism.cart_chain` for ``n = 2``
(the paper's ``gamma_[1]`` is ``gamma_1``, its unit vectors ``(i), (j), (k)``
are ``N.x, N.y, N.z``). The paper's spring-damper torques ``MI1, MI2`` (eqs.
20-21) are the symbols :data:`Ml1`, :data:`Ml2`; the package's reading of them
is :data:`SPRING_DAMPER` (the paper does not print one; see the erratum
``spring-damper-law``).

Each :class:`Erratum` says which equation, what is printed, what the code
derives, and what follows. Notebooks show :data:`ERRATA` as a table and prove
each row with a cell that would fail if the erratum were not real; tests refer
to rows by ``key``. Where an erratum changes a simulation, the paper-as-printed
variant is offered by an explicit function (for example
:func:`pendulum.analysis.printed_loads.paper_eq21_loads`), never by a hidden switch in the model.

Importing this module imports SymPy (``import pendulum`` alone does not).

The package is split by concept: :mod:`.symbols`, :mod:`.tables`, :mod:`.printed`,
:mod:`.derived`, :mod:`.compare`, :mod:`.errata`; everything is importable from
here.
"""
from pendulum.symbolic.paper.symbols import *  # noqa: F401,F403
from pendulum.symbolic.paper.tables import *  # noqa: F401,F403
from pendulum.symbolic.paper.printed import *  # noqa: F401,F403
from pendulum.symbolic.paper.derived import *  # noqa: F401,F403
from pendulum.symbolic.paper.compare import *  # noqa: F401,F403
from pendulum.symbolic.paper.errata import *  # noqa: F401,F403
from pendulum.symbolic.paper.symbols import (Fex, Fey, Fk, M1, M2, Me, b1, b2, g, gamma1, gamma1d, gamma1dd,  # noqa: F401
                                              gamma2, gamma2d, gamma2dd, k1, k2, l1, l2, m1, m2, x, xd, xdd)

__all__ = ['MECH', 'N', 'SPRING_DAMPER', 'ABSOLUTE_SPRING_DAMPER', 'Ml1', 'Ml2', 'TABLE1', 'table1_rows', 'TABLE2', 'TABLE2_ROWS', 'derived_table2', 'Equation', 'EQUATIONS', 'equation', 'derived', 'derived_wrenches', 'eq1_terms', 'wrench_route_forces', 'inertia_route_forces', 'term_units', 'eq10', 'EQ13_LATEX', 'EQ13_RATES_ONLY', 'tidy', 'components', 'difference', 'agrees', 'Erratum', 'ERRATA', 'erratum', 'errata_table']
