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
   systems of ``tests/example_systems.py``), and the descriptions of
   ``pendulum.symbolic`` (the two-wheeled robot, the Furuta pendulum, the
   benchmark bicycle). Only ``form_equations`` / ``kanes_equations`` and the
   construction of the method are timed. The default route and Kane run in
   turn (A B A B ...), each from a cold cache, and the ratio is taken pair by
   pair (its median is quoted), so that a machine whose speed drifts during the
   run still compares them fairly.
"""
import statistics
import time
import sys
from pathlib import Path

import sympy.physics.mechanics as me

from _timing import best_cold

from sympy.core.cache import clear_cache

from pendulum.symbolic import GibbsAppellMethod
from pendulum.symbolic.bicycle import whipple
from pendulum.symbolic.crosscheck import kane_equations, lagrange_equations
from pendulum.symbolic.gibbs_appell import equations_of_motion
from pendulum.symbolic.furuta import furuta_pendulum
from pendulum.symbolic.mechanism import cart_chain
from pendulum.symbolic.robot import two_wheeled_robot

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
from example_systems import chaplygin_sleigh, method_inputs, rolling_disk  # noqa: E402

ROUTES = {"eq. 1": lambda n: equations_of_motion.__wrapped__(n, "partial"),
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


def _cold(fn):
    clear_cache()
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def method_against_kane(repeat=5, systems=None):
    """The default route (``"partial"``) and Kane in turn, ``repeat`` pairs; the Gibbs function route once."""
    if systems is None:
        systems = {f"cart chain n = {n}": _cart_chain_inputs(n) for n in (1, 2, 3)}
        systems["rolling disk (2 dep.)"] = method_inputs(rolling_disk())
        systems["Chaplygin sleigh (1 dep.)"] = method_inputs(chaplygin_sleigh(thrust=True))
        systems["two-wheeled robot"] = two_wheeled_robot().method_inputs()
        systems["Furuta pendulum"] = furuta_pendulum().method_inputs()
        systems["Whipple bicycle (3 dep.)"] = whipple().method_inputs()
    print(f"GibbsAppellMethod against KanesMethod on the same inputs [ms]; partial and Kane in turn, best of "
          f"{repeat}, and the median of the {repeat} pairwise ratios:")
    print(f"  {'system':26s} {'GA partial':>10s} {'Kane':>10s} {'partial/Kane':>13s} {'GA gibbs':>10s}")
    for name, kw in systems.items():
        pairs = [(_cold(_gibbs_appell(kw, "partial")), _cold(_kane(kw))) for _ in range(repeat)]
        ratio = statistics.median(a / b for a, b in pairs)
        gibbs = _cold(_gibbs_appell(kw, "gibbs")) if "bicycle" not in name else float("nan")
        print(f"  {name:26s} {1000 * min(a for a, _ in pairs):10.0f} {1000 * min(b for _, b in pairs):10.0f} "
              f"{ratio:13.2f} {1000 * gibbs:10.0f}")


if __name__ == "__main__":
    paper_routes()
    method_against_kane()
