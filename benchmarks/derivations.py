"""Cost of deriving the paper's equations of motion by four routes (moved here from notebook 02).

Run: ``python benchmarks/derivations.py``. Each route is derived from scratch:
SymPy's cache is cleared first and the package's ``lru_cache`` is bypassed
through ``__wrapped__``; the mechanism description (``cart_chain``) is shared and
not timed. Routes: the paper's eq. 1 and the Gibbs function
(``pendulum.symbolic.gibbs_appell.equations_of_motion``), Kane's and Lagrange's methods
(``pendulum.symbolic.crosscheck``). The times depend on the machine and its load.
"""
import time

from sympy.core.cache import clear_cache

from pendulum.symbolic.crosscheck import kane_equations, lagrange_equations
from pendulum.symbolic.gibbs_appell import equations_of_motion
from pendulum.symbolic.mechanism import cart_chain

ROUTES = {"eq. 1": lambda n: equations_of_motion.__wrapped__(n, "eq1"),
          "Gibbs function": lambda n: equations_of_motion.__wrapped__(n, "gibbs"),
          "Kane": lambda n: kane_equations.__wrapped__(n),
          "Lagrange": lambda n: lagrange_equations.__wrapped__(n)}


def main(n=2, repeat=3):
    cart_chain(n)
    for name, derive in ROUTES.items():
        times = []
        for _ in range(repeat):
            clear_cache()
            start = time.perf_counter()
            derive(n)
            times.append(time.perf_counter() - start)
        print(f"{name:15s} {1000 * min(times):6.0f} ms (best of {repeat})")


if __name__ == "__main__":
    main()
