"""Floating-point variants that stand in for other students' computers, and a runner (issue 27).

A stored output of the series must be what every student's run prints. One machine can imitate
others by changing only the floating-point path: NumPy's SIMD kernels (``NPY_DISABLE_CPU_FEATURES``
switches the groups above its baseline off), OpenBLAS's kernel (``OPENBLAS_CORETYPE``) and its thread
count (``OPENBLAS_NUM_THREADS``, which changes the order of a sum). Each changes the last bits of some
results, and a chaotic or unstable motion amplifies those into visible digits. Strict nbval under each
variant then finds every output that depends on the last bit.

:data:`VARIANTS` are the single variants (run them one at a time to find which one moves an output);
:data:`GROUPS` combine them into two environments, so that the suite can afford them: every variant
is switched on in one group or the other. :func:`run` runs strict nbval (and pytest test files) under
one environment, :func:`run_all` several at once, as concurrent subprocesses.

Command line: ``python -m pendulum.course portability [paths]`` (each variant in turn, the default
paths the series and the tests marked ``portable``).
"""
from __future__ import annotations

import os
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

__all__ = ["VARIANTS", "GROUPS", "PORTABLE_MARKER", "Outcome", "environment", "pytest_command", "run",
           "run_all", "split", "check", "passed"]

#: The single variants: name -> the environment variables that make it. NumPy's x86-64 groups above its
#: baseline (X86_V2) are switched off one at a time: X86_V4 (AVX-512; accepted but no change on a CPU
#: without it), then X86_V3 (AVX2 and FMA, and with it everything above: NumPy at its baseline). Two
#: OpenBLAS kernels older than the native one, and one and two BLAS threads.
VARIANTS = {
    "numpy-no-x86-v4": {"NPY_DISABLE_CPU_FEATURES": "X86_V4"},
    "numpy-no-x86-v3": {"NPY_DISABLE_CPU_FEATURES": "X86_V3"},
    "openblas-prescott": {"OPENBLAS_CORETYPE": "Prescott"},
    "openblas-sandybridge": {"OPENBLAS_CORETYPE": "Sandybridge"},
    "blas-1-thread": {"OPENBLAS_NUM_THREADS": "1"},
    "blas-2-threads": {"OPENBLAS_NUM_THREADS": "2"},
}

#: The variants combined into two environments (each variant in exactly one), for the test suite.
GROUPS = {
    "A": ("numpy-no-x86-v3", "openblas-prescott", "blas-1-thread"),
    "B": ("numpy-no-x86-v4", "openblas-sandybridge", "blas-2-threads"),
}

#: The pytest marker of the numerical tests whose pass depends on the last bit (run under the variants).
PORTABLE_MARKER = "portable"

_NBVAL = ("--nbval", "--nbval-current-env")


def environment(*names):
    """The environment variables of the variants or groups ``names``, merged.

    Parameters
    ----------
    *names : str
        Keys of :data:`VARIANTS` or :data:`GROUPS`.

    Returns
    -------
    dict of str to str

    Raises
    ------
    ValueError
        If a name is neither, or two of the variants set the same variable.
    """
    env = {}
    for name in names:
        if name in GROUPS:
            parts = GROUPS[name]
        elif name in VARIANTS:
            parts = (name,)
        else:
            raise ValueError(f"names must be variants {sorted(VARIANTS)} or groups {sorted(GROUPS)}, got {name!r}")
        for part in parts:
            for key, value in VARIANTS[part].items():
                if env.get(key, value) != value:
                    raise ValueError(f"variants {names} set {key} twice ({env[key]!r} and {value!r})")
                env[key] = value
    return env


def pytest_command(paths, sanitize=None, marker=None):
    """Strict nbval (no ``--nbval-lax``) over ``paths``, the repository's ``addopts`` replaced.

    Parameters
    ----------
    paths : sequence of path-like
        Notebooks and test files or folders.
    sanitize : path-like, optional
        nbval's sanitizer file (the series' ``notebooks/sanitize.cfg``).
    marker : str, optional
        Run only the tests with this marker (notebook cells are not marked; pass notebooks without it).

    Returns
    -------
    list of str
    """
    cmd = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-o", "addopts=", *_NBVAL]
    if sanitize is not None:
        cmd += ["--nbval-sanitize-with", str(sanitize)]
    if marker is not None:
        cmd += ["-m", marker]
    return cmd + [str(p) for p in paths]


@dataclass
class Outcome:
    """What one run under one environment gave."""

    #: The variants' environment variables.
    env: dict
    #: What ran (the pytest command line).
    command: list
    returncode: int
    #: pytest's output (the summary at its end).
    output: str
    seconds: float

    @property
    def passed(self):
        # pytest's 5 is "no tests collected": not a pass.
        return self.returncode == 0

    @property
    def failures(self):
        """pytest's ``FAILED ...`` lines: which cells or tests failed."""
        return [line for line in self.output.splitlines() if line.startswith(("FAILED", "ERROR"))]

    def summary(self):
        tail = self.output.strip().splitlines()[-1:] or ["(no output)"]
        label = " ".join(f"{k}={v}" for k, v in self.env.items()) or "native"
        return f"{label}: {tail[0]} ({self.seconds:.0f} s)"


def _start(env, command, cwd):
    full = dict(os.environ, **env)
    return subprocess.Popen(command, cwd=cwd, env=full, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)


def run_all(jobs, cwd=None, timeout=1800):
    """Run several ``(env, command)`` jobs as concurrent subprocesses; returns their :class:`Outcome` in order.

    Parameters
    ----------
    jobs : sequence of (dict, list of str)
        Each the extra environment variables and the command.
    cwd : path-like, optional
        Working directory of every job.
    timeout : float
        Seconds for all jobs together; a job still running then is killed and fails.

    Returns
    -------
    list of Outcome
    """
    if timeout <= 0:
        raise ValueError(f"timeout must be positive seconds, got {timeout!r}")
    start = time.perf_counter()
    procs = [_start(env, command, cwd) for env, command in jobs]
    outcomes = []
    for (env, command), proc in zip(jobs, procs):
        left = max(1.0, timeout - (time.perf_counter() - start))
        try:
            out, _ = proc.communicate(timeout=left)
        except subprocess.TimeoutExpired:
            proc.kill()
            out, _ = proc.communicate()
            out += f"\nkilled after {timeout:.0f} s"
        outcomes.append(Outcome(env, command, proc.returncode, out, time.perf_counter() - start))
    return outcomes


def run(paths, env, sanitize=None, marker=None, cwd=None, timeout=1800):
    """Strict nbval over ``paths`` with the extra environment ``env``; returns an :class:`Outcome`."""
    return run_all([(env, pytest_command(paths, sanitize, marker))], cwd=cwd, timeout=timeout)[0]


def split(paths, parts=2):
    """``paths`` dealt into ``parts`` lists in turn (sorted names: the long notebooks spread over the parts)."""
    if not isinstance(parts, int) or parts < 1:
        raise ValueError(f"parts must be a positive int, got {parts!r}")
    paths = sorted(paths)
    return [paths[i::parts] for i in range(parts) if paths[i::parts]]


def check(paths, names=None, sanitize=None, tests=None, cwd=None, log=print):
    """Strict nbval over the notebooks ``paths`` (and the ``portable`` tests of ``tests``) under each variant.

    One variant at a time (the notebooks and the tests side by side): a failure names the variant that
    moved the output.

    Parameters
    ----------
    paths : sequence of path-like
        Notebooks.
    names : sequence of str, optional
        Variants or groups (default: every variant of :data:`VARIANTS`, in turn).
    sanitize : path-like, optional
        nbval's sanitizer file.
    tests : sequence of path-like, optional
        Test files or folders whose ``portable`` tests run too.
    cwd : path-like, optional
    log : callable or None
        Called with one line per variant and run, and one per failure.

    Returns
    -------
    dict of str to dict
        Per name, ``{"notebooks": Outcome, "tests": Outcome}`` (each key only if it ran).
    """
    names = list(VARIANTS) if names is None else list(names)
    for name in names:
        environment(name)  # every name checked before the first run
    results = {}
    for name in names:
        env = environment(name)
        jobs = {}
        if paths:
            jobs["notebooks"] = (env, pytest_command(paths, sanitize))
        if tests:
            jobs["tests"] = (env, pytest_command(tests, marker=PORTABLE_MARKER))
        results[name] = dict(zip(jobs, run_all(list(jobs.values()), cwd=cwd)))
        if log is not None:
            for what, outcome in results[name].items():
                log(f"[{name}] {what}: {outcome.summary()}")
                for line in outcome.failures:
                    log(f"    {line}")
    return results


def passed(results):
    """Whether every run of :func:`check`'s ``results`` passed (no ``portable`` test at all is no failure)."""
    return all(outcome.passed or (what == "tests" and outcome.returncode == 5)
               for runs in results.values() for what, outcome in runs.items())


def main(paths=(), names=None, tests=None):
    """The command line's work: returns 0 if everything passed under every variant, else 1."""
    from pendulum.course.series import DEFAULT_SOURCE, series

    notebooks = [Path(p) for p in paths if str(p).endswith(".ipynb")]
    for folder in (Path(p) for p in paths if Path(p).is_dir()):
        notebooks += series(folder)
    missing = [p for p in paths if not (str(p).endswith(".ipynb") or Path(p).is_dir())]
    if missing:
        raise ValueError(f"paths must be notebooks or folders of notebooks, got {missing}")
    if not paths:
        notebooks = series(DEFAULT_SOURCE)
        if tests is None and Path("tests").is_dir():
            tests = ["tests"]
    sanitize = DEFAULT_SOURCE / "sanitize.cfg"
    results = check(notebooks, names, sanitize if sanitize.exists() else None, tests)
    return 0 if passed(results) else 1
