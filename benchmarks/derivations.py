"""Cost of deriving the equations of motion: the package's routes against SymPy's own methods, in one run.

Run: ``python benchmarks/derivations.py``. Each derivation starts from scratch:
SymPy's cache is cleared first and the package's ``lru_cache`` is bypassed
through ``__wrapped__``; the mechanism descriptions are built once and not timed.
The times depend on the machine and its load; compare rows of one run only.

1. The paper's system (n = 2) by four routes: the paper's eq. 1 and the Gibbs
   function (``pendulum.symbolic.gibbs_appell.equations_of_motion``, both through
   ``GibbsAppellMethod``), Kane's and Lagrange's methods (``pendulum.symbolic.crosscheck``).
2. ``GibbsAppellMethod`` by both routes against ``KanesMethod`` on the same
   inputs (bodies, loads, speeds, constraints): the cart chain n = 1..3, the
   rolling disk with dependent speeds and the Chaplygin sleigh (the test
   systems of ``tests/example_systems.py``). Only ``form_equations`` /
   ``kanes_equations`` and the construction of the method are timed.
"""
import sys
from pathlib import Path

import sympy.physics.mechanics as me

from _timing import best_cold

from pendulum.symbolic import GibbsAppellMethod
from pendulum.symbolic.crosscheck import kane_equations, lagrange_equations
from pendulum.symbolic.gibbs_appell import equations_of_motion
from pendulum.symbolic.mechanism import cart_chain

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
from example_systems import chaplygin_sleigh, method_inputs, rolling_disk  # noqa: E402

ROUTES = {"eq. 1": lambda n: equations_of_motion.__wrapped__(n, "eq1"),
          "Gibbs function": lambda n: equations_of_motion.__wrapped__(n, "gibbs"),
          "Kane": lambda n: kane_equations.__wrapped__(n),
          "Lagrange": lambda n: lagrange_equations.__wrapped__(n)}



def _cart_chain_inputs(n):
    mech = cart_chain(n)
    u = list(me.dynamicsymbols(" ".join(f"u_{q.name}" for q in mech.q)))
    to_u = dict(zip(mech.qd, u))
    # KanesMethod wants the loads in the speeds (the dampers are written in q'); both get the same list.
    loads = [(where, me.msubs(vec, to_u)) for where, vec in mech.loads]
    return dict(frame=mech.N, q_ind=mech.q, u_ind=u, kd_eqs=[qd - uk for qd, uk in zip(mech.qd, u)],
                u_dependent=[], velocity_constraints=[], bodies=mech.rigid_bodies, loads=loads)


def _gibbs_appell(kw, route):
    def derive():
        GibbsAppellMethod(**kw).form_equations(route)
    return derive


def _kane(kw):
    def derive():
        km = me.KanesMethod(kw["frame"], q_ind=kw["q_ind"], u_ind=kw["u_ind"], kd_eqs=kw["kd_eqs"],
                            u_dependent=kw["u_dependent"], velocity_constraints=kw["velocity_constraints"])
        km.kanes_equations(kw["bodies"], kw["loads"])
    return derive


def paper_routes(n=2, repeat=3):
    cart_chain(n)
    print(f"the paper's system (n = {n}), best of {repeat}:")
    for name, derive in ROUTES.items():
        print(f"  {name:15s} {1000 * best_cold(lambda: derive(n), repeat):7.0f} ms")


def method_against_kane(repeat=3):
    systems = {f"cart chain n = {n}": _cart_chain_inputs(n) for n in (1, 2, 3)}
    systems["rolling disk (2 dep.)"] = method_inputs(rolling_disk())
    systems["Chaplygin sleigh (1 dep.)"] = method_inputs(chaplygin_sleigh(thrust=True))
    print(f"GibbsAppellMethod against KanesMethod on the same inputs, best of {repeat} [ms]:")
    print(f"  {'system':26s} {'GA partial':>10s} {'GA gibbs':>10s} {'Kane':>10s}")
    for name, kw in systems.items():
        row = [best_cold(_gibbs_appell(kw, "partial"), repeat), best_cold(_gibbs_appell(kw, "gibbs"), repeat),
               best_cold(_kane(kw), repeat)]
        print(f"  {name:26s} " + " ".join(f"{1000 * t:10.0f}" for t in row))


if __name__ == "__main__":
    paper_routes()
    method_against_kane()
