"""Swing-up plans kept as data: written once from a cold :func:`~pendulum.analysis.swingup.swing_up`, rebuilt in milliseconds.

Planning the triple cold takes about 20 s, too long for a notebook that must
run in seconds. :func:`store` writes what rebuilds the plan to
``pendulum/analysis/data/<name>_plan.npz``: the cart path's coefficients and
duration, the BVP's mesh, states and state derivatives (its spline is the
cubic Hermite interpolant of those), the limits, the parameters, the durations
the search tried, and the time-varying LQR gains for the default weights. The
file also records the generated model's key; :func:`stored_plan` refuses a
file whose key, parameters or format differ from the current package and says
which command re-makes it::

    python -m pendulum.analysis.stored_plans triple

``tests/analysis/test_swingup.py`` plans the triple cold and checks the stored
plan against it.

The same way, :func:`store_catch_run` keeps a catch run of 100 perturbed plants
(:data:`CATCH_RUNS`, minutes of simulation) that :func:`stored_catch_run` reads
back for notebook 08::

    python -m pendulum.analysis.stored_plans catch-paper
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pendulum.analysis.cart_input import CartPath
from pendulum.analysis.swingup import BVPResult, SwingUp, swing_up
from pendulum.model import model_of
from pendulum.parameters import PAPER, Parameters, paper_bars

__all__ = ["PLANS", "FORMAT", "stored_plan", "store", "plan_path", "CATCH_RUNS", "CatchRun", "store_catch_run",
           "stored_catch_run"]

#: The stored plans: name -> (parameters, keyword arguments of :func:`swing_up`).
PLANS = {"triple": (paper_bars(3), {"rail": 2.5, "force_limit": 160.0})}
#: The file layout's version; a file of another one is refused.
FORMAT = 1
_DATA = Path(__file__).with_name("data")
_SAMPLES = 501      # swing_up's default: the stored plan's t, y, force have the same points


def plan_path(name):
    """The file of the stored plan ``name`` (a key of :data:`PLANS`)."""
    if name not in PLANS:
        raise ValueError(f"name must be one of {sorted(PLANS)}, got {name!r}")
    return _DATA / f"{name}_plan.npz"


def _remake(name):
    return f"re-make it with `python -m pendulum.analysis.stored_plans {name}` (a cold plan, about 20-40 s)"


def store(name, plan=None, path=None):
    """Plan ``name`` cold (or take ``plan``, a :class:`SwingUp` of its parameters) and write it.

    Returns
    -------
    (SwingUp, pathlib.Path)
        The plan written and the file.
    """
    default = plan_path(name)
    path = Path(path) if path is not None else default
    params, limits = PLANS[name]
    if plan is None:
        plan = swing_up(params, **limits)
    elif plan.params != params:
        raise ValueError(f"plan must be for the parameters of {name!r}, got {plan.params}")
    tg, K = plan.gains()
    sol = plan.bvp.sol
    path.parent.mkdir(parents=True, exist_ok=True)
    tried = np.array([(T, v) for T, v in plan.tried], dtype=object).reshape(-1, 2)
    np.savez_compressed(
        path, format=FORMAT, key=model_of(params).code.key, params=np.array(params.as_tuple()),
        duration=plan.duration, rail=plan.rail, force_limit=plan.force_limit,
        coefficients=np.array(plan.path.coefficients), mesh=sol.x, z=sol.y, zp=sol.yp, p=sol.p,
        tried_T=tried[:, 0].astype(float), tried_verdict=tried[:, 1].astype(str), gain_t=tg, gain_K=K)
    return plan, path


def stored_plan(name="triple", path=None, *, stored_gains=True):
    """The stored plan ``name`` as a :class:`~pendulum.analysis.swingup.SwingUp`, without planning.

    Its nominal state and feed-forward are those of the stored BVP solution and
    path; :meth:`SwingUp.gains` and :meth:`SwingUp.controller` with the default
    weights (:func:`tracking_q`, ``R = 1``) use the stored gains (with
    ``stored_gains=False`` they are integrated afresh along the stored plan), other
    weights integrate the Riccati equation as for a fresh plan. ``collocation`` is
    ``None`` (the initial guess is not kept).

    Raises
    ------
    ValueError
        If the file is missing, of another format, or was made for another model
        (generated-code key) or other parameters: the message says how to re-make it.
    """
    from scipy.interpolate import CubicHermiteSpline
    from scipy.optimize import OptimizeResult

    default = plan_path(name)
    path = Path(path) if path is not None else default
    params, limits = PLANS[name]
    if not path.is_file():
        raise ValueError(f"the stored plan {name!r} is missing ({path}); {_remake(name)}")
    with np.load(path, allow_pickle=False) as f:
        data = {k: f[k] for k in f.files}
    if int(data["format"]) != FORMAT:
        raise ValueError(f"the stored plan {path.name} has format {int(data['format'])}, this package "
                         f"reads format {FORMAT}; {_remake(name)}")
    key = model_of(params).code.key
    if str(data["key"]) != key:
        raise ValueError(f"the stored plan {path.name} was made for the model with key {data['key']}, the "
                         f"current model's key is {key}; {_remake(name)}")
    if tuple(data["params"].tolist()) != params.as_tuple():
        raise ValueError(f"the stored plan {path.name} was made for parameters "
                         f"{Parameters.from_tuple(data['params'])}, not {params}; {_remake(name)}")
    if (float(data["rail"]), float(data["force_limit"])) != (limits["rail"], limits["force_limit"]):
        raise ValueError(f"the stored plan {path.name} has other limits than {limits}; {_remake(name)}")
    path_x = CartPath(float(data["duration"]), tuple(float(v) for v in data["coefficients"]))
    # solve_bvp's solution is the cubic Hermite spline through its mesh values and derivatives.
    spline = CubicHermiteSpline(data["mesh"], data["z"], data["zp"], axis=1)
    sol = OptimizeResult(x=data["mesh"], y=data["z"], yp=data["zp"], p=data["p"], sol=spline, status=0,
                         success=True, message=f"rebuilt from {path.name}")
    bvp = BVPResult(path_x, sol, True, sol.message, int(data["mesh"].size))
    tried = tuple(zip(data["tried_T"].tolist(), data["tried_verdict"].tolist()))
    # The stored gains stand for the default weights' Riccati solution; the upright LQR's K_up is
    # recomputed (milliseconds).
    gains = (data["gain_t"], data["gain_K"]) if stored_gains else None
    return SwingUp.from_bvp(params, bvp, rail=float(data["rail"]), force_limit=float(data["force_limit"]),
                            tried=tried, samples=_SAMPLES, default_gains=gains)


# --------------------------------------------------------------------------------------
# Catch rates over many trials, kept as data: 100 trials of the two-bar plan take minutes

#: The stored catch runs: name -> (parameters, keyword arguments of swing_up, trials, seed).
CATCH_RUNS = {"cart-pole": (paper_bars(1), {}, 100, 0), "paper": (PAPER, {}, 100, 0)}


@dataclass(frozen=True)
class CatchRun:
    """A stored catch run: ``caught`` trials of ``count`` (:func:`~pendulum.analysis.catch.catch_rate`,
    default perturbations, ``seed``) for the plan of ``duration`` [s], each trial's ``settle`` time
    after the plan's end [s] (``inf`` if never) and largest ``x_max`` [m]."""

    name: str
    duration: float
    count: int
    seed: int
    caught: np.ndarray
    settle: np.ndarray
    x_max: np.ndarray

    @property
    def rate(self):
        """The share of the trials caught."""
        return float(np.mean(self.caught))

    def interval(self, confidence=0.95):
        """The Wilson score interval of the catch rate (:func:`~pendulum.analysis.catch.wilson_interval`)."""
        from pendulum.analysis.catch import wilson_interval

        return wilson_interval(int(np.sum(self.caught)), self.count, confidence)


def _catch_path(name):
    if name not in CATCH_RUNS:
        raise ValueError(f"name must be one of {sorted(CATCH_RUNS)}, got {name!r}")
    return _DATA / f"{name}_catch.npz"


def store_catch_run(name, path=None):
    """Plan ``name`` cold, run its catch trials and write them (``python -m pendulum.analysis.stored_plans
    catch-<name>``); returns ``(CatchRun, pathlib.Path)``."""
    from pendulum.analysis.catch import catch_rate

    default = _catch_path(name)
    path = Path(path) if path is not None else default
    params, limits, count, seed = CATCH_RUNS[name]
    plan = swing_up(params, **limits)
    _, trials = catch_rate(plan, count, seed=seed)
    np.savez_compressed(path, format=FORMAT, key=model_of(params).code.key, params=np.array(params.as_tuple()),
                        duration=plan.duration, count=count, seed=seed,
                        caught=np.array([tr.caught for tr in trials], dtype=bool),
                        settle=np.array([tr.settle for tr in trials]), x_max=np.array([tr.x_max for tr in trials]))
    return stored_catch_run(name, path), path


def stored_catch_run(name, path=None):
    """The stored catch run ``name`` (a key of :data:`CATCH_RUNS`) as a :class:`CatchRun`.

    Raises
    ------
    ValueError
        If the file is missing or was made for another format, model or parameters (saying how to re-make it).
    """
    default = _catch_path(name)
    path = Path(path) if path is not None else default
    remake = f"re-make it with `python -m pendulum.analysis.stored_plans catch-{name}` (minutes)"
    params, _, count, seed = CATCH_RUNS[name]
    if not path.is_file():
        raise ValueError(f"the stored catch run {name!r} is missing ({path}); {remake}")
    with np.load(path, allow_pickle=False) as f:
        data = {k: f[k] for k in f.files}
    if int(data["format"]) != FORMAT or str(data["key"]) != model_of(params).code.key:
        raise ValueError(f"the stored catch run {path.name} was made by another version of the package; {remake}")
    if tuple(data["params"].tolist()) != params.as_tuple() or (int(data["count"]), int(data["seed"])) != (count, seed):
        raise ValueError(f"the stored catch run {path.name} was made for other parameters or trials; {remake}")
    for v in data.values():
        v.flags.writeable = False
    return CatchRun(name, float(data["duration"]), count, seed, data["caught"], data["settle"], data["x_max"])


def main(argv=None):
    import argparse
    import time

    ap = argparse.ArgumentParser(description="Plan a stored swing-up cold (or run a stored catch run) and "
                                             "write it to the package's data.")
    ap.add_argument("name", choices=sorted(PLANS) + [f"catch-{k}" for k in sorted(CATCH_RUNS)])
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    if args.name.startswith("catch-"):
        run, path = store_catch_run(args.name[len("catch-"):])
        lo, hi = run.interval()
        print(f"{run.name}: {int(run.caught.sum())} of {run.count} caught ({lo:.0%} to {hi:.0%}, 95 % Wilson) "
              f"in {time.perf_counter() - t0:.0f} s; written to {path}")
        return
    plan, path = store(args.name)
    print(f"{args.name}: planned cold in {time.perf_counter() - t0:.1f} s, duration {plan.duration:.4f} s, "
          f"|x| <= {np.abs(plan.y[0]).max():.3f} m, |Fk| <= {np.abs(plan.force).max():.1f} N; "
          f"written to {path} ({path.stat().st_size / 1024:.0f} KiB)")


if __name__ == "__main__":
    main()
