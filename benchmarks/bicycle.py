"""Cost of deriving the Whipple bicycle's equations: GibbsAppellMethod (both routes) against KanesMethod.

Run: ``python benchmarks/bicycle.py``. The same inputs for all three ways of
:data:`pendulum.symbolic.bicycle.DERIVATIONS`: each gets a freshly built model (:func:`whipple`, timed on its
own) and SymPy's cache cleared, so none profits from another's work; the linearization
(:func:`linear_coefficients`, the same code for all) is timed after each derivation. The times depend
on the machine and its load: compare the methods within one run.
"""
import time

import numpy as np
from sympy.core.cache import clear_cache

from pendulum.symbolic import bicycle


def _timed(fn, *args):
    start = time.perf_counter()
    out = fn(*args)
    return out, time.perf_counter() - start


def main(repeat=2):
    results = {}
    for method in bicycle.DERIVATIONS:
        build, derive, linearize = [], [], []
        for _ in range(repeat):
            clear_cache()
            model, t_build = _timed(bicycle.whipple)
            (mass_matrix, forcing), t_derive = _timed(bicycle.equations_of_motion, model, method)
            matrices, t_lin = _timed(bicycle.linear_coefficients, model, mass_matrix, forcing)
            build.append(t_build)
            derive.append(t_derive)
            linearize.append(t_lin)
        results[method] = matrices
        print(f"{method:14s} derivation {min(derive):6.2f} s   (model built in {min(build):5.2f} s, "
              f"linearized in {min(linearize):5.2f} s; best of {repeat})")
    reference = results[bicycle.DERIVATIONS[0]]
    for method in bicycle.DERIVATIONS[1:]:
        gap = max(np.abs(a - b).max() for a, b in zip(results[method], reference))
        print(f"largest difference of {method}'s M, C1, K0, K2 from {bicycle.DERIVATIONS[0]}'s: {gap:.1e}")


if __name__ == "__main__":
    main()
