"""What the general numerical model costs: ``MultibodyModel`` beside the package's generated cart-chain code.

Run: ``python benchmarks/multibody.py``. The same cart with two bars (the paper's
Table 1) through ``GibbsAppellMethod`` and ``MultibodyModel`` (``lambdify`` with
common subexpressions, ``numpy.linalg.solve``) and through ``pendulum.rhs`` (the
generated straight-line code with its unrolled solve), timed in the same run;
then one simulation of each. The times depend on the machine and its load.
"""
import time

import numpy as np

import pendulum as pd
from pendulum.multibody import MultibodyModel
from pendulum.symbolic.gibbs_appell import gibbs_appell_method
from pendulum.symbolic.mechanism import cart_chain


def _best(fn, calls, repeat=3):
    best = np.inf
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        best = min(best, (time.perf_counter() - start) / calls)
    return best


def main():
    mech = cart_chain(2)
    s, p = mech.symbols, pd.PAPER
    constants = {s["g"]: p.g, s["ma"]: p.ma}
    constants |= {s[k][i]: getattr(p, k)[i] for k in "mlkb" for i in range(2)}
    constants |= {x: 0.0 for x in mech.inputs if x != s["Fk"]}
    start = time.perf_counter()
    ga, _ = gibbs_appell_method(mech)
    model = MultibodyModel(ga, constants, inputs=[s["Fk"]])
    print(f"GibbsAppellMethod + MultibodyModel built in {time.perf_counter() - start:.2f} s")
    y = np.array([0.0, 2.0, 1.0, 0.0, 0.0, 0.0])
    assert np.allclose(model.rhs(0.0, y), pd.rhs(0.0, y, p), rtol=1e-12, atol=1e-12)
    general, generated = _best(lambda: model.rhs(0.0, y), 2000), _best(lambda: pd.rhs(0.0, y, p), 2000)
    print(f"one right-hand side: MultibodyModel {1e6 * general:6.1f} us, pendulum.rhs {1e6 * generated:6.1f} us")
    import scipy.integrate  # noqa: F401  (its first import, 0.4 s, is not the model's cost)

    for name, run in (("MultibodyModel", lambda: model.simulate(y, (0.0, 20.0))),
                      ("pendulum.simulate", lambda: pd.simulate(y, (0.0, 20.0), p))):
        start = time.perf_counter()
        sol = run()
        print(f"20 s of free motion, {name:17s}: {time.perf_counter() - start:5.2f} s, {sol.nfev} evaluations")


if __name__ == "__main__":
    main()
