"""Speed of the numerical model, each figure beside a naive baseline measured in the same run.

Run: ``python benchmarks/bench.py``. Targets: ``rhs`` at most 5 us a
call; the paper's all-parameters case over 20 s (RK45, rtol 1e-6, atol 1e-9)
under 40 ms; ``import pendulum`` plus building the numerical model under 1 s.
"""
import os
import subprocess
import sys
import tempfile
import time
import timeit

import numpy as np


def best(fn, number, repeat=7):
    return min(timeit.repeat(fn, number=number, repeat=repeat)) / number


def naive_rhs():
    """The obvious route: lambdify M and f, then numpy.linalg.solve per call."""
    import sympy as sm

    from pendulum.symbolic.gibbs_appell import equations_of_motion
    from pendulum.symbolic.mechanism import cart_chain

    mech = cart_chain(2)
    M, f = equations_of_motion(2)
    qs, us = sm.symbols("q0:3"), sm.symbols("u0:3")
    rep = dict(zip(mech.qd, us)) | dict(zip(mech.q, qs))
    args = [*qs, *us, *mech.inputs, *mech.params]
    Mf = sm.lambdify(args, M.xreplace(rep))
    ff = sm.lambdify(args, f.xreplace(rep))

    def rhs(t, y, p, L):
        a = (*y, *L, *p)
        return np.concatenate([y[3:], np.linalg.solve(Mf(*a), ff(*a).ravel())])

    return rhs


def in_subprocess(code, env):
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], check=True, env=env)
    return time.perf_counter() - start


def main():
    import pendulum as pd

    params = pd.PAPER.replace(b1=5, b2=5, k1=40, k2=20)
    loads = pd.Loads(M1=-15, M2=15, Me=15, Fex=10, Fey=-30)
    y = np.array([1.0, 3.0, 2.5, 0.1, -0.2, 0.3])
    naive = naive_rhs()
    p, L = params.as_tuple(), loads.as_tuple(params.n)

    t_naive = best(lambda: naive(0.0, y, p, L), 5000)
    t_public = best(lambda: pd.rhs(0.0, y, params, loads), 20000)
    fast = pd.model_for(2).rhs_function(params, loads)
    t_fast = best(lambda: fast(0.0, y), 20000)
    print("right-hand side, one state (us a call)")
    print(f"  naive lambdify + np.linalg.solve : {t_naive * 1e6:7.2f}")
    print(f"  pendulum.rhs (checked, public)   : {t_public * 1e6:7.2f}   ({t_naive / t_public:4.1f}x faster)")
    print(f"  rhs_function (what simulate uses): {t_fast * 1e6:7.2f}   ({t_naive / t_fast:4.1f}x faster)")
    # A callable load (each value it returns is checked): the LQR feedback of notebook 06.
    from pendulum.analysis.lqr import PAPER_K, feedback_loads

    fb = pd.model_for(2).rhs_function(params, feedback_loads(PAPER_K))
    t_fb = best(lambda: fb(0.0, y), 20000)
    print(f"  rhs_function, callable Fk (LQR)  : {t_fb * 1e6:7.2f}")

    N = 1600
    Y = np.tile(y[:, None], (1, N)) + np.linspace(0, 0.1, N)
    t_batch = best(lambda: pd.rhs(0.0, Y, params, loads), 200)
    print(f"  pendulum.rhs on a (6, {N}) batch : {t_batch * 1e6 / N:7.3f} per state ({t_batch * 1e3:.2f} ms a call)")

    from scipy.integrate import solve_ivp

    y0 = [1.0, np.pi, np.pi, 0, 0, 0]
    t_sim = best(lambda: pd.simulate(y0, (0, 20), params, loads, method="RK45", rtol=1e-6, atol=1e-9), 1, 5)
    t_sim_naive = best(lambda: solve_ivp(lambda t, s: naive(t, s, p, L), (0, 20), y0, method="RK45",
                                         rtol=1e-6, atol=1e-9), 1, 3)
    nfev = pd.simulate(y0, (0, 20), params, loads, method="RK45", rtol=1e-6, atol=1e-9).nfev
    print("\nall-parameters case, 20 s, RK45 rtol 1e-6 atol 1e-9 (ms)")
    print(f"  naive rhs in solve_ivp           : {t_sim_naive * 1e3:7.1f}")
    print(f"  pendulum.simulate                : {t_sim * 1e3:7.1f}   ({t_sim_naive / t_sim:4.1f}x faster, {nfev} rhs evaluations)")
    t_def = best(lambda: pd.simulate(y0, (0, 20), params, loads), 1, 3)
    print(f"  pendulum.simulate, defaults      : {t_def * 1e3:7.1f}   (DOP853, rtol = atol = 1e-10)")

    first_use = "import numpy as np, pendulum as pd; pd.rhs(0.0, np.zeros(6), pd.PAPER)"
    here = os.path.dirname(os.path.abspath(__file__))
    naive_build = (f"import sys; sys.path.insert(0, {here!r}); import numpy as np, bench, pendulum as pd\n"
                   "bench.naive_rhs()(0.0, np.zeros(6), pd.PAPER.as_tuple(), pd.Loads().as_tuple(2))")
    # Without the shipped source and with an empty cache, the model is derived and generated.
    no_shipped = ("import pathlib, pendulum.generated as m; m.SHIPPED = pathlib.Path('/nonexistent')\n"
                  + first_use)
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, PENDULUM_CACHE=cache)
        base = min(in_subprocess("pass", env) for _ in range(3))
        derive = min(in_subprocess(no_shipped, dict(env, PENDULUM_CACHE=tempfile.mkdtemp())) for _ in range(2))
        shipped = min(in_subprocess(first_use, env) for _ in range(3))
        naive_t = min(in_subprocess(naive_build, env) for _ in range(2))
    print("\nimport pendulum + build the model + first rhs call (s, Python start-up subtracted)")
    print(f"  naive: import SymPy, derive, lambdify  : {naive_t - base:6.3f}")
    print(f"  nothing shipped or cached (derive, generate): {derive - base:6.3f}")
    print(f"  fresh install (shipped generated source): {shipped - base:6.3f}   ({(naive_t - base) / (shipped - base):4.1f}x faster than naive)")


if __name__ == "__main__":
    main()
